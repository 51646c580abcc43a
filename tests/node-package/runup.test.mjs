// The run-up exports from Node (docs/formats.md, "Run-up document"): the preset validates, a
// split of the rpm values over two workers merges to what one chunk gives, and a bad document's
// error names the field.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import path from 'node:path';
import { pkgDir } from './common.mjs';

const require = createRequire(import.meta.url);
const r = require(path.join(pkgDir, 'rattlelab.js'));

const doc = JSON.stringify({
  gearbox: 'table2-gearbox',
  engine: { cylinders: 4, orders: [{ order: 2, table: [{ rpm: 1000, amplitude: 8 }, { rpm: 2000, amplitude: 4 }] }] },
  rpm: { from: 1000, to: 2000, steps: 3 },
  speeds: [5],
  run: { transient_periods: 10, record_periods: 5 },
  campbell: { signal: 'impacts', bins: 5, max_frequency_hz: 200 },
});

test('the preset validates: 800 to 3000 rpm over five speeds', () => {
  assert.deepEqual(r.runupPresetNames(), ['runup-table2']);
  const v = r.validateRunup(r.runupPreset('runup-table2'));
  assert.equal(v.rpm[0], 800);
  assert.equal(v.rpm.at(-1), 3000);
  assert.deepEqual(v.speeds, [1, 2, 3, 4, 5]);
  assert.deepEqual(v.orders, [2, 4]);
});

test('any split of the rpm values over workers merges to one run', () => {
  const whole = r.mergeRunup(doc, [r.runupPoints(doc, 0, 3, () => true)]);
  const b = r.runupPoints(doc, 1, 3, () => true);
  const a = r.runupPoints(doc, 0, 1, () => true);
  assert.deepEqual(r.mergeRunup(doc, [b, a]), whole);
  assert.deepEqual(whole.rpm, [1000, 1500, 2000]);
  // T = 60 · 2 / rpm for four strokes.
  assert.deepEqual(whole.points.map((p) => p.period_s), [0.12, 0.08, 0.06]);
  assert.deepEqual(whole.campbell.frequency_hz, [0, 50, 100, 150, 200]);
  assert.equal(whole.campbell.unit, 'N');
  assert.throws(() => r.mergeRunup(doc, [b]), { message: /^chunks/ });
});

test('a bad document names the field', () => {
  const bad = JSON.parse(doc);
  bad.rpm.from = -3;
  assert.throws(() => r.validateRunup(JSON.stringify(bad)), { message: /^rpm\.from/ });
  assert.throws(() => r.runupPoints(doc, 2, 9, () => true), { message: /^to/ });
});
