// @ts-check
// The Regime map panel.
//
// Data flow: a base scenario (a sweep preset's or a scenario preset) and two swept axes (display
// units) → a map document in SI → validateMap on every keystroke (messages from the error's
// detail) → Run hands chunks of cells (job `map.cells`) to a pool of workers, one per core; cells
// are drawn as they arrive with drawRegimeMap; Cancel terminates the pool. Exports: the cells as
// CSV (units in the header) and JSON.
import { wasm } from '../lib/wasm.js';
import { $, download, selectOpened, refusalWords } from '../lib/dom.js';
import { fmt as fmt12, setExact, exactValue } from '../lib/format.js';
import { describe, errorText } from '../lib/messages.js';
import { statusLine } from '../lib/status.js';
import { createPool } from '../lib/jobs.js';
import { decodeMapCells } from '../lib/batch.js';
import { fitCanvas, paint, liveDelay } from '../lib/charts.js';
import { csvText } from '../lib/csv.js';
import { checkWork, readLimits, fieldHints, showFieldHints, baseScenarioJson, jobLimit } from '../lib/limits.js';
import { displayOf } from '../lib/units.js';
import { parameterList, canonical, defaultRange, fillParameterSelect, withScenario, POOL_SIZE } from '../lib/sweep.js';

/** @typedef {import('../lib/sweep.js').SweepParameter} SweepParameter */

const fmt = (/** @type {number} */ v) => fmt12(v, 10);
const REDRAW_MS = 250;
/** The core's documented limits (null when it lists none). */
const LIMITS = readLimits(wasm);

/** The core's limits as hints under the form's fields: [path, input id] pairs. */
function hintFields(/** @type {[string, string][]} */ pairs) {
  const fields = pairs.map(([path, id]) => ({ path, input: $(id) }));
  showFieldHints(fieldHints(LIMITS, fields.map((f) => f.path), displayOf), fields);
}

/** @param {import('../shell.js').PanelContext} ctx @returns {import('../shell.js').PanelRuntime} */
export function init(ctx) {
  const form = $('map-form');
  const canvas = $('map-chart');
  const pool = createPool();
  /**
   * @type {{ token: number, base: any, baseRun: any, params: SweepParameter[], json: string | null,
   *   view: import('../../packaging/node/rattlelab').MapValidation | null, chunks: any[],
   *   running: boolean, cancelled: boolean, drawTimer: number, runJson?: string }}
   */
  // `chunks`: the typed chunks of cells as the workers sent them (mapCells' columns, docs/web.md
  // "Typed batch results"), drawn as they are; decoded into cell objects only for the exports.
  const st = { token: 0, base: null, baseRun: null, params: [], json: null, view: null, chunks: [], running: false, cancelled: false, drawTimer: 0 };
  /** The parameter selected for axis `a` (the selects list st.params only). */
  const axisParam = (/** @type {string} */ a) => /** @type {SweepParameter} */ (st.params.find((p) => p.name === $(`map-${a}-parameter`).value));

  const setStatus = statusLine($('map-status'));

  function bases() {
    const list = wasm.sweepPresetNames().map((n) => ({ value: `sweep:${n}`, label: `${n.replace('sweep-', 'scenario of the ')} sweep`, doc: () => {
      const d = JSON.parse(wasm.sweepPreset(n));
      return typeof d.scenario === 'string' ? JSON.parse(wasm.preset(d.scenario)) : d.scenario;
    } }));
    for (const n of wasm.presetNames()) list.push({ value: `preset:${n}`, label: n === 'table1' ? 'Table 1 (paper)' : n, doc: () => JSON.parse(wasm.preset(n)) });
    return list;
  }
  const baseList = bases();

  function loadBase(/** @type {string} */ value, /** @type {boolean} */ keepAxes) {
    st.base = /** @type {{ doc: () => any }} */ (baseList.find((b) => b.value === value)).doc();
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

  function setAxis(/** @type {string} */ a, /** @type {number[] | null} */ range, /** @type {number} */ steps) {
    const p = axisParam(a);
    const [lo, hi] = range || defaultRange(st.base, p);
    setExact($(`map-${a}-from`), lo, p.scale);
    setExact($(`map-${a}-to`), hi, p.scale);
    if (steps) $(`map-${a}-steps`).value = String(steps);
    form.querySelectorAll(`[data-unit="map-${a}"]`).forEach((/** @type {Element} */ el) => { el.textContent = p.unit; });
  }

  function validate() {
    $('map-error').textContent = '';
    checkWork(wasm, null, { lineEl: $('map-limits'), labels: [] });
    form.querySelectorAll('[aria-invalid]').forEach((/** @type {Element} */ el) => el.removeAttribute('aria-invalid'));
    for (const a of ['x', 'y']) form.querySelectorAll(`[data-unit="map-${a}"]`).forEach((/** @type {Element} */ el) => { el.textContent = axisParam(a).unit; });
    const problems = [];
    const num = (/** @type {string} */ id, /** @type {string} */ label) => {
      const t = $(id).value.trim();
      if (t === '' || !Number.isFinite(Number(t))) {
        problems.push([id, `${label}: enter a number`]);
        return 0;
      }
      return Number(t);
    };
    const axis = (/** @type {string} */ a) => {
      const p = axisParam(a);
      const A = a.toUpperCase();
      // The exact SI limits a document or link filled in, while the fields still show them.
      const from = exactValue($(`map-${a}-from`), num(`map-${a}-from`, `${A} from`) / p.scale);
      const to = exactValue($(`map-${a}-to`), num(`map-${a}-to`, `${A} to`) / p.scale);
      return { parameter: p.name, from, to, steps: num(`map-${a}-steps`, `${A} values`) };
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
        const view = wasm.validateMap(text);
        json = text;
        // The work limit, before Run: each cell's simulation against it.
        const over = checkWork(wasm, baseScenarioJson(doc), {
          lineEl: $('map-limits'), what: 'each simulation', transient: doc.run.transient_periods, labels: ['Recorded periods', 'Transient periods'],
          job: { runs: view.cells, limit: jobLimit(LIMITS), what: 'the map' },
          jobLabels: ['Y values', 'X values', 'Recorded periods', 'Transient periods'],
        });
        if (over) {
          json = null;
          problems.push(['map-record', over.replace(/\.$/, '')]);
        }
        $('map-plan').textContent = `${view.cells} cells (${view.x.values.length} × ${view.y.values.length}) of ${doc.run.transient_periods + doc.run.record_periods} periods each, on ${Math.min(POOL_SIZE, view.cells)} workers.`;
      } catch (e) {
        // An axis field (`x.steps`) is named by the unit table; an out-of-range value of a swept
        // parameter names the scenario path: said as that axis's parameter.
        const axisOf = (/** @type {string} */ path) => ['x', 'y'].find((k) => axisParam(k).path === path);
        const d = describe(e, { labelOf: (path) => { const a = axisOf(path); return a ? axisParam(a).label : null; } });
        const path = d.path || '';
        const m = /^([xy])\.(from|to|steps|parameter)$/.exec(path);
        const a = axisOf(path);
        /** @type {Record<string, string>} */
        const runInputs = { 'run.transient_periods': 'map-transient', 'run.record_periods': 'map-record' };
        if (m) problems.push([`map-${m[1]}-${m[2]}`, d.text]);
        else if (a) problems.push([`map-${a}-from`, d.text]);
        else if (runInputs[path]) problems.push([runInputs[path], d.text]);
        else $('map-error').textContent = d.text;
      }
    }
    for (const [id, text] of problems) {
      $(id).setAttribute('aria-invalid', 'true');
      $('map-error').textContent += `${text}. `;
    }
    st.json = json;
    $('map-run').disabled = st.running;
    if (!st.running) setStatus(json ? 'Ready.' : refusalWords(form, (input) => {
      const axis = /^map-([xy])-(from|to|steps)$/.exec(input.id);
      return axis ? `${axis[1].toUpperCase()} ${axis[2] === 'steps' ? 'values' : axis[2]}` : null;
    }), !json);
    return json;
  }

  function draw() {
    st.drawTimer = 0;
    if (!st.view || $(`panel-${ctx.decl.id}`).hidden) return;
    $('map-placeholder').hidden = true;
    fitCanvas(canvas, 0.5, 360, 680);
    try {
      paint(canvas, (c, r, o) => wasm.drawRegimeMap(c, mapData(), $('map-metric').value, r, o));
    } catch (e) {
      setStatus(`Cannot draw the map: ${errorText(e)}`, true);
    }
  }
  const scheduleDraw = () => {
    if (!st.drawTimer) st.drawTimer = setTimeout(draw, liveDelay(canvas, REDRAW_MS));
  };

  async function run() {
    const json = validate();
    if (!json || st.running) return;
    const token = ++st.token; // a run superseded by a new state ends silently
    // What is shown now stays the result until this run completes: a failed or cancelled run
    // brings it back (its own cells are drawn as they come, and kept only when nothing was shown).
    const previous = st.view && st.chunks.length > 0 ? { view: st.view, chunks: st.chunks, runJson: st.runJson } : null;
    st.view = wasm.validateMap(json);
    st.runJson = json;
    const n = st.view.cells;
    st.chunks = [];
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
    for (let start = 0; start < n; start += chunk) jobs.push({ type: 'map.cells', json, start, count: Math.min(chunk, n - start) });
    const t0 = performance.now();
    let done = 0;
    setStatus(`Running… 0 of ${n} cells on ${workers} workers`);
    try {
      await pool.run(jobs, { size: workers, onReply: (msg) => {
        if (token !== st.token || msg.type !== 'cells') return;
        if (msg.cells.count > 0) st.chunks.push(msg.cells);
        done += msg.cells.count;
        $('map-progress').value = done / n;
        setStatus(`Running… ${done} of ${n} cells on ${workers} workers`);
        scheduleDraw();
      } });
      if (token !== st.token) return;
      finish(done);
      $('map-progress').value = 1;
      draw();
      ctx.shown({ map: JSON.parse(json), view: { metric: $('map-metric').value } });
      setStatus(`Done in ${((performance.now() - t0) / 1000).toFixed(1)} s: ${n} cells on ${workers} workers.`);
    } catch (e) {
      if (token !== st.token) return;
      if (previous) Object.assign(st, previous);
      finish(previous ? 1 : done);
      draw();
      const kept = previous ? 'the previous result is shown again' : done > 0 ? 'the computed cells stay drawn and can be exported' : '';
      if (st.cancelled) {
        setStatus(`Cancelled after ${done} of ${n} cells${kept ? `; ${kept}` : ''}.`);
      } else {
        const d = describe(e);
        const what = (/** @type {any} */ (e).trap ? `The simulation core failed (${d.text}); its worker was restarted` : d.text).replace(/[.\s]+$/, '');
        setStatus(`${what}${kept ? `; ${kept}` : ''}.`, true);
      }
    }
  }

  function finish(/** @type {number} */ done) {
    st.running = false;
    $('map-cancel').disabled = true;
    $('map-run').disabled = false;
    $('map-csv').disabled = done === 0;
    $('map-json').disabled = done === 0;
  }

  function exportCsv() {
    const v = /** @type {import('../../packaging/node/rattlelab').MapValidation} */ (st.view);
    const head = [`x: ${v.x.display.label} (${v.x.display.unit})`, `y: ${v.y.display.label} (${v.y.display.unit})`, 'motion class', 'period n',
      'impacts per period', 'impacts per period flank 0', 'impacts per period flank 1', 'largest Lyapunov exponent (1/period)',
      'largest Lyapunov exponent (1/s)', 'largest |I| (N·s)', 'threshold ratio Γ (–)'];
    const rows = [];
    for (const c of cells()) {
      const m = c.motion;
      rows.push([fmt(c.x * v.x.display.scale), fmt(c.y * v.y.display.scale), m.class, m.period, m.impacts_per_period,
        m.impacts_per_period_by_flank[0], m.impacts_per_period_by_flank[1],
        m.lyapunov_per_period === null ? '-inf' : m.lyapunov_per_period, m.lyapunov_per_second === null ? '-inf' : m.lyapunov_per_second,
        m.max_abs_intensity, c.threshold_ratio]);
    }
    download('regime-map.csv', 'text/csv', csvText(head, rows));
  }

  /** @returns {import('../../packaging/node/rattlelab').RegimeMapData} */
  function mapData() {
    const v = /** @type {import('../../packaging/node/rattlelab').MapValidation} */ (st.view);
    return { parameters: /** @type {[string, string]} */ ([v.x.parameter, v.y.parameter]), x: v.x.values, y: v.y.values, columns: st.chunks };
  }

  /** The computed cells as objects `{ index, x, y, motion, threshold_ratio }`, in index order. */
  function cells() {
    return st.chunks.flatMap((c) => decodeMapCells(c)).sort((a, b) => a.index - b.index);
  }

  /** Fills the form from a map document (SI; its scenario inline or a preset name). */
  function loadDocument(/** @type {any} */ input) {
    const doc = withScenario(input, 'map');
    if (!doc.x || !doc.y) throw new Error('map: "x" and "y" axes are required');
    wasm.validateMap(JSON.stringify(doc));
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

  /** @type {import('../shell.js').PanelRuntime} */
  const runtime = {
    getState() {
      const json = validate();
      return json ? { map: JSON.parse(json), view: { metric: $('map-metric').value } } : null;
    },
    setState(s, label) {
      const metric = s.view && s.view.metric;
      const doc = withScenario(s.map, 'map');
      wasm.validateMap(JSON.stringify(doc)); // before anything changes: a bad document changes nothing
      if (st.running) {
        st.token++;
        st.cancelled = true;
        pool.cancel();
        finish(0);
      }
      loadDocument(doc);
      selectOpened($('map-base'), label || 'Shared map');
      if (metric) $('map-metric').value = metric;
    },
    run: () => form.requestSubmit(),
    charts: {},
  };
  runtime.charts['map-chart'] = {
    title: 'regime map',
    file: 'regime-map',
    svg: (w, h) => wasm.regimeMapSvg(mapData(), $('map-metric').value, w, h),
    points() {
      const v = /** @type {import('../../packaging/node/rattlelab').MapValidation} */ (st.view);
      if (!v) return [];
      /** @type {Record<string, string>} */
      const words = { no_impact: 'no impact', periodic_sticking: 'periodic, sticking', periodic: 'periodic', chaotic: 'chaotic', aperiodic: 'not periodic' };
      return cells().map((c) => {
        const m = c.motion;
        const lyap = m.lyapunov_per_period === null ? 'superstable' : `λ = ${m.lyapunov_per_period.toPrecision(3)}/period`;
        return {
          x: c.x * v.x.display.scale,
          y: c.y * v.y.display.scale,
          text: `${words[m.class] || m.class}${m.period ? `, period ${m.period}` : ''}, ${fmt(m.impacts_per_period)} impacts/period, ${lyap}, |I|max = ${Number(m.max_abs_intensity).toPrecision(3)} N·s, Γ = ${Number(c.threshold_ratio).toPrecision(3)}`,
        };
      });
    },
  };

  /** The map's axes (SI, with their display convention) and every computed cell. */
  function exportJson() {
    const v = /** @type {import('../../packaging/node/rattlelab').MapValidation} */ (st.view);
    const out = {
      rattlelab: 'regime-map',
      map: JSON.parse(/** @type {string} */ (st.runJson)),
      x: v.x,
      y: v.y,
      units: { x: v.x.unit, y: v.y.unit, max_abs_intensity: 'N·s', lyapunov_per_period: '1/period', lyapunov_per_second: '1/s', threshold_ratio: '–' },
      cells: cells(),
    };
    download('regime-map.json', 'application/json', JSON.stringify(out, null, 1));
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
  form.addEventListener('input', (/** @type {any} */ event) => { if (!/parameter|base/.test(event.target.id)) validate(); });
  form.addEventListener('submit', (/** @type {any} */ event) => {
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
  ctx.onTab((name) => { if (name === ctx.decl.name) draw(); });
  window.addEventListener('resize', scheduleDraw);
  loadBase(select.value, false);
  hintFields([['x.steps', 'map-x-steps'], ['y.steps', 'map-y-steps'], ['run.transient_periods', 'map-transient'], ['run.record_periods', 'map-record']]);
  return runtime;
}
