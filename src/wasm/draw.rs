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

/// Implements [`ChartWith`] for each newtype `$chart` around a chart's data, drawn by the chart
/// module's `$draw(area, &data, opts)`, which returns the plotting frames (CSS px).
macro_rules! chart_with {
    ($($chart:ty => $draw:path),+ $(,)?) => {$(
        impl $crate::wasm::draw::ChartWith for $chart {
            type Drawn = Vec<$crate::chart::PlotFrame>;
            fn draw_with<DB: plotters::prelude::DrawingBackend>(
                &self,
                area: &plotters::prelude::DrawingArea<DB, plotters::coord::Shift>,
                opts: &$crate::chart::ChartOptions,
            ) -> Result<Self::Drawn, $crate::chart::ChartError> {
                $draw(area, &self.0, opts)
            }
        }
    )+};
}
pub(super) use chart_with;

/// Draws `chart` with the chart options of the export's `opts` on `canvas` (as [`on_canvas`]);
/// returns what it drew as a JS value. `name` is the export's JS name, for messages.
pub(super) fn draw_opted<C: ChartWith>(
    name: &str,
    canvas: web_sys::HtmlCanvasElement,
    pixel_ratio: Option<f64>,
    chart: C,
    opts: &wasm_bindgen::JsValue,
) -> Result<wasm_bindgen::JsValue, WasmError>
where
    C::Drawn: serde::Serialize,
{
    super::to_js(&on_canvas(
        name,
        canvas,
        pixel_ratio,
        &Opted::new(chart, opts)?,
    )?)
}

/// `chart` with the chart options of the export's `opts` as an SVG document (as [`to_svg`]).
pub(super) fn svg_opted<C: ChartWith>(
    name: &str,
    width: u32,
    height: u32,
    chart: C,
    opts: &wasm_bindgen::JsValue,
) -> Result<String, WasmError> {
    to_svg(name, width, height, &Opted::new(chart, opts)?)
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
/// [`Scaled`], so what it returns is in CSS px; small opaque rectangles (point-cloud marks) go
/// to the pixels in batches ([`Batched`]). `name` is the export's JS name, for messages.
pub(super) fn on_canvas<C: Chart>(
    name: &str,
    canvas: web_sys::HtmlCanvasElement,
    pixel_ratio: Option<f64>,
    chart: &C,
) -> Result<C::Drawn, WasmError> {
    let ratio = self::pixel_ratio(pixel_ratio)?;
    needs_document(name)?;
    let no_context = || {
        WasmError::other(format!(
            "{name}: the canvas has no 2d context (is it used for WebGL?)"
        ))
    };
    let context = canvas
        .get_context("2d")
        .ok()
        .flatten()
        .and_then(|c| c.dyn_into::<web_sys::CanvasRenderingContext2d>().ok())
        .ok_or_else(no_context)?;
    let backend =
        plotters_canvas::CanvasBackend::with_canvas_object(canvas).ok_or_else(no_context)?;
    let root = Scaled::new(Batched::new(backend, context), ratio).into_drawing_area();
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

// ------------------------------------------------------------------ batched pixels

/// Largest filled rectangle (physical px²) that [`Batched`] gathers: the marks of point clouds
/// (2 × 2 CSS px at up to 8 physical px per CSS px is 256); backgrounds and bars go to the
/// canvas at once.
const BATCH_MAX_AREA: i64 = 256;

/// Rectangles [`Batched`] gathers before it writes them anyway (bounds its memory).
const BATCH_MAX_RECTS: usize = 1 << 18;

/// The error of [`Batched`]: the canvas backend's, or a failed pixel read or write, in words.
#[derive(Debug)]
pub(super) struct BatchError(String);

impl std::fmt::Display for BatchError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "canvas error: {}", self.0)
    }
}

impl std::error::Error for BatchError {}

/// The canvas backend's error as [`Batched`]'s.
fn lift(
    e: plotters_backend::DrawingErrorKind<
        <plotters_canvas::CanvasBackend as DrawingBackend>::ErrorType,
    >,
) -> plotters_backend::DrawingErrorKind<BatchError> {
    use plotters_backend::DrawingErrorKind as K;
    match e {
        K::DrawingError(c) => K::DrawingError(BatchError(c.to_string())),
        K::FontError(f) => K::FontError(f),
    }
}

/// A rectangle [`Batched`] gathered, `(x0, y0, x1, y1, rgb)`: pixels `x0 ≤ x < x1`, `y0 ≤ y < y1`.
type Gathered = (i32, i32, i32, i32, (u8, u8, u8));

/// The canvas backend with its small opaque filled rectangles gathered and written as pixels:
/// per run of them, one transparent image of their bounding box with the rectangles' pixels set,
/// laid over the canvas by one `drawImage` (through a scratch canvas), instead of a `fillStyle`
/// string and a `fillRect` call each (a 2000-value bifurcation
/// diagram draws some 50 000 marks: through `fillRect` that alone was a 75 ms task). Any other
/// drawing writes the gathered rectangles first, so the order of everything drawn is kept; and
/// an opaque `fillRect` at whole pixel coordinates (plotters' coordinates are whole pixels, and
/// the context has no transform) sets exactly the pixels `[x0, x1) × [y0, y1)` to its colour,
/// which is what the batch's opaque pixels do when drawn at whole pixels (its transparent ones
/// leave the canvas as it was): the picture is the same, pixel for pixel.
pub(super) struct Batched {
    inner: plotters_canvas::CanvasBackend,
    context: web_sys::CanvasRenderingContext2d,
    pending: Vec<Gathered>,
    /// A canvas and its context to compose the batches on.
    scratch: Option<(
        web_sys::HtmlCanvasElement,
        web_sys::CanvasRenderingContext2d,
    )>,
}

impl Batched {
    /// `inner`, drawing on the canvas whose 2d context is `context`.
    pub(super) fn new(
        inner: plotters_canvas::CanvasBackend,
        context: web_sys::CanvasRenderingContext2d,
    ) -> Self {
        Batched {
            inner,
            context,
            pending: Vec::new(),
            scratch: None,
        }
    }

    /// Writes the gathered rectangles into the canvas pixels.
    fn flush(&mut self) -> Result<(), plotters_backend::DrawingErrorKind<BatchError>> {
        if self.pending.is_empty() {
            return Ok(());
        }
        let (w, h) = self.inner.get_size();
        let (w, h) = (w as i32, h as i32);
        let mut b = (i32::MAX, i32::MAX, i32::MIN, i32::MIN);
        for &(x0, y0, x1, y1, _) in &self.pending {
            b = (b.0.min(x0), b.1.min(y0), b.2.max(x1), b.3.max(y1));
        }
        let (bx0, by0, bx1, by1) = (b.0.max(0), b.1.max(0), b.2.min(w), b.3.min(h));
        let rects = std::mem::take(&mut self.pending);
        if bx1 <= bx0 || by1 <= by0 {
            return Ok(());
        }
        let failed = |what: &str, e: wasm_bindgen::JsValue| {
            plotters_backend::DrawingErrorKind::DrawingError(BatchError(format!(
                "{what}: {}",
                e.as_string().unwrap_or_else(|| format!("{e:?}"))
            )))
        };
        let (bw, bh) = ((bx1 - bx0) as usize, (by1 - by0) as usize);
        // The rectangles on a transparent image of their bounding box, laid over the canvas
        // with drawImage at whole pixels: an opaque pixel replaces the canvas's exactly, a
        // transparent one leaves it (no read back of the canvas).
        let mut data = vec![0u8; bw * bh * 4];
        for (x0, y0, x1, y1, (r, g, bl)) in rects {
            let (x0, x1) = ((x0.max(bx0) - bx0) as usize, (x1.min(bx1) - bx0) as usize);
            let (y0, y1) = ((y0.max(by0) - by0) as usize, (y1.min(by1) - by0) as usize);
            for y in y0..y1 {
                for px in data[(y * bw + x0) * 4..(y * bw + x1.max(x0)) * 4].chunks_exact_mut(4) {
                    px.copy_from_slice(&[r, g, bl, 255]);
                }
            }
        }
        let image = web_sys::ImageData::new_with_u8_clamped_array_and_sh(
            wasm_bindgen::Clamped(&data),
            bw as u32,
            bh as u32,
        )
        .map_err(|e| failed("ImageData", e))?;
        let (canvas, context) = self
            .scratch()
            .map_err(|e| failed("a scratch canvas", e))?
            .clone();
        canvas.set_width(bw as u32);
        canvas.set_height(bh as u32);
        context
            .put_image_data(&image, 0.0, 0.0)
            .map_err(|e| failed("putImageData", e))?;
        self.context
            .draw_image_with_html_canvas_element(&canvas, f64::from(bx0), f64::from(by0))
            .map_err(|e| failed("drawImage", e))
    }

    /// The scratch canvas the batches are composed on (made on first use).
    fn scratch(
        &mut self,
    ) -> Result<
        &(
            web_sys::HtmlCanvasElement,
            web_sys::CanvasRenderingContext2d,
        ),
        wasm_bindgen::JsValue,
    > {
        if self.scratch.is_none() {
            let document = web_sys::window()
                .and_then(|w| w.document())
                .ok_or_else(|| wasm_bindgen::JsValue::from_str("no document"))?;
            let canvas: web_sys::HtmlCanvasElement =
                document.create_element("canvas")?.dyn_into()?;
            let context: web_sys::CanvasRenderingContext2d = canvas
                .get_context("2d")?
                .ok_or_else(|| wasm_bindgen::JsValue::from_str("no 2d context"))?
                .dyn_into()?;
            self.scratch = Some((canvas, context));
        }
        self.scratch
            .as_ref()
            .ok_or_else(|| wasm_bindgen::JsValue::from_str("no scratch canvas"))
    }
}

impl DrawingBackend for Batched {
    type ErrorType = BatchError;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }

    fn ensure_prepared(&mut self) -> Result<(), plotters_backend::DrawingErrorKind<BatchError>> {
        self.inner.ensure_prepared().map_err(lift)
    }

    fn present(&mut self) -> Result<(), plotters_backend::DrawingErrorKind<BatchError>> {
        self.flush()?;
        self.inner.present().map_err(lift)
    }

    fn draw_pixel(
        &mut self,
        point: plotters_backend::BackendCoord,
        color: plotters_backend::BackendColor,
    ) -> Result<(), plotters_backend::DrawingErrorKind<BatchError>> {
        self.flush()?;
        self.inner.draw_pixel(point, color).map_err(lift)
    }

    fn draw_line<S: plotters_backend::BackendStyle>(
        &mut self,
        from: plotters_backend::BackendCoord,
        to: plotters_backend::BackendCoord,
        style: &S,
    ) -> Result<(), plotters_backend::DrawingErrorKind<BatchError>> {
        self.flush()?;
        self.inner.draw_line(from, to, style).map_err(lift)
    }

    /// A small opaque filled rectangle is gathered (see [`Batched`]); anything else is drawn
    /// after the gathered ones.
    fn draw_rect<S: plotters_backend::BackendStyle>(
        &mut self,
        upper_left: plotters_backend::BackendCoord,
        bottom_right: plotters_backend::BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), plotters_backend::DrawingErrorKind<BatchError>> {
        let c = style.color();
        let (x0, y0, x1, y1) = (upper_left.0, upper_left.1, bottom_right.0, bottom_right.1);
        let area = i64::from(x1 - x0) * i64::from(y1 - y0);
        if fill && c.alpha >= 1.0 && x1 >= x0 && y1 >= y0 && area <= BATCH_MAX_AREA {
            self.pending.push((x0, y0, x1, y1, c.rgb));
            if self.pending.len() >= BATCH_MAX_RECTS {
                self.flush()?;
            }
            return Ok(());
        }
        self.flush()?;
        self.inner
            .draw_rect(upper_left, bottom_right, style, fill)
            .map_err(lift)
    }

    fn draw_path<
        S: plotters_backend::BackendStyle,
        I: IntoIterator<Item = plotters_backend::BackendCoord>,
    >(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), plotters_backend::DrawingErrorKind<BatchError>> {
        self.flush()?;
        self.inner.draw_path(path, style).map_err(lift)
    }

    fn draw_circle<S: plotters_backend::BackendStyle>(
        &mut self,
        center: plotters_backend::BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), plotters_backend::DrawingErrorKind<BatchError>> {
        self.flush()?;
        self.inner
            .draw_circle(center, radius, style, fill)
            .map_err(lift)
    }

    fn fill_polygon<
        S: plotters_backend::BackendStyle,
        I: IntoIterator<Item = plotters_backend::BackendCoord>,
    >(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), plotters_backend::DrawingErrorKind<BatchError>> {
        self.flush()?;
        self.inner.fill_polygon(vert, style).map_err(lift)
    }

    fn draw_text<T: plotters_backend::BackendTextStyle>(
        &mut self,
        text: &str,
        style: &T,
        pos: plotters_backend::BackendCoord,
    ) -> Result<(), plotters_backend::DrawingErrorKind<BatchError>> {
        self.flush()?;
        self.inner.draw_text(text, style, pos).map_err(lift)
    }

    fn estimate_text_size<T: plotters_backend::BackendTextStyle>(
        &self,
        text: &str,
        style: &T,
    ) -> Result<(u32, u32), plotters_backend::DrawingErrorKind<BatchError>> {
        self.inner.estimate_text_size(text, style).map_err(lift)
    }

    fn blit_bitmap(
        &mut self,
        pos: plotters_backend::BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> Result<(), plotters_backend::DrawingErrorKind<BatchError>> {
        self.flush()?;
        self.inner.blit_bitmap(pos, size, src).map_err(lift)
    }
}
