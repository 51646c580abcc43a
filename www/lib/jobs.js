// @ts-check
// The job runner every panel uses: a pool of simulation workers (one worker is a pool of one),
// jobs handed to whichever worker is free, replies routed back, and cancel. Messages are those of
// www/protocol.js; a job ends with its declared final reply or an `error`.
import { newWorker } from './wasm.js';
import { JOBS, isFinal, errorFromMessage } from '../protocol.js';

/** The error a cancelled run rejects with. */
export class Cancelled extends Error {
  constructor() {
    super('cancelled');
    this.name = 'Cancelled';
  }
}

/**
 * Workers started ahead of any pool (`prestart`, at page load): a pool takes these, already
 * instantiated, before starting new ones, so the first run of a panel does not wait for worker
 * start-up. Each keeps the messages it got before a pool adopted it (its `ready`, or a start error).
 * @type {{ worker: Worker, early: MessageEvent[], route: ((event: MessageEvent) => void) | null }[]}
 */
const spares = [];

/** Starts `n` spare workers (fewer when some are still waiting to be taken). */
export function prestart(/** @type {number} */ n) {
  while (spares.length < n) {
    /** @type {{ worker: Worker, early: MessageEvent[], route: ((event: MessageEvent) => void) | null }} */
    const spare = { worker: /** @type {any} */ (null), early: [], route: null };
    spare.worker = newWorker((event) => (spare.route ? spare.route(event) : spare.early.push(event)));
    spares.push(spare);
  }
}

/** A worker whose messages go to `onMessage`: a spare if one is left (its early messages replayed), else a new one. */
function takeWorker(/** @type {(event: MessageEvent) => void} */ onMessage) {
  const spare = spares.shift();
  if (!spare) return newWorker(onMessage);
  spare.route = onMessage;
  // After the caller has set the worker up (a microtask runs before any later message).
  queueMicrotask(() => {
    for (const event of spare.early.splice(0)) onMessage(event);
  });
  return spare.worker;
}

/**
 * @typedef {object} PoolOptions
 * @property {number} [warm]            workers to start at once and again after a cancel (default 0)
 * @property {() => void} [onReady]     called when the warm workers are all ready
 *
 * @typedef {object} RunOptions
 * @property {number} [size]            workers to use (default: the pool's warm size, at least 1)
 * @property {(msg: any, job: number) => void} [onReply]  every reply, with the job's index
 * @property {boolean} [keepGoing]      an `error` reply ends only its job (given to onReply), not the run
 */

/**
 * A pool of workers. `run(jobs, options)` resolves when every job has ended; it rejects with the
 * first error (an Error with the core's `detail`), or with {@link Cancelled} after `cancel()`.
 * @param {PoolOptions} [options]
 */
export function createPool(options = {}) {
  const warm = options.warm || 0;
  /** @type {{ worker: Worker, ready: boolean, busy: boolean }[]} */
  let workers = [];
  let runId = 0;
  /** @type {null | { onMessage: (w: any, msg: any) => void, onReadyWorker: (w: any) => void, fail: (e: Error) => void }} */
  let current = null;

  const allReady = () => workers.length >= warm && workers.slice(0, warm).every((w) => w.ready);

  function spawn() {
    /** @type {{ worker: Worker, ready: boolean, busy: boolean }} */
    const slot = { worker: /** @type {any} */ (null), ready: false, busy: false };
    slot.worker = takeWorker((event) => {
      const msg = event.data;
      if (msg.type === 'ready') {
        slot.ready = true;
        if (current) current.onReadyWorker(slot);
        if (warm && allReady() && options.onReady) options.onReady();
        return;
      }
      if (msg.type === 'error' && msg.id === null) {
        // the worker could not start
        if (current) current.fail(errorFromMessage(msg.error));
        return;
      }
      if (current) current.onMessage(slot, msg);
    });
    slot.worker.onerror = (event) => {
      event.preventDefault();
      if (current) current.fail(new Error(`a worker failed: ${event.message || 'unknown error'}`));
    };
    workers.push(slot);
    return slot;
  }

  function ensure(/** @type {number} */ n) {
    while (workers.length < n) spawn();
  }

  /** Terminates a worker whose core trapped and starts a fresh one in its place. */
  function replace(/** @type {{ worker: Worker, ready: boolean, busy: boolean }} */ slot) {
    slot.worker.terminate();
    const k = workers.indexOf(slot);
    const fresh = spawn(); // pushed at the end: move it into the trapped worker's place
    workers.pop();
    if (k >= 0) workers[k] = fresh;
    return fresh;
  }

  const pool = {
    /** Whether the warm workers are started and ready. */
    get ready() {
      return allReady();
    },
    /** Workers started. */
    get size() {
      return workers.length;
    },
    /** Whether a run is going on. */
    get running() {
      return current !== null;
    },
    /**
     * Runs `jobs` (requests without id: `{ type, ...fields }`).
     * @param {object[]} jobs
     * @param {RunOptions} [opts]
     * @returns {Promise<void>}
     */
    run(jobs, opts = {}) {
      if (current) return Promise.reject(new Error('the job runner is busy'));
      const unknown = jobs.find((j) => !JOBS[/** @type {{ type: string }} */ (j).type]);
      if (unknown) return Promise.reject(new Error(`no job ${/** @type {{ type: string }} */ (unknown).type} in the panel declaration`));
      const id = ++runId;
      const size = Math.max(1, opts.size || warm || 1);
      ensure(size);
      const slots = workers.slice(0, size);
      return new Promise((resolve, reject) => {
        let next = 0;
        let open = 0;
        /** @type {Map<any, { job: number, type: string }>} */
        const jobOf = new Map();
        const give = (/** @type {any} */ slot) => {
          if (!slot.ready || slot.busy || next >= jobs.length) return;
          const job = next++;
          const request = /** @type {{ type: string }} */ (jobs[job]);
          slot.busy = true;
          open++;
          jobOf.set(slot, { job, type: request.type });
          slot.worker.postMessage({ ...request, id, job });
        };
        const done = () => {
          if (open === 0 && next >= jobs.length) {
            current = null;
            resolve();
          }
        };
        current = {
          onReadyWorker(slot) {
            if (slots.includes(slot)) give(slot);
          },
          onMessage(slot, msg) {
            if (msg.id !== id) return; // a stale run
            const j = jobOf.get(slot);
            if (!j) return;
            // A trapped core may have left its memory half-changed: that worker is not used again.
            const trapped = msg.type === 'error' && msg.error && msg.error.trap;
            let next = slot;
            if (trapped) {
              next = replace(slot);
              const k = slots.indexOf(slot);
              if (k >= 0) slots[k] = next;
            }
            if (msg.type === 'error' && !opts.keepGoing) {
              this.fail(errorFromMessage(msg.error));
              return;
            }
            if (opts.onReply) opts.onReply(msg.type === 'error' ? { ...msg, error: errorFromMessage(msg.error) } : msg, j.job);
            if (current && isFinal(msg, j.type)) {
              slot.busy = false;
              jobOf.delete(slot);
              open--;
              give(next); // a fresh worker takes its next job once it is ready
              done();
            }
          },
          fail(e) {
            current = null;
            for (const slot of jobOf.keys()) slot.busy = false;
            reject(e);
          },
        };
        slots.forEach(give);
        done();
      });
    },
    /** Terminates every worker of an idle pool (their memory is freed); the next run starts new ones. */
    close() {
      if (current) return;
      for (const w of workers) w.worker.terminate();
      workers = [];
    },
    /** Terminates every worker (a run rejects with Cancelled) and starts the warm ones again. */
    cancel() {
      const c = current;
      current = null;
      for (const w of workers) w.worker.terminate();
      workers = [];
      if (c) c.fail(new Cancelled());
      ensure(warm);
    },
  };
  ensure(warm);
  return pool;
}
