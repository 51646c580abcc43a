// @ts-check
// rattlelab page shell: what every panel shares as a product. It builds the tabs and each
// panel's <main> from the panel declaration (www/panels.js) and the panels' markup, and once the
// panels run it adds shareable state (the URL fragment and a saved JSON file), the paper-figure
// presets, PNG/SVG export of every chart, hover and keyboard read-outs of the nearest point, zoom
// on charts that offer it, the embed mode (?embed=<chart>) and moving focus to the first invalid
// field when a form is submitted. State documents and their URL encoding: www/state-codec.js.
import { PANELS, panelNamed, CHART_PANEL, MAIN_CHART, EMBED_CANVAS } from './panels.js';
import * as codec from './state-codec.js';
import { wasm } from './lib/wasm.js';
import { $, download, downloadBlob } from './lib/dom.js';
import { setStatus } from './lib/status.js';
import { frames as framesOf, layoutSize, onDrawn, onCleared } from './lib/charts.js';
import { fmtValue } from './lib/format.js';
import { errorText } from './lib/messages.js';
import { enterEmbed as embedPage } from './embed-page.js';
import { attachZoom } from './lib/zoom.js';
import { pngForm, captionFor } from './lib/export-png.js';
import { attachReadoutTip } from './lib/readout-tip.js';
import { watchStale } from './lib/stale.js';
import { mountReport } from './lib/report.js';

/** @typedef {import('./panels.js').PanelDecl} PanelDecl */
/** @typedef {import('./lib/charts.js').PlotFrame} PlotFrame */
/** @typedef {{ x: number, y: number, text: string, mark?: boolean }} Point `mark`: a drawn marker (an impact), preferred over a line sample within MARK_PX */
/** A marker within this many px of the nearest line sample is read out instead of it. */
const MARK_PX = 3;

/**
 * What a panel's code (www/panels/<name>.js, `init(ctx)`) gives the shell.
 * @typedef {object} PanelRuntime
 * @property {() => any} getState        the panel's state (its document and view) as its form stands, or null when invalid
 * @property {(state: any, label: string) => void} setState  fills the panel from a state (already checked against the declaration); throws, changing nothing, for a document the core rejects
 * @property {() => void} run            runs the panel as its form stands (when its workers are ready)
 * @property {(text: string, label: string) => void} [open]  opens a document (JSON text) sent from another panel
 * @property {Record<string, ChartSpec>} charts  by canvas id: every chart the declaration lists
 */

/**
 * A chart's export, read-out and zoom hooks.
 * @typedef {object} ChartSpec
 * @property {string} title
 * @property {string} file                          download name without extension
 * @property {(w: number, h: number) => string} svg
 * @property {(k: number) => { x: number, y: number, text: string }[]} [points]  points of plot k, in its frame's units
 * @property {boolean} [twoPlots]
 * @property {(x: number, y: number) => string | null} [hit]   words for a layout-px position (bars)
 * @property {() => { x: number, y: number, text: string }[]} [items]  keyboard stops, layout px
 * @property {(lo: number, hi: number) => string} [zoom]         recompute a range; says what it did
 */

/**
 * What a panel's init gets.
 * @typedef {object} PanelContext
 * @property {PanelDecl} decl
 * @property {(name: string) => void} showTab
 * @property {(fn: (name: string) => void) => void} onTab   called with the panel shown, on every tab change
 * @property {(panel: string, text: string, label: string, options?: { run?: boolean }) => void} open  opens a document in another panel and shows it (and runs it with `run`)
 * @property {(state: any) => void} shown  the panel shows a new result, computed from `state` (its
 *   document and view): the address takes that state, and Copy link / Save state fall back to it
 *   while the form is invalid. A failed or cancelled run calls nothing, so both keep the last result's.
 *   `shown(null)`: the panel's result is gone (another document was opened).
 */

const query = new URLSearchParams(location.search);
/** @type {((name: string) => void)[]} */
const tabCallbacks = [];
/** @type {Map<string, PanelRuntime>} */
let runtimes = new Map();
/** The state of the result each panel shows (by panel name), as it told `shown`. */
const resultStates = new Map();
/** Checks a panel's results for staleness again (by panel name; set by startShell). */
const staleRefresh = new Map();
/** Writes a panel's result state into the address (set by startShell; off in embed mode). */
let writeAddress = (/** @type {string} */ _panel, /** @type {any} */ _state) => {};

const autoRun = (/** @type {string} */ panel) => Boolean(panelNamed(panel)?.autoRun);
const setShareStatus = (/** @type {string} */ text, isError = false) => setStatus($('share-status'), text, isError);

// ---------------------------------------------------------------- tabs and panel elements

/** Builds the tab buttons and one <main> per declared panel (its markup inside), the first shown. */
export function mountPanels() {
  const nav = $('tabs');
  const foot = document.querySelector('footer.foot');
  for (const [k, p] of PANELS.entries()) {
    const tab = document.createElement('button');
    tab.type = 'button';
    tab.setAttribute('role', 'tab');
    tab.id = `tab-${p.id}`;
    tab.className = 'tab';
    tab.setAttribute('aria-controls', `panel-${p.id}`);
    tab.setAttribute('aria-selected', String(k === 0));
    if (k > 0) tab.tabIndex = -1;
    tab.textContent = p.label;
    nav.append(tab);
    const main = document.createElement('main');
    main.className = 'tab-panel';
    main.id = `panel-${p.id}`;
    main.setAttribute('role', 'tabpanel');
    main.setAttribute('aria-labelledby', tab.id);
    main.hidden = k > 0;
    // The panel's grid (its layout class) holds the markup, except the action bar (Run, Cancel,
    // progress, status), which goes first in <main>, outside the grid: there it is first in the
    // keyboard's order and stays on screen (position: sticky) however far the panel scrolls, which
    // a grid item cannot (its grid area would bound it).
    const body = document.createElement('div');
    body.className = `${p.layout} panel-body`;
    body.innerHTML = p.markup;
    const bar = body.querySelector(':scope > .action-bar');
    if (bar) main.append(bar);
    main.append(body);
    document.body.insertBefore(main, foot);
  }
  PANELS.forEach((p, k) => {
    const tab = $(`tab-${p.id}`);
    tab.addEventListener('click', () => showTab(p.name));
    tab.addEventListener('keydown', (/** @type {KeyboardEvent} */ event) => {
      const n = PANELS.length;
      const to = { ArrowRight: k + 1, ArrowLeft: k - 1, Home: 0, End: n - 1 }[event.key];
      if (to === undefined) return;
      event.preventDefault();
      const next = PANELS[(to + n) % n];
      showTab(next.name);
      const nextTab = $(`tab-${next.id}`);
      nextTab.focus();
      nextTab.scrollIntoView({ block: 'nearest', inline: 'nearest' });
    });
  });
}

/** Shows the tab of panel `name` and hides the others; tells the panels. */
export function showTab(/** @type {string} */ name) {
  for (const p of PANELS) {
    const tab = $(`tab-${p.id}`);
    const on = p.name === name;
    tab.setAttribute('aria-selected', String(on));
    tab.tabIndex = on ? 0 : -1;
    $(`panel-${p.id}`).hidden = !on;
  }
  for (const fn of tabCallbacks) fn(name);
}

/** The context a panel's init gets (see PanelContext). */
export function panelContext(/** @type {PanelDecl} */ decl) {
  /** @type {PanelContext} */
  const ctx = {
    decl,
    showTab,
    onTab: (fn) => { tabCallbacks.push(fn); },
    open(panel, text, label, options = {}) {
      const target = runtimes.get(panel);
      if (!target || !target.open) throw new Error(`the ${panel} panel cannot open documents`);
      target.open(text, label);
      showTab(panel);
      if (options.run) target.run();
    },
    shown(state) {
      if (state === null) resultStates.delete(decl.name);
      else {
        resultStates.set(decl.name, state);
        writeAddress(decl.name, state);
      }
      staleRefresh.get(decl.name)?.();
    },
  };
  return ctx;
}

/** Records the running panels (for panelContext's open). */
function setRuntimes(/** @type {Map<string, PanelRuntime>} */ map) {
  runtimes = map;
}

/** The panel the address's `#<hash>` names (`#gearbox`), if any. */
export const hashTab = () => PANELS.find((p) => p.hash && location.hash === `#${p.hash}`)?.name ?? null;

// ---------------------------------------------------------------- state

/** Throws, in words, for a state whose document or view settings do not fit the panel's declaration. */
export function checkState(/** @type {PanelDecl} */ decl, /** @type {any} */ st) {
  const docu = st[decl.stateKey];
  if (!docu || typeof docu !== 'object') throw new Error(`${decl.stateWords} state: "${decl.stateKey}" must be ${decl.documentWords}`);
  const view = st.view || {};
  for (const [key, allowed] of Object.entries(decl.view)) {
    if (view[key] !== undefined && !allowed.includes(view[key])) {
      throw new Error(`${decl.stateWords} state: view.${key} must be one of ${allowed.join(', ')} (got ${JSON.stringify(view[key])})`);
    }
  }
}

/**
 * Runs fn (a panel's getState, which validates its form) without letting the validation's
 * "Ready." replace what the panel's status lines say ("Done in 1.2 s: …").
 * @template T
 * @param {string} panel
 * @param {() => T} fn
 * @returns {T}
 */
function keepStatus(panel, fn) {
  const decl = /** @type {PanelDecl} */ (panelNamed(panel));
  /** @type {[Element, string | null, string][]} */
  const lines = [...document.querySelectorAll(`#panel-${decl.id} .status`)].map((el) => [el, el.textContent, el.className]);
  try {
    return fn();
  } finally {
    for (const [el, text, cls] of lines) {
      el.textContent = text;
      el.className = cls;
    }
  }
}

/**
 * Starts the shell once every panel is running: shareable state, figures, chart tools, embed mode,
 * and what the address asks for.
 * @param {Map<string, PanelRuntime>} panels  the panels' runtimes by name
 */
export function startShell(panels) {
  setRuntimes(panels);
  /** @type {Map<string, ChartSpec>} */
  const charts = new Map();
  for (const decl of PANELS) {
    const runtime = panels.get(decl.name);
    if (!runtime) continue;
    for (const c of decl.charts) {
      const spec = runtime.charts[c.canvas];
      if (!spec) throw new Error(`panel ${decl.name} declares the chart ${c.canvas} but its runtime does not describe it`);
      charts.set(c.canvas, spec);
    }
  }
  const embed = query.get('embed');

  /**
   * The state document of `panel` as its form stands; while the form is invalid, the state of the
   * result it shows (`ofResult` true); else throws an Error in words.
   * @returns {{ doc: codec.PageState, ofResult: boolean }}
   */
  function currentState(/** @type {string} */ panel) {
    const spec = /** @type {PanelRuntime} */ (panels.get(panel));
    const state = keepStatus(panel, () => spec.getState());
    if (state) return { doc: codec.make(panel, state), ofResult: false };
    const shown = resultStates.get(panel);
    if (shown) return { doc: codec.make(panel, shown), ofResult: true };
    throw new Error('fix the marked fields first: the form is not valid');
  }
  const ofResultWords = ' It holds the result shown: the form has an invalid field.';

  /** Applies a state document: fills the panel's form, shows its tab, runs it when asked. */
  /** @param {any} doc @param {{ run?: boolean, label?: string, figure?: boolean }} [options] */
  function applyState(doc, { run = false, label = 'Shared state', figure = false } = {}) {
    codec.check(doc);
    const spec = /** @type {PanelRuntime} */ (panels.get(doc.panel));
    checkState(/** @type {PanelDecl} */ (panelNamed(doc.panel)), doc.state);
    spec.setState(doc.state, label);
    if (!figure) {
      $('figure-note').hidden = true;
      $('figure-preset').value = '';
    }
    showTab(doc.panel);
    if (run) spec.run();
  }

  /** A raw document (a scenario, sweep, map, gearbox or optimisation file) as a state document. */
  function wrapRaw(/** @type {any} */ doc) {
    if (doc && doc.rattlelab) return doc;
    const decl = doc && typeof doc === 'object' ? PANELS.find((p) => p.recognise(doc)) : undefined;
    if (decl) return codec.make(decl.name, { [decl.stateKey]: doc });
    throw new Error('not a rattlelab file: expected a saved page state, or a scenario, sweep, map, gearbox or optimisation document');
  }

  const visiblePanel = () => PANELS.find((p) => panels.has(p.name) && !$(`panel-${p.id}`).hidden)?.name || PANELS[0].name;

  /** This page's address with `doc` as its state. */
  const linkTo = async (/** @type {codec.PageState} */ doc) => `${location.href.replace(/#.*$/, '')}#state=${await codec.encode(doc)}`;

  async function copyLink() {
    try {
      const { doc, ofResult } = currentState(visiblePanel());
      const link = await linkTo(doc);
      history.replaceState(null, '', link);
      const box = $('share-link');
      box.value = link;
      box.hidden = false;
      box.select();
      let copied = false;
      try {
        if (navigator.clipboard) {
          await navigator.clipboard.writeText(link);
          copied = true;
        }
      } catch (e) {
        copied = false;
      }
      setShareStatus((copied ? `Link copied (${link.length} characters): opening it reproduces this panel.` : 'Link selected below: copy it with Ctrl+C. Opening it reproduces this panel.') + (ofResult ? ofResultWords : ''));
    } catch (e) {
      setShareStatus(`Cannot make a link: ${errorText(e)}`, true);
    }
  }

  function saveState() {
    try {
      const panel = visiblePanel();
      const { doc, ofResult } = currentState(panel);
      download(`rattlelab-${panel}.json`, 'application/json', `${JSON.stringify(doc, null, 2)}\n`);
      setShareStatus(`Saved rattlelab-${panel}.json: Load state opens it again.${ofResult ? ofResultWords : ''}`);
    } catch (e) {
      setShareStatus(`Cannot save: ${errorText(e)}`, true);
    }
  }

  async function loadFile(/** @type {File} */ file) {
    try {
      const doc = wrapRaw(JSON.parse(await file.text()));
      applyState(doc, { run: autoRun(doc.panel), label: `File: ${file.name}` });
      setShareStatus(`Opened ${file.name}.`);
    } catch (e) {
      setShareStatus(`Cannot open ${file.name}: ${errorText(e)}`, true);
    }
  }

  // Paper figures: one click opens the figure's panel with its state and runs it.
  function figures() {
    const select = $('figure-preset');
    /** @type {import('../packaging/node/rattlelab').FigurePreset[]} */
    let list = [];
    try {
      list = typeof wasm.figurePresets === 'function' ? wasm.figurePresets() : [];
    } catch (e) {
      setShareStatus(`Cannot list the paper's figures: ${errorText(e)}`, true);
    }
    for (const f of list) {
      const o = document.createElement('option');
      o.value = f.id;
      o.textContent = `${f.figure}: ${f.title}`;
      select.appendChild(o);
    }
    select.disabled = list.length === 0;
    const open = (/** @type {string} */ id, /** @type {boolean} */ run) => {
      const f = list.find((x) => x.id === id);
      if (!f) throw new Error(`no figure preset "${id}" (valid: ${list.map((x) => x.id).join(', ')})`);
      applyState(codec.make(f.panel, f.state), { run: run && autoRun(f.panel), label: `${f.figure} (paper)`, figure: true });
      const note = $('figure-note');
      note.hidden = false;
      note.replaceChildren();
      const b = document.createElement('strong');
      b.textContent = `${f.figure}: ${f.title}. `;
      note.append(b, document.createTextNode(`Assumptions: ${f.assumptions}`));
      select.value = id;
    };
    // A mouse pick opens at once; from the keyboard the arrows only move through the list (each
    // would start a run) and Enter opens the figure shown.
    let byKeyboard = false;
    const openSelected = () => {
      if (!select.value) return;
      try {
        open(select.value, true);
        setShareStatus('');
      } catch (e) {
        setShareStatus(errorText(e), true);
      }
    };
    select.addEventListener('keydown', (/** @type {KeyboardEvent} */ event) => {
      if (event.key === 'Enter') {
        event.preventDefault();
        byKeyboard = false;
        openSelected();
      } else if (event.key.startsWith('Arrow') || event.key === 'Home' || event.key === 'End' || event.key.length === 1) {
        byKeyboard = true;
      }
    });
    select.addEventListener('pointerdown', () => { byKeyboard = false; });
    select.addEventListener('change', () => {
      if (byKeyboard) {
        setShareStatus('Press Enter to open this figure.');
        return;
      }
      openSelected();
    });
    return open;
  }
  const openFigure = figures();

  // A new result → the address holds the state it was computed from (replaceState: no history
  // entry per run). A run that fails or is cancelled leaves the address at the last result.
  // The link is encoded when Run is pressed (encoding is asynchronous), so the result's arrival
  // writes it at once: when a panel says "Done", the address holds it.
  /** @type {Map<string, { key: string, link: string }>} */
  const prepared = new Map();
  if (!embed) {
    writeAddress = (panel, state) => {
      const doc = codec.make(panel, state);
      const ready = prepared.get(panel);
      if (ready && ready.key === JSON.stringify(doc)) history.replaceState(null, '', ready.link);
      else linkTo(doc).then((link) => history.replaceState(null, '', link)).catch(() => {});
    };
  }
  // Run from a form with an invalid field → the focus goes to it.
  for (const { name: panel, form: formId } of PANELS) {
    const form = $(formId);
    if (!form || !panels.has(panel)) continue;
    form.addEventListener('submit', () => {
      const bad = form.querySelector('[aria-invalid="true"]');
      if (bad) {
        bad.focus();
        return;
      }
      const spec = /** @type {PanelRuntime} */ (panels.get(panel));
      const state = keepStatus(panel, () => spec.getState());
      if (!state) {
        // An error the form shows without marking a field (e.g. "tick at least one algorithm"):
        // focus the first control of the fieldset that holds the message.
        const box = form.querySelector('.field-error:not(:empty), .form-error:not(:empty)');
        const input = box && box.closest('.field, fieldset, td')?.querySelector('input, select, button');
        if (input) input.focus();
        return;
      }
      if (embed) return;
      const doc = codec.make(panel, state);
      linkTo(doc).then((link) => prepared.set(panel, { key: JSON.stringify(doc), link })).catch(() => {});
    });
  }

  // The package version, in the footer (and in every report).
  const version = document.createElement('span');
  version.id = 'page-version';
  version.textContent = ` rattlelab ${wasm.version()}.`;
  document.querySelector('footer.foot')?.append(version);
  // The printable report of the panel shown (www/lib/report.js).
  const normalisers = { single: (/** @type {any} */ d) => wasm.validateScenario(JSON.stringify(d)), gearbox: (/** @type {any} */ d) => wasm.validateGearbox(JSON.stringify(d)) };
  mountReport($('save-state'), async () => {
    const panel = visiblePanel();
    const { doc } = currentState(panel);
    return { decl: /** @type {PanelDecl} */ (panelNamed(panel)), runtime: /** @type {PanelRuntime} */ (panels.get(panel)), state: doc.state,
      link: await linkTo(doc), version: wasm.version(), normalise: /** @type {Record<string, (d: any) => any>} */ (normalisers)[panel] };
  }, setShareStatus);

  $('copy-link').addEventListener('click', copyLink);
  $('save-state').addEventListener('click', saveState);
  $('load-state').addEventListener('click', () => $('load-state-file').click());
  $('load-state-file').addEventListener('change', (/** @type {any} */ event) => {
    const file = event.target.files && event.target.files[0];
    if (file) loadFile(file);
    event.target.value = '';
  });

  // ------------------------------------------------------------ charts: export, read-out, zoom

  for (const [canvasId, spec] of charts) setUpChart(canvasId, spec);

  // Results marked stale once a field is edited (www/lib/stale.js).
  for (const decl of PANELS) {
    const runtime = panels.get(decl.name);
    if (!runtime) continue;
    const watch = watchStale({ main: $(`panel-${decl.id}`), key: decl.stateKey, current: () => keepStatus(decl.name, () => runtime.getState()), shown: () => resultStates.get(decl.name) });
    staleRefresh.set(decl.name, watch.refresh);
  }
  // Another tab: the header's messages and link were about the last one; the address takes the
  // new tab's result (or its #hash), so a copied address is of the panel shown.
  let tabShown = visiblePanel();
  tabCallbacks.push((name) => {
    if (name === tabShown) return;
    tabShown = name;
    if (document.body.dataset.shellReady !== 'true') return; // opening a link or figure
    setShareStatus('');
    $('share-link').hidden = true;
    $('share-link').value = '';
    if (embed) return;
    const shownState = resultStates.get(name);
    if (shownState) writeAddress(name, shownState);
    else {
      const hash = panelNamed(name)?.hash;
      history.replaceState(null, '', `${location.href.replace(/#.*$/, '')}${hash ? `#${hash}` : ''}`);
    }
  });

  // ------------------------------------------------------------ embed mode

  /** Enters embed mode for the chart `name` (an embed name); `fillStrip()` once its panel holds its state. */
  let fillStrip = () => /** @type {string | null} */ (null);
  function enterEmbed(/** @type {string} */ name) {
    const decl = /** @type {PanelDecl} */ (panelNamed(CHART_PANEL[name]));
    showTab(decl.name);
    fillStrip = embedPage(decl, name, query.get('controls'), setShareStatus);
  }
  /** After the embedded panel got its state: the control strip's fields, or why one is missing. */
  const embedReady = () => {
    const problem = fillStrip();
    if (problem) setShareStatus(problem, true);
  };
  /** The embed name to show for a state of `panel`: the one asked for, or that panel's main chart. */
  function embedFor(/** @type {string} */ panel) {
    if (embed === null || embed === 'auto' || !CHART_PANEL[embed]) return MAIN_CHART[panel];
    if (CHART_PANEL[embed] !== panel) {
      setShareStatus(`The ${embed} chart does not show a ${panel} state: showing the ${MAIN_CHART[panel]} chart instead.`, true);
      return MAIN_CHART[panel];
    }
    return embed;
  }

  // ------------------------------------------------------------ what the address asks for

  (async () => {
    const code = codec.fromHash(location.hash);
    const figure = query.get('figure');
    if (embed && embed !== 'auto' && !CHART_PANEL[embed]) {
      setShareStatus(`Unknown embed "${embed}": use one of auto, ${Object.keys(CHART_PANEL).join(', ')}`, true);
    }
    try {
      if (code) {
        const doc = await codec.decode(code);
        if (embed) enterEmbed(embedFor(doc.panel));
        applyState(doc, { run: autoRun(doc.panel) || Boolean(embed), label: 'From the link' });
        setShareStatus(`Opened the ${doc.panel} state from the link${autoRun(doc.panel) || embed ? '' : ': press Run to compute it'}.`);
        if (embed) embedReady();
      } else if (figure) {
        const panel = wasm.figurePreset(figure).panel;
        if (embed) enterEmbed(embedFor(panel));
        openFigure(figure, true);
        if (embed) embedReady();
        // A figure whose panel waits for Run (Fig. 17: tens of seconds) keeps its Run button, even chart only.
        if (embed && !autoRun(panel)) document.body.dataset.embedRun = 'manual';
      } else if (embed) {
        const name = CHART_PANEL[embed] ? embed : MAIN_CHART.single;
        enterEmbed(name);
        /** @type {PanelRuntime} */ (panels.get(CHART_PANEL[name])).run();
        embedReady();
      }
    } catch (e) {
      setShareStatus(`Cannot open the link: ${errorText(e)}. The page shows its defaults.`, true);
    }
    document.body.dataset.shellReady = 'true';
  })();
}


/** Export buttons, hover and keyboard read-out, and zoom for one registered chart. */
/**
 * @param {string} canvasId
 * @param {ChartSpec} spec
 */
function setUpChart(canvasId, spec) {
  const canvas = $(canvasId);
  if (!canvas) return;
  const box = canvas.closest('.chart-box');
  const panel = canvas.closest('.panel');
  const heading = panel.querySelector('h2');

  const tools = document.createElement('span');
  tools.className = 'chart-tools';
  const button = (/** @type {string} */ label, /** @type {string} */ what, /** @type {() => void} */ fn) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'secondary small';
    b.textContent = label;
    b.setAttribute('aria-label', `Export the ${spec.title} as ${what}`);
    b.dataset.export = `${canvasId}-${label.toLowerCase()}`;
    b.addEventListener('click', fn);
    tools.append(b);
    return b;
  };
  const drawn = () => framesOf(canvas) !== null;
  const png = button('PNG', 'PNG', () => {
    if (!drawn()) return setShareStatus(`The ${spec.title} is not drawn yet: run first.`, true);
    canvas.toBlob((/** @type {Blob | null} */ blob) => {
      if (!blob) return setShareStatus('The browser could not encode the PNG.', true);
      downloadBlob(`${spec.file}.png`, blob);
    }, 'image/png');
    return undefined;
  });
  const svg = button('SVG', 'SVG', () => {
    if (!drawn()) return setShareStatus(`The ${spec.title} is not drawn yet: run first.`, true);
    try {
      const [w, h] = layoutSize(canvas);
      download(`${spec.file}.svg`, 'image/svg+xml', spec.svg(w, h));
    } catch (e) {
      setShareStatus(`Cannot export the SVG: ${errorText(e)}`, true);
    }
    return undefined;
  });
  const panelDecl = PANELS.find((p) => canvas.closest(`#panel-${p.id}`));
  const pngDpi = pngForm({
    canvas, tools, after: heading, title: spec.title, file: spec.file, save: downloadBlob, say: setShareStatus,
    caption: () => captionFor(spec.title, panelDecl?.name || '', panelDecl ? resultStates.get(panelDecl.name) : null,
      panel.closest('main')?.querySelector('select option[data-opened]:checked, select[id$="preset"] option:checked')?.textContent || ''),
  });
  png.disabled = true;
  svg.disabled = true;
  pngDpi.disabled = true;
  onDrawn(canvas, () => {
    png.disabled = false;
    svg.disabled = false;
    pngDpi.disabled = false;
  });
  onCleared(canvas, () => {
    png.disabled = true;
    svg.disabled = true;
    pngDpi.disabled = true;
    marker.hidden = true;
    cursor = null;
    pointsCache = new Map();
    readout.textContent = hint;
    delete canvas.dataset.readout;
  });
  const spacer = heading.querySelector('.spacer');
  if (!spacer) {
    const s = document.createElement('span');
    s.className = 'spacer';
    heading.append(s);
  }
  heading.append(tools);

  // Read-out: a line under the chart (announced politely) and a floating label at the point.
  const readout = document.createElement('p');
  readout.className = 'readout';
  readout.id = `${canvasId}-readout`;
  readout.setAttribute('aria-live', 'polite');
  box.after(readout);
  const marker = document.createElement('div');
  marker.className = 'readout-marker';
  marker.hidden = true;
  box.append(marker);
  const tip = attachReadoutTip(canvas, box); // the read-out beside the cursor
  canvas.tabIndex = 0;
  canvas.setAttribute('aria-describedby', readout.id);
  const hint = spec.items
    ? 'Hover a bar, or focus the chart and use ←/→, for its values.'
    : `Hover or use ←/→ for the nearest point${spec.twoPlots ? ' (↑/↓ switch plots)' : ''}${spec.zoom ? '; drag across the diagram to zoom into that range and recompute it' : '; drag a box to zoom'} (Shift-drag pans, double-click resets).`;
  readout.textContent = hint;

  const toLayout = (/** @type {MouseEvent} */ event) => {
    const rect = canvas.getBoundingClientRect();
    const [w, h] = layoutSize(canvas);
    return [(event.clientX - rect.left) * (w / rect.width), (event.clientY - rect.top) * (h / rect.height)];
  };
  /** @returns {[number, number]} */
  const toCss = (/** @type {number} */ x, /** @type {number} */ y) => {
    const rect = canvas.getBoundingClientRect();
    const [w, h] = layoutSize(canvas);
    return [x * (rect.width / w), y * (rect.height / h)];
  };
  /** An axis from data [lo, hi] (log or linear) to pixels [p0, p1], and back. */
  const axis = (/** @type {number} */ lo, /** @type {number} */ hi, /** @type {boolean} */ log, /** @type {number} */ p0, /** @type {number} */ p1) => {
    const f = log ? Math.log10 : (/** @type {number} */ v) => v;
    const g = log ? (/** @type {number} */ v) => 10 ** v : (/** @type {number} */ v) => v;
    return {
      toPx: (/** @type {number} */ v) => p0 + ((f(v) - f(lo)) / (f(hi) - f(lo))) * (p1 - p0),
      fromPx: (/** @type {number} */ p) => g(f(lo) + ((p - p0) / (p1 - p0)) * (f(hi) - f(lo))),
    };
  };
  const frameAxes = (/** @type {PlotFrame} */ fr) => ({
    x: axis(fr.x[0], fr.x[1], fr.xLog, fr.left, fr.left + fr.width),
    y: axis(fr.y[0], fr.y[1], fr.yLog, fr.top + fr.height, fr.top),
  });
  const frameAt = (/** @type {number} */ x, /** @type {number} */ y) => (framesOf(canvas) || []).findIndex((fr) => x >= fr.left && x <= fr.left + fr.width && y >= fr.top && y <= fr.top + fr.height);
  const inFrame = (/** @type {PlotFrame} */ fr, /** @type {Point} */ p) => Number.isFinite(p.x) && Number.isFinite(p.y)
    && p.x >= Math.min(...fr.x) && p.x <= Math.max(...fr.x) && p.y >= Math.min(...fr.y) && p.y <= Math.max(...fr.y);
  // The points of each frame that are drawn inside it, in x order: built once per drawing (a
  // diagram has thousands), not on every mouse move.
  /** @type {Map<number, Point[]>} */
  let pointsCache = new Map();
  const framePoints = (/** @type {number} */ k) => {
    if (!pointsCache.has(k)) {
      const fr = (framesOf(canvas) || [])[k];
      const pts = fr && spec.points ? spec.points(k).filter((p) => inFrame(fr, p)).sort((a, b) => a.x - b.x || a.y - b.y) : [];
      pointsCache.set(k, pts);
    }
    return /** @type {Point[]} */ (pointsCache.get(k));
  };
  // A new drawing (a zoom, new data): the marker and the label were placed on the old one.
  onDrawn(canvas, () => { pointsCache = new Map(); marker.hidden = true; tip.hide(); });
  /** The read-out line (and, for scripts, the canvas's data-readout) says `text`. */
  const say = (/** @type {string} */ text) => {
    readout.textContent = text;
    canvas.dataset.readout = text;
    tip.say(text);
  };
  /** The keyboard's next index among n items, `step` ±1 from the cursor (or from an end). */
  const stepIndex = (/** @type {number} */ n, /** @type {number} */ step) => (cursor && cursor.i >= 0 ? (cursor.i + step + n) % n : step > 0 ? 0 : n - 1);
  const placeMarker = (/** @type {number} */ cx, /** @type {number} */ cy) => {
    marker.style.left = `${cx}px`;
    marker.style.top = `${cy}px`;
    marker.hidden = false;
  };
  const describe = (/** @type {PlotFrame} */ fr, /** @type {Point} */ p) => `${p.text ? `${p.text}: ` : ''}${fr.xLabel} = ${fmtValue(p.x)}, ${fr.yLabel} = ${fmtValue(p.y)}`;

  /** @param {PlotFrame} fr @param {number} k @param {Point} p @param {boolean} exact */
  function show(fr, k, p, exact) {
    const a = frameAxes(fr);
    placeMarker(...toCss(a.x.toPx(p.x), a.y.toPx(p.y)));
    marker.hidden = !exact;
    say(describe(fr, p));
    canvas.dataset.readoutFrame = String(k);
  }

  /** @param {number} k @param {number} x @param {number} y @returns {{ p: Point, d: number } | null} */
  function nearest(k, x, y) {
    const frames = framesOf(canvas) || [];
    const fr = frames[k];
    const points = framePoints(k);
    if (!fr || points.length === 0) return null;
    const a = frameAxes(fr);
    /** @type {{ p: Point, d: number } | null} */
    let best = null;
    /** @type {{ p: Point, d: number } | null} */
    let mark = null;
    for (const p of points) {
      const d = Math.hypot(a.x.toPx(p.x) - x, a.y.toPx(p.y) - y);
      if (!best || d < best.d) best = { p, d };
      if (p.mark && (!mark || d < mark.d)) mark = { p, d };
    }
    // The cursor on an impact marker reads the impact, not a sample of the line through it.
    return mark && best && mark.d <= best.d + MARK_PX ? mark : best;
  }

  /** @type {{ k: number, i: number } | null} */
  let cursor = null; // for the keyboard
  canvas.addEventListener('mousemove', (/** @type {MouseEvent} */ event) => {
    if (zoomer.dragging()) return;
    const [x, y] = toLayout(event);
    if (spec.hit) {
      const text = spec.hit(x, y);
      if (text) {
        say(text);
        return;
      }
    }
    const k = frameAt(x, y);
    if (k < 0) return;
    const fr = /** @type {PlotFrame[]} */ (framesOf(canvas))[k];
    const best = nearest(k, x, y);
    if (best && best.d <= 30) show(fr, k, best.p, true);
    else {
      const a = frameAxes(fr);
      show(fr, k, { x: a.x.fromPx(x), y: a.y.fromPx(y), text: 'cursor' }, false);
    }
  });
  canvas.addEventListener('mouseleave', () => { marker.hidden = true; tip.hide(); });
  canvas.addEventListener('keydown', (/** @type {KeyboardEvent} */ event) => {
    if (!['ArrowRight', 'ArrowLeft', 'ArrowUp', 'ArrowDown', 'Escape'].includes(event.key)) return;
    const frames = framesOf(canvas) || [];
    if (event.key === 'Escape') {
      marker.hidden = true;
      tip.hide();
      cursor = null;
      readout.textContent = hint;
      return;
    }
    event.preventDefault();
    if (spec.items) {
      // Bar charts: step through the bars (their centres in layout px).
      const items = spec.items();
      if (items.length === 0) return;
      const i = stepIndex(items.length, event.key === 'ArrowRight' || event.key === 'ArrowDown' ? 1 : -1);
      cursor = { k: 0, i };
      placeMarker(...toCss(items[i].x, items[i].y));
      say(items[i].text);
      return;
    }
    let k = cursor ? cursor.k : 0;
    if (event.key === 'ArrowUp' || event.key === 'ArrowDown') {
      // Charts with several plots (the Poincaré section and the impact map): switch plots.
      if (frames.length < 2) return;
      k = (k + (event.key === 'ArrowDown' ? 1 : -1) + frames.length) % frames.length;
      cursor = null;
    }
    const points = framePoints(k);
    if (points.length === 0) {
      readout.textContent = `No points in plot ${k + 1} of ${frames.length}.`;
      cursor = { k, i: -1 };
      return;
    }
    const i = stepIndex(points.length, event.key === 'ArrowLeft' ? -1 : 1);
    cursor = { k, i };
    show(frames[k], k, points[i], true);
  });

  // Zoom and pan on every chart (www/lib/zoom.js); a chart's own zoom(from, to) recomputes an x range.
  const zoomer = attachZoom({ canvas, box, tools, title: spec.title, recompute: spec.zoom, say: (text) => { readout.textContent = text; } });
}

