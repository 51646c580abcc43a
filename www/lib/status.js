// @ts-check
// The page's one status-line writer: every panel's status line and the header's share status.

/**
 * Writes `text` into the status element `el`, marked as an error (red) when `isError`.
 * @param {HTMLElement} el
 * @param {string} text
 * @param {boolean} [isError]
 */
export function setStatus(el, text, isError = false) {
  el.textContent = text;
  el.classList.toggle('error', Boolean(isError));
}

/** A writer bound to one status element: `status(text, isError)`. */
export const statusLine = (/** @type {HTMLElement} */ el) => (/** @type {string} */ text, isError = false) => setStatus(el, text, isError);
