// @ts-check
// The single-pair panel's Listen block: the sound of the form's scenario (its impacts through the
// core's housing modes, docs/model.md "Auralisation"), rendered in a worker (job `single.audio`,
// renderAudio + audioWav), played with Web Audio (an AudioBuffer of the worker's Float32Array),
// downloaded as the core's WAV bytes, and an A/B toggle between the two designs pinned in
// www/lib/compare.js: both loop together, each through its own gain, and the toggle moves which
// one is heard, at equal loudness (the same RMS) or with one gain for both.
//
// The section carries its state for tests and for the user's eye: data-state (idle, rendering,
// playing, stopped), data-ab ('a' / 'b' while A/B plays) and data-gain-a / data-gain-b.
import { el, downloadBlob } from '../lib/dom.js';
import { createPool, Cancelled } from '../lib/jobs.js';
import * as compare from '../lib/compare.js';
import { audioDocument, abGains, SAMPLE_RATE } from '../lib/audio.js';

/**
 * @typedef {object} ListenOptions
 * @property {Element} after                 the element the block goes after
 * @property {() => string | null} current   the form's scenario JSON (null when it is not valid)
 */

/** A labelled input. */
function labelled(/** @type {string} */ text, /** @type {HTMLElement} */ input, /** @type {string} */ unit = '') {
  const l = el('label', 'inline-field', text + ' ');
  l.append(input);
  if (unit) l.append(el('span', 'unit', ` ${unit}`));
  return l;
}

/** @param {ListenOptions} o */
export function mountListen(o) {
  const section = /** @type {HTMLElement & { listen?: any }} */ (el('section', 'panel listen-panel'));
  section.id = 'single-listen';
  section.setAttribute('aria-labelledby', 'single-listen-title');
  section.dataset.state = 'idle';
  const title = el('h2', '', 'Listen ');
  title.id = 'single-listen-title';
  title.append(el('span', 'muted', 'the impacts through three housing modes (1.2, 2.7, 4.5 kHz), 48 kHz'));
  const seconds = Object.assign(el('input'), { type: 'number', id: 'listen-seconds', value: '5', min: '0.1', max: '60', step: '0.5' });
  const mesh = Object.assign(el('input'), { type: 'checkbox', id: 'listen-mesh' });
  const meshHz = Object.assign(el('input'), { type: 'number', id: 'listen-mesh-hz', value: '675', min: '20', max: '20000', step: '1' });
  const button = (/** @type {string} */ id, /** @type {string} */ text, cls = 'secondary small') => Object.assign(el('button', cls, text), { type: 'button', id });
  const play = button('listen-play', 'Play', 'primary small');
  const stop = button('listen-stop', 'Stop');
  stop.disabled = true;
  const wav = button('listen-wav', 'WAV');
  const row = el('div', 'actions');
  row.append(labelled('Length', seconds, 's'), labelled('Mesh tone', mesh), labelled('at', meshHz, 'Hz'), play, stop, wav);
  const ab = el('fieldset', 'listen-ab');
  ab.append(el('legend', '', 'A/B of the pinned designs'));
  const radio = (/** @type {string} */ slot) => Object.assign(el('input'), { type: 'radio', name: 'listen-ab', id: `listen-ab-${slot}`, value: slot, checked: slot === 'a' });
  const abA = radio('a');
  const abB = radio('b');
  const equal = Object.assign(el('input'), { type: 'checkbox', id: 'listen-equal', checked: true });
  const playAb = button('listen-play-ab', 'Play A/B');
  ab.append(labelled('A', abA), labelled('B', abB), labelled('Equal loudness', equal), playAb);
  const status = el('p', 'status', 'Play renders the sound of the form’s scenario in a worker.');
  status.id = 'listen-status';
  status.setAttribute('role', 'status');
  section.append(title, row, ab, status);
  o.after.after(section);

  const pool = createPool({ warm: 0 });
  /** @type {AudioContext | null} */
  let audio = null;
  /** @type {{ sources: AudioBufferSourceNode[], gains: GainNode[] } | null} */
  let playing = null;
  /** @type {Map<string, { result: any, wav: Uint8Array }>} the last renders, by audio document */
  const cache = new Map();

  const settings = (/** @type {boolean} */ raw) => ({
    seconds: Number(seconds.value),
    meshHz: mesh.checked ? Number(meshHz.value) : null,
    raw,
  });
  const say = (/** @type {string} */ text, error = false) => {
    status.textContent = text;
    status.classList.toggle('error', error);
  };

  /** Renders audio documents (JSON texts) in the worker, the cached ones again only if missing. */
  async function render(/** @type {string[]} */ docs) {
    const missing = docs.filter((d) => !cache.has(d));
    if (missing.length) {
      section.dataset.state = 'rendering';
      say('Rendering…');
      /** @type {any[]} */
      const out = [];
      await pool.run(missing.map((json) => ({ type: 'single.audio', json })), {
        onReply(msg, job) {
          if (msg.type === 'audio') out[job] = msg;
        },
      });
      if (cache.size > 8) cache.clear();
      missing.forEach((d, k) => cache.set(d, out[k]));
    }
    return docs.map((d) => /** @type {{ result: any, wav: Uint8Array }} */ (cache.get(d)));
  }

  function context() {
    if (!audio) audio = new AudioContext({ sampleRate: SAMPLE_RATE });
    section.listen = { ...(section.listen || {}), context: audio };
    return audio;
  }

  function halt() {
    if (!playing) return;
    for (const s of playing.sources) s.stop();
    playing = null;
  }

  /** Starts `results` (each with its gain) together; with `loop`, until Stop. */
  async function start(/** @type {any[]} */ results, /** @type {number[]} */ gains, /** @type {boolean} */ loop) {
    halt();
    const ctx = context();
    await ctx.resume();
    const t0 = ctx.currentTime + 0.05;
    const nodes = results.map((r, k) => {
      const buffer = ctx.createBuffer(1, r.samples.length, SAMPLE_RATE);
      buffer.copyToChannel(r.samples, 0);
      const source = ctx.createBufferSource();
      source.buffer = buffer;
      source.loop = loop;
      const gain = ctx.createGain();
      gain.gain.value = gains[k];
      source.connect(gain).connect(ctx.destination);
      return { source, gain, buffer };
    });
    const mine = { sources: nodes.map((n) => n.source), gains: nodes.map((n) => n.gain) };
    playing = mine;
    let ended = 0;
    for (const n of nodes) {
      n.source.addEventListener('ended', () => {
        if (++ended < nodes.length) return;
        if (playing === mine) playing = null;
        if (playing) return; // a newer sound plays
        section.dataset.state = 'stopped';
        section.dataset.ended = String(Number(section.dataset.ended || 0) + 1);
        stop.disabled = true;
        delete section.dataset.ab;
      });
      n.source.start(t0);
    }
    section.listen = { context: ctx, buffers: nodes.map((n) => n.buffer) };
    section.dataset.state = 'playing';
    stop.disabled = false;
  }

  const failed = (/** @type {any} */ e) => {
    if (e instanceof Cancelled) return;
    section.dataset.state = 'idle';
    say(`No sound: ${e && e.message ? e.message : String(e)}`, true);
  };

  /** The audio document of the form's scenario, or null (said in the status line). */
  function currentDoc() {
    const json = o.current();
    if (!json) {
      say('Correct the form first: the scenario is not valid.', true);
      return null;
    }
    return audioDocument(json, settings(false));
  }

  play.addEventListener('click', async () => {
    const doc = currentDoc();
    if (!doc) return;
    try {
      const [{ result }] = await render([doc]);
      await start([result], [1], false);
      say(`Playing ${result.seconds.toFixed(2)} s: ${result.impacts} impacts, peak ${(20 * Math.log10(result.peak || 1)).toFixed(1)} dBFS.`);
    } catch (e) {
      failed(e);
    }
  });
  stop.addEventListener('click', () => halt());
  wav.addEventListener('click', async () => {
    const doc = currentDoc();
    if (!doc) return;
    try {
      const [{ wav: bytes, result }] = await render([doc]);
      downloadBlob('rattle.wav', new Blob([/** @type {BlobPart} */ (/** @type {unknown} */ (bytes))], { type: 'audio/wav' }));
      if (section.dataset.state === 'rendering') section.dataset.state = 'idle';
      say(`WAV: ${result.samples.length} samples, 16-bit PCM, 48 kHz.`);
    } catch (e) {
      failed(e);
    }
  });

  /** Gains of the A/B pair's current selection: the chosen slot's gain, 0 for the other. */
  function selectAb() {
    if (!playing || playing.gains.length !== 2 || !section.listen || !section.listen.ab) return;
    const g = section.listen.ab;
    const slot = abB.checked ? 'b' : 'a';
    const ctx = /** @type {AudioContext} */ (audio);
    playing.gains[0].gain.setTargetAtTime(slot === 'a' ? g.a : 0, ctx.currentTime, 0.005);
    playing.gains[1].gain.setTargetAtTime(slot === 'b' ? g.b : 0, ctx.currentTime, 0.005);
    section.dataset.ab = slot;
  }
  abA.addEventListener('change', selectAb);
  equal.addEventListener('change', () => {
    if (section.dataset.ab) playAb.click();
  });
  abB.addEventListener('change', selectAb);

  playAb.addEventListener('click', async () => {
    const p = compare.pinned('single');
    if (!p.a || !p.b) return;
    const docs = [p.a.doc, p.b.doc].map((d) => audioDocument(d, settings(true)));
    try {
      const [a, b] = await render(docs);
      const g = abGains(a.result, b.result, equal.checked);
      const slot = abB.checked ? 'b' : 'a';
      await start([a.result, b.result], [slot === 'a' ? g.a : 0, slot === 'b' ? g.b : 0], true);
      section.listen.ab = g;
      section.dataset.ab = slot;
      section.dataset.gainA = String(g.a);
      section.dataset.gainB = String(g.b);
      say(`A/B looping: ${p.a.label} and ${p.b.label}, ${equal.checked ? 'at equal loudness (RMS −20 dBFS)' : 'with one gain (the louder at −1 dBFS)'}; the toggle switches.`);
    } catch (e) {
      failed(e);
    }
  });

  const pinsChanged = () => {
    const p = compare.pinned('single');
    const both = Boolean(p.a && p.b);
    for (const x of [abA, abB, equal, playAb]) x.disabled = !both;
    ab.title = both ? '' : 'Pin two designs (Design A vs B) to compare their sound';
  };
  compare.onPinChange((panel) => {
    if (panel === 'single') pinsChanged();
  });
  pinsChanged();
  return { section, stop: halt };
}
