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
            record: Record::new(stepper.drive(), k_rec),
            strobe: Strobe::new(stepper.drive(), k_rec, stepper.periods()),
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
        let drive = stepper.into_drive();
        let (impacts, sticks) = self.record.finish(record_start, record_end);
        let (strobe, period) = self.strobe.finish();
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
