// @ts-check
// The Bifurcation tab's periodic orbits (docs/web.md, "Bifurcation"): continuation of the
// diagram's period-n orbit over its parameter range, drawn over the diagram (stable solid,
// unstable dashed, bifurcations marked), the list of bifurcations, the Floquet multipliers
// chart, and basins of attraction at one parameter value.
//
// Data flow: the diagram's sweep document (SI, from the Bifurcation form) + the period n → a
// continuation document → validateContinuation on every keystroke → "Continue branches" runs it
// in one worker (job `bifurcation.continue`: continueOrbits, progress per point); Cancel
// terminates that worker and the previous result stays. The basins form (display units: mm,
// mm/s) → a basins document → validateBasins → Run splits its rows into chunks handed to a pool
// of workers (job `bifurcation.basins`: basinsRows, typed arrays transferred); each chunk is
// merged exactly (mergeBasins) and drawn as it comes; Cancel keeps the rows computed.
import { wasm } from '../lib/wasm.js';
import { $, download } from '../lib/dom.js';
import { fmt as fmt12 } from '../lib/format.js';
import { describe, errorText } from '../lib/messages.js';
import { statusLine } from '../lib/status.js';
import { createPool } from '../lib/jobs.js';
import { fitCanvas, paint, unpaint, liveDelay } from '../lib/charts.js';
import { csvText } from '../lib/csv.js';
import { POOL_SIZE } from '../lib/sweep.js';
import { KIND_WORDS, continuationDocuments, mergeContinuations, withValue, rowChunks, basinsCsv, continuationCsv } from '../lib/orbits.js';

/** @typedef {import('../lib/sweep.js').SweepParameter} SweepParameter */
/** @typedef {import('../shell.js').ChartSpec} ChartSpec */

const fmt = (/** @type {number} */ v) => fmt12(v, 10);
const REDRAW_MS = 250;

/**
 * What the Bifurcation panel gives its orbits section.
 * @typedef {object} OrbitsHost
 * @property {() => ({ doc: any, param: SweepParameter } | null)} sweep  the sweep document as the form stands (SI, scenario inline) and its parameter; null while the form is invalid
 * @property {(c: any | null) => void} overlay   draws a continuation result over the diagram (null: none)
 * @property {(doc: any, label: string) => void} loadSweep   fills the diagram's form from a sweep document (SI) under a preset label
 * @property {() => void} shown   the section shows a new result: the panel's state changed
 * @property {() => boolean} visible   whether the tab is shown
 */

/**
 * Mounts the section on the Bifurcation tab.
 * @param {OrbitsHost} host
 */
export function mountOrbits(host) {
  const contPool = createPool();
  const basinsPool = createPool();
  const multCanvas = $('bif-mult-chart');
  const basinsCanvas = $('bif-basins-chart');
  const contStatus = statusLine($('bif-cont-status'));
  const basinsStatus = statusLine($('bif-basins-status'));
  /**
   * @type {{ cont: any, contDoc: any, display: { label: string, unit: string, scale: number } | null, contToken: number,
   *   contRunning: boolean, contCancelled: boolean, basins: any, basinsDoc: any, chunks: any[], basinsToken: number,
   *   basinsRunning: boolean, basinsCancelled: boolean, basinsTimer: number }}
   */
  const st = {
    cont: null, contDoc: null, display: null, contToken: 0, contRunning: false, contCancelled: false,
    basins: null, basinsDoc: null, chunks: [], basinsToken: 0, basinsRunning: false, basinsCancelled: false, basinsTimer: 0,
  };

  // ---------------------------------------------------------------- continuation

  /**
   * The continuation documents (SI) the forms describe, towards `to` and towards `from` from the
   * start value, or null with the problem shown.
   * @returns {{ docs: any[], param: SweepParameter, period: number, start: number, initial: { z: number, z_dot: number } | null, from: number, to: number } | null}
   */
  function contDocument() {
    $('bif-cont-error').textContent = '';
    for (const id of ['bif-cont-period', 'bif-cont-start', 'bif-cont-z', 'bif-cont-zdot']) $(id).removeAttribute('aria-invalid');
    const sweep = host.sweep();
    if (!sweep) {
      $('bif-cont-error').textContent = 'Correct the diagram\'s form above first: the branch is continued over its parameter and range.';
      $('bif-cont-run').disabled = true;
      return null;
    }
    const p = sweep.param;
    const number = (/** @type {string} */ id) => {
      const t = $(id).value.trim();
      return t === '' ? NaN : Number(t);
    };
    const period = number('bif-cont-period');
    const start = number('bif-cont-start') / p.scale;
    const [lo, hi] = [sweep.doc.from, sweep.doc.to].sort((a, b) => a - b);
    const fail = (/** @type {string} */ id, /** @type {string} */ text) => {
      $(id).setAttribute('aria-invalid', 'true');
      $('bif-cont-error').textContent = `${text.replace(/\.$/, '')}.`;
      $('bif-cont-run').disabled = true;
      return null;
    };
    if (!Number.isFinite(period)) return fail('bif-cont-period', 'Period n: enter a whole number');
    if (!Number.isFinite(start)) return fail('bif-cont-start', 'Start at: enter a number');
    // Compared in display units, as typed: the range's ends in SI may differ in the last digit.
    const shown = start * p.scale;
    if (shown < lo * p.scale * (1 - 1e-12) - 1e-300 || shown > hi * p.scale * (1 + 1e-12) + 1e-300) {
      return fail('bif-cont-start', `Start at must be between ${fmt(lo * p.scale)} and ${fmt(hi * p.scale)} ${p.unit} (the diagram's range)`);
    }
    const near = (/** @type {number} */ v) => Math.abs(v - start) <= 1e-12 * Math.max(Math.abs(v), Math.abs(start));
    const s0 = near(sweep.doc.from) ? sweep.doc.from : near(sweep.doc.to) ? sweep.doc.to : start;
    const [gz, gv] = [number('bif-cont-z'), number('bif-cont-zdot')];
    const blank = (/** @type {string} */ id) => $(id).value.trim() === '';
    if (blank('bif-cont-z') !== blank('bif-cont-zdot')) return fail(blank('bif-cont-z') ? 'bif-cont-z' : 'bif-cont-zdot', 'Starting guess: give both z and ż, or neither');
    if (!blank('bif-cont-z') && !(Number.isFinite(gz) && Number.isFinite(gv))) return fail('bif-cont-z', 'Starting guess: enter numbers');
    const initial = blank('bif-cont-z') ? null : { z: gz / 1e3, z_dot: gv / 1e3 };
    const docs = continuationDocuments(sweep.doc, period, s0, initial);
    try {
      for (const doc of docs) wasm.validateContinuation(JSON.stringify(doc));
    } catch (e) {
      const d = describe(e, { labelOf: (path) => (path === p.path ? `${p.label} (from or to)` : null) });
      const id = d.path === 'initial.z' ? 'bif-cont-z' : d.path === 'initial.z_dot' ? 'bif-cont-zdot' : !d.path || d.path === 'period' ? 'bif-cont-period' : 'bif-cont-start';
      return fail(id, d.text);
    }
    $('bif-cont-run').disabled = st.contRunning;
    return { docs, param: p, period, start: s0, initial, from: sweep.doc.from, to: sweep.doc.to };
  }

  function drawMultipliers() {
    if (!st.cont || !host.visible()) return;
    $('bif-mult-placeholder').hidden = true;
    fitCanvas(multCanvas, 0.5, 340, 560);
    try {
      paint(multCanvas, (c, r, o) => wasm.drawMultipliers(c, st.cont, r, o));
    } catch (e) {
      contStatus(`Cannot draw the multipliers: ${errorText(e)}`, true);
    }
  }

  function showList() {
    const body = $('bif-cont-list').querySelector('tbody');
    body.replaceChildren();
    const r = st.cont;
    const d = /** @type {{ label: string, unit: string, scale: number }} */ (st.display);
    if (!r) {
      $('bif-cont-summary').textContent = '';
      return;
    }
    const mu = (/** @type {number[]} */ m) => (m[1] === 0 ? fmt12(m[0], 4) : `${fmt12(m[0], 4)} ${m[1] < 0 ? '−' : '+'} ${fmt12(Math.abs(m[1]), 4)}i`);
    for (const b of r.bifurcations) {
      const tr = document.createElement('tr');
      tr.dataset.kind = b.kind;
      tr.dataset.value = String(b.value);
      for (const text of [/** @type {Record<string, string>} */ (KIND_WORDS)[b.kind] || b.kind, `${fmt12(b.value * d.scale, 8)} ${d.unit}`, String(b.period), `${mu(b.multipliers[0])}, ${mu(b.multipliers[1])}`]) {
        const td = document.createElement('td');
        td.textContent = text;
        tr.append(td);
      }
      body.append(tr);
    }
    if (r.bifurcations.length === 0) {
      const tr = document.createElement('tr');
      const td = document.createElement('td');
      td.colSpan = 4;
      td.textContent = 'No bifurcation on the branches over this range.';
      tr.append(td);
      body.append(tr);
    }
    const orbits = r.branches.reduce((/** @type {number} */ n, /** @type {any} */ b) => n + b.points.length, 0);
    const periods = r.branches.map((/** @type {any} */ b) => `period ${b.period} (${b.origin})`).join(', ');
    $('bif-cont-summary').textContent = `${r.branches.length} branch${r.branches.length === 1 ? '' : 'es'}: ${periods}; ${orbits} orbits; ${r.termination}.`;
  }

  function showContinued() {
    const ok = Boolean(st.cont);
    host.overlay(ok ? { ...st.cont, from: st.contDoc.from, to: st.contDoc.to } : null);
    showList();
    if (ok) drawMultipliers();
    else {
      unpaint(multCanvas);
      $('bif-mult-placeholder').hidden = false;
    }
    $('bif-cont-csv').disabled = !ok;
    $('bif-cont-json').disabled = !ok;
  }

  async function runContinuation() {
    const made = contDocument();
    if (!made || st.contRunning) return;
    const token = ++st.contToken;
    st.contRunning = true;
    st.contCancelled = false;
    $('bif-cont-run').disabled = true;
    $('bif-cont-cancel').disabled = false;
    $('bif-cont-progress').value = 0;
    const t0 = performance.now();
    const n = made.docs.length;
    const directions = n === 2 ? ' both ways from the start value' : '';
    contStatus(`Continuing${directions}… 0 orbits`);
    /** @type {any[]} */
    const results = [];
    const fractions = made.docs.map(() => 0);
    const points = made.docs.map(() => 0);
    try {
      const jobs = made.docs.map((doc) => ({ type: 'bifurcation.continue', json: JSON.stringify(doc) }));
      await contPool.run(jobs, { size: n, onReply: (msg, job) => {
        if (token !== st.contToken) return;
        if (msg.type === 'progress') {
          fractions[job] = Math.max(0, Math.min(1, msg.fraction));
          points[job] = msg.points;
          $('bif-cont-progress').value = fractions.reduce((a, b) => a + b, 0) / n;
          contStatus(`Continuing${directions}… ${points.reduce((a, b) => a + b, 0)} orbits`);
        } else if (msg.type === 'continued') {
          results[job] = msg.result;
        }
      } });
      if (token !== st.contToken) return;
      const result = mergeContinuations(results);
      st.cont = result;
      st.contDoc = { from: made.from, to: made.to, period: made.period, start: made.start, documents: made.docs };
      st.display = { label: made.param.label, unit: made.param.unit, scale: made.param.scale };
      $('bif-cont-progress').value = 1;
      contDone();
      showContinued();
      host.shown();
      const s = ((performance.now() - t0) / 1000).toFixed(1);
      contStatus(`Done in ${s} s: ${result.bifurcations.length} bifurcation${result.bifurcations.length === 1 ? '' : 's'} on ${result.branches.length} branch${result.branches.length === 1 ? '' : 'es'}.`);
    } catch (e) {
      if (token !== st.contToken) return;
      contDone();
      const kept = st.cont ? 'the previous branches stay shown' : 'nothing was continued';
      if (st.contCancelled) contStatus(`Cancelled; ${kept}.`);
      else {
        const d = describe(e);
        contStatus(`${d.text.replace(/[.\s]+$/, '')}; ${kept}.`, true);
      }
    }
  }

  function contDone() {
    st.contRunning = false;
    $('bif-cont-cancel').disabled = true;
    $('bif-cont-run').disabled = !contDocument();
  }

  function exportContCsv() {
    const d = /** @type {{ label: string, unit: string, scale: number }} */ (st.display);
    const { head, rows } = continuationCsv(st.cont, d);
    download(`continuation-${st.cont.parameter.replace(/[^\w]+/g, '_')}.csv`, 'text/csv', csvText(head, rows));
  }

  function exportContJson() {
    const out = { documents: st.contDoc.documents, start: st.contDoc.start, units: { value: st.cont.unit, z: 'm', z_dot: 'm/s', intensities: 'N·s', x: 'm', multipliers: '–' }, ...st.cont };
    download(`continuation-${st.cont.parameter.replace(/[^\w]+/g, '_')}.json`, 'application/json', JSON.stringify(out, null, 1));
  }

  // ---------------------------------------------------------------- basins

  /** The basins document (SI) the form describes, or null with the problems shown. */
  function basinsDocument() {
    $('bif-basins-error').textContent = '';
    $('bif-basins-form').querySelectorAll('[aria-invalid]').forEach((/** @type {Element} */ el) => el.removeAttribute('aria-invalid'));
    const sweep = host.sweep();
    const problems = [];
    const num = (/** @type {string} */ id, /** @type {string} */ label) => {
      const t = $(id).value.trim();
      if (t === '' || !Number.isFinite(Number(t))) {
        problems.push([id, `${label}: enter a number`]);
        return 0;
      }
      return Number(t);
    };
    if (!sweep) problems.push(['bif-basins-value', 'Correct the diagram\'s form above first: the basins are of its scenario']);
    const value = num('bif-basins-value', 'Parameter value');
    const doc = {
      scenario: sweep ? withValue(sweep.doc.scenario, sweep.param.path, value / sweep.param.scale) : null,
      z: { from: num('bif-basins-z-from', 'z₀ from') / 1e3, to: num('bif-basins-z-to', 'z₀ to') / 1e3, steps: num('bif-basins-z-steps', 'z₀ steps') },
      z_dot: { from: num('bif-basins-v-from', 'ż₀ from') / 1e3, to: num('bif-basins-v-to', 'ż₀ to') / 1e3, steps: num('bif-basins-v-steps', 'ż₀ steps') },
      transient: num('bif-basins-transient', 'Transient periods'),
      max_period: num('bif-basins-max-period', 'Largest period n'),
    };
    let view = null;
    if (problems.length === 0 && sweep) {
      try {
        view = wasm.validateBasins(JSON.stringify(doc));
        $('bif-basins-plan').textContent = `${view.cells} initial states (${view.z.length} × ${view.z_dot.length}), each run ${view.transient} + ${view.record} periods, on ${Math.min(POOL_SIZE, view.rows)} worker${Math.min(POOL_SIZE, view.rows) > 1 ? 's' : ''}.`;
      } catch (e) {
        const d = describe(e, { labelOf: (path) => (path.startsWith('scenario.') || path === sweep.param.path ? 'Parameter value' : null) });
        /** @type {Record<string, string>} */
        const inputs = {
          'z.from': 'bif-basins-z-from', 'z.to': 'bif-basins-z-to', 'z.steps': 'bif-basins-z-steps',
          'z_dot.from': 'bif-basins-v-from', 'z_dot.to': 'bif-basins-v-to', 'z_dot.steps': 'bif-basins-v-steps',
          transient: 'bif-basins-transient', max_period: 'bif-basins-max-period',
        };
        problems.push([(d.path && inputs[d.path]) || 'bif-basins-value', d.text]);
      }
    }
    for (const [id, text] of problems) {
      const box = $('bif-basins-error');
      box.textContent = box.textContent ? `${box.textContent} ${text}.` : `${text}.`;
      $(id).setAttribute('aria-invalid', 'true');
    }
    $('bif-basins-run').disabled = st.basinsRunning || !view;
    return view ? { doc, view } : null;
  }

  function drawBasins() {
    st.basinsTimer = 0;
    if (!st.basins || !host.visible()) return;
    $('bif-basins-placeholder').hidden = true;
    fitCanvas(basinsCanvas, 0.5, 340, 560);
    try {
      paint(basinsCanvas, (c, r, o) => wasm.drawBasins(c, st.basins, r, o));
    } catch (e) {
      basinsStatus(`Cannot draw the basins: ${errorText(e)}`, true);
    }
  }
  const scheduleBasins = () => {
    if (!st.basinsTimer) st.basinsTimer = setTimeout(drawBasins, liveDelay(basinsCanvas, REDRAW_MS));
  };

  function basinsSummary() {
    const b = st.basins;
    if (!b) {
      $('bif-basins-summary').textContent = '';
      return;
    }
    const words = b.attractors.map((/** @type {any} */ a) => `A${a.index}: period ${a.period}, ${fmt12(a.impacts_per_period, 4)} impact${a.impacts_per_period === 1 ? '' : 's'}/period${a.sticks ? ', sticking' : ''} (${a.cells} cells)`);
    if (b.not_periodic_cells) words.push(`not periodic within n ≤ ${b.max_period}: ${b.not_periodic_cells} cells`);
    if (b.pending_cells) words.push(`not computed: ${b.pending_cells} cells`);
    $('bif-basins-summary').textContent = `${b.attractors.length} attractor${b.attractors.length === 1 ? '' : 's'}: ${words.join('; ')}.`;
  }

  async function runBasins() {
    const made = basinsDocument();
    if (!made || st.basinsRunning) return;
    const token = ++st.basinsToken;
    const json = JSON.stringify(made.doc);
    const v = made.view;
    const chunks = rowChunks(v.rows, POOL_SIZE);
    const workers = Math.min(POOL_SIZE, chunks.length);
    st.basinsRunning = true;
    st.basinsCancelled = false;
    st.chunks = [];
    st.basinsDoc = made.doc;
    st.basins = wasm.mergeBasins(json, []);
    $('bif-basins-run').disabled = true;
    $('bif-basins-cancel').disabled = false;
    $('bif-basins-csv').disabled = true;
    $('bif-basins-json').disabled = true;
    $('bif-basins-progress').value = 0;
    /** @type {number[]} */
    const done = chunks.map(() => 0);
    const t0 = performance.now();
    const status = () => {
      const n = done.reduce((a, b) => a + b, 0);
      $('bif-basins-progress').value = n / v.cells;
      basinsStatus(`Running… ${n} of ${v.cells} initial states on ${workers} worker${workers > 1 ? 's' : ''}`);
    };
    status();
    drawBasins();
    try {
      await basinsPool.run(chunks.map(([fromRow, toRow]) => ({ type: 'bifurcation.basins', json, fromRow, toRow })), { size: workers, onReply: (msg, job) => {
        if (token !== st.basinsToken) return;
        if (msg.type === 'progress') {
          done[job] = msg.done;
        } else if (msg.type === 'basins-rows') {
          done[job] = (msg.chunk.to_row - msg.chunk.from_row) * v.z.length;
          st.chunks.push(msg.chunk);
          st.basins = wasm.mergeBasins(json, st.chunks);
          scheduleBasins();
        }
        status();
      } });
      if (token !== st.basinsToken) return;
      basinsDone();
      drawBasins();
      host.shown();
      basinsStatus(`Done in ${((performance.now() - t0) / 1000).toFixed(1)} s: ${v.cells} initial states on ${workers} worker${workers > 1 ? 's' : ''}.`);
    } catch (e) {
      if (token !== st.basinsToken) return;
      basinsDone();
      drawBasins();
      const kept = `the ${st.basins.cells.length - st.basins.pending_cells} initial states computed stay drawn and can be exported`;
      if (st.basinsCancelled) basinsStatus(`Cancelled after ${st.chunks.length} of ${chunks.length} row chunks; ${kept}.`);
      else basinsStatus(`${describe(e).text.replace(/[.\s]+$/, '')}; ${kept}.`, true);
    }
    basinsSummary();
  }

  function basinsDone() {
    st.basinsRunning = false;
    $('bif-basins-cancel').disabled = true;
    const some = Boolean(st.basins) && st.basins.pending_cells < st.basins.cells.length;
    $('bif-basins-csv').disabled = !some;
    $('bif-basins-json').disabled = !some;
    basinsDocument();
  }

  function exportBasinsCsv() {
    const { head, rows } = basinsCsv(st.basins);
    download('basins.csv', 'text/csv', csvText(head, rows));
  }

  function exportBasinsJson() {
    const out = { document: st.basinsDoc, units: { z: 'm', z_dot: 'm/s', intensities: 'N·s' }, ...st.basins };
    download('basins.json', 'application/json', JSON.stringify(out, null, 1));
  }

  // ---------------------------------------------------------------- defaults, state, events

  /** Proposes the basins grid of the diagram's scenario: its parameter mid-range, the whole gap there and ± the driver's pitch-line speed there. */
  function proposeBasins() {
    const sweep = host.sweep();
    if (!sweep) return;
    const p = sweep.param;
    const mid = (sweep.doc.from + sweep.doc.to) / 2;
    // The scenario at that value: its gap and speeds (the default diagram sweeps the backlash itself).
    const s = withValue(sweep.doc.scenario, p.path, mid);
    $('bif-basins-value').value = fmt(mid * p.scale);
    $('bif-cont-start').value = fmt(sweep.doc.from * p.scale);
    const vs = s.pair.driver_radius * s.excitation.harmonics.reduce((/** @type {number} */ a, /** @type {any} */ h) => a + Math.abs(h.amplitude), 0);
    $('bif-basins-z-from').value = '0';
    $('bif-basins-z-to').value = fmt(s.pair.backlash * 1e3);
    $('bif-basins-z-steps').value = '21';
    $('bif-basins-v-from').value = fmt(-vs * 1e3);
    $('bif-basins-v-to').value = fmt(vs * 1e3);
    $('bif-basins-v-steps').value = '21';
    $('bif-basins-transient').value = '200';
    $('bif-basins-max-period').value = '8';
  }

  for (const name of wasm.continuationPresetNames()) {
    const o = document.createElement('option');
    o.value = name;
    o.textContent = name === 'continue-bouncing-ball' ? 'Bouncing ball: fold and period doubling (continue-bouncing-ball)' : name;
    $('bif-cont-preset').append(o);
  }
  /** Opens a continuation preset: its scenario, parameter and range in the diagram's form, its start, guess and period here. */
  function openPreset(/** @type {string} */ name) {
    const c = JSON.parse(wasm.continuationPreset(name));
    const scenario = typeof c.scenario === 'string' ? JSON.parse(wasm.preset(c.scenario)) : c.scenario;
    const [from, to] = [c.from, c.to].sort((a, b) => a - b);
    const run = { transient_periods: 60, record_periods: 20, ...(c.run || {}) };
    host.loadSweep({ notes: c.notes, scenario, parameter: c.parameter, from, to, steps: 40, start: 'cold', direction: 'forward', run }, `Continuation: ${name}`);
    const p = /** @type {any} */ (host.sweep()).param;
    $('bif-cont-period').value = String(c.period ?? 1);
    $('bif-cont-start').value = fmt(c.from * p.scale);
    $('bif-cont-z').value = c.initial ? fmt(c.initial.z * 1e3) : '';
    $('bif-cont-zdot').value = c.initial ? fmt(c.initial.z_dot * 1e3) : '';
    $('bif-cont-preset').value = name;
    contDocument();
  }
  $('bif-cont-preset').addEventListener('change', () => {
    if ($('bif-cont-preset').value) openPreset($('bif-cont-preset').value);
  });
  $('bif-cont-form').addEventListener('input', (/** @type {any} */ e) => {
    if (e.target.id !== 'bif-cont-preset') contDocument();
  });
  $('bif-cont-form').addEventListener('submit', (/** @type {Event} */ e) => {
    e.preventDefault();
    runContinuation();
  });
  $('bif-cont-cancel').addEventListener('click', () => {
    if (!st.contRunning) return;
    st.contCancelled = true;
    contPool.cancel();
  });
  $('bif-cont-csv').addEventListener('click', exportContCsv);
  $('bif-cont-json').addEventListener('click', exportContJson);
  $('bif-basins-form').addEventListener('input', () => basinsDocument());
  $('bif-basins-form').addEventListener('submit', (/** @type {Event} */ e) => {
    e.preventDefault();
    runBasins();
  });
  $('bif-basins-cancel').addEventListener('click', () => {
    if (!st.basinsRunning) return;
    st.basinsCancelled = true;
    basinsPool.cancel();
  });
  $('bif-basins-csv').addEventListener('click', exportBasinsCsv);
  $('bif-basins-json').addEventListener('click', exportBasinsJson);
  proposeBasins();

  /** @type {Record<string, ChartSpec>} */
  const charts = {
    'bif-mult-chart': {
      title: 'multipliers chart',
      file: 'multipliers',
      svg: (w, h) => wasm.multipliersSvg(st.cont, w, h),
      points() {
        const d = st.display;
        if (!st.cont || !d) return [];
        return st.cont.branches.flatMap((/** @type {any} */ b) => b.points.flatMap((/** @type {any} */ p) => p.multipliers.map((/** @type {number[]} */ m, /** @type {number} */ k) => ({
          x: m[0],
          y: m[1],
          text: `μ${k + 1} = ${fmt12(m[0], 4)}${m[1] ? ` ${m[1] < 0 ? '−' : '+'} ${fmt12(Math.abs(m[1]), 4)}i` : ''} (|μ| ${fmt12(Math.hypot(m[0], m[1]), 4)}), period ${b.period}, ${d.label} ${fmt12(p.value * d.scale, 6)} ${d.unit}, ${p.stable ? 'stable' : 'unstable'}`,
        }))));
      },
    },
    'bif-basins-chart': {
      title: 'basins chart',
      file: 'basins',
      svg: (w, h) => wasm.basinsSvg(st.basins, w, h),
      points() {
        const b = st.basins;
        if (!b) return [];
        const nz = b.z.length;
        const byIndex = new Map(b.attractors.map((/** @type {any} */ a) => [a.index, a]));
        return b.cells.map((/** @type {number | null} */ c, /** @type {number} */ k) => {
          const a = c === null ? null : byIndex.get(c);
          const what = c === null ? 'not computed yet' : a ? `A${a.index}: period ${a.period}${a.sticks ? ', sticking' : ''}` : 'not periodic';
          return { x: b.z[k % nz] * 1e3, y: b.z_dot[Math.floor(k / nz)] * 1e3, text: `z₀ ${fmt12(b.z[k % nz] * 1e3, 4)} mm, ż₀ ${fmt12(b.z_dot[Math.floor(k / nz)] * 1e3, 4)} mm/s: ${what}` };
        });
      },
    },
  };

  return {
    charts,
    /** The section's part of the panel state: the period n and the basins form (SI). */
    getState() {
      const c = contDocument();
      const b = basinsDocument();
      /** @type {any} */
      const out = {};
      if (c) out.continuation = { period: c.period, start: c.start, ...(c.initial ? { initial: c.initial } : {}) };
      if (b) out.basins = { value: Number($('bif-basins-value').value) / (/** @type {any} */ (host.sweep())).param.scale, z: b.doc.z, z_dot: b.doc.z_dot, transient: b.doc.transient, max_period: b.doc.max_period };
      return out;
    },
    /** Fills the section from a panel state (after the diagram's form); forgets the results shown. */
    setState(/** @type {any} */ s) {
      for (const pool of [contPool, basinsPool]) if (pool.running) pool.cancel();
      st.contToken++;
      st.basinsToken++;
      st.contRunning = false;
      st.basinsRunning = false;
      st.cont = null;
      st.basins = null;
      showContinued();
      unpaint(basinsCanvas);
      $('bif-basins-placeholder').hidden = false;
      basinsSummary();
      proposeBasins();
      const sweep = host.sweep();
      const c = s.continuation || {};
      if (c.period !== undefined) $('bif-cont-period').value = String(c.period);
      if (typeof c.start === 'number' && sweep) $('bif-cont-start').value = fmt(c.start * sweep.param.scale);
      $('bif-cont-z').value = c.initial ? fmt(c.initial.z * 1e3) : '';
      $('bif-cont-zdot').value = c.initial ? fmt(c.initial.z_dot * 1e3) : '';
      const b = s.basins;
      if (b && sweep) {
        if (typeof b.value === 'number') $('bif-basins-value').value = fmt(b.value * sweep.param.scale);
        const axis = (/** @type {string} */ key, /** @type {string} */ id) => {
          const a = b[key] || {};
          if (typeof a.from === 'number') $(`bif-basins-${id}-from`).value = fmt(a.from * 1e3);
          if (typeof a.to === 'number') $(`bif-basins-${id}-to`).value = fmt(a.to * 1e3);
          if (typeof a.steps === 'number') $(`bif-basins-${id}-steps`).value = String(a.steps);
        };
        axis('z', 'z');
        axis('z_dot', 'v');
        if (typeof b.transient === 'number') $('bif-basins-transient').value = String(b.transient);
        if (typeof b.max_period === 'number') $('bif-basins-max-period').value = String(b.max_period);
      }
      $('bif-cont-preset').value = '';
      $('bif-cont-cancel').disabled = true;
      $('bif-basins-cancel').disabled = true;
      contStatus('');
      basinsStatus('');
      contDocument();
      basinsDocument();
    },
    /** Redraws the section's charts (tab shown, resize). */
    redraw() {
      drawMultipliers();
      drawBasins();
    },
    /** Validates both forms again (the diagram's form changed). */
    revalidate() {
      contDocument();
      basinsDocument();
    },
    openPreset,
    /** For scripts: runs the continuation / the basins as the forms stand. */
    runContinuation,
    runBasins,
  };
}
