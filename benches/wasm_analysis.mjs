// Times the analysis exports of the WebAssembly build in Node, on one thread:
//   - `gearbox(json)` on the Table 2 preset (scenarios/table2-gearbox.json: 5 speeds, 200 + 100
//     periods per idler): one evaluation of Y_r, as the page's Gearbox tab calls it;
//   - `sweepPoints(json, 0, 400)` on the 400-value bifurcation documents of benches/analysis.rs
//     (Table 1, and the sweep-backlash preset): the whole diagram on one wasm thread, i.e. what
//     the page's workers share out (without the page's drawing and message passing).
// Each is run repeatedly (one warm-up, then at least --runs runs and --seconds seconds); the
// best and the median run are reported, and Y_r is compared with the native CLI's.
//
// Usage: node benches/wasm_analysis.mjs [--pkg target/bench-wasm/node/rattlelab.js]
//          [--seconds 3] [--runs 3] [--cli target/release/rattlelab]
//          [--out target/bench-results/wasm-analysis.json]

import { createRequire } from 'node:module';
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';

function parseArgs(argv) {
  const opts = {
    pkg: 'target/bench-wasm/node/rattlelab.js',
    seconds: 3,
    runs: 3,
    cli: null,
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

  const ours = wasm.gearbox(gearboxJson);
  const result = {
    node: process.version,
    package: opts.pkg,
    gearbox_table2: {
      worst_db: ours.worst_db,
      simulations: ours.simulations,
      ...time(() => wasm.gearbox(gearboxJson), 10, opts.seconds),
    },
  };
  if (opts.cli) {
    const native = JSON.parse(
      execFileSync(opts.cli, ['gearbox', 'scenarios/table2-gearbox.json'], { encoding: 'utf8' }),
    );
    result.gearbox_table2.native_worst_db = native.worst_db;
  }
  for (const [name, doc] of [['table1', table1Sweep], ['sweep_backlash', backlashSweep]]) {
    const pts = wasm.sweepPoints(doc, 0, 400);
    result[`bifurcation_${name}`] = {
      values: pts.length,
      recorded_impacts: pts.reduce((n, p) => n + p.intensity.length, 0),
      ...time(() => wasm.sweepPoints(doc, 0, 400), opts.runs, opts.seconds),
    };
  }
  const g = result.gearbox_table2;
  console.log(
    `wasm in Node ${process.version}: gearbox(table2) ${(g.best_s * 1e3).toFixed(2)} ms ` +
      `(median ${(g.median_s * 1e3).toFixed(2)}, ${g.runs} runs), Y_r ${g.worst_db.toFixed(4)} dB` +
      (g.native_worst_db !== undefined ? ` (native ${g.native_worst_db.toFixed(4)})` : '') +
      `; sweepPoints 400 values, one thread: table1 ${result.bifurcation_table1.best_s.toFixed(3)} s, ` +
      `sweep-backlash ${result.bifurcation_sweep_backlash.best_s.toFixed(3)} s`,
  );
  mkdirSync(dirname(opts.out), { recursive: true });
  writeFileSync(opts.out, JSON.stringify(result, null, 2));
  console.log(`wrote ${opts.out}`);
}

main();
