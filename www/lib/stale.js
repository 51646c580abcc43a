// @ts-check
// Results you can trust: once a field of a panel is edited so that its document differs from the
// one its shown result was computed from, every result section of the panel (its charts and
// tables) is marked "stale — fields changed since this run" (greyed, with a note, and
// `data-stale="true"` on the panel's <main> for scripts) until a run shows a new result, or the
// field is edited back. View settings (the plotted quantity, colours) are not the document, so
// changing them never marks a result stale.

export const STALE_WORDS = 'Stale — fields changed since this run: the results below are of the last run. Run to update them.';

/**
 * Whether a panel's results are stale: there is a result and the form's document (null when the
 * form is invalid) differs from the result's.
 * @param {any} current  the panel's state as its form stands, or null
 * @param {any} shown    the state of the result shown, or undefined
 * @param {string} key   the state's document key (`scenario`, `sweep`, …)
 */
export function isStale(current, shown, key) {
  if (!shown) return false;
  if (!current) return true;
  return JSON.stringify(current[key]) !== JSON.stringify(shown[key]);
}

/**
 * Watches one panel: on every input or change inside `main`, after a short pause, compares
 * `current()` with `shown()` and marks or clears the result sections.
 * @param {object} o
 * @param {HTMLElement} o.main        the panel's <main>
 * @param {string} o.key              its state's document key
 * @param {() => any} o.current       the state as the form stands (null when invalid)
 * @param {() => any} o.shown         the state of the result shown (undefined when none)
 * @returns {{ refresh: () => void }}  refresh: check again now (a new result, or none)
 */
export function watchStale({ main, key, current, shown }) {
  /** The sections that show results: those with a chart or a table and no form field. */
  const sections = () => /** @type {HTMLElement[]} */ ([...main.querySelectorAll('.panel')])
    .filter((p) => !p.matches('form') && !p.closest('form') && !p.querySelector('form') && p.querySelector('canvas, table'));
  /** @param {boolean} on */
  function mark(on) {
    main.dataset.stale = String(on);
    for (const p of sections()) {
      p.classList.toggle('is-stale', on);
      let note = /** @type {HTMLElement | null} */ (p.querySelector(':scope > .stale-note'));
      if (on && !note) {
        note = document.createElement('p');
        note.className = 'stale-note';
        note.setAttribute('role', 'status');
        note.textContent = STALE_WORDS;
        const heading = p.querySelector(':scope > h2, :scope > h3, :scope > .panel-head');
        if (heading) heading.after(note);
        else p.prepend(note);
      }
      if (note) note.hidden = !on;
    }
  }
  let timer = 0;
  const refresh = () => {
    clearTimeout(timer);
    timer = 0;
    mark(isStale(shown() ? current() : null, shown(), key));
  };
  const later = () => {
    clearTimeout(timer);
    timer = window.setTimeout(refresh, 120);
  };
  main.addEventListener('input', later);
  main.addEventListener('change', later);
  return { refresh };
}
