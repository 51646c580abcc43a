//! The optimisation document (paper section 4.2): a base gearbox (inline or a preset), design
//! variables with bounds, linear constraints, the algorithms, the budget, the seed and the
//! surrogate-loop settings, JSON in SI units. [`OptimizeFile`] is the document as written and
//! [`GearboxParameter`] the one path type of a gearbox's design quantities (`stages[i].mass`, …).
//! Its validation into `crate::optim::gearbox::Optimization` is written next to that type
//! (it holds the optimiser's own bounds and infill types); a variable's bounds are checked by the
//! model's rule for its quantity.

use super::gearbox::GearboxFile;
use super::scenario::RunFile;
use crate::error::ParamError;
use crate::model::gearbox::Gearbox;
use serde::{Deserialize, Serialize};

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

    /// Checks that `v` is a valid value of this parameter in `g` (the error names `field`):
    /// the parameter must exist, and `v` obey the model's own rule for the quantity.
    pub(crate) fn check(&self, g: &Gearbox, v: f64, field: &str) -> Result<(), ParamError> {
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
        let check = match self {
            Self::Mass(_) => crate::model::pair::check_mass,
            Self::Backlash(_) => crate::model::pair::check_backlash,
            Self::DragForce(_) => crate::model::pair::check_drag_force,
            Self::Restitution(_) => crate::model::pair::check_restitution,
            Self::Amplitude(_) => crate::model::excitation::check_amplitude,
        };
        check(field, v).map(|_| ())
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
