//! The exports themselves, as JavaScript sees them: every export that takes arguments is defined
//! here, takes each argument as a `JsValue`, checks it by its JavaScript name ([`super::args`])
//! and calls the typed Rust function of the same meaning in the sibling modules (documented
//! there; the Rust tests call those). So a wrong type, `undefined`, NaN, a fraction, a negative
//! count, a 50 MB string or an array of ten million numbers is an `Error` whose message begins
//! with the argument's name, never a silent coercion or a panic. The exports without arguments
//! (`presetNames`, `figurePresets`, …) stay where they are.

use super::args::{
    canvas, data, function, list, name, numbers, optional_finite, optional_whole, options, text,
    whole,
};
use super::{
    analysis, audio, gearbox as gb, limits, optim, orbit, runup, sensitivity as sens, trace,
    WasmError,
};
use wasm_bindgen::prelude::*;

/// Largest count argument (periods, samples, indices, sizes): the callee checks its own range.
const ANY: u32 = u32::MAX;
const SCENARIO: &str = "scenario JSON text";
const SWEEP: &str = "sweep JSON text";
const MAP: &str = "regime-map JSON text";
const GEARBOX: &str = "gearbox JSON text";
const OPTIMIZATION: &str = "optimisation JSON text";

fn scenario(json: &JsValue) -> Result<String, WasmError> {
    text(json, "json", SCENARIO)
}

/// The time-response density `samplesPerPeriod`: 2 to 100 000 (the total is checked after).
fn series_samples(v: &JsValue) -> Result<u32, WasmError> {
    let max = crate::chart::time_response::MAX_SAMPLES_PER_PERIOD;
    whole(v, "samplesPerPeriod", 2, max)
}

fn progress(on_progress: &JsValue) -> Result<js_sys::Function, WasmError> {
    function(on_progress, "onProgress")
}

/// An SVG size, each side from 1 to 20 000 px (a chart's own minimum is checked when drawing).
fn size(width: &JsValue, height: &JsValue) -> Result<(u32, u32), WasmError> {
    let size = (
        whole(width, "width", 0, ANY)?,
        whole(height, "height", 0, ANY)?,
    );
    crate::chart::check_size(size, (1, 1))?;
    Ok(size)
}

/// The pixel ratio argument (`pixelRatio`, optional): the draw module checks its range.
fn ratio(pixel_ratio: &JsValue) -> Result<Option<f64>, WasmError> {
    optional_finite(pixel_ratio, "pixelRatio")
}

/// The frequency limit of a spectrum chart (`maxHz`, optional): greater than 0 Hz.
fn max_hz(v: &JsValue) -> Result<Option<f64>, WasmError> {
    optional_finite(v, "maxHz")?
        .map(|f| crate::error::positive("maxHz", f, "Hz").map_err(WasmError::from))
        .transpose()
}

// ------------------------------------------------------------------ single pair

/// JS `validateScenario(json)`: [`super::validate_scenario`].
#[wasm_bindgen(js_name = validateScenario)]
pub fn validate_scenario(json: JsValue) -> Result<JsValue, WasmError> {
    super::validate_scenario(&scenario(&json)?)
}

/// JS `estimateWork(json)`: [`limits::estimate_work`].
#[wasm_bindgen(js_name = estimateWork)]
pub fn estimate_work(json: JsValue) -> Result<JsValue, WasmError> {
    limits::estimate_work(&scenario(&json)?)
}

/// JS `simulate(json)`: [`super::simulate`].
#[wasm_bindgen]
pub fn simulate(json: JsValue) -> Result<JsValue, WasmError> {
    super::simulate(&scenario(&json)?)
}

/// JS `simulateWithProgress(json, onProgress)`: [`super::simulate_with_progress`].
#[wasm_bindgen(js_name = simulateWithProgress)]
pub fn simulate_with_progress(json: JsValue, on_progress: JsValue) -> Result<JsValue, WasmError> {
    let json = scenario(&json)?;
    super::simulate_with_progress(&json, &progress(&on_progress)?)
}

/// JS `simulateSeries(json, periods, samplesPerPeriod)`: [`super::simulate_series`].
#[wasm_bindgen(js_name = simulateSeries)]
pub fn simulate_series(
    json: JsValue,
    periods: JsValue,
    samples_per_period: JsValue,
) -> Result<JsValue, WasmError> {
    let json = scenario(&json)?;
    let periods = whole(&periods, "periods", 1, ANY)?;
    let samples = series_samples(&samples_per_period)?;
    super::simulate_series(&json, periods, samples)
}

/// JS `simulateSeriesWithProgress(json, periods, samplesPerPeriod, onProgress)`:
/// [`super::simulate_series_with_progress`].
#[wasm_bindgen(js_name = simulateSeriesWithProgress)]
pub fn simulate_series_with_progress(
    json: JsValue,
    periods: JsValue,
    samples_per_period: JsValue,
    on_progress: JsValue,
) -> Result<JsValue, WasmError> {
    let json = scenario(&json)?;
    let periods = whole(&periods, "periods", 1, ANY)?;
    let samples = series_samples(&samples_per_period)?;
    let f = progress(&on_progress)?;
    super::simulate_series_with_progress(&json, periods, samples, &f)
}

/// JS `preset(name)`: [`super::preset`].
#[wasm_bindgen]
pub fn preset(name_: JsValue) -> Result<String, WasmError> {
    super::preset(&name(&name_, "name")?)
}

/// JS `drawTimeResponse(canvas, series, pixelRatio?, opts?)`: [`super::draw_time_response_js`].
#[wasm_bindgen(js_name = drawTimeResponse)]
pub fn draw_time_response(
    canvas_: JsValue,
    series: JsValue,
    pixel_ratio: JsValue,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    super::draw::needs_document("drawTimeResponse")?;
    let c = canvas(&canvas_, "canvas")?;
    let series = data(&series, "series", "as simulateSeries returns it")?;
    super::draw_time_response_js(c, series, ratio(&pixel_ratio)?, opts)
}

/// JS `timeResponseSvg(series, width, height, opts?)`: [`super::time_response_svg_js`].
#[wasm_bindgen(js_name = timeResponseSvg)]
pub fn time_response_svg(
    series: JsValue,
    width: JsValue,
    height: JsValue,
    opts: JsValue,
) -> Result<String, WasmError> {
    let series = data(&series, "series", "as simulateSeries returns it")?;
    let (w, h) = size(&width, &height)?;
    super::time_response_svg_js(series, w, h, opts)
}

// ------------------------------------------------------------------ analysis

/// A spectrum's window function (`arg`, optional): `"rectangular"` (also for `null` and
/// `undefined`), `"hann"` or `"flat_top"`; anything else is an error naming `arg` and the names.
fn spectrum_window(v: &JsValue, arg: &str) -> Result<crate::analysis::spectrum::Window, WasmError> {
    if v.is_null() || v.is_undefined() {
        return Ok(Default::default());
    }
    Ok(crate::analysis::spectrum::Window::from_name(
        &name(v, arg)?,
        arg,
    )?)
}

/// JS `spectrum(json, signal, periods, samplesPerPeriod, peaks, window?)`:
/// [`analysis::spectrum_windowed`].
#[wasm_bindgen]
pub fn spectrum(
    json: JsValue,
    signal: JsValue,
    periods: JsValue,
    samples_per_period: JsValue,
    peaks: JsValue,
    window: JsValue,
) -> Result<JsValue, WasmError> {
    let json = scenario(&json)?;
    let signal = name(&signal, "signal")?;
    let periods = optional_whole(&periods, "periods", 1, ANY)?;
    let samples = whole(
        &samples_per_period,
        "samplesPerPeriod",
        crate::analysis::spectrum::MIN_SAMPLES_PER_PERIOD,
        crate::analysis::spectrum::MAX_SAMPLES_PER_PERIOD,
    )?;
    let peaks = whole(&peaks, "peaks", 0, ANY)?;
    let window = spectrum_window(&window, "window")?;
    analysis::spectrum_windowed(&json, &signal, periods, samples, peaks, window)
}

/// JS `maps(json, samplesPerPeriod)`: [`analysis::maps`].
#[wasm_bindgen]
pub fn maps(json: JsValue, samples_per_period: JsValue) -> Result<JsValue, WasmError> {
    let json = scenario(&json)?;
    let samples = whole(&samples_per_period, "samplesPerPeriod", 0, ANY)?;
    analysis::maps(&json, samples)
}

/// JS `motionType(json)`: [`analysis::motion_type`].
#[wasm_bindgen(js_name = motionType)]
pub fn motion_type(json: JsValue) -> Result<JsValue, WasmError> {
    analysis::motion_type(&scenario(&json)?)
}

/// JS `analyseScenario(json, periods, samplesPerPeriod, mapSamplesPerPeriod,
/// spectrumSamplesPerPeriod, onProgress, spectrumWindow?)`: [`analysis::analyse_scenario`].
#[wasm_bindgen(js_name = analyseScenario)]
pub fn analyse_scenario(
    json: JsValue,
    periods: JsValue,
    samples_per_period: JsValue,
    map_samples_per_period: JsValue,
    spectrum_samples_per_period: JsValue,
    on_progress: JsValue,
    spectrum_window_: JsValue,
) -> Result<JsValue, WasmError> {
    let json = scenario(&json)?;
    let periods = whole(&periods, "periods", 1, ANY)?;
    let samples = whole(&samples_per_period, "samplesPerPeriod", 0, ANY)?;
    let map = whole(&map_samples_per_period, "mapSamplesPerPeriod", 0, ANY)?;
    let spec = whole(
        &spectrum_samples_per_period,
        "spectrumSamplesPerPeriod",
        0,
        ANY,
    )?;
    let f = progress(&on_progress)?;
    let window = spectrum_window(&spectrum_window_, "spectrumWindow")?;
    analysis::analyse_scenario(&json, periods, samples, map, spec, &f, window)
}

/// JS `validateSweep(json)`: [`analysis::validate_sweep`].
#[wasm_bindgen(js_name = validateSweep)]
pub fn validate_sweep(json: JsValue) -> Result<JsValue, WasmError> {
    analysis::validate_sweep(&text(&json, "json", SWEEP)?)
}

/// JS `sweepPreset(name)`: [`analysis::sweep_preset`].
#[wasm_bindgen(js_name = sweepPreset)]
pub fn sweep_preset(name_: JsValue) -> Result<String, WasmError> {
    analysis::sweep_preset(&name(&name_, "name")?)
}

/// JS `sweepPoints(json, start, count)`: [`analysis::sweep_points`].
#[wasm_bindgen(js_name = sweepPoints)]
pub fn sweep_points(json: JsValue, start: JsValue, count: JsValue) -> Result<JsValue, WasmError> {
    let json = text(&json, "json", SWEEP)?;
    let start = whole(&start, "start", 0, ANY)?;
    let count = whole(&count, "count", 0, ANY)?;
    analysis::sweep_points(&json, start, count)
}

/// JS `sweepContinuation(json, onProgress)`: [`analysis::sweep_continuation`].
#[wasm_bindgen(js_name = sweepContinuation)]
pub fn sweep_continuation(json: JsValue, on_progress: JsValue) -> Result<JsValue, WasmError> {
    let json = text(&json, "json", SWEEP)?;
    analysis::sweep_continuation(&json, &progress(&on_progress)?)
}

/// JS `validateMap(json)`: [`analysis::validate_map`].
#[wasm_bindgen(js_name = validateMap)]
pub fn validate_map(json: JsValue) -> Result<JsValue, WasmError> {
    analysis::validate_map(&text(&json, "json", MAP)?)
}

/// JS `mapCells(json, start, count)`: [`analysis::map_cells`].
#[wasm_bindgen(js_name = mapCells)]
pub fn map_cells(json: JsValue, start: JsValue, count: JsValue) -> Result<JsValue, WasmError> {
    let json = text(&json, "json", MAP)?;
    let start = whole(&start, "start", 0, ANY)?;
    let count = whole(&count, "count", 0, ANY)?;
    analysis::map_cells(&json, start, count)
}

/// JS `thresholdRatio(json)`: [`analysis::threshold_ratio_js`].
#[wasm_bindgen(js_name = thresholdRatio)]
pub fn threshold_ratio(json: JsValue) -> Result<f64, WasmError> {
    analysis::threshold_ratio_js(&scenario(&json)?)
}

const MAPS: &str = "as maps returns it";
const SPECTRUM: &str = "as spectrum returns it";
const BIFURCATION: &str = "{ parameter, branches }";
const REGIME: &str = "{ parameters, x, y, cells }";

/// JS `drawPhaseMap(canvas, maps, coords, pixelRatio?, opts?)`: [`analysis::draw_phase_map_js`].
#[wasm_bindgen(js_name = drawPhaseMap)]
pub fn draw_phase_map(
    canvas_: JsValue,
    maps: JsValue,
    coords: JsValue,
    pixel_ratio: JsValue,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    super::draw::needs_document("drawPhaseMap")?;
    let c = canvas(&canvas_, "canvas")?;
    let maps = data(&maps, "maps", MAPS)?;
    let coords = name(&coords, "coords")?;
    analysis::draw_phase_map_js(c, maps, &coords, ratio(&pixel_ratio)?, opts)
}

/// JS `phaseMapSvg(maps, coords, width, height, opts?)`: [`analysis::phase_map_svg_js`].
#[wasm_bindgen(js_name = phaseMapSvg)]
pub fn phase_map_svg(
    maps: JsValue,
    coords: JsValue,
    width: JsValue,
    height: JsValue,
    opts: JsValue,
) -> Result<String, WasmError> {
    let maps = data(&maps, "maps", MAPS)?;
    let coords = name(&coords, "coords")?;
    let (w, h) = size(&width, &height)?;
    analysis::phase_map_svg_js(maps, &coords, w, h, opts)
}

/// JS `drawPoincareMap(canvas, maps, pixelRatio?, opts?)`: [`analysis::draw_poincare_map_js`].
#[wasm_bindgen(js_name = drawPoincareMap)]
pub fn draw_poincare_map(
    canvas_: JsValue,
    maps: JsValue,
    pixel_ratio: JsValue,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    super::draw::needs_document("drawPoincareMap")?;
    let c = canvas(&canvas_, "canvas")?;
    let maps = data(&maps, "maps", MAPS)?;
    analysis::draw_poincare_map_js(c, maps, ratio(&pixel_ratio)?, opts)
}

/// JS `poincareMapSvg(maps, width, height, opts?)`: [`analysis::poincare_map_svg_js`].
#[wasm_bindgen(js_name = poincareMapSvg)]
pub fn poincare_map_svg(
    maps: JsValue,
    width: JsValue,
    height: JsValue,
    opts: JsValue,
) -> Result<String, WasmError> {
    let maps = data(&maps, "maps", MAPS)?;
    let (w, h) = size(&width, &height)?;
    analysis::poincare_map_svg_js(maps, w, h, opts)
}

/// JS `drawSpectrum(canvas, spectrum, maxHz, pixelRatio?, opts?)`: [`analysis::draw_spectrum_js`].
#[wasm_bindgen(js_name = drawSpectrum)]
pub fn draw_spectrum(
    canvas_: JsValue,
    spectrum: JsValue,
    max_hz_: JsValue,
    pixel_ratio: JsValue,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    super::draw::needs_document("drawSpectrum")?;
    let c = canvas(&canvas_, "canvas")?;
    let spectrum = data(&spectrum, "spectrum", SPECTRUM)?;
    analysis::draw_spectrum_js(c, spectrum, max_hz(&max_hz_)?, ratio(&pixel_ratio)?, opts)
}

/// JS `spectrumSvg(spectrum, maxHz, width, height, opts?)`: [`analysis::spectrum_svg_js`].
#[wasm_bindgen(js_name = spectrumSvg)]
pub fn spectrum_svg(
    spectrum: JsValue,
    max_hz_: JsValue,
    width: JsValue,
    height: JsValue,
    opts: JsValue,
) -> Result<String, WasmError> {
    let spectrum = data(&spectrum, "spectrum", SPECTRUM)?;
    let max = max_hz(&max_hz_)?;
    let (w, h) = size(&width, &height)?;
    analysis::spectrum_svg_js(spectrum, max, w, h, opts)
}

/// JS `drawBifurcation(canvas, data, quantity, colouring, pixelRatio?, opts?)`:
/// [`analysis::draw_bifurcation_js`].
#[wasm_bindgen(js_name = drawBifurcation)]
pub fn draw_bifurcation(
    canvas_: JsValue,
    data_: JsValue,
    quantity: JsValue,
    colouring: JsValue,
    pixel_ratio: JsValue,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    super::draw::needs_document("drawBifurcation")?;
    let c = canvas(&canvas_, "canvas")?;
    let d = data(&data_, "data", BIFURCATION)?;
    let q = name(&quantity, "quantity")?;
    let col = name(&colouring, "colouring")?;
    analysis::draw_bifurcation_js(c, d, &q, &col, ratio(&pixel_ratio)?, opts)
}

/// JS `bifurcationSvg(data, quantity, colouring, width, height, opts?)`:
/// [`analysis::bifurcation_svg_js`].
#[wasm_bindgen(js_name = bifurcationSvg)]
pub fn bifurcation_svg(
    data_: JsValue,
    quantity: JsValue,
    colouring: JsValue,
    width: JsValue,
    height: JsValue,
    opts: JsValue,
) -> Result<String, WasmError> {
    let d = data(&data_, "data", BIFURCATION)?;
    let q = name(&quantity, "quantity")?;
    let col = name(&colouring, "colouring")?;
    let (w, h) = size(&width, &height)?;
    analysis::bifurcation_svg_js(d, &q, &col, w, h, opts)
}

/// JS `drawRegimeMap(canvas, data, metric, pixelRatio?, opts?)`: [`analysis::draw_regime_map_js`].
#[wasm_bindgen(js_name = drawRegimeMap)]
pub fn draw_regime_map(
    canvas_: JsValue,
    data_: JsValue,
    metric: JsValue,
    pixel_ratio: JsValue,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    super::draw::needs_document("drawRegimeMap")?;
    let c = canvas(&canvas_, "canvas")?;
    let d = data(&data_, "data", REGIME)?;
    let m = name(&metric, "metric")?;
    analysis::draw_regime_map_js(c, d, &m, ratio(&pixel_ratio)?, opts)
}

/// JS `regimeMapSvg(data, metric, width, height, opts?)`: [`analysis::regime_map_svg_js`].
#[wasm_bindgen(js_name = regimeMapSvg)]
pub fn regime_map_svg(
    data_: JsValue,
    metric: JsValue,
    width: JsValue,
    height: JsValue,
    opts: JsValue,
) -> Result<String, WasmError> {
    let d = data(&data_, "data", REGIME)?;
    let m = name(&metric, "metric")?;
    let (w, h) = size(&width, &height)?;
    analysis::regime_map_svg_js(d, &m, w, h, opts)
}

// ------------------------------------------------------------------ figures

/// JS `figurePreset(id)`: [`super::figures::figure_preset`].
#[wasm_bindgen(js_name = figurePreset)]
pub fn figure_preset(id: JsValue) -> Result<JsValue, WasmError> {
    super::figures::figure_preset(&name(&id, "id")?)
}

// ------------------------------------------------------------------ gearbox

/// JS `validateGearbox(json)`: [`gb::validate_gearbox`].
#[wasm_bindgen(js_name = validateGearbox)]
pub fn validate_gearbox(json: JsValue) -> Result<JsValue, WasmError> {
    gb::validate_gearbox(&text(&json, "json", GEARBOX)?)
}

/// JS `gearbox(json)`: [`gb::gearbox`].
#[wasm_bindgen]
pub fn gearbox(json: JsValue) -> Result<JsValue, WasmError> {
    gb::gearbox(&text(&json, "json", GEARBOX)?)
}

/// JS `gearboxWithProgress(json, onProgress)`: [`gb::gearbox_with_progress`].
#[wasm_bindgen(js_name = gearboxWithProgress)]
pub fn gearbox_with_progress(json: JsValue, on_progress: JsValue) -> Result<JsValue, WasmError> {
    let json = text(&json, "json", GEARBOX)?;
    gb::gearbox_with_progress(&json, &progress(&on_progress)?)
}

/// JS `gearboxPreset(name)`: [`gb::gearbox_preset`].
#[wasm_bindgen(js_name = gearboxPreset)]
pub fn gearbox_preset(name_: JsValue) -> Result<String, WasmError> {
    gb::gearbox_preset(&name(&name_, "name")?)
}

/// JS `gearboxIdlerScenario(json, stage, speed)`: [`gb::gearbox_idler_scenario`].
#[wasm_bindgen(js_name = gearboxIdlerScenario)]
pub fn gearbox_idler_scenario(
    json: JsValue,
    stage: JsValue,
    speed: JsValue,
) -> Result<String, WasmError> {
    let json = text(&json, "json", GEARBOX)?;
    let stage = whole(&stage, "stage", 0, ANY)?;
    let speed = whole(&speed, "speed", 0, ANY)?;
    gb::gearbox_idler_scenario(&json, stage, speed)
}

const TOTALS: &str = "as gearbox returns it";

/// JS `fitGearboxNoise(result, targets)`: [`gb::fit_gearbox_noise`]; `targets` an array (or
/// `Float64Array`) of at most `MAX_STAGES` numbers.
#[wasm_bindgen(js_name = fitGearboxNoise)]
pub fn fit_gearbox_noise(result: JsValue, targets: JsValue) -> Result<JsValue, WasmError> {
    let r = data(&result, "result", TOTALS)?;
    let t = numbers(&targets, "targets", crate::doc::gearbox::MAX_STAGES as u32)?;
    gb::fit_gearbox_noise(r, &t)
}

/// JS `drawGearboxTotals(canvas, result, pixelRatio?, opts?)`: [`gb::draw_gearbox_totals_js`].
#[wasm_bindgen(js_name = drawGearboxTotals)]
pub fn draw_gearbox_totals(
    canvas_: JsValue,
    result: JsValue,
    pixel_ratio: JsValue,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    super::draw::needs_document("drawGearboxTotals")?;
    let c = canvas(&canvas_, "canvas")?;
    let r = data(&result, "result", TOTALS)?;
    gb::draw_gearbox_totals_js(c, r, ratio(&pixel_ratio)?, opts)
}

/// JS `gearboxTotalsSvg(result, width, height, opts?)`: [`gb::gearbox_totals_svg_js`].
#[wasm_bindgen(js_name = gearboxTotalsSvg)]
pub fn gearbox_totals_svg(
    result: JsValue,
    width: JsValue,
    height: JsValue,
    opts: JsValue,
) -> Result<String, WasmError> {
    let r = data(&result, "result", TOTALS)?;
    let (w, h) = size(&width, &height)?;
    gb::gearbox_totals_svg_js(r, w, h, opts)
}

// ------------------------------------------------------------------ optimisation

/// JS `optimizePreset(name)`: [`optim::optimize_preset`].
#[wasm_bindgen(js_name = optimizePreset)]
pub fn optimize_preset(name_: JsValue) -> Result<String, WasmError> {
    optim::optimize_preset(&name(&name_, "name")?)
}

/// JS `validateOptimization(json)`: [`optim::validate_optimization`].
#[wasm_bindgen(js_name = validateOptimization)]
pub fn validate_optimization(json: JsValue) -> Result<JsValue, WasmError> {
    optim::validate_optimization(&text(&json, "json", OPTIMIZATION)?)
}

/// JS `initialDesign(json)`: [`optim::initial_design_js`].
#[wasm_bindgen(js_name = initialDesign)]
pub fn initial_design(json: JsValue) -> Result<JsValue, WasmError> {
    optim::initial_design_js(&text(&json, "json", OPTIMIZATION)?)
}

/// JS `optimizeAlgorithm(json, algorithmIndex, onProgress)`: [`optim::optimize_algorithm`].
#[wasm_bindgen(js_name = optimizeAlgorithm)]
pub fn optimize_algorithm(
    json: JsValue,
    algorithm_index: JsValue,
    on_progress: JsValue,
) -> Result<JsValue, WasmError> {
    let json = text(&json, "json", OPTIMIZATION)?;
    let index = whole(&algorithm_index, "algorithmIndex", 0, ANY)?;
    optim::optimize_algorithm(&json, index, &progress(&on_progress)?)
}

/// JS `optimizationStatistics(data)`: [`optim::optimization_statistics`].
#[wasm_bindgen(js_name = optimizationStatistics)]
pub fn optimization_statistics(data_: JsValue) -> Result<JsValue, WasmError> {
    optim::optimization_statistics(data(&data_, "data", STATISTICS_IN)?)
}

/// JS `drawOptimizationStatistics(canvas, data, pixelRatio?, opts?)`: [`optim::draw_statistics_js`].
#[wasm_bindgen(js_name = drawOptimizationStatistics)]
pub fn draw_optimization_statistics(
    canvas_: JsValue,
    data_: JsValue,
    pixel_ratio: JsValue,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    super::draw::needs_document("drawOptimizationStatistics")?;
    let c = canvas(&canvas_, "canvas")?;
    let d = data(&data_, "data", STATISTICS)?;
    optim::draw_statistics_js(c, d, ratio(&pixel_ratio)?, opts)
}

/// JS `optimizationStatisticsSvg(data, width, height, opts?)`: [`optim::statistics_svg_js`].
#[wasm_bindgen(js_name = optimizationStatisticsSvg)]
pub fn optimization_statistics_svg(
    data_: JsValue,
    width: JsValue,
    height: JsValue,
    opts: JsValue,
) -> Result<String, WasmError> {
    let d = data(&data_, "data", STATISTICS)?;
    let (w, h) = size(&width, &height)?;
    optim::statistics_svg_js(d, w, h, opts)
}

const STATISTICS_IN: &str = "{ budget, algorithms?, runs }";
const STATISTICS: &str = "{ initial_db, evaluations, algorithms }";
const CONVERGENCE: &str = "{ initial_db, runs }";
const KRIGING: &str = "{ steps }";
const DESIGN: &str = "{ initial, best, label }";

/// JS `drawOptimizationConvergence(canvas, data, pixelRatio?, opts?)`: [`optim::draw_convergence_js`].
#[wasm_bindgen(js_name = drawOptimizationConvergence)]
pub fn draw_optimization_convergence(
    canvas_: JsValue,
    data_: JsValue,
    pixel_ratio: JsValue,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    super::draw::needs_document("drawOptimizationConvergence")?;
    let c = canvas(&canvas_, "canvas")?;
    let d = data(&data_, "data", CONVERGENCE)?;
    optim::draw_convergence_js(c, d, ratio(&pixel_ratio)?, opts)
}

/// JS `optimizationConvergenceSvg(data, width, height, opts?)`: [`optim::convergence_svg_js`].
#[wasm_bindgen(js_name = optimizationConvergenceSvg)]
pub fn optimization_convergence_svg(
    data_: JsValue,
    width: JsValue,
    height: JsValue,
    opts: JsValue,
) -> Result<String, WasmError> {
    let d = data(&data_, "data", CONVERGENCE)?;
    let (w, h) = size(&width, &height)?;
    optim::convergence_svg_js(d, w, h, opts)
}

/// JS `drawKrigingFit(canvas, data, pixelRatio?, opts?)`: [`optim::draw_kriging_fit_js`].
#[wasm_bindgen(js_name = drawKrigingFit)]
pub fn draw_kriging_fit(
    canvas_: JsValue,
    data_: JsValue,
    pixel_ratio: JsValue,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    super::draw::needs_document("drawKrigingFit")?;
    let c = canvas(&canvas_, "canvas")?;
    let d = data(&data_, "data", KRIGING)?;
    optim::draw_kriging_fit_js(c, d, ratio(&pixel_ratio)?, opts)
}

/// JS `krigingFitSvg(data, width, height, opts?)`: [`optim::kriging_fit_svg_js`].
#[wasm_bindgen(js_name = krigingFitSvg)]
pub fn kriging_fit_svg(
    data_: JsValue,
    width: JsValue,
    height: JsValue,
    opts: JsValue,
) -> Result<String, WasmError> {
    let d = data(&data_, "data", KRIGING)?;
    let (w, h) = size(&width, &height)?;
    optim::kriging_fit_svg_js(d, w, h, opts)
}

/// JS `drawDesignTotals(canvas, data, pixelRatio?, opts?)`: [`optim::draw_design_totals_js`].
#[wasm_bindgen(js_name = drawDesignTotals)]
pub fn draw_design_totals(
    canvas_: JsValue,
    data_: JsValue,
    pixel_ratio: JsValue,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    super::draw::needs_document("drawDesignTotals")?;
    let c = canvas(&canvas_, "canvas")?;
    let d = data(&data_, "data", DESIGN)?;
    optim::draw_design_totals_js(c, d, ratio(&pixel_ratio)?, opts)
}

/// JS `designTotalsSvg(data, width, height, opts?)`: [`optim::design_totals_svg_js`].
#[wasm_bindgen(js_name = designTotalsSvg)]
pub fn design_totals_svg(
    data_: JsValue,
    width: JsValue,
    height: JsValue,
    opts: JsValue,
) -> Result<String, WasmError> {
    let d = data(&data_, "data", DESIGN)?;
    let (w, h) = size(&width, &height)?;
    optim::design_totals_svg_js(d, w, h, opts)
}

// ------------------------------------------------------------------ sensitivity

const SENSITIVITY: &str = "{ variables, first_order, total }";

/// JS `validateSensitivity(json)`: [`sens::validate_sensitivity`].
#[wasm_bindgen(js_name = validateSensitivity)]
pub fn validate_sensitivity(json: JsValue) -> Result<JsValue, WasmError> {
    sens::validate_sensitivity(&text(&json, "json", OPTIMIZATION)?)
}

/// JS `sensitivity(json, onProgress)`: [`sens::sensitivity`].
#[wasm_bindgen]
pub fn sensitivity(json: JsValue, on_progress: JsValue) -> Result<JsValue, WasmError> {
    let json = text(&json, "json", OPTIMIZATION)?;
    sens::sensitivity(&json, &progress(&on_progress)?)
}

/// JS `drawSensitivity(canvas, data, pixelRatio?, opts?)`: [`sens::draw_sensitivity_js`].
#[wasm_bindgen(js_name = drawSensitivity)]
pub fn draw_sensitivity(
    canvas_: JsValue,
    data_: JsValue,
    pixel_ratio: JsValue,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    super::draw::needs_document("drawSensitivity")?;
    let c = canvas(&canvas_, "canvas")?;
    let d = data(&data_, "data", SENSITIVITY)?;
    sens::draw_sensitivity_js(c, d, ratio(&pixel_ratio)?, opts)
}

/// JS `sensitivitySvg(data, width, height, opts?)`: [`sens::sensitivity_svg_js`].
#[wasm_bindgen(js_name = sensitivitySvg)]
pub fn sensitivity_svg(
    data_: JsValue,
    width: JsValue,
    height: JsValue,
    opts: JsValue,
) -> Result<String, WasmError> {
    let d = data(&data_, "data", SENSITIVITY)?;
    let (w, h) = size(&width, &height)?;
    sens::sensitivity_svg_js(d, w, h, opts)
}

// ------------------------------------------------------------------ run-up

const RUNUP_DOC: &str = "run-up JSON text";

/// JS `runupPreset(name)`: [`runup::runup_preset`].
#[wasm_bindgen(js_name = runupPreset)]
pub fn runup_preset(name_: JsValue) -> Result<String, WasmError> {
    runup::runup_preset(&name(&name_, "name")?)
}

/// JS `validateRunup(json)`: [`runup::validate_runup`].
#[wasm_bindgen(js_name = validateRunup)]
pub fn validate_runup(json: JsValue) -> Result<JsValue, WasmError> {
    runup::validate_runup(&text(&json, "json", RUNUP_DOC)?)
}

/// JS `runupPoints(json, from, to, onProgress)`: [`runup::runup_points`].
#[wasm_bindgen(js_name = runupPoints)]
pub fn runup_points(
    json: JsValue,
    from: JsValue,
    to: JsValue,
    on_progress: JsValue,
) -> Result<JsValue, WasmError> {
    let json = text(&json, "json", RUNUP_DOC)?;
    let from = whole(&from, "from", 0, ANY)?;
    let to = whole(&to, "to", 0, ANY)?;
    runup::runup_points(&json, from, to, &progress(&on_progress)?)
}

/// JS `mergeRunup(json, chunks)`: [`runup::merge_runup`].
#[wasm_bindgen(js_name = mergeRunup)]
pub fn merge_runup(json: JsValue, chunks: JsValue) -> Result<JsValue, WasmError> {
    let json = text(&json, "json", RUNUP_DOC)?;
    let chunks = list(&chunks, "chunks", "chunks as runupPoints returns them")?;
    runup::merge_runup(&json, &chunks)
}

// ------------------------------------------------------------------ periodic orbits

const CONTINUED: &str = "{ parameter, branches, bifurcations }";
const BASINS_DOC: &str = "basins JSON text";
const CONTINUATION_DOC: &str = "continuation JSON text";

/// JS `continuationPreset(name)`: [`orbit::continuation_preset`].
#[wasm_bindgen(js_name = continuationPreset)]
pub fn continuation_preset(name_: JsValue) -> Result<String, WasmError> {
    orbit::continuation_preset(&name(&name_, "name")?)
}

/// JS `basinsPreset(name)`: [`orbit::basins_preset`].
#[wasm_bindgen(js_name = basinsPreset)]
pub fn basins_preset(name_: JsValue) -> Result<String, WasmError> {
    orbit::basins_preset(&name(&name_, "name")?)
}

/// JS `validateContinuation(json)`: [`orbit::validate_continuation`].
#[wasm_bindgen(js_name = validateContinuation)]
pub fn validate_continuation(json: JsValue) -> Result<JsValue, WasmError> {
    orbit::validate_continuation(&text(&json, "json", CONTINUATION_DOC)?)
}

/// JS `continueOrbits(json, onProgress)`: [`orbit::continue_orbits`].
#[wasm_bindgen(js_name = continueOrbits)]
pub fn continue_orbits(json: JsValue, on_progress: JsValue) -> Result<JsValue, WasmError> {
    let json = text(&json, "json", CONTINUATION_DOC)?;
    orbit::continue_orbits(&json, &progress(&on_progress)?)
}

/// JS `validateBasins(json)`: [`orbit::validate_basins`].
#[wasm_bindgen(js_name = validateBasins)]
pub fn validate_basins(json: JsValue) -> Result<JsValue, WasmError> {
    orbit::validate_basins(&text(&json, "json", BASINS_DOC)?)
}

/// JS `basinsRows(json, fromRow, toRow, onProgress)`: [`orbit::basins_rows`].
#[wasm_bindgen(js_name = basinsRows)]
pub fn basins_rows(
    json: JsValue,
    from_row: JsValue,
    to_row: JsValue,
    on_progress: JsValue,
) -> Result<JsValue, WasmError> {
    let json = text(&json, "json", BASINS_DOC)?;
    let from = whole(&from_row, "fromRow", 0, ANY)?;
    let to = whole(&to_row, "toRow", 0, ANY)?;
    orbit::basins_rows(&json, from, to, &progress(&on_progress)?)
}

/// JS `mergeBasins(json, chunks)`: [`orbit::merge_basins`].
#[wasm_bindgen(js_name = mergeBasins)]
pub fn merge_basins(json: JsValue, chunks: JsValue) -> Result<JsValue, WasmError> {
    let json = text(&json, "json", BASINS_DOC)?;
    let chunks = list(&chunks, "chunks", "chunks as basinsRows returns them")?;
    orbit::merge_basins(&json, &chunks)
}
const BASINS: &str = "{ z, z_dot, cells, attractors }";

/// JS `drawMultipliers(canvas, data, pixelRatio?, opts?)`: [`orbit::draw_multipliers_js`].
#[wasm_bindgen(js_name = drawMultipliers)]
pub fn draw_multipliers(
    canvas_: JsValue,
    data_: JsValue,
    pixel_ratio: JsValue,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    super::draw::needs_document("drawMultipliers")?;
    let c = canvas(&canvas_, "canvas")?;
    let d = data(&data_, "data", CONTINUED)?;
    orbit::draw_multipliers_js(c, d, ratio(&pixel_ratio)?, opts)
}

/// JS `multipliersSvg(data, width, height, opts?)`: [`orbit::multipliers_svg_js`].
#[wasm_bindgen(js_name = multipliersSvg)]
pub fn multipliers_svg(
    data_: JsValue,
    width: JsValue,
    height: JsValue,
    opts: JsValue,
) -> Result<String, WasmError> {
    let d = data(&data_, "data", CONTINUED)?;
    let (w, h) = size(&width, &height)?;
    orbit::multipliers_svg_js(d, w, h, opts)
}

/// JS `drawBasins(canvas, data, pixelRatio?, opts?)`: [`orbit::draw_basins_js`].
#[wasm_bindgen(js_name = drawBasins)]
pub fn draw_basins(
    canvas_: JsValue,
    data_: JsValue,
    pixel_ratio: JsValue,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    super::draw::needs_document("drawBasins")?;
    let c = canvas(&canvas_, "canvas")?;
    let d = data(&data_, "data", BASINS)?;
    orbit::draw_basins_js(c, d, ratio(&pixel_ratio)?, opts)
}

/// JS `basinsSvg(data, width, height, opts?)`: [`orbit::basins_svg_js`].
#[wasm_bindgen(js_name = basinsSvg)]
pub fn basins_svg(
    data_: JsValue,
    width: JsValue,
    height: JsValue,
    opts: JsValue,
) -> Result<String, WasmError> {
    let d = data(&data_, "data", BASINS)?;
    let (w, h) = size(&width, &height)?;
    orbit::basins_svg_js(d, w, h, opts)
}

// ------------------------------------------------------------------ auralisation

const AUDIO: &str = "audio JSON text";

/// JS `renderAudio(json)`: [`audio::render_audio`], the samples as a `Float32Array` with the
/// sound's summary.
#[wasm_bindgen(js_name = renderAudio)]
pub fn render_audio(json: JsValue) -> Result<JsValue, WasmError> {
    audio::render_audio(&text(&json, "json", AUDIO)?)
}

/// JS `audioWav(json)`: [`audio::audio_wav`], the WAV file's bytes.
#[wasm_bindgen(js_name = audioWav)]
pub fn audio_wav(json: JsValue) -> Result<js_sys::Uint8Array, WasmError> {
    audio::audio_wav(&text(&json, "json", AUDIO)?)
}

// ------------------------------------------------------------------ measured traces

/// JS `harmonicsFromTrace(csvText, options)`: [`trace::harmonics_from_trace`]; `options` is
/// `{ period } | { rpm, strokes? }` with `threshold?`, `minAmplitude?`, `maxOrder?`.
#[wasm_bindgen(js_name = harmonicsFromTrace)]
pub fn harmonics_from_trace(csv_text: JsValue, options_: JsValue) -> Result<JsValue, WasmError> {
    let csv = text(&csv_text, "csvText", "trace CSV text")?;
    let o = options(&options_, "options", &trace::OPTION_NAMES)?;
    let settings = crate::doc::trace::TraceSettings {
        period: o[0],
        rpm: o[1],
        strokes: o[2],
        threshold: o[3],
        min_amplitude: o[4],
        max_order: o[5],
    };
    trace::harmonics_from_trace(&csv, &settings)
}

const TRACE: &str = "the result of harmonicsFromTrace";

/// JS `drawTrace(canvas, trace, pixelRatio?, opts?)`: [`trace::draw_trace_js`].
#[wasm_bindgen(js_name = drawTrace)]
pub fn draw_trace(
    canvas_: JsValue,
    trace_: JsValue,
    pixel_ratio: JsValue,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    super::draw::needs_document("drawTrace")?;
    let c = canvas(&canvas_, "canvas")?;
    let d = data(&trace_, "trace", TRACE)?;
    trace::draw_trace_js(c, d, ratio(&pixel_ratio)?, opts)
}

/// JS `traceSvg(trace, width, height, opts?)`: [`trace::trace_svg_js`].
#[wasm_bindgen(js_name = traceSvg)]
pub fn trace_svg(
    trace_: JsValue,
    width: JsValue,
    height: JsValue,
    opts: JsValue,
) -> Result<String, WasmError> {
    let d = data(&trace_, "trace", TRACE)?;
    let (w, h) = size(&width, &height)?;
    trace::trace_svg_js(d, w, h, opts)
}

// ------------------------------------------------------------------ run-up charts

const RUNUP: &str = "a run-up result ({ points, speed? })";
const CAMPBELL: &str = "a run-up result's campbell object";

/// JS `drawRunup(canvas, data, metric, pixelRatio?, opts?)`: [`super::runup_charts::draw_runup_js`].
#[wasm_bindgen(js_name = drawRunup)]
pub fn draw_runup(
    canvas_: JsValue,
    data_: JsValue,
    metric: JsValue,
    pixel_ratio: JsValue,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    super::draw::needs_document("drawRunup")?;
    let c = canvas(&canvas_, "canvas")?;
    let d = data(&data_, "data", RUNUP)?;
    let m = name(&metric, "metric")?;
    super::runup_charts::draw_runup_js(c, d, &m, ratio(&pixel_ratio)?, opts)
}

/// JS `runupSvg(data, metric, width, height, opts?)`: [`super::runup_charts::runup_svg_js`].
#[wasm_bindgen(js_name = runupSvg)]
pub fn runup_svg(
    data_: JsValue,
    metric: JsValue,
    width: JsValue,
    height: JsValue,
    opts: JsValue,
) -> Result<String, WasmError> {
    let d = data(&data_, "data", RUNUP)?;
    let m = name(&metric, "metric")?;
    let (w, h) = size(&width, &height)?;
    super::runup_charts::runup_svg_js(d, &m, w, h, opts)
}

/// JS `drawCampbell(canvas, data, scale, pixelRatio?, opts?)`: [`super::runup_charts::draw_campbell_js`].
#[wasm_bindgen(js_name = drawCampbell)]
pub fn draw_campbell(
    canvas_: JsValue,
    data_: JsValue,
    scale: JsValue,
    pixel_ratio: JsValue,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    super::draw::needs_document("drawCampbell")?;
    let c = canvas(&canvas_, "canvas")?;
    let d = data(&data_, "data", CAMPBELL)?;
    let s = name(&scale, "scale")?;
    super::runup_charts::draw_campbell_js(c, d, &s, ratio(&pixel_ratio)?, opts)
}

/// JS `campbellSvg(data, scale, width, height, opts?)`: [`super::runup_charts::campbell_svg_js`].
#[wasm_bindgen(js_name = campbellSvg)]
pub fn campbell_svg(
    data_: JsValue,
    scale: JsValue,
    width: JsValue,
    height: JsValue,
    opts: JsValue,
) -> Result<String, WasmError> {
    let d = data(&data_, "data", CAMPBELL)?;
    let s = name(&scale, "scale")?;
    let (w, h) = size(&width, &height)?;
    super::runup_charts::campbell_svg_js(d, &s, w, h, opts)
}
