// End-to-end test of the single-pair excitation's "From a measured trace" import
// (www/panels/trace.js) in the system Chromium, served and offline: a synthetic trace with known
// harmonics (three orders, amplitudes and phases, a mean), unevenly sampled (seeded jitter) over a
// non-integer number of periods, loaded as a file, gives its harmonics back in the table to 1e-3
// relative (amplitudes) and 1e-3 rad (phases); so does its exactly integrated angle, pasted; the
// chart shows the trace and its reconstruction; "Use these harmonics" fills the excitation
// (period and harmonics); the engine speed gives T = 120 / rpm; a bad row is reported by its line
// and column. Screenshots go to tests/e2e/screenshots/.
// Run: E2E_TESTS=trace.test.mjs bash tests/e2e/run.sh
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { targets, openPage, shots } from './common.mjs';

const T = 0.08;
const MEAN = 150;
/** [order, amplitude rad/s, phase rad] */
const KNOWN = [[1, 5, 0.4], [3, 2, -1.9], [5, 0.7, 2.6]];

/** Times over 5.6 periods, 300 a period on average, each moved by up to ±40 % of the spacing (seeded LCG). */
function times() {
  let s = 12345;
  const rand = () => {
    s = (s * 1103515245 + 12345) % 2147483648;
    return s / 2147483648;
  };
  const n = Math.round(5.6 * 300);
  const dt = (5.6 * T) / n;
  return Array.from({ length: n }, (_, i) => 0.004 + (i + 0.8 * (rand() - 0.5)) * dt);
}
const w = (k) => (2 * Math.PI * k) / T;
const omega = (t) => MEAN + KNOWN.reduce((a, [k, h, p]) => a + h * Math.sin(w(k) * t + p), 0);
/** The exact integral of omega, θ(0) = 0. */
const angle = (t) => MEAN * t - KNOWN.reduce((a, [k, h, p]) => a + (h / w(k)) * (Math.cos(w(k) * t + p) - Math.cos(p)), 0);

const csv = (column, f) => `t_s,${column}\n${times().map((t) => `${t},${f(t)}`).join('\n')}\n`;

const wrap = (d) => ((d + 3 * Math.PI) % (2 * Math.PI)) - Math.PI;

/** Pastes `text` into the trace's text box (as a paste does: the value, then an input event; a
 * typed fill of 60 kB is slow). */
const paste = (page, text) => page.evaluate((text) => {
  const box = document.getElementById('trace-text');
  box.value = text;
  box.dispatchEvent(new Event('input', { bubbles: true }));
}, text);

async function tableRows(page) {
  return page.$$eval('#trace-table tbody tr', (rows) => rows.map((r) => [...r.cells].map((c) => Number(c.textContent))));
}

function assertRecovered(rows, what) {
  assert.deepEqual(rows.map((r) => r[0]), KNOWN.map((k) => k[0]), `${what}: the orders kept`);
  for (const [i, [k, h, p]] of KNOWN.entries()) {
    assert.ok(Math.abs(rows[i][1] - h) / h < 1e-3, `${what}: order ${k} amplitude ${rows[i][1]} vs ${h}`);
    assert.ok(Math.abs(wrap(rows[i][2] - p)) < 1e-3, `${what}: order ${k} phase ${rows[i][2]} vs ${p}`);
  }
}

function chartColours(page) {
  return page.evaluate(() => {
    const c = document.getElementById('trace-chart');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let fit = 0;
    let trace = 0;
    for (let i = 0; i < d.length; i += 4) {
      const [r, g, b] = [d[i], d[i + 1], d[i + 2]];
      if (Math.abs(r - 31) < 12 && Math.abs(g - 94) < 12 && Math.abs(b - 168) < 12) fit++;
      if (Math.abs(r - 120) < 6 && Math.abs(g - 120) < 6 && Math.abs(b - 120) < 6) trace++;
    }
    return { fit, trace };
  });
}

for (const target of targets) {
  describe(`trace import (${target.name})`, () => {
    test('recovers known harmonics from speed and angle, draws them, fills the excitation, names bad rows', async () => {
      const { context, page, check } = await openPage(target, target.url, {
        ready: (p) => p.waitForFunction(() => document.getElementById('status')?.textContent === 'Ready.', null, { timeout: 20_000 }),
      });
      try {
        await page.click('#trace-details summary');
        // The speed trace, as a file: analysed on load with the default period of 80 ms.
        await page.setInputFiles('#trace-file', { name: 'bench.csv', mimeType: 'text/csv', buffer: Buffer.from(csv('omega_rad_per_s', omega)) });
        await page.waitForSelector('#trace-result:not([hidden])');
        assertRecovered(await tableRows(page), 'speed');
        const summary = await page.textContent('#trace-summary');
        assert.match(summary, /T = 80 ms; 1680 samples of speed, 5 whole periods analysed/);
        await page.locator('#trace-details').screenshot({ path: path.join(shots, `trace-${target.name}.png`) });
        const colours = await chartColours(page);
        assert.ok(colours.fit > 200 && colours.trace > 200, `trace and reconstruction drawn: ${JSON.stringify(colours)}`);

        // Its angle, pasted.
        await paste(page, csv('angle_rad', angle));
        await page.click('#trace-analyse');
        await page.waitForFunction(() => /angle \(differentiated\)/.test(document.getElementById('trace-summary')?.textContent));
        assertRecovered(await tableRows(page), 'angle');

        // Use these harmonics: the excitation's period and harmonics are the trace's.
        await page.click('#trace-use');
        assert.equal(Number(await page.inputValue('#period')), 80);
        for (const [i, [k, h]] of KNOWN.entries()) {
          assert.equal(Number(await page.inputValue(`#h-order-${i}`)), k);
          assert.ok(Math.abs(Number(await page.inputValue(`#h-amplitude-${i}`)) - h) / h < 1e-3);
        }
        assert.equal(await page.locator('#harmonics tr').count(), KNOWN.length);
        await page.waitForFunction(() => document.getElementById('status')?.textContent === 'Ready.');
        assert.match(await page.textContent('#scenario-json'), /"order": 5/);

        // The period from an engine speed: 1500 rpm, four strokes → 80 ms.
        await page.selectOption('#trace-basis', 'rpm');
        await page.fill('#trace-rpm', '1500');
        await page.click('#trace-analyse');
        await page.waitForFunction(() => /angle/.test(document.getElementById('trace-summary')?.textContent));
        assert.match(await page.textContent('#trace-summary'), /^T = 80 ms/);

        // A bad row: its line and column, and no result.
        const lines = csv('omega_rad_per_s', omega).split('\n');
        lines[4] = `${lines[4].split(',')[0]},NaN`;
        await paste(page, lines.join('\n'));
        await page.click('#trace-analyse');
        assert.match(await page.textContent('#trace-error'), /^Line 5, column omega_rad_per_s must be a finite number/);
        assert.equal(await page.locator('#trace-result').isHidden(), true);
        // The scenario form is untouched by the import's error.
        assert.equal(await page.textContent('#status'), 'Ready.');
        await page.screenshot({ path: path.join(shots, `trace-error-${target.name}.png`) });
        check();
      } finally {
        await context.close();
      }
    });
  });
}
