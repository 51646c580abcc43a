//! The benchmark scenarios: the Table 1 preset as shipped, and variants of it with other run
//! lengths or a given initial state, built by editing the preset's JSON document (so every
//! variant goes through the same parsing and validation as a user's file).

use rattlelab::scenario::preset;
use rattlelab::Scenario;
use serde_json::{json, Value};

/// The Table 1 preset document as shipped (`scenarios/table1.json`).
pub fn table1_doc() -> Value {
    serde_json::from_str(preset("table1").expect("the table1 preset exists"))
        .expect("the table1 preset is valid JSON")
}

/// The Table 1 preset as shipped: 200 transient + 100 recorded periods.
pub fn table1() -> Scenario {
    Scenario::from_json(&table1_doc().to_string()).expect("the table1 preset validates")
}

/// Table 1 with `transient` discarded and `record` recorded periods.
pub fn table1_periods(transient: u32, record: u32) -> Scenario {
    with_run(json!({ "transient_periods": transient, "record_periods": record }))
}

/// Table 1 recorded from t = 0, starting in flight at gap `z` (m) with rate `z_dot` (m/s).
pub fn table1_from_state(record: u32, z: f64, z_dot: f64) -> Scenario {
    with_run(json!({
        "transient_periods": 0,
        "record_periods": record,
        "initial": { "z": z, "z_dot": z_dot }
    }))
}

/// Table 1 with its `run` object replaced by `run` (other run settings take their defaults).
pub fn with_run(run: Value) -> Scenario {
    let mut doc = table1_doc();
    doc["run"] = run;
    Scenario::from_json(&doc.to_string()).expect("a Table 1 variant validates")
}

/// Total periods a scenario simulates (transient + recorded).
pub fn periods(s: &Scenario) -> u64 {
    u64::from(s.run().transient_periods) + u64::from(s.run().record_periods)
}

/// The chaotic Fig. 14 scenario (the `fig14` figure preset): Table 1's pair with H = 1.5 rad/s,
/// F = 0.05 N, j = 0.25 mm, m = 0.35 kg, 200 transient + 100 recorded periods. Its orbit never
/// repeats, so replay never applies: every period is an event search.
pub fn fig14() -> Scenario {
    let doc = json!({
        "pair": {
            "driver_radius": 0.01415, "mass": 0.35, "backlash": 0.00025,
            "restitution": 0.65, "drag_force": 0.05
        },
        "excitation": {
            "period": 0.08,
            "harmonics": [{ "order": 1, "amplitude": 1.5, "phase": 0.0 }]
        },
        "run": { "transient_periods": 200, "record_periods": 100 }
    });
    Scenario::from_json(&doc.to_string()).expect("the Fig. 14 scenario validates")
}
