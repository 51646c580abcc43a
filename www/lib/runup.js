// @ts-check
// The Run-up panel's pure logic (no DOM, no wasm): splitting the rpm indices into chunks for the
// worker pool, the points of a `runupPoints` chunk, and the CSV rows of a run-up's points.

/**
 * The rpm indices 0 .. n split into consecutive [from, to) ranges, about three per worker, each
 * index in exactly one.
 * @param {number} n @param {number} workers @returns {[number, number][]}
 */
export function splitRpm(n, workers) {
  const size = Math.max(1, Math.ceil(n / (Math.max(1, workers) * 3)));
  /** @type {[number, number][]} */
  const out = [];
  for (let from = 0; from < n; from += size) out.push([from, Math.min(n, from + size)]);
  return out;
}

/** The points of a chunk (a list of `{ index, point }` or `{ points }`), as plain run-up points. */
export function chunkPoints(/** @type {any} */ chunk) {
  const list = Array.isArray(chunk) ? chunk : chunk && Array.isArray(chunk.points) ? chunk.points : [];
  return list.map((/** @type {any} */ p) => (p && p.point ? p.point : p)).filter(Boolean);
}

/** One CSV row per rpm × speed × idler (units in the header). */
export function runupRows(/** @type {any[]} */ points) {
  const head = ['engine speed (rpm)', 'working speed', 'total l_psum (dB)', 'idler stage', 'idler name', 'impact rate (1/s)',
    'RMS impact intensity (N·s)', 'largest |I| (N·s)', 'dissipated impact power (mW)', 'level l_p (dB)', 'worst case (0/1)'];
  const rows = [];
  for (const p of [...points].sort((a, b) => a.rpm - b.rpm)) {
    for (const s of p.speeds) {
      for (const i of s.idlers) {
        const m = i.metrics || {};
        const worst = p.worst && p.worst.speed === s.speed && p.worst.stage === i.stage ? 1 : 0;
        rows.push([p.rpm, s.speed, s.total_db ?? '', i.stage, i.name ?? '', m.impact_rate_hz, m.rms_intensity_ns, m.max_abs_intensity_ns,
          m.dissipated_power_w === undefined ? '' : m.dissipated_power_w * 1e3, i.level_db ?? '', worst]);
      }
    }
  }
  return { head, rows };
}

