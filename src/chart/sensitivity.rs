//! The global-sensitivity chart (docs/model.md section 5, "Sensitivity and tolerances"): per
//! design variable, the Sobol first-order index S_i and the total index ST_i of Y_r as grouped
//! bars, each with its bootstrap interval as a whisker, and a legend.
//!
//! The data deserialise from what `rattlelab sensitivity` and the JS export `sensitivity` return
//! (`variables`, `first_order`, `total`, `level`); extra fields are ignored.

use super::options::ChartOptions;
use super::style::{self, backend, label, Layout, Xy, INK};
use super::{ChartError, PlotFrame};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};
use serde::Deserialize;

/// An index with its interval as the chart needs it.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
pub struct IndexBar {
    /// The estimate (dimensionless).
    pub value: f64,
    /// Lower end of its interval.
    pub low: f64,
    /// Upper end of its interval.
    pub high: f64,
}

/// The sensitivity chart's data.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct SensitivityChart {
    /// The variables' document paths (`stages[0].mass`, …), written short under the bars
    /// (`m1`, `j1`, …).
    pub variables: Vec<String>,
    /// First-order indices, one per variable.
    pub first_order: Vec<IndexBar>,
    /// Total indices, one per variable.
    pub total: Vec<IndexBar>,
    /// Confidence level of the intervals (default 0.95).
    #[serde(default)]
    pub level: Option<f64>,
}

/// Bar colour of the first-order indices.
const FIRST: RGBColor = RGBColor(31, 119, 180);
/// Bar colour of the total indices.
const TOTAL: RGBColor = RGBColor(230, 120, 20);

/// The short name of a variable written under its bars: `m3` for `stages[2].mass`, `j3` for a
/// backlash, `F3` for a drag force, `e3` for a restitution, `H2` for the second harmonic's
/// amplitude; any other path as written.
pub fn short_name(path: &str) -> String {
    let index = |s: &str| -> Option<usize> {
        let open = s.find('[')?;
        let close = s[open..].find(']')? + open;
        s[open + 1..close].parse().ok()
    };
    let Some(k) = index(path) else {
        return path.to_string();
    };
    let letter = match path.rsplit('.').next() {
        Some("mass") => "m",
        Some("backlash") => "j",
        Some("drag_force") => "F",
        Some("restitution") => "e",
        Some("amplitude") => "H",
        _ => return path.to_string(),
    };
    format!("{letter}{}", k + 1)
}

fn check(data: &SensitivityChart) -> Result<(), ChartError> {
    let n = data.variables.len();
    if n == 0 || data.first_order.len() != n || data.total.len() != n {
        return Err(ChartError::Data(
            "variables, first_order and total must give the same number (at least 1) of entries"
                .into(),
        ));
    }
    for (name, list) in [("first_order", &data.first_order), ("total", &data.total)] {
        for (i, b) in list.iter().enumerate() {
            if !(b.value.is_finite() && b.low.is_finite() && b.high.is_finite()) {
                return Err(ChartError::Data(format!("{name}[{i}] must be finite")));
            }
        }
    }
    Ok(())
}

/// Draws the sensitivity chart.
///
/// Returns one [`PlotFrame`], in pixels of `area`. Its `x` is categorical: variable i (0-based)
/// occupies x from i to i + 1 and is centred at x = i + 0.5 (S_i's bar from i + 0.14 to
/// i + 0.48, ST_i's from i + 0.51 to i + 0.85); `x_categories[i]` is the variable's short name.
/// Its `y` is the index (dimensionless share of Var Y_r), from min(0, lowest interval end) to
/// room for the legend over the highest.
pub fn draw_sensitivity<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &SensitivityChart,
) -> Result<Vec<PlotFrame>, ChartError> {
    draw_sensitivity_with(area, data, &ChartOptions::default())
}

/// [`draw_sensitivity`] with the chart options: `opts.range` zooms the first plot (display units of its
/// frame), `opts.caption` is written under the chart.
pub fn draw_sensitivity_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &SensitivityChart,
    opts: &ChartOptions,
) -> Result<Vec<PlotFrame>, ChartError> {
    let area = &super::options::prepare(area, opts)?;
    check(data)?;
    let n = data.variables.len();
    let all = data.first_order.iter().chain(&data.total);
    let lo = all.clone().map(|b| b.low.min(b.value)).fold(0.0, f64::min);
    let hi = all
        .map(|b| b.high.max(b.value))
        .fold(0.0, f64::max)
        .max(0.05);
    let floor = if lo < 0.0 { lo - 0.05 * (hi - lo) } else { 0.0 };
    let top = hi + 0.3 * (hi - floor);
    area.fill(&WHITE).map_err(backend)?;
    let level = data.level.unwrap_or(0.95);
    let (w, h) = area.dim_in_pixel();
    // The legend row in the plot's top where it fits (from about 78 px in, to the margin), else
    // a strip under the plot: the entries in rows, then the letters used, in lines.
    let interval = format!("{:.0} % bootstrap interval", 100.0 * level);
    let row = (278.0 + style::text_width(&interval, 13)).max(style::text_width(KEY, 12));
    let strip = (78.0 + row > f64::from(w) - 12.0).then(|| {
        let width = f64::from(w) - 16.0;
        let entries = strip_entries(level);
        let key = key_lines(&data.variables, width);
        let (_, (_, lh)) = style::legend_layout(&entries, width);
        let strip_h = (lh + 4.0 + 15.0 * key.len() as f64).ceil() as u32;
        (entries, key, strip_h)
    });
    let (plot, strip) = match strip {
        Some((entries, key, strip_h)) if strip_h <= h / 3 => {
            let (plot, below) = area.split_vertically(h - strip_h);
            (plot, Some((below, entries, key)))
        }
        _ => (area.clone(), None),
    };
    let caption = "Sobol indices of Y_r per design variable";
    let mut chart = Layout::analysis(17, 56).build_in(
        &plot,
        caption,
        0.0..n as f64,
        floor..top,
        &opts.range,
    )?;
    let names: Vec<String> = data.variables.iter().map(|v| short_name(v)).collect();
    let (x_desc, y_desc) = ("design variable", "Sobol index (share of Var Y_r)");
    let frame = PlotFrame::of(area, &chart, x_desc, y_desc).with_categories(names.clone());
    let name_of = |v: &f64| {
        let k = v - 0.5;
        if (k - k.round()).abs() < 1e-6 && k >= 0.0 {
            names.get(k.round() as usize).cloned().unwrap_or_default()
        } else {
            String::new()
        }
    };
    let ticks = |v: &f64| format!("{v:.2}");
    style::axes(&mut chart, x_desc, y_desc)
        .disable_x_mesh()
        .x_labels(2 * n + 1)
        .x_label_formatter(&name_of)
        .y_labels(style::fit_ticks(8, frame.height, 28.0))
        .y_label_formatter(&ticks)
        .draw()
        .map_err(backend)?;
    draw_bars(&mut chart, data, 0.0)?;
    match strip {
        None => {
            let (lx, ly) = style::pixel(area, &chart, (0.0, top));
            legend(area, (lx + 10, ly + 12), level)?;
        }
        Some((below, entries, key)) => {
            let b = style::draw_strip(&below, &entries)?;
            for (k, line) in key.iter().enumerate() {
                let y = (b.y1 + 9.0 + 15.0 * k as f64) as i32;
                label(&below, line, (8, y), 12, INK)?;
            }
        }
    }
    Ok(vec![frame])
}

/// What the letters of the variables' short names stand for.
const KEY: &str =
    "m: idler mass, j: backlash, F: drag force, e: restitution, H: excitation amplitude";

/// The legend strip's entries: both indices and the interval's whisker.
fn strip_entries(level: f64) -> Vec<style::Entry> {
    vec![
        style::Entry {
            swatch: style::Swatch::Square(FIRST),
            label: "first order S_i".into(),
        },
        style::Entry {
            swatch: style::Swatch::Square(TOTAL),
            label: "total ST_i".into(),
        },
        style::Entry {
            swatch: style::Swatch::Line(INK, false),
            label: format!("{:.0} % interval", 100.0 * level),
        },
    ]
}

/// The [`KEY`] of the letters `variables` use, in lines no wider than `width` px (12 px text).
fn key_lines(variables: &[String], width: f64) -> Vec<String> {
    let used: Vec<String> = variables
        .iter()
        .map(|v| {
            short_name(v)
                .trim_end_matches(|c: char| c.is_ascii_digit())
                .to_string()
        })
        .collect();
    let mut lines: Vec<String> = Vec::new();
    for part in KEY.split(", ") {
        let letter = part.split(':').next().unwrap_or("");
        if !used.iter().any(|u| u == letter) {
            continue;
        }
        match lines.last_mut() {
            Some(l) if style::text_width(&format!("{l}, {part}"), 12) <= width => {
                *l = format!("{l}, {part}");
            }
            _ => lines.push(part.to_string()),
        }
    }
    lines
}

/// The bars from 0 and their whiskers.
fn draw_bars<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Xy>,
    data: &SensitivityChart,
    base: f64,
) -> Result<(), ChartError> {
    for i in 0..data.variables.len() {
        let x = i as f64;
        for (j, (b, colour)) in [(data.first_order[i], FIRST), (data.total[i], TOTAL)]
            .into_iter()
            .enumerate()
        {
            let x0 = x + 0.14 + 0.37 * j as f64;
            let x1 = x0 + 0.34;
            chart
                .draw_series([Rectangle::new([(x0, base), (x1, b.value)], colour.filled())])
                .map_err(backend)?;
            let xm = 0.5 * (x0 + x1);
            let cap = 0.08;
            let whisker = [
                vec![(xm, b.low), (xm, b.high)],
                vec![(xm - cap, b.low), (xm + cap, b.low)],
                vec![(xm - cap, b.high), (xm + cap, b.high)],
            ];
            chart
                .draw_series(
                    whisker
                        .into_iter()
                        .map(|p| PathElement::new(p, INK.stroke_width(2))),
                )
                .map_err(backend)?;
        }
    }
    Ok(())
}

/// The legend from `(lx, ly)` (pixels of `area`).
fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (lx, ly): (i32, i32),
    level: f64,
) -> Result<(), ChartError> {
    style::filled_box(area, (lx, ly - 5), (lx + 14, ly + 5), FIRST)?;
    label(area, "first order S_i", (lx + 20, ly), 13, INK)?;
    style::filled_box(area, (lx + 150, ly - 5), (lx + 164, ly + 5), TOTAL)?;
    label(area, "total ST_i", (lx + 170, ly), 13, INK)?;
    area.draw(&PathElement::new(
        vec![(lx + 270, ly - 6), (lx + 270, ly + 6)],
        INK.stroke_width(2),
    ))
    .map_err(backend)?;
    label(
        area,
        &format!("{:.0} % bootstrap interval", 100.0 * level),
        (lx + 278, ly),
        13,
        INK,
    )?;
    style::text(
        area,
        KEY,
        (lx, ly + 18),
        12,
        INK,
        (HPos::Left, VPos::Center),
    )
}

/// The sensitivity chart as SVG text.
#[cfg(not(target_arch = "wasm32"))]
pub fn sensitivity_svg(data: &SensitivityChart, w: u32, h: u32) -> Result<String, ChartError> {
    style::svg_of(w, h, |a| draw_sensitivity(a, data))
}

#[cfg(all(test, not(target_arch = "wasm32")))]
pub(crate) mod tests {
    use super::*;

    pub(crate) fn bar(v: f64) -> IndexBar {
        IndexBar {
            value: v,
            low: v - 0.02,
            high: v + 0.03,
        }
    }

    #[test]
    fn short_names_follow_the_variables() {
        assert_eq!(short_name("stages[2].mass"), "m3");
        assert_eq!(short_name("stages[0].backlash"), "j1");
        assert_eq!(short_name("excitation.harmonics[1].amplitude"), "H2");
        assert_eq!(short_name("pair.mass"), "pair.mass");
    }

    #[test]
    fn svg_has_every_variable_both_indices_and_the_legend() {
        let data = SensitivityChart {
            variables: vec!["stages[0].mass".into(), "stages[0].backlash".into()],
            first_order: vec![bar(0.3), bar(-0.01)],
            total: vec![bar(0.5), bar(0.2)],
            level: None,
        };
        for (w, h) in [(240, 160), (320, 200), (330, 220), (360, 240), (480, 320)] {
            // issue 17: every chart draws from a phone's column up, its title never clipped
            let svg = sensitivity_svg(&data, w, h).unwrap_or_else(|e| panic!("{w} x {h}: {e}"));
            crate::chart::testing::check_titles_fit(&svg, w);
        }
        let svg = sensitivity_svg(&data, 700, 400).expect("draws");
        for text in [
            "m1",
            "j1",
            "first order S_i",
            "total ST_i",
            "95 % bootstrap interval",
            "Sobol index (share of Var Y_r)",
        ] {
            assert!(svg.contains(text), "missing {text:?}");
        }
        for colour in ["#1F77B4", "#E67814"] {
            assert!(svg.contains(colour), "missing colour {colour}");
        }
        let bad = SensitivityChart {
            total: vec![bar(0.5)],
            ..data.clone()
        };
        assert!(sensitivity_svg(&bad, 700, 400).is_err());
        assert!(matches!(
            sensitivity_svg(&data, 100, 100),
            Err(ChartError::Size { .. })
        ));
    }
}
