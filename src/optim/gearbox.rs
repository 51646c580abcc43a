//! The gearbox design problem (paper section 4.2, docs/model.md section 5): minimise the worst-case
//! rattle noise `Y_r` over a chosen subset of the gearbox's scalar parameters (masses,
//! backlashes, drags, restitutions of any stage, the excitation's amplitudes), each within
//! bounds, optionally under linear inequality constraints `Σ c_i X_i ≤ b`, as the worst case over
//! an operating envelope (cases of scaled excitation and drag); and the comparison of
//! differential evolution, simulated annealing, a genetic algorithm and the surrogate-based loop
//! on it with one budget of true evaluations each (paper Fig. 17), beside named reference designs.
//!
//! Every reported [`Design`] carries its per-case totals, the case that sets Y_r and its
//! [`ActiveSet`] (the bounds it sits on, every constraint's slack). A design whose simulation
//! fails (an idler run spends its event budget) is scored as failed (infeasible, below every
//! evaluated point) and recorded in its run's `failures`; the algorithm goes on.
//!
//! The budget is checked against limits that depend on the document ([`BudgetLimits`]: the
//! Kriging loop's smallest and largest budgets, the work limit [`MAX_OPTIMIZATION_WORK`]), so that
//! the settings derived from it ([`super::settings`]) are valid for every accepted document. Each
//! algorithm of a comparison ends as an [`AlgorithmResult`]: done, cancelled (the run so far) or
//! failed (its error); a failure does not stop the others.

use super::problem::{
    active_set, ActiveSet, Bounds, Evaluation, History, Problem, TerminationReason,
};
use super::sbo::{Infill, SboStep};
use super::settings::AlgorithmSettings;
use crate::doc::gearbox::GearboxFile;
use crate::doc::parse_file;
use crate::doc::presets::{lookup, GEARBOX_PRESETS};
use crate::error::{whole, Allowed, Error, ErrorDetail, ParamError, SolverError};
use crate::model::gearbox::Gearbox;
use crate::noise::gearbox::{evaluate, GearboxNoise};
use serde::Serialize;
use std::sync::Mutex;

pub use crate::doc::presets::OPTIMIZE_PRESETS;

pub use crate::doc::optimize::{
    BaseGearbox, CaseFile, ConstraintFile, OptimizeFile, Parameter, ReferenceFile, ReferenceValue,
    SboFile, TermFile, VariableFile,
};

/// The algorithms compared.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Algorithm {
    /// Differential evolution DE/rand/1/bin, F = 0.7, CR = 0.9 (paper (16)–(20)).
    De,
    /// Simulated annealing.
    Sa,
    /// Real-coded genetic algorithm.
    Ga,
    /// Kriging surrogate + DE (paper Fig. 16).
    Sbo,
}

/// Smallest budget of true evaluations per algorithm.
pub const MIN_BUDGET: usize = 10;

/// Largest budget of true evaluations per algorithm.
pub const MAX_BUDGET: usize = 100_000;

/// Largest budget of the Kriging loop (`sbo`), true evaluations. Each infill step refits the
/// Kriging model to every point so far (a Cholesky factorisation of an n × n matrix, about n³/6
/// operations, for each of hundreds of likelihood evaluations), so the loop's own work grows as
/// the fourth power of its budget: 300 points take minutes, where the 150 of the preset take
/// seconds.
pub const MAX_SBO_BUDGET: usize = 300;

/// Work limit of an optimisation, in idler periods: the work estimate `budget × algorithms ×
/// cases × n (n − 1) × (run.transient_periods + run.record_periods)` (every true evaluation
/// simulates each of the n − 1 rattling idlers in each of the n working speeds of an n-stage
/// gearbox, in each of the envelope's cases (1 without an envelope), an upper bound since
/// identical idler runs are computed once) may not exceed it. At about 10 µs per idler period
/// natively, 10⁸ idler periods is about a quarter of an hour.
pub const MAX_OPTIMIZATION_WORK: u64 = 100_000_000;

/// The budgets an optimisation accepts, given its gearbox, its variables and its algorithms,
/// and why (docs/formats.md, "Optimisation").
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BudgetLimits {
    /// Smallest budget, true evaluations per algorithm.
    pub lower: usize,
    /// Largest budget, true evaluations per algorithm (below `lower` when none fits).
    pub upper: usize,
    /// Idler periods simulated per true evaluation of every algorithm together (the work
    /// estimate is this times the budget).
    pub work_per_evaluation: u64,
    /// The work limit, idler periods ([`MAX_OPTIMIZATION_WORK`]).
    pub work_limit: u64,
    /// Why `lower` is above 10, in words (`None`: it is not).
    pub lower_reason: Option<String>,
    /// Why `upper` is below 100 000, in words (`None`: it is not).
    pub upper_reason: Option<String>,
}

impl BudgetLimits {
    /// The limits for `base`, `d` variables, `algorithms`, the surrogate's
    /// `sbo.initial_points` (if given) and `cases` envelope cases (1 without an envelope).
    pub fn of(
        base: &Gearbox,
        d: usize,
        algorithms: &[Algorithm],
        initial_points: Option<usize>,
        cases: usize,
    ) -> Self {
        let (mut lower, mut upper) = (MIN_BUDGET, MAX_BUDGET);
        let (mut lower_reason, mut upper_reason) = (None, None);
        if algorithms.contains(&Algorithm::Sbo) {
            if initial_points.is_none() && 2 * (d + 3) > lower {
                lower = 2 * (d + 3);
                lower_reason = Some(format!(
                    "the Kriging loop's first d + 3 = {} points take at most half the budget",
                    d + 3
                ));
            }
            upper = MAX_SBO_BUDGET;
            upper_reason = Some(
                "the Kriging loop refits its model to every point so far at each step".to_string(),
            );
        }
        let n = base.speeds() as u64;
        let runs = (n * n.saturating_sub(1)).saturating_mul(cases.max(1) as u64);
        let periods = u64::from(base.run.transient_periods) + u64::from(base.run.record_periods);
        let per = (algorithms.len() as u64)
            .saturating_mul(runs)
            .saturating_mul(periods)
            .max(1);
        let work_upper = usize::try_from(MAX_OPTIMIZATION_WORK / per).unwrap_or(usize::MAX);
        if work_upper < upper {
            upper = work_upper;
            upper_reason = Some(format!(
                "the work limit of {MAX_OPTIMIZATION_WORK} idler periods, budget × {} \
                 algorithm(s) × {runs} idler runs (speeds × idlers × envelope cases) × {periods} \
                 periods",
                algorithms.len()
            ));
        }
        Self {
            lower,
            upper,
            work_per_evaluation: per,
            work_limit: MAX_OPTIMIZATION_WORK,
            lower_reason,
            upper_reason,
        }
    }

    /// Checks `budget`; the error names `budget`, the range and the reason for the bound it
    /// crosses.
    pub fn check(&self, budget: usize) -> Result<(), ParamError> {
        if (self.lower..=self.upper).contains(&budget) {
            return Ok(());
        }
        let (lo, hi) = (self.lower, self.upper);
        let below = self
            .lower_reason
            .as_ref()
            .map(|r| format!("at least {lo}: {r}"));
        let above = self
            .upper_reason
            .as_ref()
            .map(|r| format!("at most {hi}: {r}"));
        let why = if lo > hi {
            [below, above]
                .into_iter()
                .flatten()
                .collect::<Vec<_>>()
                .join("; ")
                + "; no budget is both: choose fewer variables, algorithms or run periods"
        } else if budget < lo {
            below.unwrap_or_default()
        } else {
            above.unwrap_or_default()
        };
        Err(ParamError::OutOfRange {
            field: "budget".into(),
            value: budget as f64,
            allowed: Allowed::words(format!("a whole number from {lo} to {hi} ({why})"))
                .with_lower(lo as f64, true, "")
                .with_upper(hi as f64, true, "")
                .whole_number(),
        })
    }
}

/// A validated optimisation.
#[derive(Debug, Clone, PartialEq)]
pub struct Optimization {
    /// The base gearbox (the initial design).
    pub(crate) base: Gearbox,
    /// The variables.
    pub(crate) variables: Vec<Parameter>,
    /// Their bounds.
    pub(crate) bounds: Bounds,
    /// Linear constraints: coefficient per variable, and the bound.
    pub(crate) constraints: Vec<(Vec<f64>, f64)>,
    /// The constraints' names (`constraints[i]` unless named).
    pub(crate) constraint_names: Vec<String>,
    /// The operating envelope (empty: the gearbox as written is the only case).
    pub(crate) envelope: Vec<Case>,
    /// Named reference designs: name and design vector X.
    pub(crate) references: Vec<(String, Vec<f64>)>,
    /// The algorithms, in order.
    pub(crate) algorithms: Vec<Algorithm>,
    /// True evaluations per algorithm.
    pub(crate) budget: usize,
    /// Seed.
    pub(crate) seed: u64,
    /// Seeds of the comparison (`seed, seed + 1, …`).
    pub(crate) seeds: usize,
    /// Surrogate settings: initial points, infill, tolerance (dB).
    pub(crate) sbo: (Option<usize>, Infill, f64),
    /// Surrogate model settings: stopping fraction, correlation, nugget.
    pub(crate) sbo_options: crate::optim::sbo::SboOptions,
    /// The document's notes.
    pub(crate) notes: Option<String>,
}

impl Optimization {
    /// The base gearbox (the initial design).
    pub fn base(&self) -> &Gearbox {
        &self.base
    }

    /// The variables.
    pub fn variables(&self) -> &[Parameter] {
        &self.variables
    }

    /// Their bounds.
    pub fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    /// Linear constraints: coefficient per variable, and the bound.
    pub fn constraints(&self) -> &[(Vec<f64>, f64)] {
        &self.constraints
    }

    /// The constraints' names, in order.
    pub fn constraint_names(&self) -> &[String] {
        &self.constraint_names
    }

    /// The operating envelope (empty: the gearbox as written is the only case).
    pub fn envelope(&self) -> &[Case] {
        &self.envelope
    }

    /// Named reference designs: name and design vector X (SI, in the order of the variables).
    pub fn references(&self) -> &[(String, Vec<f64>)] {
        &self.references
    }

    /// The active bounds and every constraint's slack at design `x`.
    pub fn active_at(&self, x: &[f64]) -> ActiveSet {
        let names: Vec<String> = self.variables.iter().map(|p| p.path()).collect();
        active_set(
            &self.bounds,
            &names,
            &self.constraints,
            &self.constraint_names,
            x,
        )
    }

    /// The algorithms, in order.
    pub fn algorithms(&self) -> &[Algorithm] {
        &self.algorithms
    }

    /// True evaluations per algorithm.
    pub fn budget(&self) -> usize {
        self.budget
    }

    /// Seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Seeds of the comparison, at least 1 ([`super::stats`]).
    pub fn seeds(&self) -> usize {
        self.seeds
    }

    /// The same optimisation with seed `seed` and one seed.
    pub fn with_seed(&self, seed: u64) -> Self {
        Self {
            seed,
            seeds: 1,
            ..self.clone()
        }
    }

    /// Surrogate settings: initial points, infill, tolerance (dB).
    pub fn sbo(&self) -> (Option<usize>, Infill, f64) {
        self.sbo
    }

    /// The document's notes.
    pub fn notes(&self) -> Option<&str> {
        self.notes.as_deref()
    }

    /// The budgets this optimisation's gearbox, variables and algorithms accept.
    pub fn budget_limits(&self) -> BudgetLimits {
        BudgetLimits::of(
            &self.base,
            self.variables.len(),
            &self.algorithms,
            self.sbo.0,
            self.envelope.len(),
        )
    }

    /// The work estimate, idler periods: the seeds times the budget times
    /// [`BudgetLimits::work_per_evaluation`] (at most [`MAX_OPTIMIZATION_WORK`]).
    pub fn work_estimate(&self) -> u64 {
        (self.budget as u64)
            .saturating_mul(self.budget_limits().work_per_evaluation)
            .saturating_mul(self.seeds as u64)
    }

    /// The settings every algorithm runs with ([`AlgorithmSettings::derive`]).
    pub fn settings(&self) -> AlgorithmSettings {
        let mut s =
            AlgorithmSettings::derive(self.budget, self.variables.len(), self.seed, self.sbo);
        s.sbo = s.sbo.options(&self.sbo_options);
        s
    }
}

impl OptimizeFile {
    /// Validates the document; errors name the field (`variables[1].upper`, ...).
    pub fn validate(&self) -> Result<Optimization, ParamError> {
        let base = self.base_gearbox()?;
        let (variables, bounds) = self.variables(&base)?;
        let constraints = self.constraints(&variables)?;
        let constraint_names = (self.constraints.iter().enumerate())
            .map(|(i, c)| {
                c.name
                    .clone()
                    .unwrap_or_else(|| format!("constraints[{i}]"))
            })
            .collect();
        let envelope = self.envelope()?;
        let references = self.references(&base, &variables)?;
        let algorithms = self.algorithms()?;
        let budget = whole(
            "budget",
            self.budget.unwrap_or(150.0),
            MIN_BUDGET as f64,
            MAX_BUDGET as f64,
        )? as usize;
        crate::doc::limits::check_optimization(
            &base,
            budget,
            algorithms.len(),
            envelope.len().max(1),
            references.len(),
        )?;
        let seed = whole("seed", self.seed.unwrap_or(1.0), 0.0, 9.0e15)? as u64;
        let sbo = self.sbo_settings(budget, variables.len())?;
        let sbo_options = crate::optim::sbo::SboOptions::from_file(&self.sbo)?;
        let limits = BudgetLimits::of(&base, variables.len(), &algorithms, sbo.0, envelope.len());
        limits.check(budget)?;
        let seeds = super::stats::validate_seeds(
            self.seeds,
            &base,
            budget,
            algorithms.len(),
            (envelope.len().max(1), references.len()),
            &limits,
        )?;
        Ok(Optimization {
            base,
            variables,
            bounds,
            constraints,
            constraint_names,
            envelope,
            references,
            algorithms,
            budget,
            seed,
            seeds,
            sbo,
            sbo_options,
            notes: self.notes.clone(),
        })
    }

    /// The base gearbox (inline or a preset), with the document's run overrides, validated.
    fn base_gearbox(&self) -> Result<Gearbox, ParamError> {
        let mut gfile: GearboxFile = match &self.gearbox {
            BaseGearbox::Inline(g) => (**g).clone(),
            BaseGearbox::Preset(name) => {
                let text = lookup(GEARBOX_PRESETS, name).ok_or_else(|| ParamError::OutOfRange {
                    field: "gearbox".into(),
                    value: f64::NAN,
                    allowed: "a gearbox object or a gearbox preset name (table2-gearbox)".into(),
                })?;
                parse_file(text)?
            }
        };
        if let Some(r) = &self.run {
            gfile.run.overlay(r);
        }
        gfile.validate()
    }

    /// The design variables (distinct, existing in `base`, bounds valid and ordered).
    fn variables(&self, base: &Gearbox) -> Result<(Vec<Parameter>, Bounds), ParamError> {
        if self.variables.is_empty() {
            return Err(ParamError::Missing {
                field: "variables".into(),
                reason: " (at least one design variable)".into(),
            });
        }
        let mut variables = Vec::new();
        let (mut lower, mut upper) = (Vec::new(), Vec::new());
        for (i, v) in self.variables.iter().enumerate() {
            let p = Parameter::parse_gearbox(&v.parameter, &format!("variables[{i}].parameter"))?;
            if variables.contains(&p) {
                return Err(ParamError::Conflict {
                    first: format!("variables[{i}].parameter"),
                    second: format!("an earlier variable ({})", p.path()),
                });
            }
            p.check(base, v.lower, &format!("variables[{i}].lower"))?;
            p.check(base, v.upper, &format!("variables[{i}].upper"))?;
            if v.lower >= v.upper {
                return Err(ParamError::OutOfRange {
                    field: format!("variables[{i}].upper"),
                    value: v.upper,
                    allowed: crate::error::Allowed::words(format!(
                        "greater than variables[{i}].lower ({})",
                        v.lower
                    ))
                    .with_lower(v.lower, false, p.unit())
                    .relative_to(format!("variables[{i}].lower")),
                });
            }
            variables.push(p);
            lower.push(v.lower);
            upper.push(v.upper);
        }
        Ok((variables, Bounds::new(lower, upper)?))
    }

    /// The linear constraints as a coefficient per variable and the bound.
    fn constraints(&self, variables: &[Parameter]) -> Result<Vec<(Vec<f64>, f64)>, ParamError> {
        let mut constraints = Vec::new();
        for (c, con) in self.constraints.iter().enumerate() {
            crate::error::finite(&format!("constraints[{c}].at_most"), con.at_most)?;
            let mut coef = vec![0.0; variables.len()];
            for (t, term) in con.terms.iter().enumerate() {
                let f = format!("constraints[{c}].terms[{t}].parameter");
                let p = Parameter::parse_gearbox(&term.parameter, &f)?;
                let k = variables.iter().position(|v| *v == p).ok_or_else(|| {
                    ParamError::OutOfRange {
                        field: f.clone(),
                        value: f64::NAN,
                        allowed: "one of the design variables".into(),
                    }
                })?;
                coef[k] += crate::error::finite(
                    &format!("constraints[{c}].terms[{t}].coefficient"),
                    term.coefficient,
                )?;
            }
            constraints.push((coef, con.at_most));
        }
        Ok(constraints)
    }

    /// The envelope's cases: names distinct and not empty, scales 0 … 10.
    fn envelope(&self) -> Result<Vec<Case>, ParamError> {
        let mut cases: Vec<Case> = Vec::new();
        for (i, c) in self.envelope.iter().enumerate() {
            if c.name.trim().is_empty() {
                return Err(ParamError::Missing {
                    field: format!("envelope[{i}].name"),
                    reason: " (a case needs a name for the results)".into(),
                });
            }
            if let Some(j) = cases.iter().position(|k| k.name == c.name) {
                return Err(ParamError::Conflict {
                    first: format!("envelope[{j}].name"),
                    second: format!("envelope[{i}].name"),
                });
            }
            let scale = |what: &str, v: Option<f64>| {
                let f = format!("envelope[{i}].{what}");
                crate::error::in_range(&f, v.unwrap_or(1.0), 0.0, MAX_CASE_SCALE, "")
            };
            cases.push(Case {
                name: c.name.clone(),
                excitation_scale: scale("excitation_scale", c.excitation_scale)?,
                drag_scale: scale("drag_scale", c.drag_scale)?,
            });
        }
        Ok(cases)
    }

    /// The reference designs: each value names a design variable and obeys the model's rule
    /// for its quantity (it may lie outside the variable's bounds); the others keep the
    /// gearbox's values.
    fn references(
        &self,
        base: &Gearbox,
        variables: &[Parameter],
    ) -> Result<Vec<(String, Vec<f64>)>, ParamError> {
        let x0: Vec<f64> = variables.iter().map(|p| p.get_gearbox(base)).collect();
        let mut out: Vec<(String, Vec<f64>)> = Vec::new();
        for (r, rf) in self.reference.iter().enumerate() {
            if let Some(j) = out.iter().position(|(n, _)| *n == rf.name) {
                return Err(ParamError::Conflict {
                    first: format!("reference[{j}].name"),
                    second: format!("reference[{r}].name"),
                });
            }
            let mut x = x0.clone();
            let mut set: Vec<usize> = Vec::new();
            for (t, rv) in rf.values.iter().enumerate() {
                let f = format!("reference[{r}].values[{t}].parameter");
                let p = Parameter::parse_gearbox(&rv.parameter, &f)?;
                let k = variables.iter().position(|q| *q == p).ok_or_else(|| {
                    ParamError::OutOfRange {
                        field: f.clone(),
                        value: f64::NAN,
                        allowed: "one of the design variables".into(),
                    }
                })?;
                if set.contains(&k) {
                    return Err(ParamError::Conflict {
                        first: format!("an earlier value of reference[{r}] ({})", p.path()),
                        second: f,
                    });
                }
                set.push(k);
                p.check(base, rv.value, &format!("reference[{r}].values[{t}].value"))?;
                x[k] = rv.value;
            }
            out.push((rf.name.clone(), x));
        }
        Ok(out)
    }

    /// The algorithms to run (default all four, in the order DE, SA, GA, SBO).
    fn algorithms(&self) -> Result<Vec<Algorithm>, ParamError> {
        let Some(list) = &self.algorithms else {
            return Ok(vec![
                Algorithm::De,
                Algorithm::Sa,
                Algorithm::Ga,
                Algorithm::Sbo,
            ]);
        };
        list.iter()
            .enumerate()
            .map(|(i, a)| match a.as_str() {
                "de" => Ok(Algorithm::De),
                "sa" => Ok(Algorithm::Sa),
                "ga" => Ok(Algorithm::Ga),
                "sbo" => Ok(Algorithm::Sbo),
                _ => Err(ParamError::OutOfRange {
                    field: format!("algorithms[{i}]"),
                    value: f64::NAN,
                    allowed: format!("de, sa, ga or sbo (got `{a}`)").into(),
                }),
            })
            .collect()
    }

    /// The surrogate loop's initial points (d + 3 … budget − 1 for `d` variables), infill and
    /// tolerance (dB) for a `budget`.
    fn sbo_settings(
        &self,
        budget: usize,
        d: usize,
    ) -> Result<(Option<usize>, Infill, f64), ParamError> {
        let initial = match self.sbo.initial_points {
            Some(n) => {
                let (lo, hi) = ((d + 3) as f64, (budget - 1) as f64);
                if n.fract() != 0.0 || !(lo..=hi).contains(&n) {
                    crate::error::finite("sbo.initial_points", n)?;
                    return Err(ParamError::OutOfRange {
                        field: "sbo.initial_points".into(),
                        value: n,
                        allowed: Allowed::words(format!(
                            "a whole number from d + 3 = {lo} (d = {d} variables) to budget − 1 \
                             = {hi}"
                        ))
                        .with_lower(lo, true, "")
                        .with_upper(hi, true, "")
                        .whole_number(),
                    });
                }
                Some(n as usize)
            }
            None => None,
        };
        let infill = match self.sbo.infill.as_deref() {
            None | Some("expected_improvement") => Infill::ExpectedImprovement,
            Some("mean") => Infill::Mean,
            Some(other) => {
                return Err(ParamError::OutOfRange {
                    field: "sbo.infill".into(),
                    value: f64::NAN,
                    allowed: format!("expected_improvement or mean (got `{other}`)").into(),
                })
            }
        };
        let tol = crate::error::non_negative(
            "sbo.tolerance_db",
            self.sbo.tolerance_db.unwrap_or(0.01),
            "dB",
        )?;
        Ok((initial, infill, tol))
    }
}

/// Largest factor of an envelope case on the excitation or the drag: a case is the same
/// gearbox in another operating state (oil temperature, load), not another gearbox.
pub const MAX_CASE_SCALE: f64 = 10.0;

/// One validated operating case of the envelope.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Case {
    /// The case's name.
    pub name: String,
    /// Factor on every harmonic amplitude of the input-shaft excitation, –.
    pub excitation_scale: f64,
    /// Factor on every stage's drag force in every speed, –.
    pub drag_scale: f64,
}

impl Case {
    /// Gearbox `g` in this case: every harmonic amplitude and every drag force scaled.
    pub fn apply(&self, g: &Gearbox) -> Gearbox {
        let mut g = g.clone();
        for h in &mut g.excitation.harmonics {
            h.amplitude *= self.excitation_scale;
        }
        for st in &mut g.stages {
            st.drag_by_speed
                .iter_mut()
                .for_each(|d| *d *= self.drag_scale);
        }
        g
    }
}

/// The gearbox evaluated in every case of `opt`'s envelope (once, as written, without one).
pub fn evaluate_envelope<'o>(
    opt: &'o Optimization,
    g: &Gearbox,
) -> Result<Vec<(Option<&'o Case>, GearboxNoise)>, Error> {
    if opt.envelope.is_empty() {
        return Ok(vec![(None, evaluate(g)?)]);
    }
    opt.envelope
        .iter()
        .map(|c| Ok((Some(c), evaluate(&c.apply(g))?)))
        .collect()
}

/// Whether an error of one design's evaluation is local to that design (scored as failed):
/// an idler run that spent its event budget, or a run the model refuses at that design.
fn local_to_design(e: &Error) -> bool {
    matches!(
        e,
        Error::Solver(SolverError::EventBudgetExceeded { .. }) | Error::Param(_)
    )
}

/// A design whose evaluation failed: it is scored as failed (infeasible) and the run goes on.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignFailure {
    /// The design vector X, SI.
    pub design: Vec<f64>,
    /// Why, as data (kind, message, the field it names: `run.max_events`, ...).
    pub error: ErrorDetail,
}

/// The gearbox design problem: `Y_r(X)` (dB), the worst total over the speeds and the
/// envelope's cases, with the linear constraints. It records every design whose evaluation
/// failed ([`GearboxDesign::failures`]).
pub struct GearboxDesign<'a> {
    opt: &'a Optimization,
    failures: Mutex<Vec<DesignFailure>>,
}

impl<'a> GearboxDesign<'a> {
    /// The problem of an optimisation (progress and cancel go to the run's executor).
    pub fn new(opt: &'a Optimization) -> Self {
        Self {
            opt,
            failures: Mutex::new(Vec::new()),
        }
    }

    /// The gearbox at design `x`.
    pub fn gearbox_at(&self, x: &[f64]) -> Gearbox {
        let mut g = self.opt.base.clone();
        for (p, &v) in self.opt.variables.iter().zip(x) {
            p.set_gearbox(&mut g, v);
        }
        g
    }

    /// The designs whose evaluation failed so far, in order.
    pub fn failures(&self) -> Vec<DesignFailure> {
        self.failures
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .clone()
    }
}

impl Problem for GearboxDesign<'_> {
    fn bounds(&self) -> &Bounds {
        &self.opt.bounds
    }

    fn objective(&self, x: &[f64]) -> crate::Result<f64> {
        let cases = evaluate_envelope(self.opt, &self.gearbox_at(x))?;
        Ok(cases
            .iter()
            .map(|(_, r)| r.worst_db)
            .fold(f64::NEG_INFINITY, f64::max))
    }

    /// A population's designs over all cores (each design's idler runs too), in order.
    fn objectives(&self, xs: &[Vec<f64>]) -> Vec<crate::Result<f64>> {
        crate::par::map_all(xs, |x| self.objective(x))
    }

    fn tolerates(&self, error: &Error) -> bool {
        local_to_design(error)
    }

    fn failed(&self, x: &[f64], error: &Error) {
        self.failures
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .push(DesignFailure {
                design: x.to_vec(),
                error: error.detail(),
            });
    }

    fn constraints(&self, x: &[f64]) -> crate::Result<Vec<f64>> {
        Ok(self
            .opt
            .constraints
            .iter()
            .map(|(c, b)| c.iter().zip(x).map(|(c, x)| c * x).sum::<f64>() - b)
            .collect())
    }
}

/// One envelope case's result at a design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseTotals {
    /// The case's name.
    pub name: String,
    /// Its factor on the excitation amplitudes, –.
    pub excitation_scale: f64,
    /// Its factor on the drag forces, –.
    pub drag_scale: f64,
    /// The worst total over the speeds in this case, dB.
    pub worst_db: f64,
    /// The working speed of that total, 1-based.
    pub worst_speed: usize,
    /// Per working speed totals in this case, dB.
    pub totals_db: Vec<f64>,
}

/// A design with its gearbox result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Design {
    /// The design vector X, SI, in the order of the variables.
    pub x: Vec<f64>,
    /// The worst case Y_r over the speeds and the envelope's cases, dB.
    pub worst_db: f64,
    /// Per working speed totals of the case that sets Y_r, dB.
    pub totals_db: Vec<f64>,
    /// Constraint violation (0 when feasible).
    pub violation: f64,
    /// Per envelope case, in the document's order (absent without an envelope).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub cases: Vec<CaseTotals>,
    /// The name of the case that sets Y_r (absent without an envelope).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub worst_case: Option<String>,
    /// The bounds the design sits on and every constraint's slack there.
    pub active: ActiveSet,
}

impl Design {
    /// Evaluates design `x` of `opt` in every envelope case.
    pub fn evaluate(opt: &Optimization, x: Vec<f64>) -> Result<Self, Error> {
        let g = GearboxDesign::new(opt).gearbox_at(&x);
        let results = evaluate_envelope(opt, &g)?;
        let worst = (0..results.len())
            .reduce(|a, b| {
                if results[b].1.worst_db > results[a].1.worst_db {
                    b
                } else {
                    a
                }
            })
            .unwrap_or(0);
        let totals = |r: &GearboxNoise| r.speeds.iter().map(|s| s.total_db).collect::<Vec<_>>();
        let cases = results
            .iter()
            .filter_map(|(c, r)| {
                c.map(|c| CaseTotals {
                    name: c.name.clone(),
                    excitation_scale: c.excitation_scale,
                    drag_scale: c.drag_scale,
                    worst_db: r.worst_db,
                    worst_speed: r.worst_speed,
                    totals_db: totals(r),
                })
            })
            .collect();
        Ok(Self {
            worst_db: results[worst].1.worst_db,
            totals_db: totals(&results[worst].1),
            violation: violation_of(opt, &x),
            cases,
            worst_case: results[worst].0.map(|c| c.name.clone()),
            active: opt.active_at(&x),
            x,
        })
    }
}

/// A named reference design, evaluated beside the optimisers' best.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReferenceDesign {
    /// The design's name.
    pub name: String,
    /// Its result; absent when its evaluation failed.
    #[serde(flatten)]
    pub design: Option<Design>,
    /// Why its evaluation failed (absent when it did not).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<ErrorDetail>,
}

/// One algorithm's run that ended by a stopping criterion or a cancel.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AlgorithmRun {
    /// The algorithm.
    pub algorithm: Algorithm,
    /// The best design found, re-evaluated with its per-speed and per-case totals and its
    /// active set.
    pub best: Design,
    /// True evaluations used.
    pub evaluations: usize,
    /// How many of them failed (scored as failed designs, the run went on).
    pub failed_evaluations: usize,
    /// The designs whose evaluation failed, with why.
    pub failures: Vec<DesignFailure>,
    /// Why it stopped.
    pub termination: TerminationReason,
    /// Best Y_r (dB) against iterations and evaluations.
    pub history: History,
    /// The surrogate loop's steps (prediction against truth), for `sbo` only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sbo_steps: Option<Vec<SboStep>>,
    /// The surrogate loop's initial design with its true responses, for `sbo` only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sbo_initial: Option<Vec<Evaluation>>,
    /// The surrogate loop's last model (length scales, nugget, LOO, largest EI, threshold), for
    /// `sbo` only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sbo_fit: Option<crate::optim::sbo::SboFit>,
}

/// One algorithm's run that failed: every design it evaluated failed (an idler run spent its
/// event budget at each), or the algorithm itself failed (a Kriging fit), so it has no best
/// design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FailedRun {
    /// The algorithm.
    pub algorithm: Algorithm,
    /// True evaluations made before the failure.
    pub evaluations: usize,
    /// How many of them failed.
    pub failed_evaluations: usize,
    /// The designs whose evaluation failed, with why.
    pub failures: Vec<DesignFailure>,
    /// The error as data: kind, message, the field it names (`run.max_events`, ...).
    pub error: ErrorDetail,
}

/// How an algorithm's run ended: its `status` in the output (`"done"`, `"cancelled"` or
/// `"failed"`), with the run or the error.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum AlgorithmResult {
    /// It stopped by one of its criteria (budget, iterations, tolerance, ...).
    Done(AlgorithmRun),
    /// A progress callback cancelled it: the run so far (termination `Cancelled`).
    Cancelled(AlgorithmRun),
    /// It failed: the error, and no best design.
    Failed(FailedRun),
}

impl AlgorithmResult {
    /// The algorithm.
    pub fn algorithm(&self) -> Algorithm {
        match self {
            AlgorithmResult::Done(r) | AlgorithmResult::Cancelled(r) => r.algorithm,
            AlgorithmResult::Failed(f) => f.algorithm,
        }
    }
    /// The run, unless it failed.
    pub fn run(&self) -> Option<&AlgorithmRun> {
        match self {
            AlgorithmResult::Done(r) | AlgorithmResult::Cancelled(r) => Some(r),
            AlgorithmResult::Failed(_) => None,
        }
    }
    /// The failure, if it failed.
    pub fn failure(&self) -> Option<&FailedRun> {
        match self {
            AlgorithmResult::Failed(f) => Some(f),
            _ => None,
        }
    }
    /// Whether a progress callback cancelled it.
    pub fn cancelled(&self) -> bool {
        matches!(self, AlgorithmResult::Cancelled(_))
    }
    /// True evaluations made.
    pub fn evaluations(&self) -> usize {
        match self {
            AlgorithmResult::Done(r) | AlgorithmResult::Cancelled(r) => r.evaluations,
            AlgorithmResult::Failed(f) => f.evaluations,
        }
    }
}

/// The comparison's result: the initial design and every algorithm's best.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OptimizationResult {
    /// Paths of the design variables, in order.
    pub variables: Vec<String>,
    /// Their SI units.
    pub units: Vec<&'static str>,
    /// The gearbox's own values (the initial design) and its totals.
    pub initial: Design,
    /// The document's reference designs, evaluated the same way, in order.
    pub references: Vec<ReferenceDesign>,
    /// Every algorithm's result, in the order asked: done, cancelled or failed.
    pub runs: Vec<AlgorithmResult>,
    /// The noise floor under every design, dB: `L_basic + 10 lg(n − 1)`, the total of a speed
    /// whose n − 1 rattling idlers never impact, so no design's Y_r can be lower.
    pub floor_db: f64,
}

impl OptimizationResult {
    /// The result of `opt`'s comparison from its initial design and its algorithms' `runs`:
    /// the variables and units, the reference designs (evaluated here) and the noise floor.
    pub fn of(opt: &Optimization, initial: Design, runs: Vec<AlgorithmResult>) -> Self {
        Self {
            variables: opt.variables.iter().map(|p| p.path()).collect(),
            units: opt.variables.iter().map(|p| p.unit()).collect(),
            initial,
            references: reference_designs(opt),
            runs,
            floor_db: floor_of(opt),
        }
    }
}

/// The noise floor of an optimisation's gearbox, dB ([`OptimizationResult::floor_db`]).
pub fn floor_of(opt: &Optimization) -> f64 {
    crate::noise::gearbox::floor_db(
        opt.base.l_basic(),
        opt.base.stages().len().saturating_sub(1),
    )
}

/// The constraint violation `Σ max(0, G_k(x))` of design `x`.
fn violation_of(opt: &Optimization, x: &[f64]) -> f64 {
    opt.constraints
        .iter()
        .map(|(c, b)| (c.iter().zip(x).map(|(c, x)| c * x).sum::<f64>() - b).max(0.0))
        .sum()
}

/// The initial design: the base gearbox's own values of the variables, with its totals.
pub fn initial_design(opt: &Optimization) -> Result<Design, Error> {
    let x0: Vec<f64> = opt
        .variables
        .iter()
        .map(|p| p.get_gearbox(&opt.base))
        .collect();
    Design::evaluate(opt, x0)
}

/// The document's reference designs, each evaluated like the best (a failed evaluation gives
/// its error, not an error of the comparison).
pub fn reference_designs(opt: &Optimization) -> Vec<ReferenceDesign> {
    opt.references
        .iter()
        .map(|(name, x)| match Design::evaluate(opt, x.clone()) {
            Ok(d) => ReferenceDesign {
                name: name.clone(),
                design: Some(d),
                error: None,
            },
            Err(e) => ReferenceDesign {
                name: name.clone(),
                design: None,
                error: Some(e.detail()),
            },
        })
        .collect()
}

/// Runs algorithm `index` of `opt.algorithms` (0-based) alone, with the budget and the
/// settings of [`Optimization::settings`]; `progress(evaluations)` after every true evaluation
/// (false cancels: the result is [`AlgorithmResult::Cancelled`] with its history and best design
/// so far). A failed evaluation gives [`AlgorithmResult::Failed`] with the error; only an index
/// outside the document's algorithms is an error. The same run as the one [`run_comparison`]
/// makes for that index.
pub fn run_algorithm(
    opt: &Optimization,
    index: usize,
    progress: &mut dyn FnMut(usize) -> bool,
) -> Result<AlgorithmResult, ParamError> {
    let alg = *opt
        .algorithms
        .get(index)
        .ok_or_else(|| ParamError::OutOfRange {
            field: "algorithm".into(),
            value: index as f64,
            allowed: Allowed::words(format!(
                "a whole number from 0 to {} (an index of the document's algorithms)",
                opt.algorithms.len().saturating_sub(1)
            ))
            .with_lower(0.0, true, "")
            .with_upper(opt.algorithms.len().saturating_sub(1) as f64, true, "")
            .whole_number(),
        })?;
    let mut made = 0;
    let mut tick = |n: usize| {
        made = n;
        progress(n)
    };
    let problem = GearboxDesign::new(opt);
    let result = try_run(opt, &problem, alg, &mut tick);
    let failures = problem.failures();
    Ok(match result {
        Ok(run) if run.termination == TerminationReason::Cancelled => {
            AlgorithmResult::Cancelled(run)
        }
        Ok(run) => AlgorithmResult::Done(run),
        Err(e) => AlgorithmResult::Failed(FailedRun {
            algorithm: alg,
            evaluations: made,
            failed_evaluations: failures.len(),
            failures,
            error: e.detail(),
        }),
    })
}

/// One algorithm's run on the gearbox design problem, its best design re-evaluated (an error
/// when every design failed: the best is then a failed one, and its error is the answer).
fn try_run(
    opt: &Optimization,
    problem: &GearboxDesign<'_>,
    alg: Algorithm,
    progress: &mut dyn FnMut(usize) -> bool,
) -> Result<AlgorithmRun, Error> {
    let run = opt.settings().run(alg, problem, progress)?;
    let r = run.result;
    let best = Design::evaluate(opt, r.best.x.clone())?;
    let failures = problem.failures();
    Ok(AlgorithmRun {
        algorithm: alg,
        best,
        evaluations: r.evaluations,
        failed_evaluations: failures.len(),
        failures,
        termination: r.termination,
        history: r.history,
        sbo_steps: run.sbo_steps,
        sbo_initial: run.sbo_initial,
        sbo_fit: run.sbo_fit,
    })
}

/// Runs every algorithm of `opt` with its budget; `progress(algorithm index, evaluations)`
/// after every true evaluation (false cancels). A failed algorithm is reported as
/// [`AlgorithmResult::Failed`] and the next one runs. A cancel ends the comparison with the
/// cancelled run last ([`AlgorithmResult::Cancelled`], its history and best so far); the later
/// algorithms do not run. Only a failure of the initial design's evaluation is an error.
pub fn run_comparison(
    opt: &Optimization,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<OptimizationResult, Error> {
    let initial = initial_design(opt)?;
    let mut runs = Vec::new();
    for a in 0..opt.algorithms.len() {
        let mut tick = |n: usize| progress(a, n);
        let run = run_algorithm(opt, a, &mut tick)?;
        let cancelled = run.cancelled();
        runs.push(run);
        if cancelled {
            break;
        }
    }
    Ok(OptimizationResult::of(opt, initial, runs))
}
