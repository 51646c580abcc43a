// @ts-check
// The Run-up panel.
//
// Data flow: a run-up preset (runupPresetNames / runupPreset) fills the form (rpm range, engine,
// orders); the form builds the run-up document in SI → validateRunup on every keystroke (messages
// from the error's detail, under the field they name) → Run splits the rpm indices into chunks
// handed to the worker pool (job `runup.points`, `runupPoints`), the metrics chart is redrawn as
// chunks arrive, and the finished chunks are merged on the main thread with `mergeRunup` (exact
// for any split) into the result drawn by drawRunup and drawCampbell. Cancel terminates the pool
// and keeps the finished chunks. Exports: one CSV row per rpm × speed × idler, the result JSON,
// and PNG/SVG of both charts (the shell's buttons).
import { wasm } from '../lib/wasm.js';
import { $, download, selectOpened, refusalWords } from '../lib/dom.js';
import { fmt as fmt12 } from '../lib/format.js';
import { describe, errorText } from '../lib/messages.js';
import { statusLine } from '../lib/status.js';
import { createPool } from '../lib/jobs.js';
import { fitCanvas, paint, unpaint, liveDelay } from '../lib/charts.js';
import { csvText } from '../lib/csv.js';
import { POOL_SIZE } from '../lib/sweep.js';
import { chunkPoints, runupRows, splitRpm } from '../lib/runup.js';

/** The core (its run-up exports may be missing from an older build: checked below). */
const core = wasm;
const fmt = (/** @type {number} */ v) => fmt12(v, 10);
const REDRAW_MS = 250;

/** Field labels of the run-up document, for messages. */
const LABELS = /** @type {Record<string, string>} */ ({
  'rpm.from': 'Engine speed from', 'rpm.to': 'Engine speed to', 'rpm.steps': 'Engine speeds',
  'engine.cylinders': 'Cylinders', 'engine.strokes': 'Strokes', 'engine.orders': 'Engine orders',
});
/** The input of a document path (null: none). */
function inputOf(/** @type {string} */ path) {
  /** @type {Record<string, string>} */
  const ids = { 'rpm.from': 'runup-from', 'rpm.to': 'runup-to', 'rpm.steps': 'runup-steps', 'engine.cylinders': 'runup-cylinders', 'engine.strokes': 'runup-strokes' };
  if (ids[path]) return ids[path];
  const m = /^engine\.orders\[(\d+)\]\.?(\w*)/.exec(path);
  if (m) return `runup-order-${m[1]}-${m[2] === 'order' ? 'order' : 'amp'}`;
  return null;
}
function labelOf(/** @type {string} */ path) {
  if (LABELS[path]) return LABELS[path];
  const m = /^engine\.orders\[(\d+)\]\.?(\w*)/.exec(path);
  if (m) return `Order ${Number(m[1]) + 1} ${m[2] === 'order' ? 'order' : 'amplitude'}`;
  return null;
}

/** @param {import('../shell.js').PanelContext} ctx @returns {import('../shell.js').PanelRuntime} */
export function init(ctx) {
  const form = $('runup-form');
  const chart = $('runup-chart');
  const campbell = $('runup-campbell');
  const pool = createPool();
  /** @type {{ token: number, base: any, json: string | null, running: boolean, cancelled: boolean, drawTimer: number,
   *   points: any[], result: any, runJson: string | null, tables: (any[] | null)[] }} */
  const st = { token: 0, base: null, json: null, running: false, cancelled: false, drawTimer: 0, points: [], result: null, runJson: null, tables: [] };
  const setStatus = statusLine($('runup-status'));
  const available = typeof /** @type {any} */ (core).runupPoints === 'function' && typeof core.mergeRunup === 'function' && typeof core.runupPresetNames === 'function';

  // ------------------------------------------------------------ orders table
  function addOrder(/** @type {any} */ o) {
    const body = /** @type {HTMLTableSectionElement} */ ($('runup-orders').querySelector('tbody'));
    const k = body.rows.length;
    const tr = document.createElement('tr');
    const pct = o.amplitude_percent !== undefined;
    const amp = pct ? o.amplitude_percent : o.amplitude;
    tr.innerHTML = `<td><input id="runup-order-${k}-order" type="number" step="any" aria-label="Order ${k + 1} order (per revolution)"></td>`
      + `<td><input id="runup-order-${k}-amp" type="number" step="any" aria-label="Order ${k + 1} amplitude"></td>`
      + `<td><select id="runup-order-${k}-unit" aria-label="Order ${k + 1} unit"><option value="rad/s">rad/s</option><option value="%">% of mean speed</option></select></td>`
      + `<td><button type="button" class="secondary small" aria-label="Remove order ${k + 1}">×</button></td>`;
    body.appendChild(tr);
    /** @type {HTMLInputElement} */ ($(`runup-order-${k}-order`)).value = o.order === undefined ? '' : fmt(o.order);
    /** @type {HTMLInputElement} */ ($(`runup-order-${k}-amp`)).value = amp === undefined ? '' : fmt(amp);
    if (o.table) {
      // Short enough for the narrow amplitude column of a phone; the whole words in the tooltip.
      const amp = /** @type {HTMLInputElement} */ ($(`runup-order-${k}-amp`));
      amp.placeholder = `table ×${o.table.length}`;
      amp.title = `An amplitude table over ${o.table.length} engine speeds: kept while this field is empty`;
    }
    /** @type {HTMLSelectElement} */ ($(`runup-order-${k}-unit`)).value = pct ? '%' : 'rad/s';
    st.tables[k] = o.table || null;
    /** @type {HTMLButtonElement} */ (tr.querySelector('button')).addEventListener('click', () => {
      const orders = readOrders().filter((_, j) => j !== k);
      fillOrders(orders);
      validate();
    });
  }
  function fillOrders(/** @type {any[]} */ orders) {
    const body = /** @type {HTMLTableSectionElement} */ ($('runup-orders').querySelector('tbody'));
    body.innerHTML = '';
    st.tables = [];
    for (const o of orders) addOrder(o);
  }
  /** The orders as document entries (SI: rad/s or % of the mean speed). */
  function readOrders() {
    const body = /** @type {HTMLTableSectionElement} */ ($('runup-orders').querySelector('tbody'));
    return [...body.rows].map((_, k) => {
      const order = $(`runup-order-${k}-order`).value.trim();
      const amp = $(`runup-order-${k}-amp`).value.trim();
      /** @type {any} */
      const o = { order: order === '' ? NaN : Number(order) };
      if (amp === '' && st.tables[k]) o.table = st.tables[k];
      else if ($(`runup-order-${k}-unit`).value === '%') o.amplitude_percent = amp === '' ? NaN : Number(amp);
      else o.amplitude = amp === '' ? NaN : Number(amp);
      return o;
    });
  }

  // ------------------------------------------------------------ document and validation
  function buildDoc(/** @type {[string, string][]} */ problems) {
    const num = (/** @type {string} */ id, /** @type {string} */ label) => {
      const t = $(id).value.trim();
      if (t === '' || !Number.isFinite(Number(t))) {
        problems.push([id, `${label}: enter a number`]);
        return 0;
      }
      return Number(t);
    };
    const orders = readOrders();
    orders.forEach((o, k) => {
      if (!Number.isFinite(o.order)) problems.push([`runup-order-${k}-order`, `Order ${k + 1} order: enter a number`]);
      const a = o.table ? 0 : o.amplitude ?? o.amplitude_percent;
      if (!Number.isFinite(a)) problems.push([`runup-order-${k}-amp`, `Order ${k + 1} amplitude: enter a number`]);
    });
    const base = st.base || {};
    return {
      ...base,
      engine: { ...(base.engine || {}), cylinders: num('runup-cylinders', 'Cylinders'), strokes: Number($('runup-strokes').value), orders },
      rpm: { from: num('runup-from', 'Engine speed from'), to: num('runup-to', 'Engine speed to'), steps: num('runup-steps', 'Engine speeds') },
    };
  }

  function validate() {
    $('runup-error').textContent = '';
    form.querySelectorAll('[aria-invalid]').forEach((/** @type {Element} */ el) => el.removeAttribute('aria-invalid'));
    if (!available) {
      $('runup-run').disabled = true;
      setStatus('This build of the core has no run-up exports (runupPoints, mergeRunup).', true);
      return null;
    }
    /** @type {[string, string][]} */
    const problems = [];
    const doc = buildDoc(problems);
    let json = null;
    if (problems.length === 0) {
      const text = JSON.stringify(doc);
      try {
        const v = core.validateRunup(text);
        json = text;
        const n = doc.rpm.steps;
        const runs = Number.isFinite(v && v.runs_per_rpm) ? `${v.runs_per_rpm} idler runs` : 'every idler of every working speed';
        $('runup-plan').textContent = `${n} engine speeds from ${fmt(doc.rpm.from)} to ${fmt(doc.rpm.to)} rpm, ${runs} at each, on ${Math.min(POOL_SIZE, n)} workers.`;
      } catch (e) {
        const d = describe(e, { labelOf });
        const id = d.path ? inputOf(d.path) : null;
        if (id && document.getElementById(id)) problems.push([id, d.text]);
        else $('runup-error').textContent = `${d.text}. `;
      }
    }
    for (const [id, text] of problems) {
      $(id).setAttribute('aria-invalid', 'true');
      $('runup-error').textContent += `${text}. `;
    }
    st.json = json;
    $('runup-run').disabled = st.running;
    if (!st.running) setStatus(json ? 'Ready.' : refusalWords(form, (input) => {
      const m = /^runup-order-(\d+)-(order|amp)$/.exec(input.id);
      return m ? `Order ${Number(m[1]) + 1} ${m[2] === 'amp' ? 'amplitude' : 'order'}` : null;
    }), !json);
    return json;
  }

  // ------------------------------------------------------------ drawing
  const metricData = () => ({ points: st.result ? st.result.points : st.points, speed: $('runup-speed').value === '' ? null : Number($('runup-speed').value) });
  function fillSpeeds() {
    const sel = /** @type {HTMLSelectElement} */ ($('runup-speed'));
    const keep = sel.value;
    const speeds = [...new Set((metricData().points[0]?.speeds || []).map((/** @type {any} */ s) => s.speed))];
    sel.innerHTML = '<option value="">every speed</option>' + speeds.map((s) => `<option value="${s}">speed ${s}</option>`).join('');
    sel.value = speeds.includes(Number(keep)) ? keep : '';
  }
  function draw() {
    st.drawTimer = 0;
    if ($(`panel-${ctx.decl.id}`).hidden || metricData().points.length === 0) return;
    $('runup-placeholder').hidden = true;
    fitCanvas(chart, 0.48, 340, 620);
    try {
      paint(chart, (c, r, o) => core.drawRunup(c, metricData(), $('runup-metric').value, r, o));
    } catch (e) {
      setStatus(`Cannot draw the run-up chart: ${errorText(e)}`, true);
    }
    if (!(st.result && st.result.campbell)) {
      // No merged result (a run in progress or a partial one the core would not merge): no diagram.
      campbell.getContext('2d')?.clearRect(0, 0, campbell.width, campbell.height);
      unpaint(campbell);
    } else {
      fitCanvas(campbell, 0.48, 340, 620);
      try {
        paint(campbell, (c, r, o) => core.drawCampbell(c, st.result.campbell, $('runup-scale').value, r, o));
      } catch (e) {
        setStatus(`Cannot draw the Campbell diagram: ${errorText(e)}`, true);
      }
    }
  }
  const scheduleDraw = () => { if (!st.drawTimer) st.drawTimer = setTimeout(draw, liveDelay(chart, REDRAW_MS)); };

  // ------------------------------------------------------------ run
  async function run() {
    const json = validate();
    if (!json || st.running) return;
    const token = ++st.token;
    const previous = st.result ? { result: st.result, runJson: st.runJson, points: st.points } : null;
    const n = JSON.parse(json).rpm.steps;
    const workers = Math.min(POOL_SIZE, n);
    const jobs = splitRpm(n, workers).map(([from, to]) => ({ type: 'runup.points', json, from, to }));
    /** @type {any[]} */
    const chunks = [];
    st.running = true;
    st.cancelled = false;
    st.points = [];
    st.result = null;
    st.runJson = json;
    for (const id of ['runup-run', 'runup-csv', 'runup-json']) $(id).disabled = true;
    $('runup-cancel').disabled = false;
    $('runup-progress').value = 0;
    const t0 = performance.now();
    /** @type {number[]} */
    const partial = new Array(jobs.length).fill(0);
    const say = () => setStatus(`Running… ${chunks.reduce((a, c) => a + c.to - c.from, 0)} of ${n} engine speeds on ${workers} workers`);
    say();
    try {
      await pool.run(jobs, { size: workers, onReply: (msg, job) => {
        if (token !== st.token) return;
        if (msg.type === 'progress') {
          partial[job] = msg.total > 0 ? msg.done / msg.total : 0;
          $('runup-progress').value = partial.reduce((a, b) => a + b, 0) / jobs.length;
          return;
        }
        if (msg.type !== 'runup-chunk') return;
        partial[job] = 1;
        chunks.push(msg);
        st.points.push(...chunkPoints(msg.chunk));
        if (st.points.length === chunkPoints(msg.chunk).length) fillSpeeds();
        say();
        scheduleDraw();
      } });
      if (token !== st.token) return;
      st.result = core.mergeRunup(json, chunks.map((c) => c.chunk));
      finish(true);
      fillSpeeds();
      $('runup-progress').value = 1;
      draw();
      ctx.shown({ runup: JSON.parse(json), view: view() });
      setStatus(`Done in ${((performance.now() - t0) / 1000).toFixed(1)} s: ${n} engine speeds on ${workers} workers.`);
    } catch (e) {
      if (token !== st.token) return;
      const done = chunks.reduce((a, c) => a + c.to - c.from, 0);
      let kept = '';
      if (done > 0) {
        // The finished chunks stay: merged where the core merges a partial run, else drawn as points.
        try { st.result = core.mergeRunup(json, chunks.map((c) => c.chunk)); } catch { st.result = null; }
        kept = 'the finished engine speeds stay drawn and can be exported';
      } else if (previous) {
        Object.assign(st, previous);
        kept = 'the previous result is shown again';
      }
      finish(done > 0 || Boolean(previous));
      draw();
      if (st.cancelled) setStatus(`Cancelled after ${done} of ${n} engine speeds${kept ? `; ${kept}` : ''}.`);
      else {
        const d = describe(e, { labelOf });
        setStatus(`${d.text.replace(/[.\s]+$/, '')}${kept ? `; ${kept}` : ''}.`, true);
      }
    }
  }
  function finish(/** @type {boolean} */ has) {
    st.running = false;
    $('runup-cancel').disabled = true;
    $('runup-run').disabled = false;
    $('runup-csv').disabled = !has;
    $('runup-json').disabled = !has;
  }
  const view = () => ({ metric: $('runup-metric').value, scale: $('runup-scale').value });

  // ------------------------------------------------------------ exports
  function exportCsv() {
    const { head, rows } = runupRows(metricData().points);
    download('runup.csv', 'text/csv', csvText(head, rows));
  }
  function exportJson() {
    const out = {
      rattlelab: 'runup',
      runup: JSON.parse(/** @type {string} */ (st.runJson)),
      units: { rpm: 'rpm', period_s: 's', impact_rate_hz: '1/s', rms_intensity_ns: 'N·s', max_abs_intensity_ns: 'N·s', dissipated_power_w: 'W', level_db: 'dB', total_db: 'dB', frequency_hz: 'Hz' },
      complete: Boolean(st.result),
      result: st.result || { points: st.points },
    };
    download('runup.json', 'application/json', JSON.stringify(out, null, 1));
  }

  // ------------------------------------------------------------ loading
  function loadDocument(/** @type {any} */ doc) {
    st.base = doc;
    $('runup-notes').textContent = doc.notes || '';
    $('runup-from').value = fmt(doc.rpm.from);
    $('runup-to').value = fmt(doc.rpm.to);
    $('runup-steps').value = String(doc.rpm.steps);
    $('runup-cylinders').value = String(doc.engine.cylinders);
    $('runup-strokes').value = String(doc.engine.strokes ?? 4);
    fillOrders(doc.engine.orders || []);
    validate();
  }
  function stop() {
    if (!st.running) return;
    st.token++;
    st.cancelled = true;
    pool.cancel();
    finish(false);
  }

  /** @type {import('../shell.js').PanelRuntime} */
  const runtime = {
    getState() {
      const json = validate();
      return json ? { runup: JSON.parse(json), view: view() } : null;
    },
    setState(s, label) {
      core.validateRunup(JSON.stringify(s.runup)); // a bad document changes nothing
      stop();
      loadDocument(s.runup);
      selectOpened($('runup-preset'), label || 'Shared run-up');
      if (s.view && s.view.metric) $('runup-metric').value = s.view.metric;
      if (s.view && s.view.scale) $('runup-scale').value = s.view.scale;
    },
    run: () => form.requestSubmit(),
    charts: {
      'runup-chart': {
        title: 'run-up metrics',
        file: 'runup-metrics',
        svg: (w, h) => core.runupSvg(metricData(), $('runup-metric').value, w, h),
        points() {
          const m = $('runup-metric').value;
          /** @type {{ x: number, y: number, text: string }[]} */
          const out = [];
          for (const p of metricData().points) {
            for (const s of p.speeds) {
              for (const i of s.idlers) {
                const v = m === 'power' ? i.metrics.dissipated_power_w * 1e3 : m === 'impact_rate' ? i.metrics.impact_rate_hz : m === 'rms_intensity' ? i.metrics.rms_intensity_ns : i.level_db;
                if (Number.isFinite(v)) out.push({ x: p.rpm, y: v, text: `${fmt(p.rpm)} rpm, speed ${s.speed}, idler stage ${i.stage}: ${Number(v).toPrecision(4)}` });
              }
            }
          }
          return out;
        },
      },
      'runup-campbell': {
        title: 'Campbell diagram',
        file: 'runup-campbell',
        svg: (w, h) => core.campbellSvg(st.result.campbell, $('runup-scale').value, w, h),
      },
    },
  };

  const select = /** @type {HTMLSelectElement} */ ($('runup-preset'));
  const names = available ? core.runupPresetNames() : [];
  for (const n of names) {
    const o = document.createElement('option');
    o.value = n;
    o.textContent = n;
    select.appendChild(o);
  }
  select.addEventListener('change', () => {
    if (select.value === 'opened') return;
    select.querySelector('option[data-opened]')?.remove();
    loadDocument(JSON.parse(core.runupPreset(select.value)));
  });
  $('runup-add-order').addEventListener('click', () => { addOrder({ order: 2, amplitude: 1 }); validate(); });
  form.addEventListener('input', (/** @type {any} */ event) => { if (event.target.id !== 'runup-preset') validate(); });
  form.addEventListener('change', (/** @type {any} */ event) => { if (/unit|strokes/.test(event.target.id)) validate(); });
  form.addEventListener('submit', (/** @type {any} */ event) => { event.preventDefault(); run(); });
  $('runup-cancel').addEventListener('click', () => {
    if (!st.running) return;
    st.cancelled = true;
    pool.cancel();
  });
  for (const id of ['runup-metric', 'runup-speed', 'runup-scale']) $(id).addEventListener('change', draw);
  $('runup-csv').addEventListener('click', exportCsv);
  $('runup-json').addEventListener('click', exportJson);
  ctx.onTab((name) => { if (name === ctx.decl.name) draw(); });
  window.addEventListener('resize', scheduleDraw);
  if (names.length) loadDocument(JSON.parse(core.runupPreset(names.includes('runup-table2') ? 'runup-table2' : names[0])));
  else validate();
  return runtime;
}
