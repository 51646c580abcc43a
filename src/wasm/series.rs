//! The `simulateSeries` object: a [`TimeResponse`] and the run's summary as a plain JavaScript
//! object of `Float64Array`s, and back (for `drawTimeResponse`, after a worker's `postMessage`).

use super::WasmError;
use crate::chart::{ChartError, ImpactMarker, TimeResponse};
use crate::model::Scenario;
use crate::solver::Simulation;
use js_sys::{Float64Array, Object, Reflect};
use wasm_bindgen::prelude::*;

fn set(obj: &Object, key: &str, value: &JsValue) -> Result<(), WasmError> {
    Reflect::set(obj, &JsValue::from_str(key), value)
        .map(|_| ())
        .map_err(|_| WasmError::other(format!("cannot set `{key}` on the series object")))
}

fn array(v: &[f64]) -> JsValue {
    Float64Array::from(v).into()
}

/// Builds the series object documented on `simulateSeries`.
pub(super) fn to_object(
    s: &Scenario,
    sim: &Simulation,
    data: &TimeResponse,
    periods_shown: u32,
) -> Result<JsValue, WasmError> {
    let obj = Object::new();
    set(&obj, "t", &array(&data.t))?;
    set(&obj, "x", &array(&data.x))?;
    set(&obj, "y", &array(&data.y))?;
    set(&obj, "yPlusBacklash", &array(&data.y_plus_backlash))?;
    let col = |f: fn(&ImpactMarker) -> f64| data.impacts.iter().map(f).collect::<Vec<f64>>();
    set(&obj, "impactT", &array(&col(|m| m.t)))?;
    set(&obj, "impactX", &array(&col(|m| m.x)))?;
    set(&obj, "impactFlank", &array(&col(|m| f64::from(m.flank))))?;
    // Intensities of the shown impacts, matched by time in the (time-ordered) impact list.
    let intensity: Vec<f64> = data
        .impacts
        .iter()
        .map(|m| {
            let i = sim.impacts.partition_point(|i| i.t < m.t);
            sim.impacts.get(i).map_or(f64::NAN, |i| i.intensity)
        })
        .collect();
    set(&obj, "impactIntensity", &array(&intensity))?;
    set(&obj, "summary", &super::to_js(&sim.summary)?)?;
    set(
        &obj,
        "stickCount",
        &JsValue::from_f64(sim.sticks.len() as f64),
    )?;
    set(
        &obj,
        "impactCount",
        &JsValue::from_f64(sim.impacts.len() as f64),
    )?;
    set(&obj, "backlash", &JsValue::from_f64(s.pair.backlash))?;
    set(&obj, "period", &JsValue::from_f64(s.excitation.period))?;
    set(
        &obj,
        "periodsShown",
        &JsValue::from_f64(f64::from(periods_shown)),
    )?;
    set(&obj, "recordStart", &JsValue::from_f64(sim.record_start))?;
    Ok(obj.into())
}

/// Reads the property `key` of the data argument `owner` (its JS name, for messages: `series`,
/// `maps`, `spectrum`) as numbers: a `Float64Array` or a plain array (non-numbers read as NaN,
/// which the charts refuse).
pub(super) fn read_floats(obj: &JsValue, owner: &str, key: &str) -> Result<Vec<f64>, ChartError> {
    let v = Reflect::get(obj, &JsValue::from_str(key))
        .map_err(|_| ChartError::Data(format!("cannot read {owner}.{key}")))?;
    if let Some(a) = v.dyn_ref::<Float64Array>() {
        return Ok(a.to_vec());
    }
    if js_sys::Array::is_array(&v) {
        return Ok(Float64Array::new(&v).to_vec());
    }
    Err(ChartError::Data(format!(
        "{owner}.{key} must be a Float64Array or an array of numbers"
    )))
}

/// Reads the object back into chart data; a missing or mistyped field is a
/// [`ChartError::Data`] naming it.
pub(super) fn from_object(obj: &JsValue) -> Result<TimeResponse, ChartError> {
    if !obj.is_object() {
        return Err(ChartError::Data(
            "the series must be the object simulateSeries returned".into(),
        ));
    }
    let impact_t = read_floats(obj, "series", "impactT")?;
    let impact_x = read_floats(obj, "series", "impactX")?;
    let impact_flank = read_floats(obj, "series", "impactFlank")?;
    if impact_x.len() != impact_t.len() || impact_flank.len() != impact_t.len() {
        return Err(ChartError::Data(
            "series: impactT, impactX and impactFlank must have equal lengths".into(),
        ));
    }
    let impacts = impact_t
        .iter()
        .zip(&impact_x)
        .zip(&impact_flank)
        .map(|((&t, &x), &f)| {
            let flank = match f {
                0.0 => 0,
                1.0 => 1,
                _ => {
                    return Err(ChartError::Data(format!(
                        "series.impactFlank must be 0 or 1 (got {f})"
                    )))
                }
            };
            Ok(ImpactMarker { t, x, flank })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let data = TimeResponse {
        t: read_floats(obj, "series", "t")?,
        x: read_floats(obj, "series", "x")?,
        y: read_floats(obj, "series", "y")?,
        y_plus_backlash: read_floats(obj, "series", "yPlusBacklash")?,
        impacts,
    };
    data.check()?;
    Ok(data)
}
