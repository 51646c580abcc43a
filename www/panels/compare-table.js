// @ts-check
// Design A vs B, the pure part: the rows of the difference table (A, B and A − B) of two
// single-pair analyses or two gearbox results, and the parameter diff of two normalised
// documents (only the fields whose values differ). No DOM, no wasm: www/panels/compare.js draws
// them, the printable report copies them, and the Node unit tests check them.
import { field } from '../lib/units.js';
import { fmt, ordinal } from '../lib/format.js';

/**
 * One row of the difference table. `a` and `b` are SI values (null where the quantity does not
 * exist for that design: a motion that is not periodic has no period n, a superstable orbit no
 * finite Lyapunov exponent); `scale` turns them into the display unit `unit` (mW for W).
 * `detail` rows are listed in a folded second table (the gearbox's per-idler impacts and metrics).
 * @typedef {{ key: string, label: string, unit: string, scale: number, a: number | null, b: number | null, words?: [string | null, string | null], detail?: boolean }} DiffRow
 */

/** A − B of a row in SI, or null when either is missing. @param {DiffRow} r */
export const rowDiff = (r) => (r.a === null || r.b === null ? null : r.a - r.b);

/**
 * The difference table of two `analyseScenario` results (the single-pair panel): the motion
 * (impacts per period, per flank, period n, Lyapunov exponent) and every metric.
 * @param {any} ra  design A's result ({ motion, metrics, ... })
 * @param {any} rb  design B's result
 * @returns {DiffRow[]}
 */
export function singleRows(ra, rb) {
  const ma = ra.motion;
  const mb = rb.motion;
  /** @type {DiffRow[]} */
  const rows = [
    { key: 'impacts_per_period', label: 'Impacts per period', unit: '–', scale: 1, a: ma.impacts_per_period, b: mb.impacts_per_period },
    { key: 'impacts_per_period_flank0', label: 'Impacts per period, flank 0', unit: '–', scale: 1, a: ma.impacts_per_period_by_flank[0], b: mb.impacts_per_period_by_flank[0] },
    { key: 'impacts_per_period_flank1', label: 'Impacts per period, flank 1', unit: '–', scale: 1, a: ma.impacts_per_period_by_flank[1], b: mb.impacts_per_period_by_flank[1] },
    { key: 'period', label: 'Period n', unit: 'periods', scale: 1, a: ma.period, b: mb.period, words: [ma.period === null ? 'not periodic' : null, mb.period === null ? 'not periodic' : null] },
    {
      key: 'lyapunov_per_period', label: 'Largest Lyapunov exponent', unit: '1/period', scale: 1, a: ma.lyapunov_per_period, b: mb.lyapunov_per_period,
      words: [ma.lyapunov_per_period === null ? 'superstable (−∞)' : null, mb.lyapunov_per_period === null ? 'superstable (−∞)' : null],
    },
  ];
  rows.push(...metricRows('', ra.metrics, rb.metrics));
  return rows;
}

/** The metric rows of two `Metrics` objects (either may be missing), keys prefixed by `prefix`. */
function metricRows(/** @type {string} */ prefix, /** @type {any} */ a, /** @type {any} */ b) {
  const v = (/** @type {any} */ m, /** @type {string} */ k) => (m && typeof m[k] === 'number' ? m[k] : null);
  /** @type {[string, string, string, number][]} */
  const list = [
    ['impact_rate_hz', 'Impact rate', '1/s', 1],
    ['rms_intensity_ns', 'RMS impact intensity', 'N·s', 1],
    ['max_abs_intensity_ns', 'Largest impact intensity', 'N·s', 1],
    ['dissipated_power_w', 'Dissipated impact power', 'mW', 1e3],
    ['tail_power_w', 'of it in chatter tails', 'mW', 1e3],
    ['spl_db', 'Sound pressure level l_p', 'dB', 1],
  ];
  return list
    .filter(([k]) => v(a, k) !== null || v(b, k) !== null)
    .map(([k, label, unit, scale]) => ({ key: `${prefix}${k}`, label: prefix ? `${prefix.replace(/[.:]$/, '')}: ${label.charAt(0).toLowerCase()}${label.slice(1)}` : label, unit, scale, a: v(a, k), b: v(b, k) }));
}

/**
 * The difference table of two gearbox results (`GearboxNoise`): the worst case Y_r, every
 * working speed's total l_psum and, per speed and idler, its level l_p; then (`detail` rows) per
 * speed and idler its impacts per period, impact rate and dissipated power. Speeds and idlers
 * are matched by number.
 * @param {any} ra @param {any} rb
 * @param {(stage: number) => string} [nameOf]  a stage's name ("3rd"), for the labels
 * @returns {DiffRow[]}
 */
export function gearboxRows(ra, rb, nameOf = ordinal) {
  /** @type {DiffRow[]} */
  const rows = [{ key: 'worst_db', label: 'Worst case Y_r (largest total)', unit: 'dB', scale: 1, a: ra.worst_db, b: rb.worst_db }];
  const speeds = Math.max(ra.speeds.length, rb.speeds.length);
  const speedOf = (/** @type {any} */ r, /** @type {number} */ e) => r.speeds.find((/** @type {any} */ s) => s.speed === e) || null;
  for (let e = 1; e <= speeds; e++) {
    const sa = speedOf(ra, e);
    const sb = speedOf(rb, e);
    const speed = `${nameOf(e)} speed`;
    rows.push({ key: `speed${e}.total_db`, label: `${speed}: total l_psum`, unit: 'dB', scale: 1, a: sa ? sa.total_db : null, b: sb ? sb.total_db : null });
    const stages = [...new Set([...(sa ? sa.idlers : []), ...(sb ? sb.idlers : [])].map((/** @type {any} */ i) => i.stage))].sort((x, y) => x - y);
    for (const stage of stages) {
      const ia = sa ? sa.idlers.find((/** @type {any} */ i) => i.stage === stage) : null;
      const ib = sb ? sb.idlers.find((/** @type {any} */ i) => i.stage === stage) : null;
      const who = `${speed}, idler ${nameOf(stage)}`;
      const key = `speed${e}.stage${stage}`;
      rows.push({ key: `${key}.level_db`, label: `${who}: level l_p`, unit: 'dB', scale: 1, a: ia ? ia.level_db : null, b: ib ? ib.level_db : null });
      rows.push({ key: `${key}.impacts_per_period`, label: `${who}: impacts per period`, unit: '–', scale: 1, a: ia ? ia.impacts_per_period : null, b: ib ? ib.impacts_per_period : null, detail: true });
      const m = (/** @type {any} */ i, /** @type {string} */ k) => (i && i.metrics && typeof i.metrics[k] === 'number' ? i.metrics[k] : null);
      rows.push({ key: `${key}.impact_rate_hz`, label: `${who}: impact rate`, unit: '1/s', scale: 1, a: m(ia, 'impact_rate_hz'), b: m(ib, 'impact_rate_hz'), detail: true });
      rows.push({ key: `${key}.dissipated_power_w`, label: `${who}: dissipated impact power`, unit: 'mW', scale: 1e3, a: m(ia, 'dissipated_power_w'), b: m(ib, 'dissipated_power_w'), detail: true });
    }
  }
  return [...rows.filter((r) => !r.detail), ...rows.filter((r) => r.detail)];
}

/** A value of a row in its display unit, 4 significant digits (words where there is no value). */
export function showValue(/** @type {DiffRow} */ r, /** @type {0 | 1} */ which) {
  const v = which === 0 ? r.a : r.b;
  const words = r.words ? r.words[which] : null;
  if (words) return words;
  return v === null ? '–' : fmt(v * r.scale, 4);
}

/** A − B of a row in its display unit, signed, 4 significant digits ('–' when not defined). */
export function showDiff(/** @type {DiffRow} */ r) {
  const d = rowDiff(r);
  if (d === null) return '–';
  const s = fmt(d * r.scale, 4);
  return d > 0 ? `+${s}` : d < 0 ? s.replace('-', '−') : '0';
}

/**
 * The fields whose values differ between two documents (normalised, so that the same design
 * written two ways compares equal), walked in A's key order then B's extra keys. Arrays are
 * compared element by element; an element or key only one document has is listed with
 * `undefined` on the other side.
 * @param {any} a @param {any} b
 * @returns {{ path: string, a: any, b: any }[]}
 */
export function paramDiff(a, b) {
  /** @type {{ path: string, a: any, b: any }[]} */
  const out = [];
  const walk = (/** @type {any} */ x, /** @type {any} */ y, /** @type {string} */ path) => {
    const obj = (/** @type {any} */ v) => v !== null && typeof v === 'object';
    if (Array.isArray(x) && Array.isArray(y)) {
      for (let i = 0; i < Math.max(x.length, y.length); i++) walk(x[i], y[i], `${path}[${i}]`);
    } else if (obj(x) && obj(y) && !Array.isArray(x) && !Array.isArray(y)) {
      const keys = [...Object.keys(x), ...Object.keys(y).filter((k) => !(k in x))];
      for (const k of keys) walk(x[k], y[k], path ? `${path}.${k}` : k);
    } else if (!(x === y || (Number.isNaN(x) && Number.isNaN(y)))) {
      if (!(x === undefined && y === undefined)) out.push({ path, a: x, b: y });
    }
  };
  walk(a, b, '');
  return out;
}

/**
 * A parameter diff's field in words ("Backlash j", "Stage 2: idler mass") and a value of it in
 * display units ("0.3 mm"); fields the unit table does not know are shown by path, in SI.
 * @param {string} path
 * @returns {{ label: string, show: (v: any) => string }}
 */
export function describeField(path) {
  const f = field(path);
  const stage = /^stages\[(\d+)\]/.exec(path);
  const label = f ? (stage ? `Stage ${Number(stage[1]) + 1}: ${f.label}` : f.symbol ? `${f.label} ${f.symbol}` : f.label) : path;
  const show = (/** @type {any} */ v) => {
    if (v === undefined) return '(none)';
    if (v === null) return 'null';
    if (typeof v === 'number') return f ? `${fmt(v * f.factor)}${f.unit ? ` ${f.unit}` : ''}` : fmt(v);
    if (typeof v === 'object') return JSON.stringify(v);
    return String(v);
  };
  return { label, show };
}
