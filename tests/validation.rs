//! Scenario validation: every bad value is rejected with the field's scenario path and its
//! allowed range; both forms of one quantity are an error; unknown fields are errors.

use rattlelab::error::ParamError;
use rattlelab::model::{Excitation, GearPair, Harmonic};
use rattlelab::scenario::preset;
use rattlelab::Scenario;
use serde_json::{json, Value};

fn table1() -> Value {
    serde_json::from_str(preset("table1").unwrap()).unwrap()
}

fn with(path: &[&str], value: Value) -> Result<Scenario, ParamError> {
    let mut doc = table1();
    let mut node = &mut doc;
    for key in &path[..path.len() - 1] {
        node = if let Ok(i) = key.parse::<usize>() {
            &mut node[i]
        } else {
            &mut node[*key]
        };
    }
    node[path[path.len() - 1]] = value;
    Scenario::from_json(&doc.to_string())
}

fn rejects(path: &[&str], value: Value, field: &str, words: &str) {
    let err = with(path, value.clone()).expect_err("must be rejected");
    assert_eq!(err.field(), field, "{value}: {err}");
    let msg = err.to_string();
    assert!(msg.contains(field) && msg.contains(words), "message: {msg}");
}

#[test]
fn the_table1_preset_is_valid_and_derives_the_mass_from_the_inertia() {
    let s = Scenario::from_json(preset("table1").unwrap()).unwrap();
    // m = I_g / R_i² (paper (3)): 876 kg·mm² / (49.975 mm)².
    assert!((s.pair().mass() - 876e-6 / 0.049975f64.powi(2)).abs() < 1e-12);
    assert_eq!(s.pair().drag_force(), 0.7);
    // Default chatter speed 1e-3 · R_d · Σ H.
    assert!((s.run().chatter_speed - 1e-3 * 0.01415 * std::f64::consts::TAU).abs() < 1e-18);
    // The normalised document reads back to the same scenario.
    assert_eq!(Scenario::from_json(&s.to_json()).unwrap(), s);
}

#[test]
fn non_positive_sizes_are_rejected_with_the_field_and_range() {
    for v in [0.0, -1e-3] {
        rejects(
            &["pair", "driver_radius"],
            json!(v),
            "pair.driver_radius",
            "greater than 0 m",
        );
        rejects(
            &["pair", "backlash"],
            json!(v),
            "pair.backlash",
            "greater than 0 m",
        );
        rejects(
            &["excitation", "period"],
            json!(v),
            "excitation.period",
            "greater than 0 s",
        );
        rejects(
            &["pair", "inertia"],
            json!(v),
            "pair.inertia",
            "greater than 0",
        );
        rejects(
            &["pair", "idler_radius"],
            json!(v),
            "pair.idler_radius",
            "greater than 0 m",
        );
    }
}

#[test]
fn restitution_outside_zero_one_and_negative_drag_are_rejected() {
    rejects(
        &["pair", "restitution"],
        json!(1.01),
        "pair.restitution",
        "between 0 and 1",
    );
    rejects(
        &["pair", "restitution"],
        json!(-0.1),
        "pair.restitution",
        "between 0 and 1",
    );
    rejects(
        &["pair", "drag_force"],
        json!(-0.1),
        "pair.drag_force",
        "at least 0 N",
    );
    assert!(with(&["pair", "restitution"], json!(1.0)).is_ok());
    assert!(with(&["pair", "restitution"], json!(0.0)).is_ok());
    assert!(with(&["pair", "drag_force"], json!(0.0)).is_ok());
}

#[test]
fn harmonic_orders_must_be_whole_numbers_of_at_least_one() {
    let f = "excitation.harmonics[0].order";
    rejects(
        &["excitation", "harmonics", "0", "order"],
        json!(0),
        f,
        "whole number",
    );
    rejects(
        &["excitation", "harmonics", "0", "order"],
        json!(1.5),
        f,
        "whole number",
    );
    let a = "excitation.harmonics[0].amplitude";
    rejects(
        &["excitation", "harmonics", "0", "amplitude"],
        json!(-1.0),
        a,
        "at least 0 rad/s",
    );
}

#[test]
fn both_forms_of_one_quantity_are_an_error() {
    let mut doc = table1();
    doc["pair"]["mass"] = json!(0.35);
    let err = Scenario::from_json(&doc.to_string()).unwrap_err();
    assert!(matches!(err, ParamError::Conflict { .. }), "{err}");
    assert!(err.to_string().contains("pair.mass") && err.to_string().contains("pair.inertia"));

    let mut doc = table1();
    doc["pair"]["drag_torque"] = json!(0.03);
    let err = Scenario::from_json(&doc.to_string()).unwrap_err();
    assert!(err.to_string().contains("pair.drag_force") && err.to_string().contains("drag_torque"));

    let mut doc = table1();
    doc["pair"].as_object_mut().unwrap().remove("idler_radius");
    let err = Scenario::from_json(&doc.to_string()).unwrap_err();
    assert_eq!(err.field(), "pair.idler_radius");
}

#[test]
fn drag_torque_converts_through_the_idler_radius() {
    let mut doc = table1();
    doc["pair"].as_object_mut().unwrap().remove("drag_force");
    doc["pair"]["drag_torque"] = json!(0.035);
    let s = Scenario::from_json(&doc.to_string()).unwrap();
    assert!((s.pair().drag_force() - 0.035 / 0.049975).abs() < 1e-12); // F = C / R_i, paper (3)
}

#[test]
fn unknown_fields_and_wrong_types_name_their_place() {
    let mut doc = table1();
    doc["pair"]["backlash_mm"] = json!(0.3);
    let err = Scenario::from_json(&doc.to_string()).unwrap_err();
    assert!(err.to_string().contains("backlash_mm"), "{err}");
    assert!(err.field().starts_with("pair"), "{}", err.field());

    let mut doc = table1();
    doc["excitation"]["period"] = json!("fast");
    let err = Scenario::from_json(&doc.to_string()).unwrap_err();
    assert_eq!(err.field(), "excitation.period");

    assert!(Scenario::from_json("{ not json").is_err());
}

#[test]
fn the_initial_state_must_lie_in_the_backlash_and_not_point_into_a_flank() {
    rejects(
        &["run", "initial"],
        json!({"z": -1e-6, "z_dot": 0.0}),
        "run.initial.z",
        "between 0",
    );
    rejects(
        &["run", "initial"],
        json!({"z": 1e-3, "z_dot": 0.0}),
        "run.initial.z",
        "between 0",
    );
    rejects(
        &["run", "initial"],
        json!({"z": 0.0, "z_dot": -0.1}),
        "run.initial.z_dot",
        "at least 0",
    );
    rejects(
        &["run", "initial"],
        json!({"z": 0.0003, "z_dot": 0.1}),
        "run.initial.z_dot",
        "at most 0",
    );
}

#[test]
fn run_limits_are_checked() {
    rejects(
        &["run", "record_periods"],
        json!(0),
        "run.record_periods",
        "whole number",
    );
    rejects(
        &["run", "transient_periods"],
        json!(-1),
        "run.transient_periods",
        "whole number",
    );
    rejects(
        &["run", "record_periods"],
        json!(2.5),
        "run.record_periods",
        "whole number",
    );
    rejects(
        &["run", "record_periods"],
        json!(2e7),
        "run.record_periods",
        "whole number",
    );
    rejects(
        &["run", "max_events"],
        json!(0),
        "run.max_events",
        "whole number",
    );
    rejects(
        &["run", "chatter_speed"],
        json!(-1.0),
        "run.chatter_speed",
        "at least 0 m/s",
    );
}

#[test]
fn nan_and_infinities_are_rejected_by_the_model_constructors() {
    // JSON cannot carry NaN or ∞; the Rust API can.
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let e = GearPair::new(0.01, bad, 3e-4, 0.65, 0.7).unwrap_err();
        assert_eq!(e.field(), "pair.mass");
        assert!(e.to_string().contains("finite"));
        let e = GearPair::new(0.01, 0.35, 3e-4, bad, 0.7).unwrap_err();
        assert_eq!(e.field(), "pair.restitution");
        let e = GearPair::new(0.01, 0.35, 3e-4, 0.65, bad).unwrap_err();
        assert_eq!(e.field(), "pair.drag_force");
        let e = Excitation::new(bad, vec![]).unwrap_err();
        assert_eq!(e.field(), "excitation.period");
        let h = Harmonic {
            order: 1,
            amplitude: 1.0,
            phase: bad,
        };
        let e = Excitation::new(0.08, vec![h]).unwrap_err();
        assert_eq!(e.field(), "excitation.harmonics[0].phase");
    }
}
