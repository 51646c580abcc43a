// The typed batch results (`sweepPoints`, `mapCells`; docs/web.md, "Typed batch results"):
// their layout's invariants, and that decoded with the page's www/lib/batch.js they are, bit for
// bit, what the JSON path gives for the same runs: each sweep value's impacts and motion as
// `simulate` (plain objects through serde) reports them for the scenario at that value, each map
// cell's motion and Γ as `motionType` and `thresholdRatio` give them, and the same points
// whatever the split into chunks; `encodeSweepPoints` is the decoder's inverse; and the chart
// exports take the chunks as they are (their typed form), refusing a malformed column by its
// path. (That both forms draw the same SVG needs a document: tests/e2e/stalls.test.mjs.)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import path from 'node:path';
import { pkgDir } from './common.mjs';
import { decodeSweepPoints, decodeMapCells, encodeSweepPoints, buffersOf } from '../../www/lib/batch.js';

const require = createRequire(import.meta.url);
const r = require(path.join(pkgDir, 'rattlelab.js'));

// Backlash 0.01–0.4 mm over Table 1 (sticking, then impacting on both flanks) and the
// sweep-backlash preset's drag (more impacts), short runs.
const sweepDoc = {
  scenario: 'table1', parameter: 'backlash', from: 1e-5, to: 4e-4, steps: 7,
  start: 'cold', direction: 'forward', run: { transient_periods: 40, record_periods: 20 },
};
const sweep = JSON.stringify(sweepDoc);
const mapDoc = {
  scenario: 'table1',
  x: { parameter: 'pair.drag_force', from: 0.05, to: 1, steps: 3 },
  y: { parameter: 'excitation.harmonics[0].amplitude', from: 1, to: 10, steps: 2 },
  run: { transient_periods: 40, record_periods: 20 },
};
const map = JSON.stringify(mapDoc);

test('sweepPoints: columns with consistent offsets, codes and lengths', () => {
  const c = r.sweepPoints(sweep, 2, 4);
  assert.equal(c.start, 2);
  assert.equal(c.count, 4);
  assert.deepEqual([...c.index], [2, 3, 4, 5]);
  assert.equal(c.impact_offsets.length, c.count + 1);
  assert.equal(c.impact_offsets[0], 0);
  for (let k = 0; k < c.count; k++) assert.ok(c.impact_offsets[k + 1] >= c.impact_offsets[k]);
  const n = c.impact_offsets[c.count];
  assert.ok(n > 0, 'the impacting values record impacts');
  assert.equal(c.intensity.length, n);
  assert.equal(c.x.length, n);
  assert.equal(c.flank.length, n);
  assert.ok(c.flank.every((f) => f === 0 || f === 1));
  for (const key of ['class', 'impacts_per_period', 'period', 'sticks', 'lyapunov_per_period', 'max_abs_intensity']) {
    assert.equal(c.motion[key].length, c.count, `motion.${key}`);
  }
  assert.ok(c.motion.class.every((k) => k < c.motion.classes.length));
  // Clipped at the end of the sweep.
  assert.equal(r.sweepPoints(sweep, 5, 10).count, 2);
  // Every column has its own buffer: a worker transfers them all.
  const columns = Object.values(c).filter((v) => ArrayBuffer.isView(v)).length + Object.values(c.motion).filter((v) => ArrayBuffer.isView(v)).length;
  assert.equal(buffersOf(c).length, columns);
});

test('sweepPoints decoded equal simulate and motionType of the scenario at each value, bit for bit', () => {
  const view = r.validateSweep(sweep);
  const points = decodeSweepPoints(r.sweepPoints(sweep, 0, view.values.length));
  assert.equal(points.length, view.values.length);
  points.forEach((p, i) => {
    assert.equal(p.index, i);
    assert.ok(Object.is(p.value, view.values[i]));
    const scenario = { ...view.base, pair: { ...view.base.pair, backlash: view.values[i] } };
    const report = r.simulate(JSON.stringify(scenario));
    assert.deepStrictEqual(p.intensity, report.impacts.map((m) => m.intensity), `value ${i}: intensities`);
    assert.deepStrictEqual(p.x, report.impacts.map((m) => m.x), `value ${i}: displacements`);
    assert.deepStrictEqual(p.flank, report.impacts.map((m) => m.flank), `value ${i}: flanks`);
    assert.deepStrictEqual(p.motion, report.motion, `value ${i}: motion`);
    // Same keys in the same order as the JSON path (so JSON exports are byte-identical).
    assert.equal(JSON.stringify(p.motion), JSON.stringify(report.motion));
  });
});

test('sweepPoints decoded are the same for any split into chunks', () => {
  const whole = decodeSweepPoints(r.sweepPoints(sweep, 0, 7));
  const parts = [[0, 3], [3, 1], [4, 3]].flatMap(([s, n]) => decodeSweepPoints(r.sweepPoints(sweep, s, n)));
  assert.deepStrictEqual(parts, whole);
});

test('mapCells decoded equal motionType and thresholdRatio of each cell\'s scenario, bit for bit', () => {
  const view = r.validateMap(map);
  const c = r.mapCells(map, 1, 5);
  assert.equal(c.count, 5);
  assert.deepEqual([...c.index], [1, 2, 3, 4, 5]);
  const cells = decodeMapCells(c);
  const nx = view.x.values.length;
  for (const cell of cells) {
    const x = view.x.values[cell.index % nx];
    const y = view.y.values[Math.floor(cell.index / nx)];
    assert.ok(Object.is(cell.x, x) && Object.is(cell.y, y));
    const base = view.base;
    const harmonics = base.excitation.harmonics.map((h, k) => (k === 0 ? { ...h, amplitude: y } : h));
    const scenario = JSON.stringify({ ...base, pair: { ...base.pair, drag_force: x }, excitation: { ...base.excitation, harmonics } });
    assert.deepStrictEqual(cell.motion, r.motionType(scenario), `cell ${cell.index}: motion`);
    assert.ok(Object.is(cell.threshold_ratio, r.thresholdRatio(scenario)), `cell ${cell.index}: Γ`);
    assert.deepEqual(Object.keys(cell), ['index', 'x', 'y', 'motion', 'threshold_ratio']);
  }
});

test('encodeSweepPoints is the inverse of decodeSweepPoints', () => {
  const points = decodeSweepPoints(r.sweepPoints(sweep, 0, 7));
  const c = encodeSweepPoints(points);
  assert.equal(c.count, 7);
  assert.deepStrictEqual(decodeSweepPoints(c), points);
});

// Without a document the SVG exports throw "needs a document" after reading their data: a
// typed form they accept gets that far; a malformed one is refused first, by its path.
const noDocument = /needs a document/;
const axis = { parameter: 'pair.backlash', from: 1e-5, to: 4e-4 };
const bif = (branch) => () => r.bifurcationSvg({ ...axis, branches: [{ direction: 'forward', ...branch }] }, 'intensity', 'branch', 300, 200);
const pathOf = (f) => {
  try {
    f();
  } catch (e) {
    return e.detail?.path ?? e.message;
  }
  return null;
};

test('bifurcationSvg takes sweepPoints chunks as a branch\'s columns, and names a bad column', () => {
  const chunks = [r.sweepPoints(sweep, 0, 3), r.sweepPoints(sweep, 3, 4)];
  assert.throws(bif({ columns: chunks }), noDocument);
  assert.throws(bif({ columns: [] }), noDocument, 'no chunk: an empty branch');
  const bad = (edit) => {
    const c = r.sweepPoints(sweep, 0, 3);
    edit(c);
    return pathOf(bif({ columns: [chunks[0], c] }));
  };
  assert.equal(bad((c) => { c.value = Array.from(c.value); }), 'data.branches[0].columns[1].value');
  assert.equal(bad((c) => { c.impact_offsets = c.impact_offsets.subarray(1); }), 'data.branches[0].columns[1].impact_offsets');
  assert.equal(bad((c) => { c.impact_offsets[2] = c.intensity.length + 1; }), 'data.branches[0].columns[1].impact_offsets[1]');
  assert.equal(bad((c) => { c.x = c.x.subarray(1); }), 'data.branches[0].columns[1].x');
  assert.equal(bad((c) => { c.motion.class[0] = 200; }), 'data.branches[0].columns[1].motion.class[0]');
  assert.equal(bad((c) => { delete c.motion.classes; }), 'data.branches[0].columns[1].motion.classes');
  assert.equal(pathOf(bif({ columns: chunks, points: [] })), 'data.branches[0]', 'points and columns both');
  assert.equal(pathOf(bif({})), 'data.branches[0]', 'neither points nor columns');
  assert.equal(pathOf(bif({ columns: {} })), 'data.branches[0].columns');
});

test('regimeMapSvg takes mapCells chunks as columns, and names a bad column or cell', () => {
  const v = r.validateMap(map);
  const grid = { parameters: [v.x.parameter, v.y.parameter], x: v.x.values, y: v.y.values };
  const svg = (columns) => () => r.regimeMapSvg({ ...grid, columns }, 'impacts', 300, 200);
  const parts = [r.mapCells(map, 0, 2), r.mapCells(map, 2, 4)];
  assert.throws(svg(parts), noDocument);
  assert.throws(svg([parts[1]]), noDocument, 'cells pending');
  assert.equal(pathOf(svg([parts[0], parts[0]])), 'data.columns[1].index[0]', 'a cell given twice');
  const c = r.mapCells(map, 2, 4);
  c.index[3] = 6;
  assert.equal(pathOf(svg([c])), 'data.columns[0].index[3]', 'a cell outside the 3 × 2 grid');
  const d = r.mapCells(map, 2, 4);
  d.motion.period = d.motion.period.subarray(1);
  assert.equal(pathOf(svg([d])), 'data.columns[0].motion.period');
  assert.equal(pathOf(() => r.regimeMapSvg({ ...grid, columns: parts, cells: [] }, 'impacts', 300, 200)), 'data');
});
