//! The event-driven rattle solver (MODEL.md sections 1–2): exact between events.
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

pub mod drive;
pub(crate) mod events;
pub mod trajectory;

use crate::analysis::periodicity::{detect_period, StrobePoint};
use crate::error::{Error, SolverError};
use crate::scenario::Scenario;
use drive::Drive;
use events::{first_down_crossing, ConvexityTable};
use serde::Serialize;
pub use trajectory::{Segment, SegmentKind, State, Trajectory};

/// One impact of the idler on a flank.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Impact {
    /// Time from the start of the run, s.
    pub t: f64,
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

/// The motion summary of INTERFACES.md.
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
/// of periods done and in all; returning `false` cancels the run ([`SolverError::Cancelled`]).
pub fn simulate_with(
    s: &Scenario,
    opts: Options,
    progress: &mut dyn FnMut(u64, u64) -> bool,
) -> Result<Simulation, Error> {
    Solver::new(s, opts).run(progress)
}

/// Runs a scenario recomputing every period, without the replay of exactly repeating sticking
/// periods that [`simulate_with`] does. The results are bit-identical (a test checks it); this
/// exists to verify that, and to benchmark the event search itself.
pub fn simulate_without_replay(
    s: &Scenario,
    opts: Options,
    progress: &mut dyn FnMut(u64, u64) -> bool,
) -> Result<Simulation, Error> {
    let mut solver = Solver::new(s, opts);
    solver.replay = false;
    solver.run(progress)
}

enum Mode {
    Flight { z: f64, zd: f64 },
    Stuck { flank: u8 },
}

/// Linearised dynamics of the stroboscopic map, carried along the run: a 2×2 tangent matrix
/// `M = ∂(z, ż)/∂(z₀, ż₀)`, row-major. Free flight for `s` seconds is the shear
/// `[[1, s], [0, 1]]` (z̈ depends on time only); an impact with approach speed `u` and relative
/// acceleration `a` is the saltation matrix `[[−r, 0], [(1 + r)a/u, −r]]` (determinant r²);
/// sticking annihilates every perturbation (M = 0, superstable). At every period boundary the
/// columns are re-orthonormalised (Gram–Schmidt) and, inside the recorded window, the logarithms
/// of their stretches summed: the two Lyapunov exponents of the stroboscopic map.
struct Tangent {
    m: [f64; 4],
    flight: f64,
    log_sum: [f64; 2],
    periods: u64,
    superstable: bool,
}

impl Tangent {
    fn new() -> Self {
        Self {
            m: [1.0, 0.0, 0.0, 1.0],
            flight: 0.0,
            log_sum: [0.0; 2],
            periods: 0,
            superstable: false,
        }
    }

    fn shear(&mut self) {
        let s = self.flight;
        self.m[0] += s * self.m[2];
        self.m[1] += s * self.m[3];
        self.flight = 0.0;
    }

    fn impact(&mut self, r: f64, u: f64, a: f64) {
        self.shear();
        let c = (1.0 + r) * a / u;
        let [m00, m01, m10, m11] = self.m;
        self.m = [-r * m00, -r * m01, c * m00 - r * m10, c * m01 - r * m11];
        if !self.m.iter().all(|v| v.is_finite()) {
            self.m = [0.0; 4]; // an exact graze (u = 0) has no linearisation
        }
    }

    fn stick(&mut self, recording: bool) {
        self.m = [0.0; 4];
        self.flight = 0.0;
        if recording {
            self.superstable = true;
        }
    }

    /// At a period boundary; `recorded` says whether the period just completed was recorded.
    fn boundary(&mut self, recorded: bool) {
        self.shear();
        let [a, b, c, d] = self.m;
        let n1 = a.hypot(c);
        if n1 == 0.0 || !n1.is_finite() {
            // Collapsed by a stick (or a graze): start afresh; a stick inside the record window
            // has already marked the orbit superstable.
            self.m = [1.0, 0.0, 0.0, 1.0];
            return;
        }
        let (q1a, q1c) = (a / n1, c / n1);
        let proj = q1a * b + q1c * d;
        let (vb, vd) = (b - proj * q1a, d - proj * q1c);
        let n2 = vb.hypot(vd);
        if recorded {
            self.log_sum[0] += n1.ln();
            self.log_sum[1] += n2.ln();
            self.periods += 1;
        }
        if n2 == 0.0 {
            self.m = [q1a, -q1c, q1c, q1a];
        } else {
            self.m = [q1a, vb / n2, q1c, vd / n2];
        }
    }
}

struct Solver<'a> {
    s: &'a Scenario,
    drive: Drive,
    table: ConvexityTable,
    opts: Options,
    k_rec: u64,
    k_end: u64,
    impacts: Vec<Impact>,
    sticks: Vec<Stick>,
    strobe: Vec<StrobePoint>,
    segments: Vec<Segment>,
    stats: Stats,
    tangent: Tangent,
    /// Replay exactly periodic sticking periods instead of recomputing them.
    replay: bool,
    /// The relative state at the last period boundary crossed in flight, as bits.
    last_boundary: Option<(u64, u64)>,
}

impl<'a> Solver<'a> {
    fn new(s: &'a Scenario, opts: Options) -> Self {
        let drive = Drive::new(s);
        let table = ConvexityTable::new(&drive);
        let k_rec = u64::from(s.run.transient_periods);
        let k_end = k_rec + u64::from(s.run.record_periods);
        Self {
            s,
            drive,
            table,
            opts,
            k_rec,
            k_end,
            impacts: Vec::new(),
            sticks: Vec::new(),
            strobe: Vec::new(),
            segments: Vec::new(),
            stats: Stats::default(),
            tangent: Tangent::new(),
            replay: true,
            last_boundary: None,
        }
    }

    fn time(&self, k: u64, tau: f64) -> f64 {
        k as f64 * self.drive.period + tau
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

    fn record_segment(&mut self, k: u64, tau: f64, dur: f64, kind: SegmentKind) {
        self.stats.segments += 1;
        if self.opts.keep_trajectory && (k >= self.k_rec || self.opts.keep_transient) && dur > 0.0 {
            self.segments.push(Segment {
                period_index: k,
                phase: tau,
                duration: dur,
                kind,
            });
        }
    }

    fn push_strobe(&mut self, k: u64, z: f64, zd: f64, contact: bool) {
        if k >= self.k_rec && k <= self.k_end {
            self.strobe.push(StrobePoint {
                t: self.time(k, 0.0),
                z,
                z_dot: zd,
                contact,
            });
        }
    }

    /// Reaching the start of period `k` (k ≥ 1) in `state` = (z, ż, contact).
    fn cross_boundary(&mut self, k: u64, z: f64, zd: f64, contact: bool) {
        self.push_strobe(k, z, zd, contact);
        self.tangent.boundary(k > self.k_rec);
    }

    fn count_event(&mut self, k: u64, tau: f64) -> Result<(), Error> {
        self.stats.events += 1;
        if self.stats.events > self.s.run.max_events {
            return Err(SolverError::EventBudgetExceeded {
                budget: self.s.run.max_events,
                t: self.time(k, tau),
            }
            .into());
        }
        Ok(())
    }

    fn stick(&mut self, flank: u8, k: u64, tau: f64, tail_impulse: f64) -> Result<(), Error> {
        self.count_event(k, tau)?;
        self.tangent.stick(k >= self.k_rec);
        self.sticks.push(Stick {
            flank,
            start: self.time(k, tau),
            release: None,
            tail_impulse,
        });
        Ok(())
    }

    /// One period from the relative state `(z, ż)` in flight at phase 0, computed by a sub-run.
    /// It is called when two consecutive period boundaries were crossed in flight in exactly the
    /// same state (bit for bit): the computation of a period depends only on that state and on
    /// phases, so every later period repeats the last one exactly. Only orbits that stick are
    /// replayed (superstable: their tangent needs no propagation); `None` otherwise.
    fn periodic_template(&self, z: f64, zd: f64) -> Result<Option<Simulation>, Error> {
        let mut one = self.s.clone();
        one.run.transient_periods = 0;
        one.run.record_periods = 1;
        one.run.max_events = u64::MAX;
        one.run.initial = Some(crate::scenario::InitialState { z, z_dot: zd });
        let opts = Options {
            keep_trajectory: self.opts.keep_trajectory,
            keep_transient: true,
        };
        let mut sub = Solver::new(&one, opts);
        sub.replay = false;
        let t = sub.run(&mut |_, _| true)?;
        let repeats = t.strobe.last().is_some_and(|e| {
            !e.contact && e.z.to_bits() == z.to_bits() && e.z_dot.to_bits() == zd.to_bits()
        });
        let sticks = !t.sticks.is_empty() && t.sticks.iter().all(|st| st.release.is_some());
        Ok((repeats && sticks).then_some(t))
    }

    /// Appends copies of `template` (one period from the boundary state `state`) for the periods
    /// `from .. k_end`, exactly as recomputing them would produce them.
    fn replay_periods(
        &mut self,
        template: &Simulation,
        from: u64,
        state: (f64, f64),
        progress: &mut dyn FnMut(u64, u64) -> bool,
    ) -> Result<(), Error> {
        let ts = template.stats;
        for m in from..self.k_end {
            for st in &template.sticks {
                let (start, release) =
                    (self.time(m, st.start), st.release.map(|r| self.time(m, r)));
                self.sticks.push(Stick {
                    start,
                    release,
                    ..*st
                });
            }
            if m >= self.k_rec {
                for i in &template.impacts {
                    let t = self.time(m, i.t);
                    self.impacts.push(Impact { t, ..*i });
                }
            }
            if self.opts.keep_trajectory && (m >= self.k_rec || self.opts.keep_transient) {
                for seg in &template.trajectory.segments {
                    self.segments.push(Segment {
                        period_index: m,
                        ..*seg
                    });
                }
            }
            self.stats.events += ts.events;
            self.stats.impacts += ts.impacts;
            self.stats.chatters += ts.chatters;
            self.stats.segments += ts.segments;
            if self.stats.events > self.s.run.max_events {
                return Err(SolverError::EventBudgetExceeded {
                    budget: self.s.run.max_events,
                    t: self.time(m, 0.0),
                }
                .into());
            }
            self.tangent.stick(m >= self.k_rec);
            self.cross_boundary(m + 1, state.0, state.1, false);
            if !progress(m + 1, self.k_end) {
                return Err(SolverError::Cancelled {
                    t: self.time(m + 1, 0.0),
                }
                .into());
            }
        }
        Ok(())
    }

    fn run(mut self, progress: &mut dyn FnMut(u64, u64) -> bool) -> Result<Simulation, Error> {
        let pair = self.s.pair;
        let (j, r, m) = (pair.backlash, pair.restitution, pair.mass);
        let period = self.drive.period;
        let vc = self.s.run.chatter_speed;
        let n_iv = self.table.len();
        let (mut k, mut tau, mut iv) = (0u64, 0.0f64, 0usize);
        let mut mode = match self.s.run.initial {
            Some(init) if init.z == 0.0 && init.z_dot == 0.0 && self.pressed(0, 0) => {
                Mode::Stuck { flank: 0 }
            }
            Some(init) if init.z == j && init.z_dot == 0.0 && self.pressed(0, 1) => {
                Mode::Stuck { flank: 1 }
            }
            Some(init) => Mode::Flight {
                z: init.z,
                zd: init.z_dot,
            },
            None if self.pressed(0, 0) => Mode::Stuck { flank: 0 },
            None => Mode::Flight { z: 0.0, zd: 0.0 },
        };
        match mode {
            Mode::Stuck { flank } => {
                self.sticks.push(Stick {
                    flank,
                    start: 0.0,
                    release: None,
                    tail_impulse: 0.0,
                });
                self.tangent.stick(self.k_rec == 0);
                let z = if flank == 0 { 0.0 } else { j };
                self.push_strobe(0, z, 0.0, true);
            }
            Mode::Flight { z, zd } => self.push_strobe(0, z, zd, false),
        }
        let drive = self.drive.clone();
        let mut flight = drive.flight(0.0, 0.0, 0.0);
        let t_end = self.time(self.k_end, 0.0);
        // z̈ at the start of the current flight segment when known (after an impact), else NaN.
        let mut acc0 = f64::NAN;

        'run: while k < self.k_end {
            match mode {
                Mode::Stuck { flank } => {
                    let zf = if flank == 0 { 0.0 } else { j };
                    let rel = self.next_release(k, iv, flank);
                    let (k_r, iv_r) = match rel {
                        Some((kr, ivr)) if kr < self.k_end => (kr, ivr),
                        _ => (self.k_end, 0),
                    };
                    let tau_r = self.table.bounds[iv_r];
                    // Contact until the release, crossing period boundaries on the way.
                    let mut kk = k;
                    let mut start = tau;
                    while kk < k_r {
                        self.record_segment(
                            kk,
                            start,
                            period - start,
                            SegmentKind::Contact { flank },
                        );
                        self.tangent.stick(kk >= self.k_rec);
                        kk += 1;
                        start = 0.0;
                        self.cross_boundary(kk, zf, 0.0, true);
                        if !progress(kk, self.k_end) {
                            return Err(SolverError::Cancelled {
                                t: self.time(kk, 0.0),
                            }
                            .into());
                        }
                    }
                    if k_r >= self.k_end {
                        break;
                    }
                    self.record_segment(k_r, start, tau_r - start, SegmentKind::Contact { flank });
                    self.count_event(k_r, tau_r)?;
                    if let Some(st) = self.sticks.last_mut() {
                        st.release = Some(k_r as f64 * period + tau_r);
                    }
                    k = k_r;
                    tau = tau_r;
                    iv = iv_r;
                    mode = Mode::Flight { z: zf, zd: 0.0 };
                    acc0 = f64::NAN;
                }
                Mode::Flight { z, zd } => {
                    let tb = self.table.bounds[iv + 1];
                    let len = tb - tau;
                    let sign = self.table.sign[iv];
                    flight.restart(tau, z, zd);
                    let f = &flight;
                    let scale = period;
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
                    // Search the flank the gap moves towards first; the other only up to that
                    // crossing, and only if it is within the rigorous reach of the gap there.
                    let toward1 = zd > 0.0;
                    let first = if toward1 {
                        first_down_crossing(&g1, &dg1, (j - z, -zd, -acc0), -sign, len, scale)
                    } else {
                        first_down_crossing(&g0, &dg0, (z, zd, acc0), sign, len, scale)
                    };
                    let window = first.unwrap_or(len);
                    let second = if toward1 {
                        (z <= f.reach(-1.0, window))
                            .then(|| {
                                first_down_crossing(&g0, &dg0, (z, zd, acc0), sign, window, scale)
                            })
                            .flatten()
                    } else {
                        (j - z <= f.reach(1.0, window))
                            .then(|| {
                                first_down_crossing(
                                    &g1,
                                    &dg1,
                                    (j - z, -zd, -acc0),
                                    -sign,
                                    window,
                                    scale,
                                )
                            })
                            .flatten()
                    };
                    let (hit0, hit1) = if toward1 {
                        (second, first)
                    } else {
                        (first, second)
                    };
                    let hit = match (hit0, hit1) {
                        (Some(a), Some(b)) if b < a => Some((b, 1u8)),
                        (Some(a), _) => Some((a, 0u8)),
                        (None, Some(b)) => Some((b, 1u8)),
                        (None, None) => None,
                    };
                    match hit {
                        None => {
                            let (mut z1, zd1) = f.eval(len);
                            z1 = z1.clamp(0.0, j);
                            self.record_segment(
                                k,
                                tau,
                                len,
                                SegmentKind::Flight { z0: z, z_dot0: zd },
                            );
                            self.tangent.flight += len;
                            acc0 = f64::NAN;
                            iv += 1;
                            tau = tb;
                            mode = Mode::Flight { z: z1, zd: zd1 };
                            if iv == n_iv {
                                iv = 0;
                                tau = 0.0;
                                k += 1;
                                self.cross_boundary(k, z1, zd1, false);
                                if !progress(k, self.k_end) {
                                    return Err(SolverError::Cancelled {
                                        t: self.time(k, 0.0),
                                    }
                                    .into());
                                }
                                let bits = (z1.to_bits(), zd1.to_bits());
                                if self.replay
                                    && k < self.k_end
                                    && z1 > 0.0
                                    && z1 < j
                                    && self.last_boundary == Some(bits)
                                {
                                    match self.periodic_template(z1, zd1)? {
                                        Some(t) => {
                                            self.replay_periods(&t, k, (z1, zd1), progress)?;
                                            break 'run;
                                        }
                                        None => self.replay = false,
                                    }
                                }
                                self.last_boundary = Some(bits);
                            }
                        }
                        Some((s_hit, flank)) => {
                            let (_, u) = f.eval(s_hit);
                            let a_rel = f.accel(s_hit);
                            let tau_e = tau + s_hit;
                            self.record_segment(
                                k,
                                tau,
                                s_hit,
                                SegmentKind::Flight { z0: z, z_dot0: zd },
                            );
                            self.count_event(k, tau_e)?;
                            self.stats.impacts += 1;
                            // Approach speed into the flank (≤ 0 on flank 0, ≥ 0 on flank 1).
                            let u = if flank == 0 { u.min(0.0) } else { u.max(0.0) };
                            self.tangent.flight += s_hit;
                            self.tangent.impact(r, u, a_rel);
                            acc0 = a_rel;
                            let v = r * u.abs();
                            let intensity = -m * (1.0 + r) * u;
                            if k >= self.k_rec {
                                let zf = if flank == 0 { 0.0 } else { j };
                                self.impacts.push(Impact {
                                    t: self.time(k, tau_e),
                                    flank,
                                    intensity,
                                    x: self.drive.y(tau_e) + zf,
                                    relative_speed: u,
                                });
                            }
                            let zf = if flank == 0 { 0.0 } else { j };
                            let dir = if flank == 0 { 1.0 } else { -1.0 };
                            tau = tau_e;
                            mode = Mode::Flight { z: zf, zd: dir * v };
                            if self.pressed(iv, flank) {
                                if v == 0.0 {
                                    self.stick(flank, k, tau, 0.0)?;
                                    mode = Mode::Stuck { flank };
                                } else if r < 1.0 && v <= vc && a_rel != 0.0 {
                                    let dt = 2.0 * v / ((1.0 - r) * a_rel.abs());
                                    let until_release = match self.next_release(k, iv, flank) {
                                        Some((kr, ivr)) => {
                                            (kr - k) as f64 * period + self.table.bounds[ivr] - tau
                                        }
                                        None => f64::INFINITY,
                                    };
                                    if dt < until_release {
                                        self.stats.chatters += 1;
                                        // Jump to t∞ (possibly in a later period), resting.
                                        let mut t_inf = tau + dt;
                                        let mut start = tau;
                                        while t_inf >= period && k < self.k_end {
                                            self.record_segment(
                                                k,
                                                start,
                                                period - start,
                                                SegmentKind::Contact { flank },
                                            );
                                            t_inf -= period;
                                            start = 0.0;
                                            k += 1;
                                            self.tangent.stick(k > self.k_rec);
                                            self.cross_boundary(k, zf, 0.0, true);
                                        }
                                        if k < self.k_end {
                                            self.record_segment(
                                                k,
                                                start,
                                                t_inf - start,
                                                SegmentKind::Contact { flank },
                                            );
                                        }
                                        if k >= self.k_end {
                                            self.stick(
                                                flank,
                                                self.k_end,
                                                0.0,
                                                dir * m * (1.0 + r) * v / (1.0 - r),
                                            )?;
                                            break;
                                        }
                                        tau = t_inf;
                                        iv = self.table.interval_of(tau);
                                        self.stick(
                                            flank,
                                            k,
                                            tau,
                                            dir * m * (1.0 + r) * v / (1.0 - r),
                                        )?;
                                        mode = Mode::Stuck { flank };
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }

        let record_start = self.time(self.k_rec, 0.0);
        let sticks: Vec<Stick> = self
            .sticks
            .iter()
            .filter(|st| st.start < t_end && st.release.is_none_or(|rel| rel > record_start))
            .copied()
            .collect();
        let max_abs_intensity = self
            .impacts
            .iter()
            .map(|i| i.intensity.abs())
            .fold(0.0, f64::max);
        let record_periods = self.s.run.record_periods;
        let v_scale: f64 = self.drive.harmonics.iter().map(|h| h.vel).sum();
        let v_scale = self
            .strobe
            .iter()
            .map(|p| p.z_dot.abs())
            .fold(v_scale, f64::max);
        let period_n = detect_period(&self.strobe, j, v_scale);
        let tg = &self.tangent;
        let lyapunov = Lyapunov {
            superstable: tg.superstable,
            per_period: (!tg.superstable && tg.periods > 0).then(|| {
                let n = tg.periods as f64;
                let (a, b) = (tg.log_sum[0] / n, tg.log_sum[1] / n);
                if a >= b {
                    [a, b]
                } else {
                    [b, a]
                }
            }),
        };
        Ok(Simulation {
            summary: Summary {
                impacts_per_period: self.impacts.len() as f64 / f64::from(record_periods),
                max_abs_intensity,
                period: period_n,
            },
            impacts: self.impacts,
            sticks,
            strobe: self.strobe,
            trajectory: Trajectory {
                drive: self.drive,
                segments: self.segments,
            },
            lyapunov,
            stats: self.stats,
            record_start,
            record_end: t_end,
        })
    }
}
