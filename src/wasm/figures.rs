//! The paper-figure exports: `figurePresets()` and `figurePreset(id)`, one preset per result
//! figure and table of the paper (Table 1, Figs. 4–14, Fig. 17, Table 2), for the page to open
//! in one click. The presets come from the core ([`crate::figures`]); this module only converts
//! them.
//!
//! Each preset is a plain, JSON-compatible object `{ id, figure, title, panel, assumptions,
//! state }`: `panel` is `"single"`, `"bifurcation"`, `"map"`, `"gearbox"` or `"optimisation"`,
//! and `state` is that panel's state document (SI units; see the core module's docs), e.g.
//! `{ scenario, view: { chartPeriods, phaseCoords, spectrumSignal } }` for a single pair, whose
//! `scenario` passes `validateScenario` once stringified, and whose sweeps pass `validateSweep`.

use super::{to_js, WasmError};
use crate::figures::{figure, figures};
use wasm_bindgen::prelude::*;

/// Every figure preset, in the paper's order, as an array of
/// `{ id, figure, title, panel, assumptions, state }` objects.
#[wasm_bindgen(js_name = figurePresets)]
pub fn figure_presets() -> Result<JsValue, WasmError> {
    to_js(&figures())
}

/// The figure preset `id` (`table1`, `fig4`, …, `fig17`, `table2`) as one
/// `{ id, figure, title, panel, assumptions, state }` object; an unknown id is an error whose
/// message lists the known ids.
pub fn figure_preset(id: &str) -> Result<JsValue, WasmError> {
    let f = figure(id).map_err(|e| WasmError::other(e.to_string()))?;
    to_js(&f)
}
