//! The run-up exports (docs/model.md section 4, "Run-up"; docs/formats.md, "Run-up document"):
//! the presets, validation, the points of a range of rpm indices (one range per page worker) and
//! their exact merge. The exports taking arguments are defined in `edge.rs`.
//!
//! A chunk is the array `runupPoints` returns, one `{ index, point, campbell }` per rpm index
//! (plain objects: they cross `postMessage` as they are); `mergeRunup` takes the chunks in any
//! order and gives `rattlelab runup`'s result.

use super::{js_progress, to_js, WasmError};
use crate::doc::parse_file;
use crate::doc::presets::RUNUP_PRESETS;
use crate::doc::runup::{Campbell, Runup, RunupFile};
use crate::error::{Error, ParamError};
use crate::noise::runup::{self, PointResult};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// The names of the run-up presets (`runup-table2`).
#[wasm_bindgen(js_name = runupPresetNames)]
pub fn runup_preset_names() -> Vec<String> {
    crate::doc::presets::names(RUNUP_PRESETS)
        .into_iter()
        .map(String::from)
        .collect()
}

/// The run-up preset's document (JSON text, SI and rpm, with its `notes`).
pub fn runup_preset(name: &str) -> Result<String, WasmError> {
    crate::doc::presets::lookup(RUNUP_PRESETS, name)
        .map(str::to_string)
        .ok_or_else(|| {
            let known = crate::doc::presets::names(RUNUP_PRESETS).join(", ");
            WasmError::other(format!(
                "unknown run-up preset `{name}`; known run-up presets: {known}"
            ))
        })
}

fn parse_runup(json: &str) -> Result<Runup, Error> {
    let f: RunupFile = parse_file(json)?;
    Ok(f.validate()?)
}

#[derive(Serialize)]
struct RunupView {
    rpm: Vec<f64>,
    speeds: Vec<usize>,
    stages: usize,
    orders: Vec<f64>,
    campbell: Campbell,
    runs_per_rpm: u64,
    notes: Option<String>,
}

/// Validates a run-up document: `{ rpm: [..] (the engine speeds, rpm), speeds: [..] (working
/// speeds run, 1-based; empty for one pair), stages (0 for one pair), orders: [..] (engine
/// orders per revolution), campbell: { signal, idler: [speed, stage] | null, samples_per_period,
/// max_frequency_hz, bins }, runs_per_rpm, notes }`. Errors name the field.
pub fn validate_runup(json: &str) -> Result<JsValue, WasmError> {
    let r = parse_runup(json)?;
    to_js(&RunupView {
        rpm: r.rpm().to_vec(),
        speeds: r.speeds().to_vec(),
        stages: r.stages(),
        orders: r.orders(),
        campbell: r.campbell(),
        runs_per_rpm: r.runs_per_rpm(),
        notes: r.notes().map(str::to_string),
    })
}

/// The points of rpm indices `from .. to` (half-open): `[{ index, point: { rpm, period_s,
/// speeds, worst }, campbell: { speed, stage, periods, amplitude } }]`, with `onProgress(done,
/// total)` after each rpm (`false` cancels). Errors name the field, `from` or `to`.
pub fn runup_points(
    json: &str,
    from: u32,
    to: u32,
    on_progress: &js_sys::Function,
) -> Result<JsValue, WasmError> {
    let r = parse_runup(json)?;
    let (mut progress, thrown) = js_progress(on_progress);
    let pts = runup::points(&r, from as usize, to as usize, &mut |done, total| {
        progress(done as u64, total as u64)
    })
    .map_err(|e| thrown.error(e))?;
    to_js(&pts)
}

/// The whole run-up from `chunks` (arrays `runupPoints` returned, any split, any order): the
/// result `rattlelab runup` prints, `{ rpm, points, campbell: { rpm, frequency_hz, amplitude,
/// idlers, signal, unit, window, orders } }`. Every rpm index must be given once; errors name
/// `chunks[i]` or `chunks`.
pub fn merge_runup(json: &str, chunks: &[JsValue]) -> Result<JsValue, WasmError> {
    let r = parse_runup(json)?;
    let list = (chunks.iter().enumerate())
        .map(|(i, c)| {
            serde_wasm_bindgen::from_value::<Vec<PointResult>>(c.clone()).map_err(|e| {
                WasmError::from(ParamError::Parse {
                    path: format!("chunks[{i}]"),
                    message: format!(
                        "not a chunk of run-up points (pass what runupPoints returned): {e}"
                    ),
                })
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let result = runup::merge(&r, list)?;
    to_js(&result)
}
