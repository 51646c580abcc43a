//! The paper's method, as a naive implementation would write it: fixed-step integration with a
//! sign check of the gaps after every step (paper section 3: "the iteration step size is defined
//! as 1e-6 sec").
//!
//! Each step advances the idler's free flight `m ẍ = −F` by `dt` (the update
//! `x += v dt − (F/m) dt²/2`, `v −= (F/m) dt` is exact for a constant force, so any Runge–Kutta
//! scheme gives the same numbers: the method's only error is where it puts the impacts), then
//! evaluates the driving tooth `y(t)`, `ẏ(t)` at the new time and checks the gap `z = x − y`:
//! - `z < 0` is an impact on flank 0, `z > j` one on flank 1, recorded at the step's time;
//!   the idler is put back on the flank and Newton's law `ż⁺ = −r ż⁻` applied;
//! - chatter and sticking: an impact whose rebound `r|ż⁻|` is below the scenario's chatter speed
//!   while the relative acceleration presses the idler onto that flank starts sticking (the same
//!   rule, and the same `v_c`, as the event-driven solver, so impact counts are comparable); a
//!   sticking idler moves with the flank and is released at the first step where the release
//!   function `ÿ + F/m` no longer presses it.
//!
//! Impact times are thus late by up to one step: the method is first order in `dt`. Time is
//! `n · dt` (not a running sum) and the excitation is evaluated from the scenario's own
//! parameters (not through the solver's code), so this is an independent implementation.

use rattlelab::solver::Impact;
use rattlelab::Scenario;
use std::f64::consts::TAU;

/// One harmonic of the driving tooth on the pitch line.
#[derive(Debug, Clone, Copy)]
struct Tooth {
    /// ω_k, rad/s.
    omega: f64,
    /// Displacement amplitude R_d H_k / ω_k, m.
    disp: f64,
    /// Velocity amplitude R_d H_k, m/s.
    vel: f64,
    /// Acceleration amplitude R_d H_k ω_k, m/s².
    acc: f64,
    /// φ_k, rad.
    phase: f64,
}

/// The result of a fixed-step run.
#[derive(Debug, Clone)]
pub struct FixedStepRun {
    /// Impacts after the transient, in time order (same fields as the solver's).
    pub impacts: Vec<Impact>,
    /// Steps taken over the whole run.
    pub steps: u64,
    /// Sticking intervals started over the whole run.
    pub sticks: u64,
}

/// Runs `s` (transient + recorded periods, from the scenario's initial state or resting on
/// flank 0) with the fixed step `dt` (s).
pub fn simulate(s: &Scenario, dt: f64) -> FixedStepRun {
    let rd = s.pair().driver_radius();
    let period = s.excitation().period();
    let teeth: Vec<Tooth> = s
        .excitation()
        .harmonics()
        .iter()
        .map(|h| {
            let omega = f64::from(h.order) * TAU / period;
            Tooth {
                omega,
                disp: rd * h.amplitude / omega,
                vel: rd * h.amplitude,
                acc: rd * h.amplitude * omega,
                phase: h.phase,
            }
        })
        .collect();
    // y, ẏ, ÿ at time t.
    let tooth = |t: f64| {
        let (mut y, mut yd, mut ydd) = (0.0, 0.0, 0.0);
        for h in &teeth {
            let (sn, cs) = (h.omega * t + h.phase).sin_cos();
            y -= h.disp * cs;
            yd += h.vel * sn;
            ydd += h.acc * cs;
        }
        (y, yd, ydd)
    };
    let j = s.pair().backlash();
    let r = s.pair().restitution();
    let m = s.pair().mass();
    let a = s.pair().drag_force() / m;
    let vc = s.run().chatter_speed;
    let t_rec = f64::from(s.run().transient_periods) * period;
    let t_end = t_rec + f64::from(s.run().record_periods) * period;
    let n_steps = (t_end / dt).round() as u64;
    // Flank 0 is pressed while ÿ + F/m > 0, flank 1 while it is < 0.
    let pressed = |flank: u8, ydd: f64| {
        if flank == 0 {
            ydd + a > 0.0
        } else {
            ydd + a < 0.0
        }
    };

    let (y0, yd0, ydd0) = tooth(0.0);
    let (z0, zd0) = s.run().initial.map_or((0.0, 0.0), |i| (i.z, i.z_dot));
    let mut x = y0 + z0;
    let mut v = yd0 + zd0;
    let mut stuck: Option<u8> = match s.run().initial {
        None if pressed(0, ydd0) => Some(0),
        Some(i) if i.z == 0.0 && i.z_dot == 0.0 && pressed(0, ydd0) => Some(0),
        Some(i) if i.z == j && i.z_dot == 0.0 && pressed(1, ydd0) => Some(1),
        _ => None,
    };
    let mut impacts = Vec::new();
    let mut sticks = u64::from(stuck.is_some());

    for n in 1..=n_steps {
        let t = n as f64 * dt;
        let (y, yd, ydd) = tooth(t);
        if let Some(flank) = stuck {
            // Glued to the flank; released where the drive stops pressing it.
            let zf = if flank == 0 { 0.0 } else { j };
            x = y + zf;
            v = yd;
            if !pressed(flank, ydd) {
                stuck = None;
            }
            continue;
        }
        x += v * dt - 0.5 * a * dt * dt;
        v -= a * dt;
        let z = x - y;
        let flank = if z < 0.0 {
            0u8
        } else if z > j {
            1u8
        } else {
            continue;
        };
        let zf = if flank == 0 { 0.0 } else { j };
        let u = v - yd; // approach speed ż⁻
        x = y + zf;
        v = yd - r * u;
        if t >= t_rec {
            let k = (t / period).floor();
            impacts.push(Impact {
                t,
                period: k as u64,
                phase: t - k * period,
                flank,
                intensity: -m * (1.0 + r) * u,
                x,
                relative_speed: u,
            });
        }
        if r * u.abs() < vc && pressed(flank, ydd) {
            stuck = Some(flank);
            sticks += 1;
            v = yd;
        }
    }
    FixedStepRun {
        impacts,
        steps: n_steps,
        sticks,
    }
}
