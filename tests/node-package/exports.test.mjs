// The declarations match the module: every function pkg/node/rattlelab.js exports is declared in
// pkg/node/rattlelab.d.ts with as many parameters as the JS function takes, every declared
// function is exported, and no declaration falls back to `any`. The .d.ts is read with the
// TypeScript compiler's parser (examples/node_modules/typescript), not with regular expressions.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { examples, pkgDir } from './common.mjs';

const require = createRequire(import.meta.url);
const ts = require(path.join(examples, 'node_modules', 'typescript'));

const dtsPath = path.join(pkgDir, 'rattlelab.d.ts');
const source = ts.createSourceFile(dtsPath, readFileSync(dtsPath, 'utf8'), ts.ScriptTarget.Latest, true);

/** name → parameter names of every `export function` in the .d.ts. */
function declaredFunctions() {
  const out = new Map();
  for (const st of source.statements) {
    if (!ts.isFunctionDeclaration(st) || !st.name) continue;
    const exported = st.modifiers?.some((m) => m.kind === ts.SyntaxKind.ExportKeyword);
    if (!exported) continue;
    assert.ok(!out.has(st.name.text), `${st.name.text} is declared twice (overloads are not used here)`);
    out.set(st.name.text, st.parameters.map((p) => ({ name: p.name.getText(source), optional: !!p.questionToken })));
  }
  return out;
}

const mod = require(path.join(pkgDir, 'rattlelab.js'));
const exported = new Map(Object.entries(mod).filter(([, v]) => typeof v === 'function'));
const declared = declaredFunctions();

test('the module exports the functions of the JS API', () => {
  // a floor, so that a broken build (or a broken parse of it) cannot pass the comparisons below
  assert.ok(exported.size >= 40, `only ${exported.size} functions exported`);
  for (const f of ['simulate', 'simulateSeries', 'gearbox', 'spectrum', 'optimizeAlgorithm', 'drawTimeResponse']) {
    assert.ok(exported.has(f), `${f} missing from rattlelab.js`);
  }
});

test('every exported function is declared in rattlelab.d.ts', () => {
  const undeclared = [...exported.keys()].filter((f) => !declared.has(f));
  assert.deepEqual(undeclared, [], `exported but not declared: ${undeclared.join(', ')}`);
});

test('every declared function is exported', () => {
  const missing = [...declared.keys()].filter((f) => !exported.has(f));
  assert.deepEqual(missing, [], `declared but not exported: ${missing.join(', ')}`);
});

test('declared parameters match each JS function’s arity', () => {
  for (const [name, fn] of exported) {
    const params = declared.get(name);
    if (!params) continue; // reported above
    assert.equal(fn.length, params.length, `${name} takes ${fn.length} parameters, declared ${params.map((p) => p.name).join(', ')}`);
  }
});

test('no declaration is typed `any`', () => {
  const anys = [];
  const visit = (node) => {
    if (node.kind === ts.SyntaxKind.AnyKeyword) {
      const { line } = source.getLineAndCharacterOfPosition(node.getStart(source));
      anys.push(`line ${line + 1}`);
    }
    ts.forEachChild(node, visit);
  };
  visit(source);
  assert.deepEqual(anys, []);
});

test('every exported declaration has a doc comment', () => {
  const bare = [];
  for (const st of source.statements) {
    const exportedDecl = st.modifiers?.some((m) => m.kind === ts.SyntaxKind.ExportKeyword);
    if (!exportedDecl || !st.name) continue;
    if (ts.getJSDocCommentsAndTags(st).length === 0) bare.push(st.name.text);
  }
  assert.deepEqual(bare, [], `no /** … */ comment: ${bare.join(', ')}`);
});
