//! The bifurcation diagram (paper Figs. 4, 5, 8, 9, 12, 13): the swept parameter in display units
//! across, every recorded impact's intensity I (N·s) or displacement X (mm) up; forward and
//! backward branches overlaid in blue and orange, or the points coloured by motion class, with a
//! legend. Each impact is a small square, drawn once per pixel (periodic orbits repeat theirs).
//!
//! The data deserialise from the `SweepResult` JSON (`branches[].points[]` with `value`,
//! `intensity`, `x` and `motion.class`), so the page can pass the points its workers computed,
//! in any order and before the sweep is complete.
//!
//! Continued branches of periodic orbits (a continuation result, in `continuation`) are drawn
//! over the points: one line per impact index of the orbit, as long as its impact count stays
//! the same, solid where the orbit is stable and dashed where it is not, each bifurcation marked
//! (a shape and colour per kind) and labelled with its kind and value.

use super::options::ChartOptions;
use super::overlay::{self, Continued, ContinuedPoint};
use super::style::{self, backend, label, padded, Layout, INK};
use super::{ChartError, PlotFrame};
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::{Deserialize, Serialize};

/// How a swept parameter is shown: a label in words, the display unit and the factor from SI to
/// it (`backlash j`, `mm`, 1000).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AxisDisplay {
    /// Name in words with its symbol.
    pub label: String,
    /// Display unit (`–` when dimensionless).
    pub unit: &'static str,
    /// Display value = SI value × scale.
    pub scale: f64,
}

impl AxisDisplay {
    /// `label (unit)`.
    pub fn axis_title(&self) -> String {
        format!("{} ({})", self.label, self.unit)
    }
}

/// The display convention of a scenario path (`pair.backlash`, `excitation.harmonics[0].phase`).
pub fn axis_display(path: &str) -> AxisDisplay {
    let d = |label: &str, unit, scale| AxisDisplay {
        label: label.into(),
        unit,
        scale,
    };
    let harmonic = path
        .strip_prefix("excitation.harmonics[")
        .and_then(|r| r.split_once("]."))
        .and_then(|(k, what)| Some((k.parse::<usize>().ok()?, what)));
    match (path, harmonic) {
        ("pair.backlash", _) => d("backlash j", "mm", 1e3),
        ("pair.mass", _) => d("idler mass m", "kg", 1.0),
        ("pair.drag_force", _) => d("drag force F", "N", 1.0),
        ("pair.restitution", _) => d("restitution r", "–", 1.0),
        ("pair.driver_radius", _) => d("driver radius R_d", "mm", 1e3),
        ("excitation.period", _) => d("base period T", "ms", 1e3),
        (_, Some((k, "amplitude"))) => {
            d(&format!("amplitude H of harmonic {}", k + 1), "rad/s", 1.0)
        }
        (_, Some((k, "phase"))) => d(&format!("phase of harmonic {}", k + 1), "rad", 1.0),
        _ => d(path, "SI", 1.0),
    }
}

/// The motion of a point, as the chart needs it (other fields are ignored).
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct PointMotion {
    /// `no_impact`, `periodic_sticking`, `periodic`, `chaotic` or `aperiodic`.
    pub class: String,
}

/// One value of the sweep.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct BifurcationPoint {
    /// Parameter value, SI.
    pub value: f64,
    /// Impact intensities, N·s.
    pub intensity: Vec<f64>,
    /// Idler displacements at the impacts, m.
    pub x: Vec<f64>,
    /// Motion type.
    pub motion: PointMotion,
    /// Impacts recorded at this value when `intensity` and `x` hold each distinct (I, X) pair
    /// only once (a periodic orbit repeats its impacts exactly: the picture is the same), for the
    /// legend's count; `None`: every impact is listed.
    #[serde(default)]
    pub recorded: Option<usize>,
}

/// One direction.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct BifurcationBranch {
    /// `forward` or `backward`.
    pub direction: String,
    /// The points computed so far, any order.
    pub points: Vec<BifurcationPoint>,
}

/// The chart's data.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct BifurcationData {
    /// Scenario path of the swept parameter.
    pub parameter: String,
    /// First and last value of the sweep, SI (fixes the axis while points arrive); when absent,
    /// the range of the points.
    #[serde(default)]
    pub from: Option<f64>,
    /// See `from`.
    #[serde(default)]
    pub to: Option<f64>,
    /// The branches.
    pub branches: Vec<BifurcationBranch>,
    /// Continued branches of periodic orbits drawn over the points (a continuation result over
    /// the same parameter), if any.
    #[serde(default)]
    pub continuation: Option<Continued>,
}

/// What goes up the vertical axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Impact intensity I, N·s.
    Intensity,
    /// Idler displacement X at the impacts, mm.
    Displacement,
}

/// How points are coloured.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Colouring {
    /// By branch: forward blue, backward orange.
    Branch,
    /// By motion class.
    Motion,
}

impl Quantity {
    /// Parses `intensity` or `displacement`.
    pub fn parse(s: &str) -> Result<Self, ChartError> {
        match s {
            "intensity" => Ok(Quantity::Intensity),
            "displacement" => Ok(Quantity::Displacement),
            o => Err(ChartError::Data(format!(
                "quantity must be `intensity` or `displacement` (got `{o}`)"
            ))),
        }
    }

    /// The vertical axis's description with its unit.
    fn axis_title(self) -> &'static str {
        match self {
            Quantity::Intensity => "impact intensity I (N·s)",
            Quantity::Displacement => "idler displacement at impact X (mm)",
        }
    }

    /// The point's impact values in the vertical axis's unit (N·s or mm).
    fn values(self, p: &BifurcationPoint) -> Vec<f64> {
        match self {
            Quantity::Intensity => p.intensity.clone(),
            Quantity::Displacement => p.x.iter().map(|v| v * 1e3).collect(),
        }
    }

    /// A continued orbit's impact values in the vertical axis's unit (N·s or mm).
    fn orbit_values(self, p: &ContinuedPoint) -> Vec<f64> {
        match self {
            Quantity::Intensity => p.intensities.clone(),
            Quantity::Displacement => p.x.iter().map(|v| v * 1e3).collect(),
        }
    }
}

impl Colouring {
    /// Parses `branch` or `motion`.
    pub fn parse(s: &str) -> Result<Self, ChartError> {
        match s {
            "branch" => Ok(Colouring::Branch),
            "motion" => Ok(Colouring::Motion),
            o => Err(ChartError::Data(format!(
                "colouring must be `branch` or `motion` (got `{o}`)"
            ))),
        }
    }
}

/// Forward-branch colour.
pub const FORWARD: RGBColor = RGBColor(31, 94, 168);
/// Backward-branch colour.
pub const BACKWARD: RGBColor = RGBColor(230, 120, 0);

/// The motion classes, their colours and their words.
pub const CLASSES: [(&str, RGBColor, &str); 5] = [
    ("periodic", RGBColor(31, 94, 168), "periodic"),
    (
        "periodic_sticking",
        RGBColor(44, 160, 44),
        "periodic, sticking (superstable)",
    ),
    ("chaotic", RGBColor(200, 40, 40), "chaotic (λ > 0)"),
    ("aperiodic", RGBColor(148, 103, 189), "not periodic, λ ≤ 0"),
    ("no_impact", RGBColor(150, 150, 150), "no impact"),
];

fn class_colour(class: &str) -> RGBColor {
    CLASSES
        .iter()
        .find(|c| c.0 == class)
        .map_or(RGBColor(0, 0, 0), |c| c.1)
}

/// The bifurcation points' marker side, px, from a dense sweep's to a sparse one's
/// ([`style::marker_side`] of the distinct pixels marked).
pub(crate) const MARKER_SIDES: (i32, i32) = (1, 3);

/// Draws the diagram.
///
/// Returns one [`PlotFrame`], in pixels of `area`:
/// - `x`: the swept parameter in its **display unit** ([`axis_display`] of `data.parameter`:
///   display value = SI value × `scale`, e.g. backlash in mm, period in ms), absolute values,
///   from `from` to `to` (or the points' range when either is absent) widened by 2 % of the span
///   on each side;
/// - `y`: impact intensity I in **N·s** ([`Quantity::Intensity`]) or idler displacement at the
///   impact X in **mm** in the fixed frame ([`Quantity::Displacement`], `x` × 1000), the points'
///   range widened by 5 % below and 5 % + 16 % of the span above (legend room).
///
/// A point of value `v` (SI) and impact value `i` is drawn at `(v · scale, i)` in these units;
/// so are the continued orbits' impacts (`intensities`, or `x` × 1000), and each bifurcation's
/// marker sits on its branch at `(value · scale, y)` with `y` interpolated between the branch
/// points around it (one marker per impact of the orbit there). The ranges include them.
pub fn draw_bifurcation<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &BifurcationData,
    quantity: Quantity,
    colouring: Colouring,
) -> Result<Vec<PlotFrame>, ChartError> {
    draw_bifurcation_with(area, data, quantity, colouring, &ChartOptions::default())
}

/// [`draw_bifurcation`] with the chart options: `opts.range` zooms the first plot (display units of its
/// frame), `opts.caption` is written under the chart.
pub fn draw_bifurcation_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &BifurcationData,
    quantity: Quantity,
    colouring: Colouring,
    opts: &ChartOptions,
) -> Result<Vec<PlotFrame>, ChartError> {
    let area = &super::options::prepare(area, opts)?;
    check_branches(data)?;
    if let Some(c) = &data.continuation {
        c.check()?;
    }
    let axis = axis_display(&data.parameter);
    let (x, y) = ranges(data, &axis, quantity);
    area.fill(&WHITE).map_err(backend)?;
    let what = match quantity {
        Quantity::Intensity => "impact intensity",
        Quantity::Displacement => "impact displacement",
    };
    let caption = format!("Bifurcation diagram: {what} against {}", axis.label);
    let mut chart =
        Layout::analysis(18, 76).build_in(area, caption, x.0..x.1, y.0..y.1, &opts.range)?;
    let (x_desc, y_desc) = (axis.axis_title(), quantity.axis_title());
    let frame = PlotFrame::of(area, &chart, x_desc.as_str(), y_desc);
    style::short_axes(&mut chart, &x_desc, y_desc, (10, 8))?;
    if y.0 < 0.0 && y.1 > 0.0 {
        chart
            .draw_series([PathElement::new(
                vec![(x.0, 0.0), (x.1, 0.0)],
                RGBColor(170, 170, 170),
            )])
            .map_err(backend)?;
    }
    let marks = data.branches.iter().flat_map(|br| {
        let branch_colour = if br.direction == "forward" {
            FORWARD
        } else {
            BACKWARD
        };
        br.points.iter().flat_map(move |p| {
            let colour = match colouring {
                Colouring::Branch => branch_colour,
                Colouring::Motion => class_colour(&p.motion.class),
            };
            let v = p.value * axis.scale;
            quantity
                .values(p)
                .into_iter()
                .map(move |i| ((v, i), colour))
        })
    });
    style::scatter(area, &chart, marks, MARKER_SIDES, true)?;
    if let Some(c) = &data.continuation {
        draw_continued(area, &chart, c, axis.scale, quantity)?;
    }
    draw_legend(
        area,
        style::pixel(area, &chart, (x.0, y.1)),
        data,
        colouring,
    )?;
    Ok(vec![frame])
}

/// Checks the branches' directions and that every point has a finite value and as many
/// displacements as intensities.
fn check_branches(data: &BifurcationData) -> Result<(), ChartError> {
    for (b, br) in data.branches.iter().enumerate() {
        if br.direction != "forward" && br.direction != "backward" {
            return Err(ChartError::Data(format!(
                "branches[{b}].direction must be `forward` or `backward`"
            )));
        }
        for (i, p) in br.points.iter().enumerate() {
            if !p.value.is_finite() || p.intensity.len() != p.x.len() {
                return Err(ChartError::Data(format!(
                    "branches[{b}].points[{i}]: value must be finite and intensity and x of equal lengths"
                )));
            }
        }
    }
    Ok(())
}

/// The axes' ranges in display units, `(x0, x1)` and `(y0, y1)` (see [`draw_bifurcation`]).
fn ranges(
    data: &BifurcationData,
    axis: &AxisDisplay,
    quantity: Quantity,
) -> ((f64, f64), (f64, f64)) {
    let points = || data.branches.iter().flat_map(|b| b.points.iter());
    let orbits = || {
        data.continuation
            .iter()
            .flat_map(|c| c.branches.iter().flat_map(|b| b.points.iter()))
    };
    let x = match (data.from, data.to) {
        (Some(a), Some(b)) if a.is_finite() && b.is_finite() => {
            padded([a * axis.scale, b * axis.scale], 0.02)
        }
        _ => padded(
            points()
                .map(|p| p.value)
                .chain(orbits().map(|p| p.value))
                .map(|v| v * axis.scale),
            0.02,
        ),
    };
    let ys = points()
        .flat_map(|p| quantity.values(p))
        .chain(orbits().flat_map(|p| quantity.orbit_values(p)));
    let (y0, y1) = padded(ys, 0.05);
    // Legend room: one more row of legend with continued branches.
    let room = if data.continuation.is_some() {
        0.3
    } else {
        0.16
    };
    (x, (y0, y1 + room * (y1 - y0)))
}

/// The continued branches over the diagram: lines, then each bifurcation's markers and label.
fn draw_continued<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &ChartContext<'_, DB, style::Xy>,
    c: &Continued,
    scale: f64,
    quantity: Quantity,
) -> Result<(), ChartError> {
    let values = |p: &ContinuedPoint| quantity.orbit_values(p);
    overlay::draw_lines(area, chart, c, scale, &values)?;
    let (xr, yr) = (chart.x_range(), chart.y_range());
    // Labels that would overlap one already written are left out (the markers stay; the page
    // lists every bifurcation with its value).
    let mut written: Vec<(i32, i32, i32)> = Vec::new();
    for b in &c.bifurcations {
        let x = b.value * scale;
        let ys: Vec<f64> = overlay::bifurcation_ys(c, b, &values)
            .into_iter()
            .filter(|y| x >= xr.start && x <= xr.end && *y >= yr.start && *y <= yr.end)
            .collect();
        for &y in &ys {
            overlay::marker(area, &b.kind, style::pixel(area, chart, (x, y)), 5)?;
        }
        if let Some(top) = ys.iter().copied().reduce(f64::max) {
            let (px, py) = style::pixel(area, chart, (x, top));
            let text = overlay::bifurcation_label(b, scale);
            let (lx, ly, w) = (px + 8, py - 10, 7 * text.chars().count() as i32);
            let clear = written
                .iter()
                .all(|&(x0, y0, w0)| lx >= x0 + w0 || lx + w <= x0 || (ly - y0).abs() >= 14);
            if clear {
                label(area, &text, (lx, ly), 12, INK)?;
                written.push((lx, ly, w));
            }
        }
    }
    Ok(())
}

/// The legend, from `(lx, ly)` (the plot's top-left corner, pixels of `area`): a swatch per
/// branch or motion class in a row, and under it the number of values and impacts.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (lx, ly): (i32, i32),
    data: &BifurcationData,
    colouring: Colouring,
) -> Result<(), ChartError> {
    let entries: Vec<(RGBColor, String)> = match colouring {
        Colouring::Branch => data
            .branches
            .iter()
            .map(|b| {
                if b.direction == "forward" {
                    (FORWARD, "forward (increasing)".to_string())
                } else {
                    (BACKWARD, "backward (decreasing)".to_string())
                }
            })
            .collect(),
        Colouring::Motion => CLASSES.iter().map(|c| (c.1, c.2.to_string())).collect(),
    };
    // The entries in a row, wrapped to a new row (18 px lower) where one would run past the
    // picture's right edge (8 px in); the lines under them move down with it.
    let right = area.dim_in_pixel().0 as i32 - 8;
    let (mut x, mut y) = (lx + 10, ly + 12);
    for (colour, text) in &entries {
        let end = x + 13 + style::text_width(text, 13).ceil() as i32;
        if x > lx + 10 && end > right {
            (x, y) = (lx + 10, y + 18);
        }
        style::filled_box(area, (x, y - 4), (x + 8, y + 4), *colour)?;
        label(area, text, (x + 13, y), 13, INK)?;
        x += 24 + 7 * text.chars().count() as i32;
    }
    let ly = y - 12;
    let points = || data.branches.iter().flat_map(|b| b.points.iter());
    let impacts: usize = points()
        .map(|p| p.recorded.unwrap_or(p.intensity.len()))
        .sum();
    let values: usize = points().count();
    let mut counts = format!("{values} values, {impacts} recorded impacts");
    if let Some(c) = &data.continuation {
        continued_legend(area, (lx + 10, ly + 30), c)?;
        let orbits: usize = c.branches.iter().map(|b| b.points.len()).sum();
        counts.push_str(&format!(
            "; {} continued branches, {orbits} orbits, {} bifurcations",
            c.branches.len(),
            c.bifurcations.len()
        ));
        return label(
            area,
            &counts,
            (lx + 10, ly + 48),
            12,
            RGBColor(95, 107, 122),
        );
    }
    label(
        area,
        &counts,
        (lx + 10, ly + 30),
        12,
        RGBColor(95, 107, 122),
    )
}

/// The legend row of the continued branches from `(x, y)`: the two line styles, then a marker
/// per bifurcation kind found.
fn continued_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (mut x, y): (i32, i32),
    c: &Continued,
) -> Result<(), ChartError> {
    for (stable, text) in [(true, "stable orbit"), (false, "unstable orbit")] {
        overlay::segment(area, (x, y), (x + 22, y), stable)?;
        label(area, text, (x + 27, y), 13, INK)?;
        x += 40 + 7 * text.chars().count() as i32;
    }
    for k in overlay::KINDS.iter() {
        if c.bifurcations.iter().any(|b| b.kind == k.0) {
            overlay::marker(area, k.0, (x + 5, y), 5)?;
            label(area, k.2, (x + 14, y), 13, INK)?;
            x += 28 + 7 * k.2.chars().count() as i32;
        }
    }
    Ok(())
}

/// The diagram of a finished sweep as SVG text.
#[cfg(not(target_arch = "wasm32"))]
pub fn bifurcation_svg(
    result: &crate::analysis::sweep::SweepResult,
    quantity: Quantity,
    colouring: Colouring,
    width: u32,
    height: u32,
) -> Result<String, ChartError> {
    let data: BifurcationData = serde_json::to_value(result)
        .and_then(serde_json::from_value)
        .map_err(|e| ChartError::Data(e.to_string()))?;
    style::svg_of(width, height, |root| {
        draw_bifurcation(root, &data, quantity, colouring)
    })
}

#[cfg(all(test, not(target_arch = "wasm32")))]
pub(crate) mod tests {
    use super::*;
    use crate::analysis::sweep::{run_sweep, SweepFile, SWEEP_PRESETS};
    use crate::scenario::{parse_file, RunFile};

    pub(crate) fn sweep(direction: &str) -> crate::analysis::sweep::SweepResult {
        let mut f: SweepFile = parse_file(SWEEP_PRESETS[0].1).expect("preset");
        f.steps = 12.0;
        f.start = crate::analysis::sweep::Start::Continuation;
        f.direction = serde_json::from_value(serde_json::json!(direction)).expect("direction");
        f.run = Some(RunFile {
            transient_periods: Some(20.0),
            record_periods: Some(10.0),
            ..RunFile::default()
        });
        run_sweep(&f.validate().expect("valid"), &mut |_, _| true).expect("runs")
    }

    #[test]
    fn both_branches_show_in_two_colours_with_units_and_legend() {
        let r = sweep("both");
        for (w, h) in [(240, 160), (320, 200), (330, 220), (360, 240), (480, 320)] {
            // issue 17: every chart draws from a phone's column up, its title never clipped
            let svg = bifurcation_svg(&r, Quantity::Intensity, Colouring::Branch, w, h)
                .unwrap_or_else(|e| panic!("{w} x {h}: {e}"));
            crate::chart::testing::check_titles_fit(&svg, w);
        }
        let svg =
            bifurcation_svg(&r, Quantity::Intensity, Colouring::Branch, 900, 450).expect("draws");
        for text in [
            "backlash j (mm)",
            "impact intensity I (N·s)",
            "forward",
            "backward",
            "24 values",
        ] {
            assert!(svg.contains(text), "missing {text:?}");
        }
        for c in [FORWARD, BACKWARD] {
            let hex = format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2);
            assert!(svg.contains(&hex), "no points in {hex}");
        }
        let svg = bifurcation_svg(&r, Quantity::Displacement, Colouring::Motion, 900, 450)
            .expect("draws");
        assert!(svg.contains("idler displacement at impact X (mm)"));
        assert!(svg.contains("chaotic (λ") && svg.contains("superstable"));
    }

    #[test]
    fn the_frame_holds_every_point_in_display_units_where_plotters_drew_it() {
        use crate::chart::testing::{check_frame, elements, hex, near, num};
        // Backlash 0.1 … 0.5 mm, a few impacts per value on both branches.
        let point = |value: f64, k: usize| BifurcationPoint {
            value,
            intensity: (0..=k)
                .map(|i| 0.002 * (i as f64 + 1.0) * value * 1e3)
                .collect(),
            x: (0..=k).map(|i| 1e-5 * i as f64).collect(),
            motion: PointMotion {
                class: "periodic".into(),
            },
            recorded: None,
        };
        let values: Vec<f64> = (0..9).map(|i| 1e-4 + 5e-5 * f64::from(i)).collect();
        let data = BifurcationData {
            parameter: "pair.backlash".into(),
            from: Some(1e-4),
            to: Some(5e-4),
            branches: vec![
                BifurcationBranch {
                    direction: "forward".into(),
                    points: values.iter().map(|&v| point(v, 1)).collect(),
                },
                BifurcationBranch {
                    direction: "backward".into(),
                    points: values.iter().rev().map(|&v| point(v, 2)).collect(),
                },
            ],
            continuation: None,
        };
        let (w, h) = (800, 420);
        for quantity in [Quantity::Intensity, Quantity::Displacement] {
            let mut svg = String::new();
            let frames = {
                let root =
                    plotters_svg::SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
                draw_bifurcation(&root, &data, quantity, Colouring::Branch).expect("draws")
            };
            assert_eq!(frames.len(), 1);
            let f = &frames[0];
            check_frame(f, (w, h));
            assert_eq!(f.x_label, "backlash j (mm)");
            assert!(svg.contains(&f.x_label) && svg.contains(&f.y_label));
            // The swept range in mm (SI × 1000) lies inside the axis.
            assert!(f.x.0 < 0.1 && f.x.1 > 0.5 && f.x.1 < 0.6, "{f:?}");
            let shown = |p: &BifurcationPoint| -> Vec<(f64, f64)> {
                let ys: Vec<f64> = match quantity {
                    Quantity::Intensity => p.intensity.clone(),
                    Quantity::Displacement => p.x.iter().map(|v| v * 1e3).collect(),
                };
                ys.into_iter().map(|y| (p.value * 1e3, y)).collect()
            };
            // A few dozen points on the plot: each is drawn as a square of the largest side
            // (the density rule, style::marker_side), centred on its pixel.
            let side = MARKER_SIDES.1;
            let half = f64::from(side / 2);
            let squares: Vec<(f64, f64)> = elements(&svg, "rect")
                .iter()
                .filter(|e| {
                    e.get("fill") == Some(&hex(FORWARD)) && num(e, "width") == f64::from(side)
                })
                .map(|e| (num(e, "x") + half, num(e, "y") + half))
                .collect();
            assert!(!squares.is_empty());
            for p in data.branches.iter().flat_map(|b| &b.points) {
                for d in shown(p) {
                    assert!(f.contains(d), "{quantity:?}: {d:?} outside {f:?}");
                }
            }
            for d in data.branches[0].points.iter().flat_map(shown) {
                assert!(
                    squares.iter().any(|&p| near(f, d, p)),
                    "{quantity:?}: no square where the frame puts {d:?}"
                );
            }
        }
    }

    #[test]
    fn a_dense_diagram_is_drawn_in_1_px_marks_a_sparse_one_in_larger_ones() {
        use crate::chart::testing::{elements, hex, num, svg_frames};
        // 2000 values with 8 impacts each, scattered over the plot (a chaotic band), against
        // 10 values with one impact each.
        let diagram = |values: u32, impacts: u32| BifurcationData {
            parameter: "pair.backlash".into(),
            from: Some(1e-4),
            to: Some(5e-4),
            branches: vec![BifurcationBranch {
                direction: "forward".into(),
                points: (0..values)
                    .map(|k| {
                        let value = 1e-4 + 4e-4 * f64::from(k) / f64::from(values);
                        let ys: Vec<f64> = (0..impacts)
                            .map(|i| (f64::from(k * 7919 + i * 104_729) * 0.618_034).fract())
                            .collect();
                        BifurcationPoint {
                            value,
                            intensity: ys.clone(),
                            x: ys,
                            motion: PointMotion {
                                class: "chaotic".into(),
                            },
                            recorded: None,
                        }
                    })
                    .collect(),
            }],
            continuation: None,
        };
        for (values, impacts) in [(2000, 8), (10, 1)] {
            let d = diagram(values, impacts);
            let (svg, f) = svg_frames((800, 420), |a| {
                draw_bifurcation(a, &d, Quantity::Intensity, Colouring::Branch)
            });
            let marks: Vec<f64> = elements(&svg, "rect")
                .iter()
                .filter(|e| e.get("fill") == Some(&hex(FORWARD)) && num(e, "width") <= 3.0)
                .map(|e| num(e, "width"))
                .collect();
            let plot = (f[0].width, f[0].height);
            let side = style::marker_side(marks.len(), plot, MARKER_SIDES);
            assert!(
                marks.iter().all(|&w| w == f64::from(side)),
                "{values}: {side}"
            );
            if values > 100 {
                assert!(marks.len() > 5000, "{} marks", marks.len());
                assert_eq!(side, 1, "a dense cloud is drawn in 1 px marks");
            } else {
                assert_eq!(marks.len(), 10);
                assert_eq!(
                    side, MARKER_SIDES.1,
                    "a sparse diagram in the largest marks"
                );
            }
        }
    }

    #[test]
    fn display_conventions_and_bad_data() {
        assert_eq!(
            axis_display("pair.backlash").axis_title(),
            "backlash j (mm)"
        );
        assert_eq!(axis_display("excitation.period").unit, "ms");
        assert_eq!(
            axis_display("excitation.harmonics[1].phase").label,
            "phase of harmonic 2"
        );
        assert!(Quantity::parse("I").is_err() && Colouring::parse("x").is_err());
        let data = BifurcationData {
            parameter: "pair.mass".into(),
            from: None,
            to: None,
            branches: vec![BifurcationBranch {
                direction: "sideways".into(),
                points: vec![],
            }],
            continuation: None,
        };
        let mut svg = String::new();
        let root = plotters_svg::SVGBackend::with_string(&mut svg, (600, 400)).into_drawing_area();
        let e = draw_bifurcation(&root, &data, Quantity::Intensity, Colouring::Branch)
            .expect_err("bad");
        assert!(e.to_string().contains("branches[0].direction"), "{e}");
    }

    /// A period-1 branch over backlash 1 … 2 mm: stable up to 1.5 mm, unstable after, one impact
    /// up to 1.8 mm and two after; a fold at 1.5 mm and a period doubling at 1.7 mm.
    fn continued() -> Continued {
        let point = |k: u32| {
            let value = 1e-3 + 1e-4 * f64::from(k);
            let n = if k <= 8 { 1 } else { 2 };
            ContinuedPoint {
                value,
                stable: k <= 5,
                intensities: (0..n)
                    .map(|i| 0.01 + 0.02 * value * 1e3 + 0.005 * f64::from(i))
                    .collect(),
                x: (0..n)
                    .map(|i| 1e-4 * (1.0 + f64::from(i)) * value * 1e3)
                    .collect(),
                multipliers: None,
            }
        };
        let bif = |kind: &str, value: f64| overlay::ContinuedBifurcation {
            kind: kind.into(),
            value,
            period: 1,
            branch: 0,
            multipliers: None,
        };
        Continued {
            branches: vec![overlay::ContinuedBranch {
                period: 1,
                points: (0..=10).map(point).collect(),
            }],
            bifurcations: vec![bif("fold", 1.5e-3), bif("period_doubling", 1.7e-3)],
        }
    }

    #[test]
    fn continued_branches_are_solid_where_stable_dashed_where_not_and_every_bifurcation_is_marked()
    {
        use crate::chart::testing::{check_frame, elements, hex, near, points};
        let c = continued();
        let data = BifurcationData {
            parameter: "pair.backlash".into(),
            from: Some(1e-3),
            to: Some(2e-3),
            branches: vec![],
            continuation: Some(c.clone()),
        };
        let (w, h) = (900, 480);
        let mut svg = String::new();
        let frames = {
            let root = plotters_svg::SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
            draw_bifurcation(&root, &data, Quantity::Intensity, Colouring::Branch).expect("draws")
        };
        let f = &frames[0];
        check_frame(f, (w, h));
        let lines = |colour| -> Vec<Vec<(f64, f64)>> {
            elements(&svg, "polyline")
                .iter()
                .filter(|e| {
                    e.get("stroke") == Some(&hex(colour))
                        && e.get("stroke-width").map(String::as_str) == Some("2")
                })
                .map(points)
                .collect()
        };
        // Inside the plot only (the legend's samples lie above the data).
        let in_plot = |l: &Vec<(f64, f64)>| {
            l.iter().all(|&(x, y)| {
                x >= f.left - 1.0
                    && x <= f.left + f.width + 1.0
                    && y >= f.top
                    && y <= f.top + f.height + 1.0
            }) && l.iter().any(|&(_, y)| y > f.top + 0.3 * f.height)
        };
        let solid: Vec<_> = lines(overlay::STABLE).into_iter().filter(in_plot).collect();
        let dashes: Vec<_> = lines(overlay::UNSTABLE)
            .into_iter()
            .filter(in_plot)
            .collect();
        let pts = &c.branches[0].points;
        let mut want_solid = 0;
        let mut unstable_segments = Vec::new();
        for pair in pts.windows(2) {
            let (a, b) = (&pair[0], &pair[1]);
            if a.intensities.len() != b.intensities.len() {
                continue; // the impact count changes: no line joins them
            }
            for k in 0..a.intensities.len() {
                let (p, q) = (
                    (a.value * 1e3, a.intensities[k]),
                    (b.value * 1e3, b.intensities[k]),
                );
                if a.stable && b.stable {
                    want_solid += 1;
                    assert!(
                        solid
                            .iter()
                            .any(|l| l.len() == 2 && near(f, p, l[0]) && near(f, q, l[1])),
                        "no solid line from {p:?} to {q:?}"
                    );
                } else {
                    unstable_segments.push((f.to_pixel(p), f.to_pixel(q)));
                }
            }
        }
        assert_eq!(
            solid.len(),
            want_solid,
            "one solid line per stable segment, no other"
        );
        assert!(!unstable_segments.is_empty() && dashes.len() > unstable_segments.len());
        // Every dash lies on an unstable segment and is at most a dash long.
        let on = |p: (f64, f64), (a, b): ((f64, f64), (f64, f64))| {
            let (dx, dy) = (b.0 - a.0, b.1 - a.1);
            let t = (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
            (a.0 + t * dx - p.0).hypot(a.1 + t * dy - p.1) <= 1.5
        };
        for d in &dashes {
            let len = (d[1].0 - d[0].0).hypot(d[1].1 - d[0].1);
            assert!(len <= overlay::DASH.0 + 1.5, "dash of {len} px");
            assert!(
                d.iter()
                    .all(|&p| unstable_segments.iter().any(|&s| on(p, s))),
                "a dash off the unstable segments: {d:?}"
            );
        }
        // Each unstable segment carries dashes.
        for s in &unstable_segments {
            assert!(dashes.iter().any(|d| on(d[0], *s)), "no dash on {s:?}");
        }
    }

    #[test]
    fn every_bifurcation_is_marked_on_its_branch_and_labelled() {
        use crate::chart::testing::{elements, hex, near};
        let data = BifurcationData {
            parameter: "pair.backlash".into(),
            from: Some(1e-3),
            to: Some(2e-3),
            branches: vec![],
            continuation: Some(continued()),
        };
        let mut svg = String::new();
        let frames = {
            let root =
                plotters_svg::SVGBackend::with_string(&mut svg, (900, 480)).into_drawing_area();
            draw_bifurcation(&root, &data, Quantity::Intensity, Colouring::Branch).expect("draws")
        };
        let f = &frames[0];
        // One marker per bifurcation in the plot plus one per kind in the legend, labelled with
        // the value in mm.
        let pd = elements(&svg, "circle")
            .into_iter()
            .filter(|e| e.get("fill") == Some(&hex(overlay::KINDS[0].3)))
            .count();
        let fold = elements(&svg, "polygon")
            .into_iter()
            .filter(|e| e.get("fill") == Some(&hex(overlay::KINDS[1].3)))
            .count();
        assert_eq!((pd, fold), (2, 2), "PD and fold markers: plot + legend");
        for text in [
            "fold 1.50",
            "PD 1.70",
            "stable orbit",
            "unstable orbit",
            "fold (μ = +1)",
            "period doubling (μ = −1)",
            "1 continued branches",
        ] {
            assert!(svg.contains(text), "missing {text:?}");
        }
        // Where the PD sits: on the line between the points at 1.6 and 1.8 mm.
        let y = 0.01 + 0.02 * 1.7;
        let circle = elements(&svg, "circle")
            .into_iter()
            .find(|e| {
                e.get("fill") == Some(&hex(overlay::KINDS[0].3))
                    && crate::chart::testing::num(e, "cy") > f.top + 0.3 * f.height
            })
            .expect("PD marker in the plot");
        let got = (
            crate::chart::testing::num(&circle, "cx"),
            crate::chart::testing::num(&circle, "cy"),
        );
        assert!(near(f, (1.7, y), got), "PD marker at {got:?}");
    }

    #[test]
    fn bad_continued_data_is_named() {
        let mut c = continued();
        c.bifurcations[0].kind = "hopf".into();
        let data = BifurcationData {
            parameter: "pair.backlash".into(),
            from: None,
            to: None,
            branches: vec![],
            continuation: Some(c),
        };
        let mut svg = String::new();
        let root = plotters_svg::SVGBackend::with_string(&mut svg, (600, 400)).into_drawing_area();
        let e = draw_bifurcation(&root, &data, Quantity::Intensity, Colouring::Branch)
            .expect_err("bad");
        assert!(
            e.to_string().contains("continuation.bifurcations[0].kind"),
            "{e}"
        );
    }
}
