//! The serialisable run report of docs/formats.md (`rattlelab simulate` output, the JS API's
//! result): impacts, sticks, the summary, the motion type and the rattle metrics, plus CSV
//! renderings with units in the headers.

use crate::analysis::metrics::Metrics;
use crate::analysis::motion::MotionType;
use crate::model::Scenario;
use crate::solver::{Impact, Simulation, Stick, Summary};
use serde::Serialize;
use std::fmt::Write;

/// `{ impacts, sticks, summary }` exactly as docs/formats.md names the fields.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimulationReport {
    /// Every impact in the recorded window, in time order.
    pub impacts: Vec<Impact>,
    /// Every sticking interval overlapping the recorded window.
    pub sticks: Vec<Stick>,
    /// Impacts per period, largest |intensity| (N·s), period n.
    pub summary: Summary,
    /// Motion type: per-flank impacts per period, sticking, Lyapunov exponent (an extension of
    /// the documented output).
    pub motion: MotionType,
    /// Rattle metrics: impact rate (Hz), RMS and largest |I| (N·s), dissipated power (W).
    pub metrics: Metrics,
}

impl SimulationReport {
    /// The report of `sim`, a run of scenario `s` (whose mass, restitution and recorded time the
    /// metrics need).
    pub fn of(sim: &Simulation, s: &Scenario) -> Self {
        Self {
            impacts: sim.impacts.clone(),
            sticks: sim.sticks.clone(),
            summary: sim.summary,
            motion: MotionType::of(sim),
            metrics: Metrics::of(sim, s),
        }
    }

    /// The impacts as CSV: `t_s,flank,intensity_Ns,x_m,relative_speed_m_per_s`.
    pub fn impacts_csv(&self) -> String {
        let mut out = String::from("t_s,flank,intensity_Ns,x_m,relative_speed_m_per_s\n");
        for i in &self.impacts {
            let _ = writeln!(
                out,
                "{},{},{},{},{}",
                i.t, i.flank, i.intensity, i.x, i.relative_speed
            );
        }
        out
    }
}
