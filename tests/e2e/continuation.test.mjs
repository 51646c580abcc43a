// End-to-end test of the Bifurcation tab's periodic orbits (www/panels/orbits.js) in the system
// Chromium, served and offline. A link opens the bouncing ball on a vibrating table (one
// harmonic, a backlash too large for flank 1: the idler under its drag F is a ball under
// g = F/m on a table, Γ = R_d H ω m / F) swept over the amplitude H; "Continue branches" from
// Γ = 1.1 with the closed-form orbit as the starting guess lists a fold and a period doubling at
// the closed forms Γ₁ = π(1 − r)/(1 + r) and Γ_PD² = Γ₁² + (2(1 + r²)/(1 + r)²)² (to 1e-8
// relative), draws the branches over the diagram and the multipliers; the basins run over the
// worker pool and draw; Cancel of a long basins run keeps the rows computed; the CSV exports have
// their columns with units; no console error, no request outside the page. Screenshots at
// 1300 px go to tests/e2e/screenshots/. Run: E2E_TESTS=continuation.test.mjs bash tests/e2e/run.sh
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { targets, openPage, shots, canvasStats as chartStats } from './common.mjs';

const RD = 0.01415;
const MASS = 0.35;
const DRAG = 0.7;
const T = 0.08;
const R = 0.65;
const W = (2 * Math.PI) / T;
const G = DRAG / MASS;
const amplitude = (gamma) => (gamma * G) / (RD * W);
const G1 = (Math.PI * (1 - R)) / (1 + R);
const GPD = Math.hypot(G1, (2 * (1 + R * R)) / (1 + R) ** 2);
const START = amplitude(1.1);

/** The closed-form period-1 orbit's state at the strobe (gap and rate, SI) at amplitude h. */
function orbit(h) {
  const gamma = (RD * h * W) / G;
  const psi = Math.PI - Math.asin((Math.PI * (1 - R)) / ((1 + R) * gamma));
  const tau = T - psi / W;
  const x = -(RD * h / W) * Math.cos(psi) + 0.5 * G * T * tau - 0.5 * G * tau * tau;
  return { z: x + RD * h / W, z_dot: 0.5 * G * T - G * tau };
}

const scenario = {
  pair: { driver_radius: RD, mass: MASS, backlash: 0.008, restitution: R, drag_force: DRAG },
  excitation: { period: T, harmonics: [{ order: 1, amplitude: 2, phase: 0 }] },
};
const state = {
  rattlelab: 'page-state',
  version: 1,
  panel: 'bifurcation',
  state: {
    sweep: { scenario, parameter: 'harmonics[0].amplitude', from: 0.9, to: 2.6, steps: 24, start: 'cold', direction: 'forward', run: { transient_periods: 60, record_periods: 20 } },
    view: { quantity: 'intensity', colouring: 'branch' },
    continuation: { period: 1, start: START, initial: orbit(START) },
    basins: { value: 2, z: { from: 0, to: 0.004, steps: 9 }, z_dot: { from: -0.1, to: 0.1, steps: 8 }, transient: 100, max_period: 4 },
  },
};
const code = `j${Buffer.from(JSON.stringify(state)).toString('base64url')}`;

const text = (page, sel) => page.locator(sel).textContent();
const readAll = async (download) => Buffer.concat(await (await download.createReadStream()).toArray()).toString('utf8');
const waitStatus = (page, id, re, timeout = 60_000) =>
  page.waitForFunction(([id, src]) => new RegExp(src).test(document.getElementById(id)?.textContent), [id, re.source], { timeout });


for (const target of targets) {
  describe(`periodic orbits on the Bifurcation tab (${target.name})`, () => {
    test('continues the bouncing ball through its fold and period doubling, draws multipliers and basins, cancels, exports', async () => {
      const { context, page, check } = await openPage(target, `${target.url}#state=${code}`, {
        ready: (p) => p.waitForFunction(() => document.body.dataset.shellReady === 'true', null, { timeout: 20_000 }),
      });
      try {
        await waitStatus(page, 'bif-status', /^Done/);
        assert.equal(Number(await page.inputValue('#bif-cont-start')), Number(String(+START.toPrecision(10))), 'the link\'s start value');
        assert.ok(await page.locator('#bif-cont-run').isEnabled(), 'Continue enabled');

        // A bad period is named under the form and refuses the run.
        await page.fill('#bif-cont-period', '0');
        assert.match(await text(page, '#bif-cont-error'), /Period n must be/);
        assert.ok(await page.locator('#bif-cont-run').isDisabled());
        await page.fill('#bif-cont-period', '1');
        assert.equal(await text(page, '#bif-cont-error'), '');

        await page.click('#bif-cont-run');
        await waitStatus(page, 'bif-cont-status', /^Done/);
        const rows = await page.locator('#bif-cont-list tbody tr').evaluateAll((trs) => trs.map((tr) => ({ kind: tr.dataset.kind, value: Number(tr.dataset.value), cells: [...tr.cells].map((c) => c.textContent) })));
        const fold = rows.filter((r) => r.kind === 'fold');
        const pd = rows.filter((r) => r.kind === 'period_doubling' && r.cells[2] === '1');
        assert.equal(fold.length, 1, JSON.stringify(rows));
        assert.equal(pd.length, 1, JSON.stringify(rows));
        const [h1, hpd] = [amplitude(G1), amplitude(GPD)];
        assert.ok(Math.abs(fold[0].value / h1 - 1) < 1e-8, `fold at ${fold[0].value}, closed form ${h1}`);
        assert.ok(Math.abs(pd[0].value / hpd - 1) < 1e-8, `PD at ${pd[0].value}, closed form ${hpd}`);
        assert.match(fold[0].cells[0], /^fold/);
        assert.match(fold[0].cells[1], /rad\/s$/, 'the value with its unit');
        assert.match(pd[0].cells[3], /^-1(\.0+)?,/, 'a multiplier at −1');
        // The diagram now carries the branches; the multipliers chart is drawn.
        const m = await chartStats(page, 'bif-mult-chart');
        assert.ok(m.drawn > 0.02 * m.total && m.colours > 10, `multipliers drawn (${m.drawn} px, ${m.colours} colours)`);
        const frames = JSON.parse(await page.locator('#bif-mult-chart').getAttribute('data-frames'));
        assert.deepEqual([frames[0].xLabel, frames[0].yLabel], ['Re μ (–)', 'Im μ (–)']);
        await page.locator('#bif-chart').screenshot({ path: path.join(shots, `${target.name}-continuation-diagram.png`) });
        await page.locator('#bif-orbits').screenshot({ path: path.join(shots, `${target.name}-continuation-list.png`) });
        await page.locator('#bif-mult-chart').screenshot({ path: path.join(shots, `${target.name}-multipliers.png`) });

        const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#bif-cont-csv')]);
        const lines = (await readAll(csv)).trim().split('\n');
        assert.equal(lines[0], 'branch,period n,point,Harmonic 1 amplitude H (rad/s),z (mm),z_dot (mm/s),impacts per period,stable,sticks,mu1 re,mu1 im,mu2 re,mu2 im,|mu1|,impact intensities I (N·s),displacements at impact X (mm)');
        assert.ok(lines.length > 20);
        const [json] = await Promise.all([page.waitForEvent('download'), page.click('#bif-cont-json')]);
        const out = JSON.parse(await readAll(json));
        assert.equal(out.documents.length, 2, 'both ways from the start value');
        assert.equal(out.units.value, 'rad/s');

        // Basins at H = 2 rad/s (Γ = 1.11, between the fold and the doubling) over the pool.
        assert.match(await text(page, '#bif-basins-plan'), /^72 initial states \(9 × 8\)/);
        await page.click('#bif-basins-run');
        await waitStatus(page, 'bif-basins-status', /^Done/);
        const b = await chartStats(page, 'bif-basins-chart');
        assert.ok(b.drawn > 0.1 * b.total, `basins drawn (${b.drawn} px)`);
        assert.match(await text(page, '#bif-basins-summary'), /attractors?: A0: period \d/);
        const bf = JSON.parse(await page.locator('#bif-basins-chart').getAttribute('data-frames'));
        assert.deepEqual([bf[0].xLabel, bf[0].yLabel], ['initial gap z₀ (mm)', 'initial gap rate ż₀ (mm/s)']);
        await page.locator('#bif-basins').screenshot({ path: path.join(shots, `${target.name}-basins.png`) });
        const [bcsv] = await Promise.all([page.waitForEvent('download'), page.click('#bif-basins-csv')]);
        const blines = (await readAll(bcsv)).trim().split('\n');
        assert.equal(blines[0], 'z0 (mm),z0_dot (mm/s),attractor,period n,impacts per period,sticks');
        assert.equal(blines.length, 73);

        // Cancel a long run: the rows computed stay drawn and exportable.
        await page.fill('#bif-basins-z-steps', '41');
        await page.fill('#bif-basins-v-steps', '41');
        await page.fill('#bif-basins-transient', '400');
        await page.click('#bif-basins-run');
        await page.waitForFunction(() => Number(document.getElementById('bif-basins-progress').value) > 0.5, null, { timeout: 120_000 });
        await page.click('#bif-basins-cancel');
        await waitStatus(page, 'bif-basins-status', /^Cancelled/, 5_000);
        const st = await text(page, '#bif-basins-status');
        const kept = Number(/the (\d+) initial states computed stay drawn/.exec(st)?.[1]);
        assert.ok(kept > 0 && kept < 41 * 41, st);
        assert.match(await text(page, '#bif-basins-summary'), new RegExp(`not computed: ${41 * 41 - kept} cells`));
        assert.ok(await page.locator('#bif-basins-csv').isEnabled(), 'the partial grid can be exported');
        await page.locator('#bif-basins').screenshot({ path: path.join(shots, `${target.name}-basins-cancelled.png`) });
        await page.screenshot({ path: path.join(shots, `${target.name}-continuation-page.png`), fullPage: true });
        check();
      } finally {
        await context.close();
      }
    });

    test('the continue-bouncing-ball preset lists its fold and period doubling at the closed forms', async () => {
      // Its own scenario: the closed forms from its numbers.
      const file = path.join(path.dirname(fileURLToPath(import.meta.url)), '..', '..', 'scenarios', 'continue-bouncing-ball.json');
      const c = JSON.parse(readFileSync(file, 'utf8'));
      const { pair, excitation } = c.scenario;
      const e = pair.restitution;
      const w = (2 * Math.PI * excitation.harmonics[0].order) / excitation.period;
      const h = (gamma) => (gamma * pair.drag_force) / (pair.driver_radius * w * pair.mass);
      const g1 = (Math.PI * (1 - e)) / (1 + e);
      const [h1, hpd] = [h(g1), h(Math.hypot(g1, (2 * (1 + e * e)) / (1 + e) ** 2))];
      const { context, page, check } = await openPage(target, `${target.url}#bifurcation`, {
        ready: (p) => p.waitForFunction(() => document.body.dataset.shellReady === 'true', null, { timeout: 20_000 }),
      });
      try {
        await page.selectOption('#bif-cont-preset', 'continue-bouncing-ball');
        assert.match(await text(page, '#bif-notes'), /bouncing-ball limit/, 'the preset\'s notes in the diagram\'s notes box');
        assert.equal(await page.inputValue('#bif-from'), String(Math.min(c.from, c.to)));
        await page.click('#bif-cont-run');
        await waitStatus(page, 'bif-cont-status', /^Done/);
        const rows = await page.locator('#bif-cont-list tbody tr').evaluateAll((trs) => trs.map((tr) => ({ kind: tr.dataset.kind, value: Number(tr.dataset.value), period: tr.cells[2].textContent })));
        const fold = rows.filter((r) => r.kind === 'fold');
        const pd = rows.filter((r) => r.kind === 'period_doubling' && r.period === '1');
        assert.equal(fold.length, 1, JSON.stringify(rows));
        assert.equal(pd.length, 1, JSON.stringify(rows));
        assert.ok(Math.abs(fold[0].value / h1 - 1) < 1e-8, `fold at ${fold[0].value}, closed form ${h1}`);
        assert.ok(Math.abs(pd[0].value / hpd - 1) < 1e-8, `PD at ${pd[0].value}, closed form ${hpd}`);
        // The brute-force diagram under the branches.
        await page.click('#bif-run');
        await waitStatus(page, 'bif-status', /^Done/);
        const d = await chartStats(page, 'bif-chart');
        assert.ok(d.drawn > 0.03 * d.total, 'diagram drawn');
        await page.locator('#panel-bif').screenshot({ path: path.join(shots, `${target.name}-continuation-preset.png`) });
        check();
      } finally {
        await context.close();
      }
    });
  });
}
