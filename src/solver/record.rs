//! Observer that keeps the simulation record: the impacts of the recorded window and the
//! sticking intervals, and the motion summary computed from them.

use super::drive::Drive;
use super::stepper::Event;
use super::{Impact, Stick, Summary};

/// Observer: impacts of the recorded window and every sticking interval of the run.
pub(crate) struct Record {
    period: f64,
    backlash: f64,
    k_rec: u64,
    impacts: Vec<Impact>,
    /// Every stick of the run, in time order (the window is applied by [`Record::finish`]).
    sticks: Vec<Stick>,
    /// The replay template's impacts and sticks, times counted from the start of its period.
    template: Option<(Vec<Impact>, Vec<Stick>)>,
}

impl Record {
    /// For `drive`'s period and backlash and the recorded window from period `k_rec` on.
    pub fn new(drive: &Drive, k_rec: u64) -> Self {
        Self {
            period: drive.period,
            backlash: drive.backlash,
            k_rec,
            impacts: Vec::new(),
            sticks: Vec::new(),
            template: None,
        }
    }

    fn time(&self, k: u64, phase: f64) -> f64 {
        k as f64 * self.period + phase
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
            } if period >= self.k_rec => {
                let zf = if flank == 0 { 0.0 } else { self.backlash };
                self.impacts.push(Impact {
                    t: self.time(period, phase),
                    flank,
                    intensity,
                    x: drive.y(phase) + zf,
                    relative_speed,
                });
            }
            Event::StickStart {
                period,
                phase,
                flank,
                tail_impulse,
            } => self.sticks.push(Stick {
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

    /// Period `k` repeats `template` (see [`Event::Repeat`]): its impacts and sticks, moved by
    /// whole periods (the template's are evaluated once).
    pub fn repeat(&mut self, template: &[Event], k: u64, drive: &Drive) {
        if self.template.is_none() {
            let mut one = Record::new(drive, 0);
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
            self.sticks.push(Stick {
                start,
                release,
                ..*st
            });
        }
        if k >= self.k_rec {
            for i in &impacts {
                let t = self.time(k, i.t);
                self.impacts.push(Impact { t, ..*i });
            }
        }
        self.template = Some((impacts, sticks));
    }

    /// The impacts, and the sticks overlapping the window `(record_start, record_end)` (s).
    pub fn finish(self, record_start: f64, record_end: f64) -> (Vec<Impact>, Vec<Stick>) {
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
