// End-to-end test of the printable report (www/lib/report.js) in the system Chromium, served and
// offline: after a run with design A pinned, "Report" opens a self-contained HTML document in a
// new window and downloads the same file; it holds every chart the panel declares as SVG (one
// <svg> per chart, each with both designs' legend), the normalised scenario and the pinned
// design, the difference table and the metrics, the date and the version the page's footer
// shows, and a print stylesheet; the window renders it with its stylesheet and loads nothing; the
// gearbox panel's report holds its chart, its preset's assumptions and its levels table. No
// console error and no request outside the page. Screenshots go to tests/e2e/screenshots/.
// Run: E2E_TESTS=report.test.mjs bash tests/e2e/run.sh
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { readFileSync } from 'node:fs';
import { targets, openPage, shots } from './common.mjs';

const open = (target, url = target.url) => openPage(target, url, {
  ready: (p) => p.waitForFunction(() => document.body.dataset.shellReady === 'true' && document.getElementById('status')?.textContent === 'Ready.', null, { timeout: 30_000 }),
});

/** Clicks Report: the downloaded file's text and the window it opened. */
async function report(context, page) {
  const [dl, win] = await Promise.all([page.waitForEvent('download'), context.waitForEvent('page'), page.click('#report')]);
  const text = readFileSync(await dl.path(), 'utf8');
  await win.waitForLoadState();
  return { name: dl.suggestedFilename(), text, win };
}

/** How many charts a panel declares (www/panels.js), read from its canvases' export buttons. */
const chartCount = (page, panelId) => page.$$eval(`#panel-${panelId} [data-export$="-svg"]`, (b) => b.length);

for (const target of targets) {
  describe(`printable report (${target.name})`, () => {
    test('single pair with A pinned: every chart as SVG, the scenario, the tables, date and version', async () => {
      const { context, page, check, requests } = await open(target);
      try {
        await page.click('#run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('status')?.textContent), null, { timeout: 60_000 });
        await page.click('#single-pin-a');
        await page.fill('#backlash', '0.1');
        await page.click('#run');
        await page.waitForFunction(() => /A and B compared/.test(document.getElementById('status')?.textContent), null, { timeout: 120_000 });
        const version = (await page.textContent('#page-version')).match(/rattlelab (\S+?)\.?$/)[1];
        assert.match(version, /^\d+\.\d+\.\d+/);

        const { name, text, win } = await report(context, page);
        assert.equal(name, 'rattlelab-report-single.html');
        const charts = await chartCount(page, 'single');
        assert.equal(charts, 4, 'the single-pair panel declares four charts');
        assert.equal(text.match(/<svg\b/g).length, charts, 'one <svg> per chart of the panel');
        const svgs = text.split('<svg').slice(1).map((t) => t.slice(0, t.indexOf('</svg>')));
        svgs.forEach((t, k) => {
          assert.match(t, /A: Table 1/, `chart ${k + 1}: its legend names design A`);
          assert.match(t, /B: the form/, `chart ${k + 1}: its legend names design B`);
        });
        assert.match(text, /&quot;backlash&quot;: 0\.0001/, 'the scenario of the form (normalised JSON)');
        assert.match(text, /&quot;mass&quot;: 0\.35/, 'normalised: the mass, not the inertia of the preset');
        assert.match(text, /Design A \(pinned\): Table 1/, 'the pinned design');
        assert.match(text, /Rattle metrics/);
        assert.match(text, /Difference table of designs A and B/);
        assert.match(text, new RegExp(`rattlelab ${version.replace(/\./g, '\\.')}`), 'the version');
        assert.match(text, new RegExp(`<time datetime="${new Date().toISOString().slice(0, 10)}`), 'the date');
        assert.match(text, /@media print/, 'a print stylesheet');
        assert.ok(!/<script/i.test(text), 'no script in the report');

        // The window shows it with its own stylesheet (figures lose the browser's 40 px margin).
        assert.equal(await win.$$eval('svg', (s) => s.length), charts);
        assert.equal(await win.$eval('figure', (f) => getComputedStyle(f).marginLeft), '0px', 'the report stylesheet applies');
        await win.setViewportSize({ width: 1000, height: 1400 });
        await win.screenshot({ path: path.join(shots, `report-single-${target.name}.png`), fullPage: true });
        await win.emulateMedia({ media: 'print' });
        await win.screenshot({ path: path.join(shots, `report-single-print-${target.name}.png`) });
        await win.close();
        assert.deepEqual(requests.filter((u) => !target.allowed(u)), [], 'the report window loads nothing');
        check();
      } finally {
        await context.close();
      }
    });

    test('gearbox: its chart, its preset\'s assumptions and its levels table', async () => {
      const { context, page, check } = await open(target, `${target.url}#gearbox`);
      try {
        await page.waitForFunction(() => document.getElementById('gb-status')?.textContent === 'Ready.', null, { timeout: 30_000 });
        await page.click('#gb-run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('gb-status')?.textContent), null, { timeout: 120_000 });
        const { name, text, win } = await report(context, page);
        assert.equal(name, 'rattlelab-report-gearbox.html');
        const charts = await chartCount(page, 'gearbox');
        assert.equal(text.match(/<svg\b/g).length, charts, 'one <svg> per chart of the panel');
        assert.match(text, /Paper Table 2, five forward speeds/, 'the preset\'s assumptions');
        assert.match(text, /Gearbox results per working speed/, 'the levels table');
        assert.match(text, /&quot;ratios&quot;/, 'the normalised gearbox (derived ratios)');
        await win.close();
        check();
      } finally {
        await context.close();
      }
    });
  });
}
