// @ts-check
// Number formatting shared by the page, and form fields that show a few digits over an exact value.

/** SI → display units, as www/lib/units.js's fromSI (display = SI × factor). */
const fromSI = (/** @type {number} */ si, /** @type {number} */ factor) => (factor === 1 ? si : si / (1 / factor));

/** A number rounded to `digits` significant digits, shortest form: 0.30000000000000004 → "0.3". */
export const fmt = (/** @type {number} */ v, digits = 12) => String(+Number(v).toPrecision(digits));

/** An English ordinal: 1 → "1st", 3 → "3rd", 11 → "11th". */
export function ordinal(/** @type {number} */ n) {
  const s = ['th', 'st', 'nd', 'rd'];
  const v = n % 100;
  return `${n}${s[(v - 20) % 10] || s[v] || s[0]}`;
}

/** A value for a read-out: 4 significant digits, exponent form when very large or small. */
export function fmtValue(/** @type {number} */ v) {
  if (!Number.isFinite(v)) return String(v);
  const a = Math.abs(v);
  return a !== 0 && (a >= 1e5 || a < 1e-3) ? v.toExponential(3) : String(+v.toPrecision(4));
}

/** Significant digits a form field shows (the exact value stays underneath: setExact). */
export const FIELD_DIGITS = 6;

/**
 * Shows an SI value in a field in display units (display = SI × factor), rounded to
 * FIELD_DIGITS significant digits so it reads well (2π shows 6.28319, 0.0003 m shows 0.3 mm),
 * and keeps the exact value underneath (`data-exact`, also its tooltip): until the field is
 * edited, exactValue reads back that exact number, so a preset, a link or a file runs exactly
 * what it says and Copy link / Save state give its every digit back.
 * @param {HTMLInputElement} input
 * @param {number} si
 * @param {number} factor
 */
export function setExact(input, si, factor = 1) {
  input.value = fmt(fromSI(si, factor), FIELD_DIGITS);
  input.dataset.exact = String(si);
  input.dataset.shown = input.value;
  const full = String(+fromSI(si, factor).toPrecision(15));
  if (full !== input.value) input.title = `exactly ${full}`;
  else input.removeAttribute('title');
}

/**
 * The SI value of a field filled by setExact: its exact value while the field shows what
 * setExact wrote, else `typed` (the SI value of what is typed now). A field never filled by
 * setExact gives `typed`.
 */
export function exactValue(/** @type {HTMLInputElement} */ input, /** @type {number} */ typed) {
  return input.dataset.exact !== undefined && input.value === input.dataset.shown ? Number(input.dataset.exact) : typed;
}
