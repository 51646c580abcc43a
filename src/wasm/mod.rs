//! The JavaScript boundary (wasm32 only): the one module that imports `wasm_bindgen`, `js_sys`
//! and `web_sys`. It wraps the core; the core knows nothing of it.
//!
//! Scenarios go in as JSON text in SI units (docs/formats.md). Reports come out as plain objects
//! (serde-wasm-bindgen, JSON-compatible: `None` is `null`); time series come out as
//! `Float64Array`s so they cross `postMessage` from a worker by structured clone.
//!
//! ## Errors
//! Every export that fails throws a JavaScript `Error` whose `message` is the core's message in
//! SI units and which carries a `detail` property: the core error as data
//! ([`ErrorDetail`]: `kind`, `path`, `value`, `unit`, `allowed`,
//! `lower`/`upper` with their inclusiveness, `integer`, `relative_to`, `other`; `null` where
//! absent), so that the page restates it in its own units without reading the words. For a
//! parameter error the message **begins with the document path of the offending field**
//! (`pair.backlash must be greater than 0 m (got -0.001)`,
//! `pair.inertia: give either pair.mass or pair.inertia, not both`), which is also
//! `detail.path`. Errors of the boundary itself (an unknown preset name, a callback that threw)
//! have `detail.kind` `other`. No export panics on bad input.
//!
//! ## Arguments
//! Every export that takes arguments is defined in [`edge`]: it receives each argument as a
//! `JsValue` and checks it by its JavaScript name ([`args`]: the type, whole numbers where counts
//! are taken, finite numbers, `null` / `undefined` only where optional, at most 16 Mi characters
//! of document text and 256 of a name, at most 2^23 + 1 elements in one array of a data argument
//! and 2^25 in all), before any work. A failed check throws an `Error` whose message begins with
//! the argument's name (`json: must be a string (scenario JSON text) (got undefined)`,
//! `periods must be a whole number from 1 to 4294967295 (got 2.5)`, `onProgress: must be a
//! function (got a number)`), also `detail.path`; the draw exports first check that a document
//! exists. The typed Rust functions the exports call (same names in this module and its
//! siblings) are the Rust API; messages longer than 2000 characters are cut.
//!
//! A panic would be a bug; [`panic_hook`] turns one into a thrown `Error` with its message.
//!
//! The exports return `Result<_, WasmError>` rather than wasm-bindgen's `JsError`: a `JsError`
//! can only be made from a message (there is no way to build one from a `JsValue` carrying a
//! `detail`), and its blanket `From<E: std::error::Error>` would let `?` on a core error throw an
//! `Error` without `detail`. [`WasmError`] converts only from the core's error types, all through
//! [`WasmError::from_detail`], the one place a thrown `Error` is made.
//!
//! ## Exports (JavaScript names)
//! `validateScenario`, `simulate`, `simulateWithProgress`, `simulateSeries`,
//! `simulateSeriesWithProgress`, `preset`, `presetNames`, `drawTimeResponse`; for gearboxes
//! `validateGearbox`, `gearbox`, `gearboxWithProgress`, `gearboxPresetNames`, `gearboxPreset`,
//! `gearboxIdlerScenario`, `fitGearboxNoise`, `drawGearboxTotals`; for analysis `spectrum`, `maps`, `motionType`,
//! `analyseScenario`, `validateSweep`, `sweepPresetNames`, `sweepPreset`, `sweepPoints`,
//! `sweepContinuation`, `validateMap`, `mapCells`, `thresholdRatio`, `drawPhaseMap`,
//! `drawPoincareMap`, `drawSpectrum`, `drawBifurcation`, `drawRegimeMap`; for optimisation
//! `optimizePresetNames`, `optimizePreset`, `validateOptimization`, `initialDesign`,
//! `optimizeAlgorithm`, `drawOptimizationConvergence`, `drawKrigingFit`, `drawDesignTotals`;
//! for the work limits `workLimits`, `estimateWork`; for periodic orbits
//! `continuationPresetNames`, `continuationPreset`, `validateContinuation`, `continueOrbits`,
//! `basinsPresetNames`, `basinsPreset`, `validateBasins`, `basinsRows`, `mergeBasins`,
//! `drawMultipliers`, `drawBasins`; for measured traces `harmonicsFromTrace`, `drawTrace`; for
//! run-ups `drawRunup`, `drawCampbell`; for auralisation `renderAudio`, `audioWav`;
//! and each chart as an SVG document, `timeResponseSvg`, `phaseMapSvg`, `poincareMapSvg`,
//! `spectrumSvg`, `bifurcationSvg`, `regimeMapSvg`, `gearboxTotalsSvg`,
//! `optimizationConvergenceSvg`, `krigingFitSvg`, `designTotalsSvg`, `multipliersSvg`,
//! `basinsSvg`, `traceSvg`, `runupSvg`, `campbellSvg`.
//!
//! ## Charts
//! Every `draw…` export takes an optional last argument `pixelRatio` (canvas px per CSS px,
//! default 1, from 0.5 to 8): the chart is laid out at the canvas size divided by it and drawn
//! through [`Scaled`](crate::chart::Scaled), sharp on HiDPI screens. Each returns its plotting
//! frames ([`PlotFrame`], camelCase) in CSS px, except `drawGearboxTotals`, which returns its bar
//! boxes in CSS px. The `…Svg` exports take the draw export's data arguments followed by `width`
//! and `height` (px) and return the SVG document as text; like the draw exports they need a
//! document (plotters measures text through the DOM on wasm32).

mod analysis;
pub mod args;
mod audio;
mod batch;
mod draw;
pub mod edge;
pub mod figures;
mod gearbox;
mod limits;
mod optim;
mod orbit;
mod runup;
mod runup_charts;
mod sensitivity;
mod series;
mod trace;

pub use analysis::{
    analyse_scenario, bifurcation_svg_js, draw_bifurcation_js, draw_phase_map_js,
    draw_poincare_map_js, draw_regime_map_js, draw_spectrum_js, map_cells, maps, motion_type,
    phase_map_svg_js, poincare_map_svg_js, regime_map_svg_js, spectrum, spectrum_svg_js,
    spectrum_windowed, sweep_continuation, sweep_points, sweep_preset, sweep_preset_names,
    threshold_ratio_js, validate_map, validate_sweep,
};

pub use optim::{
    convergence_svg_js, design_totals_svg_js, draw_convergence_js, draw_design_totals_js,
    draw_kriging_fit_js, draw_statistics_js, initial_design_js, kriging_fit_svg_js,
    optimization_statistics, optimize_algorithm, optimize_preset, optimize_preset_names,
    parse_optimization, statistics_svg_js, validate_optimization,
};

pub use limits::{estimate_work, work_limits};

pub use audio::{audio_wav, render_audio};
pub use orbit::{
    basins_preset, basins_rows, basins_svg_js, continuation_preset, continue_orbits,
    draw_basins_js, draw_multipliers_js, merge_basins, multipliers_svg_js, validate_basins,
    validate_continuation,
};
pub use runup_charts::{campbell_svg_js, draw_campbell_js, draw_runup_js, runup_svg_js};
pub use trace::{draw_trace_js, harmonics_from_trace, trace_svg_js};

pub use gearbox::{
    draw_gearbox_totals_js, gearbox, gearbox_idler_scenario, gearbox_preset, gearbox_preset_names,
    gearbox_totals_svg_js, gearbox_with_progress, idler_scenario, parse_gearbox, validate_gearbox,
};

use crate::chart::{
    draw_time_response_with, ChartError, ChartOptions, TimeResponse, TimeResponseDrawn, View,
};
use crate::doc::presets::{self, PRESETS};
use crate::error::{Error, ErrorDetail, ParamError, SolverError};
use crate::model::Scenario;
use crate::report::SimulationReport;
use crate::solver::{simulate_with, Options, Simulation};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// Installs [`panic_hook`] when the module is instantiated (browser, worker and Node alike);
/// `private`: not a JS export.
#[wasm_bindgen(start, private)]
pub fn start() {
    std::panic::set_hook(Box::new(panic_hook));
}

/// The boundary's last line of defence: no export panics on any input (each checks its
/// arguments and returns an `Error`), but should a bug panic all the same, the panic surfaces
/// in JavaScript as a thrown `Error` whose message is `rattlelab: internal error (a bug, please
/// report it): ` followed by the panic's location and message, instead of the bare trap
/// `RuntimeError: unreachable`. (The exception unwinds the wasm stack without running
/// destructors, and the runtime still counts the panic, so a second panic in the same instance
/// traps: reload the module after an internal error.)
pub fn panic_hook(info: &std::panic::PanicHookInfo<'_>) {
    wasm_bindgen::throw_str(&format!(
        "rattlelab: internal error (a bug, please report it): {info}"
    ));
}

/// How many progress calls a run makes at most (besides the last one).
const PROGRESS_CALLS: u64 = 100;

/// The message JavaScript sees for a core error: the core's `Display`, prefixed by the field path
/// when a parameter error's message would not already start with it.
pub fn error_message(e: &Error) -> String {
    let text = e.to_string();
    match e {
        Error::Param(p) => {
            let field = p.field();
            if text.starts_with(field) {
                text
            } else {
                format!("{field}: {text}")
            }
        }
        Error::Solver(_) | Error::Chart(_) | Error::Surrogate(_) | Error::Orbit(_) => text,
    }
}

/// What every export throws: a JavaScript `Error` whose `message` is the error's message (SI
/// units) and whose `detail` is its [`ErrorDetail`] as a plain object (see the module docs).
#[derive(Debug, Clone)]
pub struct WasmError(JsValue);

impl WasmError {
    /// The one conversion to a thrown value: a JS `Error` with `message` = `detail.message` and
    /// the `detail` property.
    pub fn from_detail(detail: &ErrorDetail) -> Self {
        let mut detail = detail.clone();
        detail.message = shortened(&detail.message).into_owned();
        let error = js_sys::Error::new(&detail.message);
        let serializer = serde_wasm_bindgen::Serializer::json_compatible();
        if let Ok(data) = detail.serialize(&serializer) {
            // Setting a property on a fresh Error object cannot fail.
            let _ = js_sys::Reflect::set(&error, &JsValue::from_str("detail"), &data);
        }
        Self(error.into())
    }

    /// An error of the boundary itself (kind `other`): an unknown name, a failed conversion.
    pub fn other(message: impl Into<String>) -> Self {
        Self::from_detail(&ErrorDetail::other(message))
    }
}

/// Longest message thrown, characters: a message quoting a huge input (an unknown 10 MB key)
/// is cut there and ends with `…`.
const MAX_MESSAGE: usize = 2000;

fn shortened(message: &str) -> std::borrow::Cow<'_, str> {
    match message.char_indices().nth(MAX_MESSAGE) {
        Some((cut, _)) => format!("{}…", &message[..cut]).into(),
        None => message.into(),
    }
}

impl From<Error> for WasmError {
    fn from(e: Error) -> Self {
        let mut detail = e.detail();
        detail.message = error_message(&e);
        Self::from_detail(&detail)
    }
}

impl From<ParamError> for WasmError {
    fn from(e: ParamError) -> Self {
        Error::from(e).into()
    }
}

impl From<ChartError> for WasmError {
    fn from(e: ChartError) -> Self {
        Error::from(e).into()
    }
}

impl From<SolverError> for WasmError {
    fn from(e: SolverError) -> Self {
        Error::from(e).into()
    }
}

impl From<WasmError> for JsValue {
    fn from(e: WasmError) -> Self {
        e.0
    }
}

fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, WasmError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| WasmError::other(format!("cannot convert the result to JavaScript: {e}")))
}

/// Parses and validates a scenario; the core error names the field.
pub fn parse_scenario(json: &str) -> Result<Scenario, Error> {
    Ok(Scenario::from_json(json)?)
}

/// Runs `s` with dense output, calling `progress(done, total)` (periods) about
/// [`PROGRESS_CALLS`] times; `progress` returning `false` cancels the run.
fn run(
    s: &Scenario,
    keep_trajectory: bool,
    progress: &mut dyn FnMut(u64, u64) -> bool,
) -> Result<Simulation, Error> {
    let opts = Options {
        keep_trajectory,
        keep_transient: false,
    };
    let mut every = 0;
    simulate_with(s, opts, &mut |done, total| {
        if every == 0 {
            every = (total / PROGRESS_CALLS).max(1);
        }
        if done % every == 0 || done == total {
            progress(done, total)
        } else {
            true
        }
    })
}

/// Adapts a JavaScript `(done, total) => boolean | undefined` callback: `false` cancels, a thrown
/// exception cancels and is reported in the error message.
fn js_progress(callback: &js_sys::Function) -> (impl FnMut(u64, u64) -> bool + '_, ThrownSlot) {
    let thrown = ThrownSlot::default();
    let slot = thrown.clone();
    let f = move |done: u64, total: u64| match callback.call2(
        &JsValue::NULL,
        &JsValue::from_f64(done as f64),
        &JsValue::from_f64(total as f64),
    ) {
        Ok(v) => v.as_bool() != Some(false),
        Err(exception) => {
            slot.set(&exception);
            false
        }
    };
    (f, thrown)
}

/// Holds the text of an exception thrown by a progress callback.
#[derive(Clone, Default)]
struct ThrownSlot(std::rc::Rc<std::cell::RefCell<Option<String>>>);

impl ThrownSlot {
    fn set(&self, exception: &JsValue) {
        let text = exception
            .dyn_ref::<js_sys::Error>()
            .map(|e| String::from(e.message()))
            .or_else(|| exception.as_string())
            .unwrap_or_else(|| "a non-Error value".into());
        *self.0.borrow_mut() = Some(text);
    }

    /// The error to report: the callback's exception if it threw, the core error otherwise.
    fn error(&self, e: Error) -> WasmError {
        match (&*self.0.borrow(), &e) {
            (
                Some(text),
                Error::Solver(SolverError::Cancelled { .. } | SolverError::Interrupted { .. }),
            ) => WasmError::other(format!("the progress callback threw: {text}")),
            _ => e.into(),
        }
    }
}

/// The scenario in normalised form (`mass` and `drag_force`, every run setting spelled out, an
/// `excitation.engine` kept beside the period and harmonics it gives, SI units) as a plain
/// object, or an error whose message starts with the bad field's path.
pub fn validate_scenario(json: &str) -> Result<JsValue, WasmError> {
    let file = crate::doc::parse_file::<crate::doc::scenario::ScenarioFile>(json)?;
    to_js(&file.normalised()?)
}

/// Runs a scenario: `{ impacts, sticks, summary }` exactly as docs/formats.md (SI units: s, m, N·s,
/// m/s; `summary.period` is `null` when not periodic).
pub fn simulate(json: &str) -> Result<JsValue, WasmError> {
    let s = parse_scenario(json)?;
    let sim = run(&s, false, &mut |_, _| true)?;
    to_js(&SimulationReport::of(&sim, &s))
}

/// `simulate` with `onProgress(done, total)` called with periods done and in all, about 100
/// times per run; returning `false` (or throwing) cancels the run with an error.
pub fn simulate_with_progress(
    json: &str,
    on_progress: &js_sys::Function,
) -> Result<JsValue, WasmError> {
    let s = parse_scenario(json)?;
    let (mut progress, thrown) = js_progress(on_progress);
    let sim = run(&s, false, &mut progress).map_err(|e| thrown.error(e))?;
    to_js(&SimulationReport::of(&sim, &s))
}

/// Runs a scenario and samples the first `periods` recorded periods (clamped to
/// `run.record_periods`) at `samples_per_period` points each from the exact dense output.
///
/// Returns `{ t, x, y, yPlusBacklash, impactT, impactX, impactFlank, impactIntensity }` as
/// `Float64Array`s (s, m, m, m; s, m, 0/1, N·s; impacts only inside the sampled window) plus
/// `summary` (docs/formats.md, over the whole recorded window), `stickCount`, `impactCount`
/// (whole window), `backlash` (m), `period` (s), `periodsShown` and `recordStart` (s).
pub fn simulate_series(
    json: &str,
    periods: u32,
    samples_per_period: u32,
) -> Result<JsValue, WasmError> {
    series_impl(json, periods, samples_per_period, &mut |_, _| true, None)
}

/// `simulateSeries` with a progress callback `onProgress(done, total)`, as for
/// `simulateWithProgress`.
pub fn simulate_series_with_progress(
    json: &str,
    periods: u32,
    samples_per_period: u32,
    on_progress: &js_sys::Function,
) -> Result<JsValue, WasmError> {
    let (mut progress, thrown) = js_progress(on_progress);
    series_impl(
        json,
        periods,
        samples_per_period,
        &mut progress,
        Some(&thrown),
    )
}

fn series_impl(
    json: &str,
    periods: u32,
    samples_per_period: u32,
    progress: &mut dyn FnMut(u64, u64) -> bool,
    thrown: Option<&ThrownSlot>,
) -> Result<JsValue, WasmError> {
    let s = parse_scenario(json)?;
    // Check the chart arguments before spending time on the run.
    if periods == 0 {
        return Err(ChartError::Periods {
            periods,
            max: s.run.record_periods,
        }
        .into());
    }
    let sim = run(&s, true, progress).map_err(|e| match thrown {
        Some(t) => t.error(e),
        None => e.into(),
    })?;
    let data = TimeResponse::from_simulation(&s, &sim, periods, samples_per_period)?;
    series::to_object(&s, &sim, &data, periods.min(s.run.record_periods))
}

/// The scenario document (JSON text, SI units) of a preset by name (`table1`, ...).
pub fn preset(name: &str) -> Result<String, WasmError> {
    presets::preset(name).map(str::to_string).ok_or_else(|| {
        let known: Vec<&str> = PRESETS.iter().map(|(n, _)| *n).collect();
        WasmError::other(format!(
            "unknown preset `{name}`; known presets: {}",
            known.join(", ")
        ))
    })
}

/// The names of the shipped presets, as an array of strings.
#[wasm_bindgen(js_name = presetNames)]
pub fn preset_names() -> Vec<String> {
    PRESETS.iter().map(|(n, _)| (*n).to_string()).collect()
}

/// The package version of this build (`Cargo.toml`'s `version`, e.g. `0.1.0`): the page shows it
/// in its footer and in printed reports.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// Whether a document with a `<body>` exists (plotters needs one to measure text).
fn has_body() -> bool {
    web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.body())
        .is_some()
}

/// The time-response chart of a `simulateSeries` object, with design B and the options.
struct TimeResponseChart {
    a: TimeResponse,
    b: Option<TimeResponse>,
    view: Option<View>,
    opts: ChartOptions,
}

impl draw::Chart for TimeResponseChart {
    type Drawn = TimeResponseDrawn;
    fn draw<DB: plotters::prelude::DrawingBackend>(
        &self,
        area: &plotters::prelude::DrawingArea<DB, plotters::coord::Shift>,
    ) -> Result<TimeResponseDrawn, ChartError> {
        draw_time_response_with(area, &self.a, self.b.as_ref(), self.view, &self.opts)
    }
}

/// The keys of the time response's `opts`.
const TIME_OPTS: [&str; 5] = ["range", "caption", "b", "labels", "view"];

fn time_response_chart(series: &JsValue, opts: &JsValue) -> Result<TimeResponseChart, WasmError> {
    let o = args::chart_opts(opts, &TIME_OPTS)?;
    let a = series::from_object(series).map_err(|e| draw::named(e, "series"))?;
    let b =
        o.b.as_ref()
            .map(|b| series::from_object(b).map_err(|e| draw::named_b(e, "series")))
            .transpose()?;
    Ok(TimeResponseChart {
        a,
        b,
        view: o.view.as_deref().and_then(View::from_name),
        opts: o.chart(),
    })
}

/// What the time response returns to JS: the frames, with `view` (`"absolute"` or `"gap"`) set
/// on the array.
fn time_response_js(d: &TimeResponseDrawn) -> Result<JsValue, WasmError> {
    draw::frames_with(&d.frames, &[("view", JsValue::from_str(d.view.as_str()))])
}

/// Draws the time-response chart on `canvas` from an object returned by `simulateSeries` (also
/// after a `postMessage` round trip). `pixelRatio` (optional, default 1, from 0.5 to 8) is canvas
/// pixels per CSS pixel: the chart is laid out at `canvas.width / pixelRatio` ×
/// `canvas.height / pixelRatio` CSS px and drawn sharp at the canvas's full pixel size.
///
/// Returns the plotting frames `[{ left, top, width, height, x: [lo, hi], y: [lo, hi], xLog,
/// yLog, xLabel, yLabel, xCategories }]` in CSS px (`chart::PlotFrame`): one frame, x time in ms
/// from the start of the run (so the window starts at `recordStart` × 1000, not 0), y
/// displacement in mm (or the gap z = x − y in mm in the gap view), with `view` set on the
/// array: `"absolute"` or `"gap"`, the view drawn. `opts` (optional) is the chart options
/// object (`range`, `caption`, `b`, `labels`, `view`; docs/web.md), `b` another
/// `simulateSeries` object drawn as design B. Must run where a document with a `<body>` exists
/// (plotters measures text through the DOM): the page's main thread.
pub fn draw_time_response_js(
    canvas: web_sys::HtmlCanvasElement,
    series: JsValue,
    pixel_ratio: Option<f64>,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    let chart = time_response_chart(&series, &opts)?;
    time_response_js(&draw::on_canvas(
        "drawTimeResponse",
        canvas,
        pixel_ratio,
        &chart,
    )?)
}

/// The time-response chart of a `simulateSeries` object as an SVG document (text) of `width` ×
/// `height` px, laid out as `drawTimeResponse` lays it out on a canvas of that CSS size. Same
/// errors as `drawTimeResponse`, plus `width` / `height` out of 1 to 20 000 px; needs a document.
pub fn time_response_svg_js(
    series: JsValue,
    width: u32,
    height: u32,
    opts: JsValue,
) -> Result<String, WasmError> {
    draw::to_svg(
        "timeResponseSvg",
        width,
        height,
        &time_response_chart(&series, &opts)?,
    )
}
