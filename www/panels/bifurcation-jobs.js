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
  'bifurcation.continue'(wasm, msg, post) {
    const result = wasm.continueOrbits(msg.json, (progress) => {
      post({ type: 'progress', ...progress });
      return true;
    });
    post({ type: 'continued', result });
  },
  'bifurcation.basins'(wasm, msg, post) {
    const chunk = wasm.basinsRows(msg.json, msg.fromRow, msg.toRow, (done, total) => {
      post({ type: 'progress', done, total });
      return true;
    });
    const buffers = [chunk.period, chunk.impacts_per_period, chunk.sticks, chunk.cycle_offsets, chunk.z, chunk.z_dot, chunk.contact, chunk.impact_offsets, chunk.intensities].map((a) => a.buffer);
    post({ type: 'basins-rows', chunk }, buffers);
  },
};
