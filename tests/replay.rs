//! Replaying exactly repeating sticking periods must give bit-identical results to recomputing
//! every period: impacts, sticks, stroboscopic points, dense-output segments, statistics, the
//! motion summary and the Lyapunov result, on orbits that stick every period, sometimes, or never.

mod common;

use common::table1_with;
use rattlelab::model::gearbox::Gearbox;
use rattlelab::scenario::GEARBOX_PRESETS;
use rattlelab::solver::{simulate_with, simulate_without_replay, Options, Simulation};
use rattlelab::Scenario;
use serde_json::json;

fn both(s: &Scenario, keep: bool) -> (Simulation, Simulation) {
    let opts = Options {
        keep_trajectory: keep,
        keep_transient: keep,
    };
    (
        simulate_with(s, opts, &mut |_, _| true).unwrap(),
        simulate_without_replay(s, opts, &mut |_, _| true).unwrap(),
    )
}

fn assert_same(a: &Simulation, b: &Simulation, what: &str) {
    assert_eq!(a.impacts, b.impacts, "{what}: impacts");
    assert_eq!(a.sticks, b.sticks, "{what}: sticks");
    assert_eq!(a.strobe, b.strobe, "{what}: strobe");
    assert_eq!(
        a.trajectory.segments, b.trajectory.segments,
        "{what}: segments"
    );
    assert_eq!(a.stats, b.stats, "{what}: stats");
    assert_eq!(a.summary, b.summary, "{what}: summary");
    assert_eq!(a.lyapunov, b.lyapunov, "{what}: lyapunov");
}

#[test]
fn replayed_runs_equal_recomputed_runs_bit_for_bit() {
    let mut cases: Vec<(String, Scenario)> = vec![(
        "table1".into(),
        table1_with(json!({"run": {"transient_periods": 30, "record_periods": 40}})),
    )];
    for (f, h, j) in [
        (0.2, 2.0, 2.5e-4),
        (0.3, 3.0, 2.5e-4),
        (0.1, 6.0, 1e-4),
        (0.05, 1.5, 2.5e-4),
        (0.2, 9.0, 2.5e-4),
        (0.7, 6.5, 3e-4),
        (0.1, 6.0, 2e-5),
    ] {
        cases.push((
            format!("F={f} H={h} j={j}"),
            table1_with(json!({"pair": {"drag_force": f, "backlash": j},
                "excitation": {"harmonics": [{"order": 1, "amplitude": h}]},
                "run": {"transient_periods": 50, "record_periods": 60}})),
        ));
    }
    let g = Gearbox::from_json(GEARBOX_PRESETS[0].1).unwrap();
    for e in 1..=5 {
        for i in (1..=5).filter(|&i| i != e) {
            cases.push((
                format!("table2 idler {i} in speed {e}"),
                g.idler_scenario(i, e),
            ));
        }
    }
    let mut fast = 0;
    for (name, s) in &cases {
        for keep in [false, true] {
            let (a, b) = both(s, keep);
            assert_same(&a, &b, name);
        }
        // Replay applies to sticking period-1 orbits: count them, so the test covers it.
        let (a, _) = both(s, false);
        if a.lyapunov.superstable && a.summary.period == Some(1) {
            fast += 1;
        }
    }
    assert!(
        fast > 10,
        "the cases must include periodic sticking orbits ({fast})"
    );
}

#[test]
fn the_event_budget_and_cancellation_still_apply_to_replayed_periods() {
    let s = table1_with(
        json!({"run": {"transient_periods": 0, "record_periods": 1000, "max_events": 5000}}),
    );
    let e = simulate_with(&s, Options::default(), &mut |_, _| true).unwrap_err();
    assert!(e.to_string().contains("event budget"), "{e}");
    let mut calls = 0;
    let s = table1_with(json!({"run": {"transient_periods": 0, "record_periods": 100}}));
    let r = simulate_with(&s, Options::default(), &mut |done, _| {
        calls += 1;
        done < 50
    });
    assert!(r.is_err());
    assert_eq!(calls, 50);
}
