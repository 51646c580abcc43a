//! The periodic-orbit exports (docs/model.md section 3, "Periodic orbits and continuation"):
//! the charts of continued branches (multipliers) and of basins of attraction, on a canvas or as
//! SVG. The exports themselves are in `edge.rs`.

use super::draw::{named, on_canvas, to_svg, Chart};
use super::{to_js, WasmError};
use crate::chart::basins::{draw_basins, BasinsData};
use crate::chart::multipliers::{draw_multipliers, MultipliersData};
use crate::chart::{ChartError, PlotFrame};
use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingBackend};
use wasm_bindgen::prelude::*;

/// The multipliers chart of a continuation result.
struct MultipliersChart(MultipliersData);

impl Chart for MultipliersChart {
    type Drawn = Vec<PlotFrame>;
    fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<Vec<PlotFrame>, ChartError> {
        draw_multipliers(area, &self.0)
    }
}

fn multipliers_chart(data: JsValue) -> Result<MultipliersChart, WasmError> {
    serde_wasm_bindgen::from_value(data)
        .map(MultipliersChart)
        .map_err(|e| {
            named(
                ChartError::Data(format!(
                    "not a continuation result ({{ parameter, branches, bifurcations }}): {e}"
                )),
                "data",
            )
        })
}

/// Draws the Floquet multipliers of a continuation result (`{ parameter, branches: [{ period,
/// points: [{ value, stable, multipliers }] }], bifurcations }`, as `continueOrbits` returns it)
/// in the complex plane, with the unit circle, coloured by the parameter's value (colour bar in
/// its display unit), bifurcations marked. `pixelRatio` as for `drawTimeResponse`. Returns one
/// frame (CSS px): x Re μ, y Im μ (dimensionless, equal scales). Main thread only.
pub fn draw_multipliers_js(
    canvas: web_sys::HtmlCanvasElement,
    data: JsValue,
    pixel_ratio: Option<f64>,
) -> Result<JsValue, WasmError> {
    let c = multipliers_chart(data)?;
    to_js(&on_canvas("drawMultipliers", canvas, pixel_ratio, &c)?)
}

/// The multipliers chart as an SVG document (text) of `width` × `height` px; arguments and
/// errors as `drawMultipliers`.
pub fn multipliers_svg_js(data: JsValue, width: u32, height: u32) -> Result<String, WasmError> {
    to_svg("multipliersSvg", width, height, &multipliers_chart(data)?)
}

/// The basins chart of a basins result.
struct BasinsChart(BasinsData);

impl Chart for BasinsChart {
    type Drawn = Vec<PlotFrame>;
    fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<Vec<PlotFrame>, ChartError> {
        draw_basins(area, &self.0)
    }
}

fn basins_chart(data: JsValue) -> Result<BasinsChart, WasmError> {
    serde_wasm_bindgen::from_value(data)
        .map(BasinsChart)
        .map_err(|e| {
            named(
                ChartError::Data(format!(
                    "not a basins result ({{ z, z_dot, cells, attractors }}): {e}"
                )),
                "data",
            )
        })
}

/// Draws the basins of attraction of a basins result (`{ z (m), z_dot (m/s), cells (attractor
/// index per cell, row-major with one row per z_dot value; null = not computed yet), attractors:
/// [{ index, period, impacts_per_period, sticks, kind }] }`, as `mergeBasins` returns it, with
/// the cells as a plain array): z₀ in mm across, ż₀ in mm/s up, a colour per attractor and a
/// legend naming each. `pixelRatio` as for `drawTimeResponse`. Returns one frame (CSS px) over
/// the cells' outer edges. Main thread only.
pub fn draw_basins_js(
    canvas: web_sys::HtmlCanvasElement,
    data: JsValue,
    pixel_ratio: Option<f64>,
) -> Result<JsValue, WasmError> {
    let c = basins_chart(data)?;
    to_js(&on_canvas("drawBasins", canvas, pixel_ratio, &c)?)
}

/// The basins chart as an SVG document (text) of `width` × `height` px; arguments and errors as
/// `drawBasins`.
pub fn basins_svg_js(data: JsValue, width: u32, height: u32) -> Result<String, WasmError> {
    to_svg("basinsSvg", width, height, &basins_chart(data)?)
}
