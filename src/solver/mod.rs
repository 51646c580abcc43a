//! The event-driven rattle solver (docs/model.md sections 1–2): exact between events.
//!
//! Free flight and contact are closed-form ([`drive`]); the only numerical work is locating the
//! next event, which `events` does rigorously (no impact can be missed, grazing ones included).
//! An impact applies Newton's restitution law `ż⁺ = −r ż⁻` and is reported with its signed
//! intensity `I = m(ẋ⁺ − ẋ⁻)`. A rebound slower than the chatter speed `v_c` that the drive keeps
//! pressing onto the flank until its accumulation time `t∞ = t + 2v/((1 − r)|z̈|)` is a complete
//! chatter: the solver jumps to `t∞` and the idler sticks, the unresolved tail summarised as the
//! impulse `m(1 + r)v/(1 − r)`. A sticking idler is released at the next sign change of
//! `ÿ + F/m`. Time is kept as (period index, phase) so that its resolution does not decay over
//! long runs.
//!
//! Exactly repeating periods are replayed, not recomputed: the computation of a period depends
//! only on the relative state at its start and on phases, so when two consecutive period
//! boundaries are crossed in flight in bit-identical states and the orbit sticks (superstable),
//! every later period is a copy of the last one, shifted by whole periods — bit for bit what
//! recomputing it gives ([`simulate_without_replay`] recomputes, and a test compares the two).
//!
//! Accuracy: impact times are refined to `1e-15 T` (bracketing Newton); where the approach speed
//! `u` is not tiny, the time is then accurate to about `1e-12 T`. At a grazing contact the time
//! is set by the gap's rounding error δz ≈ 1e-19 m: about `√(2 δz / |z̈|)`; for slow chatter
//! impacts `δz / |u|`.
//!
//! # The event stream
//!
//! The core is a stepper ([`Stepper`], in [`stepper`]): [`Stepper::step`] advances the state to
//! the next [`Event`] and reports it, and the stepper is also an iterator of events that ends
//! after the terminal one. Everything a run produces is computed by consumers (observers) of that
//! stream, each fed every event in order: the impact and stick record and the summary computed
//! from it (`record`), the stroboscopic sequence and its period ([`period`]), the Lyapunov
//! tangent (`tangent`), the dense output ([`trajectory`]), and the replay, which records a
//! template period from a sub-run's stream (`replay`). `run` wires them into a [`Simulation`]
//! and calls `progress` at every period boundary after the start. Later analyses can consume
//! the stream the same way.
//!
//! Times are (period index k, phase τ in s), `t = k·T + τ`; gaps z in m (0 ≤ z ≤ backlash),
//! rates ż in m/s, accelerations in m/s², impulses and intensities in N·s, durations in s.
//! The events, in the order they come:
//! - [`Event::PeriodBoundary`] `{ period, z, z_dot, contact }`: the state at `t = kT`. The stream
//!   opens with k = 0 (the initial state); then every boundary k = 1 … n (n the run's periods)
//!   comes exactly once, after the segments that end there. When a flight reaches a flank
//!   exactly at kT, the boundary carries the approaching state and the impact follows at phase
//!   0; the stroboscopic sequence ([`period`]) takes the post-impact state of an impact within
//!   [`AT_BOUNDARY`]` · T` of kT, and the record puts such an impact in period k.
//! - [`Event::Segment`]: a closed-form piece traversed (free flight from `(z0, z_dot0)`, or
//!   resting on a flank), `period_index`, `phase` and `duration` in s. Segments are contiguous
//!   and tile the run; flight segments also end at the sign changes of `ÿ + F/m`.
//! - [`Event::Impact`] `{ period, phase, flank, relative_speed, relative_acceleration, intensity
//!   }`: after the flight segment that ends on the flank; the rebound `ż⁺ = −r ż⁻` starts the
//!   next flight segment, unless a stick or a chatter follows at once.
//! - [`Event::Chatter`] `{ period, phase, flank, duration, tail_impulse }`: right after the impact
//!   whose rebound chatters out; the contact segments and boundaries up to `t∞ = t + duration`
//!   follow, then the stick start at `t∞`.
//! - [`Event::StickStart`] `{ period, phase, flank, tail_impulse }`: at the start of the run
//!   (right after the first boundary), after a plastic impact, or at a chatter's `t∞` (at the end
//!   of the run when `t∞` lies beyond it). Contact segments and boundaries follow until the
//!   release or the end.
//! - [`Event::Release`] `{ period, phase, flank }`: the drive stops pressing the idler onto the
//!   flank; a flight segment from the flank with ż = 0 follows.
//! - [`Event::Repeat`] `{ period }`: with replay, once the orbit repeats exactly, each later
//!   period comes as this one event, followed by its end boundary; its events are
//!   [`Stepper::template`] moved to the period ([`Event::in_period`]), bit for bit those that
//!   recomputing gives.
//! - [`Event::End`] `{ period: n }` after the last boundary (or the stick start at the end), or
//!   [`Event::BudgetSpent`] `{ period, phase, budget }` when one more impact, stick start or
//!   release would exceed `run.max_events` (for repeated periods the budget is checked after each
//!   period and an excess reported at its start): terminal, repeated by further steps.
//!
//! Impacts, stick starts (not the one at the start of the run) and releases are the events that
//! [`Stats::events`] counts and the budget limits.

pub mod drive;
pub(crate) mod events;
pub mod period;
mod record;
mod replay;
mod run;
pub mod stepper;
mod tangent;
pub mod trajectory;

use crate::error::Error;
use crate::scenario::Scenario;
pub use events::search_segments_per_period;
pub use period::{StrobePoint, AT_BOUNDARY};
use serde::Serialize;
pub use stepper::{Event, Stepper};
pub use tangent::{saltation, shear};
pub use trajectory::{Segment, SegmentKind, State, Trajectory};

/// One impact of the idler on a flank.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Impact {
    /// Time from the start of the run, s: `period · T + phase`.
    pub t: f64,
    /// Index of the excitation period the impact belongs to (the solver's time representation;
    /// not serialised).
    #[serde(skip)]
    pub period: u64,
    /// Phase of the impact in its period, s, in `[0, T)`: the solver's own phase, so its
    /// resolution does not decay over long runs (impact maps use it, never `t mod T`). An
    /// impact within [`period::AT_BOUNDARY`]` · T` before a period boundary belongs to the
    /// period that starts there, at phase 0 (and `t` is that boundary's time). Not serialised.
    #[serde(skip)]
    pub phase: f64,
    /// Flank hit: 0 (z = 0, the driving flank) or 1 (z = backlash).
    pub flank: u8,
    /// Impact intensity I = m(ẋ⁺ − ẋ⁻), N·s: positive on flank 0, negative on flank 1.
    pub intensity: f64,
    /// Idler displacement x at the impact, m.
    pub x: f64,
    /// Approach speed ẋ⁻ − ẏ, m/s: negative on flank 0, positive on flank 1.
    pub relative_speed: f64,
}

/// One sticking interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Stick {
    /// Flank the idler rests on, 0 or 1.
    pub flank: u8,
    /// Start, s: the chatter's accumulation time, the plastic impact, or the start of the run.
    pub start: f64,
    /// Release, s; `None` when still stuck at the end of the run.
    pub release: Option<f64>,
    /// Summed impulse of the unresolved chatter tail, N·s, signed like intensities (0 when the
    /// stick began without a chatter tail).
    pub tail_impulse: f64,
}

/// The motion summary of docs/formats.md.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Summary {
    /// Reported impacts in the recorded window divided by the recorded periods.
    pub impacts_per_period: f64,
    /// Largest |I| over the recorded impacts, N·s (0 without impacts).
    pub max_abs_intensity: f64,
    /// Period n of the stroboscopic sequence when periodic, `None` otherwise.
    pub period: Option<u32>,
}

/// Lyapunov exponents of the stroboscopic map over the recorded window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Lyapunov {
    /// The two exponents, largest first, in nepers per excitation period (divide by T for
    /// per second); `None` when the orbit sticks in the recorded window (superstable: every
    /// perturbation is annihilated, the exponents are −∞).
    pub per_period: Option<[f64; 2]>,
    /// Whether the orbit sticks inside the recorded window.
    pub superstable: bool,
    /// Recorded periods left out of the average because the stroboscopic map has no
    /// linearisation there: an impact in the period grazed exactly (approach speed 0, so the
    /// saltation term `(1 + r) a / u` is unbounded), or the tangent's entries overflowed. The
    /// exponents are the average over the other periods (`None` when no period is left).
    pub graze_periods: u64,
}

impl Lyapunov {
    /// The largest exponent in nepers per second (`None` when superstable), given the period T
    /// in s.
    pub fn largest_per_second(&self, period: f64) -> Option<f64> {
        self.per_period.map(|l| l[0] / period)
    }
}

/// Solver statistics (for tests that pin the amount of work, and for benchmarks).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Stats {
    /// Events over the whole run: impacts, stick starts and releases.
    pub events: u64,
    /// Reported impacts over the whole run.
    pub impacts: u64,
    /// Complete chatters summarised into a stick.
    pub chatters: u64,
    /// Closed-form segments traversed (flights and contacts).
    pub segments: u64,
}

impl Stats {
    /// Counts one reported event: impacts, stick starts and releases are events; every
    /// segment, impact and chatter is also counted in its own field.
    fn count(&mut self, e: &Event) {
        match e {
            Event::Segment(_) => self.segments += 1,
            Event::Impact { .. } => {
                self.events += 1;
                self.impacts += 1;
            }
            Event::Chatter { .. } => self.chatters += 1,
            Event::StickStart { .. } | Event::Release { .. } => self.events += 1,
            Event::PeriodBoundary { .. }
            | Event::Repeat { .. }
            | Event::End { .. }
            | Event::BudgetSpent { .. } => {}
        }
    }

    /// Adds the work counted in `other`.
    fn add(&mut self, other: &Stats) {
        self.events += other.events;
        self.impacts += other.impacts;
        self.chatters += other.chatters;
        self.segments += other.segments;
    }
}

/// The result of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation {
    /// Impacts in the recorded window, in time order.
    pub impacts: Vec<Impact>,
    /// Sticking intervals overlapping the recorded window.
    pub sticks: Vec<Stick>,
    /// The state at every period boundary of the recorded window (record_periods + 1 points).
    pub strobe: Vec<StrobePoint>,
    /// Motion summary.
    pub summary: Summary,
    /// Dense output over the recorded window (empty unless asked for).
    pub trajectory: Trajectory,
    /// Lyapunov exponents of the stroboscopic map (saltation matrices at impacts).
    pub lyapunov: Lyapunov,
    /// Work done.
    pub stats: Stats,
    /// Start of the recorded window, s.
    pub record_start: f64,
    /// End of the run, s.
    pub record_end: f64,
}

/// What to keep, and how to report progress.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Options {
    /// Keep the closed-form segments of the recorded window for dense output.
    pub keep_trajectory: bool,
    /// Also keep the segments of the transient (for plots of the start-up).
    pub keep_transient: bool,
}

/// Runs a scenario with default options (no dense output).
pub fn simulate(s: &Scenario) -> Result<Simulation, Error> {
    simulate_with(s, Options::default(), &mut |_, _| true)
}

/// Runs a scenario. `progress(done, total)` is called at every period boundary with the number
/// of periods done and in all; returning `false` cancels the run ([`crate::error::SolverError::Cancelled`]).
pub fn simulate_with(
    s: &Scenario,
    opts: Options,
    progress: &mut dyn FnMut(u64, u64) -> bool,
) -> Result<Simulation, Error> {
    run::run(s, opts, true, progress)
}

/// Runs a scenario recomputing every period, without the replay of exactly repeating sticking
/// periods that [`simulate_with`] does. The results are bit-identical (a test checks it); this
/// exists to verify that, and to benchmark the event search itself.
pub fn simulate_without_replay(
    s: &Scenario,
    opts: Options,
    progress: &mut dyn FnMut(u64, u64) -> bool,
) -> Result<Simulation, Error> {
    run::run(s, opts, false, progress)
}
