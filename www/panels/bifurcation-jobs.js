// @ts-check
// The Bifurcation panel's worker jobs (declared in www/panels.js, run by www/worker.js). Cold
// points travel as the typed columns of `sweepPoints` (their buffers transferred); the panel
// decodes them with www/lib/batch.js.
import { buffersOf } from '../lib/batch.js';

/** @type {Record<string, import('../worker.js').JobHandler>} */
export const handlers = {
  'bifurcation.points'(wasm, msg, post) {
    const points = wasm.sweepPoints(msg.json, msg.start, msg.count);
    post({ type: 'points', points }, buffersOf(points));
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
    post({ type: 'basins-rows', chunk }, buffersOf(chunk));
  },
};
