// @ts-check
// rattlelab simulation worker: runs the wasm core off the main thread. The messages it takes and
// sends are in www/protocol.js (the jobs come from www/panels.js); each job's handler is in its
// panel's www/panels/<name>-jobs.js.
//
// Served over http this is a module worker that imports the wasm-bindgen `--target web` glue; in
// the offline file it is bundled (glue included) into one classic script run from a blob: URL.
import * as glue from './pkg/rattlelab.js';
import { PANELS } from './panels.js';
import { JOBS, errorToMessage } from './protocol.js';

/** @typedef {import('./lib/wasm.js').Wasm} Wasm */
/** @typedef {(wasm: Wasm, msg: any, post: (reply: object, transfer?: Transferable[]) => void) => void} JobHandler */

const scope = /** @type {any} */ (self);
/** @type {Record<string, JobHandler>} */
const handlers = {};
let ready = false;

/** Every panel's job handlers, checked against the declaration. */
async function loadHandlers() {
  for (const p of PANELS) {
    if (Object.keys(p.jobs).length === 0) continue;
    const mod = await import(`./panels/${p.name}-jobs.js`);
    for (const type of Object.keys(p.jobs)) {
      if (typeof mod.handlers[type] !== 'function') throw new Error(`panel ${p.name} declares job ${type} but www/panels/${p.name}-jobs.js has no handler for it`);
      handlers[type] = mod.handlers[type];
    }
  }
}
const loading = loadHandlers();

scope.onmessage = async (/** @type {MessageEvent} */ event) => {
  const msg = event.data;
  if (msg.type === 'init') {
    try {
      await loading;
      glue.initSync({ module: msg.module });
      ready = true;
      scope.postMessage({ type: 'ready' });
    } catch (e) {
      const error = errorToMessage(e);
      scope.postMessage({ type: 'error', id: null, job: null, error: { ...error, message: `cannot start the simulation: ${error.message}` } });
    }
    return;
  }
  const post = (/** @type {object} */ reply, /** @type {Transferable[]} */ transfer = []) =>
    scope.postMessage({ ...reply, id: msg.id, job: msg.job }, transfer);
  if (!ready || !JOBS[msg.type]) {
    post({ type: 'error', error: { message: ready ? `unknown job ${msg.type}` : 'the simulation module is not loaded', detail: null } });
    return;
  }
  try {
    handlers[msg.type](/** @type {Wasm} */ (/** @type {unknown} */ (glue)), msg, post);
  } catch (e) {
    post({ type: 'error', error: errorToMessage(e) });
  }
};
