//! Floquet multipliers: the eigenvalues of the monodromy matrix `DP^n` of a period-n orbit of
//! the stroboscopic map (docs/model.md section 3, "Periodic orbits and continuation").
//!
//! The eigenvalues of a real 2×2 matrix `[[a, b], [c, d]]` are `t/2 ± √Δ` with `t = a + d` and
//! `Δ = ((a − d)/2)² + bc`, a form of the discriminant `t²/4 − det` that does not cancel when the
//! roots are close. The matrix is first divided by its largest |entry| (no overflow or
//! underflow in the products), real roots are taken as `λ₁ = t/2 + sign(t)√Δ` (no cancellation)
//! and `λ₂ = det/λ₁`, with `det = ad − bc` computed by Kahan's fused form; `Δ < 0` gives the
//! complex pair `t/2 ± i√(−Δ)`. Multipliers are dimensionless.

/// The eigenvalues of the real 2×2 matrix `j` (row-major) as `[re, im]`, largest modulus first
/// (a complex pair: positive imaginary part first). Robust for repeated and complex roots and
/// for entries of any finite magnitude; the zero matrix gives two zeros; a matrix with a
/// non-finite entry gives NaN multipliers (never a panic).
pub fn multipliers(j: [f64; 4]) -> [[f64; 2]; 2] {
    let scale = j.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    if !scale.is_finite() || j.iter().any(|v| v.is_nan()) {
        return [[f64::NAN; 2]; 2];
    }
    if scale == 0.0 {
        return [[0.0; 2]; 2];
    }
    let [a, b, c, d] = j.map(|v| v / scale);
    let half_trace = 0.5 * (a + d);
    let h = 0.5 * (a - d);
    let disc = h.mul_add(h, b * c);
    if disc < 0.0 {
        let im = (-disc).sqrt() * scale;
        let re = half_trace * scale;
        return [[re, im], [re, -im]];
    }
    let root = disc.sqrt();
    let l1 = half_trace + root.copysign(half_trace);
    let l2 = if l1 == 0.0 { 0.0 } else { det(a, b, c, d) / l1 };
    [[l1 * scale, 0.0], [l2 * scale, 0.0]]
}

/// Whether both multipliers lie strictly inside the unit circle.
pub fn stable(mu: &[[f64; 2]; 2]) -> bool {
    mu.iter().all(|m| m[0].hypot(m[1]) < 1.0)
}

/// `ad − bc` with Kahan's fused multiply-add form: accurate to a few ulps even when the two
/// products nearly cancel.
fn det(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let w = b * c;
    let e = (-b).mul_add(c, w);
    let f = a.mul_add(d, -w);
    f + e
}

#[cfg(test)]
mod tests {
    use super::*;

    fn modulus(m: [f64; 2]) -> f64 {
        m[0].hypot(m[1])
    }

    #[test]
    fn diagonal_and_triangular_matrices_give_their_diagonal_largest_first() {
        assert_eq!(
            multipliers([0.5, 0.0, 0.0, -2.0]),
            [[-2.0, 0.0], [0.5, 0.0]]
        );
        // A Jordan block: the repeated root exactly.
        assert_eq!(multipliers([0.3, 7.0, 0.0, 0.3]), [[0.3, 0.0], [0.3, 0.0]]);
        assert_eq!(multipliers([0.0; 4]), [[0.0; 2]; 2]);
    }

    #[test]
    fn a_rotation_scaled_by_rho_has_the_pair_rho_e_to_the_plus_minus_i_theta() {
        let (rho, th) = (0.9_f64, 0.7_f64);
        let (s, c) = th.sin_cos();
        let mu = multipliers([rho * c, -rho * s, rho * s, rho * c]);
        assert!((mu[0][0] - rho * c).abs() < 1e-15 && (mu[0][1] - rho * s).abs() < 1e-15);
        assert_eq!(mu[1], [mu[0][0], -mu[0][1]]);
        assert!(stable(&mu));
    }

    #[test]
    fn nearly_equal_roots_and_huge_or_tiny_entries_keep_their_relative_accuracy() {
        // Roots 1 and 1 + 1e-9 of an upper-triangular matrix conjugated by a shear: the plain
        // quadratic formula loses about half the digits here.
        let (l1, l2, k) = (1.0 + 1e-9, 1.0_f64, 3.0_f64);
        // S diag(l1, l2) S⁻¹ with S = [[1, k], [0, 1]]: [[l1, k(l2 − l1)], [0, l2]].
        let mu = multipliers([l1, k * (l2 - l1), 0.0, l2]);
        assert!(
            (mu[0][0] - l1).abs() <= 4e-16 && (mu[1][0] - l2).abs() <= 4e-16,
            "{mu:?}"
        );
        // The small root of a matrix with roots 1e8 and 1e-8 from det / λ₁, not by cancellation.
        let mu = multipliers([1e8, 1.0, 0.0, 1e-8]);
        assert!((mu[1][0] / 1e-8 - 1.0).abs() < 1e-15, "{mu:?}");
        for scale in [1e-300, 1e300] {
            let mu = multipliers([2.0 * scale, 0.0, 0.0, -0.5 * scale]);
            assert!((mu[0][0] / (2.0 * scale) - 1.0).abs() < 1e-15, "{mu:?}");
            assert!((mu[1][0] / (-0.5 * scale) - 1.0).abs() < 1e-15, "{mu:?}");
        }
    }

    #[test]
    fn products_and_sums_match_determinant_and_trace() {
        for m in [
            [1.3, -0.4, 2.2, 0.1],
            [-0.2, 5.0, -0.01, 0.3],
            [0.0, 1.0, -1.0, 0.0],
            [4.0, 1.0, 1.0, 4.0],
        ] {
            let mu = multipliers(m);
            let tr = m[0] + m[3];
            let det = m[0] * m[3] - m[1] * m[2];
            // (re0 + i im0)(re1 + i im1) and the sum.
            let p_re = mu[0][0] * mu[1][0] - mu[0][1] * mu[1][1];
            let p_im = mu[0][0] * mu[1][1] + mu[0][1] * mu[1][0];
            assert!((mu[0][0] + mu[1][0] - tr).abs() < 1e-14, "{m:?} {mu:?}");
            assert!((mu[0][1] + mu[1][1]).abs() < 1e-14);
            assert!(
                (p_re - det).abs() < 1e-14 && p_im.abs() < 1e-14,
                "{m:?} {mu:?}"
            );
            assert!(modulus(mu[0]) >= modulus(mu[1]));
        }
        let nan = multipliers([f64::NAN, 0.0, 0.0, 1.0]);
        assert!(nan[0][0].is_nan());
        assert!(multipliers([f64::INFINITY, 0.0, 0.0, 1.0])[0][0].is_nan());
    }
}
