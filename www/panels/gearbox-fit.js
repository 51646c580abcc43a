// @ts-check
// The gearbox panel's noise fit: k and L_basic fitted together (least squares in dB) to target
// totals per working speed, at the impacts of the last result (`fitGearboxNoise`, nothing is
// simulated again; docs/model.md section 4, "Fitting k and L_basic"). Shows the fitted constants,
// each speed's residual and the RMS, and can put the constants into the form.
import { wasm } from '../lib/wasm.js';
import { $, el } from '../lib/dom.js';
import { describe } from '../lib/messages.js';

/** The paper's five initial totals (dB), the default targets. */
export const PAPER_TOTALS = '75.49, 74.55, 77.41, 74.94, 75.91';

/**
 * @param {{ result: () => any, speedName: (e: number) => string, apply: (k: number, lBasic: number) => void }} hooks
 */
export function noiseFit(hooks) {
  const input = /** @type {HTMLInputElement} */ ($('gb-fit-targets'));
  const button = /** @type {HTMLButtonElement} */ ($('gb-fit'));
  const applyButton = /** @type {HTMLButtonElement} */ ($('gb-fit-apply'));
  const out = $('gb-fit-result');
  const error = $('gb-fit-error');
  input.value = PAPER_TOTALS;
  /** @type {any} */ let last = null;

  function reset() {
    last = null;
    out.replaceChildren();
    error.textContent = '';
    applyButton.disabled = true;
    button.disabled = !hooks.result();
  }

  function fit() {
    const result = hooks.result();
    if (!result) return;
    const targets = input.value.split(/[\s,;]+/).filter(Boolean).map(Number);
    error.textContent = '';
    try {
      last = wasm.fitGearboxNoise(result, targets);
    } catch (e) {
      last = null;
      out.replaceChildren();
      applyButton.disabled = true;
      const labelOf = (/** @type {string} */ p) => (p.startsWith('targets') ? `Target total${p.slice(7)}` : null);
      error.textContent = describe(e, { labelOf }).text;
      return;
    }
    render(last);
    applyButton.disabled = false;
  }

  function render(/** @type {any} */ fitted) {
    const f = fitted.noise_fit;
    const summary = el('p', 'gb-fit-constants',
      `k = ${f.k.toPrecision(5)} 1/(N·s), L_basic = ${f.l_basic.toFixed(2)} dB, RMS ${f.rms_db.toFixed(2)} dB; ` +
      `floor ${fitted.speeds[0].floor_db.toFixed(2)} dB`);
    summary.id = 'gb-fit-constants';
    const table = el('table', 'gb-fit-table');
    table.setAttribute('aria-label', 'Noise fit residuals per working speed');
    const head = el('tr');
    for (const h of ['Working speed', 'Target (dB)', 'Fitted total (dB)', 'Residual (dB)']) {
      const th = el('th', '', h);
      th.scope = 'col';
      head.append(th);
    }
    const thead = el('thead');
    thead.append(head);
    const tbody = el('tbody');
    fitted.speeds.forEach((/** @type {any} */ s, /** @type {number} */ e) => {
      const tr = el('tr');
      tr.id = `gb-fit-speed-${s.speed}`;
      const name = el('th', '', hooks.speedName(s.speed));
      name.scope = 'row';
      const r = f.residuals_db[e];
      tr.append(name, el('td', 'num', f.targets_db[e].toFixed(2)), el('td', 'num', f.totals_db[e].toFixed(2)),
        el('td', 'num residual', `${r >= 0 ? '+' : '−'}${Math.abs(r).toFixed(2)}`));
      tbody.append(tr);
    });
    table.append(thead, tbody);
    out.replaceChildren(summary, table);
  }

  button.addEventListener('click', fit);
  input.addEventListener('keydown', (/** @type {KeyboardEvent} */ ev) => {
    if (ev.key === 'Enter') {
      ev.preventDefault();
      fit();
    }
  });
  applyButton.addEventListener('click', () => {
    if (last) hooks.apply(last.noise_fit.k, last.noise_fit.l_basic);
  });
  reset();
  return { reset };
}
