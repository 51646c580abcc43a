//! Test helpers for the charts: reading numbers back out of plotters' SVG text, and the checks
//! every chart's [`PlotFrame`] must pass.

use super::PlotFrame;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::CoordTranslate;
use plotters::prelude::Cartesian2d;
use std::collections::HashMap;

/// The attributes of every `<name …>` element of `svg`, in document order.
pub(crate) fn elements(svg: &str, name: &str) -> Vec<HashMap<String, String>> {
    let open = format!("<{name} ");
    svg.split(open.as_str())
        .skip(1)
        .map(|rest| {
            let head = rest.split('>').next().unwrap_or("");
            let mut attrs = HashMap::new();
            for part in head.split("\" ") {
                if let Some((k, v)) = part.trim().split_once("=\"") {
                    attrs.insert(k.to_string(), v.trim_end_matches(['"', '/']).to_string());
                }
            }
            attrs
        })
        .collect()
}

/// A numeric attribute.
pub(crate) fn num(attrs: &HashMap<String, String>, key: &str) -> f64 {
    attrs
        .get(key)
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no numeric {key} in {attrs:?}"))
}

/// The `points` of a `<polyline>` or `<polygon>`.
pub(crate) fn points(attrs: &HashMap<String, String>) -> Vec<(f64, f64)> {
    attrs
        .get("points")
        .map(|p| {
            p.split_whitespace()
                .filter_map(|xy| xy.split_once(','))
                .map(|(x, y)| (x.parse().expect("x"), y.parse().expect("y")))
                .collect()
        })
        .unwrap_or_default()
}

/// `#RRGGBB` as plotters writes colours.
pub(crate) fn hex(c: plotters::style::RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

/// Checks what holds for every frame of a chart drawn on a `w` × `h` picture: a non-empty box
/// inside the picture, ordered finite ranges, and plotters' own mapping of the coordinate spec a
/// chart builder makes for that box (first to last pixel, y reversed) putting the data corners
/// on the frame's pixel corners.
pub(crate) fn check_frame(f: &PlotFrame, (w, h): (u32, u32)) {
    assert!(f.width > 0.0 && f.height > 0.0, "empty frame {f:?}");
    assert!(f.left >= 0.0 && f.top >= 0.0, "frame starts outside: {f:?}");
    assert!(
        f.left + f.width < f64::from(w) && f.top + f.height < f64::from(h),
        "frame ends outside the {w} × {h} picture: {f:?}"
    );
    assert!(
        f.x.0 < f.x.1 && f.y.0 < f.y.1,
        "ranges not increasing: {f:?}"
    );
    assert!([f.x.0, f.x.1, f.y.0, f.y.1].iter().all(|v| v.is_finite()));
    assert!(!f.x_label.is_empty() && !f.y_label.is_empty());
    let (l, t) = (f.left as i32, f.top as i32);
    let (r, b) = (l + f.width as i32, t + f.height as i32);
    let spec: Cartesian2d<RangedCoordf64, RangedCoordf64> =
        Cartesian2d::new(f.x.0..f.x.1, f.y.0..f.y.1, (l..r, b..t));
    assert_eq!(spec.translate(&(f.x.0, f.y.1)), (l, t), "top-left corner");
    assert_eq!(
        spec.translate(&(f.x.1, f.y.0)),
        (r, b),
        "bottom-right corner"
    );
}

/// Whether the drawn pixel `got` is where the frame puts `data`: plotters rounds down, so within
/// 1 px of the exact position (and a little for the half-pixel of a centred mark).
pub(crate) fn near(f: &PlotFrame, data: (f64, f64), got: (f64, f64)) -> bool {
    let (ex, ey) = f.to_pixel(data);
    (got.0 - ex).abs() <= 1.01 && (got.1 - ey).abs() <= 1.01
}

/// Every unrotated `<text>` of `svg` with its box as the charts reserve text
/// ([`super::style::text_width`]: 0.6 em a character, one em high), from its anchor; plotters
/// writes the font size ÷ 1.24, so the em is the written size × 1.24.
pub(crate) fn text_boxes(svg: &str) -> Vec<(String, super::style::PxBox)> {
    texts(svg).into_iter().map(|(t, b, _)| (t, b)).collect()
}

/// [`text_boxes`] with each text's attributes.
fn texts(svg: &str) -> Vec<(String, super::style::PxBox, HashMap<String, String>)> {
    svg.split("<text ")
        .skip(1)
        .filter_map(|rest| {
            let (head, tail) = rest.split_once('>')?;
            let content = tail.split("</text>").next()?.trim();
            let attrs = elements(&format!("<text {head}>"), "text").pop()?;
            if attrs.contains_key("transform") {
                return None;
            }
            let size = (num(&attrs, "font-size") * 1.24).round() as u32;
            let text = content
                .replace("&amp;", "&")
                .replace("&lt;", "<")
                .replace("&gt;", ">");
            let (w, h) = (super::style::text_width(&text, size), f64::from(size));
            let (x, y) = (num(&attrs, "x"), num(&attrs, "y"));
            let x0 = match attrs.get("text-anchor").map(String::as_str) {
                Some("middle") => x - w / 2.0,
                Some("end") => x - w,
                _ => x,
            };
            let y0 = match attrs.get("dy").map(String::as_str) {
                Some("0.76em") => y,
                Some("-0.5ex") => y - h,
                _ => y - h / 2.0,
            };
            Some((text, super::style::PxBox::at((x0, y0), (w, h)), attrs))
        })
        .collect()
}

/// Checks that the text `unit` is drawn in `svg` and that its box touches no other text's box
/// (a colour bar's unit above its top tick label).
pub(crate) fn check_text_clear(svg: &str, unit: &str, size: (u32, u32)) {
    let boxes = text_boxes(svg);
    let (_, b) = boxes
        .iter()
        .find(|(t, _)| t == unit)
        .unwrap_or_else(|| panic!("{size:?}: no text {unit:?}"));
    // One pixel of air on each side: the two may not touch either.
    let grown = super::style::PxBox {
        x0: b.x0 - 1.0,
        y0: b.y0 - 1.0,
        x1: b.x1 + 1.0,
        y1: b.y1 + 1.0,
    };
    // The tick labels (and any other number written near it).
    for (t, o) in &boxes {
        if t != unit && t.parse::<f64>().is_ok() {
            assert!(
                !grown.intersects(o),
                "{size:?}: {unit:?} at {b:?} touches {t:?} at {o:?}"
            );
        }
    }
}

/// Checks that every chart title of `svg` (plotters' captions: centred, hanging from their top
/// edge along the top of the picture) fits the `w` px picture, so none is clipped at its edges.
pub(crate) fn check_titles_fit(svg: &str, w: u32) {
    let titles: Vec<_> = texts(svg)
        .into_iter()
        .filter(|(_, b, a)| {
            b.y0 < 24.0
                && a.get("dy").map(String::as_str) == Some("0.76em")
                && a.get("text-anchor").map(String::as_str) == Some("middle")
        })
        .collect();
    assert!(!titles.is_empty(), "no title along the top");
    for (t, b, _) in titles {
        assert!(
            b.x0 >= 0.0 && b.x1 <= f64::from(w),
            "title {t:?} at {b:?} clipped by the {w} px picture"
        );
    }
}

/// Draws with `draw` on an SVG picture of `w` × `h` px: the SVG text and the frames drawn.
pub(crate) fn svg_frames(
    (w, h): (u32, u32),
    draw: impl FnOnce(
        &plotters::drawing::DrawingArea<plotters_svg::SVGBackend<'_>, plotters::coord::Shift>,
    ) -> Result<Vec<PlotFrame>, super::ChartError>,
) -> (String, Vec<PlotFrame>) {
    use plotters::prelude::IntoDrawingArea;
    let mut svg = String::new();
    let frames = {
        let root = plotters_svg::SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        draw(&root).unwrap_or_else(|e| panic!("{w} x {h}: {e}"))
    };
    (svg, frames)
}

/// Whether the vertical axis of `frame` is marked cut in `svg` ([`super::style::axis_cut`]): the
/// word "cut" 8 px right of the axis, 10 px above the plot's bottom edge.
pub(crate) fn marked_cut(svg: &str, frame: &PlotFrame) -> bool {
    let (x, y) = (
        frame.left.round() + 8.0,
        (frame.top + frame.height).round() - 10.0,
    );
    svg.split("<text ").skip(1).any(|rest| {
        let Some((head, tail)) = rest.split_once('>') else {
            return false;
        };
        let a = elements(&format!("<text {head}>"), "text");
        tail.split("</text>").next().map(str::trim) == Some("cut")
            && a.first()
                .is_some_and(|a| num(a, "x") == x && num(a, "y") == y)
    })
}
