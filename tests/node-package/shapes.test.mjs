// The declared result types match what the exports really return: every function that runs in
// Node is called on the shipped presets (shortened where a run would be long) and its result is
// walked against the return type TypeScript's checker reads from pkg/node/rattlelab.d.ts. Every
// field the object has must be declared (so a misspelt or undeclared field fails), every
// required declared field must be there, `null` only where the type allows it, numbers,
// strings, booleans, string and number literals, arrays, tuples and Float64Arrays as declared.
// The draw… functions, declared as page-only, must throw without a document.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import path from 'node:path';
import { examples, pkgDir } from './common.mjs';
import { decodeSweepPoints, decodeMapCells } from '../../www/lib/batch.js';

const require = createRequire(import.meta.url);
const ts = require(path.join(examples, 'node_modules', 'typescript'));
const r = require(path.join(pkgDir, 'rattlelab.js'));

const dtsPath = path.join(pkgDir, 'rattlelab.d.ts');
const program = ts.createProgram([dtsPath], {
  strict: true,
  noEmit: true,
  target: ts.ScriptTarget.ES2022,
  lib: ['lib.es2022.d.ts'],
  types: [],
});
const checker = program.getTypeChecker();
const source = program.getSourceFile(dtsPath);
const returnTypes = new Map();
/** Declared interfaces by name (the element types of decoded results). */
const interfaces = new Map();
for (const st of source.statements) {
  if (ts.isInterfaceDeclaration(st)) interfaces.set(st.name.text, checker.getTypeAtLocation(st.name));
  if (ts.isFunctionDeclaration(st) && st.name) {
    returnTypes.set(st.name.text, checker.getSignatureFromDeclaration(st).getReturnType());
  }
}

const F = ts.TypeFlags;
const name = (t) => checker.typeToString(t);

/** Checks `value` against type `t`; `where` is the path for messages. */
function conform(value, t, where) {
  if (t.flags & (F.Unknown | F.Any)) return;
  if (t.isUnion()) {
    const members = t.types;
    if (value === null) {
      assert.ok(members.some((m) => m.flags & F.Null), `${where} is null, declared ${name(t)}`);
      return;
    }
    const failures = [];
    for (const m of members.filter((m) => !(m.flags & (F.Null | F.Undefined)))) {
      try {
        conform(value, m, where);
        return;
      } catch (e) {
        failures.push(e.message);
      }
    }
    assert.fail(`${where} = ${JSON.stringify(value)?.slice(0, 80)} fits no member of ${name(t)}: ${failures.join('; ')}`);
  }
  assert.notEqual(value, null, `${where} is null, declared ${name(t)}`);
  assert.notEqual(value, undefined, `${where} is undefined, declared ${name(t)}`);
  if (t.flags & F.NumberLiteral) return assert.equal(value, t.value, `${where}`);
  if (t.flags & F.StringLiteral) return assert.equal(value, t.value, `${where}`);
  if (t.flags & F.BooleanLiteral) return assert.equal(value, name(t) === 'true', `${where}`);
  if (t.flags & F.Number) return assert.equal(typeof value, 'number', `${where} declared number`);
  if (t.flags & F.String) return assert.equal(typeof value, 'string', `${where} declared string`);
  if (t.flags & F.Boolean) return assert.equal(typeof value, 'boolean', `${where} declared boolean`);
  if (['Float64Array', 'Float32Array', 'Uint32Array', 'Uint8Array'].includes(t.symbol?.name)) {
    const kind = t.symbol.name;
    return assert.ok(value instanceof globalThis[kind], `${where} declared ${kind}, is ${value?.constructor?.name}`);
  }
  if (checker.isTupleType(t)) {
    const elements = checker.getTypeArguments(t);
    assert.ok(Array.isArray(value) && value.length === elements.length, `${where} declared ${name(t)}`);
    elements.forEach((e, k) => conform(value[k], e, `${where}[${k}]`));
    return;
  }
  if (checker.isArrayType(t)) {
    assert.ok(Array.isArray(value), `${where} declared ${name(t)}, is ${typeof value}`);
    const [element] = checker.getTypeArguments(t);
    const sample = value.length > 6 ? [...value.slice(0, 5), value.at(-1)] : value;
    sample.forEach((v, k) => conform(v, element, `${where}[${k}]`));
    return;
  }
  assert.equal(typeof value, 'object', `${where} declared ${name(t)}`);
  const props = checker.getPropertiesOfType(t);
  assert.ok(props.length > 0, `${where}: cannot check against ${name(t)}`);
  const declared = new Set(props.map((p) => p.name));
  const extra = Object.keys(value).filter((k) => !declared.has(k));
  assert.deepEqual(extra, [], `${where} has fields ${name(t)} does not declare: ${extra.join(', ')}`);
  for (const p of props) {
    const optional = (p.flags & ts.SymbolFlags.Optional) !== 0;
    if (!(p.name in value)) {
      assert.ok(optional, `${where}.${p.name} (declared in ${name(t)}) is missing`);
      continue;
    }
    conform(value[p.name], checker.getTypeOfSymbolAtLocation(p, source), `${where}.${p.name}`);
  }
}

function check(fn, args) {
  const t = returnTypes.get(fn);
  assert.ok(t, `${fn} is not declared`);
  const value = r[fn](...args);
  conform(value, t, `${fn}()`);
  return value;
}

// Inputs: the presets, shortened so the whole file runs in a few seconds.
const table1 = r.preset('table1');
const table2 = r.gearboxPreset('table2-gearbox');
const sweepDoc = { ...JSON.parse(r.sweepPreset('sweep-backlash')), steps: 3, run: { transient_periods: 40, record_periods: 20 } };
const sweep = JSON.stringify(sweepDoc);
const sweepBoth = JSON.stringify({ ...sweepDoc, start: 'continuation', direction: 'both' });
const map = JSON.stringify({
  scenario: 'table1',
  x: { parameter: 'pair.drag_force', from: 0.05, to: 1, steps: 2 },
  y: { parameter: 'excitation.harmonics[0].amplitude', from: 1, to: 10, steps: 2 },
  run: { transient_periods: 40, record_periods: 20 },
});
const optDoc = JSON.parse(r.optimizePreset('optimize-table2'));
const opt = JSON.stringify({
  ...optDoc,
  variables: optDoc.variables.filter((v) => ['stages[0].mass', 'stages[0].backlash'].includes(v.parameter)),
  // The preset's constraint and reference designs name the other variables too.
  constraints: [],
  reference: [{ name: 'paper optimum', values: [{ parameter: 'stages[0].mass', value: 0.2 }, { parameter: 'stages[0].backlash', value: 1e-4 }] }],
  budget: 12,
  run: { transient_periods: 20, record_periods: 10 },
});
const go = () => true;

test('results of the single-pair exports match their declared types', () => {
  check('validateScenario', [table1]);
  check('simulate', [table1]);
  check('simulateWithProgress', [table1, go]);
  check('simulateSeries', [table1, 2, 50]);
  check('simulateSeriesWithProgress', [table1, 2, 50, go]);
  check('preset', ['table1']);
  check('presetNames', []);
});

test('results of the analysis exports match their declared types', () => {
  check('spectrum', [table1, 'displacement', null, 64, 4]);
  check('spectrum', [table1, 'velocity', 10, 64, 4]);
  check('spectrum', [table1, 'displacement', null, 64, 4, 'flat_top']);
  check('maps', [table1, 8]);
  check('motionType', [table1]);
  check('analyseScenario', [table1, 2, 50, 8, 64, go]);
  check('thresholdRatio', [table1]);
  check('sweepPresetNames', []);
  check('sweepPreset', ['sweep-mass']);
  check('validateSweep', [sweep]);
  check('sweepPoints', [sweep, 0, 3]);
  let calls = 0;
  check('sweepContinuation', [sweepBoth, (done, total, point, direction) => {
    calls += 1;
    assert.equal(typeof done, 'number');
    assert.equal(total, 6);
    conform(point, interfaces.get('SweepPoint'), 'onProgress point');
    assert.ok(direction === 'forward' || direction === 'backward');
  }]);
  assert.equal(calls, 6);
  check('validateMap', [map]);
  check('mapCells', [map, 0, 4]);
  // Decoded (www/lib/batch.js), the columns are the declared points and cells.
  decodeSweepPoints(r.sweepPoints(sweep, 0, 3)).forEach((p, k) => conform(p, interfaces.get('SweepPoint'), `decoded point ${k}`));
  decodeMapCells(r.mapCells(map, 0, 4)).forEach((c, k) => conform(c, interfaces.get('MapCell'), `decoded cell ${k}`));
});

test('results of the gearbox exports match their declared types', () => {
  check('gearboxPresetNames', []);
  check('gearboxPreset', ['table2-gearbox']);
  check('validateGearbox', [table2]);
  check('gearbox', [table2]);
  check('gearboxWithProgress', [table2, go]);
  check('gearboxIdlerScenario', [table2, 1, 2]);
  const fitted = check('fitGearboxNoise', [r.gearbox(table2), [75.49, 74.55, 77.41, 74.94, 75.91]]);
  assert.equal(fitted.noise_fit.residuals_db.length, 5);
});

test('results of the optimisation exports match their declared types', () => {
  // Every paper-figure preset: its state must be the PanelState variant its panel names.
  const figures = check('figurePresets', []);
  const stateKey = { single: 'scenario', bifurcation: 'sweep', map: 'map', gearbox: 'gearbox', optimisation: 'optimization' };
  for (const f of figures) assert.ok(stateKey[f.panel] in f.state, `${f.id}: a ${f.panel} state holds "${stateKey[f.panel]}"`);
  check('figurePreset', ['fig14']);
  assert.throws(() => r.figurePreset('fig99'), /fig14/, 'an unknown id names the valid ones');
  check('optimizePresetNames', []);
  check('optimizePreset', ['optimize-table2']);
  const v = check('validateOptimization', [opt]);
  check('initialDesign', [opt]);
  const sbo = check('optimizeAlgorithm', [opt, v.algorithms.indexOf('sbo'), go]);
  assert.ok(Array.isArray(sbo.sbo_steps) && Array.isArray(sbo.sbo_initial), 'the surrogate run reports its steps');
  const de = check('optimizeAlgorithm', [opt, v.algorithms.indexOf('de'), go]);
  assert.ok(!('sbo_steps' in de));
  assert.equal(de.status, 'done');
  // Statistics over two seeds: with n = 2, type-7 quantiles put the median halfway between the
  // two final bests and the quartiles a quarter of the way in from each.
  const de2 = r.optimizeAlgorithm(JSON.stringify({ ...JSON.parse(opt), seed: 2 }), v.algorithms.indexOf('de'), go);
  const st = check('optimizationStatistics', [{ budget: 12, algorithms: ['de'], runs: [{ ...de, seed: 1 }, { ...de2, seed: 2 }] }]);
  const [lo, hi] = [de.best.worst_db, de2.best.worst_db].sort((x, y) => x - y);
  const fin = st.algorithms[0].final;
  assert.ok(Math.abs(fin.median - (lo + hi) / 2) < 1e-12 && Math.abs(fin.q1 - (lo + (hi - lo) / 4)) < 1e-12, JSON.stringify(fin));
  assert.deepEqual(st.seeds, [1, 2]);
  assert.equal(st.evaluations.at(-1), 12);
  // Designs whose idler runs spend their event budget: most fail, are listed, and the run goes on;
  // when every design fails the run comes back failed, with the error.
  const failingDoc = (/** @type {number} */ lo, /** @type {number} */ hi, /** @type {number} */ events) => JSON.stringify({
    gearbox: 'table2-gearbox',
    variables: [{ parameter: 'stages[3].backlash', lower: 1e-8, upper: 2e-8 }, { parameter: 'stages[3].restitution', lower: lo, upper: hi }],
    algorithms: ['ga'], budget: 10, run: { transient_periods: 30, record_periods: 10, max_events: events },
  });
  const some = check('optimizeAlgorithm', [failingDoc(0.97, 0.99, 3000), 0, go]);
  assert.equal(some.status, 'done');
  assert.ok(some.failed_evaluations > 0 && some.failures.length === some.failed_evaluations);
  assert.equal(some.failures[0].error.path, 'run.max_events');
  const failed = check('optimizeAlgorithm', [failingDoc(0.99, 0.995, 2000), 0, go]);
  assert.equal(failed.status, 'failed');
  assert.equal(failed.error.path, 'run.max_events');
});

test('results of the sensitivity exports match their declared types', () => {
  const doc = JSON.stringify({ ...JSON.parse(opt), sensitivity: { points: 8, samples: 64, bootstrap: 10, tolerance_samples: 100, confirm: 2 } });
  const v = check('validateSensitivity', [doc]);
  let last = 0;
  const s = check('sensitivity', [doc, (done, total) => { assert.equal(total, v.progress_steps); last = done; return true; }]);
  assert.equal(last, v.progress_steps, 'progress ends at progress_steps');
  assert.equal(s.first_order.length, 2);
  assert.equal(s.tolerances.designs[1].confirm.length, 2);
  assert.throws(() => r.sensitivity(doc, () => false), /sensitivity analysis was cancelled/);
});

test('results of the continuation exports match their declared types', () => {
  // The bouncing ball (backlash too large for flank 1) from its closed-form period-1 orbit at
  // Γ = 1.1, through its period doubling.
  const [rd, m, f, per, e] = [0.01415, 0.35, 0.7, 0.08, 0.65];
  const w = (2 * Math.PI) / per;
  const g = f / m;
  const h = (1.1 * g) / (rd * w);
  const psi = Math.PI - Math.asin((Math.PI * (1 - e)) / ((1 + e) * 1.1));
  const tau = per - psi / w;
  const x = -(rd * h / w) * Math.cos(psi) + 0.5 * g * per * tau - 0.5 * g * tau * tau;
  const doc = JSON.stringify({
    scenario: { pair: { driver_radius: rd, mass: m, backlash: 0.008, restitution: e, drag_force: f }, excitation: { period: per, harmonics: [{ order: 1, amplitude: h, phase: 0 }] } },
    parameter: 'harmonics[0].amplitude', from: h, to: 1.3 * h, initial: { z: x + rd * h / w, z_dot: 0.5 * g * per - g * tau },
  });
  const v = check('validateContinuation', [doc]);
  assert.equal(v.period, 1);
  const res = check('continueOrbits', [doc, () => true]);
  assert.ok(res.bifurcations.some((b) => b.kind === 'period_doubling'));
});

test('results of the basins exports match their declared types', () => {
  const doc = JSON.stringify({ scenario: 'table1', z: { steps: 3 }, z_dot: { steps: 2 }, transient: 20, max_period: 2 });
  const v = check('validateBasins', [doc]);
  assert.equal(v.rows, 2);
  const a = check('basinsRows', [doc, 0, 1, go]);
  const b = check('basinsRows', [doc, 1, 2, go]);
  const whole = check('mergeBasins', [doc, [b, a]]);
  assert.equal(whole.complete, true);
  const part = check('mergeBasins', [doc, [a]]);
  assert.equal(part.pending_cells, 3);
});

test('the result of harmonicsFromTrace matches its declared type', () => {
  // 2.5 sin(2π·3 t / T + 0.7) about 100 rad/s, T = 50 ms, 2000 samples over 2.3 periods.
  const t = Array.from({ length: 2000 }, (_, i) => (i * 0.115) / 2000);
  const csv = `t_s,omega_rad_per_s\n${t.map((x) => `${x},${100 + 2.5 * Math.sin((2 * Math.PI * 3 * x) / 0.05 + 0.7)}`).join('\n')}`;
  const res = check('harmonicsFromTrace', [csv, { period: 0.05, maxOrder: 8 }]);
  assert.equal(res.periods_used, 2);
  assert.deepEqual(res.harmonics.map((h) => h.order), [3]);
  assert.ok(Math.abs(res.harmonics[0].amplitude - 2.5) < 1e-6 && Math.abs(res.harmonics[0].phase - 0.7) < 1e-6);
  assert.equal(res.t.length, 2000);
  assert.equal(res.reconstruction.length, 2000);
});

test('the results of renderAudio and audioWav match their declared types', () => {
  const doc = JSON.stringify({ scenario: 'table1', seconds: 0.1, format: 'float32' });
  const res = check('renderAudio', [doc]);
  assert.equal(res.samples.length, 4800, '0.1 s at 48 kHz');
  assert.equal(res.sample_rate, 48000);
  const wav = check('audioWav', [doc]);
  assert.equal(wav.length, 58 + 4 * 4800, 'float32 header and data');
});

test('the page-only draw… functions throw without a document', () => {
  const series = r.simulateSeries(table1, 1, 20);
  const maps = r.maps(table1, 8);
  const spectrum = r.spectrum(table1, 'displacement', null, 64, 4);
  const points = decodeSweepPoints(r.sweepPoints(sweep, 0, 3));
  const cells = decodeMapCells(r.mapCells(map, 0, 4));
  const box = r.gearbox(table2);
  const canvas = { width: 300, height: 200, getContext: () => null };
  const calls = {
    drawTimeResponse: [series],
    drawGearboxTotals: [box],
    drawPhaseMap: [maps, 'gap'],
    drawPoincareMap: [maps],
    drawSpectrum: [spectrum, null],
    drawBifurcation: [{ parameter: 'pair.backlash', branches: [{ direction: 'forward', points }] }, 'intensity', 'branch'],
    drawRegimeMap: [{ parameters: ['pair.drag_force', 'excitation.harmonics[0].amplitude'], x: [0.05, 1], y: [1, 10], cells }, 'impacts'],
    drawOptimizationConvergence: [{ initial_db: 77, runs: [] }],
    drawOptimizationStatistics: [{ initial_db: 77, evaluations: [10], algorithms: [] }],
    drawKrigingFit: [{ steps: [] }],
    drawDesignTotals: [{ initial: [77, 76], best: [75, 74], label: 'best: DE' }],
    drawMultipliers: [{ parameter: 'pair.backlash', branches: [], bifurcations: [] }],
    drawBasins: [{ z: [0], z_dot: [0], cells: [null], attractors: [] }],
    drawSensitivity: [{ variables: ['stages[0].mass'], first_order: [{ value: 0.5, low: 0.4, high: 0.6 }], total: [{ value: 0.6, low: 0.5, high: 0.7 }] }],
    drawTrace: [{ t: [0, 1], omega: [1, 2], reconstruction: [1, 2] }],
    drawRunup: [{ points: [{ rpm: 1000, speeds: [] }] }, 'power'],
    drawCampbell: [{ rpm: [1000], frequency_hz: [0, 10], amplitude: [[0, 1]] }, 'db'],
  };
  const drawn = [...returnTypes.keys()].filter((f) => f.startsWith('draw'));
  assert.deepEqual(drawn.sort(), Object.keys(calls).sort(), 'a draw… function without a case here');
  for (const [fn, args] of Object.entries(calls)) {
    assert.throws(() => r[fn](canvas, ...args), /needs a document/, fn);
  }
});
