//! `rattlelab sensitivity` on a tiny document: the output's contract (docs/formats.md,
//! "Sensitivity"), its agreement with `rattlelab gearbox`, the designs it studies and its errors.

mod common;
use common::rattlelab;

use serde_json::{json, Value};

/// Three variables of the Table 2 gearbox, short runs, small samples.
fn doc(sensitivity: Value) -> Value {
    json!({
        "gearbox": "table2-gearbox",
        "variables": [
            {"parameter": "stages[3].mass", "lower": 0.1, "upper": 0.4},
            {"parameter": "stages[4].mass", "lower": 0.1, "upper": 0.4},
            {"parameter": "stages[4].backlash", "lower": 5e-5, "upper": 4e-4}
        ],
        "budget": 24,
        "seed": 7,
        "run": {"transient_periods": 30, "record_periods": 10},
        "sensitivity": sensitivity
    })
}

fn small() -> Value {
    json!({"points": 16, "samples": 256, "bootstrap": 40, "tolerance_samples": 200, "confirm": 3})
}

fn run_json(d: &Value, args: &[&str]) -> Value {
    let mut all = vec!["sensitivity", "-"];
    all.extend_from_slice(args);
    let out = rattlelab(&all, Some(&d.to_string()));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON")
}

#[test]
fn the_output_follows_its_contract_and_the_true_model() {
    let d = doc(small());
    let r = run_json(&d, &[]);
    assert_eq!(r["variables"].as_array().unwrap().len(), 3);
    assert_eq!(r["output"], "Y_r (dB)");
    for key in ["first_order", "total"] {
        let list = r[key].as_array().unwrap();
        assert_eq!(list.len(), 3);
        for iv in list {
            let (v, lo, hi) = (
                iv["value"].as_f64().unwrap(),
                iv["low"].as_f64().unwrap(),
                iv["high"].as_f64().unwrap(),
            );
            assert!(lo <= hi, "{key}: {iv}");
            assert!(v.is_finite());
        }
    }
    // Jansen's total index is a mean of squares over a positive variance: never negative.
    for t in r["total"].as_array().unwrap() {
        assert!(t["value"].as_f64().unwrap() >= 0.0 && t["low"].as_f64().unwrap() >= 0.0);
    }
    // Two kinds of variable (two masses, one backlash): one group each, with its members.
    let groups = r["groups"].as_array().unwrap();
    assert_eq!(groups.len(), 2);
    assert_eq!(groups[0]["kind"], "mass");
    assert_eq!(
        groups[0]["variables"],
        json!(["stages[3].mass", "stages[4].mass"])
    );
    assert_eq!(groups[1]["variables"], json!(["stages[4].backlash"]));
    // The group of the lone backlash is that variable's own index (same samples).
    assert_eq!(
        groups[1]["first_order"]["value"],
        r["first_order"][2]["value"]
    );
    assert_eq!(groups[1]["total"]["value"], r["total"][2]["value"]);
    assert_eq!(r["surrogate"]["points"], 16);
    assert!(r["surrogate"]["loo_rmse"].as_f64().unwrap() >= 0.0);
    let designs = r["tolerances"]["designs"].as_array().unwrap();
    assert_eq!(designs.len(), 2);
    assert_eq!(designs[0]["name"], "initial");
    assert_eq!(designs[1]["name"], "best");
    // Default tolerances: ±2.5 % of each variable's range, uniform.
    assert_eq!(r["tolerances"]["distribution"], "uniform");
    let pm: Vec<f64> = r["tolerances"]["plus_minus"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let ranges = [0.3, 0.3, 3.5e-4];
    for (p, range) in pm.iter().zip(ranges) {
        assert!((p - 0.025 * range).abs() < 1e-12 * range);
    }
    for study in designs {
        let s = &study["surrogate"];
        let (p05, mean, p95) = (
            s["p05"].as_f64().unwrap(),
            s["mean"].as_f64().unwrap(),
            s["p95"].as_f64().unwrap(),
        );
        assert!(p05 <= mean && mean <= p95, "{s}");
        assert_eq!(s["samples"], 200);
        let x: Vec<f64> = serde_json::from_value(study["x"].clone()).unwrap();
        let confirm = study["confirm"].as_array().unwrap();
        assert_eq!(confirm.len(), 3);
        for c in confirm {
            let xc: Vec<f64> = serde_json::from_value(c["x"].clone()).unwrap();
            for k in 0..3 {
                // Each manufactured value lies within its tolerance of the nominal.
                assert!((xc[k] - x[k]).abs() <= pm[k] * (1.0 + 1e-12));
            }
            assert!(c["true_db"].as_f64().unwrap().is_finite());
        }
    }
    // The initial design's true value is the gearbox evaluation of the base gearbox with the
    // document's run settings.
    let preset = rattlelab(&["preset", "table2-gearbox"], None);
    let mut g: Value = serde_json::from_slice(&preset.stdout).unwrap();
    g["run"]["transient_periods"] = json!(30);
    g["run"]["record_periods"] = json!(10);
    let out = rattlelab(&["gearbox", "-"], Some(&g.to_string()));
    let gearbox: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(designs[0]["nominal_true_db"], gearbox["worst_db"]);
}

#[test]
fn csv_has_one_row_per_variable() {
    let out = rattlelab(
        &["sensitivity", "-", "--csv"],
        Some(&doc(small()).to_string()),
    );
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].starts_with("variable,unit,first_order,"));
    assert_eq!(lines.len(), 4);
    assert!(lines[3].starts_with("stages[4].backlash,m,"));
}

#[test]
fn a_given_design_and_tolerances_are_studied_as_written() {
    let mut s = small();
    // Only the backlash scatters: the masses of every manufactured design stay nominal.
    s["tolerances"] = json!([{"parameter": "stages[4].backlash", "plus_minus": 1e-5}]);
    s["distribution"] = json!("normal");
    let d = doc(s);
    let r = run_json(&d, &["--design", "0.2,0.25,0.0001"]);
    let best = &r["tolerances"]["designs"][1];
    assert_eq!(best["source"], "--design");
    assert_eq!(best["x"], json!([0.2, 0.25, 0.0001]));
    for c in best["confirm"].as_array().unwrap() {
        assert_eq!(c["x"][0], json!(0.2));
        assert_eq!(c["x"][1], json!(0.25));
    }
    // A result file: its best feasible design is studied.
    let result = json!({"runs": [
        {"best": {"x": [0.3, 0.3, 0.0002], "worst_db": 70.0, "violation": 0.5}},
        {"best": {"x": [0.15, 0.12, 0.00008], "worst_db": 76.0, "violation": 0.0}},
        {"best": {"x": [0.35, 0.35, 0.0003], "worst_db": 77.0, "violation": 0.0}}
    ]});
    let path = std::env::temp_dir().join(format!("rattlelab-sens-{}.json", std::process::id()));
    std::fs::write(&path, result.to_string()).unwrap();
    let r = run_json(&d, &["--result", path.to_str().unwrap()]);
    std::fs::remove_file(&path).ok();
    assert_eq!(r["tolerances"]["designs"][1]["source"], "result");
    assert_eq!(
        r["tolerances"]["designs"][1]["x"],
        json!([0.15, 0.12, 0.00008])
    );
}

#[test]
fn the_true_model_check_reports_its_own_indices() {
    let d = doc(small());
    let r = run_json(&d, &["--true-model", "64"]);
    let t = &r["true_model"];
    assert_eq!(t["samples"], 64);
    // N (d + 2) true evaluations for d = 3 variables.
    assert_eq!(t["evaluations"], 64 * 5);
    assert_eq!(t["first_order"].as_array().unwrap().len(), 3);
    for iv in t["total"].as_array().unwrap() {
        assert!(iv["value"].as_f64().unwrap() >= 0.0);
    }
    // The spread of Y_r over the box is the same quantity on both models: positive on each.
    assert!(t["std_db"].as_f64().unwrap() > 0.0 && r["std_db"].as_f64().unwrap() > 0.0);
    let out = rattlelab(
        &["sensitivity", "-", "--true-model", "10"],
        Some(&d.to_string()),
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--true-model"));
}

#[test]
fn bad_input_names_the_field_and_exits_2() {
    let cases = [
        (doc(json!({"samples": 10})), vec![], "sensitivity.samples"),
        (doc(json!({"points": 2})), vec![], "sensitivity.points"),
        (
            doc(json!({"distribution": "cauchy"})),
            vec![],
            "sensitivity.distribution",
        ),
        (
            doc(json!({"tolerances": [{"parameter": "stages[0].mass", "plus_minus": 0.01}]})),
            vec![],
            "sensitivity.tolerances[0].parameter",
        ),
        (
            doc(json!({"tolerances": [{"parameter": "stages[3].mass", "plus_minus": 0.2}]})),
            vec![],
            "sensitivity.tolerances[0].plus_minus",
        ),
        (
            doc(json!({"design": [0.2, 0.2]})),
            vec![],
            "sensitivity.design",
        ),
        (
            doc(small()),
            vec!["--design", "0.2,0.2,0.01"],
            "--design[2]",
        ),
        (doc(json!({"unknown": 1})), vec![], "sensitivity"),
    ];
    for (d, extra, field) in cases {
        let mut args = vec!["sensitivity", "-"];
        args.extend(extra);
        let out = rattlelab(&args, Some(&d.to_string()));
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{field}: {err}");
        assert!(err.contains(field), "{field}: {err}");
        assert!(out.stdout.is_empty());
    }
}
