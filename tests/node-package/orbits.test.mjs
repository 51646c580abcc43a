// The periodic-orbit exports through the package (docs/model.md section 3): continueOrbits on
// the bouncing ball on a vibrating table (one harmonic, a backlash too large for flank 1, so the
// idler under its drag F is a ball under g = F/m on a table y(t) with Γ = R_d H ω m / F) locates
// the fold at Γ₁ = π(1 − r)/(1 + r) and the period doubling at Γ_PD² = Γ₁² + (2(1 + r²)/(1 + r)²)²
// to 1e-8 relative, from the closed-form orbit's state as the starting guess; basinsRows and
// mergeBasins give the same grid for any split of its rows, and a partial grid keeps what it has.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import path from 'node:path';
import { pkgDir } from './common.mjs';

const require = createRequire(import.meta.url);
const r = require(path.join(pkgDir, 'rattlelab.js'));

// The bouncing-ball scenario of scenarios/basins-bouncing-ball.json.
const RD = 0.01415;
const MASS = 0.35;
const DRAG = 0.7;
const T = 0.08;
const W = (2 * Math.PI) / T;
const G = DRAG / MASS;
const amplitude = (gamma) => (gamma * G) / (RD * W); // H of a Γ
const foldGamma = (e) => (Math.PI * (1 - e)) / (1 + e);
const pdGamma = (e) => Math.hypot(foldGamma(e), (2 * (1 + e * e)) / (1 + e) ** 2);
const scenario = (e, h) => ({
  pair: { driver_radius: RD, mass: MASS, backlash: 0.008, restitution: e, drag_force: DRAG },
  excitation: { period: T, harmonics: [{ order: 1, amplitude: h, phase: 0 }] },
});

/** The closed-form period-1 orbit's state at the strobe: launched at ψ₀/ω with g T/2. */
function orbit(e, h) {
  const gamma = (RD * h * W) / G;
  const psi = Math.PI - Math.asin((Math.PI * (1 - e)) / ((1 + e) * gamma));
  const tau = T - psi / W;
  const table = (t) => [-(RD * h / W) * Math.cos(W * t), RD * h * Math.sin(W * t)];
  const x = table(psi / W)[0] + 0.5 * G * T * tau - 0.5 * G * tau * tau;
  const [y0, v0] = table(0);
  return { z: x - y0, z_dot: 0.5 * G * T - G * tau - v0 };
}

function continueFrom(e, from, to) {
  const doc = { scenario: scenario(e, from), parameter: 'harmonics[0].amplitude', from, to, period: 1, initial: orbit(e, from) };
  let calls = 0;
  const res = r.continueOrbits(JSON.stringify(doc), (p) => {
    calls++;
    assert.ok(p.fraction >= 0 && p.fraction <= 1 && p.points >= 1 && p.branches >= 1, JSON.stringify(p));
    return true;
  });
  assert.ok(calls >= res.branches[0].points.length - 1, 'progress after every point');
  return res;
}

test('the fold and the period doubling of the bouncing ball are located at the closed forms to 1e-8', () => {
  for (const e of [0.65, 0.5]) {
    const [h1, hpd] = [amplitude(foldGamma(e)), amplitude(pdGamma(e))];
    // Start above the rattle threshold Γ = 1 and below the doubling, where the orbit is stable.
    const start = amplitude(Math.min(1.1, 0.5 * (1 + pdGamma(e))));
    assert.ok(start > h1 && start < hpd);
    const down = continueFrom(e, start, 0.8 * h1);
    const folds = down.bifurcations.filter((b) => b.kind === 'fold');
    assert.equal(folds.length, 1, JSON.stringify(down.bifurcations));
    assert.ok(Math.abs(folds[0].value / h1 - 1) < 1e-8, `r ${e}: fold at ${folds[0].value}, closed form ${h1}`);
    // A multiplier through +1 there, the determinant r².
    const [m1, m2] = folds[0].multipliers;
    assert.ok(Math.abs(m1[0] - 1) < 1e-6 && Math.abs(m1[0] * m2[0] - m1[1] * m2[1] - e * e) < 1e-9, JSON.stringify(folds[0].multipliers));
    assert.ok(down.branches[0].points.some((p) => !p.stable), 'round the fold onto the unstable branch');
    const up = continueFrom(e, start, 1.1 * hpd);
    // The period-1 orbit's doubling (the period-2 branch it switches onto may double again).
    const pd = up.bifurcations.filter((b) => b.kind === 'period_doubling' && b.period === 1);
    assert.equal(pd.length, 1, JSON.stringify(up.bifurcations));
    assert.ok(Math.abs(pd[0].value / hpd - 1) < 1e-8, `r ${e}: PD at ${pd[0].value}, closed form ${hpd}`);
    assert.ok(Math.abs(pd[0].multipliers[0][0] + 1) < 1e-6 || Math.abs(pd[0].multipliers[1][0] + 1) < 1e-6);
    // Every point: det DP = r², one impact a period of intensity F T.
    for (const p of up.branches[0].points) {
      const [a, b] = p.multipliers;
      const det = a[1] !== 0 ? a[0] ** 2 + a[1] ** 2 : a[0] * b[0];
      assert.ok(Math.abs(det - e * e) < 1e-9, `det ${det}`);
      assert.equal(p.impacts_per_period, 1);
      assert.ok(Math.abs(p.intensities[0] / (DRAG * T) - 1) < 1e-9);
    }
  }
});

test('a progress callback returning false cancels the continuation with an error', () => {
  const e = 0.65;
  const start = amplitude(1.1);
  const doc = { scenario: scenario(e, start), parameter: 'harmonics[0].amplitude', from: start, to: 3, period: 1, initial: orbit(e, start) };
  assert.throws(() => r.continueOrbits(JSON.stringify(doc), () => false), /continuation/);
  assert.throws(() => r.continueOrbits(JSON.stringify(doc), () => { throw new Error('stop'); }), /the progress callback threw: stop/);
});

test('basins rows merge to the same grid for any split, and a partial grid keeps its rows', () => {
  // Between the fold and the rattle threshold's neighbourhood the bouncing orbit coexists with
  // the idler resting on its flank (Γ = 1.11 here).
  const doc = JSON.stringify({ scenario: scenario(0.65, 2.0), z: { from: 0, to: 0.004, steps: 5 }, z_dot: { from: -0.1, to: 0.1, steps: 4 }, transient: 100, max_period: 4 });
  const v = r.validateBasins(doc);
  assert.equal(v.rows, 4);
  const one = r.mergeBasins(doc, [r.basinsRows(doc, 0, 4, () => true)]);
  const parts = [r.basinsRows(doc, 3, 4, () => true), r.basinsRows(doc, 0, 1, () => true), r.basinsRows(doc, 1, 3, () => true)];
  const split = r.mergeBasins(doc, parts);
  assert.deepEqual(split, one, 'any split gives the same result');
  assert.equal(one.complete, true);
  assert.equal(one.cells.length, 20);
  assert.equal(one.attractors.reduce((n, a) => n + a.cells, 0) + one.not_periodic_cells, 20, 'every cell counted once');
  for (const c of one.cells) assert.ok(c === one.not_periodic_index || one.attractors.some((a) => a.index === c));
  const partial = r.mergeBasins(doc, [parts[1]]);
  assert.equal(partial.pending_cells, 15);
  assert.deepEqual(partial.cells.slice(0, 5).map((c) => c !== null), [true, true, true, true, true]);
  assert.ok(partial.cells.slice(5).every((c) => c === null));
  assert.throws(() => r.mergeBasins(doc, [parts[1], parts[1]]), /chunks\[1\]: holds a row another chunk holds/);
  assert.throws(() => r.basinsRows(doc, 2, 2, () => true), /to_row/);
});
