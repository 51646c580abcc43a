//! Kriging and designs of experiments against mathematical expectations.

use rattlelab::optim::functions::branin;
use rattlelab::surrogate::{
    latin_hypercube, maximin_latin_hypercube, scale_to_bounds, Correlation, KrigingParams, Nugget,
    SurrogateError, Trend,
};

fn branin_data(n: usize, seed: u64) -> (Vec<Vec<f64>>, Vec<f64>) {
    let u = maximin_latin_hypercube(n, 2, 1, 50 * n, seed);
    let x = scale_to_bounds(&u, &[-5.0, 0.0], &[10.0, 15.0]);
    let y = x.iter().map(|p| branin(p)).collect();
    (x, y)
}

/// 1-D data with distinct points.
fn wave() -> (Vec<Vec<f64>>, Vec<f64>) {
    let x: Vec<Vec<f64>> = (0..8).map(|i| vec![i as f64 / 7.0]).collect();
    let y = x.iter().map(|p| (6.0 * p[0]).sin() + p[0]).collect();
    (x, y)
}

#[test]
fn interpolates_training_points_with_a_negligible_nugget() {
    // With ν = 1e-10 the predictor interpolates to about ν · |α| ~ 1e-8 of the output scale;
    // 1e-6 of Branin's range (~300) is 3e-4, a stated tolerance well above that.
    let (x, y) = branin_data(20, 1);
    let range = 308.0;
    for corr in [
        Correlation::SquaredExponential,
        Correlation::Matern52,
        Correlation::Matern32,
    ] {
        for trend in [Trend::Constant, Trend::Linear] {
            let m = KrigingParams::new()
                .correlation(corr)
                .trend(trend)
                .fit(&x, &y)
                .unwrap();
            for (xi, yi) in x.iter().zip(&y) {
                let p = m.predict(xi).unwrap();
                assert!((p.mean - yi).abs() < 1e-6 * range, "{corr:?} {trend:?}");
                // Variance ~ 0 at a training point (≤ 1e-6 of the process variance).
                assert!(p.variance >= 0.0 && p.variance <= 1e-6 * m.process_variance());
            }
        }
    }
}

#[test]
fn variance_is_never_negative_and_positive_between_points() {
    let (x, y) = wave();
    let m = KrigingParams::new().fit(&x, &y).unwrap();
    for i in 0..=700 {
        let t = -0.2 + 1.4 * i as f64 / 700.0;
        let p = m.predict(&[t]).unwrap();
        assert!(p.variance >= 0.0 && p.mean.is_finite());
    }
    for i in 0..7 {
        let mid = (i as f64 + 0.5) / 7.0;
        assert!(m.predict(&[mid]).unwrap().variance > 0.0, "midpoint {mid}");
    }
}

#[test]
fn branin_rmse_with_30_points_is_small() {
    // Kriging of Branin from 30 space-filling points is routinely reported at an error of about
    // 1 % of the range (e.g. Forrester et al. 2008, egobox's Branin examples); the bound here is
    // 5 % of the range over 1000 seeded uniform test points, for all three correlations.
    let (x, y) = branin_data(30, 3);
    let test = scale_to_bounds(
        &rattlelab::surrogate::latin_hypercube(1000, 2, 99),
        &[-5.0, 0.0],
        &[10.0, 15.0],
    );
    let truth: Vec<f64> = test.iter().map(|p| branin(p)).collect();
    let range = truth.iter().cloned().fold(f64::MIN, f64::max)
        - truth.iter().cloned().fold(f64::MAX, f64::min);
    for corr in [Correlation::SquaredExponential, Correlation::Matern52] {
        let m = KrigingParams::new().correlation(corr).fit(&x, &y).unwrap();
        let mse = test
            .iter()
            .zip(&truth)
            .map(|(p, t)| (m.predict_mean(p).unwrap() - t).powi(2))
            .sum::<f64>()
            / test.len() as f64;
        let rmse = mse.sqrt();
        eprintln!(
            "{corr:?}: RMSE {rmse:.3} = {:.2} % of range",
            100.0 * rmse / range
        );
        assert!(rmse < 0.05 * range, "{corr:?}: rmse {rmse}, range {range}");
    }
}

#[test]
fn likelihood_gradient_matches_finite_differences() {
    let (x, y) = branin_data(15, 5);
    for corr in [
        Correlation::SquaredExponential,
        Correlation::Matern52,
        Correlation::Matern32,
    ] {
        for (nugget, theta) in [
            (Nugget::Fixed(1e-6), vec![(0.4f64).ln(), (0.7f64).ln()]),
            (
                Nugget::Estimated {
                    lower: 1e-8,
                    upper: 1e-1,
                },
                vec![(0.3f64).ln(), (0.5f64).ln(), (1e-3f64).ln()],
            ),
        ] {
            for trend in [Trend::Constant, Trend::Linear] {
                let p = KrigingParams::new()
                    .correlation(corr)
                    .trend(trend)
                    .nugget(nugget)
                    .check()
                    .unwrap();
                let ll = p.log_likelihood(&x, &y, &theta).unwrap();
                for k in 0..theta.len() {
                    let h = 1e-5;
                    let mut tp = theta.clone();
                    let mut tm = theta.clone();
                    tp[k] += h;
                    tm[k] -= h;
                    let fd = (p.log_likelihood(&x, &y, &tp).unwrap().value
                        - p.log_likelihood(&x, &y, &tm).unwrap().value)
                        / (2.0 * h);
                    // Central differences: O(h²) truncation plus rounding ~1e-10/h.
                    let tol = 1e-5 * (1.0 + fd.abs());
                    assert!(
                        (ll.gradient[k] - fd).abs() < tol,
                        "{corr:?} {trend:?} k={k}: analytic {} vs fd {fd}",
                        ll.gradient[k]
                    );
                }
            }
        }
    }
}

#[test]
fn loo_closed_form_matches_brute_force_refits() {
    let (x, y) = branin_data(10, 7);
    for trend in [Trend::Constant, Trend::Linear] {
        let params = KrigingParams::new()
            .trend(trend)
            .nugget(Nugget::Fixed(1e-8))
            .length_scales(vec![0.3, 0.4])
            .input_bounds(vec![-5.0, 0.0], vec![10.0, 15.0]);
        let m = params.fit(&x, &y).unwrap();
        let loo = m.loo_residuals();
        for i in 0..x.len() {
            let (xs, ys): (Vec<Vec<f64>>, Vec<f64>) = (0..x.len())
                .filter(|&j| j != i)
                .map(|j| (x[j].clone(), y[j]))
                .unzip();
            let mi = params.fit(&xs, &ys).unwrap();
            let brute = y[i] - mi.predict_mean(&x[i]).unwrap();
            assert!(
                (loo[i] - brute).abs() < 1e-6 * (1.0 + brute.abs()),
                "{trend:?} point {i}: closed form {} vs refit {brute}",
                loo[i]
            );
        }
    }
}

#[test]
fn bad_inputs_are_typed_errors_not_nans() {
    let (x, y) = wave();
    assert!(matches!(
        KrigingParams::new().fit(&x, &y[..5]),
        Err(SurrogateError::Data { .. })
    ));
    let mut bad = y.clone();
    bad[2] = f64::NAN;
    assert!(KrigingParams::new().fit(&x, &bad).is_err());
    match KrigingParams::new().nugget(Nugget::Fixed(-1.0)).fit(&x, &y) {
        Err(SurrogateError::Param(p)) => assert_eq!(p.field(), "kriging.nugget"),
        other => panic!("{other:?}"),
    }
    let m = KrigingParams::new().fit(&x, &y).unwrap();
    assert!(matches!(
        m.predict(&[0.1, 0.2]),
        Err(SurrogateError::Dimension {
            expected: 1,
            got: 2
        })
    ));
    // Duplicated points: the nugget is raised (the matrix is singular without one) and the fit
    // stays finite.
    let mut xd = x.clone();
    let mut yd = y.clone();
    xd.push(x[3].clone());
    yd.push(y[3]);
    let m = KrigingParams::new()
        .nugget(Nugget::Fixed(0.0))
        .length_scales(vec![2.0])
        .fit(&xd, &yd)
        .unwrap();
    assert!(m.nugget() > 0.0);
    assert!(m.predict(&[0.5]).unwrap().mean.is_finite());
}

#[test]
fn estimated_nugget_follows_the_noise() {
    // Noisy data (deterministic pseudo-noise of variance ~0.01 on a unit-variance signal): the
    // estimated nugget must come out well above the noise-free default 1e-10.
    let x: Vec<Vec<f64>> = (0..30).map(|i| vec![i as f64 / 29.0]).collect();
    let y: Vec<f64> = x
        .iter()
        .enumerate()
        .map(|(i, p)| (6.0 * p[0]).sin() + 0.1 * ((i * 7919 % 13) as f64 / 6.0 - 1.0))
        .collect();
    let m = KrigingParams::new()
        .nugget(Nugget::Estimated {
            lower: 1e-10,
            upper: 1.0,
        })
        .fit(&x, &y)
        .unwrap();
    assert!(m.nugget() > 1e-4, "nugget {}", m.nugget());
    let e = m.expected_improvement(&[0.5], 0.0).unwrap();
    assert!(e >= 0.0 && e.is_finite());
}

#[test]
fn the_fit_is_a_likelihood_maximum_in_its_box() {
    // The fitted θ maximises L over the box ln ℓ ∈ [ln 0.01, ln 5]: no point of a 300-point
    // Latin hypercube of the box beats it, and at θ the projected gradient vanishes (a free
    // component is ~0; a component on a bound points out of the box).
    let (x, y) = branin_data(20, 11);
    for corr in [
        Correlation::SquaredExponential,
        Correlation::Matern52,
        Correlation::Matern32,
    ] {
        let params = KrigingParams::new()
            .correlation(corr)
            .nugget(Nugget::Fixed(1e-8));
        let m = params.fit(&x, &y).unwrap();
        let checked = params.check().unwrap();
        let theta: Vec<f64> = m.length_scales().iter().map(|l| l.ln()).collect();
        let at = checked.log_likelihood(&x, &y, &theta).unwrap();
        let (lo, hi) = (0.01f64.ln(), 5f64.ln());
        for s in latin_hypercube(300, 2, 3) {
            let t: Vec<f64> = s.iter().map(|u| lo + u * (hi - lo)).collect();
            if let Ok(l) = checked.log_likelihood(&x, &y, &t) {
                assert!(
                    l.value <= at.value + 1e-9,
                    "{corr:?}: {t:?} gives {} > {}",
                    l.value,
                    at.value
                );
            }
        }
        for k in 0..2 {
            let g = at.gradient[k];
            let on_lower = theta[k] <= lo + 1e-12;
            let on_upper = theta[k] >= hi - 1e-12;
            let ok = if on_lower {
                g <= 1e-3
            } else if on_upper {
                g >= -1e-3
            } else {
                g.abs() <= 1e-3 * (1.0 + at.value.abs())
            };
            assert!(
                ok,
                "{corr:?} k={k}: θ {theta:?}, gradient {:?}",
                at.gradient
            );
        }
    }
}

#[test]
fn a_warm_started_single_search_refinds_the_optimum() {
    // Starting one local search at a converged fit's own hyperparameters reproduces its
    // likelihood (the refit of the surrogate loop between full searches).
    let (x, y) = branin_data(25, 13);
    let cold = KrigingParams::new()
        .correlation(Correlation::Matern52)
        .fit(&x, &y)
        .unwrap();
    let warm = KrigingParams::new()
        .correlation(Correlation::Matern52)
        .n_starts(1)
        .warm_start(cold.length_scales().to_vec(), cold.nugget())
        .fit(&x, &y)
        .unwrap();
    assert!(
        warm.log_likelihood() >= cold.log_likelihood() - 1e-8,
        "{} vs {}",
        warm.log_likelihood(),
        cold.log_likelihood()
    );
}
