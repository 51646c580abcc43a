// The npm package pkg/node: its package.json comes from Cargo.toml, `npm pack` ships exactly the
// files it lists, and it installs with no registry into a fresh project, both from the packed
// tarball and from the folder path (README), where require('rattlelab') and `import` run the
// Table 1 preset. The run is checked against physics, not against copied output: impact times
// inside the recorded window and in order, the sign convention of intensities and approach
// speeds, the impact law I = −m(1 + r)·(ẋ⁻ − ẏ) with m = I_g / R_i² from the preset's own
// numbers, the summary's counts, the repetition of a periodic motion every n·T, and the
// displacement spectrum's lines at multiples of 1/(nT) with the largest at the base line 1/T.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, lstatSync, readFileSync, realpathSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { cargoPackage, npmOffline, pkgDir, runOk, scenarioFile, tempDir } from './common.mjs';

const manifest = JSON.parse(readFileSync(path.join(pkgDir, 'package.json'), 'utf8'));

test('package.json carries the crate name, version, description and license', () => {
  const crate = cargoPackage();
  assert.equal(manifest.name, 'rattlelab');
  assert.equal(manifest.version, crate.version);
  assert.equal(manifest.description, crate.description);
  assert.equal(manifest.license, crate.license);
  assert.equal(manifest.main, 'rattlelab.js');
  assert.equal(manifest.types, 'rattlelab.d.ts');
  assert.deepEqual(manifest.engines, { node: '>=18' });
  for (const f of [manifest.main, manifest.types, ...manifest.files]) {
    assert.ok(existsSync(path.join(pkgDir, f)), `pkg/node/${f} is missing`);
  }
  assert.ok(manifest.files.includes(manifest.main) && manifest.files.includes(manifest.types));
});

test('npm pack ships exactly the files package.json lists', () => {
  const out = runOk('npm', ['pack', '--dry-run', '--json', '--ignore-scripts'], { cwd: pkgDir });
  const [packed] = JSON.parse(out.stdout);
  const shipped = packed.files.map((f) => f.path).sort();
  assert.deepEqual(shipped, [...manifest.files, 'package.json'].sort());
});

// Runs in the installed project: loads the package as that project would and prints what the
// physics checks need.
const probe = (load, resolve) => `${load}
const json = rattlelab.preset('table1');
const report = rattlelab.simulate(json);
const spectrum = rattlelab.spectrum(json, 'displacement', null, 256, 6);
console.log(JSON.stringify({
  resolved: ${resolve},
  report,
  peaks: spectrum.peaks,
  resolutionHz: spectrum.resolutionHz,
  amplitudeIsFloat64Array: spectrum.amplitude instanceof Float64Array,
}));
`;

function checkTable1(out, packageDir) {
  const r = JSON.parse(out);
  const resolved = r.resolved.startsWith('file:') ? fileURLToPath(r.resolved) : r.resolved;
  assert.equal(resolved, path.join(packageDir, 'rattlelab.js'), 'loaded from the installed package');
  const file = scenarioFile('table1');
  const T = file.excitation.period;
  const m = file.pair.inertia / file.pair.idler_radius ** 2; // kg on the idler's pitch line
  const restitution = file.pair.restitution;
  const { transient_periods: transient, record_periods: recorded } = file.run;
  const { impacts, sticks, summary } = r.report;

  assert.ok(impacts.length > 0, 'Table 1 rattles');
  let previous = -Infinity;
  for (const i of impacts) {
    assert.ok(i.t > previous, 'impacts in time order');
    previous = i.t;
    assert.ok(i.t >= transient * T * (1 - 1e-12) && i.t <= (transient + recorded) * T * (1 + 1e-12),
      `impact at ${i.t} s outside the recorded window`);
    assert.ok(i.flank === 0 || i.flank === 1);
    // Flank 0 is hit moving backwards relative to the driver (ż⁻ < 0) and pushed forwards (I > 0).
    const sign = i.flank === 0 ? 1 : -1;
    assert.ok(sign * i.intensity > 0, `intensity sign on flank ${i.flank}`);
    assert.ok(sign * i.relative_speed < 0, `approach-speed sign on flank ${i.flank}`);
    // Newton's law: ż⁺ = −r ż⁻, ẏ continuous ⇒ I = m(ẋ⁺ − ẋ⁻) = −m(1 + r) ż⁻.
    const law = -m * (1 + restitution) * i.relative_speed;
    assert.ok(Math.abs(i.intensity - law) <= 1e-9 * Math.abs(law), `I = ${i.intensity}, law gives ${law}`);
  }
  for (const s of sticks) {
    assert.ok(s.release === null || s.release > s.start);
    assert.ok((s.flank === 0 ? 1 : -1) * s.tail_impulse >= 0, 'tail impulse signed like intensities');
  }
  assert.equal(summary.impacts_per_period, impacts.length / recorded);
  assert.equal(summary.max_abs_intensity, Math.max(...impacts.map((i) => Math.abs(i.intensity))));

  // The rattle metrics from the same impacts: rate = count / Δt; the dissipated power is
  // Σ ½ m (1 − r²) u² / Δt over the impacts plus the chatter tails' ½ m v² (v from the tail
  // impulse J = m (1 + r) v / (1 − r)) of the sticks that start in the window.
  const { metrics } = r.report;
  const dt = recorded * T;
  assert.ok(Math.abs(metrics.impact_rate_hz * dt - impacts.length) < 1e-9 * impacts.length);
  assert.equal(metrics.max_abs_intensity_ns, summary.max_abs_intensity);
  const rms = Math.sqrt(impacts.reduce((a, i) => a + i.intensity ** 2, 0) / impacts.length);
  assert.ok(Math.abs(metrics.rms_intensity_ns - rms) <= 1e-12 * rms);
  const lost = impacts.reduce((a, i) => a + 0.5 * m * (1 - restitution ** 2) * i.relative_speed ** 2, 0);
  const tails = sticks
    .filter((s) => s.start >= transient * T && s.start < (transient + recorded) * T)
    .reduce((a, s) => a + 0.5 * m * (Math.abs(s.tail_impulse) * (1 - restitution) / (m * (1 + restitution))) ** 2, 0);
  const power = (lost + tails) / dt;
  assert.ok(Math.abs(metrics.dissipated_power_w - power) <= 1e-9 * power, `P ${metrics.dissipated_power_w} W, impacts give ${power} W`);
  assert.ok(Math.abs(metrics.tail_power_w - tails / dt) <= 1e-9 * power);
  assert.equal(metrics.spl_db, undefined, 'no noise constants in a scenario');

  assert.notEqual(summary.period, null, 'Table 1 settles into a periodic motion');
  const n = summary.period;
  // Periodic with period n: the impacts of one n·T window repeat in the next, shifted by n·T.
  const perWindow = impacts.filter((i) => i.t < (transient + n) * T).length;
  assert.equal(impacts.length % perWindow, 0, 'the same number of impacts in every n·T');
  for (let k = perWindow; k < impacts.length; k++) {
    const a = impacts[k - perWindow];
    const b = impacts[k];
    assert.ok(Math.abs(b.t - a.t - n * T) < 1e-9 * T, `impact ${k} repeats after n·T`);
    assert.equal(b.flank, a.flank);
    assert.ok(Math.abs(b.intensity - a.intensity) <= 1e-6 * summary.max_abs_intensity);
  }

  // The spectrum of a period-n motion has lines only at multiples of 1/(nT); the base line 1/T
  // is the largest for Table 1's single-harmonic drive.
  assert.ok(r.amplitudeIsFloat64Array);
  const base = 1 / (n * T);
  for (const p of r.peaks) {
    const order = p.frequency_hz / base;
    assert.ok(Math.abs(order - Math.round(order)) < 1e-6, `line at ${p.frequency_hz} Hz is not a multiple of ${base} Hz`);
  }
  assert.ok(Math.abs(r.peaks[0].frequency_hz - 1 / T) <= r.resolutionHz / 2,
    `largest line ${r.peaks[0].frequency_hz} Hz, base line 1/T = ${1 / T} Hz`);
}

function freshProject(t) {
  const dir = tempDir(t);
  writeFileSync(path.join(dir, 'package.json'), JSON.stringify({ name: 'uses-rattlelab', private: true }));
  return dir;
}

test('installs from the packed tarball with no registry; require and import run Table 1', (t) => {
  const dir = freshProject(t);
  const packed = JSON.parse(runOk('npm', ['pack', '--json', '--ignore-scripts', '--pack-destination', dir], { cwd: pkgDir }).stdout);
  npmOffline(['install', path.join(dir, packed[0].filename)], dir);
  const installed = path.join(dir, 'node_modules', 'rattlelab');
  assert.ok(!lstatSync(installed).isSymbolicLink(), 'a copy of the packed files, not a link');

  writeFileSync(path.join(dir, 'probe.cjs'), probe("const rattlelab = require('rattlelab');", "require.resolve('rattlelab')"));
  checkTable1(runOk(process.execPath, ['probe.cjs'], { cwd: dir }).stdout, realpathSync(installed));

  // ESM: the default import is module.exports; named imports come through Node's CommonJS
  // export detection.
  writeFileSync(path.join(dir, 'probe.mjs'), probe(
    "import rattlelab from 'rattlelab';\nimport { simulate, preset } from 'rattlelab';\n" +
    "if (simulate !== rattlelab.simulate || preset !== rattlelab.preset) throw new Error('named imports differ');",
    "import.meta.resolve('rattlelab')",
  ));
  checkTable1(runOk(process.execPath, ['probe.mjs'], { cwd: dir }).stdout, realpathSync(installed));
});

test('installs from the folder path (npm install /path/to/pkg/node) with no registry', (t) => {
  const dir = freshProject(t);
  npmOffline(['install', pkgDir], dir);
  writeFileSync(path.join(dir, 'probe.cjs'), probe("const rattlelab = require('rattlelab');", "require.resolve('rattlelab')"));
  // npm links a folder dependency: Node resolves the link to the folder itself.
  checkTable1(runOk(process.execPath, ['probe.cjs'], { cwd: dir }).stdout, realpathSync(pkgDir));
});
