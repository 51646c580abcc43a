//! The serialisable run report of docs/formats.md (`rattlelab simulate` output, the JS API's
//! result): impacts, sticks and the summary, plus CSV renderings with units in the headers.

use crate::analysis::motion::MotionType;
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
}

impl From<&Simulation> for SimulationReport {
    fn from(s: &Simulation) -> Self {
        Self {
            impacts: s.impacts.clone(),
            sticks: s.sticks.clone(),
            summary: s.summary,
            motion: MotionType::of(s),
        }
    }
}

impl SimulationReport {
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
