//! The continuation document (`rattlelab continue FILE`, docs/formats.md "Continuation
//! document"): a periodic orbit of a base scenario followed through one scalar parameter
//! ([`Parameter`]) from `from` towards `to` by pseudo-arclength. [`ContinuationFile`] is the
//! document as written; [`Continuation`] the validated form that `crate::orbit::continuation`
//! runs. Both ends of the range must be valid values of the parameter (checked by the
//! scenario's own rules, the error naming `from` or `to`); the work of `max_points` points is
//! checked against the job limit before a run.

use super::limits;
pub use super::parameter::Parameter;
use super::scenario::RunFile;
use super::sweep::BaseScenario;
use crate::error::{finite, whole, Allowed, ParamError};
use crate::model::{InitialState, Scenario};
use serde::{Deserialize, Serialize};

/// Largest period n of the orbit a document may continue, excitation periods.
pub const MAX_PERIOD: u32 = 64;
/// Largest period a branch switch at a period doubling may reach: the cascade of switches stops
/// at the first period above `max(MAX_SWITCH_PERIOD, period)`.
pub const MAX_SWITCH_PERIOD: u32 = 16;
/// Default number of points of all branches together.
pub const DEFAULT_MAX_POINTS: u32 = 500;
/// Largest `max_points`.
pub const MAX_POINTS: u32 = 20_000;
/// Default first step, as a fraction of |to − from| (the arclength in the scaled unknowns).
pub const DEFAULT_STEP_INITIAL: f64 = 0.01;
/// Default smallest step, fraction of |to − from|.
pub const DEFAULT_STEP_MIN: f64 = 1e-7;
/// Default largest step, fraction of |to − from|.
pub const DEFAULT_STEP_MAX: f64 = 0.05;
/// Map evaluations a point counts in the work estimate: a predictor–corrector step costs 3 per
/// Newton iteration, and failed steps, the location of bifurcations and the switches add to it
/// (measured: 14 a point on `continue-bouncing-ball`, 97 on `continue-backlash`, whose very
/// unstable period-4 branch keeps its steps small).
pub const EVALUATIONS_PER_POINT: u64 = 100;

/// The `step` object: arclength steps as fractions of |to − from|.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StepFile {
    /// First step (default 0.01).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub initial: Option<f64>,
    /// Smallest step: a corrector that fails at it ends the branch (default 1e-7).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min: Option<f64>,
    /// Largest step (default 0.05).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max: Option<f64>,
}

/// A continuation document.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContinuationFile {
    /// Free text: what the continuation shows and what it reproduces.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub notes: Option<String>,
    /// The base scenario (inline, or a preset name).
    pub scenario: BaseScenario,
    /// The continued parameter, e.g. `harmonics[0].amplitude` (the sweeps' names).
    pub parameter: String,
    /// Start value, in the parameter's SI unit.
    pub from: f64,
    /// End value, in the parameter's SI unit.
    pub to: f64,
    /// Period n of the orbit, excitation periods (default 1; a whole number 1..=64).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub period: Option<f64>,
    /// Start guess of the orbit's strobe state at `from` (default: simulate the scenario at
    /// `from` and start from its final strobe state).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub initial: Option<InitialState>,
    /// Step controls.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step: Option<StepFile>,
    /// Points of all branches together (default 500).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_points: Option<f64>,
    /// Switch onto the period-2n branch at each period doubling (default true).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub switch_branches: Option<bool>,
    /// Overrides of the base scenario's run settings (chatter speed, event budget; the
    /// transient and recorded periods of the start simulation).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub run: Option<RunFile>,
}

/// Validated step controls, fractions of |to − from|.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Steps {
    /// First step.
    pub initial: f64,
    /// Smallest step.
    pub min: f64,
    /// Largest step.
    pub max: f64,
}

/// A validated continuation.
#[derive(Debug, Clone, PartialEq)]
pub struct Continuation {
    pub(crate) base: Scenario,
    pub(crate) parameter: Parameter,
    pub(crate) from: f64,
    pub(crate) to: f64,
    pub(crate) period: u32,
    pub(crate) initial: Option<InitialState>,
    pub(crate) steps: Steps,
    pub(crate) max_points: u32,
    pub(crate) switch_branches: bool,
    pub(crate) notes: Option<String>,
}

impl Continuation {
    /// The base scenario (the run overrides applied).
    pub fn base(&self) -> &Scenario {
        &self.base
    }
    /// The continued parameter.
    pub fn parameter(&self) -> Parameter {
        self.parameter
    }
    /// Start value, SI.
    pub fn from(&self) -> f64 {
        self.from
    }
    /// End value, SI.
    pub fn to(&self) -> f64 {
        self.to
    }
    /// Period n of the first branch.
    pub fn period(&self) -> u32 {
        self.period
    }
    /// The start guess, if the document gives one (z in m, ż in m/s).
    pub fn initial(&self) -> Option<InitialState> {
        self.initial
    }
    /// Step controls, fractions of |to − from|.
    pub fn steps(&self) -> Steps {
        self.steps
    }
    /// Points of all branches together.
    pub fn max_points(&self) -> u32 {
        self.max_points
    }
    /// Whether to switch branches at period doublings.
    pub fn switch_branches(&self) -> bool {
        self.switch_branches
    }
    /// The document's notes.
    pub fn notes(&self) -> Option<&str> {
        self.notes.as_deref()
    }
    /// The largest period a branch of this continuation can have (the switch cascade's bound).
    pub fn max_branch_period(&self) -> u32 {
        max_branch_period(self.period, self.switch_branches)
    }
}

fn max_branch_period(period: u32, switch: bool) -> u32 {
    let bound = MAX_SWITCH_PERIOD.max(period);
    let mut p = period;
    while switch && p * 2 <= bound {
        p *= 2;
    }
    p
}

fn fraction(field: &str, v: f64, lo: f64, hi: f64) -> Result<f64, ParamError> {
    finite(field, v)?;
    if v > lo && v <= hi {
        Ok(v)
    } else {
        Err(ParamError::OutOfRange {
            field: field.into(),
            value: v,
            allowed: Allowed::words(format!(
                "greater than {lo} and at most {hi} (a fraction of |to − from|)"
            ))
            .with_lower(lo, false, "")
            .with_upper(hi, true, ""),
        })
    }
}

fn steps(s: Option<&StepFile>) -> Result<Steps, ParamError> {
    let s = s.copied().unwrap_or(StepFile {
        initial: None,
        min: None,
        max: None,
    });
    let max = fraction("step.max", s.max.unwrap_or(DEFAULT_STEP_MAX), 0.0, 1.0)?;
    let min = fraction(
        "step.min",
        s.min.unwrap_or(DEFAULT_STEP_MIN.min(max)),
        0.0,
        max,
    )?;
    let initial = s.initial.unwrap_or(DEFAULT_STEP_INITIAL.clamp(min, max));
    finite("step.initial", initial)?;
    if !(min..=max).contains(&initial) {
        return Err(ParamError::OutOfRange {
            field: "step.initial".into(),
            value: initial,
            allowed: Allowed::words(format!("from step.min ({min}) to step.max ({max})"))
                .with_lower(min, true, "")
                .with_upper(max, true, ""),
        });
    }
    Ok(Steps { initial, min, max })
}

impl ContinuationFile {
    /// Validates the document: the base scenario, the parameter, the range (both ends valid for
    /// the parameter, and distinct), the period, the start guess (inside the backlash at
    /// `from`), the step controls and the work of `max_points` points.
    pub fn validate(&self) -> Result<Continuation, ParamError> {
        let base = super::sweep::resolve_base(&self.scenario, self.run.as_ref())?;
        let parameter = Parameter::parse(&self.parameter, "parameter")?;
        finite("from", self.from)?;
        finite("to", self.to)?;
        let at_from = parameter.set(&base, self.from)?;
        parameter.set(&base, self.to)?;
        if self.to == self.from {
            return Err(ParamError::OutOfRange {
                field: "to".into(),
                value: self.to,
                allowed: Allowed::words(format!("a value other than from ({})", self.from)),
            });
        }
        let period = whole(
            "period",
            self.period.unwrap_or(1.0),
            1.0,
            f64::from(MAX_PERIOD),
        )?;
        let period = period as u32;
        if let Some(i) = self.initial {
            let j = at_from.pair.backlash();
            crate::error::in_range("initial.z", i.z, 0.0, j, "m")?;
            finite("initial.z_dot", i.z_dot)?;
        }
        let steps = steps(self.step.as_ref())?;
        let max_points = self
            .max_points
            .map(|p| whole("max_points", p, 1.0, f64::from(MAX_POINTS)))
            .transpose()?
            .map_or(DEFAULT_MAX_POINTS, |p| p as u32);
        let switch_branches = self.switch_branches.unwrap_or(true);
        check_work(&base, period, switch_branches, max_points)?;
        Ok(Continuation {
            base,
            parameter,
            from: self.from,
            to: self.to,
            period,
            initial: self.initial,
            steps,
            max_points,
            switch_branches,
            notes: self.notes.clone(),
        })
    }
}

/// The work of a continuation: the start simulation, then `max_points` points of at most
/// [`EVALUATIONS_PER_POINT`] map evaluations of the largest branch period each.
fn check_work(base: &Scenario, period: u32, switch: bool, points: u32) -> Result<(), ParamError> {
    let start = limits::Work::of_scenario(base).work;
    let top = max_branch_period(period, switch);
    let per_point = limits::Work::of(base.excitation(), u64::from(top));
    let runs = u64::from(points) * EVALUATIONS_PER_POINT;
    if limits::job_work(per_point, runs).saturating_add(start) > limits::MAX_JOB_WORK {
        let upper = limits::max_runs(per_point) / EVALUATIONS_PER_POINT;
        return Err(limits::job_error(
            "max_points",
            f64::from(points),
            upper,
            per_point,
            runs,
        ));
    }
    Ok(())
}
