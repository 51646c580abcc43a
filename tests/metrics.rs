//! The rattle metrics of docs/model.md section 3 ("Rattle metrics"): the bouncing-ball closed
//! form on its period-1 orbit, the identities that tie the metrics to the impacts list on other
//! runs (rate × Δt = count, P from the approach speeds, RMS and P from the intensities), the
//! chatter tails' share of the dissipated power, the `simulate` output and the gearbox result.

mod common;

use common::table1_with;
use rattlelab::analysis::metrics::{tail_energy, Metrics};
use rattlelab::model::gearbox::Gearbox;
use rattlelab::noise::gearbox::evaluate;
use rattlelab::report::SimulationReport;
use rattlelab::{simulate, Scenario};
use serde_json::json;
use std::f64::consts::{PI, TAU};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The bouncing ball (backlash too large to reach flank 1, one harmonic, drag F as gravity
/// g = F/m) at threshold ratio `gamma`, started on its period-1 orbit just after the impact
/// at t = 0 (phase φ = ψ₀ of the impact, gap rate the rebound speed `g T r / (1 + r)`).
fn bouncing_ball(gamma: f64, r: f64) -> (Scenario, f64, f64) {
    let (rd, m, h, t) = (0.01415, 0.3508, TAU, 0.08);
    let omega = TAU / t;
    let f = m * rd * h * omega / gamma;
    let g = f / m;
    let fold = PI * (1.0 - r) / (1.0 + r);
    let pd = (fold * fold + (2.0 * (1.0 + r * r) / (1.0 + r).powi(2)).powi(2)).sqrt();
    assert!(
        fold < gamma && gamma < pd,
        "Γ = {gamma} between the fold and the doubling"
    );
    let sin_psi = fold / gamma;
    let psi = PI - sin_psi.asin(); // cos ψ₀ < 0: the stable branch
    let rebound = g * t * r / (1.0 + r);
    // The flight rises g T²/8 above the impact; the table moves by 2 R_d H / ω.
    let backlash = 10.0 * (g * t * t / 8.0 + 2.0 * rd * h / omega);
    let s = table1_with(json!({
        "pair": { "backlash": backlash, "restitution": r, "drag_force": f },
        "excitation": { "harmonics": [{ "order": 1, "amplitude": h, "phase": psi }] },
        "run": { "transient_periods": 20, "record_periods": 50,
                 "initial": { "z": 0.0, "z_dot": rebound } }
    }));
    (s, f, t)
}

#[test]
fn the_bouncing_ball_dissipates_its_closed_form_power() {
    for (gamma, r) in [(0.9, 0.65), (1.1, 0.65), (0.5, 0.8)] {
        let (s, f, t) = bouncing_ball(gamma, r);
        let sim = simulate(&s).unwrap();
        let m = s.pair().mass();
        let w = (f / m) * t / (1.0 + r);
        let p = 0.5 * m * (1.0 - r * r) * w * w / t;
        let mt = Metrics::of(&sim, &s);
        assert_eq!(sim.summary.period, Some(1), "Γ = {gamma}: period 1");
        assert!(
            sim.impacts.iter().all(|i| i.flank == 0),
            "flank 1 never reached"
        );
        assert!(rel(mt.impact_rate_hz, 1.0 / t) < 1e-12, "{mt:?}");
        assert!(rel(mt.dissipated_power_w, p) < 1e-9, "P {mt:?} vs {p}");
        assert!(
            rel(mt.rms_intensity_ns, f * t) < 1e-9,
            "RMS {mt:?} vs F·T {}",
            f * t
        );
        assert!(rel(mt.max_abs_intensity_ns, f * t) < 1e-9, "max {mt:?}");
        assert_eq!(mt.tail_power_w, 0.0, "no chatter on the bouncing orbit");
        assert!(
            mt.tail_power_w.is_sign_positive(),
            "+0 W, not −0, in the output"
        );
        assert_eq!(mt.spl_db, None, "no noise constants in a scenario");
    }
}

/// The identities every run keeps: the rate counts the reported impacts over the recorded time,
/// P less the tails is Σ ½ m (1 − r²) u² / Δt, and with I = −m (1 + r) u the same power is
/// `(1 − r) / (2 m (1 + r))` times the mean square intensity times the rate.
#[test]
fn the_metrics_agree_with_the_impacts_list_on_other_runs() {
    let cases = [
        json!({ "pair": { "drag_force": 0.1 }, "run": { "transient_periods": 50, "record_periods": 60 } }),
        json!({ "pair": { "drag_force": 0.05, "restitution": 0.8 },
                "excitation": { "harmonics": [{ "order": 1, "amplitude": 1.7 },
                                              { "order": 3, "amplitude": 0.4, "phase": 1.0 }] },
                "run": { "transient_periods": 20, "record_periods": 40 } }),
        json!({ "run": { "transient_periods": 20, "record_periods": 30 } }),
    ];
    for over in cases {
        let s = table1_with(over);
        let sim = simulate(&s).unwrap();
        let mt = Metrics::of(&sim, &s);
        let (m, r) = (s.pair().mass(), s.pair().restitution());
        let dt = f64::from(s.run().record_periods) * s.excitation().period();
        let n = sim.impacts.len() as f64;
        assert!(n > 0.0, "the case rattles");
        assert!(
            (mt.impact_rate_hz * dt - n).abs() < 1e-9 * n,
            "rate × Δt = count"
        );
        let e: f64 = (sim.impacts.iter())
            .map(|i| 0.5 * m * (1.0 - r * r) * i.relative_speed.powi(2))
            .sum();
        let p_impacts = mt.dissipated_power_w - mt.tail_power_w;
        assert!(rel(p_impacts, e / dt) < 1e-12, "{mt:?}");
        let from_rms =
            (1.0 - r) / (2.0 * m * (1.0 + r)) * mt.rms_intensity_ns.powi(2) * mt.impact_rate_hz;
        assert!(rel(p_impacts, from_rms) < 1e-9, "{p_impacts} vs {from_rms}");
        assert!(mt.rms_intensity_ns <= mt.max_abs_intensity_ns * (1.0 + 1e-15));
        assert_eq!(mt.max_abs_intensity_ns, sim.summary.max_abs_intensity);
        let tails: f64 = (sim.sticks.iter())
            .filter(|st| st.start >= sim.record_start && st.start < sim.record_end)
            .map(|st| tail_energy(st.tail_impulse, m, r))
            .sum();
        assert!(rel(mt.tail_power_w * dt, tails) < 1e-12 || tails == 0.0);
    }
}

/// A complete chatter's tail dissipates ½ m v² of its last rebound speed v: lowering the chatter
/// speed moves impacts from the tail into the list, and the total power stays, while the
/// impacts' part alone does not.
#[test]
fn the_chatter_tails_make_the_power_independent_of_the_chatter_speed() {
    let base = json!({ "run": { "transient_periods": 20, "record_periods": 20 } });
    let s = table1_with(base.clone());
    let vc = s.run().chatter_speed;
    let mut finer = base;
    finer["run"]["chatter_speed"] = json!(vc / 30.0);
    let s_fine = table1_with(finer);
    let (a, b) = (simulate(&s).unwrap(), simulate(&s_fine).unwrap());
    assert!(
        b.impacts.len() > a.impacts.len(),
        "more of each chatter resolved"
    );
    let (ma, mb) = (Metrics::of(&a, &s), Metrics::of(&b, &s_fine));
    assert!(
        ma.tail_power_w > 0.0,
        "Table 1 sticks every period after a chatter"
    );
    let impacts_only = (
        ma.dissipated_power_w - ma.tail_power_w,
        mb.dissipated_power_w - mb.tail_power_w,
    );
    let moved = impacts_only.1 - impacts_only.0;
    assert!(moved > 0.0, "the finer run lists more of the dissipation");
    let total = (ma.dissipated_power_w - mb.dissipated_power_w).abs();
    assert!(total < 1e-3 * ma.dissipated_power_w, "P {ma:?} vs {mb:?}");
    assert!(
        total < 1e-2 * moved,
        "the total moves far less than its parts"
    );
    // The tail of one stick: J = m (1 + r) v / (1 − r) gives back ½ m v².
    let (m, r, v) = (0.35, 0.65, 1e-4);
    let j = m * (1.0 + r) * v / (1.0 - r);
    assert!(rel(tail_energy(-j, m, r), 0.5 * m * v * v) < 1e-12);
    assert_eq!(tail_energy(0.0, m, r), 0.0);
}

#[test]
fn a_resting_idler_has_zero_metrics() {
    // Below the threshold from rest (Γ ≈ 0.17 with F = 14.5 N): no impact at all.
    let s = table1_with(json!({ "pair": { "drag_force": 14.5 } }));
    let sim = simulate(&s).unwrap();
    let mt = Metrics::of(&sim, &s);
    assert!(sim.impacts.is_empty());
    assert_eq!(
        (
            mt.impact_rate_hz,
            mt.rms_intensity_ns,
            mt.max_abs_intensity_ns
        ),
        (0.0, 0.0, 0.0)
    );
    assert_eq!((mt.dissipated_power_w, mt.tail_power_w), (0.0, 0.0));
}

#[test]
fn the_simulate_report_carries_the_metrics() {
    let s = table1_with(json!({ "run": { "transient_periods": 10, "record_periods": 10 } }));
    let sim = simulate(&s).unwrap();
    let v = serde_json::to_value(SimulationReport::of(&sim, &s)).unwrap();
    let mt = &v["metrics"];
    let n = v["impacts"].as_array().unwrap().len() as f64;
    let dt = 10.0 * 0.08;
    assert!((mt["impact_rate_hz"].as_f64().unwrap() * dt - n).abs() < 1e-9 * n);
    assert_eq!(
        mt["max_abs_intensity_ns"],
        v["summary"]["max_abs_intensity"]
    );
    for key in ["rms_intensity_ns", "dissipated_power_w", "tail_power_w"] {
        assert!(mt[key].as_f64().unwrap() > 0.0, "{key}");
    }
    assert!(mt.get("spl_db").is_none(), "no noise constants: no level");
}

#[test]
fn every_gearbox_idler_has_its_own_run_metrics_and_level() {
    let json = rattlelab::doc::presets::find("table2-gearbox").unwrap();
    let mut doc: serde_json::Value = serde_json::from_str(json).unwrap();
    doc["run"] = json!({ "transient_periods": 10, "record_periods": 10 });
    let g = Gearbox::from_json(&doc.to_string()).unwrap();
    let result = evaluate(&g).unwrap();
    for sp in &result.speeds {
        for idler in &sp.idlers {
            let s = g.idler_scenario(idler.stage, sp.speed);
            let sim = simulate(&s).unwrap();
            let own = Metrics::of(&sim, &s).with_spl(idler.level_db);
            assert_eq!(
                idler.metrics, own,
                "speed {} stage {}",
                sp.speed, idler.stage
            );
            assert_eq!(idler.metrics.max_abs_intensity_ns, idler.max_abs_intensity);
            let rate = idler.impacts_per_period / s.excitation().period();
            assert!((idler.metrics.impact_rate_hz - rate).abs() <= 1e-12 * rate.max(1.0));
        }
    }
    // New noise constants recompute the level in the metrics too.
    let again = rattlelab::noise::gearbox::with_constants(&result, 2.0 * g.k(), g.l_basic());
    for sp in &again.speeds {
        for idler in &sp.idlers {
            assert_eq!(idler.metrics.spl_db, Some(idler.level_db));
        }
    }
}
