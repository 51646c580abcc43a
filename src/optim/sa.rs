//! Simulated annealing for box-bounded continuous problems, for the comparison of the paper's
//! Fig. 17.
//!
//! One iteration is a temperature level of `moves_per_level` Gaussian moves of per-coordinate
//! step `σ_k` (a fraction of the coordinate's range, reflected at the bounds). A worse move is
//! accepted with probability `exp(−Δ/T)`, Δ the objective increase when both points are feasible
//! or the violation increase when both are infeasible (Deb's rules: a feasible move always beats
//! an infeasible current point, an infeasible move from a feasible point is rejected). After each
//! level the temperature is multiplied by `cooling` and the step is adapted towards an acceptance
//! ratio between 0.2 and 0.5 (×1.5 above, ÷1.5 below, within `[1e-9, 0.5]` of the range). The
//! initial temperature is the standard deviation of the objective over the first
//! `initial_samples` random points (1 when it is 0), and the walk starts at the best of them and
//! returns to the best point found every 10 levels.
//!
//! ## References
//! - S. Kirkpatrick, C. D. Gelatt, M. P. Vecchi, *Optimization by Simulated Annealing*, Science
//!   220 (1983) 671–680, doi:10.1126/science.220.4598.671.
//! - A. Corana, M. Marchesi, C. Martini, S. Ridella, *Minimizing multimodal functions of
//!   continuous variables with the "simulated annealing" algorithm*, ACM TOMS 13 (1987) 262–280,
//!   doi:10.1145/29380.29864 (step adaptation).

use super::de::BoundHandling;
use super::executor::{Context, Executor, Solver};
use super::problem::{
    check_stopping, Evaluation, OptimResult, Problem, Stopping, TerminationReason,
};
use crate::error::{in_range, ParamError};
use rand::{Rng, RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;

/// Simulated-annealing settings (builder).
#[derive(Debug, Clone, PartialEq)]
pub struct SimulatedAnnealing {
    moves_per_level: usize,
    cooling: f64,
    initial_step: f64,
    initial_samples: usize,
    stopping: Stopping,
    seed: u64,
}

impl Default for SimulatedAnnealing {
    fn default() -> Self {
        Self::new()
    }
}

impl SimulatedAnnealing {
    /// Defaults: 20 moves per level, cooling 0.9, initial step 0.1 of each range, 10 initial
    /// samples, [`Stopping::default`], seed 0.
    pub fn new() -> Self {
        Self {
            moves_per_level: 20,
            cooling: 0.9,
            initial_step: 0.1,
            initial_samples: 10,
            stopping: Stopping::default(),
            seed: 0,
        }
    }
    /// Moves per temperature level (≥ 1). Defaults to 20.
    pub fn moves_per_level(mut self, n: usize) -> Self {
        self.moves_per_level = n;
        self
    }
    /// Temperature factor per level, in `(0, 1)`. Defaults to 0.9.
    pub fn cooling(mut self, c: f64) -> Self {
        self.cooling = c;
        self
    }
    /// Initial step as a fraction of each coordinate's range, in `(0, 1]`. Defaults to 0.1.
    pub fn initial_step(mut self, s: f64) -> Self {
        self.initial_step = s;
        self
    }
    /// Random points evaluated to set the initial temperature and start (≥ 1). Defaults to 10.
    pub fn initial_samples(mut self, n: usize) -> Self {
        self.initial_samples = n;
        self
    }
    /// Stopping criteria; one iteration is one temperature level. Defaults to
    /// [`Stopping::default`].
    pub fn stopping(mut self, s: Stopping) -> Self {
        self.stopping = s;
        self
    }
    /// Seed of the generator used by [`SimulatedAnnealing::minimize`]. Defaults to 0.
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }
    /// Validates the settings; errors name the field (`sa.cooling`, …).
    pub fn check(&self) -> Result<(), ParamError> {
        in_range("sa.cooling", self.cooling, 1e-6, 1.0 - 1e-12, "")?;
        in_range("sa.initial_step", self.initial_step, 1e-12, 1.0, "")?;
        for (field, v) in [
            ("sa.moves_per_level", self.moves_per_level),
            ("sa.initial_samples", self.initial_samples),
        ] {
            if v == 0 {
                return Err(ParamError::OutOfRange {
                    field: field.into(),
                    value: 0.0,
                    allowed: crate::error::Allowed::whole_at_least(1.0),
                });
            }
        }
        check_stopping(&self.stopping, "sa.stopping")
    }
    /// Minimises `problem` with a PCG generator seeded by [`SimulatedAnnealing::seed`].
    pub fn minimize(&self, problem: &(impl Problem + ?Sized)) -> crate::Result<OptimResult> {
        let mut rng = Pcg64Mcg::seed_from_u64(self.seed);
        self.minimize_with_rng(problem, &mut rng)
    }
    /// Minimises `problem` drawing every random number from `rng`.
    pub fn minimize_with_rng<R: Rng + ?Sized>(
        &self,
        problem: &(impl Problem + ?Sized),
        rng: &mut R,
    ) -> crate::Result<OptimResult> {
        Ok(self.executor(problem, rng)?.run()?.result)
    }
    /// The validated settings as an [`Executor`] of `problem` drawing from `rng`, to add
    /// observers before [`Executor::run`]; stops by [`SimulatedAnnealing::stopping`].
    pub fn executor<'a, P: Problem + ?Sized, R: Rng + ?Sized>(
        &'a self,
        problem: &'a P,
        rng: &'a mut R,
    ) -> Result<Executor<'a, P, SaSolver<'a, R>>, ParamError> {
        self.check()?;
        let solver = SaSolver {
            sa: self,
            rng,
            current: None,
            temp: 1.0,
            step: self.initial_step,
        };
        Ok(Executor::new(problem, solver, self.stopping.clone()))
    }
}

/// An annealing run in progress: the current point, the temperature and the step. One
/// iteration is one temperature level.
pub struct SaSolver<'a, R: ?Sized> {
    sa: &'a SimulatedAnnealing,
    rng: &'a mut R,
    current: Option<Evaluation>,
    temp: f64,
    step: f64,
}

impl<R: ?Sized> SaSolver<'_, R> {
    /// The temperature the next level would run at (after a run: the last level's times the
    /// cooling factor), in objective units.
    pub fn temperature(&self) -> f64 {
        self.temp
    }
}

impl<P: Problem + ?Sized, R: Rng + ?Sized> Solver<P> for SaSolver<'_, R> {
    /// `initial_samples` uniform points: the initial temperature (their objective's standard
    /// deviation, 1 when it is 0 or undefined) and the start (the best of them).
    fn init(&mut self, ctx: &mut Context<'_, P>) -> crate::Result<()> {
        let samples = ctx.evaluate_random(self.sa.initial_samples, self.rng)?;
        let fin: Vec<f64> = samples
            .iter()
            .filter(|e| e.f.is_finite())
            .map(|e| e.f)
            .collect();
        let mut temp = if fin.len() >= 2 {
            let m = fin.iter().sum::<f64>() / fin.len() as f64;
            (fin.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (fin.len() - 1) as f64).sqrt()
        } else {
            0.0
        };
        if !(temp.is_finite() && temp > 0.0) {
            temp = 1.0;
        }
        self.temp = temp;
        self.current = ctx.best().cloned();
        Ok(())
    }

    /// One level of `moves_per_level` moves, then step adaptation and cooling.
    fn next_iter(&mut self, ctx: &mut Context<'_, P>) -> crate::Result<Option<TerminationReason>> {
        let Some(mut current) = self.current.take() else {
            return Ok(None);
        };
        let b = ctx.bounds().clone();
        let d = b.dim();
        let range: Vec<f64> = (0..d).map(|k| b.upper()[k] - b.lower()[k]).collect();
        let (mut accepted, mut moves) = (0usize, 0usize);
        for _ in 0..self.sa.moves_per_level {
            if ctx.exhausted() {
                break;
            }
            let x: Vec<f64> = (0..d)
                .map(|k| {
                    let v = current.x[k] + self.step * range[k] * gauss(self.rng);
                    BoundHandling::Reflect.apply(v, current.x[k], b.lower()[k], b.upper()[k])
                })
                .collect();
            let Some(cand) = ctx.evaluate(x)? else {
                break;
            };
            moves += 1;
            let accept = match (current.feasible(), cand.feasible()) {
                (false, true) => true,
                (true, false) => false,
                (true, true) => metropolis(cand.f - current.f, self.temp, self.rng),
                (false, false) => {
                    metropolis(cand.violation - current.violation, self.temp, self.rng)
                }
            };
            if accept {
                accepted += 1;
                current = cand;
            }
        }
        let ratio = if moves > 0 {
            accepted as f64 / moves as f64
        } else {
            0.0
        };
        if ratio > 0.5 {
            self.step = (self.step * 1.5).min(0.5);
        } else if ratio < 0.2 {
            self.step = (self.step / 1.5).max(1e-9);
        }
        self.temp *= self.sa.cooling;
        // Return to the best point every 10 levels (the walk may have drifted away while hot).
        if ctx.state().iteration() % 10 == 0 {
            if let Some(best) = ctx.best() {
                current = best.clone();
            }
        }
        self.current = Some(current);
        Ok(None)
    }
}

fn metropolis<R: Rng + ?Sized>(delta: f64, temp: f64, rng: &mut R) -> bool {
    if delta <= 0.0 {
        return true;
    }
    if !delta.is_finite() {
        return false;
    }
    let u: f64 = rng.random_range(0.0..1.0);
    u < (-delta / temp).exp()
}

/// A standard normal number (Box–Muller).
pub(crate) fn gauss<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    let u1: f64 = rng.random_range(f64::MIN_POSITIVE..1.0);
    let u2: f64 = rng.random_range(0.0..1.0);
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}
