// @ts-check
// The embed mode's control names (pure data, no DOM): what `controls=backlash,H` in an embed URL
// and `mount(element, { controls: ['backlash', 'H'] })` may name, per panel. Each name is a field
// of that panel's form (its element id); the embedded page shows a compact strip with those
// fields and Run above the chart (www/embed-page.js). A name that is not listed here may be the
// element id of any field in the panel's form (`gb-s2-mass`); the page names one it cannot find.
// Imported by www/embed.js (to check an author's names) and by the page.

/** @typedef {{ id: string, label: string }} ControlTarget */

/** The embed's control modes besides a list of names. */
export const CONTROL_MODES = Object.freeze(['none', 'form']);

/** The most fields a compact strip holds (more is the whole form: `controls=form`). */
export const MAX_CONTROLS = 4;

/** Named fields per panel: name → [element id, label with unit]. @type {Record<string, Record<string, [string, string]>>} */
const NAMED = {
  single: {
    backlash: ['backlash', 'Backlash (mm)'],
    mass: ['mass', 'Idler mass (kg)'],
    drag: ['drag_force', 'Drag force (N)'],
    restitution: ['restitution', 'Restitution (–)'],
    radius: ['driver_radius', 'Driver radius (mm)'],
    period: ['period', 'Base period (ms)'],
    transient: ['transient_periods', 'Transient periods'],
    record: ['record_periods', 'Recorded periods'],
    periods: ['chart_periods', 'Periods drawn'],
  },
  gearbox: {
    period: ['gb-period', 'Base period (ms)'],
    k: ['gb-k', 'Correction factor k (1/(N·s))'],
    l_basic: ['gb-l_basic', 'Basic level L_basic (dB)'],
  },
  bifurcation: {
    from: ['bif-from', 'From'],
    to: ['bif-to', 'To'],
    steps: ['bif-steps', 'Values'],
    transient: ['bif-transient', 'Transient periods'],
    record: ['bif-record', 'Recorded periods'],
  },
  map: {
    'x-from': ['map-x-from', 'Horizontal from'],
    'x-to': ['map-x-to', 'Horizontal to'],
    'x-steps': ['map-x-steps', 'Horizontal values'],
    'y-from': ['map-y-from', 'Vertical from'],
    'y-to': ['map-y-to', 'Vertical to'],
    'y-steps': ['map-y-steps', 'Vertical values'],
    transient: ['map-transient', 'Transient periods'],
    record: ['map-record', 'Recorded periods'],
  },
  optimisation: {
    budget: ['opt-budget', 'True evaluations per algorithm'],
    seed: ['opt-seed', 'Seed'],
    seeds: ['opt-seeds', 'Seeds'],
    transient: ['opt-transient', 'Transient periods per idler run'],
    record: ['opt-record', 'Recorded periods per idler run'],
  },
  runup: {
    from: ['runup-from', 'Engine speed from (rpm)'],
    to: ['runup-to', 'Engine speed to (rpm)'],
    steps: ['runup-steps', 'Engine speeds'],
    cylinders: ['runup-cylinders', 'Cylinders'],
    strokes: ['runup-strokes', 'Strokes'],
  },
};

/** Gearbox stage columns a name `<column><stage>` (`backlash3`) may take, and their labels. */
const STAGE_COLUMNS = { mass: 'idler mass (kg)', backlash: 'backlash (mm)', restitution: 'restitution (–)', drag: 'drag (N)' };
const ORDINAL = ['1st', '2nd', '3rd'];

/**
 * The field a control name stands for in `panel`'s form, or null when the name is not one of the
 * panel's names (it may still be an element id: the page looks it up). Names: those listed
 * above; `H` or `H<k>` for the amplitude of harmonic k (single pair, gearbox; `H` = `H1`); and on
 * the gearbox `<column><stage>` for a stage's `mass`, `backlash`, `restitution` or `drag`
 * (`backlash3`: stage 3).
 * @param {string} panel
 * @param {string} name
 * @returns {ControlTarget | null}
 */
export function controlTarget(panel, name) {
  const named = NAMED[panel];
  if (!named) return null;
  if (Object.hasOwn(named, name)) {
    const [id, label] = named[name];
    return { id, label };
  }
  const h = /^H([1-9]\d?)?$/.exec(name);
  if (h && (panel === 'single' || panel === 'gearbox')) {
    const k = Number(h[1] || 1);
    return { id: `${panel === 'gearbox' ? 'gb-h-' : 'h-'}amplitude-${k - 1}`, label: `H${k} amplitude (rad/s)` };
  }
  const s = /^(mass|backlash|restitution|drag)([1-9]\d?)$/.exec(name);
  if (s && panel === 'gearbox') {
    const stage = Number(s[2]);
    const key = s[1] === 'drag' ? 'drag_force' : s[1];
    return { id: `gb-s${stage - 1}-${key}`, label: `Stage ${ORDINAL[stage - 1] || `${stage}th`} ${STAGE_COLUMNS[/** @type {keyof STAGE_COLUMNS} */ (s[1])]}` };
  }
  return null;
}

/** The names `panel` lists (for messages), `H<k>` and `<column><stage>` patterns included. */
export function controlNames(/** @type {string} */ panel) {
  const named = Object.keys(NAMED[panel] || {});
  if (panel === 'single') named.push('H (H1, H2, …)');
  if (panel === 'gearbox') named.push('H (H1, H2, …)', 'mass1, backlash1, restitution1, drag1 (any stage)');
  return named;
}

/**
 * Reads a `controls` setting (`controls=` in the URL, or mount()'s option): `none` (or absent:
 * the chart only), `form` (the panel's whole form) or a list of at most MAX_CONTROLS names
 * (comma-separated text or an array). Throws an Error in words for anything else.
 * @param {string | string[] | null | undefined} value
 * @returns {{ mode: 'none' | 'form' | 'strip', names: string[] }}
 */
export function parseControls(value) {
  if (value === null || value === undefined || value === '' || value === 'none') return { mode: 'none', names: [] };
  if (value === 'form') return { mode: 'form', names: [] };
  const names = (Array.isArray(value) ? value : typeof value === 'string' ? value.split(',') : null);
  if (!names) throw new Error(`controls must be "none", "form" or a list of field names (got ${JSON.stringify(value)})`);
  const clean = names.map((n) => (typeof n === 'string' ? n.trim() : n));
  for (const n of clean) {
    if (typeof n !== 'string' || !/^[A-Za-z][\w-]*$/.test(n)) throw new Error(`controls: ${JSON.stringify(n)} is not a field name (letters, digits, _ and -)`);
  }
  if (clean.length > MAX_CONTROLS) throw new Error(`controls: at most ${MAX_CONTROLS} fields in the compact strip (got ${clean.length}); use "form" for the whole form`);
  return { mode: 'strip', names: clean };
}
