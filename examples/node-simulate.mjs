// Runs a rattlelab scenario in Node through the `rattlelab` package (pkg/node, CommonJS), which
// examples/package.json depends on as file:../pkg/node.
//
//   bash scripts/build-web.sh                 # once: builds pkg/node
//   (cd examples && npm ci)                   # once: links node_modules/rattlelab → ../pkg/node
//   node examples/node-simulate.mjs           # the Table 1 preset
//   node examples/node-simulate.mjs scenarios/table1.json
//
// Prints the summary, the first impacts and the typed arrays of simulateSeries. All values SI
// (s, m, N·s) unless a label says otherwise. Exit status 2 for a bad scenario (the message names
// the field), 1 for any other failure.
import { readFileSync } from 'node:fs';

let rattlelab;
try {
  // The package is CommonJS: its default export is its module.exports.
  ({ default: rattlelab } = await import('rattlelab'));
} catch (e) {
  console.error(
    `cannot load the rattlelab package (${e.message}); run: bash scripts/build-web.sh && (cd examples && npm ci)`,
  );
  process.exit(1);
}

const file = process.argv[2];
const json = file ? readFileSync(file, 'utf8') : rattlelab.preset('table1');
const label = file ?? 'preset table1';

let report;
try {
  report = rattlelab.simulate(json);
} catch (e) {
  // Parameter errors start with the scenario path of the field, e.g. "pair.backlash must be ...".
  console.error(`rattlelab: ${e.message}`);
  process.exit(2);
}

const { summary, impacts, sticks } = report;
console.log(`scenario: ${label}`);
console.log('summary:');
console.log(`  impacts per period   ${summary.impacts_per_period.toFixed(3)}`);
console.log(`  largest |intensity|  ${summary.max_abs_intensity.toExponential(4)} N·s`);
console.log(`  motion               ${summary.period === null ? 'not periodic' : `period ${summary.period}`}`);
console.log(`  impacts / sticks     ${impacts.length} / ${sticks.length} in the recorded window`);

console.log('first impacts:');
console.log('  t (s)        flank  intensity (N·s)  x (mm)     approach (m/s)');
for (const i of impacts.slice(0, 8)) {
  console.log(
    `  ${i.t.toFixed(6).padEnd(12)} ${String(i.flank).padEnd(6)} ${i.intensity.toExponential(4).padStart(15)}  ` +
      `${(i.x * 1e3).toFixed(5).padStart(9)}  ${i.relative_speed.toExponential(4).padStart(12)}`,
  );
}

// Dense output of the first two recorded periods as Float64Arrays (for plotting elsewhere).
const series = rattlelab.simulateSeries(json, 2, 200);
const describe = (name) => {
  const a = series[name];
  return `${name.padEnd(16)} ${a.constructor.name}(${a.length})  first ${a.length ? a[0].toExponential(5) : '-'}`;
};
console.log('simulateSeries(json, 2 periods, 200 samples per period):');
for (const name of ['t', 'x', 'y', 'yPlusBacklash', 'impactT', 'impactX', 'impactFlank', 'impactIntensity']) {
  console.log(`  ${describe(name)}`);
}
let worst = 0;
for (let k = 0; k < series.t.length; k++) {
  const outside = Math.max(series.y[k] - series.x[k], series.x[k] - series.yPlusBacklash[k], 0);
  worst = Math.max(worst, outside);
}
console.log(`  idler outside [y, y + j] by at most ${worst.toExponential(2)} m over ${series.t.length} samples`);
