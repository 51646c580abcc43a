//! Auralisation (docs/model.md section 3, "Auralisation"): the sound of a run's impact sequence.
//!
//! Every impact of the recorded window excites each housing mode k as the analytic damped
//! sinusoid `g_k · I · e^(−ζ_k ω_k τ) sin(ω_dk τ)`, `τ = t − t_i ≥ 0` from the impact's exact time
//! (the solver's period and phase), `ω_dk = ω_k √(1 − ζ_k²)`, evaluated at the sample times
//! `n / 48000` s from the start of the recorded window: the placement is exact (no rounding of
//! t_i to a sample), so there is no jitter. A mode is summed over the impacts as one complex
//! phasor per mode, advanced by `e^((−ζω + iω_d)/48000)` a sample, each impact added at its first
//! sample with its exact fractional offset and removed, after `ln(1e7) / (ζω)` s (−140 dB of its
//! start), with its exact phasor then; when no impact of the mode is left ringing the phasor is
//! set to 0, so the silence between isolated impacts is exactly 0. An optional mesh tone and a
//! raised-cosine fade follow, then the normalisation ([`level`]) and the WAV file ([`wav`]).
//!
//! Units: times in s, intensities in N·s, frequencies in Hz, samples in full-scale units (±1).

pub mod level;
pub mod wav;

use crate::doc::audio::{Audio, Format, Measure, Mesh, Mode, SAMPLE_RATE};
use crate::error::Error;
use crate::model::Scenario;
use crate::solver::{simulate_with, Options, Simulation};
use serde::Serialize;
use std::f64::consts::{PI, TAU};

/// How far below its start an impact's mode response rings before it is cut: 1e-7 (−140 dB),
/// below the resolution of 16-bit PCM (−96 dB) and of a float32 sample relative to its peak.
pub const TAIL_FLOOR: f64 = 1e-7;

/// One impact as the synthesis sees it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Onset {
    /// Time from the start of the sound (the start of the recorded window), s.
    pub t: f64,
    /// Impact intensity I, N·s (signed: positive on flank 0, negative on flank 1).
    pub intensity: f64,
}

/// The impacts of a run's recorded window as onsets, their times from the window's start
/// computed from the solver's (period, phase) representation, `(k − transient) · T + phase`,
/// so no precision is lost to the transient's length.
pub fn onsets(sim: &Simulation, s: &Scenario) -> Vec<Onset> {
    let t = s.excitation().period();
    let transient = u64::from(s.run().transient_periods);
    sim.impacts
        .iter()
        .map(|i| Onset {
            t: (i.period.saturating_sub(transient)) as f64 * t + i.phase,
            intensity: i.intensity,
        })
        .collect()
}

/// The first sample at or after `t` (s) and the fractional delay from `t` to it, s, in
/// `[0, 1/48000)`.
pub fn first_sample(t: f64) -> (usize, f64) {
    let fs = f64::from(SAMPLE_RATE);
    let n = (t * fs).ceil().max(0.0);
    let delta = (n / fs - t).max(0.0);
    (n as usize, delta)
}

/// A complex number (re, im).
#[derive(Debug, Clone, Copy, PartialEq)]
struct C(f64, f64);

impl C {
    fn mul(self, o: C) -> C {
        C(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    /// `amp · e^((−a + i w) τ)`.
    fn phasor(amp: f64, a: f64, w: f64, tau: f64) -> C {
        let (s, c) = (w * tau).sin_cos();
        let e = amp * (-a * tau).exp();
        C(e * c, e * s)
    }
}

/// Adds mode `m`'s response to the impacts `starts` (first sample, fractional delay in s,
/// intensity in N·s; in time order) into `out`.
fn add_mode(out: &mut [f64], starts: &[(usize, f64, f64)], m: &Mode) {
    let dt = 1.0 / f64::from(SAMPLE_RATE);
    let w = TAU * m.frequency;
    let a = m.damping * w;
    let wd = w * (1.0 - m.damping * m.damping).sqrt();
    let tail = ((1.0 / TAIL_FLOOR).ln() / (a * dt)).ceil() as usize;
    let step = C::phasor(1.0, a, wd, dt);
    let (mut z, mut active, mut next_in, mut next_out) = (C(0.0, 0.0), 0usize, 0usize, 0usize);
    for (n, sample) in out.iter_mut().enumerate() {
        z = z.mul(step);
        while next_out < next_in && starts[next_out].0 + tail <= n {
            let (_, d, i) = starts[next_out];
            let gone = C::phasor(m.gain * i, a, wd, d + tail as f64 * dt);
            z = C(z.0 - gone.0, z.1 - gone.1);
            (active, next_out) = (active - 1, next_out + 1);
            if active == 0 {
                z = C(0.0, 0.0);
            }
        }
        while next_in < starts.len() && starts[next_in].0 <= n {
            let (_, d, i) = starts[next_in];
            let new = C::phasor(m.gain * i, a, wd, d);
            z = C(z.0 + new.0, z.1 + new.1);
            (active, next_in) = (active + 1, next_in + 1);
        }
        *sample += z.1;
    }
}

/// The raw (unnormalised) sound of `onsets` (in time order) through `modes`, with the mesh tone
/// and the fade (s), `samples` long at 48 kHz.
pub fn render(
    onsets: &[Onset],
    modes: &[Mode],
    mesh: Option<Mesh>,
    fade: f64,
    samples: usize,
) -> Vec<f64> {
    let mut out = vec![0.0; samples];
    let starts: Vec<(usize, f64, f64)> = onsets
        .iter()
        .map(|o| {
            let (n, d) = first_sample(o.t);
            (n, d, o.intensity)
        })
        .filter(|s| s.0 < samples)
        .collect();
    for m in modes {
        add_mode(&mut out, &starts, m);
    }
    let fs = f64::from(SAMPLE_RATE);
    if let Some(mesh) = mesh {
        let amp = level::amplitude(mesh.level_db);
        for (n, x) in out.iter_mut().enumerate() {
            *x += amp * (TAU * (mesh.frequency * n as f64 / fs).fract()).sin();
        }
    }
    let f = (fade * fs).round() as usize;
    if f > 0 {
        for n in 0..f.min(samples) {
            let w = 0.5 * (1.0 - (PI * n as f64 / f as f64).cos());
            out[n] *= w;
            out[samples - 1 - n] *= w;
        }
    }
    out
}

/// What a rendered sound is, beside its samples (the CLI prints it; JS gets it with the samples).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SoundSummary {
    /// Samples per second, Hz (48000).
    pub sample_rate: u32,
    /// Number of samples.
    pub samples: usize,
    /// Length, s.
    pub seconds: f64,
    /// The WAV sample format.
    pub format: Format,
    /// Impacts rendered (those of the recorded window that start within the sound).
    pub impacts: usize,
    /// Excitation periods recorded to cover the sound.
    pub record_periods: u32,
    /// The normalisation: what it matched.
    pub normalised_to: Measure,
    /// Gain applied to the raw signal (1 for `none` or a silent sound).
    pub gain: f64,
    /// Peak |sample| of the raw signal, full scale.
    pub raw_peak: f64,
    /// RMS of the raw signal, full scale.
    pub raw_rms: f64,
    /// Peak |sample| of the output, full scale.
    pub peak: f64,
    /// RMS of the output, full scale.
    pub rms: f64,
    /// Output samples beyond ±1 full scale (clipped in PCM16, kept in float32).
    pub clipped: usize,
}

/// A rendered sound: its samples (full scale ±1) and its summary.
#[derive(Debug, Clone, PartialEq)]
pub struct Sound {
    /// The normalised samples at 48 kHz, full scale ±1.
    pub samples: Vec<f64>,
    /// What it is.
    pub summary: SoundSummary,
}

impl Sound {
    /// The WAV file of the sound in its document's format.
    pub fn wav(&self) -> Vec<u8> {
        wav::wav_bytes(&self.samples, self.summary.format)
    }
}

/// Simulates the document's scenario and renders its sound; `progress(done, total)` is the
/// solver's (periods), returning `false` cancels.
pub fn auralise_with(
    a: &Audio,
    progress: &mut dyn FnMut(u64, u64) -> bool,
) -> Result<Sound, Error> {
    let s = a.scenario();
    let sim = simulate_with(s, Options::default(), progress)?;
    let on = onsets(&sim, s);
    let raw = render(&on, a.modes(), a.mesh(), a.fade(), a.samples());
    let (measure, target) = a.normalise();
    let (raw_peak, raw_rms) = (level::peak(&raw), level::rms(&raw));
    let gain = level::gain(measure, target, raw_peak, raw_rms);
    let samples: Vec<f64> = raw.iter().map(|x| x * gain).collect();
    let summary = SoundSummary {
        sample_rate: SAMPLE_RATE,
        samples: samples.len(),
        seconds: samples.len() as f64 / f64::from(SAMPLE_RATE),
        format: a.format(),
        impacts: on
            .iter()
            .filter(|o| first_sample(o.t).0 < a.samples())
            .count(),
        record_periods: s.run().record_periods,
        normalised_to: measure,
        gain,
        raw_peak,
        raw_rms,
        peak: level::peak(&samples),
        rms: level::rms(&samples),
        clipped: samples.iter().filter(|x| x.abs() > 1.0).count(),
    };
    Ok(Sound { samples, summary })
}

/// [`auralise_with`] without progress.
pub fn auralise(a: &Audio) -> Result<Sound, Error> {
    auralise_with(a, &mut |_, _| true)
}
