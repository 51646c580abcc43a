//! The options every chart takes besides its data: a zoom window in display units, a caption
//! drawn under the chart, and for the charts that compare two designs the labels of design A and
//! design B (the B dataset itself is passed next to A, of the same type).
//!
//! Designs A and B are drawn in distinct colour-blind-safe styles: Okabe–Ito colours (blue and
//! vermillion) and, so that they differ without colour too, a solid against a dashed line and
//! circles against squares.

use super::style::{self, INK};
use super::ChartError;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

/// A zoom window in the chart's display units (what its axes show, the units of its
/// [`PlotFrame`](super::PlotFrame)s): each part, when given, replaces the chart's own range of
/// that axis. Data outside the window are clipped, not drawn over the axes.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Window {
    /// Horizontal axis from `.0` to `.1` (`.0 < .1`, both finite), display units.
    pub x: Option<(f64, f64)>,
    /// Vertical axis from `.0` to `.1` (`.0 < .1`, both finite), display units.
    pub y: Option<(f64, f64)>,
}

impl Window {
    /// Checks that every given part is finite and increasing; the error names `range.x` or
    /// `range.y`.
    pub fn check(&self) -> Result<(), ChartError> {
        for (name, part) in [("range.x", self.x), ("range.y", self.y)] {
            if let Some((lo, hi)) = part {
                if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                    return Err(ChartError::Data(format!(
                        "{name} must be two finite numbers [min, max] with min < max \
                         (got [{lo}, {hi}])"
                    )));
                }
            }
        }
        Ok(())
    }

    /// The chart's own ranges `x` × `y` with the window's parts put in their place.
    pub(crate) fn apply(&self, x: (f64, f64), y: (f64, f64)) -> ((f64, f64), (f64, f64)) {
        (self.x.unwrap_or(x), self.y.unwrap_or(y))
    }
}

/// The options of a chart: see the module docs. `Default` is no zoom, no caption and the labels
/// `A` and `B`.
#[derive(Debug, Clone, PartialEq)]
pub struct ChartOptions {
    /// The zoom window, display units.
    pub range: Window,
    /// A caption drawn under the chart (for example the scenario, for a PNG in a report).
    pub caption: Option<String>,
    /// Legend names of design A and design B, used when a B dataset is drawn.
    pub labels: [String; 2],
}

impl Default for ChartOptions {
    fn default() -> Self {
        ChartOptions {
            range: Window::default(),
            caption: None,
            labels: ["A".into(), "B".into()],
        }
    }
}

/// The look of one design: colour, whether its lines are dashed, and its marker shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Design {
    /// Line and marker colour.
    pub colour: RGBColor,
    /// Lines dashed (B) or solid (A).
    pub dashed: bool,
    /// Markers are squares (B) or circles (A).
    pub square: bool,
}

/// Okabe–Ito blue, design A: solid lines, circles.
pub(crate) const DESIGN_A: Design = Design {
    colour: RGBColor(0, 114, 178),
    dashed: false,
    square: false,
};
/// Okabe–Ito vermillion, design B: dashed lines, squares.
pub(crate) const DESIGN_B: Design = Design {
    colour: RGBColor(213, 94, 0),
    dashed: true,
    square: true,
};

impl Design {
    /// The design's style for design index 0 (A) or 1 (B).
    pub(crate) fn of(index: usize) -> Design {
        if index == 0 {
            DESIGN_A
        } else {
            DESIGN_B
        }
    }
}

/// Font size of the caption under a chart, px.
const CAPTION_PX: u32 = 12;

/// The start every chart with options shares: `opts.range` checked, `area` filled white, the
/// caption drawn under it, and the part above it (see [`captioned`]) checked against
/// [`style::MIN_CHART`]; returns that part for the chart.
pub(crate) fn prepare<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    opts: &ChartOptions,
) -> Result<DrawingArea<DB, Shift>, ChartError> {
    opts.range.check()?;
    area.fill(&WHITE).map_err(style::backend)?;
    let area = captioned(area, opts.caption.as_deref())?;
    style::check_size(area.dim_in_pixel(), style::MIN_CHART)?;
    Ok(area)
}

/// Draws `caption` (if any) centred under `area`, wrapped into lines that fit its width, and
/// returns the part of `area` above it for the chart (the whole area without a caption). The
/// returned area has the same origin as `area`, so frames measured on either agree.
pub(crate) fn captioned<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    caption: Option<&str>,
) -> Result<DrawingArea<DB, Shift>, ChartError> {
    let Some(caption) = caption.filter(|c| !c.trim().is_empty()) else {
        return Ok(area.clone());
    };
    let (w, h) = area.dim_in_pixel();
    let char_px = f64::from(CAPTION_PX) * 0.55;
    let per_line = ((f64::from(w) - 16.0) / char_px).max(8.0) as usize;
    let lines = wrap(caption, per_line);
    // At most a third of the picture for the caption: further lines are cut with an ellipsis.
    let max_lines = ((h / 3) / (CAPTION_PX + 3)).max(1) as usize;
    let mut shown: Vec<String> = lines.iter().take(max_lines).cloned().collect();
    if lines.len() > max_lines {
        if let Some(last) = shown.last_mut() {
            last.push('…');
        }
    }
    let strip = shown.len() as u32 * (CAPTION_PX + 3) + 6;
    let (top, bottom) = area.split_vertically(h.saturating_sub(strip));
    for (i, line) in shown.iter().enumerate() {
        let y = 3 + i as i32 * (CAPTION_PX as i32 + 3);
        style::text(
            &bottom,
            line,
            (w as i32 / 2, y),
            CAPTION_PX,
            INK,
            (HPos::Center, VPos::Top),
        )?;
    }
    Ok(top)
}

/// Splits `text` into lines of at most `per_line` characters at spaces (a longer word is cut).
pub(crate) fn wrap(text: &str, per_line: usize) -> Vec<String> {
    let per_line = per_line.max(1);
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let mut word: Vec<char> = word.chars().collect();
        while word.len() > per_line {
            if !line.is_empty() {
                lines.push(std::mem::take(&mut line));
            }
            lines.push(word.drain(..per_line).collect());
        }
        let word: String = word.into_iter().collect();
        let needed = line.chars().count() + usize::from(!line.is_empty()) + word.chars().count();
        if needed > per_line && !line.is_empty() {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(&word);
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// Clips the polyline `points` (display units) to the box `x` × `y`: the parts inside, each a
/// polyline, cut exactly where a segment crosses the box's edge (Liang–Barsky).
pub(crate) fn clip_polyline(
    points: &[(f64, f64)],
    x: (f64, f64),
    y: (f64, f64),
) -> Vec<Vec<(f64, f64)>> {
    let mut parts: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut current: Vec<(f64, f64)> = Vec::new();
    for w in points.windows(2) {
        match clip_segment(w[0], w[1], x, y) {
            Some((a, b)) => {
                if current.last() != Some(&a) {
                    if current.len() > 1 {
                        parts.push(std::mem::take(&mut current));
                    }
                    current.clear();
                    current.push(a);
                }
                current.push(b);
                if b != w[1] {
                    parts.push(std::mem::take(&mut current));
                }
            }
            None => {
                if current.len() > 1 {
                    parts.push(std::mem::take(&mut current));
                }
                current.clear();
            }
        }
    }
    if current.len() > 1 {
        parts.push(current);
    }
    if points.len() == 1 && inside(points[0], x, y) {
        parts.push(points.to_vec());
    }
    parts
}

/// Whether `p` lies in the box `x` × `y`, edges included.
pub(crate) fn inside(p: (f64, f64), x: (f64, f64), y: (f64, f64)) -> bool {
    p.0 >= x.0 && p.0 <= x.1 && p.1 >= y.0 && p.1 <= y.1
}

/// The part of the segment `a`–`b` inside the box, or `None`.
fn clip_segment(
    a: (f64, f64),
    b: (f64, f64),
    x: (f64, f64),
    y: (f64, f64),
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (p, q) in [
        (-dx, a.0 - x.0),
        (dx, x.1 - a.0),
        (-dy, a.1 - y.0),
        (dy, y.1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| {
        if t == 0.0 {
            a
        } else if t == 1.0 {
            b
        } else {
            (a.0 + t * dx, a.1 + t * dy)
        }
    };
    Some((at(t0), at(t1)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_window_part_replaces_only_its_axis_and_bad_parts_are_named() {
        let w = Window {
            x: Some((1.0, 2.0)),
            y: None,
        };
        assert_eq!(w.apply((0.0, 10.0), (-1.0, 1.0)), ((1.0, 2.0), (-1.0, 1.0)));
        assert!(w.check().is_ok());
        let bad = Window {
            x: None,
            y: Some((3.0, 3.0)),
        };
        let e = bad.check().expect_err("empty y");
        assert!(e.to_string().contains("range.y"), "{e}");
        let nan = Window {
            x: Some((f64::NAN, 1.0)),
            y: None,
        };
        assert!(nan
            .check()
            .expect_err("NaN")
            .to_string()
            .contains("range.x"));
    }

    #[test]
    fn clipping_keeps_the_inside_and_cuts_on_the_edges() {
        let b = ((0.0, 10.0), (0.0, 10.0));
        // A line from outside left to outside right through the box: one part from x = 0 to 10.
        let parts = clip_polyline(&[(-5.0, 5.0), (15.0, 5.0)], b.0, b.1);
        assert_eq!(parts, vec![vec![(0.0, 5.0), (10.0, 5.0)]]);
        // In, out, in again: two parts, each ending on the top edge y = 10.
        let parts = clip_polyline(&[(2.0, 5.0), (4.0, 15.0), (6.0, 5.0)], b.0, b.1);
        assert_eq!(parts.len(), 2);
        assert_eq!(parts[0], vec![(2.0, 5.0), (3.0, 10.0)]);
        assert_eq!(parts[1], vec![(5.0, 10.0), (6.0, 5.0)]);
        // Every clipped point lies inside the box.
        for p in parts.iter().flatten() {
            assert!(inside(*p, b.0, b.1));
        }
        // Wholly outside: nothing.
        assert!(clip_polyline(&[(20.0, 20.0), (30.0, 25.0)], b.0, b.1).is_empty());
    }

    #[test]
    fn captions_wrap_at_spaces_within_the_width() {
        let lines = wrap("table1 preset, j = 0.15 mm, 1500 rpm, drag 0.2 N", 16);
        assert!(lines.iter().all(|l| l.chars().count() <= 16), "{lines:?}");
        assert_eq!(
            lines.join(" "),
            "table1 preset, j = 0.15 mm, 1500 rpm, drag 0.2 N"
        );
        assert_eq!(wrap("abcdefghij", 4), vec!["abcd", "efgh", "ij"]);
    }

    #[test]
    fn designs_differ_in_colour_dash_and_marker() {
        assert_ne!(DESIGN_A.colour, DESIGN_B.colour);
        assert_ne!(DESIGN_A.dashed, DESIGN_B.dashed);
        assert_ne!(DESIGN_A.square, DESIGN_B.square);
    }
}
