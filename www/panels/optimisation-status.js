// @ts-check
// The Optimisation panel's words for how its algorithms ended: a pure function of their
// outcomes, no DOM and no wasm (tested in Node: tests/page-unit/optimisation-status.test.mjs).
// An algorithm ends `done`, `cancelled` (the run so far) or `failed` (its result's `status`, see
// docs/formats.md "optimize"; a job that threw counts as failed too), or not at all (never
// started, or stopped by Cancel).

/**
 * @typedef {object} Outcome
 * @property {string} name     the algorithm's display name (DE, SA, GA, Kriging loop)
 * @property {'done' | 'cancelled' | 'failed' | null} status  null: it did not finish
 * @property {string} [error]  the error in words, when failed
 */

/** "GA failed: <message>". */
export function failureText(/** @type {Outcome} */ o) {
  return `${o.name} failed: ${o.error || 'no message'}`;
}

/**
 * The status line once every algorithm has ended: `Done: 3 of 4 algorithms (1 failed) in 12.3 s
 * wall. GA failed: <message>`; a lone algorithm that failed is just `GA failed: <message>`.
 * `error` says whether to show it as an error (something failed).
 * @param {Outcome[]} outcomes  every algorithm of the run, in order
 * @param {number} wallMs       the run's wall time, ms
 * @returns {{ text: string, error: boolean }}
 */
export function finishedStatus(outcomes, wallMs) {
  const n = outcomes.length;
  const failed = outcomes.filter((o) => o.status === 'failed');
  const finished = outcomes.filter((o) => o.status === 'done' || o.status === 'cancelled').length;
  const failures = failed.map(failureText).join('; ');
  if (n === 1 && failed.length === 1) return { text: failures, error: true };
  const count = `Done: ${finished} of ${n} algorithm${n === 1 ? '' : 's'}${failed.length ? ` (${failed.length} failed)` : ''} in ${(wallMs / 1000).toFixed(1)} s wall.`;
  return { text: failed.length ? `${count} ${failures}` : count, error: failed.length > 0 };
}

/**
 * The status line after Cancel: the finished runs kept, and any failure.
 * @param {Outcome[]} outcomes
 * @returns {{ text: string, error: boolean }}
 */
export function cancelledStatus(outcomes) {
  const kept = outcomes.filter((o) => o.status === 'done' || o.status === 'cancelled').length;
  const failed = outcomes.filter((o) => o.status === 'failed');
  const text = `Cancelled; ${kept} finished run${kept === 1 ? '' : 's'} kept.`;
  return failed.length ? { text: `${text} ${failed.map(failureText).join('; ')}`, error: true } : { text, error: false };
}
