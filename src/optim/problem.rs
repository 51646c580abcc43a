//! What every optimiser shares: the [`Problem`] trait (box bounds, objective, optional
//! inequality constraints `G(X) ≤ 0`), Deb's feasibility rules, the stopping criteria, the
//! convergence [`History`] and the [`TerminationReason`]. The loop that uses them is
//! [`super::executor`].
//!
//! **Constraints (Deb 2000).** A point's violation is `Σ_i max(0, g_i(X))`; it is feasible when
//! the violation is 0. Of two points, a feasible one beats an infeasible one, two feasible ones
//! compare by objective and two infeasible ones by violation. A NaN objective counts as `+∞`.
//! No penalty factor is needed.
//!
//! **Failed designs.** A problem may declare some of its objective's errors *local to a design*
//! ([`Problem::tolerates`]: for the gearbox, a simulation that spends its event budget at that
//! design). Such a design is scored as failed ([`Evaluation::failed`]: objective and violation
//! `+∞`), so Deb's rules rank it below every evaluated point, and the run goes on; any other
//! error ends the run.
//!
//! ## References
//! - K. Deb, *An efficient constraint handling method for genetic algorithms*, Computer Methods
//!   in Applied Mechanics and Engineering 186 (2000) 311–338, doi:10.1016/S0045-7825(99)00389-8.
//! - argmin (`argmin-rs/argmin`): problem, state and termination as separate concerns.

use crate::error::{finite, ParamError};
use serde::Serialize;

/// Box bounds `lower ≤ X ≤ upper`, in the problem's units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Bounds {
    lower: Vec<f64>,
    upper: Vec<f64>,
}

impl Bounds {
    /// Checks that both are finite, of equal non-zero length and `lower < upper` coordinate by
    /// coordinate; errors name `bounds.lower[k]` or `bounds.upper[k]`.
    pub fn new(lower: Vec<f64>, upper: Vec<f64>) -> Result<Self, ParamError> {
        if lower.is_empty() || lower.len() != upper.len() {
            return Err(ParamError::OutOfRange {
                field: "bounds.upper".into(),
                value: upper.len() as f64,
                allowed: format!(
                    "a list as long as bounds.lower ({} values, at least 1)",
                    lower.len()
                )
                .into(),
            });
        }
        for k in 0..lower.len() {
            finite(&format!("bounds.lower[{k}]"), lower[k])?;
            finite(&format!("bounds.upper[{k}]"), upper[k])?;
            if upper[k] <= lower[k] {
                return Err(ParamError::OutOfRange {
                    field: format!("bounds.upper[{k}]"),
                    value: upper[k],
                    allowed: crate::error::Allowed::words(format!(
                        "greater than bounds.lower[{k}] = {}",
                        lower[k]
                    ))
                    .with_lower(lower[k], false, "")
                    .relative_to(format!("bounds.lower[{k}]")),
                });
            }
        }
        Ok(Self { lower, upper })
    }
    /// Number of design variables.
    pub fn dim(&self) -> usize {
        self.lower.len()
    }
    /// Lower bounds.
    pub fn lower(&self) -> &[f64] {
        &self.lower
    }
    /// Upper bounds.
    pub fn upper(&self) -> &[f64] {
        &self.upper
    }
    /// Whether `x` lies inside the box (bounds included).
    pub fn contains(&self, x: &[f64]) -> bool {
        x.len() == self.dim()
            && x.iter()
                .zip(self.lower.iter().zip(&self.upper))
                .all(|(v, (lo, hi))| lo <= v && v <= hi)
    }
    /// Clamps `x` into the box in place.
    pub fn clamp(&self, x: &mut [f64]) {
        for (k, v) in x.iter_mut().enumerate() {
            *v = v.clamp(self.lower[k], self.upper[k]);
        }
    }
}

/// A minimisation problem `min f(X)` subject to `lower ≤ X ≤ upper` and `g_i(X) ≤ 0`.
pub trait Problem {
    /// The box bounds.
    fn bounds(&self) -> &Bounds;
    /// Number of design variables (the bounds' length).
    fn dim(&self) -> usize {
        self.bounds().dim()
    }
    /// Objective value at `x` (in the problem's units). An error stops the optimiser and is
    /// returned to its caller (for example a failed simulation); a NaN counts as `+∞`. A cancel
    /// is not an error: it goes through an [`super::executor::Observer`].
    fn objective(&self, x: &[f64]) -> crate::Result<f64>;
    /// Whether `error` of [`Problem::objective`] is local to the design it was raised at, so
    /// that design is scored as failed ([`Evaluation::failed`]) and the run continues. The
    /// default, `false`, ends the run with every error.
    fn tolerates(&self, _error: &crate::Error) -> bool {
        false
    }
    /// Inequality constraints `g_i(x) ≤ 0`; empty (the default) for none.
    fn constraints(&self, _x: &[f64]) -> crate::Result<Vec<f64>> {
        Ok(Vec::new())
    }
    /// The objective at every point of `xs`, in order: a population evaluated at once
    /// ([`super::executor::Context::evaluate_many`]). The default evaluates them in turn; a
    /// problem whose objective is expensive and thread-safe evaluates them in parallel
    /// ([`crate::par::map_all`]), which gives the same values. It must have no side effect
    /// that depends on the order: failures are reported through [`Problem::failed`].
    fn objectives(&self, xs: &[Vec<f64>]) -> Vec<crate::Result<f64>> {
        xs.iter().map(|x| self.objective(x)).collect()
    }
    /// Told, in evaluation order, of every design whose objective failed with an error the
    /// problem tolerates ([`Problem::tolerates`]), when the executor scores it as failed. The
    /// default does nothing.
    fn failed(&self, _x: &[f64], _error: &crate::Error) {}
}

/// A problem made of closures: `f(x)` and optionally `g(x)` (constraints `g_i ≤ 0`).
pub struct FnProblem<F, G = fn(&[f64]) -> Vec<f64>> {
    bounds: Bounds,
    f: F,
    g: Option<G>,
}

impl<F: Fn(&[f64]) -> f64> FnProblem<F> {
    /// An unconstrained problem.
    pub fn new(bounds: Bounds, f: F) -> Self {
        Self { bounds, f, g: None }
    }
}

impl<F: Fn(&[f64]) -> f64, G: Fn(&[f64]) -> Vec<f64>> FnProblem<F, G> {
    /// A problem with constraints `g(x)_i ≤ 0`.
    pub fn with_constraints(bounds: Bounds, f: F, g: G) -> Self {
        Self {
            bounds,
            f,
            g: Some(g),
        }
    }
}

impl<F: Fn(&[f64]) -> f64, G: Fn(&[f64]) -> Vec<f64>> Problem for FnProblem<F, G> {
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn objective(&self, x: &[f64]) -> crate::Result<f64> {
        Ok((self.f)(x))
    }
    fn constraints(&self, x: &[f64]) -> crate::Result<Vec<f64>> {
        Ok(self.g.as_ref().map_or_else(Vec::new, |g| g(x)))
    }
}

/// One evaluated design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Evaluation {
    /// The design vector, problem units.
    pub x: Vec<f64>,
    /// Objective value (`+∞` stands for NaN).
    pub f: f64,
    /// Total constraint violation `Σ max(0, g_i)`, 0 when feasible.
    pub violation: f64,
}

impl Evaluation {
    /// Evaluates `problem` at `x`.
    pub fn of(problem: &(impl Problem + ?Sized), x: Vec<f64>) -> crate::Result<Self> {
        let f = problem.objective(&x);
        Self::from_objective(problem, x, f)
    }
    /// The evaluation of `problem` at `x` from its objective's outcome `f` (computed before,
    /// e.g. in a parallel batch): a tolerated error scores the design as failed and tells
    /// [`Problem::failed`]; another error is returned.
    pub fn from_objective(
        problem: &(impl Problem + ?Sized),
        x: Vec<f64>,
        f: crate::Result<f64>,
    ) -> crate::Result<Self> {
        let f = match f {
            Ok(f) => f,
            Err(e) if problem.tolerates(&e) => {
                problem.failed(&x, &e);
                return Ok(Self::failed(x));
            }
            Err(e) => return Err(e),
        };
        let f = if f.is_nan() { f64::INFINITY } else { f };
        let violation: f64 = problem
            .constraints(&x)?
            .iter()
            .map(|g| {
                if g.is_nan() {
                    f64::INFINITY
                } else {
                    g.max(0.0)
                }
            })
            .sum();
        Ok(Self { x, f, violation })
    }
    /// A design whose objective could not be evaluated ([`Problem::tolerates`]): objective and
    /// violation `+∞`, below every evaluated point by Deb's rules.
    pub fn failed(x: Vec<f64>) -> Self {
        Self {
            x,
            f: f64::INFINITY,
            violation: f64::INFINITY,
        }
    }
    /// Whether this design failed to evaluate ([`Evaluation::failed`]).
    pub fn is_failure(&self) -> bool {
        self.f == f64::INFINITY && self.violation == f64::INFINITY
    }
    /// Whether every constraint holds.
    pub fn feasible(&self) -> bool {
        self.violation <= 0.0
    }
    /// Deb's rules: whether `self` is strictly better than `other`.
    pub fn better_than(&self, other: &Evaluation) -> bool {
        deb_better(self.f, self.violation, other.f, other.violation)
    }
}

/// Deb's feasibility rules on (objective, violation) pairs: whether `a` is strictly better.
pub fn deb_better(fa: f64, va: f64, fb: f64, vb: f64) -> bool {
    match (va <= 0.0, vb <= 0.0) {
        (true, true) => fa < fb,
        (true, false) => true,
        (false, true) => false,
        (false, false) => va < vb,
    }
}

/// Why an optimiser stopped. Stopping is a result, not an error.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum TerminationReason {
    /// The budget of objective evaluations is spent.
    MaxEvaluations,
    /// The iteration (generation, temperature level, infill step) limit is reached.
    MaxIterations,
    /// A feasible value at or below the target was found.
    TargetReached,
    /// The best value did not improve for the stated number of iterations.
    Stagnation,
    /// Surrogate loop: the largest expected improvement fell to its stopping threshold.
    ToleranceReached,
    /// An observer (a progress callback) asked to stop. The result keeps the history and the
    /// best point of every evaluation made before the cancel.
    Cancelled,
}

/// Stopping criteria shared by the optimisers.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Stopping {
    /// Budget of objective evaluations (the initial population included).
    pub max_evaluations: usize,
    /// Iteration limit.
    pub max_iterations: usize,
    /// Stop when a feasible value `≤ target` is found (none by default).
    pub target: Option<f64>,
    /// Stop after this many iterations without an improvement larger than `stagnation_tol`
    /// (none by default).
    pub stagnation_iterations: Option<usize>,
    /// Absolute improvement below which an iteration counts as stagnant.
    pub stagnation_tol: f64,
}

impl Default for Stopping {
    /// 10 000 evaluations, 1 000 iterations, no target, no stagnation test (tolerance 1e-12).
    fn default() -> Self {
        Self {
            max_evaluations: 10_000,
            max_iterations: 1_000,
            target: None,
            stagnation_iterations: None,
            stagnation_tol: 1e-12,
        }
    }
}

/// Best value after one iteration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HistoryPoint {
    /// Iteration number (0: the initial population or design).
    pub iteration: usize,
    /// Objective evaluations so far.
    pub evaluations: usize,
    /// Best objective value so far by Deb's rules (an infeasible best when nothing is feasible).
    pub best_f: f64,
    /// Constraint violation of that best point.
    pub best_violation: f64,
}

/// The convergence history: one point per iteration.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct History {
    /// The points, in order.
    pub points: Vec<HistoryPoint>,
}

impl History {
    /// Best value against iteration (Fig. 17's axes).
    pub fn best_by_iteration(&self) -> Vec<(usize, f64)> {
        self.points
            .iter()
            .map(|p| (p.iteration, p.best_f))
            .collect()
    }
    /// Best value against the number of objective evaluations.
    pub fn best_by_evaluations(&self) -> Vec<(usize, f64)> {
        self.points
            .iter()
            .map(|p| (p.evaluations, p.best_f))
            .collect()
    }
}

/// What an optimiser returns.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OptimResult {
    /// The best design by Deb's rules.
    pub best: Evaluation,
    /// Objective evaluations used.
    pub evaluations: usize,
    /// Iterations completed.
    pub iterations: usize,
    /// Why it stopped.
    pub termination: TerminationReason,
    /// Best value per iteration.
    pub history: History,
}

/// Uniform random point in the box.
pub(crate) fn random_point<R: rand::Rng + ?Sized>(bounds: &Bounds, rng: &mut R) -> Vec<f64> {
    use rand::RngExt;
    (0..bounds.dim())
        .map(|k| {
            let u: f64 = rng.random_range(0.0..1.0);
            bounds.lower()[k] + u * (bounds.upper()[k] - bounds.lower()[k])
        })
        .collect()
}

/// Checks the stopping criteria (budgets at least 1, finite target and tolerance).
pub(crate) fn check_stopping(s: &Stopping, prefix: &str) -> Result<(), ParamError> {
    if s.max_evaluations == 0 {
        return Err(ParamError::OutOfRange {
            field: format!("{prefix}.max_evaluations"),
            value: 0.0,
            allowed: crate::error::Allowed::whole_at_least(1.0),
        });
    }
    if let Some(t) = s.target {
        finite(&format!("{prefix}.target"), t)?;
    }
    crate::error::non_negative(&format!("{prefix}.stagnation_tol"), s.stagnation_tol, "")?;
    Ok(())
}

/// Fraction of a variable's range (or of a constraint's range over the box) within which a
/// bound or a constraint counts as active: 10⁻³.
pub const ACTIVE_TOLERANCE: f64 = 1e-3;

/// Which bound of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// The lower bound LB.
    Lower,
    /// The upper bound UB.
    Upper,
}

/// A variable at one of its bounds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ActiveBound {
    /// The variable's name (a parameter path for the gearbox).
    pub parameter: String,
    /// Which bound.
    pub bound: Side,
    /// The bound's value, the problem's units.
    pub value: f64,
}

/// A linear constraint `Σ c_k x_k ≤ b` at a design, with its slack.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConstraintSlack {
    /// The constraint's name.
    pub name: String,
    /// `Σ c_k x_k` at the design.
    pub value: f64,
    /// The bound b.
    pub at_most: f64,
    /// `b − Σ c_k x_k`: positive inside, negative when violated.
    pub slack: f64,
    /// Whether the slack is within [`ACTIVE_TOLERANCE`] of the constraint's range over the box
    /// (`Σ |c_k| (UB_k − LB_k)`), or negative.
    pub active: bool,
}

/// The bounds a design sits on and the slack of every linear constraint there: when the best
/// design has active bounds, the bounds, not the physics, decide the answer.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct ActiveSet {
    /// The variables within [`ACTIVE_TOLERANCE`] × (UB − LB) of a bound.
    pub bounds: Vec<ActiveBound>,
    /// Every linear constraint, in order, with its slack.
    pub constraints: Vec<ConstraintSlack>,
}

/// The active set of design `x` in `bounds` under the linear constraints `(c, b)` (each
/// `Σ c_k x_k ≤ b`), `names` naming the variables and `constraint_names` the constraints.
pub fn active_set(
    bounds: &Bounds,
    names: &[String],
    constraints: &[(Vec<f64>, f64)],
    constraint_names: &[String],
    x: &[f64],
) -> ActiveSet {
    let mut out = ActiveSet::default();
    for (k, &v) in x.iter().enumerate().take(bounds.dim()) {
        let (lo, hi) = (bounds.lower()[k], bounds.upper()[k]);
        let tol = ACTIVE_TOLERANCE * (hi - lo);
        let side = if v - lo <= tol {
            Some((Side::Lower, lo))
        } else if hi - v <= tol {
            Some((Side::Upper, hi))
        } else {
            None
        };
        if let Some((bound, value)) = side {
            out.bounds.push(ActiveBound {
                parameter: names.get(k).cloned().unwrap_or_else(|| format!("x[{k}]")),
                bound,
                value,
            });
        }
    }
    for (i, (c, b)) in constraints.iter().enumerate() {
        let value: f64 = c.iter().zip(x).map(|(c, x)| c * x).sum();
        let range: f64 = c
            .iter()
            .zip(bounds.lower().iter().zip(bounds.upper()))
            .map(|(c, (lo, hi))| c.abs() * (hi - lo))
            .sum();
        let slack = b - value;
        out.constraints.push(ConstraintSlack {
            name: constraint_names
                .get(i)
                .cloned()
                .unwrap_or_else(|| format!("constraints[{i}]")),
            value,
            at_most: *b,
            slack,
            active: slack <= ACTIVE_TOLERANCE * range,
        });
    }
    out
}
