// Unit tests of the Bifurcation tab's periodic-orbit logic (www/lib/orbits.js): the continuation
// documents from a start value, the merge of the two directions, the row chunks of a basins grid
// and the CSV exports.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { continuationDocuments, mergeContinuations, withValue, rowChunks, continuationCsv, basinsCsv, KIND_WORDS } from '../../www/lib/orbits.js';

const scenario = { pair: { backlash: 0.008, mass: 0.35 }, excitation: { period: 0.08, harmonics: [{ order: 1, amplitude: 2, phase: 0 }] } };
const sweep = { scenario, parameter: 'harmonics[0].amplitude', from: 1, to: 2.5, steps: 40, run: { transient_periods: 50, record_periods: 20 } };

test('a start at an end continues over the whole range once; inside, towards both ends', () => {
  const [one] = continuationDocuments(sweep, 1, 1);
  assert.deepEqual([one.from, one.to, one.period], [1, 2.5, 1]);
  assert.equal(continuationDocuments(sweep, 2, 2.5).length, 1);
  assert.deepEqual(continuationDocuments(sweep, 2, 2.5)[0].to, 1);
  const both = continuationDocuments(sweep, 1, 1.7, { z: 1e-3, z_dot: 0.02 });
  assert.deepEqual(both.map((d) => [d.from, d.to]), [[1.7, 2.5], [1.7, 1]]);
  for (const d of both) {
    assert.deepEqual(d.initial, { z: 1e-3, z_dot: 0.02 });
    assert.equal(d.scenario, scenario);
    assert.deepEqual(d.run, sweep.run);
  }
  assert.equal('initial' in continuationDocuments(sweep, 1, 1.7)[0], false, 'no guess: the shooting simulates');
});

test('merging the two directions keeps every branch and points each bifurcation at its own', () => {
  const r = (branches, bifurcations, termination) => ({ parameter: 'excitation.harmonics[0].amplitude', unit: 'rad/s', branches, bifurcations, termination, evaluations: 10, warnings: [] });
  const up = r([{ period: 1, points: [] }, { period: 2, points: [] }], [{ kind: 'period_doubling', value: 2.2, branch: 0 }], 'up');
  const down = r([{ period: 1, points: [] }], [{ kind: 'fold', value: 1.2, branch: 0 }], 'down');
  const m = mergeContinuations([up, down]);
  assert.equal(m.branches.length, 3);
  assert.deepEqual(m.bifurcations.map((b) => [b.kind, b.branch]), [['fold', 2], ['period_doubling', 0]], 'by value, branch indices of the merged list');
  assert.equal(m.branches[m.bifurcations[0].branch], down.branches[0]);
  assert.equal(m.evaluations, 20);
  assert.equal(m.termination, 'up; down');
});

test('row chunks cover every row exactly once, in order, about four per worker', () => {
  for (const [rows, workers] of [[1, 4], [7, 2], [41, 4], [100, 16], [3, 16]]) {
    const chunks = rowChunks(rows, workers);
    const seen = [];
    for (const [a, b] of chunks) {
      assert.ok(b > a, `${a}..${b}`);
      for (let r = a; r < b; r++) seen.push(r);
    }
    assert.deepEqual(seen, [...Array(rows).keys()], `${rows} rows on ${workers} workers`);
    assert.ok(chunks.length <= Math.max(1, 4 * workers) && (rows < 4 * workers || chunks.length >= 2 * workers));
  }
});

test('a parameter value goes into the scenario at its path, the original unchanged', () => {
  const s = withValue(scenario, 'excitation.harmonics[0].amplitude', 1.5);
  assert.equal(s.excitation.harmonics[0].amplitude, 1.5);
  assert.equal(scenario.excitation.harmonics[0].amplitude, 2);
  assert.equal(withValue(scenario, 'pair.backlash', 0.01).pair.backlash, 0.01);
});

test('the CSV exports carry display units in the header and one row per point or cell', () => {
  const point = (value, stable) => ({ value, z: 1e-3, z_dot: -0.02, impacts_per_period: 1, stable, sticks: false, multipliers: [[0.5, 0.2], [0.5, -0.2]], intensities: [0.056], x: [2e-4] });
  const result = { branches: [{ period: 1, points: [point(1.5, true), point(1.6, false)] }], bifurcations: [] };
  const { head, rows } = continuationCsv(result, { label: 'amplitude H of harmonic 1', unit: 'rad/s', scale: 1 });
  assert.deepEqual(head.slice(0, 6), ['branch', 'period n', 'point', 'amplitude H of harmonic 1 (rad/s)', 'z (mm)', 'z_dot (mm/s)']);
  assert.equal(rows.length, 2);
  assert.equal(rows[0][4], 1, 'z in mm');
  assert.equal(rows[1][7], false);
  assert.equal(rows[0][13], Math.hypot(0.5, 0.2), '|mu1|');
  const b = basinsCsv({ z: [0, 1e-3], z_dot: [-0.01, 0.01], cells: [0, 1, null, 2], attractors: [{ index: 0, period: 1, impacts_per_period: 1, sticks: true }, { index: 1, period: 2, impacts_per_period: 0.5, sticks: false }] });
  assert.deepEqual(b.head, ['z0 (mm)', 'z0_dot (mm/s)', 'attractor', 'period n', 'impacts per period', 'sticks']);
  assert.deepEqual(b.rows[1], [1, -10, 1, 2, 0.5, false]);
  assert.deepEqual(b.rows[2].slice(0, 3), [0, 10, null], 'a pending cell has no attractor');
  assert.deepEqual(b.rows[3].slice(2, 4), [2, ''], 'an index with no attractor: not periodic');
  assert.ok(Object.keys(KIND_WORDS).length === 5);
});
