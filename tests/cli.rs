//! The `rattlelab` command line as a user scripts it (INTERFACES.md): JSON out on success,
//! a message naming the field on stderr and exit status 2 on bad input.

use serde_json::Value;
use std::io::Write;
use std::process::{Command, Output, Stdio};

fn rattlelab(args: &[&str], stdin: Option<&str>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_rattlelab"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    if let Some(text) = stdin {
        child
            .stdin
            .take()
            .unwrap()
            .write_all(text.as_bytes())
            .unwrap();
    } else {
        drop(child.stdin.take());
    }
    child.wait_with_output().unwrap()
}

fn scenario_path() -> String {
    format!("{}/scenarios/table1.json", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn simulate_prints_the_interfaces_json() {
    let out = rattlelab(&["simulate", &scenario_path()], None);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    let impacts = v["impacts"].as_array().unwrap();
    assert!(!impacts.is_empty());
    let t_rec = 200.0 * 0.08;
    let mut last = 0.0;
    for i in impacts {
        let t = i["t"].as_f64().unwrap();
        assert!(
            t >= t_rec && t <= 300.0 * 0.08 && t >= last,
            "time order and window"
        );
        last = t;
        let flank = i["flank"].as_u64().unwrap();
        let intensity = i["intensity"].as_f64().unwrap();
        let rel = i["relative_speed"].as_f64().unwrap();
        assert!(i["x"].is_f64());
        if flank == 0 {
            assert!(intensity > 0.0 && rel < 0.0);
        } else {
            assert_eq!(flank, 1);
            assert!(intensity < 0.0 && rel > 0.0);
        }
    }
    let n = impacts.len() as f64;
    assert_eq!(
        v["summary"]["impacts_per_period"].as_f64().unwrap(),
        n / 100.0
    );
    let max = impacts
        .iter()
        .map(|i| i["intensity"].as_f64().unwrap().abs())
        .fold(0.0, f64::max);
    assert_eq!(v["summary"]["max_abs_intensity"].as_f64().unwrap(), max);
    assert!(v["summary"].get("period").is_some());
    for s in v["sticks"].as_array().unwrap() {
        assert!(s["flank"].is_u64() && s["start"].is_f64() && s["tail_impulse"].is_f64());
        assert!(s["release"].is_f64() || s["release"].is_null());
    }
}

#[test]
fn simulate_reads_standard_input_and_writes_csv_with_units() {
    let text = std::fs::read_to_string(scenario_path()).unwrap();
    let out = rattlelab(&["simulate", "-", "--csv"], Some(&text));
    assert!(out.status.success());
    let csv = String::from_utf8(out.stdout).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t_s,flank,intensity_Ns,x_m,relative_speed_m_per_s"
    );
    let rows: Vec<_> = lines.collect();
    assert!(!rows.is_empty());
    assert!(rows.iter().all(|r| r.split(',').count() == 5));
}

#[test]
fn bad_input_names_the_field_on_stderr_and_exits_2_with_nothing_on_stdout() {
    let text = std::fs::read_to_string(scenario_path())
        .unwrap()
        .replace("\"backlash\": 0.0003", "\"backlash\": -0.0003");
    let out = rattlelab(&["simulate", "-"], Some(&text));
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("pair.backlash") && err.contains("greater than 0 m"),
        "{err}"
    );

    let out = rattlelab(&["simulate", "/no/such/file.json"], None);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
}

#[test]
fn presets_come_from_the_tool_and_match_the_files() {
    let out = rattlelab(&["preset", "table1"], None);
    assert!(out.status.success());
    let from_tool: Value = serde_json::from_slice(&out.stdout).unwrap();
    let from_file: Value =
        serde_json::from_str(&std::fs::read_to_string(scenario_path()).unwrap()).unwrap();
    assert_eq!(from_tool, from_file);
    let out = rattlelab(&["preset", "list"], None);
    assert!(String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .any(|l| l == "table1"));
    let out = rattlelab(&["preset", "nope"], None);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8(out.stderr).unwrap().contains("table1"));
}

#[test]
fn a_spent_event_budget_exits_1_with_a_message() {
    let text = std::fs::read_to_string(scenario_path()).unwrap().replace(
        "\"record_periods\": 100",
        "\"record_periods\": 100, \"max_events\": 5",
    );
    let out = rattlelab(&["simulate", "-"], Some(&text));
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8(out.stderr)
        .unwrap()
        .contains("run.max_events"));
    assert!(out.stdout.is_empty());
}
