//! The settings each algorithm of the gearbox comparison runs with, derived from the
//! optimisation's budget, its number of design variables d, its seed and its surrogate settings
//! (docs/formats.md, "Optimisation"). One rule, used by `rattlelab optimize`, the JS API's
//! `optimizeAlgorithm` and the benches:
//!
//! - every algorithm: at most `budget` true evaluations and `budget` iterations;
//! - DE: population `NP = max(4, min(clamp(4 d, 8, 20), ⌊budget / 4⌋))`;
//! - GA: the same population rounded down to an even number (its pairs of parents), at least 4;
//! - SA: the defaults of [`SimulatedAnnealing::new`] (10 initial samples, 20 moves per level);
//! - the Kriging loop: `sbo.initial_points`, or `min(max(10 d, d + 3), ⌊budget / 2⌋)`.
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

/// DE's population for `budget` true evaluations and `d` variables (at least 4).
pub fn de_population(budget: usize, d: usize) -> usize {
    (4 * d).clamp(8, 20).min(budget / 4).max(4)
}

/// The GA's population: DE's rounded down to an even number, at least 4.
pub fn ga_population(budget: usize, d: usize) -> usize {
    let p = de_population(budget, d);
    (p - p % 2).max(4)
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
            sa: SimulatedAnnealing::new().stopping(stop.clone()).seed(seed),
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
