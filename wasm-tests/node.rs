//! wasm tests of the pure JS API, run in Node by wasm-bindgen-test-runner (wasm32 only).
//!
//! They call the exported functions of `rattlelab::wasm` directly, as JavaScript would, and read
//! the results back through `Reflect` and typed arrays. Charts are not drawn here: plotters
//! measures text through the DOM, which Node lacks (see `browser.rs`).
#![cfg(target_arch = "wasm32")]

use js_sys::{Array, Float64Array, Reflect};
use rattlelab::wasm::WasmError;
use rattlelab::wasm::{
    analyse_scenario, map_cells, maps, motion_type, spectrum, spectrum_windowed,
    sweep_continuation, sweep_points, sweep_preset, sweep_preset_names, validate_map,
    validate_sweep,
};
use rattlelab::wasm::{
    error_message, gearbox, gearbox_idler_scenario, gearbox_preset, gearbox_preset_names,
    gearbox_with_progress, parse_gearbox, parse_scenario, preset, preset_names, simulate,
    simulate_series, simulate_series_with_progress, simulate_with_progress, validate_gearbox,
    validate_scenario,
};
use serde_json::{json, Value};
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;

fn table1() -> String {
    preset("table1").unwrap_or_else(|_| panic!("table1 preset"))
}

/// Table 1 with one field replaced (`path` like `pair.backlash`).
fn table1_with(path: &str, value: Value) -> String {
    let mut doc: Value = serde_json::from_str(&table1()).expect("preset is JSON");
    let (obj, key) = path.split_once('.').expect("dotted path");
    doc[obj][key] = value;
    doc.to_string()
}

fn message(e: WasmError) -> String {
    let v: JsValue = e.into();
    v.dyn_into::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .unwrap_or_else(|v| format!("not an Error: {v:?}"))
}

fn ok<T>(r: Result<T, WasmError>) -> T {
    r.unwrap_or_else(|e| panic!("unexpected error: {}", message(e)))
}

fn get(obj: &JsValue, key: &str) -> JsValue {
    Reflect::get(obj, &JsValue::from_str(key)).expect("readable property")
}

fn num(obj: &JsValue, key: &str) -> f64 {
    get(obj, key)
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number"))
}

fn floats(obj: &JsValue, key: &str) -> Vec<f64> {
    get(obj, key)
        .dyn_into::<Float64Array>()
        .unwrap_or_else(|_| panic!("{key} is not a Float64Array"))
        .to_vec()
}

#[wasm_bindgen_test]
fn simulate_table1_reports_signed_impacts_and_a_summary() {
    let report = ok(simulate(&table1()));
    let impacts: Array = get(&report, "impacts").dyn_into().expect("impacts array");
    assert!(impacts.length() > 100, "table1 rattles");
    let mut flanks = [0u32; 2];
    let mut max_abs: f64 = 0.0;
    let mut last_t = f64::NEG_INFINITY;
    for imp in impacts.iter() {
        let (flank, intensity, t) = (num(&imp, "flank"), num(&imp, "intensity"), num(&imp, "t"));
        match flank as u8 {
            0 => assert!(
                intensity > 0.0,
                "flank 0 intensity {intensity} not positive"
            ),
            1 => assert!(
                intensity < 0.0,
                "flank 1 intensity {intensity} not negative"
            ),
            f => panic!("flank {f}"),
        }
        flanks[flank as usize] += 1;
        assert!(
            t >= 16.0 && t > last_t,
            "impacts in the recorded window, in order"
        );
        last_t = t;
        max_abs = max_abs.max(intensity.abs());
    }
    assert!(
        flanks[0] > 0 && flanks[1] > 0,
        "both flanks are hit: {flanks:?}"
    );

    let summary = get(&report, "summary");
    let per_period = num(&summary, "impacts_per_period");
    assert!((per_period - f64::from(impacts.length()) / 100.0).abs() < 1e-12);
    assert_eq!(num(&summary, "max_abs_intensity"), max_abs);
    let period = get(&summary, "period");
    assert!(period.is_null() || period.as_f64().is_some_and(|n| n >= 1.0));
    assert!(get(&report, "sticks").is_instance_of::<Array>());
    // The rattle metrics cross the boundary: rate × recorded time (100 periods of 80 ms) = count.
    let metrics = get(&report, "metrics");
    let rate = num(&metrics, "impact_rate_hz");
    assert!((rate * 100.0 * 0.08 - f64::from(impacts.length())).abs() < 1e-9 * rate);
    assert_eq!(num(&metrics, "max_abs_intensity_ns"), max_abs);
    assert!(num(&metrics, "dissipated_power_w") > 0.0);

    // The boundary adds nothing: the same run natively-in-wasm gives the same impact count.
    let sim = rattlelab::simulate(&parse_scenario(&table1()).expect("valid")).expect("runs");
    assert_eq!(sim.impacts.len(), impacts.length() as usize);
}

#[wasm_bindgen_test]
fn bad_scenarios_are_errors_naming_the_field() {
    let cases = [
        (table1_with("pair.backlash", json!(-1.0)), "pair.backlash"),
        (
            table1_with("pair.restitution", json!(2.0)),
            "pair.restitution",
        ),
        (table1_with("pair.colour", json!("red")), "pair"),
        (
            table1_with("excitation.period", json!(0.0)),
            "excitation.period",
        ),
        (table1_with("pair.mass", json!(0.35)), "pair.inertia"),
    ];
    for (doc, field) in cases {
        let core = error_message(&parse_scenario(&doc).expect_err("invalid scenario"));
        assert!(
            core.starts_with(field),
            "{core:?} does not start with {field}"
        );
        for (name, r) in [
            ("validateScenario", validate_scenario(&doc).map(|_| ())),
            ("simulate", simulate(&doc).map(|_| ())),
            ("simulateSeries", simulate_series(&doc, 3, 100).map(|_| ())),
        ] {
            let msg = message(r.expect_err(name));
            assert_eq!(msg, core, "{name} message");
        }
    }
    let unknown =
        error_message(&parse_scenario(&table1_with("pair.colour", json!(1))).unwrap_err());
    assert!(unknown.contains("colour"), "unknown field named: {unknown}");
    let range =
        error_message(&parse_scenario(&table1_with("pair.backlash", json!(-1.0))).unwrap_err());
    assert!(
        range.contains("greater than 0 m"),
        "allowed range in SI: {range}"
    );
    let syntax = message(simulate("{not json").expect_err("syntax"));
    assert!(syntax.contains("line 1"), "syntax error located: {syntax}");
}

/// The thrown value of a failed export: it is a JS `Error`, and its `detail` object.
fn thrown(e: WasmError) -> (js_sys::Error, JsValue) {
    let v: JsValue = e.into();
    let error: js_sys::Error = v.dyn_into().expect("an export throws an Error");
    let detail = get(&error, "detail");
    assert!(detail.is_object(), "the Error carries a detail object");
    (error, detail)
}

fn text(obj: &JsValue, key: &str) -> Option<String> {
    get(obj, key).as_string()
}

fn flag(obj: &JsValue, key: &str) -> bool {
    get(obj, key)
        .as_bool()
        .unwrap_or_else(|| panic!("{key} is not a boolean"))
}

#[wasm_bindgen_test]
fn a_rejected_field_is_thrown_with_its_rule_as_data() {
    // The contract's example: a negative backlash breaks "backlash > 0 m".
    let doc = table1_with("pair.backlash", json!(-1e-4));
    for (name, r) in [
        ("validateScenario", validate_scenario(&doc).map(|_| ())),
        ("simulate", simulate(&doc).map(|_| ())),
    ] {
        let (error, d) = thrown(r.expect_err(name));
        assert_eq!(text(&d, "kind").as_deref(), Some("out_of_range"), "{name}");
        assert_eq!(text(&d, "path").as_deref(), Some("pair.backlash"));
        assert_eq!(num(&d, "value"), -1e-4);
        assert_eq!(num(&d, "lower"), 0.0);
        assert!(!flag(&d, "lower_inclusive"), "backlash 0 is not allowed");
        assert!(get(&d, "upper").is_null(), "no upper bound");
        assert!(!flag(&d, "integer"));
        assert_eq!(text(&d, "unit").as_deref(), Some("m"));
        assert_eq!(
            text(&d, "allowed").as_deref(),
            Some("greater than 0 m"),
            "the words of the message"
        );
        assert_eq!(text(&d, "message"), Some(String::from(error.message())));
        assert!(get(&d, "relative_to").is_null() && get(&d, "other").is_null());
    }
    // A restitution outside [0, 1]: both bounds, both inclusive, dimensionless.
    let (_, d) =
        thrown(validate_scenario(&table1_with("pair.restitution", json!(1.5))).expect_err("e > 1"));
    assert_eq!((num(&d, "lower"), num(&d, "upper")), (0.0, 1.0));
    assert!(flag(&d, "lower_inclusive") && flag(&d, "upper_inclusive"));
    assert_eq!(text(&d, "unit").as_deref(), Some(""));
}

#[wasm_bindgen_test]
fn conflicts_parse_errors_and_boundary_errors_carry_their_kind() {
    // Mass and inertia are two forms of one quantity: the detail names both fields.
    let (error, d) =
        thrown(validate_scenario(&table1_with("pair.mass", json!(0.35))).expect_err("both"));
    assert_eq!(text(&d, "kind").as_deref(), Some("conflict"));
    assert_eq!(text(&d, "path").as_deref(), Some("pair.inertia"));
    assert_eq!(text(&d, "other").as_deref(), Some("pair.mass"));
    assert!(get(&d, "value").is_null() && get(&d, "lower").is_null());
    assert_eq!(text(&d, "message"), Some(String::from(error.message())));
    assert!(String::from(error.message()).starts_with("pair.inertia"));

    // An unknown field is a parse error located at that field.
    let (error, d) =
        thrown(validate_scenario(&table1_with("pair.colour", json!("red"))).expect_err("field"));
    assert_eq!(text(&d, "kind").as_deref(), Some("parse"));
    assert_eq!(text(&d, "path").as_deref(), Some("pair.colour"));
    assert!(String::from(error.message()).contains("colour"));
    // A syntax error is a parse error of the whole document or of where it broke.
    let (_, d) = thrown(simulate("{not json").expect_err("syntax"));
    assert_eq!(text(&d, "kind").as_deref(), Some("parse"));
    assert!(text(&d, "path").is_some(), "a parse error has a path");

    // An unknown preset is not a core error: kind other, no field.
    let (error, d) = thrown(preset("nope").expect_err("unknown preset"));
    assert_eq!(text(&d, "kind").as_deref(), Some("other"));
    assert!(get(&d, "path").is_null());
    assert!(String::from(error.message()).contains("table1"));
}

#[wasm_bindgen_test]
fn argument_ranges_of_the_exports_are_data_too() {
    // Table 2 has 5 stages, so 5 working speeds: stage and speed are whole numbers in 1..=5.
    let json = table2();
    let (_, d) = thrown(gearbox_idler_scenario(&json, 6, 1).expect_err("stage 6"));
    assert_eq!(text(&d, "path").as_deref(), Some("stage"));
    assert_eq!((num(&d, "lower"), num(&d, "upper")), (1.0, 5.0));
    assert!(flag(&d, "integer") && flag(&d, "lower_inclusive") && flag(&d, "upper_inclusive"));
    // An idler does not rattle in its own stage's speed: the rule refers to `stage`.
    let (_, d) = thrown(gearbox_idler_scenario(&json, 2, 2).expect_err("own speed"));
    assert_eq!(text(&d, "path").as_deref(), Some("speed"));
    assert_eq!(text(&d, "relative_to").as_deref(), Some("stage"));
    // A variable's upper bound must exceed its lower bound: relative to that field, in kg.
    let doc = small_optimization(json!({
        "variables": [{ "parameter": "stages[0].mass", "lower": 0.3, "upper": 0.2 }]
    }));
    let (_, d) = thrown(validate_optimization(&doc).expect_err("upper < lower"));
    assert_eq!(text(&d, "path").as_deref(), Some("variables[0].upper"));
    assert_eq!(num(&d, "value"), 0.2);
    assert_eq!(num(&d, "lower"), 0.3);
    assert!(!flag(&d, "lower_inclusive"));
    assert_eq!(text(&d, "unit").as_deref(), Some("kg"));
    assert_eq!(
        text(&d, "relative_to").as_deref(),
        Some("variables[0].lower")
    );
    // The Kriging loop needs d + 3 = 5 initial points for 2 variables: a whole number >= 5.
    let doc = small_optimization(json!({ "sbo": { "initial_points": 4 } }));
    let (_, d) = thrown(validate_optimization(&doc).expect_err("too few points"));
    assert_eq!(text(&d, "path").as_deref(), Some("sbo.initial_points"));
    assert_eq!(num(&d, "lower"), 5.0);
    assert!(flag(&d, "integer") && flag(&d, "lower_inclusive"));
}

#[wasm_bindgen_test]
fn a_cancelled_run_throws_kind_cancelled() {
    let cb = js_sys::Function::new_with_args("done, total", "return false");
    let (error, d) = thrown(simulate_with_progress(&table1(), &cb).expect_err("cancelled"));
    assert_eq!(text(&d, "kind").as_deref(), Some("cancelled"));
    assert!(String::from(error.message()).contains("cancelled"));
}

#[wasm_bindgen_test]
fn validate_scenario_returns_the_normalised_document() {
    let doc = ok(validate_scenario(&table1()));
    let pair = get(&doc, "pair");
    let mass = num(&pair, "mass");
    assert!(
        (mass - 0.000876 / (0.049975f64 * 0.049975)).abs() < 1e-12,
        "mass {mass}"
    );
    assert_eq!(num(&pair, "drag_force"), 0.7);
    assert!(get(&pair, "inertia").is_undefined(), "normalised to mass");
    assert_eq!(num(&get(&doc, "run"), "record_periods"), 100.0);
}

#[wasm_bindgen_test]
fn simulate_series_arrays_fit_together_and_stay_inside_the_backlash() {
    let s = ok(simulate_series(&table1(), 3, 400));
    let (t, x, y, yj) = (
        floats(&s, "t"),
        floats(&s, "x"),
        floats(&s, "y"),
        floats(&s, "yPlusBacklash"),
    );
    assert!(t.len() >= 3 * 400, "{} samples", t.len());
    assert!(x.len() == t.len() && y.len() == t.len() && yj.len() == t.len());
    let j = num(&s, "backlash");
    assert_eq!(j, 0.0003);
    for i in 0..t.len() {
        assert!(
            x[i] >= y[i] - 1e-12 && x[i] <= y[i] + j + 1e-12,
            "x outside at {i}"
        );
        assert!((yj[i] - y[i] - j).abs() < 1e-15);
        assert!(i == 0 || t[i] > t[i - 1], "t increasing at {i}");
    }
    let (t0, period) = (num(&s, "recordStart"), num(&s, "period"));
    assert!((t[0] - t0).abs() < 1e-12 && (t[t.len() - 1] - (t0 + 3.0 * period)).abs() < 1e-9);

    let (it, ix, iflank, ii) = (
        floats(&s, "impactT"),
        floats(&s, "impactX"),
        floats(&s, "impactFlank"),
        floats(&s, "impactIntensity"),
    );
    assert!(!it.is_empty());
    assert!(ix.len() == it.len() && iflank.len() == it.len() && ii.len() == it.len());
    for k in 0..it.len() {
        assert!(it[k] >= t[0] && it[k] <= t[t.len() - 1]);
        match iflank[k] {
            0.0 => assert!(ii[k] > 0.0),
            1.0 => assert!(ii[k] < 0.0),
            f => panic!("flank {f}"),
        }
    }
    let summary = get(&s, "summary");
    assert!(num(&summary, "impacts_per_period") > 0.0);
    assert!(num(&s, "impactCount") >= it.len() as f64);
    assert!(num(&s, "stickCount") >= 0.0);
    assert_eq!(num(&s, "periodsShown"), 3.0);

    let e = message(simulate_series(&table1(), 0, 400).expect_err("0 periods"));
    assert!(e.starts_with("periods must be"), "{e}");
    let e = message(simulate_series(&table1(), 3, 1).expect_err("1 sample"));
    assert!(e.starts_with("samples per period"), "{e}");
}

/// The `(done, total)` pairs a progress callback saw.
type Calls = Rc<RefCell<Vec<(f64, f64)>>>;

/// A JS progress callback type as the tests build it.
type ProgressClosure = Closure<dyn FnMut(f64, f64) -> JsValue>;

/// A JS `(done, total) => …` callback recording its calls; `answer(done, total)` is returned.
fn recorder(answer: impl Fn(f64, f64) -> JsValue + 'static) -> (ProgressClosure, Calls) {
    let calls = Rc::new(RefCell::new(Vec::new()));
    let seen = calls.clone();
    let cb = Closure::new(move |done: f64, total: f64| {
        seen.borrow_mut().push((done, total));
        answer(done, total)
    });
    (cb, calls)
}

#[wasm_bindgen_test]
fn progress_is_reported_and_false_cancels() {
    let (cb, calls) = recorder(|_, _| JsValue::UNDEFINED);
    let report = ok(simulate_with_progress(
        &table1(),
        cb.as_ref().unchecked_ref(),
    ));
    assert!(get(&report, "summary").is_object());
    let calls = calls.borrow();
    assert!(
        calls.len() >= 10 && calls.len() <= 102,
        "{} calls",
        calls.len()
    );
    assert_eq!(*calls.last().expect("called"), (300.0, 300.0));
    assert!(calls.windows(2).all(|w| w[1].0 > w[0].0));

    let (cb, calls) = recorder(|done, _| JsValue::from_bool(done < 60.0));
    let e = message(
        simulate_series_with_progress(&table1(), 3, 100, cb.as_ref().unchecked_ref())
            .expect_err("cancelled"),
    );
    assert!(e.contains("cancelled"), "{e}");
    assert!(calls.borrow().iter().all(|c| c.0 <= 60.0));

    let thrower = js_sys::Function::new_with_args("done, total", "throw new Error('stop here')");
    let e = message(simulate_with_progress(&table1(), &thrower).expect_err("threw"));
    assert_eq!(e, "the progress callback threw: stop here");
}

#[wasm_bindgen_test]
fn presets_and_drawing_without_a_document() {
    assert!(preset_names().iter().any(|n| n == "table1"));
    let e = message(preset("nope").expect_err("unknown preset"));
    assert!(e.contains("nope") && e.contains("table1"), "{e}");
    // Node has no document: drawing must be an error, not a trap.
    let series = ok(simulate_series(&table1(), 1, 50));
    let not_a_canvas: web_sys::HtmlCanvasElement = js_sys::Object::new().unchecked_into();
    let e = message(
        rattlelab::wasm::draw_time_response_js(
            not_a_canvas,
            series.clone(),
            None,
            JsValue::UNDEFINED,
        )
        .expect_err("no document"),
    );
    assert!(e.contains("document"), "{e}");
    // The SVG export measures text through the DOM too: the same error, naming the export.
    let e = message(
        rattlelab::wasm::time_response_svg_js(series, 800, 400, JsValue::UNDEFINED)
            .expect_err("no document"),
    );
    assert!(e.starts_with("timeResponseSvg needs a document"), "{e}");
}

// ---------------------------------------------------------------- gearbox

fn table2() -> String {
    gearbox_preset("table2-gearbox").unwrap_or_else(|e| panic!("{}", message(e)))
}

/// Table 2 with one field of one stage replaced.
fn table2_with(stage: usize, key: &str, value: Value) -> String {
    let mut doc: Value = serde_json::from_str(&table2()).expect("preset is JSON");
    doc["stages"][stage][key] = value;
    doc.to_string()
}

fn array(obj: &JsValue, key: &str) -> Vec<JsValue> {
    get(obj, key)
        .dyn_into::<Array>()
        .unwrap_or_else(|_| panic!("{key} is not an array"))
        .iter()
        .collect()
}

/// Per speed: (total_db, [(stage, max_abs_intensity, level_db)]).
type Totals = Vec<(f64, Vec<(usize, f64, f64)>)>;

fn totals(result: &JsValue) -> Totals {
    array(result, "speeds")
        .iter()
        .map(|s| {
            let idlers = array(s, "idlers")
                .iter()
                .map(|i| {
                    (
                        num(i, "stage") as usize,
                        num(i, "max_abs_intensity"),
                        num(i, "level_db"),
                    )
                })
                .collect();
            (num(s, "total_db"), idlers)
        })
        .collect()
}

#[wasm_bindgen_test]
fn gearbox_table2_gives_five_speeds_and_the_worst_case() {
    let raw: Value = serde_json::from_str(&table2()).unwrap();
    let l_basic = raw["noise"]["l_basic"].as_f64().unwrap();
    let result = ok(gearbox(&table2()));
    let speeds = array(&result, "speeds");
    assert_eq!(speeds.len(), 5);
    let t = totals(&result);
    let max = t.iter().map(|s| s.0).fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(
        num(&result, "worst_db"),
        max,
        "worst_db is the largest total"
    );
    let worst_speed = num(&result, "worst_speed") as usize;
    assert_eq!(t[worst_speed - 1].0, max);
    for (e, s) in speeds.iter().enumerate() {
        assert_eq!(num(s, "speed") as usize, e + 1);
        let stages: Vec<usize> = t[e].1.iter().map(|i| i.0).collect();
        assert_eq!(stages.len(), 4, "four idlers rattle in speed {}", e + 1);
        assert!(
            !stages.contains(&(e + 1)),
            "stage {} is engaged in its own speed",
            e + 1
        );
        let loudest = t[e].1.iter().max_by(|a, b| a.2.total_cmp(&b.2)).unwrap().0;
        assert_eq!(num(s, "dominant_stage") as usize, loudest);
        for i in &t[e].1 {
            // A level is at least L_basic (eq. 11 with k I ≥ 0).
            assert!(i.1 > 0.0 && i.2 >= l_basic, "idler {} rattles: {i:?}", i.0);
            assert!(t[e].0 > i.2, "the total exceeds each idler's level");
        }
        let idler = &array(s, "idlers")[0];
        assert!(num(idler, "impacts_per_period") > 0.0);
        assert!(get(idler, "name").as_string().is_some());
    }
    // The same as the core natively-in-wasm.
    let core = rattlelab::noise::gearbox::evaluate(&parse_gearbox(&table2()).expect("valid"))
        .expect("evaluates");
    assert_eq!(core.worst_db, num(&result, "worst_db"));
    assert_eq!(core.simulations as f64, num(&result, "simulations"));
}

#[wasm_bindgen_test]
fn bad_gearbox_fields_are_errors_naming_the_stage_and_field() {
    let cases = [
        (
            table2_with(2, "backlash", json!(-0.001)),
            "stages[2].backlash",
        ),
        (
            table2_with(0, "restitution", json!(1.5)),
            "stages[0].restitution",
        ),
        (
            table2_with(4, "fixed_teeth", json!(0)),
            "stages[4].fixed_teeth",
        ),
        (table2_with(1, "mass", json!(0)), "stages[1].mass"),
        (
            table2_with(3, "drag_force", json!(-1)),
            "stages[3].drag_force",
        ),
        (table2_with(1, "inertia", json!(1e-4)), "stages[1].inertia"),
        (
            table2_with(2, "backlash", json!("wide")),
            "stages[2].backlash",
        ),
        (table2_with(2, "colour", json!(1)), "stages[2]"),
    ];
    for (doc, field) in cases {
        let core = error_message(&parse_gearbox(&doc).expect_err("invalid gearbox"));
        assert!(
            core.starts_with(field),
            "{core:?} does not start with {field}"
        );
        for (name, r) in [
            ("validateGearbox", validate_gearbox(&doc).map(|_| ())),
            ("gearbox", gearbox(&doc).map(|_| ())),
            (
                "gearboxIdlerScenario",
                gearbox_idler_scenario(&doc, 1, 2).map(|_| ()),
            ),
        ] {
            assert_eq!(message(r.expect_err(name)), core, "{name} message");
        }
    }
    let range = message(validate_gearbox(&table2_with(2, "backlash", json!(-0.001))).unwrap_err());
    assert!(range.contains("greater than 0 m"), "range in SI: {range}");
}

#[wasm_bindgen_test]
fn validate_gearbox_fills_in_radii_masses_and_the_excitation() {
    let doc = ok(validate_gearbox(&table2()));
    let stages = array(&doc, "stages");
    assert_eq!(stages.len(), 5);
    let a = 0.064125;
    let first = &stages[0];
    assert_eq!(get(first, "name").as_string().as_deref(), Some("1st"));
    assert_eq!(
        get(first, "idler_shaft").as_string().as_deref(),
        Some("output")
    );
    assert!((num(first, "fixed_radius") - a * 11.0 / 47.0).abs() < 1e-15);
    assert!((num(first, "idler_radius") - a * 36.0 / 47.0).abs() < 1e-15);
    assert_eq!(num(first, "mass"), 0.1659);
    assert_eq!(num(first, "backlash"), 0.0002);
    assert_eq!(num(first, "drag_force"), 0.3318);
    let by = array(first, "drag_force_by_speed");
    assert!(by[0].is_null() && by[1].as_f64() == Some(0.3318));
    assert_eq!(num(&get(&doc, "excitation"), "period"), 0.08);
    let written: Value = serde_json::from_str(&table2()).unwrap();
    assert_eq!(
        num(&get(&doc, "noise"), "l_basic"),
        written["noise"]["l_basic"].as_f64().unwrap()
    );
    assert!(get(&get(&doc, "run"), "chatter_speed").is_null());
    let ratios = array(&doc, "ratios");
    assert!((ratios[0].as_f64().unwrap() - 11.0 / 36.0).abs() < 1e-15);
    assert!(get(&doc, "notes")
        .as_string()
        .is_some_and(|n| n.contains("Table 2")));

    // A stage given as inertia is shown as the normalised mass.
    let mut raw: Value = serde_json::from_str(&table2()).unwrap();
    raw["stages"][0].as_object_mut().unwrap().remove("mass");
    raw["stages"][0]["inertia"] = json!(2e-4);
    let doc = ok(validate_gearbox(&raw.to_string()));
    let s0 = &array(&doc, "stages")[0];
    let ri = num(s0, "idler_radius");
    assert!((num(s0, "mass") - 2e-4 / (ri * ri)).abs() < 1e-12);
}

#[wasm_bindgen_test]
fn the_idler_scenario_simulates_to_the_gearbox_result() {
    let json = table2();
    let t = totals(&ok(gearbox(&json)));
    // An output-shaft idler, and input-shaft idlers in two speeds (their drive differs).
    for (stage, speed) in [(1usize, 2usize), (3, 5), (5, 1)] {
        let text = ok(gearbox_idler_scenario(&json, stage as u32, speed as u32));
        let report = ok(simulate(&text));
        let got = num(&get(&report, "summary"), "max_abs_intensity");
        let want = t[speed - 1]
            .1
            .iter()
            .find(|i| i.0 == stage)
            .expect("idler reported")
            .1;
        // Equal up to the last bits: serde_json (without its `float_roundtrip` feature) may
        // read a printed f64 back one ulp off, and the scenario went through JSON text.
        assert!(
            (got - want).abs() <= 1e-9 * want.abs(),
            "stage {stage} in speed {speed}: {got} vs {want}"
        );
        // The page validates it before loading it into the single-pair form.
        ok(validate_scenario(&text));
    }
    for (stage, speed, field) in [
        (0, 1, "stage"),
        (6, 1, "stage"),
        (1, 9, "speed"),
        (2, 2, "speed"),
    ] {
        let e = message(gearbox_idler_scenario(&json, stage, speed).expect_err("bad arguments"));
        assert!(e.starts_with(field), "{e}");
    }
}

#[wasm_bindgen_test]
fn gearbox_progress_counts_simulations_and_false_cancels() {
    let (cb, calls) = recorder(|_, _| JsValue::UNDEFINED);
    let result = ok(gearbox_with_progress(
        &table2(),
        cb.as_ref().unchecked_ref(),
    ));
    let n = num(&result, "simulations");
    let calls = calls.borrow();
    assert_eq!(calls.len() as f64, n, "one call per distinct simulation");
    assert_eq!(*calls.last().unwrap(), (n, n));

    let (cb, calls) = recorder(|done, _| JsValue::from_bool(done < 3.0));
    let e = message(
        gearbox_with_progress(&table2(), cb.as_ref().unchecked_ref()).expect_err("cancelled"),
    );
    assert!(e.contains("cancelled"), "{e}");
    assert_eq!(calls.borrow().len(), 3);

    let thrower = js_sys::Function::new_with_args("done, total", "throw new Error('halt')");
    let e = message(gearbox_with_progress(&table2(), &thrower).expect_err("threw"));
    assert_eq!(e, "the progress callback threw: halt");
}

#[wasm_bindgen_test]
fn gearbox_presets_and_drawing_without_a_document() {
    assert_eq!(
        gearbox_preset_names(),
        vec![
            "table2-gearbox".to_string(),
            "table2-paper-optimum".to_string()
        ]
    );
    let e = message(gearbox_preset("nope").expect_err("unknown"));
    assert!(e.contains("nope") && e.contains("table2-gearbox"), "{e}");
    let result = ok(gearbox(&table2()));
    let not_a_canvas: web_sys::HtmlCanvasElement = js_sys::Object::new().unchecked_into();
    let e = message(
        rattlelab::wasm::draw_gearbox_totals_js(
            not_a_canvas,
            result.clone(),
            None,
            JsValue::UNDEFINED,
        )
        .expect_err("no document"),
    );
    assert!(e.contains("document"), "{e}");
    let e = message(
        rattlelab::wasm::gearbox_totals_svg_js(result, 800, 400, JsValue::UNDEFINED)
            .expect_err("no document"),
    );
    assert!(e.starts_with("gearboxTotalsSvg needs a document"), "{e}");
}

// ------------------------------------------------------------------ analysis exports

fn json_text(v: &JsValue) -> String {
    String::from(js_sys::JSON::stringify(v).expect("stringify"))
}

/// A short sweep derived from a preset: `steps` values, few periods.
fn short_sweep(name: &str, steps: u32, start: &str, direction: &str) -> String {
    let mut doc: Value = serde_json::from_str(&ok(sweep_preset(name))).expect("preset is JSON");
    doc["steps"] = json!(steps);
    doc["start"] = json!(start);
    doc["direction"] = json!(direction);
    doc["run"] = json!({ "transient_periods": 20, "record_periods": 10 });
    doc.to_string()
}

#[wasm_bindgen_test]
fn spectrum_of_table1_peaks_at_12_5_hz() {
    let spec = ok(spectrum(&table1(), "displacement", Some(20), 256, 5));
    let f = floats(&spec, "frequencyHz");
    let a = floats(&spec, "amplitude");
    assert_eq!(f.len(), a.len());
    assert!((num(&spec, "resolutionHz") - 1.0 / (20.0 * 0.08)).abs() < 1e-12);
    let peaks: Array = get(&spec, "peaks").dyn_into().expect("peaks array");
    let first = peaks.get(0);
    assert!(
        (num(&first, "frequency_hz") - 12.5).abs() < 1e-9,
        "first peak"
    );
    assert!(
        num(&first, "amplitude") > 1e-4,
        "a line of about a millimetre"
    );
    assert_eq!(get(&spec, "unit").as_string().as_deref(), Some("m"));
    let v = ok(spectrum(&table1(), "velocity", None, 64, 3));
    assert_eq!(get(&v, "unit").as_string().as_deref(), Some("m/s"));
    assert_eq!(num(&v, "periods"), 100.0);
    let e = message(spectrum(&table1(), "force", None, 64, 3).expect_err("bad signal"));
    assert!(e.starts_with("signal "), "{e}");
    let e = message(spectrum(&table1(), "velocity", Some(0), 64, 3).expect_err("bad periods"));
    assert!(e.starts_with("spectrum.periods"), "{e}");
    // Windowed: 12.5 Hz is on a bin over whole periods, so the amplitude-corrected Hann line
    // keeps the rectangular height (within the leakage of the other harmonics, far below it).
    assert_eq!(
        get(&spec, "window").as_string().as_deref(),
        Some("rectangular")
    );
    let hann = ok(spectrum_windowed(
        &table1(),
        "displacement",
        Some(20),
        256,
        5,
        rattlelab::analysis::spectrum::Window::Hann,
    ));
    assert_eq!(get(&hann, "window").as_string().as_deref(), Some("hann"));
    let h: Array = get(&hann, "peaks").dyn_into().expect("peaks array");
    let (ah, ar) = (num(&h.get(0), "amplitude"), num(&first, "amplitude"));
    assert!((ah - ar).abs() < 1e-3 * ar, "{ah} vs {ar}");
    assert!(get(&hann, "normalisation")
        .as_string()
        .unwrap()
        .contains("Σw"));
}

#[wasm_bindgen_test]
fn maps_motion_type_and_the_combined_analysis_fit_together() {
    let m = ok(maps(&table1(), 50));
    assert_eq!(floats(&m, "phaseZ").len(), 100 * 50);
    assert_eq!(floats(&m, "phaseX").len(), floats(&m, "phaseXDot").len());
    assert!(!floats(&m, "poincareZ").is_empty());
    let j = num(&m, "backlash");
    assert!(floats(&m, "phaseZ")
        .iter()
        .all(|z| (-1e-12..=j + 1e-12).contains(z)));
    assert_eq!(
        floats(&m, "impactPhase").len(),
        floats(&m, "impactFlank").len()
    );
    let e = message(maps(&table1(), 1).expect_err("too few samples"));
    assert!(e.starts_with("samplesPerPeriod"), "{e}");

    let mo = ok(motion_type(&table1()));
    assert_eq!(
        get(&mo, "class").as_string().as_deref(),
        Some("periodic_sticking")
    );
    assert!(
        get(&mo, "lyapunov_per_period").is_null(),
        "superstable: null (−∞)"
    );
    let by: Array = get(&mo, "impacts_per_period_by_flank")
        .dyn_into()
        .expect("array");
    let sum = by.get(0).as_f64().unwrap_or(0.0) + by.get(1).as_f64().unwrap_or(0.0);
    assert!((sum - num(&mo, "impacts_per_period")).abs() < 1e-9);

    let noop = Closure::<dyn FnMut(f64, f64) -> JsValue>::new(|_, _| JsValue::TRUE);
    let all = ok(analyse_scenario(
        &table1(),
        3,
        100,
        50,
        128,
        noop.as_ref().unchecked_ref(),
        rattlelab::analysis::spectrum::Window::FlatTop,
    ));
    for key in ["series", "motion", "maps", "spectra"] {
        assert!(get(&all, key).is_object(), "{key}");
    }
    let d = get(&get(&all, "spectra"), "displacement");
    assert_eq!(num(&d, "periods"), 100.0, "a multiple of period 1");
    assert_eq!(get(&d, "window").as_string().as_deref(), Some("flat_top"));
}

/// Column `key` of a typed batch result (`Float64Array`, `Uint32Array` or `Uint8Array`) as f64s.
fn column(obj: &JsValue, key: &str) -> Vec<f64> {
    let v = get(obj, key);
    if let Some(a) = v.dyn_ref::<js_sys::Float64Array>() {
        return a.to_vec();
    }
    if let Some(a) = v.dyn_ref::<js_sys::Uint32Array>() {
        return a.to_vec().into_iter().map(f64::from).collect();
    }
    let a = v
        .dyn_ref::<js_sys::Uint8Array>()
        .unwrap_or_else(|| panic!("{key} is not a typed array"));
    a.to_vec().into_iter().map(f64::from).collect()
}

/// `a` then `b`.
fn joined(a: Vec<f64>, b: Vec<f64>) -> Vec<f64> {
    a.into_iter().chain(b).collect()
}

#[wasm_bindgen_test]
fn sweep_points_in_two_chunks_equal_one_chunk() {
    let doc = short_sweep("sweep-amplitude", 6, "cold", "forward");
    let one = ok(sweep_points(&doc, 0, 6));
    let a = ok(sweep_points(&doc, 0, 2));
    let b = ok(sweep_points(&doc, 2, 10));
    assert_eq!(num(&b, "count"), 4.0, "clipped to the sweep");
    assert_eq!(num(&b, "start"), 2.0);
    for key in ["index", "value", "intensity", "x", "flank"] {
        assert_eq!(
            column(&one, key),
            joined(column(&a, key), column(&b, key)),
            "{key}"
        );
    }
    let (ma, mb, m1) = (get(&a, "motion"), get(&b, "motion"), get(&one, "motion"));
    for key in [
        "class",
        "impacts_per_period",
        "period",
        "sticks",
        "max_abs_intensity",
    ] {
        assert_eq!(
            column(&m1, key),
            joined(column(&ma, key), column(&mb, key)),
            "motion.{key}"
        );
    }
    // Offsets: b's continue a's, shifted by a's impact count.
    let (oa, ob) = (column(&a, "impact_offsets"), column(&b, "impact_offsets"));
    let shift = oa[oa.len() - 1];
    let tail: Vec<f64> = ob[1..].iter().map(|o| o + shift).collect();
    assert_eq!(column(&one, "impact_offsets"), joined(oa, tail));
    assert_eq!(column(&a, "index"), [0.0, 1.0]);
    assert_eq!(column(&a, "value")[0], 1.0);
    let classes: Array = get(&ma, "classes").dyn_into().expect("classes");
    let first = classes.get(column(&ma, "class")[0] as u32);
    assert!(first.is_string(), "a class name");
    let e = message(sweep_points(&doc, 6, 1).expect_err("start past the end"));
    assert!(e.starts_with("start "), "{e}");
    let e = message(sweep_points(&doc, 0, 0).expect_err("no count"));
    assert!(e.starts_with("count "), "{e}");
}

#[wasm_bindgen_test]
fn sweep_documents_validate_and_errors_name_the_field() {
    let names = sweep_preset_names();
    assert_eq!(names, ["sweep-backlash", "sweep-mass", "sweep-amplitude"]);
    for n in &names {
        let v = ok(validate_sweep(&ok(sweep_preset(n))));
        assert!(
            get(&v, "notes")
                .as_string()
                .is_some_and(|t| t.contains("Paper")),
            "{n} notes"
        );
        assert!(Array::from(&get(&v, "values")).length() > 10);
        assert!(get(&get(&v, "display"), "unit").is_string());
    }
    let v = ok(validate_sweep(&ok(sweep_preset("sweep-backlash"))));
    assert_eq!(
        get(&v, "parameter").as_string().as_deref(),
        Some("pair.backlash")
    );
    assert_eq!(
        get(&get(&v, "display"), "unit").as_string().as_deref(),
        Some("mm")
    );
    let mut doc: Value = serde_json::from_str(&ok(sweep_preset("sweep-backlash"))).expect("json");
    doc["steps"] = json!(20000);
    let e = message(validate_sweep(&doc.to_string()).expect_err("too many steps"));
    assert!(e.starts_with("steps "), "{e}");
    doc["steps"] = json!(10);
    doc["from"] = json!(-1e-4);
    let e = message(validate_sweep(&doc.to_string()).expect_err("negative backlash"));
    assert!(e.starts_with("pair.backlash "), "{e}");
    doc["from"] = json!(1e-4);
    doc["parameter"] = json!("colour");
    let e = message(validate_sweep(&doc.to_string()).expect_err("bad parameter"));
    assert!(e.starts_with("parameter "), "{e}");
    let e = message(sweep_preset("sweep-x").expect_err("unknown"));
    assert!(e.contains("sweep-amplitude"), "{e}");
}

#[wasm_bindgen_test]
fn continuation_reports_every_point_and_false_cancels() {
    let doc = short_sweep("sweep-amplitude", 4, "continuation", "both");
    let seen: Rc<RefCell<Vec<(f64, f64, String)>>> = Rc::default();
    let s2 = seen.clone();
    let cb = Closure::<dyn FnMut(f64, f64, JsValue, JsValue) -> JsValue>::new(
        move |done: f64, total: f64, point: JsValue, dir: JsValue| {
            assert!(get(&point, "intensity").is_array());
            s2.borrow_mut()
                .push((done, total, dir.as_string().unwrap_or_default()));
            JsValue::TRUE
        },
    );
    let r = ok(sweep_continuation(&doc, cb.as_ref().unchecked_ref()));
    let branches: Array = get(&r, "branches").dyn_into().expect("branches");
    assert_eq!(branches.length(), 2);
    assert_eq!(
        get(&branches.get(1), "direction").as_string().as_deref(),
        Some("backward")
    );
    let calls = seen.borrow();
    assert_eq!(calls.len(), 8);
    assert_eq!(calls[7].0, 8.0);
    assert_eq!(calls[0].2, "forward");
    assert_eq!(calls[4].2, "backward");
    let stop = Closure::<dyn FnMut(f64, f64) -> JsValue>::new(|done: f64, _| {
        JsValue::from_bool(done < 2.0)
    });
    let e =
        message(sweep_continuation(&doc, stop.as_ref().unchecked_ref()).expect_err("cancelled"));
    assert!(e.contains("cancelled"), "{e}");
}

#[wasm_bindgen_test]
fn map_cells_split_and_validate() {
    let doc = json!({
        "scenario": "table1",
        "x": { "parameter": "drag_force", "from": 0.2, "to": 1.0, "steps": 3 },
        "y": { "parameter": "harmonics[0].amplitude", "from": 2.0, "to": 6.0, "steps": 2 },
        "run": { "transient_periods": 10, "record_periods": 5 }
    })
    .to_string();
    let v = ok(validate_map(&doc));
    assert_eq!(num(&v, "cells"), 6.0);
    assert_eq!(
        get(&get(&v, "x"), "parameter").as_string().as_deref(),
        Some("pair.drag_force")
    );
    let one = ok(map_cells(&doc, 0, 6));
    let a = ok(map_cells(&doc, 0, 4));
    let b = ok(map_cells(&doc, 4, 2));
    for key in ["index", "x", "y", "threshold_ratio"] {
        assert_eq!(
            column(&one, key),
            joined(column(&a, key), column(&b, key)),
            "{key}"
        );
    }
    assert_eq!(num(&a, "count"), 4.0);
    assert!(column(&a, "threshold_ratio")[0] > 0.0);
    let bad = doc.replace("\"steps\":3", "\"steps\":0");
    let e = message(validate_map(&bad).expect_err("no steps"));
    assert!(e.starts_with("x.steps "), "{e}");
}

// ---------------------------------------------------------------- optimisation

use rattlelab::wasm::{
    initial_design_js, optimize_algorithm, optimize_preset, optimize_preset_names,
    validate_optimization,
};

/// A small problem: the Table 2 gearbox, 2 mass variables, budget 12, 20 + 10 periods.
fn small_optimization(extra: Value) -> String {
    let mut doc = json!({
        "gearbox": "table2-gearbox",
        "variables": [
            { "parameter": "stages[0].mass", "lower": 0.1, "upper": 0.4 },
            { "parameter": "stages[2].mass", "lower": 0.1, "upper": 0.4 }
        ],
        "algorithms": ["de", "sa", "ga", "sbo"],
        "budget": 12,
        "seed": 3,
        "run": { "transient_periods": 20, "record_periods": 10 },
        "sbo": { "initial_points": 6 }
    });
    if let (Some(d), Some(e)) = (doc.as_object_mut(), extra.as_object()) {
        for (k, v) in e {
            d.insert(k.clone(), v.clone());
        }
    }
    doc.to_string()
}

fn no_progress() -> js_sys::Function {
    js_sys::Function::new_with_args("done, total", "return true")
}

#[wasm_bindgen_test]
fn optimisation_presets_validate_with_display_units() {
    assert_eq!(optimize_preset_names(), vec!["optimize-table2".to_string()]);
    let text = ok(optimize_preset("optimize-table2"));
    let v = ok(validate_optimization(&text));
    let vars: Array = get(&v, "variables").dyn_into().expect("variables");
    assert_eq!(
        vars.length(),
        11,
        "X = [m; j; H]: five masses, five backlashes, H"
    );
    let first = vars.get(0);
    assert_eq!(
        get(&first, "parameter").as_string().unwrap(),
        "stages[0].mass"
    );
    assert_eq!(get(&first, "unit").as_string().unwrap(), "kg");
    let j = vars.get(5);
    assert_eq!(get(&j, "unit").as_string().unwrap(), "m");
    let display = get(&j, "display");
    assert_eq!(get(&display, "unit").as_string().unwrap(), "mm");
    assert_eq!(num(&display, "scale"), 1e-3);
    assert_eq!(num(&v, "budget"), 150.0);
    assert_eq!(num(&get(&v, "run"), "transient_periods"), 100.0);
    // The preset leaves the Kriging loop's settings to their documented defaults.
    let sbo = get(&v, "sbo");
    assert_eq!(
        get(&sbo, "correlation").as_string().as_deref(),
        Some("matern52")
    );
    assert_eq!(num(&sbo, "stop_ei_fraction"), 1e-4);
    assert_eq!(num(&sbo, "nugget"), 1e-10);
    let e = message(optimize_preset("nope").expect_err("unknown"));
    assert!(e.contains("optimize-table2"), "{e}");
}

#[wasm_bindgen_test]
fn optimisation_errors_start_with_the_field_path() {
    let cases = [
        (
            json!({ "variables": [{ "parameter": "stages[0].mass", "lower": 0.3, "upper": 0.2 }] }),
            "variables[0].upper",
        ),
        (
            json!({ "variables": [{ "parameter": "stages[0].backlash", "lower": -1e-4, "upper": 2e-4 }] }),
            "variables[0].lower",
        ),
        (
            json!({ "variables": [{ "parameter": "stages[0].size", "lower": 1, "upper": 2 }] }),
            "variables[0].parameter",
        ),
        (json!({ "budget": 3 }), "budget"),
        (json!({ "seed": 1.5 }), "seed"),
        (json!({ "algorithms": ["de", "pso"] }), "algorithms[1]"),
        (json!({ "variables": [] }), "variables"),
        (json!({ "gearbox": "nope" }), "gearbox"),
        (
            json!({ "run": { "record_periods": 0 } }),
            "run.record_periods",
        ),
    ];
    for (extra, path) in cases {
        let e =
            message(validate_optimization(&small_optimization(extra.clone())).expect_err("bad"));
        assert!(
            e.starts_with(&format!("{path} ")) || e.starts_with(&format!("{path}:")),
            "{extra}: {e}"
        );
        let e = message(
            optimize_algorithm(&small_optimization(extra.clone()), 0, &no_progress())
                .expect_err("bad"),
        );
        assert!(e.starts_with(path), "{extra}: {e}");
    }
    let e = message(validate_optimization("{ not json").expect_err("not JSON"));
    assert!(!e.is_empty());
    let e = message(
        optimize_algorithm(&small_optimization(json!({})), 4, &no_progress()).expect_err("index"),
    );
    assert!(e.starts_with("algorithm"), "{e}");
}

fn history(run: &JsValue) -> Vec<(f64, f64)> {
    let pts: Array = get(&get(run, "history"), "points")
        .dyn_into()
        .expect("points");
    pts.iter()
        .map(|p| {
            (
                num(&p, "evaluations"),
                get(&p, "best_f").as_f64().unwrap_or(f64::INFINITY),
            )
        })
        .collect()
}

#[wasm_bindgen_test]
fn each_algorithm_runs_alone_within_bounds_and_is_reproducible() {
    let json = small_optimization(json!({}));
    let init = ok(initial_design_js(&json));
    assert_eq!(floats_of(&init, "x").len(), 2);
    let initial_db = num(&init, "worst_db");
    assert!(initial_db.is_finite());
    for (index, name) in ["de", "sa", "ga", "sbo"].iter().enumerate() {
        let (cb, calls) = recorder(|_, _| JsValue::UNDEFINED);
        let run = ok(optimize_algorithm(
            &json,
            index as u32,
            cb.as_ref().unchecked_ref(),
        ));
        assert_eq!(get(&run, "algorithm").as_string().unwrap(), *name);
        let evaluations = num(&run, "evaluations");
        assert!((1.0..=12.0).contains(&evaluations), "{name}: {evaluations}");
        assert_eq!(
            calls.borrow().len() as f64,
            evaluations,
            "{name}: one call per evaluation"
        );
        assert!(calls.borrow().iter().all(|c| c.1 == 12.0));
        let best = get(&run, "best");
        let x = floats_of(&best, "x");
        assert!(x.iter().all(|v| (0.1..=0.4).contains(v)), "{name}: {x:?}");
        let totals = floats_of(&best, "totals_db");
        assert_eq!(totals.len(), 5);
        let worst = totals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        assert!((num(&best, "worst_db") - worst).abs() < 1e-9, "{name}");
        let h = history(&run);
        assert!(!h.is_empty());
        assert!(
            h.windows(2).all(|w| w[1].1 <= w[0].1 + 1e-12),
            "{name}: {h:?}"
        );
        assert!(h.windows(2).all(|w| w[1].0 >= w[0].0), "{name}: {h:?}");
        assert!(
            (h.last().unwrap().1 - num(&best, "worst_db")).abs() < 1e-6,
            "{name}"
        );
        if *name == "sbo" {
            let steps: Array = get(&run, "sbo_steps").dyn_into().expect("sbo_steps");
            for s in steps.iter() {
                assert!(num(&s, "predicted").is_finite() && num(&s, "true_value").is_finite());
            }
            assert!(get(&run, "sbo_initial").is_object());
        } else {
            assert!(get(&run, "sbo_steps").is_undefined() || get(&run, "sbo_steps").is_null());
        }
        // Same seed, same run.
        let again = ok(optimize_algorithm(&json, index as u32, &no_progress()));
        assert_eq!(floats_of(&get(&again, "best"), "x"), x, "{name}");
        assert_eq!(history(&again), h, "{name}");
    }
}

fn floats_of(obj: &JsValue, key: &str) -> Vec<f64> {
    let a: Array = get(obj, key)
        .dyn_into()
        .unwrap_or_else(|_| panic!("{key} array"));
    a.iter().map(|v| v.as_f64().expect("number")).collect()
}

#[wasm_bindgen_test]
fn optimisation_progress_false_cancels_with_the_partial_run_and_throw_fails() {
    let json = small_optimization(json!({}));
    let (cb, calls) = recorder(|done, _| JsValue::from_bool(done < 4.0));
    // A cancel is a result: the run so far, its 4 evaluations and their history.
    let run = ok(optimize_algorithm(&json, 0, cb.as_ref().unchecked_ref()));
    assert_eq!(
        get(&run, "termination").as_string().as_deref(),
        Some("Cancelled")
    );
    assert_eq!(
        get(&run, "status").as_string().as_deref(),
        Some("cancelled")
    );
    assert_eq!(num(&run, "evaluations"), 4.0);
    assert_eq!(history(&run).last().map(|p| p.0), Some(4.0));
    assert_eq!(calls.borrow().len(), 4);
    let thrower = js_sys::Function::new_with_args("done, total", "throw new Error('stop here')");
    let e = message(optimize_algorithm(&json, 3, &thrower).expect_err("threw"));
    assert!(e.contains("stop here"), "{e}");
}

#[wasm_bindgen_test]
fn a_budget_too_small_for_the_kriging_loop_is_reported_up_front() {
    let ten: Vec<Value> = (0..5)
        .flat_map(|i| {
            [
                json!({ "parameter": format!("stages[{i}].mass"), "lower": 0.1, "upper": 0.4 }),
                json!({ "parameter": format!("stages[{i}].backlash"), "lower": 5e-5, "upper": 4e-4 }),
            ]
        })
        .collect();
    let doc = json!({ "gearbox": "table2-gearbox", "variables": ten, "budget": 12 });
    let e = message(validate_optimization(&doc.to_string()).expect_err("too small"));
    assert!(e.starts_with("budget ") && e.contains("26"), "{e}");
    let doc = json!({ "gearbox": "table2-gearbox", "variables": ten, "budget": 12, "algorithms": ["de"] });
    ok(validate_optimization(&doc.to_string()));
    let e = message(
        validate_optimization(&small_optimization(
            json!({ "sbo": { "initial_points": 4 } }),
        ))
        .expect_err("too few points"),
    );
    assert!(e.starts_with("sbo.initial_points "), "{e}");
}

// ---------------------------------------------------------------- paper-figure presets

use rattlelab::wasm::figures::{figure_preset, figure_presets};

/// `v` with every number as a float, so that `0` and `0.0` compare equal.
fn as_floats(v: Value) -> Value {
    match v {
        Value::Number(n) => json!(n.as_f64().expect("finite")),
        Value::Array(a) => Value::Array(a.into_iter().map(as_floats).collect()),
        Value::Object(o) => Value::Object(o.into_iter().map(|(k, v)| (k, as_floats(v))).collect()),
        other => other,
    }
}

#[wasm_bindgen_test]
fn figure_presets_cover_the_paper_and_their_states_validate() {
    let all: Array = ok(figure_presets()).dyn_into().expect("an array");
    let ids: Vec<String> = all
        .iter()
        .map(|f| get(&f, "id").as_string().expect("id"))
        .collect();
    let paper = [
        "table1", "fig4", "fig5", "fig6a", "fig6b", "fig6c", "fig7a", "fig7b", "fig7c", "fig8",
        "fig9", "fig10", "fig11", "fig12", "fig13", "fig14", "fig17", "table2",
    ];
    assert_eq!(ids, paper);
    for f in all.iter() {
        let id = get(&f, "id").as_string().unwrap();
        for key in ["figure", "title", "panel", "assumptions"] {
            assert!(get(&f, key).is_string(), "{id}.{key}");
        }
        // JSON-compatible: plain objects that stringify to the core's preset (JavaScript has
        // one number type: 0.0 comes back as 0).
        let native = serde_json::to_value(rattlelab::figures::figure(&id).unwrap()).unwrap();
        let from_js: Value = serde_json::from_str(&json_text(&f)).expect("JSON");
        assert_eq!(as_floats(from_js), as_floats(native), "{id}");
        let state = get(&f, "state");
        match get(&f, "panel").as_string().unwrap().as_str() {
            "single" => {
                let v = ok(validate_scenario(&json_text(&get(&state, "scenario"))));
                assert!(num(&get(&v, "pair"), "mass") > 0.0, "{id}");
                let view = get(&state, "view");
                let n = num(&view, "chartPeriods");
                assert!(n.fract() == 0.0 && (1.0..=50.0).contains(&n), "{id}");
            }
            "bifurcation" => {
                let v = ok(validate_sweep(&json_text(&get(&state, "sweep"))));
                assert!(Array::from(&get(&v, "values")).length() > 10, "{id}");
            }
            "gearbox" => {
                ok(validate_gearbox(&json_text(&get(&state, "gearbox"))));
            }
            "optimisation" => {
                ok(validate_optimization(&json_text(&get(
                    &state,
                    "optimization",
                ))));
            }
            other => panic!("{id}: unexpected panel {other}"),
        }
    }
    let one = ok(figure_preset("fig6b"));
    let backlash = num(
        &get(&get(&get(&one, "state"), "scenario"), "pair"),
        "backlash",
    );
    assert_eq!(backlash, 0.15e-3);
    let e = message(figure_preset("fig15").expect_err("unknown"));
    assert!(
        e.contains("fig15") && e.contains("fig14") && e.contains("table2"),
        "{e}"
    );
}

/// The boundary's panic hook: a panic (a bug: no export panics on any input) reaches JavaScript
/// as a thrown `Error` carrying the panic's message and location, not as the bare trap
/// `RuntimeError: unreachable`. (Run last in its own right: after a panic the runtime counts one,
/// so a second panic in this instance would trap.)
/// `renderAudio` and `audioWav` of one document agree: the float32 WAV's data are the rendered
/// samples bit for bit, the header says mono 48 kHz, and a bad field throws naming it.
#[wasm_bindgen_test]
fn render_audio_and_audio_wav_agree_on_the_samples() {
    let doc = json!({ "scenario": "table1", "seconds": 0.1, "format": "float32" }).to_string();
    let r = rattlelab::wasm::render_audio(&doc).unwrap_or_else(|e| panic!("{}", message(e)));
    let samples: js_sys::Float32Array = Reflect::get(&r, &"samples".into())
        .unwrap()
        .unchecked_into();
    let samples = samples.to_vec();
    assert_eq!(samples.len(), 4800, "0.1 s at 48 kHz");
    let wav = rattlelab::wasm::audio_wav(&doc)
        .unwrap_or_else(|e| panic!("{}", message(e)))
        .to_vec();
    assert_eq!(&wav[0..4], b"RIFF");
    assert_eq!(
        u32::from_le_bytes([wav[24], wav[25], wav[26], wav[27]]),
        48_000
    );
    assert_eq!(wav.len(), 58 + 4 * 4800);
    for (k, x) in samples.iter().enumerate() {
        let at = 58 + 4 * k;
        let w = f32::from_le_bytes([wav[at], wav[at + 1], wav[at + 2], wav[at + 3]]);
        assert_eq!(w.to_bits(), x.to_bits(), "sample {k}");
    }
    assert!(
        samples.iter().any(|x| x.abs() > 0.5),
        "a sound at -1 dBFS peak"
    );
    let bad =
        json!({ "scenario": "table1", "modes": [{ "frequency": 1000, "damping": 2, "gain": 1 }] });
    let e = message(rattlelab::wasm::render_audio(&bad.to_string()).unwrap_err());
    assert!(e.starts_with("modes[0].damping must be between"), "{e}");
}

#[wasm_bindgen_test]
fn zz_a_panic_reaches_javascript_as_an_error_with_its_message() {
    std::panic::set_hook(Box::new(rattlelab::wasm::panic_hook));
    let f = Closure::<dyn Fn()>::new(|| panic!("a deliberate panic at the edge"));
    let thrown = f
        .as_ref()
        .unchecked_ref::<js_sys::Function>()
        .call0(&JsValue::NULL)
        .expect_err("the panic is thrown to the caller");
    let e = thrown
        .dyn_into::<js_sys::Error>()
        .expect("an Error, not a trap");
    assert!(
        e.dyn_ref::<js_sys::WebAssembly::RuntimeError>().is_none(),
        "a trap"
    );
    let text = String::from(e.message());
    assert!(
        text.starts_with("rattlelab: internal error")
            && text.contains("a deliberate panic at the edge"),
        "{text}"
    );
    assert!(text.contains("node.rs"), "the location is named: {text}");
}
