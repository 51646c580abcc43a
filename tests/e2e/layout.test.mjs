// The page at any width, its reach from the keyboard and its print stylesheet (issue 17, items 1,
// 7's print sentence and 8), on the served page and the offline file.
//   - Narrow screens: at 360, 768 and 1300 px (DPR 1) and at 768 px DPR 2, every tab is shown
//     and every job it has is run, kept short (single pair; gearbox; a 24-value sweep, 4 × 3
//     basins and the continuation from the diagram; a 4 × 3 map; the optimisation of two masses
//     on a budget of 12 with its sensitivity study; a 3-speed run-up). After each tab's runs:
//       - the page does not scroll sideways (documentElement.scrollWidth <= innerWidth);
//       - no element of the header or the panel reaches outside the window, except inside a box
//         that scrolls by itself, and the only boxes that do scroll sideways are tables'
//         (.table-scroll) and code (<pre>);
//       - nothing is clipped: no box that hides its overflow holds something wider than itself, no
//         button or select is narrower than its text;
//       - every tab button lies inside the window;
//       - every chart drawn lies inside the window and inside its own box (not clipped), and is
//         laid out for the width it is shown at (its bitmap is its CSS width × the pixel ratio);
//       - no line says "Cannot draw".
//     Screenshots of every tab at the three widths: tests/e2e/screenshots/<target>-layout-<tab>-<width>.png.
//   - Reach: on a 1300 × 900 window, each panel's Run button stays inside the window after
//     scrolling to the bottom of the panel (the sticky action bar); the tabs take ←/→, Home and
//     End with one tab stop (roving tabindex); from the top of the page, Tab reaches the gearbox's
//     Run in at most 8 presses (53 before the action bar).
//   - Print: with print media, the header, tabs and action bar are hidden, the single pair's and the
//     gearbox's chart span the printable width, nothing overflows sideways at the printable width of
//     A4 (186 mm) or Letter (190 mm), tables are not clipped; page.pdf() in A4 and Letter gives a
//     few pages, each with the chart's image.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { openPage, shots, targets } from './common.mjs';

const TABS = ['single', 'gearbox', 'bif', 'map', 'opt', 'runup'];
const RUN = { single: 'run', gearbox: 'gb-run', bif: 'bif-run', map: 'map-run', opt: 'opt-run', runup: 'runup-run' };
const STATUS = { single: 'status', gearbox: 'gb-status', bif: 'bif-status', map: 'map-status', opt: 'opt-status', runup: 'runup-status' };
const CHART = { single: 'chart', gearbox: 'gb-chart', bif: 'bif-chart', map: 'map-chart', opt: 'opt-conv', runup: 'runup-chart' };

/** The optimisation of the masses of stages 1 and 3 on 12 true evaluations of 20 + 10 periods. */
async function smallOptimisation(page) {
  for (const box of await page.locator('#opt-vars input[type="checkbox"]').all()) await box.uncheck();
  for (const p of ['stages[0].mass', 'stages[2].mass']) await page.locator(`tr[data-parameter="${p}"] input[type="checkbox"]`).check();
  await page.fill('#opt-budget', '12');
  await page.fill('#opt-transient', '20');
  await page.fill('#opt-record', '10');
}

/**
 * Every job of each tab, in order: the fields that make it cheap (a few seconds at most on a
 * loaded 2-core machine; filled just before its Run, since an earlier run may fill them), its Run
 * button and its status line.
 */
const JOBS = {
  single: [{ run: 'run', status: 'status' }],
  gearbox: [{ run: 'gb-run', status: 'gb-status' }],
  bif: [
    { fields: { 'bif-steps': '24', 'bif-transient': '60', 'bif-record': '20' }, run: 'bif-run', status: 'bif-status' },
    { fields: { 'bif-basins-z-steps': '4', 'bif-basins-v-steps': '3', 'bif-basins-transient': '30' }, run: 'bif-basins-run', status: 'bif-basins-status' },
    { run: 'bif-cont-run', status: 'bif-cont-status' },
  ],
  map: [{ fields: { 'map-x-steps': '4', 'map-y-steps': '3', 'map-transient': '30', 'map-record': '20' }, run: 'map-run', status: 'map-status' }],
  opt: [
    { setup: smallOptimisation, run: 'opt-run', status: 'opt-status' },
    { fields: { 'sens-points': '12', 'sens-samples': '256', 'sens-bootstrap': '40', 'sens-confirm': '3' }, run: 'sens-run', status: 'sens-status' },
  ],
  runup: [{ fields: { 'runup-steps': '3' }, run: 'runup-run', status: 'runup-status' }],
};

const open = (target, { width = 1300, height = 900, scale = 1 } = {}) =>
  openPage(target, target.url, {
    scale,
    ready: async (page) => {
      await page.setViewportSize({ width, height });
      await page.waitForFunction(() => document.body.dataset.shellReady === 'true' && document.getElementById('status')?.textContent !== 'Loading…', null, { timeout: 30_000 });
    },
  });

const waitIdle = (page, id, timeout = 90_000) =>
  page.waitForFunction((id) => /^(Ready|Done)/.test(document.getElementById(id)?.textContent), id, { timeout });

/**
 * What the layout checks read from the page: sideways overflow, elements outside the window
 * (those inside a box that scrolls by itself excepted), the boxes that scroll sideways, clipped
 * content, tab buttons, drawn charts outside the window or their box or not laid out at their
 * size, chart errors.
 */
const layoutFacts = (page, id) =>
  page.evaluate(({ id, tabs }) => {
    const w = window.innerWidth;
    const dpr = window.devicePixelRatio || 1;
    const name = (e) => (e.id ? `#${e.id}` : `${e.tagName.toLowerCase()}${typeof e.className === 'string' && e.className.trim() ? `.${e.className.trim().split(/\s+/).join('.')}` : ''}`);
    const where = (e) => `${name(e)} in ${e.parentElement ? name(e.closest('[id]') || e.parentElement) : '-'}`;
    const scrolls = (e) => ['auto', 'scroll'].includes(getComputedStyle(e).overflowX);
    const shown = (e) => e.getClientRects().length > 0;
    const offTabs = tabs.filter((t) => {
      const b = document.getElementById(`tab-${t}`).getBoundingClientRect();
      return b.width === 0 || b.left < 0 || b.right > w + 0.5;
    });
    const panel = document.getElementById(`panel-${id}`);
    const outside = [];
    const scrollers = [];
    const clippedText = [];
    for (const e of [document.querySelector('header.top'), ...document.querySelector('header.top').querySelectorAll('*'), ...panel.querySelectorAll('*')]) {
      if (!shown(e)) continue;
      let inside = false;
      for (let p = e.parentElement; p && p !== document.body; p = p.parentElement) if (scrolls(p)) inside = true;
      if (inside) continue;
      const r = e.getBoundingClientRect();
      if (r.width > 0 && (r.left < -0.5 || r.right > w + 0.5)) outside.push(`${where(e)}: ${Math.round(r.left)} to ${Math.round(r.right)} px`);
      if (scrolls(e) && e.scrollWidth > e.clientWidth + 1 && !e.matches('.table-scroll, pre')) scrollers.push(`${where(e)}: ${e.scrollWidth} px in ${e.clientWidth}`);
      // Clipped: a box that hides what overflows it holding something wider, or a button or select
      // narrower than its own text.
      const hides = ['hidden', 'clip'].includes(getComputedStyle(e).overflowX) && !e.matches('.sr-only, progress, input, textarea, canvas');
      if ((hides || e.matches('button, select')) && e.scrollWidth > e.clientWidth + 1) clippedText.push(`${where(e)}: ${e.scrollWidth} px in ${e.clientWidth}`);
    }
    const charts = [];
    for (const c of panel.querySelectorAll('canvas')) {
      if (!shown(c) || c.dataset.drawn !== 'true') continue;
      const r = c.getBoundingClientRect();
      const box = c.parentElement.getBoundingClientRect();
      if (r.left < -0.5 || r.right > w + 0.5 || r.left < box.left - 0.5 || r.right > box.right + 0.5) charts.push(`#${c.id} at ${Math.round(r.left)} to ${Math.round(r.right)} px in its box ${Math.round(box.left)} to ${Math.round(box.right)}`);
      const ratio = Number(c.dataset.pixelRatio) || dpr;
      if (Math.abs(c.width - r.width * ratio) > 2 * ratio) charts.push(`#${c.id} is ${c.width} px wide for ${r.width.toFixed(0)} CSS px × ${ratio}`);
    }
    const cannot = [...panel.querySelectorAll('.status, p, .readout')].map((p) => p.textContent).filter((t) => /Cannot draw/.test(t || ''));
    return { scrollWidth: document.documentElement.scrollWidth, width: w, offTabs, outside, scrollers, clippedText, charts, cannot };
  }, { id, tabs: TABS });

for (const target of targets) {
  describe(`layout (${target.name})`, () => {
    for (const { width, scale } of [{ width: 360, scale: 1 }, { width: 768, scale: 1 }, { width: 1300, scale: 1 }, { width: 768, scale: 2 }]) {
      test(`every tab at ${width} px, DPR ${scale}, after its runs: no sideways scroll, nothing outside the window, charts drawn whole`, async () => {
        const { context, page, check } = await open(target, { width, scale });
        try {
          for (const id of TABS) {
            await page.click(`#tab-${id}`); // a real click: the tab button must be on screen
            assert.equal(await page.getAttribute(`#tab-${id}`, 'aria-selected'), 'true');
            await waitIdle(page, STATUS[id]);
            for (const job of JOBS[id]) {
              if (job.setup) await job.setup(page);
              for (const [field, value] of Object.entries(job.fields || {})) await page.fill(`#${field}`, value);
              const said = () => page.evaluate((job) => `${job.run} ${document.getElementById(job.run)?.disabled ? 'disabled' : 'enabled'}, ${job.status}: ${document.getElementById(job.status)?.textContent}`, job);
              await page.waitForFunction((run) => !document.getElementById(run)?.disabled, job.run, { timeout: 60_000 }).catch(async () => assert.fail(`${id}: Run stays disabled (${await said()})`));
              await page.click(`#${job.run}`);
              await page.waitForFunction((s) => /^Done/.test(document.getElementById(s)?.textContent), job.status, { timeout: 120_000 }).catch(async () => assert.fail(`${id}: not done (${await said()})`));
            }
            await page.waitForTimeout(200); // a resize-driven redraw, if any, settles
            assert.equal(await page.getAttribute(`#${CHART[id]}`, 'data-drawn'), 'true', `${id}: chart drawn`);
            const box = await page.locator(`#${CHART[id]}`).boundingBox();
            assert.ok(box && box.x >= 0 && box.x + box.width <= width + 0.5, `${id}: chart inside the window (${JSON.stringify(box)})`);
            const facts = await layoutFacts(page, id);
            if (scale === 1) await page.screenshot({ path: path.join(shots, `${target.name}-layout-${id}-${width}.png`), fullPage: true });
            assert.ok(facts.scrollWidth <= facts.width, `${id} at ${width} px: the page is ${facts.scrollWidth} px wide`);
            assert.deepEqual(facts.outside, [], `${id} at ${width} px: elements outside the window`);
            assert.deepEqual(facts.scrollers, [], `${id} at ${width} px: only tables and code scroll sideways`);
            assert.deepEqual(facts.clippedText, [], `${id} at ${width} px: nothing clipped`);
            assert.deepEqual(facts.offTabs, [], `${id} at ${width} px: every tab button inside the window`);
            assert.deepEqual(facts.charts, [], `${id} at ${width} px: charts whole and at their size`);
            assert.deepEqual(facts.cannot, [], `${id}: no chart error`);
          }
          check();
        } finally {
          await context.close();
        }
      });
    }

    test('reach: Run on screen at the bottom of every panel, tabs by Home/End/arrows, few Tab presses to the gearbox Run', async () => {
      const { context, page, check } = await open(target);
      try {
        for (const id of TABS) {
          await page.click(`#tab-${id}`);
          await waitIdle(page, STATUS[id]);
          await page.evaluate(() => window.scrollTo(0, document.documentElement.scrollHeight));
          await page.waitForTimeout(100);
          const { top, bottom, scrolled, height } = await page.evaluate((run) => {
            const b = document.getElementById(run).getBoundingClientRect();
            return { top: b.top, bottom: b.bottom, scrolled: window.scrollY, height: window.innerHeight };
          }, RUN[id]);
          assert.ok(scrolled > 0 || id === 'map', `${id}: the panel is taller than the window (scrolled ${scrolled} px)`);
          assert.ok(top >= 0 && bottom <= height, `${id}: Run inside the window after scrolling to the bottom (top ${top}, bottom ${bottom})`);
        }
        await page.evaluate(() => window.scrollTo(0, 0));
        // Tabs: one tab stop; arrows move and wrap, Home and End go to the ends.
        await page.click('#tab-single');
        const focused = () => page.evaluate(() => document.activeElement && document.activeElement.id);
        await page.keyboard.press('End');
        assert.equal(await focused(), 'tab-runup');
        assert.equal(await page.getAttribute('#tab-runup', 'aria-selected'), 'true');
        assert.ok(await page.locator('#panel-runup').isVisible());
        await page.keyboard.press('Home');
        assert.equal(await focused(), 'tab-single');
        await page.keyboard.press('ArrowLeft');
        assert.equal(await focused(), 'tab-runup', '← from the first tab wraps to the last');
        await page.keyboard.press('ArrowRight');
        assert.equal(await focused(), 'tab-single');
        assert.deepEqual(await page.evaluate(() => [...document.querySelectorAll('[role="tab"]')].filter((t) => t.tabIndex === 0).map((t) => t.id)), ['tab-single'], 'roving tabindex: one tab stop');
        // The gearbox's Run from the top of the page, by Tab alone.
        await page.click('#tab-gearbox');
        await waitIdle(page, 'gb-status');
        await page.evaluate(() => { document.activeElement && document.activeElement.blur(); window.scrollTo(0, 0); });
        let presses = 0;
        while (presses < 60 && (await focused()) !== 'gb-run') {
          await page.keyboard.press('Tab');
          presses += 1;
        }
        assert.equal(await focused(), 'gb-run', 'Tab reaches Run');
        assert.ok(presses <= 8, `Tab presses to the gearbox's Run: ${presses}`);
        await page.keyboard.press('Enter');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('gb-status')?.textContent), null, { timeout: 60_000 });
        check();
      } finally {
        await context.close();
      }
    });

    test('print: the current panel alone, charts at the page width, A4 and Letter', async () => {
      const { context, page, check } = await open(target);
      try {
        await page.click('#run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('status')?.textContent), null, { timeout: 60_000 });
        await page.click('#tab-gearbox');
        await waitIdle(page, 'gb-status');
        await page.click('#gb-run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('gb-status')?.textContent), null, { timeout: 60_000 });
        await page.emulateMedia({ media: 'print' });
        // The printable width of A4 (210 − 2 × 12 mm) and Letter (215.9 − 2 × 12 mm), at 96 px per inch.
        for (const [paper, mm] of [['A4', 186], ['Letter', 191.9]]) {
          const px = Math.floor((mm / 25.4) * 96);
          await page.setViewportSize({ width: px, height: 1000 });
          await page.waitForTimeout(100);
          const facts = await page.evaluate(() => {
            const shown = (sel) => [...document.querySelectorAll(sel)].filter((e) => e.getClientRects().length > 0).length;
            const chart = document.getElementById('gb-chart').getBoundingClientRect();
            const clipped = [...document.querySelectorAll('#panel-gearbox table')].filter((t) => t.getClientRects().length && t.scrollWidth > t.parentElement.clientWidth + 1).map((t) => t.id || t.className);
            return {
              scrollWidth: document.documentElement.scrollWidth,
              width: window.innerWidth,
              chrome: shown('header.top, #tabs, .action-bar, #gearbox-form, .chart-tools'),
              otherPanels: shown('#panel-single, #panel-bif, #panel-map, #panel-opt, #panel-runup'),
              chartWidth: chart.width,
              clipped,
            };
          });
          assert.ok(facts.scrollWidth <= facts.width, `${paper}: nothing overflows sideways (${facts.scrollWidth} > ${facts.width})`);
          assert.equal(facts.chrome, 0, `${paper}: no header, tabs, action bar, form or chart buttons`);
          assert.equal(facts.otherPanels, 0, `${paper}: only the panel shown`);
          assert.ok(facts.chartWidth >= facts.width * 0.9, `${paper}: the chart spans the page (${facts.chartWidth} of ${facts.width} px)`);
          assert.deepEqual(facts.clipped, [], `${paper}: no table clipped`);
        }
        await page.emulateMedia({ media: 'screen' });
        await page.setViewportSize({ width: 1300, height: 900 });
        for (const format of ['A4', 'Letter']) {
          const pdf = (await page.pdf({ format, printBackground: true })).toString('latin1');
          const pages = (pdf.match(/\/Type\s*\/Page(?![s\w])/g) || []).length;
          const images = (pdf.match(/\/Subtype\s*\/Image/g) || []).length;
          assert.ok(pages >= 1 && pages <= 4, `${format}: ${pages} pages for the gearbox panel`);
          assert.ok(images >= 1, `${format}: the chart is in the PDF (${images} images)`);
        }
        check();
      } finally {
        await context.close();
      }
    });
  });
}
