// @ts-check
// The documentation example (embed-example.html): three live charts mounted with embed.js.
import { mount } from './embed.js';

// The backlash sweep's own scenario (scenarios/sweep-backlash.json), shortened to 60 values so
// the example computes in a few seconds; "scenario" may also name a preset.
const sweep = {
  scenario: 'table1',
  parameter: 'backlash',
  from: 0.05e-3,
  to: 0.4e-3,
  steps: 60,
  start: 'cold',
  direction: 'forward',
  run: { transient_periods: 100, record_periods: 50 },
};

const byId = (/** @type {string} */ id) => /** @type {HTMLElement} */ (document.getElementById(id));
const status = byId('embed-status');
Promise.all([
  // A compact strip: the backlash and the first harmonic's amplitude H, and Run.
  mount(byId('embed-time'), { figure: 'fig6b', chart: 'time-response', controls: ['backlash', 'H'] }),
  // The chart only (the default), fitted to the slot's width.
  mount(byId('embed-bifurcation'), { panel: 'bifurcation', scenario: sweep, view: { quantity: 'intensity', colouring: 'motion' } }),
  mount(byId('embed-gearbox'), { figure: 'table2' }), // "auto": the figure's panel's main chart
]).then((mounted) => {
  document.body.dataset.mounted = String(mounted.length);
}).catch((e) => {
  status.textContent = `Cannot mount the charts: ${e.message}`;
});
