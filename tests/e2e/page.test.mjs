// End-to-end test of the rattlelab page in the system Chromium (playwright-core, never a
// downloaded browser). Run through tests/e2e/run.sh, which serves www/ and sets:
//   E2E_SERVED_URL  http://127.0.0.1:PORT/   (www/ over http)
//   E2E_FILE_URL    file:///…/dist/rattlelab.html   (the offline bundle)
//   CHROMIUM        the browser binary (default /usr/bin/chromium)
//   E2E_SCREENSHOTS folder for screenshots (default tests/e2e/screenshots)
//
// For both targets: the page opens with Table 1, Run completes and draws a non-blank chart with
// a summary; an invalid backlash is reported next to its field and Run is refused; Cancel stops a
// long run and a new run works afterwards; no console errors; no requests outside the page's own
// files.
import { test, before, after, describe } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = path.dirname(fileURLToPath(import.meta.url));
const shots = process.env.E2E_SCREENSHOTS || path.join(here, 'screenshots');
mkdirSync(shots, { recursive: true });

const targets = [];
if (process.env.E2E_SERVED_URL) {
  const origin = new URL(process.env.E2E_SERVED_URL).origin;
  targets.push({
    name: 'served',
    url: process.env.E2E_SERVED_URL,
    allowed: (u) => u.startsWith(`${origin}/`),
  });
}
if (process.env.E2E_FILE_URL) {
  targets.push({
    name: 'file',
    url: process.env.E2E_FILE_URL,
    allowed: (u) => u.startsWith('file://') || u.startsWith('blob:') || u.startsWith('data:'),
  });
}
if (targets.length === 0) throw new Error('set E2E_SERVED_URL and/or E2E_FILE_URL (see run.sh)');

let browser;
before(async () => {
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: [
      '--no-sandbox',
      '--disable-gpu',
      '--disable-quic',
      '--no-first-run',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
    ],
  });
});
after(async () => {
  await browser?.close();
});

/** Opens the page and records console errors and every request. */
async function open(target) {
  const context = await browser.newContext({ viewport: { width: 1300, height: 900 } });
  const page = await context.newPage();
  const problems = [];
  const requests = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error') problems.push(`console: ${msg.text()}`);
  });
  page.on('pageerror', (err) => problems.push(`page error: ${err.message}`));
  context.on('request', (req) => requests.push(req.url()));
  // Workers' script URLs (blob: in the offline file), checked like requests.
  page.on('worker', (w) => requests.push(w.url()));
  await page.goto(target.url);
  await page.waitForFunction(() => document.getElementById('status').textContent === 'Ready.', null, {
    timeout: 20_000,
  });
  const check = () => {
    assert.deepEqual(problems, [], 'no console errors');
    const foreign = requests.filter((u) => !target.allowed(u));
    assert.deepEqual(foreign, [], 'no requests outside the page itself');
  };
  return { context, page, check, requests };
}

/** Non-background pixels and distinct colours of the chart canvas. */
function canvasStats(page) {
  return page.evaluate(() => {
    const c = document.getElementById('chart');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let drawn = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4) {
      if (d[i + 3] !== 0 && !(d[i] === 255 && d[i + 1] === 255 && d[i + 2] === 255)) drawn++;
      colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
    }
    return { drawn, total: d.length / 4, colours: colours.size };
  });
}

const text = (page, sel) => page.locator(sel).textContent();

for (const target of targets) {
  describe(`page (${target.name})`, () => {
    test('opens with Table 1, runs, draws the chart and the summary', async () => {
      const { context, page, check, requests } = await open(target);
      try {
        assert.equal(await page.locator('#preset').inputValue(), 'table1');
        assert.equal(await page.locator('#driver_radius').inputValue(), '14.15');
        assert.equal(await page.locator('#backlash').inputValue(), '0.3');
        assert.equal(await page.locator('#period').inputValue(), '80');
        assert.equal(await page.locator('#restitution').inputValue(), '0.65');
        assert.equal(await page.locator('#h-order-0').inputValue(), '1');
        assert.ok(await page.locator('#run').isEnabled(), 'Run enabled for a valid scenario');
        assert.equal((await canvasStats(page)).drawn, 0, 'chart blank before the run');

        await page.click('#run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('status').textContent), null, {
          timeout: 30_000,
        });
        const ipp = Number(await text(page, '#sum-ipp'));
        assert.ok(ipp > 1, `impacts per period shown: ${ipp}`);
        assert.match(await text(page, '#sum-max'), /^\d\.\d+(e-\d+)? N·s$/);
        assert.match(await text(page, '#sum-period'), /^(period \d+|period 1 \(periodic\)|not periodic)$/);
        assert.match(await text(page, '#sum-sticks'), /^\d+$/);
        assert.equal(await page.locator('#progress').evaluate((p) => p.value), 1);

        const stats = await canvasStats(page);
        assert.ok(stats.drawn > stats.total / 50, `chart drawn: ${stats.drawn} of ${stats.total} pixels`);
        assert.ok(stats.colours > 10, `several colours: ${stats.colours}`);
        await page.screenshot({ path: path.join(shots, `${target.name}-run.png`), fullPage: true });
        await page.locator('#chart').screenshot({ path: path.join(shots, `${target.name}-chart.png`) });
        if (target.name === 'served') {
          assert.ok(requests.some((u) => u.endsWith('/worker.js')), 'worker loaded from the server');
        } else {
          assert.ok(requests.some((u) => u.startsWith('blob:')), 'worker built from a blob');
        }
        check();
      } finally {
        await context.close();
      }
    });

    test('an invalid backlash is reported next to its field and Run is refused', async () => {
      const { context, page, check } = await open(target);
      try {
        for (const bad of ['-1', '0']) {
          await page.fill('#backlash', bad);
          const msg = await text(page, '#backlash-error');
          assert.equal(msg, 'Backlash must be greater than 0 mm', `message for ${bad}`);
          assert.equal(await page.locator('#backlash').getAttribute('aria-invalid'), 'true');
          assert.ok(await page.locator('#run').isDisabled(), 'Run disabled');
          // Submitting with Enter must not start a run either.
          await page.press('#backlash', 'Enter');
          await page.waitForTimeout(300);
          assert.equal(await text(page, '#sum-ipp'), '–', 'no run happened');
          assert.match(await text(page, '#status'), /Fix the marked field/);
        }
        await page.screenshot({ path: path.join(shots, `${target.name}-invalid.png`), fullPage: true });
        await page.fill('#restitution', '2');
        await page.fill('#backlash', '0.3');
        assert.equal(await text(page, '#backlash-error'), '');
        assert.equal(await text(page, '#restitution-error'), 'Restitution must be between 0 and 1');
        await page.fill('#restitution', '0.65');
        await page.fill('#period', '');
        assert.equal(await text(page, '#period-error'), 'Base period: enter a number');
        await page.fill('#period', '80');
        assert.ok(await page.locator('#run').isEnabled(), 'Run enabled again');
        check();
      } finally {
        await context.close();
      }
    });

    test('Cancel stops a long run and a new run works afterwards', async () => {
      const { context, page, check } = await open(target);
      try {
        await page.fill('#transient_periods', '1000000');
        await page.click('#run');
        await page.waitForFunction(() => document.getElementById('status').textContent === 'Running…');
        assert.ok(await page.locator('#cancel').isEnabled());
        await page.waitForTimeout(300);
        await page.click('#cancel');
        assert.match(await text(page, '#status'), /^Cancelled\./);
        assert.equal(await page.locator('#progress').evaluate((p) => p.value), 0);
        assert.equal(await text(page, '#sum-ipp'), '–', 'the cancelled run reported nothing');
        await page.fill('#transient_periods', '200');
        await page.waitForFunction(() => !document.getElementById('run').disabled, null, { timeout: 20_000 });
        await page.click('#run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('status').textContent), null, {
          timeout: 30_000,
        });
        assert.ok(Number(await text(page, '#sum-ipp')) > 1);
        check();
      } finally {
        await context.close();
      }
    });
  });
}
