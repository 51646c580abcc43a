//! The nonlinear-analysis exports: spectrum, phase/Poincaré/impact maps and motion type of a
//! scenario; bifurcation sweeps and regime maps split into pieces a page worker computes
//! (`sweepPoints`, `mapCells`) or run whole with progress (`sweepContinuation`); the sweep
//! presets; and the charts (phase map, Poincaré map, spectrum, bifurcation diagram, regime map).
//!
//! Errors follow the module convention: the message begins with the document path of the field
//! (`steps must be a whole number from 1 to 10000 (got 20000)`, `pair.backlash …`), or with the
//! argument's name (`signal`, `start`, `count`, `samplesPerPeriod`).

use super::args::{chart_opts, ChartOpts, COMMON_OPTS, COMPARE_OPTS};
use super::batch::{f64s, index32, set as set_js, u32s, u8s, MotionColumns};
use super::draw::{self, named, named_b, on_canvas, to_svg, Chart};
use super::series::read_floats;
use super::{parse_scenario, run, to_js, ThrownSlot, WasmError};
use crate::analysis::maps::{maps as run_maps, Maps};
use crate::analysis::motion::MotionType;
use crate::analysis::spectrum::{
    spectrum_windowed as run_spectrum, Peak, Signal, Spectrum, Window,
};
use crate::analysis::sweep::MAX_CELLS;
use crate::analysis::sweep::{
    continuation_point, map_cell, sweep_point, threshold_ratio, Direction, MapFile, RegimeMap,
    Start, Sweep, SweepFile, SweepPoint, SWEEP_PRESETS,
};
use crate::chart::bifurcation::{
    draw_bifurcation_with, BifurcationBranch, BifurcationPoint, PointMotion,
};
use crate::chart::overlay::Continued;
use crate::chart::phase::{draw_phase_map_with, draw_poincare_map_with};
use crate::chart::regime::draw_regime_map_with;
use crate::chart::regime::{CellMotion, RegimeCell};
use crate::chart::spectrum::{draw_spectrum_with, AmplitudeScale};
use crate::chart::PixelHash;
use crate::chart::{
    axis_display, BifurcationData, ChartError, ChartOptions, Colouring, Metric, PhaseCoords,
    PlotFrame, Quantity, RegimeData, TimeResponse,
};
use crate::doc::parse_file;
use crate::error::{Allowed, Error, ParamError};
use crate::model::Scenario;
use crate::solver::Simulation;
use js_sys::{Float64Array, Object, Reflect};
use plotters::prelude::DrawingBackend;
use serde::{Deserialize, Serialize};
use std::collections::HashSet;
use wasm_bindgen::prelude::*;

/// Largest number of sweep values or map cells one `sweepPoints` / `mapCells` call computes.
const MAX_CHUNK: u32 = 10_000;
/// Largest phase-map density, samples per period.
const MAX_MAP_SAMPLES: u32 = 10_000;
/// Largest number of phase-map samples in all.
const MAX_MAP_TOTAL: u64 = 2_000_000;
use crate::analysis::spectrum::{
    MAX_SAMPLES as MAX_SPECTRUM_SAMPLES, MAX_SAMPLES_PER_PERIOD as MAX_SPECTRUM_SAMPLES_PER_PERIOD,
    MIN_SAMPLES_PER_PERIOD as MIN_SPECTRUM_SAMPLES_PER_PERIOD,
};
use crate::chart::time_response::{MAX_SAMPLES_PER_PERIOD as MAX_SERIES_SPP, MAX_TOTAL_SAMPLES};

/// Checks the time-response sampling of `analyseScenario` before the run: `samplesPerPeriod`
/// from 2 to 100 000, and `periods` (already clamped to the recorded periods) × it at most
/// 2 000 000; the error names the argument.
fn check_series_samples(periods: u32, samples_per_period: u32) -> Result<(), WasmError> {
    if !(2..=MAX_SERIES_SPP).contains(&samples_per_period) {
        return Err(arg_error(
            "samplesPerPeriod",
            f64::from(samples_per_period),
            Allowed::whole(2.0, f64::from(MAX_SERIES_SPP)),
        ));
    }
    if u64::from(periods) * u64::from(samples_per_period) > MAX_TOTAL_SAMPLES {
        let max = MAX_TOTAL_SAMPLES / u64::from(samples_per_period);
        return Err(arg_error(
            "periods",
            f64::from(periods),
            Allowed::words(format!(
                "at most {max} periods drawn at {samples_per_period} samples per period \
                 ({MAX_TOTAL_SAMPLES} samples in all)"
            ))
            .with_lower(1.0, true, "")
            .with_upper(max as f64, true, "")
            .whole_number(),
        ));
    }
    Ok(())
}

fn set(obj: &Object, key: &str, value: &JsValue) -> Result<(), WasmError> {
    Reflect::set(obj, &JsValue::from_str(key), value)
        .map(|_| ())
        .map_err(|_| WasmError::other(format!("cannot set `{key}` on the result object")))
}

fn floats(v: &[f64]) -> JsValue {
    Float64Array::from(v).into()
}

fn arg_error(field: &str, value: f64, allowed: Allowed) -> WasmError {
    ParamError::OutOfRange {
        field: field.into(),
        value,
        allowed,
    }
    .into()
}

fn parse_signal(signal: &str) -> Result<Signal, WasmError> {
    match signal {
        "displacement" => Ok(Signal::Displacement),
        "velocity" => Ok(Signal::Velocity),
        other => Err(WasmError::other(format!(
            "signal must be `displacement` or `velocity` (got `{other}`)"
        ))),
    }
}

fn simulate_dense(
    s: &Scenario,
    progress: &mut dyn FnMut(u64, u64) -> bool,
) -> Result<Simulation, Error> {
    run(s, true, progress)
}

// ------------------------------------------------------------------ spectrum, maps, motion

fn spectrum_object(spec: &Spectrum) -> Result<JsValue, WasmError> {
    let obj = Object::new();
    set(&obj, "frequencyHz", &floats(&spec.frequency_hz))?;
    set(&obj, "amplitude", &floats(&spec.amplitude))?;
    set(&obj, "peaks", &to_js(&spec.peaks)?)?;
    set(&obj, "resolutionHz", &JsValue::from_f64(spec.resolution_hz))?;
    set(&obj, "periods", &JsValue::from_f64(f64::from(spec.periods)))?;
    set(
        &obj,
        "samplesPerPeriod",
        &JsValue::from_f64(f64::from(spec.samples_per_period)),
    )?;
    let (signal, unit) = match spec.signal {
        Signal::Displacement => ("displacement", "m"),
        Signal::Velocity => ("velocity", "m/s"),
    };
    set(&obj, "signal", &JsValue::from_str(signal))?;
    set(&obj, "unit", &JsValue::from_str(unit))?;
    set(&obj, "window", &JsValue::from_str(spec.window.name()))?;
    let normalisation = match spec.window {
        Window::Rectangular => crate::chart::spectrum::NORMALISATION,
        w => w.normalisation(),
    };
    set(&obj, "normalisation", &JsValue::from_str(normalisation))?;
    Ok(obj.into())
}

fn spectrum_from(obj: &JsValue) -> Result<Spectrum, ChartError> {
    let get = |k: &str| Reflect::get(obj, &JsValue::from_str(k)).ok();
    let num = |k: &str| get(k).and_then(|v| v.as_f64());
    // A count read back (absent: `default`): a whole number that fits a u32, not a saturating cast.
    let count = |k: &str, default: f64| {
        let v = num(k).unwrap_or(default);
        if v.fract() == 0.0 && (0.0..=f64::from(u32::MAX)).contains(&v) {
            Ok(v as u32)
        } else {
            Err(ChartError::Data(format!(
                "spectrum.{k} must be a whole number (as spectrum() returns it; got {v})"
            )))
        }
    };
    let signal = match get("signal").and_then(|v| v.as_string()).as_deref() {
        Some("displacement") => Signal::Displacement,
        Some("velocity") => Signal::Velocity,
        _ => return Err(ChartError::Data(
            "spectrum.signal must be `displacement` or `velocity` (pass what spectrum() returned)"
                .into(),
        )),
    };
    // Absent (a spectrum from before windows existed): rectangular.
    let window = match get("window").and_then(|v| v.as_string()) {
        None => Window::Rectangular,
        Some(w) => Window::from_name(&w, "spectrum.window")
            .map_err(|e| ChartError::Data(format!("{e} (pass what spectrum() returned)")))?,
    };
    let peaks: Vec<Peak> = match get("peaks") {
        Some(p) if js_sys::Array::is_array(&p) => js_sys::Array::from(&p)
            .iter()
            .filter_map(|p| {
                let f = Reflect::get(&p, &JsValue::from_str("frequency_hz"))
                    .ok()?
                    .as_f64()?;
                let a = Reflect::get(&p, &JsValue::from_str("amplitude"))
                    .ok()?
                    .as_f64()?;
                Some(Peak {
                    frequency_hz: f,
                    amplitude: a,
                })
            })
            .collect(),
        _ => vec![],
    };
    Ok(Spectrum {
        frequency_hz: read_floats(obj, "spectrum", "frequencyHz")?,
        amplitude: read_floats(obj, "spectrum", "amplitude")?,
        peaks,
        resolution_hz: num("resolutionHz").unwrap_or(f64::NAN),
        periods: count("periods", 1.0)?,
        samples_per_period: count("samplesPerPeriod", 0.0)?,
        signal,
        window,
    })
}

fn spectrum_of(
    sim: &Simulation,
    signal: Signal,
    periods: Option<u32>,
    (samples_per_period, peaks): (u32, u32),
    window: Window,
) -> Result<JsValue, WasmError> {
    let spec = run_spectrum(
        sim,
        signal,
        periods,
        samples_per_period,
        peaks as usize,
        window,
    )?;
    spectrum_object(&spec)
}

/// The amplitude spectrum of a scenario's recorded motion: `signal` `"displacement"` (m) or
/// `"velocity"` (m/s), over the first `periods` recorded periods (`null`: the largest multiple
/// of the motion's period within them, all of them when not periodic), sampled at
/// `samplesPerPeriod` points per period, tapered by `window` (rectangular: none), listing the
/// `peaks` largest lines. Returns `{ frequencyHz, amplitude (Float64Array), peaks:
/// [{ frequency_hz, amplitude }], resolutionHz, periods, samplesPerPeriod, signal, unit, window,
/// normalisation }`; normalisation: single-sided amplitude `2|X_k|/N` (windowed: `2|X_k|/Σw`),
/// mean removed, a sine of amplitude a (on a bin) shows a line of height a. No window:
/// [`spectrum_windowed`] takes one.
pub fn spectrum(
    json: &str,
    signal: &str,
    periods: Option<u32>,
    samples_per_period: u32,
    peaks: u32,
) -> Result<JsValue, WasmError> {
    spectrum_windowed(
        json,
        signal,
        periods,
        samples_per_period,
        peaks,
        Window::Rectangular,
    )
}

/// [`spectrum`] with the samples tapered by `window` (JS `spectrum(…, window)`).
pub fn spectrum_windowed(
    json: &str,
    signal: &str,
    periods: Option<u32>,
    samples_per_period: u32,
    peaks: u32,
    window: Window,
) -> Result<JsValue, WasmError> {
    let signal = parse_signal(signal)?;
    let s = parse_scenario(json)?;
    let sim = simulate_dense(&s, &mut |_, _| true)?;
    spectrum_of(&sim, signal, periods, (samples_per_period, peaks), window)
}

/// Checks a phase-map density `samples_per_period` (argument `arg`) against the run: 2 to
/// [`MAX_MAP_SAMPLES`] per period and [`MAX_MAP_TOTAL`] over the recorded periods. When even the
/// density is within its range but the recorded periods are too many for it, the error names
/// `run.record_periods` (the field the user sets) with the largest count that fits.
fn check_map_samples(s: &Scenario, samples_per_period: u32, arg: &str) -> Result<(), WasmError> {
    if !(2..=MAX_MAP_SAMPLES).contains(&samples_per_period) {
        return Err(arg_error(
            arg,
            f64::from(samples_per_period),
            Allowed::whole(2.0, f64::from(MAX_MAP_SAMPLES)),
        ));
    }
    let total = u64::from(samples_per_period) * u64::from(s.run.record_periods);
    if total > MAX_MAP_TOTAL {
        let max = MAX_MAP_TOTAL / u64::from(samples_per_period);
        return Err(record_periods_error(
            s,
            max,
            format!(
                "the phase map samples {samples_per_period} points per period, at most \
                 {MAX_MAP_TOTAL} in all"
            ),
        ));
    }
    Ok(())
}

/// `run.record_periods` is more than `max` for a derived sampling (`why`).
fn record_periods_error(s: &Scenario, max: u64, why: String) -> WasmError {
    arg_error(
        "run.record_periods",
        f64::from(s.run.record_periods),
        Allowed::words(format!("at most {max} here: {why}"))
            .with_lower(1.0, true, "")
            .with_upper(max as f64, true, "")
            .whole_number(),
    )
}

/// Checks that the spectra of `analyseScenario` fit: at most [`MAX_SPECTRUM_SAMPLES`] samples
/// over the recorded periods (the spectrum takes at most all of them).
fn check_spectrum_samples(s: &Scenario, samples_per_period: u32) -> Result<(), WasmError> {
    if !(MIN_SPECTRUM_SAMPLES_PER_PERIOD..=MAX_SPECTRUM_SAMPLES_PER_PERIOD)
        .contains(&samples_per_period)
    {
        return Err(arg_error(
            "spectrumSamplesPerPeriod",
            f64::from(samples_per_period),
            Allowed::whole(
                f64::from(MIN_SPECTRUM_SAMPLES_PER_PERIOD),
                f64::from(MAX_SPECTRUM_SAMPLES_PER_PERIOD),
            ),
        ));
    }
    if u64::from(samples_per_period) * u64::from(s.run.record_periods) > MAX_SPECTRUM_SAMPLES {
        let max = MAX_SPECTRUM_SAMPLES / u64::from(samples_per_period);
        return Err(record_periods_error(
            s,
            max,
            format!(
                "the spectrum samples {samples_per_period} points per period, at most \
                 {MAX_SPECTRUM_SAMPLES} in all"
            ),
        ));
    }
    Ok(())
}

fn maps_object(s: &Scenario, m: &Maps) -> Result<JsValue, WasmError> {
    let obj = Object::new();
    for (k, v) in [
        ("phaseZ", &m.phase_z),
        ("phaseZDot", &m.phase_z_dot),
        ("phaseX", &m.phase_x),
        ("phaseXDot", &m.phase_x_dot),
        ("poincareZ", &m.poincare_z),
        ("poincareZDot", &m.poincare_z_dot),
        ("poincareX", &m.poincare_x),
        ("poincareXDot", &m.poincare_x_dot),
        ("impactPhase", &m.impact_phase),
        ("impactRelativeSpeed", &m.impact_relative_speed),
        ("impactIntensity", &m.impact_intensity),
    ] {
        set(&obj, k, &floats(v))?;
    }
    let flank: Vec<f64> = m.impact_flank.iter().map(|&f| f64::from(f)).collect();
    set(&obj, "impactFlank", &floats(&flank))?;
    set(&obj, "backlash", &JsValue::from_f64(s.pair.backlash))?;
    set(&obj, "period", &JsValue::from_f64(s.excitation.period))?;
    Ok(obj.into())
}

fn maps_from(obj: &JsValue) -> Result<(Maps, f64, f64), ChartError> {
    if !obj.is_object() {
        return Err(ChartError::Data(
            "the maps must be the object maps() returned".into(),
        ));
    }
    let num = |k: &str| {
        Reflect::get(obj, &JsValue::from_str(k))
            .ok()
            .and_then(|v| v.as_f64())
            .ok_or_else(|| {
                ChartError::Data(format!("maps.{k} must be a number (as maps() returns)"))
            })
    };
    let flank = read_floats(obj, "maps", "impactFlank")?
        .into_iter()
        .map(|f| if f == 1.0 { 1 } else { 0 })
        .collect();
    let m = Maps {
        phase_z: read_floats(obj, "maps", "phaseZ")?,
        phase_z_dot: read_floats(obj, "maps", "phaseZDot")?,
        phase_x: read_floats(obj, "maps", "phaseX")?,
        phase_x_dot: read_floats(obj, "maps", "phaseXDot")?,
        poincare_z: read_floats(obj, "maps", "poincareZ")?,
        poincare_z_dot: read_floats(obj, "maps", "poincareZDot")?,
        poincare_x: read_floats(obj, "maps", "poincareX")?,
        poincare_x_dot: read_floats(obj, "maps", "poincareXDot")?,
        impact_phase: read_floats(obj, "maps", "impactPhase")?,
        impact_relative_speed: read_floats(obj, "maps", "impactRelativeSpeed")?,
        impact_intensity: read_floats(obj, "maps", "impactIntensity")?,
        impact_flank: flank,
    };
    Ok((m, num("backlash")?, num("period")?))
}

/// The phase map, Poincaré section and impact map of a scenario's recorded window, all SI
/// `Float64Array`s: `phaseZ` (m), `phaseZDot` (m/s), `phaseX`, `phaseXDot` at
/// `samplesPerPeriod` uniform samples per recorded period; `poincareZ`, `poincareZDot`,
/// `poincareX`, `poincareXDot` at t = kT; `impactPhase` (t mod T, s), `impactRelativeSpeed`
/// (ẋ⁻ − ẏ, m/s), `impactIntensity` (N·s), `impactFlank` (0/1); plus `backlash` (m) and `period`
/// (s).
pub fn maps(json: &str, samples_per_period: u32) -> Result<JsValue, WasmError> {
    let s = parse_scenario(json)?;
    check_map_samples(&s, samples_per_period, "samplesPerPeriod")?;
    let sim = simulate_dense(&s, &mut |_, _| true)?;
    maps_object(&s, &run_maps(&sim, samples_per_period as usize))
}

/// The motion type of a scenario: `{ class, impacts_per_period, impacts_per_period_by_flank,
/// period, sticks, lyapunov_per_period, lyapunov_per_second, max_abs_intensity }`; `class` is
/// `no_impact`, `periodic_sticking`, `periodic`, `chaotic` or `aperiodic`; `period` is `null`
/// when not periodic; the Lyapunov exponents (nepers per period and per second) are `null` for a
/// superstable (sticking) orbit, whose exponent is −∞.
pub fn motion_type(json: &str) -> Result<JsValue, WasmError> {
    let s = parse_scenario(json)?;
    let sim = run(&s, false, &mut |_, _| true)?;
    to_js(&MotionType::of(&sim))
}

/// Everything the single-pair panel shows from one run: `{ series, motion, metrics, maps,
/// spectra: { displacement, velocity } }` — `series` as `simulateSeries(json, periods,
/// samplesPerPeriod)`, `motion` as `motionType`, `metrics` as `simulate`'s, `maps` as `maps(json, mapSamplesPerPeriod)`, the spectra as
/// `spectrum(json, signal, null, spectrumSamplesPerPeriod, 8, spectrumWindow)`: over the largest multiple of the
/// motion's period n within the recorded periods (all of them when not periodic), so subharmonic
/// lines do not smear. `onProgress(done, total)` as for `simulateWithProgress`. The samplings
/// are checked before the run; where the recorded periods are too many for the map's or the
/// spectra's total (at most 10 000 periods at 200 map samples per period), the error names
/// `run.record_periods` with the largest count that fits.
pub fn analyse_scenario(
    json: &str,
    periods: u32,
    samples_per_period: u32,
    map_samples_per_period: u32,
    spectrum_samples_per_period: u32,
    on_progress: &js_sys::Function,
    spectrum_window: Window,
) -> Result<JsValue, WasmError> {
    let s = parse_scenario(json)?;
    if periods == 0 {
        return Err(ChartError::Periods {
            periods,
            max: s.run.record_periods,
        }
        .into());
    }
    check_series_samples(periods.min(s.run.record_periods), samples_per_period)?;
    check_map_samples(&s, map_samples_per_period, "mapSamplesPerPeriod")?;
    check_spectrum_samples(&s, spectrum_samples_per_period)?;
    let (mut progress, thrown) = super::js_progress(on_progress);
    let sim = simulate_dense(&s, &mut progress).map_err(|e| thrown.error(e))?;
    let data = TimeResponse::from_simulation(&s, &sim, periods, samples_per_period)?;
    let series = super::series::to_object(&s, &sim, &data, periods.min(s.run.record_periods))?;
    let motion = MotionType::of(&sim);
    let obj = Object::new();
    set(&obj, "series", &series)?;
    set(&obj, "motion", &to_js(&motion)?)?;
    let metrics = crate::analysis::metrics::Metrics::of(&sim, &s);
    set(&obj, "metrics", &to_js(&metrics)?)?;
    set(
        &obj,
        "maps",
        &maps_object(&s, &run_maps(&sim, map_samples_per_period as usize))?,
    )?;
    let spectra = Object::new();
    for (k, sig) in [
        ("displacement", Signal::Displacement),
        ("velocity", Signal::Velocity),
    ] {
        set(
            &spectra,
            k,
            &spectrum_of(
                &sim,
                sig,
                None,
                (spectrum_samples_per_period, 8),
                spectrum_window,
            )?,
        )?;
    }
    set(&obj, "spectra", &spectra.into())?;
    Ok(obj.into())
}

// ------------------------------------------------------------------ sweeps and maps

fn parse_sweep(json: &str) -> Result<Sweep, Error> {
    let f: SweepFile = parse_file(json)?;
    Ok(f.validate()?)
}

fn parse_map(json: &str) -> Result<RegimeMap, Error> {
    let f: MapFile = parse_file(json)?;
    Ok(f.validate()?)
}

#[derive(Serialize)]
struct AxisView {
    parameter: String,
    unit: &'static str,
    display: crate::chart::AxisDisplay,
    values: Vec<f64>,
    from: f64,
    to: f64,
}

fn axis_view(p: crate::analysis::sweep::Parameter, values: &[f64]) -> AxisView {
    AxisView {
        parameter: p.path(),
        unit: p.unit(),
        display: axis_display(&p.path()),
        values: values.to_vec(),
        from: values.first().copied().unwrap_or(f64::NAN),
        to: values.last().copied().unwrap_or(f64::NAN),
    }
}

#[derive(Serialize)]
struct SweepView {
    #[serde(flatten)]
    axis: AxisView,
    start: Start,
    direction: Direction,
    notes: Option<String>,
    base: crate::doc::scenario::ScenarioFile,
    base_value: f64,
}

/// Validates a sweep document (`{ scenario: object | preset name, parameter, from, to, steps,
/// start: "cold" | "continuation", direction: "forward" | "backward" | "both", run? }`, SI):
/// `{ parameter (path), unit (SI), display: { label, unit, scale }, values (SI, forward order),
/// from, to, start, direction, notes, base (the normalised scenario), base_value }`.
pub fn validate_sweep(json: &str) -> Result<JsValue, WasmError> {
    let sw = parse_sweep(json)?;
    to_js(&SweepView {
        axis: axis_view(sw.parameter, &sw.values),
        start: sw.start,
        direction: sw.direction,
        notes: sw.notes.clone(),
        base: sw.base.to_file(),
        base_value: sw.parameter.get(&sw.base),
    })
}

/// The names of the sweep presets (`sweep-backlash`, `sweep-mass`, `sweep-amplitude`).
#[wasm_bindgen(js_name = sweepPresetNames)]
pub fn sweep_preset_names() -> Vec<String> {
    SWEEP_PRESETS
        .iter()
        .map(|(n, _)| (*n).to_string())
        .collect()
}

/// The sweep preset's document (JSON text, SI, with its `notes`: what it reproduces of the paper
/// and what not).
pub fn sweep_preset(name: &str) -> Result<String, WasmError> {
    SWEEP_PRESETS
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| (*t).to_string())
        .ok_or_else(|| {
            let known: Vec<&str> = SWEEP_PRESETS.iter().map(|(n, _)| *n).collect();
            WasmError::other(format!(
                "unknown sweep preset `{name}`; known sweep presets: {}",
                known.join(", ")
            ))
        })
}

#[derive(Serialize)]
struct IndexedPoint<'a> {
    index: usize,
    #[serde(flatten)]
    point: &'a SweepPoint,
}

fn check_chunk(start: u32, count: u32, len: usize) -> Result<std::ops::Range<usize>, WasmError> {
    if start as usize >= len {
        let last = len.saturating_sub(1);
        return Err(arg_error(
            "start",
            f64::from(start),
            Allowed::words(format!("an index from 0 to {last}"))
                .with_lower(0.0, true, "")
                .with_upper(last as f64, true, "")
                .whole_number(),
        ));
    }
    if count == 0 || count > MAX_CHUNK {
        return Err(arg_error(
            "count",
            f64::from(count),
            Allowed::whole(1.0, f64::from(MAX_CHUNK)),
        ));
    }
    Ok(start as usize..(start as usize + count as usize).min(len))
}

/// The cold-start points of a sweep for the value indices `start .. start + count` (clipped to
/// the sweep; forward order, whatever the document's `start` and `direction`): what one page
/// worker computes. Returns the points as columns (docs/web.md, "Typed batch results"):
/// `{ start, count, index (Uint32Array), value (Float64Array, SI), impact_offsets (Uint32Array,
/// count + 1: point k's impacts are `impact_offsets[k] .. impact_offsets[k + 1]`), intensity
/// (Float64Array, N·s), x (Float64Array, m), flank (Uint8Array, 0/1), motion (motion columns) }`;
/// `www/lib/batch.js` decodes them into the points `sweepContinuation` gives. The points equal
/// those of the whole sweep however the indices are split.
pub fn sweep_points(json: &str, start: u32, count: u32) -> Result<JsValue, WasmError> {
    let sw = parse_sweep(json)?;
    let range = check_chunk(start, count, sw.values.len())?;
    let (mut index, mut value, mut offsets) = (Vec::new(), Vec::new(), vec![0u32]);
    let (mut intensity, mut x, mut flank) = (Vec::new(), Vec::new(), Vec::new());
    let mut motion = MotionColumns::default();
    for i in range.clone() {
        let p = sweep_point(&sw, i)?;
        index.push(index32(i));
        value.push(p.value);
        intensity.extend_from_slice(&p.intensity);
        x.extend_from_slice(&p.x);
        flank.extend_from_slice(&p.flank);
        offsets.push(index32(intensity.len()));
        motion.push(&p.motion);
    }
    let o = Object::new();
    set_js(&o, "start", &JsValue::from(start));
    set_js(&o, "count", &JsValue::from(index32(range.len())));
    set_js(&o, "index", &u32s(&index));
    set_js(&o, "value", &f64s(&value));
    set_js(&o, "impact_offsets", &u32s(&offsets));
    set_js(&o, "intensity", &f64s(&intensity));
    set_js(&o, "x", &f64s(&x));
    set_js(&o, "flank", &u8s(&flank));
    set_js(&o, "motion", &motion.to_object());
    Ok(o.into())
}

/// A continuation sweep, each value started from the previous value's final state, run in turn
/// for the document's direction(s): `{ parameter, unit, start, branches: [{ direction, points }] }`
/// (points as `sweepPoints`, `index` into the forward values). `onProgress(done, total, point,
/// direction)` after every value, with the point just computed; returning `false` (or throwing)
/// cancels.
pub fn sweep_continuation(
    json: &str,
    on_progress: &js_sys::Function,
) -> Result<JsValue, WasmError> {
    let sw = parse_sweep(json)?;
    let n = sw.values.len();
    let mut dirs = Vec::new();
    if sw.direction != Direction::Backward {
        dirs.push(Direction::Forward);
    }
    if sw.direction != Direction::Forward {
        dirs.push(Direction::Backward);
    }
    let total = n * dirs.len();
    let thrown = ThrownSlot::default();
    let mut done = 0;
    let mut branches = Vec::new();
    #[derive(Serialize)]
    struct BranchView<'a> {
        direction: Direction,
        points: Vec<IndexedPoint<'a>>,
    }
    let mut computed: Vec<(Direction, Vec<(usize, SweepPoint)>)> = Vec::new();
    for dir in dirs {
        let order: Vec<usize> = if dir == Direction::Forward {
            (0..n).collect()
        } else {
            (0..n).rev().collect()
        };
        let mut state = None;
        let mut points = Vec::with_capacity(n);
        for i in order {
            let (p, next) = continuation_point(&sw, sw.values[i], state)?;
            state = next;
            done += 1;
            let view = to_js(&IndexedPoint {
                index: i,
                point: &p,
            })?;
            let dir_name = JsValue::from_str(if dir == Direction::Forward {
                "forward"
            } else {
                "backward"
            });
            let args = js_sys::Array::of4(
                &JsValue::from_f64(done as f64),
                &JsValue::from_f64(total as f64),
                &view,
                &dir_name,
            );
            let go = match on_progress.apply(&JsValue::NULL, &args) {
                Ok(v) => v.as_bool() != Some(false),
                Err(ex) => {
                    thrown.set(&ex);
                    false
                }
            };
            points.push((i, p));
            if !go {
                let e = Error::Solver(crate::error::SolverError::Cancelled { t: 0.0 });
                return Err(thrown.error(e));
            }
        }
        computed.push((dir, points));
    }
    for (dir, points) in &computed {
        branches.push(BranchView {
            direction: *dir,
            points: points
                .iter()
                .map(|(index, point)| IndexedPoint {
                    index: *index,
                    point,
                })
                .collect(),
        });
    }
    #[derive(Serialize)]
    struct ResultView<'a> {
        parameter: String,
        unit: &'static str,
        start: Start,
        branches: Vec<BranchView<'a>>,
    }
    to_js(&ResultView {
        parameter: sw.parameter.path(),
        unit: sw.parameter.unit(),
        start: sw.start,
        branches,
    })
}

#[derive(Serialize)]
struct MapView {
    x: AxisView,
    y: AxisView,
    cells: usize,
    base: crate::doc::scenario::ScenarioFile,
}

/// Validates a regime-map document (`{ scenario, x: { parameter, from, to, steps }, y: {…}, run? }`,
/// SI): `{ x, y (each { parameter, unit, display, values, from, to }), cells (count), base }`.
/// Cells are row-major, y outer: cell k is at `x.values[k % nx]`, `y.values[floor(k / nx)]`.
pub fn validate_map(json: &str) -> Result<JsValue, WasmError> {
    let m = parse_map(json)?;
    to_js(&MapView {
        x: axis_view(m.parameters.0, &m.values.0),
        y: axis_view(m.parameters.1, &m.values.1),
        cells: m.values.0.len() * m.values.1.len(),
        base: m.base.to_file(),
    })
}

/// The cells `start .. start + count` (clipped) of a regime map, cold starts, as columns
/// (docs/web.md, "Typed batch results"): `{ start, count, index (Uint32Array), x, y
/// (Float64Array, SI), threshold_ratio (Float64Array), motion (motion columns) }`;
/// `threshold_ratio` is Γ = max(−ÿ)/(F/m), the analytic rattle threshold is Γ = 1.
/// `www/lib/batch.js` decodes them into `[{ index, x, y, motion, threshold_ratio }]`.
pub fn map_cells(json: &str, start: u32, count: u32) -> Result<JsValue, WasmError> {
    let m = parse_map(json)?;
    let range = check_chunk(start, count, m.values.0.len() * m.values.1.len())?;
    let (mut index, mut xs, mut ys, mut ratio) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut motion = MotionColumns::default();
    for i in range.clone() {
        let c = map_cell(&m, i)?;
        index.push(index32(i));
        xs.push(c.x);
        ys.push(c.y);
        ratio.push(c.threshold_ratio);
        motion.push(&c.motion);
    }
    let o = Object::new();
    set_js(&o, "start", &JsValue::from(start));
    set_js(&o, "count", &JsValue::from(index32(range.len())));
    set_js(&o, "index", &u32s(&index));
    set_js(&o, "x", &f64s(&xs));
    set_js(&o, "y", &f64s(&ys));
    set_js(&o, "threshold_ratio", &f64s(&ratio));
    set_js(&o, "motion", &motion.to_object());
    Ok(o.into())
}

/// Γ of a scenario (see `mapCells`).
pub fn threshold_ratio_js(json: &str) -> Result<f64, WasmError> {
    let s = parse_scenario(json)?;
    Ok(threshold_ratio(&s))
}

// ------------------------------------------------------------------ charts

/// The plotters drawing area type of [`Chart::draw`].
type Area<DB> = plotters::prelude::DrawingArea<DB, plotters::coord::Shift>;

/// The phase map of a `maps` object in a plane, with design B and the options.
struct PhaseChart {
    maps: Maps,
    coords: PhaseCoords,
    backlash: f64,
    b: Option<(Maps, f64)>,
    opts: ChartOptions,
}

impl Chart for PhaseChart {
    type Drawn = Vec<PlotFrame>;
    fn draw<DB: DrawingBackend>(&self, area: &Area<DB>) -> Result<Vec<PlotFrame>, ChartError> {
        let b = self.b.as_ref().map(|(m, j)| (m, *j));
        draw_phase_map_with(area, &self.maps, self.coords, self.backlash, b, &self.opts)
    }
}

/// Design B's `maps` object of `opts.b`, read as `maps`: its maps, backlash and period.
fn b_maps(o: &ChartOpts) -> Result<Option<(Maps, f64, f64)>, WasmError> {
    o.b.as_ref()
        .map(|b| maps_from(b).map_err(|e| named_b(e, "maps")))
        .transpose()
}

fn phase_chart(maps: &JsValue, coords: &str, opts: &JsValue) -> Result<PhaseChart, WasmError> {
    let o = chart_opts(opts, &COMPARE_OPTS)?;
    let coords = PhaseCoords::parse(coords)?;
    let (maps, backlash, _) = maps_from(maps).map_err(|e| named(e, "maps"))?;
    let b = b_maps(&o)?.map(|(m, j, _)| (m, j));
    Ok(PhaseChart {
        maps,
        coords,
        backlash,
        b,
        opts: o.chart(),
    })
}

/// Draws the phase map from a `maps` object: `coords` `"gap"` (z, ż) or `"idler"` (x, ẋ), in mm
/// and mm/s, the stroboscopic points on it. `pixelRatio` as for `drawTimeResponse`; `opts` the
/// chart options (`range`, `caption`, `b` another `maps` object, `labels`). Returns one frame
/// (CSS px): x the gap z (mm, 0 at flank 0) or the idler displacement x (mm), y the gap rate ż or
/// the velocity ẋ (mm/s). Main thread only.
pub fn draw_phase_map_js(
    canvas: web_sys::HtmlCanvasElement,
    maps: JsValue,
    coords: &str,
    pixel_ratio: Option<f64>,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    let chart = phase_chart(&maps, coords, &opts)?;
    to_js(&on_canvas("drawPhaseMap", canvas, pixel_ratio, &chart)?)
}

/// The phase map as an SVG document (text) of `width` × `height` px; arguments and errors as
/// `drawPhaseMap`.
pub fn phase_map_svg_js(
    maps: JsValue,
    coords: &str,
    width: u32,
    height: u32,
    opts: JsValue,
) -> Result<String, WasmError> {
    let chart = phase_chart(&maps, coords, &opts)?;
    to_svg("phaseMapSvg", width, height, &chart)
}

/// The Poincaré section and impact map of a `maps` object, with design B and the options.
struct PoincareChart {
    maps: Maps,
    period: f64,
    b: Option<(Maps, f64)>,
    opts: ChartOptions,
}

impl Chart for PoincareChart {
    type Drawn = Vec<PlotFrame>;
    fn draw<DB: DrawingBackend>(&self, area: &Area<DB>) -> Result<Vec<PlotFrame>, ChartError> {
        let b = self.b.as_ref().map(|(m, p)| (m, *p));
        draw_poincare_map_with(area, &self.maps, self.period, b, &self.opts)
    }
}

fn poincare_chart(maps: &JsValue, opts: &JsValue) -> Result<PoincareChart, WasmError> {
    let o = chart_opts(opts, &COMPARE_OPTS)?;
    let (maps, _, period) = maps_from(maps).map_err(|e| named(e, "maps"))?;
    let b = b_maps(&o)?.map(|(m, _, p)| (m, p));
    Ok(PoincareChart {
        maps,
        period,
        b,
        opts: o.chart(),
    })
}

/// Draws the Poincaré section (t = kT) and the impact map side by side from a `maps` object.
/// `pixelRatio` as for `drawTimeResponse`; `opts` as for `drawPhaseMap` (`range` zooms the
/// section). Returns two frames (CSS px): the section (x gap z in mm, y gap rate ż in mm/s), then
/// the impact map (x impact phase t mod T in ms from 0 to T, y approach speed ẋ⁻ − ẏ in mm/s).
pub fn draw_poincare_map_js(
    canvas: web_sys::HtmlCanvasElement,
    maps: JsValue,
    pixel_ratio: Option<f64>,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    let chart = poincare_chart(&maps, &opts)?;
    to_js(&on_canvas("drawPoincareMap", canvas, pixel_ratio, &chart)?)
}

/// The Poincaré map as an SVG document (text) of `width` × `height` px; arguments and errors as
/// `drawPoincareMap`.
pub fn poincare_map_svg_js(
    maps: JsValue,
    width: u32,
    height: u32,
    opts: JsValue,
) -> Result<String, WasmError> {
    let chart = poincare_chart(&maps, &opts)?;
    to_svg("poincareMapSvg", width, height, &chart)
}

/// The amplitude spectrum of a `spectrum` object up to a frequency, with design B and the
/// options.
struct SpectrumChart {
    spectrum: Spectrum,
    max_hz: Option<f64>,
    b: Option<Spectrum>,
    scale: AmplitudeScale,
    opts: ChartOptions,
}

impl Chart for SpectrumChart {
    type Drawn = Vec<PlotFrame>;
    fn draw<DB: DrawingBackend>(&self, area: &Area<DB>) -> Result<Vec<PlotFrame>, ChartError> {
        let (s, b) = (&self.spectrum, self.b.as_ref());
        draw_spectrum_with(area, s, self.max_hz, b, self.scale, &self.opts)
    }
}

/// The keys of the spectrum's `opts`.
const SPECTRUM_OPTS: [&str; 5] = ["range", "caption", "b", "labels", "scale"];

fn spectrum_chart(
    spectrum: &JsValue,
    max_hz: Option<f64>,
    opts: &JsValue,
) -> Result<SpectrumChart, WasmError> {
    let o = chart_opts(opts, &SPECTRUM_OPTS)?;
    let spectrum = spectrum_from(spectrum).map_err(|e| named(e, "spectrum"))?;
    let b = (o.b.as_ref())
        .map(|b| spectrum_from(b).map_err(|e| named_b(e, "spectrum")))
        .transpose()?;
    let scale = o
        .scale
        .as_deref()
        .and_then(AmplitudeScale::from_name)
        .unwrap_or(AmplitudeScale::Linear);
    Ok(SpectrumChart {
        spectrum,
        max_hz,
        b,
        scale,
        opts: o.chart(),
    })
}

/// Draws a `spectrum` object (Hz across; mm or mm/s up; peaks labelled; the normalisation
/// written on the chart) up to `maxHz` (`null`: 16 base frequencies, at most Nyquist).
/// `pixelRatio` as for `drawTimeResponse`; `opts` the chart options (`range`, `caption`, `b`
/// another `spectrum` object, `labels`, `scale` `"linear"`/`"db"`/`"log"`). Returns one frame
/// (CSS px): x frequency in Hz from 0 to the shown maximum, y amplitude in mm or mm/s from 0
/// (linear), in dB re 1 µm or 1 µm/s (`db`), or logarithmic (`log`, `yLog` true).
pub fn draw_spectrum_js(
    canvas: web_sys::HtmlCanvasElement,
    spectrum: JsValue,
    max_hz: Option<f64>,
    pixel_ratio: Option<f64>,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    let chart = spectrum_chart(&spectrum, max_hz, &opts)?;
    to_js(&on_canvas("drawSpectrum", canvas, pixel_ratio, &chart)?)
}

/// The spectrum chart as an SVG document (text) of `width` × `height` px; arguments and errors
/// as `drawSpectrum`.
pub fn spectrum_svg_js(
    spectrum: JsValue,
    max_hz: Option<f64>,
    width: u32,
    height: u32,
    opts: JsValue,
) -> Result<String, WasmError> {
    let chart = spectrum_chart(&spectrum, max_hz, &opts)?;
    to_svg("spectrumSvg", width, height, &chart)
}

/// A bifurcation diagram with its quantity, colouring and options.
struct BifurcationChart {
    data: BifurcationData,
    quantity: Quantity,
    colouring: Colouring,
    opts: ChartOptions,
}

impl Chart for BifurcationChart {
    type Drawn = Vec<PlotFrame>;
    fn draw<DB: DrawingBackend>(&self, area: &Area<DB>) -> Result<Vec<PlotFrame>, ChartError> {
        let (d, q, c) = (&self.data, self.quantity, self.colouring);
        draw_bifurcation_with(area, d, q, c, &self.opts)
    }
}

fn bifurcation_chart(
    data: JsValue,
    quantity: &str,
    colouring: &str,
    opts: &JsValue,
) -> Result<BifurcationChart, WasmError> {
    let o = chart_opts(opts, &COMMON_OPTS)?;
    let quantity = Quantity::parse(quantity)?;
    let colouring = Colouring::parse(colouring)?;
    Ok(BifurcationChart {
        data: bifurcation_data(&data)?,
        quantity,
        colouring,
        opts: o.chart(),
    })
}

/// A branch of `drawBifurcation`'s data as serde reads it: its points as objects, or none when
/// it gives them as typed `columns` (read apart, by [`sweep_columns`]).
#[derive(Deserialize)]
struct BranchIn {
    direction: String,
    #[serde(default)]
    points: Option<Vec<BifurcationPoint>>,
}

/// `drawBifurcation`'s data as serde reads it (the branches' `columns` are not touched).
#[derive(Deserialize)]
struct BifurcationIn {
    parameter: String,
    #[serde(default)]
    from: Option<f64>,
    #[serde(default)]
    to: Option<f64>,
    branches: Vec<BranchIn>,
    #[serde(default)]
    continuation: Option<Continued>,
}

/// The bifurcation data of the `data` argument, each branch's points given as objects
/// (`points`, as `decodeSweepPoints` gives them) or as typed columns (`columns`, the chunks
/// `sweepPoints` returned, drawn in the order given): the same chart either way.
fn bifurcation_data(data: &JsValue) -> Result<BifurcationData, WasmError> {
    let head: BifurcationIn = serde_wasm_bindgen::from_value(data.clone()).map_err(|e| {
        named(
            ChartError::Data(format!(
                "not bifurcation data ({{ parameter, branches: [{{ direction, points or columns }}] }}): {e}"
            )),
            "data",
        )
    })?;
    let js_branches = draw::field(data, "branches", "data")?;
    let mut branches = Vec::with_capacity(head.branches.len());
    for (i, b) in head.branches.into_iter().enumerate() {
        let path = format!("data.branches[{i}]");
        let columns = draw::field(
            &Reflect::get_u32(&js_branches, i as u32).unwrap_or_default(),
            "columns",
            &path,
        )?;
        let points = match (b.points, columns.is_undefined() || columns.is_null()) {
            (Some(p), true) => p,
            (None, false) => sweep_columns(&columns, &format!("{path}.columns"))?,
            (Some(_), false) => {
                return Err(draw::bad_column(&path, "give points or columns, not both"))
            }
            (None, true) => {
                return Err(draw::bad_column(
                    &path,
                    "needs points (objects) or columns (the chunks sweepPoints returned)",
                ))
            }
        };
        branches.push(BifurcationBranch {
            direction: b.direction,
            points,
        });
    }
    Ok(BifurcationData {
        parameter: head.parameter,
        from: head.from,
        to: head.to,
        branches,
        continuation: head.continuation,
    })
}

/// Each distinct (I, X) pair of a value's impacts once (`seen`: a set to reuse), in the order of first appearance. A
/// periodic orbit repeats its impacts bit for bit (a Table 1 sweep of 2000 values × 20 periods
/// records 680 000 impacts, 56 000 distinct), and the chart draws each pixel of a value once,
/// so the picture is the same with a twelfth of the work; the point keeps the count for the
/// legend.
fn distinct_impacts(
    seen: &mut HashSet<(u64, u64), PixelHash>,
    intensity: &[f64],
    x: &[f64],
) -> (Vec<f64>, Vec<f64>) {
    seen.clear();
    let (mut i, mut xs) = (Vec::new(), Vec::new());
    for (&a, &b) in intensity.iter().zip(x) {
        if seen.insert((a.to_bits(), b.to_bits())) {
            i.push(a);
            xs.push(b);
        }
    }
    (i, xs)
}

/// The points of `sweepPoints` chunks (`chunks`, at `path`), entry after entry: each column is
/// copied once, and every offset and class code is checked.
fn sweep_columns(chunks: &JsValue, path: &str) -> Result<Vec<BifurcationPoint>, WasmError> {
    let mut points = Vec::new();
    // One set for every value (cleared, its table kept).
    let mut seen = HashSet::default();
    for (c, chunk) in draw::chunks(chunks, path)?.iter().enumerate() {
        let p = format!("{path}[{c}]");
        let value = draw::column_f64(chunk, "value", &p)?;
        let offsets = draw::column_u32(chunk, "impact_offsets", &p)?;
        let intensity = draw::column_f64(chunk, "intensity", &p)?;
        let x = draw::column_f64(chunk, "x", &p)?;
        let n = value.len();
        draw::check_count(&p, "impact_offsets", offsets.len(), n + 1)?;
        draw::check_count(&p, "x", x.len(), intensity.len())?;
        let motion = draw::field(chunk, "motion", &p)?;
        let classes = draw::column_classes(&motion, &format!("{p}.motion"), n)?;
        for (k, class) in classes.into_iter().enumerate() {
            let (a, b) = (offsets[k] as usize, offsets[k + 1] as usize);
            if a > b || b > intensity.len() {
                return Err(draw::bad_column(
                    &format!("{p}.impact_offsets[{k}]"),
                    format!(
                        "must be non-decreasing and at most {} (the impacts held)",
                        intensity.len()
                    ),
                ));
            }
            let (intensity, x) = distinct_impacts(&mut seen, &intensity[a..b], &x[a..b]);
            points.push(BifurcationPoint {
                value: value[k],
                intensity,
                x,
                motion: PointMotion { class },
                recorded: Some(b - a),
            });
        }
    }
    Ok(points)
}

/// Draws a bifurcation diagram from `{ parameter (path), from?, to? (SI), branches: [{
/// direction, points }] }` (points as `decodeSweepPoints` gives them, any order, any subset; or
/// a branch `{ direction, columns }` with the typed chunks `sweepPoints` returned, drawn entry
/// after entry in the order given, the same chart as their decoded points):
/// `quantity` `"intensity"` (I, N·s) or `"displacement"` (X, mm); `colouring` `"branch"`
/// (forward blue, backward orange) or `"motion"` (by motion class, with a legend); an optional
/// `continuation` (a `continueOrbits` result of the same parameter) is drawn over the points
/// (stable solid, unstable dashed, bifurcations marked). `pixelRatio`
/// as for `drawTimeResponse`; `opts` the chart options (`range`, `caption`). Returns one frame
/// (CSS px): x the swept parameter in its display unit (SI × `display.scale` of
/// `validateSweep`, e.g. backlash in mm), y I in N·s or X in mm.
pub fn draw_bifurcation_js(
    canvas: web_sys::HtmlCanvasElement,
    data: JsValue,
    quantity: &str,
    colouring: &str,
    pixel_ratio: Option<f64>,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    let chart = bifurcation_chart(data, quantity, colouring, &opts)?;
    to_js(&on_canvas("drawBifurcation", canvas, pixel_ratio, &chart)?)
}

/// The bifurcation diagram as an SVG document (text) of `width` × `height` px; arguments and
/// errors as `drawBifurcation`.
pub fn bifurcation_svg_js(
    data: JsValue,
    quantity: &str,
    colouring: &str,
    width: u32,
    height: u32,
    opts: JsValue,
) -> Result<String, WasmError> {
    let chart = bifurcation_chart(data, quantity, colouring, &opts)?;
    to_svg("bifurcationSvg", width, height, &chart)
}

/// A regime map with its colouring metric and options.
struct RegimeChart {
    data: RegimeData,
    metric: Metric,
    opts: ChartOptions,
}

impl Chart for RegimeChart {
    type Drawn = Vec<PlotFrame>;
    fn draw<DB: DrawingBackend>(&self, area: &Area<DB>) -> Result<Vec<PlotFrame>, ChartError> {
        draw_regime_map_with(area, &self.data, self.metric, &self.opts)
    }
}

fn regime_chart(data: JsValue, metric: &str, opts: &JsValue) -> Result<RegimeChart, WasmError> {
    let o = chart_opts(opts, &COMMON_OPTS)?;
    let metric = Metric::parse(metric)?;
    Ok(RegimeChart {
        data: regime_data(&data)?,
        metric,
        opts: o.chart(),
    })
}

/// `drawRegimeMap`'s data as serde reads it: the cells as objects, or none when the data gives
/// them as typed `columns` (read apart, by [`map_columns`]).
#[derive(Deserialize)]
struct RegimeIn {
    parameters: (String, String),
    x: Vec<f64>,
    y: Vec<f64>,
    #[serde(default)]
    cells: Option<Vec<Option<RegimeCell>>>,
}

/// The regime-map data of the `data` argument, its cells given as objects (`cells`, row-major,
/// `null` pending) or as typed columns (`columns`, the chunks `mapCells` returned; cells no
/// chunk holds are pending): the same chart either way.
fn regime_data(data: &JsValue) -> Result<RegimeData, WasmError> {
    let head: RegimeIn = serde_wasm_bindgen::from_value(data.clone()).map_err(|e| {
        named(
            ChartError::Data(format!(
                "not regime-map data ({{ parameters, x, y, cells or columns }}): {e}"
            )),
            "data",
        )
    })?;
    let columns = draw::field(data, "columns", "data")?;
    let cells = match (head.cells, columns.is_undefined() || columns.is_null()) {
        (Some(c), true) => c,
        (None, false) => {
            let n = head.x.len().saturating_mul(head.y.len());
            if n as u64 > MAX_CELLS {
                return Err(draw::bad_column(
                    "data",
                    format!("holds {n} cells (x × y), more than a map's {MAX_CELLS}"),
                ));
            }
            map_columns(&columns, "data.columns", n)?
        }
        (Some(_), false) => {
            return Err(draw::bad_column("data", "give cells or columns, not both"))
        }
        (None, true) => {
            return Err(draw::bad_column(
                "data",
                "needs cells (objects) or columns (the chunks mapCells returned)",
            ))
        }
    };
    Ok(RegimeData {
        parameters: head.parameters,
        x: head.x,
        y: head.y,
        cells,
    })
}

/// The `n` cells of a map from `mapCells` chunks (`chunks`, at `path`), placed by their `index`
/// (each cell at most once); the others pending.
fn map_columns(
    chunks: &JsValue,
    path: &str,
    n: usize,
) -> Result<Vec<Option<RegimeCell>>, WasmError> {
    let mut cells: Vec<Option<RegimeCell>> = vec![None; n];
    for (c, chunk) in draw::chunks(chunks, path)?.iter().enumerate() {
        let p = format!("{path}[{c}]");
        let index = draw::column_u32(chunk, "index", &p)?;
        let count = index.len();
        let ratio = draw::column_f64(chunk, "threshold_ratio", &p)?;
        draw::check_count(&p, "threshold_ratio", ratio.len(), count)?;
        let motion = draw::field(chunk, "motion", &p)?;
        let mp = format!("{p}.motion");
        let classes = draw::column_classes(&motion, &mp, count)?;
        let ipp = draw::column_f64(&motion, "impacts_per_period", &mp)?;
        let period = draw::column_u32(&motion, "period", &mp)?;
        let lpp = draw::column_f64(&motion, "lyapunov_per_period", &mp)?;
        let max_i = draw::column_f64(&motion, "max_abs_intensity", &mp)?;
        for (name, len) in [
            ("impacts_per_period", ipp.len()),
            ("period", period.len()),
            ("lyapunov_per_period", lpp.len()),
            ("max_abs_intensity", max_i.len()),
        ] {
            draw::check_count(&mp, name, len, count)?;
        }
        for (k, class) in classes.into_iter().enumerate() {
            let slot = cells.get_mut(index[k] as usize).ok_or_else(|| {
                draw::bad_column(
                    &format!("{p}.index[{k}]"),
                    format!(
                        "must be below {n}, the cells of the grid (got {})",
                        index[k]
                    ),
                )
            })?;
            if slot.is_some() {
                return Err(draw::bad_column(
                    &format!("{p}.index[{k}]"),
                    format!("cell {} is given twice", index[k]),
                ));
            }
            *slot = Some(RegimeCell {
                motion: CellMotion {
                    class,
                    impacts_per_period: ipp[k],
                    period: (period[k] != 0).then_some(period[k]),
                    lyapunov_per_period: (!lpp[k].is_nan()).then_some(lpp[k]),
                    max_abs_intensity: max_i[k],
                },
                threshold_ratio: ratio[k],
            });
        }
    }
    Ok(cells)
}

/// Draws a regime map from `{ parameters: [xPath, yPath], x, y (SI), cells }` (cells row-major, y
/// outer, as `decodeMapCells` gives them, `null` where not computed yet; or, instead of `cells`,
/// `columns`: the typed chunks `mapCells` returned, placed by their `index`, the same chart as
/// their decoded cells) coloured by `metric`
/// (`"impacts"`, `"period"`, `"lyapunov"` or `"intensity"`), with a colour bar and the rattle
/// threshold Γ = 1. `pixelRatio` as for `drawTimeResponse`; `opts` the chart options (`range`,
/// `caption`). Returns one frame (CSS px, the grid without the legend column): x and y the
/// parameters in their display units, spanning the cells' outer edges (half a grid step beyond
/// the first and last values).
pub fn draw_regime_map_js(
    canvas: web_sys::HtmlCanvasElement,
    data: JsValue,
    metric: &str,
    pixel_ratio: Option<f64>,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    let chart = regime_chart(data, metric, &opts)?;
    to_js(&on_canvas("drawRegimeMap", canvas, pixel_ratio, &chart)?)
}

/// The regime map as an SVG document (text) of `width` × `height` px; arguments and errors as
/// `drawRegimeMap`.
pub fn regime_map_svg_js(
    data: JsValue,
    metric: &str,
    width: u32,
    height: u32,
    opts: JsValue,
) -> Result<String, WasmError> {
    let chart = regime_chart(data, metric, &opts)?;
    to_svg("regimeMapSvg", width, height, &chart)
}
