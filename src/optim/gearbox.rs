//! The gearbox design problem (paper section 4.2, MODEL.md section 5): minimise the worst-case
//! rattle noise `Y_r` over a chosen subset of the gearbox's scalar parameters (masses,
//! backlashes, drags, restitutions of any stage, the excitation's amplitudes), each within
//! bounds, optionally under linear inequality constraints `Σ c_i X_i ≤ b`; and the comparison of
//! differential evolution, simulated annealing, a genetic algorithm and the surrogate-based loop
//! on it with one budget of true evaluations each (paper Fig. 17).

use super::de::DifferentialEvolution;
use super::ga::GeneticAlgorithm;
use super::problem::{Bounds, Evaluation, History, Problem, Stopping, TerminationReason};
use super::sa::SimulatedAnnealing;
use super::sbo::{Infill, SboStep, SurrogateOptimizer, Tolerance};
use crate::doc::gearbox::GearboxFile;
use crate::error::{Error, ParamError, SolverError};
use crate::model::gearbox::Gearbox;
use crate::noise::gearbox::{evaluate, GearboxNoise};
use crate::scenario::{parse_file, RunFile, GEARBOX_PRESETS};
use serde::{Deserialize, Serialize};
use std::cell::{Cell, RefCell};

pub use crate::doc::presets::OPTIMIZE_PRESETS;

/// A design variable of a gearbox.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GearboxParameter {
    /// `stages[i].mass`, kg.
    Mass(usize),
    /// `stages[i].backlash`, m.
    Backlash(usize),
    /// `stages[i].drag_force` (every working speed), N.
    DragForce(usize),
    /// `stages[i].restitution`, –.
    Restitution(usize),
    /// `excitation.harmonics[k].amplitude` (H of the input shaft), rad/s.
    Amplitude(usize),
}

impl GearboxParameter {
    /// Parses `stages[i].mass|backlash|drag_force|restitution` or
    /// `excitation.harmonics[k].amplitude` (also `amplitude` for harmonic 0); `field` names the
    /// document field in errors.
    pub fn parse(name: &str, field: &str) -> Result<Self, ParamError> {
        fn indexed<'a>(s: &'a str, prefix: &str) -> Option<(usize, &'a str)> {
            let rest = s.strip_prefix(prefix)?;
            let (i, rest) = rest.split_once("].")?;
            Some((i.parse().ok()?, rest))
        }
        let bad = || ParamError::OutOfRange {
            field: field.into(),
            value: f64::NAN,
            allowed: format!(
                "stages[i].mass, stages[i].backlash, stages[i].drag_force, stages[i].restitution \
                 or excitation.harmonics[k].amplitude (got `{name}`)"
            )
            .into(),
        };
        if name == "amplitude" {
            return Ok(Self::Amplitude(0));
        }
        if let Some((i, what)) = indexed(name, "stages[") {
            return Ok(match what {
                "mass" => Self::Mass(i),
                "backlash" => Self::Backlash(i),
                "drag_force" => Self::DragForce(i),
                "restitution" => Self::Restitution(i),
                _ => return Err(bad()),
            });
        }
        let h = name.trim_start_matches("excitation.");
        match indexed(h, "harmonics[") {
            Some((k, "amplitude")) => Ok(Self::Amplitude(k)),
            _ => Err(bad()),
        }
    }

    /// The document path, e.g. `stages[2].backlash`.
    pub fn path(&self) -> String {
        match self {
            Self::Mass(i) => format!("stages[{i}].mass"),
            Self::Backlash(i) => format!("stages[{i}].backlash"),
            Self::DragForce(i) => format!("stages[{i}].drag_force"),
            Self::Restitution(i) => format!("stages[{i}].restitution"),
            Self::Amplitude(k) => format!("excitation.harmonics[{k}].amplitude"),
        }
    }

    /// The SI unit.
    pub fn unit(&self) -> &'static str {
        match self {
            Self::Mass(_) => "kg",
            Self::Backlash(_) => "m",
            Self::DragForce(_) => "N",
            Self::Restitution(_) => "",
            Self::Amplitude(_) => "rad/s",
        }
    }

    /// The value in a gearbox (NaN when the stage or harmonic does not exist).
    pub fn get(&self, g: &Gearbox) -> f64 {
        match *self {
            Self::Mass(i) => g.stages.get(i).map_or(f64::NAN, |s| s.mass),
            Self::Backlash(i) => g.stages.get(i).map_or(f64::NAN, |s| s.backlash),
            Self::DragForce(i) => g.stages.get(i).map_or(f64::NAN, |s| s.drag_by_speed[0]),
            Self::Restitution(i) => g.stages.get(i).map_or(f64::NAN, |s| s.restitution),
            Self::Amplitude(k) => g
                .excitation
                .harmonics
                .get(k)
                .map_or(f64::NAN, |h| h.amplitude),
        }
    }

    /// Sets the value in a gearbox (the value is assumed valid: bounds are checked up front).
    pub fn set(&self, g: &mut Gearbox, v: f64) {
        match *self {
            Self::Mass(i) => g.stages[i].mass = v,
            Self::Backlash(i) => g.stages[i].backlash = v,
            Self::DragForce(i) => g.stages[i].drag_by_speed.iter_mut().for_each(|d| *d = v),
            Self::Restitution(i) => g.stages[i].restitution = v,
            Self::Amplitude(k) => g.excitation.harmonics[k].amplitude = v,
        }
    }

    /// Checks that `v` is a valid value of this parameter in `g` (the error names `field`).
    fn check(&self, g: &Gearbox, v: f64, field: &str) -> Result<(), ParamError> {
        let exists = match *self {
            Self::Amplitude(k) => k < g.excitation.harmonics.len(),
            Self::Mass(i) | Self::Backlash(i) | Self::DragForce(i) | Self::Restitution(i) => {
                i < g.stages.len()
            }
        };
        if !exists {
            return Err(ParamError::Missing {
                field: self.path(),
                reason: format!(" (named by {field})"),
            });
        }
        let ok = match self {
            Self::Mass(_) | Self::Backlash(_) => v > 0.0,
            Self::DragForce(_) | Self::Amplitude(_) => v >= 0.0,
            Self::Restitution(_) => (0.0..=1.0).contains(&v),
        } && v.is_finite();
        if ok {
            Ok(())
        } else {
            Err(ParamError::OutOfRange {
                field: field.into(),
                value: v,
                allowed: match self {
                    Self::Mass(_) | Self::Backlash(_) => {
                        crate::error::Allowed::greater_than(0.0, self.unit())
                    }
                    Self::Restitution(_) => crate::error::Allowed::between(0.0, 1.0, ""),
                    _ => crate::error::Allowed::at_least(0.0, self.unit()),
                },
            })
        }
    }
}

/// Where the gearbox comes from: inline, or a preset name.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum BaseGearbox {
    /// A gearbox document.
    Inline(Box<GearboxFile>),
    /// A gearbox preset name (`table2-gearbox`).
    Preset(String),
}

/// One design variable as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VariableFile {
    /// The parameter, e.g. `stages[0].mass`.
    pub parameter: String,
    /// Lower bound LB, SI.
    pub lower: f64,
    /// Upper bound UB, SI.
    pub upper: f64,
}

/// One term `coefficient × parameter` of a linear constraint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TermFile {
    /// A design variable's parameter (it must be one of `variables`).
    pub parameter: String,
    /// Its coefficient (in the constraint's unit per the parameter's SI unit).
    pub coefficient: f64,
}

/// A linear inequality `Σ coefficient × parameter ≤ at_most`: G(X) = Σ c X − b ≤ 0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConstraintFile {
    /// The terms.
    pub terms: Vec<TermFile>,
    /// The bound b.
    pub at_most: f64,
}

/// Settings of the surrogate-based loop as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct SboFile {
    /// Initial Latin-hypercube points (default max(10 d, d + 3), capped at half the budget).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub initial_points: Option<f64>,
    /// `expected_improvement` (default) or `mean`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub infill: Option<String>,
    /// Stop when |prediction − truth| at the new point is at most this, dB (default 0.01).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance_db: Option<f64>,
}

/// An optimisation document (`rattlelab optimize OPT.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OptimizeFile {
    /// Free text.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub notes: Option<String>,
    /// The gearbox (inline or a preset name); its current values are the initial design.
    pub gearbox: BaseGearbox,
    /// The design variables X with their bounds.
    pub variables: Vec<VariableFile>,
    /// Linear inequality constraints (default none).
    #[serde(default)]
    pub constraints: Vec<ConstraintFile>,
    /// Algorithms to run: any of `de`, `sa`, `ga`, `sbo` (default all four).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub algorithms: Option<Vec<String>>,
    /// True evaluations of Y_r allowed to each algorithm (default 150).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub budget: Option<f64>,
    /// Seed of every algorithm's generator (default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<f64>,
    /// Overrides of the gearbox's run settings (fewer periods make each evaluation cheaper).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub run: Option<RunFile>,
    /// Surrogate-loop settings.
    #[serde(default)]
    pub sbo: SboFile,
}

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
    pub base: Gearbox,
    /// The variables.
    pub variables: Vec<GearboxParameter>,
    /// Their bounds.
    pub bounds: Bounds,
    /// Linear constraints: coefficient per variable, and the bound.
    pub constraints: Vec<(Vec<f64>, f64)>,
    /// The algorithms, in order.
    pub algorithms: Vec<Algorithm>,
    /// True evaluations per algorithm.
    pub budget: usize,
    /// Seed.
    pub seed: u64,
    /// Surrogate settings: initial points, infill, tolerance (dB).
    pub sbo: (Option<usize>, Infill, f64),
    /// The document's notes.
    pub notes: Option<String>,
}

impl OptimizeFile {
    /// Validates the document; errors name the field (`variables[1].upper`, ...).
    pub fn validate(&self) -> Result<Optimization, ParamError> {
        let mut gfile: GearboxFile = match &self.gearbox {
            BaseGearbox::Inline(g) => (**g).clone(),
            BaseGearbox::Preset(name) => {
                let text = GEARBOX_PRESETS
                    .iter()
                    .find(|(n, _)| n == name)
                    .map(|(_, t)| *t)
                    .ok_or_else(|| ParamError::OutOfRange {
                        field: "gearbox".into(),
                        value: f64::NAN,
                        allowed: "a gearbox object or a gearbox preset name (table2-gearbox)"
                            .into(),
                    })?;
                parse_file(text)?
            }
        };
        if let Some(r) = &self.run {
            gfile.run.overlay(r);
        }
        let base = gfile.validate()?;
        if self.variables.is_empty() {
            return Err(ParamError::Missing {
                field: "variables".into(),
                reason: " (at least one design variable)".into(),
            });
        }
        let mut variables = Vec::new();
        let (mut lower, mut upper) = (Vec::new(), Vec::new());
        for (i, v) in self.variables.iter().enumerate() {
            let p = GearboxParameter::parse(&v.parameter, &format!("variables[{i}].parameter"))?;
            if variables.contains(&p) {
                return Err(ParamError::Conflict {
                    first: format!("variables[{i}].parameter"),
                    second: format!("an earlier variable ({})", p.path()),
                });
            }
            p.check(&base, v.lower, &format!("variables[{i}].lower"))?;
            p.check(&base, v.upper, &format!("variables[{i}].upper"))?;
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
        let bounds = Bounds::new(lower, upper)?;
        let mut constraints = Vec::new();
        for (c, con) in self.constraints.iter().enumerate() {
            crate::error::finite(&format!("constraints[{c}].at_most"), con.at_most)?;
            let mut coef = vec![0.0; variables.len()];
            for (t, term) in con.terms.iter().enumerate() {
                let f = format!("constraints[{c}].terms[{t}].parameter");
                let p = GearboxParameter::parse(&term.parameter, &f)?;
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
        let algorithms = match &self.algorithms {
            None => vec![Algorithm::De, Algorithm::Sa, Algorithm::Ga, Algorithm::Sbo],
            Some(list) => list
                .iter()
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
                .collect::<Result<_, _>>()?,
        };
        let whole = |field: &str, v: f64, lo: f64, hi: f64| -> Result<f64, ParamError> {
            if v.fract() != 0.0 || !(lo..=hi).contains(&v) {
                Err(ParamError::OutOfRange {
                    field: field.into(),
                    value: v,
                    allowed: crate::error::Allowed::whole(lo, hi),
                })
            } else {
                Ok(v)
            }
        };
        let budget = whole("budget", self.budget.unwrap_or(150.0), 10.0, 100_000.0)? as usize;
        let seed = whole("seed", self.seed.unwrap_or(1.0), 0.0, 9.0e15)? as u64;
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
        Ok(Optimization {
            base,
            variables,
            bounds,
            constraints,
            algorithms,
            budget,
            seed,
            sbo: (initial, infill, tol),
            notes: self.notes.clone(),
        })
    }
}

/// The gearbox design problem: `Y_r(X)` (dB) with the linear constraints.
pub struct GearboxDesign<'a> {
    opt: &'a Optimization,
    evaluations: Cell<usize>,
    progress: RefCell<&'a mut dyn FnMut(usize) -> bool>,
}

impl<'a> GearboxDesign<'a> {
    /// The problem of an optimisation; `progress(evaluations)` is called after every true
    /// evaluation (false cancels).
    pub fn new(opt: &'a Optimization, progress: &'a mut dyn FnMut(usize) -> bool) -> Self {
        Self {
            opt,
            evaluations: Cell::new(0),
            progress: RefCell::new(progress),
        }
    }

    /// The gearbox at design `x`.
    pub fn gearbox_at(&self, x: &[f64]) -> Gearbox {
        let mut g = self.opt.base.clone();
        for (p, &v) in self.opt.variables.iter().zip(x) {
            p.set(&mut g, v);
        }
        g
    }
}

impl Problem for GearboxDesign<'_> {
    fn bounds(&self) -> &Bounds {
        &self.opt.bounds
    }

    fn objective(&self, x: &[f64]) -> crate::Result<f64> {
        let r = evaluate(&self.gearbox_at(x))?;
        let n = self.evaluations.get() + 1;
        self.evaluations.set(n);
        if !(self.progress.borrow_mut())(n) {
            return Err(SolverError::Interrupted {
                work: "optimisation",
            }
            .into());
        }
        Ok(r.worst_db)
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
    let x0: Vec<f64> = opt.variables.iter().map(|p| p.get(&opt.base)).collect();
    let v = violation_of(opt, &x0);
    Ok(Design::of(x0, &evaluate(&opt.base)?, v))
}

/// Runs algorithm `index` of `opt.algorithms` (0-based) alone, with the budget;
/// `progress(evaluations)` after every true evaluation (false cancels). The same run as the
/// one [`run_optimization`] makes for that index.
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
    let problem = GearboxDesign::new(opt, progress);
    let seed = opt.seed;
    let (best, evaluations, termination, history, steps, init) = match alg {
        Algorithm::De => {
            let r = DifferentialEvolution::new()
                .population((4 * d).clamp(8, 20).min(opt.budget / 4).max(4))
                .stopping(stop)
                .seed(seed)
                .minimize(&problem)?;
            (r.best, r.evaluations, r.termination, r.history, None, None)
        }
        Algorithm::Sa => {
            let r = SimulatedAnnealing::new()
                .stopping(stop)
                .seed(seed)
                .minimize(&problem)?;
            (r.best, r.evaluations, r.termination, r.history, None, None)
        }
        Algorithm::Ga => {
            let r = GeneticAlgorithm::new()
                .population((4 * d).clamp(8, 20).min(opt.budget / 4).max(4))
                .stopping(stop)
                .seed(seed)
                .minimize(&problem)?;
            (r.best, r.evaluations, r.termination, r.history, None, None)
        }
        Algorithm::Sbo => {
            let (n0, infill, tol) = opt.sbo;
            let n0 = n0.unwrap_or((10 * d).max(d + 3).min(opt.budget / 2));
            let r = SurrogateOptimizer::new()
                .initial_points(Some(n0))
                .max_evaluations(opt.budget)
                .infill(infill)
                .tolerance(Tolerance::Absolute(tol))
                .seed(seed)
                .minimize(&problem)?;
            (
                r.best,
                r.evaluations,
                r.termination,
                r.history,
                Some(r.steps),
                Some(r.initial),
            )
        }
    };
    let g = problem.gearbox_at(&best.x);
    let best = Design::of(best.x.clone(), &evaluate(&g)?, best.violation);
    Ok(AlgorithmRun {
        algorithm: alg,
        best,
        evaluations,
        termination,
        history,
        sbo_steps: steps,
        sbo_initial: init,
    })
}

/// Runs every algorithm of `opt` with its budget; `progress(algorithm index, evaluations)`
/// after every true evaluation (false cancels).
pub fn run_optimization(
    opt: &Optimization,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<OptimizationResult, Error> {
    let initial = initial_design(opt)?;
    let mut runs = Vec::new();
    for a in 0..opt.algorithms.len() {
        let mut tick = |n: usize| progress(a, n);
        runs.push(run_algorithm(opt, a, &mut tick)?);
    }
    Ok(OptimizationResult {
        variables: opt.variables.iter().map(|p| p.path()).collect(),
        units: opt.variables.iter().map(|p| p.unit()).collect(),
        initial,
        runs,
    })
}
