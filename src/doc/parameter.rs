//! The one path type of the documents' scalar quantities: what a sweep or a regime map varies in
//! a scenario (`pair.backlash`, `excitation.harmonics[0].amplitude`, …) and what an optimisation
//! varies in a gearbox (`stages[2].mass`, `excitation.harmonics[0].amplitude`). A [`Parameter`]
//! knows its document path and SI unit, reads and sets itself in a scenario or a gearbox, and
//! checks a value by the model's own rule for the quantity.

use crate::error::ParamError;
use crate::model::gearbox::Gearbox;
use crate::model::pair::{
    check_backlash, check_drag_force, check_driver_radius, check_mass, check_restitution,
};
use crate::model::Scenario;

/// A quantity of one idler-gear pair: a scenario's `pair.…` or a gearbox stage's `stages[i].…`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PairQuantity {
    /// Backlash j, m.
    Backlash,
    /// Equivalent mass m, kg.
    Mass,
    /// Drag force F, N (a gearbox stage: in every working speed).
    DragForce,
    /// Coefficient of restitution r, –.
    Restitution,
    /// Pitch radius of the driving gear R_d, m (scenarios only).
    DriverRadius,
}

impl PairQuantity {
    /// The field name, e.g. `backlash`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Backlash => "backlash",
            Self::Mass => "mass",
            Self::DragForce => "drag_force",
            Self::Restitution => "restitution",
            Self::DriverRadius => "driver_radius",
        }
    }

    /// The SI unit.
    pub fn unit(self) -> &'static str {
        match self {
            Self::Backlash | Self::DriverRadius => "m",
            Self::Mass => "kg",
            Self::DragForce => "N",
            Self::Restitution => "",
        }
    }

    /// The model's rule for the quantity (the one [`crate::model::GearPair::new`] applies).
    fn check(self, field: &str, v: f64) -> Result<f64, ParamError> {
        match self {
            Self::Backlash => check_backlash(field, v),
            Self::Mass => check_mass(field, v),
            Self::DragForce => check_drag_force(field, v),
            Self::Restitution => check_restitution(field, v),
            Self::DriverRadius => check_driver_radius(field, v),
        }
    }
}

/// A scalar a document varies, by its path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parameter {
    /// `pair.<quantity>` of a scenario.
    Pair(PairQuantity),
    /// `stages[i].<quantity>` of a gearbox (i 0-based).
    Stage(usize, PairQuantity),
    /// `excitation.period`, s.
    Period,
    /// `excitation.harmonics[k].amplitude`, rad/s (a scenario's driver, a gearbox's input shaft).
    Amplitude(usize),
    /// `excitation.harmonics[k].phase`, rad.
    Phase(usize),
}

/// `harmonics[k].rest` → `(k, rest)`.
fn indexed<'a>(s: &'a str, prefix: &str) -> Option<(usize, &'a str)> {
    let rest = s.strip_prefix(prefix)?;
    let (i, rest) = rest.split_once("].")?;
    Some((i.parse().ok()?, rest))
}

impl Parameter {
    /// Parses a scenario parameter: `backlash`, `mass`, `drag_force`, `restitution`,
    /// `driver_radius`, `period`, `amplitude` (= harmonic 0), `harmonics[k].amplitude`,
    /// `harmonics[k].phase` (also with the `pair.` / `excitation.` prefixes); `field` names the
    /// document field in errors.
    pub fn parse(name: &str, field: &str) -> Result<Self, ParamError> {
        use PairQuantity::*;
        let n = name
            .trim_start_matches("pair.")
            .trim_start_matches("excitation.");
        Ok(match n {
            "backlash" => Self::Pair(Backlash),
            "mass" => Self::Pair(Mass),
            "drag_force" => Self::Pair(DragForce),
            "restitution" => Self::Pair(Restitution),
            "driver_radius" => Self::Pair(DriverRadius),
            "period" => Self::Period,
            "amplitude" => Self::Amplitude(0),
            "phase" => Self::Phase(0),
            other => match indexed(other, "harmonics[") {
                Some((k, "amplitude")) => Self::Amplitude(k),
                Some((k, "phase")) => Self::Phase(k),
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

    /// Parses a gearbox design variable: `stages[i].mass|backlash|drag_force|restitution` or
    /// `excitation.harmonics[k].amplitude` (also `amplitude` for harmonic 0); `field` names the
    /// document field in errors.
    pub fn parse_gearbox(name: &str, field: &str) -> Result<Self, ParamError> {
        use PairQuantity::*;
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
                "mass" => Self::Stage(i, Mass),
                "backlash" => Self::Stage(i, Backlash),
                "drag_force" => Self::Stage(i, DragForce),
                "restitution" => Self::Stage(i, Restitution),
                _ => return Err(bad()),
            });
        }
        let h = name.trim_start_matches("excitation.");
        match indexed(h, "harmonics[") {
            Some((k, "amplitude")) => Ok(Self::Amplitude(k)),
            _ => Err(bad()),
        }
    }

    /// The document path, e.g. `pair.backlash`, `stages[2].mass`.
    pub fn path(&self) -> String {
        match self {
            Self::Pair(q) => format!("pair.{}", q.name()),
            Self::Stage(i, q) => format!("stages[{i}].{}", q.name()),
            Self::Period => "excitation.period".into(),
            Self::Amplitude(k) => format!("excitation.harmonics[{k}].amplitude"),
            Self::Phase(k) => format!("excitation.harmonics[{k}].phase"),
        }
    }

    /// The SI unit.
    pub fn unit(&self) -> &'static str {
        match self {
            Self::Pair(q) | Self::Stage(_, q) => q.unit(),
            Self::Period => "s",
            Self::Amplitude(_) => "rad/s",
            Self::Phase(_) => "rad",
        }
    }

    /// The parameter's value in a scenario, SI (NaN for a gearbox stage's parameter or a
    /// harmonic the scenario lacks).
    pub fn get(&self, s: &Scenario) -> f64 {
        let p = &s.pair;
        match *self {
            Self::Pair(q) => match q {
                PairQuantity::Backlash => p.backlash,
                PairQuantity::Mass => p.mass,
                PairQuantity::DragForce => p.drag_force,
                PairQuantity::Restitution => p.restitution,
                PairQuantity::DriverRadius => p.driver_radius,
            },
            Self::Stage(..) => f64::NAN,
            Self::Period => s.excitation.period,
            Self::Amplitude(k) => (s.excitation.harmonics.get(k)).map_or(f64::NAN, |h| h.amplitude),
            Self::Phase(k) => s.excitation.harmonics.get(k).map_or(f64::NAN, |h| h.phase),
        }
    }

    /// A copy of `s` with the parameter set to `value`, validated as a document (the error names
    /// the field).
    pub fn set(&self, s: &Scenario, value: f64) -> Result<Scenario, ParamError> {
        let mut f = s.to_file();
        let missing = |k: usize| ParamError::Missing {
            field: format!("excitation.harmonics[{k}]"),
            reason: " (the swept harmonic)".into(),
        };
        match *self {
            Self::Pair(q) => match q {
                PairQuantity::Backlash => f.pair.backlash = value,
                PairQuantity::Mass => f.pair.mass = Some(value),
                PairQuantity::DragForce => f.pair.drag_force = Some(value),
                PairQuantity::Restitution => f.pair.restitution = value,
                PairQuantity::DriverRadius => f.pair.driver_radius = value,
            },
            Self::Stage(..) => {
                return Err(ParamError::Missing {
                    field: self.path(),
                    reason: " (a gearbox field, not a scenario's)".into(),
                })
            }
            Self::Period => f.excitation.period = value,
            Self::Amplitude(k) => {
                f.excitation
                    .harmonics
                    .get_mut(k)
                    .ok_or_else(|| missing(k))?
                    .amplitude = value
            }
            Self::Phase(k) => {
                f.excitation
                    .harmonics
                    .get_mut(k)
                    .ok_or_else(|| missing(k))?
                    .phase = value
            }
        }
        f.validate()
    }

    /// The value in a gearbox, SI (NaN when the stage or harmonic does not exist, or for a
    /// parameter a gearbox does not have).
    pub fn get_gearbox(&self, g: &Gearbox) -> f64 {
        match *self {
            Self::Stage(i, q) => g.stages.get(i).map_or(f64::NAN, |s| match q {
                PairQuantity::Mass => s.mass,
                PairQuantity::Backlash => s.backlash,
                PairQuantity::DragForce => s.drag_by_speed[0],
                PairQuantity::Restitution => s.restitution,
                PairQuantity::DriverRadius => s.fixed_radius,
            }),
            Self::Amplitude(k) => g
                .excitation
                .harmonics
                .get(k)
                .map_or(f64::NAN, |h| h.amplitude),
            Self::Pair(_) | Self::Period | Self::Phase(_) => f64::NAN,
        }
    }

    /// Sets the value in a gearbox, SI. The value is assumed valid (an optimisation checks its
    /// bounds up front with [`Parameter::check`]); a parameter the gearbox lacks is ignored.
    pub fn set_gearbox(&self, g: &mut Gearbox, v: f64) {
        match *self {
            Self::Stage(i, q) => {
                let Some(s) = g.stages.get_mut(i) else { return };
                match q {
                    PairQuantity::Mass => s.mass = v,
                    PairQuantity::Backlash => s.backlash = v,
                    PairQuantity::DragForce => s.drag_by_speed.iter_mut().for_each(|d| *d = v),
                    PairQuantity::Restitution => s.restitution = v,
                    PairQuantity::DriverRadius => s.fixed_radius = v,
                }
            }
            Self::Amplitude(k) => {
                if let Some(h) = g.excitation.harmonics.get_mut(k) {
                    h.amplitude = v;
                }
            }
            Self::Pair(_) | Self::Period | Self::Phase(_) => {}
        }
    }

    /// Checks that `v` is a valid value of this parameter in `g` (the error names `field`):
    /// the parameter must exist, and `v` obey the model's own rule for the quantity.
    pub(crate) fn check(&self, g: &Gearbox, v: f64, field: &str) -> Result<(), ParamError> {
        let exists = match *self {
            Self::Amplitude(k) => k < g.excitation.harmonics.len(),
            Self::Stage(i, _) => i < g.stages.len(),
            Self::Pair(_) | Self::Period | Self::Phase(_) => false,
        };
        if !exists {
            return Err(ParamError::Missing {
                field: self.path(),
                reason: format!(" (named by {field})"),
            });
        }
        match *self {
            Self::Stage(_, q) => q.check(field, v).map(|_| ()),
            _ => crate::model::excitation::check_amplitude(field, v).map(|_| ()),
        }
    }
}
