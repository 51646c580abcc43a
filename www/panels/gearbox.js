// @ts-check
// The gearbox panel.
//
// Data flow: preset (gearboxPreset, JSON in SI) → validateGearbox → the stage table, excitation and
// noise fields (kg, mm, N, ms, dB) → on every keystroke the form is read back into a gearbox
// document (SI), merged over the preset's own document (so fields the form does not show, such as
// center_distance, radii or drag_force_by_speed, are kept), and checked with validateGearbox;
// a problem is shown next to its cell in words ("Stage 3rd: backlash must be greater than 0 mm",
// from the error's detail) and Run is refused. Run sends the JSON to this panel's own worker
// (job `gearbox.run`); the result comes back as the GearboxNoise object, drawn with
// drawGearboxTotals and listed in a table. Clicking an idler (table or chart) opens
// gearboxIdlerScenario(json, stage, speed) in the single-pair panel and runs it.
import { wasm } from '../lib/wasm.js';
import { $, el, download, fillOptions, refusalWords } from '../lib/dom.js';
import { fmt, ordinal, setExact, exactValue } from '../lib/format.js';
import { field, toSI, displayOf } from '../lib/units.js';
import { describe, errorText } from '../lib/messages.js';
import { statusLine } from '../lib/status.js';
import { createPool, Cancelled } from '../lib/jobs.js';
import { harmonicsTable } from '../lib/harmonics.js';
import { fitCanvas, paint, unpaint, layoutSize } from '../lib/charts.js';
import { csvText } from '../lib/csv.js';
import { checkWork, readLimits, fieldHints, showFieldHints, idlerScenarioJson, jobLimit } from '../lib/limits.js';
import { noiseFit } from './gearbox-fit.js';
import * as compare from '../lib/compare.js';
import { mountCompare, runMissing } from './compare.js';
import { gearboxRows } from './compare-table.js';

const DEFAULT_PRESET = 'table2-gearbox';
const PRESET_LABELS = {
  'table2-gearbox': 'Table 2 gearbox (paper, five speeds)',
  'table2-paper-optimum': 'Table 2 gearbox at the paper\'s optimum (section 4.2)',
};

// Stage table columns: document key, kind, input step; words and units from the unit table.
const STAGE_COLUMNS = [
  { key: 'name', kind: 'text' },
  { key: 'idler_shaft', kind: 'shaft' },
  { key: 'fixed_teeth', step: '1' },
  { key: 'idler_teeth', step: '1' },
  { key: 'mass', step: 'any' },
  { key: 'backlash', step: 'any' },
  { key: 'restitution', step: 'any' },
  { key: 'drag_force', step: 'any' },
].map((c) => {
  const f = /** @type {import('../lib/units.js').Field} */ (field(`stages[0].${c.key}`));
  return { ...c, words: f.label, unit: f.unit, factor: f.factor };
});
// Document keys of a stage that the form's cells stand for (the cell is marked for them).
/** @type {Record<string, string>} */
const CELL_FOR_KEY = {
  inertia: 'mass',
  drag_torque: 'drag_force',
  drag_force_by_speed: 'drag_force',
};
/** The excitation and noise fields: input id → gearbox path. */
const FIELDS = [
  { id: 'gb-period', path: 'excitation.period' },
  { id: 'gb-k', path: 'noise.k' },
  { id: 'gb-l_basic', path: 'noise.l_basic' },
].map((f) => ({ ...f, ...(/** @type {import('../lib/units.js').Field} */ (field(f.path))) }));

/** @param {import('../shell.js').PanelContext} ctx @returns {import('../shell.js').PanelRuntime} */
export function init(ctx) {
  const form = $('gearbox-form');
  const stagesBody = $('gb-stages');
  const runButton = $('gb-run');
  const cancelButton = $('gb-cancel');
  const progressBar = $('gb-progress');
  const statusEl = $('gb-status');
  const setStatus = statusLine(statusEl);
  const canvas = $('gb-chart');

  const state = {
    runWhenReady: false,
    running: false,
    valid: false,
    /** @type {any} */ raw: null, // the preset's own document, the base the form is merged over
    /** @type {string | null} */ json: null, // the current valid document (SI JSON text)
    /** @type {any} */ result: null, // the last GearboxNoise
    /** @type {string | null} */ resultJson: null, // the document that result was computed from
    /** @type {any[]} */ regions: [], // bar boxes from drawGearboxTotals, canvas px
    visible: false,
    /** @type {string | null} */ label: null, // what the form holds, for a pin's label
  };

  const fit = noiseFit({
    result: () => state.result,
    speedName,
    apply(k, lBasic) {
      $('gb-k').value = String(k);
      $('gb-l_basic').value = String(lBasic);
      validate();
    },
  });


  // ---------------------------------------------------------------- worker

  const pool = createPool({ warm: 1, onReady });
  const limits = readLimits(wasm);
  // Design A vs B (www/panels/compare.js): a pinned gearbox document is the one the form builds.
  const cmp = mountCompare({
    panel: 'gearbox',
    after: canvas.closest('.panel'),
    current: () => {
      // Validating the form must not replace what the status line says ("Done in 2.1 s: …").
      const [text, isError] = [statusEl.textContent || '', statusEl.classList.contains('error')];
      const json = validate();
      if (json) setStatus(text, isError);
      return json ? { doc: json, label: pinLabel() } : null;
    },
    last: () => (state.resultJson && state.result ? { doc: state.resultJson, result: state.result } : null),
    normalise: (doc) => wasm.validateGearbox(doc),
    rows: (a, b) => gearboxRows(a, b, speedName),
    onChange: () => {
      if (state.resultJson) ctx.shown(withPins({ gearbox: JSON.parse(state.resultJson) }));
      compareSoon();
      drawChart();
    },
  });

  /** A state with the pinned pair, when something is pinned. */
  function withPins(/** @type {any} */ st) {
    const pins = compare.toState('gearbox');
    return pins ? { ...st, pins } : st;
  }

  /** A pin's label: the preset's name or where the document came from. */
  function pinLabel() {
    const select = $('gb-preset');
    return state.label || (select.selectedOptions[0] ? select.selectedOptions[0].textContent : 'gearbox');
  }

  /**
   * Runs the pinned gearboxes that have no result yet, once the worker is free: with one pin the
   * other side is the form's last run; two pinned designs run on their own.
   */
  function compareSoon() {
    runMissing({
      cmp,
      pool,
      state,
      ui: { run: runButton, cancel: cancelButton, progress: progressBar },
      pending: () => {
        const docs = cmp.missing();
        return { docs, jobs: docs.map((json) => ({ type: 'gearbox.run', json })) };
      },
      reply: 'gearbox-result',
      noun: ['gearbox', 'gearboxes'],
      finish: finishRun,
      setStatus,
      failure: (e) => placeError(e).text,
      redraw: drawChart,
    });
  }
  const harmonics = harmonicsTable({ body: $('gb-harmonics'), idPrefix: 'gb-h-', onChange: () => validate(), setValue: (input, v) => setExact(input, v, 1) });

  function onReady() {
    if (state.runWhenReady) {
      state.runWhenReady = false;
      run();
      return;
    }
    compareSoon();
    if (!state.running) {
      runButton.disabled = false;
      // A fresh worker after a cancel or a trap: a failure's message stays until the form changes.
      if (state.valid && !statusEl.classList.contains('error')) setStatus(statusEl.textContent.startsWith('Cancelled') ? 'Cancelled. Ready.' : 'Ready.');
    }
  }

  // ---------------------------------------------------------------- form ↔ document

  function addStageRow(/** @type {any} */ stage, /** @type {number} */ k) {
    const tr = document.createElement('tr');
    tr.dataset.index = String(k);
    for (const col of STAGE_COLUMNS) {
      const td = document.createElement('td');
      let input;
      if (col.kind === 'shaft') {
        input = document.createElement('select');
        for (const shaft of ['input', 'output']) {
          const o = document.createElement('option');
          o.value = shaft;
          o.textContent = shaft;
          input.appendChild(o);
        }
        input.value = stage.idler_shaft;
      } else {
        input = document.createElement('input');
        if (col.kind === 'text') {
          input.type = 'text';
          input.value = stage.name;
          input.size = 5;
        } else {
          input.type = 'number';
          input.step = col.step || 'any';
          input.inputMode = 'decimal';
          const v = col.key === 'drag_force' ? stageDrag(stage) : stage[col.key];
          if (v === null || v === undefined) input.value = '';
          else setExact(/** @type {HTMLInputElement} */ (input), v, col.factor);
        }
      }
      input.id = `gb-s${k}-${col.key}`;
      input.dataset.key = col.key;
      td.appendChild(input);
      tr.appendChild(td);
    }
    const derived = document.createElement('td');
    derived.className = 'derived';
    derived.id = `gb-s${k}-radii`;
    tr.appendChild(derived);
    stagesBody.appendChild(tr);

    const errorRow = document.createElement('tr');
    errorRow.className = 'stage-error-row';
    errorRow.hidden = true;
    const pad = document.createElement('td');
    pad.hidden = true;
    errorRow.appendChild(pad);
    const td = document.createElement('td');
    td.colSpan = STAGE_COLUMNS.length + 1;
    const p = document.createElement('p');
    p.className = 'field-error';
    p.id = `gb-s${k}-error`;
    p.setAttribute('aria-live', 'polite');
    td.appendChild(p);
    errorRow.appendChild(td);
    stagesBody.appendChild(errorRow);
    labelStageRow(k);
  }

  /** The drag the table shows for a normalised stage: its constant drag, or the first per-speed one. */
  function stageDrag(/** @type {any} */ stage) {
    if (stage.drag_force !== null && stage.drag_force !== undefined) return stage.drag_force;
    const by = (stage.drag_force_by_speed || []).find((/** @type {number | null} */ d) => d !== null);
    return by === undefined ? 0 : by;
  }

  function stageName(/** @type {number} */ k) {
    const input = $(`gb-s${k}-name`);
    const name = input ? input.value.trim() : '';
    return name || String(k + 1);
  }

  function speedName(/** @type {number} */ e) {
    if (state.result) {
      for (const s of state.result.speeds) {
        const i = s.idlers.find((/** @type {any} */ x) => x.stage === e);
        if (i) return i.name;
      }
    }
    return ordinal(e);
  }

  function labelStageRow(/** @type {number} */ k) {
    const name = stageName(k);
    for (const col of STAGE_COLUMNS) {
      const input = $(`gb-s${k}-${col.key}`);
      const unit = col.unit ? ` (${col.unit})` : '';
      input.setAttribute('aria-label', `Stage ${name} ${col.words}${unit}`);
    }
  }

  function fillForm(/** @type {import("../../packaging/node/rattlelab").GearboxValidation} */ normalised) {
    stagesBody.replaceChildren();
    normalised.stages.forEach((/** @type {any} */ stage, /** @type {number} */ k) => addStageRow(stage, k));
    setExact($('gb-period'), normalised.excitation.period, 1e3);
    harmonics.fill(normalised.excitation.harmonics);
    setExact($('gb-k'), normalised.noise.k, 1);
    setExact($('gb-l_basic'), normalised.noise.l_basic, 1);
    $('gb-notes').textContent = normalised.notes || 'This gearbox states no assumptions.';
    const run = normalised.run;
    $('gb-run-note').textContent =
      `Each idler: ${run.transient_periods} transient and ${run.record_periods} recorded periods, ` +
      'in every speed it rattles in (identical drives are simulated once).';
  }

  /** Reads the form into a gearbox document (SI) over the preset's own; collects input errors. */
  function readForm() {
    /** @type {{ input: HTMLInputElement, message: string }[]} */
    const errors = [];
    const number = (/** @type {HTMLInputElement} */ input, /** @type {string} */ message) => {
      const text = input.value.trim();
      if (text === '' || !Number.isFinite(Number(text))) {
        errors.push({ input, message });
        return 0;
      }
      return Number(text);
    };
    const doc = JSON.parse(JSON.stringify(state.raw));
    delete doc.engine;
    doc.excitation = {
      // Fields keep the exact values a document filled in until edited (www/lib/format.js).
      period: exactValue($('gb-period'), toSI(number($('gb-period'), 'Base period: enter a number'), 1e3)),
      harmonics: harmonics.values((input, label) => exactValue(input, number(input, `${label}: enter a number`))),
    };
    doc.noise = {
      ...(doc.noise || {}),
      k: exactValue($('gb-k'), number($('gb-k'), 'Correction factor k: enter a number')),
      l_basic: exactValue($('gb-l_basic'), number($('gb-l_basic'), 'Basic level L_basic: enter a number')),
    };
    doc.stages = doc.stages.map((/** @type {any} */ base, /** @type {number} */ k) => {
      const st = { ...base };
      delete st.inertia;
      delete st.drag_torque;
      for (const col of STAGE_COLUMNS) {
        const input = $(`gb-s${k}-${col.key}`);
        if (col.kind === 'text') {
          const name = input.value.trim();
          if (name) st.name = name;
          else delete st.name;
        } else if (col.kind === 'shaft') {
          st.idler_shaft = input.value;
        } else {
          st[col.key] = exactValue(input, toSI(number(input, `Stage ${stageName(k)}: ${col.words}: enter a number`), col.factor));
        }
      }
      return st;
    });
    return { doc, errors };
  }

  /** Where a core error belongs on the form: { input, box, text } (input may be null). */
  function placeError(/** @type {unknown} */ e) {
    /** The label of a path: a stage's cells are named after the stage ("Stage 3rd: backlash"). */
    const labelOf = (/** @type {string} */ p) => {
      const m = /^stages\[(\d+)\](?:\.(\w+))?/.exec(p);
      if (!m) return null;
      const k = Number(m[1]);
      const key = m[2] ? CELL_FOR_KEY[m[2]] || m[2] : null;
      const col = STAGE_COLUMNS.find((c) => c.key === key);
      const words = col ? col.words : m[2] ? m[2].replace(/_/g, ' ') : '';
      return words ? `Stage ${stageName(k)}: ${words}` : `Stage ${stageName(k)}`;
    };
    const d = describe(e, { labelOf });
    const path = d.path;
    if (!path) return { input: null, box: $('gb-form-error'), text: d.text };
    let m = /^stages\[(\d+)\](?:\.(\w+))?/.exec(path);
    if (m) {
      const k = Number(m[1]);
      const box = $(`gb-s${k}-error`);
      if (box) {
        const key = m[2] ? CELL_FOR_KEY[m[2]] || m[2] : null;
        const col = STAGE_COLUMNS.find((c) => c.key === key);
        return { input: col ? $(`gb-s${k}-${col.key}`) : null, box, text: d.text };
      }
    }
    const f = FIELDS.find((x) => x.path === path);
    if (f) return { input: $(f.id), box: $(`${f.id}-error`), text: d.text };
    // The idler runs' periods are the document's (this form does not show them): over the work
    // limit, the field to change here is the largest harmonic order.
    if (/^run\.(transient|record)_periods$/.test(path)) {
      const orders = harmonics.values((input) => Number(input.value)).map((h) => h.order);
      const k = orders.indexOf(Math.max(...orders));
      const order = harmonics.input(k, 'order');
      if (order) return { input: order, box: $('gb-harmonics-error'), text: `Harmonic ${k + 1} order: each idler run is over the work limit with it (${d.text.charAt(0).toLowerCase()}${d.text.slice(1)}; this form does not set the periods): lower the order` };
    }
    m = /^excitation\.harmonics\[(\d+)\]\.(order|amplitude|phase)$/.exec(path);
    const input = m && harmonics.input(Number(m[1]), m[2]);
    if (input) return { input, box: $('gb-harmonics-error'), text: d.text };
    return { input: null, box: $('gb-form-error'), text: d.text };
  }

  function clearErrors() {
    form.querySelectorAll('[aria-invalid="true"]').forEach((/** @type {Element} */ el) => {
      el.removeAttribute('aria-invalid');
      el.removeAttribute('aria-describedby');
    });
    form.querySelectorAll('.field-error, .form-error').forEach((/** @type {Element} */ el) => { el.textContent = ''; });
    stagesBody.querySelectorAll('.stage-error-row').forEach((/** @type {HTMLTableRowElement} */ tr) => { tr.hidden = true; });
  }

  function showError(/** @type {HTMLInputElement} */ input, /** @type {HTMLElement} */ box, /** @type {string} */ text) {
    if (input) {
      input.setAttribute('aria-invalid', 'true');
      input.setAttribute('aria-describedby', box.id);
    }
    const first = !box.textContent;
    box.textContent = first ? text : `${box.textContent} ${text}`;
    const row = /** @type {HTMLTableRowElement | null} */ (box.closest('.stage-error-row'));
    if (row) {
      row.hidden = false;
      // Start the message under the (first) offending cell.
      if (first) {
        const cell = input && input.closest('td');
        const column = cell ? cell.cellIndex : 0;
        const [pad, message] = row.cells;
        pad.colSpan = Math.max(column, 1);
        pad.hidden = column === 0;
        message.colSpan = STAGE_COLUMNS.length + 1 - column;
      }
    }
  }

  /** The box a form-level input error goes to. */
  function boxFor(/** @type {HTMLInputElement} */ input) {
    const m = /^gb-s(\d+)-/.exec(input.id);
    if (m) return $(`gb-s${m[1]}-error`);
    if (input.id.startsWith('gb-h-')) return $('gb-harmonics-error');
    return $(`${input.id}-error`) || $('gb-form-error');
  }

  function showDerived(/** @type {import("../../packaging/node/rattlelab").GearboxValidation} */ normalised) {
    normalised.stages.forEach((/** @type {import("../../packaging/node/rattlelab").GearboxStage} */ st, /** @type {number} */ k) => {
      const cell = $(`gb-s${k}-radii`);
      if (cell) cell.textContent = `${(st.fixed_radius * 1e3).toFixed(2)} / ${(st.idler_radius * 1e3).toFixed(2)}`;
    });
  }

  /** Validates the form; shows each problem next to its cell. Returns the SI JSON or null. */
  function validate() {
    clearErrors();
    [...stagesBody.querySelectorAll('tr[data-index]')].forEach((tr) => labelStageRow(Number(tr.dataset.index)));
    const { doc, errors } = readForm();
    for (const e of errors) showError(e.input, boxFor(e.input), e.message);
    let json = null;
    if (errors.length === 0) {
      const text = JSON.stringify(doc, null, 2);
      try {
        showDerived(wasm.validateGearbox(text));
        json = text;
      } catch (e) {
        const placed = placeError(e);
        showError(placed.input, placed.box, placed.text);
      }
    }
    // The core's limits as hints under the fields they bound .
    /** @type {Parameters<typeof showFieldHints>[1]} */
    const hinted = FIELDS.map((f) => ({ path: f.path, input: $(f.id) }));
    // The harmonics' limits once under their table (the first row stands for every row).
    hinted.push({ path: 'excitation.harmonics[0].order', input: null, host: $('gb-harmonics').closest('table'), id: 'gb-harmonics-limit', label: 'Harmonic order' });
    showFieldHints(fieldHints(limits, hinted.map((f) => f.path), displayOf), hinted);
    // The work limit, before Run: each idler's simulation against it.
    const n = doc.stages.length;
    const over = checkWork(wasm, json && idlerScenarioJson(wasm, json), {
      lineEl: $('gb-limits'), what: 'each idler simulation', transient: undefined, labels: [],
      job: { runs: n * (n - 1), limit: jobLimit(limits), what: 'the gearbox' },
    });
    if (over) {
      showError(/** @type {any} */ (null), $('gb-form-error'), over);
      json = null;
    }
    if (json === null) {
      stagesBody.querySelectorAll('td.derived').forEach((/** @type {HTMLTableCellElement} */ td) => { td.textContent = '–'; });
    }
    state.valid = json !== null;
    state.json = json;
    runButton.disabled = state.running || !pool.ready;
    if (!state.running) {
      setStatus(state.valid ? (pool.ready ? 'Ready.' : 'Starting the gearbox worker…') : refusal(), !state.valid);
    }
    return json;
  }

  /** The status while the form is invalid: the first marked field by its label. */
  const refusal = () => refusalWords(form, (input) => FIELDS.find((x) => x.id === input.id)?.label ?? null);

  /** Loads a gearbox document (JSON text, SI) into the form, as the Optimisation tab's "open best" does. */
  function loadDocument(/** @type {string} */ text, /** @type {string} */ label) {
    state.label = label || null;
    state.raw = JSON.parse(text);
    fillForm(wasm.validateGearbox(text));
    clearResults();
    validate();
    if (label) $('gb-notes').textContent = label;
  }

  function loadPreset(/** @type {string} */ name) {
    const text = wasm.gearboxPreset(name);
    state.label = null;
    state.raw = JSON.parse(text);
    fillForm(wasm.validateGearbox(text));
    clearResults();
    validate();
  }

  // ---------------------------------------------------------------- running

  function run() {
    const json = validate();
    if (!json || state.running || !pool.ready) return;
    state.running = true;
    runButton.disabled = true;
    cancelButton.disabled = false;
    progressBar.value = 0;
    setStatus('Running…');
    // The pinned gearboxes without a result run in the same worker, after the form's.
    const pinned = cmp.missing().filter((d) => d !== json);
    const jobs = [json, ...pinned].map((doc) => ({ type: 'gearbox.run', json: doc }));
    let done = '';
    pool.run(jobs, {
      onReply(msg, k) {
        if (msg.type === 'progress') {
          progressBar.value = msg.total > 0 ? (k + msg.done / msg.total) / jobs.length : 0;
          setStatus(`Running${k > 0 ? ' the pinned gearbox' : ''}… ${msg.done} of ${msg.total} idler simulations`);
        } else if (msg.type === 'gearbox-result' && k > 0) {
          cmp.store(pinned[k - 1], msg.result);
        } else if (msg.type === 'gearbox-result') {
          state.resultJson = json;
          if (jobs.length === 1) finishRun();
          progressBar.value = 1 / jobs.length;
          state.result = msg.result;
          cmp.store(json, msg.result);
          showResults();
          const r = msg.result;
          ctx.shown(withPins({ gearbox: JSON.parse(json) }));
          done = `Done in ${msg.elapsedMs.toFixed(0)} ms: worst ${r.worst_db.toFixed(2)} dB in ${speedName(r.worst_speed)} speed (${r.simulations} idler simulations)`;
          cmp.render();
          setStatus(jobs.length === 1 ? `${done}.${cmp.comparing() ? ' A and B compared.' : ''}` : `${done}; running the pinned gearbox…`);
        }
      },
    }).then(() => {
      if (jobs.length === 1) return;
      finishRun();
      progressBar.value = 1;
      cmp.render();
      drawChart();
      setStatus(`${done}; A and B compared.`);
      compareSoon();
    }).catch((e) => {
      if (e instanceof Cancelled) return;
      finishRun();
      progressBar.value = 0;
      const text = (/** @type {any} */ (e).trap ? `The simulation core failed (${describe(e).text}); its worker was restarted` : placeError(e).text).replace(/[.\s]+$/, '');
      setStatus(state.result ? `${text}. The last result stays shown.` : `${text}.`, true);
    });
  }

  function finishRun() {
    state.running = false;
    cancelButton.disabled = true;
    runButton.disabled = !pool.ready;
  }

  function cancel() {
    if (!state.running) return;
    pool.cancel();
    finishRun();
    progressBar.value = 0;
    runButton.disabled = true;
    setStatus('Cancelled. Restarting the gearbox worker…');
  }

  // ---------------------------------------------------------------- results

  function clearResults() {
    ctx.shown(null);
    cmp.render();
    state.result = null;
    fit.reset();
    state.resultJson = null;
    state.regions = [];
    $('gb-chart-placeholder').hidden = false;
    $('gb-results').replaceChildren();
    $('gb-results-note').textContent = '';
    $('gb-csv').disabled = true;
    $('gb-json').disabled = true;
    unpaint(canvas);
    progressBar.value = 0;
  }

  function showResults() {
    fit.reset();
    $('gb-csv').disabled = false;
    $('gb-json').disabled = false;
    renderTable();
    drawChart();
  }

  /** The result the chart draws first: design A's when A and B are compared, else the last run's. */
  const drawn = () => cmp.primary(state.result);

  function drawChart() {
    const shown = drawn();
    if (!shown || !state.visible) return;
    $('gb-chart-placeholder').hidden = true;
    fitCanvas(canvas, 0.42, 340, 520);
    try {
      paint(canvas, (c, ratio, o) => {
        // The plot frame (for zoom and read-outs, www/lib/zoom.js), with the bars' boxes on it.
        const frames = wasm.drawGearboxTotals(c, shown, ratio, { ...(o ?? {}), ...cmp.chartOpts((x) => x) });
        if (c === canvas) state.regions = frames?.[0]?.bars ?? [];
        return frames;
      });
      // The bars' boxes (CSS px of the chart's layout), for the chart's click targets and for tests.
      canvas.dataset.regions = JSON.stringify(state.regions);
    } catch (e) {
      state.regions = [];
      setStatus(`Cannot draw the chart: ${errorText(e)}`, true);
    }
  }

  function renderTable() {
    const r = state.result;
    const table = $('gb-results');
    table.replaceChildren();
    const n = r.speeds.length;
    const thead = el('thead');
    const head = el('tr');
    const th = (/** @type {string} */ text, /** @type {string} */ unit = '') => {
      const cell = el('th');
      cell.scope = 'col';
      cell.append(text);
      if (unit) cell.append(' ', el('span', 'unit', unit));
      return cell;
    };
    head.append(th('Working speed'), th('Ratio', 'out/in'), th('Total l_psum', 'dB'), th('Floor', 'dB'));
    for (let stage = 1; stage <= n; stage++) head.append(th(`Idler ${speedName(stage)}`, 'dB · N·s · /period · Hz · mW'));
    thead.append(head);
    const tbody = el('tbody');
    for (const s of r.speeds) {
      const tr = el('tr');
      const worst = s.speed === r.worst_speed;
      if (worst) tr.className = 'worst';
      tr.id = `gb-speed-${s.speed}`;
      const name = el('th', '', speedName(s.speed));
      name.scope = 'row';
      tr.append(name, el('td', 'num', s.ratio.toFixed(3)));
      const total = el('td', 'num total', `${s.total_db.toFixed(2)} dB`);
      total.id = `gb-total-${s.speed}`;
      if (worst) total.append(' ', el('span', 'badge', 'worst case'));
      const floor = el('td', 'num floor', `${s.floor_db.toFixed(2)} dB`);
      floor.id = `gb-floor-${s.speed}`;
      floor.title = 'L_basic + 10 lg(rattling idlers): the total with no idler impacting';
      tr.append(total, floor);
      for (let stage = 1; stage <= n; stage++) {
        const idler = s.idlers.find((/** @type {any} */ i) => i.stage === stage);
        const td = el('td', 'idler-cell');
        if (!idler) {
          td.classList.add('engaged');
          td.textContent = 'engaged';
          td.title = `Stage ${speedName(stage)} carries the torque in this speed: its idler is locked and does not rattle`;
        } else {
          const dominant = stage === s.dominant_stage;
          const button = el('button', dominant ? 'idler dominant' : 'idler');
          button.type = 'button';
          button.id = `gb-idler-${s.speed}-${stage}`;
          button.dataset.speed = String(s.speed);
          button.dataset.stage = String(stage);
          button.setAttribute('aria-label',
            `Open idler ${idler.name} in ${speedName(s.speed)} speed in the Single pair tab: ` +
            `${idler.level_db.toFixed(2)} dB${dominant ? ', loudest in this speed' : ''}`);
          button.title = 'Open this idler, with the excitation it sees in this speed, in the Single pair tab';
          const level = el('span', 'lvl', `${dominant ? '▲ ' : ''}${idler.level_db.toFixed(2)} dB`);
          const sub = el('span', 'sub',
            `${idler.max_abs_intensity.toPrecision(3)} N·s · ${fmt(idler.impacts_per_period)}/period`);
          // The rattle metrics: impact rate and dissipated impact power (older results lack them).
          const m = idler.metrics;
          if (m) button.append(level, sub, el('span', 'sub metrics', `${fmt(m.impact_rate_hz)} Hz · ${(m.dissipated_power_w * 1e3).toPrecision(3)} mW`));
          else button.append(level, sub);
          button.addEventListener('click', () => openIdler(idler.stage, s.speed));
          td.append(button);
        }
        tr.append(td);
      }
      tbody.append(tr);
    }
    table.append(thead, tbody);
    $('gb-results-note').textContent = `worst ${r.worst_db.toFixed(2)} dB in ${speedName(r.worst_speed)} speed`;
  }

  function openIdler(/** @type {any} */ stage, /** @type {number} */ speed) {
    if (!state.resultJson) return;
    try {
      const text = wasm.gearboxIdlerScenario(state.resultJson, stage, speed);
      // It opens in the single-pair tab and runs there at once (its result is the idler's).
      ctx.open('single', text, `Gearbox: idler ${speedName(stage)} in ${speedName(speed)} speed`, { run: true });
    } catch (e) {
      setStatus(`Cannot open that idler: ${errorText(e)}`, true);
    }
  }

  function regionAt(/** @type {MouseEvent} */ event) {
    const rect = canvas.getBoundingClientRect();
    const [w, h] = layoutSize(canvas);
    const x = (event.clientX - rect.left) * (w / rect.width);
    const y = (event.clientY - rect.top) * (h / rect.height);
    return state.regions.find((b) => b.stage > 0 && x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1) || null;
  }

  // ---------------------------------------------------------------- sharing and exports

  /** One row per working speed and idler, with units in the header. */
  function resultCsv() {
    const r = state.result;
    const rows = [];
    for (const s of r.speeds) {
      for (const i of s.idlers) {
        rows.push([s.speed, fmt(s.ratio), fmt(s.total_db), s.speed === r.worst_speed ? 1 : 0, i.stage, i.name, fmt(i.level_db),
          fmt(i.max_abs_intensity), fmt(i.impacts_per_period), i.stage === s.dominant_stage ? 1 : 0,
          ...(i.metrics ? [fmt(i.metrics.impact_rate_hz), fmt(i.metrics.rms_intensity_ns), fmt(i.metrics.dissipated_power_w)] : ['', '', ''])]);
      }
    }
    return csvText(['working speed', 'ratio (out/in)', 'total l_psum (dB)', 'worst case (0/1)', 'idler stage', 'idler name', 'level l_p (dB)', 'largest |I| (N·s)', 'impacts per period', 'loudest in this speed (0/1)',
      'impact rate (Hz)', 'RMS |I| (N·s)', 'dissipated power (W)'], rows);
  }

  /** A bar's values in words (stage 0: the speed's total). */
  function barText(/** @type {any} */ b) {
    const r = drawn();
    if (!r) return null;
    const s = r.speeds.find((/** @type {any} */ v) => v.speed === b.speed);
    if (!s) return null;
    if (b.stage === 0) return `${speedName(b.speed)} speed: total l_psum = ${s.total_db.toFixed(2)} dB`;
    const i = s.idlers.find((/** @type {any} */ v) => v.stage === b.stage);
    return i ? `${speedName(b.speed)} speed, idler ${i.name}: l_p = ${i.level_db.toFixed(2)} dB, |I|max = ${i.max_abs_intensity.toPrecision(3)} N·s, ${fmt(i.impacts_per_period)} impacts/period` : null;
  }

  // ---------------------------------------------------------------- start

  const select = $('gb-preset');
  fillOptions(select, wasm.gearboxPresetNames().map((name) => ({ value: name, label: /** @type {Record<string, string>} */ (PRESET_LABELS)[name] || name })));
  select.value = DEFAULT_PRESET;
  select.addEventListener('change', () => loadPreset(select.value));
  loadPreset(DEFAULT_PRESET);

  form.addEventListener('input', (/** @type {Event} */ event) => {
    if (event.target !== select) validate();
  });
  form.addEventListener('change', (/** @type {any} */ event) => {
    if (event.target.tagName === 'SELECT' && event.target !== select) validate();
  });
  form.addEventListener('submit', (/** @type {Event} */ event) => {
    event.preventDefault();
    run();
  });
  cancelButton.addEventListener('click', cancel);
  $('gb-add-harmonic').addEventListener('click', () => {
    harmonics.add(null);
    validate();
  });
  canvas.addEventListener('click', (/** @type {MouseEvent} */ event) => {
    const b = regionAt(event);
    if (b) openIdler(b.stage, b.speed);
  });
  canvas.addEventListener('mousemove', (/** @type {MouseEvent} */ event) => {
    const b = regionAt(event);
    canvas.style.cursor = b ? 'pointer' : '';
    canvas.title = b ? `Idler ${speedName(b.stage)} in ${speedName(b.speed)} speed: click to open it in the Single pair tab` : '';
  });
  $('gb-csv').addEventListener('click', () => { if (state.result) download('gearbox-levels.csv', 'text/csv', resultCsv()); });
  $('gb-json').addEventListener('click', () => {
    if (!state.result) return;
    const out = { rattlelab: 'gearbox-result', gearbox: JSON.parse(/** @type {string} */ (state.resultJson)), units: { level: 'dB', intensity: 'N·s', ratio: 'out/in' }, result: state.result };
    download('gearbox-result.json', 'application/json', `${JSON.stringify(out, null, 1)}\n`);
  });
  ctx.onTab((name) => {
    state.visible = name === ctx.decl.name;
    drawChart();
  });
  let resizeTimer = 0;
  window.addEventListener('resize', () => {
    clearTimeout(resizeTimer);
    resizeTimer = window.setTimeout(drawChart, 150);
  });

  return {
    getState() {
      const json = validate();
      return json ? withPins({ gearbox: JSON.parse(json) }) : null;
    },
    setState(st, label) {
      const text = JSON.stringify(st.gearbox);
      wasm.validateGearbox(text); // before anything changes: a bad document changes nothing
      const pins = compare.checkState('gearbox', st.pins, (doc) => wasm.validateGearbox(doc));
      if (state.running) cancel();
      loadDocument(text, st.gearbox.notes ? `${label}: ${st.gearbox.notes}` : label);
      state.label = label;
      compare.fromState('gearbox', pins);
    },
    run() {
      if (pool.ready) run();
      else state.runWhenReady = true;
    },
    /** A gearbox document from elsewhere (the Optimisation tab's best design), its notes shown. */
    open(text, label) {
      if (state.running) cancel();
      loadDocument(text, label);
    },
    charts: {
      'gb-chart': {
        title: 'gearbox noise chart',
        file: 'gearbox-noise',
        svg: (w, h) => wasm.gearboxTotalsSvg(drawn(), w, h, cmp.chartOpts((x) => x)),
        hit(x, y) {
          const b = state.regions.find((r) => x >= r.x0 && x <= r.x1 && y >= r.y0 && y <= r.y1);
          return b ? barText(b) : null;
        },
        // For the keyboard: every bar, speed by speed, at its box's centre (layout px).
        items: () => state.regions.map((b) => ({ x: (b.x0 + b.x1) / 2, y: (b.y0 + b.y1) / 2, text: /** @type {string} */ (barText(b)) })).filter((i) => i.text),
      },
    },
  };
}
