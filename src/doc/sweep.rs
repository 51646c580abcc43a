//! The sweep and regime-map documents: a sweep varies one scalar of a base scenario
//! ([`Parameter`]) over `steps` values, cold or by continuation, in one or both directions; a
//! regime map runs a grid of two such parameters. [`SweepFile`] and [`MapFile`] are the documents
//! as written; [`Sweep`] and [`RegimeMap`] the validated forms that `crate::analysis::sweep`
//! runs. Every value of the range must be valid for the parameter, checked by the scenario's own
//! rules.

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

/// A sweepable scalar of a scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parameter {
    /// `pair.backlash`, m.
    Backlash,
    /// `pair.mass`, kg.
    Mass,
    /// `pair.drag_force`, N.
    DragForce,
    /// `pair.restitution`, –.
    Restitution,
    /// `pair.driver_radius`, m.
    DriverRadius,
    /// `excitation.period`, s.
    Period,
    /// `excitation.harmonics[k].amplitude`, rad/s.
    Amplitude(usize),
    /// `excitation.harmonics[k].phase`, rad.
    Phase(usize),
}

impl Parameter {
    /// Parses a name: `backlash`, `mass`, `drag_force`, `restitution`, `driver_radius`,
    /// `period`, `amplitude` (= harmonic 0), `harmonics[k].amplitude`, `harmonics[k].phase`
    /// (also with the `pair.` / `excitation.` prefixes).
    pub fn parse(name: &str, field: &str) -> Result<Self, ParamError> {
        let n = name
            .trim_start_matches("pair.")
            .trim_start_matches("excitation.");
        fn harmonic(rest: &str) -> Option<(usize, &str)> {
            let rest = rest.strip_prefix("harmonics[")?;
            let (k, rest) = rest.split_once("].")?;
            Some((k.parse().ok()?, rest))
        }
        Ok(match n {
            "backlash" => Parameter::Backlash,
            "mass" => Parameter::Mass,
            "drag_force" => Parameter::DragForce,
            "restitution" => Parameter::Restitution,
            "driver_radius" => Parameter::DriverRadius,
            "period" => Parameter::Period,
            "amplitude" => Parameter::Amplitude(0),
            "phase" => Parameter::Phase(0),
            other => match harmonic(other) {
                Some((k, "amplitude")) => Parameter::Amplitude(k),
                Some((k, "phase")) => Parameter::Phase(k),
                _ => {
                    return Err(ParamError::OutOfRange {
                        field: field.into(),
                        value: f64::NAN,
                        allowed: format!(
                            "one of backlash, mass, drag_force, restitution, driver_radius, \
                             period, harmonics[k].amplitude, harmonics[k].phase (got `{name}`)"
                        )
                        .into(),
                    })
                }
            },
        })
    }

    /// The scenario path of the parameter, e.g. `pair.backlash`.
    pub fn path(&self) -> String {
        match self {
            Parameter::Backlash => "pair.backlash".into(),
            Parameter::Mass => "pair.mass".into(),
            Parameter::DragForce => "pair.drag_force".into(),
            Parameter::Restitution => "pair.restitution".into(),
            Parameter::DriverRadius => "pair.driver_radius".into(),
            Parameter::Period => "excitation.period".into(),
            Parameter::Amplitude(k) => format!("excitation.harmonics[{k}].amplitude"),
            Parameter::Phase(k) => format!("excitation.harmonics[{k}].phase"),
        }
    }

    /// The SI unit of the parameter.
    pub fn unit(&self) -> &'static str {
        match self {
            Parameter::Backlash | Parameter::DriverRadius => "m",
            Parameter::Mass => "kg",
            Parameter::DragForce => "N",
            Parameter::Restitution => "",
            Parameter::Period => "s",
            Parameter::Amplitude(_) => "rad/s",
            Parameter::Phase(_) => "rad",
        }
    }

    /// The parameter's value in a scenario.
    pub fn get(&self, s: &Scenario) -> f64 {
        match *self {
            Parameter::Backlash => s.pair.backlash,
            Parameter::Mass => s.pair.mass,
            Parameter::DragForce => s.pair.drag_force,
            Parameter::Restitution => s.pair.restitution,
            Parameter::DriverRadius => s.pair.driver_radius,
            Parameter::Period => s.excitation.period,
            Parameter::Amplitude(k) => s
                .excitation
                .harmonics
                .get(k)
                .map_or(f64::NAN, |h| h.amplitude),
            Parameter::Phase(k) => s.excitation.harmonics.get(k).map_or(f64::NAN, |h| h.phase),
        }
    }

    /// A copy of `s` with the parameter set to `value`, validated (the error names the field).
    pub fn set(&self, s: &Scenario, value: f64) -> Result<Scenario, ParamError> {
        let mut f: ScenarioFile = s.to_file();
        let missing = |k: usize| ParamError::Missing {
            field: format!("excitation.harmonics[{k}]"),
            reason: " (the swept harmonic)".into(),
        };
        match *self {
            Parameter::Backlash => f.pair.backlash = value,
            Parameter::Mass => f.pair.mass = Some(value),
            Parameter::DragForce => f.pair.drag_force = Some(value),
            Parameter::Restitution => f.pair.restitution = value,
            Parameter::DriverRadius => f.pair.driver_radius = value,
            Parameter::Period => f.excitation.period = value,
            Parameter::Amplitude(k) => {
                f.excitation
                    .harmonics
                    .get_mut(k)
                    .ok_or_else(|| missing(k))?
                    .amplitude = value
            }
            Parameter::Phase(k) => {
                f.excitation
                    .harmonics
                    .get_mut(k)
                    .ok_or_else(|| missing(k))?
                    .phase = value
            }
        }
        f.validate()
    }
}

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

fn resolve_base(base: &BaseScenario, run: Option<&RunFile>) -> Result<Scenario, ParamError> {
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
    if steps.fract() != 0.0 || !(1.0..=f64::from(MAX_STEPS)).contains(&steps) {
        return Err(ParamError::OutOfRange {
            field: format!("{field}.steps").trim_start_matches('.').to_string(),
            value: steps,
            allowed: crate::error::Allowed::whole(1.0, MAX_STEPS as f64),
        });
    }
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
    /// valid for the parameter: the error names the field and the value), the limits.
    pub fn validate(&self) -> Result<Sweep, ParamError> {
        let base = resolve_base(&self.scenario, self.run.as_ref())?;
        let parameter = Parameter::parse(&self.parameter, "parameter")?;
        let values = linspace(self.from, self.to, self.steps, "")?;
        for v in [self.from, self.to] {
            parameter.set(&base, v)?;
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
        for (p, v) in [
            (px, self.x.from),
            (px, self.x.to),
            (py, self.y.from),
            (py, self.y.to),
        ] {
            p.set(&base, v)?;
        }
        Ok(RegimeMap {
            base,
            parameters: (px, py),
            values: (xs, ys),
        })
    }
}
