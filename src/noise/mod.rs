//! Rattle noise (paper section 4.1, docs/model.md section 4): the sound pressure level of one idler
//! from its largest impact intensity, paper (11), the energetic sum over the rattling idlers of a
//! working speed, paper (13), and the worst case over the working speeds, paper (12).
//!
//! [`gearbox`] evaluates all of it for a layshaft gearbox.

pub mod gearbox;

/// Sound pressure level of one idler, paper (11): `l_p = 10 lg(k I + 10^(0.1 L_basic))`, dB.
///
/// `k` is the paper's correction factor (dB-scale calibration, per N·s), `intensity` the largest
/// impact-intensity magnitude `|I|` in N·s, `l_basic` the basic level in dB. With `I = 0` the
/// level is exactly `L_basic`.
pub fn sound_pressure_level(k: f64, intensity: f64, l_basic: f64) -> f64 {
    let base = 10f64.powf(0.1 * l_basic);
    10.0 * (k * intensity.abs() + base).log10()
}

/// Energetic sum of levels, paper (13): `10 lg Σ 10^(0.1 l_i)`, dB (−∞ for no sources).
pub fn energetic_sum(levels: impl IntoIterator<Item = f64>) -> f64 {
    10.0 * levels
        .into_iter()
        .map(|l| 10f64.powf(0.1 * l))
        .sum::<f64>()
        .log10()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_impact_gives_the_basic_level_and_two_equal_sources_add_3_0103_db() {
        assert_eq!(sound_pressure_level(123.0, 0.0, 70.0), 70.0);
        let l = sound_pressure_level(1e9, 0.02, 70.0);
        assert!((energetic_sum([l, l]) - l - 10.0 * 2f64.log10()).abs() < 1e-12);
        assert!((10.0 * 2f64.log10() - 3.0103).abs() < 1e-4);
        assert_eq!(energetic_sum([]), f64::NEG_INFINITY);
    }

    #[test]
    fn the_level_grows_with_the_intensity() {
        let mut last = f64::NEG_INFINITY;
        for i in 0..100 {
            let l = sound_pressure_level(5e8, i as f64 * 1e-3, 70.0);
            assert!(l > last || i == 0);
            last = l;
        }
    }
}
