//! Newton shooting for period-n orbits of the stroboscopic map, with its exact Jacobian
//! (docs/model.md section 3, "Periodic orbits and continuation").
//!
//! [`map`] evaluates `P^n` from a state at phase 0 by stepping the solver's public
//! [`Stepper`] over n periods (no replay) and consuming its event stream: the image is the
//! state at boundary n with the stroboscopic convention of the solver (an impact within
//! [`AT_BOUNDARY`]` · T` of the boundary gives the post-impact state, taken from the solver's
//! own strobe observer), and the raw tangent `M = ∂(z, ż)/∂(z₀, ż₀)` is carried along the same
//! events: the shear `[[1, s], [0, 1]]` over s seconds of flight, the saltation matrix
//! `[[−r, 0], [(1 + r)a/u, −r]]` at an impact of approach speed u and relative acceleration a,
//! and 0 through a stick or a chatter. An impact that the convention puts at the closing boundary
//! is linearised there too, so the Jacobian is the derivative of the map as sampled.
//!
//! [`shoot`] runs Newton's method on `G(s) = P^n(s) − s` in the scaled state
//! `(z/j, ż/v_s)`, `v_s = R_d Σ H_k`, with `J = DP^n − I`, damped so that iterates stay in
//! `0 ≤ z ≤ j` (and a state on a flank does not move into it), with a backtracking line search
//! on ‖G‖₂. Units: z in m, ż in m/s, times in s, intensities in N·s.

use super::floquet;
use super::{Orbit, OrbitImpact};
use crate::error::{finite, in_range, whole, Allowed, Error, OrbitError, ParamError, SolverError};
use crate::model::InitialState;
use crate::scenario::Scenario;
use crate::solver::drive::{check_scales, Drive};
use crate::solver::period::Strobe;
use crate::solver::{Event, SegmentKind, Stepper, AT_BOUNDARY};

/// Largest orbit period n that [`map`] and [`shoot`] accept, in excitation periods.
pub const MAX_ORBIT_PERIOD: u32 = 10_000;

/// Settings of Newton's method (defaults: tolerance 1e-12 scaled, 40 iterations).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShootOptions {
    /// Convergence threshold on the scaled residual ‖P^n(s) − s‖∞ (z over the backlash, ż over
    /// R_d Σ H_k), dimensionless, > 0.
    pub tolerance: f64,
    /// Most Newton iterations (map evaluations of the line search not counted).
    pub max_iterations: u32,
}

impl Default for ShootOptions {
    fn default() -> Self {
        Self {
            tolerance: 1e-12,
            max_iterations: 40,
        }
    }
}

/// One evaluation of P^n from `state` at t = 0 (phase 0) of scenario `s` (its run settings'
/// chatter speed, budget; NOT its transient/record settings): the image, the exact Jacobian and
/// the orbit features on the way.
#[derive(Debug, Clone, PartialEq)]
pub struct MapImage {
    /// Gap at boundary n, m (post-impact at an impact there).
    pub z: f64,
    /// Gap rate at boundary n, m/s.
    pub z_dot: f64,
    /// Whether the idler rests on a flank at boundary n.
    pub contact: bool,
    /// `DP^n = ∂(z, ż)/∂(z₀, ż₀)`, row-major, units `[[1, s], [1/s, 1]]` (0 if it sticks, 0
    /// and `grazed` at an exact graze).
    pub jacobian: [f64; 4],
    /// The impacts over `[0, nT)`, in time order; an impact the strobe convention puts at
    /// boundary n is reported at t = 0, as the orbit's impact at its strobe.
    pub impacts: Vec<OrbitImpact>,
    /// Whether the motion sticks (or chatters into a stick) on the way: `DP^n = 0`.
    pub sticks: bool,
    /// Smallest distance of an interior flight extremum (ż = 0) from the flank it turns towards
    /// (a maximum from flank 1, a minimum from flank 0), m: grazing at 0; infinite without one.
    pub flank_clearance: f64,
    /// Smallest |approach speed| of the impacts, m/s (infinite without impacts).
    pub min_approach_speed: f64,
    /// An exact graze (approach speed 0, not followed by a stick): the Jacobian is undefined.
    pub grazed: bool,
}

/// One evaluation of P^n from `state` at t = 0 (phase 0) of scenario `s` (its run settings'
/// chatter speed, budget; NOT its transient/record settings): the image, the exact Jacobian and
/// the orbit features on the way. `period` n in 1 ..= [`MAX_ORBIT_PERIOD`]; `state` must lie in
/// the gap and, on a flank, not move into it (errors name `period`, `initial.z`,
/// `initial.z_dot`). Running out of `run.max_events` is the solver's budget error.
pub fn map(s: &Scenario, period: u32, state: InitialState) -> Result<MapImage, Error> {
    check_period(period)?;
    check_state(state, s.pair.backlash)?;
    let n = u64::from(period);
    let mut sc = s.clone();
    sc.run.initial = Some(state);
    sc.run.transient_periods = 0;
    sc.run.record_periods = period + 1;
    let mut st = Stepper::new(&sc).with_replay(false);
    check_scales(s, st.drive())?;
    let mut strobe = Strobe::new(st.drive(), s.pair.restitution, n, n + 1);
    let mut walk = Walk::new(st.drive(), s, n);
    loop {
        let e = st.step();
        if walk.past_end(&e) {
            break;
        }
        if let Event::BudgetSpent {
            period,
            phase,
            budget,
        } = e
        {
            let t = st.time(period, phase);
            return Err(SolverError::EventBudgetExceeded { budget, t }.into());
        }
        strobe.observe(&e);
        walk.observe(&e, st.drive());
    }
    let (points, _) = strobe.finish(&st);
    let image = points.first().copied().ok_or(OrbitError::NotConverged {
        period,
        iterations: 0,
        residual: f64::NAN,
        tolerance: f64::NAN,
    })?;
    Ok(walk.finish(image.z, image.z_dot, image.contact))
}

fn check_period(period: u32) -> Result<(), ParamError> {
    whole(
        "period",
        f64::from(period),
        1.0,
        f64::from(MAX_ORBIT_PERIOD),
    )
    .map(|_| ())
}

/// A start state must lie in the gap and, on a flank, not move into the tooth.
fn check_state(init: InitialState, backlash: f64) -> Result<(), ParamError> {
    in_range("initial.z", init.z, 0.0, backlash, "m")?;
    finite("initial.z_dot", init.z_dot)?;
    let into = if init.z == 0.0 && init.z_dot < 0.0 {
        Some(
            Allowed::words("at least 0 m/s when initial.z is 0 (on flank 0)")
                .with_lower(0.0, true, "m/s"),
        )
    } else if init.z == backlash && init.z_dot > 0.0 {
        Some(
            Allowed::words("at most 0 m/s when initial.z equals the backlash (on flank 1)")
                .with_upper(0.0, true, "m/s"),
        )
    } else {
        None
    };
    match into {
        Some(allowed) => Err(ParamError::OutOfRange {
            field: "initial.z_dot".into(),
            value: init.z_dot,
            allowed,
        }),
        None => Ok(()),
    }
}

/// The consumer of one map evaluation's events: the tangent, the impacts, sticks, the flank
/// clearance and the smallest approach speed.
struct Walk {
    period: f64,
    /// Periods n of the map.
    n: u64,
    /// `AT_BOUNDARY · T`, s.
    at: f64,
    backlash: f64,
    restitution: f64,
    /// The tangent, row-major.
    m: [f64; 4],
    /// Flight time since the last shear, s.
    flight: f64,
    impacts: Vec<OrbitImpact>,
    /// Impacts at the closing boundary (reported at t = 0).
    closing: Vec<OrbitImpact>,
    sticks: bool,
    grazed: bool,
    clearance: f64,
    min_speed: f64,
}

impl Walk {
    fn new(drive: &Drive, s: &Scenario, n: u64) -> Self {
        Self {
            period: drive.period,
            n,
            at: AT_BOUNDARY * drive.period,
            backlash: s.pair.backlash,
            restitution: s.pair.restitution,
            m: [1.0, 0.0, 0.0, 1.0],
            flight: 0.0,
            impacts: Vec::new(),
            closing: Vec::new(),
            sticks: false,
            grazed: false,
            clearance: f64::INFINITY,
            min_speed: f64::INFINITY,
        }
    }

    /// Whether `e` lies beyond the closing strobe: in period n later than `AT_BOUNDARY · T`,
    /// at a later boundary, or the end of the stream.
    fn past_end(&self, e: &Event) -> bool {
        let (k, phase) = match *e {
            Event::Segment(s) => (s.period_index, s.phase),
            Event::PeriodBoundary { period, .. } => return period > self.n,
            Event::Impact { period, phase, .. }
            | Event::Chatter { period, phase, .. }
            | Event::StickStart { period, phase, .. }
            | Event::Release { period, phase, .. }
            | Event::BudgetSpent { period, phase, .. } => (period, phase),
            Event::Repeat { .. } | Event::End { .. } => return true,
        };
        k > self.n || (k == self.n && phase > self.at)
    }

    fn observe(&mut self, e: &Event, drive: &Drive) {
        match *e {
            Event::Segment(seg) => {
                if let SegmentKind::Flight { z0, z_dot0 } = seg.kind {
                    if seg.period_index < self.n {
                        self.flight += seg.duration;
                        let c = extremum_clearance(drive, seg.phase, z0, z_dot0, seg.duration);
                        self.clearance = self.clearance.min(c);
                    } else if seg.phase + seg.duration <= self.at {
                        self.flight += seg.duration;
                    }
                }
            }
            Event::Impact {
                period,
                phase,
                flank,
                relative_speed,
                relative_acceleration,
                intensity,
            } => {
                self.impact(relative_speed, relative_acceleration);
                let zf = if flank == 0 { 0.0 } else { self.backlash };
                let closing = period == self.n
                    || (period + 1 == self.n && phase >= self.period * (1.0 - AT_BOUNDARY));
                let imp = OrbitImpact {
                    t: if closing {
                        0.0
                    } else {
                        period as f64 * self.period + phase
                    },
                    flank,
                    intensity,
                    x: drive.y(phase) + zf,
                    relative_speed,
                };
                self.min_speed = self.min_speed.min(relative_speed.abs());
                if closing {
                    self.closing.push(imp);
                } else {
                    self.impacts.push(imp);
                }
            }
            Event::Chatter { .. } | Event::StickStart { .. } => self.stick(),
            Event::PeriodBoundary {
                period, contact, ..
            } if period > 0 => {
                if contact {
                    self.stick();
                }
                self.shear();
            }
            _ => {}
        }
    }

    fn shear(&mut self) {
        crate::solver::shear(&mut self.m, self.flight);
        self.flight = 0.0;
    }

    fn impact(&mut self, u: f64, a: f64) {
        self.shear();
        self.m = crate::solver::saltation(self.m, self.restitution, u, a);
        if !self.m.iter().all(|v| v.is_finite()) {
            self.m = [0.0; 4];
            self.grazed = true;
        }
    }

    fn stick(&mut self) {
        self.m = [0.0; 4];
        self.flight = 0.0;
        self.grazed = false;
        self.sticks = true;
    }

    fn finish(mut self, z: f64, z_dot: f64, contact: bool) -> MapImage {
        self.shear();
        let mut impacts = std::mem::take(&mut self.closing);
        impacts.append(&mut self.impacts);
        let jacobian = if self.m.iter().all(|v| v.is_finite()) {
            self.m
        } else {
            self.grazed = true;
            [0.0; 4]
        };
        MapImage {
            z,
            z_dot,
            contact,
            jacobian,
            impacts,
            sticks: self.sticks,
            flank_clearance: self.clearance,
            min_approach_speed: self.min_speed,
            grazed: self.grazed,
        }
    }
}

/// For a flight segment from `(z0, ż0)` at phase `tau0` lasting `len` s (a convexity interval or
/// part of one, so ż is monotone on it): the distance of its interior extremum (ż = 0) from the
/// flank it turns towards (a maximum from flank 1, `j − z`; a minimum from flank 0, `z`), m;
/// infinite when ż does not change sign inside.
fn extremum_clearance(drive: &Drive, tau0: f64, z0: f64, zd0: f64, len: f64) -> f64 {
    if len <= 0.0 {
        return f64::INFINITY;
    }
    let f = drive.flight(tau0, z0, zd0);
    let zd1 = f.rate_accel(len).0;
    if zd0 == 0.0 || zd1 == 0.0 || (zd0 > 0.0) == (zd1 > 0.0) {
        return f64::INFINITY;
    }
    // Safeguarded Newton on the monotone ż: the bracket [lo, hi] always holds the root.
    let (mut lo, mut hi) = (0.0, len);
    let up = zd1 > 0.0;
    let mut x = 0.5 * len;
    for _ in 0..100 {
        let (v, a) = f.rate_accel(x);
        if v == 0.0 {
            break;
        }
        if (v > 0.0) == up {
            hi = x;
        } else {
            lo = x;
        }
        let newton = x - v / a;
        let next = if newton > lo && newton < hi && a != 0.0 {
            newton
        } else {
            0.5 * (lo + hi)
        };
        let done = (next - x).abs() <= 1e-15 * len || hi - lo <= 1e-15 * len;
        x = next;
        if done {
            break;
        }
    }
    // A maximum (ż from + to −) can only touch flank 1, a minimum only flank 0.
    let z = f.eval(x).0;
    if up { z } else { drive.backlash - z }.max(0.0)
}

/// Newton on P^n(s) − s = 0 from `guess` (None: simulate the scenario as its run settings say,
/// transient then the final strobe state, and start there). Converged when the scaled residual
/// ‖P^n(s) − s‖∞ ≤ `opts.tolerance`; `OrbitError::NotConverged` when the iterations run out or
/// no damped step lowers the residual, `OrbitError::NotDifferentiable` when the map grazes
/// exactly at an iterate (never a panic).
pub fn shoot(
    s: &Scenario,
    period: u32,
    guess: Option<InitialState>,
    opts: &ShootOptions,
) -> Result<Orbit, Error> {
    check_period(period)?;
    if !(opts.tolerance > 0.0 && opts.tolerance.is_finite()) {
        return Err(ParamError::OutOfRange {
            field: "tolerance".into(),
            value: opts.tolerance,
            allowed: Allowed::words("a finite number greater than 0").with_lower(0.0, false, ""),
        }
        .into());
    }
    let start = match guess {
        Some(g) => g,
        None => start_from_simulation(s)?,
    };
    let scale = Scale::of(s);
    let mut x = start;
    let mut img = differentiable(s, period, x)?;
    let mut res = scale.residual(x, &img);
    let mut iterations = 0;
    while res.inf > opts.tolerance {
        if iterations >= opts.max_iterations {
            return Err(not_converged(period, iterations, res.inf, opts));
        }
        iterations += 1;
        let Some(step) = scale.newton_step(x, &img) else {
            return Err(not_converged(period, iterations, res.inf, opts));
        };
        match line_search(s, period, x, step, res.two, scale)? {
            Some((nx, nimg, nres)) => (x, img, res) = (nx, nimg, nres),
            None => return Err(not_converged(period, iterations, res.inf, opts)),
        }
    }
    Ok(orbit(period, x, img, res.inf, iterations))
}

/// The final strobe state of the scenario's own run (transient, then the recorded window).
fn start_from_simulation(s: &Scenario) -> Result<InitialState, Error> {
    let sim = crate::solver::simulate(s)?;
    let p = sim.strobe.last().copied().ok_or(OrbitError::NotConverged {
        period: 1,
        iterations: 0,
        residual: f64::NAN,
        tolerance: f64::NAN,
    })?;
    Ok(InitialState {
        z: p.z,
        z_dot: p.z_dot,
    })
}

/// `map`, refusing an exact graze (no Jacobian).
fn differentiable(s: &Scenario, period: u32, x: InitialState) -> Result<MapImage, Error> {
    let img = map(s, period, x)?;
    if img.grazed {
        let t = img
            .impacts
            .iter()
            .find(|i| i.relative_speed == 0.0)
            .map_or(0.0, |i| i.t);
        return Err(OrbitError::NotDifferentiable { period, t }.into());
    }
    Ok(img)
}

fn not_converged(period: u32, iterations: u32, residual: f64, opts: &ShootOptions) -> Error {
    OrbitError::NotConverged {
        period,
        iterations,
        residual,
        tolerance: opts.tolerance,
    }
    .into()
}

/// The state's scales: the backlash j (m) and the driver's pitch-line speed v_s = R_d Σ H_k
/// (m/s).
#[derive(Debug, Clone, Copy)]
struct Scale {
    j: f64,
    v: f64,
}

/// A residual in the scaled state: its ∞-norm (reported) and 2-norm (the line search's).
#[derive(Debug, Clone, Copy)]
struct Residual {
    inf: f64,
    two: f64,
}

impl Scale {
    fn of(s: &Scenario) -> Self {
        let v: f64 = s
            .excitation
            .harmonics
            .iter()
            .map(|h| h.amplitude)
            .sum::<f64>()
            * s.pair.driver_radius;
        Self {
            j: s.pair.backlash,
            v: if v > 0.0 { v } else { 1.0 },
        }
    }

    /// Scaled `G = P^n(x) − x`.
    fn g(&self, x: InitialState, img: &MapImage) -> [f64; 2] {
        [(img.z - x.z) / self.j, (img.z_dot - x.z_dot) / self.v]
    }

    fn residual(&self, x: InitialState, img: &MapImage) -> Residual {
        let [a, b] = self.g(x, img);
        Residual {
            inf: a.abs().max(b.abs()),
            two: a.hypot(b),
        }
    }

    /// The Newton step `δ = −J⁻¹ G` in physical units (m, m/s), `J = D DP^n D⁻¹ − I` with
    /// `D = diag(1/j, 1/v_s)`; `None` when J is singular or the step not finite.
    fn newton_step(&self, x: InitialState, img: &MapImage) -> Option<[f64; 2]> {
        let [a, b, c, d] = img.jacobian;
        let (j, v) = (self.j, self.v);
        // D M D⁻¹ − I.
        let (a, b, c, d) = (a - 1.0, b * v / j, c * j / v, d - 1.0);
        let det = a * d - b * c;
        let [g0, g1] = self.g(x, img);
        let dz = -(d * g0 - b * g1) / det;
        let dv = -(-c * g0 + a * g1) / det;
        (det != 0.0 && dz.is_finite() && dv.is_finite()).then_some([dz * j, dv * v])
    }
}

/// Damped Newton step from `x` along `step` (m, m/s): the fraction λ = 1, ½, ¼, … of the step,
/// projected into `0 ≤ z ≤ j` (a state that lands on a flank does not move into it), until the
/// scaled ‖G‖₂ falls below `res2`. Projecting rather than shortening the step to the flank
/// lets an iterate on a flank move along it (an orbit whose impact is on the strobe has its
/// fixed point on the flank). `None` when no fraction lowers the residual.
fn line_search(
    s: &Scenario,
    period: u32,
    x: InitialState,
    step: [f64; 2],
    res2: f64,
    scale: Scale,
) -> Result<Option<(InitialState, MapImage, Residual)>, Error> {
    let j = scale.j;
    let mut lambda: f64 = 1.0;
    for _ in 0..30 {
        let cand = damped(x, step, lambda, j);
        match map(s, period, cand) {
            Ok(img) if !img.grazed => {
                let r = scale.residual(cand, &img);
                if r.two < res2 {
                    return Ok(Some((cand, img, r)));
                }
            }
            Ok(_) => {}
            Err(Error::Solver(e)) => return Err(e.into()),
            Err(e) => return Err(e),
        }
        lambda *= 0.5;
    }
    Ok(None)
}

/// `x + λ·step`, kept in the gap and, on a flank, not moving into it.
fn damped(x: InitialState, step: [f64; 2], lambda: f64, j: f64) -> InitialState {
    let z = (x.z + lambda * step[0]).clamp(0.0, j);
    let mut z_dot = x.z_dot + lambda * step[1];
    if z == 0.0 {
        z_dot = z_dot.max(0.0);
    } else if z == j {
        z_dot = z_dot.min(0.0);
    }
    InitialState { z, z_dot }
}

/// The converged orbit at `x` with its map image.
fn orbit(period: u32, x: InitialState, img: MapImage, residual: f64, iterations: u32) -> Orbit {
    let multipliers = if img.sticks {
        [[0.0; 2]; 2]
    } else {
        floquet::multipliers(img.jacobian)
    };
    Orbit {
        period,
        z: x.z,
        z_dot: x.z_dot,
        contact: img.contact,
        impacts_per_period: img.impacts.len() as f64 / f64::from(period),
        impacts: img.impacts,
        sticks: img.sticks,
        jacobian: img.jacobian,
        stable: floquet::stable(&multipliers),
        multipliers,
        residual,
        iterations,
        flank_clearance: img.flank_clearance,
        min_approach_speed: img.min_approach_speed,
    }
}
