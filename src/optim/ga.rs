//! A real-coded genetic algorithm, for the comparison of the paper's Fig. 17: binary tournament
//! selection by Deb's feasibility rules, simulated binary crossover (SBX) and polynomial mutation
//! (both in their bounded forms, as in NSGA-II), and elitism (the best `elites` parents replace
//! the worst children).
//!
//! One iteration is one generation of `population` children.
//!
//! ## References
//! - K. Deb, R. B. Agrawal, *Simulated Binary Crossover for Continuous Search Space*, Complex
//!   Systems 9 (1995) 115–148.
//! - K. Deb, Comput. Methods Appl. Mech. Eng. 186 (2000) 311–338,
//!   doi:10.1016/S0045-7825(99)00389-8 (tournament by feasibility rules).
//! - K. Deb, M. Goyal, *A combined genetic adaptive search (GeneAS) for engineering design*,
//!   Computer Science and Informatics 26 (1996) 30–45 (polynomial mutation).

use super::executor::{Context, Executor, Solver};
use super::problem::{
    check_stopping, Bounds, Evaluation, OptimResult, Problem, Stopping, TerminationReason,
};
use crate::error::{in_range, ParamError};
use rand::{Rng, RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;

/// Genetic-algorithm settings (builder).
#[derive(Debug, Clone, PartialEq)]
pub struct GeneticAlgorithm {
    population: usize,
    crossover_probability: f64,
    eta_c: f64,
    mutation_probability: Option<f64>,
    eta_m: f64,
    elites: usize,
    stopping: Stopping,
    seed: u64,
}

impl Default for GeneticAlgorithm {
    fn default() -> Self {
        Self::new()
    }
}

impl GeneticAlgorithm {
    /// Defaults: population 40, crossover probability 0.9, η_c = 15, mutation probability 1/d
    /// per gene, η_m = 20, 2 elites, [`Stopping::default`], seed 0.
    pub fn new() -> Self {
        Self {
            population: 40,
            crossover_probability: 0.9,
            eta_c: 15.0,
            mutation_probability: None,
            eta_m: 20.0,
            elites: 2,
            stopping: Stopping::default(),
            seed: 0,
        }
    }
    /// Population size (even, at least 4). Defaults to 40.
    pub fn population(mut self, n: usize) -> Self {
        self.population = n;
        self
    }
    /// Probability that a pair of parents is crossed, in `[0, 1]`. Defaults to 0.9.
    pub fn crossover_probability(mut self, p: f64) -> Self {
        self.crossover_probability = p;
        self
    }
    /// SBX distribution index η_c (> 0; larger keeps children nearer the parents). Defaults to 15.
    pub fn eta_c(mut self, eta: f64) -> Self {
        self.eta_c = eta;
        self
    }
    /// Per-gene mutation probability in `[0, 1]`; `None` for 1/d. Defaults to `None`.
    pub fn mutation_probability(mut self, p: Option<f64>) -> Self {
        self.mutation_probability = p;
        self
    }
    /// Polynomial-mutation distribution index η_m (> 0). Defaults to 20.
    pub fn eta_m(mut self, eta: f64) -> Self {
        self.eta_m = eta;
        self
    }
    /// Parents kept into the next generation (less than the population). Defaults to 2.
    pub fn elites(mut self, n: usize) -> Self {
        self.elites = n;
        self
    }
    /// Stopping criteria; one iteration is one generation. Defaults to [`Stopping::default`].
    pub fn stopping(mut self, s: Stopping) -> Self {
        self.stopping = s;
        self
    }
    /// Seed of the generator used by [`GeneticAlgorithm::minimize`]. Defaults to 0.
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }
    /// Validates the settings; errors name the field (`ga.population`, …).
    pub fn check(&self) -> Result<(), ParamError> {
        if self.population < 4 || self.population % 2 == 1 {
            return Err(ParamError::OutOfRange {
                field: "ga.population".into(),
                value: self.population as f64,
                allowed: crate::error::Allowed::words("an even whole number of at least 4")
                    .with_lower(4.0, true, "")
                    .whole_number(),
            });
        }
        if self.elites >= self.population {
            return Err(ParamError::OutOfRange {
                field: "ga.elites".into(),
                value: self.elites as f64,
                allowed: crate::error::Allowed::words(format!(
                    "less than ga.population = {}",
                    self.population
                ))
                .with_upper(self.population as f64, false, "")
                .whole_number()
                .relative_to("ga.population"),
            });
        }
        in_range(
            "ga.crossover_probability",
            self.crossover_probability,
            0.0,
            1.0,
            "",
        )?;
        if let Some(p) = self.mutation_probability {
            in_range("ga.mutation_probability", p, 0.0, 1.0, "")?;
        }
        crate::error::positive("ga.eta_c", self.eta_c, "")?;
        crate::error::positive("ga.eta_m", self.eta_m, "")?;
        check_stopping(&self.stopping, "ga.stopping")
    }
    /// Minimises `problem` with a PCG generator seeded by [`GeneticAlgorithm::seed`].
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
    /// observers before [`Executor::run`]; stops by [`GeneticAlgorithm::stopping`].
    pub fn executor<'a, P: Problem + ?Sized, R: Rng + ?Sized>(
        &'a self,
        problem: &'a P,
        rng: &'a mut R,
    ) -> Result<Executor<'a, P, GaSolver<'a, R>>, ParamError> {
        self.check()?;
        let solver = GaSolver {
            ga: self,
            rng,
            pop: Vec::new(),
        };
        Ok(Executor::new(problem, solver, self.stopping.clone()))
    }
}

/// A genetic-algorithm run in progress: the population. One iteration is one generation.
pub struct GaSolver<'a, R: ?Sized> {
    ga: &'a GeneticAlgorithm,
    rng: &'a mut R,
    pop: Vec<Evaluation>,
}

impl<P: Problem + ?Sized, R: Rng + ?Sized> Solver<P> for GaSolver<'_, R> {
    /// `population` uniform points in the bounds.
    fn init(&mut self, ctx: &mut Context<'_, P>) -> crate::Result<()> {
        self.pop = ctx.evaluate_random(self.ga.population, self.rng)?;
        Ok(())
    }

    /// One generation of `population` children, then elitism; cut short, it reports
    /// `MaxEvaluations`.
    fn next_iter(&mut self, ctx: &mut Context<'_, P>) -> crate::Result<Option<TerminationReason>> {
        let n = self.ga.population;
        // The children depend on the parents only, so they are drawn first (as many as the
        // budget leaves room for) and evaluated as one batch, in parallel natively: the same
        // children and values as evaluating each as it is drawn.
        let want = n.min(ctx.remaining());
        let mut xs: Vec<Vec<f64>> = Vec::with_capacity(want);
        while xs.len() < want {
            let (c1, c2) = self.offspring(ctx.bounds());
            xs.push(c1);
            if xs.len() < want {
                xs.push(c2);
            }
        }
        let mut children = ctx.evaluate_many(xs)?;
        let out_of_budget = children.len() < n;
        // Elitism: the best parents replace the worst children.
        let mut parents = self.pop.clone();
        parents.sort_by(rank);
        children.sort_by(rank);
        let keep = self.ga.elites.min(parents.len());
        let mut next: Vec<Evaluation> = parents.into_iter().take(keep).collect();
        next.extend(children.into_iter().take(n.saturating_sub(keep)));
        if next.len() < n {
            // Out of budget mid-generation: fill with the old population's next best.
            let mut old = self.pop.clone();
            old.sort_by(rank);
            next.extend(old.into_iter().skip(keep).take(n - next.len()));
        }
        self.pop = next;
        Ok(out_of_budget.then_some(TerminationReason::MaxEvaluations))
    }
}

impl<R: Rng + ?Sized> GaSolver<'_, R> {
    /// Two children: tournament selection, SBX with probability `crossover_probability`, then
    /// polynomial mutation of each gene with probability `mutation_probability`.
    fn offspring(&mut self, b: &Bounds) -> (Vec<f64>, Vec<f64>) {
        let (ga, d, np) = (self.ga, b.dim(), self.pop.len());
        let pm = ga.mutation_probability.unwrap_or(1.0 / d as f64);
        let p1 = tournament(&self.pop, np, self.rng);
        let p2 = tournament(&self.pop, np, self.rng);
        let (mut c1, mut c2) = (self.pop[p1].x.clone(), self.pop[p2].x.clone());
        let cx: f64 = self.rng.random_range(0.0..1.0);
        if cx <= ga.crossover_probability {
            for k in 0..d {
                let (a, bb) = sbx(c1[k], c2[k], b.lower()[k], b.upper()[k], ga.eta_c, self.rng);
                c1[k] = a;
                c2[k] = bb;
            }
        }
        for c in [&mut c1, &mut c2] {
            for (k, ck) in c.iter_mut().enumerate() {
                let m: f64 = self.rng.random_range(0.0..1.0);
                if m < pm {
                    *ck = poly_mutation(*ck, b.lower()[k], b.upper()[k], ga.eta_m, self.rng);
                }
            }
        }
        (c1, c2)
    }
}

fn rank(a: &Evaluation, b: &Evaluation) -> std::cmp::Ordering {
    if a.better_than(b) {
        std::cmp::Ordering::Less
    } else if b.better_than(a) {
        std::cmp::Ordering::Greater
    } else {
        std::cmp::Ordering::Equal
    }
}

fn tournament<R: Rng + ?Sized>(pop: &[Evaluation], np: usize, rng: &mut R) -> usize {
    let a = rng.random_range(0..np);
    let b = rng.random_range(0..np);
    if pop[b].better_than(&pop[a]) {
        b
    } else {
        a
    }
}

/// Bounded SBX on one coordinate (NSGA-II form); each coordinate is crossed with probability ½.
fn sbx<R: Rng + ?Sized>(x1: f64, x2: f64, lo: f64, hi: f64, eta: f64, rng: &mut R) -> (f64, f64) {
    let s: f64 = rng.random_range(0.0..1.0);
    if s > 0.5 || (x1 - x2).abs() <= 1e-14 {
        return (x1, x2);
    }
    let (y1, y2) = if x1 < x2 { (x1, x2) } else { (x2, x1) };
    let u: f64 = rng.random_range(0.0..1.0);
    let betaq = |beta: f64| {
        let alpha = 2.0 - beta.powf(-(eta + 1.0));
        if u <= 1.0 / alpha {
            (u * alpha).powf(1.0 / (eta + 1.0))
        } else {
            (1.0 / (2.0 - u * alpha)).powf(1.0 / (eta + 1.0))
        }
    };
    let bq1 = betaq(1.0 + 2.0 * (y1 - lo) / (y2 - y1));
    let c1 = (0.5 * ((y1 + y2) - bq1 * (y2 - y1))).clamp(lo, hi);
    let bq2 = betaq(1.0 + 2.0 * (hi - y2) / (y2 - y1));
    let c2 = (0.5 * ((y1 + y2) + bq2 * (y2 - y1))).clamp(lo, hi);
    let swap: f64 = rng.random_range(0.0..1.0);
    if swap < 0.5 {
        (c2, c1)
    } else {
        (c1, c2)
    }
}

/// Bounded polynomial mutation of one coordinate (NSGA-II form).
fn poly_mutation<R: Rng + ?Sized>(y: f64, lo: f64, hi: f64, eta: f64, rng: &mut R) -> f64 {
    let w = hi - lo;
    let (d1, d2) = ((y - lo) / w, (hi - y) / w);
    let u: f64 = rng.random_range(0.0..1.0);
    let p = 1.0 / (eta + 1.0);
    let dq = if u < 0.5 {
        let v = 2.0 * u + (1.0 - 2.0 * u) * (1.0 - d1).powf(eta + 1.0);
        v.powf(p) - 1.0
    } else {
        let v = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * (1.0 - d2).powf(eta + 1.0);
        1.0 - v.powf(p)
    };
    (y + dq * w).clamp(lo, hi)
}
