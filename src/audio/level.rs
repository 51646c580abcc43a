//! Levels of a sound: peak and RMS in full-scale units, decibels, and the gain that brings a
//! sound to a target level (the normalisation of the audio document and of the page's
//! loudness-matched A/B comparison).

use crate::doc::audio::Measure;

/// The amplitude of a level in dB re full scale: `10^(db / 20)`.
pub fn amplitude(db: f64) -> f64 {
    10f64.powf(db / 20.0)
}

/// A full-scale amplitude in dB: `20 lg(x)` (−∞ for 0).
pub fn db(x: f64) -> f64 {
    20.0 * x.log10()
}

/// Largest |sample| (0 for no samples).
pub fn peak(samples: &[f64]) -> f64 {
    samples.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Root mean square over all samples (0 for no samples).
pub fn rms(samples: &[f64]) -> f64 {
    if samples.is_empty() {
        return 0.0;
    }
    (samples.iter().map(|x| x * x).sum::<f64>() / samples.len() as f64).sqrt()
}

/// The gain that brings a sound of the given raw peak and RMS to `target_db` (dBFS) in
/// `measure`; 1 for [`Measure::None`] and for a silent sound (there is nothing to scale).
pub fn gain(measure: Measure, target_db: f64, raw_peak: f64, raw_rms: f64) -> f64 {
    let level = match measure {
        Measure::Peak => raw_peak,
        Measure::Rms => raw_rms,
        Measure::None => return 1.0,
    };
    if level > 0.0 && level.is_finite() {
        amplitude(target_db) / level
    } else {
        1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sine_has_rms_peak_over_root_two() {
        let n = 48_000;
        let s: Vec<f64> = (0..n)
            .map(|k| (std::f64::consts::TAU * 1000.0 * k as f64 / n as f64).sin())
            .collect();
        assert!((rms(&s) - 0.5f64.sqrt()).abs() < 1e-12);
        assert!((peak(&s) - 1.0).abs() < 1e-9);
        let g = gain(Measure::Rms, -20.0, peak(&s), rms(&s));
        assert!((db(g * rms(&s)) + 20.0).abs() < 1e-12);
        assert_eq!(gain(Measure::Peak, -1.0, 0.0, 0.0), 1.0);
        assert_eq!(gain(Measure::None, -1.0, 0.5, 0.1), 1.0);
    }
}
