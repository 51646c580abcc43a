// @ts-check
// The Listen block's worker job (declared with the single-pair panel's jobs in www/panels.js and
// spread into www/panels/single-jobs.js): the sound of an audio document and its WAV file, from
// the core, off the main thread. Both buffers are transferred, not copied.

/** @type {Record<string, import('../worker.js').JobHandler>} */
export const handlers = {
  'single.audio'(wasm, msg, post) {
    const started = performance.now();
    const result = wasm.renderAudio(msg.json);
    const wav = wasm.audioWav(msg.json);
    post({ type: 'audio', result, wav, elapsedMs: performance.now() - started }, [result.samples.buffer, wav.buffer]);
  },
};
