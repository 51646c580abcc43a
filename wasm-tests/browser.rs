//! wasm tests that need a document (canvas charts), run in headless Chromium (wasm32 only).
//!
//! They draw the Table 1 time response with `drawTimeResponse` on a real `<canvas>` and read the
//! pixels back, so a chart that silently draws nothing (or one colour) fails; the same for the
//! gearbox totals chart of the Table 2 preset with `drawGearboxTotals`.
#![cfg(target_arch = "wasm32")]

use rattlelab::wasm::WasmError;
use rattlelab::wasm::{basins_svg_js, draw_basins_js, draw_multipliers_js, multipliers_svg_js};
use rattlelab::wasm::{
    draw_bifurcation_js, draw_phase_map_js, draw_poincare_map_js, draw_regime_map_js,
    draw_spectrum_js, map_cells, maps, spectrum, sweep_continuation, sweep_preset,
};
use rattlelab::wasm::{
    draw_gearbox_totals_js, draw_time_response_js, gearbox, gearbox_preset, preset, simulate_series,
};
use rattlelab::wasm::{draw_trace_js, harmonics_from_trace};
use std::collections::HashSet;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

wasm_bindgen_test_configure!(run_in_browser);

// The page's own decoder of the typed batch results (www/lib/batch.js, an ES module with no
// imports), so the chart is fed what the page feeds it.
#[wasm_bindgen(module = "/www/lib/batch.js")]
extern "C" {
    #[wasm_bindgen(js_name = decodeMapCells)]
    fn decode_map_cells(columns: &JsValue) -> JsValue;
}

const W: u32 = 900;
const H: u32 = 450;

fn message(e: WasmError) -> String {
    let v: JsValue = e.into();
    v.dyn_into::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .unwrap_or_else(|v| format!("not an Error: {v:?}"))
}

fn canvas() -> HtmlCanvasElement {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .expect("a document");
    let canvas: HtmlCanvasElement = document
        .create_element("canvas")
        .expect("create canvas")
        .dyn_into()
        .expect("a canvas element");
    canvas.set_width(W);
    canvas.set_height(H);
    document
        .body()
        .expect("a body")
        .append_child(&canvas)
        .expect("attach canvas");
    canvas
}

fn pixels(canvas: &HtmlCanvasElement) -> Vec<u8> {
    let ctx: CanvasRenderingContext2d = canvas
        .get_context("2d")
        .expect("get_context")
        .expect("a 2d context")
        .dyn_into()
        .expect("CanvasRenderingContext2d");
    ctx.get_image_data(0.0, 0.0, f64::from(W), f64::from(H))
        .expect("getImageData")
        .data()
        .0
}

/// Whether some pixel is within `tol` of `rgb` in every channel.
fn has_colour(px: &[u8], rgb: (u8, u8, u8), tol: u8) -> bool {
    px.chunks_exact(4).any(|p| {
        p[0].abs_diff(rgb.0) <= tol && p[1].abs_diff(rgb.1) <= tol && p[2].abs_diff(rgb.2) <= tol
    })
}

#[wasm_bindgen_test]
fn draws_the_table1_time_response_on_a_canvas() {
    let json = preset("table1").unwrap_or_else(|e| panic!("{}", message(e)));
    let series = simulate_series(&json, 3, 400).unwrap_or_else(|e| panic!("{}", message(e)));
    let canvas = canvas();
    draw_time_response_js(canvas.clone(), series, None, JsValue::UNDEFINED)
        .unwrap_or_else(|e| panic!("{}", message(e)));

    let px = pixels(&canvas);
    assert_eq!(px.len(), (W * H * 4) as usize);
    let background = px
        .chunks_exact(4)
        .filter(|p| p[0] == 255 && p[1] == 255 && p[2] == 255)
        .count();
    let total = (W * H) as usize;
    assert!(background > total / 2, "the chart has a white background");
    let drawn = total - background;
    assert!(
        drawn > total / 50,
        "only {drawn} of {total} pixels are not background"
    );
    let colours: HashSet<[u8; 3]> = px.chunks_exact(4).map(|p| [p[0], p[1], p[2]]).collect();
    assert!(colours.len() > 10, "only {} colours drawn", colours.len());
    // The idler trace (blue) and impact markers of both flanks (red, orange) are all there.
    assert!(has_colour(&px, (31, 94, 168), 6), "no idler trace");
    assert!(
        has_colour(&px, (200, 40, 40), 6),
        "no flank-0 impact marker"
    );
    assert!(
        has_colour(&px, (230, 140, 0), 6),
        "no flank-1 impact marker"
    );
    canvas.remove();
}

#[wasm_bindgen_test]
fn a_bad_series_object_is_an_error_naming_the_field() {
    let canvas = canvas();
    let e = message(
        draw_time_response_js(
            canvas.clone(),
            js_sys::Object::new().into(),
            None,
            JsValue::UNDEFINED,
        )
        .expect_err("empty object"),
    );
    assert!(e.contains("impactT"), "{e}");
    let e = message(
        draw_time_response_js(canvas.clone(), JsValue::from(3), None, JsValue::UNDEFINED)
            .expect_err("number"),
    );
    assert!(e.contains("simulateSeries"), "{e}");
    canvas.remove();
}

#[wasm_bindgen_test]
fn draws_the_table2_gearbox_totals_on_a_canvas() {
    let json = gearbox_preset("table2-gearbox").unwrap_or_else(|e| panic!("{}", message(e)));
    let result = gearbox(&json).unwrap_or_else(|e| panic!("{}", message(e)));
    let canvas = canvas();
    let frames = draw_gearbox_totals_js(canvas.clone(), result, None, JsValue::UNDEFINED)
        .unwrap_or_else(|e| panic!("{}", message(e)));

    let px = pixels(&canvas);
    let total = (W * H) as usize;
    let background = px
        .chunks_exact(4)
        .filter(|p| p[0] == 255 && p[1] == 255 && p[2] == 255)
        .count();
    assert!(background > total / 4, "the chart has a white background");
    let drawn = total - background;
    assert!(drawn > total / 10, "only {drawn} of {total} pixels drawn");
    let colours: HashSet<[u8; 3]> = px.chunks_exact(4).map(|p| [p[0], p[1], p[2]]).collect();
    assert!(colours.len() > 10, "only {} colours drawn", colours.len());
    // Every stage's idler bars and the worst case's red outline are there.
    for stage in 1..=5 {
        let c = rattlelab::chart::gearbox::stage_colour(stage);
        assert!(
            has_colour(&px, (c.0, c.1, c.2), 4),
            "no bar of stage {stage}"
        );
    }
    let red = rattlelab::chart::gearbox::WORST_LINE;
    assert!(
        has_colour(&px, (red.0, red.1, red.2), 6),
        "no worst-case outline"
    );

    // One plot frame, as every draw export returns (zoom and read-outs map the pointer with it):
    // the 5 speeds' categories centred at x = 1 … 5, on the axis 0.5 … 5.5.
    let frames: js_sys::Array = frames.dyn_into().expect("an array of frames");
    assert_eq!(frames.length(), 1);
    let frame = frames.get(0);
    let get = |o: &JsValue, k: &str| js_sys::Reflect::get(o, &JsValue::from_str(k)).ok();
    let x: js_sys::Array = get(&frame, "x").expect("x").dyn_into().expect("[lo, hi]");
    assert_eq!(
        (x.get(0).as_f64(), x.get(1).as_f64()),
        (Some(0.5), Some(5.5))
    );
    let width = get(&frame, "width").and_then(|v| v.as_f64()).unwrap_or(0.0);
    assert!(width > 0.0 && width < f64::from(W));
    // On it, the bars' pixel boxes: 5 totals and 20 idlers, inside the canvas.
    let regions: js_sys::Array = get(&frame, "bars")
        .expect("bars")
        .dyn_into()
        .expect("an array of regions");
    assert_eq!(regions.length(), 25);
    for r in regions.iter() {
        let n = |k: &str| {
            js_sys::Reflect::get(&r, &JsValue::from_str(k))
                .ok()
                .and_then(|v| v.as_f64())
                .unwrap_or(f64::NAN)
        };
        assert!(n("x0") >= 0.0 && n("x1") <= f64::from(W) && n("x0") < n("x1"));
        assert!(n("y0") >= 0.0 && n("y1") <= f64::from(H) && n("y0") < n("y1"));
    }

    let e = message(
        draw_gearbox_totals_js(canvas.clone(), JsValue::from(3), None, JsValue::UNDEFINED)
            .expect_err("not a result"),
    );
    assert!(e.contains("gearbox"), "{e}");
    canvas.remove();
}

/// Drawn (non-white) pixels and distinct colours of a canvas.
fn stats(canvas: &HtmlCanvasElement) -> (usize, usize) {
    let px = pixels(canvas);
    let drawn = px
        .chunks_exact(4)
        .filter(|p| !(p[0] == 255 && p[1] == 255 && p[2] == 255))
        .count();
    let colours: HashSet<[u8; 3]> = px.chunks_exact(4).map(|p| [p[0], p[1], p[2]]).collect();
    (drawn, colours.len())
}

fn assert_drawn(name: &str, canvas: &HtmlCanvasElement, min_fraction: usize) {
    let (drawn, colours) = stats(canvas);
    let total = (W * H) as usize;
    assert!(
        drawn > total / min_fraction,
        "{name}: only {drawn} of {total} pixels drawn"
    );
    assert!(colours > 10, "{name}: only {colours} colours");
}

#[wasm_bindgen_test]
fn draws_the_phase_poincare_and_spectrum_charts() {
    let json = preset("table1").unwrap_or_else(|e| panic!("{}", message(e)));
    let m = maps(&json, 100).unwrap_or_else(|e| panic!("{}", message(e)));
    let canvas = canvas();
    for coords in ["gap", "idler"] {
        draw_phase_map_js(canvas.clone(), m.clone(), coords, None, JsValue::UNDEFINED)
            .unwrap_or_else(|e| panic!("{}", message(e)));
        assert_drawn(coords, &canvas, 50);
        assert!(
            has_colour(&pixels(&canvas), (31, 94, 168), 6),
            "{coords}: no trajectory"
        );
    }
    draw_poincare_map_js(canvas.clone(), m.clone(), None, JsValue::UNDEFINED)
        .unwrap_or_else(|e| panic!("{}", message(e)));
    assert_drawn("poincare", &canvas, 50);
    assert!(
        has_colour(&pixels(&canvas), (200, 40, 40), 6),
        "no strobe or flank-0 points"
    );
    let spec =
        spectrum(&json, "displacement", None, 256, 6).unwrap_or_else(|e| panic!("{}", message(e)));
    draw_spectrum_js(canvas.clone(), spec, None, None, JsValue::UNDEFINED)
        .unwrap_or_else(|e| panic!("{}", message(e)));
    assert_drawn("spectrum", &canvas, 50);
    let e = message(
        draw_phase_map_js(canvas.clone(), m, "polar", None, JsValue::UNDEFINED)
            .expect_err("bad coords"),
    );
    assert!(e.contains("coords"), "{e}");
    let e = message(
        draw_spectrum_js(
            canvas.clone(),
            JsValue::from(1),
            None,
            None,
            JsValue::UNDEFINED,
        )
        .expect_err("bad"),
    );
    assert!(e.contains("signal"), "{e}");
    canvas.remove();
}

#[wasm_bindgen_test]
fn draws_the_bifurcation_diagram_and_the_regime_map() {
    let mut doc: serde_json::Value = serde_json::from_str(
        &sweep_preset("sweep-amplitude").unwrap_or_else(|e| panic!("{}", message(e))),
    )
    .expect("json");
    doc["steps"] = serde_json::json!(12);
    doc["start"] = serde_json::json!("continuation");
    doc["direction"] = serde_json::json!("both");
    doc["run"] = serde_json::json!({ "transient_periods": 20, "record_periods": 10 });
    let noop = Closure::<dyn FnMut(f64, f64) -> JsValue>::new(|_, _| JsValue::TRUE);
    let result = sweep_continuation(&doc.to_string(), noop.as_ref().unchecked_ref())
        .unwrap_or_else(|e| panic!("{}", message(e)));
    let canvas = canvas();
    for (q, c) in [("intensity", "branch"), ("displacement", "motion")] {
        draw_bifurcation_js(
            canvas.clone(),
            result.clone(),
            q,
            c,
            None,
            JsValue::UNDEFINED,
        )
        .unwrap_or_else(|e| panic!("{}", message(e)));
        assert_drawn(q, &canvas, 100);
    }
    draw_bifurcation_js(
        canvas.clone(),
        result.clone(),
        "intensity",
        "branch",
        None,
        JsValue::UNDEFINED,
    )
    .unwrap_or_else(|e| panic!("{}", message(e)));
    let px = pixels(&canvas);
    let (f, b) = (
        rattlelab::chart::bifurcation::FORWARD,
        rattlelab::chart::bifurcation::BACKWARD,
    );
    assert!(has_colour(&px, (f.0, f.1, f.2), 4), "no forward points");
    assert!(has_colour(&px, (b.0, b.1, b.2), 4), "no backward points");
    let e = message(
        draw_bifurcation_js(
            canvas.clone(),
            result,
            "I",
            "branch",
            None,
            JsValue::UNDEFINED,
        )
        .expect_err("bad quantity"),
    );
    assert!(e.contains("quantity"), "{e}");

    let map = serde_json::json!({
        "scenario": "table1",
        "x": { "parameter": "drag_force", "from": 0.2, "to": 2.0, "steps": 4 },
        "y": { "parameter": "harmonics[0].amplitude", "from": 2.0, "to": 8.0, "steps": 3 },
        "run": { "transient_periods": 10, "record_periods": 5 }
    })
    .to_string();
    let cells =
        decode_map_cells(&map_cells(&map, 0, 12).unwrap_or_else(|e| panic!("{}", message(e))));
    let data = js_sys::Object::new();
    let set = |k: &str, v: &JsValue| {
        js_sys::Reflect::set(&data, &JsValue::from_str(k), v).expect("set");
    };
    let params = js_sys::Array::of2(
        &"pair.drag_force".into(),
        &"excitation.harmonics[0].amplitude".into(),
    );
    set("parameters", &params.into());
    let xs: js_sys::Array = [0.2, 0.8, 1.4, 2.0]
        .iter()
        .map(|v| JsValue::from_f64(*v))
        .collect();
    let ys: js_sys::Array = [2.0, 5.0, 8.0]
        .iter()
        .map(|v| JsValue::from_f64(*v))
        .collect();
    set("x", &xs.into());
    set("y", &ys.into());
    let cells: js_sys::Array = cells.dyn_into().expect("cells");
    cells.set(5, JsValue::NULL); // a pending cell
    set("cells", &cells.into());
    for metric in ["impacts", "period", "lyapunov", "intensity"] {
        draw_regime_map_js(
            canvas.clone(),
            data.clone().into(),
            metric,
            None,
            JsValue::UNDEFINED,
        )
        .unwrap_or_else(|e| panic!("{metric}: {}", message(e)));
        assert_drawn(metric, &canvas, 5);
        assert!(
            has_colour(&pixels(&canvas), (0, 0, 0), 2),
            "{metric}: no threshold line"
        );
    }
    let e = message(
        draw_regime_map_js(
            canvas.clone(),
            data.into(),
            "colour",
            None,
            JsValue::UNDEFINED,
        )
        .expect_err("bad metric"),
    );
    assert!(e.contains("metric"), "{e}");
    canvas.remove();
}

// ---------------------------------------------------------------- optimisation charts

fn js(text: &str) -> JsValue {
    js_sys::JSON::parse(text).expect("JSON")
}

fn distinct_colours(px: &[u8]) -> usize {
    px.chunks_exact(4)
        .map(|p| (p[0] / 16, p[1] / 16, p[2] / 16))
        .collect::<HashSet<_>>()
        .len()
}

#[wasm_bindgen_test]
fn draws_the_optimisation_charts_in_colour() {
    use rattlelab::wasm::{draw_convergence_js, draw_design_totals_js, draw_kriging_fit_js};
    let hist = |alg: &str, v: &[(u32, f64)]| {
        let pts: Vec<String> = v
            .iter()
            .enumerate()
            .map(|(k, (e, f))| {
                format!(r#"{{"iteration":{k},"evaluations":{e},"best_f":{f},"best_violation":0}}"#)
            })
            .collect();
        format!(
            r#"{{"algorithm":"{alg}","history":{{"points":[{}]}}}}"#,
            pts.join(",")
        )
    };
    let conv = format!(
        r#"{{"initial_db":80,"runs":[{},{},{},{}]}}"#,
        hist("de", &[(4, 79.5), (8, 78.0), (12, 77.5)]),
        hist("sa", &[(1, 80.0), (6, 78.8), (12, 78.1)]),
        hist("ga", &[(4, 79.0), (12, 77.8)]),
        hist("sbo", &[(6, 78.5), (9, 77.2), (12, 76.9)])
    );
    let c = canvas();
    draw_convergence_js(c.clone(), js(&conv), None, JsValue::UNDEFINED)
        .unwrap_or_else(|e| panic!("{}", message(e)));
    let px = pixels(&c);
    // The Okabe–Ito colours of DE, SA, the GA and the Kriging loop (src/chart/optim.rs).
    for rgb in [(0, 114, 178), (230, 159, 0), (0, 158, 115), (213, 94, 0)] {
        assert!(has_colour(&px, rgb, 12), "convergence: no {rgb:?}");
    }

    let fit = r#"{"steps":[
        {"predicted":78.0,"predicted_std":0.3,"true_value":78.2,"loo_rmse":0.4},
        {"predicted":77.5,"predicted_std":0.2,"true_value":77.4,"loo_rmse":0.3},
        {"predicted":77.0,"predicted_std":0.1,"true_value":77.1,"loo_rmse":0.2}]}"#;
    let c = canvas();
    draw_kriging_fit_js(c.clone(), js(fit), None, JsValue::UNDEFINED)
        .unwrap_or_else(|e| panic!("{}", message(e)));
    let px = pixels(&c);
    assert!(distinct_colours(&px) >= 5, "kriging fit is nearly blank");

    let totals = r#"{"initial":[78,80,79,77,76],"best":[76,77.5,77,76,75],"label":"best: DE"}"#;
    let c = canvas();
    draw_design_totals_js(c.clone(), js(totals), None, JsValue::UNDEFINED)
        .unwrap_or_else(|e| panic!("{}", message(e)));
    let px = pixels(&c);
    assert!(has_colour(&px, (140, 150, 165), 6), "no initial bars");
    assert!(has_colour(&px, (30, 140, 90), 6), "no best bars");

    let e = message(
        draw_design_totals_js(canvas(), js(r#"{"initial":[1]}"#), None, JsValue::UNDEFINED)
            .expect_err("bad"),
    );
    assert!(e.starts_with("data: "), "{e}");
}

// ---------------------------------------------------------------- frames, pixel ratio, SVG

use rattlelab::wasm::{
    bifurcation_svg_js, convergence_svg_js, design_totals_svg_js, draw_convergence_js,
    draw_design_totals_js, draw_kriging_fit_js, draw_statistics_js, gearbox_totals_svg_js,
    kriging_fit_svg_js, phase_map_svg_js, poincare_map_svg_js, regime_map_svg_js, spectrum_svg_js,
    statistics_svg_js, time_response_svg_js,
};
use rattlelab::wasm::{campbell_svg_js, draw_campbell_js, draw_runup_js, runup_svg_js};

/// A canvas of `w` × `h` pixels attached to the page.
fn sized_canvas(w: u32, h: u32) -> HtmlCanvasElement {
    let c = canvas();
    c.set_width(w);
    c.set_height(h);
    c
}

/// The data of every chart, built once per test.
struct Fixtures {
    series: JsValue,
    maps: JsValue,
    spectrum: JsValue,
    bifurcation: JsValue,
    regime: JsValue,
    gearbox: JsValue,
    convergence: JsValue,
    statistics: JsValue,
    kriging: JsValue,
    design: JsValue,
    continued: JsValue,
    basins: JsValue,
    runup: JsValue,
    campbell: JsValue,
}

fn fixtures() -> Fixtures {
    let json = preset("table1").unwrap_or_else(|e| panic!("{}", message(e)));
    let ok = |r: Result<JsValue, WasmError>| r.unwrap_or_else(|e| panic!("{}", message(e)));
    let point = |v: f64, i: f64| {
        format!(
            r#"{{"value":{v},"intensity":[{i},{}],"x":[0.0,0.0001],"motion":{{"class":"periodic"}}}}"#,
            2.0 * i
        )
    };
    let bifurcation = format!(
        r#"{{"parameter":"pair.backlash","from":0.0001,"to":0.0005,"branches":[
            {{"direction":"forward","points":[{},{},{}]}},
            {{"direction":"backward","points":[{},{}]}}]}}"#,
        point(1e-4, 0.002),
        point(3e-4, 0.004),
        point(5e-4, 0.003),
        point(4e-4, 0.005),
        point(2e-4, 0.001)
    );
    let cell = |k: usize| {
        format!(
            r#"{{"motion":{{"class":"periodic","impacts_per_period":{k},"period":1,
                "lyapunov_per_period":-0.5,"max_abs_intensity":0.00{k}}},"threshold_ratio":{}}}"#,
            0.5 + 0.25 * k as f64
        )
    };
    let cells: Vec<String> = (0..6).map(cell).collect();
    let regime = format!(
        r#"{{"parameters":["pair.drag_force","excitation.harmonics[0].amplitude"],
            "x":[0.2,1.1,2.0],"y":[2.0,8.0],"cells":[{}]}}"#,
        cells.join(",")
    );
    let idler = |stage: usize, name: &str, db: f64| {
        format!(r#"{{"stage":{stage},"name":"{name}","level_db":{db}}}"#)
    };
    let gearbox = format!(
        r#"{{"speeds":[
            {{"speed":1,"total_db":72.5,"idlers":[{},{}],"dominant_stage":2}},
            {{"speed":2,"total_db":74.0,"idlers":[{},{}],"dominant_stage":3}},
            {{"speed":3,"total_db":71.0,"idlers":[{},{}],"dominant_stage":1}}],
            "worst_speed":2}}"#,
        idler(2, "2nd", 70.0),
        idler(3, "3rd", 68.0),
        idler(1, "1st", 69.0),
        idler(3, "3rd", 72.0),
        idler(1, "1st", 70.5),
        idler(2, "2nd", 66.0)
    );
    Fixtures {
        series: ok(simulate_series(&json, 2, 200)),
        maps: ok(maps(&json, 100)),
        spectrum: ok(spectrum(&json, "displacement", None, 256, 6)),
        bifurcation: js(&bifurcation),
        regime: js(&regime),
        gearbox: js(&gearbox),
        convergence: js(r#"{"initial_db":80,"runs":[
            {"algorithm":"de","history":{"points":[{"evaluations":4,"best_f":79.5},{"evaluations":12,"best_f":77.5}]}},
            {"algorithm":"sbo","history":{"points":[{"evaluations":6,"best_f":78.5},{"evaluations":12,"best_f":76.9}]}}]}"#),
        kriging: js(r#"{"steps":[
            {"predicted":78.0,"predicted_std":0.3,"true_value":78.2,"loo_rmse":0.4},
            {"predicted":77.5,"predicted_std":0.2,"true_value":77.4,"loo_rmse":0.3}]}"#),
        design: js(r#"{"initial":[78,80,79],"best":[76,77.5,77],"label":"best: DE"}"#),
        continued: js(
            r#"{"parameter":"excitation.harmonics[0].amplitude","branches":[{"period":1,"points":[
            {"value":3.0,"stable":true,"multipliers":[[-0.1,0.49],[-0.1,-0.49]],"intensities":[0.08],"x":[0.0001]},
            {"value":3.5,"stable":true,"multipliers":[[-0.6,0.0],[-0.41,0.0]],"intensities":[0.08],"x":[0.0002]},
            {"value":4.0,"stable":false,"multipliers":[[-1.4,0.0],[-0.18,0.0]],"intensities":[0.08],"x":[0.0003]}]}],
            "bifurcations":[{"kind":"period_doubling","value":3.888,"period":1,"branch":0,"multipliers":[[-1.0,0.0],[-0.25,0.0]]}]}"#,
        ),
        basins: js(
            r#"{"z":[0.0,0.001,0.002],"z_dot":[-0.05,0.05],"cells":[0,1,1,0,null,2],
            "attractors":[{"index":0,"period":1,"impacts_per_period":14,"sticks":true},
                          {"index":1,"period":1,"impacts_per_period":1,"sticks":false}]}"#,
        ),
        runup: js(r#"{"points":[
            {"rpm":1000,"speeds":[{"speed":1,"total_db":70,"idlers":[{"stage":2,"metrics":{"dissipated_power_w":0.002}}]}]},
            {"rpm":2000,"speeds":[{"speed":1,"total_db":72,"idlers":[{"stage":2,"metrics":{"dissipated_power_w":0.005}}]}]}]}"#),
        campbell: js(r#"{"rpm":[1000,2000],"frequency_hz":[0,20,40,60,80],
            "amplitude":[[0,1e-5,1e-4,1e-6,0],[0,1e-6,1e-5,1e-4,1e-6]],"unit":"m","orders":[2,4]}"#),
        statistics: js(r#"{"initial_db":80,"evaluations":[6,12],"algorithms":[
            {"algorithm":"de","runs":3,"final":{"q1":77.2,"median":77.5,"q3":77.9},
             "median":[79.0,77.5],"q1":[78.6,77.2],"q3":[79.4,77.9]}]}"#),
    }
}

/// The charts, by their JS draw names.
const CHARTS: [&str; 15] = [
    "drawTimeResponse",
    "drawPhaseMap",
    "drawPoincareMap",
    "drawSpectrum",
    "drawBifurcation",
    "drawRegimeMap",
    "drawGearboxTotals",
    "drawOptimizationConvergence",
    "drawOptimizationStatistics",
    "drawKrigingFit",
    "drawDesignTotals",
    "drawMultipliers",
    "drawBasins",
    "drawRunup",
    "drawCampbell",
];

/// Calls the draw export `name` as JavaScript would, with `pixel_ratio` as its last argument.
fn draw(
    f: &Fixtures,
    name: &str,
    c: &HtmlCanvasElement,
    pixel_ratio: Option<f64>,
) -> Result<JsValue, WasmError> {
    let c = c.clone();
    let r = pixel_ratio;
    match name {
        "drawTimeResponse" => draw_time_response_js(c, f.series.clone(), r, JsValue::UNDEFINED),
        "drawPhaseMap" => draw_phase_map_js(c, f.maps.clone(), "gap", r, JsValue::UNDEFINED),
        "drawPoincareMap" => draw_poincare_map_js(c, f.maps.clone(), r, JsValue::UNDEFINED),
        "drawSpectrum" => draw_spectrum_js(c, f.spectrum.clone(), None, r, JsValue::UNDEFINED),
        "drawBifurcation" => draw_bifurcation_js(
            c,
            f.bifurcation.clone(),
            "intensity",
            "branch",
            r,
            JsValue::UNDEFINED,
        ),
        "drawRegimeMap" => {
            draw_regime_map_js(c, f.regime.clone(), "impacts", r, JsValue::UNDEFINED)
        }
        "drawGearboxTotals" => draw_gearbox_totals_js(c, f.gearbox.clone(), r, JsValue::UNDEFINED),
        "drawOptimizationConvergence" => {
            draw_convergence_js(c, f.convergence.clone(), r, JsValue::UNDEFINED)
        }
        "drawOptimizationStatistics" => {
            draw_statistics_js(c, f.statistics.clone(), r, JsValue::UNDEFINED)
        }
        "drawKrigingFit" => draw_kriging_fit_js(c, f.kriging.clone(), r, JsValue::UNDEFINED),
        "drawDesignTotals" => draw_design_totals_js(c, f.design.clone(), r, JsValue::UNDEFINED),
        "drawMultipliers" => draw_multipliers_js(c, f.continued.clone(), r, JsValue::UNDEFINED),
        "drawBasins" => draw_basins_js(c, f.basins.clone(), r, JsValue::UNDEFINED),
        "drawRunup" => draw_runup_js(c, f.runup.clone(), "power", r, JsValue::UNDEFINED),
        "drawCampbell" => draw_campbell_js(c, f.campbell.clone(), "db", r, JsValue::UNDEFINED),
        other => panic!("no chart {other}"),
    }
}

/// The SVG twin of the draw export `name`, and the axis unit texts its chart must show.
fn svg(f: &Fixtures, name: &str, w: u32, h: u32) -> (Result<String, WasmError>, [&'static str; 2]) {
    match name {
        "drawTimeResponse" => (
            time_response_svg_js(f.series.clone(), w, h, JsValue::UNDEFINED),
            ["t (ms)", "displacement (mm)"],
        ),
        "drawPhaseMap" => (
            phase_map_svg_js(f.maps.clone(), "gap", w, h, JsValue::UNDEFINED),
            ["gap z = x − y (mm)", "gap rate ż (mm/s)"],
        ),
        "drawPoincareMap" => (
            poincare_map_svg_js(f.maps.clone(), w, h, JsValue::UNDEFINED),
            ["gap z (mm)", "impact phase t mod T (ms)"],
        ),
        "drawSpectrum" => (
            spectrum_svg_js(f.spectrum.clone(), None, w, h, JsValue::UNDEFINED),
            ["frequency (Hz)", "amplitude (mm)"],
        ),
        "drawBifurcation" => (
            bifurcation_svg_js(
                f.bifurcation.clone(),
                "intensity",
                "branch",
                w,
                h,
                JsValue::UNDEFINED,
            ),
            ["backlash j (mm)", "impact intensity I (N·s)"],
        ),
        "drawRegimeMap" => (
            regime_map_svg_js(f.regime.clone(), "impacts", w, h, JsValue::UNDEFINED),
            ["drag force F (N)", "amplitude H of harmonic 1 (rad/s)"],
        ),
        "drawGearboxTotals" => (
            gearbox_totals_svg_js(f.gearbox.clone(), w, h, JsValue::UNDEFINED),
            ["working speed", "total sound pressure level (dB)"],
        ),
        "drawOptimizationConvergence" => (
            convergence_svg_js(f.convergence.clone(), w, h, JsValue::UNDEFINED),
            ["true evaluations of Y_r", "best Y_r (dB)"],
        ),
        "drawOptimizationStatistics" => (
            statistics_svg_js(f.statistics.clone(), w, h, JsValue::UNDEFINED),
            ["true evaluations of Y_r", "best Y_r so far (dB)"],
        ),
        "drawKrigingFit" => (
            kriging_fit_svg_js(f.kriging.clone(), w, h, JsValue::UNDEFINED),
            ["true Y_r (dB)", "Kriging prediction (dB)"],
        ),
        "drawDesignTotals" => (
            design_totals_svg_js(f.design.clone(), w, h, JsValue::UNDEFINED),
            ["working speed", "total l_psum (dB)"],
        ),
        "drawMultipliers" => (
            multipliers_svg_js(f.continued.clone(), w, h, JsValue::UNDEFINED),
            ["Re μ (–)", "Im μ (–)"],
        ),
        "drawBasins" => (
            basins_svg_js(f.basins.clone(), w, h, JsValue::UNDEFINED),
            ["initial gap z₀ (mm)", "initial gap rate ż₀ (mm/s)"],
        ),
        "drawRunup" => (
            runup_svg_js(f.runup.clone(), "power", w, h, JsValue::UNDEFINED),
            ["engine speed (rpm)", "dissipated impact power (mW)"],
        ),
        "drawCampbell" => (
            campbell_svg_js(f.campbell.clone(), "db", w, h, JsValue::UNDEFINED),
            ["engine speed (rpm)", "frequency (Hz)"],
        ),
        other => panic!("no chart {other}"),
    }
}

/// A returned JS value as JSON.
fn json(v: &JsValue) -> serde_json::Value {
    let text: String = js_sys::JSON::stringify(v).expect("stringify").into();
    serde_json::from_str(&text).expect("JSON")
}

#[wasm_bindgen_test]
fn every_chart_exports_svg_of_the_asked_size_with_its_axis_units() {
    let f = fixtures();
    let (w, h) = (720, 380);
    for name in CHARTS {
        let (doc, units) = svg(&f, name, w, h);
        let doc = doc.unwrap_or_else(|e| panic!("{name}: {}", message(e)));
        assert!(doc.starts_with("<svg"), "{name}: not an SVG document");
        let head = doc.split('>').next().unwrap_or("");
        assert!(
            head.contains(&format!("width=\"{w}\"")) && head.contains(&format!("height=\"{h}\"")),
            "{name}: {head}"
        );
        for unit in units {
            assert!(doc.contains(unit), "{name}: no axis text {unit:?}");
        }
        // The frames the canvas draw returns name the same axes as drawn.
        if name != "drawGearboxTotals" {
            let frames = json(&draw(&f, name, &sized_canvas(w, h), None).expect("draws"));
            for frame in frames.as_array().expect("frames") {
                for key in ["xLabel", "yLabel"] {
                    let label = frame[key].as_str().expect("label");
                    assert!(doc.contains(label), "{name}: {key} {label:?} not drawn");
                }
            }
        }
    }
    // The SVG exports check their arguments as the draw exports do.
    let e = message(
        time_response_svg_js(JsValue::from(3), w, h, JsValue::UNDEFINED).expect_err("bad series"),
    );
    assert!(e.contains("simulateSeries"), "{e}");
    let e = message(
        bifurcation_svg_js(
            f.bifurcation.clone(),
            "I",
            "branch",
            w,
            h,
            JsValue::UNDEFINED,
        )
        .expect_err("quantity"),
    );
    assert!(e.contains("quantity"), "{e}");
    let e = message(
        regime_map_svg_js(f.regime.clone(), "colour", w, h, JsValue::UNDEFINED)
            .expect_err("metric"),
    );
    assert!(e.contains("metric"), "{e}");
    let e = message(
        time_response_svg_js(f.series.clone(), 0, h, JsValue::UNDEFINED).expect_err("no width"),
    );
    assert!(e.starts_with("width must be"), "{e}");
    let e = message(
        regime_map_svg_js(f.regime.clone(), "period", w, 100, JsValue::UNDEFINED)
            .expect_err("too low"),
    );
    assert!(e.starts_with("height must be"), "{e}");
}

/// A frame's box as numbers: left, top, width, height.
fn frame_box(frame: &serde_json::Value) -> [f64; 4] {
    ["left", "top", "width", "height"].map(|k| frame[k].as_f64().expect("number"))
}

#[wasm_bindgen_test]
fn pixel_ratio_two_lays_out_in_css_pixels_like_ratio_one() {
    let f = fixtures();
    let (w, h) = (800u32, 420u32);
    for name in CHARTS {
        let one = sized_canvas(w, h);
        let two = sized_canvas(2 * w, 2 * h);
        let a = json(&draw(&f, name, &one, None).unwrap_or_else(|e| panic!("{}", message(e))));
        let b = json(&draw(&f, name, &two, Some(2.0)).unwrap_or_else(|e| panic!("{}", message(e))));
        let (a, b) = (a.as_array().expect("array"), b.as_array().expect("array"));
        assert!(
            !a.is_empty() && a.len() == b.len(),
            "{name}: {a:?} vs {b:?}"
        );
        for (p, q) in a.iter().zip(b) {
            if name == "drawGearboxTotals" {
                // Its frame carries the bar boxes: in CSS px, inside the CSS size, as at ratio 1
                // within a pixel.
                let (pb, qb) = (p["bars"].as_array(), q["bars"].as_array());
                let (pb, qb) = (pb.expect("bars"), qb.expect("bars"));
                assert!(!pb.is_empty() && pb.len() == qb.len());
                for (p, q) in pb.iter().zip(qb) {
                    assert_eq!((&p["speed"], &p["stage"]), (&q["speed"], &q["stage"]));
                    for k in ["x0", "y0", "x1", "y1"] {
                        let (u, v) = (p[k].as_f64().expect("px"), q[k].as_f64().expect("px"));
                        assert!((u - v).abs() <= 1.0, "{name}: {k} {u} vs {v}");
                    }
                    assert!(q["x1"].as_f64() <= Some(f64::from(w)));
                    assert!(q["y1"].as_f64() <= Some(f64::from(h)));
                }
            }
            let (pb, qb) = (frame_box(p), frame_box(q));
            for (u, v) in pb.iter().zip(&qb) {
                assert!((u - v).abs() <= 1.0, "{name}: {pb:?} vs {qb:?}");
            }
            assert!(qb[0] >= 0.0 && qb[1] >= 0.0 && qb[2] > 0.0 && qb[3] > 0.0);
            assert!(
                qb[0] + qb[2] <= f64::from(w) && qb[1] + qb[3] <= f64::from(h),
                "{name}: {qb:?} outside {w} × {h}"
            );
            // The same data ranges and labels: only the pixels changed.
            for k in ["x", "y", "xLabel", "yLabel", "xCategories"] {
                assert_eq!(p[k], q[k], "{name}: {k}");
            }
        }
        // The chart covers the whole 2W × 2H canvas, not only its top-left W × H.
        let ctx: CanvasRenderingContext2d = two
            .get_context("2d")
            .ok()
            .flatten()
            .expect("2d")
            .dyn_into()
            .expect("context");
        let px = ctx
            .get_image_data(f64::from(w), f64::from(h), f64::from(w), f64::from(h))
            .expect("image data")
            .data()
            .0;
        let drawn = px
            .chunks_exact(4)
            .filter(|p| !(p[0] == 255 && p[1] == 255 && p[2] == 255))
            .count();
        assert!(drawn > 200, "{name}: the bottom-right quarter is blank");
        one.remove();
        two.remove();
    }
}

#[wasm_bindgen_test]
fn a_pixel_ratio_of_zero_nan_or_out_of_range_is_an_error_naming_it() {
    let f = fixtures();
    let c = sized_canvas(800, 420);
    for name in CHARTS {
        for bad in [0.0, f64::NAN, f64::INFINITY, -2.0, 0.25, 9.0] {
            let e = message(draw(&f, name, &c, Some(bad)).expect_err("bad pixel ratio"));
            assert!(e.starts_with("pixelRatio must be"), "{name}, {bad}: {e}");
        }
        // Allowed ratios draw, on a canvas of the CSS size 800 × 420 times the ratio.
        for good in [0.5, 1.25, 3.0] {
            let scaled = sized_canvas((800.0 * good) as u32, (420.0 * good) as u32);
            draw(&f, name, &scaled, Some(good))
                .unwrap_or_else(|e| panic!("{name} at {good}: {}", message(e)));
            scaled.remove();
        }
    }
    c.remove();
}

/// The JS-facing exports (`rattlelab::wasm::edge`, what the page calls), given what JavaScript
/// can pass: each wrong argument is an `Error` whose message begins with the argument's name, in
/// the browser as in Node (tests/node-package/edge.test.mjs runs every export; here a
/// representative set, with a real canvas so that the draw exports check their arguments).
#[wasm_bindgen_test]
fn the_js_exports_name_every_wrong_argument_in_the_browser() {
    use rattlelab::wasm::edge;
    let table1 = JsValue::from_str(&preset("table1").expect("table1"));
    let series = edge::simulate_series(table1.clone(), 1.into(), 20.into()).expect("series");
    let c: JsValue = canvas().into();
    let huge_floats: JsValue = js_sys::Float64Array::new_with_length(10_000_000).into();
    let huge_text: JsValue = js_sys::JsString::from(" ").repeat(50 * 1024 * 1024).into();
    let with_huge_t = js_sys::Object::assign(&js_sys::Object::new(), series.unchecked_ref());
    js_sys::Reflect::set(&with_huge_t, &"t".into(), &huge_floats).expect("set t");
    let cases: Vec<(&str, Result<JsValue, WasmError>)> = vec![
        ("json", edge::simulate(JsValue::UNDEFINED)),
        ("json", edge::simulate(3.into())),
        ("json", edge::validate_scenario(huge_text.clone())),
        (
            "periods",
            edge::simulate_series(table1.clone(), 2.5.into(), 20.into()),
        ),
        (
            "periods",
            edge::simulate_series(table1.clone(), f64::NAN.into(), 20.into()),
        ),
        (
            "samplesPerPeriod",
            edge::simulate_series(table1.clone(), 1.into(), "20".into()),
        ),
        (
            "periods",
            edge::spectrum(
                table1.clone(),
                "displacement".into(),
                (-1).into(),
                64.into(),
                4.into(),
                JsValue::UNDEFINED,
            ),
        ),
        (
            "onProgress",
            edge::simulate_with_progress(table1.clone(), 5.into()),
        ),
        (
            "canvas",
            edge::draw_time_response(3.into(), series.clone(), JsValue::NULL, JsValue::UNDEFINED),
        ),
        (
            "canvas",
            edge::draw_time_response(
                js_sys::Object::new().into(),
                series.clone(),
                JsValue::NULL,
                JsValue::UNDEFINED,
            ),
        ),
        (
            "series",
            edge::draw_time_response(
                c.clone(),
                huge_floats.clone(),
                JsValue::NULL,
                JsValue::UNDEFINED,
            ),
        ),
        (
            "series.t",
            edge::draw_time_response(
                c.clone(),
                with_huge_t.into(),
                JsValue::NULL,
                JsValue::UNDEFINED,
            ),
        ),
        (
            "pixelRatio",
            edge::draw_time_response(c.clone(), series.clone(), "2".into(), JsValue::UNDEFINED),
        ),
        (
            "pixelRatio",
            edge::draw_time_response(
                c.clone(),
                series.clone(),
                f64::NAN.into(),
                JsValue::UNDEFINED,
            ),
        ),
        (
            "coords",
            edge::draw_phase_map(
                c.clone(),
                series.clone(),
                JsValue::UNDEFINED,
                JsValue::NULL,
                JsValue::UNDEFINED,
            ),
        ),
        (
            "maxHz",
            edge::draw_spectrum(
                c.clone(),
                series.clone(),
                (-5).into(),
                JsValue::NULL,
                JsValue::UNDEFINED,
            ),
        ),
        (
            "data",
            edge::draw_regime_map(
                c.clone(),
                JsValue::NULL,
                "impacts".into(),
                JsValue::NULL,
                JsValue::UNDEFINED,
            ),
        ),
    ];
    for (arg, result) in cases {
        let e = message(result.expect_err(arg));
        assert!(e.starts_with(arg), "expected an error naming {arg}: {e}");
    }
    let svg = edge::time_response_svg(
        series.clone(),
        300.into(),
        f64::INFINITY.into(),
        JsValue::UNDEFINED,
    );
    let e = message(svg.expect_err("height"));
    assert!(e.starts_with("height"), "{e}");
    // Nothing of it hurt the instance: the valid call still draws.
    edge::draw_time_response(c, series, JsValue::NULL, JsValue::UNDEFINED).expect("draws");
}

/// (order, amplitude rad/s, phase rad) of the synthetic trace.
const TRACE_HARMONICS: [(u32, f64, f64); 3] = [(1, 4.0, 0.9), (2, 1.5, -2.4), (7, 0.6, 1.3)];

/// A speed trace about 120 rad/s with `TRACE_HARMONICS`, T = 50 ms, 350 samples a period each
/// moved by up to ±40 % of the spacing (a seeded LCG), over 6.45 periods from t = 3 ms.
fn trace_csv() -> String {
    let (period, n) = (0.05, (6.45 * 350.0) as usize);
    let dt = 6.45 * period / n as f64;
    let mut s: u64 = 42;
    let mut out = String::from("t_s,omega_rad_per_s\n");
    for i in 0..n {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let u = (s >> 11) as f64 / (1u64 << 53) as f64;
        let t = 0.003 + (i as f64 + 0.8 * (u - 0.5)) * dt;
        let w: f64 = TRACE_HARMONICS
            .iter()
            .map(|&(k, a, p)| a * (std::f64::consts::TAU * f64::from(k) / period * t + p).sin())
            .sum();
        out.push_str(&format!("{t},{}\n", 120.0 + w));
    }
    out
}

fn get(v: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(v, &JsValue::from_str(key)).expect("a property")
}

#[wasm_bindgen_test]
fn harmonics_from_trace_recovers_a_synthetic_trace_and_draws_it() {
    let settings = rattlelab::doc::trace::TraceSettings {
        period: Some(0.05),
        ..Default::default()
    };
    let r =
        harmonics_from_trace(&trace_csv(), &settings).unwrap_or_else(|e| panic!("{}", message(e)));
    assert_eq!(get(&r, "periods_used").as_f64(), Some(6.0));
    let list: js_sys::Array = get(&r, "harmonics").dyn_into().expect("an array");
    assert_eq!(list.length() as usize, TRACE_HARMONICS.len());
    for (i, &(k, a, p)) in TRACE_HARMONICS.iter().enumerate() {
        let h = list.get(i as u32);
        assert_eq!(get(&h, "order").as_f64(), Some(f64::from(k)));
        let amp = get(&h, "amplitude").as_f64().unwrap();
        let phase = get(&h, "phase").as_f64().unwrap();
        assert!(((amp - a) / a).abs() < 1e-3, "order {k}: {amp} vs {a}");
        assert!((phase - p).abs() < 1e-3, "order {k}: {phase} vs {p}");
    }
    let c = canvas();
    draw_trace_js(c.clone(), r, None, JsValue::UNDEFINED)
        .unwrap_or_else(|e| panic!("{}", message(e)));
    let px = pixels(&c);
    assert!(
        has_colour(&px, (31, 94, 168), 10),
        "the reconstruction is drawn"
    );
    assert!(has_colour(&px, (120, 120, 120), 6), "the trace is drawn");
    // A bad row: the message begins with its line and column.
    let bad = trace_csv().replacen("\n0.00", "\nx", 1);
    let e = message(harmonics_from_trace(&bad, &settings).unwrap_err());
    assert!(e.starts_with("line 2, column t_s"), "{e}");
}

/// A JS value from JSON text.
fn parsed(text: &str) -> JsValue {
    js_sys::JSON::parse(text).expect("JSON")
}

#[wasm_bindgen_test]
fn chart_options_name_every_bad_key_and_value() {
    use rattlelab::wasm::edge;
    let table1 = JsValue::from_str(&preset("table1").expect("table1"));
    let series = edge::simulate_series(table1.clone(), 1.into(), 50.into()).expect("series");
    let svg = |opts: JsValue| edge::time_response_svg(series.clone(), 400.into(), 300.into(), opts);
    for (opts, path) in [
        (parsed(r#"{"colour": 1}"#), "opts.colour"),
        (parsed(r#"{"scale": "db"}"#), "opts.scale"),
        (parsed(r#"{"range": {"x": [2, 1]}}"#), "opts.range.x"),
        (parsed(r#"{"range": {"z": [1, 2]}}"#), "opts.range.z"),
        (parsed(r#"{"range": {"y": [0, "1"]}}"#), "opts.range.y[1]"),
        (parsed(r#"{"range": [0, 1]}"#), "opts.range"),
        (parsed(r#"{"view": "side"}"#), "opts.view"),
        (parsed(r#"{"labels": ["A"]}"#), "opts.labels"),
        (parsed(r#"{"caption": 3}"#), "opts.caption"),
        (parsed(r#"{"b": {}}"#), "opts.b.impactT"),
        (parsed("[]"), "opts"),
        (JsValue::from(3), "opts"),
    ] {
        let e = message(svg(opts).expect_err(path));
        assert!(e.starts_with(path), "{path}: {e}");
    }
    // A chart without design B refuses `b` by name.
    let bif = parsed(r#"{"parameter": "pair.backlash", "branches": []}"#);
    let e = message(
        edge::bifurcation_svg(
            bif,
            "intensity".into(),
            "branch".into(),
            400.into(),
            300.into(),
            parsed(r#"{"b": {}}"#),
        )
        .expect_err("b"),
    );
    assert!(e.starts_with("opts.b"), "{e}");
    // Absent, null and empty options draw.
    for opts in [JsValue::UNDEFINED, JsValue::NULL, parsed("{}")] {
        assert!(svg(opts).expect("draws").starts_with("<svg"));
    }
}

#[wasm_bindgen_test]
fn the_time_response_draws_b_in_a_window_and_says_which_view() {
    use rattlelab::wasm::edge;
    let table1 = preset("table1").expect("table1");
    let series =
        edge::simulate_series(JsValue::from_str(&table1), 2.into(), 100.into()).expect("series");
    let mut doc: serde_json::Value = serde_json::from_str(&table1).expect("json");
    let j = doc["pair"]["backlash"].as_f64().expect("backlash");
    doc["pair"]["backlash"] = (2.0 * j).into();
    let b = edge::simulate_series(JsValue::from_str(&doc.to_string()), 2.into(), 100.into())
        .expect("series b");
    let t0 = js_sys::Reflect::get(&series, &"recordStart".into())
        .expect("recordStart")
        .as_f64()
        .expect("number")
        * 1e3;
    let opts = js_sys::Object::new();
    let range = parsed(&format!(r#"{{"x": [{}, {}]}}"#, t0 + 10.0, t0 + 60.0));
    js_sys::Reflect::set(&opts, &"range".into(), &range).expect("set");
    js_sys::Reflect::set(&opts, &"b".into(), &b).expect("set");
    js_sys::Reflect::set(&opts, &"labels".into(), &parsed(r#"["before", "after"]"#)).expect("set");
    js_sys::Reflect::set(&opts, &"view".into(), &"gap".into()).expect("set");
    let c = sized_canvas(800, 450);
    let frames = edge::draw_time_response(
        c.clone().into(),
        series.clone(),
        JsValue::NULL,
        opts.clone().into(),
    )
    .unwrap_or_else(|e| panic!("{}", message(e)));
    let view = js_sys::Reflect::get(&frames, &"view".into()).expect("view");
    assert_eq!(view.as_string().as_deref(), Some("gap"));
    let f = json(&frames);
    assert_eq!(f[0]["x"][0].as_f64(), Some(t0 + 10.0));
    assert_eq!(f[0]["x"][1].as_f64(), Some(t0 + 60.0));
    assert_eq!(f[0]["yLabel"], "gap z = x − y (mm)");
    let px = pixels(&c);
    // Design A in Okabe–Ito blue, design B in vermillion.
    assert!(has_colour(&px, (0, 114, 178), 6), "no design A");
    assert!(has_colour(&px, (213, 94, 0), 6), "no design B");
    let svg = edge::time_response_svg(series, 800.into(), 450.into(), opts.into()).expect("svg");
    for text in ["before: idler", "after: idler"] {
        assert!(svg.contains(text), "legend lacks {text}");
    }
    c.remove();
}

#[wasm_bindgen_test]
fn the_spectrum_draws_in_db_marked_cut_and_on_a_log_axis() {
    use rattlelab::wasm::edge;
    let table1 = JsValue::from_str(&preset("table1").expect("table1"));
    let spec = edge::spectrum(
        table1.clone(),
        "displacement".into(),
        10.into(),
        128.into(),
        4.into(),
        JsValue::UNDEFINED,
    )
    .expect("spectrum");
    let svg = edge::spectrum_svg(
        spec.clone(),
        JsValue::NULL,
        600.into(),
        400.into(),
        parsed(r#"{"scale": "db", "caption": "table1, displacement"}"#),
    )
    .expect("svg");
    for text in ["dB re 1 µm", "cut", "table1, displacement"] {
        assert!(svg.contains(text), "missing {text}");
    }
    let c = sized_canvas(600, 400);
    let frames = edge::draw_spectrum(
        c.clone().into(),
        spec,
        JsValue::NULL,
        JsValue::NULL,
        parsed(r#"{"scale": "log"}"#),
    )
    .unwrap_or_else(|e| panic!("{}", message(e)));
    let f = json(&frames);
    assert_eq!(f[0]["yLog"], true);
    assert!(f[0]["y"][0].as_f64().expect("y0") > 0.0);
    c.remove();
    // A windowed spectrum's chart names its window in the caption and the normalisation; the
    // rectangular one names none.
    let hann = edge::spectrum(
        table1,
        "displacement".into(),
        10.into(),
        128.into(),
        4.into(),
        "hann".into(),
    )
    .expect("spectrum");
    let svg_h = edge::spectrum_svg(hann, JsValue::NULL, 600.into(), 400.into(), JsValue::NULL)
        .expect("svg");
    assert!(
        svg_h.contains("Hann window"),
        "the caption names the window"
    );
    assert!(!svg.contains("window"));
}
