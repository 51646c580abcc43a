//! Every documented limit in one place, and the work estimate that enforces the run limits
//! before a run starts (docs/formats.md, "Limits").
//!
//! [`limits`] lists every limit a document, an option or a JS argument is checked against, with
//! its field, value, unit and reason: the page shows them before Run, the CLI and Node can print
//! them. Most of the constants live next to the code they bound (`run` periods and budget in
//! [`crate::doc::scenario`], sweep steps and map cells in [`crate::doc::sweep`], chart samples in
//! `crate::chart::time_response`, the page's chunk and phase-map limits in `src/wasm/analysis.rs`);
//! the list reads them from there where the layers allow (the document layer sits below the
//! charts, the analyses, the optimisers and the wasm module), and repeats the values of the
//! others, which a change there must follow here (`tests/limits.rs` compares the public ones).
//!
//! **Work.** A run's cost is the event search over its periods. In free flight the relative
//! acceleration `z̈ = −(ÿ + F/m)` changes sign at most `2 n_max` times a period (a trigonometric
//! polynomial of degree `n_max`, the largest harmonic order), and each such interval is one search
//! segment; before the first period the solver locates those sign changes once, on a grid of
//! `clamp(16 n_max, 64, 4096)` cells. Every segment evaluates every harmonic. So the estimate,
//! in harmonic evaluations, is
//! `work = (search cells + segments per period × periods) × harmonics`, with
//! `segments per period = max(1, 2 n_max)`; it must stay within [`MAX_WORK`]. Impacts are bounded
//! separately, by the run's event budget (`run.max_events`). A job of many runs (sweep, map,
//! gearbox, optimisation) costs the per-run estimate times its number of runs and must stay
//! within [`MAX_JOB_WORK`].

use super::scenario::{DEFAULT_MAX_EVENTS, MAX_EVENTS, MAX_PERIODS};
use super::sweep::{MAX_CELLS, MAX_STEPS};
use crate::error::{Allowed, ParamError};
pub use crate::model::excitation::{MAX_ORDER, MAX_PERIOD, MIN_PERIOD};
use crate::model::gearbox::Gearbox;
use crate::model::{Excitation, GearPair, RunSettings, Scenario};
use serde::Serialize;

/// Largest work estimate of one run, harmonic evaluations (see the module docs): at most about
/// 3 s of CPU on the reference machine (measured in docs/formats.md, "Limits"); the Table 1 pair
/// over the 10 000 000 periods `MAX_PERIODS` allows needs 2.0e7.
pub const MAX_WORK: u64 = 30_000_000;
/// Largest work estimate of a job of many runs (a sweep, a map, a gearbox evaluation, an
/// optimisation), harmonic evaluations: a few minutes at the measured rate, spread over the cores
/// and shown as progress.
pub const MAX_JOB_WORK: u64 = 1_000_000_000;

/// Smallest and largest number of cells of the sign-change search.
///
/// (The solver's own count, `src/solver/events.rs`; computed here until the solver exposes it.)
const SEARCH_CELLS: (u64, u64) = (64, 4096);

/// One documented limit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Limit {
    /// Stable identifier, e.g. `max_periods`.
    pub key: &'static str,
    /// The document path, option or argument it bounds, e.g. `run.record_periods`.
    pub field: &'static str,
    /// The bound, in `unit`.
    pub value: f64,
    /// Unit of `value` (`""` when a count).
    pub unit: &'static str,
    /// What is bounded and why, in words.
    pub text: &'static str,
}

/// One entry of [`LIMITS`].
const fn l(
    key: &'static str,
    field: &'static str,
    value: f64,
    unit: &'static str,
    text: &'static str,
) -> Limit {
    Limit {
        key,
        field,
        value,
        unit,
        text,
    }
}

/// Every documented limit, in the order of docs/formats.md, "Limits".
const LIMITS: &[Limit] = &[
    l(
        "max_work",
        "run",
        MAX_WORK as f64,
        "evaluations",
        "work of one run: (search cells + segments per period × periods) × harmonics",
    ),
    l(
        "max_job_work",
        "steps, cells, stages, budget",
        MAX_JOB_WORK as f64,
        "evaluations",
        "work of a sweep, map, gearbox or optimisation: the work of one run × the runs",
    ),
    l(
        "max_periods",
        "run.transient_periods + run.record_periods",
        MAX_PERIODS as f64,
        "periods",
        "periods of one run, transient and recorded together",
    ),
    l(
        "default_max_events",
        "run.max_events",
        DEFAULT_MAX_EVENTS as f64,
        "events",
        "default event budget of a run (impacts, stick starts, releases)",
    ),
    l(
        "max_events",
        "run.max_events",
        MAX_EVENTS,
        "events",
        "largest event budget a document may set",
    ),
    l(
        "max_order",
        "excitation.harmonics[k].order",
        MAX_ORDER as f64,
        "",
        "largest harmonic order: time is resolved to about 1e-15 of the base period",
    ),
    l(
        "min_period",
        "excitation.period",
        MIN_PERIOD,
        "s",
        "shortest base period (1 MHz): keeps the drive's derivative bounds finite",
    ),
    l(
        "max_period",
        "excitation.period",
        MAX_PERIOD,
        "s",
        "longest base period: keeps the run's time and the tooth displacement finite",
    ),
    l(
        "max_stages",
        "stages",
        super::gearbox::MAX_STAGES as f64,
        "",
        "stages of a gearbox: an evaluation runs n (n − 1) idlers",
    ),
    l(
        "max_steps",
        "steps, x.steps, y.steps, z.steps, z_dot.steps",
        MAX_STEPS as f64,
        "",
        "values of a sweep per direction, or along one axis of a map or a basins grid",
    ),
    l(
        "max_cells",
        "x.steps × y.steps",
        MAX_CELLS as f64,
        "",
        "cells of a regime map",
    ),
    l(
        "max_basins_cells",
        "z.steps × z_dot.steps",
        super::basins::MAX_CELLS as f64,
        "",
        "cells of a basins grid",
    ),
    l(
        "max_basins_period",
        "max_period",
        super::basins::MAX_PERIOD as f64,
        "periods",
        "largest period the basins' period detector looks for (the detector's own bound)",
    ),
    l(
        "max_continuation_points",
        "max_points",
        super::continuation::MAX_POINTS as f64,
        "",
        "points of all branches of a continuation together (the job limit also bounds them: \
         each point counts 100 map evaluations of the largest branch period)",
    ),
    l(
        "max_continuation_period",
        "period",
        super::continuation::MAX_PERIOD as f64,
        "periods",
        "period n of a continued orbit (switches at period doublings stop at max(16, n))",
    ),
    l(
        "max_budget",
        "budget",
        100_000.0,
        "evaluations",
        "true evaluations of an optimisation per algorithm",
    ),
    l(
        "max_sbo_budget",
        "budget",
        300.0,
        "evaluations",
        "true evaluations of the Kriging loop (sbo): each infill step refits the model to every \
         point so far, so its own work grows as the fourth power of the budget",
    ),
    l(
        "max_optimization_work",
        "budget",
        100_000_000.0,
        "idler periods",
        "budget × algorithms × seeds × envelope cases × n (n − 1) × (transient + recorded periods) of an \
         optimisation",
    ),
    l(
        "max_seeds",
        "seeds",
        1000.0,
        "",
        "seeds of an optimisation's comparison (each runs every algorithm with the full budget; \
         the work limits count them)",
    ),
    l(
        "max_spectrum_samples_per_period",
        "--samples-per-period",
        65_536.0,
        "",
        "samples per period of a spectrum",
    ),
    l(
        "max_spectrum_samples",
        "--samples-per-period × --periods",
        16_777_216.0,
        "",
        "samples of a spectrum in all",
    ),
    l(
        "max_chart_samples_per_period",
        "samplesPerPeriod",
        100_000.0,
        "",
        "samples per period of a time-response chart",
    ),
    l(
        "max_chart_samples",
        "periods × samplesPerPeriod",
        2_000_000.0,
        "",
        "samples of a time-response chart in all",
    ),
    l(
        "max_chunk",
        "count",
        10_000.0,
        "",
        "sweep values or map cells one sweepPoints / mapCells call computes (JS API)",
    ),
    l(
        "max_map_samples_per_period",
        "samplesPerPeriod",
        10_000.0,
        "",
        "samples per period of the phase map (JS API maps, analyseScenario)",
    ),
    l(
        "max_map_samples",
        "samplesPerPeriod × record_periods",
        2_000_000.0,
        "",
        "phase-map samples in all (JS API maps, analyseScenario)",
    ),
    l(
        "max_trace_samples",
        "trace CSV rows",
        super::trace::MAX_TRACE_SAMPLES as f64,
        "",
        "samples of a measured trace (rattlelab excitation, harmonicsFromTrace): the analysis \
         resamples it onto about twice as many points",
    ),
];

/// Every documented limit, in the order of docs/formats.md, "Limits".
pub fn limits() -> Vec<Limit> {
    LIMITS.to_vec()
}

/// The work estimate of one run (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Work {
    /// Cells of the one-off sign-change search, `clamp(16 n_max, 64, 4096)`.
    pub search_cells: u64,
    /// Search segments per period, `max(1, 2 n_max)`.
    pub segments_per_period: u64,
    /// Periods of the run, transient and recorded.
    pub periods: u64,
    /// Harmonics evaluated per segment (at least 1).
    pub harmonics: u64,
    /// The estimate, harmonic evaluations (saturating).
    pub work: u64,
}

/// The largest harmonic order of an excitation (0 without harmonics).
fn max_order(e: &Excitation) -> u64 {
    e.harmonics()
        .iter()
        .map(|h| u64::from(h.order))
        .max()
        .unwrap_or(0)
}

/// Cells of the solver's sign-change search for an excitation whose largest order is `n_max`.
///
/// Mirrors `sign_changes` in `src/solver/events.rs`; to be replaced by the solver's
/// `search_segments_per_period` once it is exposed.
pub fn search_cells(n_max: u64) -> u64 {
    n_max
        .saturating_mul(16)
        .clamp(SEARCH_CELLS.0, SEARCH_CELLS.1)
}

impl Work {
    /// The estimate for an excitation and a number of periods.
    pub fn of(e: &Excitation, periods: u64) -> Self {
        let n = max_order(e);
        let search_cells = search_cells(n);
        let segments_per_period = n.saturating_mul(2).max(1);
        let harmonics = (e.harmonics().len() as u64).max(1);
        let work = segments_per_period
            .saturating_mul(periods)
            .saturating_add(search_cells)
            .saturating_mul(harmonics);
        Self {
            search_cells,
            segments_per_period,
            periods,
            harmonics,
            work,
        }
    }

    /// The estimate of a validated scenario's run.
    pub fn of_scenario(s: &Scenario) -> Self {
        let r = s.run();
        Self::of(
            s.excitation(),
            u64::from(r.transient_periods) + u64::from(r.record_periods),
        )
    }

    /// The largest number of periods that fits in `limit` with this excitation (0 if none).
    pub(crate) fn periods_within(&self, limit: u64) -> u64 {
        (limit / self.harmonics).saturating_sub(self.search_cells) / self.segments_per_period
    }
}

/// Checks one run's estimate against [`MAX_WORK`]: the error names `run.record_periods` (or
/// `run.transient_periods` when it is the larger part) with the largest value that fits, or the
/// largest harmonic order when not even the fewest periods fit.
pub(crate) fn check_run(s: &Scenario) -> Result<Work, ParamError> {
    check_run_of(s.excitation(), s.run())
}

/// [`check_run`] for an excitation and run settings (a gearbox checks its idlers' runs so).
pub(crate) fn check_run_of(e: &Excitation, r: &RunSettings) -> Result<Work, ParamError> {
    let (transient, record) = (u64::from(r.transient_periods), u64::from(r.record_periods));
    let w = Work::of(e, transient + record);
    if w.work <= MAX_WORK {
        return Ok(w);
    }
    let fit = w.periods_within(MAX_WORK);
    let words = |n: u64, together: &str| {
        format!(
            "at most {n}{together} with these harmonics (the work limit of {MAX_WORK} harmonic \
             evaluations: (search cells {} + {} segments a period × periods) × {} harmonics)",
            w.search_cells, w.segments_per_period, w.harmonics
        )
    };
    let over = |field: &str, value: u64, upper: u64| ParamError::OutOfRange {
        field: field.into(),
        value: value as f64,
        allowed: Allowed::words(words(upper, ""))
            .with_upper(upper as f64, true, "")
            .whole_number(),
    };
    if transient > record && fit > record {
        return Err(over("run.transient_periods", transient, fit - record));
    }
    if fit > transient {
        return Err(over("run.record_periods", record, fit - transient));
    }
    if fit >= 1 {
        // Neither alone can make room: the two together may have at most `fit` periods.
        return Err(ParamError::OutOfRange {
            field: "run.record_periods".into(),
            value: record as f64,
            allowed: Allowed::words(words(fit, " together with run.transient_periods"))
                .with_upper(fit as f64, true, "")
                .whole_number(),
        });
    }
    Err(order_error(e))
}

/// Checks that the drive's amplitudes and derivative bounds are finite numbers: per harmonic the
/// tooth's displacement `R_d H_k / ω_k`, velocity `R_d H_k` and `R_d H_k ω_k^p` for p = 1, 2, 3,
/// summed over the harmonics, and the drag deceleration `F/m`. The event search steps by these
/// bounds; an infinite one would make it bisect without end. The error names the harmonic's
/// amplitude (or `pair.drag_force`) with the largest value that keeps them finite.
pub(crate) fn check_drive(pair: &GearPair, e: &Excitation) -> Result<(), ParamError> {
    let rd = pair.driver_radius();
    let n = e.harmonics().len().max(1) as f64;
    // The largest of the per-harmonic scales H multiplies: R_d max(1/ω, 1, ω, ω², ω³).
    let scale = |k: usize| {
        let w = e.omega(k);
        rd * [1.0 / w, 1.0, w, w * w, w * w * w]
            .into_iter()
            .fold(0.0, f64::max)
    };
    let total: f64 = (0..e.harmonics().len())
        .map(|k| e.harmonics()[k].amplitude * scale(k))
        .sum();
    if !total.is_finite() {
        let k = (0..e.harmonics().len())
            .max_by(|&a, &b| {
                let term = |k: usize| e.harmonics()[k].amplitude * scale(k);
                term(a).total_cmp(&term(b))
            })
            .unwrap_or(0);
        let upper = f64::MAX / (n * scale(k));
        return Err(ParamError::OutOfRange {
            field: format!("excitation.harmonics[{k}].amplitude"),
            value: e.harmonics()[k].amplitude,
            allowed: Allowed::words(format!(
                "at most {upper:e} rad/s with pair.driver_radius = {rd} m and this order and \
                 period, so that the drive's bounds R_d Σ H_k ω_k^p (p ≤ 3) stay finite"
            ))
            .with_lower(0.0, true, "rad/s")
            .with_upper(upper, true, "rad/s"),
        });
    }
    if !pair.drag_deceleration().is_finite() {
        let upper = f64::MAX * pair.mass();
        return Err(ParamError::OutOfRange {
            field: "pair.drag_force".into(),
            value: pair.drag_force(),
            allowed: Allowed::words(format!(
                "at most {upper:e} N with pair.mass = {} kg, so that the drag deceleration F/m \
                 stays finite",
                crate::error::Num(pair.mass())
            ))
            .with_lower(0.0, true, "N")
            .with_upper(upper, true, "N"),
        });
    }
    Ok(())
}

/// The error for an excitation whose orders alone exceed the work limit with one period.
fn order_error(e: &Excitation) -> ParamError {
    let (k, h) = (e.harmonics().iter().enumerate())
        .max_by_key(|(_, h)| h.order)
        .expect("a work estimate over the limit has harmonics");
    let harmonics = e.harmonics().len() as u64;
    let per_harmonic = MAX_WORK / harmonics;
    // The largest order whose one period fits: cells(n) + 2 n evaluations a harmonic.
    let fits = |n: u64| search_cells(n) + 2 * n <= per_harmonic;
    let upper = if per_harmonic >= SEARCH_CELLS.1 + 2 * 256 {
        (per_harmonic - SEARCH_CELLS.1) / 2 // cells are capped from order 256 on
    } else {
        (1..256).take_while(|&n| fits(n)).last().unwrap_or(0)
    };
    if upper == 0 {
        let most = MAX_WORK / (SEARCH_CELLS.0 + 2);
        return ParamError::OutOfRange {
            field: "excitation.harmonics".into(),
            value: harmonics as f64,
            allowed: Allowed::words(format!(
                "at most {most} harmonics (the work limit of {MAX_WORK} harmonic evaluations \
                 for one period of order 1)"
            ))
            .with_upper(most as f64, true, "")
            .whole_number(),
        };
    }
    ParamError::OutOfRange {
        field: format!("excitation.harmonics[{k}].order"),
        value: f64::from(h.order),
        allowed: Allowed::words(format!(
            "a whole number from 1 to {upper} with {harmonics} harmonics (the work limit of \
             {MAX_WORK} harmonic evaluations for one period)"
        ))
        .with_lower(1.0, true, "")
        .with_upper(upper as f64, true, "")
        .whole_number(),
    }
}

/// The work of a job of `runs` runs of `per_run` work each (saturating), harmonic evaluations.
pub(crate) fn job_work(per_run: Work, runs: u64) -> u64 {
    per_run.work.saturating_mul(runs)
}

/// The largest number of runs of `per_run` work each that fits in [`MAX_JOB_WORK`].
pub(crate) fn max_runs(per_run: Work) -> u64 {
    MAX_JOB_WORK / per_run.work.max(1)
}

/// The error of a job over [`MAX_JOB_WORK`]: `field` (its value `value`) may be at most `upper`.
pub(crate) fn job_error(
    field: &str,
    value: f64,
    upper: u64,
    per_run: Work,
    runs: u64,
) -> ParamError {
    ParamError::OutOfRange {
        field: field.into(),
        value,
        allowed: Allowed::words(format!(
            "at most {upper} for this scenario (the job limit of {MAX_JOB_WORK} harmonic \
             evaluations; {} a run × {runs} runs is {})",
            per_run.work,
            job_work(per_run, runs)
        ))
        .with_upper(upper as f64, true, "")
        .whole_number(),
    }
}

/// The run-up work estimate (docs/formats.md, "Run-up document"): `per_run` a run (the same at
/// every rpm: the orders, hence the harmonics, and the periods do not change with the speed)
/// times `runs` (`runs_per_rpm` at each of the rpm values, the Campbell run included) must stay
/// within [`MAX_JOB_WORK`]; the error names `rpm.steps` (written `steps`).
pub(crate) fn check_runup(
    per_run: Work,
    runs_per_rpm: u64,
    runs: u64,
    steps: f64,
) -> Result<(), ParamError> {
    if job_work(per_run, runs) <= MAX_JOB_WORK {
        return Ok(());
    }
    let upper = max_runs(per_run) / runs_per_rpm.max(1);
    Err(job_error("rpm.steps", steps, upper, per_run, runs))
}

/// The work of one idler run of gearbox `g`, the idler runs of one evaluation in `cases`
/// envelope cases (at most `cases × n (n − 1)`), and the evaluations made once per comparison
/// (the initial design and `references` reference designs).
fn optimization_work(g: &Gearbox, cases: usize, references: usize) -> (Work, u64, u64) {
    let n = g.stages().len() as u64;
    let per_run = Work::of(
        g.excitation(),
        u64::from(g.run().transient_periods) + u64::from(g.run().record_periods),
    );
    let per_evaluation = (n * n.saturating_sub(1)).saturating_mul(cases.max(1) as u64);
    (per_run, per_evaluation, 1 + references as u64)
}

/// Checks an optimisation of `algorithms` algorithms of `budget` true evaluations each (and the
/// initial design and `references` reference designs) of gearbox `g` against [`MAX_JOB_WORK`]:
/// an evaluation runs every idler in every speed in each of `cases` envelope cases (1 without
/// an envelope), at most `cases × n (n − 1)` runs. The error names `budget`.
pub fn check_optimization(
    g: &Gearbox,
    budget: usize,
    algorithms: usize,
    cases: usize,
    references: usize,
) -> Result<(), ParamError> {
    let (per_run, per_evaluation, others) = optimization_work(g, cases, references);
    let evaluations = (budget as u64)
        .saturating_mul(algorithms as u64)
        .saturating_add(others);
    let runs = per_evaluation.saturating_mul(evaluations);
    if job_work(per_run, runs) <= MAX_JOB_WORK {
        return Ok(());
    }
    let upper = (max_runs(per_run) / per_evaluation.max(1)).saturating_sub(others)
        / algorithms.max(1) as u64;
    Err(job_error("budget", budget as f64, upper, per_run, runs))
}

/// Checks an optimisation of `seeds` seeds, each of `algorithms` algorithms of `budget` true
/// evaluations (and the initial design once), against [`MAX_JOB_WORK`], as
/// [`check_optimization`] does for one seed. The error names `seeds`.
pub fn check_optimization_seeds(
    g: &Gearbox,
    budget: usize,
    algorithms: usize,
    (cases, references): (usize, usize),
    seeds: usize,
) -> Result<(), ParamError> {
    let (per_run, per_evaluation, others) = optimization_work(g, cases, references);
    let per_seed = (budget as u64).saturating_mul(algorithms as u64);
    let evaluations = per_seed.saturating_mul(seeds as u64).saturating_add(others);
    let runs = per_evaluation.saturating_mul(evaluations);
    if job_work(per_run, runs) <= MAX_JOB_WORK {
        return Ok(());
    }
    let upper =
        (max_runs(per_run) / per_evaluation.max(1)).saturating_sub(others) / per_seed.max(1);
    Err(job_error("seeds", seeds as f64, upper, per_run, runs))
}

/// A work estimate against its limit, as the page and the JS API show it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Estimate {
    /// Search segments per period.
    pub segments_per_period: u64,
    /// Periods of the run.
    pub periods: u64,
    /// Harmonics evaluated per segment.
    pub harmonics: u64,
    /// Cells of the one-off sign-change search.
    pub search_cells: u64,
    /// The estimate, harmonic evaluations.
    pub work: u64,
    /// The limit it is checked against, harmonic evaluations.
    pub limit: u64,
    /// Whether the run fits (`work ≤ limit`).
    pub fits: bool,
}

impl From<Work> for Estimate {
    fn from(w: Work) -> Self {
        Self {
            segments_per_period: w.segments_per_period,
            periods: w.periods,
            harmonics: w.harmonics,
            search_cells: w.search_cells,
            work: w.work,
            limit: MAX_WORK,
            fits: w.work <= MAX_WORK,
        }
    }
}

/// The work estimate of a scenario document (JSON text) against [`MAX_WORK`]: the document must
/// be valid apart from the work limit itself (the error names the field otherwise), so that a
/// caller can show how far over the limit a run is before refusing it.
pub fn estimate_json(json: &str) -> Result<Estimate, ParamError> {
    let file: super::scenario::ScenarioFile = super::parse_file(json)?;
    let pair = file.pair.validate()?;
    let excitation = file.excitation.validate()?;
    let run = file.run.validate(pair.backlash(), 0.0)?;
    let periods = u64::from(run.transient_periods) + u64::from(run.record_periods);
    Ok(Work::of(&excitation, periods).into())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::doc::presets::preset;
    use crate::model::Harmonic;

    fn excitation(orders: &[u32]) -> Excitation {
        let h = orders
            .iter()
            .map(|&order| Harmonic {
                order,
                amplitude: 1.0,
                phase: 0.0,
            })
            .collect();
        Excitation::new(0.08, h).unwrap()
    }

    #[test]
    fn the_estimate_counts_two_sign_changes_per_order_and_every_harmonic() {
        // One harmonic of order 1: ÿ + F/m changes sign at most twice a period, 64 cells.
        let w = Work::of(&excitation(&[1]), 300);
        assert_eq!((w.search_cells, w.segments_per_period), (64, 2));
        assert_eq!(w.work, 64 + 2 * 300);
        // Orders 3 and 1000: degree 1000, two harmonics per evaluation, the cells capped.
        let w = Work::of(&excitation(&[3, 1000]), 10);
        assert_eq!((w.search_cells, w.segments_per_period), (4096, 2000));
        assert_eq!(w.work, (4096 + 2000 * 10) * 2);
        // No harmonics: one segment a period, still counted as one evaluation.
        assert_eq!(Work::of(&excitation(&[]), 5).work, 64 + 5);
    }

    #[test]
    fn table1_fits_at_the_most_periods_a_run_may_have() {
        let w = Work::of(&excitation(&[1]), super::super::scenario::MAX_PERIODS);
        assert!(w.work <= MAX_WORK, "{w:?}");
        let s = Scenario::from_json(preset("table1").unwrap()).unwrap();
        assert!(check_run(&s).is_ok());
    }

    #[test]
    fn the_list_names_every_limit_once_with_a_positive_value() {
        let all = limits();
        for l in &all {
            assert!(l.value > 0.0 && l.value.is_finite(), "{l:?}");
            assert!(!l.field.is_empty() && !l.text.is_empty());
            assert_eq!(
                all.iter().filter(|m| m.key == l.key).count(),
                1,
                "{}",
                l.key
            );
        }
        let get = |k: &str| all.iter().find(|l| l.key == k).unwrap().value;
        assert_eq!(get("max_work"), MAX_WORK as f64);
        assert_eq!(get("max_order"), f64::from(MAX_ORDER));
        assert_eq!(get("min_period"), MIN_PERIOD);
    }
}
