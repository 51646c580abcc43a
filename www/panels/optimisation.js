// @ts-check
// The Optimisation panel (paper section 4.2, Fig. 17).
//
// Data flow: preset (optimizePreset, JSON in SI) → its base gearbox (validateGearbox) gives every
// candidate variable (per stage mass kg, backlash mm, drag N, restitution –; per harmonic H rad/s)
// with its initial value → the variables table (a checkbox and lower / upper bounds in display
// units per candidate), algorithm checkboxes, budget, seed, seeds, periods → on every keystroke the form
// is read back into an optimisation document (SI) merged over the preset's (constraints and sbo
// settings are kept) and checked with validateOptimization; messages (from the error's detail) go
// next to their field in display units and Run is refused while any is shown. Run computes the
// initial design (initialDesign, main thread, one gearbox evaluation) and runs one job
// `optimisation.algorithm` per seed and selected algorithm (the document with `seed` = seed + k
// and one seed) on a pool of at most navigator.hardwareConcurrency workers, the first seed's jobs
// first, the rest queued. As each run of the first seed arrives the convergence chart, the table,
// the before/after chart of the best overall and (surrogate loop) the Kriging fit chart are
// redrawn: the first complete comparison. With 2 or more seeds every finished run (its seed
// added) goes into optimizationStatistics, and the median / interquartile band chart, the table
// of median [Q1, Q3] per algorithm and the pairwise wins are redrawn as seeds finish. A run that comes back `failed` (or a job that throws) is reported by
// name with its error in its progress row, under the convergence chart, in the chart's legend and
// in the status line ("GA failed: …", "Done: 3 of 4 algorithms (1 failed)"). Cancel terminates
// the pool; finished runs and seeds stay drawn and exportable.
import { wasm } from '../lib/wasm.js';
import { $, el, download, fillOptions, selectOpened, refusalWords } from '../lib/dom.js';
import { fmt } from '../lib/format.js';
import { field, toSI, fromSI } from '../lib/units.js';
import { describe, errorDetail, errorText } from '../lib/messages.js';
import { statusLine } from '../lib/status.js';
import { createPool, Cancelled } from '../lib/jobs.js';
import { fitCanvas, paint, unpaint } from '../lib/charts.js';
import { csvText } from '../lib/csv.js';
import { finishedStatus, cancelledStatus, failureText } from './optimisation-status.js';
import { renderDesigns } from './optimisation-design.js';
import { mountSensitivity } from './sensitivity.js';
import { pinBeforeAfter } from './compare.js';
import { checkWork, readLimits, fieldHints, showFieldHints, idlerScenarioJson, jobLimit } from '../lib/limits.js';

const DEFAULT_PRESET = 'optimize-table2';
const PRESET_LABELS = { 'optimize-table2': 'Table 2 gearbox: 5 masses + 5 backlashes (paper Fig. 17)' };
const ALGORITHMS = [
  { key: 'de', name: 'DE' },
  { key: 'sa', name: 'SA' },
  { key: 'ga', name: 'GA' },
  { key: 'sbo', name: 'Kriging loop' },
];
const ALG_NAME = Object.fromEntries(ALGORITHMS.map((a) => [a.key, a.name]));
// Candidate kinds of a stage: document key; words, display unit and factor from the unit table.
const KINDS = ['mass', 'backlash', 'drag_force', 'restitution'].map((key) => {
  const f = /** @type {import('../lib/units.js').Field} */ (field(`stages[0].${key}`));
  return { key, words: f.label, unit: f.unit || '–', factor: f.factor };
});

/** @param {import('../shell.js').PanelContext} ctx @returns {import('../shell.js').PanelRuntime} */
export function init(ctx) {
  const pool = createPool();
  const form = $('opt-form');
  const varsBody = $('opt-vars');
  const runButton = $('opt-run');
  const cancelButton = $('opt-cancel');
  const setStatus = statusLine($('opt-status'));
  const show = (/** @type {number} */ v, /** @type {number} */ factor) => fmt(fromSI(v, factor));

  const state = {
    /** @type {any} */ raw: null, // the preset's own document
    /** @type {any[]} */ candidates: [], // { parameter, label, unit, factor, initial, row, use, lower, upper }
    /** @type {string | null} */ json: null, // the current valid document (SI JSON text)
    valid: false,
    running: false,
    runId: 0,
    /** @type {any} */ result: null, // { json, doc, view, initial, runs: { key: run }, failures: { key: words }, elapsedMs: { key: ms }, started, order }
    /** @type {any} */ previous: null, // the result shown before this run: back if the run brings none
    visible: false,
  };

  // ---------------------------------------------------------------- form

  function stageNames(/** @type {import("../../packaging/node/rattlelab").GearboxValidation} */ g) {
    return g.stages.map((/** @type {any} */ s) => s.name);
  }

  function baseGearboxText(/** @type {any} */ doc) {
    return typeof doc.gearbox === 'string' ? wasm.gearboxPreset(doc.gearbox) : JSON.stringify(doc.gearbox);
  }

  function defaultBounds(/** @type {string} */ kind, /** @type {number} */ v) {
    if (kind === 'restitution') return [Math.max(0, v * 0.5), Math.min(1, v * 1.5)];
    if (kind === 'drag_force' || kind === 'amplitude') return [v * 0.5, v * 1.5 || 1];
    return [v * 0.5, v * 1.5];
  }

  function buildTable(/** @type {any} */ doc) {
    const g = wasm.validateGearbox(baseGearboxText(doc));
    const given = new Map(doc.variables.map((/** @type {any} */ v) => [v.parameter.replace(/^amplitude$/, 'excitation.harmonics[0].amplitude'), v]));
    const names = stageNames(g);
    state.candidates = [];
    g.stages.forEach((st, i) => {
      for (const k of KINDS) {
        const v = k.key === 'drag_force' ? st.drag_force : /** @type {any} */ (st)[k.key];
        if (v === null || v === undefined) continue; // drag differing by speed: not a single variable
        state.candidates.push({ parameter: `stages[${i}].${k.key}`, label: `Stage ${names[i]}: ${k.words}`, kind: k.key, unit: k.unit, factor: k.factor, initial: v });
      }
    });
    g.excitation.harmonics.forEach((h, k) => {
      state.candidates.push({ parameter: `excitation.harmonics[${k}].amplitude`, label: `Input excitation: harmonic ${k + 1} (order ${h.order}) amplitude H`, kind: 'amplitude', unit: 'rad/s', factor: 1, initial: h.amplitude });
    });
    varsBody.textContent = '';
    state.candidates.forEach((c, n) => {
      const v = given.get(c.parameter);
      const [lo, hi] = v ? [v.lower, v.upper] : defaultBounds(c.kind, c.initial);
      const tr = document.createElement('tr');
      tr.dataset.parameter = c.parameter;
      const use = document.createElement('input');
      use.type = 'checkbox';
      use.checked = Boolean(v);
      use.id = `opt-use-${n}`;
      use.setAttribute('aria-label', `Optimise ${c.label}`);
      const cells = [];
      const td = (/** @type {Node | string} */ child, /** @type {string} */ cls = '') => {
        const cell = document.createElement('td');
        if (cls) cell.className = cls;
        if (child instanceof Node) cell.append(child); else cell.textContent = child;
        tr.append(cell);
        cells.push(cell);
        return cell;
      };
      td(use);
      const lab = document.createElement('label');
      lab.htmlFor = use.id;
      lab.textContent = c.label;
      td(lab);
      td(show(c.initial, c.factor), 'num');
      const bound = (/** @type {'lower' | 'upper'} */ which, /** @type {number} */ value) => {
        const input = document.createElement('input');
        input.type = 'number';
        input.step = 'any';
        input.inputMode = 'decimal';
        input.value = show(value, c.factor);
        input.id = `opt-${which}-${n}`;
        input.setAttribute('aria-label', `${c.label}: ${which} bound (${c.unit})`);
        const err = document.createElement('p');
        err.className = 'field-error';
        err.id = `${input.id}-error`;
        err.setAttribute('aria-live', 'polite');
        const cell = td(input);
        cell.append(err);
        return { input, err };
      };
      c.lower = bound('lower', lo);
      c.upper = bound('upper', hi);
      td(c.unit, 'unit');
      c.use = use;
      c.row = tr;
      varsBody.append(tr);
    });
    const gname = typeof doc.gearbox === 'string' ? doc.gearbox : 'inline gearbox';
    $('opt-gearbox-note').textContent = `of the ${gname} (${g.stages.length} stages)`;
  }

  function loadPreset(/** @type {string} */ name) {
    loadDocument(wasm.optimizePreset(name));
  }

  /** Fills the form from an optimisation document (JSON text, SI); throws the core's error. */
  function loadDocument(/** @type {string} */ text) {
    const view = wasm.validateOptimization(text);
    const doc = JSON.parse(text);
    state.raw = doc;
    $('opt-notes').textContent = doc.notes || 'This preset states no notes.';
    buildTable(doc);
    for (const a of ALGORITHMS) $(`opt-alg-${a.key}`).checked = view.algorithms.includes(/** @type {any} */ (a.key));
    $('opt-budget').value = view.budget;
    $('opt-seed').value = view.seed;
    $('opt-seeds').value = view.seeds;
    $('opt-transient').value = view.run.transient_periods;
    $('opt-record').value = view.run.record_periods;
    validate();
  }

  const SIMPLE = {
    budget: 'opt-budget',
    seed: 'opt-seed',
    seeds: 'opt-seeds',
    'run.transient_periods': 'opt-transient',
    'run.record_periods': 'opt-record',
  };

  function numberOf(/** @type {HTMLInputElement} */ input) {
    const s = input.value.trim();
    return s === '' ? NaN : Number(s);
  }

  /** The ticked candidates, those of the loaded document first in its own order (so the page's
   * document is the preset's, and a seed gives the same run as `rattlelab optimize`), then the
   * others in table order. */
  function selected() {
    const order = new Map((state.raw ? state.raw.variables : []).map((/** @type {any} */ v, /** @type {number} */ i) => [v.parameter.replace(/^amplitude$/, 'excitation.harmonics[0].amplitude'), i]));
    const rank = (/** @type {any} */ c) => (order.has(c.parameter) ? order.get(c.parameter) : order.size);
    return state.candidates.filter((c) => c.use.checked).sort((a, b) => rank(a) - rank(b));
  }

  function algorithms() {
    return ALGORITHMS.filter((a) => $(`opt-alg-${a.key}`).checked).map((a) => a.key);
  }

  /**
   * Keeps the preset's constraints and reference designs meaningful when variables are unticked:
   * an unticked variable keeps its gearbox value x₀, so each constraint's term c·x becomes the
   * constant c·x₀, moved into its bound (at_most − c·x₀; a constraint left without terms is
   * dropped), and a reference design's value for it is dropped (the reference then keeps x₀ too,
   * as every design does).
   * @param {any} doc the document being read (changed in place)
   * @param {Set<string>} ticked the parameters of the ticked variables
   */
  function foldUnticked(doc, ticked) {
    const initial = new Map(state.candidates.map((c) => [c.parameter, c.initial]));
    if (Array.isArray(doc.constraints)) {
      doc.constraints = doc.constraints
        .map((/** @type {any} */ c) => {
          let atMost = c.at_most;
          const terms = c.terms.filter((/** @type {any} */ t) => {
            if (ticked.has(t.parameter) || !initial.has(t.parameter)) return true;
            atMost -= t.coefficient * /** @type {number} */ (initial.get(t.parameter));
            return false;
          });
          return { ...c, terms, at_most: atMost };
        })
        .filter((/** @type {any} */ c) => c.terms.length > 0);
    }
    if (Array.isArray(doc.reference)) {
      doc.reference = doc.reference
        .map((/** @type {any} */ r) => ({ ...r, values: r.values.filter((/** @type {any} */ v) => ticked.has(v.parameter)) }))
        .filter((/** @type {any} */ r) => r.values.length > 0);
    }
  }

  /** The document from the form (SI), or throws { input, box, text } for a field the form checks itself. */
  function readForm() {
    const doc = JSON.parse(JSON.stringify(state.raw));
    const vars = selected();
    /** @type {{ input: HTMLInputElement | null, box: HTMLElement, text: string }[]} */
    const problems = [];
    doc.variables = vars.map((c) => {
      const lo = numberOf(c.lower.input);
      const hi = numberOf(c.upper.input);
      if (!Number.isFinite(lo)) problems.push({ input: c.lower.input, box: c.lower.err, text: `Enter the lower bound in ${c.unit}` });
      if (!Number.isFinite(hi)) problems.push({ input: c.upper.input, box: c.upper.err, text: `Enter the upper bound in ${c.unit}` });
      return { parameter: c.parameter, lower: toSI(lo, c.factor), upper: toSI(hi, c.factor) };
    });
    foldUnticked(doc, new Set(vars.map((c) => c.parameter)));
    doc.algorithms = algorithms();
    const whole = (/** @type {string} */ id, /** @type {string} */ words) => {
      const v = numberOf($(id));
      if (!Number.isFinite(v)) problems.push({ input: $(id), box: $(`${id}-error`), text: `Enter the ${words}` });
      return v;
    };
    doc.budget = whole('opt-budget', 'number of true evaluations');
    doc.seed = whole('opt-seed', 'seed');
    doc.seeds = whole('opt-seeds', 'number of seeds');
    doc.run = Object.assign({}, doc.run || {}, {
      transient_periods: whole('opt-transient', 'transient periods'),
      record_periods: whole('opt-record', 'recorded periods'),
    });
    return { doc, problems };
  }

  function clearErrors() {
    form.querySelectorAll('.field-error, .form-error').forEach((/** @type {Element} */ p) => { p.textContent = ''; });
    form.querySelectorAll('[aria-invalid]').forEach((/** @type {Element} */ el) => {
      el.removeAttribute('aria-invalid');
      el.removeAttribute('aria-describedby');
    });
  }

  function showError(/** @type {HTMLInputElement | null} */ input, /** @type {HTMLElement} */ box, /** @type {string} */ text) {
    box.textContent = text;
    if (input) {
      input.setAttribute('aria-invalid', 'true');
      input.setAttribute('aria-describedby', box.id);
    }
  }

  /** Shows a core error next to the field it names (from the error's detail). */
  function placeError(/** @type {unknown} */ e) {
    // A gearbox field is named as its row is; every other path by the unit table.
    const labelOf = (/** @type {string} */ p) => state.candidates.find((c) => c.parameter === p)?.label ?? null;
    const d = describe(e, { labelOf });
    const path = d.path || '';
    const m = /^variables\[(\d+)\]\.(lower|upper|parameter)$/.exec(path);
    if (m) {
      const c = selected()[Number(m[1])];
      if (c && m[2] !== 'parameter') {
        const b = c[m[2]];
        showError(b.input, b.err, d.text);
        return;
      }
      showError(c ? c.use : null, $('opt-vars-error'), d.text);
      return;
    }
    if (path === 'variables') {
      showError(null, $('opt-vars-error'), 'Tick at least one design variable');
      return;
    }
    if (/^algorithms/.test(path)) {
      showError(null, $('opt-algorithms-error'), d.text);
      return;
    }
    const id = /** @type {Record<string, string>} */ (SIMPLE)[path];
    if (id) {
      showError($(id), $(`${id}-error`), d.text);
      return;
    }
    showError(null, $('opt-form-error'), d.text);
  }

  /** The plan of the run and, for a valid document, its limits (`view`: validateOptimization's). */
  function plan(/** @type {import('../../packaging/node/rattlelab').OptimizationValidation | null} */ view) {
    const algs = algorithms();
    const cores = Math.max(1, Math.min(16, navigator.hardwareConcurrency || 2));
    const b = numberOf($('opt-budget'));
    const seeds = numberOf($('opt-seeds'));
    const jobs = algs.length * (Number.isFinite(seeds) ? seeds : 1);
    const workers = Math.min(cores, jobs) || 1;
    let text = `${selected().length} variables; ${algs.length} algorithm${algs.length === 1 ? '' : 's'} × ${Number.isFinite(b) ? b : '?'} true evaluations × ${Number.isFinite(seeds) ? seeds : '?'} seed${seeds === 1 ? '' : 's'}: ${jobs} jobs, ${workers} worker${workers === 1 ? '' : 's'} at a time (${cores} cores).`;
    if (view) {
      const l = view.limits;
      text += ` Budget allowed here: ${l.lower} – ${l.upper} true evaluations; work ${view.work.toLocaleString('en')} of at most ${l.work_limit.toLocaleString('en')} idler periods.`;
    }
    $('opt-plan').textContent = text;
  }

  function validate() {
    clearErrors();
    let json = null;
    let view = null;
    const { doc, problems } = readForm();
    if (problems.length) {
      for (const p of problems) showError(p.input, p.box, p.text);
    } else if (doc.algorithms.length === 0) {
      showError(null, $('opt-algorithms-error'), 'Tick at least one algorithm');
    } else {
      const text = JSON.stringify(doc);
      try {
        view = wasm.validateOptimization(text);
        json = text;
      } catch (e) {
        placeError(e);
      }
    }
    // The work limit, before Run: each idler simulation against it.
    const n = new Set(state.candidates.map((c) => /^stages\[(\d+)\]/.exec(c.parameter)?.[1]).filter(Boolean)).size; // stages
    const over = checkWork(wasm, json && idlerScenarioJson(wasm, baseGearboxText(doc), doc.run), {
      lineEl: $('opt-limits'), what: 'each idler simulation', transient: Number(doc.run.transient_periods),
      labels: ['Recorded periods per idler run', 'Transient periods per idler run'],
      job: { runs: n * (n - 1) * (Number(doc.budget) * doc.algorithms.length * (Number(doc.seeds) || 1) + 1), limit: jobLimit(readLimits(wasm)), what: 'the optimisation' },
      jobLabels: ['True evaluations per algorithm', 'Recorded periods per idler run'],
    });
    if (over) {
      showError($('opt-record'), $('opt-record-error'), over);
      json = null;
    }
    state.valid = json !== null;
    state.json = json;
    runButton.disabled = state.running;
    plan(view);
    if (!state.running) setStatus(state.valid ? 'Ready.' : refusalWords(form), !state.valid);
    return json;
  }

  // ---------------------------------------------------------------- running

  function progressRows(/** @type {string[]} */ algs) {
    const body = $('opt-progress');
    body.textContent = '';
    for (const key of algs) {
      const tr = document.createElement('tr');
      tr.dataset.algorithm = key;
      const th = document.createElement('th');
      th.textContent = ALG_NAME[key];
      const bar = document.createElement('progress');
      bar.max = 1;
      bar.value = 0;
      bar.id = `opt-progress-${key}`;
      bar.setAttribute('aria-label', `${ALG_NAME[key]} progress`);
      const td1 = document.createElement('td');
      td1.append(bar);
      const td2 = document.createElement('td');
      td2.className = 'opt-prog-text';
      td2.id = `opt-progress-text-${key}`;
      td2.textContent = 'queued';
      tr.append(th, td1, td2);
      body.append(tr);
    }
  }

  function setProgress(/** @type {string} */ key, /** @type {number} */ done, /** @type {number} */ total, /** @type {string | undefined} */ text = undefined) {
    const bar = $(`opt-progress-${key}`);
    if (bar && total) {
      bar.max = total;
      bar.value = done;
    }
    const t = $(`opt-progress-text-${key}`);
    if (t) t.textContent = text || `${done} / ${total}`;
  }

  function run() {
    const json = validate();
    if (!json || state.running) return;
    const doc = JSON.parse(json);
    const view = wasm.validateOptimization(json);
    let initial;
    try {
      initial = wasm.initialDesign(json);
    } catch (e) {
      setStatus(`Cannot evaluate the initial design: ${errorText(e)}`, true);
      return;
    }
    const id = ++state.runId;
    state.running = true;
    runButton.disabled = true;
    cancelButton.disabled = false;
    state.previous = runsInOrder().length ? state.result : null;
    const seeds = view.seeds;
    state.result = {
      json, doc, view, initial, runs: {}, failures: {}, elapsedMs: {}, started: performance.now(), order: doc.algorithms.slice(), wallMs: null,
      seeds, seedRuns: [], statistics: null, firstComparisonMs: null,
    };
    progressRows(doc.algorithms);
    drawAll();
    const cores = Math.max(1, Math.min(16, navigator.hardwareConcurrency || 2));
    // Seed by seed, so the first complete comparison comes first; within a seed the surrogate loop
    // takes longest (its Kriging fits cost more than its evaluations): start it first so the
    // others fill the remaining cores around it.
    const algs = doc.algorithms.map((/** @type {string} */ key, /** @type {number} */ index) => ({ key, index }))
      .sort((/** @type {any} */ a, /** @type {any} */ b) => Number(b.key === 'sbo') - Number(a.key === 'sbo'));
    /** @type {{ key: string, index: number, k: number }[]} */
    const queue = [];
    for (let k = 0; k < seeds; k++) for (const a of algs) queue.push({ ...a, k });
    const jsonOf = (/** @type {number} */ k) => JSON.stringify({ ...doc, seed: view.seed + k, seeds: 1 });
    const done = new Array(queue.length).fill(0);
    const finished = new Array(queue.length).fill(false);
    /** Progress of algorithm `key` over all its seeds: evaluations and finished seeds. */
    const tally = (/** @type {string} */ key) => {
      let evals = 0;
      let seedsDone = 0;
      queue.forEach((j, n) => {
        if (j.key !== key) return;
        evals += finished[n] ? view.budget : done[n];
        if (finished[n]) seedsDone++;
      });
      return { evals, seedsDone };
    };
    const seedWords = (/** @type {string} */ key) => {
      const t = tally(key);
      return `${t.seedsDone} / ${seeds} seeds`;
    };
    setStatus(`Running ${queue.length} job${queue.length === 1 ? '' : 's'} (${algs.length} algorithm${algs.length === 1 ? '' : 's'} × ${seeds} seed${seeds === 1 ? '' : 's'})…`);
    const size = Math.min(cores, queue.length);
    for (const job of queue.slice(0, size)) if (job.k === 0) setProgress(job.key, 0, view.budget * seeds, 'starting');
    const started = new Set(queue.slice(0, size).map((_, n) => n));
    pool.run(queue.map((job) => ({ type: 'optimisation.algorithm', json: jsonOf(job.k), index: job.index })), {
      size,
      keepGoing: true,
      onReply(msg, n) {
        if (id !== state.runId) return;
        const { key, k } = queue[n];
        const r = state.result;
        const total = view.budget * seeds;
        const first = k === 0;
        if (msg.type === 'progress') {
          done[n] = msg.done;
          const t = tally(key);
          setProgress(key, t.evals, total, seeds === 1 ? undefined : `${t.evals} / ${total}; ${seedWords(key)}`);
          return;
        }
        finished[n] = true;
        /** @type {any} */
        let result;
        if (msg.type === 'error') {
          // A job that threw (the worker's own failure): a failed run of that algorithm too.
          const words = describe(msg.error).text;
          result = { status: 'failed', algorithm: key, evaluations: 0, error: errorDetail(msg.error) || { kind: 'other', message: words } };
          if (first) r.failures[key] = words;
        } else if (msg.type === 'optimize-result') {
          result = msg.run;
          if (first && result.status === 'failed') r.failures[key] = describe({ detail: result.error }).text;
        } else {
          return;
        }
        if (first) {
          r.runs[key] = result;
          r.elapsedMs[key] = msg.elapsedMs || 0;
        }
        r.seedRuns.push({ ...result, seed: view.seed + k });
        const t = tally(key);
        const last = result.status === 'failed'
          ? `failed: ${first ? r.failures[key] : describe({ detail: result.error }).text}`
          : `done: ${result.best.worst_db.toFixed(2)} dB, ${result.evaluations} evaluations, ${((msg.elapsedMs || 0) / 1000).toFixed(1)} s`;
        setProgress(key, t.evals, total, seeds === 1 ? last : `${seedWords(key)}; seed ${view.seed + k} ${last}`);
        if (r.firstComparisonMs === null && r.order.every((/** @type {string} */ a) => r.runs[a])) {
          r.firstComparisonMs = performance.now() - r.started;
          $('opt-status').dataset.firstComparisonMs = String(Math.round(r.firstComparisonMs));
        }
        updateStatistics();
        drawAll();
        // the next queued job starts on the freed worker
        const next = queue.findIndex((_, m) => !started.has(m));
        if (next >= 0) {
          started.add(next);
          if (tally(queue[next].key).evals === 0) setProgress(queue[next].key, 0, total, 'starting');
        }
      },
    }).then(() => {
      pool.close(); // each job's worker goes once its run is in
      finish(id);
      if (id !== state.runId) return;
      if (runsInOrder().length) ctx.shown({ optimization: doc });
      else if (restorePrevious()) setStatus(`${$('opt-status').textContent} The previous result is shown again.`, true);
    }, (e) => {
      if (e instanceof Cancelled || id !== state.runId) return;
      finish(id);
      setStatus(`${describe(e).text}${restorePrevious() ? '; the previous result is shown again.' : ''}`, true);
    });
  }

  /** The statistics over the seeds finished so far (2 or more seeds asked), or null. */
  function updateStatistics() {
    const r = state.result;
    if (!r || r.seeds < 2 || r.seedRuns.length === 0) {
      if (r) r.statistics = null;
      return;
    }
    try {
      r.statistics = wasm.optimizationStatistics({ budget: r.view.budget, algorithms: r.order, runs: r.seedRuns });
    } catch (e) {
      r.statistics = null;
      setStatus(`Cannot compute the statistics: ${errorText(e)}`, true);
    }
  }

  /** "Done: … " plus how many seed runs finished, for 2 or more seeds. */
  function seedsWords() {
    const r = state.result;
    if (!r || r.seeds < 2) return '';
    const ok = r.seedRuns.filter((/** @type {any} */ x) => x.status === 'done').length;
    return ` ${ok} of ${r.seeds * r.order.length} seed runs finished (${r.order.length} algorithms × ${r.seeds} seeds).`;
  }

  /** A run that brought no result (failed or cancelled): the result shown before it is back. */
  function restorePrevious() {
    if (!state.previous) return false;
    state.result = state.previous;
    state.previous = null;
    drawAll();
    return true;
  }

  function finish(/** @type {number} */ id) {
    if (id !== state.runId) return;
    state.running = false;
    state.result.wallMs = performance.now() - state.result.started;
    cancelButton.disabled = true;
    runButton.disabled = false;
    const done = finishedStatus(outcomes(), state.result.wallMs);
    setStatus(done.text + seedsWords(), done.error);
    $('opt-status').dataset.wallMs = String(Math.round(state.result.wallMs));
  }

  function cancel() {
    if (!state.running) return;
    state.runId++;
    pool.cancel();
    state.running = false;
    cancelButton.disabled = true;
    runButton.disabled = false;
    for (const key of state.result.order) {
      if (!state.result.runs[key]) setProgress(key, 0, 0, 'cancelled');
    }
    if (state.result.seedRuns.length === 0 && restorePrevious()) setStatus('Cancelled; the previous result is shown again.');
    else {
      state.previous = null;
      const st = cancelledStatus(outcomes());
      setStatus(st.text + seedsWords(), st.error);
    }
    drawAll();
  }

  // ---------------------------------------------------------------- results

  /** Every algorithm's result that came back (done, cancelled or failed), in the document's order. */
  function resultsInOrder() {
    const r = state.result;
    return r ? r.order.filter((/** @type {any} */ k) => r.runs[k]).map((/** @type {any} */ k) => r.runs[k]) : [];
  }

  /** The runs that did not fail (each with its best design), in the document's order. */
  function runsInOrder() {
    return resultsInOrder().filter((/** @type {any} */ run) => run.status !== 'failed');
  }

  /** How every algorithm of the last run ended, in order (optimisation-status.js).
   * @returns {import('./optimisation-status.js').Outcome[]} */
  function outcomes() {
    const r = state.result;
    if (!r) return [];
    return r.order.map((/** @type {string} */ k) => {
      const name = ALG_NAME[k] || k;
      const run = r.runs[k];
      return { name, status: run ? run.status : null, error: r.failures[k] };
    });
  }

  function bestRun() {
    let best = null;
    for (const run of runsInOrder()) {
      const key = [run.best.violation > 0 ? 1 : 0, run.best.worst_db];
      if (!best || key[0] < best.key[0] || (key[0] === best.key[0] && key[1] < best.key[1])) best = { run, key };
    }
    return best && best.run;
  }

  function drawAll() {
    const r = state.result;
    const runs = runsInOrder();
    const has = runs.length > 0;
    const failed = resultsInOrder().filter((/** @type {any} */ run) => run.status === 'failed');
    $('opt-csv').disabled = !has;
    $('opt-json').disabled = !has && failed.length === 0;
    $('opt-open').disabled = !has;
    if ($('opt-compare')) $('opt-compare').disabled = !has;
    $('opt-conv-failures').textContent = outcomes().filter((o) => o.status === 'failed').map(failureText).join('; ');
    renderTable();
    renderStatistics();
    if (!state.visible) return;
    const draw = (/** @type {string} */ canvasId, /** @type {string} */ placeholderId, /** @type {number} */ ratio, /** @type {number} */ min, /** @type {number} */ max, /** @type {boolean} */ ok, /** @type {(c: HTMLCanvasElement, ratio: number) => unknown} */ fn) => {
      const c = $(canvasId);
      $(placeholderId).hidden = ok;
      if (!ok) {
        c.getContext('2d').clearRect(0, 0, c.width, c.height);
        unpaint(c);
        return;
      }
      fitCanvas(c, ratio, min, max);
      try {
        paint(c, fn);
      } catch (e) {
        setStatus(`Cannot draw the chart: ${errorText(e)}`, true);
      }
    };
    draw('opt-conv', 'opt-conv-placeholder', 0.42, 320, 520, has || failed.length > 0, (/** @type {HTMLCanvasElement} */ c, /** @type {number} */ ratio) => wasm.drawOptimizationConvergence(c, convergenceData(), ratio));
    const best = bestRun();
    draw('opt-totals', 'opt-totals-placeholder', 0.62, 300, 460, Boolean(best), (/** @type {HTMLCanvasElement} */ c, /** @type {number} */ ratio) => wasm.drawDesignTotals(c, totalsData(), ratio));
    $('opt-totals-note').textContent = best ? `best overall: ${ALG_NAME[best.algorithm]}, ${(best.best.worst_db - r.initial.worst_db).toFixed(2)} dB` : '';
    const sbo = r && r.runs.sbo && r.runs.sbo.status !== 'failed' ? r.runs.sbo : null;
    const steps = sbo && sbo.sbo_steps ? sbo.sbo_steps : [];
    draw('opt-fit', 'opt-fit-placeholder', 0.62, 300, 460, steps.length > 0, (/** @type {HTMLCanvasElement} */ c, /** @type {number} */ ratio) => wasm.drawKrigingFit(c, { steps }, ratio));
    const last = steps.length ? steps[steps.length - 1] : null;
    $('opt-fit-note').textContent = sbo
      ? `${sbo.sbo_initial ? sbo.sbo_initial.length : 0} initial points + ${steps.length} infill steps${last && Number.isFinite(last.loo_rmse) ? `; LOO RMSE ${last.loo_rmse.toFixed(3)} dB` : ''}`
      : '';
    const st = r && r.statistics;
    draw('opt-stats', 'opt-stats-placeholder', 0.42, 320, 520, Boolean(st && st.algorithms.some((/** @type {any} */ a) => a.runs >= 2)), (/** @type {HTMLCanvasElement} */ c, /** @type {number} */ ratio) => wasm.drawOptimizationStatistics(c, statisticsChartData(), ratio));
  }

  /** The table of median [Q1, Q3] of the final best per algorithm, and the pairwise wins. */
  function renderStatistics() {
    const table = $('opt-stats-table');
    table.textContent = '';
    const r = state.result;
    const st = r && r.statistics;
    $('opt-stats-csv').disabled = !st;
    $('opt-stats-json').disabled = !st;
    if (!st) {
      $('opt-stats-pairs').textContent = '';
      return;
    }
    const head = el('tr');
    const unitTh = (/** @type {string} */ words, /** @type {string} */ unit) => {
      const th = el('th', '', `${words} `);
      th.append(el('span', 'unit', unit));
      return th;
    };
    head.append(el('th', '', 'Algorithm'), el('th', '', 'Seeds finished'), unitTh('Median final Y_r', 'dB'), unitTh('Q1', 'dB'), unitTh('Q3', 'dB'), unitTh('Median change', 'dB'));
    const thead = el('thead');
    thead.append(head);
    const tbody = el('tbody');
    const q = (/** @type {number | null} */ v) => (v === null || v === undefined ? '–' : v.toFixed(2));
    for (const a of st.algorithms) {
      const tr = el('tr');
      tr.dataset.algorithm = a.algorithm;
      tr.append(el('th', '', ALG_NAME[a.algorithm] || a.algorithm));
      tr.append(el('td', 'num', `${a.runs}${a.left_out ? ` (+${a.left_out} left out)` : ''}`));
      tr.append(el('td', 'num total', q(a.final.median)), el('td', 'num', q(a.final.q1)), el('td', 'num', q(a.final.q3)));
      tr.append(el('td', 'num', a.final.median === null ? '–' : (a.final.median - r.initial.worst_db).toFixed(2)));
      tbody.append(tr);
    }
    table.append(thead, tbody);
    const name = (/** @type {string} */ k) => ALG_NAME[k] || k;
    $('opt-stats-pairs').textContent = st.pairs.filter((/** @type {any} */ p) => p.seeds > 0)
      .map((/** @type {any} */ p) => `${name(p.a)} lower than ${name(p.b)} in ${p.a_better} of ${p.seeds} seeds, ${name(p.b)} lower in ${p.b_better}${p.ties ? `, ${p.ties} equal` : ''}`)
      .join('; ') + (st.pairs.length ? '.' : '');
  }

  function statisticsChartData() {
    const st = state.result.statistics;
    return { initial_db: state.result.initial.worst_db, evaluations: st.evaluations, algorithms: st.algorithms };
  }

  function exportStatisticsCsv() {
    const st = state.result.statistics;
    const rows = [];
    for (const a of st.algorithms) {
      st.evaluations.forEach((/** @type {number} */ n, /** @type {number} */ k) => rows.push([a.algorithm, n, a.runs, a.median[k] ?? '', a.q1[k] ?? '', a.q3[k] ?? '']));
    }
    for (const a of st.algorithms) rows.push([a.algorithm, 'final', a.runs, a.final.median ?? '', a.final.q1 ?? '', a.final.q3 ?? '']);
    download('optimisation-statistics.csv', 'text/csv', csvText(['algorithm', 'true evaluations (-)', 'seeds (-)', 'median best Y_r (dB)', 'Q1 best Y_r (dB)', 'Q3 best Y_r (dB)'], rows));
  }

  function exportStatisticsJson() {
    const r = state.result;
    const out = {
      document: r.doc,
      initial_points: 'shared: within a seed DE, SA and the GA draw their first points from one generator seeded alike (common random numbers); the Kriging loop draws its Latin hypercube apart',
      initial: r.initial,
      statistics: r.statistics,
      seed_runs: r.seedRuns.map((/** @type {any} */ x) => ({ seed: x.seed, algorithm: x.algorithm, status: x.status, evaluations: x.evaluations, best_db: x.best ? x.best.worst_db : null })),
      first_comparison_ms: r.firstComparisonMs,
      wall_ms: r.wallMs,
    };
    download('optimisation-statistics.json', 'application/json', JSON.stringify(out, null, 1));
  }

  // Typed by the declarations' union, so tsc fails when the core gains a reason this table lacks.
  /** @type {Record<import('../../packaging/node/rattlelab').TerminationReason, string>} */
  const TERMINATION = {
    MaxEvaluations: 'budget spent',
    MaxIterations: 'iteration limit',
    TargetReached: 'target reached',
    Stagnation: 'stagnation',
    ToleranceReached: 'expected improvement below threshold',
    Cancelled: 'cancelled (the run so far)',
  };
  // A design value in display units, 4 significant digits (the table is for reading; JSON has all).
  const short = (/** @type {any} */ v, /** @type {number} */ scale) => String(+Number(v / scale).toPrecision(4));

  function renderTable() {
    const table = $('opt-results');
    table.textContent = '';
    const r = state.result;
    if (!r) {
      $('opt-results-note').textContent = '';
      $('opt-design').textContent = '';
      return;
    }
    const vars = r.view.variables;
    const speeds = r.initial.totals_db.length;
    const thead = el('thead');
    const h = el('tr');
    h.append(el('th', '', 'Design'));
    for (const v of vars) {
      const th = el('th', '', v.display.label + ' ');
      th.append(el('span', 'unit', v.display.unit || '–'));
      h.append(th);
    }
    const yr = el('th', '', 'Y_r ');
    yr.append(el('span', 'unit', 'dB'));
    const red = el('th', '', 'Change ');
    red.append(el('span', 'unit', 'dB'));
    h.append(yr, red);
    for (let e = 1; e <= speeds; e++) {
      const th = el('th', '', `Speed ${e} `);
      th.append(el('span', 'unit', 'dB'));
      h.append(th);
    }
    h.append(el('th', '', 'Evaluations'), el('th', '', 'Stopped by'), el('th', '', 'Time'));
    thead.append(h);
    const tbody = el('tbody');
    const best = bestRun();
    const row = (/** @type {string} */ name, /** @type {any} */ d, /** @type {any} */ run) => {
      const tr = el('tr', run && run === best ? 'worst opt-best' : '');
      tr.dataset.design = run ? run.algorithm : 'initial';
      const th = el('th', '', name);
      if (run && run === best) th.append(' ', el('span', 'badge best', 'best'));
      tr.append(th);
      d.x.forEach((/** @type {number} */ x, /** @type {any} */ k) => tr.append(el('td', 'num', short(x, vars[k].display.scale))));
      tr.append(el('td', 'num total', d.worst_db.toFixed(2)));
      tr.append(el('td', 'num', run ? (d.worst_db - r.initial.worst_db).toFixed(2) : '–'));
      const worst = d.totals_db.indexOf(Math.max(...d.totals_db));
      d.totals_db.forEach((/** @type {number} */ t, /** @type {any} */ k) => tr.append(el('td', k === worst ? 'num total' : 'num', t.toFixed(2))));
      tr.append(el('td', 'num', run ? String(run.evaluations) : '1'));
      tr.append(el('td', '', run ? (TERMINATION[/** @type {import('../../packaging/node/rattlelab').TerminationReason} */ (run.termination)] || run.termination) + (d.violation > 0 ? ' (infeasible)' : '') : 'the gearbox as given'));
      tr.append(el('td', 'num', run ? `${(r.elapsedMs[run.algorithm] / 1000).toFixed(1)} s` : ''));
      tbody.append(tr);
    };
    row('Initial', r.initial, null);
    for (const run of runsInOrder()) row(ALG_NAME[run.algorithm], run.best, run);
    table.append(thead, tbody);
    renderDesigns(/** @type {HTMLTableElement} */ ($('opt-design')), r.initial, runsInOrder().map((/** @type {any} */ run) => ({ name: ALG_NAME[run.algorithm], run })));
    $('opt-results-note').textContent = best
      ? `best ${ALG_NAME[best.algorithm]}: Y_r ${best.best.worst_db.toFixed(2)} dB, ${(best.best.worst_db - r.initial.worst_db).toFixed(2)} dB against the initial ${r.initial.worst_db.toFixed(2)} dB`
      : `initial Y_r ${r.initial.worst_db.toFixed(2)} dB`;
  }

  function exportCsv() {
    const r = state.result;
    const rows = [];
    for (const run of runsInOrder()) {
      for (const p of run.history.points) {
        rows.push([run.algorithm, p.iteration, p.evaluations, p.best_f === null ? '' : p.best_f, p.best_violation, r.initial.worst_db]);
      }
    }
    download('optimisation-histories.csv', 'text/csv', csvText(['algorithm', 'iteration', 'true evaluations (-)', 'best worst-case noise Y_r (dB)', 'best constraint violation (-)', 'initial Y_r (dB)'], rows));
  }

  function exportJson() {
    const r = state.result;
    const out = {
      document: r.doc,
      variables: r.view.variables.map((/** @type {any} */ v) => v.parameter),
      units: r.view.variables.map((/** @type {any} */ v) => v.unit),
      display: r.view.variables.map((/** @type {any} */ v) => v.display),
      initial: r.initial,
      // Every algorithm that ended, in order: done and cancelled runs, and failed ones with their error.
      runs: resultsInOrder(),
      elapsed_ms: r.elapsedMs,
      wall_ms: r.wallMs,
    };
    download('optimisation-result.json', 'application/json', JSON.stringify(out, null, 1));
  }

  /** The base gearbox document with the best design's values written in (SI). */
  function bestGearboxDocument(/** @type {any} */ run) {
    const r = state.result;
    const g = JSON.parse(baseGearboxText(r.doc));
    r.view.variables.forEach((/** @type {any} */ v, /** @type {any} */ k) => {
      const x = run.best.x[k];
      let m = /^stages\[(\d+)\]\.(\w+)$/.exec(v.parameter);
      if (m) {
        const st = g.stages[Number(m[1])];
        if (m[2] === 'mass') delete st.inertia;
        if (m[2] === 'drag_force') { delete st.drag_torque; delete st.drag_force_by_speed; }
        st[m[2]] = x;
        return;
      }
      m = /^excitation\.harmonics\[(\d+)\]\.amplitude$/.exec(v.parameter);
      if (m && g.excitation && g.excitation.harmonics) g.excitation.harmonics[Number(m[1])].amplitude = x;
    });
    g.notes = `Best design of the ${ALG_NAME[run.algorithm]} run (Optimisation tab): Y_r ${run.best.worst_db.toFixed(2)} dB with ${r.view.run.transient_periods} + ${r.view.run.record_periods} periods per idler; this tab runs the gearbox's own periods, so its totals can differ slightly.`;
    return JSON.stringify(g);
  }

  function openBest() {
    const best = bestRun();
    if (!best) return;
    try {
      const text = bestGearboxDocument(best);
      ctx.open('gearbox', text, JSON.parse(text).notes);
    } catch (e) {
      setStatus(`Cannot open the best design: ${errorText(e)}`, true);
    }
  }

  // ---------------------------------------------------------------- sharing and exports

  function convergenceData() {
    // The failed algorithms too, without a history: the chart's legend names them as failed.
    return { initial_db: state.result.initial.worst_db, runs: resultsInOrder() };
  }

  function totalsData() {
    const best = bestRun();
    return { initial: state.result.initial.totals_db, best: best.best.totals_db, label: `best: ${ALG_NAME[best.algorithm]}` };
  }

  function sboSteps() {
    const sbo = state.result && state.result.runs.sbo;
    return sbo && sbo.sbo_steps ? sbo.sbo_steps : [];
  }

  /** @type {import('../shell.js').PanelRuntime} */
  const runtime = {
      getState() {
        const json = validate();
        return json ? { optimization: JSON.parse(json) } : null;
      },
      setState(st, label) {
          const text = JSON.stringify(st.optimization);
        wasm.validateOptimization(text); // before anything changes: a bad document changes nothing
        if (state.running) cancel();
        loadDocument(text);
        // The last result belongs to another document.
        state.result = null;
        state.previous = null;
        ctx.shown(null);
        for (const id of ['opt-progress', 'opt-results']) $(id).replaceChildren();
        $('opt-results-note').textContent = '';
        drawAll();
        selectOpened($('opt-preset'), label || 'Shared optimisation');
      },
      run: () => form.requestSubmit(),
    charts: {},
  };

  runtime.charts['opt-conv'] = {
      title: 'convergence chart',
      file: 'optimisation-convergence',
      svg: (w, h) => wasm.optimizationConvergenceSvg(convergenceData(), w, h),
      points() {
        const pts = [];
        for (const run of runsInOrder()) {
          for (const hp of (run.history && run.history.points) || []) {
            pts.push({ x: hp.evaluations, y: hp.best_f, text: `${ALG_NAME[run.algorithm] || run.algorithm}, iteration ${hp.iteration}` });
          }
        }
        return pts;
      },
    };
    runtime.charts['opt-stats'] = {
      title: 'statistics chart',
      file: 'optimisation-statistics',
      svg: (w, h) => wasm.optimizationStatisticsSvg(statisticsChartData(), w, h),
      points() {
        const st = state.result && state.result.statistics;
        /** @type {{ x: number, y: number, text: string }[]} */
        const pts = [];
        const q = (/** @type {number | null} */ v) => (v === null ? '–' : v.toFixed(2));
        for (const a of (st && st.algorithms) || []) {
          st.evaluations.forEach((/** @type {number} */ n, /** @type {number} */ k) => {
            if (a.median[k] !== null) pts.push({ x: n, y: a.median[k], text: `${ALG_NAME[a.algorithm] || a.algorithm} after ${n} evaluations: median ${q(a.median[k])} dB [${q(a.q1[k])}, ${q(a.q3[k])}], ${a.runs} seeds` });
          });
        }
        return pts;
      },
    };
    runtime.charts['opt-totals'] = {
      title: 'before/after chart',
      file: 'optimisation-before-after',
      svg: (w, h) => wasm.designTotalsSvg(totalsData(), w, h),
    };
    runtime.charts['opt-fit'] = {
      title: 'Kriging fit chart',
      file: 'kriging-fit',
      svg: (w, h) => wasm.krigingFitSvg({ steps: sboSteps() }, w, h),
      points: () => sboSteps().map((/** @type {any} */ s) => ({ x: s.true_value, y: s.predicted, text: `infill step ${s.iteration}` })),
    };

    // The sensitivity section (www/panels/sensitivity.js) on this tab's document and best design.
    const sens = mountSensitivity(ctx, { documentJson: () => (state.valid ? state.json : null), bestDesign: () => { const b = bestRun(); return b ? { x: b.best.x, label: ALG_NAME[b.algorithm] } : null; }, visible: () => state.visible });
    runtime.charts['opt-sens'] = sens.chart;

  // ---------------------------------------------------------------- start

    const select = $('opt-preset');
    fillOptions(select, wasm.optimizePresetNames().map((name) => ({ value: name, label: /** @type {Record<string, string>} */ (PRESET_LABELS)[name] || name })));
    select.value = DEFAULT_PRESET;
    select.addEventListener('change', () => {
      if (select.value === 'opened') return;
      select.querySelector('option[data-opened]')?.remove();
      loadPreset(select.value);
    });
    try {
      loadPreset(DEFAULT_PRESET);
    } catch (e) {
      setStatus(`Cannot load the preset: ${errorText(e)}`, true);
    }
    form.addEventListener('input', (/** @type {any} */ event) => {
      if (event.target !== select) validate();
    });
    form.addEventListener('change', (/** @type {any} */ event) => {
      if (event.target.type === 'checkbox') validate();
    });
    form.addEventListener('submit', (/** @type {any} */ event) => {
      event.preventDefault();
      run();
    });
    cancelButton.addEventListener('click', cancel);
    // The core's limits as hints under the fields they bound.
    const hinted = Object.entries(SIMPLE).map(([path, id]) => ({ path, input: $(id) }));
    showFieldHints(fieldHints(readLimits(wasm), hinted.map((f) => f.path)), hinted);
    $('opt-csv').addEventListener('click', exportCsv);
    $('opt-json').addEventListener('click', exportJson);
    $('opt-open').addEventListener('click', openBest);
    // Design A vs B: the initial design pinned as A and the best as B in the Gearbox tab.
    pinBeforeAfter($('opt-open'), () => {
      const best = bestRun();
      if (!best) return null;
      const before = JSON.parse(baseGearboxText(state.result.doc));
      before.notes = 'Initial design of the optimisation (Optimisation tab), before any variable is changed.';
      return { before: JSON.stringify(before), after: bestGearboxDocument(best), afterLabel: `best (${ALG_NAME[best.algorithm]})` };
    }, (text, label) => ctx.open('gearbox', text, label), (e) => setStatus(`Cannot compare the designs: ${errorText(e)}`, true));
    $('opt-stats-csv').addEventListener('click', exportStatisticsCsv);
    $('opt-stats-json').addEventListener('click', exportStatisticsJson);
    // Served, this script can load after the page has already opened the #optimisation tab.
    state.visible = $(`tab-${ctx.decl.id}`).getAttribute('aria-selected') === 'true';
    ctx.onTab((name) => {
      state.visible = name === ctx.decl.name;
      if (state.visible) drawAll();
    });
    let resizeTimer = 0;
    window.addEventListener('resize', () => {
      clearTimeout(resizeTimer);
      resizeTimer = setTimeout(() => { if (state.visible) drawAll(); }, 150);
    });
    return runtime;
}
