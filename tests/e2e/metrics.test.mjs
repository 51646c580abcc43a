// End-to-end test of the single-pair rattle metrics table and the engine-order form
// (www/panels/engine.js) in the system Chromium, served and offline. Table 1 runs and the metrics
// table agrees with the core's own `simulate` of the same scenario JSON and with the impacts it
// lists (rate × recorded time = impacts; the largest intensity the summary's). The engine form
// builds 4 cylinders, 4 strokes, 1500 rpm, order 2 into T = 80 ms and harmonic 4 (50 Hz), keeps
// the engine in the scenario beside its harmonics until they are edited, converts a % amplitude
// exactly (2 % at 1500 rpm is π rad/s), refuses a half order for two strokes naming the field,
// and an engine scenario runs. Screenshots go to tests/e2e/screenshots/.
// Run: E2E_TESTS=metrics.test.mjs bash tests/e2e/run.sh
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { targets, openPage, shots } from './common.mjs';

const text = (page, sel) => page.locator(sel).textContent();
const scenarioJson = async (page) => JSON.parse(await text(page, '#scenario-json'));

const open = (target) =>
  openPage(target, target.url, {
    ready: (page) => page.waitForFunction(() => document.getElementById('status')?.textContent === 'Ready.', null, { timeout: 20_000 }),
  });

async function run(page) {
  await page.click('#run');
  await page.waitForFunction(() => /^Done/.test(document.getElementById('status')?.textContent), null, { timeout: 30_000 });
}

/** The metrics table's cells as numbers. */
async function metricsShown(page) {
  const out = {};
  for (const k of ['rate', 'rms', 'max', 'power', 'tail']) out[k] = Number(await text(page, `#me-${k}`));
  return out;
}

/** The engine form's single order row: order, amplitude and unit. */
async function setOrder(page, order, amplitude, unit) {
  const row = page.locator('#engine-orders tr').first();
  await row.locator('[data-key="order"]').fill(String(order));
  await row.locator('[data-key="amplitude"]').fill(String(amplitude));
  await row.locator('[data-key="unit"]').selectOption(unit);
}

for (const target of targets) {
  describe(`rattle metrics and engine form (${target.name})`, () => {
    test('the metrics table agrees with the run; the engine form builds exact harmonics', async () => {
      const { context, page, check } = await open(target);
      try {
        assert.equal(await text(page, '#me-rate'), '–', 'empty before a run');
        await run(page);
        const shown = await metricsShown(page);
        const json = await text(page, '#scenario-json');
        const core = await page.evaluate((j) => {
          const r = rattlelabWasm.simulate(j);
          const s = JSON.parse(j);
          return { metrics: r.metrics, impacts: r.impacts.length, dt: s.run.record_periods * s.excitation.period, max: r.summary.max_abs_intensity };
        }, json);
        const same = (a, b, digits) => assert.equal(a, Number(b.toPrecision(digits)), `${a} vs ${b}`);
        same(shown.rate, core.metrics.impact_rate_hz, 4);
        same(shown.rate, core.impacts / core.dt, 4);
        same(shown.max, core.max, 4);
        same(shown.rms, core.metrics.rms_intensity_ns, 4);
        same(shown.power, core.metrics.dissipated_power_w * 1e3, 4);
        same(shown.tail, core.metrics.tail_power_w * 1e3, 3);
        assert.ok(shown.rms > 0 && shown.rms <= shown.max, 'RMS within (0, largest]');
        assert.equal(Number(await text(page, '#sum-ipp')) * (1 / 0.08), shown.rate, 'rate = impacts per period / T');

        // The engine form: 4 cylinders, 4 strokes, 1500 rpm, order 2 at 3 rad/s.
        await page.click('#engine-form summary');
        await page.fill('#engine-rpm', '1500');
        await page.fill('#engine-cylinders', '4');
        await page.selectOption('#engine-strokes', '4');
        await setOrder(page, 2, 3, 'rad/s');
        await page.click('#engine-build');
        assert.equal(await page.locator('#period').inputValue(), '80', 'T = 80 ms');
        assert.equal(await page.locator('#harmonics tr').count(), 1);
        assert.equal(await page.locator('#h-order-0').inputValue(), '4', 'order 2 of a 2-revolution cycle');
        assert.equal(await page.locator('#h-amplitude-0').inputValue(), '3');
        assert.match(await text(page, '#engine-note'), /T = 80\.0000 ms, harmonic order 4 /);
        let doc = await scenarioJson(page);
        assert.equal(doc.excitation.period, 0.08);
        assert.equal(doc.excitation.harmonics[0].order / doc.excitation.period, 50, 'harmonic 4 of 80 ms is 50 Hz');
        assert.deepEqual(doc.excitation.engine, { rpm: 1500, cylinders: 4, strokes: 4, orders: [{ order: 2, amplitude: 3, phase: 0 }] },
          'the scenario keeps the engine beside its harmonics');
        assert.ok(await page.locator('#run').isEnabled(), 'the engine scenario validates');
        await page.locator('#scenario-form').screenshot({ path: path.join(shots, `${target.name}-engine-form.png`) });

        // % of the mean speed: 2 % of 2π · 1500 / 60 = 50π rad/s is π rad/s.
        await setOrder(page, 2, 2, '%');
        await page.click('#engine-build');
        doc = await scenarioJson(page);
        const a = doc.excitation.harmonics[0].amplitude;
        assert.ok(Math.abs(a - Math.PI) <= 2 * Number.EPSILON * Math.PI, `2 % at 1500 rpm = ${a} rad/s`);
        assert.equal(doc.excitation.engine.orders[0].amplitude_percent, 2);

        // A half order needs four strokes: refused by its field, the form unchanged.
        await page.selectOption('#engine-strokes', '2');
        await setOrder(page, 1.5, 1, 'rad/s');
        await page.click('#engine-build');
        assert.match(await text(page, '#engine-error'), /^orders\[0\]\.order must be a positive whole number .*four strokes/);
        assert.equal(await page.locator('#period').inputValue(), '80', 'the harmonics stay');
        // Two strokes: the cycle is one revolution, 40 ms at 1500 rpm; order 1 is harmonic 1.
        await setOrder(page, 1, 1, 'rad/s');
        await page.click('#engine-build');
        assert.equal(await text(page, '#engine-error'), '');
        assert.equal(await page.locator('#period').inputValue(), '40');
        assert.equal(await page.locator('#h-order-0').inputValue(), '1');

        // Editing a harmonic by hand drops the engine from the scenario.
        await setOrder(page, 2, 3, 'rad/s');
        await page.selectOption('#engine-strokes', '4');
        await page.click('#engine-build');
        assert.ok((await scenarioJson(page)).excitation.engine, 'kept while unchanged');
        await run(page);
        const engineRun = await metricsShown(page);
        assert.ok(engineRun.rate > 0, 'the engine scenario rattles');
        await page.locator('section.results .panel').nth(1).screenshot({ path: path.join(shots, `${target.name}-metrics.png`) });
        await page.fill('#h-amplitude-0', '2.5');
        doc = await scenarioJson(page);
        assert.equal(doc.excitation.engine, undefined, 'edited harmonics are no longer the engine\'s');
        assert.equal(doc.excitation.harmonics[0].amplitude, 2.5);
        check();
      } finally {
        await context.close();
      }
    });
  });
}
