// Unit tests of www/lib/units.js: the one unit table (SI unit → display unit and factor; field
// path → label) and the display ↔ SI conversions the forms use.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { field, displayOf, sweepParameters, toSI, fromSI, FIELDS } from '../../www/lib/units.js';

test('lengths show in mm, times in ms, speeds in mm/s; everything else as it is', () => {
  assert.deepEqual(displayOf('m'), { unit: 'mm', factor: 1e3 });
  assert.deepEqual(displayOf('s'), { unit: 'ms', factor: 1e3 });
  assert.deepEqual(displayOf('m/s'), { unit: 'mm/s', factor: 1e3 });
  for (const si of ['kg', 'N', 'rad/s', 'rad', 'dB', '']) assert.deepEqual(displayOf(si), { unit: si, factor: 1 });
});

test('a concrete path finds its pattern; {n} is the index + 1', () => {
  const b = field('pair.backlash');
  assert.equal(b.label, 'Backlash');
  assert.equal(b.unit, 'mm');
  assert.equal(b.factor, 1e3);
  assert.equal(field('excitation.harmonics[2].amplitude').label, 'Harmonic 3 amplitude');
  assert.equal(field('excitation.harmonics[0].amplitude').unit, 'rad/s');
  assert.equal(field('stages[4].fixed_teeth').label, 'fixed-gear teeth');
  assert.equal(field('stages[1].backlash').unit, 'mm');
  assert.equal(field('variables[3].lower').ref, 'the lower bound');
  assert.equal(field('budget').label, 'True evaluations');
  assert.equal(field('pair.inertia'), null, 'a field the table does not name');
});

test('every entry has a label and a known SI unit; paths are unique', () => {
  const paths = new Set();
  for (const f of FIELDS) {
    assert.ok(f.label, f.path);
    assert.ok(!paths.has(f.path), `duplicate ${f.path}`);
    paths.add(f.path);
    assert.ok(['', 'm', 's', 'kg', 'N', 'rad', 'rad/s', 'dB', '1/(N·s)'].includes(f.si), `${f.path}: ${f.si}`);
  }
});

test('display ↔ SI keeps the forms\' arithmetic: 0.2 mm is the double 0.2 × 1e-3', () => {
  assert.equal(toSI(0.2, 1e3), 0.2 * 1e-3);
  assert.equal(toSI(80, 1e3), 80 * 1e-3);
  assert.equal(fromSI(0.0003, 1e3), 0.0003 / 1e-3);
  assert.equal(toSI(0.65, 1), 0.65);
  for (const v of [0.3, 14.15, 0.01, 1e-7, 123.456]) assert.ok(Math.abs(fromSI(toSI(v, 1e3), 1e3) - v) <= 1e-12 * v);
});

test('the sweepable parameters carry the paper\'s symbols and display units', () => {
  const list = sweepParameters(2);
  assert.deepEqual(list.map((p) => p.name), ['backlash', 'mass', 'drag_force', 'restitution', 'driver_radius', 'period',
    'harmonics[0].amplitude', 'harmonics[0].phase', 'harmonics[1].amplitude', 'harmonics[1].phase']);
  const by = Object.fromEntries(list.map((p) => [p.name, p]));
  assert.deepEqual([by.backlash.label, by.backlash.unit, by.backlash.scale, by.backlash.path], ['Backlash j', 'mm', 1e3, 'pair.backlash']);
  assert.deepEqual([by.period.label, by.period.unit, by.period.scale], ['Base period T', 'ms', 1e3]);
  assert.deepEqual([by.restitution.label, by.restitution.unit], ['Restitution r', '–']);
  assert.deepEqual([by['harmonics[1].amplitude'].label, by['harmonics[1].amplitude'].path], ['Harmonic 2 amplitude H', 'excitation.harmonics[1].amplitude']);
});
