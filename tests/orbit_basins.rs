//! Basins of attraction (docs/model.md section 3, "Basins of attraction"), checked against the
//! bouncing-ball limit of the model: one harmonic, a backlash too large for the attractors to
//! reach flank 1, drag deceleration g = F/m, Γ = R_d H ω m / F. There the period-1 orbit with one
//! impact a period has the closed form of Holmes (1982): intensity F·T, impact phase ψ₀ with
//! sin ψ₀ = Γ₁/Γ and cos ψ₀ < 0 on its stable branch, which runs from the fold
//! Γ₁ = π(1 − r)/(1 + r) to the period doubling Γ_PD; an idler at rest on flank 0 never leaves
//! it below Γ = 1.

mod common;
use common::rattlelab;

use rattlelab::analysis::sweep::threshold_ratio;
use rattlelab::doc::parse_file;
use rattlelab::error::{Error, SolverError};
use rattlelab::orbit::basins::{
    cell, merge, rows, run, Attractor, AttractorKind, Basins, BasinsChunk, BasinsFile,
    BasinsResult, BASINS_PRESETS,
};
use rattlelab::Scenario;
use serde_json::{json, Value};
use std::f64::consts::PI;

/// The shipped preset as JSON.
fn preset() -> Value {
    serde_json::from_str(BASINS_PRESETS[0].1).expect("the preset parses")
}

/// The preset with `steps` values along each axis and the excitation amplitude `h` (rad/s).
fn grid(steps: u32, h: f64) -> Value {
    let mut d = preset();
    d["z"]["steps"] = json!(steps);
    d["z_dot"]["steps"] = json!(steps);
    d["scenario"]["excitation"]["harmonics"][0]["amplitude"] = json!(h);
    d
}

fn basins(d: &Value) -> Basins {
    parse_file::<BasinsFile>(&d.to_string())
        .expect("parses")
        .validate()
        .expect("valid")
}

fn whole(b: &Basins) -> BasinsResult {
    run(b, &mut |_, _| true).expect("runs")
}

/// The preset's H (rad/s).
fn preset_h() -> f64 {
    preset()["scenario"]["excitation"]["harmonics"][0]["amplitude"]
        .as_f64()
        .unwrap()
}

/// Γ₁ and Γ_PD of the period-1 one-impact orbit for restitution r.
fn fold_and_doubling(r: f64) -> (f64, f64) {
    let g1 = PI * (1.0 - r) / (1.0 + r);
    let pd = (g1 * g1 + (2.0 * (1.0 + r * r) / ((1.0 + r) * (1.0 + r))).powi(2)).sqrt();
    (g1, pd)
}

/// The strobe state (z, ż) at t = T of the stable period-1 one-impact orbit of `s` (one
/// harmonic of order 1, phase 0): the idler leaves the flank at the impact phase
/// θ = π − arcsin(Γ₁/Γ) with absolute speed gT/2 (it must land where it left a period later),
/// and flies freely under −g.
fn closed_form_strobe(s: &Scenario) -> (f64, f64) {
    let (p, e) = (s.pair(), s.excitation());
    let (rd, h, t) = (p.driver_radius(), e.harmonics()[0].amplitude, e.period());
    let g = p.drag_force() / p.mass();
    let w = 2.0 * PI / t;
    let (g1, _) = fold_and_doubling(p.restitution());
    let gamma = rd * h * w / g;
    let t_i = (PI - (g1 / gamma).asin()) / w;
    let y = |t: f64| -(rd * h / w) * (w * t).cos();
    let (v, f) = (g * t / 2.0, t - t_i);
    (y(t_i) + v * f - g * f * f / 2.0 - y(t), v - g * f)
}

/// Whether `z`, `ż` (n points) is the attractor's cycle in some rotation, within the period
/// detector's tolerances (docs/model.md, "Period detection").
fn on_cycle(a: &Attractor, z: &[f64], z_dot: &[f64], backlash: f64, v_s: f64) -> bool {
    let n = a.z.len();
    let v = a.z_dot.iter().chain(z_dot).fold(v_s, |m, x| m.max(x.abs()));
    z.len() == n
        && (0..n).any(|k| {
            (0..n).all(|i| {
                let l = (i + k) % n;
                (a.z[l] - z[i]).abs() <= 1e-6 * backlash
                    && (a.z_dot[l] - z_dot[i]).abs() <= 1e-6 * v
            })
        })
}

#[test]
fn the_preset_holds_the_bouncing_orbit_beside_the_sticking_one_as_the_theory_says() {
    let b = basins(&grid(11, preset_h()));
    let s = b.base();
    let (g1, pd) = fold_and_doubling(s.pair().restitution());
    let gamma = threshold_ratio(s);
    assert!(g1 < 1.0 && 1.0 < gamma && gamma < pd, "Γ = {gamma}");
    let res = whole(&b);
    assert_eq!(res.attractors.len(), 2, "{:?}", res.attractors);
    assert_eq!(res.not_periodic_cells, 0);
    // Index 0: the sticking orbit (its smallest z is the flank, 0), index 1: the bouncing one.
    let (stick, bounce) = (&res.attractors[0], &res.attractors[1]);
    assert_eq!(
        (stick.kind, stick.period, stick.sticks),
        (AttractorKind::Sticking, 1, true)
    );
    assert_eq!(
        (stick.z.as_slice(), stick.z_dot.as_slice()),
        (&[0.0][..], &[0.0][..])
    );
    assert_eq!(stick.contact, vec![true]);
    assert!(stick.impacts_per_period >= 1.0);
    assert_eq!(
        (bounce.kind, bounce.period, bounce.sticks),
        (AttractorKind::Impacting, 1, false)
    );
    assert_eq!(bounce.impacts_per_period, 1.0);
    // Its one impact is on flank 0 with intensity F·T: over a period the flank's impulse
    // balances the drag's.
    let ft = s.pair().drag_force() * s.excitation().period();
    assert_eq!(bounce.intensities.len(), 1);
    assert!(
        (bounce.intensities[0] / ft - 1.0).abs() < 1e-9,
        "{:?}",
        bounce
    );
    // Its strobe is the closed form's, within the detector's tolerance.
    let (z, z_dot) = closed_form_strobe(s);
    let (j, v_s) = (s.pair().backlash(), b.velocity_scale());
    assert!(
        on_cycle(bounce, &[z], &[z_dot], j, v_s),
        "{bounce:?} vs {z}, {z_dot}"
    );
    // Both basins are sizeable and together they are the whole grid.
    assert!(
        stick.cells >= 10 && bounce.cells >= 10,
        "{stick:?} {bounce:?}"
    );
    assert_eq!(stick.cells + bounce.cells, res.cells.len() as u32);
    for (i, &a) in res.cells.iter().enumerate() {
        assert!(a < 2, "cell {i}");
    }
    assert_eq!(res.cells[stick.first_cell as usize], 0);
    assert_eq!(res.cells[bounce.first_cell as usize], 1);
}

#[test]
fn the_shipped_preset_validates_within_its_limits() {
    let b = basins(&preset());
    assert_eq!((b.z().len(), b.z_dot().len()), (41, 41));
    assert_eq!((b.transient(), b.record(), b.max_period()), (200, 16, 8));
    // Flank 1 lies far above the bouncing orbit (its strobe gap, 2.18 mm, is near its apex).
    assert!(b.base().pair().backlash() >= 3.0 * closed_form_strobe(b.base()).0);
}

#[test]
fn the_sticking_orbit_is_superstable_every_cell_of_its_basin_reaches_the_same_bits() {
    let b = basins(&grid(11, preset_h()));
    let res = whole(&b);
    let mut seen = 0;
    for (i, _) in res
        .cells
        .iter()
        .enumerate()
        .filter(|(_, &a)| a == 0)
        .step_by(5)
    {
        let c = cell(&b, i).expect("cell");
        assert_eq!(
            (c.z.as_slice(), c.z_dot.as_slice()),
            (&[0.0][..], &[0.0][..])
        );
        assert_eq!(c.intensities, res.attractors[0].intensities, "cell {i}");
        seen += 1;
    }
    assert!(seen >= 3);
}

#[test]
fn every_cell_run_on_its_own_for_a_longer_transient_stays_on_its_attractor() {
    let d = grid(11, preset_h());
    let b = basins(&d);
    let res = whole(&b);
    let (j, r) = (b.base().pair().backlash(), b.base().pair().restitution());
    let nz = res.z.len();
    for i in (0..res.cells.len()).step_by(13) {
        let (z0, mut v0) = (res.z[i % nz], res.z_dot[i / nz]);
        if (z0 == 0.0 && v0 < 0.0) || (z0 == j && v0 > 0.0) {
            v0 *= -r; // the document's rule: a start into a flank is its rebound
        }
        let mut sc = d["scenario"].clone();
        sc["run"] = json!({
            "transient_periods": 2 * b.transient(), "record_periods": 16,
            "initial": { "z": z0, "z_dot": v0 }
        });
        let sim = rattlelab::simulate(&Scenario::from_json(&sc.to_string()).unwrap()).unwrap();
        let a = &res.attractors[res.cells[i] as usize];
        assert_eq!(sim.summary.period, Some(a.period), "cell {i}");
        let n = a.period as usize;
        let z: Vec<f64> = sim.strobe[..n].iter().map(|p| p.z).collect();
        let v: Vec<f64> = sim.strobe[..n].iter().map(|p| p.z_dot).collect();
        assert!(
            on_cycle(a, &z, &v, j, b.velocity_scale()),
            "cell {i}: {z:?} {v:?} {a:?}"
        );
    }
}

#[test]
fn below_the_threshold_a_stuck_idler_never_leaves_and_rest_coexists_with_the_bouncing_orbit() {
    // Γ₁ < Γ < 1 (H = 1.5 rad/s: Γ = 0.83). Below Γ = 1 the drive never pulls the flank away
    // faster than the drag decelerates the idler, so whatever sticks stays: no attractor both
    // impacts and sticks, and the cell at rest on flank 0 is the rest state. The period-1 orbit
    // exists and is stable from the fold Γ₁ on, so it coexists.
    let b = basins(&grid(9, 1.5));
    let (g1, _) = fold_and_doubling(b.base().pair().restitution());
    let gamma = threshold_ratio(b.base());
    assert!(g1 < gamma && gamma < 1.0, "Γ = {gamma}");
    let res = whole(&b);
    assert!(res
        .attractors
        .iter()
        .all(|a| a.kind != AttractorKind::Sticking));
    // Cell (z₀ = 0, ż₀ = 0): row of ż₀ = 0 (the middle of ±0.1 m/s), column 0.
    let nz = res.z.len();
    let row = res
        .z_dot
        .iter()
        .position(|&v| v == 0.0)
        .expect("ż₀ = 0 is a row");
    let rest = &res.attractors[res.cells[row * nz] as usize];
    assert_eq!(rest.kind, AttractorKind::NoImpact);
    assert_eq!((rest.period, rest.impacts_per_period), (1, 0.0));
    assert_eq!(
        (rest.z.clone(), rest.z_dot.clone(), rest.contact.clone()),
        (vec![0.0], vec![0.0], vec![true])
    );
    let ft = b.base().pair().drag_force() * b.base().excitation().period();
    let bounce = res
        .attractors
        .iter()
        .find(|a| a.kind == AttractorKind::Impacting && a.impacts_per_period == 1.0)
        .expect("the period-1 one-impact orbit");
    assert!((bounce.intensities[0] / ft - 1.0).abs() < 1e-9);
    let (z, v) = closed_form_strobe(b.base());
    assert!(on_cycle(
        bounce,
        &[z],
        &[v],
        b.base().pair().backlash(),
        b.velocity_scale()
    ));
}

#[test]
fn below_the_fold_every_cell_comes_to_rest() {
    // Γ < Γ₁ < 1 (H = 1 rad/s: Γ = 0.56): no orbit bouncing once every n periods exists (they
    // need Γ ≥ nΓ₁), and whatever sticks stays, so the whole grid ends at rest on flank 0.
    let b = basins(&grid(7, 1.0));
    let (g1, _) = fold_and_doubling(b.base().pair().restitution());
    assert!(threshold_ratio(b.base()) < g1);
    let res = whole(&b);
    assert_eq!(res.attractors.len(), 1, "{:?}", res.attractors);
    let rest = &res.attractors[0];
    assert_eq!(rest.kind, AttractorKind::NoImpact);
    assert_eq!(
        (rest.z.clone(), rest.contact.clone()),
        (vec![0.0], vec![true])
    );
    assert!(res.cells.iter().all(|&a| a == 0));
}

#[test]
fn a_start_into_a_flank_is_the_cell_of_its_rebound() {
    let mut into = grid(1, preset_h());
    into["z"] = json!({ "from": 0.0, "to": 0.0, "steps": 1 });
    into["z_dot"] = json!({ "from": -0.05, "to": -0.05, "steps": 1 });
    let mut rebound = into.clone();
    let r = into["scenario"]["pair"]["restitution"].as_f64().unwrap();
    rebound["z_dot"] = json!({ "from": 0.05 * r, "to": 0.05 * r, "steps": 1 });
    let (a, b) = (basins(&into), basins(&rebound));
    assert_eq!(a.start(0), b.start(0));
    assert_eq!(cell(&a, 0).unwrap(), cell(&b, 0).unwrap());
}

#[test]
fn any_split_of_the_rows_merges_into_the_one_run() {
    let mut d = grid(5, preset_h());
    d["z_dot"]["steps"] = json!(7);
    let b = basins(&d);
    let one = whole(&b);
    let part = |from, to| rows(&b, from, to, &mut |_, _| true).expect("rows");
    let chunks = vec![part(3, 7), part(0, 2), part(2, 3)];
    assert_eq!(merge(&b, &chunks).expect("merges"), one);
    let singles: Vec<BasinsChunk> = (0..7).rev().map(|i| part(i, i + 1)).collect();
    assert_eq!(merge(&b, &singles).expect("merges"), one);
    // The same chunks through JSON (as the page's workers pass them) merge to the same result.
    let text = serde_json::to_string(&chunks).unwrap();
    let back: Vec<BasinsChunk> = serde_json::from_str(&text).unwrap();
    assert_eq!(merge(&b, &back).unwrap(), one);
    // Chunks that miss or repeat a row, or a wrong row range, are refused naming the field.
    let field = |e: Error| match e {
        Error::Param(p) => p.field().to_string(),
        other => panic!("{other}"),
    };
    assert_eq!(field(merge(&b, &chunks[..2]).unwrap_err()), "chunks");
    let twice = vec![part(0, 3), part(2, 7)];
    assert_eq!(field(merge(&b, &twice).unwrap_err()), "chunks");
    let mut short = part(0, 7);
    short.cells.pop();
    assert_eq!(field(merge(&b, &[short]).unwrap_err()), "chunks");
    assert_eq!(
        field(rows(&b, 3, 3, &mut |_, _| true).unwrap_err()),
        "to_row"
    );
    assert_eq!(
        field(rows(&b, 2, 8, &mut |_, _| true).unwrap_err()),
        "to_row"
    );
    assert_eq!(
        field(rows(&b, 7, 8, &mut |_, _| true).unwrap_err()),
        "from_row"
    );
}

#[test]
fn cancelling_interrupts_the_basins() {
    let b = basins(&grid(3, preset_h()));
    let e = run(&b, &mut |_, _| false).unwrap_err();
    assert!(
        matches!(
            e,
            Error::Solver(SolverError::Interrupted { work: "basins" })
        ),
        "{e}"
    );
    let mut calls = Vec::new();
    whole_with(&b, &mut calls);
    assert_eq!(calls.last(), Some(&(9, 9)));
}

fn whole_with(b: &Basins, calls: &mut Vec<(usize, usize)>) {
    run(b, &mut |done, total| {
        calls.push((done, total));
        true
    })
    .expect("runs");
}

#[test]
fn the_cli_prints_the_grid_as_json_or_one_csv_row_per_cell_and_exits_2_on_bad_input() {
    let doc = grid(3, preset_h()).to_string();
    let out = rattlelab(&["basins", "-"], Some(&doc));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["cells"].as_array().unwrap().len(), 9);
    assert_eq!(
        v["not_periodic_index"],
        json!(v["attractors"].as_array().unwrap().len())
    );
    assert!(v["notes"].is_string());
    let out = rattlelab(&["basins", "-", "--csv"], Some(&doc));
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "z_m,z_dot_m_per_s,attractor");
    assert_eq!(lines.len(), 10);
    for (row, i) in lines[1..].iter().zip(0..) {
        let cols: Vec<&str> = row.split(',').collect();
        assert_eq!(cols[2], v["cells"][i].to_string(), "{row}");
    }
    for (bad, field) in [
        (json!({ "scenario": "table1", "z": { "to": 1.0 } }), "z.to"),
        (
            json!({ "scenario": "table1", "max_period": 0 }),
            "max_period",
        ),
        (json!({ "scenario": "nope" }), "scenario"),
        (json!({ "scenario": "table1", "grid": 3 }), "grid"),
    ] {
        let out = rattlelab(&["basins", "-"], Some(&bad.to_string()));
        assert_eq!(out.status.code(), Some(2), "{bad}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(err.contains(field), "{bad}: {err}");
        assert!(out.stdout.is_empty());
    }
}
