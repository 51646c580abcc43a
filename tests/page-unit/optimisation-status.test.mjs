// Unit tests of www/panels/optimisation-status.js: the Optimisation panel's status words for how
// its algorithms ended (docs/formats.md "optimize": each run's status done, cancelled or failed).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { finishedStatus, cancelledStatus, failureText } from '../../www/panels/optimisation-status.js';

const failedGa = { name: 'GA', status: 'failed', error: 'ga.population must be an even whole number of at least 4' };

test('a lone algorithm that failed is reported by name with its message, not as "Done: 0 of 1"', () => {
  const st = finishedStatus([failedGa], 1234);
  assert.deepEqual(st, { text: 'GA failed: ga.population must be an even whole number of at least 4', error: true });
  assert.doesNotMatch(st.text, /Done/);
});

test('with four algorithms a failed one is counted and named', () => {
  const outcomes = [{ name: 'DE', status: 'done' }, { name: 'SA', status: 'done' }, failedGa, { name: 'Kriging loop', status: 'done' }];
  const st = finishedStatus(outcomes, 12345);
  assert.equal(st.text, 'Done: 3 of 4 algorithms (1 failed) in 12.3 s wall. GA failed: ga.population must be an even whole number of at least 4');
  assert.equal(st.error, true);
});

test('without failures the status is the plain count', () => {
  assert.deepEqual(finishedStatus([{ name: 'DE', status: 'done' }], 500), { text: 'Done: 1 of 1 algorithm in 0.5 s wall.', error: false });
  const two = finishedStatus([{ name: 'DE', status: 'done' }, { name: 'SA', status: 'cancelled' }], 2000);
  assert.deepEqual(two, { text: 'Done: 2 of 2 algorithms in 2.0 s wall.', error: false });
});

test('every failure is named, in order', () => {
  const st = finishedStatus([{ name: 'DE', status: 'failed', error: 'a' }, { name: 'SA', status: 'done' }, { name: 'GA', status: 'failed', error: 'b' }], 1000);
  assert.equal(st.text, 'Done: 1 of 3 algorithms (2 failed) in 1.0 s wall. DE failed: a; GA failed: b');
});

test('a cancel keeps the finished runs and still names a failure', () => {
  assert.deepEqual(cancelledStatus([{ name: 'DE', status: 'done' }, { name: 'SA', status: null }]), { text: 'Cancelled; 1 finished run kept.', error: false });
  assert.deepEqual(cancelledStatus([failedGa, { name: 'DE', status: null }]), { text: `Cancelled; 0 finished runs kept. ${failureText(failedGa)}`, error: true });
});
