// @ts-check
// The map panel's markup: the shell puts its action bar (Run, Cancel, progress, status; sticky) first in
// <main id="panel-map" class="tab-panel">, then the rest inside a <div class="an panel-body"> (the grid).
export const markup = `
<div class="action-bar" id="map-run-bar" role="group" aria-label="Run the regime map">
  <div class="actions">
    <button type="submit" form="map-form" id="map-run" class="primary" disabled>Run map</button>
    <button type="button" id="map-cancel" class="secondary" disabled>Cancel</button>
  </div>
  <progress id="map-progress" max="1" value="0" aria-label="Regime map progress"></progress>
  <p class="status" id="map-status" aria-live="polite">Loading…</p>
</div>
<form id="map-form" class="panel an-form" novalidate autocomplete="off">
  <div class="an-row">
    <fieldset>
      <legend>Base scenario</legend>
      <div class="field">
        <label for="map-base">Scenario</label>
        <select id="map-base" class="wide"></select>
      </div>
      <div class="row2">
        <div class="field"><label for="map-transient">Transient periods <span class="unit">–</span></label><input id="map-transient" type="number" step="1" min="0"></div>
        <div class="field"><label for="map-record">Recorded periods <span class="unit">–</span></label><input id="map-record" type="number" step="1" min="1"></div>
      </div>
      <p class="hint">Every cell starts cold (at rest on flank 0). The black line is the analytic rattle threshold Γ = max(−ÿ)/(F/m) = 1: below it an idler resting on a flank never leaves it.</p>
    </fieldset>
    <fieldset>
      <legend>Horizontal axis</legend>
      <div class="field"><label for="map-x-parameter">Parameter</label><select id="map-x-parameter" class="wide"></select></div>
      <div class="row3">
        <div class="field"><label for="map-x-from">From <span class="unit" data-unit="map-x"></span></label><input id="map-x-from" type="number" step="any"></div>
        <div class="field"><label for="map-x-to">To <span class="unit" data-unit="map-x"></span></label><input id="map-x-to" type="number" step="any"></div>
        <div class="field"><label for="map-x-steps">Values <span class="unit">–</span></label><input id="map-x-steps" type="number" step="1" min="1"></div>
      </div>
    </fieldset>
    <fieldset>
      <legend>Vertical axis</legend>
      <div class="field"><label for="map-y-parameter">Parameter</label><select id="map-y-parameter" class="wide"></select></div>
      <div class="row3">
        <div class="field"><label for="map-y-from">From <span class="unit" data-unit="map-y"></span></label><input id="map-y-from" type="number" step="any"></div>
        <div class="field"><label for="map-y-to">To <span class="unit" data-unit="map-y"></span></label><input id="map-y-to" type="number" step="any"></div>
        <div class="field"><label for="map-y-steps">Values <span class="unit">–</span></label><input id="map-y-steps" type="number" step="1" min="1"></div>
      </div>
    </fieldset>
    <fieldset>
      <legend>Run</legend>
      <p class="hint" id="map-plan"></p>
      <p class="form-error" id="map-error" aria-live="polite"></p>
      <p class="hint work-limit" id="map-limits" aria-live="polite" hidden></p>
    </fieldset>
  </div>
</form>
<section class="panel">
  <h2>Regime map
    <select id="map-metric" aria-label="Cell colour" class="inline-select">
      <option value="impacts">impacts per period</option>
      <option value="period">period n</option>
      <option value="lyapunov">largest Lyapunov exponent (1/period)</option>
      <option value="intensity">largest impact intensity |I| (N·s)</option>
    </select>
    <span class="spacer"></span>
    <button type="button" id="map-csv" class="secondary small" disabled>Export CSV</button>
    <button type="button" id="map-json" class="secondary small" disabled>Export JSON</button>
  </h2>
  <div class="chart-box">
    <canvas id="map-chart" class="chart" width="1100" height="560" aria-label="Regime map"></canvas>
    <p class="chart-placeholder" id="map-placeholder"><span>Press <strong>Run map</strong>: cells appear as the workers compute them.</span></p>
  </div>
</section>
`;
