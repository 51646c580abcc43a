//! Observers that keep the simulation record: the impacts and sticking intervals of the
//! recorded window ([`Record`]), and the motion summary's impact figures ([`ImpactSummary`]).

use super::stepper::Event;
use super::{Impact, Stick};

/// Observer: impacts of the recorded window and every sticking interval of the run.
pub(crate) struct Record {
    period: f64,
    k_rec: u64,
    impacts: Vec<Impact>,
    /// Every stick of the run, in time order (the window is applied by [`Record::finish`]).
    sticks: Vec<Stick>,
}

impl Record {
    /// For excitation period `period` (s) and the recorded window from period `k_rec` on.
    pub fn new(period: f64, k_rec: u64) -> Self {
        Self {
            period,
            k_rec,
            impacts: Vec::new(),
            sticks: Vec::new(),
        }
    }

    fn time(&self, k: u64, phase: f64) -> f64 {
        k as f64 * self.period + phase
    }

    pub fn observe(&mut self, e: &Event) {
        match *e {
            Event::Impact {
                period,
                phase,
                flank,
                relative_speed,
                intensity,
                x,
                ..
            } if period >= self.k_rec => self.impacts.push(Impact {
                t: self.time(period, phase),
                flank,
                intensity,
                x: x.unwrap_or(f64::NAN),
                relative_speed,
            }),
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

/// Observer: the number of impacts in the recorded window and their largest |I|.
pub(crate) struct ImpactSummary {
    k_rec: u64,
    count: u64,
    /// Largest |I| so far, N·s (0 without impacts).
    max_abs_intensity: f64,
}

impl ImpactSummary {
    /// For the recorded window from period `k_rec` on.
    pub fn new(k_rec: u64) -> Self {
        Self {
            k_rec,
            count: 0,
            max_abs_intensity: 0.0,
        }
    }

    pub fn observe(&mut self, e: &Event) {
        if let Event::Impact {
            period, intensity, ..
        } = *e
        {
            if period >= self.k_rec {
                self.count += 1;
                self.max_abs_intensity = self.max_abs_intensity.max(intensity.abs());
            }
        }
    }

    /// `(impacts per recorded period, largest |I| in N·s)` over `record_periods` periods.
    pub fn finish(&self, record_periods: u32) -> (f64, f64) {
        (
            self.count as f64 / f64::from(record_periods),
            self.max_abs_intensity,
        )
    }
}
