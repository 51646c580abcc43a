// @ts-check
// CSV export: one header line with units, one line per row, a final newline.

/** One cell: null and undefined are empty, everything else its String(). */
export const csvCell = (/** @type {unknown} */ v) => (v === null || v === undefined ? '' : String(v));

/**
 * The CSV text of a header and rows of cells.
 * @param {string[]} header
 * @param {Iterable<unknown[]>} rows
 */
export function csvText(header, rows) {
  const lines = [header.join(',')];
  for (const row of rows) lines.push(row.map(csvCell).join(','));
  return `${lines.join('\n')}\n`;
}
