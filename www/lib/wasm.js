// @ts-check
// Loading the wasm core on the main thread, and starting workers that share its compiled module.
//
// Two ways to load: served over http (the wasm-bindgen `--target web` glue in www/pkg/ is an ES
// module; the .wasm is fetched from pkg/), or the offline bundle dist/rattlelab.html, whose
// bundler (scripts/bundle_offline.py) defines globalThis.RATTLELAB_OFFLINE before this code: the
// .wasm and the bundled worker source each gzip-compressed as base64 (`wasmGzip`, `workerGzip`,
// inflated here with the browser's DecompressionStream), or uncompressed (`wasmBase64`,
// `workerSource`); every worker starts from a blob: URL of the worker source. The module is
// compiled once (served: while it downloads, `compileStreaming`) and sent to every worker.
import * as glue from '../pkg/rattlelab.js';

/** The JS API of the core, typed by the hand-written declarations of the Node package. */
/** @typedef {typeof import('../../packaging/node/rattlelab')} Wasm */

/** The wasm exports (usable once {@link loadWasm} has resolved). */
export const wasm = /** @type {Wasm} */ (/** @type {unknown} */ (glue));

/** @type {{ wasmBase64?: string, workerSource?: string, wasmGzip?: string, workerGzip?: string } | null} */
const OFFLINE = /** @type {any} */ (globalThis).RATTLELAB_OFFLINE || null;

/** @type {WebAssembly.Module | null} compiled once, shared with every worker */
let compiled = null;

function base64ToBytes(/** @type {string} */ b64) {
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return bytes;
}

/** The bytes of gzip data (base64) inflated by the browser's DecompressionStream. */
async function inflate(/** @type {string} */ b64) {
  const stream = new Blob([base64ToBytes(b64)]).stream().pipeThrough(new DecompressionStream('gzip'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

/** The served .wasm compiled while it downloads (`compileStreaming`), else after it has. */
async function compileServed() {
  const url = new URL('../pkg/rattlelab_bg.wasm', import.meta.url);
  const response = await fetch(url);
  if (!response.ok) throw new Error(`cannot load pkg/rattlelab_bg.wasm (HTTP ${response.status}); run scripts/build-web.sh`);
  if (WebAssembly.compileStreaming && response.headers.get('content-type') === 'application/wasm') {
    return WebAssembly.compileStreaming(response);
  }
  return WebAssembly.compile(await response.arrayBuffer());
}

/** Compiles and instantiates the core on this thread. Throws an Error in words. */
export async function loadWasm() {
  if (OFFLINE) {
    const worker = OFFLINE.workerGzip ? inflate(OFFLINE.workerGzip) : null;
    const bytes = OFFLINE.wasmGzip ? await inflate(OFFLINE.wasmGzip) : base64ToBytes(OFFLINE.wasmBase64 || '');
    compiled = await WebAssembly.compile(bytes);
    if (worker) OFFLINE.workerSource = new TextDecoder().decode(await worker);
  } else {
    if (location.protocol === 'file:') throw new Error('this page needs a web server; for use without one open dist/rattlelab.html');
    compiled = await compileServed();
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
    const url = URL.createObjectURL(new Blob([OFFLINE.workerSource || ''], { type: 'text/javascript' }));
    worker = new Worker(url);
    URL.revokeObjectURL(url);
  } else {
    worker = new Worker(new URL('../worker.js', import.meta.url), { type: 'module' });
  }
  worker.onmessage = onMessage;
  worker.postMessage({ type: 'init', module: compiled });
  return worker;
}
