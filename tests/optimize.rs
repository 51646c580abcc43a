//! The gearbox design problem and the comparison of the four optimisers on it (paper section
//! 4.2): validation, the objective's consistency with the gearbox evaluation, physics of the
//! optimum's direction (lighter idlers hit more softly), constraints, reproducibility.

use rattlelab::doc::parameter::{PairQuantity, Parameter};
use rattlelab::model::gearbox::Gearbox;
use rattlelab::noise::gearbox::evaluate;
use rattlelab::optim::gearbox::{run_optimization, Algorithm, GearboxDesign, OptimizeFile};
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
    let r = run_optimization(&opt, &mut |_, _| {
        calls += 1;
        true
    })
    .unwrap();
    assert_eq!(r.runs.len(), 4);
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
    for run in &r.runs {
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
    let de = r
        .runs
        .iter()
        .find(|r| r.algorithm == Algorithm::De)
        .unwrap();
    let sbo = r
        .runs
        .iter()
        .find(|r| r.algorithm == Algorithm::Sbo)
        .unwrap();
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
    let r = run_optimization(&validate(&d).unwrap(), &mut |_, _| true).unwrap();
    for run in &r.runs {
        let sum: f64 = run.best.x.iter().sum();
        assert!(sum >= 0.6 - 1e-9, "{:?}: {sum}", run.algorithm);
        assert_eq!(run.best.violation, 0.0);
    }
}

#[test]
fn the_same_seed_gives_the_same_comparison() {
    let d = doc(json!({"algorithms": ["sa", "sbo"], "budget": 16}));
    let a = run_optimization(&validate(&d).unwrap(), &mut |_, _| true).unwrap();
    let b = run_optimization(&validate(&d).unwrap(), &mut |_, _| true).unwrap();
    assert_eq!(a, b);
}

#[test]
fn cancelling_from_progress_stops_with_a_clear_error() {
    let opt = validate(&doc(json!({"algorithms": ["de"]}))).unwrap();
    let e = run_optimization(&opt, &mut |_, n| n < 5).unwrap_err();
    assert!(e.to_string().contains("optimisation was cancelled"), "{e}");
}

#[test]
fn the_optimisation_preset_is_valid_and_covers_masses_and_backlashes_of_every_stage() {
    let (name, text) = rattlelab::optim::gearbox::OPTIMIZE_PRESETS[0];
    let opt = parse_file::<OptimizeFile>(text)
        .unwrap()
        .validate()
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    assert_eq!(opt.variables().len(), 10);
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
    let de = &r.runs[1];
    assert_eq!(de.termination, TerminationReason::Cancelled);
    assert_eq!(de.evaluations, 5);
    let last = de.history.points.last().unwrap();
    assert_eq!((last.evaluations, last.best_f), (5, de.best.worst_db));
    assert!(de.best.x.iter().all(|m| (0.1..=0.4).contains(m)));
    // The same cancel through run_algorithm alone gives the same partial run.
    assert_eq!(&run_algorithm(&opt, 1, &mut |n| n < 5).unwrap(), de);
}
