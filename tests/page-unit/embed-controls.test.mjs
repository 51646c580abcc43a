// Unit tests of www/embed-controls.js: every control name stands for a field that the panel's
// markup (or, for the table rows its code builds, the panel's code) gives that id, and the
// `controls=` setting is read or refused in words.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { PANELS } from '../../www/panels.js';
import { controlTarget, controlNames, parseControls, MAX_CONTROLS } from '../../www/embed-controls.js';

const source = (name) => readFileSync(new URL(`../../www/panels/${name}`, import.meta.url), 'utf8');

test('every listed name is a field of its panel\'s form, with a label', () => {
  for (const p of PANELS) {
    const names = controlNames(p.name).filter((n) => /^[\w-]+$/.test(n));
    assert.ok(names.length >= 3, `${p.name}: names listed`);
    const form = p.markup.slice(p.markup.indexOf(`<form id="${p.form}"`), p.markup.indexOf('</form>', p.markup.indexOf(`<form id="${p.form}"`)));
    for (const n of names) {
      const t = controlTarget(p.name, n);
      assert.ok(t && t.label, `${p.name}: ${n} has a target and a label`);
      assert.ok(form.includes(`id="${t.id}"`), `${p.name}: ${n} → #${t.id} inside form #${p.form}`);
    }
  }
});

test('H<k> and <column><stage> name the ids the panels\' code builds', () => {
  assert.equal(controlTarget('single', 'H').id, 'h-amplitude-0');
  assert.equal(controlTarget('single', 'H3').id, 'h-amplitude-2');
  assert.equal(controlTarget('gearbox', 'H2').id, 'gb-h-amplitude-1');
  assert.match(source('single.js'), /idPrefix: 'h-'/);
  assert.match(source('gearbox.js'), /idPrefix: 'gb-h-'/);
  assert.match(readFileSync(new URL('../../www/lib/harmonics.js', import.meta.url), 'utf8'), /input\.id = `\$\{idPrefix\}\$\{key\}-\$\{k\}`/);
  assert.equal(controlTarget('gearbox', 'backlash3').id, 'gb-s2-backlash');
  assert.equal(controlTarget('gearbox', 'drag1').id, 'gb-s0-drag_force');
  assert.match(controlTarget('gearbox', 'mass2').label, /^Stage 2nd idler mass \(kg\)$/);
  const gb = source('gearbox.js');
  assert.match(gb, /input\.id = `gb-s\$\{k\}-\$\{col\.key\}`/);
  for (const key of ['mass', 'backlash', 'restitution', 'drag_force']) assert.match(gb, new RegExp(`key: '${key}'`));
  // Not every panel has harmonics or stages; no name is an inherited property.
  assert.equal(controlTarget('map', 'H'), null);
  assert.equal(controlTarget('bifurcation', 'backlash3'), null);
  assert.equal(controlTarget('single', 'toString'), null);
  assert.equal(controlTarget('nope', 'backlash'), null);
});

test('controls=: none, form, or at most MAX_CONTROLS names; anything else refused in words', () => {
  assert.deepEqual(parseControls(undefined), { mode: 'none', names: [] });
  assert.deepEqual(parseControls(null), { mode: 'none', names: [] });
  assert.deepEqual(parseControls('none'), { mode: 'none', names: [] });
  assert.deepEqual(parseControls('form'), { mode: 'form', names: [] });
  assert.deepEqual(parseControls('backlash, H'), { mode: 'strip', names: ['backlash', 'H'] });
  assert.deepEqual(parseControls(['gb-s2-mass']), { mode: 'strip', names: ['gb-s2-mass'] });
  assert.throws(() => parseControls('backlash H'), /^Error: controls: "backlash H" is not a field name/);
  assert.throws(() => parseControls('a,,b'), /controls: "" is not a field name/);
  assert.throws(() => parseControls(Array(MAX_CONTROLS + 1).fill('a')), new RegExp(`at most ${MAX_CONTROLS} fields .* \\(got ${MAX_CONTROLS + 1}\\); use "form"`));
  assert.throws(() => parseControls(/** @type {any} */ (3)), /controls must be "none", "form" or a list of field names \(got 3\)/);
});
