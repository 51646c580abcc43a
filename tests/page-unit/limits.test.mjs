// Unit tests of www/lib/limits.js: the core's work limits (`workLimits()`) and a run's estimate
// (`estimateWork(json)`), written by hand in the shapes the core documents (docs/formats.md,
// "Limits"), turned into field hints, the line next to Run and the message that refuses an
// over-limit run.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  readLimits, limitParts, limitAppliesTo, fieldHints, runLimits, workLine, overLimitText, percentWords, periodsAllowed,
  derivedBound, estimateOf, jobEstimate, jobLimit, baseScenarioJson, idlerScenarioJson,
} from '../../www/lib/limits.js';

// Entries of each kind of `field` the core lists: a run-wide work limit, a sum of two paths, an
// indexed path, a list, a product of two form fields, a product with a JS argument, a CLI option.
const LIMITS = [
  { key: 'max_work', field: 'run', value: 3e7, unit: 'evaluations', text: 'work of one run' },
  { key: 'max_job_work', field: 'steps, cells, stages, budget', value: 1e9, unit: 'evaluations', text: 'work of a sweep' },
  { key: 'max_periods', field: 'run.transient_periods + run.record_periods', value: 1e7, unit: 'periods', text: 'periods of one run, transient and recorded together' },
  { key: 'max_order', field: 'excitation.harmonics[k].order', value: 1e6, unit: '', text: 'largest harmonic order' },
  { key: 'min_period', field: 'excitation.period', value: 1e-6, unit: 's', text: 'shortest base period' },
  { key: 'max_steps', field: 'steps, x.steps, y.steps', value: 10000, unit: '', text: 'values of a sweep' },
  { key: 'max_cells', field: 'x.steps × y.steps', value: 1e6, unit: '', text: 'cells of a regime map' },
  { key: 'max_map_samples', field: 'samplesPerPeriod × record_periods', value: 2e6, unit: '', text: 'phase-map samples in all' },
  { key: 'max_spectrum_samples_per_period', field: '--samples-per-period', value: 65536, unit: '', text: 'samples per period of a spectrum' },
];
/** The page's display units: s → ms (× 1000), as www/lib/units.js has them. */
const display = (u) => (u === 's' ? { unit: 'ms', factor: 1e3 } : { unit: u, factor: 1 });

/**
 * An estimate as the core computes it: work = (search cells + segments per period × periods) ×
 * harmonics, fits = work ≤ limit.
 */
function estimate(spp, periods, limit, { harmonics = 1, cells = 64 } = {}) {
  const work = (cells + spp * periods) * harmonics;
  return { segments_per_period: spp, periods, harmonics, search_cells: cells, work, limit, fits: work <= limit };
}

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

test('a field is one path, a list, a sum or a product; [k] is any index; CLI options are left out', () => {
  assert.deepEqual(limitParts('run.transient_periods + run.record_periods'), { parts: ['run.transient_periods', 'run.record_periods'], product: false });
  assert.deepEqual(limitParts('steps, x.steps, y.steps'), { parts: ['steps', 'x.steps', 'y.steps'], product: false });
  assert.deepEqual(limitParts('x.steps × y.steps'), { parts: ['x.steps', 'y.steps'], product: true });
  assert.deepEqual(limitParts('excitation.harmonics[k].order').parts, ['excitation.harmonics[].order']);
  assert.deepEqual(limitParts('--samples-per-period × --periods').parts, []);
});

test('which fields a limit bounds', () => {
  assert.ok(limitAppliesTo('run.transient_periods + run.record_periods', 'run.record_periods'), 'each term of a sum');
  assert.ok(limitAppliesTo('excitation.harmonics[k].order', 'excitation.harmonics[3].order'), 'any index');
  assert.ok(limitAppliesTo('steps, x.steps, y.steps', 'x.steps'));
  assert.ok(!limitAppliesTo('steps, x.steps, y.steps', 'run.record_periods'));
  assert.ok(!limitAppliesTo('periods', 'run.record_periods'), 'a whole part of the path, not a suffix of a word');
  const map = ['x.steps', 'y.steps', 'run.record_periods'];
  assert.ok(limitAppliesTo('x.steps × y.steps', 'y.steps', map), 'a product of two fields of the form');
  assert.ok(!limitAppliesTo('samplesPerPeriod × record_periods', 'run.record_periods', map), 'a product with a setting the form does not show');
  assert.ok(!limitAppliesTo('', 'run.record_periods'));
});

test('field hints: the allowed range in one line in the form\'s units; every bound and why in the title', () => {
  const paths = ['run.record_periods', 'excitation.harmonics[0].order', 'excitation.period', 'pair.backlash', 'budget'];
  const hints = fieldHints(LIMITS, paths, display);
  assert.deepEqual(hints.get('run.record_periods'), { text: 'Up to 10,000,000 periods', title: 'at most 10,000,000 periods: periods of one run, transient and recorded together' });
  assert.equal(hints.get('excitation.harmonics[0].order').text, 'Up to 1,000,000');
  assert.deepEqual(hints.get('excitation.period'), { text: 'At least 0.001 ms', title: 'at least 0.001 ms: shortest base period' }, '1e-6 s shown in ms, a lower bound');
  assert.ok(!hints.has('pair.backlash'));
  assert.ok(!hints.has('budget'), 'the job work limit is not a field hint');
  assert.deepEqual(runLimits(LIMITS).map((l) => l.key), ['max_work', 'max_job_work']);
  const both = fieldHints([...LIMITS, { key: 'max_period', field: 'excitation.period', value: 1e6, unit: 's', text: 'longest base period' }], ['excitation.period'], display);
  assert.equal(both.get('excitation.period').text, 'From 0.001 to 1,000,000,000 ms', 'a lower and an upper bound read as one range');
  // A bound of the page's own (the charts' samples) is the tighter one: it is the one shown.
  const charts = fieldHints(LIMITS, ['run.record_periods'], display, [{ path: 'run.record_periods', value: 10000, unit: 'periods', why: 'for the charts' }]);
  assert.equal(charts.get('run.record_periods').text, 'Up to 10,000 periods');
  assert.match(charts.get('run.record_periods').title, /at most 10,000,000 periods: .*; at most 10,000 periods: for the charts$/);
});

test('a limit on a field times a page setting bounds the field at floor(limit / setting)', () => {
  assert.equal(derivedBound(LIMITS, 'max_map_samples', 200), 10000);
  assert.equal(derivedBound(LIMITS, 'max_map_samples', 300), 6666);
  assert.equal(derivedBound(LIMITS, 'no_such_limit', 200), null);
  assert.equal(derivedBound(null, 'max_map_samples', 200), null);
});

test('the share of the limit: work / limit in per cent; a run over the limit never reads 100 %', () => {
  const at = (work, limit) => ({ segments_per_period: 1, periods: work, work, limit, fits: work <= limit });
  assert.equal(percentWords(at(30000, 3e6)), '1');
  assert.equal(percentWords(at(3e5, 3e5)), '100', 'exactly at the limit');
  assert.equal(percentWords(at(1000001, 1e6)), '101', 'just over: not rounded down to 100');
  assert.equal(percentWords(at(999999, 1e6)), '99', 'just under: not rounded up to 100');
  assert.equal(percentWords(at(1, 1e9)), '< 0.01');
  assert.equal(percentWords(at(3000, 1e6)), '0.3');
  assert.equal(percentWords(at(5e6, 1e6)), '500');
});

test('periods allowed invert the work formula: floor((limit / harmonics − search cells) / segments per period)', () => {
  // Table 1 (one harmonic of order 1: 2 segments a period, 64 search cells) at 30,000,000.
  const t1 = estimate(2, 300, 3e7);
  assert.equal(periodsAllowed(t1), 14999968);
  const fits = (p) => (64 + 2 * p) * 1 <= 3e7;
  assert.ok(fits(periodsAllowed(t1)) && !fits(periodsAllowed(t1) + 1), 'the largest number that fits');
  const three = estimate(200, 300, 3e7, { harmonics: 3, cells: 1600 });
  const n = periodsAllowed(three);
  assert.ok((1600 + 200 * n) * 3 <= 3e7 && (1600 + 200 * (n + 1)) * 3 > 3e7);
  // Without harmonics and search cells, only an estimate that is exactly spp × periods is inverted.
  assert.equal(periodsAllowed({ segments_per_period: 10, periods: 5, work: 50, limit: 1000, fits: true }), 100);
  assert.equal(periodsAllowed({ segments_per_period: 10, periods: 5, work: 57, limit: 1000, fits: true }), null);
});

test('the line next to Run says the recorded periods left after the transient, and the share', () => {
  const e = estimate(100, 300, 1e6, { cells: 0 });
  assert.deepEqual(workLine(e, { transient: 200 }), { text: 'Up to 9,800 recorded periods; this run: 3 % of the work limit.', fits: true });
  assert.equal(workLine(e, { what: 'each simulation' }).text, 'Up to 10,000 periods in all; each simulation: 3 % of the work limit.');
  const over = estimate(100, 20000, 1e6, { cells: 0 });
  assert.equal(workLine(over, { transient: 20000 }).fits, false);
  assert.match(workLine(over, { transient: 20000 }).text, /^At most 10,000 periods in all, transient included; this run: 200 %/);
  assert.deepEqual(workLine(null), { text: '', fits: true });
  assert.equal(workLine(estimate(2, 300, 3e7), { transient: 200 }).text, 'Up to 14,999,768 recorded periods; this run: < 0.01 % of the work limit.');
  assert.equal(workLine(estimate(2, 300, 3e7), { transient: 200, maxPeriods: 1e7 }).text, 'Up to 9,999,800 recorded periods; this run: < 0.01 % of the work limit.',
    'the periods a run may have at most cap what the work allows');
});

test('the refusal names the fields by their labels', () => {
  const over = estimate(100, 20000, 1e6, { cells: 0 });
  assert.equal(overLimitText(over, ['Recorded periods']), 'This run needs 200 % of the work limit: lower Recorded periods.');
  assert.equal(overLimitText(over, ['Transient periods', 'Recorded periods'], 'each simulation'),
    'Each simulation needs 200 % of the work limit: lower Transient periods or Recorded periods.');
});

test('estimateOf: the core\'s estimate, or null without the export, for a document it refuses, or a foreign shape', () => {
  const e = estimate(2, 300, 3e7);
  assert.deepEqual(estimateOf({ estimateWork: () => e }, '{}'), e);
  assert.equal(estimateOf({}, '{}'), null);
  assert.equal(estimateOf({ estimateWork: () => { throw new Error('pair.backlash must be …'); } }, '{}'), null);
  assert.equal(estimateOf({ estimateWork: () => ({ work: 1 }) }, '{}'), null);
});

test('a job of many runs: runs × one run\'s work against the job limit (max_job_work)', () => {
  assert.equal(jobLimit(LIMITS), 1e9);
  assert.equal(jobLimit(null), null);
  const e = estimate(2, 300, 3e7); // 664 evaluations a run
  const job = jobEstimate(e, { runs: 1000, limit: 1e9, what: 'the sweep' });
  assert.equal(job.work, 664000);
  assert.ok(job.fits);
  assert.ok(!jobEstimate(e, { runs: 2e6, limit: 1e9, what: 'the sweep' }).fits, '1.328e9 > 1e9');
  assert.equal(jobEstimate(e, { runs: 10, limit: null, what: 'x' }), null, 'no job limit listed: no job share');
  const line = workLine(e, { what: 'each simulation', job: { runs: 2e6, limit: 1e9, what: 'the sweep' } });
  assert.equal(line.fits, false, 'a job over its limit refuses even when each run fits');
  assert.match(line.text, /each simulation: < 0.01 % of the work limit; the sweep \(2,000,000 simulations\): 133 % of the job limit\.$/);
});

test('the scenario of a sweep or map: its base scenario with the document\'s run over the scenario\'s own', () => {
  const doc = { scenario: { pair: { mass: 1 }, run: { transient_periods: 200, record_periods: 100, max_events: 5 } }, run: { record_periods: 20 }, steps: 4 };
  assert.deepEqual(JSON.parse(baseScenarioJson(doc)), { pair: { mass: 1 }, run: { transient_periods: 200, record_periods: 20, max_events: 5 } });
  assert.equal(baseScenarioJson({ scenario: 'table1' }), null, 'a preset name is not inline');
});

test('the scenario of a gearbox idler, with an optimisation\'s run over the gearbox\'s', () => {
  const calls = [];
  const wasm = { gearboxIdlerScenario: (json, stage, speed) => { calls.push([JSON.parse(json), stage, speed]); return '{"scenario":1}'; } };
  assert.equal(idlerScenarioJson(wasm, JSON.stringify({ stages: [], run: { transient_periods: 200, record_periods: 100 } }), { record_periods: 10 }), '{"scenario":1}');
  assert.deepEqual(calls[0], [{ stages: [], run: { transient_periods: 200, record_periods: 10 } }, 1, 2]);
  assert.equal(idlerScenarioJson({ gearboxIdlerScenario: () => { throw new Error('stages[0].mass …'); } }, '{}'), null);
  assert.equal(idlerScenarioJson({}, '{}'), null);
});
