//! Dense output: the recorded motion as closed-form segments (free flight or resting on a
//! flank), evaluated exactly at any time inside them. No interpolation is involved.
//!
//! One approximation is documented: the unresolved tail of a complete chatter (rebounds slower
//! than `run.chatter_speed`) is shown as resting on the flank from the last reported impact; the
//! true motion stays within about `v_c² / (2 |z̈|)` of the flank there (nanometres for the
//! defaults).
//!
//! `DenseOutput` is the consumer of the event stream that keeps the segments.

use super::drive::Drive;
use super::stepper::Event;
use serde::Serialize;

/// What the idler does during a segment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SegmentKind {
    /// Free flight from gap `z0` (m) with rate `z_dot0` (m/s).
    Flight {
        /// Gap at the segment start, m.
        z0: f64,
        /// Gap rate at the segment start, m/s.
        z_dot0: f64,
    },
    /// Resting on a flank (0: z = 0, 1: z = backlash), moving with the driver.
    Contact {
        /// The flank, 0 or 1.
        flank: u8,
    },
}

/// One closed-form piece of the motion, starting at `t = period_index · T + phase`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Index of the excitation period the segment starts in.
    pub period_index: u64,
    /// Phase of the start inside that period, s.
    pub phase: f64,
    /// Duration, s.
    pub duration: f64,
    /// Flight or contact.
    pub kind: SegmentKind,
}

/// The idler's and the driver's state at one time, all on the pitch line.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct State {
    /// Time, s.
    pub t: f64,
    /// Idler displacement x, m.
    pub x: f64,
    /// Idler velocity ẋ, m/s.
    pub x_dot: f64,
    /// Driving tooth displacement y (flank 0; flank 1 is at y + backlash), m.
    pub y: f64,
    /// Driving tooth velocity ẏ, m/s.
    pub y_dot: f64,
    /// Gap z = x − y in [0, backlash], m.
    pub z: f64,
    /// Gap rate ż, m/s.
    pub z_dot: f64,
}

/// The recorded motion: segments in time order with the drive that evaluates them.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    pub(crate) drive: Drive,
    /// The segments, in time order, contiguous.
    pub segments: Vec<Segment>,
}

impl Trajectory {
    /// Start time of the first segment, s (NaN when empty).
    pub fn start(&self) -> f64 {
        self.segments
            .first()
            .map_or(f64::NAN, |s| self.abs(s.period_index, s.phase))
    }

    /// End time of the last segment, s (NaN when empty).
    pub fn end(&self) -> f64 {
        self.segments
            .last()
            .map_or(f64::NAN, |s| self.abs(s.period_index, s.phase) + s.duration)
    }

    fn abs(&self, k: u64, phase: f64) -> f64 {
        k as f64 * self.drive.period + phase
    }

    /// The state at time `t` (s), exact inside the recorded segments; `None` outside them.
    pub fn state_at(&self, t: f64) -> Option<State> {
        let idx = self
            .segments
            .partition_point(|s| self.abs(s.period_index, s.phase) <= t);
        let seg = self.segments.get(idx.checked_sub(1)?)?;
        let local = t - self.abs(seg.period_index, seg.phase);
        // A time at a period boundary rounds differently from the segment's `k·T + phase`: allow
        // the rounding of an absolute time (a few ulp of |t|) past the segment's end.
        let rounding = 4.0 * f64::EPSILON * t.abs();
        if local > seg.duration * (1.0 + 1e-12) + 1e-15 * self.drive.period + rounding {
            return None;
        }
        let d = &self.drive;
        let tau = seg.phase + local; // phase-relative time keeps the trig arguments small
        let y = d.y(tau);
        let y_dot = d.y_dot(tau);
        let (z, z_dot) = match seg.kind {
            SegmentKind::Flight { z0, z_dot0 } => d.flight(seg.phase, z0, z_dot0).eval(local),
            SegmentKind::Contact { flank } => (if flank == 0 { 0.0 } else { d.backlash }, 0.0),
        };
        Some(State {
            t,
            x: y + z,
            x_dot: y_dot + z_dot,
            y,
            y_dot,
            z,
            z_dot,
        })
    }

    /// `n` states uniformly spaced over `[t0, t1)` (s); times outside the record are skipped.
    pub fn sample_uniform(&self, t0: f64, t1: f64, n: usize) -> Vec<State> {
        (0..n)
            .filter_map(|i| self.state_at(t0 + (t1 - t0) * i as f64 / n as f64))
            .collect()
    }
}

/// Observer: the segments of positive duration from period `from` on, for dense output.
pub(crate) struct DenseOutput {
    from: u64,
    segments: Vec<Segment>,
}

impl DenseOutput {
    /// Keeps the segments that start in period `from` or later.
    pub fn new(from: u64) -> Self {
        Self {
            from,
            segments: Vec::new(),
        }
    }

    pub fn observe(&mut self, e: &Event) {
        if let Event::Segment(s) = e {
            if s.period_index >= self.from && s.duration > 0.0 {
                self.segments.push(*s);
            }
        }
    }

    /// Period `k` repeats `template` (see [`Event::Repeat`]).
    pub fn repeat(&mut self, template: &[Event], k: u64) {
        if k >= self.from {
            for e in template {
                if let Event::Segment(s) = e {
                    if s.duration > 0.0 {
                        self.segments.push(Segment {
                            period_index: k,
                            ..*s
                        });
                    }
                }
            }
        }
    }

    /// The capacity of the segments held.
    #[cfg(test)]
    pub fn held(&self) -> usize {
        self.segments.capacity()
    }

    /// The kept motion, evaluated with `drive`.
    pub fn finish(self, drive: Drive) -> Trajectory {
        Trajectory {
            drive,
            segments: self.segments,
        }
    }
}
