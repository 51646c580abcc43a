// TypeScript against the package's declarations (typescript and @types/node pinned in
// examples/package.json): the typed example passes `tsc --strict --noEmit`; a field the core
// does not produce, a flank other than 0 or 1, and a nullable period used as a number are type
// errors (so the results are really typed, not `any`); the draw… functions accept a page's
// HTMLCanvasElement under lib "dom", as does the README's snippet; and the compiled example runs,
// printing numbers that obey the physics (impact law, base line 1/T, orders of a period-n
// motion, gearbox totals).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { examples, root, run, runOk, scenarioFile, tempDir, tsc } from './common.mjs';

// Temporary projects go under examples/build/ (git-ignored), so that `rattlelab`, typescript
// and @types/node resolve through examples/node_modules.
const scratch = path.join(examples, 'build');

function project(t, files, compilerOptions = {}) {
  const dir = tempDir(t, scratch, 'ts-');
  const options = {
    strict: true,
    noEmit: true,
    target: 'es2022',
    lib: ['es2022'],
    module: 'nodenext',
    moduleResolution: 'nodenext',
    // The example's own run below checks the declarations and @types/node in full; these small
    // projects skip that (it is most of tsc's time).
    types: [],
    skipLibCheck: true,
    ...compilerOptions,
  };
  writeFileSync(path.join(dir, 'tsconfig.json'), JSON.stringify({ compilerOptions: options, files: Object.keys(files) }));
  for (const [name, text] of Object.entries(files)) writeFileSync(path.join(dir, name), text);
  return dir;
}

test('the typed example passes tsc --strict --noEmit', () => {
  runOk(tsc, ['-p', examples, '--strict', '--noEmit']);
});

test('fields the declarations do not have are type errors', (t) => {
  const dir = project(t, {
    'wrong.ts': `import { simulate, preset, gearbox, gearboxPreset } from 'rattlelab';
const r = simulate(preset('table1'));
export const a: number = r.summary.impacts_per_second;
export const b: boolean = r.impacts[0]?.flank === 2;
export const c: number = r.summary.period;
export const d: string = gearbox(gearboxPreset('table2-gearbox')).speeds[0]?.idlers[0]?.level;
simulate(42);
`,
  });
  const r = run(tsc, ['-p', dir]);
  assert.notEqual(r.status, 0, 'tsc accepted wrong field accesses');
  const out = r.stdout;
  assert.match(out, /impacts_per_second' does not exist on type 'Summary'/);
  assert.match(out, /types 'Flank' and '2' have no overlap/);
  assert.match(out, /Type 'number \| null' is not assignable to type 'number'/);
  assert.match(out, /level' does not exist on type 'IdlerNoise'/);
  assert.match(out, /'number' is not assignable to parameter of type 'string'/);
  assert.equal((out.match(/error TS/g) ?? []).length, 5, out);
});

test('a page’s HTMLCanvasElement fits the draw… declarations, and the README’s snippet checks (lib "dom")', (t) => {
  const readme = readFileSync(path.join(root, 'README.md'), 'utf8');
  const node = readme.slice(readme.indexOf('\n## Node\n'));
  const snippet = node.match(/```ts\n([\s\S]*?)```/)?.[1];
  assert.ok(snippet, 'no ```ts block in the README’s Node section');
  const dir = project(t, {
    'readme.ts': `${snippet}export {};\n`,
    'page.ts': `import { drawTimeResponse, drawGearboxTotals, simulateSeries, gearbox, gearboxPreset, preset, type PlotFrame, type BarBox } from 'rattlelab';
const canvas: HTMLCanvasElement = document.createElement('canvas');
const frames: PlotFrame[] = drawTimeResponse(canvas, simulateSeries(preset('table1'), 2, 200), window.devicePixelRatio);
const bars: BarBox[] = drawGearboxTotals(canvas, gearbox(gearboxPreset('table2-gearbox')))[0].bars;
export const text: string = \`\${frames[0]?.xLabel} \${bars.length}\`;
`,
  }, { lib: ['es2022', 'dom'] });
  runOk(tsc, ['-p', dir]);
});

test('the compiled typed example runs and its output obeys the physics', (t) => {
  // The first test type-checked it; here it is only compiled (TypeScript's transpileModule, what
  // tsc emits for one file) and run, from examples/build/ so that `rattlelab` resolves.
  const out = tempDir(t, scratch, 'typed-');
  const ts = createRequire(import.meta.url)(path.join(examples, 'node_modules', 'typescript'));
  const source = readFileSync(path.join(examples, 'node-typed.ts'), 'utf8');
  const js = ts.transpileModule(source, {
    compilerOptions: { module: ts.ModuleKind.CommonJS, target: ts.ScriptTarget.ES2022, strict: true },
    reportDiagnostics: true,
  });
  assert.deepEqual(js.diagnostics, []);
  writeFileSync(path.join(out, 'node-typed.js'), js.outputText);
  const { stdout } = runOk(process.execPath, [path.join(out, 'node-typed.js')]);
  const table1 = scenarioFile('table1');
  const T = table1.excitation.period;

  const mass = Number(stdout.match(/m = ([\d.]+) kg/)[1]);
  assert.ok(Math.abs(mass - table1.pair.inertia / table1.pair.idler_radius ** 2) < 1e-4);

  const n = Number(stdout.match(/^motion: \w+, period (\d+),/m)?.[1]);
  assert.ok(n >= 1, `Table 1 is periodic:\n${stdout}`);
  const law = stdout.match(/worst relative error (\S+) over (\d+) impacts/);
  assert.ok(Number(law[1]) < 1e-9 && Number(law[2]) > 0, law[0]);

  assert.equal(stdout.match(/base line 1\/T = ([\d.]+) Hz/)[1], (1 / T).toFixed(3));
  const lines = [...stdout.matchAll(/^ {2}line ([\d.]+) Hz {2}order ([\d.]+)/gm)];
  assert.ok(lines.length > 0);
  assert.equal(Number(lines[0][1]), Number((1 / T).toFixed(3)), 'largest line at 1/T');
  for (const [, , order] of lines) {
    const k = Number(order) * n; // lines of a period-n motion sit at multiples of 1/(nT)
    assert.ok(Math.abs(k - Math.round(k)) < 2e-3, `order ${order}`);
  }

  const stages = scenarioFile('table2-gearbox').stages.length;
  const worst = Number(stdout.match(/worst ([\d.]+) dB in speed (\d+)/)[1]);
  const speeds = [...stdout.matchAll(/^ {2}speed (\d+): total ([\d.]+) dB, (\d+) idlers/gm)];
  assert.equal(speeds.length, stages, 'one line per working speed');
  for (const [, , , idlers] of speeds) assert.equal(Number(idlers), stages - 1, 'the engaged stage does not rattle');
  assert.equal(worst, Math.max(...speeds.map((s) => Number(s[2]))), 'Y_r is the loudest speed');

  const sweep = [...stdout.matchAll(/^ {2}([\d.]+) mm: (\w+), (\d+) impacts/gm)];
  assert.equal(sweep.length, 3);
});
