// End-to-end test of design A vs B (www/lib/compare.js, www/panels/compare.js) in the system
// Chromium, served and offline: on the single pair, Table 1 is pinned as A and the form with a
// smaller backlash runs as B; every chart's picture changes and its SVG export names both
// designs in its legend; the difference table's A, B and A − B are the two designs' own runs
// (analyseScenario of each pinned document, in the page) and its parameter diff lists only the
// backlash; the pinned pair survives a link round trip and Save/Load state in a fresh browser
// context; on the gearbox, a pinned gearbox and a changed one give a difference table whose
// totals are `gearbox()` of each document. No console error and no request outside the page.
// Screenshots (1300 px wide) go to tests/e2e/screenshots/.
// Run: E2E_TESTS=compare.test.mjs bash tests/e2e/run.sh
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import os from 'node:os';
import { readFileSync } from 'node:fs';
import { targets, openPage, shots } from './common.mjs';

const SINGLE_CHARTS = ['chart', 'phase-chart', 'poincare-chart', 'spectrum-chart'];

/** The page at `url`, once its shell has applied the address (and, unless a link runs it, its worker is ready). */
const open = (target, url = target.url, { idle = true } = {}) => openPage(target, url, {
  ready: (p) => p.waitForFunction((idle) => document.body.dataset.shellReady === 'true' && (!idle || document.getElementById('status')?.textContent === 'Ready.'), idle, { timeout: 30_000 }),
});

/** A hash of a canvas's pixels. */
const digest = (page, id) => page.evaluate((id) => {
  const c = /** @type {HTMLCanvasElement} */ (document.getElementById(id));
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let h = 2166136261;
  for (let i = 0; i < d.length; i++) h = Math.imul(h ^ d[i], 16777619) >>> 0;
  return h;
}, id);

/** The rows of a difference table: key → { a, b, diff } (SI numbers, null where none). */
const diffRows = (page, id) => page.evaluate((id) => {
  const num = (s) => (s === '' ? null : Number(s));
  return Object.fromEntries([...document.querySelectorAll(`#${id} tbody tr`)].map((tr) => [tr.dataset.key, { a: num(tr.dataset.a), b: num(tr.dataset.b), diff: num(tr.dataset.diff) }]));
}, id);

const pinsOf = async (page, panel) => JSON.parse(await page.getAttribute(`#${panel}-compare`, 'data-pins'));

/** The text of a download triggered by clicking `sel`, and its file. */
async function downloadOf(page, sel) {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click(sel)]);
  const file = path.join(os.tmpdir(), `rattlelab-e2e-${process.pid}-${Date.now()}-${dl.suggestedFilename()}`);
  await dl.saveAs(file);
  return { name: dl.suggestedFilename(), text: readFileSync(file, 'utf8'), file };
}

const compared = (page, status) => page.waitForFunction((id) => /A and B compared/.test(document.getElementById(id)?.textContent), status, { timeout: 120_000 });

for (const target of targets) {
  describe(`design A vs B (${target.name})`, () => {
    test('single pair: every chart draws A and B, the table is the two runs, the pair survives a link and Save/Load', async () => {
      const { context, page, check } = await open(target);
      let link;
      let saved;
      let rows;
      try {
        await page.click('#run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('status')?.textContent), null, { timeout: 60_000 });
        const before = {};
        for (const id of SINGLE_CHARTS) before[id] = await digest(page, id);
        assert.equal(await page.isVisible('#single-compare-table'), false, 'no table while nothing is pinned');

        await page.click('#single-pin-a');
        assert.equal((await pinsOf(page, 'single')).a.doc.pair.backlash, 0.0003, 'Table 1 pinned as A');
        await page.fill('#backlash', '0.1');
        await page.click('#run');
        await compared(page, 'status');

        // Every chart changed, and its SVG names both designs in its legend.
        for (const id of SINGLE_CHARTS) {
          assert.notEqual(await digest(page, id), before[id], `${id}: B drawn over A`);
          const svg = await downloadOf(page, `[data-export="${id}-svg"]`);
          assert.match(svg.text, /A: Table 1/, `${id}: legend names A`);
          assert.match(svg.text, /B: the form/, `${id}: legend names B`);
        }

        // The difference table is the two designs' own runs.
        rows = await diffRows(page, 'single-compare-table');
        const pins = await pinsOf(page, 'single');
        const runs = await page.evaluate(({ a }) => {
          const w = globalThis.rattlelabWasm;
          const go = () => true;
          const b = document.getElementById('single-compare').dataset.formDoc;
          return [JSON.stringify(a), b].map((json) => { const r = w.analyseScenario(json, 3, 400, 200, 512, go); return { motion: r.motion, metrics: r.metrics }; });
        }, { a: pins.a.doc });
        const [ra, rb] = runs;
        const expect = {
          impacts_per_period: [ra.motion.impacts_per_period, rb.motion.impacts_per_period],
          impacts_per_period_flank0: [ra.motion.impacts_per_period_by_flank[0], rb.motion.impacts_per_period_by_flank[0]],
          period: [ra.motion.period, rb.motion.period],
          lyapunov_per_period: [ra.motion.lyapunov_per_period, rb.motion.lyapunov_per_period],
          impact_rate_hz: [ra.metrics.impact_rate_hz, rb.metrics.impact_rate_hz],
          rms_intensity_ns: [ra.metrics.rms_intensity_ns, rb.metrics.rms_intensity_ns],
          max_abs_intensity_ns: [ra.metrics.max_abs_intensity_ns, rb.metrics.max_abs_intensity_ns],
          dissipated_power_w: [ra.metrics.dissipated_power_w, rb.metrics.dissipated_power_w],
        };
        for (const [key, [a, b]] of Object.entries(expect)) {
          assert.ok(rows[key], `row ${key}`);
          assert.equal(rows[key].a, a, `${key}: A`);
          assert.equal(rows[key].b, b, `${key}: B`);
          assert.equal(rows[key].diff, a === null || b === null ? null : a - b, `${key}: A − B`);
        }
        assert.notEqual(rows.impact_rate_hz.diff, 0, 'the backlash changes the rattle');
        const paths = await page.$$eval('#single-compare-params-table tbody tr', (trs) => trs.map((tr) => tr.dataset.path));
        assert.deepEqual(paths, ['pair.backlash'], 'the parameter diff lists only the backlash');
        await page.locator('#single-compare').screenshot({ path: path.join(shots, `compare-single-table-${target.name}.png`) });
        await page.screenshot({ path: path.join(shots, `compare-single-${target.name}.png`), fullPage: true });

        // The link and the saved state hold the pair.
        await page.click('#copy-link');
        link = page.url();
        assert.match(link, /#state=/);
        saved = await downloadOf(page, '#save-state');
        const doc = JSON.parse(saved.text);
        assert.equal(doc.state.pins.a.doc.pair.backlash, 0.0003);
        assert.equal(doc.state.scenario.pair.backlash, 0.0001);
        check();
      } finally {
        await context.close();
      }

      // A fresh context from the link: the same pair, the same table.
      const b = await open(target, link, { idle: false });
      try {
        await compared(b.page, 'status');
        assert.deepEqual(await pinsOf(b.page, 'single'), JSON.parse(saved.text).state.pins, 'pins after the link');
        assert.deepEqual(await diffRows(b.page, 'single-compare-table'), rows, 'the same difference table after the link');
        b.check();
      } finally {
        await b.context.close();
      }
      // Embedded (the embed mode of the same link): the one chart draws A and B.
      const embedded = new URL(link);
      embedded.searchParams.set('embed', 'time-response');
      const e = await open(target, embedded.href, { idle: false });
      try {
        await compared(e.page, 'status');
        assert.equal(await e.page.isVisible('#single-compare'), false, 'embed mode shows the chart only');
        const svg = await downloadOf(e.page, '[data-export="chart-svg"]');
        assert.match(svg.text, /A: Table 1/, 'embedded: legend names A');
        assert.match(svg.text, /B: the form/, 'embedded: legend names B');
        await e.page.screenshot({ path: path.join(shots, `compare-embed-${target.name}.png`) });
        e.check();
      } finally {
        await e.context.close();
      }
      // And from the saved file.
      const c = await open(target);
      try {
        await c.page.setInputFiles('#load-state-file', saved.file);
        await compared(c.page, 'status');
        assert.deepEqual(await pinsOf(c.page, 'single'), JSON.parse(saved.text).state.pins, 'pins after Load state');
        assert.deepEqual(await diffRows(c.page, 'single-compare-table'), rows, 'the same difference table after Load state');
        // Clear: no comparison, the charts draw one design.
        await c.page.click('#single-pin-clear');
        assert.equal(await pinsOf(c.page, 'single'), null);
        assert.equal(await c.page.isVisible('#single-compare-table'), false);
        c.check();
      } finally {
        await c.context.close();
      }
    });

    test('gearbox: a pinned gearbox and a changed one, the chart draws both, the table is gearbox() of each', async () => {
      const { context, page, check } = await open(target, `${target.url}#gearbox`);
      try {
        await page.waitForFunction(() => document.getElementById('gb-status')?.textContent === 'Ready.', null, { timeout: 30_000 });
        await page.click('#gb-run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('gb-status')?.textContent), null, { timeout: 120_000 });
        const before = await digest(page, 'gb-chart');
        await page.click('#gearbox-pin-a');
        await page.fill('#gb-s2-backlash', '0.1');
        await page.click('#gb-run');
        await compared(page, 'gb-status');
        assert.notEqual(await digest(page, 'gb-chart'), before, 'B drawn over A');
        const svg = await downloadOf(page, '[data-export="gb-chart-svg"]');
        assert.match(svg.text, /A: Table 2/);
        assert.match(svg.text, /B: the form/);
        const rows = await diffRows(page, 'gearbox-compare-table');
        const pins = await pinsOf(page, 'gearbox');
        const [ra, rb] = await page.evaluate(({ a }) => {
          const w = globalThis.rattlelabWasm;
          // The form's document is the one the last run computed: the stage table as it stands.
          const b = document.getElementById('gearbox-compare').dataset.formDoc;
          return [w.gearbox(JSON.stringify(a)), w.gearbox(b)];
        }, { a: pins.a.doc });
        assert.equal(rows.worst_db.a, ra.worst_db);
        assert.equal(rows.worst_db.b, rb.worst_db);
        assert.equal(rows.worst_db.diff, ra.worst_db - rb.worst_db);
        for (const s of ra.speeds) {
          const t = rows[`speed${s.speed}.total_db`];
          const sb = rb.speeds.find((x) => x.speed === s.speed);
          assert.equal(t.a, s.total_db, `speed ${s.speed}: A total`);
          assert.equal(t.diff, s.total_db - sb.total_db, `speed ${s.speed}: A − B`);
          for (const i of s.idlers) assert.equal(rows[`speed${s.speed}.stage${i.stage}.level_db`].a, i.level_db);
        }
        const paths = await page.$$eval('#gearbox-compare-params-table tbody tr', (trs) => trs.map((tr) => tr.dataset.path));
        assert.deepEqual(paths, ['stages[2].backlash'], 'only the 3rd stage backlash differs');
        await page.screenshot({ path: path.join(shots, `compare-gearbox-${target.name}.png`), fullPage: true });
        check();
      } finally {
        await context.close();
      }
    });

    test('optimisation: the initial and the best design pinned as A and B in the Gearbox tab', async () => {
      const { context, page, check } = await open(target);
      try {
        await page.click('#tab-opt');
        await page.waitForFunction(() => document.getElementById('opt-status')?.textContent === 'Ready.', null, { timeout: 30_000 });
        for (const box of await page.locator('#opt-vars input[type="checkbox"]').all()) await box.uncheck();
        await page.locator('tr[data-parameter="stages[0].mass"] input[type="checkbox"]').check();
        for (const alg of ['sa', 'ga', 'sbo']) await page.locator(`#opt-alg-${alg}`).uncheck();
        await page.fill('#opt-budget', '10');
        await page.fill('#opt-transient', '20');
        await page.fill('#opt-record', '10');
        await page.click('#opt-run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('opt-status')?.textContent), null, { timeout: 180_000 });
        await page.click('#opt-compare');
        await page.waitForFunction(() => !document.getElementById('panel-gearbox').hidden);
        await compared(page, 'gb-status');
        const pins = await pinsOf(page, 'gearbox');
        assert.equal(pins.a.label, 'initial design');
        assert.match(pins.b.label, /^best \(DE\)$/);
        const paths = await page.$$eval('#gearbox-compare-params-table tbody tr', (trs) => trs.map((tr) => tr.dataset.path));
        assert.ok(paths.includes('stages[0].mass'), `the optimised mass differs (${paths})`);
        assert.ok(paths.every((p) => p === 'stages[0].mass' || p === 'notes' || /^stages\[0\]\.drag/.test(p)), `only the optimised variable (and the notes) differ: ${paths}`);
        const rows = await diffRows(page, 'gearbox-compare-table');
        const [ra, rb] = await page.evaluate(({ a, b }) => [a, b].map((d) => globalThis.rattlelabWasm.gearbox(JSON.stringify(d)).worst_db), { a: pins.a.doc, b: pins.b.doc });
        assert.equal(rows.worst_db.a, ra);
        assert.equal(rows.worst_db.b, rb);
        assert.ok(await page.evaluate(() => document.getElementById('gb-chart').dataset.drawn === 'true'), 'the gearbox chart is drawn');
        check();
      } finally {
        await context.close();
      }
    });
  });
}
