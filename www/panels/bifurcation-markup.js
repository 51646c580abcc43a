// @ts-check
// The bifurcation panel's markup: the shell puts it inside <main id="panel-bif" class="an tab-panel">.
export const markup = `
<form id="bif-form" class="panel an-form" novalidate autocomplete="off">
  <div class="an-head">
    <div class="field preset-field">
      <label for="bif-preset">Sweep preset</label>
      <select id="bif-preset" aria-label="Sweep preset"></select>
    </div>
    <div class="gb-notes-box">
      <h2>What this preset reproduces of the paper, and what not</h2>
      <p class="gb-notes" id="bif-notes"></p>
    </div>
  </div>
  <div class="an-row">
    <fieldset>
      <legend>Swept parameter</legend>
      <div class="field">
        <label for="bif-parameter">Parameter</label>
        <select id="bif-parameter" class="wide"></select>
      </div>
      <div class="row3">
        <div class="field"><label for="bif-from">From <span class="unit" data-unit="bif">mm</span></label><input id="bif-from" type="number" step="any"></div>
        <div class="field"><label for="bif-to">To <span class="unit" data-unit="bif">mm</span></label><input id="bif-to" type="number" step="any"></div>
        <div class="field"><label for="bif-steps">Values <span class="unit">–</span></label><input id="bif-steps" type="number" step="1" min="1"></div>
      </div>
      <p class="field-error" id="bif-range-error" aria-live="polite"></p>
    </fieldset>
    <fieldset>
      <legend>Each value</legend>
      <div class="row2">
        <div class="field"><label for="bif-transient">Transient periods <span class="unit">–</span></label><input id="bif-transient" type="number" step="1" min="0"></div>
        <div class="field"><label for="bif-record">Recorded periods <span class="unit">–</span></label><input id="bif-record" type="number" step="1" min="1"></div>
      </div>
      <div class="row2">
        <div class="field"><label for="bif-start">Start</label>
          <select id="bif-start" class="wide"><option value="cold">cold (at rest on flank 0)</option><option value="continuation">continuation (previous value's end state)</option></select></div>
        <div class="field"><label for="bif-direction">Direction</label>
          <select id="bif-direction" class="wide"><option value="forward">forward (increasing)</option><option value="backward">backward (decreasing)</option><option value="both">both (hysteresis)</option></select></div>
      </div>
      <p class="field-error" id="bif-run-error" aria-live="polite"></p>
    </fieldset>
    <fieldset>
      <legend>Run</legend>
      <p class="hint" id="bif-plan"></p>
      <p class="form-error" id="bif-error" aria-live="polite"></p>
      <p class="hint work-limit" id="bif-limits" aria-live="polite" hidden></p>
      <div class="actions">
        <button type="submit" id="bif-run" class="primary" disabled>Run sweep</button>
        <button type="button" id="bif-cancel" class="secondary" disabled>Cancel</button>
      </div>
      <progress id="bif-progress" max="1" value="0" aria-label="Sweep progress"></progress>
      <p class="status" id="bif-status" aria-live="polite">Loading…</p>
    </fieldset>
  </div>
</form>
<section class="panel">
  <h2>Bifurcation diagram
    <select id="bif-quantity" aria-label="Vertical axis" class="inline-select">
      <option value="intensity">impact intensity I (N·s)</option>
      <option value="displacement">impact displacement X (mm)</option>
    </select>
    <select id="bif-colouring" aria-label="Point colours" class="inline-select">
      <option value="branch">colour by branch</option>
      <option value="motion">colour by motion class</option>
    </select>
    <span class="spacer"></span>
    <button type="button" id="bif-csv" class="secondary small" disabled>Export CSV</button>
    <button type="button" id="bif-json" class="secondary small" disabled>Export JSON</button>
  </h2>
  <div class="chart-box">
    <canvas id="bif-chart" class="chart" width="1100" height="520" aria-label="Bifurcation diagram"></canvas>
    <p class="chart-placeholder" id="bif-placeholder"><span>Press <strong>Run sweep</strong>: points appear as the workers compute them.</span></p>
  </div>
  <p class="hint" id="bif-summary"></p>
</section>
`;
