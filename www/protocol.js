// @ts-check
// The worker protocol: every message between a page panel and a simulation worker, from one
// table. The jobs come from the panel declaration (www/panels.js); the control messages are here.
//
//   sender → receiver   message
//   job runner → worker { type: 'init', module }                  compiled WebAssembly.Module
//   worker → job runner { type: 'ready' }                         the worker can take jobs
//   panel → worker      { type: <job>, id, job, ...fields }       a job of PANELS[..].jobs, sent by
//                                                                 that panel through its job runner
//   worker → panel      { type: <reply>, id, job, ... }           the job's replies, in order, the
//                                                                 last one final
//   worker → panel      { type: 'error', id, job, error: { message, detail, trap? } }   final;
//                                                                 `detail` is the core's structured
//                                                                 error (docs/web.md), or null;
//                                                                 `trap`: the core trapped (the
//                                                                 runner replaces that worker)
// `id` numbers a run of the job runner (a stale run's replies are dropped), `job` is the index of
// the job within that run. Cancelling is done by terminating the worker.
import { PANELS } from './panels.js';

/**
 * @typedef {object} JobEntry
 * @property {string} type      the request's type
 * @property {string} sender    the panel that sends it
 * @property {string} doc
 * @property {string[]} fields
 * @property {string[]} replies
 * @property {string} final     the reply that ends the job
 */

/** @type {Record<string, JobEntry>} every job request type → its entry */
export const JOBS = Object.fromEntries(
  PANELS.flatMap((p) =>
    Object.entries(p.jobs).map(([type, j]) => [type, { type, sender: p.name, ...j, final: j.replies[j.replies.length - 1] }]),
  ),
);

/** Messages that are not jobs: the runner's start of a worker, and the replies every job may get. */
export const CONTROL = {
  init: { sender: 'job runner', receiver: 'worker', doc: 'the compiled WebAssembly.Module to instantiate' },
  ready: { sender: 'worker', receiver: 'job runner', doc: 'instantiated: jobs can be sent' },
  error: { sender: 'worker', receiver: 'the job\'s panel', doc: 'the job failed: { message, detail }; final' },
};

/** Whether `msg` (a worker's reply) ends its job. */
export function isFinal(/** @type {{ type: string }} */ msg, /** @type {string} */ jobType) {
  const entry = JOBS[jobType];
  return msg.type === 'error' || Boolean(entry && msg.type === entry.final);
}

/**
 * An Error thrown in the worker, in a form that survives postMessage (structured clone keeps an
 * Error's message but not its own properties such as `detail`). `trap` says the core itself
 * stopped (a WebAssembly.RuntimeError such as "unreachable"): its memory may be left half-changed,
 * so the job runner replaces that worker.
 * @param {unknown} e
 * @returns {{ message: string, detail: any, trap?: boolean }}
 */
export function errorToMessage(e) {
  const err = /** @type {any} */ (e);
  const trap = typeof WebAssembly !== 'undefined' && e instanceof WebAssembly.RuntimeError;
  return { message: String((err && err.message) || err), detail: err && typeof err.detail === 'object' ? err.detail : null, ...(trap ? { trap } : {}) };
}

/** The Error a worker's `error` reply stands for, with its `detail` (and `trap`) when it had one. */
export function errorFromMessage(/** @type {{ message: string, detail: any, trap?: boolean }} */ m) {
  const e = /** @type {Error & { detail?: any, trap?: boolean }} */ (new Error(m.message));
  if (m.detail) e.detail = m.detail;
  if (m.trap) e.trap = true;
  return e;
}
