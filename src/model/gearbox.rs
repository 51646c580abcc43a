//! A layshaft gearbox (paper section 4.1, Table 2; MODEL.md section 4): stages of a fixed gear and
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
        if run.chatter_speed.is_nan() {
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
