/**
 * TypeScript declarations of the rattlelab JS API (`src/wasm/`), hand-written to replace the
 * `any` that wasm-bindgen emits for every object result. `scripts/build-web.sh` copies this file
 * into `pkg/node/` as `rattlelab.d.ts`.
 *
 * Field names are exactly those the wasm exports produce (snake_case where they come from the
 * core's serde structs, camelCase where `src/wasm/` builds the object itself). Every input
 * document is JSON **text** in SI units (`JSON.stringify` one of the `...Document` interfaces);
 * every export that fails throws a JS `Error` whose `message` begins with the path of the
 * offending field (`pair.backlash must be greater than 0 m (got -1)`) and whose `detail` is an
 * `ErrorDetail`: the same error as data (path, value, SI unit, bounds), so that a caller can
 * restate it in its own units without parsing the message. `Option` values of the core are
 * `null`, never `undefined`; a field marked `?` may be absent.
 *
 * Keep in step with `src/wasm/*.rs`: `tests/node-package/exports.test.mjs` fails when a function
 * is exported but not declared here, or declared but not exported.
 */

// ============================================================================ shared

/**
 * Progress callback of the long-running exports: `done` out of `total` (periods, idler
 * simulations or true evaluations, as each export says). Returning `false`, or throwing, cancels
 * the run: the export then throws `the run was cancelled at t = … s` (or `the progress callback
 * threw: …`). Any other return value (`undefined`, `true`) goes on.
 */
export type ProgressCallback = (done: number, total: number) => boolean | void;

/** A flank of the driving tooth: 0 at z = 0 (the driving flank), 1 at z = backlash. */
export type Flank = 0 | 1;

/** A canvas to draw on: the page's `HTMLCanvasElement` (declared structurally, so these
 * declarations compile without TypeScript's `dom` library). */
export interface CanvasElement {
  /** Pixel width of the bitmap the chart fills, px. */
  width: number;
  /** Pixel height of the bitmap the chart fills, px. */
  height: number;
  getContext(contextId: "2d"): unknown;
}

// ============================================================================ scenario documents

/** One harmonic of the driver's angular-velocity fluctuation, as written. */
export interface HarmonicDocument {
  /** Integer order n ≥ 1: ω = n · 2π / period, rad/s. */
  order: number;
  /** Angular-velocity amplitude H, rad/s. */
  amplitude: number;
  /** Phase φ, rad (default 0). */
  phase?: number;
}

/** The driver's excitation, as written: `period` and `harmonics`, or `engine` (the harmonics it
 * gives win; a `period` or `harmonics` beside it must agree with them to 1e-9 relative). */
export interface ExcitationDocument {
  /** Base period T, s (required without `engine`). */
  period?: number;
  /** The harmonics (required without `engine`). */
  harmonics?: HarmonicDocument[];
  /** The engine-order form of the excitation. */
  engine?: EngineDocument;
}

/** `run.initial`: the relative state at t = 0. */
export interface InitialState {
  /** Gap z = x − y in [0, backlash], m. */
  z: number;
  /** Gap rate ż, m/s. */
  z_dot: number;
}

/** Run settings, as written (all optional). */
export interface RunDocument {
  /** Periods simulated and discarded before recording (default 200). */
  transient_periods?: number;
  /** Periods recorded (default 100, at least 1). */
  record_periods?: number;
  /** Chatter speed v_c, m/s (default 1e-3 · driver_radius · Σ amplitude). */
  chatter_speed?: number;
  /** Relative state at t = 0 (default: resting on flank 0). */
  initial?: InitialState;
  /** Event budget over the whole run: impacts, stick starts and releases (default 2 000 000). */
  max_events?: number;
}

/**
 * The idler-gear pair, as written. Give `mass` or `inertia` with `idler_radius`, and
 * `drag_force` or `drag_torque` with `idler_radius`; both forms of one quantity is an error.
 */
export interface PairDocument {
  /** Pitch radius of the driving gear R_d, m. */
  driver_radius: number;
  /** Equivalent mass of the idler on its pitch line, kg. */
  mass?: number;
  /** Moment of inertia of the idler I_g, kg·m² (with `idler_radius`). */
  inertia?: number;
  /** Pitch radius of the idler R_i, m (needed by `inertia` and `drag_torque`). */
  idler_radius?: number;
  /** Backlash j, m. */
  backlash: number;
  /** Coefficient of restitution r in [0, 1]. */
  restitution: number;
  /** Drag force F on the idler tooth, N. */
  drag_force?: number;
  /** Drag torque C on the idler, N·m (with `idler_radius`). */
  drag_torque?: number;
}

/** A scenario document (docs/formats.md): one idler-gear pair, its excitation, the run settings. */
export interface ScenarioDocument {
  pair: PairDocument;
  excitation: ExcitationDocument;
  run?: RunDocument;
}

/** The normalised scenario `validateScenario` returns: mass and drag force, every run setting
 * spelled out except a defaulted chatter speed, SI units. */
export interface NormalisedScenario {
  pair: {
    /** Pitch radius of the driving gear R_d, m. */
    driver_radius: number;
    /** Equivalent mass, kg (also when the document gave an inertia). */
    mass: number;
    /** Backlash j, m. */
    backlash: number;
    /** Coefficient of restitution r, –. */
    restitution: number;
    /** Drag force F, N (also when the document gave a torque). */
    drag_force: number;
  };
  excitation: {
    /** Base period T, s. */
    period: number;
    harmonics: Array<{
      /** Integer order n ≥ 1. */
      order: number;
      /** Angular-velocity amplitude H, rad/s. */
      amplitude: number;
      /** Phase φ, rad. */
      phase: number;
    }>;
    /** The engine form the document gave (`strokes` spelled out), kept beside the harmonics it
     * gives; absent otherwise. */
    engine?: EngineDocument;
  };
  run: {
    transient_periods: number;
    record_periods: number;
    /** Chatter speed v_c, m/s; absent when the document left it to its default
     * (1e-3 · R_d · Σ H_k, recomputed wherever a sweep, map or gearbox derives a new pair). */
    chatter_speed?: number;
    /** Absent when the idler starts resting on flank 0. */
    initial?: InitialState;
    max_events: number;
  };
}

// ============================================================================ simulation results

/** One impact of the idler on a flank. */
export interface Impact {
  /** Time from the start of the run (transient included), s. */
  t: number;
  /** Flank hit. */
  flank: Flank;
  /** Impact intensity I = m(ẋ⁺ − ẋ⁻), N·s: positive on flank 0, negative on flank 1. */
  intensity: number;
  /** Idler displacement x at the impact, m. */
  x: number;
  /** Approach speed ẋ⁻ − ẏ, m/s: negative on flank 0, positive on flank 1. */
  relative_speed: number;
}

/** One sticking interval. */
export interface Stick {
  /** Flank the idler rests on. */
  flank: Flank;
  /** Start, s: the chatter's accumulation time, the plastic impact, or the start of the run. */
  start: number;
  /** Release, s; `null` when still stuck at the end of the run. */
  release: number | null;
  /** Summed impulse of the unresolved chatter tail, N·s, signed like intensities. */
  tail_impulse: number;
}

/** The motion summary of docs/formats.md, over the recorded window. */
export interface Summary {
  /** Reported impacts in the recorded window divided by the recorded periods. */
  impacts_per_period: number;
  /** Largest |I| over the recorded impacts, N·s (0 without impacts). */
  max_abs_intensity: number;
  /** Period n of the stroboscopic sequence (t = kT) when periodic, else `null`. */
  period: number | null;
}

/** What kind of motion a run settled into. */
export type MotionClass = "no_impact" | "periodic_sticking" | "periodic" | "chaotic" | "aperiodic";

/** The motion type of one run (`motionType`, and inside every sweep point and map cell). */
export interface MotionType {
  class: MotionClass;
  /** Reported impacts per period, both flanks. */
  impacts_per_period: number;
  /** Reported impacts per period on flank 0 and on flank 1. */
  impacts_per_period_by_flank: [number, number];
  /** Period n, `null` when not periodic. */
  period: number | null;
  /** Whether the idler sticks in the recorded window (the orbit is then superstable). */
  sticks: boolean;
  /** Largest Lyapunov exponent of the stroboscopic map, nepers per period; `null` when
   * superstable (−∞). */
  lyapunov_per_period: number | null;
  /** The same in nepers per second, 1/s; `null` when superstable. */
  lyapunov_per_second: number | null;
  /** Recorded periods left out of the Lyapunov average (an exact graze there); absent when 0. */
  lyapunov_graze_periods?: number;
  /** Largest impact-intensity magnitude |I|, N·s. */
  max_abs_intensity: number;
}

/** The rattle metrics of one run over its recorded window (docs/model.md, "Rattle metrics"). */
export interface Metrics {
  /** Reported impacts per second of recorded time, Hz. */
  impact_rate_hz: number;
  /** RMS of the reported impacts' intensities, N·s (0 without impacts). */
  rms_intensity_ns: number;
  /** Largest |I| of the reported impacts, N·s. */
  max_abs_intensity_ns: number;
  /** Dissipated impact power (1/Δt) Σ ½ m (1 − r²) u², W, the chatter tails (½ m v² each) included. */
  dissipated_power_w: number;
  /** The chatter tails' part of `dissipated_power_w`, W. */
  tail_power_w: number;
  /** Sound pressure level of paper (11), dB: only where noise constants are given (gearbox idlers). */
  spl_db?: number;
}

/** `simulate`'s result: docs/formats.md's `{ impacts, sticks, summary }` plus the motion type
 * and the rattle metrics. */
export interface SimulationReport {
  /** Every impact in the recorded window, in time order. */
  impacts: Impact[];
  /** Every sticking interval that overlaps the recorded window. */
  sticks: Stick[];
  summary: Summary;
  /** The motion type (an extension of the summary in docs/formats.md). */
  motion: MotionType;
  /** Impact rate, RMS and largest intensity, dissipated power. */
  metrics: Metrics;
}

/** `simulateSeries`' result: dense samples of the first recorded periods as `Float64Array`s
 * (they survive `postMessage`), and counts over the whole recorded window. */
export interface TimeSeries {
  /** Sample times, s (impact times inserted among the uniform samples). */
  t: Float64Array;
  /** Idler displacement x, m. */
  x: Float64Array;
  /** Driving flank position y, m. */
  y: Float64Array;
  /** The other flank, y + backlash, m. */
  yPlusBacklash: Float64Array;
  /** Times of the impacts inside the sampled window, s. */
  impactT: Float64Array;
  /** Idler displacement at those impacts, m. */
  impactX: Float64Array;
  /** Flank of those impacts, 0 or 1. */
  impactFlank: Float64Array;
  /** Intensity I of those impacts, N·s. */
  impactIntensity: Float64Array;
  /** The summary over the whole recorded window. */
  summary: Summary;
  /** Sticking intervals in the whole recorded window. */
  stickCount: number;
  /** Impacts in the whole recorded window. */
  impactCount: number;
  /** Backlash j, m. */
  backlash: number;
  /** Base period T, s. */
  period: number;
  /** Periods sampled (the request clamped to `run.record_periods`). */
  periodsShown: number;
  /** Start of the recorded window, s. */
  recordStart: number;
}

// ============================================================================ analysis results

/** The analysed signal of a spectrum. */
export type Signal = "displacement" | "velocity";

/** A spectrum's window function (amplitude-corrected: a sine on a bin keeps its height):
 * `rectangular` (none; the default), `hann` (1.42 dB scalloping loss, noise bandwidth 1.5 bins)
 * or `flat_top` (5-term, D'Antona–Ferrero: within 0.01 dB anywhere, 3.77 bins). */
export type SpectrumWindow = "rectangular" | "hann" | "flat_top";

/** One spectral line. */
export interface SpectrumPeak {
  /** Frequency, Hz. */
  frequency_hz: number;
  /** Amplitude in the signal's unit (m or m/s). */
  amplitude: number;
}

/** `spectrum`'s result: single-sided amplitude spectrum 2|X_k|/N, mean removed (a sine of
 * amplitude a shows a line of height a). */
export interface Spectrum {
  /** Frequencies f_k = k / (P T), Hz. */
  frequencyHz: Float64Array;
  /** Amplitudes A_k, m (displacement) or m/s (velocity). */
  amplitude: Float64Array;
  /** The largest local maxima, largest first. */
  peaks: SpectrumPeak[];
  /** Frequency resolution 1/(P T), Hz. */
  resolutionHz: number;
  /** Periods analysed P. */
  periods: number;
  /** Samples per period. */
  samplesPerPeriod: number;
  signal: Signal;
  /** Unit of `amplitude`. */
  unit: "m" | "m/s";
  /** The window function applied (`rectangular`: none); absent is read as rectangular. */
  window: SpectrumWindow;
  /** The normalisation in words (as written on the chart). */
  normalisation: string;
}

/** `maps`' result: phase map, Poincaré section and impact map of the recorded window, SI. */
export interface Maps {
  /** Gap z at uniform samples over the recorded window, m. */
  phaseZ: Float64Array;
  /** Gap rate ż at the same samples, m/s. */
  phaseZDot: Float64Array;
  /** Idler displacement x at the same samples, m. */
  phaseX: Float64Array;
  /** Idler velocity ẋ at the same samples, m/s. */
  phaseXDot: Float64Array;
  /** Gap z at t = kT, m. */
  poincareZ: Float64Array;
  /** Gap rate ż at t = kT, m/s. */
  poincareZDot: Float64Array;
  /** Idler displacement x at t = kT, m. */
  poincareX: Float64Array;
  /** Idler velocity ẋ at t = kT, m/s. */
  poincareXDot: Float64Array;
  /** Impact phase t mod T, s. */
  impactPhase: Float64Array;
  /** Approach speed ẋ⁻ − ẏ at each impact, m/s. */
  impactRelativeSpeed: Float64Array;
  /** Impact intensity I, N·s. */
  impactIntensity: Float64Array;
  /** Flank of each impact, 0 or 1. */
  impactFlank: Float64Array;
  /** Backlash j, m. */
  backlash: number;
  /** Base period T, s. */
  period: number;
}

/** `analyseScenario`'s result: everything the single-pair panel shows, from one run. */
export interface AnalysisResult {
  series: TimeSeries;
  motion: MotionType;
  /** As `simulate`'s `metrics`. */
  metrics: Metrics;
  maps: Maps;
  /** Both spectra over the largest multiple of the period n within the recorded periods, 8
   * peaks each, with the window `spectrumWindow`. */
  spectra: { displacement: Spectrum; velocity: Spectrum };
}

// ============================================================================ sweeps and regime maps

/** How each value of a sweep starts: from the scenario's initial state, or from the previous
 * value's final state. */
export type SweepStart = "cold" | "continuation";

/** Which way(s) a sweep runs. */
export type SweepDirection = "forward" | "backward" | "both";

/**
 * A parameter path a sweep or map can vary: `pair.backlash` (m), `pair.mass` (kg),
 * `pair.drag_force` (N), `pair.restitution` (–), `pair.driver_radius` (m), `excitation.period`
 * (s), `excitation.harmonics[k].amplitude` (rad/s), `excitation.harmonics[k].phase` (rad); the
 * documents also accept the short names (`backlash`, `harmonics[0].amplitude`, …).
 */
export type ParameterPath = string;

/** A sweep document (`rattlelab sweep`), SI. */
export interface SweepDocument {
  /** Free text: what the sweep reproduces and what not. */
  notes?: string;
  /** The base scenario, inline or a preset name (`table1`). */
  scenario: ScenarioDocument | string;
  parameter: ParameterPath;
  /** First value, in the parameter's SI unit. */
  from: number;
  /** Last value, in the parameter's SI unit. */
  to: number;
  /** Number of values (1 – 10 000; the ends are included when ≥ 2). */
  steps: number;
  /** Default `"cold"`. */
  start?: SweepStart;
  /** Default `"forward"`. */
  direction?: SweepDirection;
  /** Overrides of the base scenario's run settings. */
  run?: RunDocument;
}

/** How a parameter is shown: display value = SI value × `scale`. */
export interface AxisDisplay {
  /** Name in words with its symbol (`backlash j`). */
  label: string;
  /** Display unit (`mm`, `ms`, `–` when dimensionless). */
  unit: string;
  /** Factor SI → display. */
  scale: number;
}

/** One validated axis of a sweep or regime map. */
export interface SweepAxis {
  /** Scenario path of the parameter (`pair.backlash`). */
  parameter: ParameterPath;
  /** Its SI unit (`m`, `kg`, `N`, `s`, `rad/s`, `rad`; an empty string when dimensionless). */
  unit: string;
  display: AxisDisplay;
  /** The values, SI, forward order. */
  values: number[];
  /** First value, SI. */
  from: number;
  /** Last value, SI. */
  to: number;
}

/** `validateSweep`'s result. */
export interface SweepValidation extends SweepAxis {
  start: SweepStart;
  direction: SweepDirection;
  notes: string | null;
  /** The base scenario, normalised. */
  base: NormalisedScenario;
  /** The parameter's value in the base scenario, SI. */
  base_value: number;
}

/**
 * The motion types of a typed batch result (`sweepPoints`, `mapCells`), one column per field of
 * `MotionType`: entry k is value or cell k of the chunk. (The page's `www/lib/batch.js`,
 * `motionAt(columns, k)`, rebuilds entry k's `MotionType`.)
 */
export interface MotionColumns {
  /** Class names by code: entry k's class is `classes[class[k]]`. */
  classes: MotionClass[];
  class: Uint8Array;
  impacts_per_period: Float64Array;
  /** `impacts_per_period_by_flank[0]`. */
  impacts_per_period_flank0: Float64Array;
  /** `impacts_per_period_by_flank[1]`. */
  impacts_per_period_flank1: Float64Array;
  /** Period n, 0 when not periodic (`null`). */
  period: Uint32Array;
  /** 1 when the idler sticks. */
  sticks: Uint8Array;
  /** 1/period; NaN where `MotionType` has `null` (superstable, −∞). */
  lyapunov_per_period: Float64Array;
  /** 1/s; NaN where `null`. */
  lyapunov_per_second: Float64Array;
  /** Periods left out of the Lyapunov average (0 where `MotionType` omits the field). */
  lyapunov_graze_periods: Float64Array;
  /** N·s. */
  max_abs_intensity: Float64Array;
}

/**
 * `sweepPoints`' result: the points of value indices `start .. start + count` as columns. Point
 * k (0 ≤ k < count) is value `index[k]` = `value[k]`; its recorded impacts are
 * `impact_offsets[k] .. impact_offsets[k + 1]` of `intensity`, `x` and `flank`.
 */
export interface SweepPointColumns {
  /** The first index asked for. */
  start: number;
  /** Points in the chunk (after clipping to the sweep). */
  count: number;
  /** Index into the forward values. */
  index: Uint32Array;
  /** Parameter values, SI. */
  value: Float64Array;
  /** `count + 1` offsets into the impact columns. */
  impact_offsets: Uint32Array;
  /** Impact intensities I, N·s. */
  intensity: Float64Array;
  /** Idler displacements X at the impacts, m. */
  x: Float64Array;
  /** Flank of each impact, 0 or 1. */
  flank: Uint8Array;
  motion: MotionColumns;
}

/** `mapCells`' result: cells `start .. start + count` as columns (cell k is grid cell `index[k]`). */
export interface MapCellColumns {
  start: number;
  count: number;
  /** Row-major index, y outer. */
  index: Uint32Array;
  /** x parameter values, SI. */
  x: Float64Array;
  /** y parameter values, SI. */
  y: Float64Array;
  /** Γ = max(−ÿ)/(F/m), –. */
  threshold_ratio: Float64Array;
  motion: MotionColumns;
}

/** One value of a sweep (`sweepContinuation`; `sweepPoints` decoded). */
export interface SweepPoint {
  /** Index into the forward values. */
  index: number;
  /** The parameter value, SI. */
  value: number;
  /** Impact intensity I of every recorded impact, N·s. */
  intensity: number[];
  /** Idler displacement X at every recorded impact, m. */
  x: number[];
  /** Flank of every recorded impact. */
  flank: Flank[];
  motion: MotionType;
}

/** One direction of a continuation sweep. */
export interface SweepBranch {
  direction: "forward" | "backward";
  /** The points in the order they were computed. */
  points: SweepPoint[];
}

/** `sweepContinuation`'s result. */
export interface ContinuationResult {
  /** Scenario path of the swept parameter. */
  parameter: ParameterPath;
  /** Its SI unit. */
  unit: string;
  start: SweepStart;
  branches: SweepBranch[];
}

/** `sweepContinuation`'s callback: after every value, with the point just computed. */
export type SweepProgressCallback = (
  done: number,
  total: number,
  point: SweepPoint,
  direction: "forward" | "backward",
) => boolean | void;

/** One axis of a regime-map document. */
export interface MapAxisDocument {
  parameter: ParameterPath;
  /** First value, SI. */
  from: number;
  /** Last value, SI. */
  to: number;
  /** Number of values. */
  steps: number;
}

/** A regime-map document (`rattlelab map`), SI. */
export interface MapDocument {
  notes?: string;
  /** The base scenario, inline or a preset name. */
  scenario: ScenarioDocument | string;
  /** Horizontal axis. */
  x: MapAxisDocument;
  /** Vertical axis. */
  y: MapAxisDocument;
  run?: RunDocument;
}

/** `validateMap`'s result. Cell k is at `x.values[k % nx]`, `y.values[floor(k / nx)]`. */
export interface MapValidation {
  x: SweepAxis;
  y: SweepAxis;
  /** Number of cells, nx · ny. */
  cells: number;
  base: NormalisedScenario;
}

/** One cell of a regime map (`mapCells` decoded), cold start. */
export interface MapCell {
  /** Row-major index, y outer. */
  index: number;
  /** x parameter value, SI. */
  x: number;
  /** y parameter value, SI. */
  y: number;
  motion: MotionType;
  /** Rattle-threshold ratio Γ = max(−ÿ)/(F/m), –; the idler can leave flank 0 only when Γ > 1
   * (`Infinity` without drag). */
  threshold_ratio: number;
}

// ============================================================================ gearbox

/** The shaft an idler turns on. */
export type Shaft = "input" | "output";

/** One stage of a gearbox document, as written (stage e is engaged in working speed e). */
export interface StageDocument {
  /** Name shown in results (default `"1"`, `"2"`, … by position). */
  name?: string;
  idler_shaft: Shaft;
  /** Teeth of the fixed gear. */
  fixed_teeth: number;
  /** Teeth of the idler. */
  idler_teeth: number;
  /** Pitch radius of the fixed gear, m (default: the centre distance split in the teeth ratio). */
  fixed_radius?: number;
  /** Pitch radius of the idler, m (default: as `fixed_radius`). */
  idler_radius?: number;
  /** Equivalent mass of the idler on its pitch line, kg (or `inertia`). */
  mass?: number;
  /** Idler inertia, kg·m² (m = I / R_i²). */
  inertia?: number;
  /** Backlash, m. */
  backlash: number;
  /** Coefficient of restitution in [0, 1]. */
  restitution: number;
  /** Constant drag force, N (or `drag_torque`). */
  drag_force?: number;
  /** Constant drag torque, N·m (F = C / R_i). */
  drag_torque?: number;
  /** Signed drag force per working speed, N (the stage's own entry is ignored, may be `null`). */
  drag_force_by_speed?: Array<number | null>;
  /** How this stage's drag follows a change of its mass (default: the document's `drag_law`). */
  drag_law?: DragLaw;
}

/** How drag follows a mass set through `stages[i].mass`: the force F stays (default), the torque
 * F·R_i stays, or the deceleration F/m stays. */
export type DragLaw = "force" | "torque" | "deceleration";

/** One engine order: give `amplitude` (rad/s) or `amplitude_percent` (% of the mean speed
 * 2π · rpm / 60 rad/s). */
export interface EngineOrderDocument {
  /** Engine order per crankshaft revolution: a multiple of 0.5 (four strokes) or whole (two). */
  order: number;
  /** Angular-velocity amplitude, rad/s. */
  amplitude?: number;
  /** Amplitude in % of the mean angular speed. */
  amplitude_percent?: number;
  /** Phase, rad (default 0). */
  phase?: number;
}

/** An engine as the excitation (a gearbox's `engine`, a scenario's `excitation.engine`): base period
 * one cycle of strokes / 2 revolutions, T = 60 · (strokes / 2) / rpm s; engine order o is harmonic
 * o · strokes / 2. */
export interface EngineDocument {
  /** Engine speed, rpm. */
  rpm: number;
  /** Cylinders: the firing order is cylinders · 2 / strokes per revolution. */
  cylinders: number;
  /** 2 or 4 (default 4). */
  strokes?: number;
  /** Engine orders; default the firing order alone. */
  orders?: EngineOrderDocument[];
  /** Amplitude of the firing order when `orders` is not given, rad/s. */
  firing_amplitude?: number;
}

/** A gearbox document (`rattlelab gearbox`), SI. */
export interface GearboxDocument {
  /** Free text (the preset's assumptions). */
  notes?: string;
  /** Centre distance between input and output shaft, m (default for the pitch radii). */
  center_distance?: number;
  stages: StageDocument[];
  /** Input-shaft angular-velocity fluctuation (or `engine`). */
  excitation?: ExcitationDocument;
  engine?: EngineDocument;
  /** How every stage's drag follows a change of its mass (default `"force"`). */
  drag_law?: DragLaw;
  noise: {
    /** Correction factor k of paper (11), 1/(N·s). */
    k: number;
    /** Basic sound pressure level L_basic, dB. */
    l_basic: number;
  };
  /** Run settings of every idler simulation (`initial` not allowed). */
  run?: Omit<RunDocument, "initial">;
}

/** One validated stage (`validateGearbox`), SI, derived values filled in. */
export interface GearboxStage {
  name: string;
  idler_shaft: Shaft;
  fixed_teeth: number;
  idler_teeth: number;
  /** Pitch radius of the fixed gear, m. */
  fixed_radius: number;
  /** Pitch radius of the idler, m. */
  idler_radius: number;
  /** Equivalent mass, kg. */
  mass: number;
  /** Backlash, m. */
  backlash: number;
  /** Restitution, –. */
  restitution: number;
  /** Drag force, N, when the same in every speed the idler rattles in; else `null`. */
  drag_force: number | null;
  /** Drag force in each working speed, N; `null` in the stage's own (engaged) speed. */
  drag_force_by_speed: Array<number | null>;
}

/** `validateGearbox`'s result: the normalised gearbox, SI. */
export interface GearboxValidation {
  notes: string | null;
  stages: GearboxStage[];
  /** The input-shaft excitation (also when the document gave an `engine`). */
  excitation: NormalisedScenario["excitation"];
  noise: {
    /** 1/(N·s) */
    k: number;
    /** dB */
    l_basic: number;
  };
  run: {
    transient_periods: number;
    record_periods: number;
    /** m/s; `null`: each idler takes its own default. */
    chatter_speed: number | null;
    max_events: number;
  };
  /** Output over input shaft speed per working speed, z_in,e / z_out,e. */
  ratios: number[];
}

/** One rattling idler in one working speed. */
export interface IdlerNoise {
  /** Stage of the idler, 1-based. */
  stage: number;
  /** The stage's name. */
  name: string;
  /** Largest impact-intensity magnitude over the recorded periods, N·s. */
  max_abs_intensity: number;
  /** Sound pressure level l_p of paper (11), dB. */
  level_db: number;
  /** Reported impacts per period. */
  impacts_per_period: number;
  /** Period n, `null` when not periodic. */
  period: number | null;
  /** The idler run's rattle metrics, with `spl_db` = `level_db`. */
  metrics: Metrics;
}

/** One working speed. */
export interface SpeedNoise {
  /** Working speed e, 1-based (stage e engaged). */
  speed: number;
  /** Output over input shaft speed, z_in,e / z_out,e. */
  ratio: number;
  /** Total level l_psum,e of paper (13) (energetic sum), dB. */
  total_db: number;
  /** Noise floor L_basic + 10 lg(number of rattling idlers), dB: the total with no impact. */
  floor_db: number;
  /** The rattling idlers: every stage but the engaged one. */
  idlers: IdlerNoise[];
  /** Stage (1-based) of the loudest idler. */
  dominant_stage: number;
}

/** `gearbox`'s result (`GearboxNoise`). */
export interface GearboxNoise {
  speeds: SpeedNoise[];
  /** Worst case Y_r = max over speeds of the total, paper (12), dB. */
  worst_db: number;
  /** The working speed of the worst case, 1-based. */
  worst_speed: number;
  /** Distinct idler simulations run. */
  simulations: number;
}

/** The least-squares fit of k and L_basic to target per-speed totals (`fitGearboxNoise`). */
export interface NoiseFit {
  /** Fitted correction factor k, 1/(N·s), ≥ 0. */
  k: number;
  /** Fitted basic level L_basic, dB. */
  l_basic: number;
  /** The targets, dB, per working speed. */
  targets_db: number[];
  /** The totals with the fitted constants, dB, per working speed. */
  totals_db: number[];
  /** Total minus target, dB, per working speed. */
  residuals_db: number[];
  /** Root mean square of the residuals, dB. */
  rms_db: number;
}

/** `fitGearboxNoise`'s result: the gearbox result with the fitted constants, and the fit. */
export interface FittedGearboxNoise extends GearboxNoise {
  /** The fitted k, 1/(N·s). */
  k: number;
  /** The fitted L_basic, dB. */
  l_basic: number;
  noise_fit: NoiseFit;
}

/** A bar's pixel box on the totals chart, in canvas pixels (for mapping a click to an idler). */
export interface BarBox {
  /** Working speed of the bar's group, 1-based. */
  speed: number;
  /** Stage of the idler bar, 1-based; 0 for the speed's total bar. */
  stage: number;
  /** Left edge, px. */
  x0: number;
  /** Top edge, px. */
  y0: number;
  /** Right edge, px. */
  x1: number;
  /** Bottom edge, px. */
  y1: number;
}

// ============================================================================ optimisation

/** The algorithms compared: differential evolution, simulated annealing, genetic algorithm,
 * Kriging surrogate loop. */
export type Algorithm = "de" | "sa" | "ga" | "sbo";

/** Why an optimiser stopped (a result, not an error). */
export type TerminationReason =
  | "MaxEvaluations"
  | "MaxIterations"
  | "TargetReached"
  | "Stagnation"
  | "ToleranceReached"
  /** The progress callback returned `false`: the run so far (history, best, evaluations). */
  | "Cancelled";

/** An optimisation document (`rattlelab optimize`), SI. */
export interface OptimizeDocument {
  notes?: string;
  /** The gearbox, inline or a gearbox preset name; its values are the initial design. */
  gearbox: GearboxDocument | string;
  /** Design variables: `stages[i].mass` (kg), `stages[i].backlash` (m), `stages[i].drag_force`
   * (N), `stages[i].restitution` (–), `excitation.harmonics[k].amplitude` (rad/s). */
  variables: Array<{ parameter: string; /** lower bound, SI */ lower: number; /** upper bound, SI */ upper: number }>;
  /** Linear constraints Σ coefficient · parameter ≤ at_most (default none). */
  constraints?: Array<{ /** name in the results */ name?: string; terms: Array<{ parameter: string; coefficient: number }>; at_most: number }>;
  /** Operating cases: Y_r is the worst total over the speeds and the cases (default none). */
  envelope?: Array<{ name: string; /** factor on the excitation amplitudes, 0 … 10 (default 1) */ excitation_scale?: number; /** factor on the drag forces, 0 … 10 (default 1) */ drag_scale?: number }>;
  /** Named designs evaluated beside the best: values of design variables by path, SI. */
  reference?: Array<{ name: string; values: Array<{ parameter: string; /** SI */ value: number }> }>;
  /** Default all four. */
  algorithms?: Algorithm[];
  /** True evaluations of Y_r per algorithm (default 150). */
  budget?: number;
  /** Seed of every algorithm's generator (default 1). */
  seed?: number;
  /** Seeds of the comparison: `seed, seed + 1, …` (default 1, whole, 1 … 1000). */
  seeds?: number;
  /** Overrides of the gearbox's run settings. */
  run?: Omit<RunDocument, "initial">;
  sbo?: {
    /** Initial Latin-hypercube points (default max(10 d, d + 3), at most half the budget). */
    initial_points?: number;
    /** Default `"expected_improvement"`. */
    infill?: "expected_improvement" | "mean";
    /** Deprecated and ignored (was: stop when |prediction − truth| at the new point is at most this, dB). */
    tolerance_db?: number;
    /** Stop when the largest expected improvement is at most this fraction of the observed range of Y_r, 0 … 1 (default 1e-4; 0: budget only). */
    stop_ei_fraction?: number;
    /** Kriging correlation (default `"matern52"`). */
    correlation?: "gaussian" | "matern52" | "matern32";
    /** Kriging nugget relative to the process variance: fixed (0 … 1e-3, default 1e-10) or `"estimated"`. */
    nugget?: number | "estimated";
  };
  /** Global sensitivity and tolerances (`sensitivity`, `rattlelab sensitivity`). */
  sensitivity?: SensitivityDocument;
}

/** `validateOptimization`'s result. */
export interface OptimizationValidation {
  notes: string | null;
  variables: Array<{
    /** Parameter path (`stages[0].mass`). */
    parameter: string;
    /** SI unit. */
    unit: string;
    /** Lower bound, SI. */
    lower: number;
    /** Upper bound, SI. */
    upper: number;
    /** The base gearbox's own value (the initial design), SI. */
    initial: number;
    /** How the page shows it: display value = SI value / `scale` (`scale` is display → SI). */
    display: { label: string; unit: string; scale: number };
  }>;
  /** Number of linear constraints. */
  constraints: number;
  algorithms: Algorithm[];
  budget: number;
  seed: number;
  /** Seeds of the comparison (`seed, seed + 1, …`). */
  seeds: number;
  run: { transient_periods: number; record_periods: number };
  sbo: {
    /** `null`: the default. */
    initial_points: number | null;
    infill: "expected_improvement" | "mean";
    /** dB; deprecated and ignored by the loop. */
    tolerance_db: number;
    /** The loop stops when the largest expected improvement is at most this fraction of the observed range of Y_r. */
    stop_ei_fraction: number;
    /** The Kriging correlation. */
    correlation: "gaussian" | "matern52" | "matern32";
    /** The relative nugget when fixed, or `"estimated"`. */
    nugget: number | "estimated";
  };
  /** Stage names of the base gearbox. */
  stages: string[];
  /** Number of working speeds. */
  speeds: number;
  /** The budgets these variables, algorithms and periods accept (docs/formats.md, "Optimisation"). */
  limits: BudgetLimits;
  /** The work estimate of this budget: `budget × limits.work_per_evaluation`, idler periods. */
  work: number;
}

/** The budgets an optimisation accepts, and why. */
export interface BudgetLimits {
  /** Smallest budget, true evaluations per algorithm. */
  lower: number;
  /** Largest budget, true evaluations per algorithm (below `lower` when none fits). */
  upper: number;
  /** Idler periods per true evaluation of every algorithm together. */
  work_per_evaluation: number;
  /** The work limit, idler periods (10⁸). */
  work_limit: number;
  /** Why `lower` is above 10, in words (null: it is not). */
  lower_reason: string | null;
  /** Why `upper` is below 100 000, in words (null: it is not). */
  upper_reason: string | null;
}

/** One envelope case's result at a design. */
export interface CaseTotals {
  name: string;
  /** Factor on the excitation amplitudes, –. */
  excitation_scale: number;
  /** Factor on the drag forces, –. */
  drag_scale: number;
  /** Worst total over the speeds in this case, dB. */
  worst_db: number;
  /** Its working speed, 1-based. */
  worst_speed: number;
  /** Per working speed totals in this case, dB. */
  totals_db: number[];
}

/** The bounds a design sits on and every linear constraint's slack there. */
export interface ActiveSet {
  /** Variables within 10⁻³ of their range from a bound. */
  bounds: Array<{ parameter: string; bound: "lower" | "upper"; /** the bound, SI */ value: number }>;
  /** Every constraint: Σ c X, the bound b, the slack b − Σ c X, whether active. */
  constraints: Array<{ name: string; value: number; at_most: number; slack: number; active: boolean }>;
}

/** A design with its gearbox result. */
export interface Design {
  /** The design vector X, SI, in the order of the variables. */
  x: number[];
  /** Worst case Y_r over the speeds and the envelope's cases, dB. */
  worst_db: number;
  /** Per working speed totals l_psum,e of the case that sets Y_r, dB. */
  totals_db: number[];
  /** Constraint violation Σ max(0, G_k), 0 when feasible. */
  violation: number;
  /** Per envelope case (only with an envelope). */
  cases?: CaseTotals[];
  /** The case that sets Y_r (only with an envelope). */
  worst_case?: string;
  /** Active bounds and constraint slacks at this design. */
  active: ActiveSet;
}

/** A reference design evaluated beside the best: the design, or the error of its evaluation. */
export type ReferenceDesign = ({ name: string } & Design) | { name: string; error: ErrorDetail };

/** A design whose simulation failed (scored as failed; the run went on). */
export interface DesignFailure {
  /** The design vector X, SI. */
  design: number[];
  /** Why, as data. */
  error: ErrorDetail;
}

/** `initialDesign`'s result: the gearbox's own values of the variables, evaluated. */
export interface InitialDesign extends Design {
  /** Parameter paths of the variables. */
  variables: string[];
  /** Their SI units. */
  units: string[];
  /** The document's reference designs, evaluated the same way. */
  references: ReferenceDesign[];
  /** The noise floor under every design, dB: L_basic + 10 lg(n − 1) for n stages. */
  floor_db: number;
}

/** One evaluated design. */
export interface Evaluation {
  /** Design vector, SI. */
  x: number[];
  /** Objective Y_r, dB (`Infinity` stands for NaN). */
  f: number;
  /** Constraint violation, 0 when feasible. */
  violation: number;
}

/** Best value after one iteration. */
export interface HistoryPoint {
  /** Iteration (0: the initial population or design). */
  iteration: number;
  /** True evaluations so far. */
  evaluations: number;
  /** Best Y_r so far by Deb's rules, dB. */
  best_f: number;
  /** Constraint violation of that best. */
  best_violation: number;
}

/** One infill step of the surrogate loop. */
export interface SboStep {
  /** Step number, from 1. */
  iteration: number;
  /** True evaluations so far, this one included. */
  evaluations: number;
  /** The proposal X_new, SI. */
  x: number[];
  /** Kriging mean at X_new, dB. */
  predicted: number;
  /** Kriging standard deviation at X_new, dB. */
  predicted_std: number;
  /** True Y_r at X_new, dB. */
  true_value: number;
  /** Constraint violation at X_new. */
  violation: number;
  /** Best true design so far. */
  best: Evaluation;
  /** Leave-one-out RMSE of the model that made the proposal, dB. */
  loo_rmse: number;
  /** That model's length scales, fractions of each variable's range, one per variable. */
  length_scales: number[];
  /** That model's nugget, relative to the process variance. */
  nugget: number;
  /** Expected improvement at X_new over the best feasible Y_r so far, dB (0 while none is feasible). */
  expected_improvement: number;
}

/** One algorithm's run that stopped by a criterion (`done`) or was cancelled (`cancelled`,
 * termination `Cancelled`, the run so far). */
export interface AlgorithmRun {
  status: "done" | "cancelled";
  algorithm: Algorithm;
  /** The best design found, re-evaluated with its per-speed totals. */
  best: Design;
  /** True evaluations used. */
  evaluations: number;
  /** How many of them failed (scored as failed designs). */
  failed_evaluations: number;
  /** The designs whose simulation failed, with why. */
  failures: DesignFailure[];
  termination: TerminationReason;
  /** Best Y_r against iterations and evaluations. */
  history: { points: HistoryPoint[] };
  /** The surrogate loop's steps, `sbo` only. */
  sbo_steps?: SboStep[];
  /** The surrogate loop's initial design with its true responses, `sbo` only. */
  sbo_initial?: Evaluation[];
  /** The surrogate loop's last model, for `sbo` only: length scales (fractions of each variable's range), nugget, LOO RMSE (dB), log-likelihood, the last step's largest expected improvement and the stopping threshold (dB). */
  sbo_fit?: {
    length_scales: number[];
    nugget: number;
    loo_rmse: number;
    log_likelihood: number;
    expected_improvement: number;
    threshold: number;
  };
}

/** One algorithm's run that failed (an idler run spent its event budget, a Kriging fit failed):
 * no best design. */
export interface FailedRun {
  status: "failed";
  algorithm: Algorithm;
  /** True evaluations made before the failure. */
  evaluations: number;
  /** How many of them failed. */
  failed_evaluations: number;
  /** The designs whose simulation failed, with why. */
  failures: DesignFailure[];
  /** The error as data (its `message`, the field it names, ...). */
  error: ErrorDetail;
}

/** `optimizeAlgorithm`'s result: one algorithm's run, by its `status`. */
export type AlgorithmResult = AlgorithmRun | FailedRun;

// ============================================================================ chart inputs

/** `drawBifurcation`'s data: each branch's points as objects (`decodeSweepPoints`' points, any
 * subset, any order), or as the typed chunks `sweepPoints` returned (`columns`, drawn entry
 * after entry in the order given: the same chart as their decoded points, with no JS value read
 * per point or impact). */
export interface BifurcationData {
  /** Scenario path of the swept parameter. */
  parameter: ParameterPath;
  /** First value of the sweep, SI (fixes the axis while points arrive). */
  from?: number | null;
  /** Last value of the sweep, SI. */
  to?: number | null;
  branches: Array<BifurcationPointsBranch | BifurcationColumnsBranch>;
  /** Continued branches of periodic orbits over the same parameter, drawn over the points
   * (stable solid, unstable dashed, bifurcations marked). */
  continuation?: ContinuedChartData | null;
}

/** A branch of `BifurcationData` with its points as objects. */
export interface BifurcationPointsBranch {
  direction: "forward" | "backward";
  points: Array<Pick<SweepPoint, "value" | "intensity" | "x"> & { motion: Pick<MotionType, "class"> }>;
  columns?: undefined;
}

/** A branch of `BifurcationData` with its points as `sweepPoints` chunks (what the chart reads:
 * `value`, `impact_offsets`, `intensity`, `x`, `motion.classes`, `motion.class`). */
export interface BifurcationColumnsBranch {
  direction: "forward" | "backward";
  columns: Array<Pick<SweepPointColumns, "value" | "impact_offsets" | "intensity" | "x"> & { motion: Pick<MotionColumns, "classes" | "class"> }>;
  points?: undefined;
}

/** `drawRegimeMap`'s data: cells row-major (y outer) as `decodeMapCells` gives them, `null` where
 * not computed yet; or, instead of `cells`, `columns`: the typed chunks `mapCells` returned,
 * placed by their `index` (each cell at most once, the others pending), the same chart. */
export type RegimeMapData = RegimeMapCells | RegimeMapColumns;

/** `RegimeMapData` with its cells as objects. */
export interface RegimeMapCells {
  /** Scenario paths of the x and y parameters. */
  parameters: [ParameterPath, ParameterPath];
  /** x values, SI. */
  x: number[];
  /** y values, SI. */
  y: number[];
  cells: Array<Pick<MapCell, "motion" | "threshold_ratio"> | null>;
  columns?: undefined;
}

/** `RegimeMapData` with its cells as `mapCells` chunks (what the chart reads: `index`,
 * `threshold_ratio`, and of `motion` `classes`, `class`, `impacts_per_period`, `period`,
 * `lyapunov_per_period`, `max_abs_intensity`). */
export interface RegimeMapColumns {
  /** Scenario paths of the x and y parameters. */
  parameters: [ParameterPath, ParameterPath];
  /** x values, SI. */
  x: number[];
  /** y values, SI. */
  y: number[];
  columns: Array<Pick<MapCellColumns, "index" | "threshold_ratio"> & {
    motion: Pick<MotionColumns, "classes" | "class" | "impacts_per_period" | "period" | "lyapunov_per_period" | "max_abs_intensity">;
  }>;
  cells?: undefined;
}

/** A frame `drawGearboxTotals` returns: the plot's frame (for read-outs and zoom) with the bars' boxes, CSS px. */
export interface GearboxFrame extends PlotFrame {
  bars: BarBox[];
}

/** `drawGearboxTotals`' data: a `gearbox` result (extra fields are ignored). */
export interface GearboxTotalsData {
  speeds: Array<
    Pick<SpeedNoise, "speed" | "total_db" | "dominant_stage"> & {
      idlers: Array<Pick<IdlerNoise, "stage" | "name" | "level_db">>;
    }
  >;
  worst_speed: number;
}

/** Median and quartiles, dB (`null`: undefined, Hyndman–Fan type 7). */
export interface Quartiles {
  q1: number | null;
  median: number | null;
  q3: number | null;
}

/** `optimizationStatistics`' data: `optimizeAlgorithm` results, each with its `seed`. */
export interface StatisticsInput {
  /** True evaluations per algorithm (the grid ends there). */
  budget: number;
  /** Order of the output (default: order of appearance). */
  algorithms?: Algorithm[];
  runs: Array<AlgorithmResult & { seed: number }>;
}

/** `optimizationStatistics`' result (as `rattlelab optimize`'s `statistics`). */
export interface OptimizationStatistics {
  budget: number;
  seeds: number[];
  /** The quantile definition, in words. */
  quantiles: string;
  /** The common grid of evaluation counts s, 2 s, …, budget (s = ⌈budget / 50⌉). */
  evaluations: number[];
  algorithms: Array<{
    algorithm: Algorithm;
    /** Seeds that finished (`done`). */
    runs: number;
    /** Seeds cancelled or failed. */
    left_out: number;
    /** Of the final best Y_r, dB. */
    final: Quartiles;
    /** Best Y_r so far at each count of `evaluations`, dB. */
    median: Array<number | null>;
    q1: Array<number | null>;
    q3: Array<number | null>;
  }>;
  /** Every two algorithms compared seed by seed on the final best. */
  pairs: Array<{ a: Algorithm; b: Algorithm; a_better: number; b_better: number; ties: number; seeds: number }>;
}

/** `drawOptimizationStatistics`' data: `optimizationStatistics`' result, with the initial level. */
export type StatisticsChartData = Pick<OptimizationStatistics, "evaluations" | "algorithms"> & {
  /** The initial design's Y_r, dB (the dashed reference line), if known. */
  initial_db?: number | null;
};

/** `drawOptimizationConvergence`' data. */
export interface ConvergenceData {
  /** The initial design's Y_r, dB (the dashed reference line), if known. */
  initial_db?: number | null;
  /** Runs as `optimizeAlgorithm` returned them; a failed one (no history) is listed in the
   * legend as failed. */
  runs: Array<{
    /** `de`, `sa`, `ga`, `sbo`; any other text is drawn under its own name. */
    algorithm: string;
    /** `done`, `cancelled` or `failed`. */
    status?: string | null;
    /** Absent for a failed run. */
    history?: { points: Array<{ evaluations: number; /** dB */ best_f: number | null }> };
  }>;
}

/** `drawKrigingFit`'s data: the surrogate run's `sbo_steps`. */
export interface KrigingFitData {
  steps: Array<
    Pick<SboStep, "predicted" | "true_value"> & { predicted_std?: number | null; loo_rmse?: number | null }
  >;
}

/** `drawDesignTotals`' data: per-speed totals of two designs, dB. */
export interface DesignTotalsData {
  /** Totals of the initial design per working speed, dB. */
  initial: number[];
  /** Totals of the best design per working speed, dB. */
  best: number[];
  /** What the best design is (`best: DE`), for the legend. */
  label?: string | null;
}

// ============================================================================ structured errors
// ---- begin ErrorDetail (the structured errors contract; also used by www/lib/messages.js) ----

/** What kind of failure an {@link ErrorDetail} describes. */
export type ErrorKind =
  | "not_finite" | "out_of_range" | "conflict" | "missing" | "parse"
  | "event_budget" | "cancelled" | "interrupted" | "chart" | "surrogate"
  | "orbit_not_converged" | "orbit_not_differentiable" | "other";

/**
 * The `detail` of an Error thrown by any export: the core error as data, built from the error
 * itself (never from its message). Values and bounds are in SI, in `unit`.
 */
export interface ErrorDetail {
  kind: ErrorKind;
  /** The same as the Error's `message`. */
  message: string;
  /** Document field path (`pair.backlash`, `stages[2].mass`, `variables[0].upper`), or a bad argument's name (`json`, `periods`, `onProgress`, `series.t`); `.` = the whole document; null when no field. */
  path: string | null;
  /** The rejected value, SI (null when not numeric). */
  value: number | null;
  /** SI unit of value and bounds (`m`, `kg`, `s`, `N`, `N·m`, `kg·m²`, `rad`, `rad/s`, `m/s`, `dB`, `Hz`, `px`), "" when dimensionless. */
  unit: string;
  /** The allowed range in words, SI, as in the message (`greater than 0 m`). */
  allowed: string | null;
  /** Numeric lower bound, SI, when there is one. */
  lower: number | null;
  /** The value may equal `lower`. */
  lower_inclusive: boolean;
  /** Numeric upper bound, SI, when there is one. */
  upper: number | null;
  /** The value may equal `upper`. */
  upper_inclusive: boolean;
  /** A whole number is required. */
  integer: boolean;
  /** The bound is another field's value (its path, e.g. `variables[0].lower`). */
  relative_to: string | null;
  /** Kind `conflict`: the other field's path; `missing`: why it is required. */
  other: string | null;
}

/** The Error every export throws. */
export interface RattlelabError extends Error {
  detail: ErrorDetail;
}

// ---- end ErrorDetail ----

// ============================================================================ functions: one pair

/**
 * Parses and validates a scenario (JSON text, SI); throws naming the field.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function validateScenario(json: string): NormalisedScenario;
/**
 * Runs a scenario: impacts, sticks, summary and motion type of the recorded window.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function simulate(json: string): SimulationReport;
/**
 * `simulate` with progress in periods (about 100 calls); `false` or a throw cancels.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function simulateWithProgress(json: string, onProgress: ProgressCallback): SimulationReport;
/**
 * Runs a scenario and samples the first `periods` recorded periods (clamped to
 * `run.record_periods`, at least 1) at `samplesPerPeriod` points each from the exact dense
 * output.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function simulateSeries(json: string, periods: number, samplesPerPeriod: number): TimeSeries;
/**
 * `simulateSeries` with progress in periods.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function simulateSeriesWithProgress(
  json: string,
  periods: number,
  samplesPerPeriod: number,
  onProgress: ProgressCallback,
): TimeSeries;
/**
 * The scenario document (JSON text, SI) of a preset (`table1`, …); throws for an unknown name.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function preset(name: string): string;
/** The names of the shipped scenario presets. */
export function presetNames(): string[];
/** The package version of this build (Cargo.toml's `version`, e.g. "0.1.0"). */
export function version(): string;

// ============================================================================ functions: analysis

/**
 * The amplitude spectrum of the recorded motion: over the first `periods` recorded periods
 * (`null`: the largest multiple of the motion's period within them, all when not periodic),
 * `samplesPerPeriod` samples per period, tapered by `window` (absent: rectangular), the `peaks`
 * largest lines listed.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function spectrum(
  json: string,
  signal: Signal,
  periods: number | null | undefined,
  samplesPerPeriod: number,
  peaks: number,
  window?: SpectrumWindow | null,
): Spectrum;
/** Phase map, Poincaré section and impact map; `samplesPerPeriod` 2 – 10 000 (at most 2 000 000
 * samples over the recorded periods).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function maps(json: string, samplesPerPeriod: number): Maps;
/**
 * The motion type of a scenario.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function motionType(json: string): MotionType;
/**
 * One run for the single-pair panel: series, motion, maps and both spectra (with the window
 * `spectrumWindow`, absent: rectangular).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function analyseScenario(
  json: string,
  periods: number,
  samplesPerPeriod: number,
  mapSamplesPerPeriod: number,
  spectrumSamplesPerPeriod: number,
  onProgress: ProgressCallback,
  spectrumWindow?: SpectrumWindow | null,
): AnalysisResult;
/**
 * Validates a sweep document (`SweepDocument` as JSON text).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function validateSweep(json: string): SweepValidation;
/** The names of the sweep presets (`sweep-backlash`, `sweep-mass`, `sweep-amplitude`). */
export function sweepPresetNames(): string[];
/**
 * A sweep preset's document (JSON text, SI, with its `notes`).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function sweepPreset(name: string): string;
/**
 * Cold-start points of value indices `start .. start + count` (clipped; `count` 1 – 10 000), as
 * typed columns (`SweepPointColumns`; docs/web.md, "Typed batch results").
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function sweepPoints(json: string, start: number, count: number): SweepPointColumns;
/**
 * The whole continuation sweep in the document's direction(s), with a callback per value.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function sweepContinuation(json: string, onProgress: SweepProgressCallback): ContinuationResult;
/**
 * Validates a regime-map document (`MapDocument` as JSON text).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function validateMap(json: string): MapValidation;
/**
 * Cells `start .. start + count` of a regime map (clipped; row-major, y outer), as typed columns
 * (`MapCellColumns`; docs/web.md, "Typed batch results").
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function mapCells(json: string, start: number, count: number): MapCellColumns;
/**
 * Γ = max(−ÿ)/(F/m) of a scenario, – (rattle threshold at Γ = 1; `Infinity` without drag).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function thresholdRatio(json: string): number;

// ============================================================================ functions: gearbox

/**
 * Validates a gearbox document (`GearboxDocument` as JSON text); errors name `stages[i].field`.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function validateGearbox(json: string): GearboxValidation;
/**
 * Evaluates a gearbox's rattle noise, paper (11)–(13).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function gearbox(json: string): GearboxNoise;
/**
 * `gearbox` with progress after each distinct idler simulation.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function gearboxWithProgress(json: string, onProgress: ProgressCallback): GearboxNoise;
/** The names of the gearbox presets (`table2-gearbox`). */
export function gearboxPresetNames(): string[];
/**
 * A gearbox preset's document (JSON text, SI, with its `notes`).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function gearboxPreset(name: string): string;
/** The scenario JSON text (SI) of stage `stage`'s idler rattling in working speed `speed` (both
 * 1-based, `speed ≠ stage`): `simulate` of it gives that idler's gearbox result.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function gearboxIdlerScenario(json: string, stage: number, speed: number): string;
/**
 * Fits k and L_basic together (least squares in dB) to `targets` (dB, one per working speed) at
 * the impacts of `result` (what `gearbox` returned; nothing is simulated again): that result with
 * the fitted constants, plus `k`, `l_basic` and `noise_fit`. Errors name `result` or `targets`.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function fitGearboxNoise(result: GearboxNoise, targets: number[] | Float64Array): FittedGearboxNoise;

// ============================================================================ functions: optimisation

/** The names of the optimisation presets (`optimize-table2`). */
export function optimizePresetNames(): string[];
/**
 * An optimisation preset's document (JSON text, SI, with its `notes`).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function optimizePreset(name: string): string;
/**
 * Validates an optimisation document (`OptimizeDocument` as JSON text).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function validateOptimization(json: string): OptimizationValidation;
/**
 * The initial design (the gearbox's own values), one gearbox evaluation.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function initialDesign(json: string): InitialDesign;
/** Runs algorithm `algorithmIndex` (0-based into the document's `algorithms`) alone, with the
 * document's budget and seed; progress in true evaluations out of the budget. `onProgress`
 * returning `false` cancels: the run returns with `status: "cancelled"` (`termination:
 * "Cancelled"`) and its partial history. A run whose evaluation failed returns with `status:
 * "failed"` and the `error`; a bad document or index, or a throwing `onProgress`, throws.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function optimizeAlgorithm(json: string, algorithmIndex: number, onProgress: ProgressCallback): AlgorithmResult;
/**
 * The statistics over seeds of `optimizeAlgorithm` runs (each with its `seed` added): median
 * and quartiles of the best Y_r so far on a common grid of evaluation counts and of the final
 * best, per algorithm, and pairwise wins. Only `done` runs count.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function optimizationStatistics(data: StatisticsInput): OptimizationStatistics;

// ============================================================================ page only: canvas charts
//
// Every draw… function draws on a canvas at its pixel size. Page only: plotters measures text
// through the DOM, so each one THROWS in Node and in a worker ("… needs a document with a
// <body> …"). They are in the package because the page and Node share one build. Their optional
// `pixelRatio` and `PlotFrame[]` result are part of the pending API below.

/** Draws the time response x(t) between the flanks y(t) and y(t) + j, impacts marked. Throws
 * without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function drawTimeResponse(canvas: CanvasElement, series: TimeSeries, pixelRatio?: number, opts?: TimeResponseOptions | null): TimeResponseFrames;
/** Draws the gearbox totals chart; returns its plot frame (for zoom and read-outs) with the bars'
 * boxes on it (`bars`, CSS px of the layout: canvas px ÷ pixelRatio; `stage` 0 = a speed's total). With `opts.b` (another gearbox result) design B's totals stand, outlined, right of A's at
 * each speed, both named in the legend by `opts.labels`; the level axis spans both. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function drawGearboxTotals(canvas: CanvasElement, result: GearboxTotalsData, pixelRatio?: number, opts?: CompareOptions<GearboxTotalsData> | null): GearboxFrame[];
/** Draws the phase map in mm and mm/s: `"gap"` (z, ż) or `"idler"` (x, ẋ). Throws without a
 * document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function drawPhaseMap(canvas: CanvasElement, maps: Maps, coords: "gap" | "idler", pixelRatio?: number, opts?: CompareOptions<Maps> | null): PlotFrame[];
/** Draws the Poincaré section (t = kT) and the impact map side by side. Throws without a
 * document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function drawPoincareMap(canvas: CanvasElement, maps: Maps, pixelRatio?: number, opts?: CompareOptions<Maps> | null): PlotFrame[];
/** Draws a spectrum up to `maxHz`, Hz (`null`: 16 base frequencies, at most Nyquist). Throws
 * without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function drawSpectrum(
  canvas: CanvasElement,
  spectrum: Spectrum,
  maxHz?: number | null,
  pixelRatio?: number,
  opts?: SpectrumOptions | null,
): PlotFrame[];
/** Draws a bifurcation diagram: I (N·s) or X (mm) against the swept value, coloured by branch
 * or motion class. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function drawBifurcation(
  canvas: CanvasElement,
  data: BifurcationData,
  quantity: BifurcationQuantity,
  colouring: BifurcationColouring,
  pixelRatio?: number,
  opts?: ChartOptions | null,
): PlotFrame[];
/** Draws a regime map coloured by `metric`, with the rattle threshold Γ = 1. Throws without a
 * document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function drawRegimeMap(canvas: CanvasElement, data: RegimeMapData, metric: RegimeMetric, pixelRatio?: number, opts?: ChartOptions | null): PlotFrame[];
/** Draws the convergence chart (paper Fig. 17): best Y_r (dB) against true evaluations. Throws
 * without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function drawOptimizationConvergence(canvas: CanvasElement, data: ConvergenceData, pixelRatio?: number, opts?: ChartOptions | null): PlotFrame[];
/** Draws Fig. 17 over seeds: per algorithm the median best Y_r (dB) against true evaluations
 * with its interquartile band. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function drawOptimizationStatistics(canvas: CanvasElement, data: StatisticsChartData, pixelRatio?: number, opts?: ChartOptions | null): PlotFrame[];
/** Draws the Kriging fit: predicted ± 2σ against true Y_r (dB) at each infill step. Throws
 * without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function drawKrigingFit(canvas: CanvasElement, data: KrigingFitData, pixelRatio?: number, opts?: ChartOptions | null): PlotFrame[];
/**
 * Draws the before/after per-speed totals (dB) of two designs. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function drawDesignTotals(canvas: CanvasElement, data: DesignTotalsData, pixelRatio?: number, opts?: ChartOptions | null): PlotFrame[];

/** What goes up a bifurcation diagram: impact intensity I (N·s) or displacement X (mm). */
export type BifurcationQuantity = "intensity" | "displacement";
/** How bifurcation points are coloured: forward blue / backward orange, or by motion class. */
export type BifurcationColouring = "branch" | "motion";
/** What colours a regime map's cells: impacts per period, period n, largest Lyapunov exponent
 * (1/period), largest |I| (N·s). */
export type RegimeMetric = "impacts" | "period" | "lyapunov" | "intensity";

// ============================================================================ chart geometry, SVG, figures

/** The zoom window of a chart, in the units its axes show (those of its `PlotFrame`s): each part,
 * when given, replaces that axis's own range; data outside are clipped. `[min, max]`, finite,
 * min < max. */
export interface ChartRange {
  x?: [number, number] | null;
  y?: [number, number] | null;
}

/** The trailing options object of every `draw…` / `…Svg` export (docs/web.md, "Chart options").
 * An unknown key or a bad value throws an Error naming it (`opts.range.x[1]`). */
export interface ChartOptions {
  /** Zoom window in display units. */
  range?: ChartRange | null;
  /** Text drawn under the chart (for example the scenario, for a PNG export). At most 2000 characters. */
  caption?: string | null;
}

/** Options of the charts that can draw design B over design A. */
export interface CompareOptions<T> extends ChartOptions {
  /** Design B's data, of the same shape as the chart's data argument; drawn in its own colour,
   * dashed lines and square marks, with a legend naming both; the axes span both. */
  b?: T | null;
  /** Legend names of A and B (default `["A", "B"]`). */
  labels?: [string, string] | null;
}

/** Options of the time response. */
export interface TimeResponseOptions extends CompareOptions<TimeSeries> {
  /** `"absolute"` (x, y, y + j in the fixed frame) or `"gap"` (z = x − y between the flank lines
   * 0 and j). Default: `"gap"` where j is under a tenth of the flank motion's peak-to-peak. */
  view?: 'absolute' | 'gap' | null;
}

/** Options of the spectrum. */
export interface SpectrumOptions extends CompareOptions<Spectrum> {
  /** Amplitude axis: `"linear"` (default, from 0), `"db"` (dB re 1 µm or 1 µm/s, 60 dB under the
   * largest line, the axis marked cut) or `"log"` (logarithmic, `yLog` true in the frame). */
  scale?: 'linear' | 'db' | 'log' | null;
}

/** The frames of the time response, with the view drawn set on the array. */
export type TimeResponseFrames = PlotFrame[] & { view: 'absolute' | 'gap' };

/** Where one plot area of a drawn chart sits on the canvas and what its axes span, so the page
 * can map a pointer position to data values. */
export interface PlotFrame {
  /** Left edge of the plot area, px. */
  left: number;
  /** Top edge of the plot area, px. */
  top: number;
  /** Width of the plot area, px. */
  width: number;
  /** Height of the plot area, px. */
  height: number;
  /** The horizontal axis' range as drawn, [left end, right end], in the unit `xLabel` names. */
  x: [number, number];
  /** The vertical axis' range as drawn, [bottom end, top end], in the unit `yLabel` names. */
  y: [number, number];
  /** Whether the horizontal axis is logarithmic. */
  xLog: boolean;
  /** Whether the vertical axis is logarithmic. */
  yLog: boolean;
  /** Horizontal axis title with its unit. */
  xLabel: string;
  /** Vertical axis title with its unit. */
  yLabel: string;
  /** Category names of a categorical horizontal axis (bar charts), else absent or `null`. */
  xCategories?: string[] | null;
}

/** The same chart as `drawTimeResponse`, as SVG text `width` × `height` px. Page only: throws
 * without a document (text is measured through the DOM).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function timeResponseSvg(series: TimeSeries, width: number, height: number, opts?: TimeResponseOptions | null): string;
/**
 * The same chart as `drawPhaseMap`, as SVG text. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function phaseMapSvg(maps: Maps, coords: "gap" | "idler", width: number, height: number, opts?: CompareOptions<Maps> | null): string;
/**
 * The same chart as `drawPoincareMap`, as SVG text. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function poincareMapSvg(maps: Maps, width: number, height: number, opts?: CompareOptions<Maps> | null): string;
/** The same chart as `drawSpectrum`, as SVG text (`maxHz` in Hz, `null`: 16 base frequencies).
 * Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function spectrumSvg(spectrum: Spectrum, maxHz: number | null | undefined, width: number, height: number, opts?: SpectrumOptions | null): string;
/**
 * The same chart as `drawBifurcation`, as SVG text. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function bifurcationSvg(
  data: BifurcationData,
  quantity: BifurcationQuantity,
  colouring: BifurcationColouring,
  width: number,
  height: number,
  opts?: ChartOptions | null,
): string;
/**
 * The same chart as `drawRegimeMap`, as SVG text. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function regimeMapSvg(data: RegimeMapData, metric: RegimeMetric, width: number, height: number, opts?: ChartOptions | null): string;
/**
 * The same chart as `drawGearboxTotals`, as SVG text. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function gearboxTotalsSvg(result: GearboxTotalsData, width: number, height: number, opts?: CompareOptions<GearboxTotalsData> | null): string;
/**
 * The same chart as `drawOptimizationConvergence`, as SVG text. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function optimizationConvergenceSvg(data: ConvergenceData, width: number, height: number, opts?: ChartOptions | null): string;
/**
 * The same chart as `drawOptimizationStatistics`, as SVG text. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function optimizationStatisticsSvg(data: StatisticsChartData, width: number, height: number, opts?: ChartOptions | null): string;
/**
 * The same chart as `drawKrigingFit`, as SVG text. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function krigingFitSvg(data: KrigingFitData, width: number, height: number, opts?: ChartOptions | null): string;
/**
 * The same chart as `drawDesignTotals`, as SVG text. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function designTotalsSvg(data: DesignTotalsData, width: number, height: number, opts?: ChartOptions | null): string;

/** The page panel a figure preset opens in. */
export type FigurePanel = "single" | "bifurcation" | "map" | "gearbox" | "optimisation";

/** A single-pair panel's state: the scenario (SI) and what the page shows of it. */
export interface SinglePanelState {
  scenario: ScenarioDocument;
  view: {
    /** Periods drawn in the time response, 1–50. */
    chartPeriods: number;
    /** Phase-map plane: gap (z, ż) or idler (x, ẋ). */
    phaseCoords: "gap" | "idler";
    /** Spectrum of the displacement (mm) or the velocity (mm/s). */
    spectrumSignal: "displacement" | "velocity";
    /** The spectrum's window function (absent: rectangular). */
    spectrumWindow?: SpectrumWindow;
    /** The spectrum's amplitude axis (absent: linear). */
    spectrumScale?: "linear" | "db" | "log";
  };
}
/** A bifurcation panel's state: the sweep (SI) and how it is drawn. */
export interface BifurcationPanelState {
  sweep: SweepDocument;
  view: { quantity: BifurcationQuantity; colouring: BifurcationColouring };
}
/** A regime-map panel's state. */
export interface MapPanelState {
  map: MapDocument;
  view: { metric: RegimeMetric };
}
/** A gearbox panel's state. */
export interface GearboxPanelState {
  gearbox: GearboxDocument;
}
/** An optimisation panel's state. */
export interface OptimisationPanelState {
  optimization: OptimizeDocument;
}
/** The state of one page panel, as the page keeps it in a link or a saved file (docs/web.md). */
export type PanelState = SinglePanelState | BifurcationPanelState | MapPanelState | GearboxPanelState | OptimisationPanelState;

/** A preset that reproduces one figure of the paper. */
export interface FigurePreset {
  /** Identifier, for `figurePreset(id)`. */
  id: string;
  /** The paper's figure it reproduces (`Fig. 6`). */
  figure: string;
  /** Title in words. */
  title: string;
  /** The panel it opens in. */
  panel: FigurePanel;
  /** What is assumed where the paper is vague, in words. */
  assumptions: string;
  /** The panel's state (its document and settings), as the page stores it: the variant of
   * `PanelState` that `panel` names. */
  state: PanelState;
}

/**
 * Every figure preset.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function figurePresets(): FigurePreset[];
/**
 * One figure preset by `id`; throws for an unknown id.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function figurePreset(id: string): FigurePreset;

// ============================================================================ work limits

/** One documented limit (docs/formats.md, "Limits"). */
export interface WorkLimit {
  /** Stable identifier, e.g. `max_periods`. */
  key: string;
  /** The document path, option or argument it bounds, e.g. `run.record_periods`. */
  field: string;
  /** The bound, in `unit`. */
  value: number;
  /** Unit of `value`: `s`, `periods`, `events`, `evaluations`; `""` for a plain count. */
  unit: string;
  /** What is bounded and why, in words. */
  text: string;
}

/** A scenario's work estimate against the one-run limit, in harmonic evaluations:
 * `work = (search_cells + segments_per_period × periods) × harmonics`. */
export interface WorkEstimate {
  /** Search segments per period, max(1, 2 × the largest harmonic order). */
  segments_per_period: number;
  /** Periods of the run, transient and recorded. */
  periods: number;
  /** Harmonics evaluated per segment (at least 1). */
  harmonics: number;
  /** Cells of the one-off sign-change search. */
  search_cells: number;
  /** The estimate, harmonic evaluations. */
  work: number;
  /** The one-run limit, harmonic evaluations. */
  limit: number;
  /** Whether the run fits (`work ≤ limit`); a scenario that does not is refused by `simulate`. */
  fits: boolean;
}

/**
 * Every documented limit (periods, events, orders, periods' length, work, steps, cells, samples).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function workLimits(): WorkLimit[];
/**
 * The work estimate of a scenario document; `fits: false` when it is over the work limit.
 * @throws {Error} with `detail: ErrorDetail` when the document is invalid for another reason.
 */
export function estimateWork(json: string): WorkEstimate;

// ============================================================================ sensitivity

/** The `sensitivity` object of an optimisation document; every field optional. */
export interface SensitivityDocument {
  /** True evaluations on a maximin Latin hypercube for the Kriging model (default 10 d, d + 3 … 300). */
  points?: number;
  /** Sobol base sample N (default 4096, 64 … 65 536); the surrogate is evaluated N (d + 2) times. */
  samples?: number;
  /** Bootstrap resamples of the 95 % intervals (default 500, 0 … 5000). */
  bootstrap?: number;
  /** Seed (default the document's `seed`). */
  seed?: number;
  /** Half-widths of the manufacturing scatter, SI (default ±2.5 % of each variable's range). */
  tolerances?: Array<{ parameter: string; plus_minus: number }>;
  /** `uniform` (default: nominal ± plus_minus) or `normal` (σ = plus_minus / 3). */
  distribution?: "uniform" | "normal";
  /** Surrogate samples of each tolerance study (default 4000). */
  tolerance_samples?: number;
  /** True evaluations confirming each tolerance study (default 8, 0 … 100). */
  confirm?: number;
  /** The best design to study, SI, one value per variable (default the best point of the design of experiments). */
  design?: number[];
}

/** `validateSensitivity`'s result: the settings with their defaults. */
export interface SensitivityValidation {
  variables: string[];
  points: number;
  samples: number;
  bootstrap: number;
  seed: number;
  /** Half-width per variable, SI (0: held at nominal). */
  plus_minus: number[];
  distribution: "uniform" | "normal";
  tolerance_samples: number;
  confirm: number;
  design: number[] | null;
  /** True gearbox evaluations of the study. */
  true_evaluations: number;
  /** Surrogate evaluations of the Sobol estimate, N (d + g + 2), g the kinds of variables when more than one. */
  surrogate_evaluations: number;
  /** The `total` that `sensitivity`'s progress counts to. */
  progress_steps: number;
  /** Idler periods of the true evaluations. */
  work: number;
  /** Their limit, idler periods. */
  work_limit: number;
}

/** A Sobol index (dimensionless) with its bootstrap interval. */
export interface SobolInterval {
  value: number;
  low: number;
  high: number;
}

/** The spread of Y_r over manufactured designs, dB. */
export interface YrSpread {
  samples: number;
  /** dB */ mean: number;
  /** dB */ std: number;
  /** 5th percentile, dB */ p05: number;
  /** 95th percentile, dB */ p95: number;
}

/** One tolerance study. */
export interface ToleranceStudy {
  name: "initial" | "best";
  /** `document`, `sensitivity.design`, `--design`, `result` or `design of experiments`. */
  source: string;
  /** Nominal design, SI. */
  x: number[];
  /** True Y_r at the nominal, dB. */
  nominal_true_db: number;
  /** Surrogate Y_r at the nominal, dB. */
  nominal_predicted_db: number;
  surrogate: YrSpread;
  /** Fraction of samples clipped to a bound. */
  clipped_fraction: number;
  /** True evaluations beside the surrogate's predictions, dB. */
  confirm: Array<{ x: number[]; true_db: number | null; predicted_db: number; error?: string }>;
  confirm_true: YrSpread | null;
  /** RMS of true − predicted, dB. */
  confirm_rmse: number | null;
}

/** `sensitivity`'s result (the same as `rattlelab sensitivity`). */
export interface SensitivityResult {
  variables: string[];
  units: string[];
  output: string;
  first_order: SobolInterval[];
  total: SobolInterval[];
  /** Group indices per kind of variable (`mass`, `backlash`, …), empty when all are of one kind. */
  groups: Array<{ kind: string; variables: string[]; first_order: SobolInterval; total: SobolInterval }>;
  level: number;
  samples: number;
  bootstrap: number;
  seed: number;
  /** Mean of Y_r over the box on the surrogate, dB. */
  mean_db: number;
  /** Standard deviation of Y_r over the box on the surrogate, dB. */
  std_db: number;
  surrogate: {
    points: number;
    failed_points: number;
    /** dB */ loo_rmse: number;
    /** dB */ data_std: number;
    length_scales: number[];
    nugget: number;
  };
  tolerances: {
    distribution: "uniform" | "normal";
    plus_minus: number[];
    designs: ToleranceStudy[];
  };
  note: string;
}

/** The sensitivity chart's data: a `SensitivityResult` or its `{ variables, first_order, total }`. */
export interface SensitivityChartData {
  variables: string[];
  first_order: SobolInterval[];
  total: SobolInterval[];
  level?: number;
}

/**
 * The `sensitivity` object of an optimisation document with its defaults and work.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function validateSensitivity(json: string): SensitivityValidation;
/**
 * Sobol indices of Y_r on a Kriging model of true evaluations, and tolerance studies; progress
 * in steps out of `validateSensitivity`'s `progress_steps`; `onProgress` returning `false` cancels
 * (throws "the sensitivity analysis was cancelled").
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function sensitivity(json: string, onProgress: ProgressCallback): SensitivityResult;
/** Draws the sensitivity chart (S_i and ST_i with whiskers). Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function drawSensitivity(canvas: CanvasElement, data: SensitivityChartData, pixelRatio?: number, opts?: ChartOptions | null): PlotFrame[];
/** The sensitivity chart as SVG text. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function sensitivitySvg(data: SensitivityChartData, width: number, height: number, opts?: ChartOptions | null): string;

// ============================================================================ periodic orbits

/** A bifurcation's kind (docs/model.md section 3). */
export type BifurcationKind = "period_doubling" | "fold" | "neimark_sacker" | "grazing" | "sticking";

/** A multiplier as `[re, im]`, dimensionless. */
export type Multiplier = [number, number];

/** A continuation document (`rattlelab continue`), SI. */
export interface ContinuationDocument {
  notes?: string;
  /** The base scenario, inline or a preset name. */
  scenario: ScenarioDocument | string;
  parameter: ParameterPath;
  /** Start value (the branch starts from the orbit there), the parameter's SI unit. */
  from: number;
  /** End value. */
  to: number;
  /** Period n of the orbit (default 1). */
  period?: number;
  /** Starting guess of the shooting at `from` (default: a simulation's final strobe state). */
  initial?: { z: number; z_dot: number };
  /** Step controls as fractions of |to − from|. */
  step?: { initial?: number; min?: number; max?: number };
  max_points?: number;
  /** Switch onto the period-2n branch at a period doubling (default true). */
  switch_branches?: boolean;
  run?: RunDocument;
}

/** `validateContinuation`'s result. */
export interface ContinuationValidation {
  parameter: ParameterPath;
  /** The parameter's SI unit. */
  unit: string;
  display: AxisDisplay;
  from: number;
  to: number;
  period: number;
  max_points: number;
  switch_branches: boolean;
  /** Initial, smallest and largest step, fractions of |to − from|. */
  step: [number, number, number];
  notes: string | null;
  base: NormalisedScenario;
}

/** One periodic orbit on a continued branch. */
export interface OrbitBranchPoint {
  /** The parameter's value, SI. */
  value: number;
  /** Gap at the strobe, m. */
  z: number;
  /** Gap rate at the strobe, m/s. */
  z_dot: number;
  impacts_per_period: number;
  /** Floquet multipliers, largest modulus first. */
  multipliers: [Multiplier, Multiplier];
  stable: boolean;
  sticks: boolean;
  /** Intensities of the orbit's impacts over nT, N·s. */
  intensities: number[];
  /** The idler's displacement at those impacts, m. */
  x: number[];
}

/** A continued branch. */
export interface OrbitBranch {
  period: number;
  /** How it started (`start at from = …`, `switched at period_doubling, value …`). */
  origin: string;
  points: OrbitBranchPoint[];
  /** Why it ended. */
  termination: string;
}

/** A located bifurcation. */
export interface OrbitBifurcation {
  kind: BifurcationKind;
  /** The parameter's value there, SI. */
  value: number;
  period: number;
  /** Index of its branch in `branches`. */
  branch: number;
  z: number;
  z_dot: number;
  multipliers: [Multiplier, Multiplier];
}

/** `continueOrbits`' result (what `rattlelab continue` prints). */
export interface OrbitContinuationResult {
  parameter: ParameterPath;
  unit: string;
  branches: OrbitBranch[];
  bifurcations: OrbitBifurcation[];
  termination: string;
  /** Map evaluations. */
  evaluations: number;
  warnings: string[];
}

/** `continueOrbits`' progress, after every point. */
export interface OrbitContinuationProgress {
  points: number;
  /** A rough fraction of the work done, 0 to 1. */
  fraction: number;
  branches: number;
}

/** The names of the continuation presets (`continue-bouncing-ball`). */
export function continuationPresetNames(): string[];
/**
 * The continuation preset's JSON text (SI, with its `notes`).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function continuationPreset(name: string): string;
/** The names of the basins presets (`basins-bouncing-ball`). */
export function basinsPresetNames(): string[];
/**
 * The basins preset's JSON text (SI, with its `notes`).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function basinsPreset(name: string): string;
/**
 * The continuation document with its defaults.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function validateContinuation(json: string): ContinuationValidation;
/**
 * Continues the document's period-n orbit over its range (pseudo-arclength), locating
 * bifurcations and switching branches at period doublings; `onProgress` returning `false`
 * cancels (throws).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function continueOrbits(json: string, onProgress: (progress: OrbitContinuationProgress) => boolean | void): OrbitContinuationResult;

/** What the orbit charts read of a continuation result (`drawBifurcation`'s `continuation`,
 * `drawMultipliers`). */
export interface ContinuedChartData {
  branches: Array<{
    period: number;
    points: Array<{ value: number; stable: boolean; intensities?: number[]; x?: number[]; multipliers?: [Multiplier, Multiplier] }>;
  }>;
  bifurcations?: Array<{ kind: BifurcationKind; value: number; period: number; branch: number; multipliers?: [Multiplier, Multiplier] }>;
}

/** `drawMultipliers`' data: a continuation result. */
export interface MultipliersChartData extends ContinuedChartData {
  /** Scenario path of the continued parameter. */
  parameter: ParameterPath;
}

/** A basins document (`rattlelab basins`), SI. */
export interface BasinsDocument {
  notes?: string;
  /** The base scenario, inline or a preset name. */
  scenario: ScenarioDocument | string;
  /** The gap axis z₀, m (default 0 to the backlash, 41 values). */
  z?: { from?: number; to?: number; steps?: number };
  /** The gap-rate axis ż₀, m/s (default ± R_d Σ H_k, 41 values). */
  z_dot?: { from?: number; to?: number; steps?: number };
  /** Periods run before the classification (default 200). */
  transient?: number;
  /** Periods recorded for it (default 2 × max_period). */
  record?: number;
  /** Largest period of the detector (default 8, at most 32). */
  max_period?: number;
  run?: RunDocument;
}

/** `validateBasins`' result: the grid with its defaults. */
export interface BasinsValidation {
  /** z₀ values, m (the columns). */
  z: number[];
  /** ż₀ values, m/s (the rows). */
  z_dot: number[];
  rows: number;
  cells: number;
  transient: number;
  record: number;
  max_period: number;
  notes: string | null;
}

/** `basinsRows`' result: the cells of rows `from_row .. to_row` packed in typed arrays. */
export interface BasinsChunk {
  from_row: number;
  to_row: number;
  /** Period n per cell, 0 when not periodic. */
  period: Uint32Array;
  impacts_per_period: Float64Array;
  /** 1 when the cell sticks. */
  sticks: Uint8Array;
  /** Cell k's strobe cycle is `cycle_offsets[k] .. cycle_offsets[k + 1]` of `z`, `z_dot`, `contact`. */
  cycle_offsets: Uint32Array;
  /** Gap at the cycle's strobes, m. */
  z: Float64Array;
  /** Gap rate at the cycle's strobes, m/s. */
  z_dot: Float64Array;
  contact: Uint8Array;
  /** Cell k's impacts are `impact_offsets[k] .. impact_offsets[k + 1]` of `intensities`. */
  impact_offsets: Uint32Array;
  /** N·s. */
  intensities: Float64Array;
}

/** One attractor of a basins grid. */
export interface BasinAttractor {
  index: number;
  period: number;
  impacts_per_period: number;
  sticks: boolean;
  /** Gap at the cycle's strobes, m. */
  z: number[];
  /** Gap rate there, m/s. */
  z_dot: number[];
  contact: boolean[];
  /** N·s. */
  intensities: number[];
  /** Cells that reach it. */
  cells: number;
  first_cell: number;
  kind: "no_impact" | "sticking" | "impacting";
}

/** `mergeBasins`' result. */
export interface BasinsResult {
  /** z₀ values, m. */
  z: number[];
  /** ż₀ values, m/s. */
  z_dot: number[];
  /** Attractor index per cell, row-major with one row per ż₀ value; `null` where no chunk held the row. */
  cells: Array<number | null>;
  attractors: BasinAttractor[];
  /** The index of the cells that are not periodic within `max_period`. */
  not_periodic_index: number;
  not_periodic_cells: number;
  transient: number;
  record: number;
  max_period: number;
  /** Cells of rows no chunk held. */
  pending_cells: number;
  complete: boolean;
}

/** `drawBasins`' data: a `BasinsResult` (or its `{ z, z_dot, cells, attractors }`). */
export interface BasinsChartData {
  z: number[];
  z_dot: number[];
  cells: Array<number | null>;
  attractors: Array<Pick<BasinAttractor, "index" | "period" | "impacts_per_period" | "sticks"> & { kind?: string }>;
}

/**
 * The basins document's grid with its defaults.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function validateBasins(json: string): BasinsValidation;
/**
 * Rows `fromRow .. toRow` (exclusive) of a basins grid, each cell run and classified;
 * `onProgress(done, total)` counts cells, `false` cancels.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function basinsRows(json: string, fromRow: number, toRow: number, onProgress: ProgressCallback): BasinsChunk;
/**
 * Assembles chunks (any order, each row at most once) into the grid's result, exact for any
 * split; missing rows are `null` cells.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function mergeBasins(json: string, chunks: BasinsChunk[]): BasinsResult;
/** Draws the Floquet multipliers of a continuation result in the complex plane. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function drawMultipliers(canvas: CanvasElement, data: MultipliersChartData, pixelRatio?: number, opts?: ChartOptions | null): PlotFrame[];
/** The multipliers chart as SVG text. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function multipliersSvg(data: MultipliersChartData, width: number, height: number, opts?: ChartOptions | null): string;
/** Draws the basins of attraction (z₀ in mm across, ż₀ in mm/s up). Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function drawBasins(canvas: CanvasElement, data: BasinsChartData, pixelRatio?: number, opts?: ChartOptions | null): PlotFrame[];
/** The basins chart as SVG text. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function basinsSvg(data: BasinsChartData, width: number, height: number, opts?: ChartOptions | null): string;
// ------------------------------------------------------------------ run-up charts

/** One idler of a run-up point as the run-up chart reads it (other fields are ignored). */
export interface RunupChartIdler {
  /** The idler's stage, 1-based. */
  stage: number;
  /** Its rattle metrics (SI): impact rate 1/s, RMS intensity N·s, dissipated power W. */
  metrics: { impact_rate_hz?: number; rms_intensity_ns?: number; dissipated_power_w?: number; [k: string]: unknown };
  /** Its level, dB (with noise constants). */
  level_db?: number | null;
}

/** `drawRunup`'s data: a run-up result's `points` (`{ rpm, speeds: [{ speed, total_db?, idlers }] }`),
 * and optionally the one working `speed` to show (else every speed). */
export interface RunupChartData {
  points: { rpm: number; speeds: { speed: number; total_db?: number | null; idlers: RunupChartIdler[] }[]; [k: string]: unknown }[];
  speed?: number | null;
  [k: string]: unknown;
}

/** The run-up chart's metrics: dissipated power (mW), impact rate (1/s), RMS intensity (N·s), level/total (dB). */
export type RunupMetric = 'power' | 'impact_rate' | 'rms_intensity' | 'level';

/** `drawCampbell`'s data: a run-up result's `campbell` object. */
export interface CampbellChartData {
  /** Engine speeds, rpm. */
  rpm: number[];
  /** Frequencies, Hz: one grid for every rpm, or one per rpm. */
  frequency_hz: number[] | number[][];
  /** One row per rpm, one amplitude per frequency, in `unit`. */
  amplitude: number[][];
  /** The amplitudes' SI unit. */
  unit?: string;
  /** `displacement` or `impacts`. */
  signal?: string;
  /** Engine orders drawn as lines f = order · rpm / 60. */
  orders?: number[];
  [k: string]: unknown;
}

/** Draws a run-up metric against engine speed: one line per idler, the per-speed totals, the
 * worst case, a legend. Frame: x engine speed (rpm), y the metric. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function drawRunup(canvas: CanvasElement, data: RunupChartData, metric: RunupMetric, pixelRatio?: number, opts?: ChartOptions | null): PlotFrame[];
/** The run-up chart as SVG text. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function runupSvg(data: RunupChartData, metric: RunupMetric, width: number, height: number, opts?: ChartOptions | null): string;
/** Draws the Campbell diagram: rpm across, Hz up, amplitude as colour (`db`: dB re the largest,
 * down to −60; `linear`: in the data's unit) with a colour bar, engine-order lines labelled.
 * Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function drawCampbell(canvas: CanvasElement, data: CampbellChartData, scale: 'db' | 'linear', pixelRatio?: number, opts?: ChartOptions | null): PlotFrame[];
/** The Campbell chart as SVG text. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function campbellSvg(data: CampbellChartData, scale: 'db' | 'linear', width: number, height: number, opts?: ChartOptions | null): string;
// ------------------------------------------------------------------ auralisation

/** One housing mode of an audio document: each impact of intensity I (N·s) rings as
 * `gain · I · e^(−ζωτ) sin(ω_d τ)`. */
export interface AudioMode {
  /** Undamped natural frequency, Hz (20 to 20 000). */
  frequency: number;
  /** Damping ratio ζ (0.0001 to 0.5). */
  damping: number;
  /** Full-scale units per N·s of impact intensity (0 to 1e6). */
  gain: number;
}

/** The audio document (docs/formats.md, "Audio document"): SI units, Hz, dB. */
export interface AudioDocument {
  notes?: string;
  /** A scenario document, or a scenario preset name (`table1`). */
  scenario: ScenarioDocument | string;
  /** Length of the sound, s (0.001 to 60, default 5). */
  seconds?: number;
  /** Housing modes (at most 16; default 1.2, 2.7 and 4.5 kHz). */
  modes?: AudioMode[];
  /** A steady tooth-mesh tone: frequency in Hz, level in dB re full scale (default −30). */
  mesh?: { frequency: number; level_db?: number };
  /** WAV sample format (default `pcm16`). */
  format?: "pcm16" | "float32";
  /** One gain to a peak or RMS target in dBFS (default the peak at −1 dBFS), or none. */
  normalise?: { to?: "peak" | "rms" | "none"; level_db?: number };
  /** Raised-cosine fade in and out, s (default 0.005). */
  fade?: number;
}

/** `renderAudio`'s result: the sound's summary (as `rattlelab audio` prints it) and its samples. */
export interface RenderedAudio {
  /** Samples per second, Hz (48000). */
  sample_rate: number;
  /** Length, s. */
  seconds: number;
  /** The WAV sample format of the document. */
  format: "pcm16" | "float32";
  /** Impacts of the recorded window that start within the sound. */
  impacts: number;
  /** Excitation periods recorded to cover the sound. */
  record_periods: number;
  /** What the normalisation matched. */
  normalised_to: "peak" | "rms" | "none";
  /** Gain applied to the raw signal (1 for `none` or silence). */
  gain: number;
  /** Peak |sample| of the raw signal, full scale. */
  raw_peak: number;
  /** RMS of the raw signal, full scale. */
  raw_rms: number;
  /** Peak |sample| of the output, full scale. */
  peak: number;
  /** RMS of the output, full scale. */
  rms: number;
  /** Output samples beyond ±1 full scale (clipped in PCM16). */
  clipped: number;
  /** The normalised samples at 48 kHz, full scale ±1 (mono): round(seconds · 48000) of them
   * (in place of the CLI summary's count `samples`). */
  samples: Float32Array;
}

/**
 * The sound of an audio document's scenario: its impacts through decaying housing modes, placed
 * at the solver's exact impact times, at 48 kHz (docs/model.md, "Auralisation").
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function renderAudio(json: string): RenderedAudio;
/**
 * The WAV file of an audio document (mono, 48 kHz, 16-bit PCM or 32-bit float): the bytes
 * `rattlelab audio` writes.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function audioWav(json: string): Uint8Array;

// ------------------------------------------------------------------ measured traces

/** The options of `harmonicsFromTrace`: the base period given (`period`, s) or from an engine
 * speed (`rpm`; one engine cycle, T = 60 · (strokes / 2) / rpm s, `strokes` 2 or 4, default 4);
 * harmonics kept when their amplitude is at least `threshold` (0 to 1, default 0.01) of the
 * largest and at least `minAmplitude` (rad/s, default 0); orders 1 to `maxOrder` (default 32). */
export interface TraceOptions {
  period?: number | null;
  rpm?: number | null;
  strokes?: number | null;
  threshold?: number | null;
  minAmplitude?: number | null;
  maxOrder?: number | null;
}

/** One harmonic of a trace, as a scenario's `excitation.harmonics[k]`: Ω = H sin(2πk t / T + φ). */
export interface TraceHarmonic {
  order: number;
  /** rad/s */
  amplitude: number;
  /** rad, in (−π, π], relative to t = 0 of the trace. */
  phase: number;
}

/** `harmonicsFromTrace`'s result: `rattlelab excitation`'s JSON and the series to plot. */
export interface TraceHarmonics {
  /** Base period T, s. */
  period: number;
  /** Mean angular velocity over the whole periods analysed, rad/s (not part of the excitation). */
  mean_rad_per_s: number;
  /** The kept harmonics, by order: paste into `excitation.harmonics` with `excitation.period`. */
  harmonics: TraceHarmonic[];
  /** RMS of trace − reconstruction over the trace's samples, rad/s. */
  residual_rms: number;
  /** `residual_rms` over the samples' RMS about the mean. */
  residual_fraction: number;
  /** Whole periods analysed (from the first sample). */
  periods_used: number;
  /** Samples of the trace. */
  samples: number;
  /** Largest order analysed (`maxOrder`, or less when the samples cannot resolve it). */
  max_order: number;
  /** Which column was read. */
  input: "omega" | "angle";
  /** Sample times, s. */
  t: Float64Array;
  /** The trace's angular velocity at `t`, rad/s (an angle trace's spline slope). */
  omega: Float64Array;
  /** Mean + kept harmonics at `t`, rad/s. */
  reconstruction: Float64Array;
}

/**
 * The harmonics of a measured input-shaft trace (CSV with a header: `t_s` and `omega_rad_per_s`
 * or `angle_rad`, other columns ignored; unevenly sampled allowed). A CSV error's message begins
 * with its line and column (`line 12, column omega_rad_per_s …`, also `detail.path`).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function harmonicsFromTrace(csvText: string, options: TraceOptions): TraceHarmonics;
/** Draws a `harmonicsFromTrace` result: the trace and its reconstruction against time (ms,
 * rad/s). Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function drawTrace(canvas: CanvasElement, trace: TraceHarmonics, pixelRatio?: number, opts?: ChartOptions | null): PlotFrame[];
/** The trace chart as SVG text. Throws without a document.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function traceSvg(trace: TraceHarmonics, width: number, height: number, opts?: ChartOptions | null): string;

// ------------------------------------------------------------------ run-up

/** One node of an order's amplitude table: rpm and the amplitude there (one kind for all nodes). */
export interface RunupTableNode {
  /** Engine speed, rpm (nodes in increasing rpm). */
  rpm: number;
  /** rad/s. */
  amplitude?: number;
  /** % of the mean angular speed 2π·rpm/60. */
  amplitude_percent?: number;
}

/** One engine order of a run-up: one of `amplitude`, `amplitude_percent` or `table`. */
export interface RunupOrderDocument {
  /** Per crankshaft revolution (multiples of 0.5 for four strokes). */
  order: number;
  /** Constant amplitude, rad/s. */
  amplitude?: number;
  /** Constant amplitude, % of the mean speed at each rpm. */
  amplitude_percent?: number;
  /** Amplitude against rpm: linear between the nodes, the end values outside. */
  table?: RunupTableNode[];
  /** rad (default 0). */
  phase?: number;
}

/** A run-up document (`rattlelab runup`), SI and rpm. */
export interface RunupDocument {
  notes?: string;
  /** The gearbox, inline or a gearbox preset name (or give `scenario`). */
  gearbox?: GearboxDocument | string;
  /** One pair instead, inline or a scenario preset name. */
  scenario?: ScenarioDocument | string;
  /** The engine form without `rpm` (the run-up sets it). */
  engine: { cylinders: number; strokes?: 2 | 4; orders: RunupOrderDocument[] };
  /** Engine speeds, rpm: `steps` values from `from` to `to`. */
  rpm: { from: number; to: number; steps: number };
  /** Working speeds to run, 1-based (default all; gearbox only). */
  speeds?: number[];
  run?: RunDocument;
  campbell?: {
    /** Default `displacement` (m); `impacts` is Σ I_k δ(t − t_k) (N). */
    signal?: "displacement" | "impacts";
    /** Default: the loudest idler (dissipated power) at each rpm. */
    idler?: { speed: number; stage: number };
    samples_per_period?: number;
    /** Hz (default 2 × the highest order's frequency at the highest rpm). */
    max_frequency_hz?: number;
    /** Grid frequencies from 0 to max_frequency_hz (default 256). */
    bins?: number;
  };
}

/** `validateRunup`'s result. */
export interface RunupValidation {
  /** Engine speeds, rpm. */
  rpm: number[];
  /** Working speeds run, 1-based (empty for one pair). */
  speeds: number[];
  /** Stages of the gearbox (0 for one pair). */
  stages: number;
  /** Engine orders per revolution. */
  orders: number[];
  campbell: {
    signal: "displacement" | "impacts";
    /** `[speed, stage]`, or null: the loudest at each rpm. */
    idler: [number, number] | null;
    samples_per_period: number;
    max_frequency_hz: number;
    bins: number;
  };
  /** Simulations per rpm (the Campbell run included). */
  runs_per_rpm: number;
  notes: string | null;
}

/** One idler at one rpm (stage 0, name `pair`: the single pair of a scenario run-up). */
export interface RunupIdler {
  stage: number;
  name: string;
  metrics: Metrics;
  /** Level of paper (11), dB (gearbox only). */
  level_db?: number;
  /** Motion period n, null when not periodic. */
  period: number | null;
}

/** The results at one rpm. */
export interface RunupPoint {
  /** rpm. */
  rpm: number;
  /** Base period 60·(strokes/2)/rpm, s. */
  period_s: number;
  /** Per working speed run (speed 0: one pair); `total_db` of paper (13), gearbox only. */
  speeds: Array<{ speed: number; total_db?: number; idlers: RunupIdler[] }>;
  /** The idler of largest dissipated power (W), and the largest per-speed total (dB) with its speed. */
  worst: { speed: number; stage: number; dissipated_power_w: number; total_db?: number; total_speed?: number };
}

/** One element of `runupPoints`' result. */
export interface RunupPointResult {
  /** Index of the rpm in `validateRunup(json).rpm`. */
  index: number;
  point: RunupPoint;
  /** The Campbell row of that rpm: idler, analysed periods, amplitudes on the grid. */
  campbell: { speed: number; stage: number; periods: number; amplitude: number[] };
}

/** `mergeRunup`'s result (`rattlelab runup`'s JSON). */
export interface RunupResult {
  rpm: number[];
  points: RunupPoint[];
  campbell: {
    rpm: number[];
    /** The common grid, Hz. */
    frequency_hz: number[];
    /** One row per rpm, one value per frequency, in `unit`. */
    amplitude: number[][];
    /** `[speed, stage]` of each row. */
    idlers: Array<[number, number]>;
    signal: "displacement" | "impacts";
    unit: "m" | "N";
    /** `none, peak hold onto the grid` (native lines at k/D, the largest within half a step). */
    window: string;
    /** Engine orders per revolution: lines f = order·rpm/60, Hz. */
    orders: number[];
  };
}

/** The names of the run-up presets (`runup-table2`). */
export function runupPresetNames(): string[];
/**
 * The run-up preset's JSON text (with its `notes`).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function runupPreset(name: string): string;
/**
 * The run-up document's rpm values and settings; errors name the field.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function validateRunup(json: string): RunupValidation;
/**
 * The rpm indices `from .. to` (exclusive) of a run-up: every idler of every speed run at each;
 * `onProgress(done, total)` counts rpm values, `false` cancels (throws).
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function runupPoints(json: string, from: number, to: number, onProgress: ProgressCallback): RunupPointResult[];
/**
 * Assembles `runupPoints` chunks (any split, any order, each rpm index once) into the run-up's
 * result, identical to one run.
 * @throws {Error} with `detail: ErrorDetail` when it fails (see `ErrorDetail`).
 */
export function mergeRunup(json: string, chunks: RunupPointResult[][]): RunupResult;
