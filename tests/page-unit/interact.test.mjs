// The pure parts of chart zoom (www/lib/zoom.js), PNG export at a resolution
// (www/lib/export-png.js), stale results (www/lib/stale.js) and exact form values
// (www/lib/format.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { inflateSync, deflateSync } from 'node:zlib';
import { roundOut, zoomAxis, panAxis, rangeWords } from '../../www/lib/zoom.js';
import { exportSize, wrapLines, crc32, withDpi, captionFor } from '../../www/lib/export-png.js';
import { isStale } from '../../www/lib/stale.js';
import { setExact, exactValue, FIELD_DIGITS } from '../../www/lib/format.js';

test('zoom limits are rounded outwards to what one pixel resolves', () => {
  // 1 px = 0.000375 mm: the step is 0.0002 (the largest 1, 2, 5 × 10^k not above a pixel).
  assert.equal(roundOut(0.2601734, 0.000375, -1), 0.26);
  assert.equal(roundOut(0.2901734, 0.000375, 1), 0.2902);
  for (const [v, px] of [[0.2601734, 0.000375], [-12.345678, 0.07], [16123.4567, 3.3], [1e-7 * 3.14159, 1e-9]]) {
    const lo = roundOut(v, px, -1);
    const hi = roundOut(v, px, 1);
    assert.ok(lo <= v && v - lo < px, `down within a pixel: ${v} → ${lo}`);
    assert.ok(hi >= v && hi - v < px, `up within a pixel: ${v} → ${hi}`);
    // No more digits than the step: the shortest form has at most as many decimals as it.
    const decimals = (x) => (String(x).split('.')[1] || '').length;
    const step = 10 ** Math.floor(Math.log10(px));
    assert.ok(decimals(lo) <= Math.max(0, -Math.floor(Math.log10(step))), `${lo} is short`);
  }
  assert.equal(roundOut(5, 0, 1), 5, 'a zero pixel leaves the value as it is');
});

test('zooming keeps the point under the cursor and pans by a fraction of the window', () => {
  const [a, b] = zoomAxis([0, 10], 0.5, 4);
  assert.deepEqual([a, b], [2, 7]);
  assert.equal((4 - a) / (b - a), (4 - 0) / 10, 'the cursor stays at the same fraction');
  const [la, lb] = zoomAxis([1, 1000], 0.5, 10, true);
  assert.ok(Math.abs(Math.log10(la) - 0.5) < 1e-12 && Math.abs(Math.log10(lb) - 2) < 1e-12, `log zoom in decades (${la}, ${lb})`);
  assert.deepEqual(panAxis([2, 7], 0.1), [2.5, 7.5]);
  const [pa, pb] = panAxis([1, 100], 0.5, true);
  assert.ok(Math.abs(pa - 10 ** 1) < 1e-9 && Math.abs(pb - 10 ** 3) < 1e-9);
  assert.equal(rangeWords({ x: [0.26, 0.29] }), 'x 0.26 – 0.29');
  assert.equal(rangeWords(undefined), '');
});

test('PNG export: the width in pixels is dpi × width / 25.4, the layout kept within the core ratio', () => {
  const s = exportSize(900, 450, 300, 160);
  assert.equal(s.widthPx, Math.round((300 * 160) / 25.4)); // 1890 px across 160 mm at 300 dpi
  assert.equal(s.ratio * s.layoutW, s.widthPx);
  assert.equal(s.heightPx, Math.round(s.layoutH * s.ratio));
  assert.equal(s.layoutW, 900, 'the on-screen layout when its ratio is within 0.5–8');
  // A small chart exported large: ratio capped at 8, the layout widened.
  const big = exportSize(300, 150, 1200, 500);
  assert.equal(big.ratio, 8);
  assert.equal(Math.round(big.layoutW * 8), big.widthPx);
  assert.equal(big.layoutH / big.layoutW, 0.5, 'aspect kept');
  assert.throws(() => exportSize(900, 450, 0, 160), /dpi must be from 30 to 2400/);
  assert.throws(() => exportSize(900, 450, 300, NaN), /width must be from 10 to 1000 mm/);
});

test('captions wrap to the width and name the scenario', () => {
  const lines = wrapLines('aa bb cc dd', 5, (s) => s.length);
  assert.deepEqual(lines, ['aa bb', 'cc dd']);
  const cap = captionFor('time response chart', 'single', { scenario: { pair: { mass: 0.1, backlash: 0.0003, restitution: 0.65, drag_force: 0.5, driver_radius: 0.04 }, excitation: { period: 0.08, harmonics: [{ order: 1, amplitude: 6.283185307179586, phase: 0 }] } } }, 'Table 1');
  assert.match(cap, /^rattlelab, time response chart, Table 1\. /);
  assert.match(cap, /j = 0\.3 mm/);
  assert.match(cap, /T = 80 ms/);
});

test('the PNG gets a valid pHYs chunk saying its dpi', () => {
  // CRC-32 check value of "123456789".
  assert.equal(crc32(new TextEncoder().encode('123456789')), 0xcbf43926);
  // A 1 × 1 PNG: signature, IHDR, IDAT, IEND.
  const chunk = (type, data) => {
    const out = new Uint8Array(12 + data.length);
    const v = new DataView(out.buffer);
    v.setUint32(0, data.length);
    out.set(new TextEncoder().encode(type), 4);
    out.set(data, 8);
    v.setUint32(8 + data.length, crc32(out.subarray(4, 8 + data.length)));
    return out;
  };
  const ihdr = new Uint8Array([0, 0, 0, 1, 0, 0, 0, 1, 8, 2, 0, 0, 0]);
  const png = new Uint8Array([137, 80, 78, 71, 13, 10, 26, 10, ...chunk('IHDR', ihdr), ...chunk('IDAT', new Uint8Array(deflateSync(Buffer.from([0, 255, 0, 0])))), ...chunk('IEND', new Uint8Array())]);
  const out = withDpi(png, 300);
  assert.equal(out.length, png.length + 21);
  // Walk the chunks: every CRC checks, pHYs right after IHDR with 11811 px/m (300 dpi).
  const v = new DataView(out.buffer);
  const types = [];
  for (let at = 8; at < out.length;) {
    const n = v.getUint32(at);
    const type = new TextDecoder().decode(out.subarray(at + 4, at + 8));
    types.push(type);
    assert.equal(v.getUint32(at + 8 + n), crc32(out.subarray(at + 4, at + 8 + n)), `${type} CRC`);
    if (type === 'pHYs') {
      assert.equal(v.getUint32(at + 8), Math.round(300 / 0.0254));
      assert.equal(v.getUint32(at + 12), 11811);
      assert.equal(out[at + 16], 1, 'unit: metre');
    }
    if (type === 'IDAT') assert.equal(inflateSync(out.subarray(at + 8, at + 8 + n)).length, 4, 'image data untouched');
    at += 12 + n;
  }
  assert.deepEqual(types, ['IHDR', 'pHYs', 'IDAT', 'IEND']);
});

test('a result is stale when the form document differs from its own, not for a view change', () => {
  const shown = { scenario: { pair: { backlash: 0.0003 } }, view: { chartPeriods: 3 } };
  assert.equal(isStale(structuredClone(shown), shown, 'scenario'), false);
  assert.equal(isStale({ ...shown, view: { chartPeriods: 5 } }, shown, 'scenario'), false, 'a view setting is not the document');
  assert.equal(isStale({ scenario: { pair: { backlash: 0.0004 } } }, shown, 'scenario'), true);
  assert.equal(isStale(null, shown, 'scenario'), true, 'an invalid form no longer describes the result');
  assert.equal(isStale(null, undefined, 'scenario'), false, 'no result, nothing stale');
});

test('fields show a few digits and give the exact value back until edited', () => {
  const input = { value: '', dataset: /** @type {Record<string, string>} */ ({}), title: '', removeAttribute() { this.title = ''; } };
  // 2π rad/s, and 0.123456789012345 m shown in mm.
  setExact(/** @type {any} */ (input), 2 * Math.PI, 1);
  assert.equal(input.value, '6.28319');
  assert.equal(input.value.replace(/[-.]/g, '').replace(/^0+/, '').length, FIELD_DIGITS);
  assert.equal(exactValue(/** @type {any} */ (input), Number(input.value)), 2 * Math.PI, 'the exact value underneath');
  setExact(/** @type {any} */ (input), 0.000123456789012345, 1000);
  assert.equal(input.value, '0.123457');
  assert.equal(exactValue(/** @type {any} */ (input), Number(input.value) / 1000), 0.000123456789012345);
  input.value = '0.2';
  assert.equal(exactValue(/** @type {any} */ (input), 0.0002), 0.0002, 'an edited field gives what is typed');
});
