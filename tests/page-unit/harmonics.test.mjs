// Unit tests of the harmonics table (www/lib/harmonics.js) shared by the single-pair and gearbox
// forms: labels and units from the unit table, rows added, removed and renumbered, values read
// back. A minimal stand-in for the DOM is enough: the table uses only a few element methods.
import { test } from 'node:test';
import assert from 'node:assert/strict';

/** The few DOM methods the table uses, on plain objects. */
class Element {
  constructor(tag) {
    this.tagName = tag.toUpperCase();
    this.children = [];
    this.parent = null;
    this.attributes = {};
    this.dataset = {};
    this.listeners = {};
    this.id = '';
    this.value = '';
    this.disabled = false;
  }
  appendChild(c) { c.parent = this; this.children.push(c); return c; }
  append(...cs) { cs.forEach((c) => this.appendChild(c)); }
  remove() { if (this.parent) this.parent.children = this.parent.children.filter((c) => c !== this); this.parent = null; }
  replaceChildren(...cs) { this.children = []; this.append(...cs); }
  setAttribute(k, v) { this.attributes[k] = String(v); }
  getAttribute(k) { return this.attributes[k] ?? null; }
  addEventListener(type, fn) { (this.listeners[type] ||= []).push(fn); }
  click() { for (const fn of this.listeners.click || []) fn(); }
  all() { return this.children.flatMap((c) => [c, ...c.all()]); }
  querySelectorAll(sel) { return this.all().filter((e) => (sel === 'input' ? e.tagName === 'INPUT' : sel === '.remove' ? e.className === 'remove' : false)); }
  querySelector(sel) { return this.querySelectorAll(sel)[0] || null; }
  get rows() { return this.children.filter((c) => c.tagName === 'TR'); }
}
const root = new Element('body');
globalThis.document = {
  createElement: (tag) => new Element(tag),
  getElementById: (id) => root.all().find((e) => e.id === id) || null,
};

const { harmonicsTable, harmonicField, harmonicAriaLabel } = await import('../../www/lib/harmonics.js');

function table() {
  const body = new Element('tbody');
  root.replaceChildren(body);
  let changes = 0;
  const t = harmonicsTable({ body, idPrefix: 'gb-h-', onChange: () => { changes++; }, setValue: (input, v) => { input.value = String(v); } });
  return { body, t, changes: () => changes };
}

test('labels and units come from the unit table', () => {
  assert.deepEqual(harmonicField(0, 'order'), { label: 'Harmonic 1 order', unit: '' });
  assert.deepEqual(harmonicField(1, 'amplitude'), { label: 'Harmonic 2 amplitude', unit: 'rad/s' });
  assert.equal(harmonicAriaLabel(2, 'phase'), 'Harmonic 3 phase (rad)');
  assert.equal(harmonicAriaLabel(0, 'order'), 'Harmonic 1 order');
});

test('filled rows show the harmonics; read back they are the same numbers', () => {
  const { body, t } = table();
  const list = [{ order: 1, amplitude: 2 * Math.PI, phase: 0 }, { order: 3, amplitude: 0.5, phase: 1.25 }];
  t.fill(list);
  assert.equal(body.rows.length, 2);
  assert.equal(t.input(1, 'amplitude').value, '0.5');
  assert.equal(t.input(1, 'amplitude').getAttribute('aria-label'), 'Harmonic 2 amplitude (rad/s)');
  const labels = [];
  assert.deepEqual(t.values((input, label) => { labels.push(label); return Number(input.value); }), list);
  assert.deepEqual(labels.slice(0, 3), ['Harmonic 1 order', 'Harmonic 1 amplitude', 'Harmonic 1 phase']);
});

test('an empty list leaves one new row; a new row is the next order with zero amplitude', () => {
  const { body, t } = table();
  t.fill([]);
  assert.equal(body.rows.length, 1);
  t.add(null);
  assert.deepEqual(t.values((input) => Number(input.value)), [{ order: 1, amplitude: 0, phase: 0 }, { order: 2, amplitude: 0, phase: 0 }]);
});

test('removing a row renumbers the rest; the last row cannot be removed', () => {
  const { body, t, changes } = table();
  t.fill([{ order: 1, amplitude: 1, phase: 0 }, { order: 2, amplitude: 2, phase: 0 }, { order: 3, amplitude: 3, phase: 0 }]);
  body.rows[0].querySelector('.remove').click();
  assert.equal(changes(), 1, 'the form is told');
  assert.equal(body.rows.length, 2);
  assert.equal(t.input(0, 'amplitude').value, '2', 'the second harmonic is now the first');
  assert.equal(t.input(0, 'amplitude').id, 'gb-h-amplitude-0');
  assert.equal(t.input(0, 'amplitude').getAttribute('aria-label'), 'Harmonic 1 amplitude (rad/s)');
  assert.equal(t.input(2, 'amplitude'), null);
  assert.ok(body.rows.every((r) => !r.querySelector('.remove').disabled));
  body.rows[0].querySelector('.remove').click();
  assert.ok(body.rows[0].querySelector('.remove').disabled, 'one row left: its remove button is off');
});
