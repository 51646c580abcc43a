// @ts-check
// The optimisation tab's design details (docs/model.md section 5): for the initial design, the
// document's reference designs (the preset's paper optimum) and each algorithm's best, Y_r with
// the operating case that sets it, every envelope case's worst total, the bounds the design sits
// on and each constraint's slack, and how many of the run's designs failed to simulate. Pure
// rendering into the table `opt-design` of optimisation-markup.js; optimisation.js calls
// renderDesigns after every result update.
import { el } from '../lib/dom.js';

/**
 * @typedef {{ name: string, design: any, run: any }} Row
 */

/** "stages[0].mass lower, excitation.harmonics[0].amplitude upper" (— when none). */
function activeWords(/** @type {any} */ active) {
  if (!active) return '–';
  const b = active.bounds.map((/** @type {any} */ a) => `${a.parameter} at ${a.bound}`);
  return b.length ? b.join(', ') : 'none';
}

/** "synchroniser inertia: slack 2.5e-9 (active)" per constraint. */
function slackWords(/** @type {any} */ active) {
  if (!active || !active.constraints.length) return '–';
  return active.constraints
    .map((/** @type {any} */ c) => `${c.name}: slack ${Number(c.slack).toPrecision(3)}${c.active ? ' (active)' : ''}`)
    .join('; ');
}

/**
 * Fills `table` with one row per design: name, Y_r (dB), the case that sets it, each envelope
 * case's worst total (dB), the active bounds, the constraints' slack and the failed evaluations.
 * @param {HTMLTableElement} table
 * @param {any} initial `initialDesign`'s result (with `references`)
 * @param {{ name: string, run: any }[]} runs the finished runs, named
 */
export function renderDesigns(table, initial, runs) {
  table.textContent = '';
  if (!initial) return;
  /** @type {Row[]} */
  const rows = [{ name: 'Initial', design: initial, run: null }];
  for (const r of initial.references || []) rows.push({ name: `Reference: ${r.name}`, design: r.error ? null : r, run: null });
  for (const { name, run } of runs) rows.push({ name, design: run.best, run });
  const cases = (initial.cases || []).map((/** @type {any} */ c) => c.name);
  const head = el('tr');
  head.append(el('th', '', 'Design'), el('th', '', 'Y_r (dB)'), el('th', '', 'Worst case'));
  for (const c of cases) head.append(el('th', '', `${c} (dB)`));
  head.append(el('th', '', 'Active bounds'), el('th', '', 'Constraints'), el('th', '', 'Failed designs'));
  const thead = el('thead');
  thead.append(head);
  const tbody = el('tbody');
  for (const { name, design, run } of rows) {
    const tr = el('tr');
    tr.dataset.design = name;
    tr.append(el('th', '', name));
    if (!design) {
      const td = el('td', '', 'its evaluation failed');
      td.colSpan = 5 + cases.length;
      tr.append(td);
      tbody.append(tr);
      continue;
    }
    tr.append(el('td', 'num total', design.worst_db.toFixed(2)), el('td', '', design.worst_case || '–'));
    for (let k = 0; k < cases.length; k++) {
      const c = design.cases && design.cases[k];
      tr.append(el('td', 'num', c ? c.worst_db.toFixed(2) : '–'));
    }
    tr.append(el('td', '', activeWords(design.active)), el('td', '', slackWords(design.active)));
    tr.append(el('td', 'num', run ? `${run.failed_evaluations} of ${run.evaluations}` : '–'));
    tbody.append(tr);
  }
  const caption = el('caption', '', typeof initial.floor_db === 'number'
    ? `Noise floor ${initial.floor_db.toFixed(2)} dB (L_basic + 10 lg of the rattling idlers per speed): no design's Y_r can be lower.`
    : '');
  table.append(caption, thead, tbody);
}
