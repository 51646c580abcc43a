//! Pieces shared by the charts: size limits, ink colours, colour scales, axis ranges, the plot
//! layout and the axes' common look, pixels of data points, text and swatches, point clouds drawn
//! once per pixel, a colour bar, and drawing a chart into SVG text.

use super::ChartError;
use plotters::chart::MeshStyle;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::collections::HashSet;
use std::ops::Range;

/// The coordinate system of the analysis charts.
pub(crate) type Xy = Cartesian2d<RangedCoordf64, RangedCoordf64>;

/// Text and outline colour.
pub(crate) const INK: RGBColor = RGBColor(40, 48, 58);
/// Light grid lines.
const GRID_LIGHT: RGBColor = RGBColor(238, 238, 238);
/// Bold grid lines.
const GRID_BOLD: RGBColor = RGBColor(215, 215, 215);
/// Largest picture side, px.
const MAX_SIDE: u32 = 20_000;

/// Checks the picture size against a minimum and [`MAX_SIDE`].
pub(crate) fn check_size(dim: (u32, u32), min: (u32, u32)) -> Result<(), ChartError> {
    for (dimension, value, min) in [("width", dim.0, min.0), ("height", dim.1, min.1)] {
        if value < min || value > MAX_SIDE {
            return Err(ChartError::Size {
                dimension,
                value,
                min,
                max: MAX_SIDE,
            });
        }
    }
    Ok(())
}

/// A drawing error as a chart error.
pub(crate) fn backend<E: std::error::Error + Send + Sync>(
    e: DrawingAreaErrorKind<E>,
) -> ChartError {
    ChartError::Backend(e.to_string())
}

/// The range of the finite values, widened by `pad` of its span on both sides; a flat or empty
/// set gets a unit-sized range around it.
pub(crate) fn padded(values: impl IntoIterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let span = hi - lo;
    if span <= 1e-12 * lo.abs().max(hi.abs()).max(1e-300) {
        let h = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        return (lo - h, hi + h);
    }
    (lo - pad * span, hi + pad * span)
}

/// Linear interpolation through colour stops at equal spacing, `t` in [0, 1].
fn ramp(stops: &[(u8, u8, u8)], t: f64) -> RGBColor {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let k = t * (stops.len() - 1) as f64;
    let i = (k.floor() as usize).min(stops.len() - 2);
    let f = k - i as f64;
    let (a, b) = (stops[i], stops[i + 1]);
    let mix = |x: u8, y: u8| (f64::from(x) + f * (f64::from(y) - f64::from(x))).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// A perceptually ordered sequential scale (viridis-like), `t` in [0, 1].
pub(crate) fn sequential(t: f64) -> RGBColor {
    ramp(
        &[
            (68, 1, 84),
            (59, 82, 139),
            (33, 145, 140),
            (94, 201, 98),
            (253, 231, 37),
        ],
        t,
    )
}

/// A diverging scale, blue (−1) through near-white (0) to red (+1).
pub(crate) fn diverging(t: f64) -> RGBColor {
    ramp(
        &[
            (33, 102, 172),
            (146, 197, 222),
            (247, 247, 247),
            (244, 165, 130),
            (178, 24, 43),
        ],
        (t + 1.0) / 2.0,
    )
}

/// Draws each point as a `size`-px square on `area` (the area `chart` was built on), at most
/// once per pixel: a periodic orbit repeats its impacts exactly, and thousands of coincident
/// marks cost time on a canvas. Points outside the chart's ranges are skipped. Returns the
/// number of distinct pixels drawn.
pub(crate) fn dots<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &ChartContext<'_, DB, Xy>,
    points: impl IntoIterator<Item = (f64, f64)>,
    colour: RGBColor,
    size: i32,
) -> Result<usize, ChartError> {
    let (xr, yr) = (chart.x_range(), chart.y_range());
    let base = area.get_base_pixel();
    let mut seen = HashSet::new();
    for (x, y) in points {
        if !(x >= xr.start && x <= xr.end && y >= yr.start && y <= yr.end) {
            continue;
        }
        let (px, py) = chart.backend_coord(&(x, y));
        if seen.insert((px, py)) {
            let (lx, ly) = (px - base.0 - size / 2, py - base.1 - size / 2);
            area.draw(&Rectangle::new(
                [(lx, ly), (lx + size - 1, ly + size - 1)],
                colour.filled(),
            ))
            .map_err(backend)?;
        }
    }
    Ok(seen.len())
}

/// How a plot sits in its drawing area, px: the caption's font size, the margin on every side
/// and the sizes of the tick-label areas under and left of the plot.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Layout {
    /// Font size of the caption, px.
    pub caption_px: u32,
    /// Margin on every side of the chart, px.
    pub margin: u32,
    /// Height of the label area under the plot, px.
    pub x_label_px: u32,
    /// Width of the label area left of the plot, px.
    pub y_label_px: u32,
}

impl Layout {
    /// The analysis charts' layout: a 12 px margin and 44 px of labels under the plot, with a
    /// caption of `caption_px` and `y_label_px` of labels left of the plot.
    pub(crate) const fn analysis(caption_px: u32, y_label_px: u32) -> Self {
        Layout {
            caption_px,
            margin: 12,
            x_label_px: 44,
            y_label_px,
        }
    }

    /// Builds a chart captioned `caption` on `area` over the data ranges `x` × `y` (display
    /// units); plotters draws the caption now.
    pub(crate) fn build<'a, DB: DrawingBackend>(
        self,
        area: &'a DrawingArea<DB, Shift>,
        caption: impl AsRef<str>,
        x: Range<f64>,
        y: Range<f64>,
    ) -> Result<ChartContext<'a, DB, Xy>, ChartError> {
        ChartBuilder::on(area)
            .caption(caption, ("sans-serif", self.caption_px))
            .margin(self.margin)
            .x_label_area_size(self.x_label_px)
            .y_label_area_size(self.y_label_px)
            .build_cartesian_2d(x, y)
            .map_err(backend)
    }
}

/// The axes of `chart` in the charts' common look, not drawn yet: descriptions `x_desc` and
/// `y_desc` in 15 px, tick labels in 13 px, light and bold grid lines in [`GRID_LIGHT`] and
/// [`GRID_BOLD`]. The caller sets the ticks (and any other difference) and draws them.
pub(crate) fn axes<'a, 'b, DB: DrawingBackend>(
    chart: &'b mut ChartContext<'a, DB, Xy>,
    x_desc: &str,
    y_desc: &str,
) -> MeshStyle<'a, 'b, RangedCoordf64, RangedCoordf64, DB> {
    let mut mesh = chart.configure_mesh();
    mesh.x_desc(x_desc)
        .y_desc(y_desc)
        .axis_desc_style(("sans-serif", 15))
        .label_style(("sans-serif", 13))
        .light_line_style(GRID_LIGHT)
        .bold_line_style(GRID_BOLD);
    mesh
}

/// Draws the [`axes`] of `chart` with `ticks` (x, y) labelled tick lines written as [`short`]
/// numbers.
pub(crate) fn short_axes<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Xy>,
    x_desc: &str,
    y_desc: &str,
    (x_ticks, y_ticks): (usize, usize),
) -> Result<(), ChartError> {
    let fmt = |v: &f64| short(*v);
    axes(chart, x_desc, y_desc)
        .x_labels(x_ticks)
        .y_labels(y_ticks)
        .x_label_formatter(&fmt)
        .y_label_formatter(&fmt)
        .draw()
        .map_err(backend)
}

/// The pixel where `chart` draws the data point `p` (display units), in pixels of `area` (the
/// drawing area to draw text or legend marks on).
pub(crate) fn pixel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &ChartContext<'_, DB, Xy>,
    p: (f64, f64),
) -> (i32, i32) {
    let base = area.get_base_pixel();
    let (x, y) = chart.backend_coord(&p);
    (x - base.0, y - base.1)
}

/// Text of `size` px in `colour` anchored at `(x, y)` by `(horizontal, vertical)`.
pub(crate) fn text<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    (x, y): (i32, i32),
    size: u32,
    colour: RGBColor,
    (h, v): (HPos, VPos),
) -> Result<(), ChartError> {
    let style = ("sans-serif", size)
        .into_font()
        .color(&colour)
        .pos(Pos::new(h, v));
    area.draw(&Text::new(text.to_string(), (x, y), style))
        .map_err(backend)
}

/// Left-aligned text of `size` px at `(x, y)` (vertically centred) in `colour`.
pub(crate) fn label<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    (x, y): (i32, i32),
    size: u32,
    colour: RGBColor,
) -> Result<(), ChartError> {
    self::text(area, text, (x, y), size, colour, (HPos::Left, VPos::Center))
}

/// A box filled with `colour` between the pixel corners `a` and `b` of `area` (a legend swatch).
pub(crate) fn filled_box<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    a: (i32, i32),
    b: (i32, i32),
    colour: RGBColor,
) -> Result<(), ChartError> {
    area.draw(&Rectangle::new([a, b], colour.filled()))
        .map_err(backend)
}

/// A vertical colour bar on `area` from `(x, y)` of `w` × `h` px, `lo` at the bottom and `hi` at
/// the top, coloured by `colour(t)` with `t` in [0, 1], with five tick labels.
#[allow(clippy::too_many_arguments)]
pub(crate) fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (x, y): (i32, i32),
    (w, h): (i32, i32),
    (lo, hi): (f64, f64),
    colour: &dyn Fn(f64) -> RGBColor,
    format: &dyn Fn(f64) -> String,
) -> Result<(), ChartError> {
    for k in 0..h {
        let t = 1.0 - f64::from(k) / f64::from((h - 1).max(1));
        area.draw(&Rectangle::new(
            [(x, y + k), (x + w, y + k + 1)],
            colour(t).filled(),
        ))
        .map_err(backend)?;
    }
    area.draw(&Rectangle::new([(x, y), (x + w, y + h)], INK))
        .map_err(backend)?;
    for i in 0..5 {
        let t = f64::from(i) / 4.0;
        let ty = y + h - (t * f64::from(h)).round() as i32;
        area.draw(&PathElement::new(vec![(x + w, ty), (x + w + 4, ty)], INK))
            .map_err(backend)?;
        label(area, &format(lo + t * (hi - lo)), (x + w + 7, ty), 12, INK)?;
    }
    Ok(())
}

/// Short number text: 3 significant digits, exponent form for very small or large values.
pub(crate) fn short(v: f64) -> String {
    let a = v.abs();
    // Axis ticks at zero come out as rounding noise (6.9e-18): show them as 0.
    if a < 1e-12 || !v.is_finite() {
        return if v.is_finite() {
            "0".into()
        } else {
            format!("{v}")
        };
    }
    if !(1e-3..1e5).contains(&a) {
        format!("{v:.2e}")
    } else {
        let digits = (2 - a.log10().floor() as i32).max(0) as usize;
        format!("{v:.digits$}")
    }
}

/// Draws a chart with `draw` on an SVG picture of `width` × `height` px and returns its text.
#[cfg(not(target_arch = "wasm32"))]
pub(crate) fn svg_of<T>(
    width: u32,
    height: u32,
    draw: impl FnOnce(&DrawingArea<plotters_svg::SVGBackend<'_>, Shift>) -> Result<T, ChartError>,
) -> Result<String, ChartError> {
    let mut svg = String::new();
    {
        let root =
            plotters_svg::SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        draw(&root)?;
        root.present().map_err(backend)?;
    }
    Ok(svg)
}
