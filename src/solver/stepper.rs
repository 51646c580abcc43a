//! The solver's core: a [`Stepper`] that advances the relative state `(z, ż)` from event to event
//! and reports each as a typed [`Event`], in time order (see the module docs of [`crate::solver`]
//! for the stream's contract).
//!
//! Each call to [`Stepper::step`] returns one event. Internally one advance traverses one
//! convexity interval in flight (a flight segment, then possibly an impact and what it starts),
//! one period of resting on a flank or of a chatter's jump, or one repeated period; the few
//! events an advance produces wait in a short queue.

use super::drive::{Drive, Flight};
use super::events::{first_down_crossing, ConvexityTable};
use super::replay::Replay;
use super::trajectory::{Segment, SegmentKind};
use super::Stats;
use crate::scenario::Scenario;

#[cfg(test)]
mod tests;

/// One thing that happens in a run. Times are given as (period index k, phase τ in s): the time
/// from the start of the run is `t = k·T + τ` ([`Stepper::time`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Event {
    /// The relative state at `t = k·T`: first the initial state (k = 0), then every period
    /// boundary crossed, exactly once per boundary up to `k = run periods`.
    PeriodBoundary {
        /// Period index k of the period that starts here.
        period: u64,
        /// Gap z in [0, backlash], m.
        z: f64,
        /// Gap rate ż, m/s (0 in contact).
        z_dot: f64,
        /// Whether the idler rests on a flank here.
        contact: bool,
    },
    /// A closed-form piece of the motion was traversed (free flight, or resting on a flank).
    /// Segments are contiguous and tile the run; zero durations occur.
    Segment(Segment),
    /// The idler hit a flank (Newton's law `ż⁺ = −r ż⁻`). The rebound starts the next flight
    /// segment, or the chatter or stick reported right after this event.
    Impact {
        /// Period index k.
        period: u64,
        /// Phase τ of the impact, s.
        phase: f64,
        /// Flank hit: 0 (z = 0) or 1 (z = backlash).
        flank: u8,
        /// Approach speed ż⁻, m/s: ≤ 0 on flank 0, ≥ 0 on flank 1.
        relative_speed: f64,
        /// Relative acceleration z̈ at the impact, m/s².
        relative_acceleration: f64,
        /// Impact intensity `I = m(ẋ⁺ − ẋ⁻) = −m(1 + r)ż⁻`, N·s.
        intensity: f64,
    },
    /// The rebound of the impact just reported is a complete chatter: slower than the chatter
    /// speed and pressed back onto the flank until the rebounds accumulate. The solver jumps to
    /// the accumulation time `t∞ = t + duration`, the idler resting on the flank meanwhile
    /// (contact segments and boundaries follow), then reports [`Event::StickStart`].
    Chatter {
        /// Period index k of the impact.
        period: u64,
        /// Phase τ of the impact, s.
        phase: f64,
        /// The flank, 0 or 1.
        flank: u8,
        /// Time to the accumulation, `2v / ((1 − r)|z̈|)` with v the rebound speed, s.
        duration: f64,
        /// Summed impulse of the unresolved tail `±m(1 + r)v/(1 − r)`, N·s, signed like
        /// intensities.
        tail_impulse: f64,
    },
    /// The idler starts resting on a flank: at the start of the run, after a plastic impact
    /// (zero rebound), or at a chatter's accumulation time (at the end of the run when that lies
    /// beyond it).
    StickStart {
        /// Period index k.
        period: u64,
        /// Phase τ, s.
        phase: f64,
        /// The flank, 0 or 1.
        flank: u8,
        /// Impulse of the chatter tail that led here, N·s (0 without one).
        tail_impulse: f64,
    },
    /// The resting idler leaves its flank: the drive stops pressing it on (a sign change of
    /// `ÿ + F/m`). A flight segment from the flank with ż = 0 follows.
    Release {
        /// Period index k.
        period: u64,
        /// Phase τ, s.
        phase: f64,
        /// The flank left, 0 or 1.
        flank: u8,
    },
    /// Period k repeats the replay template exactly: its events are those of
    /// [`Stepper::template`] moved to period k ([`Event::in_period`]), reported as this one
    /// event instead (see [`Stepper::with_replay`]). The boundary ending the period follows.
    Repeat {
        /// Period index k.
        period: u64,
    },
    /// The run reached its last period boundary (`t = k·T`); terminal.
    End {
        /// Number of periods run, k.
        period: u64,
    },
    /// The event budget `run.max_events` was exceeded at `t = k·T + τ`; terminal.
    BudgetSpent {
        /// Period index k.
        period: u64,
        /// Phase τ, s.
        phase: f64,
        /// The budget, events.
        budget: u64,
    },
}

impl Event {
    /// Whether this event ends the stream ([`Event::End`] or [`Event::BudgetSpent`]).
    pub fn is_terminal(&self) -> bool {
        matches!(self, Event::End { .. } | Event::BudgetSpent { .. })
    }

    /// The same event moved to period `k` (same phase): a template event as it happens in a
    /// repeated period k.
    pub fn in_period(self, k: u64) -> Event {
        let mut e = self;
        match &mut e {
            Event::Segment(s) => s.period_index = k,
            Event::PeriodBoundary { period, .. }
            | Event::Impact { period, .. }
            | Event::Chatter { period, .. }
            | Event::StickStart { period, .. }
            | Event::Release { period, .. }
            | Event::Repeat { period }
            | Event::End { period }
            | Event::BudgetSpent { period, .. } => *period = k,
        }
        e
    }
}

/// What the idler is doing between advances.
#[derive(Debug, Clone, Copy)]
pub(super) enum Mode {
    /// Free flight from the current time in relative state `(z, ż)`.
    Flight { z: f64, zd: f64 },
    /// Resting on `flank` until the release at interval start `iv` of period `k`
    /// (`k` = the run's end when it is not released within the run).
    Stuck { flank: u8, k: u64, iv: usize },
    /// Resting on `flank` during a chatter's jump, until the phase `t_inf` (counted from the
    /// start of the current period).
    Chatter {
        flank: u8,
        t_inf: f64,
        tail_impulse: f64,
    },
    /// Repeating the template period; `(z, zd)` is the state at every period boundary.
    Replay { z: f64, zd: f64 },
    /// Finished with this terminal event (repeated by further steps).
    Done(Event),
}

/// The result of searching one convexity interval of flight.
enum Flown {
    /// No impact: the state at the interval's end.
    Through { z1: f64, zd1: f64 },
    /// An impact on `flank` after `s` seconds, with approach speed `u` and acceleration `a`.
    Hit { s: f64, flank: u8, u: f64, a: f64 },
}

/// The event-driven solver as a stepper: [`Stepper::step`] advances to the next event and
/// reports it. Also an [`Iterator`] of events that ends after the terminal one.
///
/// ```
/// use rattlelab::solver::{Event, Stepper};
/// let s = rattlelab::Scenario::from_json(rattlelab::scenario::preset("table1").unwrap()).unwrap();
/// let impacts = Stepper::new(&s)
///     .filter(|e| matches!(e, Event::Impact { .. }))
///     .count();
/// assert!(impacts > 0);
/// ```
#[derive(Debug, Clone)]
pub struct Stepper {
    pub(super) drive: Drive,
    pub(super) table: ConvexityTable,
    /// Backlash j (m), restitution r, idler mass m (kg), chatter speed v_c (m/s).
    pub(super) pair: (f64, f64, f64, f64),
    pub(super) max_events: u64,
    /// Periods in the run: the last boundary is at `k_end·T`.
    pub(super) k_end: u64,
    pub(super) k: u64,
    tau: f64,
    iv: usize,
    pub(super) mode: Mode,
    /// z̈ at the start of the current flight segment when known (after an impact), else NaN.
    acc0: f64,
    trig: Vec<(f64, f64)>,
    pub(super) stats: Stats,
    /// Events of the last advance; those from `next` on are still to be reported.
    pub(super) queue: Vec<Event>,
    next: usize,
    pub(super) replay: Replay,
    exhausted: bool,
}

impl Stepper {
    /// A stepper at the start of a validated scenario's run (with the replay of exactly
    /// repeating sticking periods, see [`Stepper::with_replay`]).
    pub fn new(s: &Scenario) -> Self {
        let drive = Drive::new(s);
        let table = ConvexityTable::new(&drive);
        let p = s.pair;
        let pair = (p.backlash, p.restitution, p.mass, s.run.chatter_speed);
        let k_rec = u64::from(s.run.transient_periods);
        let k_end = k_rec + u64::from(s.run.record_periods);
        let initial = s.run.initial.map(|i| (i.z, i.z_dot));
        let mut st = Self::from_parts(drive, table, pair, k_end, initial);
        st.max_events = s.run.max_events;
        st
    }

    /// A stepper over `k_end` periods from `initial` = (z, ż) (`None`: resting on flank 0),
    /// without event budget.
    pub(super) fn from_parts(
        drive: Drive,
        table: ConvexityTable,
        pair: (f64, f64, f64, f64),
        k_end: u64,
        initial: Option<(f64, f64)>,
    ) -> Self {
        let mut st = Self {
            drive,
            table,
            pair,
            max_events: u64::MAX,
            k_end,
            k: 0,
            tau: 0.0,
            iv: 0,
            mode: Mode::Flight { z: 0.0, zd: 0.0 },
            acc0: f64::NAN,
            trig: Vec::new(),
            stats: Stats::default(),
            queue: Vec::new(),
            next: 0,
            replay: Replay::new(),
            exhausted: false,
        };
        st.start(initial);
        st
    }

    /// Sets the initial mode and reports the initial state (and the initial stick, which is
    /// not counted as an event).
    fn start(&mut self, initial: Option<(f64, f64)>) {
        let j = self.pair.0;
        let flank = match initial {
            Some((z, zd)) if z == 0.0 && zd == 0.0 && self.pressed(0, 0) => Some(0),
            Some((z, zd)) if z == j && zd == 0.0 && self.pressed(0, 1) => Some(1),
            Some(_) => None,
            None if self.pressed(0, 0) => Some(0),
            None => None,
        };
        let Some(flank) = flank else {
            let (z, zd) = initial.unwrap_or((0.0, 0.0));
            self.mode = Mode::Flight { z, zd };
            self.queue.push(boundary(0, z, zd, false));
            return;
        };
        self.queue.push(boundary(0, self.flank_z(flank), 0.0, true));
        self.queue.push(Event::StickStart {
            period: 0,
            phase: 0.0,
            flank,
            tail_impulse: 0.0,
        });
        self.mode = self.stuck(flank);
    }

    /// Turns the replay of exactly repeating sticking periods on or off (on by default). With
    /// replay, once the orbit is known to repeat exactly, each later period is reported as one
    /// [`Event::Repeat`]; expanded with [`Stepper::template`], the events are bit for bit those
    /// reported without replay. Replay only saves the work of recomputing them.
    pub fn with_replay(mut self, on: bool) -> Self {
        self.replay.enabled = on;
        self
    }

    /// The events of one repeated period, at period index 0 and without its boundaries, in
    /// order (empty until the first [`Event::Repeat`]).
    pub fn template(&self) -> &[Event] {
        &self.replay.template
    }

    /// Advances to the next event and reports it. After a terminal event
    /// ([`Event::is_terminal`]) every further step reports that event again.
    #[inline]
    pub fn step(&mut self) -> Event {
        loop {
            if let Some(&e) = self.queue.get(self.next) {
                self.next += 1;
                return e;
            }
            self.queue.clear();
            self.next = 0;
            self.advance();
        }
    }

    /// The excitation period T, s.
    pub fn period(&self) -> f64 {
        self.drive.period
    }

    /// Periods in the run: the stream ends at `t = periods · T`.
    pub fn periods(&self) -> u64 {
        self.k_end
    }

    /// Time from the start of the run of phase `phase` (s) in period `k`: `k·T + τ`, s.
    pub fn time(&self, k: u64, phase: f64) -> f64 {
        k as f64 * self.drive.period + phase
    }

    /// The driving tooth's motion (to evaluate `y`, `ẏ`, `ÿ` at event phases).
    pub fn drive(&self) -> &Drive {
        &self.drive
    }

    /// Work done so far.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Gives up the drive (for the dense output of a finished run).
    pub(super) fn into_drive(self) -> Drive {
        self.drive
    }

    /// Reports `e`, counting it in the statistics.
    pub(super) fn emit(&mut self, e: Event) {
        self.stats.count(&e);
        self.queue.push(e);
    }

    /// Ends the stream with the terminal event `e`.
    pub(super) fn finish(&mut self, e: Event) {
        self.queue.push(e);
        self.mode = Mode::Done(e);
    }

    /// Whether one more event fits in the budget; if not, ends the stream at `(k, tau)`.
    fn budget_allows(&mut self, k: u64, tau: f64) -> bool {
        if self.stats.events < self.max_events {
            return true;
        }
        let budget = self.max_events;
        self.finish(Event::BudgetSpent {
            period: k,
            phase: tau,
            budget,
        });
        false
    }

    /// Moves on by one flight interval, one period of rest, or one repeated period, queueing
    /// the events on the way (not inlined: `step` stays small).
    #[inline(never)]
    fn advance(&mut self) {
        match self.mode {
            Mode::Done(e) => self.queue.push(e),
            Mode::Chatter {
                flank,
                t_inf,
                tail_impulse,
            } => self.advance_chatter(flank, t_inf, tail_impulse),
            _ if self.k >= self.k_end => self.finish(Event::End { period: self.k_end }),
            Mode::Flight { z, zd } => self.advance_flight(z, zd),
            Mode::Stuck { flank, k, iv } => self.advance_stuck(flank, k, iv),
            Mode::Replay { z, zd } => self.advance_replay(z, zd),
        }
    }

    fn flank_z(&self, flank: u8) -> f64 {
        if flank == 0 {
            0.0
        } else {
            self.pair.0
        }
    }

    fn contact_segment(&mut self, duration: f64, flank: u8) {
        self.emit(Event::Segment(Segment {
            period_index: self.k,
            phase: self.tau,
            duration,
            kind: SegmentKind::Contact { flank },
        }));
    }

    /// Whether the relative acceleration of interval `iv` presses the idler onto `flank`.
    fn pressed(&self, iv: usize, flank: u8) -> bool {
        let sgn = self.table.sign[iv];
        if flank == 0 {
            sgn < 0
        } else {
            sgn > 0
        }
    }

    /// The first interval boundary after interval `iv` of period `k` where `flank` stops being
    /// pressed: `(period, interval)` of the interval that starts there, or `None` if never.
    fn next_release(&self, k: u64, iv: usize, flank: u8) -> Option<(u64, usize)> {
        let n = self.table.len();
        let (mut k, mut i) = (k, iv);
        for _ in 0..=n {
            i += 1;
            if i == n {
                i = 0;
                k += 1;
            }
            if !self.pressed(i, flank) {
                return Some((k, i));
            }
        }
        None
    }

    /// Resting on `flank` from the current time: until the next release inside the run.
    fn stuck(&self, flank: u8) -> Mode {
        let (k, iv) = match self.next_release(self.k, self.iv, flank) {
            Some((kr, ivr)) if kr < self.k_end => (kr, ivr),
            _ => (self.k_end, 0),
        };
        Mode::Stuck { flank, k, iv }
    }

    /// Starts sticking on `flank` at the current time.
    fn stick(&mut self, flank: u8, tail_impulse: f64) {
        if !self.budget_allows(self.k, self.tau) {
            return;
        }
        self.emit(Event::StickStart {
            period: self.k,
            phase: self.tau,
            flank,
            tail_impulse,
        });
        self.mode = self.stuck(flank);
    }

    /// Resting: one period boundary, or the release.
    fn advance_stuck(&mut self, flank: u8, kr: u64, ivr: usize) {
        let zf = self.flank_z(flank);
        if self.k < kr {
            self.contact_segment(self.drive.period - self.tau, flank);
            self.k += 1;
            self.tau = 0.0;
            self.emit(boundary(self.k, zf, 0.0, true));
            return;
        }
        let tau_r = self.table.bounds[ivr];
        self.contact_segment(tau_r - self.tau, flank);
        if !self.budget_allows(kr, tau_r) {
            return;
        }
        self.emit(Event::Release {
            period: kr,
            phase: tau_r,
            flank,
        });
        self.tau = tau_r;
        self.iv = ivr;
        self.mode = Mode::Flight { z: zf, zd: 0.0 };
        self.acc0 = f64::NAN;
    }

    /// A chatter's jump to its accumulation time: one period boundary, or the stick start.
    fn advance_chatter(&mut self, flank: u8, t_inf: f64, tail_impulse: f64) {
        let period = self.drive.period;
        if t_inf >= period && self.k < self.k_end {
            self.contact_segment(period - self.tau, flank);
            self.k += 1;
            self.tau = 0.0;
            self.emit(boundary(self.k, self.flank_z(flank), 0.0, true));
            self.mode = Mode::Chatter {
                flank,
                t_inf: t_inf - period,
                tail_impulse,
            };
        } else if self.k < self.k_end {
            self.contact_segment(t_inf - self.tau, flank);
            self.tau = t_inf;
            self.iv = self.table.interval_of(t_inf);
            self.stick(flank, tail_impulse);
        } else {
            // The accumulation lies beyond the run: the stick starts at its end.
            self.tau = 0.0;
            self.stick(flank, tail_impulse);
            if !matches!(self.mode, Mode::Done(_)) {
                self.finish(Event::End { period: self.k_end });
            }
        }
    }

    /// One convexity interval of free flight from `(z, zd)`: to its end, or to an impact.
    fn advance_flight(&mut self, z: f64, zd: f64) {
        if self.replay.take_check() && self.try_replay(z, zd) {
            return;
        }
        let tb = self.table.bounds[self.iv + 1];
        let len = tb - self.tau;
        let start = Segment {
            period_index: self.k,
            phase: self.tau,
            duration: len,
            kind: SegmentKind::Flight { z0: z, z_dot0: zd },
        };
        match self.search(z, zd, len) {
            Flown::Through { z1, zd1 } => self.fly_through(start, tb, z1, zd1),
            Flown::Hit { s, flank, u, a } => self.impact(
                Segment {
                    duration: s,
                    ..start
                },
                flank,
                u,
                a,
            ),
        }
    }

    /// Locates the first impact in the current interval, evaluating the flight in closed form.
    fn search(&mut self, z: f64, zd: f64, len: f64) -> Flown {
        let mut f = Flight {
            drive: &self.drive,
            z0: z,
            zd0: zd,
            trig: std::mem::take(&mut self.trig),
        };
        f.restart(self.tau, z, zd);
        let sign = self.table.sign[self.iv];
        let out = match locate(&f, (z, zd, self.acc0), sign, len, self.pair.0) {
            None => {
                let (z1, zd1) = f.eval(len);
                Flown::Through {
                    z1: z1.clamp(0.0, self.pair.0),
                    zd1,
                }
            }
            Some((s, flank)) => {
                // ż and z̈ from one evaluation, bit for bit `eval(s).1` and `accel(s)`.
                let (u, a) = f.rate_accel(s);
                Flown::Hit { s, flank, u, a }
            }
        };
        self.trig = f.trig;
        out
    }

    /// Flight to the end of the interval, crossing a period boundary when it ends the period.
    fn fly_through(&mut self, seg: Segment, tb: f64, z1: f64, zd1: f64) {
        self.emit(Event::Segment(seg));
        self.acc0 = f64::NAN;
        self.iv += 1;
        self.tau = tb;
        self.mode = Mode::Flight { z: z1, zd: zd1 };
        if self.iv == self.table.len() {
            self.iv = 0;
            self.tau = 0.0;
            self.k += 1;
            self.emit(boundary(self.k, z1, zd1, false));
            self.replay.check_next();
        }
    }

    /// Flight `seg` ends in an impact on `flank` with approach speed `u` (m/s) and relative
    /// acceleration `a` (m/s²): the rebound, then possibly a stick or a chatter.
    fn impact(&mut self, seg: Segment, flank: u8, u: f64, a: f64) {
        let (_, r, m, _) = self.pair;
        let tau_e = seg.phase + seg.duration;
        self.emit(Event::Segment(seg));
        if !self.budget_allows(self.k, tau_e) {
            return;
        }
        // Approach speed into the flank (≤ 0 on flank 0, ≥ 0 on flank 1).
        let u = if flank == 0 { u.min(0.0) } else { u.max(0.0) };
        self.acc0 = a;
        let v = r * u.abs();
        self.emit(Event::Impact {
            period: self.k,
            phase: tau_e,
            flank,
            relative_speed: u,
            relative_acceleration: a,
            intensity: -m * (1.0 + r) * u,
        });
        let zf = self.flank_z(flank);
        let dir = if flank == 0 { 1.0 } else { -1.0 };
        self.tau = tau_e;
        self.mode = Mode::Flight { z: zf, zd: dir * v };
        if self.pressed(self.iv, flank) {
            self.settle(flank, v, a, dir);
        }
    }

    /// After an impact that the drive presses back onto `flank`: a plastic impact (rebound
    /// `v` = 0) sticks; a slow rebound whose chatter accumulates before the release is
    /// summarised.
    fn settle(&mut self, flank: u8, v: f64, a: f64, dir: f64) {
        let (_, r, m, vc) = self.pair;
        if v == 0.0 {
            self.stick(flank, 0.0);
            return;
        }
        if !(r < 1.0 && v <= vc && a != 0.0) {
            return;
        }
        let (k, tau, period) = (self.k, self.tau, self.drive.period);
        let dt = 2.0 * v / ((1.0 - r) * a.abs());
        let until_release = match self.next_release(k, self.iv, flank) {
            Some((kr, ivr)) => (kr - k) as f64 * period + self.table.bounds[ivr] - tau,
            None => f64::INFINITY,
        };
        if dt < until_release {
            let tail_impulse = dir * m * (1.0 + r) * v / (1.0 - r);
            self.emit(Event::Chatter {
                period: k,
                phase: tau,
                flank,
                duration: dt,
                tail_impulse,
            });
            self.mode = Mode::Chatter {
                flank,
                t_inf: tau + dt,
                tail_impulse,
            };
        }
    }
}

impl Iterator for Stepper {
    type Item = Event;

    /// The next event; `None` after the terminal one.
    fn next(&mut self) -> Option<Event> {
        if self.exhausted {
            return None;
        }
        let e = self.step();
        self.exhausted = e.is_terminal();
        Some(e)
    }
}

fn boundary(period: u64, z: f64, z_dot: f64, contact: bool) -> Event {
    Event::PeriodBoundary {
        period,
        z,
        z_dot,
        contact,
    }
}

/// The first impact of flight `f` (from `(z, ż, z̈₀)`, z̈₀ NaN when unknown) within `len`
/// seconds of an interval of convexity `sign`: `(local time, flank)`. The flank the gap moves
/// towards is searched first; the other only up to that crossing, and only if it is within the
/// rigorous reach of the gap there.
fn locate(
    f: &Flight,
    (z, zd, acc0): (f64, f64, f64),
    sign: i8,
    len: f64,
    j: f64,
) -> Option<(f64, u8)> {
    let scale = f.drive.period;
    let g0 = |s: f64| f.eval(s);
    let dg0 = |s: f64| f.rate_accel(s);
    let g1 = |s: f64| {
        let (a, b) = f.eval(s);
        (j - a, -b)
    };
    let dg1 = |s: f64| {
        let (a, b) = f.rate_accel(s);
        (-a, -b)
    };
    let toward1 = zd > 0.0;
    let first = if toward1 {
        first_down_crossing(&g1, &dg1, (j - z, -zd, -acc0), -sign, len, scale)
    } else {
        first_down_crossing(&g0, &dg0, (z, zd, acc0), sign, len, scale)
    };
    let window = first.unwrap_or(len);
    let second = if toward1 {
        (z <= f.reach(-1.0, window))
            .then(|| first_down_crossing(&g0, &dg0, (z, zd, acc0), sign, window, scale))
            .flatten()
    } else {
        (j - z <= f.reach(1.0, window))
            .then(|| first_down_crossing(&g1, &dg1, (j - z, -zd, -acc0), -sign, window, scale))
            .flatten()
    };
    let (hit0, hit1) = if toward1 {
        (second, first)
    } else {
        (first, second)
    };
    match (hit0, hit1) {
        (Some(a), Some(b)) if b < a => Some((b, 1u8)),
        (Some(a), _) => Some((a, 0u8)),
        (None, Some(b)) => Some((b, 1u8)),
        (None, None) => None,
    }
}
