// End-to-end test of the single-pair panel's Listen block (www/panels/audio.js) in the system
// Chromium, served and offline: Play renders the form's scenario in a worker and starts a Web
// Audio source (the AudioContext runs, the source's `ended` event comes after Stop and at the end
// of a short sound); an OfflineAudioContext render of the played AudioBuffer equals the samples of
// the downloaded WAV (the core's bytes: audioWav of the same document in the page) to PCM16
// rounding; the WAV's header states mono, 48 kHz, 16 bits and seconds × 48000 samples; the A/B
// toggle of two pinned designs plays both at equal loudness (the same RMS after their gains) and
// switches. Play and WAV leave the panel's status line ("Done in … ms.") as it was. No console
// error and no request outside the page.
// Run: E2E_TESTS=audio.test.mjs bash tests/e2e/run.sh
import { test, describe } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import os from 'node:os';
import { readFileSync } from 'node:fs';
import { targets, openPage } from './common.mjs';

const open = (target) => openPage(target, target.url, {
  ready: (p) => p.waitForFunction(() => document.body.dataset.shellReady === 'true' && document.getElementById('status')?.textContent === 'Ready.', null, { timeout: 30_000 }),
});

const state = (page) => page.getAttribute('#single-listen', 'data-state');
const waitState = (page, s, timeout = 60_000) =>
  page.waitForFunction((s) => document.getElementById('single-listen').dataset.state === s, s, { timeout });

/** The bytes of the download triggered by clicking `sel`. */
async function downloadOf(page, sel) {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click(sel)]);
  const file = path.join(os.tmpdir(), `rattlelab-e2e-${process.pid}-${Date.now()}-${dl.suggestedFilename()}`);
  await dl.saveAs(file);
  return { name: dl.suggestedFilename(), bytes: readFileSync(file) };
}

for (const target of targets) {
  describe(`listen (${target.name})`, () => {
    test('play and stop, the offline render equals the core WAV, A/B at equal loudness', async () => {
      const { context, page, check } = await open(target);
      try {
        // The panel's status line says what the last run did; Play and WAV are no edit of the form,
        // so the check of the form they make leaves that line as it is.
        await page.click('#run');
        await page.waitForFunction(() => /^Done in/.test(document.getElementById('status')?.textContent), null, { timeout: 60_000 });
        const done = await page.textContent('#status');
        await page.fill('#listen-seconds', '1');
        await page.click('#listen-play');
        await waitState(page, 'playing');
        assert.equal(await page.evaluate(() => document.getElementById('single-listen').listen.context.state), 'running', 'the audio graph runs');
        assert.equal(await page.textContent('#status'), done, 'Play leaves the status line alone');
        await page.click('#listen-stop');
        await waitState(page, 'stopped', 10_000);
        assert.equal(await page.getAttribute('#single-listen', 'data-ended'), '1', 'the source ended once');

        // The WAV: the core's bytes for the same document, mono 48 kHz PCM16, 48000 samples.
        const wav = await downloadOf(page, '#listen-wav');
        assert.equal(wav.name, 'rattle.wav');
        assert.equal(await page.textContent('#status'), done, 'WAV leaves the status line alone');
        const b = wav.bytes;
        assert.equal(b.toString('latin1', 0, 4), 'RIFF');
        assert.equal(b.readUInt32LE(4), b.length - 8);
        assert.equal(b.toString('latin1', 8, 16), 'WAVEfmt ');
        assert.equal(b.readUInt16LE(20), 1, 'PCM');
        assert.equal(b.readUInt16LE(22), 1, 'mono');
        assert.equal(b.readUInt32LE(24), 48000);
        assert.equal(b.readUInt16LE(34), 16);
        assert.equal(b.toString('latin1', 36, 40), 'data');
        assert.equal(b.readUInt32LE(40), 2 * 48000, '1 s × 48000 samples × 2 bytes');
        const pcm = Array.from({ length: 48000 }, (_, k) => b.readInt16LE(44 + 2 * k) / 32767);

        // The played buffer through an OfflineAudioContext, and the core's bytes in the page.
        const offline = await page.evaluate(async () => {
          const buffer = document.getElementById('single-listen').listen.buffers[0];
          const ctx = new OfflineAudioContext(1, buffer.length, 48000);
          const s = ctx.createBufferSource();
          s.buffer = buffer;
          s.connect(ctx.destination);
          s.start(0);
          const out = await ctx.startRendering();
          return Array.from(out.getChannelData(0));
        });
        assert.equal(offline.length, 48000);
        let worst = 0;
        for (let k = 0; k < pcm.length; k++) worst = Math.max(worst, Math.abs(offline[k] - pcm[k]));
        assert.ok(worst <= 0.5 / 32767 + 1e-6, `offline render vs WAV: ${worst}`);
        assert.ok(offline.some((x) => Math.abs(x) > 0.5), 'a sound, peak near −1 dBFS');
        const same = await page.evaluate(() => {
          const json = JSON.stringify({ scenario: JSON.parse(document.getElementById('scenario-json')?.textContent), seconds: 1, format: 'pcm16', normalise: { to: 'peak', level_db: -1 } });
          return Array.from(globalThis.rattlelabWasm.audioWav(json));
        });
        assert.deepEqual(Buffer.from(same), b, 'the download is audioWav of the form’s document');

        // A short sound ends by itself.
        await page.fill('#listen-seconds', '0.2');
        await page.click('#listen-play');
        await waitState(page, 'playing');
        await waitState(page, 'stopped', 10_000);
        assert.equal(await page.getAttribute('#single-listen', 'data-ended'), '2');

        // A/B: Table 1 pinned as A, the backlash 0.1 mm as B.
        assert.equal(await page.isDisabled('#listen-play-ab'), true, 'no A/B without two pins');
        await page.click('#single-pin-a');
        await page.fill('#backlash', '0.1');
        await page.click('#single-pin-b');
        assert.equal(await page.isDisabled('#listen-play-ab'), false);
        await page.fill('#listen-seconds', '1');
        await page.click('#listen-play-ab');
        await waitState(page, 'playing');
        assert.equal(await page.getAttribute('#single-listen', 'data-ab'), 'a');
        const levels = await page.evaluate(() => {
          const l = document.getElementById('single-listen').listen;
          const rms = (buf) => {
            const x = buf.getChannelData(0);
            let s = 0;
            for (const v of x) s += v * v;
            return Math.sqrt(s / x.length);
          };
          return { rms: l.buffers.map(rms), gains: [l.ab.a, l.ab.b], state: l.context.state };
        });
        assert.equal(levels.state, 'running');
        const heard = levels.rms.map((r, k) => r * levels.gains[k]);
        assert.ok(Math.abs(heard[0] / heard[1] - 1) < 1e-3, `equal loudness: ${heard}`);
        assert.ok(Math.abs(levels.rms[0] / levels.rms[1] - 1) > 0.01, 'the raw designs differ in level');
        await page.check('#listen-ab-b');
        assert.equal(await page.getAttribute('#single-listen', 'data-ab'), 'b');
        await page.click('#listen-stop');
        await waitState(page, 'stopped', 10_000);
        check();
      } finally {
        await context.close();
      }
    });
  });
}
