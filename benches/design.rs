//! Low-noise design benchmarks (issue "Low-noise design"), three parts, each writing
//! `target/bench-results/design-*.json` (or under `$BENCH_RESULTS_DIR`); `BENCH_DESIGN=de,gearbox,
//! kriging` (the default: all) picks the parts.
//!
//! - `de` (design-de.json): differential evolution on Rosenbrock-10 (`[−5, 10]^10`) and
//!   Rastrigin-10 (`[−5.12, 5.12]^10`), 10 seeds, a budget of 100,000 evaluations, stopping at
//!   f ≤ 1e-6: the paper's DE/rand/1/bin (population 50, F = 0.5, CR = 0.9) and JADE
//!   (DE/current-to-pbest/1 with archive, p = 0.1, adaptive F and CR with c = 0.1, population
//!   50). Per run: whether f ≤ 1e-6 was reached and the number of the first evaluation at or
//!   below it (counted in the objective, as benches/scipy_de.py counts SciPy's).
//! - `gearbox` (design-gearbox.json): `scenarios/optimize-table2.json` (10 variables, 150 true
//!   evaluations of Y_r, seed 1) with DE, SA, GA and the Kriging loop exactly as
//!   `run_comparison` configures them: the total time of each `run_comparison` (one
//!   algorithm at a time), and the best Y_r after 25, 50, 100 and 150 true evaluations, from a
//!   second run of the same configuration through a problem wrapper that records every true
//!   value (checked to end at `run_comparison`'s best).
//! - `kriging` (design-kriging.json, and kriging-data.json for benches/sklearn_gp.py): our
//!   Kriging (`KrigingParams::new()`, defaults) against egobox-gp (`Kriging::params()`,
//!   defaults: constant mean, squared exponential) on Branin (30 points), Hartmann-6 (60) and
//!   Rosenbrock-10 on `[−2, 2]^10` (100), the same seeded Latin-hypercube training points and
//!   1000 Latin-hypercube test points for all: RMSE on the test points, and the fit time (best of
//!   3 fits, median).

use linfa::dataset::Dataset;
use linfa::traits::Fit;
use rattlelab::optim::functions::{branin, hartmann6, rastrigin, rosenbrock};
use rattlelab::optim::gearbox::{run_comparison, Algorithm, GearboxDesign, OptimizeFile};
use rattlelab::optim::{
    Bounds, DifferentialEvolution, FnProblem, GeneticAlgorithm, Problem, SimulatedAnnealing,
    Stopping, Strategy,
};
use rattlelab::surrogate::{latin_hypercube, scale_to_bounds, KrigingParams};
use serde_json::{json, Value};
use std::cell::{Cell, RefCell};
use std::time::Instant;

const TARGET: f64 = 1e-6;
const BUDGET: usize = 100_000;
const SEEDS: u64 = 10;

fn results_dir() -> String {
    let dir = std::env::var("BENCH_RESULTS_DIR").unwrap_or_else(|_| {
        // The workspace root's target/ (this crate lives in benches/).
        concat!(env!("CARGO_MANIFEST_DIR"), "/../target/bench-results").to_string()
    });
    std::fs::create_dir_all(&dir).expect("results directory can be created");
    dir
}

fn write(name: &str, v: &Value) {
    let path = format!("{}/{name}", results_dir());
    std::fs::write(&path, serde_json::to_string_pretty(v).expect("serialises"))
        .expect("results can be written");
    println!("wrote {path}");
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        f64::NAN
    } else {
        v[v.len() / 2]
    }
}

// ---------------------------------------------------------------------------------------------
// Part `de`.

/// A test function with its name and box `[lo, hi]^10`.
type TestFn = (&'static str, fn(&[f64]) -> f64, f64, f64);

fn de_part() {
    let fns: [TestFn; 2] = [
        ("rosenbrock10", rosenbrock, -5.0, 10.0),
        ("rastrigin10", rastrigin, -5.12, 5.12),
    ];
    let variants: [(&str, DifferentialEvolution); 2] = [
        (
            "de_rand1_paper",
            DifferentialEvolution::new().population(50).f(0.5).cr(0.9),
        ),
        (
            "jade_current_to_pbest1",
            DifferentialEvolution::new()
                .population(50)
                .f(0.5)
                .cr(0.5)
                .strategy(Strategy::CurrentToPBest1 { p: 0.1 })
                .adaptive(Some(0.1)),
        ),
    ];
    let mut out = serde_json::Map::new();
    for (fname, f, lo, hi) in fns {
        for (vname, de) in &variants {
            let mut runs = Vec::new();
            for seed in 0..SEEDS {
                let count = Cell::new(0usize);
                let first_hit = Cell::new(None::<usize>);
                let best = Cell::new(f64::INFINITY);
                let problem = FnProblem::new(
                    Bounds::new(vec![lo; 10], vec![hi; 10]).expect("valid bounds"),
                    |x: &[f64]| {
                        let v = f(x);
                        count.set(count.get() + 1);
                        if v < best.get() {
                            best.set(v);
                        }
                        if v <= TARGET && first_hit.get().is_none() {
                            first_hit.set(Some(count.get()));
                        }
                        v
                    },
                );
                let stop = Stopping {
                    max_evaluations: BUDGET,
                    max_iterations: BUDGET,
                    target: Some(TARGET),
                    ..Stopping::default()
                };
                let t0 = Instant::now();
                let r = de
                    .clone()
                    .stopping(stop)
                    .seed(seed)
                    .minimize(&problem)
                    .expect("DE runs");
                let secs = t0.elapsed().as_secs_f64();
                runs.push(json!({
                    "seed": seed,
                    "success": first_hit.get().is_some(),
                    "evaluations_to_target": first_hit.get(),
                    "evaluations": r.evaluations,
                    "best_f": best.get(),
                    "seconds": secs,
                }));
            }
            let hits: Vec<f64> = runs
                .iter()
                .filter_map(|r| r["evaluations_to_target"].as_f64())
                .collect();
            println!(
                "DE {fname} {vname}: {}/{SEEDS} reached {TARGET:e}, median evaluations to it {}",
                hits.len(),
                median(hits.clone())
            );
            out.insert(
                format!("{fname}/{vname}"),
                json!({
                    "successes": hits.len(),
                    "seeds": SEEDS,
                    "median_evaluations_to_target": if hits.is_empty() { Value::Null } else { json!(median(hits.clone())) },
                    "max_evaluations_to_target": hits.iter().copied().fold(None::<f64>, |m, h| Some(m.map_or(h, |m| m.max(h)))),
                    "runs": runs,
                }),
            );
        }
    }
    out.insert(
        "settings".into(),
        json!({ "budget": BUDGET, "target": TARGET, "dim": 10 }),
    );
    write("design-de.json", &Value::Object(out));
}

// ---------------------------------------------------------------------------------------------
// Part `gearbox`.

/// The gearbox problem, recording every true value in order.
struct Recording<'a> {
    inner: GearboxDesign<'a>,
    values: RefCell<Vec<f64>>,
}

impl Problem for Recording<'_> {
    fn bounds(&self) -> &Bounds {
        self.inner.bounds()
    }
    fn objective(&self, x: &[f64]) -> rattlelab::Result<f64> {
        let v = self.inner.objective(x)?;
        self.values.borrow_mut().push(v);
        Ok(v)
    }
    fn constraints(&self, x: &[f64]) -> rattlelab::Result<Vec<f64>> {
        self.inner.constraints(x)
    }
}

fn gearbox_part() {
    let text = include_str!("../scenarios/optimize-table2.json");
    let checkpoints = [25usize, 50, 100, 150];
    let mut out = serde_json::Map::new();
    let mut initial_db = f64::NAN;
    for alg in ["de", "sa", "ga", "sbo"] {
        let mut file: OptimizeFile = serde_json::from_str(text).expect("the document parses");
        file.algorithms = Some(vec![alg.to_string()]);
        let opt = file.validate().expect("the document validates");
        let t0 = Instant::now();
        let r = run_comparison(&opt, &mut |_, _| true).expect("the optimisation runs");
        let total_s = t0.elapsed().as_secs_f64();
        initial_db = r.initial.worst_db;
        let run = r.runs[0].run().expect("the algorithm does not fail");

        // The same configuration as run_comparison (src/optim/settings.rs), through the
        // recording wrapper.
        let problem = Recording {
            inner: GearboxDesign::new(&opt),
            values: RefCell::new(Vec::new()),
        };
        let d = opt.variables().len();
        let stop = Stopping {
            max_evaluations: opt.budget(),
            max_iterations: opt.budget(),
            ..Stopping::default()
        };
        let pop = (4 * d).clamp(8, 20).min(opt.budget() / 4).max(4);
        let best_x = match run.algorithm {
            Algorithm::De => {
                DifferentialEvolution::new()
                    .population(pop)
                    .stopping(stop)
                    .seed(opt.seed())
                    .minimize(&problem)
                    .expect("DE runs")
                    .best
                    .x
            }
            Algorithm::Sa => {
                SimulatedAnnealing::new()
                    .stopping(stop)
                    .seed(opt.seed())
                    .minimize(&problem)
                    .expect("SA runs")
                    .best
                    .x
            }
            Algorithm::Ga => {
                GeneticAlgorithm::new()
                    .population(pop)
                    .stopping(stop)
                    .seed(opt.seed())
                    .minimize(&problem)
                    .expect("GA runs")
                    .best
                    .x
            }
            Algorithm::Sbo => {
                opt.settings()
                    .sbo
                    .minimize(&problem)
                    .expect("the surrogate loop runs")
                    .best
                    .x
            }
        };
        assert_eq!(
            best_x, run.best.x,
            "{alg}: the recorded run reproduces run_comparison"
        );
        let values = problem.values.into_inner();
        let best_after: Vec<Value> = checkpoints
            .iter()
            .map(|&n| {
                let b = values.iter().take(n).copied().fold(f64::INFINITY, f64::min);
                if n <= values.len() {
                    json!(b)
                } else {
                    Value::Null
                }
            })
            .collect();
        println!(
            "gearbox {alg}: {} evaluations in {total_s:.1} s ({:?}); best Y_r after {checkpoints:?}: \
             {best_after:?}",
            run.evaluations, run.termination
        );
        out.insert(
            alg.into(),
            json!({
                "evaluations": run.evaluations,
                "termination": format!("{:?}", run.termination),
                "total_s": total_s,
                "best_db": run.best.worst_db,
                "best_after": best_after,
                "values": values,
            }),
        );
    }
    out.insert("initial_db".into(), json!(initial_db));
    out.insert("checkpoints".into(), json!(checkpoints));
    write("design-gearbox.json", &Value::Object(out));
}

// ---------------------------------------------------------------------------------------------
// Part `kriging`.

fn rosenbrock_box(x: &[f64]) -> f64 {
    rosenbrock(x)
}

struct Case {
    name: &'static str,
    f: fn(&[f64]) -> f64,
    lower: Vec<f64>,
    upper: Vec<f64>,
    n_train: usize,
}

fn kriging_part() {
    let cases = [
        Case {
            name: "branin",
            f: branin,
            lower: vec![-5.0, 0.0],
            upper: vec![10.0, 15.0],
            n_train: 30,
        },
        Case {
            name: "hartmann6",
            f: hartmann6,
            lower: vec![0.0; 6],
            upper: vec![1.0; 6],
            n_train: 60,
        },
        Case {
            name: "rosenbrock10",
            f: rosenbrock_box,
            lower: vec![-2.0; 10],
            upper: vec![2.0; 10],
            n_train: 100,
        },
    ];
    let mut data = Vec::new();
    let mut out = serde_json::Map::new();
    for (k, c) in cases.iter().enumerate() {
        let d = c.lower.len();
        let xt = scale_to_bounds(
            &latin_hypercube(c.n_train, d, 100 + k as u64),
            &c.lower,
            &c.upper,
        );
        let yt: Vec<f64> = xt.iter().map(|x| (c.f)(x)).collect();
        let xv = scale_to_bounds(
            &latin_hypercube(1000, d, 200 + k as u64),
            &c.lower,
            &c.upper,
        );
        let yv: Vec<f64> = xv.iter().map(|x| (c.f)(x)).collect();
        let mean_v = yv.iter().sum::<f64>() / yv.len() as f64;
        let std_v = (yv.iter().map(|y| (y - mean_v).powi(2)).sum::<f64>() / yv.len() as f64).sqrt();
        let rmse = |pred: &[f64]| -> f64 {
            (pred
                .iter()
                .zip(&yv)
                .map(|(p, y)| (p - y).powi(2))
                .sum::<f64>()
                / yv.len() as f64)
                .sqrt()
        };

        // Ours.
        let mut times = Vec::new();
        let mut model = None;
        for _ in 0..3 {
            let t0 = Instant::now();
            let m = KrigingParams::new()
                .fit(&xt, &yt)
                .expect("our Kriging fits");
            times.push(t0.elapsed().as_secs_f64());
            model = Some(m);
        }
        let model = model.expect("fitted");
        let pred: Vec<f64> = xv
            .iter()
            .map(|x| model.predict_mean(x).expect("predicts"))
            .collect();
        let ours = json!({
            "rmse": rmse(&pred),
            "fit_s": times.iter().copied().fold(f64::INFINITY, f64::min),
            "fit_median_s": median(times.clone()),
            "length_scales": model.length_scales(),
        });

        // egobox-gp.
        let xa = ndarray::Array2::from_shape_vec((c.n_train, d), xt.concat()).expect("shape");
        let ya = ndarray::Array1::from_vec(yt.clone());
        let xva = ndarray::Array2::from_shape_vec((1000, d), xv.concat()).expect("shape");
        let dataset = Dataset::new(xa, ya);
        let mut times = Vec::new();
        let mut gp = None;
        for _ in 0..3 {
            let t0 = Instant::now();
            let m = egobox_gp::Kriging::params()
                .fit(&dataset)
                .expect("egobox-gp fits");
            times.push(t0.elapsed().as_secs_f64());
            gp = Some(m);
        }
        let gp = gp.expect("fitted");
        let pred_e = gp.predict(&xva).expect("egobox-gp predicts").to_vec();
        let ego = json!({
            "rmse": rmse(&pred_e),
            "fit_s": times.iter().copied().fold(f64::INFINITY, f64::min),
            "fit_median_s": median(times.clone()),
        });
        println!(
            "kriging {} ({d}D, {} points): ours RMSE {:.4e} fit {:.3} s; egobox-gp RMSE {:.4e} fit \
             {:.3} s; test std {std_v:.4e}",
            c.name,
            c.n_train,
            ours["rmse"].as_f64().unwrap_or(f64::NAN),
            ours["fit_s"].as_f64().unwrap_or(f64::NAN),
            ego["rmse"].as_f64().unwrap_or(f64::NAN),
            ego["fit_s"].as_f64().unwrap_or(f64::NAN),
        );
        out.insert(
            c.name.into(),
            json!({ "dim": d, "n_train": c.n_train, "n_test": 1000, "test_std": std_v,
                    "ours": ours, "egobox_gp": ego }),
        );
        data.push(json!({
            "name": c.name, "lower": c.lower, "upper": c.upper,
            "x_train": xt, "y_train": yt, "x_test": xv, "y_test": yv,
        }));
    }
    write("kriging-data.json", &Value::Array(data));
    write("design-kriging.json", &Value::Object(out));
}

fn main() {
    // `cargo bench` passes `--bench`; there are no other arguments.
    let parts = std::env::var("BENCH_DESIGN").unwrap_or_else(|_| "de,gearbox,kriging".into());
    for part in parts.split(',') {
        match part.trim() {
            "de" => de_part(),
            "gearbox" => gearbox_part(),
            "kriging" => kriging_part(),
            "" => {}
            other => panic!("BENCH_DESIGN: unknown part {other} (de, gearbox, kriging)"),
        }
    }
}
