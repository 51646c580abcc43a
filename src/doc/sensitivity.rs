//! The `sensitivity` object of an optimisation document (`rattlelab sensitivity OPT.json`):
//! how many true evaluations the Kriging model is fitted on, the Sobol sample and bootstrap
//! sizes, the seed, the manufacturing tolerances of the design variables and how many true
//! evaluations confirm the surrogate's spread (docs/formats.md, "Sensitivity"). [`SensitivityFile`]
//! is the object as written; [`SensitivityFile::validate`] checks it against the document's
//! design variables into [`Sensitivity`], every error naming its field and range.

use super::parameter::Parameter;
use crate::error::{whole, Allowed, ParamError};
use serde::{Deserialize, Serialize};

/// Most Latin-hypercube points (true evaluations) the Kriging model may be fitted on: the fit's
/// cost grows as the cube of the points (as the Kriging loop's `max_sbo_budget`).
pub const MAX_POINTS: usize = 300;
/// Smallest and largest Sobol base sample N (the surrogate is evaluated N (d + 2) times).
pub const SAMPLES: (usize, usize) = (64, 65_536);
/// Largest number of bootstrap resamples.
pub const MAX_BOOTSTRAP: usize = 5_000;
/// Smallest and largest number of surrogate samples of each tolerance study.
pub const TOLERANCE_SAMPLES: (usize, usize) = (100, 100_000);
/// Largest number of confirming true evaluations per design.
pub const MAX_CONFIRM: usize = 100;
/// Largest surrogate work: Sobol evaluations N (d + g + 2) (g the kinds of variables, when
/// more than one) plus tolerance samples 2 M, times the
/// training points (each prediction sums over them), about a second natively.
pub const MAX_PREDICTION_WORK: u64 = 400_000_000;
/// Default tolerance of a variable without an entry in `tolerances`, as a fraction of its range
/// `upper − lower`.
pub const DEFAULT_TOLERANCE_FRACTION: f64 = 0.025;

/// One manufacturing tolerance as written: the variable and its half-width.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ToleranceFile {
    /// A design variable's parameter, e.g. `stages[0].backlash`.
    pub parameter: String,
    /// Half-width of the scatter, SI (the variable's unit): uniform on ± this, or ± 3σ for
    /// `normal`.
    pub plus_minus: f64,
}

/// The `sensitivity` object as written (every field optional).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct SensitivityFile {
    /// True evaluations on a maximin Latin hypercube for the Kriging model (default 10 d, at
    /// least d + 3, at most [`MAX_POINTS`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub points: Option<f64>,
    /// Sobol base sample N (default 4096).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub samples: Option<f64>,
    /// Bootstrap resamples of the 95 % intervals (default 500).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bootstrap: Option<f64>,
    /// Seed of the design of experiments, the fit, the samples and the bootstrap (default the
    /// document's `seed`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<f64>,
    /// Tolerances of the variables (default ±2.5 % of each variable's range; a variable left
    /// out of a given list is held at its nominal value).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerances: Option<Vec<ToleranceFile>>,
    /// `uniform` (default: uniform on nominal ± plus_minus) or `normal` (σ = plus_minus / 3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub distribution: Option<String>,
    /// Surrogate samples of each tolerance study (default 4000).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance_samples: Option<f64>,
    /// True evaluations confirming each tolerance study (default 8).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub confirm: Option<f64>,
    /// The best design to study beside the initial one, in the order of the variables, SI
    /// (default: the best true point of the design of experiments).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub design: Option<Vec<f64>>,
}

/// The scatter of a manufactured value about its nominal.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Distribution {
    /// Uniform on nominal ± plus_minus.
    Uniform,
    /// Normal with mean nominal and σ = plus_minus / 3.
    Normal,
}

/// A validated `sensitivity` object for `d` design variables.
#[derive(Debug, Clone, PartialEq)]
pub struct Sensitivity {
    /// Latin-hypercube points (true evaluations) of the Kriging fit.
    pub points: usize,
    /// Sobol base sample N.
    pub samples: usize,
    /// Bootstrap resamples.
    pub bootstrap: usize,
    /// Seed.
    pub seed: u64,
    /// Half-width of each variable's scatter, SI, in variable order (0: held at nominal).
    pub plus_minus: Vec<f64>,
    /// The scatter's distribution.
    pub distribution: Distribution,
    /// Surrogate samples per tolerance study.
    pub tolerance_samples: usize,
    /// Confirming true evaluations per tolerance study.
    pub confirm: usize,
    /// The best design to study, if the document gives one.
    pub design: Option<Vec<f64>>,
}

fn count(
    field: &str,
    v: Option<f64>,
    default: usize,
    lo: usize,
    hi: usize,
) -> Result<usize, ParamError> {
    Ok(whole(field, v.unwrap_or(default as f64), lo as f64, hi as f64)? as usize)
}

impl SensitivityFile {
    /// Checks the object against the document's `variables` with their bounds `lower`, `upper`
    /// (SI); `seed` is the document's. Errors name `sensitivity.<field>`.
    pub fn validate(
        &self,
        variables: &[Parameter],
        lower: &[f64],
        upper: &[f64],
        seed: u64,
    ) -> Result<Sensitivity, ParamError> {
        let d = variables.len();
        let points = count(
            "sensitivity.points",
            self.points,
            (10 * d).clamp(d + 3, MAX_POINTS),
            d + 3,
            MAX_POINTS,
        )?;
        let samples = count(
            "sensitivity.samples",
            self.samples,
            4096,
            SAMPLES.0,
            SAMPLES.1,
        )?;
        let bootstrap = count(
            "sensitivity.bootstrap",
            self.bootstrap,
            500,
            0,
            MAX_BOOTSTRAP,
        )?;
        let seed = match self.seed {
            Some(s) => whole("sensitivity.seed", s, 0.0, 9.0e15)? as u64,
            None => seed,
        };
        let tolerance_samples = count(
            "sensitivity.tolerance_samples",
            self.tolerance_samples,
            4000,
            TOLERANCE_SAMPLES.0,
            TOLERANCE_SAMPLES.1,
        )?;
        let confirm = count("sensitivity.confirm", self.confirm, 8, 0, MAX_CONFIRM)?;
        let distribution = match self.distribution.as_deref() {
            None | Some("uniform") => Distribution::Uniform,
            Some("normal") => Distribution::Normal,
            Some(other) => {
                return Err(ParamError::OutOfRange {
                    field: "sensitivity.distribution".into(),
                    value: f64::NAN,
                    allowed: format!("uniform or normal (got `{other}`)").into(),
                })
            }
        };
        let plus_minus = self.tolerances(variables, lower, upper)?;
        let factors = d + kind_groups(variables).len();
        let work = ((samples * (factors + 2) + 2 * tolerance_samples) as u64) * points as u64;
        if work > MAX_PREDICTION_WORK {
            let most = (MAX_PREDICTION_WORK / points as u64)
                .saturating_sub(2 * tolerance_samples as u64)
                / (factors as u64 + 2);
            return Err(ParamError::OutOfRange {
                field: "sensitivity.samples".into(),
                value: samples as f64,
                allowed: Allowed::words(format!(
                    "at most {most} here: (samples × (d + g + 2) + 2 × tolerance_samples) × \
                     points must stay within {MAX_PREDICTION_WORK} surrogate terms (d = {d} \
                     variables, g = {} kinds, points = {points})",
                    factors - d
                ))
                .with_upper(most as f64, true, "")
                .whole_number(),
            });
        }
        let design = match &self.design {
            Some(x) => Some(check_design(
                "sensitivity.design",
                x,
                variables,
                lower,
                upper,
            )?),
            None => None,
        };
        Ok(Sensitivity {
            points,
            samples,
            bootstrap,
            seed,
            plus_minus,
            distribution,
            tolerance_samples,
            confirm,
            design,
        })
    }

    /// Each variable's half-width (default [`DEFAULT_TOLERANCE_FRACTION`] of its range).
    fn tolerances(
        &self,
        variables: &[Parameter],
        lower: &[f64],
        upper: &[f64],
    ) -> Result<Vec<f64>, ParamError> {
        let Some(list) = &self.tolerances else {
            return Ok(lower
                .iter()
                .zip(upper)
                .map(|(lo, hi)| DEFAULT_TOLERANCE_FRACTION * (hi - lo))
                .collect());
        };
        let mut pm = vec![0.0; variables.len()];
        let mut seen = vec![false; variables.len()];
        for (t, tol) in list.iter().enumerate() {
            let field = format!("sensitivity.tolerances[{t}].parameter");
            let p = Parameter::parse_gearbox(&tol.parameter, &field)?;
            let k =
                variables
                    .iter()
                    .position(|v| *v == p)
                    .ok_or_else(|| ParamError::OutOfRange {
                        field: field.clone(),
                        value: f64::NAN,
                        allowed: "one of the design variables".into(),
                    })?;
            if seen[k] {
                return Err(ParamError::Conflict {
                    first: field,
                    second: format!("an earlier tolerance of {}", p.path()),
                });
            }
            seen[k] = true;
            let f = format!("sensitivity.tolerances[{t}].plus_minus");
            let half = 0.5 * (upper[k] - lower[k]);
            crate::error::finite(&f, tol.plus_minus)?;
            if !(tol.plus_minus > 0.0 && tol.plus_minus <= half) {
                return Err(ParamError::OutOfRange {
                    field: f,
                    value: tol.plus_minus,
                    allowed: Allowed::words(format!(
                        "greater than 0 and at most half the variable's range, {half} {}",
                        p.unit()
                    ))
                    .with_lower(0.0, false, p.unit())
                    .with_upper(half, true, p.unit()),
                });
            }
            pm[k] = tol.plus_minus;
        }
        Ok(pm)
    }
}

/// The kinds of the design variables, with the variables of each (indices), in order of first
/// appearance: `mass`, `backlash`, `drag_force`, `restitution`, `amplitude` (the last segment of
/// the path). Empty when all the variables are of one kind (no groups to compare).
pub fn kind_groups(variables: &[Parameter]) -> Vec<(String, Vec<usize>)> {
    let mut groups: Vec<(String, Vec<usize>)> = Vec::new();
    for (i, p) in variables.iter().enumerate() {
        let path = p.path();
        let kind = path.rsplit('.').next().unwrap_or(&path).to_string();
        match groups.iter_mut().find(|(k, _)| *k == kind) {
            Some((_, members)) => members.push(i),
            None => groups.push((kind, vec![i])),
        }
    }
    if groups.len() < 2 {
        groups.clear();
    }
    groups
}

/// Checks a design vector `x` (one value per variable, SI, within its bounds); errors name
/// `field` (`sensitivity.design`, `--design`) and the entry.
pub fn check_design(
    field: &str,
    x: &[f64],
    variables: &[Parameter],
    lower: &[f64],
    upper: &[f64],
) -> Result<Vec<f64>, ParamError> {
    if x.len() != variables.len() {
        return Err(ParamError::OutOfRange {
            field: field.into(),
            value: x.len() as f64,
            allowed: Allowed::words(format!(
                "{} values, one per design variable in order",
                variables.len()
            )),
        });
    }
    for (i, v) in x.iter().enumerate() {
        crate::error::in_range(
            &format!("{field}[{i}]"),
            *v,
            lower[i],
            upper[i],
            variables[i].unit(),
        )?;
    }
    Ok(x.to_vec())
}
