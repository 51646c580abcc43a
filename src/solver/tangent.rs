//! Observer: the Lyapunov exponents of the stroboscopic map, from the tangent dynamics carried
//! along the event stream.
//!
//! The tangent is a 2×2 matrix `M = ∂(z, ż)/∂(z₀, ż₀)`, row-major. Free flight for `s` seconds is
//! the shear `[[1, s], [0, 1]]` (z̈ depends on time only); an impact with approach speed `u` and
//! relative acceleration `a` is the saltation matrix `[[−r, 0], [(1 + r)a/u, −r]]` (determinant
//! r²); sticking annihilates every perturbation (M = 0, superstable). At every period boundary
//! the columns are re-orthonormalised (Gram–Schmidt) and, inside the recorded window, the
//! logarithms of their stretches summed: the two Lyapunov exponents of the stroboscopic map.
//!
//! An exact graze (an impact with approach speed 0) has no saltation matrix: the map is not
//! differentiable there. Such a period (or one whose tangent overflows) is left out of the
//! average, counted in [`Lyapunov::graze_periods`], and the tangent starts afresh at the next
//! boundary.

use super::stepper::Event;
use super::trajectory::{Segment, SegmentKind};
use super::Lyapunov;

/// Free flight for `s` seconds applied to the row-major tangent `m`: `m ← [[1, s], [0, 1]] · m`.
pub fn shear(m: &mut [f64; 4], s: f64) {
    m[0] += s * m[2];
    m[1] += s * m[3];
}

/// An impact with approach speed `u` (m/s) and relative acceleration `a` (m/s²) under
/// restitution `r` applied to the row-major tangent `m`: `[[−r, 0], [(1 + r) a / u, −r]] · m`
/// (non-finite at an exact graze, u = 0).
pub fn saltation(m: [f64; 4], r: f64, u: f64, a: f64) -> [f64; 4] {
    let c = (1.0 + r) * a / u;
    let [m00, m01, m10, m11] = m;
    [-r * m00, -r * m01, c * m00 - r * m10, c * m01 - r * m11]
}

/// The tangent observer.
pub(crate) struct Tangent {
    m: [f64; 4],
    /// Flight time since the last shear, s.
    flight: f64,
    log_sum: [f64; 2],
    periods: u64,
    superstable: bool,
    /// Whether the tangent of the current period is undefined (an exact graze, or overflow).
    grazed: bool,
    /// Recorded periods left out because of that.
    graze_periods: u64,
    restitution: f64,
    /// First recorded period.
    k_rec: u64,
}

impl Tangent {
    /// For restitution `r` and a recorded window starting at period `k_rec`.
    pub fn new(restitution: f64, k_rec: u64) -> Self {
        Self {
            m: [1.0, 0.0, 0.0, 1.0],
            flight: 0.0,
            log_sum: [0.0; 2],
            periods: 0,
            superstable: false,
            grazed: false,
            graze_periods: 0,
            restitution,
            k_rec,
        }
    }

    pub fn observe(&mut self, e: &Event) {
        match *e {
            Event::Segment(Segment {
                kind: SegmentKind::Flight { .. },
                duration,
                ..
            }) => self.flight += duration,
            Event::Impact {
                relative_speed,
                relative_acceleration,
                ..
            } => self.impact(relative_speed, relative_acceleration),
            Event::StickStart { period, .. } => self.stick(period >= self.k_rec),
            Event::PeriodBoundary {
                period, contact, ..
            } if period > 0 => {
                if contact {
                    // Resting through the period k − 1 just completed (recorded when k > k_rec).
                    self.stick(period > self.k_rec);
                }
                self.boundary(period > self.k_rec);
            }
            _ => {}
        }
    }

    /// Period `k` repeats the replay template (see [`Event::Repeat`]). A template always
    /// sticks, which annihilates the tangent whatever else it does; so does this, without
    /// going through the template's events (the result is the same, bit for bit).
    pub fn repeat(&mut self, k: u64) {
        self.stick(k >= self.k_rec);
    }

    fn shear(&mut self) {
        shear(&mut self.m, self.flight);
        self.flight = 0.0;
    }

    fn impact(&mut self, u: f64, a: f64) {
        self.shear();
        self.m = saltation(self.m, self.restitution, u, a);
        if !self.m.iter().all(|v| v.is_finite()) {
            // An exact graze (u = 0) has no linearisation; the period is reported, not averaged.
            self.m = [0.0; 4];
            self.grazed = true;
        }
    }

    fn stick(&mut self, recording: bool) {
        self.m = [0.0; 4];
        self.flight = 0.0;
        // Sticking annihilates every perturbation, a graze before it included.
        self.grazed = false;
        if recording {
            self.superstable = true;
        }
    }

    /// At a period boundary; `recorded` says whether the period just completed was recorded.
    fn boundary(&mut self, recorded: bool) {
        self.shear();
        let [a, b, c, d] = self.m;
        let n1 = a.hypot(c);
        if self.grazed || !self.m.iter().all(|v| v.is_finite()) {
            // No linearisation in this period: counted, left out, and start afresh.
            if recorded {
                self.graze_periods += 1;
            }
            self.grazed = false;
            self.m = [1.0, 0.0, 0.0, 1.0];
            return;
        }
        if n1 == 0.0 {
            // Collapsed by a stick: start afresh; a stick inside the record window has already
            // marked the orbit superstable.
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

    /// The exponents over the recorded window, largest first.
    pub fn finish(&self) -> Lyapunov {
        Lyapunov {
            superstable: self.superstable,
            graze_periods: self.graze_periods,
            per_period: (!self.superstable && self.periods > 0).then(|| {
                let n = self.periods as f64;
                let (a, b) = (self.log_sum[0] / n, self.log_sum[1] / n);
                if a >= b {
                    [a, b]
                } else {
                    [b, a]
                }
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flight(period: u64, duration: f64) -> Event {
        Event::Segment(Segment {
            period_index: period,
            phase: 0.0,
            duration,
            kind: SegmentKind::Flight {
                z0: 1e-4,
                z_dot0: 0.0,
            },
        })
    }

    fn impact(period: u64, u: f64, a: f64) -> Event {
        Event::Impact {
            period,
            phase: 0.05,
            flank: 0,
            relative_speed: u,
            relative_acceleration: a,
            intensity: 0.0,
        }
    }

    fn boundary(period: u64) -> Event {
        Event::PeriodBoundary {
            period,
            z: 1e-4,
            z_dot: 0.0,
            contact: false,
        }
    }

    /// Periods of flight `s`, one impact `(u, a)`, flight `s`: with a = 0 the saltation matrix
    /// is −r·I and the period's map is `−r [[1, 2s], [0, 1]]`.
    fn feed(t: &mut Tangent, periods: &[(f64, f64)], s: f64) {
        t.observe(&boundary(0));
        for (k, &(u, a)) in periods.iter().enumerate() {
            let k = k as u64;
            t.observe(&flight(k, s));
            t.observe(&impact(k, u, a));
            t.observe(&flight(k, s));
            t.observe(&boundary(k + 1));
        }
    }

    #[test]
    fn an_exact_graze_is_reported_and_left_out_of_the_average() {
        let r = 0.5;
        // Every period: −r times a shear; its exponents sum to 2 ln r per period.
        let mut plain = Tangent::new(r, 0);
        feed(&mut plain, &[(-0.1, 0.0); 6], 0.01);
        let l = plain.finish();
        assert_eq!(l.graze_periods, 0);
        let [l1, l2] = l.per_period.unwrap();
        assert!((l1 + l2 - 2.0 * r.ln()).abs() < 1e-12, "{l1} {l2}");
        // The same with an exact graze (u = 0, a ≠ 0) in the third period: that period is
        // counted and excluded; the other five still sum to 2 ln r each.
        let mut grazed = Tangent::new(r, 0);
        let mut periods = [(-0.1, 0.0); 6];
        periods[2] = (0.0, 3.0);
        feed(&mut grazed, &periods, 0.01);
        let g = grazed.finish();
        assert_eq!(g.graze_periods, 1);
        assert!(!g.superstable);
        let [g1, g2] = g.per_period.unwrap();
        assert!((g1 + g2 - 2.0 * r.ln()).abs() < 1e-12, "{g1} {g2}");
        // A graze before the recorded window is not counted.
        let mut early = Tangent::new(r, 3);
        feed(&mut early, &periods, 0.01);
        assert_eq!(early.finish().graze_periods, 0);
        // Only grazes: no exponent, and every period reported.
        let mut only = Tangent::new(r, 0);
        feed(&mut only, &[(0.0, 3.0); 4], 0.01);
        let o = only.finish();
        assert_eq!((o.graze_periods, o.per_period), (4, None));
    }
}
