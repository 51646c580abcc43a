//! Statistics of the algorithm comparison over seeds (docs/formats.md, "Optimisation",
//! `statistics`): an optimisation document with `seeds: N` runs every algorithm with the seeds
//! `seed, seed + 1, …, seed + N − 1`, and the comparison is reported as the median and the
//! interquartile range over those seeds, never as one run.
//!
//! - **Quantiles** ([`quantile`]): linear interpolation between order statistics, Hyndman and
//!   Fan's definition 7 (the default of R and NumPy): for `n` sorted values `x₀ ≤ … ≤ x_{n−1}`
//!   and `0 ≤ p ≤ 1`, `h = (n − 1) p` and `Q(p) = x_⌊h⌋ + (h − ⌊h⌋)(x_⌊h⌋+1 − x_⌊h⌋)`. The
//!   median is `Q(0.5)`, the quartiles `Q(0.25)` and `Q(0.75)`. A run with nothing feasible yet
//!   counts as `+∞` (worse than every feasible value, as Deb's rules rank it); a quantile that
//!   falls on or next to such a run is `null`.
//! - **Best so far** on a common grid of evaluation counts `s, 2 s, …, B` with
//!   `s = ⌈B / 50⌉` (B the budget): for each run, the best feasible Y_r recorded at the end of
//!   the last iteration (generation, temperature level, infill step) that ended within that many
//!   evaluations (the history holds one point per iteration; between two of them the best is
//!   held).
//! - **Final best**: each run's best design's Y_r (`+∞` when infeasible).
//! - **Pairs**: for every two algorithms, over the seeds where both finished, in how many the
//!   first's final best is lower, the second's, or both equal ("GA beats DE in k of n seeds").
//!
//! Only finished runs (`status` `done`) count; cancelled and failed runs are listed with their
//! seed but left out of the statistics, so a page that cancels keeps the seeds that finished.
//!
//! ## References
//! - R. J. Hyndman, Y. Fan, *Sample Quantiles in Statistical Packages*, The American
//!   Statistician 50 (1996) 361–365, doi:10.1080/00031305.1996.10473566.

use super::gearbox::{
    initial_design, run_algorithm, AlgorithmResult, BudgetLimits, Optimization, OptimizationResult,
};
use crate::error::{whole, Allowed, Error, ParamError};
use crate::model::gearbox::Gearbox;
use serde::{Deserialize, Serialize};

/// Largest number of seeds of an optimisation document.
pub const MAX_SEEDS: usize = 1000;

/// Points of the common grid of evaluation counts, at most (`s = ⌈B / 50⌉`).
pub const GRID_POINTS: usize = 50;

/// The definition of the quantiles, as the result states it.
pub const QUANTILE_DEFINITION: &str =
    "Hyndman-Fan type 7: linear interpolation between order statistics, h = (n - 1) p";

/// The sample quantile `Q(p)` of `sorted` (ascending, `+∞` allowed) by Hyndman and Fan's
/// definition 7; `None` for no values, a `p` outside `[0, 1]`, or when the result would lean on
/// a `+∞` value.
pub fn quantile(sorted: &[f64], p: f64) -> Option<f64> {
    if sorted.is_empty() || !(0.0..=1.0).contains(&p) {
        return None;
    }
    let h = (sorted.len() - 1) as f64 * p;
    let lo = h.floor() as usize;
    let frac = h - lo as f64;
    let a = sorted[lo];
    let q = if frac == 0.0 {
        a
    } else {
        a + frac * (sorted[lo + 1] - a)
    };
    q.is_finite().then_some(q)
}

/// Median and quartiles of a sample, dB (`None`, written `null`: see [`quantile`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Quartiles {
    /// First quartile Q(0.25).
    pub q1: Option<f64>,
    /// Median Q(0.5).
    pub median: Option<f64>,
    /// Third quartile Q(0.75).
    pub q3: Option<f64>,
}

impl Quartiles {
    /// The quartiles of `values` (any order; NaN counts as `+∞`).
    pub fn of(values: &[f64]) -> Self {
        let mut v: Vec<f64> = values
            .iter()
            .map(|&x| if x.is_nan() { f64::INFINITY } else { x })
            .collect();
        v.sort_by(f64::total_cmp);
        Self {
            q1: quantile(&v, 0.25),
            median: quantile(&v, 0.5),
            q3: quantile(&v, 0.75),
        }
    }
}

/// One point of a run's history as the statistics read it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TracePoint {
    /// True evaluations so far.
    pub evaluations: f64,
    /// Best Y_r so far, dB (`null`: none yet).
    #[serde(default)]
    pub best_f: Option<f64>,
    /// Its constraint violation (0 or `null`: feasible).
    #[serde(default)]
    pub best_violation: Option<f64>,
}

/// A run's history (`{ points }`).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Trace {
    /// One point per iteration, in order.
    pub points: Vec<TracePoint>,
}

/// The best design of a run as the statistics read it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FinalBest {
    /// Y_r of the best design, dB.
    pub worst_db: f64,
    /// Its constraint violation (0: feasible).
    #[serde(default)]
    pub violation: f64,
}

/// One algorithm's run with one seed, as `optimizeAlgorithm` returns it plus its `seed` (extra
/// fields are ignored).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeedRun {
    /// `de`, `sa`, `ga` or `sbo`.
    pub algorithm: String,
    /// The seed it ran with.
    pub seed: u64,
    /// `done`, `cancelled` or `failed`; only `done` counts.
    pub status: String,
    /// True evaluations made.
    #[serde(default)]
    pub evaluations: usize,
    /// Its best design (none when it failed).
    #[serde(default)]
    pub best: Option<FinalBest>,
    /// Its history (empty when it failed).
    #[serde(default)]
    pub history: Trace,
    /// Why it failed, in words (native runs only; not read from JSON).
    #[serde(default, skip_deserializing, skip_serializing_if = "Option::is_none")]
    pub failure: Option<String>,
}

impl SeedRun {
    /// The summary of `result`, run with `seed`.
    pub fn of(seed: u64, result: &AlgorithmResult) -> Self {
        let status = match result {
            AlgorithmResult::Done(_) => "done",
            AlgorithmResult::Cancelled(_) => "cancelled",
            AlgorithmResult::Failed(_) => "failed",
        };
        let run = result.run();
        Self {
            algorithm: algorithm_name(result.algorithm()),
            seed,
            status: status.into(),
            evaluations: result.evaluations(),
            best: run.map(|r| FinalBest {
                worst_db: r.best.worst_db,
                violation: r.best.violation,
            }),
            history: Trace {
                points: run.map_or_else(Vec::new, |r| {
                    r.history
                        .points
                        .iter()
                        .map(|p| TracePoint {
                            evaluations: p.evaluations as f64,
                            best_f: Some(p.best_f),
                            best_violation: Some(p.best_violation),
                        })
                        .collect()
                }),
            },
            failure: result.failure().map(|f| f.error.message.clone()),
        }
    }

    /// The final best Y_r, dB (`+∞` when infeasible or missing).
    fn final_db(&self) -> f64 {
        match &self.best {
            Some(b) if b.violation <= 0.0 && b.worst_db.is_finite() => b.worst_db,
            _ => f64::INFINITY,
        }
    }

    /// The best feasible Y_r recorded within `n` evaluations, dB (`+∞`: none).
    fn best_within(&self, n: f64) -> f64 {
        self.history
            .points
            .iter()
            .take_while(|p| p.evaluations <= n)
            .filter(|p| p.best_violation.unwrap_or(0.0) <= 0.0)
            .filter_map(|p| p.best_f.filter(|f| f.is_finite()))
            .fold(f64::INFINITY, f64::min)
    }
}

/// The name of an algorithm in the documents (`de`, `sa`, `ga`, `sbo`).
pub fn algorithm_name(a: super::gearbox::Algorithm) -> String {
    use super::gearbox::Algorithm::*;
    match a {
        De => "de",
        Sa => "sa",
        Ga => "ga",
        Sbo => "sbo",
    }
    .into()
}

/// One algorithm's statistics over the seeds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AlgorithmStatistics {
    /// The algorithm.
    pub algorithm: String,
    /// Seeds whose run finished (the sample size n).
    pub runs: usize,
    /// Seeds whose run was cancelled or failed (left out).
    pub left_out: usize,
    /// Median and quartiles of the final best Y_r, dB.
    #[serde(rename = "final")]
    pub final_best: Quartiles,
    /// Median of the best so far at each count of [`Statistics::evaluations`], dB.
    pub median: Vec<Option<f64>>,
    /// First quartile of the best so far at each count, dB.
    pub q1: Vec<Option<f64>>,
    /// Third quartile of the best so far at each count, dB.
    pub q3: Vec<Option<f64>>,
}

/// Two algorithms compared seed by seed on their final best.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PairWins {
    /// The first algorithm.
    pub a: String,
    /// The second algorithm.
    pub b: String,
    /// Seeds where `a`'s final best is lower.
    pub a_better: usize,
    /// Seeds where `b`'s final best is lower.
    pub b_better: usize,
    /// Seeds where they are equal.
    pub ties: usize,
    /// Seeds where both finished.
    pub seeds: usize,
}

/// The statistics of a comparison over seeds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Statistics {
    /// The budget B, true evaluations per algorithm.
    pub budget: usize,
    /// The seeds with at least one run, ascending.
    pub seeds: Vec<u64>,
    /// The quantile definition ([`QUANTILE_DEFINITION`]).
    pub quantiles: String,
    /// The common grid of evaluation counts `s, 2 s, …, B`.
    pub evaluations: Vec<usize>,
    /// Per algorithm, in the order given.
    pub algorithms: Vec<AlgorithmStatistics>,
    /// Every two algorithms, in the order given.
    pub pairs: Vec<PairWins>,
}

/// The common grid of evaluation counts for budget `budget`: `s, 2 s, …` up to and with
/// `budget`, `s = ⌈budget / 50⌉`.
pub fn grid(budget: usize) -> Vec<usize> {
    let s = budget.div_ceil(GRID_POINTS).max(1);
    let mut g: Vec<usize> = (1..).map(|k| k * s).take_while(|&n| n < budget).collect();
    g.push(budget.max(1));
    g
}

/// The statistics of `runs` for budget `budget`, the algorithms in the order of `order` (then
/// any other in order of appearance).
pub fn statistics(budget: usize, order: &[String], runs: &[SeedRun]) -> Statistics {
    let mut names: Vec<String> = order.to_vec();
    for r in runs {
        if !names.contains(&r.algorithm) {
            names.push(r.algorithm.clone());
        }
    }
    let mut seeds: Vec<u64> = runs.iter().map(|r| r.seed).collect();
    seeds.sort_unstable();
    seeds.dedup();
    let evaluations = grid(budget);
    let done = |name: &str| -> Vec<&SeedRun> {
        runs.iter()
            .filter(|r| r.algorithm == name && r.status == "done")
            .collect()
    };
    let algorithms = names
        .iter()
        .map(|name| {
            let d = done(name);
            let finals: Vec<f64> = d.iter().map(|r| r.final_db()).collect();
            let at: Vec<Quartiles> = evaluations
                .iter()
                .map(|&n| {
                    let v: Vec<f64> = d.iter().map(|r| r.best_within(n as f64)).collect();
                    Quartiles::of(&v)
                })
                .collect();
            AlgorithmStatistics {
                algorithm: name.clone(),
                runs: d.len(),
                left_out: runs.iter().filter(|r| r.algorithm == *name).count() - d.len(),
                final_best: Quartiles::of(&finals),
                median: at.iter().map(|q| q.median).collect(),
                q1: at.iter().map(|q| q.q1).collect(),
                q3: at.iter().map(|q| q.q3).collect(),
            }
        })
        .collect();
    let mut pairs = Vec::new();
    for (i, a) in names.iter().enumerate() {
        for b in &names[i + 1..] {
            pairs.push(pair(a, b, &done(a), &done(b)));
        }
    }
    Statistics {
        budget,
        seeds,
        quantiles: QUANTILE_DEFINITION.into(),
        evaluations,
        algorithms,
        pairs,
    }
}

/// `a` against `b` over the seeds where both finished.
fn pair(a: &str, b: &str, ra: &[&SeedRun], rb: &[&SeedRun]) -> PairWins {
    let mut w = PairWins {
        a: a.into(),
        b: b.into(),
        a_better: 0,
        b_better: 0,
        ties: 0,
        seeds: 0,
    };
    for x in ra {
        if let Some(y) = rb.iter().find(|y| y.seed == x.seed) {
            w.seeds += 1;
            let (fa, fb) = (x.final_db(), y.final_db());
            if fa < fb {
                w.a_better += 1;
            } else if fb < fa {
                w.b_better += 1;
            } else {
                w.ties += 1;
            }
        }
    }
    w
}

/// Checks the document's `seeds` (default 1): a whole number from 1 to [`MAX_SEEDS`] whose
/// work, `seeds` times one seed's ([`BudgetLimits`]: budget × algorithms × idler runs ×
/// periods), stays within the optimisation work limit and the job limit. The error names
/// `seeds`.
pub fn validate_seeds(
    seeds: Option<f64>,
    base: &Gearbox,
    budget: usize,
    algorithms: usize,
    cases_and_references: (usize, usize),
    limits: &BudgetLimits,
) -> Result<usize, ParamError> {
    let n = whole("seeds", seeds.unwrap_or(1.0), 1.0, MAX_SEEDS as f64)? as usize;
    let per_seed = (budget as u64)
        .saturating_mul(limits.work_per_evaluation)
        .max(1);
    let upper = limits.work_limit / per_seed;
    if n as u64 > upper {
        return Err(ParamError::OutOfRange {
            field: "seeds".into(),
            value: n as f64,
            allowed: Allowed::words(format!(
                "a whole number from 1 to {upper} (the work limit of {} idler periods: seeds × \
                 budget {budget} × {} idler periods per evaluation of every algorithm)",
                limits.work_limit, limits.work_per_evaluation
            ))
            .with_lower(1.0, true, "")
            .with_upper(upper as f64, true, "")
            .whole_number(),
        });
    }
    crate::doc::limits::check_optimization_seeds(
        base,
        budget,
        algorithms,
        cases_and_references,
        n,
    )?;
    Ok(n)
}

/// A comparison over seeds: the first seed's comparison as [`super::gearbox::run_comparison`]
/// makes it, and every run of every seed.
#[derive(Debug, Clone, PartialEq)]
pub struct SeedsResult {
    /// The comparison of the first seed (the document's `seed`).
    pub first: OptimizationResult,
    /// Every run, seed by seed, algorithms in the document's order.
    pub runs: Vec<SeedRun>,
    /// The statistics over the seeds.
    pub statistics: Statistics,
}

/// Runs every algorithm of `opt` with each of its seeds (`seed, seed + 1, …`);
/// `progress(seed index, algorithm index, evaluations)` after every true evaluation (false
/// cancels: the cancelled run is the last, and the statistics hold the runs finished before);
/// `seed_done(seed index, that seed's runs)` after each seed's last algorithm. A failed
/// algorithm is recorded and the next one runs. Only a failure of the initial design's
/// evaluation is an error.
pub fn run_seeds(
    opt: &Optimization,
    progress: &mut dyn FnMut(usize, usize, usize) -> bool,
    seed_done: &mut dyn FnMut(usize, &[SeedRun]),
) -> Result<SeedsResult, Error> {
    let initial = initial_design(opt)?;
    let (first, runs) = run_jobs(opt, progress, seed_done)?;
    let order: Vec<String> = opt
        .algorithms()
        .iter()
        .map(|&a| algorithm_name(a))
        .collect();
    let statistics = statistics(opt.budget(), &order, &runs);
    Ok(SeedsResult {
        first: OptimizationResult::of(opt, initial, first),
        runs,
        statistics,
    })
}

/// Every (seed, algorithm) run of [`run_seeds`] in turn (the wasm build, where the page spreads
/// the same jobs over its workers instead; natively from inside a pool job): the first seed's
/// results and every run's record.
#[cfg(target_arch = "wasm32")]
fn run_jobs(
    opt: &Optimization,
    progress: &mut dyn FnMut(usize, usize, usize) -> bool,
    seed_done: &mut dyn FnMut(usize, &[SeedRun]),
) -> Result<(Vec<AlgorithmResult>, Vec<SeedRun>), Error> {
    run_jobs_in_turn(opt, progress, seed_done)
}

/// See the wasm [`run_jobs`].
fn run_jobs_in_turn(
    opt: &Optimization,
    progress: &mut dyn FnMut(usize, usize, usize) -> bool,
    seed_done: &mut dyn FnMut(usize, &[SeedRun]),
) -> Result<(Vec<AlgorithmResult>, Vec<SeedRun>), Error> {
    let mut first = Vec::new();
    let mut runs = Vec::new();
    'seeds: for k in 0..opt.seeds() {
        let seed = opt.seed() + k as u64;
        let o = opt.with_seed(seed);
        for a in 0..o.algorithms().len() {
            let r = run_algorithm(&o, a, &mut |n| progress(k, a, n))?;
            let cancelled = r.cancelled();
            runs.push(SeedRun::of(seed, &r));
            if k == 0 {
                first.push(r);
            }
            if cancelled {
                break 'seeds;
            }
        }
        seed_done(k, &runs[runs.len() - o.algorithms().len()..]);
    }
    Ok((first, runs))
}

/// What a parallel (seed, algorithm) job tells the calling thread.
#[cfg(not(target_arch = "wasm32"))]
enum JobNews {
    /// Job `i` has made `n` true evaluations.
    Progress(usize, usize),
    /// Job `i` has ended.
    Done(usize, Box<Result<AlgorithmResult, ParamError>>),
}

/// Every (seed, algorithm) run of [`run_seeds`] at once natively, as independent jobs on the
/// cores (each job's own population evaluations spread further, [`crate::par`]); each run
/// depends only on its seed, so the results are bit for bit those of running them in turn. The
/// calling thread alone calls `progress` (as the jobs report) and `seed_done` (in seed order, as
/// soon as a seed and all before it are in). `progress` returning false cancels every job still
/// running at its next evaluation; the records kept are those, in seed and algorithm order, up
/// to and including the first cancelled run, as in turn.
#[cfg(not(target_arch = "wasm32"))]
fn run_jobs(
    opt: &Optimization,
    progress: &mut dyn FnMut(usize, usize, usize) -> bool,
    seed_done: &mut dyn FnMut(usize, &[SeedRun]),
) -> Result<(Vec<AlgorithmResult>, Vec<SeedRun>), Error> {
    use std::sync::atomic::{AtomicBool, Ordering};
    if rayon::current_thread_index().is_some() {
        // Already on the pool: waiting here for the jobs' messages would idle a pool thread.
        return run_jobs_in_turn(opt, progress, seed_done);
    }
    let n_alg = opt.algorithms().len();
    let jobs: Vec<usize> = (0..opt.seeds() * n_alg).collect();
    let cancel = AtomicBool::new(false);
    let (tx, rx) = std::sync::mpsc::channel::<JobNews>();
    let mut results: Vec<Option<Result<AlgorithmResult, ParamError>>> =
        jobs.iter().map(|_| None).collect();
    std::thread::scope(|scope| {
        let cancel = &cancel;
        scope.spawn(move || {
            crate::par::map_all(&jobs, |&i| {
                let o = opt.with_seed(opt.seed() + (i / n_alg) as u64);
                let tx = tx.clone();
                let r = run_algorithm(&o, i % n_alg, &mut |n| {
                    // A closed channel only means the caller stopped listening.
                    let _ = tx.send(JobNews::Progress(i, n));
                    !cancel.load(Ordering::Relaxed)
                });
                let _ = tx.send(JobNews::Done(i, Box::new(r)));
            });
        });
        let mut next_seed = 0;
        for news in rx {
            match news {
                JobNews::Progress(i, n) => {
                    if !progress(i / n_alg, i % n_alg, n) {
                        cancel.store(true, Ordering::Relaxed);
                    }
                }
                JobNews::Done(i, r) => results[i] = Some(*r),
            }
            while next_seed < opt.seeds()
                && results[next_seed * n_alg..(next_seed + 1) * n_alg]
                    .iter()
                    .all(|r| matches!(r, Some(Ok(_))))
            {
                let seed = opt.seed() + next_seed as u64;
                let records: Vec<SeedRun> = results[next_seed * n_alg..(next_seed + 1) * n_alg]
                    .iter()
                    .filter_map(|r| r.as_ref().and_then(|r| r.as_ref().ok()))
                    .map(|r| SeedRun::of(seed, r))
                    .collect();
                if records.iter().any(|r| r.status == "cancelled") {
                    break;
                }
                seed_done(next_seed, &records);
                next_seed += 1;
            }
        }
    });
    let mut first = Vec::new();
    let mut runs = Vec::new();
    for (i, r) in results.into_iter().enumerate() {
        // Every job sends its end before the pool returns; a missing one cannot happen, but it
        // would end the records like a cancelled run rather than panic.
        let Some(r) = r else { break };
        let r = r?;
        let cancelled = r.cancelled();
        runs.push(SeedRun::of(opt.seed() + (i / n_alg) as u64, &r));
        if i < n_alg {
            first.push(r);
        }
        if cancelled {
            break;
        }
    }
    Ok((first, runs))
}

/// The bands as CSV: one row per algorithm and grid count, `algorithm, evaluations, runs,
/// median_dB, q1_dB, q3_dB` (empty cells for `null`), then one row per algorithm with
/// `evaluations` `final`.
pub fn bands_csv(s: &Statistics) -> String {
    let cell = |v: Option<f64>| v.map_or_else(String::new, |v| v.to_string());
    let mut out = String::from("algorithm,evaluations,runs,median_dB,q1_dB,q3_dB\n");
    for a in &s.algorithms {
        for (k, n) in s.evaluations.iter().enumerate() {
            out.push_str(&format!(
                "{},{n},{},{},{},{}\n",
                a.algorithm,
                a.runs,
                cell(a.median[k]),
                cell(a.q1[k]),
                cell(a.q3[k])
            ));
        }
    }
    for a in &s.algorithms {
        let f = a.final_best;
        out.push_str(&format!(
            "{},final,{},{},{},{}\n",
            a.algorithm,
            a.runs,
            cell(f.median),
            cell(f.q1),
            cell(f.q3)
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_follow_definition_7_on_hand_computed_samples() {
        // 1 2 3 4: h = 3 p. Q(0.25) = x0 + 0.75 (x1 − x0) = 1.75; median 2.5; Q(0.75) = 3.25.
        let q = Quartiles::of(&[4.0, 1.0, 3.0, 2.0]);
        assert_eq!((q.q1, q.median, q.q3), (Some(1.75), Some(2.5), Some(3.25)));
        // Five values: h = 4 p lands on order statistics 1, 2, 3 exactly.
        let q = Quartiles::of(&[10.0, 50.0, 20.0, 40.0, 30.0]);
        assert_eq!((q.q1, q.median, q.q3), (Some(20.0), Some(30.0), Some(40.0)));
        // One value: every quantile is it.
        assert_eq!(quantile(&[7.5], 0.3), Some(7.5));
        // Ends and out of range.
        assert_eq!(quantile(&[1.0, 9.0], 0.0), Some(1.0));
        assert_eq!(quantile(&[1.0, 9.0], 1.0), Some(9.0));
        assert_eq!(quantile(&[1.0, 9.0], 1.5), None);
        assert_eq!(quantile(&[], 0.5), None);
        // Ten values 1 … 10: h = 9 p; Q(0.25) = 3.25, median 5.5, Q(0.75) = 7.75.
        let v: Vec<f64> = (1..=10).map(f64::from).collect();
        let q = Quartiles::of(&v);
        assert_eq!((q.q1, q.median, q.q3), (Some(3.25), Some(5.5), Some(7.75)));
    }

    #[test]
    fn an_infeasible_run_ranks_last_and_nulls_only_the_quantiles_that_lean_on_it() {
        // 1 2 3 ∞: Q(0.25) = 1.75 and the median 2.5 stand; Q(0.75) = 3 + 0.25 (∞ − 3) is null.
        let q = Quartiles::of(&[f64::INFINITY, 2.0, 1.0, 3.0]);
        assert_eq!((q.q1, q.median, q.q3), (Some(1.75), Some(2.5), None));
        let q = Quartiles::of(&[f64::NAN, f64::INFINITY, f64::INFINITY]);
        assert_eq!((q.q1, q.median, q.q3), (None, None, None));
    }

    #[test]
    fn the_grid_has_at_most_50_counts_ending_at_the_budget() {
        assert_eq!(grid(150), (1..=50).map(|k| 3 * k).collect::<Vec<_>>());
        assert_eq!(grid(10), (1..=10).collect::<Vec<_>>());
        let g = grid(101);
        assert_eq!((g[0], *g.last().unwrap(), g.len()), (3, 101, 34));
        for b in 10..2000 {
            let g = grid(b);
            assert!(g.len() <= GRID_POINTS + 1 && *g.last().unwrap() == b, "{b}");
        }
    }

    fn run(algorithm: &str, seed: u64, status: &str, hist: &[(f64, f64)], fin: f64) -> SeedRun {
        SeedRun {
            algorithm: algorithm.into(),
            seed,
            status: status.into(),
            evaluations: 10,
            best: Some(FinalBest {
                worst_db: fin,
                violation: 0.0,
            }),
            history: Trace {
                points: hist
                    .iter()
                    .map(|&(n, f)| TracePoint {
                        evaluations: n,
                        best_f: Some(f),
                        best_violation: Some(0.0),
                    })
                    .collect(),
            },
            failure: None,
        }
    }

    #[test]
    fn statistics_hold_the_best_between_iterations_count_wins_and_leave_out_cancelled_runs() {
        let runs = vec![
            run(
                "de",
                1,
                "done",
                &[(4.0, 80.0), (8.0, 78.0), (10.0, 77.0)],
                77.0,
            ),
            run("de", 2, "done", &[(4.0, 82.0), (10.0, 79.0)], 79.0),
            run("ga", 1, "done", &[(4.0, 81.0), (10.0, 76.0)], 76.0),
            run("ga", 2, "done", &[(4.0, 79.0), (10.0, 79.0)], 79.0),
            run("ga", 3, "cancelled", &[(4.0, 70.0)], 70.0),
        ];
        let s = statistics(10, &["de".into(), "ga".into()], &runs);
        assert_eq!(s.seeds, vec![1, 2, 3]);
        assert_eq!(s.evaluations, (1..=10).collect::<Vec<_>>());
        let de = &s.algorithms[0];
        assert_eq!((de.runs, de.left_out), (2, 0));
        // Before 4 evaluations nothing is recorded; at 4: 80 and 82 → median 81.
        assert_eq!(de.median[2], None);
        assert_eq!(de.median[3], Some(81.0));
        // At 9 evaluations seed 1 holds 78 (from 8), seed 2 still 82: median 80.
        assert_eq!(de.median[8], Some(80.0));
        assert_eq!(de.final_best.median, Some(78.0));
        let ga = &s.algorithms[1];
        assert_eq!((ga.runs, ga.left_out), (2, 1));
        assert_eq!(ga.final_best.median, Some(77.5));
        let p = &s.pairs[0];
        assert_eq!((p.a_better, p.b_better, p.ties, p.seeds), (0, 1, 1, 2));
        let csv = bands_csv(&s);
        assert_eq!(csv.lines().count(), 1 + 2 * 10 + 2);
        assert!(
            csv.contains("de,3,2,,,\n") && csv.contains("de,final,2,78,"),
            "{csv}"
        );
    }
}
