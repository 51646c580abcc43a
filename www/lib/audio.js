// @ts-check
// The Listen block's pure logic (no DOM, no Web Audio): the audio document of a scenario and the
// gains of the A/B comparison. The synthesis itself runs in the core (renderAudio, in a worker);
// docs/model.md section 3, "Auralisation"; the document: docs/formats.md, "Audio document".

/** The sample rate of every rendered sound, Hz. */
export const SAMPLE_RATE = 48000;
/** Peak target of a single design's sound and of the louder design with one gain, dBFS. */
export const PEAK_DB = -1;
/** RMS target of the equal-loudness comparison, dBFS. */
export const RMS_DB = -20;

/** A level in dB re full scale as an amplitude. */
export const amplitude = (/** @type {number} */ db) => 10 ** (db / 20);

/**
 * @typedef {object} ListenSettings
 * @property {number} seconds      length of the sound, s
 * @property {number | null} meshHz  the mesh tone's frequency (Hz), or null for none
 * @property {boolean} raw         no normalisation (the A/B comparison scales on the page)
 */

/**
 * The audio document (JSON text) of a scenario document (JSON text) with the core's default
 * housing modes: the scenario, `seconds`, the mesh tone at −40 dB re full scale when given, PCM16,
 * and the peak at −1 dBFS unless `raw`.
 * @param {string} scenarioJson @param {ListenSettings} s @returns {string}
 */
export function audioDocument(scenarioJson, s) {
  /** @type {Record<string, unknown>} */
  const doc = { scenario: JSON.parse(scenarioJson), seconds: s.seconds, format: 'pcm16' };
  if (s.meshHz !== null) doc.mesh = { frequency: s.meshHz, level_db: -40 };
  doc.normalise = s.raw ? { to: 'none' } : { to: 'peak', level_db: PEAK_DB };
  return JSON.stringify(doc);
}

/**
 * The gains of A and B from their raw levels (full scale): with `equal`, each to the same RMS
 * (−20 dBFS; both lowered together if a peak would pass −1 dBFS), so the ear compares the
 * rattle's character; else one gain for both that puts the louder peak at −1 dBFS, so the level
 * difference stays. A silent design gets the other's gain (or 1).
 * @param {{ raw_rms: number, raw_peak: number }} a @param {{ raw_rms: number, raw_peak: number }} b
 * @param {boolean} equal @returns {{ a: number, b: number }}
 */
export function abGains(a, b, equal) {
  const top = amplitude(PEAK_DB);
  if (!equal) {
    const peak = Math.max(a.raw_peak, b.raw_peak);
    const g = peak > 0 ? top / peak : 1;
    return { a: g, b: g };
  }
  const to = (/** @type {{ raw_rms: number }} */ x) => (x.raw_rms > 0 ? amplitude(RMS_DB) / x.raw_rms : 0);
  let ga = to(a);
  let gb = to(b);
  if (ga === 0) ga = gb || 1;
  if (gb === 0) gb = ga;
  const over = Math.max(ga * a.raw_peak, gb * b.raw_peak) / top;
  if (over > 1) {
    ga /= over;
    gb /= over;
  }
  return { a: ga, b: gb };
}
