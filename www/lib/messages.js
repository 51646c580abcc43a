// @ts-check
// Core errors in words and display units. Every wasm export throws an Error whose `detail` is
// the core's structured error (ErrorDetail in packaging/node/rattlelab.d.ts): the field path,
// the value, the bounds and their SI unit as data. This module restates it through the unit
// table (www/lib/units.js) and never reads the message text: a thrown value without `detail` (a
// page-side error, such as a bad page-state document) is shown by its message as it is.
import { displayOf, field } from './units.js';
import { fmt } from './format.js';

/** @typedef {import('../../packaging/node/rattlelab').ErrorDetail} ErrorDetail */

/** The structured detail of a thrown value, or null. */
export function errorDetail(/** @type {unknown} */ e) {
  const d = e && typeof e === 'object' ? /** @type {any} */ (e).detail : null;
  return d && typeof d === 'object' && typeof d.kind === 'string' ? /** @type {ErrorDetail} */ (d) : null;
}

/** The message of a thrown value (an Error's message, else its text). */
export const errorText = (/** @type {unknown} */ e) => String((e && /** @type {any} */ (e).message) || e);

/** The default label of a path: the unit table's, else the path itself. */
const tableLabel = (/** @type {string} */ path) => field(path)?.label ?? path;

/**
 * The rule a detail states ("greater than 0 mm"), in display units.
 * @param {ErrorDetail} d
 * @param {(path: string) => string} refOf   how to name another field's value ("the lower bound")
 */
export function ruleWords(d, refOf) {
  const { unit, factor } = displayOf(d.unit || '');
  const u = unit ? ` ${unit}` : '';
  const v = (/** @type {number} */ x) => fmt(x * factor);
  // A bound is a finite number; null and undefined (a serializer may leave out a None) are none.
  const bound = (/** @type {unknown} */ x) => (typeof x === 'number' && Number.isFinite(x) ? x : null);
  const lo = bound(d.lower);
  const hi = bound(d.upper);
  if (d.relative_to) {
    const ref = refOf(d.relative_to);
    if (lo !== null || hi === null) return `${d.lower_inclusive ? 'at least' : 'greater than'} ${ref}`;
    return `${d.upper_inclusive ? 'at most' : 'less than'} ${ref}`;
  }
  // Shown in its SI unit: the core's own words (they may say more, e.g. why a bound is what it is).
  if (factor === 1 && d.allowed) return d.allowed;
  if (d.integer && lo !== null) {
    return hi !== null ? `a whole number from ${v(lo)} to ${v(hi)}` : `a whole number of at least ${v(lo)}`;
  }
  if (lo !== null && hi !== null) {
    if (d.lower_inclusive && d.upper_inclusive) return `between ${v(lo)} and ${v(hi)}${u}`;
    return `${d.lower_inclusive ? 'at least' : 'greater than'} ${v(lo)}${u} and ${d.upper_inclusive ? 'at most' : 'less than'} ${v(hi)}${u}`;
  }
  if (lo !== null) return `${d.lower_inclusive ? 'at least' : 'greater than'} ${v(lo)}${u}`;
  if (hi !== null) return `${d.upper_inclusive ? 'at most' : 'less than'} ${v(hi)}${u}`;
  return d.allowed || 'within its range';
}

/**
 * @typedef {object} Described
 * @property {string | null} path   the document path the error is about (null: no field)
 * @property {string} text          the words to show
 * @property {ErrorDetail | null} detail
 */

/**
 * A thrown value in words for the page, its field named by `labelOf` (default: the unit table's
 * label) and its bounds in display units: {kind:'out_of_range', path:'pair.backlash', unit:'m',
 * lower:0, ...} → "Backlash must be greater than 0 mm".
 * @param {unknown} e
 * @param {{ labelOf?: (path: string) => string | null | undefined }} [options]
 * @returns {Described}
 */
export function describe(e, options = {}) {
  const d = errorDetail(e);
  if (!d) return { path: null, text: errorText(e), detail: null };
  const path = d.path && d.path !== '.' ? d.path : null;
  if (!path) return { path: null, text: d.message, detail: d };
  const labelOf = (/** @type {string} */ p) => (options.labelOf && options.labelOf(p)) || tableLabel(p);
  const refOf = (/** @type {string} */ p) => (options.labelOf && options.labelOf(p)) ? `the ${String(options.labelOf(p)).toLowerCase()}` : field(p)?.ref ?? p;
  const label = labelOf(path);
  switch (d.kind) {
    case 'out_of_range':
      return { path, text: `${label} must be ${ruleWords(d, refOf)}`, detail: d };
    case 'not_finite':
      return { path, text: `${label} must be a finite number`, detail: d };
    case 'missing':
      return { path, text: `${label} is required${d.other ? ` ${d.other.trim()}` : ''}`, detail: d };
    case 'conflict':
      return { path, text: `Give either ${d.other ? labelOf(d.other) : 'one form'} or ${label}, not both`, detail: d };
    default:
      return { path, text: d.message, detail: d };
  }
}
