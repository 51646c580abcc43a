//! `rattlelab gearbox FILE --fit-noise T1,...,Tn` (docs/formats.md, Gearbox): the result computed
//! with the fitted k and L_basic plus `noise_fit`, the fit's columns in CSV, and exit status 2
//! naming the flag for a wrong count or a non-finite target.

use serde_json::Value;
use std::process::{Command, Output};

fn rattlelab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rattlelab"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn preset() -> String {
    format!(
        "{}/scenarios/table2-gearbox.json",
        env!("CARGO_MANIFEST_DIR")
    )
}

const PAPER: &str = "75.49,74.55,77.41,74.94,75.91";

#[test]
fn the_fit_is_reported_with_the_result_computed_with_it() {
    let path = preset();
    let out = rattlelab(&["gearbox", &path, "--fit-noise", PAPER]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let fit = &v["noise_fit"];
    let k = fit["k"].as_f64().unwrap();
    let l = fit["l_basic"].as_f64().unwrap();
    // The result is computed with the fitted constants.
    assert_eq!(v["k"].as_f64().unwrap(), k);
    assert_eq!(v["l_basic"].as_f64().unwrap(), l);
    assert!(k >= 0.0);
    let targets: Vec<f64> = PAPER.split(',').map(|t| t.parse().unwrap()).collect();
    let speeds = v["speeds"].as_array().unwrap();
    let mut squares = 0.0;
    for (e, s) in speeds.iter().enumerate() {
        let total = s["total_db"].as_f64().unwrap();
        assert_eq!(fit["targets_db"][e].as_f64().unwrap(), targets[e]);
        assert_eq!(fit["totals_db"][e].as_f64().unwrap(), total);
        let r = fit["residuals_db"][e].as_f64().unwrap();
        assert!((r - (total - targets[e])).abs() < 1e-12);
        squares += r * r;
        // The floor: L_basic + 10 lg(4 rattling idlers).
        let floor = l + 10.0 * 4f64.log10();
        assert!((s["floor_db"].as_f64().unwrap() - floor).abs() < 1e-12);
    }
    assert!((fit["rms_db"].as_f64().unwrap() - (squares / 5.0).sqrt()).abs() < 1e-12);

    // The same fit in CSV: its columns on every row.
    let out = rattlelab(&["gearbox", &path, "--fit-noise", PAPER, "--csv"]);
    let csv = String::from_utf8(out.stdout).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (target, kc, lc) = (col("target_dB"), col("k_per_Ns"), col("l_basic_dB"));
    for row in lines {
        let cells: Vec<&str> = row.split(',').collect();
        assert_eq!(cells[kc].parse::<f64>().unwrap(), k);
        assert_eq!(cells[lc].parse::<f64>().unwrap(), l);
        let speed: usize = cells[0].parse().unwrap();
        assert_eq!(cells[target].parse::<f64>().unwrap(), targets[speed - 1]);
    }
}

#[test]
fn a_wrong_count_or_a_non_finite_target_exits_2_naming_the_flag() {
    let path = preset();
    for bad in [
        "75,76",
        "75,76,77,78,79,80",
        "75,76,NaN,78,79",
        "75,76,inf,78,79",
    ] {
        let out = rattlelab(&["gearbox", &path, "--fit-noise", bad]);
        assert_eq!(out.status.code(), Some(2), "{bad}");
        assert!(out.stdout.is_empty());
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(err.contains("--fit-noise"), "{bad}: {err}");
    }
    // Not a number at all: the argument parser names the flag, also with exit status 2.
    let out = rattlelab(&["gearbox", &path, "--fit-noise", "75,x,77,78,79"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8(out.stderr)
        .unwrap()
        .contains("--fit-noise"));
    // The fit and the calibration of k alone are alternatives.
    let out = rattlelab(&[
        "gearbox",
        &path,
        "--fit-noise",
        PAPER,
        "--calibrate-k",
        "76",
    ]);
    assert_eq!(out.status.code(), Some(2));
}
