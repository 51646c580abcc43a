// Unit tests of www/lib/csv.js and the single-pair panel's CSV exports (pure functions).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { csvText, csvCell } from '../../www/lib/csv.js';

test('a header line, one line per row, a final newline; null and undefined cells empty', () => {
  assert.equal(csvText(['a (mm)', 'b'], [[1, null], [undefined, 'x'], [0, -0.5]]), 'a (mm),b\n1,\n,x\n0,-0.5\n');
  assert.equal(csvText(['only'], []), 'only\n');
  assert.equal(csvCell(0), '0');
  assert.equal(csvCell(null), '');
});
