// @ts-check
// The engine-order form of the single-pair excitation (markup: www/panels/engine-markup.js):
// engine speed, cylinders, strokes and orders with amplitudes in rad/s or % of the mean speed.
// "Build harmonics" converts it with the core's own rule (validateScenario of a scenario whose
// excitation is `{ engine }`, on a fixed valid probe pair, so every error is the engine's and
// names its field) and hands the period and harmonics to the panel, which fills its form. The
// panel keeps the engine in its scenario (`excitation.engine`, beside the harmonics it gave)
// for as long as its period and harmonics are still the ones built: the scenario keeps both.
import { wasm } from '../lib/wasm.js';
import { $ } from '../lib/dom.js';
import { errorText } from '../lib/messages.js';

/** @typedef {import('../../packaging/node/rattlelab').EngineDocument} EngineDocument */
/** @typedef {{ period: number, harmonics: { order: number, amplitude: number, phase: number }[] }} Built */

/** A pair and run that validate with any excitation the engine can give: errors are the engine's. */
const PROBE = {
  pair: { driver_radius: 0.01415, mass: 0.3508, backlash: 0.0003, restitution: 0.65, drag_force: 0.7 },
  run: { transient_periods: 0, record_periods: 1 },
};

/** The path of an engine error without its document prefix: `orders[0].order`. */
const shortPath = (/** @type {string} */ text) => text.replace(/excitation\.engine\./g, '');

/**
 * The engine form with ids `${prefix}engine-…`; `onBuilt(built)` receives the period (s) and the
 * harmonics (SI) the engine gives.
 * @param {{ prefix: string, onBuilt: (built: Built) => void }} o
 */
export function engineForm({ prefix, onBuilt }) {
  const id = (/** @type {string} */ k) => `${prefix}engine-${k}`;
  const body = /** @type {HTMLTableSectionElement} */ ($(id('orders')));
  /** @type {{ engine: EngineDocument, built: Built } | null} */
  let kept = null;

  function addOrder(/** @type {{ order: number, amplitude?: number, amplitude_percent?: number, phase?: number }} */ o) {
    const tr = document.createElement('tr');
    const cell = (/** @type {HTMLElement} */ el) => {
      const td = document.createElement('td');
      td.appendChild(el);
      tr.appendChild(td);
    };
    const number = (/** @type {string} */ key, /** @type {number} */ v, /** @type {string} */ label) => {
      const input = document.createElement('input');
      input.type = 'number';
      input.step = 'any';
      input.inputMode = 'decimal';
      input.dataset.key = key;
      input.value = String(v);
      input.setAttribute('aria-label', label);
      cell(input);
    };
    const percent = o.amplitude_percent !== undefined;
    number('order', o.order, 'Engine order (per revolution)');
    number('amplitude', percent ? /** @type {number} */ (o.amplitude_percent) : o.amplitude ?? 0, 'Order amplitude');
    const unit = document.createElement('select');
    unit.dataset.key = 'unit';
    unit.setAttribute('aria-label', 'Amplitude unit');
    unit.innerHTML = '<option value="rad/s">rad/s</option><option value="%">%</option>';
    unit.title = 'rad/s, or % of the mean speed 2π · rpm / 60';
    unit.value = percent ? '%' : 'rad/s';
    cell(unit);
    number('phase', o.phase ?? 0, 'Order phase (rad)');
    const remove = document.createElement('button');
    remove.type = 'button';
    remove.className = 'remove';
    remove.textContent = '×';
    remove.setAttribute('aria-label', 'Remove this order');
    remove.addEventListener('click', () => {
      if (body.rows.length > 1) tr.remove();
    });
    cell(remove);
    body.appendChild(tr);
  }

  /** The engine document the form says (numbers as typed; the core checks them). */
  function read() {
    const num = (/** @type {string} */ k) => Number(/** @type {HTMLInputElement} */ ($(id(k))).value);
    const orders = [...body.rows].map((tr) => {
      const v = (/** @type {string} */ k) => /** @type {HTMLInputElement} */ (tr.querySelector(`[data-key="${k}"]`)).value;
      const a = Number(v('amplitude'));
      return { order: Number(v('order')), ...(v('unit') === '%' ? { amplitude_percent: a } : { amplitude: a }), phase: Number(v('phase')) };
    });
    return { rpm: num('rpm'), cylinders: num('cylinders'), strokes: num('strokes'), orders };
  }

  /** Shows `engine` in the form (a loaded scenario's `excitation.engine`). */
  function show(/** @type {EngineDocument} */ engine) {
    /** @type {HTMLInputElement} */ ($(id('rpm'))).value = String(engine.rpm);
    /** @type {HTMLInputElement} */ ($(id('cylinders'))).value = String(engine.cylinders);
    /** @type {HTMLSelectElement} */ ($(id('strokes'))).value = String(engine.strokes ?? 4);
    body.replaceChildren();
    const firing = (engine.cylinders * 2) / (engine.strokes ?? 4);
    for (const o of engine.orders ?? [{ order: firing, amplitude: engine.firing_amplitude ?? 0 }]) addOrder(o);
  }

  function build() {
    $(id('error')).textContent = '';
    const engine = read();
    try {
      const n = wasm.validateScenario(JSON.stringify({ ...PROBE, excitation: { engine } }));
      const built = { period: n.excitation.period, harmonics: n.excitation.harmonics };
      kept = { engine: /** @type {EngineDocument} */ (n.excitation.engine), built };
      const orders = built.harmonics.map((h) => h.order).join(', ');
      $(id('note')).textContent = `Built: T = ${(built.period * 1e3).toPrecision(6)} ms, harmonic order${built.harmonics.length > 1 ? 's' : ''} ${orders} of the cycle.`;
      onBuilt(built);
    } catch (e) {
      kept = null;
      $(id('error')).textContent = shortPath(errorText(e));
    }
  }

  addOrder({ order: 2, amplitude: 3 });
  $(id('add')).addEventListener('click', () => addOrder({ order: body.rows.length + 1, amplitude: 0 }));
  $(id('build')).addEventListener('click', build);

  return {
    /**
     * The engine to keep in a scenario whose excitation is `x` (SI): the built engine while
     * `x` still has the period and harmonics it gave, else null.
     * @param {{ period: number, harmonics: { order: number, amplitude: number, phase?: number }[] }} x
     */
    engineFor(x) {
      if (!kept) return null;
      const b = kept.built;
      const same = x.period === b.period && x.harmonics.length === b.harmonics.length
        && x.harmonics.every((h, k) => h.order === b.harmonics[k].order && h.amplitude === b.harmonics[k].amplitude && (h.phase ?? 0) === b.harmonics[k].phase);
      return same ? kept.engine : null;
    },
    /** Takes a loaded (normalised) scenario's excitation: its engine, if any, is shown and kept. */
    fill(/** @type {{ period: number, harmonics: Built['harmonics'], engine?: EngineDocument }} */ x) {
      kept = x.engine ? { engine: x.engine, built: { period: x.period, harmonics: x.harmonics } } : null;
      if (x.engine) show(x.engine);
    },
  };
}
