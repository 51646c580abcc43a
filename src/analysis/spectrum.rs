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
/// `x(t0 + i·duration/N)`, i < N); lists the `peaks` largest local maxima.
pub fn amplitude_spectrum(
    x: &[f64],
    duration: f64,
    peaks: usize,
) -> (Vec<f64>, Vec<f64>, Vec<Peak>) {
    let n = x.len();
    if n < 2 {
        return (vec![], vec![], vec![]);
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let mut buf: Vec<Complex<f64>> = x.iter().map(|v| Complex::new(v - mean, 0.0)).collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut buf);
    let half = n / 2;
    let df = 1.0 / duration;
    let freq: Vec<f64> = (0..=half).map(|k| k as f64 * df).collect();
    let amp: Vec<f64> = (0..=half)
        .map(|k| {
            let a = buf[k].norm() / n as f64;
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
/// The run must keep its trajectory (`Options::keep_trajectory`).
pub fn spectrum(
    sim: &Simulation,
    signal: Signal,
    periods: Option<u32>,
    samples_per_period: u32,
    peaks: usize,
) -> Result<Spectrum, Error> {
    let t_period = sim.trajectory.drive.period;
    let p = checked_periods(sim, periods, samples_per_period)?;
    let n = (p * samples_per_period) as usize;
    let duration = f64::from(p) * t_period;
    let x = sample_window(sim, duration, n, |st| match signal {
        Signal::Displacement => st.x,
        Signal::Velocity => st.x_dot,
    })?;
    let (frequency_hz, amplitude, peaks) = amplitude_spectrum(&x, duration, peaks);
    Ok(Spectrum {
        frequency_hz,
        amplitude,
        peaks,
        resolution_hz: 1.0 / duration,
        periods: p,
        samples_per_period,
        signal,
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
