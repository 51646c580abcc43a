//! The work limits across the JS boundary: `workLimits()` lists every documented limit
//! (docs/formats.md, "Limits") so that the page can show them before Run, and
//! `estimateWork(json)` gives a scenario document's work estimate against the one-run limit.

use super::{to_js, WasmError};
use crate::doc::limits::{estimate_json, limits};
use wasm_bindgen::prelude::*;

/// Every documented limit as an array of `{ key, field, value, unit, text }`: `field` the
/// document path, option or argument it bounds, `value` the bound in `unit` (`""` for a count).
#[wasm_bindgen(js_name = workLimits)]
pub fn work_limits() -> Result<JsValue, WasmError> {
    to_js(&limits())
}

/// The work estimate of a scenario document (JSON text):
/// `{ segments_per_period, periods, harmonics, search_cells, work, limit, fits }`, work and limit
/// in harmonic evaluations. Errs (with `detail`) when the document is invalid for any other
/// reason than the work limit; a run over the limit gives `fits: false`. JS `estimateWork(json)`
/// is in [`super::edge`], which checks that `json` is a string.
pub fn estimate_work(json: &str) -> Result<JsValue, WasmError> {
    to_js(&estimate_json(json)?)
}
