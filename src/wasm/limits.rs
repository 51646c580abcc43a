//! The work limits across the JS boundary: `workLimits()` lists every documented limit
//! (docs/formats.md, "Limits") so that the page can show them before Run, and
//! `estimateWork(json)` gives a scenario document's work estimate against the one-run limit.

use super::{to_js, WasmError};
use crate::doc::limits::{estimate_json, limits};
use crate::error::ErrorDetail;
use wasm_bindgen::prelude::*;

/// Every documented limit as an array of `{ key, field, value, unit, text }`: `field` the
/// document path, option or argument it bounds, `value` the bound in `unit` (`""` for a count).
#[wasm_bindgen(js_name = workLimits)]
pub fn work_limits() -> Result<JsValue, WasmError> {
    to_js(&limits())
}

/// The work estimate of a scenario document (JSON text):
/// `{ segments_per_period, periods, harmonics, search_cells, work, limit, fits }`, work and limit
/// in harmonic evaluations. Throws (with `detail`) when the document is invalid for any other
/// reason than the work limit, or when `json` is not a string; a run over the limit gives
/// `fits: false`.
#[wasm_bindgen(js_name = estimateWork)]
pub fn estimate_work(json: JsValue) -> Result<JsValue, WasmError> {
    let Some(text) = json.as_string() else {
        let kind = json.js_typeof().as_string().unwrap_or_default();
        let mut detail =
            ErrorDetail::other(format!("json must be a string of JSON text (got {kind})"));
        detail.path = Some("json".into());
        return Err(WasmError::from_detail(&detail));
    };
    to_js(&estimate_json(&text)?)
}
