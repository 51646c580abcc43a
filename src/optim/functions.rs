//! Classical test functions with known optima, for tests, benchmarks and demonstrations.
//!
//! | function | domain | global minimum | minimisers |
//! |---|---|---|---|
//! | [`sphere`] | `[−5.12, 5.12]^d` | 0 | origin |
//! | [`rosenbrock`] | `[−5, 10]^d` | 0 | `(1, …, 1)` |
//! | [`rastrigin`] | `[−5.12, 5.12]^d` | 0 | origin |
//! | [`branin`] | `[−5, 10] × [0, 15]` | 0.397887 | `(−π, 12.275)`, `(π, 2.275)`, `(9.42478, 2.475)` |
//! | [`hartmann6`] | `[0, 1]^6` | −3.32237 | `(0.20169, 0.150011, 0.476874, 0.275332, 0.311652, 0.6573)` |
//!
//! ## References
//! - S. Surjanovic, D. Bingham, *Virtual Library of Simulation Experiments: Test Functions and
//!   Datasets*, Simon Fraser University (2013) (definitions, domains and optima above).
//! - L. C. W. Dixon, G. P. Szegö, *The global optimization problem: an introduction*, in Towards
//!   Global Optimisation 2, North-Holland (1978) (Branin, Hartmann).

use super::problem::{Bounds, Problem};
use std::f64::consts::PI;

/// Global minimum of [`branin`].
pub const BRANIN_MIN: f64 = 0.397_887_357_729_738;
/// Global minimum of [`hartmann6`].
pub const HARTMANN6_MIN: f64 = -3.322_368_011_415_51;
/// The minimiser of [`hartmann6`].
pub const HARTMANN6_ARGMIN: [f64; 6] = [0.20169, 0.150011, 0.476874, 0.275332, 0.311652, 0.6573];

/// `Σ x_k²`.
pub fn sphere(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum()
}

/// `Σ_{k<d} 100 (x_{k+1} − x_k²)² + (1 − x_k)²` (d ≥ 2).
pub fn rosenbrock(x: &[f64]) -> f64 {
    x.windows(2)
        .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
        .sum()
}

/// `10 d + Σ (x_k² − 10 cos 2π x_k)`.
pub fn rastrigin(x: &[f64]) -> f64 {
    10.0 * x.len() as f64
        + x.iter()
            .map(|v| v * v - 10.0 * (2.0 * PI * v).cos())
            .sum::<f64>()
}

/// Branin–Hoo, `(x₂ − 5.1 x₁²/(4π²) + 5 x₁/π − 6)² + 10 (1 − 1/(8π)) cos x₁ + 10` (2 inputs).
pub fn branin(x: &[f64]) -> f64 {
    let (x1, x2) = (x[0], x[1]);
    let b = 5.1 / (4.0 * PI * PI);
    let c = 5.0 / PI;
    let t = 1.0 / (8.0 * PI);
    (x2 - b * x1 * x1 + c * x1 - 6.0).powi(2) + 10.0 * (1.0 - t) * x1.cos() + 10.0
}

/// Hartmann 6-D, `−Σ_i α_i exp(−Σ_j A_ij (x_j − P_ij)²)` (6 inputs in `[0, 1]`).
pub fn hartmann6(x: &[f64]) -> f64 {
    const ALPHA: [f64; 4] = [1.0, 1.2, 3.0, 3.2];
    const A: [[f64; 6]; 4] = [
        [10.0, 3.0, 17.0, 3.5, 1.7, 8.0],
        [0.05, 10.0, 17.0, 0.1, 8.0, 14.0],
        [3.0, 3.5, 1.7, 10.0, 17.0, 8.0],
        [17.0, 8.0, 0.05, 10.0, 0.1, 14.0],
    ];
    const P: [[f64; 6]; 4] = [
        [1312.0, 1696.0, 5569.0, 124.0, 8283.0, 5886.0],
        [2329.0, 4135.0, 8307.0, 3736.0, 1004.0, 9991.0],
        [2348.0, 1451.0, 3522.0, 2883.0, 3047.0, 6650.0],
        [4047.0, 8828.0, 8732.0, 5743.0, 1091.0, 381.0],
    ];
    -(0..4)
        .map(|i| {
            let s: f64 = (0..6)
                .map(|j| A[i][j] * (x[j] - 1e-4 * P[i][j]).powi(2))
                .sum();
            ALPHA[i] * (-s).exp()
        })
        .sum::<f64>()
}

/// One of the test functions with its usual domain, as a [`Problem`].
#[derive(Debug, Clone)]
pub struct TestProblem {
    f: fn(&[f64]) -> f64,
    bounds: Bounds,
    /// Known global minimum value.
    pub optimum: f64,
}

impl TestProblem {
    fn with(f: fn(&[f64]) -> f64, lo: f64, hi: f64, dim: usize, optimum: f64) -> Self {
        Self {
            f,
            bounds: Bounds::new(vec![lo; dim], vec![hi; dim]).expect("valid bounds"),
            optimum,
        }
    }
    /// [`sphere`] on `[−5.12, 5.12]^dim`.
    pub fn sphere(dim: usize) -> Self {
        Self::with(sphere, -5.12, 5.12, dim, 0.0)
    }
    /// [`rosenbrock`] on `[−5, 10]^dim` (dim ≥ 2).
    pub fn rosenbrock(dim: usize) -> Self {
        Self::with(rosenbrock, -5.0, 10.0, dim, 0.0)
    }
    /// [`rastrigin`] on `[−5.12, 5.12]^dim`.
    pub fn rastrigin(dim: usize) -> Self {
        Self::with(rastrigin, -5.12, 5.12, dim, 0.0)
    }
    /// [`branin`] on `[−5, 10] × [0, 15]`.
    pub fn branin() -> Self {
        Self {
            f: branin,
            bounds: Bounds::new(vec![-5.0, 0.0], vec![10.0, 15.0]).expect("valid bounds"),
            optimum: BRANIN_MIN,
        }
    }
    /// [`hartmann6`] on `[0, 1]^6`.
    pub fn hartmann6() -> Self {
        Self::with(hartmann6, 0.0, 1.0, 6, HARTMANN6_MIN)
    }
}

impl Problem for TestProblem {
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn objective(&self, x: &[f64]) -> crate::Result<f64> {
        Ok((self.f)(x))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_optima() {
        for m in [[-PI, 12.275], [PI, 2.275], [9.42478, 2.475]] {
            assert!((branin(&m) - BRANIN_MIN).abs() < 1e-5, "{m:?}");
        }
        assert!((hartmann6(&HARTMANN6_ARGMIN) - HARTMANN6_MIN).abs() < 1e-5);
        assert_eq!(rosenbrock(&[1.0; 5]), 0.0);
        assert_eq!(rastrigin(&[0.0; 3]), 0.0);
        assert_eq!(sphere(&[0.0; 3]), 0.0);
    }
}
