// The wasm edge (issue 11, "The wasm edge"): every export of the package, called from JavaScript
// with wrong types, `undefined`, `null`, NaN, ±∞, fractions, negative and too-large counts,
// strings for numbers, BigInts, symbols, functions, arrays of ten million numbers and a 50 MB
// string, throws an Error whose message names the argument (its name as the declarations spell
// it) and never traps: no `RuntimeError: unreachable`, and the instance still simulates after
// all of it. A table lists every export with its arguments; an export missing from it fails.
// The draw… exports need a document: in Node each throws the error saying so, first (their
// arguments are checked in the browser, wasm-tests/browser.rs).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import path from 'node:path';
import { pkgDir } from './common.mjs';

const require = createRequire(import.meta.url);
const r = require(path.join(pkgDir, 'rattlelab.js'));

// ------------------------------------------------------------------ valid arguments

const short = (doc, run) => JSON.stringify({ ...JSON.parse(doc), run });
const table1 = short(r.preset('table1'), { transient_periods: 5, record_periods: 4 });
const sweep = JSON.stringify({ ...JSON.parse(r.sweepPreset('sweep-backlash')), steps: 3, run: { transient_periods: 5, record_periods: 4 } });
const map = JSON.stringify({
  scenario: 'table1',
  x: { parameter: 'pair.drag_force', from: 0.05, to: 1, steps: 2 },
  y: { parameter: 'excitation.harmonics[0].amplitude', from: 1, to: 10, steps: 2 },
  run: { transient_periods: 5, record_periods: 4 },
});
const gearbox = r.gearboxPreset('table2-gearbox');
const opt = r.optimizePreset('optimize-table2');
const series = r.simulateSeries(table1, 1, 20);
const maps = r.maps(table1, 8);
const spectrum = r.spectrum(table1, 'displacement', null, 64, 4);
const bifurcation = { parameter: 'pair.backlash', branches: [{ direction: 'forward', points: [] }] };
const regime = { parameters: ['pair.drag_force', 'excitation.harmonics[0].amplitude'], x: [0.05, 1], y: [1, 10], cells: [null, null, null, null] };
const totals = { speeds: [], worst_db: 70, worst_speed: 1, simulations: 0 };
const evaluated = r.gearbox(short(gearbox, { transient_periods: 5, record_periods: 4 }));
const canvas = { width: 300, height: 200, getContext: () => null };
const go = () => true;
const sens = JSON.stringify({
  ...JSON.parse(opt),
  variables: JSON.parse(opt).variables.slice(0, 2),
  run: { transient_periods: 5, record_periods: 4 },
  sensitivity: { points: 5, samples: 64, bootstrap: 0, tolerance_samples: 100, confirm: 0 },
});
const basinsDoc = JSON.stringify({ scenario: 'table1', z: { steps: 2 }, z_dot: { steps: 2 }, transient: 5, max_period: 2 });
const basinsChunk = r.basinsRows(basinsDoc, 0, 1, go);
const contDoc = JSON.stringify({ scenario: 'table1', parameter: 'pair.backlash', from: 1e-4, to: 2e-4 });
const continued = { parameter: 'pair.backlash', branches: [], bifurcations: [] };
const runupChart = { points: [{ rpm: 1000, speeds: [{ speed: 1, idlers: [{ stage: 2, metrics: { dissipated_power_w: 0.01 } }] }] }] };
const campbellChart = { rpm: [1000, 2000], frequency_hz: [0, 10, 20], amplitude: [[0, 1, 0], [0, 0, 1]], unit: 'm', orders: [2] };
const basinsChart = { z: [0, 1e-4], z_dot: [0], cells: [null, null], attractors: [] };
const traceCsv = 't_s,omega_rad_per_s\n' + Array.from({ length: 100 }, (_, i) => `${i * 1e-3},${100 + Math.sin(i / 5)}`).join('\n');
const traceResult = r.harmonicsFromTrace(traceCsv, { period: 0.05 });
const runupDoc = JSON.stringify({ gearbox: 'table2-gearbox', engine: { cylinders: 4, orders: [{ order: 2, amplitude: 6 }] }, rpm: { from: 1500, to: 2000, steps: 2 }, run: { transient_periods: 5, record_periods: 4 }, campbell: { bins: 8 } });
const runupChunk = r.runupPoints(runupDoc, 0, 2, go);
const audioDoc = JSON.stringify({ scenario: 'table1', seconds: 0.05 });
const sensChart = { variables: ['stages[0].mass'], first_order: [{ value: 0.5, low: 0.4, high: 0.6 }], total: [{ value: 0.6, low: 0.5, high: 0.7 }] };

// Argument kinds: what a valid value is decides which bad values apply.
const text = (v) => ({ kind: 'text', v });
const name = (v) => ({ kind: 'name', v });
const whole = (v) => ({ kind: 'whole', v });
const optWhole = (v) => ({ kind: 'optWhole', v });
const optName = (v) => ({ kind: 'optName', v });
const optNumber = (v) => ({ kind: 'optNumber', v });
const fn = { kind: 'fn', v: go };
const cv = { kind: 'canvas', v: canvas };
const data = (v) => ({ kind: 'data', v });
const numbers = (v) => ({ kind: 'numbers', v });
const list = (v) => ({ kind: 'list', v });
// The trailing chart options `opts` of the draw… / …Svg exports (undefined, null or an object).
const opts = { kind: 'opts', v: undefined };

/** Every export: argument names (as rattlelab.d.ts spells them) → a valid value of each. */
const exportsTable = {
  validateScenario: { json: text(table1) },
  simulate: { json: text(table1) },
  simulateWithProgress: { json: text(table1), onProgress: fn },
  simulateSeries: { json: text(table1), periods: whole(1), samplesPerPeriod: whole(20) },
  simulateSeriesWithProgress: { json: text(table1), periods: whole(1), samplesPerPeriod: whole(20), onProgress: fn },
  preset: { name: name('table1') },
  presetNames: {},
  version: {},
  workLimits: {},
  estimateWork: { json: text(table1) },
  drawTimeResponse: { canvas: cv, series: data(series), pixelRatio: optNumber(1), opts },
  timeResponseSvg: { series: data(series), width: whole(300), height: whole(200), opts },
  spectrum: { json: text(table1), signal: name('displacement'), periods: optWhole(null), samplesPerPeriod: whole(64), peaks: whole(4), window: optName('hann') },
  maps: { json: text(table1), samplesPerPeriod: whole(8) },
  motionType: { json: text(table1) },
  analyseScenario: {
    json: text(table1), periods: whole(1), samplesPerPeriod: whole(20), mapSamplesPerPeriod: whole(8),
    spectrumSamplesPerPeriod: whole(64), onProgress: fn, spectrumWindow: optName(null),
  },
  validateSweep: { json: text(sweep) },
  sweepPresetNames: {},
  sweepPreset: { name: name('sweep-mass') },
  sweepPoints: { json: text(sweep), start: whole(0), count: whole(1) },
  sweepContinuation: { json: text(sweep), onProgress: fn },
  validateMap: { json: text(map) },
  mapCells: { json: text(map), start: whole(0), count: whole(1) },
  thresholdRatio: { json: text(table1) },
  drawPhaseMap: { canvas: cv, maps: data(maps), coords: name('gap'), pixelRatio: optNumber(1), opts },
  phaseMapSvg: { maps: data(maps), coords: name('gap'), width: whole(300), height: whole(200), opts },
  drawPoincareMap: { canvas: cv, maps: data(maps), pixelRatio: optNumber(1), opts },
  poincareMapSvg: { maps: data(maps), width: whole(300), height: whole(200), opts },
  drawSpectrum: { canvas: cv, spectrum: data(spectrum), maxHz: optNumber(null), pixelRatio: optNumber(1), opts },
  spectrumSvg: { spectrum: data(spectrum), maxHz: optNumber(null), width: whole(300), height: whole(200), opts },
  drawBifurcation: { canvas: cv, data: data(bifurcation), quantity: name('intensity'), colouring: name('branch'), pixelRatio: optNumber(1), opts },
  bifurcationSvg: { data: data(bifurcation), quantity: name('intensity'), colouring: name('branch'), width: whole(300), height: whole(200), opts },
  drawRegimeMap: { canvas: cv, data: data(regime), metric: name('impacts'), pixelRatio: optNumber(1), opts },
  regimeMapSvg: { data: data(regime), metric: name('impacts'), width: whole(300), height: whole(200), opts },
  figurePresets: {},
  figurePreset: { id: name('fig14') },
  validateGearbox: { json: text(gearbox) },
  gearbox: { json: text(gearbox) },
  gearboxWithProgress: { json: text(gearbox), onProgress: fn },
  gearboxPresetNames: {},
  gearboxPreset: { name: name('table2-gearbox') },
  gearboxIdlerScenario: { json: text(gearbox), stage: whole(1), speed: whole(2) },
  drawGearboxTotals: { canvas: cv, result: data(totals), pixelRatio: optNumber(1), opts },
  gearboxTotalsSvg: { result: data(totals), width: whole(300), height: whole(200), opts },
  fitGearboxNoise: { result: data(evaluated), targets: numbers([75.49, 74.55, 77.41, 74.94, 75.91]) },
  optimizePresetNames: {},
  optimizePreset: { name: name('optimize-table2') },
  validateOptimization: { json: text(opt) },
  initialDesign: { json: text(opt) },
  optimizeAlgorithm: { json: text(opt), algorithmIndex: whole(0), onProgress: fn },
  drawOptimizationConvergence: { canvas: cv, data: data({ initial_db: 77, runs: [] }), pixelRatio: optNumber(1), opts },
  optimizationConvergenceSvg: { data: data({ initial_db: 77, runs: [] }), width: whole(300), height: whole(200), opts },
  optimizationStatistics: { data: data({ budget: 10, runs: [] }) },
  drawOptimizationStatistics: { canvas: cv, data: data({ evaluations: [10], algorithms: [] }), pixelRatio: optNumber(1), opts },
  optimizationStatisticsSvg: { data: data({ evaluations: [10], algorithms: [] }), width: whole(300), height: whole(200), opts },
  drawKrigingFit: { canvas: cv, data: data({ steps: [] }), pixelRatio: optNumber(1), opts },
  krigingFitSvg: { data: data({ steps: [] }), width: whole(300), height: whole(200), opts },
  drawDesignTotals: { canvas: cv, data: data({ initial: [77, 76], best: [75, 74], label: 'best' }), pixelRatio: optNumber(1), opts },
  designTotalsSvg: { data: data({ initial: [77, 76], best: [75, 74], label: 'best' }), width: whole(300), height: whole(200), opts },
  validateSensitivity: { json: text(opt) },
  sensitivity: { json: text(sens), onProgress: fn },
  drawSensitivity: { canvas: cv, data: data(sensChart), pixelRatio: optNumber(1), opts },
  sensitivitySvg: { data: data(sensChart), width: whole(300), height: whole(200), opts },
  continuationPresetNames: {},
  continuationPreset: { name: name('continue-bouncing-ball') },
  basinsPresetNames: {},
  basinsPreset: { name: name('basins-bouncing-ball') },
  validateContinuation: { json: text(contDoc) },
  continueOrbits: { json: text(contDoc), onProgress: fn },
  validateBasins: { json: text(basinsDoc) },
  basinsRows: { json: text(basinsDoc), fromRow: whole(0), toRow: whole(1), onProgress: fn },
  mergeBasins: { json: text(basinsDoc), chunks: list([basinsChunk]) },
  drawMultipliers: { canvas: cv, data: data(continued), pixelRatio: optNumber(1), opts },
  multipliersSvg: { data: data(continued), width: whole(300), height: whole(200), opts },
  drawBasins: { canvas: cv, data: data(basinsChart), pixelRatio: optNumber(1), opts },
  basinsSvg: { data: data(basinsChart), width: whole(300), height: whole(200), opts },
  runupPresetNames: {},
  runupPreset: { name: name('runup-table2') },
  validateRunup: { json: text(runupDoc) },
  runupPoints: { json: text(runupDoc), from: whole(0), to: whole(2), onProgress: fn },
  mergeRunup: { json: text(runupDoc), chunks: list([runupChunk]) },
  harmonicsFromTrace: { csvText: text(traceCsv), options: data({ period: 0.05 }) },
  renderAudio: { json: text(audioDoc) },
  audioWav: { json: text(audioDoc) },
  drawTrace: { canvas: cv, trace: data(traceResult), pixelRatio: optNumber(1), opts },
  traceSvg: { trace: data(traceResult), width: whole(300), height: whole(200), opts },
  drawRunup: { canvas: cv, data: data(runupChart), metric: name('power'), pixelRatio: optNumber(1), opts },
  runupSvg: { data: data(runupChart), metric: name('power'), width: whole(300), height: whole(200), opts },
  drawCampbell: { canvas: cv, data: data(campbellChart), scale: name('db'), pixelRatio: optNumber(1), opts },
  campbellSvg: { data: data(campbellChart), scale: name('db'), width: whole(300), height: whole(200), opts },
};

// ------------------------------------------------------------------ bad values

const hugeArray = new Array(10_000_000).fill(0);
const hugeFloats = new Float64Array(10_000_000);
const hugeString = `{"pair": {"backlash": ${' '.repeat(50 * 1024 * 1024)}`; // 50 MiB, JSON-ish

/** [label, value] pairs tried at every argument; `valid(kind, value)` drops those a kind accepts. */
const bad = [
  ['undefined', undefined],
  ['null', null],
  ['NaN', NaN],
  ['Infinity', Infinity],
  ['-Infinity', -Infinity],
  ['-1', -1],
  ['2.5', 2.5],
  ['2^32', 2 ** 32],
  ['the string "12"', '12'],
  ['true', true],
  ['{}', {}],
  ['[]', []],
  ['a symbol', Symbol('s')],
  ['a BigInt', 10n],
  ['a function', () => 1],
  ['an array of 1e7 numbers', hugeArray],
  ['a Float64Array of 1e7', hugeFloats],
  ['a 50 MiB string', hugeString],
  ['an object holding 1e7 numbers', { values: hugeArray }],
];

/** Whether `value` is a valid value of an argument of `kind` (then it is not a bad value there). */
function valid(kind, value) {
  switch (kind) {
    case 'text':
    case 'name':
      // A short string has the right type; what it says is the document's concern.
      return typeof value === 'string' && value.length <= 256;
    case 'optWhole':
      return value === null || value === undefined;
    case 'optName': // absent (the default), or a short string: what it names is checked below
      return value === null || value === undefined || (typeof value === 'string' && value.length <= 256);
    case 'opts': // no options, or an empty object of them
      return value === null || value === undefined || (typeof value === 'object' && !Array.isArray(value) && Object.keys(value).length === 0);
    case 'optNumber':
      return value === null || value === undefined || (Number.isFinite(value) && value > 0);
    case 'fn':
      return typeof value === 'function';
    case 'list': // an empty list merges to a grid of pending cells
      return Array.isArray(value) && value.length <= 2 ** 23 + 1;
    case 'whole':
    case 'canvas':
    case 'data':
    case 'numbers': // also [] and long arrays: one target per speed, each finite
      return false;
    default:
      throw new Error(`unknown kind ${kind}`);
  }
}

const isDraw = (f) => f.startsWith('draw');

/** Calls `f` with `args` and returns what it threw (failing when it did not throw an Error). */
function thrown(f, args, what) {
  try {
    r[f](...args);
  } catch (e) {
    assert.ok(e instanceof Error, `${what}: threw a non-Error ${String(e)}`);
    assert.ok(!(e instanceof WebAssembly.RuntimeError), `${what}: trapped (${e.message})`);
    assert.doesNotMatch(e.message, /unreachable|internal error/, what);
    return e;
  }
  assert.fail(`${what}: did not throw`);
}

// ------------------------------------------------------------------ tests

test('the table lists every export of the package', () => {
  const exported = Object.entries(r).filter(([, v]) => typeof v === 'function').map(([k]) => k).sort();
  assert.ok(exported.length >= 50, `only ${exported.length} exports`);
  assert.deepEqual(Object.keys(exportsTable).sort(), exported);
  for (const [f, args] of Object.entries(exportsTable)) {
    assert.equal(r[f].length, Object.keys(args).length, `${f} takes ${r[f].length} arguments`);
  }
});

for (const [f, args] of Object.entries(exportsTable)) {
  const names = Object.keys(args);
  if (names.length === 0) {
    test(`${f}() ignores any arguments it is given`, () => {
      for (const [label, value] of bad) {
        const out = r[f](value, value);
        // `version()` is the one string; the others are lists.
        assert.ok(f === 'version' ? out === r.version() && /^\d+\.\d+\.\d+/.test(out) : Array.isArray(out), `${f}(${label}) returns its ${f === 'version' ? 'version' : 'list'}`);
      }
    });
    continue;
  }
  test(`${f}: every bad argument is an Error naming it`, () => {
    const validArgs = names.map((n) => args[n].v);
    for (const [i, argName] of names.entries()) {
      for (const [label, value] of bad) {
        if (valid(args[argName].kind, value)) continue;
        const callArgs = validArgs.slice();
        callArgs[i] = value;
        const what = `${f} with ${argName} = ${label}`;
        const e = thrown(f, callArgs, what);
        if (isDraw(f)) {
          assert.match(e.message, new RegExp(`^${f} needs a document`), what);
        } else {
          assert.ok(e.message.startsWith(argName), `${what}: "${e.message.slice(0, 200)}" does not begin with ${argName}`);
          assert.equal(e.detail?.path?.split(/[.[]/)[0], argName, `${what}: detail.path`);
        }
      }
    }
  });
  test(`${f}: missing arguments are an Error naming the first`, () => {
    if (isDraw(f)) return;
    const e = thrown(f, [], `${f}()`);
    const first = names.find((n) => !valid(args[n].kind, undefined));
    assert.ok(e.message.startsWith(first), `${f}(): "${e.message}" does not begin with ${first}`);
  });
}

test('a data argument holding an array longer than any export returns is refused by path', () => {
  const e = thrown('timeResponseSvg', [{ ...series, t: hugeFloats }, 300, 200], 'series.t of 1e7');
  assert.match(e.message, /^series\.t must be at most 8388609 elements long \(got 10000000\)/);
  const cyclic = { parameter: 'pair.backlash', branches: [] };
  cyclic.branches.push(cyclic);
  const c = thrown('bifurcationSvg', [cyclic, 'intensity', 'branch', 300, 200], 'a cyclic object');
  assert.match(c.message, /^data\.branches\[0\]/);
});

test('a spectrum window that is not one of the three is named with the allowed names', () => {
  for (const [f, args, argName] of [
    ['spectrum', [table1, 'displacement', null, 64, 4, 'hamming'], 'window'],
    ['analyseScenario', [table1, 1, 20, 8, 64, go, 'Hann'], 'spectrumWindow'],
  ]) {
    const e = thrown(f, args, `${f} with ${argName} = a bad name`);
    assert.ok(e.message.startsWith(`${argName} must be one of rectangular, hann, flat_top`), e.message);
    assert.equal(e.detail?.path, argName);
  }
  // Absent and each name are accepted, and the result records the window.
  for (const w of [undefined, null, 'rectangular', 'hann', 'flat_top']) {
    assert.equal(r.spectrum(table1, 'displacement', null, 64, 4, w).window, w ?? 'rectangular');
  }
});

test('a count of the right type but out of range is named by its argument', () => {
  // 2 to 100 000 time-response samples per period; 8 to 65 536 spectrum samples per period.
  for (const [f, args, arg] of [
    ['simulateSeries', [table1, 1, 1], 'samplesPerPeriod'],
    ['simulateSeries', [table1, 0, 20], 'periods'],
    ['spectrum', [table1, 'displacement', null, 4, 4], 'samplesPerPeriod'],
    ['spectrum', [table1, 'displacement', null, 70_000, 4], 'samplesPerPeriod'],
    ['maps', [table1, 1], 'samplesPerPeriod'],
    ['sweepPoints', [sweep, 3, 1], 'start'],
    ['mapCells', [map, 0, 0], 'count'],
    ['gearboxIdlerScenario', [gearbox, 1, 1], 'speed'],
    ['optimizeAlgorithm', [opt, 9, go], 'algorithmIndex'],
    ['timeResponseSvg', [series, 0, 200], 'width'],
  ]) {
    const e = thrown(f, args, `${f}(${arg} out of range)`);
    assert.ok(e.message.startsWith(arg), `${f}: "${e.message}" does not begin with ${arg}`);
    assert.equal(e.detail.path, arg);
  }
});

test('a data argument whose getter or proxy throws is an Error naming it', () => {
  const getter = { ...series };
  Object.defineProperty(getter, 'x', { enumerable: true, get() { throw new Error('no'); } });
  const e = thrown('timeResponseSvg', [getter, 300, 200], 'a throwing getter');
  assert.match(e.message, /^series: cannot be read/);
  const proxy = new Proxy({}, { ownKeys() { throw new Error('no'); } });
  const p = thrown('poincareMapSvg', [proxy, 300, 200], 'a throwing proxy');
  assert.match(p.message, /^maps: cannot be read/);
});

test('messages quoting a huge input are cut', () => {
  const key = 'k'.repeat(1_000_000);
  const e = thrown('simulate', [JSON.stringify({ [key]: 1 })], 'an unknown 1 MB key');
  assert.ok(e.message.length <= 2001, `${e.message.length} characters`);
  assert.equal(e.detail.message, e.message);
});

test('after all of it the instance still simulates', () => {
  const report = r.simulate(table1);
  assert.ok(report.impacts.length > 0);
});
