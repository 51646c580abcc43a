//! The Floquet multipliers of continued periodic orbits in the complex plane (docs/model.md
//! section 3, "Periodic orbits and continuation"): the unit circle (stability boundary), both
//! multipliers of every branch point as dots coloured by the parameter's value on a
//! colour-blind-safe sequential scale (with its colour bar, in the parameter's display unit),
//! and the multipliers at each located bifurcation marked with its kind's marker.
//!
//! The data are a continuation result (`parameter`, `branches[].points[].multipliers`,
//! `bifurcations[]`), read as [`MultipliersData`]. The axes have equal scales, so the circle is
//! round; multipliers beyond the drawn range (an unstable orbit's may be large) are counted under
//! the chart instead of drawn.

use super::bifurcation::axis_display;
use super::options::ChartOptions;
use super::overlay::{self, Continued};
use super::style::{self, backend, label, padded, INK};
use super::{ChartError, PlotFrame};
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;

/// The chart's data: a continuation result.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct MultipliersData {
    /// Scenario path of the continued parameter (`pair.backlash`, …).
    pub parameter: String,
    /// Branches and bifurcations.
    #[serde(flatten)]
    pub continued: Continued,
}

/// Largest half-width of the drawn plane: multipliers with |re| or |im| beyond it are counted,
/// not drawn.
pub const MAX_EXTENT: f64 = 4.0;

/// Width of the colour-bar column, px.
const BAR_COLUMN: u32 = 150;

/// The half-width `R` of the square `[−R, R]²` drawn: 1.15 (the unit circle with a margin), or
/// the largest |re|, |im| of the multipliers times 1.05 when larger, at most [`MAX_EXTENT`].
fn extent(data: &MultipliersData) -> f64 {
    let largest = data
        .continued
        .branches
        .iter()
        .flat_map(|b| b.points.iter())
        .filter_map(|p| p.multipliers)
        .flatten()
        .flatten()
        .filter(|v| v.is_finite())
        .fold(0.0, |m: f64, v| m.max(v.abs()));
    (1.05 * largest).clamp(1.15, MAX_EXTENT)
}

/// Draws the multipliers chart.
///
/// Returns one [`PlotFrame`], in pixels of `area`: `x` the real part and `y` the imaginary
/// part of a multiplier μ (dimensionless), both over the same range `[−R, R]` widened on the
/// longer side of the plotting area so that one unit spans as many pixels across as up (R from
/// `extent`: 1.15, or 1.05 × the largest |re| or |im|, at most [`MAX_EXTENT`]). A multiplier
/// `[re, im]` is drawn at `(re, im)`; the colour of a branch point's dots is the sequential
/// scale at `(value − min) / (max − min)` over the points' values; the colour bar shows the
/// values in the parameter's display unit.
pub fn draw_multipliers<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &MultipliersData,
) -> Result<Vec<PlotFrame>, ChartError> {
    draw_multipliers_with(area, data, &ChartOptions::default())
}

/// [`draw_multipliers`] with the chart options: `opts.range` zooms the first plot (display units of its
/// frame), `opts.caption` is written under the chart.
pub fn draw_multipliers_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &MultipliersData,
    opts: &ChartOptions,
) -> Result<Vec<PlotFrame>, ChartError> {
    let area = &super::options::prepare(area, opts)?;
    data.continued.check()?;
    let axis = axis_display(&data.parameter);
    area.fill(&WHITE).map_err(backend)?;
    let (w, _) = area.dim_in_pixel();
    // The bar's column narrower on a narrow picture (a phone's), its title wrapped to it.
    let column = BAR_COLUMN.min(w * 3 / 10);
    let (left, bar) = area.split_horizontally(w - column);
    let title = format!("Floquet multipliers along the branches ({})", axis.label);
    let room = f64::from(left.dim_in_pixel().0) - 16.0;
    let plot = left
        .titled(&style::fit_title(&title, 17, room), ("sans-serif", 17))
        .map_err(backend)?;
    let r = extent(data);
    let (x, y) = equal_ranges(&plot, r)?;
    let mut chart = builder(&plot)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(backend)?;
    let (x_desc, y_desc) = ("Re μ (–)", "Im μ (–)");
    let frame = PlotFrame::of(area, &chart, x_desc, y_desc);
    style::short_axes(&mut chart, x_desc, y_desc, (8, 8))?;
    let grey = RGBColor(170, 170, 170);
    chart
        .draw_series([
            PathElement::new(vec![(x.0, 0.0), (x.1, 0.0)], grey),
            PathElement::new(vec![(0.0, y.0), (0.0, y.1)], grey),
        ])
        .map_err(backend)?;
    let circle: Vec<(f64, f64)> = (0..=360)
        .map(|k| f64::from(k).to_radians())
        .map(|a| (a.cos(), a.sin()))
        .collect();
    chart
        .draw_series([PathElement::new(circle, INK.stroke_width(2))])
        .map_err(backend)?;
    let values = || {
        data.continued
            .branches
            .iter()
            .flat_map(|b| b.points.iter())
            .map(|p| p.value * axis.scale)
    };
    let (lo, hi) = value_range(values());
    let outside = draw_points(&plot, &chart, data, axis.scale, (lo, hi))?;
    for b in &data.continued.bifurcations {
        for m in b.multipliers.iter().flatten() {
            if frame.contains((m[0], m[1])) {
                let p = style::pixel(&plot, &chart, (m[0], m[1]));
                overlay::marker(&plot, &b.kind, p, 6)?;
            }
        }
    }
    let (px, py) = style::pixel(&plot, &chart, (x.0, y.1));
    let right = frame.left + frame.width;
    legend(&plot, (px + 8, py + 10), right, data)?;
    if outside > 0 {
        let (qx, qy) = style::pixel(&plot, &chart, (x.0, y.0));
        let text = format!(
            "{outside} multipliers beyond ±{} not drawn",
            style::short(r)
        );
        label(&plot, &text, (qx + 8, qy - 12), 12, INK)?;
    }
    let (_, bh) = bar.dim_in_pixel();
    // The colour bar's title in lines of at most 20 characters (fewer in a narrow column), its
    // unit last.
    let per_line = (((f64::from(column) - 8.0) / 7.2).floor() as usize).clamp(4, 20);
    let mut lines: Vec<String> = Vec::new();
    for word in axis.label.split(' ') {
        match lines.last_mut() {
            Some(l) if l.chars().count() + 1 + word.chars().count() <= per_line => {
                l.push(' ');
                l.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines.push(format!("({})", axis.unit));
    for (k, line) in lines.iter().enumerate() {
        label(&bar, line, (4, 24 + 15 * k as i32), 12, INK)?;
    }
    let top = 24 + 15 * lines.len() as i32;
    let height = (bh as i32 - top - 70).max(40);
    style::colour_bar(
        &bar,
        (8, top),
        (18, height),
        (lo, hi),
        &style::sequential,
        &|v| style::short(v),
    )?;
    Ok(vec![frame])
}

/// The chart builder of the multipliers plot (margins and label areas), without a caption.
fn builder<'a, 'b, DB: DrawingBackend>(
    plot: &'a DrawingArea<DB, Shift>,
) -> ChartBuilder<'a, 'b, DB> {
    let mut b = ChartBuilder::on(plot);
    b.margin(12).x_label_area_size(44).y_label_area_size(56);
    b
}

/// A data range `(lo, hi)`.
type Span = (f64, f64);

/// The ranges `[−R, R]` on both axes, the one along the plotting area's longer side widened so
/// that a unit spans the same number of pixels on both.
fn equal_ranges<DB: DrawingBackend>(
    plot: &DrawingArea<DB, Shift>,
    r: f64,
) -> Result<(Span, Span), ChartError> {
    // Building a chart draws nothing: this one only measures the plotting area.
    let probe = builder(plot)
        .build_cartesian_2d(-r..r, -r..r)
        .map_err(backend)?;
    let (px, py) = probe.plotting_area().get_pixel_range();
    let (w, h) = (
        f64::from((px.end - px.start - 1).max(1)),
        f64::from((py.end - py.start - 1).max(1)),
    );
    Ok(if w >= h {
        ((-r * w / h, r * w / h), (-r, r))
    } else {
        ((-r, r), (-r * h / w, r * h / w))
    })
}

/// The colour scale's range of the branch points' values (display units).
fn value_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi > lo {
        (lo, hi)
    } else {
        padded([lo], 0.0)
    }
}

/// Both multipliers of every branch point, 5-px dots coloured by value; returns how many lie
/// outside the drawn ranges (not drawn).
fn draw_points<DB: DrawingBackend>(
    plot: &DrawingArea<DB, Shift>,
    chart: &ChartContext<'_, DB, style::Xy>,
    data: &MultipliersData,
    scale: f64,
    (lo, hi): (f64, f64),
) -> Result<usize, ChartError> {
    let (xr, yr) = (chart.x_range(), chart.y_range());
    let mut outside = 0;
    for p in data.continued.branches.iter().flat_map(|b| b.points.iter()) {
        let colour = style::sequential((p.value * scale - lo) / (hi - lo));
        for m in p.multipliers.iter().flatten() {
            let inside = m[0] >= xr.start && m[0] <= xr.end && m[1] >= yr.start && m[1] <= yr.end;
            if !inside {
                outside += 1;
                continue;
            }
            let (cx, cy) = style::pixel(plot, chart, (m[0], m[1]));
            plot.draw(&Circle::new((cx, cy), 3, colour.filled()))
                .map_err(backend)?;
        }
    }
    Ok(outside)
}

/// The legend from `(x, y)`: the unit circle, and a marker per bifurcation kind found.
fn legend<DB: DrawingBackend>(
    plot: &DrawingArea<DB, Shift>,
    (x, mut y): (i32, i32),
    right: f64,
    data: &MultipliersData,
) -> Result<(), ChartError> {
    // Each label without its parenthesis where it would run past the plot's right edge.
    let fit = |text: &'static str| {
        if f64::from(x + 24) + style::text_width(text, 12) <= right {
            text
        } else {
            text.split_once(" (").map_or(text, |(head, _)| head)
        }
    };
    plot.draw(&PathElement::new(
        vec![(x, y), (x + 18, y)],
        INK.stroke_width(2),
    ))
    .map_err(backend)?;
    label(plot, fit("|μ| = 1 (stable inside)"), (x + 24, y), 12, INK)?;
    for k in overlay::KINDS.iter() {
        if data.continued.bifurcations.iter().any(|b| b.kind == k.0) {
            y += 17;
            overlay::marker(plot, k.0, (x + 9, y), 5)?;
            label(plot, fit(k.2), (x + 24, y), 12, INK)?;
        }
    }
    Ok(())
}

/// The multipliers chart as SVG text.
#[cfg(not(target_arch = "wasm32"))]
pub fn multipliers_svg(data: &MultipliersData, w: u32, h: u32) -> Result<String, ChartError> {
    style::svg_of(w, h, |a| draw_multipliers(a, data))
}

#[cfg(all(test, not(target_arch = "wasm32")))]
pub(crate) mod tests {
    use super::*;
    use crate::chart::overlay::{ContinuedBifurcation, ContinuedBranch, ContinuedPoint};
    use crate::chart::testing::{check_frame, elements, hex, near, num};

    /// The bouncing ball's period-1 multipliers: determinant r², trace 1 + r² + c for a trace
    /// offset c swept from −(1 + r)² · 1.2 to +(1 + r)² · 0.1: a complex pair on the circle of
    /// radius r, then two real ones, one through −1 (period doubling where c = −2(1 + r²)).
    pub(crate) fn bouncing(r: f64) -> MultipliersData {
        let det = r * r;
        let points: Vec<ContinuedPoint> = (0..=40)
            .map(|k| {
                let c = -2.6 * (1.0 + det) + 2.7 * (1.0 + det) * f64::from(k) / 40.0;
                let tr = 1.0 + det + c;
                let disc = tr * tr / 4.0 - det;
                let m = if disc >= 0.0 {
                    let s = disc.sqrt();
                    let (a, b) = (tr / 2.0 + s, tr / 2.0 - s);
                    if a.abs() >= b.abs() {
                        [[a, 0.0], [b, 0.0]]
                    } else {
                        [[b, 0.0], [a, 0.0]]
                    }
                } else {
                    [[tr / 2.0, (-disc).sqrt()], [tr / 2.0, -(-disc).sqrt()]]
                };
                let stable = m.iter().all(|z| z[0].hypot(z[1]) < 1.0);
                ContinuedPoint {
                    value: 0.01 + 0.001 * f64::from(k),
                    stable,
                    intensities: vec![],
                    x: vec![],
                    multipliers: Some(m),
                }
            })
            .collect();
        MultipliersData {
            parameter: "pair.drag_force".into(),
            continued: Continued {
                branches: vec![ContinuedBranch { period: 1, points }],
                bifurcations: vec![ContinuedBifurcation {
                    kind: "period_doubling".into(),
                    value: 0.0105,
                    period: 1,
                    branch: 0,
                    multipliers: Some([[-1.0, 0.0], [-det, 0.0]]),
                }],
            },
        }
    }

    #[test]
    fn every_multiplier_is_a_dot_where_the_frame_puts_it_and_the_circle_is_round() {
        let data = bouncing(0.6);
        let (w, h) = (760, 460);
        let mut svg = String::new();
        let frames = {
            let root = plotters_svg::SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
            draw_multipliers(&root, &data).expect("draws")
        };
        let f = &frames[0];
        check_frame(f, (w, h));
        assert_eq!(
            (f.x_label.as_str(), f.y_label.as_str()),
            ("Re μ (–)", "Im μ (–)")
        );
        // Equal scales: px per unit within a pixel of each other over the frame.
        let (sx, sy) = (f.width / (f.x.1 - f.x.0), f.height / (f.y.1 - f.y.0));
        assert!(
            (sx - sy).abs() * (f.x.1 - f.x.0) < 2.0,
            "{sx} vs {sy} px per unit"
        );
        // The unit circle: its points at distance 1 from 0 in data units.
        let circle = elements(&svg, "polyline")
            .into_iter()
            .find(|e| {
                e.get("stroke") == Some(&hex(INK)) && crate::chart::testing::points(e).len() > 300
            })
            .expect("unit circle");
        for p in crate::chart::testing::points(&circle) {
            let (re, im) = f.to_data(p);
            assert!(
                (re.hypot(im) - 1.0).abs() < 2.0 / sx,
                "circle point at radius {}",
                re.hypot(im)
            );
        }
        // Every multiplier inside the ranges is a dot at its place, coloured by its value.
        let dots: Vec<_> = elements(&svg, "circle")
            .into_iter()
            .filter(|e| num(e, "r") == 3.0)
            .collect();
        let pts = &data.continued.branches[0].points;
        let (lo, hi) = (pts[0].value * 1.0, pts[pts.len() - 1].value);
        let mut drawn = 0;
        for p in pts {
            let colour = hex(style::sequential((p.value - lo) / (hi - lo)));
            for m in p.multipliers.iter().flatten() {
                if !f.contains((m[0], m[1])) {
                    continue;
                }
                drawn += 1;
                assert!(
                    dots.iter().any(|d| d.get("fill") == Some(&colour)
                        && near(f, (m[0], m[1]), (num(d, "cx"), num(d, "cy")))),
                    "no dot for μ = {m:?} at value {}",
                    p.value
                );
            }
        }
        assert_eq!(dots.len(), drawn, "one dot per multiplier drawn");
        // A complex pair lies on the circle of radius r (det = r²) where |trace| < 2r.
        let m = pts[20].multipliers.expect("μ");
        assert!(m[0][1] != 0.0 && (m[0][0].hypot(m[0][1]) - 0.6).abs() < 1e-12);
        // The period doubling's marker at −1, the colour bar in N and the legend.
        let pd = elements(&svg, "circle")
            .into_iter()
            .filter(|e| e.get("fill") == Some(&hex(overlay::KINDS[0].3)))
            .map(|e| (num(&e, "cx"), num(&e, "cy")))
            .collect::<Vec<_>>();
        assert!(
            pd.iter().any(|&p| near(f, (-1.0, 0.0), p)),
            "PD marker at −1: {pd:?}"
        );
        // The colour bar's title: the parameter, then its unit.
        for text in [
            "drag force F",
            "(N)",
            "|μ| = 1 (stable inside)",
            "period doubling (μ = −1)",
        ] {
            assert!(svg.contains(text), "missing {text:?}");
        }
    }

    #[test]
    fn large_multipliers_are_counted_not_drawn_and_bad_data_is_named() {
        let mut data = bouncing(0.6);
        data.continued.branches[0].points[0].multipliers = Some([[40.0, 0.0], [0.009, 0.0]]);
        for (w, h) in [(240, 160), (320, 200), (360, 240), (480, 320), (1600, 900)] {
            // issue 17: every chart draws from a phone's column up
            let svg = multipliers_svg(&data, w, h).unwrap_or_else(|e| panic!("{w} x {h}: {e}"));
            // The colour bar's unit (its title's last line) clear of its top tick label.
            let boxes = crate::chart::testing::text_boxes(&svg);
            let unit = boxes
                .iter()
                .map(|(t, _)| t)
                .find(|t| t.starts_with('(') && t.ends_with(')'))
                .expect("the colour bar's unit");
            crate::chart::testing::check_text_clear(&svg, unit, (w, h));
        }
        let svg = multipliers_svg(&data, 700, 420).expect("draws");
        assert!(
            svg.contains("1 multipliers beyond ±4.00 not drawn"),
            "count of the hidden ones"
        );
        data.continued.bifurcations[0].branch = 3;
        let e = multipliers_svg(&data, 700, 420).expect_err("bad branch index");
        assert!(
            e.to_string().contains("continuation.bifurcations[0]"),
            "{e}"
        );
        assert!(matches!(
            multipliers_svg(&bouncing(0.5), 200, 200),
            Err(ChartError::Size { .. })
        ));
    }
}
