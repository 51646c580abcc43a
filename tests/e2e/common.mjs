// Shared by the e2e test files: the targets from the environment (run.sh sets them), the
// system Chromium, and a page that records console errors and every request.
import { before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = path.dirname(fileURLToPath(import.meta.url));
/** Folder for screenshots (E2E_SCREENSHOTS, default tests/e2e/screenshots). */
export const shots = process.env.E2E_SCREENSHOTS || path.join(here, 'screenshots');
mkdirSync(shots, { recursive: true });

/** The served page and the offline file, each with the URLs its requests may go to. */
export const targets = [];
if (process.env.E2E_SERVED_URL) {
  const origin = new URL(process.env.E2E_SERVED_URL).origin;
  targets.push({ name: 'served', url: process.env.E2E_SERVED_URL, allowed: (u) => u.startsWith(`${origin}/`) || u.startsWith('blob:') });
}
if (process.env.E2E_FILE_URL) {
  targets.push({ name: 'file', url: process.env.E2E_FILE_URL, allowed: (u) => u.startsWith('file://') || u.startsWith('blob:') || u.startsWith('data:') });
}
if (targets.length === 0) throw new Error('set E2E_SERVED_URL and/or E2E_FILE_URL (see run.sh)');

let browser;
before(async () => {
  // Debian's Chromium, never a downloaded one; the flags keep it off this machine's closed network.
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
});
after(async () => {
  await browser?.close();
});

/**
 * A new browser context and page at `url`, recording console errors and every request (workers'
 * script URLs too: blob: in the offline file). `ready` is awaited with the page once loaded.
 * Returns { context, page, check, problems, requests }; check() asserts no console error and no
 * request outside the target's own files.
 */
export async function openPage(target, url, { scale = 1, ready = null } = {}) {
  const context = await browser.newContext({ viewport: { width: 1300, height: 900 }, deviceScaleFactor: scale, acceptDownloads: true });
  const page = await context.newPage();
  const problems = [];
  const requests = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error') problems.push(`console: ${msg.text()}`);
  });
  page.on('pageerror', (err) => problems.push(`page error: ${err.message}`));
  context.on('request', (req) => requests.push(req.url()));
  page.on('worker', (w) => requests.push(w.url()));
  await page.goto(url);
  if (ready) await ready(page);
  const check = () => {
    assert.deepEqual(problems, [], 'no console errors');
    assert.deepEqual(requests.filter((u) => !target.allowed(u)), [], 'no requests outside the page itself');
  };
  return { context, page, check, problems, requests };
}

/** Non-background (not transparent, not white) pixels, all pixels and distinct colours of the
 * canvas with element id `id`. */
export function canvasStats(page, id = 'chart') {
  return page.evaluate((id) => {
    const c = document.getElementById(id);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let drawn = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4) {
      if (d[i + 3] !== 0 && !(d[i] === 255 && d[i + 1] === 255 && d[i + 2] === 255)) drawn++;
      colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
    }
    return { drawn, total: d.length / 4, colours: colours.size };
  }, id);
}
