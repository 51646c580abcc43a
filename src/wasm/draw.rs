//! Drawing a chart for JavaScript: on a canvas at a pixel ratio (through [`Scaled`]), or as an SVG
//! document. A chart's data and options are parsed once into a [`Chart`] value that draws on
//! either backend, so each `draw…` export and its `…Svg` twin share their argument checks and
//! their errors.
//!
//! Both need a document: on wasm32 plotters measures text through the DOM.
//!
//! Chart data may also come as typed columns (the chunks `sweepPoints` and `mapCells` return):
//! the readers at the end copy each column into wasm memory in one piece, with errors naming the
//! column's path, so that no JS value per point or impact is read.

use super::WasmError;
use crate::chart::{check_size, ChartError, Scaled};
use crate::error::{Allowed, ParamError};
use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingBackend, IntoDrawingArea};
use wasm_bindgen::JsCast;

/// Smallest and largest pixel ratio accepted (physical px per CSS px).
const PIXEL_RATIO: (f64, f64) = (0.5, 8.0);

/// A chart with its data and options, ready to draw on any plotters backend.
pub(super) trait Chart {
    /// What drawing returns: the plotting frames, or for the gearbox totals its bars and frames.
    type Drawn;

    /// Draws the chart on `area` (logical pixels).
    fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<Self::Drawn, ChartError>;
}

/// A chart drawn with the chart options (`range`, `caption`) of its `opts` argument.
pub(super) trait ChartWith {
    /// What drawing returns.
    type Drawn;

    /// Draws the chart on `area` (logical pixels) with `opts`.
    fn draw_with<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        opts: &crate::chart::ChartOptions,
    ) -> Result<Self::Drawn, ChartError>;
}

/// A [`ChartWith`] and its options, parsed from the export's `opts` argument.
pub(super) struct Opted<C> {
    chart: C,
    opts: crate::chart::ChartOptions,
}

impl<C: ChartWith> Opted<C> {
    /// `chart` with the options `opts` (JS `opts`: `range` and `caption`; errors name the key).
    pub(super) fn new(chart: C, opts: &wasm_bindgen::JsValue) -> Result<Self, WasmError> {
        let o = super::args::chart_opts(opts, &super::args::COMMON_OPTS)?;
        Ok(Opted {
            chart,
            opts: o.chart(),
        })
    }
}

impl<C: ChartWith> Chart for Opted<C> {
    type Drawn = C::Drawn;
    fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<Self::Drawn, ChartError> {
        self.chart.draw_with(area, &self.opts)
    }
}

/// The pixel ratio argument: 1 when absent, else a finite number from 0.5 to 8.
fn pixel_ratio(ratio: Option<f64>) -> Result<f64, WasmError> {
    let r = ratio.unwrap_or(1.0);
    if r.is_finite() && (PIXEL_RATIO.0..=PIXEL_RATIO.1).contains(&r) {
        return Ok(r);
    }
    Err(ParamError::OutOfRange {
        field: "pixelRatio".into(),
        value: r,
        allowed: Allowed::words(format!(
            "a finite number from {} to {} (canvas px per CSS px)",
            PIXEL_RATIO.0, PIXEL_RATIO.1
        ))
        .with_lower(PIXEL_RATIO.0, true, "")
        .with_upper(PIXEL_RATIO.1, true, ""),
    }
    .into())
}

/// A chart-data error about the data argument `arg` (`series`, `data`, …) as a parameter error at
/// that argument, so that its message begins with the argument's name: `series.t: must be …`
/// for a message about `series.t`, `data: not bifurcation data …` otherwise.
pub(super) fn named(e: ChartError, arg: &str) -> WasmError {
    let ChartError::Data(m) = e else {
        return e.into();
    };
    let (path, message) = if let Some(rest) = m.strip_prefix(&format!("{arg}: ")) {
        (arg.to_string(), rest.to_string())
    } else if m.starts_with(&format!("{arg}.")) {
        let (p, rest) = m.split_once(' ').unwrap_or((&m, ""));
        (p.to_string(), rest.to_string())
    } else {
        (arg.to_string(), m)
    };
    ParamError::Parse { path, message }.into()
}

/// A chart-data error about design B's data `opts.b`, read by the reader of the data argument
/// `arg` (whose messages name `arg`): as [`named`] at `opts.b`, the message's `arg` renamed.
pub(super) fn named_b(e: ChartError, arg: &str) -> WasmError {
    let e = match e {
        ChartError::Data(m) => ChartError::Data(match m.strip_prefix(arg) {
            Some(rest) if rest.starts_with(['.', ':', ' ', '[']) => format!("opts.b{rest}"),
            _ => format!("opts.b: {m}"),
        }),
        e => e,
    };
    named(e, "opts.b")
}

/// The frames a chart drew as a JS array, with the extra properties `extra` set on the array
/// itself (so `frames[0]` stays the first frame and `frames.view` says, for example, which view
/// was drawn).
pub(super) fn frames_with(
    frames: &[crate::chart::PlotFrame],
    extra: &[(&str, wasm_bindgen::JsValue)],
) -> Result<wasm_bindgen::JsValue, WasmError> {
    let v = super::to_js(frames)?;
    for (k, x) in extra {
        js_sys::Reflect::set(&v, &wasm_bindgen::JsValue::from_str(k), x)
            .map_err(|_| WasmError::other(format!("cannot set {k} on the frames")))?;
    }
    Ok(v)
}

/// The error of every chart export called where there is no document (a worker, Node).
pub(super) fn needs_document(name: &str) -> Result<(), WasmError> {
    if super::has_body() {
        Ok(())
    } else {
        Err(WasmError::other(format!(
            "{name} needs a document with a <body> to measure text: \
             call it on the page's main thread, not in a worker or Node"
        )))
    }
}

/// Draws `chart` on `canvas`, whose pixel size is its CSS size × `pixel_ratio` (default 1): the
/// chart is laid out on the canvas size divided by the ratio (CSS px) and drawn through
/// [`Scaled`], so what it returns is in CSS px. `name` is the export's JS name, for messages.
pub(super) fn on_canvas<C: Chart>(
    name: &str,
    canvas: web_sys::HtmlCanvasElement,
    pixel_ratio: Option<f64>,
    chart: &C,
) -> Result<C::Drawn, WasmError> {
    let ratio = self::pixel_ratio(pixel_ratio)?;
    needs_document(name)?;
    let backend = plotters_canvas::CanvasBackend::with_canvas_object(canvas).ok_or_else(|| {
        WasmError::other(format!(
            "{name}: the canvas has no 2d context (is it used for WebGL?)"
        ))
    })?;
    let root = Scaled::new(backend, ratio).into_drawing_area();
    let drawn = chart.draw(&root)?;
    root.present()
        .map_err(|e| ChartError::Backend(e.to_string()))?;
    Ok(drawn)
}

/// `chart` as an SVG document of `width` × `height` px (each from 1 to 20 000, and at least the
/// chart's own minimum). `name` is the export's JS name, for messages.
pub(super) fn to_svg<C: Chart>(
    name: &str,
    width: u32,
    height: u32,
    chart: &C,
) -> Result<String, WasmError> {
    needs_document(name)?;
    check_size((width, height), (1, 1))?;
    let mut svg = String::new();
    {
        let root =
            plotters_svg::SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        chart.draw(&root)?;
        root.present()
            .map_err(|e| ChartError::Backend(e.to_string()))?;
    }
    Ok(svg)
}

// ------------------------------------------------------------------ typed columns in

/// A data error at `path` (`data.branches[0].columns[2].value`): its message begins with the path.
pub(super) fn bad_column(path: &str, message: impl Into<String>) -> WasmError {
    ParamError::Parse {
        path: path.to_string(),
        message: message.into(),
    }
    .into()
}

/// `obj[key]`, any value (`undefined` when absent; a throwing getter is an error at the path).
pub(super) fn field(
    obj: &wasm_bindgen::JsValue,
    key: &str,
    path: &str,
) -> Result<wasm_bindgen::JsValue, WasmError> {
    js_sys::Reflect::get(obj, &wasm_bindgen::JsValue::from_str(key))
        .map_err(|_| bad_column(&format!("{path}.{key}"), "cannot be read"))
}

/// `obj[key]` as the typed array `T` (named `what` in the error), at `path.key`.
fn typed<T: wasm_bindgen::JsCast>(
    obj: &wasm_bindgen::JsValue,
    key: &str,
    path: &str,
    what: &str,
) -> Result<T, WasmError> {
    let v = field(obj, key, path)?;
    v.dyn_into::<T>()
        .map_err(|_| bad_column(&format!("{path}.{key}"), format!("must be a {what}")))
}

/// The `Float64Array` column `obj[key]`, copied into wasm memory (one copy, no JS value per entry).
pub(super) fn column_f64(
    obj: &wasm_bindgen::JsValue,
    key: &str,
    path: &str,
) -> Result<Vec<f64>, WasmError> {
    Ok(typed::<js_sys::Float64Array>(obj, key, path, "Float64Array")?.to_vec())
}

/// The `Uint32Array` column `obj[key]`.
pub(super) fn column_u32(
    obj: &wasm_bindgen::JsValue,
    key: &str,
    path: &str,
) -> Result<Vec<u32>, WasmError> {
    Ok(typed::<js_sys::Uint32Array>(obj, key, path, "Uint32Array")?.to_vec())
}

/// The `Uint8Array` column `obj[key]`.
pub(super) fn column_u8(
    obj: &wasm_bindgen::JsValue,
    key: &str,
    path: &str,
) -> Result<Vec<u8>, WasmError> {
    Ok(typed::<js_sys::Uint8Array>(obj, key, path, "Uint8Array")?.to_vec())
}

/// The elements of the array `v` (at `path`): the chunks of a typed chart data argument.
pub(super) fn chunks(
    v: &wasm_bindgen::JsValue,
    path: &str,
) -> Result<Vec<wasm_bindgen::JsValue>, WasmError> {
    if !js_sys::Array::is_array(v) {
        return Err(bad_column(
            path,
            "must be an array of chunks (the typed columns the batch export returned)",
        ));
    }
    Ok(v.unchecked_ref::<js_sys::Array>().iter().collect())
}

/// The motion class names of a motion-columns object (`motion.classes`, code → name) and its
/// `class` codes, each code checked against the names (at `path.class`).
pub(super) fn column_classes(
    motion: &wasm_bindgen::JsValue,
    path: &str,
    count: usize,
) -> Result<Vec<String>, WasmError> {
    let names = field(motion, "classes", path)?;
    let list = chunks(&names, &format!("{path}.classes")).map_err(|_| {
        bad_column(
            &format!("{path}.classes"),
            "must be an array of class names",
        )
    })?;
    let names: Vec<String> = list
        .iter()
        .enumerate()
        .map(|(i, n)| {
            n.as_string()
                .ok_or_else(|| bad_column(&format!("{path}.classes[{i}]"), "must be a string"))
        })
        .collect::<Result<_, _>>()?;
    let codes = column_u8(motion, "class", path)?;
    if codes.len() != count {
        return Err(bad_column(
            &format!("{path}.class"),
            format!(
                "must hold {count} entries, one per entry of the chunk (got {})",
                codes.len()
            ),
        ));
    }
    codes
        .iter()
        .enumerate()
        .map(|(k, &c)| {
            names.get(usize::from(c)).cloned().ok_or_else(|| {
                bad_column(
                    &format!("{path}.class[{k}]"),
                    format!("must be a code below {} (got {c})", names.len()),
                )
            })
        })
        .collect()
}

/// Checks that the column `name` of a chunk at `path` holds `want` entries.
pub(super) fn check_count(
    path: &str,
    name: &str,
    got: usize,
    want: usize,
) -> Result<(), WasmError> {
    if got == want {
        return Ok(());
    }
    Err(bad_column(
        &format!("{path}.{name}"),
        format!("must hold {want} entries (got {got})"),
    ))
}
