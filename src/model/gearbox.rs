//! A layshaft gearbox (paper section 4.1, Table 2; docs/model.md section 4): stages of a fixed gear and
//! an idler gear on the input or the output shaft, one input-shaft excitation, the noise
//! constants. [`Gearbox`] is the validated model; its document, `GearboxFile`, is in
//! [`crate::doc::gearbox`].
//!
//! In working speed e the idler of stage e is locked to its shaft and every other idler rattles.
//! Rigid kinematics give the output shaft's fluctuation as the input's times
//! `z_in,e / z_out,e` (the teeth of stage e on the input and on the output shaft). An idler on the
//! output shaft is driven by its fixed gear on the input shaft (`ẏ = R_fixed Ω_in`, the same in
//! every speed); an idler on the input shaft by its fixed gear on the output shaft
//! (`ẏ = R_fixed Ω_in z_in,e / z_out,e`).

use super::scenario::{InitialState, RunSettings, Scenario, DEFAULT_CHATTER_FRACTION};
use super::{Excitation, GearPair, Harmonic};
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

/// How a stage's drag follows a change of its idler's mass through a parameter path
/// (`stages[i].mass`: an optimisation, a sweep, a sensitivity study). docs/model.md section 4.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum DragLaw {
    /// The drag force F (N) stays: the paper's constant drag (the default).
    #[default]
    Force,
    /// The drag torque C = F·R_i (N·m) stays. It differs from `Force` only when the idler radius
    /// changes, which no parameter path does, so under a mass change it keeps F as `Force` does.
    Torque,
    /// The drag deceleration F/m (m/s²) stays: F = a·m with a = F/m at the values before the
    /// change, in every working speed (`drag_force_by_speed` entries scale the same way).
    Deceleration,
}

impl DragLaw {
    /// The document name: `force`, `torque` or `deceleration`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Force => "force",
            Self::Torque => "torque",
            Self::Deceleration => "deceleration",
        }
    }
}

/// A validated stage.
#[derive(Debug, Clone, PartialEq)]
pub struct Stage {
    /// Name shown in results.
    pub(crate) name: String,
    /// Shaft of the idler.
    pub(crate) idler_shaft: Shaft,
    /// Teeth of the fixed gear.
    pub(crate) fixed_teeth: u32,
    /// Teeth of the idler.
    pub(crate) idler_teeth: u32,
    /// Pitch radius of the fixed gear, m.
    pub(crate) fixed_radius: f64,
    /// Pitch radius of the idler, m.
    pub(crate) idler_radius: f64,
    /// Equivalent mass of the idler, kg.
    pub(crate) mass: f64,
    /// Backlash, m.
    pub(crate) backlash: f64,
    /// Restitution, –.
    pub(crate) restitution: f64,
    /// Drag force in each working speed, N (signed; index e − 1).
    pub(crate) drag_by_speed: Vec<f64>,
    /// How the drag follows a change of the mass.
    pub(crate) drag_law: DragLaw,
}

impl Stage {
    /// Name shown in results.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Shaft of the idler.
    pub fn idler_shaft(&self) -> Shaft {
        self.idler_shaft
    }

    /// Teeth of the fixed gear.
    pub fn fixed_teeth(&self) -> u32 {
        self.fixed_teeth
    }

    /// Teeth of the idler.
    pub fn idler_teeth(&self) -> u32 {
        self.idler_teeth
    }

    /// Pitch radius of the fixed gear, m.
    pub fn fixed_radius(&self) -> f64 {
        self.fixed_radius
    }

    /// Pitch radius of the idler, m.
    pub fn idler_radius(&self) -> f64 {
        self.idler_radius
    }

    /// Equivalent mass of the idler, kg.
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// Backlash, m.
    pub fn backlash(&self) -> f64 {
        self.backlash
    }

    /// Restitution, –.
    pub fn restitution(&self) -> f64 {
        self.restitution
    }

    /// Drag force in each working speed, N (signed; index e − 1).
    pub fn drag_by_speed(&self) -> &[f64] {
        &self.drag_by_speed
    }

    /// How the drag follows a change of the mass.
    pub fn drag_law(&self) -> DragLaw {
        self.drag_law
    }

    /// Sets the idler's equivalent mass to `mass` (kg, assumed valid: > 0 and finite) and its
    /// drag by the stage's [`DragLaw`]: under `Deceleration` every speed's drag force is scaled
    /// by `mass / old mass` (F/m stays), under `Force` and `Torque` it stays.
    pub fn set_mass(&mut self, mass: f64) {
        if self.drag_law == DragLaw::Deceleration {
            let scale = mass / self.mass;
            self.drag_by_speed.iter_mut().for_each(|d| *d *= scale);
        }
        self.mass = mass;
    }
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
    pub(crate) stages: Vec<Stage>,
    /// Input-shaft excitation Ω_in.
    pub(crate) excitation: Excitation,
    /// Noise correction factor k, 1/(N·s).
    pub(crate) k: f64,
    /// Basic level L_basic, dB.
    pub(crate) l_basic: f64,
    /// Run settings of every idler simulation.
    pub(crate) run: RunSettings,
    /// The document's notes.
    pub(crate) notes: Option<String>,
}

impl Gearbox {
    /// This gearbox with the noise correction factor k set to `k`, 1/(N·s) (finite, >= 0; the
    /// error names `noise.k`), e.g. after calibrating k to a measured level.
    pub fn with_k(mut self, k: f64) -> Result<Self, crate::error::ParamError> {
        self.k = check_k("noise.k", k)?;
        Ok(self)
    }

    /// This gearbox with both noise constants set: k in 1/(N·s) (finite, >= 0) and L_basic in dB
    /// (from −200 to 200), by the document's rules (errors name `noise.k`, `noise.l_basic`),
    /// e.g. after fitting them to target totals.
    pub fn with_noise(mut self, k: f64, l_basic: f64) -> Result<Self, crate::error::ParamError> {
        self.k = check_k("noise.k", k)?;
        self.l_basic = check_l_basic("noise.l_basic", l_basic)?;
        Ok(self)
    }

    /// The stages; stage e (1-based) is engaged in working speed e.
    pub fn stages(&self) -> &[Stage] {
        &self.stages
    }

    /// Input-shaft excitation Ω_in.
    pub fn excitation(&self) -> &Excitation {
        &self.excitation
    }

    /// Noise correction factor k, 1/(N·s).
    pub fn k(&self) -> f64 {
        self.k
    }

    /// Basic level L_basic, dB.
    pub fn l_basic(&self) -> f64 {
        self.l_basic
    }

    /// Run settings of every idler simulation.
    pub fn run(&self) -> &RunSettings {
        &self.run
    }

    /// The document's notes.
    pub fn notes(&self) -> Option<&str> {
        self.notes.as_deref()
    }
}

impl Gearbox {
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
        if !run.chatter_speed_given {
            run.chatter_speed =
                DEFAULT_CHATTER_FRACTION * st.fixed_radius * excitation.amplitude_sum();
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

/// The noise correction factor k of paper (11): finite and >= 0 (1/(N·s)); the rule of a
/// gearbox document's `noise.k` and of [`Gearbox::with_k`].
pub(crate) fn check_k(field: &str, k: f64) -> Result<f64, crate::error::ParamError> {
    crate::error::non_negative(field, k, "per N·s")
}

/// Lowest basic level L_basic a gearbox may have, dB (see [`MAX_L_BASIC`]).
pub const MIN_L_BASIC: f64 = -200.0;
/// Highest basic level L_basic a gearbox may have, dB. Sound pressure levels in air lie far
/// inside ±200 dB (about 194 dB is the largest an undistorted wave can have); beyond, a level no
/// longer means a sound.
pub const MAX_L_BASIC: f64 = 200.0;

/// The basic level L_basic of paper (11): from −200 to 200 dB; the rule of a gearbox document's
/// `noise.l_basic` and of [`Gearbox::with_noise`].
pub(crate) fn check_l_basic(field: &str, l: f64) -> Result<f64, crate::error::ParamError> {
    crate::error::in_range(field, l, MIN_L_BASIC, MAX_L_BASIC, "dB")
}
