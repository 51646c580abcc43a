// @ts-check
// "From a measured trace": the single-pair excitation's import of a measured input-shaft speed
// (or angle) trace. A CSV file (or pasted text) with a header `t_s` and `omega_rad_per_s` or
// `angle_rad`, the base period (ms) or an engine speed (rpm, strokes), a threshold (% of the
// largest harmonic) and the largest order go to the core's `harmonicsFromTrace` on the main thread
// (it takes milliseconds for a bench trace; the core bounds the samples); the result shows the
// trace with its reconstruction overlaid (`drawTrace`), the harmonic table and the residual, and
// "Use these harmonics" hands the period and the harmonics to the excitation form. Errors are
// restated from their structured detail (a CSV error names its line and column).
import { wasm } from '../lib/wasm.js';
import { describe } from '../lib/messages.js';
import { fitCanvas, paint } from '../lib/charts.js';
import { fmt, fmtValue } from '../lib/format.js';

/** @typedef {import('../../packaging/node/rattlelab').TraceHarmonics} TraceHarmonics */

/** The option names of `harmonicsFromTrace` in the form's words (its errors name them). */
const OPTION_LABELS = {
  'options.period': 'Trace base period',
  'options.rpm': 'Engine speed',
  'options.strokes': 'Strokes',
  'options.threshold': 'Threshold',
  'options.minAmplitude': 'Smallest amplitude',
  'options.maxOrder': 'Largest order',
};

/** The markup of the import, built into its mount point (ids start with `trace-`). */
function markup() {
  return `<details class="trace-import" id="trace-details">
      <summary>From a measured trace</summary>
      <p class="hint">A CSV with a header line: <code>t_s</code> and <code>omega_rad_per_s</code>
        (or <code>angle_rad</code>, differentiated by its cubic spline); other columns are ignored,
        the sampling may be uneven.</p>
      <div class="field">
        <label for="trace-file">Trace file <span class="unit">CSV</span></label>
        <input id="trace-file" type="file" accept=".csv,.txt,text/csv,text/plain">
      </div>
      <div class="field">
        <label for="trace-text">or paste it</label>
        <textarea id="trace-text" rows="4" spellcheck="false" placeholder="t_s,omega_rad_per_s"></textarea>
      </div>
      <div class="row2">
        <div class="field">
          <label for="trace-basis">Period from</label>
          <select id="trace-basis">
            <option value="period">a base period</option>
            <option value="rpm">an engine speed</option>
          </select>
        </div>
        <div class="field" id="trace-period-field">
          <label for="trace-period">Trace base period <span class="unit">ms</span></label>
          <input id="trace-period" type="number" step="any" inputmode="decimal" value="80">
        </div>
        <div class="field" id="trace-rpm-field" hidden>
          <label for="trace-rpm">Engine speed <span class="unit">rpm</span></label>
          <input id="trace-rpm" type="number" step="any" inputmode="decimal" value="1500">
        </div>
        <div class="field" id="trace-strokes-field" hidden>
          <label for="trace-strokes">Strokes</label>
          <select id="trace-strokes"><option value="4">4 (T = 120 / rpm)</option><option value="2">2 (T = 60 / rpm)</option></select>
        </div>
      </div>
      <div class="row2">
        <div class="field">
          <label for="trace-threshold">Threshold <span class="unit">% of the largest</span></label>
          <input id="trace-threshold" type="number" step="any" min="0" max="100" inputmode="decimal" value="1">
        </div>
        <div class="field">
          <label for="trace-max-order">Largest order <span class="unit">–</span></label>
          <input id="trace-max-order" type="number" step="1" min="1" inputmode="numeric" value="32">
        </div>
      </div>
      <button type="button" id="trace-analyse" class="secondary">Analyse the trace</button>
      <p class="trace-error" id="trace-error" role="alert" aria-live="polite"></p>
      <div id="trace-result" hidden>
        <canvas id="trace-chart" class="chart" role="img" aria-label="The measured angular velocity and its reconstruction from the harmonics, against time"></canvas>
        <p id="trace-summary"></p>
        <table class="harmonics" id="trace-table" aria-label="Harmonics of the trace">
          <thead><tr>
            <th scope="col">Order <span class="unit">–</span></th>
            <th scope="col">Amplitude <span class="unit">rad/s</span></th>
            <th scope="col">Phase <span class="unit">rad</span></th>
          </tr></thead>
          <tbody></tbody>
        </table>
        <button type="button" id="trace-use">Use these harmonics</button>
      </div>
    </details>`;
}

/**
 * Builds the import into `mount` and wires it.
 * @param {object} o
 * @param {HTMLElement} o.mount
 * @param {(period: number, harmonics: { order: number, amplitude: number, phase: number }[]) => void} o.onUse
 *        receives the base period (s) and the kept harmonics
 */
export function initTraceImport({ mount, onUse }) {
  mount.innerHTML = markup();
  const q = (/** @type {string} */ id) => /** @type {any} */ (mount.querySelector(`#${id}`));
  // The import is not part of the scenario: its typing does not revalidate the form, and Enter
  // in its fields analyses the trace instead of running the scenario.
  mount.addEventListener('input', (e) => e.stopPropagation());
  mount.addEventListener('change', (e) => e.stopPropagation());
  mount.addEventListener('keydown', (e) => {
    if (e.key === 'Enter' && /** @type {HTMLElement} */ (e.target).tagName === 'INPUT') {
      e.preventDefault();
      analyse();
    }
  });
  /** @type {TraceHarmonics | null} */
  let last = null;

  const basis = q('trace-basis');
  basis.addEventListener('change', () => {
    const rpm = basis.value === 'rpm';
    q('trace-period-field').hidden = rpm;
    q('trace-rpm-field').hidden = !rpm;
    q('trace-strokes-field').hidden = !rpm;
  });
  q('trace-file').addEventListener('change', async () => {
    const file = q('trace-file').files?.[0];
    if (!file) return;
    q('trace-text').value = await file.text();
    analyse();
  });
  q('trace-analyse').addEventListener('click', analyse);
  q('trace-use').addEventListener('click', () => {
    if (last) onUse(last.period, last.harmonics.map((h) => ({ order: h.order, amplitude: h.amplitude, phase: h.phase })));
  });
  window.addEventListener('resize', () => { if (last) draw(last); });

  /** A number field, or an error naming its label. */
  function number(/** @type {string} */ id, /** @type {string} */ label) {
    const text = String(q(id).value).trim();
    const v = Number(text);
    if (text === '' || !Number.isFinite(v)) throw new Error(`${label}: enter a number`);
    return v;
  }

  /** The options the form says (SI: the period in s, the threshold as a fraction). */
  function options() {
    /** @type {import('../../packaging/node/rattlelab').TraceOptions} */
    const o = {
      threshold: number('trace-threshold', 'Threshold') / 100,
      maxOrder: number('trace-max-order', 'Largest order'),
    };
    if (basis.value === 'rpm') {
      o.rpm = number('trace-rpm', 'Engine speed');
      o.strokes = Number(q('trace-strokes').value);
    } else {
      o.period = number('trace-period', 'Trace base period') / 1e3;
    }
    return o;
  }

  function showError(/** @type {string} */ text) {
    q('trace-error').textContent = text;
  }

  function analyse() {
    showError('');
    const text = String(q('trace-text').value);
    if (text.trim() === '') {
      showError('Choose a trace file or paste its CSV first');
      return;
    }
    try {
      last = wasm.harmonicsFromTrace(text, options());
    } catch (e) {
      last = null;
      q('trace-result').hidden = true;
      const d = describe(e, { labelOf: (p) => /** @type {Record<string, string>} */ (OPTION_LABELS)[p] });
      // A CSV error's path names its line and column ("line 12, column omega_rad_per_s").
      showError(d.detail ? `${d.text[0].toUpperCase()}${d.text.slice(1)}` : d.text);
      return;
    }
    show(last);
  }

  function show(/** @type {TraceHarmonics} */ r) {
    q('trace-result').hidden = false;
    const body = q('trace-table').tBodies[0];
    body.replaceChildren();
    for (const h of r.harmonics) {
      const tr = document.createElement('tr');
      for (const v of [String(h.order), fmt(h.amplitude, 6), fmt(h.phase, 6)]) {
        const td = document.createElement('td');
        td.textContent = v;
        tr.appendChild(td);
      }
      body.appendChild(tr);
    }
    const what = r.input === 'angle' ? 'angle (differentiated)' : 'speed';
    q('trace-summary').textContent =
      `T = ${fmt(r.period * 1e3, 6)} ms; ${r.samples} samples of ${what}, ${r.periods_used} whole periods analysed, ` +
      `orders 1 to ${r.max_order}; mean ${fmtValue(r.mean_rad_per_s)} rad/s; ${r.harmonics.length} harmonics kept; ` +
      `residual ${fmtValue(r.residual_rms)} rad/s RMS (${fmtValue(100 * r.residual_fraction)} % of the fluctuation).`;
    q('trace-use').disabled = r.harmonics.length === 0;
    draw(r);
  }

  function draw(/** @type {TraceHarmonics} */ r) {
    const canvas = q('trace-chart');
    fitCanvas(canvas, 0.75, 220, 420);
    try {
      paint(canvas, (c, ratio, o) => wasm.drawTrace(c, r, ratio, o));
    } catch (e) {
      showError(describe(e).text);
    }
  }
}
