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
            Self::Period => f.excitation.period = Some(value),
            Self::Amplitude(k) => {
                (f.excitation.harmonics.iter_mut().flatten())
                    .nth(k)
                    .ok_or_else(|| missing(k))?
                    .amplitude = value
            }
            Self::Phase(k) => {
                (f.excitation.harmonics.iter_mut().flatten())
                    .nth(k)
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
    /// bounds up front, by the model's rule for the quantity); a parameter the gearbox lacks is
    /// ignored. A stage's mass is set with its drag law ([`crate::model::gearbox::Stage::set_mass`]):
    /// under `"deceleration"` the stage's drag forces scale with the mass.
    pub fn set_gearbox(&self, g: &mut Gearbox, v: f64) {
        match *self {
            Self::Stage(i, q) => {
                let Some(s) = g.stages.get_mut(i) else { return };
                match q {
                    PairQuantity::Mass => s.set_mass(v),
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
        if let Self::Stage(_, PairQuantity::Restitution) = *self {
            // The design ranges over restitutions strictly between its bounds.
            let what = format!("{} varied by {field}", self.path());
            crate::doc::scenario::check_chatter_speed(&g.run, true, &what)?;
        }
        match *self {
            Self::Stage(_, q) => q.check(field, v).map(|_| ()),
            _ => crate::model::excitation::check_amplitude(field, v).map(|_| ()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::doc::presets::{lookup, GEARBOX_PRESETS};
    use PairQuantity::*;

    fn table2() -> Gearbox {
        Gearbox::from_json(lookup(GEARBOX_PRESETS, "table2-gearbox").unwrap()).unwrap()
    }

    #[test]
    fn every_path_reads_back_as_its_parameter() {
        let scenario = [
            Parameter::Pair(Backlash),
            Parameter::Pair(Mass),
            Parameter::Pair(DragForce),
            Parameter::Pair(Restitution),
            Parameter::Pair(DriverRadius),
            Parameter::Period,
            Parameter::Amplitude(2),
            Parameter::Phase(1),
        ];
        for p in scenario {
            assert_eq!(
                Parameter::parse(&p.path(), "parameter"),
                Ok(p),
                "{}",
                p.path()
            );
        }
        for q in [Backlash, Mass, DragForce, Restitution] {
            let p = Parameter::Stage(3, q);
            assert_eq!(p.path(), format!("stages[3].{}", q.name()));
            assert_eq!(Parameter::parse_gearbox(&p.path(), "v"), Ok(p));
            // A stage quantity has the unit of the same quantity of a pair.
            assert_eq!(p.unit(), Parameter::Pair(q).unit());
        }
        let h = Parameter::Amplitude(0);
        assert_eq!(Parameter::parse_gearbox(&h.path(), "v"), Ok(h));
        assert!(Parameter::parse_gearbox("pair.mass", "v").is_err());
    }

    #[test]
    fn a_variable_bound_obeys_the_same_rule_as_the_stage_field() {
        // The gearbox document rejects a stage backlash of -0.1 mm with the pair's rule; a
        // design variable's bound of -0.1 mm on that backlash is rejected by the same rule.
        let mut doc: serde_json::Value =
            serde_json::from_str(lookup(GEARBOX_PRESETS, "table2-gearbox").unwrap()).unwrap();
        doc["stages"][1]["backlash"] = serde_json::json!(-1e-4);
        let from_doc = Gearbox::from_json(&doc.to_string()).unwrap_err();
        let from_bound = Parameter::Stage(1, Backlash)
            .check(&table2(), -1e-4, "stages[1].backlash")
            .unwrap_err();
        assert_eq!(from_doc, from_bound);
        assert_eq!(from_doc.detail().lower, Some(0.0));
        assert_eq!(from_doc.detail().unit, "m");
        // A stage the gearbox does not have is named as missing.
        let e = Parameter::Stage(9, Mass).check(&table2(), 0.2, "variables[0].lower");
        assert!(matches!(e, Err(ParamError::Missing { field, .. }) if field == "stages[9].mass"));
    }

    #[test]
    fn setting_a_scenario_parameter_validates_the_result() {
        let s = Scenario::from_json(crate::doc::presets::preset("table1").unwrap()).unwrap();
        let t = Parameter::Pair(Backlash).set(&s, 2e-4).unwrap();
        assert_eq!(Parameter::Pair(Backlash).get(&t), 2e-4);
        let e = Parameter::Pair(Backlash).set(&s, -2e-4).unwrap_err();
        assert_eq!(e.field(), "pair.backlash");
        assert!(Parameter::Stage(0, Mass).set(&s, 0.2).is_err());
    }
}
