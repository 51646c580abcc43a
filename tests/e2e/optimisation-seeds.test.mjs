// The Optimisation tab over seeds (docs/web.md, "Optimisation"): a small problem (2 variables,
// budget 12, 20 + 10 periods, DE + SA + GA) with 3 seeds runs 9 jobs on the worker pool, shows the
// first seed's comparison, then the median / interquartile band chart and the table of
// median [Q1, Q3] per algorithm from all three seeds, and exports them; Cancel during a longer
// run keeps the seeds that finished.
//
//   E2E_TESTS=optimisation-seeds.test.mjs bash tests/e2e/run.sh
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { openPage, shots, targets } from './common.mjs';

const open = (target) =>
  openPage(target, target.url, {
    ready: (page) => page.waitForFunction(() => document.getElementById('status')?.textContent === 'Ready.', null, { timeout: 20_000 }),
  });

const text = (page, sel) => page.locator(sel).textContent();

/** Non-background pixels of a canvas. */
const drawn = (page, id) => page.evaluate((id) => {
  const c = document.getElementById(id);
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let i = 0; i < d.length; i += 4) if (d[i + 3] !== 0 && !(d[i] === 255 && d[i + 1] === 255 && d[i + 2] === 255)) n++;
  return n;
}, id);

const downloaded = async (page, button) => {
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), page.click(button)]);
  return (await download.createReadStream()).toArray().then((c) => Buffer.concat(c).toString('utf8'));
};

/** The tab with a small problem: 2 masses, DE + SA + GA, `budget`, 20 + 10 periods, `seeds`. */
async function smallProblem(page, budget, seeds) {
  await page.click('#tab-opt');
  await page.waitForFunction(() => document.getElementById('opt-status')?.textContent === 'Ready.', null, { timeout: 20_000 });
  for (const box of await page.locator('#opt-vars input[type="checkbox"]').all()) await box.uncheck();
  for (const p of ['stages[0].mass', 'stages[2].mass']) await page.locator(`tr[data-parameter="${p}"] input[type="checkbox"]`).check();
  await page.locator('#opt-alg-sbo').uncheck();
  await page.fill('#opt-budget', String(budget));
  await page.fill('#opt-transient', '20');
  await page.fill('#opt-record', '10');
  await page.fill('#opt-seeds', String(seeds));
  assert.ok(await page.locator('#opt-run').isEnabled(), 'Run enabled');
}

for (const target of targets) {
  describe(`optimisation over seeds (${target.name})`, () => {
    test('3 seeds: first comparison, then the band chart, the median table, wins and exports', async () => {
      const { context, page, check } = await open(target);
      try {
        await smallProblem(page, 12, 3);
        assert.match(await text(page, '#opt-plan'), /× 3 seeds: 9 jobs/);
        // Seeds below 1 are refused, naming the field.
        await page.fill('#opt-seeds', '0');
        assert.match(await text(page, '#opt-seeds-error'), /1/);
        await page.fill('#opt-seeds', '3');
        await page.click('#opt-run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('opt-status')?.textContent), null, { timeout: 120_000 });
        const status = await text(page, '#opt-status');
        assert.match(status, /3 of 3 algorithms/);
        assert.match(status, /9 of 9 seed runs finished \(3 algorithms × 3 seeds\)/);
        assert.ok(Number(await page.locator('#opt-status').getAttribute('data-first-comparison-ms')) > 0, 'time to the first comparison recorded');
        // The first seed's comparison: one row per algorithm plus the initial design.
        assert.equal(await page.locator('#opt-results tbody tr').count(), 4);
        // The statistics: every algorithm over 3 seeds, q1 ≤ median ≤ q3.
        const rows = await page.locator('#opt-stats-table tbody tr').evaluateAll((trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent)));
        assert.deepEqual(rows.map((r) => r[0]), ['DE', 'SA', 'GA']);
        for (const r of rows) {
          assert.equal(r[1], '3');
          // A quantile that leans on a seed without a feasible design is null, shown "–"
          // (docs/model.md, statistics over seeds); the ones shown are ordered.
          const [med, q1, q3] = [r[2], r[3], r[4]].map((c) => (c === '–' ? null : Number(c)));
          assert.ok(med !== null || q3 === null, `a median without its Q3: ${r.join(' ')}`);
          for (const [lo, hi] of [[q1, med], [med, q3], [q1, q3]]) if (lo !== null && hi !== null) assert.ok(lo <= hi, r.join(' '));
        }
        assert.match(await text(page, '#opt-stats-pairs'), /DE lower than SA in \d of 3 seeds/);
        assert.ok(await page.locator('#opt-stats-placeholder').isHidden(), 'band chart shown');
        assert.ok((await drawn(page, 'opt-stats')) > 1000, 'band chart drawn');
        await page.locator('#opt-stats-panel').screenshot({ path: path.join(shots, `${target.name}-optimisation-seeds.png`) });
        // The chart's own SVG export: axes with units and the legend of final medians.
        const svg = await downloaded(page, '[data-export="opt-stats-svg"]');
        assert.ok(svg.includes('best Y_r so far (dB)') && svg.includes('true evaluations of Y_r') && svg.includes('n = 3 seeds'), 'statistics SVG');
        const csv = (await downloaded(page, '#opt-stats-csv')).trim().split('\n');
        assert.ok(csv[0].startsWith('algorithm,true evaluations (-),seeds (-),median best Y_r (dB)'), csv[0]);
        // 12 grid counts and a final row per algorithm.
        assert.equal(csv.length, 1 + 3 * 13);
        const json = JSON.parse(await downloaded(page, '#opt-stats-json'));
        assert.deepEqual(json.statistics.seeds, [1, 2, 3]);
        assert.equal(json.seed_runs.length, 9);
        assert.match(json.initial_points, /^shared/);
        check();
      } finally {
        await context.close();
      }
    });

    test('Cancel keeps the seeds that finished', async () => {
      const { context, page, check } = await open(target);
      try {
        await smallProblem(page, 40, 200);
        await page.click('#opt-run');
        // Wait for at least two finished seed runs of some algorithm, then cancel.
        await page.waitForFunction(() => [...document.querySelectorAll('#opt-stats-table tbody tr td:nth-child(2)')].some((td) => parseInt(td.textContent, 10) >= 2), null, { timeout: 120_000 });
        await page.click('#opt-cancel');
        await page.waitForFunction(() => /^Cancelled/.test(document.getElementById('opt-status')?.textContent), null, { timeout: 10_000 });
        const status = await text(page, '#opt-status');
        const m = /(\d+) of 600 seed runs finished/.exec(status);
        assert.ok(m && Number(m[1]) >= 2 && Number(m[1]) < 600, status);
        assert.ok(await page.locator('#opt-stats-placeholder').isHidden(), 'band chart kept');
        assert.ok(await page.locator('#opt-run').isEnabled());
        check();
      } finally {
        await context.close();
      }
    });
  });
}
