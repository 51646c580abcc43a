// @ts-check
// Decoding the typed batch results of the core (`sweepPoints`, `mapCells`; docs/web.md, "Typed
// batch results") back into the plain objects the JSON path gives (`sweepContinuation`'s points,
// the cells `mapCells` used to return), and the buffers a worker transfers with them. No imports:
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
 * `sweepPoints`' columns as points `{ index, value, intensity, x, flank, motion }` (plain arrays).
 * @param {any} c the object `sweepPoints` returned (or its structured clone)
 */
export function decodeSweepPoints(c) {
  const out = [];
  for (let k = 0; k < c.index.length; k++) {
    const a = c.impact_offsets[k];
    const b = c.impact_offsets[k + 1];
    out.push({
      index: c.index[k],
      value: c.value[k],
      intensity: Array.from(c.intensity.subarray(a, b)),
      x: Array.from(c.x.subarray(a, b)),
      flank: Array.from(c.flank.subarray(a, b)),
      motion: motionAt(c.motion, k),
    });
  }
  return out;
}

/**
 * `mapCells`' columns as cells `{ index, x, y, motion, threshold_ratio }`.
 * @param {any} c the object `mapCells` returned (or its structured clone)
 */
export function decodeMapCells(c) {
  const out = [];
  for (let k = 0; k < c.index.length; k++) {
    out.push({ index: c.index[k], x: c.x[k], y: c.y[k], motion: motionAt(c.motion, k), threshold_ratio: c.threshold_ratio[k] });
  }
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
