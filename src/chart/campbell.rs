//! The Campbell (waterfall) chart of a run-up: the amplitude spectrum of an idler's motion or of
//! its impact sequence against engine speed (rpm, across) and frequency (Hz, up) as a colour map
//! with a colour bar, in dB relative to the largest amplitude (down to [`DB_FLOOR`]) or linear in
//! the result's unit, and the engine-order lines f = order · rpm / 60 drawn and labelled.
//!
//! The data are a run-up result's `campbell` object (docs/formats.md, "Run-up document"): `rpm`,
//! `frequency_hz` (one grid for every rpm, or one grid per rpm), `amplitude` (one row per rpm,
//! one value per frequency), `unit`, `signal` and the engine `orders`.

use super::options::ChartOptions;
use super::style::{self, backend, text, Layout, INK};
use super::{ChartError, PlotFrame};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};
use serde::Deserialize;

/// The bottom of the dB scale, dB relative to the largest amplitude.
pub const DB_FLOOR: f64 = -60.0;
/// The engine-order lines' colour.
pub const ORDER_LINE: RGBColor = RGBColor(255, 255, 255);
/// Width of the colour-bar column, px.
const BAR_WIDTH: u32 = 120;

/// The frequency grid: one for every rpm, or one per rpm.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum FrequencyGrid {
    /// The same frequencies, Hz, at every rpm.
    Common(Vec<f64>),
    /// The frequencies, Hz, of each rpm.
    PerRpm(Vec<Vec<f64>>),
}

/// The chart's data (a run-up result's `campbell`; other fields are ignored).
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct CampbellData {
    /// Engine speeds, rpm.
    pub rpm: Vec<f64>,
    /// The frequencies, Hz.
    pub frequency_hz: FrequencyGrid,
    /// Amplitudes, one row per rpm, one value per frequency of that rpm, in `unit`.
    pub amplitude: Vec<Vec<f64>>,
    /// The amplitudes' SI unit (`m`, `N·s`, …).
    #[serde(default)]
    pub unit: Option<String>,
    /// What was analysed (`displacement` or `impacts`).
    #[serde(default)]
    pub signal: Option<String>,
    /// Engine orders (per revolution) drawn as lines f = order · rpm / 60.
    #[serde(default)]
    pub orders: Vec<f64>,
}

/// The colour scale.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CampbellScale {
    /// dB relative to the largest amplitude, from [`DB_FLOOR`] to 0.
    Db,
    /// Linear, from 0 to the largest amplitude, in the data's unit.
    Linear,
}

impl CampbellScale {
    /// The scale named `"db"` or `"linear"`.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "db" => Some(CampbellScale::Db),
            "linear" => Some(CampbellScale::Linear),
            _ => None,
        }
    }
}

impl CampbellData {
    /// The frequencies of row `k`.
    fn freqs(&self, k: usize) -> &[f64] {
        match &self.frequency_hz {
            FrequencyGrid::Common(f) => f,
            FrequencyGrid::PerRpm(f) => &f[k],
        }
    }

    /// Checks shapes and values: at least one rpm, rows matching their grids, finite positive
    /// rpm, finite non-negative frequencies increasing within a row, amplitudes finite and ≥ 0,
    /// orders finite and positive.
    pub fn check(&self) -> Result<(), ChartError> {
        let n = self.rpm.len();
        let bad = |m: String| Err(ChartError::Data(m));
        if n == 0 || self.amplitude.len() != n {
            return bad(format!(
                "amplitude must have one row per rpm ({n} rpm, {} rows), at least one",
                self.amplitude.len()
            ));
        }
        if let FrequencyGrid::PerRpm(f) = &self.frequency_hz {
            if f.len() != n {
                return bad("frequency_hz must have one grid per rpm".into());
            }
        }
        if self.rpm.iter().any(|r| !r.is_finite() || *r <= 0.0) {
            return bad("rpm must be finite and positive".into());
        }
        for k in 0..n {
            let f = self.freqs(k);
            if f.is_empty() || self.amplitude[k].len() != f.len() {
                return bad(format!(
                    "amplitude[{k}] must have one value per frequency ({} frequencies, {} values)",
                    f.len(),
                    self.amplitude[k].len()
                ));
            }
            if f.iter().any(|v| !v.is_finite() || *v < 0.0) || f.windows(2).any(|w| w[1] <= w[0]) {
                return bad(format!(
                    "frequency_hz of rpm {k} must be finite, ≥ 0, increasing"
                ));
            }
            if self.amplitude[k].iter().any(|a| !a.is_finite() || *a < 0.0) {
                return bad(format!("amplitude[{k}] must be finite and ≥ 0"));
            }
        }
        if self.orders.iter().any(|o| !o.is_finite() || *o <= 0.0) {
            return bad("orders must be finite and positive".into());
        }
        Ok(())
    }
}

/// Cell edges around sorted centres `v`: midpoints between neighbours, half a step beyond the
/// ends (±5 % of a single value, ±0.5 at 0).
fn cell_edges(v: &[f64]) -> Vec<f64> {
    if v.len() == 1 {
        let h = if v[0] == 0.0 { 0.5 } else { 0.05 * v[0].abs() };
        return vec![v[0] - h, v[0] + h];
    }
    let mut e = Vec::with_capacity(v.len() + 1);
    e.push(v[0] - (v[1] - v[0]) / 2.0);
    e.extend(v.windows(2).map(|w| (w[0] + w[1]) / 2.0));
    let n = v.len();
    e.push(v[n - 1] + (v[n - 1] - v[n - 2]) / 2.0);
    e
}

/// Where the order line `order` leaves the plot `[x0, x1] × [y0, y1]` (rpm, Hz): its end points,
/// or `None` when it does not cross the plot.
pub fn order_segment(
    order: f64,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
) -> Option<[(f64, f64); 2]> {
    let f = |rpm: f64| order * rpm / 60.0;
    let rpm_at = |hz: f64| hz * 60.0 / order;
    let a = x0.max(rpm_at(y0));
    let b = x1.min(rpm_at(y1));
    (a < b).then(|| [(a, f(a)), (b, f(b))])
}

/// An order as written on its line: `2`, `1.5`, `0.25` (up to 3 decimals, no trailing zeros).
pub fn order_text(o: f64) -> String {
    let t = format!("{o:.3}");
    t.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// Draws the Campbell chart.
///
/// Returns one [`PlotFrame`] (the map, without the colour-bar column), in pixels of `area`: `x`
/// engine speed in **rpm**, `y` frequency in **Hz**, each over the cells' outer edges (half a step
/// beyond the end values, frequencies from no less than 0). The cell of rpm `k` and frequency `j`
/// spans the midpoints to its neighbours. Order `o` is the line from (rpm, o · rpm / 60) inside
/// the frame, labelled `order o` at its upper end.
pub fn draw_campbell<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    d: &CampbellData,
    scale: CampbellScale,
) -> Result<Vec<PlotFrame>, ChartError> {
    draw_campbell_with(area, d, scale, &ChartOptions::default())
}

/// [`draw_campbell`] with the chart options: `opts.range` zooms the first plot (display units of its
/// frame), `opts.caption` is written under the chart.
pub fn draw_campbell_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    d: &CampbellData,
    scale: CampbellScale,
    opts: &ChartOptions,
) -> Result<Vec<PlotFrame>, ChartError> {
    let area = &super::options::prepare(area, opts)?;
    d.check()?;
    let mut order: Vec<usize> = (0..d.rpm.len()).collect();
    order.sort_by(|&a, &b| d.rpm[a].total_cmp(&d.rpm[b]));
    let rpm: Vec<f64> = order.iter().map(|&k| d.rpm[k]).collect();
    let xe = cell_edges(&rpm);
    let (x0, x1) = (xe[0], xe[xe.len() - 1]);
    let fe: Vec<Vec<f64>> = (0..d.rpm.len()).map(|k| cell_edges(d.freqs(k))).collect();
    let y0 = fe
        .iter()
        .map(|e| e[0])
        .fold(f64::INFINITY, f64::min)
        .max(0.0);
    let y1 = fe
        .iter()
        .map(|e| e[e.len() - 1])
        .fold(f64::NEG_INFINITY, f64::max);
    let top = d.amplitude.iter().flatten().fold(0.0f64, |m, a| m.max(*a));
    let t_of = |a: f64| match scale {
        CampbellScale::Linear if top > 0.0 => a / top,
        CampbellScale::Db if top > 0.0 && a > 0.0 => {
            ((20.0 * (a / top).log10() - DB_FLOOR) / -DB_FLOOR).clamp(0.0, 1.0)
        }
        _ => 0.0,
    };
    area.fill(&WHITE).map_err(backend)?;
    let (w, h) = area.dim_in_pixel();
    let (plot, bar) = area.split_horizontally(w - BAR_WIDTH.min(w * 2 / 5));
    let what = match d.signal.as_deref() {
        Some("impacts") => "impact sequence",
        Some("displacement") => "idler displacement",
        _ => "idler",
    };
    let caption = format!("Campbell diagram: spectrum of the {what} against engine speed");
    let mut chart =
        Layout::analysis(16, 70).build_in(&plot, caption, x0..x1, y0..y1, &opts.range)?;
    let (x_desc, y_desc) = ("engine speed (rpm)", "frequency (Hz)");
    let frame = PlotFrame::of(area, &chart, x_desc, y_desc);
    let fmt = |v: &f64| style::short(*v);
    style::axes(&mut chart, x_desc, y_desc)
        .disable_mesh()
        .x_labels(style::fit_ticks(10, frame.width, 64.0))
        .y_labels(style::fit_ticks(8, frame.height, 28.0))
        .x_label_formatter(&fmt)
        .y_label_formatter(&fmt)
        .draw()
        .map_err(backend)?;
    for (col, &k) in order.iter().enumerate() {
        let (a, b) = (xe[col], xe[col + 1]);
        let cells = d.amplitude[k].iter().enumerate().map(|(j, &v)| {
            Rectangle::new(
                [(a, fe[k][j].max(y0)), (b, fe[k][j + 1])],
                style::sequential(t_of(v)).filled(),
            )
        });
        chart.draw_series(cells).map_err(backend)?;
    }
    for &o in &d.orders {
        if let Some(seg) = order_segment(o, (x0, x1), (y0, y1)) {
            chart
                .draw_series(LineSeries::new(seg, ORDER_LINE.stroke_width(2)))
                .map_err(backend)?;
            let (px, py) = style::pixel(area, &chart, seg[1]);
            let name = format!("order {}", order_text(o));
            text(
                area,
                &name,
                (px - 4, py + 4),
                12,
                ORDER_LINE,
                (HPos::Right, VPos::Top),
            )?;
        }
    }
    let unit = d.unit.as_deref().unwrap_or("-");
    let (title, lo, hi) = match scale {
        CampbellScale::Db => (format!("dB re max ({unit})"), DB_FLOOR, 0.0),
        CampbellScale::Linear => (
            format!("amplitude ({unit})"),
            0.0,
            top.max(f64::MIN_POSITIVE),
        ),
    };
    let bar_h = (h as i32 - 120).max(60);
    style::label(&bar, &title, (8, 40), 12, INK)?;
    let format = |v: f64| style::short(v);
    style::colour_bar(
        &bar,
        (12, 60),
        (18, bar_h),
        (lo, hi),
        &style::sequential,
        &format,
    )?;
    Ok(vec![frame])
}

/// The Campbell chart as SVG text.
#[cfg(not(target_arch = "wasm32"))]
pub fn campbell_svg(
    d: &CampbellData,
    scale: CampbellScale,
    width: u32,
    height: u32,
) -> Result<String, ChartError> {
    style::svg_of(width, height, |root| draw_campbell(root, d, scale))
}

#[cfg(all(test, not(target_arch = "wasm32")))]
pub(crate) mod tests {
    use super::*;
    use crate::chart::testing::{check_frame, elements, hex, near, num, points};

    /// 1200 … 3000 rpm in 7 steps, 0 … 200 Hz in 2 Hz bins; each row has a peak at the
    /// firing frequency 2 · rpm / 60.
    pub(crate) fn data() -> CampbellData {
        let rpm: Vec<f64> = (0..7).map(|k| 1200.0 + 300.0 * f64::from(k)).collect();
        let f: Vec<f64> = (0..=100).map(|j| 2.0 * f64::from(j)).collect();
        let amplitude = rpm
            .iter()
            .map(|r| {
                let peak = 2.0 * r / 60.0;
                f.iter()
                    .map(|v| if (v - peak).abs() < 1.0 { 1e-4 } else { 1e-7 })
                    .collect()
            })
            .collect();
        CampbellData {
            rpm,
            frequency_hz: FrequencyGrid::Common(f),
            amplitude,
            unit: Some("m".into()),
            signal: Some("displacement".into()),
            orders: vec![2.0, 4.0, 6.0],
        }
    }

    #[test]
    fn order_lines_have_slope_order_over_60_and_the_map_has_its_units() {
        let d = data();
        let mut svg = String::new();
        let frames = {
            let root =
                plotters_svg::SVGBackend::with_string(&mut svg, (900, 460)).into_drawing_area();
            draw_campbell(&root, &d, CampbellScale::Db).expect("draws")
        };
        let f = &frames[0];
        check_frame(f, (900, 460));
        assert_eq!(
            (f.x_label.as_str(), f.y_label.as_str()),
            ("engine speed (rpm)", "frequency (Hz)")
        );
        assert!(
            (f.x.0 - 1050.0).abs() < 1e-9 && (f.x.1 - 3150.0).abs() < 1e-9,
            "{f:?}"
        );
        assert_eq!(f.y.0, 0.0);
        let white: Vec<Vec<(f64, f64)>> = elements(&svg, "polyline")
            .into_iter()
            .filter(|e| e.get("stroke") == Some(&hex(ORDER_LINE)))
            .map(|e| points(&e))
            .collect();
        assert_eq!(white.len(), 3, "one line per order");
        for (line, order) in white.iter().zip([2.0, 4.0, 6.0]) {
            for p in line {
                let (rpm, hz) = f.to_data(*p);
                // A pixel is ~3 rpm and ~0.5 Hz: the line is on f = order · rpm / 60.
                assert!(
                    (hz - order * rpm / 60.0).abs() < 0.6 + order * 3.0 / 60.0,
                    "order {order}: {rpm} rpm, {hz} Hz"
                );
            }
        }
        for t in ["order 2", "order 4", "order 6", "dB re max (m)", "-60.0"] {
            assert!(svg.contains(t), "missing {t:?}");
        }
        assert!(
            !svg.contains("order 2.0"),
            "orders are written as 2, not 2.00"
        );
        // The brightest cell (0 dB) at the firing frequency: at 1200 rpm, 40 Hz, from 1050 rpm.
        let top = hex(style::sequential(1.0));
        let rects = elements(&svg, "rect");
        assert!(rects
            .iter()
            .any(|r| r.get("fill") == Some(&top)
                && near(f, (1050.0, 41.0), (num(r, "x"), num(r, "y")))));
    }

    #[test]
    fn linear_scale_per_rpm_grids_and_bad_data() {
        let mut d = data();
        let g: Vec<Vec<f64>> = (0..7)
            .map(|_| (0..=100).map(|j| 2.0 * f64::from(j)).collect())
            .collect();
        d.frequency_hz = FrequencyGrid::PerRpm(g);
        for (w, h) in [(240, 160), (320, 200), (360, 240), (480, 320), (1600, 900)] {
            // issue 17: every chart draws from a phone's column up
            for (scale, unit) in [
                (CampbellScale::Linear, "amplitude (m)"),
                (CampbellScale::Db, "dB re max (m)"),
            ] {
                let svg =
                    campbell_svg(&d, scale, w, h).unwrap_or_else(|e| panic!("{w} x {h}: {e}"));
                // The colour bar's unit clear of its top tick label.
                crate::chart::testing::check_text_clear(&svg, unit, (w, h));
            }
        }
        let svg = campbell_svg(&d, CampbellScale::Linear, 900, 460).expect("draws");
        assert!(svg.contains("amplitude (m)"));
        let mut bad = data();
        bad.amplitude[3].pop();
        let e = campbell_svg(&bad, CampbellScale::Db, 900, 460).expect_err("short row");
        assert!(e.to_string().contains("amplitude[3]"), "{e}");
        let mut bad = data();
        bad.amplitude[0][0] = f64::NAN;
        assert!(campbell_svg(&bad, CampbellScale::Db, 900, 460).is_err());
        let mut bad = data();
        bad.orders.push(-1.0);
        assert!(campbell_svg(&bad, CampbellScale::Db, 900, 460).is_err());
        assert_eq!(
            order_segment(2.0, (1000.0, 3000.0), (0.0, 50.0)).unwrap()[1],
            (1500.0, 50.0)
        );
        assert!(order_segment(2.0, (1000.0, 3000.0), (200.0, 300.0)).is_none());
        assert_eq!(
            (order_text(2.0), order_text(1.5), order_text(0.25)),
            ("2".into(), "1.5".into(), "0.25".into())
        );
    }
}
