// End-to-end test of what a failed run leaves behind, on every panel, for the served page and the
// offline file (run through tests/e2e/run.sh): after one successful run (the work limit's line is
// shown next to Run before it), each of a bad field value, a value over the core's range, a run
// over the work limit (one run's, or a sweep's, map's or optimisation's job limit), on the single
// pair more recorded periods than the phase map samples, and a Cancel in the middle of a long run
// leaves the result as it was — the charts' pixels, the summary or table, an export's bytes (CSV,
// and SVG on the single pair), the address (the link of the result shown) and Save state (which,
// while the form is invalid, saves the result's state) — and the field and the status line name
// what went wrong by the field's label, before Run. The same run afterwards draws the same pixels.
// Screenshots of each panel after its failed runs go to E2E_SCREENSHOTS.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { openPage, shots, targets } from './common.mjs';

const open = (target) =>
  openPage(target, target.url, {
    ready: (page) => page.waitForFunction(() => document.body.dataset.shellReady === 'true', null, { timeout: 20_000 }),
  });

const text = (page, sel) => page.locator(sel).textContent();
const statusOf = (page, id) => page.evaluate((id) => {
  const el = document.getElementById(id);
  return { text: el.textContent, error: el.classList.contains('error') };
}, id);
const waitStatus = (page, id, re, timeout = 60_000) =>
  page.waitForFunction(([id, src]) => new RegExp(src).test(document.getElementById(id)?.textContent), [id, re.source], { timeout });

/** The bytes of a download triggered by clicking `sel`, as text. On the offline file, after a
 * burst of downloads, Chromium has now and then let one click pass without a download event (seen
 * in 2 of 5 CI runs, never when the suite runs alone); the click is then made again, at most
 * twice more, so that what is compared is still the bytes the page offers. */
async function downloadOf(page, sel) {
  for (let attempt = 0; ; attempt++) {
    try {
      const [download] = await Promise.all([page.waitForEvent('download', { timeout: 20_000 }), page.click(sel)]);
      const file = path.join(os.tmpdir(), `rattlelab-e2e-${process.pid}-${Date.now()}-${download.suggestedFilename()}`);
      await download.saveAs(file);
      return readFileSync(file, 'utf8');
    } catch (e) {
      if (attempt >= 2 || !(e instanceof Error) || e.name !== 'TimeoutError') throw e;
      console.log(`# ${sel}: no download event within 20 s (attempt ${attempt + 1}); clicking again`);
    }
  }
}

/** A hash of a canvas's pixels, with its size and count of non-white pixels. */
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
    return { hash: h, drawn, width: c.width, height: c.height, exportable: c.dataset.drawn === 'true' };
  }, id);
}

/**
 * What a panel's result is made of, as the user sees and exports it: every chart's pixels, the
 * summary or table text, the exports' bytes and the address.
 */
async function snapshot(page, p) {
  const out = { href: await page.evaluate(() => location.href) };
  for (const c of p.canvases) out[`chart ${c}`] = await canvasDigest(page, c);
  for (const t of p.texts) out[`text ${t}`] = await text(page, t);
  for (const e of p.exports) out[`export ${e}`] = await downloadOf(page, e);
  return out;
}

/** Asserts the result is the one of `before`, naming the step. */
async function assertKept(page, p, before, step) {
  const now = await snapshot(page, p);
  for (const key of Object.keys(before)) assert.deepEqual(now[key], before[key], `${p.name}, after ${step}: ${key} unchanged`);
  assert.ok(before[`chart ${p.canvases[0]}`].drawn > 1000 && before[`chart ${p.canvases[0]}`].exportable, `${p.name}: the result was drawn`);
}

/** Presses Run on a form with an invalid field: nothing starts, the focus goes to that field. */
async function refuse(page, p, fieldId) {
  await page.locator('body').focus();
  await page.click(p.run);
  await page.waitForFunction((id) => document.activeElement && document.activeElement.id === id, fieldId, { timeout: 2_000 }).catch(async (e) => {
    throw new Error(`${p.name}: the focus is on #${await page.evaluate(() => document.activeElement && document.activeElement.id)}, not #${fieldId} (${e.message})`);
  });
  assert.ok(await page.locator(p.cancel).isDisabled(), `${p.name}: no run started`);
}

/** Starts a long run, waits until it is under way, and cancels it. */
async function cancelMidRun(page, p) {
  await page.click(p.run);
  await waitStatus(page, p.status, /^Running/);
  await page.waitForTimeout(p.cancelAfterMs);
  assert.ok(await page.locator(p.cancel).isEnabled(), `${p.name}: still running when Cancel is pressed`);
  await page.click(p.cancel);
  await waitStatus(page, p.status, /^Cancelled/, 10_000);
  await page.waitForTimeout(400); // nothing more arrives after a cancel
  assert.match(await text(page, `#${p.status}`), /^Cancelled/);
}

/** Waits until the panel can run again (its worker restarted after a cancel). */
const runnable = (page, p) => page.waitForFunction((sel) => !document.querySelector(sel).disabled, p.run, { timeout: 20_000 });

/** Fills the fields { id: value } and returns their values before. */
async function fill(page, fields) {
  const old = {};
  for (const [id, v] of Object.entries(fields)) {
    old[id] = await page.locator(`#${id}`).inputValue();
    await page.fill(`#${id}`, v);
  }
  return old;
}

// One entry per panel: how to reach it and make a short successful run, what its result is made
// of, and its failing runs (a bad value, a value over the core's limit, and a long run to cancel).
const PANELS = [
  {
    name: 'single pair',
    limits: '#limits',
    tab: '#tab-single',
    run: '#run',
    cancel: '#cancel',
    status: 'status',
    canvases: ['chart', 'spectrum-chart'],
    texts: ['#summary', '#motion', '#peaks'],
    exports: ['#single-impacts-csv', '[data-export="chart-svg"]'],
    async setup(page) {
      await page.waitForFunction(() => document.getElementById('status')?.textContent === 'Ready.', null, { timeout: 20_000 });
    },
    bad: { fields: { backlash: '-0.1' }, focus: 'backlash', message: ['#backlash-error', /^Backlash must be greater than 0 mm$/], status: /Backlash/ },
    over: { fields: { record_periods: '1000000000' }, focus: 'record_periods', message: ['#record_periods-error', /^Recorded periods must be/], status: /Recorded periods/ },
    // Order 1000 makes 2000 search segments a period: 100,000 recorded periods are over the work
    // limit, and the core says how many fit.
    work: { fields: { 'h-order-0': '1000', record_periods: '100000' }, focus: 'record_periods', message: ['#record_periods-error', /^Recorded periods must be at most \d+ with these harmonics/], status: /Recorded periods/ },
    // Within the scenario's limits, but more than the phase map's samples (it samples every
    // recorded period 200 times): refused before Run in the form's words (it used to trap).
    charts: { fields: { record_periods: '20000' }, focus: 'record_periods', message: ['#record_periods-error', /^Recorded periods must be at most [\d,]+ \(the phase map samples every recorded period 200 times\)$/], status: /Recorded periods/ },
    // A chaotic orbit (drag 0.05 N) is computed period by period: long enough to cancel.
    long: { fields: { drag_force: '0.05', transient_periods: '1000000' } },
    cancelAfterMs: 300,
  },
  {
    name: 'gearbox',
    limits: '#gb-limits',
    tab: '#tab-gearbox',
    run: '#gb-run',
    cancel: '#gb-cancel',
    status: 'gb-status',
    canvases: ['gb-chart'],
    texts: ['#gb-results', '#gb-results-note'],
    exports: ['#gb-csv'],
    async setup(page) {
      await page.waitForFunction(() => /^Ready\./.test(document.getElementById('gb-status')?.textContent), null, { timeout: 20_000 });
    },
    bad: { fields: { 'gb-s2-backlash': '-1' }, focus: 'gb-s2-backlash', message: ['#gb-s2-error', /backlash must be greater than 0 mm/], status: /backlash/ },
    over: { fields: { 'gb-h-order-0': '10000000' }, focus: 'gb-h-order-0', message: ['#gb-harmonics-error', /^Harmonic 1 order must be/], status: /Harmonic 1 order|order/ },
    // The largest order allowed, with the gearbox's own 200 + 100 periods: over the work limit.
    work: { fields: { 'gb-h-order-0': '100000' }, focus: 'gb-h-order-0', message: ['#gb-harmonics-error', /^Harmonic 1 order: each idler run is over the work limit/], status: /order/ },
    // Order 100 makes each idler's drive 100 times as busy: long enough to cancel.
    long: { fields: { 'gb-h-order-0': '100' } },
    cancelAfterMs: 300,
  },
  {
    name: 'bifurcation',
    limits: '#bif-limits',
    tab: '#tab-bif',
    run: '#bif-run',
    cancel: '#bif-cancel',
    status: 'bif-status',
    canvases: ['bif-chart'],
    texts: ['#bif-summary'],
    exports: ['#bif-csv'],
    async setup(page) {
      await page.waitForFunction(() => document.getElementById('bif-status')?.textContent === 'Ready.', null, { timeout: 20_000 });
      await fill(page, { 'bif-steps': '8', 'bif-transient': '40', 'bif-record': '20' });
    },
    bad: { fields: { 'bif-steps': '0' }, focus: 'bif-steps', message: ['#bif-range-error', /^Values must be/], status: /Values/ },
    over: { fields: { 'bif-record': '1000000000' }, focus: 'bif-record', message: ['#bif-run-error', /^Recorded periods must be/], status: /Recorded periods/ },
    // 10,000 values of a million periods each: over the job limit, the core says how many values fit.
    work: { fields: { 'bif-steps': '10000', 'bif-transient': '1000000' }, focus: 'bif-steps', message: ['#bif-range-error', /^Values must be at most \d+ for this scenario/], status: /Values/ },
    long: { fields: { 'bif-steps': '400', 'bif-transient': '20000' } },
    cancelAfterMs: 800,
  },
  {
    name: 'regime map',
    limits: '#map-limits',
    tab: '#tab-map',
    run: '#map-run',
    cancel: '#map-cancel',
    status: 'map-status',
    canvases: ['map-chart'],
    texts: [],
    exports: ['#map-csv'],
    async setup(page) {
      await page.waitForFunction(() => document.getElementById('map-status')?.textContent === 'Ready.', null, { timeout: 20_000 });
      await fill(page, { 'map-x-steps': '4', 'map-y-steps': '3', 'map-transient': '30', 'map-record': '10' });
    },
    bad: { fields: { 'map-x-steps': '0' }, focus: 'map-x-steps', message: ['#map-error', /X values must be/], status: /X values/ },
    over: { fields: { 'map-record': '1000000000' }, focus: 'map-record', message: ['#map-error', /Recorded periods must be/], status: /Recorded periods/ },
    work: { fields: { 'map-x-steps': '100', 'map-y-steps': '100', 'map-transient': '1000000' }, focus: 'map-y-steps', message: ['#map-error', /Y values must be at most \d+ for this scenario/], status: /Y values/ },
    long: { fields: { 'map-x-steps': '40', 'map-y-steps': '40', 'map-transient': '5000' } },
    cancelAfterMs: 800,
  },
  {
    name: 'optimisation',
    limits: '#opt-limits',
    tab: '#tab-opt',
    run: '#opt-run',
    cancel: '#opt-cancel',
    status: 'opt-status',
    canvases: ['opt-conv', 'opt-totals'],
    texts: ['#opt-results'],
    exports: ['#opt-csv'],
    async setup(page) {
      await page.waitForFunction(() => document.getElementById('opt-status')?.textContent === 'Ready.', null, { timeout: 20_000 });
      for (const box of await page.locator('#opt-vars input[type="checkbox"]').all()) await box.uncheck();
      for (const p of ['stages[0].mass', 'stages[2].mass']) await page.locator(`tr[data-parameter="${p}"] input[type="checkbox"]`).check();
      for (const a of ['de', 'sa', 'ga', 'sbo']) await page.locator(`#opt-alg-${a}`)[a === 'de' || a === 'sa' ? 'check' : 'uncheck']();
      await fill(page, { 'opt-budget': '12', 'opt-transient': '20', 'opt-record': '10' });
    },
    bad: { fields: { 'opt-budget': '5' }, focus: 'opt-budget', message: ['#opt-budget-error', /^True evaluations must be/], status: /True evaluations/ },
    over: { fields: { 'opt-record': '1000000000' }, focus: 'opt-record', message: ['#opt-record-error', /^Recorded periods per idler run must be|^Recorded periods/], status: /Recorded periods/ },
    work: { fields: { 'opt-budget': '100000', 'opt-transient': '10000' }, focus: 'opt-budget', message: ['#opt-budget-error', /^True evaluations must be at most \d+ for this scenario/], status: /True evaluations/ },
    // One seed and 2000 evaluations: the preset's 10 seeds and two operating cases would put a
    // larger run over the optimisation's work limit, and Run would be refused.
    long: { fields: { 'opt-budget': '2000', 'opt-transient': '200', 'opt-record': '100', 'opt-seeds': '1' } },
    cancelAfterMs: 700,
  },
];

for (const target of targets) {
  describe(`failed runs keep the result (${target.name})`, () => {
    for (const p of PANELS) {
      test(`${p.name}: a bad value, a value over the limit and a cancel leave the result, its exports and its link`, async () => {
        const { context, page, check } = await open(target);
        try {
          await page.click(p.tab);
          await p.setup(page);
          await page.click(p.run);
          await waitStatus(page, p.status, /^Done/);
          await page.waitForFunction(() => location.hash.startsWith('#state='), null, { timeout: 5_000 });
          const before = await snapshot(page, p);
          // The work limit is shown next to Run before any run, from the core's estimate.
          assert.match(await text(page, p.limits), /of the work limit/, `${p.name}: the work line`);
          assert.match(before.href, /#state=/, 'the result\'s state is in the address');
          const saved = await downloadOf(page, '#save-state');

          for (const kind of ['bad', 'over', 'work', 'charts']) {
            const step = p[kind];
            if (!step) continue;
            const old = await fill(page, step.fields);
            assert.match(await text(page, step.message[0]), step.message[1], `${p.name}: the ${kind} value is named next to its field before Run`);
            await refuse(page, p, step.focus);
            const st = await statusOf(page, p.status);
            assert.ok(st.error, `${p.name}: the status is an error`);
            assert.match(st.text, step.status, `${p.name}: the status names the field (${st.text})`);
            await assertKept(page, p, before, `a ${kind} value`);
            // The form is invalid: Save state saves the result shown, as it was saved before.
            assert.equal(await downloadOf(page, '#save-state'), saved, `${p.name}: Save state after a ${kind} value`);
            assert.match(await text(page, '#share-status'), /the result shown/);
            if (kind !== 'over') await page.screenshot({ path: path.join(shots, `${target.name}-failure-${p.name.replace(' ', '-')}-${kind}.png`), fullPage: true });
            await fill(page, old);
          }

          const old = await fill(page, p.long.fields);
          await runnable(page, p);
          await cancelMidRun(page, p);
          await assertKept(page, p, before, 'a cancel');
          await page.screenshot({ path: path.join(shots, `${target.name}-failure-${p.name.replace(' ', '-')}-cancelled.png`), fullPage: true });
          await fill(page, old);

          // And the next run works, to the same result.
          await runnable(page, p);
          await page.click(p.run);
          await waitStatus(page, p.status, /^Done/);
          const again = await snapshot(page, p);
          for (const c of p.canvases) assert.equal(again[`chart ${c}`].hash, before[`chart ${c}`].hash, `${p.name}: the same run draws the same ${c}`);
          check();
        } finally {
          await context.close();
        }
      });
    }
  });
}
