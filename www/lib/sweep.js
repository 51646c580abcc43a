// @ts-check
// What the Bifurcation and Regime map panels share about swept parameters: their list (from the
// unit table), names in documents, base values, default ranges, the parameter selects, and
// sweep or map documents with their scenario inline.
import { wasm } from './wasm.js';

export { sweepParameters as parameterList } from './units.js';

/** @typedef {ReturnType<typeof import('./units.js').sweepParameters>[number]} SweepParameter */

/** The canonical name of a swept parameter as a document may write it (`pair.backlash` → `backlash`). */
export const canonical = (/** @type {string} */ name) => {
  const n = name.replace(/^pair\./, '').replace(/^excitation\./, '');
  return n === 'amplitude' ? 'harmonics[0].amplitude' : n === 'phase' ? 'harmonics[0].phase' : n;
};

/** The scenario's own value of parameter p (SI). */
export function baseValue(/** @type {any} */ doc, /** @type {SweepParameter} */ p) {
  const m = /^harmonics\[(\d+)\]\.(amplitude|phase)$/.exec(p.name);
  if (m) return doc.excitation.harmonics[Number(m[1])][m[2]];
  if (p.name === 'period') return doc.excitation.period;
  return doc.pair[p.name];
}

/** A default range around the base value, in SI. */
export function defaultRange(/** @type {any} */ doc, /** @type {SweepParameter} */ p) {
  if (p.name === 'restitution') return [0.3, 0.9];
  if (p.name.endsWith('.phase')) return [0, 2 * Math.PI];
  const v = Number(baseValue(doc, p));
  if (!Number.isFinite(v) || v === 0) return p.name === 'drag_force' ? [0.05, 1] : [1, 10];
  return [0.5 * v, 1.5 * v];
}

/** Fills a parameter select with `params` and selects `value`. */
export function fillParameterSelect(/** @type {HTMLSelectElement} */ select, /** @type {SweepParameter[]} */ params, /** @type {string} */ value) {
  select.replaceChildren(...params.map((p) => {
    const o = document.createElement('option');
    o.value = p.name;
    o.textContent = `${p.label} (${p.unit})`;
    return o;
  }));
  select.value = value;
}

/** A copy of a sweep or map document with its scenario inline (a preset name is looked up). */
export function withScenario(/** @type {any} */ input, /** @type {string} */ what) {
  if (!input || typeof input !== 'object') throw new Error(`${what}: the document must be an object`);
  const doc = { ...input };
  if (typeof doc.scenario === 'string') doc.scenario = JSON.parse(wasm.preset(doc.scenario));
  if (!doc.scenario || !doc.scenario.excitation) throw new Error(`${what}: "scenario" must be a scenario document or a preset name`);
  return doc;
}

/** Workers for a sweep or map: one per core, at most 16. */
export const POOL_SIZE = Math.max(1, Math.min(16, navigator.hardwareConcurrency || 2));
