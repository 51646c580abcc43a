//! Pieces shared by the charts: size limits, ink colours, colour scales, axis ranges, the plot
//! layout and the axes' common look, pixels of data points, text and swatches, point clouds drawn
//! once per pixel, a colour bar, and drawing a chart into SVG text.

use super::options::Window;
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

/// The smallest picture every chart draws, px (CSS px on the page): a phone's column or a narrow
/// embed. Below about 480 × 320 the shared layout turns compact (fewer ticks, short titles).
pub(crate) const MIN_CHART: (u32, u32) = (240, 160);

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

/// The hasher of the pixels [`marks`] has drawn: one multiply per pixel, where the default
/// SipHash cost more than the drawing itself (a 2000-value bifurcation diagram hashes some
/// 700 000 impacts). Pixels are not adversarial input, so a keyed hash buys nothing here.
#[derive(Default, Clone, Copy)]
pub(crate) struct PixelHash;

impl std::hash::BuildHasher for PixelHash {
    type Hasher = PixelHasher;
    fn build_hasher(&self) -> PixelHasher {
        PixelHasher(0)
    }
}

/// See [`PixelHash`]: the pixel's two coordinates folded into one word and multiplied by
/// 2^64 / φ (Fibonacci hashing), the high half folded down for the table's low bits.
pub(crate) struct PixelHasher(u64);

impl std::hash::Hasher for PixelHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }
    fn write_i32(&mut self, v: i32) {
        self.write_u64(u64::from(v as u32));
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(32) ^ v).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }
    fn finish(&self) -> u64 {
        self.0 ^ (self.0 >> 32)
    }
}

/// Draws each point as a `size`-px square on `area` (the area `chart` was built on), at most
/// once per pixel, as filled squares (`filled`) or as square outlines 2 px wide (design B's
/// marks). Points outside the chart's ranges are skipped. Returns the number of distinct pixels
/// drawn.
pub(crate) fn marks<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &ChartContext<'_, DB, Xy>,
    points: impl IntoIterator<Item = (f64, f64)>,
    colour: RGBColor,
    size: i32,
    filled: bool,
) -> Result<usize, ChartError> {
    let style = if filled {
        colour.filled()
    } else {
        colour.stroke_width(2)
    };
    let (xr, yr) = (chart.x_range(), chart.y_range());
    let base = area.get_base_pixel();
    let mut seen: HashSet<(i32, i32), PixelHash> = HashSet::default();
    for (x, y) in points {
        if !(x >= xr.start && x <= xr.end && y >= yr.start && y <= yr.end) {
            continue;
        }
        let (px, py) = chart.backend_coord(&(x, y));
        if seen.insert((px, py)) {
            let (lx, ly) = (px - base.0 - size / 2, py - base.1 - size / 2);
            area.draw(&Rectangle::new(
                [(lx, ly), (lx + size - 1, ly + size - 1)],
                style,
            ))
            .map_err(backend)?;
        }
    }
    Ok(seen.len())
}

/// The side of a scatter's square markers by point density, px: with `n` distinct marker
/// pixels on a plotting area of `plot` = (w, h) px, each point has w·h/n px² of the plot to
/// itself, and its marker is a quarter of that share's side, `round(√(w·h/n) / 4)`, clamped to
/// `min..=max`. So a handful of points (a periodic orbit, a short sweep) is drawn `max` px wide
/// and stays visible, while a cloud of thousands (a chaotic attractor, a 2000-value diagram)
/// shrinks to `min` px and keeps its structure instead of blotting it out.
pub(crate) fn marker_side(n: usize, plot: (f64, f64), (min, max): (i32, i32)) -> i32 {
    let share = plot.0.max(0.0) * plot.1.max(0.0) / n.max(1) as f64;
    let side = (share.sqrt() / 4.0).round();
    if side.is_finite() {
        (side as i32).clamp(min, max)
    } else {
        min
    }
}

/// What [`scatter`] drew.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Scatter {
    /// Distinct pixels marked.
    pub distinct: usize,
    /// The markers' side, px ([`marker_side`]).
    pub side: i32,
}

/// Draws each `(point, colour)` inside the chart's ranges as a square marker on `area` (the
/// area `chart` was built on), sized by density ([`marker_side`] of the distinct pixels, within
/// `sides`): filled, or outlined 2 px wide (design B's marks, never under 3 px). A pixel is
/// marked once per colour.
pub(crate) fn scatter<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &ChartContext<'_, DB, Xy>,
    points: impl IntoIterator<Item = ((f64, f64), RGBColor)>,
    sides: (i32, i32),
    filled: bool,
) -> Result<Scatter, ChartError> {
    let (xr, yr) = (chart.x_range(), chart.y_range());
    let mut seen = HashSet::new();
    let mut pixels = HashSet::new();
    let mut todo = Vec::new();
    for ((x, y), c) in points {
        if !(x >= xr.start && x <= xr.end && y >= yr.start && y <= yr.end) {
            continue;
        }
        let p = chart.backend_coord(&(x, y));
        if seen.insert((p, (c.0, c.1, c.2))) {
            pixels.insert(p);
            todo.push((p, c));
        }
    }
    let (px, py) = chart.plotting_area().get_pixel_range();
    let plot = (f64::from(px.end - px.start), f64::from(py.end - py.start));
    let sides = if filled {
        sides
    } else {
        (sides.0.max(3), sides.1.max(3))
    };
    let side = marker_side(pixels.len(), plot, sides);
    let base = area.get_base_pixel();
    for ((x, y), c) in todo {
        let style = if filled {
            c.filled()
        } else {
            c.stroke_width(2)
        };
        let (lx, ly) = (x - base.0 - side / 2, y - base.1 - side / 2);
        area.draw(&Rectangle::new([(lx, ly), (lx + side, ly + side)], style))
            .map_err(backend)?;
    }
    Ok(Scatter {
        distinct: pixels.len(),
        side,
    })
}

/// Extra height of the label area under the plot on a small picture, px: the axis description
/// (15 px, at the area's bottom) clear of the tick labels (13 px, hanging under the plot).
const SMALL_DESC_GAP: u32 = 3;
/// Extra margin above the plot on a small picture, px: the top tick label clear of the caption.
const SMALL_TOP_GAP: u32 = 4;

/// Margin right of the plot on a small picture, px: half of a 5-character tick label, 13 px.
const SMALL_RIGHT: u32 = 20;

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
        self.build_in(area, caption, x, y, &Window::default())
    }

    /// [`Layout::build`] with the zoom window's parts in place of `x` and `y`; a small picture
    /// (480 × 320 px or less) gets a smaller caption, margin and label areas, with room kept
    /// between the caption, the tick labels and the axis descriptions.
    pub(crate) fn build_in<'a, DB: DrawingBackend>(
        self,
        area: &'a DrawingArea<DB, Shift>,
        caption: impl AsRef<str>,
        x: Range<f64>,
        y: Range<f64>,
        window: &Window,
    ) -> Result<ChartContext<'a, DB, Xy>, ChartError> {
        let ((x0, x1), (y0, y1)) = window.apply((x.start, x.end), (y.start, y.end));
        let (w, h) = area.dim_in_pixel();
        let small = w <= 480 || h <= 320;
        let s = if small {
            Layout {
                caption_px: self.caption_px.min(14),
                margin: self.margin.min(8),
                x_label_px: self.x_label_px.min(36) + SMALL_DESC_GAP,
                y_label_px: self.y_label_px.min(56),
            }
        } else {
            self
        };
        let room = f64::from(w) - 2.0 * f64::from(s.margin);
        let caption = fit_title(caption.as_ref(), s.caption_px, room);
        let mut builder = ChartBuilder::on(area);
        builder
            .margin(s.margin)
            .x_label_area_size(s.x_label_px)
            .y_label_area_size(s.y_label_px);
        if small {
            // The caption drawn here, where plotters would (centred, 5 px under the margin),
            // with a few more pixels under it: the top tick label, centred on the plot's top
            // edge, clear of it.
            let style = TextStyle::from(("sans-serif", s.caption_px).into_font())
                .pos(Pos::new(HPos::Center, VPos::Top));
            let at = ((w / 2) as i32, (s.margin + 5) as i32);
            area.draw_text(&caption, &style, at).map_err(backend)?;
            builder.margin_top(s.margin + s.caption_px + 8 + SMALL_TOP_GAP);
            // The last x tick label is centred on the plot's right edge: half of it (up to
            // 5 characters) inside the picture.
            builder.margin_right(s.margin.max(SMALL_RIGHT));
        } else {
            builder.caption(caption, ("sans-serif", s.caption_px));
        }
        builder.build_cartesian_2d(x0..x1, y0..y1).map_err(backend)
    }
}

/// A chart title that fits `room` px in a `size` px font ([`text_width`]): the whole title when
/// it fits, else the first of its shorter forms that does (the part before a colon, then that
/// part without a parenthesis), else its first words followed by "…". So a title is shortened on
/// a narrow picture (330–360 px: a phone's column), never clipped at the picture's edges.
pub(crate) fn fit_title(title: &str, size: u32, room: f64) -> String {
    let fits = |t: &str| text_width(t, size) <= room;
    let head = title.split_once(':').map_or(title, |(h, _)| h).trim();
    let bare = head.split_once(" (").map_or(head, |(h, _)| h).trim();
    for t in [title, head, bare] {
        if fits(t) {
            return t.to_string();
        }
    }
    let mut out = String::new();
    for word in bare.split(' ') {
        let longer = if out.is_empty() {
            word.to_string()
        } else {
            format!("{out} {word}")
        };
        if !fits(&format!("{longer}…")) {
            break;
        }
        out = longer;
    }
    if out.is_empty() {
        // Not even one word: as many characters as fit.
        let n = (room / (0.6 * f64::from(size))).floor().max(1.0) as usize;
        out = bare.chars().take(n.saturating_sub(1)).collect();
    }
    format!("{out}…")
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

/// Draws the [`axes`] of `chart` with at most `ticks` (x, y) labelled tick lines, fewer where
/// the plot is narrow or low ([`fit_ticks`]), each axis's labels written with one number of
/// decimals ([`TickFormat`]).
pub(crate) fn short_axes<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Xy>,
    x_desc: &str,
    y_desc: &str,
    (x_ticks, y_ticks): (usize, usize),
) -> Result<(), ChartError> {
    let (px, py) = chart.plotting_area().get_pixel_range();
    let x_ticks = fit_ticks(x_ticks, f64::from(px.end - px.start), 64.0);
    let y_ticks = fit_ticks(y_ticks, f64::from(py.end - py.start), 28.0);
    let (xr, yr) = (chart.x_range(), chart.y_range());
    let fx = TickFormat::new((xr.start, xr.end), x_ticks);
    let fy = TickFormat::new((yr.start, yr.end), y_ticks);
    let (fmt_x, fmt_y) = (|v: &f64| fx.format(*v), |v: &f64| fy.format(*v));
    axes(chart, x_desc, y_desc)
        .x_labels(x_ticks)
        .y_labels(y_ticks)
        .x_label_formatter(&fmt_x)
        .y_label_formatter(&fmt_y)
        .draw()
        .map_err(backend)
}

/// At most `max` labelled ticks on an axis `length_px` long, at least `min_gap_px` apart, and at
/// least 2.
pub(crate) fn fit_ticks(max: usize, length_px: f64, min_gap_px: f64) -> usize {
    let fit = (length_px / min_gap_px).floor();
    if fit.is_finite() && fit >= 2.0 {
        max.min(fit as usize).max(2)
    } else {
        2
    }
}

/// How the tick labels of one axis are written: the same number of decimals on every tick (not
/// 0.0260 next to 0.0290), just enough to tell plotters' tick values apart; exponent form, with
/// one mantissa precision, for axes of very small or large values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct TickFormat {
    /// Decimals of fixed notation, or of the mantissa in exponent notation.
    pub decimals: usize,
    /// Whether the labels are in exponent form.
    pub exponent: bool,
}

impl TickFormat {
    /// The format of the ticks plotters draws on `range` with at most `ticks` labels.
    pub(crate) fn new(range: (f64, f64), ticks: usize) -> Self {
        use plotters::coord::ranged1d::Ranged;
        let coord: RangedCoordf64 = (range.0..range.1).into();
        let keys = coord.key_points(ticks.max(2));
        let step = keys
            .windows(2)
            .map(|w| (w[1] - w[0]).abs())
            .fold(f64::INFINITY, f64::min);
        let step = if step.is_finite() && step > 0.0 {
            step
        } else {
            (range.1 - range.0).abs().max(1e-300)
        };
        let big = range.0.abs().max(range.1.abs());
        let digits = |step: f64| ((-step.log10()) - 1e-9).ceil().max(0.0) as usize;
        if big > 0.0 && !(1e-3..1e5).contains(&big) {
            let exp = big.log10().floor();
            TickFormat {
                decimals: digits(step / 10f64.powf(exp)).min(6),
                exponent: true,
            }
        } else {
            TickFormat {
                decimals: digits(step).min(12),
                exponent: false,
            }
        }
    }

    /// One tick label.
    pub(crate) fn format(&self, v: f64) -> String {
        let d = self.decimals;
        if !v.is_finite() {
            return format!("{v}");
        }
        if self.exponent {
            if v == 0.0 {
                "0".into()
            } else {
                format!("{v:.d$e}")
            }
        } else {
            let s = format!("{v:.d$}");
            // "-0.00" from rounding noise around zero.
            if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
                s[1..].to_string()
            } else {
                s
            }
        }
    }
}

/// A box of pixels: `x0 ≤ x < x1`, `y0 ≤ y < y1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PxBox {
    /// Left edge, px.
    pub x0: f64,
    /// Top edge, px.
    pub y0: f64,
    /// Right edge, px.
    pub x1: f64,
    /// Bottom edge, px.
    pub y1: f64,
}

impl PxBox {
    /// The box of `w` × `h` px with its top-left corner at `(x, y)`.
    pub(crate) fn at((x, y): (f64, f64), (w, h): (f64, f64)) -> Self {
        PxBox {
            x0: x,
            y0: y,
            x1: x + w,
            y1: y + h,
        }
    }

    /// Whether the two boxes share any pixel.
    pub(crate) fn intersects(&self, o: &PxBox) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }

    /// Whether the point lies in the box.
    pub(crate) fn contains(&self, (x, y): (f64, f64)) -> bool {
        x >= self.x0 && x < self.x1 && y >= self.y0 && y < self.y1
    }

    /// Whether the box lies wholly inside `outer`.
    pub(crate) fn within(&self, outer: &PxBox) -> bool {
        self.x0 >= outer.x0 && self.x1 <= outer.x1 && self.y0 >= outer.y0 && self.y1 <= outer.y1
    }
}

/// The width of `text` in a `size` px sans-serif font, px, as the charts reserve it: 0.6 em per
/// character (an upper estimate for digits and lower-case text).
pub(crate) fn text_width(text: &str, size: u32) -> f64 {
    0.6 * f64::from(size) * text.chars().count() as f64
}

/// Places labels of sizes `sizes[i]` (px) near the anchor points `anchors[i]` (px), greedily in
/// the order given (most important first): each takes the first of its candidate positions
/// (centred above the anchor, then shifted right or left, then higher up in steps of its height)
/// that lies inside `bounds` and overlaps neither a label placed before nor any of `obstacles`.
/// A label with no free position is left out (`None`): never drawn over another.
pub(crate) fn place_labels(
    anchors: &[(f64, f64)],
    sizes: &[(f64, f64)],
    bounds: PxBox,
    obstacles: &[PxBox],
) -> Vec<Option<PxBox>> {
    let mut placed: Vec<PxBox> = Vec::new();
    anchors
        .iter()
        .zip(sizes)
        .map(|(&(ax, ay), &(w, h))| {
            let mut found = None;
            'search: for lift in 0..6 {
                let y = ay - 6.0 - h - f64::from(lift) * (h + 2.0);
                for dx in [-0.5, 0.0, -1.0, 0.25, -1.25] {
                    let b = PxBox::at((ax + dx * w, y), (w, h));
                    let free = b.within(&bounds)
                        && !placed.iter().chain(obstacles).any(|o| o.intersects(&b));
                    if free {
                        found = Some(b);
                        break 'search;
                    }
                }
            }
            if let Some(b) = found {
                placed.push(b);
            }
            found
        })
        .collect()
}

/// What a legend entry shows before its label.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Swatch {
    /// A line in a colour, dashed or solid.
    Line(RGBColor, bool),
    /// A filled circle.
    Circle(RGBColor),
    /// A filled triangle.
    Triangle(RGBColor),
    /// A filled square.
    Square(RGBColor),
}

/// One legend entry.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Entry {
    /// What is drawn before the label.
    pub swatch: Swatch,
    /// The label.
    pub label: String,
}

/// Font size of legend labels, px.
pub(crate) const LEGEND_PX: u32 = 12;
/// Height of one legend row, px.
const LEGEND_ROW: f64 = 17.0;
/// Width of a swatch and its gap to the label, px.
const SWATCH_W: f64 = 26.0;

/// Whether a legend column `column_w` px wide holds every one of `labels` (`size` px text)
/// written from `label_x` px into it, with 2 px to spare; where it does not (a narrow picture),
/// a chart moves its legend into a strip under the plot instead of clipping it.
pub(crate) fn column_holds<'a>(
    labels: impl IntoIterator<Item = &'a str>,
    size: u32,
    column_w: f64,
    label_x: f64,
) -> bool {
    labels
        .into_iter()
        .all(|l| label_x + text_width(l, size) <= column_w - 2.0)
}

/// The width, px, of a legend column holding every one of `labels` (`size` px text) written
/// from `label_x` px into it, with 2 px to spare ([`column_holds`]).
pub(crate) fn column_need<'a>(
    labels: impl IntoIterator<Item = &'a str>,
    size: u32,
    label_x: f64,
) -> u32 {
    let widest = labels
        .into_iter()
        .map(|l| text_width(l, size))
        .fold(0.0, f64::max);
    (label_x + widest + 2.0).ceil() as u32
}

/// A chart's drawing areas: the plot's, and its legend column's or else its legend strip's.
pub(crate) type ColumnOrStrip<DB> = (
    DrawingArea<DB, Shift>,
    Option<DrawingArea<DB, Shift>>,
    Option<DrawingArea<DB, Shift>>,
);

/// Splits `area` into the plot and a legend column `column_w` px wide on its right when `fits`
/// (the column holds its labels: [`column_holds`]), else into the plot and a strip under it for
/// the legend `strip` (the phase map's strip), else (a strip taller than a third of the picture)
/// the column after all.
pub(crate) fn column_or_strip<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    column_w: u32,
    fits: bool,
    strip: &[Entry],
) -> Result<ColumnOrStrip<DB>, ChartError> {
    let (w, _) = area.dim_in_pixel();
    if !fits {
        if let (plot, Some(legend)) = super::phase::legend_strip(area, strip, true)? {
            return Ok((plot, None, Some(legend)));
        }
    }
    let (plot, column) = area.split_horizontally(w.saturating_sub(column_w));
    Ok((plot, Some(column), None))
}

/// Draws the legend `entries` across the strip `area` ([`column_or_strip`]), 8 px in from its
/// sides.
pub(crate) fn draw_strip<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[Entry],
) -> Result<PxBox, ChartError> {
    let width = f64::from(area.dim_in_pixel().0) - 16.0;
    draw_legend(area, entries, (8.0, 0.0), width)
}

/// Lays `entries` out in rows no wider than `width` px: each entry's offset from the legend's
/// top-left corner, and the legend's size (w, h), px.
pub(crate) fn legend_layout(entries: &[Entry], width: f64) -> (Vec<(f64, f64)>, (f64, f64)) {
    let pad = 6.0;
    let (mut x, mut row, mut widest) = (pad, 0.0_f64, 0.0_f64);
    let mut at = Vec::with_capacity(entries.len());
    for e in entries {
        let w = SWATCH_W + text_width(&e.label, LEGEND_PX) + 12.0;
        if x > pad && x + w > width - pad {
            x = pad;
            row += 1.0;
        }
        at.push((x, pad + row * LEGEND_ROW));
        x += w;
        widest = widest.max(x);
    }
    let rows = if entries.is_empty() { 0.0 } else { row + 1.0 };
    (at, (widest + pad, rows * LEGEND_ROW + 2.0 * pad - 4.0))
}

/// Draws `entries` laid out by [`legend_layout`] within `width` px from `origin` (pixels of
/// `area`), on a white box with a light border; returns the legend's box.
pub(crate) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[Entry],
    origin: (f64, f64),
    width: f64,
) -> Result<PxBox, ChartError> {
    let (at, size) = legend_layout(entries, width);
    let b = PxBox::at(origin, size);
    let corner = |x: f64, y: f64| (x.round() as i32, y.round() as i32);
    area.draw(&Rectangle::new(
        [corner(b.x0, b.y0), corner(b.x1, b.y1)],
        WHITE.mix(0.92).filled(),
    ))
    .map_err(backend)?;
    area.draw(&Rectangle::new(
        [corner(b.x0, b.y0), corner(b.x1, b.y1)],
        RGBColor(190, 190, 190),
    ))
    .map_err(backend)?;
    for (e, (dx, dy)) in entries.iter().zip(at) {
        let (x, y) = corner(origin.0 + dx, origin.1 + dy + LEGEND_ROW / 2.0 - 2.0);
        swatch(area, e.swatch, (x, y))?;
        label(area, &e.label, (x + SWATCH_W as i32, y), LEGEND_PX, INK)?;
    }
    Ok(b)
}

/// Draws one swatch with its left end at `(x, y)` (vertically centred), 22 px wide.
fn swatch<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    s: Swatch,
    (x, y): (i32, i32),
) -> Result<(), ChartError> {
    let line = vec![(x, y), (x + 22, y)];
    match s {
        Swatch::Line(c, false) => area.draw(&PathElement::new(line, c.stroke_width(2))),
        Swatch::Line(c, true) => area.draw(&plotters::element::DashedPathElement::new(
            line,
            7,
            4,
            c.stroke_width(2),
        )),
        Swatch::Circle(c) => area.draw(&Circle::new((x + 11, y), 4, c.filled())),
        Swatch::Triangle(c) => area.draw(&TriangleMarker::new((x + 11, y), 6, c.filled())),
        Swatch::Square(c) => area.draw(&Rectangle::new(
            [(x + 7, y - 4), (x + 15, y + 4)],
            c.filled(),
        )),
    }
    .map_err(backend)
}

/// The corner box of `size` px inside `plot` (4 px in from its edges) that covers the fewest of
/// `points` (pixels), with the number covered; ties go to the upper right, upper left, lower
/// right, lower left, in that order.
pub(crate) fn emptiest_corner(
    plot: PxBox,
    size: (f64, f64),
    points: &[(f64, f64)],
) -> (PxBox, usize) {
    let (w, h) = size;
    let corners = [
        (plot.x1 - 4.0 - w, plot.y0 + 4.0),
        (plot.x0 + 4.0, plot.y0 + 4.0),
        (plot.x1 - 4.0 - w, plot.y1 - 4.0 - h),
        (plot.x0 + 4.0, plot.y1 - 4.0 - h),
    ];
    corners
        .iter()
        .map(|&c| {
            let b = PxBox::at(c, size);
            (b, points.iter().filter(|&&p| b.contains(p)).count())
        })
        .min_by_key(|&(_, n)| n)
        .unwrap_or((PxBox::at(corners[0], size), 0))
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

/// Font size of a colour bar's tick labels, px.
const BAR_TICK_PX: u32 = 12;

/// The top edge (px) of a colour bar drawn under a line of text (its title or unit) of `text_px`
/// px centred at height `text_y`: the bar's top tick label, centred on the bar's top edge, then
/// starts 3 px under the text's box, so the two never touch.
pub(crate) fn bar_top_below(text_y: i32, text_px: u32) -> i32 {
    let half = |px: u32| (px as i32 + 1) / 2;
    text_y + half(text_px) + 3 + half(BAR_TICK_PX)
}

/// A vertical colour bar on `area` from `(x, y)` of `w` × `h` px, `lo` at the bottom and `hi` at
/// the top, coloured by `colour(t)` with `t` in [0, 1], with five tick labels (three or two on a
/// bar too short for five).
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
    // Five labels, fewer on a short bar: at least a label's height and 4 px between them.
    let gap = BAR_TICK_PX as i32 + 4;
    let ticks = if h >= 4 * gap {
        5
    } else if h >= 2 * gap {
        3
    } else {
        2
    };
    for i in 0..ticks {
        let t = f64::from(i) / f64::from(ticks - 1);
        let ty = y + h - (t * f64::from(h)).round() as i32;
        area.draw(&PathElement::new(vec![(x + w, ty), (x + w + 4, ty)], INK))
            .map_err(backend)?;
        let text = format(lo + t * (hi - lo));
        label(area, &text, (x + w + 7, ty), BAR_TICK_PX, INK)?;
    }
    Ok(())
}

/// Marks the vertical axis of `frame` as cut (its range does not start at the data's floor or
/// at zero): two short slanted strokes across the axis near its bottom end, and `cut` written
/// beside them.
pub(crate) fn axis_cut<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    frame: &super::PlotFrame,
) -> Result<(), ChartError> {
    let x = frame.left.round() as i32;
    let y = (frame.top + frame.height).round() as i32 - 10;
    area.draw(&Rectangle::new(
        [(x - 5, y - 3), (x + 5, y + 3)],
        WHITE.filled(),
    ))
    .map_err(backend)?;
    for dy in [-3, 3] {
        area.draw(&PathElement::new(
            vec![(x - 6, y + dy + 2), (x + 6, y + dy - 2)],
            INK.stroke_width(1),
        ))
        .map_err(backend)?;
    }
    label(area, "cut", (x + 8, y), 11, INK)
}

/// Marks a dB axis as cut ([`axis_cut`]) where its drawn range (the zoom window's, if any) does
/// not start at 0 dB: a level axis from 62 dB would otherwise read as if the bars started at
/// silence. Returns whether it was marked.
pub(crate) fn db_axis_cut<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    frame: &super::PlotFrame,
) -> Result<bool, ChartError> {
    let cut = frame.y.0 != 0.0;
    if cut {
        axis_cut(area, frame)?;
    }
    Ok(cut)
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

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn placed_labels_never_overlap_each_other_an_obstacle_or_leave_the_bounds() {
        let bounds = PxBox::at((0.0, 0.0), (400.0, 200.0));
        let notes = PxBox::at((0.0, 0.0), (150.0, 40.0));
        // Twelve peaks crowded within 60 px, as the harmonics of a spectrum drawn narrow.
        let anchors: Vec<(f64, f64)> = (0..12)
            .map(|k| (100.0 + 5.0 * f64::from(k), 120.0 - 3.0 * f64::from(k)))
            .collect();
        let sizes = vec![(48.0, 14.0); anchors.len()];
        let placed = place_labels(&anchors, &sizes, bounds, &[notes]);
        assert!(
            placed[0].is_some(),
            "the most important label is always placed"
        );
        let boxes: Vec<PxBox> = placed.iter().flatten().copied().collect();
        assert!(boxes.len() >= 3, "only {} placed", boxes.len());
        for (i, a) in boxes.iter().enumerate() {
            assert!(a.within(&bounds) && !a.intersects(&notes), "{a:?}");
            for b in &boxes[i + 1..] {
                assert!(!a.intersects(b), "{a:?} overlaps {b:?}");
            }
        }
        // Each placed label sits above its anchor (it labels the peak under it).
        for (p, b) in anchors.iter().zip(&placed) {
            if let Some(b) = b {
                assert!(b.y1 <= p.1 && b.x0 <= p.0 + 1.25 * 48.0 && b.x1 >= p.0 - 1.25 * 48.0);
            }
        }
    }

    #[test]
    fn tick_labels_of_one_axis_share_their_decimals_and_differ() {
        use plotters::coord::ranged1d::Ranged;
        for (range, ticks) in [
            ((0.0255, 0.0295), 5),
            ((-1.2, 3.4), 11),
            ((16_000.0, 16_240.0), 6),
            ((2e-6, 9e-6), 4),
        ] {
            let f = TickFormat::new(range, ticks);
            let coord: RangedCoordf64 = (range.0..range.1).into();
            let labels: Vec<String> = coord
                .key_points(ticks)
                .iter()
                .map(|v| f.format(*v))
                .collect();
            let decimals = |s: &str| {
                let mantissa = s.split('e').next().unwrap_or(s);
                mantissa.split('.').nth(1).map_or(0, str::len)
            };
            let d0 = decimals(&labels[0]);
            assert!(
                labels.iter().all(|l| decimals(l) == d0),
                "{range:?}: {labels:?}"
            );
            let mut unique = labels.clone();
            unique.dedup();
            assert_eq!(unique.len(), labels.len(), "{range:?}: {labels:?}");
        }
        // 0.0260 and 0.0290 are written alike: with the same three decimals or both with four.
        let f = TickFormat::new((0.0255, 0.0295), 5);
        assert_eq!(f.format(0.026).len(), f.format(0.029).len());
    }

    #[test]
    fn markers_shrink_with_density_within_their_limits() {
        let plot = (600.0, 400.0);
        // One point, or a few: the largest marker.
        assert_eq!(marker_side(1, plot, (1, 3)), 3);
        assert_eq!(marker_side(0, plot, (1, 3)), 3);
        assert_eq!(marker_side(50, plot, (1, 3)), 3);
        // A point per 64 px² (a marker a quarter of the 8 px share's side): 2 px.
        assert_eq!(marker_side(240_000 / 64, plot, (1, 3)), 2);
        // Thousands of pixels, or more points than pixels: the smallest.
        assert_eq!(marker_side(20_000, plot, (1, 3)), 1);
        assert_eq!(marker_side(10_000_000, plot, (1, 3)), 1);
        assert_eq!(marker_side(10, (0.0, 0.0), (1, 3)), 1);
        // Never larger for more points.
        let sides: Vec<i32> = (1..5000).map(|n| marker_side(n, plot, (1, 5))).collect();
        assert!(sides.windows(2).all(|w| w[1] <= w[0]));
    }

    #[test]
    fn long_titles_are_shortened_to_their_room_never_clipped() {
        let t = "Bifurcation diagram: impact intensity against backlash j";
        assert_eq!(fit_title(t, 14, 1000.0), t);
        assert_eq!(fit_title(t, 14, 200.0), "Bifurcation diagram");
        let t = "Rattle noise per working speed (worst case outlined)";
        assert_eq!(fit_title(t, 14, 300.0), "Rattle noise per working speed");
        for room in [40.0, 120.0, 200.0, 314.0] {
            for t in [t, "Median best Y_r over seeds, interquartile band shaded"] {
                let f = fit_title(t, 14, room);
                assert!(text_width(&f, 14) <= room, "{f:?} in {room}");
            }
        }
        assert!(fit_title(t, 14, 120.0).ends_with('…'));
    }

    #[test]
    fn fewer_ticks_fit_a_short_axis_and_the_emptiest_corner_holds_no_points() {
        assert_eq!(fit_ticks(11, 800.0, 64.0), 11);
        assert_eq!(fit_ticks(11, 200.0, 64.0), 3);
        assert_eq!(fit_ticks(11, 10.0, 64.0), 2);
        let plot = PxBox::at((0.0, 0.0), (300.0, 200.0));
        // Points along the top edge: the legend goes to a bottom corner.
        let pts: Vec<(f64, f64)> = (0..300).map(|x| (f64::from(x), 10.0)).collect();
        let (b, n) = emptiest_corner(plot, (80.0, 40.0), &pts);
        assert_eq!(n, 0);
        assert!(b.y0 > 100.0 && pts.iter().all(|p| !b.contains(*p)));
    }
}
