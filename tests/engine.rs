//! The engine-order form of an excitation (docs/formats.md "Engine orders"): in a scenario as
//! `excitation.engine` and in a gearbox as `engine`, it converts exactly to the harmonics of one
//! cycle (T = 60 · (strokes / 2) / rpm, engine order o → harmonic o · strokes / 2, % of the mean
//! speed 2π rpm / 60), the normalised scenario keeps both forms, and its errors name the field.

use rattlelab::doc::parse_file;
use rattlelab::doc::scenario::ScenarioFile;
use rattlelab::model::gearbox::Gearbox;
use rattlelab::Scenario;
use serde_json::{json, Value};
use std::f64::consts::{PI, TAU};

fn scenario_doc(excitation: Value) -> Value {
    json!({
        "pair": { "driver_radius": 0.01415, "mass": 0.3508, "backlash": 0.0003,
                  "restitution": 0.65, "drag_force": 0.7 },
        "excitation": excitation,
        "run": { "transient_periods": 5, "record_periods": 5 }
    })
}

fn scenario(excitation: Value) -> Result<Scenario, rattlelab::error::ParamError> {
    Scenario::from_json(&scenario_doc(excitation).to_string())
}

fn field_of(excitation: Value) -> String {
    scenario(excitation).unwrap_err().field().to_string()
}

fn hz(s: &Scenario, k: usize) -> f64 {
    s.excitation().omega(k) / TAU
}

#[test]
fn four_cylinders_four_strokes_at_1500_rpm_fire_at_harmonic_4_of_80_ms() {
    // The firing order of four cylinders is 2 per revolution; a four-stroke cycle is two
    // revolutions, 2 × 60 / 1500 = 80 ms, so order 2 is harmonic 4 of the cycle: 50 Hz.
    let s = scenario(
        json!({ "engine": { "rpm": 1500, "cylinders": 4, "strokes": 4,
        "orders": [{ "order": 2, "amplitude": 3.0 }] } }),
    )
    .unwrap();
    assert_eq!(s.excitation().period(), 0.08);
    assert_eq!(s.excitation().harmonics().len(), 1);
    assert_eq!(s.excitation().harmonics()[0].order, 4);
    assert_eq!(s.excitation().harmonics()[0].amplitude, 3.0);
    assert!((hz(&s, 0) - 50.0).abs() < 1e-12 * 50.0);
    // The same with the firing amplitude and the default strokes, and in a gearbox.
    let firing =
        scenario(json!({ "engine": { "rpm": 1500, "cylinders": 4, "firing_amplitude": 3.0 } }))
            .unwrap();
    assert_eq!(firing, s);
    let mut g: Value =
        serde_json::from_str(rattlelab::doc::presets::find("table2-gearbox").unwrap()).unwrap();
    g.as_object_mut().unwrap().remove("excitation");
    g["engine"] =
        json!({ "rpm": 1500, "cylinders": 4, "orders": [{ "order": 2, "amplitude": 3.0 }] });
    let g = Gearbox::from_json(&g.to_string()).unwrap();
    assert_eq!(g.excitation(), s.excitation());
}

#[test]
fn a_two_stroke_cycle_is_one_revolution() {
    // Three cylinders, two strokes, 3000 rpm: one revolution is 20 ms and every cylinder fires
    // once per revolution, so the firing order is 3 (150 Hz), harmonic 3 of the cycle.
    let s = scenario(
        json!({ "engine": { "rpm": 3000, "cylinders": 3, "strokes": 2,
        "firing_amplitude": 1.0 } }),
    )
    .unwrap();
    assert_eq!(s.excitation().period(), 60.0 / 3000.0);
    assert_eq!(s.excitation().harmonics()[0].order, 3);
    assert!((hz(&s, 0) - 150.0).abs() < 1e-12 * 150.0);
    let s = scenario(
        json!({ "engine": { "rpm": 3000, "cylinders": 3, "strokes": 2,
        "orders": [{ "order": 1, "amplitude": 1.0 }, { "order": 6, "amplitude": 0.5 }] } }),
    )
    .unwrap();
    let orders: Vec<u32> = s.excitation().harmonics().iter().map(|h| h.order).collect();
    assert_eq!(orders, [1, 6], "two strokes: harmonic = engine order");
    assert!(
        (hz(&s, 0) - 50.0).abs() < 1e-12 * 50.0,
        "order 1 turns with the crank"
    );
}

#[test]
fn half_orders_need_four_strokes() {
    let half = |strokes: u32| {
        json!({ "engine": { "rpm": 1500, "cylinders": 3, "strokes": strokes,
            "orders": [{ "order": 1.5, "amplitude": 1.0 }] } })
    };
    let s = scenario(half(4)).unwrap();
    assert_eq!(
        s.excitation().harmonics()[0].order,
        3,
        "order 1.5 of a four-stroke cycle"
    );
    let e = scenario(half(2)).unwrap_err();
    assert_eq!(e.field(), "excitation.engine.orders[0].order");
    assert!(e.to_string().contains("whole"), "{e}");
    assert!(e.to_string().contains("four strokes"), "{e}");
    // A quarter order is refused for four strokes too.
    let quarter = json!({ "engine": { "rpm": 1500, "cylinders": 3,
        "orders": [{ "order": 0.25, "amplitude": 1.0 }] } });
    assert_eq!(field_of(quarter), "excitation.engine.orders[0].order");
}

#[test]
fn a_percent_amplitude_is_that_share_of_the_mean_speed() {
    // At 1500 rpm the mean speed is 2π · 1500 / 60 = 50π rad/s: 2 % of it is π rad/s.
    let s = scenario(json!({ "engine": { "rpm": 1500, "cylinders": 4,
        "orders": [{ "order": 2, "amplitude_percent": 2.0, "phase": 0.5 }] } }))
    .unwrap();
    let h = s.excitation().harmonics()[0];
    assert!(
        (h.amplitude - PI).abs() <= 2.0 * f64::EPSILON * PI,
        "{}",
        h.amplitude
    );
    assert_eq!(h.phase, 0.5);
    let ten = scenario(json!({ "engine": { "rpm": 600, "cylinders": 4,
        "orders": [{ "order": 2, "amplitude_percent": 10.0 }] } }))
    .unwrap();
    // 600 rpm is 20π rad/s; 10 % of it is 2π.
    let a = ten.excitation().harmonics()[0].amplitude;
    assert!((a - TAU).abs() <= 2.0 * f64::EPSILON * TAU, "{a}");
}

#[test]
fn engine_errors_name_the_field() {
    let engine = |e: Value| json!({ "engine": e });
    let cases = [
        (
            json!({ "rpm": 1500, "cylinders": 4, "strokes": 3, "firing_amplitude": 1.0 }),
            "excitation.engine.strokes",
        ),
        (
            json!({ "rpm": -1, "cylinders": 4, "firing_amplitude": 1.0 }),
            "excitation.engine.rpm",
        ),
        (
            json!({ "rpm": 1e-9, "cylinders": 4, "firing_amplitude": 1.0 }),
            "excitation.engine.rpm",
        ),
        (
            json!({ "rpm": 1500, "cylinders": 2.5, "firing_amplitude": 1.0 }),
            "excitation.engine.cylinders",
        ),
        (
            json!({ "rpm": 1500, "cylinders": 4 }),
            "excitation.engine.orders",
        ),
        (
            json!({ "rpm": 1500, "cylinders": 4, "orders": [{ "order": 2 }] }),
            "excitation.engine.orders[0].amplitude",
        ),
        (
            json!({ "rpm": 1500, "cylinders": 4, "orders": [{ "order": 2, "amplitude_percent": -1 }] }),
            "excitation.engine.orders[0].amplitude_percent",
        ),
        (
            json!({ "rpm": 1500, "cylinders": 4, "orders": [{ "order": 2, "amplitude": -1 }] }),
            "excitation.engine.orders[0].amplitude",
        ),
        (
            json!({ "rpm": 1500, "cylinders": 4, "orders": [{ "order": 1e9, "amplitude": 1 }] }),
            "excitation.engine.orders[0].order",
        ),
    ];
    for (e, field) in cases {
        assert_eq!(field_of(engine(e.clone())), field, "{e}");
    }
    // Both forms of one amplitude: the message names both.
    let both = engine(json!({ "rpm": 1500, "cylinders": 4,
        "orders": [{ "order": 2, "amplitude": 1, "amplitude_percent": 1 }] }));
    let e = scenario(both).unwrap_err();
    assert!(
        e.to_string()
            .contains("excitation.engine.orders[0].amplitude_percent"),
        "{e}"
    );
    // The gearbox names its own `engine`.
    let mut g: Value =
        serde_json::from_str(rattlelab::doc::presets::find("table2-gearbox").unwrap()).unwrap();
    g.as_object_mut().unwrap().remove("excitation");
    g["engine"] = json!({ "rpm": 1500, "cylinders": 4, "strokes": 2,
                          "orders": [{ "order": 0.5, "amplitude_percent": 1 }] });
    assert_eq!(
        Gearbox::from_json(&g.to_string()).unwrap_err().field(),
        "engine.orders[0].order"
    );
    // Neither form of the excitation.
    assert_eq!(field_of(json!({ "harmonics": [] })), "excitation.period");
    assert_eq!(field_of(json!({ "period": 0.08 })), "excitation.harmonics");
}

#[test]
fn harmonics_beside_the_engine_must_agree_with_it() {
    let engine =
        json!({ "rpm": 1500, "cylinders": 4, "orders": [{ "order": 2, "amplitude": 3.0 }] });
    let agree = json!({ "engine": engine, "period": 0.08,
                        "harmonics": [{ "order": 4, "amplitude": 3.0 }] });
    let s = scenario(agree).unwrap();
    assert_eq!(s.excitation().harmonics()[0].order, 4);
    let cases = [
        (
            json!({ "engine": engine, "period": 0.1 }),
            "excitation.period",
        ),
        (
            json!({ "engine": engine, "harmonics": [{ "order": 2, "amplitude": 3.0 }] }),
            "excitation.harmonics[0].order",
        ),
        (
            json!({ "engine": engine, "harmonics": [{ "order": 4, "amplitude": 3.1 }] }),
            "excitation.harmonics[0].amplitude",
        ),
        (
            json!({ "engine": engine, "harmonics": [{ "order": 4, "amplitude": 3.0, "phase": 1 }] }),
            "excitation.harmonics[0].phase",
        ),
        (
            json!({ "engine": engine, "harmonics": [] }),
            "excitation.harmonics",
        ),
    ];
    for (x, field) in cases {
        let e = scenario(x.clone()).unwrap_err();
        assert_eq!(e.field(), field, "{x}");
        assert!(e.to_string().contains("excitation.engine"), "{e}");
    }
}

#[test]
fn the_normalised_scenario_keeps_the_engine_and_its_harmonics() {
    let doc = scenario_doc(json!({ "engine": { "rpm": 1500, "cylinders": 4,
        "orders": [{ "order": 2, "amplitude_percent": 2.0 }, { "order": 0.5, "amplitude": 0.4 }] } }));
    let file: ScenarioFile = parse_file(&doc.to_string()).unwrap();
    let n = file.normalised().unwrap();
    let v = serde_json::to_value(&n).unwrap();
    let x = &v["excitation"];
    assert_eq!(x["engine"]["strokes"], json!(4.0), "strokes spelled out");
    assert_eq!(
        x["engine"]["orders"][0]["amplitude_percent"],
        json!(2.0),
        "as written"
    );
    assert_eq!(x["period"], json!(0.08));
    let orders: Vec<f64> = (x["harmonics"].as_array().unwrap().iter())
        .map(|h| h["order"].as_f64().unwrap())
        .collect();
    assert_eq!(
        orders,
        [4.0, 1.0],
        "order 2 → harmonic 4, order 0.5 → harmonic 1"
    );
    // It validates back to the same scenario, and normalising again changes nothing.
    let back = Scenario::from_json(&v.to_string()).unwrap();
    assert_eq!(back, file.validate().unwrap());
    let again: ScenarioFile = parse_file(&v.to_string()).unwrap();
    assert_eq!(again.normalised().unwrap(), n);
    // The harmonics alone give the same scenario (the model holds the harmonics).
    let mut plain = v.clone();
    plain["excitation"]
        .as_object_mut()
        .unwrap()
        .remove("engine");
    assert_eq!(Scenario::from_json(&plain.to_string()).unwrap(), back);
}

#[test]
fn a_sweep_of_an_engine_scenario_varies_its_harmonics() {
    // A sweep derives each value's scenario from the harmonics: changing the period of an
    // engine scenario is not a conflict with the engine.
    let base =
        scenario_doc(json!({ "engine": { "rpm": 1500, "cylinders": 4, "firing_amplitude": 6.0 } }));
    let sweep =
        json!({ "scenario": base, "parameter": "period", "from": 0.06, "to": 0.1, "steps": 3 });
    let sw: rattlelab::doc::sweep::SweepFile = parse_file(&sweep.to_string()).unwrap();
    let sw = sw.validate().unwrap();
    assert_eq!(sw.values().len(), 3);
    let p = rattlelab::doc::parameter::Parameter::parse("amplitude", "parameter").unwrap();
    let s = p.set(sw.base(), 2.0).unwrap();
    assert_eq!(s.excitation().harmonics()[0].amplitude, 2.0);
    assert_eq!(s.excitation().harmonics()[0].order, 4);
}
