// Long recorded windows through the package (issue 11, item 12): the single-pair analysis the page
// runs, `analyseScenario(json, 656, 400, 200, 512, …)` with the page's own samplings, works at 656,
// 1000 and 10 000 recorded periods (656 once trapped with the bare "unreachable": a spectrum sample
// exactly on a period boundary fell outside the dense output), and past the largest count the
// samplings allow it throws an Error naming `run.record_periods`, the field the user sets, with
// that count. The spectra are taken over a whole number of motion periods.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import path from 'node:path';
import { pkgDir } from './common.mjs';

const require = createRequire(import.meta.url);
const r = require(path.join(pkgDir, 'rattlelab.js'));

/** The page's samplings of the single-pair analysis (www/panels/single.js). */
const SERIES = 400;
const MAP = 200;
const SPECTRUM = 512;
/** The phase map's budget of samples over the recorded window (src/wasm/analysis.rs). */
const MAP_TOTAL = 2_000_000;

function table1(recorded) {
  const doc = JSON.parse(r.preset('table1'));
  doc.run.record_periods = recorded;
  return { doc, json: JSON.stringify(doc) };
}

for (const recorded of [656, 1000, 10_000]) {
  test(`analyseScenario runs Table 1 over ${recorded} recorded periods`, () => {
    const { doc, json } = table1(recorded);
    let calls = 0;
    const a = r.analyseScenario(json, 656, SERIES, MAP, SPECTRUM, () => { calls += 1; return true; });
    assert.ok(calls > 0, 'progress reported');
    const T = doc.excitation.period;
    assert.equal(a.series.periodsShown, Math.min(656, recorded));
    // Every map sample of every recorded period is there.
    assert.equal(a.maps.phaseZ.length, recorded * MAP);
    // One strobe per recorded period (the strobe at the window's start and end both counted).
    assert.ok(Math.abs(a.maps.poincareZ.length - recorded) <= 1, `${a.maps.poincareZ.length} strobes`);
    const n = a.motion.period;
    assert.ok(Number.isInteger(n) && n >= 1, 'Table 1 is periodic');
    for (const signal of ['displacement', 'velocity']) {
      const s = a.spectra[signal];
      // The largest whole multiple of the motion's period within the recorded periods.
      assert.equal(s.periods, Math.floor(recorded / n) * n);
      assert.ok(Math.abs(s.resolutionHz - 1 / (s.periods * T)) <= 1e-12 / (s.periods * T));
      // N = P · samples per period real samples give N/2 + 1 single-sided bins.
      assert.equal(s.amplitude.length, (s.periods * SPECTRUM) / 2 + 1);
      assert.ok(s.amplitude.every(Number.isFinite), `${signal} amplitudes finite`);
      // A T-periodic motion's strongest line is a multiple of 1/T.
      const f = s.peaks[0].frequency_hz * T;
      assert.ok(Math.abs(f - Math.round(f)) < 1e-9, `first line at ${s.peaks[0].frequency_hz} Hz`);
    }
  });
}

test('spectrum() of Table 1 over 656 recorded periods gives every bin', () => {
  const { json } = table1(656);
  const s = r.spectrum(json, 'displacement', null, SPECTRUM, 8);
  assert.equal(s.periods, 656);
  assert.equal(s.amplitude.length, (656 * SPECTRUM) / 2 + 1);
});

test('past the samplings’ budget analyseScenario names run.record_periods, before the run', () => {
  const max = MAP_TOTAL / MAP; // 10 000 periods at 200 map samples each
  const { json } = table1(max + 1);
  let calls = 0;
  assert.throws(
    () => r.analyseScenario(json, 50, SERIES, MAP, SPECTRUM, () => { calls += 1; return true; }),
    (e) => {
      assert.ok(e instanceof Error);
      assert.match(e.message, /^run\.record_periods/);
      assert.doesNotMatch(e.message, /samplesPerPeriod|samples_per_period/);
      assert.equal(e.detail.path, 'run.record_periods');
      assert.equal(e.detail.value, max + 1);
      assert.equal(e.detail.upper, max);
      assert.equal(e.detail.integer, true);
      return true;
    },
  );
  assert.equal(calls, 0, 'refused before simulating');
});

test('a time-response window too long for its sampling names periods', () => {
  const { json } = table1(10_000);
  // 400 samples per period allow 5000 periods drawn (2 000 000 samples).
  assert.throws(() => r.analyseScenario(json, 5001, SERIES, MAP, SPECTRUM, () => true), (e) => {
    assert.match(e.message, /^periods/);
    assert.equal(e.detail.path, 'periods');
    assert.equal(e.detail.upper, 5000);
    return true;
  });
});
