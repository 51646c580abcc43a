//! The measured-trace chart: the trace's angular velocity against time (ms, rad/s) with the
//! reconstruction from its kept harmonics overlaid (docs/model.md, "Harmonics of a measured
//! trace").

use super::options::ChartOptions;
use super::style::{self, backend, Layout};
use super::{ChartError, PlotFrame};
use plotters::coord::Shift;
use plotters::prelude::*;

const TRACE: RGBColor = RGBColor(120, 120, 120);
const FIT: RGBColor = RGBColor(31, 94, 168);
/// Most points drawn per line: a longer trace is drawn through every s-th sample (its first and
/// last always), which a chart a few thousand pixels wide cannot tell apart.
pub const MAX_DRAWN: usize = 20_000;

/// What the chart draws, SI units.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TraceFit {
    /// Sample times, s, increasing.
    pub t: Vec<f64>,
    /// The trace's angular velocity at `t`, rad/s.
    pub omega: Vec<f64>,
    /// The reconstruction (mean + kept harmonics) at `t`, rad/s.
    pub reconstruction: Vec<f64>,
}

/// Checks the series: equal lengths of at least 2, finite, times increasing.
pub fn check_trace_fit(d: &TraceFit) -> Result<(), ChartError> {
    let n = d.t.len();
    if n < 2 || d.omega.len() != n || d.reconstruction.len() != n {
        return Err(ChartError::Data(
            "t, omega and reconstruction must have equal lengths of at least 2".into(),
        ));
    }
    if d.t
        .iter()
        .chain(&d.omega)
        .chain(&d.reconstruction)
        .any(|v| !v.is_finite())
    {
        return Err(ChartError::Data("the trace must be finite".into()));
    }
    if d.t.windows(2).any(|w| w[1] <= w[0]) {
        return Err(ChartError::Data("t must increase".into()));
    }
    Ok(())
}

/// Draws the trace (grey) and its reconstruction (blue).
///
/// Returns one [`PlotFrame`], in pixels of `area`: `x` time in **ms** from the first to the last
/// sample (a sample at `t` s is drawn at x = 1000 t), `y` angular velocity in **rad/s**, the range
/// of both series padded by 8 % of it.
pub fn draw_trace_fit<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    d: &TraceFit,
) -> Result<Vec<PlotFrame>, ChartError> {
    draw_trace_fit_with(area, d, &ChartOptions::default())
}

/// [`draw_trace_fit`] with the chart options: `opts.range` zooms the first plot (display units of its
/// frame), `opts.caption` is written under the chart.
pub fn draw_trace_fit_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    d: &TraceFit,
    opts: &ChartOptions,
) -> Result<Vec<PlotFrame>, ChartError> {
    opts.range.check()?;
    area.fill(&WHITE).map_err(backend)?;
    let area = &super::options::captioned(area, opts.caption.as_deref())?;
    check_trace_fit(d)?;
    // Small enough for the form column it is drawn in on the page.
    style::check_size(area.dim_in_pixel(), style::MIN_CHART)?;
    let n = d.t.len();
    let (x0, x1) = (d.t[0] * 1e3, d.t[n - 1] * 1e3);
    let (y0, y1) = style::padded(d.omega.iter().chain(&d.reconstruction).copied(), 0.08);
    area.fill(&WHITE).map_err(backend)?;
    let caption = "Trace and reconstruction";
    let mut chart =
        Layout::analysis(18, 70).build_in(area, caption, x0..x1, y0..y1, &opts.range)?;
    let (x_desc, y_desc) = ("time (ms)", "angular velocity (rad/s)");
    let frame = PlotFrame::of(area, &chart, x_desc, y_desc);
    style::short_axes(&mut chart, x_desc, y_desc, (10, 7))?;
    let stride = n.div_ceil(MAX_DRAWN).max(1);
    let pts = |v: &[f64]| -> Vec<(f64, f64)> {
        let mut p: Vec<(f64, f64)> = (0..n)
            .step_by(stride)
            .map(|i| (d.t[i] * 1e3, v[i]))
            .collect();
        if (n - 1) % stride != 0 {
            p.push((d.t[n - 1] * 1e3, v[n - 1]));
        }
        p
    };
    for (values, colour, name, width) in [
        (&d.omega, TRACE, "measured", 3),
        (&d.reconstruction, FIT, "reconstruction", 2),
    ] {
        chart
            .draw_series(LineSeries::new(pts(values), colour.stroke_width(width)))
            .map_err(backend)?
            .label(name)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 22, y)], colour.stroke_width(2))
            });
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 13))
        .draw()
        .map_err(backend)?;
    Ok(vec![frame])
}

/// The chart as SVG text.
#[cfg(not(target_arch = "wasm32"))]
pub fn trace_fit_svg(d: &TraceFit, width: u32, height: u32) -> Result<String, ChartError> {
    style::svg_of(width, height, |root| draw_trace_fit(root, d))
}

#[cfg(all(test, not(target_arch = "wasm32")))]
pub(crate) mod tests {
    use super::*;
    use crate::chart::testing::{check_frame, elements, hex, near, points};

    pub(crate) fn data(n: usize) -> TraceFit {
        let t: Vec<f64> = (0..n).map(|i| 0.01 + i as f64 * 1e-4).collect();
        let omega = t.iter().map(|x| 150.0 + 5.0 * (100.0 * x).sin()).collect();
        let reconstruction = t.iter().map(|x| 150.0 + 4.0 * (100.0 * x).sin()).collect();
        TraceFit {
            t,
            omega,
            reconstruction,
        }
    }

    #[test]
    fn both_lines_are_drawn_where_the_frame_says() {
        let d = data(500);
        let mut svg = String::new();
        let frames = {
            let root =
                plotters_svg::SVGBackend::with_string(&mut svg, (800, 400)).into_drawing_area();
            draw_trace_fit(&root, &d).unwrap()
        };
        let f = &frames[0];
        check_frame(f, (800, 400));
        assert_eq!(f.x, (10.0, d.t[499] * 1e3));
        for (colour, values) in [(TRACE, &d.omega), (FIT, &d.reconstruction)] {
            let line = elements(&svg, "polyline")
                .into_iter()
                .find(|e| e.get("stroke") == Some(&hex(colour)))
                .expect("a line");
            let p = points(&line);
            assert_eq!(p.len(), 500);
            for i in [0, 250, 499] {
                assert!(f.contains((d.t[i] * 1e3, values[i])));
                assert!(near(f, (d.t[i] * 1e3, values[i]), p[i]), "sample {i}");
            }
        }
        for text in ["time (ms)", "angular velocity (rad/s)", "reconstruction"] {
            assert!(svg.contains(text), "{text}");
        }
    }

    #[test]
    fn a_long_trace_is_thinned_and_bad_data_refused() {
        for (w, h) in [(240, 160), (320, 200), (330, 220), (360, 240), (480, 320)] {
            // issue 17: every chart draws from a phone's column up, its title never clipped
            let svg =
                trace_fit_svg(&data(50_001), w, h).unwrap_or_else(|e| panic!("{w} x {h}: {e}"));
            crate::chart::testing::check_titles_fit(&svg, w);
        }
        let svg = trace_fit_svg(&data(50_001), 800, 400).unwrap();
        let line = &elements(&svg, "polyline")[0];
        assert!(points(line).len() <= MAX_DRAWN + 1);
        let mut bad = data(10);
        bad.t[3] = bad.t[2];
        assert!(matches!(
            trace_fit_svg(&bad, 800, 400),
            Err(ChartError::Data(_))
        ));
        bad = data(10);
        bad.omega.pop();
        assert!(matches!(
            trace_fit_svg(&bad, 800, 400),
            Err(ChartError::Data(_))
        ));
    }
}
