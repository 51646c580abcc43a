//! Fuzzing the solver and the jobs built on it with random VALID inputs across the accepted
//! ranges of docs/formats.md (log-uniform over many decades for the positive quantities, the
//! ends of the closed ranges included): one run (`simulate`, with dense output), a short sweep
//! and regime map, a gearbox of a few stages, the spectrum's arguments, and a small
//! optimisation. Each must finish with a result or a named error (a spent event budget names
//! `run.max_events`), and a result must hold:
//!
//! - only finite numbers (every number of the serialised output, found by walking it, so a NaN
//!   that JSON would print as `null` is caught); the threshold ratio Γ may be +∞ only without
//!   drag (docs/formats.md);
//! - impacts per period ≥ 0 and equal to the listed impacts over the recorded periods, split
//!   over the flanks; |I| ≥ 0 with the flank's sign, and I = −m(1 + r)·u (Newton's law with the
//!   approach speed u); X − y(t) = 0 or j at an impact;
//! - times that increase and lie in the recorded window; sticks that start before they end;
//! - the idler inside the backlash, 0 ≤ z ≤ j (|z − j/2| ≤ j/2), at every strobe point and along
//!   the dense output, within the rounding of z = x − y: 1e-9·j + 1e-13·max|y|;
//! - the work bounded by the budget: at most `run.max_events` events.
//!
//! Every generated run is bounded (at most 7 periods, at most 20 000 events) so that the suite
//! cannot hang in CI; extreme periods and orders, the known hangs of issue 11 item 2, have their
//! own generator, ignored until that item's branch is merged. No test measures time.
//!
//! Deterministic: a fixed seed and no persistence files (`tests/common/fuzz.rs`);
//! `PROPTEST_CASES=N` runs a longer campaign, `PROPTEST_RNG_SEED=S` another sequence, and
//! `FUZZ_TRACE=1` prints every scenario before it runs (the last one printed is the one that
//! hangs, e.g. with `-- --ignored extreme`).

#[path = "common/fuzz.rs"]
mod fuzz;

use proptest::prelude::*;
use rattlelab::analysis::spectrum::{spectrum, Signal};
use rattlelab::analysis::sweep::{run_map, run_sweep, threshold_ratio, MapFile, SweepFile};
use rattlelab::doc::parse_file;
use rattlelab::error::Error;
use rattlelab::model::gearbox::Gearbox;
use rattlelab::noise::gearbox::evaluate;
use rattlelab::optim::gearbox::{run_comparison, OptimizeFile};
use rattlelab::report::SimulationReport;
use rattlelab::solver::{simulate_with, Options, Simulation};
use rattlelab::Scenario;
use serde_json::{json, Value};
use std::collections::BTreeSet;
use std::f64::consts::TAU;
use std::sync::OnceLock;

fn fields(kind: &'static str) -> &'static BTreeSet<String> {
    static F: OnceLock<Vec<(&'static str, BTreeSet<String>)>> = OnceLock::new();
    let all = F.get_or_init(|| {
        ["scenario", "sweep", "map", "gearbox", "optimization"]
            .into_iter()
            .map(|k| (k, fuzz::format_fields(fuzz::sections(k))))
            .collect()
    });
    &all.iter().find(|(k, _)| *k == kind).expect("kind").1
}

// ---------------------------------------------------------------------------------------------
// Generators of valid documents.

/// Log-uniform in [lo, hi].
fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..=hi.ln()).prop_map(f64::exp)
}

/// A positive quantity: log-uniform over `lo..hi`, or one of its ends.
fn positive(lo: f64, hi: f64) -> BoxedStrategy<f64> {
    prop_oneof![6 => log_uniform(lo, hi), 1 => Just(lo), 1 => Just(hi)].boxed()
}

/// A quantity ≥ 0: as [`positive`], or exactly 0.
fn non_negative(lo: f64, hi: f64) -> BoxedStrategy<f64> {
    prop_oneof![4 => positive(lo, hi), 1 => Just(0.0)].boxed()
}

/// The ranges a generator draws from: the bounded ones every CI run uses, and the extreme
/// periods and orders of issue 11 item 2.
#[derive(Debug, Clone, Copy)]
struct Ranges {
    period: (f64, f64),
    max_order: u32,
}

const BOUNDED: Ranges = Ranges {
    period: (1e-4, 10.0),
    max_order: 64,
};

const EXTREME: Ranges = Ranges {
    period: (1e-300, 1e300),
    max_order: 1_000_000,
};

/// The edges of the accepted ranges (docs/formats.md "Limits": period 1e-6 … 1e6 s, order ≤
/// 100 000): these mostly validate, so they run.
const EDGE: Ranges = Ranges {
    period: (1e-6, 1e6),
    max_order: 100_000,
};

fn harmonic(r: Ranges) -> impl Strategy<Value = Value> {
    (
        prop_oneof![3 => 1u32..=8, 1 => 1..=r.max_order, 1 => Just(r.max_order)],
        non_negative(1e-3, 1e3),
        prop_oneof![3 => -TAU..TAU, 1 => -1e6f64..1e6],
    )
        .prop_map(|(n, a, p)| json!({ "order": n, "amplitude": a, "phase": p }))
}

/// A valid pair: every quantity over its accepted range (many decades of the positive ones).
fn pair() -> impl Strategy<Value = Value> {
    (
        positive(1e-5, 10.0),
        positive(1e-4, 1e3),
        positive(1e-8, 1e-2),
        prop_oneof![3 => 0.0f64..=1.0, 1 => Just(0.0), 1 => Just(1.0)],
        non_negative(1e-4, 1e3),
    )
        .prop_map(|(rd, m, j, r, f)| {
            json!({ "driver_radius": rd, "mass": m, "backlash": j, "restitution": r,
                    "drag_force": f })
        })
}

/// Bounded run settings: few periods, a small event budget, any chatter speed (0 included, with
/// r = 0 then: see `scenario_doc`),
/// an optional initial state anywhere in the gap (`frac` of the backlash, a rate of either sign
/// where allowed).
fn run(initial: bool) -> impl Strategy<Value = Value> {
    (
        0u32..=3,
        1u32..=4,
        1u64..=20_000,
        prop_oneof![2 => Just(None), 1 => Just(Some(0.0)), 1 => log_uniform(1e-9, 10.0).prop_map(Some)],
        prop_oneof![2 => Just(None), 1 => (prop_oneof![Just(0.0), Just(1.0), 0.0f64..1.0], -1e-2f64..1e-2).prop_map(Some)],
    )
        .prop_map(move |(tr, rec, budget, vc, init)| {
            let mut run = json!({ "transient_periods": tr, "record_periods": rec, "max_events": budget });
            if let Some(v) = vc {
                run["chatter_speed"] = json!(v);
            }
            if let (true, Some(i)) = (initial, init) {
                run["initial"] = json!({ "frac": i.0, "z_dot": i.1 });
            }
            run
        })
}

/// A valid scenario document: `run.initial` as a fraction of the backlash is resolved here.
fn scenario_doc(r: Ranges) -> impl Strategy<Value = Value> {
    (
        pair(),
        positive(r.period.0, r.period.1),
        prop::collection::vec(harmonic(r), 0..4),
        run(true),
    )
        .prop_map(|(mut pair, period, harmonics, mut run)| {
            // A chatter speed of 0 is accepted only where the rebounds end by themselves
            // (restitution 0 or 1; docs/model.md): keep the case, with r = 0.
            // The default is 1e-3 · R_d · Σ H_k: 0 too without excitation amplitude.
            let r = pair["restitution"].as_f64().expect("restitution");
            let sum_h: f64 = harmonics
                .iter()
                .map(|h| h["amplitude"].as_f64().expect("H"))
                .sum();
            let vc = run.get("chatter_speed").map_or_else(
                || 1e-3 * pair["driver_radius"].as_f64().expect("R_d") * sum_h,
                |v| v.as_f64().expect("v_c"),
            );
            if vc == 0.0 && r > 0.0 && r < 1.0 {
                pair["restitution"] = json!(0.0);
            }
            if let Some(init) = run.get("initial").cloned() {
                let j = pair["backlash"].as_f64().expect("backlash");
                let frac = init["frac"].as_f64().expect("frac");
                let z = if frac >= 1.0 { j } else { frac * j };
                let mut z_dot = init["z_dot"].as_f64().expect("rate");
                if z == 0.0 {
                    z_dot = z_dot.abs();
                } else if z == j {
                    z_dot = -z_dot.abs();
                }
                run["initial"] = json!({ "z": z, "z_dot": z_dot });
            }
            json!({ "pair": pair,
                    "excitation": { "period": period, "harmonics": harmonics },
                    "run": run })
        })
}

fn scenario(r: Ranges) -> impl Strategy<Value = Scenario> {
    scenario_doc(r).prop_map(|d| {
        Scenario::from_json(&d.to_string())
            .unwrap_or_else(|e| panic!("a generated scenario is valid: {e}\n{d}"))
    })
}

// ---------------------------------------------------------------------------------------------
// The invariants of a run.

/// Rounding bound of the gap z = x − y, m: relative to the backlash and to the largest tooth
/// displacement R_d Σ H_k/ω_k that z is computed against.
fn z_tolerance(s: &Scenario) -> f64 {
    let ex = s.excitation();
    let y_max: f64 = (0..ex.harmonics().len())
        .map(|k| s.pair().driver_radius() * ex.harmonics()[k].amplitude / ex.omega(k))
        .sum();
    1e-9 * s.pair().backlash() + 1e-13 * y_max
}

/// Driver tooth displacement y(t) from the direct formula −R_d Σ (H/ω) cos(ωt + φ), m.
fn naive_y(s: &Scenario, t: f64) -> f64 {
    let ex = s.excitation();
    (0..ex.harmonics().len())
        .map(|k| {
            let (h, w) = (&ex.harmonics()[k], ex.omega(k));
            -s.pair().driver_radius() * h.amplitude / w * (w * t + h.phase).cos()
        })
        .sum()
}

/// Rounding bound of [`naive_y`] at `t`, m: its argument ωt + φ is rounded to about 1e-16 of
/// its size, which moves each term by its amplitude times that.
fn naive_y_error(s: &Scenario, t: f64) -> f64 {
    let ex = s.excitation();
    (0..ex.harmonics().len())
        .map(|k| {
            let (h, w) = (&ex.harmonics()[k], ex.omega(k));
            s.pair().driver_radius() * h.amplitude / w * 1e-15 * (w * t.abs() + h.phase.abs() + 8.0)
        })
        .sum()
}

fn check_run(s: &Scenario, sim: &Simulation) -> Result<(), TestCaseError> {
    let report = SimulationReport::of(sim, s);
    let bad = fuzz::non_finite(&report);
    prop_assert!(bad.is_empty(), "non-finite output {bad:?}");
    let bad = fuzz::non_finite(&sim.strobe);
    prop_assert!(bad.is_empty(), "non-finite strobe {bad:?}");
    let (j, m, r) = (s.pair().backlash(), s.pair().mass(), s.pair().restitution());
    let run = s.run();
    let t_period = s.excitation().period();
    prop_assert!(
        sim.stats.events <= run.max_events,
        "{} events",
        sim.stats.events
    );
    // Counts.
    let n_rec = f64::from(run.record_periods);
    let ipp = report.summary.impacts_per_period;
    prop_assert!(ipp >= 0.0);
    prop_assert!((ipp * n_rec - sim.impacts.len() as f64).abs() < 1e-9 * (1.0 + ipp * n_rec));
    let [f0, f1] = report.motion.impacts_per_period_by_flank;
    prop_assert!(f0 >= 0.0 && f1 >= 0.0 && (f0 + f1 - ipp).abs() <= 1e-12 * (1.0 + ipp));
    let max_i = sim
        .impacts
        .iter()
        .map(|i| i.intensity.abs())
        .fold(0.0, f64::max);
    prop_assert_eq!(report.summary.max_abs_intensity, max_i);
    // Window and time order.
    let (t0, t1) = (sim.record_start, sim.record_end);
    let slack = 1e-9 * t_period;
    prop_assert!((t1 - t0 - n_rec * t_period).abs() <= 1e-9 * t1.abs().max(t_period));
    let mut last = f64::NEG_INFINITY;
    for i in &sim.impacts {
        prop_assert!(i.t >= last, "impact at {} after {}", i.t, last);
        last = i.t;
        prop_assert!(
            i.t >= t0 - slack && i.t <= t1 + slack,
            "impact at {} outside [{t0}, {t1}]",
            i.t
        );
        prop_assert!(i.flank <= 1);
        // Flank signs and Newton's law: I = m(ż⁺ − ż⁻) = −m(1 + r)u.
        if i.flank == 0 {
            prop_assert!(i.intensity >= 0.0 && i.relative_speed <= 0.0, "{i:?}");
        } else {
            prop_assert!(i.intensity <= 0.0 && i.relative_speed >= 0.0, "{i:?}");
        }
        let newton = -m * (1.0 + r) * i.relative_speed;
        prop_assert!(
            (i.intensity - newton).abs() <= 1e-9 * newton.abs() + 1e-300,
            "{i:?} vs {newton}"
        );
        // At an impact the idler is on the flank: X = y + flank·j.
        let gap = i.x - naive_y(s, i.t);
        let want = f64::from(i.flank) * j;
        let tol = z_tolerance(s) + naive_y_error(s, i.t) + 1e-12 * i.x.abs() + 1e-6 * j;
        prop_assert!(
            (gap - want).abs() <= tol,
            "X − y = {gap}, flank {}, tolerance {tol}",
            i.flank
        );
    }
    let mut last = f64::NEG_INFINITY;
    for st in &sim.sticks {
        prop_assert!(st.flank <= 1 && st.start >= last - slack, "{st:?}");
        if let Some(rel) = st.release {
            prop_assert!(rel >= st.start, "{st:?}");
            last = rel;
        }
        let signed = if st.flank == 0 {
            st.tail_impulse >= 0.0
        } else {
            st.tail_impulse <= 0.0
        };
        prop_assert!(signed, "tail impulse against its flank: {st:?}");
    }
    // Strobe points: every boundary of the window, one period apart, inside the gap.
    prop_assert_eq!(sim.strobe.len(), run.record_periods as usize + 1);
    let tol = z_tolerance(s);
    for (k, w) in sim.strobe.windows(2).enumerate() {
        prop_assert!(w[1].t > w[0].t, "strobe {k} not increasing");
    }
    for p in &sim.strobe {
        prop_assert!(
            p.z >= -tol && p.z <= j + tol,
            "strobe z = {} of j = {j}",
            p.z
        );
    }
    // Below the rattle threshold (Γ < 1, with a margin for the threshold's grid maximum) an idler
    // that starts at rest on flank 0 never leaves it (docs/formats.md, `map`).
    if run.initial.is_none() && threshold_ratio(s) < 0.99 {
        prop_assert!(
            sim.impacts.is_empty(),
            "{} impacts below the threshold",
            sim.impacts.len()
        );
    }
    // The whole run's counts hold the window's.
    prop_assert!(sim.stats.impacts >= sim.impacts.len() as u64);
    // The dense output: contiguous segments, in time order, of finite non-negative durations.
    for w in sim.trajectory.segments.windows(2) {
        let start = |g: &rattlelab::solver::Segment| g.period_index as f64 * t_period + g.phase;
        let (a, b) = (start(&w[0]), start(&w[1]));
        prop_assert!(
            w[0].duration >= 0.0 && w[0].duration.is_finite(),
            "{:?}",
            w[0]
        );
        prop_assert!(b >= a, "segment at {b} s after one at {a} s");
        let gap = (a + w[0].duration - b).abs();
        prop_assert!(
            gap <= 1e-9 * t_period + 1e-15 * b.abs(),
            "segments {gap} s apart at {b} s"
        );
    }
    // The dense output: inside the gap everywhere.
    for st in sim.trajectory.sample_uniform(t0, t1, 400) {
        prop_assert!(st.z.is_finite() && st.x.is_finite() && st.z_dot.is_finite());
        prop_assert!(
            st.z >= -tol && st.z <= j + tol,
            "z = {} of j = {j} at t = {}",
            st.z,
            st.t
        );
    }
    Ok(())
}

/// A run's outcome against the contract: a result that keeps the invariants, or a named error.
fn check_outcome<T>(
    kind: &'static str,
    res: &Result<T, Error>,
    ok: impl FnOnce(&T) -> Result<(), TestCaseError>,
) -> Result<(), TestCaseError> {
    match res {
        Ok(v) => ok(v),
        Err(e) => fuzz::check_error(e, fields(kind)).map_err(TestCaseError::fail),
    }
}

fn simulate_checked(s: &Scenario) -> Result<(), TestCaseError> {
    if std::env::var_os("FUZZ_TRACE").is_some() {
        eprintln!(
            "{}",
            serde_json::to_string(&s.to_file()).expect("serialises")
        );
    }
    let opts = Options {
        keep_trajectory: true,
        keep_transient: false,
    };
    let res = simulate_with(s, opts, &mut |_, _| true);
    check_outcome("scenario", &res, |sim| check_run(s, sim))
}

proptest! {
    #![proptest_config(fuzz::config(96))]

    /// One run of a random valid scenario (bounded periods and budget).
    #[test]
    fn a_random_valid_scenario_runs_inside_its_invariants(s in scenario(BOUNDED)) {
        simulate_checked(&s)?;
    }

    /// The spectrum's arguments over and beyond their ranges: a spectrum of finite numbers
    /// (amplitudes ≥ 0, frequencies increasing from 0) or an error naming the argument.
    #[test]
    fn the_spectrum_of_a_short_run_is_finite_or_a_named_error(
        s in scenario(BOUNDED),
        periods in prop_oneof![Just(None), (0u32..6).prop_map(Some)],
        samples in prop_oneof![8u32..600, 0u32..10, Just(65_536), Just(65_537)],
        peaks in 0usize..12,
        velocity in any::<bool>(),
    ) {
        let opts = Options { keep_trajectory: true, keep_transient: false };
        let Ok(sim) = simulate_with(&s, opts, &mut |_, _| true) else { return Ok(()) };
        let signal = if velocity { Signal::Velocity } else { Signal::Displacement };
        match spectrum(&sim, signal, periods, samples, peaks) {
            Ok(sp) => {
                let bad = fuzz::non_finite(&sp);
                prop_assert!(bad.is_empty(), "non-finite spectrum {bad:?}");
                prop_assert!(sp.amplitude.iter().all(|a| *a >= 0.0));
                prop_assert_eq!(sp.frequency_hz.first().copied(), Some(0.0));
                prop_assert!(sp.frequency_hz.windows(2).all(|w| w[1] > w[0]));
                prop_assert!(sp.peaks.len() <= peaks);
            }
            Err(e) => {
                let d = e.detail();
                let path = d.path.unwrap_or_default();
                prop_assert!(path.starts_with("spectrum.") && e.to_string().contains(&path), "{e}");
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Sweeps and maps.

/// A parameter of a scenario and a valid value range for it around `base`'s value.
fn parameter_range() -> impl Strategy<Value = (&'static str, f64, f64)> {
    prop_oneof![
        (positive(1e-8, 1e-2), positive(1e-8, 1e-2)).prop_map(|(a, b)| ("backlash", a, b)),
        (positive(1e-4, 1e3), positive(1e-4, 1e3)).prop_map(|(a, b)| ("pair.mass", a, b)),
        (non_negative(1e-4, 1e3), non_negative(1e-4, 1e3)).prop_map(|(a, b)| ("drag_force", a, b)),
        (0.0f64..=1.0, 0.0f64..=1.0).prop_map(|(a, b)| ("restitution", a, b)),
        (positive(1e-5, 10.0), positive(1e-5, 10.0)).prop_map(|(a, b)| ("driver_radius", a, b)),
        (positive(1e-4, 10.0), positive(1e-4, 10.0)).prop_map(|(a, b)| ("excitation.period", a, b)),
        (non_negative(1e-3, 1e3), non_negative(1e-3, 1e3)).prop_map(|(a, b)| ("amplitude", a, b)),
        (-TAU..TAU, -TAU..TAU).prop_map(|(a, b)| ("harmonics[1].phase", a, b)),
    ]
}

fn sweep_doc() -> impl Strategy<Value = Value> {
    (
        scenario_doc(BOUNDED),
        parameter_range(),
        1u32..=3,
        prop::sample::select(vec!["cold", "continuation"]),
        prop::sample::select(vec!["forward", "backward", "both"]),
    )
        .prop_map(|(scenario, (p, from, to), steps, start, dir)| {
            json!({ "scenario": scenario, "parameter": p, "from": from, "to": to,
                    "steps": steps, "start": start, "direction": dir })
        })
}

fn map_doc() -> impl Strategy<Value = Value> {
    (
        scenario_doc(BOUNDED),
        parameter_range(),
        parameter_range(),
        1u32..=2,
        1u32..=2,
    )
        .prop_map(|(scenario, (px, x0, x1), (py, y0, y1), nx, ny)| {
            json!({ "scenario": scenario,
                    "x": { "parameter": px, "from": x0, "to": x1, "steps": nx },
                    "y": { "parameter": py, "from": y0, "to": y1, "steps": ny } })
        })
}

proptest! {
    #![proptest_config(fuzz::config(24))]

    /// A short sweep: every point's impacts listed consistently, finite numbers, signs by flank.
    #[test]
    fn a_short_sweep_gives_finite_points_or_a_named_error(doc in sweep_doc()) {
        let file: SweepFile = parse_file(&doc.to_string()).expect("a sweep document");
        let sw = match file.validate() {
            Ok(sw) => sw,
            Err(e) => return fuzz::check_named(&e, fields("sweep")).map_err(TestCaseError::fail),
        };
        let res = run_sweep(&sw, &mut |_, _| true);
        check_outcome("sweep", &res, |r| {
            let bad = fuzz::non_finite(r);
            prop_assert!(bad.is_empty(), "non-finite sweep output {bad:?}");
            let per_branch = sw.values().len();
            for b in &r.branches {
                prop_assert_eq!(b.points.len(), per_branch);
                for p in &b.points {
                    prop_assert!(p.intensity.len() == p.x.len() && p.x.len() == p.flank.len());
                    let n = p.motion.impacts_per_period * f64::from(sw.base().run().record_periods);
                    prop_assert!((n - p.intensity.len() as f64).abs() < 1e-9 * (1.0 + n));
                    for (i, f) in p.intensity.iter().zip(&p.flank) {
                        let signed = if *f == 0 { *i >= 0.0 } else { *i <= 0.0 };
                        prop_assert!(*f <= 1 && signed, "flank {f}, I = {i}");
                    }
                }
            }
            Ok(())
        })?;
    }

    /// A small regime map: finite cells; Γ ≥ 0, and +∞ only without drag.
    #[test]
    fn a_small_map_gives_finite_cells_or_a_named_error(doc in map_doc()) {
        let file: MapFile = parse_file(&doc.to_string()).expect("a map document");
        let m = match file.validate() {
            Ok(m) => m,
            Err(e) => return fuzz::check_named(&e, fields("map")).map_err(TestCaseError::fail),
        };
        let res = run_map(&m, &mut |_, _| true);
        check_outcome("map", &res, |r| {
            prop_assert_eq!(r.cells.len(), r.x.len() * r.y.len());
            for c in &r.cells {
                let bad = fuzz::non_finite(&c.motion);
                prop_assert!(bad.is_empty(), "non-finite cell {bad:?}");
                let g = c.threshold_ratio;
                let s = m.parameters().1.set(&m.parameters().0.set(m.base(), c.x).expect("x"), c.y).expect("y");
                prop_assert!(g >= 0.0, "Γ = {g}");
                prop_assert!(g.is_finite() || s.pair().drag_force() == 0.0, "Γ = {g} with drag");
                if s.run().initial.is_none() && g < 0.99 {
                    prop_assert_eq!(c.motion.impacts_per_period, 0.0, "rattles at Γ = {}", g);
                }
            }
            Ok(())
        })?;
    }
}

// ---------------------------------------------------------------------------------------------
// Gearboxes and an optimisation.

fn stage() -> impl Strategy<Value = Value> {
    (
        prop::sample::select(vec!["input", "output"]),
        1u32..=80,
        1u32..=80,
        positive(1e-4, 1e3),
        positive(1e-8, 1e-2),
        0.0f64..=1.0,
        non_negative(1e-4, 1e3),
    )
        .prop_map(|(shaft, zf, zi, m, j, r, f)| {
            json!({ "idler_shaft": shaft, "fixed_teeth": zf, "idler_teeth": zi, "mass": m,
                    "backlash": j, "restitution": r, "drag_force": f })
        })
}

fn gearbox_doc() -> impl Strategy<Value = Value> {
    gearbox_doc_with(prop_oneof![
        3 => -200.0f64..200.0,
        1 => Just(1e4),
        1 => Just(-1e4),
        1 => Just(-1e300)
    ])
}

/// A gearbox of two or three random stages with the basic level drawn from `l_basic`.
fn gearbox_doc_with(l_basic: impl Strategy<Value = f64>) -> impl Strategy<Value = Value> {
    (
        prop::collection::vec(stage(), 2..=3),
        positive(1e-3, 1.0),
        positive(1e-4, 10.0),
        prop::collection::vec(harmonic(BOUNDED), 0..3),
        (
            prop_oneof![3 => non_negative(1e-3, 1e12), 1 => Just(1e300)],
            l_basic,
        ),
        run(false),
    )
        .prop_map(|(stages, a, period, harmonics, (k, l), run)| {
            json!({ "center_distance": a, "stages": stages,
                    "excitation": { "period": period, "harmonics": harmonics },
                    "noise": { "k": k, "l_basic": l }, "run": run })
        })
}

proptest! {
    #![proptest_config(fuzz::config(24))]

    /// A gearbox of two or three stages: finite levels; a speed's total is at least its loudest
    /// idler and at most the worst case; every idler but the engaged stage listed.
    #[test]
    fn a_small_gearbox_gives_finite_levels_or_a_named_error(doc in gearbox_doc()) {
        let g = match Gearbox::from_json(&doc.to_string()) {
            Ok(g) => g,
            Err(e) => return fuzz::check_named(&e, fields("gearbox")).map_err(TestCaseError::fail),
        };
        let res = evaluate(&g);
        check_outcome("gearbox", &res, |r| {
            let bad = fuzz::non_finite(r);
            prop_assert!(bad.is_empty(), "non-finite gearbox output {bad:?}");
            let n = g.stages().len();
            prop_assert_eq!(r.speeds.len(), n);
            prop_assert!(r.simulations <= n * (n - 1));
            for sp in &r.speeds {
                prop_assert_eq!(sp.idlers.len(), n - 1);
                prop_assert!(sp.idlers.iter().all(|i| i.stage != sp.speed));
                let loudest = sp.idlers.iter().map(|i| i.level_db).fold(f64::NEG_INFINITY, f64::max);
                prop_assert!(sp.total_db >= loudest - 1e-9 * loudest.abs());
                prop_assert!(sp.total_db <= r.worst_db);
                for i in &sp.idlers {
                    prop_assert!(i.max_abs_intensity >= 0.0 && i.impacts_per_period >= 0.0);
                    prop_assert!(i.level_db >= g.l_basic() - 1e-9 * g.l_basic().abs());
                }
            }
            Ok(())
        })?;
    }
}

proptest! {
    #![proptest_config(fuzz::config(3))]

    /// A small optimisation of a random gearbox's first two masses and backlashes: every
    /// algorithm's best design finite and inside the bounds, or a named error. (Basic levels of
    /// ±1e300 dB: finding F7, below.)
    #[test]
    fn a_small_optimisation_gives_designs_in_bounds_or_a_named_error(
        gearbox in gearbox_doc_with(-200.0f64..200.0),
        algorithms in prop::sample::subsequence(vec!["de", "sa", "sbo"], 1..=3),
        budget in 10u32..=16,
        seed in 0u64..1000,
    ) {
        let doc = json!({
            "gearbox": gearbox,
            "variables": [
                { "parameter": "stages[0].mass", "lower": 0.05, "upper": 0.5 },
                { "parameter": "stages[1].backlash", "lower": 5e-5, "upper": 4e-4 }
            ],
            "algorithms": algorithms, "budget": budget, "seed": seed,
            "run": { "transient_periods": 1, "record_periods": 2 }
        });
        let file: OptimizeFile = parse_file(&doc.to_string()).expect("an optimisation document");
        let opt = match file.validate() {
            Ok(o) => o,
            Err(e) => return fuzz::check_named(&e, fields("optimization")).map_err(TestCaseError::fail),
        };
        let res = run_comparison(&opt, &mut |_, _| true);
        check_outcome("optimization", &res, |r| {
            let bad = fuzz::non_finite(r);
            prop_assert!(bad.is_empty(), "non-finite optimisation output {bad:?}");
            for run in &r.runs {
                prop_assert!(run.evaluations() <= opt.budget());
                // A failed algorithm is reported with its error; a finished one stays in bounds.
                if let Some(done) = run.run() {
                    prop_assert!(opt.bounds().contains(&done.best.x), "{:?}", done.best.x);
                }
            }
            Ok(())
        })?;
    }
}

// ---------------------------------------------------------------------------------------------
// Extreme periods and orders (issue 11 item 2): a run must finish or be refused by name (the
// period and order limits, and the work limit, of docs/formats.md "Limits").

proptest! {
    #![proptest_config(fuzz::config(32))]

    #[test]
    fn extreme_periods_and_orders_finish_or_are_refused(d in scenario_doc(EXTREME)) {
        match Scenario::from_json(&d.to_string()) {
            Ok(s) => simulate_checked(&s)?,
            Err(e) => fuzz::check_named(&e, fields("scenario")).map_err(TestCaseError::fail)?,
        }
    }

    #[test]
    fn the_edges_of_the_accepted_ranges_finish_or_are_refused(d in scenario_doc(EDGE)) {
        match Scenario::from_json(&d.to_string()) {
            Ok(s) => simulate_checked(&s)?,
            Err(e) => fuzz::check_named(&e, fields("scenario")).map_err(TestCaseError::fail)?,
        }
    }
}

/// F7: the Kriging loop on a constant objective of −1e300 dB (a gearbox whose `noise.l_basic`
/// was −1e300, then accepted as finite, and no impacts) reported NaN predictions: the responses'
/// variance (≈ (1e284)²) overflows. `noise.l_basic` is now bounded to ±200 dB, the range of sound
/// pressure levels in air, so that document is refused by name, and the loop stays finite on a
/// constant objective at the lowest accepted level.
#[test]
fn the_kriging_loop_stays_finite_on_huge_objectives() {
    let doc = json!({
        "gearbox": {
            "center_distance": 1.0,
            "stages": [
                { "idler_shaft": "input", "fixed_teeth": 1, "idler_teeth": 1, "mass": 1.0,
                  "backlash": 0.01, "restitution": 0.0, "drag_force": 1.0 },
                { "idler_shaft": "input", "fixed_teeth": 1, "idler_teeth": 1, "mass": 1.0,
                  "backlash": 0.01, "restitution": 0.0, "drag_force": 1.0 }
            ],
            "excitation": { "period": 1.0, "harmonics": [] },
            "noise": { "k": 1.0, "l_basic": -1e300 },
            "run": { "transient_periods": 0, "record_periods": 1 }
        },
        "variables": [
            { "parameter": "stages[0].mass", "lower": 0.05, "upper": 0.5 },
            { "parameter": "stages[1].backlash", "lower": 5e-5, "upper": 4e-4 }
        ],
        "algorithms": ["sbo"], "budget": 14, "seed": 0
    });
    let file: OptimizeFile = parse_file(&doc.to_string()).unwrap();
    let e = file.validate().unwrap_err();
    assert_eq!(e.field(), "noise.l_basic", "{e}");
    let mut doc = doc;
    doc["gearbox"]["noise"]["l_basic"] = json!(-200.0);
    let file: OptimizeFile = parse_file(&doc.to_string()).unwrap();
    let r = run_comparison(&file.validate().unwrap(), &mut |_, _| true).unwrap();
    assert_eq!(fuzz::non_finite(&r), Vec::new());
}

/// Issue 11 item 5: Γ was the maximum over a 4096-point grid, which misses the peaks of a
/// harmonic of order 4096 at phase π/2 (reported Γ = 1.3e-10 where the true value is 22.8): a
/// cell "below the threshold" rattles.
#[test]
fn the_threshold_ratio_bounds_high_orders() {
    let doc = json!({
        "pair": { "driver_radius": 0.01415, "mass": 0.3508, "backlash": 0.0003,
                  "restitution": 0.65, "drag_force": 0.7 },
        "excitation": { "period": 0.08,
                        "harmonics": [{ "order": 4096, "amplitude": 0.01, "phase": std::f64::consts::FRAC_PI_2 }] },
        "run": { "transient_periods": 0, "record_periods": 1 }
    });
    let s = Scenario::from_json(&doc.to_string()).unwrap();
    // One harmonic: Γ = R_d H ω m / F exactly (docs/formats.md).
    let omega = 4096.0 * TAU / 0.08;
    let exact = 0.01415 * 0.01 * omega * 0.3508 / 0.7;
    assert!(
        (threshold_ratio(&s) - exact).abs() <= 1e-6 * exact,
        "Γ = {}",
        threshold_ratio(&s)
    );
}

/// Issue 11 item 2, the two reported hangs as named cases.
#[test]
fn the_reported_hangs_finish_or_are_refused() {
    for (period, order) in [(1e-300, 1), (0.08, 1_000_000)] {
        let doc = json!({
            "pair": { "driver_radius": 0.01415, "mass": 0.3508, "backlash": 0.0003,
                      "restitution": 0.65, "drag_force": 0.7 },
            "excitation": { "period": period,
                            "harmonics": [{ "order": order, "amplitude": TAU, "phase": 0.0 }] },
            "run": { "transient_periods": 0, "record_periods": 2 }
        });
        match Scenario::from_json(&doc.to_string()) {
            Ok(s) => simulate_checked(&s).unwrap(),
            Err(e) => fuzz::check_named(&e, fields("scenario")).unwrap(),
        }
    }
}

/// F6 (new, fixed here): a basic level L_basic beyond about 3080 dB overflowed 10^(0.1 L_basic)
/// and every level and total came out +∞ (−∞ below about −3240 dB). Without impacts every total
/// is the documented floor L_basic + 10 lg(n − 1), n the number of stages.
/// Since then L_basic is bounded to ±200 dB: beyond is refused by name, and at the bounds every
/// total is that floor.
#[test]
fn a_huge_basic_level_gives_the_documented_floor() {
    for l_basic in [1e4, -1e4, 1e300, -1e300, 200.0, -200.0_f64] {
        let doc = json!({
            "center_distance": 0.064125,
            "stages": [
                { "idler_shaft": "output", "fixed_teeth": 11, "idler_teeth": 36, "mass": 0.17,
                  "backlash": 2e-4, "restitution": 0.65, "drag_force": 0.33 },
                { "idler_shaft": "input", "fixed_teeth": 36, "idler_teeth": 29, "mass": 0.25,
                  "backlash": 2e-4, "restitution": 0.65, "drag_force": 0.49 },
                { "idler_shaft": "input", "fixed_teeth": 31, "idler_teeth": 41, "mass": 0.35,
                  "backlash": 2e-4, "restitution": 0.65, "drag_force": 0.7 }
            ],
            "excitation": { "period": 0.08, "harmonics": [] },
            "noise": { "k": 1.5e8, "l_basic": l_basic },
            "run": { "transient_periods": 0, "record_periods": 2 }
        });
        let g = Gearbox::from_json(&doc.to_string());
        if l_basic.abs() > 200.0 {
            assert_eq!(g.unwrap_err().field(), "noise.l_basic");
            continue;
        }
        let r = evaluate(&g.unwrap()).unwrap();
        let floor = l_basic + 10.0 * 2f64.log10();
        for sp in &r.speeds {
            assert!(
                (sp.total_db - floor).abs() <= 1e-12 * l_basic.abs(),
                "{} vs {floor}",
                sp.total_db
            );
            assert!(sp.idlers.iter().all(|i| i.level_db == l_basic));
        }
        assert!(fuzz::non_finite(&r).is_empty());
    }
}
