// Unit tests of the Run-up panel's pure logic (www/lib/runup.js): the rpm split covers every index
// once, a chunk's points are read in both shapes, and the CSV has one row per rpm × speed × idler.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { splitRpm, chunkPoints, runupRows } from '../../www/lib/runup.js';

test('the rpm split covers every index exactly once, in order, about three chunks per worker', () => {
  for (const [n, w] of [[1, 4], [4, 2], [45, 2], [45, 16], [100, 3]]) {
    const ranges = splitRpm(n, w);
    const seen = ranges.flatMap(([a, b]) => Array.from({ length: b - a }, (_, k) => a + k));
    assert.deepEqual(seen, Array.from({ length: n }, (_, k) => k), `${n} over ${w}`);
    assert.ok(ranges.every(([a, b]) => b > a));
    assert.ok(ranges.length <= 3 * w || ranges.length === n);
  }
});

const idler = (stage, w) => ({ stage, name: `s${stage}`, metrics: { impact_rate_hz: 100, rms_intensity_ns: 0.01, max_abs_intensity_ns: 0.02, dissipated_power_w: w }, level_db: 60 });
const point = (rpm) => ({ rpm, speeds: [{ speed: 1, total_db: 70, idlers: [idler(2, 0.001), idler(3, 0.004)] }, { speed: 2, total_db: 71, idlers: [idler(1, 0.002)] }], worst: { speed: 1, stage: 3 } });

test('a chunk is read as a list of { index, point } or as { points }', () => {
  assert.deepEqual(chunkPoints([{ index: 0, point: point(800) }]).map((p) => p.rpm), [800]);
  assert.deepEqual(chunkPoints({ points: [point(900), point(1000)] }).map((p) => p.rpm), [900, 1000]);
  assert.deepEqual(chunkPoints(null), []);
});

test('the CSV has one row per rpm × speed × idler, power in mW, the worst idler marked', () => {
  const { head, rows } = runupRows([point(2000), point(1000)]);
  assert.equal(rows.length, 2 * 3);
  assert.equal(head.length, rows[0].length);
  assert.deepEqual(rows.map((r) => r[0]), [1000, 1000, 1000, 2000, 2000, 2000], 'rpm order');
  const power = head.indexOf('dissipated impact power (mW)');
  assert.equal(rows[1][power], 4);
  assert.deepEqual(rows.map((r) => r[r.length - 1]), [0, 1, 0, 0, 1, 0]);
});
