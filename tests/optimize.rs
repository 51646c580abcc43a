//! The gearbox design problem and the comparison of the four optimisers on it (paper section
//! 4.2): validation, the objective's consistency with the gearbox evaluation, physics of the
//! optimum's direction (lighter idlers hit more softly), constraints, reproducibility.

use proptest::prelude::*;
use rattlelab::doc::parameter::{PairQuantity, Parameter};
use rattlelab::model::gearbox::Gearbox;
use rattlelab::noise::gearbox::evaluate;
use rattlelab::optim::gearbox::{
    run_comparison, AlgorithmRun, GearboxDesign, OptimizationResult, OptimizeFile,
};
use rattlelab::optim::gearbox::{Algorithm, AlgorithmResult};
use rattlelab::optim::Problem;
use rattlelab::scenario::{parse_file, GEARBOX_PRESETS};
use serde_json::{json, Value};

fn doc(extra: Value) -> Value {
    let mut d = json!({
        "gearbox": "table2-gearbox",
        "variables": [
            {"parameter": "stages[3].mass", "lower": 0.1, "upper": 0.4},
            {"parameter": "stages[4].mass", "lower": 0.1, "upper": 0.4}
        ],
        "budget": 24,
        "seed": 7,
        "run": {"transient_periods": 30, "record_periods": 10}
    });
    for (k, v) in extra.as_object().unwrap() {
        d[k] = v.clone();
    }
    d
}

/// The runs of a comparison, each of which must have finished (none failed or cancelled).
fn done(r: &OptimizationResult) -> Vec<&AlgorithmRun> {
    r.runs
        .iter()
        .map(|a| match a {
            AlgorithmResult::Done(run) => run,
            other => panic!("{:?} did not finish: {other:?}", other.algorithm()),
        })
        .collect()
}

fn validate(
    d: &Value,
) -> Result<rattlelab::optim::gearbox::Optimization, rattlelab::error::ParamError> {
    parse_file::<OptimizeFile>(&d.to_string())?.validate()
}

#[test]
fn bad_documents_name_the_field() {
    let cases = [
        (
            json!({"variables": [{"parameter": "stages[0].stiffness", "lower": 0, "upper": 1}]}),
            "variables[0].parameter",
        ),
        (
            json!({"variables": [{"parameter": "stages[0].mass", "lower": -0.1, "upper": 1}]}),
            "variables[0].lower",
        ),
        (
            json!({"variables": [{"parameter": "stages[0].mass", "lower": 0.3, "upper": 0.2}]}),
            "variables[0].upper",
        ),
        (
            json!({"variables": [{"parameter": "stages[9].mass", "lower": 0.1, "upper": 0.2}]}),
            "stages[9].mass",
        ),
        (
            json!({"variables": [{"parameter": "stages[0].restitution", "lower": 0.5, "upper": 1.5}]}),
            "variables[0].upper",
        ),
        (json!({"algorithms": ["de", "pso"]}), "algorithms[1]"),
        (json!({"budget": 5}), "budget"),
        (
            json!({"constraints": [{"terms": [{"parameter": "stages[0].mass", "coefficient": 1}], "at_most": 1}]}),
            "constraints[0].terms[0].parameter",
        ),
        (json!({"gearbox": "nope"}), "gearbox"),
    ];
    for (extra, field) in cases {
        let e = validate(&doc(extra.clone())).unwrap_err();
        assert_eq!(e.field(), field, "{extra}: {e}");
    }
}

#[test]
fn the_objective_is_the_worst_case_of_the_gearbox_at_the_design() {
    let opt = validate(&doc(json!({}))).unwrap();
    let p = GearboxDesign::new(&opt);
    let x = [0.2, 0.3];
    let g = p.gearbox_at(&x);
    assert_eq!(g.stages()[3].mass(), 0.2);
    assert_eq!(g.stages()[4].mass(), 0.3);
    assert_eq!(p.objective(&x).unwrap(), evaluate(&g).unwrap().worst_db);
    // The base gearbox's own values are the initial design.
    let base: Gearbox = parse_file::<rattlelab::doc::gearbox::GearboxFile>(GEARBOX_PRESETS[0].1)
        .unwrap()
        .validate()
        .unwrap();
    assert_eq!(opt.base().stages()[3].mass(), base.stages()[3].mass());
}

#[test]
fn every_optimiser_stays_in_bounds_within_budget_and_finds_lighter_idlers_quieter() {
    let opt = validate(&doc(json!({}))).unwrap();
    let mut calls = 0;
    let r = run_comparison(&opt, &mut |_, _| {
        calls += 1;
        true
    })
    .unwrap();
    let runs = done(&r);
    assert_eq!(runs.len(), 4);
    assert_eq!(r.variables, vec!["stages[3].mass", "stages[4].mass"]);
    assert_eq!(r.units, vec!["kg", "kg"]);
    assert!(calls <= 4 * 24);
    let corner = |m: f64| {
        let mut g = opt.base().clone();
        Parameter::Stage(3, PairQuantity::Mass).set_gearbox(&mut g, m);
        Parameter::Stage(4, PairQuantity::Mass).set_gearbox(&mut g, m);
        evaluate(&g).unwrap().worst_db
    };
    // Physics: the intensity I = m(1 + r)(ẏ − ẋ⁻) grows with the mass at the same drag force.
    assert!(corner(0.1) < corner(0.4));
    for run in &runs {
        assert!(run.evaluations <= 24, "{:?}", run.algorithm);
        assert!(run.best.x.iter().all(|m| (0.1..=0.4).contains(m)));
        assert_eq!(run.best.totals_db.len(), 5);
        let max = run
            .best
            .totals_db
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        assert_eq!(run.best.worst_db, max);
        let hist = &run.history.points;
        assert!(hist.windows(2).all(|w| w[1].best_f <= w[0].best_f));
    }
    let de = runs.iter().find(|r| r.algorithm == Algorithm::De).unwrap();
    let sbo = runs.iter().find(|r| r.algorithm == Algorithm::Sbo).unwrap();
    assert!(de.best.worst_db < r.initial.worst_db);
    assert!(sbo.best.worst_db < r.initial.worst_db);
    assert!(sbo
        .sbo_steps
        .as_ref()
        .is_some_and(|s| !s.is_empty() || sbo.evaluations <= 24));
}

#[test]
fn a_linear_constraint_is_respected_by_the_best_design() {
    // m₃ + m₄ ≥ 0.6 kg, written −m₃ − m₄ ≤ −0.6: the quiet corner (0.1, 0.1) is infeasible.
    let d = doc(json!({"constraints": [{"terms": [
        {"parameter": "stages[3].mass", "coefficient": -1.0},
        {"parameter": "stages[4].mass", "coefficient": -1.0}], "at_most": -0.6}],
        "algorithms": ["de", "ga"], "budget": 40}));
    let r = run_comparison(&validate(&d).unwrap(), &mut |_, _| true).unwrap();
    for run in done(&r) {
        let sum: f64 = run.best.x.iter().sum();
        assert!(sum >= 0.6 - 1e-9, "{:?}: {sum}", run.algorithm);
        assert_eq!(run.best.violation, 0.0);
    }
}

#[test]
fn the_same_seed_gives_the_same_comparison() {
    let d = doc(json!({"algorithms": ["sa", "sbo"], "budget": 16}));
    let a = run_comparison(&validate(&d).unwrap(), &mut |_, _| true).unwrap();
    let b = run_comparison(&validate(&d).unwrap(), &mut |_, _| true).unwrap();
    assert_eq!(a, b);
}

#[test]
fn cancelling_from_progress_keeps_the_run_so_far() {
    use rattlelab::optim::TerminationReason;
    let opt = validate(&doc(json!({"algorithms": ["de"]}))).unwrap();
    let r = run_comparison(&opt, &mut |_, n| n < 5).unwrap();
    let [AlgorithmResult::Cancelled(de)] = &r.runs[..] else {
        panic!("one cancelled run: {:?}", r.runs);
    };
    assert_eq!(de.termination, TerminationReason::Cancelled);
    assert_eq!(de.evaluations, 5);
    let v = serde_json::to_value(&r.runs[0]).unwrap();
    assert_eq!(v["status"], "cancelled");
}

#[test]
fn the_optimisation_preset_is_valid_and_covers_masses_backlashes_and_h() {
    let (name, text) = rattlelab::optim::gearbox::OPTIMIZE_PRESETS[0];
    let opt = parse_file::<OptimizeFile>(text)
        .unwrap()
        .validate()
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    // X = [m; j; H] as in the paper: five masses, five backlashes, the excitation amplitude.
    assert_eq!(opt.variables().len(), 11);
    assert_eq!(opt.algorithms().len(), 4);
    // The initial design lies inside the bounds, so "before" is a point of the search space.
    for (k, p) in opt.variables().iter().enumerate() {
        let v = p.get_gearbox(opt.base());
        assert!(
            v >= opt.bounds().lower()[k] && v <= opt.bounds().upper()[k],
            "{}: {v}",
            p.path()
        );
    }
}

#[test]
fn a_cancelled_comparison_keeps_the_finished_runs_and_the_partial_one() {
    use rattlelab::optim::gearbox::{run_algorithm, run_comparison};
    use rattlelab::optim::TerminationReason;
    let opt = validate(&doc(json!({"algorithms": ["sa", "de", "ga"]}))).unwrap();
    // Cancel after the 5th true evaluation of the second algorithm (DE).
    let r = run_comparison(&opt, &mut |a, n| a < 1 || n < 5).unwrap();
    assert_eq!(
        r.runs.len(),
        2,
        "the algorithms after the cancelled one do not run"
    );
    let sa = run_algorithm(&opt, 0, &mut |_| true).unwrap();
    assert_eq!(r.runs[0], sa);
    assert!(matches!(sa, AlgorithmResult::Done(_)));
    let de = r.runs[1].run().filter(|_| r.runs[1].cancelled()).unwrap();
    assert_eq!(de.termination, TerminationReason::Cancelled);
    assert_eq!(de.evaluations, 5);
    let last = de.history.points.last().unwrap();
    assert_eq!((last.evaluations, last.best_f), (5, de.best.worst_db));
    assert!(de.best.x.iter().all(|m| (0.1..=0.4).contains(m)));
    // The same cancel through run_algorithm alone gives the same partial run.
    assert_eq!(run_algorithm(&opt, 1, &mut |n| n < 5).unwrap(), r.runs[1]);
}

/// The 20 candidate design variables of the Table 2 gearbox (5 stages × mass, backlash,
/// restitution, drag force), each with bounds inside its valid values.
fn candidates() -> Vec<Value> {
    let kinds = [
        ("mass", 0.1, 0.4),
        ("backlash", 5e-5, 4e-4),
        ("restitution", 0.3, 0.9),
        ("drag_force", 0.1, 1.0),
    ];
    let mut out = Vec::new();
    for (kind, lo, hi) in kinds {
        for i in 0..5 {
            out.push(json!({"parameter": format!("stages[{i}].{kind}"), "lower": lo, "upper": hi}));
        }
    }
    out
}

/// Whether the documented rules (docs/formats.md, "Optimisation") accept `budget` with `d`
/// variables, `algs` algorithms (`sbo` among them or not), the Kriging loop's explicit initial
/// points and `periods` periods per idler run of the 5-stage gearbox (20 idler runs).
fn documented_accepts(
    budget: usize,
    d: usize,
    algs: usize,
    sbo: bool,
    init: Option<usize>,
    periods: u64,
) -> bool {
    use rattlelab::optim::gearbox::{MAX_OPTIMIZATION_WORK, MAX_SBO_BUDGET};
    let work = budget as u64 * algs as u64 * 20 * periods <= MAX_OPTIMIZATION_WORK;
    let init_ok = init.is_none_or(|n| d + 3 <= n && n < budget);
    let sbo_ok = !sbo || (budget <= MAX_SBO_BUDGET && (init.is_some() || budget >= 2 * (d + 3)));
    work && init_ok && sbo_ok
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Over the whole accepted budget range (10 … 100 000), every number of variables and every
    /// set of algorithms: a document is refused (naming `budget` or `sbo.initial_points`) exactly
    /// when the documented limits say so, and once accepted, every algorithm's derived settings
    /// pass that algorithm's own check and its run on a cheap problem with the same bounds spends
    /// at most the budget, every evaluation counted. (The Kriging loop is run for d ≤ 3 only: its
    /// fits on up to 10 d points are slow in a debug build; its settings are checked for all d.)
    #[test]
    fn derived_settings_are_valid_and_keep_to_the_budget(
        budget in prop_oneof![10usize..=100_000, 10usize..=400, Just(20usize), Just(60usize)],
        d in 1usize..=10,
        mask in 1usize..16,
        init in proptest::option::weighted(0.3, 1usize..400),
        periods in prop_oneof![Just(2u64), 2u64..=600],
    ) {
        use rattlelab::optim::FnProblem;
        use std::cell::Cell;
        let names = ["de", "sa", "ga", "sbo"];
        let algs: Vec<&str> = (0..4).filter(|k| mask & (1 << k) != 0).map(|k| names[k]).collect();
        let mut extra = json!({
            "variables": candidates()[..d].to_vec(),
            "algorithms": algs,
            "budget": budget,
            "run": {"transient_periods": periods - 1, "record_periods": 1}
        });
        if let Some(n) = init {
            extra["sbo"] = json!({"initial_points": n});
        }
        let has_sbo = algs.contains(&"sbo");
        let expected = documented_accepts(budget, d, algs.len(), has_sbo, init, periods);
        let opt = match validate(&doc(extra)) {
            Err(e) => {
                prop_assert!(!expected, "refused but documented as accepted: {e}");
                prop_assert!(["budget", "sbo.initial_points"].contains(&e.field()), "{e}");
                return Ok(());
            }
            Ok(opt) => opt,
        };
        prop_assert!(expected, "accepted but documented as refused");
        let settings = opt.settings();
        for &alg in opt.algorithms() {
            prop_assert!(settings.check(alg, d).is_ok(), "{alg:?}: {:?}", settings.check(alg, d));
            if alg == Algorithm::Sbo && d > 3 {
                continue;
            }
            let count = Cell::new(0usize);
            let (lo, hi) = (opt.bounds().lower().to_vec(), opt.bounds().upper().to_vec());
            let problem = FnProblem::new(opt.bounds().clone(), |x: &[f64]| {
                count.set(count.get() + 1);
                x.iter().enumerate().map(|(k, v)| ((v - lo[k]) / (hi[k] - lo[k]) - 0.3).powi(2)).sum()
            });
            let run = settings.run(alg, &problem, &mut |_| true).unwrap();
            prop_assert!(run.result.evaluations <= budget, "{alg:?}: {}", run.result.evaluations);
            prop_assert_eq!(count.get(), run.result.evaluations);
        }
    }
}

#[test]
fn the_genetic_algorithm_runs_at_the_budgets_that_gave_an_odd_population() {
    // Budgets 20 and 60 with 10 variables gave populations ⌊budget / 4⌋ = 5 and 15, which the GA
    // (pairs of parents) refuses; both budgets are accepted, so both must run.
    let preset: Value =
        serde_json::from_str(rattlelab::optim::gearbox::OPTIMIZE_PRESETS[0].1).unwrap();
    for budget in [20, 60] {
        let mut d = preset.clone();
        d["algorithms"] = json!(["ga"]);
        d["budget"] = json!(budget);
        d["run"] = json!({"transient_periods": 4, "record_periods": 2});
        let r = run_comparison(&validate(&d).unwrap(), &mut |_, _| true).unwrap();
        let runs = done(&r);
        assert_eq!(runs.len(), 1);
        assert!(runs[0].evaluations <= budget, "{}", runs[0].evaluations);
        assert!(runs[0].evaluations > 0);
    }
}

/// Designs of which many cannot be evaluated: stage 4's backlash 10–20 nm with restitution near
/// 1 spends the 3000-event budget at most of them, while the gearbox's own design (0.2 mm,
/// r = 0.65) does not.
fn failing_doc() -> Value {
    json!({
        "gearbox": "table2-gearbox",
        "variables": [
            {"parameter": "stages[3].backlash", "lower": 1e-8, "upper": 2e-8},
            {"parameter": "stages[3].restitution", "lower": 0.97, "upper": 0.99}
        ],
        "algorithms": ["de", "ga"],
        "budget": 10,
        "run": {"transient_periods": 30, "record_periods": 10, "max_events": 3000}
    })
}

/// The same with restitution 0.99–0.995 and a 2000-event budget: every design in the box fails
/// (the gearbox's own design still does not).
fn all_failing_doc() -> Value {
    let mut d = failing_doc();
    d["variables"][1] =
        json!({"parameter": "stages[3].restitution", "lower": 0.99, "upper": 0.995});
    d["run"]["max_events"] = json!(2000);
    d
}

#[test]
fn a_design_that_fails_is_scored_infeasible_and_recorded_and_the_run_goes_on() {
    let opt = validate(&failing_doc()).unwrap();
    let r = run_comparison(&opt, &mut |_, _| true).unwrap();
    assert_eq!(r.runs.len(), 2, "both algorithms are reported");
    for (run, alg) in r.runs.iter().zip([Algorithm::De, Algorithm::Ga]) {
        let done = run
            .run()
            .unwrap_or_else(|| panic!("{alg:?} finished: {run:?}"));
        assert_eq!(done.algorithm, alg);
        assert_eq!(
            done.evaluations, 10,
            "the failures used the budget, not ended it"
        );
        assert!(done.failed_evaluations > 0, "{alg:?}: some designs fail");
        assert!(done.failed_evaluations < done.evaluations);
        assert_eq!(done.failures.len(), done.failed_evaluations);
        for f in &done.failures {
            assert_eq!(f.error.kind, "event_budget");
            assert_eq!(f.error.path.as_deref(), Some("run.max_events"));
            assert!(opt.bounds().contains(&f.design));
            assert_ne!(f.design, done.best.x, "a failed design is never the best");
        }
        assert!(done.best.worst_db.is_finite());
        assert_eq!(done.best.violation, 0.0);
    }
}

#[test]
fn an_algorithm_whose_every_design_fails_is_reported_with_its_error_and_the_next_one_runs() {
    let r = run_comparison(&validate(&all_failing_doc()).unwrap(), &mut |_, _| true).unwrap();
    assert_eq!(r.runs.len(), 2, "both algorithms are reported");
    for (run, alg) in r.runs.iter().zip([Algorithm::De, Algorithm::Ga]) {
        let f = run
            .failure()
            .unwrap_or_else(|| panic!("{alg:?} failed: {run:?}"));
        assert_eq!(f.algorithm, alg);
        assert_eq!(f.error.kind, "event_budget");
        assert_eq!(f.error.path.as_deref(), Some("run.max_events"));
        assert_eq!(f.evaluations, 10);
        assert_eq!(f.failed_evaluations, 10);
        let v = serde_json::to_value(run).unwrap();
        assert_eq!(v["status"], "failed");
        assert!(v["error"]["message"]
            .as_str()
            .unwrap()
            .contains("run.max_events"));
    }
}

#[test]
fn the_cli_reports_failed_designs_and_a_failed_algorithm_in_its_output_and_on_stderr() {
    for (doc, status) in [(failing_doc(), "done"), (all_failing_doc(), "failed")] {
        let path = std::env::temp_dir().join(format!(
            "rattlelab-optim-fail-{status}-{}.json",
            std::process::id()
        ));
        std::fs::write(&path, doc.to_string()).unwrap();
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_rattlelab"))
            .arg("optimize")
            .arg(&path)
            .output()
            .unwrap();
        std::fs::remove_file(&path).ok();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{stderr}");
        let v: Value = serde_json::from_slice(&out.stdout).unwrap();
        let runs = v["runs"].as_array().unwrap();
        assert_eq!(runs.len(), 2);
        for (run, alg) in runs.iter().zip(["de", "ga"]) {
            assert_eq!(run["algorithm"], alg);
            assert_eq!(run["status"], status);
            let failures = run["failures"].as_array().unwrap();
            assert!(!failures.is_empty());
            assert_eq!(run["failed_evaluations"], json!(failures.len()));
            assert_eq!(failures[0]["error"]["path"], "run.max_events");
            if status == "failed" {
                assert_eq!(run["error"]["path"], "run.max_events");
                assert!(
                    stderr.contains(&format!("rattlelab: {alg} failed: the event budget")),
                    "{stderr}"
                );
            } else {
                assert!(
                    stderr.contains(&format!(
                        "rattlelab: {alg}: {} of 10 designs failed",
                        failures.len()
                    )),
                    "{stderr}"
                );
            }
        }
    }
}

#[test]
fn work_beyond_the_limit_is_refused_naming_the_budget_and_its_largest_value() {
    use rattlelab::optim::gearbox::{MAX_OPTIMIZATION_WORK, MAX_SBO_BUDGET};
    // One algorithm, 20 idler runs per evaluation, 600 periods per run.
    let periods = json!({"transient_periods": 500, "record_periods": 100});
    let largest = (MAX_OPTIMIZATION_WORK / (20 * 600)) as usize;
    let d = |budget: usize| doc(json!({"algorithms": ["de"], "budget": budget, "run": periods}));
    let opt = validate(&d(largest)).unwrap();
    assert!(opt.work_estimate() <= MAX_OPTIMIZATION_WORK);
    assert_eq!(opt.work_estimate(), largest as u64 * 20 * 600);
    let e = validate(&d(largest + 1)).unwrap_err();
    assert_eq!(e.field(), "budget");
    let detail = e.detail();
    assert_eq!(detail.upper, Some(largest as f64));
    assert!(e.to_string().contains("work limit"), "{e}");
    // The Kriging loop: at most its own largest budget, and at least 2 (d + 3) without
    // sbo.initial_points.
    let small = json!({"transient_periods": 1, "record_periods": 1});
    let sbo = |budget: usize| doc(json!({"algorithms": ["sbo"], "budget": budget, "run": small}));
    assert!(validate(&sbo(MAX_SBO_BUDGET)).is_ok());
    let e = validate(&sbo(MAX_SBO_BUDGET + 1)).unwrap_err();
    assert_eq!(
        (e.field(), e.detail().upper),
        ("budget", Some(MAX_SBO_BUDGET as f64))
    );
    // d = 2: 2 (d + 3) = 10 is the smallest budget anyway; with 5 variables it is 16.
    let five = json!({"variables": candidates()[..5].to_vec(), "algorithms": ["sbo"], "budget": 15, "run": small});
    let e = validate(&doc(five)).unwrap_err();
    assert_eq!((e.field(), e.detail().lower), ("budget", Some(16.0)));
    assert!(
        e.to_string().contains("a whole number from 16 to 300"),
        "{e}"
    );
}

#[test]
fn the_convergence_chart_lists_a_failed_algorithm_as_failed() {
    let r = run_comparison(&validate(&all_failing_doc()).unwrap(), &mut |_, _| true).unwrap();
    let data = json!({ "initial_db": r.initial.worst_db, "runs": r.runs });
    let data: rattlelab::chart::ConvergenceData = serde_json::from_value(data).unwrap();
    let svg = rattlelab::chart::convergence_svg(&data, 800, 400).unwrap();
    assert!(
        svg.contains("DE: failed") && svg.contains("GA: failed"),
        "{svg}"
    );
}
