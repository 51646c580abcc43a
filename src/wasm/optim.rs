//! The optimisation exports (issue "Low-noise design", paper section 4.2): the optimisation
//! presets, validating an optimisation document, the initial design, ONE algorithm of a document
//! with one seed (so the page runs every seed of every algorithm as its own job over the worker
//! pool), the statistics over seeds of the runs so far (`src/optim/stats.rs`), and the four
//! charts (convergence, median and interquartile band over seeds, Kriging fit, before/after
//! totals).
//!
//! Documents are `OptimizeFile` JSON text in SI units (`src/doc/optimize.rs`); errors follow the
//! module convention: the message begins with the document path of the field
//! (`variables[0].upper must be greater than variables[0].lower (0.1) (got 0.05)`).

use super::draw::{chart_with, draw_opted, svg_opted};
use super::{js_progress, to_js, WasmError};
use crate::chart::optim::{
    draw_convergence_with, draw_design_totals_with, draw_kriging_fit_with, draw_statistics_with,
};
use crate::chart::{ChartError, ConvergenceData, DesignTotals, KrigingFit, StatisticsData};
use crate::doc::parameter::{PairQuantity, Parameter};
use crate::error::{Allowed, Error, ParamError, SolverError};
use crate::optim::gearbox::{
    initial_design, run_algorithm, Optimization, OptimizeFile, OPTIMIZE_PRESETS,
};
use crate::optim::sbo::Infill;
use crate::optim::stats::{statistics, SeedRun};
use serde::de::DeserializeOwned;
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// Parses and validates an optimisation document; the error names the field.
pub fn parse_optimization(json: &str) -> Result<Optimization, Error> {
    let file: OptimizeFile = crate::doc::parse_file(json)?;
    Ok(file.validate()?)
}

/// How the page shows a variable: label, display unit and the factor display → SI.
#[derive(Serialize)]
struct Display {
    label: String,
    unit: &'static str,
    scale: f64,
}

fn display(p: &Parameter, opt: &Optimization) -> Display {
    use PairQuantity::*;
    let stage = |i: usize| {
        opt.base.stages.get(i).map_or_else(
            || format!("stage {}", i + 1),
            |s| format!("stage {}", s.name),
        )
    };
    match *p {
        Parameter::Stage(i, Mass) => Display {
            label: format!("{} idler mass", stage(i)),
            unit: "kg",
            scale: 1.0,
        },
        Parameter::Stage(i, Backlash) => Display {
            label: format!("{} backlash", stage(i)),
            unit: "mm",
            scale: 1e-3,
        },
        Parameter::Stage(i, DragForce) => Display {
            label: format!("{} drag force", stage(i)),
            unit: "N",
            scale: 1.0,
        },
        Parameter::Stage(i, Restitution) => Display {
            label: format!("{} restitution", stage(i)),
            unit: "",
            scale: 1.0,
        },
        Parameter::Amplitude(k) => Display {
            label: format!("harmonic {} amplitude H", k + 1),
            unit: "rad/s",
            scale: 1.0,
        },
        // Not a gearbox design variable (Parameter::parse_gearbox never gives one): its path, SI.
        _ => Display {
            label: p.path(),
            unit: p.unit(),
            scale: 1.0,
        },
    }
}

#[derive(Serialize)]
struct VariableView {
    parameter: String,
    unit: &'static str,
    lower: f64,
    upper: f64,
    /// The base gearbox's own value (the initial design), SI.
    initial: f64,
    display: Display,
}

#[derive(Serialize)]
struct RunView {
    transient_periods: u32,
    record_periods: u32,
}

#[derive(Serialize)]
struct SboView {
    initial_points: Option<usize>,
    infill: &'static str,
    /// Deprecated and ignored by the loop (kept as the document gave it), dB.
    tolerance_db: f64,
    /// The stopping fraction of the largest expected improvement over the observed range.
    stop_ei_fraction: f64,
    /// `gaussian`, `matern52` or `matern32`.
    correlation: &'static str,
    /// The relative nugget when fixed, or `"estimated"`.
    nugget: serde_json::Value,
}

#[derive(Serialize)]
struct OptimizationView {
    notes: Option<String>,
    variables: Vec<VariableView>,
    constraints: usize,
    algorithms: Vec<crate::optim::gearbox::Algorithm>,
    budget: usize,
    seed: u64,
    seeds: usize,
    run: RunView,
    sbo: SboView,
    stages: Vec<String>,
    speeds: usize,
    limits: crate::optim::gearbox::BudgetLimits,
    work: u64,
}

fn view(opt: &Optimization, file: &OptimizeFile) -> OptimizationView {
    OptimizationView {
        notes: opt.notes.clone(),
        variables: opt
            .variables
            .iter()
            .zip(&file.variables)
            .map(|(p, v)| VariableView {
                parameter: p.path(),
                unit: p.unit(),
                lower: v.lower,
                upper: v.upper,
                initial: p.get_gearbox(&opt.base),
                display: display(p, opt),
            })
            .collect(),
        constraints: opt.constraints.len(),
        algorithms: opt.algorithms.clone(),
        budget: opt.budget,
        seed: opt.seed,
        seeds: opt.seeds,
        run: RunView {
            transient_periods: opt.base.run.transient_periods,
            record_periods: opt.base.run.record_periods,
        },
        sbo: SboView {
            initial_points: opt.sbo.0,
            infill: match opt.sbo.1 {
                Infill::ExpectedImprovement => "expected_improvement",
                Infill::Mean => "mean",
            },
            tolerance_db: opt.sbo.2,
            stop_ei_fraction: opt.sbo_options.stop_ei_fraction,
            correlation: match opt.sbo_options.correlation {
                crate::surrogate::kriging::Correlation::SquaredExponential => "gaussian",
                crate::surrogate::kriging::Correlation::Matern52 => "matern52",
                crate::surrogate::kriging::Correlation::Matern32 => "matern32",
            },
            nugget: match opt.sbo_options.nugget {
                crate::surrogate::kriging::Nugget::Fixed(v) => serde_json::json!(v),
                crate::surrogate::kriging::Nugget::Estimated { .. } => {
                    serde_json::json!("estimated")
                }
            },
        },
        stages: opt.base.stages.iter().map(|s| s.name.clone()).collect(),
        speeds: opt.base.speeds(),
        limits: opt.budget_limits(),
        work: opt.work_estimate(),
    }
}

/// The names of the shipped optimisation presets (`optimize-table2`), as an array of strings.
#[wasm_bindgen(js_name = optimizePresetNames)]
pub fn optimize_preset_names() -> Vec<String> {
    OPTIMIZE_PRESETS
        .iter()
        .map(|(n, _)| (*n).to_string())
        .collect()
}

/// The optimisation document (JSON text, SI units, with its `notes`) of a preset by name.
pub fn optimize_preset(name: &str) -> Result<String, WasmError> {
    OPTIMIZE_PRESETS
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| (*t).to_string())
        .ok_or_else(|| {
            let known: Vec<&str> = OPTIMIZE_PRESETS.iter().map(|(n, _)| *n).collect();
            WasmError::other(format!(
                "unknown optimisation preset `{name}`; known optimisation presets: {}",
                known.join(", ")
            ))
        })
}

/// The optimisation in normalised form: `{ notes, variables: [{ parameter, unit (SI), lower,
/// upper, initial (the gearbox's own value), display: { label, unit, scale (display → SI) } }],
/// constraints (count), algorithms, budget, seed, seeds, run: { transient_periods, record_periods },
/// sbo: { initial_points, infill, tolerance_db (deprecated, ignored), stop_ei_fraction,
/// correlation, nugget }, stages (names), speeds, limits, work }`.
/// Errors start with the field's path (`variables[0].upper`, `budget`, `algorithms[1]`,
/// `gearbox`, `stages[2].mass`); a budget outside `limits` (the Kriging loop's d + 3 first
/// points and its largest budget, the work limit) is an error naming `budget`. `limits`:
/// `{ lower, upper` (the budgets accepted with these variables, algorithms and periods),
/// `work_per_evaluation` (idler periods per true evaluation of every algorithm), `work_limit`
/// (idler periods), `lower_reason`, `upper_reason` (words, or null) `}`, and `work` the
/// estimate of this budget and all the seeds, idler periods.
pub fn validate_optimization(json: &str) -> Result<JsValue, WasmError> {
    let file: OptimizeFile = crate::doc::parse_file(json)?;
    let opt = file.validate()?;
    to_js(&view(&opt, &file))
}

#[derive(Serialize)]
struct InitialView {
    variables: Vec<String>,
    units: Vec<&'static str>,
    #[serde(flatten)]
    design: crate::optim::gearbox::Design,
    references: Vec<crate::optim::gearbox::ReferenceDesign>,
    /// The noise floor under every design, dB.
    floor_db: f64,
}

/// The initial design (the gearbox's own values): `{ variables (paths), units (SI), x (SI),
/// worst_db, totals_db (per speed), violation, cases, worst_case, active, references, floor_db
/// (dB: L_basic + 10 lg(n − 1), below every design's Y_r) }`; one
/// gearbox evaluation per envelope case, for it and for each reference design.
pub fn initial_design_js(json: &str) -> Result<JsValue, WasmError> {
    let opt = parse_optimization(json)?;
    let design = initial_design(&opt)?;
    to_js(&InitialView {
        variables: opt.variables.iter().map(|p| p.path()).collect(),
        units: opt.variables.iter().map(|p| p.unit()).collect(),
        design,
        references: crate::optim::gearbox::reference_designs(&opt),
        floor_db: crate::optim::gearbox::floor_of(&opt),
    })
}

/// Runs algorithm `algorithmIndex` (0-based, into the document's `algorithms`) alone with the
/// document's budget and seed, and returns its result with its `status` (the same run as
/// `rattlelab optimize` makes for it): `{ status: "done" | "cancelled", algorithm, best: { x,
/// worst_db, totals_db, violation }, evaluations, termination, history: { points: [{ iteration,
/// evaluations, best_f, best_violation }] }, sbo_steps?, sbo_initial? }`, or, when the run
/// failed (an idler run spent its event budget, a Kriging fit failed), `{ status: "failed",
/// algorithm, evaluations, error }` with `error` the error's detail (`kind`, `message`, `path`,
/// ...). `onProgress(evaluations, budget)` after every true evaluation; returning `false`
/// cancels: the run comes back with `status: "cancelled"` (`termination: "Cancelled"`), its
/// history and best design so far. A bad document or index, or a throwing `onProgress` ("the
/// progress callback threw: …"), throws.
pub fn optimize_algorithm(
    json: &str,
    algorithm_index: u32,
    on_progress: &js_sys::Function,
) -> Result<JsValue, WasmError> {
    let opt = parse_optimization(json)?;
    let count = opt.algorithms.len();
    if algorithm_index as usize >= count {
        return Err(ParamError::OutOfRange {
            field: "algorithmIndex".into(),
            value: f64::from(algorithm_index),
            allowed: Allowed::words(format!(
                "an index from 0 to {} into the document's algorithms",
                count.saturating_sub(1)
            ))
            .with_lower(0.0, true, "")
            .with_upper(count.saturating_sub(1) as f64, true, "")
            .whole_number(),
        }
        .into());
    }
    let budget = opt.budget as u64;
    let (mut progress, thrown) = js_progress(on_progress);
    let run = run_algorithm(&opt, algorithm_index as usize, &mut |n| {
        progress(n as u64, budget)
    })
    .map_err(|e| thrown.error(e.into()))?;
    if thrown.0.borrow().is_some() {
        let cancel = SolverError::Interrupted {
            work: "optimisation",
        };
        return Err(thrown.error(cancel.into()));
    }
    to_js(&run)
}

/// The statistics' input: `{ budget, algorithms?, runs }`.
#[derive(serde::Deserialize)]
struct StatisticsInput {
    budget: f64,
    #[serde(default)]
    algorithms: Vec<String>,
    runs: Vec<SeedRun>,
}

/// The statistics over seeds of `{ budget, algorithms?, runs }`: `runs` are
/// `optimizeAlgorithm` results each with its `seed` added (any order; cancelled and failed runs
/// are counted in `left_out` only), `algorithms` the order of the output (default: order of
/// appearance). Returns `{ budget, seeds, quantiles, evaluations (the common grid), algorithms:
/// [{ algorithm, runs, left_out, final: { q1, median, q3 }, median, q1, q3 }], pairs: [{ a, b,
/// a_better, b_better, ties, seeds }] }` in dB, `null` where a quantile is undefined (the same
/// as `rattlelab optimize`'s `statistics`). Errors name `data.budget` or the run's field.
pub fn optimization_statistics(data: JsValue) -> Result<JsValue, WasmError> {
    let input: StatisticsInput = chart_data(data, "{ budget, algorithms?, runs }")?;
    let max = crate::optim::gearbox::MAX_BUDGET as f64;
    let budget = crate::error::whole("data.budget", input.budget, 1.0, max)? as usize;
    to_js(&statistics(budget, &input.algorithms, &input.runs))
}

fn chart_data<T: DeserializeOwned>(value: JsValue, what: &str) -> Result<T, WasmError> {
    serde_wasm_bindgen::from_value(value)
        .map_err(|e| super::draw::named(ChartError::Data(format!("not {what}: {e}")), "data"))
}

/// The convergence chart of `{ initial_db, runs }`.
struct ConvergenceChart(ConvergenceData);
/// The Kriging fit chart of `{ steps }`.
struct KrigingChart(KrigingFit);
/// The before/after chart of `{ initial, best, label }`.
struct DesignChart(DesignTotals);
/// The median and band chart of `{ initial_db, evaluations, algorithms }`.
struct StatisticsChart(StatisticsData);

chart_with! {
    ConvergenceChart => draw_convergence_with,
    KrigingChart => draw_kriging_fit_with,
    DesignChart => draw_design_totals_with,
    StatisticsChart => draw_statistics_with,
}

fn statistics_chart(data: JsValue) -> Result<StatisticsChart, WasmError> {
    chart_data(
        data,
        "{ initial_db, evaluations, algorithms } (optimizationStatistics)",
    )
    .map(StatisticsChart)
}

/// Draws Fig. 17 over seeds from `optimizationStatistics`'s result with `initial_db` added: per
/// algorithm the median best Y_r so far (dB) against true evaluations with its interquartile
/// band, its own colour and line pattern, and a legend of each final median [Q1, Q3] and seed
/// count. `pixelRatio` as for `drawTimeResponse`. Returns one frame (CSS px, the plot without
/// the legend column): x true evaluations (a count from 0), y best Y_r in dB. Main thread only.
pub fn draw_statistics_js(
    canvas: web_sys::HtmlCanvasElement,
    data: JsValue,
    pixel_ratio: Option<f64>,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    let chart = statistics_chart(data)?;
    draw_opted(
        "drawOptimizationStatistics",
        canvas,
        pixel_ratio,
        chart,
        &opts,
    )
}

/// The statistics chart as an SVG document (text) of `width` × `height` px; arguments and
/// errors as `drawOptimizationStatistics`.
pub fn statistics_svg_js(
    data: JsValue,
    width: u32,
    height: u32,
    opts: JsValue,
) -> Result<String, WasmError> {
    let chart = statistics_chart(data)?;
    svg_opted("optimizationStatisticsSvg", width, height, chart, &opts)
}

fn convergence_chart(data: JsValue) -> Result<ConvergenceChart, WasmError> {
    chart_data(data, "{ initial_db, runs }").map(ConvergenceChart)
}

fn kriging_chart(data: JsValue) -> Result<KrigingChart, WasmError> {
    chart_data(data, "{ steps } (the surrogate run's sbo_steps)").map(KrigingChart)
}

fn design_chart(data: JsValue) -> Result<DesignChart, WasmError> {
    chart_data(data, "{ initial, best, label }").map(DesignChart)
}

/// Draws the convergence chart (paper Fig. 17) from `{ initial_db, runs }`, `runs` as
/// `optimizeAlgorithm` returned them (any subset, any order): best Y_r (dB) against true
/// evaluations, one colour per algorithm, the initial level dashed. `pixelRatio` as for
/// `drawTimeResponse`. Returns one frame (CSS px, the plot without the legend column): x true
/// evaluations (a count from 0), y best Y_r in dB. Main thread only.
pub fn draw_convergence_js(
    canvas: web_sys::HtmlCanvasElement,
    data: JsValue,
    pixel_ratio: Option<f64>,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    let chart = convergence_chart(data)?;
    draw_opted(
        "drawOptimizationConvergence",
        canvas,
        pixel_ratio,
        chart,
        &opts,
    )
}

/// The convergence chart as an SVG document (text) of `width` × `height` px; arguments and
/// errors as `drawOptimizationConvergence`.
pub fn convergence_svg_js(
    data: JsValue,
    width: u32,
    height: u32,
    opts: JsValue,
) -> Result<String, WasmError> {
    let chart = convergence_chart(data)?;
    svg_opted("optimizationConvergenceSvg", width, height, chart, &opts)
}

/// Draws the Kriging fit chart from `{ steps }` (the surrogate run's `sbo_steps`): predicted
/// against true Y_r (dB) at each infill step, ±2σ, the line y = x and the LOO RMSE. `pixelRatio`
/// as for `drawTimeResponse`. Returns one frame (CSS px): x true Y_r in dB, y the prediction in
/// dB, over the same range.
pub fn draw_kriging_fit_js(
    canvas: web_sys::HtmlCanvasElement,
    data: JsValue,
    pixel_ratio: Option<f64>,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    let chart = kriging_chart(data)?;
    draw_opted("drawKrigingFit", canvas, pixel_ratio, chart, &opts)
}

/// The Kriging fit chart as an SVG document (text) of `width` × `height` px; arguments and
/// errors as `drawKrigingFit`.
pub fn kriging_fit_svg_js(
    data: JsValue,
    width: u32,
    height: u32,
    opts: JsValue,
) -> Result<String, WasmError> {
    svg_opted("krigingFitSvg", width, height, kriging_chart(data)?, &opts)
}

/// Draws the before/after chart from `{ initial, best, label }` (per-speed totals in dB of the
/// initial and the best design): grouped bars, the worst speed of each outlined. `pixelRatio` as
/// for `drawTimeResponse`. Returns one frame (CSS px): x categorical, speed k + 1 centred at
/// x = k + 0.5 (`xCategories[k]` = `speed k+1`), y total level in dB.
pub fn draw_design_totals_js(
    canvas: web_sys::HtmlCanvasElement,
    data: JsValue,
    pixel_ratio: Option<f64>,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    let chart = design_chart(data)?;
    draw_opted("drawDesignTotals", canvas, pixel_ratio, chart, &opts)
}

/// The before/after chart as an SVG document (text) of `width` × `height` px; arguments and
/// errors as `drawDesignTotals`.
pub fn design_totals_svg_js(
    data: JsValue,
    width: u32,
    height: u32,
    opts: JsValue,
) -> Result<String, WasmError> {
    svg_opted("designTotalsSvg", width, height, design_chart(data)?, &opts)
}
