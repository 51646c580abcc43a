//! Kriging (Gaussian-process regression) with a constant or linear trend.
//!
//! **Model.** With inputs `u ∈ [0, 1]^d` (the data's bounding box, or bounds the caller gives,
//! mapped linearly onto the unit cube) and standardised outputs `ỹ = (y − ȳ)/s_y`:
//! `ỹ(u) = f(u)ᵀβ + Z(u)`, `Cov(Z(u), Z(u′)) = σ² ρ(u − u′)`, with trend `f = [1]`
//! ([`Trend::Constant`]) or `f = [1, u₁, …, u_d]` ([`Trend::Linear`]) and an anisotropic
//! correlation ρ of the scaled distance `h² = Σ_k ((u_k − u′_k)/ℓ_k)²` ([`Correlation`]).
//! The correlation matrix of the training points is `K = R + ν I`, ν the nugget (relative to σ²).
//!
//! **Fit.** β is the generalised-least-squares estimate, `σ̂² = (ỹ − Fβ)ᵀK⁻¹(ỹ − Fβ)/n` and the
//! length scales (and the nugget when [`Nugget::Estimated`]) maximise the concentrated
//! log-likelihood `L = −½ (n ln σ̂² + ln det K)` (constants `−n/2 (1 + ln 2π)` dropped), searched
//! in `ln ℓ` (and `ln ν`) from several seeded starts, each refined by a bounded Nelder–Mead
//! simplex. Its analytic gradient ([`ValidKrigingParams::log_likelihood`]) is
//! `∂L/∂θ = ½ (αᵀ ∂K/∂θ α / σ̂² − tr(K⁻¹ ∂K/∂θ))`, `α = K⁻¹(ỹ − Fβ)`.
//!
//! **Conditioning.** When nalgebra's Cholesky factorisation of `K` fails, or a pivot `L_ii²` is
//! below `1e-12`, the nugget is multiplied by 10 (starting from `1e-12` when it is 0) up to
//! [`NUGGET_CAP`]; past it the fit fails with
//! [`SurrogateError::NotPositiveDefinite`]. The
//! nugget actually used is [`Kriging::nugget`]. No NaN reaches the caller: non-finite data are
//! rejected up front.
//!
//! **Prediction.** The mean is the best linear unbiased predictor; the variance is the
//! universal-kriging mean squared error of the *latent* (noise-free) function,
//! `σ̂² (1 − rᵀK⁻¹r + wᵀ(FᵀK⁻¹F)⁻¹w)`, `w = FᵀK⁻¹r − f`, in squared output units. It is ≥ 0 in
//! exact arithmetic; rounding can make it a tiny negative number near training points, which is
//! clamped to 0.
//!
//! ## References
//! - D. R. Jones, M. Schonlau, W. J. Welch, J. Global Optimization 13 (1998) 455–492,
//!   doi:10.1023/A:1008306431147 (EGO: the model, the likelihood and expected improvement).
//! - C. E. Rasmussen, C. K. I. Williams, *Gaussian Processes for Machine Learning*, MIT Press
//!   (2006), ch. 4–5 (Matérn correlations, likelihood gradient).
//! - O. Dubrule, *Cross validation of kriging in a unique neighborhood*, Mathematical Geology 15
//!   (1983) 687–699, doi:10.1007/BF01033232 (closed-form leave-one-out).
//! - egobox (`relf/egobox`, `crates/gp`): the `Params` → `ValidParams` → `fit` shape.

pub use super::ei::{expected_improvement, log_expected_improvement};
use super::local::lbfgs_box;
use super::{doe, Result, SurrogateError};
use crate::error::{in_range, positive, ParamError};
use nalgebra::{Cholesky, DMatrix, DVector, Dyn};

/// The largest nugget (relative to the process variance) the fit escalates to before giving up.
pub const NUGGET_CAP: f64 = 1e-3;

/// The smallest accepted squared Cholesky pivot of the correlation matrix (whose diagonal is 1).
const MIN_PIVOT2: f64 = 1e-12;

/// The trend (regression part) of the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Trend {
    /// A constant mean (ordinary kriging). Needs at least 2 points.
    Constant,
    /// A mean linear in each input (universal kriging). Needs at least `d + 2` points.
    Linear,
}

impl Trend {
    fn size(self, d: usize) -> usize {
        match self {
            Trend::Constant => 1,
            Trend::Linear => d + 1,
        }
    }
    fn row(self, u: &[f64], out: &mut [f64]) {
        out[0] = 1.0;
        if self == Trend::Linear {
            out[1..].copy_from_slice(u);
        }
    }
}

/// The correlation function ρ of the scaled distance `h` (`h² = Σ_k (Δu_k/ℓ_k)²`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Correlation {
    /// Squared exponential (Gaussian): `ρ = exp(−h²/2)`; infinitely smooth.
    SquaredExponential,
    /// Matérn ν = 5/2: `ρ = (1 + √5 h + 5h²/3) exp(−√5 h)`; twice differentiable.
    Matern52,
    /// Matérn ν = 3/2: `ρ = (1 + √3 h) exp(−√3 h)`; once differentiable.
    Matern32,
}

impl Correlation {
    /// ρ as a function of `h²`.
    fn value(self, h2: f64) -> f64 {
        match self {
            Correlation::SquaredExponential => (-0.5 * h2).exp(),
            Correlation::Matern52 => {
                let a = 5f64.sqrt() * h2.sqrt();
                (1.0 + a + a * a / 3.0) * (-a).exp()
            }
            Correlation::Matern32 => {
                let a = 3f64.sqrt() * h2.sqrt();
                (1.0 + a) * (-a).exp()
            }
        }
    }
    /// `g(h)` with `∂ρ/∂ln ℓ_k = g(h) · Δu_k²/ℓ_k²`.
    fn dlog(self, h2: f64) -> f64 {
        match self {
            Correlation::SquaredExponential => (-0.5 * h2).exp(),
            Correlation::Matern52 => {
                let a = 5f64.sqrt() * h2.sqrt();
                5.0 / 3.0 * (1.0 + a) * (-a).exp()
            }
            Correlation::Matern32 => 3.0 * (-(3f64.sqrt() * h2.sqrt())).exp(),
        }
    }
}

/// The nugget ν added to the diagonal of the correlation matrix, relative to the process variance
/// σ² (so ν = 1e-6 is a noise variance of 1e-6 σ²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Nugget {
    /// A fixed nugget, `0 ≤ ν ≤` [`NUGGET_CAP`] (raised automatically when the matrix needs it).
    Fixed(f64),
    /// Estimated by maximum likelihood in `[lower, upper]` (searched in ln ν), for noisy data.
    Estimated {
        /// Smallest nugget, `> 0`.
        lower: f64,
        /// Largest nugget, `≥ lower`, at most 1.
        upper: f64,
    },
}

/// Settings of a Kriging fit (unchecked builder). [`KrigingParams::check`] validates them into
/// [`ValidKrigingParams`]; [`KrigingParams::fit`] does both.
#[derive(Debug, Clone, PartialEq)]
pub struct KrigingParams {
    trend: Trend,
    correlation: Correlation,
    nugget: Nugget,
    n_starts: usize,
    max_local_evals: usize,
    length_scale_bounds: (f64, f64),
    length_scales: Option<Vec<f64>>,
    input_bounds: Option<(Vec<f64>, Vec<f64>)>,
    warm_start: Option<(Vec<f64>, f64)>,
    seed: u64,
}

impl Default for KrigingParams {
    fn default() -> Self {
        Self::new()
    }
}

impl KrigingParams {
    /// Defaults: constant trend, squared-exponential correlation, fixed nugget 1e-10, 4 starts of
    /// at most `20 (m + 1)` likelihood evaluations each (m free hyperparameters), length scales
    /// in `[0.01, 5]` (unit-cube units), inputs scaled by the data's bounding box, seed 0.
    pub fn new() -> Self {
        Self {
            trend: Trend::Constant,
            correlation: Correlation::SquaredExponential,
            nugget: Nugget::Fixed(1e-10),
            n_starts: 4,
            max_local_evals: 0,
            length_scale_bounds: (0.01, 5.0),
            length_scales: None,
            input_bounds: None,
            warm_start: None,
            seed: 0,
        }
    }
    /// The trend. Defaults to [`Trend::Constant`].
    pub fn trend(mut self, trend: Trend) -> Self {
        self.trend = trend;
        self
    }
    /// The correlation. Defaults to [`Correlation::SquaredExponential`].
    pub fn correlation(mut self, correlation: Correlation) -> Self {
        self.correlation = correlation;
        self
    }
    /// The nugget. Defaults to `Nugget::Fixed(1e-10)`.
    pub fn nugget(mut self, nugget: Nugget) -> Self {
        self.nugget = nugget;
        self
    }
    /// Number of starts of the likelihood search (≥ 1): the first at the warm start
    /// ([`KrigingParams::warm_start`]) or at ℓ = 0.5 in every coordinate (and the middle of the
    /// ln ν box), the others a seeded Latin hypercube in the log-box. Defaults to 4.
    pub fn n_starts(mut self, n: usize) -> Self {
        self.n_starts = n;
        self
    }
    /// Likelihood-and-gradient evaluations per local search (0: `20 (m + 1)`, m free
    /// hyperparameters). Defaults to 0.
    pub fn max_local_evals(mut self, n: usize) -> Self {
        self.max_local_evals = n;
        self
    }
    /// Bounds of every length scale, in units of the unit cube (`0 < lower < upper`).
    /// Defaults to `(0.01, 5.0)`.
    pub fn length_scale_bounds(mut self, lower: f64, upper: f64) -> Self {
        self.length_scale_bounds = (lower, upper);
        self
    }
    /// Fixes the length scales (unit-cube units, one per input) instead of estimating them.
    /// Defaults to estimated.
    pub fn length_scales(mut self, ls: Vec<f64>) -> Self {
        self.length_scales = Some(ls);
        self
    }
    /// Scales inputs by `[lower, upper]` (input units) instead of the data's bounding box.
    pub fn input_bounds(mut self, lower: Vec<f64>, upper: Vec<f64>) -> Self {
        self.input_bounds = Some((lower, upper));
        self
    }
    /// Starts the likelihood search at these hyperparameters (length scales in unit-cube units,
    /// one per input, and the nugget; e.g. a previous fit's [`Kriging::length_scales`] and
    /// [`Kriging::nugget`]), clamped into the search box. Length scales of the wrong count are
    /// ignored. Defaults to none.
    pub fn warm_start(mut self, length_scales: Vec<f64>, nugget: f64) -> Self {
        self.warm_start = Some((length_scales, nugget));
        self
    }
    /// Seed of the multistart design. Defaults to 0.
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Validates the settings; errors name the field (`kriging.nugget`, …).
    pub fn check(&self) -> Result<ValidKrigingParams> {
        match self.nugget {
            Nugget::Fixed(v) => {
                in_range("kriging.nugget", v, 0.0, NUGGET_CAP, "")?;
            }
            Nugget::Estimated { lower, upper } => {
                positive("kriging.nugget.lower", lower, "")?;
                in_range("kriging.nugget.upper", upper, lower, 1.0, "")?;
            }
        }
        if self.n_starts == 0 {
            return Err(ParamError::OutOfRange {
                field: "kriging.n_starts".into(),
                value: 0.0,
                allowed: "at least 1".into(),
            }
            .into());
        }
        let (lo, hi) = self.length_scale_bounds;
        positive("kriging.length_scale_bounds.lower", lo, "")?;
        positive("kriging.length_scale_bounds.upper", hi, "")?;
        if hi <= lo {
            return Err(ParamError::OutOfRange {
                field: "kriging.length_scale_bounds.upper".into(),
                value: hi,
                allowed: crate::error::Allowed::words(format!("greater than the lower bound {lo}"))
                    .with_lower(lo, false, "")
                    .relative_to("kriging.length_scale_bounds.lower"),
            }
            .into());
        }
        if let Some(ls) = &self.length_scales {
            for (k, &l) in ls.iter().enumerate() {
                positive(&format!("kriging.length_scales[{k}]"), l, "")?;
            }
        }
        if let Some((ls, nu)) = &self.warm_start {
            for (k, &l) in ls.iter().enumerate() {
                positive(&format!("kriging.warm_start.length_scales[{k}]"), l, "")?;
            }
            crate::error::non_negative("kriging.warm_start.nugget", *nu, "")?;
        }
        if let Some((lo, hi)) = &self.input_bounds {
            if lo.len() != hi.len() {
                return Err(SurrogateError::Data {
                    reason: "input bounds lower and upper differ in length".into(),
                });
            }
            for k in 0..lo.len() {
                crate::error::finite(&format!("kriging.input_bounds.lower[{k}]"), lo[k])?;
                crate::error::finite(&format!("kriging.input_bounds.upper[{k}]"), hi[k])?;
                if hi[k] <= lo[k] {
                    return Err(ParamError::OutOfRange {
                        field: format!("kriging.input_bounds.upper[{k}]"),
                        value: hi[k],
                        allowed: crate::error::Allowed::words(format!(
                            "greater than the lower bound {}",
                            lo[k]
                        ))
                        .with_lower(lo[k], false, "")
                        .relative_to(format!("kriging.input_bounds.lower[{k}]")),
                    }
                    .into());
                }
            }
        }
        Ok(ValidKrigingParams(self.clone()))
    }

    /// Checks the settings and fits the model to points `x` (n rows of d inputs) and responses
    /// `y` (n values).
    pub fn fit(&self, x: &[Vec<f64>], y: &[f64]) -> Result<Kriging> {
        self.check()?.fit(x, y)
    }
}

/// Checked Kriging settings (see [`KrigingParams`]).
#[derive(Debug, Clone, PartialEq)]
pub struct ValidKrigingParams(KrigingParams);

/// The concentrated log-likelihood at one hyperparameter vector.
#[derive(Debug, Clone, PartialEq)]
pub struct LogLikelihood {
    /// `L = −½ (n ln σ̂² + ln det K)` of the standardised data.
    pub value: f64,
    /// `∂L/∂θ`, θ = `[ln ℓ_1, …, ln ℓ_d]` followed by `ln ν` when the nugget is estimated.
    pub gradient: Vec<f64>,
    /// The nugget actually used (larger than asked when the matrix needed it).
    pub nugget: f64,
}

/// Training data in model coordinates.
struct Prepared {
    n: usize,
    d: usize,
    lower: Vec<f64>,
    range: Vec<f64>,
    y_mean: f64,
    y_std: f64,
    u: Vec<Vec<f64>>,
    ys: DVector<f64>,
    f: DMatrix<f64>,
    /// Squared coordinate differences, pair (i < j) major, d per pair.
    diff2: Vec<f64>,
}

/// A factorised model at fixed hyperparameters.
#[derive(Debug, Clone)]
struct Factor {
    chol: Cholesky<f64, Dyn>,
    nugget: f64,
    beta: DVector<f64>,
    alpha: DVector<f64>,
    ft: DMatrix<f64>,
    g: Cholesky<f64, Dyn>,
    sigma2: f64,
    loglik: f64,
}

impl ValidKrigingParams {
    fn prepare(&self, x: &[Vec<f64>], y: &[f64]) -> Result<Prepared> {
        let p = &self.0;
        let n = x.len();
        let data = |reason: String| SurrogateError::Data { reason };
        if n != y.len() {
            return Err(data(format!("{n} points but {} responses", y.len())));
        }
        let d = x.first().map_or(0, Vec::len);
        if d == 0 {
            return Err(data("no points or points without coordinates".into()));
        }
        let needed = p.trend.size(d) + 1;
        if n < needed {
            return Err(data(format!(
                "{n} points; this trend needs at least {needed}"
            )));
        }
        for (i, xi) in x.iter().enumerate() {
            if xi.len() != d {
                return Err(data(format!(
                    "point {i} has {} coordinates, not {d}",
                    xi.len()
                )));
            }
            if xi.iter().any(|v| !v.is_finite()) || !y[i].is_finite() {
                return Err(data(format!("point {i} or its response is not finite")));
            }
        }
        if let Some(ls) = &p.length_scales {
            if ls.len() != d {
                return Err(data(format!("{} length scales for {d} inputs", ls.len())));
            }
        }
        let (lower, upper) = match &p.input_bounds {
            Some((lo, hi)) => {
                if lo.len() != d {
                    return Err(data(format!("{} input bounds for {d} inputs", lo.len())));
                }
                (lo.clone(), hi.clone())
            }
            None => {
                let mut lo = vec![f64::INFINITY; d];
                let mut hi = vec![f64::NEG_INFINITY; d];
                for xi in x {
                    for k in 0..d {
                        lo[k] = lo[k].min(xi[k]);
                        hi[k] = hi[k].max(xi[k]);
                    }
                }
                (lo, hi)
            }
        };
        let range: Vec<f64> = (0..d)
            .map(|k| {
                let r = upper[k] - lower[k];
                if r > 0.0 {
                    r
                } else {
                    1.0
                }
            })
            .collect();
        let u: Vec<Vec<f64>> = x
            .iter()
            .map(|xi| (0..d).map(|k| (xi[k] - lower[k]) / range[k]).collect())
            .collect();
        let y_mean = y.iter().sum::<f64>() / n as f64;
        let var = y.iter().map(|v| (v - y_mean).powi(2)).sum::<f64>() / n as f64;
        let y_std = if var > 0.0 && var.sqrt() > 1e-300 {
            var.sqrt()
        } else {
            1.0
        };
        let ys = DVector::from_iterator(n, y.iter().map(|v| (v - y_mean) / y_std));
        let pt = p.trend.size(d);
        let mut f = DMatrix::zeros(n, pt);
        let mut row = vec![0.0; pt];
        for i in 0..n {
            p.trend.row(&u[i], &mut row);
            for c in 0..pt {
                f[(i, c)] = row[c];
            }
        }
        let mut diff2 = Vec::with_capacity(n * (n - 1) / 2 * d);
        for i in 0..n {
            for j in i + 1..n {
                diff2.extend(u[i].iter().zip(&u[j]).map(|(a, b)| (a - b).powi(2)));
            }
        }
        Ok(Prepared {
            n,
            d,
            lower,
            range,
            y_mean,
            y_std,
            u,
            ys,
            f,
            diff2,
        })
    }

    /// The correlation matrix without nugget, and the `h²` of each pair.
    fn correlation_matrix(&self, prep: &Prepared, ls: &[f64]) -> (DMatrix<f64>, Vec<f64>) {
        let (n, d) = (prep.n, prep.d);
        let inv2: Vec<f64> = ls.iter().map(|l| 1.0 / (l * l)).collect();
        let mut r = DMatrix::identity(n, n);
        let mut h2s = Vec::with_capacity(n * (n - 1) / 2);
        let mut idx = 0;
        for i in 0..n {
            for j in i + 1..n {
                let dd = &prep.diff2[idx * d..(idx + 1) * d];
                let h2: f64 = dd.iter().zip(&inv2).map(|(a, b)| a * b).sum();
                let v = self.0.correlation.value(h2);
                r[(i, j)] = v;
                r[(j, i)] = v;
                h2s.push(h2);
                idx += 1;
            }
        }
        (r, h2s)
    }

    /// Factorises `K = R + ν I`. With `escalate`, a failing factorisation raises ν by 10×
    /// (from 1e-12 when 0) up to [`NUGGET_CAP`]; without it (the likelihood search, where every
    /// candidate is compared at the same nugget) it fails at once.
    fn factor(
        &self,
        prep: &Prepared,
        ls: &[f64],
        nugget: f64,
        escalate: bool,
    ) -> Result<(Factor, Vec<f64>)> {
        let n = prep.n;
        let (r, h2s) = self.correlation_matrix(prep, ls);
        let mut nu = nugget;
        let chol = loop {
            let mut k = r.clone();
            for i in 0..n {
                k[(i, i)] += nu;
            }
            if let Some(c) = Cholesky::new(k) {
                let l = c.l_dirty();
                if (0..n).all(|i| l[(i, i)] * l[(i, i)] >= MIN_PIVOT2) {
                    break c;
                }
            }
            if !escalate || nu >= NUGGET_CAP {
                return Err(SurrogateError::NotPositiveDefinite { nugget: nu });
            }
            nu = if nu <= 0.0 {
                1e-12
            } else {
                (nu * 10.0).min(NUGGET_CAP)
            };
        };
        let l = chol.l();
        let ft = l
            .solve_lower_triangular(&prep.f)
            .ok_or(SurrogateError::NotPositiveDefinite { nugget: nu })?;
        let yt = l
            .solve_lower_triangular(&prep.ys)
            .ok_or(SurrogateError::NotPositiveDefinite { nugget: nu })?;
        let g = Cholesky::new(ft.transpose() * &ft).ok_or_else(|| SurrogateError::Data {
            reason: "the trend matrix is rank deficient (points on a lower-dimensional set)".into(),
        })?;
        let beta = g.solve(&(ft.transpose() * &yt));
        let resid_t = &yt - &ft * &beta;
        let sigma2 = (resid_t.norm_squared() / n as f64).max(1e-300);
        let alpha = chol.solve(&(&prep.ys - &prep.f * &beta));
        let ln_det: f64 = 2.0 * (0..n).map(|i| l[(i, i)].ln()).sum::<f64>();
        let loglik = -0.5 * (n as f64 * sigma2.ln() + ln_det);
        Ok((
            Factor {
                chol,
                nugget: nu,
                beta,
                alpha,
                ft,
                g,
                sigma2,
                loglik,
            },
            h2s,
        ))
    }

    fn split_theta(&self, d: usize, theta: &[f64]) -> (Vec<f64>, f64) {
        let ls: Vec<f64> = theta[..d].iter().map(|t| t.exp()).collect();
        let nugget = match self.0.nugget {
            Nugget::Fixed(v) => v,
            Nugget::Estimated { .. } => theta[d].exp(),
        };
        (ls, nugget)
    }

    /// The likelihood and its gradient in the full θ (see [`ValidKrigingParams::log_likelihood`]).
    fn value_and_gradient(
        &self,
        prep: &Prepared,
        theta: &[f64],
        escalate: bool,
    ) -> Result<LogLikelihood> {
        let d = prep.d;
        let m = theta.len();
        let (ls, nugget) = self.split_theta(d, theta);
        let (fac, h2s) = self.factor(prep, &ls, nugget, escalate)?;
        let kinv = fac.chol.inverse();
        let a = &fac.alpha;
        let n = prep.n;
        let mut grad = vec![0.0; m];
        // Only off-diagonal entries of K depend on the length scales.
        let mut idx = 0;
        let inv2: Vec<f64> = ls.iter().map(|l| 1.0 / (l * l)).collect();
        for i in 0..n {
            for j in i + 1..n {
                let g = self.0.correlation.dlog(h2s[idx]);
                // Symmetric pair contributes twice: ½ · 2 = 1.
                let w = (a[i] * a[j] / fac.sigma2 - kinv[(i, j)]) * g;
                let dd = &prep.diff2[idx * d..(idx + 1) * d];
                for k in 0..d {
                    grad[k] += w * dd[k] * inv2[k];
                }
                idx += 1;
            }
        }
        if m > d {
            grad[d] = 0.5 * fac.nugget * (a.norm_squared() / fac.sigma2 - kinv.trace());
        }
        Ok(LogLikelihood {
            value: fac.loglik,
            gradient: grad,
            nugget: fac.nugget,
        })
    }

    /// The concentrated log-likelihood and its analytic gradient at
    /// `theta = [ln ℓ_1, …, ln ℓ_d]` (length scales in unit-cube units), followed by `ln ν` when
    /// the nugget is [`Nugget::Estimated`]. Fixed length scales of the settings are ignored here.
    pub fn log_likelihood(
        &self,
        x: &[Vec<f64>],
        y: &[f64],
        theta: &[f64],
    ) -> Result<LogLikelihood> {
        let prep = self.prepare(x, y)?;
        let d = prep.d;
        let m = d + usize::from(matches!(self.0.nugget, Nugget::Estimated { .. }));
        if theta.len() != m {
            return Err(SurrogateError::Dimension {
                expected: m,
                got: theta.len(),
            });
        }
        if theta.iter().any(|t| !t.is_finite()) {
            return Err(SurrogateError::Data {
                reason: "hyperparameters must be finite".into(),
            });
        }
        self.value_and_gradient(&prep, theta, true)
    }

    /// The starts of the likelihood search in the free θ: the warm start (or ℓ = 0.5 and the
    /// middle of the ln ν box), then `n_starts − 1` seeded Latin-hypercube points of the box.
    fn starts(&self, d: usize, lo: &[f64], hi: &[f64]) -> Vec<Vec<f64>> {
        let p = &self.0;
        let m = lo.len();
        let mut first: Vec<f64> = (0..m).map(|k| 0.5f64.ln().clamp(lo[k], hi[k])).collect();
        let nugget_free = matches!(p.nugget, Nugget::Estimated { .. });
        if nugget_free {
            first[m - 1] = 0.5 * (lo[m - 1] + hi[m - 1]);
        }
        if let Some((ls, nu)) = &p.warm_start {
            if p.length_scales.is_none() && ls.len() == d {
                for k in 0..d {
                    first[k] = ls[k].ln().clamp(lo[k], hi[k]);
                }
            }
            if nugget_free {
                first[m - 1] = nu.max(1e-300).ln().clamp(lo[m - 1], hi[m - 1]);
            }
        }
        let mut starts = vec![first];
        if p.n_starts > 1 {
            for s in doe::latin_hypercube(p.n_starts - 1, m, p.seed) {
                starts.push((0..m).map(|k| lo[k] + s[k] * (hi[k] - lo[k])).collect());
            }
        }
        starts
    }

    /// Maximises the likelihood over the free hyperparameters in `[lo, hi]` from every start,
    /// every candidate factorised at the same nugget (no escalation); `None` when no candidate
    /// factorises.
    fn search(
        &self,
        prep: &Prepared,
        full: &dyn Fn(&[f64]) -> Vec<f64>,
        lo: &[f64],
        hi: &[f64],
    ) -> Option<Vec<f64>> {
        let p = &self.0;
        let d = prep.d;
        let m = lo.len();
        let fixed_ls = p.length_scales.is_some();
        let evals = if p.max_local_evals == 0 {
            20 * (m + 1)
        } else {
            p.max_local_evals
        };
        let fg = |free: &[f64]| -> (f64, Vec<f64>) {
            match self.value_and_gradient(prep, &full(free), false) {
                Ok(ll) => {
                    // Free components of the full gradient, negated (the search minimises).
                    let g: Vec<f64> = if fixed_ls {
                        ll.gradient[d..].iter().map(|v| -v).collect()
                    } else {
                        ll.gradient.iter().map(|v| -v).collect()
                    };
                    (-ll.value, g)
                }
                Err(_) => (f64::INFINITY, vec![0.0; m]),
            }
        };
        let mut best: Option<(Vec<f64>, f64)> = None;
        for s in self.starts(d, lo, hi) {
            let r = lbfgs_box(fg, &s, lo, hi, evals, 1e-5, 1e-10);
            if r.value.is_finite() && best.as_ref().is_none_or(|(_, bv)| r.value < *bv) {
                best = Some((r.x, r.value));
            }
        }
        best.map(|(x, _)| x)
    }

    /// Fits the model to points `x` (n rows of d inputs, input units) and responses `y`.
    pub fn fit(&self, x: &[Vec<f64>], y: &[f64]) -> Result<Kriging> {
        let prep = self.prepare(x, y)?;
        let p = &self.0;
        let d = prep.d;
        let (llo, lhi) = (p.length_scale_bounds.0.ln(), p.length_scale_bounds.1.ln());
        // The nugget every candidate is compared at (fixed), or the lower end of its box
        // (estimated); raised 10× while no candidate factorises.
        let mut floor = match p.nugget {
            Nugget::Fixed(v) => v,
            Nugget::Estimated { lower, .. } => lower,
        };
        loop {
            let settings = match p.nugget {
                Nugget::Fixed(_) => Nugget::Fixed(floor),
                Nugget::Estimated { upper, .. } => Nugget::Estimated {
                    lower: floor,
                    upper: upper.max(floor),
                },
            };
            let at = ValidKrigingParams(KrigingParams {
                nugget: settings,
                ..p.clone()
            });
            let (mut lo, mut hi) = (Vec::new(), Vec::new());
            if p.length_scales.is_none() {
                lo.extend(std::iter::repeat_n(llo, d));
                hi.extend(std::iter::repeat_n(lhi, d));
            }
            if let Nugget::Estimated { lower, upper } = settings {
                lo.push(lower.ln());
                hi.push(upper.ln());
            }
            let full = |free: &[f64]| -> Vec<f64> {
                let mut t: Vec<f64> = match &p.length_scales {
                    Some(ls) => ls.iter().map(|l| l.ln()).collect(),
                    None => free[..d].to_vec(),
                };
                if matches!(settings, Nugget::Estimated { .. }) {
                    t.push(free[free.len() - 1]);
                }
                t
            };
            let theta = if lo.is_empty() {
                Some(full(&[]))
            } else {
                at.search(&prep, &full, &lo, &hi)
            };
            match theta {
                Some(theta) => {
                    let (ls, nu) = at.split_theta(d, &theta);
                    let (fac, _) = at.factor(&prep, &ls, nu, true)?;
                    return Ok(Kriging {
                        trend: p.trend,
                        correlation: p.correlation,
                        length_scales: ls,
                        prep_u: prep.u,
                        lower: prep.lower,
                        range: prep.range,
                        y_mean: prep.y_mean,
                        y_std: prep.y_std,
                        f: prep.f,
                        fac,
                    });
                }
                None if floor >= NUGGET_CAP => {
                    // No candidate factorises even at the cap: the first start's own error
                    // (a rank-deficient trend, ...), else the matrix's.
                    let s0 = at.starts(d, &lo, &hi).swap_remove(0);
                    let (ls, nu) = at.split_theta(d, &full(&s0));
                    at.factor(&prep, &ls, nu, true)?;
                    return Err(SurrogateError::NotPositiveDefinite { nugget: floor });
                }
                None => {
                    floor = if floor <= 0.0 {
                        1e-12
                    } else {
                        (floor * 10.0).min(NUGGET_CAP)
                    };
                }
            }
        }
    }
}

/// A prediction of the model at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Prediction {
    /// Predicted mean, output units.
    pub mean: f64,
    /// Prediction variance of the latent function, squared output units, `≥ 0`.
    pub variance: f64,
}

impl Prediction {
    /// Standard deviation `√variance`, output units.
    pub fn std_dev(&self) -> f64 {
        self.variance.sqrt()
    }
}

/// A fitted Kriging model (see the module docs for the formulas).
#[derive(Debug, Clone)]
pub struct Kriging {
    trend: Trend,
    correlation: Correlation,
    length_scales: Vec<f64>,
    prep_u: Vec<Vec<f64>>,
    lower: Vec<f64>,
    range: Vec<f64>,
    y_mean: f64,
    y_std: f64,
    f: DMatrix<f64>,
    fac: Factor,
}

impl Kriging {
    /// Input dimension d.
    pub fn dim(&self) -> usize {
        self.lower.len()
    }
    /// Number of training points n.
    pub fn n_points(&self) -> usize {
        self.prep_u.len()
    }
    /// Estimated length scales, unit-cube units (multiply by an input's range for input units).
    pub fn length_scales(&self) -> &[f64] {
        &self.length_scales
    }
    /// The nugget used, relative to the process variance.
    pub fn nugget(&self) -> f64 {
        self.fac.nugget
    }
    /// Process variance σ̂², squared output units.
    pub fn process_variance(&self) -> f64 {
        self.fac.sigma2 * self.y_std * self.y_std
    }
    /// Concentrated log-likelihood of the standardised data at the fitted hyperparameters.
    pub fn log_likelihood(&self) -> f64 {
        self.fac.loglik
    }

    fn scaled(&self, x: &[f64]) -> Result<Vec<f64>> {
        if x.len() != self.dim() {
            return Err(SurrogateError::Dimension {
                expected: self.dim(),
                got: x.len(),
            });
        }
        if x.iter().any(|v| !v.is_finite()) {
            return Err(SurrogateError::Data {
                reason: "prediction point is not finite".into(),
            });
        }
        Ok((0..x.len())
            .map(|k| (x[k] - self.lower[k]) / self.range[k])
            .collect())
    }

    fn cross(&self, u: &[f64]) -> (DVector<f64>, DVector<f64>) {
        let n = self.n_points();
        let r = DVector::from_iterator(
            n,
            self.prep_u.iter().map(|ui| {
                let h2: f64 = ui
                    .iter()
                    .zip(u)
                    .zip(&self.length_scales)
                    .map(|((a, b), l)| ((a - b) / l).powi(2))
                    .sum();
                self.correlation.value(h2)
            }),
        );
        let mut f = DVector::zeros(self.f.ncols());
        self.trend.row(u, f.as_mut_slice());
        (r, f)
    }

    /// Predicted mean at `x` (input units), output units.
    pub fn predict_mean(&self, x: &[f64]) -> Result<f64> {
        let u = self.scaled(x)?;
        let (r, f) = self.cross(&u);
        let m = f.dot(&self.fac.beta) + r.dot(&self.fac.alpha);
        Ok(self.y_mean + self.y_std * m)
    }

    /// Predicted mean and variance at `x` (input units).
    pub fn predict(&self, x: &[f64]) -> Result<Prediction> {
        let u = self.scaled(x)?;
        let (r, f) = self.cross(&u);
        let m = f.dot(&self.fac.beta) + r.dot(&self.fac.alpha);
        let v = self
            .fac
            .chol
            .l_dirty()
            .solve_lower_triangular(&r)
            .unwrap_or_else(|| DVector::zeros(r.len()));
        let w = self.fac.ft.transpose() * &v - f;
        let s2 = w.dot(&self.fac.g.solve(&w));
        let var = self.fac.sigma2 * (1.0 - v.norm_squared() + s2);
        // Clamp rounding negatives (and, defensively, anything non-finite) at 0.
        let var = if var.is_finite() { var.max(0.0) } else { 0.0 };
        Ok(Prediction {
            mean: self.y_mean + self.y_std * m,
            variance: var * self.y_std * self.y_std,
        })
    }

    /// Expected improvement below `y_best` (output units) at `x`:
    /// `E[max(y_best − Y(x), 0)] = (y_best − μ) Φ(z) + s φ(z)`, `z = (y_best − μ)/s`;
    /// `max(y_best − μ, 0)` where the standard deviation s is 0. Always `≥ 0`; evaluated through
    /// its logarithm ([`super::ei`]), accurate far from the incumbent.
    pub fn expected_improvement(&self, x: &[f64], y_best: f64) -> Result<f64> {
        let p = self.predict(x)?;
        Ok(expected_improvement(p.mean, p.std_dev(), y_best))
    }

    /// `ln` of [`Kriging::expected_improvement`], finite wherever the predicted standard
    /// deviation is positive (see [`log_expected_improvement`]).
    pub fn log_expected_improvement(&self, x: &[f64], y_best: f64) -> Result<f64> {
        let p = self.predict(x)?;
        Ok(log_expected_improvement(p.mean, p.std_dev(), y_best))
    }

    /// Leave-one-out residuals `e_i = y_i − ŷ_{−i}(x_i)` (output units) at the fitted
    /// hyperparameters, trend re-estimated without point i, in closed form
    /// `e_i = α_i / Q_ii`, `Q = K⁻¹ − K⁻¹F(FᵀK⁻¹F)⁻¹FᵀK⁻¹` (Dubrule 1983).
    pub fn loo_residuals(&self) -> Vec<f64> {
        let kinv = self.fac.chol.inverse();
        let a = &kinv * &self.f; // K⁻¹F, n×p
        (0..self.n_points())
            .map(|i| {
                let ai = a.row(i).transpose();
                let q = kinv[(i, i)] - ai.dot(&self.fac.g.solve(&ai));
                let e = if q > 0.0 { self.fac.alpha[i] / q } else { 0.0 };
                self.y_std * e
            })
            .collect()
    }

    /// Root mean square of [`Kriging::loo_residuals`], output units.
    pub fn loo_rmse(&self) -> f64 {
        let e = self.loo_residuals();
        (e.iter().map(|v| v * v).sum::<f64>() / e.len() as f64).sqrt()
    }
}

#[cfg(test)]
// Reference values are written with the digits mpmath printed.
#[allow(clippy::excessive_precision)]
mod tests {
    use super::*;

    #[test]
    fn matern_and_gaussian_values_at_known_distances() {
        // Closed forms at h = 1 and h = 2 (Rasmussen & Williams eq. 4.17): values to 17 digits
        // from mpmath, e.g. (1 + √3) e^{−√3} for Matérn 3/2 at h = 1.
        let cases = [
            (
                Correlation::SquaredExponential,
                1.0,
                0.606_530_659_712_633_4,
            ),
            (
                Correlation::SquaredExponential,
                2.0,
                0.135_335_283_236_612_7,
            ),
            (Correlation::Matern32, 1.0, 0.483_357_724_596_507_65),
            (Correlation::Matern32, 2.0, 0.139_731_350_192_314_67),
            (Correlation::Matern52, 1.0, 0.523_994_108_831_820_3),
            (Correlation::Matern52, 2.0, 0.138_660_219_138_504_28),
        ];
        for (c, h, r) in cases {
            assert!(
                (c.value(h * h) - r).abs() < 1e-15,
                "{c:?} h = {h}: {}",
                c.value(h * h)
            );
            assert_eq!(c.value(0.0), 1.0, "{c:?}: ρ(0) = 1");
        }
    }

    #[test]
    fn dlog_is_the_derivative_in_the_log_length_scale() {
        // ρ(h²(ℓ)) with h² = Δ²/ℓ²: ∂ρ/∂ln ℓ = g(h) Δ²/ℓ², checked by central differences.
        for c in [
            Correlation::SquaredExponential,
            Correlation::Matern32,
            Correlation::Matern52,
        ] {
            for (delta, l) in [(0.3f64, 0.5f64), (1.0, 0.4), (0.05, 2.0)] {
                let rho = |t: f64| c.value(delta * delta / (t.exp() * t.exp()));
                let t = l.ln();
                let fd = (rho(t + 1e-6) - rho(t - 1e-6)) / 2e-6;
                let an = c.dlog(delta * delta / (l * l)) * delta * delta / (l * l);
                assert!(
                    (an - fd).abs() < 1e-8,
                    "{c:?} Δ={delta} ℓ={l}: {an} vs {fd}"
                );
            }
        }
    }
}
