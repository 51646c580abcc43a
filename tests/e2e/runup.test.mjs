// End-to-end test of the Run-up panel (www/panels/runup.js) in the system Chromium, served and
// offline: the `runup-table2` preset with fewer engine speeds runs over the worker pool; the
// metrics chart and the Campbell diagram are drawn (non-blank) with their axes' units; the CSV
// has one row per rpm × working speed × idler (the same idlers at every rpm); a cancelled run
// keeps the engine speeds that finished (and its CSV has their rows); no console error and no
// request outside the page. Screenshots (1300 px wide) go to tests/e2e/screenshots/.
// Run: E2E_TESTS=runup.test.mjs bash tests/e2e/run.sh
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { readFile } from 'node:fs/promises';
import { targets, openPage, shots } from './common.mjs';

/** Pixels of `id`'s canvas that are not white. */
const inked = (page, id) => page.evaluate((id) => {
  const c = /** @type {HTMLCanvasElement} */ (document.getElementById(id));
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let i = 0; i < d.length; i += 4) if (d[i] < 245 || d[i + 1] < 245 || d[i + 2] < 245) n++;
  return n;
}, id);

const frames = async (page, id) => JSON.parse((await page.getAttribute(`#${id}`, 'data-frames')) || '[]');

/** The CSV download's rows (header dropped) as arrays of cells. */
async function csvRows(page) {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#runup-csv')]);
  const text = await readFile(await dl.path(), 'utf8');
  const [head, ...rows] = text.trim().split('\n');
  assert.match(head, /^engine speed \(rpm\),working speed,total l_psum \(dB\),idler stage/);
  assert.match(head, /dissipated impact power \(mW\)/);
  return rows.map((r) => r.split(','));
}

/** Checks the rows hold the same (speed, stage) pairs at each of `n` engine speeds; returns the pairs. */
function pairsPerRpm(rows, n) {
  const byRpm = new Map();
  for (const r of rows) {
    if (!byRpm.has(r[0])) byRpm.set(r[0], []);
    byRpm.get(r[0]).push(`${r[1]}/${r[3]}`);
  }
  assert.equal(byRpm.size, n, `${n} engine speeds in the CSV`);
  const sets = [...byRpm.values()].map((p) => [...p].sort().join(' '));
  assert.ok(sets.every((s) => s === sets[0]), 'the same idlers at every engine speed');
  const pairs = sets[0].split(' ');
  assert.equal(new Set(pairs).size, pairs.length, 'each idler once per engine speed');
  assert.equal(rows.length, n * pairs.length, 'one row per rpm × speed × idler');
  return pairs;
}

for (const target of targets) {
  describe(`run-up panel (${target.name})`, () => {
    test('runs the preset over the pool, draws both charts, exports one CSV row per rpm × idler, cancel keeps what finished', async () => {
      const { context, page, check } = await openPage(target, `${target.url}#runup`, {
        ready: (p) => p.waitForFunction(() => document.getElementById('runup-status')?.textContent === 'Ready.', null, { timeout: 30_000 }),
      });
      try {
        assert.equal(await page.inputValue('#runup-preset'), 'runup-table2');
        assert.equal(Number(await page.inputValue('#runup-from')), 800);
        assert.equal(Number(await page.inputValue('#runup-to')), 3000);
        await page.fill('#runup-steps', '4');
        await page.waitForFunction(() => document.getElementById('runup-status')?.textContent === 'Ready.');
        await page.click('#runup-run');
        await page.waitForFunction(() => /^Done/.test(document.getElementById('runup-status')?.textContent), null, { timeout: 240_000 });
        assert.ok((await inked(page, 'runup-chart')) > 5000, 'metrics chart drawn');
        assert.ok((await inked(page, 'runup-campbell')) > 5000, 'Campbell diagram drawn');
        const [m] = await frames(page, 'runup-chart');
        assert.equal(m.xLabel, 'engine speed (rpm)');
        assert.equal(m.yLabel, 'dissipated impact power (mW)');
        assert.ok(m.x[0] === 800 && m.x[1] === 3000, `rpm axis ${m.x}`);
        const [c] = await frames(page, 'runup-campbell');
        assert.equal(c.xLabel, 'engine speed (rpm)');
        assert.equal(c.yLabel, 'frequency (Hz)');
        const rows = await csvRows(page);
        const pairs = pairsPerRpm(rows, 4);
        assert.equal(new Set(pairs.map((p) => p.split('/')[0])).size, 5, 'the five working speeds of Table 2');
        // Another metric redraws with its unit.
        await page.selectOption('#runup-metric', 'impact_rate');
        assert.equal((await frames(page, 'runup-chart'))[0].yLabel, 'impact rate (1/s)');
        await page.selectOption('#runup-metric', 'power');
        await page.screenshot({ path: path.join(shots, `runup-${target.name}.png`), fullPage: true });

        // A bad field is named under the form and refused.
        await page.fill('#runup-steps', '0');
        await page.waitForFunction(() => document.getElementById('runup-steps').getAttribute('aria-invalid') === 'true');
        assert.match(await page.textContent('#runup-error'), /Engine speeds/);

        // Cancel after some chunks: the finished engine speeds stay, drawn and exportable.
        await page.fill('#runup-steps', '24');
        await page.waitForFunction(() => document.getElementById('runup-status')?.textContent === 'Ready.');
        await page.click('#runup-run');
        await page.waitForFunction(() => /^Running… [1-9]\d* of 24/.test(document.getElementById('runup-status')?.textContent), null, { timeout: 240_000 });
        await page.click('#runup-cancel');
        await page.waitForFunction(() => /^Cancelled after/.test(document.getElementById('runup-status')?.textContent));
        const said = await page.textContent('#runup-status');
        const done = Number(/Cancelled after (\d+) of 24/.exec(said)[1]);
        assert.ok(done >= 1 && done < 24, said);
        assert.match(said, /finished engine speeds stay drawn/);
        assert.ok((await inked(page, 'runup-chart')) > 5000, 'partial metrics chart drawn');
        const partial = await csvRows(page);
        pairsPerRpm(partial, done);
        check();
      } finally {
        await context.close();
      }
    });
  });
}
