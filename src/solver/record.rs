//! Observer that keeps the simulation record: the impacts and the sticking intervals of the
//! recorded window, and the motion summary computed from them.
//!
//! Only what the window reports is kept, as the run goes: impacts from the window's first period
//! on, and of the sticks before it at most the last one, until it is known to end before the
//! window. So the memory a run needs does not depend on its transient.
//!
//! Impacts carry the solver's own time, (period index, phase): an impact within
//! [`AT_BOUNDARY`]` · T` before a period boundary belongs to the period that starts there, at
//! phase 0 (the strobe there samples its post-impact state, see [`super::period`]).

use super::drive::Drive;
use super::period::AT_BOUNDARY;
use super::stepper::Event;
use super::{Impact, Stick, Summary};

/// Observer: impacts and sticks of the recorded window.
pub(crate) struct Record {
    period: f64,
    backlash: f64,
    k_rec: u64,
    k_end: u64,
    /// Start of the recorded window, s.
    record_start: f64,
    /// Phases from which an impact is at the next period boundary, s.
    snap_from: f64,
    impacts: Vec<Impact>,
    /// The sticks that may overlap the window, in time order: at most one stick that started
    /// before the window while it is not known to end before it, then those of the window.
    sticks: Vec<Stick>,
    /// The replay template's impacts and sticks, times counted from the start of its period.
    template: Option<(Vec<Impact>, Vec<Stick>)>,
}

impl Record {
    /// For `drive`'s period and backlash and the recorded window of periods `k_rec … k_end − 1`.
    pub fn new(drive: &Drive, k_rec: u64, k_end: u64) -> Self {
        let period = drive.period;
        Self {
            period,
            backlash: drive.backlash,
            k_rec,
            k_end,
            record_start: k_rec as f64 * period + 0.0,
            snap_from: period * (1.0 - AT_BOUNDARY),
            impacts: Vec::new(),
            sticks: Vec::new(),
            template: None,
        }
    }

    fn time(&self, k: u64, phase: f64) -> f64 {
        k as f64 * self.period + phase
    }

    fn in_window(&self, k: u64) -> bool {
        k >= self.k_rec && k < self.k_end
    }

    /// Records `e`; `drive` evaluates the idler's displacement at impacts.
    pub fn observe(&mut self, e: &Event, drive: &Drive) {
        match *e {
            Event::Impact {
                period,
                phase,
                flank,
                relative_speed,
                intensity,
                ..
            } => {
                // The time in the period the impact belongs to; the displacement at the phase
                // computed.
                let (k, tau) = if phase >= self.snap_from {
                    (period + 1, 0.0)
                } else {
                    (period, phase)
                };
                if self.in_window(k) {
                    let zf = if flank == 0 { 0.0 } else { self.backlash };
                    self.impacts.push(Impact {
                        t: self.time(k, tau),
                        period: k,
                        phase: tau,
                        flank,
                        intensity,
                        x: drive.y(phase) + zf,
                        relative_speed,
                    });
                }
            }
            Event::StickStart {
                period,
                phase,
                flank,
                tail_impulse,
            } => self.push_stick(Stick {
                flank,
                start: self.time(period, phase),
                release: None,
                tail_impulse,
            }),
            Event::Release { period, phase, .. } => {
                let t = self.time(period, phase);
                if let Some(st) = self.sticks.last_mut() {
                    st.release = Some(t);
                }
            }
            _ => {}
        }
    }

    /// Keeps `st`, dropping the stick before it when that one ended before the window.
    fn push_stick(&mut self, st: Stick) {
        if let Some(last) = self.sticks.last() {
            if last.release.is_some_and(|rel| rel <= self.record_start) {
                self.sticks.pop();
            }
        }
        self.sticks.push(st);
    }

    /// Period `k` repeats `template` (see [`Event::Repeat`]): its impacts and sticks, moved by
    /// whole periods (the template's are evaluated once).
    pub fn repeat(&mut self, template: &[Event], k: u64, drive: &Drive) {
        if self.template.is_none() {
            let mut one = Record::new(drive, 0, u64::MAX);
            for e in template {
                one.observe(e, drive);
            }
            self.template = Some((one.impacts, one.sticks));
        }
        let Some((impacts, sticks)) = self.template.take() else {
            return;
        };
        for st in &sticks {
            let (start, release) = (self.time(k, st.start), st.release.map(|r| self.time(k, r)));
            self.push_stick(Stick {
                start,
                release,
                ..*st
            });
        }
        for i in &impacts {
            let period = k + i.period;
            if self.in_window(period) {
                let t = self.time(period, i.phase);
                self.impacts.push(Impact { t, period, ..*i });
            }
        }
        self.template = Some((impacts, sticks));
    }

    /// What is held: the impacts' capacity and the number of sticks kept.
    #[cfg(test)]
    pub fn held(&self) -> (usize, usize) {
        (self.impacts.capacity(), self.sticks.len())
    }

    /// The impacts, and the sticks overlapping the window `(record_start, record_end)` (s).
    pub fn finish(self, record_end: f64) -> (Vec<Impact>, Vec<Stick>) {
        let record_start = self.record_start;
        let sticks = self
            .sticks
            .into_iter()
            .filter(|st| st.start < record_end && st.release.is_none_or(|rel| rel > record_start))
            .collect();
        (self.impacts, sticks)
    }
}

/// The motion summary of the recorded `impacts` over `record_periods` periods, with the
/// stroboscopic sequence's period n.
pub(crate) fn summary(impacts: &[Impact], record_periods: u32, period: Option<u32>) -> Summary {
    Summary {
        impacts_per_period: impacts.len() as f64 / f64::from(record_periods),
        max_abs_intensity: impacts
            .iter()
            .map(|i| i.intensity.abs())
            .fold(0.0, f64::max),
        period,
    }
}
