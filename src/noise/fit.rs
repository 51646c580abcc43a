//! Fitting the noise constants k and L_basic of paper (11) to target per-speed totals (docs/model.md
//! section 4, "Fitting k and L_basic"): least squares in dB over the working speeds, at the fixed
//! largest impact intensities of the gearbox's idlers (the impacts do not depend on k or L_basic).
//!
//! With `B = 10^(0.1 L_basic)`, paper (11) and (13) give the total of speed e as
//! `l_psum,e = 10 lg Σ_i (k I_i,e + B) = L_basic + 10 lg(n_e + ρ S_e)`, where `n_e` is the number
//! of rattling idlers, `S_e = Σ_i I_i,e` and `ρ = k / B ≥ 0`. For a fixed ρ the best L_basic is in
//! closed form, the mean of `T_e − 10 lg(n_e + ρ S_e)` over the speeds (variable projection), so
//! the 2-parameter problem is a 1-D minimisation over ρ of the spread of those differences. It is
//! solved globally on a fine grid in ln ρ (spacing 0.02, far finer than the width of about 4 in
//! ln ρ over which any speed passes from floor-dominated to impact-dominated, so no minimum is
//! missed between grid points), then refined by golden-section search between the grid
//! neighbours of the best point, and compared with ρ = 0 (k = 0: the totals are the floor).
//! The grid runs from where the floor dominates every speed (ρ S_e / n_e ≤ 1e-9, within 5e-9 dB of
//! ρ = 0) to where the best L_basic reaches its lower limit of −200 dB (beyond, the floor is
//! below anything audible and the fit is k alone).

use super::gearbox::GearboxNoise;
use crate::error::{finite, in_range, Allowed, ParamError};
use crate::model::gearbox::{MAX_L_BASIC, MIN_L_BASIC};
use serde::Serialize;

/// Grid spacing in ln ρ of the global search.
const GRID_STEP: f64 = 0.02;
/// Floor share at the low end of the grid: `ρ S_e / n_e` at most this in every speed.
const LOW_SHARE: f64 = 1e-9;

/// The fitted noise constants and how well they reproduce the targets.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NoiseFit {
    /// Fitted correction factor k of paper (11), 1/(N·s), ≥ 0.
    pub k: f64,
    /// Fitted basic level L_basic, dB.
    pub l_basic: f64,
    /// The target totals, dB, per working speed.
    pub targets_db: Vec<f64>,
    /// The totals with the fitted constants, dB, per working speed.
    pub totals_db: Vec<f64>,
    /// Total minus target, dB, per working speed.
    pub residuals_db: Vec<f64>,
    /// Root mean square of the residuals, dB.
    pub rms_db: f64,
}

/// One working speed's sources: how many idlers rattle and the sum of their largest intensities.
#[derive(Debug, Clone, Copy)]
struct Speed {
    /// Number of rattling idlers n_e.
    count: f64,
    /// Σ_i |I_i,e|, N·s.
    sum: f64,
}

/// The profile of the least-squares problem at ρ = k / 10^(0.1 L_basic).
struct Profile<'a> {
    speeds: &'a [Speed],
    targets: &'a [f64],
}

impl Profile<'_> {
    /// `10 lg(n_e + ρ S_e)`, dB: the total of speed e above L_basic.
    fn rise(&self, e: usize, rho: f64) -> f64 {
        let s = self.speeds[e];
        10.0 * (s.count + rho * s.sum).log10()
    }

    /// The best L_basic at ρ (dB): the mean of `T_e − rise_e(ρ)`.
    fn l_basic(&self, rho: f64) -> f64 {
        let n = self.targets.len() as f64;
        (0..self.targets.len())
            .map(|e| self.targets[e] - self.rise(e, rho))
            .sum::<f64>()
            / n
    }

    /// The sum of squared residuals at ρ with the best L_basic, dB².
    fn cost(&self, rho: f64) -> f64 {
        let l = self.l_basic(rho);
        (0..self.targets.len())
            .map(|e| (l + self.rise(e, rho) - self.targets[e]).powi(2))
            .sum()
    }
}

/// Fits k and L_basic to `targets` (dB, one per working speed of `result`, each finite and from
/// −200 to 200 dB), least squares in dB, at the intensities of `result`. Errors name `field`
/// (e.g. `--fit-noise`): a wrong number of targets, or a target that is not finite or out of range.
pub fn fit_noise(
    result: &GearboxNoise,
    targets: &[f64],
    field: &str,
) -> Result<NoiseFit, ParamError> {
    let n = result.speeds.len();
    if targets.len() != n {
        return Err(ParamError::OutOfRange {
            field: field.into(),
            value: targets.len() as f64,
            allowed: Allowed::words(format!("one target total per working speed ({n})"))
                .with_lower(n as f64, true, "")
                .with_upper(n as f64, true, "")
                .whole_number(),
        });
    }
    for (e, &t) in targets.iter().enumerate() {
        let f = format!("{field}[{e}]");
        in_range(&f, finite(&f, t)?, MIN_L_BASIC, MAX_L_BASIC, "dB")?;
    }
    let intensities: Vec<Vec<f64>> = (result.speeds.iter())
        .map(|s| s.idlers.iter().map(|i| i.max_abs_intensity).collect())
        .collect();
    Ok(fit_intensities(&intensities, targets))
}

/// Fits k and L_basic to `targets` (dB, one per speed) given each speed's largest intensities
/// `intensities[e]` (N·s, one per rattling idler, at least one idler per speed); targets are
/// assumed finite and within ±200 dB (as [`fit_noise`] checks).
pub fn fit_intensities(intensities: &[Vec<f64>], targets: &[f64]) -> NoiseFit {
    let speeds: Vec<Speed> = (intensities.iter())
        .map(|i| Speed {
            count: i.len().max(1) as f64,
            sum: i.iter().map(|x| x.abs()).sum(),
        })
        .collect();
    let p = Profile {
        speeds: &speeds,
        targets,
    };
    let rho = best_rho(&p);
    let l_basic = p.l_basic(rho).clamp(MIN_L_BASIC, MAX_L_BASIC);
    let k = rho * 10f64.powf(0.1 * l_basic);
    let totals_db: Vec<f64> = (intensities.iter())
        .map(|i| {
            super::energetic_sum(
                i.iter()
                    .map(|&x| super::sound_pressure_level(k, x, l_basic)),
            )
        })
        .collect();
    let residuals_db: Vec<f64> = totals_db.iter().zip(targets).map(|(l, t)| l - t).collect();
    let rms_db = (residuals_db.iter().map(|r| r * r).sum::<f64>() / targets.len() as f64).sqrt();
    NoiseFit {
        k,
        l_basic,
        targets_db: targets.to_vec(),
        totals_db,
        residuals_db,
        rms_db,
    }
}

/// The ρ ≥ 0 of least cost: grid in ln ρ, golden-section refinement, and ρ = 0.
fn best_rho(p: &Profile) -> f64 {
    let top = p.speeds.iter().map(|s| s.sum / s.count).fold(0.0, f64::max);
    if top <= 0.0 || !top.is_finite() || p.l_basic(0.0) <= MIN_L_BASIC {
        return 0.0; // no impacts (ρ plays no part), or the floor alone is at the lower limit
    }
    let lo = (LOW_SHARE / top).ln();
    let hi = highest_ln_rho(p, lo);
    if hi <= lo {
        return 0.0;
    }
    let steps = ((hi - lo) / GRID_STEP).ceil() as usize;
    let at = |j: usize| lo + (hi - lo) * j as f64 / steps as f64;
    let best = (0..=steps)
        .map(|j| (j, p.cost(at(j).exp())))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map_or(0, |b| b.0);
    let (a, b) = (at(best.saturating_sub(1)), at((best + 1).min(steps)));
    let s = golden(|s| p.cost(s.exp()), a, b);
    let rho = s.exp();
    if p.cost(0.0) <= p.cost(rho) {
        0.0
    } else {
        rho
    }
}

/// The ln ρ at which the best L_basic falls to its lower limit (−200 dB), by bisection on the
/// decreasing `L_basic(ρ)`; `start` is a ln ρ where it is above the limit.
fn highest_ln_rho(p: &Profile, start: f64) -> f64 {
    let above = |s: f64| p.l_basic(s.exp()) > MIN_L_BASIC;
    if !above(start) {
        return start;
    }
    let (mut a, mut b) = (start, start + 1.0);
    while above(b) {
        a = b;
        b += 2.0 * (b - start);
        if b > 700.0 {
            return 700.0; // e^700 is near the top of f64; L_basic(ρ) is still above its limit
        }
    }
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if above(m) {
            a = m;
        } else {
            b = m;
        }
    }
    a
}

/// The minimiser of `f` on [a, b] by golden-section search (f unimodal on the bracket).
fn golden(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let mut c = b - g * (b - a);
    let mut d = a + g * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..200 {
        if b - a <= 1e-15 * (1.0 + a.abs().max(b.abs())) {
            break;
        }
        if fc <= fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = f(d);
        }
    }
    if fc <= fd {
        c
    } else {
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::noise::{energetic_sum, sound_pressure_level};

    /// Four rattling idlers per speed, five speeds, distinct intensity sums (N·s).
    fn intensities() -> Vec<Vec<f64>> {
        vec![
            vec![0.012, 0.015, 0.018, 0.020],
            vec![0.010, 0.022, 0.025, 0.026],
            vec![0.030, 0.028, 0.031, 0.033],
            vec![0.004, 0.006, 0.009, 0.034],
            vec![0.016, 0.019, 0.041, 0.038],
        ]
    }

    fn totals(i: &[Vec<f64>], k: f64, l: f64) -> Vec<f64> {
        i.iter()
            .map(|s| energetic_sum(s.iter().map(|&x| sound_pressure_level(k, x, l))))
            .collect()
    }

    fn sse(i: &[Vec<f64>], t: &[f64], k: f64, l: f64) -> f64 {
        totals(i, k, l)
            .iter()
            .zip(t)
            .map(|(a, b)| (a - b).powi(2))
            .sum()
    }

    #[test]
    fn targets_made_by_known_constants_are_recovered() {
        let i = intensities();
        for (k, l) in [(4.3e8, 54.0), (1.5e8, 70.0), (2e9, 40.0), (3e7, 65.0)] {
            let t = totals(&i, k, l);
            let fit = fit_intensities(&i, &t);
            assert!((fit.l_basic - l).abs() < 1e-7, "{k} {l}: {fit:?}");
            assert!((fit.k / k - 1.0).abs() < 1e-7, "{k} {l}: {fit:?}");
            assert!(fit.rms_db < 1e-9, "{fit:?}");
        }
    }

    #[test]
    fn the_fit_is_a_least_squares_minimum_with_residuals_of_zero_mean() {
        let i = intensities();
        let t = [75.49, 74.55, 77.41, 74.94, 75.91];
        let fit = fit_intensities(&i, &t);
        let best = sse(&i, &t, fit.k, fit.l_basic);
        assert!((fit.rms_db.powi(2) * 5.0 - best).abs() < 1e-9);
        // With L_basic free, the residuals of a least-squares fit sum to zero.
        assert!(fit.residuals_db.iter().sum::<f64>().abs() < 1e-9, "{fit:?}");
        // No neighbouring pair of constants does better.
        for dk in [-1e-3, 0.0, 1e-3] {
            for dl in [-1e-3, 0.0, 1e-3] {
                let other = sse(&i, &t, fit.k * (1.0 + dk), fit.l_basic + dl);
                assert!(other >= best - 1e-12, "{dk} {dl}: {other} < {best}");
            }
        }
        // Nor any pair on a coarse global grid.
        for a in 0..=60 {
            for b in 0..=60 {
                let k = 10f64.powf(5.0 + 0.1 * f64::from(a));
                let l = 30.0 + f64::from(b) * 0.75;
                assert!(sse(&i, &t, k, l) >= best - 1e-12);
            }
        }
    }

    #[test]
    fn where_louder_impacts_come_with_quieter_totals_the_floor_binds_at_k_zero() {
        // Speed 4 has the smallest intensity sum and the loudest target: no k > 0 helps, the
        // best fit is the floor alone, L_basic = mean(T_e − 10 lg n_e).
        let i = intensities();
        let sums: Vec<f64> = i.iter().map(|s| s.iter().sum()).collect();
        let t: Vec<f64> = sums.iter().map(|s| 80.0 - 50.0 * s).collect();
        let fit = fit_intensities(&i, &t);
        assert_eq!(fit.k, 0.0);
        let floor = 10.0 * 4f64.log10();
        let mean = t.iter().map(|t| t - floor).sum::<f64>() / 5.0;
        assert!((fit.l_basic - mean).abs() < 1e-12);
        for (total, _) in fit.totals_db.iter().zip(&t) {
            assert!((total - fit.l_basic - floor).abs() < 1e-12);
        }
        // Targets that are a floor exactly are met exactly, with k = 0.
        let fit = fit_intensities(&i, &[60.0 + floor; 5]);
        assert_eq!(fit.k, 0.0);
        assert!((fit.l_basic - 60.0).abs() < 1e-12 && fit.rms_db < 1e-12);
    }

    #[test]
    fn without_impacts_only_the_floor_is_fitted() {
        let i = vec![vec![0.0; 2]; 3];
        let fit = fit_intensities(&i, &[70.0, 71.0, 72.0]);
        assert_eq!(fit.k, 0.0);
        assert!((fit.l_basic - (71.0 - 10.0 * 2f64.log10())).abs() < 1e-12);
        assert!((fit.rms_db - (2.0f64 / 3.0).sqrt()).abs() < 1e-12);
    }
}
