// End-to-end test of the rattlelab page in the system Chromium (playwright-core, never a
// downloaded browser). Run through tests/e2e/run.sh, which serves www/ and sets:
//   E2E_SERVED_URL  http://127.0.0.1:PORT/   (www/ over http)
//   E2E_FILE_URL    file:///…/dist/rattlelab.html   (the offline bundle)
//   CHROMIUM        the browser binary (default /usr/bin/chromium)
//   E2E_SCREENSHOTS folder for screenshots (default tests/e2e/screenshots)
//
// For both targets: the page opens with Table 1, Run completes and draws a non-blank chart with
// a summary; an invalid backlash is reported next to its field and Run is refused (focus moves to it); Cancel stops a
// long run and a new run works afterwards; the gearbox panel loads Table 2, runs all five speeds
// and draws its chart, re-runs to other totals after a backlash edit, reports an invalid cell next
// to it and refuses to run, and opens a clicked idler (table or chart) in the single-pair panel,
// where it runs to the intensity the gearbox reported; no console errors; no requests outside the
// page's own files. The analysis tabs: the single-pair run also draws the phase map, Poincaré map and
// spectrum (12.5 Hz first) with the motion summary; a short sweep-backlash sweep runs on the worker
// pool (cold, then continuation both ways), draws, and exports CSV with units and JSON; Cancel
// stops a 400-value sweep; a 6 × 5 regime map runs and draws in every metric and exports CSV.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { canvasStats, openPage, shots, targets } from './common.mjs';

/** Opens the page and waits for the single-pair panel to be ready. */
const open = (target) =>
  openPage(target, target.url, {
    ready: (page) => page.waitForFunction(() => document.getElementById('status')?.textContent === 'Ready.', null, { timeout: 20_000 }),
  });


/** Opens the gearbox tab and waits for its worker (ready, or done with an earlier run). */
async function openGearbox(page) {
  await page.click('#tab-gearbox');
  assert.equal(await page.locator('#tab-gearbox').getAttribute('aria-selected'), 'true');
  assert.ok(await page.locator('#panel-gearbox').isVisible(), 'gearbox panel shown');
  assert.ok(!(await page.locator('#panel-single').isVisible()), 'single-pair panel hidden');
  await page.waitForFunction(() => /^(Ready\.|Done)/.test(document.getElementById('gb-status')?.textContent), null, {
    timeout: 20_000,
  });
}

/** Runs the gearbox and returns per speed { total, worst, idlers: [{ stage, level, intensity, ipp, dominant }] }. */
async function runGearbox(page) {
  await page.click('#gb-run');
  await page.waitForFunction(() => /^Done/.test(document.getElementById('gb-status')?.textContent), null, {
    timeout: 60_000,
  });
  return page.evaluate(() =>
    [...document.querySelectorAll('#gb-results tbody tr')].map((tr) => ({
      total: parseFloat(tr.querySelector('td.total').textContent),
      worst: tr.classList.contains('worst'),
      idlers: [...tr.querySelectorAll('button.idler')].map((b) => {
        const sub = b.querySelector('.sub').textContent;
        return {
          stage: Number(b.dataset.stage),
          speed: Number(b.dataset.speed),
          level: parseFloat(b.querySelector('.lvl').textContent.replace('▲', '')),
          intensity: parseFloat(sub),
          ipp: Number(/· ([\d.]+)\/period/.exec(sub)[1]),
          dominant: b.classList.contains('dominant'),
        };
      }),
      engaged: tr.querySelectorAll('td.engaged').length,
    })),
  );
}

/** Opens the Optimisation tab and waits for its form. */
async function openOptimisation(page) {
  await page.click('#tab-opt');
  assert.ok(await page.locator('#panel-opt').isVisible(), 'optimisation panel shown');
  await page.waitForFunction(() => document.getElementById('opt-status')?.textContent === 'Ready.', null, { timeout: 20_000 });
}

const rowInput = (parameter, which) => `tr[data-parameter="${parameter}"] input[id^="opt-${which}-"]`;

/** A small problem: masses of stages 1 and 3 only, budget 12, 20 + 10 periods. */
async function smallProblem(page) {
  for (const box of await page.locator('#opt-vars input[type="checkbox"]').all()) await box.uncheck();
  for (const p of ['stages[0].mass', 'stages[2].mass']) {
    await page.locator(`tr[data-parameter="${p}"] input[type="checkbox"]`).check();
  }
  await page.fill('#opt-budget', '12');
  await page.fill('#opt-transient', '20');
  await page.fill('#opt-record', '10');
  for (const a of ['de', 'sa', 'ga', 'sbo']) await page.locator(`#opt-alg-${a}`).check();
  assert.ok(await page.locator('#opt-run').isEnabled(), 'Run enabled for the small problem');
}

const text = (page, sel) => page.locator(sel).textContent();

/**
 * Run stays enabled while a field is invalid (keyboard users can reach it); pressing it starts
 * nothing and moves the focus to the first invalid field, whose message is already shown.
 */
async function assertRefused(page, runSel, fieldId) {
  await page.locator('body').focus();
  await page.click(runSel);
  await page.waitForFunction((id) => document.activeElement && document.activeElement.id === id, fieldId, { timeout: 2_000 });
}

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
        // The form shows rounded values but runs the preset's exact ones: H = 2π, not 6.28318530718,
        // and the mass normalised from the inertia with all its digits.
        const { doc, preset } = await page.evaluate(() => ({
          doc: JSON.parse(document.getElementById('scenario-json')?.textContent),
          preset: rattlelabWasm.validateScenario(rattlelabWasm.preset('table1')),
        }));
        assert.equal(doc.excitation.harmonics[0].amplitude, 2 * Math.PI);
        assert.equal(doc.pair.mass, preset.pair.mass);
        assert.equal(doc.pair.backlash, preset.pair.backlash);
        // An edit is taken as typed.
        await page.fill('#h-amplitude-0', '6.2');
        assert.equal(JSON.parse(await text(page, '#scenario-json')).excitation.harmonics[0].amplitude, 6.2);
        await page.fill('#h-amplitude-0', String(+(2 * Math.PI).toPrecision(12)));
        assert.ok(await page.locator('#run').isEnabled(), 'Run enabled for a valid scenario');
        assert.equal((await canvasStats(page)).drawn, 0, 'chart blank before the run');

        await page.click('#run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('status')?.textContent), null, {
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
        // Analysis of the same run: phase map, Poincaré map, spectrum with its peaks, motion type.
        for (const id of ['phase-chart', 'poincare-chart', 'spectrum-chart']) {
          const s = await canvasStats(page, id);
          assert.ok(s.drawn > s.total / 50 && s.colours > 10, `${id} drawn: ${JSON.stringify(s)}`);
        }
        assert.equal(await text(page, '#mo-class'), 'periodic, sticking (superstable)');
        assert.equal(await text(page, '#mo-period'), 'n = 1');
        assert.match(await text(page, '#mo-flanks'), /^\d+\.\d\d \/ \d+\.\d\d$/);
        assert.equal(await text(page, '#mo-lyap'), 'superstable (−∞)');
        const firstPeak = await page.locator('#peaks tr:first-child td:nth-child(2)').textContent();
        assert.equal(firstPeak, '12.500', 'the dominant line is the 12.5 Hz excitation');
        assert.equal(await page.locator('#peaks tr').count(), 8);
        await page.selectOption('#spectrum-signal', 'velocity');
        assert.equal(await text(page, '#peaks-unit'), 'mm/s');
        await page.selectOption('#phase-coords', 'idler');
        assert.ok((await canvasStats(page, 'phase-chart')).drawn > 0);
        await page.screenshot({ path: path.join(shots, `${target.name}-run.png`), fullPage: true });
        await page.locator('#spectrum-chart').screenshot({ path: path.join(shots, `${target.name}-spectrum.png`) });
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
          await assertRefused(page, '#run', 'backlash');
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
        // A chaotic orbit (drag 0.05 N) is computed period by period — a sticking one like
        // Table 1's is replayed exactly and would finish before Cancel is pressed.
        await page.fill('#drag_force', '0.05');
        await page.fill('#transient_periods', '1000000');
        await page.click('#run');
        await page.waitForFunction(() => document.getElementById('status')?.textContent === 'Running…');
        assert.ok(await page.locator('#cancel').isEnabled());
        await page.waitForTimeout(300);
        await page.click('#cancel');
        assert.match(await text(page, '#status'), /^Cancelled\./);
        assert.equal(await page.locator('#progress').evaluate((p) => p.value), 0);
        assert.equal(await text(page, '#sum-ipp'), '–', 'the cancelled run reported nothing');
        await page.fill('#transient_periods', '200');
        await page.waitForFunction(() => !document.getElementById('run').disabled, null, { timeout: 20_000 });
        await page.click('#run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('status')?.textContent), null, {
          timeout: 30_000,
        });
        assert.ok(Number(await text(page, '#sum-ipp')) > 1);
        check();
      } finally {
        await context.close();
      }
    });
    test('gearbox: Table 2 runs five speeds, draws the chart, and a backlash edit moves the totals', async () => {
      const { context, page, check } = await open(target);
      try {
        await openGearbox(page);
        assert.equal(await page.locator('#gb-preset').inputValue(), 'table2-gearbox');
        assert.match(await text(page, '#gb-notes'), /Table 2/);
        assert.equal(await page.locator('#gb-stages tr[data-index]').count(), 5);
        assert.equal(await page.locator('#gb-s0-name').inputValue(), '1st');
        assert.equal(await page.locator('#gb-s0-idler_shaft').inputValue(), 'output');
        assert.equal(await page.locator('#gb-s2-idler_shaft').inputValue(), 'input');
        assert.equal(await page.locator('#gb-s2-fixed_teeth').inputValue(), '36');
        assert.equal(await page.locator('#gb-s2-mass').inputValue(), '0.2473');
        assert.equal(await page.locator('#gb-s2-backlash').inputValue(), '0.2');
        assert.equal(await page.locator('#gb-s2-drag_force').inputValue(), '0.4946');
        // Derived radii: 64.125 mm split 36 : 29.
        assert.equal(await text(page, '#gb-s2-radii'), `${(64.125 * 36 / 65).toFixed(2)} / ${(64.125 * 29 / 65).toFixed(2)}`);
        assert.equal(await page.locator('#gb-period').inputValue(), '80');
        // The preset's fitted L_basic: shown to 6 digits, exact underneath (it runs and links exactly).
        assert.equal(await page.locator('#gb-l_basic').inputValue(), '63.0954');
        assert.equal(await page.locator('#gb-l_basic').getAttribute('data-exact'), '63.09539524182583');
        assert.equal((await canvasStats(page, 'gb-chart')).drawn, 0, 'chart blank before the run');

        const first = await runGearbox(page);
        assert.equal(first.length, 5, 'five working speeds');
        const totals = first.map((s) => s.total);
        const max = Math.max(...totals);
        first.forEach((s, e) => {
          assert.equal(s.idlers.length, 4, `four idlers rattle in speed ${e + 1}`);
          assert.equal(s.engaged, 1, 'one engaged stage');
          assert.ok(!s.idlers.some((i) => i.stage === e + 1), 'the engaged stage is not listed');
          assert.equal(s.idlers.filter((i) => i.dominant).length, 1, 'one dominant idler');
          const loudest = Math.max(...s.idlers.map((i) => i.level));
          assert.equal(s.idlers.find((i) => i.dominant).level, loudest);
          for (const i of s.idlers) assert.ok(i.intensity > 0 && i.ipp > 0 && i.level >= 63.09, JSON.stringify(i)); // above L_basic
          assert.equal(s.worst, s.total === max, `worst marked on speed ${e + 1}`);
        });
        assert.equal(first.filter((s) => s.worst).length, 1);
        assert.match(await text(page, '#gb-status'), /worst \d+\.\d\d dB/);
        assert.equal(await page.locator('#gb-progress').evaluate((p) => p.value), 1);
        // The floor, L_basic + 10 lg 4, in every speed; the fit to the paper's totals (the
        // default targets) gives back the preset's own constants, which were fitted to them.
        assert.equal(await text(page, '#gb-floor-1'), `${(63.09539524182583 + 10 * Math.log10(4)).toFixed(2)} dB`);
        assert.equal(await page.locator('#gb-fit-targets').inputValue(), '75.49, 74.55, 77.41, 74.94, 75.91');
        await page.click('#gb-fit');
        assert.match(await text(page, '#gb-fit-constants'), /L_basic = 63\.10 dB/);
        assert.equal(await page.locator('#gb-fit-table tbody tr, .gb-fit-table tbody tr').count(), 5);
        const stats = await canvasStats(page, 'gb-chart');
        assert.ok(stats.drawn > stats.total / 10, `chart drawn: ${stats.drawn} of ${stats.total} pixels`);
        assert.ok(stats.colours > 10, `several colours: ${stats.colours}`);
        await page.screenshot({ path: path.join(shots, `${target.name}-gearbox-run.png`), fullPage: true });
        await page.locator('#gb-chart').screenshot({ path: path.join(shots, `${target.name}-gearbox-chart.png`) });

        await page.fill('#gb-s2-backlash', '0.5');
        assert.ok(await page.locator('#gb-run').isEnabled());
        const second = await runGearbox(page);
        assert.equal(second.length, 5);
        assert.notDeepEqual(second.map((s) => s.total), totals, 'the totals moved');
        // The 3rd-stage idler changed; the output-shaft idlers did not.
        assert.notEqual(second[0].idlers.find((i) => i.stage === 3).intensity, first[0].idlers.find((i) => i.stage === 3).intensity);
        assert.equal(second[2].idlers.find((i) => i.stage === 1).level, first[2].idlers.find((i) => i.stage === 1).level);
        check();
      } finally {
        await context.close();
      }
    });

    test('gearbox: an invalid cell is reported next to it in words and Run is refused', async () => {
      const { context, page, check } = await open(target);
      try {
        await openGearbox(page);
        for (const bad of ['-1', '0']) {
          await page.fill('#gb-s2-backlash', bad);
          assert.equal(await text(page, '#gb-s2-error'), 'Stage 3rd: backlash must be greater than 0 mm', `message for ${bad}`);
          assert.ok(await page.locator('#gb-s2-error').isVisible(), 'message shown under the stage row');
          assert.equal(await page.locator('#gb-s2-backlash').getAttribute('aria-invalid'), 'true');
          assert.equal(await page.locator('#gb-s2-backlash').getAttribute('aria-describedby'), 'gb-s2-error');
          await assertRefused(page, '#gb-run', 'gb-s2-backlash');
          await page.press('#gb-s2-backlash', 'Enter');
          await page.waitForTimeout(300);
          assert.equal(await page.locator('#gb-results tbody tr').count(), 0, 'no run happened');
          assert.match(await text(page, '#gb-status'), /Fix the marked field/);
        }
        await page.locator('#gearbox-form').screenshot({ path: path.join(shots, `${target.name}-gearbox-invalid.png`) });
        await page.fill('#gb-s2-backlash', '');
        assert.equal(await text(page, '#gb-s2-error'), 'Stage 3rd: backlash: enter a number');
        await page.fill('#gb-s2-backlash', '0.2');
        assert.equal(await text(page, '#gb-s2-error'), '');
        assert.ok(!(await page.locator('#gb-s2-error').isVisible()));
        await page.fill('#gb-s0-restitution', '2');
        assert.equal(await text(page, '#gb-s0-error'), 'Stage 1st: restitution must be between 0 and 1');
        await page.fill('#gb-s0-restitution', '0.65');
        await page.fill('#gb-s4-fixed_teeth', '12.5');
        assert.equal(await text(page, '#gb-s4-error'), 'Stage 5th: fixed-gear teeth must be a whole number from 1 to 1000000');
        await page.fill('#gb-s4-fixed_teeth', '31');
        await page.fill('#gb-period', '0');
        // A period of 0 is not a period: the core's first rule (its range, 1e-6 s to 1e6 s, is in the hint).
        assert.equal(await text(page, '#gb-period-error'), 'Base period must be greater than 0 ms');
        await page.fill('#gb-period', '1e10');
        assert.equal(await text(page, '#gb-period-error'), 'Base period must be between 0.001 and 1000000000 ms');
        await page.fill('#gb-period', '80');
        assert.ok(await page.locator('#gb-run').isEnabled(), 'Run enabled again');
        check();
      } finally {
        await context.close();
      }
    });

    test('gearbox: a clicked idler opens in the single-pair panel and runs there to the same intensity', async () => {
      const { context, page, check } = await open(target);
      try {
        await openGearbox(page);
        const result = await runGearbox(page);
        const idler = result[4].idlers.find((i) => i.stage === 3); // 3rd-stage idler in 5th speed
        await page.click('#gb-idler-5-3');
        assert.equal(await page.locator('#tab-single').getAttribute('aria-selected'), 'true');
        assert.ok(await page.locator('#panel-single').isVisible(), 'single-pair panel shown');
        assert.ok(!(await page.locator('#panel-gearbox').isVisible()));
        const label = await page.locator('#preset option:checked').textContent();
        assert.equal(label, 'Gearbox: idler 3rd in 5th speed');
        assert.equal(await page.locator('#backlash').inputValue(), '0.2');
        assert.equal(await page.locator('#mass').inputValue(), '0.2473');
        assert.equal(await page.locator('#restitution').inputValue(), '0.65');
        assert.equal(await page.locator('#drag_force').inputValue(), '0.4946');
        assert.equal(Number(await page.locator('#driver_radius').inputValue()).toFixed(4), (64.125 * 36 / 65).toFixed(4));
        // An input-shaft idler sees the input's excitation times the 5th-speed ratio 41/31.
        // Shown to 6 digits; the exact value is kept underneath and runs.
        const amplitude = Number(await page.locator('#h-amplitude-0').getAttribute('data-exact'));
        assert.equal(Number(await page.locator('#h-amplitude-0').inputValue()), Number(amplitude.toPrecision(6)));
        assert.ok(Math.abs(amplitude - 2 * Math.PI * 41 / 31) < 1e-9, `amplitude ${amplitude}`);
        // The click runs it there at once (no Run press).
        await page.waitForFunction(() => /^Done/.test(document.getElementById('status')?.textContent), null, {
          timeout: 30_000,
        });
        const max = parseFloat(await text(page, '#sum-max'));
        assert.equal(max.toPrecision(3), idler.intensity.toPrecision(3), 'same largest intensity as the gearbox');
        assert.equal(Number(await text(page, '#sum-ipp')), idler.ipp, 'same impacts per period');
        await page.screenshot({ path: path.join(shots, `${target.name}-gearbox-idler.png`), fullPage: true });

        // The chart's bars open idlers too: the 1st-stage idler's bar in 2nd speed.
        await openGearbox(page);
        const box = await page.evaluate(() => {
          const c = document.getElementById('gb-chart');
          const r = JSON.parse(c.dataset.regions).find((b) => b.speed === 2 && b.stage === 1);
          const rect = c.getBoundingClientRect();
          const k = rect.width / c.width;
          return { x: ((r.x0 + r.x1) / 2) * k, y: ((r.y0 + r.y1) / 2) * k };
        });
        await page.locator('#gb-chart').click({ position: box });
        assert.ok(await page.locator('#panel-single').isVisible(), 'single-pair panel shown after a chart click');
        assert.equal(await page.locator('#preset option:checked').textContent(), 'Gearbox: idler 1st in 2nd speed');
        assert.equal(await page.locator('#mass').inputValue(), '0.1659');
        // Back to a preset: the extra entry goes away and Table 1 loads as before.
        await page.selectOption('#preset', 'table1');
        assert.equal(await page.locator('#backlash').inputValue(), '0.3');
        assert.equal(await page.locator('#preset option').count(), 1);
        check();
      } finally {
        await context.close();
      }
    });

    test('bifurcation: a short preset-derived sweep runs on workers, draws points, and exports CSV', async () => {
      const { context, page, check } = await open(target);
      try {
        await page.click('#tab-bif');
        await page.waitForFunction(() => document.getElementById('bif-status')?.textContent === 'Ready.', null, { timeout: 20_000 });
        assert.equal(await page.locator('#bif-preset').inputValue(), 'sweep-backlash');
        assert.match(await text(page, '#bif-notes'), /Figs\. 4-5/);
        assert.equal(await page.locator('#bif-parameter').inputValue(), 'backlash');
        assert.equal(await page.locator('#bif-from').inputValue(), '0.01', 'from in mm');
        assert.equal(await page.locator('#bif-to').inputValue(), '0.4');
        // An invalid step count is named and refuses Run.
        await page.fill('#bif-steps', '20000');
        assert.match(await text(page, '#bif-range-error'), /^Values must be a whole number from 1 to 10000/);
        await assertRefused(page, '#bif-run', 'bif-steps');
        await page.fill('#bif-steps', '24');
        await page.fill('#bif-transient', '30');
        await page.fill('#bif-record', '20');
        assert.equal((await canvasStats(page, 'bif-chart')).drawn, 0, 'blank before the run');
        await page.click('#bif-run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('bif-status')?.textContent), null, { timeout: 60_000 });
        assert.match(await text(page, '#bif-status'), /24 values on \d+ workers?/);
        assert.equal(await page.locator('#bif-progress').evaluate((p) => p.value), 1);
        let s = await canvasStats(page, 'bif-chart');
        assert.ok(s.drawn > s.total / 50 && s.colours > 10, `diagram drawn: ${JSON.stringify(s)}`);
        assert.match(await text(page, '#bif-summary'), /Motion per value/);
        await page.screenshot({ path: path.join(shots, `${target.name}-bifurcation.png`), fullPage: true });

        const [download] = await Promise.all([page.waitForEvent('download'), page.click('#bif-csv')]);
        assert.match(download.suggestedFilename(), /^bifurcation-pair_backlash\.csv$/);
        const csv = await (await download.createReadStream()).toArray().then((c) => Buffer.concat(c).toString('utf8'));
        const [header, ...rows] = csv.trim().split('\n');
        assert.ok(header.includes('backlash j (mm)') && header.includes('impact intensity I (N·s)') && header.includes('displacement at impact X (mm)'), header);
        assert.ok(rows.length > 24, `one row per impact: ${rows.length}`);
        const [json] = await Promise.all([page.waitForEvent('download'), page.click('#bif-json')]);
        assert.match(json.suggestedFilename(), /\.json$/);

        // Continuation both ways, coloured by motion class.
        await page.selectOption('#bif-start', 'continuation');
        await page.selectOption('#bif-direction', 'both');
        await page.selectOption('#bif-colouring', 'motion');
        await page.fill('#bif-steps', '12');
        await page.click('#bif-run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('bif-status')?.textContent), null, { timeout: 60_000 });
        assert.match(await text(page, '#bif-status'), /24 values on 2 workers/);
        s = await canvasStats(page, 'bif-chart');
        assert.ok(s.drawn > s.total / 50, 'continuation diagram drawn');
        await page.locator('#bif-chart').screenshot({ path: path.join(shots, `${target.name}-bifurcation-chart.png`) });
        check();
      } finally {
        await context.close();
      }
    });

    test('bifurcation: Cancel stops a long sweep, keeps its points, and a new run works', async () => {
      const { context, page, check } = await open(target);
      try {
        await page.click('#tab-bif');
        await page.waitForFunction(() => document.getElementById('bif-status')?.textContent === 'Ready.', null, { timeout: 20_000 });
        await page.fill('#bif-steps', '400');
        await page.fill('#bif-transient', '20000'); // long enough that replayed sticking values cannot finish it
        await page.click('#bif-run');
        await page.waitForFunction(() => /^Running/.test(document.getElementById('bif-status')?.textContent));
        assert.ok(await page.locator('#bif-cancel').isEnabled());
        await page.waitForTimeout(800);
        await page.click('#bif-cancel');
        await page.waitForFunction(() => /^Cancelled/.test(document.getElementById('bif-status')?.textContent), null, { timeout: 5_000 });
        const done = Number(/after (\d+) of 400/.exec(await text(page, '#bif-status'))[1]);
        assert.ok(done < 400, `stopped early: ${done}`);
        await page.waitForTimeout(500);
        assert.match(await text(page, '#bif-status'), /^Cancelled/, 'nothing arrives after cancel');
        assert.ok(await page.locator('#bif-run').isEnabled());
        await page.fill('#bif-steps', '6');
        await page.fill('#bif-transient', '20');
        await page.click('#bif-run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('bif-status')?.textContent), null, { timeout: 60_000 });
        check();
      } finally {
        await context.close();
      }
    });

    test('optimisation: a small problem runs all four algorithms, draws, exports; bad bounds refuse Run', async () => {
      const { context, page, check } = await open(target);
      try {
        await openOptimisation(page);
        assert.match(await text(page, '#opt-notes'), /Fig/);
        assert.equal(await page.locator('#opt-vars tr input[type="checkbox"]:checked').count(), 11, 'preset: 11 variables (X = [m; j; H])');
        // Too small a budget for the Kriging loop's first d + 3 points: said under the budget.
        await page.fill('#opt-budget', '12');
        assert.match(await text(page, '#opt-budget-error'), /^True evaluations must be a whole number from 28 to 300 \(at least 28: the Kriging loop/);
        await assertRefused(page, '#opt-run', 'opt-budget');
        await smallProblem(page);
        // An invalid bound: message next to the field, Run refused.
        await page.fill(rowInput('stages[0].mass', 'upper'), '0.05');
        const err = await page.locator(`${rowInput('stages[0].mass', 'upper')} + .field-error`).textContent();
        assert.match(err, /^Upper bound must be greater than the lower bound/, err);
        assert.equal(await page.locator(rowInput('stages[0].mass', 'upper')).getAttribute('aria-invalid'), 'true');
        await assertRefused(page, '#opt-run', await page.locator(rowInput('stages[0].mass', 'upper')).getAttribute('id'));
        await page.fill(rowInput('stages[2].backlash', 'lower'), '-0.1');
        await page.locator(`tr[data-parameter="stages[2].backlash"] input[type="checkbox"]`).check();
        const err2 = await page.locator(`${rowInput('stages[2].backlash', 'lower')} + .field-error`).textContent();
        assert.ok(err2 === '' || /mm/.test(err2), err2);
        await page.locator('#opt-form').screenshot({ path: path.join(shots, `${target.name}-optimisation-invalid.png`) });
        await page.locator(`tr[data-parameter="stages[2].backlash"] input[type="checkbox"]`).uncheck();
        await page.fill(rowInput('stages[0].mass', 'upper'), '0.4');
        assert.ok(await page.locator('#opt-run').isEnabled(), 'Run enabled again');

        await page.click('#opt-run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('opt-status')?.textContent), null, { timeout: 90_000 });
        assert.match(await text(page, '#opt-status'), /4 of 4 algorithms/);
        const s = await canvasStats(page, 'opt-conv');
        assert.ok(s.drawn > s.total / 50 && s.colours > 10, `convergence drawn: ${JSON.stringify(s)}`);
        for (const id of ['opt-totals', 'opt-fit']) {
          const t = await canvasStats(page, id);
          assert.ok(t.drawn > t.total / 50 && t.colours > 5, `${id} drawn: ${JSON.stringify(t)}`);
        }
        const rows = await page.locator('#opt-results tbody tr').evaluateAll((trs) => trs.map((tr) => tr.dataset.design));
        assert.deepEqual(rows, ['initial', 'de', 'sa', 'ga', 'sbo']);
        const header = await page.locator('#opt-results thead th').allTextContents();
        assert.ok(header.some((h) => /mass kg/.test(h)) && header.some((h) => /Y_r dB/.test(h)) && header.some((h) => /Speed 5 dB/.test(h)), header.join('|'));
        assert.equal(await page.locator('#opt-results tr.opt-best').count(), 1, 'one best design');
        await page.screenshot({ path: path.join(shots, `${target.name}-optimisation.png`), fullPage: true });
        await page.locator('#opt-conv').screenshot({ path: path.join(shots, `${target.name}-optimisation-convergence.png`) });

        const [download] = await Promise.all([page.waitForEvent('download'), page.click('#opt-csv')]);
        const csv = await (await download.createReadStream()).toArray().then((c) => Buffer.concat(c).toString('utf8'));
        const lines = csv.trim().split('\n');
        assert.ok(lines[0].includes('(dB)') && lines[0].startsWith('algorithm,iteration,true evaluations'), lines[0]);
        assert.ok(['de', 'sa', 'ga', 'sbo'].every((a) => lines.some((l) => l.startsWith(`${a},`))), 'every algorithm in the CSV');
        const [json] = await Promise.all([page.waitForEvent('download'), page.click('#opt-json')]);
        const out = JSON.parse(await (await json.createReadStream()).toArray().then((c) => Buffer.concat(c).toString('utf8')));
        assert.equal(out.runs.length, 4);
        assert.deepEqual(out.units, ['kg', 'kg']);

        // Open the best design in the Gearbox tab.
        await page.click('#opt-open');
        assert.equal(await page.locator('#tab-gearbox').getAttribute('aria-selected'), 'true');
        assert.match(await text(page, '#gb-notes'), /^Best design of the/);
        check();
      } finally {
        await context.close();
      }
    });

    test('optimisation: Cancel stops the runs and a new run works', async () => {
      const { context, page, check } = await open(target);
      try {
        await openOptimisation(page);
        await page.click('#opt-run'); // the default preset: long
        await page.waitForFunction(() => /^Running/.test(document.getElementById('opt-status')?.textContent));
        await page.waitForTimeout(700);
        await page.click('#opt-cancel');
        await page.waitForFunction(() => /^Cancelled/.test(document.getElementById('opt-status')?.textContent), null, { timeout: 5_000 });
        const texts = await page.locator('#opt-progress .opt-prog-text').allTextContents();
        assert.ok(texts.some((t) => t === 'cancelled'), texts.join('|'));
        await page.waitForTimeout(500);
        assert.match(await text(page, '#opt-status'), /^Cancelled/, 'nothing arrives after cancel');
        assert.ok(await page.locator('#opt-run').isEnabled());
        await smallProblem(page);
        await page.locator('#opt-alg-sa').uncheck();
        await page.locator('#opt-alg-ga').uncheck();
        await page.click('#opt-run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('opt-status')?.textContent), null, { timeout: 60_000 });
        assert.match(await text(page, '#opt-status'), /2 of 2 algorithms/);
        check();
      } finally {
        await context.close();
      }
    });

    test('optimisation: an algorithm whose runs fail is reported as failed, by name, not dropped', async () => {
      // Stage 4's backlash of 10–20 nm with restitution of 0.99–0.995 spends the 2000-event budget
      // of an idler run at every design in the box, while the gearbox's own design (0.2 mm,
      // r = 0.65) does not: every design fails (a design that fails alone is scored infeasible and
      // the run goes on), so the algorithm fails.
      const optimization = {
        gearbox: 'table2-gearbox',
        variables: [{ parameter: 'stages[3].backlash', lower: 1e-8, upper: 2e-8 }, { parameter: 'stages[3].restitution', lower: 0.99, upper: 0.995 }],
        algorithms: ['ga'], budget: 10, run: { transient_periods: 30, record_periods: 10, max_events: 2000 },
      };
      const envelope = { rattlelab: 'page-state', version: 1, panel: 'optimisation', state: { optimization } };
      const code = `j${Buffer.from(JSON.stringify(envelope)).toString('base64url')}`;
      const { context, page, check } = await openPage(target, `${target.url}#state=${code}`, {
        ready: (p) => p.waitForFunction(() => document.getElementById('opt-status')?.textContent === 'Ready.', null, { timeout: 20_000 }),
      });
      try {
        await page.click('#opt-run');
        await page.waitForFunction(() => /failed/.test(document.getElementById('opt-status')?.textContent), null, { timeout: 60_000 });
        const status = await text(page, '#opt-status');
        assert.match(status, /^GA failed: the event budget of 2000 events \(run\.max_events\) was spent/, status);
        assert.doesNotMatch(status, /Done: 0 of 1/);
        assert.match(await text(page, '#opt-progress-text-ga'), /^failed: the event budget/);
        assert.match(await text(page, '#opt-conv-failures'), /^GA failed: /);
        const [json] = await Promise.all([page.waitForEvent('download'), page.click('#opt-json')]);
        const out = JSON.parse(await (await json.createReadStream()).toArray().then((c) => Buffer.concat(c).toString('utf8')));
        assert.equal(out.runs.length, 1);
        assert.equal(out.runs[0].status, 'failed');
        assert.equal(out.runs[0].error.path, 'run.max_events');
        check();
      } finally {
        await context.close();
      }
    });

    test('regime map: a small grid runs on workers and draws cells and the threshold', async () => {
      const { context, page, check } = await open(target);
      try {
        await page.click('#tab-map');
        await page.waitForFunction(() => document.getElementById('map-status')?.textContent === 'Ready.', null, { timeout: 20_000 });
        assert.equal(await page.locator('#map-x-parameter').inputValue(), 'drag_force');
        await page.fill('#map-x-steps', '6');
        await page.fill('#map-y-steps', '5');
        await page.fill('#map-transient', '30');
        await page.fill('#map-record', '10');
        await page.click('#map-run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('map-status')?.textContent), null, { timeout: 60_000 });
        assert.match(await text(page, '#map-status'), /30 cells/);
        for (const metric of ['impacts', 'period', 'lyapunov', 'intensity']) {
          await page.selectOption('#map-metric', metric);
          const s = await canvasStats(page, 'map-chart');
          assert.ok(s.drawn > s.total / 5 && s.colours > 10, `${metric}: ${JSON.stringify(s)}`);
        }
        await page.screenshot({ path: path.join(shots, `${target.name}-regime-map.png`), fullPage: true });
        const [download] = await Promise.all([page.waitForEvent('download'), page.click('#map-csv')]);
        const csv = await (await download.createReadStream()).toArray().then((c) => Buffer.concat(c).toString('utf8'));
        const lines = csv.trim().split('\n');
        assert.ok(lines[0].startsWith('x: drag force F (N),y: amplitude H of harmonic 1 (rad/s)'), lines[0]);
        assert.equal(lines.length, 31);
        check();
      } finally {
        await context.close();
      }
    });
  });
}
