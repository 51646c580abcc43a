// End-to-end test of the spectrum's window function (issue 17.7; www/panels/single.js, the
// Window select of the Spectrum heading) in the system Chromium, served and offline. After a
// Table 1 run, choosing Hann computes only the spectra again: the time response stays as drawn,
// the spectrum chart's pixels change, and the spectra the page shows (its Results (JSON) export)
// are exactly the core's `spectrum(json, signal, null, 512, 8, "hann")` of the same scenario in the
// same page; going back to Rectangular redraws the run's own spectrum at once. The window is kept
// in the link and comes back with it. No request leaves the page. Screenshots of the spectrum
// under each window at 360 and 1300 px go to tests/e2e/screenshots/.
// Run: E2E_TESTS=spectrum-window.test.mjs bash tests/e2e/run.sh
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { targets, openPage, shots } from './common.mjs';

const text = (page, sel) => page.locator(sel).textContent();

const open = (target, url = target.url) =>
  openPage(target, url, {
    ready: (page) => page.waitForFunction(() => /^(Ready\.|Done)/.test(document.getElementById('status')?.textContent ?? ''), null, { timeout: 30_000 }),
  });

const done = (page, pattern) =>
  page.waitForFunction((src) => new RegExp(src).test(document.getElementById('status')?.textContent ?? ''), pattern.source, { timeout: 60_000 });

async function run(page) {
  await page.click('#run');
  await done(page, /^Done in/);
}

/** A hash of a canvas's pixels. */
function canvasHash(page, id) {
  return page.evaluate((id) => {
    const c = /** @type {HTMLCanvasElement} */ (document.getElementById(id));
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let h = 2166136261;
    for (let i = 0; i < d.length; i++) h = Math.imul(h ^ d[i], 16777619) >>> 0;
    return h;
  }, id);
}

/** The page's Results (JSON) export, parsed. */
async function resultJson(page) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#single-json')]);
  const file = path.join(os.tmpdir(), `rattlelab-e2e-${process.pid}-${Date.now()}-${download.suggestedFilename()}`);
  await download.saveAs(file);
  return JSON.parse(readFileSync(file, 'utf8'));
}

/** The core's spectra of the scenario the page ran, with `window`, computed in the page. */
function coreSpectra(page, json, window) {
  return page.evaluate(([j, w]) => {
    const one = (/** @type {string} */ signal) => {
      // @ts-ignore: the glue's exports, as the page loads them
      const s = rattlelabWasm.spectrum(j, signal, null, 512, 8, w);
      return { window: s.window, amplitude: Array.from(s.amplitude), frequencyHz: Array.from(s.frequencyHz), peaks: s.peaks, normalisation: s.normalisation };
    };
    return { displacement: one('displacement'), velocity: one('velocity') };
  }, [json, window]);
}

/** Screenshots of the spectrum panel at 360 and 1300 px for `name`. */
async function shoot(page, target, name) {
  for (const width of [1300, 360]) {
    await page.setViewportSize({ width, height: 900 });
    await page.waitForTimeout(400); // the resize redraw (150 ms debounce)
    await page.locator('.chart-panel', { has: page.locator('#spectrum-chart') }).screenshot({ path: path.join(shots, `spectrum-window-${name}-${width}-${target.name}.png`) });
  }
  await page.setViewportSize({ width: 1300, height: 900 });
  await page.waitForTimeout(400);
}

for (const target of targets) {
  describe(`spectrum window (${target.name})`, () => {
    test('Hann recomputes only the spectra, changes the chart and shows the core\'s values; the window survives a link', async () => {
      const { context, page, check } = await open(target);
      let link;
      try {
        assert.equal(await page.locator('#spectrum-window').inputValue(), 'rectangular', 'the default');
        const options = await page.$$eval('#spectrum-window option', (os) => os.map((o) => [o.value, o.textContent]));
        assert.deepEqual(options, [['rectangular', 'Rectangular'], ['hann', 'Hann'], ['flat_top', 'Flat-top']]);
        await run(page);
        const json = /** @type {string} */ (await text(page, '#scenario-json'));
        const rect = await canvasHash(page, 'spectrum-chart');
        const series = await canvasHash(page, 'chart');
        const before = await resultJson(page);
        assert.equal(before.spectra.displacement.window, 'rectangular');
        await shoot(page, target, 'rectangular');

        await page.selectOption('#spectrum-window', 'hann');
        await done(page, /^Done: the hann spectra/);
        const hann = await canvasHash(page, 'spectrum-chart');
        assert.notEqual(hann, rect, 'the spectrum chart changed');
        assert.equal(await canvasHash(page, 'chart'), series, 'the time response is the same drawing');
        const shown = await resultJson(page);
        const core = await coreSpectra(page, json, 'hann');
        for (const signal of ['displacement', 'velocity']) {
          const s = shown.spectra[signal];
          assert.equal(s.window, 'hann', `${signal}: the window shown`);
          assert.deepEqual(s.amplitude, core[signal].amplitude, `${signal}: the amplitudes are the core's`);
          assert.deepEqual(s.frequencyHz, core[signal].frequencyHz);
          assert.deepEqual(s.peaks, core[signal].peaks);
          assert.equal(s.normalisation, core[signal].normalisation);
          assert.notDeepEqual(s.amplitude, before.spectra[signal].amplitude, `${signal}: not the rectangular spectrum`);
        }
        // The series and metrics are the run's: only the spectra were computed again.
        assert.deepEqual(shown.series, before.series);
        assert.deepEqual(shown.metrics, before.metrics);
        // The peaks table shows the Hann lines (4 digits, mm) and the note its normalisation.
        const first = await page.$$eval('#peaks tr:first-child td', (tds) => tds.map((td) => td.textContent));
        assert.equal(first[3], (core.displacement.peaks[0].amplitude * 1e3).toPrecision(4));
        assert.match(await text(page, '#spectrum-note'), /Hann window, amplitude-corrected/);
        await shoot(page, target, 'hann');

        // Back to rectangular: the run's own spectrum, drawn at once (no job: the status stays).
        await page.selectOption('#spectrum-window', 'rectangular');
        await page.waitForFunction((h) => {
          const c = /** @type {HTMLCanvasElement} */ (document.getElementById('spectrum-chart'));
          const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
          let x = 2166136261;
          for (let i = 0; i < d.length; i++) x = Math.imul(x ^ d[i], 16777619) >>> 0;
          return x === h;
        }, rect, { timeout: 10_000 });
        assert.match(await text(page, '#status'), /^Done: the hann spectra/, 'nothing ran');

        // Flat-top, then the link: it opens with the flat-top window and runs with it.
        await page.selectOption('#spectrum-window', 'flat_top');
        await done(page, /^Done: the flat-top spectra/);
        await shoot(page, target, 'flat_top');
        await page.selectOption('#spectrum-scale', 'db');
        await shoot(page, target, 'flat_top-db');
        await page.click('#copy-link');
        link = page.url();
        assert.match(link, /#state=/);
        check();
      } finally {
        await context.close();
      }

      const b = await open(target, link);
      try {
        await done(b.page, /^Done in/);
        assert.equal(await b.page.locator('#spectrum-window').inputValue(), 'flat_top', 'the window after the link');
        assert.equal(await b.page.locator('#spectrum-scale').inputValue(), 'db', 'the axis after the link');
        const json = /** @type {string} */ (await text(b.page, '#scenario-json'));
        const shown = await resultJson(b.page);
        const core = await coreSpectra(b.page, json, 'flat_top');
        assert.equal(shown.spectra.displacement.window, 'flat_top');
        assert.deepEqual(shown.spectra.displacement.amplitude, core.displacement.amplitude, 'the run itself used the window');
        b.check();
      } finally {
        await b.context.close();
      }
    });
  });
}
