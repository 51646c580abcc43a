//! Rattle noise (paper section 4.1, docs/model.md section 4): the sound pressure level of one idler
//! from its largest impact intensity, paper (11), the energetic sum over the rattling idlers of a
//! working speed, paper (13), and the worst case over the working speeds, paper (12).
//!
//! [`gearbox`] evaluates all of it for a layshaft gearbox; [`fit`] fits k and L_basic to target
//! per-speed totals; [`runup`] sweeps the engine speed of a run-up over the gearbox.

pub mod fit;
pub mod gearbox;
pub mod runup;

/// Sound pressure level of one idler, paper (11): `l_p = 10 lg(k I + 10^(0.1 L_basic))`, dB.
///
/// `k` is the paper's correction factor (dB-scale calibration, per N·s), `intensity` the largest
/// impact-intensity magnitude `|I|` in N·s, `l_basic` the basic level in dB. With `I = 0` the
/// level is exactly `L_basic`. Where `10^(0.1 L_basic)` or `k I` leaves the range of `f64`
/// (|L_basic| beyond about 3000 dB, or a huge k), the same sum is taken in the log domain, so
/// the level is finite for every finite input.
pub fn sound_pressure_level(k: f64, intensity: f64, l_basic: f64) -> f64 {
    let base = 10f64.powf(0.1 * l_basic);
    let direct = 10.0 * (k * intensity.abs() + base).log10();
    if direct.is_finite() {
        return direct;
    }
    db_add(l_basic, 10.0 * k.log10() + 10.0 * intensity.abs().log10())
}

/// `10 lg(10^(0.1 a) + 10^(0.1 b))`, dB, without leaving the range of `f64` (−∞ is no source).
fn db_add(a: f64, b: f64) -> f64 {
    let (hi, lo) = if a >= b { (a, b) } else { (b, a) };
    if lo == f64::NEG_INFINITY {
        return hi;
    }
    hi + 10.0 * (1.0 + 10f64.powf(0.1 * (lo - hi))).log10()
}

/// Energetic sum of levels, paper (13): `10 lg Σ 10^(0.1 l_i)`, dB (−∞ for no sources); taken
/// relative to the largest level where `10^(0.1 l_i)` leaves the range of `f64`, so finite
/// levels always give a finite sum.
pub fn energetic_sum(levels: impl IntoIterator<Item = f64>) -> f64 {
    let levels: Vec<f64> = levels.into_iter().collect();
    let direct = 10.0
        * levels
            .iter()
            .map(|l| 10f64.powf(0.1 * l))
            .sum::<f64>()
            .log10();
    let top = levels.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if direct.is_finite() || !top.is_finite() {
        return direct;
    }
    top + 10.0
        * levels
            .iter()
            .map(|l| 10f64.powf(0.1 * (l - top)))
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
    fn levels_stay_finite_beyond_the_range_of_ten_to_the_basic_level() {
        // No impact: exactly L_basic, however large or small.
        assert_eq!(sound_pressure_level(1.0, 0.0, 1e4), 1e4);
        assert_eq!(sound_pressure_level(1.0, 0.0, -1e4), -1e4);
        // A basic level of −10 000 dB is nothing beside k|I| = 0.01: 10 lg 0.01 = −20 dB.
        assert!((sound_pressure_level(1.0, 0.01, -1e4) + 20.0).abs() < 1e-12);
        // k|I| = 1e310 overflows f64; its level is 3100 dB, far above L_basic = 70 dB.
        assert!((sound_pressure_level(1e300, 1e10, 70.0) - 3100.0).abs() < 1e-9);
        // Two equal sources add 10 lg 2 dB at any level.
        let two = 10.0 * 2f64.log10();
        assert!((energetic_sum([1e4, 1e4]) - 1e4 - two).abs() < 1e-9);
        assert!((energetic_sum([-1e4, -1e4]) + 1e4 - two).abs() < 1e-9);
        assert_eq!(energetic_sum([5000.0, -5000.0]), 5000.0);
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
