//! The Sobol estimator (src/surrogate/sobol.rs) against analytic indices: the Ishigami function
//! and an additive linear function, and the coverage of its bootstrap intervals over seeds.

use rattlelab::surrogate::sobol::{
    sobol_group_indices, sobol_indices, SobolIndices, SobolSettings,
};
use std::f64::consts::PI;

const A: f64 = 7.0;
const B: f64 = 0.1;

/// Ishigami–Homma: `sin x1 + a sin² x2 + b x3⁴ sin x1`, x_i uniform on [−π, π].
fn ishigami(x: &[f64]) -> f64 {
    x[0].sin() + A * x[1].sin().powi(2) + B * x[2].powi(4) * x[0].sin()
}

/// The analytic first-order and total indices of Ishigami from its closed-form partial
/// variances (Ishigami & Homma 1990; Sobol' & Levitan 1999):
/// `V1 = ½ (1 + b π⁴/5)²`, `V2 = a²/8`, `V3 = 0`, `V13 = b² π⁸ (1/18 − 1/50)`, the others 0,
/// `V = V1 + V2 + V13 = ½ + a²/8 + b π⁴/5 + b² π⁸/18`.
fn ishigami_truth() -> ([f64; 3], [f64; 3]) {
    let v1 = 0.5 * (1.0 + B * PI.powi(4) / 5.0).powi(2);
    let v2 = A * A / 8.0;
    let v13 = B * B * PI.powi(8) * (1.0 / 18.0 - 1.0 / 50.0);
    let v = 0.5 + A * A / 8.0 + B * PI.powi(4) / 5.0 + B * B * PI.powi(8) / 18.0;
    assert!(
        (v1 + v2 + v13 - v).abs() < 1e-12 * v,
        "the partial variances sum to V"
    );
    ([v1 / v, v2 / v, 0.0], [(v1 + v13) / v, v2 / v, v13 / v])
}

fn run(f: impl FnMut(&[f64]) -> f64, lo: &[f64], hi: &[f64], s: SobolSettings) -> SobolIndices {
    sobol_indices(f, lo, hi, &s, &mut |_, _| true).expect("estimate")
}

#[test]
fn analytic_ishigami_indices_are_the_published_ones() {
    // The closed form above gives the values the literature quotes to four digits.
    let (s1, st) = ishigami_truth();
    for (got, want) in s1.iter().zip([0.3139, 0.4424, 0.0]) {
        assert!((got - want).abs() < 5e-5, "{got} vs {want}");
    }
    for (got, want) in st.iter().zip([0.5576, 0.4424, 0.2437]) {
        assert!((got - want).abs() < 5e-5, "{got} vs {want}");
    }
}

#[test]
fn ishigami_indices_are_estimated_within_their_monte_carlo_error() {
    let (s1, st) = ishigami_truth();
    let settings = SobolSettings {
        samples: 16384,
        bootstrap: 100,
        seed: 3,
        level: 0.95,
    };
    let r = run(ishigami, &[-PI; 3], &[PI; 3], settings);
    assert_eq!(r.evaluations, 16384 * 5);
    // V = 13.84…: the estimator's variance is the mean of 2N values.
    let v = 0.5 + A * A / 8.0 + B * PI.powi(4) / 5.0 + B * B * PI.powi(8) / 18.0;
    assert!((r.variance - v).abs() < 0.05 * v, "V {} vs {v}", r.variance);
    // Standard errors at N = 16384 are about 0.01 (Saltelli 2010, fig. 1); 0.03 is three of them.
    for i in 0..3 {
        assert!(
            (r.first_order[i].value - s1[i]).abs() < 0.03,
            "S{} = {:?}, truth {}",
            i + 1,
            r.first_order[i],
            s1[i]
        );
        assert!(
            (r.total[i].value - st[i]).abs() < 0.03,
            "ST{} = {:?}, truth {}",
            i + 1,
            r.total[i],
            st[i]
        );
        assert!(r.first_order[i].low <= r.first_order[i].value);
        assert!(r.first_order[i].value <= r.first_order[i].high);
        assert!(r.total[i].low <= r.total[i].value && r.total[i].value <= r.total[i].high);
    }
    // x3 acts only through its interaction with x1: no first-order share, a clear total one.
    assert!(r.total[2].value - r.first_order[2].value > 0.15);
}

#[test]
fn an_additive_linear_function_has_equal_first_order_and_total_indices() {
    // f = Σ a_i x_i, x_i uniform on [l_i, u_i]: Var = Σ a_i² (u_i − l_i)²/12, and
    // S_i = ST_i = a_i² σ_i² / Σ a_j² σ_j² (no interactions: Σ S_i = 1).
    let a: [f64; 4] = [1.0, -2.0, 0.5, 4.0];
    let lo: [f64; 4] = [0.0, 1.0, -3.0, 0.0];
    let hi: [f64; 4] = [1.0, 2.0, 3.0, 0.25];
    let var: Vec<f64> = (0..4)
        .map(|i| a[i] * a[i] * (hi[i] - lo[i]).powi(2) / 12.0)
        .collect();
    let sum: f64 = var.iter().sum();
    let r = run(
        |x| x.iter().zip(&a).map(|(x, a)| a * x).sum(),
        &lo,
        &hi,
        SobolSettings {
            samples: 8192,
            bootstrap: 100,
            seed: 11,
            level: 0.95,
        },
    );
    assert!((r.variance - sum).abs() < 0.05 * sum);
    for (i, v) in var.iter().enumerate() {
        let truth = v / sum;
        assert!((r.first_order[i].value - truth).abs() < 0.03, "S{i}");
        assert!((r.total[i].value - truth).abs() < 0.03, "ST{i}");
    }
    let s_sum: f64 = r.first_order.iter().map(|s| s.value).sum();
    assert!((s_sum - 1.0).abs() < 0.05, "Σ S_i = {s_sum}");
}

#[test]
fn an_input_the_function_ignores_has_a_zero_total_index_exactly() {
    // Jansen's estimator averages (f(A) − f(A_B^(i)))², which is exactly 0 when f ignores x_i.
    let r = run(
        |x| x[0] * x[0] + x[1],
        &[0.0; 3],
        &[1.0; 3],
        SobolSettings {
            samples: 512,
            bootstrap: 50,
            seed: 5,
            level: 0.9,
        },
    );
    assert_eq!(r.total[2].value, 0.0);
    assert_eq!((r.total[2].low, r.total[2].high), (0.0, 0.0));
}

#[test]
fn group_indices_follow_the_partial_variances() {
    // Ishigami's group {x1, x3}: S_13 = (V1 + V3 + V13) / V = ST_1 (x3 adds only through x1), and
    // ST_13 = 1 − S_2 (the rest is x2's, which has no interaction). The group {x2} alone is
    // the single index of x2, bit for bit.
    let (s1, st) = ishigami_truth();
    let settings = SobolSettings {
        samples: 16384,
        bootstrap: 50,
        seed: 8,
        level: 0.95,
    };
    let groups = vec![vec![0, 2], vec![1]];
    let g = sobol_group_indices(
        ishigami,
        &[-PI; 3],
        &[PI; 3],
        &groups,
        &settings,
        &mut |_, _| true,
    )
    .expect("estimate");
    assert_eq!(g.evaluations, 16384 * 4);
    assert!(
        (g.first_order[0].value - st[0]).abs() < 0.03,
        "{:?}",
        g.first_order[0]
    );
    assert!(
        (g.total[0].value - (1.0 - s1[1])).abs() < 0.03,
        "{:?}",
        g.total[0]
    );
    let single = run(ishigami, &[-PI; 3], &[PI; 3], settings);
    assert!((g.first_order[1].value - s1[1]).abs() < 0.03);
    // The same A and B: the group of x2 alone and x2's own index differ only by the bootstrap's
    // draws, not in the estimate.
    assert_eq!(g.first_order[1].value, single.first_order[1].value);
    assert_eq!(g.total[1].value, single.total[1].value);
    assert!(sobol_group_indices(
        ishigami,
        &[-PI; 3],
        &[PI; 3],
        &[vec![3]],
        &settings,
        &mut |_, _| true
    )
    .is_err());
}

#[test]
fn a_constant_offset_changes_no_index() {
    // The indices are ratios of variances, which a constant added to f leaves alone; Y_r is
    // such a case (77 dB with a spread of tenths of a dB). The estimates at the same seed may
    // differ only by rounding.
    let s = SobolSettings {
        samples: 4096,
        bootstrap: 0,
        seed: 4,
        level: 0.95,
    };
    let a = run(ishigami, &[-PI; 3], &[PI; 3], s);
    let b = run(|x| 1.0e3 + ishigami(x), &[-PI; 3], &[PI; 3], s);
    for i in 0..3 {
        assert!((a.first_order[i].value - b.first_order[i].value).abs() < 1e-9);
        assert!((a.total[i].value - b.total[i].value).abs() < 1e-9);
    }
}

#[test]
fn the_same_seed_gives_the_same_indices() {
    let s = SobolSettings {
        samples: 256,
        bootstrap: 20,
        seed: 9,
        level: 0.95,
    };
    let a = run(ishigami, &[-PI; 3], &[PI; 3], s);
    let b = run(ishigami, &[-PI; 3], &[PI; 3], s);
    assert_eq!(a, b);
}

#[test]
fn bootstrap_intervals_cover_the_truth_in_most_seeds() {
    // 95 % percentile intervals over 10 seeds at N = 2048: each of the six Ishigami indices is
    // covered in at least 7 of 10 seeds (P(≤ 6 of 10) ≈ 1e-3 at a true coverage of 95 %), and
    // at least 85 % of all 60 intervals cover their index.
    let (s1, st) = ishigami_truth();
    let mut covered = [0usize; 6];
    for seed in 0..10 {
        let r = run(
            ishigami,
            &[-PI; 3],
            &[PI; 3],
            SobolSettings {
                samples: 2048,
                bootstrap: 200,
                seed: 100 + seed,
                level: 0.95,
            },
        );
        for i in 0..3 {
            let (f, t) = (r.first_order[i], r.total[i]);
            covered[i] += usize::from(f.low <= s1[i] && s1[i] <= f.high);
            covered[3 + i] += usize::from(t.low <= st[i] && st[i] <= t.high);
        }
    }
    for (k, c) in covered.iter().enumerate() {
        assert!(
            *c >= 7,
            "index {k}: covered in {c} of 10 seeds ({covered:?})"
        );
    }
    assert!(covered.iter().sum::<usize>() >= 51, "{covered:?}");
}
