//! Newton shooting and Floquet multipliers (docs/model.md section 3, "Periodic orbits and
//! continuation") checked against closed forms: the bouncing ball on a vibrating table (a
//! backlash far too large to reach flank 1, one harmonic, drag F), a sticking orbit, and an
//! orbit with impacts on both flanks whose multipliers must match the Lyapunov exponents of a
//! long simulation; the Jacobian against central finite differences of the map.

use rattlelab::error::{Error, OrbitError};
use rattlelab::model::InitialState;
use rattlelab::orbit::{map, shoot, Orbit, ShootOptions};
use rattlelab::scenario::preset;
use rattlelab::Scenario;
use std::f64::consts::PI;

/// Drag deceleration g = F/m of the bouncing-ball scenarios, m/s².
const G: f64 = 10.0;
const MASS: f64 = 0.01;
const RD: f64 = 0.01;
const T: f64 = 0.08;

/// The bouncing ball: restitution `r`, one harmonic of amplitude giving Γ = R_d H ω m / F,
/// phase 0, and a backlash 100× the period-`n` orbit's flight height (flank 1 out of reach).
fn ball(r: f64, gamma: f64, n: u32) -> Scenario {
    ball_from(r, gamma, n, "")
}

/// [`ball`] with more `run` settings (`extra`: JSON members after a comma).
fn ball_from(r: f64, gamma: f64, n: u32, extra: &str) -> Scenario {
    ball_at(r, gamma, n, 0.0, extra)
}

/// [`ball_from`] with the harmonic's phase φ (rad).
fn ball_at(r: f64, gamma: f64, n: u32, phi: f64, extra: &str) -> Scenario {
    let omega = 2.0 * PI / T;
    let h = gamma * G / (RD * omega);
    let amp = gamma * G / (omega * omega);
    let nt = f64::from(n) * T;
    let height = G * nt * nt / 8.0 + 2.0 * amp;
    let json = format!(
        r#"{{"pair": {{"driver_radius": {RD}, "mass": {MASS}, "backlash": {j},
             "restitution": {r}, "drag_force": {f}}},
            "excitation": {{"period": {T}, "harmonics": [{{"order": 1, "amplitude": {h}, "phase": {phi}}}]}},
            "run": {{"transient_periods": 300, "record_periods": 50{extra}}}}}"#,
        j = 100.0 * height,
        f = G * MASS,
    );
    Scenario::from_json(&json).unwrap()
}

/// The period-n one-impact orbit of the bouncing ball at impact phase ψ₀ (the harmonic's
/// phase ωt at the impact, t in (0, T/2) for ψ₀ in (0, π)): absolute take-off speed g nT/2,
/// so the ball is back at the table's position after nT; the strobe state at t = 0 follows
/// from the ballistic flight since the previous impact at t_i − nT.
fn ball_orbit(gamma: f64, n: u32, psi0: f64) -> InitialState {
    let omega = 2.0 * PI / T;
    let amp = gamma * G / (omega * omega);
    let y = |t: f64| -amp * (omega * t).cos();
    let t_i = psi0 / omega;
    let nt = f64::from(n) * T;
    let tau = nt - t_i; // flight time from the previous impact to the strobe
    let v_plus = G * nt / 2.0;
    let x0 = y(t_i) + v_plus * tau - G * tau * tau / 2.0;
    InitialState {
        z: x0 - y(0.0),
        z_dot: v_plus - G * tau, // ẏ(0) = R_d H sin 0 = 0
    }
}

/// Γ and ψ₀ of the period-n orbit whose trace sits `frac` of the way from the fold's
/// 1 + r² towards the period doubling's −(1 + r²): `Γ cos ψ₀ = ∓frac · 2(1 + r²)/(1 + r)²`
/// (stable: cos ψ₀ < 0) and `Γ sin ψ₀ = nπ(1 − r)/(1 + r)`.
fn ball_setting(r: f64, n: u32, frac: f64, stable: bool) -> (f64, f64) {
    let gc = frac * 2.0 * (1.0 + r * r) / ((1.0 + r) * (1.0 + r));
    let gs = f64::from(n) * PI * (1.0 - r) / (1.0 + r);
    let gamma = gs.hypot(gc);
    let psi = (gs / gamma).asin();
    (gamma, if stable { PI - psi } else { psi })
}

#[test]
fn the_map_fixes_the_closed_form_bouncing_ball_orbit() {
    for (r, n) in [(0.5, 1), (0.3, 2)] {
        let (gamma, psi) = ball_setting(r, n, 0.3, true);
        let x = ball_orbit(gamma, n, psi);
        let img = map(&ball(r, gamma, n), n, x).unwrap();
        let scale = 1e-9 * (x.z.abs() + x.z_dot.abs());
        assert!(
            (img.z - x.z).abs() < scale && (img.z_dot - x.z_dot).abs() < scale,
            "{img:?}"
        );
        assert_eq!(img.impacts.len(), 1);
        // Intensity m g nT: the momentum drag removes over one flight.
        let i = img.impacts[0].intensity;
        assert!(
            (i / (G * MASS * f64::from(n) * T) - 1.0).abs() < 1e-9,
            "{i}"
        );
        assert!(!img.sticks && !img.grazed && !img.contact);
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Shoots the bouncing ball's period-n orbit from its closed form moved by `off` (scaled by
/// the orbit's |z| and |ż|), and checks it against the closed form.
fn check_ball(r: f64, n: u32, stable: bool, off: f64) -> Orbit {
    let (gamma, psi) = ball_setting(r, n, 0.3, stable);
    let s = ball(r, gamma, n);
    let exact = ball_orbit(gamma, n, psi);
    let guess = InitialState {
        z: exact.z * (1.0 + off),
        z_dot: exact.z_dot * (1.0 - off),
    };
    let o = shoot(&s, n, Some(guess), &ShootOptions::default()).unwrap();
    let what = format!("r {r} n {n} stable {stable}: {o:?}");
    assert!(o.residual <= 1e-12, "{what}");
    assert!(
        rel(o.z, exact.z) < 1e-9 && rel(o.z_dot, exact.z_dot) < 1e-9,
        "{what}"
    );
    assert_eq!(o.impacts.len(), 1, "{what}");
    assert!((o.impacts_per_period - 1.0 / f64::from(n)).abs() < 1e-15);
    let imp = o.impacts[0];
    // At the phase ψ₀, t = ψ₀/ω from the strobe; intensity m g nT; approach −g nT/(1 + r).
    assert!(rel(imp.t, psi * T / (2.0 * PI)) < 1e-9, "{what}");
    assert!(
        rel(imp.intensity, MASS * G * f64::from(n) * T) < 1e-9,
        "{what}"
    );
    assert!(rel(imp.relative_speed, -G * f64::from(n) * T / (1.0 + r)) < 1e-9);
    assert_eq!(imp.flank, 0);
    // The idler's displacement there is the table's: x = y(t_i) = −A cos ψ₀, A = Γ g/ω².
    let amp = gamma * G * (T / (2.0 * PI)).powi(2);
    assert!(rel(imp.x, -amp * psi.cos()) < 1e-9, "{what}");
    // Multipliers: product r², sum 1 + r² + (1 + r)² Γ cos ψ₀.
    let [m0, m1] = o.multipliers;
    let (sum, prod) = (m0[0] + m1[0], m0[0] * m1[0] - m0[1] * m1[1]);
    let trace = 1.0 + r * r + (1.0 + r) * (1.0 + r) * gamma * psi.cos();
    assert!(rel(prod, r * r) < 1e-9, "{what}");
    assert!(rel(sum, trace) < 1e-9, "{sum} vs {trace}: {what}");
    assert_eq!(o.stable, stable, "{what}");
    assert!(!o.sticks && !o.contact);
    o
}

#[test]
fn shooting_finds_the_bouncing_balls_stable_period_n_orbits() {
    for r in [0.3, 0.5, 0.8] {
        for n in [1, 2] {
            let o = check_ball(r, n, true, 0.01);
            // cos ψ₀ < 0 with the trace inside (−(1 + r²), 1 + r²): a complex pair of modulus
            // r, or two real ones of product r², both inside the unit circle.
            assert!(o.multipliers.iter().all(|m| m[0].hypot(m[1]) < 1.0));
        }
    }
}

#[test]
fn shooting_finds_the_unstable_orbit_that_simulation_leaves() {
    for r in [0.3, 0.5, 0.8] {
        for n in [1, 2] {
            let o = check_ball(r, n, false, 0.01);
            // cos ψ₀ > 0: a saddle, the trace above 1 + r², one real multiplier above 1.
            assert!(
                o.multipliers[0][1] == 0.0 && o.multipliers[0][0] > 1.0,
                "{o:?}"
            );
            assert!(o.multipliers[1][0].abs() < 1.0);
        }
    }
    // A simulation started a hair (1e-9 of the state) off the saddle leaves it.
    let (r, n) = (0.5, 1);
    let (gamma, psi) = ball_setting(r, n, 0.3, false);
    let s = ball(r, gamma, n);
    let o = shoot(
        &s,
        n,
        Some(ball_orbit(gamma, n, psi)),
        &ShootOptions::default(),
    )
    .unwrap();
    let extra = format!(
        r#", "initial": {{"z": {}, "z_dot": {}}}"#,
        o.z * (1.0 + 1e-9),
        o.z_dot
    );
    let s = ball_from(r, gamma, n, &extra);
    let sim = rattlelab::simulate(&s).unwrap();
    let last = sim.strobe.last().unwrap();
    assert!(
        rel(last.z, o.z) > 1e-3 || rel(last.z_dot, o.z_dot) > 1e-3,
        "{last:?}"
    );
}

/// The scaled residuals e_0, e_1, … of the Newton iterates (from `NotConverged` after k
/// iterations), until convergence.
fn residuals(s: &Scenario, n: u32, guess: InitialState) -> Vec<f64> {
    let mut out = Vec::new();
    for k in 0..40 {
        let opts = ShootOptions {
            max_iterations: k,
            ..ShootOptions::default()
        };
        match shoot(s, n, Some(guess), &opts) {
            Err(Error::Orbit(OrbitError::NotConverged { residual, .. })) => out.push(residual),
            Ok(o) => {
                out.push(o.residual);
                return out;
            }
            Err(e) => panic!("{e}"),
        }
    }
    out
}

#[test]
fn newton_converges_quadratically() {
    for (r, n, stable) in [(0.5, 1, true), (0.3, 2, false)] {
        let (gamma, psi) = ball_setting(r, n, 0.3, stable);
        let s = ball(r, gamma, n);
        let exact = ball_orbit(gamma, n, psi);
        let guess = InitialState {
            z: exact.z * 1.05,
            z_dot: exact.z_dot * 0.95,
        };
        let e = residuals(&s, n, guess);
        assert!(*e.last().unwrap() <= 1e-12, "{e:?}");
        assert!(e.len() <= 8, "{e:?}");
        // Quadratic once close (e_k < 1e-3): e_{k+1} ≤ C e_k² (C = 100: a linear rate ρ would
        // need ρ ≤ 100 e_k, 3e-6 at e_k = 3e-8), down to the map's rounding
        // floor (1e-14 scaled); seen over at least two steps.
        let close: Vec<_> = e.windows(2).filter(|w| w[0] < 1e-3).collect();
        assert!(close.len() >= 2, "{e:?}");
        for w in close {
            assert!(w[1] <= 100.0 * w[0] * w[0] + 1e-14, "{e:?}");
        }
    }
}

/// Table 1 with the drag lowered to 0.1 N: a period-1 orbit with eight impacts a period, three
/// of them on flank 1, and no sticking.
fn both_flanks() -> Scenario {
    let json = r#"{"pair": {"driver_radius": 0.01415, "inertia": 0.000876,
        "idler_radius": 0.049975, "backlash": 0.0003, "restitution": 0.65, "drag_force": 0.1},
        "excitation": {"period": 0.08, "harmonics": [{"order": 1, "amplitude": 6.283185307179586}]},
        "run": {"transient_periods": 2000, "record_periods": 2000}}"#;
    Scenario::from_json(json).unwrap()
}

/// Central differences of the map in the scaled state (steps `h·j`, `h·v_s`) against its
/// Jacobian, entry by entry relative to the Jacobian's scaled norm.
fn check_jacobian(s: &Scenario, n: u32, x: InitialState, h: f64, tol: f64) {
    let j = s.pair().backlash();
    let v = s.pair().driver_radius()
        * s.excitation()
            .harmonics()
            .iter()
            .map(|h| h.amplitude)
            .sum::<f64>();
    let img = map(s, n, x).unwrap();
    let d = [j, v];
    let mut fd = [0.0; 4];
    for col in 0..2 {
        let at = |sign: f64| {
            let mut y = x;
            if col == 0 {
                y.z += sign * h * j;
            } else {
                y.z_dot += sign * h * v;
            }
            let m = map(s, n, y).unwrap();
            assert_eq!(
                m.impacts.len(),
                img.impacts.len(),
                "the step changes the impacts"
            );
            [m.z, m.z_dot]
        };
        let (p, q) = (at(1.0), at(-1.0));
        for row in 0..2 {
            // Scaled: ∂(row/d_row)/∂(col/d_col).
            fd[2 * row + col] = (p[row] - q[row]) / (2.0 * h * d[col]) * d[col] / d[row];
        }
    }
    let exact: Vec<f64> = (0..4)
        .map(|k| img.jacobian[k] * d[k % 2] / d[k / 2])
        .collect();
    let norm = exact.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    for k in 0..4 {
        assert!(
            (fd[k] - exact[k]).abs() <= tol * norm,
            "{k}: fd {fd:?} exact {exact:?}"
        );
    }
}

#[test]
fn the_jacobian_matches_central_differences_of_the_map() {
    // The ball's period-2 orbit (one impact) and a state near it.
    let (gamma, psi) = ball_setting(0.5, 2, 0.3, true);
    let x = ball_orbit(gamma, 2, psi);
    check_jacobian(&ball(0.5, gamma, 2), 2, x, 1e-6, 1e-6);
    // Eight impacts a period on both flanks: the periodic orbit, and its period-2 map from a
    // state off it.
    let s = both_flanks();
    let o = shoot(&s, 1, None, &ShootOptions::default()).unwrap();
    let x = InitialState {
        z: o.z,
        z_dot: o.z_dot,
    };
    check_jacobian(&s, 1, x, 1e-7, 1e-5);
    let off = InitialState {
        z: o.z + 1e-3 * s.pair().backlash(),
        z_dot: o.z_dot,
    };
    check_jacobian(&s, 2, off, 1e-7, 1e-5);
}

#[test]
fn multipliers_of_an_orbit_on_both_flanks_match_the_lyapunov_exponents_of_a_simulation() {
    let s = both_flanks();
    let o = shoot(&s, 1, None, &ShootOptions::default()).unwrap();
    assert!(o.residual <= 1e-12 && !o.sticks, "{o:?}");
    let on = |f: u8| o.impacts.iter().filter(|i| i.flank == f).count();
    assert!(on(0) >= 1 && on(1) >= 1, "{o:?}");
    // Phase volume: each impact multiplies it by r², free flight preserves it.
    let [m0, m1] = o.multipliers;
    let det = m0[0] * m1[0] - m0[1] * m1[1];
    let r: f64 = 0.65;
    assert!(rel(det, r.powi(2 * o.impacts.len() as i32)) < 1e-9, "{det}");
    // The simulation's exponents (Gram–Schmidt over 2000 periods) are ln|μ| of the period-1
    // orbit it settles on (real, distinct multipliers: the average converges geometrically).
    let sim = rattlelab::simulate(&s).unwrap();
    assert_eq!(sim.summary.period, Some(1));
    let l = sim.lyapunov.per_period.unwrap();
    let mu = [m0[0].hypot(m0[1]).ln(), m1[0].hypot(m1[1]).ln()];
    for k in 0..2 {
        assert!((l[k] - mu[k]).abs() < 1e-9 * mu[k].abs(), "{l:?} vs {mu:?}");
    }
    // Newton finds the same orbit from a start moved by 1% of the backlash.
    let guess = InitialState {
        z: o.z + 0.01 * s.pair().backlash(),
        z_dot: o.z_dot * 1.01,
    };
    let p = shoot(&s, 1, Some(guess), &ShootOptions::default()).unwrap();
    let j = s.pair().backlash();
    assert!(
        (p.z - o.z).abs() < 1e-11 * j && rel(p.z_dot, o.z_dot) < 1e-9,
        "{p:?}"
    );
    assert!(p.iterations >= 2 && p.impacts.len() == o.impacts.len());
    assert!(o.stable);
    assert_eq!(sim.summary.impacts_per_period, o.impacts_per_period);
}

#[test]
fn a_sticking_orbit_is_superstable_and_found_in_one_step() {
    let s = Scenario::from_json(preset("table1").unwrap()).unwrap();
    let o = shoot(&s, 1, None, &ShootOptions::default()).unwrap();
    assert!(o.sticks && o.stable, "{o:?}");
    assert_eq!(o.multipliers, [[0.0; 2]; 2]);
    assert_eq!(o.jacobian, [0.0; 4]);
    assert!(o.residual <= 1e-12);
    // DP = 0, so J = −I and one Newton step lands on P(s): from a state that sticks within
    // the period the next iterate is the fixed point.
    let guess = InitialState {
        z: 0.1 * s.pair().backlash(),
        z_dot: 0.0,
    };
    let first = map(&s, 1, guess).unwrap();
    assert!(first.sticks && first.jacobian == [0.0; 4]);
    let o = shoot(&s, 1, Some(guess), &ShootOptions::default()).unwrap();
    assert!(o.iterations <= 1 && o.residual == 0.0, "{o:?}");
    assert_eq!((o.z, o.z_dot), (first.z, first.z_dot));
}

#[test]
fn bad_periods_states_and_hopeless_starts_are_typed_errors() {
    let s = Scenario::from_json(preset("table1").unwrap()).unwrap();
    let j = s.pair().backlash();
    let field = |e: Error| e.detail().path.clone().unwrap_or_default();
    let at = |z: f64, z_dot: f64| InitialState { z, z_dot };
    assert_eq!(field(map(&s, 0, at(0.0, 0.0)).unwrap_err()), "period");
    assert_eq!(
        field(map(&s, 1, at(2.0 * j, 0.0)).unwrap_err()),
        "initial.z"
    );
    assert_eq!(
        field(map(&s, 1, at(0.0, -0.1)).unwrap_err()),
        "initial.z_dot"
    );
    assert_eq!(field(map(&s, 1, at(j, 0.1)).unwrap_err()), "initial.z_dot");
    assert_eq!(
        field(map(&s, 1, at(f64::NAN, 0.0)).unwrap_err()),
        "initial.z"
    );
    let bad = ShootOptions {
        tolerance: 0.0,
        ..ShootOptions::default()
    };
    assert_eq!(field(shoot(&s, 1, None, &bad).unwrap_err()), "tolerance");
    // Out of iterations: NotConverged with the residual reached.
    let (gamma, psi) = ball_setting(0.5, 1, 0.3, true);
    let x = ball_orbit(gamma, 1, psi);
    let far = InitialState {
        z: x.z * 1.3,
        z_dot: x.z_dot,
    };
    let one = ShootOptions {
        max_iterations: 1,
        ..ShootOptions::default()
    };
    match shoot(&ball(0.5, gamma, 1), 1, Some(far), &one) {
        Err(Error::Orbit(OrbitError::NotConverged {
            iterations,
            residual,
            ..
        })) => assert!(iterations == 1 && residual > 1e-12),
        other => panic!("{other:?}"),
    }
}

#[test]
fn an_impact_on_the_strobe_is_sampled_after_it_and_linearised_there() {
    // The harmonic's phase ψ₀ puts the impact of the period-n orbit on t = 0 (and nT): the
    // strobe state is the rebound (0, −r u⁻) with u⁻ = −g nT/(1 + r), and the map from it ends
    // on the next impact at nT, which the strobe convention samples after the impact.
    for (r, n) in [(0.5, 1), (0.8, 2)] {
        let (gamma, psi) = ball_setting(r, n, 0.3, true);
        let s = ball_at(r, gamma, n, psi, "");
        let nt = f64::from(n) * T;
        let rebound = r * G * nt / (1.0 + r);
        let x = InitialState {
            z: 0.0,
            z_dot: rebound,
        };
        let img = map(&s, n, x).unwrap();
        let j = s.pair().backlash();
        assert!(
            img.z <= 1e-12 * j && rel(img.z_dot, rebound) < 1e-9,
            "{img:?}"
        );
        assert_eq!(img.impacts.len(), 1);
        assert_eq!(img.impacts[0].t, 0.0);
        // The Jacobian includes that impact's saltation: the closed-form trace and r².
        let [a, b, c, d] = img.jacobian;
        let trace = 1.0 + r * r + (1.0 + r) * (1.0 + r) * gamma * psi.cos();
        assert!(rel(a + d, trace) < 1e-9, "{img:?}");
        assert!(rel(a * d - b * c, r * r) < 1e-9, "{img:?}");
        // From a slower take-off the impact comes before nT; Newton lands on the orbit.
        let below = InitialState {
            z: 0.0,
            z_dot: rebound * (1.0 - 1e-4),
        };
        let o = shoot(&s, n, Some(below), &ShootOptions::default()).unwrap();
        assert!(o.z <= 1e-12 * j && rel(o.z_dot, rebound) < 1e-9, "{o:?}");
    }
}

#[test]
fn the_period_one_orbit_flips_at_the_closed_form_period_doubling_onto_a_period_two_orbit() {
    let (r, n) = (0.5, 1);
    let g1 = PI * (1.0 - r) / (1.0 + r);
    let k = 2.0 * (1.0 + r * r) / ((1.0 + r) * (1.0 + r));
    let g_pd = g1.hypot(k);
    // The stable branch's multiplier passes through −1 at Γ_PD: above −1 below it, under −1
    // above it; the other multiplier is r²/μ₁.
    let mut branch = Vec::new();
    for gamma in [g_pd * (1.0 - 1e-6), g_pd * (1.0 + 1e-6), g_pd * 1.01] {
        let psi = PI - (g1 / gamma).asin();
        let s = ball(r, gamma, n);
        let o = shoot(
            &s,
            n,
            Some(ball_orbit(gamma, n, psi)),
            &ShootOptions::default(),
        )
        .unwrap();
        assert_eq!(o.multipliers[0][1], 0.0, "{o:?}");
        branch.push((o.multipliers[0][0], o.stable, s, o));
    }
    assert!(branch[0].0 > -1.0 && branch[0].1);
    assert!(branch[1].0 < -1.0 && !branch[1].1);
    assert!((branch[0].0 + 1.0).abs() < 1e-5 && (branch[1].0 + 1.0).abs() < 1e-5);
    // Past it a run started near the flip-unstable orbit settles on the period-2 orbit, which
    // shooting with n = 2 converges on: stable, one impact a period, not a fixed point of P.
    let (_, _, s, o) = &branch[2];
    let extra = format!(
        r#", "initial": {{"z": {}, "z_dot": {}}}"#,
        o.z * (1.0 + 1e-6),
        o.z_dot
    );
    let gamma = g_pd * 1.01;
    let sim = rattlelab::simulate(&ball_from(r, gamma, 1, &extra)).unwrap();
    assert_eq!(sim.summary.period, Some(2));
    let last = sim.strobe.last().unwrap();
    let guess = InitialState {
        z: last.z,
        z_dot: last.z_dot,
    };
    let two = shoot(s, 2, Some(guess), &ShootOptions::default()).unwrap();
    assert!(two.stable && two.impacts.len() == 2, "{two:?}");
    let once = map(
        s,
        1,
        InitialState {
            z: two.z,
            z_dot: two.z_dot,
        },
    )
    .unwrap();
    assert!(rel(once.z_dot, two.z_dot) > 1e-4, "{once:?} {two:?}");
    // Its two multipliers multiply to r⁴ (two impacts).
    let [m0, m1] = two.multipliers;
    assert!(rel(m0[0] * m1[0] - m0[1] * m1[1], r.powi(4)) < 1e-9);
}

/// The bouncing ball's gap z(t) over its flight from the impact at t_i − nT, closed form:
/// ballistic x from the table's position with take-off speed g nT/2, minus the table's y.
fn ball_gap(gamma: f64, n: u32, psi0: f64, t: f64) -> f64 {
    let omega = 2.0 * PI / T;
    let amp = gamma * G / (omega * omega);
    let y = |t: f64| -amp * (omega * t).cos();
    let nt = f64::from(n) * T;
    let t0 = psi0 / omega - nt;
    let tau = t - t0;
    y(t0) + G * nt / 2.0 * tau - G * tau * tau / 2.0 - y(t)
}

#[test]
fn the_flank_clearance_is_the_nearest_flight_extremum_of_the_closed_form() {
    for (r, n) in [(0.5, 1), (0.3, 2), (0.8, 2)] {
        let (gamma, psi) = ball_setting(r, n, 0.3, true);
        let s = ball(r, gamma, n);
        let j = s.pair().backlash();
        let o = shoot(
            &s,
            n,
            Some(ball_orbit(gamma, n, psi)),
            &ShootOptions::default(),
        )
        .unwrap();
        // Every interior extremum of z over the flight: bracketed on a fine grid, refined by
        // golden-section search; a maximum's distance from flank 1, a minimum's from flank 0.
        let nt = f64::from(n) * T;
        let t0 = psi * T / (2.0 * PI) - nt;
        let z = |t: f64| ball_gap(gamma, n, psi, t);
        let steps = 20_000;
        let at = |k: usize| t0 + nt * k as f64 / steps as f64;
        let mut clearance = f64::INFINITY;
        for k in 1..steps {
            let (a, b, c) = (z(at(k - 1)), z(at(k)), z(at(k + 1)));
            let max = b > a && b >= c;
            if !(max || (b < a && b <= c)) {
                continue;
            }
            let sign = if max { 1.0 } else { -1.0 };
            let (mut lo, mut hi) = (at(k - 1), at(k + 1));
            let phi = 0.5 * (5f64.sqrt() - 1.0);
            for _ in 0..100 {
                let (x1, x2) = (hi - phi * (hi - lo), lo + phi * (hi - lo));
                if sign * z(x1) > sign * z(x2) {
                    hi = x2;
                } else {
                    lo = x1;
                }
            }
            let ze = z(0.5 * (lo + hi));
            clearance = clearance.min(if max { j - ze } else { ze });
        }
        assert!(clearance.is_finite());
        assert!(
            rel(o.flank_clearance, clearance) < 1e-9,
            "{} vs {clearance}",
            o.flank_clearance
        );
        // And the approach speed g nT/(1 + r).
        assert!(rel(o.min_approach_speed, G * nt / (1.0 + r)) < 1e-9);
    }
}
