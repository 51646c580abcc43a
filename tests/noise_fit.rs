//! Fitting the noise constants k and L_basic to target per-speed totals (docs/model.md section 4,
//! "Fitting k and L_basic") on the Table 2 gearbox: targets made by known constants are
//! recovered, targets at the floor give k = 0, the result with the fitted constants is the
//! gearbox evaluated with them, and bad targets are named.

use rattlelab::model::gearbox::Gearbox;
use rattlelab::noise::fit::fit_noise;
use rattlelab::noise::gearbox::{evaluate, with_constants, GearboxNoise};
use rattlelab::scenario::GEARBOX_PRESETS;
use std::sync::OnceLock;

fn table2() -> &'static (Gearbox, GearboxNoise) {
    static G: OnceLock<(Gearbox, GearboxNoise)> = OnceLock::new();
    G.get_or_init(|| {
        let g = Gearbox::from_json(GEARBOX_PRESETS[0].1).unwrap();
        let r = evaluate(&g).unwrap();
        (g, r)
    })
}

fn totals(r: &GearboxNoise) -> Vec<f64> {
    r.speeds.iter().map(|s| s.total_db).collect()
}

#[test]
fn totals_made_by_known_constants_give_those_constants_back() {
    let (_, r) = table2();
    for (k, l) in [(4.3e8, 54.0), (1.0e8, 68.0), (1.5e9, 30.0)] {
        let targets = totals(&with_constants(r, k, l));
        let fit = fit_noise(r, &targets, "targets").unwrap();
        assert!((fit.k / k - 1.0).abs() < 1e-6, "k {} for {k}", fit.k);
        assert!((fit.l_basic - l).abs() < 1e-6, "L {} for {l}", fit.l_basic);
        assert!(fit.rms_db < 1e-8);
        for (a, b) in fit.totals_db.iter().zip(&targets) {
            assert!((a - b).abs() < 1e-8);
        }
    }
}

#[test]
fn targets_at_the_floor_are_met_with_k_zero_and_the_floor_is_reported() {
    let (_, r) = table2();
    // Four rattling idlers per speed: a floor of L + 10 lg 4 with no impact counted.
    let floor = 60.0 + 10.0 * 4f64.log10();
    let fit = fit_noise(r, &[floor; 5], "targets").unwrap();
    assert_eq!(fit.k, 0.0);
    assert!((fit.l_basic - 60.0).abs() < 1e-12 && fit.rms_db < 1e-12);
    let at = with_constants(r, fit.k, fit.l_basic);
    for s in &at.speeds {
        assert!((s.floor_db - floor).abs() < 1e-12);
        assert!((s.total_db - s.floor_db).abs() < 1e-12);
    }
    // With k > 0 every total lies above its floor.
    for s in &with_constants(r, 4e8, 60.0).speeds {
        assert!(s.total_db > s.floor_db);
    }
}

#[test]
fn the_result_with_fitted_constants_is_the_gearbox_evaluated_with_them() {
    let (g, r) = table2();
    let fit = fit_noise(r, &[75.49, 74.55, 77.41, 74.94, 75.91], "targets").unwrap();
    let refit = evaluate(&g.clone().with_noise(fit.k, fit.l_basic).unwrap()).unwrap();
    assert_eq!(with_constants(r, fit.k, fit.l_basic), refit);
    assert_eq!(totals(&refit), fit.totals_db);
    let rms = (fit.residuals_db.iter().map(|e| e * e).sum::<f64>() / 5.0).sqrt();
    assert!((rms - fit.rms_db).abs() < 1e-15);
    // L_basic is free, so the least-squares residuals have zero mean.
    assert!(fit.residuals_db.iter().sum::<f64>().abs() < 1e-9);
}

#[test]
fn bad_targets_are_named() {
    let (_, r) = table2();
    let e = fit_noise(r, &[75.0; 4], "--fit-noise").unwrap_err();
    assert_eq!(e.field(), "--fit-noise");
    assert_eq!(e.detail().lower, Some(5.0));
    let e = fit_noise(r, &[75.0, 75.0, f64::NAN, 75.0, 75.0], "--fit-noise").unwrap_err();
    assert_eq!(e.field(), "--fit-noise[2]");
    let e = fit_noise(r, &[75.0, 75.0, 75.0, 75.0, 1e3], "--fit-noise").unwrap_err();
    assert_eq!(e.field(), "--fit-noise[4]");
    assert_eq!(e.detail().upper, Some(200.0));
}
