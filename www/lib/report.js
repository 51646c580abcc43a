// @ts-check
// The printable report: one click ("Report" in the header) makes a self-contained HTML document
// of the panel shown — its scenario (normalised JSON), the assumptions its preset states, every
// chart the panel declares as SVG (each chart's `svg` export, with design B where one is pinned),
// its tables and metrics, the date and the version — with a print stylesheet, so the browser's
// print-to-PDF gives a clean document. It is opened in a new window (a Blob URL) and downloaded
// as `rattlelab-report-<panel>.html`; it loads nothing and runs no script.
//
// Generic over the panel declaration (www/panels.js `charts`) and the panel runtime's chart specs
// (`svg(w, h)`), so every panel gets it. `reportHtml` is pure (Node unit tests); the rest reads
// the DOM.
import { frames, layoutSize } from './charts.js';
import { downloadBlob } from './dom.js';

/** The report's one stylesheet (screen and print). */
export const REPORT_CSS = `
:root { color-scheme: light; }
body { font: 14px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: #1d2733; margin: 2rem auto; max-width: 60rem; padding: 0 1.2rem; }
h1 { font-size: 1.5rem; margin: 0 0 0.2rem; }
h2 { font-size: 1.15rem; margin: 1.6rem 0 0.5rem; border-bottom: 1px solid #d5dce4; padding-bottom: 0.2rem; }
h3 { font-size: 1rem; margin: 1rem 0 0.4rem; }
.meta { color: #56606b; margin: 0; }
.meta a { color: #0b62a4; word-break: break-all; }
figure { margin: 0 0 1.2rem; break-inside: avoid; page-break-inside: avoid; }
figure svg { max-width: 100%; height: auto; display: block; border: 1px solid #e3e8ee; }
figcaption { font-weight: 600; margin-bottom: 0.3rem; }
table { border-collapse: collapse; font-variant-numeric: tabular-nums; font-size: 0.85rem; margin: 0 0 1rem; break-inside: auto; }
th, td { border-bottom: 1px solid #e3e8ee; padding: 0.2rem 0.6rem 0.2rem 0; text-align: right; vertical-align: top; }
th:first-child, td:first-child { text-align: left; }
thead th { font-weight: 600; border-bottom: 1px solid #b9c3ce; }
tr { break-inside: avoid; page-break-inside: avoid; }
dl { display: grid; grid-template-columns: max-content 1fr; gap: 0.15rem 1rem; margin: 0 0 1rem; }
dt { color: #56606b; } dd { margin: 0; }
.unit { color: #56606b; font-weight: normal; }
.sub { display: block; color: #56606b; font-size: 0.8rem; }
pre { background: #f5f7f9; border: 1px solid #e3e8ee; padding: 0.6rem; font-size: 0.78rem; white-space: pre-wrap; word-break: break-word; }
.none { color: #56606b; font-style: italic; }
@page { margin: 16mm 14mm; }
@media print {
  body { margin: 0; max-width: none; padding: 0; font-size: 11pt; }
  a { color: inherit; text-decoration: none; }
  h2 { break-after: avoid; page-break-after: avoid; }
  figure svg { border: none; }
  pre { font-size: 8pt; }
  .chart-section figure { break-inside: avoid; }
}
`;

/**
 * @typedef {object} ReportParts
 * @property {string} panel          the panel's label ("Single pair")
 * @property {string} date           ISO 8601, UTC
 * @property {string} version        the package version
 * @property {string} [link]         the page's link to this state (reproduces it)
 * @property {string[]} notes        the assumptions stated by the preset (and a figure's)
 * @property {{ title: string, svg: string | null }[]} charts  every declared chart (null: not drawn)
 * @property {{ title: string, html: string }[]} tables       tables and metrics, as HTML
 * @property {{ title: string, json: string }[]} documents    the scenario (and pinned designs), JSON
 */

/** Escapes text for HTML. */
export const esc = (/** @type {string} */ s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/**
 * The report document (HTML text) of `parts`: self-contained, one stylesheet, no script.
 * @param {ReportParts} r
 */
export function reportHtml(r) {
  const out = [];
  out.push('<!doctype html>', '<html lang="en">', '<head>', '<meta charset="utf-8">',
    '<meta name="viewport" content="width=device-width, initial-scale=1">',
    `<title>rattlelab report: ${esc(r.panel)}</title>`,
    `<meta name="generator" content="rattlelab ${esc(r.version)}">`,
    `<style>${REPORT_CSS}</style>`, '</head>', '<body>');
  out.push('<header>', `<h1>rattlelab report: ${esc(r.panel)}</h1>`,
    `<p class="meta">Made <time datetime="${esc(r.date)}">${esc(r.date.replace('T', ' ').replace(/\.\d+Z$/, ' UTC').replace(/Z$/, ' UTC'))}</time> with rattlelab ${esc(r.version)}.</p>`);
  if (r.link) out.push(`<p class="meta">Reproduce it: <a href="${esc(r.link)}">${esc(r.link.length > 120 ? `${r.link.slice(0, 117)}…` : r.link)}</a></p>`);
  out.push('</header>');
  out.push('<section class="notes-section">', '<h2>Assumptions</h2>');
  if (r.notes.length === 0) out.push('<p class="none">The scenario states no assumptions beyond its fields.</p>');
  for (const n of r.notes) out.push(`<p>${esc(n)}</p>`);
  out.push('</section>');
  out.push('<section class="chart-section">', `<h2>Charts (${r.charts.filter((c) => c.svg).length})</h2>`);
  for (const c of r.charts) {
    out.push('<figure>', `<figcaption>${esc(c.title.charAt(0).toUpperCase() + c.title.slice(1))}</figcaption>`);
    out.push(c.svg ? c.svg : '<p class="none">Not drawn: the panel had not computed it.</p>', '</figure>');
  }
  out.push('</section>');
  if (r.tables.length) {
    out.push('<section class="table-section">', '<h2>Tables and metrics</h2>');
    for (const t of r.tables) out.push(`<h3>${esc(t.title)}</h3>`, t.html);
    out.push('</section>');
  }
  out.push('<section class="document-section">', '<h2>Scenario</h2>');
  for (const d of r.documents) out.push(`<h3>${esc(d.title)}</h3>`, `<pre>${esc(d.json)}</pre>`);
  out.push('</section>', '</body>', '</html>', '');
  return out.join('\n');
}

// ---------------------------------------------------------------- from the page

/** Words for a result table: its heading (the nearest h2/h3 before it) or its aria-label. */
function tableTitle(/** @type {Element} */ t) {
  const label = t.getAttribute('aria-label');
  if (label) return label;
  let e = /** @type {Element | null} */ (t);
  while (e) {
    let p = e.previousElementSibling;
    while (p) {
      if (/^H[23]$/.test(p.tagName)) return (p.textContent || '').replace(/\s+/g, ' ').trim();
      p = p.previousElementSibling;
    }
    e = e.parentElement;
    if (e && e.matches('main')) break;
  }
  return 'Table';
}

/** A result table's HTML for the report: controls replaced by their text, ids and handlers gone. */
function staticCopy(/** @type {Element} */ t) {
  const copy = /** @type {Element} */ (t.cloneNode(true));
  copy.querySelectorAll('button').forEach((b) => {
    const span = document.createElement('span');
    span.innerHTML = b.innerHTML;
    b.replaceWith(span);
  });
  copy.querySelectorAll('input, select, textarea').forEach((i) => {
    const v = /** @type {HTMLInputElement} */ (i).value;
    i.replaceWith(document.createTextNode(v));
  });
  for (const e of [copy, ...copy.querySelectorAll('*')]) {
    for (const a of [...e.attributes]) {
      if (!['colspan', 'rowspan', 'scope', 'class', 'title'].includes(a.name)) e.removeAttribute(a.name);
    }
  }
  return copy.outerHTML;
}

/** Whether an element is shown (not inside anything hidden). */
const shown = (/** @type {Element} */ e) => !e.closest('[hidden], .embed-hidden') && e.getClientRects().length > 0;

/**
 * The parts of a report of the panel `decl` (its runtime's chart specs, its element's tables).
 * @param {import('../panels.js').PanelDecl} decl
 * @param {import('../shell.js').PanelRuntime} runtime
 * @param {{ state: any, link?: string, version: string, normalise?: (doc: any) => any, pins?: { a?: { label: string, doc: any }, b?: { label: string, doc: any } } }} o
 * @returns {ReportParts}
 */
export function collectReport(decl, runtime, o) {
  const main = /** @type {HTMLElement} */ (document.getElementById(`panel-${decl.id}`));
  const charts = decl.charts.map((c) => {
    const spec = runtime.charts[c.canvas];
    const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById(c.canvas));
    let svg = null;
    if (canvas && frames(canvas) !== null) {
      const [w, h] = layoutSize(canvas);
      try {
        svg = spec.svg(w || 900, h || 450);
      } catch (e) {
        svg = null;
      }
    }
    return { title: spec ? spec.title : c.canvas, svg };
  });
  // Result tables and summaries: outside the form, shown, with at least one row of values.
  // (A table in a folded <details>, such as the parameter diff, counts: it is part of the result.)
  const tables = [...main.querySelectorAll('table, dl.summary')]
    .filter((t) => !t.closest('form') && t.querySelector('td, dd') && (shown(t) || (t.closest('details') && !t.closest('[hidden]'))))
    .map((t) => ({ title: tableTitle(t), html: staticCopy(t) }));
  // The assumptions: the preset's notes the panel shows, and a paper figure's.
  const notes = [...main.querySelectorAll('.gb-notes, [id$="-notes"]')]
    .filter((n) => !n.closest('form') || n.closest('.gb-notes-box') || n.id.endsWith('-notes'))
    .map((n) => (n.textContent || '').trim())
    .filter((t) => t && t !== 'This gearbox states no assumptions.');
  const figure = document.getElementById('figure-note');
  if (figure && !figure.hidden && figure.textContent) notes.push(figure.textContent.trim());
  const docOf = (/** @type {any} */ d) => {
    try {
      return JSON.stringify(o.normalise ? o.normalise(d) : d, null, 2);
    } catch (e) {
      return JSON.stringify(d, null, 2);
    }
  };
  const documents = [{ title: `${decl.documentWords.replace(/^an? /, '').replace(/^./, (c) => c.toUpperCase())} (SI${o.normalise ? ', normalised' : ''})`, json: docOf(o.state[decl.stateKey]) }];
  for (const slot of /** @type {const} */ (['a', 'b'])) {
    const p = o.pins && o.pins[slot];
    if (p) documents.push({ title: `Design ${slot.toUpperCase()} (pinned): ${p.label}`, json: docOf(p.doc) });
  }
  const view = o.state.view;
  if (view && Object.keys(view).length) documents.push({ title: 'View settings', json: JSON.stringify(view, null, 2) });
  return { panel: decl.label, date: new Date().toISOString(), version: o.version, link: o.link, notes: [...new Set(notes)], charts, tables, documents };
}

/**
 * Opens the report HTML in a new window (a Blob URL) and downloads it as `file`. Returns the
 * Blob URL (revoked a minute later).
 * @param {string} html @param {string} file
 */
export function openReport(html, file) {
  const blob = new Blob([html], { type: 'text/html' });
  const url = URL.createObjectURL(blob);
  window.open(url, '_blank', 'noopener');
  downloadBlob(file, blob);
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
  return url;
}

/**
 * The header's "Report" button, after `after`: a report of the panel `current()` describes.
 * @param {HTMLElement} after
 * @param {() => Promise<{ decl: import('../panels.js').PanelDecl, runtime: import('../shell.js').PanelRuntime, state: any, link?: string, version: string, normalise?: (doc: any) => any }>} current
 * @param {(text: string, isError?: boolean) => void} say  the header's status line
 */
export function mountReport(after, current, say) {
  const b = document.createElement('button');
  b.type = 'button';
  b.id = 'report';
  b.className = 'secondary small';
  b.textContent = 'Report';
  b.title = "A printable report of this panel: scenario, assumptions, every chart, tables and metrics (HTML; print it to PDF)";
  after.after(b);
  b.addEventListener('click', async () => {
    try {
      const c = await current();
      const parts = collectReport(c.decl, c.runtime, { ...c, pins: c.state.pins });
      const file = `rattlelab-report-${c.decl.name}.html`;
      const html = reportHtml(parts);
      openReport(html, file);
      // For scripts and tests: what the report holds.
      b.dataset.charts = String(parts.charts.filter((x) => x.svg).length);
      say(`Report of the ${c.decl.label} panel opened in a new window and saved as ${file} (${parts.charts.filter((x) => x.svg).length} of ${parts.charts.length} charts). Print it to get a PDF.`);
    } catch (e) {
      say(`Cannot make the report: ${e instanceof Error ? e.message : String(e)}`, true);
    }
  });
  return b;
}
