//! The scenario document of docs/formats.md: one idler-gear pair, its excitation and the run
//! settings, as JSON with SI units. [`ScenarioFile`] is the document as written (optional fields,
//! both forms of mass and drag); validating it gives the model's [`Scenario`], the type the
//! solver takes.
//!
//! Rules: unknown fields are errors that name the field; missing optional fields take the
//! documented defaults; giving both forms of one quantity (`mass` and `inertia`, `drag_force` and
//! `drag_torque`) is an error.

pub use super::engine::EngineFile;
use super::parse_file;
use crate::error::{finite, in_range, non_negative, positive, whole, Allowed, ParamError};
use crate::model::{Excitation, GearPair, Harmonic};
use serde::{Deserialize, Serialize};

pub use crate::model::scenario::{InitialState, RunSettings, Scenario, DEFAULT_CHATTER_FRACTION};

/// Default number of transient periods discarded before recording.
pub const DEFAULT_TRANSIENT_PERIODS: u32 = 200;
/// Default number of recorded periods.
pub const DEFAULT_RECORD_PERIODS: u32 = 100;
/// Default event budget of a run (impacts, stick starts and releases).
pub const DEFAULT_MAX_EVENTS: u64 = 2_000_000;
/// Largest number of periods (transient + recorded) a run may ask for.
pub const MAX_PERIODS: u64 = 10_000_000;
/// Largest event budget a document may set, events.
pub const MAX_EVENTS: f64 = 1.0e12;

impl RunFile {
    /// Lays the settings given in `over` on top of these (a document's `run` overrides).
    pub fn overlay(&mut self, over: &RunFile) {
        self.transient_periods = over.transient_periods.or(self.transient_periods);
        self.record_periods = over.record_periods.or(self.record_periods);
        self.chatter_speed = over.chatter_speed.or(self.chatter_speed);
        self.initial = over.initial.or(self.initial);
        self.max_events = over.max_events.or(self.max_events);
    }
}

/// The `pair` object as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct PairFile {
    /// Pitch radius of the driving gear R_d, m.
    pub driver_radius: f64,
    /// Equivalent mass of the idler, kg (or give `inertia` with `idler_radius`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<f64>,
    /// Moment of inertia of the idler I_g, kg·m² (with `idler_radius`; alternative to `mass`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia: Option<f64>,
    /// Pitch radius of the idler R_i, m (needed by `inertia` and `drag_torque`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub idler_radius: Option<f64>,
    /// Backlash j, m.
    pub backlash: f64,
    /// Coefficient of restitution r in [0, 1].
    pub restitution: f64,
    /// Drag force F on the idler tooth, N (or give `drag_torque` with `idler_radius`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_force: Option<f64>,
    /// Drag torque C on the idler, N·m (with `idler_radius`; alternative to `drag_force`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_torque: Option<f64>,
}

/// One harmonic as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HarmonicFile {
    /// Integer order n ≥ 1 (ω = order · 2π / period). Read as a number so that 1.5 or 0 get a
    /// message naming the field rather than a type error.
    pub order: f64,
    /// Angular-velocity amplitude H, rad/s.
    pub amplitude: f64,
    /// Phase φ, rad (default 0).
    #[serde(default)]
    pub phase: f64,
}

/// The `excitation` object as written: `period` and `harmonics`, or `engine` (the engine-order
/// form, [`EngineFile`]), or both when they agree (the normalised form keeps both).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExcitationFile {
    /// Base period T, s (required without `engine`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub period: Option<f64>,
    /// The harmonics of the driver's angular-velocity fluctuation (required without `engine`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub harmonics: Option<Vec<HarmonicFile>>,
    /// The engine-order form; the excitation is the one it gives, and a `period` or `harmonics`
    /// given beside it must agree with that (to 1e-9 relative).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub engine: Option<EngineFile>,
}

/// Relative tolerance within which a `period` or harmonic given beside `excitation.engine` agrees
/// with what the engine gives (a document's printed digits; the normalised form agrees exactly).
pub const ENGINE_AGREEMENT: f64 = 1e-9;

/// The `run` object as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct RunFile {
    /// Periods discarded before recording (default 200).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub transient_periods: Option<f64>,
    /// Periods recorded (default 100, at least 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub record_periods: Option<f64>,
    /// Chatter speed v_c, m/s (default `1e-3 · driver_radius · Σ amplitude`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub chatter_speed: Option<f64>,
    /// Initial relative state (default: resting on flank 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub initial: Option<InitialState>,
    /// Event budget (default 2 000 000).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_events: Option<f64>,
}

/// A scenario document as written (docs/formats.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// The idler-gear pair.
    pub pair: PairFile,
    /// The driver's excitation.
    pub excitation: ExcitationFile,
    /// Run settings (all optional).
    #[serde(default)]
    pub run: RunFile,
}

/// Resolves one quantity that may be given directly or as `other / idler_radius`.
fn either_form(
    direct: (&str, Option<f64>),
    scaled: (&str, Option<f64>),
    idler_radius: Option<f64>,
    power: i32,
) -> Result<Option<f64>, ParamError> {
    match (direct.1, scaled.1) {
        (Some(_), Some(_)) => Err(ParamError::Conflict {
            first: format!("pair.{}", direct.0),
            second: format!("pair.{}", scaled.0),
        }),
        (Some(v), None) => Ok(Some(v)),
        (None, Some(v)) => {
            let r = idler_radius.ok_or_else(|| ParamError::Missing {
                field: "pair.idler_radius".into(),
                reason: format!(" with pair.{}", scaled.0),
            })?;
            positive("pair.idler_radius", r, "m")?;
            Ok(Some(v / r.powi(power)))
        }
        (None, None) => Ok(None),
    }
}

impl PairFile {
    /// Validates the `pair` object into a [`GearPair`]: resolves `inertia` and `drag_torque`
    /// through `idler_radius`, then the pair's own rules ([`GearPair::new`]).
    pub fn validate(&self) -> Result<GearPair, ParamError> {
        let p = self;
        if let Some(i) = p.inertia {
            positive("pair.inertia", i, "kg·m²")?;
        }
        if let Some(c) = p.drag_torque {
            non_negative("pair.drag_torque", c, "N·m")?;
        }
        let mass = either_form(("mass", p.mass), ("inertia", p.inertia), p.idler_radius, 2)?
            .ok_or_else(|| ParamError::Missing {
                field: "pair.mass".into(),
                reason: " (or pair.inertia with pair.idler_radius)".into(),
            })?;
        let drag = either_form(
            ("drag_force", p.drag_force),
            ("drag_torque", p.drag_torque),
            p.idler_radius,
            1,
        )?
        .unwrap_or(0.0);
        if let Some(r) = p.idler_radius {
            positive("pair.idler_radius", r, "m")?;
        }
        GearPair::new(p.driver_radius, mass, p.backlash, p.restitution, drag)
    }
}

impl ExcitationFile {
    /// Validates the `excitation` object (paths `excitation.…`): the engine's excitation when
    /// `engine` is given (and the `period` and `harmonics` beside it must agree with it), else
    /// whole orders, then the excitation's own rules ([`Excitation::new`]).
    pub fn validate(&self) -> Result<Excitation, ParamError> {
        let Some(engine) = &self.engine else {
            let period = self.period.ok_or_else(|| ParamError::Missing {
                field: "excitation.period".into(),
                reason: " (or excitation.engine)".into(),
            })?;
            let harmonics = self
                .harmonics
                .as_deref()
                .ok_or_else(|| ParamError::Missing {
                    field: "excitation.harmonics".into(),
                    reason: " (or excitation.engine)".into(),
                })?;
            return harmonics_excitation(period, harmonics);
        };
        let x = engine.excitation("excitation.engine")?;
        self.check_agreement(&x)?;
        Ok(x)
    }

    /// A `period` or `harmonics` given beside `engine` must be what the engine gives, `x`
    /// (orders equal, the rest within [`ENGINE_AGREEMENT`]); the error names the field that
    /// differs and what the engine gives.
    fn check_agreement(&self, x: &Excitation) -> Result<(), ParamError> {
        let close = |a: f64, b: f64| (a - b).abs() <= ENGINE_AGREEMENT * a.abs().max(b.abs());
        let differ = |field: String, value: f64, expected: f64| ParamError::OutOfRange {
            field,
            value,
            allowed: Allowed::words(format!(
                "{expected}, as excitation.engine gives (give excitation.engine alone, or a \
                 period and harmonics that agree with it)"
            ))
            .with_lower(expected, true, "")
            .with_upper(expected, true, ""),
        };
        if let Some(p) = self.period {
            if !close(p, x.period()) {
                return Err(differ("excitation.period".into(), p, x.period()));
            }
        }
        let Some(hs) = &self.harmonics else {
            return Ok(());
        };
        let n = x.harmonics().len();
        if hs.len() != n {
            return Err(differ(
                "excitation.harmonics".into(),
                hs.len() as f64,
                n as f64,
            ));
        }
        for (k, (h, e)) in hs.iter().zip(x.harmonics()).enumerate() {
            let at = |f: &str| format!("excitation.harmonics[{k}].{f}");
            if h.order != f64::from(e.order) {
                return Err(differ(at("order"), h.order, f64::from(e.order)));
            }
            if !close(h.amplitude, e.amplitude) {
                return Err(differ(at("amplitude"), h.amplitude, e.amplitude));
            }
            if !close(h.phase, e.phase) {
                return Err(differ(at("phase"), h.phase, e.phase));
            }
        }
        Ok(())
    }
}

/// The excitation of a `period` (s) and `harmonics` as written (paths `excitation.…`).
fn harmonics_excitation(period: f64, harmonics: &[HarmonicFile]) -> Result<Excitation, ParamError> {
    let mut out = Vec::with_capacity(harmonics.len());
    for (k, h) in harmonics.iter().enumerate() {
        let order = whole(
            &format!("excitation.harmonics[{k}].order"),
            h.order,
            1.0,
            f64::from(crate::model::excitation::MAX_ORDER),
        )?;
        out.push(Harmonic {
            order: order as u32,
            amplitude: h.amplitude,
            phase: h.phase,
        });
    }
    Excitation::new(period, out)
}

impl RunFile {
    /// Validates the `run` object (paths `run.…`) with its defaults; `backlash` (m) bounds
    /// `run.initial.z` and `default_chatter_speed` (m/s) is used when `chatter_speed` is absent.
    pub fn validate(
        &self,
        backlash: f64,
        default_chatter_speed: f64,
    ) -> Result<RunSettings, ParamError> {
        let r = self;
        let (transient, record) = r.periods()?;
        let chatter_speed = non_negative(
            "run.chatter_speed",
            r.chatter_speed.unwrap_or(default_chatter_speed),
            "m/s",
        )?;
        let max_events = whole(
            "run.max_events",
            r.max_events.unwrap_or(DEFAULT_MAX_EVENTS as f64),
            1.0,
            MAX_EVENTS,
        )? as u64;
        if let Some(init) = r.initial {
            check_initial(init, backlash)?;
        }
        Ok(RunSettings {
            transient_periods: transient as u32,
            record_periods: record as u32,
            chatter_speed,
            chatter_speed_given: r.chatter_speed.is_some(),
            initial: r.initial,
            max_events,
        })
    }

    /// The transient and recorded periods with their defaults and limits.
    fn periods(&self) -> Result<(f64, f64), ParamError> {
        let transient = whole(
            "run.transient_periods",
            self.transient_periods
                .unwrap_or(f64::from(DEFAULT_TRANSIENT_PERIODS)),
            0.0,
            MAX_PERIODS as f64,
        )?;
        let record = whole(
            "run.record_periods",
            self.record_periods
                .unwrap_or(f64::from(DEFAULT_RECORD_PERIODS)),
            1.0,
            MAX_PERIODS as f64,
        )?;
        if transient + record > MAX_PERIODS as f64 {
            return Err(ParamError::OutOfRange {
                field: "run.record_periods".into(),
                value: record,
                allowed: crate::error::Allowed::words(format!(
                    "at most {} together with run.transient_periods",
                    MAX_PERIODS
                ))
                .with_upper(MAX_PERIODS as f64 - transient, true, "")
                .whole_number(),
            });
        }
        Ok((transient, record))
    }
}

/// A chatter speed of 0 is refused where the restitution r is strictly between 0 and 1: the
/// rebounds on a flank the drive presses form an infinite geometric sequence (each `r` times the
/// last) that ends only at a positive chatter speed, so such a run could never finish. (With
/// r = 0 the first rebound is 0 and sticks; with r = 1 the rebounds do not shrink.)
/// `chattering` says whether the restitution is (or may be) strictly between 0 and 1 and the idler
/// can move (an idler at rest without excitation never leaves its flank), and `what` names the
/// restitution in the message (`pair.restitution = 0.65`). A defaulted chatter speed is 0 only
/// without excitation amplitude; the message then says so.
pub(crate) fn check_chatter_speed(
    run: &RunSettings,
    chattering: bool,
    what: &str,
) -> Result<(), ParamError> {
    if run.chatter_speed == 0.0 && chattering {
        return Err(ParamError::OutOfRange {
            field: "run.chatter_speed".into(),
            value: 0.0,
            allowed: crate::error::Allowed::words(format!(
                "greater than 0 m/s{default} with {what}: with a restitution between 0 and 1 \
                 the rebounds on a pressed flank form an infinite geometric sequence, which ends \
                 only at a positive chatter speed",
                default = if run.chatter_speed_given {
                    ""
                } else {
                    " (its default, 1e-3 · R_d · Σ H_k, is 0 without excitation amplitude)"
                }
            ))
            .with_lower(0.0, false, "m/s"),
        });
    }
    Ok(())
}

/// `run.initial` must lie in the gap and, on a flank, not move into the tooth.
fn check_initial(init: InitialState, backlash: f64) -> Result<(), ParamError> {
    in_range("run.initial.z", init.z, 0.0, backlash, "m")?;
    finite("run.initial.z_dot", init.z_dot)?;
    if init.z == 0.0 && init.z_dot < 0.0 {
        return Err(ParamError::OutOfRange {
            field: "run.initial.z_dot".into(),
            value: init.z_dot,
            allowed: crate::error::Allowed::words(
                "at least 0 m/s when run.initial.z is 0 (resting on flank 0)",
            )
            .with_lower(0.0, true, "m/s"),
        });
    }
    if init.z == backlash && init.z_dot > 0.0 {
        return Err(ParamError::OutOfRange {
            field: "run.initial.z_dot".into(),
            value: init.z_dot,
            allowed: crate::error::Allowed::words(
                "at most 0 m/s when run.initial.z equals the backlash (flank 1)",
            )
            .with_upper(0.0, true, "m/s"),
        });
    }
    Ok(())
}

impl ScenarioFile {
    /// Validates the document into a [`Scenario`]; errors name the field and its range.
    pub fn validate(&self) -> Result<Scenario, ParamError> {
        Scenario::new(
            self.pair.validate()?,
            self.excitation.validate()?,
            &self.run,
        )
    }

    /// The document in normalised form ([`Scenario::to_file`] of the validated scenario) with an
    /// engine form kept beside the period and harmonics it gives (`strokes` spelled out), so
    /// that it validates back to the same scenario and still says where its harmonics came from.
    /// (A scenario derived from it, a sweep's value or a gearbox idler, has the harmonics only.)
    pub fn normalised(&self) -> Result<ScenarioFile, ParamError> {
        let mut f = self.validate()?.to_file();
        f.excitation.engine = self.excitation.engine.as_ref().map(EngineFile::normalised);
        Ok(f)
    }
}

impl Scenario {
    /// Builds a scenario from a validated pair and excitation and the run settings as written
    /// (defaults filled in and checked as in a document; the errors name `run.…`). The same
    /// scenario as a document with these values gives.
    pub fn new(pair: GearPair, excitation: Excitation, run: &RunFile) -> Result<Self, ParamError> {
        super::limits::check_drive(&pair, &excitation)?;
        let default_vc = DEFAULT_CHATTER_FRACTION * pair.driver_radius * excitation.amplitude_sum();
        let run = run.validate(pair.backlash, default_vc)?;
        let r = pair.restitution;
        // An idler at rest without excitation never leaves its flank: nothing can chatter.
        let moves = excitation.amplitude_sum() > 0.0 || run.initial.is_some();
        let chattering = r > 0.0 && r < 1.0 && moves;
        check_chatter_speed(&run, chattering, &format!("pair.restitution = {r}"))?;
        let s = Scenario {
            pair,
            excitation,
            run,
        };
        super::limits::check_run(&s)?;
        Ok(s)
    }

    /// Parses and validates a scenario from JSON text.
    pub fn from_json(json: &str) -> Result<Self, ParamError> {
        parse_file::<ScenarioFile>(json)?.validate()
    }

    /// The scenario as a document in its normalised form (mass and drag force, every run setting
    /// spelled out except a defaulted chatter speed, which stays absent so that it stays a
    /// default), which validates back to the same scenario.
    pub fn to_file(&self) -> ScenarioFile {
        ScenarioFile {
            pair: PairFile {
                driver_radius: self.pair.driver_radius,
                mass: Some(self.pair.mass),
                backlash: self.pair.backlash,
                restitution: self.pair.restitution,
                drag_force: Some(self.pair.drag_force),
                ..PairFile::default()
            },
            excitation: ExcitationFile {
                period: Some(self.excitation.period),
                harmonics: Some(
                    (self.excitation.harmonics.iter())
                        .map(|h| HarmonicFile {
                            order: f64::from(h.order),
                            amplitude: h.amplitude,
                            phase: h.phase,
                        })
                        .collect(),
                ),
                engine: None,
            },
            run: RunFile {
                transient_periods: Some(f64::from(self.run.transient_periods)),
                record_periods: Some(f64::from(self.run.record_periods)),
                chatter_speed: (self.run.chatter_speed_given).then_some(self.run.chatter_speed),
                initial: self.run.initial,
                max_events: Some(self.run.max_events as f64),
            },
        }
    }

    /// The normalised document as pretty JSON text.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(&self.to_file()).expect("a scenario always serialises")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_constructor_and_the_document_give_the_same_scenario() {
        let file: ScenarioFile =
            parse_file(crate::doc::presets::preset("table1").unwrap()).unwrap();
        let s = file.validate().unwrap();
        let pair = *s.pair();
        let built = Scenario::new(pair, s.excitation().clone(), &file.run).unwrap();
        assert_eq!(built, s);
        // The run rules are the document's: zero recorded periods is rejected by its path.
        let bad = RunFile {
            record_periods: Some(0.0),
            ..RunFile::default()
        };
        let e = Scenario::new(pair, s.excitation().clone(), &bad).unwrap_err();
        assert_eq!(e.field(), "run.record_periods");
    }
}
