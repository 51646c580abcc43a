// @ts-check
// Small DOM helpers shared by the page.

/**
 * The element with this id. Typed loosely (any): the page's ids are fixed by its markup, and the
 * callers know which kind of element each is.
 * @param {string} id
 * @returns {any}
 */
export const $ = (id) => document.getElementById(id);

/**
 * A new element with an optional class and text.
 * @param {string} tag
 * @param {string} [className]
 * @param {string} [text]
 * @returns {any}
 */
export function el(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

/** Offers `blob` as a download named `name`. */
export function downloadBlob(/** @type {string} */ name, /** @type {Blob} */ blob) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** Offers `text` as a download named `name` of MIME type `type`. */
export const download = (/** @type {string} */ name, /** @type {string} */ type, /** @type {string} */ text) =>
  downloadBlob(name, new Blob([text], { type }));

/**
 * Shows `label` as the selected entry of a preset select: a document opened from elsewhere (a
 * gearbox idler, a link, a file) rather than one of the presets. The entry goes when a preset is
 * chosen again.
 * @param {HTMLSelectElement} select
 * @param {string} label
 */
export function selectOpened(select, label) {
  let option = /** @type {HTMLOptionElement | null} */ (select.querySelector('option[data-opened]'));
  if (!option) {
    option = document.createElement('option');
    option.dataset.opened = 'true';
    option.value = 'opened';
    select.appendChild(option);
  }
  option.textContent = label;
  select.value = 'opened';
}

/** Fills a select with options [{ value, label }]. */
export function fillOptions(/** @type {HTMLSelectElement} */ select, /** @type {{ value: string, label: string }[]} */ options) {
  for (const o of options) {
    const option = document.createElement('option');
    option.value = o.value;
    option.textContent = o.label;
    select.appendChild(option);
  }
}

/**
 * The words of a form's refusal to run: its first marked field (`aria-invalid`) by its label —
 * the `<label for>`'s text without its unit, else the field's aria-label — as in
 * "Fix the marked field to run: Recorded periods.".
 * @param {HTMLElement} form
 * @param {(input: HTMLElement) => string | null} [labelOf]  a panel's own label for an input, tried first
 */
export function refusalWords(form, labelOf) {
  const bad = /** @type {HTMLElement | null} */ (form.querySelector('[aria-invalid="true"]'));
  let words = bad && labelOf ? labelOf(bad) : null;
  if (bad && !words) {
    const label = form.querySelector(`label[for="${bad.id}"]`);
    words = label ? (label.firstChild?.textContent || '').trim() : bad.getAttribute('aria-label');
  }
  return words ? `Fix the marked field to run: ${words}.` : 'Fix the marked field to run.';
}
