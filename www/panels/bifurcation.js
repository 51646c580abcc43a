// @ts-check
// The Bifurcation panel.
//
// Data flow: a sweep preset (sweepPreset, JSON in SI) or the form (display units: mm, ms, kg, N,
// rad/s) → a sweep document in SI → validateSweep on every keystroke (a message names its field,
// from the error's detail; Run is refused while anything is invalid) → Run spreads the work over
// a pool of workers, navigator.hardwareConcurrency of them: a cold sweep hands out small chunks
// of value indices (job `bifurcation.points`) to whichever worker is free; a continuation sweep
// runs one worker per direction (job `bifurcation.continuation`, which reports each point as it
// is computed). Points are kept as the typed chunks the workers send (sweepPoints' columns; a
// continuation's points encoded one by one), by first index; while a sweep runs, the core draws
// the diagram's frame only when its range must grow (from the points holding the extremes) and
// the new points are plotted over it by the page (www/lib/layer.js), in slices, so the main
// thread never blocks on a redraw of every point; the whole diagram is drawn by drawBifurcation
// from the chunks (its typed form: no object per point) when the run ends. Cancel terminates
// every worker of the pool. Exports: the points as CSV (units in the header) and JSON. Below it, the periodic orbits of the same scenario and range
// (www/panels/orbits.js): continued branches drawn over the diagram, bifurcations, multipliers
// and basins of attraction.
import { wasm } from '../lib/wasm.js';
import { $, download, selectOpened, refusalWords } from '../lib/dom.js';
import { fmt as fmt12, setExact, exactValue } from '../lib/format.js';
import { describe, errorText } from '../lib/messages.js';
import { statusLine } from '../lib/status.js';
import { createPool } from '../lib/jobs.js';
import { decodeSweepPoints, decodeMapCells, encodeSweepPoints, sweepPointAt } from '../lib/batch.js';
import { fitCanvas, paint, frames, onDrawn, rangeOf } from '../lib/charts.js';
import { pointLayer } from '../lib/layer.js';
import { csvText } from '../lib/csv.js';
import { checkWork, readLimits, fieldHints, showFieldHints, baseScenarioJson, jobLimit } from '../lib/limits.js';
import { displayOf } from '../lib/units.js';
import { parameterList, canonical, defaultRange, fillParameterSelect, withScenario, POOL_SIZE } from '../lib/sweep.js';
import { mountOrbits } from './orbits.js';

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
  const form = $('bif-form');
  const canvas = $('bif-chart');
  const pool = createPool();
  /** @type {ReturnType<typeof mountOrbits> | null} */
  let orbits = null; // the periodic-orbit section, mounted below
  /**
   * @type {{ token: number, doc: any, params: SweepParameter[], json: string | null,
   *   view: import('../../packaging/node/rattlelab').SweepValidation | null,
   *   chunks: Record<string, Map<number, any>>, running: boolean, cancelled: boolean,
   *   drawTimer: number, started: number, coldDir?: string, overlay: any }}
   */
  const st = {
    token: 0, // the current run's number
    doc: null, // the preset document (its scenario is the base)
    params: [],
    json: null,
    view: null, // validateSweep of the last run's document
    // Per branch, the typed chunks of points (sweepPoints' columns, docs/web.md "Typed batch
    // results") by their first value index; a continuation's points, one chunk each
    // (encodeSweepPoints). The diagram is drawn from them with no object per point.
    chunks: { forward: new Map(), backward: new Map() },
    running: false,
    cancelled: false,
    drawTimer: 0,
    started: 0,
    overlay: null, // continued branches drawn over the diagram (www/panels/orbits.js)
  };
  /** The parameter selected (the select lists st.params only). */
  const param = () => /** @type {SweepParameter} */ (st.params.find((p) => p.name === $('bif-parameter').value));

  const setStatus = statusLine($('bif-status'));

  function loadPreset(/** @type {string} */ name) {
    loadDocument(JSON.parse(wasm.sweepPreset(name)));
  }

  function units() {
    const p = param();
    // The diagram's form and the periodic-orbit forms under it (start value, basins value).
    $(`panel-${ctx.decl.id}`).querySelectorAll('[data-unit="bif"]').forEach((/** @type {Element} */ el) => { el.textContent = p.unit; });
  }

  function onParameter() {
    const p = param();
    const [a, b] = defaultRange(st.doc.scenario, p);
    setExact($('bif-from'), a, p.scale);
    setExact($('bif-to'), b, p.scale);
    units();
    validate();
  }

  /** The sweep document (SI) the form describes, or null with the problems shown. */
  function validate() {
    for (const id of ['bif-range-error', 'bif-run-error', 'bif-error']) $(id).textContent = '';
    checkWork(wasm, null, { lineEl: $('bif-limits'), labels: [] });
    form.querySelectorAll('[aria-invalid]').forEach((/** @type {Element} */ el) => el.removeAttribute('aria-invalid'));
    const p = param();
    const problems = [];
    const num = (/** @type {string} */ id, /** @type {string} */ label) => {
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
      // The exact SI limits a document or link filled in, while the fields still show them.
      from: exactValue($('bif-from'), num('bif-from', 'From') / p.scale),
      to: exactValue($('bif-to'), num('bif-to', 'To') / p.scale),
      steps: num('bif-steps', 'Values'),
      start: $('bif-start').value,
      direction: $('bif-direction').value,
      run: { ...(st.doc.run || {}), transient_periods: num('bif-transient', 'Transient periods'), record_periods: num('bif-record', 'Recorded periods') },
    };
    if (st.doc.notes) /** @type {any} */ (doc).notes = st.doc.notes;
    let json = null;
    if (problems.length === 0) {
      const text = JSON.stringify(doc);
      try {
        const view = wasm.validateSweep(text);
        json = text;
        const per = doc.run.transient_periods + doc.run.record_periods;
        const dirs = doc.start === 'continuation' && doc.direction === 'both' ? 2 : 1;
        const workers = doc.start === 'cold' ? Math.min(POOL_SIZE, view.values.length) : dirs;
        // The work limit, before Run: each value's simulation against it.
        const over = checkWork(wasm, baseScenarioJson(doc), {
          lineEl: $('bif-limits'), what: 'each simulation', transient: doc.run.transient_periods, labels: ['Recorded periods', 'Transient periods'],
          job: { runs: view.values.length * (doc.direction === 'both' ? 2 : 1), limit: jobLimit(LIMITS), what: 'the sweep' },
          jobLabels: ['Values', 'Recorded periods', 'Transient periods'],
        });
        if (over) {
          json = null;
          problems.push(['bif-record', over.replace(/\.$/, '')]);
        }
        $('bif-plan').textContent = `${view.values.length * dirs} simulations of ${per} periods (${doc.run.transient_periods} transient + ${doc.run.record_periods} recorded) on ${workers} worker${workers > 1 ? 's' : ''}` +
          (doc.start === 'cold' && doc.direction !== 'forward' ? '; cold starts do not depend on the direction, so each value runs once' : '') + '.';
      } catch (e) {
        // An out-of-range swept value names the scenario path: said as the parameter's.
        const d = describe(e, { labelOf: (path) => (path === p.path ? `${p.label} (from or to)` : null) });
        /** @type {Record<string, string>} */
        const inputs = { steps: 'bif-steps', from: 'bif-from', to: 'bif-to', [p.path]: 'bif-from', 'run.transient_periods': 'bif-transient', 'run.record_periods': 'bif-record' };
        const id = d.path ? inputs[d.path] : undefined;
        if (id) problems.push([id, d.text]);
        else $('bif-error').textContent = d.text;
      }
    }
    for (const [id, text] of problems) {
      const box = id === 'bif-transient' || id === 'bif-record' ? $('bif-run-error') : $('bif-range-error');
      box.textContent = box.textContent ? `${box.textContent} ${text}.` : `${text}.`;
      $(id).setAttribute('aria-invalid', 'true');
    }
    st.json = json;
    $('bif-run').disabled = st.running;
    if (!st.running) setStatus(json ? 'Ready.' : refusalWords(form), !json);
    if (orbits) orbits.revalidate();
    return json;
  }

  // ------------------------------------------------------------ drawing while a sweep runs

  const layer = pointLayer(canvas);
  /** Chunks arrived since the layer last took them: [direction, chunk]. @type {[string, any][]} */
  let fresh = [];
  let liveDrawing = false; // the live frame is being painted (not a zoom's redraw)
  let reframe = true; // the layer's frame must be drawn again (new run, resize, view, zoom)
  /** @type {Record<string, string>} */
  const CLASS_COLOURS = { periodic: 'rgb(31,94,168)', periodic_sticking: 'rgb(44,160,44)', chaotic: 'rgb(200,40,40)', aperiodic: 'rgb(148,103,189)', no_impact: 'rgb(150,150,150)' };
  /** @type {Record<string, string>} */
  const BRANCH_COLOURS = { forward: 'rgb(31,94,168)', backward: 'rgb(230,120,0)' };
  /** A chunk's layer items: per entry its value (display units) and its impacts' quantity (subarrays of the columns), in the chart's colour. */
  const layerItems = (/** @type {string} */ dir, /** @type {any} */ c, /** @type {import('../lib/layer.js').LayerItem[]} */ out = []) => {
    const v = /** @type {import('../../packaging/node/rattlelab').SweepValidation} */ (st.view);
    const disp = $('bif-quantity').value === 'displacement';
    const byClass = $('bif-colouring').value === 'motion';
    const col = disp ? c.x : c.intensity;
    for (let k = 0; k < c.count; k++) {
      const colour = byClass ? CLASS_COLOURS[c.motion.classes[c.motion.class[k]]] || 'rgb(0,0,0)' : BRANCH_COLOURS[dir];
      out.push({ x: c.value[k] * v.display.scale, ys: col.subarray(c.impact_offsets[k], c.impact_offsets[k + 1]), scale: disp ? 1e3 : 1, colour });
    }
    return out;
  };
  /** @typedef {[any, number]} Entry  entry k of a chunk */
  /**
   * The few entries that set the diagram's frame and legend, kept up to date as chunks arrive
   * (track): per branch and plotted quantity, those with the smallest and largest value, and the
   * first of each motion class, each as [chunk, entry]. The core lays the frame out from them
   * exactly as from every point (the range is the extremes'), at a cost that does not grow with
   * the sweep.
   * @type {Record<string, Record<string, { lo: Entry | null, loV: number, hi: Entry | null, hiV: number }> & { classes?: Map<string, Entry> }>}
   */
  let extremes = {};
  /** Takes a new chunk into the extremes of its branch. */
  function track(/** @type {string} */ dir, /** @type {any} */ c) {
    const e = extremes[dir] || (extremes[dir] = {});
    if (!e.classes) e.classes = new Map();
    for (let k = 0; k < c.count; k++) {
      const name = c.motion.classes[c.motion.class[k]];
      if (!e.classes.has(name)) e.classes.set(name, [c, k]);
    }
    for (const [q, col] of [['intensity', c.intensity], ['displacement', c.x]]) {
      const m = e[q] || (e[q] = { lo: null, loV: Infinity, hi: null, hiV: -Infinity });
      for (let k = 0; k < c.count; k++) {
        for (let i = c.impact_offsets[k]; i < c.impact_offsets[k + 1]; i++) {
          const y = col[i];
          if (y < m.loV) { m.loV = y; m.lo = [c, k]; }
          if (y > m.hiV) { m.hiV = y; m.hi = [c, k]; }
        }
      }
    }
  }
  /** @returns {import('../../packaging/node/rattlelab').BifurcationData} */
  function frameData() {
    const q = $('bif-quantity').value === 'displacement' ? 'displacement' : 'intensity';
    const full = chartDataOf([]);
    full.branches = (/** @type {('forward' | 'backward')[]} */ (['forward', 'backward'])).filter((d) => extremes[d]).map((d) => {
      const e = extremes[d];
      /** @type {Map<number, any>} */
      const keep = new Map();
      const add = (/** @type {Entry | null} */ en) => { if (en) keep.set(en[0].index[en[1]], sweepPointAt(en[0], en[1])); };
      for (const en of /** @type {Map<string, Entry>} */ (e.classes).values()) add(en);
      const m = e[q];
      if (m) { add(m.lo); add(m.hi); }
      return { direction: d, points: [...keep.values()].sort((a, b) => a.index - b.index) };
    });
    return full;
  }
  let lastFrame = 0; // when the live frame was last drawn (ms)
  /** Draws the new points over the diagram; the frame again (and every point) when one falls outside it. */
  function drawLive() {
    const fr = layer.frame();
    /** @type {import('../lib/layer.js').LayerItem[]} */
    const items = [];
    for (const [d, c] of fresh) layerItems(d, c, items);
    fresh = [];
    // A point outside the frame's y range (unless the user zoomed it) needs a larger frame: at
    // most twice a second (the points outside wait in the layer's data until then).
    const [ylo, yhi] = fr ? [Math.min(...fr.y), Math.max(...fr.y)] : [0, 0];
    const zoomedY = Boolean(rangeOf(canvas)?.y);
    const outside = (/** @type {import('../lib/layer.js').LayerItem} */ it) => {
      if (zoomedY) return false;
      const f = it.scale ?? 1;
      for (let k = 0; k < it.ys.length; k++) if (it.ys[k] * f < ylo || it.ys[k] * f > yhi) return true;
      return false;
    };
    if (!reframe && fr && items.some(outside)) reframe = true;
    if (reframe && (!fr || performance.now() - lastFrame >= 500)) {
      reframe = false;
      lastFrame = performance.now();
      liveDrawing = true;
      try {
        paint(canvas, (c, r, o) => wasm.drawBifurcation(c, frameData(), $('bif-quantity').value, $('bif-colouring').value, r, o));
      } finally {
        liveDrawing = false;
      }
      layer.begin(/** @type {import('../lib/charts.js').PlotFrame[]} */ (frames(canvas))[0]);
      /** @type {import('../lib/layer.js').LayerItem[]} */
      const all = [];
      for (const d of ['forward', 'backward']) for (const c of st.chunks[d].values()) layerItems(d, c, all);
      layer.add(all);
    } else {
      layer.add(items);
      if (reframe) scheduleDraw();
    }
  }
  // A zoom's redraw while a sweep runs: the layer's frame must follow it.
  onDrawn(canvas, () => {
    if (st.running && !liveDrawing) {
      reframe = true;
      scheduleDraw();
    }
  });

  /** @returns {import('../../packaging/node/rattlelab').BifurcationData} */
  function chartData() {
    return chartDataOf(null);
  }
  /** The diagram's data with every point (`only` null) or with the branches `only`. */
  function chartDataOf(/** @type {any[] | null} */ only) {
    const view = st.view;
    const branches = only ? only : view ? (/** @type {('forward' | 'backward')[]} */ (['forward', 'backward']))
      .filter((d) => st.chunks[d].size > 0)
      // The typed chunks, in index order, so the picture does not depend on which worker
      // finished first (chunks hold disjoint runs of indices).
      .map((d) => ({ direction: d, columns: sortedChunks(d) })) : [];
    const o = st.overlay;
    const axis = view ? { parameter: view.parameter, from: view.from, to: view.to } : { parameter: o.parameter, from: o.from, to: o.to };
    // Continued branches of the same parameter are drawn over the points.
    return { ...axis, branches, continuation: o && o.parameter === axis.parameter ? o : null };
  }

  function draw() {
    clearTimeout(st.drawTimer); // a redraw still scheduled by the run's progress is this one
    st.drawTimer = 0;
    if ((!st.view && !st.overlay) || $(`panel-${ctx.decl.id}`).hidden) return;
    $('bif-placeholder').hidden = true;
    const before = `${canvas.width}x${canvas.height}`;
    fitCanvas(canvas, 0.46, 340, 640);
    try {
      if (st.running) {
        if (`${canvas.width}x${canvas.height}` !== before) reframe = true;
        drawLive();
        return;
      }
      layer.clear();
      reframe = true;
      // The whole diagram, once (marked for scripts: tests/e2e/stalls.test.mjs times it apart).
      performance.mark('rattlelab-full-draw-start');
      paint(canvas, (c, r, o) => wasm.drawBifurcation(c, chartData(), $('bif-quantity').value, $('bif-colouring').value, r, o));
      performance.mark('rattlelab-full-draw-end');
    } catch (e) {
      setStatus(`Cannot draw the diagram: ${errorText(e)}`, true);
    }
  }
  const scheduleDraw = () => {
    if (!st.drawTimer) st.drawTimer = setTimeout(draw, REDRAW_MS);
  };

  function count() {
    let n = 0;
    for (const d of ['forward', 'backward']) for (const c of st.chunks[d].values()) n += c.count;
    return n;
  }

  /** The chunks of branch `d` in index order. */
  function sortedChunks(/** @type {string} */ d) {
    return [...st.chunks[d].entries()].sort((a, b) => a[0] - b[0]).map((e) => e[1]);
  }

  async function run() {
    const json = validate();
    if (!json || st.running) return;
    const token = ++st.token; // a run superseded by a new state ends silently
    const doc = JSON.parse(json);
    // What is shown now stays the result until this run completes: a failed or cancelled run
    // brings it back (its own points are drawn as they come, and kept only when nothing was shown).
    const previous = st.view && count() > 0 ? { view: st.view, chunks: st.chunks, coldDir: st.coldDir } : null;
    st.view = wasm.validateSweep(json);
    st.chunks = { forward: new Map(), backward: new Map() };
    fresh = [];
    extremes = {};
    reframe = true;
    st.running = true;
    st.cancelled = false;
    $('bif-run').disabled = true;
    $('bif-cancel').disabled = false;
    $('bif-csv').disabled = true;
    $('bif-json').disabled = true;
    $('bif-progress').value = 0;
    const n = st.view.values.length;
    st.started = performance.now();
    performance.mark('rattlelab-bif-run');
    let total;
    let workers;
    let jobs;
    if (doc.start === 'cold') {
      // One branch: cold starts give the same point whichever way the sweep goes.
      const dir = doc.direction === 'backward' ? 'backward' : 'forward';
      workers = Math.min(POOL_SIZE, n);
      const chunk = Math.max(1, Math.min(8, Math.floor(n / (workers * 12))));
      // The first chunks small (1, 2, 4 … values per worker, up to `chunk`), so that the first
      // points are drawn a few milliseconds after the workers start, then full chunks.
      /** @type {[number, number][]} */
      const ranges = [];
      for (let start = 0, k = 0; start < n; k++) {
        const size = Math.min(chunk, 2 ** Math.floor(k / workers), n - start);
        ranges.push([start, size]);
        start += size;
      }
      if (dir === 'backward') {
        // The same ramp from the other end.
        for (const r of ranges) r[0] = n - r[0] - r[1];
      }
      jobs = ranges.map(([start, count]) => ({ type: 'bifurcation.points', json, start, count }));
      total = n;
      st.coldDir = dir;
    } else {
      const dirs = doc.direction === 'both' ? ['forward', 'backward'] : [doc.direction];
      jobs = dirs.map((d) => ({ type: 'bifurcation.continuation', json: JSON.stringify({ ...doc, direction: d }) }));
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
      await pool.run(jobs, { size: workers, onReply: (msg) => {
        if (token !== st.token) return;
        // Kept as the typed chunks they came in (a continuation's points encoded one by one).
        const took = (/** @type {string} */ dir, /** @type {any} */ c) => {
          if (c.count === 0) return;
          // For scripts (tests/e2e/bench-bifurcation.mjs): when the first and last points came.
          if (count() === 0) performance.mark('rattlelab-bif-first-points');
          if (count() + c.count === total) performance.mark('rattlelab-bif-last-points');
          st.chunks[dir].set(c.index[0], c);
          fresh.push([dir, c]);
          track(dir, c);
          progress();
        };
        if (msg.type === 'points') took(/** @type {string} */ (st.coldDir), msg.points);
        else if (msg.type === 'point') took(msg.direction, encodeSweepPoints([msg.point]));
      } });
      if (token !== st.token) return;
      const s = ((performance.now() - st.started) / 1000).toFixed(1);
      $('bif-progress').value = 1;
      finish();
      draw();
      ctx.shown({ sweep: doc, view: { quantity: $('bif-quantity').value, colouring: $('bif-colouring').value }, ...orbits?.getState() });
      setStatus(`Done in ${s} s: ${total} values on ${workers} worker${workers > 1 ? 's' : ''}.`);
      summary();
    } catch (e) {
      if (token !== st.token) return;
      const got = count();
      if (previous) Object.assign(st, previous);
      finish();
      draw();
      const kept = previous ? 'the previous result is shown again' : 'the computed points stay drawn and can be exported';
      if (st.cancelled) {
        setStatus(`Cancelled after ${got} of ${total} values; ${kept}.`);
      } else {
        const p = param();
        const d = describe(e, { labelOf: (path) => (path === p.path ? `${p.label} (from or to)` : null) });
        const what = /** @type {any} */ (e).trap ? `The simulation core failed (${d.text}); its worker was restarted` : d.text;
        setStatus(`${what.replace(/[.\s]+$/, '')}; ${kept}.`, true);
      }
      summary();
    }
  }

  function summary() {
    /** @type {Record<string, number>} */
    const classes = {};
    for (const d of ['forward', 'backward']) {
      for (const c of st.chunks[d].values()) {
        for (let k = 0; k < c.count; k++) {
          const name = c.motion.classes[c.motion.class[k]];
          classes[name] = (classes[name] || 0) + 1;
        }
      }
    }
    /** @type {Record<string, string>} */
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

  /** The points of branch `d` as objects (for the exports), in the sweep's order. */
  function sorted(/** @type {string} */ d) {
    const pts = sortedChunks(d).flatMap((c) => decodeSweepPoints(c));
    return d === 'backward' ? pts.reverse() : pts;
  }

  function exportCsv() {
    const v = /** @type {import('../../packaging/node/rattlelab').SweepValidation} */ (st.view);
    const head = [
      'direction', 'index', `${v.display.label} (${v.display.unit})`, 'impact', 'flank (0/1)',
      'impact intensity I (N·s)', 'displacement at impact X (mm)', 'motion class', 'period n',
      'impacts per period', 'largest Lyapunov exponent (1/period)', 'largest Lyapunov exponent (1/s)',
      'largest |I| (N·s)',
    ];
    const rows = [];
    for (const d of ['forward', 'backward']) {
      for (const p of sorted(d)) {
        const m = p.motion;
        const tail = [m.class, m.period, m.impacts_per_period, m.lyapunov_per_period === null ? '-inf' : m.lyapunov_per_period,
          m.lyapunov_per_second === null ? '-inf' : m.lyapunov_per_second, m.max_abs_intensity];
        const value = fmt(p.value * v.display.scale);
        if (p.intensity.length === 0) rows.push([d, p.index, value, '', '', '', '', ...tail]);
        p.intensity.forEach((/** @type {number} */ i, /** @type {number} */ k) => {
          rows.push([d, p.index, value, k + 1, p.flank[k], i, p.x[k] * 1e3, ...tail]);
        });
      }
    }
    download(`bifurcation-${v.parameter.replace(/[^\w]+/g, '_')}.csv`, 'text/csv', csvText(head, rows));
  }

  function exportJson() {
    const v = /** @type {import('../../packaging/node/rattlelab').SweepValidation} */ (st.view);
    const out = {
      parameter: v.parameter,
      unit: v.unit,
      display: v.display,
      start: v.start,
      direction: v.direction,
      notes: v.notes,
      base: v.base,
      units: { value: v.unit, intensity: 'N·s', x: 'm', lyapunov_per_period: '1/period', lyapunov_per_second: '1/s' },
      branches: ['forward', 'backward'].filter((d) => st.chunks[d].size).map((d) => ({ direction: d, points: sorted(d) })),
    };
    download(`bifurcation-${v.parameter.replace(/[^\w]+/g, '_')}.json`, 'application/json', JSON.stringify(out, null, 1));
  }

  /** Fills the form from a sweep document (SI; its scenario inline or a preset name). */
  function loadDocument(/** @type {any} */ input) {
    const doc = withScenario(input, 'sweep');
    wasm.validateSweep(JSON.stringify(doc));
    st.doc = doc;
    $('bif-notes').textContent = doc.notes || '';
    st.params = parameterList(doc.scenario.excitation.harmonics.length);
    fillParameterSelect($('bif-parameter'), st.params, canonical(doc.parameter));
    const p = param();
    setExact($('bif-from'), doc.from, p.scale);
    setExact($('bif-to'), doc.to, p.scale);
    $('bif-steps').value = String(doc.steps);
    const run = { ...(doc.scenario.run || {}), ...(doc.run || {}) };
    $('bif-transient').value = String(run.transient_periods ?? 200);
    $('bif-record').value = String(run.record_periods ?? 100);
    $('bif-start').value = doc.start || 'cold';
    $('bif-direction').value = doc.direction || 'forward';
    units();
    validate();
    // Another scenario: the orbits shown are not its own.
    st.overlay = null;
    orbits?.setState({});
  }

  /** @type {import('../shell.js').PanelRuntime} */
  const runtime = {
    getState() {
      const json = validate();
      return json ? { sweep: JSON.parse(json), view: { quantity: $('bif-quantity').value, colouring: $('bif-colouring').value }, ...orbits?.getState() } : null;
    },
    setState(s, label) {
      const view = s.view || {};
      const doc = withScenario(s.sweep, 'sweep');
      wasm.validateSweep(JSON.stringify(doc)); // before anything changes: a bad document changes nothing
      if (st.running) {
        st.token++;
        st.cancelled = true;
        pool.cancel();
        finish();
      }
      loadDocument(doc);
      selectOpened($('bif-preset'), label || 'Shared sweep');
      if (view.quantity) $('bif-quantity').value = view.quantity;
      if (view.colouring) $('bif-colouring').value = view.colouring;
      orbits?.setState(s);
    },
    run: () => form.requestSubmit(),
    charts: {},
  };
  runtime.charts['bif-chart'] = {
    title: 'bifurcation diagram',
    file: 'bifurcation',
    svg: (w, h) => wasm.bifurcationSvg(chartData(), $('bif-quantity').value, $('bif-colouring').value, w, h),
    points() {
      const v = /** @type {import('../../packaging/node/rattlelab').SweepValidation} */ (st.view);
      if (!v) return [];
      const disp = $('bif-quantity').value === 'displacement';
      /** @type {{ x: number, y: number, text: string }[]} */
      const pts = [];
      for (const d of ['forward', 'backward']) {
        for (const c of st.chunks[d].values()) {
          for (let e = 0; e < c.count; e++) {
            const x = c.value[e] * v.display.scale;
            const period = c.motion.period[e];
            const words = `${d}, ${c.motion.classes[c.motion.class[e]].replace(/_/g, ' ')}${period ? `, period ${period}` : ''}`;
            const a = c.impact_offsets[e];
            for (let i = a; i < c.impact_offsets[e + 1]; i++) pts.push({ x, y: disp ? c.x[i] * 1e3 : c.intensity[i], text: `${words}, impact ${i - a + 1} on flank ${c.flank[i]}` });
          }
        }
      }
      return pts;
    },
    /** Recomputes [lo, hi] (display units, clamped to the last run's range); returns what it did, in words. */
    zoom(lo, hi) {
      const v = /** @type {import('../../packaging/node/rattlelab').SweepValidation} */ (st.view);
      if (st.running) return 'A sweep is running: zoom once it is done (or cancel it).';
      if (!v) return 'Run a sweep first.';
      const [a, b] = [v.from, v.to].map((x) => x * v.display.scale).sort((x, y) => x - y);
      const from = Math.max(lo, a);
      const to = Math.min(hi, b);
      if (!(to > from)) return 'That range is outside the swept values.';
      for (const [id, v] of [['bif-from', from], ['bif-to', to]]) {
        const input = $(/** @type {string} */ (id));
        input.value = fmt(/** @type {number} */ (v));
        delete input.dataset.exact;
      }
      if (!validate()) return 'That range cannot be swept: see the message under the form.';
      form.requestSubmit();
      return `Zoom: ${v.display.label} from ${fmt(from)} to ${fmt(to)} ${v.display.unit}, recomputing with ${$('bif-steps').value} values.`;
    },
  };

  orbits = mountOrbits({
    sweep() {
      const json = st.json;
      if (!json) return null;
      return { doc: JSON.parse(json), param: param() };
    },
    overlay(c) {
      st.overlay = c;
      draw();
    },
    loadSweep(doc, label) {
      loadDocument(doc);
      selectOpened($('bif-preset'), label);
    },
    shown() {
      // The form as last validated (validating again would overwrite the diagram's status line).
      if (st.json) ctx.shown({ sweep: JSON.parse(st.json), view: { quantity: $('bif-quantity').value, colouring: $('bif-colouring').value }, ...orbits?.getState() });
    },
    visible: () => !$(`panel-${ctx.decl.id}`).hidden,
  });
  Object.assign(runtime.charts, orbits.charts);

  const select = $('bif-preset');
  for (const name of wasm.sweepPresetNames()) {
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
  form.addEventListener('input', (/** @type {any} */ event) => { if (event.target.id !== 'bif-parameter' && event.target.id !== 'bif-preset') validate(); });
  form.addEventListener('submit', (/** @type {any} */ event) => {
    event.preventDefault();
    run();
  });
  $('bif-cancel').addEventListener('click', cancel);
  $('bif-quantity').addEventListener('change', () => { reframe = true; draw(); });
  $('bif-colouring').addEventListener('change', () => { reframe = true; draw(); });
  $('bif-csv').addEventListener('click', exportCsv);
  $('bif-json').addEventListener('click', exportJson);
  ctx.onTab((name) => {
    if (name !== ctx.decl.name) return;
    draw();
    orbits?.redraw();
  });
  window.addEventListener('resize', () => {
    scheduleDraw();
    setTimeout(() => orbits?.redraw(), REDRAW_MS);
  });
  loadPreset(select.value);
  hintFields([['steps', 'bif-steps'], ['run.transient_periods', 'bif-transient'], ['run.record_periods', 'bif-record']]);

  // For scripts (tests/e2e/bench-bifurcation.mjs): runs a sweep document through the same
  // pool and drawing, resolving with the wall time in ms.
  /** @type {any} */ (window).rattlelabBifurcation = {
    async runDocument(/** @type {string} */ text) {
      loadDocument(JSON.parse(text));
      const t0 = performance.now();
      await run();
      return { ms: performance.now() - t0, status: $('bif-status').textContent, workers: POOL_SIZE };
    },
    continueBranches: () => orbits?.runContinuation(),
    runBasins: () => orbits?.runBasins(),
    // The page's own codec of the typed batch results (tests/e2e/stalls.test.mjs compares the
    // chart exports' two data forms with it, on the served page and in the offline file).
    batch: { decodeSweepPoints, decodeMapCells, encodeSweepPoints },
  };
  return runtime;
}
