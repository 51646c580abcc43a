//! Typed errors of the core: one enum per concern and a crate-wide [`Error`] that wraps them.
//!
//! Every parameter error names the offending field by its scenario path (for example
//! `pair.backlash` or `excitation.harmonics[1].order`) and states the allowed range in the
//! field's SI unit, so that the command line, Node and the page can show it as it is.

use thiserror::Error as ThisError;

/// A rejected input value: which field, what was wrong, what is allowed.
#[derive(Debug, Clone, PartialEq, ThisError)]
pub enum ParamError {
    /// The value is NaN or infinite.
    #[error("{field} must be a finite number (got {value})")]
    NotFinite {
        /// Scenario path of the field, e.g. `pair.mass`.
        field: String,
        /// The rejected value.
        value: f64,
    },
    /// The value is finite but outside its allowed range.
    #[error("{field} must be {allowed} (got {value})")]
    OutOfRange {
        /// Scenario path of the field.
        field: String,
        /// The rejected value.
        value: f64,
        /// The allowed range in words and SI units, e.g. `greater than 0 m`.
        allowed: String,
    },
    /// Two forms of one quantity were both given (e.g. `pair.mass` and `pair.inertia`).
    #[error("give either {first} or {second}, not both")]
    Conflict {
        /// The first form.
        first: String,
        /// The second form.
        second: String,
    },
    /// A required field is missing.
    #[error("{field} is required{reason}")]
    Missing {
        /// Scenario path of the field.
        field: String,
        /// Why it is required (starts with a space or is empty), e.g. ` with pair.inertia`.
        reason: String,
    },
    /// The JSON text could not be read as a scenario (syntax, wrong type, unknown field).
    #[error("{path}: {message}")]
    Parse {
        /// Where in the document the problem is (`.` for the top level).
        path: String,
        /// What the parser said.
        message: String,
    },
}

impl ParamError {
    /// The scenario path of the offending field (`.` when the problem is the whole document).
    pub fn field(&self) -> &str {
        match self {
            ParamError::NotFinite { field, .. }
            | ParamError::OutOfRange { field, .. }
            | ParamError::Missing { field, .. } => field,
            ParamError::Conflict { second, .. } => second,
            ParamError::Parse { path, .. } => path,
        }
    }
}

/// Why a simulation stopped without a result.
#[derive(Debug, Clone, PartialEq, ThisError)]
pub enum SolverError {
    /// The run needed more events (impacts, stick starts, releases) than its budget allows.
    #[error(
        "the event budget of {budget} events (run.max_events) was spent at t = {t} s; \
         raise run.max_events or shorten the run"
    )]
    EventBudgetExceeded {
        /// The budget, in events.
        budget: u64,
        /// Simulated time reached when it ran out, s.
        t: f64,
    },
    /// The caller cancelled the run through its progress callback.
    #[error("the run was cancelled at t = {t} s")]
    Cancelled {
        /// Simulated time reached, s.
        t: f64,
    },
    /// The caller cancelled a job of many runs (a gearbox evaluation, a sweep, a regime map).
    #[error("the {work} was cancelled")]
    Interrupted {
        /// What was cancelled, e.g. `sweep`.
        work: &'static str,
    },
}

/// Any error of the core.
#[derive(Debug, Clone, PartialEq, ThisError)]
pub enum Error {
    /// Invalid input.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// The solver could not finish.
    #[error(transparent)]
    Solver(#[from] SolverError),
    /// A chart could not be drawn.
    #[error(transparent)]
    Chart(#[from] crate::chart::ChartError),
    /// A surrogate model could not be built or used.
    #[error(transparent)]
    Surrogate(#[from] crate::surrogate::SurrogateError),
}

/// The crate's result type.
pub type Result<T> = std::result::Result<T, Error>;

/// Checks that `value` is finite; the error names `field`.
pub(crate) fn finite(field: &str, value: f64) -> std::result::Result<f64, ParamError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ParamError::NotFinite {
            field: field.to_string(),
            value,
        })
    }
}

/// Checks that `value` is finite and `> 0`; `unit` is the SI unit shown in the message.
pub(crate) fn positive(
    field: &str,
    value: f64,
    unit: &str,
) -> std::result::Result<f64, ParamError> {
    finite(field, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(ParamError::OutOfRange {
            field: field.to_string(),
            value,
            allowed: format!("greater than 0 {unit}").trim_end().to_string(),
        })
    }
}

/// Checks that `value` is finite and `>= 0`.
pub(crate) fn non_negative(
    field: &str,
    value: f64,
    unit: &str,
) -> std::result::Result<f64, ParamError> {
    finite(field, value)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        Err(ParamError::OutOfRange {
            field: field.to_string(),
            value,
            allowed: format!("at least 0 {unit}").trim_end().to_string(),
        })
    }
}

/// Checks that `value` is finite and inside `[lo, hi]`.
pub(crate) fn in_range(
    field: &str,
    value: f64,
    lo: f64,
    hi: f64,
    unit: &str,
) -> std::result::Result<f64, ParamError> {
    finite(field, value)?;
    if (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(ParamError::OutOfRange {
            field: field.to_string(),
            value,
            allowed: format!("between {lo} and {hi} {unit}")
                .trim_end()
                .to_string(),
        })
    }
}
