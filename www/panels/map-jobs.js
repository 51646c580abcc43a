// @ts-check
// The Regime map panel's worker job (declared in www/panels.js, run by www/worker.js).

/** @type {Record<string, import('../worker.js').JobHandler>} */
export const handlers = {
  'map.cells'(wasm, msg, post) {
    post({ type: 'cells', cells: wasm.mapCells(msg.json, msg.start, msg.count) });
  },
};
