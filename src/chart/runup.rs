//! The run-up chart: one rattle metric against engine speed (rpm), from a run-up result
//! (docs/formats.md, "Run-up document"): one line per idler (working speed, stage), the
//! per-speed totals and the worst case over every idler, with a legend.
//!
//! Metrics: dissipated impact power (mW), impact rate (1/s), RMS impact intensity (N·s), or the
//! sound pressure level (dB: the idler's level, the speed's total). A speed's total is the sum of
//! its idlers' power or impact rate, the RMS intensity over all its idlers' impacts
//! (√(Σ rateᵢ·rmsᵢ² / Σ rateᵢ)), or its total level; the worst case at an rpm is the largest
//! value of any line there. Colours are the Okabe–Ito palette (colour-blind-safe): with every
//! speed shown, each speed's total in its colour over the idlers in thin grey; with one speed,
//! each idler (stage) in its colour with that speed's total in black. The worst case is a dashed
//! vermillion line.

use super::options::ChartOptions;
use super::style::{self, backend, label, Layout, INK};
use super::{ChartError, PlotFrame};
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;

/// Okabe–Ito colours (black left out: it draws totals), repeated past seven.
pub const LINE_COLOURS: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(230, 159, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(86, 180, 233),
    RGBColor(240, 228, 66),
    RGBColor(0, 0, 0),
];
/// The worst case's colour (Okabe–Ito vermillion).
pub const WORST: RGBColor = RGBColor(213, 94, 0);
/// The idlers' colour when every speed is shown.
pub const IDLER_GREY: RGBColor = RGBColor(175, 180, 188);
/// Width of the legend column, px.
const LEGEND_WIDTH: u32 = 210;

/// The rattle metrics of one idler run, SI (as in `simulate`'s `metrics`; others ignored).
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
pub struct IdlerMetrics {
    /// Impacts per second, 1/s.
    #[serde(default)]
    pub impact_rate_hz: Option<f64>,
    /// RMS impact intensity, N·s.
    #[serde(default)]
    pub rms_intensity_ns: Option<f64>,
    /// Dissipated impact power, W.
    #[serde(default)]
    pub dissipated_power_w: Option<f64>,
}

/// One idler at one rpm.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct RunupIdler {
    /// The idler's stage (1-based).
    pub stage: u32,
    /// Its metrics.
    #[serde(default)]
    pub metrics: IdlerMetrics,
    /// Its sound pressure level, dB (when the gearbox has noise constants).
    #[serde(default)]
    pub level_db: Option<f64>,
}

/// One working speed at one rpm.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct RunupSpeed {
    /// The working speed (1-based).
    pub speed: u32,
    /// Its total level, dB.
    #[serde(default)]
    pub total_db: Option<f64>,
    /// Its idlers.
    pub idlers: Vec<RunupIdler>,
}

/// One engine speed of the run-up.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct RunupPoint {
    /// Engine speed, rpm.
    pub rpm: f64,
    /// The speeds simulated there.
    pub speeds: Vec<RunupSpeed>,
}

/// The chart's data: a run-up result's points (other fields are ignored), and optionally the
/// one working speed to show.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct RunupChart {
    /// The points, in any order (drawn in rpm order).
    pub points: Vec<RunupPoint>,
    /// Show only this working speed's idlers and total (`None`: every speed).
    #[serde(default)]
    pub speed: Option<u32>,
}

/// The metric drawn against rpm.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunupMetric {
    /// Dissipated impact power, drawn in mW.
    Power,
    /// Impact rate, 1/s.
    ImpactRate,
    /// RMS impact intensity, N·s.
    RmsIntensity,
    /// Level (idlers) and total (speeds), dB.
    Level,
}

impl RunupMetric {
    /// The JS names, in the order of [`RunupMetric::ALL`].
    pub const NAMES: [&'static str; 4] = ["power", "impact_rate", "rms_intensity", "level"];
    /// Every metric.
    pub const ALL: [RunupMetric; 4] = [
        RunupMetric::Power,
        RunupMetric::ImpactRate,
        RunupMetric::RmsIntensity,
        RunupMetric::Level,
    ];

    /// The metric named `name` (one of [`RunupMetric::NAMES`]).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::NAMES
            .iter()
            .position(|n| *n == name)
            .map(|k| Self::ALL[k])
    }

    /// The vertical axis's description with its unit.
    pub fn axis(self) -> &'static str {
        match self {
            RunupMetric::Power => "dissipated impact power (mW)",
            RunupMetric::ImpactRate => "impact rate (1/s)",
            RunupMetric::RmsIntensity => "RMS impact intensity (N·s)",
            RunupMetric::Level => "level / total (dB)",
        }
    }

    /// An idler's value in display units.
    fn idler(self, i: &RunupIdler) -> Option<f64> {
        match self {
            RunupMetric::Power => i.metrics.dissipated_power_w.map(|w| w * 1e3),
            RunupMetric::ImpactRate => i.metrics.impact_rate_hz,
            RunupMetric::RmsIntensity => i.metrics.rms_intensity_ns,
            RunupMetric::Level => i.level_db,
        }
    }

    /// A speed's total in display units (see the module docs).
    fn total(self, s: &RunupSpeed) -> Option<f64> {
        let sum =
            |f: &dyn Fn(&RunupIdler) -> Option<f64>| s.idlers.iter().map(f).sum::<Option<f64>>();
        match self {
            RunupMetric::Power | RunupMetric::ImpactRate => sum(&|i| self.idler(i)),
            RunupMetric::Level => s.total_db,
            RunupMetric::RmsIntensity => {
                let rate = sum(&|i| i.metrics.impact_rate_hz)?;
                let sq = sum(&|i| {
                    Some(i.metrics.impact_rate_hz? * i.metrics.rms_intensity_ns?.powi(2))
                })?;
                Some(if rate > 0.0 { (sq / rate).sqrt() } else { 0.0 })
            }
        }
    }
}

/// A line of the chart: its points (rpm, value) in rpm order.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// Working speed.
    pub speed: u32,
    /// Stage, `None` for the speed's total.
    pub stage: Option<u32>,
    /// (rpm, value in display units).
    pub points: Vec<(f64, f64)>,
}

/// The idler lines, the total lines and the worst case (rpm, value).
pub type Lines = (Vec<Line>, Vec<Line>, Vec<(f64, f64)>);

/// The idler lines, the total lines and the worst case of `d` for `metric`: every finite value
/// (a missing or non-finite one breaks nothing, it is left out). Errors on no points, a
/// non-finite rpm, or no value of the metric at all (a level without noise constants).
pub fn runup_lines(d: &RunupChart, metric: RunupMetric) -> Result<Lines, ChartError> {
    if d.points.is_empty() {
        return Err(ChartError::Data("points must not be empty".into()));
    }
    if d.points.iter().any(|p| !p.rpm.is_finite() || p.rpm <= 0.0) {
        return Err(ChartError::Data(
            "points[].rpm must be finite and positive".into(),
        ));
    }
    let mut pts: Vec<&RunupPoint> = d.points.iter().collect();
    pts.sort_by(|a, b| a.rpm.total_cmp(&b.rpm));
    let (mut idlers, mut totals): (Vec<Line>, Vec<Line>) = (Vec::new(), Vec::new());
    let push = |lines: &mut Vec<Line>, speed, stage, p: (f64, f64)| match lines
        .iter_mut()
        .find(|l| l.speed == speed && l.stage == stage)
    {
        Some(l) => l.points.push(p),
        None => lines.push(Line {
            speed,
            stage,
            points: vec![p],
        }),
    };
    let mut worst = Vec::new();
    for p in pts {
        let mut top = f64::NEG_INFINITY;
        for s in p
            .speeds
            .iter()
            .filter(|s| d.speed.is_none_or(|k| k == s.speed))
        {
            for i in &s.idlers {
                if let Some(v) = metric.idler(i).filter(|v| v.is_finite()) {
                    push(&mut idlers, s.speed, Some(i.stage), (p.rpm, v));
                    top = top.max(v);
                }
            }
            if let Some(v) = metric.total(s).filter(|v| v.is_finite()) {
                push(&mut totals, s.speed, None, (p.rpm, v));
                top = top.max(v);
            }
        }
        if top.is_finite() {
            worst.push((p.rpm, top));
        }
    }
    if worst.is_empty() {
        return Err(ChartError::Data(format!(
            "no point has a value of {} (levels need the gearbox's noise constants)",
            metric.axis()
        )));
    }
    idlers.sort_by_key(|l| (l.speed, l.stage));
    totals.sort_by_key(|l| l.speed);
    Ok((idlers, totals, worst))
}

/// The colour of the `k`-th line of its kind.
pub fn line_colour(k: usize) -> RGBColor {
    LINE_COLOURS[k % LINE_COLOURS.len()]
}

/// Draws the run-up chart of `metric`.
///
/// Returns one [`PlotFrame`] (without the legend column), in pixels of `area`: `x` engine speed
/// in **rpm** over the points' range (±5 % of a single value), `y` the metric in the unit its
/// axis names (mW, 1/s, N·s or dB) over every drawn value padded by 6 % (power, rate and
/// intensity from 0).
pub fn draw_runup<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    d: &RunupChart,
    metric: RunupMetric,
) -> Result<Vec<PlotFrame>, ChartError> {
    draw_runup_with(area, d, metric, &ChartOptions::default())
}

/// [`draw_runup`] with the chart options: `opts.range` zooms the first plot (display units of its
/// frame), `opts.caption` is written under the chart.
pub fn draw_runup_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    d: &RunupChart,
    metric: RunupMetric,
    opts: &ChartOptions,
) -> Result<Vec<PlotFrame>, ChartError> {
    let area = &super::options::prepare(area, opts)?;
    let (idlers, totals, worst) = runup_lines(d, metric)?;
    let (x0, x1) = style::padded(worst.iter().map(|p| p.0), 0.0);
    let (x0, x1) = if worst.len() == 1 {
        (worst[0].0 * 0.95, worst[0].0 * 1.05)
    } else {
        (x0, x1)
    };
    let all = idlers
        .iter()
        .chain(&totals)
        .flat_map(|l| l.points.iter().map(|p| p.1));
    let (mut y0, y1) = style::padded(all, 0.06);
    if metric != RunupMetric::Level {
        y0 = 0.0;
    }
    area.fill(&WHITE).map_err(backend)?;
    let (w, _) = area.dim_in_pixel();
    let one = d.speed.is_some();
    let entries = legend_entries(one, &idlers, &totals, metric);
    let column = LEGEND_WIDTH.min(w * 2 / 5);
    let labels = entries.iter().map(|e| e.2.as_str());
    // The legend column when its labels fit it, else a strip under the plot (a phone's width).
    let fits = style::column_holds(labels, 12, f64::from(column), 36.0);
    let strip: Vec<style::Entry> = entries
        .iter()
        .map(|&(c, _, ref label, dashed)| style::Entry {
            swatch: style::Swatch::Line(c, dashed),
            label: label.clone(),
        })
        .collect();
    let (plot, legend, strip_area) = style::column_or_strip(area, column, fits, &strip)?;
    let caption = match d.speed {
        Some(k) => format!("Run-up: {} in speed {k}", metric.axis()),
        None => format!("Run-up: {}", metric.axis()),
    };
    let mut chart = Layout::analysis(17, 74).build_in(
        &plot,
        caption,
        x0..x1,
        y0..y1.max(y0 + 1e-9),
        &opts.range,
    )?;
    let (x_desc, y_desc) = ("engine speed (rpm)", metric.axis());
    let frame = PlotFrame::of(area, &chart, x_desc, y_desc);
    style::short_axes(&mut chart, x_desc, y_desc, (10, 8))?;
    for (k, l) in idlers.iter().enumerate() {
        let (c, width) = if one {
            (line_colour(k), 2)
        } else {
            (IDLER_GREY, 1)
        };
        chart
            .draw_series(LineSeries::new(l.points.clone(), c.stroke_width(width)))
            .map_err(backend)?;
    }
    for (k, l) in totals.iter().enumerate() {
        let c = if one { BLACK } else { line_colour(k) };
        chart
            .draw_series(LineSeries::new(l.points.clone(), c.stroke_width(3)))
            .map_err(backend)?;
    }
    chart
        .draw_series(DashedLineSeries::new(
            worst.clone(),
            7,
            4,
            WORST.stroke_width(2),
        ))
        .map_err(backend)?;
    if metric == RunupMetric::Level {
        style::db_axis_cut(area, &frame)?;
    }
    if let Some(legend) = legend {
        draw_legend(&legend, &entries)?;
    }
    if let Some(l) = strip_area {
        style::draw_strip(&l, &strip)?;
    }
    Ok(vec![frame])
}

/// One legend entry: colour, line width (px), label, dashed.
type LegendLine = (RGBColor, u32, String, bool);

/// The legend's entries: the idlers (each stage's colour, or one grey entry), the totals and the
/// worst case.
fn legend_entries(
    one: bool,
    idlers: &[Line],
    totals: &[Line],
    metric: RunupMetric,
) -> Vec<LegendLine> {
    let total_words = match metric {
        RunupMetric::Power | RunupMetric::ImpactRate => "sum",
        RunupMetric::RmsIntensity => "all impacts",
        RunupMetric::Level => "total",
    };
    let mut out = Vec::new();
    if one {
        for (k, l) in idlers.iter().enumerate() {
            let text = format!("idler stage {}", l.stage.unwrap_or(0));
            out.push((line_colour(k), 2, text, false));
        }
        for l in totals {
            out.push((
                BLACK,
                3,
                format!("speed {} ({total_words})", l.speed),
                false,
            ));
        }
    } else {
        let text = format!("each idler ({} lines)", idlers.len());
        out.push((IDLER_GREY, 1, text, false));
        for (k, l) in totals.iter().enumerate() {
            let text = format!("speed {} ({total_words})", l.speed);
            out.push((line_colour(k), 3, text, false));
        }
    }
    out.push((WORST, 2, "worst case (largest)".into(), true));
    out
}

/// The legend column: one 22 px line and its label a row, from 40 px down.
fn draw_legend<DB: DrawingBackend>(
    legend: &DrawingArea<DB, Shift>,
    entries: &[LegendLine],
) -> Result<(), ChartError> {
    let mut y = 40;
    for (c, width, text, _) in entries {
        legend
            .draw(&PathElement::new(
                vec![(8, y), (30, y)],
                c.stroke_width(*width),
            ))
            .map_err(backend)?;
        label(legend, text, (36, y), 12, INK)?;
        y += 20;
    }
    Ok(())
}

/// The run-up chart as SVG text.
#[cfg(not(target_arch = "wasm32"))]
pub fn runup_svg(
    d: &RunupChart,
    metric: RunupMetric,
    width: u32,
    height: u32,
) -> Result<String, ChartError> {
    style::svg_of(width, height, |root| draw_runup(root, d, metric))
}

#[cfg(all(test, not(target_arch = "wasm32")))]
pub(crate) mod tests {
    use super::*;
    use crate::chart::testing::{check_frame, elements, hex, near, points};

    /// Two speeds over 1000 … 3000 rpm: speed 1 has idlers of stages 2 and 3, speed 2 of stages
    /// 1 and 3; each idler's power grows linearly with rpm at its own slope.
    pub(crate) fn data() -> RunupChart {
        let points = (0..5)
            .map(|k| {
                let rpm = 1000.0 + 500.0 * f64::from(k);
                let idler = |stage: u32, slope: f64| RunupIdler {
                    stage,
                    metrics: IdlerMetrics {
                        impact_rate_hz: Some(100.0 + f64::from(stage)),
                        rms_intensity_ns: Some(0.01 * f64::from(stage)),
                        dissipated_power_w: Some(slope * rpm * 1e-6),
                    },
                    level_db: Some(60.0 + f64::from(stage)),
                };
                RunupPoint {
                    rpm,
                    speeds: vec![
                        RunupSpeed {
                            speed: 1,
                            total_db: Some(70.0),
                            idlers: vec![idler(2, 1.0), idler(3, 2.0)],
                        },
                        RunupSpeed {
                            speed: 2,
                            total_db: Some(71.0),
                            idlers: vec![idler(1, 3.0), idler(3, 0.5)],
                        },
                    ],
                }
            })
            .collect();
        RunupChart {
            points,
            speed: None,
        }
    }

    /// The polylines of `colour` inside the plot (the legend column, right of x = 600 px on
    /// a 900 px picture, has swatches of the same colours).
    fn lines_of(svg: &str, colour: RGBColor) -> Vec<Vec<(f64, f64)>> {
        elements(svg, "polyline")
            .into_iter()
            .filter(|e| e.get("stroke") == Some(&hex(colour)))
            .map(|e| points(&e))
            .filter(|p| p.iter().all(|q| q.0 < 900.0 - f64::from(LEGEND_WIDTH)))
            .collect()
    }

    #[test]
    fn every_idler_the_totals_and_the_worst_case_are_drawn_where_the_frame_says() {
        let d = data();
        let mut svg = String::new();
        let frames = {
            let root =
                plotters_svg::SVGBackend::with_string(&mut svg, (900, 420)).into_drawing_area();
            draw_runup(&root, &d, RunupMetric::Power).expect("draws")
        };
        let f = &frames[0];
        check_frame(f, (900, 420));
        assert_eq!(f.x, (1000.0, 3000.0));
        assert_eq!(f.x_label, "engine speed (rpm)");
        assert_eq!(f.y_label, "dissipated impact power (mW)");
        // Four idlers in grey, each through its five points (W → mW).
        let grey = lines_of(&svg, IDLER_GREY);
        assert_eq!(grey.len(), 4);
        for slope in [1.0, 2.0, 3.0, 0.5] {
            let found = grey.iter().any(|l| {
                l.len() == 5
                    && (0..5).all(|k| {
                        let rpm = 1000.0 + 500.0 * k as f64;
                        near(f, (rpm, slope * rpm * 1e-3), l[k])
                    })
            });
            assert!(found, "idler of slope {slope} not drawn");
        }
        // Speed 1's total is the sum 3 · rpm · 1e-3 mW, speed 2's 3.5 · rpm · 1e-3.
        let t1 = &lines_of(&svg, line_colour(0))[0];
        assert!(near(f, (3000.0, 9.0), t1[4]));
        let t2 = &lines_of(&svg, line_colour(1))[0];
        assert!(near(f, (2000.0, 7.0), t2[2]));
        // The worst case is speed 2's total everywhere; dashed lines are drawn in pieces.
        let worst: Vec<(f64, f64)> = lines_of(&svg, WORST).into_iter().flatten().collect();
        assert!(!worst.is_empty());
        for p in worst {
            let (rpm, v) = f.to_data(p);
            assert!(
                (v - 3.5 * rpm * 1e-3).abs() < 0.05,
                "worst off the total at {rpm}"
            );
        }
        for text in [
            "each idler (4 lines)",
            "speed 1 (sum)",
            "speed 2 (sum)",
            "worst case",
        ] {
            assert!(svg.contains(text), "{text}");
        }
    }

    #[test]
    fn one_speed_colours_each_idler_and_the_rms_total_pools_the_impacts() {
        let mut d = data();
        d.speed = Some(2);
        for (w, h) in [(240, 160), (320, 200), (330, 220), (360, 240), (480, 320)] {
            // issue 17: every chart draws from a phone's column up, its title never clipped
            let svg = runup_svg(&d, RunupMetric::RmsIntensity, w, h)
                .unwrap_or_else(|e| panic!("{w} x {h}: {e}"));
            crate::chart::testing::check_titles_fit(&svg, w);
        }
        let svg = runup_svg(&d, RunupMetric::RmsIntensity, 900, 420).expect("draws");
        assert!(lines_of(&svg, IDLER_GREY).is_empty());
        assert_eq!(lines_of(&svg, line_colour(0)).len(), 1);
        assert_eq!(lines_of(&svg, line_colour(1)).len(), 1);
        assert!(svg.contains("idler stage 1") && svg.contains("idler stage 3"));
        assert!(svg.contains("RMS impact intensity (N·s)"));
        let (_, totals, _) = runup_lines(&d, RunupMetric::RmsIntensity).unwrap();
        // rates 101 and 103, RMS 0.01 and 0.03: √((101·1e-4 + 103·9e-4)/204).
        let expect = ((101.0 * 1e-4 + 103.0 * 9e-4) / 204.0_f64).sqrt();
        assert_eq!(totals.len(), 1);
        assert!((totals[0].points[0].1 - expect).abs() < 1e-15);
        assert!(expect > 0.01 && expect < 0.03);
    }

    #[test]
    fn bad_data_is_an_error() {
        let mut d = data();
        d.points.clear();
        assert!(matches!(
            runup_svg(&d, RunupMetric::Power, 900, 420),
            Err(ChartError::Data(_))
        ));
        let mut d = data();
        d.points[1].rpm = f64::NAN;
        assert!(matches!(
            runup_svg(&d, RunupMetric::Power, 900, 420),
            Err(ChartError::Data(_))
        ));
        let mut d = data();
        for p in &mut d.points {
            for s in &mut p.speeds {
                s.total_db = None;
                for i in &mut s.idlers {
                    i.level_db = None;
                }
            }
        }
        let e = runup_svg(&d, RunupMetric::Level, 900, 420).expect_err("no levels");
        assert!(e.to_string().contains("noise constants"), "{e}");
        assert_eq!(RunupMetric::from_name("level"), Some(RunupMetric::Level));
        assert_eq!(RunupMetric::from_name("loudness"), None);
    }

    #[test]
    fn the_level_axis_is_marked_cut_and_the_others_start_at_0() {
        use crate::chart::testing::{marked_cut, svg_frames};
        let d = data();
        for size in [(330, 220), (900, 420)] {
            for metric in [
                RunupMetric::Level,
                RunupMetric::Power,
                RunupMetric::ImpactRate,
                RunupMetric::RmsIntensity,
            ] {
                let (svg, f) = svg_frames(size, |a| draw_runup(a, &d, metric));
                // Levels are dB from a floor above 0 dB; the other metrics' axes start at 0.
                let level = metric == RunupMetric::Level;
                assert_eq!(f[0].y.0 > 0.0, level, "{metric:?}: {:?}", f[0].y);
                assert_eq!(marked_cut(&svg, &f[0]), level, "{metric:?} at {size:?}");
                crate::chart::testing::check_titles_fit(&svg, size.0);
            }
        }
    }
}
