// Embeds sized for documentation (issue 17, item 5), on the served page and the offline file:
//   - chart only (the default): `?embed=auto&figure=table2` shows the gearbox chart near the top,
//     no form and no action bar, the assumptions folded in a <details>, and the whole content is
//     under 700 px tall at 900 px wide (the full form made it 1819 px, its chart at the bottom);
//   - the compact strip: `?embed=time-response&figure=fig6b&controls=backlash,H` shows those two
//     fields and Run above the chart; a backlash of 0.3 mm run from the strip reaches the panel's
//     form and redraws a chart whose flank y + j lies higher (its y range grows with j); a
//     negative backlash is named under the strip's field and Run refuses it, focusing that field;
//     an unknown control is named;
//   - a 360 px wide page (the size of a narrow iframe): neither embed scrolls sideways and the
//     chart lies inside the width; served, the documentation example's frames shrink to their
//     content and fit a 360 px window, and mount() refuses a bad `controls` in words.
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { openPage, shots, targets } from './common.mjs';

/** Opens `url` at `width` × 900 px and waits for the shell and the chart `canvas` to be drawn. */
async function openEmbed(target, query, canvas, width = 900) {
  const opened = await openPage(target, `${target.url}${query}`, {
    ready: async (page) => {
      await page.setViewportSize({ width, height: 900 });
      await page.waitForFunction(() => document.body.dataset.shellReady === 'true', null, { timeout: 30_000 });
      await page.waitForFunction((id) => document.getElementById(id).dataset.drawn === 'true', canvas, { timeout: 60_000 });
    },
  });
  await opened.page.waitForTimeout(300); // the resize-driven redraw and the frame's height settle
  return opened;
}

const contentHeight = (page) => page.evaluate(() => Math.ceil(document.body.getBoundingClientRect().height));
const frameY = (page, id) => page.evaluate((id) => JSON.parse(document.getElementById(id).dataset.frames)[0].y, id);

for (const target of targets) {
  describe(`embeds (${target.name})`, () => {
    test('chart only: the Table 2 embed is compact, its chart at the top, notes folded', async () => {
      const { context, page, check } = await openEmbed(target, '?embed=auto&figure=table2', 'gb-chart');
      try {
        const height = await contentHeight(page);
        assert.ok(height < 700, `content height ${height} px (under 700 px; the full form made it 1819 px)`);
        const box = await page.locator('#gb-chart').boundingBox();
        assert.ok(box.y < 150, `the chart starts ${box.y} px from the top`);
        assert.ok(box.width > 800 && box.x + box.width <= 900, `the chart fills the 900 px width (${box.width} px)`);
        assert.equal(await page.locator('#gearbox-form').isVisible(), false, 'no form');
        assert.equal(await page.locator('#gb-run').isVisible(), false, 'no action bar');
        assert.equal(await page.locator('header.top').isVisible(), false, 'no page chrome');
        assert.equal(await page.locator('#embed-notes').isVisible(), true, 'the assumptions, folded');
        assert.equal(await page.locator('#figure-note').isVisible(), false, 'folded: the note itself hidden');
        await page.click('#embed-notes > summary');
        assert.match(await page.locator('#figure-note').textContent(), /Assumptions: /);
        await page.screenshot({ path: path.join(shots, `${target.name}-embed-table2.png`), fullPage: true });
        check();
      } finally {
        await context.close();
      }
    });

    test('compact strip: the named fields and Run, a changed backlash runs, a bad one is refused', async () => {
      const { context, page, check } = await openEmbed(target, '?embed=time-response&figure=fig6b&controls=backlash,H', 'chart');
      try {
        await page.waitForFunction(() => /^Done/.test(document.getElementById('status')?.textContent));
        const labels = await page.locator('.embed-controls label').allTextContents();
        assert.equal(labels.length, 2, `two fields (${labels.join(' | ')})`);
        assert.match(labels[0], /^Backlash/);
        assert.match(labels[1], /amplitude/i);
        assert.equal(await page.locator('#scenario-form').isVisible(), false, 'the form itself hidden');
        assert.ok(await page.locator('#run').isVisible(), 'Run shown');
        const runBox = await page.locator('#run').boundingBox();
        const chartBox = await page.locator('#chart').boundingBox();
        assert.ok(runBox.y < chartBox.y, 'the strip above the chart');
        const before = await frameY(page, 'chart');
        assert.equal(await page.inputValue('#embed-backlash'), '0.15', 'Fig. 6(b): j = 0.15 mm');
        await page.fill('#embed-backlash', '0.3');
        assert.equal(await page.inputValue('#backlash'), '0.3', 'written through to the form');
        await page.click('#run');
        await page.waitForFunction((y) => {
          const c = document.getElementById('chart');
          return /^Done/.test(document.getElementById('status')?.textContent) && c.dataset.frames && JSON.parse(c.dataset.frames)[0].y[1] !== y;
        }, before[1], { timeout: 60_000 });
        const after = await frameY(page, 'chart');
        assert.ok(after[1] > before[1], `flank y + j higher with j = 0.3 mm: y up to ${after[1]} mm, was ${before[1]} mm`);
        // A bad value: named under the strip's field, Run refused, the focus on that field.
        await page.fill('#embed-backlash', '-1');
        assert.equal(await page.getAttribute('#embed-backlash', 'aria-invalid'), 'true');
        assert.match(await page.locator('#embed-backlash-error').textContent(), /Backlash must be greater than 0 mm/);
        await page.click('#run');
        assert.equal(await page.evaluate(() => document.activeElement.id), 'embed-backlash');
        assert.equal(JSON.stringify(await frameY(page, 'chart')), JSON.stringify(after), 'nothing ran');
        await page.fill('#embed-backlash', '0.3');
        assert.equal(await page.getAttribute('#embed-backlash', 'aria-invalid'), null);
        await page.screenshot({ path: path.join(shots, `${target.name}-embed-strip.png`), fullPage: true });
        check();
      } finally {
        await context.close();
      }
      const bad = await openEmbed(target, '?embed=time-response&figure=fig6b&controls=backlash,nope', 'chart');
      try {
        assert.match(await bad.page.locator('#share-status').textContent(), /no field "nope" in the Single pair form/);
        assert.equal(await bad.page.locator('.embed-controls input').count(), 1, 'the field it knows');
      } finally {
        await bad.context.close();
      }
    });

    test('fits a 360 px frame: no sideways scroll, the chart inside the width', async () => {
      for (const [query, canvas] of [['?embed=auto&figure=table2', 'gb-chart'], ['?embed=time-response&figure=fig6b&controls=backlash,H', 'chart']]) {
        const { context, page, check } = await openEmbed(target, query, canvas, 360);
        try {
          const { scrollWidth, width } = await page.evaluate(() => ({ scrollWidth: document.documentElement.scrollWidth, width: window.innerWidth }));
          assert.ok(scrollWidth <= width, `${query}: ${scrollWidth} px wide in a 360 px frame`);
          const box = await page.locator(`#${canvas}`).boundingBox();
          assert.ok(box.x >= 0 && box.x + box.width <= 360, `${query}: the chart inside 360 px (${JSON.stringify(box)})`);
          assert.equal(await page.evaluate(() => [...document.querySelectorAll('.status, p')].filter((p) => /Cannot draw/.test(p.textContent)).length), 0, 'no chart error');
          await page.screenshot({ path: path.join(shots, `${target.name}-embed-360-${canvas}.png`), fullPage: true });
          check();
        } finally {
          await context.close();
        }
      }
    });

    if (target.name === 'served') {
      test('the documentation example at 360 px: frames sized to their content, mount() checks controls', async () => {
        const url = new URL('embed-example.html', target.url).href;
        const { context, page, check } = await openPage(target, url, { ready: (p) => p.setViewportSize({ width: 360, height: 800 }) });
        try {
          await page.waitForFunction(() => document.body.dataset.mounted === '3', null, { timeout: 20_000 });
          const frames = () => page.frames().filter((f) => f !== page.mainFrame() && f.url().includes('embed='));
          for (let i = 0; i < 200 && frames().length < 3; i++) await page.waitForTimeout(100);
          assert.equal(frames().length, 3);
          for (const f of frames()) {
            await f.waitForFunction(() => document.querySelector('canvas[data-drawn="true"]'), null, { timeout: 60_000 });
            const { scrollWidth, width } = await f.evaluate(() => ({ scrollWidth: document.documentElement.scrollWidth, width: window.innerWidth }));
            assert.ok(scrollWidth <= width, `${f.url()}: ${scrollWidth} px in a ${width} px frame`);
          }
          // The frames take their content's height (posted by the page): Table 2's chart alone is short.
          await page.waitForTimeout(500);
          const heights = await page.evaluate(() => [...document.querySelectorAll('iframe')].map((i) => i.getBoundingClientRect().height));
          assert.ok(heights[2] < 600, `the Table 2 frame is ${heights[2]} px tall at 360 px`);
          assert.ok((await page.evaluate(() => document.documentElement.scrollWidth)) <= 360, 'the example page fits 360 px');
          const refused = await page.evaluate(async () => {
            const { mount } = await import('./embed.js');
            const words = [];
            for (const controls of ['backlash H', ['a', 'b', 'c', 'd', 'e'], ['nope']]) {
              try {
                await mount(document.body, { panel: 'single', controls });
                words.push('accepted');
              } catch (e) {
                words.push(e.message);
              }
            }
            return words;
          });
          assert.match(refused[0], /^mount: controls: "backlash H" is not a field name/);
          assert.match(refused[1], /^mount: controls: at most 4 fields/);
          assert.match(refused[2], /^mount: controls: no field "nope" on the single panel \(names: backlash, mass/);
          await page.screenshot({ path: path.join(shots, 'served-embed-example-360.png'), fullPage: true });
          check();
        } finally {
          await context.close();
        }
      });
    }
  });
}
