//! The design problem's additions (issue 12 item 2): the operating envelope (Y_r is the worst
//! total over speeds and cases), the active set at a design, reference designs evaluated like
//! `rattlelab gearbox`, the paper-optimum preset, and the work estimate's factor for the cases.

use rattlelab::doc::presets::{lookup, GEARBOX_PRESETS, OPTIMIZE_PRESETS};
use rattlelab::model::gearbox::Gearbox;
use rattlelab::noise::gearbox::evaluate;
use rattlelab::optim::gearbox::{reference_designs, Design, GearboxDesign, OptimizeFile};
use rattlelab::optim::problem::{active_set, Side};
use rattlelab::optim::{Bounds, DifferentialEvolution, FnProblem, Problem, Stopping};
use rattlelab::scenario::parse_file;
use serde_json::{json, Value};

fn preset(name: &str) -> Value {
    serde_json::from_str(lookup(GEARBOX_PRESETS, name).unwrap()).unwrap()
}

fn validate(
    d: &Value,
) -> Result<rattlelab::optim::gearbox::Optimization, rattlelab::error::ParamError> {
    parse_file::<OptimizeFile>(&d.to_string())?.validate()
}

/// Two masses as variables, short runs, and two operating cases.
fn envelope_doc() -> Value {
    json!({
        "gearbox": "table2-gearbox",
        "variables": [
            {"parameter": "stages[3].mass", "lower": 0.1, "upper": 0.4},
            {"parameter": "stages[4].mass", "lower": 0.1, "upper": 0.4}
        ],
        "envelope": [
            {"name": "cold", "excitation_scale": 1.0, "drag_scale": 1.5},
            {"name": "hot, rough", "excitation_scale": 1.3, "drag_scale": 0.5}
        ],
        "algorithms": ["de"],
        "budget": 10,
        "run": {"transient_periods": 30, "record_periods": 10}
    })
}

/// The Table 2 gearbox document with the design's masses, every drag force times `drag` and
/// every harmonic amplitude times `excitation` (the drag forces of the changed masses first
/// follow them, as the preset's drag law says), and the short runs of [`envelope_doc`]: the
/// envelope case written out by hand.
fn case_by_hand(masses: [f64; 2], excitation: f64, drag: f64) -> Gearbox {
    let mut g = preset("table2-gearbox");
    assert_eq!(g["drag_law"], json!("deceleration"));
    for (i, m) in [(3, masses[0]), (4, masses[1])] {
        // The preset's drag law: the drag force follows the mass (F = F₀ (m / m₀)).
        let (f0, m0) = (
            g["stages"][i]["drag_force"].as_f64().unwrap(),
            g["stages"][i]["mass"].as_f64().unwrap(),
        );
        g["stages"][i]["mass"] = json!(m);
        g["stages"][i]["drag_force"] = json!(f0 * (m / m0));
    }
    for st in g["stages"].as_array_mut().unwrap() {
        let f = st["drag_force"].as_f64().unwrap();
        st["drag_force"] = json!(f * drag);
    }
    for h in g["excitation"]["harmonics"].as_array_mut().unwrap() {
        let a = h["amplitude"].as_f64().unwrap();
        h["amplitude"] = json!(a * excitation);
    }
    g["run"] = json!({"transient_periods": 30, "record_periods": 10});
    Gearbox::from_json(&g.to_string()).unwrap()
}

#[test]
fn the_objective_is_the_worst_total_over_the_speeds_and_the_envelope_cases() {
    let opt = validate(&envelope_doc()).unwrap();
    let x = [0.2, 0.3];
    let cold = evaluate(&case_by_hand(x, 1.0, 1.5)).unwrap();
    let hot = evaluate(&case_by_hand(x, 1.3, 0.5)).unwrap();
    let y = GearboxDesign::new(&opt).objective(&x).unwrap();
    assert_eq!(y, cold.worst_db.max(hot.worst_db));
    let d = Design::evaluate(&opt, x.to_vec()).unwrap();
    assert_eq!(d.worst_db, y);
    assert_eq!(d.cases.len(), 2);
    assert_eq!(d.cases[0].worst_db, cold.worst_db);
    assert_eq!(d.cases[1].worst_db, hot.worst_db);
    let (worst, other) = if hot.worst_db > cold.worst_db {
        ("hot, rough", &cold)
    } else {
        ("cold", &hot)
    };
    assert_eq!(d.worst_case.as_deref(), Some(worst));
    let worst_totals: Vec<f64> = if worst == "cold" { &cold } else { &hot }
        .speeds
        .iter()
        .map(|s| s.total_db)
        .collect();
    assert_eq!(d.totals_db, worst_totals);
    assert!(other.worst_db <= d.worst_db);
    // More excitation and less drag: the rougher case is the louder one here.
    assert!(
        hot.worst_db > cold.worst_db,
        "{} {}",
        hot.worst_db,
        cold.worst_db
    );
}

#[test]
fn without_an_envelope_the_design_is_the_gearbox_as_written() {
    let mut d = envelope_doc();
    d.as_object_mut().unwrap().remove("envelope");
    let opt = validate(&d).unwrap();
    let x = [0.2, 0.3];
    let design = Design::evaluate(&opt, x.to_vec()).unwrap();
    assert_eq!(
        design.worst_db,
        evaluate(&case_by_hand(x, 1.0, 1.0)).unwrap().worst_db
    );
    assert!(design.cases.is_empty() && design.worst_case.is_none());
    let v = serde_json::to_value(&design).unwrap();
    assert!(v.get("cases").is_none() && v.get("worst_case").is_none());
}

#[test]
fn the_envelope_multiplies_the_work_estimate_by_its_number_of_cases() {
    let with = validate(&envelope_doc()).unwrap();
    let mut d = envelope_doc();
    d.as_object_mut().unwrap().remove("envelope");
    let without = validate(&d).unwrap();
    assert_eq!(with.work_estimate(), 2 * without.work_estimate());
    assert_eq!(
        with.budget_limits().work_per_evaluation,
        2 * without.budget_limits().work_per_evaluation
    );
}

#[test]
fn bad_envelopes_and_references_name_the_field() {
    let cases = [
        (
            json!({"envelope": [{"name": "a", "drag_scale": -1}]}),
            "envelope[0].drag_scale",
        ),
        (
            json!({"envelope": [{"name": "a", "excitation_scale": 11}]}),
            "envelope[0].excitation_scale",
        ),
        (
            json!({"envelope": [{"name": "a"}, {"name": "a"}]}),
            "envelope[1].name",
        ),
        (json!({"envelope": [{"name": " "}]}), "envelope[0].name"),
        (
            json!({"reference": [{"name": "r", "values": [{"parameter": "stages[0].mass", "value": 0.2}]}]}),
            "reference[0].values[0].parameter",
        ),
        (
            json!({"reference": [{"name": "r", "values": [{"parameter": "stages[3].mass", "value": -0.2}]}]}),
            "reference[0].values[0].value",
        ),
        (
            json!({"reference": [{"name": "r", "values": [
                {"parameter": "stages[3].mass", "value": 0.2},
                {"parameter": "stages[3].mass", "value": 0.3}
            ]}]}),
            "reference[0].values[1].parameter",
        ),
        (
            json!({"reference": [{"name": "r", "values": []}, {"name": "r", "values": []}]}),
            "reference[1].name",
        ),
    ];
    for (extra, field) in cases {
        let mut d = envelope_doc();
        for (k, v) in extra.as_object().unwrap() {
            d[k] = v.clone();
        }
        let e = validate(&d).unwrap_err();
        assert_eq!(e.field(), field, "{e}");
    }
}

/// min (x₀ − 2)² + (x₁ + 2)² + (x₂ − 0.5)² on [−1, 1]³ under x₁ − x₂ ≥ −1 (written
/// −x₁ + x₂ ≤ 1): the unconstrained minimum (2, −2, 0.5) lies outside, so x₀ = 1 (upper bound)
/// and, on the constraint x₂ = x₁ + 1, the minimum of (x₁ + 2)² + (x₁ + 0.5)² is x₁ = −1.25,
/// beyond the lower bound: x₁ = −1 (lower bound) and x₂ = 0 (constraint active, x₂ free).
#[test]
fn the_active_set_names_the_bounds_and_the_constraint_of_a_known_constrained_optimum() {
    let bounds = Bounds::new(vec![-1.0; 3], vec![1.0; 3]).unwrap();
    let c = vec![(vec![0.0, -1.0, 1.0], 1.0)];
    let cc = c.clone();
    let g = move |x: &[f64]| {
        cc.iter()
            .map(|(c, b)| c.iter().zip(x).map(|(c, x)| c * x).sum::<f64>() - b)
            .collect()
    };
    let f = |x: &[f64]| (x[0] - 2.0).powi(2) + (x[1] + 2.0).powi(2) + (x[2] - 0.5).powi(2);
    let p = FnProblem::with_constraints(bounds.clone(), f, g);
    let best = DifferentialEvolution::new()
        .population(20)
        .stopping(Stopping {
            max_evaluations: 6000,
            max_iterations: 300,
            ..Stopping::default()
        })
        .seed(3)
        .minimize(&p)
        .unwrap()
        .best;
    assert!((best.x[0] - 1.0).abs() < 1e-3, "{:?}", best.x);
    assert!((best.x[1] + 1.0).abs() < 1e-3, "{:?}", best.x);
    assert!(best.x[2].abs() < 2e-3, "{:?}", best.x);
    let names = ["a".to_string(), "b".to_string(), "c".to_string()];
    let s = active_set(&bounds, &names, &c, &["lash".to_string()], &best.x);
    let bound: Vec<(&str, Side, f64)> = s
        .bounds
        .iter()
        .map(|b| (b.parameter.as_str(), b.bound, b.value))
        .collect();
    assert_eq!(
        bound,
        vec![("a", Side::Upper, 1.0), ("b", Side::Lower, -1.0)]
    );
    assert_eq!(s.constraints.len(), 1);
    assert_eq!(s.constraints[0].name, "lash");
    assert!(s.constraints[0].active);
    assert!(
        s.constraints[0].slack.abs() < 4e-3,
        "{:?}",
        s.constraints[0]
    );
    // The unconstrained centre has no active bound and a slack of 1.
    let s = active_set(&bounds, &names, &c, &[], &[0.0; 3]);
    assert!(s.bounds.is_empty());
    assert_eq!(s.constraints[0].name, "constraints[0]");
    assert_eq!(
        (s.constraints[0].slack, s.constraints[0].active),
        (1.0, false)
    );
}

#[test]
fn the_paper_optimum_preset_is_table2_with_the_papers_masses_and_backlashes() {
    let (mut base, mut opt) = (preset("table2-gearbox"), preset("table2-paper-optimum"));
    let m = [0.20, 0.15, 0.17, 0.14, 0.13];
    let j = [0.10e-3, 0.13e-3, 0.33e-3, 0.14e-3, 0.15e-3];
    for i in 0..5 {
        assert_eq!(opt["stages"][i]["mass"], json!(m[i]));
        assert_eq!(opt["stages"][i]["backlash"], json!(j[i]));
        // The preset's drag law is a constant deceleration: the drag force follows the mass
        // (F = (F₀ / m₀) m, computed as the model's set_mass does).
        let (f0, m0) = (
            base["stages"][i]["drag_force"].as_f64().unwrap(),
            base["stages"][i]["mass"].as_f64().unwrap(),
        );
        assert_eq!(opt["stages"][i]["drag_force"], json!(f0 * (m[i] / m0)));
        for v in [&mut base, &mut opt] {
            let s = v["stages"][i].as_object_mut().unwrap();
            s.remove("mass");
            s.remove("backlash");
            s.remove("drag_force");
        }
    }
    for v in [&mut base, &mut opt] {
        v.as_object_mut().unwrap().remove("notes");
    }
    assert_eq!(
        base, opt,
        "everything else (drag, k, L_basic, run) is table2-gearbox's"
    );
}

#[test]
fn a_reference_design_evaluates_as_rattlelab_gearbox_on_the_same_gearbox() {
    // The optimisation preset's paper-optimum reference, on the gearbox preset's own run
    // settings, against `rattlelab gearbox` on the table2-paper-optimum preset.
    let mut d: Value = serde_json::from_str(OPTIMIZE_PRESETS[0].1).unwrap();
    let o = d.as_object_mut().unwrap();
    for k in ["run", "envelope"] {
        o.remove(k);
    }
    d["algorithms"] = json!(["de"]);
    let opt = validate(&d).unwrap();
    let refs = reference_designs(&opt);
    let paper = refs.iter().find(|r| r.name == "paper optimum").unwrap();
    let design = paper.design.as_ref().unwrap();
    let path =
        std::env::temp_dir().join(format!("rattlelab-paper-opt-{}.json", std::process::id()));
    std::fs::write(
        &path,
        lookup(GEARBOX_PRESETS, "table2-paper-optimum").unwrap(),
    )
    .unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_rattlelab"))
        .arg("gearbox")
        .arg(&path)
        .output()
        .unwrap();
    std::fs::remove_file(&path).ok();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["worst_db"].as_f64().unwrap(), design.worst_db);
    let totals: Vec<f64> = v["speeds"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["total_db"].as_f64().unwrap())
        .collect();
    assert_eq!(totals, design.totals_db);
}

#[test]
fn the_optimisation_preset_has_h_an_envelope_a_named_constraint_and_the_paper_optimum() {
    let opt = parse_file::<OptimizeFile>(OPTIMIZE_PRESETS[0].1)
        .unwrap()
        .validate()
        .unwrap();
    let paths: Vec<String> = opt.variables().iter().map(|p| p.path()).collect();
    assert!(paths.contains(&"excitation.harmonics[0].amplitude".to_string()));
    assert_eq!(opt.envelope().len(), 2);
    assert_eq!(opt.constraint_names(), ["synchroniser inertia"]);
    // The synchronisers were sized for the initial design: its inertia is within the limit.
    let x0: Vec<f64> = opt
        .variables()
        .iter()
        .map(|p| p.get_gearbox(opt.base()))
        .collect();
    let s = opt.active_at(&x0);
    assert!(s.constraints[0].slack >= 0.0, "{:?}", s.constraints[0]);
    // The box's corner of the old preset (0.1 kg, 0.05 mm) is outside the new bounds.
    for (k, p) in paths.iter().enumerate() {
        if p.ends_with(".mass") {
            assert!(opt.bounds().lower()[k] > 0.1);
        }
        if p.ends_with(".backlash") {
            assert!(opt.bounds().lower()[k] > 5e-5);
        }
    }
    assert!(opt.references().iter().any(|(n, _)| n == "paper optimum"));
}

#[test]
fn the_result_reports_the_noise_floor_and_no_design_lies_below_it() {
    // Five stages: four idlers rattle in each speed, all silent gives L_basic + 10 lg 4 (eq. 13
    // with I = 0 in eq. 11); a total can only be louder, so every design's Y_r is at least that.
    let d = envelope_doc();
    let opt = validate(&d).unwrap();
    let r = rattlelab::optim::gearbox::run_comparison(&opt, &mut |_, _| true).unwrap();
    let l_basic = preset("table2-gearbox")["noise"]["l_basic"]
        .as_f64()
        .unwrap();
    assert!((r.floor_db - (l_basic + 10.0 * 4f64.log10())).abs() < 1e-12);
    assert!(r.initial.worst_db >= r.floor_db);
    for run in r.runs.iter().filter_map(|a| a.run()) {
        assert!(
            run.best.worst_db >= r.floor_db,
            "{} < floor",
            run.best.worst_db
        );
    }
}
