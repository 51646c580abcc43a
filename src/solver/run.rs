//! A whole run: the stepper's events fed, one by one and in order, to the observers that make a
//! [`Simulation`], with progress reporting and cancellation at every period boundary.

use super::period::Strobe;
use super::record::{summary, Record};
use super::stepper::{Event, Stepper};
use super::tangent::Tangent;
use super::trajectory::{DenseOutput, Trajectory};
use super::{Options, Simulation};
use crate::error::{Error, SolverError};
use crate::scenario::Scenario;

/// The observers of a run.
struct Observers {
    record: Record,
    strobe: Strobe,
    tangent: Tangent,
    /// `None` unless dense output was asked for.
    dense: Option<DenseOutput>,
    k_rec: u64,
    record_periods: u32,
}

impl Observers {
    fn new(s: &Scenario, stepper: &Stepper, opts: Options) -> Self {
        let k_rec = u64::from(s.run.transient_periods);
        let keep_from = if opts.keep_transient { 0 } else { k_rec };
        Self {
            record: Record::new(stepper.drive(), k_rec, stepper.periods()),
            strobe: Strobe::new(
                stepper.drive(),
                s.pair.restitution,
                k_rec,
                stepper.periods(),
            ),
            tangent: Tangent::new(s.pair.restitution, k_rec),
            dense: opts.keep_trajectory.then(|| DenseOutput::new(keep_from)),
            k_rec,
            record_periods: s.run.record_periods,
        }
    }

    /// Feeds `e` to every observer; the stepper gives the drive and the replay template.
    fn observe(&mut self, e: &Event, st: &Stepper) {
        if let Event::Repeat { period } = *e {
            self.record.repeat(st.template(), period, st.drive());
            self.strobe.repeat(st.template(), period);
            self.tangent.repeat(period);
            if let Some(d) = &mut self.dense {
                d.repeat(st.template(), period);
            }
            return;
        }
        self.record.observe(e, st.drive());
        self.strobe.observe(e);
        self.tangent.observe(e);
        if let Some(d) = &mut self.dense {
            d.observe(e);
        }
    }

    fn finish(self, stepper: Stepper) -> Simulation {
        let record_start = stepper.time(self.k_rec, 0.0);
        let record_end = stepper.time(stepper.periods(), 0.0);
        let stats = stepper.stats();
        let (strobe, period) = self.strobe.finish(&stepper);
        let drive = stepper.into_drive();
        let (impacts, sticks) = self.record.finish(record_end);
        let trajectory = match self.dense {
            Some(d) => d.finish(drive),
            None => Trajectory {
                drive,
                segments: Vec::new(),
            },
        };
        Simulation {
            summary: summary(&impacts, self.record_periods, period),
            impacts,
            sticks,
            strobe,
            trajectory,
            lyapunov: self.tangent.finish(),
            stats,
            record_start,
            record_end,
        }
    }
}

/// Runs a scenario to its end, with or without replay. `progress(done, total)` is called at
/// every period boundary after the start; `false` cancels.
pub(super) fn run(
    s: &Scenario,
    opts: Options,
    replay: bool,
    progress: &mut dyn FnMut(u64, u64) -> bool,
) -> Result<Simulation, Error> {
    let mut stepper = Stepper::new(s).with_replay(replay);
    super::drive::check_scales(s, stepper.drive())?;
    let mut obs = Observers::new(s, &stepper, opts);
    loop {
        let e = stepper.step();
        obs.observe(&e, &stepper);
        match e {
            Event::PeriodBoundary { period, .. }
                if period > 0 && !progress(period, stepper.periods()) =>
            {
                let t = stepper.time(period, 0.0);
                return Err(SolverError::Cancelled { t }.into());
            }
            Event::End { .. } => return Ok(obs.finish(stepper)),
            Event::BudgetSpent {
                period,
                phase,
                budget,
            } => {
                let t = stepper.time(period, phase);
                return Err(SolverError::EventBudgetExceeded { budget, t }.into());
            }
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::preset;

    /// Table 1 (one stick per period) over `transient` + 5 periods, stepped by hand: at every
    /// boundary of the transient the observers hold no impact, no strobe point, no segment and
    /// at most one stick; the finished run holds no more than its window reports (plus at most
    /// the one stick before the window, dropped by `finish`).
    fn check_transient_holds_nothing(transient: u32, replay: bool) -> Simulation {
        let mut s = Scenario::from_json(preset("table1").unwrap()).unwrap();
        s.run.transient_periods = transient;
        s.run.record_periods = 5;
        let opts = Options {
            keep_trajectory: true,
            keep_transient: false,
        };
        let mut stepper = Stepper::new(&s).with_replay(replay);
        let mut obs = Observers::new(&s, &stepper, opts);
        let k_rec = u64::from(transient);
        loop {
            let e = stepper.step();
            obs.observe(&e, &stepper);
            if let Event::PeriodBoundary { period, .. } = e {
                if period < k_rec {
                    let (impacts, sticks) = obs.record.held();
                    assert_eq!(impacts, 0, "period {period}");
                    assert!(sticks <= 1, "period {period}: {sticks} sticks held");
                    assert_eq!(obs.strobe.held(), 0, "period {period}");
                    assert_eq!(obs.dense.as_ref().map_or(0, DenseOutput::held), 0);
                }
            }
            if e.is_terminal() {
                break;
            }
        }
        let (_, held_sticks) = obs.record.held();
        let sim = obs.finish(stepper);
        assert!(held_sticks <= sim.sticks.len() + 1);
        assert_eq!(sim.strobe.len(), 6);
        sim
    }

    #[test]
    fn a_long_transient_holds_nothing_but_the_recorded_window() {
        for replay in [true, false] {
            let short = check_transient_holds_nothing(20, replay);
            let long = check_transient_holds_nothing(3000, replay);
            // The same periodic orbit reports the same window, whatever the transient.
            assert_eq!(short.sticks.len(), long.sticks.len());
            assert_eq!(short.impacts.len(), long.impacts.len());
            assert_eq!(short.summary.period, Some(1));
        }
    }
}
