//! wasm tests that need a document (canvas charts), run in headless Chromium (wasm32 only).
//!
//! They draw the Table 1 time response with `drawTimeResponse` on a real `<canvas>` and read the
//! pixels back, so a chart that silently draws nothing (or one colour) fails; the same for the
//! gearbox totals chart of the Table 2 preset with `drawGearboxTotals`.
#![cfg(target_arch = "wasm32")]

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
