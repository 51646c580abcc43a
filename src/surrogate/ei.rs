//! Expected improvement of a normal prediction, and its logarithm, accurate far from the
//! incumbent.
//!
//! For a prediction `Y ~ N(μ, s²)` and an incumbent `y*`, the expected improvement is
//! `EI = E[max(y* − Y, 0)] = s h(z)`, `z = (y* − μ)/s`, `h(z) = φ(z) + z Φ(z)`. For `z ≪ 0` the two
//! terms of `h` cancel (at z = −6, h ≈ 1.6e-10 against φ ≈ 6e-9), and h underflows below
//! z ≈ −38. [`log_h`] evaluates `ln h(z)` without either problem (Ament et al. 2023, "LogEI"):
//! - `z > −1`: `ln(φ(z) + z Φ(z))` directly, `Φ(z) = ½ erfc(−z/√2)`;
//! - `−20 < z ≤ −1`: `ln h = ln φ(z) + ln(1 − √(π/2) |z| erfcx(|z|/√2))`, using
//!   `Φ(z)/φ(z) = √(π/2) erfcx(|z|/√2)`, `erfcx(x) = e^{x²} erfc(x)`; the `ln(1 − a)` is `ln_1p(−a)`;
//!   the cancellation in `1 − a ≈ 1/z²` costs at most `z²` ulps (about 1e-13 relative at z = −20);
//! - `z ≤ −20`: the asymptotic series `h(z) = φ(z)/z² Σ_{j≥0} (−1)^j (2j+1)!!/z^{2j}` (12 terms;
//!   truncation below 1e-16 relative at |z| = 20).
//!
//! `erfc` is the `libm` crate's (a port of musl's, errors below 1 ulp); `erfcx(x)` is
//! `e^{x²} erfc(x)` for `x < 5` and the continued fraction
//! `erfcx(x) = 1/(√π (x + (1/2)/(x + 1/(x + (3/2)/(x + …)))))` (60 terms) above.
//!
//! ## References
//! - S. Ament, S. Daulton, D. Eriksson, M. Balandat, E. Bakshy, *Unexpected Improvements to
//!   Expected Improvement for Bayesian Optimization*, NeurIPS 2023, arXiv:2310.20708 (log h).
//! - M. Abramowitz, I. A. Stegun, *Handbook of Mathematical Functions*, 7.1.14 (the continued
//!   fraction), 26.2.12 (the asymptotic expansion of Mills' ratio).

use std::f64::consts::PI;

/// `ln √(2π)`.
const LN_SQRT_2PI: f64 = 0.918_938_533_204_672_8;

/// The standard normal density φ(z).
pub fn normal_pdf(z: f64) -> f64 {
    (-0.5 * z * z).exp() / (2.0 * PI).sqrt()
}

/// The standard normal distribution function Φ(z) = ½ erfc(−z/√2), to about 1 ulp relative.
pub fn normal_cdf(z: f64) -> f64 {
    0.5 * libm::erfc(-z / std::f64::consts::SQRT_2)
}

/// The scaled complementary error function `erfcx(x) = e^{x²} erfc(x)` for `x ≥ 0` (finite for
/// every finite `x ≥ 0`; `erfcx(x) ≈ 1/(x √π)` for large x).
pub fn erfcx(x: f64) -> f64 {
    if x < 5.0 {
        (x * x).exp() * libm::erfc(x)
    } else {
        let mut t = x;
        for k in (1..=60).rev() {
            t = x + 0.5 * k as f64 / t;
        }
        1.0 / (PI.sqrt() * t)
    }
}

/// `ln h(z)`, `h(z) = φ(z) + z Φ(z)` (so `EI = s h(z)`), accurate for every finite z (see the
/// module docs); `−∞` only for `z = −∞`.
pub fn log_h(z: f64) -> f64 {
    if z > -1.0 {
        (normal_pdf(z) + z * normal_cdf(z)).ln()
    } else if z > -20.0 {
        let a = (PI / 2.0).sqrt() * (-z) * erfcx(-z / std::f64::consts::SQRT_2);
        -0.5 * z * z - LN_SQRT_2PI + (-a).ln_1p()
    } else {
        let inv2 = 1.0 / (z * z);
        // Σ (−1)^j (2j+1)!! z^{−2j}, j = 0 … 11.
        let (mut term, mut sum) = (1.0, 1.0);
        for j in 1..12 {
            term *= -((2 * j + 1) as f64) * inv2;
            sum += term;
        }
        -0.5 * z * z - LN_SQRT_2PI + inv2.ln() + sum.ln()
    }
}

/// Expected improvement below `y_best` of a normal prediction (mean `mean`, standard deviation
/// `std_dev`), all in output units: `s h(z)`, or `max(y_best − μ, 0)` when `s` is 0. Always
/// `≥ 0`; it underflows to 0 only where `ln EI` is below about −745.
pub fn expected_improvement(mean: f64, std_dev: f64, y_best: f64) -> f64 {
    let imp = y_best - mean;
    if std_dev <= 0.0 || !std_dev.is_finite() {
        return imp.max(0.0);
    }
    (std_dev * log_h(imp / std_dev).exp()).max(0.0)
}

/// `ln EI` (see [`expected_improvement`]), finite wherever `s > 0`: `ln s + ln h(z)`. `−∞` when
/// `s = 0` and `μ ≥ y_best`.
pub fn log_expected_improvement(mean: f64, std_dev: f64, y_best: f64) -> f64 {
    let imp = y_best - mean;
    if std_dev <= 0.0 || !std_dev.is_finite() {
        return if imp > 0.0 {
            imp.ln()
        } else {
            f64::NEG_INFINITY
        };
    }
    std_dev.ln() + log_h(imp / std_dev)
}

#[cfg(test)]
// Reference values are written with the digits mpmath printed.
#[allow(clippy::excessive_precision)]
mod tests {
    use super::*;

    /// `ln h(z)` to 20 digits from mpmath at 60 digits, computed independently of this code:
    /// `python3 -m venv v && v/bin/pip install mpmath` then
    /// `from mpmath import mp, npdf, ncdf, log; mp.dps = 60; log(npdf(z) + z*ncdf(z))`.
    const LOG_H: [(f64, f64); 22] = [
        (3.0, 1.098_739_665_327_707_8),
        (1.0, 0.080_026_218_849_306_94),
        (0.0, -0.918_938_533_204_672_7),
        (-0.5, -1.620_516_264_387_319_9),
        (-1.0, -2.485_121_025_712_641_3),
        (-2.0, -4.768_783_523_917_114),
        (-3.0, -7.869_686_059_603_028_5),
        (-4.0, -11.849_061_577_550_663),
        (-5.0, -16.744_301_162_660_99),
        (-5.5, -19.543_071_452_824_105),
        (-5.99, -22.515_828_734_689_728),
        (-6.0, -22.578_879_392_169_797),
        (-6.01, -22.642_025_554_240_338),
        (-6.5, -25.853_424_209_777_893),
        (-8.0, -37.122_364_261_692_633),
        (-10.0, -55.553_122_036_122_356),
        (-15.0, -118.848_170_684_113_58),
        (-20.0, -206.917_838_509_425_1),
        (-25.0, -319.861_463_581_495_95),
        (-30.0, -457.724_653_760_598),
        (-35.0, -620.532_076_675_948),
        (-40.0, -808.298_568_356_619_9),
    ];

    #[test]
    fn log_h_matches_high_precision_references_from_0_to_minus_40() {
        for (z, reference) in LOG_H {
            let got = log_h(z);
            // An error δ in ln h is a relative error δ in EI: ask for 1e-12.
            assert!(
                (got - reference).abs() <= 1e-12 * (1.0 + reference.abs()),
                "z = {z}: {got} vs {reference}"
            );
        }
    }

    #[test]
    fn log_h_is_smooth_across_the_branch_points() {
        // d ln h / dz = Φ(z)/h(z) > 0; on either side of z = −1 and z = −20 the values of
        // the two branches agree to 1e-12 relative in h.
        for z0 in [-1.0f64, -20.0] {
            let (below, above) = (log_h(z0 - 1e-9), log_h(z0 + 1e-9));
            assert!(above > below, "z = {z0}");
            assert!(above - below < 1e-6, "z = {z0}: jump {}", above - below);
        }
    }

    #[test]
    fn erfcx_matches_references() {
        // mpmath: exp(x*x)*erfc(x) at 60 digits.
        for (x, r) in [
            (0.0, 1.0),
            (0.5, 0.615_690_344_192_925_9),
            (2.0, 0.255_395_676_310_505_74),
            (4.9, 0.112_879_090_559_758_75),
            (5.0, 0.110_704_637_733_068_63),
            (5.1, 0.108_611_026_313_932_8),
            (10.0, 0.056_140_992_743_822_586),
            (28.3, 0.019_923_604_754_449_392),
        ] {
            assert!(
                (erfcx(x) - r).abs() <= 1e-14 * r,
                "x = {x}: {} vs {r}",
                erfcx(x)
            );
        }
    }

    #[test]
    fn normal_cdf_matches_references() {
        // mpmath ncdf at 60 digits.
        for (z, r) in [
            (0.0, 0.5),
            (-1.0, 0.158_655_253_931_457_05),
            (2.0, 0.977_249_868_051_820_8),
            (-8.0, 6.220_960_574_271_784e-16),
        ] {
            assert!((normal_cdf(z) - r).abs() <= 1e-14 * r, "z = {z}");
        }
    }

    #[test]
    fn expected_improvement_limits() {
        // Zero spread: the plain improvement.
        assert_eq!(expected_improvement(1.0, 0.0, 3.0), 2.0);
        assert_eq!(expected_improvement(3.0, 0.0, 1.0), 0.0);
        assert_eq!(log_expected_improvement(3.0, 0.0, 1.0), f64::NEG_INFINITY);
        // At the incumbent: s φ(0) = s / √(2π).
        let v = expected_improvement(1.0, 2.0, 1.0);
        assert!((v - 2.0 / (2.0 * PI).sqrt()).abs() < 1e-15);
        // Far above the incumbent, z = −100: EI underflows to 0 but ln EI is finite,
        // ln h(−100) = −5000 − ln √(2π) − 2 ln 100 + ln(1 − 3e-4 + …).
        let far = log_expected_improvement(100.0, 1.0, 0.0);
        let r = -5000.0 - LN_SQRT_2PI - 2.0 * 100f64.ln() + (1.0 - 3e-4 + 15e-8 - 105e-12f64).ln();
        assert!((far - r).abs() < 1e-9 * r.abs(), "{far} vs {r}");
        assert_eq!(expected_improvement(100.0, 1.0, 0.0), 0.0);
        // Far below: EI → the improvement (z = 40: h(z) = z + φ(z)/z² … ≈ z).
        assert!((expected_improvement(-40.0, 1.0, 0.0) - 40.0).abs() < 1e-12);
    }
}
