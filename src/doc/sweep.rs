//! The sweep and regime-map documents: a sweep varies one scalar of a base scenario
//! ([`Parameter`]) over `steps` values, cold or by continuation, in one or both directions; a
//! regime map runs a grid of two such parameters. [`SweepFile`] and [`MapFile`] are the documents
//! as written; [`Sweep`] and [`RegimeMap`] the validated forms that `crate::analysis::sweep`
//! runs. Every value of the range must be valid for the parameter, checked by the scenario's own
//! rules.

use super::limits;
pub use super::parameter::Parameter;
use super::parse_file;
use super::presets::preset;
use super::scenario::{RunFile, ScenarioFile};
use crate::error::ParamError;
use crate::model::Scenario;
use serde::{Deserialize, Serialize};

/// Largest number of values in a sweep (per direction) or along one axis of a regime map.
pub const MAX_STEPS: u32 = 10_000;
/// Largest number of cells in a regime map.
pub const MAX_CELLS: u64 = 250_000;

/// Where a sweep's scenario comes from: inline, or a shipped preset by name.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum BaseScenario {
    /// A scenario document.
    Inline(Box<ScenarioFile>),
    /// A preset name (`table1`, ...).
    Preset(String),
}

/// How each value of a sweep starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Start {
    /// From the scenario's initial state (default: at rest on flank 0).
    #[default]
    Cold,
    /// From the previous value's final state (the backlash scales the gap proportionally).
    Continuation,
}

/// Which way(s) to sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// From `from` to `to`.
    #[default]
    Forward,
    /// From `to` to `from`.
    Backward,
    /// Both, overlaid (hysteresis).
    Both,
}

/// A sweep document (`rattlelab sweep SWEEP.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    /// Free text: what the sweep reproduces and what it cannot.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub notes: Option<String>,
    /// The base scenario (inline, or a preset name).
    pub scenario: BaseScenario,
    /// The swept parameter, e.g. `backlash` or `harmonics[0].amplitude`.
    pub parameter: String,
    /// First value, in the parameter's SI unit.
    pub from: f64,
    /// Last value, in the parameter's SI unit.
    pub to: f64,
    /// Number of values (≥ 1; the ends are included when ≥ 2).
    pub steps: f64,
    /// Cold starts or continuation (default cold).
    #[serde(default)]
    pub start: Start,
    /// Forward, backward or both (default forward).
    #[serde(default)]
    pub direction: Direction,
    /// Overrides of the base scenario's run settings (transient and recorded periods, ...).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub run: Option<RunFile>,
}

/// A validated sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    /// The base scenario.
    pub(crate) base: Scenario,
    /// The swept parameter.
    pub(crate) parameter: Parameter,
    /// The values of a forward sweep, in order.
    pub(crate) values: Vec<f64>,
    /// Cold or continuation.
    pub(crate) start: Start,
    /// Direction(s).
    pub(crate) direction: Direction,
    /// The document's notes.
    pub(crate) notes: Option<String>,
}

impl Sweep {
    /// The base scenario.
    pub fn base(&self) -> &Scenario {
        &self.base
    }

    /// The swept parameter.
    pub fn parameter(&self) -> Parameter {
        self.parameter
    }

    /// The values of a forward sweep, in order.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// Cold or continuation.
    pub fn start(&self) -> Start {
        self.start
    }

    /// Direction(s).
    pub fn direction(&self) -> Direction {
        self.direction
    }

    /// The document's notes.
    pub fn notes(&self) -> Option<&str> {
        self.notes.as_deref()
    }
}

pub(crate) fn resolve_base(
    base: &BaseScenario,
    run: Option<&RunFile>,
) -> Result<Scenario, ParamError> {
    let mut file: ScenarioFile = match base {
        BaseScenario::Inline(f) => (**f).clone(),
        BaseScenario::Preset(name) => parse_file(preset(name).ok_or_else(|| {
            ParamError::OutOfRange {
                field: "scenario".into(),
                value: f64::NAN,
                allowed: format!(
                    "a scenario object or a preset name ({})",
                    super::presets::PRESETS
                        .iter()
                        .map(|(n, _)| *n)
                        .collect::<Vec<_>>()
                        .join(", ")
                )
                .into(),
            }
        })?)?,
    };
    if let Some(r) = run {
        file.run.overlay(r);
    }
    file.validate()
}

/// `steps` values from `from` to `to` inclusive, validated against `field`.
fn linspace(from: f64, to: f64, steps: f64, field: &str) -> Result<Vec<f64>, ParamError> {
    crate::error::finite(&format!("{field}.from"), from)?;
    crate::error::finite(&format!("{field}.to"), to)?;
    let steps_field = format!("{field}.steps");
    let steps = crate::error::whole(
        steps_field.trim_start_matches('.'),
        steps,
        1.0,
        f64::from(MAX_STEPS),
    )?;
    let n = steps as usize;
    Ok((0..n)
        .map(|i| {
            if n == 1 {
                from
            } else {
                from + (to - from) * i as f64 / (n - 1) as f64
            }
        })
        .collect())
}

impl SweepFile {
    /// Validates the document: the base scenario, the parameter, the range (every value must be
    /// valid for the parameter: the error names the field and the value), the limits (steps, and
    /// the work of all the runs).
    pub fn validate(&self) -> Result<Sweep, ParamError> {
        let base = resolve_base(&self.scenario, self.run.as_ref())?;
        let parameter = Parameter::parse(&self.parameter, "parameter")?;
        let values = linspace(self.from, self.to, self.steps, "")?;
        for &v in &values {
            parameter.set(&base, v)?;
        }
        let per_run = limits::Work::of_scenario(&base);
        let directions = if self.direction == Direction::Both {
            2
        } else {
            1
        };
        let runs = values.len() as u64 * directions;
        if limits::job_work(per_run, runs) > limits::MAX_JOB_WORK {
            let upper = limits::max_runs(per_run) / directions;
            return Err(limits::job_error("steps", self.steps, upper, per_run, runs));
        }
        Ok(Sweep {
            base,
            parameter,
            values,
            start: self.start,
            direction: self.direction,
            notes: self.notes.clone(),
        })
    }
}

/// One axis of a regime map.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisFile {
    /// The parameter on this axis.
    pub parameter: String,
    /// First value, SI.
    pub from: f64,
    /// Last value, SI.
    pub to: f64,
    /// Number of values.
    pub steps: f64,
}

/// A regime-map document (`rattlelab map MAP.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapFile {
    /// Free text.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub notes: Option<String>,
    /// The base scenario (inline or preset name).
    pub scenario: BaseScenario,
    /// Horizontal axis.
    pub x: AxisFile,
    /// Vertical axis.
    pub y: AxisFile,
    /// Overrides of the run settings.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub run: Option<RunFile>,
}

/// A validated regime map.
#[derive(Debug, Clone, PartialEq)]
pub struct RegimeMap {
    /// Base scenario.
    pub(crate) base: Scenario,
    /// Axis parameters (x, y).
    pub(crate) parameters: (Parameter, Parameter),
    /// Axis values (x, y).
    pub(crate) values: (Vec<f64>, Vec<f64>),
}

impl RegimeMap {
    /// Base scenario.
    pub fn base(&self) -> &Scenario {
        &self.base
    }

    /// Axis parameters (x, y).
    pub fn parameters(&self) -> (Parameter, Parameter) {
        self.parameters
    }

    /// Axis values (x, y).
    pub fn values(&self) -> &(Vec<f64>, Vec<f64>) {
        &self.values
    }
}

impl MapFile {
    /// Validates the document.
    pub fn validate(&self) -> Result<RegimeMap, ParamError> {
        let base = resolve_base(&self.scenario, self.run.as_ref())?;
        let px = Parameter::parse(&self.x.parameter, "x.parameter")?;
        let py = Parameter::parse(&self.y.parameter, "y.parameter")?;
        if px == py {
            return Err(ParamError::Conflict {
                first: "x.parameter".into(),
                second: "y.parameter (the same parameter)".into(),
            });
        }
        let xs = linspace(self.x.from, self.x.to, self.x.steps, "x")?;
        let ys = linspace(self.y.from, self.y.to, self.y.steps, "y")?;
        if (xs.len() * ys.len()) as u64 > MAX_CELLS {
            return Err(ParamError::OutOfRange {
                field: "y.steps".into(),
                value: self.y.steps,
                allowed: crate::error::Allowed::words(format!(
                    "at most {MAX_CELLS} cells in all (x.steps × y.steps)"
                ))
                .with_upper(MAX_CELLS as f64, true, "")
                .whole_number(),
            });
        }
        let per_run = limits::Work::of_scenario(&base);
        let runs = (xs.len() * ys.len()) as u64;
        if limits::job_work(per_run, runs) > limits::MAX_JOB_WORK {
            let upper = limits::max_runs(per_run) / xs.len() as u64;
            return Err(limits::job_error(
                "y.steps",
                self.y.steps,
                upper,
                per_run,
                runs,
            ));
        }
        for (p, v) in (xs.iter().map(|&x| (px, x))).chain(ys.iter().map(|&y| (py, y))) {
            p.set(&base, v)?;
        }
        Ok(RegimeMap {
            base,
            parameters: (px, py),
            values: (xs, ys),
        })
    }
}
