// The plain Node example examples/node-simulate.mjs, which imports `rattlelab` by package name
// (examples/package.json: file:../pkg/node): it runs the Table 1 preset and a scenario file, its
// printed impacts follow the sign convention, the idler stays between the flanks, and a bad
// scenario exits 2 with a message naming the field.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { examples, root, run, runOk, scenarioFile, tempDir } from './common.mjs';

const script = path.join(examples, 'node-simulate.mjs');

test('the example imports rattlelab by package name, not by a path into pkg/', () => {
  const code = readFileSync(script, 'utf8').replace(/^\s*\/\/.*$/gm, ''); // comments may name pkg/node
  assert.match(code, /import\('rattlelab'\)/);
  assert.doesNotMatch(code, /pkg|createRequire/);
  const manifest = JSON.parse(readFileSync(path.join(examples, 'package.json'), 'utf8'));
  assert.equal(manifest.dependencies.rattlelab, 'file:../pkg/node');
});

function checkOutput(stdout, file) {
  const T = file.excitation.period;
  const perPeriod = Number(stdout.match(/impacts per period +([\d.]+)/)[1]);
  const [, impacts, sticks] = stdout.match(/impacts \/ sticks +(\d+) \/ (\d+)/);
  assert.equal(perPeriod.toFixed(3), (Number(impacts) / file.run.record_periods).toFixed(3));
  assert.ok(Number(sticks) >= 0);
  const rows = [...stdout.matchAll(/^ {2}(\d+\.\d+) +([01]) +(-?[\d.]+e[-+]\d+) +(-?[\d.]+) +(-?[\d.]+e[-+]\d+)$/gm)];
  assert.ok(rows.length > 0, `no impact rows in:\n${stdout}`);
  for (const [, t, flank, intensity, , approach] of rows) {
    assert.ok(Number(t) >= file.run.transient_periods * T - 1e-6, 'impact in the recorded window');
    const sign = flank === '0' ? 1 : -1;
    assert.ok(sign * Number(intensity) > 0 && sign * Number(approach) < 0, `signs on flank ${flank}`);
  }
  // The sampled idler never leaves the gap between the flanks by more than rounding.
  const outside = Number(stdout.match(/outside \[y, y \+ j\] by at most (\S+) m/)[1]);
  assert.ok(outside <= 1e-6 * file.pair.backlash, `outside by ${outside} m`);
}

test('node examples/node-simulate.mjs runs the Table 1 preset', () => {
  const { stdout } = runOk(process.execPath, [script], { cwd: root });
  assert.match(stdout, /^scenario: preset table1$/m);
  checkOutput(stdout, scenarioFile('table1'));
});

test('node examples/node-simulate.mjs runs a scenario file from another folder', (t) => {
  const dir = tempDir(t);
  const file = scenarioFile('table1');
  file.pair.backlash = 0.0002;
  const p = path.join(dir, 'narrow.json');
  writeFileSync(p, JSON.stringify(file));
  const { stdout } = runOk(process.execPath, [script, p], { cwd: dir });
  assert.match(stdout, new RegExp(`^scenario: ${p.replace(/[.*+?^${}()|[\]\\/]/g, '\\$&')}$`, 'm'));
  checkOutput(stdout, file);
});

test('a bad scenario exits 2 naming the field', (t) => {
  const dir = tempDir(t);
  const file = scenarioFile('table1');
  file.pair.backlash = -0.001;
  const p = path.join(dir, 'bad.json');
  writeFileSync(p, JSON.stringify(file));
  const r = run(process.execPath, [script, p]);
  assert.equal(r.status, 2);
  assert.equal(r.stdout, '');
  assert.match(r.stderr, /^rattlelab: pair\.backlash must be greater than 0/);
});
