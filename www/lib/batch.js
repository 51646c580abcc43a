// @ts-check
// Decoding the typed batch results of the core (`sweepPoints`, `mapCells`; docs/web.md, "Typed
// batch results") back into the plain objects the JSON path gives (`sweepContinuation`'s points,
// the cells `mapCells` used to return), encoding such points into the same columns (so the
// chart exports' typed form draws them too), and the buffers a worker transfers. No imports:
// the page, its worker and the Node package tests (tests/node-package/batch.test.mjs) use it as
// it is.

/**
 * @typedef {object} MotionColumns
 * @property {string[]} classes   code → class name
 * @property {Uint8Array} class
 * @property {Float64Array} impacts_per_period
 * @property {Float64Array} impacts_per_period_flank0
 * @property {Float64Array} impacts_per_period_flank1
 * @property {Uint32Array} period                  0: not periodic (null)
 * @property {Uint8Array} sticks
 * @property {Float64Array} lyapunov_per_period    NaN: null (superstable, −∞)
 * @property {Float64Array} lyapunov_per_second    NaN: null
 * @property {Float64Array} lyapunov_graze_periods
 * @property {Float64Array} max_abs_intensity
 */

/**
 * The motion type of entry `k`, with the keys in the order (and the optional
 * `lyapunov_graze_periods`) of the JSON path.
 * @param {MotionColumns} m
 * @param {number} k
 */
export function motionAt(m, k) {
  const lpp = m.lyapunov_per_period[k];
  const lps = m.lyapunov_per_second[k];
  const graze = m.lyapunov_graze_periods[k];
  /** @type {Record<string, any>} */
  const out = {
    class: m.classes[m.class[k]],
    impacts_per_period: m.impacts_per_period[k],
    impacts_per_period_by_flank: [m.impacts_per_period_flank0[k], m.impacts_per_period_flank1[k]],
    period: m.period[k] === 0 ? null : m.period[k],
    sticks: m.sticks[k] === 1,
    lyapunov_per_period: Number.isNaN(lpp) ? null : lpp,
    lyapunov_per_second: Number.isNaN(lps) ? null : lps,
  };
  if (graze !== 0) out.lyapunov_graze_periods = graze;
  out.max_abs_intensity = m.max_abs_intensity[k];
  return out;
}

/**
 * Entry `k` of `sweepPoints`' columns as a point `{ index, value, intensity, x, flank, motion }`
 * (plain arrays).
 * @param {any} c the object `sweepPoints` returned (or its structured clone)
 * @param {number} k
 */
export function sweepPointAt(c, k) {
  const a = c.impact_offsets[k];
  const b = c.impact_offsets[k + 1];
  return {
    index: c.index[k],
    value: c.value[k],
    intensity: Array.from(c.intensity.subarray(a, b)),
    x: Array.from(c.x.subarray(a, b)),
    flank: Array.from(c.flank.subarray(a, b)),
    motion: motionAt(c.motion, k),
  };
}

/**
 * `sweepPoints`' columns as points `{ index, value, intensity, x, flank, motion }` (plain arrays).
 * @param {any} c the object `sweepPoints` returned (or its structured clone)
 */
export function decodeSweepPoints(c) {
  const out = [];
  for (let k = 0; k < c.index.length; k++) out.push(sweepPointAt(c, k));
  return out;
}

/** The motion class names in the core's code order (`motion.classes` of every chunk). */
export const CLASSES = ['no_impact', 'periodic_sticking', 'periodic', 'chaotic', 'aperiodic'];

/**
 * Points `{ index, value, intensity, x, flank, motion }` (as `decodeSweepPoints` gives them, or
 * `sweepContinuation` reports them) as one chunk of `sweepPoints`' columns: the inverse of
 * `decodeSweepPoints`, so that points computed one at a time draw through the typed form too.
 * @param {any[]} points
 */
export function encodeSweepPoints(points) {
  const n = points.length;
  const offsets = new Uint32Array(n + 1);
  for (let k = 0; k < n; k++) offsets[k + 1] = offsets[k] + points[k].intensity.length;
  const m = offsets[n];
  const intensity = new Float64Array(m);
  const x = new Float64Array(m);
  const flank = new Uint8Array(m);
  points.forEach((p, k) => {
    intensity.set(p.intensity, offsets[k]);
    x.set(p.x, offsets[k]);
    flank.set(p.flank, offsets[k]);
  });
  return {
    start: n ? points[0].index : 0,
    count: n,
    index: Uint32Array.from(points, (p) => p.index),
    value: Float64Array.from(points, (p) => p.value),
    impact_offsets: offsets,
    intensity,
    x,
    flank,
    motion: encodeMotions(points.map((p) => p.motion)),
  };
}

/**
 * Motion types as motion columns (the inverse of `motionAt`).
 * @param {any[]} ms
 * @returns {MotionColumns}
 */
export function encodeMotions(ms) {
  const f = (/** @type {(m: any) => number} */ get) => Float64Array.from(ms, get);
  return {
    classes: CLASSES.slice(),
    class: Uint8Array.from(ms, (m) => Math.max(0, CLASSES.indexOf(m.class))),
    impacts_per_period: f((m) => m.impacts_per_period),
    impacts_per_period_flank0: f((m) => m.impacts_per_period_by_flank[0]),
    impacts_per_period_flank1: f((m) => m.impacts_per_period_by_flank[1]),
    period: Uint32Array.from(ms, (m) => m.period ?? 0),
    sticks: Uint8Array.from(ms, (m) => (m.sticks ? 1 : 0)),
    lyapunov_per_period: f((m) => m.lyapunov_per_period ?? NaN),
    lyapunov_per_second: f((m) => m.lyapunov_per_second ?? NaN),
    lyapunov_graze_periods: f((m) => m.lyapunov_graze_periods ?? 0),
    max_abs_intensity: f((m) => m.max_abs_intensity),
  };
}

/**
 * Entry `k` of `mapCells`' columns as a cell `{ index, x, y, motion, threshold_ratio }`.
 * @param {any} c the object `mapCells` returned (or its structured clone)
 * @param {number} k
 */
export function mapCellAt(c, k) {
  return { index: c.index[k], x: c.x[k], y: c.y[k], motion: motionAt(c.motion, k), threshold_ratio: c.threshold_ratio[k] };
}

/**
 * `mapCells`' columns as cells `{ index, x, y, motion, threshold_ratio }`.
 * @param {any} c the object `mapCells` returned (or its structured clone)
 */
export function decodeMapCells(c) {
  const out = [];
  for (let k = 0; k < c.index.length; k++) out.push(mapCellAt(c, k));
  return out;
}

/**
 * The ArrayBuffers of every typed array in `value` (nested objects and arrays included), each
 * once: what a worker transfers with a reply instead of copying it.
 * @param {unknown} value
 * @returns {ArrayBuffer[]}
 */
export function buffersOf(value) {
  /** @type {Set<ArrayBuffer>} */
  const found = new Set();
  const walk = (/** @type {unknown} */ v) => {
    if (ArrayBuffer.isView(v)) {
      if (v.buffer instanceof ArrayBuffer) found.add(v.buffer);
    } else if (v && typeof v === 'object') {
      for (const x of Object.values(v)) walk(x);
    }
  };
  walk(value);
  return [...found];
}
