// The Listen block's pure logic (www/lib/audio.js): the audio document of a scenario and the
// gains of the A/B comparison, from the levels a render reports.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { audioDocument, abGains, amplitude, PEAK_DB, RMS_DB } from '../../www/lib/audio.js';

const scenario = JSON.stringify({ pair: { backlash: 3e-4 }, excitation: { period: 0.08 } });

test('the audio document carries the scenario, the length, the mesh tone and the normalisation', () => {
  const d = JSON.parse(audioDocument(scenario, { seconds: 2, meshHz: 675, raw: false }));
  assert.deepEqual(d.scenario, JSON.parse(scenario));
  assert.equal(d.seconds, 2);
  assert.deepEqual(d.mesh, { frequency: 675, level_db: -40 });
  assert.equal(d.format, 'pcm16');
  assert.deepEqual(d.normalise, { to: 'peak', level_db: PEAK_DB });
  const raw = JSON.parse(audioDocument(scenario, { seconds: 1, meshHz: null, raw: true }));
  assert.equal(raw.mesh, undefined, 'no mesh tone');
  assert.deepEqual(raw.normalise, { to: 'none' });
});

test('equal loudness brings both designs to the same RMS, and no peak above -1 dBFS', () => {
  const a = { raw_rms: 0.0892, raw_peak: 0.551 };
  const b = { raw_rms: 0.0562, raw_peak: 0.288 };
  const g = abGains(a, b, true);
  assert.ok(Math.abs(g.a * a.raw_rms - amplitude(RMS_DB)) < 1e-12);
  assert.ok(Math.abs(g.b * b.raw_rms - amplitude(RMS_DB)) < 1e-12);
  // A very peaky design: both gains lowered together, the RMS still equal.
  const peaky = { raw_rms: 0.01, raw_peak: 0.9 };
  const h = abGains(a, peaky, true);
  assert.ok(Math.abs(h.a * a.raw_rms - h.b * peaky.raw_rms) < 1e-12, 'equal RMS');
  assert.ok(Math.max(h.a * a.raw_peak, h.b * peaky.raw_peak) <= amplitude(PEAK_DB) * (1 + 1e-12));
});

test('one gain keeps the level difference, the louder peak at -1 dBFS; silence gets a finite gain', () => {
  const a = { raw_rms: 0.0892, raw_peak: 0.551 };
  const b = { raw_rms: 0.0562, raw_peak: 0.288 };
  const g = abGains(a, b, false);
  assert.equal(g.a, g.b);
  assert.ok(Math.abs(g.a * 0.551 - amplitude(PEAK_DB)) < 1e-12);
  const silent = { raw_rms: 0, raw_peak: 0 };
  const s = abGains(a, silent, true);
  assert.ok(Number.isFinite(s.a) && Number.isFinite(s.b) && s.b > 0);
  assert.deepEqual(abGains(silent, silent, false), { a: 1, b: 1 });
});
