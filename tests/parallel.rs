//! All cores, same answer (issue 16.4): every job that spreads independent runs over the cores
//! (the gearbox's idler runs, the optimisers' populations, the Kriging loop's design, sweeps,
//! maps, basins, run-ups) gives on any number of threads exactly what one thread gives, bit for
//! bit, because the results are collected in index order.

use rattlelab::doc::parse_file;
use rattlelab::model::gearbox::Gearbox;
use rattlelab::noise::gearbox::evaluate;
use rattlelab::optim::gearbox::{run_algorithm, OptimizeFile};
use rattlelab::solver::simulate;
use serde_json::{json, Value};

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a thread pool")
}

/// `f` on 1 thread and on 3: the two results, serialised (which also compares NaN-free floats
/// bit for bit through their shortest round-trip text).
fn on_one_and_three<T: serde::Serialize + Send>(
    f: impl Fn() -> T + Send + Sync,
) -> (String, String) {
    let one = pool(1).install(&f);
    let three = pool(3).install(&f);
    (
        serde_json::to_string(&one).expect("serialises"),
        serde_json::to_string(&three).expect("serialises"),
    )
}

fn short_gearbox() -> Gearbox {
    let mut v: Value =
        serde_json::from_str(rattlelab::doc::presets::GEARBOX_PRESETS[0].1).expect("preset");
    v["run"] = json!({ "transient_periods": 30, "record_periods": 10 });
    Gearbox::from_json(&v.to_string()).expect("valid gearbox")
}

#[test]
fn the_gearbox_evaluation_is_the_same_on_any_thread_count_and_equals_each_idler_run_alone() {
    let g = short_gearbox();
    let (one, three) = on_one_and_three(|| evaluate(&g).expect("evaluates"));
    assert_eq!(one, three);
    // Each idler's largest |I| is exactly that of its own run (the evaluation only distributes
    // the runs, it does not change them).
    let r = evaluate(&g).expect("evaluates");
    for s in &r.speeds {
        for i in &s.idlers {
            let alone = simulate(&g.idler_scenario(i.stage, s.speed)).expect("runs");
            assert_eq!(
                alone.summary.max_abs_intensity.to_bits(),
                i.max_abs_intensity.to_bits()
            );
        }
    }
}

fn optimisation(algorithms: &[&str]) -> rattlelab::optim::gearbox::Optimization {
    let d = json!({
        "gearbox": "table2-gearbox",
        "variables": [
            {"parameter": "stages[3].mass", "lower": 0.1, "upper": 0.4},
            {"parameter": "stages[4].backlash", "lower": 5e-5, "upper": 4e-4}
        ],
        "algorithms": algorithms,
        "budget": 24,
        "seed": 3,
        "run": {"transient_periods": 20, "record_periods": 6}
    });
    let f: OptimizeFile = parse_file(&d.to_string()).expect("parses");
    f.validate().expect("valid")
}

#[test]
fn every_optimiser_gives_the_same_run_on_one_thread_and_on_three() {
    let opt = optimisation(&["de", "sa", "ga", "sbo"]);
    for a in 0..4 {
        let (one, three) =
            on_one_and_three(|| run_algorithm(&opt, a, &mut |_| true).expect("runs"));
        assert_eq!(one, three, "algorithm {a}");
        // The budget holds with batches: never more true evaluations than allowed.
        let r: Value = serde_json::from_str(&one).expect("json");
        assert!(r["evaluations"].as_u64().expect("count") <= 24, "{r}");
    }
}

#[test]
fn a_cancel_inside_a_batch_counts_exactly_the_evaluations_before_it() {
    // The progress callback cancels after the 5th true evaluation, inside DE's initial
    // population (a batch of NP): the run must report 5, as one evaluation after the other did.
    let opt = optimisation(&["de", "ga"]);
    for a in 0..2 {
        let r = run_algorithm(&opt, a, &mut |n| n < 5).expect("runs");
        let v = serde_json::to_value(&r).expect("json");
        assert_eq!(v["status"], "cancelled", "{v}");
        assert_eq!(v["evaluations"], 5, "{v}");
    }
}

#[test]
fn maps_sweeps_basins_and_run_ups_are_the_same_on_any_thread_count() {
    use rattlelab::analysis::sweep::{run_map, run_sweep, MapFile, SweepFile};
    let sweep: SweepFile = parse_file(
        &json!({ "scenario": "table1", "parameter": "backlash", "from": 1e-4, "to": 4e-4,
                 "steps": 9, "direction": "both", "run": { "transient_periods": 30, "record_periods": 10 } })
        .to_string(),
    )
    .expect("parses");
    let sw = sweep.validate().expect("valid");
    let (a, b) = on_one_and_three(|| run_sweep(&sw, &mut |_, _| true).expect("runs"));
    assert_eq!(a, b);
    let map: MapFile = parse_file(
        &json!({ "scenario": "table1",
                 "x": { "parameter": "backlash", "from": 1e-4, "to": 4e-4, "steps": 4 },
                 "y": { "parameter": "drag_force", "from": 0.0, "to": 0.7, "steps": 3 },
                 "run": { "transient_periods": 30, "record_periods": 10 } })
        .to_string(),
    )
    .expect("parses");
    let m = map.validate().expect("valid");
    let (a, b) = on_one_and_three(|| run_map(&m, &mut |_, _| true).expect("runs"));
    assert_eq!(a, b);
    let runup = parse_file::<rattlelab::noise::runup::RunupFile>(
        &json!({ "gearbox": "table2-gearbox",
                 "engine": { "cylinders": 4, "orders": [{ "order": 2, "amplitude_percent": 4 }] },
                 "rpm": { "from": 1000, "to": 2500, "steps": 5 }, "speeds": [1, 5],
                 "run": { "transient_periods": 30, "record_periods": 10 } })
        .to_string(),
    )
    .expect("parses")
    .validate()
    .expect("valid");
    let (a, b) =
        on_one_and_three(|| rattlelab::noise::runup::run(&runup, &mut |_, _| true).expect("runs"));
    assert_eq!(a, b);
}

/// `f` called from outside any pool (the global pool, as the CLI calls it: progress on this
/// thread while the items run without barriers) and from inside a 1-thread pool (in turn):
/// the two results, serialised.
fn outside_and_in_turn<T: serde::Serialize + Send>(
    f: impl Fn() -> T + Send + Sync,
) -> (String, String) {
    let outside = f();
    let in_turn = pool(1).install(&f);
    (
        serde_json::to_string(&outside).expect("serialises"),
        serde_json::to_string(&in_turn).expect("serialises"),
    )
}

#[test]
fn jobs_called_from_outside_the_pool_report_every_item_and_give_the_same_result() {
    use rattlelab::analysis::sweep::{run_map, run_sweep, MapFile, SweepFile};
    let sweep: SweepFile = parse_file(
        &json!({ "scenario": "table1", "parameter": "backlash", "from": 1e-4, "to": 4e-4,
                 "steps": 17, "run": { "transient_periods": 30, "record_periods": 10 } })
        .to_string(),
    )
    .expect("parses");
    let sw = sweep.validate().expect("valid");
    let (a, b) = outside_and_in_turn(|| run_sweep(&sw, &mut |_, _| true).expect("runs"));
    assert_eq!(a, b);
    // Progress counts every value once, up to the total, on the calling thread.
    let mut seen = Vec::new();
    run_sweep(&sw, &mut |done, total| {
        seen.push((done, total));
        true
    })
    .expect("runs");
    assert_eq!(seen, (1..=17).map(|d| (d, 17)).collect::<Vec<_>>());
    // A cancel is an interruption, not a partial result.
    let err = run_sweep(&sw, &mut |done, _| done < 3).expect_err("cancelled");
    assert!(err.to_string().contains("sweep"), "{err}");
    let map: MapFile = parse_file(
        &json!({ "scenario": "table1",
                 "x": { "parameter": "backlash", "from": 1e-4, "to": 4e-4, "steps": 5 },
                 "y": { "parameter": "drag_force", "from": 0.0, "to": 0.7, "steps": 3 },
                 "run": { "transient_periods": 30, "record_periods": 10 } })
        .to_string(),
    )
    .expect("parses");
    let m = map.validate().expect("valid");
    let (a, b) = outside_and_in_turn(|| run_map(&m, &mut |_, _| true).expect("runs"));
    assert_eq!(a, b);
    let g = short_gearbox();
    let (a, b) = outside_and_in_turn(|| evaluate(&g).expect("evaluates"));
    assert_eq!(a, b);
}

#[test]
fn seeds_run_side_by_side_give_the_runs_of_one_after_the_other() {
    use rattlelab::optim::stats::run_seeds;
    let d = json!({
        "gearbox": "table2-gearbox",
        "variables": [
            {"parameter": "stages[3].mass", "lower": 0.1, "upper": 0.4},
            {"parameter": "stages[4].backlash", "lower": 5e-5, "upper": 4e-4}
        ],
        "algorithms": ["de", "sa"],
        "budget": 16,
        "seed": 3,
        "seeds": 3,
        "run": {"transient_periods": 20, "record_periods": 6}
    });
    let f: OptimizeFile = parse_file(&d.to_string()).expect("parses");
    let opt = f.validate().expect("valid");
    // Side by side from outside the pool, with the progress and seed callbacks recorded.
    let mut last = [0_usize; 6];
    let mut done_seeds = Vec::new();
    let side = run_seeds(
        &opt,
        &mut |k, a, n| {
            // Each run's count only grows (its news arrive in order).
            assert!(n > last[k * 2 + a], "seed {k}, algorithm {a}: {n}");
            last[k * 2 + a] = n;
            true
        },
        &mut |k, runs| done_seeds.push((k, runs.len())),
    )
    .expect("runs");
    // Seeds are announced in order, each with its two runs.
    assert_eq!(done_seeds, vec![(0, 2), (1, 2), (2, 2)]);
    assert_eq!(side.runs.len(), 6);
    for (i, r) in side.runs.iter().enumerate() {
        assert_eq!(r.seed, 3 + (i / 2) as u64);
        assert_eq!(r.evaluations, last[i], "run {i}");
    }
    // One after the other (inside a 1-thread pool the seeds run in turn): the same runs.
    let turn = pool(1)
        .install(|| run_seeds(&opt, &mut |_, _, _| true, &mut |_, _| {}))
        .expect("runs");
    assert_eq!(
        serde_json::to_string(&side.runs).expect("json"),
        serde_json::to_string(&turn.runs).expect("json")
    );
    assert_eq!(
        serde_json::to_string(&side.statistics).expect("json"),
        serde_json::to_string(&turn.statistics).expect("json")
    );
}
