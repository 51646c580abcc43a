//! The gearbox exports: validate a gearbox document, evaluate its rattle noise (with progress and
//! cancel), the gearbox presets, one idler's single-pair scenario, and the totals chart.
//!
//! Gearbox documents are JSON text in SI units (`GearboxFile`, see `src/doc/gearbox.rs`);
//! errors follow the module convention: the message begins with the document path of the field
//! (`stages[2].backlash must be greater than 0 m (got -0.001)`).

use super::draw::{on_canvas, to_svg};
use super::{js_progress, to_js, WasmError};
use crate::chart::gearbox::draw_gearbox_totals_with;
use crate::chart::{ChartError, GearboxChart, GearboxTotals};
use crate::doc::presets::{lookup, GEARBOX_PRESETS};
use crate::error::{Allowed, Error, ParamError};
use crate::model::gearbox::{Gearbox, Shaft};
use crate::model::Scenario;
use crate::noise::fit::{fit_noise, NoiseFit};
use crate::noise::gearbox::{evaluate_with, with_constants, GearboxNoise};
use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingBackend};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// Parses and validates a gearbox document; the error names the field (`stages[i].field`).
pub fn parse_gearbox(json: &str) -> Result<Gearbox, Error> {
    Ok(Gearbox::from_json(json)?)
}

/// One validated stage as the page shows it (SI units, derived values filled in).
#[derive(Serialize)]
struct StageView<'a> {
    /// Name shown in results.
    name: &'a str,
    /// `"input"` or `"output"`.
    idler_shaft: Shaft,
    fixed_teeth: u32,
    idler_teeth: u32,
    /// Pitch radius of the fixed gear, m (given, or derived from the centre distance).
    fixed_radius: f64,
    /// Pitch radius of the idler, m (given, or derived from the centre distance).
    idler_radius: f64,
    /// Equivalent mass, kg (given, or inertia / idler_radius²).
    mass: f64,
    /// Backlash, m.
    backlash: f64,
    /// Restitution, –.
    restitution: f64,
    /// The drag force when it is the same in every speed the idler rattles in, else `null`, N.
    drag_force: Option<f64>,
    /// Drag force in each working speed, N; `null` in the stage's own speed (engaged).
    drag_force_by_speed: Vec<Option<f64>>,
}

/// One harmonic of the input-shaft excitation.
#[derive(Serialize)]
struct HarmonicView {
    order: u32,
    /// rad/s
    amplitude: f64,
    /// rad
    phase: f64,
}

/// The input-shaft excitation (also when the document gives an `engine`).
#[derive(Serialize)]
struct ExcitationView {
    /// Base period, s.
    period: f64,
    harmonics: Vec<HarmonicView>,
}

/// Noise constants.
#[derive(Serialize)]
struct NoiseView {
    /// 1/(N·s)
    k: f64,
    /// dB
    l_basic: f64,
}

/// Run settings of every idler simulation.
#[derive(Serialize)]
struct RunView {
    transient_periods: u32,
    record_periods: u32,
    /// m/s, `null` when each idler takes its own default.
    chatter_speed: Option<f64>,
    max_events: u64,
}

/// The normalised gearbox document returned by `validateGearbox`.
#[derive(Serialize)]
struct GearboxView<'a> {
    notes: Option<&'a str>,
    stages: Vec<StageView<'a>>,
    excitation: ExcitationView,
    noise: NoiseView,
    run: RunView,
    /// Output over input shaft speed of each working speed, z_in,e / z_out,e.
    ratios: Vec<f64>,
}

fn view(g: &Gearbox) -> GearboxView<'_> {
    let stages = g
        .stages
        .iter()
        .enumerate()
        .map(|(i, st)| {
            let by: Vec<Option<f64>> = st
                .drag_by_speed
                .iter()
                .enumerate()
                .map(|(e, &d)| (e != i).then_some(d))
                .collect();
            let mut rattling = by.iter().flatten();
            let first = rattling.next().copied();
            let constant = first.filter(|f| rattling.all(|d| d == f));
            StageView {
                name: &st.name,
                idler_shaft: st.idler_shaft,
                fixed_teeth: st.fixed_teeth,
                idler_teeth: st.idler_teeth,
                fixed_radius: st.fixed_radius,
                idler_radius: st.idler_radius,
                mass: st.mass,
                backlash: st.backlash,
                restitution: st.restitution,
                drag_force: constant,
                drag_force_by_speed: by,
            }
        })
        .collect();
    GearboxView {
        notes: g.notes.as_deref(),
        stages,
        excitation: ExcitationView {
            period: g.excitation.period,
            harmonics: g
                .excitation
                .harmonics
                .iter()
                .map(|h| HarmonicView {
                    order: h.order,
                    amplitude: h.amplitude,
                    phase: h.phase,
                })
                .collect(),
        },
        noise: NoiseView {
            k: g.k,
            l_basic: g.l_basic,
        },
        run: RunView {
            transient_periods: g.run.transient_periods,
            record_periods: g.run.record_periods,
            chatter_speed: (!g.run.chatter_speed.is_nan()).then_some(g.run.chatter_speed),
            max_events: g.run.max_events,
        },
        ratios: (1..=g.speeds()).map(|e| g.ratio(e)).collect(),
    }
}

/// The gearbox in normalised form as a plain object (SI units): `notes`, `stages` (each with
/// `name`, `idler_shaft`, `fixed_teeth`, `idler_teeth`, the derived `fixed_radius` and
/// `idler_radius` in m, `mass` in kg, `backlash` in m, `restitution`, `drag_force` in N or `null`
/// when it differs by speed, `drag_force_by_speed` in N with `null` in the stage's own speed),
/// `excitation` (`period` s, `harmonics`; also when the document gives an `engine`), `noise`
/// (`k` 1/(N·s), `l_basic` dB), `run` (`chatter_speed` m/s or `null`: each idler's own default)
/// and `ratios` (z_in,e / z_out,e per speed). Errors start with the field's path,
/// `stages[i].field`.
pub fn validate_gearbox(json: &str) -> Result<JsValue, WasmError> {
    let g = parse_gearbox(json)?;
    to_js(&view(&g))
}

/// Evaluates a gearbox's rattle noise, paper (11)–(13): the `GearboxNoise` object
/// `{ speeds: [{ speed, ratio, total_db, idlers: [{ stage, name, max_abs_intensity (N·s),
/// level_db, impacts_per_period, period }], dominant_stage }], worst_db, worst_speed,
/// simulations }` (levels in dB, stages and speeds 1-based, `period` `null` when not periodic).
pub fn gearbox(json: &str) -> Result<JsValue, WasmError> {
    let g = parse_gearbox(json)?;
    let result = evaluate_with(&g, &mut |_, _| true)?;
    to_js(&result)
}

/// `gearbox` with `onProgress(done, total)` called after each distinct idler simulation
/// (`total` of them); returning `false` (or throwing) cancels the evaluation with an error.
pub fn gearbox_with_progress(
    json: &str,
    on_progress: &js_sys::Function,
) -> Result<JsValue, WasmError> {
    let g = parse_gearbox(json)?;
    let (mut progress, thrown) = js_progress(on_progress);
    let result: GearboxNoise =
        evaluate_with(&g, &mut |done, total| progress(done as u64, total as u64))
            .map_err(|e| thrown.error(e))?;
    to_js(&result)
}

/// A gearbox result with fitted noise constants: the result's fields, the constants used and the fit.
#[derive(Serialize)]
struct FittedView {
    #[serde(flatten)]
    result: GearboxNoise,
    /// The fitted k, 1/(N·s).
    k: f64,
    /// The fitted L_basic, dB.
    l_basic: f64,
    noise_fit: NoiseFit,
}

/// Fits k and L_basic together (least squares in dB) to `targets` (dB, one per working speed)
/// at the impacts of `result`, the object `gearbox` returned (also after a `postMessage` round
/// trip; its impacts do not depend on k or L_basic, so nothing is simulated again). Returns that
/// result recomputed with the fitted constants, plus `k`, `l_basic` and `noise_fit: { k, l_basic,
/// targets_db, totals_db, residuals_db, rms_db }` (docs/formats.md, `gearbox --fit-noise`).
/// Errors name `result` (not a gearbox result) or `targets` (`targets[i]`: wrong count, not
/// finite, beyond ±200 dB).
pub fn fit_gearbox_noise(result: JsValue, targets: &[f64]) -> Result<JsValue, WasmError> {
    let r: GearboxNoise = serde_wasm_bindgen::from_value(result).map_err(|e| {
        WasmError::from(ParamError::Parse {
            path: "result".into(),
            message: format!("not a gearbox result (pass what gearbox() returned): {e}"),
        })
    })?;
    let fit = fit_noise(&r, targets, "targets")?;
    to_js(&FittedView {
        result: with_constants(&r, fit.k, fit.l_basic),
        k: fit.k,
        l_basic: fit.l_basic,
        noise_fit: fit,
    })
}

/// The names of the shipped gearbox presets (`table2-gearbox`, ...), as an array of strings.
#[wasm_bindgen(js_name = gearboxPresetNames)]
pub fn gearbox_preset_names() -> Vec<String> {
    GEARBOX_PRESETS
        .iter()
        .map(|(n, _)| (*n).to_string())
        .collect()
}

/// The gearbox document (JSON text, SI units, with its `notes`) of a gearbox preset by name.
pub fn gearbox_preset(name: &str) -> Result<String, WasmError> {
    lookup(GEARBOX_PRESETS, name)
        .map(str::to_string)
        .ok_or_else(|| {
            let known: Vec<&str> = GEARBOX_PRESETS.iter().map(|(n, _)| *n).collect();
            WasmError::other(format!(
                "unknown gearbox preset `{name}`; known gearbox presets: {}",
                known.join(", ")
            ))
        })
}

/// The single-pair scenario of stage `stage`'s idler rattling in working speed `speed` (both
/// 1-based, `speed ≠ stage`), validated, as scenario JSON text in SI units: its fixed gear's
/// radius, its mass, backlash, restitution and drag in that speed, the excitation it sees there
/// and the gearbox's run settings. Simulating it gives the idler's result in that speed.
pub fn idler_scenario(json: &str, stage: u32, speed: u32) -> Result<Scenario, Error> {
    let g = parse_gearbox(json)?;
    let n = g.speeds();
    let check = |field: &str, v: u32, words: String| {
        if v >= 1 && (v as usize) <= n {
            Ok(v as usize)
        } else {
            Err(ParamError::OutOfRange {
                field: field.into(),
                value: f64::from(v),
                allowed: Allowed::words(words)
                    .with_lower(1.0, true, "")
                    .with_upper(n as f64, true, "")
                    .whole_number(),
            })
        }
    };
    let i = check("stage", stage, format!("a stage from 1 to {n}"))?;
    let e = check("speed", speed, format!("a working speed from 1 to {n}"))?;
    if i == e {
        return Err(ParamError::OutOfRange {
            field: "speed".into(),
            value: f64::from(speed),
            allowed: Allowed::words(format!(
                "a speed other than {stage}: stage {stage} is engaged in it"
            ))
            .with_lower(1.0, true, "")
            .with_upper(n as f64, true, "")
            .whole_number()
            .relative_to("stage"),
        }
        .into());
    }
    let s = g.idler_scenario(i, e);
    // The scenario format must hold it (a negative drag per speed does not fit a pair's drag).
    let text = scenario_text(&s);
    Scenario::from_json(&text).map_err(|p| {
        Error::Param(ParamError::Parse {
            path: "stage".into(),
            message: format!(
                "stage {stage} in speed {speed} does not fit a single-pair scenario: {}",
                super::error_message(&Error::Param(p))
            ),
        })
    })?;
    Ok(s)
}

fn scenario_text(s: &Scenario) -> String {
    serde_json::to_string_pretty(&s.to_file()).unwrap_or_default()
}

/// `gearboxIdlerScenario(json, stage, speed)`: the scenario JSON text of [`idler_scenario`], for
/// `simulate` or the single-pair form. Errors name `stage` or `speed`, or the gearbox's field.
pub fn gearbox_idler_scenario(json: &str, stage: u32, speed: u32) -> Result<String, WasmError> {
    let s = idler_scenario(json, stage, speed)?;
    Ok(scenario_text(&s))
}

/// The totals chart of a `gearbox` result, with design B and the options.
struct TotalsChart(
    GearboxTotals,
    Option<GearboxTotals>,
    crate::chart::ChartOptions,
);

impl super::draw::Chart for TotalsChart {
    type Drawn = GearboxChart;
    fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<GearboxChart, ChartError> {
        draw_gearbox_totals_with(area, &self.0, self.1.as_ref(), &self.2)
    }
}

/// Reads a `gearbox` result; errors name `arg` (`result` or `opts.b`).
fn totals(result: JsValue, arg: &str) -> Result<GearboxTotals, WasmError> {
    serde_wasm_bindgen::from_value(result).map_err(|e| {
        super::draw::named(
            ChartError::Data(format!(
                "not a gearbox result (pass what gearbox() returned): {e}"
            )),
            arg,
        )
    })
}

fn totals_chart(result: JsValue, opts: &JsValue) -> Result<TotalsChart, WasmError> {
    let o = super::args::chart_opts(opts, &super::args::COMPARE_OPTS)?;
    let data = totals(result, "result")?;
    let b = o.b.clone().map(|b| totals(b, "opts.b")).transpose()?;
    Ok(TotalsChart(data, b, o.chart()))
}

/// Draws the gearbox totals chart (per-speed total levels as bars, each idler's level inside, the
/// worst case outlined, the loudest idler marked) on `canvas` from the object `gearbox` returned
/// (also after a `postMessage` round trip). `pixelRatio` (optional, default 1, from 0.5 to 8) as
/// for `drawTimeResponse`: the chart is laid out at the canvas size divided by it. Returns the
/// plot frames like every other draw export (`[PlotFrame]`, one plot: its box and data ranges,
/// for read-outs and zoom; `x` the working speeds' categories, speed k centred at x = k), and on
/// that frame `bars`, the bars' boxes `[{ speed, stage, x0, y0, x1, y1 }]` in CSS px (canvas px
/// at pixel ratio 1), `stage` 0 for a speed's total, so a click can be mapped to an idler. Needs
/// a document (the page's main thread).
pub fn draw_gearbox_totals_js(
    canvas: web_sys::HtmlCanvasElement,
    result: JsValue,
    pixel_ratio: Option<f64>,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    let chart = totals_chart(result, &opts)?;
    let drawn = on_canvas("drawGearboxTotals", canvas, pixel_ratio, &chart)?;
    to_js(&totals_frames(&drawn))
}

/// One frame of the totals chart as `drawGearboxTotals` returns it: the plot frame's fields and
/// the bars' boxes.
#[derive(Serialize)]
struct TotalsFrame<'a> {
    #[serde(flatten)]
    frame: &'a crate::chart::PlotFrame,
    bars: &'a [crate::chart::gearbox::BarRegion],
}

/// The frames of a drawn totals chart, the bars on each (the chart has one plot).
fn totals_frames(drawn: &GearboxChart) -> Vec<TotalsFrame<'_>> {
    drawn
        .frames
        .iter()
        .map(|frame| TotalsFrame {
            frame,
            bars: &drawn.bars,
        })
        .collect()
}

/// The gearbox totals chart of a `gearbox` result as an SVG document (text) of `width` ×
/// `height` px; arguments and errors as `drawGearboxTotals`.
pub fn gearbox_totals_svg_js(
    result: JsValue,
    width: u32,
    height: u32,
    opts: JsValue,
) -> Result<String, WasmError> {
    to_svg(
        "gearboxTotalsSvg",
        width,
        height,
        &totals_chart(result, &opts)?,
    )
}
