// @ts-check
// The bifurcation panel's markup: the shell puts its action bar (Run, Cancel, progress, status; sticky) first in
// <main id="panel-bif" class="tab-panel">, then the rest inside a <div class="an panel-body"> (the grid).
export const markup = `
<div class="action-bar" id="bif-run-bar" role="group" aria-label="Run the sweep">
  <div class="actions">
    <button type="submit" form="bif-form" id="bif-run" class="primary" disabled>Run sweep</button>
    <button type="button" id="bif-cancel" class="secondary" disabled>Cancel</button>
  </div>
  <progress id="bif-progress" max="1" value="0" aria-label="Sweep progress"></progress>
  <p class="status" id="bif-status" aria-live="polite">Loading…</p>
</div>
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
<section class="panel" id="bif-orbits">
  <h2>Periodic orbits: continued branches
    <span class="spacer"></span>
    <button type="button" id="bif-cont-csv" class="secondary small" disabled>Export CSV</button>
    <button type="button" id="bif-cont-json" class="secondary small" disabled>Export JSON</button>
  </h2>
  <form id="bif-cont-form" class="an-row" novalidate autocomplete="off">
    <fieldset>
      <legend>Continue branches</legend>
      <p class="hint">Follows the period-n orbit of the diagram's scenario over the swept parameter's range, from the start value towards <em>From</em> and towards <em>To</em> (pseudo-arclength: stable and unstable orbits, round folds), and draws it over the diagram: stable solid, unstable dashed, bifurcations marked.</p>
      <div class="field"><label for="bif-cont-preset">Continuation preset</label>
        <select id="bif-cont-preset" class="wide" aria-label="Continuation preset"><option value="">(the diagram's sweep as it stands)</option></select></div>
      <div class="row2">
        <div class="field"><label for="bif-cont-period">Period n <span class="unit">–</span></label><input id="bif-cont-period" type="number" step="1" min="1" value="1"></div>
        <div class="field"><label for="bif-cont-start">Start at <span class="unit" data-unit="bif">mm</span></label><input id="bif-cont-start" type="number" step="any"></div>
      </div>
      <div class="row2">
        <div class="field"><label for="bif-cont-z">Starting guess z <span class="unit">mm</span></label><input id="bif-cont-z" type="number" step="any" placeholder="simulate"></div>
        <div class="field"><label for="bif-cont-zdot">Starting guess ż <span class="unit">mm/s</span></label><input id="bif-cont-zdot" type="number" step="any" placeholder="simulate"></div>
      </div>
      <p class="hint">The guess is the gap and its rate at the strobe t = 0 of the orbit at the start value; left blank, the shooting starts from the state a simulation of the scenario there settles to (an orbit that attracts).</p>
      <p class="field-error" id="bif-cont-error" aria-live="polite"></p>
      <div class="actions">
        <button type="submit" id="bif-cont-run" class="primary" disabled>Continue branches</button>
        <button type="button" id="bif-cont-cancel" class="secondary" disabled>Cancel</button>
      </div>
      <progress id="bif-cont-progress" max="1" value="0" aria-label="Continuation progress"></progress>
      <p class="status" id="bif-cont-status" aria-live="polite"></p>
    </fieldset>
    <fieldset>
      <legend>Bifurcations found</legend>
      <div class="table-scroll">
        <table class="gb-results orbit-list" id="bif-cont-list" aria-label="Bifurcations found">
          <thead><tr><th scope="col">kind</th><th scope="col">value</th><th scope="col">period n</th><th scope="col">multipliers μ₁, μ₂</th></tr></thead>
          <tbody></tbody>
        </table>
      </div>
      <p class="hint" id="bif-cont-summary"></p>
    </fieldset>
  </form>
</section>
<section class="panel">
  <h2>Floquet multipliers along the branches</h2>
  <div class="chart-box">
    <canvas id="bif-mult-chart" class="chart" width="900" height="460" aria-label="Floquet multipliers in the complex plane"></canvas>
    <p class="chart-placeholder" id="bif-mult-placeholder"><span>Press <strong>Continue branches</strong>: the multipliers of every orbit appear here.</span></p>
  </div>
</section>
<section class="panel" id="bif-basins">
  <h2>Basins of attraction
    <span class="spacer"></span>
    <button type="button" id="bif-basins-csv" class="secondary small" disabled>Export CSV</button>
    <button type="button" id="bif-basins-json" class="secondary small" disabled>Export JSON</button>
  </h2>
  <form id="bif-basins-form" class="an-row" novalidate autocomplete="off">
    <fieldset>
      <legend>Initial states</legend>
      <p class="hint">A grid of initial states (z₀, ż₀) of the diagram's scenario at one value of its parameter, each cell coloured by the attractor it settles on.</p>
      <div class="field"><label for="bif-basins-value">Parameter value <span class="unit" data-unit="bif">mm</span></label><input id="bif-basins-value" type="number" step="any"></div>
      <div class="row3">
        <div class="field"><label for="bif-basins-z-from">z₀ from <span class="unit">mm</span></label><input id="bif-basins-z-from" type="number" step="any"></div>
        <div class="field"><label for="bif-basins-z-to">z₀ to <span class="unit">mm</span></label><input id="bif-basins-z-to" type="number" step="any"></div>
        <div class="field"><label for="bif-basins-z-steps">z₀ steps <span class="unit">–</span></label><input id="bif-basins-z-steps" type="number" step="1" min="1"></div>
      </div>
      <div class="row3">
        <div class="field"><label for="bif-basins-v-from">ż₀ from <span class="unit">mm/s</span></label><input id="bif-basins-v-from" type="number" step="any"></div>
        <div class="field"><label for="bif-basins-v-to">ż₀ to <span class="unit">mm/s</span></label><input id="bif-basins-v-to" type="number" step="any"></div>
        <div class="field"><label for="bif-basins-v-steps">ż₀ steps <span class="unit">–</span></label><input id="bif-basins-v-steps" type="number" step="1" min="1"></div>
      </div>
      <p class="field-error" id="bif-basins-error" aria-live="polite"></p>
    </fieldset>
    <fieldset>
      <legend>Run</legend>
      <div class="row2">
        <div class="field"><label for="bif-basins-transient">Transient periods <span class="unit">–</span></label><input id="bif-basins-transient" type="number" step="1" min="0"></div>
        <div class="field"><label for="bif-basins-max-period">Largest period n <span class="unit">–</span></label><input id="bif-basins-max-period" type="number" step="1" min="1"></div>
      </div>
      <p class="hint" id="bif-basins-plan"></p>
      <div class="actions">
        <button type="submit" id="bif-basins-run" class="primary" disabled>Run basins</button>
        <button type="button" id="bif-basins-cancel" class="secondary" disabled>Cancel</button>
      </div>
      <progress id="bif-basins-progress" max="1" value="0" aria-label="Basins progress"></progress>
      <p class="status" id="bif-basins-status" aria-live="polite"></p>
    </fieldset>
  </form>
  <div class="chart-box">
    <canvas id="bif-basins-chart" class="chart" width="900" height="460" aria-label="Basins of attraction"></canvas>
    <p class="chart-placeholder" id="bif-basins-placeholder"><span>Press <strong>Run basins</strong>: rows of initial states appear as the workers compute them.</span></p>
  </div>
  <p class="hint" id="bif-basins-summary"></p>
</section>
`;
