//! The JavaScript arguments of the exports, checked by name before any work: JavaScript passes
//! anything (a number for a string, `undefined`, NaN, a 50 MB string, an array of ten million
//! numbers, an object that refers to itself), and wasm-bindgen's own conversions would coerce
//! silently (`+undefined` is NaN, NaN becomes 0, −1 becomes 4 294 967 295) or fail with a
//! `TypeError` that names nothing. Every check here fails with a [`WasmError`] whose message
//! begins with the argument's JavaScript name (`json`, `periods`, `onProgress`, `canvas`,
//! `series`, …), as its `detail.path`.
//!
//! Limits: a document (`json`) at most [`MAX_TEXT`] UTF-16 units, a name or choice at most
//! [`MAX_NAME`]; a data argument (what an export returned, for a chart) at most
//! [`MAX_ARRAY`] elements in any one array and [`MAX_ELEMENTS`] array elements and object
//! properties in all, nested at most [`MAX_DEPTH`] deep.

use super::WasmError;
use crate::error::{whole as whole_in, Allowed, ParamError};
use js_sys::{Array, JsString};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// Longest document text, UTF-16 units (16 Mi; the shipped documents are a few kB).
pub const MAX_TEXT: u32 = 1 << 24;
/// Longest name or choice (`preset`, `signal`, `coords`, …), UTF-16 units.
pub const MAX_NAME: u32 = 256;
/// Most elements in one array of a data argument: 2^23 + 1, the bins of the largest spectrum.
pub const MAX_ARRAY: u32 = (1 << 23) + 1;
/// Most array elements and object properties in all in one data argument (2^25).
pub const MAX_ELEMENTS: u64 = 1 << 25;
/// Deepest nesting of a data argument (objects and arrays).
pub const MAX_DEPTH: usize = 16;

/// What a value is, in words, for messages: `undefined`, `null`, `an array`, `a number`, …
fn kind(v: &JsValue) -> String {
    if v.is_undefined() {
        "undefined".into()
    } else if v.is_null() {
        "null".into()
    } else if Array::is_array(v) {
        "an array".into()
    } else {
        let t = v.js_typeof().as_string().unwrap_or_default();
        match t.as_str() {
            "object" => "an object".into(),
            "undefined" => "undefined".into(),
            _ => format!("a {t}"),
        }
    }
}

/// `name` has the wrong JavaScript type: `expected` says what it must be.
fn wrong_type(name: &str, expected: &str, v: &JsValue) -> WasmError {
    ParamError::Parse {
        path: name.into(),
        message: format!("must be {expected} (got {})", kind(v)),
    }
    .into()
}

fn too_long(name: &str, what: &str, len: f64, max: f64) -> WasmError {
    ParamError::OutOfRange {
        field: name.into(),
        value: len,
        allowed: Allowed::words(format!("at most {max} {what} long"))
            .with_upper(max, true, "")
            .whole_number(),
    }
    .into()
}

fn string(v: &JsValue, name: &str, expected: &str, max: u32) -> Result<String, WasmError> {
    let s = v
        .dyn_ref::<JsString>()
        .ok_or_else(|| wrong_type(name, expected, v))?;
    let len = s.length();
    if len > max {
        return Err(too_long(name, "characters", f64::from(len), f64::from(max)));
    }
    Ok(String::from(s))
}

/// A document: a string of at most [`MAX_TEXT`] UTF-16 units (`what` names the document, e.g.
/// `scenario JSON text`).
pub fn text(v: &JsValue, name: &str, what: &str) -> Result<String, WasmError> {
    string(v, name, &format!("a string ({what})"), MAX_TEXT)
}

/// A name or a choice: a string of at most [`MAX_NAME`] UTF-16 units.
pub fn name(v: &JsValue, name: &str) -> Result<String, WasmError> {
    string(v, name, "a string", MAX_NAME)
}

/// A number (`typeof` `number`), any value including NaN; see [`whole`] and [`finite`].
fn number(v: &JsValue, name: &str, expected: &str) -> Result<f64, WasmError> {
    v.as_f64().ok_or_else(|| wrong_type(name, expected, v))
}

/// A whole number from `lo` to `hi` (a JS number: not a string, not NaN, no fraction).
pub fn whole(v: &JsValue, name: &str, lo: u32, hi: u32) -> Result<u32, WasmError> {
    let x = number(v, name, "a whole number")?;
    let x = whole_in(name, x, f64::from(lo), f64::from(hi))?;
    // In [lo, hi] ⊂ [0, u32::MAX] and whole: exact.
    Ok(x as u32)
}

/// [`whole`], or `None` for `null` / `undefined`.
pub fn optional_whole(v: &JsValue, name: &str, lo: u32, hi: u32) -> Result<Option<u32>, WasmError> {
    if v.is_null() || v.is_undefined() {
        return Ok(None);
    }
    whole(v, name, lo, hi).map(Some)
}

/// A finite number, or `None` for `null` / `undefined`.
pub fn optional_finite(v: &JsValue, name: &str) -> Result<Option<f64>, WasmError> {
    if v.is_null() || v.is_undefined() {
        return Ok(None);
    }
    let x = number(v, name, "a number")?;
    Ok(Some(crate::error::finite(name, x)?))
}

/// A function (a progress callback).
pub fn function(v: &JsValue, name: &str) -> Result<js_sys::Function, WasmError> {
    v.dyn_ref::<js_sys::Function>()
        .cloned()
        .ok_or_else(|| wrong_type(name, "a function", v))
}

/// A `<canvas>` element.
pub fn canvas(v: &JsValue, name: &str) -> Result<web_sys::HtmlCanvasElement, WasmError> {
    v.dyn_ref::<web_sys::HtmlCanvasElement>()
        .cloned()
        .ok_or_else(|| wrong_type(name, "an HTMLCanvasElement", v))
}

/// A list of at most `max` numbers (an array or a `Float64Array`), each a number (its range is
/// the callee's concern); the error names `name`, or `name[i]` for an element that is not a
/// number.
pub fn numbers(v: &JsValue, name: &str, max: u32) -> Result<Vec<f64>, WasmError> {
    let long = |len: u32| too_long(name, "elements", f64::from(len), f64::from(max));
    if let Some(a) = v.dyn_ref::<js_sys::Float64Array>() {
        return if a.length() > max {
            Err(long(a.length()))
        } else {
            Ok(a.to_vec())
        };
    }
    if !Array::is_array(v) {
        return Err(wrong_type(name, "an array of numbers", v));
    }
    let a: &Array = v.unchecked_ref();
    if a.length() > max {
        return Err(long(a.length()));
    }
    (a.iter().enumerate())
        .map(|(i, e)| {
            e.as_f64()
                .ok_or_else(|| wrong_type(&format!("{name}[{i}]"), "a number", &e))
        })
        .collect()
}

/// A data argument (an object an export returned, maybe after `postMessage`): an object (not an
/// array, not `null`) within the size limits of the module docs, checked before it is read.
pub fn data(v: &JsValue, name: &str, what: &str) -> Result<JsValue, WasmError> {
    if !v.is_object() || Array::is_array(v) || v.is_function() {
        return Err(wrong_type(name, &format!("an object ({what})"), v));
    }
    check_size(v, name)?;
    Ok(v.clone())
}

/// A list argument (objects an export returned, maybe after `postMessage`): an array within
/// the size limits of the module docs, checked before it is read; `what` says what its elements
/// are.
pub fn list(v: &JsValue, name: &str, what: &str) -> Result<Vec<JsValue>, WasmError> {
    if !Array::is_array(v) {
        return Err(wrong_type(name, &format!("an array ({what})"), v));
    }
    check_size(v, name)?;
    Ok(v.unchecked_ref::<Array>().iter().collect())
}

/// The length of a typed array of numbers (nothing inside to walk), or `None`.
fn typed_len(v: &JsValue) -> Option<u32> {
    if let Some(a) = v.dyn_ref::<js_sys::Float64Array>() {
        Some(a.length())
    } else if let Some(a) = v.dyn_ref::<js_sys::Uint32Array>() {
        Some(a.length())
    } else {
        v.dyn_ref::<js_sys::Uint8Array>().map(|a| a.length())
    }
}

/// Walks `v` (objects, arrays, typed arrays) and fails on the first array longer than
/// [`MAX_ARRAY`], more than [`MAX_ELEMENTS`] in all or nesting deeper than [`MAX_DEPTH`] (so a
/// cycle fails too); the error names the path (`data.branches[0].points`).
fn check_size(v: &JsValue, name: &str) -> Result<(), WasmError> {
    let mut stack: Vec<(JsValue, String, usize)> = vec![(v.clone(), name.to_string(), 0)];
    let mut seen: u64 = 0;
    while let Some((value, path, depth)) = stack.pop() {
        if depth > MAX_DEPTH {
            return Err(ParamError::Parse {
                path,
                message: format!("nested more than {MAX_DEPTH} deep (or refers to itself)"),
            }
            .into());
        }
        let len = if let Some(n) = typed_len(&value) {
            // Numbers only: nothing inside to walk.
            check_len(&path, n)?;
            seen += u64::from(n);
            continue;
        } else if Array::is_array(&value) {
            let a: &Array = value.unchecked_ref();
            check_len(&path, a.length())?;
            for (i, e) in a.iter().enumerate() {
                if e.is_object() {
                    stack.push((e, format!("{path}[{i}]"), depth + 1));
                }
            }
            a.length()
        } else if value.is_object() && !value.is_function() {
            // Reflect (not Object.entries), so that a throwing getter or Proxy trap is an error
            // naming the path rather than an exception passing through.
            let unreadable = |path: &str| -> WasmError {
                ParamError::Parse {
                    path: path.to_string(),
                    message: "cannot be read (a getter or proxy threw)".into(),
                }
                .into()
            };
            let keys = js_sys::Reflect::own_keys(&value).map_err(|_| unreadable(&path))?;
            check_len(&path, keys.length())?;
            for key in keys.iter() {
                let e = js_sys::Reflect::get(&value, &key).map_err(|_| unreadable(&path))?;
                if e.is_object() {
                    let key: String = key
                        .as_string()
                        .unwrap_or_default()
                        .chars()
                        .take(40)
                        .collect();
                    stack.push((e, format!("{path}.{key}"), depth + 1));
                }
            }
            keys.length()
        } else {
            0
        };
        seen += u64::from(len);
        if seen > MAX_ELEMENTS {
            return Err(too_long(
                name,
                "array elements and properties in all",
                seen as f64,
                MAX_ELEMENTS as f64,
            ));
        }
    }
    Ok(())
}

fn check_len(path: &str, len: u32) -> Result<(), WasmError> {
    if len > MAX_ARRAY {
        return Err(too_long(
            path,
            "elements",
            f64::from(len),
            f64::from(MAX_ARRAY),
        ));
    }
    Ok(())
}

/// Most properties an options object may have (more than any export knows).
const MAX_OPTIONS: u32 = 64;

/// An options object (a plain object, not an array, `null` or a function) whose own properties
/// are all among `keys`, each a finite number, `null` or `undefined` (absent): the values in
/// `keys`' order. An unknown property is an error naming it (`options.colour`), so that a typo
/// is not silently ignored; a non-number one names it too (`options.period`).
pub fn options(v: &JsValue, name: &str, keys: &[&str]) -> Result<Vec<Option<f64>>, WasmError> {
    let expected = format!("an object of options ({})", keys.join(", "));
    if !v.is_object() || Array::is_array(v) || v.is_function() || js_sys::ArrayBuffer::is_view(v) {
        return Err(wrong_type(name, &expected, v));
    }
    let unreadable = || -> WasmError {
        ParamError::Parse {
            path: name.to_string(),
            message: "cannot be read (a getter or proxy threw)".into(),
        }
        .into()
    };
    let own = js_sys::Reflect::own_keys(v).map_err(|_| unreadable())?;
    if own.length() > MAX_OPTIONS {
        return Err(too_long(
            name,
            "properties",
            f64::from(own.length()),
            f64::from(MAX_OPTIONS),
        ));
    }
    for key in own.iter() {
        let k: String = key.as_string().unwrap_or_default();
        if !keys.contains(&k.as_str()) {
            let shown: String = k.chars().take(40).collect();
            return Err(ParamError::Parse {
                path: format!("{name}.{shown}"),
                message: format!("is not an option (the options are {})", keys.join(", ")),
            }
            .into());
        }
    }
    keys.iter()
        .map(|k| {
            let e = js_sys::Reflect::get(v, &JsValue::from_str(k)).map_err(|_| unreadable())?;
            optional_finite(&e, &format!("{name}.{k}"))
        })
        .collect()
}

/// The trailing chart options argument `opts` of every `draw…` / `…Svg` export, parsed: see
/// [`chart_opts`].
#[derive(Debug, Default)]
pub struct ChartOpts {
    /// `range`: the zoom window, display units.
    pub range: crate::chart::Window,
    /// `caption`: text drawn under the chart.
    pub caption: Option<String>,
    /// `labels`: the legend names of designs A and B.
    pub labels: Option<[String; 2]>,
    /// `b`: design B's data, of the shape of the chart's first data argument (checked for size
    /// here, read by the chart's own reader).
    pub b: Option<JsValue>,
    /// `view` (time response): `absolute` or `gap`.
    pub view: Option<String>,
    /// `scale` (spectrum): `linear`, `db` or `log`.
    pub scale: Option<String>,
}

impl ChartOpts {
    /// The core chart options: the window, the caption and the labels (default `A`, `B`).
    pub fn chart(&self) -> crate::chart::ChartOptions {
        let mut o = crate::chart::ChartOptions {
            range: self.range,
            caption: self.caption.clone(),
            ..Default::default()
        };
        if let Some(l) = &self.labels {
            o.labels = l.clone();
        }
        o
    }
}

/// Longest `caption`, UTF-16 units.
pub const MAX_CAPTION: u32 = 2000;

/// A choice among `allowed`, named `name`.
fn choice(v: &JsValue, name: &str, allowed: &[&str]) -> Result<String, WasmError> {
    let s = string(v, name, &format!("one of {}", allowed.join(", ")), MAX_NAME)?;
    if allowed.contains(&s.as_str()) {
        Ok(s)
    } else {
        Err(ParamError::Parse {
            path: name.into(),
            message: format!("must be one of {} (got {s:?})", allowed.join(", ")),
        }
        .into())
    }
}

/// The own properties of the object `v` (named `name`), each checked to be among `keys`: an
/// unknown one is an error naming it (`opts.colour`), listing the known ones.
fn own_keys(v: &JsValue, name: &str, keys: &[&str]) -> Result<Vec<(String, JsValue)>, WasmError> {
    let expected = format!("an object ({})", keys.join(", "));
    if !v.is_object() || Array::is_array(v) || v.is_function() || js_sys::ArrayBuffer::is_view(v) {
        return Err(wrong_type(name, &expected, v));
    }
    let unreadable = |path: &str| -> WasmError {
        ParamError::Parse {
            path: path.to_string(),
            message: "cannot be read (a getter or proxy threw)".into(),
        }
        .into()
    };
    let own = js_sys::Reflect::own_keys(v).map_err(|_| unreadable(name))?;
    if own.length() > MAX_OPTIONS {
        return Err(too_long(
            name,
            "properties",
            f64::from(own.length()),
            f64::from(MAX_OPTIONS),
        ));
    }
    let mut out = Vec::new();
    for key in own.iter() {
        let k: String = key.as_string().unwrap_or_default();
        let shown: String = k.chars().take(40).collect();
        let path = format!("{name}.{shown}");
        if !keys.contains(&k.as_str()) {
            return Err(ParamError::Parse {
                path,
                message: format!(
                    "is not an option here (the options are {})",
                    keys.join(", ")
                ),
            }
            .into());
        }
        let e = js_sys::Reflect::get(v, &key).map_err(|_| unreadable(&path))?;
        if !e.is_undefined() {
            out.push((k, e));
        }
    }
    Ok(out)
}

/// One part of `range`: an array of two finite numbers `[min, max]` with min < max (display
/// units), named `name` (`opts.range.x`).
fn interval(v: &JsValue, name: &str) -> Result<(f64, f64), WasmError> {
    let what = "an array of two finite numbers [min, max], min < max";
    let bad = || wrong_type(name, what, v);
    if !Array::is_array(v) {
        return Err(bad());
    }
    let a: &Array = v.unchecked_ref();
    if a.length() != 2 {
        return Err(ParamError::Parse {
            path: name.into(),
            message: format!("must be {what} (got {} elements)", a.length()),
        }
        .into());
    }
    let lo = number(&a.get(0), &format!("{name}[0]"), "a finite number")?;
    let hi = number(&a.get(1), &format!("{name}[1]"), "a finite number")?;
    let lo = crate::error::finite(&format!("{name}[0]"), lo)?;
    let hi = crate::error::finite(&format!("{name}[1]"), hi)?;
    if lo >= hi {
        return Err(ParamError::Parse {
            path: name.into(),
            message: format!("must be {what} (got [{lo}, {hi}])"),
        }
        .into());
    }
    Ok((lo, hi))
}

/// The chart options argument (JS name `opts`): `undefined` or `null` for none, else a plain
/// object whose keys are among `keys` (a subset of `range`, `caption`, `b`, `labels`, `view`,
/// `scale`, as the export supports them). An unknown key or a bad value is an error naming it
/// (`opts.range.x[1]`, `opts.labels`, `opts.view`, `opts.b.t`, …):
/// - `range`: `{ x?: [min, max], y?: [min, max] }`, finite, min < max, display units;
/// - `caption`: a string of at most [`MAX_CAPTION`] characters;
/// - `b`: a data argument (size-checked as [`data`]);
/// - `labels`: an array of two strings (design A's and B's names, each at most [`MAX_NAME`]);
/// - `view`: `"absolute"` or `"gap"`; `scale`: `"linear"`, `"db"` or `"log"`.
pub fn chart_opts(v: &JsValue, keys: &[&str]) -> Result<ChartOpts, WasmError> {
    let mut o = ChartOpts::default();
    if v.is_undefined() || v.is_null() {
        return Ok(o);
    }
    for (k, e) in own_keys(v, "opts", keys)? {
        let path = format!("opts.{k}");
        match k.as_str() {
            "range" if !e.is_null() => {
                for (part, value) in own_keys(&e, &path, &["x", "y"])? {
                    if value.is_null() {
                        continue;
                    }
                    let r = interval(&value, &format!("{path}.{part}"))?;
                    if part == "x" {
                        o.range.x = Some(r);
                    } else {
                        o.range.y = Some(r);
                    }
                }
            }
            "caption" if !e.is_null() => {
                o.caption = Some(string(&e, &path, "a string", MAX_CAPTION)?);
            }
            "b" if !e.is_null() => o.b = Some(data(&e, &path, "design B, like the chart's data")?),
            "labels" if !e.is_null() => {
                let what = "an array of two strings [labelA, labelB]";
                if !Array::is_array(&e) || e.unchecked_ref::<Array>().length() != 2 {
                    return Err(wrong_type(&path, what, &e));
                }
                let a: &Array = e.unchecked_ref();
                o.labels = Some([
                    name(&a.get(0), &format!("{path}[0]"))?,
                    name(&a.get(1), &format!("{path}[1]"))?,
                ]);
            }
            "view" if !e.is_null() => o.view = Some(choice(&e, &path, &["absolute", "gap"])?),
            "scale" if !e.is_null() => {
                o.scale = Some(choice(&e, &path, &["linear", "db", "log"])?);
            }
            _ => {}
        }
    }
    Ok(o)
}

/// The keys every chart's `opts` takes.
pub const COMMON_OPTS: [&str; 2] = ["range", "caption"];
/// The keys of a chart that also draws design B.
pub const COMPARE_OPTS: [&str; 4] = ["range", "caption", "b", "labels"];
