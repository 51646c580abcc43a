//! The motion type of a run (docs/model.md section 3): impacts per period on each flank, the period n
//! of the stroboscopic sequence, whether the orbit sticks (superstable), and the Lyapunov
//! exponents of the stroboscopic map — so that chaos is told apart from a long period by a
//! number, not by eye.

use crate::solver::Simulation;
use serde::Serialize;

/// What kind of motion a run settled into.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MotionClass {
    /// No impact in the recorded window.
    NoImpact,
    /// Periodic (period n) and sticking: superstable.
    PeriodicSticking,
    /// Periodic without sticking.
    Periodic,
    /// Not periodic (up to the detector's maximum n), largest exponent > 0: chaotic.
    Chaotic,
    /// Not periodic, largest exponent ≤ 0 or undefined (a long period, quasi-periodic, or a
    /// transient not yet settled).
    Aperiodic,
}

/// The motion summary of one run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MotionType {
    /// Classification.
    pub class: MotionClass,
    /// Reported impacts per period, both flanks.
    pub impacts_per_period: f64,
    /// Reported impacts per period on flank 0 and on flank 1.
    pub impacts_per_period_by_flank: [f64; 2],
    /// Period n of the stroboscopic sequence, `None` when not periodic.
    pub period: Option<u32>,
    /// Whether the idler sticks in the recorded window (then the orbit is superstable).
    pub sticks: bool,
    /// Largest Lyapunov exponent of the stroboscopic map, nepers per period (`None` when
    /// superstable: −∞).
    pub lyapunov_per_period: Option<f64>,
    /// The same in nepers per second.
    pub lyapunov_per_second: Option<f64>,
    /// Recorded periods left out of the Lyapunov average because an impact grazed exactly there
    /// (approach speed 0: the map has no linearisation); written only when not 0.
    #[serde(skip_serializing_if = "is_zero")]
    pub lyapunov_graze_periods: u64,
    /// Largest impact-intensity magnitude, N·s.
    pub max_abs_intensity: f64,
}

fn is_zero(n: &u64) -> bool {
    *n == 0
}

impl MotionType {
    /// The motion type of a finished run.
    pub fn of(sim: &Simulation) -> Self {
        let periods = (sim.record_end - sim.record_start) / sim.trajectory.drive.period;
        let periods = periods.round().max(1.0);
        let mut by_flank = [0.0; 2];
        for i in &sim.impacts {
            by_flank[usize::from(i.flank.min(1))] += 1.0;
        }
        by_flank = by_flank.map(|c| c / periods);
        let lyap = sim.lyapunov.per_period.map(|l| l[0]);
        let sticks = sim.lyapunov.superstable;
        let class = if sim.impacts.is_empty() {
            MotionClass::NoImpact
        } else if sim.summary.period.is_some() {
            if sticks {
                MotionClass::PeriodicSticking
            } else {
                MotionClass::Periodic
            }
        } else if lyap.is_some_and(|l| l > 0.0) {
            MotionClass::Chaotic
        } else {
            MotionClass::Aperiodic
        };
        Self {
            class,
            impacts_per_period: sim.summary.impacts_per_period,
            impacts_per_period_by_flank: by_flank,
            period: sim.summary.period,
            sticks,
            lyapunov_per_period: lyap,
            lyapunov_per_second: lyap.map(|l| l / sim.trajectory.drive.period),
            lyapunov_graze_periods: sim.lyapunov.graze_periods,
            max_abs_intensity: sim.summary.max_abs_intensity,
        }
    }
}
