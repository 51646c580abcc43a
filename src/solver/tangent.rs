//! Observer: the Lyapunov exponents of the stroboscopic map, from the tangent dynamics carried
//! along the event stream.
//!
//! The tangent is a 2×2 matrix `M = ∂(z, ż)/∂(z₀, ż₀)`, row-major. Free flight for `s` seconds is
//! the shear `[[1, s], [0, 1]]` (z̈ depends on time only); an impact with approach speed `u` and
//! relative acceleration `a` is the saltation matrix `[[−r, 0], [(1 + r)a/u, −r]]` (determinant
//! r²); sticking annihilates every perturbation (M = 0, superstable). At every period boundary
//! the columns are re-orthonormalised (Gram–Schmidt) and, inside the recorded window, the
//! logarithms of their stretches summed: the two Lyapunov exponents of the stroboscopic map.

use super::stepper::Event;
use super::trajectory::{Segment, SegmentKind};
use super::Lyapunov;

/// The tangent observer.
pub(crate) struct Tangent {
    m: [f64; 4],
    /// Flight time since the last shear, s.
    flight: f64,
    log_sum: [f64; 2],
    periods: u64,
    superstable: bool,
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
        let s = self.flight;
        self.m[0] += s * self.m[2];
        self.m[1] += s * self.m[3];
        self.flight = 0.0;
    }

    fn impact(&mut self, u: f64, a: f64) {
        let r = self.restitution;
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

    /// The exponents over the recorded window, largest first.
    pub fn finish(&self) -> Lyapunov {
        Lyapunov {
            superstable: self.superstable,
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
