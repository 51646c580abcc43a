//! The gearbox design problem (paper section 4.2, docs/model.md section 5): minimise the worst-case
//! rattle noise `Y_r` over a chosen subset of the gearbox's scalar parameters (masses,
//! backlashes, drags, restitutions of any stage, the excitation's amplitudes), each within
//! bounds, optionally under linear inequality constraints `Σ c_i X_i ≤ b`; and the comparison of
//! differential evolution, simulated annealing, a genetic algorithm and the surrogate-based loop
//! on it with one budget of true evaluations each (paper Fig. 17).

use super::de::DifferentialEvolution;
use super::executor::Progress;
use super::ga::GeneticAlgorithm;
use super::problem::{
    Bounds, Evaluation, History, OptimResult, Problem, Stopping, TerminationReason,
};
use super::sa::SimulatedAnnealing;
use super::sbo::{Infill, SboResult, SboStep, SurrogateOptimizer, Tolerance};
use crate::doc::gearbox::GearboxFile;
use crate::doc::parse_file;
use crate::doc::presets::{lookup, GEARBOX_PRESETS};
use crate::error::{whole, Error, ParamError, SolverError};
use crate::model::gearbox::Gearbox;
use crate::noise::gearbox::{evaluate, GearboxNoise};
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;
use serde::Serialize;

pub use crate::doc::presets::OPTIMIZE_PRESETS;

pub use crate::doc::optimize::{
    BaseGearbox, ConstraintFile, OptimizeFile, Parameter, SboFile, TermFile, VariableFile,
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
    /// The algorithms, in order.
    pub(crate) algorithms: Vec<Algorithm>,
    /// True evaluations per algorithm.
    pub(crate) budget: usize,
    /// Seed.
    pub(crate) seed: u64,
    /// Surrogate settings: initial points, infill, tolerance (dB).
    pub(crate) sbo: (Option<usize>, Infill, f64),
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

    /// Surrogate settings: initial points, infill, tolerance (dB).
    pub fn sbo(&self) -> (Option<usize>, Infill, f64) {
        self.sbo
    }

    /// The document's notes.
    pub fn notes(&self) -> Option<&str> {
        self.notes.as_deref()
    }
}

impl OptimizeFile {
    /// Validates the document; errors name the field (`variables[1].upper`, ...).
    pub fn validate(&self) -> Result<Optimization, ParamError> {
        let base = self.base_gearbox()?;
        let (variables, bounds) = self.variables(&base)?;
        let constraints = self.constraints(&variables)?;
        let algorithms = self.algorithms()?;
        let budget = whole("budget", self.budget.unwrap_or(150.0), 10.0, 100_000.0)? as usize;
        crate::doc::limits::check_optimization(&base, budget, algorithms.len())?;
        let seed = whole("seed", self.seed.unwrap_or(1.0), 0.0, 9.0e15)? as u64;
        Ok(Optimization {
            base,
            variables,
            bounds,
            constraints,
            algorithms,
            budget,
            seed,
            sbo: self.sbo_settings(budget)?,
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

    /// The surrogate loop's initial points, infill and tolerance (dB) for a `budget`.
    fn sbo_settings(&self, budget: usize) -> Result<(Option<usize>, Infill, f64), ParamError> {
        let initial = match self.sbo.initial_points {
            Some(n) => Some(whole("sbo.initial_points", n, 3.0, (budget - 1) as f64)? as usize),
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

/// The gearbox design problem: `Y_r(X)` (dB) with the linear constraints.
pub struct GearboxDesign<'a> {
    opt: &'a Optimization,
}

impl<'a> GearboxDesign<'a> {
    /// The problem of an optimisation (progress and cancel go to the run's executor).
    pub fn new(opt: &'a Optimization) -> Self {
        Self { opt }
    }

    /// The gearbox at design `x`.
    pub fn gearbox_at(&self, x: &[f64]) -> Gearbox {
        let mut g = self.opt.base.clone();
        for (p, &v) in self.opt.variables.iter().zip(x) {
            p.set_gearbox(&mut g, v);
        }
        g
    }
}

impl Problem for GearboxDesign<'_> {
    fn bounds(&self) -> &Bounds {
        &self.opt.bounds
    }

    fn objective(&self, x: &[f64]) -> crate::Result<f64> {
        Ok(evaluate(&self.gearbox_at(x))?.worst_db)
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

/// A design with its gearbox result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Design {
    /// The design vector X, SI, in the order of the variables.
    pub x: Vec<f64>,
    /// The worst case Y_r, dB.
    pub worst_db: f64,
    /// Per working speed totals, dB.
    pub totals_db: Vec<f64>,
    /// Constraint violation (0 when feasible).
    pub violation: f64,
}

impl Design {
    fn of(x: Vec<f64>, r: &GearboxNoise, violation: f64) -> Self {
        Self {
            x,
            worst_db: r.worst_db,
            totals_db: r.speeds.iter().map(|s| s.total_db).collect(),
            violation,
        }
    }
}

/// One algorithm's run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AlgorithmRun {
    /// The algorithm.
    pub algorithm: Algorithm,
    /// The best design found, re-evaluated with its per-speed totals.
    pub best: Design,
    /// True evaluations used.
    pub evaluations: usize,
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
    /// Every algorithm's run, in the order asked.
    pub runs: Vec<AlgorithmRun>,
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
    let v = violation_of(opt, &x0);
    Ok(Design::of(x0, &evaluate(&opt.base)?, v))
}

/// Runs algorithm `index` of `opt.algorithms` (0-based) alone, with the budget;
/// `progress(evaluations)` after every true evaluation (false cancels: the run ends with
/// [`TerminationReason::Cancelled`], its history and best design so far). The same run as
/// the one [`run_comparison`] makes for that index.
pub fn run_algorithm(
    opt: &Optimization,
    index: usize,
    progress: &mut dyn FnMut(usize) -> bool,
) -> Result<AlgorithmRun, Error> {
    let alg = *opt
        .algorithms
        .get(index)
        .ok_or_else(|| ParamError::OutOfRange {
            field: "algorithm".into(),
            value: index as f64,
            allowed: crate::error::Allowed::words(format!(
                "an index from 0 to {} of the document's algorithms",
                opt.algorithms.len().saturating_sub(1)
            ))
            .with_lower(0.0, true, "")
            .with_upper(opt.algorithms.len().saturating_sub(1) as f64, true, "")
            .whole_number(),
        })?;
    let d = opt.variables.len();
    let stop = Stopping {
        max_evaluations: opt.budget,
        max_iterations: opt.budget,
        ..Stopping::default()
    };
    let problem = GearboxDesign::new(opt);
    let mut rng = Pcg64Mcg::seed_from_u64(opt.seed);
    let mut watch = Progress(progress);
    let pop = (4 * d).clamp(8, 20).min(opt.budget / 4).max(4);
    let (r, steps, init) = match alg {
        Algorithm::De => {
            let de = DifferentialEvolution::new().population(pop).stopping(stop);
            let r = de.executor(&problem, &mut rng)?.observe(&mut watch).run()?;
            (r.result, None, None)
        }
        Algorithm::Sa => {
            let sa = SimulatedAnnealing::new().stopping(stop);
            let r = sa.executor(&problem, &mut rng)?.observe(&mut watch).run()?;
            (r.result, None, None)
        }
        Algorithm::Ga => {
            let ga = GeneticAlgorithm::new().population(pop).stopping(stop);
            let r = ga.executor(&problem, &mut rng)?.observe(&mut watch).run()?;
            (r.result, None, None)
        }
        Algorithm::Sbo => {
            let (n0, infill, tol) = opt.sbo;
            let n0 = n0.unwrap_or((10 * d).max(d + 3).min(opt.budget / 2));
            let sbo = SurrogateOptimizer::new()
                .initial_points(Some(n0))
                .max_evaluations(opt.budget)
                .infill(infill)
                .tolerance(Tolerance::Absolute(tol))
                .seed(opt.seed);
            let r = SboResult::from(sbo.executor(&problem)?.observe(&mut watch).run()?);
            let result = OptimResult {
                best: r.best,
                evaluations: r.evaluations,
                iterations: r.history.points.last().map_or(0, |p| p.iteration),
                termination: r.termination,
                history: r.history,
            };
            (result, Some(r.steps), Some(r.initial))
        }
    };
    let g = problem.gearbox_at(&r.best.x);
    let best = Design::of(r.best.x.clone(), &evaluate(&g)?, r.best.violation);
    Ok(AlgorithmRun {
        algorithm: alg,
        best,
        evaluations: r.evaluations,
        termination: r.termination,
        history: r.history,
        sbo_steps: steps,
        sbo_initial: init,
    })
}

/// Runs every algorithm of `opt` with its budget; `progress(algorithm index, evaluations)`
/// after every true evaluation (false cancels). A cancel ends the comparison with the
/// cancelled run last (termination `Cancelled`, its history and best so far); the later
/// algorithms do not run.
pub fn run_comparison(
    opt: &Optimization,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<OptimizationResult, Error> {
    let initial = initial_design(opt)?;
    let mut runs = Vec::new();
    for a in 0..opt.algorithms.len() {
        let mut tick = |n: usize| progress(a, n);
        let run = run_algorithm(opt, a, &mut tick)?;
        let cancelled = run.termination == TerminationReason::Cancelled;
        runs.push(run);
        if cancelled {
            break;
        }
    }
    Ok(OptimizationResult {
        variables: opt.variables.iter().map(|p| p.path()).collect(),
        units: opt.variables.iter().map(|p| p.unit()).collect(),
        initial,
        runs,
    })
}

/// [`run_comparison`] for callers that treat a cancel as a failure: a cancelled comparison is
/// the error "the optimisation was cancelled" ([`SolverError::Interrupted`]).
pub fn run_optimization(
    opt: &Optimization,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<OptimizationResult, Error> {
    let r = run_comparison(opt, progress)?;
    if r.runs
        .last()
        .is_some_and(|run| run.termination == TerminationReason::Cancelled)
    {
        return Err(SolverError::Interrupted {
            work: "optimisation",
        }
        .into());
    }
    Ok(r)
}
