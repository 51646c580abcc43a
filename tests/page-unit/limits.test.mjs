// Unit tests of www/lib/limits.js: the core's work limits (`workLimits()`) and a run's estimate
// (`estimateWork(json)`), written by hand in the shapes the core gives, turned into field hints, the
// line next to Run and the message that refuses an over-limit run.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  readLimits, limitAppliesTo, fieldHints, runLimits, workLine, overLimitText, percentWords, periodsAllowed, limitWords,
} from '../../www/lib/limits.js';

const LIMITS = [
  { key: 'work', field: '', value: 2e9, unit: 'segments', text: 'at most 2000000000 event-search segments per run' },
  { key: 'record_periods', field: 'run.record_periods', value: 10000, unit: 'periods', text: 'Up to 10000 recorded periods' },
  { key: 'order', field: 'excitation.harmonics[].order', value: 4096, unit: '', text: '' },
];

/** An estimate as the core states it: work = segments per period × periods, fits = work ≤ limit. */
const estimate = (spp, periods, limit) => ({ segments_per_period: spp, periods, work: spp * periods, limit, fits: spp * periods <= limit });

test('no workLimits export (or a failing one): no limits, so no hints', () => {
  assert.equal(readLimits({}), null);
  assert.equal(readLimits(null), null);
  assert.equal(readLimits({ workLimits: () => { throw new Error('x'); } }), null);
  assert.deepEqual(fieldHints(null, ['run.record_periods']), new Map());
});

test('readLimits keeps only entries of the documented shape', () => {
  const got = readLimits({ workLimits: () => [...LIMITS, { key: 'bad', field: 'x', value: NaN }, null, 'text'] });
  assert.deepEqual(got, LIMITS);
});

test('a limit applies to its own path, any index of a [] pattern, or a path ending in its field', () => {
  assert.ok(limitAppliesTo('run.record_periods', 'run.record_periods'));
  assert.ok(limitAppliesTo('excitation.harmonics[].order', 'excitation.harmonics[3].order'));
  assert.ok(limitAppliesTo('record_periods', 'run.record_periods'));
  assert.ok(!limitAppliesTo('record_periods', 'run.transient_periods'));
  assert.ok(!limitAppliesTo('periods', 'run.record_periods'), 'a whole part of the path, not a suffix of a word');
  assert.ok(!limitAppliesTo('', 'run.record_periods'), 'a run-wide limit bounds no field');
});

test('field hints use the core\'s words, else "at most <value> <unit>"', () => {
  const hints = fieldHints(LIMITS, ['run.record_periods', 'excitation.harmonics[0].order', 'pair.backlash']);
  assert.equal(hints.get('run.record_periods'), 'Up to 10000 recorded periods');
  assert.equal(hints.get('excitation.harmonics[0].order'), 'at most 4096');
  assert.ok(!hints.has('pair.backlash'));
  assert.equal(limitWords({ key: 'k', field: 'f', value: 5, unit: 'periods', text: ' ' }), 'at most 5 periods');
  assert.deepEqual(runLimits(LIMITS).map((l) => l.key), ['work']);
});

test('the share of the limit: work / limit in per cent; a run over the limit never reads 100 %', () => {
  assert.equal(percentWords(estimate(100, 300, 3e6)), '1');
  assert.equal(percentWords(estimate(1000, 300, 3e5)), '100', 'exactly at the limit');
  assert.equal(percentWords(estimate(1, 1000001, 1e6)), '101', 'just over: not rounded down to 100');
  assert.equal(percentWords(estimate(1, 999999, 1e6)), '99', 'just under: not rounded up to 100');
  assert.equal(percentWords(estimate(1, 1, 1e9)), '< 0.01');
  assert.equal(percentWords(estimate(3, 1000, 1e6)), '0.3');
  assert.equal(percentWords(estimate(1000, 5000, 1e6)), '500');
});

test('periods allowed = floor(limit / segments per period); the line says the recorded periods left after the transient', () => {
  const e = estimate(1000, 300, 1e7);
  assert.equal(periodsAllowed(e), 10000);
  assert.deepEqual(workLine(e, { transient: 200 }), { text: 'Up to 9800 recorded periods (after 200 transient); this run: 3 % of the work limit.', fits: true });
  assert.equal(workLine(e, { what: 'each simulation' }).text, 'Up to 10000 periods in all; each simulation: 3 % of the work limit.');
  const over = estimate(1000, 20000, 1e7);
  assert.equal(workLine(over, { transient: 20000 }).fits, false);
  assert.match(workLine(over, { transient: 20000 }).text, /^At most 10000 periods in all, transient included; this run: 200 %/);
  assert.deepEqual(workLine(null), { text: '', fits: true });
});

test('the refusal names the fields by their labels', () => {
  const over = estimate(1000, 20000, 1e7);
  assert.equal(overLimitText(over, ['Recorded periods']), 'This run needs 200 % of the work limit: lower Recorded periods.');
  assert.equal(overLimitText(over, ['Transient periods', 'Recorded periods'], 'each simulation'),
    'Each simulation needs 200 % of the work limit: lower Transient periods or Recorded periods.');
});
