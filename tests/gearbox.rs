//! Gearbox rattle noise (paper (11)–(13), docs/model.md section 4): expectations from the level
//! formulas, the kinematics of the two shafts, and the paper's published worst case.

use rattlelab::model::gearbox::Gearbox;
use rattlelab::noise::gearbox::evaluate;
use rattlelab::scenario::GEARBOX_PRESETS;
use rattlelab::{simulate, Scenario};
use serde_json::{json, Value};

fn table2() -> Value {
    serde_json::from_str(GEARBOX_PRESETS[0].1).unwrap()
}

fn gearbox(v: &Value) -> Gearbox {
    Gearbox::from_json(&v.to_string()).expect("valid gearbox")
}

#[test]
fn without_impacts_every_level_is_l_basic_and_every_total_adds_10_lg_n_minus_1() {
    let mut v = table2();
    for st in v["stages"].as_array_mut().unwrap() {
        st["drag_force"] = json!(50.0); // far above every idler's rattle threshold
    }
    let g = gearbox(&v);
    let r = evaluate(&g).unwrap();
    let n = 5.0f64;
    for s in &r.speeds {
        for i in &s.idlers {
            assert_eq!(i.max_abs_intensity, 0.0);
            assert_eq!(i.level_db, g.l_basic());
        }
        assert!((s.total_db - (g.l_basic() + 10.0 * (n - 1.0).log10())).abs() < 1e-12);
        assert_eq!(s.total_db, s.floor_db);
    }
}

#[test]
fn two_identical_rattling_idlers_add_3_0103_db_and_the_engaged_idler_is_silent() {
    let mut v = table2();
    let stages = v["stages"].as_array_mut().unwrap();
    stages.truncate(3);
    stages[2] = stages[1].clone(); // two identical output-shaft idlers
    let r = evaluate(&gearbox(&v)).unwrap();
    let s1 = &r.speeds[0];
    assert_eq!(
        s1.idlers.iter().map(|i| i.stage).collect::<Vec<_>>(),
        vec![2, 3]
    );
    let one = s1.idlers[0].level_db;
    assert_eq!(s1.idlers[1].level_db, one);
    assert!((s1.total_db - one - 10.0 * 2f64.log10()).abs() < 1e-12);
    assert!((10.0 * 2f64.log10() - 3.0103).abs() < 5e-5);
    for s in &r.speeds {
        assert!(s.idlers.iter().all(|i| i.stage != s.speed));
        assert_eq!(s.idlers.len(), 2);
    }
    // Identical runs are computed once: 3 speeds × 2 idlers, but the two output-shaft idlers
    // are equal and see one drive in every speed.
    assert!(r.simulations < 6);
}

/// A single pair built by hand from the Table 2 numbers, independently of the gearbox code.
fn pair_by_hand(fixed_teeth: f64, idler_teeth: f64, mass: f64, drag: f64, h: f64) -> Scenario {
    let a = 0.064125;
    let doc = json!({
        "pair": {"driver_radius": a * fixed_teeth / (fixed_teeth + idler_teeth), "mass": mass,
                 "backlash": 0.0002, "restitution": 0.65, "drag_force": drag},
        "excitation": {"period": 0.08, "harmonics": [{"order": 1, "amplitude": h, "phase": 0.0}]},
        "run": {"transient_periods": 200, "record_periods": 100}
    });
    Scenario::from_json(&doc.to_string()).unwrap()
}

#[test]
fn shaft_kinematics_give_each_idler_the_drive_of_a_hand_built_pair() {
    let r = evaluate(&gearbox(&table2())).unwrap();
    let h = std::f64::consts::TAU;
    // Stage 1's idler (output shaft, driven by Z1p = 11 on the input shaft) sees the input's
    // excitation in every speed in which it rattles.
    let alone = simulate(&pair_by_hand(11.0, 36.0, 0.1659, 0.3318, h)).unwrap();
    for s in r.speeds.iter().filter(|s| s.speed != 1) {
        let i = s.idlers.iter().find(|i| i.stage == 1).unwrap();
        let rel = (i.max_abs_intensity / alone.summary.max_abs_intensity - 1.0).abs();
        assert!(rel < 1e-12, "speed {}", s.speed);
    }
    // Stage 4's idler (input shaft, driven by Z4g = 34 on the output shaft) sees the output
    // shaft's fluctuation: the input's times the engaged ratio z_in/z_out.
    for (speed, ratio) in [
        (1, 11.0 / 36.0),
        (2, 19.0 / 36.0),
        (3, 29.0 / 36.0),
        (5, 41.0 / 31.0),
    ] {
        let by_hand = simulate(&pair_by_hand(34.0, 37.0, 0.3608, 0.7216, h * ratio)).unwrap();
        let s = &r.speeds[speed - 1];
        assert!((s.ratio - ratio).abs() < 1e-15);
        let i = s.idlers.iter().find(|i| i.stage == 4).unwrap();
        let rel = (i.max_abs_intensity / by_hand.summary.max_abs_intensity - 1.0).abs();
        assert!(
            rel < 1e-12,
            "speed {speed}: {} vs {}",
            i.max_abs_intensity,
            by_hand.summary.max_abs_intensity
        );
    }
}

#[test]
fn the_worst_case_is_the_loudest_speed_and_levels_follow_paper_11() {
    let g = gearbox(&table2());
    let r = evaluate(&g).unwrap();
    let max = r
        .speeds
        .iter()
        .map(|s| s.total_db)
        .fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(r.worst_db, max);
    assert_eq!(r.speeds[r.worst_speed - 1].total_db, max);
    for s in &r.speeds {
        for i in &s.idlers {
            let base = 10f64.powf(0.1 * g.l_basic());
            let expected = 10.0 * (g.k() * i.max_abs_intensity + base).log10();
            assert!((i.level_db - expected).abs() < 1e-12);
        }
        let loudest = s
            .idlers
            .iter()
            .map(|i| i.level_db)
            .fold(f64::NEG_INFINITY, f64::max);
        let dom = s
            .idlers
            .iter()
            .find(|i| i.stage == s.dominant_stage)
            .unwrap();
        assert_eq!(dom.level_db, loudest);
    }
}

#[test]
fn the_table2_noise_constants_are_the_fit_to_the_papers_initial_totals() {
    let g = gearbox(&table2());
    let r = evaluate(&g).unwrap();
    let paper = [75.49, 74.55, 77.41, 74.94, 75.91];
    let fit = rattlelab::noise::fit::fit_noise(&r, &paper, "targets").unwrap();
    assert!((fit.k / g.k() - 1.0).abs() < 1e-9, "{} vs {}", fit.k, g.k());
    assert!((fit.l_basic - g.l_basic()).abs() < 1e-9);
    for (s, t) in r.speeds.iter().zip(&fit.totals_db) {
        assert!((s.total_db - t).abs() < 1e-9);
    }
    // Every idler rattles in the preset.
    assert!(r
        .speeds
        .iter()
        .all(|s| s.idlers.iter().all(|i| i.max_abs_intensity > 0.0)));
}

#[test]
fn larger_impacts_give_louder_levels() {
    // A heavier idler hits harder (I = m(1 + r)(ẏ − ẋ⁻)); its level rises.
    let mut v = table2();
    let base = evaluate(&gearbox(&v)).unwrap();
    v["stages"][3]["mass"] = json!(0.7216);
    v["stages"][3]["drag_force"] = json!(1.4432); // same drag deceleration
    let heavy = evaluate(&gearbox(&v)).unwrap();
    let lvl = |r: &rattlelab::noise::gearbox::GearboxNoise| {
        let i = r.speeds[0]
            .idlers
            .iter()
            .find(|i| i.stage == 4)
            .unwrap()
            .clone();
        (i.max_abs_intensity, i.level_db)
    };
    let (i0, l0) = lvl(&base);
    let (i1, l1) = lvl(&heavy);
    assert!(i1 > i0 && l1 > l0);
}

#[test]
fn validation_names_the_stage_and_the_field() {
    let mut v = table2();
    v["stages"][2]["backlash"] = json!(-1e-4);
    let e = Gearbox::from_json(&v.to_string()).unwrap_err();
    assert_eq!(e.field(), "stages[2].backlash");
    assert!(e.to_string().contains("greater than 0 m"));

    let mut v = table2();
    v["stages"][0]["restitution"] = json!(1.5);
    assert_eq!(
        Gearbox::from_json(&v.to_string()).unwrap_err().field(),
        "stages[0].restitution"
    );

    let mut v = table2();
    v["stages"][1]["inertia"] = json!(1e-4);
    assert!(Gearbox::from_json(&v.to_string())
        .unwrap_err()
        .to_string()
        .contains("stages[1].mass"));

    let mut v = table2();
    v["stages"][1]["mass_kg"] = json!(1);
    assert!(Gearbox::from_json(&v.to_string())
        .unwrap_err()
        .to_string()
        .contains("mass_kg"));

    let mut v = table2();
    v.as_object_mut().unwrap().remove("center_distance");
    assert_eq!(
        Gearbox::from_json(&v.to_string()).unwrap_err().field(),
        "stages[0].fixed_radius"
    );
}

#[test]
fn the_engine_builds_the_cycle_harmonics() {
    // 4-cylinder four-stroke at 1500 rpm: one cycle is 80 ms, the firing order (2 per rev) is
    // harmonic 4 of the cycle: 50 Hz.
    let mut v = table2();
    v.as_object_mut().unwrap().remove("excitation");
    v["engine"] = json!({"rpm": 1500, "cylinders": 4, "firing_amplitude": 3.0});
    let g = gearbox(&v);
    assert!((g.excitation().period() - 0.08).abs() < 1e-15);
    assert_eq!(g.excitation().harmonics().len(), 1);
    assert_eq!(g.excitation().harmonics()[0].order, 4);
    assert!((g.excitation().omega(0) / std::f64::consts::TAU - 50.0).abs() < 1e-9);
    v["engine"] =
        json!({"rpm": 1500, "cylinders": 4, "orders": [{"order": 0.75, "amplitude": 1.0}]});
    assert_eq!(
        Gearbox::from_json(&v.to_string()).unwrap_err().field(),
        "engine.orders[0].order"
    );
}

#[test]
fn signed_drag_per_speed_starts_the_idler_on_the_flank_it_presses() {
    let mut v = table2();
    v["stages"][0]["drag_force_by_speed"] = json!([null, -0.3318, 0.3318, 0.3318, 0.3318]);
    let g = gearbox(&v);
    let s = g.idler_scenario(1, 2);
    assert_eq!(s.pair().drag_force(), -0.3318);
    assert_eq!(s.run().initial.map(|i| i.z), Some(0.0002));
    let r = evaluate(&g).unwrap();
    let forward = r.speeds[1].idlers.iter().find(|i| i.stage == 1).unwrap();
    assert!(forward.max_abs_intensity > 0.0);
}
