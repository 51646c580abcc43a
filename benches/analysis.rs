//! Wall time of the analysis workloads: bifurcation diagrams and the gearbox's Y_r.
//!
//! - Issue "Nonlinear analysis": a bifurcation diagram of 400 backlash values (0.01–0.4 mm, cold
//!   starts) × (200 transient + 100 recorded) periods, on the Table 1 preset (the page
//!   benchmark's document, `tests/e2e/bench-bifurcation.mjs`) and on the `sweep-backlash` preset
//!   (drag 0.1 N: more impacts). Timed on one core (a sequential loop over `sweep_point`, what
//!   one page worker does for its share) and on all cores (`run_sweep`, rayon). Target: < 1 s
//!   natively on one core.
//! - Issue "Gearbox": one evaluation of Y_r for the Table 2 preset (`scenarios/table2-gearbox.json`,
//!   5 speeds, 200 + 100 periods per idler) with `noise::gearbox::evaluate`, on one core (it runs
//!   its distinct idler simulations in turn). Target: < 20 ms. Also timed by criterion
//!   (`cargo bench -p rattlelab-bench --bench analysis -- gearbox/`).
//!
//! Each workload: one warm-up, then single runs until at least `min_runs` runs and `min_secs`
//! seconds; the best run (least disturbed by other work on the shared machine) and the median
//! are written to `target/bench-results/analysis.json` (or `$BENCH_RESULTS_DIR/analysis.json`).
//! `BENCH_ANALYSIS_SKIP_TIMING=1` runs the criterion group only.

use criterion::{criterion_group, criterion_main, Criterion};
use rattlelab::analysis::sweep::{run_sweep, sweep_point, Sweep, SweepFile, SWEEP_PRESETS};
use rattlelab::model::gearbox::Gearbox;
use rattlelab::noise::gearbox::evaluate;
use serde_json::{json, Value};
use std::hint::black_box;
use std::time::{Duration, Instant};

/// Seconds of `run`, timed as single runs after one warm-up: `(best, median, runs)`.
fn seconds(min_runs: usize, min_secs: f64, mut run: impl FnMut()) -> (f64, f64, usize) {
    run();
    let start = Instant::now();
    let mut t = Vec::new();
    while t.len() < min_runs || start.elapsed().as_secs_f64() < min_secs {
        let t0 = Instant::now();
        run();
        t.push(t0.elapsed().as_secs_f64());
    }
    t.sort_by(f64::total_cmp);
    (t[0], t[t.len() / 2], t.len())
}

/// The page benchmark's document: Table 1, backlash 0.01–0.4 mm, 400 values, cold, 200 + 100.
fn table1_sweep() -> Sweep {
    let doc = json!({
        "scenario": "table1",
        "parameter": "backlash",
        "from": 1e-5,
        "to": 4e-4,
        "steps": 400,
        "start": "cold",
        "direction": "forward",
        "run": { "transient_periods": 200, "record_periods": 100 }
    });
    parse_sweep(&doc.to_string())
}

/// The `sweep-backlash` preset as shipped (same range, steps, start and run; drag 0.1 N).
fn backlash_preset_sweep() -> Sweep {
    let text = SWEEP_PRESETS
        .iter()
        .find(|(n, _)| *n == "sweep-backlash")
        .expect("the sweep-backlash preset exists")
        .1;
    parse_sweep(text)
}

fn parse_sweep(text: &str) -> Sweep {
    let file: SweepFile = serde_json::from_str(text).expect("the sweep document parses");
    file.validate().expect("the sweep document validates")
}

fn table2() -> Gearbox {
    Gearbox::from_json(include_str!("../scenarios/table2-gearbox.json"))
        .expect("the Table 2 gearbox preset validates")
}

/// Times one sweep on one core and on all cores; checks that both give the same points.
fn time_sweep(name: &str, sw: &Sweep) -> Value {
    let n = sw.values().len();
    let periods =
        u64::from(sw.base().run().transient_periods) + u64::from(sw.base().run().record_periods);
    let sequential = || -> Vec<_> {
        (0..n)
            .map(|i| sweep_point(sw, i).expect("the sweep point runs"))
            .collect()
    };
    let reference = sequential();
    let all = run_sweep(sw, &mut |_, _| true).expect("the sweep runs");
    assert_eq!(
        all.branches[0].points, reference,
        "run_sweep and sweep_point agree"
    );
    let recorded_impacts: usize = reference.iter().map(|p| p.intensity.len()).sum();
    let (one_best, one_median, one_runs) = seconds(3, 4.0, || {
        black_box(sequential());
    });
    let (all_best, all_median, all_runs) = seconds(3, 3.0, || {
        black_box(run_sweep(black_box(sw), &mut |_, _| true).expect("the sweep runs"));
    });
    let threads = rayon::current_num_threads();
    println!(
        "bifurcation {name}: {n} values × {periods} periods: one core {one_best:.3} s \
         (median {one_median:.3}, {one_runs} runs); all {threads} cores {all_best:.3} s \
         (median {all_median:.3}, {all_runs} runs); {recorded_impacts} recorded impacts"
    );
    json!({
        "values": n,
        "periods_per_value": periods,
        "recorded_impacts": recorded_impacts,
        "one_core_s": one_best,
        "one_core_median_s": one_median,
        "one_core_runs": one_runs,
        "all_cores_s": all_best,
        "all_cores_median_s": all_median,
        "all_cores_runs": all_runs,
        "threads": threads,
    })
}

fn timing() {
    if std::env::var("BENCH_ANALYSIS_SKIP_TIMING").is_ok_and(|v| v == "1") {
        return;
    }
    let table1 = time_sweep("table1", &table1_sweep());
    let backlash = time_sweep("sweep-backlash", &backlash_preset_sweep());

    let g = table2();
    let r = evaluate(&g).expect("the gearbox evaluates");
    let (best, median, runs) = seconds(10, 3.0, || {
        black_box(evaluate(black_box(&g)).expect("the gearbox evaluates"));
    });
    let periods = u64::from(g.run().transient_periods) + u64::from(g.run().record_periods);
    println!(
        "gearbox table2: Y_r {:.2} dB, {} distinct idler runs × {periods} periods: {:.2} ms \
         (median {:.2}, {runs} runs)",
        r.worst_db,
        r.simulations,
        best * 1e3,
        median * 1e3
    );
    let out = json!({
        "bifurcation_table1": table1,
        "bifurcation_sweep_backlash": backlash,
        "gearbox_table2": {
            "worst_db": r.worst_db,
            "simulations": r.simulations,
            "periods_per_simulation": periods,
            "seconds": best,
            "median_seconds": median,
            "runs": runs,
        },
    });
    let dir = std::env::var("BENCH_RESULTS_DIR").unwrap_or_else(|_| {
        // The workspace root's target/ (this crate lives in benches/).
        concat!(env!("CARGO_MANIFEST_DIR"), "/../target/bench-results").to_string()
    });
    std::fs::create_dir_all(&dir).expect("results directory can be created");
    let path = format!("{dir}/analysis.json");
    std::fs::write(
        &path,
        serde_json::to_string_pretty(&out).expect("serialises"),
    )
    .expect("results can be written");
    println!("wrote {path}");
}

fn gearbox(c: &mut Criterion) {
    timing();
    let g = table2();
    let mut group = c.benchmark_group("gearbox");
    group
        .sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    group.bench_function("table2_preset", |b| {
        b.iter(|| evaluate(black_box(&g)).expect("the gearbox evaluates"))
    });
    group.finish();
}

criterion_group!(benches, gearbox);
criterion_main!(benches);
