//! Harmonics of a measured speed trace (docs/model.md section 3, "Harmonics of a measured trace"):
//! the excitation `Ω(t) = Σ H_k sin(ω_k t + φ_k)`, `ω_k = 2πk / T`, that a measured input-shaft
//! speed (or angle) trace [`Trace`] holds.
//!
//! Method, in order:
//! 1. A not-a-knot cubic spline `S` interpolates the samples (uneven spacing allowed). An angle
//!    trace is differentiated as the spline's derivative, `Ω = S_θ'` (error O(h³), h the largest
//!    spacing); a speed trace is `Ω = S_Ω` (error O(h⁴)).
//! 2. The window is the largest whole number of periods P from the first sample inside the
//!    trace; `Ω` is evaluated on the uniform grid `t_j = t_0 + j P T / N`, `j = 0 … N − 1`, with
//!    `N = P m`, `m = ⌈2 n_w / P⌉` (twice the samples' mean density in the window, n_w samples).
//! 3. The FFT (rustfft, forward, unnormalised) gives `X_i`; the mean is `X_0 / N`, and harmonic k
//!    is the bin `i = kP`: with `c = X_{kP} / N`, `H_k = 2|c|` and
//!    `φ_k = arg(2i c e^{−iω_k t_0})` in (−π, π], so that phases refer to `t = 0` of the trace's
//!    clock, as the scenario's `Ω(t)`.
//! 4. Orders `1 … K`, `K = min(max_order, ⌊(s − 1)/2⌋)` with `s = n_w / P` (orders the samples
//!    cannot resolve are not listed); kept when `H_k ≥ threshold · max H` and
//!    `H_k ≥ min_amplitude`.
//! 5. The residual is the RMS over every original sample of `Ω_i − (mean + Σ_kept …)`, and its
//!    fraction of the samples' RMS about that mean.

use crate::doc::trace::{
    Trace, TraceColumn, TraceOptions, MIN_SAMPLES_PER_PERIOD, MIN_TRACE_SAMPLES,
};
use crate::error::{Allowed, ParamError};
use rustfft::{num_complex::Complex, FftPlanner};
use serde::Serialize;
use std::f64::consts::{PI, TAU};

/// One harmonic, in the scenario's `excitation.harmonics` form.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TraceHarmonic {
    /// Order k: ω_k = 2πk / T.
    pub order: u32,
    /// Amplitude H_k, rad/s.
    pub amplitude: f64,
    /// Phase φ_k, rad, in (−π, π], relative to t = 0 of the trace.
    pub phase: f64,
}

/// The harmonics of a trace and how well they reproduce it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TraceHarmonics {
    /// Base period T, s.
    pub period: f64,
    /// Mean angular velocity over the window, rad/s (not part of the excitation).
    pub mean_rad_per_s: f64,
    /// The kept harmonics, by order.
    pub harmonics: Vec<TraceHarmonic>,
    /// RMS of the trace minus the reconstruction over the original samples, rad/s.
    pub residual_rms: f64,
    /// `residual_rms` over the samples' RMS about the mean (0 for a constant trace).
    pub residual_fraction: f64,
    /// Whole periods P in the window analysed.
    pub periods_used: u32,
    /// Samples of the trace.
    pub samples: usize,
    /// Largest order analysed, K.
    pub max_order: u32,
    /// The column read: `omega` or `angle`.
    pub input: TraceColumn,
}

/// A not-a-knot cubic spline through `(x_i, y_i)`, x strictly increasing, at least 4 points
/// ([`Spline::new`] returns `None` otherwise).
pub struct Spline<'a> {
    x: &'a [f64],
    y: Vec<f64>,
    /// Second derivatives at the knots.
    m: Vec<f64>,
}

/// Solves the tridiagonal system `a_i u_{i−1} + b_i u_i + c_i u_{i+1} = d_i` (Thomas algorithm;
/// the spline's system is diagonally dominant, so no pivoting is needed).
fn tridiagonal(a: &[f64], b: &[f64], c: &[f64], d: &mut [f64]) {
    let n = d.len();
    let mut cp = vec![0.0; n];
    let mut beta = b[0];
    cp[0] = c[0] / beta;
    d[0] /= beta;
    for i in 1..n {
        beta = b[i] - a[i] * cp[i - 1];
        cp[i] = c[i] / beta;
        d[i] = (d[i] - a[i] * d[i - 1]) / beta;
    }
    for i in (0..n - 1).rev() {
        d[i] -= cp[i] * d[i + 1];
    }
}

impl<'a> Spline<'a> {
    /// The spline through the points. The not-a-knot ends (the third derivative continuous at
    /// the second and the last-but-one knot) reproduce cubics exactly: the error is O(h⁴) in
    /// value and O(h³) in slope everywhere, ends included. `None` unless `x` and `y` have equal
    /// lengths of at least 4, `x` strictly increasing and both finite.
    pub fn new(x: &'a [f64], y: Vec<f64>) -> Option<Self> {
        let ok = x.len() >= 4
            && y.len() == x.len()
            && x.iter().chain(&y).all(|v| v.is_finite())
            && x.windows(2).all(|w| w[1] > w[0]);
        if !ok {
            return None;
        }
        let n = x.len() - 1; // intervals, ≥ 3
        let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let s: Vec<f64> = (0..n).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
        // Unknowns M_1 … M_{n−1}; M_0 and M_n eliminated by the not-a-knot conditions.
        let k = n - 1;
        let (mut a, mut b, mut c) = (vec![0.0; k], vec![0.0; k], vec![0.0; k]);
        let mut d: Vec<f64> = (1..n).map(|i| 6.0 * (s[i] - s[i - 1])).collect();
        for r in 0..k {
            let i = r + 1;
            a[r] = h[i - 1];
            b[r] = 2.0 * (h[i - 1] + h[i]);
            c[r] = h[i];
        }
        // M_0 = M_1 (1 + h0/h1) − M_2 h0/h1.
        b[0] += h[0] * (1.0 + h[0] / h[1]);
        c[0] -= h[0] * h[0] / h[1];
        // M_n = M_{n−1} (1 + h_{n−1}/h_{n−2}) − M_{n−2} h_{n−1}/h_{n−2}.
        let (hl, hp) = (h[n - 1], h[n - 2]);
        b[k - 1] += hl * (1.0 + hl / hp);
        a[k - 1] -= hl * hl / hp;
        a[0] = 0.0;
        c[k - 1] = 0.0;
        tridiagonal(&a, &b, &c, &mut d);
        let mut m = vec![0.0; n + 1];
        m[1..n].copy_from_slice(&d);
        m[0] = m[1] * (1.0 + h[0] / h[1]) - m[2] * h[0] / h[1];
        m[n] = m[n - 1] * (1.0 + hl / hp) - m[n - 2] * hl / hp;
        Some(Self { x, y, m })
    }

    /// The interval holding `t` (clamped to the ends), found from `hint` forward.
    fn interval(&self, t: f64, hint: &mut usize) -> usize {
        let n = self.x.len() - 1;
        let mut i = (*hint).min(n - 1);
        if t < self.x[i] {
            i = self.x.partition_point(|&v| v <= t).saturating_sub(1);
        }
        while i + 1 < n && t >= self.x[i + 1] {
            i += 1;
        }
        *hint = i;
        i
    }

    /// Value and slope at `t`; `hint` speeds up increasing `t` (start it at 0).
    pub fn eval(&self, t: f64, hint: &mut usize) -> (f64, f64) {
        let i = self.interval(t, hint);
        let h = self.x[i + 1] - self.x[i];
        let (a, b) = (self.x[i + 1] - t, t - self.x[i]);
        let (m0, m1) = (self.m[i], self.m[i + 1]);
        let (y0, y1) = (self.y[i], self.y[i + 1]);
        let v = (m0 * a * a * a + m1 * b * b * b) / (6.0 * h)
            + (y0 / h - m0 * h / 6.0) * a
            + (y1 / h - m1 * h / 6.0) * b;
        let d = (-m0 * a * a + m1 * b * b) / (2.0 * h) + (y1 - y0) / h - (m1 - m0) * h / 6.0;
        (v, d)
    }
}

/// The angular velocity, rad/s, as a function of time: the spline of Ω, or the slope of the
/// spline of θ (a straight line from the first to the last sample taken out first, so that the
/// spline works on the fluctuation, not on the growing angle).
struct Velocity<'a> {
    spline: Spline<'a>,
    slope: f64,
    angle: bool,
}

impl<'a> Velocity<'a> {
    /// `None` only for a trace [`check_trace`] refuses.
    fn new(trace: &'a Trace) -> Option<Self> {
        let (t, v) = (&trace.t, &trace.values);
        let n = t.len() - 1;
        match trace.column {
            TraceColumn::Omega => Some(Self {
                spline: Spline::new(t, v.clone())?,
                slope: 0.0,
                angle: false,
            }),
            TraceColumn::Angle => {
                let slope = (v[n] - v[0]) / (t[n] - t[0]);
                let y = (0..=n)
                    .map(|i| v[i] - v[0] - slope * (t[i] - t[0]))
                    .collect();
                Some(Self {
                    spline: Spline::new(t, y)?,
                    slope,
                    angle: true,
                })
            }
        }
    }

    fn at(&self, t: f64, hint: &mut usize) -> f64 {
        let (v, d) = self.spline.eval(t, hint);
        if self.angle {
            self.slope + d
        } else {
            v
        }
    }
}

/// Checks a trace built by hand as [`crate::doc::trace::parse_trace`] would have: one line per
/// sample, equal lengths, at least [`MIN_TRACE_SAMPLES`], finite values, strictly increasing
/// times (the error's field is `trace`).
fn check_trace(trace: &Trace) -> Result<(), ParamError> {
    let n = trace.t.len();
    let bad = |message: &str| ParamError::Parse {
        path: "trace".into(),
        message: message.into(),
    };
    if trace.values.len() != n || trace.lines.len() != n {
        return Err(bad("t, values and lines must have equal lengths"));
    }
    if n < MIN_TRACE_SAMPLES {
        return Err(bad("a trace needs at least 4 samples"));
    }
    if trace.t.iter().chain(&trace.values).any(|v| !v.is_finite()) {
        return Err(bad("times and values must be finite"));
    }
    if trace.t.windows(2).any(|w| w[1] <= w[0]) {
        return Err(bad("times must increase"));
    }
    Ok(())
}

/// The harmonics of `trace` with `opts` (see the module docs); the trace's angular velocity at
/// its samples, rad/s, comes along (for an angle trace, the spline's slope there).
pub fn trace_harmonics(
    trace: &Trace,
    opts: &TraceOptions,
) -> Result<(TraceHarmonics, Vec<f64>), ParamError> {
    check_trace(trace)?;
    let n = trace.t.len();
    let t = &trace.t;
    let period = opts.period;
    let (t0, span) = (t[0], t[n - 1] - t[0]);
    // A span a rounding error short of a whole number of periods counts as that number.
    let periods = ((span / period) * (1.0 + 1e-12)).floor();
    if periods < 1.0 {
        return Err(ParamError::OutOfRange {
            field: trace.field(n - 1, "t_s"),
            value: t[n - 1],
            allowed: Allowed::words(format!(
                "at least {} s: the trace must span one period ({period} s) from its first \
                 sample ({t0} s)",
                t0 + period
            ))
            .with_lower(t0 + period, true, "s"),
        });
    }
    let periods = periods.min(f64::from(u32::MAX));
    let end = t0 + periods * period;
    let in_window = t.partition_point(|&x| x < end);
    let per_period = in_window as f64 / periods;
    if per_period < MIN_SAMPLES_PER_PERIOD {
        return Err(ParamError::OutOfRange {
            field: trace.field(n - 1, "t_s"),
            value: per_period,
            allowed: Allowed::words(format!(
                "at least {MIN_SAMPLES_PER_PERIOD} samples per period on average over the {periods} \
                 periods analysed, too few to resample"
            ))
            .with_lower(MIN_SAMPLES_PER_PERIOD, true, ""),
        });
    }
    let p = periods as usize;
    let m = (2.0 * per_period).ceil() as usize;
    let big_n = p * m;
    let omega = Velocity::new(trace).ok_or_else(|| ParamError::Parse {
        path: "trace".into(),
        message: "the samples cannot be interpolated".into(),
    })?;
    let mut hint = 0;
    let step = periods * period / big_n as f64;
    let mut buf: Vec<Complex<f64>> = (0..big_n)
        .map(|j| Complex::new(omega.at(t0 + j as f64 * step, &mut hint), 0.0))
        .collect();
    FftPlanner::new().plan_fft_forward(big_n).process(&mut buf);
    let scale = 1.0 / big_n as f64;
    let mean = buf[0].re * scale;
    let max_order = opts
        .max_order
        .min(((per_period - 1.0) / 2.0).floor() as u32)
        .max(1);
    let all: Vec<TraceHarmonic> = (1..=max_order)
        .map(|k| {
            let c = buf[k as usize * p] * scale;
            let w = TAU * f64::from(k) / period;
            let z = Complex::new(0.0, 2.0) * c * Complex::from_polar(1.0, -w * t0);
            let phase = z.im.atan2(z.re);
            TraceHarmonic {
                order: k,
                amplitude: z.norm(),
                phase: if phase <= -PI { PI } else { phase },
            }
        })
        .collect();
    let largest = all.iter().map(|h| h.amplitude).fold(0.0, f64::max);
    let harmonics: Vec<TraceHarmonic> = all
        .into_iter()
        .filter(|h| h.amplitude >= opts.threshold * largest && h.amplitude >= opts.min_amplitude)
        .collect();
    let mut hint = 0;
    let at_samples: Vec<f64> = t.iter().map(|&x| omega.at(x, &mut hint)).collect();
    let fit = reconstruct(period, mean, &harmonics, t);
    let rms =
        |f: &dyn Fn(usize) -> f64| ((0..n).map(|i| f(i).powi(2)).sum::<f64>() / n as f64).sqrt();
    let residual_rms = rms(&|i| at_samples[i] - fit[i]);
    let signal_rms = rms(&|i| at_samples[i] - mean);
    let result = TraceHarmonics {
        period,
        mean_rad_per_s: mean,
        harmonics,
        residual_rms,
        residual_fraction: if signal_rms > 0.0 {
            residual_rms / signal_rms
        } else {
            0.0
        },
        periods_used: periods as u32,
        samples: n,
        max_order,
        input: trace.column,
    };
    Ok((result, at_samples))
}

/// `mean + Σ H_k sin(ω_k t + φ_k)` at the times `t`, rad/s.
pub fn reconstruct(period: f64, mean: f64, harmonics: &[TraceHarmonic], t: &[f64]) -> Vec<f64> {
    t.iter()
        .map(|&x| {
            mean + harmonics
                .iter()
                .map(|h| h.amplitude * (TAU * f64::from(h.order) / period * x + h.phase).sin())
                .sum::<f64>()
        })
        .collect()
}

/// Parses a trace CSV and analyses it: [`crate::doc::trace::parse_trace`] then
/// [`trace_harmonics`].
pub fn harmonics_from_csv(
    csv: &str,
    opts: &TraceOptions,
) -> Result<(Trace, TraceHarmonics, Vec<f64>), ParamError> {
    let trace = crate::doc::trace::parse_trace(csv)?;
    let (h, omega) = trace_harmonics(&trace, opts)?;
    Ok((trace, h, omega))
}
