// Unit tests of www/lib/compare.js (the A/B pins per panel, and their page-state form) and of
// www/panels/compare-table.js (the difference table and the parameter diff), in Node.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as compare from '../../www/lib/compare.js';
import { paramDiff, describeField, singleRows, gearboxRows, rowDiff, showDiff } from '../../www/panels/compare-table.js';

const docA = JSON.stringify({ pair: { backlash: 3e-4 } }, null, 2);
const docB = JSON.stringify({ pair: { backlash: 1e-4 } }, null, 2);

test('pins are held per panel and listeners hear each change once', () => {
  const heard = [];
  const off = compare.onPinChange((panel) => heard.push(panel));
  compare.pin('single', 'a', { label: 'A', panel: 'single', doc: docA });
  compare.pin('single', 'a', { label: 'A', panel: 'single', doc: docA });
  compare.pin('gearbox', 'b', { label: 'after', panel: 'gearbox', doc: docB });
  assert.deepEqual(heard, ['single', 'gearbox'], 'an identical re-pin is not a change');
  assert.equal(compare.pinned('single').a.doc, docA);
  assert.equal(compare.pinned('single').b, null);
  assert.equal(compare.pinned('gearbox').a, null);
  assert.equal(compare.pinned('gearbox').b.label, 'after');
  off();
  compare.clear('single');
  compare.clear('gearbox');
  assert.deepEqual(heard, ['single', 'gearbox'], 'unsubscribed');
  assert.deepEqual(compare.pinned('single'), { a: null, b: null });
});

test('the pins round-trip through the page state exactly, and nothing pinned stores nothing', () => {
  assert.equal(compare.toState('single'), undefined);
  compare.pin('single', 'a', { label: 'A', panel: 'single', doc: docA });
  compare.pin('single', 'b', { label: 'B', panel: 'single', doc: docB });
  const stored = JSON.parse(JSON.stringify(compare.toState('single')));
  assert.deepEqual(stored.a.doc, JSON.parse(docA), 'a saved state holds the document as an object');
  compare.clear('single');
  compare.fromState('single', stored);
  assert.equal(compare.pinned('single').a.doc, docA, 'the same document text comes back');
  assert.equal(compare.pinned('single').b.doc, docB);
  compare.fromState('single', undefined);
  assert.deepEqual(compare.pinned('single'), { a: null, b: null });
});

test('malformed pins are refused in words, naming the field, and change nothing', () => {
  assert.throws(() => compare.pin('map', 'a', null), /panel must be one of single, gearbox/);
  assert.throws(() => compare.pin('single', 'c', null), /slot must be "a" or "b"/);
  assert.throws(() => compare.pin('single', 'a', { label: '', panel: 'single', doc: docA }), /"label"/);
  assert.throws(() => compare.pin('single', 'a', { label: 'A', panel: 'gearbox', doc: docA }), /"panel" must be "single"/);
  assert.throws(() => compare.pin('single', 'a', { label: 'A', panel: 'single', doc: '{' }), /"doc" is not JSON/);
  assert.throws(() => compare.fromState('single', { a: { label: 'A', doc: 1 } }), /pins\.a\.doc must be/);
  assert.throws(() => compare.fromState('single', { c: {} }), /only the slots a and b/);
  assert.throws(() => compare.checkState('single', { b: { label: 'B', doc: {} } }, () => { throw new Error('pair is missing'); }), /pins\.b \(design B\): pair is missing/);
  assert.deepEqual(compare.pinned('single'), { a: null, b: null }, 'a refused state changes nothing');
});

test('the parameter diff lists exactly the fields that differ, in display units', () => {
  const a = { pair: { backlash: 3e-4, mass: 0.35 }, excitation: { period: 0.08, harmonics: [{ order: 1, amplitude: 6.28, phase: 0 }] }, stages: [{ mass: 0.2 }, { mass: 0.3 }] };
  const b = { pair: { backlash: 1e-4, mass: 0.35 }, excitation: { period: 0.08, harmonics: [{ order: 1, amplitude: 6.28, phase: 0 }, { order: 2, amplitude: 1, phase: 0 }] }, stages: [{ mass: 0.2 }, { mass: 0.25 }] };
  const diff = paramDiff(a, b);
  assert.deepEqual(diff.map((d) => d.path), ['pair.backlash', 'excitation.harmonics[1]', 'stages[1].mass']);
  assert.deepEqual(paramDiff(a, JSON.parse(JSON.stringify(a))), [], 'equal documents differ nowhere');
  const f = describeField('pair.backlash');
  assert.equal(f.label, 'Backlash j');
  assert.equal(f.show(3e-4), '0.3 mm');
  assert.equal(describeField('stages[1].mass').label, 'Stage 2: idler mass');
  assert.equal(describeField('excitation.harmonics[1]').show(undefined), '(none)');
});

const motion = (ipp, period, lyap) => ({ impacts_per_period: ipp, impacts_per_period_by_flank: [ipp / 2, ipp / 2], period, lyapunov_per_period: lyap });
const metrics = (rate, power) => ({ impact_rate_hz: rate, rms_intensity_ns: 0.01, max_abs_intensity_ns: 0.03, dissipated_power_w: power, tail_power_w: 0 });

test('the single-pair difference table has A − B of every quantity, and none where one is undefined', () => {
  const rows = singleRows({ motion: motion(2, 1, null), metrics: metrics(25, 0.01) }, { motion: motion(3, null, 0.1), metrics: metrics(37.5, 0.004) });
  const by = Object.fromEntries(rows.map((r) => [r.key, r]));
  assert.equal(rowDiff(by.impacts_per_period), -1);
  assert.equal(rowDiff(by.impact_rate_hz), 25 - 37.5);
  assert.equal(rowDiff(by.period), null, 'B is not periodic');
  assert.equal(rowDiff(by.lyapunov_per_period), null, 'A is superstable');
  assert.equal(showDiff(by.dissipated_power_w), '+6', 'power in mW, signed');
  assert.ok(!('spl_db' in by), 'no SPL row without noise constants');
});

test('the gearbox difference table matches speeds and idlers by number', () => {
  const idler = (stage, level) => ({ stage, name: String(stage), level_db: level, impacts_per_period: 2, metrics: metrics(10, 0.001) });
  const ra = { worst_db: 76, speeds: [{ speed: 1, total_db: 76, idlers: [idler(2, 70)] }, { speed: 2, total_db: 74, idlers: [idler(1, 71)] }] };
  const rb = { worst_db: 75, speeds: [{ speed: 1, total_db: 75, idlers: [idler(2, 69.5)] }] };
  const by = Object.fromEntries(gearboxRows(ra, rb).map((r) => [r.key, r]));
  assert.equal(rowDiff(by.worst_db), 1);
  assert.equal(rowDiff(by['speed1.stage2.level_db']), 0.5);
  assert.equal(by['speed2.total_db'].b, null, 'B has no second speed');
  assert.equal(rowDiff(by['speed2.total_db']), null);
  assert.equal(by['speed1.total_db'].label, '1st speed: total l_psum');
});

test('a page state carries the pinned pair through its URL code, and bad pins are refused by the codec', async () => {
  const codec = await import('../../www/state-codec.js');
  const pins = { a: { label: 'Table 1', doc: { pair: { backlash: 3e-4 } } }, b: { label: 'j = 0.1 mm', doc: { pair: { backlash: 1e-4 } } } };
  const doc = codec.make('single', { scenario: { pair: {}, excitation: {} }, pins });
  assert.deepEqual((await codec.decode(await codec.encode(doc))).state.pins, pins);
  assert.throws(() => codec.make('map', { map: {}, pins }), /only a single or gearbox state holds pins/);
  assert.throws(() => codec.make('single', { scenario: {}, pins: { a: { label: 'x', doc: 3 } } }), /pins\.a\.doc must be/);
});
