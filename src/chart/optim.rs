//! The optimisation charts (paper section 4.2, Fig. 17):
//!
//! - [`draw_convergence`]: best worst-case noise `Y_r` (dB) found so far against true
//!   evaluations, one colour per algorithm (DE, SA, GA, surrogate loop) with a legend, and the
//!   initial design's level as a dashed reference line;
//! - [`draw_kriging_fit`]: at each infill step of the surrogate loop, the Kriging prediction
//!   (±2σ) against the true `Y_r` (dB), with the line y = x and the leave-one-out RMSE;
//! - [`draw_design_totals`]: per working speed, the total level of the initial design beside the
//!   best design's (grouped bars, dB), the worst case of each marked;
//! - [`draw_statistics`] (Fig. 17 over seeds): per algorithm, the median best Y_r so far (dB)
//!   against true evaluations with its interquartile band (Q1 to Q3 over the seeds), one colour
//!   and one line style per algorithm, and the initial design's level dashed.
//!
//! Colours are the Okabe–Ito palette (distinguishable with the common colour-vision
//! deficiencies), and every algorithm also has its own line pattern, so the chart reads in grey.
//!
//! The data deserialise from what the JS API returns (`optimizeAlgorithm`'s runs, `initialDesign`),
//! so the page hands its results straight to the charts; extra fields are ignored.

use super::options::ChartOptions;
use super::style::{self, backend, label, Layout, Xy, INK};
use super::{ChartError, PlotFrame};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};
use serde::Deserialize;

/// One point of a convergence history as the chart needs it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ConvergencePoint {
    /// True evaluations so far.
    pub evaluations: f64,
    /// Best Y_r so far, dB (`null` / non-finite: nothing found yet; skipped).
    pub best_f: Option<f64>,
}

/// A convergence history (`{ points }`).
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
pub struct ConvergenceHistory {
    /// The points, in order.
    pub points: Vec<ConvergencePoint>,
}

/// One algorithm's run as the convergence chart needs it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ConvergenceRun {
    /// `de`, `sa`, `ga` or `sbo` (any other text is drawn under its own name).
    pub algorithm: String,
    /// Its status (`done`, `cancelled`, `failed`); a failed run has no history and its legend
    /// entry says "failed".
    #[serde(default)]
    pub status: Option<String>,
    /// Its history (none for a failed run).
    #[serde(default)]
    pub history: ConvergenceHistory,
}

/// The convergence chart's data.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ConvergenceData {
    /// The initial design's Y_r, dB (the reference line), if known.
    #[serde(default)]
    pub initial_db: Option<f64>,
    /// The runs, each drawn in its algorithm's colour.
    pub runs: Vec<ConvergenceRun>,
}

/// One infill step of the surrogate loop as the fit chart needs it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct FitStep {
    /// Predicted mean, dB.
    pub predicted: f64,
    /// Predicted standard deviation, dB.
    #[serde(default)]
    pub predicted_std: Option<f64>,
    /// True Y_r, dB.
    pub true_value: f64,
    /// Leave-one-out RMSE of the model that made the prediction, dB.
    #[serde(default)]
    pub loo_rmse: Option<f64>,
}

/// The Kriging fit chart's data: the surrogate run's `sbo_steps`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct KrigingFit {
    /// The infill steps, in order.
    pub steps: Vec<FitStep>,
}

/// The before/after chart's data: per-speed totals (dB) of two designs.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct DesignTotals {
    /// Totals of the initial design, per working speed, dB.
    pub initial: Vec<f64>,
    /// Totals of the best design, per working speed, dB.
    pub best: Vec<f64>,
    /// What the best design is (`best: DE`, ...), for the legend.
    #[serde(default)]
    pub label: Option<String>,
}

/// The colour (Okabe–Ito) and display name of an algorithm.
pub fn algorithm_style(algorithm: &str) -> (RGBColor, String) {
    match algorithm {
        "de" => (RGBColor(0, 114, 178), "DE".into()),
        "sa" => (RGBColor(230, 159, 0), "SA".into()),
        "ga" => (RGBColor(0, 158, 115), "GA".into()),
        "sbo" => (RGBColor(213, 94, 0), "Kriging loop".into()),
        other => (RGBColor(204, 121, 167), other.to_string()),
    }
}

/// An algorithm's line pattern as (dash, gap) in px (`None`: solid): DE solid, SA long dashes,
/// GA dots, the Kriging loop dash-gap 10-3.
pub fn algorithm_dash(algorithm: &str) -> Option<(u32, u32)> {
    match algorithm {
        "de" => None,
        "sa" => Some((10, 5)),
        "ga" => Some((2, 4)),
        "sbo" => Some((10, 3)),
        _ => Some((5, 5)),
    }
}

fn finite(v: f64, what: &str) -> Result<f64, ChartError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ChartError::Data(format!("{what} must be finite")))
    }
}

fn fmt(v: &f64) -> String {
    style::short(*v)
}

/// A formatter of dB ticks with enough decimals for the axis span (77.25, 77.30, … not 77.3 twice).
fn db_ticks(lo: f64, hi: f64) -> impl Fn(&f64) -> String {
    let span = (hi - lo).abs().max(1e-9);
    let decimals = (1.0 - span.log10().floor()).clamp(0.0, 4.0) as usize;
    move |v: &f64| format!("{v:.decimals$}")
}

/// Draws the convergence chart (Fig. 17): best Y_r (dB) against true evaluations.
///
/// Returns one [`PlotFrame`] (the plot, without the legend column), in pixels of `area`: `x` the
/// number of **true evaluations** (a count, from 0 to 1.02 × the largest `evaluations`, at least
/// 1.02), `y` the best worst-case level Y_r in **dB** (absolute, as `best_f`), the range of every
/// drawn value and `initial_db` widened by 8 % on each side.
pub fn draw_convergence<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &ConvergenceData,
) -> Result<Vec<PlotFrame>, ChartError> {
    draw_convergence_with(area, data, &ChartOptions::default())
}

/// [`draw_convergence`] with the chart options: `opts.range` zooms the first plot (display units of its
/// frame), `opts.caption` is written under the chart.
pub fn draw_convergence_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &ConvergenceData,
    opts: &ChartOptions,
) -> Result<Vec<PlotFrame>, ChartError> {
    let area = &super::options::prepare(area, opts)?;
    if data.runs.is_empty() {
        return Err(ChartError::Data("at least one run is needed".into()));
    }
    let series = convergence_series(data)?;
    if let Some(v) = data.initial_db {
        finite(v, "initial_db")?;
    }
    let x_max = series.iter().flatten().map(|p| p.0).fold(1.0, f64::max);
    let (y0, y1) = style::padded(
        series.iter().flatten().map(|p| p.1).chain(data.initial_db),
        0.08,
    );
    area.fill(&WHITE).map_err(backend)?;
    let (w, _) = area.dim_in_pixel();
    // The column as wide as its labels need (170 px at least), up to a third of the picture;
    // a strip under the plot where even that is too narrow.
    let (need, strip) = convergence_entries(data, &series);
    let legend_w = need.max(170).min(w / 3);
    let fits = need <= legend_w;
    let (plot, side, strip_area) = style::column_or_strip(area, legend_w, fits, &strip)?;
    let caption = "Convergence: best worst-case noise Y_r against true evaluations";
    let mut chart = Layout::analysis(17, 64).build_in(
        &plot,
        caption,
        0.0..x_max * 1.02,
        y0..y1,
        &opts.range,
    )?;
    let (x_desc, y_desc) = ("true evaluations of Y_r", "best Y_r (dB)");
    let frame = PlotFrame::of(area, &chart, x_desc, y_desc);
    style::axes(&mut chart, x_desc, y_desc)
        .x_labels(style::fit_ticks(10, frame.width, 64.0))
        .y_labels(style::fit_ticks(8, frame.height, 28.0))
        .x_label_formatter(&fmt)
        .y_label_formatter(&db_ticks(y0, y1))
        .draw()
        .map_err(backend)?;
    if let Some(v) = data.initial_db {
        chart
            .draw_series(DashedLineSeries::new(
                [(0.0, v), (x_max * 1.02, v)],
                6,
                4,
                REFERENCE.stroke_width(2),
            ))
            .map_err(backend)?;
    }
    draw_runs(&mut chart, data, &series)?;
    style::db_axis_cut(area, &frame)?;
    if let Some(side) = side {
        convergence_legend(&side, data, &series)?;
    }
    if let Some(l) = strip_area {
        style::draw_strip(&l, &strip)?;
    }
    Ok(vec![frame])
}

/// Grey of the reference lines (the initial design's level, y = x).
const REFERENCE: RGBColor = RGBColor(110, 110, 110);

/// Each run's drawable points `(evaluations, best Y_r in dB)`, those with nothing found yet
/// left out; an error names a non-finite evaluation count.
fn convergence_series(data: &ConvergenceData) -> Result<Vec<Vec<(f64, f64)>>, ChartError> {
    let mut series = Vec::new();
    for (r, run) in data.runs.iter().enumerate() {
        let mut pts = Vec::new();
        for (k, p) in run.history.points.iter().enumerate() {
            finite(
                p.evaluations,
                &format!("runs[{r}].history.points[{k}].evaluations"),
            )?;
            if let Some(f) = p.best_f.filter(|f| f.is_finite()) {
                pts.push((p.evaluations, f));
            }
        }
        series.push(pts);
    }
    Ok(series)
}

/// Draws each run's best-so-far staircase in its algorithm's colour, earlier runs wider, and a
/// dot at its last point.
fn draw_runs<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Xy>,
    data: &ConvergenceData,
    series: &[Vec<(f64, f64)>],
) -> Result<(), ChartError> {
    let n_runs = data.runs.len() as u32;
    for (k, (run, pts)) in data.runs.iter().zip(series).enumerate() {
        let (colour, _) = algorithm_style(&run.algorithm);
        // Earlier runs wider, so a later run on the same level leaves them visible at its edges.
        let width = 2 + 2 * (n_runs - 1 - k as u32).min(3);
        // A staircase: the best so far holds until the next improvement.
        let mut stairs = Vec::new();
        for (k, &(x, y)) in pts.iter().enumerate() {
            if k > 0 {
                stairs.push((x, pts[k - 1].1));
            }
            stairs.push((x, y));
        }
        chart
            .draw_series(LineSeries::new(stairs, colour.stroke_width(width)))
            .map_err(backend)?;
        if let Some(&last) = pts.last() {
            chart
                .draw_series([Circle::new(last, 5, colour.filled())])
                .map_err(backend)?;
        }
    }
    Ok(())
}

/// An algorithm's last best level, dB ("failed", or "–" before the first), for the legend.
fn last_level(run: &ConvergenceRun, pts: &[(f64, f64)]) -> String {
    match pts.last() {
        _ if run.status.as_deref() == Some("failed") => "failed".to_string(),
        Some(p) => format!("{:.2} dB", p.1),
        None => "–".to_string(),
    }
}

/// A legend strip's name of an algorithm: its legend name, the surrogate loop's shortened.
fn strip_name(name: &str) -> &str {
    name.strip_suffix(" loop").unwrap_or(name)
}

/// The width the convergence legend's column needs, px, and its entries for a strip under the
/// plot where the column cannot be that wide.
fn convergence_entries(
    data: &ConvergenceData,
    series: &[Vec<(f64, f64)>],
) -> (u32, Vec<style::Entry>) {
    let mut labels = Vec::new();
    let mut strip = Vec::new();
    for (run, pts) in data.runs.iter().zip(series) {
        let (colour, name) = algorithm_style(&run.algorithm);
        let last = last_level(run, pts);
        labels.push(format!("{name}: {last}"));
        strip.push(style::Entry {
            swatch: style::Swatch::Square(colour),
            label: format!("{}: {last}", strip_name(&name)),
        });
    }
    if let Some(v) = data.initial_db {
        labels.push(format!("initial: {v:.2} dB"));
        strip.push(style::Entry {
            swatch: style::Swatch::Line(REFERENCE, true),
            label: format!("initial: {v:.2} dB"),
        });
    }
    let need = style::column_need(labels.iter().map(String::as_str), 13, 36.0);
    (need, strip)
}

/// The legend column `side`: each algorithm with its last best level, and the initial design's.
fn convergence_legend<DB: DrawingBackend>(
    side: &DrawingArea<DB, Shift>,
    data: &ConvergenceData,
    series: &[Vec<(f64, f64)>],
) -> Result<(), ChartError> {
    let mut y = 60;
    label(side, "Algorithms", (6, y), 14, INK)?;
    y += 22;
    for (run, pts) in data.runs.iter().zip(series) {
        let (colour, name) = algorithm_style(&run.algorithm);
        style::filled_box(side, (6, y - 2), (30, y + 3), colour)?;
        let last = last_level(run, pts);
        label(side, &format!("{name}: {last}"), (36, y), 13, INK)?;
        y += 20;
    }
    if let Some(v) = data.initial_db {
        y += 6;
        side.draw(&PathElement::new(
            vec![(6, y), (30, y)],
            REFERENCE.stroke_width(2),
        ))
        .map_err(backend)?;
        label(side, &format!("initial: {v:.2} dB"), (36, y), 13, INK)?;
    }
    Ok(())
}

/// Draws the Kriging fit chart: predicted against true Y_r (dB) at each infill step.
///
/// Returns one [`PlotFrame`], in pixels of `area`: `x` the true Y_r in **dB** (`true_value`),
/// `y` the Kriging prediction in **dB** (`predicted`), both absolute and over the same range (the
/// true values and the predictions ± 2σ, widened by 8 % on each side), so y = x is the diagonal.
pub fn draw_kriging_fit<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &KrigingFit,
) -> Result<Vec<PlotFrame>, ChartError> {
    draw_kriging_fit_with(area, data, &ChartOptions::default())
}

/// [`draw_kriging_fit`] with the chart options: `opts.range` zooms the first plot (display units of its
/// frame), `opts.caption` is written under the chart.
pub fn draw_kriging_fit_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &KrigingFit,
    opts: &ChartOptions,
) -> Result<Vec<PlotFrame>, ChartError> {
    let area = &super::options::prepare(area, opts)?;
    if data.steps.is_empty() {
        return Err(ChartError::Data(
            "at least one infill step is needed".into(),
        ));
    }
    for (k, s) in data.steps.iter().enumerate() {
        finite(s.predicted, &format!("steps[{k}].predicted"))?;
        finite(s.true_value, &format!("steps[{k}].true_value"))?;
    }
    let (lo, hi) = style::padded(
        data.steps.iter().flat_map(|s| {
            [
                s.true_value,
                s.predicted - 2.0 * sigma(s),
                s.predicted + 2.0 * sigma(s),
            ]
        }),
        0.08,
    );
    area.fill(&WHITE).map_err(backend)?;
    let caption = "Kriging fit: predicted against true Y_r at each infill step";
    let mut chart =
        Layout::analysis(17, 64).build_in(area, caption, lo..hi, lo..hi, &opts.range)?;
    let (x_desc, y_desc) = ("true Y_r (dB)", "Kriging prediction (dB)");
    let frame = PlotFrame::of(area, &chart, x_desc, y_desc);
    style::axes(&mut chart, x_desc, y_desc)
        .x_labels(style::fit_ticks(8, frame.width, 64.0))
        .y_labels(style::fit_ticks(8, frame.height, 28.0))
        .x_label_formatter(&db_ticks(lo, hi))
        .y_label_formatter(&db_ticks(lo, hi))
        .draw()
        .map_err(backend)?;
    chart
        .draw_series(DashedLineSeries::new(
            [(lo, lo), (hi, hi)],
            6,
            4,
            REFERENCE.stroke_width(2),
        ))
        .map_err(backend)?;
    draw_fit_steps(&mut chart, data)?;
    let (lx, ly) = style::pixel(area, &chart, (lo, hi));
    let room = frame.left + frame.width - f64::from(lx + 10) - 4.0;
    fit_notes(area, (lx + 10, ly + 12), room, data)?;
    Ok(vec![frame])
}

/// The prediction's standard deviation of a step, dB (0 when unknown).
fn sigma(s: &FitStep) -> f64 {
    s.predicted_std.filter(|v| v.is_finite()).unwrap_or(0.0)
}

/// Draws each step as a dot at (truth, prediction) with its ±2σ bar, coloured dark (first) to
/// yellow (last).
fn draw_fit_steps<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Xy>,
    data: &KrigingFit,
) -> Result<(), ChartError> {
    let n = data.steps.len();
    for (k, s) in data.steps.iter().enumerate() {
        let colour = style::sequential(if n > 1 {
            k as f64 / (n - 1) as f64 * 0.85
        } else {
            0.0
        });
        let e = 2.0 * sigma(s);
        if e > 0.0 {
            chart
                .draw_series([PathElement::new(
                    vec![
                        (s.true_value, s.predicted - e),
                        (s.true_value, s.predicted + e),
                    ],
                    colour.mix(0.6).stroke_width(1),
                )])
                .map_err(backend)?;
        }
        chart
            .draw_series([Circle::new((s.true_value, s.predicted), 5, colour.filled())])
            .map_err(backend)?;
    }
    Ok(())
}

/// The fit chart's notes from `(lx, ly)` (pixels of `area`), 16 px a line, each wrapped at
/// spaces into lines of at most `room` px (12 px text): what the marks mean, the RMS error of
/// the predictions and the last leave-one-out RMSE.
fn fit_notes<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (lx, ly): (i32, i32),
    room: f64,
    data: &KrigingFit,
) -> Result<(), ChartError> {
    let n = data.steps.len();
    let rmse = data
        .steps
        .iter()
        .rev()
        .find_map(|s| s.loo_rmse.filter(|v| v.is_finite()));
    let err = (data
        .steps
        .iter()
        .map(|s| (s.predicted - s.true_value).powi(2))
        .sum::<f64>()
        / n as f64)
        .sqrt();
    let notes = [
        "dashed: y = x; bars: ±2σ of the prediction".to_string(),
        "colour: step (dark first, yellow last)".to_string(),
        format!(
            "{n} steps; RMS(prediction − truth) {err:.3} dB{}",
            rmse.map_or(String::new(), |r| format!("; last LOO RMSE {r:.3} dB"))
        ),
    ];
    let per_line = (room / (0.6 * 12.0)).floor().max(1.0) as usize;
    let lines = notes.iter().flat_map(|n| super::options::wrap(n, per_line));
    for (k, line) in lines.enumerate() {
        label(area, &line, (lx, ly + 16 * k as i32), 12, INK)?;
    }
    Ok(())
}

/// Draws the before/after chart: per-speed totals of the initial and the best design (dB).
///
/// Returns one [`PlotFrame`], in pixels of `area`. Its `x` is categorical: working speed k + 1
/// (`initial[k]`, `best[k]`, k 0-based) occupies x from k to k + 1 and is centred at x = k + 0.5
/// (the initial design's bar from k + 0.14 to k + 0.48, the best design's from k + 0.51 to
/// k + 0.85); the axis runs from 0 to n and `x_categories[k]` is `speed k+1` as written under
/// it. Its `y` is the total level l_psum in **dB** (absolute), from a floor a little under the
/// quietest total to room for the legend over the loudest.
pub fn draw_design_totals<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &DesignTotals,
) -> Result<Vec<PlotFrame>, ChartError> {
    draw_design_totals_with(area, data, &ChartOptions::default())
}

/// [`draw_design_totals`] with the chart options: `opts.range` zooms the first plot (display units of its
/// frame), `opts.caption` is written under the chart.
pub fn draw_design_totals_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &DesignTotals,
    opts: &ChartOptions,
) -> Result<Vec<PlotFrame>, ChartError> {
    let area = &super::options::prepare(area, opts)?;
    let n = data.initial.len();
    if n == 0 || data.best.len() != n {
        return Err(ChartError::Data(
            "initial and best must give the same number (at least 1) of speeds".into(),
        ));
    }
    for (k, (a, b)) in data.initial.iter().zip(&data.best).enumerate() {
        finite(*a, &format!("initial[{k}]"))?;
        finite(*b, &format!("best[{k}]"))?;
    }
    let all = data.initial.iter().chain(&data.best).copied();
    let lo = all.clone().fold(f64::INFINITY, f64::min);
    let hi = all.fold(f64::NEG_INFINITY, f64::max);
    // A floor a little under the quietest total, so dB differences stay visible; room on top for
    // the legend.
    let floor = (lo - 1.0 - 0.5 * (hi - lo)).floor();
    let top = hi + 0.45 * (hi - floor).max(1.0);
    area.fill(&WHITE).map_err(backend)?;
    let worst = (loudest(&data.initial), loudest(&data.best));
    let (w, _) = area.dim_in_pixel();
    let change = worst_change(data, worst);
    // The legend in the plot's top where its lines fit (from about 78 px in, to the margin),
    // else in a strip under the plot.
    let in_plot =
        78.0 + style::text_width(&format!("red outline: {change}"), 12) <= f64::from(w) - 12.0;
    let entries = design_entries(data, &short_change(data, worst));
    let (plot, strip) = super::phase::legend_strip(area, &entries, !in_plot)?;
    let caption = "Total level per working speed: initial against best design";
    let mut chart = Layout::analysis(17, 64).build_in(
        &plot,
        caption,
        0.0..n as f64,
        floor..top,
        &opts.range,
    )?;
    // "speed k" under each pair of bars where it fits, else only k (the axis says "working speed").
    let (px, _) = chart.plotting_area().get_pixel_range();
    let per_speed = f64::from(px.end - px.start) / n as f64;
    let long = style::text_width(&format!("speed {n}"), 13) + 6.0 <= per_speed;
    let speed_label = |v: &f64| {
        let k = v - 0.5;
        if (k - k.round()).abs() < 1e-6 && k >= 0.0 {
            let k = k.round() as usize + 1;
            if long {
                format!("speed {k}")
            } else {
                k.to_string()
            }
        } else {
            String::new()
        }
    };
    let (x_desc, y_desc) = ("working speed", "total l_psum (dB)");
    let frame = PlotFrame::of(area, &chart, x_desc, y_desc)
        .with_categories((0..n).map(|k| format!("speed {}", k + 1)).collect());
    style::axes(&mut chart, x_desc, y_desc)
        .disable_x_mesh()
        .x_labels(2 * n + 1)
        .x_label_formatter(&speed_label)
        .y_labels(8)
        .y_label_formatter(&db_ticks(floor, top))
        .draw()
        .map_err(backend)?;
    draw_design_bars(area, &mut chart, data, floor, worst)?;
    style::db_axis_cut(area, &frame)?;
    match strip {
        None => {
            let (lx, ly) = style::pixel(area, &chart, (0.0, top));
            design_legend(area, (lx + 10, ly + 12), data, &change)?;
        }
        Some(l) => {
            style::draw_strip(&l, &entries)?;
        }
    }
    Ok(vec![frame])
}

/// The change of the worst case (`worst`: the initial and the best design's worst speed), for
/// the legend.
fn worst_change(data: &DesignTotals, (wi, wb): (usize, usize)) -> String {
    format!(
        "worst speed (Y_r {:.2} → {:.2} dB, {:+.2} dB)",
        data.initial[wi],
        data.best[wb],
        data.best[wb] - data.initial[wi]
    )
}

/// The before/after legend's entries for a strip under the plot.
fn design_entries(data: &DesignTotals, change: &str) -> Vec<style::Entry> {
    let best = data.label.as_deref().unwrap_or("best design");
    vec![
        style::Entry {
            swatch: style::Swatch::Square(BEFORE),
            label: "initial design".into(),
        },
        style::Entry {
            swatch: style::Swatch::Square(AFTER),
            label: best.into(),
        },
        style::Entry {
            swatch: style::Swatch::Line(WORST_OUTLINE, false),
            label: change.into(),
        },
    ]
}

/// The strip's shorter words for the worst case's change.
fn short_change(data: &DesignTotals, (wi, wb): (usize, usize)) -> String {
    format!("worst {:.2} → {:.2} dB", data.initial[wi], data.best[wb])
}

/// Outline of each design's worst speed.
const WORST_OUTLINE: RGBColor = RGBColor(200, 30, 30);

/// Bar colour of the initial design.
const BEFORE: RGBColor = RGBColor(140, 150, 165);
/// Bar colour of the best design.
const AFTER: RGBColor = RGBColor(30, 140, 90);

/// The index of the largest value (the first of equals).
fn loudest(v: &[f64]) -> usize {
    v.iter()
        .enumerate()
        .fold(
            (0, f64::NEG_INFINITY),
            |a, (i, &x)| if x > a.1 { (i, x) } else { a },
        )
        .0
}

/// Draws both designs' bars per speed from `floor` (dB), each labelled with its level, the
/// worst speed of each design (`worst`: initial, best) outlined in red.
fn draw_design_bars<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &mut ChartContext<'_, DB, Xy>,
    data: &DesignTotals,
    floor: f64,
    (wi, wb): (usize, usize),
) -> Result<(), ChartError> {
    // Levels to 0.1 dB where such a label fits the 0.37 of a speed between two bars' centres,
    // else whole dB (every label with the same decimals).
    let (px, _) = chart.plotting_area().get_pixel_range();
    let pitch = 0.37 * f64::from(px.end - px.start) / data.initial.len() as f64;
    let widest = data
        .initial
        .iter()
        .chain(&data.best)
        .fold(0.0, |a: f64, v| {
            a.max(style::text_width(&format!("{v:.1}"), 10))
        });
    let decimals = usize::from(widest + 2.0 <= pitch);
    for k in 0..data.initial.len() {
        let x = k as f64;
        for (j, (v, colour, is_worst)) in [
            (data.initial[k], BEFORE, k == wi),
            (data.best[k], AFTER, k == wb),
        ]
        .into_iter()
        .enumerate()
        {
            let x0 = x + 0.14 + 0.37 * j as f64;
            let x1 = x0 + 0.34;
            chart
                .draw_series([Rectangle::new([(x0, floor), (x1, v)], colour.filled())])
                .map_err(backend)?;
            if is_worst {
                chart
                    .draw_series([Rectangle::new(
                        [(x0, floor), (x1, v)],
                        WORST_OUTLINE.stroke_width(3),
                    )])
                    .map_err(backend)?;
            }
            let (px, py) = style::pixel(area, chart, ((x0 + x1) / 2.0, v));
            let level = format!("{v:.decimals$}");
            style::text(
                area,
                &level,
                (px, py - 3),
                10,
                INK,
                (HPos::Center, VPos::Bottom),
            )?;
        }
    }
    Ok(())
}

/// The before/after legend from `(lx, ly)` (pixels of `area`): both designs' swatches and the
/// `change` of the worst case ([`worst_change`]).
fn design_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (lx, ly): (i32, i32),
    data: &DesignTotals,
    change: &str,
) -> Result<(), ChartError> {
    style::filled_box(area, (lx, ly - 5), (lx + 14, ly + 5), BEFORE)?;
    label(area, "initial design", (lx + 20, ly), 13, INK)?;
    style::filled_box(area, (lx + 140, ly - 5), (lx + 154, ly + 5), AFTER)?;
    let best = data.label.as_deref().unwrap_or("best design");
    label(area, best, (lx + 160, ly), 13, INK)?;
    label(
        area,
        &format!("red outline: {change}"),
        (lx, ly + 18),
        12,
        INK,
    )
}

/// Median and quartiles as the statistics chart reads them (`null`: undefined).
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize)]
pub struct BandQuartiles {
    /// First quartile, dB.
    #[serde(default)]
    pub q1: Option<f64>,
    /// Median, dB.
    #[serde(default)]
    pub median: Option<f64>,
    /// Third quartile, dB.
    #[serde(default)]
    pub q3: Option<f64>,
}

/// One algorithm's band: its median and quartiles at each evaluation count.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct AlgorithmBand {
    /// `de`, `sa`, `ga` or `sbo`.
    pub algorithm: String,
    /// Seeds that finished (the sample size).
    pub runs: usize,
    /// Quartiles of the final best, dB.
    #[serde(rename = "final", default)]
    pub final_best: BandQuartiles,
    /// Median best so far per evaluation count, dB.
    pub median: Vec<Option<f64>>,
    /// First quartile per evaluation count, dB.
    pub q1: Vec<Option<f64>>,
    /// Third quartile per evaluation count, dB.
    pub q3: Vec<Option<f64>>,
}

/// The statistics chart's data: the `statistics` of `rattlelab optimize` or of the JS API's
/// `optimizationStatistics`, plus the initial design's level.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct StatisticsData {
    /// The initial design's Y_r, dB (the reference line), if known.
    #[serde(default)]
    pub initial_db: Option<f64>,
    /// The common grid of evaluation counts.
    pub evaluations: Vec<f64>,
    /// One band per algorithm.
    pub algorithms: Vec<AlgorithmBand>,
}

/// A band's drawable parts: the median points and the (x, q1, q3) points, both without nulls.
type BandPoints = (Vec<(f64, f64)>, Vec<(f64, f64, f64)>);

/// Each algorithm's drawable points; an error names a list of the wrong length.
fn band_points(data: &StatisticsData) -> Result<Vec<BandPoints>, ChartError> {
    let n = data.evaluations.len();
    for (k, x) in data.evaluations.iter().enumerate() {
        finite(*x, &format!("evaluations[{k}]"))?;
    }
    data.algorithms
        .iter()
        .enumerate()
        .map(|(a, b)| {
            if b.median.len() != n || b.q1.len() != n || b.q3.len() != n {
                return Err(ChartError::Data(format!(
                    "algorithms[{a}].median, q1 and q3 must have one value per evaluation count \
                     ({n})"
                )));
            }
            let ok = |v: Option<f64>| v.filter(|v| v.is_finite());
            let x = &data.evaluations;
            let med = (0..n)
                .filter_map(|k| ok(b.median[k]).map(|m| (x[k], m)))
                .collect();
            let band = (0..n)
                .filter_map(|k| Some((x[k], ok(b.q1[k])?, ok(b.q3[k])?)))
                .collect();
            Ok((med, band))
        })
        .collect()
}

/// Draws the statistics chart (Fig. 17 over seeds): per algorithm the median best Y_r so far
/// against true evaluations as a staircase (held between grid counts), its interquartile band
/// shaded, each algorithm in its colour and
/// line pattern ([`algorithm_style`], [`algorithm_dash`]), and the legend with each final
/// median [Q1, Q3] and the number of seeds.
///
/// Returns one [`PlotFrame`] (the plot, without the legend column), in pixels of `area`: `x` the
/// number of **true evaluations** (a count, from 0 to 1.02 × the last count), `y` the best
/// worst-case level Y_r in **dB** over every drawn median, quartile and `initial_db`, widened by
/// 8 % on each side.
pub fn draw_statistics<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &StatisticsData,
) -> Result<Vec<PlotFrame>, ChartError> {
    draw_statistics_with(area, data, &ChartOptions::default())
}

/// [`draw_statistics`] with the chart options: `opts.range` zooms the first plot (display units of its
/// frame), `opts.caption` is written under the chart.
pub fn draw_statistics_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &StatisticsData,
    opts: &ChartOptions,
) -> Result<Vec<PlotFrame>, ChartError> {
    let area = &super::options::prepare(area, opts)?;
    if data.algorithms.is_empty() || data.evaluations.is_empty() {
        return Err(ChartError::Data(
            "at least one algorithm and one evaluation count are needed".into(),
        ));
    }
    let parts = band_points(data)?;
    if let Some(v) = data.initial_db {
        finite(v, "initial_db")?;
    }
    let x_max = data.evaluations.iter().copied().fold(1.0, f64::max) * 1.02;
    let values = parts.iter().flat_map(|(m, b)| {
        m.iter()
            .map(|p| p.1)
            .chain(b.iter().flat_map(|p| [p.1, p.2]))
    });
    let (y0, y1) = style::padded(values.chain(data.initial_db), 0.08);
    area.fill(&WHITE).map_err(backend)?;
    let (w, _) = area.dim_in_pixel();
    // The column as wide as its labels need (230 px at least), up to 2/5 of the picture; a
    // strip under the plot where even that is too narrow.
    let (need, strip) = statistics_entries(data);
    let legend_w = need.max(230).min(w * 2 / 5);
    let fits = need <= legend_w;
    let (plot, side, strip_area) = style::column_or_strip(area, legend_w, fits, &strip)?;
    let caption = "Median best Y_r over seeds, interquartile band shaded";
    let mut chart =
        Layout::analysis(17, 64).build_in(&plot, caption, 0.0..x_max, y0..y1, &opts.range)?;
    let (x_desc, y_desc) = ("true evaluations of Y_r", "best Y_r so far (dB)");
    let frame = PlotFrame::of(area, &chart, x_desc, y_desc);
    style::axes(&mut chart, x_desc, y_desc)
        .x_labels(style::fit_ticks(10, frame.width, 64.0))
        .y_labels(style::fit_ticks(8, frame.height, 28.0))
        .x_label_formatter(&|v: &f64| format!("{v:.0}"))
        .y_label_formatter(&db_ticks(y0, y1))
        .draw()
        .map_err(backend)?;
    if let Some(v) = data.initial_db {
        chart
            .draw_series(DashedLineSeries::new(
                [(0.0, v), (x_max, v)],
                6,
                4,
                REFERENCE.stroke_width(2),
            ))
            .map_err(backend)?;
    }
    for (b, (_, band)) in data.algorithms.iter().zip(&parts) {
        let (colour, _) = algorithm_style(&b.algorithm);
        let lower = stairs(band.iter().map(|p| (p.0, p.1)));
        let upper = stairs(band.iter().map(|p| (p.0, p.2)));
        let mut poly = lower;
        poly.extend(upper.into_iter().rev());
        if poly.len() >= 3 {
            chart
                .draw_series([Polygon::new(poly, colour.mix(0.18).filled())])
                .map_err(backend)?;
        }
    }
    for (b, (med, _)) in data.algorithms.iter().zip(&parts) {
        let (colour, _) = algorithm_style(&b.algorithm);
        let stroke = colour.stroke_width(3);
        let pts = stairs(med.iter().copied());
        match algorithm_dash(&b.algorithm) {
            None => chart.draw_series(LineSeries::new(pts, stroke)).map(|_| ()),
            Some((d, g)) => chart
                .draw_series(DashedLineSeries::new(pts, d, g, stroke))
                .map(|_| ()),
        }
        .map_err(backend)?;
    }
    style::db_axis_cut(area, &frame)?;
    if let Some(side) = side {
        statistics_legend(&side, data)?;
    }
    if let Some(l) = strip_area {
        style::draw_strip(&l, &strip)?;
    }
    Ok(vec![frame])
}

/// A staircase through `pts`: each value holds until the next count (the best so far is held
/// between iterations).
fn stairs(pts: impl Iterator<Item = (f64, f64)>) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    for (x, y) in pts {
        if let Some(&(_, prev)) = out.last() {
            out.push((x, prev));
        }
        out.push((x, y));
    }
    out
}

/// A band's final quartile, 2 decimals, or "–".
fn quartile(v: Option<f64>) -> String {
    v.map_or_else(|| "–".to_string(), |v| format!("{v:.2}"))
}

/// The width the statistics legend's column needs, px, and its entries for a strip under the
/// plot where the column cannot be that wide: each algorithm's final median only.
fn statistics_entries(data: &StatisticsData) -> (u32, Vec<style::Entry>) {
    let mut labels = Vec::new();
    let mut strip = Vec::new();
    for b in &data.algorithms {
        let (colour, name) = algorithm_style(&b.algorithm);
        let f = b.final_best;
        let (m, q1, q3) = (quartile(f.median), quartile(f.q1), quartile(f.q3));
        labels.push(format!("{name}: {m} [{q1}, {q3}] dB"));
        strip.push(style::Entry {
            swatch: style::Swatch::Line(colour, algorithm_dash(&b.algorithm).is_some()),
            label: format!("{}: {m} dB", strip_name(&name)),
        });
    }
    if let Some(v) = data.initial_db {
        labels.push(format!("initial: {v:.2} dB"));
        strip.push(style::Entry {
            swatch: style::Swatch::Line(REFERENCE, true),
            label: format!("initial: {v:.2} dB"),
        });
    }
    let heading = style::column_need(["Final best, median [Q1, Q3]"], 13, 6.0);
    let need = style::column_need(labels.iter().map(String::as_str), 12, 36.0);
    (need.max(heading), strip)
}

/// The legend column of the statistics chart.
fn statistics_legend<DB: DrawingBackend>(
    side: &DrawingArea<DB, Shift>,
    data: &StatisticsData,
) -> Result<(), ChartError> {
    let mut y = 60;
    label(side, "Final best, median [Q1, Q3]", (6, y), 13, INK)?;
    y += 22;
    let q = quartile;
    for b in &data.algorithms {
        let (colour, name) = algorithm_style(&b.algorithm);
        let line = [(6, y), (30, y)];
        let stroke = colour.stroke_width(3);
        match algorithm_dash(&b.algorithm) {
            None => side.draw(&PathElement::new(line.to_vec(), stroke)),
            Some((d, g)) => side.draw(&plotters::element::DashedPathElement::new(
                line, d, g, stroke,
            )),
        }
        .map_err(backend)?;
        let f = b.final_best;
        let text = format!("{name}: {} [{}, {}] dB", q(f.median), q(f.q1), q(f.q3));
        label(side, &text, (36, y), 12, INK)?;
        label(
            side,
            &format!("n = {} seeds", b.runs),
            (36, y + 15),
            11,
            INK,
        )?;
        y += 36;
    }
    if let Some(v) = data.initial_db {
        side.draw(&PathElement::new(
            vec![(6, y), (30, y)],
            REFERENCE.stroke_width(2),
        ))
        .map_err(backend)?;
        label(side, &format!("initial: {v:.2} dB"), (36, y), 12, INK)?;
    }
    Ok(())
}

/// The statistics chart as SVG text.
#[cfg(not(target_arch = "wasm32"))]
pub fn statistics_svg(data: &StatisticsData, w: u32, h: u32) -> Result<String, ChartError> {
    style::svg_of(w, h, |a| draw_statistics(a, data))
}

/// The convergence chart as SVG text.
#[cfg(not(target_arch = "wasm32"))]
pub fn convergence_svg(data: &ConvergenceData, w: u32, h: u32) -> Result<String, ChartError> {
    style::svg_of(w, h, |a| draw_convergence(a, data))
}

/// The Kriging fit chart as SVG text.
#[cfg(not(target_arch = "wasm32"))]
pub fn kriging_fit_svg(data: &KrigingFit, w: u32, h: u32) -> Result<String, ChartError> {
    style::svg_of(w, h, |a| draw_kriging_fit(a, data))
}

/// The before/after totals chart as SVG text.
#[cfg(not(target_arch = "wasm32"))]
pub fn design_totals_svg(data: &DesignTotals, w: u32, h: u32) -> Result<String, ChartError> {
    style::svg_of(w, h, |a| draw_design_totals(a, data))
}

#[cfg(all(test, not(target_arch = "wasm32")))]
pub(crate) mod tests {
    use super::*;

    pub(crate) fn run(alg: &str, values: &[(f64, f64)]) -> ConvergenceRun {
        ConvergenceRun {
            algorithm: alg.into(),
            status: None,
            history: ConvergenceHistory {
                points: values
                    .iter()
                    .map(|&(e, f)| ConvergencePoint {
                        evaluations: e,
                        best_f: Some(f),
                    })
                    .collect(),
            },
        }
    }

    #[test]
    fn convergence_svg_has_every_algorithm_axes_and_the_reference() {
        let data = ConvergenceData {
            initial_db: Some(80.0),
            runs: vec![
                run("de", &[(8.0, 79.0), (16.0, 78.0), (24.0, 77.5)]),
                run("sa", &[(1.0, 80.0), (10.0, 78.5), (24.0, 78.0)]),
                run("ga", &[(8.0, 79.5), (24.0, 77.9)]),
                run("sbo", &[(10.0, 78.2), (11.0, 77.0), (12.0, 76.8)]),
            ],
        };
        for (w, h) in [(240, 160), (320, 200), (330, 220), (360, 240), (480, 320)] {
            // issue 17: every chart draws from a phone's column up, its title never clipped
            let svg = convergence_svg(&data, w, h).unwrap_or_else(|e| panic!("{w} x {h}: {e}"));
            crate::chart::testing::check_titles_fit(&svg, w);
        }
        let svg = convergence_svg(&data, 900, 420).expect("draws");
        for text in [
            "true evaluations of Y_r",
            "best Y_r (dB)",
            "DE: 77.50 dB",
            "SA: 78.00 dB",
            "GA: 77.90 dB",
            "Kriging loop: 76.80 dB",
            "initial: 80.00 dB",
        ] {
            assert!(svg.contains(text), "missing {text:?}");
        }
        for colour in ["#0072B2", "#E69F00", "#009E73", "#D55E00"] {
            assert!(svg.contains(colour), "missing colour {colour}");
        }
        assert!(convergence_svg(
            &ConvergenceData {
                initial_db: None,
                runs: vec![]
            },
            900,
            420
        )
        .is_err());
        assert!(matches!(
            convergence_svg(&data, 100, 100),
            Err(ChartError::Size { .. })
        ));
    }

    #[test]
    fn kriging_fit_svg_has_axes_the_diagonal_and_rmse() {
        let data = KrigingFit {
            steps: (0..6)
                .map(|k| FitStep {
                    predicted: 78.0 - k as f64 * 0.3,
                    predicted_std: Some(0.2),
                    true_value: 78.1 - k as f64 * 0.28,
                    loo_rmse: Some(0.5),
                })
                .collect(),
        };
        let svg = kriging_fit_svg(&data, 600, 420).expect("draws");
        for text in [
            "true Y_r (dB)",
            "Kriging prediction (dB)",
            "y = x",
            "LOO RMSE 0.500 dB",
        ] {
            assert!(svg.contains(text), "missing {text:?}");
        }
        assert!(kriging_fit_svg(&KrigingFit { steps: vec![] }, 600, 420).is_err());
    }

    #[test]
    fn design_totals_svg_has_both_designs_and_the_reduction() {
        let data = DesignTotals {
            initial: vec![78.0, 80.0, 79.0, 77.0, 76.0],
            best: vec![76.0, 77.5, 77.0, 76.0, 75.0],
            label: Some("best: DE".into()),
        };
        let svg = design_totals_svg(&data, 700, 400).expect("draws");
        for text in [
            "initial design",
            "best: DE",
            "speed 1",
            "speed 5",
            "80.0",
            "-2.50 dB",
        ] {
            assert!(svg.contains(text), "missing {text:?}");
        }
        let bad = DesignTotals {
            initial: vec![1.0],
            best: vec![],
            label: None,
        };
        assert!(design_totals_svg(&bad, 700, 400).is_err());
    }

    /// Statistics over 10 seeds of four algorithms on a grid of 5 evaluation counts (30 … 150),
    /// their medians falling 0.25 dB a step: the statistics chart's test data.
    pub(crate) fn statistics_data() -> StatisticsData {
        let n = 5;
        let band = |alg: &str, base: f64| AlgorithmBand {
            algorithm: alg.into(),
            runs: 10,
            final_best: BandQuartiles {
                q1: Some(base - 0.2),
                median: Some(base),
                q3: Some(base + 0.3),
            },
            median: (0..n).map(|k| Some(base + 1.0 - 0.25 * k as f64)).collect(),
            q1: (0..n).map(|k| Some(base + 0.8 - 0.25 * k as f64)).collect(),
            q3: (0..n).map(|k| Some(base + 1.3 - 0.25 * k as f64)).collect(),
        };
        StatisticsData {
            initial_db: Some(80.0),
            evaluations: (1..=n).map(|k| 30.0 * k as f64).collect(),
            algorithms: vec![
                band("de", 76.5),
                band("sa", 76.9),
                band("ga", 76.6),
                band("sbo", 76.3),
            ],
        }
    }

    #[test]
    fn statistics_svg_has_axes_units_each_band_and_the_final_quartiles() {
        let mut data = statistics_data();
        // One value undefined: the band has a gap, not an error.
        data.algorithms[1].q3[0] = None;
        let svg = statistics_svg(&data, 900, 420).expect("draws");
        for text in [
            "true evaluations of Y_r",
            "best Y_r so far (dB)",
            "DE: 76.50 [76.30, 76.80] dB",
            "Kriging loop: 76.30 [76.10, 76.60] dB",
            "n = 10 seeds",
            "initial: 80.00 dB",
        ] {
            assert!(svg.contains(text), "missing {text:?}");
        }
        for colour in ["#0072B2", "#E69F00", "#009E73", "#D55E00"] {
            assert!(svg.contains(colour), "missing colour {colour}");
        }
        // Four shaded bands (polygons) under the four medians.
        assert_eq!(svg.matches("<polygon").count(), 4, "{svg}");
        data.algorithms[0].q1.pop();
        assert!(matches!(
            statistics_svg(&data, 900, 420),
            Err(ChartError::Data(_))
        ));
    }

    #[test]
    fn db_axes_not_starting_at_0_db_are_marked_cut() {
        use crate::chart::options::Window;
        use crate::chart::testing::{marked_cut, svg_frames};
        let conv = ConvergenceData {
            initial_db: Some(80.0),
            runs: vec![run("de", &[(8.0, 79.0), (16.0, 78.0), (24.0, 77.5)])],
        };
        let totals = DesignTotals {
            initial: vec![78.0, 80.0, 79.0],
            best: vec![76.0, 77.5, 77.0],
            label: None,
        };
        let band = AlgorithmBand {
            algorithm: "de".into(),
            runs: 10,
            final_best: BandQuartiles {
                q1: Some(76.0),
                median: Some(76.5),
                q3: Some(77.0),
            },
            median: vec![Some(78.0), Some(76.5)],
            q1: vec![Some(77.5), Some(76.0)],
            q3: vec![Some(78.5), Some(77.0)],
        };
        let stats = StatisticsData {
            initial_db: Some(80.0),
            evaluations: vec![30.0, 60.0],
            algorithms: vec![band],
        };
        // The levels lie between 76 and 80 dB: every axis starts far above 0 dB. A zoom window
        // from 0 dB up shows the axis uncut.
        let from_zero = ChartOptions {
            range: Window {
                x: None,
                y: Some((0.0, 90.0)),
            },
            ..ChartOptions::default()
        };
        for size in [(330, 220), (480, 320), (900, 420)] {
            for (opts, cut) in [(&ChartOptions::default(), true), (&from_zero, false)] {
                let drawn = [
                    svg_frames(size, |a| draw_convergence_with(a, &conv, opts)),
                    svg_frames(size, |a| draw_design_totals_with(a, &totals, opts)),
                    svg_frames(size, |a| draw_statistics_with(a, &stats, opts)),
                ];
                for (k, (svg, frames)) in drawn.iter().enumerate() {
                    assert_eq!(frames[0].y.0 != 0.0, cut);
                    assert_eq!(marked_cut(svg, &frames[0]), cut, "chart {k} at {size:?}");
                }
            }
        }
    }
}
