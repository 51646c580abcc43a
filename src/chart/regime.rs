//! The regime map: a grid of two swept parameters (display units on both axes), each cell
//! coloured by a chosen metric of its motion: impacts per period, period n, the largest Lyapunov
//! exponent (diverging scale around 0, superstable orbits in their own colour) or the largest
//! impact intensity; a colour bar and swatches on the right; and the analytic rattle threshold
//! Γ = max(−ÿ)/(F/m) = 1 drawn over it as a contour (marching squares on Γ at the cell centres).
//!
//! The data deserialise from the `MapResult` JSON; a cell may be `null` (not computed yet), so
//! the page can draw a map while its workers fill it.

use super::bifurcation::axis_display;
use super::options::ChartOptions;
use super::style::{self, backend, label, Layout, Xy, INK};
use super::{ChartError, PlotFrame};
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;

/// The motion of a cell, as the chart needs it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct CellMotion {
    /// Motion class (`no_impact`, `periodic_sticking`, `periodic`, `chaotic`, `aperiodic`).
    pub class: String,
    /// Impacts per period.
    pub impacts_per_period: f64,
    /// Period n, `None` when not periodic.
    pub period: Option<u32>,
    /// Largest Lyapunov exponent per period, `None` when superstable (−∞).
    pub lyapunov_per_period: Option<f64>,
    /// Largest |I|, N·s.
    pub max_abs_intensity: f64,
}

/// One computed cell.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct RegimeCell {
    /// Motion.
    pub motion: CellMotion,
    /// Rattle-threshold ratio Γ.
    pub threshold_ratio: f64,
}

/// The chart's data: axis paths and values (SI), cells row-major (y outer), `None` = pending.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct RegimeData {
    /// Scenario paths of the x and y parameters.
    pub parameters: (String, String),
    /// x values, SI.
    pub x: Vec<f64>,
    /// y values, SI.
    pub y: Vec<f64>,
    /// `y.len() × x.len()` cells.
    pub cells: Vec<Option<RegimeCell>>,
}

/// The colouring metric.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Metric {
    /// Impacts per period (sequential).
    ImpactsPerPeriod,
    /// Period n (categorical).
    Period,
    /// Largest Lyapunov exponent per period (diverging; superstable separate).
    Lyapunov,
    /// Largest |I| (sequential), N·s.
    Intensity,
}

impl Metric {
    /// Parses `impacts`, `period`, `lyapunov` or `intensity`.
    pub fn parse(s: &str) -> Result<Self, ChartError> {
        match s {
            "impacts" => Ok(Metric::ImpactsPerPeriod),
            "period" => Ok(Metric::Period),
            "lyapunov" => Ok(Metric::Lyapunov),
            "intensity" => Ok(Metric::Intensity),
            o => Err(ChartError::Data(format!(
                "metric must be `impacts`, `period`, `lyapunov` or `intensity` (got `{o}`)"
            ))),
        }
    }
}

/// No impact in the recorded window.
pub const NO_IMPACT: RGBColor = RGBColor(225, 228, 232);
/// Superstable (sticking) orbits on the Lyapunov map.
pub const SUPERSTABLE: RGBColor = RGBColor(0, 109, 44);
/// Not periodic, on the period map.
pub const NOT_PERIODIC: RGBColor = RGBColor(55, 55, 55);
/// Threshold contour.
pub const THRESHOLD: RGBColor = RGBColor(0, 0, 0);
/// Period-n colours, n = 1, 2, ….
pub const PERIOD_COLOURS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(188, 189, 34),
];

/// Marching squares: segments (in grid-index coordinates) where the bilinear field `f` crosses
/// `level`; `f[j][i]` is `None` where unknown (those squares are skipped).
pub fn contour(f: &[Vec<Option<f64>>], level: f64) -> Vec<[(f64, f64); 2]> {
    let mut out = Vec::new();
    for j in 0..f.len().saturating_sub(1) {
        for i in 0..f[j].len().saturating_sub(1) {
            let c = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
            let v: Vec<f64> = c
                .iter()
                .filter_map(|&(a, b)| f[b].get(a).copied().flatten())
                .filter(|v| v.is_finite())
                .collect();
            if v.len() < 4 {
                continue;
            }
            let mut cuts = Vec::new();
            for k in 0..4 {
                let (a, b) = (v[k] - level, v[(k + 1) % 4] - level);
                if (a < 0.0) != (b < 0.0) {
                    let t = a / (a - b);
                    let (p, q) = (c[k], c[(k + 1) % 4]);
                    cuts.push((
                        p.0 as f64 + t * (q.0 as f64 - p.0 as f64),
                        p.1 as f64 + t * (q.1 as f64 - p.1 as f64),
                    ));
                }
            }
            // 2 crossings: one segment; 4 (a saddle): pair them by the centre's side.
            match cuts.len() {
                2 => out.push([cuts[0], cuts[1]]),
                4 => {
                    let centre = v.iter().sum::<f64>() / 4.0 - level;
                    if (centre < 0.0) == (v[0] - level < 0.0) {
                        out.push([cuts[0], cuts[3]]);
                        out.push([cuts[1], cuts[2]]);
                    } else {
                        out.push([cuts[0], cuts[1]]);
                        out.push([cuts[2], cuts[3]]);
                    }
                }
                _ => {}
            }
        }
    }
    out
}

fn half_steps(v: &[f64]) -> (f64, f64) {
    match v {
        [] => (-1.0, 1.0),
        [a] => {
            let h = if *a == 0.0 { 0.5 } else { 0.05 * a.abs() };
            (a - h, a + h)
        }
        _ => {
            let h = (v[v.len() - 1] - v[0]) / (v.len() - 1) as f64 / 2.0;
            let (a, b) = (v[0] - h, v[v.len() - 1] + h);
            (a.min(b), a.max(b))
        }
    }
}

/// Width of the colour-bar column, px.
const LEGEND_WIDTH: u32 = 210;
/// Least width of the legend column on a narrow picture, px (at most half the picture).
const NARROW_COLUMN: u32 = 154;
/// Height the legend needs under its colour bar, px: a swatch, "no impact", the threshold and
/// its note, and the cells pending.
const BELOW_BAR: i32 = 20 + 22 + 30 + 16 + 14;

/// Draws the regime map coloured by `metric`.
///
/// Returns one [`PlotFrame`] (the grid, without the legend column), in pixels of `area`:
/// `x` and `y` are the two parameters in their **display units** ([`axis_display`] of
/// `data.parameters.0` / `.1`: display value = SI value × `scale`, e.g. drag force in N, backlash
/// in mm), absolute values. The frame spans the cells' outer edges: half a grid step h beyond the
/// smallest and largest values (`x = (min − h, max + h)` in display units; for a single value
/// ±5 % of it, ±0.5 at 0). Cell `k` (`data.cells[k]`) is the rectangle centred
/// on (`x[k mod nx]`, `y[k div nx]`) × scale, one grid step wide and high.
pub fn draw_regime_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &RegimeData,
    metric: Metric,
) -> Result<Vec<PlotFrame>, ChartError> {
    draw_regime_map_with(area, data, metric, &ChartOptions::default())
}

/// [`draw_regime_map`] with the chart options: `opts.range` zooms the first plot (display units of its
/// frame), `opts.caption` is written under the chart.
pub fn draw_regime_map_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &RegimeData,
    metric: Metric,
    opts: &ChartOptions,
) -> Result<Vec<PlotFrame>, ChartError> {
    let area = &super::options::prepare(area, opts)?;
    let (nx, ny) = (data.x.len(), data.y.len());
    if nx == 0 || ny == 0 || data.cells.len() != nx * ny {
        return Err(ChartError::Data(format!(
            "cells must hold x.len() × y.len() = {} entries (got {})",
            nx * ny,
            data.cells.len()
        )));
    }
    if data.x.iter().chain(&data.y).any(|v| !v.is_finite()) {
        return Err(ChartError::Data("x and y must be finite".into()));
    }
    let (ax, ay) = (
        axis_display(&data.parameters.0),
        axis_display(&data.parameters.1),
    );
    let grid = Grid::of(data, ax.scale, ay.scale);
    let scale = Scale::of(data);

    area.fill(&WHITE).map_err(backend)?;
    let (w, _) = area.dim_in_pixel();
    // A narrow picture (a phone's) keeps its legend column at least NARROW_COLUMN wide, with
    // short words.
    let column = LEGEND_WIDTH.min(w * 2 / 5).max(NARROW_COLUMN.min(w / 2));
    let (plot, legend) = area.split_horizontally(w - column);
    let caption = format!("Regime map: {}", title(metric));
    let (x, y) = (grid.x_range, grid.y_range);
    let mut chart =
        Layout::analysis(18, 70).build_in(&plot, caption, x.0..x.1, y.0..y.1, &opts.range)?;
    let (x_desc, y_desc) = (ax.axis_title(), ay.axis_title());
    let frame = PlotFrame::of(area, &chart, x_desc.as_str(), y_desc.as_str());
    // One number of decimals per axis (style::TickFormat), not each tick's own.
    let x_ticks = style::fit_ticks(8, frame.width, 64.0);
    let y_ticks = style::fit_ticks(8, frame.height, 28.0);
    let fx = style::TickFormat::new(frame.x, x_ticks);
    let fy = style::TickFormat::new(frame.y, y_ticks);
    let (fmt_x, fmt_y) = (|v: &f64| fx.format(*v), |v: &f64| fy.format(*v));
    style::axes(&mut chart, &x_desc, &y_desc)
        .disable_mesh()
        .x_labels(x_ticks)
        .y_labels(y_ticks)
        .x_label_formatter(&fmt_x)
        .y_label_formatter(&fmt_y)
        .draw()
        .map_err(backend)?;
    let pending = draw_cells(&mut chart, data, &grid, &|c| scale.colour(metric, c))?;
    draw_threshold(&mut chart, data, &grid)?;
    draw_legend(&legend, metric, &scale, pending)?;
    Ok(vec![frame])
}

/// The legend's heading for `metric` in a narrow column.
fn short_title(metric: Metric) -> &'static str {
    match metric {
        Metric::ImpactsPerPeriod => "impacts/period",
        Metric::Period => "period n",
        Metric::Lyapunov => "Lyapunov exp.",
        Metric::Intensity => "max. intensity",
    }
}

/// The chart's title for `metric`.
fn title(metric: Metric) -> &'static str {
    match metric {
        Metric::ImpactsPerPeriod => "impacts per period",
        Metric::Period => "period n",
        Metric::Lyapunov => "largest Lyapunov exponent",
        Metric::Intensity => "largest impact intensity",
    }
}

/// The grid in display units: the parameter values, the axes' ranges over the cells' outer
/// edges and the cells' half widths.
struct Grid {
    /// x values in display units.
    xs: Vec<f64>,
    /// y values in display units.
    ys: Vec<f64>,
    /// The horizontal axis's range.
    x_range: (f64, f64),
    /// The vertical axis's range.
    y_range: (f64, f64),
    /// Half the width of a cell.
    hx: f64,
    /// Half the height of a cell.
    hy: f64,
}

impl Grid {
    /// The grid of `data` with display value = SI value × `x_scale` (`y_scale`).
    fn of(data: &RegimeData, x_scale: f64, y_scale: f64) -> Self {
        let xs: Vec<f64> = data.x.iter().map(|v| v * x_scale).collect();
        let ys: Vec<f64> = data.y.iter().map(|v| v * y_scale).collect();
        let (x_range, y_range) = (half_steps(&xs), half_steps(&ys));
        let half = |v: &[f64], (lo, hi): (f64, f64)| {
            if v.len() > 1 {
                (v[1] - v[0]).abs() / 2.0
            } else {
                (hi - lo) / 2.0
            }
        };
        Grid {
            hx: half(&xs, x_range),
            hy: half(&ys, y_range),
            xs,
            ys,
            x_range,
            y_range,
        }
    }

    /// The display coordinates of a point in grid-index coordinates (linear between values).
    fn at(&self, (i, j): (f64, f64)) -> (f64, f64) {
        let lerp = |v: &[f64], t: f64| {
            let k = (t.floor() as usize).min(v.len().saturating_sub(2));
            if v.len() < 2 {
                v[0]
            } else {
                v[k] + (t - k as f64) * (v[k + 1] - v[k])
            }
        };
        (lerp(&self.xs, i), lerp(&self.ys, j))
    }
}

/// The largest values of the colour scales over the computed cells.
struct Scale {
    /// Largest impacts per period.
    ipp_max: f64,
    /// Largest |I|, N·s.
    i_max: f64,
    /// Largest |λ| per period.
    l_max: f64,
    /// Largest period n, 1 to 8.
    n_max: u32,
}

impl Scale {
    /// The scales of `data`'s computed cells.
    fn of(data: &RegimeData) -> Self {
        let cells = || data.cells.iter().flatten();
        let max_of = |f: &dyn Fn(&RegimeCell) -> f64| {
            cells().map(f).filter(|v| v.is_finite()).fold(0.0, f64::max)
        };
        Scale {
            ipp_max: max_of(&|c| c.motion.impacts_per_period).max(1e-9),
            i_max: max_of(&|c| c.motion.max_abs_intensity).max(1e-12),
            l_max: max_of(&|c| c.motion.lyapunov_per_period.map_or(0.0, f64::abs)).max(1e-3),
            n_max: cells()
                .filter_map(|c| c.motion.period)
                .max()
                .unwrap_or(1)
                .clamp(1, 8),
        }
    }

    /// The colour of cell `c` on the map of `metric`.
    fn colour(&self, metric: Metric, c: &RegimeCell) -> RGBColor {
        let m = &c.motion;
        if m.class == "no_impact" {
            return NO_IMPACT;
        }
        match metric {
            Metric::ImpactsPerPeriod => style::sequential(m.impacts_per_period / self.ipp_max),
            Metric::Intensity => style::sequential(m.max_abs_intensity / self.i_max),
            Metric::Period => m.period.map_or(NOT_PERIODIC, |n| {
                PERIOD_COLOURS[(n.clamp(1, 8) - 1) as usize]
            }),
            Metric::Lyapunov => m
                .lyapunov_per_period
                .map_or(SUPERSTABLE, |l| style::diverging(l / self.l_max)),
        }
    }
}

/// Draws every cell, a pending one in pale grey; returns the number pending.
fn draw_cells<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Xy>,
    data: &RegimeData,
    grid: &Grid,
    colour: &dyn Fn(&RegimeCell) -> RGBColor,
) -> Result<usize, ChartError> {
    let nx = grid.xs.len();
    let mut pending = 0;
    for (k, cell) in data.cells.iter().enumerate() {
        let (cx, cy) = (grid.xs[k % nx], grid.ys[k / nx]);
        let rect = [(cx - grid.hx, cy - grid.hy), (cx + grid.hx, cy + grid.hy)];
        let fill = match cell {
            Some(c) => colour(c),
            None => {
                pending += 1;
                RGBColor(246, 247, 249)
            }
        };
        chart
            .draw_series([Rectangle::new(rect, fill.filled())])
            .map_err(backend)?;
    }
    Ok(pending)
}

/// Draws the threshold Γ = 1 through the cell centres.
fn draw_threshold<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Xy>,
    data: &RegimeData,
    grid: &Grid,
) -> Result<(), ChartError> {
    let nx = grid.xs.len();
    let field: Vec<Vec<Option<f64>>> = (0..grid.ys.len())
        .map(|j| {
            (0..nx)
                .map(|i| data.cells[j * nx + i].as_ref().map(|c| c.threshold_ratio))
                .collect()
        })
        .collect();
    let segments = contour(&field, 1.0);
    chart
        .draw_series(segments.iter().map(|s| {
            PathElement::new(
                vec![grid.at(s[0]), grid.at(s[1])],
                THRESHOLD.stroke_width(3),
            )
        }))
        .map_err(backend)?;
    Ok(())
}

/// Left edge of the legend's marks, px from the legend column's left edge.
const LX: i32 = 10;

/// A legend swatch at height `ly`: a box of colour `c` outlined in ink, then `text`.
fn swatch<DB: DrawingBackend>(
    legend: &DrawingArea<DB, Shift>,
    ly: i32,
    c: RGBColor,
    text: &str,
) -> Result<(), ChartError> {
    style::filled_box(legend, (LX, ly - 7), (LX + 16, ly + 7), c)?;
    legend
        .draw(&Rectangle::new([(LX, ly - 7), (LX + 16, ly + 7)], INK))
        .map_err(backend)?;
    label(legend, text, (LX + 24, ly), 13, INK)
}

/// The legend column: the metric's colour bar or swatches, no impact, the threshold and the
/// number of cells pending.
fn draw_legend<DB: DrawingBackend>(
    legend: &DrawingArea<DB, Shift>,
    metric: Metric,
    scale: &Scale,
    pending: usize,
) -> Result<(), ChartError> {
    // A narrow column (a phone's) gets the short words; a low one a shorter colour bar.
    let narrow = legend.dim_in_pixel().0 < LEGEND_WIDTH;
    let mut ly = if narrow { 40 } else { 50 };
    let heading = if narrow {
        short_title(metric)
    } else {
        title(metric)
    };
    label(legend, heading, (LX, ly), 14, INK)?;
    ly = draw_key(legend, ly + 22, metric, scale, narrow)?;
    swatch(legend, ly, NO_IMPACT, "no impact")?;
    ly += 30;
    legend
        .draw(&PathElement::new(
            vec![(LX, ly), (LX + 16, ly)],
            THRESHOLD.stroke_width(3),
        ))
        .map_err(backend)?;
    let (line, note) = if narrow {
        ("threshold Γ = 1", "max(−ÿ) = F/m")
    } else {
        ("rattle threshold Γ = 1", "(analytic: max(−ÿ) = F/m)")
    };
    label(legend, line, (LX + 24, ly), 13, INK)?;
    label(legend, note, (LX + 24, ly + 16), 12, INK)?;
    if pending > 0 {
        label(
            legend,
            &format!("{pending} cells pending"),
            (LX, ly + 40),
            12,
            RGBColor(95, 107, 122),
        )?;
    }
    Ok(())
}

/// The key of `metric`'s colours from height `ly`: a colour bar with its unit, or one swatch
/// per period; returns the height of the next legend line.
fn draw_key<DB: DrawingBackend>(
    legend: &DrawingArea<DB, Shift>,
    mut ly: i32,
    metric: Metric,
    scale: &Scale,
    narrow: bool,
) -> Result<i32, ChartError> {
    // The bar 170 px tall, shorter where the column is low: the lines under it (superstable,
    // no impact, the threshold and its note: BELOW_BAR px) stay inside the picture.
    let (_, h) = legend.dim_in_pixel();
    let room = h as i32 - style::bar_top_below(ly, 13) - BELOW_BAR;
    let bar_h = room.clamp(40, 170);
    let bar = |ly: i32, range, colour: &dyn Fn(f64) -> RGBColor| {
        style::colour_bar(legend, (LX, ly), (22, bar_h), range, colour, &style::short)
    };
    match metric {
        Metric::ImpactsPerPeriod | Metric::Intensity => {
            let (hi, unit) = match metric {
                Metric::ImpactsPerPeriod => (scale.ipp_max, "1/period"),
                _ => (scale.i_max, "N·s"),
            };
            label(legend, &format!("({unit})"), (LX, ly), 13, INK)?;
            let top = style::bar_top_below(ly, 13);
            bar(top, (0.0, hi), &style::sequential)?;
            ly = top + bar_h + 20;
        }
        Metric::Lyapunov => {
            label(legend, "(1/period)", (LX, ly), 13, INK)?;
            let l = scale.l_max;
            let top = style::bar_top_below(ly, 13);
            bar(top, (-l, l), &|t| style::diverging(2.0 * t - 1.0))?;
            ly = top + bar_h + 20;
            let words = if narrow {
                "superstable"
            } else {
                "superstable (−∞)"
            };
            swatch(legend, ly, SUPERSTABLE, words)?;
            ly += 22;
        }
        Metric::Period => {
            for n in 1..=scale.n_max {
                let more = if n == 8 { " or more" } else { "" };
                let c = PERIOD_COLOURS[(n - 1) as usize];
                swatch(legend, ly, c, &format!("period {n}{more}"))?;
                ly += 22;
            }
            swatch(legend, ly, NOT_PERIODIC, "not periodic")?;
            ly += 22;
        }
    }
    Ok(ly)
}

/// The regime map of a finished map run as SVG text.
#[cfg(not(target_arch = "wasm32"))]
pub fn regime_svg(
    result: &crate::analysis::sweep::MapResult,
    metric: Metric,
    width: u32,
    height: u32,
) -> Result<String, ChartError> {
    let data: RegimeData = serde_json::to_value(result)
        .and_then(serde_json::from_value)
        .map_err(|e| ChartError::Data(e.to_string()))?;
    style::svg_of(width, height, |root| draw_regime_map(root, &data, metric))
}

#[cfg(all(test, not(target_arch = "wasm32")))]
pub(crate) mod tests {
    use super::*;
    use crate::analysis::sweep::{run_map, AxisFile, BaseScenario, MapFile, MapResult};
    use crate::scenario::RunFile;

    #[test]
    fn marching_squares_finds_a_straight_threshold() {
        // f = i: the level 1.5 runs between columns 1 and 2.
        let f: Vec<Vec<Option<f64>>> = (0..3)
            .map(|_| (0..4).map(|i| Some(i as f64)).collect())
            .collect();
        let s = contour(&f, 1.5);
        assert_eq!(s.len(), 2);
        assert!(s.iter().flatten().all(|p| (p.0 - 1.5).abs() < 1e-12));
        let mut g = f.clone();
        g[0][1] = None;
        assert_eq!(
            contour(&g, 1.5).len(),
            1,
            "unknown corners skip their square"
        );
    }

    /// A 5 × 4 regime map of table 1 over drag force and the first harmonic's amplitude (10 + 5
    /// periods a cell), spanning the rattle threshold.
    pub(crate) fn table1_map() -> MapResult {
        let f = MapFile {
            notes: None,
            scenario: BaseScenario::Preset("table1".into()),
            x: AxisFile {
                parameter: "drag_force".into(),
                from: 0.2,
                to: 2.0,
                steps: 5.0,
            },
            y: AxisFile {
                parameter: "harmonics[0].amplitude".into(),
                from: 2.0,
                to: 8.0,
                steps: 4.0,
            },
            run: Some(RunFile {
                transient_periods: Some(10.0),
                record_periods: Some(5.0),
                ..RunFile::default()
            }),
        };
        run_map(&f.validate().expect("valid"), &mut |_, _| true).expect("runs")
    }

    #[test]
    fn map_svg_has_cells_colour_bar_threshold_and_units() {
        let r = table1_map();
        assert!(
            r.cells.iter().any(|c| c.threshold_ratio < 1.0)
                && r.cells.iter().any(|c| c.threshold_ratio > 1.0)
        );
        for (metric, text) in [
            (Metric::ImpactsPerPeriod, "1/period"),
            (Metric::Period, "not periodic"),
            (Metric::Lyapunov, "superstable (−∞)"),
            (Metric::Intensity, "N·s"),
        ] {
            let unit = match metric {
                Metric::ImpactsPerPeriod | Metric::Lyapunov => Some("(1/period)"),
                Metric::Intensity => Some("(N·s)"),
                Metric::Period => None,
            };
            for (w, h) in [
                (240, 160),
                (320, 200),
                (330, 220),
                (360, 240),
                (480, 320),
                (900, 480),
                (1600, 900),
            ] {
                // issue 17: every chart draws from a phone's column up
                let svg = regime_svg(&r, metric, w, h).unwrap_or_else(|e| panic!("{w} x {h}: {e}"));
                // The colour bar's unit clear of its top tick label (and of every other text).
                if let Some(unit) = unit {
                    crate::chart::testing::check_text_clear(&svg, unit, (w, h));
                }
                crate::chart::testing::check_titles_fit(&svg, w);
            }
            let svg = regime_svg(&r, metric, 900, 480).expect("draws");
            for t in [
                text,
                "drag force F (N)",
                "amplitude H of harmonic 1 (rad/s)",
                "rattle threshold Γ = 1",
            ] {
                assert!(svg.contains(t), "{metric:?}: missing {t:?}");
            }
            assert!(svg.matches("<rect").count() >= 20, "{metric:?}: cells");
            assert!(
                svg.contains("stroke=\"#000000\""),
                "{metric:?}: no threshold contour"
            );
        }
        assert!(Metric::parse("n").is_err());
    }
}
