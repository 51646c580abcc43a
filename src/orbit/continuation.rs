//! Pseudo-arclength continuation of periodic orbits through one scenario parameter, with
//! detection and location of bifurcations and branch switching at period doublings
//! (docs/model.md section 3, "Continuation" and "Bifurcations").
//!
//! The unknowns are `u = (s, μ)`: the orbit's strobe state in the scaled form
//! `s = (z / j₀, ż / v₀)` (j₀ the backlash and `v₀ = R_d Σ H_k` of the scenario at `from`, fixed
//! along the run) and the parameter as the fraction `μ = (λ − from) / (to − from)` of the range.
//! A branch is the curve `F(u) = P^n(s; λ) − s = 0`. Each step predicts along the tangent (the
//! null vector of `[DP^n − I | ∂P/∂μ]`, oriented by the previous one; `DP^n` exact from the
//! map, `∂P/∂μ` by central differences) and corrects by Newton's method on `F` together with
//! the arclength condition `t · (u − u_pred) = 0`. Steps, in the same scaled unknowns (so the
//! whole range has length 1 in μ), grow on quick convergence and halve on failure.
//!
//! The engine works on any [`Problem`]: the scenario's stroboscopic map
//! ([`crate::orbit::shoot::map`]) for `rattlelab continue`, analytic maps in the tests.

use super::detect::{self, Event};
use super::OrbitImpact;
use crate::doc::continuation::{Continuation, Steps};
use crate::error::{Error, OrbitError, SolverError};
use serde::Serialize;

pub use crate::doc::continuation::ContinuationFile;

/// Progress of a continuation, reported after every point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Progress {
    /// Points computed so far, all branches.
    pub points: u32,
    /// A rough fraction of the work done, in [0, 1]: the current branch's position in the range
    /// among the branches known so far (finished, current and queued).
    pub fraction: f64,
    /// Branches started so far.
    pub branches: u32,
}

/// One point of a branch: a periodic orbit at one parameter value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BranchPoint {
    /// The parameter's value, in its SI unit.
    pub value: f64,
    /// Gap at the strobe (phase 0), m.
    pub z: f64,
    /// Gap rate at the strobe, m/s.
    pub z_dot: f64,
    /// Impacts over the orbit's period nT, divided by n.
    pub impacts_per_period: f64,
    /// Floquet multipliers (eigenvalues of `DP^n`) as `[re, im]`, largest modulus first.
    pub multipliers: [[f64; 2]; 2],
    /// Whether both multipliers lie strictly inside the unit circle (a sticking orbit is
    /// superstable).
    pub stable: bool,
    /// Whether the orbit sticks on a flank.
    pub sticks: bool,
    /// Intensities of the orbit's impacts over nT, N·s (for the bifurcation overlay).
    pub intensities: Vec<f64>,
    /// Displacement x at the same impacts, m.
    pub x: Vec<f64>,
}

/// One continued branch.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Branch {
    /// Period n of its orbits, excitation periods.
    pub period: u32,
    /// How it started: `start at from = …` or `switched at period_doubling, value …`.
    pub origin: String,
    /// Its points, in continuation order.
    pub points: Vec<BranchPoint>,
    /// Why it ended (`reached to`, `left the range at from`, `max_points`, `the corrector
    /// failed at the smallest step near value …`).
    pub termination: String,
}

/// What kind of bifurcation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BifurcationKind {
    /// A multiplier through −1: `1 + tr + det = 0`.
    PeriodDoubling,
    /// A multiplier through +1 (saddle-node): `1 − tr + det = 0`, or the branch turns in λ.
    Fold,
    /// A complex pair through the unit circle: `det = 1` with `tr² < 4 det`.
    NeimarkSacker,
    /// The impact sequence changes: a flight's extremum touches a flank, or an approach speed
    /// reaches 0.
    Grazing,
    /// The orbit starts or stops sticking.
    Sticking,
}

/// A located bifurcation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Bifurcation {
    /// What kind.
    pub kind: BifurcationKind,
    /// The parameter's value there, SI (located to about 1e-10 relative).
    pub value: f64,
    /// Period n of the branch it lies on.
    pub period: u32,
    /// Index of that branch in `branches`.
    pub branch: usize,
    /// Gap at the strobe, m.
    pub z: f64,
    /// Gap rate at the strobe, m/s.
    pub z_dot: f64,
    /// The multipliers there, `[re, im]` (for grazing and sticking: on the side the branch
    /// came from).
    pub multipliers: [[f64; 2]; 2],
}

/// The result of a continuation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ContinuationResult {
    /// The parameter's document path, e.g. `excitation.harmonics[0].amplitude`.
    pub parameter: String,
    /// Its SI unit.
    pub unit: String,
    /// The branches: the first from `from`, then the switched ones in the order found.
    pub branches: Vec<Branch>,
    /// The bifurcations located, in the order found.
    pub bifurcations: Vec<Bifurcation>,
    /// Why the run ended: `completed` (every branch ended by itself), `max_points`.
    pub termination: String,
    /// Evaluations of the map `P^n` made.
    pub evaluations: u64,
    /// Branch switches that were tried and failed, with the reason.
    pub warnings: Vec<String>,
}

/// One evaluation of `P^n` at a parameter value, in the scaled state.
#[derive(Debug, Clone, PartialEq)]
pub struct Eval {
    /// `P^n(s)`, scaled.
    pub image: [f64; 2],
    /// `DP^n` in the scaled state, row-major.
    pub jacobian: [f64; 4],
    /// The impacts over nT.
    pub impacts: Vec<OrbitImpact>,
    /// Whether the orbit sticks on the way.
    pub sticks: bool,
    /// An exact graze on the way (the Jacobian is undefined).
    pub grazed: bool,
    /// Smallest distance of an interior flight extremum from the flank it turns towards,
    /// scaled like z (infinite without one).
    pub flank_clearance: f64,
    /// Smallest |approach speed| of the impacts, scaled like ż (infinite without impacts).
    pub min_approach_speed: f64,
}

/// A map whose fixed points are continued: `P^n(s; λ)` with its state Jacobian.
pub trait Problem {
    /// `P^n` at the parameter value `lambda` (SI) from the scaled state `s`.
    fn eval(&self, lambda: f64, s: [f64; 2], n: u32) -> Result<Eval, Error>;
    /// The SI state (z in m, ż in m/s) of a scaled one.
    fn unscale(&self, s: [f64; 2]) -> [f64; 2];
    /// For a strobe state `s` on a flank just after (or just before) an impact, the state just
    /// before (after) it: the same orbit seen on the other side of an impact that crosses the
    /// strobe (None when `s` is not such a state, or the map has no impacts).
    fn across_impact(&self, _lambda: f64, _s: [f64; 2]) -> Option<[f64; 2]> {
        None
    }
    /// The scaled gap `[0, j(λ)/j₀]` the first state component must stay in (None: unbounded).
    fn gap(&self, _lambda: f64) -> Option<f64> {
        None
    }
}

/// Settings of the engine (the validated document's, or a test's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Start value λ, SI.
    pub from: f64,
    /// End value λ, SI.
    pub to: f64,
    /// Period of the first branch.
    pub period: u32,
    /// Step controls, fractions of |to − from|.
    pub steps: Steps,
    /// Points of all branches together.
    pub max_points: u32,
    /// Whether to switch at period doublings.
    pub switch_branches: bool,
    /// Largest period a switch may reach.
    pub max_period: u32,
}

/// Scaled Newton tolerance of the corrector: ‖P^n(s) − s‖∞.
pub(crate) const TOLERANCE: f64 = 1e-12;
/// Newton iterations of one corrector.
const MAX_ITERATIONS: u32 = 16;
/// Relative step of the central difference in μ.
const DMU: f64 = 1e-6;

/// A branch whose last [`STALL_POINTS`] steps each moved less than `STALL · step.min` (scaled
/// arclength) has stalled (a very unstable orbit whose corrector keeps the steps tiny) and ends.
const STALL: f64 = 100.0;
/// See [`STALL`].
const STALL_POINTS: u32 = 25;

/// A converged point: the unknowns, the map there, and the tangent.
#[derive(Debug, Clone)]
pub(crate) struct Pt {
    pub(crate) u: [f64; 3],
    pub(crate) eval: Eval,
    pub(crate) tangent: [f64; 3],
    pub(crate) iterations: u32,
}

/// The engine's state over one run.
pub(crate) struct Engine<'a> {
    pub(crate) p: &'a dyn Problem,
    pub(crate) set: Settings,
    pub(crate) evaluations: u64,
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

fn inf_norm(a: &[f64]) -> f64 {
    a.iter().fold(0.0, |m: f64, x| m.max(x.abs()))
}

/// Solves the 3×3 system `a x = b` by Gaussian elimination with partial pivoting (None when
/// singular).
fn solve3(mut a: [[f64; 3]; 3], mut b: [f64; 3]) -> Option<[f64; 3]> {
    for c in 0..3 {
        let p = (c..3).max_by(|&i, &k| a[i][c].abs().total_cmp(&a[k][c].abs()))?;
        if a[p][c] == 0.0 || !a[p][c].is_finite() {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        let pivot = a[c];
        for r in c + 1..3 {
            let f = a[r][c] / pivot[c];
            for (x, p) in a[r].iter_mut().zip(pivot).skip(c) {
                *x -= f * p;
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = [0.0; 3];
    for r in (0..3).rev() {
        let s: f64 = (r + 1..3).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

impl<'a> Engine<'a> {
    /// λ of a μ.
    pub(crate) fn lambda(&self, mu: f64) -> f64 {
        self.set.from + mu * (self.set.to - self.set.from)
    }

    pub(crate) fn eval(&mut self, u: [f64; 3], n: u32) -> Result<Eval, Error> {
        self.evaluations += 1;
        self.p.eval(self.lambda(u[2]), [u[0], u[1]], n)
    }

    /// `∂P^n/∂μ` at `u` by central differences (one-sided where one side is not a valid
    /// parameter value).
    fn p_mu(&mut self, u: [f64; 3], n: u32, centre: &Eval) -> Result<[f64; 2], Error> {
        let h = DMU;
        let plus = self.eval([u[0], u[1], u[2] + h], n);
        let minus = self.eval([u[0], u[1], u[2] - h], n);
        let (a, b, w) = match (plus, minus) {
            (Ok(p), Ok(m)) => (p.image, m.image, 2.0 * h),
            (Ok(p), Err(_)) => (p.image, centre.image, h),
            (Err(_), Ok(m)) => (centre.image, m.image, h),
            (Err(e), Err(_)) => return Err(e),
        };
        Ok([(a[0] - b[0]) / w, (a[1] - b[1]) / w])
    }

    /// Newton's method on `P^n(s) − s = 0` with `d · (u − u_pred) = 0` (d a unit vector), from
    /// `u_pred`. The returned point's tangent is the null vector of `[DP^n − I | P_μ]`, not yet
    /// oriented.
    pub(crate) fn correct(&mut self, pred: [f64; 3], d: [f64; 3], n: u32) -> Result<Pt, Error> {
        let mut u = pred;
        let mut last_step = f64::INFINITY;
        for k in 0..=MAX_ITERATIONS {
            let e = self.eval(u, n)?;
            let r = [e.image[0] - u[0], e.image[1] - u[1]];
            let j = e.jacobian;
            let pm = self.p_mu(u, n, &e)?;
            let row0 = [j[0] - 1.0, j[1], pm[0]];
            let row1 = [j[2], j[3] - 1.0, pm[1]];
            let res = inf_norm(&r);
            if res <= TOLERANCE || (res <= 1e3 * TOLERANCE && last_step <= 1e-13) {
                let t = cross(row0, row1);
                let l = norm(t);
                if !(l > 0.0 && l.is_finite()) {
                    break;
                }
                return Ok(Pt {
                    u,
                    eval: e,
                    tangent: [t[0] / l, t[1] / l, t[2] / l],
                    iterations: k,
                });
            }
            if k == MAX_ITERATIONS || !res.is_finite() {
                break;
            }
            let g = dot(d, [u[0] - pred[0], u[1] - pred[1], u[2] - pred[2]]);
            let Some(mut du) = solve3([row0, row1, d], [-r[0], -r[1], -g]) else {
                break;
            };
            // Damped so that the gap stays inside the backlash (half way to a flank at most).
            if let Some(top) = self.p.gap(self.lambda(u[2] + du[2])) {
                let z = u[0] + du[0];
                let a = if z < 0.0 && u[0] > 0.0 {
                    0.5 * u[0] / -du[0]
                } else if z > top && u[0] < top {
                    0.5 * (top - u[0]) / du[0]
                } else {
                    1.0
                };
                du = du.map(|x| a * x);
            }
            for i in 0..3 {
                u[i] += du[i];
            }
            last_step = inf_norm(&du);
        }
        Err(OrbitError::NotConverged {
            period: n,
            iterations: MAX_ITERATIONS,
            residual: f64::NAN,
            tolerance: TOLERANCE,
        }
        .into())
    }
}

/// A point for the output.
pub(crate) fn branch_point(e: &Engine, pt: &Pt, n: u32) -> BranchPoint {
    let [z, z_dot] = e.p.unscale([pt.u[0], pt.u[1]]);
    let multipliers = detect::multipliers(pt.eval.jacobian);
    let modulus = multipliers
        .iter()
        .map(|m| m[0].hypot(m[1]))
        .fold(0.0, f64::max);
    BranchPoint {
        value: e.lambda(pt.u[2]),
        z,
        z_dot,
        impacts_per_period: pt.eval.impacts.len() as f64 / f64::from(n),
        multipliers,
        stable: pt.eval.sticks || modulus < 1.0,
        sticks: pt.eval.sticks,
        intensities: pt.eval.impacts.iter().map(|i| i.intensity).collect(),
        x: pt.eval.impacts.iter().map(|i| i.x).collect(),
    }
}

/// A branch to trace: its first point and how it came about.
struct Start {
    pt: Pt,
    period: u32,
    origin: String,
}

/// Continues fixed points of `p` from the scaled guess `guess` at `from` (see the module docs);
/// `progress` after every point (false cancels: [`SolverError::Interrupted`]).
pub fn run_problem(
    p: &dyn Problem,
    set: Settings,
    guess: [f64; 2],
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<ContinuationResult, Error> {
    let mut e = Engine {
        p,
        set,
        evaluations: 0,
    };
    let mut first = e.correct([guess[0], guess[1], 0.0], [0.0, 0.0, 1.0], set.period)?;
    if first.tangent[2] < 0.0 {
        first.tangent = first.tangent.map(|x| -x);
    }
    let mut queue = std::collections::VecDeque::from([Start {
        pt: first,
        period: set.period,
        origin: format!("start at from = {}", set.from),
    }]);
    let mut out = ContinuationResult {
        parameter: String::new(),
        unit: String::new(),
        branches: Vec::new(),
        bifurcations: Vec::new(),
        termination: "completed".into(),
        evaluations: 0,
        warnings: Vec::new(),
    };
    let mut points = 0u32;
    while let Some(start) = queue.pop_front() {
        if points >= set.max_points {
            out.termination = "max_points".into();
            break;
        }
        let index = out.branches.len();
        let known = (index + 1 + queue.len()) as f64;
        let budget = set.max_points - points;
        let mut tick = |k: u32, f: f64| {
            points += k;
            progress(Progress {
                points,
                fraction: ((index as f64 + f.clamp(0.0, 1.0)) / known).min(1.0),
                branches: index as u32 + 1,
            })
        };
        let traced = trace(&mut e, start.pt, start.period, budget, &mut tick)?;
        let mut branch = Branch {
            period: start.period,
            origin: start.origin,
            points: traced.points,
            termination: traced.termination,
        };
        if branch.termination == "max_points" {
            out.termination = "max_points".into();
        }
        for ev in traced.events {
            push_event(&mut e, &mut out, &mut queue, index, start.period, ev);
        }
        branch.points.shrink_to_fit();
        out.branches.push(branch);
    }
    out.evaluations = e.evaluations;
    Ok(out)
}

/// Records a located event, and queues the switch onto the period-2n branch at a period
/// doubling (within the period bound).
fn push_event(
    e: &mut Engine,
    out: &mut ContinuationResult,
    queue: &mut std::collections::VecDeque<Start>,
    branch: usize,
    period: u32,
    ev: Event,
) {
    let [z, z_dot] = e.p.unscale([ev.pt.u[0], ev.pt.u[1]]);
    let value = e.lambda(ev.pt.u[2]);
    out.bifurcations.push(Bifurcation {
        kind: ev.kind,
        value,
        period,
        branch,
        z,
        z_dot,
        multipliers: detect::multipliers(ev.pt.eval.jacobian),
    });
    let doubled = period.saturating_mul(2);
    if ev.kind != BifurcationKind::PeriodDoubling
        || !e.set.switch_branches
        || doubled > e.set.max_period
    {
        return;
    }
    match detect::switch(e, &ev.pt, period) {
        Ok(pt) => queue.push_back(Start {
            pt,
            period: doubled,
            origin: format!("switched at period_doubling, value {value}"),
        }),
        Err(why) => out.warnings.push(format!(
            "no period-{doubled} branch found at the period doubling at value {value}: {why}"
        )),
    }
}

/// A traced branch.
struct Traced {
    points: Vec<BranchPoint>,
    events: Vec<Event>,
    termination: String,
}

/// Traces one branch from `pt` (its tangent oriented) until it leaves the range, reaches `to`,
/// spends `budget` points or the corrector fails at the smallest step.
fn trace(
    e: &mut Engine,
    mut pt: Pt,
    n: u32,
    budget: u32,
    tick: &mut dyn FnMut(u32, f64) -> bool,
) -> Result<Traced, Error> {
    let steps = e.set.steps;
    let mut h = steps.initial;
    let mut points = vec![branch_point(e, &pt, n)];
    let mut events = Vec::new();
    let mut located = false;
    let mut crossed = false;
    let mut slow = 0;
    let mut last_mu = pt.u[2] - pt.tangent[2];
    if !tick(1, pt.u[2]) {
        return Err(interrupted());
    }
    let termination = loop {
        if points.len() as u32 >= budget {
            break "max_points".to_string();
        }
        let next = step(e, &pt, n, h);
        let Some(mut b) = next else {
            let dir = if pt.u[2] >= last_mu { 1.0 } else { -1.0 };
            match after_failure(e, &pt, n, h, (&mut located, &mut crossed), dir) {
                Failed::Halve => h = (h / 2.0).max(steps.min),
                Failed::End(why) => break why,
                Failed::Jump(jump) => {
                    let (p, ev) = *jump;
                    pt = p;
                    // After a located boundary the step stays small; across the strobe it
                    // starts afresh.
                    h = if ev.is_some() {
                        steps.initial.min(h)
                    } else {
                        steps.initial
                    };
                    if let Some(ev) = ev {
                        add_event(&mut events, ev);
                    }
                    points.push(branch_point(e, &pt, n));
                    if !tick(1, pt.u[2]) {
                        return Err(interrupted());
                    }
                }
            }
            continue;
        };
        let end = b.u[2] > 1.0 || b.u[2] < 0.0;
        if end {
            let mu = if b.u[2] > 1.0 { 1.0 } else { 0.0 };
            b = match end_point(e, &pt, &b, mu, n) {
                Ok(p) => p,
                Err(_) => {
                    h = (h / 2.0).max(steps.min);
                    if h > steps.min {
                        continue;
                    }
                    break "the corrector failed at the end of the range".into();
                }
            };
        }
        if n > e.set.period && detect::is_period(e, &b, n / 2) {
            // A switched branch that reaches the orbit it doubled from (through a non-smooth
            // point: a stick maps every state to one) is no longer a period-2n branch.
            break format!(
                "merged into the period-{} orbit near value {}",
                n / 2,
                e.lambda(b.u[2])
            );
        }
        for ev in detect::scan(e, &pt, &b, n) {
            add_event(&mut events, ev);
        }
        if b.iterations <= 3 {
            h = (h * 1.5).min(steps.max);
        }
        last_mu = pt.u[2];
        let moved = norm([b.u[0] - pt.u[0], b.u[1] - pt.u[1], b.u[2] - pt.u[2]]);
        slow = if moved < STALL * steps.min {
            slow + 1
        } else {
            0
        };
        pt = b;
        located = false;
        crossed = false;
        points.push(branch_point(e, &pt, n));
        if !tick(1, pt.u[2]) {
            return Err(interrupted());
        }
        if slow >= STALL_POINTS {
            break format!("stalled near value {}", e.lambda(pt.u[2]));
        }
        if end {
            break if pt.u[2] >= 1.0 {
                "reached to".into()
            } else {
                "left the range at from".into()
            };
        }
    };
    Ok(Traced {
        points,
        events,
        termination,
    })
}

/// What to do after a failed step.
enum Failed {
    /// Try again with half the step.
    Halve,
    /// Go on from this point (a located boundary, or the orbit across the strobe).
    Jump(Box<(Pt, Option<Event>)>),
    /// End the branch, for this reason.
    End(String),
}

/// After a failed step of length `h` from `pt`: locate a grazing or sticking boundary on the way
/// (once per accepted point), or, at the smallest step, cross an impact that reached the strobe
/// (once), or halve, or end. `flags` are (boundary located, strobe crossed) since the last
/// accepted step; `dir` the sign of the branch's last move in μ.
fn after_failure(
    e: &mut Engine,
    pt: &Pt,
    n: u32,
    h: f64,
    flags: (&mut bool, &mut bool),
    dir: f64,
) -> Failed {
    let (located, crossed) = flags;
    let min = e.set.steps.min;
    if !*located {
        let t = pt.tangent;
        let pred = [pt.u[0] + h * t[0], pt.u[1] + h * t[1], pt.u[2] + h * t[2]];
        if let Some(ev) = detect::at_failure(e, pt, pred, n) {
            // Continue from the boundary, once: the branch may go on beyond it.
            *located = true;
            return Failed::Jump(Box::new((ev.pt.clone(), Some(ev))));
        }
    }
    if h <= min && !*crossed {
        if let Some(b) = detect::across_strobe(e, pt, n, dir) {
            // The same orbit, its impact now on the other side of the strobe.
            *crossed = true;
            return Failed::Jump(Box::new((b, None)));
        }
    }
    if h <= min {
        return Failed::End(format!(
            "the corrector failed at the smallest step near value {}",
            e.lambda(pt.u[2])
        ));
    }
    Failed::Halve
}

/// Adds a located event unless the branch already has one of the same kind within 1e-12 of it in
/// μ (a boundary met again by a later step).
fn add_event(events: &mut Vec<Event>, ev: Event) {
    let twin = events
        .iter()
        .any(|o| o.kind == ev.kind && (o.pt.u[2] - ev.pt.u[2]).abs() <= 1e-12);
    if !twin {
        events.push(ev);
    }
}

fn interrupted() -> Error {
    SolverError::Interrupted {
        work: "continuation",
    }
    .into()
}

/// One predictor–corrector step of length `h` from `a`; None when the corrector fails, jumps
/// farther than the step, or turns the tangent by more than 60°.
fn step(e: &mut Engine, a: &Pt, n: u32, h: f64) -> Option<Pt> {
    let t = a.tangent;
    let pred = [a.u[0] + h * t[0], a.u[1] + h * t[1], a.u[2] + h * t[2]];
    let mut b = e.correct(pred, t, n).ok()?;
    if dot(b.tangent, t) < 0.0 {
        b.tangent = b.tangent.map(|x| -x);
    }
    let jump = norm([b.u[0] - pred[0], b.u[1] - pred[1], b.u[2] - pred[2]]);
    (jump <= h && dot(b.tangent, t) >= 0.5).then_some(b)
}

/// The point of the branch between `a` and `b` at `μ = mu` exactly (an end of the range).
fn end_point(e: &mut Engine, a: &Pt, b: &Pt, mu: f64, n: u32) -> Result<Pt, Error> {
    let w = (mu - a.u[2]) / (b.u[2] - a.u[2]);
    let guess = [
        a.u[0] + w * (b.u[0] - a.u[0]),
        a.u[1] + w * (b.u[1] - a.u[1]),
        mu,
    ];
    let mut p = e.correct(guess, [0.0, 0.0, 1.0], n)?;
    if dot(p.tangent, b.tangent) < 0.0 {
        p.tangent = p.tangent.map(|x| -x);
    }
    Ok(p)
}

/// The scenario's stroboscopic map at a parameter value, in the state scaled by the backlash
/// `j₀` and the pitch-line speed `v₀ = R_d Σ H_k` of the scenario at `from`.
struct ScenarioMap<'a> {
    c: &'a Continuation,
    scale: [f64; 2],
}

impl ScenarioMap<'_> {
    fn new(c: &Continuation) -> Result<ScenarioMap<'_>, Error> {
        let s = c.parameter().set(c.base(), c.from())?;
        let j = s.pair().backlash();
        let v = s.pair().driver_radius() * s.excitation().amplitude_sum();
        let v = if v > 0.0 && v.is_finite() {
            v
        } else {
            j / s.excitation().period()
        };
        Ok(ScenarioMap { c, scale: [j, v] })
    }
}

impl Problem for ScenarioMap<'_> {
    fn eval(&self, lambda: f64, s: [f64; 2], n: u32) -> Result<Eval, Error> {
        let sc = self.c.parameter().set(self.c.base(), lambda)?;
        let j = sc.pair().backlash();
        let [mut z, mut z_dot] = self.unscale(s);
        // Rounding of the corrector on a flank state (a sticking orbit's strobe) is not a step
        // into the flank.
        let (tz, tv) = (1e-9 * j, 1e-9 * self.scale[1]);
        if z < 0.0 && z >= -tz {
            z = 0.0;
        }
        if z > j && z <= j + tz {
            z = j;
        }
        if (z == 0.0 && z_dot < 0.0 && z_dot >= -tv) || (z == j && z_dot > 0.0 && z_dot <= tv) {
            z_dot = 0.0;
        }
        let m = super::map(&sc, n, crate::model::InitialState { z, z_dot })?;
        let [a, b] = self.scale;
        let jm = m.jacobian;
        Ok(Eval {
            image: [m.z / a, m.z_dot / b],
            jacobian: [jm[0], jm[1] * b / a, jm[2] * a / b, jm[3]],
            impacts: m.impacts,
            sticks: m.sticks,
            grazed: m.grazed,
            flank_clearance: m.flank_clearance / a,
            min_approach_speed: m.min_approach_speed / b,
        })
    }

    fn unscale(&self, s: [f64; 2]) -> [f64; 2] {
        [s[0] * self.scale[0], s[1] * self.scale[1]]
    }

    fn gap(&self, lambda: f64) -> Option<f64> {
        let sc = self.c.parameter().set(self.c.base(), lambda).ok()?;
        Some(sc.pair().backlash() / self.scale[0])
    }

    fn across_impact(&self, lambda: f64, s: [f64; 2]) -> Option<[f64; 2]> {
        let sc = self.c.parameter().set(self.c.base(), lambda).ok()?;
        let (j, r) = (sc.pair().backlash(), sc.pair().restitution());
        let [z, z_dot] = self.unscale(s);
        let near = 1e-4 * j;
        // Flank 0: after an impact ż > 0, before it ż < 0 (flank 1: the other way round).
        let (on_flank, away) = if z <= near {
            (true, z_dot > 0.0)
        } else if j - z <= near {
            (true, z_dot < 0.0)
        } else {
            (false, false)
        };
        if !on_flank || r == 0.0 || z_dot == 0.0 {
            return None;
        }
        let other = if away { -z_dot / r } else { -r * z_dot };
        Some([s[0], other / self.scale[1]])
    }
}

/// Runs a validated continuation (`rattlelab continue`): the first orbit by Newton shooting at
/// `from` (from the document's `initial`, or from the end of a simulation of the scenario
/// there), then the branches; `progress` after every point (false cancels:
/// [`SolverError::Interrupted`] with work `continuation`).
pub fn run(
    c: &Continuation,
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<ContinuationResult, Error> {
    let p = ScenarioMap::new(c)?;
    let at_from = c.parameter().set(c.base(), c.from())?;
    let orbit = super::shoot(
        &at_from,
        c.period(),
        c.initial(),
        &super::ShootOptions::default(),
    )?;
    let guess = [orbit.z / p.scale[0], orbit.z_dot / p.scale[1]];
    let mut r = run_problem(&p, settings(c), guess, progress)?;
    r.parameter = c.parameter().path();
    r.unit = c.parameter().unit().into();
    Ok(r)
}

/// The engine's settings of a validated document.
pub fn settings(c: &Continuation) -> Settings {
    Settings {
        from: c.from(),
        to: c.to(),
        period: c.period(),
        steps: c.steps(),
        max_points: c.max_points(),
        switch_branches: c.switch_branches(),
        max_period: c.max_branch_period(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A map of the plane at a parameter value: the image and the exact Jacobian.
    type PlaneMap = fn(f64, [f64; 2]) -> ([f64; 2], [f64; 4]);

    /// An analytic map with its exact Jacobian, iterated n times.
    struct Analytic(PlaneMap);

    impl Problem for Analytic {
        fn eval(&self, lambda: f64, s: [f64; 2], n: u32) -> Result<Eval, Error> {
            let (mut x, mut j) = (s, [1.0, 0.0, 0.0, 1.0]);
            for _ in 0..n {
                let (y, a) = (self.0)(lambda, x);
                j = [
                    a[0] * j[0] + a[1] * j[2],
                    a[0] * j[1] + a[1] * j[3],
                    a[2] * j[0] + a[3] * j[2],
                    a[2] * j[1] + a[3] * j[3],
                ];
                x = y;
            }
            Ok(Eval {
                image: x,
                jacobian: j,
                impacts: Vec::new(),
                sticks: false,
                grazed: false,
                flank_clearance: f64::INFINITY,
                min_approach_speed: f64::INFINITY,
            })
        }
        fn unscale(&self, s: [f64; 2]) -> [f64; 2] {
            s
        }
    }

    /// `x ↦ x + (λ − 1) − x²`, `y ↦ y / 2`: fixed points `x = ±√(λ − 1)`, a fold at λ = 1, a
    /// period doubling at x = 1 (λ = 2) onto the 2-cycle `x = 1 ± √(λ − 2)` (the sum of the
    /// cycle's points is 2, their product 3 − λ), whose own doubling is at λ = 2.25.
    fn normal_form(l: f64, s: [f64; 2]) -> ([f64; 2], [f64; 4]) {
        let x = s[0];
        (
            [x + (l - 1.0) - x * x, 0.5 * s[1]],
            [1.0 - 2.0 * x, 0.0, 0.0, 0.5],
        )
    }

    /// `s ↦ λ R(1 rad) s`: the fixed point 0 with multipliers `λ e^{±i}`, a Neimark–Sacker
    /// point at λ = 1 and neither a fold nor a period doubling (`1 ± tr + det > 0`).
    fn rotation(l: f64, s: [f64; 2]) -> ([f64; 2], [f64; 4]) {
        let (c, sn) = (1f64.cos(), 1f64.sin());
        let j = [l * c, -l * sn, l * sn, l * c];
        ([j[0] * s[0] + j[1] * s[1], j[2] * s[0] + j[3] * s[1]], j)
    }

    fn settings(from: f64, to: f64) -> Settings {
        Settings {
            from,
            to,
            period: 1,
            steps: Steps {
                initial: 0.01,
                min: 1e-7,
                max: 0.05,
            },
            max_points: 2000,
            switch_branches: true,
            max_period: 16,
        }
    }

    fn run(f: PlaneMap, set: Settings, g: [f64; 2]) -> ContinuationResult {
        run_problem(&Analytic(f), set, g, &mut |_| true).unwrap()
    }

    #[test]
    fn a_branch_goes_round_the_fold_and_comes_back_on_the_unstable_side() {
        // From λ = 1.25 (x = 0.5, multiplier 0) down towards 0.5: the branch turns at λ = 1.
        let r = run(normal_form, settings(1.25, 0.5), [0.5, 0.0]);
        assert_eq!(r.branches.len(), 1);
        let b = &r.branches[0];
        assert_eq!(b.termination, "left the range at from");
        let folds: Vec<_> = r
            .bifurcations
            .iter()
            .filter(|f| f.kind == BifurcationKind::Fold)
            .collect();
        assert_eq!(folds.len(), 1, "{:?}", r.bifurcations);
        assert!((folds[0].value - 1.0).abs() < 1e-10, "{}", folds[0].value);
        assert!(folds[0].z.abs() < 1e-5);
        for p in &b.points {
            assert!((p.z * p.z - (p.value - 1.0)).abs() < 1e-11, "{p:?}");
            // Stable (multiplier 1 − 2x inside the circle) exactly where x > 0.
            assert_eq!(p.stable, p.z > 0.0 && p.z < 1.0, "{p:?}");
        }
        let last = b.points.last().unwrap();
        assert_eq!(last.value, 1.25);
        assert!((last.z + 0.5).abs() < 1e-11);
    }

    #[test]
    fn a_period_doubling_is_located_and_switched_onto_the_two_cycle() {
        let r = run(normal_form, settings(1.25, 2.2), [0.5, 0.0]);
        let pd: Vec<_> = r
            .bifurcations
            .iter()
            .filter(|f| f.kind == BifurcationKind::PeriodDoubling)
            .collect();
        assert_eq!(pd.len(), 1, "{:?}", r.bifurcations);
        assert!((pd[0].value - 2.0).abs() < 2e-10, "{}", pd[0].value);
        assert!((pd[0].multipliers[0][0] + 1.0).abs() < 1e-9);
        assert_eq!(r.branches.len(), 2, "{:?}", r.warnings);
        let two = &r.branches[1];
        assert_eq!(two.period, 2);
        assert!(
            two.origin.starts_with("switched at period_doubling"),
            "{}",
            two.origin
        );
        assert_eq!(two.termination, "reached to");
        for p in &two.points {
            assert!(p.value > 2.0);
            assert!(
                ((p.z - 1.0).abs() - (p.value - 2.0).sqrt()).abs() < 1e-9,
                "{p:?}"
            );
        }
        assert_eq!(two.points.last().unwrap().value, 2.2);
    }

    #[test]
    fn a_complex_pair_through_the_unit_circle_is_a_neimark_sacker_point() {
        let r = run(rotation, settings(0.5, 1.5), [0.0, 0.0]);
        let kinds: Vec<_> = r.bifurcations.iter().map(|b| b.kind).collect();
        assert_eq!(kinds, [BifurcationKind::NeimarkSacker]);
        assert!((r.bifurcations[0].value - 1.0).abs() < 1e-10);
        let m = r.bifurcations[0].multipliers;
        assert!((m[0][0].hypot(m[0][1]) - 1.0).abs() < 1e-9 && m[0][1] != 0.0);
        assert_eq!(r.branches[0].termination, "reached to");
    }

    #[test]
    fn the_point_budget_and_cancellation_end_a_run() {
        let mut set = settings(1.25, 2.2);
        set.max_points = 5;
        let r = run(normal_form, set, [0.5, 0.0]);
        assert_eq!(r.termination, "max_points");
        assert_eq!(r.branches.iter().map(|b| b.points.len()).sum::<usize>(), 5);
        let mut calls = 0;
        let e = run_problem(
            &Analytic(normal_form),
            settings(1.25, 2.2),
            [0.5, 0.0],
            &mut |p| {
                calls += 1;
                assert_eq!(p.points, calls);
                calls < 3
            },
        )
        .unwrap_err();
        assert_eq!(
            e,
            Error::Solver(SolverError::Interrupted {
                work: "continuation"
            })
        );
    }
}
