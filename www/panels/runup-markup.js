// @ts-check
// The Run-up panel's markup: the shell puts its action bar (Run, Cancel, progress, status; sticky) first in
// <main id="panel-runup" class="tab-panel">, then the rest inside a <div class="an panel-body"> (the grid).
export const markup = `
<div class="action-bar" id="runup-run-bar" role="group" aria-label="Run the run-up">
  <div class="actions">
    <button type="submit" form="runup-form" id="runup-run" class="primary" disabled>Run run-up</button>
    <button type="button" id="runup-cancel" class="secondary" disabled>Cancel</button>
  </div>
  <progress id="runup-progress" max="1" value="0" aria-label="Run-up progress"></progress>
  <p class="status" id="runup-status" aria-live="polite">Loading…</p>
</div>
<form id="runup-form" class="panel an-form" novalidate autocomplete="off">
  <div class="an-row">
    <fieldset>
      <legend>Run-up</legend>
      <div class="field">
        <label for="runup-preset">Preset</label>
        <select id="runup-preset" class="wide"></select>
      </div>
      <p class="hint" id="runup-notes" style="max-height: 7.5em; overflow-y: auto"></p>
      <div class="row3">
        <div class="field"><label for="runup-from">From <span class="unit">rpm</span></label><input id="runup-from" type="number" step="any"></div>
        <div class="field"><label for="runup-to">To <span class="unit">rpm</span></label><input id="runup-to" type="number" step="any"></div>
        <div class="field"><label for="runup-steps">Engine speeds <span class="unit">–</span></label><input id="runup-steps" type="number" step="1" min="1"></div>
      </div>
      <div class="row2">
        <div class="field"><label for="runup-cylinders">Cylinders <span class="unit">–</span></label><input id="runup-cylinders" type="number" step="1" min="1"></div>
        <div class="field"><label for="runup-strokes">Strokes <span class="unit">–</span></label><select id="runup-strokes"><option value="4">4</option><option value="2">2</option></select></div>
      </div>
    </fieldset>
    <fieldset>
      <legend>Engine orders</legend>
      <div class="table-scroll">
        <table class="harmonics orders" id="runup-orders">
          <thead><tr><th scope="col">Order <span class="unit">/rev</span></th><th scope="col">Amplitude</th><th scope="col">Unit</th><th></th></tr></thead>
          <tbody></tbody>
        </table>
      </div>
      <div class="actions"><button type="button" id="runup-add-order" class="secondary small">Add order</button></div>
      <p class="hint">An order loaded with an amplitude table over rpm keeps its table while its amplitude field is left empty.</p>
    </fieldset>
    <fieldset>
      <legend>Run</legend>
      <p class="hint" id="runup-plan"></p>
      <p class="form-error" id="runup-error" aria-live="polite"></p>
    </fieldset>
  </div>
</form>
<section class="panel">
  <h2>Metrics against engine speed
    <select id="runup-metric" aria-label="Metric" class="inline-select">
      <option value="power">dissipated impact power (mW)</option>
      <option value="impact_rate">impact rate (1/s)</option>
      <option value="rms_intensity">RMS impact intensity (N·s)</option>
      <option value="level">level / total (dB)</option>
    </select>
    <select id="runup-speed" aria-label="Working speed" class="inline-select"><option value="">every speed</option></select>
    <span class="spacer"></span>
    <button type="button" id="runup-csv" class="secondary small" disabled>Export CSV</button>
    <button type="button" id="runup-json" class="secondary small" disabled>Export JSON</button>
  </h2>
  <div class="chart-box">
    <canvas id="runup-chart" class="chart" width="1100" height="520" aria-label="Run-up metrics against engine speed"></canvas>
    <p class="chart-placeholder" id="runup-placeholder"><span>Press <strong>Run run-up</strong>: engine speeds appear as the workers compute them.</span></p>
  </div>
</section>
<section class="panel">
  <h2>Campbell diagram
    <select id="runup-scale" aria-label="Colour scale" class="inline-select">
      <option value="db">dB re max</option>
      <option value="linear">linear</option>
    </select>
  </h2>
  <div class="chart-box">
    <canvas id="runup-campbell" class="chart" width="1100" height="520" aria-label="Campbell diagram"></canvas>
  </div>
</section>
`;
