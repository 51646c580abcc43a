//! The phase map (paper Fig. 14b) and the Poincaré map (Fig. 14c) of a run: the trajectory in the
//! (gap, gap rate) or (displacement, velocity) plane with the stroboscopic points at t = kT on
//! it, and side by side the Poincaré section and the impact map (impact phase t mod T against the
//! approach speed, by flank). Axes in mm, mm/s and ms.

use super::options::{ChartOptions, Design};
use super::style::{self, backend, padded, Entry, Layout, Swatch};
use super::{ChartError, PlotFrame};
use crate::analysis::maps::Maps;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Which plane the phase map shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PhaseCoords {
    /// Gap z = x − y (mm) and its rate ż (mm/s); the flanks are the lines z = 0 and z = j.
    Gap,
    /// Idler displacement x (mm) and velocity ẋ (mm/s).
    Idler,
}

impl PhaseCoords {
    /// Parses `gap` or `idler`.
    pub fn parse(name: &str) -> Result<Self, ChartError> {
        match name {
            "gap" => Ok(PhaseCoords::Gap),
            "idler" => Ok(PhaseCoords::Idler),
            other => Err(ChartError::Data(format!(
                "coords must be `gap` or `idler` (got `{other}`)"
            ))),
        }
    }
}

const TRACE: RGBColor = RGBColor(31, 94, 168);
const STROBE: RGBColor = RGBColor(200, 40, 40);
const FLANK: RGBColor = RGBColor(110, 110, 110);
const IMPACT0: RGBColor = RGBColor(200, 40, 40);
const IMPACT1: RGBColor = RGBColor(230, 140, 0);
const MM: f64 = 1e3;

/// Checks that the maps' series fit together.
pub fn check_maps(m: &Maps) -> Result<(), ChartError> {
    let n = m.phase_z.len();
    if n < 2 {
        return Err(ChartError::Data(
            "the phase map needs at least 2 samples".into(),
        ));
    }
    if [m.phase_z_dot.len(), m.phase_x.len(), m.phase_x_dot.len()] != [n; 3] {
        return Err(ChartError::Data(
            "phaseZ, phaseZDot, phaseX and phaseXDot must have equal lengths".into(),
        ));
    }
    let k = m.poincare_z.len();
    if [
        m.poincare_z_dot.len(),
        m.poincare_x.len(),
        m.poincare_x_dot.len(),
    ] != [k; 3]
    {
        return Err(ChartError::Data(
            "the Poincaré series must have equal lengths".into(),
        ));
    }
    let i = m.impact_phase.len();
    if [
        m.impact_relative_speed.len(),
        m.impact_intensity.len(),
        m.impact_flank.len(),
    ] != [i; 3]
    {
        return Err(ChartError::Data(
            "the impact-map series must have equal lengths".into(),
        ));
    }
    Ok(())
}

/// Draws the phase map of `maps` in the plane `coords`: the trajectory as a line, the
/// stroboscopic points t = kT as red dots and, for the gap plane, the two flanks z = 0 and
/// z = `backlash` (m) as vertical lines.
///
/// Returns one [`PlotFrame`], in pixels of `area`:
/// - [`PhaseCoords::Gap`]: `x` the gap z = x − y in **mm** (0 at flank 0, the backlash j at
///   flank 1; `phase_z` × 1000), `y` the gap rate ż in **mm/s** (`phase_z_dot` × 1000);
/// - [`PhaseCoords::Idler`]: `x` the idler displacement x in **mm** in the fixed frame
///   (`phase_x` × 1000), `y` its velocity ẋ in **mm/s** (`phase_x_dot` × 1000).
///
/// `x` spans the trajectory (and, for the gap, both flanks) widened by 6 % on each side; `y` the
/// trajectory's rates widened by 8 % on each side. The legend is in a strip under the plot
/// (shortened on a small picture, left out where even that takes over a third of the height),
/// never over the data; the stroboscopic points' size follows their density
/// (`STROBE_SIDES`, 2–6 px).
pub fn draw_phase_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    maps: &Maps,
    coords: PhaseCoords,
    backlash: f64,
) -> Result<Vec<PlotFrame>, ChartError> {
    draw_phase_map_with(area, maps, coords, backlash, None, &ChartOptions::default())
}

/// [`draw_phase_map`] with design B (`b`: its maps and backlash, m) drawn over A in its own
/// colour, dashed, with outlined points, a legend under the plot naming `opts.labels`, and the
/// axes spanning both; `opts.range` zooms (the trajectory clipped to it) and `opts.caption` is
/// written under the chart.
pub fn draw_phase_map_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    maps: &Maps,
    coords: PhaseCoords,
    backlash: f64,
    b: Option<(&Maps, f64)>,
    opts: &ChartOptions,
) -> Result<Vec<PlotFrame>, ChartError> {
    opts.range.check()?;
    check_maps(maps)?;
    if let Some((m, _)) = b {
        check_maps(m).map_err(prefix_b)?;
    }
    area.fill(&WHITE).map_err(backend)?;
    let area = &super::options::captioned(area, opts.caption.as_deref())?;
    let designs: Vec<(&Maps, f64)> = std::iter::once((maps, backlash)).chain(b).collect();
    let planes: Vec<Plane> = designs.iter().map(|(m, _)| Plane::of(m, coords)).collect();
    let mut xs: Vec<f64> = planes
        .iter()
        .flat_map(|p| p.u.iter().map(|a| a * MM))
        .collect();
    if coords == PhaseCoords::Gap {
        xs.extend(designs.iter().flat_map(|(_, j)| [0.0, j * MM]));
    }
    let (x0, x1) = padded(xs, 0.06);
    let (y0, y1) = padded(planes.iter().flat_map(|p| p.v.iter().map(|a| a * MM)), 0.08);
    let compare = b.is_some();
    let periods = maps.poincare_z.len();
    let (plot, legend, entries) = if compare {
        let entries = compare_entries(opts, designs.len(), "trajectory", "t = kT");
        let (plot, legend) = legend_strip(area, &entries, true)?;
        (plot, legend, entries)
    } else {
        let entries = phase_entries(coords, periods, false);
        match legend_strip(area, &entries, true)? {
            (plot, Some(l)) => (plot, Some(l), entries),
            _ => {
                let entries = phase_entries(coords, periods, true);
                let (plot, legend) = legend_strip(area, &entries, true)?;
                (plot, legend, entries)
            }
        }
    };
    let p = &planes[0];
    let mut chart =
        Layout::analysis(18, 64).build_in(&plot, p.title, x0..x1, y0..y1, &opts.range)?;
    let frame = PlotFrame::of(area, &chart, p.x_desc, p.y_desc);
    style::short_axes(&mut chart, p.x_desc, p.y_desc, (8, 8))?;
    let (xr, yr) = (chart.x_range(), chart.y_range());
    let window = ((xr.start, xr.end), (yr.start, yr.end));
    for (k, (plane, (_, j))) in planes.iter().zip(&designs).enumerate() {
        let d = Design::of(k);
        let dashed = compare && d.dashed;
        if coords == PhaseCoords::Gap {
            for z in [0.0, j * MM] {
                polyline(&mut chart, &[(z, y0), (z, y1)], FLANK, 1, dashed, window)?;
            }
        }
        let line: Vec<(f64, f64)> = (plane.u.iter().zip(plane.v))
            .map(|(a, b)| (a * MM, b * MM))
            .collect();
        let colour = if compare { d.colour } else { TRACE };
        polyline(&mut chart, &line, colour, 1, dashed, window)?;
    }
    for (k, plane) in planes.iter().enumerate() {
        let d = Design::of(k);
        let strobe = plane.pu.iter().zip(plane.pv).map(|(a, b)| (a * MM, b * MM));
        let colour = if compare { d.colour } else { STROBE };
        let strobe = strobe.map(|p| (p, colour));
        style::scatter(area, &chart, strobe, STROBE_SIDES, !d.square)?;
    }
    if let Some(l) = legend {
        style::draw_legend(
            &l,
            &entries,
            (8.0, 0.0),
            f64::from(l.dim_in_pixel().0) - 16.0,
        )?;
    }
    Ok(vec![frame])
}

/// A chart-data error about design B, named `b`.
fn prefix_b(e: ChartError) -> ChartError {
    match e {
        ChartError::Data(m) => ChartError::Data(format!("b: {m}")),
        e => e,
    }
}

/// The legend entries of a comparison: for each design, its `line` and its `points`, named by
/// its label.
pub(crate) fn compare_entries(
    opts: &ChartOptions,
    designs: usize,
    line: &str,
    points: &str,
) -> Vec<Entry> {
    if designs < 2 {
        return Vec::new();
    }
    let mut out = Vec::new();
    for (k, label) in opts.labels.iter().enumerate().take(designs) {
        let d = Design::of(k);
        out.push(Entry {
            swatch: Swatch::Line(d.colour, d.dashed),
            label: format!("{label}: {line}"),
        });
        out.push(Entry {
            swatch: Swatch::Square(d.colour),
            label: format!("{label}: {points}"),
        });
    }
    out
}

/// A plot's drawing area and, when split off, its legend's.
pub(crate) type PlotAndLegend<DB> = (DrawingArea<DB, Shift>, Option<DrawingArea<DB, Shift>>);

/// Splits a strip for the legend `entries` off the bottom of `area` when `wanted` (and it takes
/// at most a third of the height, and no entry is wider than the strip): the plot's area and
/// the legend's, if any.
pub(crate) fn legend_strip<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[Entry],
    wanted: bool,
) -> Result<PlotAndLegend<DB>, ChartError> {
    let (w, h) = area.dim_in_pixel();
    if !wanted || entries.is_empty() {
        return Ok((area.clone(), None));
    }
    let width = f64::from(w) - 16.0;
    let (_, (_, lh)) = style::legend_layout(entries, width);
    // An entry wider than the strip would run past the picture's edge.
    let too_wide = entries.iter().any(|e| {
        let (_, (ew, _)) = style::legend_layout(std::slice::from_ref(e), width);
        ew > width
    });
    let strip = (lh + 4.0).ceil() as u32;
    if too_wide || strip > h / 3 {
        return Ok((area.clone(), None));
    }
    let (plot, legend) = area.split_vertically(h - strip);
    Ok((plot, Some(legend)))
}

/// Draws the polyline `points` (display units) clipped to `window`, `width` px wide, dashed or
/// solid.
pub(crate) fn polyline<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, style::Xy>,
    points: &[(f64, f64)],
    colour: RGBColor,
    width: u32,
    dashed: bool,
    (wx, wy): ((f64, f64), (f64, f64)),
) -> Result<(), ChartError> {
    for part in super::options::clip_polyline(points, wx, wy) {
        let s = colour.stroke_width(width);
        if dashed {
            chart
                .draw_series(DashedLineSeries::new(part, 7, 4, s))
                .map_err(backend)?;
        } else {
            chart
                .draw_series(LineSeries::new(part, s))
                .map_err(backend)?;
        }
    }
    Ok(())
}

/// The series and words of one plane of the phase map.
struct Plane<'m> {
    /// Horizontal values of the trajectory, m.
    u: &'m [f64],
    /// Vertical values of the trajectory, m/s.
    v: &'m [f64],
    /// Horizontal values of the stroboscopic points, m.
    pu: &'m [f64],
    /// Vertical values of the stroboscopic points, m/s.
    pv: &'m [f64],
    /// Horizontal axis description with its unit.
    x_desc: &'static str,
    /// Vertical axis description with its unit.
    y_desc: &'static str,
    /// The chart's caption.
    title: &'static str,
}

impl<'m> Plane<'m> {
    /// The plane `coords` of `maps`.
    fn of(maps: &'m Maps, coords: PhaseCoords) -> Self {
        match coords {
            PhaseCoords::Gap => Plane {
                u: &maps.phase_z,
                v: &maps.phase_z_dot,
                pu: &maps.poincare_z,
                pv: &maps.poincare_z_dot,
                x_desc: "gap z = x − y (mm)",
                y_desc: "gap rate ż (mm/s)",
                title: "Phase map: gap and gap rate",
            },
            PhaseCoords::Idler => Plane {
                u: &maps.phase_x,
                v: &maps.phase_x_dot,
                pu: &maps.poincare_x,
                pv: &maps.poincare_x_dot,
                x_desc: "idler displacement x (mm)",
                y_desc: "idler velocity ẋ (mm/s)",
                title: "Phase map: idler displacement and velocity",
            },
        }
    }
}

/// The phase map's legend entries (A alone): the trajectory, the `periods` stroboscopic points
/// and, for the gap plane, the flanks; `short` words for a small picture.
fn phase_entries(coords: PhaseCoords, periods: usize, short: bool) -> Vec<Entry> {
    let mut out = vec![
        Entry {
            swatch: Swatch::Line(TRACE, false),
            label: if short {
                "trajectory"
            } else {
                "trajectory (recorded window)"
            }
            .into(),
        },
        Entry {
            swatch: Swatch::Square(STROBE),
            label: if short {
                "t = kT".into()
            } else {
                format!("state at t = kT ({periods} periods)")
            },
        },
    ];
    if coords == PhaseCoords::Gap {
        out.push(Entry {
            swatch: Swatch::Line(FLANK, false),
            label: if short {
                "flanks"
            } else {
                "flanks z = 0 and z = j"
            }
            .into(),
        });
    }
    out
}

/// The Poincaré map's legend entries (A alone): the section's `distinct` pixels and the two
/// flanks' impacts; `short` words for a small picture.
fn poincare_entries(distinct: usize, short: bool) -> Vec<Entry> {
    let section = if short {
        format!("t = kT: {distinct} pixel(s)")
    } else {
        format!("t = kT: {distinct} distinct pixel(s), a period-n orbit shows n")
    };
    let flank = |k: usize| match (k, short) {
        (0, true) => "flank 0",
        (0, false) => "flank 0 (z = 0)",
        (_, true) => "flank 1",
        _ => "flank 1 (z = j)",
    };
    vec![
        Entry {
            swatch: Swatch::Square(STROBE),
            label: section,
        },
        Entry {
            swatch: Swatch::Square(IMPACT0),
            label: flank(0).into(),
        },
        Entry {
            swatch: Swatch::Square(IMPACT1),
            label: flank(1).into(),
        },
    ]
}

/// Marker sides of the phase map's stroboscopic points, px (dense to sparse,
/// [`style::marker_side`]).
pub(crate) const STROBE_SIDES: (i32, i32) = (2, 6);
/// Marker sides of the Poincaré section's points, px.
pub(crate) const SECTION_SIDES: (i32, i32) = (1, 4);
/// Marker sides of the impact map's points, px.
pub(crate) const IMPACT_SIDES: (i32, i32) = (1, 3);

/// Draws the Poincaré map of `maps`: left the section at t = kT in the gap plane (mm, mm/s),
/// right the impact map, impact phase t mod T (ms, `period` in s) against the approach speed
/// ẋ⁻ − ẏ (mm/s), flank 0 red and flank 1 orange.
///
/// Returns two [`PlotFrame`]s, in pixels of `area` (both plots share its origin):
/// 1. the Poincaré section (left): `x` the gap z in **mm** (`poincare_z` × 1000, 0 at flank 0),
///    `y` the gap rate ż in **mm/s** (`poincare_z_dot` × 1000), the points' ranges widened by
///    15 % on each side;
/// 2. the impact map (right): `x` the impact phase t mod T in **ms** from 0 to the period T
///    (`impact_phase` × 1000, the phase measured from the start of the excitation period, t = kT),
///    `y` the approach speed ẋ⁻ − ẏ in **mm/s** (`impact_relative_speed` × 1000), widened by 8 %
///    on each side.
///
/// The legend (the section's distinct pixels, the flanks' colours; with B the designs) is in a
/// strip under both plots, shortened on a small picture and left out where even that takes over
/// a third of the height: never over the data. Marker sizes follow the points' density
/// (`SECTION_SIDES` 1–4 px, `IMPACT_SIDES` 1–3 px).
pub fn draw_poincare_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    maps: &Maps,
    period: f64,
) -> Result<Vec<PlotFrame>, ChartError> {
    draw_poincare_map_with(area, maps, period, None, &ChartOptions::default())
}

/// [`draw_poincare_map`] with design B (`b`: its maps and period, s) drawn over A: A's points
/// filled in its colour, B's outlined in its own, a legend under the plots naming
/// `opts.labels`, the axes spanning both. `opts.range` zooms the first plot, the section (display
/// units of its frame); `opts.caption` is written under the chart.
pub fn draw_poincare_map_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    maps: &Maps,
    period: f64,
    b: Option<(&Maps, f64)>,
    opts: &ChartOptions,
) -> Result<Vec<PlotFrame>, ChartError> {
    opts.range.check()?;
    check_maps(maps)?;
    let designs: Vec<(&Maps, f64)> = std::iter::once((maps, period)).chain(b).collect();
    for (k, (m, period)) in designs.iter().enumerate() {
        let named = |e| if k == 0 { e } else { prefix_b(e) };
        check_maps(m).map_err(named)?;
        if !(period.is_finite() && *period > 0.0) {
            return Err(named(ChartError::Data(format!(
                "period must be greater than 0 s (got {period})"
            ))));
        }
    }
    area.fill(&WHITE).map_err(backend)?;
    let area = &super::options::captioned(area, opts.caption.as_deref())?;
    let compare = b.is_some();
    let entries = compare_entries(opts, designs.len(), "", "");
    let entries: Vec<Entry> = entries
        .into_iter()
        .filter(|e| matches!(e.swatch, Swatch::Square(_)))
        .map(|e| Entry {
            label: e.label.trim_end_matches(": ").to_string(),
            ..e
        })
        .collect();
    // A alone: the legend is laid out for as many distinct pixels as there are points (the
    // longest its count can be written), and drawn with the count found.
    let n = maps.poincare_z.len();
    let (plots, legend, short) = if compare {
        let (plots, legend) = legend_strip(area, &entries, true)?;
        (plots, legend, false)
    } else {
        match legend_strip(area, &poincare_entries(n, false), true)? {
            (plots, Some(l)) => (plots, Some(l), false),
            _ => {
                let (plots, legend) = legend_strip(area, &poincare_entries(n, true), true)?;
                (plots, legend, true)
            }
        }
    };
    let (w, _) = plots.dim_in_pixel();
    let (left, right) = plots.split_horizontally(w * 9 / 20);
    let (section, distinct) = draw_section(area, &left, &designs, &opts.range)?;
    let impact_map = draw_impact_map(area, &right, &designs)?;
    let entries = if compare {
        entries
    } else {
        poincare_entries(distinct, short)
    };
    if let Some(l) = legend {
        style::draw_legend(
            &l,
            &entries,
            (8.0, 0.0),
            f64::from(l.dim_in_pixel().0) - 16.0,
        )?;
    }
    Ok(vec![section, impact_map])
}

/// The Poincaré section of each design on `left` (part of `area`), zoomed to `window`; returns
/// its frame in pixels of `area` and the distinct pixels of A's points.
fn draw_section<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    left: &DrawingArea<DB, Shift>,
    designs: &[(&Maps, f64)],
    window: &super::options::Window,
) -> Result<(PlotFrame, usize), ChartError> {
    let (x0, x1) = padded(
        designs
            .iter()
            .flat_map(|(m, _)| m.poincare_z.iter().map(|a| a * MM)),
        0.15,
    );
    let (y0, y1) = padded(
        designs
            .iter()
            .flat_map(|(m, _)| m.poincare_z_dot.iter().map(|a| a * MM)),
        0.15,
    );
    let n = designs[0].0.poincare_z.len();
    let caption = format!("Poincaré section t = kT ({n} points)");
    let mut chart = Layout::analysis(16, 64).build_in(left, caption, x0..x1, y0..y1, window)?;
    let (x_desc, y_desc) = ("gap z (mm)", "gap rate ż (mm/s)");
    let section = PlotFrame::of(area, &chart, x_desc, y_desc);
    style::short_axes(&mut chart, x_desc, y_desc, (8, 8))?;
    let mut distinct = 0;
    for (k, (m, _)) in designs.iter().enumerate() {
        let d = Design::of(k);
        let colour = if designs.len() > 1 { d.colour } else { STROBE };
        let pts = m
            .poincare_z
            .iter()
            .zip(&m.poincare_z_dot)
            .map(|(a, b)| ((a * MM, b * MM), colour));
        let drawn = style::scatter(left, &chart, pts, SECTION_SIDES, !d.square)?;
        if k == 0 {
            distinct = drawn.distinct;
        }
    }
    Ok((section, distinct))
}

/// The impact map of each design on `right` (part of `area`) over one period; returns its frame
/// in pixels of `area`.
fn draw_impact_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    right: &DrawingArea<DB, Shift>,
    designs: &[(&Maps, f64)],
) -> Result<PlotFrame, ChartError> {
    let t_ms = designs.iter().map(|(_, p)| p * 1e3).fold(0.0, f64::max);
    let speeds = designs
        .iter()
        .flat_map(|(m, _)| m.impact_relative_speed.iter().map(|a| a * MM));
    let (v0, v1) = padded(speeds, 0.08);
    let caption = format!("Impact map ({} impacts)", designs[0].0.impact_phase.len());
    let mut chart = Layout::analysis(16, 64).build(right, caption, 0.0..t_ms, v0..v1)?;
    // The description centred under the plot, inside the picture: its short form where the
    // plot (and the 20 px right of it) is narrower than the long one.
    let (px, _) = chart.plotting_area().get_pixel_range();
    let long = "impact phase t mod T (ms)";
    let x_desc = if style::text_width(long, 15) <= f64::from(px.end - px.start) + 20.0 {
        long
    } else {
        "t mod T (ms)"
    };
    let y_desc = "approach speed ẋ⁻ − ẏ (mm/s)";
    let impact_map = PlotFrame::of(area, &chart, x_desc, y_desc);
    style::short_axes(&mut chart, x_desc, y_desc, (8, 8))?;
    let compare = designs.len() > 1;
    for (k, (maps, _)) in designs.iter().enumerate() {
        let d = Design::of(k);
        let pts = maps
            .impact_phase
            .iter()
            .zip(&maps.impact_relative_speed)
            .zip(&maps.impact_flank)
            .map(|((p, s), &f)| {
                let flank = if f == 0 { IMPACT0 } else { IMPACT1 };
                ((p * 1e3, s * MM), if compare { d.colour } else { flank })
            });
        style::scatter(right, &chart, pts, IMPACT_SIDES, !d.square)?;
    }
    Ok(impact_map)
}

/// The phase map (`gap` plane) and the Poincaré map of a run as two SVG documents.
#[cfg(not(target_arch = "wasm32"))]
pub fn phase_svgs(
    maps: &Maps,
    backlash: f64,
    period: f64,
    (width, height): (u32, u32),
) -> Result<(String, String), ChartError> {
    let phase = style::svg_of(width, height, |root| {
        draw_phase_map(root, maps, PhaseCoords::Gap, backlash)
    })?;
    let poincare = style::svg_of(width, height, |root| draw_poincare_map(root, maps, period))?;
    Ok((phase, poincare))
}

#[cfg(all(test, not(target_arch = "wasm32")))]
pub(crate) mod tests {
    use super::*;
    use crate::analysis::maps::maps;
    use crate::scenario::{preset, Scenario};
    use crate::solver::{simulate_with, Options};

    pub(crate) fn table1_maps() -> (Maps, Scenario) {
        let s = Scenario::from_json(preset("table1").expect("preset")).expect("valid");
        let opts = Options {
            keep_trajectory: true,
            keep_transient: false,
        };
        let sim = simulate_with(&s, opts, &mut |_, _| true).expect("runs");
        (maps(&sim, 100), s)
    }

    #[test]
    fn svgs_have_axes_in_display_units_points_and_legends() {
        let (m, s) = table1_maps();
        let (phase, poincare) =
            phase_svgs(&m, s.pair.backlash, s.excitation.period, (800, 420)).expect("draws");
        for text in [
            "gap z = x − y (mm)",
            "gap rate ż (mm/s)",
            "state at t = kT",
            "flanks",
        ] {
            assert!(phase.contains(text), "phase map lacks {text:?}");
        }
        assert!(phase.contains("<polyline"), "no trajectory line");
        for text in [
            "Poincaré section",
            "impact phase t mod T (ms)",
            "Impact map",
            "flank 1",
        ] {
            assert!(poincare.contains(text), "Poincaré map lacks {text:?}");
        }
        assert!(poincare.matches("<rect").count() > 10, "too few points");
        // Idler plane too.
        let mut svg = String::new();
        {
            let root =
                plotters_svg::SVGBackend::with_string(&mut svg, (600, 400)).into_drawing_area();
            draw_phase_map(&root, &m, PhaseCoords::Idler, s.pair.backlash).expect("draws");
        }
        assert!(svg.contains("idler velocity ẋ (mm/s)"));
    }

    /// The legend's box in `svg` (its light border, style::draw_legend), if drawn.
    fn legend_box(svg: &str) -> Option<style::PxBox> {
        use crate::chart::testing::{elements, num};
        elements(svg, "rect")
            .iter()
            .find(|e| e.get("stroke").map(String::as_str) == Some("#BEBEBE"))
            .map(|e| {
                style::PxBox::at(
                    (num(e, "x"), num(e, "y")),
                    (num(e, "width"), num(e, "height")),
                )
            })
    }

    #[test]
    fn legends_lie_under_the_plots_never_over_a_point_and_markers_follow_density() {
        use crate::chart::testing::{check_titles_fit, elements, hex, num, points, svg_frames};
        let (m, s) = table1_maps();
        for (w, h) in [
            (240, 160),
            (330, 220),
            (360, 240),
            (480, 320),
            (800, 420),
            (1600, 900),
        ] {
            let (phase, pf) = svg_frames((w, h), |a| {
                draw_phase_map(a, &m, PhaseCoords::Gap, s.pair.backlash)
            });
            let (poincare, qf) =
                svg_frames((w, h), |a| draw_poincare_map(a, &m, s.excitation.period));
            for (svg, frames) in [(&phase, &pf), (&poincare, &qf)] {
                check_titles_fit(svg, w);
                let Some(b) = legend_box(svg) else {
                    // Left out only where even the short legend takes over a third of the height.
                    assert!(h < 200, "{w} x {h}: no legend");
                    continue;
                };
                // Outside every plot: under its frame.
                for f in frames.iter() {
                    assert!(b.y0 >= f.top + f.height, "{w} x {h}: legend {b:?} in {f:?}");
                }
                // No data point (a marker's box or a trajectory vertex) under the legend.
                let marks = elements(svg, "rect").into_iter().filter(|e| {
                    [STROBE, IMPACT0, IMPACT1]
                        .iter()
                        .any(|c| e.get("fill") == Some(&hex(*c)))
                        && num(e, "width") <= 6.0
                });
                for e in marks {
                    let r = style::PxBox::at(
                        (num(&e, "x"), num(&e, "y")),
                        (num(&e, "width").max(1.0), num(&e, "height").max(1.0)),
                    );
                    let swatch = r.within(&b);
                    assert!(
                        swatch || !r.intersects(&b),
                        "{w} x {h}: point {r:?} under {b:?}"
                    );
                }
                for line in elements(svg, "polyline") {
                    let pts = points(&line);
                    // The legend's own line swatches lie wholly inside it.
                    let swatch = pts.iter().all(|p| b.contains(*p));
                    assert!(swatch || pts.iter().all(|p| !b.contains(*p)), "{w} x {h}");
                }
            }
        }
        // A Table 1 run is periodic: its section repeats one pixel per impact of the period, so
        // its few points are drawn in the largest markers.
        let (svg, f) = svg_frames((800, 420), |a| {
            draw_poincare_map(a, &m, s.excitation.period)
        });
        let section: Vec<f64> = elements(&svg, "rect")
            .iter()
            .filter(|e| {
                e.get("fill") == Some(&hex(STROBE))
                    && num(e, "x") < f[0].left + f[0].width
                    && num(e, "y") < f[0].top + f[0].height
            })
            .map(|e| num(e, "width"))
            .collect();
        assert!(
            !section.is_empty() && section.len() < 50,
            "{}",
            section.len()
        );
        assert!(section.iter().all(|&w| w == f64::from(SECTION_SIDES.1)));
    }

    #[test]
    fn inconsistent_maps_and_bad_arguments_are_errors() {
        let (mut m, _) = table1_maps();
        assert!(PhaseCoords::parse("x").is_err());
        let e = phase_svgs(&m, 3e-4, 0.0, (800, 420)).expect_err("zero period");
        assert!(e.to_string().contains("period"), "{e}");
        m.phase_x.pop();
        assert!(matches!(check_maps(&m), Err(ChartError::Data(_))));
    }
}
