// @ts-check
// The pure logic of the Bifurcation tab's periodic orbits (www/panels/orbits.js): the
// continuation and basins documents a sweep's form gives, how a basins grid is split into row
// chunks for the worker pool, the chart data of partial results, and the CSV exports. No DOM, no
// wasm: the page-unit tests import it (tests/page-unit/orbits.test.mjs).

/** Bifurcation kinds in words, as the list and the CSV show them. */
export const KIND_WORDS = {
  period_doubling: 'period doubling (μ = −1)',
  fold: 'fold (μ = +1)',
  neimark_sacker: 'Neimark–Sacker (|μ| = 1, complex pair)',
  grazing: 'grazing',
  sticking: 'onset of sticking',
};

/**
 * The continuation document of a sweep document (SI): the sweep's scenario, parameter and range
 * (the branch starts at the scenario with the parameter at `from`), its `run` settings (the
 * starting guess's simulation), and the period n.
 * @param {any} sweep   a sweep document with its scenario inline
 * @param {number} period
 */
export function continuationDocument(sweep, period) {
  /** @type {any} */
  const doc = { scenario: sweep.scenario, parameter: sweep.parameter, from: sweep.from, to: sweep.to, period };
  if (sweep.run) doc.run = sweep.run;
  return doc;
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
 * The basins chart's data from the chunks computed so far: `z` and `z_dot` (SI) of the whole
 * grid, the cells of every chunk in place (attractor indices of `merged`, null where no chunk
 * has come), and the attractors. `merged` is what mergeBasins made of the chunks so far (its
 * cells in the order of `chunks` sorted by first row).
 * @param {{ z: number[], z_dot: number[] }} grid
 * @param {{ from_row: number, to_row: number }[]} chunks
 * @param {{ cells: ArrayLike<number>, attractors: any[] }} merged
 */
export function partialBasins(grid, chunks, merged) {
  const nz = grid.z.length;
  /** @type {(number | null)[]} */
  const cells = new Array(nz * grid.z_dot.length).fill(null);
  let k = 0;
  for (const c of [...chunks].sort((a, b) => a.from_row - b.from_row)) {
    for (let i = c.from_row * nz; i < c.to_row * nz; i++) cells[i] = merged.cells[k++];
  }
  return { z: grid.z, z_dot: grid.z_dot, cells, attractors: merged.attractors };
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
