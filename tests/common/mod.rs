//! Shared fixtures for the native integration tests: scenario builders and independent
//! (naive, direct-formula) evaluations of the model used as references.

#![allow(dead_code)]

use rattlelab::Scenario;
use serde_json::{json, Value};

/// The Table 1 pair and excitation with the given overrides merged in (a JSON merge of objects).
pub fn table1_with(overrides: Value) -> Scenario {
    let mut base = json!({
        "pair": {
            "driver_radius": 0.01415,
            "mass": 0.3508,
            "backlash": 0.0003,
            "restitution": 0.65,
            "drag_force": 0.7
        },
        "excitation": {
            "period": 0.08,
            "harmonics": [{ "order": 1, "amplitude": std::f64::consts::TAU, "phase": 0.0 }]
        },
        "run": { "transient_periods": 0, "record_periods": 20 }
    });
    merge(&mut base, &overrides);
    Scenario::from_json(&base.to_string()).expect("valid test scenario")
}

/// JSON merge: objects merge key by key, everything else is replaced.
pub fn merge(base: &mut Value, over: &Value) {
    match (base, over) {
        (Value::Object(b), Value::Object(o)) => {
            for (k, v) in o {
                merge(b.entry(k.clone()).or_insert(Value::Null), v);
            }
        }
        (b, o) => *b = o.clone(),
    }
}

/// Driver tooth displacement y(t), m, from the direct formula `−R_d Σ (H/ω) cos(ωt + φ)`.
pub fn naive_y(s: &Scenario, t: f64) -> f64 {
    let rd = s.pair().driver_radius();
    s.excitation()
        .harmonics()
        .iter()
        .enumerate()
        .map(|(k, h)| {
            let w = s.excitation().omega(k);
            -rd * h.amplitude / w * (w * t + h.phase).cos()
        })
        .sum()
}

/// Driver tooth velocity ẏ(t), m/s, direct formula.
pub fn naive_y_dot(s: &Scenario, t: f64) -> f64 {
    s.pair().driver_radius() * s.excitation().angular_velocity(t)
}

/// Driver tooth acceleration ÿ(t), m/s², direct formula.
pub fn naive_y_ddot(s: &Scenario, t: f64) -> f64 {
    s.pair().driver_radius() * s.excitation().angular_acceleration(t)
}

/// Runs the `rattlelab` binary with `args`, writing `stdin` (or nothing) to
/// its standard input, which is then closed; returns its exit status and output. A write error is
/// ignored: a run refused before it reads its input may close stdin first.
pub fn rattlelab(args: &[&str], stdin: Option<&str>) -> std::process::Output {
    use std::io::Write;
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_rattlelab"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let mut input = child.stdin.take().expect("stdin is piped");
    if let Some(text) = stdin {
        let _ = input.write_all(text.as_bytes());
    }
    drop(input);
    child.wait_with_output().expect("the binary finishes")
}
