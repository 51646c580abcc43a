// @ts-check
// The pure logic of the Bifurcation tab's periodic orbits (www/panels/orbits.js): the
// continuation and basins documents a sweep's form gives, the merge of the continuations from a
// start value both ways, how a basins grid is split into row chunks for the worker pool, and the
// CSV exports. No DOM, no wasm: the page-unit tests import it (tests/page-unit/orbits.test.mjs).

/** Bifurcation kinds in words, as the list and the CSV show them. */
export const KIND_WORDS = {
  period_doubling: 'period doubling (μ = −1)',
  fold: 'fold (μ = +1)',
  neimark_sacker: 'Neimark–Sacker (|μ| = 1, complex pair)',
  grazing: 'grazing',
  sticking: 'onset of sticking',
};

/**
 * The continuation documents of a sweep document (SI) from `start` (SI, within the sweep's
 * range): one towards the sweep's `to` and, when `start` is not at `from`, one towards its
 * `from`; each with the sweep's scenario, parameter, `run` settings (the starting guess's
 * simulation) and the period n. A start at `from` (or at `to`) gives one document over the
 * whole range.
 * `initial` (SI, optional) is the shooting's starting guess at `start`.
 * @param {any} sweep   a sweep document with its scenario inline
 * @param {number} period
 * @param {number} start
 * @param {{ z: number, z_dot: number } | null} [initial]
 */
export function continuationDocuments(sweep, period, start, initial = null) {
  const one = (/** @type {number} */ from, /** @type {number} */ to) => {
    /** @type {any} */
    const doc = { scenario: sweep.scenario, parameter: sweep.parameter, from, to, period };
    if (initial) doc.initial = initial;
    if (sweep.run) doc.run = sweep.run;
    return doc;
  };
  if (start === sweep.from || start === sweep.to) return [one(start, start === sweep.from ? sweep.to : sweep.from)];
  return [one(start, sweep.to), one(start, sweep.from)];
}

/**
 * One continuation result of several runs (same parameter): the branches in order, each
 * bifurcation's `branch` index moved to the merged list, the terminations joined.
 * @param {any[]} results
 */
export function mergeContinuations(results) {
  /** @type {any} */
  const out = { parameter: results[0].parameter, unit: results[0].unit, branches: [], bifurcations: [], termination: '', evaluations: 0, warnings: [] };
  for (const r of results) {
    const offset = out.branches.length;
    out.branches.push(...r.branches);
    out.bifurcations.push(...r.bifurcations.map((/** @type {any} */ b) => ({ ...b, branch: b.branch + offset })));
    out.evaluations += r.evaluations;
    out.warnings.push(...r.warnings);
  }
  out.bifurcations.sort((/** @type {any} */ a, /** @type {any} */ b) => a.value - b.value);
  out.termination = results.map((r) => r.termination).join('; ');
  return out;
}

/**
 * A copy of `scenario` with the field at `path` (`pair.backlash`,
 * `excitation.harmonics[0].amplitude`) set to `value`.
 * @param {any} scenario @param {string} path @param {number} value
 */
export function withValue(scenario, path, value) {
  const copy = structuredClone(scenario);
  const keys = path.replace(/\[(\d+)\]/g, '.$1').split('.');
  let o = copy;
  for (const k of keys.slice(0, -1)) o = o[k];
  o[keys[keys.length - 1]] = value;
  return copy;
}

/**
 * Row chunks `[fromRow, toRow)` covering rows 0 … rows − 1, about 4 per worker (at least one row
 * each), in order.
 * @param {number} rows @param {number} workers
 * @returns {[number, number][]}
 */
export function rowChunks(rows, workers) {
  const size = Math.max(1, Math.ceil(rows / Math.max(1, workers * 4)));
  /** @type {[number, number][]} */
  const out = [];
  for (let r = 0; r < rows; r += size) out.push([r, Math.min(rows, r + size)]);
  return out;
}

/**
 * One CSV row per branch point: the header (display units of the parameter) and the rows.
 * @param {any} result   a continuation result
 * @param {{ label: string, unit: string, scale: number }} display
 */
export function continuationCsv(result, display) {
  const head = [
    'branch', 'period n', 'point', `${display.label} (${display.unit})`, 'z (mm)', 'z_dot (mm/s)', 'impacts per period',
    'stable', 'sticks', 'mu1 re', 'mu1 im', 'mu2 re', 'mu2 im', '|mu1|', 'impact intensities I (N·s)', 'displacements at impact X (mm)',
  ];
  const rows = [];
  for (const [b, br] of result.branches.entries()) {
    for (const [i, p] of br.points.entries()) {
      const [m1, m2] = p.multipliers;
      rows.push([
        b, br.period, i, p.value * display.scale, p.z * 1e3, p.z_dot * 1e3, p.impacts_per_period, p.stable, p.sticks,
        m1[0], m1[1], m2[0], m2[1], Math.hypot(m1[0], m1[1]),
        p.intensities.join(' '), p.x.map((/** @type {number} */ x) => x * 1e3).join(' '),
      ]);
    }
  }
  return { head, rows };
}

/**
 * One CSV row per basins cell: z₀ (mm), ż₀ (mm/s), the attractor's index and its description.
 * @param {{ z: number[], z_dot: number[], cells: ArrayLike<number | null>, attractors: any[] }} data
 */
export function basinsCsv(data) {
  const head = ['z0 (mm)', 'z0_dot (mm/s)', 'attractor', 'period n', 'impacts per period', 'sticks'];
  const byIndex = new Map(data.attractors.map((a) => [a.index, a]));
  const rows = [];
  const nz = data.z.length;
  for (let k = 0; k < data.cells.length; k++) {
    const c = data.cells[k];
    const a = c === null ? null : byIndex.get(c);
    rows.push([data.z[k % nz] * 1e3, data.z_dot[Math.floor(k / nz)] * 1e3, c, a ? a.period : '', a ? a.impacts_per_period : '', a ? a.sticks : '']);
  }
  return { head, rows };
}
