//! The stroboscopic sampling at impacts and the solver's (period, phase) time (docs/model.md
//! section 3, "Stroboscopic sampling and the Poincaré map"): a strobe that falls on an impact
//! samples the post-impact state, so a period-1 orbit whose impacts sit on the strobe times is
//! period 1; impact phases come from the solver's phase, so an impact late in a long run has the
//! phase of the same impact early on. Expectations come from the bouncing-ball closed form, the
//! restitution law, time-shift invariance and periodicity, never from the solver's own numbers.

mod common;

use common::table1_with;
use rattlelab::analysis::maps::maps;
use rattlelab::solver::{
    simulate_with, simulate_without_replay, Event, Options, Simulation, Stepper, AT_BOUNDARY,
};
use rattlelab::{simulate, Scenario};
use serde_json::json;
use std::f64::consts::{PI, TAU};

const T: f64 = 0.08;
const RD: f64 = 0.01415;
const H: f64 = TAU;
const M: f64 = 0.3508;

/// The bouncing ball on a vibrating table (one harmonic, a backlash too large to reach flank 1)
/// at threshold ratio `gamma` and restitution `r`, started on its period-1 orbit with the impact
/// at t = 0: from `z(T) = 0` and `ż⁺ = −r ż⁻` over one period of flight, the rebound is
/// `ż⁺ = r g T / (1 + r)` and the driver's speed at the impact `ẏ = g T (1 − r) / (2(1 + r))`,
/// i.e. `sin θ₀ = π(1 − r)/((1 + r)Γ)`, with `cos θ₀ < 0` on the stable branch. Choosing the
/// phase φ = θ₀ (+ `shift` rad) puts the impacts on the strobe times t = kT.
fn ball_on_the_strobe(gamma: f64, r: f64, shift: f64, transient: u32, record: u32) -> Scenario {
    let omega = TAU / T;
    let g = RD * H * omega / gamma; // drag deceleration F/m
    let theta0 = PI - (PI * (1.0 - r) / ((1.0 + r) * gamma)).asin();
    table1_with(json!({
        "pair": {"backlash": 0.02, "restitution": r, "drag_force": g * M},
        "excitation": {"harmonics": [{"order": 1, "amplitude": H, "phase": theta0 + shift}]},
        "run": {"transient_periods": transient, "record_periods": record,
                "initial": {"z": 0.0, "z_dot": r * g * T / (1.0 + r)}}
    }))
}

/// The shifts of the excitation phase (a few ulps of θ₀) that put the impacts exactly on, just
/// before and just after the strobe times.
fn ulp_shifts() -> impl Iterator<Item = f64> {
    (-6..=6).map(|m| f64::from(m) * 4e-16)
}

/// Whether the impact lies within the solver's time accuracy of a period boundary.
fn at_boundary(phase: f64) -> bool {
    phase <= AT_BOUNDARY * T || phase >= T * (1.0 - AT_BOUNDARY)
}

#[test]
fn a_period_1_orbit_with_its_impacts_on_the_strobe_times_is_period_1() {
    let (mut after, mut before) = (0, 0);
    for shift in ulp_shifts() {
        for transient in [0, 1, 7] {
            let s = ball_on_the_strobe(1.3, 0.5, shift, transient, 40);
            let sim = simulate(&s).unwrap();
            // The construction: one impact per period, on flank 0, at the strobe times.
            assert!(sim
                .impacts
                .iter()
                .all(|i| i.flank == 0 && at_boundary(i.phase)));
            assert_eq!(
                sim.summary.period,
                Some(1),
                "shift {shift}, transient {transient}"
            );
            if transient > 0 {
                // Each recorded period [kT, (k+1)T) holds the impact at its start, whichever
                // side of kT rounding put it.
                assert_eq!(sim.impacts.len(), 40, "shift {shift}");
            }
            after += sim.impacts.iter().filter(|i| i.phase > 0.0).count();
            before += sim.strobe.iter().filter(|p| p.z > 0.0).count();
        }
    }
    // Both sides of the boundary occur among the shifts, so both are covered.
    assert!(after > 0 && before > 0, "after {after}, before {before}");
}

#[test]
fn the_strobe_at_an_impact_is_the_post_impact_state() {
    let r = 0.5;
    for shift in ulp_shifts() {
        let sim = simulate(&ball_on_the_strobe(1.3, r, shift, 1, 30)).unwrap();
        for (k, p) in sim.strobe.iter().enumerate() {
            // The impact at this strobe's boundary (the last strobe's lies beyond the window:
            // the orbit repeats it, so its approach speed is the first one's).
            let u = sim.impacts.get(k).unwrap_or(&sim.impacts[0]).relative_speed;
            assert!(u < 0.0);
            // Newton's law: the rebound −r ż⁻, moving away from flank 0, in flight.
            assert!(!p.contact, "strobe {k}");
            assert!(p.z <= -u * AT_BOUNDARY * T, "strobe {k}: z {}", p.z);
            assert!(
                (p.z_dot + r * u).abs() <= 1e-9 * u.abs(),
                "strobe {k}, shift {shift}: ż {} for rebound {}",
                p.z_dot,
                -r * u
            );
        }
    }
}

/// Table 1 with the excitation shifted by `tau` seconds: `y'(t) = y(t + τ)`.
fn table1_shifted(tau: f64, transient: u32, record: u32) -> Scenario {
    table1_with(json!({
        "excitation": {"harmonics": [{"order": 1, "amplitude": H, "phase": TAU / T * tau}]},
        "run": {"transient_periods": transient, "record_periods": record, "max_events": 1e9}
    }))
}

#[test]
fn a_sticking_orbit_shifted_onto_the_strobe_is_period_1_with_and_without_replay() {
    // Table 1's orbit (period 1, sticking: superstable, replayed). Shift the excitation by the
    // phase of its fastest impact: by time-shift invariance that impact moves onto t = kT.
    let base = simulate(&table1_shifted(0.0, 200, 20)).unwrap();
    assert_eq!(base.summary.period, Some(1));
    let fastest = base
        .impacts
        .iter()
        .max_by(|a, b| a.relative_speed.abs().total_cmp(&b.relative_speed.abs()))
        .unwrap();
    let per_period = base.impacts.len() / 20;
    let mut after = 0;
    for m in -4..=4 {
        let tau = fastest.phase + f64::from(m) * 2e-17;
        let s = table1_shifted(tau, 200, 20);
        let replayed = simulate_with(&s, Options::default(), &mut |_, _| true).unwrap();
        let computed = simulate_without_replay(&s, Options::default(), &mut |_, _| true).unwrap();
        let repeats = Stepper::new(&s)
            .filter(|e| matches!(e, Event::Repeat { .. }))
            .count();
        assert!(repeats > 0, "replay engaged");
        for sim in [&replayed, &computed] {
            assert_eq!(sim.summary.period, Some(1), "m {m}");
            assert_eq!(sim.impacts.len(), 20 * per_period, "m {m}");
            // The fastest impact now sits on every strobe, which takes its rebound.
            let on: Vec<_> = sim
                .impacts
                .iter()
                .filter(|i| at_boundary(i.phase))
                .collect();
            assert_eq!(on.len(), 20, "m {m}");
            let r = s.pair().restitution();
            for (p, i) in sim.strobe.iter().zip(&on) {
                let away = if i.flank == 0 { 1.0 } else { -1.0 };
                assert!(
                    away * p.z_dot > 0.0,
                    "m {m}: strobe moves away from the flank"
                );
                assert!((p.z_dot + r * i.relative_speed).abs() <= 1e-9 * i.relative_speed.abs());
            }
            after += sim
                .impacts
                .iter()
                .filter(|i| i.phase > 0.0 && at_boundary(i.phase))
                .count();
        }
        assert_eq!(replayed.strobe, computed.strobe, "m {m}");
        assert_eq!(replayed.impacts, computed.impacts, "m {m}");
    }
    assert!(
        after > 0,
        "an impact just after the boundary is among the shifts"
    );
}

/// The impact map of `s`'s recorded window.
fn impact_phases(s: &Scenario) -> (Simulation, Vec<f64>) {
    let opts = Options {
        keep_trajectory: true,
        keep_transient: false,
    };
    let sim = simulate_with(s, opts, &mut |_, _| true).unwrap();
    let phases = maps(&sim, 4).impact_phase;
    (sim, phases)
}

#[test]
fn an_impact_late_in_a_long_run_has_the_phase_of_the_same_impact_early_on() {
    // Table 1 is period 1: every period repeats the impacts at the same phases. Late in the
    // longest allowed run (t ≈ 8e5 s, where one ulp of t is 1.5e-9 T) the phases must be those of
    // an early period to the solver's time accuracy.
    let (early, a) = impact_phases(&table1_shifted(0.0, 100, 3));
    let (late, b) = impact_phases(&table1_shifted(0.0, 9_999_997, 3));
    assert_eq!(early.summary.period, Some(1));
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).abs() <= 1e-12 * T, "{x} vs {y}");
        assert!((0.0..T).contains(y));
    }
    assert!(late.impacts[0].t > 7.9e5);
}

#[test]
fn a_recomputed_periodic_orbit_keeps_its_impact_phase_over_a_long_run() {
    // The bouncing ball's period-1 orbit does not stick, so every period is recomputed. Its
    // impact phase is the closed-form one, period after period; t mod T of the absolute time
    // would carry one ulp of t ≈ 1.6e4 s (3.6e-12 s, 4.5e-11 T) into it.
    let s = ball_on_the_strobe(1.3, 0.5, 0.3, 200_000, 3);
    let (sim, phases) = impact_phases(&s);
    assert_eq!(sim.summary.period, Some(1));
    assert_eq!(phases.len(), 3);
    // With φ = θ₀ + 0.3 the impacts move to θ = θ₀, i.e. to phase T − 0.3/ω.
    let expected = T - 0.3 / (TAU / T);
    for p in phases {
        assert!((p - expected).abs() <= 1e-12 * T, "{p} vs {expected}");
    }
}
