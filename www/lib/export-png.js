// @ts-check
// PNG export of a chart at a chosen resolution, for a report: the chart drawn again by the core
// (www/lib/charts.js `drawOnto`, with its zoom window) on a detached canvas of the physical width
// at the dpi asked for, a caption under it naming the scenario, and the dpi written into the PNG
// (a pHYs chunk), so a word processor places it at that width. Pure parts (sizes, caption lines,
// the chunk) are exported for the unit tests.
import { drawOnto, layoutSize } from './charts.js';
import { fmtValue } from './format.js';

/** The core's pixel-ratio range (docs/web.md, "Pixel ratio"). */
const MIN_RATIO = 0.5;
const MAX_RATIO = 8;

/**
 * The export's geometry: `widthPx` = round(dpi × widthMm / 25.4) pixels across; the chart keeps
 * the on-screen layout (layoutW × layoutH CSS px) drawn at ratio = widthPx / layoutW, unless
 * that ratio leaves the core's 0.5–8, when the layout is widened or narrowed to fit it.
 * @returns {{ widthPx: number, heightPx: number, ratio: number, layoutW: number, layoutH: number }}
 */
export function exportSize(/** @type {number} */ layoutW, /** @type {number} */ layoutH, /** @type {number} */ dpi, /** @type {number} */ widthMm) {
  if (!(dpi >= 30 && dpi <= 2400)) throw new Error(`dpi must be from 30 to 2400 (got ${dpi})`);
  if (!(widthMm >= 10 && widthMm <= 1000)) throw new Error(`width must be from 10 to 1000 mm (got ${widthMm})`);
  const widthPx = Math.round((dpi * widthMm) / 25.4);
  let ratio = widthPx / layoutW;
  let w = layoutW;
  if (ratio > MAX_RATIO || ratio < MIN_RATIO) {
    ratio = Math.min(MAX_RATIO, Math.max(MIN_RATIO, ratio));
    w = widthPx / ratio;
  }
  const h = (layoutH / layoutW) * w;
  return { widthPx, heightPx: Math.round(h * ratio), ratio, layoutW: w, layoutH: h };
}

/** `text` broken into lines no wider than `max` (a measure(text) → width function). */
export function wrapLines(/** @type {string} */ text, /** @type {number} */ max, /** @type {(s: string) => number} */ measure) {
  const lines = [];
  for (const para of text.split('\n')) {
    let line = '';
    for (const word of para.split(/\s+/).filter(Boolean)) {
      const next = line ? `${line} ${word}` : word;
      if (line && measure(next) > max) {
        lines.push(line);
        line = word;
      } else line = next;
    }
    lines.push(line);
  }
  return lines;
}

/** CRC-32 (ISO-HDLC, the PNG chunk checksum) of `bytes`. */
export function crc32(/** @type {Uint8Array} */ bytes) {
  let c = ~0 >>> 0;
  for (const b of bytes) {
    c ^= b;
    for (let k = 0; k < 8; k++) c = c & 1 ? (c >>> 1) ^ 0xedb88320 : c >>> 1;
  }
  return (~c) >>> 0;
}

/**
 * The PNG `png` with a pHYs chunk saying `dpi` (pixels per metre, both axes) right after its
 * IHDR chunk (a PNG from canvas.toBlob has none).
 */
export function withDpi(/** @type {Uint8Array} */ png, /** @type {number} */ dpi) {
  const ppm = Math.round(dpi / 0.0254);
  const chunk = new Uint8Array(4 + 4 + 9 + 4);
  const view = new DataView(chunk.buffer);
  view.setUint32(0, 9);
  chunk.set([0x70, 0x48, 0x59, 0x73], 4); // "pHYs"
  view.setUint32(8, ppm);
  view.setUint32(12, ppm);
  chunk[16] = 1; // unit: metre
  view.setUint32(17, crc32(chunk.subarray(4, 17)));
  const ihdrEnd = 8 + 4 + 4 + 13 + 4; // signature, then IHDR: length, type, 13 data bytes, CRC
  const out = new Uint8Array(png.length + chunk.length);
  out.set(png.subarray(0, ihdrEnd), 0);
  out.set(chunk, ihdrEnd);
  out.set(png.subarray(ihdrEnd), ihdrEnd + chunk.length);
  return out;
}

/** Words for a number with its unit after a SI → display factor: 0.0001 m × 1000 → "0.1 mm". */
const q = (/** @type {number} */ v, /** @type {number} */ f, /** @type {string} */ u) => (typeof v === 'number' ? `${fmtValue(v * f)} ${u}` : '?');

/** A scenario (SI) in words: the pair, the excitation and the run. */
function scenarioWords(/** @type {any} */ s) {
  if (!s || typeof s !== 'object') return typeof s === 'string' ? `scenario ${s}` : '';
  const p = s.pair || {};
  const e = s.excitation || {};
  const parts = [];
  if (p.mass !== undefined) parts.push(`m = ${q(p.mass, 1, 'kg')}`);
  else if (p.inertia !== undefined) parts.push(`I = ${q(p.inertia, 1, 'kg·m²')}`);
  if (p.backlash !== undefined) parts.push(`j = ${q(p.backlash, 1e3, 'mm')}`);
  if (p.restitution !== undefined) parts.push(`r = ${fmtValue(p.restitution)}`);
  if (p.drag_force !== undefined) parts.push(`F = ${q(p.drag_force, 1, 'N')}`);
  if (p.driver_radius !== undefined) parts.push(`R = ${q(p.driver_radius, 1e3, 'mm')}`);
  if (e.period !== undefined) parts.push(`T = ${q(e.period, 1e3, 'ms')}`);
  if (Array.isArray(e.harmonics)) parts.push(`harmonics ${e.harmonics.map((/** @type {any} */ h) => `${h.order}×: ${fmtValue(h.amplitude)} rad/s`).join(', ')}`);
  const run = s.run || {};
  if (run.transient_periods !== undefined) parts.push(`${run.transient_periods} transient + ${run.record_periods} recorded periods`);
  return parts.join(', ');
}

/**
 * A caption naming what a chart shows: its title, the panel's document in words (a scenario's
 * pair and excitation; a sweep's or map's axes and base; a gearbox's stages), and the source.
 * @param {string} title
 * @param {string} panel   the panel name (page-state `panel`)
 * @param {any} state      the state of the result shown (its document in SI), or null
 * @param {string} [label] the preset or file it came from
 */
export function captionFor(title, panel, state, label = '') {
  const head = `rattlelab, ${title}${label ? `, ${label}` : ''}`;
  if (!state) return head;
  const axis = (/** @type {any} */ a) => (a ? `${a.parameter} from ${fmtValue(a.from)} to ${fmtValue(a.to)} (SI, ${a.steps} values)` : '');
  let body = '';
  if (panel === 'single') body = scenarioWords(state.scenario);
  else if (panel === 'bifurcation' && state.sweep) body = `${axis(state.sweep)}, ${state.sweep.start || 'cold'} start; base: ${scenarioWords(state.sweep.scenario)}`;
  else if (panel === 'map' && state.map) body = `x: ${axis(state.map.x)}; y: ${axis(state.map.y)}; base: ${scenarioWords(state.map.scenario)}`;
  else if (panel === 'gearbox' && state.gearbox) {
    const g = state.gearbox;
    body = `${(g.stages || []).length} stages (${(g.stages || []).map((/** @type {any} */ s) => `${s.name}: j = ${q(s.backlash, 1e3, 'mm')}`).join(', ')}), ${g.excitation && g.excitation.period ? `T = ${q(g.excitation.period, 1e3, 'ms')}` : 'engine excitation'}`;
  } else {
    const doc = state.runup || state.optimization;
    if (doc) body = typeof doc.gearbox === 'string' ? `gearbox ${doc.gearbox}` : 'gearbox as saved in the state';
  }
  return body ? `${head}. ${body}.` : head;
}

/**
 * Draws canvas `c`'s chart at `dpi` over `widthMm` with `caption` under it; resolves to the PNG
 * (with its dpi) and its pixel size.
 * @param {HTMLCanvasElement} c
 * @param {{ dpi: number, widthMm: number, caption: string }} o
 * @returns {Promise<{ blob: Blob, width: number, height: number }>}
 */
export async function exportPng(c, { dpi, widthMm, caption }) {
  const [lw, lh] = layoutSize(c);
  const size = exportSize(lw, lh, dpi, widthMm);
  const chart = document.createElement('canvas');
  chart.width = size.widthPx;
  chart.height = size.heightPx;
  drawOnto(c, chart, size.ratio);
  const font = 12 * size.ratio;
  const pad = 8 * size.ratio;
  const out = document.createElement('canvas');
  const g0 = /** @type {CanvasRenderingContext2D} */ (out.getContext('2d'));
  g0.font = `${font}px sans-serif`;
  const lines = caption.trim() ? wrapLines(caption.trim(), size.widthPx - 2 * pad, (s) => g0.measureText(s).width) : [];
  out.width = size.widthPx;
  out.height = size.heightPx + (lines.length ? Math.round(lines.length * font * 1.3 + 2 * pad) : 0);
  const g = /** @type {CanvasRenderingContext2D} */ (out.getContext('2d'));
  g.fillStyle = '#ffffff';
  g.fillRect(0, 0, out.width, out.height);
  g.drawImage(chart, 0, 0);
  g.fillStyle = '#1b1f24';
  g.font = `${font}px sans-serif`;
  g.textBaseline = 'top';
  lines.forEach((line, k) => g.fillText(line, pad, size.heightPx + pad + k * font * 1.3));
  const blob = await new Promise((resolve, reject) => out.toBlob((b) => (b ? resolve(b) : reject(new Error('the browser could not encode the PNG'))), 'image/png'));
  const bytes = withDpi(new Uint8Array(await /** @type {Blob} */ (blob).arrayBuffer()), dpi);
  return { blob: new Blob([bytes], { type: 'image/png' }), width: out.width, height: out.height };
}

/**
 * The "PNG at dpi" form of one chart: a button in the chart's tool strip opens fields for the
 * resolution (dpi), the physical width (mm) and the caption (prefilled by `caption()`, editable),
 * and Download saves `<file>-<dpi>dpi.png`.
 * @param {object} o
 * @param {HTMLCanvasElement} o.canvas
 * @param {HTMLElement} o.tools     the chart's tool strip (the button goes in it)
 * @param {HTMLElement} o.after     the element the form follows (the chart's heading)
 * @param {string} o.title
 * @param {string} o.file           download name without extension
 * @param {() => string} o.caption
 * @param {(name: string, blob: Blob) => void} o.save
 * @param {(text: string, isError?: boolean) => void} o.say
 * @returns {HTMLButtonElement} the button (enabled once the chart is drawn)
 */
export function pngForm({ canvas, tools, after, title, file, caption, save, say }) {
  const id = `${canvas.id}-png`;
  const button = document.createElement('button');
  button.type = 'button';
  button.className = 'secondary small';
  button.textContent = 'PNG…';
  button.dataset.export = `${canvas.id}-png-dpi`;
  button.setAttribute('aria-label', `Export the ${title} as PNG at a chosen resolution, with a caption`);
  button.setAttribute('aria-expanded', 'false');
  button.setAttribute('aria-controls', `${id}-form`);
  tools.append(button);
  const form = document.createElement('div');
  form.className = 'png-form';
  form.id = `${id}-form`;
  form.hidden = true;
  form.innerHTML = `<label>Resolution <input id="${id}-dpi" type="number" min="30" max="2400" step="1" value="300"> dpi</label>
    <label>Width <input id="${id}-width" type="number" min="10" max="1000" step="any" value="160"> mm</label>
    <label class="png-caption">Caption <textarea id="${id}-caption" rows="2"></textarea></label>
    <button type="button" class="small" id="${id}-save">Download PNG</button>
    <span class="png-size" id="${id}-size"></span>`;
  after.after(form);
  const $ = (/** @type {string} */ s) => /** @type {HTMLInputElement} */ (form.querySelector(`#${id}-${s}`));
  const sizeLine = () => {
    try {
      const [lw, lh] = layoutSize(canvas);
      const s = exportSize(lw, lh, Number($('dpi').value), Number($('width').value));
      $('size').textContent = `${s.widthPx} × ${s.heightPx} px and the caption`;
    } catch (e) {
      $('size').textContent = e instanceof Error ? e.message : String(e);
    }
  };
  button.addEventListener('click', () => {
    form.hidden = !form.hidden;
    button.setAttribute('aria-expanded', String(!form.hidden));
    if (!form.hidden) {
      $('caption').value = caption();
      sizeLine();
      $('dpi').focus();
    }
  });
  $('dpi').addEventListener('input', sizeLine);
  $('width').addEventListener('input', sizeLine);
  $('save').addEventListener('click', async () => {
    const dpi = Number($('dpi').value);
    try {
      const png = await exportPng(canvas, { dpi, widthMm: Number($('width').value), caption: $('caption').value });
      save(`${file}-${dpi}dpi.png`, png.blob);
      say(`Saved the ${title} as a ${png.width} × ${png.height} px PNG at ${dpi} dpi.`);
    } catch (e) {
      say(`Cannot export the PNG: ${e instanceof Error ? e.message : String(e)}`, true);
    }
  });
  return button;
}
