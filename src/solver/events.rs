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
            .map(|w| interval_sign(&h, w[0], w[1]))
            .collect();
        let (bounds, sign) = resolve_plateaus(bounds, sign);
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
///
/// The tests are evaluated in the scaled form of [`Drive::release_cell`] (`|h(c)|` against
/// `w|h'(c)| + M₂w²/2`, and `w|h'(c)|` against `M₂w²`), so the bounds stay finite and positive for
/// any period and order: a cell is split only where the bounds leave it inconclusive, and the
/// work is proportional to the number of sign changes, about `2 · max order` per period (see
/// [`search_segments_per_period`]). A drive whose amplitudes are not finite numbers has no
/// rigorous bound at all; it gets no sign change here (callers refuse such a drive first,
/// [`Drive::scales_finite`]).
fn sign_changes(drive: &Drive) -> Vec<f64> {
    let t = drive.period;
    let h = |tau: f64| drive.release_fn(tau);
    let mut roots = Vec::new();
    if !(drive.acc_bound > 0.0 && drive.acc_bound >= drive.drag_acc.abs() && drive.scales_finite())
    {
        return roots;
    }
    let min_w = 1e-13 * t;
    let mut stack = initial_cells(drive);
    while let Some((lo, hi)) = stack.pop() {
        let c = 0.5 * (lo + hi);
        let w = 0.5 * (hi - lo);
        let (hc, dw, m2w2) = drive.release_cell(c, w);
        if hc.abs() > dw.abs() + 0.5 * m2w2 {
            continue;
        }
        let (hl, hh) = (h(lo), h(hi));
        // A cell that can no longer be halved (c equals an end) is as narrow as the phase's
        // resolution: treat it like one at the width tolerance.
        if dw.abs() > m2w2 || hi - lo < min_w || c <= lo || c >= hi {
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

/// The cells a branch-and-bound search over one period starts from, last first (a stack):
/// `clamp(16 n_max, 64, 4096)` equal cells of the period, n_max the largest harmonic order.
fn initial_cells(drive: &Drive) -> Vec<(f64, f64)> {
    let t = drive.period;
    let max_order = drive
        .harmonics
        .iter()
        .map(|h| h.omega * t / std::f64::consts::TAU)
        .fold(1.0, f64::max);
    let cells = ((16.0 * max_order) as usize).clamp(64, 4096);
    (0..cells)
        .rev()
        .map(|i| {
            (
                t * i as f64 / cells as f64,
                t * (i + 1) as f64 / cells as f64,
            )
        })
        .collect()
}

/// Relative tolerance of [`max_deceleration`], of `R_d Σ H_k ω_k`.
pub(crate) const MAX_DECELERATION_TOL: f64 = 1e-14;

/// The largest deceleration of the driving tooth over a period, `max_τ(−ÿ(τ))` in m/s², by
/// branch and bound with the event search's rigorous bound `|y⁗| ≤ M₂ = R_d Σ H_k ω_k³`
/// ([`Drive::release_cell`]): a cell of half-width w around c cannot exceed
/// `−ÿ(c) + w|y⃛(c)| + M₂w²/2`, and cells whose bound is not above the best value found by more
/// than [`MAX_DECELERATION_TOL`]` · R_d Σ H_k ω_k` are dropped, the others halved. The result is
/// a value −ÿ takes (so it never exceeds the maximum) and lies within that tolerance of the
/// maximum whatever the orders, as long as the cells at the width limit `1e-13 T` meet it
/// (orders up to about 1e6); beyond, within `M₂ (1e-13 T)²/2`. 0 without excitation; NaN when
/// the drive's amplitudes are not finite ([`Drive::scales_finite`]).
pub(crate) fn max_deceleration(drive: &Drive) -> f64 {
    if !drive.scales_finite() {
        return f64::NAN;
    }
    if drive.harmonics.is_empty() {
        return 0.0;
    }
    let t = drive.period;
    let tol = MAX_DECELERATION_TOL * drive.acc_bound;
    // A first value from a uniform grid of 4096 points (a lower bound on the maximum).
    let mut best = (0..4096)
        .map(|i| -drive.y_ddot(t * f64::from(i) / 4096.0))
        .fold(f64::NEG_INFINITY, f64::max);
    let mut stack = initial_cells(drive);
    while let Some((lo, hi)) = stack.pop() {
        let c = 0.5 * (lo + hi);
        let w = 0.5 * (hi - lo);
        let (acc, dw, m2w2) = drive.acc_cell(c, w);
        best = best.max(-acc);
        if -acc + dw.abs() + 0.5 * m2w2 <= best + tol || hi - lo < 1e-13 * t || c <= lo || c >= hi {
            continue;
        }
        stack.push((c, hi));
        stack.push((lo, c));
    }
    best
}

/// The event search's cost per excitation period for an excitation, in flight segments: an upper
/// bound on the convexity intervals of one period, `2 · n_max + 1` with `n_max` the largest order
/// of a harmonic with a nonzero amplitude (`h = ÿ + F/m` is a trigonometric polynomial of degree
/// `n_max`, so it has at most `2 n_max` sign changes a period; 1 without excitation). Each
/// interval is one advance of the stepper (one closed-form flight search, whose cost is
/// proportional to the number of harmonics), besides the impacts, sticks and releases, which
/// `run.max_events` bounds. The convexity table is built once per run, at a cost of the same
/// order. A document-level work estimate multiplies this by the periods of the run (and by the
/// number of harmonics for the cost of one evaluation).
pub fn search_segments_per_period(excitation: &crate::model::excitation::Excitation) -> f64 {
    let n_max = excitation
        .harmonics()
        .iter()
        .filter(|h| h.amplitude > 0.0)
        .map(|h| f64::from(h.order))
        .fold(0.0, f64::max);
    2.0 * n_max + 1.0
}

/// The sign of `z̈ = −h` on an interval between sign changes of `h`: at its midpoint, or, where
/// `h` rounds to exactly 0 there (a tangential touch), at the first of 30 more points spread over
/// the interval where it does not; 0 when it is 0 at all of them (a rounding plateau, or h ≡ 0).
fn interval_sign(h: &impl Fn(f64) -> f64, lo: f64, hi: f64) -> i8 {
    let v = (0..31)
        .map(|i| {
            // 1/2, then 1/4, 3/4, then 1/8, 3/8, ...: the dyadic points of the interval.
            let level = (i + 1_u32).ilog2();
            let num = 2 * (i + 1 - (1 << level)) + 1;
            -h(lo + (hi - lo) * f64::from(num) / f64::from(2_u32 << level))
        })
        .find(|&v| v != 0.0)
        .unwrap_or(0.0);
    if v > 0.0 {
        1
    } else if v < 0.0 {
        -1
    } else {
        0
    }
}

/// The graze tolerance of the release function: a sign change of `h` is a change between
/// computed values that are strictly positive and strictly negative. Where `h` rounds to exactly
/// 0 over an interval (the plateau of width up to about `1e-8 T` around a tangential touch, at a
/// rattle threshold Γ = 1 exactly), the bisection of the `h > 0` predicate reports the plateau's
/// two edges as sign changes, and the interval between them has the sign 0. Such an interval
/// takes the sign of its neighbour before it (cyclically): when both neighbours have that sign it
/// was a touch without a sign change, and the three intervals merge; otherwise it was a crossing
/// through the plateau, placed at the plateau's end. Tables without a 0 interval or equal neighbours are unchanged,
/// and one that is 0 throughout (`h ≡ 0`) stays so. Neighbours of equal sign are merged.
fn resolve_plateaus(bounds: Vec<f64>, sign: Vec<i8>) -> (Vec<f64>, Vec<i8>) {
    let n = sign.len();
    let resolved: Vec<i8> = (0..n)
        .map(|i| {
            (0..n)
                .map(|d| sign[(i + n - d) % n])
                .find(|&v| v != 0)
                .unwrap_or(0)
        })
        .collect();
    let mut out_bounds = vec![bounds[0]];
    let mut out_sign = vec![resolved[0]];
    for i in 1..n {
        if resolved[i] != resolved[i - 1] {
            out_bounds.push(bounds[i]);
            out_sign.push(resolved[i]);
        }
    }
    out_bounds.push(bounds[n]);
    (out_bounds, out_sign)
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

    /// A one-harmonic drive `h = A cos(ωτ + φ) + a`: sign changes at `cos θ = −a/A`.
    /// The Table 1 pair (R_d = 14.15 mm, m = 0.3508 kg, j = 0.3 mm) driven by one harmonic, drag
    /// in N; built directly, so beyond the document's limits too.
    fn one_harmonic(period: f64, order: u32, amplitude: f64, drag: f64, phase: f64) -> Drive {
        let omega = f64::from(order) * std::f64::consts::TAU / period;
        Drive::from_parts(
            0.01415,
            period,
            &[(omega, amplitude, phase)],
            drag / 0.3508,
            0.0003,
        )
    }

    /// The table of a one-harmonic drive has the closed-form sign changes
    /// `θ = ±arccos(−a/A) (mod 2π)`, `2n` of them, whatever the scale of the period.
    fn check_closed_form_changes(d: &Drive, order: u32) {
        let table = ConvexityTable::new(d);
        let h = &d.harmonics[0];
        let alpha = (-d.drag_acc / h.acc).acos();
        let t = d.period;
        let mut expected: Vec<f64> = (0..order)
            .flat_map(|k| {
                let base = std::f64::consts::TAU * f64::from(k);
                [
                    base + alpha - h.phase,
                    base + std::f64::consts::TAU - alpha - h.phase,
                ]
            })
            .map(|theta| (theta / h.omega).rem_euclid(t) / t)
            .collect();
        expected.sort_by(f64::total_cmp);
        let found: Vec<f64> = table.bounds[1..table.len()].iter().map(|b| b / t).collect();
        assert_eq!(found.len(), expected.len(), "T = {t}: {found:?}");
        for (f, e) in found.iter().zip(&expected) {
            assert!((f - e).abs() < 1e-9, "T = {t}: {f} against {e}");
        }
    }

    #[test]
    fn sign_changes_are_found_for_any_scale_of_the_period() {
        // ω³ overflows for T = 1e-300 s (the old bound was infinite and every cell was split to
        // the width tolerance) and underflows for T = 1e300 s (the old bound was 0: no rigour).
        // Periods outside 1e-6 … 1e6 s are refused by the document (docs/formats.md "Limits"),
        // so the drive is built directly there: the search must stay rigorous for any drive.
        for period in [1e-300, 1e-100, 1e-6, 0.08, 1e6, 1e100, 1e300] {
            let omega = std::f64::consts::TAU / period;
            // Drag at 0.3 of the drive's acceleration amplitude, so that h changes sign.
            let amp = 6.0;
            let drag = 0.3 * 0.01415 * amp * omega * 0.3508;
            if !(drag > 0.0 && drag.is_finite()) {
                continue;
            }
            let d = one_harmonic(period, 1, amp, drag, 0.4);
            assert!(d.scales_finite(), "{period}");
            check_closed_form_changes(&d, 1);
        }
    }

    #[test]
    fn a_high_order_has_its_two_sign_changes_per_cycle() {
        // 20 000 cycles a period: 40 000 sign changes, found without splitting every cell to
        // the width tolerance; the count is the bound `search_segments_per_period` states.
        let d = one_harmonic(0.08, 20_000, 0.01, 0.7 * 0.3, 1.0);
        check_closed_form_changes(&d, 20_000);
        let ex = crate::model::excitation::Excitation::new(
            0.08,
            vec![crate::model::excitation::Harmonic {
                order: 20_000,
                amplitude: 0.01,
                phase: 1.0,
            }],
        )
        .unwrap();
        assert_eq!(search_segments_per_period(&ex), 40_001.0);
        assert!(ConvexityTable::new(&d).len() as f64 <= search_segments_per_period(&ex));
    }

    #[test]
    fn a_rounding_plateau_at_a_tangential_touch_is_no_sign_change() {
        // h = A cos θ + A touches 0 at θ = π, where A cos θ rounds to −A over a width of about
        // 1e-8 rad: no sign change, one concave interval (pressed onto flank 0 throughout).
        let mut d = one_harmonic(0.08, 1, std::f64::consts::TAU, 0.7, 0.0);
        d.drag_acc = d.harmonics[0].acc;
        let table = ConvexityTable::new(&d);
        assert_eq!(table.sign, vec![-1], "{:?}", table.bounds);
        // The same touch from below on flank 1 (negative drag): one convex interval.
        d.drag_acc = -d.harmonics[0].acc;
        d.harmonics[0].phase = std::f64::consts::PI;
        let table = ConvexityTable::new(&d);
        assert_eq!(table.sign, vec![1], "{:?}", table.bounds);
        // Merging keeps a crossing through a plateau as one change.
        let (b, s) = resolve_plateaus(vec![0.0, 1.0, 1.5, 3.0], vec![-1, 0, 1]);
        assert_eq!((b, s), (vec![0.0, 1.5, 3.0], vec![-1, 1]));
    }

    #[test]
    fn the_largest_deceleration_has_the_closed_form_maxima() {
        // One harmonic: max(−ÿ) = R_d H ω, whatever the order and the phase. Order 4096 with
        // phase π/2 puts every point of a 4096-point grid on a zero of ÿ.
        for (order, phase) in [
            (1, 0.0),
            (1, 0.7),
            (4096, std::f64::consts::FRAC_PI_2),
            (37, 2.0),
        ] {
            let d = one_harmonic(0.08, order, 6.0, 0.7, phase);
            let exact = d.harmonics[0].acc;
            let max = max_deceleration(&d);
            assert!(
                max <= exact && max >= exact * (1.0 - 2e-14),
                "{order}: {max} vs {exact}"
            );
        }
        // Two harmonics, ÿ = A cos θ + B cos 2θ: with c = cos θ, −ÿ = −2Bc² − Ac + B, largest at
        // c = −A/(4B) when A ≤ 4B: B + A²/(8B).
        for (h1, h2) in [(6.0, 3.0), (2.0, 3.0), (6.0, 1.0)] {
            let json = format!(
                r#"{{"pair":{{"driver_radius":0.01415,"mass":0.3508,"backlash":0.0003,
                "restitution":0.65,"drag_force":0.7}},
                "excitation":{{"period":0.08,"harmonics":[{{"order":1,"amplitude":{h1:e}}},
                {{"order":2,"amplitude":{h2:e}}}]}}}}"#
            );
            let sc = Scenario::from_json(&json).unwrap();
            let d = Drive::new(&sc);
            let (a, b) = (d.harmonics[0].acc, d.harmonics[1].acc);
            assert!(a <= 4.0 * b);
            let exact = b + a * a / (8.0 * b);
            let max = max_deceleration(&d);
            assert!((max / exact - 1.0).abs() < 1e-13, "{max} vs {exact}");
        }
    }

    #[test]
    fn constant_drag_without_excitation_is_one_concave_interval() {
        let table = ConvexityTable::new(&drive("[]", 0.7));
        assert_eq!(table.bounds, vec![0.0, 0.08]);
        assert_eq!(table.sign, vec![-1]);
    }
}
