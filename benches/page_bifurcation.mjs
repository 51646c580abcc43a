// Page benchmark of the bifurcation diagram, repeated: the wall time of the page's
// `window.rattlelabBifurcation.runDocument(json)` (the worker pool, drawing progressively) in
// headless Chromium, as tests/e2e/bench-bifurcation.mjs measures it once for Table 1, here for
//   - table1:          Table 1, backlash 0.01–0.4 mm, 400 values, cold, 200 + 100 periods (the
//                      document of tests/e2e/bench-bifurcation.mjs), and
//   - sweep-backlash:  the sweep-backlash preset (the same with drag 0.1 N),
// --runs times each on one page (the first run includes the workers' start and compilation):
// the first, best and median wall times. Needs www/pkg from scripts/build-web.sh and
// playwright-core from tests/e2e/node_modules (npm ci there), Chromium at $CHROMIUM or
// /usr/bin/chromium.
//
// Usage: node benches/page_bifurcation.mjs [--runs 3] [--out target/bench-results/page.json]

import { createRequire } from 'node:module';
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const require = createRequire(path.join(root, 'tests/e2e/package.json'));
const { chromium } = require('playwright-core');

const opts = { runs: 3, out: path.join(root, 'target/bench-results/page.json') };
for (let i = 2; i < process.argv.length; i += 2) {
  const key = process.argv[i].replace(/^--/, '');
  if (!(key in opts) || process.argv[i + 1] === undefined) {
    throw new Error(`unknown or incomplete option ${process.argv[i]}`);
  }
  opts[key] = key === 'runs' ? Number(process.argv[i + 1]) : process.argv[i + 1];
}

const DOCS = {
  table1: JSON.stringify({
    scenario: 'table1',
    parameter: 'backlash',
    from: 1e-5,
    to: 4e-4,
    steps: 400,
    start: 'cold',
    direction: 'forward',
    run: { transient_periods: 200, record_periods: 100 },
  }),
  // The page's runDocument reads the top-level `run` (its form fields): the preset's own run
  // settings (200 + 100 periods) are copied there, which leaves the document's meaning unchanged.
  sweep_backlash: (() => {
    const doc = JSON.parse(readFileSync(path.join(root, 'scenarios/sweep-backlash.json'), 'utf8'));
    doc.run = doc.run || { ...doc.scenario.run };
    return JSON.stringify(doc);
  })(),
};

const freePort = () => new Promise((resolve) => {
  const s = createServer();
  s.listen(0, '127.0.0.1', () => {
    const { port } = s.address();
    s.close(() => resolve(port));
  });
});

const port = await freePort();
const server = spawn('python3', ['-m', 'http.server', '--bind', '127.0.0.1', '--directory',
  path.join(root, 'www'), String(port)], { stdio: 'ignore' });
await new Promise((r) => setTimeout(r, 700));
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const result = {};
try {
  const page = await (await browser.newContext({ viewport: { width: 1300, height: 900 } })).newPage();
  await page.goto(`http://127.0.0.1:${port}/#bifurcation`);
  await page.waitForFunction(() => window.rattlelabBifurcation
    && document.getElementById('bif-status').textContent === 'Ready.', null, { timeout: 30_000 });
  await page.click('#tab-bif');
  result.chromium = browser.version();
  for (const [name, doc] of Object.entries(DOCS)) {
    const ms = [];
    let workers = 0;
    let status = '';
    for (let k = 0; k < opts.runs; k++) {
      const r = await page.evaluate((d) => window.rattlelabBifurcation.runDocument(d), doc);
      if (!/^Done/.test(r.status)) throw new Error(`${name}: the sweep did not finish: ${r.status}`);
      ms.push(r.ms);
      workers = r.workers;
      status = r.status;
    }
    const sorted = [...ms].sort((a, b) => a - b);
    result[name] = {
      workers,
      first_s: ms[0] / 1000,
      best_s: sorted[0] / 1000,
      median_s: sorted[Math.floor(sorted.length / 2)] / 1000,
      runs: ms.length,
      status,
    };
    console.log(`page bifurcation ${name}: ${workers} workers, first ${(ms[0] / 1000).toFixed(2)} s, ` +
      `best ${(sorted[0] / 1000).toFixed(2)} s, median ` +
      `${(sorted[Math.floor(sorted.length / 2)] / 1000).toFixed(2)} s (${ms.length} runs); ${status}`);
  }
} finally {
  await browser.close();
  server.kill();
}
mkdirSync(path.dirname(opts.out), { recursive: true });
writeFileSync(opts.out, JSON.stringify(result, null, 2));
console.log(`wrote ${opts.out}`);
