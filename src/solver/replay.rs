//! Replay of exactly repeating periods: a consumer of a sub-run's stream that records one
//! period (the template), and the stepper mode that reports its repeats.
//!
//! The computation of a period depends only on the relative state at its start and on phases.
//! So when two period boundaries crossed in flight in a row (no other flight boundary between
//! them) have bit-identical states, a one-period sub-run from that state is what the next
//! period computes. If it ends in the same state, in flight, and the orbit sticks in it
//! (superstable: the tangent is annihilated every period), every later period is a copy of it,
//! shifted by whole periods. The stepper then reports one [`Event::Repeat`] per later period
//! instead of recomputing it: its events are the template's moved to that period, bit for bit
//! the events that recomputing gives ([`crate::solver::simulate_without_replay`] recomputes, and
//! tests compare the two). The event budget is checked after each repeated period; an excess is
//! reported at the period's start.

use super::stepper::{Event, Mode, Stepper};
use super::Stats;

/// Replay bookkeeping of a stepper.
#[derive(Debug, Clone)]
pub(super) struct Replay {
    /// Whether to try replaying (off after a template that does not repeat).
    pub enabled: bool,
    /// A period boundary was just crossed in flight: test it before flying on.
    check: bool,
    /// The relative state at the last period boundary crossed in flight, as bits.
    last_boundary: Option<(u64, u64)>,
    /// The events of the template period, in period 0, without its boundaries.
    pub template: Vec<Event>,
    /// The work one template period counts.
    stats: Stats,
}

impl Replay {
    pub fn new() -> Self {
        Self {
            enabled: true,
            check: false,
            last_boundary: None,
            template: Vec::new(),
            stats: Stats::default(),
        }
    }

    /// Marks that a period boundary was crossed in flight.
    pub fn check_next(&mut self) {
        self.check = true;
    }

    /// Whether a boundary crossed in flight waits to be tested (and clears the mark).
    pub fn take_check(&mut self) -> bool {
        std::mem::take(&mut self.check)
    }
}

/// The template period from boundary state `(z, zd)`: its events if it repeats that state in
/// flight and sticks (every stick released inside it), `None` otherwise.
fn template(mut sub: Stepper, z: f64, zd: f64) -> Option<Vec<Event>> {
    let mut events = Vec::new();
    let (mut sticks, mut releases, mut repeats) = (0u32, 0u32, false);
    loop {
        let e = sub.step();
        match e {
            Event::PeriodBoundary { period: 0, .. } => {}
            Event::PeriodBoundary {
                z: z1,
                z_dot,
                contact,
                ..
            } => {
                repeats =
                    !contact && z1.to_bits() == z.to_bits() && z_dot.to_bits() == zd.to_bits();
            }
            Event::End { .. } | Event::BudgetSpent { .. } => break,
            _ => {
                sticks += u32::from(matches!(e, Event::StickStart { .. }));
                releases += u32::from(matches!(e, Event::Release { .. }));
                events.push(e);
            }
        }
    }
    (repeats && sticks > 0 && releases == sticks).then_some(events)
}

impl Stepper {
    /// At a period boundary crossed in flight in state `(z, zd)`: starts replaying when the state
    /// repeats the last such boundary bit for bit and the template period repeats and sticks.
    /// A template that does not turns replay off for the rest of the run.
    pub(super) fn try_replay(&mut self, z: f64, zd: f64) -> bool {
        let bits = (z.to_bits(), zd.to_bits());
        let repeat = self.replay.enabled
            && self.k < self.k_end
            && z > 0.0
            && z < self.pair.0
            && self.replay.last_boundary == Some(bits);
        self.replay.last_boundary = Some(bits);
        if !repeat {
            return false;
        }
        let sub = Stepper::from_parts(
            self.drive.clone(),
            self.table.clone(),
            self.pair,
            1,
            Some((z, zd)),
        )
        .with_replay(false);
        match template(sub, z, zd) {
            Some(events) => {
                self.replay.stats = Stats::default();
                for e in &events {
                    self.replay.stats.count(e);
                }
                self.replay.template = events;
                self.mode = Mode::Replay { z, zd };
                true
            }
            None => {
                self.replay.enabled = false;
                false
            }
        }
    }

    /// Reports the current period as a repeat of the template, then the boundary to the next
    /// period (in the repeating state `(z, zd)`).
    pub(super) fn advance_replay(&mut self, z: f64, zd: f64) {
        self.queue.push(Event::Repeat { period: self.k });
        self.stats.add(&self.replay.stats);
        if self.stats.events > self.max_events {
            let (period, budget) = (self.k, self.max_events);
            self.finish(Event::BudgetSpent {
                period,
                phase: 0.0,
                budget,
            });
            return;
        }
        self.k += 1;
        self.emit(Event::PeriodBoundary {
            period: self.k,
            z,
            z_dot: zd,
            contact: false,
        });
    }
}
