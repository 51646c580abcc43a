//! The driver's angular-velocity fluctuation, paper (8):
//! `Ω(t) = Σ_k H_k sin(ω_k t + φ_k)` with `ω_k = n_k · 2π / T` and integer orders `n_k ≥ 1`,
//! so that the excitation is exactly T-periodic.

use crate::error::{finite, non_negative, positive, whole, ParamError};
use std::f64::consts::TAU;

/// Largest harmonic order n_k of an excitation. The solver resolves time to about `1e-15 T`, so a
/// harmonic of order n is resolved to about `1e-15 n` of its own period: `1e-10` at this bound.
pub const MAX_ORDER: u32 = 100_000;
/// Shortest base period T, s: a base frequency of 1 MHz, far above any drivetrain excitation
/// (firing orders reach about 1 kHz, gear mesh about 10 kHz); with [`MAX_ORDER`] it keeps
/// `ω ≤ 6.3e11 rad/s`, so that the drive's derivative bounds `R_d Σ H ω³` stay finite for any
/// sensible amplitude (the document layer checks that they do, `crate::doc::limits`).
pub const MIN_PERIOD: f64 = 1e-6;
/// Longest base period T, s (about 11.6 days): over the most periods a run may have
/// (`crate::doc::scenario::MAX_PERIODS`) its time stays far inside the range of f64, and the
/// tooth displacement `R_d H T / (2π n)` stays finite.
pub const MAX_PERIOD: f64 = 1e6;

/// One harmonic of the driver's angular-velocity fluctuation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonic {
    /// Integer order n_k ≥ 1: the harmonic's angular frequency is n_k · 2π / T.
    pub order: u32,
    /// Angular-velocity amplitude H_k, rad/s (≥ 0).
    pub amplitude: f64,
    /// Phase φ_k, rad.
    pub phase: f64,
}

/// A validated, T-periodic driver excitation.
#[derive(Debug, Clone, PartialEq)]
pub struct Excitation {
    /// Base period T, s.
    pub(crate) period: f64,
    /// The harmonics (possibly empty: no excitation).
    pub(crate) harmonics: Vec<Harmonic>,
}

impl Excitation {
    /// Base period T, s.
    pub fn period(&self) -> f64 {
        self.period
    }

    /// The harmonics (possibly empty: no excitation).
    pub fn harmonics(&self) -> &[Harmonic] {
        &self.harmonics
    }
}

impl Excitation {
    /// Validates and builds an excitation. `period` in s; amplitudes in rad/s; phases in rad.
    pub fn new(period: f64, harmonics: Vec<Harmonic>) -> Result<Self, ParamError> {
        check_period("excitation.period", period)?;
        for (k, h) in harmonics.iter().enumerate() {
            whole(
                &format!("excitation.harmonics[{k}].order"),
                f64::from(h.order),
                1.0,
                f64::from(MAX_ORDER),
            )?;
            check_amplitude(&format!("excitation.harmonics[{k}].amplitude"), h.amplitude)?;
            finite(&format!("excitation.harmonics[{k}].phase"), h.phase)?;
        }
        Ok(Self { period, harmonics })
    }

    /// Angular frequency ω_k = n_k · 2π / T of harmonic `k`, rad/s.
    pub fn omega(&self, k: usize) -> f64 {
        f64::from(self.harmonics[k].order) * TAU / self.period
    }

    /// Sum of the amplitudes Σ H_k, rad/s.
    pub fn amplitude_sum(&self) -> f64 {
        self.harmonics.iter().map(|h| h.amplitude).sum()
    }

    /// The driver's angular velocity Ω(t), rad/s, at time `t` in s.
    pub fn angular_velocity(&self, t: f64) -> f64 {
        (0..self.harmonics.len())
            .map(|k| {
                let h = &self.harmonics[k];
                h.amplitude * (self.omega(k) * t + h.phase).sin()
            })
            .sum()
    }

    /// The driver's angular acceleration dΩ/dt, rad/s², at time `t` in s (paper (9)).
    pub fn angular_acceleration(&self, t: f64) -> f64 {
        (0..self.harmonics.len())
            .map(|k| {
                let h = &self.harmonics[k];
                let w = self.omega(k);
                h.amplitude * w * (w * t + h.phase).cos()
            })
            .sum()
    }
}

/// A base period T: finite, > 0 s, and from [`MIN_PERIOD`] to [`MAX_PERIOD`] ("between 1e-6 and
/// 1e6 s"; a value ≤ 0 keeps the message "greater than 0 s").
pub(crate) fn check_period(field: &str, v: f64) -> Result<f64, ParamError> {
    positive(field, v, "s")?;
    if (MIN_PERIOD..=MAX_PERIOD).contains(&v) {
        return Ok(v);
    }
    Err(ParamError::OutOfRange {
        field: field.into(),
        value: v,
        allowed: crate::error::Allowed::words(format!(
            "between {MIN_PERIOD:e} and {MAX_PERIOD:e} s"
        ))
        .with_lower(MIN_PERIOD, true, "s")
        .with_upper(MAX_PERIOD, true, "s"),
    })
}

/// A harmonic's angular-velocity amplitude H: finite and >= 0 rad/s (the rule of
/// [`Excitation::new`], also used for a design variable's bounds).
pub(crate) fn check_amplitude(field: &str, v: f64) -> Result<f64, ParamError> {
    non_negative(field, v, "rad/s")
}
