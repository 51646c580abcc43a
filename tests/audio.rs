//! Auralisation (docs/model.md section 3, "Auralisation"; docs/formats.md, "Audio document" and
//! "`audio`"): the WAV header and duration, onsets at the solver's impact times to one sample,
//! the energy of one impact growing with its intensity squared, the mode's analytic form with
//! fractional placement, deterministic bytes, and the document's errors.

mod common;
use common::rattlelab;

use rattlelab::audio::{auralise, first_sample, render, Onset, TAIL_FLOOR};
use rattlelab::doc::audio::{Audio, Mode, SAMPLE_RATE};
use rattlelab::error::ParamError;
use rattlelab::simulate;
use serde_json::{json, Value};
use std::f64::consts::{PI, TAU};

const FS: f64 = SAMPLE_RATE as f64;

fn u16_at(b: &[u8], at: usize) -> u16 {
    u16::from_le_bytes([b[at], b[at + 1]])
}

fn u32_at(b: &[u8], at: usize) -> u32 {
    u32::from_le_bytes([b[at], b[at + 1], b[at + 2], b[at + 3]])
}

fn audio(doc: Value) -> Audio {
    Audio::from_json(&doc.to_string()).expect("valid audio document")
}

fn error(doc: Value) -> ParamError {
    Audio::from_json(&doc.to_string()).expect_err("refused")
}

/// The samples of a WAV file's `data` chunk as f64 full scale, with its format tag.
fn wav_samples(b: &[u8]) -> (u16, Vec<f64>) {
    let tag = u16_at(b, 20);
    let start = if tag == 1 { 44 } else { 58 };
    let data = &b[start..];
    let s = if tag == 1 {
        data.chunks(2)
            .map(|c| f64::from(i16::from_le_bytes([c[0], c[1]])) / 32767.0)
            .collect()
    } else {
        data.chunks(4)
            .map(|c| f64::from(f32::from_le_bytes([c[0], c[1], c[2], c[3]])))
            .collect()
    };
    (tag, s)
}

#[test]
fn the_wav_header_states_mono_48_khz_and_the_duration() {
    for (format, tag, width) in [("pcm16", 1u16, 2u32), ("float32", 3, 4)] {
        for seconds in [0.25, 1.0, 0.0125] {
            let a = audio(json!({ "scenario": "table1", "seconds": seconds, "format": format }));
            let wav = auralise(&a).unwrap().wav();
            let n = (seconds * 48_000.0) as u32;
            assert_eq!(a.samples() as u32, n, "seconds × 48000 samples");
            assert_eq!(&wav[0..4], b"RIFF");
            assert_eq!(u32_at(&wav, 4) as usize, wav.len() - 8, "RIFF size");
            assert_eq!(&wav[8..16], b"WAVEfmt ");
            let fmt_len = u32_at(&wav, 16);
            assert_eq!(fmt_len, if tag == 1 { 16 } else { 18 });
            assert_eq!(u16_at(&wav, 20), tag, "format tag");
            assert_eq!(u16_at(&wav, 22), 1, "mono");
            assert_eq!(u32_at(&wav, 24), 48_000, "sample rate");
            assert_eq!(u32_at(&wav, 28), 48_000 * width, "bytes per second");
            assert_eq!(u16_at(&wav, 32), width as u16, "block align");
            assert_eq!(u16_at(&wav, 34), 8 * width as u16, "bits per sample");
            let mut at = 20 + fmt_len as usize;
            if tag == 3 {
                assert_eq!(u16_at(&wav, 36), 0, "cbSize");
                assert_eq!(&wav[at..at + 4], b"fact");
                assert_eq!(u32_at(&wav, at + 4), 4);
                assert_eq!(u32_at(&wav, at + 8), n, "fact: samples");
                at += 12;
            }
            assert_eq!(&wav[at..at + 4], b"data");
            assert_eq!(u32_at(&wav, at + 4), n * width, "data size");
            assert_eq!(wav.len(), at + 8 + (n * width) as usize);
        }
    }
}

/// Short, well-damped modes: an impact rings for `ln(1e7) / (ζω)` s, about 1.9 ms here.
fn short_modes() -> Value {
    json!([{ "frequency": 4500, "damping": 0.3, "gain": 10 },
           { "frequency": 3000, "damping": 0.45, "gain": 5 }])
}

#[test]
fn onsets_are_at_the_solvers_impact_times_to_one_sample() {
    let a = audio(json!({
        "scenario": "table1", "seconds": 2, "modes": short_modes(),
        "normalise": { "to": "none" }, "fade": 0, "format": "float32"
    }));
    let sound = auralise(&a).unwrap();
    let s = a.scenario();
    let sim = simulate(s).unwrap();
    let t0 = sim.record_start;
    // The longest ring of any mode, in samples (ζω smallest).
    let ring = a
        .modes()
        .iter()
        .map(|m| (1.0 / TAIL_FLOOR).ln() / (m.damping * TAU * m.frequency) * FS)
        .fold(0.0, f64::max)
        .ceil() as usize
        + 2;
    let x = &sound.samples;
    let mut checked = 0;
    let mut prev_end = 0usize;
    for (k, i) in sim.impacts.iter().enumerate() {
        let tau = (i.t - t0) * FS; // the impact in samples from the start of the sound
        if tau >= (x.len() - 2) as f64 {
            break;
        }
        let isolated = k == 0 || (tau - (sim.impacts[k - 1].t - t0) * FS) > ring as f64;
        if isolated {
            let start = prev_end.min(tau.floor().max(0.0) as usize);
            let first = (start..x.len()).find(|&n| x[n] != 0.0).expect("a sound");
            assert!(
                first as f64 - 1.0 <= tau + 1e-6 && tau < first as f64 + 1e-6,
                "impact {k} at sample {tau}: first nonzero sample {first}"
            );
            assert!(x[start..first].iter().all(|&v| v == 0.0), "silence before");
            checked += 1;
        }
        prev_end = (tau.ceil() as usize + ring).min(x.len());
    }
    assert!(
        checked >= 20,
        "only {checked} isolated impacts in 2 s of Table 1"
    );
}

#[test]
fn one_impact_rings_as_the_analytic_damped_sinusoid_from_its_exact_time() {
    let m = Mode {
        frequency: 1234.5,
        damping: 0.02,
        gain: 8.0,
    };
    let (a, w) = (m.damping * TAU * m.frequency, TAU * m.frequency);
    let wd = w * (1.0 - m.damping * m.damping).sqrt();
    let n = 12_000;
    for t in [0.01, 0.01 + 0.37 / FS, 0.01 + 0.999 / FS, 0.05] {
        let x = render(&[Onset { t, intensity: 0.02 }], &[m], None, 0.0, n);
        let (n0, delta) = first_sample(t);
        assert!((0.0..1.0 / FS).contains(&delta), "fractional delay {delta}");
        for (k, &v) in x.iter().enumerate() {
            let tau = k as f64 / FS - t;
            // Rings from its first sample until its envelope there has fallen to TAIL_FLOOR.
            let envelope = (-a * (tau - delta)).exp();
            if k >= n0 && (envelope / TAIL_FLOOR - 1.0).abs() < 1e-3 {
                continue;
            }
            let want = if k < n0 || envelope < TAIL_FLOOR {
                0.0
            } else {
                8.0 * 0.02 * (-a * tau).exp() * (wd * tau).sin()
            };
            assert!(
                (v - want).abs() < 1e-12 * 8.0 * 0.02,
                "t = {t}, sample {k}: {v} vs {want}"
            );
        }
    }
    // A shift by exactly one sample shifts the waveform by one sample: no jitter.
    let one = |t: f64| render(&[Onset { t, intensity: 0.01 }], &[m], None, 0.0, n);
    let (x, y) = (one(0.02 + 0.3 / FS), one(0.02 + 1.3 / FS));
    for k in 0..n - 1 {
        assert!((x[k] - y[k + 1]).abs() < 1e-13, "sample {k}");
    }
}

/// Energy of a sampled sound, Σ x² / fs (full scale² · s).
fn energy(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>() / FS
}

#[test]
fn the_energy_of_one_impact_grows_with_its_intensity_squared() {
    // The continuous-time energy of g I e^(−aτ) sin(ω_d τ) is (g I)² ω_d² / (4 a ω²).
    let m = Mode {
        frequency: 1500.0,
        damping: 0.03,
        gain: 10.0,
    };
    let (w, a) = (TAU * m.frequency, m.damping * TAU * m.frequency);
    let wd2 = w * w * (1.0 - m.damping * m.damping);
    let e = |i: f64| {
        energy(&render(
            &[Onset {
                t: 0.001 + 0.41 / FS,
                intensity: i,
            }],
            &[m],
            None,
            0.0,
            48_000,
        ))
    };
    for i in [0.005, 0.013, 0.04] {
        let want = (10.0 * i) * (10.0 * i) * wd2 / (4.0 * a * w * w);
        assert!(
            (e(i) / want - 1.0).abs() < 0.01,
            "I = {i}: {} vs {want}",
            e(i)
        );
        assert!(
            (e(3.0 * i) / e(i) - 9.0).abs() < 1e-9,
            "three times I, nine times E"
        );
    }
}

/// The bouncing ball (backlash never reached, drag as gravity g = F/m) at threshold ratio 1.1,
/// started on its period-1 orbit just after an impact at t = 0: one impact a period, at t = kT,
/// of intensity F·T (tests/metrics.rs has the closed forms).
fn bouncing_ball(drag: f64) -> Value {
    let (rd, m, t, r, gamma) = (0.01415, 0.3508, 0.08, 0.65, 1.1);
    let omega = TAU / t;
    let h = gamma * drag / (m * rd * omega);
    let fold = PI * (1.0 - r) / (1.0 + r);
    let psi = PI - (fold / gamma).asin();
    let g = drag / m;
    let backlash = 10.0 * (g * t * t / 8.0 + 2.0 * rd * h / omega);
    json!({
        "pair": { "driver_radius": rd, "mass": m, "backlash": backlash, "restitution": r,
                  "drag_force": drag },
        "excitation": { "period": t, "harmonics": [{ "order": 1, "amplitude": h, "phase": psi }] },
        "run": { "transient_periods": 20, "record_periods": 1,
                 "initial": { "z": 0.0, "z_dot": g * t * r / (1.0 + r) } }
    })
}

#[test]
fn a_scenarios_one_impact_sounds_with_energy_proportional_to_its_intensity_squared() {
    // One period of sound, 0.06 s (less than T = 0.08 s): the one impact at its start.
    let sound = |drag: f64| {
        let a = audio(json!({
            "scenario": bouncing_ball(drag), "seconds": 0.06,
            "modes": [{ "frequency": 1200, "damping": 0.03, "gain": 10 }],
            "normalise": { "to": "none" }, "fade": 0
        }));
        let sim = simulate(a.scenario()).unwrap();
        let s = auralise(&a).unwrap();
        assert_eq!(s.summary.impacts, 1, "one impact in the sound");
        (energy(&s.samples), sim.impacts[0].intensity)
    };
    let (e1, i1) = sound(0.7);
    let (e2, i2) = sound(1.4);
    assert!((i1 / (0.7 * 0.08) - 1.0).abs() < 1e-9, "I = F·T");
    assert!(
        (i2 / i1 - 2.0).abs() < 1e-9,
        "twice the drag, twice the intensity"
    );
    assert!(
        ((e2 / e1) / (i2 / i1).powi(2) - 1.0).abs() < 1e-9,
        "E ∝ I²: {e1} {e2}"
    );
}

#[test]
fn the_same_document_gives_the_same_bytes_and_the_cli_writes_them() {
    let dir = std::env::temp_dir();
    let doc = format!("{}/scenarios/audio-table1.json", env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for k in 0..2 {
        let path = dir.join(format!("rattlelab-audio-{}-{k}.wav", std::process::id()));
        let out = rattlelab(
            &[
                "audio",
                &doc,
                "-o",
                path.to_str().unwrap(),
                "--seconds",
                "0.5",
            ],
            None,
        );
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["samples"], 24_000);
        assert_eq!(v["sample_rate"], 48_000);
        assert!((v["peak"].as_f64().unwrap() - 10f64.powf(-1.0 / 20.0)).abs() < 1e-12);
        files.push(std::fs::read(&path).unwrap());
        let _ = std::fs::remove_file(&path);
    }
    assert_eq!(files[0], files[1], "bytes run to run");
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(&doc).unwrap()).unwrap();
    v["seconds"] = json!(0.5);
    let lib = auralise(&audio(v)).unwrap();
    assert_eq!(lib.wav(), files[0], "the CLI writes the library's bytes");
    let (tag, x) = wav_samples(&files[0]);
    assert_eq!(tag, 1);
    for (a, b) in x.iter().zip(&lib.samples) {
        assert!((a - b).abs() <= 0.5 / 32767.0 + 1e-15, "PCM16 rounding");
    }
}

#[test]
fn the_peak_and_rms_normalisations_reach_their_targets() {
    for (to, db) in [
        ("peak", -1.0),
        ("rms", -20.0),
        ("peak", -6.0),
        ("rms", -30.0),
    ] {
        let s = auralise(&audio(json!({ "scenario": "table1", "seconds": 0.5,
            "normalise": { "to": to, "level_db": db } })))
        .unwrap();
        let level = if to == "peak" {
            s.summary.peak
        } else {
            s.summary.rms
        };
        assert!(
            (20.0 * level.log10() - db).abs() < 1e-9,
            "{to} {db}: {level}"
        );
        assert!((s.summary.gain * s.summary.raw_peak - s.summary.peak).abs() < 1e-12);
    }
    // A mesh tone alone (no modes) at −20 dB re full scale, not normalised: RMS = A / √2.
    let s = auralise(&audio(
        json!({ "scenario": "table1", "seconds": 1, "modes": [],
        "mesh": { "frequency": 600, "level_db": -20 }, "normalise": { "to": "none" }, "fade": 0 }),
    ))
    .unwrap();
    assert!(
        (s.summary.rms - 0.1 / 2f64.sqrt()).abs() < 1e-9,
        "{:?}",
        s.summary
    );
}

#[test]
fn bad_values_are_named_with_their_range() {
    let cases = [
        (
            json!({ "scenario": "table1", "seconds": 0 }),
            "seconds must be between 0.001 and 60 s",
        ),
        (
            json!({ "scenario": "table1", "seconds": 61 }),
            "seconds must be between",
        ),
        (
            json!({ "scenario": "table1", "modes": [{ "frequency": 1000, "damping": 0.01, "gain": 1 },
                { "frequency": 1000, "damping": 0, "gain": 1 }] }),
            "modes[1].damping must be between 0.0001 and 0.5",
        ),
        (
            json!({ "scenario": "table1", "modes": [{ "frequency": 30000, "damping": 0.01, "gain": 1 }] }),
            "modes[0].frequency must be between 20 and 20000 Hz",
        ),
        (
            json!({ "scenario": "table1", "mesh": { "frequency": 600, "level_db": 3 } }),
            "mesh.level_db must be between -120 and 0 dB",
        ),
        (
            json!({ "scenario": "table1", "normalise": { "to": "rms", "level_db": -200 } }),
            "normalise.level_db must be between -100 and 0 dB",
        ),
        (
            json!({ "scenario": "table1", "fade": 2 }),
            "fade must be between 0 and 1 s",
        ),
        (json!({ "scenario": "table1", "format": "mp3" }), "format"),
        (
            json!({ "scenario": "table1", "volume": 3 }),
            "unknown field `volume`",
        ),
        (
            json!({ "scenario": "table9" }),
            "scenario must be a scenario object or a preset name",
        ),
    ];
    for (doc, words) in cases {
        let e = error(doc.clone());
        assert!(e.to_string().contains(words), "{doc}: {e}");
    }
    let mut many = vec![];
    for _ in 0..17 {
        many.push(json!({ "frequency": 1000, "damping": 0.01, "gain": 1 }));
    }
    let e = error(json!({ "scenario": "table1", "modes": many }));
    assert_eq!(e.field(), "modes");
}

#[test]
fn a_sound_longer_than_the_work_limit_allows_is_refused_by_its_seconds() {
    // Order 10 000 at T = 10 ms: 20 000 search segments a period, so only about 1500 periods
    // (15 s) fit the work limit of one run.
    let mut scenario: Value =
        serde_json::from_str(rattlelab::doc::presets::preset("table1").unwrap()).unwrap();
    scenario["excitation"] =
        json!({ "period": 0.01, "harmonics": [{ "order": 10000, "amplitude": 0.001 }] });
    scenario["run"] = json!({ "transient_periods": 0, "record_periods": 1 });
    let e = error(json!({ "scenario": scenario, "seconds": 60 }));
    let ParamError::OutOfRange { field, allowed, .. } = &e else {
        panic!("{e}")
    };
    assert_eq!(field, "seconds", "{e}");
    let (most, _) = allowed.upper().expect("a bound");
    assert!(most > 1.0 && most < 60.0, "{e}");
    audio(json!({ "scenario": scenario, "seconds": most - 0.01 }));
}

#[test]
fn the_cli_refuses_bad_input_with_status_2_and_nothing_on_stdout() {
    let out = rattlelab(
        &["audio", "-", "-o", "/dev/null"],
        Some(r#"{ "scenario": "table1", "seconds": -1 }"#),
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    assert!(String::from_utf8_lossy(&out.stderr).contains("seconds must be between"));
}
