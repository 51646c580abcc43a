//! Analysis checks (docs/model.md section 3): spectra from the mathematics of periodic signals,
//! Lyapunov exponents from their definitions (sign by motion type, the phase-volume identity,
//! agreement of two independent methods), sweeps and regime maps against the rattle threshold.

mod common;

use common::table1_with;
use rattlelab::analysis::lyapunov::two_trajectory;
use rattlelab::analysis::motion::{MotionClass, MotionType};
use rattlelab::analysis::spectrum::{spectrum, Signal};
use rattlelab::analysis::sweep::{run_map, run_sweep, Direction, MapFile, Start, SweepFile};
use rattlelab::scenario::parse_file;
use rattlelab::solver::{simulate_with, Options, Simulation};
use rattlelab::Scenario;
use serde_json::json;

fn dense(s: &Scenario) -> Simulation {
    let opts = Options {
        keep_trajectory: true,
        keep_transient: false,
    };
    simulate_with(s, opts, &mut |_, _| true).unwrap()
}

/// H-sweep pair of the paper's section 3.3 (j = 0.25 mm, m = 0.35 kg) with drag `f` and
/// amplitude `h`.
fn h_pair(f: f64, h: f64, transient: u32, record: u32) -> Scenario {
    table1_with(json!({
        "pair": {"mass": 0.35, "backlash": 0.00025, "drag_force": f},
        "excitation": {"harmonics": [{"order": 1, "amplitude": h, "phase": 0.0}]},
        "run": {"transient_periods": transient, "record_periods": record}
    }))
}

fn amplitude_at(spec: &rattlelab::analysis::spectrum::Spectrum, f: f64) -> f64 {
    let k = (f / spec.resolution_hz).round() as usize;
    spec.amplitude[k]
}

#[test]
fn period_one_rattle_has_its_fundamental_at_12_5_hz_and_nothing_at_6_25() {
    let s = table1_with(json!({"run": {"transient_periods": 100, "record_periods": 40}}));
    let sim = dense(&s);
    assert_eq!(sim.summary.period, Some(1));
    let spec = spectrum(&sim, Signal::Displacement, None, 256, 5).unwrap();
    assert!(
        (spec.peaks[0].frequency_hz - 12.5).abs() < 1e-9,
        "{:?}",
        spec.peaks
    );
    // A T-periodic signal has lines only at multiples of 1/T.
    assert!(amplitude_at(&spec, 6.25) < 1e-9 * spec.peaks[0].amplitude);
    for p in &spec.peaks {
        let m = p.frequency_hz / 12.5;
        assert!(
            (m - m.round()).abs() < 1e-9,
            "line at {} Hz",
            p.frequency_hz
        );
    }
}

#[test]
fn period_two_motion_adds_a_line_at_6_25_hz() {
    let s = h_pair(0.1, 3.5, 200, 100);
    let sim = dense(&s);
    assert_eq!(sim.summary.period, Some(2), "the fixture must be period-2");
    let spec = spectrum(&sim, Signal::Displacement, Some(100), 256, 8).unwrap();
    let sub = amplitude_at(&spec, 6.25);
    assert!(sub > 1e-3 * spec.peaks[0].amplitude, "6.25 Hz line {sub}");
    // 2T-periodic: nothing between the multiples of 6.25 Hz.
    assert!(amplitude_at(&spec, 6.25 * 1.5) < 1e-9 * spec.peaks[0].amplitude);
    // The velocity spectrum of the same motion also has the subharmonic.
    let v = spectrum(&sim, Signal::Velocity, Some(100), 1024, 8).unwrap();
    let (sub, off) = (amplitude_at(&v, 6.25), amplitude_at(&v, 6.25 * 1.5));
    assert!(
        sub > 1e-4 * v.peaks[0].amplitude && sub > 1e6 * off,
        "{sub} vs {off}, {:?}",
        v.peaks
    );
}

#[test]
fn spectrum_limits_are_errors_naming_the_setting() {
    let sim = dense(&table1_with(json!({"run": {"record_periods": 10}})));
    let e = spectrum(&sim, Signal::Displacement, Some(11), 256, 3).unwrap_err();
    assert!(e.to_string().contains("spectrum.periods"), "{e}");
    let e = spectrum(&sim, Signal::Displacement, None, 4, 3).unwrap_err();
    assert!(e.to_string().contains("spectrum.samples_per_period"), "{e}");
}

#[test]
fn the_largest_exponent_is_negative_for_stable_periodic_rattle_and_positive_for_chaos() {
    let periodic = dense(&h_pair(0.1, 3.5, 300, 200));
    let m = MotionType::of(&periodic);
    assert_eq!(m.class, MotionClass::Periodic, "{m:?}");
    assert!(m.lyapunov_per_period.unwrap() < -0.05, "{m:?}");

    let chaotic = dense(&h_pair(0.05, 1.5, 300, 400));
    let m = MotionType::of(&chaotic);
    assert_eq!(m.period, None);
    assert!(m.lyapunov_per_period.unwrap() > 0.1, "{m:?}");
    assert_eq!(m.class, MotionClass::Chaotic);
    assert!((m.lyapunov_per_second.unwrap() - m.lyapunov_per_period.unwrap() / 0.08).abs() < 1e-9);
}

#[test]
fn sticking_orbits_are_superstable() {
    let sim = dense(&table1_with(
        json!({"run": {"transient_periods": 50, "record_periods": 20}}),
    ));
    assert!(sim.lyapunov.superstable);
    assert_eq!(sim.lyapunov.per_period, None);
    let m = MotionType::of(&sim);
    assert_eq!(m.class, MotionClass::PeriodicSticking);
    assert_eq!(m.lyapunov_per_period, None);
}

#[test]
fn the_exponents_sum_to_2_ln_r_per_impact_without_sticking() {
    // Free flight preserves phase volume; each impact's saltation matrix has determinant r².
    for (f, h) in [(0.1, 3.5), (0.05, 1.5), (0.02, 1.5), (0.05, 5.0)] {
        let sim = dense(&h_pair(f, h, 200, 200));
        assert!(!sim.lyapunov.superstable, "F = {f}, H = {h} must not stick");
        let [l1, l2] = sim.lyapunov.per_period.unwrap();
        let expected = 2.0 * 0.65f64.ln() * sim.summary.impacts_per_period;
        assert!(
            (l1 + l2 - expected).abs() < 1e-9 * expected.abs(),
            "{l1} + {l2} vs {expected}"
        );
        assert!(l1 >= l2);
    }
}

#[test]
fn saltation_and_two_trajectory_exponents_agree() {
    for (f, h, record) in [(0.1, 3.5, 100), (0.05, 1.5, 200)] {
        let s = h_pair(f, h, 200, record);
        let saltation = dense(&s).lyapunov.per_period.unwrap()[0];
        let two = two_trajectory(&s, 200, record, 1e-9)
            .unwrap()
            .expect("no sticking");
        assert!(
            (saltation - two).abs() < 0.03 + 0.05 * saltation.abs(),
            "F = {f}, H = {h}: saltation {saltation}, two trajectories {two}"
        );
    }
}

fn sweep(doc: serde_json::Value) -> SweepFile {
    parse_file(&doc.to_string()).unwrap()
}

#[test]
fn continuation_sweeps_are_reproducible_and_agree_both_ways_where_the_motion_is_unique() {
    let base = table1_with(json!({"pair": {"drag_force": 0.1}})).to_file();
    let doc = json!({"scenario": base, "parameter": "backlash", "from": 1e-5, "to": 1e-4,
                     "steps": 10, "start": "continuation", "direction": "both",
                     "run": {"transient_periods": 100, "record_periods": 20}});
    let sw = sweep(doc).validate().unwrap();
    assert_eq!(sw.start(), Start::Continuation);
    let a = run_sweep(&sw, &mut |_, _| true).unwrap();
    let b = run_sweep(&sw, &mut |_, _| true).unwrap();
    assert_eq!(a, b);
    assert_eq!(a.branches.len(), 2);
    let (fwd, bwd) = (&a.branches[0], &a.branches[1]);
    assert_eq!(fwd.direction, Direction::Forward);
    // Small backlash: the idler sticks once per period, a superstable (unique) orbit.
    for p in &fwd.points {
        let q = bwd.points.iter().find(|q| q.value == p.value).unwrap();
        assert_eq!(p.motion.class, MotionClass::PeriodicSticking);
        assert_eq!(p.motion.class, q.motion.class);
        assert_eq!(p.motion.period, q.motion.period);
    }
}

#[test]
fn sweep_points_are_the_recorded_impacts_of_a_single_run() {
    let base = table1_with(
        json!({"pair": {"drag_force": 0.1}, "run": {"transient_periods": 50, "record_periods": 10}}),
    );
    let doc = json!({"scenario": base.to_file(), "parameter": "mass", "from": 0.2, "to": 0.6, "steps": 3});
    let r = run_sweep(&sweep(doc).validate().unwrap(), &mut |_, _| true).unwrap();
    let p = &r.branches[0].points[1];
    assert!((p.value - 0.4).abs() < 1e-15);
    let s =
        rattlelab::doc::parameter::Parameter::Pair(rattlelab::doc::parameter::PairQuantity::Mass)
            .set(&base, 0.4)
            .unwrap();
    let sim = rattlelab::simulate(&s).unwrap();
    assert_eq!(
        p.intensity,
        sim.impacts.iter().map(|i| i.intensity).collect::<Vec<_>>()
    );
    assert_eq!(p.x, sim.impacts.iter().map(|i| i.x).collect::<Vec<_>>());
    assert_eq!(r.parameter, "pair.mass");
    assert_eq!(r.unit, "kg");
}

#[test]
fn sweep_limits_and_bad_values_are_clear_errors() {
    let base = json!("table1");
    let e = sweep(json!({"scenario": base, "parameter": "backlash", "from": 1e-5, "to": 1e-4, "steps": 20000}))
        .validate().unwrap_err();
    assert!(
        e.to_string().contains("steps") && e.to_string().contains("10000"),
        "{e}"
    );
    let e =
        sweep(json!({"scenario": base, "parameter": "stiffness", "from": 0, "to": 1, "steps": 2}))
            .validate()
            .unwrap_err();
    assert_eq!(e.field(), "parameter");
    let e = sweep(
        json!({"scenario": base, "parameter": "backlash", "from": -1e-5, "to": 1e-4, "steps": 2}),
    )
    .validate()
    .unwrap_err();
    assert_eq!(e.field(), "pair.backlash");
    let e = sweep(json!({"scenario": base, "parameter": "harmonics[3].amplitude", "from": 1, "to": 2, "steps": 2}))
        .validate().unwrap_err();
    assert_eq!(e.field(), "excitation.harmonics[3]");
    let e = sweep(json!({"scenario": "nope", "parameter": "mass", "from": 1, "to": 2, "steps": 2}))
        .validate()
        .unwrap_err();
    assert_eq!(e.field(), "scenario");
}

#[test]
fn the_regime_map_separates_rattle_from_rest_at_the_analytic_threshold() {
    // Amplitude × drag around the threshold R_d H ω = F/m of Table 1's pair.
    let doc = json!({"scenario": "table1", "x": {"parameter": "amplitude", "from": 1.0, "to": 8.0, "steps": 8},
                     "y": {"parameter": "drag_force", "from": 0.1, "to": 3.0, "steps": 8},
                     "run": {"transient_periods": 0, "record_periods": 20}});
    let m: MapFile = parse_file(&doc.to_string()).unwrap();
    let r = run_map(&m.validate().unwrap(), &mut |_, _| true).unwrap();
    assert_eq!(r.cells.len(), 64);
    let (mut below, mut above) = (0, 0);
    for c in &r.cells {
        let mass = 876e-6 / 0.049975f64.powi(2); // the preset's I_g / R_i²
        let gamma = 0.01415 * c.x * (std::f64::consts::TAU / 0.08) * mass / c.y;
        assert!(
            (c.threshold_ratio / gamma - 1.0).abs() < 1e-6,
            "{} vs {gamma}",
            c.threshold_ratio
        );
        if gamma < 0.99 {
            below += 1;
            assert_eq!(c.motion.class, MotionClass::NoImpact, "{c:?}");
        } else if gamma > 1.01 {
            above += 1;
            assert!(c.motion.impacts_per_period > 0.0, "{c:?}");
        }
    }
    assert!(below > 5 && above > 5, "{below} below, {above} above");
}

#[test]
fn the_sweep_presets_are_valid_and_name_what_they_reproduce() {
    for (name, text) in rattlelab::analysis::sweep::SWEEP_PRESETS {
        let f: SweepFile = parse_file(text).unwrap();
        let sw = f.validate().unwrap_or_else(|e| panic!("{name}: {e}"));
        let notes = sw.notes().unwrap();
        assert!(
            notes.contains("Reproduces") && notes.contains("Differs"),
            "{name}"
        );
    }
}
