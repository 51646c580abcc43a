// Unit tests of www/lib/messages.js: core error details (written by hand from the structured
// errors contract, docs/web.md "Errors") in words and display units, never from message text.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { describe, ruleWords, errorDetail } from '../../www/lib/messages.js';

/** A detail as the contract defines it: every field present, the given ones set. */
function detail(fields) {
  return {
    kind: 'out_of_range', message: '', path: null, value: null, unit: '', allowed: null,
    lower: null, lower_inclusive: false, upper: null, upper_inclusive: false, integer: false,
    relative_to: null, other: null, ...fields,
  };
}
/** An Error the way every wasm export throws it. */
function thrown(fields) {
  const d = detail(fields);
  const e = new Error(d.message || 'a message the page must not read');
  e.detail = d;
  return e;
}

test('a length bound is restated in mm: Backlash must be greater than 0 mm', () => {
  const e = thrown({ path: 'pair.backlash', value: -1e-4, unit: 'm', allowed: 'greater than 0 m', lower: 0, lower_inclusive: false,
    message: 'pair.backlash must be greater than 0 m (got -0.0001)' });
  assert.deepEqual(describe(e), { path: 'pair.backlash', text: 'Backlash must be greater than 0 mm', detail: e.detail });
});

test('the message text is never read: only the detail counts', () => {
  const e = thrown({ path: 'pair.backlash', unit: 'm', lower: 0.0002, lower_inclusive: true, message: 'nonsense 7 m', allowed: 'also nonsense' });
  assert.equal(describe(e).text, 'Backlash must be at least 0.2 mm');
});

test('a time bound in ms; a stage field named after its stage', () => {
  const period = thrown({ path: 'excitation.period', unit: 's', allowed: 'greater than 0 s', lower: 0 });
  assert.equal(describe(period).text, 'Base period must be greater than 0 ms');
  const stage = thrown({ path: 'stages[2].backlash', unit: 'm', allowed: 'greater than 0 m', lower: 0 });
  assert.equal(describe(stage, { labelOf: (p) => (p.startsWith('stages[2]') ? 'Stage 3rd: backlash' : null) }).text,
    'Stage 3rd: backlash must be greater than 0 mm');
});

test('a range in a dimensionless or SI-shown unit keeps the core\'s own words', () => {
  const r = thrown({ path: 'pair.restitution', unit: '', allowed: 'between 0 and 1', lower: 0, lower_inclusive: true, upper: 1, upper_inclusive: true });
  assert.equal(describe(r).text, 'Restitution must be between 0 and 1');
  const budget = thrown({ path: 'budget', unit: '', allowed: 'at least 26 for the Kriging loop with 10 variables', lower: 26, lower_inclusive: true, integer: true });
  assert.equal(describe(budget).text, 'True evaluations must be at least 26 for the Kriging loop with 10 variables');
  const steps = thrown({ path: 'steps', unit: '', allowed: 'a whole number from 1 to 10000', lower: 1, lower_inclusive: true, upper: 10000, upper_inclusive: true, integer: true });
  assert.equal(describe(steps).text, 'Values must be a whole number from 1 to 10000');
  const mass = thrown({ path: 'pair.mass', unit: 'kg', allowed: 'greater than 0 kg', lower: 0 });
  assert.equal(describe(mass).text, 'Idler mass must be greater than 0 kg');
});

test('a bound converted from the data: both ends, inclusive or not, whole numbers', () => {
  const refOf = (p) => p;
  assert.equal(ruleWords(detail({ unit: 'm', lower: 1e-5, lower_inclusive: true, upper: 4e-4, upper_inclusive: true }), refOf), 'between 0.01 and 0.4 mm');
  assert.equal(ruleWords(detail({ unit: 'm', lower: 0, upper: 1e-3, upper_inclusive: true }), refOf), 'greater than 0 mm and at most 1 mm');
  assert.equal(ruleWords(detail({ unit: 's', upper: 2, upper_inclusive: false }), refOf), 'less than 2000 ms');
  assert.equal(ruleWords(detail({ unit: 'm/s', lower: 0.001, lower_inclusive: true }), refOf), 'at least 1 mm/s');
  assert.equal(ruleWords(detail({ unit: '', lower: 1, lower_inclusive: true, integer: true, allowed: 'a whole number of at least 1' }), refOf), 'a whole number of at least 1');
});

test('a bound that is another field: Upper bound must be greater than the lower bound', () => {
  const e = thrown({ path: 'variables[0].upper', unit: 'kg', value: 0.05, lower: 0.1, lower_inclusive: false, relative_to: 'variables[0].lower',
    allowed: 'greater than variables[0].lower (0.1 kg)' });
  assert.equal(describe(e).text, 'Upper bound must be greater than the lower bound');
  const lower = thrown({ path: 'variables[1].lower', unit: 'm', lower: 0, lower_inclusive: false, allowed: 'greater than 0 m' });
  assert.equal(describe(lower).text, 'Lower bound must be greater than 0 mm');
});

test('a label given by the panel wins over the table', () => {
  const e = thrown({ path: 'pair.backlash', unit: 'm', lower: 0, allowed: 'greater than 0 m' });
  assert.equal(describe(e, { labelOf: (p) => (p === 'pair.backlash' ? 'Backlash j (from or to)' : null) }).text, 'Backlash j (from or to) must be greater than 0 mm');
});

test('other kinds: not finite, missing, conflict; no field; the whole document', () => {
  assert.equal(describe(thrown({ kind: 'not_finite', path: 'pair.drag_force', unit: 'N' })).text, 'Drag force must be a finite number');
  assert.equal(describe(thrown({ kind: 'missing', path: 'pair.driver_radius', other: ' with pair.inertia' })).text, 'Driver radius is required with pair.inertia');
  assert.equal(describe(thrown({ kind: 'conflict', path: 'pair.inertia', other: 'pair.mass' })).text, 'Give either Idler mass or pair.inertia, not both');
  const cancelled = thrown({ kind: 'cancelled', message: 'the run was cancelled at t = 1.2 s' });
  assert.deepEqual(describe(cancelled), { path: null, text: 'the run was cancelled at t = 1.2 s', detail: cancelled.detail });
  const parse = thrown({ kind: 'parse', path: '.', message: '.: expected value at line 1 column 1' });
  assert.equal(describe(parse).path, null);
  assert.equal(describe(parse).text, '.: expected value at line 1 column 1');
});

test('a thrown value without detail is shown by its message as it is', () => {
  const e = new Error('pair.backlash must be greater than 0 m (got -0.0001)');
  assert.deepEqual(describe(e), { path: null, text: 'pair.backlash must be greater than 0 m (got -0.0001)', detail: null });
  assert.equal(describe('a string').text, 'a string');
  assert.equal(errorDetail({ detail: 'not an object' }), null);
  assert.equal(errorDetail(null), null);
});

test('fields a serializer left out (undefined, not null) are no bounds', () => {
  const e = new Error('pair.backlash must be greater than 0 m (got -0.0001)');
  e.detail = { kind: 'out_of_range', message: e.message, path: 'pair.backlash', value: -1e-4, unit: 'm', allowed: 'greater than 0 m', lower: 0, lower_inclusive: false };
  assert.equal(describe(e).text, 'Backlash must be greater than 0 mm');
  const r = new Error('pair.restitution must be between 0 and 1 (got 2)');
  r.detail = { kind: 'out_of_range', message: r.message, path: 'pair.restitution', value: 2, unit: '', allowed: 'between 0 and 1', lower: 0, lower_inclusive: true, upper: 1, upper_inclusive: true };
  assert.equal(describe(r).text, 'Restitution must be between 0 and 1');
  const m = new Error('…');
  m.detail = { kind: 'missing', message: '…', path: 'pair.mass' };
  assert.equal(describe(m).text, 'Idler mass is required');
});
