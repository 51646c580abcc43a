//! The sensitivity exports (docs/model.md section 5, "Sensitivity and tolerances"): validating
//! an optimisation document's `sensitivity` object with its work, running the study (Sobol
//! indices on a Kriging model of true evaluations, tolerance studies) with progress, and its
//! chart on a canvas or as SVG. The exports themselves are in `edge.rs`.

use super::draw::{chart_with, draw_opted, svg_opted};
use super::{js_progress, to_js, WasmError};
use crate::chart::sensitivity::{draw_sensitivity_with, SensitivityChart};
use crate::chart::ChartError;
use crate::doc::sensitivity::Distribution;
use crate::error::SolverError;
use crate::optim::sensitivity::{Phase, SensitivityStudy};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// Surrogate evaluations of the Sobol estimate per progress step.
const SOBOL_STEP: usize = 1024;

#[derive(Serialize)]
struct SensitivityView {
    variables: Vec<String>,
    points: usize,
    samples: usize,
    bootstrap: usize,
    seed: u64,
    plus_minus: Vec<f64>,
    distribution: Distribution,
    tolerance_samples: usize,
    confirm: usize,
    design: Option<Vec<f64>>,
    true_evaluations: usize,
    surrogate_evaluations: usize,
    progress_steps: usize,
    work: u64,
    work_limit: u64,
}

fn sobol_evaluations(study: &SensitivityStudy) -> usize {
    study.surrogate_evaluations()
}

fn progress_steps(study: &SensitivityStudy) -> usize {
    study.true_evaluations() + sobol_evaluations(study).div_ceil(SOBOL_STEP)
}

/// The study's settings with its defaults filled in: `{ variables (paths), points, samples,
/// bootstrap, seed, plus_minus (SI, per variable), distribution, tolerance_samples, confirm,
/// design (SI or null), true_evaluations, surrogate_evaluations (the Sobol estimate's),
/// progress_steps (the `total` of `sensitivity`'s progress), work (idler periods of the true
/// evaluations), work_limit }`. Errors name the field (`sensitivity.samples`, `variables[0].upper`).
pub fn validate_sensitivity(json: &str) -> Result<JsValue, WasmError> {
    let study = SensitivityStudy::from_json(json)?;
    let s = study.settings();
    to_js(&SensitivityView {
        variables: study
            .optimization()
            .variables()
            .iter()
            .map(|p| p.path())
            .collect(),
        points: s.points,
        samples: s.samples,
        bootstrap: s.bootstrap,
        seed: s.seed,
        plus_minus: s.plus_minus.clone(),
        distribution: s.distribution,
        tolerance_samples: s.tolerance_samples,
        confirm: s.confirm,
        design: s.design.clone(),
        true_evaluations: study.true_evaluations(),
        surrogate_evaluations: sobol_evaluations(&study),
        progress_steps: progress_steps(&study),
        work: study.work_estimate(),
        work_limit: crate::optim::sensitivity::MAX_SENSITIVITY_WORK,
    })
}

/// Runs the study of an optimisation document: the same result as `rattlelab sensitivity`
/// (`{ variables, units, output, first_order: [{ value, low, high }], total, groups: [{ kind,
/// variables, first_order, total }], level, samples,
/// bootstrap, seed, mean_db, std_db, surrogate: { points, failed_points, loo_rmse, data_std,
/// length_scales, nugget }, tolerances: { distribution, plus_minus, designs: [...] }, note }`).
/// `onProgress(done, total)` after every true evaluation and every 1024 surrogate evaluations
/// (`total` is `validateSensitivity`'s `progress_steps`); returning `false` cancels (an error
/// "the sensitivity analysis was cancelled"). A bad document or a throwing `onProgress` ("the
/// progress callback threw: …") throws.
pub fn sensitivity(json: &str, on_progress: &js_sys::Function) -> Result<JsValue, WasmError> {
    let study = SensitivityStudy::from_json(json)?;
    let total = progress_steps(&study) as u64;
    let (mut progress, thrown) = js_progress(on_progress);
    let (mut true_done, mut sobol_done) = (0usize, 0usize);
    let result = study
        .run(&mut |phase, done, _| {
            match phase {
                Phase::Sobol => sobol_done = done.div_ceil(SOBOL_STEP),
                Phase::Design | Phase::Tolerances => true_done = done,
            }
            progress((true_done + sobol_done) as u64, total)
        })
        .map_err(|e| thrown.error(e))?;
    if thrown.0.borrow().is_some() {
        let cancel = SolverError::Interrupted {
            work: "sensitivity analysis",
        };
        return Err(thrown.error(cancel.into()));
    }
    to_js(&result)
}

/// The sensitivity chart of `{ variables, first_order, total, level? }`.
struct IndexChart(SensitivityChart);

chart_with! { IndexChart => draw_sensitivity_with }

fn chart(data: JsValue) -> Result<IndexChart, WasmError> {
    serde_wasm_bindgen::from_value(data)
        .map(IndexChart)
        .map_err(|e| {
            super::draw::named(
                ChartError::Data(format!(
                    "not {{ variables, first_order, total }} (a sensitivity result): {e}"
                )),
                "data",
            )
        })
}

/// Draws the sensitivity chart from a `sensitivity` result (`{ variables, first_order, total,
/// level? }`): S_i and ST_i per variable as grouped bars with their intervals as whiskers.
/// `pixelRatio` as for `drawTimeResponse`. Returns one frame (CSS px): x categorical, variable i
/// centred at x = i + 0.5 (`xCategories[i]` its short name, `m1`, `j1`, …), y the index
/// (dimensionless). Main thread only.
pub fn draw_sensitivity_js(
    canvas: web_sys::HtmlCanvasElement,
    data: JsValue,
    pixel_ratio: Option<f64>,
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    let c = chart(data)?;
    draw_opted("drawSensitivity", canvas, pixel_ratio, c, &opts)
}

/// The sensitivity chart as an SVG document (text) of `width` × `height` px; arguments and
/// errors as `drawSensitivity`.
pub fn sensitivity_svg_js(
    data: JsValue,
    width: u32,
    height: u32,
    opts: JsValue,
) -> Result<String, WasmError> {
    svg_opted("sensitivitySvg", width, height, chart(data)?, &opts)
}
