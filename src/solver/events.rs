//! Rigorous event location.
//!
//! In free flight the relative acceleration `z̈ = −h(τ)` with `h = ÿ + F/m` depends on time only,
//! not on the state. So the period is split once, per scenario, at the sign changes of `h`
//! ([`ConvexityTable`]): between two of them the gap `z` is strictly convex or concave, its rate
//! `ż` is monotone, and each gap (`z` to flank 0, `j − z` to flank 1) has at most one
//! down-crossing that can be bracketed exactly ([`first_down_crossing`]): the decreasing part of a
//! convex or concave function is delimited by the unique root of its monotone derivative. No grid
//! is involved, so neither a grazing contact nor two roots close together can be stepped over:
//! a gap whose minimum is below zero, by however little, is bracketed and found.
//!
//! The sign changes of `h` themselves are found by adaptive subdivision with the rigorous bound
//! `|h''| ≤ M₂ = R_d Σ H_k ω_k³`: a cell of half-width w around c holds no root when
//! `|h(c)| > |h'(c)| w + M₂ w²/2`, and at most one when `|h'(c)| > M₂ w`. Cells narrower than
//! `1e-13 T` that stay inconclusive can only hide a pair of sign changes closer than that, i.e. a
//! stick or flight of under `1e-13 T`, which is ignored (documented tolerance).

use super::drive::Drive;

/// Relative width (of the period) at which root refinement and subdivision stop.
pub(crate) const TIME_TOL: f64 = 1e-15;

/// The sign pattern of the release function over one period.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ConvexityTable {
    /// Interval boundaries in `[0, T]`: 0, the sign changes of h in increasing order, T.
    pub bounds: Vec<f64>,
    /// Sign of z̈ = −h on each interval: +1 convex, −1 concave, 0 when h is identically 0.
    pub sign: Vec<i8>,
    /// Whether `bounds[i]` (for 0 < i < len) is a true sign change of h (always true inside;
    /// `bounds[0]` = 0 is a sign change when h changes sign exactly at the period boundary).
    pub change_at_start: bool,
}

impl ConvexityTable {
    /// Finds the sign changes of `h = ÿ + F/m` over one period.
    pub fn new(drive: &Drive) -> Self {
        let t = drive.period;
        let h = |tau: f64| drive.release_fn(tau);
        let mut bounds = vec![0.0];
        let mut change_at_start = false;
        for r in drop_touches(sign_changes(drive), t) {
            if r <= 1e-13 * t || r >= t * (1.0 - 1e-13) {
                change_at_start = !change_at_start;
            } else {
                bounds.push(r);
            }
        }
        bounds.push(t);
        let sign = bounds
            .windows(2)
            .map(|w| {
                let v = -h(0.5 * (w[0] + w[1]));
                if v > 0.0 {
                    1
                } else if v < 0.0 {
                    -1
                } else {
                    0
                }
            })
            .collect();
        Self {
            bounds,
            sign,
            change_at_start,
        }
    }

    /// Index of the interval containing phase `tau` (an interval is `[bounds[i], bounds[i+1])`).
    pub fn interval_of(&self, tau: f64) -> usize {
        let n = self.sign.len();
        match self.bounds[1..n].binary_search_by(|b| b.total_cmp(&tau)) {
            Ok(i) => i + 1,
            Err(i) => i,
        }
    }

    /// Number of intervals in one period.
    pub fn len(&self) -> usize {
        self.sign.len()
    }
}

/// The sign changes of `h = ÿ + F/m` in `[0, T]`, unsorted, by adaptive subdivision with the
/// rigorous bound `|h''| ≤ M₂` (see the module docs); none when `|ÿ|` cannot reach `F/m`.
fn sign_changes(drive: &Drive) -> Vec<f64> {
    let t = drive.period;
    let h = |tau: f64| drive.release_fn(tau);
    let mut roots = Vec::new();
    if !(drive.acc_bound > 0.0 && drive.acc_bound >= drive.drag_acc.abs()) {
        return roots;
    }
    let m2 = drive.snap_bound;
    let min_w = 1e-13 * t;
    let max_order = drive
        .harmonics
        .iter()
        .map(|h| h.omega * t / std::f64::consts::TAU)
        .fold(1.0, f64::max);
    let cells = ((16.0 * max_order) as usize).clamp(64, 4096);
    let mut stack: Vec<(f64, f64)> = (0..cells)
        .rev()
        .map(|i| {
            (
                t * i as f64 / cells as f64,
                t * (i + 1) as f64 / cells as f64,
            )
        })
        .collect();
    while let Some((lo, hi)) = stack.pop() {
        let c = 0.5 * (lo + hi);
        let w = 0.5 * (hi - lo);
        let hc = h(c);
        let dc = drive.y_dddot(c); // h' = y⃛
        if hc.abs() > dc.abs() * w + 0.5 * m2 * w * w {
            continue;
        }
        let (hl, hh) = (h(lo), h(hi));
        if dc.abs() > m2 * w || hi - lo < min_w {
            if (hl > 0.0) != (hh > 0.0) {
                roots.push(bisect(&h, lo, hi, hl > 0.0, t));
            }
            continue;
        }
        stack.push((c, hi));
        stack.push((lo, c));
    }
    roots
}

/// The roots sorted, without the pairs closer than `1e-13 T` (a touch from above at an exact
/// zero shows as two changes at one point).
fn drop_touches(mut roots: Vec<f64>, t: f64) -> Vec<f64> {
    roots.sort_by(f64::total_cmp);
    let mut cleaned: Vec<f64> = Vec::with_capacity(roots.len());
    for r in roots {
        if let Some(&last) = cleaned.last() {
            if r - last < 1e-13 * t {
                cleaned.pop();
                continue;
            }
        }
        cleaned.push(r);
    }
    cleaned
}

/// Bisection of a sign change of `f` in `[lo, hi]`; `lo_pos` says whether `f(lo) > 0`.
fn bisect(f: &impl Fn(f64) -> f64, mut lo: f64, mut hi: f64, lo_pos: bool, scale: f64) -> f64 {
    while hi - lo > TIME_TOL * scale {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if (f(mid) > 0.0) == lo_pos {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Root of a decreasing function bracketed by `f(lo) ≥ 0 > f(hi)`, by Newton steps safeguarded by
/// bisection, starting from `guess` when it lies inside the bracket (else from `hi`); `f` returns
/// the function and its derivative. Stops when the Newton step or the bracket is below
/// `TIME_TOL · scale`.
pub(crate) fn decreasing_root(
    f: &impl Fn(f64) -> (f64, f64),
    mut lo: f64,
    mut hi: f64,
    guess: f64,
    scale: f64,
) -> f64 {
    let tol = TIME_TOL * scale;
    let mut x = if guess > lo && guess < hi { guess } else { hi };
    for _ in 0..200 {
        let (fx, dx) = f(x);
        if fx == 0.0 {
            return x;
        }
        if fx > 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        let newton = if dx < 0.0 { x - fx / dx } else { f64::NAN };
        if (newton - x).abs() <= tol && newton >= lo && newton <= hi {
            return newton;
        }
        if hi - lo <= tol {
            return x;
        }
        let next = if newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if next == x {
            return x;
        }
        x = next;
    }
    x
}

/// First positive root of the local quadratic `g0 + d0 s + c s²/2`, a starting guess for Newton
/// (NaN when the quadratic has none).
fn quadratic_guess(g0: f64, d0: f64, c: f64) -> f64 {
    let disc = d0 * d0 - 2.0 * c * g0;
    if disc < 0.0 {
        return f64::NAN;
    }
    let den = -d0 + disc.sqrt();
    if den > 0.0 {
        2.0 * g0 / den
    } else {
        f64::NAN
    }
}

/// First down-crossing of a gap `g` on `[0, len]` where `g''` has the constant sign `curv`
/// (≥ 0 convex, < 0 concave), starting from `g(0) = g0 ≥ 0` with slope `g'(0) = d0` and
/// curvature `g''(0) = c0` (NaN when the caller does not know it: it is then evaluated).
/// `g` returns `(g, g')`; `dg` returns `(g', g'')`. Returns the local time of the crossing, or
/// `None` when the gap stays non-negative.
///
/// Why this cannot miss a root: a concave gap that is non-negative at 0 is non-negative on an
/// interval starting at 0 and negative after it, so a crossing exists iff `g(len) < 0`, and it is
/// the only sign change in `[0, len]`. A convex gap decreases only until the root of its
/// increasing slope: if `g(len) < 0` the crossing is the only sign change in `[0, len]`;
/// otherwise the gap dips below zero (however little) iff its minimum — at the unique root of
/// `g'`, bracketed when `g'(len) > 0` — is negative.
pub(crate) fn first_down_crossing(
    g: &impl Fn(f64) -> (f64, f64),
    dg: &impl Fn(f64) -> (f64, f64),
    (g0, d0, c0): (f64, f64, f64),
    curv: i8,
    len: f64,
    scale: f64,
) -> Option<f64> {
    if g0 <= 0.0 && d0 < 0.0 || g0 < 0.0 && d0 <= 0.0 && curv < 0 {
        return Some(0.0); // already moving into the flank (rounding at a segment start)
    }
    if curv >= 0 && d0 >= 0.0 {
        return None; // convex and not decreasing: it only moves away
    }
    let (g_end, d_end) = g(len);
    if g_end < 0.0 {
        let guess = quadratic_guess(g0, d0, if c0.is_nan() { dg(0.0).1 } else { c0 });
        return Some(decreasing_root(g, 0.0, len, guess, scale));
    }
    if curv < 0 || d_end <= 0.0 {
        return None;
    }
    // A convex function lies above its tangents at 0 and at `len`; where they meet bounds its
    // minimum from below. A positive bound excludes a crossing without locating the minimum.
    let meet = (g_end - d_end * len - g0) / (d0 - d_end);
    if (0.0..=len).contains(&meet) && g0 + d0 * meet > 0.0 {
        return None;
    }
    // Convex, positive at both ends, slope changing sign inside: test the minimum.
    let neg = |s: f64| {
        let (a, b) = dg(s);
        (-a, -b)
    };
    let apex = decreasing_root(&neg, 0.0, len, f64::NAN, scale);
    if g(apex).0 < 0.0 {
        let guess = quadratic_guess(g0, d0, if c0.is_nan() { dg(0.0).1 } else { c0 });
        Some(decreasing_root(g, 0.0, apex, guess, scale))
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;

    fn drive(harmonics: &str, drag: f64) -> Drive {
        let json = format!(
            r#"{{"pair":{{"driver_radius":0.01415,"mass":0.3508,"backlash":0.0003,
            "restitution":0.65,"drag_force":{drag}}},
            "excitation":{{"period":0.08,"harmonics":{harmonics}}}}}"#
        );
        Drive::new(&Scenario::from_json(&json).unwrap())
    }

    /// The table's sign must match the sign of −h at every sample away from its bounds, and
    /// sampled sign changes of h must each lie near a bound.
    fn check_table(d: &Drive) {
        let table = ConvexityTable::new(d);
        let n = 200_000;
        let t = d.period;
        for i in 0..n {
            let tau = t * (i as f64 + 0.5) / n as f64;
            let iv = table.interval_of(tau);
            let near = table.bounds.iter().any(|b| (b - tau).abs() < 1e-7 * t);
            let v = -d.release_fn(tau);
            if near || v.abs() < 1e-9 {
                continue;
            }
            let expected = if v > 0.0 { 1 } else { -1 };
            assert_eq!(
                table.sign[iv], expected,
                "tau {tau}, bounds {:?}",
                table.bounds
            );
        }
    }

    #[test]
    fn convexity_table_matches_a_fine_scan() {
        check_table(&drive(
            r#"[{"order":1,"amplitude":6.283185307179586}]"#,
            0.7,
        ));
        check_table(&drive(
            r#"[{"order":1,"amplitude":6.283185307179586}]"#,
            0.0,
        ));
        for drag in [0.05, 0.15, 0.3, 0.5] {
            check_table(&drive(
                r#"[{"order":1,"amplitude":4.0,"phase":0.3},{"order":2,"amplitude":2.5,"phase":1.1},
                   {"order":5,"amplitude":0.8,"phase":2.0}]"#,
                drag,
            ));
        }
    }

    /// `g(s) = c (s − p)² + q` with g' and g'' in closed form.
    #[allow(clippy::type_complexity)] // two closures, named by their use below
    fn parabola(
        c: f64,
        p: f64,
        q: f64,
    ) -> (impl Fn(f64) -> (f64, f64), impl Fn(f64) -> (f64, f64)) {
        (
            move |s: f64| (c * (s - p) * (s - p) + q, 2.0 * c * (s - p)),
            move |s: f64| (2.0 * c * (s - p), 2.0 * c),
        )
    }

    #[test]
    fn down_crossings_of_convex_and_concave_gaps_have_the_closed_form_roots() {
        // Convex, dipping 1e-12 below zero at s = 1: first root 1 − 1e-6.
        let (g, dg) = parabola(1.0, 1.0, -1e-12);
        let r = first_down_crossing(&g, &dg, (g(0.0).0, g(0.0).1, f64::NAN), 1, 3.0, 1.0).unwrap();
        assert!((r - (1.0 - 1e-6)).abs() < 1e-12, "{r}");
        // Convex, minimum 1e-12 above zero: no root, however close.
        let (g, dg) = parabola(1.0, 1.0, 1e-12);
        assert_eq!(
            first_down_crossing(&g, &dg, (g(0.0).0, g(0.0).1, f64::NAN), 1, 3.0, 1.0),
            None
        );
        // Convex but the minimum lies beyond the interval end and the gap is still positive.
        let (g, dg) = parabola(1.0, 5.0, -1.0);
        assert_eq!(
            first_down_crossing(&g, &dg, (g(0.0).0, g(0.0).1, f64::NAN), 1, 3.0, 1.0),
            None
        );
        // Concave, rising then falling through zero: root at p + √(q/|c|) = 1 + 2.
        let (g, dg) = parabola(-1.0, 1.0, 4.0);
        let r = first_down_crossing(&g, &dg, (g(0.0).0, g(0.0).1, f64::NAN), -1, 5.0, 1.0).unwrap();
        assert!((r - 3.0).abs() < 1e-12, "{r}");
        // Concave, still rising at the end: no root.
        let (g, dg) = parabola(-1.0, 10.0, 200.0);
        assert_eq!(
            first_down_crossing(&g, &dg, (g(0.0).0, g(0.0).1, f64::NAN), -1, 5.0, 1.0),
            None
        );
    }

    #[test]
    fn constant_drag_without_excitation_is_one_concave_interval() {
        let table = ConvexityTable::new(&drive("[]", 0.7));
        assert_eq!(table.bounds, vec![0.0, 0.08]);
        assert_eq!(table.sign, vec![-1]);
    }
}
