// @ts-check
// The Run-up panel's worker job (declared in www/panels.js, run by www/worker.js): the points of
// rpm indices from .. to (exclusive) of a run-up document, `runupPoints`.

/** @type {Record<string, import('../worker.js').JobHandler>} */
export const handlers = {
  'runup.points'(wasm, msg, post) {
    let last = 0;
    const chunk = wasm.runupPoints(msg.json, msg.from, msg.to, (done, total) => {
      const now = performance.now();
      if (done === total || now - last > 100) {
        last = now;
        post({ type: 'progress', done, total });
      }
      return true;
    });
    post({ type: 'runup-chunk', chunk, from: msg.from, to: msg.to });
  },
};
