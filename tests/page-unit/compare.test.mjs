// Unit tests of www/lib/compare.js (the A/B pins per panel), in Node.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as compare from '../../www/lib/compare.js';

const docA = JSON.stringify({ pair: { backlash: 3e-4 } });
const docB = JSON.stringify({ pair: { backlash: 1e-4 } });

test('pins are held per panel and listeners hear each change once', () => {
  const heard = [];
  const off = compare.onPinChange((panel) => heard.push(panel));
  compare.pin('single', 'a', { label: 'A', panel: 'single', doc: docA });
  compare.pin('single', 'a', { label: 'A', panel: 'single', doc: docA });
  compare.pin('gearbox', 'b', { label: 'after', panel: 'gearbox', doc: docB });
  assert.deepEqual(heard, ['single', 'gearbox'], 'an identical re-pin is not a change');
  assert.equal(compare.pinned('single').a.doc, docA);
  assert.equal(compare.pinned('single').b, null);
  assert.equal(compare.pinned('gearbox').a, null);
  assert.equal(compare.pinned('gearbox').b.label, 'after');
  off();
  compare.clear('single');
  compare.clear('gearbox');
  assert.deepEqual(heard, ['single', 'gearbox'], 'unsubscribed');
  assert.deepEqual(compare.pinned('single'), { a: null, b: null });
});

test('the pins round-trip through the page state, and nothing pinned stores nothing', () => {
  assert.equal(compare.toState('single'), undefined);
  compare.pin('single', 'a', { label: 'A', panel: 'single', doc: docA });
  compare.pin('single', 'b', { label: 'B', panel: 'single', doc: docB });
  const stored = JSON.parse(JSON.stringify(compare.toState('single')));
  compare.clear('single');
  compare.fromState('single', stored);
  assert.equal(compare.pinned('single').a.doc, docA);
  assert.equal(compare.pinned('single').b.doc, docB);
  compare.fromState('single', undefined);
  assert.deepEqual(compare.pinned('single'), { a: null, b: null });
});

test('malformed pins are refused in words, naming the field', () => {
  assert.throws(() => compare.pin('map', 'a', null), /panel must be one of single, gearbox/);
  assert.throws(() => compare.pin('single', 'c', null), /slot must be "a" or "b"/);
  assert.throws(() => compare.pin('single', 'a', { label: '', panel: 'single', doc: docA }), /"label"/);
  assert.throws(() => compare.pin('single', 'a', { label: 'A', panel: 'gearbox', doc: docA }), /"panel" must be "single"/);
  assert.throws(() => compare.pin('single', 'a', { label: 'A', panel: 'single', doc: '{' }), /"doc" is not JSON/);
  assert.throws(() => compare.fromState('single', { a: { label: 'A', panel: 'single', doc: 1 } }), /"doc" must be/);
  assert.deepEqual(compare.pinned('single'), { a: null, b: null }, 'a refused state changes nothing');
});
