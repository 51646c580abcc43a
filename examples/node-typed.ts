// The rattlelab package from TypeScript: every result is typed by the package's rattlelab.d.ts
// (field names as the wasm core serialises them, units in the doc comments).
//
//   bash scripts/build-web.sh                # builds pkg/node
//   cd examples && npm ci                    # rattlelab (file:../pkg/node), typescript
//   npm run typecheck                        # tsc --strict --noEmit
//   npm run typed                            # compiles to examples/build/ and runs it
//
// Prints, for the Table 1 preset: the motion type, a check of the impact law on every impact, the
// dominant lines of the displacement spectrum in orders of the base frequency 1/T; the Table 2
// gearbox's per-speed totals; and three values of the backlash sweep. All values SI (s, m, N·s)
// unless a label says otherwise.
import {
  gearbox,
  gearboxPreset,
  motionType,
  preset,
  simulate,
  spectrum,
  sweepPoints,
  sweepPreset,
  validateScenario,
  validateSweep,
  type GearboxNoise,
  type Impact,
  type MotionType,
  type NormalisedScenario,
  type SimulationReport,
  type Spectrum,
  type SweepDocument,
  type SweepPointColumns,
} from 'rattlelab';

const json: string = preset('table1');
const scenario: NormalisedScenario = validateScenario(json);
const { mass, restitution } = scenario.pair;
const period: number = scenario.excitation.period; // s
console.log(
  `scenario: preset table1 (m = ${mass.toFixed(4)} kg, r = ${restitution}, T = ${(period * 1e3).toFixed(1)} ms)`,
);

const motion: MotionType = motionType(json);
const [flank0, flank1] = motion.impacts_per_period_by_flank;
console.log(
  `motion: ${motion.class}, ${motion.period === null ? 'not periodic' : `period ${motion.period}`}, ` +
    `${motion.impacts_per_period.toFixed(3)} impacts per period (flank 0 / 1: ${flank0.toFixed(3)} / ${flank1.toFixed(3)})`,
);
console.log(
  `lyapunov: ${motion.lyapunov_per_second === null ? 'superstable (-inf)' : `${motion.lyapunov_per_second.toFixed(3)} 1/s`}`,
);

// Newton's impact law with restitution r: the gap rate jumps from ż⁻ to −r ż⁻, so the idler's
// momentum changes by I = m(ẋ⁺ − ẋ⁻) = −m(1 + r) ż⁻, with ż⁻ = `relative_speed`.
const report: SimulationReport = simulate(json);
const predicted = (i: Impact): number => -mass * (1 + restitution) * i.relative_speed;
let worst = 0;
for (const i of report.impacts) {
  worst = Math.max(worst, Math.abs(i.intensity - predicted(i)) / Math.abs(i.intensity));
}
console.log(
  `impact law I = -m(1 + r) (x' - y'): worst relative error ${worst.toExponential(2)} over ${report.impacts.length} impacts`,
);
console.log(`largest |I|: ${report.summary.max_abs_intensity.toExponential(4)} N·s`);

const spec: Spectrum = spectrum(json, 'displacement', null, 256, 4);
console.log(`spectrum (${spec.signal}, ${spec.unit}): base line 1/T = ${(1 / period).toFixed(3)} Hz, resolution ${spec.resolutionHz.toFixed(4)} Hz`);
for (const p of spec.peaks) {
  console.log(
    `  line ${p.frequency_hz.toFixed(3)} Hz  order ${(p.frequency_hz * period).toFixed(3)}  amplitude ${p.amplitude.toExponential(3)} ${spec.unit}`,
  );
}

const box: GearboxNoise = gearbox(gearboxPreset('table2-gearbox'));
console.log(`gearbox table2-gearbox: worst ${box.worst_db.toFixed(2)} dB in speed ${box.worst_speed} (${box.simulations} idler simulations)`);
for (const s of box.speeds) {
  const loudest = s.idlers.find((i) => i.stage === s.dominant_stage);
  console.log(
    `  speed ${s.speed}: total ${s.total_db.toFixed(2)} dB, ${s.idlers.length} idlers, loudest ${loudest?.name ?? '?'} ${loudest?.level_db.toFixed(2) ?? '?'} dB`,
  );
}

// A document is typed too: take the backlash sweep preset and keep three values.
const sweep: SweepDocument = { ...(JSON.parse(sweepPreset('sweep-backlash')) as SweepDocument), steps: 3 };
const sweepJson = JSON.stringify(sweep);
const axis = validateSweep(sweepJson);
// The points come as typed columns: point k's impacts are impact_offsets[k] .. impact_offsets[k + 1].
const points: SweepPointColumns = sweepPoints(sweepJson, 0, 3);
console.log(`sweep ${axis.parameter} (${axis.display.label}, ${axis.display.unit}):`);
for (let k = 0; k < points.count; k++) {
  const intensity = points.intensity.subarray(points.impact_offsets[k], points.impact_offsets[k + 1]);
  const largest = intensity.reduce((a, b) => Math.max(a, Math.abs(b)), 0);
  const value = points.value[k] ?? Number.NaN;
  const motion = points.motion.classes[points.motion.class[k] ?? 0];
  console.log(
    `  ${(value * axis.display.scale).toFixed(4)} ${axis.display.unit}: ${motion}, ` +
      `${intensity.length} impacts, largest |I| ${largest.toExponential(3)} N·s`,
  );
}
