//! Phase map (paper Fig. 14b), Poincaré map (Fig. 14c) and impact map of a run, from the exact
//! dense output.

use crate::solver::Simulation;
use serde::Serialize;

/// Series of a run's maps, all SI.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Maps {
    /// Phase map: gap z (m) at uniformly spaced times over the recorded window.
    pub phase_z: Vec<f64>,
    /// Phase map: gap rate ż (m/s) at the same times.
    pub phase_z_dot: Vec<f64>,
    /// Phase map: idler displacement x (m).
    pub phase_x: Vec<f64>,
    /// Phase map: idler velocity ẋ (m/s).
    pub phase_x_dot: Vec<f64>,
    /// Poincaré section at t = kT: gap z (m).
    pub poincare_z: Vec<f64>,
    /// Poincaré section: gap rate ż (m/s).
    pub poincare_z_dot: Vec<f64>,
    /// Poincaré section: idler displacement x (m).
    pub poincare_x: Vec<f64>,
    /// Poincaré section: idler velocity ẋ (m/s).
    pub poincare_x_dot: Vec<f64>,
    /// Impact map: impact phase in `[0, T)` (s), the solver's (period, phase) time
    /// ([`crate::solver::Impact::phase`]), not `t mod T` of the absolute time.
    pub impact_phase: Vec<f64>,
    /// Impact map: approach speed ẋ⁻ − ẏ (m/s).
    pub impact_relative_speed: Vec<f64>,
    /// Impact map: intensity (N·s).
    pub impact_intensity: Vec<f64>,
    /// Impact map: flank (0 or 1).
    pub impact_flank: Vec<u8>,
}

/// The maps of a run that kept its trajectory; the phase map has `samples_per_period` samples per
/// recorded period.
pub fn maps(sim: &Simulation, samples_per_period: usize) -> Maps {
    let t_p = sim.trajectory.drive.period;
    let periods = ((sim.record_end - sim.record_start) / t_p).round() as usize;
    let phase = sim.trajectory.sample_uniform(
        sim.record_start,
        sim.record_end,
        periods * samples_per_period,
    );
    let strobe: Vec<_> = sim
        .strobe
        .iter()
        .map(|p| {
            let tau = 0.0; // strobe points are at period boundaries: phase 0
            let y = sim.trajectory.drive.y(tau);
            let yd = sim.trajectory.drive.y_dot(tau);
            (p.z, p.z_dot, y + p.z, yd + p.z_dot)
        })
        .collect();
    Maps {
        phase_z: phase.iter().map(|s| s.z).collect(),
        phase_z_dot: phase.iter().map(|s| s.z_dot).collect(),
        phase_x: phase.iter().map(|s| s.x).collect(),
        phase_x_dot: phase.iter().map(|s| s.x_dot).collect(),
        poincare_z: strobe.iter().map(|s| s.0).collect(),
        poincare_z_dot: strobe.iter().map(|s| s.1).collect(),
        poincare_x: strobe.iter().map(|s| s.2).collect(),
        poincare_x_dot: strobe.iter().map(|s| s.3).collect(),
        impact_phase: sim.impacts.iter().map(|i| i.phase).collect(),
        impact_relative_speed: sim.impacts.iter().map(|i| i.relative_speed).collect(),
        impact_intensity: sim.impacts.iter().map(|i| i.intensity).collect(),
        impact_flank: sim.impacts.iter().map(|i| i.flank).collect(),
    }
}
