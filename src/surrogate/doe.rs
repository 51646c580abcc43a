//! Designs of experiments in the unit cube `[0, 1]^d`: Latin hypercubes, optionally improved for
//! the maximin criterion (the smallest pairwise distance as large as possible).
//!
//! A Latin hypercube of `n` points puts exactly one point in each of the `n` equal strata
//! `[k/n, (k+1)/n)` of every coordinate. [`maximin_latin_hypercube`] starts from a random one and
//! swaps coordinates between pairs of points within one column (which keeps the Latin property),
//! keeping a swap when it does not worsen the Morris–Mitchell criterion
//! `φ_p = (Σ_{i<j} d_ij^(−p))^(1/p)` with p = 50 (a smooth stand-in for `1 / min d_ij`).
//! Everything is driven by a seeded PCG generator: the same seed gives the same design on every
//! platform.
//!
//! ## References
//! - M. D. McKay, R. J. Beckman, W. J. Conover, Technometrics 21 (1979) 239–245,
//!   doi:10.2307/1268522.
//! - M. D. Morris, T. J. Mitchell, *Exploratory designs for computational experiments*, J.
//!   Statistical Planning and Inference 43 (1995) 381–402, doi:10.1016/0378-3758(94)00035-T.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;

/// Exponent p of the Morris–Mitchell criterion used by the swap search.
const PHI_P: f64 = 50.0;

/// A random Latin hypercube of `n` points in `[0, 1]^dim`, each point placed uniformly at random
/// inside its cell. Returns `n` points of `dim` coordinates (empty when `n == 0`).
pub fn latin_hypercube(n: usize, dim: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    random_lhs(n, dim, &mut rng)
}

fn random_lhs(n: usize, dim: usize, rng: &mut Pcg64Mcg) -> Vec<Vec<f64>> {
    let mut points = vec![vec![0.0; dim]; n];
    for k in 0..dim {
        // Fisher–Yates permutation of the strata.
        let mut perm: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            let j = rng.random_range(0..=i);
            perm.swap(i, j);
        }
        for (i, p) in points.iter_mut().enumerate() {
            let u: f64 = rng.random_range(0.0..1.0);
            p[k] = (perm[i] as f64 + u) / n as f64;
        }
    }
    points
}

/// A maximin-improved Latin hypercube: `restarts` random hypercubes (at least one), each improved
/// by `swaps` random within-column swaps (a swap is kept when the Morris–Mitchell criterion does
/// not get worse); the design with the largest smallest pairwise distance is returned.
/// `restarts = 1, swaps = 0` is [`latin_hypercube`]'s distribution.
pub fn maximin_latin_hypercube(
    n: usize,
    dim: usize,
    restarts: usize,
    swaps: usize,
    seed: u64,
) -> Vec<Vec<f64>> {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let mut best: Option<(f64, Vec<Vec<f64>>)> = None;
    for _ in 0..restarts.max(1) {
        let mut pts = random_lhs(n, dim, &mut rng);
        if n >= 2 && dim >= 1 {
            let mut phi = phi_p(&pts);
            for _ in 0..swaps {
                let k = rng.random_range(0..dim);
                let a = rng.random_range(0..n);
                let b = rng.random_range(0..n);
                if a == b {
                    continue;
                }
                let (va, vb) = (pts[a][k], pts[b][k]);
                pts[a][k] = vb;
                pts[b][k] = va;
                let candidate = phi_p(&pts);
                if candidate <= phi {
                    phi = candidate;
                } else {
                    pts[a][k] = va;
                    pts[b][k] = vb;
                }
            }
        }
        let d = min_distance(&pts);
        if best.as_ref().is_none_or(|(bd, _)| d > *bd) {
            best = Some((d, pts));
        }
    }
    best.map(|(_, p)| p).unwrap_or_default()
}

/// Morris–Mitchell φ_p, computed on distances scaled by the smallest one so it cannot overflow.
fn phi_p(points: &[Vec<f64>]) -> f64 {
    let dmin = min_distance(points);
    if dmin <= 0.0 {
        return f64::INFINITY;
    }
    let mut s = 0.0;
    for i in 0..points.len() {
        for j in i + 1..points.len() {
            s += (dist(&points[i], &points[j]) / dmin).powf(-PHI_P);
        }
    }
    s.powf(1.0 / PHI_P) / dmin
}

fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// The smallest Euclidean distance between two of the points (`+∞` for fewer than two points).
pub fn min_distance(points: &[Vec<f64>]) -> f64 {
    let mut d = f64::INFINITY;
    for i in 0..points.len() {
        for j in i + 1..points.len() {
            d = d.min(dist(&points[i], &points[j]));
        }
    }
    d
}

/// Maps points of the unit cube to the box `[lower, upper]` coordinate by coordinate
/// (`x = lower + u (upper − lower)`), in the units of the bounds.
pub fn scale_to_bounds(points: &[Vec<f64>], lower: &[f64], upper: &[f64]) -> Vec<Vec<f64>> {
    points
        .iter()
        .map(|p| {
            p.iter()
                .zip(lower.iter().zip(upper))
                .map(|(u, (lo, hi))| lo + u * (hi - lo))
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_point_per_stratum_and_reproducible() {
        let pts = maximin_latin_hypercube(12, 3, 2, 200, 7);
        for k in 0..3 {
            let mut strata: Vec<usize> = pts.iter().map(|p| (p[k] * 12.0) as usize).collect();
            strata.sort_unstable();
            assert_eq!(strata, (0..12).collect::<Vec<_>>());
        }
        assert_eq!(pts, maximin_latin_hypercube(12, 3, 2, 200, 7));
    }

    #[test]
    fn swaps_do_not_shrink_the_smallest_distance_much() {
        // The swap search optimises φ_50, a close stand-in for 1/min d: over several seeds the
        // optimised designs must beat the plain random ones on average.
        let (mut plain, mut opt) = (0.0, 0.0);
        for seed in 0..5 {
            plain += min_distance(&maximin_latin_hypercube(20, 2, 1, 0, seed));
            opt += min_distance(&maximin_latin_hypercube(20, 2, 1, 2000, seed));
        }
        assert!(opt > 1.3 * plain, "optimised {opt} vs plain {plain}");
    }
}
