//! Typed-array results of the batch exports (`sweepPoints`, `mapCells`): columns of
//! `Float64Array` / `Uint32Array` / `Uint8Array` in one small object instead of an array of plain
//! objects, so that a chunk costs a handful of copies across the edge (not one JS value per
//! recorded impact) and crosses `postMessage` by transferring its buffers. The layout is
//! documented in docs/web.md ("Typed batch results") and in packaging/node/rattlelab.d.ts; the
//! page's `www/lib/batch.js` decodes it back into the plain objects the JSON path gives, bit for
//! bit (`tests/node-package/batch.test.mjs`).

use crate::analysis::motion::{MotionClass, MotionType};
use js_sys::{Array, Float64Array, Object, Reflect, Uint32Array, Uint8Array};
use wasm_bindgen::prelude::*;

/// The motion classes in code order: `motion.class[k]` is an index into this list
/// (`motion.classes` on the JS side).
pub const CLASSES: [(MotionClass, &str); 5] = [
    (MotionClass::NoImpact, "no_impact"),
    (MotionClass::PeriodicSticking, "periodic_sticking"),
    (MotionClass::Periodic, "periodic"),
    (MotionClass::Chaotic, "chaotic"),
    (MotionClass::Aperiodic, "aperiodic"),
];

/// The code of a motion class (its index in [`CLASSES`]).
fn class_code(c: MotionClass) -> u8 {
    match c {
        MotionClass::NoImpact => 0,
        MotionClass::PeriodicSticking => 1,
        MotionClass::Periodic => 2,
        MotionClass::Chaotic => 3,
        MotionClass::Aperiodic => 4,
    }
}

/// Sets `key` of a fresh object `obj` (cannot fail on a plain object).
pub fn set(obj: &Object, key: &str, value: &JsValue) {
    let _ = Reflect::set(obj, &JsValue::from_str(key), value);
}

/// A `Float64Array` copy of `v`.
pub fn f64s(v: &[f64]) -> JsValue {
    Float64Array::from(v).into()
}

/// A `Uint32Array` copy of `v`.
pub fn u32s(v: &[u32]) -> JsValue {
    Uint32Array::from(v).into()
}

/// A `Uint8Array` copy of `v`.
pub fn u8s(v: &[u8]) -> JsValue {
    Uint8Array::from(v).into()
}

/// An index or count as a `u32` column entry (chunks hold at most 10 000 values and
/// 2^32 − 1 impacts: the exports' limits keep far below).
pub fn index32(i: usize) -> u32 {
    u32::try_from(i).unwrap_or(u32::MAX)
}

/// [`MotionType`]s of a chunk, one column per field. `None` is encoded as `0` for `period`
/// (a period is at least 1) and as NaN for the Lyapunov exponents (`null`: superstable, −∞).
#[derive(Default)]
pub struct MotionColumns {
    class: Vec<u8>,
    impacts_per_period: Vec<f64>,
    flank0: Vec<f64>,
    flank1: Vec<f64>,
    period: Vec<u32>,
    sticks: Vec<u8>,
    lyapunov_per_period: Vec<f64>,
    lyapunov_per_second: Vec<f64>,
    graze_periods: Vec<f64>,
    max_abs_intensity: Vec<f64>,
}

impl MotionColumns {
    /// Appends one motion type.
    pub fn push(&mut self, m: &MotionType) {
        self.class.push(class_code(m.class));
        self.impacts_per_period.push(m.impacts_per_period);
        self.flank0.push(m.impacts_per_period_by_flank[0]);
        self.flank1.push(m.impacts_per_period_by_flank[1]);
        self.period.push(m.period.unwrap_or(0));
        self.sticks.push(u8::from(m.sticks));
        self.lyapunov_per_period
            .push(m.lyapunov_per_period.unwrap_or(f64::NAN));
        self.lyapunov_per_second
            .push(m.lyapunov_per_second.unwrap_or(f64::NAN));
        // Exact below 2^53 periods.
        self.graze_periods.push(m.lyapunov_graze_periods as f64);
        self.max_abs_intensity.push(m.max_abs_intensity);
    }

    /// The columns as one object: `{ classes, class, impacts_per_period,
    /// impacts_per_period_flank0, impacts_per_period_flank1, period, sticks,
    /// lyapunov_per_period, lyapunov_per_second, lyapunov_graze_periods, max_abs_intensity }`.
    pub fn to_object(&self) -> JsValue {
        let o = Object::new();
        let classes: Array = CLASSES.iter().map(|(_, n)| JsValue::from_str(n)).collect();
        set(&o, "classes", &classes.into());
        set(&o, "class", &u8s(&self.class));
        set(&o, "impacts_per_period", &f64s(&self.impacts_per_period));
        set(&o, "impacts_per_period_flank0", &f64s(&self.flank0));
        set(&o, "impacts_per_period_flank1", &f64s(&self.flank1));
        set(&o, "period", &u32s(&self.period));
        set(&o, "sticks", &u8s(&self.sticks));
        set(&o, "lyapunov_per_period", &f64s(&self.lyapunov_per_period));
        set(&o, "lyapunov_per_second", &f64s(&self.lyapunov_per_second));
        set(&o, "lyapunov_graze_periods", &f64s(&self.graze_periods));
        set(&o, "max_abs_intensity", &f64s(&self.max_abs_intensity));
        o.into()
    }
}
