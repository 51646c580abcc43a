// @ts-check
// The sensitivity section of the Optimisation tab (markup in sensitivity-markup.js; docs/web.md,
// "Optimisation"). Data flow: the optimisation form's current document (SI JSON, from
// optimisation.js) + this section's fields → its `sensitivity` object (points, samples, bootstrap,
// tolerances as a percentage of each variable's range, distribution, confirm; the best design of
// the last optimisation run when there is one) → validateSensitivity on every change (the plan
// or the error in words) → Run sends job `optimisation.sensitivity` to one worker (progress, Cancel
// terminates it) → the result draws the index chart (drawSensitivity), the indices table and the
// tolerance table; CSV and JSON exports; the chart's PNG and SVG through the shell.
import { wasm } from '../lib/wasm.js';
import { $, download } from '../lib/dom.js';
import { describe, errorText } from '../lib/messages.js';
import { statusLine } from '../lib/status.js';
import { createPool, Cancelled } from '../lib/jobs.js';
import { fitCanvas, paint, unpaint } from '../lib/charts.js';
import { csvText } from '../lib/csv.js';

/** The page's defaults: the document's own sensitivity object fills what these leave out. */
const DEFAULTS = { tolerancePercent: 2.5 };

/**
 * @typedef {object} SensitivityHooks
 * @property {() => string | null} documentJson  the optimisation form's valid document, or null
 * @property {() => ({ x: number[], label: string }) | null} bestDesign  the last run's best design
 * @property {() => boolean} visible  whether the tab is shown
 */

/** "m1" for stages[0].mass, … (as the chart writes them). */
function shortName(/** @type {string} */ path) {
  const m = /\[(\d+)\]\.?(\w+)$/.exec(path);
  const letter = m && { mass: 'm', backlash: 'j', drag_force: 'F', restitution: 'e', amplitude: 'H' }[m[2]];
  return letter ? `${letter}${Number(m[1]) + 1}` : path;
}

const f3 = (/** @type {number} */ v) => v.toFixed(3);
const db = (/** @type {number} */ v) => v.toFixed(2);

/**
 * Mounts the section; returns the chart's spec for the shell (PNG/SVG export) and a redraw. It
 * follows the optimisation form's changes (its `input` and `change` events, after the panel's own
 * handlers), the tab and the window's size itself.
 * @param {import('../shell.js').PanelContext} ctx
 * @param {SensitivityHooks} hooks
 */
export function mountSensitivity(ctx, hooks) {
  const pool = createPool();
  const setStatus = statusLine($('sens-status'));
  const runButton = $('sens-run');
  const cancelButton = $('sens-cancel');
  const progress = /** @type {HTMLProgressElement} */ ($('sens-progress'));
  /** @type {{ json: string | null, running: boolean, runId: number, result: any }} */
  const state = { json: null, running: false, runId: 0, result: null };
  const input = (/** @type {string} */ id) => /** @type {HTMLInputElement} */ ($(id));

  /** The document with this section's sensitivity object, or null (reason shown). */
  function documentText() {
    const base = hooks.documentJson();
    if (!base) {
      $('sens-form-error').textContent = 'The optimisation form above has an error: correct it first.';
      return null;
    }
    const doc = JSON.parse(base);
    const s = { ...(doc.sensitivity || {}) };
    for (const [key, id] of [['points', 'sens-points'], ['samples', 'sens-samples'], ['bootstrap', 'sens-bootstrap'], ['confirm', 'sens-confirm']]) {
      const v = input(id).value.trim();
      if (v !== '') s[key] = Number(v);
    }
    s.distribution = /** @type {HTMLSelectElement} */ ($('sens-distribution')).value;
    const pct = input('sens-tolerance').value.trim();
    if (pct !== '') {
      s.tolerances = doc.variables.map((/** @type {any} */ v) => ({ parameter: v.parameter, plus_minus: (Number(pct) / 100) * (v.upper - v.lower) }));
    }
    const best = hooks.bestDesign();
    const inside = (/** @type {number[]} */ x) => x.length === doc.variables.length && x.every((v, i) => v >= doc.variables[i].lower && v <= doc.variables[i].upper);
    if (best && inside(best.x)) s.design = best.x;
    else delete s.design;
    doc.sensitivity = s;
    return JSON.stringify(doc);
  }

  function validate() {
    $('sens-form-error').textContent = '';
    const text = documentText();
    state.json = null;
    if (text) {
      try {
        const v = wasm.validateSensitivity(text);
        state.json = text;
        for (const [key, id] of [['points', 'sens-points'], ['samples', 'sens-samples'], ['bootstrap', 'sens-bootstrap'], ['confirm', 'sens-confirm']]) input(id).placeholder = String(/** @type {any} */ (v)[key]);
        const best = v.design ? 'the best design of the last run' : 'the best point of the Latin hypercube';
        $('sens-plan').textContent = `${v.true_evaluations} true evaluations (${v.points} for the model, 2 nominal, ${2 * v.confirm} confirming) and ${v.surrogate_evaluations} on the model; tolerances of the initial design and of ${best}.`;
      } catch (e) {
        $('sens-form-error').textContent = describe(e).text;
      }
    }
    runButton.disabled = state.running || !state.json;
    return state.json;
  }

  function run() {
    const json = validate();
    if (!json || state.running) return;
    const id = ++state.runId;
    state.running = true;
    runButton.disabled = true;
    cancelButton.disabled = false;
    progress.value = 0;
    setStatus('Running: true evaluations, Kriging fit, Sobol indices, tolerances…');
    pool.run([{ type: 'optimisation.sensitivity', json }], {
      size: 1,
      onReply(msg) {
        if (id !== state.runId) return;
        if (msg.type === 'progress') progress.value = msg.total ? msg.done / msg.total : 0;
        else if (msg.type === 'sensitivity-result') {
          state.result = msg.result;
          setStatus(`Done in ${(msg.elapsedMs / 1000).toFixed(1)} s.`);
        }
      },
    }).then(() => {
      pool.close();
      if (id !== state.runId) return;
      state.running = false;
      cancelButton.disabled = true;
      progress.value = 1;
      validate();
      redraw();
    }, (e) => {
      if (e instanceof Cancelled || id !== state.runId) return;
      state.running = false;
      cancelButton.disabled = true;
      validate();
      setStatus(`${describe(e).text}${state.result ? '; the previous result is still shown.' : ''}`, true);
    });
  }

  function cancel() {
    if (!state.running) return;
    state.runId++;
    pool.cancel();
    state.running = false;
    cancelButton.disabled = true;
    progress.value = 0;
    validate();
    setStatus(state.result ? 'Cancelled; the previous result is still shown.' : 'Cancelled.');
  }

  function indicesTable(/** @type {any} */ r) {
    const t = $('sens-indices');
    t.replaceChildren();
    const head = t.createTHead().insertRow();
    for (const h of ['variable', '', 'first order S_i', '95 % interval', 'total ST_i', '95 % interval']) {
      const th = document.createElement('th');
      th.scope = 'col';
      th.textContent = h;
      head.append(th);
    }
    const body = t.createTBody();
    r.variables.forEach((/** @type {string} */ v, /** @type {number} */ i) => {
      const row = body.insertRow();
      const fo = r.first_order[i];
      const to = r.total[i];
      for (const text of [v, shortName(v), f3(fo.value), `${f3(fo.low)} … ${f3(fo.high)}`, f3(to.value), `${f3(to.low)} … ${f3(to.high)}`]) row.insertCell().textContent = text;
    });
  }

  function toleranceTable(/** @type {any} */ r) {
    const t = $('sens-tolerances');
    t.replaceChildren();
    const head = t.createTHead().insertRow();
    for (const h of ['design', 'nominal Y_r true / model (dB)', 'model: mean ± std (dB)', 'model: 5 % … 95 % (dB)', 'true at the first samples: mean ± std (dB)', 'RMS true − model (dB)']) {
      const th = document.createElement('th');
      th.scope = 'col';
      th.textContent = h;
      head.append(th);
    }
    const body = t.createTBody();
    for (const d of r.tolerances.designs) {
      const row = body.insertRow();
      const c = d.confirm_true;
      const cells = [
        `${d.name} (${d.source})`,
        `${db(d.nominal_true_db)} / ${db(d.nominal_predicted_db)}`,
        `${db(d.surrogate.mean)} ± ${d.surrogate.std.toFixed(3)}`,
        `${db(d.surrogate.p05)} … ${db(d.surrogate.p95)}`,
        c ? `${db(c.mean)} ± ${c.std.toFixed(3)} (${c.samples})` : '–',
        d.confirm_rmse === null ? '–' : d.confirm_rmse.toFixed(3),
      ];
      for (const text of cells) row.insertCell().textContent = text;
    }
    const pct = r.tolerances.distribution === 'normal' ? 'normal, σ = tolerance / 3' : 'uniform on ± tolerance';
    $('sens-tol-note').textContent = `${pct}; ${r.tolerances.designs[0].surrogate.samples} samples per design on the model`;
  }

  function summary(/** @type {any} */ r) {
    const parts = [`Y_r over the box: mean ${db(r.mean_db)} dB, std ${r.std_db.toFixed(3)} dB on the model (${r.surrogate.points} true points, leave-one-out RMSE ${r.surrogate.loo_rmse.toFixed(3)} dB).`];
    /** @type {Record<string, string>} */
    const words = { mass: 'masses', backlash: 'backlashes', drag_force: 'drag forces', restitution: 'restitutions', amplitude: 'amplitudes' };
    const kinds = r.groups.map((/** @type {any} */ g) => `${words[g.kind] || g.kind} S ${f3(g.first_order.value)} (${f3(g.first_order.low)} … ${f3(g.first_order.high)}), ST ${f3(g.total.value)}`);
    if (kinds.length) parts.push(`Each kind taken together: ${kinds.join('; ')}.`);
    $('sens-summary').textContent = parts.join(' ');
  }

  function chartData() {
    const r = state.result;
    return { variables: r.variables, first_order: r.first_order, total: r.total, level: r.level };
  }

  function redraw() {
    const r = state.result;
    $('sens-csv').toggleAttribute('disabled', !r);
    $('sens-json').toggleAttribute('disabled', !r);
    if (!r) return;
    indicesTable(r);
    toleranceTable(r);
    summary(r);
    if (!hooks.visible()) return;
    const c = /** @type {HTMLCanvasElement} */ ($('opt-sens'));
    $('opt-sens-placeholder').hidden = true;
    fitCanvas(c, 0.42, 320, 480);
    try {
      paint(c, (canvas, ratio, o) => wasm.drawSensitivity(canvas, chartData(), ratio, o));
    } catch (e) {
      unpaint(c);
      setStatus(`Cannot draw the chart: ${errorText(e)}`, true);
    }
  }

  function exportCsv() {
    const r = state.result;
    if (!r) return;
    const rows = r.variables.map((/** @type {string} */ v, /** @type {number} */ i) => [v, r.units[i], r.first_order[i].value, r.first_order[i].low, r.first_order[i].high, r.total[i].value, r.total[i].low, r.total[i].high]);
    download('sensitivity-indices.csv', 'text/csv', csvText(['variable', 'unit', 'first_order (-)', 'first_order_low (-)', 'first_order_high (-)', 'total (-)', 'total_low (-)', 'total_high (-)'], rows));
  }

  function exportJson() {
    if (!state.result) return;
    download('sensitivity-result.json', 'application/json', JSON.stringify({ document: state.json && JSON.parse(state.json), result: state.result }, null, 1));
  }

  input('sens-tolerance').value = String(DEFAULTS.tolerancePercent);
  $('sens-form').addEventListener('input', validate);
  $('sens-form').addEventListener('submit', (/** @type {Event} */ event) => {
    event.preventDefault();
    run();
  });
  cancelButton.addEventListener('click', cancel);
  for (const type of ['input', 'change']) $('opt-form').addEventListener(type, () => validate());
  ctx.onTab(() => {
    if (!state.running) validate();
    redraw();
  });
  let resizeTimer = 0;
  window.addEventListener('resize', () => {
    clearTimeout(resizeTimer);
    resizeTimer = window.setTimeout(redraw, 150);
  });
  // After the panel's init has loaded its preset (it runs on after this returns).
  window.setTimeout(validate, 0);
  $('sens-csv').addEventListener('click', exportCsv);
  $('sens-json').addEventListener('click', exportJson);

  return {
    /** Re-validates against the optimisation form's current document (call on its changes). */
    validate,
    redraw,
    /** @type {import('../shell.js').ChartSpec} */
    chart: {
      title: 'sensitivity chart',
      file: 'sensitivity-indices',
      svg: (/** @type {number} */ w, /** @type {number} */ h) => wasm.sensitivitySvg(chartData(), w, h),
      points: () => (state.result ? state.result.variables.flatMap((/** @type {string} */ v, /** @type {number} */ i) => [
        { x: i + 0.31, y: state.result.first_order[i].value, text: `${shortName(v)} (${v}): S_i ${f3(state.result.first_order[i].value)}` },
        { x: i + 0.68, y: state.result.total[i].value, text: `${shortName(v)} (${v}): ST_i ${f3(state.result.total[i].value)}` },
      ]) : []),
    },
  };
}
