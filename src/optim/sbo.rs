//! The surrogate-based optimisation loop of the paper's Fig. 16 (docs/model.md section 5).
//!
//! 1. A maximin Latin-hypercube design of `initial_points` points in the bounds; the true
//!    responses there.
//! 2. A Kriging model of the objective on every point evaluated so far (inputs scaled by the
//!    problem's bounds).
//! 3. Differential evolution on the surrogate, within the bounds and the problem's constraints
//!    (which are taken to be cheap): minimising the predicted mean ([`Infill::Mean`], the paper)
//!    or maximising the expected improvement over the best feasible true value
//!    ([`Infill::ExpectedImprovement`], EGO).
//! 4. The true objective at the proposal `X_new`; the point is added and the model refitted.
//!
//! The loop stops when the prediction at `X_new` agrees with the truth,
//! `|ŷ(X_new) − y(X_new)| ≤ tol` ([`Tolerance::Absolute`], objective units) or
//! `≤ tol · |y(X_new)|` ([`Tolerance::Relative`]), reported as
//! [`TerminationReason::ToleranceReached`], or when `max_evaluations` true evaluations (the
//! initial design included) are spent ([`TerminationReason::MaxEvaluations`]), or when an
//! observer of its [`Executor`] cancels ([`TerminationReason::Cancelled`]). Every step is
//! reported ([`SboStep`]). Seeds of the design, of each fit and of each inner DE run derive from
//! one seed, so the same seed gives a bit-identical result.
//!
//! ## References
//! - D. R. Jones, M. Schonlau, W. J. Welch, J. Global Optimization 13 (1998) 455–492,
//!   doi:10.1023/A:1008306431147.
//! - A. I. J. Forrester, A. Sóbester, A. J. Keane, *Engineering Design via Surrogate Modelling*,
//!   Wiley (2008), doi:10.1002/9780470770801.

use super::de::DifferentialEvolution;
use super::executor::{Context, Executor, Outcome, Solver};
use super::problem::{Bounds, Evaluation, History, Problem, Stopping, TerminationReason};
use crate::error::ParamError;
use crate::surrogate::{doe, Kriging, KrigingParams, SurrogateError};
use serde::Serialize;

/// What the inner optimiser minimises on the surrogate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Infill {
    /// The predicted mean (the paper's loop; pure exploitation).
    Mean,
    /// Minus the expected improvement (EGO; balances exploration and exploitation).
    ExpectedImprovement,
}

/// Agreement between prediction and truth at the new point that ends the loop.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Tolerance {
    /// `|ŷ − y| ≤ value`, objective units.
    Absolute(f64),
    /// `|ŷ − y| ≤ value · |y|`.
    Relative(f64),
}

impl Tolerance {
    fn met(self, predicted: f64, truth: f64) -> bool {
        let e = (predicted - truth).abs();
        match self {
            Tolerance::Absolute(t) => e <= t,
            Tolerance::Relative(t) => e <= t * truth.abs(),
        }
    }
}

/// One infill step.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SboStep {
    /// Step number, from 1.
    pub iteration: usize,
    /// True evaluations so far, this one included.
    pub evaluations: usize,
    /// The proposal X_new, problem units.
    pub x: Vec<f64>,
    /// Predicted mean at X_new, objective units.
    pub predicted: f64,
    /// Predicted standard deviation at X_new, objective units.
    pub predicted_std: f64,
    /// The true objective at X_new.
    pub true_value: f64,
    /// Constraint violation at X_new (0 when feasible).
    pub violation: f64,
    /// Best true design so far (Deb's rules).
    pub best: Evaluation,
    /// Leave-one-out RMSE of the model that made the proposal, objective units.
    pub loo_rmse: f64,
}

/// What the loop returns.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SboResult {
    /// The initial design with its true responses.
    pub initial: Vec<Evaluation>,
    /// Best point of the initial design.
    pub initial_best: Evaluation,
    /// Every infill step.
    pub steps: Vec<SboStep>,
    /// Best true design found.
    pub best: Evaluation,
    /// True evaluations used.
    pub evaluations: usize,
    /// Why the loop stopped.
    pub termination: TerminationReason,
    /// Best true value against step (0: the initial design) and against true evaluations.
    pub history: History,
}

/// Settings of the surrogate-based loop (builder).
#[derive(Debug, Clone, PartialEq)]
pub struct SurrogateOptimizer {
    initial_points: Option<usize>,
    max_evaluations: usize,
    infill: Infill,
    tolerance: Tolerance,
    kriging: KrigingParams,
    inner: DifferentialEvolution,
    seed: u64,
}

impl Default for SurrogateOptimizer {
    fn default() -> Self {
        Self::new()
    }
}

impl SurrogateOptimizer {
    /// Defaults: `max(10 d, d + 3)` initial points, 50 true evaluations, expected-improvement
    /// infill, relative tolerance 1e-3, [`KrigingParams::new`], inner DE/rand/1 with population
    /// `max(20, 5 d)`, F = 0.7, CR = 0.9 and 60 generations, seed 0.
    pub fn new() -> Self {
        Self {
            initial_points: None,
            max_evaluations: 50,
            infill: Infill::ExpectedImprovement,
            tolerance: Tolerance::Relative(1e-3),
            kriging: KrigingParams::new(),
            inner: DifferentialEvolution::new(),
            seed: 0,
        }
    }
    /// Size of the initial design (at least `d + 3`; `None`: `max(10 d, d + 3)`).
    pub fn initial_points(mut self, n: Option<usize>) -> Self {
        self.initial_points = n;
        self
    }
    /// Budget of true evaluations, the initial design included. Defaults to 50.
    pub fn max_evaluations(mut self, n: usize) -> Self {
        self.max_evaluations = n;
        self
    }
    /// Infill criterion. Defaults to [`Infill::ExpectedImprovement`].
    pub fn infill(mut self, infill: Infill) -> Self {
        self.infill = infill;
        self
    }
    /// Convergence tolerance. Defaults to `Tolerance::Relative(1e-3)`.
    pub fn tolerance(mut self, t: Tolerance) -> Self {
        self.tolerance = t;
        self
    }
    /// Kriging settings (their input bounds and seed are set by the loop).
    pub fn kriging(mut self, k: KrigingParams) -> Self {
        self.kriging = k;
        self
    }
    /// Inner DE settings on the surrogate (their seed is set by the loop). Defaults: see
    /// [`SurrogateOptimizer::new`].
    pub fn inner(mut self, de: DifferentialEvolution) -> Self {
        self.inner = de;
        self
    }
    /// Seed of the whole loop. Defaults to 0.
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    fn inner_for(&self, d: usize, iteration: usize) -> DifferentialEvolution {
        let base = if self.inner == DifferentialEvolution::new() {
            DifferentialEvolution::new()
                .population((5 * d).max(20))
                .stopping(Stopping {
                    max_evaluations: usize::MAX,
                    max_iterations: 60,
                    ..Stopping::default()
                })
        } else {
            self.inner.clone()
        };
        base.seed(
            self.seed
                .wrapping_mul(0x9E37_79B9_7F4A_7C15)
                .wrapping_add(iteration as u64 + 1),
        )
    }

    /// Runs the loop on `problem`.
    pub fn minimize(&self, problem: &(impl Problem + ?Sized)) -> crate::Result<SboResult> {
        Ok(self.executor(problem)?.run()?.into())
    }

    /// The validated settings as an [`Executor`] of `problem`, to add observers before
    /// [`Executor::run`] (`SboResult::from` its outcome); the budget is
    /// [`SurrogateOptimizer::max_evaluations`] true evaluations, with no iteration limit.
    pub fn executor<'a, P: Problem + ?Sized>(
        &'a self,
        problem: &'a P,
    ) -> crate::Result<Executor<'a, P, SboSolver<'a>>> {
        let n0 = self.check(problem.bounds().dim())?;
        let stopping = Stopping {
            max_evaluations: self.max_evaluations,
            max_iterations: usize::MAX,
            ..Stopping::default()
        };
        let solver = SboSolver {
            sbo: self,
            initial_points: n0,
            initial: Vec::new(),
            data: Vec::with_capacity(self.max_evaluations),
            steps: Vec::new(),
        };
        Ok(Executor::new(problem, solver, stopping))
    }

    /// Validates the settings for `d` variables (errors name `sbo.initial_points`,
    /// `sbo.max_evaluations`, `sbo.tolerance`, `kriging.*`, `de.*`); returns the size of the
    /// initial design.
    pub fn check(&self, d: usize) -> crate::Result<usize> {
        let n0 = self.initial_points.unwrap_or((10 * d).max(d + 3));
        if n0 < d + 3 {
            let hi = self.max_evaluations.max(d + 3);
            return Err(ParamError::OutOfRange {
                field: "sbo.initial_points".into(),
                value: n0 as f64,
                allowed: crate::error::Allowed::words(format!(
                    "a whole number from d + 3 = {} to sbo.max_evaluations = {hi}",
                    d + 3
                ))
                .with_lower((d + 3) as f64, true, "")
                .with_upper(hi as f64, true, "")
                .whole_number(),
            }
            .into());
        }
        if self.max_evaluations < n0 {
            return Err(ParamError::OutOfRange {
                field: "sbo.max_evaluations".into(),
                value: self.max_evaluations as f64,
                allowed: crate::error::Allowed::words(format!(
                    "a whole number of at least sbo.initial_points = {n0}"
                ))
                .with_lower(n0 as f64, true, "")
                .whole_number()
                .relative_to("sbo.initial_points"),
            }
            .into());
        }
        match self.tolerance {
            Tolerance::Absolute(t) | Tolerance::Relative(t) => {
                crate::error::non_negative("sbo.tolerance", t, "")?;
            }
        }
        self.kriging.check()?;
        self.inner_for(d, 0).check()?;
        Ok(n0)
    }

    fn fit(
        &self,
        data: &[Evaluation],
        bounds: &Bounds,
        iteration: usize,
    ) -> crate::Result<Kriging> {
        let (x, y): (Vec<Vec<f64>>, Vec<f64>) = data
            .iter()
            .filter(|e| e.f.is_finite())
            .map(|e| (e.x.clone(), e.f))
            .unzip();
        let params = self
            .kriging
            .clone()
            .input_bounds(bounds.lower().to_vec(), bounds.upper().to_vec())
            .seed(self.seed.wrapping_add(iteration as u64));
        params.fit(&x, &y).map_err(|e: SurrogateError| e.into())
    }
}

/// A surrogate loop in progress: every true evaluation so far and the infill steps. One
/// iteration is one infill step.
pub struct SboSolver<'a> {
    sbo: &'a SurrogateOptimizer,
    initial_points: usize,
    initial: Vec<Evaluation>,
    data: Vec<Evaluation>,
    steps: Vec<SboStep>,
}

impl<P: Problem + ?Sized> Solver<P> for SboSolver<'_> {
    /// The maximin Latin-hypercube design with its true responses.
    fn init(&mut self, ctx: &mut Context<'_, P>) -> crate::Result<()> {
        let (n0, d) = (self.initial_points, ctx.bounds().dim());
        let unit = doe::maximin_latin_hypercube(n0, d, 1, 50 * n0, self.sbo.seed);
        let design = doe::scale_to_bounds(&unit, ctx.bounds().lower(), ctx.bounds().upper());
        for x in design {
            match ctx.evaluate(x)? {
                Some(e) => self.data.push(e),
                None => break,
            }
        }
        self.initial = self.data.clone();
        Ok(())
    }

    /// Fit, propose by the inner DE on the surrogate, evaluate the proposal; reports
    /// `ToleranceReached` when prediction and truth agree.
    fn next_iter(&mut self, ctx: &mut Context<'_, P>) -> crate::Result<Option<TerminationReason>> {
        let iteration = ctx.state().iteration();
        let model = self.sbo.fit(&self.data, ctx.bounds(), iteration)?;
        let y_best = ctx.best().map_or(f64::INFINITY, |b| b.f);
        let sp = SurrogateProblem {
            problem: ctx.problem(),
            model: &model,
            infill: self.sbo.infill,
            y_best,
        };
        let d = ctx.bounds().dim();
        let proposal = self.sbo.inner_for(d, iteration).minimize(&sp)?.best.x;
        let pred = model.predict(&proposal)?;
        let Some(truth) = ctx.evaluate(proposal.clone())? else {
            return Ok(None);
        };
        self.data.push(truth.clone());
        self.steps.push(SboStep {
            iteration,
            evaluations: self.data.len(),
            x: proposal,
            predicted: pred.mean,
            predicted_std: pred.std_dev(),
            true_value: truth.f,
            violation: truth.violation,
            best: ctx.best().cloned().unwrap_or_else(|| truth.clone()),
            loo_rmse: model.loo_rmse(),
        });
        let met = truth.f.is_finite() && self.sbo.tolerance.met(pred.mean, truth.f);
        Ok(met.then_some(TerminationReason::ToleranceReached))
    }
}

impl From<Outcome<SboSolver<'_>>> for SboResult {
    fn from(o: Outcome<SboSolver<'_>>) -> Self {
        let s = o.solver;
        let initial_best = best_of(&s.initial).unwrap_or_else(|| o.result.best.clone());
        SboResult {
            initial: s.initial,
            initial_best,
            steps: s.steps,
            best: o.result.best,
            evaluations: o.result.evaluations,
            termination: o.result.termination,
            history: o.result.history,
        }
    }
}

fn best_of(data: &[Evaluation]) -> Option<Evaluation> {
    let mut b = data.first()?.clone();
    for e in &data[1..] {
        if e.better_than(&b) {
            b = e.clone();
        }
    }
    Some(b)
}

/// The surrogate as a problem for the inner DE: same bounds and constraints as the truth.
struct SurrogateProblem<'a, P: Problem + ?Sized> {
    problem: &'a P,
    model: &'a Kriging,
    infill: Infill,
    y_best: f64,
}

impl<P: Problem + ?Sized> Problem for SurrogateProblem<'_, P> {
    fn bounds(&self) -> &Bounds {
        self.problem.bounds()
    }
    fn objective(&self, x: &[f64]) -> crate::Result<f64> {
        Ok(match self.infill {
            Infill::Mean => self.model.predict_mean(x)?,
            Infill::ExpectedImprovement => -self.model.expected_improvement(x, self.y_best)?,
        })
    }
    fn constraints(&self, x: &[f64]) -> crate::Result<Vec<f64>> {
        self.problem.constraints(x)
    }
}
