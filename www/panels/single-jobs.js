// @ts-check
// The single-pair panel's worker job (declared in www/panels.js, run by www/worker.js).

import { handlers as audio } from './audio-jobs.js';

const SERIES_ARRAYS = ['t', 'x', 'y', 'yPlusBacklash', 'impactT', 'impactX', 'impactFlank', 'impactIntensity'];
const MAPS_ARRAYS = ['phaseZ', 'phaseZDot', 'phaseX', 'phaseXDot', 'poincareZ', 'poincareZDot', 'poincareX',
  'poincareXDot', 'impactPhase', 'impactRelativeSpeed', 'impactIntensity', 'impactFlank'];

/** @type {Record<string, import('../worker.js').JobHandler>} */
export const handlers = {
  ...audio,
  'single.analyse'(wasm, msg, post) {
    const started = performance.now();
    const result = wasm.analyseScenario(
      msg.json, msg.periods, msg.samplesPerPeriod, msg.mapSamplesPerPeriod, msg.spectrumSamplesPerPeriod,
      (done, total) => {
        post({ type: 'progress', done, total });
        return true;
      },
      msg.spectrumWindow,
    );
    const r = /** @type {any} */ (result);
    // The Float64Arrays' buffers are transferred, not copied.
    const transfer = SERIES_ARRAYS.map((k) => r.series[k].buffer)
      .concat(MAPS_ARRAYS.map((k) => r.maps[k].buffer))
      .concat(['displacement', 'velocity'].flatMap((s) => [r.spectra[s].frequencyHz.buffer, r.spectra[s].amplitude.buffer]));
    post({ type: 'analysis', result, elapsedMs: performance.now() - started }, transfer);
  },
  // Both spectra of a scenario with another window (the page asks when the Window select
  // changes after a run): one run per signal, the motion itself unchanged.
  'single.spectra'(wasm, msg, post) {
    const result = {
      displacement: wasm.spectrum(msg.json, 'displacement', null, msg.samplesPerPeriod, 8, msg.window),
      velocity: wasm.spectrum(msg.json, 'velocity', null, msg.samplesPerPeriod, 8, msg.window),
    };
    const r = /** @type {any} */ (result);
    const transfer = ['displacement', 'velocity'].flatMap((s) => [r[s].frequencyHz.buffer, r[s].amplitude.buffer]);
    post({ type: 'spectra', result }, transfer);
  },
};
