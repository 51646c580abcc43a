//! The stroboscopic sequence `s_k = (z, ż)` at `t = kT` and its period n.
//!
//! The sequence is period-n when `|z_{k+n} − z_k| ≤ 1e-6 · backlash` and
//! `|ż_{k+n} − ż_k| ≤ 1e-6 · v_s` for every k of the recorded window (v_s is the driver's
//! pitch-line velocity amplitude `R_d Σ H_k`), and the contact flags agree, for the smallest such
//! n up to [`MAX_PERIOD`] and at most half the recorded periods (so that at least two whole
//! repetitions are seen). The state at a period boundary determines the rest of the motion, so a
//! repeating stroboscopic state is a repeating motion.
//!
//! **A strobe at an impact samples the post-impact state**, the state the stroboscopic map
//! continues from. An impact within [`AT_BOUNDARY`]` · T` of a boundary kT (the solver's time
//! accuracy) is an impact at kT: one just before it is already behind the boundary's state; for
//! one just after it (or exactly at it: the stream reports the boundary first, with the
//! approaching state), the strobe takes the rebound `(flank, −r ż⁻)`, or rest on the flank when a
//! chatter or stick starts there. At the run's last boundary, which no later event follows, the
//! flight from it is searched for such an impact. So a period-1 orbit whose impacts sit on the
//! strobe times is period 1, whichever side of kT rounding puts each impact.
//!
//! `Strobe` is the consumer of the event stream that collects the sequence over the recorded
//! window and detects its period at the end of the run.

use super::drive::Drive;
use super::stepper::{Event, Stepper};
use serde::Serialize;

/// Largest period n the detector looks for.
pub const MAX_PERIOD: usize = 32;
/// Tolerance of the period test, relative to the backlash and the driver's velocity amplitude.
pub const PERIOD_TOL: f64 = 1e-6;
/// An impact within `AT_BOUNDARY · T` of a period boundary (either side) is at the boundary: the
/// strobe there samples its post-impact state, and it belongs to the period that starts there
/// (see [`crate::solver::Impact::phase`]). It is the solver's impact-time accuracy.
pub const AT_BOUNDARY: f64 = 1e-12;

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
/// boundary `k_rec ≤ k ≤ k_end`, post-impact at an impact there).
pub(crate) struct Strobe {
    period: f64,
    k_rec: u64,
    k_end: u64,
    backlash: f64,
    restitution: f64,
    /// R_d Σ H_k, m/s.
    velocity_scale: f64,
    points: Vec<StrobePoint>,
    /// Period index of the last point, while events at its boundary can still change it.
    open: Option<u64>,
}

impl Strobe {
    /// For a run over periods `k_end` of which the first `k_rec` are transient, with
    /// restitution `restitution`.
    pub fn new(drive: &Drive, restitution: f64, k_rec: u64, k_end: u64) -> Self {
        Self {
            period: drive.period,
            k_rec,
            k_end,
            backlash: drive.backlash,
            restitution,
            velocity_scale: drive.harmonics.iter().map(|h| h.vel).sum(),
            points: Vec::new(),
            open: None,
        }
    }

    pub fn observe(&mut self, e: &Event) {
        match *e {
            Event::PeriodBoundary {
                period: k,
                z,
                z_dot,
                contact,
            } => {
                self.open = None;
                if k >= self.k_rec && k <= self.k_end {
                    self.points.push(StrobePoint {
                        t: k as f64 * self.period + 0.0,
                        z,
                        z_dot,
                        contact,
                    });
                    self.open = Some(k);
                }
            }
            Event::Impact {
                period,
                phase,
                flank,
                relative_speed,
                ..
            } if self.at_open_boundary(period, phase) => {
                let z = if flank == 0 { 0.0 } else { self.backlash };
                self.set_last(z, -self.restitution * relative_speed, false);
            }
            Event::Chatter {
                period,
                phase,
                flank,
                ..
            }
            | Event::StickStart {
                period,
                phase,
                flank,
                ..
            } if self.at_open_boundary(period, phase) => {
                let z = if flank == 0 { 0.0 } else { self.backlash };
                self.set_last(z, 0.0, true);
            }
            _ => {}
        }
    }

    /// Whether an event at `(period, phase)` happens at the boundary of the last point.
    fn at_open_boundary(&self, period: u64, phase: f64) -> bool {
        self.open == Some(period) && phase <= AT_BOUNDARY * self.period
    }

    fn set_last(&mut self, z: f64, z_dot: f64, contact: bool) {
        if let Some(p) = self.points.last_mut() {
            *p = StrobePoint {
                z,
                z_dot,
                contact,
                ..*p
            };
        }
    }

    /// Period `k` repeats `template` (see [`Event::Repeat`]): its events at the boundary.
    pub fn repeat(&mut self, template: &[Event], k: u64) {
        let w = AT_BOUNDARY * self.period;
        for e in template {
            let phase = match *e {
                Event::Segment(s) => s.phase,
                Event::Impact { phase, .. }
                | Event::Chatter { phase, .. }
                | Event::StickStart { phase, .. }
                | Event::Release { phase, .. } => phase,
                _ => 0.0,
            };
            if phase > w {
                break; // the template is in time order: nothing later is at the boundary
            }
            self.observe(&e.in_period(k));
        }
    }

    /// At the run's last boundary (in flight, not followed by any event of the run): the
    /// impacts within `AT_BOUNDARY · T` after it, from a search of the flight that continues.
    fn look_past_end(&mut self, st: &Stepper) {
        let Some(&last) = self.points.last() else {
            return;
        };
        if self.open != Some(self.k_end) || last.contact {
            return;
        }
        let d = st.drive();
        let w = AT_BOUNDARY * self.period;
        let reach = last.z_dot.abs() * w + 0.5 * (d.acc_bound + d.drag_acc.abs()) * w * w;
        if last.z > reach && self.backlash - last.z > reach {
            return; // no flank within reach before the tolerance is over
        }
        let sub = Stepper::from_parts(
            d.clone(),
            st.table.clone(),
            st.pair,
            1,
            Some((last.z, last.z_dot)),
        )
        .with_replay(false);
        for e in sub.take(64) {
            match e {
                Event::PeriodBoundary { period: 0, .. } => {}
                Event::Segment(s) if s.phase <= w => {}
                Event::Impact { phase, .. }
                | Event::Chatter { phase, .. }
                | Event::StickStart { phase, .. }
                    if phase <= w =>
                {
                    self.observe(&e.in_period(self.k_end));
                }
                _ => break,
            }
        }
    }

    /// The capacity of the sequence held.
    #[cfg(test)]
    pub fn held(&self) -> usize {
        self.points.capacity()
    }

    /// The sequence and its period n (`None` when not periodic), at the end of `st`'s run.
    pub fn finish(mut self, st: &Stepper) -> (Vec<StrobePoint>, Option<u32>) {
        self.look_past_end(st);
        let v_s = self
            .points
            .iter()
            .fold(self.velocity_scale, |v, p| v.max(p.z_dot.abs()));
        let n = detect_period(&self.points, self.backlash, v_s);
        (self.points, n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::{preset, Scenario};

    fn boundary(period: u64, z: f64, z_dot: f64, contact: bool) -> Event {
        Event::PeriodBoundary {
            period,
            z,
            z_dot,
            contact,
        }
    }

    fn impact(period: u64, phase: f64, u: f64) -> Event {
        Event::Impact {
            period,
            phase,
            flank: 0,
            relative_speed: u,
            relative_acceleration: -1.0,
            intensity: 0.0,
        }
    }

    /// A strobe observer for Table 1 (r = 0.65) over periods 0 … 4.
    fn strobe() -> (Strobe, f64) {
        let d = Drive::new(&Scenario::from_json(preset("table1").unwrap()).unwrap());
        let t = d.period;
        (Strobe::new(&d, 0.65, 0, 4), t)
    }

    #[test]
    fn an_impact_at_a_boundary_replaces_the_approach_by_the_rebound() {
        let (mut st, t) = strobe();
        // Reaching flank 0 exactly at t = T: the boundary comes first, with the approach speed.
        st.observe(&boundary(1, 0.0, -0.2, false));
        st.observe(&impact(1, 0.0, -0.2));
        let p = st.points[0];
        assert_eq!((p.z, p.z_dot, p.contact), (0.0, 0.65 * 0.2, false));
        // An impact later in the period is not at the boundary.
        st.observe(&boundary(2, 1e-3, -0.2, false));
        st.observe(&impact(2, 1e-3 / 0.2, -0.2));
        assert_eq!(st.points[1].z_dot, -0.2);
        // Within AT_BOUNDARY·T after it, it is; a chatter there leaves the idler on the flank.
        st.observe(&boundary(3, 1e-16, -0.2, false));
        st.observe(&impact(3, 0.5 * AT_BOUNDARY * t, -1e-6));
        st.observe(&Event::Chatter {
            period: 3,
            phase: 0.5 * AT_BOUNDARY * t,
            flank: 0,
            duration: 1e-6,
            tail_impulse: 1e-9,
        });
        let p = st.points[2];
        assert_eq!((p.z, p.z_dot, p.contact), (0.0, 0.0, true));
    }

    #[test]
    fn a_repeated_period_applies_the_templates_impact_at_its_boundary() {
        let (mut st, _) = strobe();
        let template = [
            Event::Segment(crate::solver::Segment {
                period_index: 0,
                phase: 0.0,
                duration: 0.0,
                kind: crate::solver::SegmentKind::Flight {
                    z0: 0.0,
                    z_dot0: -0.2,
                },
            }),
            impact(0, 0.0, -0.2),
            impact(0, 0.01, -0.3),
        ];
        st.observe(&boundary(2, 0.0, -0.2, false));
        st.repeat(&template, 2);
        // The rebound of the impact at the boundary, not of the later one.
        assert_eq!(st.points[0].z_dot, 0.65 * 0.2);
    }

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
