// @ts-check
// Loading the wasm core on the main thread, and starting workers that share its compiled module.
//
// Two ways to load: served over http (the wasm-bindgen `--target web` glue in www/pkg/ is an ES
// module; the .wasm is fetched from pkg/), or the offline bundle dist/rattlelab.html, whose
// bundler (scripts/bundle_offline.py) defines globalThis.RATTLELAB_OFFLINE = { wasmBase64,
// workerSource } before this code: the .wasm comes from that base64 text and every worker from a
// blob: URL of the bundled worker source.
import * as glue from '../pkg/rattlelab.js';

/** The JS API of the core, typed by the hand-written declarations of the Node package. */
/** @typedef {typeof import('../../packaging/node/rattlelab')} Wasm */

/** The wasm exports (usable once {@link loadWasm} has resolved). */
export const wasm = /** @type {Wasm} */ (/** @type {unknown} */ (glue));

/** @type {{ wasmBase64: string, workerSource: string } | null} */
const OFFLINE = /** @type {any} */ (globalThis).RATTLELAB_OFFLINE || null;

/** @type {WebAssembly.Module | null} compiled once, shared with every worker */
let compiled = null;

function base64ToBytes(/** @type {string} */ b64) {
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return bytes;
}

/** Compiles and instantiates the core on this thread. Throws an Error in words. */
export async function loadWasm() {
  if (OFFLINE) {
    compiled = await WebAssembly.compile(base64ToBytes(OFFLINE.wasmBase64));
  } else {
    if (location.protocol === 'file:') throw new Error('this page needs a web server; for use without one open dist/rattlelab.html');
    const response = await fetch(new URL('../pkg/rattlelab_bg.wasm', import.meta.url));
    if (!response.ok) throw new Error(`cannot load pkg/rattlelab_bg.wasm (HTTP ${response.status}); run scripts/build-web.sh`);
    compiled = await WebAssembly.compile(await response.arrayBuffer());
  }
  glue.initSync({ module: compiled });
}

/**
 * A new simulation worker (www/worker.js; offline a blob: of its bundled source), sent the
 * compiled module with `init`: it answers `ready` (see www/protocol.js).
 * @param {(event: MessageEvent) => void} onMessage
 */
export function newWorker(onMessage) {
  let worker;
  if (OFFLINE) {
    const url = URL.createObjectURL(new Blob([OFFLINE.workerSource], { type: 'text/javascript' }));
    worker = new Worker(url);
    URL.revokeObjectURL(url);
  } else {
    worker = new Worker(new URL('../worker.js', import.meta.url), { type: 'module' });
  }
  worker.onmessage = onMessage;
  worker.postMessage({ type: 'init', module: compiled });
  return worker;
}
