//! Surrogate models of expensive responses: space-filling designs of experiments ([`doe`]) and a
//! Kriging (Gaussian-process) model ([`kriging`]) with prediction variance, expected improvement
//! and leave-one-out cross-validation.
//!
//! The contract is docs/model.md section 5: inputs scaled to the unit cube, outputs standardised,
//! hyperparameters by maximum likelihood, Cholesky through nalgebra, and an ill-conditioned
//! correlation matrix answered by a larger nugget or a typed error, never by a NaN.
//!
//! ## References
//! - D. R. Jones, M. Schonlau, W. J. Welch, *Efficient Global Optimization of Expensive Black-Box
//!   Functions*, J. Global Optimization 13 (1998) 455–492, doi:10.1023/A:1008306431147.
//! - M. D. McKay, R. J. Beckman, W. J. Conover, *A Comparison of Three Methods for Selecting
//!   Values of Input Variables*, Technometrics 21 (1979) 239–245, doi:10.2307/1268522.

pub mod doe;
pub mod ei;
pub mod kriging;
mod local;
pub mod sobol;

pub use doe::{latin_hypercube, maximin_latin_hypercube, min_distance, scale_to_bounds};
pub use kriging::{
    Correlation, Kriging, KrigingParams, LogLikelihood, Nugget, Prediction, Trend,
    ValidKrigingParams,
};

pub use crate::error::SurrogateError;

/// Result of the surrogate module.
pub type Result<T> = std::result::Result<T, SurrogateError>;
