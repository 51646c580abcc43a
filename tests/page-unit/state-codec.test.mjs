// Unit tests of www/state-codec.js (the page-state envelope and its URL code), in Node.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as codec from '../../www/state-codec.js';

const sweep = {
  scenario: { pair: { driver_radius: 0.01415, mass: 0.3508, backlash: 0.0003, restitution: 0.65, drag_force: 0.1 },
    excitation: { period: 0.08, harmonics: [{ order: 1, amplitude: 2 * Math.PI, phase: 0 }] } },
  parameter: 'backlash', from: 1e-5, to: 4e-4, steps: 400, start: 'cold', direction: 'forward',
  notes: 'Non-ASCII survives: µ, ·, Γ, ü.',
};

test('a state round-trips through the URL code bit for bit', async () => {
  const doc = codec.make('bifurcation', { sweep, view: { quantity: 'intensity', colouring: 'branch' } });
  const code = await codec.encode(doc);
  assert.match(code, /^z[A-Za-z0-9_-]+$/, 'compressed, URL-safe, no padding');
  assert.deepEqual(await codec.decode(code), doc);
  assert.equal((await codec.decode(code)).state.sweep.from, 1e-5, 'numbers exact');
  assert.ok(code.length < JSON.stringify(doc).length, 'the code is shorter than the JSON it holds');
});

test('the uncompressed form ("j") decodes too', async () => {
  const doc = codec.make('single', { scenario: sweep.scenario });
  const b64 = Buffer.from(JSON.stringify(doc), 'utf8').toString('base64url');
  assert.deepEqual(await codec.decode(`j${b64}`), doc);
});

test('damaged codes and foreign documents are named', async () => {
  await assert.rejects(codec.decode('zAAAA'), /does not decompress/);
  await assert.rejects(codec.decode('x123'), /must start with z or j/);
  await assert.rejects(codec.decode('j!!'), /not base64url/);
  await assert.rejects(codec.decode(`j${Buffer.from('{oops').toString('base64url')}`), /not JSON/);
  const wrong = (d) => `j${Buffer.from(JSON.stringify(d)).toString('base64url')}`;
  await assert.rejects(codec.decode(wrong({ rattlelab: 'page-state', version: 2, panel: 'single', state: {} })), /version 2 is not supported/);
  await assert.rejects(codec.decode(wrong({ rattlelab: 'page-state', version: 1, panel: 'tables', state: {} })), /panel must be one of single, gearbox, bifurcation, map, optimisation, runup/);
  await assert.rejects(codec.decode(wrong({ hello: 1 })), /not a rattlelab page state/);
  assert.throws(() => codec.make('single', null), /"state" must be an object/);
});

test('the code is found in a fragment with or without other parts', () => {
  assert.equal(codec.fromHash('#state=zABC_-9'), 'zABC_-9');
  assert.equal(codec.fromHash('#x=1&state=jQQ'), 'jQQ');
  assert.equal(codec.fromHash('#bifurcation'), null);
  assert.equal(codec.fromHash(''), null);
});
