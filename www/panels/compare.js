// @ts-check
// Design A vs B on a panel (single pair, gearbox): the "Pin as A", "Pin as B" and "Clear"
// buttons, the line saying what is compared, the difference table (A, B, A − B) and the
// parameter diff. The pins live in www/lib/compare.js (also in links and saved states); the
// results of each pinned design are kept here by document, so a design runs once.
//
// Which designs are compared: A is the design pinned as A, else the form's last run; B is the
// design pinned as B, else the form's last run. With nothing pinned there is no comparison and the
// panel draws its one result as before. The panel asks `pair()` for both designs and their
// results (each chart draws A, with B through the chart's `opts.b`), `missing()` for the
// pinned documents it still has to run (in its own worker), and `store()`s each result.
import * as compare from '../lib/compare.js';
import { el } from '../lib/dom.js';
import { Cancelled } from '../lib/jobs.js';
import { paramDiff, describeField, showValue, showDiff, rowDiff } from './compare-table.js';

/** @typedef {import('../lib/compare.js').Pin} Pin */
/** @typedef {import('./compare-table.js').DiffRow} DiffRow */
/**
 * One side of a comparison: its label (legends, tables), the document (JSON text), its result
 * (null until run) and whether it is pinned or the form's last run.
 * @typedef {{ slot: 'a' | 'b', label: string, doc: string, result: any, pinned: boolean }} Design
 */

/**
 * @typedef {object} CompareOptions
 * @property {'single' | 'gearbox'} panel
 * @property {HTMLElement} after         the element the compare section is put after
 * @property {() => { doc: string, label: string } | null} current  the form's design as it stands (null: invalid)
 * @property {() => { doc: string, result: any } | null} last       the form's last run (document and result)
 * @property {(doc: string) => any} normalise   a document → its normalised object (for the parameter diff)
 * @property {(a: any, b: any) => DiffRow[]} rows  the difference table of two results
 * @property {() => void} onChange       the pins changed: the panel runs what is missing and redraws
 * @property {string} [hint]             the line shown while nothing is pinned
 */

/** Legend labels are kept short: the chart legend has little room at small sizes. */
const shortLabel = (/** @type {string} */ s) => (s.length > 32 ? `${s.slice(0, 31)}…` : s);

/** @param {CompareOptions} o */
export function mountCompare(o) {
  const id = `${o.panel}-compare`;
  const section = el('section', 'panel compare-panel');
  section.id = id;
  section.setAttribute('aria-labelledby', `${id}-title`);
  const title = el('h2', '', 'Design A vs B ');
  title.id = `${id}-title`;
  title.append(el('span', 'muted', 'pin the design of the form, change it, and every chart draws both'));
  const bar = el('div', 'actions');
  bar.setAttribute('role', 'group');
  bar.setAttribute('aria-label', 'Pin designs to compare');
  const button = (/** @type {string} */ suffix, /** @type {string} */ text, /** @type {string} */ tip) => {
    const b = el('button', 'secondary small', text);
    b.type = 'button';
    b.id = `${o.panel}-pin-${suffix}`;
    b.title = tip;
    bar.append(b);
    return b;
  };
  const pinA = button('a', 'Pin as A', 'Pin the design of the form as A');
  const pinB = button('b', 'Pin as B', 'Pin the design of the form as B');
  const clear = button('clear', 'Clear', 'Unpin both designs');
  const note = el('p', 'hint compare-note');
  note.id = `${id}-note`;
  note.setAttribute('aria-live', 'polite');
  const scroll = el('div', 'table-scroll');
  const table = el('table', 'peaks compare-diff');
  table.id = `${id}-table`;
  table.setAttribute('aria-label', 'Difference table of designs A and B');
  table.hidden = true;
  scroll.append(table);
  const more = el('details', 'compare-more');
  more.id = `${id}-more`;
  more.hidden = true;
  const moreSummary = el('summary', '', 'More quantities');
  const moreTable = el('table', 'peaks compare-diff');
  moreTable.id = `${id}-more-table`;
  moreTable.setAttribute('aria-label', 'Further differences of designs A and B');
  const moreScroll = el('div', 'table-scroll');
  moreScroll.append(moreTable);
  more.append(moreSummary, moreScroll);
  const params = el('details', 'compare-params');
  params.id = `${id}-params`;
  params.hidden = true;
  const paramsSummary = el('summary', '', 'Parameters that differ');
  const paramsTable = el('table', 'peaks');
  paramsTable.id = `${id}-params-table`;
  paramsTable.setAttribute('aria-label', 'Parameters whose values differ between A and B');
  params.append(paramsSummary, paramsTable);
  section.append(title, bar, note, scroll, more, params);
  o.after.after(section);

  /** Results by document text. @type {Map<string, any>} */
  const results = new Map();

  const doPin = (/** @type {'a' | 'b'} */ slot) => {
    const cur = o.current();
    if (!cur) {
      note.textContent = `Cannot pin: the form has an invalid field. Fix it, then pin it as ${slot.toUpperCase()}.`;
      return;
    }
    const last = o.last();
    if (last && last.result) remember(cur.doc, last, o.normalise);
    compare.pin(o.panel, slot, { label: cur.label, panel: o.panel, doc: cur.doc });
  };
  /** The form's last result also stands for a pinned document that normalises to the same design. */
  const remember = (/** @type {string} */ doc, /** @type {{ doc: string, result: any }} */ last, /** @type {(d: string) => any} */ norm) => {
    try {
      if (doc === last.doc || JSON.stringify(norm(doc)) === JSON.stringify(norm(last.doc))) results.set(doc, last.result);
    } catch (e) {
      // not the same design: it runs
    }
  };
  pinA.addEventListener('click', () => doPin('a'));
  pinB.addEventListener('click', () => doPin('b'));
  clear.addEventListener('click', () => compare.clear(o.panel));
  compare.onPinChange((panel) => {
    if (panel !== o.panel) return;
    render();
    o.onChange();
  });

  /** Whether a design is pinned on this panel. */
  const active = () => {
    const p = compare.pinned(o.panel);
    return Boolean(p.a || p.b);
  };

  /**
   * The two designs compared, or null when nothing is pinned or a side has no design yet
   * (an empty slot takes the form's last run).
   * @returns {{ a: Design, b: Design } | null}
   */
  function pair() {
    const p = compare.pinned(o.panel);
    if (!p.a && !p.b) return null;
    const last = o.last();
    const side = (/** @type {'a' | 'b'} */ slot) => {
      const pin = p[slot];
      const L = slot.toUpperCase();
      if (pin) return { slot, label: `${L}: ${shortLabel(pin.label)}`, doc: pin.doc, result: results.get(pin.doc) ?? null, pinned: true };
      if (!last) return null;
      return { slot, label: `${L}: the form`, doc: last.doc, result: last.result, pinned: false };
    };
    const a = side('a');
    const b = side('b');
    return a && b ? { a: /** @type {Design} */ (a), b: /** @type {Design} */ (b) } : null;
  }

  /** The pinned documents without a result yet (the panel runs them). */
  function missing() {
    const p = compare.pinned(o.panel);
    const docs = [p.a, p.b].filter((x) => x && !results.has(x.doc)).map((x) => /** @type {Pin} */ (x).doc);
    return [...new Set(docs)];
  }

  /** Keeps the result of a pinned document (at most the pinned ones and a few more). */
  function store(/** @type {string} */ doc, /** @type {any} */ result) {
    results.set(doc, result);
    const keep = new Set([compare.pinned(o.panel).a?.doc, compare.pinned(o.panel).b?.doc, doc]);
    for (const k of [...results.keys()]) if (results.size > 6 && !keep.has(k)) results.delete(k);
  }

  /** Forgets every stored result (the run settings changed, e.g. the periods drawn). */
  function forget() {
    results.clear();
  }

  /**
   * The chart option `{ b, labels }` (the draw and SVG exports' trailing `opts`) for B's dataset
   * `pick(result)`, or undefined when A and B are not both there.
   * @param {(result: any) => any} pick
   * @returns {{ b: any, labels: [string, string] } | undefined}
   */
  function chartOpts(pick) {
    const pr = pair();
    if (!pr || !pr.a.result || !pr.b.result) return undefined;
    return { b: pick(pr.b.result), labels: [pr.a.label, pr.b.label] };
  }

  /** Whether A and B are both there to compare (pinned or the form's last run, each with its result). */
  function comparing() {
    const pr = pair();
    return Boolean(pr && pr.a.result && pr.b.result);
  }

  /** The result to draw as the charts' first dataset: A's when comparing, else `fallback`. */
  function primary(/** @type {any} */ fallback) {
    const pr = pair();
    return pr && pr.a.result && pr.b.result ? pr.a.result : fallback;
  }

  /** Redraws the note, the difference table and the parameter diff. */
  function render() {
    const p = compare.pinned(o.panel);
    const pr = pair();
    // For scripts and tests: the pins as a page state stores them, and the form's last run's document.
    section.dataset.pins = JSON.stringify(compare.toState(o.panel) ?? null);
    const last = o.last();
    if (last) section.dataset.formDoc = last.doc;
    else delete section.dataset.formDoc;
    clear.disabled = !p.a && !p.b;
    section.classList.toggle('comparing', Boolean(pr && pr.a.result && pr.b.result));
    if (!p.a && !p.b) {
      note.textContent = o.hint || 'Nothing pinned. Pin as A keeps the design of the form; change the form and Run, and every chart draws A and the form as B.';
      table.hidden = true;
      more.hidden = true;
      params.hidden = true;
      table.replaceChildren();
      moreTable.replaceChildren();
      paramsTable.replaceChildren();
      return;
    }
    const words = (/** @type {'a' | 'b'} */ s) => (p[s] ? `${s.toUpperCase()} = ${/** @type {Pin} */ (p[s]).label} (pinned)` : `${s.toUpperCase()} = the form's last run`);
    if (!pr) {
      note.textContent = `${words('a')}; ${words('b')}: run the form to compare.`;
    } else if (!pr.a.result || !pr.b.result) {
      note.textContent = `${words('a')}; ${words('b')}: computing…`;
    } else {
      note.textContent = `${words('a')}; ${words('b')}.`;
    }
    renderParams(pr);
    if (!pr || !pr.a.result || !pr.b.result) {
      table.hidden = true;
      more.hidden = true;
      return;
    }
    const rows = o.rows(pr.a.result, pr.b.result);
    const detail = rows.filter((r) => r.detail);
    renderTable(table, rows.filter((r) => !r.detail), pr);
    renderTable(moreTable, detail, pr);
    more.hidden = detail.length === 0;
    moreSummary.textContent = `More quantities (${detail.length}): per idler, impacts and metrics`;
  }

  function renderTable(/** @type {HTMLTableElement} */ table, /** @type {DiffRow[]} */ rows, /** @type {{ a: Design, b: Design }} */ pr) {
    const head = el('tr');
    for (const t of ['Quantity', pr.a.label, pr.b.label, 'A − B', 'Unit']) {
      const th = el('th', '', t);
      th.scope = 'col';
      head.append(th);
    }
    const thead = el('thead');
    thead.append(head);
    const tbody = el('tbody');
    for (const r of rows) {
      const tr = el('tr');
      tr.dataset.key = r.key;
      // SI values at full precision, for scripts and tests (empty where there is no value).
      tr.dataset.a = r.a === null ? '' : String(r.a);
      tr.dataset.b = r.b === null ? '' : String(r.b);
      const d = rowDiff(r);
      tr.dataset.diff = d === null ? '' : String(d);
      const th = el('th', '', r.label);
      th.scope = 'row';
      tr.append(th, el('td', 'num', showValue(r, 0)), el('td', 'num', showValue(r, 1)), el('td', 'num diff', showDiff(r)), el('td', 'unit', r.unit));
      tbody.append(tr);
    }
    table.replaceChildren(thead, tbody);
    table.hidden = false;
  }

  function renderParams(/** @type {{ a: Design, b: Design } | null} */ pr) {
    if (!pr) {
      params.hidden = true;
      return;
    }
    let diff;
    try {
      diff = paramDiff(o.normalise(pr.a.doc), o.normalise(pr.b.doc));
    } catch (e) {
      params.hidden = true;
      return;
    }
    const head = el('tr');
    for (const t of ['Field', 'A', 'B']) {
      const th = el('th', '', t);
      th.scope = 'col';
      head.append(th);
    }
    const thead = el('thead');
    thead.append(head);
    const tbody = el('tbody');
    for (const d of diff) {
      const f = describeField(d.path);
      const tr = el('tr');
      tr.dataset.path = d.path;
      const th = el('th', '', f.label);
      th.scope = 'row';
      th.title = d.path;
      tr.append(th, el('td', 'num', f.show(d.a)), el('td', 'num', f.show(d.b)));
      tbody.append(tr);
    }
    paramsTable.replaceChildren(thead, tbody);
    paramsSummary.textContent = diff.length === 0 ? 'Parameters that differ: none (the same design)' : `Parameters that differ (${diff.length})`;
    params.hidden = false;
    params.open = diff.length > 0 && diff.length <= 12;
  }

  render();
  return { pair, missing, store, forget, chartOpts, primary, comparing, render, active, section };
}

/**
 * How a panel runs its pinned designs (see {@link runMissing}).
 * @typedef {object} MissingRun
 * @property {{ pair: () => unknown, store: (doc: string, result: any) => void, render: () => void }} cmp  the panel's compare section ({@link mountCompare})
 * @property {{ ready: boolean, run: (jobs: any[], o: { onReply: (msg: any, k: number) => void }) => Promise<unknown> }} pool  the panel's worker pool
 * @property {{ running: boolean, runWhenReady: boolean }} state  the panel's run state (`running` is set here while the pins run)
 * @property {{ run: HTMLButtonElement, cancel: HTMLButtonElement, progress: HTMLProgressElement }} ui  the panel's action bar
 * @property {() => { docs: string[], jobs: any[] }} pending  the pinned documents without a result and their worker jobs, in the same order
 * @property {string} reply              the reply type that carries a design's result
 * @property {[string, string]} noun     what the status line calls one design and several ("gearbox", "gearboxes")
 * @property {() => void} finish         the panel's own end of a run (state.running false, the buttons back)
 * @property {(text: string, isError?: boolean) => void} setStatus  the panel's status line
 * @property {(e: unknown) => string} failure  a failed run in words
 * @property {() => void} redraw         draws the panel's charts again (both designs are there)
 */

/**
 * Runs the pinned designs that have no result yet, once the panel's worker is free and a pair is
 * there to compare (a pin with the form's last run, or two pins); then again, until none is
 * missing. Each result is stored by its document; a cancelled run says nothing, a failed one says
 * so in the status line.
 * @param {MissingRun} o
 */
export function runMissing(o) {
  setTimeout(() => {
    if (o.state.running || o.state.runWhenReady || !o.pool.ready || !o.cmp.pair()) return;
    const { docs, jobs } = o.pending();
    if (jobs.length === 0) return;
    o.state.running = true;
    o.ui.run.disabled = true;
    o.ui.cancel.disabled = false;
    o.setStatus(`Running the pinned ${o.noun[jobs.length > 1 ? 1 : 0]}…`);
    o.pool.run(jobs, {
      onReply(msg, k) {
        if (msg.type === 'progress') o.ui.progress.value = msg.total > 0 ? (k + msg.done / msg.total) / jobs.length : 0;
        else if (msg.type === o.reply) o.cmp.store(docs[k], msg.result);
      },
    }).then(() => {
      o.finish();
      o.ui.progress.value = 1;
      o.cmp.render();
      o.redraw();
      o.setStatus('Done: A and B compared.');
      runMissing(o);
    }).catch((e) => {
      if (e instanceof Cancelled) return;
      o.finish();
      o.ui.progress.value = 0;
      o.setStatus(`The pinned ${o.noun[0]} did not run: ${o.failure(e)}`, true);
    });
  }, 0);
}

/**
 * The Optimisation tab's "Compare initial and best": a button after `after` that pins the
 * optimiser's start design as A and its best design as B on the Gearbox tab and opens the best
 * there (the Gearbox tab then runs both and draws them together).
 * @param {HTMLElement} after  the button it follows ("Open best in Gearbox tab")
 * @param {() => { before: string, after: string, afterLabel: string } | null} designs  the two gearbox documents (JSON text)
 * @param {(text: string, label: string) => void} open  opens a gearbox document in the Gearbox tab
 * @param {(e: unknown) => void} fail
 */
export function pinBeforeAfter(after, designs, open, fail) {
  const b = el('button', 'secondary', 'Compare initial and best in Gearbox tab');
  b.type = 'button';
  b.id = 'opt-compare';
  b.disabled = true;
  b.title = 'Pin the initial design as A and the best design as B in the Gearbox tab, where every chart and the difference table show both';
  after.after(b);
  b.addEventListener('click', () => {
    try {
      const d = designs();
      if (!d) return;
      compare.pin('gearbox', 'a', { label: 'initial design', panel: 'gearbox', doc: d.before });
      compare.pin('gearbox', 'b', { label: d.afterLabel, panel: 'gearbox', doc: d.after });
      open(d.after, `${JSON.parse(d.after).notes || ''} Pinned as B; the initial design is pinned as A.`.trim());
    } catch (e) {
      fail(e);
    }
  });
  return b;
}
