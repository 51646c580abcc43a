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
 * Draws a chart with fn(canvas, pixelRatio) → frames and records them.
 * @template T
 * @param {HTMLCanvasElement} c
 * @param {(c: HTMLCanvasElement, ratio: number) => T} fn
 * @returns {T}
 */
export function paint(c, fn) {
  const out = fn(c, Number(c.dataset.pixelRatio) || 1);
  drawnFrames.set(c, Array.isArray(out) ? out : []);
  c.dataset.drawn = 'true';
  c.dataset.frames = JSON.stringify(drawnFrames.get(c)); // for scripts and tests
  for (const cb of drawnCallbacks.get(c) || []) cb();
  return out;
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
