// @ts-check
// The page's ONE panel declaration. Everything the shell, the state codec, the embed API and the
// worker know about a panel comes from here:
//   - the tabs (label, ids, the `#hash` that opens it) and the panel's <main> element,
//   - its state in a link or a saved file (the document key, the view settings and their choices),
//   - which raw documents it opens (`recognise`) and whether a link or file runs it at once,
//   - its charts (canvas id, embed name, which is the main one),
//   - its worker jobs (request type → the replies the worker sends, the last one final).
// The panel's own code is www/panels/<name>.js (init(ctx) → PanelRuntime), its markup
// www/panels/<name>-markup.js (imported here) and, when it has worker jobs, their handlers
// www/panels/<name>-jobs.js. Adding a panel = one entry here plus those files (docs/web.md).
//
// This module is pure data (no DOM, no wasm): www/embed.js, the worker and Node tests import it.
// The markup is imported statically so that the shell can build every panel before the page's
// load event (scripts and tests look up the panels' elements from then on).
import { markup as singleMarkup } from './panels/single-markup.js';
import { markup as gearboxMarkup } from './panels/gearbox-markup.js';
import { markup as bifurcationMarkup } from './panels/bifurcation-markup.js';
import { markup as mapMarkup } from './panels/map-markup.js';
import { markup as optimisationMarkup } from './panels/optimisation-markup.js';
import { markup as runupMarkup } from './panels/runup-markup.js';

/**
 * @typedef {object} ChartDecl
 * @property {string} canvas      the canvas element's id
 * @property {string} [embed]     its name in `?embed=<name>` and embed.js (absent: not embeddable)
 * @property {boolean} [main]     the panel's main chart (`?embed=auto`, embed.js's default)
 *
 * @typedef {object} JobDecl
 * @property {string} doc          what the job does (the wasm export it runs)
 * @property {string[]} fields     the request's fields besides `type`, `id` and `job`
 * @property {string[]} replies    reply types the worker sends for it, in order; the last is final
 *                                 (an `error` reply is final too)
 *
 * @typedef {object} PanelDecl
 * @property {string} name          the panel's name in page states (`panel`) and in code
 * @property {string} label         the tab's label
 * @property {string} id            short id: tab `tab-<id>`, element `panel-<id>`
 * @property {string} layout        CSS class of the panel's <main> (layout | an | gb)
 * @property {string} markup        the panel's markup (www/panels/<name>-markup.js), put inside its <main>
 * @property {string} form          id of the panel's form (a submit runs it; the shell writes the link)
 * @property {string|null} hash     `#<hash>` in the address opens this tab (null: the default tab)
 * @property {string} stateKey      the key of the panel's document in its state
 * @property {string} stateWords    how messages name the panel's state ("single-pair state")
 * @property {string} documentWords how messages name its document ("a scenario document")
 * @property {Record<string, string[]>} view  view settings of its state and their allowed values
 * @property {boolean} autoRun      a link or a file opening this panel runs it at once
 * @property {(doc: any) => boolean} recognise  whether a bare document (a file) is this panel's
 * @property {ChartDecl[]} charts
 * @property {Record<string, JobDecl>} jobs  worker jobs this panel sends (type → declaration)
 * @property {import('./lib/units.js').FieldEntry[]} [fields]  field paths of its documents the unit
 *                                  table (www/lib/units.js) does not name yet: label and SI unit
 */

/** @type {PanelDecl[]} in tab order */
export const PANELS = [
  {
    name: 'single',
    label: 'Single pair',
    id: 'single',
    layout: 'layout',
    markup: singleMarkup,
    form: 'scenario-form',
    hash: null,
    stateKey: 'scenario',
    stateWords: 'single-pair',
    documentWords: 'a scenario document',
    view: { phaseCoords: ['gap', 'idler'], spectrumSignal: ['displacement', 'velocity'], spectrumWindow: ['rectangular', 'hann', 'flat_top'], spectrumScale: ['linear', 'db', 'log'] },
    autoRun: true,
    recognise: (doc) => Boolean(doc.pair && doc.excitation),
    charts: [
      { canvas: 'chart', embed: 'time-response', main: true },
      { canvas: 'phase-chart', embed: 'phase' },
      { canvas: 'poincare-chart', embed: 'poincare' },
      { canvas: 'spectrum-chart', embed: 'spectrum' },
    ],
    jobs: {
      'single.analyse': {
        doc: 'analyseScenario: one run with the series, maps, spectra and motion type',
        fields: ['json', 'periods', 'samplesPerPeriod', 'mapSamplesPerPeriod', 'spectrumSamplesPerPeriod', 'spectrumWindow'],
        replies: ['progress', 'analysis'],
      },
      'single.spectra': {
        doc: 'spectrum: both spectra of a scenario with another window function (after a run, when the Window select changes)',
        fields: ['json', 'samplesPerPeriod', 'window'],
        replies: ['spectra'],
      },
      'single.audio': {
        doc: 'renderAudio and audioWav: the sound of an audio document (Float32Array) and its WAV bytes',
        fields: ['json'],
        replies: ['audio'],
      },
    },
  },
  {
    name: 'gearbox',
    label: 'Gearbox',
    id: 'gearbox',
    layout: 'gb',
    markup: gearboxMarkup,
    form: 'gearbox-form',
    hash: 'gearbox',
    stateKey: 'gearbox',
    stateWords: 'gearbox',
    documentWords: 'a gearbox document',
    view: {},
    autoRun: true,
    recognise: (doc) => Boolean(doc.stages),
    charts: [{ canvas: 'gb-chart', embed: 'gearbox', main: true }],
    jobs: {
      'gearbox.run': {
        doc: 'gearboxWithProgress: every idler in every working speed',
        fields: ['json'],
        replies: ['progress', 'gearbox-result'],
      },
    },
  },
  {
    name: 'bifurcation',
    label: 'Bifurcation',
    id: 'bif',
    layout: 'an',
    markup: bifurcationMarkup,
    form: 'bif-form',
    hash: 'bifurcation',
    stateKey: 'sweep',
    stateWords: 'bifurcation',
    documentWords: 'a sweep document',
    view: { quantity: ['intensity', 'displacement'], colouring: ['branch', 'motion'] },
    autoRun: true,
    recognise: (doc) => Boolean(doc.scenario && doc.parameter !== undefined),
    charts: [{ canvas: 'bif-chart', embed: 'bifurcation', main: true }, { canvas: 'bif-mult-chart' }, { canvas: 'bif-basins-chart' }],
    fields: [
      { path: 'period', label: 'Period n', si: '' },
      { path: 'initial.z', label: 'Starting guess z', si: 'm' },
      { path: 'initial.z_dot', label: 'Starting guess ż', si: 'm/s' },
      { path: 'z.from', label: 'z₀ from', si: 'm' },
      { path: 'z.to', label: 'z₀ to', si: 'm' },
      { path: 'z.steps', label: 'z₀ steps', si: '' },
      { path: 'z_dot.from', label: 'ż₀ from', si: 'm/s' },
      { path: 'z_dot.to', label: 'ż₀ to', si: 'm/s' },
      { path: 'z_dot.steps', label: 'ż₀ steps', si: '' },
      { path: 'transient', label: 'Transient periods', si: '' },
      { path: 'max_period', label: 'Largest period n', si: '' },
    ],
    jobs: {
      'bifurcation.points': {
        doc: 'sweepPoints: cold points of value indices start .. start + count',
        fields: ['json', 'start', 'count'],
        replies: ['points'],
      },
      'bifurcation.continuation': {
        doc: 'sweepContinuation: one direction of a continuation sweep, point by point',
        fields: ['json'],
        replies: ['point', 'branch-done'],
      },
      'bifurcation.continue': {
        doc: 'continueOrbits: the period-n orbit continued over the parameter range, bifurcations located',
        fields: ['json'],
        replies: ['progress', 'continued'],
      },
      'bifurcation.basins': {
        doc: 'basinsRows: rows fromRow .. toRow of a basins grid, each initial state classified',
        fields: ['json', 'fromRow', 'toRow'],
        replies: ['progress', 'basins-rows'],
      },
    },
  },
  {
    name: 'map',
    label: 'Regime map',
    id: 'map',
    layout: 'an',
    markup: mapMarkup,
    form: 'map-form',
    hash: 'map',
    stateKey: 'map',
    stateWords: 'regime-map',
    documentWords: 'a map document',
    view: { metric: ['impacts', 'period', 'lyapunov', 'intensity'] },
    autoRun: true,
    recognise: (doc) => Boolean(doc.scenario && doc.x && doc.y),
    charts: [{ canvas: 'map-chart', embed: 'map', main: true }],
    jobs: {
      'map.cells': {
        doc: 'mapCells: cells start .. start + count of the grid (row-major)',
        fields: ['json', 'start', 'count'],
        replies: ['cells'],
      },
    },
  },
  {
    name: 'optimisation',
    label: 'Optimisation',
    id: 'opt',
    layout: 'gb',
    markup: optimisationMarkup,
    form: 'opt-form',
    hash: 'optimisation',
    stateKey: 'optimization',
    stateWords: 'optimisation',
    documentWords: 'an optimisation document',
    view: {},
    autoRun: false, // a run takes tens of seconds: a link or a file waits for Run
    recognise: (doc) => Boolean(doc.variables && doc.gearbox !== undefined),
    charts: [
      { canvas: 'opt-conv', embed: 'convergence', main: true },
      { canvas: 'opt-stats' },
      { canvas: 'opt-totals' },
      { canvas: 'opt-fit' },
      { canvas: 'opt-sens' },
    ],
    jobs: {
      'optimisation.algorithm': {
        doc: 'optimizeAlgorithm: one algorithm of the document (progress in true evaluations)',
        fields: ['json', 'index'],
        replies: ['progress', 'optimize-result'],
      },
      'optimisation.sensitivity': {
        doc: 'sensitivity: Sobol indices and tolerance studies of the document (progress in steps)',
        fields: ['json'],
        replies: ['progress', 'sensitivity-result'],
      },
    },
  },
  {
    name: 'runup',
    label: 'Run-up',
    id: 'runup',
    layout: 'an',
    markup: runupMarkup,
    form: 'runup-form',
    hash: 'runup',
    stateKey: 'runup',
    stateWords: 'run-up',
    documentWords: 'a run-up document',
    view: { metric: ['power', 'impact_rate', 'rms_intensity', 'level'], scale: ['db', 'linear'] },
    autoRun: false, // a run-up simulates every idler at every rpm: a link or a file waits for Run
    recognise: (doc) => Boolean(doc.rpm && doc.engine && (doc.gearbox !== undefined || doc.scenario !== undefined)),
    charts: [
      { canvas: 'runup-chart', embed: 'runup', main: true },
      { canvas: 'runup-campbell', embed: 'campbell' },
    ],
    jobs: {
      'runup.points': {
        doc: 'runupPoints: the points of rpm indices from .. to (exclusive) of a run-up document (progress in engine speeds)',
        fields: ['json', 'from', 'to'],
        replies: ['progress', 'runup-chunk'],
      },
    },
  },
];

// ---------------------------------------------------------------- derived tables

/** Panel names in tab order. */
export const PANEL_NAMES = PANELS.map((p) => p.name);

/** The declaration of a panel by name (undefined for an unknown name). */
export const panelNamed = (/** @type {string} */ name) => PANELS.find((p) => p.name === name);

/** Each panel's document key in its state: { single: 'scenario', ... }. */
export const STATE_KEY = Object.fromEntries(PANELS.map((p) => [p.name, p.stateKey]));

/** Embed names → the panel whose chart each is. */
export const CHART_PANEL = Object.fromEntries(PANELS.flatMap((p) => p.charts.filter((c) => c.embed).map((c) => [c.embed, p.name])));

/** Embed names → canvas ids. */
export const EMBED_CANVAS = Object.fromEntries(PANELS.flatMap((p) => p.charts.filter((c) => c.embed).map((c) => [c.embed, c.canvas])));

/** Each panel's main chart (embed name), shown by `?embed=auto`. */
export const MAIN_CHART = Object.fromEntries(PANELS.map((p) => [p.name, /** @type {string} */ ((p.charts.find((c) => c.main) || p.charts[0]).embed)]));
