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
  const panels = new Map(); // name → { tab, element, getState, setState, run } (see shell.js)
  const charts = new Map(); // canvas id → { title, file, svg(w, h), points(frame)?, hit?, zoom? }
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

  /**
   * Shows an SI value in a field in display units (rounded to 12 digits, so 0.0003 m reads
   * 0.3 mm) and remembers the exact value: until the field is edited, the form reads back the
   * exact number (2π stays 2π, a mass derived from an inertia keeps every digit), so a preset, a
   * link or a file runs exactly what it says.
   */
  function setExact(input, si, scale) {
    input.value = fmt(si / scale);
    input.dataset.exact = String(si);
    input.dataset.shown = input.value;
  }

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
      if (h) setExact(input, h[col.key] ?? 0, 1);
      else input.value = col.key === 'order' ? String(k + 1) : '0';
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
      if (v === undefined || v === null) {
        $(f.id).value = '';
        delete $(f.id).dataset.exact;
      } else {
        setExact($(f.id), v, f.scale);
      }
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
    /** The field's SI value: the exact one it was filled with, unless the user changed it. */
    const si = (input, label, scale) => {
      const v = number(input, label);
      return input.dataset.exact !== undefined && input.value === input.dataset.shown ? Number(input.dataset.exact) : v * scale;
    };
    const doc = { pair: {}, excitation: { harmonics: [] }, run: { ...state.extrasRun } };
    for (const f of FIELDS) {
      const [group, key] = f.path.split('.');
      doc[group][key] = si($(f.id), f.label, f.scale);
    }
    [...harmonicsBody.rows].forEach((tr, k) => {
      const h = {};
      tr.querySelectorAll('input').forEach((input) => {
        const col = HARMONIC_COLUMNS.find((c) => c.key === input.dataset.key);
        h[col.key] = si(input, `Harmonic ${k + 1} ${col.label.toLowerCase()}`, 1);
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
    runButton.disabled = state.running || !state.workerReady;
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
    selectOpened($('preset'), label);
    loadScenarioText(text);
    showTab('single');
  }

  /**
   * Shows `label` as the selected entry of a preset select: a document opened from elsewhere (a
   * gearbox idler, a link, a file) rather than one of the presets. The entry goes when a preset is
   * chosen again.
   */
  function selectOpened(select, label) {
    let option = select.querySelector('option[data-opened]');
    if (!option) {
      option = document.createElement('option');
      option.dataset.opened = 'true';
      option.value = 'opened';
      select.appendChild(option);
    }
    option.textContent = label;
    select.value = 'opened';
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
    for (const id of ['chart', 'phase-chart', 'poincare-chart', 'spectrum-chart']) unpaint($(id));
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
    state.pendingJson = checked.json;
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
    runButton.disabled = !state.workerReady;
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
      if (!state.running) runButton.disabled = false;
      if (state.runWhenReady) {
        state.runWhenReady = false;
        run();
        return;
      }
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
      state.lastJson = state.pendingJson;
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

  /** Device pixels per CSS pixel for chart canvases (HiDPI screens), clamped to [1, 4]. */
  function pixelRatio() {
    const r = Number(window.devicePixelRatio) || 1;
    return Math.min(4, Math.max(1, r));
  }

  /**
   * Sizes a canvas to its CSS width (px, at least minWidth), height = width × aspect within
   * [min, max] CSS px, with a backing store of that size × the device pixel ratio, so charts are
   * crisp on HiDPI screens (the chart is laid out in CSS px and drawn at device pixels). Returns
   * the pixel ratio the chart must be drawn with.
   */
  function fitCanvas(c, aspect, min, max, minWidth = 480) {
    const width = Math.max(minWidth, Math.round(c.clientWidth || c.parentElement.clientWidth || 900));
    const height = Math.round(Math.min(Math.max(width * aspect, min), max));
    const ratio = pixelRatio();
    const w = Math.round(width * ratio);
    const h = Math.round(height * ratio);
    if (c.width !== w) c.width = w;
    if (c.height !== h) c.height = h;
    c.dataset.pixelRatio = String(ratio);
    return ratio;
  }

  /** The layout size of a canvas's chart in CSS px: its pixel size over its pixel ratio. */
  function layoutSize(c) {
    const ratio = Number(c.dataset.pixelRatio) || 1;
    return [Math.round(c.width / ratio), Math.round(c.height / ratio)];
  }

  // Plot frames of the last drawing of each canvas (what the draw functions return), for the
  // read-outs and zoom in shell.js; null until a chart is drawn.
  const drawnFrames = new WeakMap();
  const drawnCallbacks = new WeakMap();
  /** Draws a chart with fn(canvas, pixelRatio) → frames and records them. */
  function paint(c, fn) {
    const out = fn(c, Number(c.dataset.pixelRatio) || 1);
    drawnFrames.set(c, Array.isArray(out) ? out : []);
    c.dataset.drawn = 'true';
    c.dataset.frames = JSON.stringify(drawnFrames.get(c)); // for scripts and tests
    for (const cb of drawnCallbacks.get(c) || []) cb();
    return out;
  }
  function onDrawn(c, cb) {
    if (!drawnCallbacks.has(c)) drawnCallbacks.set(c, []);
    drawnCallbacks.get(c).push(cb);
    if (drawnFrames.has(c)) cb();
  }
  /** Forgets a canvas's chart (its result is gone): exports and read-outs are off until it is drawn again. */
  const clearedCallbacks = new WeakMap();
  function unpaint(c) {
    drawnFrames.delete(c);
    delete c.dataset.drawn;
    delete c.dataset.frames;
    for (const cb of clearedCallbacks.get(c) || []) cb();
  }
  function onCleared(c, cb) {
    if (!clearedCallbacks.has(c)) clearedCallbacks.set(c, []);
    clearedCallbacks.get(c).push(cb);
  }
  const frames = (c) => (drawnFrames.has(c) ? drawnFrames.get(c) : null);

  function downloadBlob(name, blob) {
    const url = URL.createObjectURL(blob);
    const a = document.createElement('a');
    a.href = url;
    a.download = name;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  }
  const download = (name, type, text) => downloadBlob(name, new Blob([text], { type }));

  function drawChart() {
    if (!state.lastSeries) return;
    if ($('panel-single').hidden) return;
    $('chart-placeholder').hidden = true;
    fitCanvas(canvas, 0.5, 320, 560);
    try {
      paint(canvas, (c, r) => wasm_bindgen.drawTimeResponse(c, state.lastSeries, r));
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
      ['phase-chart', 0.47, 300, 520, (c, r) => wasm_bindgen.drawPhaseMap(c, a.maps, $('phase-coords').value, r)],
      ['poincare-chart', 0.42, 280, 460, (c, r) => wasm_bindgen.drawPoincareMap(c, a.maps, r)],
      ['spectrum-chart', 0.42, 280, 460, (c, r) => wasm_bindgen.drawSpectrum(c, a.spectra[$('spectrum-signal').value], null, r)],
    ];
    for (const [id, ratio, min, max, draw] of draws) {
      const c = $(id);
      fitCanvas(c, ratio, min, max);
      try {
        paint(c, draw);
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

  // ---------------------------------------------------------------- sharing and exports

  /** Throws, in words, for a view setting of a panel state outside its choices ({ key: [values] }). */
  function checkView(what, view, choices) {
    for (const [key, allowed] of Object.entries(choices)) {
      if (view[key] !== undefined && !allowed.includes(view[key])) {
        throw new Error(`${what} state: view.${key} must be one of ${allowed.join(', ')} (got ${JSON.stringify(view[key])})`);
      }
    }
  }

  const VIEW_CHOICES = { phaseCoords: ['gap', 'idler'], spectrumSignal: ['displacement', 'velocity'] };

  /** Registers the single-pair panel's state and charts with the page (see shell.js). */
  function registerSinglePanel(api) {
    api.registerPanel('single', {
      tab: 'single',
      element: 'panel-single',
      getState() {
        const checked = validate();
        if (!checked) return null;
        return {
          scenario: JSON.parse(checked.json),
          view: { chartPeriods: checked.chartPeriods, phaseCoords: $('phase-coords').value, spectrumSignal: $('spectrum-signal').value },
        };
      },
      setState(st, label) {
        if (!st.scenario || typeof st.scenario !== 'object') throw new Error('single-pair state: "scenario" must be a scenario document');
        const view = st.view || {};
        checkView('single-pair', view, VIEW_CHOICES);
        const n = view.chartPeriods;
        if (n !== undefined && !(Number.isInteger(n) && n >= 1 && n <= MAX_CHART_PERIODS)) {
          throw new Error(`single-pair state: view.chartPeriods must be a whole number from 1 to ${MAX_CHART_PERIODS} (got ${JSON.stringify(n)})`);
        }
        const text = JSON.stringify(st.scenario);
        wasm_bindgen.validateScenario(text); // before anything changes: a bad document changes nothing
        openScenario(text, label || 'Shared scenario');
        if (n !== undefined) $('chart_periods').value = String(n);
        if (view.phaseCoords) $('phase-coords').value = view.phaseCoords;
        if (view.spectrumSignal) $('spectrum-signal').value = view.spectrumSignal;
        validate();
      },
      run() {
        if (state.workerReady) run();
        else state.runWhenReady = true;
      },
    });
    const series = () => state.lastSeries;
    const analysis = () => state.lastAnalysis;
    api.registerChart('chart', {
      title: 'time response chart',
      file: 'time-response',
      svg: (w, h) => wasm_bindgen.timeResponseSvg(series(), w, h),
      points: () => timeResponsePoints(series()),
    });
    api.registerChart('phase-chart', {
      title: 'phase map',
      file: 'phase-map',
      svg: (w, h) => wasm_bindgen.phaseMapSvg(analysis().maps, $('phase-coords').value, w, h),
      points: () => phasePoints(analysis(), $('phase-coords').value),
    });
    api.registerChart('poincare-chart', {
      title: 'Poincaré map',
      file: 'poincare-map',
      svg: (w, h) => wasm_bindgen.poincareMapSvg(analysis().maps, w, h),
      twoPlots: true,
      points: (k) => poincarePoints(analysis(), k),
    });
    api.registerChart('spectrum-chart', {
      title: 'spectrum',
      file: 'spectrum',
      svg: (w, h) => wasm_bindgen.spectrumSvg(analysis().spectra[$('spectrum-signal').value], null, w, h),
      points: () => spectrumPoints(analysis().spectra[$('spectrum-signal').value]),
    });

    const exportResult = (id, name, type, build) => {
      $(id).addEventListener('click', () => {
        if (!state.lastSeries) {
          setStatus('Cannot export: run first', true);
          return;
        }
        api.download(name, type, build());
      });
    };
    exportResult('single-impacts-csv', 'impacts.csv', 'text/csv', () => impactsCsv(state.lastSeries));
    exportResult('single-series-csv', 'time-series.csv', 'text/csv', () => seriesCsv(state.lastSeries));
    exportResult('single-spectrum-csv', 'spectrum.csv', 'text/csv', () => spectrumCsv(state.lastAnalysis.spectra[$('spectrum-signal').value], state.lastSeries.period));
    exportResult('single-json', 'single-pair-result.json', 'application/json', resultJson);
  }

  /** Impacts of the periods drawn, one row each, SI converted to ms / mm. */
  function impactsCsv(s) {
    const lines = ['time t (ms),flank (0 = lower y / 1 = upper y + j),idler displacement x (mm),impact intensity I (N·s)'];
    for (let i = 0; i < s.impactT.length; i++) {
      lines.push([fmt(s.impactT[i] * 1e3), s.impactFlank[i], fmt(s.impactX[i] * 1e3), fmt(s.impactIntensity[i])].join(','));
    }
    return `${lines.join('\n')}\n`;
  }

  /** The sampled time response of the periods drawn. */
  function seriesCsv(s) {
    const lines = ['time t (ms),idler displacement x (mm),driver flank y (mm),driver flank y + j (mm)'];
    for (let i = 0; i < s.t.length; i++) {
      lines.push([fmt(s.t[i] * 1e3), fmt(s.x[i] * 1e3), fmt(s.y[i] * 1e3), fmt(s.yPlusBacklash[i] * 1e3)].join(','));
    }
    return `${lines.join('\n')}\n`;
  }

  /** One spectrum: every line with its order of the base frequency 1/T. */
  function spectrumCsv(spec, period) {
    const unit = spec.signal === 'velocity' ? 'mm/s' : 'mm';
    const lines = [`frequency f (Hz),order (× 1/T),amplitude of ${spec.signal} (${unit})`];
    for (let i = 0; i < spec.frequencyHz.length; i++) {
      lines.push([fmt(spec.frequencyHz[i]), fmt(spec.frequencyHz[i] * period), fmt(spec.amplitude[i] * 1e3)].join(','));
    }
    return `${lines.join('\n')}\n`;
  }

  /** The whole last result in SI, with the units named. */
  function resultJson() {
    const s = state.lastSeries;
    const a = state.lastAnalysis;
    const arr = (v) => Array.from(v);
    const spectrum = (sp) => ({
      signal: sp.signal, unit: sp.signal === 'velocity' ? 'm/s' : 'm', periods: sp.periods, samplesPerPeriod: sp.samplesPerPeriod,
      resolutionHz: sp.resolutionHz, normalisation: sp.normalisation, peaks: sp.peaks, frequencyHz: arr(sp.frequencyHz), amplitude: arr(sp.amplitude),
    });
    const out = {
      rattlelab: 'single-pair-result',
      scenario: JSON.parse(state.lastJson),
      units: { t: 's', x: 'm', y: 'm', intensity: 'N·s', frequency: 'Hz', lyapunov_per_period: '1/period', lyapunov_per_second: '1/s' },
      summary: s.summary,
      motion: a.motion,
      stickCount: s.stickCount,
      impactCount: s.impactCount,
      impactsDrawn: { t: arr(s.impactT), flank: arr(s.impactFlank), x: arr(s.impactX), intensity: arr(s.impactIntensity) },
      series: { t: arr(s.t), x: arr(s.x), y: arr(s.y), yPlusBacklash: arr(s.yPlusBacklash) },
      spectra: { displacement: spectrum(a.spectra.displacement), velocity: spectrum(a.spectra.velocity) },
    };
    return `${JSON.stringify(out, null, 1)}\n`;
  }

  // Points for the read-outs, in the units of each chart's frame (see docs/web.md).
  function timeResponsePoints(s) {
    if (!s) return [];
    const pts = [];
    for (let i = 0; i < s.impactT.length; i++) {
      pts.push({ x: s.impactT[i] * 1e3, y: s.impactX[i] * 1e3, text: `impact on flank ${s.impactFlank[i]}, I = ${s.impactIntensity[i].toPrecision(3)} N·s` });
    }
    const stride = Math.max(1, Math.floor(s.t.length / 600));
    for (let i = 0; i < s.t.length; i += stride) pts.push({ x: s.t[i] * 1e3, y: s.x[i] * 1e3, text: 'idler' });
    return pts;
  }

  function phasePoints(a, coords) {
    if (!a) return [];
    const m = a.maps;
    const [px, pv, sx, sv] = coords === 'idler' ? [m.phaseX, m.phaseXDot, m.poincareX, m.poincareXDot] : [m.phaseZ, m.phaseZDot, m.poincareZ, m.poincareZDot];
    const pts = [];
    for (let i = 0; i < sx.length; i++) pts.push({ x: sx[i] * 1e3, y: sv[i] * 1e3, text: `state at t = ${i}T` });
    const stride = Math.max(1, Math.floor(px.length / 800));
    for (let i = 0; i < px.length; i += stride) pts.push({ x: px[i] * 1e3, y: pv[i] * 1e3, text: 'trajectory' });
    return pts;
  }

  function poincarePoints(a, k) {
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

  function spectrumPoints(spec) {
    if (!spec) return [];
    const pts = [];
    for (let i = 0; i < spec.frequencyHz.length; i++) pts.push({ x: spec.frequencyHz[i], y: spec.amplitude[i] * 1e3, text: 'line' });
    return pts;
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
      layoutSize,
      paint,
      unpaint,
      frames,
      onDrawn,
      onCleared,
      download,
      downloadBlob,
      openScenario,
      selectOpened,
      checkView,
      showTab,
      onTab: (fn) => tabCallbacks.push(fn),
      registerPanel: (name, spec) => panels.set(name, spec),
      registerChart: (canvasId, spec) => charts.set(canvasId, spec),
      panels: () => panels,
      charts: () => charts,
    };
    registerSinglePanel(pageApi);
    for (const fn of readyCallbacks.splice(0)) fn(pageApi);
    const hashTab = { '#gearbox': 'gearbox', '#bifurcation': 'bifurcation', '#map': 'map', '#optimisation': 'optimisation' }[location.hash];
    if (hashTab) showTab(hashTab);
  }

  main();
})();
