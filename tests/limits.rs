//! The edges of the documents (issue 11): a defaulted chatter speed stays a default in sweeps,
//! maps and gearboxes; a chatter speed of 0 that could never finish is refused; every run and
//! every job is estimated before it starts and refused over its documented limit, naming the
//! field; extreme but finite inputs that used to hang are refused; the messages name what was
//! given once.

use rattlelab::analysis::sweep::{map_cell, sweep_point, MapFile, SweepFile};
use rattlelab::doc::limits::{estimate_json, limits, Work, MAX_JOB_WORK, MAX_ORDER, MAX_WORK};
use rattlelab::doc::presets::{lookup, preset, GEARBOX_PRESETS, OPTIMIZE_PRESETS, SWEEP_PRESETS};
use rattlelab::doc::scenario::ScenarioFile;
use rattlelab::error::ParamError;
use rattlelab::model::gearbox::Gearbox;
use rattlelab::optim::gearbox::OptimizeFile;
use rattlelab::{simulate, Scenario};
use serde_json::{json, Value};

fn doc(text: &str) -> Value {
    serde_json::from_str(text).unwrap()
}

fn table1() -> Value {
    doc(preset("table1").unwrap())
}

fn scenario(v: &Value) -> Result<Scenario, ParamError> {
    Scenario::from_json(&v.to_string())
}

/// The recorded impacts (per period) and intensities of a scenario run on its own.
fn simulated(v: &Value) -> (f64, Vec<f64>) {
    let sim = simulate(&scenario(v).unwrap()).unwrap();
    let i = sim.impacts.iter().map(|i| i.intensity).collect();
    (sim.summary.impacts_per_period, i)
}

#[test]
fn a_sweep_point_is_the_scenario_of_its_value_run_on_its_own() {
    // docs/model.md, chatter and sticking: a defaulted chatter speed is recomputed from each
    // value's own H; the case was H = 10 in the sweep-amplitude preset.
    let sweep = doc(lookup(SWEEP_PRESETS, "sweep-amplitude").unwrap());
    let sw: SweepFile = serde_json::from_value(sweep.clone()).unwrap();
    let sw = sw.validate().unwrap();
    let last = sw.values().len() - 1;
    assert_eq!(sw.values()[last], 10.0);
    for index in [0, 5, last] {
        let point = sweep_point(&sw, index).unwrap();
        let mut s = sweep["scenario"].clone();
        s["excitation"]["harmonics"][0]["amplitude"] = json!(point.value);
        let (per_period, intensity) = simulated(&s);
        assert_eq!(
            point.motion.impacts_per_period, per_period,
            "H = {}",
            point.value
        );
        assert_eq!(point.intensity, intensity, "H = {}", point.value);
    }
}

#[test]
fn a_map_over_the_driver_radius_recomputes_the_default_in_every_cell() {
    let map = json!({
        "scenario": "table1",
        "x": { "parameter": "driver_radius", "from": 0.01, "to": 0.03, "steps": 3 },
        "y": { "parameter": "harmonics[0].amplitude", "from": 4.0, "to": 12.0, "steps": 2 },
        "run": { "transient_periods": 20, "record_periods": 20 }
    });
    let m: MapFile = serde_json::from_value(map).unwrap();
    let m = m.validate().unwrap();
    for index in 0..6 {
        let cell = map_cell(&m, index).unwrap();
        let mut s = table1();
        s["pair"]["driver_radius"] = json!(cell.x);
        s["excitation"]["harmonics"][0]["amplitude"] = json!(cell.y);
        s["run"] = json!({ "transient_periods": 20, "record_periods": 20 });
        let (per_period, _) = simulated(&s);
        assert_eq!(cell.motion.impacts_per_period, per_period, "cell {index}");
    }
}

#[test]
fn the_normalised_form_keeps_a_default_absent_and_a_given_value() {
    let s = scenario(&table1()).unwrap();
    assert!(!s.run().chatter_speed_given);
    let file = s.to_file();
    assert_eq!(file.run.chatter_speed, None);
    // The default itself is 1e-3 · R_d · Σ H (docs/formats.md), and round-trips as a default.
    let rd = s.pair().driver_radius();
    let h: f64 = s.excitation().harmonics().iter().map(|h| h.amplitude).sum();
    assert_eq!(s.run().chatter_speed, 1e-3 * rd * h);
    let back = file.validate().unwrap();
    assert_eq!(back, s);
    let mut given = table1();
    given["run"]["chatter_speed"] = json!(2e-4);
    let s = scenario(&given).unwrap();
    assert!(s.run().chatter_speed_given);
    assert_eq!(s.to_file().run.chatter_speed, Some(2e-4));
    // A given value stays fixed when the sweep changes H.
    let t = rattlelab::doc::parameter::Parameter::Amplitude(0)
        .set(&s, 3.0)
        .unwrap();
    assert_eq!(t.run().chatter_speed, 2e-4);
}

#[test]
fn a_gearbox_idler_without_a_chatter_speed_gets_its_own_default() {
    let g = Gearbox::from_json(lookup(GEARBOX_PRESETS, "table2-gearbox").unwrap()).unwrap();
    assert!(!g.run().chatter_speed_given);
    let s = g.idler_scenario(2, 3);
    let rd = s.pair().driver_radius();
    let h: f64 = s.excitation().harmonics().iter().map(|h| h.amplitude).sum();
    assert_eq!(s.run().chatter_speed, 1e-3 * rd * h);
    // Its normalised scenario leaves the default absent, so it validates back to itself.
    let file: ScenarioFile = s.to_file();
    assert_eq!(file.run.chatter_speed, None);
    assert_eq!(file.validate().unwrap(), s);
}

#[test]
fn a_zero_chatter_speed_is_refused_where_the_chatter_would_never_end() {
    let mut v = table1();
    v["run"]["chatter_speed"] = json!(0.0);
    let e = scenario(&v).unwrap_err();
    assert_eq!(e.field(), "run.chatter_speed");
    let d = e.detail();
    assert_eq!(
        (d.lower, d.lower_inclusive, d.unit),
        (Some(0.0), false, "m/s")
    );
    let text = e.to_string();
    assert!(text.contains("greater than 0 m/s"), "{text}");
    assert!(text.contains("geometric"), "{text}");
    // r = 0: the first rebound is 0, which sticks at once; r = 1: the rebounds do not shrink.
    // Both runs end.
    for r in [0.0, 1.0] {
        v["pair"]["restitution"] = json!(r);
        v["run"]["record_periods"] = json!(20);
        v["run"]["transient_periods"] = json!(20);
        let sim = simulate(&scenario(&v).unwrap());
        assert!(sim.is_ok(), "r = {r}: {sim:?}");
    }
    // A gearbox names the stage whose restitution makes it so.
    let mut g = doc(lookup(GEARBOX_PRESETS, "table2-gearbox").unwrap());
    g["run"]["chatter_speed"] = json!(0.0);
    let e = Gearbox::from_json(&g.to_string()).unwrap_err();
    assert_eq!(e.field(), "run.chatter_speed");
    assert!(e.to_string().contains("stages[0].restitution"), "{e}");
}

#[test]
fn inputs_that_used_to_hang_are_refused_by_name() {
    // excitation.period = 1e-300 s and an order of 1 000 000 (issue 11, item 2).
    let mut v = table1();
    v["excitation"]["period"] = json!(1e-300);
    let e = scenario(&v).unwrap_err();
    assert_eq!(e.field(), "excitation.period");
    assert_eq!(e.detail().lower, Some(rattlelab::doc::limits::MIN_PERIOD));
    let mut v = table1();
    v["excitation"]["harmonics"][0]["order"] = json!(1_000_000);
    let e = scenario(&v).unwrap_err();
    assert_eq!(e.field(), "excitation.harmonics[0].order");
    assert_eq!(e.detail().upper, Some(f64::from(MAX_ORDER)));
    // A finite amplitude so large that the drive's bounds overflow.
    let mut v = table1();
    v["excitation"]["harmonics"][0]["amplitude"] = json!(1e306);
    let e = scenario(&v).unwrap_err();
    assert_eq!(e.field(), "excitation.harmonics[0].amplitude");
    assert!(e.detail().upper.unwrap() < 1e306);
}

#[test]
fn a_run_over_the_work_limit_names_the_periods_with_the_most_that_fit() {
    // Order 100 000 over the default 300 periods: 2e5 segments a period, 6e7 > MAX_WORK.
    let mut v = table1();
    v["excitation"]["harmonics"][0]["order"] = json!(MAX_ORDER);
    v["run"] = json!({ "transient_periods": 200, "record_periods": 100 });
    let est = estimate_json(&v.to_string()).unwrap();
    assert!(!est.fits && est.work > est.limit && est.limit == MAX_WORK);
    assert_eq!(est.segments_per_period, 2 * u64::from(MAX_ORDER));
    let e = scenario(&v).unwrap_err();
    assert_eq!(e.field(), "run.transient_periods");
    let upper = e.detail().upper.unwrap() as u64;
    // The bound is exact: the largest transient that fits with 100 recorded periods.
    let excitation = scenario(&table1_with_order(MAX_ORDER, 1)).unwrap();
    let fits = |t: u64| Work::of(excitation.excitation(), t + 100).work <= MAX_WORK;
    assert!(fits(upper) && !fits(upper + 1), "upper {upper}");
    v["run"]["transient_periods"] = json!(upper);
    assert!(scenario(&v).is_ok());
    assert!(estimate_json(&v.to_string()).unwrap().fits);
}

fn table1_with_order(order: u32, periods: u32) -> Value {
    let mut v = table1();
    v["excitation"]["harmonics"][0]["order"] = json!(order);
    v["run"] = json!({ "transient_periods": 0, "record_periods": periods });
    v
}

#[test]
fn jobs_over_the_job_limit_name_steps_cells_and_budget() {
    // A map of 250 000 cells (the cell limit) of runs of 5000 periods: 2.5e9 > MAX_JOB_WORK.
    let map = json!({
        "scenario": "table1",
        "x": { "parameter": "backlash", "from": 1e-4, "to": 3e-4, "steps": 500 },
        "y": { "parameter": "mass", "from": 0.1, "to": 1.0, "steps": 500 },
        "run": { "transient_periods": 4000, "record_periods": 1000 }
    });
    let m: MapFile = serde_json::from_value(map.clone()).unwrap();
    let e = m.validate().unwrap_err();
    assert_eq!(e.field(), "y.steps");
    let upper = e.detail().upper.unwrap();
    let per_run = Work::of(scenario(&table1()).unwrap().excitation(), 5000).work;
    assert!(500.0 * upper * per_run as f64 <= MAX_JOB_WORK as f64);
    assert!(500.0 * (upper + 1.0) * per_run as f64 > MAX_JOB_WORK as f64);
    // The same sweep both ways counts twice.
    let sweep = json!({
        "scenario": "table1", "parameter": "backlash", "from": 1e-4, "to": 3e-4,
        "steps": 10000, "direction": "both",
        "run": { "transient_periods": 40000, "record_periods": 10000 }
    });
    let s: SweepFile = serde_json::from_value(sweep).unwrap();
    let e = s.validate().unwrap_err();
    assert_eq!(e.field(), "steps");
    // The shipped optimisation fits; its largest budget does not.
    let opt = doc(lookup(OPTIMIZE_PRESETS, "optimize-table2").unwrap());
    let f: OptimizeFile = serde_json::from_value(opt.clone()).unwrap();
    assert!(f.validate().is_ok());
    let mut big = opt;
    big["budget"] = json!(100_000);
    let f: OptimizeFile = serde_json::from_value(big).unwrap();
    assert_eq!(f.validate().unwrap_err().field(), "budget");
}

#[test]
fn every_shipped_document_fits_its_limits() {
    for (name, text) in rattlelab::doc::presets::PRESETS {
        let est = estimate_json(text).unwrap();
        assert!(est.fits, "{name}: {est:?}");
    }
    for (name, text) in SWEEP_PRESETS {
        let f: SweepFile = rattlelab::doc::parse_file(text).unwrap();
        assert!(f.validate().is_ok(), "{name}");
    }
    let keys: Vec<_> = limits().iter().map(|l| l.key).collect();
    for k in [
        "max_work",
        "max_job_work",
        "max_order",
        "min_period",
        "max_period",
    ] {
        assert!(keys.contains(&k), "{k}");
    }
}

#[test]
fn messages_name_a_rejected_name_once_and_whole_numbers_by_their_range() {
    let sweep = json!({
        "scenario": "table1", "parameter": "pair.colour", "from": 1.0, "to": 2.0, "steps": 2
    });
    let f: SweepFile = serde_json::from_value(sweep).unwrap();
    let text = f.validate().unwrap_err().to_string();
    assert_eq!(text.matches("(got").count(), 1, "{text}");
    assert!(
        text.contains("(got `pair.colour`)") && !text.contains("NaN"),
        "{text}"
    );
    // A gearbox's teeth have an upper limit too: the words say both ends.
    let mut g = doc(lookup(GEARBOX_PRESETS, "table2-gearbox").unwrap());
    g["stages"][0]["fixed_teeth"] = json!(0);
    let e = Gearbox::from_json(&g.to_string()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "stages[0].fixed_teeth must be a whole number from 1 to 1000000 (got 0)"
    );
    assert_eq!((e.detail().lower, e.detail().upper), (Some(1.0), Some(1e6)));
}

#[test]
fn when_no_period_count_alone_makes_room_the_limit_names_both_or_the_order() {
    let work = |v: &Value| {
        let h = v["excitation"]["harmonics"].as_array().unwrap().len() as u64;
        let n = u64::from(MAX_ORDER);
        let periods = v["run"]["transient_periods"].as_u64().unwrap()
            + v["run"]["record_periods"].as_u64().unwrap();
        (4096 + 2 * n * periods) * h
    };
    // Ten harmonics of the largest order: 2e6 evaluations a period, so at most 14 periods fit,
    // fewer than either the 200 transient or the 100 recorded periods.
    let mut v = table1();
    let h = json!({ "order": MAX_ORDER, "amplitude": 1e-6 });
    v["excitation"]["harmonics"] = json!(vec![h.clone(); 10]);
    v["run"] = json!({ "transient_periods": 200, "record_periods": 100 });
    let e = scenario(&v).unwrap_err();
    assert_eq!(e.field(), "run.record_periods");
    assert!(
        e.to_string()
            .contains("together with run.transient_periods"),
        "{e}"
    );
    let fit = e.detail().upper.unwrap() as u64;
    v["run"] = json!({ "transient_periods": fit - 1, "record_periods": 1 });
    assert!(work(&v) <= MAX_WORK && scenario(&v).is_ok());
    v["run"] = json!({ "transient_periods": fit, "record_periods": 1 });
    assert!(work(&v) > MAX_WORK && scenario(&v).is_err());
    // 200 such harmonics do not fit even one period: the order is named, with the most that fits.
    v["excitation"]["harmonics"] = json!(vec![h; 200]);
    v["run"] = json!({ "transient_periods": 0, "record_periods": 1 });
    let e = scenario(&v).unwrap_err();
    assert!(e.field().ends_with("].order"), "{e}");
    let upper = e.detail().upper.unwrap() as u64;
    assert!((4096 + 2 * upper) * 200 <= MAX_WORK && (4096 + 2 * (upper + 1)) * 200 > MAX_WORK);
}

#[test]
fn an_engine_excitation_is_refused_in_the_engine_s_own_fields() {
    let mut g = doc(lookup(GEARBOX_PRESETS, "table2-gearbox").unwrap());
    g.as_object_mut().unwrap().remove("excitation");
    // T = 120 / rpm: 1e-9 rpm is a period of 1.2e11 s, beyond the longest period.
    g["engine"] = json!({ "rpm": 1e-9, "cylinders": 4, "firing_amplitude": 1.0 });
    let e = Gearbox::from_json(&g.to_string()).unwrap_err();
    assert_eq!(e.field(), "engine.rpm");
    let d = e.detail();
    let (lo, hi) = (d.lower.unwrap(), d.upper.unwrap());
    assert!((120.0 / hi - rattlelab::doc::limits::MIN_PERIOD).abs() < 1e-18);
    assert!((120.0 / lo - rattlelab::doc::limits::MAX_PERIOD).abs() < 1e-6);
    // Engine order o is harmonic 2o of the cycle, so orders stop at MAX_ORDER / 2.
    g["engine"] = json!({ "rpm": 1500, "cylinders": 4,
                          "orders": [{ "order": f64::from(MAX_ORDER), "amplitude": 1.0 }] });
    let e = Gearbox::from_json(&g.to_string()).unwrap_err();
    assert_eq!(e.field(), "engine.orders[0].order");
    assert_eq!(e.detail().upper, Some(f64::from(MAX_ORDER) / 2.0));
}

/// Runs the CLI's `simulate` on `doc`, returning (status, stdout, stderr).
fn cli_simulate(doc: &Value) -> (Option<i32>, String, String) {
    use std::io::Write;
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_rattlelab"))
        .args(["simulate", "-"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let mut stdin = child.stdin.take().unwrap();
    stdin.write_all(doc.to_string().as_bytes()).unwrap();
    drop(stdin);
    let out = child.wait_with_output().unwrap();
    let text = |b: Vec<u8>| String::from_utf8(b).unwrap();
    (out.status.code(), text(out.stdout), text(out.stderr))
}

#[test]
fn the_command_line_refuses_the_inputs_that_hung_as_bad_input() {
    let cases = [
        (
            &["excitation", "period"][..],
            json!(1e-300),
            "excitation.period",
        ),
        (
            &["excitation", "harmonics", "0", "order"][..],
            json!(1_000_000),
            "order",
        ),
        (
            &["run", "chatter_speed"][..],
            json!(0.0),
            "run.chatter_speed",
        ),
    ];
    for (path, value, field) in cases {
        let mut v = table1();
        let mut node = &mut v;
        for key in &path[..path.len() - 1] {
            node = match key.parse::<usize>() {
                Ok(i) => &mut node[i],
                Err(_) => &mut node[*key],
            };
        }
        node[path[path.len() - 1]] = value;
        let (status, stdout, stderr) = cli_simulate(&v);
        assert_eq!(status, Some(2), "{field}: {stderr}");
        assert!(stdout.is_empty(), "{field}");
        assert!(
            stderr.starts_with("rattlelab: ") && stderr.contains(field),
            "{stderr}"
        );
    }
}

#[test]
fn the_list_repeats_the_limits_that_live_above_the_document_layer_as_they_are() {
    use rattlelab::chart::time_response::{MAX_SAMPLES_PER_PERIOD, MAX_TOTAL_SAMPLES};
    let all = limits();
    let get = |k: &str| all.iter().find(|l| l.key == k).unwrap().value;
    assert_eq!(
        get("max_chart_samples_per_period"),
        f64::from(MAX_SAMPLES_PER_PERIOD)
    );
    assert_eq!(get("max_chart_samples"), MAX_TOTAL_SAMPLES as f64);
    assert_eq!(
        get("max_steps"),
        f64::from(rattlelab::doc::sweep::MAX_STEPS)
    );
    assert_eq!(get("max_cells"), rattlelab::doc::sweep::MAX_CELLS as f64);
    // The spectrum's own bounds, read from its errors.
    let s = scenario(&table1()).unwrap();
    let sim = rattlelab::solver::simulate_with(
        &s,
        rattlelab::solver::Options {
            keep_trajectory: true,
            keep_transient: false,
        },
        &mut |_, _| true,
    )
    .unwrap();
    let signal = rattlelab::analysis::spectrum::Signal::Displacement;
    let per_period = get("max_spectrum_samples_per_period") as u32;
    assert!(rattlelab::analysis::spectrum::spectrum(&sim, signal, Some(1), per_period, 1).is_ok());
    let e = rattlelab::analysis::spectrum::spectrum(&sim, signal, Some(1), per_period + 1, 1);
    assert!(e.is_err());
    // An optimisation's budget stops at the listed value.
    let mut opt = doc(lookup(OPTIMIZE_PRESETS, "optimize-table2").unwrap());
    opt["budget"] = json!(get("max_budget") + 1.0);
    let f: OptimizeFile = serde_json::from_value(opt).unwrap();
    let e = f.validate().unwrap_err();
    assert_eq!(
        (e.field(), e.detail().upper),
        ("budget", Some(get("max_budget")))
    );
    // The Kriging loop's budget and the optimisation's work limit are the optimiser's own.
    use rattlelab::optim::gearbox::{MAX_OPTIMIZATION_WORK, MAX_SBO_BUDGET};
    assert_eq!(get("max_sbo_budget"), MAX_SBO_BUDGET as f64);
    assert_eq!(get("max_optimization_work"), MAX_OPTIMIZATION_WORK as f64);
}

#[test]
fn too_many_harmonics_or_stages_are_named_as_counts() {
    // Even one period of order 1 costs (64 cells + 2 segments) per harmonic.
    let mut v = table1_with_order(1, 1);
    let h = json!({ "order": 1, "amplitude": 1e-3 });
    let most = MAX_WORK / 66;
    v["excitation"]["harmonics"] = json!(vec![h; most as usize + 1]);
    let e = scenario(&v).unwrap_err();
    assert_eq!(e.field(), "excitation.harmonics");
    assert_eq!(e.detail().upper, Some(most as f64));
    assert!(66 * most <= MAX_WORK && 66 * (most + 1) > MAX_WORK);
    // A gearbox of 65 copies of a stage: over the stage limit, named as a count.
    let mut g = doc(lookup(GEARBOX_PRESETS, "table2-gearbox").unwrap());
    let stage = g["stages"][0].clone();
    g["stages"] = json!(vec![stage; 65]);
    let e = Gearbox::from_json(&g.to_string()).unwrap_err();
    assert_eq!(e.field(), "stages");
    assert_eq!(e.detail().upper, Some(64.0));
}
