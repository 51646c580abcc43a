// @ts-check
// The harmonics table of an excitation (order, amplitude H in rad/s, phase in rad; one row per
// harmonic, at least one), shared by the single-pair and gearbox forms.
import { field } from './units.js';

const COLUMNS = [
  { key: 'order', step: '1' },
  { key: 'amplitude', step: 'any' },
  { key: 'phase', step: 'any' },
];

/** The words and unit of column `key` of harmonic k (0-based): "Harmonic 2 amplitude", "rad/s". */
export function harmonicField(/** @type {number} */ k, /** @type {string} */ key) {
  const f = /** @type {import('./units.js').Field} */ (field(`excitation.harmonics[${k}].${key}`));
  return { label: f.label, unit: f.unit };
}

/** The accessible name of a harmonic's input: "Harmonic 1 amplitude (rad/s)". */
export function harmonicAriaLabel(/** @type {number} */ k, /** @type {string} */ key) {
  const { label, unit } = harmonicField(k, key);
  return `${label}${unit ? ` (${unit})` : ''}`;
}

/**
 * A harmonics table in `body` (a <tbody>). Inputs get ids `<idPrefix><key>-<k>`.
 * @param {object} o
 * @param {HTMLTableSectionElement} o.body
 * @param {string} o.idPrefix                     e.g. "h-" or "gb-h-"
 * @param {() => void} o.onChange                 after a row is removed
 * @param {(input: HTMLInputElement, value: number) => void} o.setValue  shows a value (SI = display here)
 */
export function harmonicsTable({ body, idPrefix, onChange, setValue }) {
  function renumber() {
    const rows = [...body.rows];
    rows.forEach((tr, k) => {
      tr.querySelectorAll('input').forEach((input) => {
        const key = /** @type {string} */ (input.dataset.key);
        input.id = `${idPrefix}${key}-${k}`;
        input.setAttribute('aria-label', harmonicAriaLabel(k, key));
      });
      /** @type {HTMLButtonElement} */ (tr.querySelector('.remove')).disabled = rows.length === 1;
    });
  }

  /** Appends a row: harmonic `h` ({ order, amplitude, phase }), or a new one (order k + 1, zeros). */
  function add(/** @type {{ order: number, amplitude: number, phase?: number } | null} */ h) {
    const k = body.rows.length;
    const tr = document.createElement('tr');
    for (const col of COLUMNS) {
      const td = document.createElement('td');
      const input = document.createElement('input');
      input.type = 'number';
      input.step = col.step;
      input.inputMode = 'decimal';
      input.dataset.key = col.key;
      input.setAttribute('aria-label', harmonicAriaLabel(k, col.key));
      if (h) setValue(input, /** @type {any} */ (h)[col.key] ?? 0);
      else input.value = col.key === 'order' ? String(k + 1) : '0';
      td.appendChild(input);
      tr.appendChild(td);
    }
    const td = document.createElement('td');
    const remove = document.createElement('button');
    remove.type = 'button';
    remove.className = 'remove';
    remove.textContent = '×';
    remove.title = 'Remove this harmonic';
    remove.setAttribute('aria-label', 'Remove this harmonic');
    remove.addEventListener('click', () => {
      tr.remove();
      renumber();
      onChange();
    });
    td.appendChild(remove);
    tr.appendChild(td);
    body.appendChild(tr);
    renumber();
  }

  /** Replaces the rows with `list` (at least one row stays). */
  function fill(/** @type {any[]} */ list) {
    body.replaceChildren();
    for (const h of list) add(h);
    if (body.rows.length === 0) add(null);
  }

  /**
   * The harmonics the rows say, each value read by `read(input, label)` (label: "Harmonic 1 order").
   * @param {(input: HTMLInputElement, label: string) => number} read
   */
  function values(read) {
    return [...body.rows].map((tr, k) => {
      /** @type {Record<string, number>} */
      const h = {};
      tr.querySelectorAll('input').forEach((input) => {
        const key = /** @type {string} */ (input.dataset.key);
        h[key] = read(input, harmonicField(k, key).label);
      });
      return h;
    });
  }

  /** The input of column `key` of harmonic k, or null. */
  const input = (/** @type {number} */ k, /** @type {string} */ key) => /** @type {HTMLInputElement | null} */ (document.getElementById(`${idPrefix}${key}-${k}`));

  return { add, fill, values, input };
}
