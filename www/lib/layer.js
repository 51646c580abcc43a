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
/** @typedef {{ x: number, ys: ArrayLike<number>, colour: string }} LayerItem  one x with its y values (a sweep value's impacts) */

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

  /** Puts the layer exactly over the canvas, at its pixel size, cleared. */
  function sync() {
    over.width = canvas.width;
    over.height = canvas.height;
    over.style.left = `${canvas.offsetLeft}px`;
    over.style.top = `${canvas.offsetTop}px`;
    over.style.width = `${canvas.clientWidth}px`;
    over.style.height = `${canvas.clientHeight}px`;
  }

  function pump() {
    raf = 0;
    if (!frame) return;
    const g = /** @type {CanvasRenderingContext2D} */ (over.getContext('2d'));
    const ratio = Number(canvas.dataset.pixelRatio) || 1;
    const a = frameAxes(frame);
    const fr = frame;
    const t0 = performance.now();
    const s = size * ratio;
    let colour = '';
    while (head < queue.length) {
      const item = queue[head++];
      const px = a.x.toPx(item.x);
      if (px >= fr.left && px <= fr.left + fr.width) {
        if (item.colour !== colour) {
          colour = item.colour;
          g.fillStyle = colour;
        }
        const cx = Math.round(px * ratio - s / 2);
        for (let k = 0; k < item.ys.length; k++) {
          const py = a.y.toPx(item.ys[k]);
          if (!(py >= fr.top && py <= fr.top + fr.height)) continue;
          g.fillRect(cx, Math.round(py * ratio - s / 2), s, s);
          plotted++;
        }
      }
      if ((head & 15) === 0 && performance.now() - t0 > SLICE_MS) break;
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
      over.hidden = true;
      over.width = 0;
      over.height = 0;
      delete canvas.dataset.layerPoints;
    },
  };
}
