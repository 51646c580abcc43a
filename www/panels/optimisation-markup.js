// @ts-check
// The optimisation panel's markup: the shell puts its action bar (Run, Cancel, progress, status; sticky) first in
// <main id="panel-opt" class="tab-panel">, then the rest inside a <div class="gb panel-body"> (the grid).
import { markup as sensitivityMarkup } from './sensitivity-markup.js';

export const markup = `
<div class="action-bar" id="opt-run-bar" role="group" aria-label="Run the optimisation">
  <div class="actions">
    <button type="submit" form="opt-form" id="opt-run" class="primary" disabled>Run optimisation</button>
    <button type="button" id="opt-cancel" class="secondary" disabled>Cancel</button>
  </div>
  <p class="status" id="opt-status" aria-live="polite">Loading…</p>
</div>
<form id="opt-form" class="panel gb-form" novalidate autocomplete="off">
  <div class="gb-head">
    <div class="field preset-field">
      <label for="opt-preset">Optimisation preset</label>
      <select id="opt-preset" aria-label="Optimisation preset"></select>
    </div>
    <div class="gb-notes-box">
      <h2>What this preset does</h2>
      <p class="gb-notes" id="opt-notes"></p>
    </div>
  </div>

  <fieldset>
    <legend>Design variables X <span class="muted" id="opt-gearbox-note"></span></legend>
    <p class="hint">Tick the parameters to optimise and give their bounds in the units shown. The objective is the worst-case noise Y<sub>r</sub> = max over working speeds of the total level l<sub>psum</sub> (dB), paper (12); unticked parameters keep the gearbox's own values (the initial design).</p>
    <div class="table-scroll">
      <table class="stages opt-vars" aria-label="Design variables">
        <thead>
          <tr>
            <th scope="col">Use</th>
            <th scope="col">Parameter</th>
            <th scope="col">Initial</th>
            <th scope="col">Lower bound</th>
            <th scope="col">Upper bound</th>
            <th scope="col">Unit</th>
          </tr>
        </thead>
        <tbody id="opt-vars"></tbody>
      </table>
    </div>
    <p class="field-error" id="opt-vars-error" aria-live="polite"></p>
  </fieldset>

  <div class="gb-row">
    <fieldset id="opt-algorithms">
      <legend>Algorithms</legend>
      <label class="check"><input type="checkbox" id="opt-alg-de" value="de" checked> Differential evolution (DE)</label>
      <label class="check"><input type="checkbox" id="opt-alg-sa" value="sa" checked> Simulated annealing (SA)</label>
      <label class="check"><input type="checkbox" id="opt-alg-ga" value="ga" checked> Genetic algorithm (GA)</label>
      <label class="check"><input type="checkbox" id="opt-alg-sbo" value="sbo" checked> Kriging surrogate loop</label>
      <p class="field-error" id="opt-algorithms-error" aria-live="polite"></p>
      <p class="hint">Every seed of every algorithm is its own job on the worker pool (at most one worker per core; the rest wait), the first seed's jobs first.</p>
    </fieldset>

    <fieldset>
      <legend>Budget and evaluation</legend>
      <div class="field">
        <label for="opt-budget">True evaluations per algorithm <span class="unit">–</span></label>
        <input id="opt-budget" type="number" step="1" inputmode="numeric">
        <p class="field-error" id="opt-budget-error" aria-live="polite"></p>
      </div>
      <div class="field">
        <label for="opt-seed">Seed <span class="unit">–</span></label>
        <input id="opt-seed" type="number" step="1" inputmode="numeric">
        <p class="field-error" id="opt-seed-error" aria-live="polite"></p>
      </div>
      <div class="field">
        <label for="opt-seeds">Seeds <span class="unit">–</span></label>
        <input id="opt-seeds" type="number" step="1" min="1" inputmode="numeric">
        <p class="field-error" id="opt-seeds-error" aria-live="polite"></p>
        <p class="hint">Each algorithm runs with the seeds seed, seed + 1, …; with 2 or more, the comparison is the median and interquartile range over them (at least 10 for a fair ranking).</p>
      </div>
      <div class="field">
        <label for="opt-transient">Transient periods per idler run <span class="unit">–</span></label>
        <input id="opt-transient" type="number" step="1" inputmode="numeric">
        <p class="field-error" id="opt-transient-error" aria-live="polite"></p>
      </div>
      <div class="field">
        <label for="opt-record">Recorded periods per idler run <span class="unit">–</span></label>
        <input id="opt-record" type="number" step="1" inputmode="numeric">
        <p class="field-error" id="opt-record-error" aria-live="polite"></p>
      </div>
    </fieldset>

    <fieldset>
      <legend>Run</legend>
      <p class="hint" id="opt-plan"></p>
      <p class="form-error" id="opt-form-error" aria-live="polite"></p>
      <p class="hint work-limit" id="opt-limits" aria-live="polite" hidden></p>
      <table class="opt-progress" aria-label="Progress per algorithm"><tbody id="opt-progress"></tbody></table>
    </fieldset>
  </div>
</form>

<section class="panel">
  <h2>Convergence <span class="muted">paper Fig. 17: best Y<sub>r</sub> found against true evaluations</span></h2>
  <div class="chart-box">
    <canvas id="opt-conv" class="chart" width="900" height="400" aria-label="Line chart: best worst-case noise against true evaluations, one line per algorithm, the initial design dashed"></canvas>
    <p class="chart-placeholder" id="opt-conv-placeholder"><span>Press <strong>Run optimisation</strong>; each algorithm's history appears as it finishes.</span></p>
  </div>
  <p class="status error" id="opt-conv-failures" aria-live="polite"></p>
  <div class="actions">
    <button type="button" id="opt-csv" class="secondary" disabled>Export histories (CSV)</button>
    <button type="button" id="opt-json" class="secondary" disabled>Export result (JSON)</button>
    <button type="button" id="opt-open" class="secondary" disabled>Open best in Gearbox tab</button>
  </div>
</section>

<section class="panel" id="opt-stats-panel">
  <h2>Statistics over seeds <span class="muted">Fig. 17 as median best Y<sub>r</sub> with its interquartile band</span></h2>
  <p class="hint" id="opt-stats-note">With 2 or more seeds, the median and interquartile range over the finished seeds appear here and grow as seeds finish. DE, SA and the GA share their first points within a seed (common random numbers).</p>
  <div class="chart-box">
    <canvas id="opt-stats" class="chart" width="900" height="400" aria-label="Line chart: median best worst-case noise over seeds against true evaluations, one line and shaded interquartile band per algorithm"></canvas>
    <p class="chart-placeholder" id="opt-stats-placeholder"><span>Set <strong>Seeds</strong> to 2 or more and run; the band appears once two seeds of an algorithm have finished.</span></p>
  </div>
  <div class="table-scroll">
    <table class="gb-results" id="opt-stats-table" aria-label="Final best Y_r per algorithm over seeds: median and quartiles"></table>
  </div>
  <p class="hint" id="opt-stats-pairs" aria-live="polite"></p>
  <div class="actions">
    <button type="button" id="opt-stats-csv" class="secondary" disabled>Export statistics (CSV)</button>
    <button type="button" id="opt-stats-json" class="secondary" disabled>Export statistics (JSON)</button>
  </div>
</section>

<section class="panel">
  <h2>Best designs against the initial one <span class="muted" id="opt-results-note"></span></h2>
  <div class="table-scroll">
    <table class="gb-results" id="opt-results" aria-label="Best design of each algorithm against the initial design"></table>
  </div>
  <h3>Operating cases, active bounds and constraints, reference designs</h3>
  <div class="table-scroll">
    <table class="gb-results" id="opt-design" aria-label="Each design's worst case over the operating envelope, the bounds it sits on, the constraints' slack and the failed evaluations"></table>
  </div>
</section>

<div class="gb-row opt-charts">
  <section class="panel">
    <h2>Before / after <span class="muted" id="opt-totals-note"></span></h2>
    <div class="chart-box">
      <canvas id="opt-totals" class="chart" width="600" height="380" aria-label="Grouped bars: total level per working speed, initial and best design"></canvas>
      <p class="chart-placeholder" id="opt-totals-placeholder"><span>The best design's per-speed totals appear here.</span></p>
    </div>
  </section>
  <section class="panel">
    <h2>Kriging fit <span class="muted" id="opt-fit-note"></span></h2>
    <div class="chart-box">
      <canvas id="opt-fit" class="chart" width="600" height="380" aria-label="Scatter: Kriging prediction against the true worst-case noise at each infill step"></canvas>
      <p class="chart-placeholder" id="opt-fit-placeholder"><span>With the Kriging surrogate loop selected, its predictions against the truth appear here.</span></p>
    </div>
  </section>
</div>
${sensitivityMarkup}
`;
