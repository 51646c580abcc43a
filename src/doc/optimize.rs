//! The optimisation document (paper section 4.2): a base gearbox (inline or a preset), design
//! variables with bounds, linear constraints, an operating envelope, reference designs, the algorithms, the budget, the seed and the
//! surrogate-loop settings, JSON in SI units. [`OptimizeFile`] is the document as written and
//! its variables are [`Parameter`]s (`stages[i].mass`, …), the one path type of every document.
//! Its validation into `crate::optim::gearbox::Optimization` is written next to that type
//! (it holds the optimiser's own bounds and infill types); a variable's bounds are checked by the
//! model's rule for its quantity.

use super::gearbox::GearboxFile;
pub use super::parameter::Parameter;
use super::scenario::RunFile;
use serde::{Deserialize, Serialize};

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
    /// A name for the results (`synchroniser inertia`, ...); default `constraints[i]`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// The terms.
    pub terms: Vec<TermFile>,
    /// The bound b.
    pub at_most: f64,
}

/// One operating case of the envelope: the same gearbox with every excitation amplitude and
/// every drag force scaled (cold oil: more drag; a harder engine: more excitation).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseFile {
    /// The case's name, shown in the results (`cold oil, full load`).
    pub name: String,
    /// Factor on every harmonic amplitude of the input-shaft excitation, – (default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub excitation_scale: Option<f64>,
    /// Factor on every stage's drag force in every speed, – (default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_scale: Option<f64>,
}

/// A named design evaluated beside the optimisers' best (the paper's optimum, a production
/// design): values of design variables, SI; a variable it leaves out keeps the gearbox's value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceFile {
    /// The design's name.
    pub name: String,
    /// Values of design variables, each at most once.
    pub values: Vec<ReferenceValue>,
}

/// One design variable's value in a reference design.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceValue {
    /// A design variable's parameter (`stages[0].mass`).
    pub parameter: String,
    /// Its value, SI.
    pub value: f64,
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
    /// Deprecated and ignored (it was: stop when |prediction − truth| at the new point is at
    /// most this, dB); accepted so that older documents still load. The loop stops on
    /// `stop_ei_fraction`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance_db: Option<f64>,
    /// Stop when the largest expected improvement is at most this fraction of the observed
    /// range of Y_r, `0 … 1` (default 1e-3; 0: only the budget stops the loop).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stop_ei_fraction: Option<f64>,
    /// Kriging correlation: `gaussian`, `matern52` (default) or `matern32`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub correlation: Option<String>,
    /// Kriging nugget relative to the process variance: a number `0 … 1e-3` (fixed; default
    /// 1e-10) or `"estimated"` (maximum likelihood in `[1e-10, 0.1]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nugget: Option<NuggetFile>,
}

/// `sbo.nugget` as written: a fixed value, or the word `estimated`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum NuggetFile {
    /// A fixed nugget.
    Fixed(f64),
    /// `estimated` (any other word is rejected at validation).
    Word(String),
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
    /// Operating cases; Y_r is the worst total over the speeds and the cases (default none:
    /// the gearbox as written is the only case).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub envelope: Vec<CaseFile>,
    /// Named designs evaluated beside the best (default none).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub reference: Vec<ReferenceFile>,
    /// Algorithms to run: any of `de`, `sa`, `ga`, `sbo` (default all four).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub algorithms: Option<Vec<String>>,
    /// True evaluations of Y_r allowed to each algorithm (default 150).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub budget: Option<f64>,
    /// Seed of every algorithm's generator (default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<f64>,
    /// Seeds of the comparison: every algorithm runs with `seed, seed + 1, …, seed + seeds − 1`
    /// and the result reports median and quartiles over them (default 1, whole, 1 … 1000).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seeds: Option<f64>,
    /// Overrides of the gearbox's run settings (fewer periods make each evaluation cheaper).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub run: Option<RunFile>,
    /// Surrogate-loop settings.
    #[serde(default)]
    pub sbo: SboFile,
    /// Global sensitivity and tolerance settings (`rattlelab sensitivity`; not used by
    /// `optimize`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sensitivity: Option<super::sensitivity::SensitivityFile>,
}
