// End-to-end test of the Optimisation tab's sensitivity section (www/panels/sensitivity*.js) in
// the system Chromium, served and offline: on a small problem (two masses, short runs, small
// samples) Run computes in a worker and draws a non-blank index chart, fills the indices table
// (one row per variable, each estimate inside its interval, totals ≥ 0) and the tolerance table
// (initial and best design), exports CSV with units and JSON, a bad field is reported in words and
// refuses Run, and Cancel stops a long run with the previous result kept. Screenshots go to
// tests/e2e/screenshots/. Run: E2E_TESTS=sensitivity.test.mjs bash tests/e2e/run.sh
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { targets, openPage, shots, canvasStats as chartStats } from './common.mjs';

const text = (page, sel) => page.locator(sel).textContent();

async function openOptimisation(page) {
  await page.click('#tab-opt');
  await page.waitForFunction(() => document.getElementById('opt-status')?.textContent === 'Ready.', null, { timeout: 20_000 });
}

/** Masses of stages 1 and 3, 20 + 10 periods: each true evaluation is a few ms. */
async function smallProblem(page) {
  for (const box of await page.locator('#opt-vars input[type="checkbox"]').all()) await box.uncheck();
  for (const p of ['stages[0].mass', 'stages[2].mass']) {
    await page.locator(`tr[data-parameter="${p}"] input[type="checkbox"]`).check();
  }
  await page.fill('#opt-budget', '12');
  await page.fill('#opt-transient', '20');
  await page.fill('#opt-record', '10');
  await page.fill('#sens-points', '12');
  await page.fill('#sens-samples', '256');
  await page.fill('#sens-bootstrap', '40');
  await page.fill('#sens-confirm', '3');
}


const readAll = async (download) => Buffer.concat(await (await download.createReadStream()).toArray()).toString('utf8');

for (const target of targets) {
  describe(`sensitivity section (${target.name})`, () => {
    test('runs, draws, tabulates, exports, refuses bad input and cancels', async () => {
      const { context, page, check } = await openPage(target, target.url);
      try {
        await openOptimisation(page);
        await smallProblem(page);
        assert.ok(await page.locator('#sens-run').isEnabled(), 'Run enabled for the small problem');
        assert.match(await text(page, '#sens-plan'), /^20 true evaluations \(12 for the model, 2 nominal, 6 confirming\) and 1024 on the model/);
        // A bad field: the message names it in words, Run is refused.
        await page.fill('#sens-samples', '10');
        assert.match(await text(page, '#sens-form-error'), /sensitivity\.samples|Sobol|64/);
        assert.ok(await page.locator('#sens-run').isDisabled(), 'Run refused while a field is invalid');
        await page.fill('#sens-samples', '256');
        assert.equal(await text(page, '#sens-form-error'), '');

        await page.click('#sens-run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('sens-status')?.textContent), null, { timeout: 60_000 });
        const s = await chartStats(page, 'opt-sens');
        assert.ok(s.drawn > 0.03 * s.total && s.colours > 8, `chart drawn (${s.drawn} of ${s.total} px, ${s.colours} colours)`);
        const rows = await page.locator('#sens-indices tbody tr').evaluateAll((trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
        assert.deepEqual(rows.map((r) => r[1]), ['m1', 'm3'], 'one row per variable, short names');
        for (const r of rows) {
          const [lo, hi] = r[3].split(' … ').map(Number);
          assert.ok(lo <= Number(r[2]) + 1e-3 && Number(r[2]) <= hi + 1e-3, `S inside its interval: ${r}`);
          assert.ok(Number(r[4]) >= 0, `ST ≥ 0: ${r}`);
        }
        const designs = await page.locator('#sens-tolerances tbody tr td:first-child').allTextContents();
        assert.equal(designs.length, 2);
        assert.match(designs[0], /^initial/);
        assert.match(designs[1], /^best/);
        assert.match(await text(page, '#sens-summary'), /leave-one-out RMSE [\d.]+ dB/);
        await page.locator('#sens-section').screenshot({ path: path.join(shots, `${target.name}-sensitivity.png`) });

        const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#sens-csv')]);
        assert.equal(csv.suggestedFilename(), 'sensitivity-indices.csv');
        const lines = (await readAll(csv)).trim().split('\n');
        assert.equal(lines[0], 'variable,unit,first_order (-),first_order_low (-),first_order_high (-),total (-),total_low (-),total_high (-)');
        assert.equal(lines.length, 3);
        assert.match(lines[1], /^stages\[0\]\.mass,kg,/);
        const [json] = await Promise.all([page.waitForEvent('download'), page.click('#sens-json')]);
        const out = JSON.parse(await readAll(json));
        assert.equal(out.result.first_order.length, 2);
        assert.equal(out.document.sensitivity.points, 12);

        // Cancel: a long run (the default sample sizes) stops; the result above stays.
        for (const id of ['#sens-points', '#sens-samples', '#sens-bootstrap', '#sens-confirm']) await page.fill(id, '');
        await page.fill('#sens-points', '200');
        await page.click('#sens-run');
        await page.waitForFunction(() => /^Running/.test(document.getElementById('sens-status')?.textContent));
        await page.click('#sens-cancel');
        assert.match(await text(page, '#sens-status'), /^Cancelled; the previous result is still shown/);
        assert.equal(await page.locator('#sens-indices tbody tr').count(), 2);
        assert.ok(await page.locator('#sens-run').isEnabled(), 'Run enabled after Cancel');
        check();
      } finally {
        await context.close();
      }
    });
  });
}
