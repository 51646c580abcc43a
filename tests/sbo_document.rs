//! The Kriging loop's document fields (`sbo.stop_ei_fraction`, `sbo.correlation`, `sbo.nugget`,
//! the deprecated `sbo.tolerance_db`): accepted values reach the loop, bad ones are typed
//! errors naming the field (docs/formats.md, "Optimisation").

use rattlelab::optim::gearbox::{run_comparison, AlgorithmResult, OptimizeFile};
use rattlelab::optim::SboOptions;
use rattlelab::scenario::parse_file;
use rattlelab::surrogate::{Correlation, Nugget};
use serde_json::{json, Value};

fn doc(sbo: Value) -> Value {
    json!({
        "gearbox": "table2-gearbox",
        "variables": [
            {"parameter": "stages[3].mass", "lower": 0.1, "upper": 0.4},
            {"parameter": "stages[4].mass", "lower": 0.1, "upper": 0.4}
        ],
        "algorithms": ["sbo"],
        "budget": 14,
        "seed": 3,
        "run": {"transient_periods": 30, "record_periods": 10},
        "sbo": sbo
    })
}

fn options(sbo: Value) -> Result<SboOptions, rattlelab::error::ParamError> {
    let file: OptimizeFile = parse_file(&doc(sbo).to_string())?;
    file.validate()?;
    SboOptions::from_file(&file.sbo)
}

#[test]
fn accepted_values_are_read() {
    let o = options(json!({})).unwrap();
    assert_eq!(o, SboOptions::default());
    let o =
        options(json!({"stop_ei_fraction": 0, "correlation": "matern32", "nugget": 1e-6})).unwrap();
    assert_eq!(o.stop_ei_fraction, 0.0);
    assert_eq!(o.correlation, Correlation::Matern32);
    assert_eq!(o.nugget, Nugget::Fixed(1e-6));
    let o = options(json!({"correlation": "matern52", "nugget": "estimated"})).unwrap();
    assert_eq!(o.correlation, Correlation::Matern52);
    assert!(matches!(o.nugget, Nugget::Estimated { lower, upper } if lower > 0.0 && upper <= 1.0));
    // The deprecated tolerance is still accepted (and ignored).
    assert!(options(json!({"tolerance_db": 0.01})).is_ok());
}

#[test]
fn bad_values_name_the_field() {
    for (sbo, field) in [
        (json!({"stop_ei_fraction": -0.1}), "sbo.stop_ei_fraction"),
        (json!({"stop_ei_fraction": 2}), "sbo.stop_ei_fraction"),
        (json!({"correlation": "exponential"}), "sbo.correlation"),
        (json!({"nugget": -1e-9}), "sbo.nugget"),
        (json!({"nugget": 0.5}), "sbo.nugget"),
        (json!({"nugget": "guess"}), "sbo.nugget"),
    ] {
        let e = options(sbo.clone()).unwrap_err();
        assert_eq!(e.field(), field, "{sbo}: {e}");
    }
}

#[test]
fn the_loop_reports_its_fitted_model_per_step() {
    // Fraction 0: only the budget stops it, so initial points + steps = the budget; each step
    // reports a length scale per variable, the nugget, the LOO error and the EI.
    let file: OptimizeFile =
        parse_file(&doc(json!({"stop_ei_fraction": 0, "correlation": "matern52"})).to_string())
            .unwrap();
    let r = run_comparison(&file.validate().unwrap(), &mut |_, _| true).unwrap();
    let AlgorithmResult::Done(run) = &r.runs[0] else {
        panic!("{:?}", r.runs[0]);
    };
    let steps = run.sbo_steps.as_ref().unwrap();
    let initial = run.sbo_initial.as_ref().unwrap().len();
    assert_eq!(steps.len() + initial, 14);
    for s in steps {
        assert_eq!(s.length_scales.len(), 2);
        assert!(s.nugget > 0.0 && s.loo_rmse.is_finite() && s.expected_improvement >= 0.0);
    }
    let v = serde_json::to_value(run).unwrap();
    assert!(v["sbo_steps"][0]["length_scales"].is_array(), "{v}");
    // The last model and the threshold: fraction 0, so the threshold is 0.
    assert_eq!(v["sbo_fit"]["threshold"], 0.0, "{v}");
    assert!(
        v["sbo_fit"]["loo_rmse"]
            .as_f64()
            .is_some_and(f64::is_finite),
        "{v}"
    );
}
