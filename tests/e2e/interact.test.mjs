// End-to-end tests of reading charts and trusting the state shown (issue 17, items 6 and 7), for
// the served page and the offline file (tests/e2e/run.sh; E2E_TESTS=interact.test.mjs):
// zoom on each chart changes its frame to the box dragged (rounded to what a pixel resolves) and
// double-click brings the whole data back; keys and Ctrl+wheel zoom and pan; the hover read-out
// sits next to the cursor; results are marked stale after an edit and cleared by Run; switching
// tabs clears the header's messages and link; a clicked gearbox idler lands in Single pair with
// that idler's scenario and its run's results; the PNG export at 300 dpi has the expected pixel
// size, its dpi and a caption naming the scenario; exact values survive a link and Save state
// while the fields show 6 digits. Every test fails on a console error or a foreign request.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { inflateRawSync } from 'node:zlib';
import path from 'node:path';
import { openPage, shots, targets } from './common.mjs';

const open = (target, url = target.url) =>
  openPage(target, url, { ready: (page) => page.waitForFunction(() => document.body.dataset.shellReady === 'true', null, { timeout: 20_000 }) });
const text = (page, sel) => page.locator(sel).textContent();
const waitDone = (page, id, timeout = 90_000) => page.waitForFunction((id) => /^Done/.test(document.getElementById(id)?.textContent), id, { timeout });
const frames = async (page, id) => JSON.parse((await page.locator(`#${id}`).getAttribute('data-frames')) || '[]');

/** The page position (CSS px) of layout position (x, y) of canvas `id`. */
async function at(page, id, x, y) {
  await page.locator(`#${id}`).scrollIntoViewIfNeeded();
  const box = await page.locator(`#${id}`).boundingBox();
  const [w, h] = await page.evaluate((id) => {
    const c = document.getElementById(id);
    const r = Number(c.dataset.pixelRatio) || 1;
    return [c.width / r, c.height / r];
  }, id);
  return [box.x + x * (box.width / w), box.y + y * (box.height / h)];
}

/** Drags a box over frame 0 of canvas `id` from fractions (fx0, fy0) to (fx1, fy1) of the frame (y from the top). */
async function dragBox(page, id, [fx0, fy0], [fx1, fy1], { shift = false } = {}) {
  const fr = (await frames(page, id))[0];
  const [x0, y0] = await at(page, id, fr.left + fx0 * fr.width, fr.top + fy0 * fr.height);
  const [x1, y1] = await at(page, id, fr.left + fx1 * fr.width, fr.top + fy1 * fr.height);
  if (shift) await page.keyboard.down('Shift');
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  await page.mouse.move((x0 + x1) / 2, (y0 + y1) / 2, { steps: 3 });
  await page.mouse.move(x1, y1, { steps: 3 });
  await page.mouse.up();
  if (shift) await page.keyboard.up('Shift');
  return fr;
}

/** Data value at a fraction of a frame's axis (linear axes). */
const along = (ax, f) => ax[0] + f * (ax[1] - ax[0]);
/** One pixel of a frame's axis in data units. */
const pixel = (ax, size) => Math.abs(ax[1] - ax[0]) / size;

/**
 * Zooms canvas `id` to the box 20 %–70 % across, 30 %–80 % down and checks its new frame spans
 * the box (within a pixel: the limits are rounded outwards to what a pixel resolves), then that a
 * double-click shows the whole data again.
 */
async function checkZoom(page, id, { yOnly = false, resetButton = false } = {}) {
  const before = await frames(page, id);
  const fr = await dragBox(page, id, [yOnly ? 0.5 : 0.2, 0.3], [yOnly ? 0.5 : 0.7, 0.8]);
  await page.waitForFunction((id) => document.getElementById(id).dataset.zoom !== undefined, id);
  const zoom = JSON.parse(await page.locator(`#${id}`).getAttribute('data-zoom'));
  const after = (await frames(page, id))[0];
  // y: the box's top at 30 % from the top is y at 70 % of the axis, its bottom at 20 %.
  const [ylo, yhi] = [along(fr.y, 0.2), along(fr.y, 0.7)];
  const py = pixel(fr.y, fr.height);
  assert.ok(zoom.y[0] <= ylo + 1e-12 && ylo - zoom.y[0] <= py, `${id}: y from ${zoom.y[0]} (box ${ylo}, 1 px ${py})`);
  assert.ok(zoom.y[1] >= yhi - 1e-12 && zoom.y[1] - yhi <= py, `${id}: y to ${zoom.y[1]} (box ${yhi})`);
  assert.ok(Math.abs(after.y[0] - zoom.y[0]) <= 1e-9 * Math.max(1, Math.abs(zoom.y[0])) && Math.abs(after.y[1] - zoom.y[1]) <= 1e-9 * Math.max(1, Math.abs(zoom.y[1])),
    `${id}: the frame's y range is the zoom window (${after.y} vs ${zoom.y})`);
  if (!yOnly) {
    const [xlo, xhi] = [along(fr.x, 0.2), along(fr.x, 0.7)];
    const px = pixel(fr.x, fr.width);
    assert.ok(zoom.x[0] <= xlo + 1e-12 && xlo - zoom.x[0] <= px && zoom.x[1] >= xhi - 1e-12 && zoom.x[1] - xhi <= px, `${id}: x ${zoom.x} (box ${xlo}–${xhi}, 1 px ${px})`);
    assert.ok(Math.abs(after.x[0] - zoom.x[0]) <= 1e-9 * Math.max(1, Math.abs(zoom.x[0])), `${id}: frame x ${after.x} vs ${zoom.x}`);
    // Rounded: no more decimals than a pixel's step needs.
    const decimals = (v) => (String(v).split('.')[1] || '').replace(/e.*/, '').length;
    assert.ok(decimals(zoom.x[0]) <= Math.max(0, 1 - Math.floor(Math.log10(px))), `${id}: ${zoom.x[0]} rounded (1 px ${px})`);
  }
  await page.screenshot({ path: path.join(shots, `${page.__target}-zoom-${id}.png`) });
  if (resetButton) await page.click(`[data-zoom="${id}-reset"]`); // a click on a bar opens its idler
  else {
    const [cx, cy] = await at(page, id, after.left + after.width / 2, after.top + after.height / 2);
    await page.mouse.dblclick(cx, cy);
  }
  await page.waitForFunction((id) => document.getElementById(id).dataset.zoom === undefined, id);
  assert.deepEqual((await frames(page, id))[0].y, before[0].y, `${id}: double-click shows the whole data again`);
}

for (const target of targets) {
  describe(`reading charts and trusting the state (${target.name})`, () => {
    test('zoom and pan on the time response: box, keys, Ctrl+wheel, reset', async () => {
      const { context, page, check } = await open(target);
      page.__target = target.name;
      try {
        // Every chart offers the zoom buttons.
        const charts = await page.locator('.chart-tools').count();
        assert.ok(charts >= 15, `${charts} charts`);
        assert.equal(await page.locator('[data-zoom$="-reset"]').count(), charts, 'zoom buttons on every chart');
        await page.click('#run');
        await waitDone(page, 'status');
        await checkZoom(page, 'chart');
        // Keys: + zooms in around the centre, Shift+→ pans a tenth, 0 resets.
        const f0 = (await frames(page, 'chart'))[0];
        await page.focus('#chart');
        await page.keyboard.press('+');
        await page.waitForFunction(() => document.getElementById('chart').dataset.zoom !== undefined);
        const f1 = (await frames(page, 'chart'))[0];
        const span0 = f0.x[1] - f0.x[0];
        const span1 = f1.x[1] - f1.x[0];
        assert.ok(Math.abs(span1 / span0 - 0.8) < 0.01, `+ zooms by 1.25 (${span1} of ${span0})`);
        await page.keyboard.press('Shift+ArrowRight');
        await page.waitForFunction((x0) => JSON.parse(document.getElementById('chart').dataset.frames)[0].x[0] > x0, f1.x[0]);
        const f2 = (await frames(page, 'chart'))[0];
        assert.ok(Math.abs((f2.x[0] - f1.x[0]) / span1 - 0.1) < 0.01, `Shift+→ pans a tenth (${f2.x[0] - f1.x[0]} of ${span1})`);
        await page.keyboard.press('0');
        await page.waitForFunction(() => document.getElementById('chart').dataset.zoom === undefined);
        assert.deepEqual((await frames(page, 'chart'))[0].x, f0.x, '0 resets');
        // Ctrl+wheel over the plot zooms around the cursor.
        const [wx, wy] = await at(page, 'chart', f0.left + f0.width / 4, f0.top + f0.height / 2);
        await page.mouse.move(wx, wy);
        await page.keyboard.down('Control');
        await page.mouse.wheel(0, -100);
        await page.keyboard.up('Control');
        await page.waitForFunction(() => document.getElementById('chart').dataset.zoom !== undefined);
        const fw = (await frames(page, 'chart'))[0];
        const under = (f) => f.x[0] + 0.25 * (f0.x[1] - f0.x[0]);
        assert.ok(fw.x[1] - fw.x[0] < span0, 'the wheel zoomed in');
        assert.ok(fw.x[0] <= under(f0) && fw.x[1] >= under(f0), 'around the cursor');
        await page.click('[data-zoom="chart-reset"]');
        await page.waitForFunction(() => document.getElementById('chart').dataset.zoom === undefined);
        check();
      } finally {
        await context.close();
      }
    });

    test('zoom on every other chart with a plot frame: phase, Poincaré, spectrum, bifurcation, regime map', async () => {
      const { context, page, check } = await open(target);
      page.__target = target.name;
      try {
        await page.click('#run');
        await waitDone(page, 'status');
        for (const id of ['phase-chart', 'poincare-chart', 'spectrum-chart']) await checkZoom(page, id);

        // The gearbox totals (categorical x) and the bifurcation diagram (x recomputes; y zooms the view).
        await page.click('#tab-gearbox');
        await page.waitForFunction(() => /^(Ready|Done)/.test(document.getElementById('gb-status')?.textContent), null, { timeout: 20_000 });
        await page.click('#gb-run');
        await waitDone(page, 'gb-status');
        // drawGearboxTotals returns its plot frame (with the bars' boxes on it): a box drag zooms
        // both axes and the Reset button (a double-click would open an idler) restores them.
        assert.ok(!(await page.locator('[data-zoom="gb-chart-in"]').isDisabled()), 'zoom on the gearbox totals');
        const bars = JSON.parse(await page.locator('#gb-chart').getAttribute('data-regions'));
        assert.ok(bars.length > 0, 'the bars are still mapped for clicks');
        await checkZoom(page, 'gb-chart', { resetButton: true });
        await page.click('#tab-bif');
        await page.waitForFunction(() => document.getElementById('bif-status')?.textContent === 'Ready.');
        await page.fill('#bif-steps', '16');
        await page.fill('#bif-transient', '40');
        await page.fill('#bif-record', '20');
        await page.click('#bif-run');
        await waitDone(page, 'bif-status');
        await checkZoom(page, 'bif-chart', { yOnly: true });
        await page.click('#tab-map');
        await page.waitForFunction(() => /^Ready/.test(document.getElementById('map-status')?.textContent), null, { timeout: 20_000 });
        await page.fill('#map-x-steps', '6');
        await page.fill('#map-y-steps', '5');
        await page.fill('#map-transient', '30');
        await page.fill('#map-record', '10');
        await page.click('#map-run');
        await waitDone(page, 'map-status');
        await checkZoom(page, 'map-chart');
        check();
      } finally {
        await context.close();
      }
    });

    test('the hover read-out sits next to the cursor', async () => {
      const { context, page, check } = await open(target);
      try {
        await page.click('#run');
        await waitDone(page, 'status');
        const fr = (await frames(page, 'spectrum-chart'))[0];
        const [x, y] = await at(page, 'spectrum-chart', fr.left + fr.width * 0.3, fr.top + fr.height * 0.5);
        await page.mouse.move(x, y);
        await page.waitForFunction(() => !document.getElementById('spectrum-chart-tip').hidden);
        const tip = await page.locator('#spectrum-chart-tip').boundingBox();
        assert.ok(Math.abs(tip.x - x) < 40 + tip.width && Math.abs(tip.y - y) < 40 + tip.height, `tip at ${tip.x},${tip.y}, cursor ${x},${y}`);
        assert.equal(await text(page, '#spectrum-chart-tip'), await text(page, '#spectrum-chart-readout'), 'it says what the read-out line says');
        await page.screenshot({ path: path.join(shots, `${target.name}-readout-tip.png`) });
        await page.mouse.move(5, 5);
        await page.waitForFunction(() => document.getElementById('spectrum-chart-tip').hidden);
        check();
      } finally {
        await context.close();
      }
    });

    test('results are marked stale after an edit and cleared by Run; tabs clear the header', async () => {
      const { context, page, check } = await open(target);
      try {
        await page.click('#run');
        await waitDone(page, 'status');
        const stale = () => page.evaluate(() => document.getElementById('panel-single').dataset.stale);
        assert.notEqual(await stale(), 'true');
        const backlash = await page.locator('#backlash').inputValue();
        await page.fill('#backlash', '0.25');
        await page.waitForFunction(() => document.getElementById('panel-single').dataset.stale === 'true');
        assert.ok(await page.locator('.stale-note').first().isVisible(), 'the note is shown');
        assert.match(await page.locator('.stale-note').first().textContent(), /^Stale — fields changed since this run/);
        assert.ok(await page.locator('#chart').evaluate((c) => c.closest('.panel').classList.contains('is-stale')), 'the time response is marked');
        await page.screenshot({ path: path.join(shots, `${target.name}-stale.png`) });
        // A view setting is not the scenario: still stale for the backlash only; edited back: not stale.
        await page.fill('#backlash', backlash);
        await page.waitForFunction(() => document.getElementById('panel-single').dataset.stale === 'false');
        assert.ok(!(await page.locator('.stale-note').first().isVisible()));
        await page.fill('#backlash', '0.25');
        await page.waitForFunction(() => document.getElementById('panel-single').dataset.stale === 'true');
        await page.click('#run');
        await waitDone(page, 'status');
        await page.waitForFunction(() => document.getElementById('panel-single').dataset.stale === 'false');
        assert.equal(await page.locator('.stale-note:visible').count(), 0, 'Run clears it');

        // Copy link shows the link; another tab clears it, and the address is that tab's.
        await page.click('#copy-link');
        await page.waitForFunction(() => !document.getElementById('share-link').hidden);
        assert.notEqual(await text(page, '#share-status'), '');
        await page.click('#tab-gearbox');
        assert.ok(await page.locator('#share-link').isHidden(), 'the link box is cleared');
        assert.equal(await text(page, '#share-status'), '', 'the message is cleared');
        assert.match(await page.evaluate(() => location.hash), /^#gearbox$/, 'the address is the gearbox tab, not the single-pair link');
        await page.click('#tab-single');
        assert.match(await page.evaluate(() => location.hash), /^#state=/, "back: the single pair's result state");
        check();
      } finally {
        await context.close();
      }
    });

    test('a clicked gearbox idler lands in Single pair with its scenario and its results', async () => {
      const { context, page, check } = await open(target);
      try {
        await page.click('#tab-gearbox');
        await page.waitForFunction(() => /^Ready/.test(document.getElementById('gb-status')?.textContent), null, { timeout: 20_000 });
        await page.click('#gb-run');
        await waitDone(page, 'gb-status');
        const idler = await page.evaluate(() => {
          const b = document.getElementById('gb-idler-4-2');
          return { intensity: b.querySelector('.sub').textContent };
        });
        const expected = await page.evaluate(() => {
          const doc = JSON.parse(rattlelabWasm.gearboxPreset('table2-gearbox'));
          return JSON.parse(rattlelabWasm.gearboxIdlerScenario(JSON.stringify(doc), 2, 4));
        });
        await page.click('#gb-idler-4-2');
        assert.equal(await page.locator('#tab-single').getAttribute('aria-selected'), 'true');
        await waitDone(page, 'status', 60_000); // it runs without a press of Run
        assert.equal(await page.locator('#preset option:checked').textContent(), 'Gearbox: idler 2nd in 4th speed');
        // The state of the result shown is that idler's scenario, exactly.
        const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save-state')]);
        const saved = JSON.parse(readFileSync(await download.path(), 'utf8'));
        assert.equal(saved.panel, 'single');
        for (const k of ['mass', 'backlash', 'restitution', 'drag_force', 'driver_radius']) {
          assert.equal(saved.state.scenario.pair[k], expected.pair[k] ?? saved.state.scenario.pair[k], `pair.${k} exact`);
        }
        assert.deepEqual(saved.state.scenario.excitation.harmonics, expected.excitation.harmonics, 'harmonics exact');
        const max = parseFloat(await text(page, '#sum-max'));
        assert.equal(max.toPrecision(3), parseFloat(idler.intensity).toPrecision(3), 'the gearbox cell\'s |I|max');
        check();
      } finally {
        await context.close();
      }
    });

    test('PNG export at 300 dpi: pixel size, dpi and a caption naming the scenario', async () => {
      const { context, page, check } = await open(target);
      try {
        await page.click('#run');
        await waitDone(page, 'status');
        await page.click('[data-export="chart-png-dpi"]');
        assert.ok(await page.locator('#chart-png-form').isVisible());
        await page.fill('#chart-png-dpi', '300');
        await page.fill('#chart-png-width', '160');
        const caption = await page.locator('#chart-png-caption').inputValue();
        assert.match(caption, /^rattlelab, time response chart, Table 1/);
        assert.match(caption, /j = 0\.3 mm/, caption);
        assert.match(caption, /T = 80 ms/, caption);
        await page.locator('#chart-png-form').screenshot({ path: path.join(shots, `${target.name}-png-form.png`) });
        const [download] = await Promise.all([page.waitForEvent('download'), page.click('#chart-png-save')]);
        assert.equal(download.suggestedFilename(), 'time-response-300dpi.png');
        const png = readFileSync(await download.path());
        assert.equal(png.subarray(1, 4).toString('latin1'), 'PNG');
        const width = png.readUInt32BE(16);
        const height = png.readUInt32BE(20);
        assert.equal(width, Math.round((300 * 160) / 25.4), '160 mm at 300 dpi');
        const [lw, lh] = await page.evaluate(() => {
          const c = document.getElementById('chart');
          const r = Number(c.dataset.pixelRatio) || 1;
          return [c.width / r, c.height / r];
        });
        const chartH = Math.round(lh * (width / lw));
        assert.ok(height > chartH, `a caption strip under the chart (${height} > ${chartH})`);
        // pHYs right after IHDR: 11811 px/m = 300 dpi.
        assert.equal(png.subarray(37, 41).toString('latin1'), 'pHYs');
        assert.equal(png.readUInt32BE(41), 11811);
        // The caption strip has ink (text), the chart above it is the time response.
        const ink = await page.evaluate(async ({ b64, chartH }) => {
          // (a data: URL would be refused by the page's CSP, img-src 'self')
          const bytes = Uint8Array.from(atob(b64), (ch) => ch.charCodeAt(0));
          const img = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
          const c = document.createElement('canvas');
          c.width = img.width;
          c.height = img.height;
          const g = c.getContext('2d');
          g.drawImage(img, 0, 0);
          const d = g.getImageData(0, chartH, c.width, c.height - chartH).data;
          let dark = 0;
          for (let i = 0; i < d.length; i += 4) if (d[i] < 128) dark++;
          return dark;
        }, { b64: png.toString('base64'), chartH });
        assert.ok(ink > 200, `caption text drawn (${ink} dark pixels)`);
        check();
      } finally {
        await context.close();
      }
    });

    test('exact values survive a link and Save state while the fields show 6 digits', async () => {
      const { context, page, check } = await open(target);
      try {
        const scenario = await page.evaluate(() => JSON.parse(rattlelabWasm.preset('table1')));
        scenario.pair.backlash = 0.000123456789012345;
        scenario.pair.mass = 0.0987654321987654;
        scenario.excitation.harmonics[0].amplitude = (2 * Math.PI * 41) / 31;
        delete scenario.pair.inertia;
        const state = { rattlelab: 'page-state', version: 1, panel: 'single', state: { scenario } };
        const code = `j${Buffer.from(JSON.stringify(state)).toString('base64url')}`;
        await page.goto('about:blank');
        await page.goto(`${target.url}#state=${code}`);
        await page.waitForFunction(() => document.body.dataset.shellReady === 'true');
        await waitDone(page, 'status');
        assert.equal(await page.locator('#backlash').inputValue(), '0.123457', 'backlash to 6 digits (mm)');
        assert.equal(await page.locator('#mass').inputValue(), '0.0987654');
        assert.equal(await page.locator('#h-amplitude-0').inputValue(), String(Number(((2 * Math.PI * 41) / 31).toPrecision(6))));
        await page.click('#copy-link');
        await page.waitForFunction(() => !document.getElementById('share-link').hidden);
        const link = await page.locator('#share-link').inputValue();
        const c = decodeURIComponent(link.split('#state=')[1]);
        const json = c[0] === 'z' ? inflateRawSync(Buffer.from(c.slice(1), 'base64url')).toString('utf8') : Buffer.from(c.slice(1), 'base64url').toString('utf8');
        const back = JSON.parse(json).state.scenario;
        assert.equal(back.pair.backlash, 0.000123456789012345, 'backlash exact through the link');
        assert.equal(back.pair.mass, 0.0987654321987654, 'mass exact');
        assert.equal(back.excitation.harmonics[0].amplitude, (2 * Math.PI * 41) / 31, 'amplitude exact');
        const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save-state')]);
        const saved = JSON.parse(readFileSync(await download.path(), 'utf8')).state.scenario;
        assert.equal(saved.pair.backlash, 0.000123456789012345, 'exact in the saved file');
        // An edited field gives what is typed.
        await page.fill('#backlash', '0.2');
        await page.click('#copy-link');
        await page.waitForFunction(() => !/0\.000123/.test(document.getElementById('share-link').value));
        // The bifurcation's from/to: 6 digits shown, exact underneath.
        const sweep = await page.evaluate(() => JSON.parse(rattlelabWasm.sweepPreset('sweep-backlash')));
        sweep.from = 0.0000123456789012345;
        sweep.steps = 4;
        sweep.run = { transient_periods: 20, record_periods: 10 };
        const code2 = `j${Buffer.from(JSON.stringify({ rattlelab: 'page-state', version: 1, panel: 'bifurcation', state: { sweep } })).toString('base64url')}`;
        await page.goto('about:blank');
        await page.goto(`${target.url}#state=${code2}`);
        await page.waitForFunction(() => document.body.dataset.shellReady === 'true');
        await waitDone(page, 'bif-status');
        assert.equal(await page.locator('#bif-from').inputValue(), '0.0123457');
        const [d2] = await Promise.all([page.waitForEvent('download'), page.click('#save-state')]);
        assert.equal(JSON.parse(readFileSync(await d2.path(), 'utf8')).state.sweep.from, 0.0000123456789012345, 'sweep from exact');
        check();
      } finally {
        await context.close();
      }
    });
  });
}
