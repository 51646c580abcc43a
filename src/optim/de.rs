//! Differential evolution, as the paper's (16)–(20) with the corrections of docs/model.md section 5.
//!
//! - Initialisation (17): `x_ij(0) = x_j^L + rand(0,1) (x_j^U − x_j^L)`, inside the bounds.
//! - Mutation (18), DE/rand/1: `V_i = X_r1 + F (X_r2 − X_r3)` with r1, r2, r3 distinct from each
//!   other and from i, F in `[0.5, 1]`. Options: DE/best/1 (`V_i = X_best + F (X_r1 − X_r2)`)
//!   and DE/current-to-pbest/1 with an archive of replaced parents (`V_i = X_i +
//!   F (X_pbest − X_i) + F (X_r1 − X̃_r2)`), and JADE's adaptive F and CR.
//! - Bound handling of the mutant: [`BoundHandling`] (default: midpoint between the target's
//!   coordinate and the violated bound, as JADE).
//! - Crossover (19), binomial, between the mutant `V_i` and the *target* `X_i(g)` (the paper
//!   writes `V_i(g)`): `U_ij = V_ij` if `rand ≤ CR` or `j = j_rand`, else `X_ij`; CR in
//!   `[0.85, 1]`; gene `j_rand` always comes from the mutant.
//! - Selection (20), greedy: the *trial* `U_i` replaces `X_i` when it is not worse (the paper
//!   writes `X_i(g+1)`), by Deb's feasibility rules when there are constraints.
//!
//! The paper's ranges for F and CR are enforced for the paper's variant (DE/rand/1 with fixed F
//! and CR); the other strategies accept `0 < F ≤ 2`, `0 ≤ CR ≤ 1`.
//!
//! ## References
//! - R. Storn, K. Price, *Differential Evolution – A Simple and Efficient Heuristic for Global
//!   Optimization over Continuous Spaces*, J. Global Optimization 11 (1997) 341–359,
//!   doi:10.1023/A:1008202821328.
//! - J. Zhang, A. C. Sanderson, *JADE: Adaptive Differential Evolution With Optional External
//!   Archive*, IEEE Trans. Evolutionary Computation 13 (2009) 945–958,
//!   doi:10.1109/TEVC.2009.2014613.
//! - K. Deb, Comput. Methods Appl. Mech. Eng. 186 (2000) 311–338,
//!   doi:10.1016/S0045-7825(99)00389-8 (constraints).

use super::executor::{Context, Executor, Solver};
use super::problem::{
    check_stopping, Bounds, Evaluation, OptimResult, Problem, Stopping, TerminationReason,
};
use crate::error::{in_range, ParamError};
use rand::{Rng, RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;

/// The mutation strategy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Strategy {
    /// DE/rand/1, the paper's (18).
    Rand1,
    /// DE/best/1: the best member as the base vector.
    Best1,
    /// DE/current-to-pbest/1 with an external archive (JADE); `p` in `(0, 1]` is the fraction of
    /// the population the "pbest" member is drawn from (JADE: 0.05–0.2).
    CurrentToPBest1 {
        /// Top fraction of the population, `0 < p ≤ 1`.
        p: f64,
    },
}

/// What to do with a mutant coordinate outside the bounds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BoundHandling {
    /// Midway between the target's coordinate and the violated bound.
    MidpointToBound,
    /// Mirror at the violated bound (repeatedly, so it always lands inside).
    Reflect,
    /// Clamp onto the bound.
    Clip,
}

impl BoundHandling {
    pub(crate) fn apply(self, v: f64, target: f64, lo: f64, hi: f64) -> f64 {
        if (lo..=hi).contains(&v) {
            return v;
        }
        match self {
            BoundHandling::MidpointToBound => {
                if v < lo {
                    0.5 * (target + lo)
                } else {
                    0.5 * (target + hi)
                }
            }
            BoundHandling::Reflect => {
                let w = hi - lo;
                let t = (v - lo).rem_euclid(2.0 * w);
                (lo + if t <= w { t } else { 2.0 * w - t }).clamp(lo, hi)
            }
            BoundHandling::Clip => v.clamp(lo, hi),
        }
    }
}

/// Differential-evolution settings (builder). Run it with [`DifferentialEvolution::minimize`].
#[derive(Debug, Clone, PartialEq)]
pub struct DifferentialEvolution {
    population: usize,
    f: f64,
    cr: f64,
    strategy: Strategy,
    adaptive: bool,
    jade_c: f64,
    bound_handling: BoundHandling,
    stopping: Stopping,
    seed: u64,
}

impl Default for DifferentialEvolution {
    fn default() -> Self {
        Self::new()
    }
}

impl DifferentialEvolution {
    /// Defaults: population 20, F = 0.7, CR = 0.9, DE/rand/1, fixed F and CR, midpoint-to-bound,
    /// [`Stopping::default`], seed 0.
    pub fn new() -> Self {
        Self {
            population: 20,
            f: 0.7,
            cr: 0.9,
            strategy: Strategy::Rand1,
            adaptive: false,
            jade_c: 0.1,
            bound_handling: BoundHandling::MidpointToBound,
            stopping: Stopping::default(),
            seed: 0,
        }
    }
    /// Population size NP (at least 4). Defaults to 20.
    pub fn population(mut self, n: usize) -> Self {
        self.population = n;
        self
    }
    /// Scale factor F (the initial μ_F when adaptive). Defaults to 0.7.
    pub fn f(mut self, f: f64) -> Self {
        self.f = f;
        self
    }
    /// Crossover probability CR (the initial μ_CR when adaptive). Defaults to 0.9.
    pub fn cr(mut self, cr: f64) -> Self {
        self.cr = cr;
        self
    }
    /// Mutation strategy. Defaults to [`Strategy::Rand1`].
    pub fn strategy(mut self, s: Strategy) -> Self {
        self.strategy = s;
        self
    }
    /// JADE adaptation of F (Cauchy, Lehmer mean) and CR (normal, arithmetic mean) with learning
    /// rate `c` in `(0, 1]` (JADE: 0.1); `None` keeps F and CR fixed. Defaults to `None`.
    pub fn adaptive(mut self, c: Option<f64>) -> Self {
        self.adaptive = c.is_some();
        self.jade_c = c.unwrap_or(0.1);
        self
    }
    /// Bound handling. Defaults to [`BoundHandling::MidpointToBound`].
    pub fn bound_handling(mut self, b: BoundHandling) -> Self {
        self.bound_handling = b;
        self
    }
    /// Stopping criteria; one iteration is one generation. Defaults to [`Stopping::default`].
    pub fn stopping(mut self, s: Stopping) -> Self {
        self.stopping = s;
        self
    }
    /// Seed of the PCG generator used by [`DifferentialEvolution::minimize`]. Defaults to 0.
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Validates the settings; errors name the field (`de.f`, `de.cr`, `de.population`, …).
    pub fn check(&self) -> Result<(), ParamError> {
        if self.population < 4 {
            return Err(ParamError::OutOfRange {
                field: "de.population".into(),
                value: self.population as f64,
                allowed: crate::error::Allowed::whole_at_least(4.0),
            });
        }
        if self.strategy == Strategy::Rand1 && !self.adaptive {
            in_range("de.f", self.f, 0.5, 1.0, "")?;
            in_range("de.cr", self.cr, 0.85, 1.0, "")?;
        } else {
            in_range("de.f", self.f, f64::MIN_POSITIVE, 2.0, "")?;
            in_range("de.cr", self.cr, 0.0, 1.0, "")?;
        }
        if let Strategy::CurrentToPBest1 { p } = self.strategy {
            in_range("de.strategy.p", p, f64::MIN_POSITIVE, 1.0, "")?;
        }
        if self.adaptive {
            in_range("de.adaptive", self.jade_c, f64::MIN_POSITIVE, 1.0, "")?;
        }
        check_stopping(&self.stopping, "de.stopping")
    }

    /// Minimises `problem` with a PCG generator seeded by [`DifferentialEvolution::seed`].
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
    /// observers (progress, cancel, logs) before [`Executor::run`]; stops by
    /// [`DifferentialEvolution::stopping`].
    pub fn executor<'a, P: Problem + ?Sized, R: Rng + ?Sized>(
        &'a self,
        problem: &'a P,
        rng: &'a mut R,
    ) -> Result<Executor<'a, P, DeSolver<'a, R>>, ParamError> {
        self.check()?;
        let solver = DeSolver {
            de: self,
            rng,
            pop: Vec::new(),
            archive: Vec::new(),
            mu: (self.f, self.cr),
        };
        Ok(Executor::new(problem, solver, self.stopping.clone()))
    }
}

/// A differential-evolution run in progress: the population, the archive (current-to-pbest)
/// and JADE's μ_F and μ_CR. One iteration is one generation.
pub struct DeSolver<'a, R: ?Sized> {
    de: &'a DifferentialEvolution,
    rng: &'a mut R,
    pop: Vec<Evaluation>,
    archive: Vec<Vec<f64>>,
    mu: (f64, f64),
}

impl<P: Problem + ?Sized, R: Rng + ?Sized> Solver<P> for DeSolver<'_, R> {
    /// The paper's (17): `population` uniform points in the bounds.
    fn init(&mut self, ctx: &mut Context<'_, P>) -> crate::Result<()> {
        self.pop = ctx.evaluate_random(self.de.population, self.rng)?;
        Ok(())
    }

    /// One generation: a trial per member (mutation, crossover, greedy selection); cut short,
    /// it reports `MaxEvaluations`.
    /// One generation. DE/rand/1 and DE/best/1 draw every trial from the current population
    /// first and evaluate them as one batch (in parallel natively): the same trials, values
    /// and selections as one after the other. DE/current-to-pbest/1 draws from the archive,
    /// which grows during the generation, so it evaluates each trial as it is drawn.
    fn next_iter(&mut self, ctx: &mut Context<'_, P>) -> crate::Result<Option<TerminationReason>> {
        let np = self.de.population;
        let best_idx = best_index(&self.pop);
        let mut order: Vec<usize> = (0..np).collect();
        let archive = matches!(self.de.strategy, Strategy::CurrentToPBest1 { .. });
        if archive {
            order.sort_by(|&a, &b| rank(&self.pop[a], &self.pop[b]));
        }
        let mut next = self.pop.clone();
        let (mut s_f, mut s_cr) = (Vec::new(), Vec::new());
        let mut stopped_mid = false;
        let mut draws: Vec<(f64, f64, Vec<f64>)> = Vec::new();
        let room = if archive { 0 } else { np.min(ctx.remaining()) };
        for i in 0..room {
            draws.push(self.trial(i, best_idx, &order, ctx.bounds()));
        }
        let mut batch = ctx
            .evaluate_many(draws.iter_mut().map(|d| std::mem::take(&mut d.2)).collect())?
            .into_iter();
        for (i, slot) in next.iter_mut().enumerate() {
            let ((fi, cri), trial) = if archive {
                if ctx.exhausted() {
                    stopped_mid = true;
                    break;
                }
                let (fi, cri, u) = self.trial(i, best_idx, &order, ctx.bounds());
                ((fi, cri), ctx.evaluate(u)?)
            } else {
                let fc = draws.get(i).map_or((0.0, 0.0), |d| (d.0, d.1));
                (fc, batch.next())
            };
            let Some(trial) = trial else {
                stopped_mid = true;
                break;
            };
            if !self.pop[i].better_than(&trial) {
                if trial.better_than(&self.pop[i]) {
                    s_f.push(fi);
                    s_cr.push(cri);
                    if archive {
                        self.archive.push(self.pop[i].x.clone());
                    }
                }
                *slot = trial;
            }
        }
        self.end_generation(&s_f, &s_cr);
        self.pop = next;
        Ok(stopped_mid.then_some(TerminationReason::MaxEvaluations))
    }
}

impl<R: Rng + ?Sized> DeSolver<'_, R> {
    /// Member `i`'s F and CR (sampled when adaptive) and its trial vector.
    fn trial(
        &mut self,
        i: usize,
        best: usize,
        order: &[usize],
        b: &Bounds,
    ) -> (f64, f64, Vec<f64>) {
        let (fi, cri) = if self.de.adaptive {
            (
                sample_f(self.mu.0, self.rng),
                sample_cr(self.mu.1, self.rng),
            )
        } else {
            (self.de.f, self.de.cr)
        };
        let v = self.mutant(i, fi, best, order, b);
        let u = self.crossover(i, &v, cri);
        (fi, cri, u)
    }
    /// The mutant `V_i` (18) of the strategy, brought inside the bounds.
    fn mutant(&mut self, i: usize, fi: f64, best: usize, order: &[usize], b: &Bounds) -> Vec<f64> {
        let (pop, np, d) = (&self.pop, self.de.population, b.dim());
        let xi = &pop[i].x;
        let mut v = vec![0.0; d];
        match self.de.strategy {
            Strategy::Rand1 => {
                let [r1, r2, r3] = distinct::<3, _>(np, i, self.rng);
                for (k, vk) in v.iter_mut().enumerate() {
                    *vk = pop[r1].x[k] + fi * (pop[r2].x[k] - pop[r3].x[k]);
                }
            }
            Strategy::Best1 => {
                let [r1, r2] = distinct::<2, _>(np, i, self.rng);
                for (k, vk) in v.iter_mut().enumerate() {
                    *vk = pop[best].x[k] + fi * (pop[r1].x[k] - pop[r2].x[k]);
                }
            }
            Strategy::CurrentToPBest1 { p } => {
                let top = ((p * np as f64).ceil() as usize).clamp(1, np);
                let pb = order[self.rng.random_range(0..top)];
                let [r1] = distinct::<1, _>(np, i, self.rng);
                // r2 from population ∪ archive, distinct from i and r1.
                let r2 = loop {
                    let r = self.rng.random_range(0..np + self.archive.len());
                    if r != i && r != r1 {
                        break r;
                    }
                };
                let x2: &[f64] = if r2 < np {
                    &pop[r2].x
                } else {
                    &self.archive[r2 - np]
                };
                for k in 0..d {
                    v[k] = xi[k] + fi * (pop[pb].x[k] - xi[k]) + fi * (pop[r1].x[k] - x2[k]);
                }
            }
        }
        for k in 0..d {
            v[k] = self
                .de
                .bound_handling
                .apply(v[k], xi[k], b.lower()[k], b.upper()[k]);
        }
        v
    }

    /// Binomial crossover (19) between the mutant and the target `X_i`.
    fn crossover(&mut self, i: usize, v: &[f64], cri: f64) -> Vec<f64> {
        let xi = &self.pop[i].x;
        let d = v.len();
        let j_rand = self.rng.random_range(0..d);
        (0..d)
            .map(|k| {
                let c: f64 = self.rng.random_range(0.0..1.0);
                if k == j_rand || c <= cri {
                    v[k]
                } else {
                    xi[k]
                }
            })
            .collect()
    }

    /// Trims the archive to the population size and adapts μ_F and μ_CR (JADE).
    fn end_generation(&mut self, s_f: &[f64], s_cr: &[f64]) {
        while self.archive.len() > self.de.population {
            let r = self.rng.random_range(0..self.archive.len());
            self.archive.swap_remove(r);
        }
        if self.de.adaptive && !s_f.is_empty() {
            let c = self.de.jade_c;
            let mean_cr = s_cr.iter().sum::<f64>() / s_cr.len() as f64;
            let lehmer = s_f.iter().map(|f| f * f).sum::<f64>() / s_f.iter().sum::<f64>();
            self.mu.1 = (1.0 - c) * self.mu.1 + c * mean_cr;
            self.mu.0 = (1.0 - c) * self.mu.0 + c * lehmer;
        }
    }
}

/// Deb-rule ordering (better first).
fn rank(a: &Evaluation, b: &Evaluation) -> std::cmp::Ordering {
    if a.better_than(b) {
        std::cmp::Ordering::Less
    } else if b.better_than(a) {
        std::cmp::Ordering::Greater
    } else {
        std::cmp::Ordering::Equal
    }
}

fn best_index(pop: &[Evaluation]) -> usize {
    let mut b = 0;
    for i in 1..pop.len() {
        if pop[i].better_than(&pop[b]) {
            b = i;
        }
    }
    b
}

/// `N` indices in `0..np`, distinct from each other and from `i`.
fn distinct<const N: usize, R: Rng + ?Sized>(np: usize, i: usize, rng: &mut R) -> [usize; N] {
    let mut out = [0usize; N];
    for k in 0..N {
        out[k] = loop {
            let r = rng.random_range(0..np);
            if r != i && !out[..k].contains(&r) {
                break r;
            }
        };
    }
    out
}

/// JADE: F ~ Cauchy(μ_F, 0.1), regenerated while ≤ 0, truncated at 1.
fn sample_f<R: Rng + ?Sized>(mu: f64, rng: &mut R) -> f64 {
    loop {
        let u: f64 = rng.random_range(0.0..1.0);
        let f = mu + 0.1 * (std::f64::consts::PI * (u - 0.5)).tan();
        if f > 0.0 {
            return f.min(1.0);
        }
    }
}

/// JADE: CR ~ N(μ_CR, 0.1) clamped to `[0, 1]` (Box–Muller).
fn sample_cr<R: Rng + ?Sized>(mu: f64, rng: &mut R) -> f64 {
    let u1: f64 = rng.random_range(f64::MIN_POSITIVE..1.0);
    let u2: f64 = rng.random_range(0.0..1.0);
    let z = (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos();
    (mu + 0.1 * z).clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bound_handling_lands_inside() {
        for b in [
            BoundHandling::MidpointToBound,
            BoundHandling::Reflect,
            BoundHandling::Clip,
        ] {
            for v in [-7.3, -1.0, 0.5, 2.0, 13.9] {
                let r = b.apply(v, 0.25, 0.0, 1.0);
                assert!((0.0..=1.0).contains(&r), "{b:?} {v} -> {r}");
            }
        }
        assert_eq!(BoundHandling::Reflect.apply(1.25, 0.5, 0.0, 1.0), 0.75);
        assert_eq!(
            BoundHandling::MidpointToBound.apply(-3.0, 0.5, 0.0, 1.0),
            0.25
        );
    }

    #[test]
    fn distinct_indices_exclude_target() {
        let mut rng = Pcg64Mcg::seed_from_u64(3);
        for _ in 0..200 {
            let [a, b, c] = distinct::<3, _>(4, 2, &mut rng);
            assert!(a != b && b != c && a != c && ![a, b, c].contains(&2));
        }
    }
}
