// @ts-check
// The page's ONE unit table. Documents and the core are in SI; the forms, messages, tables and
// exports show display units. Two parts:
//   SI_DISPLAY  SI unit → display unit and factor (display value = SI value × factor), the same
//               for every field of that unit (lengths in mm, times in ms, speeds in mm/s);
//   FIELDS      document field path → label (and symbol) and SI unit. A path pattern's `[]`
//               stands for any index; `{n}` in a label is the (first) index + 1.
// Paths are those of the documents (docs/web.md): a scenario's `pair.backlash`, a gearbox's
// `stages[2].mass`, a sweep's `steps`, a map's `x.from`, an optimisation's `variables[0].upper`.

import { PANELS } from '../panels.js';

/** @typedef {{ unit: string, factor: number }} Display */

/** @type {Record<string, Display>} */
export const SI_DISPLAY = {
  m: { unit: 'mm', factor: 1e3 },
  s: { unit: 'ms', factor: 1e3 },
  'm/s': { unit: 'mm/s', factor: 1e3 },
};

/** The display unit and factor of an SI unit (itself and 1 when it is shown as it is). */
export const displayOf = (/** @type {string} */ si) => SI_DISPLAY[si] || { unit: si, factor: 1 };

/**
 * @typedef {object} FieldEntry
 * @property {string} path     pattern, `[]` = any index
 * @property {string} label    words for the field ("Backlash"; "backlash" where a prefix names the stage)
 * @property {string} [symbol] the paper's symbol ("j"), added where a list needs it
 * @property {string} si       SI unit ('' when dimensionless)
 * @property {string} [ref]    how a message refers to this field's value ("the lower bound")
 */

/** @type {FieldEntry[]} */
export const FIELDS = [
  // a scenario (single pair; also the base of a sweep or a map)
  { path: 'pair.driver_radius', label: 'Driver radius', symbol: 'R_d', si: 'm' },
  { path: 'pair.mass', label: 'Idler mass', symbol: 'm', si: 'kg' },
  { path: 'pair.backlash', label: 'Backlash', symbol: 'j', si: 'm' },
  { path: 'pair.restitution', label: 'Restitution', symbol: 'r', si: '' },
  { path: 'pair.drag_force', label: 'Drag force', symbol: 'F', si: 'N' },
  { path: 'excitation.period', label: 'Base period', symbol: 'T', si: 's' },
  { path: 'excitation.harmonics[].order', label: 'Harmonic {n} order', si: '' },
  { path: 'excitation.harmonics[].amplitude', label: 'Harmonic {n} amplitude', symbol: 'H', si: 'rad/s' },
  { path: 'excitation.harmonics[].phase', label: 'Harmonic {n} phase', si: 'rad' },
  { path: 'run.transient_periods', label: 'Transient periods', si: '' },
  { path: 'run.record_periods', label: 'Recorded periods', si: '' },
  // a gearbox (stage fields are named after "Stage <name>: ")
  { path: 'stages[].name', label: 'name', si: '' },
  { path: 'stages[].idler_shaft', label: 'idler shaft', si: '' },
  { path: 'stages[].fixed_teeth', label: 'fixed-gear teeth', si: '' },
  { path: 'stages[].idler_teeth', label: 'idler teeth', si: '' },
  { path: 'stages[].mass', label: 'idler mass', si: 'kg' },
  { path: 'stages[].backlash', label: 'backlash', si: 'm' },
  { path: 'stages[].restitution', label: 'restitution', si: '' },
  { path: 'stages[].drag_force', label: 'drag force', si: 'N' },
  { path: 'noise.k', label: 'Correction factor k', si: '1/(N·s)' },
  { path: 'noise.l_basic', label: 'Basic level L_basic', si: 'dB' },
  // a sweep (from / to are in the swept parameter's unit)
  { path: 'from', label: 'From', si: '' },
  { path: 'to', label: 'To', si: '' },
  { path: 'steps', label: 'Values', si: '' },
  // a regime map
  { path: 'x.from', label: 'X from', si: '' },
  { path: 'x.to', label: 'X to', si: '' },
  { path: 'x.steps', label: 'X values', si: '' },
  { path: 'x.parameter', label: 'X parameter', si: '' },
  { path: 'y.from', label: 'Y from', si: '' },
  { path: 'y.to', label: 'Y to', si: '' },
  { path: 'y.steps', label: 'Y values', si: '' },
  { path: 'y.parameter', label: 'Y parameter', si: '' },
  // an optimisation
  { path: 'variables[].lower', label: 'Lower bound', si: '', ref: 'the lower bound' },
  { path: 'variables[].upper', label: 'Upper bound', si: '', ref: 'the upper bound' },
  { path: 'budget', label: 'True evaluations', si: '' },
  { path: 'seed', label: 'Seed', si: '' },
];

// A panel may declare the fields of its own documents (www/panels.js, `fields`): they join the table.
const BY_PATTERN = new Map([...FIELDS, ...PANELS.flatMap((p) => p.fields || [])].map((f) => [f.path, f]));

/**
 * @typedef {object} Field
 * @property {string} path    the concrete path asked for
 * @property {string} label   with `{n}` filled in
 * @property {string} symbol  '' when none
 * @property {string} si
 * @property {string} unit    display unit ('' when dimensionless)
 * @property {number} factor  display value = SI value × factor
 * @property {string} ref
 */

/**
 * The table's entry for a concrete path (`stages[2].backlash`), or null.
 * @param {string} path
 * @returns {Field | null}
 */
export function field(path) {
  const indices = [...path.matchAll(/\[(\d+)\]/g)].map((m) => Number(m[1]));
  const f = BY_PATTERN.get(path.replace(/\[\d+\]/g, '[]'));
  if (!f) return null;
  const label = f.label.replace('{n}', String((indices[0] ?? 0) + 1));
  const d = displayOf(f.si);
  return { path, label, symbol: f.symbol || '', si: f.si, unit: d.unit, factor: d.factor, ref: f.ref || `the ${label.toLowerCase()}` };
}

/**
 * The sweepable parameters of a scenario with `harmonics` harmonics, as sweep and map documents
 * name them (`backlash`, `harmonics[0].amplitude`), with their scenario path, words
 * ("Backlash j"), display unit and factor (SI × scale = display).
 * @param {number} harmonics
 */
export function sweepParameters(harmonics) {
  const names = ['backlash', 'mass', 'drag_force', 'restitution', 'driver_radius', 'period'];
  const paths = names.map((n) => (n === 'period' ? 'excitation.period' : `pair.${n}`));
  for (let k = 0; k < harmonics; k++) {
    names.push(`harmonics[${k}].amplitude`, `harmonics[${k}].phase`);
    paths.push(`excitation.harmonics[${k}].amplitude`, `excitation.harmonics[${k}].phase`);
  }
  return names.map((name, i) => {
    const f = /** @type {Field} */ (field(paths[i]));
    return { name, path: paths[i], label: f.symbol ? `${f.label} ${f.symbol}` : f.label, unit: f.unit || '–', si: f.si, scale: f.factor };
  });
}

// Display ↔ SI with the arithmetic the forms have always used (× 1e-3 to SI, ÷ 1e-3 back), so a
// value typed in mm gives the same SI double as before: 1 / 1e3 is exactly the double 1e-3.
/** SI value of a display value. */
export const toSI = (/** @type {number} */ v, /** @type {number} */ factor) => (factor === 1 ? v : v * (1 / factor));
/** Display value of an SI value. */
export const fromSI = (/** @type {number} */ si, /** @type {number} */ factor) => (factor === 1 ? si : si / (1 / factor));
