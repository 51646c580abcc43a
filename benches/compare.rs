//! Speed and impact-time accuracy of the event-driven solver against the paper's fixed-step
//! method (`baseline/fixed_step.rs`), plus an independent check of the solver's own impact times.
//!
//! `cargo bench -p rattlelab-bench --bench compare` prints a summary and writes the numbers as
//! JSON to `target/bench-results/compare.json` (or to the path in
//! `BENCH_RESULTS_DIR`/compare.json), which `scripts/bench.sh` turns into the BENCHMARKS.md table.
//!
//! What it measures:
//! 1. Speed: periods per second of both methods on the Table 1 preset (300 periods) and on the
//!    chaotic Fig. 14 scenario (H = 1.5 rad/s, F = 0.05 N, j = 0.25 mm, m = 0.35 kg, 300
//!    periods), timed with the same wall clock in the same process; the best (and the median)
//!    of repeated runs. The solver's rows are the event search alone
//!    (`simulate_without_replay`: every period computed, as the fixed step computes every
//!    step); the preset with replay is timed besides. The solver is also timed on 10,000
//!    periods, and with JSON parsing and the report's
//!    serialisation (what the wasm `simulate(json)` export does), the same way
//!    `benches/wasm_node.mjs` times the wasm build.
//! 2. Accuracy of the fixed-step method: its impact times over the first three periods from rest
//!    against the solver's, matched one by one, at steps 1e-5 … 1e-8 s. Their differences shrink
//!    in proportion to the step (first-order convergence towards the solver's times); each
//!    step size is also timed on those three periods (best of three runs).
//! 3. Accuracy of the solver itself, independently of any integrator: impacts with a closed
//!    form. The flight from `(z₀, ż₀)` is `z(t) = z₀ + ż₀t − (F/m)t²/2 − (y(t) − y(0) − ẏ(0)t)`,
//!    so choosing an impact time `t*`, a flank and `z₀` fixes `ż₀` such that the gap reaches
//!    the flank exactly at `t*`. Cases whose gap leaves the backlash earlier are rejected by a
//!    rigorous grid check (grid sag `M h²/8` far below the required margin); the solver's first
//!    impact must be at `t*` on that flank.

#[path = "baseline/mod.rs"]
mod baseline;

use baseline::{fixed_step, matching, scenarios};
use rattlelab::report::SimulationReport;
use rattlelab::solver::{simulate_without_replay, Options};
use rattlelab::Scenario;
use serde_json::{json, Value};
use std::f64::consts::TAU;
use std::hint::black_box;
use std::time::Instant;

/// Periods per second of `run` on a scenario of `periods` periods, timing single runs for at
/// least `min_secs` in all and at least `min_runs` runs: `(best, median)` over the runs. The
/// best run is the one least disturbed by other work on the machine.
fn periods_per_second(
    periods: u64,
    min_runs: usize,
    min_secs: f64,
    mut run: impl FnMut(),
) -> (f64, f64) {
    run(); // warm-up
    let start = Instant::now();
    let mut rates = Vec::new();
    while rates.len() < min_runs || start.elapsed().as_secs_f64() < min_secs {
        let t0 = Instant::now();
        run();
        rates.push(periods as f64 / t0.elapsed().as_secs_f64());
    }
    rates.sort_by(f64::total_cmp);
    (rates[rates.len() - 1], rates[rates.len() / 2])
}

/// SplitMix64: a seeded generator for the closed-form cases (no dependency, reproducible).
struct SplitMix(u64);

impl SplitMix {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Closed-form impact cases (module docs, item 3): the largest and median |Δt| in s over
/// `cases` accepted cases, and how many were tried.
fn closed_form_check(cases: usize) -> Value {
    let base = scenarios::table1();
    let rd = base.pair().driver_radius();
    let period = base.excitation().period();
    let h = &base.excitation().harmonics()[0];
    let omega = f64::from(h.order) * TAU / period;
    assert_eq!(
        base.excitation().harmonics().len(),
        1,
        "the closed-form cases assume Table 1's single harmonic"
    );
    let j = base.pair().backlash();
    let a = base.pair().drag_force() / base.pair().mass();
    let y = |t: f64| -rd * h.amplitude / omega * (omega * t + h.phase).cos();
    let yd = |t: f64| rd * h.amplitude * (omega * t + h.phase).sin();
    let bound = a + rd * h.amplitude * omega; // |z̈| ≤ F/m + R_d H ω
    let mut rng = SplitMix(1729);
    let mut errors = Vec::new();
    let mut tried = 0u64;
    let mut wrong = 0usize;
    while errors.len() < cases {
        tried += 1;
        let t_star = period * (0.02 + 0.3 * rng.next_f64());
        let flank = u8::from(rng.next_f64() < 0.5);
        let target = if flank == 0 { 0.0 } else { j };
        let z0 = j * (0.1 + 0.8 * rng.next_f64());
        let zd0 = (target - z0 + 0.5 * a * t_star * t_star + y(t_star) - y(0.0)) / t_star + yd(0.0);
        let z = |t: f64| z0 + zd0 * t - 0.5 * a * t * t - (y(t) - y(0.0) - yd(0.0) * t);
        let zd = |t: f64| zd0 - a * t - (yd(t) - yd(0.0));
        // Approach at a clear speed, and stay inside the backlash (with margin) until near t*.
        let u = zd(t_star);
        if (flank == 0 && u > -1e-3) || (flank == 1 && u < 1e-3) {
            continue;
        }
        let n = 20_000;
        let step = t_star / f64::from(n);
        let margin = 1e-8; // ≫ bound · step² / 8 ≈ 2e-11 m
        let last_check = t_star - 2.0 * margin / u.abs();
        let inside = (1..n).all(|i| {
            let t = f64::from(i) * step;
            t > last_check || (z(t) > margin && z(t) < j - margin)
        });
        debug_assert!(bound * step * step / 8.0 < 0.01 * margin);
        if !inside {
            continue;
        }
        let s = scenarios::table1_from_state(1, z0, zd0);
        let sim = rattlelab::simulate(&s).expect("a closed-form case runs");
        match sim.impacts.first() {
            Some(i) if i.flank == flank => errors.push((i.t - t_star).abs()),
            _ => wrong += 1,
        }
        if wrong > 0 && errors.is_empty() && tried > 100_000 {
            break;
        }
    }
    errors.sort_by(f64::total_cmp);
    json!({
        "cases": errors.len(),
        "tried": tried,
        "wrong_first_impact": wrong,
        "max_abs_dt_s": errors.last().copied().unwrap_or(f64::NAN),
        "median_abs_dt_s": errors.get(errors.len() / 2).copied().unwrap_or(f64::NAN),
        "period_s": period,
    })
}

fn errors_json(e: &matching::TimeErrors) -> Value {
    json!({
        "reference_impacts": e.reference,
        "compared_impacts": e.compared,
        "matched": e.matched,
        "max_abs_dt_s": e.max_abs,
        "median_abs_dt_s": e.median_abs,
    })
}

fn main() {
    // Criterion-style arguments (`--bench`) are passed by `cargo bench`; there are none to read.
    let preset: Scenario = scenarios::table1();
    let n_preset = scenarios::periods(&preset);

    // 1. Speed on the preset: the event search alone (no replay of exactly repeating periods,
    // which the fixed step cannot exploit), like for like.
    let search = |s: &Scenario| {
        simulate_without_replay(black_box(s), Options::default(), &mut |_, _| true)
            .expect("the benchmark scenario runs")
    };
    let (ours, ours_median) = periods_per_second(n_preset, 50, 2.0, || {
        black_box(search(&preset));
    });
    let (ours_replay, _) = periods_per_second(n_preset, 50, 1.0, || {
        black_box(rattlelab::simulate(black_box(&preset)).expect("preset runs"));
    });
    // What the wasm `simulate(json)` export does: parse, run, serialise the report.
    let json = rattlelab::scenario::preset("table1").expect("the table1 preset exists");
    let (ours_json, ours_json_median) = periods_per_second(n_preset, 50, 2.0, || {
        let s = Scenario::from_json(black_box(json)).expect("the preset validates");
        let sim = rattlelab::simulate(&s).expect("preset runs");
        black_box(serde_json::to_string(&SimulationReport::of(&sim, &s)).expect("serialises"));
    });
    let long = scenarios::table1_periods(9_999, 1);
    let (ours_long, ours_long_median) =
        periods_per_second(scenarios::periods(&long), 10, 2.0, || {
            black_box(search(&long));
        });
    let (fixed, fixed_median) = periods_per_second(n_preset, 5, 0.0, || {
        black_box(fixed_step::simulate(black_box(&preset), 1e-6));
    });
    // The chaotic Fig. 14 scenario: never replays.
    let fig14 = scenarios::fig14();
    let n_fig14 = scenarios::periods(&fig14);
    let (ours_fig14, ours_fig14_median) = periods_per_second(n_fig14, 50, 2.0, || {
        black_box(search(&fig14));
    });
    let (fixed_fig14, fixed_fig14_median) = periods_per_second(n_fig14, 5, 0.0, || {
        black_box(fixed_step::simulate(black_box(&fig14), 1e-6));
    });
    let fig14_sim = search(&fig14);
    let fig14_fixed = fixed_step::simulate(&fig14, 1e-6);
    // Impacts a recorded period (both lists hold the recorded window only).
    let rec_fig14 = f64::from(fig14.run().record_periods);
    let sim = rattlelab::simulate(&preset).expect("preset runs");
    let fs = fixed_step::simulate(&preset, 1e-6);
    let recorded = matching::compare(&sim.impacts, &fs.impacts);
    println!(
        "speed, Table 1 preset ({n_preset} periods): event-driven {ours:.0} periods/s, \
         fixed step 1e-6 s {fixed:.1} periods/s, ratio {:.0}x",
        ours / fixed
    );
    println!("speed, Table 1 preset with replay: {ours_replay:.0} periods/s");
    println!("speed, 10,000 periods: event-driven {ours_long:.0} periods/s");
    println!(
        "speed, chaotic Fig. 14 ({n_fig14} periods): event-driven {ours_fig14:.0} periods/s, \
         fixed step 1e-6 s {fixed_fig14:.1} periods/s, ratio {:.0}x; impacts a recorded period \
         {:.2} (solver) vs {:.2} (fixed step)",
        ours_fig14 / fixed_fig14,
        fig14_sim.impacts.len() as f64 / rec_fig14,
        fig14_fixed.impacts.len() as f64 / rec_fig14
    );
    println!(
        "preset recorded window: {} impacts (solver) vs {} (fixed step), {} matched, \
         max |dt| {:.3e} s",
        recorded.reference, recorded.compared, recorded.matched, recorded.max_abs
    );

    // 2. Fixed-step impact-time errors over the first three periods, against the solver.
    let short = scenarios::table1_periods(0, 3);
    let reference = rattlelab::simulate(&short).expect("short run");
    let mut convergence = Vec::new();
    for dt in [1e-5, 1e-6, 1e-7, 1e-8] {
        let run = fixed_step::simulate(&short, dt);
        let (rate, _) = periods_per_second(scenarios::periods(&short), 3, 0.0, || {
            black_box(fixed_step::simulate(black_box(&short), dt));
        });
        let e = matching::compare(&reference.impacts, &run.impacts);
        println!(
            "fixed step {dt:.0e} s, first 3 periods: {}/{} impacts matched (it found {}), \
             max |dt| {:.3e} s, median {:.3e} s, {rate:.1} periods/s",
            e.matched, e.reference, e.compared, e.max_abs, e.median_abs
        );
        let mut v = errors_json(&e);
        v["dt_s"] = json!(dt);
        v["periods_per_s"] = json!(rate);
        convergence.push(v);
    }

    // 3. The solver against closed-form impact times.
    let closed = closed_form_check(200);
    println!(
        "solver vs closed form: {} cases, max |dt| {:.3e} s, median {:.3e} s, {} wrong",
        closed["cases"],
        closed["max_abs_dt_s"].as_f64().unwrap_or(f64::NAN),
        closed["median_abs_dt_s"].as_f64().unwrap_or(f64::NAN),
        closed["wrong_first_impact"]
    );

    let out = json!({
        "scenario": "table1 preset",
        "periods": n_preset,
        "ours_periods_per_s": ours,
        "ours_median_periods_per_s": ours_median,
        "ours_json_periods_per_s": ours_json,
        "ours_json_median_periods_per_s": ours_json_median,
        "ours_long_periods_per_s": ours_long,
        "ours_long_median_periods_per_s": ours_long_median,
        "long_periods": scenarios::periods(&long),
        "fixed_step_dt_s": 1e-6,
        "fixed_step_periods_per_s": fixed,
        "fixed_step_median_periods_per_s": fixed_median,
        "speed_ratio": ours / fixed,
        "ours_with_replay_periods_per_s": ours_replay,
        "fig14": {
            "periods": n_fig14,
            "ours_periods_per_s": ours_fig14,
            "ours_median_periods_per_s": ours_fig14_median,
            "fixed_step_periods_per_s": fixed_fig14,
            "fixed_step_median_periods_per_s": fixed_fig14_median,
            "speed_ratio": ours_fig14 / fixed_fig14,
            "solver_impacts_per_period": fig14_sim.impacts.len() as f64 / rec_fig14,
            "fixed_step_impacts_per_period": fig14_fixed.impacts.len() as f64 / rec_fig14,
        },
        "preset_window": errors_json(&recorded),
        "fixed_step_convergence_first_3_periods": convergence,
        "solver_closed_form": closed,
    });
    let dir = std::env::var("BENCH_RESULTS_DIR").unwrap_or_else(|_| {
        // The workspace root's target/ (this crate lives in benches/).
        concat!(env!("CARGO_MANIFEST_DIR"), "/../target/bench-results").to_string()
    });
    std::fs::create_dir_all(&dir).expect("results directory can be created");
    let path = format!("{dir}/compare.json");
    std::fs::write(
        &path,
        serde_json::to_string_pretty(&out).expect("serialises"),
    )
    .expect("results can be written");
    println!("wrote {path}");
}
