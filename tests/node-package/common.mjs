// Shared by the node-package tests: paths, a child-process runner, the crate's [package] table.
import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const here = path.dirname(fileURLToPath(import.meta.url));
export const root = path.resolve(here, '..', '..');
export const pkgDir = path.join(root, 'pkg', 'node');
export const examples = path.join(root, 'examples');
export const tsc = path.join(examples, 'node_modules', '.bin', 'tsc');

/** Runs a command; returns { status, stdout, stderr } (never throws on a non-zero exit). */
export function run(cmd, args, opts = {}) {
  const r = spawnSync(cmd, args, { encoding: 'utf8', timeout: 120_000, ...opts });
  if (r.error) throw r.error;
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}

/** Fails with the command's output when it did not exit 0. */
export function runOk(cmd, args, opts = {}) {
  const r = run(cmd, args, opts);
  if (r.status !== 0) {
    throw new Error(`${cmd} ${args.join(' ')} exited ${r.status}\n${r.stdout}\n${r.stderr}`);
  }
  return r;
}

/** npm with no registry: --offline, and a registry address nothing listens on. */
export function npmOffline(args, cwd) {
  return runOk('npm', [...args, '--offline', '--no-audit', '--no-fund'], {
    cwd,
    env: { ...process.env, npm_config_registry: 'http://127.0.0.1:9/' },
  });
}

/** A fresh temporary folder (outside the repository unless `parent` is given), removed by `t.after`. */
export function tempDir(t, parent = os.tmpdir(), prefix = 'rattlelab-') {
  mkdirSync(parent, { recursive: true });
  const dir = mkdtempSync(path.join(parent, prefix));
  t.after(() => rmSync(dir, { recursive: true, force: true }));
  return dir;
}

/** The string fields of Cargo.toml's [package] table (name, version, description, license, …). */
export function cargoPackage() {
  const text = readFileSync(path.join(root, 'Cargo.toml'), 'utf8');
  const table = text.split(/^\[package\]\s*$/m)[1].split(/^\[/m)[0];
  const fields = {};
  for (const m of table.matchAll(/^(\w[\w-]*)\s*=\s*"((?:[^"\\]|\\.)*)"\s*$/gm)) fields[m[1]] = m[2];
  return fields;
}

/** A scenario file of scenarios/ as an object. */
export function scenarioFile(name) {
  return JSON.parse(readFileSync(path.join(root, 'scenarios', `${name}.json`), 'utf8'));
}
