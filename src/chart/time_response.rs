//! The time-response chart: the idler's displacement x(t) between the two flanks of the driving
//! tooth, y(t) (flank 0) and y(t) + j (flank 1), with every impact marked by flank.
//!
//! The data are sampled from the solver's exact dense output (no interpolation) and every impact
//! time is inserted into the samples, so the drawn trace touches the flank exactly where the
//! idler hits it.

use super::style::{self, backend, Layout, Xy};
use super::{ChartError, PlotFrame};
use crate::scenario::Scenario;
use crate::solver::Simulation;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Largest number of samples per period accepted by [`TimeResponse::from_simulation`].
pub const MAX_SAMPLES_PER_PERIOD: u32 = 100_000;
/// Largest total number of samples (periods × samples per period) of one chart.
pub const MAX_TOTAL_SAMPLES: u64 = 2_000_000;

/// One impact as a chart marker.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImpactMarker {
    /// Time of the impact from the start of the run, s.
    pub t: f64,
    /// Idler displacement at the impact, m.
    pub x: f64,
    /// Flank hit: 0 (z = 0) or 1 (z = backlash).
    pub flank: u8,
}

/// The time response over a window of the recorded motion, in SI units.
///
/// `t`, `x`, `y` and `y_plus_backlash` have equal lengths; `t` is strictly increasing.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TimeResponse {
    /// Sample times from the start of the run, s.
    pub t: Vec<f64>,
    /// Idler displacement x(t), m.
    pub x: Vec<f64>,
    /// Flank 0, the driving tooth's displacement y(t), m.
    pub y: Vec<f64>,
    /// Flank 1, y(t) + backlash, m.
    pub y_plus_backlash: Vec<f64>,
    /// Impacts inside the window, in time order.
    pub impacts: Vec<ImpactMarker>,
}

impl TimeResponse {
    /// Samples the first `periods` recorded periods of `sim` (a run of `s` made with
    /// `keep_trajectory`) at `samples_per_period` uniform times per period, plus every impact
    /// time. `periods` larger than the recorded periods is clamped to them.
    pub fn from_simulation(
        s: &Scenario,
        sim: &Simulation,
        periods: u32,
        samples_per_period: u32,
    ) -> Result<Self, ChartError> {
        let record = s.run.record_periods;
        if periods == 0 {
            return Err(ChartError::Periods {
                periods,
                max: record,
            });
        }
        let periods = periods.min(record);
        if !(2..=MAX_SAMPLES_PER_PERIOD).contains(&samples_per_period)
            || u64::from(periods) * u64::from(samples_per_period) > MAX_TOTAL_SAMPLES
        {
            let max_total = MAX_TOTAL_SAMPLES / u64::from(periods);
            return Err(ChartError::Samples {
                samples: samples_per_period,
                min: 2,
                max: u32::try_from(max_total)
                    .unwrap_or(u32::MAX)
                    .min(MAX_SAMPLES_PER_PERIOD),
            });
        }
        if sim.trajectory.segments.is_empty() {
            return Err(ChartError::NoTrajectory);
        }
        let backlash = s.pair.backlash;
        let t0 = sim.record_start;
        let t1 = t0 + f64::from(periods) * s.excitation.period;
        let n = u64::from(periods) * u64::from(samples_per_period);

        let impacts: Vec<ImpactMarker> = sim
            .impacts
            .iter()
            .filter(|i| i.t >= t0 && i.t <= t1)
            .map(|i| ImpactMarker {
                t: i.t,
                x: i.x,
                flank: i.flank,
            })
            .collect();

        // Uniform times with the impact times merged in (both sorted).
        let mut times = Vec::with_capacity(n as usize + 1 + impacts.len());
        let mut next_impact = impacts.iter().map(|m| m.t).peekable();
        for i in 0..=n {
            let t = t0 + (t1 - t0) * (i as f64 / n as f64);
            while let Some(&ti) = next_impact.peek() {
                if ti < t {
                    times.push(ti);
                    next_impact.next();
                } else {
                    break;
                }
            }
            times.push(t);
        }
        times.dedup_by(|a, b| *a <= *b);

        let mut out = TimeResponse {
            impacts,
            ..TimeResponse::default()
        };
        for t in times {
            if let Some(st) = sim.trajectory.state_at(t) {
                out.t.push(t);
                out.x.push(st.x);
                out.y.push(st.y);
                out.y_plus_backlash.push(st.y + backlash);
            }
        }
        if out.t.len() < 2 {
            return Err(ChartError::NoTrajectory);
        }
        Ok(out)
    }

    /// Checks that the series fit together: equal lengths, at least two samples, finite values,
    /// strictly increasing times.
    pub fn check(&self) -> Result<(), ChartError> {
        let n = self.t.len();
        for (name, len) in [
            ("x", self.x.len()),
            ("y", self.y.len()),
            ("y_plus_backlash", self.y_plus_backlash.len()),
        ] {
            if len != n {
                return Err(ChartError::Data(format!(
                    "{name} has {len} samples but t has {n}"
                )));
            }
        }
        if n < 2 {
            return Err(ChartError::Data(format!(
                "at least 2 samples are needed (got {n})"
            )));
        }
        let mut all = self
            .t
            .iter()
            .chain(&self.x)
            .chain(&self.y)
            .chain(&self.y_plus_backlash)
            .chain(self.impacts.iter().flat_map(|m| [&m.t, &m.x]));
        if all.any(|v| !v.is_finite()) {
            return Err(ChartError::Data("every value must be finite".into()));
        }
        if self.t.windows(2).any(|w| w[1] <= w[0]) {
            return Err(ChartError::Data("t must be strictly increasing".into()));
        }
        if let Some(m) = self.impacts.iter().find(|m| m.flank > 1) {
            return Err(ChartError::Data(format!(
                "impact flank must be 0 or 1 (got {})",
                m.flank
            )));
        }
        Ok(())
    }
}

/// Colour of the idler trace x(t).
const IDLER: RGBColor = RGBColor(31, 94, 168);
/// Colour of flank 0, y(t).
const FLANK0: RGBColor = RGBColor(90, 90, 90);
/// Colour of flank 1, y(t) + j.
const FLANK1: RGBColor = RGBColor(160, 160, 160);
/// Colour of impacts on flank 0.
const IMPACT0: RGBColor = RGBColor(200, 40, 40);
/// Colour of impacts on flank 1.
const IMPACT1: RGBColor = RGBColor(230, 140, 0);

/// Draws the time response on `area`: time in ms on the horizontal axis, displacements in mm on
/// the vertical one, a legend, impacts on flank 0 as circles and on flank 1 as triangles.
///
/// Returns one [`PlotFrame`], in pixels of `area`:
/// - `x`: time in **ms from the start of the run** (t = 0 where the simulation starts, transient
///   included), i.e. [`TimeResponse::t`] × 1000, not from the window's start: the axis runs from
///   the first to the last sample, `x = (t[0] · 1000, t[last] · 1000)`, without padding (on the
///   page `t[0]` is the series' `recordStart`);
/// - `y`: displacement in **mm** in the fixed frame of x(t) and y(t) (the same values as
///   [`TimeResponse::x`], `y`, `y_plus_backlash` × 1000), from 6 % of the traces' span under the
///   lowest value to 62 % over the highest (headroom for the legend).
pub fn draw_time_response<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &TimeResponse,
) -> Result<Vec<PlotFrame>, ChartError> {
    data.check()?;
    let t0 = data.t[0] * MS;
    let t1 = data.t[data.t.len() - 1] * MS;
    let (y_lo, y_hi) = displacement_range(data);

    area.fill(&WHITE).map_err(backend)?;
    let caption = "Time response: idler between the driver's flanks";
    let mut chart = LAYOUT.build(area, caption, t0..t1, y_lo..y_hi)?;
    let x_fmt = |v: &f64| format!("{v:.0}");
    let y_fmt = |v: &f64| format!("{v:.2}");
    let (x_desc, y_desc) = ("t (ms)", "displacement (mm)");
    let frame = PlotFrame::of(area, &chart, x_desc, y_desc);
    // Plotters' default of 11 labelled ticks on each axis.
    style::axes(&mut chart, x_desc, y_desc)
        .x_labels(11)
        .y_labels(11)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .draw()
        .map_err(backend)?;
    draw_traces(&mut chart, data)?;
    draw_impacts(&mut chart, data)?;
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.92))
        .border_style(RGBColor(190, 190, 190))
        .label_font(("sans-serif", 13))
        .draw()
        .map_err(backend)?;
    Ok(vec![frame])
}

/// Milliseconds per second, for the time axis.
const MS: f64 = 1e3;
/// Millimetres per metre, for the displacement axis.
const MM: f64 = 1e3;

/// How the plot sits in the picture, px.
const LAYOUT: Layout = Layout {
    caption_px: 20,
    margin: 14,
    x_label_px: 46,
    y_label_px: 64,
};

/// The displacement axis's range, mm: 6 % of the traces' span under the lowest value to 62 %
/// over the highest (headroom for the legend).
fn displacement_range(data: &TimeResponse) -> (f64, f64) {
    let lo = data
        .y
        .iter()
        .chain(&data.x)
        .fold(f64::INFINITY, |a, &v| a.min(v))
        * MM;
    let hi = data
        .y_plus_backlash
        .iter()
        .chain(&data.x)
        .fold(f64::NEG_INFINITY, |a, &v| a.max(v))
        * MM;
    let span = (hi - lo).max(1e-9);
    (lo - 0.06 * span, hi + 0.62 * span)
}

/// Draws the flanks y and y + j and the idler x as lines, each with its legend entry.
fn draw_traces<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Xy>,
    data: &TimeResponse,
) -> Result<(), ChartError> {
    let pts = |v: &[f64]| -> Vec<(f64, f64)> {
        data.t
            .iter()
            .zip(v)
            .map(|(&t, &y)| (t * MS, y * MM))
            .collect()
    };
    for (values, colour, name) in [
        (&data.y, FLANK0, "flank 0: y"),
        (&data.y_plus_backlash, FLANK1, "flank 1: y + j"),
        (&data.x, IDLER, "idler: x"),
    ] {
        chart
            .draw_series(LineSeries::new(pts(values), colour.stroke_width(2)))
            .map_err(backend)?
            .label(name)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 22, y)], colour.stroke_width(2))
            });
    }
    Ok(())
}

/// Draws the impacts, on flank 0 as circles and on flank 1 as triangles, each with its legend
/// entry.
fn draw_impacts<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Xy>,
    data: &TimeResponse,
) -> Result<(), ChartError> {
    let marks = |flank: u8| {
        data.impacts
            .iter()
            .filter(move |m| m.flank == flank)
            .map(|m| (m.t * MS, m.x * MM))
    };
    chart
        .draw_series(marks(0).map(|p| Circle::new(p, 4, IMPACT0.filled())))
        .map_err(backend)?
        .label("impact on flank 0")
        .legend(|(x, y)| Circle::new((x + 11, y), 4, IMPACT0.filled()));
    chart
        .draw_series(marks(1).map(|p| TriangleMarker::new(p, 6, IMPACT1.filled())))
        .map_err(backend)?
        .label("impact on flank 1")
        .legend(|(x, y)| TriangleMarker::new((x + 11, y), 6, IMPACT1.filled()));
    Ok(())
}

/// Samples per period of the SVG chart of [`time_response_svg`].
#[cfg(not(target_arch = "wasm32"))]
pub const SVG_SAMPLES_PER_PERIOD: u32 = 400;

/// Smallest and largest picture side of [`time_response_svg`], px.
#[cfg(not(target_arch = "wasm32"))]
const SVG_SIDE: (u32, u32) = (200, 20_000);

/// The time response of scenario `s` as SVG text, `width` × `height` px: simulates with dense
/// output and draws the first `periods` recorded periods (clamped to the recorded periods),
/// sampled at [`SVG_SAMPLES_PER_PERIOD`] points per period.
///
/// A bad `periods`, `width` or `height` is a [`ParamError`](crate::error::ParamError) naming that
/// argument.
#[cfg(not(target_arch = "wasm32"))]
pub fn time_response_svg(
    s: &Scenario,
    periods: u32,
    width: u32,
    height: u32,
) -> Result<String, crate::Error> {
    use crate::solver::{simulate_with, Options};
    let check_side = |dimension: &'static str, value: u32| {
        if (SVG_SIDE.0..=SVG_SIDE.1).contains(&value) {
            Ok(())
        } else {
            Err(ChartError::Size {
                dimension,
                value,
                min: SVG_SIDE.0,
                max: SVG_SIDE.1,
            })
        }
    };
    check_side("width", width).map_err(core_error)?;
    check_side("height", height).map_err(core_error)?;
    if periods == 0 {
        return Err(core_error(ChartError::Periods {
            periods,
            max: s.run.record_periods,
        }));
    }
    let opts = Options {
        keep_trajectory: true,
        keep_transient: false,
    };
    let sim = simulate_with(s, opts, &mut |_, _| true)?;
    let data = TimeResponse::from_simulation(s, &sim, periods, SVG_SAMPLES_PER_PERIOD)
        .map_err(core_error)?;
    style::svg_of(width, height, |root| draw_time_response(root, &data)).map_err(core_error)
}

/// Maps a chart error onto the crate's error type for [`time_response_svg`]: bad arguments are
/// parameter errors naming the argument; anything else stays a chart error.
#[cfg(not(target_arch = "wasm32"))]
fn core_error(e: ChartError) -> crate::Error {
    use crate::error::ParamError;
    match e {
        ChartError::Periods { periods, max } => ParamError::OutOfRange {
            field: "periods".into(),
            value: f64::from(periods),
            allowed: crate::error::Allowed::whole(1.0, f64::from(max)),
        },
        ChartError::Size {
            dimension,
            value,
            min,
            max,
        } => ParamError::OutOfRange {
            field: dimension.into(),
            value: f64::from(value),
            allowed: crate::error::Allowed::words(format!("from {min} to {max} px"))
                .with_lower(f64::from(min), true, "px")
                .with_upper(f64::from(max), true, "px")
                .whole_number(),
        },
        other => return crate::Error::Chart(other),
    }
    .into()
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::error::Error;
    use crate::scenario::preset;
    use crate::solver::{simulate_with, Options};

    fn table1() -> Scenario {
        Scenario::from_json(preset("table1").expect("table1 preset")).expect("valid preset")
    }

    fn run(s: &Scenario) -> Simulation {
        let opts = Options {
            keep_trajectory: true,
            keep_transient: false,
        };
        simulate_with(s, opts, &mut |_, _| true).expect("table1 runs")
    }

    #[test]
    fn svg_has_traces_markers_and_axis_labels() {
        let svg = time_response_svg(&table1(), 3, 900, 450).expect("svg renders");
        assert!(svg.starts_with("<svg"), "not an SVG document");
        assert!(
            svg.matches("<polyline").count() >= 3,
            "three traces expected"
        );
        let longest = svg
            .split("points=\"")
            .skip(1)
            .filter_map(|rest| rest.split('"').next())
            .map(|pts| pts.split(' ').count())
            .max()
            .unwrap_or(0);
        assert!(longest > 1000, "traces have too few points: {longest}");
        for text in [
            "t (ms)",
            "displacement (mm)",
            "idler: x",
            "flank 0: y",
            "flank 1: y + j",
        ] {
            assert!(svg.contains(text), "missing text {text:?}");
        }
        assert!(svg.contains("<circle"), "no impact markers on flank 0");
    }

    #[test]
    fn samples_stay_inside_the_backlash_and_hit_impacts() {
        let s = table1();
        let sim = run(&s);
        let data = TimeResponse::from_simulation(&s, &sim, 2, 400).expect("data");
        data.check().expect("consistent");
        assert!(data.t.len() > 800);
        let j = s.pair.backlash;
        for i in 0..data.t.len() {
            assert!(data.x[i] >= data.y[i] - 1e-12, "x below flank 0 at {i}");
            assert!(data.x[i] <= data.y[i] + j + 1e-12, "x above flank 1 at {i}");
            assert!((data.y_plus_backlash[i] - data.y[i] - j).abs() < 1e-15);
        }
        let t1 = sim.record_start + 2.0 * s.excitation.period;
        assert!(!data.impacts.is_empty(), "table1 rattles");
        for m in &data.impacts {
            assert!(m.t >= sim.record_start && m.t <= t1);
            assert!(data.t.contains(&m.t), "impact time not sampled");
        }
    }

    #[test]
    fn bad_arguments_name_the_argument() {
        let s = table1();
        let msg = |e: Error| e.to_string();
        let e = time_response_svg(&s, 0, 800, 400).expect_err("0 periods");
        assert!(msg(e).starts_with("periods must be"));
        let e = time_response_svg(&s, 3, 10, 400).expect_err("tiny width");
        assert!(msg(e).starts_with("width must be"));
        let sim = run(&s);
        assert!(matches!(
            TimeResponse::from_simulation(&s, &sim, 3, 1),
            Err(ChartError::Samples { .. })
        ));
        let mut plain = sim.clone();
        plain.trajectory.segments.clear();
        assert_eq!(
            TimeResponse::from_simulation(&s, &plain, 3, 100),
            Err(ChartError::NoTrajectory)
        );
    }

    #[test]
    fn the_frame_holds_every_drawn_point_where_plotters_drew_it() {
        use crate::chart::testing::{check_frame, elements, hex, near, num, points};
        let s = table1();
        let data = TimeResponse::from_simulation(&s, &run(&s), 3, 200).expect("data");
        let (w, h) = (900, 450);
        let mut svg = String::new();
        let frames = {
            let root = plotters_svg::SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
            draw_time_response(&root, &data).expect("draws")
        };
        assert_eq!(frames.len(), 1);
        let f = &frames[0];
        check_frame(f, (w, h));
        assert_eq!(
            (f.x_label.as_str(), f.y_label.as_str()),
            ("t (ms)", "displacement (mm)")
        );
        assert!(svg.contains(&f.x_label) && svg.contains(&f.y_label));
        // The time axis is absolute ms from the run's start: the window starts after the
        // transient, not at 0, and ends `periods` periods later.
        let (t0, t1) = (data.t[0] * 1e3, data.t[data.t.len() - 1] * 1e3);
        assert!(t0 > 0.0, "the recorded window starts after the transient");
        assert!(
            (f.x.0 - t0).abs() < 1e-9 && (f.x.1 - t1).abs() < 1e-9,
            "{f:?}"
        );
        assert!((f.x.1 - f.x.0 - 3.0 * s.excitation.period * 1e3).abs() < 1e-6);
        for k in 0..data.t.len() {
            for v in [data.x[k], data.y[k], data.y_plus_backlash[k]] {
                assert!(f.contains((data.t[k] * 1e3, v * 1e3)), "sample {k} outside");
            }
        }
        // The idler trace: every sample where the frame's mapping puts it.
        let idler = elements(&svg, "polyline")
            .into_iter()
            .find(|e| e.get("stroke") == Some(&hex(IDLER)) && points(e).len() > 100)
            .expect("idler trace");
        let drawn = points(&idler);
        assert_eq!(drawn.len(), data.t.len());
        for (k, &p) in drawn.iter().enumerate() {
            assert!(
                near(f, (data.t[k] * 1e3, data.x[k] * 1e3), p),
                "sample {k} at {p:?}"
            );
        }
        // Impact markers on flank 0 (circles) too.
        let marks: Vec<(f64, f64)> = elements(&svg, "circle")
            .iter()
            .filter(|e| e.get("fill") == Some(&hex(IMPACT0)))
            .map(|e| (num(e, "cx"), num(e, "cy")))
            .collect();
        let flank0: Vec<&ImpactMarker> = data.impacts.iter().filter(|m| m.flank == 0).collect();
        assert!(!flank0.is_empty());
        // The legend adds one marker of its own, outside the data.
        assert_eq!(marks.len(), flank0.len() + 1);
        for m in flank0 {
            assert!(
                marks.iter().any(|&p| near(f, (m.t * 1e3, m.x * 1e3), p)),
                "impact at {} s not drawn where the frame says",
                m.t
            );
        }
    }

    #[test]
    fn inconsistent_data_is_rejected_not_drawn() {
        let mut data = TimeResponse {
            t: vec![0.0, 1.0],
            x: vec![0.0, 0.0],
            y: vec![0.0, 0.0],
            y_plus_backlash: vec![1.0],
            impacts: vec![],
        };
        assert!(matches!(data.check(), Err(ChartError::Data(_))));
        data.y_plus_backlash.push(1.0);
        data.t[1] = 0.0;
        assert!(matches!(data.check(), Err(ChartError::Data(_))));
        data.t[1] = f64::NAN;
        assert!(matches!(data.check(), Err(ChartError::Data(_))));
    }
}
