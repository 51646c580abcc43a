//! A box-constrained, projected limited-memory BFGS search (L-BFGS with a projected
//! backtracking line search), used for the Kriging hyperparameters.
//!
//! **Method.** At a point `x` inside the box `[lo, hi]` with gradient `g`, the variables held at a
//! bound by their gradient (`x_k = lo_k, g_k > 0` or `x_k = hi_k, g_k < 0`) are the active set;
//! the two-loop recursion over the last [`MEMORY`] pairs `(s, y)` gives the quasi-Newton direction
//! `p = −H g` on the free variables (active components zero). The step `x⁺ = P(x + α p)`, `P` the
//! projection onto the box, starts at `α = 1` (at the first step, `α = 1/‖g‖∞` capped at 1) and is
//! halved until the Armijo condition `f(x⁺) ≤ f(x) + 10⁻⁴ gᵀ(x⁺ − x)` holds. A pair is stored
//! only when its curvature `sᵀy > 10⁻¹² ‖s‖ ‖y‖`; a non-descent direction resets the memory to
//! steepest descent. A non-finite objective counts as a failed step.
//!
//! **Stops** when the projected-gradient norm `‖P(x − g) − x‖∞ ≤ gtol`, when one step decreases
//! `f` by at most `ftol (1 + |f|)`, when no step length passes the line search, or when the
//! objective has been evaluated `max_evals` times.
//!
//! This is the simple projected form, not the generalised-Cauchy-point L-BFGS-B of Byrd et al.;
//! for the few (≤ 11) box-bounded hyperparameters of a Kriging fit it reaches the same optima.
//!
//! ## References
//! - J. Nocedal, S. J. Wright, *Numerical Optimization*, 2nd ed., Springer (2006), §7.2
//!   (L-BFGS two-loop recursion), §3.1 (Armijo backtracking), §16.7 (projection onto bounds).
//! - R. H. Byrd, P. Lu, J. Nocedal, C. Zhu, *A limited memory algorithm for bound constrained
//!   optimization*, SIAM J. Sci. Comput. 16 (1995) 1190–1208, doi:10.1137/0916069.

/// Number of stored `(s, y)` pairs.
pub(crate) const MEMORY: usize = 8;

/// The result of a local search.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct LocalMin {
    /// The best point found.
    pub x: Vec<f64>,
    /// Its objective value (`+∞` when no finite value was met).
    pub value: f64,
    /// Objective (and gradient) evaluations spent.
    pub evaluations: usize,
}

fn project(x: &mut [f64], lo: &[f64], hi: &[f64]) {
    for k in 0..x.len() {
        x[k] = x[k].clamp(lo[k], hi[k]);
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Whether variable `k` is held at its bound by the gradient.
fn held(x: f64, g: f64, lo: f64, hi: f64) -> bool {
    (x <= lo && g > 0.0) || (x >= hi && g < 0.0)
}

/// The two-loop recursion: `−H g` on the free variables.
fn direction(g: &[f64], free: &[bool], mem: &[(Vec<f64>, Vec<f64>)]) -> Vec<f64> {
    let mut q: Vec<f64> = g
        .iter()
        .zip(free)
        .map(|(v, &f)| if f { *v } else { 0.0 })
        .collect();
    let mut alphas = Vec::with_capacity(mem.len());
    for (s, y) in mem.iter().rev() {
        let rho = 1.0 / dot(y, s);
        let a = rho * dot(s, &q);
        for k in 0..q.len() {
            q[k] -= a * y[k];
        }
        alphas.push((a, rho));
    }
    if let Some((s, y)) = mem.last() {
        let gamma = dot(s, y) / dot(y, y);
        q.iter_mut().for_each(|v| *v *= gamma);
    }
    for ((s, y), (a, rho)) in mem.iter().zip(alphas.into_iter().rev()) {
        let b = rho * dot(y, &q);
        for k in 0..q.len() {
            q[k] += (a - b) * s[k];
        }
    }
    q.iter()
        .zip(free)
        .map(|(v, &f)| if f { -v } else { 0.0 })
        .collect()
}

/// Minimises `fg` (value and gradient) over `[lo, hi]` from `x0` (projected into the box); see
/// the module docs for the method and the stops.
pub(crate) fn lbfgs_box<F: FnMut(&[f64]) -> (f64, Vec<f64>)>(
    mut fg: F,
    x0: &[f64],
    lo: &[f64],
    hi: &[f64],
    max_evals: usize,
    gtol: f64,
    ftol: f64,
) -> LocalMin {
    let m = x0.len();
    let mut x = x0.to_vec();
    project(&mut x, lo, hi);
    let (mut f, mut g) = fg(&x);
    let mut evals = 1;
    if !f.is_finite() || g.iter().any(|v| !v.is_finite()) {
        return LocalMin {
            x,
            value: f64::INFINITY,
            evaluations: evals,
        };
    }
    let mut mem: Vec<(Vec<f64>, Vec<f64>)> = Vec::with_capacity(MEMORY);
    while evals < max_evals {
        let free: Vec<bool> = (0..m).map(|k| !held(x[k], g[k], lo[k], hi[k])).collect();
        let pg = (0..m)
            .map(|k| ((x[k] - g[k]).clamp(lo[k], hi[k]) - x[k]).abs())
            .fold(0.0, f64::max);
        if pg <= gtol {
            break;
        }
        let mut p = direction(&g, &free, &mem);
        if dot(&p, &g) >= 0.0 {
            mem.clear();
            p = direction(&g, &free, &mem);
        }
        let mut alpha = if mem.is_empty() {
            (1.0 / p.iter().fold(0.0f64, |a, v| a.max(v.abs()))).min(1.0)
        } else {
            1.0
        };
        let mut accepted = None;
        for _ in 0..40 {
            if evals >= max_evals {
                break;
            }
            let mut xn: Vec<f64> = (0..m).map(|k| x[k] + alpha * p[k]).collect();
            project(&mut xn, lo, hi);
            let step: Vec<f64> = (0..m).map(|k| xn[k] - x[k]).collect();
            let decrease = dot(&g, &step);
            if decrease >= 0.0 {
                break;
            }
            let (fnew, gnew) = fg(&xn);
            evals += 1;
            if fnew.is_finite() && gnew.iter().all(|v| v.is_finite()) && fnew <= f + 1e-4 * decrease
            {
                accepted = Some((xn, fnew, gnew, step));
                break;
            }
            alpha *= 0.5;
        }
        let Some((xn, fnew, gnew, s)) = accepted else {
            break;
        };
        let y: Vec<f64> = (0..m).map(|k| gnew[k] - g[k]).collect();
        let sy = dot(&s, &y);
        if sy > 1e-12 * dot(&s, &s).sqrt() * dot(&y, &y).sqrt() {
            if mem.len() == MEMORY {
                mem.remove(0);
            }
            mem.push((s, y));
        }
        let small = f - fnew <= ftol * (1.0 + f.abs());
        (x, f, g) = (xn, fnew, gnew);
        if small {
            break;
        }
    }
    LocalMin {
        x,
        value: f,
        evaluations: evals,
    }
}

#[cfg(test)]
mod tests {
    use super::lbfgs_box;

    #[test]
    fn finds_the_rosenbrock_minimum_inside_the_box() {
        // f = (1 − x)² + 100 (y − x²)², minimum 0 at (1, 1), inside [−2, 2]².
        let fg = |x: &[f64]| {
            let (a, b) = (x[0], x[1]);
            let f = (1.0 - a).powi(2) + 100.0 * (b - a * a).powi(2);
            let g = vec![
                -2.0 * (1.0 - a) - 400.0 * a * (b - a * a),
                200.0 * (b - a * a),
            ];
            (f, g)
        };
        let r = lbfgs_box(fg, &[-1.2, 1.0], &[-2.0; 2], &[2.0; 2], 500, 1e-10, 0.0);
        assert!(
            (r.x[0] - 1.0).abs() < 1e-5 && (r.x[1] - 1.0).abs() < 1e-5,
            "{r:?}"
        );
        assert!(r.value < 1e-10, "{r:?}");
    }

    #[test]
    fn stops_on_an_active_bound_with_the_constrained_minimum() {
        // f = (x − 0.3)² + 10 (y + 0.2)² on [−2, 2] × [0, 2]: the bound y ≥ 0 is active, the
        // constrained minimum is (0.3, 0) with f = 10 · 0.2² = 0.4.
        let fg = |x: &[f64]| {
            let f = (x[0] - 0.3).powi(2) + 10.0 * (x[1] + 0.2).powi(2);
            (f, vec![2.0 * (x[0] - 0.3), 20.0 * (x[1] + 0.2)])
        };
        let r = lbfgs_box(fg, &[1.0, 1.0], &[-2.0, 0.0], &[2.0, 2.0], 200, 1e-12, 0.0);
        assert!((r.x[0] - 0.3).abs() < 1e-6, "{r:?}");
        assert_eq!(r.x[1], 0.0, "{r:?}");
        assert!((r.value - 0.4).abs() < 1e-10, "{r:?}");
        assert!(r.evaluations < 200, "{r:?}");
    }

    #[test]
    fn a_non_finite_start_is_reported_as_infinite() {
        let fg = |_: &[f64]| (f64::NAN, vec![0.0]);
        let r = lbfgs_box(fg, &[0.0], &[-1.0], &[1.0], 10, 1e-8, 0.0);
        assert_eq!((r.value, r.evaluations), (f64::INFINITY, 1));
    }
}
