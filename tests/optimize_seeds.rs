//! The comparison over seeds (docs/formats.md, "Optimisation", `seeds` and `statistics`): the
//! seeds are `seed, seed + 1, …`, `--seeds` overrides the document, the statistics are the
//! quantiles of the per-seed results, and the work limits count the seeds. Small documents
//! (2 variables, a tiny budget, few periods) keep it fast.

use rattlelab::optim::gearbox::{run_algorithm, OptimizeFile, MAX_OPTIMIZATION_WORK};
use rattlelab::optim::stats::{grid, run_seeds, SeedRun};
use serde_json::{json, Value};
use std::process::{Command, Output};

fn doc(extra: Value) -> Value {
    let mut d = json!({
        "gearbox": "table2-gearbox",
        "variables": [
            {"parameter": "stages[3].mass", "lower": 0.1, "upper": 0.4},
            {"parameter": "stages[4].backlash", "lower": 5e-5, "upper": 4e-4}
        ],
        "algorithms": ["de", "sa", "ga"],
        "budget": 12,
        "seed": 7,
        "seeds": 2,
        "run": {"transient_periods": 20, "record_periods": 6}
    });
    for (k, v) in extra.as_object().unwrap() {
        d[k] = v.clone();
    }
    d
}

fn cli(args: &[&str], d: &Value) -> Output {
    let path = std::env::temp_dir().join(format!(
        "rattlelab-seeds-{}-{}.json",
        std::process::id(),
        args.join("_").replace('-', "")
    ));
    std::fs::write(&path, d.to_string()).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_rattlelab"))
        .arg("optimize")
        .arg(&path)
        .args(args)
        .output()
        .unwrap();
    std::fs::remove_file(&path).ok();
    out
}

fn median_of_three(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[1]
}

#[test]
fn the_seeds_flag_overrides_the_document_and_the_statistics_are_the_quantiles_of_the_seeds() {
    let out = cli(&["--seeds", "3"], &doc(json!({})));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    // One progress line per finished seed.
    for (k, seed) in [7, 8, 9].iter().enumerate() {
        assert!(
            stderr.contains(&format!("seed {seed} ({}/3)", k + 1)),
            "{stderr}"
        );
    }
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["seeds"], 3);
    assert!(v["initial_points"].as_str().unwrap().starts_with("shared"));
    let s = &v["statistics"];
    assert_eq!(s["seeds"], json!([7, 8, 9]));
    assert_eq!(s["evaluations"], json!(grid(12)));
    let seed_runs = v["seed_runs"].as_array().unwrap();
    assert_eq!(seed_runs.len(), 9);
    for a in s["algorithms"].as_array().unwrap() {
        let name = a["algorithm"].as_str().unwrap();
        assert_eq!(a["runs"], 3, "{name}");
        let finals: Vec<f64> = seed_runs
            .iter()
            .filter(|r| r["algorithm"] == name)
            .map(|r| r["best_db"].as_f64().unwrap())
            .collect();
        // Three values: the median is the middle one, the quartiles lie between the extremes.
        let f = &a["final"];
        assert_eq!(
            f["median"].as_f64().unwrap(),
            median_of_three(finals.clone())
        );
        let (q1, q3) = (f["q1"].as_f64().unwrap(), f["q3"].as_f64().unwrap());
        let lo = finals.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = finals.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        assert!(
            lo <= q1 && q1 <= f["median"].as_f64().unwrap() && q3 <= hi,
            "{f}"
        );
        // The best so far never rises, and at the budget it is the final best.
        let med: Vec<f64> = a["median"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(Value::as_f64)
            .collect();
        assert!(med.windows(2).all(|w| w[1] <= w[0]), "{name}: {med:?}");
        assert_eq!(
            *med.last().unwrap(),
            f["median"].as_f64().unwrap(),
            "{name}"
        );
    }
    for p in s["pairs"].as_array().unwrap() {
        let n = ["a_better", "b_better", "ties"].map(|k| p[k].as_u64().unwrap());
        assert_eq!(n.iter().sum::<u64>(), 3, "{p}");
        assert_eq!(p["seeds"], 3);
    }
    // The first seed's comparison is the usual `runs`.
    assert_eq!(v["runs"].as_array().unwrap().len(), 3);
}

#[test]
fn the_bands_csv_has_a_row_per_algorithm_and_grid_count_and_bad_seeds_exit_2() {
    let out = cli(
        &["--bands-csv", "--seeds", "2"],
        &doc(json!({"algorithms": ["de", "ga"]})),
    );
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("algorithm,evaluations,runs,median_dB,q1_dB,q3_dB")
    );
    assert_eq!(lines.count(), 2 * grid(12).len() + 2);
    assert!(
        text.contains("\nde,final,2,") && text.contains("\nga,12,2,"),
        "{text}"
    );
    for bad in ["0", "2.5", "1001"] {
        let out = cli(&["--seeds", bad], &doc(json!({})));
        assert_eq!(out.status.code(), Some(2), "{bad}");
        assert!(out.stdout.is_empty());
        assert!(
            String::from_utf8_lossy(&out.stderr).contains("seeds"),
            "{bad}"
        );
    }
}

#[test]
fn each_seed_is_the_document_run_with_seed_plus_its_index() {
    let file: OptimizeFile = serde_json::from_value(doc(json!({"seeds": 3}))).unwrap();
    let opt = file.validate().unwrap();
    let mut finished = Vec::new();
    let r = run_seeds(&opt, &mut |_, _, _| true, &mut |k, runs| {
        finished.push((k, runs.len()))
    })
    .unwrap();
    assert_eq!(finished, vec![(0, 3), (1, 3), (2, 3)]);
    for (k, seed) in [7u64, 8, 9].into_iter().enumerate() {
        let one = opt.with_seed(seed);
        for a in 0..3 {
            let alone = run_algorithm(&one, a, &mut |_| true).unwrap();
            assert_eq!(
                r.runs[3 * k + a],
                SeedRun::of(seed, &alone),
                "seed {seed}, {a}"
            );
        }
    }
}

#[test]
fn the_work_limit_counts_the_seeds_and_names_them() {
    // One algorithm, 20 idler runs per evaluation, 600 periods per run, budget 100.
    let periods = json!({"transient_periods": 500, "record_periods": 100});
    let largest = MAX_OPTIMIZATION_WORK / (100 * 20 * 600);
    let d = |seeds: u64| {
        doc(json!({"algorithms": ["de"], "budget": 100, "seeds": seeds, "run": periods}))
    };
    let ok: OptimizeFile = serde_json::from_value(d(largest)).unwrap();
    let opt = ok.validate().unwrap();
    assert_eq!(opt.work_estimate(), largest * 100 * 20 * 600);
    let bad: OptimizeFile = serde_json::from_value(d(largest + 1)).unwrap();
    let e = bad.validate().unwrap_err();
    assert_eq!(
        (e.field(), e.detail().upper),
        ("seeds", Some(largest as f64))
    );
}
