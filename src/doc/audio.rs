//! The audio document (`rattlelab audio AUDIO.json -o out.wav`, JS `renderAudio` / `audioWav`):
//! which scenario to listen to, for how long, through which housing modes, with an optional
//! tooth-mesh tone, in which WAV sample format and at which level (docs/formats.md, "Audio
//! document"; the synthesis is docs/model.md section 3, "Auralisation").
//!
//! [`AudioFile`] is the document as written; [`Audio`] the validated form that
//! `crate::audio::auralise` renders. The scenario's recorded window is replaced by the whole
//! periods that cover `seconds` (its transient is kept), so the sound is the recorded motion.
//!
//! Units: frequencies in Hz, durations in s, mode gains in full-scale units per N·s of impact
//! intensity, levels in dB (dBFS for the normalisation target).

use super::scenario::RunFile;
use super::sweep::{resolve_base, BaseScenario};
use crate::error::{in_range, Allowed, ParamError};
use crate::model::Scenario;
use serde::{Deserialize, Serialize};

/// The sample rate of every rendered sound, Hz.
pub const SAMPLE_RATE: u32 = 48_000;
/// Default length of the sound, s.
pub const DEFAULT_SECONDS: f64 = 5.0;
/// Shortest and longest sound, s (60 s of float32 mono is 11.5 MB).
pub const SECONDS_RANGE: (f64, f64) = (0.001, 60.0);
/// Most modes a document may give.
pub const MAX_MODES: usize = 16;
/// Range of a mode's or the mesh tone's frequency, Hz: the audible band, below the Nyquist
/// frequency of 24 kHz.
pub const FREQUENCY_RANGE: (f64, f64) = (20.0, 20_000.0);
/// Range of a mode's damping ratio ζ: underdamped, and decaying within a bounded time.
pub const DAMPING_RANGE: (f64, f64) = (1e-4, 0.5);
/// Largest mode gain, full-scale units per N·s.
pub const MAX_GAIN: f64 = 1e6;
/// Range of the mesh tone's level, dB re full scale of the raw (unnormalised) signal.
pub const MESH_LEVEL_RANGE: (f64, f64) = (-120.0, 0.0);
/// Range of the normalisation target, dBFS.
pub const TARGET_RANGE: (f64, f64) = (-100.0, 0.0);
/// Default fade-in and fade-out, s.
pub const DEFAULT_FADE: f64 = 0.005;
/// Longest fade, s (and at most half the sound).
pub const MAX_FADE: f64 = 1.0;
/// Default peak target, dBFS.
pub const DEFAULT_PEAK_DB: f64 = -1.0;
/// Default RMS target, dBFS.
pub const DEFAULT_RMS_DB: f64 = -20.0;

/// One decaying mode of the housing: a damped sinusoid started by every impact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mode {
    /// Undamped natural frequency f, Hz (ω = 2π f).
    pub frequency: f64,
    /// Damping ratio ζ (the response decays as e^(−ζ ω t)).
    pub damping: f64,
    /// Gain, full-scale units per N·s of impact intensity: an impact of intensity I starts
    /// `gain · I · e^(−ζ ω τ) sin(ω_d τ)`, whose first peak is about `gain · I`.
    pub gain: f64,
}

/// The default modes: three housing modes in the kHz range (docs/model.md, "Auralisation").
pub const DEFAULT_MODES: [Mode; 3] = [
    Mode {
        frequency: 1200.0,
        damping: 0.02,
        gain: 10.0,
    },
    Mode {
        frequency: 2700.0,
        damping: 0.015,
        gain: 7.0,
    },
    Mode {
        frequency: 4500.0,
        damping: 0.01,
        gain: 5.0,
    },
];

/// The tooth-mesh tone: a steady sinusoid under the rattle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mesh {
    /// Frequency, Hz (teeth × the gear's rotation frequency: 27 teeth at 25 rev/s give 675 Hz).
    pub frequency: f64,
    /// Amplitude, dB re full scale of the raw signal (the modes' gain units), before the
    /// normalisation; default −30 dB.
    #[serde(default = "default_mesh_level")]
    pub level_db: f64,
}

fn default_mesh_level() -> f64 {
    -30.0
}

/// The WAV sample format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Format {
    /// 16-bit signed PCM (format tag 1), full scale ±32767, clipped beyond.
    #[default]
    Pcm16,
    /// 32-bit IEEE float (format tag 3), not clipped.
    Float32,
}

/// What the normalisation matches.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    /// The largest |sample|.
    #[default]
    Peak,
    /// The root mean square over the whole sound.
    Rms,
    /// No normalisation: the raw signal, gain 1.
    None,
}

/// The `normalise` object as written.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct NormaliseFile {
    /// `peak` (default), `rms` or `none`.
    #[serde(default)]
    pub to: Measure,
    /// Target level, dBFS (default −1 for `peak`, −20 for `rms`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub level_db: Option<f64>,
}

/// An audio document as written (docs/formats.md, "Audio document").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AudioFile {
    /// Free text.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub notes: Option<String>,
    /// The scenario (inline, or a scenario preset name such as `table1`).
    pub scenario: BaseScenario,
    /// Length of the sound, s (default 5).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seconds: Option<f64>,
    /// The housing modes (default [`DEFAULT_MODES`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub modes: Option<Vec<Mode>>,
    /// The tooth-mesh tone (default none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mesh: Option<Mesh>,
    /// WAV sample format (default `pcm16`).
    #[serde(default)]
    pub format: Format,
    /// Level normalisation (default the peak at −1 dBFS).
    #[serde(default)]
    pub normalise: NormaliseFile,
    /// Raised-cosine fade in and out, s (default 0.005).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fade: Option<f64>,
}

/// A validated audio document.
#[derive(Debug, Clone, PartialEq)]
pub struct Audio {
    /// The scenario, its recorded periods the whole periods that cover the sound.
    pub(crate) scenario: Scenario,
    /// Number of samples, `round(seconds · 48000)`.
    pub(crate) samples: usize,
    /// The housing modes.
    pub(crate) modes: Vec<Mode>,
    /// The mesh tone.
    pub(crate) mesh: Option<Mesh>,
    /// WAV sample format.
    pub(crate) format: Format,
    /// What the normalisation matches and its target, dBFS.
    pub(crate) normalise: (Measure, f64),
    /// Fade in and out, s.
    pub(crate) fade: f64,
}

impl Audio {
    /// Parses and validates an audio document.
    pub fn from_json(json: &str) -> Result<Self, ParamError> {
        super::parse_file::<AudioFile>(json)?.validate()
    }
    /// The scenario, with the recorded periods that cover the sound.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }
    /// Number of samples at [`SAMPLE_RATE`].
    pub fn samples(&self) -> usize {
        self.samples
    }
    /// The housing modes.
    pub fn modes(&self) -> &[Mode] {
        &self.modes
    }
    /// The mesh tone, if any.
    pub fn mesh(&self) -> Option<Mesh> {
        self.mesh
    }
    /// The WAV sample format.
    pub fn format(&self) -> Format {
        self.format
    }
    /// The normalisation: what it matches and the target level, dBFS.
    pub fn normalise(&self) -> (Measure, f64) {
        self.normalise
    }
    /// Fade in and out, s.
    pub fn fade(&self) -> f64 {
        self.fade
    }
}

fn check_mode(k: usize, m: &Mode) -> Result<(), ParamError> {
    let (lo, hi) = FREQUENCY_RANGE;
    in_range(&format!("modes[{k}].frequency"), m.frequency, lo, hi, "Hz")?;
    let (lo, hi) = DAMPING_RANGE;
    in_range(&format!("modes[{k}].damping"), m.damping, lo, hi, "")?;
    in_range(&format!("modes[{k}].gain"), m.gain, 0.0, MAX_GAIN, "")?;
    Ok(())
}

impl AudioFile {
    /// Validates the document; errors name the field and its range.
    pub fn validate(&self) -> Result<Audio, ParamError> {
        let seconds = self.seconds.unwrap_or(DEFAULT_SECONDS);
        in_range("seconds", seconds, SECONDS_RANGE.0, SECONDS_RANGE.1, "s")?;
        let samples = (seconds * f64::from(SAMPLE_RATE)).round() as usize;
        let modes = self.modes.clone().unwrap_or_else(|| DEFAULT_MODES.to_vec());
        if modes.len() > MAX_MODES {
            return Err(ParamError::OutOfRange {
                field: "modes".into(),
                value: modes.len() as f64,
                allowed: Allowed::words(format!("at most {MAX_MODES} modes"))
                    .with_upper(MAX_MODES as f64, true, "")
                    .whole_number(),
            });
        }
        for (k, m) in modes.iter().enumerate() {
            check_mode(k, m)?;
        }
        if let Some(m) = &self.mesh {
            let (lo, hi) = FREQUENCY_RANGE;
            in_range("mesh.frequency", m.frequency, lo, hi, "Hz")?;
            let (lo, hi) = MESH_LEVEL_RANGE;
            in_range("mesh.level_db", m.level_db, lo, hi, "dB")?;
        }
        let fade = self.fade.unwrap_or(DEFAULT_FADE);
        in_range("fade", fade, 0.0, MAX_FADE.min(seconds / 2.0), "s")?;
        let measure = self.normalise.to;
        let target = self.normalise.level_db.unwrap_or(match measure {
            Measure::Rms => DEFAULT_RMS_DB,
            _ => DEFAULT_PEAK_DB,
        });
        in_range(
            "normalise.level_db",
            target,
            TARGET_RANGE.0,
            TARGET_RANGE.1,
            "dB",
        )?;
        let scenario = self.scenario_for(seconds, samples)?;
        Ok(Audio {
            scenario,
            samples,
            modes,
            mesh: self.mesh,
            format: self.format,
            normalise: (measure, target),
            fade,
        })
    }

    /// The base scenario with the whole periods that cover `samples` recorded; a work limit
    /// that the periods exceed is reported against `seconds`, with the longest sound that fits.
    fn scenario_for(&self, seconds: f64, samples: usize) -> Result<Scenario, ParamError> {
        let base = resolve_base(&self.scenario, None)?;
        let t = base.excitation().period();
        let periods = (samples as f64 / (f64::from(SAMPLE_RATE) * t))
            .ceil()
            .max(1.0);
        let run = RunFile {
            record_periods: Some(periods),
            ..RunFile::default()
        };
        resolve_base(&self.scenario, Some(&run)).map_err(|e| match e {
            ParamError::OutOfRange { field, allowed, .. } if field == "run.record_periods" => {
                let most = allowed.upper().map_or(0.0, |(p, _)| p) * t;
                ParamError::OutOfRange {
                    field: "seconds".into(),
                    value: seconds,
                    allowed: Allowed::words(format!(
                        "at most {most} s with this scenario (the recorded periods that cover \
                         the sound: {}; {})",
                        periods, allowed
                    ))
                    .with_upper(most, true, "s"),
                }
            }
            other => other,
        })
    }
}
