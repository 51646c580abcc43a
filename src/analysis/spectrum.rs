//! Amplitude spectrum of the idler's motion (paper Figs. 7, 10b, 11b; docs/model.md section 3).
//!
//! Contract: the signal (idler displacement x in m, or velocity ẋ in m/s) is sampled uniformly
//! from the solver's exact dense output over a whole number of excitation periods `P·T` (a
//! period-n motion needs P to be a multiple of n, or its subharmonic lines smear: by default P is
//! [`whole_motion_periods`], the largest multiple of n within the recorded periods), `N` samples
//! in all, its mean removed. The FFT (rustfft, forward, unnormalised) gives `X_k`; the single-sided
//! amplitude is `A_0 = 0` (mean removed), `A_k = 2|X_k|/N` for `0 < k < N/2`, and `|X_{N/2}|/N` at
//! Nyquist, at the frequency `f_k = k / (P·T)` Hz. So a sinusoid `a sin(2π f t)` with `f` on the
//! grid shows a line of height `a` (in the signal's unit) at `f`. The velocity jumps at impacts,
//! so its samples alias energy from high harmonics: sample it densely (the default is 512 samples
//! per period, 6.4 kHz at T = 80 ms).
//!
//! A [`Window`] function may taper the samples (after the mean is removed) before the FFT:
//! [`Window::Rectangular`] (the default, none: exact for whole-period windows), Hann or a 5-term
//! flat-top. Each is amplitude-corrected, `A_k = 2|X_k| / Σ w_i`, so a sinusoid on the grid still
//! shows height `a`; between bins the line loses at most the window's scalloping loss
//! (3.92 dB rectangular, 1.42 dB Hann, 0.0098 dB flat-top; docs/model.md section 3, Spectrum).

use crate::error::{Error, ParamError};
use crate::solver::{Simulation, State};
use rustfft::{num_complex::Complex, FftPlanner};
use serde::{Deserialize, Serialize};

/// Which signal to analyse.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Signal {
    /// Idler displacement x, m.
    #[default]
    Displacement,
    /// Idler velocity ẋ, m/s.
    Velocity,
}

/// The window function that tapers the samples before the FFT (docs/model.md, Spectrum).
///
/// Each is a periodic ("DFT-even") sum of cosines, `w_i = Σ_m (−1)^m c_m cos(2π m i / N)` for
/// i < N, so its DFT is non-zero only on bins −M..M: a sinusoid on the grid keeps all of its
/// amplitude in its own bin after the coherent-gain correction `Σ w_i = N c_0`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Window {
    /// No taper (w = 1): exact for a motion sampled over whole periods; scalloping loss 3.92 dB,
    /// equivalent noise bandwidth 1 bin.
    #[default]
    Rectangular,
    /// Hann, `c = (1/2, 1/2)`: scalloping loss 1.42 dB, equivalent noise bandwidth 1.5 bins,
    /// side lobes falling as 1/Δ³.
    Hann,
    /// The 5-term flat-top window of D'Antona and Ferrero, *Digital Signal Processing for
    /// Measurement Systems* (Springer, 2006), p. 70, the coefficients [`FLAT_TOP`] (also
    /// SciPy's `flattop` and MATLAB's `flattopwin`): scalloping loss 0.0098 dB (its response
    /// within 0.0098 dB of the line's height at any offset from a bin), equivalent noise
    /// bandwidth 3.77 bins.
    FlatTop,
}

/// The flat-top window's cosine coefficients c_0..c_4 (D'Antona and Ferrero 2006, p. 70).
pub const FLAT_TOP: [f64; 5] = [
    0.21557895,
    0.41663158,
    0.277263158,
    0.083578947,
    0.006947368,
];

/// The window names, as documents, the CLI and the JS exports spell them.
pub const WINDOW_NAMES: &str = "rectangular, hann, flat_top";

impl Window {
    /// The window named `rectangular`, `hann` or `flat_top`; an error naming `field` and the
    /// allowed names otherwise.
    pub fn from_name(name: &str, field: &str) -> Result<Self, ParamError> {
        match name {
            "rectangular" => Ok(Window::Rectangular),
            "hann" => Ok(Window::Hann),
            "flat_top" => Ok(Window::FlatTop),
            other => Err(ParamError::OutOfRange {
                field: field.into(),
                value: f64::NAN,
                allowed: crate::error::Allowed::words(format!(
                    "one of {WINDOW_NAMES} (got `{}`)",
                    other.chars().take(40).collect::<String>()
                )),
            }),
        }
    }

    /// The name (`rectangular`, `hann`, `flat_top`).
    pub fn name(self) -> &'static str {
        match self {
            Window::Rectangular => "rectangular",
            Window::Hann => "hann",
            Window::FlatTop => "flat_top",
        }
    }

    /// The name in words, for captions (`rectangular`, `Hann`, `flat-top`).
    pub fn label(self) -> &'static str {
        match self {
            Window::Rectangular => "rectangular",
            Window::Hann => "Hann",
            Window::FlatTop => "flat-top",
        }
    }

    /// Whether this is the default, [`Window::Rectangular`].
    pub fn is_rectangular(&self) -> bool {
        *self == Window::Rectangular
    }

    /// The cosine coefficients c_0, c_1, … (`w_i = Σ_m (−1)^m c_m cos(2π m i / N)`).
    pub fn coefficients(self) -> &'static [f64] {
        match self {
            Window::Rectangular => &[1.0],
            Window::Hann => &[0.5, 0.5],
            Window::FlatTop => &FLAT_TOP,
        }
    }

    /// The `n` weights w_0..w_{n−1} of the periodic window.
    pub fn weights(self, n: usize) -> Vec<f64> {
        let c = self.coefficients();
        (0..n)
            .map(|i| {
                let phase = std::f64::consts::TAU * i as f64 / n as f64;
                (c.iter().enumerate())
                    .map(|(m, cm)| {
                        let sign = if m % 2 == 0 { 1.0 } else { -1.0 };
                        sign * cm * (m as f64 * phase).cos()
                    })
                    .sum()
            })
            .collect()
    }

    /// The normalisation, in words, as results and charts state it.
    pub fn normalisation(self) -> &'static str {
        match self {
            Window::Rectangular => {
                "single-sided amplitude: 2|X_k|/N (|X_N/2|/N at Nyquist), mean removed; a sinusoid of amplitude a shows a line of height a"
            }
            Window::Hann => {
                "Hann window, amplitude-corrected: 2|X_k|/Σw (|X_N/2|/Σw at Nyquist), mean removed; a sinusoid of amplitude a on a bin shows a line of height a, 1.42 dB less half-way between bins"
            }
            Window::FlatTop => {
                "Flat-top window, amplitude-corrected: 2|X_k|/Σw (|X_N/2|/Σw at Nyquist), mean removed; a sinusoid of amplitude a shows a line of height a within 0.01 dB at any frequency"
            }
        }
    }
}

/// A single-sided amplitude spectrum.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spectrum {
    /// Frequencies f_k = k / (P T), Hz.
    pub frequency_hz: Vec<f64>,
    /// Amplitudes A_k in the signal's unit (m or m/s), normalised so that a sinusoid of
    /// amplitude a shows a line of height a.
    pub amplitude: Vec<f64>,
    /// The largest local maxima, by amplitude (at most `peaks` of them).
    pub peaks: Vec<Peak>,
    /// Frequency resolution 1/(P T), Hz.
    pub resolution_hz: f64,
    /// Periods analysed P.
    pub periods: u32,
    /// Samples per period.
    pub samples_per_period: u32,
    /// The signal analysed.
    pub signal: Signal,
    /// The window function applied (left out of JSON when rectangular, the default).
    #[serde(default, skip_serializing_if = "Window::is_rectangular")]
    pub window: Window,
}

/// One spectral line.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// Amplitude in the signal's unit.
    pub amplitude: f64,
}

/// Default samples per excitation period.
pub const DEFAULT_SAMPLES_PER_PERIOD: u32 = 512;
/// Fewest samples per excitation period.
pub const MIN_SAMPLES_PER_PERIOD: u32 = 8;
/// Most samples per excitation period.
pub const MAX_SAMPLES_PER_PERIOD: u32 = 1 << 16;
/// Most samples in all (periods × samples per period): 16 777 216.
pub const MAX_SAMPLES: u64 = 1 << 24;

/// The spectrum of uniformly sampled data `x` spanning `duration` seconds (the samples are
/// `x(t0 + i·duration/N)`, i < N); lists the `peaks` largest local maxima. No window
/// ([`Window::Rectangular`]).
pub fn amplitude_spectrum(
    x: &[f64],
    duration: f64,
    peaks: usize,
) -> (Vec<f64>, Vec<f64>, Vec<Peak>) {
    windowed_spectrum(x, duration, peaks, Window::Rectangular)
}

/// [`amplitude_spectrum`] with the samples, their mean removed, tapered by `window` and the
/// amplitudes divided by its coherent gain: `A_k = 2|X_k| / Σ w_i` (`|X_{N/2}| / Σ w_i` at
/// Nyquist), so a sinusoid on the grid shows its amplitude whatever the window. Rectangular is
/// the unwindowed computation itself (`Σ w_i = N`), bit for bit.
pub fn windowed_spectrum(
    x: &[f64],
    duration: f64,
    peaks: usize,
    window: Window,
) -> (Vec<f64>, Vec<f64>, Vec<Peak>) {
    let n = x.len();
    if n < 2 {
        return (vec![], vec![], vec![]);
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let mut buf: Vec<Complex<f64>> = x.iter().map(|v| Complex::new(v - mean, 0.0)).collect();
    let gain = if window.is_rectangular() {
        n as f64
    } else {
        let w = window.weights(n);
        for (b, wi) in buf.iter_mut().zip(&w) {
            b.re *= wi;
        }
        w.iter().sum::<f64>()
    };
    FftPlanner::new().plan_fft_forward(n).process(&mut buf);
    let half = n / 2;
    let df = 1.0 / duration;
    let freq: Vec<f64> = (0..=half).map(|k| k as f64 * df).collect();
    let amp: Vec<f64> = (0..=half)
        .map(|k| {
            let a = buf[k].norm() / gain;
            if k == 0 {
                0.0
            } else if 2 * k == n {
                a
            } else {
                2.0 * a
            }
        })
        .collect();
    let mut maxima: Vec<Peak> = (1..amp.len())
        .filter(|&k| amp[k] > amp[k - 1] && (k + 1 == amp.len() || amp[k] >= amp[k + 1]))
        .map(|k| Peak {
            frequency_hz: freq[k],
            amplitude: amp[k],
        })
        .collect();
    maxima.sort_by(|a, b| b.amplitude.total_cmp(&a.amplitude));
    maxima.truncate(peaks);
    (freq, amp, maxima)
}

/// The periods a spectrum analyses by default (docs/model.md section 3, Spectrum): the largest
/// whole multiple of the motion's period `n` (in excitation periods, `motion_period`) that is at
/// most `recorded`, so that every line of a period-n motion falls on one frequency bin; all
/// `recorded` periods when the motion is not periodic (`None`: chaotic, aperiodic) or when n
/// exceeds them. Never 0 when `recorded` is not.
pub fn whole_motion_periods(recorded: u32, motion_period: Option<u32>) -> u32 {
    match motion_period {
        Some(n) if n >= 1 && n <= recorded => recorded / n * n,
        _ => recorded,
    }
}

/// The number of recorded periods to analyse (`periods`, or [`whole_motion_periods`] of the run),
/// after checking it, the sampling and the run's dense output.
fn checked_periods(
    sim: &Simulation,
    periods: Option<u32>,
    samples_per_period: u32,
) -> Result<u32, Error> {
    let t_period = sim.trajectory.drive.period;
    let recorded = ((sim.record_end - sim.record_start) / t_period).round();
    // A run records at most 10 000 000 periods; the cast saturates anyway.
    let recorded = recorded as u32;
    let p = periods.unwrap_or_else(|| whole_motion_periods(recorded, sim.summary.period));
    if p == 0 || p > recorded {
        return Err(ParamError::OutOfRange {
            field: "spectrum.periods".into(),
            value: f64::from(p),
            allowed: crate::error::Allowed::words(format!(
                "a whole number from 1 to the recorded periods ({recorded})"
            ))
            .with_lower(1.0, true, "")
            .with_upper(f64::from(recorded), true, "")
            .whole_number()
            .relative_to("run.record_periods"),
        }
        .into());
    }
    if !(MIN_SAMPLES_PER_PERIOD..=MAX_SAMPLES_PER_PERIOD).contains(&samples_per_period) {
        return Err(ParamError::OutOfRange {
            field: "spectrum.samples_per_period".into(),
            value: f64::from(samples_per_period),
            allowed: "from 8 to 65536".into(),
        }
        .into());
    }
    if u64::from(p) * u64::from(samples_per_period) > MAX_SAMPLES {
        return Err(ParamError::OutOfRange {
            field: "spectrum.samples_per_period".into(),
            value: f64::from(samples_per_period),
            allowed: "at most 16 777 216 samples in all (periods × samples per period)".into(),
        }
        .into());
    }
    if sim.trajectory.segments.is_empty() {
        return Err(ParamError::Missing {
            field: "trajectory".into(),
            reason: " (run with keep_trajectory)".into(),
        }
        .into());
    }
    Ok(p)
}

/// The spectrum of a run's recorded motion over its first `periods` recorded periods (when
/// `None`, [`whole_motion_periods`]: the largest multiple of the motion's period within the
/// recorded periods, all of them for chaotic motion), `samples_per_period` samples per period.
/// The run must keep its trajectory (`Options::keep_trajectory`). No window
/// ([`Window::Rectangular`]); [`spectrum_windowed`] takes one.
pub fn spectrum(
    sim: &Simulation,
    signal: Signal,
    periods: Option<u32>,
    samples_per_period: u32,
    peaks: usize,
) -> Result<Spectrum, Error> {
    spectrum_windowed(
        sim,
        signal,
        periods,
        samples_per_period,
        peaks,
        Window::Rectangular,
    )
}

/// [`spectrum`] with the samples tapered by `window` ([`windowed_spectrum`]); the result
/// records the window.
pub fn spectrum_windowed(
    sim: &Simulation,
    signal: Signal,
    periods: Option<u32>,
    samples_per_period: u32,
    peaks: usize,
    window: Window,
) -> Result<Spectrum, Error> {
    let t_period = sim.trajectory.drive.period;
    let p = checked_periods(sim, periods, samples_per_period)?;
    let n = (p * samples_per_period) as usize;
    let duration = f64::from(p) * t_period;
    let x = sample_window(sim, duration, n, |st| match signal {
        Signal::Displacement => st.x,
        Signal::Velocity => st.x_dot,
    })?;
    let (frequency_hz, amplitude, peaks) = windowed_spectrum(&x, duration, peaks, window);
    Ok(Spectrum {
        frequency_hz,
        amplitude,
        peaks,
        resolution_hz: 1.0 / duration,
        periods: p,
        samples_per_period,
        signal,
        window,
    })
}

/// `n` uniform samples `pick(state)` of the recorded trajectory over `duration` seconds from the
/// start of the recorded window, at `t₀ + duration · i / n` (exact dense output, no
/// interpolation); an error when a time lies outside the recorded segments.
pub(crate) fn sample_window(
    sim: &Simulation,
    duration: f64,
    n: usize,
    pick: impl Fn(&State) -> f64,
) -> Result<Vec<f64>, ParamError> {
    let t0 = sim.record_start;
    (0..n)
        .map(|i| {
            let t = t0 + duration * i as f64 / n as f64;
            let st = sim
                .trajectory
                .state_at(t)
                .ok_or_else(|| ParamError::Missing {
                    field: "trajectory".into(),
                    reason: format!(" at t = {t} s (no recorded segment holds it)"),
                })?;
            Ok(pick(&st))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    #[test]
    fn a_sinusoid_over_whole_periods_shows_its_amplitude_at_its_frequency() {
        // 12.5 Hz, amplitude 1.3 mm, plus an offset the mean removal must drop, over 8 periods.
        let (t, n) = (0.08, 8 * 256);
        let dur = 8.0 * t;
        let x: Vec<f64> = (0..n)
            .map(|i| 0.5 + 1.3e-3 * (TAU * 12.5 * dur * i as f64 / n as f64 + 0.4).sin())
            .collect();
        let (f, a, peaks) = amplitude_spectrum(&x, dur, 3);
        assert_eq!(a[0], 0.0);
        assert!((peaks[0].frequency_hz - 12.5).abs() < 1e-12);
        assert!((peaks[0].amplitude - 1.3e-3).abs() < 1e-15);
        // Nothing else: every other bin is at rounding level.
        let k = (12.5 * dur).round() as usize;
        assert!(a.iter().enumerate().all(|(i, v)| i == k || *v < 1e-15));
        assert!((f[1] - 1.0 / dur).abs() < 1e-12);
    }

    const WINDOWS: [Window; 3] = [Window::Rectangular, Window::Hann, Window::FlatTop];

    /// `n` samples over `dur` seconds of `0.5 + a sin(2π f t + 0.4)`.
    fn sine(n: usize, dur: f64, f: f64, a: f64) -> Vec<f64> {
        (0..n)
            .map(|i| 0.5 + a * (TAU * f * dur * i as f64 / n as f64 + 0.4).sin())
            .collect()
    }

    /// The flat-top's scalloping loss and ripple bound from its coefficients alone: the
    /// amplitude-corrected response of a periodic cosine-sum window to a sinusoid δ bins off is,
    /// for N ≫ 1, `R(δ) = Σ_m c_m (sinc(δ − m) + sinc(δ + m)) / (2 c_0)` (the (−1)^m of the
    /// window cancels the phase of the Dirichlet kernel shifted by m bins, m ≥ 1; `c_0` counted
    /// once). Returns max |20 log₁₀ R(δ)| over δ in [0, 1/2], dB.
    fn ripple_db(c: &[f64]) -> f64 {
        let sinc = |x: f64| {
            if x == 0.0 {
                1.0
            } else {
                (std::f64::consts::PI * x).sin() / (std::f64::consts::PI * x)
            }
        };
        let r = |d: f64| {
            let sum: f64 = (c.iter().enumerate())
                .map(|(m, cm)| {
                    let m = m as f64;
                    if m == 0.0 {
                        cm * sinc(d)
                    } else {
                        0.5 * cm * (sinc(d - m) + sinc(d + m))
                    }
                })
                .sum();
            sum / c[0]
        };
        (0..=500)
            .map(|i| (20.0 * r(f64::from(i) / 1000.0).abs().log10()).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn every_window_shows_a_sinusoid_on_the_grid_at_its_amplitude() {
        // A cosine-sum window's DFT is non-zero on bins −M..M only (M ≤ 4), so a line on bin 100
        // keeps all of its amplitude there after dividing by Σw: exact to rounding for all three.
        let (n, dur) = (4096, 0.64);
        let k = 100;
        let x = sine(n, dur, k as f64 / dur, 1.3e-3);
        for w in WINDOWS {
            let (f, a, peaks) = windowed_spectrum(&x, dur, 3, w);
            assert_eq!(a[0], 0.0, "{w:?}");
            assert!((f[k] - k as f64 / dur).abs() < 1e-9);
            assert!((a[k] - 1.3e-3).abs() < 1e-15, "{w:?}: {}", a[k]);
            assert!((peaks[0].frequency_hz - f[k]).abs() < 1e-12, "{w:?}");
            // Outside the window's main lobe (M bins each side), rounding only.
            let m = w.coefficients().len() - 1;
            assert!(
                (a.iter().enumerate()).all(|(i, v)| i.abs_diff(k) <= m || *v < 1e-15),
                "{w:?}"
            );
        }
        // The weights sum to N c_0: the coherent gain divided out.
        for w in WINDOWS {
            let sum: f64 = w.weights(n).iter().sum();
            assert!((sum - n as f64 * w.coefficients()[0]).abs() < 1e-9 * n as f64);
        }
    }

    #[test]
    fn half_a_bin_off_each_window_loses_its_scalloping_loss() {
        // A sinusoid at bin 1000.5 of 2^14 samples. Rectangular: |W(1/2)|/N → sinc(1/2) = 2/π,
        // −3.92 dB; Hann: (sinc(1/2) + (sinc(1/2) − sinc(3/2))/2) = 8/(3π)·(1/2) of its gain 1/2,
        // −1.42 dB; flat-top: within its ripple bound from its coefficients. The image at −f adds
        // at most rectangular's side lobe 2001 bins away: 1/(π·2000.5) of a/2 against (2/π)(a/2),
        // 2.2 mdB; the finite-N Dirichlet kernel differs from sinc by O(1/N²).
        let (n, dur) = (1 << 14, 1.0);
        let x = sine(n, dur, 1000.5 / dur, 2.0e-3);
        let loss = |w: Window| {
            let (_, a, _) = windowed_spectrum(&x, dur, 0, w);
            -20.0 * (a[1000].max(a[1001]) / 2.0e-3).log10()
        };
        let pi = std::f64::consts::PI;
        let rect = 20.0 * (pi / 2.0).log10();
        let hann = 20.0 * (3.0 * pi / 8.0).log10();
        assert!((rect - 3.922).abs() < 1e-3 && (hann - 1.424).abs() < 1e-3);
        assert!(
            (loss(Window::Rectangular) - rect).abs() < 0.005,
            "{}",
            loss(Window::Rectangular)
        );
        assert!(
            (loss(Window::Hann) - hann).abs() < 0.005,
            "{}",
            loss(Window::Hann)
        );
        let ripple = ripple_db(&FLAT_TOP);
        assert!(ripple < 0.01, "the flat-top's stated ripple: {ripple} dB");
        let flat = loss(Window::FlatTop);
        assert!(
            flat.abs() <= ripple + 0.005,
            "{flat} dB vs ripple {ripple} dB"
        );
        // And the bound itself is right for the other two: their worst is half a bin off.
        assert!((ripple_db(&[1.0]) - rect).abs() < 1e-9);
        assert!((ripple_db(&[0.5, 0.5]) - hann).abs() < 1e-9);
    }

    #[test]
    fn hann_leaks_far_less_than_rectangular_ten_bins_away() {
        // Half a bin off, 10 bins from the line: rectangular's response is sinc(10.5) ≈ 1/(10.5π)
        // (−30 dB); Hann's amplitude-corrected response is sinc(δ)/(1 − δ²), i.e. 1/(δ² − 1)
        // of rectangular's: −40.8 dB further at δ = 10.5, −39.0 dB at δ = 9.5.
        let (n, dur) = (1 << 14, 1.0);
        let x = sine(n, dur, 1000.5 / dur, 1.0);
        let (_, rect, _) = windowed_spectrum(&x, dur, 0, Window::Rectangular);
        let (_, hann, _) = windowed_spectrum(&x, dur, 0, Window::Hann);
        for (k, d) in [(1010_usize, 9.5_f64), (991, 9.5), (1011, 10.5), (990, 10.5)] {
            let want = 20.0 * (1.0 / (d * d - 1.0)).log10();
            let got = 20.0 * (hann[k] / rect[k]).log10();
            assert!((got - want).abs() < 0.5, "bin {k}: {got} dB vs {want} dB");
            assert!(got < -38.0);
        }
    }

    #[test]
    fn the_rectangular_window_is_the_plain_computation_bit_for_bit() {
        // The unwindowed spectrum as it was computed before windows existed: mean removed,
        // forward FFT, 2|X_k|/N (|X_N/2|/N at Nyquist), A_0 = 0.
        let (n, dur) = (1000, 0.8);
        let x: Vec<f64> = (0..n)
            .map(|i| {
                let t = dur * i as f64 / n as f64;
                0.1 + 1e-3 * (TAU * 12.5 * t).sin() + 3e-4 * (TAU * 31.3 * t + 1.0).cos()
            })
            .collect();
        let mean = x.iter().sum::<f64>() / n as f64;
        let mut buf: Vec<Complex<f64>> = x.iter().map(|v| Complex::new(v - mean, 0.0)).collect();
        FftPlanner::new().plan_fft_forward(n).process(&mut buf);
        let plain: Vec<f64> = (0..=n / 2)
            .map(|k| match k {
                0 => 0.0,
                k if 2 * k == n => buf[k].norm() / n as f64,
                k => 2.0 * (buf[k].norm() / n as f64),
            })
            .collect();
        let (_, a, _) = windowed_spectrum(&x, dur, 0, Window::Rectangular);
        assert_eq!(a, plain);
        assert_eq!(
            amplitude_spectrum(&x, dur, 4),
            windowed_spectrum(&x, dur, 4, Window::Rectangular)
        );
        assert!(windowed_spectrum(&x, dur, 0, Window::Hann).1 != plain);
    }

    #[test]
    fn window_names_round_trip_and_a_bad_one_names_the_field_and_the_choices() {
        for w in WINDOWS {
            assert_eq!(Window::from_name(w.name(), "window").unwrap(), w);
            let json = serde_json::to_string(&w).unwrap();
            assert_eq!(json, format!("\"{}\"", w.name()));
        }
        let e = Window::from_name("hamming", "spectrum.window").unwrap_err();
        assert_eq!(e.field(), "spectrum.window");
        let text = e.to_string();
        assert!(
            text.contains("rectangular, hann, flat_top") && text.contains("hamming"),
            "{text}"
        );
    }

    #[test]
    fn a_period_two_signal_has_a_line_at_half_the_base_frequency() {
        let (t, n) = (0.08, 10 * 128);
        let dur = 10.0 * t;
        let x: Vec<f64> = (0..n)
            .map(|i| {
                let s = dur * i as f64 / n as f64;
                (TAU * 12.5 * s).cos() + 0.25 * (TAU * 6.25 * s).sin()
            })
            .collect();
        let (_, _, peaks) = amplitude_spectrum(&x, dur, 2);
        assert!(
            (peaks[0].frequency_hz - 12.5).abs() < 1e-12
                && (peaks[0].amplitude - 1.0).abs() < 1e-12
        );
        assert!(
            (peaks[1].frequency_hz - 6.25).abs() < 1e-12
                && (peaks[1].amplitude - 0.25).abs() < 1e-12
        );
    }

    #[test]
    fn the_default_window_is_the_largest_whole_multiple_of_the_motion_period() {
        assert_eq!(whole_motion_periods(99, Some(2)), 98);
        assert_eq!(whole_motion_periods(100, Some(3)), 99);
        assert_eq!(whole_motion_periods(7, Some(1)), 7);
        // Chaotic or aperiodic: every recorded period.
        assert_eq!(whole_motion_periods(99, None), 99);
        // n beyond the recorded periods cannot be honoured: all of them.
        assert_eq!(whole_motion_periods(5, Some(8)), 5);
        assert_eq!(whole_motion_periods(5, Some(0)), 5);
    }

    /// The H-sweep pair of the paper's section 3.3 (j = 0.25 mm, m = 0.35 kg, F = 0.1 N,
    /// H = 3.5 rad/s, T = 80 ms): period-2 rattle.
    fn period_two_run(record: u32) -> Simulation {
        let text = format!(
            r#"{{"pair": {{"driver_radius": 0.01415, "mass": 0.35, "backlash": 0.00025,
                "restitution": 0.65, "drag_force": 0.1}},
              "excitation": {{"period": 0.08,
                "harmonics": [{{"order": 1, "amplitude": 3.5, "phase": 0.0}}]}},
              "run": {{"transient_periods": 200, "record_periods": {record}}}}}"#
        );
        let s = crate::model::Scenario::from_json(&text).expect("valid scenario");
        let opts = crate::solver::Options {
            keep_trajectory: true,
            keep_transient: false,
        };
        crate::solver::simulate_with(&s, opts, &mut |_, _| true).expect("the run finishes")
    }

    #[test]
    fn a_period_two_orbit_over_99_periods_is_analysed_over_98_and_its_half_line_takes_one_bin() {
        let sim = period_two_run(99);
        assert_eq!(sim.summary.period, Some(2), "the fixture must be period-2");
        let spec = spectrum(&sim, Signal::Displacement, None, 256, 8).expect("spectrum");
        assert_eq!(spec.periods, 98);
        let t = 0.08;
        // Bin spacing 1/(P T): f/2 = 1/(2T) sits at bin P/2 = 49 exactly.
        assert!((spec.resolution_hz - 1.0 / (98.0 * t)).abs() < 1e-12);
        let k = 49;
        assert!((spec.frequency_hz[k] - 1.0 / (2.0 * t)).abs() < 1e-9);
        // A 2T-periodic signal over whole 2T windows has nothing between multiples of 1/(2T):
        // the neighbouring bins are at rounding level, the line holds its whole amplitude.
        let line = spec.amplitude[k];
        assert!(line > 1e-3 * spec.peaks[0].amplitude, "6.25 Hz line {line}");
        for j in [k - 1, k + 1] {
            assert!(
                spec.amplitude[j] < 1e-9 * line,
                "bin {j}: {}",
                spec.amplitude[j]
            );
        }
        // Over all 99 periods the line falls half-way between bins 49 and 50 (6.25 Hz × 7.92 s
        // = 49.5) and smears: both bins carry a large part of it, neither the whole.
        let all = spectrum(&sim, Signal::Displacement, Some(99), 256, 8).expect("spectrum");
        let (a, b) = (all.amplitude[49], all.amplitude[50]);
        assert!(
            a > 0.2 * line && b > 0.2 * line && a.max(b) < 0.9 * line,
            "{a} {b} vs {line}"
        );
    }

    #[test]
    fn a_run_spectrum_records_its_window_and_keeps_the_line_height() {
        // Period-2 motion over 98 periods: its lines sit on bins, so every window shows the
        // same heights at the largest line (to rounding of the sum over N samples).
        let sim = period_two_run(98);
        let rect = spectrum(&sim, Signal::Displacement, None, 256, 4).expect("spectrum");
        assert_eq!(rect.window, Window::Rectangular);
        let json = serde_json::to_value(&rect).unwrap();
        assert!(
            json.get("window").is_none(),
            "rectangular stays out of the JSON"
        );
        for w in [Window::Hann, Window::FlatTop] {
            let s =
                spectrum_windowed(&sim, Signal::Displacement, None, 256, 4, w).expect("spectrum");
            assert_eq!(s.window, w);
            assert_eq!(serde_json::to_value(&s).unwrap()["window"], w.name());
            assert_eq!(s.frequency_hz, rect.frequency_hz);
            let k = (rect.peaks[0].frequency_hz / rect.resolution_hz).round() as usize;
            let rel = (s.amplitude[k] - rect.amplitude[k]).abs() / rect.amplitude[k];
            // The impacts make harmonics up to Nyquist; their windowed leakage onto bin k is
            // what separates the windows, far below the line.
            assert!(
                rel < 1e-3,
                "{w:?}: {} vs {}",
                s.amplitude[k],
                rect.amplitude[k]
            );
        }
    }

    #[test]
    fn a_sample_on_a_period_boundary_of_a_long_run_is_inside_the_trajectory() {
        // Table 1 over 656 recorded periods once panicked ("inside the recorded trajectory"): a
        // sample exactly at t = 804 T rounded past the end of the segment that ends there.
        let text = crate::doc::presets::preset("table1").expect("table1 preset");
        let mut doc: serde_json::Value = serde_json::from_str(text).expect("JSON");
        doc["run"]["record_periods"] = 656.into();
        let s = crate::model::Scenario::from_json(&doc.to_string()).expect("valid scenario");
        let opts = crate::solver::Options {
            keep_trajectory: true,
            keep_transient: false,
        };
        let sim = crate::solver::simulate_with(&s, opts, &mut |_, _| true).expect("run");
        let spec = spectrum(&sim, Signal::Displacement, None, 512, 8).expect("spectrum");
        assert_eq!(spec.periods, 656, "period-1 motion: every recorded period");
        assert_eq!(spec.amplitude.len(), 656 * 512 / 2 + 1);
    }
}
