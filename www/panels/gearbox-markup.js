// @ts-check
// The gearbox panel's markup: the shell puts its action bar (Run, Cancel, progress, status; sticky) first in
// <main id="panel-gearbox" class="tab-panel">, then the rest inside a <div class="gb panel-body"> (the grid).
import { excitationMarkup } from './excitation-markup.js';
export const markup = `
<div class="action-bar" id="gb-run-bar" role="group" aria-label="Run the gearbox">
  <div class="actions">
    <button type="submit" form="gearbox-form" id="gb-run" class="primary" disabled>Run gearbox</button>
    <button type="button" id="gb-cancel" class="secondary" disabled>Cancel</button>
  </div>
  <progress id="gb-progress" max="1" value="0" aria-label="Gearbox evaluation progress"></progress>
  <p class="status" id="gb-status" aria-live="polite">Loading…</p>
</div>
<form id="gearbox-form" class="panel gb-form" novalidate autocomplete="off">
  <div class="gb-head">
    <div class="field preset-field">
      <label for="gb-preset">Gearbox preset</label>
      <select id="gb-preset" aria-label="Gearbox preset"></select>
    </div>
    <div class="gb-notes-box">
      <h2>Assumptions of this preset</h2>
      <p class="gb-notes" id="gb-notes"></p>
    </div>
  </div>

  <fieldset>
    <legend>Stages</legend>
    <p class="hint">In working speed e, stage e carries the torque (its idler is locked to its shaft) and every other idler rattles. The radii are derived: the file's centre distance split in each stage's teeth ratio, unless it gives them.</p>
    <div class="table-scroll">
      <table class="stages" aria-label="Gearbox stages">
        <thead>
          <tr>
            <th scope="col">Stage</th>
            <th scope="col">Idler on shaft</th>
            <th scope="col">Teeth fixed <span class="unit">–</span></th>
            <th scope="col">Teeth idler <span class="unit">–</span></th>
            <th scope="col">Idler mass <span class="unit">kg</span></th>
            <th scope="col">Backlash <span class="unit">mm</span></th>
            <th scope="col">Restitution <span class="unit">–</span></th>
            <th scope="col">Drag <span class="unit">N</span></th>
            <th scope="col" class="derived" title="Pitch radii from the centre distance split in the teeth ratio, unless the file gives them">Radius fixed / idler <span class="unit">mm</span></th>
          </tr>
        </thead>
        <tbody id="gb-stages"></tbody>
      </table>
    </div>
  </fieldset>

  <div class="gb-row">
    ${excitationMarkup({ prefix: 'gb-', legend: 'Input-shaft excitation', tableLabel: "Harmonics of the input shaft's angular velocity" })}

    <fieldset>
      <legend>Noise constants, paper (11)</legend>
      <div class="field" data-path="noise.k">
        <label for="gb-k">Correction factor k <span class="unit">1/(N·s)</span></label>
        <input id="gb-k" type="number" step="any" inputmode="decimal">
        <p class="field-error" id="gb-k-error" aria-live="polite"></p>
      </div>
      <div class="field" data-path="noise.l_basic">
        <label for="gb-l_basic">Basic level L<sub>basic</sub> <span class="unit">dB</span></label>
        <input id="gb-l_basic" type="number" step="any" inputmode="decimal">
        <p class="field-error" id="gb-l_basic-error" aria-live="polite"></p>
      </div>
      <p class="hint">l<sub>p</sub> = 10 lg(k·|I|<sub>max</sub> + 10<sup>0.1 L<sub>basic</sub></sup>) per idler; the speed's total is their energetic sum.</p>
    </fieldset>

    <fieldset>
      <legend>Run</legend>
      <p class="hint" id="gb-run-note"></p>
      <p class="form-error" id="gb-form-error" aria-live="polite"></p>
      <p class="hint work-limit" id="gb-limits" aria-live="polite" hidden></p>
    </fieldset>
  </div>
</form>

<section class="panel">
  <h2>Rattle noise per working speed <span class="muted">click an idler's bar to open it in the Single pair tab</span></h2>
  <div class="chart-box">
    <canvas id="gb-chart" width="900" height="420" aria-label="Bar chart: total sound pressure level per working speed with each idler's level, worst case outlined"></canvas>
    <p class="chart-placeholder" id="gb-chart-placeholder"><span>Press <strong>Run gearbox</strong> to evaluate every idler in every speed.</span></p>
  </div>
</section>

<section class="panel">
  <h2>Per-speed totals and idler levels <span class="muted" id="gb-results-note"></span></h2>
  <p class="hint">Each idler: level l<sub>p</sub> (dB), largest impact intensity |I|<sub>max</sub> (N·s), impacts per period. ▲ marks the loudest idler of a speed; the worst speed is highlighted. Click an idler to open it, with the excitation it sees in that speed, in the Single pair tab.</p>
  <div class="actions exports" role="group" aria-label="Export the gearbox result">
    <button type="button" id="gb-csv" class="secondary small" disabled>Export levels (CSV)</button>
    <button type="button" id="gb-json" class="secondary small" disabled>Export result (JSON)</button>
  </div>
  <div class="table-scroll">
    <table class="gb-results" id="gb-results" aria-label="Gearbox results per working speed"></table>
  </div>
</section>

<section class="panel gb-fit" aria-labelledby="gb-fit-title">
  <h2 id="gb-fit-title">Fit k and L<sub>basic</sub> to totals</h2>
  <p class="hint">The paper publishes neither constant. Both are fitted together, least squares in dB, to one target total per working speed, at the impacts of the last run (the impacts do not depend on k or L<sub>basic</sub>). Default: the paper's five initial totals. Every speed's floor, L<sub>basic</sub> + 10 lg(rattling idlers), is the total with no impact: no design goes below it.</p>
  <div class="field">
    <label for="gb-fit-targets">Target totals per speed <span class="unit">dB</span></label>
    <input id="gb-fit-targets" type="text" inputmode="decimal" spellcheck="false">
    <p class="field-error" id="gb-fit-error" aria-live="polite"></p>
  </div>
  <div class="actions">
    <button type="button" id="gb-fit" class="secondary" disabled>Fit k and L<sub>basic</sub></button>
    <button type="button" id="gb-fit-apply" class="secondary" disabled>Use the fitted constants</button>
  </div>
  <div id="gb-fit-result" aria-live="polite"></div>
</section>
`;
