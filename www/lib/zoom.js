// @ts-check
// Zoom and pan on every chart, built on the draw exports' trailing `opts.range` (the zoom window
// in the chart's display units, docs/web.md "Chart geometry"): www/lib/charts.js keeps each
// canvas's window and draws it again through the chart's own drawing function, so the core lays
// out the axes, ticks and clipping of the window itself.
//
// Gestures (the read-out keeps plain ←/→/↑/↓ and Esc):
// - drag a box inside a plot: zoom into it (a box thinner than 6 px in one direction zooms the
//   other axis only); on a chart with a `zoom(lo, hi)` hook (the bifurcation diagram) the x part
//   recomputes that range instead, and the y part zooms the view;
// - Shift-drag: pan; Shift+←/→/↑/↓ on the focused chart: pan by a tenth of the window;
// - Ctrl+wheel (a trackpad pinch) around the cursor, the + and − buttons, or the + and − keys: zoom in
//   or out by 1.25;
// - double-click, the Reset button or the 0 key: back to the whole data.
// Zoomed limits are rounded outwards to the precision one pixel resolves (roundOut), so a window
// reads 0.26–0.29 mm, not 0.2601734…; the window is written into `canvas.dataset.zoom` (JSON) for
// scripts and shown beside the buttons.
import { frames as framesOf, layoutSize, rangeOf, setRange, onDrawn, onCleared } from './charts.js';
import { fmtValue } from './format.js';

/** @typedef {import('./charts.js').PlotFrame} PlotFrame */
/** @typedef {{ x?: [number, number], y?: [number, number] }} Range */

/**
 * A limit rounded to the precision `pixel` (data units per pixel) resolves: to a multiple of the
 * largest 1, 2 or 5 × 10^k not above one pixel, downwards (`dir` −1) or upwards (+1). So a zoom
 * limit is within one pixel of where the mouse left it, with no more digits than a pixel shows.
 */
export function roundOut(/** @type {number} */ v, /** @type {number} */ pixel, /** @type {number} */ dir) {
  if (!Number.isFinite(v) || !(pixel > 0) || !Number.isFinite(pixel)) return v;
  const p = 10 ** Math.floor(Math.log10(pixel));
  const step = [5, 2, 1].map((m) => m * p).find((s) => s <= pixel) || p;
  const k = dir < 0 ? Math.floor(v / step + 1e-9) : Math.ceil(v / step - 1e-9);
  // Written with the step's decimals, so 0.1 × 3 reads 0.3, not 0.30000000000000004.
  const decimals = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
  return Number((k * step).toFixed(Math.min(20, decimals)));
}

/**
 * The axis [lo, hi] (data units, lo < hi) zoomed by `factor` (< 1 in, > 1 out) around `at`
 * (data units), on a log axis in decades.
 * @returns {[number, number]}
 */
export function zoomAxis(/** @type {[number, number]} */ [lo, hi], /** @type {number} */ factor, /** @type {number} */ at, log = false) {
  const f = log ? Math.log10 : (/** @type {number} */ v) => v;
  const g = log ? (/** @type {number} */ v) => 10 ** v : (/** @type {number} */ v) => v;
  const a = f(lo);
  const b = f(hi);
  const c = f(at);
  return [g(c + (a - c) * factor), g(c + (b - c) * factor)];
}

/** The axis [lo, hi] shifted by `delta` of its span (linear, or in decades on a log axis). @returns {[number, number]} */
export function panAxis(/** @type {[number, number]} */ [lo, hi], /** @type {number} */ delta, log = false) {
  if (log) {
    const d = (Math.log10(hi) - Math.log10(lo)) * delta;
    return [lo * 10 ** d, hi * 10 ** d];
  }
  const d = (hi - lo) * delta;
  return [lo + d, hi + d];
}

/** An axis from data [lo, hi] (log or linear) to pixels [p0, p1], and back. */
function axis(/** @type {number} */ lo, /** @type {number} */ hi, /** @type {boolean} */ log, /** @type {number} */ p0, /** @type {number} */ p1) {
  const f = log ? Math.log10 : (/** @type {number} */ v) => v;
  const g = log ? (/** @type {number} */ v) => 10 ** v : (/** @type {number} */ v) => v;
  return {
    toPx: (/** @type {number} */ v) => p0 + ((f(v) - f(lo)) / (f(hi) - f(lo))) * (p1 - p0),
    fromPx: (/** @type {number} */ p) => g(f(lo) + ((p - p0) / (p1 - p0)) * (f(hi) - f(lo))),
  };
}

/** The frame's axes as data ↔ layout-px mappings. */
export const frameAxes = (/** @type {PlotFrame} */ fr) => ({
  x: axis(fr.x[0], fr.x[1], fr.xLog, fr.left, fr.left + fr.width),
  y: axis(fr.y[0], fr.y[1], fr.yLog, fr.top + fr.height, fr.top),
});

/** The window `range` in words: "x 0.26–0.29, y 0–1.2". */
export function rangeWords(/** @type {Range | undefined} */ range) {
  if (!range) return '';
  const part = (/** @type {string} */ n, /** @type {[number, number] | undefined} */ r) => (r ? `${n} ${fmtValue(r[0])} – ${fmtValue(r[1])}` : null);
  return [part('x', range.x), part('y', range.y)].filter(Boolean).join(', ');
}

/**
 * Zoom and pan for one chart canvas (see the module comment).
 * @param {object} o
 * @param {HTMLCanvasElement} o.canvas
 * @param {HTMLElement} o.box        the chart's positioned box (the drag band goes in it)
 * @param {HTMLElement} o.tools      the heading's tool strip (the buttons go in it)
 * @param {string} o.title           the chart's title, for the buttons' labels
 * @param {(lo: number, hi: number) => string} [o.recompute]  the chart's own x zoom (recomputes that range), returning what it did
 * @param {(text: string) => void} o.say   writes the read-out line
 * @returns {{ dragging: () => boolean }}
 */
export function attachZoom({ canvas, box, tools, title, recompute, say }) {
  const toLayout = (/** @type {MouseEvent} */ event) => {
    const rect = canvas.getBoundingClientRect();
    const [w, h] = layoutSize(canvas);
    return [(event.clientX - rect.left) * (w / rect.width), (event.clientY - rect.top) * (h / rect.height)];
  };
  const cssScale = () => {
    const rect = canvas.getBoundingClientRect();
    const [w] = layoutSize(canvas);
    return rect.width / w;
  };
  const frameAt = (/** @type {number} */ x, /** @type {number} */ y) => (framesOf(canvas) || []).findIndex((fr) => Array.isArray(fr.x) && x >= fr.left && x <= fr.left + fr.width && y >= fr.top && y <= fr.top + fr.height);

  const strip = document.createElement('span');
  strip.className = 'zoom-tools';
  const words = document.createElement('span');
  words.className = 'zoom-range';
  words.setAttribute('aria-live', 'polite');
  const button = (/** @type {string} */ label, /** @type {string} */ what, /** @type {string} */ key, /** @type {() => void} */ fn) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'secondary small';
    b.textContent = label;
    b.setAttribute('aria-label', `${what} the ${title}`);
    b.dataset.zoom = `${canvas.id}-${key}`;
    b.addEventListener('click', fn);
    b.disabled = true;
    strip.append(b);
    return b;
  };
  /** The frame zoom acts on: the one under the last pointer, else the first. */
  let activeFrame = 0;
  const frame = () => (framesOf(canvas) || [])[activeFrame] || (framesOf(canvas) || [])[0];
  const centre = (/** @type {PlotFrame} */ fr) => {
    const a = frameAxes(fr);
    return [a.x.fromPx(fr.left + fr.width / 2), a.y.fromPx(fr.top + fr.height / 2)];
  };
  const zoomBy = (/** @type {number} */ factor, /** @type {number[] | null} */ at = null) => {
    const fr = frame();
    if (!fr) return;
    const [cx, cy] = at || centre(fr);
    apply(fr, { x: zoomAxis(fr.x, factor, cx, fr.xLog), y: zoomAxis(fr.y, factor, cy, fr.yLog) });
  };
  const zoomIn = button('+', 'Zoom into', 'in', () => zoomBy(1 / 1.25));
  const zoomOut = button('−', 'Zoom out of', 'out', () => zoomBy(1.25));
  const reset = button('Reset', 'Show all the data of', 'reset', () => apply(null, undefined));
  strip.prepend(words);
  tools.prepend(strip);

  /** Shows the window (rounded outwards to a pixel's precision) and draws it. */
  function apply(/** @type {PlotFrame | null} */ fr, /** @type {Range | undefined} */ range) {
    let r = range;
    if (fr && r) {
      const px = (/** @type {[number, number]} */ ax, /** @type {number} */ size, /** @type {boolean} */ log) => (log ? 0 : Math.abs(ax[1] - ax[0]) / Math.max(1, size));
      /** @type {Range} */
      const out = {};
      if (r.x) out.x = fr.xLog ? r.x : [roundOut(r.x[0], px(r.x, fr.width, false), -1), roundOut(r.x[1], px(r.x, fr.width, false), 1)];
      if (r.y) out.y = fr.yLog ? r.y : [roundOut(r.y[0], px(r.y, fr.height, false), -1), roundOut(r.y[1], px(r.y, fr.height, false), 1)];
      r = out;
    }
    setRange(canvas, r);
    show();
  }
  function show() {
    const r = rangeOf(canvas);
    // A chart that returns no plot frame (the gearbox totals give their bars' boxes) cannot be
    // mapped back to data: nothing to zoom.
    const drawn = (framesOf(canvas) || []).some((f) => f && typeof f.left === 'number' && Array.isArray(f.x));
    zoomIn.disabled = !drawn;
    zoomOut.disabled = !drawn;
    reset.disabled = !r;
    words.textContent = r ? `zoomed: ${rangeWords(r)}` : '';
    if (r) canvas.dataset.zoom = JSON.stringify(r);
    else delete canvas.dataset.zoom;
  }
  onDrawn(canvas, show);
  onCleared(canvas, show);

  // Drag: a box (zoom) or, with Shift, a pan.
  const band = document.createElement('div');
  band.className = 'zoom-band';
  band.hidden = true;
  box.append(band);
  /** @type {{ k: number, x0: number, y0: number, x1: number, y1: number, pan: boolean, start?: PlotFrame } | null} */
  let drag = null;
  let panFrame = 0;
  // The click that ends a drag is the drag's, not the chart's (a gearbox bar would open its idler).
  let swallowClick = false;
  canvas.addEventListener('click', (/** @type {MouseEvent} */ event) => {
    if (!swallowClick) return;
    swallowClick = false;
    event.stopImmediatePropagation();
    event.preventDefault();
  }, true);
  canvas.addEventListener('pointerdown', (/** @type {PointerEvent} */ event) => {
    swallowClick = false;
    if (event.button !== 0) return;
    const [x, y] = toLayout(event);
    const k = frameAt(x, y);
    if (k < 0) return;
    activeFrame = k;
    const fr = /** @type {PlotFrame[]} */ (framesOf(canvas))[k];
    drag = { k, x0: x, y0: y, x1: x, y1: y, pan: event.shiftKey, start: fr };
    canvas.setPointerCapture(event.pointerId);
  });
  canvas.addEventListener('pointermove', (/** @type {PointerEvent} */ event) => {
    if (!drag) return;
    const d = drag;
    const fr = /** @type {PlotFrame} */ (d.start);
    const [x, y] = toLayout(event);
    d.x1 = Math.min(Math.max(x, fr.left), fr.left + fr.width);
    d.y1 = Math.min(Math.max(y, fr.top), fr.top + fr.height);
    if (d.pan) {
      // Redrawn at most once per animation frame while the pointer moves.
      if (!panFrame) {
        panFrame = requestAnimationFrame(() => {
          panFrame = 0;
          if (drag) setRange(canvas, panned(fr, drag.x1 - drag.x0, drag.y1 - drag.y0));
          show();
        });
      }
      return;
    }
    const k = cssScale();
    const wide = Math.abs(d.x1 - d.x0) >= 6;
    const tall = Math.abs(d.y1 - d.y0) >= 6;
    const [l, r] = wide ? [Math.min(d.x0, d.x1), Math.max(d.x0, d.x1)] : [fr.left, fr.left + fr.width];
    const [t, b] = tall ? [Math.min(d.y0, d.y1), Math.max(d.y0, d.y1)] : [fr.top, fr.top + fr.height];
    Object.assign(band.style, { left: `${l * k}px`, width: `${(r - l) * k}px`, top: `${t * k}px`, height: `${(b - t) * k}px` });
    band.hidden = !(wide || tall);
  });
  /** The range of `fr` moved by a drag of (dx, dy) layout px: the data follows the pointer. */
  function panned(/** @type {PlotFrame} */ fr, /** @type {number} */ dx, /** @type {number} */ dy) {
    return { x: panAxis(fr.x, -dx / fr.width, fr.xLog), y: panAxis(fr.y, dy / fr.height, fr.yLog) };
  }
  const end = (/** @type {PointerEvent} */ event) => {
    if (!drag) return;
    const d = drag;
    drag = null;
    band.hidden = true;
    if (event.type === 'pointercancel') return;
    const fr = /** @type {PlotFrame} */ (d.start);
    if (d.pan) {
      if (Math.hypot(d.x1 - d.x0, d.y1 - d.y0) >= 2) {
        swallowClick = true;
        apply(fr, panned(fr, d.x1 - d.x0, d.y1 - d.y0));
      }
      return;
    }
    const wide = Math.abs(d.x1 - d.x0) >= 6;
    const tall = Math.abs(d.y1 - d.y0) >= 6;
    if (!wide && !tall) return;
    swallowClick = true;
    const a = frameAxes(fr);
    /** @type {[number, number]} */
    const xs = [a.x.fromPx(Math.min(d.x0, d.x1)), a.x.fromPx(Math.max(d.x0, d.x1))];
    /** @type {[number, number]} */
    const ys = [a.y.fromPx(Math.max(d.y0, d.y1)), a.y.fromPx(Math.min(d.y0, d.y1))];
    const current = rangeOf(canvas) || {};
    if (recompute && wide) {
      // The chart recomputes the x range itself (more values over it); the y part zooms the view.
      const pixel = (xs[1] - xs[0]) / Math.max(1, Math.abs(d.x1 - d.x0));
      const text = recompute(roundOut(xs[0], pixel, -1), roundOut(xs[1], pixel, 1));
      say(text);
      if (tall) apply(fr, { y: ys });
      return;
    }
    apply(fr, { ...current, ...(wide ? { x: xs } : {}), ...(tall ? { y: ys } : {}) });
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  canvas.addEventListener('dblclick', () => { if (rangeOf(canvas)) apply(null, undefined); });
  canvas.addEventListener('wheel', (/** @type {WheelEvent} */ event) => {
    if (!event.ctrlKey || framesOf(canvas) === null) return; // a plain wheel scrolls the page
    const [x, y] = toLayout(event);
    const k = frameAt(x, y);
    if (k < 0) return;
    event.preventDefault();
    activeFrame = k;
    const fr = /** @type {PlotFrame[]} */ (framesOf(canvas))[k];
    const a = frameAxes(fr);
    zoomBy(event.deltaY < 0 ? 1 / 1.25 : 1.25, [a.x.fromPx(x), a.y.fromPx(y)]);
  }, { passive: false });
  canvas.addEventListener('keydown', (/** @type {KeyboardEvent} */ event) => {
    if (framesOf(canvas) === null) return;
    const fr = frame();
    if (!fr) return;
    /** @type {Record<string, [number, number]>} */
    const pans = { ArrowLeft: [-0.1, 0], ArrowRight: [0.1, 0], ArrowUp: [0, 0.1], ArrowDown: [0, -0.1] };
    if (event.shiftKey && pans[event.key]) {
      event.preventDefault();
      event.stopImmediatePropagation(); // not a read-out step
      const [dx, dy] = pans[event.key];
      apply(fr, { x: panAxis(fr.x, dx, fr.xLog), y: panAxis(fr.y, dy, fr.yLog) });
    } else if (event.key === '+' || event.key === '=') {
      event.preventDefault();
      zoomBy(1 / 1.25);
    } else if (event.key === '-' || event.key === '_') {
      event.preventDefault();
      zoomBy(1.25);
    } else if (event.key === '0') {
      event.preventDefault();
      apply(null, undefined);
    }
  }, true); // before the read-out's own keys (Shift+arrows pan, plain arrows step)
  show();
  return { dragging: () => drag !== null };
}
