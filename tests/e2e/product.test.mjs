// End-to-end tests of the page as a product (issue "The page as a product"), in the system
// Chromium, for the served page and the offline file (run through tests/e2e/run.sh, which sets
// E2E_SERVED_URL, E2E_FILE_URL, CHROMIUM and E2E_SCREENSHOTS):
// a bifurcation diagram's link reopens (in a fresh browser context, offline file included) to the
// same numbers and the same pixels; a saved state file loads back to the same result; the impacts
// CSV, the PNG (at the device pixel ratio) and the SVG export carry what they claim; HiDPI canvases
// are backed at devicePixelRatio; the hover and keyboard read-outs name the nearest point; a drag
// across the bifurcation diagram zooms into that range and recomputes it; bad input is named next
// to its field, focus moves there and the previous result stays; every paper-figure preset opens
// its panel (one of each panel kind is run); the embed mode shows one chart and its controls; the
// documentation example (served only: Chromium imports no ES modules from file://) mounts three
// live charts. Every test fails on a console error or a request outside the page's own files.
// Screenshots go to E2E_SCREENSHOTS for a reviewer.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { openPage, shots, targets } from './common.mjs';

/** The page at `url` (default the target's), once its sharing tools have applied the address. */
const open = (target, url = target.url, { scale = 1, waitReady = true } = {}) =>
  openPage(target, url, {
    scale,
    ready: waitReady ? (page) => page.waitForFunction(() => document.body.dataset.shellReady === 'true', null, { timeout: 20_000 }) : null,
  });

const text = (page, sel) => page.locator(sel).textContent();
const waitDone = (page, id, timeout = 60_000) =>
  page.waitForFunction((id) => /^Done/.test(document.getElementById(id)?.textContent), id, { timeout });

/** The bytes of a download triggered by clicking `sel`. */
async function downloadOf(page, sel) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click(sel)]);
  const file = path.join(os.tmpdir(), `rattlelab-e2e-${process.pid}-${Date.now()}-${download.suggestedFilename()}`);
  await download.saveAs(file);
  return { name: download.suggestedFilename(), bytes: readFileSync(file), file };
}

/** A hash of a canvas's pixels and its count of non-white pixels. */
function canvasDigest(page, id) {
  return page.evaluate((id) => {
    const c = document.getElementById(id);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let h = 2166136261;
    let drawn = 0;
    for (let i = 0; i < d.length; i++) {
      h = Math.imul(h ^ d[i], 16777619) >>> 0;
      if (i % 4 === 0 && d[i + 3] !== 0 && !(d[i] === 255 && d[i + 1] === 255 && d[i + 2] === 255)) drawn++;
    }
    return { hash: h, drawn, width: c.width, height: c.height };
  }, id);
}

const frames = async (page, id) => JSON.parse((await page.locator(`#${id}`).getAttribute('data-frames')) || '[]');

/** A short backlash sweep on the Bifurcation tab (20 values, 40 + 20 periods). */
async function shortSweep(page) {
  await page.click('#tab-bif');
  await page.waitForFunction(() => document.getElementById('bif-status')?.textContent === 'Ready.');
  await page.fill('#bif-from', '0.05');
  await page.fill('#bif-to', '0.4');
  await page.fill('#bif-steps', '20');
  await page.fill('#bif-transient', '40');
  await page.fill('#bif-record', '20');
  await page.click('#bif-run');
  await waitDone(page, 'bif-status');
}

/** Clicks a point of a chart given in its frame's data units. */
async function pixelOf(page, id, k, x, y) {
  const fr = (await frames(page, id))[k];
  await page.locator(`#${id}`).scrollIntoViewIfNeeded(); // a click on Run may have scrolled it away
  const box = await page.locator(`#${id}`).boundingBox();
  const [w, h] = await page.evaluate((id) => {
    const c = document.getElementById(id);
    const r = Number(c.dataset.pixelRatio) || 1;
    return [c.width / r, c.height / r];
  }, id);
  const f = (v, lo, hi, log) => (log ? (Math.log10(v) - Math.log10(lo)) / (Math.log10(hi) - Math.log10(lo)) : (v - lo) / (hi - lo));
  const px = fr.left + f(x, fr.x[0], fr.x[1], fr.xLog) * fr.width;
  const py = fr.top + fr.height - f(y, fr.y[0], fr.y[1], fr.yLog) * fr.height;
  return [box.x + px * (box.width / w), box.y + py * (box.height / h)];
}

if (targets.length === 2) {
  test('a link made on the served page opens in the offline file to the same numbers and picture', async () => {
    const [served, file] = targets;
    const a = await open(served);
    let code;
    let csv;
    let digest;
    try {
      await shortSweep(a.page);
      code = codeOf(await a.page.evaluate(() => location.href));
      csv = (await downloadOf(a.page, '#bif-csv')).bytes.toString('utf8');
      digest = await canvasDigest(a.page, 'bif-chart');
      a.check();
    } finally {
      await a.context.close();
    }
    const b = await open(file, `${file.url}#state=${code}`);
    try {
      await waitDone(b.page, 'bif-status');
      assert.equal((await downloadOf(b.page, '#bif-csv')).bytes.toString('utf8'), csv, 'same numbers offline');
      assert.deepEqual(await canvasDigest(b.page, 'bif-chart'), digest, 'same picture offline');
      b.check();
    } finally {
      await b.context.close();
    }
  });
}

const codeOf = (url) => /#state=([A-Za-z0-9_-]+)/.exec(url)[1];

for (const target of targets) {
  describe(`product (${target.name})`, () => {
    test('a bifurcation link reopens in a fresh context to the same numbers and the same picture', async () => {
      const a = await open(target);
      let link;
      let csv;
      let digest;
      try {
        await shortSweep(a.page);
        await a.page.selectOption('#bif-quantity', 'displacement');
        link = await a.page.evaluate(() => location.href);
        assert.match(link, /#state=z[A-Za-z0-9_-]+$/, 'Run put the state into the address');
        // Copy link gives the same state, including the view just changed.
        await a.page.click('#copy-link');
        await a.page.waitForFunction(() => !document.getElementById('share-link').hidden);
        link = await a.page.locator('#share-link').inputValue();
        assert.match(await text(a.page, '#share-status'), /reproduces this panel/);
        csv = (await downloadOf(a.page, '#bif-csv')).bytes.toString('utf8');
        digest = await canvasDigest(a.page, 'bif-chart');
        assert.ok(digest.drawn > 1000, 'diagram drawn');
        await a.page.screenshot({ path: path.join(shots, `${target.name}-product-bifurcation.png`), fullPage: true });
        a.check();
      } finally {
        await a.context.close();
      }
      const b = await open(target, link);
      try {
        assert.equal(await b.page.locator('#tab-bif').getAttribute('aria-selected'), 'true', 'the link opens its tab');
        await waitDone(b.page, 'bif-status');
        assert.equal(await b.page.locator('#bif-steps').inputValue(), '20');
        assert.equal(await b.page.locator('#bif-quantity').inputValue(), 'displacement', 'view restored');
        const csv2 = (await downloadOf(b.page, '#bif-csv')).bytes.toString('utf8');
        assert.equal(csv2, csv, 'same numbers');
        const digest2 = await canvasDigest(b.page, 'bif-chart');
        assert.deepEqual(digest2, digest, 'same picture');
        b.check();
      } finally {
        await b.context.close();
      }
    });

    test('a damaged link is named and the page keeps its defaults', async () => {
      const { context, page, check, problems } = await open(target, `${target.url}#state=zAAAA-not-deflate`);
      try {
        assert.match(await text(page, '#share-status'), /^Cannot open the link: the link is damaged/);
        assert.equal(await page.locator('#tab-single').getAttribute('aria-selected'), 'true');
        assert.equal(await page.locator('#backlash').inputValue(), '0.3', 'Table 1 still loaded');
        check();
        assert.equal(problems.length, 0);
      } finally {
        await context.close();
      }
    });

    test('a saved state file loads back to the same result', async () => {
      const a = await open(target);
      let saved;
      let summary;
      try {
        await a.page.fill('#backlash', '0.2');
        await a.page.selectOption('#spectrum-signal', 'velocity');
        await a.page.click('#run');
        await waitDone(a.page, 'status');
        summary = await text(a.page, '#summary');
        saved = await downloadOf(a.page, '#save-state');
        assert.equal(saved.name, 'rattlelab-single.json');
        const doc = JSON.parse(saved.bytes.toString('utf8'));
        assert.equal(doc.rattlelab, 'page-state');
        assert.equal(doc.panel, 'single');
        assert.ok(Math.abs(doc.state.scenario.pair.backlash - 0.2e-3) < 1e-15, 'backlash saved in SI (m)');
        assert.equal(doc.state.view.spectrumSignal, 'velocity');
        a.check();
      } finally {
        await a.context.close();
      }
      const b = await open(target);
      try {
        await b.page.waitForFunction(() => document.getElementById('status')?.textContent === 'Ready.');
        await b.page.setInputFiles('#load-state-file', saved.file);
        await waitDone(b.page, 'status');
        assert.equal(await b.page.locator('#backlash').inputValue(), '0.2');
        assert.equal(await b.page.locator('#spectrum-signal').inputValue(), 'velocity');
        assert.equal(await text(b.page, '#summary'), summary, 'same summary');
        // A file that is not a state is named, and nothing changes.
        const bad = path.join(os.tmpdir(), `rattlelab-e2e-bad-${process.pid}.json`);
        writeFileSync(bad, '{"hello": 1}');
        await b.page.setInputFiles('#load-state-file', bad);
        await b.page.waitForFunction(() => /^Cannot open/.test(document.getElementById('share-status')?.textContent));
        assert.match(await text(b.page, '#share-status'), /not a rattlelab file/);
        assert.equal(await b.page.locator('#backlash').inputValue(), '0.2');
        b.check();
      } finally {
        await b.context.close();
      }
    });

    test('exports: impacts CSV with units, PNG at the device pixel ratio, SVG; HiDPI canvas', async () => {
      const { context, page, check } = await open(target, target.url, { scale: 2 });
      try {
        await page.click('#run');
        await waitDone(page, 'status');
        const size = await page.evaluate(() => {
          const c = document.getElementById('chart');
          return { width: c.width, height: c.height, css: c.getBoundingClientRect().width, ratio: Number(c.dataset.pixelRatio) };
        });
        assert.equal(size.ratio, 2, 'drawn at devicePixelRatio 2');
        assert.ok(Math.abs(size.width - 2 * size.css) <= 2, `backing store ${size.width} px for ${size.css} CSS px`);
        // Impacts: one row per impact drawn; flanks 0/1; times inside the periods drawn.
        const csv = (await downloadOf(page, '#single-impacts-csv')).bytes.toString('utf8').trim().split('\n');
        assert.equal(csv[0], 'time t (ms),flank (0 = lower y / 1 = upper y + j),idler displacement x (mm),impact intensity I (N·s)');
        const rows = csv.slice(1).map((l) => l.split(',').map(Number));
        const periods = Number(await page.locator('#chart_periods').inputValue());
        assert.ok(rows.length >= periods, 'at least one impact per period drawn (Table 1 impacts every period)');
        for (const [t, flank, , intensity] of rows) {
          assert.ok(flank === 0 || flank === 1);
          assert.ok(flank === 0 ? intensity > 0 : intensity < 0, 'intensity positive on flank 0, negative on flank 1');
          assert.ok(t > 0);
        }
        const span = rows[rows.length - 1][0] - rows[0][0];
        assert.ok(span < periods * 80 + 1e-6, `impacts within ${periods} periods of 80 ms (span ${span} ms)`);
        // PNG: signature and IHDR size = the canvas's backing store.
        const png = (await downloadOf(page, '[data-export="chart-png"]')).bytes;
        assert.deepEqual([...png.subarray(0, 8)], [137, 80, 78, 71, 13, 10, 26, 10], 'PNG signature');
        assert.equal(png.readUInt32BE(16), size.width, 'PNG width = canvas pixels');
        assert.equal(png.readUInt32BE(20), size.height, 'PNG height = canvas pixels');
        // SVG: the layout size in CSS px, with the axes' units.
        const svg = (await downloadOf(page, '[data-export="chart-svg"]')).bytes.toString('utf8');
        assert.match(svg, /^<svg/);
        assert.match(svg, new RegExp(`width="${Math.round(size.width / 2)}"`));
        assert.match(svg, /ms/);
        assert.match(svg, /mm/);
        // Time series and spectrum CSVs name their units.
        const series = (await downloadOf(page, '#single-series-csv')).bytes.toString('utf8').split('\n');
        assert.equal(series[0], 'time t (ms),idler displacement x (mm),driver flank y (mm),driver flank y + j (mm)');
        for (const line of series.slice(1, 50)) {
          const [, x, y, yj] = line.split(',').map(Number);
          assert.ok(x >= y - 1e-9 && x <= yj + 1e-9, 'the idler stays between the flanks');
        }
        const spec = (await downloadOf(page, '#single-spectrum-csv')).bytes.toString('utf8').split('\n');
        assert.match(spec[0], /^frequency f \(Hz\),order \(× 1\/T\),amplitude of displacement \(mm\)$/);
        const json = JSON.parse((await downloadOf(page, '#single-json')).bytes.toString('utf8'));
        assert.equal(json.units.intensity, 'N·s');
        assert.equal(json.impactsDrawn.t.length, rows.length);
        await page.screenshot({ path: path.join(shots, `${target.name}-product-single-hidpi.png`) });
        // A narrower window redraws the chart at its new width, still at the pixel ratio.
        await page.setViewportSize({ width: 1000, height: 900 });
        await page.waitForFunction((w) => document.getElementById('chart').width !== w, size.width, { timeout: 5_000 });
        const resized = await page.evaluate(() => {
          const c = document.getElementById('chart');
          return { width: c.width, css: c.getBoundingClientRect().width };
        });
        assert.ok(resized.width < size.width && Math.abs(resized.width - 2 * resized.css) <= 2, `resized to ${resized.width} px for ${resized.css} CSS px`);
        // Choosing the preset again clears the result: its chart can no longer be exported.
        await page.fill('#backlash', '0.25');
        assert.ok(await page.locator('[data-export="chart-png"]').isEnabled(), 'an edit keeps the last result exportable');
        // (choosing the preset again reloads it: the user's way back to the preset's values)
        await page.evaluate(() => {
          const select = document.getElementById('preset');
          select.value = 'table1';
          select.dispatchEvent(new Event('change'));
        });
        assert.equal(await page.locator('#backlash').inputValue(), '0.3', 'the preset is back');
        assert.ok(await page.locator('[data-export="chart-png"]').isDisabled(), 'PNG off once the result is gone');
        assert.ok(await page.locator('[data-export="chart-svg"]').isDisabled(), 'SVG off once the result is gone');
        check();
      } finally {
        await context.close();
      }
    });

    test('hover and keyboard read-outs name the nearest point', async () => {
      const { context, page, check } = await open(target);
      try {
        await page.click('#run');
        await waitDone(page, 'status');
        const fr = await frames(page, 'chart');
        assert.ok(fr.length >= 1, 'the time response reports its plot frame');
        assert.match(fr[0].xLabel, /ms/);
        assert.match(fr[0].yLabel, /mm/);
        // The first impact drawn (from the impacts export, ms and mm): hover at its pixel.
        const rows = (await downloadOf(page, '#single-impacts-csv')).bytes.toString('utf8').trim().split('\n').slice(1).map((l) => l.split(',').map(Number));
        const [ti, flank, xi] = rows[Math.floor(rows.length / 2)];
        // In the gap view (z = x − y, the default at a small backlash) an impact sits on its flank
        // line: z = 0 or z = j (j from the time series: y + j − y).
        let yi = xi;
        if ((await page.locator('#chart').getAttribute('data-view')) === 'gap') {
          const s0 = (await downloadOf(page, '#single-series-csv')).bytes.toString('utf8').trim().split('\n')[1].split(',').map(Number);
          yi = flank === 1 ? s0[3] - s0[2] : 0;
        }
        const [ix, iy] = await pixelOf(page, 'chart', 0, ti, yi);
        await page.mouse.move(ix, iy);
        const atImpact = await text(page, '#chart-readout');
        assert.match(atImpact, new RegExp(`^impact on flank ${flank}`), atImpact);
        // Hover over a spot with no point nearby reads the cursor's coordinates in the axis units.
        const [cx, cy] = await pixelOf(page, 'chart', 0, fr[0].x[0] + 0.5 * (fr[0].x[1] - fr[0].x[0]), fr[0].y[1] - 0.02 * (fr[0].y[1] - fr[0].y[0]));
        await page.mouse.move(cx, cy);
        const hoverText = await text(page, '#chart-readout');
        assert.ok(hoverText.includes(fr[0].xLabel) && hoverText.includes(fr[0].yLabel), hoverText);
        // Keyboard: focus the chart, → steps to the first point in time order.
        await page.focus('#chart');
        await page.keyboard.press('ArrowRight');
        const first = await text(page, '#chart-readout');
        await page.keyboard.press('ArrowRight');
        const second = await text(page, '#chart-readout');
        assert.notEqual(first, second, 'the arrow keys move between points');
        assert.ok(first.includes(fr[0].xLabel), first);
        // The Poincaré chart has two plots: ↓ moves to the impact map, → reads its first impact.
        await page.focus('#poincare-chart');
        await page.keyboard.press('ArrowDown');
        await page.keyboard.press('ArrowRight');
        assert.match(await text(page, '#poincare-chart-readout'), /^impact on flank [01]: /);
        await page.keyboard.press('ArrowUp');
        await page.keyboard.press('ArrowRight');
        assert.match(await text(page, '#poincare-chart-readout'), /^state at t = \d+T: /);
        check();
      } finally {
        await context.close();
      }
    });

    test('drag across the bifurcation diagram zooms into that range and recomputes it', async () => {
      const { context, page, check } = await open(target);
      try {
        await shortSweep(page);
        const fr = (await frames(page, 'bif-chart'))[0];
        assert.match(fr.xLabel, /mm/, fr.xLabel);
        const lo = fr.x[0] + 0.25 * (fr.x[1] - fr.x[0]);
        const hi = fr.x[0] + 0.6 * (fr.x[1] - fr.x[0]);
        const ymid = fr.yLog ? Math.sqrt(fr.y[0] * fr.y[1]) : 0.5 * (fr.y[0] + fr.y[1]);
        const [x1, y1] = await pixelOf(page, 'bif-chart', 0, lo, ymid);
        const [x2] = await pixelOf(page, 'bif-chart', 0, hi, ymid);
        await page.mouse.move(x1, y1);
        await page.mouse.down();
        await page.mouse.move((x1 + x2) / 2, y1, { steps: 4 });
        await page.mouse.move(x2, y1, { steps: 4 });
        await page.mouse.up();
        await page.waitForFunction(() => /^(Running|Done)/.test(document.getElementById('bif-status')?.textContent));
        await waitDone(page, 'bif-status');
        const from = Number(await page.locator('#bif-from').inputValue());
        const to = Number(await page.locator('#bif-to').inputValue());
        const px = (fr.x[1] - fr.x[0]) / fr.width; // one pixel in mm
        assert.ok(Math.abs(from - lo) <= 2 * px && Math.abs(to - hi) <= 2 * px, `zoomed to ${from}–${to} mm, asked ${lo}–${hi}`);
        assert.equal(await page.locator('#bif-steps').inputValue(), '20', 'the same number of values over the narrower range');
        const fr2 = (await frames(page, 'bif-chart'))[0];
        // The diagram pads its range by a few per cent on each side.
        const pad = 0.05 * (hi - lo);
        assert.ok(fr2.x[0] >= lo - pad && fr2.x[0] <= lo && fr2.x[1] <= hi + pad && fr2.x[1] >= hi, `the diagram now spans the zoomed range (${fr2.x})`);
        check();
      } finally {
        await context.close();
      }
    });

    test('bad input: named next to the field, focus moves there, the previous result stays', async () => {
      const { context, page, check } = await open(target);
      try {
        await page.click('#run');
        await waitDone(page, 'status');
        const before = await canvasDigest(page, 'chart');
        const summary = await text(page, '#summary');
        await page.fill('#backlash', '-0.1');
        assert.equal(await text(page, '#backlash-error'), 'Backlash must be greater than 0 mm');
        await page.focus('#mass');
        await page.keyboard.press('Enter'); // submit from the keyboard
        await page.waitForFunction(() => document.activeElement.id === 'backlash');
        assert.equal(await page.locator('#backlash').getAttribute('aria-describedby'), 'backlash-error');
        assert.equal(await text(page, '#summary'), summary, 'previous summary kept');
        assert.deepEqual(await canvasDigest(page, 'chart'), before, 'previous chart kept');
        await page.screenshot({ path: path.join(shots, `${target.name}-product-invalid.png`) });
        check();
      } finally {
        await context.close();
      }
    });

    test('paper figures: every preset opens its panel; one of each kind runs', async () => {
      const { context, page, check } = await open(target);
      try {
        const options = await page.locator('#figure-preset option').evaluateAll((os) => os.map((o) => o.value).filter(Boolean));
        for (const id of ['table1', 'fig4', 'fig5', 'fig6a', 'fig6b', 'fig6c', 'fig7a', 'fig7b', 'fig7c', 'fig8', 'fig9', 'fig10', 'fig11', 'fig12', 'fig13', 'fig14', 'fig17', 'table2']) {
          assert.ok(options.includes(id), `figure ${id} offered`);
        }
        const kinds = await page.evaluate(() => Object.fromEntries(rattlelabWasm.figurePresets().map((f) => [f.id, f.panel])));
        const tabOf = { single: 'tab-single', bifurcation: 'tab-bif', gearbox: 'tab-gearbox', optimisation: 'tab-opt', map: 'tab-map' };
        for (const id of options) {
          await page.selectOption('#figure-preset', id);
          assert.equal(await page.locator(`#${tabOf[kinds[id]]}`).getAttribute('aria-selected'), 'true', `${id} opens its tab`);
          assert.match(await text(page, '#figure-note'), /Assumptions: ./, `${id} states its assumptions`);
          // Cancel whatever started, so the next figure starts clean.
          // (in one step: a run may finish between a check and a click)
          await page.evaluate(() => {
            for (const id of ['cancel', 'gb-cancel', 'bif-cancel', 'map-cancel', 'opt-cancel']) {
              const b = document.getElementById(id);
              if (!b.disabled) b.click();
            }
          });
        }
        await page.selectOption('#figure-preset', 'fig14');
        await waitDone(page, 'status');
        assert.equal(await text(page, '#mo-class'), 'chaotic', 'Fig. 14: chaotic at H = 1.5 rad/s (the preset notes say this reproduces)');
        await page.screenshot({ path: path.join(shots, `${target.name}-product-fig14.png`), fullPage: true });
        await page.selectOption('#figure-preset', 'table2');
        await waitDone(page, 'gb-status');
        assert.ok(await page.locator('#figure-note').isVisible());
        // The bars from the keyboard: → reads a bar's level (a speed's total or an idler's).
        await page.focus('#gb-chart');
        await page.keyboard.press('ArrowRight');
        assert.match(await text(page, '#gb-chart-readout'), /^\w+ speed(: total l_psum = \d+\.\d\d dB|, idler \w+: l_p = \d+\.\d\d dB, .+)$/);
        await page.screenshot({ path: path.join(shots, `${target.name}-product-table2.png`), fullPage: true });
        await page.selectOption('#figure-preset', 'fig17');
        assert.match(await text(page, '#opt-status'), /^Ready/, 'optimisation waits for Run (it takes tens of seconds)');
        await page.screenshot({ path: path.join(shots, `${target.name}-product-fig17.png`), fullPage: true });
        check();
      } finally {
        await context.close();
      }
    });

    test('embed mode shows one chart and its controls, computed from the link', async () => {
      const first = await open(target);
      let code;
      try {
        await first.page.click('#tab-map');
        await first.page.waitForFunction(() => document.getElementById('map-status')?.textContent === 'Ready.');
        await first.page.fill('#map-x-steps', '4');
        await first.page.fill('#map-y-steps', '3');
        await first.page.fill('#map-transient', '30');
        await first.page.fill('#map-record', '20');
        await first.page.click('#map-run');
        await waitDone(first.page, 'map-status');
        code = codeOf(await first.page.evaluate(() => location.href));
        first.check();
      } finally {
        await first.context.close();
      }
      const url = `${target.url}?embed=map&controls=form#state=${code}`;
      const { context, page, check } = await open(target, url);
      try {
        await waitDone(page, 'map-status');
        assert.ok(!(await page.locator('header.top').isVisible()), 'no page chrome');
        assert.ok(await page.locator('#map-chart').isVisible(), 'the chart');
        assert.ok(await page.locator('#map-run').isVisible(), 'its controls');
        assert.ok(!(await page.locator('#panel-single').isVisible()), 'no other panel');
        assert.ok((await canvasDigest(page, 'map-chart')).drawn > 1000, 'drawn');
        await page.screenshot({ path: path.join(shots, `${target.name}-product-embed-map.png`), fullPage: true });
        check();
      } finally {
        await context.close();
      }
    });

    if (target.name === 'served') {
      test('the documentation example mounts three live charts', async () => {
        const url = new URL('embed-example.html', target.url).href;
        const { context, page, check } = await open(target, url, { waitReady: false });
        try {
          await page.waitForFunction(() => document.body.dataset.mounted === '3', null, { timeout: 20_000 });
          // The frames exist once mounted, but each navigates to its embed URL on its own time.
          const embedded = () => page.frames().filter((f) => f !== page.mainFrame() && f.url().includes('embed='));
          for (let i = 0; i < 200 && embedded().length < 3; i++) await page.waitForTimeout(100);
          const frames = embedded();
          assert.equal(frames.length, 3, 'three iframes, each at its embed URL');
          const charts = { 'time-response': 'chart', bifurcation: 'bif-chart', gearbox: 'gb-chart' };
          for (const f of frames) {
            const params = new URL(f.url()).searchParams;
            const embed = params.get('embed');
            // "auto": the main chart of the figure's panel (Table 2: the gearbox chart).
            const id = embed === 'auto' ? { table2: 'gb-chart' }[params.get('figure')] : charts[embed];
            assert.ok(id, `an expected chart (${embed})`);
            // (the panels' elements are built by the page's modules: wait for them too)
            await f.waitForFunction((id) => document.getElementById(id)?.dataset.drawn === 'true', id, { timeout: 60_000 });
            const drawn = await f.evaluate((id) => {
              const c = document.getElementById(id);
              const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
              let n = 0;
              for (let i = 0; i < d.length; i += 4) if (d[i + 3] !== 0 && !(d[i] === 255 && d[i + 1] === 255 && d[i + 2] === 255)) n++;
              return n;
            }, id);
            assert.ok(drawn > 1000, `${embed} drawn`);
            assert.equal(await f.evaluate(() => document.querySelector('header.top').offsetParent), null, 'no chrome in the frame');
          }
          await page.waitForTimeout(300);
          await page.screenshot({ path: path.join(shots, 'served-product-docs-example.png'), fullPage: true });
          check();
        } finally {
          await context.close();
        }
      });
    }
  });
}
