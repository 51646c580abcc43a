// Unit tests of www/lib/report.js's document (reportHtml), in Node: self-contained, every chart
// given, the scenario and the assumptions, escaped text.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { reportHtml, esc, REPORT_CSS } from '../../www/lib/report.js';

const svg = (n) => `<svg xmlns="http://www.w3.org/2000/svg" width="300" height="200"><text>chart ${n}</text></svg>`;
const parts = {
  panel: 'Single pair',
  date: '2026-12-17T01:00:00.000Z',
  version: '0.1.0',
  link: 'http://127.0.0.1:8000/index.html#state=zABC',
  notes: ['Drag F = 0.3 N, assumed <not> from the paper.'],
  charts: [{ title: 'time response chart', svg: svg(1) }, { title: 'phase map', svg: svg(2) }, { title: 'spectrum', svg: null }],
  tables: [{ title: 'Rattle metrics', html: '<table><tr><th>Impact rate</th><td>212.5</td></tr></table>' }],
  documents: [{ title: 'Scenario document (SI, normalised)', json: JSON.stringify({ pair: { backlash: 0.0003 } }, null, 2) }],
};

test('the report holds every drawn chart as SVG, the scenario, the notes, the date and the version', () => {
  const html = reportHtml(parts);
  assert.equal(html.match(/<svg\b/g).length, 2, 'one <svg> per drawn chart');
  assert.match(html, /Not drawn/, 'an undrawn chart is said, not dropped');
  assert.match(html, /&quot;backlash&quot;: 0\.0003/, 'the scenario JSON, escaped');
  assert.match(html, /assumed &lt;not&gt; from the paper/, 'notes are text, escaped');
  assert.match(html, /rattlelab 0\.1\.0/);
  assert.match(html, /2026-12-17 01:00:00 UTC/);
  assert.match(html, /<td>212\.5<\/td>/);
});

test('the report is self-contained and printable: one inline stylesheet with print rules, no script, nothing loaded', () => {
  const html = reportHtml(parts);
  assert.ok(!/<script/i.test(html), 'no script');
  assert.ok(!/<link\b|<img\b|<iframe\b|@import|url\(/i.test(html), 'no external resource');
  assert.match(REPORT_CSS, /@media print/);
  assert.match(REPORT_CSS, /break-inside: avoid/);
  assert.equal(html.match(/<style>/g).length, 1);
  assert.equal(esc('<a href="x">&</a>'), '&lt;a href=&quot;x&quot;&gt;&amp;&lt;/a&gt;');
});

test('a scenario without notes says so', () => {
  assert.match(reportHtml({ ...parts, notes: [] }), /states no assumptions/);
});

test("the served page's policy allows exactly the report's stylesheet (its blob: window inherits the policy)", async () => {
  const { readFileSync } = await import('node:fs');
  const { createHash } = await import('node:crypto');
  const html = readFileSync(new URL('../../www/index.html', import.meta.url), 'utf8');
  const csp = /<meta http-equiv="Content-Security-Policy" content="([^"]+)"/.exec(html)[1];
  const style = /style-src ([^;]+)/.exec(csp)[1];
  const hash = createHash('sha256').update(REPORT_CSS, 'utf8').digest('base64');
  assert.ok(style.includes(`'sha256-${hash}'`), `style-src lists 'sha256-${hash}' (got: ${style})`);
  assert.ok(!style.includes("'unsafe-inline'"), 'no other inline style is allowed');
});
