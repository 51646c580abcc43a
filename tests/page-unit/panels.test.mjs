// Unit tests of the panel declaration (www/panels.js) and what is derived from it: every panel's
// files exist and agree with it (markup ids, job handlers), the derived tables and the worker
// protocol (www/protocol.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, existsSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { PANELS, PANEL_NAMES, STATE_KEY, CHART_PANEL, EMBED_CANVAS, MAIN_CHART, panelNamed } from '../../www/panels.js';
import { JOBS, CONTROL, isFinal, errorToMessage, errorFromMessage } from '../../www/protocol.js';

const www = path.join(path.dirname(fileURLToPath(import.meta.url)), '..', '..', 'www');
const scenario = (name) => JSON.parse(readFileSync(path.join(www, '..', 'scenarios', name), 'utf8'));

test('names, ids, state keys, forms and embed names are unique', () => {
  for (const key of ['name', 'id', 'stateKey', 'form', 'label']) {
    const values = PANELS.map((p) => p[key]);
    assert.equal(new Set(values).size, values.length, `unique ${key}: ${values}`);
  }
  const embeds = PANELS.flatMap((p) => p.charts.map((c) => c.embed).filter(Boolean));
  assert.equal(new Set(embeds).size, embeds.length);
  const canvases = PANELS.flatMap((p) => p.charts.map((c) => c.canvas));
  assert.equal(new Set(canvases).size, canvases.length);
});

test('the page states and embed names the page has always used', () => {
  assert.deepEqual(PANEL_NAMES, ['single', 'gearbox', 'bifurcation', 'map', 'optimisation', 'runup']);
  assert.deepEqual(STATE_KEY, { single: 'scenario', gearbox: 'gearbox', bifurcation: 'sweep', map: 'map', optimisation: 'optimization', runup: 'runup' });
  assert.deepEqual(CHART_PANEL, {
    'time-response': 'single', phase: 'single', poincare: 'single', spectrum: 'single',
    gearbox: 'gearbox', bifurcation: 'bifurcation', map: 'map', convergence: 'optimisation',
    runup: 'runup', campbell: 'runup',
  });
  assert.deepEqual(MAIN_CHART, { single: 'time-response', gearbox: 'gearbox', bifurcation: 'bifurcation', map: 'map', optimisation: 'convergence', runup: 'runup' });
  assert.equal(EMBED_CANVAS['time-response'], 'chart');
  assert.equal(panelNamed('map').id, 'map');
  assert.equal(panelNamed('nope'), undefined);
});

test('each panel has exactly one main chart, and it is embeddable', () => {
  for (const p of PANELS) {
    const main = p.charts.filter((c) => c.main);
    assert.equal(main.length, 1, p.name);
    assert.ok(main[0].embed, `${p.name}: its main chart has an embed name`);
  }
});

test('each panel\'s files exist: code with init(ctx), markup with its form, status line and canvases', async () => {
  for (const p of PANELS) {
    const code = readFileSync(path.join(www, 'panels', `${p.name}.js`), 'utf8');
    assert.match(code, /^\/\/ @ts-check/, `${p.name}.js is type-checked`);
    assert.match(code, /export function init\(ctx\)/, `${p.name}.js exports init(ctx)`);
    const { markup } = await import(`../../www/panels/${p.name}-markup.js`);
    assert.equal(p.markup, markup, `${p.name}: the declaration holds its markup file's`);
    assert.ok(markup.includes(`id="${p.form}"`), `${p.name}: the markup holds form #${p.form}`);
    assert.match(markup, /class="status"/, `${p.name}: a status line`);
    for (const c of p.charts) assert.ok(markup.includes(`id="${c.canvas}"`), `${p.name}: canvas #${c.canvas} in the markup`);
  }
});

test('every job has a handler in its panel\'s jobs file, and every handler a declaration', async () => {
  for (const p of PANELS) {
    const file = path.join(www, 'panels', `${p.name}-jobs.js`);
    if (Object.keys(p.jobs).length === 0) {
      assert.ok(!existsSync(file), `${p.name}: no jobs, no jobs file`);
      continue;
    }
    const { handlers } = await import(`../../www/panels/${p.name}-jobs.js`);
    assert.deepEqual(Object.keys(handlers).sort(), Object.keys(p.jobs).sort(), p.name);
    for (const type of Object.keys(p.jobs)) assert.ok(type.startsWith(`${p.name}.`), `${type} is named after its sender`);
  }
});

test('the protocol table: each job has its sender, fields and a final reply', () => {
  const types = PANELS.flatMap((p) => Object.keys(p.jobs));
  assert.deepEqual(Object.keys(JOBS).sort(), types.sort());
  for (const [type, j] of Object.entries(JOBS)) {
    assert.ok(PANEL_NAMES.includes(j.sender), `${type} has a sender`);
    assert.ok(j.replies.length > 0 && j.final === j.replies[j.replies.length - 1], type);
    assert.ok(j.doc.length > 10, `${type} is documented`);
    assert.ok(!['init', 'ready', 'error'].includes(type));
    assert.ok(Array.isArray(j.fields) && j.fields.includes('json'), `${type} sends its document`);
  }
  assert.equal(JOBS['gearbox.run'].sender, 'gearbox');
  assert.ok(isFinal({ type: 'gearbox-result' }, 'gearbox.run'));
  assert.ok(!isFinal({ type: 'progress' }, 'gearbox.run'));
  assert.ok(isFinal({ type: 'error' }, 'map.cells'), 'an error ends any job');
  for (const c of Object.values(CONTROL)) assert.ok(c.sender && c.receiver && c.doc);
});

test('an error keeps its detail across postMessage', () => {
  const e = new Error('pair.backlash must be greater than 0 m (got -1)');
  e.detail = { kind: 'out_of_range', path: 'pair.backlash', unit: 'm', lower: 0 };
  const m = structuredClone(errorToMessage(e));
  const back = errorFromMessage(m);
  assert.equal(back.message, e.message);
  assert.deepEqual(back.detail, e.detail);
  assert.equal(errorFromMessage(structuredClone(errorToMessage(new Error('plain')))).detail, undefined);
});

test('each panel recognises its own documents and no other panel\'s', () => {
  const docs = {
    single: scenario('table1.json'),
    gearbox: scenario('table2-gearbox.json'),
    bifurcation: scenario('sweep-backlash.json'),
    optimisation: scenario('optimize-table2.json'),
    map: { scenario: 'table1', x: { parameter: 'drag_force', from: 0.05, to: 1, steps: 4 }, y: { parameter: 'harmonics[0].amplitude', from: 1, to: 10, steps: 3 } },
  };
  for (const [name, doc] of Object.entries(docs)) {
    assert.deepEqual(PANELS.filter((p) => p.recognise(doc)).map((p) => p.name), [name], name);
  }
  assert.deepEqual(PANELS.filter((p) => p.recognise({ hello: 1 })), []);
});
