// @ts-check
// Work limits before Run. The core states its limits (`workLimits()`: one entry per limit, the
// document field it bounds, its value and unit and the words for it) and estimates a run's work
// (`estimateWork(json)`: segments per period × periods against the limit). This module turns those
// two shapes into what a form shows: a hint next to each bounded field ("Up to 10000 recorded
// periods"), a line next to Run ("This run: 12 % of the work limit") and, when the estimate is
// over the limit, the message that refuses Run, naming the field by its label. Every number shown
// comes from the core's answer; nothing here is a limit of its own.

/**
 * One limit as `workLimits()` lists it.
 * @typedef {object} WorkLimit
 * @property {string} key     the limit's name (`work`, `record_periods`, …)
 * @property {string} field   the document field it bounds (`run.record_periods`), '' for the whole run
 * @property {number} value   the limit, in `unit`
 * @property {string} unit    its unit in words (`periods`, `segments`)
 * @property {string} text    the limit in words, as the core states it
 */

/**
 * A run's work as `estimateWork(json)` gives it.
 * @typedef {object} WorkEstimate
 * @property {number} segments_per_period  event-search segments per excitation period
 * @property {number} periods              transient + recorded periods
 * @property {number} work                 segments_per_period × periods
 * @property {number} limit                the largest work accepted
 * @property {boolean} fits                whether work ≤ limit
 */

/**
 * The core's limits, or null when it has no `workLimits` export (or it fails): the form then
 * shows no hints and relies on the core's own errors.
 * @param {unknown} wasm  the wasm exports
 * @returns {WorkLimit[] | null}
 */
export function readLimits(wasm) {
  const f = wasm && /** @type {any} */ (wasm).workLimits;
  if (typeof f !== 'function') return null;
  try {
    const list = f();
    return Array.isArray(list) ? list.filter(isLimit) : null;
  } catch (e) {
    return null;
  }
}

/** Whether a value has the shape of a {@link WorkLimit}. */
function isLimit(/** @type {any} */ l) {
  return Boolean(l) && typeof l === 'object' && typeof l.key === 'string' && typeof l.field === 'string'
    && typeof l.value === 'number' && Number.isFinite(l.value);
}

/**
 * Whether a limit's field is the document path `path`: the same path, the path with any index in
 * place of `[]` (`stages[].mass` bounds `stages[2].mass`), or its last part (`record_periods`
 * bounds `run.record_periods`).
 */
export function limitAppliesTo(/** @type {string} */ field, /** @type {string} */ path) {
  if (!field) return false;
  if (field === path) return true;
  const generic = path.replace(/\[\d+\]/g, '[]');
  return field === generic || generic.endsWith(`.${field}`);
}

/** The words of a limit: the core's text, else "at most <value> <unit>". */
export const limitWords = (/** @type {WorkLimit} */ l) => (l.text && l.text.trim()) || `at most ${l.value} ${l.unit}`.trim();

/**
 * The hint of each field: path → the words of every limit that bounds it, joined with "; ".
 * @param {WorkLimit[] | null} limits
 * @param {string[]} paths  the document paths of the form's fields
 * @returns {Map<string, string>}
 */
export function fieldHints(limits, paths) {
  /** @type {Map<string, string>} */
  const out = new Map();
  if (!limits) return out;
  for (const path of paths) {
    const words = limits.filter((l) => limitAppliesTo(l.field, path)).map(limitWords);
    if (words.length) out.set(path, words.join('; '));
  }
  return out;
}

/** The limits that bound no one field (the whole run's work). */
export const runLimits = (/** @type {WorkLimit[] | null} */ limits) => (limits || []).filter((l) => !l.field);

/** Whether a value has the shape of a {@link WorkEstimate}. */
export function isEstimate(/** @type {any} */ e) {
  return Boolean(e) && typeof e === 'object' && typeof e.work === 'number' && typeof e.limit === 'number' && typeof e.fits === 'boolean';
}

/**
 * A run's share of the work limit, in per cent, rounded so that it reads well: whole per cent
 * from 10 %, two significant digits below, "< 0.01" for a speck. 100 % is only said of a run at
 * the limit (a run over it never reads 100 %).
 * @param {WorkEstimate} e
 */
export function percentWords(e) {
  if (!(e.limit > 0)) return e.work > 0 ? 'over' : '0';
  const p = (100 * e.work) / e.limit;
  if (p === 0) return '0';
  if (p < 0.01) return '< 0.01';
  if (p < 10) return String(+p.toPrecision(2));
  const whole = Math.round(p);
  if (whole === 100 && e.work !== e.limit) return e.fits ? '99' : '101';
  return String(whole);
}

/**
 * The most periods (transient and recorded together) the work limit allows at this run's
 * segments per period, or null when the estimate does not say.
 * @param {WorkEstimate} e
 */
export function periodsAllowed(e) {
  if (!(e.segments_per_period > 0) || !Number.isFinite(e.limit)) return null;
  return Math.floor(e.limit / e.segments_per_period);
}

/**
 * The line next to Run: how many periods the limit allows and this run's share of it, e.g.
 * "Up to 9800 recorded periods (after 200 transient); this run: 3 % of the work limit."
 * @param {WorkEstimate | null} e   the estimate, or null when there is none
 * @param {{ what?: string, transient?: number }} [options]  what the estimate is of ("this run",
 *   "each simulation"); the transient periods, to say the recorded periods allowed
 * @returns {{ text: string, fits: boolean }}
 */
export function workLine(e, options = {}) {
  if (!e || !isEstimate(e)) return { text: '', fits: true };
  const what = options.what || 'this run';
  const all = periodsAllowed(e);
  const t = options.transient;
  let head = '';
  if (all !== null && typeof t === 'number' && Number.isFinite(t)) {
    head = all > t ? `Up to ${all - t} recorded periods (after ${t} transient); ` : `At most ${all} periods in all, transient included; `;
  } else if (all !== null) {
    head = `Up to ${all} periods in all; `;
  }
  return { text: `${head}${what}: ${percentWords(e)} % of the work limit.`, fits: e.fits };
}

/**
 * The message that refuses Run for an estimate over the limit, naming the fields that set the
 * work by their labels.
 * @param {WorkEstimate} e
 * @param {string[]} labels  the labels of the fields that set the work ("Transient periods", "Recorded periods")
 * @param {string} [what]
 */
export function overLimitText(e, labels, what = 'this run') {
  const names = labels.length === 0 ? 'the periods' : labels.length === 1 ? labels[0] : `${labels.slice(0, -1).join(', ')} or ${labels[labels.length - 1]}`;
  return `${what.charAt(0).toUpperCase() + what.slice(1)} needs ${percentWords(e)} % of the work limit: lower ${names}.`;
}

/**
 * A run's estimate from the core, or null when it has no `estimateWork` export or cannot estimate
 * this document (the form's validation names the problem then).
 * @param {unknown} wasm  the wasm exports
 * @param {string} json   the document (SI JSON text)
 * @returns {WorkEstimate | null}
 */
export function estimateOf(wasm, json) {
  const f = wasm && /** @type {any} */ (wasm).estimateWork;
  if (typeof f !== 'function') return null;
  try {
    const e = f(json);
    return isEstimate(e) ? e : null;
  } catch (err) {
    return null;
  }
}

// ---------------------------------------------------------------- on the page

/**
 * Writes the hint of each field under its input (a `<p class="hint limit-hint">` after it, tied
 * with aria-describedby), and removes the hints of fields that have none now.
 * @param {Map<string, string>} hints      path → words
 * @param {{ path: string, input: HTMLElement | null }[]} fields
 */
export function showFieldHints(hints, fields) {
  for (const { path, input } of fields) {
    if (!input || !input.id) continue;
    const id = `${input.id}-limit`;
    let p = /** @type {HTMLElement | null} */ (document.getElementById(id));
    const words = hints.get(path);
    if (!words) {
      if (p) p.remove();
      continue;
    }
    if (!p) {
      p = document.createElement('p');
      p.className = 'hint limit-hint';
      p.id = id;
      input.insertAdjacentElement('afterend', p);
    }
    p.textContent = words;
  }
}

/** Writes the line next to Run; `over` marks it as refusing the run. */
export function showWorkLine(/** @type {HTMLElement | null} */ el, /** @type {string} */ text, over = false) {
  if (!el) return;
  el.textContent = text;
  el.hidden = text === '';
  el.classList.toggle('over', over);
}

/**
 * The work check a form runs on every change: the estimate of `json`, its line next to Run
 * (`lineEl`), and the refusal in words when it is over the limit (null when it fits or there is
 * no estimate). `json` null (an invalid form) clears the line.
 * @param {unknown} wasm
 * @param {string | null} json
 * @param {{ lineEl: HTMLElement | null, what?: string, transient?: number, labels: string[] }} options
 * @returns {string | null}
 */
export function checkWork(wasm, json, options) {
  if (json === null) {
    showWorkLine(options.lineEl, '');
    return null;
  }
  const estimate = estimateOf(wasm, json);
  const line = workLine(estimate, { what: options.what, transient: options.transient });
  showWorkLine(options.lineEl, line.text, !line.fits);
  return estimate && !line.fits ? overLimitText(estimate, options.labels, options.what) : null;
}
