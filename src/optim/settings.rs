//! The settings each algorithm of the gearbox comparison runs with, derived from the
//! optimisation's budget B (true evaluations per algorithm), its number of design variables d,
//! its seed and its surrogate settings (docs/formats.md, "Settings derived from the budget").
//! One rule, used by `rattlelab optimize`, the JS API's `optimizeAlgorithm` and the benches:
//!
//! - every algorithm: at most B true evaluations and B iterations;
//! - DE: population `NP = max(4, min(10 d, ⌊B / 15⌋))`, so that the budget buys at least 14
//!   generations after the initial population whenever `10 d ≤ B / 15`, and the
//!   population never exceeds Storn and Price's 10 d (the preset, B = 150 and d = 10: NP = 10,
//!   14 generations, where a population of 20 gave 6.5);
//! - GA: the same population rounded down to an even number (its pairs of parents), at least 4;
//! - SA: `n₀ = min(10, max(2, ⌊B / 15⌋))` initial samples, `M = min(20, max(1, ⌊(B − n₀) / 20⌋))`
//!   moves per level, `L = ⌈(B − n₀) / M⌉` levels, and the cooling factor
//!   `c = (T_f / T₀)^(1 / (L − 1))` with `T_f / T₀ = 10⁻³` ([`SA_FINAL_TEMPERATURE_RATIO`]), so
//!   that the last level of the budget runs exactly at the final temperature `T_f` (one level:
//!   `c = T_f / T₀`);
//! - the Kriging loop: `sbo.initial_points`, or `min(max(10 d, d + 3), ⌊B / 2⌋)`.
//!
//! **Initial points.** DE, SA and the GA draw their first points, uniform in the bounds, from
//! one generator seeded with the same seed, so within a seed their first
//! `min(NP, n₀)` points are identical: a common-random-numbers design, which compares the
//! algorithms on the same start and lowers the variance of their differences. The Kriging loop's
//! Latin hypercube comes from its own generator. The result states it ([`INITIAL_POINTS`]).
//!
//! The population rule follows the fixed-budget evidence that small populations win when the
//! budget is a few generations' worth (A. P. Piotrowski, *Review of Differential Evolution
//! population size*, Swarm and Evolutionary Computation 32 (2017) 1–24,
//! doi:10.1016/j.swevo.2016.05.003); the SA schedule is the geometric one of Kirkpatrick et
//! al. with its factor derived from the budget instead of fixed.
//!
//! For every document that `OptimizeFile::validate` accepts (budget 10 … 100 000, and for the
//! Kriging loop `d + 3 ≤` initial points `< budget`), these settings pass each algorithm's own
//! check ([`AlgorithmSettings::check`]), so an accepted document never fails on its own derived
//! settings; `tests/optimize.rs` checks it over the whole accepted range.

use super::de::DifferentialEvolution;
use super::executor::Progress;
use super::ga::GeneticAlgorithm;
use super::gearbox::Algorithm;
use super::problem::{Evaluation, OptimResult, Problem, Stopping};
use super::sa::SimulatedAnnealing;
use super::sbo::{Infill, SboResult, SboStep, SurrogateOptimizer, Tolerance};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

/// The four algorithms' settings for one optimisation (builders, checked by
/// [`AlgorithmSettings::check`]).
#[derive(Debug, Clone, PartialEq)]
pub struct AlgorithmSettings {
    /// Differential evolution.
    pub de: DifferentialEvolution,
    /// Simulated annealing.
    pub sa: SimulatedAnnealing,
    /// The genetic algorithm.
    pub ga: GeneticAlgorithm,
    /// The Kriging loop.
    pub sbo: SurrogateOptimizer,
    /// The seed of the generator of DE, SA and the GA (the Kriging loop seeds itself with it).
    pub seed: u64,
}

/// One run with derived settings: the result and, for the Kriging loop, its steps and initial
/// design.
#[derive(Debug, Clone, PartialEq)]
pub struct SettingsRun {
    /// Best point, counts, termination and history.
    pub result: OptimResult,
    /// The Kriging loop's infill steps (`None` for the others).
    pub sbo_steps: Option<Vec<SboStep>>,
    /// The Kriging loop's initial design with its true responses (`None` for the others).
    pub sbo_initial: Option<Vec<Evaluation>>,
    /// The surrogate loop's last model and stopping threshold, for `sbo` only.
    pub sbo_fit: Option<crate::optim::sbo::SboFit>,
}

/// Generations DE and the GA are given at least, after the initial population, when
/// `10 d ≤ B / 15` does not cap the population first: `NP = ⌊B / (this + 1)⌋`.
pub const MIN_GENERATIONS: usize = 14;

/// SA's final temperature as a fraction of its initial one (the standard deviation of the
/// objective over the initial samples): at 10⁻³ a worsening of one standard deviation is accepted
/// with probability e⁻¹⁰⁰⁰, so the last levels are a descent.
pub const SA_FINAL_TEMPERATURE_RATIO: f64 = 1e-3;

/// What the result says of the initial points (the `initial_points` field of `rattlelab
/// optimize`'s output).
pub const INITIAL_POINTS: &str = "shared: within a seed DE, SA and the GA draw their first points \
     from one generator seeded alike, so their first min(population, SA samples) points are \
     identical (common random numbers); the Kriging loop's Latin hypercube is drawn apart";

/// DE's population for `budget` true evaluations and `d` variables:
/// `max(4, min(10 d, ⌊budget / 15⌋))`.
pub fn de_population(budget: usize, d: usize) -> usize {
    (10 * d).min(budget / (MIN_GENERATIONS + 1)).max(4)
}

/// The GA's population: DE's rounded down to an even number, at least 4.
pub fn ga_population(budget: usize, d: usize) -> usize {
    let p = de_population(budget, d);
    (p - p % 2).max(4)
}

/// SA's schedule for a budget: initial samples, moves per level, levels and cooling factor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SaSchedule {
    /// Random points evaluated first (initial temperature and start), n₀.
    pub initial_samples: usize,
    /// Moves per temperature level, M.
    pub moves_per_level: usize,
    /// Temperature levels the rest of the budget makes, `L = ⌈(B − n₀) / M⌉` (the last may be
    /// short).
    pub levels: usize,
    /// Temperature factor per level, `(T_f / T₀)^(1 / (L − 1))`.
    pub cooling: f64,
}

/// SA's schedule for `budget` true evaluations (at least 3): the last of its levels runs at
/// [`SA_FINAL_TEMPERATURE_RATIO`] times the initial temperature.
pub fn sa_schedule(budget: usize) -> SaSchedule {
    let n0 = (budget / 15)
        .clamp(2, 10)
        .min(budget.saturating_sub(1))
        .max(1);
    let rest = budget.saturating_sub(n0).max(1);
    let moves = (rest / 20).clamp(1, 20);
    let levels = rest.div_ceil(moves);
    let cooling = if levels >= 2 {
        SA_FINAL_TEMPERATURE_RATIO.powf(1.0 / (levels - 1) as f64)
    } else {
        SA_FINAL_TEMPERATURE_RATIO
    };
    SaSchedule {
        initial_samples: n0,
        moves_per_level: moves,
        levels,
        cooling,
    }
}

/// The Kriging loop's initial design without `sbo.initial_points`: `min(max(10 d, d + 3),
/// ⌊budget / 2⌋)` points (at least d + 3 exactly when `budget ≥ 2 (d + 3)`).
pub fn default_initial_points(budget: usize, d: usize) -> usize {
    (10 * d).max(d + 3).min(budget / 2)
}

impl AlgorithmSettings {
    /// The settings for `budget` true evaluations per algorithm, `d` variables, `seed` and the
    /// surrogate settings `(initial points, infill, tolerance in objective units)`.
    pub fn derive(budget: usize, d: usize, seed: u64, sbo: (Option<usize>, Infill, f64)) -> Self {
        let stop = Stopping {
            max_evaluations: budget,
            max_iterations: budget,
            ..Stopping::default()
        };
        let (n0, infill, tol) = sbo;
        Self {
            de: DifferentialEvolution::new()
                .population(de_population(budget, d))
                .stopping(stop.clone())
                .seed(seed),
            sa: {
                let sched = sa_schedule(budget);
                SimulatedAnnealing::new()
                    .initial_samples(sched.initial_samples)
                    .moves_per_level(sched.moves_per_level)
                    .cooling(sched.cooling)
                    .stopping(stop.clone())
                    .seed(seed)
            },
            ga: GeneticAlgorithm::new()
                .population(ga_population(budget, d))
                .stopping(stop)
                .seed(seed),
            sbo: SurrogateOptimizer::new()
                .initial_points(Some(n0.unwrap_or(default_initial_points(budget, d))))
                .max_evaluations(budget)
                .infill(infill)
                .tolerance(Tolerance::Absolute(tol))
                .seed(seed),
            seed,
        }
    }

    /// Checks the settings of `algorithm` for `d` variables by the algorithm's own rules.
    pub fn check(&self, algorithm: Algorithm, d: usize) -> crate::Result<()> {
        match algorithm {
            Algorithm::De => self.de.check()?,
            Algorithm::Sa => self.sa.check()?,
            Algorithm::Ga => self.ga.check()?,
            Algorithm::Sbo => {
                self.sbo.check(d)?;
            }
        }
        Ok(())
    }

    /// Runs `algorithm` on `problem`; `progress(evaluations)` after every true evaluation
    /// (`false` cancels: the result ends with `Cancelled`, its history and best so far).
    pub fn run<P: Problem + ?Sized>(
        &self,
        algorithm: Algorithm,
        problem: &P,
        progress: &mut dyn FnMut(usize) -> bool,
    ) -> crate::Result<SettingsRun> {
        let mut rng = Pcg64Mcg::seed_from_u64(self.seed);
        let mut watch = Progress(progress);
        let plain = |result| SettingsRun {
            result,
            sbo_steps: None,
            sbo_initial: None,
            sbo_fit: None,
        };
        Ok(match algorithm {
            Algorithm::De => {
                let ex = self.de.executor(problem, &mut rng)?;
                plain(ex.observe(&mut watch).run()?.result)
            }
            Algorithm::Sa => {
                let ex = self.sa.executor(problem, &mut rng)?;
                plain(ex.observe(&mut watch).run()?.result)
            }
            Algorithm::Ga => {
                let ex = self.ga.executor(problem, &mut rng)?;
                plain(ex.observe(&mut watch).run()?.result)
            }
            Algorithm::Sbo => {
                let r = SboResult::from(self.sbo.executor(problem)?.observe(&mut watch).run()?);
                let result = OptimResult {
                    best: r.best,
                    evaluations: r.evaluations,
                    iterations: r.history.points.last().map_or(0, |p| p.iteration),
                    termination: r.termination,
                    history: r.history,
                };
                SettingsRun {
                    result,
                    sbo_steps: Some(r.steps),
                    sbo_initial: Some(r.initial),
                    sbo_fit: r.fit,
                }
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optim::executor::EvaluationLog;
    use crate::optim::problem::{Bounds, FnProblem};

    /// Budgets over the whole accepted range 10 … 100 000.
    fn budgets() -> Vec<usize> {
        let mut b: Vec<usize> = (10..=400).collect();
        b.extend([997, 1500, 10_000, 33_333, 100_000]);
        b
    }

    #[test]
    fn the_sa_schedule_reaches_its_final_temperature_on_the_last_level_of_the_budget() {
        for budget in budgets() {
            let s = sa_schedule(budget);
            let rest = budget - s.initial_samples;
            assert!(
                s.initial_samples >= 2 && s.initial_samples < budget,
                "{budget}: {s:?}"
            );
            // L levels of M moves: the first L − 1 full, the last takes what is left.
            assert!((s.levels - 1) * s.moves_per_level < rest, "{budget}: {s:?}");
            assert!(rest <= s.levels * s.moves_per_level, "{budget}: {s:?}");
            // Level ℓ runs at T₀ c^(ℓ−1): the last one at T_f.
            let last = s.cooling.powi(s.levels as i32 - 1);
            let rel = (last - SA_FINAL_TEMPERATURE_RATIO).abs() / SA_FINAL_TEMPERATURE_RATIO;
            assert!(rel < 1e-9, "{budget}: c^(L-1) = {last}");
            let sa = AlgorithmSettings::derive(budget, 3, 1, (None, Infill::Mean, 0.0)).sa;
            assert!(sa.check().is_ok(), "{budget}: {:?}", sa.check());
        }
    }

    #[test]
    fn an_annealing_run_spends_the_budget_in_the_planned_levels_ending_at_the_final_temperature() {
        let bounds = Bounds::new(vec![-2.0; 3], vec![2.0; 3]).unwrap();
        let problem = FnProblem::new(bounds, |x: &[f64]| x.iter().map(|v| v * v).sum());
        for budget in [10, 37, 150, 400] {
            let s = sa_schedule(budget);
            let sa = AlgorithmSettings::derive(budget, 3, 7, (None, Infill::Mean, 0.0)).sa;
            let mut rng = Pcg64Mcg::seed_from_u64(7);
            let mut log = EvaluationLog::default();
            let out = sa
                .executor(&problem, &mut rng)
                .unwrap()
                .observe(&mut log)
                .run()
                .unwrap();
            assert_eq!(out.result.evaluations, budget);
            assert_eq!(out.result.iterations, s.levels);
            let after = out.solver.temperature();
            // T₀: the sample standard deviation of the first n₀ objective values.
            let f: Vec<f64> = log.evaluations[..s.initial_samples]
                .iter()
                .map(|e| e.f)
                .collect();
            let m = f.iter().sum::<f64>() / f.len() as f64;
            let var = f.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (f.len() - 1) as f64;
            let t0 = var.sqrt();
            // After the last level the factor was applied once more.
            let last_level = after / s.cooling;
            let rel = (last_level - t0 * SA_FINAL_TEMPERATURE_RATIO).abs() / t0;
            assert!(rel < 1e-9, "{budget}: {last_level} against {t0} × 1e-3");
        }
    }

    #[test]
    fn de_and_ga_populations_buy_the_stated_generations_within_the_budget() {
        for budget in budgets() {
            for d in 1..=12 {
                let np = de_population(budget, d);
                let ng = ga_population(budget, d);
                assert!(np >= 4 && np <= (10 * d).max(4), "{budget}, {d}: {np}");
                assert!(
                    ng >= 4 && ng % 2 == 0 && ng <= np.max(4),
                    "{budget}, {d}: {ng}"
                );
                // Generations after the initial population.
                let generations = (budget - np) / np;
                if 10 * d >= budget / 15 && budget / 15 >= 4 {
                    assert!(
                        generations >= MIN_GENERATIONS,
                        "{budget}, {d}: {generations}"
                    );
                }
                let s = AlgorithmSettings::derive(budget, d, 1, (None, Infill::Mean, 0.0));
                assert!(
                    s.de.check().is_ok() && s.ga.check().is_ok(),
                    "{budget}, {d}"
                );
            }
        }
    }
}
