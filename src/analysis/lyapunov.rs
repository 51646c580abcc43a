//! The largest Lyapunov exponent of the stroboscopic map by two nearby trajectories (Benettin's
//! method), independent of the solver's saltation-matrix computation
//! ([`crate::solver::Lyapunov`]) and used to check it.
//!
//! A reference and a perturbed state, `d₀` apart in the scaled coordinates
//! `(z / j, ż / v_s)` (`v_s = R_d Σ H_k`), are each advanced one period by the solver (a run of
//! one recorded period from that state); the separation's growth `ln(d/d₀)` is summed and the
//! perturbed state re-placed at `d₀` along the new separation. Renormalising at every period
//! boundary keeps both trajectories inside one flight segment there, so the two share their event
//! sequence as long as no grazing contact falls between them. A period in which they do not (one
//! of them makes an impact the other misses: a graze between them) is not linearisable; it is not
//! dropped silently: the estimate is then `None`, like a superstable one. The saltation-matrix
//! exponents ([`crate::solver::Lyapunov`]) instead leave an exact graze's period out and count it
//! (`graze_periods`).

use crate::error::Error;
use crate::scenario::{InitialState, Scenario};
use crate::solver::simulate;

/// The relative state `(z, ż)` after one period (m, m/s) and the number of impacts on the way.
type Advanced = ((f64, f64), usize);

/// Advances a relative state by one period: the state at its end and the impacts on the way;
/// `None` when the idler is in contact at the end.
fn step(s: &Scenario, z: f64, zd: f64) -> Result<Option<Advanced>, Error> {
    let mut one = s.clone();
    one.run.transient_periods = 0;
    one.run.record_periods = 1;
    one.run.initial = Some(InitialState { z, z_dot: zd });
    let sim = simulate(&one)?;
    let Some(end) = sim.strobe.last() else {
        return Ok(None);
    };
    Ok((!end.contact && sim.sticks.is_empty()).then_some(((end.z, end.z_dot), sim.impacts.len())))
}

/// Largest exponent in nepers per period over `periods` periods, after `transient` periods from
/// the scenario's start; `None` when either trajectory sticks or their separation vanishes
/// (superstable), or when a graze separates them (their impact counts in a period differ: no
/// linearisation). `d0` is the scaled separation (e.g. 1e-9).
pub fn two_trajectory(
    s: &Scenario,
    transient: u32,
    periods: u32,
    d0: f64,
) -> Result<Option<f64>, Error> {
    let j = s.pair.backlash;
    let vs = s.pair.driver_radius * s.excitation.amplitude_sum();
    let vs = if vs > 0.0 { vs } else { 1.0 };
    // The state after the transient.
    let mut warm = s.clone();
    warm.run.transient_periods = 0;
    warm.run.record_periods = transient.max(1);
    let sim = simulate(&warm)?;
    let Some(start) = sim.strobe.last() else {
        return Ok(None);
    };
    if start.contact {
        return Ok(None);
    }
    let (mut z, mut zd) = (start.z, start.z_dot);
    // Perturb along the diagonal of the scaled space, inward from the nearer flank.
    let (mut dz, mut dv) = (d0 / 2f64.sqrt(), d0 / 2f64.sqrt());
    if z > 0.5 * j {
        dz = -dz;
    }
    let mut sum = 0.0;
    for _ in 0..periods {
        let p = (z + dz * j, zd + dv * vs);
        let (Some((a, na)), Some((b, nb))) = (step(s, z, zd)?, step(s, p.0.clamp(0.0, j), p.1)?)
        else {
            return Ok(None);
        };
        if na != nb {
            return Ok(None);
        }
        let (ez, ev) = ((b.0 - a.0) / j, (b.1 - a.1) / vs);
        let d = ez.hypot(ev);
        if d == 0.0 {
            return Ok(None);
        }
        sum += (d / d0).ln();
        (dz, dv) = (ez * d0 / d, ev * d0 / d);
        (z, zd) = a;
    }
    Ok(Some(sum / f64::from(periods)))
}
