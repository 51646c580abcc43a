//! A bounded Nelder–Mead simplex search, used for the Kriging hyperparameters.
//!
//! Points are clamped into the box after every reflection, expansion and contraction; a
//! non-finite objective value counts as `+∞` (the worst). Coefficients are the standard ones
//! (reflection 1, expansion 2, contraction ½, shrink ½).
//!
//! ## References
//! - J. A. Nelder, R. Mead, *A simplex method for function minimization*, Computer Journal 7
//!   (1965) 308–313, doi:10.1093/comjnl/7.4.308.

/// Minimises `f` over `[lo, hi]` from `x0`; stops after `max_evals` evaluations or when the
/// spread of the simplex values falls below `ftol` (absolute). Returns the best point and value.
pub(crate) fn nelder_mead<F: FnMut(&[f64]) -> f64>(
    mut f: F,
    x0: &[f64],
    lo: &[f64],
    hi: &[f64],
    max_evals: usize,
    ftol: f64,
) -> (Vec<f64>, f64) {
    let m = x0.len();
    let clamp = |x: &mut [f64]| {
        for k in 0..x.len() {
            x[k] = x[k].clamp(lo[k], hi[k]);
        }
    };
    let mut eval = |x: &[f64], count: &mut usize| {
        *count += 1;
        let v = f(x);
        if v.is_finite() {
            v
        } else {
            f64::INFINITY
        }
    };
    let mut count = 0usize;
    let mut simplex: Vec<(Vec<f64>, f64)> = Vec::with_capacity(m + 1);
    let mut start = x0.to_vec();
    clamp(&mut start);
    let f0 = eval(&start, &mut count);
    simplex.push((start.clone(), f0));
    for k in 0..m {
        let mut p = start.clone();
        let step = 0.1 * (hi[k] - lo[k]);
        p[k] = if p[k] + step <= hi[k] {
            p[k] + step
        } else {
            p[k] - step
        };
        clamp(&mut p);
        let v = eval(&p, &mut count);
        simplex.push((p, v));
    }
    while count < max_evals {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        let (best, worst) = (simplex[0].1, simplex[m].1);
        if worst.is_finite() && (worst - best).abs() <= ftol {
            break;
        }
        let mut centroid = vec![0.0; m];
        for (p, _) in &simplex[..m] {
            for k in 0..m {
                centroid[k] += p[k] / m as f64;
            }
        }
        let along = |t: f64| -> Vec<f64> {
            let mut p: Vec<f64> = (0..m)
                .map(|k| centroid[k] + t * (simplex[m].0[k] - centroid[k]))
                .collect();
            clamp(&mut p);
            p
        };
        let xr = along(-1.0);
        let fr = eval(&xr, &mut count);
        if fr < simplex[0].1 {
            let xe = along(-2.0);
            let fe = eval(&xe, &mut count);
            simplex[m] = if fe < fr { (xe, fe) } else { (xr, fr) };
        } else if fr < simplex[m - 1].1 {
            simplex[m] = (xr, fr);
        } else {
            let (xc, fc) = if fr < simplex[m].1 {
                let xc = along(-0.5);
                let fc = eval(&xc, &mut count);
                (xc, fc)
            } else {
                let xc = along(0.5);
                let fc = eval(&xc, &mut count);
                (xc, fc)
            };
            if fc < simplex[m].1.min(fr) {
                simplex[m] = (xc, fc);
            } else {
                let b = simplex[0].0.clone();
                for (p, v) in simplex.iter_mut().skip(1) {
                    for k in 0..m {
                        p[k] = b[k] + 0.5 * (p[k] - b[k]);
                    }
                    *v = eval(p, &mut count);
                }
            }
        }
    }
    simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
    let (x, v) = simplex.swap_remove(0);
    (x, v)
}

#[cfg(test)]
mod tests {
    #[test]
    fn finds_a_quadratic_minimum_and_respects_bounds() {
        let f = |x: &[f64]| (x[0] - 0.3).powi(2) + 10.0 * (x[1] + 0.2).powi(2);
        let (x, v) = super::nelder_mead(f, &[1.0, 1.0], &[-2.0, 0.0], &[2.0, 2.0], 500, 1e-14);
        assert!((x[0] - 0.3).abs() < 1e-4, "{x:?}");
        assert!(x[1].abs() < 1e-6, "bound x1 >= 0 active: {x:?}");
        // At (0.3, 0): (0.3 − 0.3)² + 10 (0 + 0.2)² = 0.4.
        assert!((v - 0.4).abs() < 1e-6, "{v}");
    }
}
