// fitGearboxNoise (docs/formats.md, `gearbox --fit-noise`; docs/model.md section 4, "Fitting k
// and L_basic"): on the Table 2 preset's evaluated impacts, totals made in JavaScript by paper
// (11) and (13) from known constants give those constants back; the preset's own constants are
// the fit to the paper's five totals; the floor is L_basic + 10 lg 4; bad targets are named.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import path from 'node:path';
import { pkgDir } from './common.mjs';

const require = createRequire(import.meta.url);
const r = require(path.join(pkgDir, 'rattlelab.js'));
const doc = r.gearboxPreset('table2-gearbox');
const result = r.gearbox(doc);

/** Paper (11) summed by (13): each speed's total for constants k (1/(N·s)) and l (dB). */
const totals = (k, l) => result.speeds.map((s) =>
  10 * Math.log10(s.idlers.reduce((sum, i) => sum + k * i.max_abs_intensity + 10 ** (0.1 * l), 0)));

test('totals made by known constants give those constants back', () => {
  for (const [k, l] of [[4.3e8, 54], [1e8, 68]]) {
    const fit = r.fitGearboxNoise(result, totals(k, l));
    assert.ok(Math.abs(fit.noise_fit.k / k - 1) < 1e-6, `k ${fit.noise_fit.k} for ${k}`);
    assert.ok(Math.abs(fit.noise_fit.l_basic - l) < 1e-6, `L ${fit.noise_fit.l_basic} for ${l}`);
    assert.ok(fit.noise_fit.rms_db < 1e-8);
    // The result carries the fitted constants and their floor.
    assert.equal(fit.k, fit.noise_fit.k);
    for (const s of fit.speeds) assert.ok(Math.abs(s.floor_db - (fit.l_basic + 10 * Math.log10(4))) < 1e-12);
  }
});

test("the preset's constants are the fit to the paper's five initial totals", () => {
  const preset = JSON.parse(doc).noise;
  const paper = [75.49, 74.55, 77.41, 74.94, 75.91];
  const fit = r.fitGearboxNoise(result, new Float64Array(paper));
  // The wasm core's intensities may differ from the native ones in the last bits (its own libm),
  // and the least-squares valley is flat along L_basic (docs/model.md section 4), so the
  // constants agree to about 1e-7, the minimum itself to rounding.
  assert.ok(Math.abs(fit.noise_fit.k / preset.k - 1) < 1e-6);
  assert.ok(Math.abs(fit.noise_fit.l_basic - preset.l_basic) < 1e-5);
  const atPreset = totals(preset.k, preset.l_basic).map((t, i) => t - paper[i]);
  const rmsAtPreset = Math.sqrt(atPreset.reduce((a, e) => a + e * e, 0) / 5);
  assert.ok(fit.noise_fit.rms_db <= rmsAtPreset + 1e-12 && rmsAtPreset - fit.noise_fit.rms_db < 1e-9);
  // L_basic free: least-squares residuals have zero mean; each is total − target.
  const res = fit.noise_fit.residuals_db;
  assert.ok(Math.abs(res.reduce((a, b) => a + b, 0)) < 1e-9);
  res.forEach((e, i) => assert.ok(Math.abs(e - (fit.speeds[i].total_db - paper[i])) < 1e-12));
  // Also after a postMessage-like round trip of the result.
  const again = r.fitGearboxNoise(structuredClone(result), paper);
  assert.deepEqual(again.noise_fit, fit.noise_fit);
});

test('bad targets are named', () => {
  assert.throws(() => r.fitGearboxNoise(result, [75, 75]), (e) => e.detail.path === 'targets');
  assert.throws(() => r.fitGearboxNoise(result, [75, 75, NaN, 75, 75]), (e) => e.detail.path === 'targets[2]');
  assert.throws(() => r.fitGearboxNoise(result, [75, 75, '75', 75, 75]), (e) => e.detail.path === 'targets[2]');
  assert.throws(() => r.fitGearboxNoise({ speeds: 3 }, [75]), (e) => e.detail.path === 'result');
});
