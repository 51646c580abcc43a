// @ts-check
// Work limits before Run. The core states its limits (`workLimits()`: one entry per limit, the
// document field it bounds, its value and unit and what it bounds in words) and estimates a
// run's work (`estimateWork(json)`: the work against its limit). This module turns those two
// shapes into what a form shows: a hint next to each bounded field ("Up to 10,000,000 periods",
// what it bounds and why in its tooltip), a line next to Run ("Up to 9,800 recorded periods;
// this run: 3 % of the work limit.") and, when the
// estimate is over the limit, the message that refuses Run, naming the field by its label. Every
// number shown comes from the core's answer; nothing here is a limit of its own.

/**
 * One limit as `workLimits()` lists it.
 * @typedef {object} WorkLimit
 * @property {string} key     the limit's name (`max_work`, `max_periods`, `min_period`, …)
 * @property {string} field   what it bounds: a document path (`run.record_periods`, `excitation.harmonics[k].order`),
 *   a list (`steps, x.steps, y.steps`), a sum or product of paths, a JS argument or CLI option
 * @property {number} value   the limit, in `unit`
 * @property {string} unit    its unit in words (`periods`, `segments`)
 * @property {string} text    what is bounded and why, in words
 */

/**
 * A run's work as `estimateWork(json)` gives it.
 * @typedef {object} WorkEstimate
 * @property {number} segments_per_period  event-search segments per excitation period
 * @property {number} periods              transient + recorded periods
 * @property {number} work                 the estimate (harmonic evaluations: (search cells + segments per period × periods) × harmonics)
 * @property {number} limit                the largest work accepted
 * @property {boolean} fits                whether work ≤ limit
 * @property {number} [harmonics]          harmonics evaluated per segment (when the core says)
 * @property {number} [search_cells]       cells of the one-off sign-change search (when the core says)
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
  if (listed.has(f)) return listed.get(f) ?? null;
  let list = null;
  try {
    const got = f();
    list = Array.isArray(got) ? got.filter(isLimit) : null;
  } catch (e) {
    list = null;
  }
  listed.set(f, list);
  return list;
}
/** The list of each `workLimits` export, read once (the limits are constants of the core). */
const listed = new WeakMap();

/** Whether a value has the shape of a {@link WorkLimit}. */
function isLimit(/** @type {any} */ l) {
  return Boolean(l) && typeof l === 'object' && typeof l.key === 'string' && typeof l.field === 'string'
    && typeof l.value === 'number' && Number.isFinite(l.value);
}

/**
 * The parts of a limit's `field`: one path (`run.record_periods`), a list (`steps, x.steps,
 * y.steps`: each bounded alike), a sum (`run.transient_periods + run.record_periods`: bounded
 * together) or a product (`x.steps × y.steps`); `[k]` stands for any index. Command-line options
 * (`--periods`) are no form's fields and are left out.
 * @param {string} field
 * @returns {{ parts: string[], product: boolean }}
 */
export function limitParts(field) {
  const product = /\s[×*]\s/.test(field);
  const parts = field.split(/\s*,\s*|\s+[+×*]\s+/)
    .map((p) => p.trim().replace(/\[[a-z]\]/g, '[]'))
    .filter((p) => p !== '' && !p.startsWith('--'));
  return { parts, product };
}

/** Whether one part of a limit's field names the document path `path` (`[]` = any index; a bare name its last part). */
export function partNames(/** @type {string} */ part, /** @type {string} */ path) {
  const generic = path.replace(/\[\d+\]/g, '[]');
  return part === path || part === generic || (!part.includes('.') && generic.endsWith(`.${part}`)) || (!part.includes('.') && generic === part);
}

/**
 * Whether a limit bounds the form field `path`, on a form whose fields are `paths`: a list or
 * sum naming it; a product only when every factor is a field of the form (`x.steps × y.steps`
 * on the map, not `samplesPerPeriod × record_periods`, whose other factor the form does not show).
 */
export function limitAppliesTo(/** @type {string} */ field, /** @type {string} */ path, /** @type {string[]} */ paths = [path]) {
  if (!field) return false;
  const { parts, product } = limitParts(field);
  if (!parts.some((p) => partNames(p, path))) return false;
  return !product || parts.every((p) => paths.some((q) => partNames(p, q)));
}

/** Whether a limit is a work limit (the line next to Run states it), not a field's range. */
export const isWorkLimit = (/** @type {WorkLimit} */ l) => /(^|_)work$/.test(l.key);

/** A number for a hint: whole numbers with thousands separators, others to 6 digits. */
const num = (/** @type {number} */ v) => (Number.isInteger(v) ? v.toLocaleString('en-US') : String(+v.toPrecision(6)));

/**
 * A field's hint: `text`, the allowed range in one short line ("Up to 10,000 periods",
 * "From 0.001 to 1,000,000,000 ms"; the tightest bound when several apply), and `title`, every
 * bound with what it bounds and why, for a tooltip.
 * @typedef {{ text: string, title: string }} Hint
 */

/**
 * The hint of each field, path → {@link Hint}, from the core's limits that bound it (work limits
 * are left to the line next to Run) and the page's own derived bounds (`extra`: a field's upper
 * bound with its reason, e.g. the single pair's charts).
 * @param {WorkLimit[] | null} limits
 * @param {string[]} paths  the document paths of the form's fields
 * @param {(si: string) => { unit: string, factor: number }} [display]
 * @param {{ path: string, value: number, unit: string, why: string }[]} [extra]
 * @returns {Map<string, Hint>}
 */
export function fieldHints(limits, paths, display = (u) => ({ unit: u, factor: 1 }), extra = []) {
  /** @type {Map<string, Hint>} */
  const out = new Map();
  for (const path of paths) {
    /** @type {{ lower: boolean, value: number, unit: string, why: string }[]} */
    const bounds = (limits || []).filter((l) => !isWorkLimit(l) && limitAppliesTo(l.field, path, paths)).map((l) => {
      const d = display(l.unit || '');
      return { lower: /^min_/.test(l.key), value: l.value * d.factor, unit: d.unit, why: (l.text || '').trim() };
    });
    for (const x of extra) if (x.path === path) bounds.push({ lower: false, value: x.value, unit: x.unit, why: x.why });
    if (bounds.length === 0) continue;
    const pick = (/** @type {boolean} */ lower) => bounds.filter((b) => b.lower === lower)
      .reduce((/** @type {typeof bounds[number] | null} */ best, b) => (!best || (lower ? b.value > best.value : b.value < best.value) ? b : best), null);
    const lo = pick(true);
    const hi = pick(false);
    const u = (/** @type {{ unit: string }} */ b) => (b.unit ? ` ${b.unit}` : '');
    const text = lo && hi && lo.unit === hi.unit ? `From ${num(lo.value)} to ${num(hi.value)}${u(hi)}`
      : hi ? `Up to ${num(hi.value)}${u(hi)}` : `At least ${num(/** @type {any} */ (lo).value)}${u(/** @type {any} */ (lo))}`;
    const title = bounds.map((b) => `${b.lower ? 'at least' : 'at most'} ${num(b.value)}${u(b)}${b.why ? `: ${b.why}` : ''}`).join('; ');
    out.set(path, { text, title });
  }
  return out;
}

/** The work limits (the whole run's or job's work). */
export const runLimits = (/** @type {WorkLimit[] | null} */ limits) => (limits || []).filter(isWorkLimit);

/**
 * A limit on a product of a form field and a setting the page chooses (`samplesPerPeriod ×
 * record_periods`, with the page's 200 samples per period): the largest value of the field,
 * floor(limit / per), or null when the core states no such limit.
 * @param {WorkLimit[] | null} limits
 * @param {string} key  the limit's key (`max_map_samples`)
 * @param {number} per  the page's factor
 */
export function derivedBound(limits, key, per) {
  const l = (limits || []).find((x) => x.key === key);
  return l && per > 0 ? Math.floor(l.value / per) : null;
}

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
 * The most periods (transient and recorded together) the work limit allows, or null when the
 * estimate does not say. The work of a run is (search cells + segments per period × periods) ×
 * harmonics (docs/formats.md, "Limits"), so the periods allowed are
 * floor((limit / harmonics − search cells) / segments per period); an estimate without
 * `harmonics` and `search_cells` is taken as work = segments per period × periods only when it
 * says so itself (work equal to that product), else the page claims nothing.
 * @param {WorkEstimate} e
 */
export function periodsAllowed(e) {
  if (!(e.segments_per_period > 0) || !Number.isFinite(e.limit)) return null;
  if (typeof e.harmonics === 'number' && typeof e.search_cells === 'number' && e.harmonics > 0) {
    return Math.max(0, Math.floor((Math.floor(e.limit / e.harmonics) - e.search_cells) / e.segments_per_period));
  }
  return e.work === e.segments_per_period * e.periods ? Math.floor(e.limit / e.segments_per_period) : null;
}

/**
 * The line next to Run: how many periods the limit allows and this run's share of it, e.g.
 * "Up to 9,800 recorded periods; this run: 3 % of the work limit." (with 200 transient periods)
 * @param {WorkEstimate | null} e   the estimate, or null when there is none
 * @param {{ what?: string, transient?: number, job?: Job | null, maxPeriods?: number | null }} [options]
 *   what the estimate is of ("this run", "each simulation"); the transient periods, to say the
 *   recorded periods allowed; the job of many such runs, to say its share of the job limit; the
 *   periods a run may have at most whatever its work (`max_periods`), which caps the periods allowed
 * @returns {{ text: string, fits: boolean }}
 */
export function workLine(e, options = {}) {
  if (!e || !isEstimate(e)) return { text: '', fits: true };
  const what = options.what || 'this run';
  const job = options.job && jobEstimate(e, options.job);
  const byWork = periodsAllowed(e);
  const cap = options.maxPeriods;
  const all = byWork !== null && typeof cap === 'number' && cap >= 0 ? Math.min(byWork, cap) : byWork;
  const t = options.transient;
  let head = '';
  if (all !== null && typeof t === 'number' && Number.isFinite(t)) {
    head = all > t ? `Up to ${num(all - t)} recorded periods; ` : `At most ${num(all)} periods in all, transient included; `;
  } else if (all !== null) {
    head = `Up to ${num(all)} periods in all; `;
  }
  const tail = job ? `; ${options.job?.what} (${options.job?.runs.toLocaleString('en-US')} simulations): ${percentWords(job)} % of the job limit` : '';
  return { text: `${head}${what}: ${percentWords(e)} % of the work limit${tail}.`, fits: e.fits && (!job || job.fits) };
}

/**
 * A job of many runs of one run's work (a sweep's values, a map's cells, a gearbox's idler runs):
 * `runs` of them against the job limit `limit` (`max_job_work` of `workLimits()`), `what` its name.
 * @typedef {{ runs: number, limit: number | null, what: string }} Job
 */

/** A job's work as an estimate: runs × the run's work against the job limit (null without one). */
export function jobEstimate(/** @type {WorkEstimate} */ e, /** @type {Job} */ job) {
  if (!(typeof job.limit === 'number' && job.limit > 0) || !(job.runs >= 1)) return null;
  const work = e.work * job.runs;
  return { segments_per_period: e.segments_per_period, periods: e.periods, work, limit: job.limit, fits: work <= job.limit };
}

/** The job limit (`max_job_work`) of the core's list, or null. */
export const jobLimit = (/** @type {WorkLimit[] | null} */ limits) => (limits || []).find((l) => l.key === 'max_job_work')?.value ?? null;

/**
 * The scenario a sweep or map document runs at each value (its base scenario with the document's
 * `run` over the scenario's own), as JSON text for `estimateWork`; null when it has none inline.
 * @param {any} doc
 */
export function baseScenarioJson(doc) {
  const sc = doc && doc.scenario;
  if (!sc || typeof sc !== 'object') return null;
  return JSON.stringify({ ...sc, run: { ...(sc.run || {}), ...(doc.run || {}) } });
}

/**
 * The message that refuses Run for an estimate over the limit, naming the fields that set the
 * work by their labels.
 * @param {WorkEstimate} e
 * @param {string[]} labels  the labels of the fields that set the work ("Transient periods", "Recorded periods")
 * @param {string} [what]
 * @param {string} [limitName]  "work limit" (one run) or "job limit" (many)
 */
export function overLimitText(e, labels, what = 'this run', limitName = 'work limit') {
  const names = labels.length === 0 ? 'the periods' : labels.length === 1 ? labels[0] : `${labels.slice(0, -1).join(', ')} or ${labels[labels.length - 1]}`;
  return `${what.charAt(0).toUpperCase() + what.slice(1)} needs ${percentWords(e)} % of the ${limitName}: lower ${names}.`;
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
 * Writes the hint of each field under its input (a `<p class="hint limit-hint">` after it), and
 * removes the hints of fields that have none now. A field in a table row gives `host` (the
 * table), `id` and `label`: its hint goes once under the table, named ("Harmonic order: Up to …").
 * @param {Map<string, Hint>} hints      path → hint
 * @param {{ path: string, input: HTMLElement | null, host?: HTMLElement | null, id?: string, label?: string }[]} fields
 */
export function showFieldHints(hints, fields) {
  for (const { path, input, host, id: given, label } of fields) {
    const anchor = host || input;
    const id = given || (input && input.id ? `${input.id}-limit` : '');
    if (!anchor || !id) continue;
    let p = /** @type {HTMLElement | null} */ (document.getElementById(id));
    const hint = hints.get(path);
    if (!hint) {
      if (p) p.remove();
      continue;
    }
    if (!p) {
      p = document.createElement('p');
      p.className = 'hint limit-hint';
      p.id = id;
      anchor.insertAdjacentElement('afterend', p);
    }
    p.textContent = label ? `${label}: ${hint.text}` : hint.text;
    p.title = hint.title;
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
 * The work check a form runs on every change: the estimate of `json` (a scenario: the panel's,
 * or the one its sweep, map or gearbox runs many times), its line next to Run (`lineEl`) with the
 * job's share when `job` is given, and the refusal in words when either is over its limit (null
 * when both fit or there is no estimate). `json` null (an invalid form) clears the line.
 * @param {unknown} wasm
 * @param {string | null} json
 * @param {{ lineEl: HTMLElement | null, what?: string, transient?: number, labels: string[], job?: Job | null, jobLabels?: string[] }} options
 * @returns {string | null}
 */
export function checkWork(wasm, json, options) {
  if (json === null) {
    showWorkLine(options.lineEl, '');
    return null;
  }
  const estimate = estimateOf(wasm, json);
  const maxPeriods = (readLimits(wasm) || []).find((l) => l.key === 'max_periods')?.value ?? null;
  const line = workLine(estimate, { what: options.what, transient: options.transient, job: options.job, maxPeriods });
  showWorkLine(options.lineEl, line.text, !line.fits);
  if (!estimate || line.fits) return null;
  if (!estimate.fits) return overLimitText(estimate, options.labels, options.what);
  const job = options.job ? jobEstimate(estimate, options.job) : null;
  return job ? overLimitText(job, options.jobLabels || options.labels, options.job?.what, 'job limit') : null;
}

/**
 * The scenario one idler of a gearbox document runs (JSON text, SI; the first stage's idler in the
 * second speed), with the document's `run` and, when given, `run` over it (an optimisation's
 * periods per idler run): every idler runs the gearbox's harmonics over the same periods, so its
 * estimate is every idler run's. Null when the core cannot make it (an invalid document).
 * @param {unknown} wasm
 * @param {string} gearboxJson
 * @param {object} [run]
 */
export function idlerScenarioJson(wasm, gearboxJson, run) {
  const f = wasm && /** @type {any} */ (wasm).gearboxIdlerScenario;
  if (typeof f !== 'function') return null;
  try {
    const g = JSON.parse(gearboxJson);
    if (run) g.run = { ...(g.run || {}), ...run };
    return String(f(JSON.stringify(g), 1, 2));
  } catch (e) {
    return null;
  }
}
