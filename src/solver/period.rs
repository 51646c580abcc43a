//! The stroboscopic sequence `s_k = (z, ż)` at `t = kT` and its period n.
//!
//! The sequence is period-n when `|z_{k+n} − z_k| ≤ 1e-6 · backlash` and
//! `|ż_{k+n} − ż_k| ≤ 1e-6 · v_s` for every k of the recorded window (v_s is the driver's
//! pitch-line velocity amplitude `R_d Σ H_k`), and the contact flags agree, for the smallest such
//! n up to [`MAX_PERIOD`] and at most half the recorded periods (so that at least two whole
//! repetitions are seen). The state at a period boundary determines the rest of the motion, so a
//! repeating stroboscopic state is a repeating motion.
//!
//! `Strobe` is the consumer of the event stream that collects the sequence over the recorded
//! window and detects its period at the end of the run.

use super::drive::Drive;
use super::stepper::Event;
use serde::Serialize;

/// Largest period n the detector looks for.
pub const MAX_PERIOD: usize = 32;
/// Tolerance of the period test, relative to the backlash and the driver's velocity amplitude.
pub const PERIOD_TOL: f64 = 1e-6;

/// The relative state at one period boundary.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StrobePoint {
    /// Time t = kT, s.
    pub t: f64,
    /// Gap z in [0, backlash], m.
    pub z: f64,
    /// Gap rate ż, m/s.
    pub z_dot: f64,
    /// Whether the idler rests on a flank at that instant.
    pub contact: bool,
}

/// Smallest n ≤ min(MAX_PERIOD, (len − 1)/2) for which the sequence repeats every n points
/// within tolerance; `None` when it does not. `backlash` in m, `velocity_scale` in m/s.
pub fn detect_period(seq: &[StrobePoint], backlash: f64, velocity_scale: f64) -> Option<u32> {
    let tz = PERIOD_TOL * backlash;
    let tv = PERIOD_TOL * velocity_scale.max(f64::MIN_POSITIVE);
    let steps = seq.len().saturating_sub(1);
    let n_max = MAX_PERIOD.min(steps / 2);
    (1..=n_max)
        .find(|&n| {
            seq.iter().zip(&seq[n..]).all(|(a, b)| {
                (a.z - b.z).abs() <= tz && (a.z_dot - b.z_dot).abs() <= tv && a.contact == b.contact
            })
        })
        .map(|n| n as u32)
}

/// Observer: the stroboscopic sequence of the recorded window (the state at every period
/// boundary `k_rec ≤ k ≤ k_end`) and its velocity scale.
pub(crate) struct Strobe {
    period: f64,
    k_rec: u64,
    k_end: u64,
    backlash: f64,
    /// max(R_d Σ H_k, the largest |ż| of the sequence so far), m/s.
    velocity_scale: f64,
    points: Vec<StrobePoint>,
}

impl Strobe {
    /// For a run over periods `k_end` of which the first `k_rec` are transient.
    pub fn new(drive: &Drive, k_rec: u64, k_end: u64) -> Self {
        Self {
            period: drive.period,
            k_rec,
            k_end,
            backlash: drive.backlash,
            velocity_scale: drive.harmonics.iter().map(|h| h.vel).sum(),
            points: Vec::new(),
        }
    }

    pub fn observe(&mut self, e: &Event) {
        if let Event::PeriodBoundary {
            period: k,
            z,
            z_dot,
            contact,
        } = *e
        {
            if k >= self.k_rec && k <= self.k_end {
                self.points.push(StrobePoint {
                    t: k as f64 * self.period + 0.0,
                    z,
                    z_dot,
                    contact,
                });
                self.velocity_scale = self.velocity_scale.max(z_dot.abs());
            }
        }
    }

    /// The sequence and its period n (`None` when not periodic).
    pub fn finish(self) -> (Vec<StrobePoint>, Option<u32>) {
        let n = detect_period(&self.points, self.backlash, self.velocity_scale);
        (self.points, n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn seq(values: &[f64]) -> Vec<StrobePoint> {
        values
            .iter()
            .enumerate()
            .map(|(k, &z)| StrobePoint {
                t: k as f64,
                z,
                z_dot: 0.0,
                contact: false,
            })
            .collect()
    }

    #[test]
    fn finds_periods_one_two_three() {
        let base = [0.1, 0.2, 0.35];
        for n in 1..=3 {
            let v: Vec<f64> = (0..40).map(|k| base[k % n]).collect();
            assert_eq!(detect_period(&seq(&v), 1.0, 1.0), Some(n as u32));
        }
    }

    #[test]
    fn chaotic_logistic_sequence_is_not_periodic() {
        let mut x = 0.3;
        let v: Vec<f64> = (0..100)
            .map(|_| {
                x = 4.0 * x * (1.0 - x);
                x
            })
            .collect();
        assert_eq!(detect_period(&seq(&v), 1.0, 1.0), None);
    }

    #[test]
    fn needs_two_repetitions() {
        // 0..5 then repeat once: 9 steps cannot confirm a period of 5.
        let v: Vec<f64> = (0..10).map(|k| (k % 5) as f64 * 0.1).collect();
        assert_eq!(detect_period(&seq(&v), 1.0, 1.0), None);
        let v: Vec<f64> = (0..11).map(|k| (k % 5) as f64 * 0.1).collect();
        assert_eq!(detect_period(&seq(&v), 1.0, 1.0), Some(5));
    }
}
