//! Rattle metrics of a run (docs/model.md section 3, "Rattle metrics"): beside the paper's
//! largest impact intensity, the impact rate, the RMS intensity and the dissipated impact power
//! `P = (1/Δt) Σ ½ m (1 − r²) u_k²` over the recorded window, the chatter tails included, and the
//! sound pressure level of paper (11) when noise constants are given.
//!
//! The rule, as implemented:
//!
//! - Δt is the recorded time, `record_periods · T` s.
//! - The impacts are the reported impacts of the recorded window (the `impacts` of `simulate`):
//!   impact rate = their number / Δt, RMS and largest |I| over them (0 without impacts).
//! - Each reported impact with approach speed u dissipates `½ m (1 − r²) u²` (the relative
//!   kinetic energy lost against the driver, which restitution does not affect).
//! - A complete chatter summarised into a stick ends in an unresolved tail after its last reported
//!   impact, of rebound speed v: the tail's impacts have approach speeds v, r v, r² v, … and
//!   dissipate `Σ ½ m (1 − r²) r^{2i} v² = ½ m v²`, all the relative kinetic energy that is left.
//!   It is included (so P hardly depends on the chatter speed, which only moves impacts between
//!   the list and the tail), and reported on its own as `tail_power_w`. v is read from the stick's
//!   tail impulse `J = m (1 + r) v / (1 − r)`; a tail counts when its stick starts (its
//!   accumulation time) inside the recorded window, `record_start ≤ start < record_end`.

use crate::model::Scenario;
use crate::solver::Simulation;
use serde::{Deserialize, Serialize};

/// The rattle metrics of one run over its recorded window.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Metrics {
    /// Reported impacts per second of recorded time, Hz.
    pub impact_rate_hz: f64,
    /// Root mean square of the reported impacts' intensities, N·s (0 without impacts).
    pub rms_intensity_ns: f64,
    /// Largest |I| of the reported impacts, N·s (0 without impacts).
    pub max_abs_intensity_ns: f64,
    /// Dissipated impact power `(1/Δt) Σ ½ m (1 − r²) u_k²`, W, the chatter tails included.
    pub dissipated_power_w: f64,
    /// The part of `dissipated_power_w` from the chatter tails, `(1/Δt) Σ ½ m v²` over the
    /// sticks that start in the window (v the rebound speed of a chatter's last reported impact), W.
    pub tail_power_w: f64,
    /// Sound pressure level of paper (11), `10 lg(k I_max + 10^(0.1 L_basic))` dB, when noise
    /// constants are given (the gearbox's idlers), absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spl_db: Option<f64>,
}

impl Metrics {
    /// The metrics of `sim`, a run of scenario `s` (its mass, restitution, period and recorded
    /// periods), without a sound pressure level.
    pub fn of(sim: &Simulation, s: &Scenario) -> Self {
        let (m, r) = (s.pair().mass, s.pair().restitution);
        let dt = f64::from(s.run().record_periods) * s.excitation().period();
        let n = sim.impacts.len();
        let (mut sum_i2, mut max_i, mut energy) = (0.0, 0.0_f64, 0.0);
        for i in &sim.impacts {
            sum_i2 += i.intensity * i.intensity;
            max_i = max_i.max(i.intensity.abs());
            energy += 0.5 * m * (1.0 - r * r) * i.relative_speed * i.relative_speed;
        }
        // A fold from +0 (an empty `sum` of f64 is −0).
        let tail = (sim.sticks.iter())
            .filter(|st| st.start >= sim.record_start && st.start < sim.record_end)
            .fold(0.0, |a, st| a + tail_energy(st.tail_impulse, m, r));
        Self {
            impact_rate_hz: n as f64 / dt,
            rms_intensity_ns: if n == 0 {
                0.0
            } else {
                (sum_i2 / n as f64).sqrt()
            },
            max_abs_intensity_ns: max_i,
            dissipated_power_w: (energy + tail) / dt,
            tail_power_w: tail / dt,
            spl_db: None,
        }
    }

    /// The same metrics with the sound pressure level of paper (11), `spl_db` in dB (computed by
    /// the caller from its noise constants and `max_abs_intensity_ns`, e.g. a gearbox idler's
    /// level).
    pub fn with_spl(self, spl_db: f64) -> Self {
        Self {
            spl_db: Some(spl_db),
            ..self
        }
    }
}

/// The energy a chatter tail of impulse `j` (N·s, signed) dissipates, J: `½ m v²` with the rebound
/// speed `v = |j| (1 − r) / (m (1 + r))` of its last reported impact (0 without a tail).
pub fn tail_energy(j: f64, m: f64, r: f64) -> f64 {
    if j == 0.0 {
        return 0.0;
    }
    let v = j.abs() * (1.0 - r) / (m * (1.0 + r));
    0.5 * m * v * v
}
