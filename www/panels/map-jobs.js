// @ts-check
// The Regime map panel's worker job (declared in www/panels.js, run by www/worker.js). Cells
// travel as the typed columns of `mapCells` (their buffers transferred); the panel decodes them
// with www/lib/batch.js.
import { buffersOf } from '../lib/batch.js';

/** @type {Record<string, import('../worker.js').JobHandler>} */
export const handlers = {
  'map.cells'(wasm, msg, post) {
    const cells = wasm.mapCells(msg.json, msg.start, msg.count);
    post({ type: 'cells', cells }, buffersOf(cells));
  },
};
