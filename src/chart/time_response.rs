//! The time-response chart: the idler's displacement x(t) between the two flanks of the driving
//! tooth, y(t) (flank 0) and y(t) + j (flank 1), with every impact marked by flank.
//!
//! The data are sampled from the solver's exact dense output (no interpolation) and every impact
//! time is inserted into the samples, so the drawn trace touches the flank exactly where the
//! idler hits it.

use super::options::{self, ChartOptions, Design};
use super::style::{self, backend, Entry, Layout, PxBox, Swatch, Xy};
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

/// What the time response shows on its vertical axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum View {
    /// The displacements x(t), y(t) and y(t) + j in the fixed frame, mm.
    Absolute,
    /// The relative view: the gap z(t) = x(t) − y(t), between the flanks drawn as the lines
    /// z = 0 and z = j, mm.
    Gap,
}

impl View {
    /// The view's name as the page spells it: `absolute` or `gap`.
    pub fn as_str(self) -> &'static str {
        match self {
            View::Absolute => "absolute",
            View::Gap => "gap",
        }
    }

    /// The view named `absolute` or `gap`.
    pub fn from_name(name: &str) -> Option<View> {
        match name {
            "absolute" => Some(View::Absolute),
            "gap" => Some(View::Gap),
            _ => None,
        }
    }
}

/// The view drawn when none is asked for: [`View::Gap`] where the backlash j is under a tenth
/// of the flank motion's peak-to-peak (max y − min y), since the idler then cannot be seen
/// between the flanks in the fixed frame; else [`View::Absolute`].
pub fn default_view(data: &TimeResponse) -> View {
    let (lo, hi) = data
        .y
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let j = backlash(data);
    if hi > lo && j < 0.1 * (hi - lo) {
        View::Gap
    } else {
        View::Absolute
    }
}

/// The backlash of the data, m: the mean of y + j − y over the samples.
fn backlash(data: &TimeResponse) -> f64 {
    let n = data.y.len().max(1) as f64;
    data.y_plus_backlash
        .iter()
        .zip(&data.y)
        .map(|(a, b)| a - b)
        .sum::<f64>()
        / n
}

/// What [`draw_time_response_with`] drew: the plotting frames and the view.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeResponseDrawn {
    /// The plotting frames (one).
    pub frames: Vec<PlotFrame>,
    /// The view drawn.
    pub view: View,
}

/// Draws the time response on `area` in the view [`default_view`] picks, without options: see
/// [`draw_time_response_with`].
pub fn draw_time_response<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &TimeResponse,
) -> Result<Vec<PlotFrame>, ChartError> {
    draw_time_response_with(area, data, None, None, &ChartOptions::default()).map(|d| d.frames)
}

/// Draws the time response on `area`: time in ms on the horizontal axis, displacements in mm on
/// the vertical one, impacts on flank 0 as circles and on flank 1 as triangles, and a legend
/// under the plot (never over the data; in the emptiest corner of the plot when the picture is
/// too low for it). With `b`, design B is drawn over design A in its own colour, dashed lines
/// and square impact marks, with a legend naming `opts.labels`, and the axes span both.
/// `view` (default [`default_view`] of `a`, or of `b` where that asks for the gap) chooses the
/// fixed-frame displacements or the gap; `opts.range` zooms (data outside clipped) and
/// `opts.caption` is written under the chart.
///
/// Returns one [`PlotFrame`], in pixels of `area`, and the view drawn:
/// - `x`: time in **ms from the start of the run** (t = 0 where the simulation starts, transient
///   included), i.e. [`TimeResponse::t`] × 1000, not from the window's start: the axis runs from
///   the first to the last sample (of either design), `x = (t[0] · 1000, t[last] · 1000)`,
///   without padding (on the page `t[0]` is the series' `recordStart`);
/// - `y`: in [`View::Absolute`] displacement in **mm** in the fixed frame of x(t) and y(t) (the
///   same values as [`TimeResponse::x`], `y`, `y_plus_backlash` × 1000); in [`View::Gap`] the gap
///   z = x − y in **mm**, flanks at 0 and j; from 6 % of the traces' span under the lowest value
///   to 6 % over the highest.
///
/// Either range is the window's part instead where `opts.range` gives it.
pub fn draw_time_response_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    a: &TimeResponse,
    b: Option<&TimeResponse>,
    view: Option<View>,
    opts: &ChartOptions,
) -> Result<TimeResponseDrawn, ChartError> {
    a.check()?;
    if let Some(b) = b {
        b.check().map_err(|e| match e {
            ChartError::Data(m) => ChartError::Data(format!("b: {m}")),
            e => e,
        })?;
    }
    opts.range.check()?;
    let view = view.unwrap_or_else(|| {
        let any_gap = std::iter::once(a)
            .chain(b)
            .any(|d| default_view(d) == View::Gap);
        if any_gap {
            View::Gap
        } else {
            View::Absolute
        }
    });
    let designs: Vec<Traces> = std::iter::once(a)
        .chain(b)
        .map(|d| Traces::of(d, view))
        .collect();
    let t0 = designs.iter().map(|d| d.t.0).fold(f64::INFINITY, f64::min);
    let t1 = designs
        .iter()
        .map(|d| d.t.1)
        .fold(f64::NEG_INFINITY, f64::max);
    let y = style::padded(
        designs
            .iter()
            .flat_map(|d| d.lines.iter().flatten().map(|p| p.1)),
        0.06,
    );
    let ((x0, x1), (y0, y1)) = opts.range.apply((t0, t1), y);

    area.fill(&WHITE).map_err(backend)?;
    let area = options::captioned(area, opts.caption.as_deref())?;
    let (w, h) = area.dim_in_pixel();
    let layout = if w < 480 || h < 320 { COMPACT } else { LAYOUT };
    let entries = legend_entries(&designs, opts, b.is_some(), w < 480);
    let legend_w = f64::from(w) - 2.0 * f64::from(layout.margin);
    let (_, (_, legend_h)) = style::legend_layout(&entries, legend_w);
    let below = legend_h + 4.0 <= f64::from(h) / 3.0;
    let (plot_area, legend_area) = if below {
        let (p, l) = area.split_vertically(h - (legend_h + 4.0) as u32);
        (p, Some(l))
    } else {
        (area.clone(), None)
    };
    let caption = if w < 420 {
        "Time response"
    } else {
        "Time response: idler between the driver's flanks"
    };
    let mut chart = layout.build(&plot_area, caption, x0..x1, y0..y1)?;
    let x_desc = "t (ms)";
    let y_desc = match view {
        View::Absolute => "displacement (mm)",
        View::Gap => "gap z = x − y (mm)",
    };
    let frame = PlotFrame::of(&area, &chart, x_desc, y_desc);
    style::short_axes(&mut chart, x_desc, y_desc, (11, 11))?;
    let window = ((x0, x1), (y0, y1));
    for (k, d) in designs.iter().enumerate() {
        draw_design(&mut chart, d, k, b.is_some(), window)?;
    }
    match legend_area {
        Some(l) => {
            let left = f64::from(layout.margin);
            style::draw_legend(&l, &entries, (left, 0.0), legend_w)?;
        }
        None => {
            let (_, size) = style::legend_layout(&entries, 0.45 * f64::from(w));
            let plot = PxBox::at((frame.left, frame.top), (frame.width, frame.height));
            let pixels: Vec<(f64, f64)> = designs
                .iter()
                .flat_map(|d| d.lines.iter().flatten().chain(&d.marks.0).chain(&d.marks.1))
                .filter(|p| options::inside(**p, (x0, x1), (y0, y1)))
                .map(|&p| frame.to_pixel(p))
                .collect();
            let (corner, _) = style::emptiest_corner(plot, size, &pixels);
            style::draw_legend(&area, &entries, (corner.x0, corner.y0), 0.45 * f64::from(w))?;
        }
    }
    Ok(TimeResponseDrawn {
        frames: vec![frame],
        view,
    })
}

/// Points in display units.
type Points = Vec<(f64, f64)>;

/// One design's lines and impact marks in display units (ms, mm) of a view: `lines` are flank
/// 0, flank 1 and the idler; `marks` the impacts on flank 0 and on flank 1.
struct Traces {
    t: (f64, f64),
    lines: [Vec<(f64, f64)>; 3],
    marks: (Points, Points),
    view: View,
}

impl Traces {
    fn of(d: &TimeResponse, view: View) -> Self {
        let t: Vec<f64> = d.t.iter().map(|t| t * MS).collect();
        let line = |f: &dyn Fn(usize) -> f64| -> Vec<(f64, f64)> {
            (0..t.len()).map(|i| (t[i], f(i) * MM)).collect()
        };
        let j = backlash(d);
        let lines = match view {
            View::Absolute => [
                line(&|i| d.y[i]),
                line(&|i| d.y_plus_backlash[i]),
                line(&|i| d.x[i]),
            ],
            View::Gap => [
                line(&|_| 0.0),
                line(&|i| d.y_plus_backlash[i] - d.y[i]),
                line(&|i| d.x[i] - d.y[i]),
            ],
        };
        let mark = |m: &ImpactMarker| match view {
            View::Absolute => (m.t * MS, m.x * MM),
            // On the flank it hit: z = 0 or z = j exactly.
            View::Gap => (m.t * MS, if m.flank == 0 { 0.0 } else { j * MM }),
        };
        let marks = (
            d.impacts
                .iter()
                .filter(|m| m.flank == 0)
                .map(mark)
                .collect(),
            d.impacts
                .iter()
                .filter(|m| m.flank == 1)
                .map(mark)
                .collect(),
        );
        Traces {
            t: (t[0], t[t.len() - 1]),
            lines,
            marks,
            view,
        }
    }
}

/// The legend: with B, idler, flanks and impacts of each design named by its label; without,
/// each trace and impact kind. A `narrow` legend is abbreviated: each design's idler only, or
/// the flanks, the idler and the impacts.
fn legend_entries(
    designs: &[Traces],
    opts: &ChartOptions,
    compare: bool,
    narrow: bool,
) -> Vec<Entry> {
    let e = |swatch, label: &str| Entry {
        swatch,
        label: label.to_string(),
    };
    let gap = designs.first().map(|d| d.view) == Some(View::Gap);
    if narrow && compare {
        return (opts.labels.iter().enumerate().take(designs.len()))
            .map(|(k, label)| {
                let d = Design::of(k);
                e(Swatch::Line(d.colour, d.dashed), label)
            })
            .collect();
    }
    if narrow {
        return vec![
            e(Swatch::Line(FLANK0, false), "flanks"),
            e(
                Swatch::Line(IDLER, false),
                if gap { "gap z" } else { "idler" },
            ),
            e(Swatch::Circle(IMPACT0), "impacts"),
        ];
    }
    if !compare {
        return vec![
            e(
                Swatch::Line(FLANK0, false),
                if gap { "flank 0: z = 0" } else { "flank 0: y" },
            ),
            e(
                Swatch::Line(FLANK1, false),
                if gap {
                    "flank 1: z = j"
                } else {
                    "flank 1: y + j"
                },
            ),
            e(
                Swatch::Line(IDLER, false),
                if gap { "gap z = x − y" } else { "idler: x" },
            ),
            e(Swatch::Circle(IMPACT0), "impact on flank 0"),
            e(Swatch::Triangle(IMPACT1), "impact on flank 1"),
        ];
    }
    let mut out = Vec::new();
    for (k, label) in opts.labels.iter().enumerate().take(designs.len()) {
        let d = Design::of(k);
        let mark = if d.square {
            Swatch::Square(d.colour)
        } else {
            Swatch::Circle(d.colour)
        };
        out.push(e(
            Swatch::Line(d.colour, d.dashed),
            &format!("{label}: idler"),
        ));
        out.push(e(
            Swatch::Line(FLANK1, d.dashed),
            &format!("{label}: flanks"),
        ));
        out.push(e(mark, &format!("{label}: impacts")));
    }
    out
}

/// Draws one design's lines, clipped to `window`, and its impact marks inside it. Without a
/// comparison the lines are in the trace colours; with one, design `k`'s idler is in its
/// [`Design`] colour, its flanks grey, dashed for B, and its marks its design's shape.
fn draw_design<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Xy>,
    d: &Traces,
    k: usize,
    compare: bool,
    (wx, wy): ((f64, f64), (f64, f64)),
) -> Result<(), ChartError> {
    let design = Design::of(k);
    let colours = if compare {
        [FLANK0, FLANK1, design.colour]
    } else {
        [FLANK0, FLANK1, IDLER]
    };
    for (line, colour) in d.lines.iter().zip(colours) {
        for part in options::clip_polyline(line, wx, wy) {
            let s = colour.stroke_width(2);
            if compare && design.dashed {
                chart
                    .draw_series(DashedLineSeries::new(part, 7, 4, s))
                    .map_err(backend)?;
            } else {
                chart
                    .draw_series(LineSeries::new(part, s))
                    .map_err(backend)?;
            }
        }
    }
    let inside = |p: &&(f64, f64)| options::inside(**p, wx, wy);
    let (m0, m1) = (&d.marks.0, &d.marks.1);
    if compare {
        let c = design.colour.filled();
        let all = m0.iter().chain(m1).filter(inside);
        if design.square {
            chart
                .draw_series(all.map(|&(x, y)| {
                    EmptyElement::at((x, y)) + Rectangle::new([(-4, -4), (4, 4)], c)
                }))
                .map_err(backend)?;
        } else {
            chart
                .draw_series(all.map(|&p| Circle::new(p, 4, c)))
                .map_err(backend)?;
        }
        return Ok(());
    }
    chart
        .draw_series(
            m0.iter()
                .filter(inside)
                .map(|&p| Circle::new(p, 4, IMPACT0.filled())),
        )
        .map_err(backend)?;
    chart
        .draw_series(
            m1.iter()
                .filter(inside)
                .map(|&p| TriangleMarker::new(p, 6, IMPACT1.filled())),
        )
        .map_err(backend)?;
    Ok(())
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

/// The layout of a small picture (under 480 px wide or 320 px high), px.
const COMPACT: Layout = Layout {
    caption_px: 14,
    margin: 8,
    x_label_px: 36,
    y_label_px: 52,
};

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
    use crate::chart::options::{DESIGN_A, DESIGN_B};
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

    /// Draws `a` (and `b`) with `view` and `opts` on a `w` × `h` SVG: the text and what was drawn.
    fn drawn(
        a: &TimeResponse,
        b: Option<&TimeResponse>,
        view: Option<View>,
        opts: &ChartOptions,
        (w, h): (u32, u32),
    ) -> (String, TimeResponseDrawn) {
        let mut svg = String::new();
        let d = {
            let root = plotters_svg::SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
            draw_time_response_with(&root, a, b, view, opts).expect("draws")
        };
        (svg, d)
    }

    /// Every polyline point of `svg` in the colour `c`, but the legend's swatches (a level
    /// line 22 px long).
    fn line_points(svg: &str, c: RGBColor) -> Vec<(f64, f64)> {
        use crate::chart::testing::{elements, hex, points};
        elements(svg, "polyline")
            .iter()
            .filter(|e| e.get("stroke") == Some(&hex(c)))
            .map(points)
            .filter(|p| !(p.len() == 2 && p[0].1 == p[1].1 && (p[1].0 - p[0].0) == 22.0))
            .flatten()
            .collect()
    }

    #[test]
    fn a_zoom_window_sets_the_axes_and_clips_every_line_to_it() {
        let s = table1();
        let data = TimeResponse::from_simulation(&s, &run(&s), 3, 200).expect("data");
        let (t0, t1) = (data.t[0] * 1e3, data.t[data.t.len() - 1] * 1e3);
        let x = (t0 + 0.25 * (t1 - t0), t0 + 0.5 * (t1 - t0));
        let opts = ChartOptions {
            range: crate::chart::Window {
                x: Some(x),
                y: Some((-0.1, 0.1)),
            },
            ..ChartOptions::default()
        };
        let (svg, d) = drawn(&data, None, Some(View::Absolute), &opts, (700, 400));
        let f = &d.frames[0];
        assert_eq!((f.x, f.y), (x, (-0.1, 0.1)));
        let pts = line_points(&svg, IDLER);
        assert!(!pts.is_empty(), "the idler is drawn in the window");
        for p in pts {
            let (tx, ty) = f.to_data(p);
            assert!(
                (x.0 - 0.02..=x.1 + 0.02).contains(&tx) && (-0.101..=0.101).contains(&ty),
                "idler point {p:?} = ({tx}, {ty}) outside the window"
            );
        }
    }

    /// Table 1 with another backlash, as design B.
    fn with_backlash(j: f64) -> (Scenario, TimeResponse) {
        let mut s = table1();
        s.pair.backlash = j;
        let data = TimeResponse::from_simulation(&s, &run(&s), 2, 200).expect("data");
        (s, data)
    }

    #[test]
    fn design_b_is_drawn_dashed_in_its_colour_with_both_labels_and_axes_spanning_both() {
        let s = table1();
        let a = TimeResponse::from_simulation(&s, &run(&s), 2, 200).expect("data");
        let (_, b) = with_backlash(3.0 * s.pair.backlash);
        let opts = ChartOptions {
            labels: ["before".into(), "after".into()],
            ..ChartOptions::default()
        };
        let (svg, d) = drawn(&a, Some(&b), Some(View::Absolute), &opts, (800, 450));
        for text in [
            "before: idler",
            "after: idler",
            "before: impacts",
            "after: impacts",
        ] {
            assert!(svg.contains(text), "legend lacks {text:?}");
        }
        // A solid in Okabe–Ito blue, B dashed (many short pieces) in vermillion.
        let solid = line_points(&svg, DESIGN_A.colour);
        let dashed = line_points(&svg, DESIGN_B.colour);
        assert!(solid.len() >= a.t.len(), "A drawn as one solid line");
        assert!(!dashed.is_empty(), "B drawn");
        assert!(svg.contains("<rect"), "B's impacts are squares");
        // The axes span both designs: B's wider flank 1 fits.
        let f = &d.frames[0];
        for k in 0..b.t.len() {
            assert!(f.contains((b.t[k] * 1e3, b.y_plus_backlash[k] * 1e3)));
            assert!(f.contains((
                a.t[k.min(a.t.len() - 1)] * 1e3,
                a.y[k.min(a.t.len() - 1)] * 1e3
            )));
        }
    }

    #[test]
    fn small_backlash_defaults_to_the_gap_view_with_flanks_at_zero_and_j() {
        let s = table1();
        let a = TimeResponse::from_simulation(&s, &run(&s), 2, 200).expect("data");
        let ptp = a.y.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
            - a.y.iter().cloned().fold(f64::INFINITY, f64::min);
        // A backlash a twentieth of the flank motion: under the tenth of the rule.
        let (small_s, small) = with_backlash(0.05 * ptp);
        assert_eq!(default_view(&small), View::Gap);
        let big = small_s.pair.backlash * 40.0;
        let (_, large) = with_backlash(big);
        assert_eq!(default_view(&large), View::Absolute);
        let (svg, d) = drawn(&small, None, None, &ChartOptions::default(), (800, 450));
        assert_eq!(d.view, View::Gap);
        let f = &d.frames[0];
        assert_eq!(f.y_label, "gap z = x − y (mm)");
        let j_mm = small_s.pair.backlash * 1e3;
        // The gap stays between the flank lines 0 and j, and the frame holds both.
        assert!(f.y.0 < 0.0 && f.y.1 > j_mm);
        for p in line_points(&svg, IDLER) {
            let z = f.to_data(p).1;
            let px = f.height / (f.y.1 - f.y.0);
            assert!(
                z >= -1.5 / px && z <= j_mm + 1.5 / px,
                "gap {z} mm outside [0, {j_mm}]"
            );
        }
        for p in line_points(&svg, FLANK1) {
            assert!((f.to_data(p).1 - j_mm).abs() * f.height / (f.y.1 - f.y.0) <= 1.01);
        }
    }

    /// The box of the legend: the `<rect>` with the legend's border colour.
    fn legend_box(svg: &str) -> PxBox {
        use crate::chart::testing::{elements, num};
        let r = elements(svg, "rect")
            .into_iter()
            .find(|e| e.get("stroke").map(String::as_str) == Some("#BEBEBE"))
            .expect("legend box");
        let (x, y) = (num(&r, "x"), num(&r, "y"));
        PxBox::at((x, y), (num(&r, "width"), num(&r, "height")))
    }

    #[test]
    fn the_legend_covers_no_data_point_at_any_size() {
        let s = table1();
        let a = TimeResponse::from_simulation(&s, &run(&s), 4, 100).expect("data");
        let (_, b) = with_backlash(2.0 * s.pair.backlash);
        for (w, h) in [(900, 450), (480, 300), (330, 220), (320, 200), (240, 160)] {
            for b in [None, Some(&b)] {
                let (svg, d) = drawn(&a, b, None, &ChartOptions::default(), (w, h));
                let f = &d.frames[0];
                crate::chart::testing::check_frame(f, (w, h));
                crate::chart::testing::check_titles_fit(&svg, w);
                let legend = legend_box(&svg);
                // Every sample of every trace of both designs, where the frame puts it.
                let lines: Vec<(f64, f64)> = std::iter::once(&a)
                    .chain(b)
                    .flat_map(|d| {
                        (0..d.t.len()).flat_map(move |k| {
                            let t = d.t[k] * 1e3;
                            let (x, y, y1) = (d.x[k], d.y[k], d.y_plus_backlash[k]);
                            match default_view(d) {
                                View::Absolute => [(t, x), (t, y), (t, y1)],
                                View::Gap => [(t, x - y), (t, 0.0), (t, y1 - y)],
                            }
                            .map(|(t, v)| (t, v * 1e3))
                        })
                    })
                    .map(|p| f.to_pixel(p))
                    .collect();
                assert!(d.view == View::Absolute);
                for p in lines {
                    assert!(
                        !legend.contains(p),
                        "{w}×{h}: legend {legend:?} covers {p:?}"
                    );
                }
            }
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
