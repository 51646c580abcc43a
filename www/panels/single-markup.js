// @ts-check
// The single panel's markup: the shell puts its action bar (Run, Cancel, progress, status; sticky) first in
// <main id="panel-single" class="tab-panel">, then the rest inside a <div class="layout panel-body"> (the grid).
import { excitationMarkup } from './excitation-markup.js';
export const markup = `
<div class="action-bar" id="run-bar" role="group" aria-label="Run the single-pair simulation">
  <div class="actions">
    <button type="submit" form="scenario-form" id="run" class="primary" disabled>Run</button>
    <button type="button" id="cancel" class="secondary" disabled>Cancel</button>
  </div>
  <progress id="progress" max="1" value="0" aria-label="Simulation progress"></progress>
  <p class="status" id="status" aria-live="polite">Loading…</p>
</div>
<form id="scenario-form" class="panel" novalidate autocomplete="off">
  <div class="field preset-field">
    <label for="preset">Preset</label>
    <select id="preset" aria-label="Preset scenario"></select>
  </div>
  <fieldset>
    <legend>Gear pair</legend>
    <div class="field" data-path="pair.driver_radius">
      <label for="driver_radius">Driver radius <span class="unit">mm</span></label>
      <input id="driver_radius" type="number" step="any" inputmode="decimal">
      <p class="field-error" id="driver_radius-error" aria-live="polite"></p>
    </div>
    <div class="field" data-path="pair.mass">
      <label for="mass">Idler mass <span class="unit">kg</span></label>
      <input id="mass" type="number" step="any" inputmode="decimal">
      <p class="field-error" id="mass-error" aria-live="polite"></p>
    </div>
    <div class="field" data-path="pair.backlash">
      <label for="backlash">Backlash <span class="unit">mm</span></label>
      <input id="backlash" type="number" step="any" inputmode="decimal">
      <p class="field-error" id="backlash-error" aria-live="polite"></p>
    </div>
    <div class="field" data-path="pair.restitution">
      <label for="restitution">Restitution <span class="unit">–</span></label>
      <input id="restitution" type="number" step="any" inputmode="decimal">
      <p class="field-error" id="restitution-error" aria-live="polite"></p>
    </div>
    <div class="field" data-path="pair.drag_force">
      <label for="drag_force">Drag force <span class="unit">N</span></label>
      <input id="drag_force" type="number" step="any" inputmode="decimal">
      <p class="field-error" id="drag_force-error" aria-live="polite"></p>
    </div>
  </fieldset>

  ${excitationMarkup({ prefix: '', legend: 'Excitation', tableLabel: "Harmonics of the driver's angular velocity", traceImport: true, engine: true })}

  <fieldset>
    <legend>Run</legend>
    <div class="row2">
      <div class="field" data-path="run.transient_periods">
        <label for="transient_periods">Transient periods <span class="unit">–</span></label>
        <input id="transient_periods" type="number" step="1" min="0" inputmode="numeric">
        <p class="field-error" id="transient_periods-error" aria-live="polite"></p>
      </div>
      <div class="field" data-path="run.record_periods">
        <label for="record_periods">Recorded periods <span class="unit">–</span></label>
        <input id="record_periods" type="number" step="1" min="1" inputmode="numeric">
        <p class="field-error" id="record_periods-error" aria-live="polite"></p>
      </div>
    </div>
    <div class="field">
      <label for="chart_periods">Periods drawn <span class="unit">–</span></label>
      <input id="chart_periods" type="number" step="1" min="1" max="50" value="3" inputmode="numeric">
      <p class="field-error" id="chart_periods-error" aria-live="polite"></p>
    </div>
  </fieldset>

  <p class="form-error" id="form-error" aria-live="polite"></p>
  <p class="hint work-limit" id="limits" aria-live="polite" hidden></p>
</form>

<section class="results">
  <div class="panel chart-panel">
    <h2>Time response</h2>
    <div class="chart-box">
      <canvas id="chart" width="900" height="450" aria-label="Time response chart: idler displacement between the two flanks of the driving tooth, with impacts"></canvas>
      <p class="chart-placeholder" id="chart-placeholder"><span>Press <strong>Run</strong> to simulate the scenario.</span></p>
    </div>
  </div>
  <div class="panel">
    <h2>Summary <span class="muted" id="summary-note"></span></h2>
    <dl class="summary" id="summary">
      <div><dt>Impacts per period</dt><dd id="sum-ipp">–</dd></div>
      <div><dt>Largest impact intensity</dt><dd id="sum-max">–</dd></div>
      <div><dt>Motion</dt><dd id="sum-period">–</dd></div>
      <div><dt>Sticking intervals</dt><dd id="sum-sticks">–</dd></div>
    </dl>
    <h3 class="sub-h">Motion type <span class="muted" id="motion-note"></span></h3>
    <dl class="summary" id="motion">
      <div><dt>Class</dt><dd id="mo-class">–</dd></div>
      <div><dt>Period n <span class="unit">(excitation periods)</span></dt><dd id="mo-period">–</dd></div>
      <div><dt>Impacts per period, flank 0 / flank 1</dt><dd id="mo-flanks">–</dd></div>
      <div><dt>Largest Lyapunov exponent</dt><dd id="mo-lyap">–</dd></div>
    </dl>
    <h3 class="sub-h">Rattle metrics <span class="muted">over the recorded window; the power includes the chatter tails</span></h3>
    <table class="peaks metrics" id="metrics" aria-label="Rattle metrics of the last run">
      <thead><tr><th scope="col">Metric</th><th scope="col">Value</th><th scope="col">Unit</th></tr></thead>
      <tbody>
        <tr><th scope="row">Impact rate</th><td id="me-rate">–</td><td>1/s</td></tr>
        <tr><th scope="row">RMS impact intensity</th><td id="me-rms">–</td><td>N·s</td></tr>
        <tr><th scope="row">Largest impact intensity</th><td id="me-max">–</td><td>N·s</td></tr>
        <tr><th scope="row">Dissipated impact power</th><td id="me-power">–</td><td>mW</td></tr>
        <tr><th scope="row">of it in chatter tails</th><td id="me-tail">–</td><td>mW</td></tr>
      </tbody>
    </table>
    <div class="actions exports" role="group" aria-label="Export the last result">
      <button type="button" id="single-impacts-csv" class="secondary small">Impacts (CSV)</button>
      <button type="button" id="single-series-csv" class="secondary small">Time series (CSV)</button>
      <button type="button" id="single-spectrum-csv" class="secondary small">Spectrum (CSV)</button>
      <button type="button" id="single-json" class="secondary small">Result (JSON)</button>
    </div>
    <details>
      <summary>Scenario JSON (SI units)</summary>
      <pre id="scenario-json"></pre>
    </details>
  </div>
  <div class="panel chart-panel">
    <h2>Phase map
      <select id="phase-coords" aria-label="Phase-map plane" class="inline-select">
        <option value="gap">gap z, ż (relative to the driver)</option>
        <option value="idler">idler x, ẋ (absolute)</option>
      </select>
    </h2>
    <div class="chart-box">
      <canvas id="phase-chart" class="chart" width="900" height="420" aria-label="Phase map of the recorded motion with the states at t = kT"></canvas>
      <p class="chart-placeholder" data-placeholder><span>Run to see the phase map.</span></p>
    </div>
  </div>
  <div class="panel chart-panel">
    <h2>Poincaré map <span class="muted">state at t = kT, and every impact's phase and approach speed</span></h2>
    <div class="chart-box">
      <canvas id="poincare-chart" class="chart" width="900" height="380" aria-label="Poincaré section and impact map"></canvas>
      <p class="chart-placeholder" data-placeholder><span>Run to see the Poincaré and impact maps.</span></p>
    </div>
  </div>
  <div class="panel chart-panel">
    <h2>Spectrum
      <select id="spectrum-signal" aria-label="Spectrum signal" class="inline-select">
        <option value="displacement">idler displacement x (mm)</option>
        <option value="velocity">idler velocity ẋ (mm/s)</option>
      </select>
      <select id="spectrum-scale" aria-label="Spectrum amplitude axis" class="inline-select">
        <option value="linear">linear</option>
        <option value="db">dB</option>
        <option value="log">log</option>
      </select>
      <select id="spectrum-window" aria-label="Spectrum window function" class="inline-select" title="Window function (amplitude-corrected: a line on a bin keeps its height)">
        <option value="rectangular">Rectangular</option>
        <option value="hann">Hann</option>
        <option value="flat_top">Flat-top</option>
      </select>
    </h2>
    <div class="chart-box">
      <canvas id="spectrum-chart" class="chart" width="900" height="380" aria-label="Amplitude spectrum of the idler motion"></canvas>
      <p class="chart-placeholder" data-placeholder><span>Run to see the spectrum.</span></p>
    </div>
    <p class="hint" id="spectrum-note"></p>
    <table class="peaks" aria-label="Dominant spectral lines">
      <thead><tr><th scope="col">#</th><th scope="col">Frequency <span class="unit">Hz</span></th><th scope="col">Order <span class="unit">× 1/T</span></th><th scope="col">Amplitude <span class="unit" id="peaks-unit">mm</span></th></tr></thead>
      <tbody id="peaks"></tbody>
    </table>
  </div>
</section>
`;
