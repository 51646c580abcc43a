//! The driving tooth's motion on the pitch line and the idler's closed-form free flight relative
//! to it, evaluated without cancellation.
//!
//! With `Ω(t) = Σ H_k sin(ω_k t + φ_k)` the driving tooth moves by
//! `y(t) = −R_d Σ (H_k/ω_k) cos θ_k`, `ẏ = R_d Σ H_k sin θ_k`, `ÿ = R_d Σ H_k ω_k cos θ_k`
//! (`θ_k = ω_k t + φ_k`). In free flight `m ẍ = −F`, so the gap `z = x − y` from a segment start
//! `(τ₀, z₀, ż₀)` is
//! `z(s) = z₀ + ż₀ s − (F/m) s²/2 − D(s)` with `D(s) = y(τ₀+s) − y(τ₀) − ẏ(τ₀) s`.
//! `D` is the quantity that cancels; per harmonic it is computed as
//! `c_k [cos θ₀ · 2 sin²(δ/2) − sin θ₀ (δ − sin δ)]` with `δ = ω_k s`, `c_k = R_d H_k / ω_k`, and a
//! series for `δ − sin δ` at small `δ`, so that its relative accuracy holds down to `s → 0`.

use crate::error::{Allowed, ParamError};
use crate::scenario::Scenario;

/// One harmonic of the driving tooth's pitch-line motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ToothHarmonic {
    /// Angular frequency ω_k, rad/s.
    pub omega: f64,
    /// Displacement amplitude c_k = R_d H_k / ω_k, m.
    pub disp: f64,
    /// Velocity amplitude R_d H_k, m/s.
    pub vel: f64,
    /// Acceleration amplitude R_d H_k ω_k, m/s².
    pub acc: f64,
    /// Phase φ_k, rad.
    pub phase: f64,
}

/// The driving tooth's motion plus the idler's drag deceleration: everything the flight closed
/// form needs. Times given to its methods are phases τ in `[0, T)` (or any time: the excitation is
/// T-periodic, and phases keep the arguments small).
#[derive(Debug, Clone, PartialEq)]
pub struct Drive {
    pub(crate) harmonics: Vec<ToothHarmonic>,
    /// Drag deceleration a = F/m, m/s².
    pub(crate) drag_acc: f64,
    /// Base period T, s.
    pub(crate) period: f64,
    /// Backlash j, m.
    pub(crate) backlash: f64,
    /// Bound on |ÿ|: R_d Σ H_k ω_k, m/s².
    pub(crate) acc_bound: f64,
    /// Bound on |y⃛|: R_d Σ H_k ω_k², m/s³.
    pub(crate) jerk_bound: f64,
    /// Bound on |y⁗|: R_d Σ H_k ω_k³, m/s⁴.
    pub(crate) snap_bound: f64,
}

impl Drive {
    /// The drive of a validated scenario.
    pub fn new(s: &Scenario) -> Self {
        let harmonics: Vec<(f64, f64, f64)> = (s.excitation.harmonics.iter().enumerate())
            .map(|(k, h)| (s.excitation.omega(k), h.amplitude, h.phase))
            .collect();
        Self::from_parts(
            s.pair.driver_radius,
            s.excitation.period,
            &harmonics,
            s.pair.drag_deceleration(),
            s.pair.backlash,
        )
    }

    /// The drive from its parts: driver radius R_d (m), base period T (s), the harmonics as
    /// `(ω_k rad/s, H_k rad/s, φ_k rad)` (those of zero amplitude are dropped), the drag
    /// deceleration F/m (m/s²) and the backlash (m). No validation: [`Drive::new`] takes a
    /// validated scenario; the tests build drives beyond the document's limits with this.
    pub(crate) fn from_parts(
        rd: f64,
        period: f64,
        harmonics: &[(f64, f64, f64)],
        drag_acc: f64,
        backlash: f64,
    ) -> Self {
        let harmonics: Vec<ToothHarmonic> = harmonics
            .iter()
            .filter(|(_, amplitude, _)| *amplitude > 0.0)
            .map(|&(omega, amplitude, phase)| ToothHarmonic {
                omega,
                disp: rd * amplitude / omega,
                vel: rd * amplitude,
                acc: rd * amplitude * omega,
                phase,
            })
            .collect();
        let acc_bound = harmonics.iter().map(|h| h.acc).sum();
        let jerk_bound = harmonics.iter().map(|h| h.acc * h.omega).sum();
        let snap_bound = harmonics.iter().map(|h| h.acc * h.omega * h.omega).sum();
        Self {
            harmonics,
            drag_acc,
            period,
            backlash,
            acc_bound,
            jerk_bound,
            snap_bound,
        }
    }

    /// Driving tooth displacement y(τ), m.
    pub fn y(&self, tau: f64) -> f64 {
        self.harmonics
            .iter()
            .map(|h| -h.disp * (h.omega * tau + h.phase).cos())
            .sum()
    }

    /// Driving tooth velocity ẏ(τ), m/s.
    pub fn y_dot(&self, tau: f64) -> f64 {
        self.harmonics
            .iter()
            .map(|h| h.vel * (h.omega * tau + h.phase).sin())
            .sum()
    }

    /// Driving tooth acceleration ÿ(τ), m/s².
    pub fn y_ddot(&self, tau: f64) -> f64 {
        self.harmonics
            .iter()
            .map(|h| h.acc * (h.omega * tau + h.phase).cos())
            .sum()
    }

    /// Driving tooth jerk y⃛(τ), m/s³.
    pub fn y_dddot(&self, tau: f64) -> f64 {
        self.harmonics
            .iter()
            .map(|h| -h.acc * h.omega * (h.omega * tau + h.phase).sin())
            .sum()
    }

    /// For a cell of half-width `w` (s) around phase `tau`: `(h(τ), w·h'(τ), w²·M₂)`, m/s² each,
    /// with `M₂ = R_d Σ H_k ω_k³ ≥ max|h''|`. Every term is an acceleration amplitude times a
    /// power of the dimensionless `ω_k w`, so neither overflows nor underflows where `R_d H_k ω_k`
    /// and `F/m` are finite, however small or large the period and the orders are (`ω_k³` alone
    /// overflows for T below about 1e-100 s and underflows for T above about 1e100 s).
    pub(crate) fn release_cell(&self, tau: f64, w: f64) -> (f64, f64, f64) {
        let (acc, dw, m2w2) = self.acc_cell(tau, w);
        (acc + self.drag_acc, dw, m2w2)
    }

    /// For a cell of half-width `w` (s) around phase `tau`: `(ÿ(τ), w·y⃛(τ), w²·M₂)`, m/s² each,
    /// `M₂ = R_d Σ H_k ω_k³ ≥ max|y⁗|`, in the scaled form of [`Drive::release_cell`].
    pub(crate) fn acc_cell(&self, tau: f64, w: f64) -> (f64, f64, f64) {
        let mut dw = 0.0;
        let mut m2w2 = 0.0;
        for h in &self.harmonics {
            let ow = h.omega * w;
            dw -= h.acc * ow * (h.omega * tau + h.phase).sin();
            m2w2 += h.acc * ow * ow;
        }
        (self.y_ddot(tau), dw, m2w2)
    }

    /// Whether every amplitude the closed forms use (displacement, velocity and acceleration of
    /// each harmonic, the drag deceleration F/m and their sums) is a finite number, so that the
    /// event search's bounds are finite and its work bounded.
    pub(crate) fn scales_finite(&self) -> bool {
        let sum: f64 = self
            .harmonics
            .iter()
            .map(|h| h.disp.abs() + h.vel.abs() + h.acc.abs())
            .sum();
        sum.is_finite()
            && self.drag_acc.is_finite()
            && (self.acc_bound + self.drag_acc.abs()).is_finite()
            && self.harmonics.iter().all(|h| h.omega.is_finite())
    }

    /// The release function `h(τ) = ÿ(τ) + F/m`, m/s²: the relative acceleration in free flight is
    /// `z̈ = −h`, so an idler resting on flank 0 is pressed onto it while `h > 0` and on flank 1
    /// while `h < 0`.
    pub fn release_fn(&self, tau: f64) -> f64 {
        self.y_ddot(tau) + self.drag_acc
    }

    /// A flight segment starting at phase `tau0` with gap `z0` (m) and rate `zd0` (m/s).
    pub(crate) fn flight(&self, tau0: f64, z0: f64, zd0: f64) -> Flight<'_> {
        let mut f = Flight {
            drive: self,
            z0,
            zd0,
            trig: Vec::with_capacity(self.harmonics.len()),
        };
        f.restart(tau0, z0, zd0);
        f
    }
}

/// Refuses a scenario whose drive has amplitudes beyond the range of f64 (see
/// [`Drive::scales_finite`]): no rigorous event search exists for it. The error names the field
/// to change: `pair.drag_force` when `F/m` overflows, `excitation.period` when a harmonic's
/// angular frequency `n_k 2π / T` does, else the first harmonic's `amplitude` whose displacement
/// `R_d H/ω` (m), velocity `R_d H` (m/s) or acceleration amplitude `R_d H ω` (m/s²) does.
pub(crate) fn check_scales(s: &Scenario, drive: &Drive) -> Result<(), ParamError> {
    if drive.scales_finite() {
        return check_resolution(drive);
    }
    let words = |what: &str| Allowed::words(format!("such that {what} is a finite number"));
    if !drive.drag_acc.is_finite() {
        return Err(ParamError::OutOfRange {
            field: "pair.drag_force".into(),
            value: s.pair.drag_force,
            allowed: words("the drag deceleration F/m (m/s²)"),
        });
    }
    let ex = &s.excitation;
    if let Some(k) = (0..ex.harmonics.len()).find(|&k| !ex.omega(k).is_finite()) {
        return Err(ParamError::OutOfRange {
            field: "excitation.period".into(),
            value: ex.period,
            allowed: words(&format!(
                "the angular frequency of harmonic {k}, n·2π/T (rad/s),"
            )),
        });
    }
    let k = drive
        .harmonics
        .iter()
        .position(|h| !(h.disp.abs() + h.vel.abs() + h.acc.abs()).is_finite())
        .map_or(0, |i| {
            // Back from the drive's (nonzero) harmonics to the document's index.
            ex.harmonics
                .iter()
                .enumerate()
                .filter(|(_, h)| h.amplitude > 0.0)
                .nth(i)
                .map_or(0, |(k, _)| k)
        });
    Err(ParamError::OutOfRange {
        field: format!("excitation.harmonics[{k}].amplitude"),
        value: ex.harmonics.get(k).map_or(f64::NAN, |h| h.amplitude),
        allowed: words(
            "the tooth's acceleration amplitude R_d·H·ω (m/s²), summed over the harmonics,",
        ),
    })
}

/// Refuses a period so long that the solver's time resolution, `1e-15 T`
/// ([`super::events::TIME_TOL`]), exceeds `1e-6` of the time `√(2j/M)` in which the largest
/// relative acceleration `M = |F/m| + R_d Σ H_k ω_k` moves the gap across the backlash: event
/// times would then not resolve the motion (at T = 1e300 s a rebound lasting 0.01 s is placed
/// 1e285 s later). The limit, `T ≤ 1e9 √(2j/M)`, is about 8e6 s for Table 1's pair; no limit
/// without acceleration.
fn check_resolution(drive: &Drive) -> Result<(), ParamError> {
    let m = drive.drag_acc.abs() + drive.acc_bound;
    let traverse = (2.0 * drive.backlash / m).sqrt();
    let limit = 1e-6 * traverse / super::events::TIME_TOL;
    if drive.period <= limit || !limit.is_finite() {
        return Ok(());
    }
    Err(ParamError::OutOfRange {
        field: "excitation.period".into(),
        value: drive.period,
        allowed: Allowed::words(format!(
            "at most {limit:.3e} s for this backlash and these accelerations (the solver \
             resolves time to 1e-15 of the period, which must stay below 1e-6 of the \
             {traverse:.3e} s the gap takes to cross the backlash)"
        ))
        .with_upper(limit, true, "s"),
    })
}

/// `δ − sin δ` without cancellation: a series below |δ| = 1, the direct form above.
#[inline]
pub(crate) fn delta_minus_sin(d: f64) -> f64 {
    if d.abs() < 1.0 {
        let d2 = d * d;
        // δ³ Σ_{n≥0} (−δ²)ⁿ / (2n+3)!, to n = 8 (the first omitted term is below 1e-19 δ³).
        const C: [f64; 9] = [
            1.0 / 6.0,
            -1.0 / 120.0,
            1.0 / 5040.0,
            -1.0 / 362_880.0,
            1.0 / 39_916_800.0,
            -1.0 / 6_227_020_800.0,
            1.0 / 1_307_674_368_000.0,
            -1.0 / 355_687_428_096_000.0,
            1.0 / 121_645_100_408_832_000.0,
        ];
        let mut p = C[8];
        for c in C[..8].iter().rev() {
            p = p * d2 + c;
        }
        d * d2 * p
    } else {
        d - d.sin()
    }
}

/// A free-flight segment in closed form, local time `s` ≥ 0 from its start.
#[derive(Debug, Clone)]
pub(crate) struct Flight<'a> {
    pub drive: &'a Drive,
    /// Gap at the start, m.
    pub z0: f64,
    /// Gap rate at the start, m/s.
    pub zd0: f64,
    /// (sin θ₀, cos θ₀) per harmonic.
    pub trig: Vec<(f64, f64)>,
}

impl Flight<'_> {
    /// Re-bases the segment at phase `tau0` with a new start state, reusing its storage.
    #[inline]
    pub fn restart(&mut self, tau0: f64, z0: f64, zd0: f64) {
        self.z0 = z0;
        self.zd0 = zd0;
        self.trig.clear();
        self.trig.extend(
            self.drive
                .harmonics
                .iter()
                .map(|h| (h.omega * tau0 + h.phase).sin_cos()),
        );
    }

    /// Gap z(s) and its rate ż(s) at local time `s` (s).
    #[inline]
    pub fn eval(&self, s: f64) -> (f64, f64) {
        let mut d = 0.0; // y(τ₀+s) − y(τ₀) − ẏ(τ₀)s
        let mut dv = 0.0; // ẏ(τ₀+s) − ẏ(τ₀)
        for (h, &(s0, c0)) in self.drive.harmonics.iter().zip(&self.trig) {
            let delta = h.omega * s;
            let (sh, ch) = (0.5 * delta).sin_cos();
            let one_minus_cos = 2.0 * sh * sh;
            let sin_d = 2.0 * sh * ch;
            // δ − sin δ: the series below |δ| = 1, else δ − 2 sin(δ/2) cos(δ/2) (no second sin).
            let dms = if delta.abs() < 1.0 {
                delta_minus_sin(delta)
            } else {
                delta - sin_d
            };
            d += h.disp * (c0 * one_minus_cos - s0 * dms);
            dv += h.vel * (c0 * sin_d - s0 * one_minus_cos);
        }
        let a = self.drive.drag_acc;
        (
            self.z0 + self.zd0 * s - 0.5 * a * s * s - d,
            self.zd0 - a * s - dv,
        )
    }

    /// Gap rate ż(s) (m/s) and relative acceleration z̈(s) = −F/m − ÿ(τ₀+s) (m/s²) from one
    /// half-angle evaluation per harmonic. The rate is bit for bit [`Flight::eval`]'s: its terms
    /// are the same, and `(0.5 ω)·s` is the same double as `0.5·(ω s)` (halving is exact), so
    /// an impact's state costs one `sin_cos` per harmonic, not two.
    #[inline]
    pub fn rate_accel(&self, s: f64) -> (f64, f64) {
        let mut dv = 0.0;
        let mut acc = 0.0;
        for (h, &(s0, c0)) in self.drive.harmonics.iter().zip(&self.trig) {
            let (sh, ch) = (0.5 * h.omega * s).sin_cos();
            let one_minus_cos = 2.0 * sh * sh;
            let sin_d = 2.0 * sh * ch;
            dv += h.vel * (c0 * sin_d - s0 * one_minus_cos);
            acc += h.acc * (c0 * (1.0 - one_minus_cos) - s0 * sin_d);
        }
        (
            self.zd0 - self.drive.drag_acc * s - dv,
            -self.drive.drag_acc - acc,
        )
    }

    /// A rigorous upper bound on how far the gap can move over `[0, len]` towards flank 0
    /// (`toward = −1`) or flank 1 (`toward = +1`), m: `max(0, ∓ż₀)·len + M len²/2` with
    /// `M = |F/m| + R_d Σ H_k ω_k ≥ |z̈|`. A flank farther away than this cannot be reached.
    #[inline]
    pub fn reach(&self, toward: f64, len: f64) -> f64 {
        let m = self.drive.drag_acc.abs() + self.drive.acc_bound;
        let reach = (toward * self.zd0).max(0.0) * len + 0.5 * m * len * len;
        // An infinite bound times a zero length is NaN: then nothing is excluded.
        if reach.is_nan() {
            f64::INFINITY
        } else {
            reach
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delta_minus_sin_matches_direct_form_away_from_zero_and_series_near_it() {
        for &d in &[1.0, 0.999_999, 0.5, -0.7, 2.0] {
            let direct: f64 = d - f64::sin(d);
            assert!((delta_minus_sin(d) - direct).abs() <= 1e-14 * direct.abs());
        }
        // For tiny δ the leading term δ³/6 dominates; the direct form would return 0.
        let d = 1e-6;
        assert!((delta_minus_sin(d) / (d * d * d / 6.0) - 1.0).abs() < 1e-12);
    }
}
