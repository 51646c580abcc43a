//! Optimisers against problems with known answers.

use proptest::prelude::*;
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;
use rattlelab::optim::functions::{TestProblem, BRANIN_MIN};
use rattlelab::optim::{
    Bounds, DifferentialEvolution, Evaluation, EvaluationLog, FnProblem, GeneticAlgorithm, Infill,
    Observer, OptimResult, Problem, Progress, SboResult, SimulatedAnnealing, State, Stopping,
    Strategy, SurrogateOptimizer, TerminationReason,
};
use rattlelab::surrogate::{KrigingParams, Trend};
use rattlelab::Error;
use std::cell::RefCell;
use std::ops::ControlFlow;

fn stop(evals: usize, target: Option<f64>) -> Stopping {
    Stopping {
        max_evaluations: evals,
        max_iterations: usize::MAX,
        target,
        ..Stopping::default()
    }
}

/// Runs the three algorithms with one budget and target.
fn all_three(
    p: &impl Problem,
    evals: usize,
    target: Option<f64>,
    seed: u64,
) -> [(&'static str, OptimResult); 3] {
    [
        (
            "DE",
            DifferentialEvolution::new()
                .stopping(stop(evals, target))
                .seed(seed)
                .minimize(p)
                .unwrap(),
        ),
        (
            "SA",
            SimulatedAnnealing::new()
                .stopping(stop(evals, target))
                .seed(seed)
                .minimize(p)
                .unwrap(),
        ),
        (
            "GA",
            GeneticAlgorithm::new()
                .stopping(stop(evals, target))
                .seed(seed)
                .minimize(p)
                .unwrap(),
        ),
    ]
}

/// Records every point the optimiser asks for.
struct Recording<P> {
    inner: P,
    seen: RefCell<Vec<Vec<f64>>>,
}

impl<P: Problem> Problem for Recording<P> {
    fn bounds(&self) -> &Bounds {
        self.inner.bounds()
    }
    fn objective(&self, x: &[f64]) -> rattlelab::Result<f64> {
        self.seen.borrow_mut().push(x.to_vec());
        self.inner.objective(x)
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]
    #[test]
    fn every_evaluated_point_is_inside_the_bounds(
        seed in 0u64..1000,
        lo in prop::collection::vec(-10.0f64..5.0, 3),
        width in prop::collection::vec(0.01f64..20.0, 3),
    ) {
        let hi: Vec<f64> = lo.iter().zip(&width).map(|(l, w)| l + w).collect();
        let bounds = Bounds::new(lo, hi).unwrap();
        // Minimum far outside the box, so every algorithm presses against the bounds.
        let p = Recording {
            inner: FnProblem::new(bounds.clone(), |x: &[f64]| {
                x.iter().map(|v| (v - 100.0).powi(2)).sum()
            }),
            seen: RefCell::new(Vec::new()),
        };
        let strategies = [Strategy::Rand1, Strategy::Best1, Strategy::CurrentToPBest1 { p: 0.1 }];
        for s in strategies {
            DifferentialEvolution::new().strategy(s).adaptive(
                if s == Strategy::Rand1 { None } else { Some(0.1) },
            ).stopping(stop(300, None)).seed(seed).minimize(&p).unwrap();
        }
        SimulatedAnnealing::new().stopping(stop(300, None)).seed(seed).minimize(&p).unwrap();
        GeneticAlgorithm::new().stopping(stop(300, None)).seed(seed).minimize(&p).unwrap();
        for x in p.seen.borrow().iter() {
            prop_assert!(bounds.contains(x), "{x:?} outside {bounds:?}");
        }
    }
}

#[test]
fn same_seed_same_history_other_seed_other_history() {
    let p = TestProblem::rastrigin(3);
    for seed in [1, 2] {
        let a = all_three(&p, 2000, None, seed);
        let b = all_three(&p, 2000, None, seed);
        assert_eq!(a, b);
    }
    let a = all_three(&p, 2000, None, 1);
    let b = all_three(&p, 2000, None, 2);
    for i in 0..3 {
        assert_ne!(a[i].1.history, b[i].1.history, "{}", a[i].0);
    }
}

#[test]
fn budgets_are_respected_and_histories_monotone() {
    let p = TestProblem::rastrigin(4);
    for (name, r) in all_three(&p, 1234, None, 5) {
        assert_eq!(r.termination, TerminationReason::MaxEvaluations, "{name}");
        assert!(r.evaluations <= 1234, "{name}");
        let h = r.history.best_by_evaluations();
        assert!(
            h.windows(2).all(|w| w[1].1 <= w[0].1 && w[1].0 >= w[0].0),
            "{name}"
        );
        assert_eq!(h.last().unwrap().1, r.best.f);
    }
}

#[test]
fn differential_evolution_finds_known_optima() {
    // DE/rand/1 (the paper's variant, F = 0.7, CR = 0.9) on sphere 5-D, Rosenbrock 2-D and
    // Branin; JADE (current-to-pbest/1, adaptive) on Rosenbrock 5-D, whose curved valley
    // DE/rand/1 with CR = 0.9 follows slowly.
    let de = DifferentialEvolution::new();
    let r = de
        .clone()
        .stopping(stop(30_000, Some(1e-8)))
        .minimize(&TestProblem::sphere(5))
        .unwrap();
    assert!(r.best.f <= 1e-8, "sphere {}", r.best.f);
    let r = de
        .clone()
        .stopping(stop(20_000, Some(1e-8)))
        .minimize(&TestProblem::rosenbrock(2))
        .unwrap();
    assert!(r.best.f <= 1e-8, "rosenbrock 2 {}", r.best.f);
    assert!((r.best.x[0] - 1.0).abs() < 1e-3 && (r.best.x[1] - 1.0).abs() < 1e-3);
    let r = DifferentialEvolution::new()
        .population(50)
        .strategy(Strategy::CurrentToPBest1 { p: 0.1 })
        .adaptive(Some(0.1))
        .f(0.5)
        .cr(0.5)
        .stopping(stop(100_000, Some(1e-8)))
        .minimize(&TestProblem::rosenbrock(5))
        .unwrap();
    assert!(r.best.f <= 1e-8, "rosenbrock 5 {}", r.best.f);
    let r = de
        .stopping(stop(5_000, Some(BRANIN_MIN + 1e-6)))
        .minimize(&TestProblem::branin())
        .unwrap();
    assert!(r.best.f - BRANIN_MIN <= 1e-6, "branin {}", r.best.f);
}

#[test]
fn annealing_and_ga_find_known_optima_to_looser_tolerances() {
    // SA and GA have no fast final convergence (random steps, mutation noise): the stated
    // tolerances are 1e-3 on sphere 5-D and Branin, 1e-2 on Rosenbrock 2-D, 1.0 on Rosenbrock
    // 5-D (well inside its valley floor, starting values in the box are ~1e5), 20 000 evaluations.
    let cases: [(TestProblem, f64); 4] = [
        (TestProblem::sphere(5), 1e-3),
        (TestProblem::rosenbrock(2), 1e-2),
        (TestProblem::rosenbrock(5), 1.0),
        (TestProblem::branin(), 1e-3),
    ];
    for (p, tol) in &cases {
        let target = Some(p.optimum + tol);
        let sa = SimulatedAnnealing::new()
            .stopping(stop(20_000, target))
            .seed(3)
            .minimize(p)
            .unwrap();
        let ga = GeneticAlgorithm::new()
            .stopping(stop(20_000, target))
            .seed(3)
            .minimize(p)
            .unwrap();
        eprintln!(
            "optimum {}: SA {} ({} evals), GA {} ({} evals)",
            p.optimum, sa.best.f, sa.evaluations, ga.best.f, ga.evaluations
        );
        assert!(
            sa.best.f - p.optimum <= *tol,
            "SA {} vs {}",
            sa.best.f,
            p.optimum
        );
        assert!(
            ga.best.f - p.optimum <= *tol,
            "GA {} vs {}",
            ga.best.f,
            p.optimum
        );
    }
}

#[test]
fn de_rejects_f_and_cr_outside_the_papers_ranges() {
    let p = TestProblem::sphere(2);
    for (de, field) in [
        (DifferentialEvolution::new().f(0.4), "de.f"),
        (DifferentialEvolution::new().f(1.01), "de.f"),
        (DifferentialEvolution::new().cr(0.84), "de.cr"),
        (DifferentialEvolution::new().cr(1.2), "de.cr"),
        (DifferentialEvolution::new().f(f64::NAN), "de.f"),
        (DifferentialEvolution::new().population(3), "de.population"),
    ] {
        match de.minimize(&p) {
            Err(Error::Param(e)) => {
                assert_eq!(e.field(), field);
                assert!(e.to_string().contains(field));
            }
            other => panic!("{field}: {other:?}"),
        }
    }
    // Other strategies have wider ranges.
    assert!(DifferentialEvolution::new()
        .strategy(Strategy::Best1)
        .f(0.4)
        .cr(0.3)
        .stopping(stop(100, None))
        .minimize(&p)
        .is_ok());
}

#[test]
fn constraints_keep_the_best_feasible_point() {
    // min x₁² + x₂² subject to x₁ + x₂ ≥ 1 on [−2, 2]²: the answer is (½, ½) with f = ½ (the
    // unconstrained minimum 0 at the origin is infeasible).
    let p = FnProblem::with_constraints(
        Bounds::new(vec![-2.0, -2.0], vec![2.0, 2.0]).unwrap(),
        |x: &[f64]| x[0] * x[0] + x[1] * x[1],
        |x: &[f64]| vec![1.0 - x[0] - x[1]],
    );
    for ((name, r), tol) in all_three(&p, 6000, None, 11)
        .into_iter()
        .zip([1e-6, 1e-2, 1e-2])
    {
        assert!(r.best.feasible(), "{name}: violation {}", r.best.violation);
        assert!((r.best.f - 0.5).abs() <= tol, "{name}: {}", r.best.f);
        assert!(
            (r.best.x[0] - 0.5).abs() <= 0.1 && (r.best.x[1] - 0.5).abs() <= 0.1,
            "{name}"
        );
    }
}

#[test]
fn surrogate_loop_finds_the_branin_optimum_within_60_evaluations() {
    // EGO on Branin: Jones et al. (1998) report reaching 1 % of the optimum in about 30 true
    // evaluations from a 21-point design; here: 20 points, EI infill, at most 60 evaluations.
    // The 1 % target is 0.004 in a range of about 300 over the box: a stopping fraction above
    // 0.004/300 ≈ 1.3e-5 may stop the loop before it is reachable, so the fraction is 1e-5.
    // Matérn 5/2: the Gaussian correlation is overconfident here (its predicted standard
    // deviations are below its leave-one-out errors), so its EI vanishes too early.
    let r = SurrogateOptimizer::new()
        .initial_points(Some(20))
        .max_evaluations(60)
        .infill(Infill::ExpectedImprovement)
        .stop_ei_fraction(1e-5)
        .kriging(KrigingParams::new().correlation(rattlelab::surrogate::Correlation::Matern52))
        .seed(1)
        .minimize(&TestProblem::branin())
        .unwrap();
    eprintln!(
        "SBO: best {} after {} evaluations, {:?}, initial best {}, last fit {:?}",
        r.best.f, r.evaluations, r.termination, r.initial_best.f, r.fit
    );
    assert!(r.evaluations <= 60);
    assert!(r.best.f <= 1.01 * BRANIN_MIN, "best {}", r.best.f);
    assert!(r.best.f <= r.initial_best.f);
    let fit = r.fit.as_ref().unwrap();
    match r.termination {
        // The rule: the largest EI found is at most 1e-5 of the observed range.
        TerminationReason::ToleranceReached => {
            assert!(fit.expected_improvement <= fit.threshold, "{fit:?}")
        }
        TerminationReason::MaxEvaluations => assert_eq!(r.evaluations, 60),
        other => panic!("{other:?}"),
    }
    // Every step is reported, and the best so far never gets worse.
    assert_eq!(r.steps.len(), r.evaluations - 20);
    assert!(r.steps.windows(2).all(|w| w[1].best.f <= w[0].best.f));
    // The fitted hyperparameters are reported, inside the search box [0.01, 5].
    for s in &r.steps {
        assert_eq!(s.length_scales.len(), 2);
        assert!(s.length_scales.iter().all(|l| (0.01..=5.0).contains(l)));
        assert!(s.nugget >= 1e-10 && s.loo_rmse.is_finite() && s.expected_improvement >= 0.0);
    }
}

#[test]
fn surrogate_loop_stops_where_expected_improvement_provably_vanishes() {
    // y = 3 + 2 x₀ + x₁ on [0, 1]² with a linear trend: the generalised least squares fit is
    // exact, σ̂² = 0 up to rounding, so EI(x) = max(y* − y(x), 0); once the corner (0, 0)
    // (y = 3) is the incumbent, EI vanishes everywhere and the rule must stop the loop long
    // before its budget, with the remaining gap y* − 3 at most the threshold.
    let bounds = Bounds::new(vec![0.0, 0.0], vec![1.0, 1.0]).unwrap();
    let p = FnProblem::new(bounds, |x: &[f64]| 3.0 + 2.0 * x[0] + x[1]);
    let sbo = SurrogateOptimizer::new()
        .initial_points(Some(5))
        .max_evaluations(40)
        .kriging(KrigingParams::new().trend(Trend::Linear))
        .seed(2);
    let r = sbo.minimize(&p).unwrap();
    assert_eq!(r.termination, TerminationReason::ToleranceReached, "{r:?}");
    assert!(r.evaluations < 15, "{} evaluations", r.evaluations);
    let fit = r.fit.as_ref().unwrap();
    assert!(fit.expected_improvement <= fit.threshold, "{fit:?}");
    // Threshold = 1e-4 × observed range (≤ 3, the range of y over the box).
    assert!(fit.threshold > 0.0 && fit.threshold <= 3e-4, "{fit:?}");
    assert!(r.best.f - 3.0 <= fit.threshold + 1e-9, "best {}", r.best.f);
    // Same seed, same result.
    assert_eq!(r, sbo.minimize(&p).unwrap());
}

#[test]
fn surrogate_loop_without_the_ei_rule_spends_its_budget_and_is_reproducible() {
    let p = TestProblem::sphere(2);
    for infill in [Infill::ExpectedImprovement, Infill::Mean] {
        let sbo = SurrogateOptimizer::new()
            .initial_points(Some(8))
            .seed(4)
            .infill(infill)
            .max_evaluations(14)
            .stop_ei_fraction(0.0);
        let r = sbo.minimize(&p).unwrap();
        assert_eq!(r.termination, TerminationReason::MaxEvaluations);
        assert_eq!((r.steps.len(), r.evaluations), (6, 14));
        assert!(r.best.f < r.initial_best.f);
        assert_eq!(r, sbo.minimize(&p).unwrap());
    }
    // The fraction is checked: 0 … 1.
    let e = SurrogateOptimizer::new()
        .stop_ei_fraction(1.5)
        .check(2)
        .unwrap_err();
    assert!(e.to_string().contains("sbo.stop_ei_fraction"), "{e}");
}

#[test]
fn expected_improvement_is_over_the_best_feasible_value() {
    // f = (x₀ − 0.2)² + (x₁ − 0.2)² with x₀ + x₁ ≥ 0.6: the unconstrained minimum (f = 0) is
    // infeasible, the constrained one is (0.3, 0.3) with f = 0.02. At every step the reported
    // EI is EI(μ, s; y*) with y* the best *feasible* value evaluated before it, never an
    // infeasible one.
    let bounds = Bounds::new(vec![0.0, 0.0], vec![1.0, 1.0]).unwrap();
    let p = FnProblem::with_constraints(
        bounds,
        |x: &[f64]| (x[0] - 0.2).powi(2) + (x[1] - 0.2).powi(2),
        |x: &[f64]| vec![0.6 - x[0] - x[1]],
    );
    let r = SurrogateOptimizer::new()
        .initial_points(Some(10))
        .max_evaluations(30)
        .stop_ei_fraction(0.0)
        .seed(5)
        .minimize(&p)
        .unwrap();
    let mut data: Vec<Evaluation> = r.initial.clone();
    assert!(data.iter().any(|e| e.violation > 0.0 && e.f < 0.02) || !r.steps.is_empty());
    for s in &r.steps {
        let y_star = data
            .iter()
            .filter(|e| e.violation <= 0.0)
            .map(|e| e.f)
            .fold(f64::INFINITY, f64::min);
        let ei =
            rattlelab::surrogate::ei::expected_improvement(s.predicted, s.predicted_std, y_star);
        let want = if y_star.is_finite() { ei } else { 0.0 };
        assert_eq!(s.expected_improvement, want, "step {}", s.iteration);
        data.push(Evaluation {
            x: s.x.clone(),
            f: s.true_value,
            violation: s.violation,
        });
    }
    assert!(r.best.feasible(), "{:?}", r.best);
    assert!(
        r.best.f >= 0.02 - 1e-9 && r.best.f <= 0.021,
        "best {:?}",
        r.best
    );
}

// ---------------------------------------------------------------- the executor

/// Best of `log` by Deb's rules, the first of equals (as the executor keeps it).
fn best_of(log: &[Evaluation]) -> &Evaluation {
    log.iter()
        .skip(1)
        .fold(&log[0], |b, e| if e.better_than(b) { e } else { b })
}

/// Runs `alg` ("de", "sa", "ga", "sbo") on `p` with `budget`, no target, no iteration limit
/// and the observers, through the algorithm's executor (seed 3; populations of 8; the
/// surrogate loop starts from d + 3 points, its expected-improvement rule off).
fn run_with(
    alg: &str,
    p: &impl Problem,
    budget: usize,
    observers: &mut [&mut dyn Observer],
) -> OptimResult {
    let s = stop(budget, None);
    let mut rng = Pcg64Mcg::seed_from_u64(3);
    macro_rules! observed {
        ($ex:expr) => {{
            let mut ex = $ex;
            for o in observers.iter_mut() {
                ex = ex.observe(&mut **o);
            }
            ex.run().unwrap()
        }};
    }
    let (de, sa, ga) = (
        DifferentialEvolution::new()
            .population(8)
            .stopping(s.clone()),
        SimulatedAnnealing::new().stopping(s.clone()),
        GeneticAlgorithm::new().population(8).stopping(s),
    );
    let sbo = SurrogateOptimizer::new()
        .initial_points(Some(p.dim() + 3))
        .max_evaluations(budget)
        .stop_ei_fraction(0.0)
        .seed(3);
    match alg {
        "de" => observed!(de.executor(p, &mut rng).unwrap()).result,
        "sa" => observed!(sa.executor(p, &mut rng).unwrap()).result,
        "ga" => observed!(ga.executor(p, &mut rng).unwrap()).result,
        _ => {
            let r = SboResult::from(observed!(sbo.executor(p).unwrap()));
            OptimResult {
                best: r.best,
                evaluations: r.evaluations,
                iterations: r.history.points.last().unwrap().iteration,
                termination: r.termination,
                history: r.history,
            }
        }
    }
}

const ALGORITHMS: [&str; 4] = ["de", "sa", "ga", "sbo"];

#[test]
fn a_cancel_after_k_evaluations_keeps_those_k_and_their_best() {
    let p = TestProblem::rastrigin(2);
    for alg in ALGORITHMS {
        for k in [1, 3, 8, 13] {
            let mut log = EvaluationLog::default();
            let mut cancel = Progress(|n: usize| n < k);
            let r = run_with(alg, &p, 16, &mut [&mut log, &mut cancel]);
            assert_eq!(r.termination, TerminationReason::Cancelled, "{alg} k={k}");
            assert_eq!(r.evaluations, k, "{alg} k={k}");
            assert_eq!(log.evaluations.len(), k, "{alg} k={k}");
            assert_eq!(&r.best, best_of(&log.evaluations), "{alg} k={k}");
            let last = r.history.points.last().unwrap();
            assert_eq!(
                (last.evaluations, last.best_f),
                (k, r.best.f),
                "{alg} k={k}"
            );
            // The cancel changes nothing before it: the first k evaluations of an uncancelled
            // run are the same points with the same values.
            let mut full = EvaluationLog::default();
            run_with(alg, &p, 16, &mut [&mut full]);
            assert_eq!(log.evaluations[..], full.evaluations[..k], "{alg} k={k}");
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10))]
    #[test]
    fn no_algorithm_exceeds_its_budget(budget in 5usize..25, dim in 2usize..4) {
        for alg in ALGORITHMS {
            let p = Recording { inner: TestProblem::sphere(dim), seen: RefCell::new(Vec::new()) };
            if alg == "sbo" && budget < dim + 3 {
                continue;
            }
            let r = run_with(alg, &p, budget, &mut []);
            let calls = p.seen.borrow().len();
            prop_assert!(calls <= budget, "{alg}: {calls} > {budget}");
            prop_assert_eq!(calls, r.evaluations, "{}", alg);
            // No target, no iteration limit, the surrogate's EI rule off: only the budget ends
            // the run, and the budget is then spent exactly.
            match r.termination {
                TerminationReason::MaxEvaluations => prop_assert_eq!(calls, budget, "{}", alg),
                other => prop_assert!(false, "{alg}: {other:?}"),
            }
        }
    }
}

#[test]
fn termination_reasons_for_budget_target_and_cancel() {
    let p = TestProblem::sphere(2);
    // Budget: 30 evaluations, no other criterion.
    for alg in ALGORITHMS {
        let r = run_with(alg, &p, 30, &mut []);
        assert_eq!(r.termination, TerminationReason::MaxEvaluations, "{alg}");
        assert_eq!(r.evaluations, 30, "{alg}");
    }
    // Target: sphere ≤ 2 · 5.12² = 52.43 everywhere on the box, so a target of 60 is met by
    // the first evaluated point and the run stops at the end of iteration 0 (the starting
    // population of 8, or SA's 10 initial samples).
    let de = DifferentialEvolution::new()
        .population(8)
        .stopping(stop(1000, Some(60.0)))
        .minimize(&p)
        .unwrap();
    let sa = SimulatedAnnealing::new()
        .stopping(stop(1000, Some(60.0)))
        .minimize(&p)
        .unwrap();
    let ga = GeneticAlgorithm::new()
        .population(8)
        .stopping(stop(1000, Some(60.0)))
        .minimize(&p)
        .unwrap();
    for (name, r, n) in [("DE", de, 8), ("SA", sa, 10), ("GA", ga, 8)] {
        assert_eq!(r.termination, TerminationReason::TargetReached, "{name}");
        assert_eq!((r.iterations, r.evaluations), (0, n), "{name}");
    }
    // Cancel from the iteration hook: after iteration 2, with the budget far from spent.
    struct StopAfter(usize);
    impl Observer for StopAfter {
        fn on_iteration(&mut self, state: &State) -> ControlFlow<()> {
            if state.iteration() >= self.0 {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        }
    }
    for alg in ALGORITHMS {
        let r = run_with(alg, &p, 1000, &mut [&mut StopAfter(2)]);
        assert_eq!(r.termination, TerminationReason::Cancelled, "{alg}");
        assert_eq!(r.iterations, 2, "{alg}");
        assert_eq!(r.history.points.len(), 3, "{alg}");
        assert!(r.evaluations < 1000, "{alg}");
    }
}

#[test]
fn observers_see_every_evaluation_once_in_order() {
    /// Records the count the state reports at each evaluation, and each iteration seen.
    #[derive(Default)]
    struct Counts {
        at_evaluation: Vec<usize>,
        iterations: Vec<(usize, usize)>,
    }
    impl Observer for Counts {
        fn on_evaluation(&mut self, state: &State, e: &Evaluation) -> ControlFlow<()> {
            // The state already counts `e`: the best so far is `e` or not worse than it.
            assert!(state.best().is_some_and(|b| b == e || !e.better_than(b)));
            self.at_evaluation.push(state.evaluations());
            ControlFlow::Continue(())
        }
        fn on_iteration(&mut self, state: &State) -> ControlFlow<()> {
            self.iterations
                .push((state.iteration(), state.evaluations()));
            ControlFlow::Continue(())
        }
    }
    for alg in ALGORITHMS {
        let p = Recording {
            inner: TestProblem::branin(),
            seen: RefCell::new(Vec::new()),
        };
        let (mut log, mut counts) = (EvaluationLog::default(), Counts::default());
        let r = run_with(alg, &p, 37, &mut [&mut log, &mut counts]);
        let seen = p.seen.borrow();
        let logged: Vec<&Vec<f64>> = log.evaluations.iter().map(|e| &e.x).collect();
        assert_eq!(logged, seen.iter().collect::<Vec<_>>(), "{alg}");
        assert_eq!(
            counts.at_evaluation,
            (1..=r.evaluations).collect::<Vec<_>>(),
            "{alg}"
        );
        let from_history: Vec<(usize, usize)> = r
            .history
            .points
            .iter()
            .map(|h| (h.iteration, h.evaluations))
            .collect();
        assert_eq!(counts.iterations, from_history, "{alg}");
        assert_eq!(&r.best, best_of(&log.evaluations), "{alg}");
    }
}
