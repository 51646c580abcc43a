// Unit tests of the job runner (www/lib/jobs.js) every panel uses, with a stand-in Worker that
// speaks the protocol of www/protocol.js: `init` → `ready`; a job → its declared replies, the last
// one final; `error` replies carrying the core's detail. Needs www/pkg (the glue www/lib/wasm.js
// imports; nothing of it runs here).
import { test } from 'node:test';
import assert from 'node:assert/strict';

/** Every stand-in worker made, and what each was sent. */
const made = [];
class FakeWorker {
  constructor() {
    this.sent = [];
    this.terminated = false;
    made.push(this);
  }
  postMessage(msg) {
    this.sent.push(msg);
    if (this.terminated) return;
    const reply = (m) => setTimeout(() => { if (!this.terminated) this.onmessage({ data: m }); }, 1);
    if (msg.type === 'init') return reply({ type: 'ready' });
    const base = { id: msg.id, job: msg.job };
    if (msg.type === 'map.cells') {
      if (msg.json === 'bad') return reply({ ...base, type: 'error', error: { message: 'x.steps must be …', detail: { kind: 'out_of_range', path: 'x.steps' } } });
      // The core trapped (a WebAssembly.RuntimeError): the worker says so with `trap`.
      if (msg.json === 'trap') return reply({ ...base, type: 'error', error: { message: 'unreachable', detail: null, trap: true } });
      return reply({ ...base, type: 'cells', cells: Array.from({ length: msg.count }, (_, k) => ({ index: msg.start + k })) });
    }
    if (msg.type === 'gearbox.run') {
      if (msg.json === 'hang') return undefined; // runs until cancelled
      reply({ ...base, type: 'progress', done: 1, total: 2 });
      return reply({ ...base, type: 'gearbox-result', result: { worst_db: 77 } });
    }
    throw new Error(`unexpected ${msg.type}`);
  }
  terminate() { this.terminated = true; }
}
globalThis.Worker = FakeWorker;
// The offline path of www/lib/wasm.js: workers from a blob: URL (Node has Blob and createObjectURL).
globalThis.RATTLELAB_OFFLINE = { workerSource: '', wasmBase64: '' };
const { createPool, Cancelled, prestart } = await import('../../www/lib/jobs.js');

const cells = (start, count, json = 'ok') => ({ type: 'map.cells', json, start, count });

test('jobs go to whichever worker is free; every reply reaches the caller with its job index', async () => {
  made.length = 0;
  const pool = createPool();
  const got = [];
  await pool.run([cells(0, 2), cells(2, 2), cells(4, 1), cells(5, 3)], { size: 2, onReply: (msg, job) => got.push([job, msg.cells.map((c) => c.index)]) });
  assert.equal(made.length, 2, 'two workers');
  assert.deepEqual(got.sort((a, b) => a[0] - b[0]), [[0, [0, 1]], [1, [2, 3]], [2, [4]], [3, [5, 6, 7]]]);
  const jobsSent = made.flatMap((w) => w.sent.filter((m) => m.type === 'map.cells'));
  assert.equal(jobsSent.length, 4);
  assert.ok(made.every((w) => w.sent.filter((m) => m.type === 'map.cells').length >= 1), 'both workers worked');
  assert.ok(jobsSent.every((m) => m.id === jobsSent[0].id), 'one run id');
});

test('a job ends with its declared final reply, not before', async () => {
  const pool = createPool({ warm: 1 });
  const types = [];
  await pool.run([{ type: 'gearbox.run', json: 'ok' }], { onReply: (msg) => types.push(msg.type) });
  assert.deepEqual(types, ['progress', 'gearbox-result']);
});

test('an error reply rejects the run with an Error that keeps the core\'s detail', async () => {
  const pool = createPool();
  await assert.rejects(pool.run([cells(0, 1), cells(1, 1, 'bad')], { size: 1 }), (e) => {
    assert.equal(e.message, 'x.steps must be …');
    assert.deepEqual(e.detail, { kind: 'out_of_range', path: 'x.steps' });
    return true;
  });
  // The pool is free again.
  await pool.run([cells(0, 1)], { size: 1 });
});

test('keepGoing: an error ends only its job, and is handed to onReply', async () => {
  const pool = createPool();
  const got = [];
  await pool.run([cells(0, 1, 'bad'), cells(1, 1)], { size: 1, keepGoing: true, onReply: (msg, job) => got.push([job, msg.type, msg.error?.detail?.path]) });
  assert.deepEqual(got, [[0, 'error', 'x.steps'], [1, 'cells', undefined]]);
});

test('a trapped core: the run rejects, that worker is replaced and never used again', async () => {
  made.length = 0;
  let ready = 0;
  const pool = createPool({ warm: 1, onReady: () => { ready++; } });
  await new Promise((r) => setTimeout(r, 10));
  await assert.rejects(pool.run([cells(0, 1, 'trap')]), (e) => e.message === 'unreachable' && e.trap === true && !e.detail);
  assert.ok(made[0].terminated, 'the trapped worker is terminated');
  assert.equal(made.length, 2, 'a fresh worker in its place');
  assert.equal(pool.size, 1, 'the pool keeps its size');
  await new Promise((r) => setTimeout(r, 10));
  assert.equal(ready, 2, 'the fresh worker is ready');
  const got = [];
  await pool.run([cells(0, 1)], { onReply: (m) => got.push(m.type) });
  assert.deepEqual(got, ['cells']);
  assert.ok(made[0].sent.filter((m) => m.type === 'map.cells').length === 1, 'the trapped worker got no job after its trap');
});

test('keepGoing with a trap: the job fails, the fresh worker takes the remaining jobs', async () => {
  made.length = 0;
  const pool = createPool();
  const got = [];
  await pool.run([cells(0, 1, 'trap'), cells(1, 1), cells(2, 1)], { size: 1, keepGoing: true, onReply: (msg, job) => got.push([job, msg.type]) });
  assert.deepEqual(got, [[0, 'error'], [1, 'cells'], [2, 'cells']]);
  assert.equal(made.length, 2);
  assert.ok(made[0].terminated);
  assert.equal(made[1].sent.filter((m) => m.type === 'map.cells').length, 2, 'the fresh worker ran the rest');
});

test('cancel rejects the run with Cancelled, terminates the workers and starts the warm ones again', async () => {
  made.length = 0;
  let ready = 0;
  const pool = createPool({ warm: 1, onReady: () => { ready++; } });
  await new Promise((r) => setTimeout(r, 10));
  assert.equal(ready, 1);
  assert.ok(pool.ready);
  const running = pool.run([{ type: 'gearbox.run', json: 'hang' }]);
  await new Promise((r) => setTimeout(r, 10));
  assert.ok(pool.running);
  pool.cancel();
  await assert.rejects(running, (e) => e instanceof Cancelled);
  assert.ok(made[0].terminated, 'the busy worker is terminated');
  assert.equal(made.length, 2, 'a new warm worker');
  await new Promise((r) => setTimeout(r, 10));
  assert.equal(ready, 2, 'ready again');
  assert.ok(!pool.running);
  const types = [];
  await pool.run([{ type: 'gearbox.run', json: 'ok' }], { onReply: (m) => types.push(m.type) });
  assert.deepEqual(types, ['progress', 'gearbox-result'], 'a new run works');
  pool.close();
  assert.ok(made.every((w) => w.terminated), 'close() frees every worker');
});

test('a job type the declaration does not have is refused', async () => {
  const pool = createPool();
  await assert.rejects(pool.run([{ type: 'run', json: '{}' }], { size: 1 }), /no job run in the panel declaration/);
});

test('prestarted workers are taken by the first pools, ready, before any new one starts', async () => {
  made.length = 0;
  prestart(2);
  assert.equal(made.length, 2, 'two spare workers at once');
  // Both are ready before any pool takes them (their `ready` is kept for the pool).
  await new Promise((r) => setTimeout(r, 10));
  const pool = createPool();
  const got = [];
  await pool.run([cells(0, 2), cells(2, 2), cells(4, 1)], { size: 2, onReply: (msg, job) => got.push([job, msg.cells.length]) });
  assert.equal(made.length, 2, 'the pool used the spares, no new worker');
  assert.deepEqual(got.sort((a, b) => a[0] - b[0]), [[0, 2], [1, 2], [2, 1]]);
  assert.ok(made.every((w) => w.sent.filter((m) => m.type === 'init').length === 1), 'each worker got one init');
  assert.ok(made.every((w) => w.sent.some((m) => m.type === 'map.cells')), 'both spares worked');
  // With the spares taken, the next pool starts its own.
  const other = createPool({ warm: 1 });
  assert.equal(made.length, 3);
  other.close();
  pool.close();
});
