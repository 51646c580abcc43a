// @ts-check
// rattlelab page: the encoding of a panel's state in a URL fragment and in a saved file.
//
// A state document is `{ rattlelab: "page-state", version: 1, panel, state }`: `panel` one of
// the declared panels (www/panels.js: single, gearbox, bifurcation, map, optimisation, runup); `state`
// that panel's documents (SI) and view settings (see docs/web.md, "Page state"), and for the
// single pair and the gearbox optionally `pins`, the designs pinned as A and B. In a URL it is
// the fragment `#state=<code>`, `<code>` = "z" + base64url(deflate-raw(JSON)) where the browser
// has CompressionStream, else "j" + base64url(JSON in UTF-8); both are decoded everywhere.
// Imported by the shell, by www/embed.js and by the Node unit tests.
import { PANEL_NAMES } from './panels.js';
import { PIN_PANELS, checkState as checkPins } from './lib/compare.js';

/** @typedef {{ rattlelab: string, version: number, panel: string, state: any }} PageState */

export const KIND = 'page-state';
export const VERSION = 1;

function toBase64Url(/** @type {Uint8Array} */ bytes) {
  let bin = '';
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(/** @type {string} */ text) {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) throw new Error('the link is damaged: its state is not base64url text');
  const b64 = text.replace(/-/g, '+').replace(/_/g, '/') + '==='.slice((text.length + 3) % 4);
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return bytes;
}

/** @param {Uint8Array} bytes @param {CompressionStream | DecompressionStream} stream */
async function pipe(bytes, stream) {
  const out = new Blob([/** @type {BlobPart} */ (bytes)]).stream().pipeThrough(stream);
  return new Uint8Array(await new Response(out).arrayBuffer());
}

/** Checks a state document's envelope; returns it. Throws an Error in words. */
/** @param {any} doc @returns {PageState} */
export function check(doc) {
  if (!doc || typeof doc !== 'object' || Array.isArray(doc)) throw new Error('a page state must be a JSON object');
  if (doc.rattlelab !== KIND) throw new Error(`not a rattlelab page state (its "rattlelab" field must be "${KIND}")`);
  if (doc.version !== VERSION) throw new Error(`page state version ${JSON.stringify(doc.version)} is not supported (this page reads version ${VERSION})`);
  if (!PANEL_NAMES.includes(doc.panel)) throw new Error(`page state: panel must be one of ${PANEL_NAMES.join(', ')} (got ${JSON.stringify(doc.panel)})`);
  if (!doc.state || typeof doc.state !== 'object') throw new Error('page state: "state" must be an object');
  // The pinned pair A/B (www/lib/compare.js) of a single-pair or gearbox state.
  if (doc.state.pins !== undefined) {
    if (!PIN_PANELS.includes(doc.panel)) throw new Error(`page state: only a ${PIN_PANELS.join(' or ')} state holds pins`);
    checkPins(doc.panel, doc.state.pins);
  }
  return doc;
}

/** The state document of `panel` with `state`. */
/** @param {string} panel @param {any} state */
export function make(panel, state) {
  return check({ rattlelab: KIND, version: VERSION, panel, state });
}

/** A state document → the code that follows `#state=` in a URL. */
/** @param {PageState} doc */
export async function encode(doc) {
  const bytes = new TextEncoder().encode(JSON.stringify(check(doc)));
  if (typeof CompressionStream === 'function') {
    try {
      return `z${toBase64Url(await pipe(bytes, new CompressionStream('deflate-raw')))}`;
    } catch (e) {
      // A browser without the deflate-raw format: the uncompressed form below.
    }
  }
  return `j${toBase64Url(bytes)}`;
}

/** The code after `#state=` → the state document. Throws an Error in words. */
/** @param {string} code @returns {Promise<PageState>} */
export async function decode(code) {
  const kind = code.charAt(0);
  let bytes = fromBase64Url(code.slice(1));
  if (kind === 'z') {
    if (typeof DecompressionStream !== 'function') throw new Error('this browser cannot decompress the link (no DecompressionStream)');
    try {
      bytes = await pipe(bytes, new DecompressionStream('deflate-raw'));
    } catch (e) {
      throw new Error('the link is damaged: its state does not decompress');
    }
  } else if (kind !== 'j') {
    throw new Error('the link is damaged: its state code must start with z or j');
  }
  let doc;
  try {
    doc = JSON.parse(new TextDecoder().decode(bytes));
  } catch (e) {
    throw new Error('the link is damaged: its state is not JSON');
  }
  return check(doc);
}

/** The `#state=` code in a URL fragment, or null. */
/** @param {string | null | undefined} hash */
export function fromHash(hash) {
  const m = /(?:^#|&)state=([A-Za-z0-9_-]+)/.exec(hash || '');
  return m ? m[1] : null;
}
