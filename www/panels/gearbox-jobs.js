// @ts-check
// The gearbox panel's worker job (declared in www/panels.js, run by www/worker.js).

/** @type {Record<string, import('../worker.js').JobHandler>} */
export const handlers = {
  'gearbox.run'(wasm, msg, post) {
    const started = performance.now();
    const result = wasm.gearboxWithProgress(msg.json, (done, total) => {
      post({ type: 'progress', done, total });
      return true;
    });
    post({ type: 'gearbox-result', result, elapsedMs: performance.now() - started });
  },
};
