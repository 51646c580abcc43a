//! Basins of attraction (docs/model.md section 3, "Basins of attraction"): a grid of initial
//! states, the gap z₀ (mm) across and its rate ż₀ (mm/s) up, each cell coloured by the attractor
//! its trajectory settles on, with a legend naming every attractor (period n, impacts per period,
//! sticking or not, its share of the cells).
//!
//! The data are a basins result (`z`, `z_dot`, `cells` row-major with one row per `z_dot`
//! value, `attractors`), read as [`BasinsData`]; a cell may be `null` (not computed yet), so the
//! page can draw the grid while its workers fill it. A cell whose index names no attractor of
//! the list, or an attractor of kind `not_periodic`, is "not periodic within the detector's
//! largest period".

use super::options::ChartOptions;
use super::style::{self, backend, label, Layout, INK};
use super::{ChartError, PlotFrame};
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;

/// One attractor of the grid, as the chart needs it (other fields are ignored).
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct BasinAttractor {
    /// Its index, as the cells give it.
    pub index: u32,
    /// Its period n, in excitation periods (`None` when not periodic).
    #[serde(default)]
    pub period: Option<u32>,
    /// Impacts per excitation period.
    #[serde(default)]
    pub impacts_per_period: f64,
    /// Whether it sticks.
    #[serde(default)]
    pub sticks: bool,
    /// Its kind in words as the result gives it (`not_periodic` is drawn as such).
    #[serde(default)]
    pub kind: Option<String>,
}

/// The chart's data.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct BasinsData {
    /// Initial gaps z₀, m (the columns).
    pub z: Vec<f64>,
    /// Initial rates ż₀, m/s (the rows).
    pub z_dot: Vec<f64>,
    /// `z_dot.len() × z.len()` attractor indices, row-major (row k is `z_dot[k]`); `None` = not
    /// computed yet.
    pub cells: Vec<Option<u32>>,
    /// The attractors found.
    pub attractors: Vec<BasinAttractor>,
}

/// Attractor colours in list order (Okabe–Ito, colour-blind-safe), repeated past eight.
pub const ATTRACTOR_COLOURS: [RGBColor; 7] = [
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 158, 115),
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(204, 121, 167),
    RGBColor(240, 228, 66),
];
/// Cells that reach no periodic attractor within the detector's largest period.
pub const NOT_PERIODIC: RGBColor = RGBColor(55, 55, 55);
/// Cells not computed yet.
pub const PENDING: RGBColor = RGBColor(238, 240, 243);

/// Width of the legend column, px.
const LEGEND_WIDTH: u32 = 250;

/// What a cell shows: the position of its attractor in the list, "not periodic", or pending.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Class {
    Attractor(usize),
    NotPeriodic,
    Pending,
}

impl BasinsData {
    fn check(&self) -> Result<(), ChartError> {
        let (nz, nv) = (self.z.len(), self.z_dot.len());
        if nz == 0 || nv == 0 || self.cells.len() != nz * nv {
            return Err(ChartError::Data(format!(
                "cells must hold z.len() × z_dot.len() = {} entries (got {})",
                nz * nv,
                self.cells.len()
            )));
        }
        if self.z.iter().chain(&self.z_dot).any(|v| !v.is_finite()) {
            return Err(ChartError::Data("z and z_dot must be finite".into()));
        }
        Ok(())
    }

    fn class(&self, cell: Option<u32>) -> Class {
        let Some(index) = cell else {
            return Class::Pending;
        };
        match self.attractors.iter().position(|a| a.index == index) {
            Some(k) if !self.attractors[k].not_periodic() => Class::Attractor(k),
            _ => Class::NotPeriodic,
        }
    }
}

impl BasinAttractor {
    fn not_periodic(&self) -> bool {
        self.period.is_none() || self.kind.as_deref() == Some("not_periodic")
    }

    /// The attractor in words: `period 2, 1 impact/period, sticking`.
    pub fn words(&self) -> String {
        if self.not_periodic() {
            return "not periodic within the largest period".into();
        }
        let n = self.period.unwrap_or(0);
        let ipp = self.impacts_per_period;
        let impacts = if (ipp - ipp.round()).abs() < 1e-9 {
            format!("{}", ipp.round())
        } else {
            format!("{ipp:.2}")
        };
        let noun = if impacts == "1" { "impact" } else { "impacts" };
        let stick = if self.sticks { ", sticking" } else { "" };
        format!("period {n}, {impacts} {noun}/period{stick}")
    }
}

/// The colour of the attractor at position `k` of the list.
pub fn attractor_colour(k: usize) -> RGBColor {
    ATTRACTOR_COLOURS[k % ATTRACTOR_COLOURS.len()]
}

/// The axis range over the cells' outer edges (half a step beyond the end values) and the half
/// step; one value gets ±5 % (±0.5 at 0).
fn edges(v: &[f64]) -> ((f64, f64), f64) {
    match v {
        [a] => {
            let h = if *a == 0.0 { 0.5 } else { 0.05 * a.abs() };
            ((a - h, a + h), h)
        }
        _ => {
            let h = ((v[v.len() - 1] - v[0]) / (v.len() - 1) as f64 / 2.0).abs();
            let (lo, hi) = (v[0].min(v[v.len() - 1]), v[0].max(v[v.len() - 1]));
            let h = if h > 0.0 { h } else { 0.5 };
            ((lo - h, hi + h), h)
        }
    }
}

/// Draws the basins chart.
///
/// Returns one [`PlotFrame`] (the grid, without the legend column), in pixels of `area`: `x` the
/// initial gap z₀ in **mm** (`z` × 1000), `y` the initial rate ż₀ in **mm/s** (`z_dot` × 1000),
/// each spanning the cells' outer edges, half a grid step beyond the end values (±5 % of a single
/// value, ±0.5 at 0). Cell `k` is the rectangle centred on (`z[k mod nz]`, `z_dot[k div nz]`) ×
/// 1000, one step wide and high.
pub fn draw_basins<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &BasinsData,
) -> Result<Vec<PlotFrame>, ChartError> {
    draw_basins_with(area, data, &ChartOptions::default())
}

/// [`draw_basins`] with the chart options: `opts.range` zooms the first plot (display units of its
/// frame), `opts.caption` is written under the chart.
pub fn draw_basins_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &BasinsData,
    opts: &ChartOptions,
) -> Result<Vec<PlotFrame>, ChartError> {
    let area = &super::options::prepare(area, opts)?;
    data.check()?;
    let zs: Vec<f64> = data.z.iter().map(|v| v * 1e3).collect();
    let vs: Vec<f64> = data.z_dot.iter().map(|v| v * 1e3).collect();
    let ((x0, x1), hx) = edges(&zs);
    let ((y0, y1), hy) = edges(&vs);
    area.fill(&WHITE).map_err(backend)?;
    let (w, _) = area.dim_in_pixel();
    let (need, strip) = legend_entries(data);
    // The column as wide as its words need (LEGEND_WIDTH at least), up to 2/5 of the picture;
    // a strip under the plot, with short entries, where even that is too narrow.
    let column = need.max(LEGEND_WIDTH).min(w * 2 / 5);
    let (plot, legend, strip_area) = style::column_or_strip(area, column, need <= column, &strip)?;
    let caption = "Basins of attraction: the attractor each initial state reaches";
    let mut chart =
        Layout::analysis(17, 70).build_in(&plot, caption, x0..x1, y0..y1, &opts.range)?;
    let (x_desc, y_desc) = ("initial gap z₀ (mm)", "initial gap rate ż₀ (mm/s)");
    let frame = PlotFrame::of(area, &chart, x_desc, y_desc);
    let fmt = |v: &f64| style::short(*v);
    style::axes(&mut chart, x_desc, y_desc)
        .disable_mesh()
        .x_labels(style::fit_ticks(8, frame.width, 64.0))
        .y_labels(style::fit_ticks(8, frame.height, 28.0))
        .x_label_formatter(&fmt)
        .y_label_formatter(&fmt)
        .draw()
        .map_err(backend)?;
    let nz = zs.len();
    let mut counts = vec![0usize; data.attractors.len()];
    let (mut other, mut pending) = (0usize, 0usize);
    let cells = data.cells.iter().enumerate().map(|(k, &cell)| {
        let (x, y) = (zs[k % nz], vs[k / nz]);
        let colour = match data.class(cell) {
            Class::Attractor(a) => {
                counts[a] += 1;
                attractor_colour(a)
            }
            Class::NotPeriodic => {
                other += 1;
                NOT_PERIODIC
            }
            Class::Pending => {
                pending += 1;
                PENDING
            }
        };
        Rectangle::new([(x - hx, y - hy), (x + hx, y + hy)], colour.filled())
    });
    chart.draw_series(cells).map_err(backend)?;
    if let Some(legend) = legend {
        draw_legend(&legend, data, &counts, (other, pending))?;
    }
    if let Some(l) = strip_area {
        style::draw_strip(&l, &strip)?;
    }
    Ok(vec![frame])
}

/// The legend's words for the cells not periodic within the largest period searched.
const NOT_PERIODIC_WORDS: &str = "not periodic within the largest period";

/// The cells of each attractor, those not periodic and those pending.
fn cell_counts(data: &BasinsData) -> (Vec<usize>, usize, usize) {
    let mut counts = vec![0usize; data.attractors.len()];
    let (mut other, mut pending) = (0usize, 0usize);
    for &cell in &data.cells {
        match data.class(cell) {
            Class::Attractor(a) => counts[a] += 1,
            Class::NotPeriodic => other += 1,
            Class::Pending => pending += 1,
        }
    }
    (counts, other, pending)
}

/// The width the legend column's words need, px (its heads in 12 px and share lines in 11 px,
/// from 28 px in), and the legend's short entries for a strip under the plot: each attractor's
/// name and share, "not periodic" and "pending" with theirs.
fn legend_entries(data: &BasinsData) -> (u32, Vec<style::Entry>) {
    let (counts, other, pending) = cell_counts(data);
    let total = data.cells.len().max(1) as f64;
    let pc = |n: usize| 100.0 * n as f64 / total;
    let (mut heads, mut lines, mut strip) = (Vec::new(), Vec::new(), Vec::new());
    for (k, a) in data.attractors.iter().enumerate() {
        if a.not_periodic() {
            continue;
        }
        heads.push(format!("A{}: {}", a.index, a.words()));
        lines.push(format!("{:.1} % of the cells", pc(counts[k])));
        strip.push(style::Entry {
            swatch: style::Swatch::Square(attractor_colour(k)),
            label: format!("A{}: {:.0} %", a.index, pc(counts[k])),
        });
    }
    for (n, colour, head, short) in [
        (other, NOT_PERIODIC, NOT_PERIODIC_WORDS, "not periodic"),
        (pending, PENDING, "not computed yet", "pending"),
    ] {
        if n > 0 {
            heads.push(head.to_string());
            lines.push(format!("{:.1} % of the cells", pc(n)));
            strip.push(style::Entry {
                swatch: style::Swatch::Square(colour),
                label: format!("{short}: {:.0} %", pc(n)),
            });
        }
    }
    let need = style::column_need(heads.iter().map(String::as_str), 12, 28.0).max(
        style::column_need(lines.iter().map(String::as_str), 11, 28.0),
    );
    (need, strip)
}

/// The legend column: a swatch per attractor with its words and share of the cells, then "not
/// periodic" and "not computed yet" when there are such cells.
fn draw_legend<DB: DrawingBackend>(
    legend: &DrawingArea<DB, Shift>,
    data: &BasinsData,
    counts: &[usize],
    (other, pending): (usize, usize),
) -> Result<(), ChartError> {
    let total = data.cells.len().max(1) as f64;
    let share = |n: usize| format!("{:.1} % of the cells", 100.0 * n as f64 / total);
    label(legend, "attractors", (8, 40), 14, INK)?;
    let mut y = 64;
    let mut entry = |colour: RGBColor, head: String, words: &str, n: usize| {
        style::filled_box(legend, (8, y - 6), (22, y + 6), colour)?;
        legend
            .draw(&Rectangle::new([(8, y - 6), (22, y + 6)], INK))
            .map_err(backend)?;
        label(legend, &head, (28, y - 1), 12, INK)?;
        let line = if words.is_empty() {
            share(n)
        } else {
            format!("{words}; {}", share(n))
        };
        label(legend, &line, (28, y + 13), 11, INK)?;
        y += 36;
        Ok::<(), ChartError>(())
    };
    for (k, a) in data.attractors.iter().enumerate() {
        if a.not_periodic() {
            continue;
        }
        entry(
            attractor_colour(k),
            format!("A{}: {}", a.index, a.words()),
            "",
            counts[k],
        )?;
    }
    if other > 0 {
        entry(NOT_PERIODIC, NOT_PERIODIC_WORDS.into(), "", other)?;
    }
    if pending > 0 {
        entry(PENDING, "not computed yet".into(), "", pending)?;
    }
    Ok(())
}

/// The basins chart as SVG text.
#[cfg(not(target_arch = "wasm32"))]
pub fn basins_svg(data: &BasinsData, w: u32, h: u32) -> Result<String, ChartError> {
    style::svg_of(w, h, |a| draw_basins(a, data))
}

#[cfg(all(test, not(target_arch = "wasm32")))]
pub(crate) mod tests {
    use super::*;
    use crate::chart::testing::{check_frame, elements, hex, near, num};

    /// A 6 × 4 grid over z₀ 0 … 5 mm and ż₀ −30 … 30 mm/s: cells with z₀ < 2.5 mm reach a
    /// sticking period-1 orbit, the others a bouncing period-1 orbit, except one not periodic and
    /// one pending.
    pub(crate) fn grid() -> BasinsData {
        let z: Vec<f64> = (0..6).map(|i| 1e-3 * f64::from(i)).collect();
        let z_dot: Vec<f64> = (0..4).map(|k| -0.03 + 0.02 * f64::from(k)).collect();
        let mut cells: Vec<Option<u32>> = (0..24)
            .map(|k| Some(if k % 6 < 3 { 0 } else { 1 }))
            .collect();
        cells[23] = Some(7);
        cells[22] = None;
        BasinsData {
            z,
            z_dot,
            cells,
            attractors: vec![
                BasinAttractor {
                    index: 0,
                    period: Some(1),
                    impacts_per_period: 1.0,
                    sticks: true,
                    kind: None,
                },
                BasinAttractor {
                    index: 1,
                    period: Some(1),
                    impacts_per_period: 1.0,
                    sticks: false,
                    kind: None,
                },
            ],
        }
    }

    #[test]
    fn each_cell_is_coloured_by_its_attractor_where_the_frame_puts_it() {
        let data = grid();
        let (w, h) = (800, 420);
        let mut svg = String::new();
        let frames = {
            let root = plotters_svg::SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
            draw_basins(&root, &data).expect("draws")
        };
        let f = &frames[0];
        check_frame(f, (w, h));
        assert_eq!(
            (f.x_label.as_str(), f.y_label.as_str()),
            ("initial gap z₀ (mm)", "initial gap rate ż₀ (mm/s)")
        );
        // Edges half a step beyond the end values, in mm and mm/s.
        assert!(
            (f.x.0 + 0.5).abs() < 1e-9 && (f.x.1 - 5.5).abs() < 1e-9,
            "{f:?}"
        );
        assert!(
            (f.y.0 + 40.0).abs() < 1e-9 && (f.y.1 - 40.0).abs() < 1e-9,
            "{f:?}"
        );
        let rects = elements(&svg, "rect");
        let colour_of = |cell: Option<u32>| match data.class(cell) {
            Class::Attractor(k) => attractor_colour(k),
            Class::NotPeriodic => NOT_PERIODIC,
            Class::Pending => PENDING,
        };
        for (k, &cell) in data.cells.iter().enumerate() {
            let (x, y) = (data.z[k % 6] * 1e3, data.z_dot[k / 6] * 1e3);
            // The cell's top-left corner is at (x − 0.5 mm, y + 10 mm/s).
            let corner = (x - 0.5, y + 10.0);
            assert!(
                rects
                    .iter()
                    .any(|r| r.get("fill") == Some(&hex(colour_of(cell)))
                        && near(f, corner, (num(r, "x"), num(r, "y")))),
                "cell {k} not drawn in its colour at {corner:?}"
            );
        }
        for text in [
            "A0: period 1, 1 impact/period, sticking",
            "A1: period 1, 1 impact/period",
            "not periodic",
            "not computed yet",
            "50.0 % of the cells",
            "41.7 % of the cells",
        ] {
            assert!(svg.contains(text), "missing {text:?}");
        }
        // Colours are distinct per attractor.
        assert_ne!(attractor_colour(0), attractor_colour(1));
    }

    #[test]
    fn draws_at_small_sizes() {
        let data = grid();
        for (w, h) in [(240, 160), (320, 200), (330, 220), (360, 240), (480, 320)] {
            // issue 17: every chart draws from a phone's column up, its title never clipped
            let svg = basins_svg(&data, w, h).unwrap_or_else(|e| panic!("{w} x {h}: {e}"));
            crate::chart::testing::check_titles_fit(&svg, w);
        }
    }

    #[test]
    fn a_grid_of_the_wrong_size_is_refused() {
        let mut data = grid();
        data.cells.pop();
        let e = basins_svg(&data, 700, 400).expect_err("short");
        assert!(e.to_string().contains("cells must hold"), "{e}");
    }
}
