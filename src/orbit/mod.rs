//! Periodic orbits of the stroboscopic map and their bifurcations (docs/model.md section 3,
//! "Periodic orbits and continuation").
//!
//! A period-n orbit is a fixed point `P^n(s) = s` of the stroboscopic map, `s = (z, ż)` at a
//! period boundary `t = kT`. `shoot` finds one by Newton's method with the exact Jacobian
//! `DP^n` (free-flight shears, saltation matrices at impacts, zero through a stick) carried along
//! the solver's event stream; its eigenvalues are the orbit's Floquet multipliers (`floquet`).
//! `continuation` follows an orbit through a scenario parameter by pseudo-arclength, detecting
//! and locating period doublings, folds, Neimark–Sacker points, grazings and the onset of
//! sticking, and switches onto the period-2n branch at a period doubling. `basins` colours a
//! grid of initial states by the attractor each reaches.
//!
//! Units: gaps z in m, rates ż in m/s, times in s, intensities in N·s; a parameter's value is in
//! the SI unit of its path ([`crate::doc::parameter::Parameter::unit`]). Residuals and tolerances are in the
//! scaled state: z over the backlash j, ż over the driver's pitch-line speed `v_s = R_d Σ H_k`.

use serde::Serialize;

pub mod basins;
pub mod continuation;
pub mod detect;
pub mod floquet;
pub mod shoot;

pub use shoot::{map, shoot, MapImage, ShootOptions};

// Submodules (each added by the change that writes it): `shoot` (Newton shooting and the map
// `P^n` with its Jacobian), `floquet` (multipliers), `continuation` (pseudo-arclength and
// bifurcations), `basins` (basins of attraction).

/// One impact of a periodic orbit, over one orbit period `nT` from its strobe.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct OrbitImpact {
    /// Time from the strobe, s, in `[0, nT)`.
    pub t: f64,
    /// Flank hit: 0 (z = 0) or 1 (z = backlash).
    pub flank: u8,
    /// Impact intensity I = m(ẋ⁺ − ẋ⁻), N·s: positive on flank 0, negative on flank 1.
    pub intensity: f64,
    /// Idler displacement x at the impact, m (the same quantity a sweep's points carry).
    pub x: f64,
    /// Approach speed ż⁻, m/s: negative on flank 0, positive on flank 1.
    pub relative_speed: f64,
}

/// A periodic orbit: a fixed point of `P^n`, with its Floquet multipliers.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Orbit {
    /// The orbit's period n, in excitation periods.
    pub period: u32,
    /// Gap at the strobe (phase 0), m.
    pub z: f64,
    /// Gap rate at the strobe, m/s.
    pub z_dot: f64,
    /// Whether the idler rests on a flank at the strobe.
    pub contact: bool,
    /// The impacts of one orbit period nT, in time order.
    pub impacts: Vec<OrbitImpact>,
    /// Reported impacts per excitation period (impacts over nT, divided by n).
    pub impacts_per_period: f64,
    /// Whether the orbit sticks (superstable: `DP^n = 0`).
    pub sticks: bool,
    /// `DP^n = ∂(z, ż)/∂(z₀, ż₀)` at the orbit, row-major; units: `[[1, s], [1/s, 1]]`.
    pub jacobian: [f64; 4],
    /// The Floquet multipliers (eigenvalues of `DP^n`) as `[re, im]`, largest modulus first.
    pub multipliers: [[f64; 2]; 2],
    /// Whether both multipliers lie strictly inside the unit circle.
    pub stable: bool,
    /// Final scaled residual ‖P^n(s) − s‖∞ (dimensionless).
    pub residual: f64,
    /// Newton iterations used.
    pub iterations: u32,
    /// Smallest distance of an interior flight extremum from a flank over the orbit, m
    /// (grazing when it reaches 0; infinite without such an extremum).
    pub flank_clearance: f64,
    /// Smallest |approach speed| of the orbit's impacts, m/s (infinite without impacts).
    pub min_approach_speed: f64,
}
