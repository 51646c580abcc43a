// @ts-check
// The Bifurcation panel's worker jobs (declared in www/panels.js, run by www/worker.js).

/** @type {Record<string, import('../worker.js').JobHandler>} */
export const handlers = {
  'bifurcation.points'(wasm, msg, post) {
    post({ type: 'points', points: wasm.sweepPoints(msg.json, msg.start, msg.count) });
  },
  'bifurcation.continuation'(wasm, msg, post) {
    wasm.sweepContinuation(msg.json, (done, total, point, direction) => {
      post({ type: 'point', point, direction, done, total });
      return true;
    });
    post({ type: 'branch-done' });
  },
};
