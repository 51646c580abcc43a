// Times the batch exports of the WebAssembly build in Node, on one thread, each beside its
// native loop (benches/native_batch.rs, the `native-batch` binary, RAYON_NUM_THREADS=1) in the
// same session, so that the ratio wasm / native compares runs on the same machine and load:
//   - `gearbox(json)` on the Table 2 preset (scenarios/table2-gearbox.json: 5 speeds, 200 + 100
//     periods per idler): one evaluation of Y_r, as the page's Gearbox tab calls it;
//   - `sweepPoints(json, 0, 400)` on the 400-value bifurcation documents of benches/analysis.rs
//     (Table 1, and the sweep-backlash preset): the whole diagram on one wasm thread, i.e. what
//     the page's workers share out (without the page's drawing and message passing);
//   - `mapCells(json, 0, 120)`: the Regime map tab's default grid (drag 0.05–1 N × 12,
//     harmonic-1 amplitude 1–10 rad/s × 10, 100 + 50 periods, Table 1's pair);
//   - `runupPoints(json, 0, 3, …)`: three rpm of the run-up preset (one page worker's chunk);
//   - `basinsRows(json, 0, 4, …)`: four rows of the basins preset (41 cells each).
// Each is run repeatedly (one warm-up, then at least --runs runs and --seconds seconds); the
// best and the median run are reported, the native loop's likewise, and their ratio (best over
// best, median over median). Y_r is compared with the native CLI's when --cli is given.
//
// Usage: node benches/wasm_analysis.mjs [--pkg target/bench-wasm/node/rattlelab.js]
//          [--seconds 3] [--runs 3] [--cli target/release/rattlelab]
//          [--native target/release/native-batch]
//          [--out target/bench-results/wasm-analysis.json]

import { createRequire } from 'node:module';
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';

function parseArgs(argv) {
  const opts = {
    pkg: 'target/bench-wasm/node/rattlelab.js',
    seconds: 3,
    runs: 3,
    cli: null,
    native: null,
    out: 'target/bench-results/wasm-analysis.json',
  };
  for (let i = 0; i < argv.length; i += 2) {
    const key = argv[i].replace(/^--/, '');
    if (!(key in opts) || argv[i + 1] === undefined) {
      throw new Error(`unknown or incomplete option ${argv[i]}`);
    }
    opts[key] = key === 'seconds' || key === 'runs' ? Number(argv[i + 1]) : argv[i + 1];
  }
  return opts;
}

// Seconds of fn(): best and median of single runs after one warm-up.
function time(fn, minRuns, minSeconds) {
  fn();
  const t = [];
  const start = process.hrtime.bigint();
  while (t.length < minRuns || Number(process.hrtime.bigint() - start) / 1e9 < minSeconds) {
    const t0 = process.hrtime.bigint();
    fn();
    t.push(Number(process.hrtime.bigint() - t0) / 1e9);
  }
  t.sort((a, b) => a - b);
  return { best_s: t[0], median_s: t[Math.floor(t.length / 2)], runs: t.length };
}

function main() {
  const opts = parseArgs(process.argv.slice(2));
  const require = createRequire(import.meta.url);
  const wasm = require(resolve(opts.pkg));
  const gearboxJson = readFileSync('scenarios/table2-gearbox.json', 'utf8');
  const table1Sweep = JSON.stringify({
    scenario: 'table1',
    parameter: 'backlash',
    from: 1e-5,
    to: 4e-4,
    steps: 400,
    start: 'cold',
    direction: 'forward',
    run: { transient_periods: 200, record_periods: 100 },
  });
  const backlashSweep = readFileSync('scenarios/sweep-backlash.json', 'utf8');

  const mapJson = JSON.stringify({
    scenario: 'table1',
    x: { parameter: 'pair.drag_force', from: 0.05, to: 1, steps: 12 },
    y: { parameter: 'excitation.harmonics[0].amplitude', from: 1, to: 10, steps: 10 },
    run: { transient_periods: 100, record_periods: 50 },
  });
  const runupJson = wasm.runupPreset('runup-table2');
  const basinsJson = wasm.basinsPreset('basins-bouncing-ball');
  const go = () => true;
  const dir = mkdtempSync(join(tmpdir(), 'wasm-analysis-'));

  // [name, native kind, document, from, count, the wasm call]
  const workloads = [
    ['gearbox_table2', 'gearbox', gearboxJson, 0, 0, () => wasm.gearbox(gearboxJson)],
    ['bifurcation_table1', 'sweep', table1Sweep, 0, 400, () => wasm.sweepPoints(table1Sweep, 0, 400)],
    ['bifurcation_sweep_backlash', 'sweep', backlashSweep, 0, 400, () => wasm.sweepPoints(backlashSweep, 0, 400)],
    ['map_cells_120', 'map', mapJson, 0, 120, () => wasm.mapCells(mapJson, 0, 120)],
    ['runup_points_3', 'runup', runupJson, 0, 3, () => wasm.runupPoints(runupJson, 0, 3, go)],
    ['basins_rows_4', 'basins', basinsJson, 0, 4, () => wasm.basinsRows(basinsJson, 0, 4, go)],
  ];
  const result = { node: process.version, package: opts.pkg };
  for (const [name, kind, doc, from, count, call] of workloads) {
    const entry = time(call, opts.runs, opts.seconds);
    if (opts.native) {
      const file = join(dir, `${name}.json`);
      writeFileSync(file, doc);
      const out = execFileSync(opts.native, [kind, file, String(from), String(count), String(opts.runs), String(opts.seconds)],
        { encoding: 'utf8', env: { ...process.env, RAYON_NUM_THREADS: '1' } });
      entry.native = JSON.parse(out);
      entry.ratio_best = entry.best_s / entry.native.best_s;
      entry.ratio_median = entry.median_s / entry.native.median_s;
    }
    result[name] = entry;
    const n = entry.native;
    console.log(`${name}: wasm best ${(entry.best_s * 1e3).toFixed(2)} ms (median ${(entry.median_s * 1e3).toFixed(2)}, ${entry.runs} runs)` +
      (n ? `; native best ${(n.best_s * 1e3).toFixed(2)} ms (median ${(n.median_s * 1e3).toFixed(2)}, ${n.runs} runs); ` +
        `wasm / native ${entry.ratio_best.toFixed(2)} best, ${entry.ratio_median.toFixed(2)} median` : ''));
  }
  const ours = wasm.gearbox(gearboxJson);
  result.gearbox_table2.worst_db = ours.worst_db;
  result.gearbox_table2.simulations = ours.simulations;
  if (opts.cli) {
    const native = JSON.parse(
      execFileSync(opts.cli, ['gearbox', 'scenarios/table2-gearbox.json'], { encoding: 'utf8' }),
    );
    result.gearbox_table2.native_worst_db = native.worst_db;
  }
  for (const name of ['bifurcation_table1', 'bifurcation_sweep_backlash']) {
    const doc = name === 'bifurcation_table1' ? table1Sweep : backlashSweep;
    result[name].recorded_impacts = wasm.sweepPoints(doc, 0, 400).intensity.length;
  }
  const g = result.gearbox_table2;
  console.log(`gearbox(table2) Y_r ${g.worst_db.toFixed(4)} dB` +
    (g.native_worst_db !== undefined ? ` (native CLI ${g.native_worst_db.toFixed(4)})` : ''));
  mkdirSync(dirname(opts.out), { recursive: true });
  writeFileSync(opts.out, JSON.stringify(result, null, 2));
  console.log(`wrote ${opts.out}`);
}

main();
