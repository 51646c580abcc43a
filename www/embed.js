// @ts-check
// rattlelab embed API: put a live rattlelab chart into another page.
//
//   import { mount } from './embed.js';
//   mount(document.getElementById('here'), { panel: 'bifurcation', scenario: sweepDocument });
//   mount(element, { figure: 'fig4' });                  // a preset of the paper's figures
//   mount(element, { chart: 'spectrum', scenario: s });  // a chart other than the panel's first
//
// mount() adds an <iframe> of the rattlelab page in embed mode (index.html?embed=<chart>, one
// chart and its controls, no page chrome) next to this module; the state travels in the URL
// fragment, encoded as the page's own "Copy link" does (www/state-codec.js; the panels, charts and state keys come from www/panels.js), so the embedded
// chart computes exactly what the full page computes for that state. The frame grows to fit its
// content. Options:
//   panel     single | gearbox | bifurcation | map | optimisation (default: the figure's or the
//             page state's panel, else single)
//   chart     embed name: time-response, phase, poincare, spectrum (single), gearbox, bifurcation,
//             map, convergence (default: the panel's main chart; for a figure, "auto": the page
//             shows the main chart of the figure's panel)
//   scenario  the panel's document (object or JSON text, SI units): a scenario (single), gearbox,
//             sweep (bifurcation), map or optimisation document; or a whole page-state object
//   view      the panel's view settings (e.g. { quantity: 'displacement' } for a bifurcation)
//   pins      single or gearbox: the designs pinned as A and B, { a: { label, doc }, b: { label, doc } }
//             (doc: the design's document, object or JSON text); every chart draws both
//   figure    a paper figure preset id (figurePresets() in the JS API), instead of scenario
//   page      URL of the rattlelab page (default: index.html beside this module)
//   height    initial frame height, CSS px (default 640)
//   title     the frame's accessible title (default: "rattlelab <chart>")
// Returns a promise of { iframe, src, remove() }. Throws an Error in words for a bad option.
import * as codec from './state-codec.js';
import { MAIN_CHART, STATE_KEY, CHART_PANEL, PANEL_NAMES } from './panels.js';

export const CHARTS = Object.freeze(Object.keys(CHART_PANEL));

/** Mounts a live rattlelab chart into `element` (see the options above). */
/**
 * @param {Element} element
 * @param {{ panel?: string, chart?: string, scenario?: any, view?: object, pins?: object, figure?: string, page?: string, height?: number, title?: string }} [options]
 */
export async function mount(element, options = {}) {
  if (!(element instanceof Element)) throw new Error('mount: the first argument must be a DOM element');
  const { figure, scenario, view, title, pins } = options;
  const height = options.height ?? 640;
  if (!(Number.isFinite(height) && height >= 200 && height <= 4000)) throw new Error(`mount: height must be from 200 to 4000 px (got ${height})`);
  let panel = options.panel;
  if (panel !== undefined && !PANEL_NAMES.includes(panel)) throw new Error(`mount: panel must be one of ${PANEL_NAMES.join(', ')} (got ${JSON.stringify(panel)})`);
  let doc = null;
  if (figure === undefined && scenario !== undefined) {
    doc = typeof scenario === 'string' ? JSON.parse(scenario) : scenario;
    if (doc && doc.rattlelab) {
      codec.check(doc);
      if (panel !== undefined && doc.panel !== panel) throw new Error(`mount: the state is for the ${doc.panel} panel, not ${panel}`);
      panel = doc.panel;
    }
  }
  if (pins !== undefined && scenario === undefined) throw new Error('mount: pins need the scenario (or page state) of the single or gearbox panel they are compared in');
  if (options.chart !== undefined && !CHART_PANEL[options.chart]) throw new Error(`mount: chart must be one of ${CHARTS.join(', ')} (got ${JSON.stringify(options.chart)})`);
  // A figure's panel is known to the page, not here: "auto" lets the page show its main chart.
  const chart = options.chart ?? (panel ? MAIN_CHART[panel] : figure !== undefined ? 'auto' : MAIN_CHART.single);
  panel = panel || CHART_PANEL[chart];
  if (chart !== 'auto' && CHART_PANEL[chart] !== panel) throw new Error(`mount: the ${chart} chart belongs to the ${CHART_PANEL[chart]} panel, not ${panel}`);

  const page = new URL(options.page ?? 'index.html', import.meta.url);
  page.search = '';
  page.hash = '';
  page.searchParams.set('embed', chart);
  if (figure !== undefined) {
    if (scenario !== undefined) throw new Error('mount: give either figure or scenario, not both');
    page.searchParams.set('figure', String(figure));
  } else if (scenario !== undefined) {
    const p = /** @type {string} */ (panel);
    if (!(doc && doc.rattlelab)) doc = codec.make(p, { [STATE_KEY[p]]: doc, ...(view ? { view } : {}), ...(pins ? { pins } : {}) });
    else if (pins) doc = codec.make(doc.panel, { ...doc.state, pins });
    page.hash = `state=${await codec.encode(doc)}`;
  }

  const iframe = document.createElement('iframe');
  iframe.src = page.href;
  iframe.title = title || (figure !== undefined ? `rattlelab: paper figure ${figure}` : `rattlelab ${chart.replace('-', ' ')}`);
  iframe.loading = 'lazy';
  iframe.style.cssText = `width: 100%; height: ${height}px; border: 1px solid #dde3ea; border-radius: 8px;`;
  const onMessage = (/** @type {MessageEvent} */ event) => {
    if (event.source !== iframe.contentWindow || !event.data || event.data.type !== 'rattlelab-embed-size') return;
    const h = Number(event.data.height);
    if (Number.isFinite(h) && h > 0) iframe.style.height = `${Math.min(4000, Math.ceil(h) + 2)}px`;
  };
  window.addEventListener('message', onMessage);
  element.append(iframe);
  return {
    iframe,
    src: page.href,
    remove() {
      window.removeEventListener('message', onMessage);
      iframe.remove();
    },
  };
}
