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
//   { type: 'analyse', id, json, periods, samplesPerPeriod, mapSamplesPerPeriod,
//     spectrumSamplesPerPeriod }                          → progress*, then { type: 'analysis', id, result, elapsedMs }
//   { type: 'sweep-points', id, json, start, count }      → { type: 'points', id, points } (cold points)
//   { type: 'sweep-continuation', id, json }              → { type: 'point', id, point, direction, done, total }*
//                                                           then { type: 'branch-done', id }
//   { type: 'map-cells', id, json, start, count }         → { type: 'cells', id, cells }
//   { type: 'optimize', id, json, index }                → { type: 'progress', id, done, total }* (true evaluations)
//                                                           then { type: 'optimize-result', id, run, elapsedMs }
//   errors of any job                                     → { type: 'error', id, message }
// Cancelling is done by the page terminating this worker.
// Served over http this file loads pkg/rattlelab.js itself; in the offline bundle the page builds
// the worker from a blob that already starts with the wasm-bindgen glue.
'use strict';

if (typeof wasm_bindgen === 'undefined') {
  importScripts('pkg/rattlelab.js');
}

const SERIES_ARRAYS = ['t', 'x', 'y', 'yPlusBacklash', 'impactT', 'impactX', 'impactFlank', 'impactIntensity'];
const MAPS_ARRAYS = ['phaseZ', 'phaseZDot', 'phaseX', 'phaseXDot', 'poincareZ', 'poincareZDot', 'poincareX',
  'poincareXDot', 'impactPhase', 'impactRelativeSpeed', 'impactIntensity', 'impactFlank'];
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
  if (msg.type !== 'init' && !ready) {
    self.postMessage({ type: 'error', id: msg.id, message: 'the simulation module is not loaded' });
    return;
  }
  if (msg.type === 'optimize') {
    const started = performance.now();
    try {
      let last = 0;
      const run = wasm_bindgen.optimizeAlgorithm(msg.json, msg.index, (done, total) => {
        const now = performance.now();
        if (done === total || now - last > 100) {
          last = now;
          self.postMessage({ type: 'progress', id: msg.id, done, total });
        }
        return true;
      });
      self.postMessage({ type: 'optimize-result', id: msg.id, run, elapsedMs: performance.now() - started });
    } catch (e) {
      self.postMessage({ type: 'error', id: msg.id, message: errorText(e) });
    }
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
  if (msg.type === 'analyse') {
    const started = performance.now();
    try {
      const result = wasm_bindgen.analyseScenario(
        msg.json, msg.periods, msg.samplesPerPeriod, msg.mapSamplesPerPeriod, msg.spectrumSamplesPerPeriod,
        (done, total) => {
          self.postMessage({ type: 'progress', id: msg.id, done, total });
          return true;
        },
      );
      const transfer = SERIES_ARRAYS.map((k) => result.series[k].buffer)
        .concat(MAPS_ARRAYS.map((k) => result.maps[k].buffer))
        .concat(['displacement', 'velocity'].flatMap((s) => [result.spectra[s].frequencyHz.buffer, result.spectra[s].amplitude.buffer]));
      self.postMessage({ type: 'analysis', id: msg.id, result, elapsedMs: performance.now() - started }, transfer);
    } catch (e) {
      self.postMessage({ type: 'error', id: msg.id, message: errorText(e) });
    }
    return;
  }
  if (msg.type === 'sweep-points' || msg.type === 'map-cells') {
    try {
      if (msg.type === 'sweep-points') {
        self.postMessage({ type: 'points', id: msg.id, points: wasm_bindgen.sweepPoints(msg.json, msg.start, msg.count) });
      } else {
        self.postMessage({ type: 'cells', id: msg.id, cells: wasm_bindgen.mapCells(msg.json, msg.start, msg.count) });
      }
    } catch (e) {
      self.postMessage({ type: 'error', id: msg.id, message: errorText(e) });
    }
    return;
  }
  if (msg.type === 'sweep-continuation') {
    try {
      wasm_bindgen.sweepContinuation(msg.json, (done, total, point, direction) => {
        self.postMessage({ type: 'point', id: msg.id, point, direction, done, total });
        return true;
      });
      self.postMessage({ type: 'branch-done', id: msg.id });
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
