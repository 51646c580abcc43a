// @ts-check
// The sensitivity job of the Optimisation tab (declared in www/panels.js under the optimisation
// panel, run by www/worker.js through www/panels/optimisation-jobs.js).

/** @type {Record<string, import('../worker.js').JobHandler>} */
export const handlers = {
  'optimisation.sensitivity'(wasm, msg, post) {
    const started = performance.now();
    let last = 0;
    const result = wasm.sensitivity(msg.json, (done, total) => {
      const now = performance.now();
      if (done === total || now - last > 100) {
        last = now;
        post({ type: 'progress', done, total });
      }
      return true;
    });
    post({ type: 'sensitivity-result', result, elapsedMs: performance.now() - started });
  },
};
