//! Newton shooting and Floquet multipliers (docs/model.md section 3, "Periodic orbits and
//! continuation") checked against closed forms: the bouncing ball on a vibrating table (a
//! backlash far too large to reach flank 1, one harmonic, drag F), a sticking orbit, and an
//! orbit with impacts on both flanks whose multipliers must match the Lyapunov exponents of a
//! long simulation; the Jacobian against central finite differences of the map.

use rattlelab::model::InitialState;
use rattlelab::orbit::map;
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
    let omega = 2.0 * PI / T;
    let h = gamma * G / (RD * omega);
    let amp = gamma * G / (omega * omega);
    let nt = f64::from(n) * T;
    let height = G * nt * nt / 8.0 + 2.0 * amp;
    let json = format!(
        r#"{{"pair": {{"driver_radius": {RD}, "mass": {MASS}, "backlash": {j},
             "restitution": {r}, "drag_force": {f}}},
            "excitation": {{"period": {T}, "harmonics": [{{"order": 1, "amplitude": {h}}}]}},
            "run": {{"transient_periods": 300, "record_periods": 50}}}}"#,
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
