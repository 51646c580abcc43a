// @ts-check
// The page in embed mode (`?embed=<chart>`, what www/embed.js mounts): one chart, no header, tabs
// or footer, fitted to the frame's width, and the frame's parent told the page's height. What
// else shows is `controls=` (www/embed-controls.js):
//   none (default)  the chart only: the panel's form and action bar are hidden (the action bar
//                   comes back when its status reports an error);
//   a,b             a compact strip above the chart: those fields of the panel's form, each a
//                   copy that writes through to the hidden form field (so the panel validates and
//                   runs exactly as on the full page), its message under it, and Run / Cancel;
//   form            the panel's whole form, as the full page shows it.
// A paper figure's assumptions and a preset's notes are folded into a <details>.
import { PANELS, EMBED_CANVAS } from './panels.js';
import { controlTarget, controlNames, parseControls } from './embed-controls.js';
import { $ } from './lib/dom.js';

/** @typedef {import('./panels.js').PanelDecl} PanelDecl */

/**
 * Puts the page into embed mode for the chart `name` (an embed name) of `decl`'s panel, with the
 * controls `controls` asks for (the raw `controls=` value). Returns `fillStrip()`, to call once the
 * panel holds its state (a link's or a figure's): it builds the strip's fields from the form, and
 * returns an error in words for a control it cannot find (else null).
 * @param {PanelDecl} decl
 * @param {string} name
 * @param {string | null} controlsValue
 * @param {(text: string, isError?: boolean) => void} say  writes the page's message line
 * @returns {() => string | null}  (a refused `controls=` value is named by it too: the page's
 *   message line may have been overwritten since)
 */
export function enterEmbed(decl, name, controlsValue, say) {
  const body = document.body;
  const canvasId = EMBED_CANVAS[name];
  body.classList.add('embed');
  /** @type {{ mode: 'none' | 'form' | 'strip', names: string[] }} */
  let controls = { mode: 'none', names: [] };
  /** @type {string | null} */
  let refused = null;
  try {
    controls = parseControls(controlsValue);
  } catch (e) {
    refused = `${/** @type {Error} */ (e).message}: showing the chart only.`;
    say(refused, true);
  }
  body.classList.add(`embed-${controls.mode}`);
  body.dataset.embedControls = controls.mode;
  // The header is hidden: keep its message line, and a figure's assumptions folded.
  const notes = document.createElement('details');
  notes.className = 'embed-notes';
  notes.id = 'embed-notes';
  const summary = document.createElement('summary');
  summary.textContent = 'Assumptions';
  notes.append(summary, $('figure-note'));
  body.prepend($('share-status'), notes);
  // The figure note is shown once a figure opens (the shell unhides it): so is its fold.
  const sync = () => { notes.hidden = $('figure-note').hidden; };
  new MutationObserver(sync).observe($('figure-note'), { attributes: true, attributeFilter: ['hidden'] });
  sync();
  const main = $(`panel-${decl.id}`);
  const keep = $(canvasId).closest('.panel');
  main.querySelectorAll('.panel').forEach((/** @type {HTMLElement} */ p) => {
    if (p !== keep && !p.matches('form') && !p.contains(keep)) p.classList.add('embed-hidden');
  });
  keep.classList.add('embed-chart');
  // A preset's notes (the gearbox's, the optimisation's) fold the same way when the form shows.
  main.querySelectorAll('.gb-notes-box').forEach((/** @type {HTMLElement} */ box) => {
    const fold = document.createElement('details');
    fold.className = 'embed-notes';
    const s = document.createElement('summary');
    s.textContent = box.querySelector('h2')?.textContent || 'Notes';
    box.replaceWith(fold);
    fold.append(s, box);
  });
  const full = new URL(location.href);
  full.searchParams.delete('embed');
  full.searchParams.delete('controls');
  $('embed-open-full').href = full.href;
  if (typeof ResizeObserver === 'function' && window.parent !== window) {
    // The content's height, not the document's (which is at least the frame's own height, so a
    // frame could never shrink to a compact chart).
    new ResizeObserver(() => {
      window.parent.postMessage({ type: 'rattlelab-embed-size', embed: name, height: embedHeight() }, '*');
    }).observe(body);
  }
  return () => refused || (controls.mode === 'strip' ? buildStrip(decl, controls.names) : null);
}

/** The height of the embedded page's content, CSS px (what its frame needs to show it all). */
export function embedHeight() {
  return Math.ceil(document.body.getBoundingClientRect().height);
}

/** The words that label field `input` on the full page: its <label>, its aria-label, or `fallback`. */
function labelOf(/** @type {HTMLElement} */ input, /** @type {string} */ fallback) {
  const label = input.id ? document.querySelector(`label[for="${CSS.escape(input.id)}"]`) : null;
  const text = (label && label.textContent) || input.getAttribute('aria-label') || fallback;
  return text.replace(/\s+/g, ' ').trim();
}

/** The message the form shows for field `input` (its aria-describedby, `<id>-error`, or its field's line). */
function messageOf(/** @type {HTMLElement} */ input) {
  const ids = (input.getAttribute('aria-describedby') || '').split(/\s+/).filter(Boolean);
  for (const id of [...ids, `${input.id}-error`]) {
    const el = document.getElementById(id);
    if (el && el.classList.contains('field-error') && el.textContent) return el.textContent;
  }
  const line = input.closest('.field')?.querySelector('.field-error');
  return (line && line.textContent) || '';
}

/**
 * Builds the compact strip in the panel's action bar: one copy per named field of the form, which
 * writes through to it. Returns an error in words for names it cannot find, else null.
 * @param {PanelDecl} decl
 * @param {string[]} names
 */
function buildStrip(decl, names) {
  const form = $(decl.form);
  const bar = $(`panel-${decl.id}`).querySelector('.action-bar');
  if (!form || !bar) return `the ${decl.label} panel has no form to take controls from`;
  const strip = document.createElement('div');
  strip.className = 'embed-controls';
  strip.setAttribute('role', 'group');
  strip.setAttribute('aria-label', 'Parameters');
  /** @type {string[]} */
  const missing = [];
  /** @type {Map<HTMLInputElement | HTMLSelectElement, HTMLInputElement | HTMLSelectElement>} */
  const copies = new Map();
  for (const name of names) {
    const target = controlTarget(decl.name, name);
    const id = target ? target.id : name;
    const real = /** @type {HTMLInputElement | HTMLSelectElement | null} */ (document.getElementById(id));
    if (!real || !form.contains(real) || !(real instanceof HTMLInputElement || real instanceof HTMLSelectElement)) {
      missing.push(name);
      continue;
    }
    const field = document.createElement('div');
    field.className = 'field embed-field';
    const copy = /** @type {HTMLInputElement | HTMLSelectElement} */ (real.cloneNode(true));
    copy.id = `embed-${real.id}`;
    copy.dataset.control = name;
    copy.removeAttribute('aria-describedby');
    copy.removeAttribute('aria-invalid');
    copy.setAttribute('form', decl.form); // Enter in it submits the panel's form (runs it)
    copy.value = real.value;
    const label = document.createElement('label');
    label.htmlFor = copy.id;
    const own = document.querySelector(`label[for="${CSS.escape(real.id)}"]`);
    if (own) label.innerHTML = own.innerHTML; // its words and unit, as the form shows them
    else label.textContent = labelOf(real, target ? target.label : name);
    const error = document.createElement('p');
    error.className = 'field-error';
    error.id = `${copy.id}-error`;
    error.setAttribute('aria-live', 'polite');
    copy.setAttribute('aria-describedby', error.id);
    const mirror = () => {
      const bad = real.getAttribute('aria-invalid') === 'true';
      if (bad) copy.setAttribute('aria-invalid', 'true');
      else copy.removeAttribute('aria-invalid');
      error.textContent = bad ? messageOf(real) : '';
    };
    copy.addEventListener(real instanceof HTMLSelectElement ? 'change' : 'input', () => {
      real.value = copy.value;
      real.dispatchEvent(new Event('input', { bubbles: true }));
      real.dispatchEvent(new Event('change', { bubbles: true }));
      mirror();
    });
    new MutationObserver(mirror).observe(real, { attributes: true, attributeFilter: ['aria-invalid'] });
    field.append(label, copy, error);
    strip.append(field);
    copies.set(real, copy);
  }
  bar.prepend(strip);
  // The panel may change a field itself (a zoom sets the sweep's range) and then runs: when its
  // status line changes, the copies not being edited show the form's values again.
  const status = bar.querySelector('.status');
  if (status) {
    new MutationObserver(() => {
      for (const [real, copy] of copies) if (document.activeElement !== copy && copy.value !== real.value) copy.value = real.value;
    }).observe(status, { childList: true, characterData: true, subtree: true });
  }
  // Run with an invalid field: the shell focuses the (hidden) form field; focus its copy instead.
  form.addEventListener('submit', () => {
    const bad = form.querySelector('[aria-invalid="true"]');
    const copy = bad && copies.get(/** @type {HTMLInputElement} */ (bad));
    if (copy) copy.focus();
  });
  if (missing.length === 0) return null;
  const panelName = PANELS.find((p) => p.name === decl.name)?.label || decl.name;
  return `controls: no field ${missing.map((n) => `"${n}"`).join(', ')} in the ${panelName} form (names: ${controlNames(decl.name).join(', ')}; or a field's element id)`;
}
