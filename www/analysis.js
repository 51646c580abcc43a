// rattlelab page: the Bifurcation and Regime map tabs.
//
// Data flow: a sweep preset (sweepPreset, JSON in SI) or the form (display units: mm, ms, kg, N,
// rad/s) → a sweep document in SI → validateSweep on every keystroke (a message names its field;
// Run is refused while anything is invalid) → Run spreads the work over a pool of Web Workers,
// navigator.hardwareConcurrency of them: a cold sweep hands out small chunks of value indices
// (sweepPoints) to whichever worker is free; a continuation sweep runs one worker per direction
// (sweepContinuation, which reports each point as it is computed). Points are kept by index and
// drawn progressively with drawBifurcation (about 4 times a second); Cancel terminates every
// worker of the pool. The regime map works the same way with validateMap / mapCells and
// drawRegimeMap. Exports: the points as CSV (units in the header) and JSON; the map as CSV.
'use strict';

(() => {
  const $ = (id) => document.getElementById(id);
  const errorText = (e) => String((e && e.message) || e);
  const fmt = (v) => String(+Number(v).toPrecision(10));
  const REDRAW_MS = 250;
  const POOL_SIZE = Math.max(1, Math.min(16, navigator.hardwareConcurrency || 2));

  // The sweepable parameters: name in documents, scenario path, words, display unit, SI → display.
  function parameterList(harmonics) {
    const list = [
      { name: 'backlash', path: 'pair.backlash', label: 'Backlash j', unit: 'mm', si: 'm', scale: 1e3 },
      { name: 'mass', path: 'pair.mass', label: 'Idler mass m', unit: 'kg', si: 'kg', scale: 1 },
      { name: 'drag_force', path: 'pair.drag_force', label: 'Drag force F', unit: 'N', si: 'N', scale: 1 },
      { name: 'restitution', path: 'pair.restitution', label: 'Restitution r', unit: '–', si: '', scale: 1 },
      { name: 'driver_radius', path: 'pair.driver_radius', label: 'Driver radius R_d', unit: 'mm', si: 'm', scale: 1e3 },
      { name: 'period', path: 'excitation.period', label: 'Base period T', unit: 'ms', si: 's', scale: 1e3 },
    ];
    for (let k = 0; k < harmonics; k++) {
      list.push({ name: `harmonics[${k}].amplitude`, path: `excitation.harmonics[${k}].amplitude`, label: `Harmonic ${k + 1} amplitude H`, unit: 'rad/s', si: 'rad/s', scale: 1 });
      list.push({ name: `harmonics[${k}].phase`, path: `excitation.harmonics[${k}].phase`, label: `Harmonic ${k + 1} phase`, unit: 'rad', si: 'rad', scale: 1 });
    }
    return list;
  }
  const canonical = (name) => {
    const n = name.replace(/^pair\./, '').replace(/^excitation\./, '');
    return n === 'amplitude' ? 'harmonics[0].amplitude' : n === 'phase' ? 'harmonics[0].phase' : n;
  };
  function baseValue(doc, p) {
    const m = /^harmonics\[(\d+)\]\.(amplitude|phase)$/.exec(p.name);
    if (m) return doc.excitation.harmonics[Number(m[1])][m[2]];
    if (p.name === 'period') return doc.excitation.period;
    return doc.pair[p.name];
  }
  /** A default range around the base value, in SI. */
  function defaultRange(doc, p) {
    if (p.name === 'restitution') return [0.3, 0.9];
    if (p.name.endsWith('.phase')) return [0, 2 * Math.PI];
    const v = Number(baseValue(doc, p));
    if (!Number.isFinite(v) || v === 0) return p.name === 'drag_force' ? [0.05, 1] : [1, 10];
    return [0.5 * v, 1.5 * v];
  }

  function fillParameterSelect(select, params, value) {
    select.replaceChildren(...params.map((p) => {
      const o = document.createElement('option');
      o.value = p.name;
      o.textContent = `${p.label} (${p.unit})`;
      return o;
    }));
    select.value = value;
  }

  /** A core message (`pair.backlash must be greater than 0 m (got -1e-4)`) in words and display units. */
  function humanMessage(message, p, label) {
    let rest = message.replace(/^[A-Za-z_][\w.[\]]*:?\s*/, '').replace(/\s*\(got [^)]*\)\s*$/, '');
    if (p && p.si && p.scale !== 1) {
      rest = rest.replace(new RegExp(`(-?\\d+(?:\\.\\d+)?(?:e[+-]?\\d+)?)\\s*${p.si.replace('/', '\\/')}\\b`, 'g'),
        (_, num) => `${fmt(Number(num) * p.scale)} ${p.unit}`);
    }
    return `${label} ${rest}`.trim();
  }
  const pathOf = (message) => {
    const m = /^([A-Za-z_]\w*(?:\.[A-Za-z_]\w*|\[\d+\])*)/.exec(message);
    return m ? m[1] : '';
  };

  /** A copy of a sweep or map document with its scenario inline (a preset name is looked up). */
  function withScenario(input, what) {
    if (!input || typeof input !== 'object') throw new Error(`${what}: the document must be an object`);
    const doc = { ...input };
    if (typeof doc.scenario === 'string') doc.scenario = JSON.parse(wasm_bindgen.preset(doc.scenario));
    if (!doc.scenario || !doc.scenario.excitation) throw new Error(`${what}: "scenario" must be a scenario document or a preset name`);
    return doc;
  }

  const csvCell = (v) => (v === null || v === undefined ? '' : String(v));

  /**
   * A pool of simulation workers for one tab. `run(jobs, onMessage)` hands the jobs (messages
   * without id) to free workers, one at a time per worker, and calls onMessage(msg, next) for each
   * reply; a reply of type `points`, `cells` or `branch-done` frees its worker. Resolves when all
   * are done; rejects on an error reply. `cancel()` terminates every worker.
   */
  function makePool(api) {
    let workers = [];
    let jobId = 0;
    let current = null;
    const ensure = (n) => {
      while (workers.length < n) {
        const w = api.newWorker((event) => current && current.onWorker(w, event.data));
        w.onerror = (event) => {
          event.preventDefault();
          if (current) current.fail(`a worker failed: ${event.message || 'unknown error'}`);
        };
        workers.push(w);
      }
    };
    return {
      get size() { return workers.length; },
      run(jobs, size, onMessage) {
        const id = ++jobId;
        ensure(size);
        return new Promise((resolve, reject) => {
          let nextJob = 0;
          let open = 0;
          const give = (w) => {
            if (nextJob >= jobs.length) return false;
            w.postMessage({ ...jobs[nextJob++], id });
            open++;
            return true;
          };
          current = {
            onWorker(w, msg) {
              if (msg.type === 'ready' || msg.id !== id) return;
              if (msg.type === 'error') {
                this.fail(msg.message);
                return;
              }
              onMessage(msg);
              if (msg.type === 'points' || msg.type === 'cells' || msg.type === 'branch-done') {
                open--;
                if (!give(w) && open === 0) {
                  current = null;
                  resolve();
                }
              }
            },
            fail(message) {
              current = null;
              reject(new Error(message));
            },
          };
          workers.slice(0, size).forEach(give);
          if (open === 0) {
            current = null;
            resolve();
          }
        });
      },
      cancel() {
        const c = current;
        current = null;
        for (const w of workers) w.terminate();
        workers = [];
        if (c) c.fail('cancelled');
      },
    };
  }

  // ================================================================ Bifurcation tab

  function bifurcationTab(api) {
    const form = $('bif-form');
    const canvas = $('bif-chart');
    const pool = makePool(api);
    const st = {
      token: 0, // the current run's number
      doc: null, // the preset document (its scenario is the base)
      params: [],
      json: null,
      view: null, // validateSweep of the last run's document
      points: { forward: new Map(), backward: new Map() },
      running: false,
      cancelled: false,
      drawTimer: 0,
      started: 0,
    };
    const param = () => st.params.find((p) => p.name === $('bif-parameter').value);

    function setStatus(text, isError) {
      $('bif-status').textContent = text;
      $('bif-status').classList.toggle('error', Boolean(isError));
    }

    function loadPreset(name) {
      loadDocument(JSON.parse(wasm_bindgen.sweepPreset(name)));
    }

    function units() {
      const p = param();
      form.querySelectorAll('[data-unit="bif"]').forEach((el) => { el.textContent = p.unit; });
    }

    function onParameter() {
      const p = param();
      const [a, b] = defaultRange(st.doc.scenario, p);
      $('bif-from').value = fmt(a * p.scale);
      $('bif-to').value = fmt(b * p.scale);
      units();
      validate();
    }

    /** The sweep document (SI) the form describes, or null with the problems shown. */
    function validate() {
      for (const id of ['bif-range-error', 'bif-run-error', 'bif-error']) $(id).textContent = '';
      form.querySelectorAll('[aria-invalid]').forEach((el) => el.removeAttribute('aria-invalid'));
      const p = param();
      const problems = [];
      const num = (id, label) => {
        const t = $(id).value.trim();
        if (t === '' || !Number.isFinite(Number(t))) {
          problems.push([id, `${label}: enter a number`]);
          return 0;
        }
        return Number(t);
      };
      const doc = {
        scenario: st.doc.scenario,
        parameter: p.name,
        from: num('bif-from', 'From') / p.scale,
        to: num('bif-to', 'To') / p.scale,
        steps: num('bif-steps', 'Values'),
        start: $('bif-start').value,
        direction: $('bif-direction').value,
        run: { ...(st.doc.run || {}), transient_periods: num('bif-transient', 'Transient periods'), record_periods: num('bif-record', 'Recorded periods') },
      };
      if (st.doc.notes) doc.notes = st.doc.notes;
      let json = null;
      if (problems.length === 0) {
        const text = JSON.stringify(doc);
        try {
          const view = wasm_bindgen.validateSweep(text);
          json = text;
          const per = doc.run.transient_periods + doc.run.record_periods;
          const dirs = doc.start === 'continuation' && doc.direction === 'both' ? 2 : 1;
          const workers = doc.start === 'cold' ? Math.min(POOL_SIZE, view.values.length) : dirs;
          $('bif-plan').textContent = `${view.values.length * dirs} simulations of ${per} periods (${doc.run.transient_periods} transient + ${doc.run.record_periods} recorded) on ${workers} worker${workers > 1 ? 's' : ''}` +
            (doc.start === 'cold' && doc.direction !== 'forward' ? '; cold starts do not depend on the direction, so each value runs once' : '') + '.';
        } catch (e) {
          const message = errorText(e);
          const path = pathOf(message);
          if (path === 'steps') problems.push(['bif-steps', humanMessage(message, null, 'Values')]);
          else if (path === 'from' || path === 'to') problems.push([`bif-${path}`, humanMessage(message, p, path === 'from' ? 'From' : 'To')]);
          else if (path === p.path) problems.push(['bif-from', humanMessage(message, p, `${p.label} (from or to)`)]);
          else if (path === 'run.transient_periods') problems.push(['bif-transient', humanMessage(message, null, 'Transient periods')]);
          else if (path === 'run.record_periods') problems.push(['bif-record', humanMessage(message, null, 'Recorded periods')]);
          else $('bif-error').textContent = message;
        }
      }
      for (const [id, text] of problems) {
        const box = id === 'bif-transient' || id === 'bif-record' ? $('bif-run-error') : $('bif-range-error');
        box.textContent = box.textContent ? `${box.textContent} ${text}.` : `${text}.`;
        $(id).setAttribute('aria-invalid', 'true');
      }
      st.json = json;
      $('bif-run').disabled = st.running;
      if (!st.running) setStatus(json ? 'Ready.' : 'Fix the marked field to run.', !json);
      return json;
    }

    function chartData() {
      const view = st.view;
      const branches = ['forward', 'backward']
        .filter((d) => st.points[d].size > 0)
        // In index order, so the picture does not depend on which worker finished first.
        .map((d) => ({ direction: d, points: [...st.points[d].values()].sort((p, q) => p.index - q.index) }));
      return { parameter: view.parameter, from: view.from, to: view.to, branches };
    }

    function draw() {
      st.drawTimer = 0;
      if (!st.view || $('panel-bif').hidden) return;
      $('bif-placeholder').hidden = true;
      api.fitCanvas(canvas, 0.46, 340, 640);
      try {
        api.paint(canvas, (c, r) => wasm_bindgen.drawBifurcation(c, chartData(), $('bif-quantity').value, $('bif-colouring').value, r));
      } catch (e) {
        setStatus(`Cannot draw the diagram: ${errorText(e)}`, true);
      }
    }
    const scheduleDraw = () => {
      if (!st.drawTimer) st.drawTimer = setTimeout(draw, REDRAW_MS);
    };

    function count() {
      return st.points.forward.size + st.points.backward.size;
    }

    async function run() {
      const json = validate();
      if (!json || st.running) return;
      const token = ++st.token; // a run superseded by a new state ends silently
      const doc = JSON.parse(json);
      st.view = wasm_bindgen.validateSweep(json);
      st.points = { forward: new Map(), backward: new Map() };
      st.running = true;
      st.cancelled = false;
      $('bif-run').disabled = true;
      $('bif-cancel').disabled = false;
      $('bif-csv').disabled = true;
      $('bif-json').disabled = true;
      $('bif-progress').value = 0;
      const n = st.view.values.length;
      st.started = performance.now();
      let total;
      let workers;
      let jobs;
      if (doc.start === 'cold') {
        // One branch: cold starts give the same point whichever way the sweep goes.
        const dir = doc.direction === 'backward' ? 'backward' : 'forward';
        workers = Math.min(POOL_SIZE, n);
        const chunk = Math.max(1, Math.min(8, Math.floor(n / (workers * 12))));
        jobs = [];
        const order = [...Array(Math.ceil(n / chunk)).keys()].map((k) => k * chunk);
        if (dir === 'backward') order.reverse();
        for (const start of order) jobs.push({ type: 'sweep-points', json, start, count: Math.min(chunk, n - start), dir });
        total = n;
        st.coldDir = dir;
      } else {
        const dirs = doc.direction === 'both' ? ['forward', 'backward'] : [doc.direction];
        jobs = dirs.map((d) => ({ type: 'sweep-continuation', json: JSON.stringify({ ...doc, direction: d }) }));
        workers = dirs.length;
        total = n * dirs.length;
      }
      setStatus(`Running… 0 of ${total} values on ${workers} worker${workers > 1 ? 's' : ''}`);
      const progress = () => {
        const done = count();
        $('bif-progress').value = done / total;
        setStatus(`Running… ${done} of ${total} values on ${workers} worker${workers > 1 ? 's' : ''}`);
        scheduleDraw();
      };
      try {
        await pool.run(jobs, workers, (msg) => {
          if (token !== st.token) return;
          if (msg.type === 'points') {
            for (const p of msg.points) st.points[st.coldDir].set(p.index, p);
            progress();
          } else if (msg.type === 'point') {
            st.points[msg.direction].set(msg.point.index, msg.point);
            progress();
          }
        });
        if (token !== st.token) return;
        const s = ((performance.now() - st.started) / 1000).toFixed(1);
        $('bif-progress').value = 1;
        finish();
        draw();
        setStatus(`Done in ${s} s: ${total} values on ${workers} worker${workers > 1 ? 's' : ''}.`);
        summary();
      } catch (e) {
        if (token !== st.token) return;
        finish();
        draw();
        if (st.cancelled) {
          setStatus(`Cancelled after ${count()} of ${total} values; the computed points stay drawn and can be exported.`);
        } else {
          setStatus(errorText(e), true);
        }
        summary();
      }
    }

    function summary() {
      const classes = {};
      for (const d of ['forward', 'backward']) for (const p of st.points[d].values()) classes[p.motion.class] = (classes[p.motion.class] || 0) + 1;
      const words = { periodic: 'periodic', periodic_sticking: 'periodic and sticking', chaotic: 'chaotic', aperiodic: 'not periodic (λ ≤ 0)', no_impact: 'no impact' };
      $('bif-summary').textContent = Object.keys(classes).length
        ? `Motion per value: ${Object.entries(classes).map(([k, v]) => `${v} ${words[k] || k}`).join(', ')}. Each dot is one recorded impact.`
        : '';
    }

    function finish() {
      st.running = false;
      $('bif-cancel').disabled = true;
      $('bif-run').disabled = false;
      $('bif-csv').disabled = count() === 0;
      $('bif-json').disabled = count() === 0;
    }

    function cancel() {
      if (!st.running) return;
      st.cancelled = true;
      pool.cancel();
    }

    function sorted(d) {
      const pts = [...st.points[d].values()].sort((a, b) => a.index - b.index);
      return d === 'backward' ? pts.reverse() : pts;
    }

    function exportCsv() {
      const v = st.view;
      const head = [
        'direction', 'index', `${v.display.label} (${v.display.unit})`, 'impact', 'flank (0/1)',
        'impact intensity I (N·s)', 'displacement at impact X (mm)', 'motion class', 'period n',
        'impacts per period', 'largest Lyapunov exponent (1/period)', 'largest Lyapunov exponent (1/s)',
        'largest |I| (N·s)',
      ];
      const lines = [head.join(',')];
      for (const d of ['forward', 'backward']) {
        for (const p of sorted(d)) {
          const m = p.motion;
          const tail = [m.class, m.period, m.impacts_per_period, m.lyapunov_per_period === null ? '-inf' : m.lyapunov_per_period,
            m.lyapunov_per_second === null ? '-inf' : m.lyapunov_per_second, m.max_abs_intensity];
          const value = fmt(p.value * v.display.scale);
          if (p.intensity.length === 0) lines.push([d, p.index, value, '', '', '', '', ...tail].map(csvCell).join(','));
          p.intensity.forEach((i, k) => {
            lines.push([d, p.index, value, k + 1, p.flank[k], i, p.x[k] * 1e3, ...tail].map(csvCell).join(','));
          });
        }
      }
      api.download(`bifurcation-${v.parameter.replace(/[^\w]+/g, '_')}.csv`, 'text/csv', `${lines.join('\n')}\n`);
    }

    function exportJson() {
      const v = st.view;
      const out = {
        parameter: v.parameter,
        unit: v.unit,
        display: v.display,
        start: v.start,
        direction: v.direction,
        notes: v.notes,
        base: v.base,
        units: { value: v.unit, intensity: 'N·s', x: 'm', lyapunov_per_period: '1/period', lyapunov_per_second: '1/s' },
        branches: ['forward', 'backward'].filter((d) => st.points[d].size).map((d) => ({ direction: d, points: sorted(d) })),
      };
      api.download(`bifurcation-${v.parameter.replace(/[^\w]+/g, '_')}.json`, 'application/json', JSON.stringify(out, null, 1));
    }

    /** Fills the form from a sweep document (SI; its scenario inline or a preset name). */
    function loadDocument(input) {
      const doc = withScenario(input, 'sweep');
      wasm_bindgen.validateSweep(JSON.stringify(doc));
      st.doc = doc;
      $('bif-notes').textContent = doc.notes || '';
      st.params = parameterList(doc.scenario.excitation.harmonics.length);
      fillParameterSelect($('bif-parameter'), st.params, canonical(doc.parameter));
      const p = param();
      $('bif-from').value = fmt(doc.from * p.scale);
      $('bif-to').value = fmt(doc.to * p.scale);
      $('bif-steps').value = String(doc.steps);
      const run = { ...(doc.scenario.run || {}), ...(doc.run || {}) };
      $('bif-transient').value = String(run.transient_periods ?? 200);
      $('bif-record').value = String(run.record_periods ?? 100);
      $('bif-start').value = doc.start || 'cold';
      $('bif-direction').value = doc.direction || 'forward';
      units();
      validate();
    }

    const VIEW = { quantity: ['intensity', 'displacement'], colouring: ['branch', 'motion'] };
    api.registerPanel('bifurcation', {
      tab: 'bifurcation',
      element: 'panel-bif',
      getState() {
        const json = validate();
        return json ? { sweep: JSON.parse(json), view: { quantity: $('bif-quantity').value, colouring: $('bif-colouring').value } } : null;
      },
      setState(s, label) {
        if (!s.sweep || typeof s.sweep !== 'object') throw new Error('bifurcation state: "sweep" must be a sweep document');
        const view = s.view || {};
        api.checkView('bifurcation', view, VIEW);
        const doc = withScenario(s.sweep, 'sweep');
        wasm_bindgen.validateSweep(JSON.stringify(doc)); // before anything changes: a bad document changes nothing
        if (st.running) {
          st.token++;
          st.cancelled = true;
          pool.cancel();
          finish();
        }
        loadDocument(doc);
        api.selectOpened($('bif-preset'), label || 'Shared sweep');
        if (view.quantity) $('bif-quantity').value = view.quantity;
        if (view.colouring) $('bif-colouring').value = view.colouring;
      },
      run: () => form.requestSubmit(),
    });
    api.registerChart('bif-chart', {
      title: 'bifurcation diagram',
      file: 'bifurcation',
      svg: (w, h) => wasm_bindgen.bifurcationSvg(chartData(), $('bif-quantity').value, $('bif-colouring').value, w, h),
      points() {
        const v = st.view;
        if (!v) return [];
        const disp = $('bif-quantity').value === 'displacement';
        const pts = [];
        for (const d of ['forward', 'backward']) {
          for (const p of st.points[d].values()) {
            const x = p.value * v.display.scale;
            const words = `${d}, ${p.motion.class.replace(/_/g, ' ')}${p.motion.period ? `, period ${p.motion.period}` : ''}`;
            p.intensity.forEach((i, k) => pts.push({ x, y: disp ? p.x[k] * 1e3 : i, text: `${words}, impact ${k + 1} on flank ${p.flank[k]}` }));
          }
        }
        return pts;
      },
      /** Recomputes [lo, hi] (display units, clamped to the last run's range); returns what it did, in words. */
      zoom(lo, hi) {
        const v = st.view;
        if (st.running) return 'A sweep is running: zoom once it is done (or cancel it).';
        if (!v) return 'Run a sweep first.';
        const [a, b] = [v.from, v.to].map((x) => x * v.display.scale).sort((x, y) => x - y);
        const from = Math.max(lo, a);
        const to = Math.min(hi, b);
        if (!(to > from)) return 'That range is outside the swept values.';
        $('bif-from').value = fmt(from);
        $('bif-to').value = fmt(to);
        if (!validate()) return 'That range cannot be swept: see the message under the form.';
        form.requestSubmit();
        return `Zoom: ${v.display.label} from ${fmt(from)} to ${fmt(to)} ${v.display.unit}, recomputing with ${$('bif-steps').value} values.`;
      },
    });

    const select = $('bif-preset');
    for (const name of wasm_bindgen.sweepPresetNames()) {
      const o = document.createElement('option');
      o.value = name;
      o.textContent = { 'sweep-backlash': 'Backlash j (paper Figs. 4–5)', 'sweep-mass': 'Idler mass m (Figs. 8–9)', 'sweep-amplitude': 'Amplitude H (Figs. 12–13)' }[name] || name;
      select.appendChild(o);
    }
    select.addEventListener('change', () => {
      if (select.value === 'opened') return;
      select.querySelector('option[data-opened]')?.remove();
      loadPreset(select.value);
    });
    $('bif-parameter').addEventListener('change', onParameter);
    form.addEventListener('input', (event) => { if (event.target.id !== 'bif-parameter' && event.target.id !== 'bif-preset') validate(); });
    form.addEventListener('submit', (event) => {
      event.preventDefault();
      run();
    });
    $('bif-cancel').addEventListener('click', cancel);
    $('bif-quantity').addEventListener('change', draw);
    $('bif-colouring').addEventListener('change', draw);
    $('bif-csv').addEventListener('click', exportCsv);
    $('bif-json').addEventListener('click', exportJson);
    api.onTab((name) => { if (name === 'bifurcation') draw(); });
    window.addEventListener('resize', scheduleDraw);
    loadPreset(select.value);

    // For scripts (tests/e2e/bench-bifurcation.mjs): runs a sweep document through the same
    // pool and drawing, resolving with the wall time in ms.
    window.rattlelabBifurcation = {
      async runDocument(text) {
        loadDocument(JSON.parse(text));
        const t0 = performance.now();
        await run();
        return { ms: performance.now() - t0, status: $('bif-status').textContent, workers: POOL_SIZE };
      },
    };
  }

  // ================================================================ Regime map tab

  function mapTab(api) {
    const form = $('map-form');
    const canvas = $('map-chart');
    const pool = makePool(api);
    const st = { token: 0, base: null, baseRun: null, params: [], json: null, view: null, cells: [], running: false, cancelled: false, drawTimer: 0 };
    const axisParam = (a) => st.params.find((p) => p.name === $(`map-${a}-parameter`).value);

    function setStatus(text, isError) {
      $('map-status').textContent = text;
      $('map-status').classList.toggle('error', Boolean(isError));
    }

    function bases() {
      const list = wasm_bindgen.sweepPresetNames().map((n) => ({ value: `sweep:${n}`, label: `${n.replace('sweep-', 'scenario of the ')} sweep`, doc: () => {
        const d = JSON.parse(wasm_bindgen.sweepPreset(n));
        return typeof d.scenario === 'string' ? JSON.parse(wasm_bindgen.preset(d.scenario)) : d.scenario;
      } }));
      for (const n of wasm_bindgen.presetNames()) list.push({ value: `preset:${n}`, label: n === 'table1' ? 'Table 1 (paper)' : n, doc: () => JSON.parse(wasm_bindgen.preset(n)) });
      return list;
    }
    const baseList = bases();

    function loadBase(value, keepAxes) {
      st.base = baseList.find((b) => b.value === value).doc();
      st.baseRun = null;
      st.params = parameterList(st.base.excitation.harmonics.length);
      const xv = keepAxes ? $('map-x-parameter').value : 'drag_force';
      const yv = keepAxes ? $('map-y-parameter').value : 'harmonics[0].amplitude';
      fillParameterSelect($('map-x-parameter'), st.params, st.params.some((p) => p.name === xv) ? xv : 'drag_force');
      fillParameterSelect($('map-y-parameter'), st.params, st.params.some((p) => p.name === yv) ? yv : 'harmonics[0].amplitude');
      if (!keepAxes) {
        setAxis('x', [0.05, 1.0], 12);
        setAxis('y', [1, 10], 10);
        $('map-transient').value = '100';
        $('map-record').value = '50';
      }
      validate();
    }

    function setAxis(a, range, steps) {
      const p = axisParam(a);
      const [lo, hi] = range || defaultRange(st.base, p);
      $(`map-${a}-from`).value = fmt(lo * p.scale);
      $(`map-${a}-to`).value = fmt(hi * p.scale);
      if (steps) $(`map-${a}-steps`).value = String(steps);
      form.querySelectorAll(`[data-unit="map-${a}"]`).forEach((el) => { el.textContent = p.unit; });
    }

    function validate() {
      $('map-error').textContent = '';
      form.querySelectorAll('[aria-invalid]').forEach((el) => el.removeAttribute('aria-invalid'));
      for (const a of ['x', 'y']) form.querySelectorAll(`[data-unit="map-${a}"]`).forEach((el) => { el.textContent = axisParam(a).unit; });
      const problems = [];
      const num = (id, label) => {
        const t = $(id).value.trim();
        if (t === '' || !Number.isFinite(Number(t))) {
          problems.push([id, `${label}: enter a number`]);
          return 0;
        }
        return Number(t);
      };
      const axis = (a) => {
        const p = axisParam(a);
        const A = a.toUpperCase();
        return { parameter: p.name, from: num(`map-${a}-from`, `${A} from`) / p.scale, to: num(`map-${a}-to`, `${A} to`) / p.scale, steps: num(`map-${a}-steps`, `${A} values`) };
      };
      const doc = {
        scenario: st.base,
        x: axis('x'),
        y: axis('y'),
        run: { ...(st.baseRun || {}), transient_periods: num('map-transient', 'Transient periods'), record_periods: num('map-record', 'Recorded periods') },
      };
      let json = null;
      if (problems.length === 0) {
        const text = JSON.stringify(doc);
        try {
          const view = wasm_bindgen.validateMap(text);
          json = text;
          $('map-plan').textContent = `${view.cells} cells (${view.x.values.length} × ${view.y.values.length}) of ${doc.run.transient_periods + doc.run.record_periods} periods each, on ${Math.min(POOL_SIZE, view.cells)} workers.`;
        } catch (e) {
          const message = errorText(e);
          const path = pathOf(message);
          const m = /^([xy])\.(from|to|steps|parameter)$/.exec(path);
          if (m) problems.push([`map-${m[1]}-${m[2]}`, humanMessage(message, axisParam(m[1]), `${m[1].toUpperCase()} ${m[2] === 'steps' ? 'values' : m[2]}`)]);
          else {
            const a = ['x', 'y'].find((k) => axisParam(k).path === path);
            if (a) problems.push([`map-${a}-from`, humanMessage(message, axisParam(a), axisParam(a).label)]);
            else $('map-error').textContent = message;
          }
        }
      }
      for (const [id, text] of problems) {
        $(id).setAttribute('aria-invalid', 'true');
        $('map-error').textContent += `${text}. `;
      }
      st.json = json;
      $('map-run').disabled = st.running;
      if (!st.running) setStatus(json ? 'Ready.' : 'Fix the marked field to run.', !json);
      return json;
    }

    function draw() {
      st.drawTimer = 0;
      if (!st.view || $('panel-map').hidden) return;
      $('map-placeholder').hidden = true;
      api.fitCanvas(canvas, 0.5, 360, 680);
      try {
        api.paint(canvas, (c, r) => wasm_bindgen.drawRegimeMap(c, mapData(), $('map-metric').value, r));
      } catch (e) {
        setStatus(`Cannot draw the map: ${errorText(e)}`, true);
      }
    }
    const scheduleDraw = () => {
      if (!st.drawTimer) st.drawTimer = setTimeout(draw, REDRAW_MS);
    };

    async function run() {
      const json = validate();
      if (!json || st.running) return;
      const token = ++st.token; // a run superseded by a new state ends silently
      st.view = wasm_bindgen.validateMap(json);
      st.runJson = json;
      const n = st.view.cells;
      st.cells = new Array(n).fill(null);
      st.running = true;
      st.cancelled = false;
      $('map-run').disabled = true;
      $('map-cancel').disabled = false;
      $('map-csv').disabled = true;
      $('map-json').disabled = true;
      $('map-progress').value = 0;
      const workers = Math.min(POOL_SIZE, n);
      const chunk = Math.max(1, Math.min(8, Math.floor(n / (workers * 12))));
      const jobs = [];
      for (let start = 0; start < n; start += chunk) jobs.push({ type: 'map-cells', json, start, count: Math.min(chunk, n - start) });
      const t0 = performance.now();
      let done = 0;
      setStatus(`Running… 0 of ${n} cells on ${workers} workers`);
      try {
        await pool.run(jobs, workers, (msg) => {
          if (token !== st.token || msg.type !== 'cells') return;
          for (const c of msg.cells) st.cells[c.index] = c;
          done += msg.cells.length;
          $('map-progress').value = done / n;
          setStatus(`Running… ${done} of ${n} cells on ${workers} workers`);
          scheduleDraw();
        });
        if (token !== st.token) return;
        finish(done);
        $('map-progress').value = 1;
        draw();
        setStatus(`Done in ${((performance.now() - t0) / 1000).toFixed(1)} s: ${n} cells on ${workers} workers.`);
      } catch (e) {
        if (token !== st.token) return;
        finish(done);
        draw();
        setStatus(st.cancelled ? `Cancelled after ${done} of ${n} cells.` : errorText(e), !st.cancelled);
      }
    }

    function finish(done) {
      st.running = false;
      $('map-cancel').disabled = true;
      $('map-run').disabled = false;
      $('map-csv').disabled = done === 0;
      $('map-json').disabled = done === 0;
    }

    function exportCsv() {
      const v = st.view;
      const head = [`x: ${v.x.display.label} (${v.x.display.unit})`, `y: ${v.y.display.label} (${v.y.display.unit})`, 'motion class', 'period n',
        'impacts per period', 'impacts per period flank 0', 'impacts per period flank 1', 'largest Lyapunov exponent (1/period)',
        'largest Lyapunov exponent (1/s)', 'largest |I| (N·s)', 'threshold ratio Γ (–)'];
      const lines = [head.join(',')];
      for (const c of st.cells) {
        if (!c) continue;
        const m = c.motion;
        lines.push([fmt(c.x * v.x.display.scale), fmt(c.y * v.y.display.scale), m.class, m.period, m.impacts_per_period,
          m.impacts_per_period_by_flank[0], m.impacts_per_period_by_flank[1],
          m.lyapunov_per_period === null ? '-inf' : m.lyapunov_per_period, m.lyapunov_per_second === null ? '-inf' : m.lyapunov_per_second,
          m.max_abs_intensity, c.threshold_ratio].map(csvCell).join(','));
      }
      api.download('regime-map.csv', 'text/csv', `${lines.join('\n')}\n`);
    }

    function mapData() {
      return { parameters: [st.view.x.parameter, st.view.y.parameter], x: st.view.x.values, y: st.view.y.values, cells: st.cells };
    }

    /** Fills the form from a map document (SI; its scenario inline or a preset name). */
    function loadDocument(input) {
      const doc = withScenario(input, 'map');
      if (!doc.x || !doc.y) throw new Error('map: "x" and "y" axes are required');
      wasm_bindgen.validateMap(JSON.stringify(doc));
      st.base = doc.scenario;
      st.baseRun = doc.run || null;
      st.params = parameterList(st.base.excitation.harmonics.length);
      for (const a of ['x', 'y']) {
        fillParameterSelect($(`map-${a}-parameter`), st.params, canonical(doc[a].parameter));
        setAxis(a, [doc[a].from, doc[a].to], doc[a].steps);
      }
      const run = { ...(doc.scenario.run || {}), ...(doc.run || {}) };
      $('map-transient').value = String(run.transient_periods ?? 100);
      $('map-record').value = String(run.record_periods ?? 50);
      validate();
    }

    const METRICS = ['impacts', 'period', 'lyapunov', 'intensity'];
    api.registerPanel('map', {
      tab: 'map',
      element: 'panel-map',
      getState() {
        const json = validate();
        return json ? { map: JSON.parse(json), view: { metric: $('map-metric').value } } : null;
      },
      setState(s, label) {
        if (!s.map || typeof s.map !== 'object') throw new Error('regime-map state: "map" must be a map document');
        const metric = s.view && s.view.metric;
        api.checkView('regime-map', s.view || {}, { metric: METRICS });
        const doc = withScenario(s.map, 'map');
        wasm_bindgen.validateMap(JSON.stringify(doc)); // before anything changes: a bad document changes nothing
        if (st.running) {
          st.token++;
          st.cancelled = true;
          pool.cancel();
          finish(0);
        }
        loadDocument(doc);
        api.selectOpened($('map-base'), label || 'Shared map');
        if (metric) $('map-metric').value = metric;
      },
      run: () => form.requestSubmit(),
    });
    api.registerChart('map-chart', {
      title: 'regime map',
      file: 'regime-map',
      svg: (w, h) => wasm_bindgen.regimeMapSvg(mapData(), $('map-metric').value, w, h),
      points() {
        const v = st.view;
        if (!v) return [];
        const words = { no_impact: 'no impact', periodic_sticking: 'periodic, sticking', periodic: 'periodic', chaotic: 'chaotic', aperiodic: 'not periodic' };
        return st.cells.filter(Boolean).map((c) => {
          const m = c.motion;
          const lyap = m.lyapunov_per_period === null ? 'superstable' : `λ = ${m.lyapunov_per_period.toPrecision(3)}/period`;
          return {
            x: c.x * v.x.display.scale,
            y: c.y * v.y.display.scale,
            text: `${words[m.class] || m.class}${m.period ? `, period ${m.period}` : ''}, ${fmt(m.impacts_per_period)} impacts/period, ${lyap}, |I|max = ${Number(m.max_abs_intensity).toPrecision(3)} N·s, Γ = ${Number(c.threshold_ratio).toPrecision(3)}`,
          };
        });
      },
    });

    /** The map's axes (SI, with their display convention) and every computed cell. */
    function exportJson() {
      const v = st.view;
      const out = {
        rattlelab: 'regime-map',
        map: JSON.parse(st.runJson),
        x: v.x,
        y: v.y,
        units: { x: v.x.unit, y: v.y.unit, max_abs_intensity: 'N·s', lyapunov_per_period: '1/period', lyapunov_per_second: '1/s', threshold_ratio: '–' },
        cells: st.cells.filter(Boolean),
      };
      api.download('regime-map.json', 'application/json', JSON.stringify(out, null, 1));
    }

    const select = $('map-base');
    for (const b of baseList) {
      const o = document.createElement('option');
      o.value = b.value;
      o.textContent = b.label;
      select.appendChild(o);
    }
    select.value = 'sweep:sweep-amplitude';
    select.addEventListener('change', () => {
      if (select.value === 'opened') return;
      select.querySelector('option[data-opened]')?.remove();
      loadBase(select.value, true);
    });
    for (const a of ['x', 'y']) {
      $(`map-${a}-parameter`).addEventListener('change', () => {
        setAxis(a, null, 0);
        validate();
      });
    }
    form.addEventListener('input', (event) => { if (!/parameter|base/.test(event.target.id)) validate(); });
    form.addEventListener('submit', (event) => {
      event.preventDefault();
      run();
    });
    $('map-cancel').addEventListener('click', () => {
      if (!st.running) return;
      st.cancelled = true;
      pool.cancel();
    });
    $('map-metric').addEventListener('change', draw);
    $('map-csv').addEventListener('click', exportCsv);
    $('map-json').addEventListener('click', exportJson);
    api.onTab((name) => { if (name === 'map') draw(); });
    window.addEventListener('resize', scheduleDraw);
    loadBase(select.value, false);
  }

  window.rattlelabPage.onReady((api) => {
    try {
      bifurcationTab(api);
      mapTab(api);
    } catch (e) {
      for (const id of ['bif-status', 'map-status']) {
        $(id).textContent = `Cannot start this tab: ${errorText(e)}`;
        $(id).classList.add('error');
      }
    }
  });
})();
