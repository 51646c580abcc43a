// @ts-check
// rattlelab page: design A vs B. Each comparable panel (single pair, gearbox) holds at most two
// pinned designs, A and B; every chart of the panel draws both, a difference table lists A, B and
// A − B, and the pair travels in the shareable link and the saved state (www/state-codec.js).
// This module only holds the pins and tells listeners when they change; it touches no DOM, so
// the audio A/B toggle, the panels and the Node unit tests share it.

/**
 * A pinned design: its label (shown in legends and tables), the panel it belongs to and the
 * normalised JSON text of its document (a scenario for `single`, a gearbox document for `gearbox`).
 * @typedef {{ label: string, panel: 'single' | 'gearbox', doc: string }} Pin
 */
/** @typedef {{ a: Pin | null, b: Pin | null }} PinPair */

/** The panels that can hold pins. */
export const PIN_PANELS = /** @type {const} */ (['single', 'gearbox']);
/** The two slots. */
export const SLOTS = /** @type {const} */ (['a', 'b']);

/** @type {Map<string, PinPair>} */
const pins = new Map();
/** @type {Set<(panel: string) => void>} */
const listeners = new Set();

/** Throws unless `panel` is one of PIN_PANELS. @param {string} panel */
function checkPanel(panel) {
  if (!PIN_PANELS.includes(/** @type {any} */ (panel))) {
    throw new Error(`pin: panel must be one of ${PIN_PANELS.join(', ')} (got ${JSON.stringify(panel)})`);
  }
}

/**
 * Checks a pin (or null) for `panel`; returns a frozen copy. Throws an Error in words naming the field.
 * @param {string} panel @param {any} p @returns {Pin | null}
 */
export function checkPin(panel, p) {
  if (p === null || p === undefined) return null;
  if (!p || typeof p !== 'object' || Array.isArray(p)) throw new Error('pin: a pin must be an object { label, panel, doc }');
  if (typeof p.label !== 'string' || p.label.trim() === '') throw new Error('pin: "label" must be a non-empty string');
  if (p.panel !== panel) throw new Error(`pin: "panel" must be ${JSON.stringify(panel)} (got ${JSON.stringify(p.panel)})`);
  if (typeof p.doc !== 'string') throw new Error('pin: "doc" must be the JSON text of the design');
  try {
    JSON.parse(p.doc);
  } catch (e) {
    throw new Error('pin: "doc" is not JSON text');
  }
  return Object.freeze({ label: p.label, panel: /** @type {Pin['panel']} */ (p.panel), doc: p.doc });
}

/**
 * The designs pinned on `panel` as A and B (null where the slot is empty).
 * @param {string} panel @returns {PinPair}
 */
export function pinned(panel) {
  checkPanel(panel);
  const pair = pins.get(panel);
  return { a: pair ? pair.a : null, b: pair ? pair.b : null };
}

/**
 * Pins `p` as design `slot` ('a' or 'b') of `panel`, or clears the slot with null. Listeners
 * are told (with the panel's name) only when the slot's content changes.
 * @param {string} panel @param {'a' | 'b'} slot @param {Pin | null} p
 */
export function pin(panel, slot, p) {
  checkPanel(panel);
  if (slot !== 'a' && slot !== 'b') throw new Error(`pin: slot must be "a" or "b" (got ${JSON.stringify(slot)})`);
  const next = checkPin(panel, p);
  const pair = pinned(panel);
  const prev = pair[slot];
  if (prev === next || (prev && next && prev.label === next.label && prev.doc === next.doc)) return;
  pair[slot] = next;
  if (pair.a || pair.b) pins.set(panel, pair);
  else pins.delete(panel);
  for (const fn of [...listeners]) {
    try {
      fn(panel);
    } catch (e) {
      console.error('pin listener failed', e);
    }
  }
}

/** Clears both slots of `panel`. @param {string} panel */
export function clear(panel) {
  pin(panel, 'a', null);
  pin(panel, 'b', null);
}

/**
 * Calls `fn(panel)` after every change of a pin; returns the function that unsubscribes it.
 * @param {(panel: string) => void} fn @returns {() => void}
 */
export function onPinChange(fn) {
  listeners.add(fn);
  return () => {
    listeners.delete(fn);
  };
}

/**
 * The pins of `panel` as stored in a page state (`state.pins`): `{ a?: { label, doc }, b?: … }`
 * with each document as a JSON object (readable in a saved file), or undefined when nothing is
 * pinned (so an unpinned state stays as it was).
 * @param {string} panel @returns {{ a?: { label: string, doc: any }, b?: { label: string, doc: any } } | undefined}
 */
export function toState(panel) {
  const p = pinned(panel);
  if (!p.a && !p.b) return undefined;
  /** @type {{ a?: { label: string, doc: any }, b?: { label: string, doc: any } }} */
  const out = {};
  for (const slot of SLOTS) {
    const x = p[slot];
    if (x) out[slot] = { label: x.label, doc: JSON.parse(x.doc) };
  }
  return out;
}

/**
 * Checks a page state's `pins` for `panel` (undefined or null: none) and each pinned document
 * with `validate` (the core's check of the panel's document, which throws its error); returns
 * the pins ready for {@link fromState}. Throws an Error in words, changing nothing.
 * @param {string} panel @param {any} stored @param {(doc: string) => unknown} [validate]
 * @returns {PinPair}
 */
export function checkState(panel, stored, validate) {
  checkPanel(panel);
  if (stored === undefined || stored === null) return { a: null, b: null };
  if (typeof stored !== 'object' || Array.isArray(stored)) throw new Error('page state: "pins" must be an object { a, b }');
  const extra = Object.keys(stored).filter((k) => !SLOTS.includes(/** @type {any} */ (k)));
  if (extra.length) throw new Error(`page state: "pins" has only the slots a and b (got ${JSON.stringify(extra[0])})`);
  /** @type {PinPair} */
  const out = { a: null, b: null };
  for (const slot of SLOTS) {
    const x = stored[slot];
    if (x === undefined || x === null) continue;
    if (typeof x !== 'object' || Array.isArray(x)) throw new Error(`page state: pins.${slot} must be an object { label, doc }`);
    const doc = typeof x.doc === 'string' ? x.doc : x.doc && typeof x.doc === 'object' ? JSON.stringify(x.doc, null, 2) : null;
    if (doc === null) throw new Error(`page state: pins.${slot}.doc must be the pinned design's document`);
    let p;
    try {
      p = checkPin(panel, { label: x.label, panel, doc });
    } catch (e) {
      throw new Error(`page state: pins.${slot}: ${/** @type {Error} */ (e).message.replace(/^pin: /, '')}`);
    }
    if (validate) {
      try {
        validate(doc);
      } catch (e) {
        throw new Error(`page state: pins.${slot} (design ${slot.toUpperCase()}): ${e instanceof Error ? e.message : String(e)}`);
      }
    }
    out[slot] = p;
  }
  return out;
}

/**
 * Restores the pins of `panel` from a page state's `pins` (undefined or null clears them), as
 * {@link checkState} checks them. Throws an Error in words, before changing anything.
 * @param {string} panel @param {any} stored
 */
export function fromState(panel, stored) {
  const p = checkState(panel, stored);
  pin(panel, 'a', p.a);
  pin(panel, 'b', p.b);
}
