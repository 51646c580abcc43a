// Page benchmark (not part of the test run): the wall time of a bifurcation diagram in headless
// Chromium with the page's worker pool — 400 backlash values × (200 transient + 100 recorded)
// periods on the Table 1 preset, cold starts, drawn progressively as on the page.
//
//   bash scripts/build-web.sh && node tests/e2e/bench-bifurcation.mjs [--file] [--trace out.json]
//
// Serves www/ on a free 127.0.0.1 port (or opens dist/rattlelab.html with --file) and prints the
// wall time of the first run on that fresh page (Run to the diagram done, the workers' start-up
// included where it was not over yet), the time from the navigation to the page being ready and
// to the diagram done, the workers used (navigator.hardwareConcurrency) and the page's status line;
// then where the run's time went, from the panel's performance marks: Run → the first points
// (worker start-up where it was not over, and the first chunk), → the last points, the final full
// drawing, → done. `--trace FILE` also writes a Chromium performance trace of the whole load and
// run (devtools.timeline, every thread: open it in chrome://tracing or the Performance panel).
import { chromium } from 'playwright-core';
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '../..');
const useFile = process.argv.includes('--file');
const traceAt = process.argv.indexOf('--trace');
const traceFile = traceAt > 0 ? process.argv[traceAt + 1] : null;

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
  const context = await browser.newContext({ viewport: { width: 1300, height: 900 } });
  const page = await context.newPage();
  let stopTrace = null;
  if (traceFile) {
    const cdp = await context.newCDPSession(page);
    const events = [];
    cdp.on('Tracing.dataCollected', (d) => { for (const e of d.value) events.push(e); });
    const complete = new Promise((resolve) => cdp.on('Tracing.tracingComplete', resolve));
    await cdp.send('Tracing.start', { categories: 'devtools.timeline,disabled-by-default-devtools.timeline,blink.user_timing,v8.wasm,disabled-by-default-v8.wasm.detailed', transferMode: 'ReportEvents' });
    stopTrace = async () => {
      await cdp.send('Tracing.end');
      await complete;
      (await import('node:fs')).writeFileSync(traceFile, JSON.stringify({ traceEvents: events }));
    };
  }
  await page.goto(url);
  await page.waitForFunction(() => window.rattlelabBifurcation && document.getElementById('bif-status')?.textContent === 'Ready.', null, { timeout: 30_000 });
  await page.click('#tab-bif');
  const r = await page.evaluate(async (doc) => {
    const ready = performance.now(); // since the navigation started
    const out = await window.rattlelabBifurcation.runDocument(JSON.stringify(doc));
    const mark = (name) => performance.getEntriesByName(name).at(-1)?.startTime ?? NaN;
    const run = mark('rattlelab-bif-run');
    const phases = {
      first: mark('rattlelab-bif-first-points') - run,
      last: mark('rattlelab-bif-last-points') - run,
      draw: mark('rattlelab-full-draw-end') - mark('rattlelab-full-draw-start'),
      done: mark('rattlelab-full-draw-end') - run,
    };
    return { ...out, ready, end: performance.now(), phases };
  }, SWEEP);
  await stopTrace?.();
  if (!/^Done/.test(r.status)) throw new Error(`the sweep did not finish: ${r.status}`);
  console.log(`bifurcation 400 values × (200 + 100) periods, Table 1, cold, ${r.workers} workers (${useFile ? 'offline file' : 'served'}): ${(r.ms / 1000).toFixed(2)} s wall, the first run on a fresh page`);
  console.log(`navigation → page ready ${(r.ready / 1000).toFixed(2)} s, → diagram done ${(r.end / 1000).toFixed(2)} s`);
  console.log(`page status: ${r.status}`);
  const p = r.phases;
  console.log(`Run → first points ${p.first.toFixed(0)} ms, → last points ${p.last.toFixed(0)} ms; final full drawing ${p.draw.toFixed(0)} ms (→ drawn ${p.done.toFixed(0)} ms)`);
  if (traceFile) console.log(`trace: ${traceFile}`);
} finally {
  await browser.close();
  server?.kill();
}
