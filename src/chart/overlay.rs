//! Continued branches of periodic orbits as the charts draw them (docs/model.md section 3,
//! "Periodic orbits and continuation"): the data a continuation result gives the bifurcation
//! diagram's overlay and the multipliers chart, the markers of the bifurcation kinds and the
//! line styles of stable and unstable orbits.
//!
//! The data deserialise from the continuation result's JSON (`branches[].points[]` with
//! `value`, `stable`, `intensities`, `x`, `multipliers`; `bifurcations[]` with `kind`, `value`,
//! `period`, `branch`, `multipliers`); other fields are ignored. Kinds are the result's names
//! (`period_doubling`, `fold`, `neimark_sacker`, `grazing`, `sticking`), so the charts do not
//! depend on the orbit module.

use super::style::{backend, short, Xy, INK};
use super::ChartError;
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;

/// One point of a continued branch, as the charts need it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ContinuedPoint {
    /// Parameter value, SI.
    pub value: f64,
    /// Whether both multipliers lie strictly inside the unit circle.
    pub stable: bool,
    /// The orbit's impact intensities over one orbit period nT, N·s (one per impact).
    #[serde(default)]
    pub intensities: Vec<f64>,
    /// The idler displacement at the same impacts, m.
    #[serde(default)]
    pub x: Vec<f64>,
    /// The two Floquet multipliers as `[re, im]`.
    #[serde(default)]
    pub multipliers: Option<[[f64; 2]; 2]>,
}

/// A continued branch.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ContinuedBranch {
    /// The orbit's period n, in excitation periods.
    pub period: u32,
    /// Its points in continuation order (the parameter may go back and forth at folds).
    pub points: Vec<ContinuedPoint>,
}

/// A located bifurcation.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ContinuedBifurcation {
    /// `period_doubling`, `fold`, `neimark_sacker`, `grazing` or `sticking`.
    pub kind: String,
    /// Parameter value, SI.
    pub value: f64,
    /// Period n of the orbit it was found on.
    pub period: u32,
    /// Index of that branch in `branches`.
    pub branch: usize,
    /// The multipliers there, `[re, im]`.
    #[serde(default)]
    pub multipliers: Option<[[f64; 2]; 2]>,
}

/// A continuation result as the charts need it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct Continued {
    /// The branches.
    pub branches: Vec<ContinuedBranch>,
    /// The bifurcations located on them.
    #[serde(default)]
    pub bifurcations: Vec<ContinuedBifurcation>,
}

/// Line colour of stable orbits (solid).
pub const STABLE: RGBColor = RGBColor(0, 0, 0);
/// Line colour of unstable orbits (dashed).
pub const UNSTABLE: RGBColor = RGBColor(105, 105, 105);
/// Dash and gap of the unstable lines, px.
pub const DASH: (f64, f64) = (6.0, 4.0);

/// The bifurcation kinds: name, short label, words, marker colour (Okabe–Ito, colour-blind-safe)
/// and marker shape; each kind also has its own shape, so colour is never the only cue.
pub const KINDS: [Kind; 5] = [
    (
        "period_doubling",
        "PD",
        "period doubling (μ = −1)",
        RGBColor(213, 94, 0),
        Shape::Circle,
    ),
    (
        "fold",
        "fold",
        "fold (μ = +1)",
        RGBColor(0, 158, 115),
        Shape::TriangleUp,
    ),
    (
        "neimark_sacker",
        "NS",
        "Neimark–Sacker (|μ| = 1)",
        RGBColor(204, 121, 167),
        Shape::Diamond,
    ),
    (
        "grazing",
        "graze",
        "grazing",
        RGBColor(86, 180, 233),
        Shape::Square,
    ),
    (
        "sticking",
        "stick",
        "onset of sticking",
        RGBColor(240, 228, 66),
        Shape::TriangleDown,
    ),
];

/// A bifurcation kind on the charts: its name in the result, short label, words, marker colour
/// and shape.
pub type Kind = (&'static str, &'static str, &'static str, RGBColor, Shape);

/// A marker's shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// A disc.
    Circle,
    /// A triangle pointing up.
    TriangleUp,
    /// A triangle pointing down.
    TriangleDown,
    /// A square standing on a corner.
    Diamond,
    /// A square.
    Square,
}

/// The entry of `kind` in [`KINDS`].
pub(crate) fn kind_of(kind: &str) -> Option<&'static Kind> {
    KINDS.iter().find(|k| k.0 == kind)
}

impl Continued {
    /// Checks finite values, known kinds, branch indices and equal lengths of `intensities` and
    /// `x`; the error names the field (`continuation.branches[0].points[3]`).
    pub fn check(&self) -> Result<(), ChartError> {
        for (b, br) in self.branches.iter().enumerate() {
            for (i, p) in br.points.iter().enumerate() {
                let finite = p.value.is_finite()
                    && p.intensities.iter().chain(&p.x).all(|v| v.is_finite())
                    && p.multipliers
                        .is_none_or(|m| m.iter().flatten().all(|v| !v.is_nan()));
                if !finite || p.intensities.len() != p.x.len() {
                    return Err(ChartError::Data(format!(
                        "continuation.branches[{b}].points[{i}]: value, intensities and x must be finite, intensities and x of equal lengths"
                    )));
                }
            }
        }
        for (k, bif) in self.bifurcations.iter().enumerate() {
            if kind_of(&bif.kind).is_none() {
                return Err(ChartError::Data(format!(
                    "continuation.bifurcations[{k}].kind must be one of period_doubling, fold, neimark_sacker, grazing, sticking (got `{}`)",
                    bif.kind
                )));
            }
            if !bif.value.is_finite() || bif.branch >= self.branches.len() {
                return Err(ChartError::Data(format!(
                    "continuation.bifurcations[{k}]: value must be finite and branch an index of branches"
                )));
            }
        }
        Ok(())
    }
}

/// The label of a bifurcation on a chart: its short kind and its value in display units
/// (`PD 2.09`).
pub(crate) fn bifurcation_label(b: &ContinuedBifurcation, scale: f64) -> String {
    let short_kind = kind_of(&b.kind).map_or("?", |k| k.1);
    format!("{short_kind} {}", short(b.value * scale))
}

/// Draws the marker of `kind` centred on pixel `(x, y)` of `area`, `r` px from centre to edge,
/// filled with the kind's colour and outlined in ink.
pub(crate) fn marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    kind: &str,
    (x, y): (i32, i32),
    r: i32,
) -> Result<(), ChartError> {
    let Some(&(_, _, _, colour, shape)) = kind_of(kind) else {
        return Ok(());
    };
    let outline = INK.stroke_width(1);
    let poly = |pts: Vec<(i32, i32)>| -> Result<(), ChartError> {
        area.draw(&Polygon::new(pts.clone(), colour.filled()))
            .map_err(backend)?;
        let mut closed = pts;
        closed.push(closed[0]);
        area.draw(&PathElement::new(closed, outline))
            .map_err(backend)
    };
    match shape {
        Shape::Circle => {
            area.draw(&Circle::new((x, y), r, colour.filled()))
                .map_err(backend)?;
            area.draw(&Circle::new((x, y), r, outline)).map_err(backend)
        }
        Shape::TriangleUp => poly(vec![(x, y - r), (x + r, y + r), (x - r, y + r)]),
        Shape::TriangleDown => poly(vec![(x, y + r), (x + r, y - r), (x - r, y - r)]),
        Shape::Diamond => poly(vec![(x, y - r), (x + r, y), (x, y + r), (x - r, y)]),
        Shape::Square => poly(vec![
            (x - r, y - r),
            (x + r, y - r),
            (x + r, y + r),
            (x - r, y + r),
        ]),
    }
}

/// Draws the segment from pixel `a` to `b` of `area`: solid in [`STABLE`] when `stable`, else
/// dashed ([`DASH`]) in [`UNSTABLE`], 2 px wide.
pub(crate) fn segment<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    a: (i32, i32),
    b: (i32, i32),
    stable: bool,
) -> Result<(), ChartError> {
    if stable {
        return area
            .draw(&PathElement::new(vec![a, b], STABLE.stroke_width(2)))
            .map_err(backend);
    }
    let (dx, dy) = (f64::from(b.0 - a.0), f64::from(b.1 - a.1));
    let len = dx.hypot(dy);
    let at = |s: f64| {
        let t = if len > 0.0 { s / len } else { 0.0 };
        (a.0 + (t * dx).round() as i32, a.1 + (t * dy).round() as i32)
    };
    let mut s = 0.0;
    while s < len || (len == 0.0 && s == 0.0) {
        let e = (s + DASH.0).min(len);
        area.draw(&PathElement::new(
            vec![at(s), at(e)],
            UNSTABLE.stroke_width(2),
        ))
        .map_err(backend)?;
        s += DASH.0 + DASH.1;
        if len == 0.0 {
            break;
        }
    }
    Ok(())
}

/// The overlay's lines on the bifurcation diagram `chart` (built on `area`): per branch, per
/// pair of consecutive points with the same number of impacts, one segment per impact index from
/// `(value · scale, y_a[k])` to `(value' · scale, y_b[k])`, `y` from `values` (the quantity the
/// diagram plots, display units); solid when both ends are stable, dashed otherwise. Segments
/// with an end outside the chart's ranges are left out. Returns the number of segments drawn
/// (solid, dashed).
pub(crate) fn draw_lines<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &ChartContext<'_, DB, Xy>,
    data: &Continued,
    scale: f64,
    values: &dyn Fn(&ContinuedPoint) -> Vec<f64>,
) -> Result<(usize, usize), ChartError> {
    let (xr, yr) = (chart.x_range(), chart.y_range());
    let inside = |(x, y): (f64, f64)| x >= xr.start && x <= xr.end && y >= yr.start && y <= yr.end;
    let (mut solid, mut dashed) = (0, 0);
    for br in &data.branches {
        for pair in br.points.windows(2) {
            let (a, b) = (&pair[0], &pair[1]);
            let (ya, yb) = (values(a), values(b));
            if ya.len() != yb.len() {
                continue;
            }
            let stable = a.stable && b.stable;
            for (&y0, &y1) in ya.iter().zip(&yb) {
                let (p, q) = ((a.value * scale, y0), (b.value * scale, y1));
                if !(inside(p) && inside(q)) {
                    continue;
                }
                let (pa, pb) = (
                    super::style::pixel(area, chart, p),
                    super::style::pixel(area, chart, q),
                );
                segment(area, pa, pb, stable)?;
                if stable {
                    solid += 1;
                } else {
                    dashed += 1;
                }
            }
        }
    }
    Ok((solid, dashed))
}

/// Where a bifurcation lies on the diagram: on its branch, between the two consecutive points
/// whose values bracket it (linearly in the value, impact by impact, when both have the same
/// number of impacts), else at the branch point nearest in value; one `y` per impact (display
/// units, from `values`). Empty when the branch has no points.
pub(crate) fn bifurcation_ys(
    data: &Continued,
    b: &ContinuedBifurcation,
    values: &dyn Fn(&ContinuedPoint) -> Vec<f64>,
) -> Vec<f64> {
    let Some(br) = data.branches.get(b.branch) else {
        return Vec::new();
    };
    let v = b.value;
    for pair in br.points.windows(2) {
        let (p, q) = (&pair[0], &pair[1]);
        let (lo, hi) = (p.value.min(q.value), p.value.max(q.value));
        let (yp, yq) = (values(p), values(q));
        if v >= lo && v <= hi && yp.len() == yq.len() && !yp.is_empty() {
            let t = if q.value != p.value {
                (v - p.value) / (q.value - p.value)
            } else {
                0.0
            };
            return yp.iter().zip(&yq).map(|(a, c)| a + t * (c - a)).collect();
        }
    }
    br.points
        .iter()
        .min_by(|p, q| (p.value - v).abs().total_cmp(&(q.value - v).abs()))
        .map(values)
        .unwrap_or_default()
}
