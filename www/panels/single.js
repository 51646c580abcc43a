// @ts-check
// The single-pair panel.
//
// Data flow: form (mm, ms) → scenario JSON (SI) → validateScenario on the main thread as the user
// types (a problem is shown next to its field in words and display units, from the error's
// detail) → Run sends the JSON to this panel's worker (job `single.analyse`, www/panels.js) → the
// worker posts progress and the series, maps and spectra (Float64Arrays) back → the charts are
// drawn here (plotters measures text through the DOM, so charts are drawn on the main thread).
import { wasm } from '../lib/wasm.js';
import { $ } from '../lib/dom.js';
import { fmt, setExact } from '../lib/format.js';
import { field, toSI, displayOf } from '../lib/units.js';
import { describe, errorText } from '../lib/messages.js';
import { statusLine } from '../lib/status.js';
import { createPool, Cancelled } from '../lib/jobs.js';
import { harmonicsTable } from '../lib/harmonics.js';
import { engineForm } from './engine.js';
import { fitCanvas, paint, unpaint } from '../lib/charts.js';
import { csvText } from '../lib/csv.js';
import { selectOpened, fillOptions, download, refusalWords } from '../lib/dom.js';
import { readLimits, fieldHints, checkWork, showFieldHints, derivedBound } from '../lib/limits.js';
import { initTraceImport } from './trace.js';
import * as compare from '../lib/compare.js';
import { mountCompare, runMissing } from './compare.js';
import { mountListen } from './audio.js';
import { singleRows, paramDiff, describeField } from './compare-table.js';

const SAMPLES_PER_PERIOD = 400;
const MAP_SAMPLES_PER_PERIOD = 200; // phase map
const SPECTRUM_SAMPLES_PER_PERIOD = 512; // 6.4 kHz at T = 80 ms: the velocity jumps alias less
const MAX_CHART_PERIODS = 50;
const DEFAULT_PRESET = 'table1';

/** The form's fields: input id → scenario path (label and units from the unit table). */
const FIELD_IDS = {
  driver_radius: 'pair.driver_radius',
  mass: 'pair.mass',
  backlash: 'pair.backlash',
  restitution: 'pair.restitution',
  drag_force: 'pair.drag_force',
  period: 'excitation.period',
  transient_periods: 'run.transient_periods',
  record_periods: 'run.record_periods',
};
const FIELDS = Object.entries(FIELD_IDS).map(([id, path]) => ({ id, ...(/** @type {import('../lib/units.js').Field} */ (field(path))) }));
/** The labels of the fields that set a run's work (its periods), as a refusal names them. */
const WORK_LABELS = ['run.record_periods', 'run.transient_periods'].map((p) => /** @type {import('../lib/units.js').Field} */ (field(p)).label);
/**
 * The analysis settings the page derives (samples per period of the charts, the spectrum's
 * periods) are bounded over the recorded periods: their errors are the Recorded periods field's.
 */
const DERIVED_ARGS = ['samplesPerPeriod', 'mapSamplesPerPeriod', 'spectrumSamplesPerPeriod', 'spectrum.periods'];
/**
 * The core's limits on a form field times a setting of this page (`workLimits()` keys): the
 * field may be at most floor(limit / per). Said in the form's words under the field and checked
 * before Run (issue: Recorded periods above the phase map's samples trapped the run).
 */
const DERIVED_LIMITS = [
  { key: 'max_map_samples', id: 'record_periods', label: 'Recorded periods', per: MAP_SAMPLES_PER_PERIOD, why: `the phase map samples every recorded period ${MAP_SAMPLES_PER_PERIOD} times` },
];

const CLASS_WORDS = {
  no_impact: 'no impact',
  periodic_sticking: 'periodic, sticking (superstable)',
  periodic: 'periodic',
  chaotic: 'chaotic',
  aperiodic: 'not periodic (λ ≤ 0)',
};

/** @param {import('../shell.js').PanelContext} ctx @returns {import('../shell.js').PanelRuntime} */
export function init(ctx) {
  const form = $('scenario-form');
  const runButton = $('run');
  const cancelButton = $('cancel');
  const progressBar = $('progress');
  const statusEl = $('status');
  const setStatus = statusLine(statusEl);
  const canvas = $('chart');

  const state = {
    running: false,
    valid: false,
    runWhenReady: false,
    /** run settings of the preset the form does not show (chatter_speed, initial, ...) */
    extrasRun: /** @type {Record<string, unknown>} */ ({}),
    /** @type {any} */ lastSeries: null,
    /** @type {any} */ lastAnalysis: null, // { motion, maps, spectra } of the last run
    /** @type {string | null} */ lastJson: null,
    /** the periods drawn of the pinned designs' stored results */
    comparePeriods: 0,
    /** @type {any} */ lastShown: null, // the state of the result shown, without its pins
  };

  const pool = createPool({ warm: 1, onReady });
  const limits = readLimits(wasm);
  // Design A vs B: the pins, the difference table and the parameter diff (www/panels/compare.js).
  const cmp = mountCompare({
    panel: 'single',
    after: $('chart').closest('.panel'),
    current: () => {
      const checked = validate({ keepStatus: true });
      return checked ? { doc: JSON.stringify(wasm.validateScenario(checked.json), null, 2), label: pinLabel(checked.json) } : null;
    },
    last: () => (state.lastJson && state.lastAnalysis ? { doc: state.lastJson, result: state.lastAnalysis } : null),
    normalise: (doc) => wasm.validateScenario(doc),
    rows: singleRows,
    onChange: () => {
      // The address holds the result shown with the pinned pair as it now is.
      if (state.lastShown) ctx.shown(withPins(state.lastShown));
      compareSoon();
      drawChart();
    },
  });
  // Listen: the sound of the form's scenario, and A/B of the pinned designs (www/panels/audio.js).
  mountListen({ after: $('spectrum-chart').closest('.panel'), current: () => validate({ keepStatus: true })?.json ?? null });
  const harmonics = harmonicsTable({ body: $('harmonics'), idPrefix: 'h-', onChange: () => validate(), setValue: (input, v) => setExact(input, v, 1) });
  // The engine-order form fills the period and harmonics; the scenario keeps the engine beside them.
  const periodFactor = /** @type {{ factor: number }} */ (FIELDS.find((f) => f.id === 'period')).factor;
  const engine = engineForm({ prefix: '', onBuilt: (x) => { setExact($('period'), x.period, periodFactor); harmonics.fill(x.harmonics); validate(); } });

  // ---------------------------------------------------------------- form ↔ scenario

  function fillForm(/** @type {any} */ doc) {
    for (const f of FIELDS) {
      const [group, key] = f.path.split('.');
      const v = doc[group] && doc[group][key];
      if (v === undefined || v === null) {
        $(f.id).value = '';
        delete $(f.id).dataset.exact;
      } else {
        setExact($(f.id), v, f.factor);
      }
    }
    harmonics.fill(doc.excitation.harmonics);
    engine.fill(doc.excitation);
  }

  /** Reads the form into an SI scenario document; empty or non-numeric inputs are errors here. */
  function readForm() {
    /** @type {{ input: HTMLInputElement, message: string }[]} */
    const errors = [];
    const number = (/** @type {HTMLInputElement} */ input, /** @type {string} */ label) => {
      const text = input.value.trim();
      if (text === '' || !Number.isFinite(Number(text))) {
        errors.push({ input, message: `${label}: enter a number` });
        return 0;
      }
      return Number(text);
    };
    /** The field's SI value: the exact one it was filled with, unless the user changed it. */
    const si = (/** @type {HTMLInputElement} */ input, /** @type {string} */ label, /** @type {number} */ factor) => {
      const v = number(input, label);
      return input.dataset.exact !== undefined && input.value === input.dataset.shown ? Number(input.dataset.exact) : toSI(v, factor);
    };
    /** @type {any} */
    const doc = { pair: {}, excitation: { harmonics: [] }, run: { ...state.extrasRun } };
    for (const f of FIELDS) {
      const [group, key] = f.path.split('.');
      doc[group][key] = si($(f.id), f.label, f.factor);
    }
    doc.excitation.harmonics = harmonics.values((input, label) => si(input, label, 1));
    const kept = engine.engineFor(doc.excitation);
    if (kept) doc.excitation.engine = kept;
    const chartPeriods = $('chart_periods');
    const n = number(chartPeriods, 'Periods drawn');
    if (chartPeriods.value.trim() !== '' && (!Number.isInteger(n) || n < 1 || n > MAX_CHART_PERIODS)) {
      errors.push({ input: chartPeriods, message: `Periods drawn must be a whole number from 1 to ${MAX_CHART_PERIODS}` });
    }
    return { doc, chartPeriods: n, errors };
  }

  /** The form input of a scenario path such as `excitation.harmonics[0].order`, or null. */
  function inputForPath(/** @type {string} */ path) {
    const f = FIELDS.find((x) => x.path === path);
    if (f) return $(f.id);
    const m = /^excitation\.harmonics\[(\d+)\]\.(order|amplitude|phase)$/.exec(path);
    return m ? harmonics.input(Number(m[1]), m[2]) : null;
  }

  function clearErrors() {
    form.querySelectorAll('[aria-invalid="true"]').forEach((/** @type {Element} */ el) => el.removeAttribute('aria-invalid'));
    form.querySelectorAll('.field-error, .form-error').forEach((/** @type {Element} */ el) => { el.textContent = ''; });
  }

  function showError(/** @type {HTMLInputElement} */ input, /** @type {string} */ message) {
    input.setAttribute('aria-invalid', 'true');
    const box = $(`${input.id}-error`) || (input.id.startsWith('h-') ? $('harmonics-error') : $('form-error'));
    box.textContent = message;
    input.setAttribute('aria-describedby', box.id);
  }

  /**
   * Validates the form; shows each problem next to its field. Returns the SI JSON or null. The
   * status line says "Ready." (or why the form is refused), unless `keepStatus`: a check made for
   * Pin or Listen, which are no edit, leaves a valid form's status line ("Done in 12 ms.", a
   * failure) as it is.
   */
  function validate(/** @type {{ keepStatus?: boolean }} */ { keepStatus = false } = {}) {
    clearErrors();
    const { doc, chartPeriods, errors } = readForm();
    for (const e of errors) showError(e.input, e.message);
    let json = null;
    if (errors.length === 0) {
      const text = JSON.stringify(doc, null, 2);
      try {
        wasm.validateScenario(text);
        json = text;
      } catch (e) {
        const d = describe(e);
        const input = d.path && inputForPath(d.path);
        if (input) showError(input, d.text);
        else $('form-error').textContent = d.text;
      }
    }
    showLimits();
    // The limits the analysis charts put on the form's fields, before Run.
    for (const l of DERIVED_LIMITS) {
      const bound = derivedBound(limits, l.key, l.per);
      const input = $(l.id);
      if (json !== null && bound !== null && Number(input.value) > bound) {
        showError(input, `${l.label} must be at most ${bound.toLocaleString('en-US')} (${l.why})`);
        json = null;
      }
    }
    // The work limit, before Run: an estimate over it refuses the run at the Recorded periods field.
    const over = checkWork(wasm, json, { lineEl: $('limits'), transient: Number(doc.run.transient_periods), labels: WORK_LABELS });
    if (over) {
      showError($('record_periods'), over);
      json = null;
    }
    state.valid = json !== null;
    if (json !== null && chartPeriods > Number(doc.run.record_periods)) {
      $('chart_periods-error').textContent = `Only the ${doc.run.record_periods} recorded periods will be drawn`;
    }
    runButton.disabled = state.running || !pool.ready;
    if (!state.running && !(keepStatus && state.valid)) {
      setStatus(state.valid ? (pool.ready ? 'Ready.' : 'Starting the simulation worker…') : refusal(), !state.valid);
    }
    $('scenario-json').textContent = json || JSON.stringify(doc, null, 2);
    return json === null ? null : { json, chartPeriods };
  }

  /** The status while the form is invalid: the first marked field by its label. */
  const refusal = () => refusalWords(form, (input) => FIELDS.find((x) => x.id === input.id)?.label ?? null);

  /** The core's limits as hints under the fields they bound (none when the core states none). */
  function showLimits() {
    /** @type {Parameters<typeof showFieldHints>[1]} */
    const fields = FIELDS.map((f) => ({ path: f.path, input: $(f.id) }));
    // The harmonics' limits once under their table (the first row stands for every row).
    fields.push({ path: 'excitation.harmonics[0].order', input: null, host: $('harmonics').closest('table'), id: 'harmonics-limit', label: 'Harmonic order' });
    // The charts' bound on Recorded periods is the page's words for a core limit on samples.
    const extra = DERIVED_LIMITS.flatMap((l) => {
      const bound = derivedBound(limits, l.key, l.per);
      return bound === null ? [] : [{ path: 'run.record_periods', value: bound, unit: 'periods', why: `for the charts: ${l.why}` }];
    });
    const hints = fieldHints(limits, fields.map((f) => f.path), displayOf, extra);
    showFieldHints(hints, fields);
  }


  function loadPreset(/** @type {string} */ name) {
    const select = $('preset');
    const opened = select.querySelector('option[data-opened]');
    if (opened && name !== opened.value) opened.remove();
    loadScenarioText(wasm.preset(name));
  }

  /** Fills the form from scenario JSON text (SI); throws the core's error if it is invalid. */
  function loadScenarioText(/** @type {string} */ text) {
    const raw = JSON.parse(text);
    const normalised = wasm.validateScenario(text);
    const run = raw.run || {};
    state.extrasRun = {};
    for (const key of ['chatter_speed', 'initial', 'max_events']) {
      if (run[key] !== undefined) state.extrasRun[key] = run[key];
    }
    fillForm(normalised);
    clearResults();
    validate();
  }

  /**
   * Opens a scenario from elsewhere (a gearbox idler, a link, a file) in this form: selects an
   * extra preset entry named `label`, fills the form and clears the last result.
   */
  function openScenario(/** @type {string} */ text, /** @type {string} */ label) {
    if (state.running) cancel();
    selectOpened($('preset'), label);
    loadScenarioText(text);
  }

  function clearResults() {
    ctx.shown(null);
    state.lastShown = null;
    state.lastSeries = null;
    state.lastAnalysis = null;
    $('chart-placeholder').hidden = false;
    document.querySelectorAll(`#panel-${ctx.decl.id} [data-placeholder]`).forEach((p) => { /** @type {HTMLElement} */ (p).hidden = false; });
    for (const id of ['mo-class', 'mo-period', 'mo-flanks', 'mo-lyap', 'me-rate', 'me-rms', 'me-max', 'me-power', 'me-tail']) $(id).textContent = '–';
    $('motion-note').textContent = '';
    $('peaks').replaceChildren();
    $('spectrum-note').textContent = '';
    for (const id of ['sum-ipp', 'sum-max', 'sum-period', 'sum-sticks']) $(id).textContent = '–';
    $('summary-note').textContent = '';
    progressBar.value = 0;
    for (const id of ['chart', 'phase-chart', 'poincare-chart', 'spectrum-chart']) unpaint($(id));
  }

  // ---------------------------------------------------------------- running

  function onReady() {
    if (!state.running) runButton.disabled = false;
    if (state.runWhenReady) {
      state.runWhenReady = false;
      run();
      return;
    }
    // A fresh worker after a cancel or a trap: a failure's message stays until the form changes.
    if (!state.running && state.valid && !statusEl.classList.contains('error')) {
      setStatus(statusEl.textContent.startsWith('Cancelled') ? 'Cancelled. Ready.' : 'Ready.');
    }
    compareSoon();
  }

  /** The analysis settings of a run with `chartPeriods` periods drawn (the worker job's fields). */
  const analysisJob = (/** @type {string} */ json, /** @type {number} */ chartPeriods) => ({
    type: 'single.analyse',
    json,
    periods: Math.min(chartPeriods, MAX_CHART_PERIODS),
    samplesPerPeriod: SAMPLES_PER_PERIOD,
    mapSamplesPerPeriod: MAP_SAMPLES_PER_PERIOD,
    spectrumSamplesPerPeriod: SPECTRUM_SAMPLES_PER_PERIOD,
    spectrumWindow: $('spectrum-window').value,
  });

  /** The pinned designs still to run, at `chartPeriods` periods drawn (other periods: run again). */
  function pinnedJobs(/** @type {number} */ chartPeriods, /** @type {string | null} */ except) {
    if (state.comparePeriods !== chartPeriods) {
      cmp.forget();
      state.comparePeriods = chartPeriods;
    }
    const docs = cmp.missing().filter((d) => d !== except);
    return { docs, jobs: docs.map((d) => analysisJob(d, chartPeriods)) };
  }

  /**
   * Runs the pinned designs that have no result yet, once the worker is free (after a pin
   * changes, a link opens, a run ends): a pin whose slot partner is the form waits for the form's
   * run; two pinned designs run on their own.
   */
  function compareSoon() {
    runMissing({
      cmp,
      pool,
      state,
      ui: { run: runButton, cancel: cancelButton, progress: progressBar },
      pending: () => pinnedJobs(Math.min(Number($('chart_periods').value) || 3, MAX_CHART_PERIODS), null),
      reply: 'analysis',
      noun: ['design', 'designs'],
      finish: finishRun,
      setStatus,
      failure: failureWords,
      redraw: drawChart,
    });
  }

  /** A pin's label: the preset's name, with the fields that differ from the other pin (up to two). */
  function pinLabel(/** @type {string} */ json) {
    const select = $('preset');
    const base = select.selectedOptions[0] ? select.selectedOptions[0].textContent : 'scenario';
    const p = compare.pinned('single');
    const other = p.a || p.b;
    if (!other) return base;
    try {
      const diff = paramDiff(wasm.validateScenario(other.doc), wasm.validateScenario(json));
      if (diff.length === 0 || diff.length > 2) return base;
      return `${base}, ${diff.map((d) => { const f = describeField(d.path); return `${f.label} ${f.show(d.b)}`; }).join(', ')}`;
    } catch (e) {
      return base;
    }
  }

  function run() {
    const checked = validate();
    if (!checked || state.running || !pool.ready) return;
    state.running = true;
    runButton.disabled = true;
    cancelButton.disabled = false;
    progressBar.value = 0;
    setStatus('Running…');
    const json = checked.json;
    const job = analysisJob(json, checked.chartPeriods);
    // The pinned designs without a result run in the same worker, after the form's.
    const pinned = pinnedJobs(job.periods, json);
    const jobs = [job, ...pinned.jobs];
    let elapsed = 0;
    pool.run(jobs, {
      onReply(msg, k) {
        if (msg.type === 'progress') {
          progressBar.value = msg.total > 0 ? (k + msg.done / msg.total) / jobs.length : 0;
        } else if (msg.type === 'analysis' && k > 0) {
          cmp.store(pinned.docs[k - 1], msg.result);
        } else if (msg.type === 'analysis') {
          elapsed = msg.elapsedMs;
          if (jobs.length === 1) finishRun();
          progressBar.value = 1 / jobs.length;
          cmp.store(json, msg.result);
          state.lastSeries = msg.result.series;
          state.lastJson = json;
          state.lastAnalysis = msg.result;
          showSummary(msg.result.series);
          showMotion(msg.result.motion, msg.result.series.period);
          showMetrics(msg.result.metrics);
          showPeaks();
          drawChart();
          state.lastShown = { scenario: JSON.parse(json), view: viewState(checked.chartPeriods) };
          ctx.shown(withPins(state.lastShown));
          cmp.render();
          const both = cmp.comparing() ? ' A and B compared.' : '';
          setStatus(jobs.length === 1 ? `Done in ${msg.elapsedMs.toFixed(0)} ms.${both}` : `Done in ${msg.elapsedMs.toFixed(0)} ms; running the pinned design${jobs.length > 2 ? 's' : ''}…`);
        }
      },
    }).then(() => {
      if (jobs.length === 1) return;
      finishRun();
      progressBar.value = 1;
      cmp.render();
      drawChart();
      setStatus(`Done in ${elapsed.toFixed(0)} ms; A and B compared.`);
      compareSoon();
    }).catch((e) => {
      if (e instanceof Cancelled) return;
      finishRun();
      progressBar.value = 0;
      setStatus(failureWords(e), true);
    });
  }

  /** A failed run in words: the field named by its label; the last result, if any, stays. */
  function failureWords(/** @type {unknown} */ e) {
    const d = describe(e);
    let text = d.text;
    if (d.path && DERIVED_ARGS.includes(d.path)) {
      text = `Recorded periods: too many for the analysis charts, which sample every recorded period (the core allows ${d.detail && d.detail.allowed ? d.detail.allowed : 'fewer'}); lower Recorded periods`;
    } else if (/** @type {any} */ (e).trap) {
      text = `The simulation core failed (${d.text}); its worker was restarted`;
    }
    text = text.replace(/[.\s]+$/, '');
    return state.lastSeries ? `${text}. The last result stays shown.` : `${text}.`;
  }

  /** A state with the pinned pair (www/lib/compare.js), when something is pinned. */
  function withPins(/** @type {any} */ st) {
    const pins = compare.toState('single');
    return pins ? { ...st, pins } : st;
  }

  function viewState(/** @type {number} */ chartPeriods) {
    return {
      chartPeriods, phaseCoords: $('phase-coords').value, spectrumSignal: $('spectrum-signal').value,
      spectrumWindow: $('spectrum-window').value, spectrumScale: $('spectrum-scale').value,
    };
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
    setStatus('Cancelled. Restarting the simulation worker…');
  }

  // ---------------------------------------------------------------- results

  function drawChart() {
    const shown = drawn();
    if (!shown) return;
    if ($(`panel-${ctx.decl.id}`).hidden) return;
    $('chart-placeholder').hidden = true;
    fitCanvas(canvas, 0.5, 320, 560);
    try {
      paint(canvas, (c, r, o) => wasm.drawTimeResponse(c, shown.series, r, withOpts(o, cmp.chartOpts((x) => x.series))));
    } catch (e) {
      setStatus(`Cannot draw the chart: ${errorText(e)}`, true);
    }
    drawAnalysis();
  }

  /** The phase map, Poincaré map and spectrum of the last run. */
  function drawAnalysis() {
    const a = drawn();
    if (!a) return;
    document.querySelectorAll(`#panel-${ctx.decl.id} [data-placeholder]`).forEach((p) => { /** @type {HTMLElement} */ (p).hidden = true; });
    /** @type {[string, number, number, number, (c: HTMLCanvasElement, r: number, o?: any) => unknown][]} */
    const draws = [
      ['phase-chart', 0.47, 300, 520, (c, r, o) => wasm.drawPhaseMap(c, a.maps, $('phase-coords').value, r, withOpts(o, cmp.chartOpts((x) => x.maps)))],
      ['poincare-chart', 0.42, 280, 460, (c, r, o) => wasm.drawPoincareMap(c, a.maps, r, withOpts(o, cmp.chartOpts((x) => x.maps)))],
      ['spectrum-chart', 0.42, 280, 460, (c, r, o) => wasm.drawSpectrum(c, shownSpectrum(a), null, r, withOpts(o, spectrumOpts()))],
    ];
    for (const [id, ratio, min, max, draw] of draws) {
      // A result without the selected window's spectra (the window changed during a run, or a
      // pinned design ran before): the chart waits for them; ensureSpectra computes and redraws.
      if (id === 'spectrum-chart' && !spectraReady()) {
        if (!state.running) setTimeout(ensureSpectra, 0);
        continue;
      }
      const c = $(id);
      fitCanvas(c, ratio, min, max);
      try {
        paint(c, draw);
      } catch (e) {
        setStatus(`Cannot draw the ${id.replace('-chart', '')} chart: ${errorText(e)}`, true);
      }
    }
  }

  /** The spectrum's options: its amplitude scale, and design B when comparing. */
  /** The zoom window `o` of www/lib/charts.js merged with design B's options, or undefined. */
  const withOpts = (/** @type {any} */ o, /** @type {any} */ extra) => (o || extra ? { ...(o ?? {}), ...(extra ?? {}) } : undefined);
  const spectrumOpts = () => ({ scale: $('spectrum-scale').value, ...(cmp.chartOpts(shownSpectrum) || {}) });

  // ---------------------------------------------------------------- the spectrum's window

  /**
   * A result's spectra with the window of the Window select: the run's own (`spectra`, computed
   * with the window the run was sent with) or those computed since for another window
   * (`windowed[window]`, from the `single.spectra` job); null while not computed.
   */
  function spectraOf(/** @type {any} */ r) {
    const w = $('spectrum-window').value;
    if (!r) return null;
    if ((r.spectra.displacement.window ?? 'rectangular') === w) return r.spectra;
    return r.windowed?.[w] ?? null;
  }
  /** The spectrum the chart, the peaks table and the exports show of result `r`. */
  const shownSpectrum = (/** @type {any} */ r) => spectraOf(r)?.[$('spectrum-signal').value] ?? null;

  /** The results shown (the form's last run, and A and B when compared), each with its document. */
  function shownResults() {
    const out = [];
    if (state.lastAnalysis && state.lastJson) out.push({ doc: state.lastJson, result: state.lastAnalysis });
    const pr = cmp.pair();
    for (const d of pr ? [pr.a, pr.b] : []) if (d.result && !out.some((o) => o.result === d.result)) out.push({ doc: d.doc, result: d.result });
    return out;
  }
  const spectraReady = () => shownResults().every((o) => spectraOf(o.result));

  /**
   * Computes the spectra with the selected window of every result shown that lacks them (one
   * `single.spectra` job each: the spectrum only, the series and maps stay), then shows them.
   * Nothing to compute: shows them at once.
   */
  function ensureSpectra() {
    const w = $('spectrum-window').value;
    const need = shownResults().filter((o) => !spectraOf(o.result));
    if (need.length === 0) {
      showPeaks();
      drawAnalysis();
      spectrumViewShown();
      return;
    }
    if (state.running || !pool.ready) return; // the run under way, or the next, is sent with the window
    state.running = true;
    runButton.disabled = true;
    cancelButton.disabled = false;
    setStatus(`Computing the ${w === 'flat_top' ? 'flat-top' : w} spectra…`);
    const jobs = need.map((o) => ({ type: 'single.spectra', json: o.doc, samplesPerPeriod: SPECTRUM_SAMPLES_PER_PERIOD, window: w }));
    pool.run(jobs, {
      onReply(msg, k) {
        if (msg.type === 'spectra') need[k].result.windowed = { ...(need[k].result.windowed || {}), [w]: msg.result };
      },
    }).then(() => {
      finishRun();
      setStatus(`Done: the ${w === 'flat_top' ? 'flat-top' : w} spectra.`);
      ensureSpectra();
    }).catch((e) => {
      if (e instanceof Cancelled) return;
      finishRun();
      setStatus(`The spectra did not compute: ${failureWords(e)}`, true);
    });
  }

  /** The link and saved state of the result shown take the spectrum's selects as they now are. */
  function spectrumViewShown() {
    if (!state.lastShown) return;
    const view = { spectrumSignal: $('spectrum-signal').value, spectrumWindow: $('spectrum-window').value, spectrumScale: $('spectrum-scale').value };
    state.lastShown = { ...state.lastShown, view: { ...state.lastShown.view, ...view } };
    ctx.shown(withPins(state.lastShown));
  }

  /** The result the charts draw first: design A's when A and B are compared, else the last run's. */
  const drawn = () => cmp.primary(state.lastAnalysis);

  function showMotion(/** @type {any} */ m, /** @type {number} */ period) {
    $('mo-class').textContent = /** @type {Record<string, string>} */ (CLASS_WORDS)[m.class] || m.class;
    $('mo-period').textContent = m.period === null ? 'not periodic' : `n = ${m.period}`;
    const [f0, f1] = m.impacts_per_period_by_flank;
    $('mo-flanks').textContent = `${f0.toFixed(2)} / ${f1.toFixed(2)}`;
    $('mo-lyap').textContent = m.lyapunov_per_period === null
      ? 'superstable (−∞)'
      : `${m.lyapunov_per_period.toPrecision(3)} /period = ${m.lyapunov_per_second.toPrecision(3)} 1/s`;
    $('motion-note').textContent = `exponent of the stroboscopic map (T = ${(period * 1e3).toPrecision(4)} ms); a sticking orbit is superstable`;
  }

  /** The rattle metrics table (SI from the core; power shown in mW). */
  function showMetrics(/** @type {import('../../packaging/node/rattlelab').Metrics} */ m) {
    const cells = { rate: m.impact_rate_hz.toPrecision(4), rms: m.rms_intensity_ns.toPrecision(4), max: m.max_abs_intensity_ns.toPrecision(4),
      power: (m.dissipated_power_w * 1e3).toPrecision(4), tail: (m.tail_power_w * 1e3).toPrecision(3) };
    for (const [k, v] of Object.entries(cells)) $(`me-${k}`).textContent = v;
  }

  function showPeaks() {
    const a = state.lastAnalysis;
    if (!a) return;
    const spec = shownSpectrum(a);
    if (!spec) return;
    const unit = spec.signal === 'velocity' ? 'mm/s' : 'mm';
    $('peaks-unit').textContent = unit;
    const base = spec.resolutionHz * spec.periods;
    const rows = spec.peaks.map((/** @type {any} */ p, /** @type {number} */ k) => {
      const tr = document.createElement('tr');
      for (const text of [String(k + 1), p.frequency_hz.toFixed(3), (p.frequency_hz / base).toFixed(2), (p.amplitude * 1e3).toPrecision(4)]) {
        const td = document.createElement('td');
        td.textContent = text;
        tr.appendChild(td);
      }
      return tr;
    });
    $('peaks').replaceChildren(...rows);
    $('spectrum-note').textContent = `Dominant lines over P = ${spec.periods} periods (a multiple of the motion's period n), ${spec.samplesPerPeriod} samples per period, resolution ${spec.resolutionHz.toPrecision(3)} Hz. ${spec.normalisation}.`;
  }

  function showSummary(/** @type {any} */ series) {
    const s = series.summary;
    $('sum-ipp').textContent = s.impacts_per_period.toFixed(2);
    $('sum-max').textContent = s.max_abs_intensity > 0 ? `${s.max_abs_intensity.toPrecision(4)} N·s` : 'no impacts';
    $('sum-period').textContent = s.period === null ? 'not periodic' : s.period === 1 ? 'period 1 (periodic)' : `period ${s.period}`;
    $('sum-sticks').textContent = String(series.stickCount);
    $('summary-note').textContent = `over ${series.impactCount} impacts in the recorded window`;
  }

  // ---------------------------------------------------------------- exports

  const exportResult = (/** @type {string} */ id, /** @type {string} */ name, /** @type {string} */ type, /** @type {() => string} */ build) => {
    $(id).addEventListener('click', () => {
      if (!state.lastSeries) {
        setStatus('Cannot export: run first', true);
        return;
      }
      download(name, type, build());
    });
  };
  exportResult('single-impacts-csv', 'impacts.csv', 'text/csv', () => impactsCsv(state.lastSeries));
  exportResult('single-series-csv', 'time-series.csv', 'text/csv', () => seriesCsv(state.lastSeries));
  // The spectrum shown (the run's own while another window's spectra compute).
  const exported = () => shownSpectrum(state.lastAnalysis) || state.lastAnalysis.spectra[$('spectrum-signal').value];
  exportResult('single-spectrum-csv', 'spectrum.csv', 'text/csv', () => spectrumCsv(exported(), state.lastSeries.period));
  exportResult('single-json', 'single-pair-result.json', 'application/json', resultJson);

  /** The whole last result in SI, with the units named. */
  function resultJson() {
    const s = state.lastSeries;
    const a = state.lastAnalysis;
    const arr = (/** @type {ArrayLike<number>} */ v) => Array.from(v);
    const spectrum = (/** @type {any} */ sp) => ({
      signal: sp.signal, unit: sp.signal === 'velocity' ? 'm/s' : 'm', window: sp.window ?? 'rectangular', periods: sp.periods, samplesPerPeriod: sp.samplesPerPeriod,
      resolutionHz: sp.resolutionHz, normalisation: sp.normalisation, peaks: sp.peaks, frequencyHz: arr(sp.frequencyHz), amplitude: arr(sp.amplitude),
    });
    const out = {
      rattlelab: 'single-pair-result',
      scenario: JSON.parse(/** @type {string} */ (state.lastJson)),
      units: { t: 's', x: 'm', y: 'm', intensity: 'N·s', frequency: 'Hz', lyapunov_per_period: '1/period', lyapunov_per_second: '1/s',
        impact_rate_hz: 'Hz', rms_intensity_ns: 'N·s', max_abs_intensity_ns: 'N·s', dissipated_power_w: 'W', tail_power_w: 'W' },
      summary: s.summary,
      motion: a.motion,
      metrics: a.metrics,
      stickCount: s.stickCount,
      impactCount: s.impactCount,
      impactsDrawn: { t: arr(s.impactT), flank: arr(s.impactFlank), x: arr(s.impactX), intensity: arr(s.impactIntensity) },
      series: { t: arr(s.t), x: arr(s.x), y: arr(s.y), yPlusBacklash: arr(s.yPlusBacklash) },
      // The spectra with the window shown (the run's own while the other window's compute).
      spectra: { displacement: spectrum((spectraOf(a) || a.spectra).displacement), velocity: spectrum((spectraOf(a) || a.spectra).velocity) },
    };
    return `${JSON.stringify(out, null, 1)}\n`;
  }

  // ---------------------------------------------------------------- start

  const select = $('preset');
  fillOptions(select, wasm.presetNames().map((name) => ({ value: name, label: name === 'table1' ? 'Table 1 (paper)' : name })));
  select.value = DEFAULT_PRESET;
  select.addEventListener('change', () => {
    if (select.value !== 'opened') loadPreset(select.value);
  });
  loadPreset(DEFAULT_PRESET);

  form.addEventListener('input', () => validate());
  form.addEventListener('submit', (/** @type {Event} */ event) => {
    event.preventDefault();
    run();
  });
  cancelButton.addEventListener('click', cancel);
  $('phase-coords').addEventListener('change', drawAnalysis);
  $('spectrum-signal').addEventListener('change', () => {
    showPeaks();
    drawAnalysis();
    spectrumViewShown();
  });
  $('spectrum-scale').addEventListener('change', () => {
    drawAnalysis();
    spectrumViewShown();
  });
  // Another window: the spectra only, computed once per window and result (ensureSpectra).
  $('spectrum-window').addEventListener('change', ensureSpectra);
  $('add-harmonic').addEventListener('click', () => {
    harmonics.add(null);
    validate();
  });
  // "From a measured trace": its period and harmonics replace the excitation's.
  initTraceImport({ mount: $('trace-import'), onUse: (period, list) => {
    setExact($('period'), period, /** @type {any} */ (FIELDS.find((f) => f.id === 'period')).factor);
    harmonics.fill(list);
    validate();
  } });
  let resizeTimer = 0;
  window.addEventListener('resize', () => {
    clearTimeout(resizeTimer);
    resizeTimer = window.setTimeout(drawChart, 150);
  });
  ctx.onTab((name) => { if (name === ctx.decl.name) drawChart(); });

  const series = () => drawn() && drawn().series;
  const analysis = () => drawn();
  return {
    getState() {
      const checked = validate();
      if (!checked) return null;
      return withPins({
        scenario: JSON.parse(checked.json),
        view: viewState(checked.chartPeriods),
      });
    },
    setState(st, label) {
      const view = st.view || {};
      const n = view.chartPeriods;
      if (n !== undefined && !(Number.isInteger(n) && n >= 1 && n <= MAX_CHART_PERIODS)) {
        throw new Error(`single-pair state: view.chartPeriods must be a whole number from 1 to ${MAX_CHART_PERIODS} (got ${JSON.stringify(n)})`);
      }
      const text = JSON.stringify(st.scenario);
      wasm.validateScenario(text); // before anything changes: a bad document changes nothing
      const pins = compare.checkState('single', st.pins, (doc) => wasm.validateScenario(doc));
      openScenario(text, label || 'Shared scenario');
      compare.fromState('single', pins);
      if (n !== undefined) $('chart_periods').value = String(n);
      if (view.phaseCoords) $('phase-coords').value = view.phaseCoords;
      if (view.spectrumSignal) $('spectrum-signal').value = view.spectrumSignal;
      $('spectrum-window').value = view.spectrumWindow || 'rectangular';
      $('spectrum-scale').value = view.spectrumScale || 'linear';
      validate();
    },
    run() {
      if (pool.ready) run();
      else state.runWhenReady = true;
    },
    open: openScenario,
    charts: {
      chart: {
        title: 'time response chart',
        file: 'time-response',
        svg: (w, h) => wasm.timeResponseSvg(series(), w, h, cmp.chartOpts((x) => x.series)),
        points: () => timeResponsePoints(series(), canvas.dataset.view === 'gap'),
      },
      'phase-chart': {
        title: 'phase map',
        file: 'phase-map',
        svg: (w, h) => wasm.phaseMapSvg(analysis().maps, $('phase-coords').value, w, h, cmp.chartOpts((x) => x.maps)),
        points: () => phasePoints(analysis(), $('phase-coords').value),
      },
      'poincare-chart': {
        title: 'Poincaré map',
        file: 'poincare-map',
        svg: (w, h) => wasm.poincareMapSvg(analysis().maps, w, h, cmp.chartOpts((x) => x.maps)),
        twoPlots: true,
        points: (k) => poincarePoints(analysis(), k),
      },
      'spectrum-chart': {
        title: 'spectrum',
        file: 'spectrum',
        svg: (w, h) => wasm.spectrumSvg(shownSpectrum(analysis()), null, w, h, spectrumOpts()),
        points: () => spectrumPoints(shownSpectrum(analysis())),
      },
    },
  };
}

// ---------------------------------------------------------------- exports and read-out points (pure)

/** Impacts of the periods drawn, one row each, SI converted to ms / mm. */
export function impactsCsv(/** @type {any} */ s) {
  const rows = [];
  for (let i = 0; i < s.impactT.length; i++) rows.push([fmt(s.impactT[i] * 1e3), s.impactFlank[i], fmt(s.impactX[i] * 1e3), fmt(s.impactIntensity[i])]);
  return csvText(['time t (ms)', 'flank (0 = lower y / 1 = upper y + j)', 'idler displacement x (mm)', 'impact intensity I (N·s)'], rows);
}

/** The sampled time response of the periods drawn. */
export function seriesCsv(/** @type {any} */ s) {
  const rows = [];
  for (let i = 0; i < s.t.length; i++) rows.push([fmt(s.t[i] * 1e3), fmt(s.x[i] * 1e3), fmt(s.y[i] * 1e3), fmt(s.yPlusBacklash[i] * 1e3)]);
  return csvText(['time t (ms)', 'idler displacement x (mm)', 'driver flank y (mm)', 'driver flank y + j (mm)'], rows);
}

/** One spectrum: every line with its order of the base frequency 1/T. */
export function spectrumCsv(/** @type {any} */ spec, /** @type {number} */ period) {
  const unit = spec.signal === 'velocity' ? 'mm/s' : 'mm';
  const rows = [];
  for (let i = 0; i < spec.frequencyHz.length; i++) rows.push([fmt(spec.frequencyHz[i]), fmt(spec.frequencyHz[i] * period), fmt(spec.amplitude[i] * 1e3)]);
  return csvText(['frequency f (Hz)', 'order (× 1/T)', `amplitude of ${spec.signal} (${unit})`], rows);
}

// Points for the read-outs, in the units of each chart's frame (see docs/web.md).
/**
 * The time response's read-out points in the chart's display units (ms, mm): in the absolute
 * view the idler's x(t) and the impacts at x; in the gap view (`gap`) z = x − y and the impacts on
 * the flank lines z = 0 and z = j.
 */
function timeResponsePoints(/** @type {any} */ s, gap = false) {
  if (!s) return [];
  const pts = [];
  const j = s.t.length ? (s.yPlusBacklash[0] - s.y[0]) * 1e3 : 0;
  for (let i = 0; i < s.impactT.length; i++) {
    const y = gap ? (s.impactFlank[i] === 1 ? j : 0) : s.impactX[i] * 1e3;
    pts.push({ x: s.impactT[i] * 1e3, y, mark: true, text: `impact on flank ${s.impactFlank[i]}, I = ${s.impactIntensity[i].toPrecision(3)} N·s` });
  }
  const stride = Math.max(1, Math.floor(s.t.length / 600));
  for (let i = 0; i < s.t.length; i += stride) pts.push({ x: s.t[i] * 1e3, y: (gap ? s.x[i] - s.y[i] : s.x[i]) * 1e3, text: 'idler' });
  return pts;
}

function phasePoints(/** @type {any} */ a, /** @type {string} */ coords) {
  if (!a) return [];
  const m = a.maps;
  const [px, pv, sx, sv] = coords === 'idler' ? [m.phaseX, m.phaseXDot, m.poincareX, m.poincareXDot] : [m.phaseZ, m.phaseZDot, m.poincareZ, m.poincareZDot];
  const pts = [];
  for (let i = 0; i < sx.length; i++) pts.push({ x: sx[i] * 1e3, y: sv[i] * 1e3, text: `state at t = ${i}T` });
  const stride = Math.max(1, Math.floor(px.length / 800));
  for (let i = 0; i < px.length; i += stride) pts.push({ x: px[i] * 1e3, y: pv[i] * 1e3, text: 'trajectory' });
  return pts;
}

function poincarePoints(/** @type {any} */ a, /** @type {number} */ k) {
  if (!a) return [];
  const m = a.maps;
  const pts = [];
  if (k === 0) {
    for (let i = 0; i < m.poincareZ.length; i++) pts.push({ x: m.poincareZ[i] * 1e3, y: m.poincareZDot[i] * 1e3, text: `state at t = ${i}T` });
  } else {
    for (let i = 0; i < m.impactPhase.length; i++) {
      pts.push({ x: m.impactPhase[i] * 1e3, y: m.impactRelativeSpeed[i] * 1e3, text: `impact on flank ${m.impactFlank[i]}` });
    }
  }
  return pts;
}

function spectrumPoints(/** @type {any} */ spec) {
  if (!spec) return [];
  const pts = [];
  for (let i = 0; i < spec.frequencyHz.length; i++) pts.push({ x: spec.frequencyHz[i], y: spec.amplitude[i] * 1e3, text: 'line' });
  return pts;
}
