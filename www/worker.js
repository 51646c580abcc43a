// rattlelab simulation worker: runs the wasm core off the main thread.
//
// Protocol (messages from the page):
//   { type: 'init', module: WebAssembly.Module }          → { type: 'ready' }
//   { type: 'run', id, json, periods, samplesPerPeriod }  → { type: 'progress', id, done, total }*
//                                                           then { type: 'result', id, series, elapsedMs }
//                                                           or   { type: 'error', id, message }
//   { type: 'gearbox', id, json }                         → { type: 'progress', id, done, total }*
//                                                           then { type: 'gearbox-result', id, result, elapsedMs }
//                                                           or   { type: 'error', id, message }
// Cancelling is done by the page terminating this worker.
// Served over http this file loads pkg/rattlelab.js itself; in the offline bundle the page builds
// the worker from a blob that already starts with the wasm-bindgen glue.
'use strict';

if (typeof wasm_bindgen === 'undefined') {
  importScripts('pkg/rattlelab.js');
}

const SERIES_ARRAYS = ['t', 'x', 'y', 'yPlusBacklash', 'impactT', 'impactX', 'impactFlank', 'impactIntensity'];
let ready = false;

function errorText(e) {
  return String((e && e.message) || e);
}

self.onmessage = (event) => {
  const msg = event.data;
  if (msg.type === 'init') {
    try {
      wasm_bindgen.initSync({ module: msg.module });
      ready = true;
      self.postMessage({ type: 'ready' });
    } catch (e) {
      self.postMessage({ type: 'error', id: null, message: 'cannot start the simulation: ' + errorText(e) });
    }
    return;
  }
  if ((msg.type === 'run' || msg.type === 'gearbox') && !ready) {
    self.postMessage({ type: 'error', id: msg.id, message: 'the simulation module is not loaded' });
    return;
  }
  if (msg.type === 'gearbox') {
    const started = performance.now();
    try {
      const result = wasm_bindgen.gearboxWithProgress(msg.json, (done, total) => {
        self.postMessage({ type: 'progress', id: msg.id, done, total });
        return true;
      });
      self.postMessage({ type: 'gearbox-result', id: msg.id, result, elapsedMs: performance.now() - started });
    } catch (e) {
      self.postMessage({ type: 'error', id: msg.id, message: errorText(e) });
    }
    return;
  }
  if (msg.type === 'run') {
    if (!ready) {
      self.postMessage({ type: 'error', id: msg.id, message: 'the simulation module is not loaded' });
      return;
    }
    const started = performance.now();
    try {
      const series = wasm_bindgen.simulateSeriesWithProgress(
        msg.json,
        msg.periods,
        msg.samplesPerPeriod,
        (done, total) => {
          self.postMessage({ type: 'progress', id: msg.id, done, total });
          return true;
        },
      );
      const transfer = SERIES_ARRAYS.map((k) => series[k].buffer);
      self.postMessage({ type: 'result', id: msg.id, series, elapsedMs: performance.now() - started }, transfer);
    } catch (e) {
      self.postMessage({ type: 'error', id: msg.id, message: errorText(e) });
    }
  }
};
