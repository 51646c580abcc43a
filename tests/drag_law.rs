//! The drag law under a mass change (docs/model.md section 4, "Drag under a design change"):
//! with `"deceleration"` the relative motion z(t) of an idler depends on F/m alone, so changing its
//! mass through `stages[i].mass` leaves every impact time unchanged and scales every intensity
//! `I = −m (1 + r) ż` with the mass; with `"force"` (and `"torque"`, no radius changing) F stays
//! and F/m changes.

use rattlelab::doc::parameter::{PairQuantity, Parameter};
use rattlelab::model::gearbox::{DragLaw, Gearbox};
use rattlelab::noise::gearbox::evaluate;
use rattlelab::scenario::GEARBOX_PRESETS;
use rattlelab::simulate;
use serde_json::{json, Value};

fn doc(law: &str) -> Value {
    let mut v: Value = serde_json::from_str(GEARBOX_PRESETS[0].1).unwrap();
    v["drag_law"] = json!(law);
    v["run"] = json!({ "transient_periods": 40, "record_periods": 20 });
    v
}

fn gearbox(v: &Value) -> Gearbox {
    Gearbox::from_json(&v.to_string()).unwrap()
}

/// Stage 4's idler (index 3) in speed 1, before and after its mass is scaled by `scale`.
fn stage4(v: &Value, scale: f64) -> (Gearbox, Gearbox) {
    let g = gearbox(v);
    let mut h = g.clone();
    let m = g.stages()[3].mass();
    Parameter::Stage(3, PairQuantity::Mass).set_gearbox(&mut h, m * scale);
    (g, h)
}

#[test]
fn under_deceleration_the_motion_is_mass_free_and_intensities_scale_with_the_mass() {
    for scale in [0.5, 2.0] {
        // A power of two: F·s / (m·s) is F/m to the last bit, so the motion is the same run.
        let (g, h) = stage4(&doc("deceleration"), scale);
        let (a, b) = (g.idler_scenario(4, 1), h.idler_scenario(4, 1));
        assert_eq!(b.pair().mass(), scale * a.pair().mass());
        assert_eq!(b.pair().drag_force(), scale * a.pair().drag_force());
        let (sa, sb) = (simulate(&a).unwrap(), simulate(&b).unwrap());
        assert!(!sa.impacts.is_empty());
        assert_eq!(sa.impacts.len(), sb.impacts.len());
        for (x, y) in sa.impacts.iter().zip(&sb.impacts) {
            assert_eq!(
                (x.t, x.flank, x.relative_speed),
                (y.t, y.flank, y.relative_speed)
            );
            assert_eq!(y.intensity, scale * x.intensity);
        }
        // The whole gearbox: stage 4's largest intensity scales in every speed it rattles in,
        // every other idler is untouched.
        let (rg, rh) = (evaluate(&g).unwrap(), evaluate(&h).unwrap());
        for (sg, sh) in rg.speeds.iter().zip(&rh.speeds) {
            for (ig, ih) in sg.idlers.iter().zip(&sh.idlers) {
                let expected = if ig.stage == 4 { scale } else { 1.0 };
                assert_eq!(ih.max_abs_intensity, expected * ig.max_abs_intensity);
                assert_eq!(ih.impacts_per_period, ig.impacts_per_period);
            }
        }
    }
}

#[test]
fn under_deceleration_any_mass_keeps_the_drag_deceleration() {
    // Not a power of two: F/m agrees to rounding, and the motion over a short run with it.
    let (g, h) = stage4(&doc("deceleration"), 0.7);
    let (a, b) = (g.idler_scenario(4, 2), h.idler_scenario(4, 2));
    let (da, db) = (
        a.pair().drag_force() / a.pair().mass(),
        b.pair().drag_force() / b.pair().mass(),
    );
    assert!((db / da - 1.0).abs() < 1e-15);
    let (sa, sb) = (simulate(&a).unwrap(), simulate(&b).unwrap());
    let first: Vec<_> = sa.impacts.iter().take(20).collect();
    for (x, y) in first.iter().zip(&sb.impacts) {
        assert!((x.t - y.t).abs() < 1e-9 * x.t, "{} vs {}", x.t, y.t);
        assert!((y.intensity / x.intensity - 0.7).abs() < 1e-6);
    }
}

#[test]
fn under_force_and_torque_the_drag_force_stays_and_f_over_m_changes() {
    for law in ["force", "torque"] {
        let (g, h) = stage4(&doc(law), 0.5);
        for e in [1, 2, 3, 5] {
            let (a, b) = (g.idler_scenario(4, e), h.idler_scenario(4, e));
            assert_eq!(b.pair().drag_force(), a.pair().drag_force());
            // F/m doubles: the lighter idler is pressed back twice as hard.
            let ratio = (b.pair().drag_force() / b.pair().mass())
                / (a.pair().drag_force() / a.pair().mass());
            assert!((ratio - 2.0).abs() < 1e-12);
        }
        let (a, b) = (g.idler_scenario(4, 1), h.idler_scenario(4, 1));
        let (sa, sb) = (simulate(&a).unwrap(), simulate(&b).unwrap());
        // Not the mass-scaled copy of the heavier idler's motion.
        let copy = sa.impacts.len() == sb.impacts.len()
            && sa.impacts.iter().zip(&sb.impacts).all(|(x, y)| x.t == y.t);
        assert!(!copy, "{law}: the motion should change with F/m");
    }
}

#[test]
fn the_default_is_force_and_a_stage_may_override_the_document() {
    let mut v = doc("force");
    v.as_object_mut().unwrap().remove("drag_law");
    let g = gearbox(&v);
    assert!(g.stages().iter().all(|s| s.drag_law() == DragLaw::Force));
    v["stages"][2]["drag_law"] = json!("deceleration");
    let drags = [0.5, 0.4, 0.3, 0.2, 0.1];
    v["stages"][2]["drag_force_by_speed"] = json!([0.5, 0.4, null, -0.2, 0.1]);
    let mut g = gearbox(&v);
    assert_eq!(g.stages()[2].drag_law(), DragLaw::Deceleration);
    let before: Vec<f64> = g.stages().iter().map(|s| s.drag_by_speed()[0]).collect();
    for i in 0..5 {
        let m = g.stages()[i].mass();
        Parameter::Stage(i, PairQuantity::Mass).set_gearbox(&mut g, 0.5 * m);
    }
    for (i, s) in g.stages().iter().enumerate() {
        let expected = if i == 2 { 0.5 } else { 1.0 };
        assert_eq!(s.drag_by_speed()[0], expected * before[i]);
    }
    // Every per-speed entry scales, the signed ones too (the engaged speed's entry is unused).
    let by = g.stages()[2].drag_by_speed();
    for e in [0, 1, 3, 4] {
        let given = if e == 3 { -0.2 } else { drags[e] };
        assert_eq!(by[e], 0.5 * given);
    }
}

#[test]
fn an_unknown_drag_law_is_named() {
    let mut v = doc("force");
    v["drag_law"] = json!("mass");
    let e = Gearbox::from_json(&v.to_string()).unwrap_err();
    assert!(e.field().contains("drag_law"), "{e}");
    let mut v = doc("force");
    v["stages"][1]["drag_law"] = json!(1);
    let e = Gearbox::from_json(&v.to_string()).unwrap_err();
    assert!(e.field().contains("stages[1].drag_law"), "{e}");
}
