//! Surrogate models of expensive responses: space-filling designs of experiments ([`doe`]) and a
//! Kriging (Gaussian-process) model ([`kriging`]) with prediction variance, expected improvement
//! and leave-one-out cross-validation.
//!
//! The contract is MODEL.md section 5: inputs scaled to the unit cube, outputs standardised,
//! hyperparameters by maximum likelihood, Cholesky through nalgebra, and an ill-conditioned
//! correlation matrix answered by a larger nugget or a typed error, never by a NaN.
//!
//! ## References
//! - D. R. Jones, M. Schonlau, W. J. Welch, *Efficient Global Optimization of Expensive Black-Box
//!   Functions*, J. Global Optimization 13 (1998) 455–492, doi:10.1023/A:1008306431147.
//! - M. D. McKay, R. J. Beckman, W. J. Conover, *A Comparison of Three Methods for Selecting
//!   Values of Input Variables*, Technometrics 21 (1979) 239–245, doi:10.2307/1268522.

pub mod doe;
pub mod kriging;
mod local;

pub use doe::{latin_hypercube, maximin_latin_hypercube, min_distance, scale_to_bounds};
pub use kriging::{
    Correlation, Kriging, KrigingParams, LogLikelihood, Nugget, Prediction, Trend,
    ValidKrigingParams,
};

use crate::error::ParamError;
use thiserror::Error as ThisError;

/// Why a surrogate could not be built or evaluated.
#[derive(Debug, Clone, PartialEq, ThisError)]
pub enum SurrogateError {
    /// A setting of the model is out of range (the error names the field, e.g. `kriging.nugget`).
    #[error(transparent)]
    Param(#[from] ParamError),
    /// The training data are unusable (wrong shapes, too few points, non-finite values).
    #[error("kriging training data: {reason}")]
    Data {
        /// What is wrong, in words.
        reason: String,
    },
    /// A point has the wrong number of coordinates.
    #[error("point has {got} coordinates, the model has {expected}")]
    Dimension {
        /// The model's input dimension.
        expected: usize,
        /// The point's number of coordinates.
        got: usize,
    },
    /// The correlation matrix stayed not positive definite even with the largest nugget allowed.
    #[error(
        "the correlation matrix is not positive definite even with a nugget of {nugget} \
         (the cap); points may be duplicated or length scales too long"
    )]
    NotPositiveDefinite {
        /// The last nugget tried (relative to the process variance).
        nugget: f64,
    },
}

/// Result of the surrogate module.
pub type Result<T> = std::result::Result<T, SurrogateError>;
