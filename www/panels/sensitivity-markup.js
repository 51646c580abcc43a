// @ts-check
// The sensitivity section of the Optimisation tab (www/panels/sensitivity.js): Sobol indices of
// Y_r per design variable on a Kriging model of true evaluations, and tolerance studies.
export const markup = `
<section class="panel" id="sens-section">
  <h2>Global sensitivity <span class="muted">Sobol indices of Y<sub>r</sub> on a Kriging model, with 95 % bootstrap intervals</span></h2>
  <p class="hint">Which design variables matter most over the bounds above? The tool evaluates Y<sub>r</sub> at a Latin hypercube of designs (true gearbox evaluations), fits a Kriging model to them and estimates on that model the first-order index S<sub>i</sub> (the share of Y<sub>r</sub>'s variance a variable explains alone; Saltelli 2010) and the total index ST<sub>i</sub> (including its interactions; Jansen 1999). Then it scatters the initial and the best design by the manufacturing tolerances and reports Y<sub>r</sub>'s spread on the model, checked by a few true evaluations.</p>
  <form id="sens-form" class="gb-row" novalidate autocomplete="off">
    <fieldset>
      <legend>Sample sizes</legend>
      <div class="field">
        <label for="sens-points">True evaluations for the Kriging model <span class="unit">–</span></label>
        <input id="sens-points" type="number" step="1" inputmode="numeric">
      </div>
      <div class="field">
        <label for="sens-samples">Sobol sample N <span class="unit">–</span></label>
        <input id="sens-samples" type="number" step="1" inputmode="numeric">
      </div>
      <div class="field">
        <label for="sens-bootstrap">Bootstrap resamples <span class="unit">–</span></label>
        <input id="sens-bootstrap" type="number" step="1" inputmode="numeric">
      </div>
    </fieldset>
    <fieldset>
      <legend>Tolerances</legend>
      <div class="field">
        <label for="sens-tolerance">Tolerance of every variable <span class="unit">% of its range</span></label>
        <input id="sens-tolerance" type="number" step="any" inputmode="decimal">
      </div>
      <div class="field">
        <label for="sens-distribution">Scatter</label>
        <select id="sens-distribution">
          <option value="uniform">uniform on ± tolerance</option>
          <option value="normal">normal, σ = tolerance / 3</option>
        </select>
      </div>
      <div class="field">
        <label for="sens-confirm">Confirming true evaluations per design <span class="unit">–</span></label>
        <input id="sens-confirm" type="number" step="1" inputmode="numeric">
      </div>
    </fieldset>
    <fieldset>
      <legend>Run</legend>
      <p class="hint" id="sens-plan"></p>
      <p class="form-error" id="sens-form-error" aria-live="polite"></p>
      <div class="actions">
        <button type="submit" id="sens-run" class="primary" disabled>Run sensitivity</button>
        <button type="button" id="sens-cancel" class="secondary" disabled>Cancel</button>
      </div>
      <progress id="sens-progress" max="1" value="0" aria-label="Sensitivity progress"></progress>
      <p class="status" id="sens-status" aria-live="polite"></p>
    </fieldset>
  </form>
  <div class="chart-box">
    <canvas id="opt-sens" class="chart" width="900" height="400" aria-label="Grouped bars: first-order and total Sobol index of each design variable, with bootstrap intervals as whiskers"></canvas>
    <p class="chart-placeholder" id="opt-sens-placeholder"><span>Press <strong>Run sensitivity</strong>: the indices of every design variable appear here.</span></p>
  </div>
  <p class="hint" id="sens-summary" aria-live="polite"></p>
  <div class="table-scroll">
    <table class="gb-results" id="sens-indices" aria-label="Sobol indices per design variable"></table>
  </div>
  <h3>Tolerances <span class="muted" id="sens-tol-note"></span></h3>
  <div class="table-scroll">
    <table class="gb-results" id="sens-tolerances" aria-label="Spread of Y_r under manufacturing scatter"></table>
  </div>
  <div class="actions">
    <button type="button" id="sens-csv" class="secondary" disabled>Export indices (CSV)</button>
    <button type="button" id="sens-json" class="secondary" disabled>Export result (JSON)</button>
  </div>
</section>
`;
