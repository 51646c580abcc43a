//! Physics checks of the event-driven solver. Every expectation comes from the model's closed
//! forms, thresholds and invariants (docs/model.md sections 1–2), never from the solver's own output.

mod common;

use common::{naive_y, naive_y_ddot, naive_y_dot, table1_with};
use rattlelab::error::{Error, SolverError};
use rattlelab::solver::{simulate_with, Options, SegmentKind, Simulation};
use rattlelab::{simulate, Scenario};
use serde_json::json;
use std::f64::consts::TAU;

const T: f64 = 0.08;

fn run_dense(s: &Scenario) -> Simulation {
    simulate_with(
        s,
        Options {
            keep_trajectory: true,
            keep_transient: true,
        },
        &mut |_, _| true,
    )
    .expect("run succeeds")
}

/// `R_d H ω` of the Table 1 excitation, m/s²: the driver tooth's acceleration amplitude.
fn table1_drive_acc() -> f64 {
    0.01415 * TAU * (TAU / T)
}

#[test]
fn below_the_rattle_threshold_a_resting_idler_never_leaves_flank_0() {
    // No rattle when R_d H ω ≤ F/m: drag 1 % above the driver's acceleration amplitude.
    let m = 0.3508;
    let f = 1.01 * m * table1_drive_acc();
    let s = table1_with(json!({"pair": {"drag_force": f}, "run": {"record_periods": 50}}));
    let sim = simulate(&s).unwrap();
    assert!(
        sim.impacts.is_empty(),
        "{} impacts below threshold",
        sim.impacts.len()
    );
    assert_eq!(sim.sticks.len(), 1);
    assert_eq!(sim.sticks[0].flank, 0);
    assert_eq!(sim.sticks[0].start, 0.0);
    assert_eq!(sim.sticks[0].release, None);
}

#[test]
fn above_the_rattle_threshold_the_idler_separates_and_impacts() {
    let m = 0.3508;
    let f = 0.99 * m * table1_drive_acc();
    let s = table1_with(json!({"pair": {"drag_force": f}, "run": {"record_periods": 50}}));
    let sim = simulate(&s).unwrap();
    assert!(!sim.impacts.is_empty(), "no impacts 1 % above threshold");
    // The separation starts where ÿ + F/m first turns negative: after the first release.
    let first_release = sim.sticks[0].release.expect("released");
    assert!(sim.impacts[0].t > first_release);
}

/// Zero excitation and a given relative start: the flight is a parabola with a known root.
fn free_flight(z0: f64, zd0: f64, drag: f64, r: f64, periods: u32) -> Scenario {
    table1_with(json!({
        "pair": {"drag_force": drag, "restitution": r},
        "excitation": {"harmonics": []},
        "run": {"record_periods": periods, "chatter_speed": 1e-4,
                "initial": {"z": z0, "z_dot": zd0}}
    }))
}

#[test]
fn a_free_flight_hits_flank_1_and_then_flank_0_at_the_closed_form_times() {
    let (m, j, r, f) = (0.3508, 0.0003, 0.65, 0.7);
    let a = f / m;
    let (z0, zd0) = (1e-4, 0.05);
    let sim = simulate(&free_flight(z0, zd0, f, r, 1)).unwrap();
    // Rise to flank 1: z0 + zd0 s − a s²/2 = j.
    let u1 = (zd0 * zd0 - 2.0 * a * (j - z0)).sqrt();
    let t1 = (zd0 - u1) / a;
    // Rebound at −r u1, fall to flank 0: j − r u1 s − a s²/2 = 0.
    let v1 = r * u1;
    let u2 = (v1 * v1 + 2.0 * a * j).sqrt();
    let t2 = t1 + (u2 - v1) / a;
    let i1 = &sim.impacts[0];
    let i2 = &sim.impacts[1];
    assert_eq!((i1.flank, i2.flank), (1, 0));
    assert!((i1.t - t1).abs() < 1e-12 * T, "t1 {} vs {}", i1.t, t1);
    assert!((i2.t - t2).abs() < 1e-12 * T, "t2 {} vs {}", i2.t, t2);
    assert!((i1.relative_speed - u1).abs() < 1e-12);
    assert!((i2.relative_speed + u2).abs() < 1e-12);
    assert!((i1.intensity + m * (1.0 + r) * u1).abs() < 1e-14);
    assert!((i2.intensity - m * (1.0 + r) * u2).abs() < 1e-14);
    // Without excitation the driver does not move: x equals the flank position.
    assert!(i1.x.abs() - j < 1e-18 && (i1.x - j).abs() < 1e-18);
}

#[test]
fn elastic_bouncing_without_drag_or_excitation_is_uniform() {
    // r = 1, F = 0, H = 0: z = z0 + zd0 t, reflected at the flanks, for ever.
    let (j, z0, zd0) = (0.0003, 1e-4, 0.01);
    let periods = 5;
    let sim = simulate(&free_flight(z0, zd0, 0.0, 1.0, periods)).unwrap();
    let t_total = f64::from(periods) * T;
    let first = (j - z0) / zd0;
    let spacing = j / zd0;
    let expected = ((t_total - first) / spacing).floor() as usize + 1;
    assert_eq!(sim.impacts.len(), expected);
    for (n, imp) in sim.impacts.iter().enumerate() {
        let t = first + n as f64 * spacing;
        assert!(
            (imp.t - t).abs() < 1e-12 * T,
            "impact {n}: {} vs {t}",
            imp.t
        );
        assert_eq!(imp.flank as usize, (n + 1) % 2);
        assert!((imp.relative_speed.abs() - zd0).abs() < 1e-15);
    }
    assert!(sim.sticks.is_empty());
}

#[test]
fn a_plastic_impact_ends_the_motion_without_drag() {
    // r = 0, F = 0, H = 0: one impact on flank 1, then at rest on it for ever.
    let (j, z0, zd0) = (0.0003, 1e-4, 0.01);
    let sim = run_dense(&free_flight(z0, zd0, 0.0, 0.0, 3));
    assert_eq!(sim.impacts.len(), 1);
    assert!((sim.impacts[0].t - (j - z0) / zd0).abs() < 1e-12 * T);
    let end = sim.trajectory.state_at(2.9 * T).unwrap();
    assert!((end.z - j).abs() < 1e-18 && end.z_dot == 0.0);
}

#[test]
fn restitution_sets_the_rebound_speed_and_the_intensity() {
    // For r = 1 and r = 0, with the Table 1 excitation: just after every impact the gap rate is
    // −r times the approach speed, and I = −m(1 + r) u.
    for r in [1.0, 0.0] {
        let s = table1_with(json!({"pair": {"restitution": r, "drag_force": 0.2}}));
        let sim = run_dense(&s);
        assert!(
            sim.impacts.len() > 10,
            "r = {r}: {} impacts",
            sim.impacts.len()
        );
        for imp in &sim.impacts {
            assert!((imp.intensity + 0.3508 * (1.0 + r) * imp.relative_speed).abs() < 1e-15);
            if r == 0.0 {
                // A plastic impact on a pressed flank sticks at once, with no tail.
                let h = naive_y_ddot(&s, imp.t) + s.pair().drag_deceleration();
                let pressed = if imp.flank == 0 { h > 1e-9 } else { h < -1e-9 };
                if pressed {
                    let st = sim
                        .sticks
                        .iter()
                        .find(|st| st.start == imp.t)
                        .expect("stick");
                    assert_eq!(st.tail_impulse, 0.0);
                }
            }
            let after = sim.trajectory.state_at(imp.t + 1e-12).unwrap();
            let expected = -r * imp.relative_speed;
            assert!(
                (after.z_dot - expected).abs() < 1e-9,
                "r = {r}: rebound {} vs {expected}",
                after.z_dot
            );
        }
    }
}

#[test]
fn a_grazing_parabola_is_an_impact_when_it_reaches_the_flank_by_1e_14_m() {
    // F > 0, H = 0: from flank 0 with speed v, the apex is v²/(2a). Put it 1e-14 m beyond and
    // 1e-14 m short of flank 1: one run must touch flank 1, the other must not.
    let (m, j, f): (f64, f64, f64) = (0.3508, 0.0003, 0.7);
    let a = f / m;
    for (delta, hits) in [(1e-14, true), (-1e-14, false)] {
        let v = (2.0 * a * (j + delta)).sqrt();
        let sim = simulate(&free_flight(0.0, v, f, 0.65, 1)).unwrap();
        let touched = sim.impacts.iter().any(|i| i.flank == 1);
        assert_eq!(touched, hits, "apex offset {delta} m");
        if hits {
            let i = sim.impacts.iter().find(|i| i.flank == 1).unwrap();
            assert!(
                (i.t - v / a).abs() < 1e-6,
                "graze time {} vs apex {}",
                i.t,
                v / a
            );
            assert!(i.relative_speed > 0.0 && i.relative_speed < 1e-5);
        }
    }
}

#[test]
fn chatter_accumulates_into_sticking_with_the_model_tail_impulse() {
    // Table 1 sticks every period (docs/model.md section 1).
    let s = table1_with(json!({"run": {"transient_periods": 20, "record_periods": 20}}));
    let sim = simulate(&s).unwrap();
    let (m, r, vc) = (
        s.pair().mass(),
        s.pair().restitution(),
        s.run().chatter_speed,
    );
    let chatter_sticks: Vec<_> = sim
        .sticks
        .iter()
        .filter(|st| st.tail_impulse != 0.0)
        .collect();
    assert!(
        chatter_sticks.len() >= 20,
        "{} chatter sticks",
        chatter_sticks.len()
    );
    for st in chatter_sticks {
        let last = sim
            .impacts
            .iter()
            .rev()
            .find(|i| i.t < st.start)
            .expect("an impact before the stick");
        assert_eq!(last.flank, st.flank);
        let v = r * last.relative_speed.abs();
        assert!(v <= vc, "rebound {v} above the chatter speed {vc}");
        let sign = if st.flank == 0 { 1.0 } else { -1.0 };
        let tail = sign * m * (1.0 + r) * v / (1.0 - r);
        assert!((st.tail_impulse - tail).abs() <= 1e-12 * tail.abs());
        // Accumulation time for constant relative acceleration z̈ = −F/m − ÿ.
        let a_rel = (s.pair().drag_deceleration() + naive_y_ddot(&s, last.t)).abs();
        let t_inf = last.t + 2.0 * v / ((1.0 - r) * a_rel);
        assert!((st.start - t_inf).abs() < 1e-12, "{} vs {t_inf}", st.start);
    }
}

#[test]
fn the_chatter_impulse_does_not_depend_on_the_chatter_speed() {
    // Resolving more of the chatter one impact at a time (smaller v_c) must give the same total
    // impulse from the first impact of a sequence to the stick: the tail formula sums the rest.
    let total_per_stick = |vc: f64| -> Vec<f64> {
        let s = table1_with(json!({"run": {"record_periods": 10, "chatter_speed": vc}}));
        let sim = simulate(&s).unwrap();
        let mut out = Vec::new();
        let mut prev_end = 0.0;
        for st in sim.sticks.iter().filter(|st| st.tail_impulse != 0.0) {
            let sum: f64 = sim
                .impacts
                .iter()
                .filter(|i| i.t > prev_end && i.t < st.start && i.flank == st.flank)
                .map(|i| i.intensity)
                .sum();
            out.push(sum + st.tail_impulse);
            prev_end = st.release.unwrap_or(f64::INFINITY);
        }
        out
    };
    let coarse = total_per_stick(8.9e-5);
    let fine = total_per_stick(1e-6);
    assert!(coarse.len() >= 9);
    assert_eq!(coarse.len(), fine.len());
    for (c, f) in coarse.iter().zip(&fine) {
        assert!((c - f).abs() <= 1e-4 * c.abs(), "{c} vs {f}");
    }
}

#[test]
fn release_happens_where_the_drive_stops_pressing() {
    let s = table1_with(json!({"run": {"record_periods": 20}}));
    let sim = simulate(&s).unwrap();
    let a = s.pair().drag_deceleration();
    let h = |t: f64| naive_y_ddot(&s, t) + a;
    let mut n = 0;
    for st in &sim.sticks {
        let Some(t) = st.release else { continue };
        n += 1;
        assert!(
            h(t).abs() < 1e-9 * table1_drive_acc(),
            "h(release) = {}",
            h(t)
        );
        let eps = 1e-6 * T;
        if st.flank == 0 {
            assert!(h(t - eps) > 0.0 && h(t + eps) < 0.0);
        } else {
            assert!(h(t - eps) < 0.0 && h(t + eps) > 0.0);
        }
    }
    assert!(n >= 19, "{n} releases in 20 periods");
}

/// Brute force: sample every flight segment's closed form (an independent, direct formula) on a
/// grid much finer than any event and check that the idler never crossed a flank.
fn assert_no_missed_impact(s: &Scenario, sim: &Simulation, samples_per_segment: usize) {
    let j = s.pair().backlash();
    let a = s.pair().drag_deceleration();
    let tol = 1e-13;
    let mut checked = 0;
    for seg in &sim.trajectory.segments {
        let SegmentKind::Flight { z0, z_dot0 } = seg.kind else {
            continue;
        };
        let t0 = seg.period_index as f64 * s.excitation().period() + seg.phase;
        let x0 = naive_y(s, t0) + z0;
        let v0 = naive_y_dot(s, t0) + z_dot0;
        for i in 1..samples_per_segment {
            let ds = seg.duration * i as f64 / samples_per_segment as f64;
            let x = x0 + v0 * ds - 0.5 * a * ds * ds;
            let z = x - naive_y(s, t0 + ds);
            assert!(
                z > -tol && z < j + tol,
                "missed impact: z = {z} m at t = {} s (segment at {t0} s)",
                t0 + ds
            );
            checked += 1;
        }
    }
    assert!(checked > 0);
}

#[test]
fn no_impact_is_missed_in_grazing_prone_scenarios() {
    // Backlash sweeps with two and three harmonics and little drag cross many grazing
    // bifurcations; every flight is checked against a fine sampled search.
    for (k, backlash_mm) in [0.01, 0.03, 0.06, 0.1, 0.15, 0.2, 0.25, 0.3, 0.4]
        .iter()
        .enumerate()
    {
        let s = table1_with(json!({
            "pair": {"backlash": backlash_mm * 1e-3, "drag_force": 0.05 + 0.05 * k as f64},
            "excitation": {"harmonics": [
                {"order": 1, "amplitude": 4.0, "phase": 0.3},
                {"order": 2, "amplitude": 2.5, "phase": 1.1},
                {"order": 5, "amplitude": 0.8, "phase": 2.0}
            ]},
            "run": {"record_periods": 8}
        }));
        let sim = run_dense(&s);
        assert!(!sim.impacts.is_empty());
        assert_no_missed_impact(&s, &sim, 400);
    }
}

#[test]
fn the_event_budget_is_a_clear_error_not_a_hang() {
    let s = table1_with(json!({"run": {"max_events": 10}}));
    match simulate(&s) {
        Err(Error::Solver(SolverError::EventBudgetExceeded { budget, t })) => {
            assert_eq!(budget, 10);
            assert!(t > 0.0 && t < 20.0 * T);
        }
        other => panic!("expected the budget error, got {other:?}"),
    }
}

#[test]
fn a_run_can_be_cancelled_from_its_progress_callback() {
    let s = table1_with(json!({"run": {"record_periods": 100}}));
    let mut calls = 0;
    let res = simulate_with(&s, Options::default(), &mut |done, total| {
        calls += 1;
        assert_eq!(total, 100);
        done < 10
    });
    assert!(matches!(
        res,
        Err(Error::Solver(SolverError::Cancelled { .. }))
    ));
    assert_eq!(calls, 10);
}

#[test]
fn identical_inputs_give_bit_identical_outputs() {
    let s = table1_with(json!({"pair": {"drag_force": 0.3}, "run": {"record_periods": 30}}));
    let a = simulate(&s).unwrap();
    let b = simulate(&s).unwrap();
    assert_eq!(a.impacts, b.impacts);
    assert_eq!(a.sticks, b.sticks);
}

#[test]
fn a_reported_period_n_repeats_the_impact_sequence_every_n_periods() {
    for drag in [0.7, 0.3, 0.15] {
        let s = table1_with(json!({
            "pair": {"drag_force": drag},
            "run": {"transient_periods": 300, "record_periods": 60}
        }));
        let sim = simulate(&s).unwrap();
        let Some(n) = sim.summary.period else {
            continue;
        };
        let n = n as usize;
        let per_window = sim.summary.impacts_per_period * n as f64;
        assert!(
            (per_window - per_window.round()).abs() < 1e-9,
            "drag {drag}: {per_window}"
        );
        // Windows of n periods hold the same impacts at the same phases.
        let t_rec = sim.record_start;
        let windows: Vec<Vec<(u8, f64)>> = (0..60 / n)
            .map(|w| {
                let lo = t_rec + (w * n) as f64 * T;
                let hi = lo + n as f64 * T;
                sim.impacts
                    .iter()
                    .filter(|i| i.t >= lo && i.t < hi)
                    .map(|i| (i.flank, i.t - lo))
                    .collect()
            })
            .collect();
        for w in &windows[1..] {
            assert_eq!(w.len(), windows[0].len(), "drag {drag}");
            for (a, b) in w.iter().zip(&windows[0]) {
                assert_eq!(a.0, b.0);
                assert!((a.1 - b.1).abs() < 1e-6 * T);
            }
        }
    }
}

#[test]
fn dense_output_is_continuous_and_inside_the_backlash() {
    let s = table1_with(json!({"pair": {"drag_force": 0.2}, "run": {"record_periods": 10}}));
    let sim = run_dense(&s);
    let j = s.pair().backlash();
    let segs = &sim.trajectory.segments;
    for w in segs.windows(2) {
        let t_b = w[1].period_index as f64 * T + w[1].phase;
        let before = sim.trajectory.state_at(t_b - 1e-13).unwrap();
        let after = sim.trajectory.state_at(t_b).unwrap();
        assert!((before.z - after.z).abs() < 1e-12, "jump in z at {t_b}");
        assert!((before.x - after.x).abs() < 1e-12);
    }
    for st in sim.trajectory.sample_uniform(0.0, 10.0 * T, 20_000) {
        assert!(
            st.z >= -1e-15 && st.z <= j + 1e-15,
            "z = {} at {}",
            st.z,
            st.t
        );
        assert!((st.x - st.y - st.z).abs() < 1e-15);
        assert!((st.y - naive_y(&s, st.t)).abs() < 1e-15);
    }
}
