//! The run-up charts for JavaScript: `drawRunup` / `runupSvg` (a rattle metric against engine
//! speed, [`crate::chart::runup`]) and `drawCampbell` / `campbellSvg` (the spectrum against rpm
//! and frequency with the engine-order lines, [`crate::chart::campbell`]), on a canvas at a pixel
//! ratio or as SVG text. Both read plain data: the run-up result (`{ points, speed? }`) and its
//! `campbell` object.
//!
//! Errors name the argument: `data: not run-up data …`, `metric must be …`, `scale must be …`.

use super::draw::{named, on_canvas, to_svg, ChartWith, Opted};
use super::{to_js, WasmError};
use crate::chart::campbell::{draw_campbell_with, CampbellData, CampbellScale};
use crate::chart::runup::{draw_runup_with, RunupChart, RunupMetric};
use crate::chart::{ChartError, PlotFrame};
use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingBackend};
use wasm_bindgen::JsValue;

/// The run-up chart of one metric.
struct Runup(RunupChart, RunupMetric);

impl ChartWith for Runup {
    type Drawn = Vec<PlotFrame>;
    fn draw_with<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        opts: &crate::chart::ChartOptions,
    ) -> Result<Vec<PlotFrame>, ChartError> {
        draw_runup_with(area, &self.0, self.1, opts)
    }
}

fn runup_chart(data: JsValue, metric: &str) -> Result<Runup, WasmError> {
    let m = RunupMetric::from_name(metric).ok_or_else(|| {
        ChartError::Data(format!(
            "metric must be `power`, `impact_rate`, `rms_intensity` or `level` (got `{metric}`)"
        ))
    })?;
    let d: RunupChart = serde_wasm_bindgen::from_value(data).map_err(|e| {
        named(
            ChartError::Data(format!(
                "not run-up data ({{ points: [{{ rpm, speeds: [{{ speed, total_db?, idlers }}] }}], speed? }}): {e}"
            )),
            "data",
        )
    })?;
    Ok(Runup(d, m))
}

/// Draws a run-up result's `metric` (`"power"` mW, `"impact_rate"` 1/s, `"rms_intensity"` N·s,
/// `"level"` dB) against engine speed: one line per idler, the per-speed totals and the worst
/// case, with a legend; `data.speed` (optional) shows that working speed only. `pixelRatio` as
/// for `drawTimeResponse`. Returns one frame (CSS px): x engine speed in rpm, y the metric.
pub fn draw_runup_js(
    canvas: web_sys::HtmlCanvasElement,
    data: JsValue,
    metric: &str,
    pixel_ratio: Option<f64>,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    let chart = runup_chart(data, metric)?;
    to_js(&on_canvas(
        "drawRunup",
        canvas,
        pixel_ratio,
        &Opted::new(chart, &opts)?,
    )?)
}

/// The run-up chart as an SVG document of `width` × `height` px; arguments and errors as
/// `drawRunup`.
pub fn runup_svg_js(
    data: JsValue,
    metric: &str,
    width: u32,
    height: u32,
    opts: JsValue,
) -> Result<String, WasmError> {
    to_svg(
        "runupSvg",
        width,
        height,
        &Opted::new(runup_chart(data, metric)?, &opts)?,
    )
}

/// The Campbell chart at a colour scale.
struct Campbell(CampbellData, CampbellScale);

impl ChartWith for Campbell {
    type Drawn = Vec<PlotFrame>;
    fn draw_with<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        opts: &crate::chart::ChartOptions,
    ) -> Result<Vec<PlotFrame>, ChartError> {
        draw_campbell_with(area, &self.0, self.1, opts)
    }
}

fn campbell_chart(data: JsValue, scale: &str) -> Result<Campbell, WasmError> {
    let s = CampbellScale::from_name(scale).ok_or_else(|| {
        ChartError::Data(format!("scale must be `db` or `linear` (got `{scale}`)"))
    })?;
    let d: CampbellData = serde_wasm_bindgen::from_value(data).map_err(|e| {
        named(
            ChartError::Data(format!(
                "not Campbell data ({{ rpm, frequency_hz, amplitude, unit?, signal?, orders? }}): {e}"
            )),
            "data",
        )
    })?;
    d.check().map_err(|e| named(e, "data"))?;
    Ok(Campbell(d, s))
}

/// Draws a run-up result's `campbell` object: rpm across, Hz up, the amplitude as colour
/// (`scale` `"db"`: dB re the largest amplitude down to −60; `"linear"`: in the data's unit) with
/// a colour bar, and the engine-order lines f = order · rpm / 60 labelled. `pixelRatio` as for
/// `drawTimeResponse`. Returns one frame (CSS px) over the cells' outer edges.
pub fn draw_campbell_js(
    canvas: web_sys::HtmlCanvasElement,
    data: JsValue,
    scale: &str,
    pixel_ratio: Option<f64>,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    let chart = campbell_chart(data, scale)?;
    to_js(&on_canvas(
        "drawCampbell",
        canvas,
        pixel_ratio,
        &Opted::new(chart, &opts)?,
    )?)
}

/// The Campbell chart as an SVG document of `width` × `height` px; arguments and errors as
/// `drawCampbell`.
pub fn campbell_svg_js(
    data: JsValue,
    scale: &str,
    width: u32,
    height: u32,
    opts: JsValue,
) -> Result<String, WasmError> {
    to_svg(
        "campbellSvg",
        width,
        height,
        &Opted::new(campbell_chart(data, scale)?, &opts)?,
    )
}
