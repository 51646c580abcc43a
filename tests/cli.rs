//! The `rattlelab` command line as a user scripts it (docs/formats.md): JSON out on success,
//! a message naming the field on stderr and exit status 2 on bad input.

mod common;
use common::rattlelab;

use serde_json::Value;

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

#[test]
fn gearbox_prints_totals_per_speed_and_the_worst_case() {
    let path = format!(
        "{}/scenarios/table2-gearbox.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let out = rattlelab(&["gearbox", &path], None);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let speeds = v["speeds"].as_array().unwrap();
    assert_eq!(speeds.len(), 5);
    let max = speeds
        .iter()
        .map(|s| s["total_db"].as_f64().unwrap())
        .fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(v["worst_db"].as_f64().unwrap(), max);
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(v["l_basic"], doc["noise"]["l_basic"]);
    // Every speed reports its floor: L_basic + 10 lg(4 rattling idlers), below its total.
    let floor = doc["noise"]["l_basic"].as_f64().unwrap() + 10.0 * 4f64.log10();
    for s in speeds {
        assert!((s["floor_db"].as_f64().unwrap() - floor).abs() < 1e-12);
        assert!(s["total_db"].as_f64().unwrap() > floor);
    }

    let out = rattlelab(&["gearbox", &path, "--csv"], None);
    let csv = String::from_utf8(out.stdout).unwrap();
    assert!(
        csv.starts_with("speed,ratio,total_dB,floor_dB,stage,name,max_abs_intensity_Ns,level_dB")
    );
    assert_eq!(csv.lines().count(), 1 + 5 * 4);

    // Calibration reproduces the preset's k to the target.
    let out = rattlelab(&["gearbox", &path, "--calibrate-k", "80"], None);
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!((v["worst_db"].as_f64().unwrap() - 80.0).abs() < 1e-9);
    assert_eq!(v["calibration"]["target_db"].as_f64().unwrap(), 80.0);

    let bad = std::fs::read_to_string(&path)
        .unwrap()
        .replace("\"backlash\": 0.0002", "\"backlash\": 0");
    let out = rattlelab(&["gearbox", "-"], Some(&bad));
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8(out.stderr)
        .unwrap()
        .contains("stages[0].backlash"));
}

#[test]
fn an_unreachable_calibration_target_is_explained() {
    // With k = 0 every idler is at L_basic: L_basic + 10 lg 4 is the floor for 5 speeds.
    let path = format!(
        "{}/scenarios/table2-gearbox.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let floor = doc["noise"]["l_basic"].as_f64().unwrap() + 10.0 * 4f64.log10();
    let below = format!("{}", floor - 1.0);
    let out = rattlelab(&["gearbox", &path, "--calibrate-k", &below], None);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8(out.stderr)
        .unwrap()
        .contains(&format!("{floor:.2} dB with k = 0")));
}

#[test]
fn the_spectrum_window_is_recorded_keeps_an_on_grid_line_and_a_bad_one_exits_2() {
    let dir = env!("CARGO_MANIFEST_DIR");
    let table1 = format!("{dir}/scenarios/table1.json");
    let line = |window: &str| {
        let out = rattlelab(
            &[
                "spectrum",
                &table1,
                "--samples-per-period",
                "128",
                "--window",
                window,
            ],
            None,
        );
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: Value = serde_json::from_slice(&out.stdout).unwrap();
        let p = v["spectrum"]["peaks"][0].clone();
        (
            v,
            p["frequency_hz"].as_f64().unwrap(),
            p["amplitude"].as_f64().unwrap(),
        )
    };
    let (rect, f_rect, a_rect) = line("rectangular");
    assert!(
        rect["spectrum"].get("window").is_none(),
        "the default is not written"
    );
    // Period-1 Table 1 over whole periods: 12.5 Hz sits on a bin, so the amplitude-corrected
    // Hann and flat-top windows show it at the rectangular height (the leakage of the other
    // harmonics onto it aside, far below it).
    for w in ["hann", "flat_top"] {
        let (v, f, a) = line(w);
        assert_eq!(v["spectrum"]["window"], w);
        assert!(v["normalisation"].as_str().unwrap().contains("2|X_k|/Σw"));
        assert!((f - f_rect).abs() < 1e-9 && (f - 12.5).abs() < 1e-9);
        assert!((a - a_rect).abs() < 1e-3 * a_rect, "{w}: {a} vs {a_rect}");
    }
    let out = rattlelab(&["spectrum", &table1, "--window", "hamming"], None);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("spectrum.window") && err.contains("rectangular, hann, flat_top"),
        "{err}"
    );
}

#[test]
fn sweep_spectrum_and_map_follow_the_json_in_json_out_pattern() {
    let dir = env!("CARGO_MANIFEST_DIR");
    // A short version of the backlash preset (cold, forward).
    let mut sweep: Value = serde_json::from_str(
        &std::fs::read_to_string(format!("{dir}/scenarios/sweep-backlash.json")).unwrap(),
    )
    .unwrap();
    sweep["steps"] = serde_json::json!(4);
    sweep["direction"] = serde_json::json!("both");
    sweep["scenario"]["run"] = serde_json::json!({"transient_periods": 20, "record_periods": 10});
    let out = rattlelab(&["sweep", "-"], Some(&sweep.to_string()));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["parameter"], "pair.backlash");
    assert_eq!(v["unit"], "m");
    assert_eq!(v["branches"].as_array().unwrap().len(), 2);
    let p = &v["branches"][0]["points"][0];
    assert_eq!(
        p["intensity"].as_array().unwrap().len(),
        p["x"].as_array().unwrap().len()
    );
    assert!(p["motion"]["class"].is_string());
    let out = rattlelab(&["sweep", "-", "--csv"], Some(&sweep.to_string()));
    let csv = String::from_utf8(out.stdout).unwrap();
    assert!(csv.starts_with("direction,value_m,flank,intensity_Ns,x_m,"));

    let table1 = format!("{dir}/scenarios/table1.json");
    let out = rattlelab(&["spectrum", &table1, "--samples-per-period", "128"], None);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let f0 = v["spectrum"]["peaks"][0]["frequency_hz"].as_f64().unwrap();
    assert!(
        (f0 - 12.5).abs() < 1e-9,
        "period-1 Table 1: fundamental at 12.5 Hz, got {f0}"
    );
    assert!(v["normalisation"].as_str().unwrap().contains("2|X_k|/N"));
    let out = rattlelab(&["spectrum", &table1, "--signal", "speed"], None);
    assert_eq!(out.status.code(), Some(2));

    let map = serde_json::json!({"scenario": "table1",
        "x": {"parameter": "backlash", "from": 1e-4, "to": 3e-4, "steps": 2},
        "y": {"parameter": "amplitude", "from": 2.0, "to": 6.0, "steps": 2},
        "run": {"transient_periods": 10, "record_periods": 5}});
    let out = rattlelab(&["map", "-", "--csv"], Some(&map.to_string()));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = String::from_utf8(out.stdout).unwrap();
    assert!(csv.starts_with("x_m,y_rad_per_s,class,impacts_per_period,period,lyapunov_per_period"));
    assert_eq!(csv.lines().count(), 5);
    let mut bad = map.clone();
    bad["x"]["steps"] = serde_json::json!(0);
    let out = rattlelab(&["map", "-"], Some(&bad.to_string()));
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8(out.stderr).unwrap().contains("x.steps"));
}

#[test]
fn figure_presets_list_print_and_feed_the_other_subcommands() {
    let out = rattlelab(&["figure", "list"], None);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let ids: Vec<&str> = text
        .lines()
        .map(|l| l.split_whitespace().next().unwrap())
        .collect();
    assert_eq!(ids, rattlelab::figures::FIGURE_IDS);
    assert!(text
        .lines()
        .any(|l| l.starts_with("fig6b") && l.contains("single")));

    let out = rattlelab(&["figure", "list", "--json"], None);
    let rows: Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = rows.as_array().unwrap();
    assert_eq!(rows.len(), rattlelab::figures::FIGURE_IDS.len());
    assert_eq!(rows[0]["id"], "table1");
    assert!(rows
        .iter()
        .all(|r| r["panel"].is_string() && r["title"].is_string()));

    let out = rattlelab(&["figure", "fig6b"], None);
    assert!(out.status.success());
    let f: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(f["id"], "fig6b");
    assert_eq!(f["panel"], "single");
    assert_eq!(f["state"]["scenario"]["pair"]["backlash"], 0.15e-3);
    // The scenario is a document `simulate` takes, from standard input and from a file.
    let scenario = f["state"]["scenario"].to_string();
    let out = rattlelab(&["simulate", "-"], Some(&scenario));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(report["summary"]["impacts_per_period"].is_f64());
    let path = std::env::temp_dir().join(format!("rattlelab-fig6b-{}.json", std::process::id()));
    std::fs::write(&path, &scenario).unwrap();
    let from_file = rattlelab(&["simulate", path.to_str().unwrap()], None);
    std::fs::remove_file(&path).unwrap();
    assert!(from_file.status.success());
    assert_eq!(from_file.stdout, out.stdout);

    // A bifurcation figure's sweep is a document `sweep` takes (shortened here).
    let out = rattlelab(&["figure", "fig12"], None);
    let f: Value = serde_json::from_slice(&out.stdout).unwrap();
    let mut sweep = f["state"]["sweep"].clone();
    sweep["steps"] = serde_json::json!(2);
    sweep["run"] = serde_json::json!({"transient_periods": 5, "record_periods": 5});
    let out = rattlelab(&["sweep", "-"], Some(&sweep.to_string()));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn an_unknown_figure_is_a_clear_error_listing_the_known_ones() {
    let out = rattlelab(&["figure", "fig15"], None);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("unknown figure `fig15`"), "{err}");
    for id in rattlelab::figures::FIGURE_IDS {
        assert!(err.contains(id), "{err} lacks {id}");
    }
}
