//! What matters most, and how much scatter costs: global sensitivity and tolerance studies of
//! the gearbox's worst-case noise Y_r (dB) over an optimisation document's design variables
//! (docs/model.md section 5, "Sensitivity and tolerances").
//!
//! 1. **True model.** Y_r at a seeded maximin Latin hypercube of `sensitivity.points` designs in
//!    the variables' box (the same gearbox evaluation as the optimisers').
//! 2. **Surrogate.** A Kriging model fitted to those points (constant trend, squared-exponential
//!    correlation, nugget estimated by maximum likelihood, inputs scaled by the variables'
//!    bounds), with its leave-one-out RMSE.
//! 3. **Sobol indices on the surrogate** (every variable uniform on its bounds): first order
//!    (Saltelli 2010) and total (Jansen 1999) with bootstrap intervals
//!    ([`crate::surrogate::sobol`]).
//! 4. **Tolerances.** For the initial design and a best design, manufactured designs scattered
//!    about the nominal (uniform on ± plus_minus, or normal with σ = plus_minus / 3), clipped to
//!    the variables' bounds (the surrogate's box); the surrogate's mean, standard deviation and
//!    5th/95th percentiles of Y_r over `tolerance_samples` of them, and the true Y_r at the first
//!    `confirm` of the same samples beside the surrogate's predictions there.

use super::gearbox::{GearboxDesign, Optimization, OptimizeFile};
use super::problem::Problem;
use crate::doc::sensitivity::{check_design, kind_groups, Distribution, Sensitivity};
use crate::error::{Allowed, Error, ParamError};
use crate::surrogate::sobol::{
    quantile, sobol_group_indices, sobol_indices, Interval, SobolSettings,
};
use crate::surrogate::{doe, Kriging, KrigingParams, Nugget};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use serde::Serialize;

/// Largest work of a study's true evaluations, idler periods: as an optimisation's
/// ([`super::gearbox::MAX_OPTIMIZATION_WORK`]).
pub const MAX_SENSITIVITY_WORK: u64 = super::gearbox::MAX_OPTIMIZATION_WORK;

/// The phase a study's progress reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    /// True evaluations of the design of experiments and of the nominal designs.
    Design,
    /// Surrogate evaluations of the Sobol estimate.
    Sobol,
    /// Surrogate samples and confirming true evaluations of the tolerance studies.
    Tolerances,
}

/// A validated study: the optimisation and its `sensitivity` settings.
#[derive(Debug, Clone)]
pub struct SensitivityStudy {
    opt: Optimization,
    settings: Sensitivity,
    best_source: &'static str,
}

/// The Kriging model's quality.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SurrogateReport {
    /// True evaluations it is fitted on.
    pub points: usize,
    /// Designs of the Latin hypercube whose evaluation failed (left out of the fit).
    pub failed_points: usize,
    /// Leave-one-out RMSE, dB.
    pub loo_rmse: f64,
    /// Standard deviation of the training responses, dB (to compare the LOO RMSE with).
    pub data_std: f64,
    /// Fitted length scales, in unit-cube units of each variable's range.
    pub length_scales: Vec<f64>,
    /// Fitted nugget, relative to the process variance.
    pub nugget: f64,
}

/// The spread of Y_r over manufactured designs, dB.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spread {
    /// Samples.
    pub samples: usize,
    /// Mean, dB.
    pub mean: f64,
    /// Standard deviation, dB.
    pub std: f64,
    /// 5th percentile, dB.
    pub p05: f64,
    /// 95th percentile, dB.
    pub p95: f64,
}

/// One confirming true evaluation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Confirmation {
    /// The manufactured design, SI.
    pub x: Vec<f64>,
    /// True Y_r, dB (`None` when the evaluation failed).
    pub true_db: Option<f64>,
    /// The surrogate's Y_r there, dB.
    pub predicted_db: f64,
    /// Why the evaluation failed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

/// The tolerance study of one design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ToleranceStudy {
    /// `initial` or `best`.
    pub name: &'static str,
    /// Where the design comes from (`document`, `sensitivity.design`, `--design`, `result`,
    /// `design of experiments`).
    pub source: &'static str,
    /// The nominal design, SI.
    pub x: Vec<f64>,
    /// True Y_r at the nominal design, dB.
    pub nominal_true_db: f64,
    /// The surrogate's Y_r at the nominal design, dB.
    pub nominal_predicted_db: f64,
    /// The surrogate's spread over `tolerance_samples` manufactured designs.
    pub surrogate: Spread,
    /// Fraction of the samples with at least one coordinate clipped to its bound.
    pub clipped_fraction: f64,
    /// True evaluations at the first `confirm` samples, beside the surrogate's predictions.
    pub confirm: Vec<Confirmation>,
    /// Spread of the successful confirming true values (`None` for fewer than 2).
    pub confirm_true: Option<Spread>,
    /// RMS of true − predicted over the confirming samples, dB.
    pub confirm_rmse: Option<f64>,
}

/// The tolerance part of the result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Tolerances {
    /// The scatter's distribution.
    pub distribution: Distribution,
    /// Half-width of each variable's scatter, SI, in variable order (0: held at nominal).
    pub plus_minus: Vec<f64>,
    /// The initial design's study, then the best design's.
    pub designs: Vec<ToleranceStudy>,
}

/// The indices of one kind of design variable taken together.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GroupIndices {
    /// `mass`, `backlash`, `drag_force`, `restitution` or `amplitude`.
    pub kind: String,
    /// The variables of that kind (paths).
    pub variables: Vec<String>,
    /// Closed first-order index S_G: the kind's variables alone and their interactions among
    /// themselves.
    pub first_order: Interval,
    /// Total index ST_G.
    pub total: Interval,
}

/// The result of `rattlelab sensitivity`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SensitivityResult {
    /// Paths of the design variables, in order.
    pub variables: Vec<String>,
    /// Their SI units.
    pub units: Vec<&'static str>,
    /// The output, always `Y_r (dB)`: the worst per-speed total.
    pub output: &'static str,
    /// First-order indices S_i with 95 % bootstrap intervals.
    pub first_order: Vec<Interval>,
    /// Total indices ST_i with 95 % bootstrap intervals.
    pub total: Vec<Interval>,
    /// Group indices per kind of variable (empty when all are of one kind).
    pub groups: Vec<GroupIndices>,
    /// Confidence level of the intervals.
    pub level: f64,
    /// Sobol base sample N.
    pub samples: usize,
    /// Bootstrap resamples.
    pub bootstrap: usize,
    /// Seed.
    pub seed: u64,
    /// Mean of Y_r over the box on the surrogate, dB.
    pub mean_db: f64,
    /// Standard deviation of Y_r over the box on the surrogate, dB.
    pub std_db: f64,
    /// The Kriging model.
    pub surrogate: SurrogateReport,
    /// The tolerance studies.
    pub tolerances: Tolerances,
    /// What runs on the surrogate and what on the true model.
    pub note: &'static str,
}

const NOTE: &str = "Sobol indices and the tolerance spreads are computed on the Kriging model \
    fitted to `surrogate.points` true evaluations (their intervals are Monte Carlo intervals on \
    the surrogate and do not include its error, whose size is surrogate.loo_rmse); nominal_true_db \
    and confirm[].true_db are true evaluations of the gearbox.";

impl SensitivityStudy {
    /// Validates an optimisation document and its `sensitivity` object (defaults when absent).
    pub fn from_file(file: &OptimizeFile) -> Result<Self, ParamError> {
        let opt = file.validate()?;
        let b = opt.bounds();
        let settings = file.sensitivity.clone().unwrap_or_default().validate(
            opt.variables(),
            b.lower(),
            b.upper(),
            opt.seed(),
        )?;
        let best_source = if settings.design.is_some() {
            "sensitivity.design"
        } else {
            "design of experiments"
        };
        let study = Self {
            opt,
            settings,
            best_source,
        };
        study.check_work()?;
        Ok(study)
    }

    /// Parses and validates an optimisation document (JSON).
    pub fn from_json(text: &str) -> Result<Self, ParamError> {
        Self::from_file(&crate::doc::parse_file(text)?)
    }

    /// Studies `x` (SI, in variable order, within the bounds) as the best design; `field` and
    /// `source` name where it came from (`--design`, `result`).
    pub fn with_design(
        mut self,
        x: &[f64],
        field: &str,
        source: &'static str,
    ) -> Result<Self, ParamError> {
        let b = self.opt.bounds();
        let x = check_design(field, x, self.opt.variables(), b.lower(), b.upper())?;
        self.settings.design = Some(x);
        self.best_source = source;
        Ok(self)
    }

    /// The optimisation.
    pub fn optimization(&self) -> &Optimization {
        &self.opt
    }

    /// The validated settings.
    pub fn settings(&self) -> &Sensitivity {
        &self.settings
    }

    /// True gearbox evaluations the study makes: the points, the two nominal designs and the
    /// confirming samples.
    pub fn true_evaluations(&self) -> usize {
        self.settings.points + 2 + 2 * self.settings.confirm
    }

    /// Surrogate evaluations of the Sobol estimate: N (d + g + 2), g the kinds of variables
    /// (0 when all are of one kind).
    pub fn surrogate_evaluations(&self) -> usize {
        let v = self.opt.variables();
        self.settings.samples * (v.len() + kind_groups(v).len() + 2)
    }

    /// Idler periods per true evaluation.
    fn per_evaluation(&self) -> u64 {
        let g = self.opt.base();
        let n = g.speeds() as u64;
        let periods = u64::from(g.run.transient_periods) + u64::from(g.run.record_periods);
        (n * n.saturating_sub(1) * periods).max(1)
    }

    /// The work estimate of the true evaluations, idler periods (at most
    /// [`MAX_SENSITIVITY_WORK`]).
    pub fn work_estimate(&self) -> u64 {
        (self.true_evaluations() as u64).saturating_mul(self.per_evaluation())
    }

    fn check_work(&self) -> Result<(), ParamError> {
        if self.work_estimate() <= MAX_SENSITIVITY_WORK {
            return Ok(());
        }
        let per = self.per_evaluation();
        let most =
            (MAX_SENSITIVITY_WORK / per).saturating_sub(2 + 2 * self.settings.confirm as u64);
        Err(ParamError::OutOfRange {
            field: "sensitivity.points".into(),
            value: self.settings.points as f64,
            allowed: Allowed::words(format!(
                "at most {most} here: (points + 2 + 2 × confirm) true evaluations × {per} idler \
                 periods must stay within {MAX_SENSITIVITY_WORK}"
            ))
            .with_upper(most as f64, true, "")
            .whole_number(),
        })
    }
}

/// The best feasible design of a `rattlelab optimize` result (JSON): the lowest `best.worst_db`
/// of its runs with `best.violation` 0. Errors name `result`.
pub fn best_of_result(text: &str) -> Result<Vec<f64>, ParamError> {
    let bad = |why: &str| ParamError::Parse {
        path: "result".into(),
        message: why.into(),
    };
    let v: serde_json::Value = serde_json::from_str(text).map_err(|e| bad(&e.to_string()))?;
    let runs = v["runs"]
        .as_array()
        .ok_or_else(|| bad("not an optimisation result (no `runs` list)"))?;
    let mut best: Option<(f64, Vec<f64>)> = None;
    for r in runs {
        let b = &r["best"];
        let (Some(f), Some(x)) = (b["worst_db"].as_f64(), b["x"].as_array()) else {
            continue;
        };
        if b["violation"].as_f64().unwrap_or(0.0) > 0.0 {
            continue;
        }
        let x: Option<Vec<f64>> = x.iter().map(|c| c.as_f64()).collect();
        if let Some(x) = x {
            if best.as_ref().is_none_or(|(bf, _)| f < *bf) {
                best = Some((f, x));
            }
        }
    }
    best.map(|(_, x)| x)
        .ok_or_else(|| bad("no run with a feasible best design"))
}

/// Standard normal draw (Box–Muller).
fn normal(rng: &mut Pcg64Mcg) -> f64 {
    let u1: f64 = 1.0 - rng.random_range(0.0..1.0);
    let u2: f64 = rng.random_range(0.0..1.0);
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

fn spread(values: &[f64]) -> Option<Spread> {
    if values.len() < 2 {
        return None;
    }
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
    let mut s = values.to_vec();
    s.sort_by(f64::total_cmp);
    Some(Spread {
        samples: values.len(),
        mean,
        std: var.sqrt(),
        p05: quantile(&s, 0.05),
        p95: quantile(&s, 0.95),
    })
}

/// A running study: the problem, the surrogate and the progress callback.
struct Run<'a, 'p> {
    study: &'a SensitivityStudy,
    problem: GearboxDesign<'a>,
    progress: &'p mut dyn FnMut(Phase, usize, usize) -> bool,
    done: usize,
}

fn no_data(reason: &str) -> Error {
    crate::error::SurrogateError::Data {
        reason: reason.into(),
    }
    .into()
}

fn cancelled() -> Error {
    crate::error::SolverError::Interrupted {
        work: "sensitivity analysis",
    }
    .into()
}

impl Run<'_, '_> {
    fn tick(&mut self, phase: Phase, total: usize) -> Result<(), Error> {
        self.done += 1;
        if (self.progress)(phase, self.done, total) {
            Ok(())
        } else {
            Err(cancelled())
        }
    }

    /// The design of experiments, its true values and the Kriging fit.
    fn fit(&mut self) -> Result<(Kriging, SurrogateReport, Vec<f64>, f64), Error> {
        let s = &self.study.settings;
        let b = self.study.opt.bounds();
        let d = b.dim();
        let unit = doe::maximin_latin_hypercube(s.points, d, 1, 50 * s.points, s.seed);
        let design = doe::scale_to_bounds(&unit, b.lower(), b.upper());
        let total = self.study.true_evaluations();
        let (mut x, mut y) = (Vec::new(), Vec::new());
        // In chunks over all cores natively (the points are independent), kept in order.
        for part in design.chunks(crate::par::chunk_len()) {
            let values = self.problem.objectives(part);
            for (p, v) in part.iter().zip(values) {
                if let Ok(v) = v {
                    if v.is_finite() {
                        x.push(p.clone());
                        y.push(v);
                    }
                }
                self.tick(Phase::Design, total)?;
            }
        }
        let failed_points = s.points - y.len();
        let model = KrigingParams::new()
            .nugget(Nugget::Estimated {
                lower: 1e-8,
                upper: 0.1,
            })
            .input_bounds(b.lower().to_vec(), b.upper().to_vec())
            .seed(s.seed)
            .fit(&x, &y)?;
        let (ibest, &fbest) = y
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))
            .ok_or_else(|| no_data("every point of the design of experiments failed"))?;
        let data = spread(&y).map_or(0.0, |s| s.std);
        let report = SurrogateReport {
            points: y.len(),
            failed_points,
            loo_rmse: model.loo_rmse(),
            data_std: data,
            length_scales: model.length_scales().to_vec(),
            nugget: model.nugget(),
        };
        Ok((model, report, x[ibest].clone(), fbest))
    }

    /// The tolerance study of design `x`.
    fn tolerance(
        &mut self,
        model: &Kriging,
        name: &'static str,
        source: &'static str,
        x: Vec<f64>,
        seed: u64,
    ) -> Result<ToleranceStudy, Error> {
        let s = &self.study.settings;
        let b = self.study.opt.bounds();
        let total = self.study.true_evaluations();
        let nominal_true_db = self.problem.objective(&x)?;
        self.tick(Phase::Design, total)?;
        let predict = |p: &[f64]| model.predict_mean(p).map_err(Error::from);
        let mut rng = Pcg64Mcg::seed_from_u64(seed);
        let (mut samples, mut values, mut clipped) = (Vec::new(), Vec::new(), 0usize);
        for _ in 0..s.tolerance_samples {
            let mut p = x.clone();
            let mut clip = false;
            for (k, v) in p.iter_mut().enumerate() {
                let pm = s.plus_minus[k];
                *v += match s.distribution {
                    Distribution::Uniform => pm * (2.0 * rng.random_range(0.0..1.0) - 1.0),
                    Distribution::Normal => pm / 3.0 * normal(&mut rng),
                };
                let c = v.clamp(b.lower()[k], b.upper()[k]);
                clip |= c != *v;
                *v = c;
            }
            clipped += usize::from(clip);
            values.push(predict(&p)?);
            samples.push(p);
        }
        let mut confirm = Vec::new();
        for p in samples.into_iter().take(s.confirm) {
            let predicted_db = predict(&p)?;
            let (true_db, error) = match self.problem.objective(&p) {
                Ok(v) => (Some(v), None),
                Err(e) => (None, Some(e.to_string())),
            };
            confirm.push(Confirmation {
                x: p,
                true_db,
                predicted_db,
                error,
            });
            self.tick(Phase::Tolerances, total)?;
        }
        let truths: Vec<f64> = confirm.iter().filter_map(|c| c.true_db).collect();
        let errs: Vec<f64> = confirm
            .iter()
            .filter_map(|c| c.true_db.map(|t| t - c.predicted_db))
            .collect();
        Ok(ToleranceStudy {
            name,
            source,
            nominal_predicted_db: predict(&x)?,
            x,
            nominal_true_db,
            surrogate: spread(&values).ok_or_else(|| no_data("fewer than 2 tolerance samples"))?,
            clipped_fraction: clipped as f64 / s.tolerance_samples as f64,
            confirm_true: spread(&truths),
            confirm_rmse: (!errs.is_empty())
                .then(|| (errs.iter().map(|e| e * e).sum::<f64>() / errs.len() as f64).sqrt()),
            confirm,
        })
    }
}

impl SensitivityStudy {
    /// Runs the study. `progress(phase, done, total)` after every true evaluation (`Design`,
    /// `Tolerances`; total [`SensitivityStudy::true_evaluations`]) and every 1024 surrogate
    /// evaluations of the Sobol estimate (`Sobol`; total [`SensitivityStudy::surrogate_evaluations`]); false cancels
    /// (`SolverError::Interrupted`). A failed point of the design of experiments is left out of
    /// the fit and counted; a failed confirming evaluation is reported with its error.
    pub fn run(
        &self,
        progress: &mut dyn FnMut(Phase, usize, usize) -> bool,
    ) -> Result<SensitivityResult, Error> {
        let mut run = Run {
            study: self,
            problem: GearboxDesign::new(&self.opt),
            progress,
            done: 0,
        };
        let (model, surrogate, doe_best, _) = run.fit()?;
        let s = &self.settings;
        let b = self.opt.bounds();
        let sobol = SobolSettings {
            samples: s.samples,
            bootstrap: s.bootstrap,
            seed: s.seed,
            level: 0.95,
        };
        let kinds = kind_groups(self.opt.variables());
        let mut sets: Vec<Vec<usize>> = (0..b.dim()).map(|i| vec![i]).collect();
        sets.extend(kinds.iter().map(|(_, members)| members.clone()));
        let mut indices = {
            let progress = &mut *run.progress;
            sobol_group_indices(
                |x| model.predict_mean(x).unwrap_or(f64::NAN),
                b.lower(),
                b.upper(),
                &sets,
                &sobol,
                &mut |done, total| {
                    let report = done % 1024 == 0 || done == total;
                    !report || progress(Phase::Sobol, done, total)
                },
            )?
        };
        let paths: Vec<String> = self.opt.variables().iter().map(|p| p.path()).collect();
        let groups = kinds
            .into_iter()
            .enumerate()
            .map(|(k, (kind, members))| GroupIndices {
                kind,
                variables: members.iter().map(|&i| paths[i].clone()).collect(),
                first_order: indices.first_order[b.dim() + k],
                total: indices.total[b.dim() + k],
            })
            .collect();
        indices.first_order.truncate(b.dim());
        indices.total.truncate(b.dim());
        let x0: Vec<f64> = self
            .opt
            .variables()
            .iter()
            .map(|p| p.get_gearbox(self.opt.base()))
            .collect();
        let best = s.design.clone().unwrap_or(doe_best);
        let initial = run.tolerance(&model, "initial", "document", x0, s.seed.wrapping_add(1))?;
        let best = run.tolerance(
            &model,
            "best",
            self.best_source,
            best,
            s.seed.wrapping_add(2),
        )?;
        Ok(SensitivityResult {
            variables: paths,
            units: self.opt.variables().iter().map(|p| p.unit()).collect(),
            output: "Y_r (dB)",
            first_order: indices.first_order,
            total: indices.total,
            groups,
            level: sobol.level,
            samples: s.samples,
            bootstrap: s.bootstrap,
            seed: s.seed,
            mean_db: indices.mean,
            std_db: indices.variance.sqrt(),
            surrogate,
            tolerances: Tolerances {
                distribution: s.distribution,
                plus_minus: s.plus_minus.clone(),
                designs: vec![initial, best],
            },
            note: NOTE,
        })
    }
}

/// Sobol indices estimated directly on the true model (`rattlelab sensitivity --true-model N`):
/// the check of the surrogate's indices, at N (d + 2) true evaluations.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrueModelIndices {
    /// Sobol base sample N.
    pub samples: usize,
    /// True evaluations made, N (d + 2).
    pub evaluations: usize,
    /// First-order indices with 95 % bootstrap intervals.
    pub first_order: Vec<Interval>,
    /// Total indices with 95 % bootstrap intervals.
    pub total: Vec<Interval>,
    /// Mean of Y_r over the box, dB.
    pub mean_db: f64,
    /// Standard deviation of Y_r over the box, dB.
    pub std_db: f64,
}

impl SensitivityStudy {
    /// The Sobol indices on the true model with base sample `samples` (the study's seed and
    /// bootstrap), to check the surrogate's. `samples` is a whole number in
    /// [`crate::doc::sensitivity::SAMPLES`] and its `samples × (d + 2)` true evaluations stay
    /// within [`MAX_SENSITIVITY_WORK`]; errors name `field`. A failed true evaluation is an error.
    /// `progress(done, total)` after every true evaluation (false cancels).
    pub fn true_model_indices(
        &self,
        samples: f64,
        field: &str,
        progress: &mut dyn FnMut(usize, usize) -> bool,
    ) -> Result<TrueModelIndices, Error> {
        let d = self.opt.variables().len();
        let per = self.per_evaluation();
        let by_work = (MAX_SENSITIVITY_WORK / per / (d as u64 + 2)) as f64;
        let hi = (crate::doc::sensitivity::SAMPLES.1 as f64).min(by_work);
        let lo = crate::doc::sensitivity::SAMPLES.0 as f64;
        let n = crate::error::whole(field, samples, lo, hi.max(lo))? as usize;
        if (n as f64) > hi {
            return Err(ParamError::OutOfRange {
                field: field.into(),
                value: samples,
                allowed: Allowed::words(format!(
                    "no sample fits the work limit here ({per} idler periods per evaluation)"
                )),
            }
            .into());
        }
        let problem = GearboxDesign::new(&self.opt);
        let b = self.opt.bounds();
        let mut failure = None;
        let settings = SobolSettings {
            samples: n,
            bootstrap: self.settings.bootstrap,
            seed: self.settings.seed,
            level: 0.95,
        };
        let r = sobol_indices(
            |x| match problem.objective(x) {
                Ok(v) => v,
                Err(e) => {
                    failure.get_or_insert(e);
                    f64::NAN
                }
            },
            b.lower(),
            b.upper(),
            &settings,
            progress,
        );
        if let Some(e) = failure {
            return Err(e);
        }
        let r = r?;
        Ok(TrueModelIndices {
            samples: n,
            evaluations: r.evaluations,
            first_order: r.first_order,
            total: r.total,
            mean_db: r.mean,
            std_db: r.variance.sqrt(),
        })
    }
}

impl SensitivityResult {
    /// One row per variable: `variable,unit,S1,S1_low,S1_high,ST,ST_low,ST_high`.
    pub fn to_csv(&self) -> String {
        let mut out = String::from(
            "variable,unit,first_order,first_order_low,first_order_high,total,total_low,total_high\n",
        );
        for i in 0..self.variables.len() {
            let (f, t) = (self.first_order[i], self.total[i]);
            out.push_str(&format!(
                "{},{},{},{},{},{},{},{}\n",
                self.variables[i], self.units[i], f.value, f.low, f.high, t.value, t.low, t.high
            ));
        }
        out
    }
}
