// Page benchmark (not part of the test run): the wall time of a bifurcation diagram in headless
// Chromium with the page's worker pool — 400 backlash values × (200 transient + 100 recorded)
// periods on the Table 1 preset, cold starts, drawn progressively as on the page.
//
//   bash scripts/build-web.sh && node tests/e2e/bench-bifurcation.mjs [--file]
//
// Serves www/ on a free 127.0.0.1 port (or opens dist/rattlelab.html with --file) and prints the
// wall time of the first run on that fresh page (Run to the diagram done, the workers' start-up
// included where it was not over yet), the time from the navigation to the page being ready and
// to the diagram done, the workers used (navigator.hardwareConcurrency) and the page's status line.
import { chromium } from 'playwright-core';
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '../..');
const useFile = process.argv.includes('--file');

const SWEEP = {
  scenario: 'table1',
  parameter: 'backlash',
  from: 1e-5,
  to: 4e-4,
  steps: 400,
  start: 'cold',
  direction: 'forward',
  run: { transient_periods: 200, record_periods: 100 },
};

const freePort = () => new Promise((resolve) => {
  const s = createServer();
  s.listen(0, '127.0.0.1', () => {
    const { port } = s.address();
    s.close(() => resolve(port));
  });
});

let server = null;
let url = `file://${root}/dist/rattlelab.html`;
if (!useFile) {
  const port = await freePort();
  server = spawn('python3', ['-m', 'http.server', '--bind', '127.0.0.1', '--directory', path.join(root, 'www'), String(port)], { stdio: 'ignore' });
  url = `http://127.0.0.1:${port}/#bifurcation`;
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
  await page.waitForFunction(() => window.rattlelabBifurcation && document.getElementById('bif-status')?.textContent === 'Ready.', null, { timeout: 30_000 });
  await page.click('#tab-bif');
  const r = await page.evaluate(async (doc) => {
    const ready = performance.now(); // since the navigation started
    const out = await window.rattlelabBifurcation.runDocument(JSON.stringify(doc));
    return { ...out, ready, end: performance.now() };
  }, SWEEP);
  if (!/^Done/.test(r.status)) throw new Error(`the sweep did not finish: ${r.status}`);
  console.log(`bifurcation 400 values × (200 + 100) periods, Table 1, cold, ${r.workers} workers (${useFile ? 'offline file' : 'served'}): ${(r.ms / 1000).toFixed(2)} s wall, the first run on a fresh page`);
  console.log(`navigation → page ready ${(r.ready / 1000).toFixed(2)} s, → diagram done ${(r.end / 1000).toFixed(2)} s`);
  console.log(`page status: ${r.status}`);
} finally {
  await browser.close();
  server?.kill();
}
