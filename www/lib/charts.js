// @ts-check
// Chart canvases: sized to their CSS width and backed at the device pixel ratio, drawn with the
// wasm `draw…` exports, and the plot frames each drawing returns kept for read-outs and zoom
// (www/shell.js) and for scripts (`canvas.dataset.frames`).

/** Device pixels per CSS pixel for chart canvases (HiDPI screens), clamped to [1, 4]. */
export function pixelRatio() {
  const r = Number(window.devicePixelRatio) || 1;
  return Math.min(4, Math.max(1, r));
}

/**
 * Sizes a canvas to its CSS width (px, at least minWidth: by default 240, the smallest layout every
 * chart of the core draws at), height = width × aspect within [min, max] CSS px, with a backing
 * store of that size × the device pixel ratio, so charts are crisp on HiDPI screens. Returns the
 * pixel ratio the chart must be drawn with.
 * @param {HTMLCanvasElement} c
 */
export function fitCanvas(c, aspect = 0.5, min = 300, max = 560, minWidth = 240) {
  const width = Math.max(minWidth, Math.round(c.clientWidth || (c.parentElement && c.parentElement.clientWidth) || 900));
  const height = Math.round(Math.min(Math.max(width * aspect, min), max));
  const ratio = pixelRatio();
  const w = Math.round(width * ratio);
  const h = Math.round(height * ratio);
  if (c.width !== w) c.width = w;
  if (c.height !== h) c.height = h;
  c.dataset.pixelRatio = String(ratio);
  return ratio;
}

/** The layout size of a canvas's chart in CSS px: its pixel size over its pixel ratio. */
export function layoutSize(/** @type {HTMLCanvasElement} */ c) {
  const ratio = Number(c.dataset.pixelRatio) || 1;
  return [Math.round(c.width / ratio), Math.round(c.height / ratio)];
}

/** @typedef {import('../../packaging/node/rattlelab').PlotFrame} PlotFrame */

/** @type {WeakMap<HTMLCanvasElement, PlotFrame[]>} */
const drawnFrames = new WeakMap();
/** @type {WeakMap<HTMLCanvasElement, (() => void)[]>} */
const drawnCallbacks = new WeakMap();
/** @type {WeakMap<HTMLCanvasElement, (() => void)[]>} */
const clearedCallbacks = new WeakMap();

/**
 * The trailing `opts` of a wasm `draw…` export (docs/web.md, "Chart geometry"): `range` the zoom
 * window in the chart's display units, `caption` a line drawn under the chart.
 * @typedef {{ range?: { x?: [number, number], y?: [number, number] }, caption?: string }} DrawOpts
 */
/** @typedef {(c: HTMLCanvasElement, ratio: number, opts?: DrawOpts) => any} DrawFn */

/** @type {WeakMap<HTMLCanvasElement, DrawFn>} */
const drawFns = new WeakMap();
/** @type {WeakMap<HTMLCanvasElement, DrawOpts['range']>} */
const ranges = new WeakMap();

/** The zoom window of c (display units), or undefined when it shows its whole data. */
export const rangeOf = (/** @type {HTMLCanvasElement} */ c) => ranges.get(c);

/**
 * Sets c's zoom window (undefined: the whole data) and draws it again when it is drawn. Returns
 * whether it was drawn.
 * @param {HTMLCanvasElement} c
 * @param {DrawOpts['range']} range
 */
export function setRange(c, range) {
  if (range && (range.x || range.y)) ranges.set(c, range);
  else ranges.delete(c);
  return redraw(c);
}

/** @type {WeakMap<HTMLCanvasElement, number>} */
const drawMs = new WeakMap();

/**
 * The pause (ms) before the next redraw of c while a job streams results into it: `base`, or four
 * times its last drawing's duration when that is longer, so redrawing a chart whose drawing
 * grows with the data never takes more than a fifth of the main thread.
 */
export const liveDelay = (/** @type {HTMLCanvasElement} */ c, /** @type {number} */ base) => Math.max(base, 4 * (drawMs.get(c) || 0));

/** The draw options for c's own canvas: its zoom window, if any (undefined otherwise). */
const optsOf = (/** @type {HTMLCanvasElement} */ c) => {
  const range = ranges.get(c);
  return range ? { range } : undefined;
};

/**
 * Draws a chart with fn(canvas, pixelRatio, opts) → frames and records them. `opts` carries the
 * canvas's zoom window (www/lib/zoom.js) when it has one; fn passes it on as the draw export's
 * trailing argument. fn is kept, so the chart can be drawn again (zoom) or onto another canvas
 * (PNG export at a chosen resolution).
 * @template T
 * @param {HTMLCanvasElement} c
 * @param {(c: HTMLCanvasElement, ratio: number, opts?: DrawOpts) => T} fn
 * @returns {T}
 */
export function paint(c, fn) {
  const t0 = performance.now();
  const out = fn(c, Number(c.dataset.pixelRatio) || 1, optsOf(c));
  drawMs.set(c, performance.now() - t0);
  drawFns.set(c, fn);
  drawnFrames.set(c, Array.isArray(out) ? out : []);
  c.dataset.drawn = 'true';
  c.dataset.frames = JSON.stringify(drawnFrames.get(c)); // for scripts and tests
  // The time response says which view it drew (absolute x or the gap z = x − y): its read-out
  // points and scripts follow it.
  const view = out && /** @type {any} */ (out).view;
  if (typeof view === 'string') c.dataset.view = view;
  else delete c.dataset.view;
  for (const cb of drawnCallbacks.get(c) || []) cb();
  return out;
}

/** Draws c again with its last drawing function (and its zoom window); false when it is not drawn. */
export function redraw(/** @type {HTMLCanvasElement} */ c) {
  const fn = drawFns.get(c);
  if (!fn || !drawnFrames.has(c)) return false;
  paint(c, fn);
  return true;
}

/**
 * Draws c's chart onto `target` (a detached canvas of the wanted pixel size) laid out at
 * target's size ÷ ratio, with c's zoom window and `extra` options; returns its frames. Nothing of
 * c changes. Throws when c is not drawn.
 * @param {HTMLCanvasElement} c
 * @param {HTMLCanvasElement} target
 * @param {number} ratio
 * @param {DrawOpts} [extra]
 */
export function drawOnto(c, target, ratio, extra = {}) {
  const fn = drawFns.get(c);
  if (!fn || !drawnFrames.has(c)) throw new Error('the chart is not drawn');
  const range = ranges.get(c);
  const opts = { ...(range ? { range } : {}), ...extra };
  return fn(target, ratio, Object.keys(opts).length ? opts : undefined);
}

/** Calls cb after every drawing of c (at once if it is drawn). */
export function onDrawn(/** @type {HTMLCanvasElement} */ c, /** @type {() => void} */ cb) {
  if (!drawnCallbacks.has(c)) drawnCallbacks.set(c, []);
  /** @type {(() => void)[]} */ (drawnCallbacks.get(c)).push(cb);
  if (drawnFrames.has(c)) cb();
}

/** Forgets a canvas's chart (its result is gone): exports and read-outs are off until it is drawn again. */
export function unpaint(/** @type {HTMLCanvasElement} */ c) {
  drawnFrames.delete(c);
  drawFns.delete(c);
  ranges.delete(c); // another result: its zoom starts from all its data
  delete c.dataset.drawn;
  delete c.dataset.frames;
  for (const cb of clearedCallbacks.get(c) || []) cb();
}

/** Calls cb whenever c's chart is forgotten. */
export function onCleared(/** @type {HTMLCanvasElement} */ c, /** @type {() => void} */ cb) {
  if (!clearedCallbacks.has(c)) clearedCallbacks.set(c, []);
  /** @type {(() => void)[]} */ (clearedCallbacks.get(c)).push(cb);
}

/** The frames of c's last drawing, or null when it is not drawn. */
export const frames = (/** @type {HTMLCanvasElement} */ c) => drawnFrames.get(c) ?? null;
