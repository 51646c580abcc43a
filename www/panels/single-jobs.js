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
    );
    const r = /** @type {any} */ (result);
    // The Float64Arrays' buffers are transferred, not copied.
    const transfer = SERIES_ARRAYS.map((k) => r.series[k].buffer)
      .concat(MAPS_ARRAYS.map((k) => r.maps[k].buffer))
      .concat(['displacement', 'velocity'].flatMap((s) => [r.spectra[s].frequencyHz.buffer, r.spectra[s].amplitude.buffer]));
    post({ type: 'analysis', result, elapsedMs: performance.now() - started }, transfer);
  },
};
