//! The surrogate-based optimisation loop of the paper's Fig. 16 (docs/model.md section 5).
//!
//! 1. A maximin Latin-hypercube design of `initial_points` points in the bounds; the true
//!    responses there.
//! 2. A Kriging model of the objective on every point evaluated so far (inputs scaled by the
//!    problem's bounds).
//! 3. Differential evolution on the surrogate, within the bounds and the problem's constraints
//!    (which are taken to be cheap): minimising the predicted mean ([`Infill::Mean`], the paper)
//!    or maximising the expected improvement (through `ln EI`, accurate far from the incumbent)
//!    over the best *feasible* true value ([`Infill::ExpectedImprovement`], EGO).
//! 4. The true objective at the proposal `X_new`; the point is added and the model refitted.
//!
//! **Data and incumbent.** The model is fitted to every evaluation with a finite objective
//! (feasible or not: the objective is defined there); a failed design (objective `+∞`) is left
//! out. The incumbent `y*` of the expected improvement is the best finite objective among the
//! *feasible* evaluations, so an infeasible or failed design never becomes it. While no
//! evaluation is feasible, the infill is the predicted mean (within the cheap constraints).
//!
//! **Stopping rule.** With expected-improvement infill, the loop stops before evaluating
//! `X_new` when the largest expected improvement the inner search found is at most
//! `stop_ei_fraction` × the observed range `max y − min y` of the fitted values:
//! `EI(X_new) ≤ f_EI (y_max − y_min)`, i.e. the model expects no gain worth a true evaluation
//! ([`TerminationReason::ToleranceReached`]); `f_EI = 0` switches the rule off. Otherwise it
//! stops when `max_evaluations` true evaluations (the initial design included) are spent
//! ([`TerminationReason::MaxEvaluations`]), or when an observer of its [`Executor`] cancels
//! ([`TerminationReason::Cancelled`]). With [`Infill::Mean`] only the budget (or a cancel) stops
//! it. Every step is reported ([`SboStep`], with the fitted hyperparameters and the model's
//! leave-one-out error). Seeds of the design, of each fit and of each inner DE run derive from
//! one seed, so the same seed gives a bit-identical result.
//!
//! **Refits.** The first fit searches the likelihood from the Kriging settings' `n_starts`
//! starts; every later fit starts from the previous fit's hyperparameters alone (one local
//! search), and every [`FULL_FIT_EVERY`]-th step again from all starts (warm start first).
//!
//! ## References
//! - D. R. Jones, M. Schonlau, W. J. Welch, J. Global Optimization 13 (1998) 455–492,
//!   doi:10.1023/A:1008306431147.
//! - A. I. J. Forrester, A. Sóbester, A. J. Keane, *Engineering Design via Surrogate Modelling*,
//!   Wiley (2008), doi:10.1002/9780470770801.

use super::de::DifferentialEvolution;
use super::executor::{Context, Executor, Outcome, Solver};
use super::problem::{Bounds, Evaluation, History, Problem, Stopping, TerminationReason};
use crate::doc::optimize::NuggetFile;
use crate::doc::optimize::SboFile;
use crate::error::ParamError;
use crate::surrogate::kriging::NUGGET_CAP;
use crate::surrogate::{doe, Correlation, Kriging, KrigingParams, Nugget, SurrogateError};
use serde::Serialize;

/// What the inner optimiser minimises on the surrogate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Infill {
    /// The predicted mean (the paper's loop; pure exploitation).
    Mean,
    /// Minus the expected improvement (EGO; balances exploration and exploitation).
    ExpectedImprovement,
}

/// Every this many infill steps the refit searches the likelihood from all starts again.
pub const FULL_FIT_EVERY: usize = 10;

/// The former stopping test "prediction and truth agree within a tolerance". **Deprecated and
/// ignored**: it stopped by luck (its tolerance was below the model's leave-one-out error); the
/// loop stops on expected improvement ([`SurrogateOptimizer::stop_ei_fraction`]). Kept so that
/// callers and documents that set it still work.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Tolerance {
    /// `|ŷ − y| ≤ value`, objective units (ignored).
    Absolute(f64),
    /// `|ŷ − y| ≤ value · |y|` (ignored).
    Relative(f64),
}

/// The document's model settings of the loop (`sbo.stop_ei_fraction`, `sbo.correlation`,
/// `sbo.nugget`; docs/formats.md), validated.
#[derive(Debug, Clone, PartialEq)]
pub struct SboOptions {
    /// The stopping fraction of the expected improvement (see [`SurrogateOptimizer::stop_ei_fraction`]).
    pub stop_ei_fraction: f64,
    /// The Kriging correlation.
    pub correlation: Correlation,
    /// The Kriging nugget.
    pub nugget: Nugget,
}

impl Default for SboOptions {
    /// The loop's defaults: fraction [`DEFAULT_STOP_EI_FRACTION`], Matérn 5/2 correlation
    /// (the Gaussian one is overconfident, which makes EI vanish early: docs/model.md), fixed
    /// nugget 1e-10.
    fn default() -> Self {
        Self {
            stop_ei_fraction: DEFAULT_STOP_EI_FRACTION,
            correlation: Correlation::Matern52,
            nugget: Nugget::Fixed(1e-10),
        }
    }
}

impl SboOptions {
    /// Reads and checks the fields of an optimisation document's `sbo` object; errors name
    /// `sbo.stop_ei_fraction`, `sbo.correlation` or `sbo.nugget`.
    pub fn from_file(file: &SboFile) -> Result<Self, ParamError> {
        let d = Self::default();
        let stop_ei_fraction = match file.stop_ei_fraction {
            Some(v) => crate::error::in_range("sbo.stop_ei_fraction", v, 0.0, 1.0, "")?,
            None => d.stop_ei_fraction,
        };
        let correlation = match file.correlation.as_deref() {
            None => d.correlation,
            Some("gaussian") => Correlation::SquaredExponential,
            Some("matern52") => Correlation::Matern52,
            Some("matern32") => Correlation::Matern32,
            Some(other) => {
                return Err(ParamError::OutOfRange {
                    field: "sbo.correlation".into(),
                    value: f64::NAN,
                    allowed: format!("gaussian, matern52 or matern32 (got `{other}`)").into(),
                })
            }
        };
        let nugget = match &file.nugget {
            None => d.nugget,
            Some(NuggetFile::Fixed(v)) => Nugget::Fixed(crate::error::in_range(
                "sbo.nugget",
                *v,
                0.0,
                NUGGET_CAP,
                "",
            )?),
            Some(NuggetFile::Word(w)) if w == "estimated" => Nugget::Estimated {
                lower: ESTIMATED_NUGGET.0,
                upper: ESTIMATED_NUGGET.1,
            },
            Some(NuggetFile::Word(w)) => {
                return Err(ParamError::OutOfRange {
                    field: "sbo.nugget".into(),
                    value: f64::NAN,
                    allowed: format!(
                        "a number from 0 to {NUGGET_CAP} (fixed) or \"estimated\" (got `{w}`)"
                    )
                    .into(),
                })
            }
        };
        Ok(Self {
            stop_ei_fraction,
            correlation,
            nugget,
        })
    }
}

/// The range of an estimated nugget (`sbo.nugget: "estimated"`), relative to the process
/// variance: from noise-free to a noise of 10 % of the variance.
pub const ESTIMATED_NUGGET: (f64, f64) = (1e-10, 0.1);

/// The default [`SurrogateOptimizer::stop_ei_fraction`]: stop when the largest expected
/// improvement is at most 0.01 % of the observed range of the objective.
pub const DEFAULT_STOP_EI_FRACTION: f64 = 1e-4;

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
    /// Fitted length scales of that model, one per variable, as fractions of the variable's
    /// range (bounds).
    pub length_scales: Vec<f64>,
    /// Its nugget, relative to the process variance.
    pub nugget: f64,
    /// Expected improvement at X_new over the incumbent (objective units; for
    /// expected-improvement infill the largest the inner search found), 0 without a feasible
    /// incumbent.
    pub expected_improvement: f64,
}

/// The last model of a loop and, when the expected-improvement rule stopped it, the proposal
/// it did not evaluate.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SboFit {
    /// Fitted length scales, fractions of each variable's range.
    pub length_scales: Vec<f64>,
    /// Nugget, relative to the process variance.
    pub nugget: f64,
    /// Leave-one-out RMSE, objective units.
    pub loo_rmse: f64,
    /// Concentrated log-likelihood of the standardised data.
    pub log_likelihood: f64,
    /// Largest expected improvement found at the last step, objective units.
    pub expected_improvement: f64,
    /// The stopping threshold `stop_ei_fraction × (y_max − y_min)`, objective units.
    pub threshold: f64,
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
    /// The last fitted model (absent when no step was made).
    pub fit: Option<SboFit>,
}

/// Settings of the surrogate-based loop (builder).
#[derive(Debug, Clone, PartialEq)]
pub struct SurrogateOptimizer {
    initial_points: Option<usize>,
    max_evaluations: usize,
    infill: Infill,
    tolerance: Tolerance,
    stop_ei_fraction: f64,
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
    /// infill, stop fraction [`DEFAULT_STOP_EI_FRACTION`], [`KrigingParams::new`] with the
    /// Matérn 5/2 correlation, inner
    /// DE/rand/1 with population `max(20, 5 d)`, F = 0.7, CR = 0.9 and 60 generations, seed 0.
    pub fn new() -> Self {
        Self {
            initial_points: None,
            max_evaluations: 50,
            infill: Infill::ExpectedImprovement,
            tolerance: Tolerance::Relative(1e-3),
            stop_ei_fraction: DEFAULT_STOP_EI_FRACTION,
            kriging: KrigingParams::new().correlation(Correlation::Matern52),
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
    /// **Deprecated, ignored** (see [`Tolerance`]); kept for compatibility.
    pub fn tolerance(mut self, t: Tolerance) -> Self {
        self.tolerance = t;
        self
    }
    /// The stopping fraction `f_EI ∈ [0, 1]`: with expected-improvement infill the loop stops
    /// when the largest expected improvement is at most `f_EI (y_max − y_min)` (module docs);
    /// 0 switches the rule off. Defaults to [`DEFAULT_STOP_EI_FRACTION`].
    pub fn stop_ei_fraction(mut self, f: f64) -> Self {
        self.stop_ei_fraction = f;
        self
    }
    /// Applies a document's model settings: the stopping fraction, and the correlation and
    /// nugget of the Kriging settings.
    pub fn options(mut self, o: &SboOptions) -> Self {
        self.stop_ei_fraction = o.stop_ei_fraction;
        self.kriging = self.kriging.correlation(o.correlation).nugget(o.nugget);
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
            fit: None,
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
        crate::error::in_range("sbo.stop_ei_fraction", self.stop_ei_fraction, 0.0, 1.0, "")?;
        self.kriging.check()?;
        self.inner_for(d, 0).check()?;
        Ok(n0)
    }

    /// Fits the model to the finite evaluations; a refit (`warm`: the previous fit's length
    /// scales and nugget) between full fits makes one local search from there.
    fn fit(
        &self,
        data: &[Evaluation],
        bounds: &Bounds,
        iteration: usize,
        warm: Option<(Vec<f64>, f64)>,
    ) -> crate::Result<Kriging> {
        let (x, y): (Vec<Vec<f64>>, Vec<f64>) = data
            .iter()
            .filter(|e| e.f.is_finite())
            .map(|e| (e.x.clone(), e.f))
            .unzip();
        let mut params = self
            .kriging
            .clone()
            .input_bounds(bounds.lower().to_vec(), bounds.upper().to_vec())
            .seed(self.seed.wrapping_add(iteration as u64));
        if let Some((ls, nu)) = warm {
            params = params.warm_start(ls, nu);
            if iteration % FULL_FIT_EVERY != 1 {
                params = params.n_starts(1);
            }
        }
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
    fit: Option<SboFit>,
}

impl<P: Problem + ?Sized> Solver<P> for SboSolver<'_> {
    /// The maximin Latin-hypercube design with its true responses.
    fn init(&mut self, ctx: &mut Context<'_, P>) -> crate::Result<()> {
        let (n0, d) = (self.initial_points, ctx.bounds().dim());
        let unit = doe::maximin_latin_hypercube(n0, d, 1, 50 * n0, self.sbo.seed);
        let design = doe::scale_to_bounds(&unit, ctx.bounds().lower(), ctx.bounds().upper());
        // One batch: the design's true evaluations are independent (in parallel natively).
        self.data = ctx.evaluate_many(design)?;
        self.initial = self.data.clone();
        Ok(())
    }

    /// Fit, propose by the inner DE on the surrogate, and either stop (the expected-improvement
    /// rule: `ToleranceReached`) or evaluate the proposal.
    fn next_iter(&mut self, ctx: &mut Context<'_, P>) -> crate::Result<Option<TerminationReason>> {
        let iteration = ctx.state().iteration();
        let warm = self
            .fit
            .as_ref()
            .map(|f| (f.length_scales.clone(), f.nugget));
        let model = self.sbo.fit(&self.data, ctx.bounds(), iteration, warm)?;
        // The incumbent: the best finite objective among the feasible evaluations.
        let y_best = self
            .data
            .iter()
            .filter(|e| e.feasible() && e.f.is_finite())
            .map(|e| e.f)
            .fold(f64::INFINITY, f64::min);
        let infill = if y_best.is_finite() {
            self.sbo.infill
        } else {
            Infill::Mean
        };
        let sp = SurrogateProblem {
            problem: ctx.problem(),
            model: &model,
            infill,
            y_best,
        };
        let d = ctx.bounds().dim();
        let proposal = self.sbo.inner_for(d, iteration).minimize(&sp)?.best.x;
        let pred = model.predict(&proposal)?;
        let ei = if y_best.is_finite() {
            crate::surrogate::ei::expected_improvement(pred.mean, pred.std_dev(), y_best)
        } else {
            0.0
        };
        let (lo, hi) = self
            .data
            .iter()
            .filter(|e| e.f.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), e| {
                (a.min(e.f), b.max(e.f))
            });
        let threshold = self.sbo.stop_ei_fraction * (hi - lo);
        let loo_rmse = model.loo_rmse();
        self.fit = Some(SboFit {
            length_scales: model.length_scales().to_vec(),
            nugget: model.nugget(),
            loo_rmse,
            log_likelihood: model.log_likelihood(),
            expected_improvement: ei,
            threshold,
        });
        if infill == Infill::ExpectedImprovement
            && self.sbo.stop_ei_fraction > 0.0
            && ei <= threshold
        {
            return Ok(Some(TerminationReason::ToleranceReached));
        }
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
            loo_rmse,
            length_scales: model.length_scales().to_vec(),
            nugget: model.nugget(),
            expected_improvement: ei,
        });
        Ok(None)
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
            fit: s.fit,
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
            // −ln EI: the same maximiser, and no plateau of zeros far from the incumbent.
            Infill::ExpectedImprovement => -self.model.log_expected_improvement(x, self.y_best)?,
        })
    }
    fn constraints(&self, x: &[f64]) -> crate::Result<Vec<f64>> {
        self.problem.constraints(x)
    }
}
