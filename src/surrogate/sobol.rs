//! Variance-based global sensitivity: Sobol first-order and total-effect indices of a scalar
//! function `f(x)` of independent inputs, each uniform on its interval `[lower_i, upper_i]`,
//! with bootstrap confidence intervals.
//!
//! **Indices.** With `V = Var f(X)`, the first-order index of input i is
//! `S_i = Var(E[f | X_i]) / V` (the share of the variance that X_i explains alone) and the total
//! index is `ST_i = E[Var(f | X_~i)] / V` (its share including every interaction it takes part in).
//! `0 ≤ S_i ≤ ST_i ≤ 1`; `Σ S_i = 1` for an additive function; `ST_i = 0` means f does not depend
//! on X_i.
//!
//! **Estimators** (Saltelli et al. 2010, table 2). Two independent `N × d` sample matrices A and B,
//! and for every i the matrix `A_B^(i)`: A with column i taken from B. Then, from the
//! `N (d + 2)` function values,
//! - `V` = the sample variance of all `2N` values `f(A)`, `f(B)`;
//! - first order (Saltelli 2010): `V_i = (1/N) Σ_j f(B)_j (f(A_B^(i))_j − f(A)_j)`;
//! - total effect (Jansen 1999): `VT_i = (1/2N) Σ_j (f(A)_j − f(A_B^(i))_j)²`;
//!
//! and `S_i = V_i / V`, `ST_i = VT_i / V`. The estimates are not clipped: a first-order estimate
//! of an unimportant input may come out slightly negative, which shows the Monte Carlo error.
//!
//! **Intervals.** The rows j are drawn independently, so the bootstrap resamples whole rows
//! (the `f(A)_j, f(B)_j, f(A_B^(i))_j` of row j together) with replacement, `bootstrap` times,
//! recomputes every index on each resample, and reports the percentile interval at the
//! [`SobolSettings::level`] (default 95 %) around the estimate of the full sample.
//!
//! The samples are plain pseudo-random (a seeded PCG generator, like every random draw of this
//! crate): the same seed gives the same indices on every platform.
//!
//! ## References
//! - A. Saltelli, P. Annoni, I. Azzini, F. Campolongo, M. Ratto, S. Tarantola, *Variance based
//!   sensitivity analysis of model output. Design and estimator for the total sensitivity index*,
//!   Computer Physics Communications 181 (2010) 259–270, doi:10.1016/j.cpc.2009.09.018.
//! - M. J. W. Jansen, *Analysis of variance designs for model output*, Computer Physics
//!   Communications 117 (1999) 35–43, doi:10.1016/S0010-4655(98)00154-4.
//! - T. Ishigami, T. Homma, *An importance quantification technique in uncertainty analysis for
//!   computer models*, Proc. ISUMA '90 (1990) 398–403, doi:10.1109/ISUMA.1990.151285.
//! - B. Efron, R. J. Tibshirani, *An Introduction to the Bootstrap*, Chapman & Hall (1993), ch. 13
//!   (percentile intervals).

use crate::error::{Error, ParamError, SolverError};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use serde::Serialize;

/// Settings of a Sobol estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SobolSettings {
    /// Rows N of each sample matrix A and B (the function is evaluated `N (d + 2)` times), ≥ 2.
    pub samples: usize,
    /// Bootstrap resamples for the intervals (0: the intervals are the estimate itself).
    pub bootstrap: usize,
    /// Seed of the sample matrices and of the bootstrap.
    pub seed: u64,
    /// Confidence level of the percentile intervals, in (0, 1).
    pub level: f64,
}

impl Default for SobolSettings {
    /// N = 4096, 500 bootstrap resamples, seed 1, 95 % intervals.
    fn default() -> Self {
        Self {
            samples: 4096,
            bootstrap: 500,
            seed: 1,
            level: 0.95,
        }
    }
}

/// An estimate with its bootstrap interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Interval {
    /// The estimate on the full sample.
    pub value: f64,
    /// Lower end of the percentile interval.
    pub low: f64,
    /// Upper end of the percentile interval.
    pub high: f64,
}

/// Sobol indices of every input, in input order, with the output's mean and variance.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SobolIndices {
    /// First-order indices S_i (Saltelli 2010), dimensionless, per input (or group).
    pub first_order: Vec<Interval>,
    /// Total-effect indices ST_i (Jansen 1999), dimensionless, per input (or group).
    pub total: Vec<Interval>,
    /// Mean of f over the `2N` rows of A and B, output units.
    pub mean: f64,
    /// Variance V of f over the `2N` rows of A and B, squared output units.
    pub variance: f64,
    /// Function evaluations made, `N (d + 2)` (`N (groups + 2)` for groups).
    pub evaluations: usize,
}

/// The function values of one estimate: `f(A)`, `f(B)` and `f(A_B^(i))` for every i.
struct Values {
    fa: Vec<f64>,
    fb: Vec<f64>,
    fab: Vec<Vec<f64>>,
}

/// Uniform points of the box `[lower, upper]`, `n` rows.
fn uniform_rows(rng: &mut Pcg64Mcg, n: usize, lower: &[f64], upper: &[f64]) -> Vec<Vec<f64>> {
    (0..n)
        .map(|_| {
            lower
                .iter()
                .zip(upper)
                .map(|(lo, hi)| lo + rng.random_range(0.0..1.0) * (hi - lo))
                .collect()
        })
        .collect()
}

fn check_box(lower: &[f64], upper: &[f64], s: &SobolSettings) -> Result<(), ParamError> {
    if lower.is_empty() || lower.len() != upper.len() {
        return Err(ParamError::OutOfRange {
            field: "bounds".into(),
            value: lower.len() as f64,
            allowed: "as many lower as upper bounds, at least one".into(),
        });
    }
    for (i, (lo, hi)) in lower.iter().zip(upper).enumerate() {
        crate::error::finite(&format!("lower[{i}]"), *lo)?;
        crate::error::finite(&format!("upper[{i}]"), *hi)?;
        if hi < lo {
            return Err(ParamError::OutOfRange {
                field: format!("upper[{i}]"),
                value: *hi,
                allowed: crate::error::Allowed::at_least(*lo, ""),
            });
        }
    }
    crate::error::whole("samples", s.samples as f64, 2.0, f64::MAX)?;
    crate::error::finite("level", s.level)?;
    if s.level <= 0.0 || s.level >= 1.0 {
        return Err(ParamError::OutOfRange {
            field: "level".into(),
            value: s.level,
            allowed: "greater than 0 and less than 1".into(),
        });
    }
    Ok(())
}

/// Sobol first-order and total indices of `f` on the box `[lower, upper]` (inputs independent
/// and uniform), with bootstrap intervals (see the module docs). `progress(done, total)` after
/// every function evaluation (false cancels: `SolverError::Interrupted`). A non-finite value of
/// `f`, or a constant f (`V = 0`, no share to give), is an error naming it.
pub fn sobol_indices(
    f: impl FnMut(&[f64]) -> f64,
    lower: &[f64],
    upper: &[f64],
    settings: &SobolSettings,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<SobolIndices, Error> {
    let singletons: Vec<Vec<usize>> = (0..lower.len()).map(|i| vec![i]).collect();
    sobol_group_indices(f, lower, upper, &singletons, settings, progress)
}

/// The indices of groups of inputs: for a group G, `S_G = Var(E[f | X_G]) / V` (the closed
/// first-order index: G's inputs alone and their interactions among themselves) and
/// `ST_G = E[Var(f | X_~G)] / V`, by the same estimators with the columns of G taken from B
/// together (`N (groups + 2)` evaluations). Index k of the result is group k; the group of one
/// input is [`sobol_indices`]' index of it, bit for bit. Each group is a non-empty list of
/// input indices below `lower.len()`.
pub fn sobol_group_indices(
    mut f: impl FnMut(&[f64]) -> f64,
    lower: &[f64],
    upper: &[f64],
    groups: &[Vec<usize>],
    settings: &SobolSettings,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<SobolIndices, Error> {
    check_box(lower, upper, settings)?;
    for (g, group) in groups.iter().enumerate() {
        if group.is_empty() || group.iter().any(|&i| i >= lower.len()) {
            return Err(ParamError::OutOfRange {
                field: format!("groups[{g}]"),
                value: group.len() as f64,
                allowed: format!("a non-empty list of input indices below {}", lower.len()).into(),
            }
            .into());
        }
    }
    let (n, d) = (settings.samples, groups.len());
    let mut rng = Pcg64Mcg::seed_from_u64(settings.seed);
    let a = uniform_rows(&mut rng, n, lower, upper);
    let b = uniform_rows(&mut rng, n, lower, upper);
    let total = n * (d + 2);
    let mut done = 0;
    let mut eval = |x: &[f64]| -> Result<f64, Error> {
        let y = f(x);
        done += 1;
        if !y.is_finite() {
            return Err(ParamError::NotFinite {
                field: format!("the function's value at {x:?}"),
                value: y,
            }
            .into());
        }
        if !progress(done, total) {
            return Err(SolverError::Interrupted {
                work: "sensitivity analysis",
            }
            .into());
        }
        Ok(y)
    };
    let fa = a.iter().map(|x| eval(x)).collect::<Result<Vec<_>, _>>()?;
    let fb = b.iter().map(|x| eval(x)).collect::<Result<Vec<_>, _>>()?;
    let mut fab = Vec::with_capacity(d);
    for group in groups {
        let mut col = Vec::with_capacity(n);
        for (ra, rb) in a.iter().zip(&b) {
            let mut x = ra.clone();
            for &i in group {
                x[i] = rb[i];
            }
            col.push(eval(&x)?);
        }
        fab.push(col);
    }
    let values = Values { fa, fb, fab };
    let rows: Vec<usize> = (0..n).collect();
    let (mean, variance, s1, st) = estimate(&values, &rows);
    if variance.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return Err(ParamError::OutOfRange {
            field: "the function's variance".into(),
            value: variance,
            allowed: "greater than 0 (a constant function has no sensitivity to share)".into(),
        }
        .into());
    }
    let (mut s1_boot, mut st_boot) = bootstrap(&values, settings, &mut rng);
    let alpha = 0.5 * (1.0 - settings.level);
    let interval = |value: f64, boot: &mut Vec<f64>| -> Interval {
        if boot.is_empty() {
            return Interval {
                value,
                low: value,
                high: value,
            };
        }
        boot.sort_by(f64::total_cmp);
        Interval {
            value,
            low: quantile(boot, alpha),
            high: quantile(boot, 1.0 - alpha),
        }
    };
    Ok(SobolIndices {
        first_order: (0..d).map(|i| interval(s1[i], &mut s1_boot[i])).collect(),
        total: (0..d).map(|i| interval(st[i], &mut st_boot[i])).collect(),
        mean,
        variance,
        evaluations: total,
    })
}

/// Mean, variance and the indices on the rows `rows` (with repetition, for the bootstrap).
fn estimate(v: &Values, rows: &[usize]) -> (f64, f64, Vec<f64>, Vec<f64>) {
    let n = rows.len() as f64;
    let mean = rows.iter().map(|&j| v.fa[j] + v.fb[j]).sum::<f64>() / (2.0 * n);
    let variance = rows
        .iter()
        .map(|&j| (v.fa[j] - mean).powi(2) + (v.fb[j] - mean).powi(2))
        .sum::<f64>()
        / (2.0 * n - 1.0);
    let mut s1 = Vec::with_capacity(v.fab.len());
    let mut st = Vec::with_capacity(v.fab.len());
    for col in &v.fab {
        let (mut vi, mut vti) = (0.0, 0.0);
        for &j in rows {
            vi += (v.fb[j] - mean) * (col[j] - v.fa[j]);
            vti += (v.fa[j] - col[j]).powi(2);
        }
        s1.push(vi / n / variance);
        st.push(vti / (2.0 * n) / variance);
    }
    (mean, variance, s1, st)
}

/// Bootstrap replicates of every index: per input, `settings.bootstrap` values.
fn bootstrap(
    v: &Values,
    settings: &SobolSettings,
    rng: &mut Pcg64Mcg,
) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let d = v.fab.len();
    let n = v.fa.len();
    let mut s1 = vec![Vec::with_capacity(settings.bootstrap); d];
    let mut st = vec![Vec::with_capacity(settings.bootstrap); d];
    let mut rows = vec![0; n];
    for _ in 0..settings.bootstrap {
        for r in rows.iter_mut() {
            *r = rng.random_range(0..n);
        }
        let (_, variance, b1, bt) = estimate(v, &rows);
        if variance > 0.0 {
            for i in 0..d {
                s1[i].push(b1[i]);
                st[i].push(bt[i]);
            }
        }
    }
    (s1, st)
}

/// The `p`-quantile of sorted values (linear interpolation between order statistics; `p` in
/// [0, 1]); NaN for no values.
pub fn quantile(sorted: &[f64], p: f64) -> f64 {
    match sorted.len() {
        0 => f64::NAN,
        1 => sorted[0],
        n => {
            let h = p.clamp(0.0, 1.0) * (n - 1) as f64;
            let k = (h.floor() as usize).min(n - 2);
            sorted[k] + (h - k as f64) * (sorted[k + 1] - sorted[k])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantile_interpolates_between_order_statistics() {
        let v = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(quantile(&v, 0.0), 1.0);
        assert_eq!(quantile(&v, 1.0), 5.0);
        assert_eq!(quantile(&v, 0.5), 3.0);
        assert!((quantile(&v, 0.125) - 1.5).abs() < 1e-12);
    }

    #[test]
    fn a_constant_function_is_refused() {
        let r = sobol_indices(
            |_| 3.0,
            &[0.0],
            &[1.0],
            &SobolSettings::default(),
            &mut |_, _| true,
        );
        assert!(matches!(r, Err(Error::Param(_))));
    }

    #[test]
    fn a_cancel_stops_the_estimate() {
        let r = sobol_indices(
            |x| x[0],
            &[0.0],
            &[1.0],
            &SobolSettings::default(),
            &mut |done, _| done < 10,
        );
        assert!(matches!(
            r,
            Err(Error::Solver(SolverError::Interrupted { .. }))
        ));
    }
}
