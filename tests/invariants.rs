//! Property tests over random valid scenarios: the idler never leaves the backlash, the motion
//! is continuous, and every run ends (a result or the event-budget error, never a hang).

mod common;

use common::naive_y;
use proptest::prelude::*;
use rattlelab::error::{Error, SolverError};
use rattlelab::solver::{simulate_with, Options};
use rattlelab::Scenario;
use serde_json::json;

fn scenario() -> impl Strategy<Value = Scenario> {
    (
        (
            1e-5f64..5e-4,
            0.05f64..2.0,
            0.0f64..=1.0,
            0.0f64..2.0,
            0.005f64..0.05,
        ),
        (
            0.01f64..0.2,
            prop::collection::vec((1u32..6, 0.0f64..12.0, -3.2f64..3.2), 1..4),
        ),
    )
        .prop_map(|((j, m, r, f, rd), (period, harmonics))| {
            let h: Vec<_> = harmonics
                .iter()
                .map(|(n, a, p)| json!({"order": n, "amplitude": a, "phase": p}))
                .collect();
            let doc = json!({
                "pair": {"driver_radius": rd, "mass": m, "backlash": j, "restitution": r,
                         "drag_force": f},
                "excitation": {"period": period, "harmonics": h},
                "run": {"transient_periods": 0, "record_periods": 6, "max_events": 200_000}
            });
            Scenario::from_json(&doc.to_string()).expect("generated scenarios are valid")
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn the_idler_stays_inside_the_backlash(s in scenario()) {
        let res = simulate_with(&s, Options { keep_trajectory: true, keep_transient: true },
                                &mut |_, _| true);
        let sim = match res {
            Ok(sim) => sim,
            Err(Error::Solver(SolverError::EventBudgetExceeded { budget, .. })) => {
                prop_assert_eq!(budget, 200_000);
                return Ok(());
            }
            Err(e) => return Err(TestCaseError::fail(format!("unexpected error {e}"))),
        };
        prop_assert!(sim.stats.events <= 200_000);
        let j = s.pair().backlash();
        let t_end = 6.0 * s.excitation().period();
        let tol = 1e-12 * j.max(1e-4);
        for st in sim.trajectory.sample_uniform(0.0, t_end, 3000) {
            prop_assert!(st.z >= -tol && st.z <= j + tol, "z = {} of j = {} at t = {}", st.z, j, st.t);
            prop_assert!((st.y - naive_y(&s, st.t)).abs() < 1e-12);
        }
        for w in sim.trajectory.segments.windows(2) {
            let t_b = w[1].period_index as f64 * s.excitation().period() + w[1].phase;
            let a = sim.trajectory.state_at(t_b - 1e-14).unwrap();
            let b = sim.trajectory.state_at(t_b).unwrap();
            prop_assert!((a.z - b.z).abs() < 1e-12, "z jumps at {}", t_b);
        }
        for i in &sim.impacts {
            prop_assert!(i.flank <= 1);
            if i.flank == 0 { prop_assert!(i.intensity >= 0.0) } else { prop_assert!(i.intensity <= 0.0) }
        }
    }
}
