//! Typed errors of the core: one enum per concern and a crate-wide [`Error`] that wraps them.
//!
//! Every parameter error names the offending field by its scenario path (for example
//! `pair.backlash` or `excitation.harmonics[1].order`) and states the allowed range in the
//! field's SI unit, so that the command line, Node and the page can show it as it is.

use serde::Serialize;
use std::fmt;
use thiserror::Error as ThisError;

/// What a field allows: the words shown in messages (SI units) and, where the rule is a numeric
/// range, the same rule as data (bounds, inclusiveness, whole numbers, the SI unit), so that a
/// caller such as the page can restate it in its own display units without reading the words.
///
/// Built from words alone (`"de, sa, ga or sbo".into()`) it carries no numeric bound; the
/// constructors ([`Allowed::greater_than`], [`Allowed::at_least`], [`Allowed::between`],
/// [`Allowed::whole`], ...) fill in both, and the `with_*` methods add data to words.
/// (Boxed, so that errors stay small on the happy path's `Result`s.)
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(transparent)]
pub struct Allowed(Box<Rule>);

#[derive(Debug, Clone, PartialEq, Serialize)]
struct Rule {
    text: String,
    lower: Option<f64>,
    lower_inclusive: bool,
    upper: Option<f64>,
    upper_inclusive: bool,
    integer: bool,
    unit: &'static str,
    relative_to: Option<String>,
}

fn words(s: String) -> String {
    s.trim_end().to_string()
}

impl Allowed {
    /// A rule stated in words only, with no numeric bound.
    pub fn words(text: impl Into<String>) -> Self {
        Self(Box::new(Rule {
            text: text.into(),
            lower: None,
            lower_inclusive: false,
            upper: None,
            upper_inclusive: false,
            integer: false,
            unit: "",
            relative_to: None,
        }))
    }
    /// `> bound`, in `unit` (SI; `""` when dimensionless): "greater than 0 m".
    pub fn greater_than(bound: f64, unit: &'static str) -> Self {
        Self::words(words(format!("greater than {bound} {unit}"))).with_lower(bound, false, unit)
    }
    /// `>= bound`, in `unit`: "at least 0 N".
    pub fn at_least(bound: f64, unit: &'static str) -> Self {
        Self::words(words(format!("at least {bound} {unit}"))).with_lower(bound, true, unit)
    }
    /// `lo <= value <= hi`, in `unit`: "between 0 and 1".
    pub fn between(lo: f64, hi: f64, unit: &'static str) -> Self {
        Self::words(words(format!("between {lo} and {hi} {unit}")))
            .with_lower(lo, true, unit)
            .with_upper(hi, true, unit)
    }
    /// A whole number in `[lo, hi]`: "a whole number from 1 to 100".
    pub fn whole(lo: f64, hi: f64) -> Self {
        Self::words(format!("a whole number from {lo} to {hi}"))
            .with_lower(lo, true, "")
            .with_upper(hi, true, "")
            .whole_number()
    }
    /// A whole number of at least `lo`: "a whole number of at least 1".
    pub fn whole_at_least(lo: f64) -> Self {
        Self::words(format!("a whole number of at least {lo}"))
            .with_lower(lo, true, "")
            .whole_number()
    }
    /// Adds a lower bound (SI, in `unit`) to the rule.
    pub fn with_lower(mut self, bound: f64, inclusive: bool, unit: &'static str) -> Self {
        self.0.lower = Some(bound);
        self.0.lower_inclusive = inclusive;
        self.0.unit = unit;
        self
    }
    /// Adds an upper bound (SI, in `unit`) to the rule.
    pub fn with_upper(mut self, bound: f64, inclusive: bool, unit: &'static str) -> Self {
        self.0.upper = Some(bound);
        self.0.upper_inclusive = inclusive;
        self.0.unit = unit;
        self
    }
    /// Marks the rule as requiring a whole number.
    pub fn whole_number(mut self) -> Self {
        self.0.integer = true;
        self
    }
    /// Says that the bound is the value of another field (its document path).
    pub fn relative_to(mut self, path: impl Into<String>) -> Self {
        self.0.relative_to = Some(path.into());
        self
    }
    /// The rule in words, SI units (as in the error message).
    pub fn text(&self) -> &str {
        &self.0.text
    }
    /// The lower bound (SI) and whether the value may equal it, if the rule has one.
    pub fn lower(&self) -> Option<(f64, bool)> {
        self.0.lower.map(|b| (b, self.0.lower_inclusive))
    }
    /// The upper bound (SI) and whether the value may equal it, if the rule has one.
    pub fn upper(&self) -> Option<(f64, bool)> {
        self.0.upper.map(|b| (b, self.0.upper_inclusive))
    }
    /// Whether a whole number is required.
    pub fn integer(&self) -> bool {
        self.0.integer
    }
    /// The SI unit of the value and the bounds (`""` when dimensionless).
    pub fn unit(&self) -> &'static str {
        self.0.unit
    }
    /// The document path of the field whose value is the bound, if any.
    pub fn relative_to_field(&self) -> Option<&str> {
        self.0.relative_to.as_deref()
    }
}

impl fmt::Display for Allowed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0.text)
    }
}

impl From<String> for Allowed {
    fn from(text: String) -> Self {
        Self::words(text)
    }
}

impl From<&str> for Allowed {
    fn from(text: &str) -> Self {
        Self::words(text)
    }
}

/// A rejected input value: which field, what was wrong, what is allowed.
#[derive(Debug, Clone, PartialEq, ThisError)]
pub enum ParamError {
    /// The value is NaN or infinite.
    #[error("{field} must be a finite number (got {})", Num(*value))]
    NotFinite {
        /// Scenario path of the field, e.g. `pair.mass`.
        field: String,
        /// The rejected value.
        value: f64,
    },
    /// The value is outside its allowed range. A value that is not a number (NaN: a name, not a
    /// number, was rejected, and `allowed` says which names are known and which one was given)
    /// is left out of the message.
    #[error("{field} must be {allowed}{got}", got = Got(*.value))]
    OutOfRange {
        /// Scenario path of the field.
        field: String,
        /// The rejected value.
        value: f64,
        /// The allowed range: in words and SI units (`greater than 0 m`), and as data.
        allowed: Allowed,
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

/// The ` (got value)` part of a message, empty when the value is NaN (no number was given).
struct Got(f64);

impl fmt::Display for Got {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.0.is_nan() {
            Ok(())
        } else {
            write!(f, " (got {})", Num(self.0))
        }
    }
}

/// A number in a message: as Rust prints it (shortest round-trip digits) from 1e-5 to 1e16, in
/// exponent form (`1e-300`) beyond, where the plain form would print hundreds of digits.
pub(crate) struct Num(pub(crate) f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || !a.is_finite() || (1e-5..1e16).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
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

/// Why a chart could not be built or drawn.
#[derive(Debug, Clone, PartialEq, ThisError)]
pub enum ChartError {
    /// The number of periods to draw is out of range.
    #[error("periods must be a whole number from 1 to {max} (got {periods})")]
    Periods {
        /// Periods asked for.
        periods: u32,
        /// Largest number allowed.
        max: u32,
    },
    /// The sampling density is out of range.
    #[error("samples per period must be a whole number from {min} to {max} (got {samples})")]
    Samples {
        /// Samples per period asked for.
        samples: u32,
        /// Smallest number allowed.
        min: u32,
        /// Largest number allowed.
        max: u32,
    },
    /// The picture is too small or too large to lay a chart out.
    #[error("{dimension} must be from {min} to {max} px (got {value})")]
    Size {
        /// `width` or `height`.
        dimension: &'static str,
        /// The value asked for, px.
        value: u32,
        /// Smallest value allowed, px.
        min: u32,
        /// Largest value allowed, px.
        max: u32,
    },
    /// The run kept no dense output over the window to draw.
    #[error("the run has no recorded trajectory to draw (simulate with keep_trajectory)")]
    NoTrajectory,
    /// The series handed to a chart do not fit together.
    #[error("chart data: {0}")]
    Data(String),
    /// The drawing backend failed (canvas gone, context unavailable, ...).
    #[error("drawing failed: {0}")]
    Backend(String),
}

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

/// Why a periodic orbit could not be found or continued (docs/model.md section 3, "Periodic
/// orbits and continuation").
#[derive(Debug, Clone, PartialEq, ThisError)]
pub enum OrbitError {
    /// Newton's method on the stroboscopic map did not converge.
    #[error(
        "no period-{period} orbit found: Newton's method stopped after {iterations} iterations \
         with a scaled residual of {residual} (tolerance {tolerance}); try another start \
         (run.initial) or a longer transient"
    )]
    NotConverged {
        /// The orbit's period n, in excitation periods.
        period: u32,
        /// Iterations made.
        iterations: u32,
        /// Last scaled residual ‖P^n(s) − s‖ (z over the backlash, ż over R_d Σ H_k).
        residual: f64,
        /// The tolerance asked for, scaled like the residual.
        tolerance: f64,
    },
    /// The stroboscopic map has no derivative at this state: an impact grazes exactly (approach
    /// speed 0), so Newton's method cannot use it.
    #[error("the period-{period} map is not differentiable at t = {t} s: an impact grazes (approach speed 0)")]
    NotDifferentiable {
        /// The orbit's period n.
        period: u32,
        /// Time of the grazing impact from the strobe, s.
        t: f64,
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
    Chart(#[from] ChartError),
    /// A surrogate model could not be built or used.
    #[error(transparent)]
    Surrogate(#[from] SurrogateError),
    /// A periodic orbit could not be found or continued.
    #[error(transparent)]
    Orbit(#[from] OrbitError),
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
    unit: &'static str,
) -> std::result::Result<f64, ParamError> {
    finite(field, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(ParamError::OutOfRange {
            field: field.to_string(),
            value,
            allowed: Allowed::greater_than(0.0, unit),
        })
    }
}

/// Checks that `value` is finite and `>= 0`.
pub(crate) fn non_negative(
    field: &str,
    value: f64,
    unit: &'static str,
) -> std::result::Result<f64, ParamError> {
    finite(field, value)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        Err(ParamError::OutOfRange {
            field: field.to_string(),
            value,
            allowed: Allowed::at_least(0.0, unit),
        })
    }
}

/// Checks that `value` is finite and a whole number in `[lo, hi]` ("a whole number from lo to
/// hi"); the documents' counts (periods, steps, budgets, teeth) go through here.
pub(crate) fn whole(
    field: &str,
    value: f64,
    lo: f64,
    hi: f64,
) -> std::result::Result<f64, ParamError> {
    finite(field, value)?;
    if value.fract() == 0.0 && (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(ParamError::OutOfRange {
            field: field.to_string(),
            value,
            allowed: Allowed::whole(lo, hi),
        })
    }
}

/// Checks that `value` is finite and inside `[lo, hi]`.
pub(crate) fn in_range(
    field: &str,
    value: f64,
    lo: f64,
    hi: f64,
    unit: &'static str,
) -> std::result::Result<f64, ParamError> {
    finite(field, value)?;
    if (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(ParamError::OutOfRange {
            field: field.to_string(),
            value,
            allowed: Allowed::between(lo, hi, unit),
        })
    }
}

/// An error as data, for callers that restate it in their own words and units (the page, through
/// the wasm boundary): which kind, which field (document path), the rejected value, and the
/// allowed range with its SI unit. `message` is the error's `Display` text, SI units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ErrorDetail {
    /// `not_finite`, `out_of_range`, `conflict`, `missing`, `parse`, `event_budget`,
    /// `cancelled`, `interrupted`, `chart`, `surrogate`, or `other` for an error of a caller's
    /// own boundary (an unknown preset name, a result that cannot be converted).
    pub kind: &'static str,
    /// The message in words, SI units (the error's `Display`).
    pub message: String,
    /// Document path of the offending field (`pair.backlash`, `stages[2].mass`; `.` for the whole
    /// document), or `None` when no field is at fault.
    pub path: Option<String>,
    /// The rejected value in SI units, when it is a finite number.
    pub value: Option<f64>,
    /// The SI unit of `value` and the bounds (`""` when dimensionless or unknown).
    pub unit: &'static str,
    /// The allowed range in words, SI units.
    pub allowed: Option<String>,
    /// Numeric lower bound, SI.
    pub lower: Option<f64>,
    /// Whether the value may equal `lower`.
    pub lower_inclusive: bool,
    /// Numeric upper bound, SI.
    pub upper: Option<f64>,
    /// Whether the value may equal `upper`.
    pub upper_inclusive: bool,
    /// Whether a whole number is required.
    pub integer: bool,
    /// The path of the field whose value is the bound, if the bound is another field.
    pub relative_to: Option<String>,
    /// `conflict`: the other field's path; `missing`: why the field is required.
    pub other: Option<String>,
}

impl ErrorDetail {
    /// An error that is not the core's (kind `other`): only its message, no field and no rule.
    pub fn other(message: impl Into<String>) -> Self {
        Self::new("other", message.into())
    }

    fn new(kind: &'static str, message: String) -> Self {
        Self {
            kind,
            message,
            path: None,
            value: None,
            unit: "",
            allowed: None,
            lower: None,
            lower_inclusive: false,
            upper: None,
            upper_inclusive: false,
            integer: false,
            relative_to: None,
            other: None,
        }
    }
    fn at(mut self, path: impl Into<String>, value: Option<f64>) -> Self {
        self.path = Some(path.into());
        self.value = value.filter(|v| v.is_finite());
        self
    }
    fn allowing(mut self, a: &Allowed) -> Self {
        let a = &a.0;
        self.allowed = Some(a.text.clone());
        self.lower = a.lower;
        self.lower_inclusive = a.lower_inclusive;
        self.upper = a.upper;
        self.upper_inclusive = a.upper_inclusive;
        self.integer = a.integer;
        self.unit = a.unit;
        self.relative_to = a.relative_to.clone();
        self
    }
}

impl ParamError {
    /// This error as data (see [`ErrorDetail`]).
    pub fn detail(&self) -> ErrorDetail {
        let d = |kind| ErrorDetail::new(kind, self.to_string());
        match self {
            ParamError::NotFinite { field, value } => d("not_finite").at(field, Some(*value)),
            ParamError::OutOfRange {
                field,
                value,
                allowed,
            } => d("out_of_range").at(field, Some(*value)).allowing(allowed),
            ParamError::Conflict { first, second } => {
                let mut e = d("conflict").at(second, None);
                e.other = Some(first.clone());
                e
            }
            ParamError::Missing { field, reason } => {
                let mut e = d("missing").at(field, None);
                e.other = Some(reason.trim_start().to_string()).filter(|r| !r.is_empty());
                e
            }
            ParamError::Parse { path, .. } => d("parse").at(path, None),
        }
    }
}

impl ChartError {
    /// This error as data (see [`ErrorDetail`]); the paths are the drawing arguments' names.
    pub fn detail(&self) -> ErrorDetail {
        let d = ErrorDetail::new("chart", self.to_string());
        let range = |path: &str, v: u32, lo: u32, hi: u32, unit| {
            d.clone().at(path, Some(f64::from(v))).allowing(
                &Allowed::words("")
                    .with_lower(f64::from(lo), true, unit)
                    .with_upper(f64::from(hi), true, unit)
                    .whole_number(),
            )
        };
        match self {
            ChartError::Periods { periods, max } => range("periods", *periods, 1, *max, ""),
            ChartError::Samples { samples, min, max } => {
                range("samples_per_period", *samples, *min, *max, "")
            }
            ChartError::Size {
                dimension,
                value,
                min,
                max,
            } => range(dimension, *value, *min, *max, "px"),
            _ => d.clone(),
        }
        .without_empty_words()
    }
}

impl ErrorDetail {
    fn without_empty_words(mut self) -> Self {
        if self.allowed.as_deref() == Some("") {
            self.allowed = None;
        }
        self
    }
}

impl Error {
    /// This error as data (see [`ErrorDetail`]).
    pub fn detail(&self) -> ErrorDetail {
        match self {
            Error::Param(p) => p.detail(),
            Error::Chart(c) => c.detail(),
            Error::Surrogate(SurrogateError::Param(p)) => p.detail(),
            Error::Surrogate(s) => ErrorDetail::new("surrogate", s.to_string()),
            Error::Orbit(o) => ErrorDetail::new(
                match o {
                    OrbitError::NotConverged { .. } => "orbit_not_converged",
                    OrbitError::NotDifferentiable { .. } => "orbit_not_differentiable",
                },
                o.to_string(),
            ),
            Error::Solver(s) => {
                let kind = match s {
                    SolverError::EventBudgetExceeded { .. } => "event_budget",
                    SolverError::Cancelled { .. } => "cancelled",
                    SolverError::Interrupted { .. } => "interrupted",
                };
                let e = ErrorDetail::new(kind, s.to_string());
                match s {
                    SolverError::EventBudgetExceeded { budget, .. } => e
                        .at("run.max_events", Some(*budget as f64))
                        .allowing(&Allowed::words("").whole_number())
                        .without_empty_words(),
                    _ => e,
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extreme_values_print_in_exponent_form_and_ordinary_ones_as_before() {
        let tiny = positive("pair.backlash", -1e-300, "m")
            .unwrap_err()
            .to_string();
        assert_eq!(tiny, "pair.backlash must be greater than 0 m (got -1e-300)");
        let huge = finite("pair.mass", f64::MAX).map(|_| ()).ok();
        assert_eq!(huge, Some(()));
        let big = positive("pair.mass", -1e300, "kg").unwrap_err().to_string();
        assert!(big.ends_with("(got -1e300)"), "{big}");
        // Shortest round-trip digits inside 1e-5 … 1e16, as Rust prints them.
        for v in [0.0003, 0.65, 1500.0, 123456789.0] {
            assert_eq!(Num(v).to_string(), v.to_string());
        }
    }

    #[test]
    fn range_checks_keep_their_words_and_carry_the_bound_as_data() {
        let e = positive("pair.backlash", -1e-4, "m").unwrap_err();
        assert_eq!(
            e.to_string(),
            "pair.backlash must be greater than 0 m (got -0.0001)"
        );
        let d = e.detail();
        assert_eq!(d.kind, "out_of_range");
        assert_eq!(d.path.as_deref(), Some("pair.backlash"));
        assert_eq!(d.value, Some(-1e-4));
        assert_eq!(
            (d.lower, d.lower_inclusive, d.upper),
            (Some(0.0), false, None)
        );
        assert_eq!(d.unit, "m");
        let e = in_range("pair.restitution", 1.5, 0.0, 1.0, "").unwrap_err();
        assert_eq!(
            e.to_string(),
            "pair.restitution must be between 0 and 1 (got 1.5)"
        );
        let d = e.detail();
        assert_eq!((d.lower, d.upper), (Some(0.0), Some(1.0)));
        assert!(d.lower_inclusive && d.upper_inclusive && !d.integer);
        let e = non_negative("pair.drag_force", -2.0, "N").unwrap_err();
        assert_eq!(
            e.to_string(),
            "pair.drag_force must be at least 0 N (got -2)"
        );
        assert_eq!(e.detail().lower, Some(0.0));
        assert!(e.detail().lower_inclusive);
    }

    #[test]
    fn a_rejected_infinity_is_not_a_value_in_the_detail() {
        let d = finite("pair.mass", f64::INFINITY).unwrap_err().detail();
        assert_eq!(d.kind, "not_finite");
        assert_eq!(d.path.as_deref(), Some("pair.mass"));
        assert_eq!(d.value, None);
    }

    #[test]
    fn conflicts_name_both_fields() {
        let e = ParamError::Conflict {
            first: "pair.mass".into(),
            second: "pair.inertia".into(),
        };
        let d = e.detail();
        assert_eq!(d.path.as_deref(), Some("pair.inertia"));
        assert_eq!(d.other.as_deref(), Some("pair.mass"));
        assert_eq!(d.message, "give either pair.mass or pair.inertia, not both");
    }

    #[test]
    fn whole_number_rules_say_so_as_data() {
        let a = Allowed::whole(1.0, 100.0);
        assert_eq!(a.to_string(), "a whole number from 1 to 100");
        assert!(a.integer());
        assert_eq!(a.lower(), Some((1.0, true)));
        assert_eq!(a.upper(), Some((100.0, true)));
        let c = ChartError::Size {
            dimension: "width",
            value: 10,
            min: 200,
            max: 4000,
        }
        .detail();
        assert_eq!((c.path.as_deref(), c.unit), (Some("width"), "px"));
        assert_eq!((c.lower, c.upper), (Some(200.0), Some(4000.0)));
    }
}
