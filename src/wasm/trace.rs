//! The measured-trace exports: `harmonicsFromTrace` (the harmonics of a speed or angle trace,
//! docs/model.md "Harmonics of a measured trace") and its chart, `drawTrace` / `traceSvg`.
//!
//! Errors follow the module convention: a CSV error's message begins with its line and column
//! (`line 12, column omega_rad_per_s must be a finite number (got NaN)`), an option's with
//! `options.` and its name (`options.period must be greater than 0 s (got -1)`).

use super::draw::{named, on_canvas, to_svg, ChartWith, Opted};
use super::series::read_floats;
use super::{to_js, WasmError};
use crate::analysis::trace::{harmonics_from_csv, reconstruct};
use crate::chart::trace::draw_trace_fit_with;
use crate::chart::{ChartError, PlotFrame, TraceFit};
use crate::doc::trace::TraceSettings;
use js_sys::{Float64Array, Reflect};
use plotters::prelude::DrawingBackend;
use wasm_bindgen::prelude::*;

/// The JS names of the options, in [`TraceSettings::validate`]'s order.
pub const OPTION_NAMES: [&str; 6] = [
    "period",
    "rpm",
    "strokes",
    "threshold",
    "minAmplitude",
    "maxOrder",
];

/// The harmonics of the trace CSV `csv` with `settings` (see [`OPTION_NAMES`]): the result of
/// `rattlelab excitation` (`period`, `mean_rad_per_s`, `harmonics`, `residual_rms`,
/// `residual_fraction`, `periods_used`, `samples`, `max_order`, `input`) plus, for plotting,
/// `t` (s), `omega` (the trace's angular velocity at its samples, rad/s; an angle trace's
/// spline slope) and `reconstruction` (mean + kept harmonics there, rad/s) as `Float64Array`s.
pub fn harmonics_from_trace(csv: &str, settings: &TraceSettings) -> Result<JsValue, WasmError> {
    let opts = settings.validate("options.", OPTION_NAMES)?;
    let (trace, result, omega) = harmonics_from_csv(csv, &opts)?;
    let fit = reconstruct(
        result.period,
        result.mean_rad_per_s,
        &result.harmonics,
        &trace.t,
    );
    let obj = to_js(&result)?;
    for (key, values) in [("t", &trace.t), ("omega", &omega), ("reconstruction", &fit)] {
        let array: JsValue = Float64Array::from(values.as_slice()).into();
        Reflect::set(&obj, &JsValue::from_str(key), &array)
            .map_err(|_| WasmError::other(format!("cannot set `{key}` on the result")))?;
    }
    Ok(obj)
}

/// The chart of a `harmonicsFromTrace` result.
struct TraceChart(TraceFit);

impl ChartWith for TraceChart {
    type Drawn = Vec<PlotFrame>;
    fn draw_with<DB: DrawingBackend>(
        &self,
        area: &plotters::prelude::DrawingArea<DB, plotters::coord::Shift>,
        opts: &crate::chart::ChartOptions,
    ) -> Result<Vec<PlotFrame>, ChartError> {
        draw_trace_fit_with(area, &self.0, opts)
    }
}

fn trace_chart(trace: &JsValue) -> Result<TraceChart, WasmError> {
    let read = || -> Result<TraceFit, ChartError> {
        let d = TraceFit {
            t: read_floats(trace, "trace", "t")?,
            omega: read_floats(trace, "trace", "omega")?,
            reconstruction: read_floats(trace, "trace", "reconstruction")?,
        };
        crate::chart::trace::check_trace_fit(&d).map_err(|e| match e {
            ChartError::Data(m) => ChartError::Data(format!("trace: {m}")),
            other => other,
        })?;
        Ok(d)
    };
    read().map(TraceChart).map_err(|e| named(e, "trace"))
}

/// Draws a `harmonicsFromTrace` result (`trace`: its `t`, `omega`, `reconstruction`): time in ms
/// across, rad/s up, the trace in grey and the reconstruction in blue. `pixelRatio` as for
/// `drawTimeResponse`. Returns one frame (CSS px): x time in ms, y angular velocity in rad/s.
pub fn draw_trace_js(
    canvas: web_sys::HtmlCanvasElement,
    trace: JsValue,
    pixel_ratio: Option<f64>,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    let chart = trace_chart(&trace)?;
    to_js(&on_canvas(
        "drawTrace",
        canvas,
        pixel_ratio,
        &Opted::new(chart, &opts)?,
    )?)
}

/// The trace chart as an SVG document of `width` × `height` px; arguments and errors as
/// `drawTrace`.
pub fn trace_svg_js(
    trace: JsValue,
    width: u32,
    height: u32,
    opts: JsValue,
) -> Result<String, WasmError> {
    to_svg(
        "traceSvg",
        width,
        height,
        &Opted::new(trace_chart(&trace)?, &opts)?,
    )
}
