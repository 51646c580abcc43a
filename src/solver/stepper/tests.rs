//! Tests of the event stream itself: physical facts every stream must satisfy, checked against
//! direct formulas of the model rather than against the stepper's own arithmetic.

use super::*;
use serde_json::{json, Value};

/// The Table 1 pair and excitation (m = 0.3508 kg, F = 0.7 N, R_d = 14.15 mm, T = 0.08 s,
/// j = 0.3 mm, r = 0.65) as a document, with `over` merged in.
fn document(over: &Value) -> Value {
    let mut base = json!({
        "pair": {"driver_radius": 0.01415, "mass": 0.3508, "backlash": 0.0003,
                 "restitution": 0.65, "drag_force": 0.7},
        "excitation": {"period": 0.08,
            "harmonics": [{"order": 1, "amplitude": std::f64::consts::TAU, "phase": 0.0}]},
        "run": {"transient_periods": 0, "record_periods": 30}
    });
    merge(&mut base, over);
    base
}

/// [`document`] validated.
fn scenario(over: Value) -> Scenario {
    Scenario::from_json(&document(&over).to_string()).expect("valid test scenario")
}

fn merge(base: &mut Value, over: &Value) {
    match (base, over) {
        (Value::Object(b), Value::Object(o)) => {
            for (k, v) in o {
                merge(b.entry(k.clone()).or_insert(Value::Null), v);
            }
        }
        (b, o) => *b = o.clone(),
    }
}

/// A spread of motions: period-1 sticking, chaotic, multi-harmonic, plastic, nearly elastic,
/// and a tiny backlash.
fn cases() -> Vec<Scenario> {
    vec![
        scenario(json!({})),
        scenario(json!({"pair": {"drag_force": 0.1, "backlash": 1e-4},
            "excitation": {"harmonics": [{"order": 1, "amplitude": 6.0}]}})),
        scenario(json!({"excitation": {"harmonics": [
            {"order": 1, "amplitude": 5.0, "phase": 0.3},
            {"order": 2, "amplitude": 2.0, "phase": 1.1},
            {"order": 3, "amplitude": 1.0, "phase": 2.0}]}})),
        scenario(json!({"pair": {"restitution": 0.0}})),
        scenario(json!({"pair": {"restitution": 0.95, "drag_force": 0.2}})),
        scenario(json!({"pair": {"backlash": 2e-5},
            "run": {"initial": {"z": 1e-5, "z_dot": 0.01}}})),
    ]
}

/// The whole stream of a run, repeated periods expanded into their events.
fn stream(s: &Scenario, replay: bool) -> Vec<Event> {
    let mut st = Stepper::new(s).with_replay(replay);
    let mut events = Vec::new();
    loop {
        match st.step() {
            Event::Repeat { period } => {
                events.extend(st.template().iter().map(|e| e.in_period(period)));
            }
            e if e.is_terminal() => {
                assert!(matches!(e, Event::End { .. }), "{e:?}");
                events.push(e);
                return events;
            }
            e => events.push(e),
        }
    }
}

/// Start time of an event, s.
fn start(e: &Event, period: f64) -> f64 {
    let t = |k: u64, phase: f64| k as f64 * period + phase;
    match *e {
        Event::PeriodBoundary { period: k, .. }
        | Event::Repeat { period: k }
        | Event::End { period: k } => t(k, 0.0),
        Event::Segment(s) => t(s.period_index, s.phase),
        Event::Impact {
            period: k, phase, ..
        }
        | Event::Chatter {
            period: k, phase, ..
        }
        | Event::StickStart {
            period: k, phase, ..
        }
        | Event::Release {
            period: k, phase, ..
        }
        | Event::BudgetSpent {
            period: k, phase, ..
        } => t(k, phase),
    }
}

/// Driver tooth displacement y(t) and velocity ẏ(t) from the direct formulas
/// `y = −R_d Σ (H/ω) cos(ωt + φ)`, `ẏ = R_d Ω(t)`.
fn tooth(s: &Scenario, t: f64) -> (f64, f64) {
    let rd = s.pair.driver_radius;
    let y = (0..s.excitation.harmonics.len())
        .map(|k| {
            let (h, w) = (&s.excitation.harmonics[k], s.excitation.omega(k));
            -rd * h.amplitude / w * (w * t + h.phase).cos()
        })
        .sum();
    (y, rd * s.excitation.angular_velocity(t))
}

/// The release function `ÿ + F/m` (m/s²) from the direct formula.
fn release_fn(s: &Scenario, t: f64) -> f64 {
    s.pair.driver_radius * s.excitation.angular_acceleration(t) + s.pair.drag_deceleration()
}

/// Gap and gap rate at the end of a flight segment, integrating `ẍ = −F/m` from its start
/// directly: `z = z₀ + ż₀ s − (F/m)s²/2 − (y(t₀+s) − y(t₀) − ẏ(t₀)s)`.
fn flight_end(s: &Scenario, t0: f64, z0: f64, zd0: f64, d: f64) -> (f64, f64) {
    let a = s.pair.drag_deceleration();
    let ((y0, v0), (y1, v1)) = (tooth(s, t0), tooth(s, t0 + d));
    (
        z0 + zd0 * d - 0.5 * a * d * d - (y1 - y0 - v0 * d),
        zd0 - a * d - (v1 - v0),
    )
}

#[test]
fn events_come_in_time_order_and_segments_tile_the_run() {
    for s in cases() {
        let period = s.excitation.period;
        let events = stream(&s, true);
        let mut last = 0.0;
        let mut seg_end = 0.0;
        for e in &events {
            let t = start(e, period);
            assert!(t >= last - 1e-12, "{e:?} at {t} before {last}");
            if let Event::Segment(seg) = e {
                assert!(seg.duration >= 0.0);
                assert!((t - seg_end).abs() <= 1e-12, "gap before {seg:?}");
                seg_end = t + seg.duration;
            } else {
                // Point events happen where the motion has got to.
                assert!(
                    (t - seg_end).abs() <= 1e-12,
                    "{e:?} at {t}, motion at {seg_end}"
                );
            }
            last = t;
        }
        let n = u64::from(s.run.record_periods);
        assert!((seg_end - n as f64 * period).abs() <= 1e-12);
    }
}

/// What follows an impact on the flank at `wall` (m) with approach speed `u` (m/s) and
/// intensity `intensity` (N·s): a flight from the flank at `ż⁺ = −r u`, a stick after a dead
/// impact, or a chatter of a rebound slower than the chatter speed.
fn check_rebound(s: &Scenario, next: Event, wall: f64, u: f64, intensity: f64) {
    let (r, m) = (s.pair.restitution, s.pair.mass);
    match next {
        Event::Segment(Segment {
            kind: SegmentKind::Flight { z0, z_dot0 },
            ..
        }) => {
            assert_eq!(z0, wall);
            assert!(
                (z_dot0 + r * u).abs() <= 1e-15 * u.abs(),
                "{z_dot0} vs −r·{u}"
            );
            // I = m(ẋ⁺ − ẋ⁻) = m(ż⁺ − ż⁻): the driver's speed is continuous.
            assert!((intensity - m * (z_dot0 - u)).abs() <= 1e-12 * intensity.abs());
        }
        Event::StickStart { .. } => assert_eq!(r * u, 0.0, "only a dead impact sticks"),
        Event::Chatter { .. } => {
            assert!(
                r * u.abs() <= s.run.chatter_speed,
                "chatters only below v_c"
            );
        }
        e => panic!("unexpected event after an impact: {e:?}"),
    }
}

#[test]
fn impacts_land_on_the_flank_and_rebound_at_minus_r_times_the_approach_speed() {
    let mut seen = 0;
    for s in cases() {
        let j = s.pair.backlash;
        let v_scale = s.pair.driver_radius * s.excitation.amplitude_sum();
        let period = s.excitation.period;
        let events = stream(&s, false);
        for w in events.windows(3) {
            let (
                Event::Segment(before),
                Event::Impact {
                    flank,
                    relative_speed: u,
                    intensity,
                    ..
                },
            ) = (w[0], w[1])
            else {
                continue;
            };
            seen += 1;
            let wall = if flank == 0 { 0.0 } else { j };
            // Moving into the flank.
            assert!(if flank == 0 { u <= 0.0 } else { u >= 0.0 }, "{:?}", w[1]);
            if let SegmentKind::Flight { z0, z_dot0 } = before.kind {
                let t0 = start(&w[0], period);
                let (z, zd) = flight_end(&s, t0, z0, z_dot0, before.duration);
                assert!(
                    (z - wall).abs() <= 1e-9 * j,
                    "lands at {z}, flank at {wall}"
                );
                assert!(
                    (zd - u).abs() <= 1e-9 * v_scale,
                    "arrives at {zd}, reported {u}"
                );
            }
            check_rebound(&s, w[2], wall, u, intensity);
        }
    }
    assert!(seen > 500, "{seen} impacts checked");
}

#[test]
fn between_a_stick_and_its_release_the_drive_presses_the_idler_onto_the_flank() {
    let mut checked = 0;
    for s in cases() {
        let period = s.excitation.period;
        // Acceleration scale R_d Σ H_k ω_k + F/m, m/s².
        let acc = (0..s.excitation.harmonics.len())
            .map(|k| {
                s.pair.driver_radius * s.excitation.harmonics[k].amplitude * s.excitation.omega(k)
            })
            .sum::<f64>()
            + s.pair.drag_deceleration();
        let tol = 1e-9 * acc;
        let events = stream(&s, false);
        let mut stuck: Option<(u8, f64)> = None;
        for e in &events {
            match *e {
                Event::StickStart { flank, .. } => stuck = Some((flank, start(e, period))),
                Event::Segment(seg) => {
                    if let Some((flank, _)) = stuck {
                        assert_eq!(seg.kind, SegmentKind::Contact { flank });
                    }
                }
                Event::Release { flank, .. } => {
                    let (f, t0) = stuck.take().expect("a release follows a stick");
                    assert_eq!(f, flank);
                    let t1 = start(e, period);
                    // Pressed onto flank 0 while ÿ + F/m > 0, onto flank 1 while it is < 0.
                    let pressing = if flank == 0 { 1.0 } else { -1.0 };
                    for i in 1..100 {
                        let t = t0 + (t1 - t0) * f64::from(i) / 100.0;
                        assert!(pressing * release_fn(&s, t) >= -tol, "not pressed at {t}");
                    }
                    assert!(pressing * release_fn(&s, t1 + 1e-6 * period) < 0.0);
                    checked += 1;
                }
                _ => {}
            }
        }
    }
    assert!(checked > 20, "{checked} sticks checked");
}

#[test]
fn period_boundaries_come_exactly_once_per_period_replayed_or_not() {
    for s in cases() {
        for replay in [true, false] {
            let ks: Vec<u64> = stream(&s, replay)
                .iter()
                .filter_map(|e| match e {
                    Event::PeriodBoundary { period, .. } => Some(*period),
                    _ => None,
                })
                .collect();
            let n = u64::from(s.run.record_periods);
            assert_eq!(ks, (0..=n).collect::<Vec<_>>());
        }
    }
}

#[test]
fn below_the_rattle_threshold_an_idler_at_rest_on_flank_0_never_leaves_it() {
    // One harmonic: the drive's largest deceleration R_d·H·ω stays below F/m.
    let (rd, f, m, t) = (0.01415, 0.7, 0.3508, 0.08);
    let omega = std::f64::consts::TAU / t;
    for fraction in [0.5, 0.9, 0.999] {
        let h = fraction * (f / m) / (rd * omega);
        let s = scenario(
            json!({"excitation": {"harmonics": [{"order": 1, "amplitude": h}]},
            "run": {"record_periods": 50}}),
        );
        let events = stream(&s, true);
        assert!(matches!(
            events[1],
            Event::StickStart {
                flank: 0,
                period: 0,
                ..
            }
        ));
        for e in &events {
            assert!(
                !matches!(e, Event::Impact { .. } | Event::Release { .. }),
                "{fraction}: {e:?}"
            );
            if let Event::Segment(seg) = e {
                assert_eq!(seg.kind, SegmentKind::Contact { flank: 0 });
            }
        }
    }
}

#[test]
fn a_bouncing_idler_chatters_out_at_the_closed_form_accumulation_time() {
    // No excitation: the idler falls from z₀ under the drag deceleration a = F/m and bounces on
    // flank 0 with rebound speeds r^n·√(2 a z₀). The bounces accumulate at
    // t∞ = t₁ (1 + r)/(1 − r) (t₁ = √(2 z₀/a)), and then the flank has given the momentum that
    // the drag took: Σ I + tail impulse = F t∞. Short periods make the chatter's jump cross
    // many period boundaries.
    for r in [0.3, 0.65, 0.8] {
        let (z0, f, m): (f64, f64, f64) = (1.5e-4, 0.7, 0.3508);
        let s = scenario(json!({"pair": {"restitution": r},
            "excitation": {"period": 0.001, "harmonics": [{"order": 1, "amplitude": 0.0}]},
            "run": {"record_periods": 200, "chatter_speed": 0.01,
                    "initial": {"z": z0, "z_dot": 0.0}}}));
        let events = stream(&s, true);
        let t1 = (2.0 * z0 * m / f).sqrt();
        let t_inf = t1 * (1.0 + r) / (1.0 - r);
        let mut impulse = 0.0;
        let mut chatter = None;
        let mut crossed = 0;
        for e in &events {
            match *e {
                Event::Impact { intensity, .. } => impulse += intensity,
                Event::Chatter { duration, .. } => chatter = Some(start(e, 0.001) + duration),
                Event::PeriodBoundary { contact: true, .. } if chatter.is_some() => crossed += 1,
                Event::StickStart { tail_impulse, .. } => {
                    let t = start(e, 0.001);
                    assert!(
                        (t - t_inf).abs() <= 1e-9 * t_inf,
                        "r = {r}: stuck at {t}, not {t_inf}"
                    );
                    assert!((chatter.expect("a chatter first") - t).abs() <= 1e-12);
                    impulse += tail_impulse;
                }
                _ => {}
            }
        }
        assert!(
            (impulse - f * t_inf).abs() <= 1e-9 * f * t_inf,
            "r = {r}: {impulse}"
        );
        assert!(
            crossed > 5,
            "r = {r}: the jump crosses {crossed} boundaries"
        );
    }
}

#[test]
fn replayed_streams_equal_recomputed_streams() {
    let s = scenario(json!({"run": {"transient_periods": 30, "record_periods": 40}}));
    let repeats = Stepper::new(&s)
        .filter(|e| matches!(e, Event::Repeat { .. }))
        .count();
    assert!(
        repeats > 40,
        "the case must replay ({repeats} periods repeated)"
    );
    assert_eq!(stream(&s, true), stream(&s, false));
}

#[test]
fn the_budget_ends_the_stream_at_the_event_that_exceeds_it() {
    let s = scenario(json!({"run": {"max_events": 17}}));
    let events: Vec<Event> = Stepper::new(&s).with_replay(false).collect();
    let counted = events
        .iter()
        .filter(|e| matches!(e, Event::Impact { .. } | Event::Release { .. }))
        .count()
        + events
            .iter()
            .skip(2) // the stick at the start of the run is not counted
            .filter(|e| matches!(e, Event::StickStart { .. }))
            .count();
    assert_eq!(counted, 17);
    assert!(matches!(
        events.last(),
        Some(Event::BudgetSpent { budget: 17, .. })
    ));
}

#[test]
fn a_finished_stepper_repeats_its_terminal_event_and_the_iterator_ends() {
    let s = scenario(json!({"run": {"record_periods": 3}}));
    let mut st = Stepper::new(&s);
    let n = st.by_ref().count();
    assert!(n > 3);
    assert_eq!(st.next(), None);
    assert_eq!(st.step(), Event::End { period: 3 });
    assert_eq!(st.step(), Event::End { period: 3 });
}

/// A one-harmonic pair with m = 1 kg (so that F/m = F exactly) and drag `F = A / gamma`, where
/// `A = R_d H ω` is computed as the drive computes it: the threshold ratio is Γ = A m / F.
fn at_threshold(gamma: f64, periods: u32) -> (Scenario, f64) {
    let (rd, h, t) = (0.01415, std::f64::consts::TAU, 0.08);
    let acc = rd * h * (std::f64::consts::TAU / t);
    let f = if gamma == 1.0 { acc } else { acc / gamma };
    let s = scenario(json!({"pair": {"mass": 1.0, "drag_force": f},
        "run": {"record_periods": periods}}));
    (s, acc)
}

#[test]
fn the_rattle_threshold_is_exact_on_both_sides() {
    // Γ = 1 exactly: h = A cos θ + A ≥ 0 touches 0 at θ = π, where it rounds to 0 over a
    // plateau. The drive never decelerates faster than the drag: no release, no impact.
    let (s, acc) = at_threshold(1.0, 20);
    assert_eq!(Drive::new(&s).drag_acc, acc);
    for gamma in [1.0, 1.0 - 1e-6, 1.0 - 1e-12] {
        let (s, _) = at_threshold(gamma, 20);
        for e in stream(&s, true) {
            assert!(
                !matches!(e, Event::Impact { .. } | Event::Release { .. }),
                "Γ = {gamma}: {e:?}"
            );
        }
    }
    // Just below by one rounding step of F: still nothing.
    let (s, acc) = at_threshold(1.0, 5);
    let mut just_below = s.clone();
    just_below.pair = crate::model::GearPair::new(
        s.pair.driver_radius,
        1.0,
        s.pair.backlash,
        s.pair.restitution,
        f64::from_bits(acc.to_bits() + 1),
    )
    .unwrap();
    assert!(stream(&just_below, true)
        .iter()
        .all(|e| !matches!(e, Event::Impact { .. })));
    // Γ = 1 + 1e-6: the idler leaves the flank where −ÿ first exceeds F/m,
    // at θ = π − arccos(1/Γ), every period, and impacts.
    let gamma = 1.0 + 1e-6;
    let (s, _) = at_threshold(gamma, 20);
    let omega = std::f64::consts::TAU / 0.08;
    let theta_r = std::f64::consts::PI - (1.0 / gamma).acos();
    let events = stream(&s, true);
    let releases: Vec<f64> = events
        .iter()
        .filter_map(|e| match *e {
            Event::Release {
                phase, flank: 0, ..
            } => Some(phase),
            _ => None,
        })
        .collect();
    assert_eq!(releases.len(), 20);
    for tau in releases {
        assert!((omega * tau - theta_r).abs() < 1e-9, "{tau}");
    }
    let impacts = events
        .iter()
        .filter(|e| matches!(e, Event::Impact { .. }))
        .count();
    assert!(impacts >= 20, "{impacts}");
}

#[test]
fn a_drive_beyond_the_range_of_f64_is_refused_naming_the_field() {
    // F/m = 1e300 N / 1e-300 kg overflows; 2π/T overflows for T = 1e-308 s; R_d H ω overflows
    // for H = 1e300 rad/s with R_d = 1e10 m; ω³ alone overflows for T = 1e-300 s. Each is
    // refused naming the field, by the document's limits (docs/formats.md "Limits") or, for a
    // scenario that passes them, by the solver before any event search.
    let cases = [
        (
            json!({"pair": {"mass": 1e-300, "drag_force": 1e300}}),
            "pair.drag_force",
        ),
        (
            json!({"excitation": {"period": 1e-308}}),
            "excitation.period",
        ),
        (
            json!({"excitation": {"period": 1e-300}}),
            "excitation.period",
        ),
        (
            json!({"excitation": {"period": 1e300}}),
            "excitation.period",
        ),
        (
            json!({"pair": {"driver_radius": 1e10},
                   "excitation": {"harmonics": [{"order": 1, "amplitude": 0.0},
                                                {"order": 1, "amplitude": 1e300}]}}),
            "excitation.harmonics[1].amplitude",
        ),
    ];
    for (over, field) in cases {
        let e = match Scenario::from_json(&document(&over).to_string()) {
            Err(p) => crate::error::Error::Param(p),
            Ok(s) => crate::solver::simulate(&s).unwrap_err(),
        };
        match e {
            crate::error::Error::Param(p) => assert_eq!(p.field(), field, "{p}"),
            other => panic!("{field}: {other}"),
        }
    }
    // A period inside the document's range whose time resolution 1e-15 T cannot resolve a gap
    // crossed in √(2j/M) (M = F/m + R_d H ω ≈ 700 m/s² for m = 1 g): the solver refuses it,
    // with the limit 1e9 · √(2j/M) ≈ 9.3e5 s < T = 1e6 s.
    let s = scenario(json!({"pair": {"mass": 0.001}, "excitation": {"period": 1e6}}));
    match crate::solver::simulate(&s).unwrap_err() {
        crate::error::Error::Param(crate::error::ParamError::OutOfRange {
            field, allowed, ..
        }) => {
            assert_eq!(field, "excitation.period");
            let m = 0.7 / 0.001 + 0.01415 * std::f64::consts::TAU * (std::f64::consts::TAU / 1e6);
            let limit = 1e9 * (2.0 * 0.0003 / m).sqrt();
            let (upper, _) = allowed.upper().unwrap();
            assert!((upper / limit - 1.0).abs() < 1e-12, "{upper} vs {limit}");
        }
        other => panic!("{other}"),
    }
}
