//! Bifurcations along a continued branch: the test functions, their location between two
//! points of a branch, and the switch onto the period-2n branch at a period doubling
//! (docs/model.md section 3, "Bifurcations").
//!
//! Smooth test functions of the multipliers (`tr`, `det` of `DP^n`):
//! period doubling `1 + tr + det` (a multiplier at −1), fold `1 − tr + det` (at +1; also the
//! λ-component of the tangent, which changes sign where the branch turns), Neimark–Sacker
//! `det − 1` while the pair is complex (`tr² < 4 det`). A sign change between two points is
//! located on the chord between them: points of the branch on hyperplanes orthogonal to the
//! chord, the chord's fraction found by regula falsi (Illinois). Non-smooth events, grazing (the
//! orbit's flank sequence changes, or the map grazes) and the onset of sticking, are located by
//! bisection on the same chord, keeping the last point on the side the branch came from.

use super::continuation::{dot, norm, BifurcationKind, Engine, Eval, Pt, TOLERANCE};

/// A located bifurcation: its kind and the branch point there.
#[derive(Debug, Clone)]
pub(crate) struct Event {
    pub(crate) kind: BifurcationKind,
    pub(crate) pt: Pt,
}

/// Eigenvalues of a real 2×2 matrix (row-major) as `[re, im]`, largest modulus first.
pub(crate) fn multipliers(j: [f64; 4]) -> [[f64; 2]; 2] {
    super::floquet::multipliers(j)
}

fn trace_det(p: &Pt) -> (f64, f64) {
    let j = p.eval.jacobian;
    (j[0] + j[3], j[0] * j[3] - j[1] * j[2])
}

fn period_doubling(p: &Pt) -> f64 {
    let (t, d) = trace_det(p);
    1.0 + t + d
}

fn fold(p: &Pt) -> f64 {
    let (t, d) = trace_det(p);
    1.0 - t + d
}

fn neimark_sacker(p: &Pt) -> f64 {
    trace_det(p).1 - 1.0
}

fn complex(p: &Pt) -> bool {
    let (t, d) = trace_det(p);
    t * t < 4.0 * d
}

fn turn(p: &Pt) -> f64 {
    p.tangent[2]
}

fn changes(f: fn(&Pt) -> f64, a: &Pt, b: &Pt) -> bool {
    let (fa, fb) = (f(a), f(b));
    fa.is_finite() && fb.is_finite() && ((fa < 0.0 && fb >= 0.0) || (fa > 0.0 && fb <= 0.0))
}

/// Scaled flank clearance or approach speed below which a located change of the impact
/// signature is a grazing: at the located boundary a grazing leaves a clearance of the order of
/// the location's resolution, or an impact whose approach speed is of its square root.
const GRAZE: f64 = 1e-6;

/// Whether the orbit at the boundary of a signature change grazes (a flight extremum on a flank,
/// or an impact at approach speed 0). A change without either is the count of a chatter
/// sequence changing, its last impact crossing the chatter speed: not a bifurcation.
fn grazes(p: &Pt) -> bool {
    p.eval.grazed || p.eval.flank_clearance <= GRAZE || p.eval.min_approach_speed <= GRAZE
}

/// The impact signature of an evaluation: the flank sequence and whether the map grazed.
pub(crate) fn signature(e: &Eval) -> (Vec<u8>, bool) {
    (e.impacts.iter().map(|i| i.flank).collect(), e.grazed)
}

/// The bifurcations between the consecutive branch points `a` and `b`, located.
pub(crate) fn scan(e: &mut Engine, a: &Pt, b: &Pt, n: u32) -> Vec<Event> {
    let mut out = Vec::new();
    let mut push = |kind, pt: Option<Pt>| {
        if let Some(pt) = pt {
            out.push(Event { kind, pt });
        }
    };
    if a.eval.sticks != b.eval.sticks {
        let sticks = a.eval.sticks;
        let pt = bisect(e, a, b, n, &|p: &Pt| p.eval.sticks == sticks);
        push(BifurcationKind::Sticking, pt);
        return out;
    }
    let sig = signature(&a.eval);
    if sig != signature(&b.eval) {
        // The Jacobian jumps here: the smooth tests are not read across a grazing.
        let pt = bisect(e, a, b, n, &|p: &Pt| signature(&p.eval) == sig);
        push(BifurcationKind::Grazing, pt.filter(grazes));
        return out;
    }
    if changes(period_doubling, a, b) {
        push(
            BifurcationKind::PeriodDoubling,
            locate(e, a, b, n, period_doubling),
        );
    }
    if changes(fold, a, b) {
        push(BifurcationKind::Fold, locate(e, a, b, n, fold));
    } else if changes(turn, a, b) {
        // A smooth branch turns where a multiplier is +1; a turn elsewhere is a jump of the map
        // (an impact crossing the strobe), not a fold.
        let pt = locate(e, a, b, n, turn).filter(|p| fold(p).abs() <= 1e-6);
        push(BifurcationKind::Fold, pt);
    }
    if changes(neimark_sacker, a, b) && complex(a) && complex(b) {
        push(
            BifurcationKind::NeimarkSacker,
            locate(e, a, b, n, neimark_sacker),
        );
    }
    out
}

/// After a failed step from `a` to the predicted `pred`: when the map at `pred` already has
/// another impact signature or sticks otherwise than at `a`, the corrector probably failed
/// because the orbit ends there (a grazing beyond which no orbit of the kind continues, or a
/// sticking onset); the boundary is then located by bisection on the chord `a → pred` and
/// returned (None when the map at `pred` looks like `a`, or the boundary is not on the chord).
pub(crate) fn at_failure(e: &mut Engine, a: &Pt, pred: [f64; 3], n: u32) -> Option<Event> {
    let ev = e.eval(pred, n).ok()?;
    let (kind, sig, sticks) = (signature(&a.eval), signature(&ev), a.eval.sticks);
    let kind_of = if ev.sticks != sticks {
        BifurcationKind::Sticking
    } else if sig != kind {
        BifurcationKind::Grazing
    } else {
        return None;
    };
    let b = Pt {
        u: pred,
        eval: ev,
        tangent: a.tangent,
        iterations: 0,
    };
    let same = |p: &Pt| p.eval.sticks == sticks && signature(&p.eval) == kind;
    let (pt, hi) = bisect_to(e, a, &b, n, &same);
    let real = kind_of == BifurcationKind::Sticking || grazes(&pt);
    (hi < 1.0 && real).then_some(Event { kind: kind_of, pt })
}

/// Where the corrector fails because one of the orbit's impacts reaches the strobe (`a`'s state
/// lies on a flank, just after or just before an impact), the strobe state jumps between the
/// states after and before that impact while the orbit itself goes on. The orbit a little
/// beyond, in the branch's direction of travel (μ by 1e-5 to 1e-2), is found by the corrector at
/// fixed μ from the state on the other side of the impact; its tangent keeps the direction
/// `dir` (the sign of the branch's last move in μ: the tangent at `a` is not trusted, its
/// difference in μ straddling the jump).
pub(crate) fn across_strobe(e: &mut Engine, a: &Pt, n: u32, dir: f64) -> Option<Pt> {
    let guess = e.p.across_impact(e.lambda(a.u[2]), [a.u[0], a.u[1]])?;
    // Far enough (10 δμ) that the tangent's difference in μ does not straddle the jump.
    for k in 0..4 {
        let mu = a.u[2] + dir * 10f64.powi(k - 5);
        if !(0.0..=1.0).contains(&mu) {
            return None;
        }
        if let Ok(mut p) = e.correct([guess[0], guess[1], mu], [0.0, 0.0, 1.0], n) {
            if p.tangent[2] * dir < 0.0 {
                p.tangent = p.tangent.map(|x| -x);
            }
            return Some(p);
        }
    }
    None
}

/// The point of the branch on the hyperplane orthogonal to the chord `a → b` at fraction `s`.
fn on_chord(e: &mut Engine, a: &Pt, b: &Pt, s: f64, n: u32) -> Option<Pt> {
    let c = [b.u[0] - a.u[0], b.u[1] - a.u[1], b.u[2] - a.u[2]];
    let l = norm(c);
    let d = c.map(|x| x / l);
    let pred = [a.u[0] + s * c[0], a.u[1] + s * c[1], a.u[2] + s * c[2]];
    let mut p = e.correct(pred, d, n).ok()?;
    if dot(p.tangent, a.tangent) < 0.0 {
        p.tangent = p.tangent.map(|x| -x);
    }
    Some(p)
}

/// Smallest chord length (scaled unknowns) the location resolves.
const RESOLUTION: f64 = 1e-14;

/// The root of the test function `f` between `a` and `b` (opposite signs) by the Illinois
/// variant of regula falsi on the chord's fraction.
fn locate(e: &mut Engine, a: &Pt, b: &Pt, n: u32, f: fn(&Pt) -> f64) -> Option<Pt> {
    let l = norm([b.u[0] - a.u[0], b.u[1] - a.u[1], b.u[2] - a.u[2]]);
    let (mut s0, mut f0, mut s1, mut f1) = (0.0, f(a), 1.0, f(b));
    let mut best = if f0.abs() < f1.abs() { a } else { b }.clone();
    let mut side = 0;
    let mut last = f64::NAN;
    for _ in 0..100 {
        let mut s = (s0 * f1 - s1 * f0) / (f1 - f0);
        if !(s > s0 && s < s1) {
            s = 0.5 * (s0 + s1);
        }
        let p = on_chord(e, a, b, s, n)?;
        let fp = f(&p);
        best = p;
        if fp == 0.0 || (s - last).abs() * l < RESOLUTION || (s1 - s0) * l < RESOLUTION {
            break;
        }
        last = s;
        if (fp < 0.0) == (f0 < 0.0) {
            (s0, f0) = (s, fp);
            if side == -1 {
                f1 /= 2.0;
            }
            side = -1;
        } else {
            (s1, f1) = (s, fp);
            if side == 1 {
                f0 /= 2.0;
            }
            side = 1;
        }
    }
    Some(best)
}

/// Bisection on the chord `a → b` for where `same` stops holding (it holds at `a`, not at `b`;
/// a corrector that fails counts as not holding); the last point where it holds.
fn bisect(e: &mut Engine, a: &Pt, b: &Pt, n: u32, same: &dyn Fn(&Pt) -> bool) -> Option<Pt> {
    Some(bisect_to(e, a, b, n, same).0)
}

/// [`bisect`], with the upper end of the final bracket (1 when every point tried held).
fn bisect_to(e: &mut Engine, a: &Pt, b: &Pt, n: u32, same: &dyn Fn(&Pt) -> bool) -> (Pt, f64) {
    let l = norm([b.u[0] - a.u[0], b.u[1] - a.u[1], b.u[2] - a.u[2]]);
    let (mut lo, mut hi) = (0.0, 1.0);
    let mut good = a.clone();
    for _ in 0..64 {
        if (hi - lo) * l < RESOLUTION {
            break;
        }
        let s = 0.5 * (lo + hi);
        match on_chord(e, a, b, s, n) {
            Some(p) if same(&p) => {
                lo = s;
                good = p;
            }
            _ => hi = s,
        }
    }
    (good, hi)
}

/// Whether the point is a fixed point of `P^m` (scaled residual at most 1e-9).
pub(crate) fn is_period(e: &mut Engine, p: &Pt, m: u32) -> bool {
    e.eval(p.u, m).is_ok_and(|im| {
        (im.image[0] - p.u[0])
            .abs()
            .max((im.image[1] - p.u[1]).abs())
            <= 1e3 * TOLERANCE
    })
}

/// The first point of the period-2n branch from a located period doubling `pd` of the period-n
/// branch: displaced from `pd` along the eigenvector of the multiplier −1 (scaled state) and
/// corrected on `P^{2n}` with that displacement held; it must not be a period-n point. Its
/// tangent points away from `pd`.
pub(crate) fn switch(e: &mut Engine, pd: &Pt, n: u32) -> Result<Pt, String> {
    let j = pd.eval.jacobian;
    let (v1, v2) = ([-j[1], j[0] + 1.0], [j[3] + 1.0, -j[2]]);
    let v = if v1[0].hypot(v1[1]) >= v2[0].hypot(v2[1]) {
        v1
    } else {
        v2
    };
    let l = v[0].hypot(v[1]);
    if !(l > 0.0 && l.is_finite()) {
        return Err("no eigenvector of the multiplier −1".into());
    }
    let v = [v[0] / l, v[1] / l];
    let mut eps = e.set.steps.initial;
    let mut why = String::from("the corrector did not converge");
    for _ in 0..8 {
        for sign in [1.0, -1.0] {
            let d = [sign * v[0], sign * v[1], 0.0];
            let pred = [pd.u[0] + eps * d[0], pd.u[1] + eps * d[1], pd.u[2]];
            let Ok(mut p) = e.correct(pred, d, 2 * n) else {
                continue;
            };
            if is_period(e, &p, n) {
                why = "the corrector fell back onto the period-n orbit".into();
                continue;
            }
            let w = [p.u[0] - pd.u[0], p.u[1] - pd.u[1], p.u[2] - pd.u[2]];
            if dot(p.tangent, w) < 0.0 {
                p.tangent = p.tangent.map(|x| -x);
            }
            return Ok(p);
        }
        eps /= 2.0;
    }
    Err(why)
}
