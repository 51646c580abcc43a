//! Pseudo-arclength continuation against the bouncing ball on a vibrating table (docs/model.md
//! section 3, "Continuation" and "Bifurcations"): one harmonic, a backlash too large for flank 1,
//! so the idler under its drag F is a ball under gravity g = F/m on a table y(t), with
//! Γ = R_d H ω m / F. Its period-n orbits with one impact per nT have closed forms (Holmes 1982;
//! Luo & Han 1996): impact phase ψ₀ with sin ψ₀ = nπ(1 − r)/((1 + r)Γ), launch speed g nT/2,
//! intensity F nT, multipliers with det r² and trace 1 + r² + (1 + r)² Γ cos ψ₀, a fold at
//! Γ₁ = nπ(1 − r)/(1 + r) and a period doubling at Γ_PD² = Γ₁² + (2(1 + r²)/(1 + r)²)².

use rattlelab::doc::parameter::Parameter;
use rattlelab::doc::parse_file;
use rattlelab::error::ParamError;
use rattlelab::model::InitialState;
use rattlelab::orbit::continuation::{run, BifurcationKind, ContinuationFile, ContinuationResult};
use serde_json::{json, Value};
use std::f64::consts::PI;

const RD: f64 = 0.01;
const MASS: f64 = 0.5;
const DRAG: f64 = 1.0;
const T: f64 = 0.08;
const G: f64 = DRAG / MASS;
const W: f64 = 2.0 * PI / T;

/// The amplitude H of a threshold ratio Γ.
fn amplitude(gamma: f64) -> f64 {
    gamma * G / (RD * W)
}

fn fold_gamma(r: f64, n: u32) -> f64 {
    f64::from(n) * PI * (1.0 - r) / (1.0 + r)
}

fn pd_gamma(r: f64, n: u32) -> f64 {
    let g1 = fold_gamma(r, n);
    let b = 2.0 * (1.0 + r * r) / ((1.0 + r) * (1.0 + r));
    (g1 * g1 + b * b).sqrt()
}

/// The table's displacement and velocity (the driver's tooth, phase 0).
fn table(h: f64, t: f64) -> (f64, f64) {
    (-(RD * h / W) * (W * t).cos(), RD * h * (W * t).sin())
}

/// The impact phase ψ₀ of the period-n orbit on the branch with cos ψ₀ < 0.
fn impact_phase(r: f64, n: u32, h: f64) -> f64 {
    let gamma = RD * h * W / G;
    PI - (f64::from(n) * PI * (1.0 - r) / ((1.0 + r) * gamma)).asin()
}

/// The closed-form orbit's state at the strobe t = 0: launched at ψ₀/ω (in [0, T)) with the
/// absolute speed g nT/2, in flight since the previous impact nT earlier.
fn orbit_state(r: f64, n: u32, h: f64) -> InitialState {
    let ti = impact_phase(r, n, h) / W;
    let nt = f64::from(n) * T;
    let tau = nt - ti;
    let (y_i, _) = table(h, ti);
    let x = y_i + 0.5 * G * nt * tau - 0.5 * G * tau * tau;
    let (y0, v0) = table(h, 0.0);
    InitialState {
        z: x - y0,
        z_dot: 0.5 * G * nt - G * tau - v0,
    }
}

fn scenario(r: f64, backlash: f64, h: f64) -> Value {
    json!({
        "pair": { "driver_radius": RD, "mass": MASS, "backlash": backlash,
                  "restitution": r, "drag_force": DRAG },
        "excitation": { "period": T, "harmonics": [{ "order": 1, "amplitude": h, "phase": 0.0 }] }
    })
}

fn document(v: Value) -> Result<rattlelab::doc::continuation::Continuation, ParamError> {
    parse_file::<ContinuationFile>(&v.to_string())?.validate()
}

fn continue_amplitude(r: f64, n: u32, from: f64, to: f64, switch: bool) -> ContinuationResult {
    let s = orbit_state(r, n, from);
    let c = document(json!({
        "scenario": scenario(r, 0.05 * f64::from(n), from),
        "parameter": "harmonics[0].amplitude",
        "from": from, "to": to, "period": n,
        "initial": { "z": s.z, "z_dot": s.z_dot },
        "switch_branches": switch
    }))
    .unwrap();
    run(&c, &mut |_| true).unwrap()
}

fn located(r: &ContinuationResult, kind: BifurcationKind) -> Vec<f64> {
    r.bifurcations
        .iter()
        .filter(|b| b.kind == kind)
        .map(|b| b.value)
        .collect()
}

/// Every point: one impact per nT of intensity F nT, at a phase with the closed-form sine, and
/// multipliers with det r² and the closed-form trace.
fn check_points(res: &ContinuationResult, r: f64, n: u32) {
    for p in &res.branches[0].points {
        let gamma = RD * p.value * W / G;
        assert_eq!(p.impacts_per_period, 1.0 / f64::from(n), "{p:?}");
        assert!((p.intensities[0] / (DRAG * f64::from(n) * T) - 1.0).abs() < 1e-9);
        // x at the impact is the table's y = −(R_d H/ω) cos ψ₀.
        let cos = -p.x[0] * W / (RD * p.value);
        let sin = f64::from(n) * PI * (1.0 - r) / ((1.0 + r) * gamma);
        assert!((sin * sin + cos * cos - 1.0).abs() < 1e-8, "{p:?}");
        let m = p.multipliers;
        let (tr, det) = if m[0][1] != 0.0 {
            (2.0 * m[0][0], m[0][0] * m[0][0] + m[0][1] * m[0][1])
        } else {
            (m[0][0] + m[1][0], m[0][0] * m[1][0])
        };
        assert!((det - r * r).abs() < 1e-9, "{p:?}");
        let expected = 1.0 + r * r + (1.0 + r) * (1.0 + r) * gamma * cos;
        assert!(
            (tr - expected).abs() < 1e-7 * (1.0 + expected.abs()),
            "{tr} {expected}"
        );
    }
}

#[test]
fn the_fold_and_the_period_doubling_of_the_bouncing_ball_are_located_to_1e_8() {
    for r in [0.3, 0.5, 0.8] {
        for n in [1, 2] {
            let (h1, hpd) = (amplitude(fold_gamma(r, n)), amplitude(pd_gamma(r, n)));
            let mid = 0.5 * (h1 + hpd);
            // Downward: round the fold and back up the unstable branch to `from`.
            let down = continue_amplitude(r, n, mid, 0.8 * h1, false);
            let folds = located(&down, BifurcationKind::Fold);
            assert_eq!(folds.len(), 1, "r {r} n {n}: {:?}", down.bifurcations);
            assert!(
                (folds[0] / h1 - 1.0).abs() < 1e-8,
                "r {r} n {n}: {} {h1}",
                folds[0]
            );
            assert_eq!(down.branches[0].termination, "left the range at from");
            let last = down.branches[0].points.last().unwrap();
            assert_eq!(last.value, mid);
            assert!(!last.stable, "the branch comes back unstable: {last:?}");
            check_points(&down, r, n);
            // Upward: through the period doubling.
            let up = continue_amplitude(r, n, mid, 1.1 * hpd, false);
            let pd = located(&up, BifurcationKind::PeriodDoubling);
            assert_eq!(pd.len(), 1, "r {r} n {n}: {:?}", up.bifurcations);
            assert!(
                (pd[0] / hpd - 1.0).abs() < 1e-8,
                "r {r} n {n}: {} {hpd}",
                pd[0]
            );
            check_points(&up, r, n);
        }
    }
}

/// The scaled difference between a state and its image under `P^n`.
fn residual(
    c: &rattlelab::doc::continuation::Continuation,
    value: f64,
    z: f64,
    z_dot: f64,
    n: u32,
) -> f64 {
    let s = c.parameter().set(c.base(), value).unwrap();
    let img = rattlelab::orbit::map(&s, n, InitialState { z, z_dot }).unwrap();
    let vs = RD * value;
    ((img.z - z) / s.pair().backlash())
        .abs()
        .max(((img.z_dot - z_dot) / vs).abs())
}

#[test]
fn the_switch_at_the_period_doubling_gives_true_period_two_orbits() {
    let r = 0.5;
    let (h1, hpd) = (amplitude(fold_gamma(r, 1)), amplitude(pd_gamma(r, 1)));
    let from = 0.5 * (h1 + hpd);
    let res = continue_amplitude(r, 1, from, 1.06 * hpd, true);
    assert!(res.branches.len() >= 2, "{:?}", res.warnings);
    let two = &res.branches[1];
    assert_eq!(two.period, 2);
    assert!(two.origin.starts_with("switched at period_doubling"));
    let s = orbit_state(r, 1, from);
    let c = document(json!({
        "scenario": scenario(r, 0.05, from), "parameter": "harmonics[0].amplitude",
        "from": from, "to": 1.06 * hpd, "initial": { "z": s.z, "z_dot": s.z_dot }
    }))
    .unwrap();
    assert!(two.points.len() >= 3);
    for p in &two.points {
        // Supercritical: the 2-cycle lies beyond the doubling, one impact a period.
        assert!(p.value > hpd * (1.0 - 1e-9), "{p:?}");
        assert!(residual(&c, p.value, p.z, p.z_dot, 2) < 1e-9, "{p:?}");
        assert!(
            residual(&c, p.value, p.z, p.z_dot, 1) > 1e-6,
            "a period-1 point: {p:?}"
        );
        assert_eq!(p.impacts_per_period, 1.0);
    }
}

/// The flight apex z_max of the period-1 orbit (from the closed form, independently of the
/// solver): the largest z at a root of ż over the flight, the roots bracketed on a grid and
/// bisected.
fn flight_apex(r: f64, h: f64) -> f64 {
    let ti = impact_phase(r, 1, h) / W;
    let z = |tau: f64| {
        let x = table(h, ti).0 + 0.5 * G * T * tau - 0.5 * G * tau * tau;
        x - table(h, ti + tau).0
    };
    let zd = |tau: f64| 0.5 * G * T - G * tau - table(h, ti + tau).1;
    let grid = 2000;
    let mut best: f64 = 0.0;
    for k in 0..grid {
        let (mut a, mut b) = (T * k as f64 / grid as f64, T * (k + 1) as f64 / grid as f64);
        if zd(a) > 0.0 && zd(b) <= 0.0 {
            for _ in 0..200 {
                let m = 0.5 * (a + b);
                if zd(m) > 0.0 {
                    a = m
                } else {
                    b = m
                }
            }
            best = best.max(z(0.5 * (a + b)));
        }
    }
    best
}

#[test]
fn grazing_is_located_where_the_backlash_equals_the_flight_apex() {
    let r = 0.5;
    let h = amplitude(1.3);
    let apex = flight_apex(r, h);
    let s = orbit_state(r, 1, h);
    let c = document(json!({
        "scenario": scenario(r, 0.01, h), "parameter": "backlash",
        "from": 0.01, "to": 0.5 * apex, "initial": { "z": s.z, "z_dot": s.z_dot }
    }))
    .unwrap();
    let res = run(&c, &mut |_| true).unwrap();
    let g = located(&res, BifurcationKind::Grazing);
    assert!(
        !g.is_empty(),
        "{:?} {:?}",
        res.bifurcations,
        res.branches[0].termination
    );
    assert!((g[0] / apex - 1.0).abs() < 1e-8, "{} {apex}", g[0]);
    // Until then the orbit does not depend on the backlash: a stable one-impact orbit.
    for p in res.branches[0].points.iter().filter(|p| p.value > g[0]) {
        assert!(p.stable && p.impacts_per_period == 1.0, "{p:?}");
    }
}

fn field_of(v: Value) -> String {
    document(v).unwrap_err().field().to_string()
}

#[test]
fn bad_documents_name_the_field() {
    let base = || {
        json!({ "scenario": scenario(0.5, 0.05, 3.3), "parameter": "harmonics[0].amplitude",
                "from": 3.3, "to": 4.0 })
    };
    assert!(document(base()).is_ok());
    let with = |k: &str, v: Value| {
        let mut d = base();
        d[k] = v;
        field_of(d)
    };
    assert_eq!(with("colour", json!(1)), "colour");
    for p in [json!(0), json!(1.5), json!(65)] {
        assert_eq!(with("period", p), "period");
    }
    assert_eq!(with("parameter", json!("stiffness")), "parameter");
    assert_eq!(with("to", json!(3.3)), "to");
    assert_eq!(with("to", json!(-1.0)), "excitation.harmonics[0].amplitude");
    assert_eq!(with("max_points", json!(0)), "max_points");
    let limit = rattlelab::doc::limits::limits()
        .into_iter()
        .find(|l| l.key == "max_continuation_points")
        .unwrap();
    assert_eq!(with("max_points", json!(limit.value + 1.0)), "max_points");
    assert!(document({
        let mut d = base();
        d["max_points"] = json!(limit.value);
        d
    })
    .is_ok());
    assert_eq!(
        with("initial", json!({ "z": 0.06, "z_dot": 0.0 })),
        "initial.z"
    );
    assert_eq!(with("step", json!({ "min": 0.1, "max": 0.01 })), "step.min");
    assert_eq!(with("step", json!({ "initial": 2.0 })), "step.initial");
    assert_eq!(with("step", json!({ "size": 0.1 })), "step.size");
}

#[test]
fn the_parameter_is_set_through_the_scenario_rules_with_a_recomputed_chatter_speed() {
    let c = document(json!({ "scenario": scenario(0.5, 0.05, 3.3),
        "parameter": "harmonics[0].amplitude", "from": 3.3, "to": 4.0 }))
    .unwrap();
    let p = Parameter::parse("harmonics[0].amplitude", "parameter").unwrap();
    let s = p.set(c.base(), 4.0).unwrap();
    // Defaulted: 1e-3 · R_d · H at the new amplitude.
    assert!((s.run().chatter_speed - 1e-3 * RD * 4.0).abs() < 1e-18);
}

fn cli(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_rattlelab"))
        .args(args)
        .output()
        .expect("the binary runs")
}

#[test]
fn the_preset_locates_the_closed_form_fold_and_doubling_and_the_cli_prints_the_shape() {
    let path = format!(
        "{}/scenarios/continue-bouncing-ball.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let out = cli(&["continue", &path]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["parameter"], "excitation.harmonics[0].amplitude");
    assert_eq!(v["unit"], "rad/s");
    assert!(v["termination"].is_string() && v["notes"].is_string());
    let b = &v["branches"][0];
    assert_eq!(b["period"], 1);
    let p = &b["points"][0];
    for k in [
        "value",
        "z",
        "z_dot",
        "impacts_per_period",
        "stable",
        "sticks",
    ] {
        assert!(!p[k].is_null(), "{k}");
    }
    assert_eq!(p["multipliers"].as_array().unwrap().len(), 2);
    assert_eq!(p["multipliers"][0].as_array().unwrap().len(), 2);
    assert!(p["intensities"].is_array() && p["x"].is_array());
    // The preset's r = 0.5 closed forms.
    let r = 0.5;
    let kinds: Vec<(String, f64)> = v["bifurcations"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|f| f["period"] == 1)
        .map(|f| {
            (
                f["kind"].as_str().unwrap().to_string(),
                f["value"].as_f64().unwrap(),
            )
        })
        .collect();
    let get = |k: &str| kinds.iter().find(|(n, _)| n == k).unwrap().1;
    assert!((get("fold") / amplitude(fold_gamma(r, 1)) - 1.0).abs() < 1e-8);
    assert!((get("period_doubling") / amplitude(pd_gamma(r, 1)) - 1.0).abs() < 1e-8);
    assert!(v["branches"]
        .as_array()
        .unwrap()
        .iter()
        .any(|b| b["period"] == 2));
    // CSV: a header and one row per point.
    let csv = cli(&["continue", "--csv", &path]);
    let text = String::from_utf8(csv.stdout).unwrap();
    let points: usize = v["branches"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b["points"].as_array().unwrap().len())
        .sum();
    assert!(text.starts_with("branch,period,value_rad_per_s,"));
    assert_eq!(text.lines().count(), points + 1);
}

#[test]
fn the_cli_refuses_bad_documents_with_exit_status_2() {
    let dir = std::env::temp_dir().join(format!("rattlelab-continue-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.json");
    let doc = json!({ "scenario": "table1", "parameter": "backlash", "from": 3e-4,
                      "to": 2e-4, "period": 0 });
    std::fs::write(&bad, doc.to_string()).unwrap();
    let out = cli(&["continue", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("period"));
    assert!(out.stdout.is_empty());
    let out = cli(&["continue", dir.join("missing.json").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The strobe state of the period-1 orbit when the harmonic has phase φ: the impact at
/// `t_i = (ψ₀ − φ)/ω` taken in `[0, T)`.
fn orbit_state_with_phase(r: f64, h: f64, phase: f64) -> InitialState {
    let psi = impact_phase(r, 1, h);
    let ti = (psi - phase).rem_euclid(2.0 * PI) / W;
    let y = |t: f64| -(RD * h / W) * (W * t + phase).cos();
    let v = |t: f64| RD * h * (W * t + phase).sin();
    let tau = T - ti;
    let x = y(ti) + 0.5 * G * T * tau - 0.5 * G * tau * tau;
    InitialState {
        z: x - y(0.0),
        z_dot: 0.5 * G * T - G * tau - v(0.0),
    }
}

#[test]
fn a_branch_goes_on_where_its_impact_crosses_the_strobe() {
    // With the harmonic's phase at the impact phase of H_c, the impact reaches the strobe at
    // H_c, between the start and the period doubling: the strobe state jumps there from just
    // after the impact to just before it, and the branch must go on to the doubling.
    let r = 0.5;
    let (h1, hpd) = (amplitude(fold_gamma(r, 1)), amplitude(pd_gamma(r, 1)));
    let from = 0.5 * (h1 + hpd);
    let hc = 0.5 * (from + hpd);
    let phase = impact_phase(r, 1, hc);
    let s = orbit_state_with_phase(r, from, phase);
    let mut sc = scenario(r, 0.05, from);
    sc["excitation"]["harmonics"][0]["phase"] = json!(phase);
    let c = document(json!({
        "scenario": sc, "parameter": "harmonics[0].amplitude", "from": from,
        "to": 1.1 * hpd, "initial": { "z": s.z, "z_dot": s.z_dot }, "switch_branches": false
    }))
    .unwrap();
    let res = run(&c, &mut |_| true).unwrap();
    let b = &res.branches[0];
    assert_eq!(b.termination, "reached to", "{:?}", res.bifurcations);
    let pd = located(&res, BifurcationKind::PeriodDoubling);
    assert_eq!(pd.len(), 1, "{:?}", res.bifurcations);
    assert!((pd[0] / hpd - 1.0).abs() < 1e-8, "{} {hpd}", pd[0]);
    // Before H_c the strobe follows the impact (the orbit is in flight up from flank 0), after
    // it the strobe precedes it (in flight down to flank 0); the orbit is the one of the closed
    // form on both sides.
    for p in &b.points {
        let expect = orbit_state_with_phase(r, p.value, phase);
        if (p.value / hc - 1.0).abs() > 1e-3 {
            assert_eq!(p.z_dot > 0.0, p.value < hc, "{p:?}");
            assert!(
                (p.z - expect.z).abs() < 1e-9 && (p.z_dot - expect.z_dot).abs() < 1e-8,
                "{p:?} {expect:?}"
            );
        }
    }
    assert!(b.points.iter().any(|p| p.value > hc) && b.points.iter().any(|p| p.value < hc));
    assert!(located(&res, BifurcationKind::Fold).is_empty());
}

#[test]
fn every_continuation_preset_changes_stability_only_at_a_located_bifurcation() {
    use rattlelab::doc::presets::CONTINUATION_PRESETS;
    for (name, text) in CONTINUATION_PRESETS {
        let c = parse_file::<ContinuationFile>(text)
            .unwrap()
            .validate()
            .unwrap();
        let res = run(&c, &mut |_| true).unwrap();
        for f in &res.bifurcations {
            let m = f.multipliers;
            match f.kind {
                BifurcationKind::PeriodDoubling => assert!(
                    (m[0][0] + 1.0).abs() < 1e-6 || (m[1][0] + 1.0).abs() < 1e-6,
                    "{name}: {f:?}"
                ),
                BifurcationKind::Fold => assert!(
                    (m[0][0] - 1.0).abs() < 1e-6 || (m[1][0] - 1.0).abs() < 1e-6,
                    "{name}: {f:?}"
                ),
                _ => {}
            }
            let b = &res.branches[f.branch];
            assert_eq!(b.period, f.period);
        }
        for (i, b) in res.branches.iter().enumerate() {
            for w in b.points.windows(2) {
                if w[0].stable != w[1].stable {
                    let (lo, hi) = (w[0].value.min(w[1].value), w[0].value.max(w[1].value));
                    // A fold lies beyond both points in λ (the branch turns there).
                    let near = |f: &&rattlelab::orbit::continuation::Bifurcation| {
                        let slack = 1e-9 * hi.abs()
                            + if f.kind == BifurcationKind::Fold {
                                10.0 * (hi - lo)
                            } else {
                                0.0
                            };
                        f.branch == i && f.value >= lo - slack && f.value <= hi + slack
                    };
                    assert!(
                        res.bifurcations.iter().any(|f| near(&f)),
                        "{name}: branch {i} changes stability between {lo} and {hi} without a bifurcation"
                    );
                }
            }
        }
    }
}
