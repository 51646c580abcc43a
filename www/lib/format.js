// @ts-check
// Number formatting shared by the page.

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
