//! A layshaft gearbox (paper section 4.1, Table 2; MODEL.md section 4): stages of a fixed gear and
//! an idler gear on the input or the output shaft, one input-shaft excitation, the noise
//! constants. [`GearboxFile`] is the JSON document as written (SI units, unknown fields are
//! errors); [`Gearbox`] is the validated model.
//!
//! In working speed e the idler of stage e is locked to its shaft and every other idler rattles.
//! Rigid kinematics give the output shaft's fluctuation as the input's times
//! `z_in,e / z_out,e` (the teeth of stage e on the input and on the output shaft). An idler on the
//! output shaft is driven by its fixed gear on the input shaft (`ẏ = R_fixed Ω_in`, the same in
//! every speed); an idler on the input shaft by its fixed gear on the output shaft
//! (`ẏ = R_fixed Ω_in z_in,e / z_out,e`).

use crate::error::{finite, non_negative, positive, ParamError};
use crate::model::{Excitation, GearPair, Harmonic};
use crate::scenario::{
    parse_file, ExcitationFile, HarmonicFile, InitialState, RunFile, RunSettings, Scenario,
    ScenarioFile,
};
use serde::{Deserialize, Serialize};

/// Which shaft an idler turns on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Shaft {
    /// The input shaft (carries the excitation); its idler is driven from the output shaft.
    Input,
    /// The output shaft; its idler is driven from the input shaft.
    Output,
}

/// One stage as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StageFile {
    /// A name shown in results (default `"1"`, `"2"`, … by position).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// The shaft the idler turns on: `"input"` or `"output"`.
    pub idler_shaft: Shaft,
    /// Teeth of the fixed gear.
    pub fixed_teeth: f64,
    /// Teeth of the idler gear.
    pub idler_teeth: f64,
    /// Pitch radius of the fixed (driving) gear, m (default: the centre distance split in the
    /// teeth ratio).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fixed_radius: Option<f64>,
    /// Pitch radius of the idler, m (default: as `fixed_radius`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub idler_radius: Option<f64>,
    /// Equivalent mass of the idler on its pitch line, kg (or give `inertia`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<f64>,
    /// Idler inertia, kg·m² (m = I / R_i²).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia: Option<f64>,
    /// Backlash, m.
    pub backlash: f64,
    /// Coefficient of restitution in [0, 1].
    pub restitution: f64,
    /// Constant drag force on the idler tooth, N, ≥ 0 (or give `drag_torque`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_force: Option<f64>,
    /// Constant drag torque, N·m (F = C / R_i).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_torque: Option<f64>,
    /// Optional signed drag force per working speed, N (one entry per speed; the entry of the
    /// stage's own speed is ignored and may be `null`). Positive drag decelerates the idler
    /// (it rests on flank 0 at the start); negative drag drags it forward (flank 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_force_by_speed: Option<Vec<Option<f64>>>,
}

/// One engine order of the input-shaft excitation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EngineOrderFile {
    /// Engine order per crankshaft revolution (a multiple of 0.5: the four-stroke cycle of two
    /// revolutions is the base period).
    pub order: f64,
    /// Angular-velocity amplitude, rad/s.
    pub amplitude: f64,
    /// Phase, rad (default 0).
    #[serde(default)]
    pub phase: f64,
}

/// The input-shaft excitation built from the engine: a four-stroke engine at `rpm`, base period
/// one cycle `T = 120 / rpm` s, so engine order `o` is harmonic `2o` of the cycle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EngineFile {
    /// Engine speed, rpm.
    pub rpm: f64,
    /// Number of cylinders (the firing order per revolution is `cylinders / 2`).
    pub cylinders: f64,
    /// The engine orders. Default: the firing order alone with `firing_amplitude`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orders: Option<Vec<EngineOrderFile>>,
    /// Amplitude of the firing order when `orders` is not given, rad/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub firing_amplitude: Option<f64>,
}

/// The noise constants of paper (11).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoiseFile {
    /// Correction factor k of paper (11), 1/(N·s) on the sound-intensity scale.
    pub k: f64,
    /// Basic sound pressure level L_basic, dB.
    pub l_basic: f64,
}

/// A gearbox document as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearboxFile {
    /// Free text shown with the preset (its assumptions).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub notes: Option<String>,
    /// Centre distance between input and output shaft, m: the default for pitch radii.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub center_distance: Option<f64>,
    /// The stages; stage e is engaged in working speed e.
    pub stages: Vec<StageFile>,
    /// Input-shaft angular-velocity fluctuation (or give `engine`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub excitation: Option<ExcitationFile>,
    /// The excitation built from the engine (alternative to `excitation`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub engine: Option<EngineFile>,
    /// Noise constants.
    pub noise: NoiseFile,
    /// Run settings of every idler simulation (as in a scenario; `initial` is not allowed).
    #[serde(default)]
    pub run: RunFile,
}

/// A validated stage.
#[derive(Debug, Clone, PartialEq)]
pub struct Stage {
    /// Name shown in results.
    pub name: String,
    /// Shaft of the idler.
    pub idler_shaft: Shaft,
    /// Teeth of the fixed gear.
    pub fixed_teeth: u32,
    /// Teeth of the idler.
    pub idler_teeth: u32,
    /// Pitch radius of the fixed gear, m.
    pub fixed_radius: f64,
    /// Pitch radius of the idler, m.
    pub idler_radius: f64,
    /// Equivalent mass of the idler, kg.
    pub mass: f64,
    /// Backlash, m.
    pub backlash: f64,
    /// Restitution, –.
    pub restitution: f64,
    /// Drag force in each working speed, N (signed; index e − 1).
    pub drag_by_speed: Vec<f64>,
}

impl Stage {
    /// Teeth of this stage on the input shaft and on the output shaft.
    pub fn teeth_in_out(&self) -> (u32, u32) {
        match self.idler_shaft {
            Shaft::Input => (self.idler_teeth, self.fixed_teeth),
            Shaft::Output => (self.fixed_teeth, self.idler_teeth),
        }
    }
}

/// A validated gearbox.
#[derive(Debug, Clone, PartialEq)]
pub struct Gearbox {
    /// The stages; stage e (1-based) is engaged in working speed e.
    pub stages: Vec<Stage>,
    /// Input-shaft excitation Ω_in.
    pub excitation: Excitation,
    /// Noise correction factor k, 1/(N·s).
    pub k: f64,
    /// Basic level L_basic, dB.
    pub l_basic: f64,
    /// Run settings of every idler simulation.
    pub run: RunSettings,
    /// The document's notes.
    pub notes: Option<String>,
}

fn whole(field: &str, v: f64, min: f64) -> Result<u32, ParamError> {
    finite(field, v)?;
    if v.fract() != 0.0 || v < min || v > 1e6 {
        return Err(ParamError::OutOfRange {
            field: field.into(),
            value: v,
            allowed: crate::error::Allowed::whole_at_least(min).with_upper(1e6, true, ""),
        });
    }
    Ok(v as u32)
}

impl EngineFile {
    fn excitation(&self) -> Result<Excitation, ParamError> {
        let rpm = positive("engine.rpm", self.rpm, "rpm")?;
        let cyl = whole("engine.cylinders", self.cylinders, 1.0)?;
        let orders = match (&self.orders, self.firing_amplitude) {
            (Some(_), Some(_)) => {
                return Err(ParamError::Conflict {
                    first: "engine.orders".into(),
                    second: "engine.firing_amplitude".into(),
                })
            }
            (Some(o), None) => o.clone(),
            (None, Some(a)) => vec![EngineOrderFile {
                order: f64::from(cyl) / 2.0,
                amplitude: a,
                phase: 0.0,
            }],
            (None, None) => {
                return Err(ParamError::Missing {
                    field: "engine.orders".into(),
                    reason: " (or engine.firing_amplitude)".into(),
                })
            }
        };
        let mut harmonics = Vec::new();
        for (i, o) in orders.iter().enumerate() {
            let f = format!("engine.orders[{i}].order");
            finite(&f, o.order)?;
            let n = 2.0 * o.order;
            if n.fract() != 0.0 || n < 1.0 {
                return Err(ParamError::OutOfRange {
                    field: f,
                    value: o.order,
                    allowed: crate::error::Allowed::words(
                        "a positive multiple of 0.5 (per crankshaft revolution)",
                    )
                    .with_lower(0.5, true, ""),
                });
            }
            harmonics.push(Harmonic {
                order: n as u32,
                amplitude: o.amplitude,
                phase: o.phase,
            });
        }
        Excitation::new(120.0 / rpm, harmonics).map_err(|e| rename(e, "excitation", "engine"))
    }
}

fn rename(e: ParamError, from: &str, to: &str) -> ParamError {
    let fix = |s: String| s.replacen(from, to, 1);
    match e {
        ParamError::NotFinite { field, value } => ParamError::NotFinite {
            field: fix(field),
            value,
        },
        ParamError::OutOfRange {
            field,
            value,
            allowed,
        } => ParamError::OutOfRange {
            field: fix(field),
            value,
            allowed,
        },
        other => other,
    }
}

impl GearboxFile {
    /// Validates the document; errors name the stage and the field (`stages[2].backlash`).
    pub fn validate(&self) -> Result<Gearbox, ParamError> {
        let n = self.stages.len();
        if n < 2 {
            return Err(ParamError::OutOfRange {
                field: "stages".into(),
                value: n as f64,
                allowed: crate::error::Allowed::words("at least 2 stages")
                    .with_lower(2.0, true, "")
                    .whole_number(),
            });
        }
        if let Some(a) = self.center_distance {
            positive("center_distance", a, "m")?;
        }
        let mut stages = Vec::with_capacity(n);
        for (i, st) in self.stages.iter().enumerate() {
            let p = |f: &str| format!("stages[{i}].{f}");
            let zf = whole(&p("fixed_teeth"), st.fixed_teeth, 1.0)?;
            let zi = whole(&p("idler_teeth"), st.idler_teeth, 1.0)?;
            let split = |z: u32| {
                self.center_distance
                    .map(|a| a * f64::from(z) / f64::from(zf + zi))
            };
            let rf = st
                .fixed_radius
                .or(split(zf))
                .ok_or_else(|| ParamError::Missing {
                    field: p("fixed_radius"),
                    reason: " (or center_distance)".into(),
                })?;
            let ri = st
                .idler_radius
                .or(split(zi))
                .ok_or_else(|| ParamError::Missing {
                    field: p("idler_radius"),
                    reason: " (or center_distance)".into(),
                })?;
            positive(&p("fixed_radius"), rf, "m")?;
            positive(&p("idler_radius"), ri, "m")?;
            let mass = match (st.mass, st.inertia) {
                (Some(_), Some(_)) => {
                    return Err(ParamError::Conflict {
                        first: p("mass"),
                        second: p("inertia"),
                    })
                }
                (Some(m), None) => m,
                (None, Some(i)) => positive(&p("inertia"), i, "kg·m²")? / (ri * ri),
                (None, None) => {
                    return Err(ParamError::Missing {
                        field: p("mass"),
                        reason: " (or inertia)".into(),
                    })
                }
            };
            let drag = match (st.drag_force, st.drag_torque) {
                (Some(_), Some(_)) => {
                    return Err(ParamError::Conflict {
                        first: p("drag_force"),
                        second: p("drag_torque"),
                    })
                }
                (Some(f), None) => f,
                (None, Some(c)) => non_negative(&p("drag_torque"), c, "N·m")? / ri,
                (None, None) => 0.0,
            };
            // Reuse the pair's checks for the common fields, naming them by stage.
            let pair = GearPair::new(rf, mass, st.backlash, st.restitution, drag)
                .map_err(|e| rename(e, "pair.", &format!("stages[{i}].")))?;
            let mut drag_by_speed = vec![pair.drag_force; n];
            if let Some(by) = &st.drag_force_by_speed {
                if by.len() != n {
                    return Err(ParamError::OutOfRange {
                        field: p("drag_force_by_speed"),
                        value: by.len() as f64,
                        allowed: crate::error::Allowed::words(format!(
                            "one entry per working speed ({n})"
                        ))
                        .with_lower(n as f64, true, "")
                        .with_upper(n as f64, true, "")
                        .whole_number(),
                    });
                }
                for (e, v) in by.iter().enumerate() {
                    match v {
                        Some(v) => {
                            drag_by_speed[e] =
                                finite(&format!("{}[{e}]", p("drag_force_by_speed")), *v)?
                        }
                        None if e != i => {
                            return Err(ParamError::Missing {
                                field: format!("{}[{e}]", p("drag_force_by_speed")),
                                reason: " (only the stage's own speed may be null)".into(),
                            })
                        }
                        None => {}
                    }
                }
            }
            stages.push(Stage {
                name: st.name.clone().unwrap_or_else(|| format!("{}", i + 1)),
                idler_shaft: st.idler_shaft,
                fixed_teeth: zf,
                idler_teeth: zi,
                fixed_radius: rf,
                idler_radius: ri,
                mass: pair.mass,
                backlash: pair.backlash,
                restitution: pair.restitution,
                drag_by_speed,
            });
        }
        let excitation = match (&self.excitation, &self.engine) {
            (Some(_), Some(_)) => {
                return Err(ParamError::Conflict {
                    first: "excitation".into(),
                    second: "engine".into(),
                })
            }
            (Some(x), None) => {
                // Validate through the scenario path so the harmonic checks are shared.
                let probe = ScenarioFile {
                    pair: crate::scenario::PairFile {
                        driver_radius: 1.0,
                        mass: Some(1.0),
                        backlash: 1.0,
                        restitution: 0.5,
                        ..Default::default()
                    },
                    excitation: x.clone(),
                    run: RunFile::default(),
                };
                probe.validate()?.excitation
            }
            (None, Some(e)) => e.excitation()?,
            (None, None) => {
                return Err(ParamError::Missing {
                    field: "excitation".into(),
                    reason: " (or engine)".into(),
                })
            }
        };
        let k = non_negative("noise.k", self.noise.k, "per N·s")?;
        let l_basic = finite("noise.l_basic", self.noise.l_basic)?;
        if self.run.initial.is_some() {
            return Err(ParamError::OutOfRange {
                field: "run.initial".into(),
                value: f64::NAN,
                allowed:
                    "not given: every idler starts at rest on the flank its drag presses it onto"
                        .into(),
            });
        }
        // Run settings through the scenario path (defaults and limits shared); the chatter speed
        // default depends on each idler's drive, so it is kept unset here.
        let probe = ScenarioFile {
            pair: crate::scenario::PairFile {
                driver_radius: 1.0,
                mass: Some(1.0),
                backlash: 1.0,
                restitution: 0.5,
                ..Default::default()
            },
            excitation: ExcitationFile {
                period: 1.0,
                harmonics: vec![HarmonicFile {
                    order: 1.0,
                    amplitude: 1.0,
                    phase: 0.0,
                }],
            },
            run: self.run.clone(),
        };
        let mut run = probe.validate()?.run;
        if self.run.chatter_speed.is_none() {
            run.chatter_speed = f64::NAN; // per idler: 1e-3 · R_d · Σ H of its own drive
        }
        Ok(Gearbox {
            stages,
            excitation,
            k,
            l_basic,
            run,
            notes: self.notes.clone(),
        })
    }
}

impl Gearbox {
    /// Parses and validates a gearbox from JSON text.
    pub fn from_json(json: &str) -> Result<Self, ParamError> {
        parse_file::<GearboxFile>(json)?.validate()
    }

    /// Number of working speeds (= stages).
    pub fn speeds(&self) -> usize {
        self.stages.len()
    }

    /// Speed ratio of working speed `e` (1-based): output-shaft over input-shaft angular
    /// velocity, `z_in,e / z_out,e`.
    pub fn ratio(&self, e: usize) -> f64 {
        let (zi, zo) = self.stages[e - 1].teeth_in_out();
        f64::from(zi) / f64::from(zo)
    }

    /// The single-pair scenario of stage `i`'s idler (1-based) rattling in working speed `e`
    /// (1-based, `e ≠ i`): its fixed gear's pitch radius, the excitation it sees (the input's, or
    /// the input's times the engaged ratio for an idler on the input shaft), its drag in that
    /// speed, and a start at rest on the flank the drag presses it onto.
    pub fn idler_scenario(&self, i: usize, e: usize) -> Scenario {
        let st = &self.stages[i - 1];
        let scale = match st.idler_shaft {
            Shaft::Output => 1.0,
            Shaft::Input => self.ratio(e),
        };
        let harmonics = self
            .excitation
            .harmonics
            .iter()
            .map(|h| Harmonic {
                amplitude: h.amplitude * scale,
                ..*h
            })
            .collect();
        let excitation = Excitation {
            period: self.excitation.period,
            harmonics,
        };
        let drag = st.drag_by_speed[e - 1];
        let mut run = self.run;
        if run.chatter_speed.is_nan() {
            run.chatter_speed = crate::scenario::DEFAULT_CHATTER_FRACTION
                * st.fixed_radius
                * excitation.amplitude_sum();
        }
        if drag < 0.0 {
            run.initial = Some(InitialState {
                z: st.backlash,
                z_dot: 0.0,
            });
        }
        Scenario {
            pair: GearPair {
                driver_radius: st.fixed_radius,
                mass: st.mass,
                backlash: st.backlash,
                restitution: st.restitution,
                drag_force: drag,
            },
            excitation,
            run,
        }
    }
}
