//! The geometry of a drawn chart: where each plotting area lies in the picture and which data
//! range its axes span, so the page can map a mouse position back to data (hover read-outs) or a
//! dragged box to a new data range (zoom).

use super::style::Xy;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Serialize;

/// One plotting area of a drawn chart (the rectangle inside the axes) and the data range of its
/// axes.
///
/// Pixels are those of the drawing area the chart was drawn on (on the page: logical = CSS
/// pixels of the canvas, whatever its pixel ratio), origin at its top-left corner, y down.
/// The data value `x.0` lies on the pixel column `left`, `x.1` on `left + width`; `y.1` on the
/// pixel row `top` and `y.0` on `top + height` (the last column and row of the plotting area are
/// `left + width` and `top + height`). In between the mapping is linear (logarithmic in the
/// decade when `x_log` / `y_log`): a pixel `px` shows
/// `x = x.0 + (px − left) / width · (x.1 − x.0)` and `y = y.1 − (py − top) / height · (y.1 − y.0)`.
/// Plotters itself rounds a data point down to the pixel, so a drawn mark is at most 1 px left
/// of or above the exact position.
///
/// Data ranges are in the units the axis shows (ms, mm, Hz, dB, …), as its label `x_label` /
/// `y_label` says; each chart's docs say how its data map onto them.
///
/// Serialised in camelCase: `{ left, top, width, height, x: [lo, hi], y: [lo, hi], xLog, yLog,
/// xLabel, yLabel, xCategories }`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PlotFrame {
    /// Left edge of the plotting area, px from the picture's left edge.
    pub left: f64,
    /// Top edge of the plotting area, px from the picture's top edge.
    pub top: f64,
    /// Pixels from the column of `x.0` to the column of `x.1`, px.
    pub width: f64,
    /// Pixels from the row of `y.1` to the row of `y.0`, px.
    pub height: f64,
    /// Data values at the left and right edges, in the horizontal axis's display unit.
    pub x: (f64, f64),
    /// Data values at the bottom and top edges, in the vertical axis's display unit.
    pub y: (f64, f64),
    /// Whether the horizontal axis is logarithmic.
    pub x_log: bool,
    /// Whether the vertical axis is logarithmic.
    pub y_log: bool,
    /// The horizontal axis's description with its unit, as drawn.
    pub x_label: String,
    /// The vertical axis's description with its unit, as drawn.
    pub y_label: String,
    /// For a categorical horizontal axis, the category names as drawn under the axis; category
    /// `k` (0-based) is centred where the chart's docs say (for example at `x = k + 1`).
    pub x_categories: Option<Vec<String>>,
}

impl PlotFrame {
    /// The frame of `chart`'s plotting area, in pixels of `area` (the drawing area the chart was
    /// built on, or one it was split from with the same origin as the picture's).
    pub(crate) fn of<DB: DrawingBackend>(
        root: &DrawingArea<DB, Shift>,
        chart: &ChartContext<'_, DB, Xy>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        let base = root.get_base_pixel();
        let (px, py) = chart.plotting_area().get_pixel_range();
        let (xr, yr) = (chart.x_range(), chart.y_range());
        PlotFrame {
            left: f64::from(px.start - base.0),
            top: f64::from(py.start - base.1),
            // Plotters maps the range onto the first to the last pixel of the area.
            width: f64::from((px.end - px.start - 1).max(0)),
            height: f64::from((py.end - py.start - 1).max(0)),
            x: (xr.start, xr.end),
            y: (yr.start, yr.end),
            x_log: false,
            y_log: false,
            x_label: x_label.into(),
            y_label: y_label.into(),
            x_categories: None,
        }
    }

    /// The same frame with the horizontal axis's category names.
    pub(crate) fn with_categories(mut self, names: Vec<String>) -> Self {
        self.x_categories = Some(names);
        self
    }

    /// The exact (unrounded) pixel of a data point `(x, y)` in display units.
    pub fn to_pixel(&self, (x, y): (f64, f64)) -> (f64, f64) {
        let fx = fraction(x, self.x, self.x_log);
        let fy = fraction(y, self.y, self.y_log);
        (
            self.left + fx * self.width,
            self.top + (1.0 - fy) * self.height,
        )
    }

    /// The data point (display units) shown at pixel `(px, py)`.
    pub fn to_data(&self, (px, py): (f64, f64)) -> (f64, f64) {
        let fx = if self.width > 0.0 {
            (px - self.left) / self.width
        } else {
            0.0
        };
        let fy = if self.height > 0.0 {
            1.0 - (py - self.top) / self.height
        } else {
            0.0
        };
        (value(fx, self.x, self.x_log), value(fy, self.y, self.y_log))
    }

    /// Whether a data point (display units) lies inside the axes' ranges, edges included.
    pub fn contains(&self, (x, y): (f64, f64)) -> bool {
        let inside = |v: f64, (a, b): (f64, f64)| v >= a.min(b) && v <= a.max(b);
        inside(x, self.x) && inside(y, self.y)
    }
}

fn fraction(v: f64, (a, b): (f64, f64), log: bool) -> f64 {
    if log {
        (v.log10() - a.log10()) / (b.log10() - a.log10())
    } else {
        (v - a) / (b - a)
    }
}

fn value(f: f64, (a, b): (f64, f64), log: bool) -> f64 {
    if log {
        10f64.powf(a.log10() + f * (b.log10() - a.log10()))
    } else {
        a + f * (b - a)
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    /// Builds a chart as the analysis charts do (caption, margin, label areas) on `area` and
    /// checks the frame against plotters' own mapping of the chart's coordinate spec.
    fn check_corners<DB: DrawingBackend>(
        root: &DrawingArea<DB, Shift>,
        area: &DrawingArea<DB, Shift>,
    ) {
        let (x0, x1, y0, y1) = (-3.5, 12.25, 0.1, 7.0);
        let chart = ChartBuilder::on(area)
            .caption("a caption", ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(64)
            .build_cartesian_2d(x0..x1, y0..y1)
            .expect("chart");
        let f = PlotFrame::of(root, &chart, "x (mm)", "y (mm/s)");
        let base = root.get_base_pixel();
        let px = |p: (f64, f64)| {
            let (a, b) = chart.backend_coord(&p);
            (f64::from(a - base.0), f64::from(b - base.1))
        };
        assert_eq!(px((x0, y1)), (f.left, f.top), "top-left corner");
        assert_eq!(
            px((x1, y0)),
            (f.left + f.width, f.top + f.height),
            "bottom-right corner"
        );
        // Inside, plotters rounds down: within 1 px of the frame's exact position.
        for k in 0..=20 {
            let t = f64::from(k) / 20.0;
            let p = (x0 + t * (x1 - x0), y0 + (1.0 - t) * (y1 - y0));
            let (ex, ey) = f.to_pixel(p);
            let (gx, gy) = px(p);
            assert!((ex - gx).abs() <= 1.0 && (ey - gy).abs() <= 1.0, "{p:?}");
            let back = f.to_data((ex, ey));
            assert!((back.0 - p.0).abs() < 1e-9 && (back.1 - p.1).abs() < 1e-9);
        }
        // The frame lies inside the area it was drawn on, right of the label area and under the
        // caption.
        let (ax, ay) = (
            f64::from(area.get_base_pixel().0 - base.0),
            f64::from(area.get_base_pixel().1 - base.1),
        );
        let (w, h) = area.dim_in_pixel();
        assert!(f.left >= ax + 12.0 + 64.0 && f.top > ay + 12.0);
        assert!(f.left + f.width < ax + f64::from(w) - 12.0 + 1.0);
        assert!(f.top + f.height < ay + f64::from(h) - 12.0 - 44.0 + 1.0);
        assert_eq!((f.x, f.y), ((x0, x1), (y0, y1)));
    }

    #[test]
    fn frame_corners_are_where_plotters_maps_the_range_ends() {
        let mut svg = String::new();
        let root = plotters_svg::SVGBackend::with_string(&mut svg, (700, 420)).into_drawing_area();
        check_corners(&root, &root);
        // A plot in the right part of the picture keeps its offset.
        let (_, right) = root.split_horizontally(300);
        check_corners(&root, &right);
    }

    #[test]
    fn serialises_in_camel_case_with_ranges_as_pairs() {
        let f = PlotFrame {
            left: 76.0,
            top: 40.0,
            width: 600.0,
            height: 300.0,
            x: (0.0, 25.0),
            y: (-1.0, 1.0),
            x_log: false,
            y_log: false,
            x_label: "t (ms)".into(),
            y_label: "displacement (mm)".into(),
            x_categories: None,
        };
        let v = serde_json::to_value(&f).expect("serialises");
        assert_eq!(v["x"], serde_json::json!([0.0, 25.0]));
        assert_eq!(v["xLabel"], "t (ms)");
        assert!(v["xCategories"].is_null() && v["yLog"] == false);
        // Pixel (left + width/2, top + height/4) shows x at mid-range and y three quarters up.
        assert_eq!(f.to_data((376.0, 115.0)), (12.5, 0.5));
    }
}
