//! The one optimisation loop: an [`Executor`] runs any [`Solver`] on a [`Problem`]. It owns
//! the evaluation budget, the count of evaluations, the best point by Deb's rules, the
//! convergence [`History`], the stopping criteria ([`Stopping`]), the observers (progress
//! callbacks, evaluation logs) and the [`TerminationReason`]. A solver only says how to start
//! ([`Solver::init`]) and how to make one iteration ([`Solver::next_iter`]), asking the
//! executor's [`Context`] for every objective evaluation.
//!
//! The loop:
//! 1. `init`, then the end of iteration 0 (below);
//! 2. while no reason to stop: `next_iter`, then the end of that iteration.
//!
//! The end of an iteration appends a [`HistoryPoint`] (iteration, evaluations, best so far),
//! tells the observers, and picks the first reason that holds, in this order: `Cancelled` (an
//! observer asked to stop), the solver's own reason (`MaxEvaluations` for an iteration the
//! budget cut short, `ToleranceReached` for the surrogate loop), `TargetReached`,
//! `MaxEvaluations`, `MaxIterations`, `Stagnation`.
//!
//! **Budget.** [`Context::evaluate`] refuses (returns `None`) once `max_evaluations` points are
//! evaluated or the run is cancelled, so no solver can exceed the budget.
//!
//! **Cancel.** An observer that returns [`ControlFlow::Break`] after evaluation `k` stops the
//! run: no evaluation follows, the solver finishes its iteration without the objective, and the
//! run ends with [`TerminationReason::Cancelled`]. The result is a result, not an error: its
//! best point is the best of the `k` evaluations, `evaluations` is `k`, and the history ends
//! with a point at `k` evaluations.
//!
//! ## References
//! - argmin (`argmin-rs/argmin`, `crates/argmin/src/core/`): solver, executor, state,
//!   observers and termination as separate concerns.

use super::problem::{
    Bounds, Evaluation, History, HistoryPoint, OptimResult, Problem, Stopping, TerminationReason,
};
use std::ops::ControlFlow;

/// An optimisation algorithm as the [`Executor`] drives it: one call to start, one call per
/// iteration. Neither writes a loop over the budget; both ask `ctx` for evaluations.
pub trait Solver<P: Problem + ?Sized> {
    /// Evaluates the starting points (population, samples, design): iteration 0.
    fn init(&mut self, ctx: &mut Context<'_, P>) -> crate::Result<()>;
    /// Makes one iteration (generation, temperature level, infill step). Returns a reason to
    /// stop that only the solver knows (an iteration cut short by the budget, a tolerance
    /// met), or `None` to let the executor's criteria decide.
    fn next_iter(&mut self, ctx: &mut Context<'_, P>) -> crate::Result<Option<TerminationReason>>;
}

/// Watches a run. Every method may return [`ControlFlow::Break`] to cancel it.
pub trait Observer {
    /// After every objective evaluation, once each, in order; `state` already counts it.
    fn on_evaluation(&mut self, _state: &State, _evaluation: &Evaluation) -> ControlFlow<()> {
        ControlFlow::Continue(())
    }
    /// After every iteration's history point (iteration 0: the starting points).
    fn on_iteration(&mut self, _state: &State) -> ControlFlow<()> {
        ControlFlow::Continue(())
    }
}

/// A progress callback as an observer: `f(evaluations so far)` after every evaluation;
/// `false` cancels.
pub struct Progress<F>(pub F);

impl<F: FnMut(usize) -> bool> Observer for Progress<F> {
    fn on_evaluation(&mut self, state: &State, _: &Evaluation) -> ControlFlow<()> {
        if (self.0)(state.evaluations()) {
            ControlFlow::Continue(())
        } else {
            ControlFlow::Break(())
        }
    }
}

/// Records every evaluation, in order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct EvaluationLog {
    /// The evaluations, in the order they were made.
    pub evaluations: Vec<Evaluation>,
}

impl Observer for EvaluationLog {
    fn on_evaluation(&mut self, _: &State, e: &Evaluation) -> ControlFlow<()> {
        self.evaluations.push(e.clone());
        ControlFlow::Continue(())
    }
}

/// What the executor knows of a run so far.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    iteration: usize,
    evaluations: usize,
    max_evaluations: usize,
    best: Option<Evaluation>,
    history: History,
    cancelled: bool,
}

impl State {
    /// The current iteration (0 during `init`).
    pub fn iteration(&self) -> usize {
        self.iteration
    }
    /// Objective evaluations so far.
    pub fn evaluations(&self) -> usize {
        self.evaluations
    }
    /// The budget of objective evaluations.
    pub fn max_evaluations(&self) -> usize {
        self.max_evaluations
    }
    /// The best point so far by Deb's rules (`None` before the first evaluation).
    pub fn best(&self) -> Option<&Evaluation> {
        self.best.as_ref()
    }
    /// The history so far: one point per finished iteration.
    pub fn history(&self) -> &History {
        &self.history
    }
    /// Whether an observer cancelled the run.
    pub fn cancelled(&self) -> bool {
        self.cancelled
    }
}

/// The executor's side of a run as a solver sees it: the problem, the state and the only way
/// to evaluate the objective.
pub struct Context<'a, P: Problem + ?Sized> {
    problem: &'a P,
    state: State,
    observers: Vec<&'a mut dyn Observer>,
}

impl<P: Problem + ?Sized> Context<'_, P> {
    /// The problem.
    pub fn problem(&self) -> &P {
        self.problem
    }
    /// The problem's bounds.
    pub fn bounds(&self) -> &Bounds {
        self.problem.bounds()
    }
    /// The run so far.
    pub fn state(&self) -> &State {
        &self.state
    }
    /// The best point so far by Deb's rules.
    pub fn best(&self) -> Option<&Evaluation> {
        self.state.best.as_ref()
    }
    /// Whether no evaluation may follow: the budget is spent or the run is cancelled.
    pub fn exhausted(&self) -> bool {
        self.state.cancelled || self.state.evaluations >= self.state.max_evaluations
    }
    /// Evaluates up to `n` points drawn uniformly in the bounds, one draw per evaluation, as
    /// many as the budget leaves room for, as one batch ([`Context::evaluate_many`]): the
    /// initial population of DE and the GA, and SA's temperature samples.
    pub fn evaluate_random<R: rand::Rng + ?Sized>(
        &mut self,
        n: usize,
        rng: &mut R,
    ) -> crate::Result<Vec<Evaluation>> {
        // Drawn first, as many as the budget leaves room for, then evaluated as one batch: the
        // same draws and evaluations as one point after the other.
        let xs: Vec<Vec<f64>> = (0..n.min(self.remaining()))
            .map(|_| super::problem::random_point(self.bounds(), rng))
            .collect();
        self.evaluate_many(xs)
    }
    /// How many evaluations may still follow: 0 once [`Context::exhausted`].
    pub fn remaining(&self) -> usize {
        if self.state.cancelled {
            0
        } else {
            self.state
                .max_evaluations
                .saturating_sub(self.state.evaluations)
        }
    }
    /// Evaluates the points of `xs` the budget leaves room for as one batch (in parallel when
    /// the problem's [`Problem::objectives`] is), then counts them, updates the best and tells
    /// the observers in order, exactly as [`Context::evaluate`] of one after the other would: a
    /// cancel after the k-th leaves the rest uncounted, and the first error in order is
    /// returned. Returns the evaluations counted, in order (fewer than `xs` when the budget
    /// ran out or the run was cancelled).
    pub fn evaluate_many(&mut self, mut xs: Vec<Vec<f64>>) -> crate::Result<Vec<Evaluation>> {
        xs.truncate(self.remaining());
        let fs = self.problem.objectives(&xs);
        let mut out = Vec::with_capacity(xs.len());
        for (x, f) in xs.into_iter().zip(fs) {
            if self.exhausted() {
                break;
            }
            let e = Evaluation::from_objective(self.problem, x, f)?;
            self.record(&e);
            out.push(e);
        }
        Ok(out)
    }
    /// Evaluates `x` (counted), updates the best and tells the observers; `None`, without
    /// evaluating, when [`Context::exhausted`].
    pub fn evaluate(&mut self, x: Vec<f64>) -> crate::Result<Option<Evaluation>> {
        if self.exhausted() {
            return Ok(None);
        }
        let e = Evaluation::of(self.problem, x)?;
        self.record(&e);
        Ok(Some(e))
    }
    /// Counts evaluation `e`, keeps the best and tells the observers.
    fn record(&mut self, e: &Evaluation) {
        let s = &mut self.state;
        s.evaluations += 1;
        if s.best.as_ref().is_none_or(|b| e.better_than(b)) {
            s.best = Some(e.clone());
        }
        for o in self.observers.iter_mut() {
            if o.on_evaluation(&self.state, e).is_break() {
                self.state.cancelled = true;
            }
        }
    }
}

/// What [`Executor::run`] returns: the result and the solver (with what it kept, for example
/// the surrogate loop's steps).
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome<S> {
    /// Best point, counts, termination reason and history.
    pub result: OptimResult,
    /// The solver after the run.
    pub solver: S,
}

/// Runs a solver on a problem with stopping criteria and observers.
pub struct Executor<'a, P: Problem + ?Sized, S> {
    solver: S,
    stopping: Stopping,
    ctx: Context<'a, P>,
    stagnation: Stagnation,
}

/// The last improvement, for the stagnation test.
struct Stagnation {
    last_improvement: usize,
    last_best: (f64, f64),
}

impl<'a, P: Problem + ?Sized, S: Solver<P>> Executor<'a, P, S> {
    /// An executor of `solver` on `problem`, stopping by `stopping` (validated by the
    /// algorithm's settings), with no observer.
    pub fn new(problem: &'a P, solver: S, stopping: Stopping) -> Self {
        let state = State {
            iteration: 0,
            evaluations: 0,
            max_evaluations: stopping.max_evaluations,
            best: None,
            history: History::default(),
            cancelled: false,
        };
        Self {
            solver,
            stopping,
            ctx: Context {
                problem,
                state,
                observers: Vec::new(),
            },
            stagnation: Stagnation {
                last_improvement: 0,
                last_best: (f64::INFINITY, f64::INFINITY),
            },
        }
    }

    /// Adds an observer (called in the order added).
    pub fn observe(mut self, observer: &'a mut dyn Observer) -> Self {
        self.ctx.observers.push(observer);
        self
    }

    /// Runs to the end. An error of the problem that it does not tolerate
    /// ([`Problem::tolerates`]; a tolerated one scores its design as failed) or of the solver ends
    /// the run with that error; every stop, a cancel included, is a [`TerminationReason`].
    pub fn run(mut self) -> crate::Result<Outcome<S>> {
        self.solver.init(&mut self.ctx)?;
        let mut reason = self.end_iteration(None);
        let termination = loop {
            if let Some(r) = reason {
                break r;
            }
            self.ctx.state.iteration += 1;
            let own = self.solver.next_iter(&mut self.ctx)?;
            reason = self.end_iteration(own);
        };
        let s = self.ctx.state;
        let result = OptimResult {
            best: s.best.unwrap_or(Evaluation {
                x: Vec::new(),
                f: f64::INFINITY,
                violation: f64::INFINITY,
            }),
            evaluations: s.evaluations,
            iterations: s.iteration,
            termination,
            history: s.history,
        };
        Ok(Outcome {
            result,
            solver: self.solver,
        })
    }

    /// Records the end of the current iteration and says whether to stop, and why.
    fn end_iteration(&mut self, own: Option<TerminationReason>) -> Option<TerminationReason> {
        let iteration = self.ctx.state.iteration;
        let (bf, bv) = self
            .ctx
            .state
            .best
            .as_ref()
            .map_or((f64::INFINITY, f64::INFINITY), |b| (b.f, b.violation));
        self.ctx.state.history.points.push(HistoryPoint {
            iteration,
            evaluations: self.ctx.state.evaluations,
            best_f: bf,
            best_violation: bv,
        });
        self.update_stagnation(iteration, bf, bv);
        for o in self.ctx.observers.iter_mut() {
            if o.on_iteration(&self.ctx.state).is_break() {
                self.ctx.state.cancelled = true;
            }
        }
        if self.ctx.state.cancelled {
            return Some(TerminationReason::Cancelled);
        }
        own.or_else(|| self.criteria(iteration))
    }

    /// Improvement: becoming feasible, or a drop of more than the tolerance in the violation
    /// (while infeasible) or in the objective (once feasible).
    fn update_stagnation(&mut self, iteration: usize, bf: f64, bv: f64) {
        let tol = self.stopping.stagnation_tol;
        let (pf, pv) = self.stagnation.last_best;
        let improved = match (pv <= 0.0, bv <= 0.0) {
            (false, true) => true,
            (true, true) => pf - bf > tol,
            (false, false) => pv - bv > tol,
            (true, false) => false,
        };
        if improved || iteration == 0 {
            self.stagnation.last_improvement = iteration;
            self.stagnation.last_best = (bf, bv);
        }
    }

    /// The executor's own criteria, in order: target, budget, iterations, stagnation.
    fn criteria(&self, iteration: usize) -> Option<TerminationReason> {
        let st = &self.stopping;
        let target = match (st.target, &self.ctx.state.best) {
            (Some(t), Some(b)) => b.feasible() && b.f <= t,
            _ => false,
        };
        if target {
            Some(TerminationReason::TargetReached)
        } else if self.ctx.state.evaluations >= self.ctx.state.max_evaluations {
            Some(TerminationReason::MaxEvaluations)
        } else if iteration >= st.max_iterations {
            Some(TerminationReason::MaxIterations)
        } else if st
            .stagnation_iterations
            .is_some_and(|k| iteration - self.stagnation.last_improvement >= k)
        {
            Some(TerminationReason::Stagnation)
        } else {
            None
        }
    }
}
