// Unit tests of runMissing (www/panels/compare.js): how the single-pair and gearbox panels run
// their pinned designs that have no result yet, with a stand-in pool and compare section. It runs
// only when the panel is idle, its worker ready and a pair is there to compare; each result is
// stored under its own document; the progress goes from 0 to 1 over the jobs; the panel is marked
// running for the time of the run and idle after; a failure is said in the status line, a cancel
// is not. Needs www/pkg (the glue www/lib/jobs.js imports through www/lib/wasm.js; nothing of it runs).
import { test } from 'node:test';
import assert from 'node:assert/strict';

globalThis.RATTLELAB_OFFLINE = { workerSource: '', wasmBase64: '' };
const { runMissing } = await import('../../www/panels/compare.js');
const { Cancelled } = await import('../../www/lib/jobs.js');

/** A stand-in panel: its compare section keeps results by document; the pool answers each job. */
function panel({ docs = ['docA', 'docB'], pair = true, fail = null } = {}) {
  const stored = new Map();
  const log = { status: [], progress: [], runs: 0, renders: 0, redraws: 0, finishes: 0, runningDuringRun: [] };
  const state = { running: false, runWhenReady: false };
  const ui = { run: { disabled: false }, cancel: { disabled: true }, progress: { set value(v) { log.progress.push(v); } } };
  const pool = {
    ready: true,
    async run(jobs, { onReply }) {
      log.runs += 1;
      log.runningDuringRun.push([state.running, ui.run.disabled, ui.cancel.disabled]);
      if (fail) throw fail;
      jobs.forEach((job, k) => {
        onReply({ type: 'progress', done: 1, total: 2 }, k);
        onReply({ type: 'other', result: 'not a result' }, k);
        onReply({ type: 'gearbox-result', result: `result of ${job.json}` }, k);
      });
    },
  };
  const cmp = {
    pair: () => (pair ? {} : null),
    store: (doc, result) => stored.set(doc, result),
    render: () => { log.renders += 1; },
  };
  const o = {
    cmp,
    pool,
    state,
    ui,
    pending: () => {
      const left = docs.filter((d) => !stored.has(d));
      return { docs: left, jobs: left.map((json) => ({ type: 'gearbox.run', json })) };
    },
    reply: 'gearbox-result',
    noun: ['gearbox', 'gearboxes'],
    finish: () => {
      log.finishes += 1;
      state.running = false;
      ui.run.disabled = false;
      ui.cancel.disabled = true;
    },
    setStatus: (text, isError = false) => log.status.push([text, isError]),
    failure: (e) => `it broke (${e.message})`,
    redraw: () => { log.redraws += 1; },
  };
  return { o, stored, log, state };
}

/** Lets the zero-delay timers and the promise chain of a run finish. */
const settle = () => new Promise((resolve) => setTimeout(resolve, 20));

test('the missing designs run once, each result stored under its own document', async () => {
  const { o, stored, log, state } = panel();
  runMissing(o);
  await settle();
  assert.deepEqual([...stored], [['docA', 'result of docA'], ['docB', 'result of docB']]);
  assert.equal(log.runs, 1, 'one run; the one after it finds nothing missing');
  assert.deepEqual(log.runningDuringRun, [[true, true, false]], 'running, Run disabled and Cancel enabled while it runs');
  assert.equal(state.running, false, 'idle after');
  assert.deepEqual(log.status, [['Running the pinned gearboxes…', false], ['Done: A and B compared.', false]]);
  assert.equal(log.progress.at(-1), 1);
  assert.ok(log.progress.every((v, k) => v >= 0 && v <= 1 && (k === 0 || v >= log.progress[k - 1])), `progress rises from 0 to 1: ${log.progress}`);
  assert.equal(log.renders, 1);
  assert.equal(log.redraws, 1);
});

test('one missing design is named in the singular', async () => {
  const { o, log } = panel({ docs: ['docA'] });
  runMissing(o);
  await settle();
  assert.equal(log.status[0][0], 'Running the pinned gearbox…');
});

test('nothing runs while the panel runs, waits to run, has no worker, or has no pair', async () => {
  for (const [what, change] of [
    ['running', (p) => { p.state.running = true; }],
    ['run when ready', (p) => { p.state.runWhenReady = true; }],
    ['worker not ready', (p) => { p.o.pool.ready = false; }],
  ]) {
    const p = panel();
    change(p);
    runMissing(p.o);
    await settle();
    assert.equal(p.log.runs, 0, what);
    assert.deepEqual(p.log.status, [], `${what}: the status line is left alone`);
  }
  const p = panel({ pair: false });
  runMissing(p.o);
  await settle();
  assert.equal(p.log.runs, 0, 'no pair to compare');
});

test('a failure is said in the status line as an error; a cancel says nothing', async () => {
  const failed = panel({ fail: new Error('no memory') });
  runMissing(failed.o);
  await settle();
  assert.deepEqual(failed.log.status.at(-1), ['The pinned gearbox did not run: it broke (no memory)', true]);
  assert.equal(failed.log.finishes, 1);
  assert.equal(failed.log.progress.at(-1), 0);
  assert.equal(failed.stored.size, 0);
  const cancelled = panel({ fail: new Cancelled() });
  runMissing(cancelled.o);
  await settle();
  assert.deepEqual(cancelled.log.status, [['Running the pinned gearboxes…', false]], 'only the running line');
  assert.equal(cancelled.log.finishes, 0, 'the cancel itself ended the run');
});
