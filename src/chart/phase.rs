//! The phase map (paper Fig. 14b) and the Poincaré map (Fig. 14c) of a run: the trajectory in the
//! (gap, gap rate) or (displacement, velocity) plane with the stroboscopic points at t = kT on
//! it, and side by side the Poincaré section and the impact map (impact phase t mod T against the
//! approach speed, by flank). Axes in mm, mm/s and ms.

use super::style::{self, backend, dots, label, padded, Layout, INK};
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
/// trajectory's rates widened by 8 % below and 8 % + 12 % above (legend room).
pub fn draw_phase_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    maps: &Maps,
    coords: PhaseCoords,
    backlash: f64,
) -> Result<Vec<PlotFrame>, ChartError> {
    check_maps(maps)?;
    style::check_size(area.dim_in_pixel(), (320, 240))?;
    let p = Plane::of(maps, coords);
    let mut xs: Vec<f64> = p.u.iter().map(|a| a * MM).collect();
    if coords == PhaseCoords::Gap {
        xs.extend([0.0, backlash * MM]);
    }
    let (x0, x1) = padded(xs, 0.06);
    let (y0, y1) = padded(p.v.iter().map(|a| a * MM), 0.08);
    let y1 = y1 + 0.12 * (y1 - y0); // room for the legend
    area.fill(&WHITE).map_err(backend)?;
    let mut chart = Layout::analysis(18, 64).build(area, p.title, x0..x1, y0..y1)?;
    let frame = PlotFrame::of(area, &chart, p.x_desc, p.y_desc);
    style::short_axes(&mut chart, p.x_desc, p.y_desc, (8, 8))?;
    if coords == PhaseCoords::Gap {
        for z in [0.0, backlash * MM] {
            chart
                .draw_series([PathElement::new(
                    vec![(z, y0), (z, y1)],
                    FLANK.stroke_width(1),
                )])
                .map_err(backend)?;
        }
    }
    let line: Vec<(f64, f64)> = p.u.iter().zip(p.v).map(|(a, b)| (a * MM, b * MM)).collect();
    chart
        .draw_series(LineSeries::new(line, TRACE.stroke_width(1)))
        .map_err(backend)?;
    let strobe = p.pu.iter().zip(p.pv).map(|(a, b)| (a * MM, b * MM));
    dots(area, &chart, strobe, STROBE, 7)?;
    let (lx, ly) = style::pixel(area, &chart, (x0, y1));
    phase_legend(area, (lx + 10, ly + 14), coords, p.pu.len())?;
    Ok(vec![frame])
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

/// The phase map's legend from `(lx, ly)` (pixels of `area`): the trajectory, the `periods`
/// stroboscopic points and, for the gap plane, the flanks.
fn phase_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (lx, ly): (i32, i32),
    coords: PhaseCoords,
    periods: usize,
) -> Result<(), ChartError> {
    area.draw(&PathElement::new(
        vec![(lx, ly), (lx + 22, ly)],
        TRACE.stroke_width(2),
    ))
    .map_err(backend)?;
    label(area, "trajectory (recorded window)", (lx + 28, ly), 13, INK)?;
    style::filled_box(area, (lx + 8, ly + 15), (lx + 14, ly + 21), STROBE)?;
    label(
        area,
        &format!("state at t = kT ({periods} periods)"),
        (lx + 28, ly + 18),
        13,
        INK,
    )?;
    if coords == PhaseCoords::Gap {
        label(
            area,
            "grey lines: flanks z = 0 and z = j",
            (lx + 28, ly + 36),
            13,
            INK,
        )?;
    }
    Ok(())
}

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
///    below and 8 % + 10 % above (legend room).
pub fn draw_poincare_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    maps: &Maps,
    period: f64,
) -> Result<Vec<PlotFrame>, ChartError> {
    check_maps(maps)?;
    style::check_size(area.dim_in_pixel(), (480, 240))?;
    if !(period.is_finite() && period > 0.0) {
        return Err(ChartError::Data(format!(
            "period must be greater than 0 s (got {period})"
        )));
    }
    area.fill(&WHITE).map_err(backend)?;
    let (w, _) = area.dim_in_pixel();
    let (left, right) = area.split_horizontally(w * 9 / 20);
    let section = draw_section(area, &left, maps)?;
    let impact_map = draw_impact_map(area, &right, maps, period)?;
    Ok(vec![section, impact_map])
}

/// The Poincaré section on `left` (part of `area`), with the number of distinct pixels drawn;
/// returns its frame in pixels of `area`.
fn draw_section<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    left: &DrawingArea<DB, Shift>,
    maps: &Maps,
) -> Result<PlotFrame, ChartError> {
    let (x0, x1) = padded(maps.poincare_z.iter().map(|a| a * MM), 0.15);
    let (y0, y1) = padded(maps.poincare_z_dot.iter().map(|a| a * MM), 0.15);
    let caption = format!("Poincaré section t = kT ({} points)", maps.poincare_z.len());
    let mut chart = Layout::analysis(16, 64).build(left, caption, x0..x1, y0..y1)?;
    let (x_desc, y_desc) = ("gap z (mm)", "gap rate ż (mm/s)");
    let section = PlotFrame::of(area, &chart, x_desc, y_desc);
    style::short_axes(&mut chart, x_desc, y_desc, (8, 8))?;
    let pts = maps
        .poincare_z
        .iter()
        .zip(&maps.poincare_z_dot)
        .map(|(a, b)| (a * MM, b * MM));
    let distinct = dots(left, &chart, pts, STROBE, 5)?;
    let (lx, ly) = style::pixel(left, &chart, (x0, y1));
    label(
        left,
        &format!("{distinct} distinct pixel(s): a period-n orbit shows n"),
        (lx + 8, ly + 12),
        12,
        INK,
    )?;
    Ok(section)
}

/// The impact map on `right` (part of `area`) over one `period` (s), with its flank legend;
/// returns its frame in pixels of `area`.
fn draw_impact_map<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    right: &DrawingArea<DB, Shift>,
    maps: &Maps,
    period: f64,
) -> Result<PlotFrame, ChartError> {
    let t_ms = period * 1e3;
    let (v0, v1) = padded(maps.impact_relative_speed.iter().map(|a| a * MM), 0.08);
    let v1 = v1 + 0.1 * (v1 - v0);
    let caption = format!("Impact map ({} impacts)", maps.impact_phase.len());
    let mut chart = Layout::analysis(16, 64).build(right, caption, 0.0..t_ms, v0..v1)?;
    let (x_desc, y_desc) = ("impact phase t mod T (ms)", "approach speed ẋ⁻ − ẏ (mm/s)");
    let impact_map = PlotFrame::of(area, &chart, x_desc, y_desc);
    style::short_axes(&mut chart, x_desc, y_desc, (8, 8))?;
    for (flank, colour) in [(0u8, IMPACT0), (1u8, IMPACT1)] {
        let pts = maps
            .impact_phase
            .iter()
            .zip(&maps.impact_relative_speed)
            .zip(&maps.impact_flank)
            .filter(|(_, &f)| f == flank)
            .map(|((p, s), _)| (p * 1e3, s * MM));
        dots(right, &chart, pts, colour, 4)?;
    }
    let (lx, ly) = style::pixel(right, &chart, (0.0, v1));
    let (lx, ly) = (lx + 10, ly + 12);
    for (k, (colour, text)) in [(IMPACT0, "flank 0 (z = 0)"), (IMPACT1, "flank 1 (z = j)")]
        .into_iter()
        .enumerate()
    {
        let x = lx + 150 * k as i32;
        style::filled_box(right, (x, ly - 3), (x + 6, ly + 3), colour)?;
        label(right, text, (x + 12, ly), 13, INK)?;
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
mod tests {
    use super::*;
    use crate::analysis::maps::maps;
    use crate::scenario::{preset, Scenario};
    use crate::solver::{simulate_with, Options};

    fn table1_maps() -> (Maps, Scenario) {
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
