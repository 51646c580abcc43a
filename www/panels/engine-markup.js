// @ts-check
// The engine-order form inside an excitation fieldset (single pair): engine speed, cylinders,
// strokes and the speed fluctuation by engine order (rad/s or % of the mean speed), with
// "Build harmonics". Pure text and imports nothing, like www/panels/excitation-markup.js; its
// behaviour is www/panels/engine.js.
/**
 * The markup of the engine form; element ids start with `${prefix}engine-`.
 * @param {string} prefix
 */
export function engineMarkup(prefix) {
  const p = `${prefix}engine-`;
  return `<details class="engine-form" id="${p}form">
        <summary>Build from engine orders</summary>
        <div class="row2">
          <div class="field">
            <label for="${p}rpm">Engine speed <span class="unit">rpm</span></label>
            <input id="${p}rpm" type="number" step="any" min="0" inputmode="decimal" value="1500">
          </div>
          <div class="field">
            <label for="${p}cylinders">Cylinders <span class="unit">–</span></label>
            <input id="${p}cylinders" type="number" step="1" min="1" inputmode="numeric" value="4">
          </div>
        </div>
        <div class="field">
          <label for="${p}strokes">Strokes <span class="unit">per cycle</span></label>
          <select id="${p}strokes"><option value="4">4 (cycle of 2 revolutions)</option><option value="2">2 (cycle of 1 revolution)</option></select>
        </div>
        <table class="harmonics" aria-label="Engine orders">
          <thead>
            <tr>
              <th scope="col">Order <span class="unit">/rev</span></th>
              <th scope="col">Amplitude</th>
              <th scope="col">Unit</th>
              <th scope="col">Phase <span class="unit">rad</span></th>
              <th scope="col"><span class="sr-only">Remove</span></th>
            </tr>
          </thead>
          <tbody id="${p}orders"></tbody>
        </table>
        <p class="field-error" id="${p}error" aria-live="polite"></p>
        <div class="actions">
          <button type="button" id="${p}add" class="secondary">Add order</button>
          <button type="button" id="${p}build" class="secondary">Build harmonics</button>
        </div>
        <p class="hint" id="${p}note" aria-live="polite">Base period: one cycle, T = 60 · (strokes / 2) / rpm; engine order o is harmonic o · strokes / 2; % is of the mean speed 2π · rpm / 60.</p>
      </details>`;
}
