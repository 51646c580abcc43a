//! The periodic-orbit exports (docs/model.md section 3, "Periodic orbits and continuation"):
//! basins of attraction computed by row ranges (one per page worker) and merged exactly, and the
//! charts of continued branches (multipliers) and of basins, on a canvas or as SVG. The exports
//! themselves are in `edge.rs`.
//!
//! A basins chunk crosses `postMessage` as typed arrays: per cell its period (`Uint32Array`, 0
//! when not periodic), impacts per period (`Float64Array`), sticking (`Uint8Array`), and its
//! strobe cycle and impacts packed with offsets (`cycle_offsets[k] .. cycle_offsets[k + 1]` in
//! `z`, `z_dot`, `contact`; `impact_offsets` into `intensities`).

use super::draw::{chart_with, draw_opted, named, svg_opted};
use super::{js_progress, to_js, ThrownSlot, WasmError};
use crate::chart::axis_display;
use crate::chart::basins::{draw_basins_with, BasinsData};
use crate::chart::multipliers::{draw_multipliers_with, MultipliersData};
use crate::chart::ChartError;
use crate::doc::continuation::Continuation;
use crate::doc::parse_file;
use crate::doc::presets::{BASINS_PRESETS, CONTINUATION_PRESETS};
use crate::error::{Error, ParamError};
use crate::orbit::basins::{self, Basins, BasinsChunk, BasinsFile, CellOutcome};
use crate::orbit::continuation::{self, ContinuationFile, Progress};
use js_sys::{Float64Array, Reflect, Uint32Array, Uint8Array};
use serde::Serialize;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// A preset of `list` by name, or an error listing the known ones (`what`: `continuation`).
fn preset_of(
    list: &[(&'static str, &'static str)],
    name: &str,
    what: &str,
) -> Result<String, WasmError> {
    crate::doc::presets::lookup(list, name)
        .map(str::to_string)
        .ok_or_else(|| {
            let known = crate::doc::presets::names(list).join(", ");
            WasmError::other(format!(
                "unknown {what} preset `{name}`; known {what} presets: {known}"
            ))
        })
}

/// The names of the continuation presets (`continue-bouncing-ball`).
#[wasm_bindgen(js_name = continuationPresetNames)]
pub fn continuation_preset_names() -> Vec<String> {
    crate::doc::presets::names(CONTINUATION_PRESETS)
        .into_iter()
        .map(String::from)
        .collect()
}

/// The continuation preset's document (JSON text, SI, with its `notes`).
pub fn continuation_preset(name: &str) -> Result<String, WasmError> {
    preset_of(CONTINUATION_PRESETS, name, "continuation")
}

/// The names of the basins presets (`basins-bouncing-ball`).
#[wasm_bindgen(js_name = basinsPresetNames)]
pub fn basins_preset_names() -> Vec<String> {
    crate::doc::presets::names(BASINS_PRESETS)
        .into_iter()
        .map(String::from)
        .collect()
}

/// The basins preset's document (JSON text, SI, with its `notes`).
pub fn basins_preset(name: &str) -> Result<String, WasmError> {
    preset_of(BASINS_PRESETS, name, "basins")
}

fn parse_continuation(json: &str) -> Result<Continuation, Error> {
    let f: ContinuationFile = parse_file(json)?;
    Ok(f.validate()?)
}

#[derive(Serialize)]
struct ContinuationView {
    parameter: String,
    unit: &'static str,
    display: crate::chart::AxisDisplay,
    from: f64,
    to: f64,
    period: u32,
    max_points: u32,
    switch_branches: bool,
    step: [f64; 3],
    notes: Option<String>,
    base: crate::doc::scenario::ScenarioFile,
}

/// Validates a continuation document (`{ scenario, parameter, from, to, period?, initial?,
/// step?, max_points?, switch_branches?, run? }`, SI): `{ parameter (path), unit (SI), display:
/// { label, unit, scale }, from, to, period, max_points, switch_branches, step: [initial, min,
/// max] (fractions of |to − from|), notes, base (the normalised scenario) }`. Errors name the
/// field.
pub fn validate_continuation(json: &str) -> Result<JsValue, WasmError> {
    let c = parse_continuation(json)?;
    let p = c.parameter();
    let steps = c.steps();
    to_js(&ContinuationView {
        parameter: p.path(),
        unit: p.unit(),
        display: axis_display(&p.path()),
        from: c.from(),
        to: c.to(),
        period: c.period(),
        max_points: c.max_points(),
        switch_branches: c.switch_branches(),
        step: [steps.initial, steps.min, steps.max],
        notes: c.notes().map(str::to_string),
        base: c.base().to_file(),
    })
}

/// Continues the document's period-n orbit from `from` to `to` (the result `rattlelab continue`
/// prints: `{ parameter, unit, branches: [{ period, origin, points: [{ value, z, z_dot,
/// impacts_per_period, multipliers, stable, sticks, intensities, x }], termination }],
/// bifurcations: [{ kind, value, period, branch, z, z_dot, multipliers }], termination,
/// evaluations, warnings }`, SI). `onProgress({ points, fraction, branches })` after every
/// point; returning `false` (or throwing) cancels with an error.
pub fn continue_orbits(json: &str, on_progress: &js_sys::Function) -> Result<JsValue, WasmError> {
    let c = parse_continuation(json)?;
    let thrown = ThrownSlot::default();
    let serializer = serde_wasm_bindgen::Serializer::json_compatible();
    let result = continuation::run(&c, &mut |p: Progress| {
        let arg = p.serialize(&serializer).unwrap_or(JsValue::NULL);
        match on_progress.call1(&JsValue::NULL, &arg) {
            Ok(v) => v.as_bool() != Some(false),
            Err(exception) => {
                thrown.set(&exception);
                false
            }
        }
    })
    .map_err(|e| thrown.error(e))?;
    to_js(&result)
}

/// The multipliers chart of a continuation result.
struct MultipliersChart(MultipliersData);
/// The basins chart of a basins result.
struct BasinsChart(BasinsData);

chart_with! {
    MultipliersChart => draw_multipliers_with,
    BasinsChart => draw_basins_with,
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
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    let c = multipliers_chart(data)?;
    draw_opted("drawMultipliers", canvas, pixel_ratio, c, &opts)
}

/// The multipliers chart as an SVG document (text) of `width` × `height` px; arguments and
/// errors as `drawMultipliers`.
pub fn multipliers_svg_js(
    data: JsValue,
    width: u32,
    height: u32,
    opts: JsValue,
) -> Result<String, WasmError> {
    svg_opted(
        "multipliersSvg",
        width,
        height,
        multipliers_chart(data)?,
        &opts,
    )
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
    opts: JsValue,
) -> Result<JsValue, WasmError> {
    let c = basins_chart(data)?;
    draw_opted("drawBasins", canvas, pixel_ratio, c, &opts)
}

/// The basins chart as an SVG document (text) of `width` × `height` px; arguments and errors as
/// `drawBasins`.
pub fn basins_svg_js(
    data: JsValue,
    width: u32,
    height: u32,
    opts: JsValue,
) -> Result<String, WasmError> {
    svg_opted("basinsSvg", width, height, basins_chart(data)?, &opts)
}

fn parse_basins(json: &str) -> Result<Basins, Error> {
    let f: BasinsFile = parse_file(json)?;
    Ok(f.validate()?)
}

#[derive(Serialize)]
struct BasinsView<'a> {
    z: &'a [f64],
    z_dot: &'a [f64],
    rows: usize,
    cells: usize,
    transient: u32,
    record: u32,
    max_period: u32,
    notes: Option<&'a str>,
}

/// The basins document's grid with its defaults filled in: `{ z (m), z_dot (m/s), rows (z_dot
/// values), cells, transient, record, max_period, notes }`. Errors name the field (`z.steps`,
/// `z_dot.from`, …).
pub fn validate_basins(json: &str) -> Result<JsValue, WasmError> {
    let b = parse_basins(json)?;
    to_js(&BasinsView {
        z: b.z(),
        z_dot: b.z_dot(),
        rows: b.rows(),
        cells: b.cells(),
        transient: b.transient(),
        record: b.record(),
        max_period: b.max_period(),
        notes: b.notes(),
    })
}

/// Rows `fromRow .. toRow` (ż₀ indices, `toRow` exclusive) of a basins document, each cell run
/// and classified by its strobe cycle: `{ from_row, to_row, period: Uint32Array (0 = not
/// periodic), impacts_per_period: Float64Array, sticks: Uint8Array (0/1), cycle_offsets:
/// Uint32Array (cells + 1), z: Float64Array (m), z_dot: Float64Array (m/s), contact: Uint8Array,
/// impact_offsets: Uint32Array (cells + 1), intensities: Float64Array (N·s) }` (the module docs).
/// `onProgress(done, total)` counts the range's cells; returning `false` (or throwing) cancels.
pub fn basins_rows(
    json: &str,
    from_row: u32,
    to_row: u32,
    on_progress: &js_sys::Function,
) -> Result<JsValue, WasmError> {
    let b = parse_basins(json)?;
    let (mut progress, thrown) = js_progress(on_progress);
    let chunk = basins::rows(&b, from_row, to_row, &mut |done, total| {
        progress(done as u64, total as u64)
    })
    .map_err(|e| thrown.error(e))?;
    pack(&chunk)
}

/// Sets `key` of `obj` to `value` (a fresh object: cannot fail).
fn set(obj: &js_sys::Object, key: &str, value: &JsValue) {
    let _ = Reflect::set(obj, &JsValue::from_str(key), value);
}

fn pack(chunk: &BasinsChunk) -> Result<JsValue, WasmError> {
    let (mut period, mut ipp, mut sticks) = (Vec::new(), Vec::new(), Vec::new());
    let (mut cyc, mut z, mut v, mut contact) = (vec![0u32], Vec::new(), Vec::new(), Vec::new());
    let (mut imp, mut intensities) = (vec![0u32], Vec::new());
    for c in &chunk.cells {
        period.push(c.period.unwrap_or(0));
        ipp.push(c.impacts_per_period);
        sticks.push(u8::from(c.sticks));
        z.extend_from_slice(&c.z);
        v.extend_from_slice(&c.z_dot);
        contact.extend(c.contact.iter().map(|&b| u8::from(b)));
        cyc.push(z.len() as u32);
        intensities.extend_from_slice(&c.intensities);
        imp.push(intensities.len() as u32);
    }
    let o = js_sys::Object::new();
    set(&o, "from_row", &JsValue::from(chunk.from_row));
    set(&o, "to_row", &JsValue::from(chunk.to_row));
    set(&o, "period", &Uint32Array::from(&period[..]).into());
    set(
        &o,
        "impacts_per_period",
        &Float64Array::from(&ipp[..]).into(),
    );
    set(&o, "sticks", &Uint8Array::from(&sticks[..]).into());
    set(&o, "cycle_offsets", &Uint32Array::from(&cyc[..]).into());
    set(&o, "z", &Float64Array::from(&z[..]).into());
    set(&o, "z_dot", &Float64Array::from(&v[..]).into());
    set(&o, "contact", &Uint8Array::from(&contact[..]).into());
    set(&o, "impact_offsets", &Uint32Array::from(&imp[..]).into());
    set(
        &o,
        "intensities",
        &Float64Array::from(&intensities[..]).into(),
    );
    Ok(o.into())
}

/// A chunk's field `key`, a typed array of type `T`; the error names `chunks[i].key`.
fn field<T: JsCast>(chunk: &JsValue, i: usize, key: &str, what: &str) -> Result<T, WasmError> {
    let path = format!("chunks[{i}].{key}");
    Reflect::get(chunk, &JsValue::from_str(key))
        .ok()
        .and_then(|v| v.dyn_into::<T>().ok())
        .ok_or_else(|| {
            ParamError::Parse {
                path,
                message: format!("must be a {what} (as basinsRows returns it)"),
            }
            .into()
        })
}

fn bad_chunk(i: usize, message: &str) -> WasmError {
    ParamError::Parse {
        path: format!("chunks[{i}]"),
        message: message.into(),
    }
    .into()
}

/// One chunk as `basinsRows` made it, back into the core's form (lengths checked).
fn unpack(chunk: &JsValue, i: usize, nz: usize) -> Result<BasinsChunk, WasmError> {
    let row = |key: &str| -> Result<u32, WasmError> {
        Reflect::get(chunk, &JsValue::from_str(key))
            .ok()
            .and_then(|v| v.as_f64())
            .filter(|x| x.fract() == 0.0 && *x >= 0.0 && *x <= f64::from(u32::MAX))
            .map(|x| x as u32)
            .ok_or_else(|| bad_chunk(i, &format!("{key} must be a whole number")))
    };
    let (from_row, to_row) = (row("from_row")?, row("to_row")?);
    let period = field::<Uint32Array>(chunk, i, "period", "Uint32Array")?.to_vec();
    let ipp = field::<Float64Array>(chunk, i, "impacts_per_period", "Float64Array")?.to_vec();
    let sticks = field::<Uint8Array>(chunk, i, "sticks", "Uint8Array")?.to_vec();
    let cyc = field::<Uint32Array>(chunk, i, "cycle_offsets", "Uint32Array")?.to_vec();
    let z = field::<Float64Array>(chunk, i, "z", "Float64Array")?.to_vec();
    let v = field::<Float64Array>(chunk, i, "z_dot", "Float64Array")?.to_vec();
    let contact = field::<Uint8Array>(chunk, i, "contact", "Uint8Array")?.to_vec();
    let imp = field::<Uint32Array>(chunk, i, "impact_offsets", "Uint32Array")?.to_vec();
    let intensities = field::<Float64Array>(chunk, i, "intensities", "Float64Array")?.to_vec();
    let n = (to_row.saturating_sub(from_row) as usize) * nz;
    let ordered = |o: &[u32], len: usize| {
        o.len() == n + 1 && o[0] == 0 && o[n] as usize == len && o.windows(2).all(|w| w[0] <= w[1])
    };
    let lengths = [period.len(), ipp.len(), sticks.len()]
        .iter()
        .all(|&l| l == n)
        && z.len() == v.len()
        && z.len() == contact.len()
        && ordered(&cyc, z.len())
        && ordered(&imp, intensities.len());
    if to_row <= from_row || !lengths {
        return Err(bad_chunk(
            i,
            "its arrays do not hold (to_row − from_row) × z.len() cells as basinsRows made them",
        ));
    }
    let cells = (0..n)
        .map(|k| {
            let (a, b) = (cyc[k] as usize, cyc[k + 1] as usize);
            let (p, q) = (imp[k] as usize, imp[k + 1] as usize);
            CellOutcome {
                period: (period[k] > 0).then_some(period[k]),
                z: z[a..b].to_vec(),
                z_dot: v[a..b].to_vec(),
                contact: contact[a..b].iter().map(|&c| c != 0).collect(),
                impacts_per_period: ipp[k],
                sticks: sticks[k] != 0,
                intensities: intensities[p..q].to_vec(),
            }
        })
        .collect();
    Ok(BasinsChunk {
        from_row,
        to_row,
        cells,
    })
}

/// Assembles chunks of a basins document (as `basinsRows` returns them, any order, each row at
/// most once) into the result `rattlelab basins` gives (`{ z, z_dot, cells, attractors,
/// not_periodic_index, not_periodic_cells, transient, record, max_period }`), exact for any
/// split, plus `pending_cells` and `complete`. Rows no chunk holds (a cancelled run) are `null`
/// in `cells`; the attractors are those of the cells computed (a cell that is not periodic does
/// not change them), so a partial grid shows what it has.
pub fn merge_basins(json: &str, chunks: &[JsValue]) -> Result<JsValue, WasmError> {
    let b = parse_basins(json)?;
    let nz = b.z().len();
    let mut list = chunks
        .iter()
        .enumerate()
        .map(|(i, c)| unpack(c, i, nz))
        .collect::<Result<Vec<_>, _>>()?;
    let rows = b.rows() as u32;
    let mut covered = vec![false; rows as usize];
    for (i, c) in list.iter().enumerate() {
        if c.to_row > rows {
            return Err(bad_chunk(i, "its rows are not rows of the document's grid"));
        }
        for r in c.from_row..c.to_row {
            if std::mem::replace(&mut covered[r as usize], true) {
                return Err(bad_chunk(i, "holds a row another chunk holds"));
            }
        }
    }
    // Missing rows: cells that are not periodic, which change no attractor; shown as null.
    let blank = CellOutcome {
        period: None,
        z: vec![],
        z_dot: vec![],
        contact: vec![],
        impacts_per_period: 0.0,
        sticks: false,
        intensities: vec![],
    };
    let mut pending = 0usize;
    for r in (0..rows).filter(|&r| !covered[r as usize]) {
        pending += nz;
        list.push(BasinsChunk {
            from_row: r,
            to_row: r + 1,
            cells: vec![blank.clone(); nz],
        });
    }
    let result = basins::merge(&b, &list)?;
    let mut value = serde_json::to_value(&result)
        .map_err(|e| WasmError::other(format!("cannot convert the basins result: {e}")))?;
    let cells: Vec<Option<u32>> = result
        .cells
        .iter()
        .enumerate()
        .map(|(k, &c)| covered[k / nz].then_some(c))
        .collect();
    value["cells"] = serde_json::json!(cells);
    value["not_periodic_cells"] = serde_json::json!(result.not_periodic_cells as usize - pending);
    value["pending_cells"] = serde_json::json!(pending);
    value["complete"] = serde_json::json!(pending == 0);
    to_js(&value)
}
