// @ts-check
// The excitation fieldset shared by the single-pair and gearbox markups (the rows of its harmonics
// table are built by www/lib/harmonics.js). Pure text, importing only pure text (the engine form's
// markup): the panel declaration imports the markups, and the unit table imports the declaration.
import { engineMarkup } from './engine-markup.js';

/**
 * The markup of an excitation fieldset: its legend, the base period field (ms) and the harmonics
 * table with its error line and "Add harmonic" button. Element ids start with `prefix`
 * (`${prefix}period`, `${prefix}harmonics`, `${prefix}add-harmonic`, …), so one page holds
 * several excitation forms. With `traceImport`, a mount point `${prefix}trace-import` after the
 * table, where www/panels/trace.js builds the "From a measured trace" import; with `engine`, the
 * engine-order form follows (www/panels/engine.js).
 * @param {{ prefix: string, legend: string, tableLabel: string, traceImport?: boolean, engine?: boolean }} o
 */
export function excitationMarkup({ prefix, legend, tableLabel, traceImport = false, engine = false }) {
  return `<fieldset>
      <legend>${legend}</legend>
      <div class="field" data-path="excitation.period">
        <label for="${prefix}period">Base period <span class="unit">ms</span></label>
        <input id="${prefix}period" type="number" step="any" inputmode="decimal">
        <p class="field-error" id="${prefix}period-error" aria-live="polite"></p>
      </div>
      <table class="harmonics" aria-label="${tableLabel}">
        <thead>
          <tr>
            <th scope="col">Order <span class="unit">–</span></th>
            <th scope="col">Amplitude <span class="unit">rad/s</span></th>
            <th scope="col">Phase <span class="unit">rad</span></th>
            <th scope="col"><span class="sr-only">Remove</span></th>
          </tr>
        </thead>
        <tbody id="${prefix}harmonics"></tbody>
      </table>
      <p class="field-error" id="${prefix}harmonics-error" aria-live="polite"></p>
      <button type="button" id="${prefix}add-harmonic" class="secondary">Add harmonic</button>
      ${traceImport ? `<div id="${prefix}trace-import"></div>` : ''}
      ${engine ? engineMarkup(prefix) : ''}
    </fieldset>`;
}
