// @ts-check
// The Optimisation panel's worker job (declared in www/panels.js, run by www/worker.js).
import { handlers as sensitivity } from './sensitivity-jobs.js';

/** @type {Record<string, import('../worker.js').JobHandler>} */
export const handlers = {
  ...sensitivity,
  'optimisation.algorithm'(wasm, msg, post) {
    const started = performance.now();
    let last = 0;
    const run = wasm.optimizeAlgorithm(msg.json, msg.index, (done, total) => {
      const now = performance.now();
      if (done === total || now - last > 100) {
        last = now;
        post({ type: 'progress', done, total });
      }
      return true;
    });
    post({ type: 'optimize-result', run, elapsedMs: performance.now() - started });
  },
};
