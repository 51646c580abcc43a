// Times the WebAssembly build of rattlelab in Node: simulated excitation periods per second.
//
// Loads the Node package that scripts/build-web.sh writes to pkg/node/ (wasm-bindgen
// --target nodejs), calls its `simulate(json)` export — the same call a JS user makes: parse and
// validate the scenario, run the solver, convert the report to a JS object — on:
//   - the Table 1 preset as shipped (200 transient + 100 recorded periods), and
//   - Table 1 over 10,000 periods (9,999 transient + 1 recorded), where parsing and the report's
//     conversion are negligible next to the solver, for the comparison with native code.
// Each is run repeatedly for at least --seconds (default 2) after a warm-up; the best run and the
// median run are reported. With --cli PATH (the native `rattlelab` binary) it also compares the wasm report's
// impacts with the native CLI's on the preset: how many are bit-identical (the maths library
// differs: glibc natively, Rust's libm in wasm, so the last bits of sin/cos may) and the largest
// difference in impact time.
//
// Usage: node benches/wasm_node.mjs [--pkg pkg/node/rattlelab.js] [--seconds 2]
//          [--cli target/release/rattlelab] [--out target/bench-results/wasm.json]

import { createRequire } from 'node:module';
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, statSync, writeFileSync, mkdtempSync, rmSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { tmpdir } from 'node:os';

function parseArgs(argv) {
  const opts = {
    pkg: 'pkg/node/rattlelab.js',
    seconds: 2,
    cli: null,
    out: 'target/bench-results/wasm.json',
  };
  for (let i = 0; i < argv.length; i += 2) {
    const key = argv[i].replace(/^--/, '');
    if (!(key in opts) || argv[i + 1] === undefined) {
      throw new Error(`unknown or incomplete option ${argv[i]}`);
    }
    opts[key] = key === 'seconds' ? Number(argv[i + 1]) : argv[i + 1];
  }
  return opts;
}

// Periods per second of `simulate(json)` for `periods` periods: the best run (least disturbed by
// other work on the machine) and the median.
function periodsPerSecond(simulate, json, periods, seconds) {
  simulate(json); // warm-up (and JIT of the glue)
  const rates = [];
  const start = process.hrtime.bigint();
  while (rates.length < 5 || Number(process.hrtime.bigint() - start) / 1e9 < seconds) {
    const t0 = process.hrtime.bigint();
    simulate(json);
    rates.push(periods / (Number(process.hrtime.bigint() - t0) / 1e9));
  }
  rates.sort((a, b) => a - b);
  return {
    periodsPerSecond: rates[rates.length - 1],
    median: rates[Math.floor(rates.length / 2)],
    runs: rates.length,
  };
}

function main() {
  const opts = parseArgs(process.argv.slice(2));
  const pkgPath = resolve(opts.pkg);
  const require = createRequire(import.meta.url);
  const wasm = require(pkgPath);
  if (typeof wasm.simulate !== 'function') {
    throw new Error(`${opts.pkg} has no simulate(json) export`);
  }
  const wasmFile = join(dirname(pkgPath), 'rattlelab_bg.wasm');
  const table1 = JSON.parse(readFileSync('scenarios/table1.json', 'utf8'));
  const long = structuredClone(table1);
  long.run = { transient_periods: 9999, record_periods: 1 };

  const presetJson = JSON.stringify(table1);
  const longJson = JSON.stringify(long);
  const presetPeriods = table1.run.transient_periods + table1.run.record_periods;
  const preset = periodsPerSecond(wasm.simulate, presetJson, presetPeriods, opts.seconds);
  const longRun = periodsPerSecond(wasm.simulate, longJson, 10000, opts.seconds);

  const result = {
    node: process.version,
    package: opts.pkg,
    wasm_bytes: statSync(wasmFile).size,
    preset_periods: presetPeriods,
    preset_periods_per_s: preset.periodsPerSecond,
    preset_median_periods_per_s: preset.median,
    preset_runs: preset.runs,
    long_periods: 10000,
    long_periods_per_s: longRun.periodsPerSecond,
    long_median_periods_per_s: longRun.median,
    long_runs: longRun.runs,
  };

  if (opts.cli) {
    // Bit-identical impacts natively and in wasm (docs/model.md section 2: deterministic).
    const dir = mkdtempSync(join(tmpdir(), 'rattlelab-bench-'));
    try {
      const file = join(dir, 'table1.json');
      writeFileSync(file, presetJson);
      const native = JSON.parse(execFileSync(opts.cli, ['simulate', file], { encoding: 'utf8' }));
      const ours = wasm.simulate(presetJson);
      const n = Math.min(native.impacts.length, ours.impacts.length);
      let identical = 0;
      let maxDt = 0;
      for (let i = 0; i < n; i++) {
        const a = native.impacts[i];
        const b = ours.impacts[i];
        if (a.t === b.t && a.flank === b.flank && a.intensity === b.intensity) identical++;
        maxDt = Math.max(maxDt, Math.abs(a.t - b.t));
      }
      result.impact_counts_equal = native.impacts.length === ours.impacts.length;
      result.impacts_bit_identical = identical;
      result.max_abs_dt_vs_native_s = maxDt;
      result.impacts_compared = native.impacts.length;
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  }

  console.log(
    `wasm in Node ${process.version} (${result.wasm_bytes} bytes): ` +
      `preset ${result.preset_periods_per_s.toFixed(0)} periods/s, ` +
      `10,000 periods ${result.long_periods_per_s.toFixed(0)} periods/s` +
      (opts.cli
        ? `; vs native: ${result.impacts_bit_identical}/${result.impacts_compared} impacts ` +
          `bit-identical, max |dt| ${result.max_abs_dt_vs_native_s.toExponential(3)} s`
        : ''),
  );
  mkdirSync(dirname(opts.out), { recursive: true });
  writeFileSync(opts.out, JSON.stringify(result, null, 2));
  console.log(`wrote ${opts.out}`);
}

main();
