//! wasm tests that need a document (canvas charts), run in headless Chromium (wasm32 only).
//!
//! They draw the Table 1 time response with `drawTimeResponse` on a real `<canvas>` and read the
//! pixels back, so a chart that silently draws nothing (or one colour) fails; the same for the
//! gearbox totals chart of the Table 2 preset with `drawGearboxTotals`.
#![cfg(target_arch = "wasm32")]

use rattlelab::wasm::{
    draw_bifurcation_js, draw_phase_map_js, draw_poincare_map_js, draw_regime_map_js,
    draw_spectrum_js, map_cells, maps, spectrum, sweep_continuation, sweep_preset,
};
use rattlelab::wasm::{
    draw_gearbox_totals_js, draw_time_response_js, gearbox, gearbox_preset, preset, simulate_series,
};
use std::collections::HashSet;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

wasm_bindgen_test_configure!(run_in_browser);

const W: u32 = 900;
const H: u32 = 450;

fn message(e: JsError) -> String {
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
    draw_time_response_js(canvas.clone(), series).unwrap_or_else(|e| panic!("{}", message(e)));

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
        draw_time_response_js(canvas.clone(), js_sys::Object::new().into())
            .expect_err("empty object"),
    );
    assert!(e.contains("impactT"), "{e}");
    let e = message(draw_time_response_js(canvas.clone(), JsValue::from(3)).expect_err("number"));
    assert!(e.contains("simulateSeries"), "{e}");
    canvas.remove();
}

#[wasm_bindgen_test]
fn draws_the_table2_gearbox_totals_on_a_canvas() {
    let json = gearbox_preset("table2-gearbox").unwrap_or_else(|e| panic!("{}", message(e)));
    let result = gearbox(&json).unwrap_or_else(|e| panic!("{}", message(e)));
    let canvas = canvas();
    let regions =
        draw_gearbox_totals_js(canvas.clone(), result).unwrap_or_else(|e| panic!("{}", message(e)));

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

    // The bars' pixel boxes: 5 totals and 20 idlers, inside the canvas.
    let regions: js_sys::Array = regions.dyn_into().expect("an array of regions");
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
        draw_gearbox_totals_js(canvas.clone(), JsValue::from(3)).expect_err("not a result"),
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
        draw_phase_map_js(canvas.clone(), m.clone(), coords)
            .unwrap_or_else(|e| panic!("{}", message(e)));
        assert_drawn(coords, &canvas, 50);
        assert!(
            has_colour(&pixels(&canvas), (31, 94, 168), 6),
            "{coords}: no trajectory"
        );
    }
    draw_poincare_map_js(canvas.clone(), m.clone()).unwrap_or_else(|e| panic!("{}", message(e)));
    assert_drawn("poincare", &canvas, 50);
    assert!(
        has_colour(&pixels(&canvas), (200, 40, 40), 6),
        "no strobe or flank-0 points"
    );
    let spec =
        spectrum(&json, "displacement", None, 256, 6).unwrap_or_else(|e| panic!("{}", message(e)));
    draw_spectrum_js(canvas.clone(), spec, None).unwrap_or_else(|e| panic!("{}", message(e)));
    assert_drawn("spectrum", &canvas, 50);
    let e = message(draw_phase_map_js(canvas.clone(), m, "polar").expect_err("bad coords"));
    assert!(e.contains("coords"), "{e}");
    let e = message(draw_spectrum_js(canvas.clone(), JsValue::from(1), None).expect_err("bad"));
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
        draw_bifurcation_js(canvas.clone(), result.clone(), q, c)
            .unwrap_or_else(|e| panic!("{}", message(e)));
        assert_drawn(q, &canvas, 100);
    }
    draw_bifurcation_js(canvas.clone(), result.clone(), "intensity", "branch")
        .unwrap_or_else(|e| panic!("{}", message(e)));
    let px = pixels(&canvas);
    let (f, b) = (
        rattlelab::chart::bifurcation::FORWARD,
        rattlelab::chart::bifurcation::BACKWARD,
    );
    assert!(has_colour(&px, (f.0, f.1, f.2), 4), "no forward points");
    assert!(has_colour(&px, (b.0, b.1, b.2), 4), "no backward points");
    let e = message(
        draw_bifurcation_js(canvas.clone(), result, "I", "branch").expect_err("bad quantity"),
    );
    assert!(e.contains("quantity"), "{e}");

    let map = serde_json::json!({
        "scenario": "table1",
        "x": { "parameter": "drag_force", "from": 0.2, "to": 2.0, "steps": 4 },
        "y": { "parameter": "harmonics[0].amplitude", "from": 2.0, "to": 8.0, "steps": 3 },
        "run": { "transient_periods": 10, "record_periods": 5 }
    })
    .to_string();
    let cells = map_cells(&map, 0, 12).unwrap_or_else(|e| panic!("{}", message(e)));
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
        draw_regime_map_js(canvas.clone(), data.clone().into(), metric)
            .unwrap_or_else(|e| panic!("{metric}: {}", message(e)));
        assert_drawn(metric, &canvas, 5);
        assert!(
            has_colour(&pixels(&canvas), (0, 0, 0), 2),
            "{metric}: no threshold line"
        );
    }
    let e =
        message(draw_regime_map_js(canvas.clone(), data.into(), "colour").expect_err("bad metric"));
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
    draw_convergence_js(c.clone(), js(&conv)).unwrap_or_else(|e| panic!("{}", message(e)));
    let px = pixels(&c);
    for rgb in [(31, 119, 180), (230, 120, 20), (44, 160, 44), (200, 30, 60)] {
        assert!(has_colour(&px, rgb, 12), "convergence: no {rgb:?}");
    }

    let fit = r#"{"steps":[
        {"predicted":78.0,"predicted_std":0.3,"true_value":78.2,"loo_rmse":0.4},
        {"predicted":77.5,"predicted_std":0.2,"true_value":77.4,"loo_rmse":0.3},
        {"predicted":77.0,"predicted_std":0.1,"true_value":77.1,"loo_rmse":0.2}]}"#;
    let c = canvas();
    draw_kriging_fit_js(c.clone(), js(fit)).unwrap_or_else(|e| panic!("{}", message(e)));
    let px = pixels(&c);
    assert!(distinct_colours(&px) >= 5, "kriging fit is nearly blank");

    let totals = r#"{"initial":[78,80,79,77,76],"best":[76,77.5,77,76,75],"label":"best: DE"}"#;
    let c = canvas();
    draw_design_totals_js(c.clone(), js(totals)).unwrap_or_else(|e| panic!("{}", message(e)));
    let px = pixels(&c);
    assert!(has_colour(&px, (140, 150, 165), 6), "no initial bars");
    assert!(has_colour(&px, (30, 140, 90), 6), "no best bars");

    let e = message(draw_design_totals_js(canvas(), js(r#"{"initial":[1]}"#)).expect_err("bad"));
    assert!(e.starts_with("chart data"), "{e}");
}
