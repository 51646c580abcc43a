// @ts-check
// A retained point layer over a chart, for long jobs: the core draws the chart's frame once
// (axes, ticks, legend), and the points that arrive afterwards are plotted by the page onto a
// transparent canvas laid over it, through the frame's data → pixel mapping, in slices of a few
// milliseconds per animation frame, so no main-thread task grows with the number of points
// (issue: a 2000-value sweep redrawn in full after every batch blocked the page for 1.1 s at a
// time). When the job ends the panel draws the whole chart with the core again (or keeps the
// layer, when that drawing alone would be a long task) and clears the layer.
import { frameAxes } from './zoom.js';

/** @typedef {import('./charts.js').PlotFrame} PlotFrame */
/** @typedef {{ x: number, ys: ArrayLike<number>, scale?: number, colour: string }} LayerItem  one x with its y values (a sweep value's impacts, each × `scale`, default 1: a typed column's subarray in SI, drawn in display units) */

/** Milliseconds of plotting per animation frame (the rest of the frame's 16 ms stays free). */
export const SLICE_MS = 8;

/**
 * The layer of `canvas` (created over it, in its `.chart-box`, on first use).
 * @param {HTMLCanvasElement} canvas
 */
export function pointLayer(canvas) {
  const over = document.createElement('canvas');
  over.className = 'chart-layer';
  over.setAttribute('aria-hidden', 'true');
  over.style.position = 'absolute';
  over.style.pointerEvents = 'none';
  over.hidden = true;
  canvas.after(over);
  /** @type {LayerItem[]} */
  let queue = [];
  let head = 0;
  /** @type {PlotFrame | null} */
  let frame = null;
  let size = 2; // marker size in CSS px
  let raf = 0;
  let plotted = 0;
  // The layer's pixels, written directly (one putImageData of the changed rows per animation
  // frame): thousands of fillRect calls would each be rasterised by the browser afterwards, in a
  // task of its own that grows with the points.
  /** @type {ImageData | null} */
  let image = null;
  /** @type {Uint32Array} */
  let pixels = new Uint32Array(0);
  // The colour of the last square drawn from each pixel (its top left corner): a square drawn
  // again where the same colour already starts one is skipped (a periodic orbit repeats its
  // impacts exactly, hundreds of times a sweep value).
  /** @type {Uint32Array} */
  let origins = new Uint32Array(0);
  /** @type {Map<string, number>} */
  const colours = new Map();
  /** A CSS colour `rgb(r,g,b)` or `#rrggbb` as an opaque pixel of the image (RGBA bytes in memory). */
  const pixelOf = (/** @type {string} */ css) => {
    let v = colours.get(css);
    if (v === undefined) {
      const m = /^rgb\((\d+),\s*(\d+),\s*(\d+)\)$/.exec(css) || /^#(..)(..)(..)$/.exec(css);
      const [r, g, b] = m ? m.slice(1, 4).map((x) => (css[0] === '#' ? parseInt(x, 16) : Number(x))) : [0, 0, 0];
      const bytes = new Uint8Array([r, g, b, 255]);
      v = new Uint32Array(bytes.buffer)[0];
      colours.set(css, v);
    }
    return v;
  };

  /** Puts the layer exactly over the canvas, at its pixel size, cleared. */
  function sync() {
    over.width = canvas.width;
    over.height = canvas.height;
    over.style.left = `${canvas.offsetLeft}px`;
    over.style.top = `${canvas.offsetTop}px`;
    over.style.width = `${canvas.clientWidth}px`;
    over.style.height = `${canvas.clientHeight}px`;
    const g = /** @type {CanvasRenderingContext2D} */ (over.getContext('2d'));
    image = over.width > 0 && over.height > 0 ? g.createImageData(over.width, over.height) : null;
    pixels = image ? new Uint32Array(image.data.buffer) : new Uint32Array(0);
    origins = new Uint32Array(pixels.length);
  }

  function pump() {
    raf = 0;
    if (!frame || !image) return;
    const ratio = Number(canvas.dataset.pixelRatio) || 1;
    const a = frameAxes(frame);
    const fr = frame;
    const w = image.width;
    const h = image.height;
    const s = Math.max(1, Math.round(size * ratio));
    const t0 = performance.now();
    let top = h;
    let bottom = -1;
    let work = 0; // impacts looked at since the clock was last read
    while (head < queue.length) {
      const item = queue[head++];
      const px = a.x.toPx(item.x);
      if (px >= fr.left && px <= fr.left + fr.width) {
        const colour = pixelOf(item.colour);
        const scale = item.scale ?? 1;
        const x0 = Math.max(0, Math.min(w - s, Math.round(px * ratio - s / 2)));
        for (let k = 0; k < item.ys.length; k++) {
          const py = a.y.toPx(item.ys[k] * scale);
          if (!(py >= fr.top && py <= fr.top + fr.height)) continue;
          const y0 = Math.max(0, Math.min(h - s, Math.round(py * ratio - s / 2)));
          const at = y0 * w + x0;
          if (origins[at] === colour) continue;
          origins[at] = colour;
          for (let dy = 0; dy < s; dy++) pixels.fill(colour, at + dy * w, at + dy * w + s);
          if (y0 < top) top = y0;
          if (y0 + s > bottom) bottom = y0 + s;
          plotted++;
        }
      }
      // The clock every few thousand impacts (an item may hold thousands: a sweep value's).
      work += item.ys.length + 1;
      if (work >= 4096) {
        work = 0;
        if (performance.now() - t0 > SLICE_MS) break;
      }
    }
    if (bottom > top) {
      const g = /** @type {CanvasRenderingContext2D} */ (over.getContext('2d'));
      g.putImageData(image, 0, 0, 0, top, w, bottom - top);
    }
    if (head >= queue.length) {
      queue = [];
      head = 0;
    } else raf = requestAnimationFrame(pump);
    canvas.dataset.layerPoints = String(plotted);
  }

  return {
    /**
     * Starts over on the frame `fr` (the core's last drawing of the canvas), markers `markerPx`
     * CSS px wide: the layer is cleared and nothing is queued.
     * @param {PlotFrame} fr
     */
    begin(fr, markerPx = 2) {
      frame = fr;
      size = markerPx;
      queue = [];
      head = 0;
      plotted = 0;
      sync();
      over.hidden = false;
      if (raf) cancelAnimationFrame(raf);
      raf = 0;
    },
    /** Queues items (data units of the frame) to be plotted over the next animation frames. */
    add(/** @type {LayerItem[]} */ points) {
      if (!frame || points.length === 0) return;
      for (const p of points) queue.push(p);
      if (!raf) raf = requestAnimationFrame(pump);
    },
    /** The frame the layer plots on, or null when it is cleared. */
    frame: () => frame,
    /** Points still waiting to be plotted. */
    pending: () => queue.length - head,
    /** Removes the layer's points (the core has drawn the whole chart). */
    clear() {
      if (raf) cancelAnimationFrame(raf);
      raf = 0;
      queue = [];
      head = 0;
      frame = null;
      plotted = 0;
      image = null;
      pixels = new Uint32Array(0);
      origins = new Uint32Array(0);
      over.hidden = true;
      over.width = 0;
      over.height = 0;
      delete canvas.dataset.layerPoints;
    },
  };
}
