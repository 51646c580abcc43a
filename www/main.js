// @ts-check
// rattlelab page: the entry module. Builds the tabs and panels from the declaration
// (www/panels.js), loads the wasm core, starts every panel's code (www/panels/<name>.js) and then
// the shell (links, saved states, figures, chart tools, embed mode; www/shell.js).
//
// Served, the browser loads these ES modules as they are; the offline file dist/rattlelab.html
// holds them bundled into one classic script (scripts/bundle_offline.py, with esbuild).
import { PANELS } from './panels.js';
import { loadWasm, wasm } from './lib/wasm.js';
import { prestart } from './lib/jobs.js';
import { POOL_SIZE } from './lib/sweep.js';
import { mountPanels, panelContext, startShell, showTab, hashTab } from './shell.js';
import { $ } from './lib/dom.js';
import { setStatus } from './lib/status.js';
import { errorText } from './lib/messages.js';

/** Writes `text` into every status line of panel `id`'s element. */
function panelStatus(/** @type {string} */ id, /** @type {string} */ text) {
  document.querySelectorAll(`#panel-${id} .status`).forEach((el) => setStatus(/** @type {HTMLElement} */ (el), text, true));
}

// The panels' elements exist from the start (before the load event); their code runs once the
// wasm core is loaded.
mountPanels();
$('boot-note').remove();

async function main() {
  try {
    await loadWasm();
  } catch (e) {
    for (const p of PANELS) panelStatus(p.id, `Cannot load the simulation module: ${errorText(e)}`);
    return;
  }
  // For scripts and the e2e tests: the JS API of the loaded core.
  /** @type {any} */ (globalThis).rattlelabWasm = wasm;

  /** @type {Map<string, import('./shell.js').PanelRuntime>} */
  const runtimes = new Map();
  for (const decl of PANELS) {
    try {
      const mod = await import(`./panels/${decl.name}.js`);
      runtimes.set(decl.name, mod.init(panelContext(decl)));
    } catch (e) {
      panelStatus(decl.id, `Cannot start this tab: ${errorText(e)}`);
    }
  }
  // Workers for the first run of a pooled panel (a sweep, a map, …), started now so that Run does
  // not wait for them (the single-pair and gearbox tabs started their own above).
  prestart(POOL_SIZE);
  try {
    startShell(runtimes);
  } catch (e) {
    setStatus($('share-status'), `The page's sharing tools failed to start: ${errorText(e)}`, true);
  }
  const tab = hashTab();
  if (tab) showTab(tab);
}

main();
