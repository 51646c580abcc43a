// Page benchmark (not part of the test run): the wall time of the default Optimisation preset
// (optimize-table2: 10 variables, DE + SA + GA + Kriging loop, 150 true evaluations each,
// 100 + 50 periods per idler run) in headless Chromium, every seed of every algorithm a job on the
// worker pool (at most navigator.hardwareConcurrency workers), as a user pressing Run gets it.
//
//   bash scripts/build-web.sh && node tests/e2e/bench-optimise.mjs [--file] [--seeds N]
//
// Prints the time to the first complete comparison (every algorithm of the first seed) and to all
// seeds, each algorithm's progress row, the page's status line and the statistics table.
import { chromium } from 'playwright-core';
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '../..');
const useFile = process.argv.includes('--file');
const seedsArg = process.argv.indexOf('--seeds');
const seeds = seedsArg > 0 ? Number(process.argv[seedsArg + 1]) : null;

const freePort = () => new Promise((resolve) => {
  const s = createServer();
  s.listen(0, '127.0.0.1', () => {
    const { port } = s.address();
    s.close(() => resolve(port));
  });
});

let server = null;
let url = `file://${root}/dist/rattlelab.html#optimisation`;
if (!useFile) {
  const port = await freePort();
  server = spawn('python3', ['-m', 'http.server', '--bind', '127.0.0.1', '--directory', path.join(root, 'www'), String(port)], { stdio: 'ignore' });
  url = `http://127.0.0.1:${port}/#optimisation`;
  await new Promise((r) => setTimeout(r, 700));
}
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
try {
  const page = await (await browser.newContext({ viewport: { width: 1300, height: 900 } })).newPage();
  await page.goto(url);
  await page.waitForFunction(() => document.getElementById('opt-status')?.textContent === 'Ready.', null, { timeout: 30_000 });
  if (seeds !== null) await page.fill('#opt-seeds', String(seeds));
  await page.waitForFunction(() => !document.getElementById('opt-run').disabled);
  const asked = await page.locator('#opt-seeds').inputValue();
  const started = Date.now();
  await page.click('#opt-run');
  await page.waitForFunction(() => /^(Done|Cancelled)/.test(document.getElementById('opt-status')?.textContent), null, { timeout: 600_000 });
  const ms = Date.now() - started;
  const status = await page.locator('#opt-status').textContent();
  const rows = await page.locator('#opt-progress tr').evaluateAll((trs) => trs.map((tr) => `${tr.querySelector('th').textContent}: ${tr.querySelector('.opt-prog-text').textContent}`));
  const cores = await page.evaluate(() => navigator.hardwareConcurrency);
  const first = Number(await page.locator('#opt-status').getAttribute('data-first-comparison-ms'));
  console.log(`optimize-table2 (4 algorithms × 150 evaluations × ${asked} seeds, ${cores} cores, ${useFile ? 'offline file' : 'served'}): first complete comparison ${(first / 1000).toFixed(1)} s, all seeds ${(ms / 1000).toFixed(1)} s wall`);
  for (const r of rows) console.log(`  ${r}`);
  console.log(`page status: ${status}`);
  console.log(`results: ${await page.locator('#opt-results-note').textContent()}`);
  const stats = await page.locator('#opt-stats-table tbody tr').evaluateAll((trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent).join(' | ')));
  for (const r of stats) console.log(`  statistics: ${r}`);
  const pairs = await page.locator('#opt-stats-pairs').textContent();
  if (pairs) console.log(`  ${pairs}`);
  const shot = process.env.E2E_SCREENSHOTS || path.join(here, 'screenshots');
  await page.screenshot({ path: path.join(shot, `bench-optimise${useFile ? '-file' : ''}.png`), fullPage: true });
} finally {
  await browser.close();
  server?.kill();
}
