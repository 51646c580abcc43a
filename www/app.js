// rattlelab page: the tabs, the wasm loading and the single-pair panel (the gearbox panel is
// www/gearbox.js, which gets what it needs from window.rattlelabPage once the module is loaded).
//
// Data flow: form (mm, ms) → scenario JSON (SI) → validateScenario on the main thread as the user
// types → Run posts the JSON to a Web Worker running its own wasm instance → the worker posts
// progress and the series (Float64Arrays) back → drawTimeResponse draws on the canvas here (plotters
// measures text through the DOM, so charts are drawn on the main thread).
//
// Two ways to load: served over http (www/, wasm fetched from pkg/), or the offline bundle
// dist/rattlelab.html, which defines window.RATTLELAB_OFFLINE = { wasmBase64, workerSource } and
// inlines the wasm-bindgen glue in <script id="rattlelab-bindgen">.
'use strict';

(() => {
  const OFFLINE = window.RATTLELAB_OFFLINE || null;
  const SAMPLES_PER_PERIOD = 400;
  const MAP_SAMPLES_PER_PERIOD = 200; // phase map
  const SPECTRUM_SAMPLES_PER_PERIOD = 512; // 6.4 kHz at T = 80 ms: the velocity jumps alias less
  const MAX_CHART_PERIODS = 50;
  const DEFAULT_PRESET = 'table1';

  // Form fields: scenario path, label, display unit and the factor from display unit to SI.
  const FIELDS = [
    { id: 'driver_radius', path: 'pair.driver_radius', label: 'Driver radius', unit: 'mm', si: 'm', scale: 1e-3 },
    { id: 'mass', path: 'pair.mass', label: 'Idler mass', unit: 'kg', si: 'kg', scale: 1 },
    { id: 'backlash', path: 'pair.backlash', label: 'Backlash', unit: 'mm', si: 'm', scale: 1e-3 },
    { id: 'restitution', path: 'pair.restitution', label: 'Restitution', unit: '', si: '', scale: 1 },
    { id: 'drag_force', path: 'pair.drag_force', label: 'Drag force', unit: 'N', si: 'N', scale: 1 },
    { id: 'period', path: 'excitation.period', label: 'Base period', unit: 'ms', si: 's', scale: 1e-3 },
    { id: 'transient_periods', path: 'run.transient_periods', label: 'Transient periods', unit: '', si: '', scale: 1 },
    { id: 'record_periods', path: 'run.record_periods', label: 'Recorded periods', unit: '', si: '', scale: 1 },
  ];
  const HARMONIC_COLUMNS = [
    { key: 'order', label: 'Order', unit: '', si: '', step: '1' },
    { key: 'amplitude', label: 'Amplitude', unit: 'rad/s', si: 'rad/s', step: 'any' },
    { key: 'phase', label: 'Phase', unit: 'rad', si: 'rad', step: 'any' },
  ];

  const $ = (id) => document.getElementById(id);
  const form = $('scenario-form');
  const runButton = $('run');
  const cancelButton = $('cancel');
  const progressBar = $('progress');
  const statusLine = $('status');
  const canvas = $('chart');
  const harmonicsBody = $('harmonics');

  const state = {
    module: null, // compiled WebAssembly.Module, shared with every worker
    worker: null,
    workerReady: false,
    runId: 0,
    running: false,
    valid: false,
    extrasRun: {}, // run settings of the preset the form does not show (chatter_speed, initial, ...)
    lastSeries: null,
    lastAnalysis: null, // { motion, maps, spectra } of the last run
  };

  // Handed to www/gearbox.js once the module is compiled: onReady(fn) calls fn(api) with
  // { newWorker(onMessage), openScenario(text, label), showTab(name), onTab(fn) }.
  const readyCallbacks = [];
  let pageApi = null;
  const tabCallbacks = [];
  window.rattlelabPage = {
    onReady(fn) {
      if (pageApi) fn(pageApi);
      else readyCallbacks.push(fn);
    },
  };

  // ---------------------------------------------------------------- loading

  function base64ToBytes(b64) {
    const bin = atob(b64);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    return bytes;
  }

  async function compileWasm() {
    if (OFFLINE) return WebAssembly.compile(base64ToBytes(OFFLINE.wasmBase64));
    if (location.protocol === 'file:') {
      throw new Error('this page needs a web server; for use without one open dist/rattlelab.html');
    }
    const response = await fetch('pkg/rattlelab_bg.wasm');
    if (!response.ok) throw new Error(`cannot load pkg/rattlelab_bg.wasm (HTTP ${response.status}); run scripts/build-web.sh`);
    return WebAssembly.compile(await response.arrayBuffer());
  }

  /** A simulation worker (worker.js, or a blob of the inlined glue and worker offline), sent the module. */
  function newWorker(onMessage) {
    let worker;
    if (OFFLINE) {
      const glue = $('rattlelab-bindgen').textContent;
      const url = URL.createObjectURL(new Blob([glue, '\n', OFFLINE.workerSource], { type: 'text/javascript' }));
      worker = new Worker(url);
      URL.revokeObjectURL(url);
    } else {
      worker = new Worker('worker.js');
    }
    worker.onmessage = onMessage;
    worker.postMessage({ type: 'init', module: state.module });
    return worker;
  }

  function startWorker() {
    const worker = newWorker(onWorkerMessage);
    state.worker = worker;
    state.workerReady = false;
    worker.onerror = (event) => {
      event.preventDefault();
      finishRun();
      setStatus(`The simulation worker failed: ${event.message || 'unknown error'}`, true);
    };
  }

  // ---------------------------------------------------------------- form ↔ scenario

  const fmt = (v) => String(+Number(v).toPrecision(12));

  function addHarmonicRow(h) {
    const k = harmonicsBody.rows.length;
    const tr = document.createElement('tr');
    for (const col of HARMONIC_COLUMNS) {
      const td = document.createElement('td');
      const input = document.createElement('input');
      input.type = 'number';
      input.step = col.step;
      input.inputMode = 'decimal';
      input.dataset.key = col.key;
      input.setAttribute('aria-label', `Harmonic ${k + 1} ${col.label.toLowerCase()}${col.unit ? ` (${col.unit})` : ''}`);
      input.value = h ? fmt(h[col.key] ?? 0) : col.key === 'order' ? String(k + 1) : '0';
      td.appendChild(input);
      tr.appendChild(td);
    }
    const td = document.createElement('td');
    const remove = document.createElement('button');
    remove.type = 'button';
    remove.className = 'remove';
    remove.textContent = '×';
    remove.title = 'Remove this harmonic';
    remove.setAttribute('aria-label', 'Remove this harmonic');
    remove.addEventListener('click', () => {
      tr.remove();
      renumberHarmonics();
      validate();
    });
    td.appendChild(remove);
    tr.appendChild(td);
    harmonicsBody.appendChild(tr);
    renumberHarmonics();
  }

  function renumberHarmonics() {
    const rows = [...harmonicsBody.rows];
    rows.forEach((tr, k) => {
      tr.querySelectorAll('input').forEach((input) => {
        const col = HARMONIC_COLUMNS.find((c) => c.key === input.dataset.key);
        input.id = `h-${col.key}-${k}`;
        input.setAttribute('aria-label', `Harmonic ${k + 1} ${col.label.toLowerCase()}${col.unit ? ` (${col.unit})` : ''}`);
      });
      tr.querySelector('.remove').disabled = rows.length === 1;
    });
  }

  function fillForm(doc) {
    for (const f of FIELDS) {
      const [group, key] = f.path.split('.');
      const v = doc[group] && doc[group][key];
      $(f.id).value = v === undefined || v === null ? '' : fmt(v / f.scale);
    }
    harmonicsBody.replaceChildren();
    for (const h of doc.excitation.harmonics) addHarmonicRow(h);
    if (harmonicsBody.rows.length === 0) addHarmonicRow(null);
  }

  /** Reads the form into an SI scenario document; empty or non-numeric inputs are errors here. */
  function readForm() {
    const errors = [];
    const number = (input, label) => {
      const text = input.value.trim();
      if (text === '' || !Number.isFinite(Number(text))) {
        errors.push({ input, message: `${label}: enter a number` });
        return 0;
      }
      return Number(text);
    };
    const doc = { pair: {}, excitation: { harmonics: [] }, run: { ...state.extrasRun } };
    for (const f of FIELDS) {
      const [group, key] = f.path.split('.');
      doc[group][key] = number($(f.id), f.label) * f.scale;
    }
    [...harmonicsBody.rows].forEach((tr, k) => {
      const h = {};
      tr.querySelectorAll('input').forEach((input) => {
        const col = HARMONIC_COLUMNS.find((c) => c.key === input.dataset.key);
        h[col.key] = number(input, `Harmonic ${k + 1} ${col.label.toLowerCase()}`);
      });
      doc.excitation.harmonics.push(h);
    });
    const chartPeriods = $('chart_periods');
    const n = number(chartPeriods, 'Periods drawn');
    if (chartPeriods.value.trim() !== '' && (!Number.isInteger(n) || n < 1 || n > MAX_CHART_PERIODS)) {
      errors.push({ input: chartPeriods, message: `Periods drawn must be a whole number from 1 to ${MAX_CHART_PERIODS}` });
    }
    return { doc, chartPeriods: n, errors };
  }

  /** The form input and its description for a scenario path such as `excitation.harmonics[0].order`. */
  function fieldForPath(path) {
    const f = FIELDS.find((x) => x.path === path);
    if (f) return { input: $(f.id), label: f.label, unit: f.unit, si: f.si, scale: f.scale };
    const m = /^excitation\.harmonics\[(\d+)\]\.(order|amplitude|phase)$/.exec(path);
    if (m) {
      const col = HARMONIC_COLUMNS.find((c) => c.key === m[2]);
      const input = $(`h-${m[2]}-${m[1]}`);
      if (input) return { input, label: `Harmonic ${Number(m[1]) + 1} ${col.label.toLowerCase()}`, unit: col.unit, si: col.si, scale: 1 };
    }
    return null;
  }

  /**
   * Turns a core message (`pair.backlash must be greater than 0 m (got -0.001)`, SI, scenario path
   * first) into one for the form (`Backlash must be greater than 0 mm`).
   */
  function humanMessage(path, message, field) {
    let rest = message.slice(path.length).replace(/\s*\(got [^)]*\)\s*$/, '');
    if (field.si && field.unit && field.si !== field.unit) {
      const si = field.si.replace(/[/]/g, '\\/');
      rest = rest.replace(new RegExp(`(-?\\d+(?:\\.\\d+)?(?:e[+-]?\\d+)?)\\s*${si}\\b`, 'g'),
        (_, num) => `${fmt(Number(num) / field.scale)} ${field.unit}`);
    }
    rest = rest.trim();
    return rest.startsWith(':') ? `${field.label}${rest}` : `${field.label} ${rest}`;
  }

  /** The scenario path a core error message starts with (see src/wasm/mod.rs). */
  function pathOf(message) {
    const m = /^([A-Za-z_]\w*(?:\.[A-Za-z_]\w*|\[\d+\])*)/.exec(message);
    return m ? m[1] : null;
  }

  function clearErrors() {
    form.querySelectorAll('[aria-invalid="true"]').forEach((el) => el.removeAttribute('aria-invalid'));
    form.querySelectorAll('.field-error, .form-error').forEach((el) => { el.textContent = ''; });
  }

  function showError(input, message) {
    input.setAttribute('aria-invalid', 'true');
    const box = $(`${input.id}-error`) || (input.id.startsWith('h-') ? $('harmonics-error') : $('form-error'));
    box.textContent = message;
    input.setAttribute('aria-describedby', box.id);
  }

  /** Validates the form; shows each problem next to its field. Returns the SI JSON or null. */
  function validate() {
    clearErrors();
    const { doc, chartPeriods, errors } = readForm();
    for (const e of errors) showError(e.input, e.message);
    let json = null;
    if (errors.length === 0) {
      const text = JSON.stringify(doc, null, 2);
      try {
        wasm_bindgen.validateScenario(text);
        json = text;
      } catch (e) {
        const message = String((e && e.message) || e);
        const path = pathOf(message);
        const field = path && fieldForPath(path);
        if (field) showError(field.input, humanMessage(path, message, field));
        else $('form-error').textContent = message;
      }
    }
    state.valid = json !== null;
    if (json !== null && chartPeriods > Number(doc.run.record_periods)) {
      $('chart_periods-error').textContent = `Only the ${doc.run.record_periods} recorded periods will be drawn`;
    }
    runButton.disabled = !state.valid || state.running || !state.workerReady;
    if (!state.running) {
      setStatus(state.valid ? (state.workerReady ? 'Ready.' : 'Starting the simulation worker…') : 'Fix the marked field to run.', !state.valid);
    }
    $('scenario-json').textContent = json || JSON.stringify(doc, null, 2);
    return json === null ? null : { json, chartPeriods };
  }

  function loadPreset(name) {
    const select = $('preset');
    const opened = select.querySelector('option[data-opened]');
    if (opened && name !== opened.value) opened.remove();
    loadScenarioText(wasm_bindgen.preset(name));
  }

  /** Fills the form from scenario JSON text (SI); throws the core's error if it is invalid. */
  function loadScenarioText(text) {
    const raw = JSON.parse(text);
    const normalised = wasm_bindgen.validateScenario(text);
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
   * Opens a scenario from elsewhere (the gearbox panel's idlers) in this form: selects an extra
   * preset entry named `label`, fills the form, clears the last result and shows this tab.
   */
  function openScenario(text, label) {
    if (state.running) cancel();
    const select = $('preset');
    let option = select.querySelector('option[data-opened]');
    if (!option) {
      option = document.createElement('option');
      option.dataset.opened = 'true';
      option.value = 'opened';
      select.appendChild(option);
    }
    option.textContent = label;
    select.value = 'opened';
    loadScenarioText(text);
    showTab('single');
  }

  function clearResults() {
    state.lastSeries = null;
    state.lastAnalysis = null;
    $('chart-placeholder').hidden = false;
    document.querySelectorAll('#panel-single [data-placeholder]').forEach((p) => { p.hidden = false; });
    for (const id of ['mo-class', 'mo-period', 'mo-flanks', 'mo-lyap']) $(id).textContent = '–';
    $('motion-note').textContent = '';
    $('peaks').replaceChildren();
    $('spectrum-note').textContent = '';
    for (const id of ['sum-ipp', 'sum-max', 'sum-period', 'sum-sticks']) $(id).textContent = '–';
    $('summary-note').textContent = '';
    progressBar.value = 0;
  }

  // ---------------------------------------------------------------- tabs

  const TABS = { single: 'tab-single', gearbox: 'tab-gearbox', bifurcation: 'tab-bif', map: 'tab-map', optimisation: 'tab-opt' };

  function showTab(name) {
    for (const [key, id] of Object.entries(TABS)) {
      const tab = $(id);
      const on = key === name;
      tab.setAttribute('aria-selected', String(on));
      tab.tabIndex = on ? 0 : -1;
      $(tab.getAttribute('aria-controls')).hidden = !on;
    }
    if (name === 'single') drawChart();
    for (const fn of tabCallbacks) fn(name);
  }

  function setUpTabs() {
    const names = Object.keys(TABS);
    names.forEach((name, k) => {
      const tab = $(TABS[name]);
      tab.addEventListener('click', () => showTab(name));
      tab.addEventListener('keydown', (event) => {
        const step = event.key === 'ArrowRight' ? 1 : event.key === 'ArrowLeft' ? -1 : 0;
        if (!step) return;
        event.preventDefault();
        const next = names[(k + step + names.length) % names.length];
        showTab(next);
        $(TABS[next]).focus();
      });
    });
  }

  // ---------------------------------------------------------------- running

  function setStatus(text, isError) {
    statusLine.textContent = text;
    statusLine.classList.toggle('error', Boolean(isError));
  }

  function run() {
    const checked = validate();
    if (!checked || state.running || !state.workerReady) return;
    state.running = true;
    state.runId += 1;
    runButton.disabled = true;
    cancelButton.disabled = false;
    progressBar.value = 0;
    setStatus('Running…');
    state.worker.postMessage({
      type: 'analyse',
      id: state.runId,
      json: checked.json,
      periods: Math.min(checked.chartPeriods, MAX_CHART_PERIODS),
      samplesPerPeriod: SAMPLES_PER_PERIOD,
      mapSamplesPerPeriod: MAP_SAMPLES_PER_PERIOD,
      spectrumSamplesPerPeriod: SPECTRUM_SAMPLES_PER_PERIOD,
    });
  }

  function finishRun() {
    state.running = false;
    cancelButton.disabled = true;
    runButton.disabled = !state.valid || !state.workerReady;
  }

  function cancel() {
    if (!state.running) return;
    state.worker.terminate();
    finishRun();
    progressBar.value = 0;
    startWorker();
    runButton.disabled = true;
    setStatus('Cancelled. Restarting the simulation worker…');
  }

  function onWorkerMessage(event) {
    const msg = event.data;
    if (msg.type === 'ready') {
      state.workerReady = true;
      if (!state.running) runButton.disabled = !state.valid;
      if (!state.running && state.valid) {
        setStatus(statusLine.textContent.startsWith('Cancelled') ? 'Cancelled. Ready.' : 'Ready.');
      }
      return;
    }
    if (msg.id !== null && msg.id !== state.runId) return; // a stale run
    if (msg.type === 'progress') {
      progressBar.value = msg.total > 0 ? msg.done / msg.total : 0;
    } else if (msg.type === 'analysis') {
      finishRun();
      progressBar.value = 1;
      state.lastSeries = msg.result.series;
      state.lastAnalysis = msg.result;
      showSummary(msg.result.series);
      showMotion(msg.result.motion, msg.result.series.period);
      showPeaks();
      drawChart();
      setStatus(`Done in ${msg.elapsedMs.toFixed(0)} ms.`);
    } else if (msg.type === 'error') {
      finishRun();
      progressBar.value = 0;
      setStatus(msg.message, true);
    }
  }

  // ---------------------------------------------------------------- results

  function sizeCanvas() {
    const width = Math.max(480, Math.round(canvas.clientWidth || canvas.parentElement.clientWidth || 900));
    const height = Math.round(Math.min(Math.max(width * 0.5, 320), 560));
    if (canvas.width !== width) canvas.width = width;
    if (canvas.height !== height) canvas.height = height;
  }

  /** Sizes a canvas to its CSS width (px), height = width × ratio within [min, max]. */
  function fitCanvas(c, ratio, min, max) {
    const width = Math.max(480, Math.round(c.clientWidth || c.parentElement.clientWidth || 900));
    const height = Math.round(Math.min(Math.max(width * ratio, min), max));
    if (c.width !== width) c.width = width;
    if (c.height !== height) c.height = height;
  }

  function drawChart() {
    if (!state.lastSeries) return;
    if ($('panel-single').hidden) return;
    $('chart-placeholder').hidden = true;
    sizeCanvas();
    try {
      wasm_bindgen.drawTimeResponse(canvas, state.lastSeries);
    } catch (e) {
      setStatus(`Cannot draw the chart: ${String((e && e.message) || e)}`, true);
    }
    drawAnalysis();
  }

  /** The phase map, Poincaré map and spectrum of the last run. */
  function drawAnalysis() {
    const a = state.lastAnalysis;
    if (!a) return;
    document.querySelectorAll('#panel-single [data-placeholder]').forEach((p) => { p.hidden = true; });
    const draws = [
      ['phase-chart', 0.47, 300, 520, (c) => wasm_bindgen.drawPhaseMap(c, a.maps, $('phase-coords').value)],
      ['poincare-chart', 0.42, 280, 460, (c) => wasm_bindgen.drawPoincareMap(c, a.maps)],
      ['spectrum-chart', 0.42, 280, 460, (c) => wasm_bindgen.drawSpectrum(c, a.spectra[$('spectrum-signal').value], null)],
    ];
    for (const [id, ratio, min, max, draw] of draws) {
      const c = $(id);
      fitCanvas(c, ratio, min, max);
      try {
        draw(c);
      } catch (e) {
        setStatus(`Cannot draw the ${id.replace('-chart', '')} chart: ${String((e && e.message) || e)}`, true);
      }
    }
  }

  const CLASS_WORDS = {
    no_impact: 'no impact',
    periodic_sticking: 'periodic, sticking (superstable)',
    periodic: 'periodic',
    chaotic: 'chaotic',
    aperiodic: 'not periodic (λ ≤ 0)',
  };

  function showMotion(m, period) {
    $('mo-class').textContent = CLASS_WORDS[m.class] || m.class;
    $('mo-period').textContent = m.period === null ? 'not periodic' : `n = ${m.period}`;
    const [f0, f1] = m.impacts_per_period_by_flank;
    $('mo-flanks').textContent = `${f0.toFixed(2)} / ${f1.toFixed(2)}`;
    $('mo-lyap').textContent = m.lyapunov_per_period === null
      ? 'superstable (−∞)'
      : `${m.lyapunov_per_period.toPrecision(3)} /period = ${m.lyapunov_per_second.toPrecision(3)} 1/s`;
    $('motion-note').textContent = `exponent of the stroboscopic map (T = ${(period * 1e3).toPrecision(4)} ms); a sticking orbit is superstable`;
  }

  function showPeaks() {
    const a = state.lastAnalysis;
    if (!a) return;
    const spec = a.spectra[$('spectrum-signal').value];
    const unit = spec.signal === 'velocity' ? 'mm/s' : 'mm';
    $('peaks-unit').textContent = unit;
    const base = spec.resolutionHz * spec.periods;
    const rows = spec.peaks.map((p, k) => {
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

  function showSummary(series) {
    const s = series.summary;
    $('sum-ipp').textContent = s.impacts_per_period.toFixed(2);
    $('sum-max').textContent = s.max_abs_intensity > 0 ? `${s.max_abs_intensity.toPrecision(4)} N·s` : 'no impacts';
    $('sum-period').textContent = s.period === null ? 'not periodic' : s.period === 1 ? 'period 1 (periodic)' : `period ${s.period}`;
    $('sum-sticks').textContent = String(series.stickCount);
    $('summary-note').textContent = `over ${series.impactCount} impacts in the recorded window`;
  }

  // ---------------------------------------------------------------- start

  async function main() {
    try {
      state.module = await compileWasm();
      wasm_bindgen.initSync({ module: state.module });
    } catch (e) {
      setStatus(`Cannot load the simulation module: ${String((e && e.message) || e)}`, true);
      return;
    }
    const select = $('preset');
    for (const name of wasm_bindgen.presetNames()) {
      const option = document.createElement('option');
      option.value = name;
      option.textContent = name === 'table1' ? 'Table 1 (paper)' : name;
      select.appendChild(option);
    }
    select.value = DEFAULT_PRESET;
    select.addEventListener('change', () => {
      if (select.value !== 'opened') loadPreset(select.value);
    });
    setUpTabs();
    startWorker();
    loadPreset(DEFAULT_PRESET);

    form.addEventListener('input', () => validate());
    form.addEventListener('submit', (event) => {
      event.preventDefault();
      run();
    });
    cancelButton.addEventListener('click', cancel);
    $('phase-coords').addEventListener('change', drawAnalysis);
    $('spectrum-signal').addEventListener('change', () => {
      showPeaks();
      drawAnalysis();
    });
    $('add-harmonic').addEventListener('click', () => {
      addHarmonicRow(null);
      validate();
    });
    let resizeTimer = 0;
    window.addEventListener('resize', () => {
      clearTimeout(resizeTimer);
      resizeTimer = setTimeout(drawChart, 150);
    });

    pageApi = {
      newWorker,
      fitCanvas,
      openScenario,
      showTab,
      onTab: (fn) => tabCallbacks.push(fn),
    };
    for (const fn of readyCallbacks.splice(0)) fn(pageApi);
    const hashTab = { '#gearbox': 'gearbox', '#bifurcation': 'bifurcation', '#map': 'map', '#optimisation': 'optimisation' }[location.hash];
    if (hashTab) showTab(hashTab);
  }

  main();
})();
