//! The gearbox totals chart: one group of bars per working speed, for an NVH reader at a glance.
//!
//! - A wide pale bar behind each group is the speed's total level `l_psum,e` (paper (13), the
//!   energetic sum of its rattling idlers), labelled with its value in dB.
//! - Inside it, one narrow bar per stage in a fixed slot and colour (the same in every speed) is
//!   that idler's own level `l_p,i,e` (paper (11)); the slot of the stage engaged in that speed
//!   stays empty.
//! - The speed with the worst total (`Y_r`, paper (12)) is outlined in red and labelled "worst".
//! - A small dark triangle marks the loudest (dominant) idler of each speed.
//!
//! The vertical axis is the level in dB from a rounded floor a few dB under the quietest idler, so
//! differences of a dB stay visible. The legend sits in a column right of the plot and says all
//! of this in words. [`draw_gearbox_totals`] returns the pixel box of every bar, so the page can
//! tell which idler was clicked.

use super::options::{ChartOptions, DESIGN_B};
use super::style::{self, backend, label, Entry, Layout, Swatch, Xy, INK};
use super::{ChartError, PlotFrame};
use crate::noise::gearbox::GearboxNoise;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};
use serde::Deserialize;

/// One rattling idler's level in one speed, as the chart needs it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct IdlerLevel {
    /// Stage of the idler, 1-based.
    pub stage: usize,
    /// The stage's name (`1st`, …).
    pub name: String,
    /// Sound pressure level l_p of paper (11), dB.
    pub level_db: f64,
}

/// One working speed, as the chart needs it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct SpeedTotals {
    /// Working speed e, 1-based (stage e engaged).
    pub speed: usize,
    /// Total level l_psum,e of paper (13), dB.
    pub total_db: f64,
    /// The rattling idlers of this speed.
    pub idlers: Vec<IdlerLevel>,
    /// Stage (1-based) of the loudest idler of this speed.
    pub dominant_stage: usize,
}

/// The chart's data: per-speed totals and idler levels (dB) and the worst speed.
///
/// It deserialises from the `GearboxNoise` object the JS API returns (extra fields are ignored),
/// so the page can hand the worker's result straight back to the chart.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct GearboxTotals {
    /// The working speeds, in order.
    pub speeds: Vec<SpeedTotals>,
    /// The working speed (1-based) of the worst total.
    pub worst_speed: usize,
}

impl From<&GearboxNoise> for GearboxTotals {
    fn from(g: &GearboxNoise) -> Self {
        GearboxTotals {
            speeds: g
                .speeds
                .iter()
                .map(|s| SpeedTotals {
                    speed: s.speed,
                    total_db: s.total_db,
                    idlers: s
                        .idlers
                        .iter()
                        .map(|i| IdlerLevel {
                            stage: i.stage,
                            name: i.name.clone(),
                            level_db: i.level_db,
                        })
                        .collect(),
                    dominant_stage: s.dominant_stage,
                })
                .collect(),
            worst_speed: g.worst_speed,
        }
    }
}

impl GearboxTotals {
    /// Checks that the data fit together: at least one speed, finite levels, stages and speeds
    /// from 1 to the number of speeds, the worst speed among them.
    pub fn check(&self) -> Result<(), ChartError> {
        let n = self.speeds.len();
        let bad = |m: String| Err(ChartError::Data(m));
        if n == 0 {
            return bad("at least one working speed is needed".into());
        }
        for (k, s) in self.speeds.iter().enumerate() {
            if s.speed != k + 1 {
                return bad(format!(
                    "speeds[{k}].speed must be {} (got {})",
                    k + 1,
                    s.speed
                ));
            }
            if !s.total_db.is_finite() {
                return bad(format!("speeds[{k}].total_db must be finite"));
            }
            for (j, i) in s.idlers.iter().enumerate() {
                if i.stage == 0 || i.stage > n {
                    return bad(format!(
                        "speeds[{k}].idlers[{j}].stage must be from 1 to {n} (got {})",
                        i.stage
                    ));
                }
                if !i.level_db.is_finite() {
                    return bad(format!("speeds[{k}].idlers[{j}].level_db must be finite"));
                }
            }
        }
        if self.worst_speed == 0 || self.worst_speed > n {
            return bad(format!(
                "worst_speed must be from 1 to {n} (got {})",
                self.worst_speed
            ));
        }
        Ok(())
    }

    /// The name of stage `stage` (1-based) as the idler lists give it, else its number.
    fn stage_name(&self, stage: usize) -> String {
        self.speeds
            .iter()
            .flat_map(|s| &s.idlers)
            .find(|i| i.stage == stage)
            .map_or_else(|| stage.to_string(), |i| i.name.clone())
    }
}

/// The pixel box of one drawn bar, in the drawing backend's coordinates as plotters sees them
/// (logical pixels when drawn through [`Scaled`](super::Scaled): CSS pixels on the page).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BarRegion {
    /// Working speed of the bar's group, 1-based.
    pub speed: usize,
    /// Stage of the idler bar, 1-based; 0 for the speed's total bar.
    pub stage: usize,
    /// Left edge, px.
    pub x0: i32,
    /// Top edge, px.
    pub y0: i32,
    /// Right edge, px.
    pub x1: i32,
    /// Bottom edge, px.
    pub y1: i32,
}

/// What [`draw_gearbox_totals`] drew: the bars' boxes and the plotting frame.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct GearboxChart {
    /// The pixel box of every bar: one per speed with `stage` 0 for the total, then one per
    /// rattling idler.
    pub bars: Vec<BarRegion>,
    /// The plot's frame (see [`draw_gearbox_totals`]).
    pub frames: Vec<PlotFrame>,
}

/// Colours of the stages' idler bars, by stage (cycled); red is kept for the worst case.
pub const STAGE_COLOURS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
    RGBColor(188, 189, 34),
];
/// Fill of a speed's total bar.
const TOTAL_FILL: RGBColor = RGBColor(222, 227, 234);
/// Outline of a speed's total bar.
const TOTAL_LINE: RGBColor = RGBColor(150, 160, 172);
/// Fill of the worst speed's total bar.
const WORST_FILL: RGBColor = RGBColor(252, 226, 222);
/// Outline and label of the worst speed.
pub const WORST_LINE: RGBColor = RGBColor(200, 40, 40);
/// Marker of the dominant idler.
const DOMINANT: RGBColor = RGBColor(30, 30, 30);

/// The colour of stage `stage`'s bars (1-based).
pub fn stage_colour(stage: usize) -> RGBColor {
    STAGE_COLOURS[(stage.max(1) - 1) % STAGE_COLOURS.len()]
}

/// Width of the legend column, px.
const LEGEND_WIDTH: u32 = 230;
/// Narrowest picture that keeps the legend column right of the plot, px; a narrower one gets a
/// compact legend in rows under the plot.
const WIDE_LAYOUT: u32 = 2 * LEGEND_WIDTH + 140;

/// Draws the gearbox totals on `area` (see the module docs) and returns the pixel box of every
/// bar (one per speed with `stage` 0 for the total, then one per rattling idler) and the plot's
/// frame, both in pixels of `area`.
///
/// The frame's `x` is categorical: working speed e (1-based) is centred at x = e, the axis runs
/// from 0.5 to n + 0.5 for n speeds, and `x_categories[e − 1]` is the name written under speed e
/// (the engaged stage's name, `1st`, …). Its `y` is the sound pressure level in **dB** (absolute,
/// as `total_db` and `level_db`), from a floor on a 5 dB step at least 3 dB under the quietest
/// bar to 14 % of the span over the loudest (label room).
pub fn draw_gearbox_totals<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &GearboxTotals,
) -> Result<GearboxChart, ChartError> {
    draw_gearbox_totals_with(area, data, None, &ChartOptions::default())
}

/// [`draw_gearbox_totals`] with design B (`b`: its totals, drawn as an outlined vermillion bar
/// right of each speed's bar with a square on its top, named in the legend with
/// `opts.labels`; the level axis spans both) and the chart options: `opts.range` zooms (display
/// units of the frame), `opts.caption` is written under the chart. The level axis, which does
/// not start at 0 dB, is marked cut.
pub fn draw_gearbox_totals_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &GearboxTotals,
    b: Option<&GearboxTotals>,
    opts: &ChartOptions,
) -> Result<GearboxChart, ChartError> {
    opts.range.check()?;
    if let Some(b) = b {
        b.check().map_err(|e| match e {
            ChartError::Data(m) => ChartError::Data(format!("b: {m}")),
            e => e,
        })?;
    }
    area.fill(&WHITE).map_err(backend)?;
    let area = &super::options::captioned(area, opts.caption.as_deref())?;
    data.check()?;
    style::check_size(area.dim_in_pixel(), style::MIN_CHART)?;
    let n = data.speeds.len();
    let (y_lo, y_hi) = match b {
        Some(b) => {
            let (a, c) = (level_range(data), level_range(b));
            (a.0.min(c.0), a.1.max(c.1))
        }
        None => level_range(data),
    };
    area.fill(&WHITE).map_err(backend)?;
    let (w, h) = area.dim_in_pixel();
    let narrow = w < WIDE_LAYOUT;
    let entries = if narrow {
        compact_legend(data, b.map(|_| opts))
    } else {
        Vec::new()
    };
    let (plot, legend) = if narrow {
        let (_, (_, lh)) = style::legend_layout(&entries, f64::from(w) - 8.0);
        let strip = (lh.ceil() as u32 + 8).min(h / 2);
        area.split_vertically(h - strip)
    } else {
        area.split_horizontally(w - LEGEND_WIDTH)
    };
    // A small picture: headroom over the loudest total for its label (14 px, 4 px over the bar,
    // and 6 px under the plot's top), in a plot about 80 px lower than its area.
    let y_hi = if w <= 480 || h <= 320 {
        let loudest = data
            .speeds
            .iter()
            .chain(b.iter().flat_map(|b| b.speeds.iter()))
            .map(|s| s.total_db)
            .fold(f64::NEG_INFINITY, f64::max);
        let plot_px = (f64::from(plot.dim_in_pixel().1) - 80.0).max(40.0);
        let label_px = 24.0_f64.min(plot_px / 2.0);
        y_hi.max((loudest * plot_px - label_px * y_lo) / (plot_px - label_px))
    } else {
        y_hi
    };
    let caption = "Rattle noise per working speed (worst case outlined)";
    let mut chart = LAYOUT.build_in(
        &plot,
        caption,
        0.5..(n as f64 + 0.5),
        y_lo..y_hi,
        &opts.range,
    )?;
    let y_fmt = |v: &f64| format!("{v:.0}");
    let (x_desc, y_desc) = ("working speed", "total sound pressure level (dB)");
    let frame = PlotFrame::of(area, &chart, x_desc, y_desc).with_categories(
        data.speeds
            .iter()
            .map(|s| data.stage_name(s.speed))
            .collect(),
    );
    style::axes(&mut chart, x_desc, y_desc)
        .disable_x_mesh()
        .x_labels(0)
        .y_labels(style::fit_ticks(8, frame.height, 28.0))
        .y_label_formatter(&y_fmt)
        .light_line_style(WHITE)
        .bold_line_style(RGBColor(218, 218, 218))
        .draw()
        .map_err(backend)?;
    let bars = draw_bars(&mut chart, data, (y_lo, y_hi))?;
    draw_bar_labels(&plot, &chart, data, y_lo)?;
    if narrow {
        let (lw, _) = legend.dim_in_pixel();
        style::draw_legend(&legend, &entries, (4.0, 2.0), f64::from(lw) - 8.0)?;
    } else {
        draw_legend(&legend, data)?;
    }
    style::axis_cut(area, &frame)?;
    if let Some(b) = b {
        draw_b(
            area,
            (!narrow).then_some(&legend),
            &mut chart,
            b,
            y_lo,
            opts,
        )?;
    }
    Ok(GearboxChart {
        bars,
        frames: vec![frame],
    })
}

/// Design B's totals: an outlined bar right of each speed's own, a square on its top, and the
/// two designs named at the foot of the legend column.
fn draw_b<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    legend: Option<&DrawingArea<DB, Shift>>,
    chart: &mut ChartContext<'_, DB, Xy>,
    b: &GearboxTotals,
    y_lo: f64,
    opts: &ChartOptions,
) -> Result<(), ChartError> {
    let c = DESIGN_B.colour;
    let (xr, yr) = (chart.x_range(), chart.y_range());
    for (k, s) in b.speeds.iter().enumerate() {
        let x = k as f64 + 1.0;
        let (x0, x1) = ((x + 0.12).max(xr.start), (x + 0.42).min(xr.end));
        let top = s.total_db.min(yr.end);
        if x0 >= x1 || top <= y_lo.max(yr.start) {
            continue;
        }
        chart
            .draw_series([Rectangle::new(
                [(x0, y_lo.max(yr.start)), (x1, top)],
                c.stroke_width(2),
            )])
            .map_err(backend)?;
        let (px, py) = style::pixel(area, chart, (0.5 * (x0 + x1), top));
        area.draw(&Rectangle::new(
            [(px - 4, py - 4), (px + 4, py + 4)],
            c.filled(),
        ))
        .map_err(backend)?;
    }
    let Some(legend) = legend else {
        return Ok(()); // a narrow chart names A and B in its compact legend
    };
    let entries = design_entries(opts);
    let (w, h) = legend.dim_in_pixel();
    let (_, (_, lh)) = style::legend_layout(&entries, f64::from(w) - 8.0);
    style::draw_legend(
        legend,
        &entries,
        (4.0, f64::from(h) - lh - 8.0),
        f64::from(w) - 8.0,
    )?;
    Ok(())
}

/// How the plot sits left of the legend column, px.
const LAYOUT: Layout = Layout {
    caption_px: 20,
    margin: 14,
    x_label_px: 50,
    y_label_px: 64,
};

/// The level axis's range, dB: a floor on a 5 dB step at least 3 dB under the quietest bar,
/// and 14 % of the span of headroom over the loudest for the labels.
fn level_range(data: &GearboxTotals) -> (f64, f64) {
    let levels = data
        .speeds
        .iter()
        .flat_map(|s| s.idlers.iter().map(|i| i.level_db).chain([s.total_db]));
    let (lo, hi) = levels.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    let y_lo = ((lo - 3.0) / 5.0).floor() * 5.0;
    (y_lo, hi + 0.14 * (hi - y_lo).max(1.0))
}

/// The backend pixel box of the bar between the data corners `a` and `b`.
fn region<DB: DrawingBackend>(
    chart: &ChartContext<'_, DB, Xy>,
    (speed, stage): (usize, usize),
    a: (f64, f64),
    b: (f64, f64),
) -> BarRegion {
    let (x0, y0) = chart.backend_coord(&a);
    let (x1, y1) = chart.backend_coord(&b);
    BarRegion {
        speed,
        stage,
        x0: x0.min(x1),
        y0: y0.min(y1),
        x1: x0.max(x1),
        y1: y0.max(y1),
    }
}

/// Width of a speed's total bar, in speeds.
const GROUP: f64 = 0.84;
/// Width the idler slots of a speed share, in speeds.
const SLOTS: f64 = 0.72;

/// Draws every speed's total bar and its idlers' bars from the floor of `(y_lo, y_hi)` (dB),
/// the dominant idler marked; returns the bars' pixel boxes.
fn draw_bars<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Xy>,
    data: &GearboxTotals,
    (y_lo, y_hi): (f64, f64),
) -> Result<Vec<BarRegion>, ChartError> {
    let mut regions = Vec::new();
    let slot = SLOTS / data.speeds.len() as f64;
    // A zoom window shows part of the bars: marks and click boxes only for what it shows.
    let (xr, yr) = (chart.x_range(), chart.y_range());
    let shown = |(a, b): ((f64, f64), (f64, f64))| {
        a.0 < xr.end && b.0 > xr.start && a.1.min(b.1) < yr.end && a.1.max(b.1) > yr.start
    };
    for (k, s) in data.speeds.iter().enumerate() {
        let c = (k + 1) as f64;
        let worst = s.speed == data.worst_speed;
        let (fill, line) = if worst {
            (WORST_FILL, WORST_LINE)
        } else {
            (TOTAL_FILL, TOTAL_LINE)
        };
        let (a, b) = ((c - GROUP / 2.0, y_lo), (c + GROUP / 2.0, s.total_db));
        chart
            .draw_series([
                Rectangle::new([a, b], fill.filled()),
                Rectangle::new([a, b], line.stroke_width(if worst { 3 } else { 1 })),
            ])
            .map_err(backend)?;
        if shown((a, b)) {
            regions.push(region(chart, (s.speed, 0), a, b));
        }
        for i in &s.idlers {
            let x0 = c - SLOTS / 2.0 + (i.stage - 1) as f64 * slot;
            let (a, b) = ((x0 + 0.12 * slot, y_lo), (x0 + 0.88 * slot, i.level_db));
            chart
                .draw_series([Rectangle::new([a, b], stage_colour(i.stage).filled())])
                .map_err(backend)?;
            if shown((a, b)) {
                regions.push(region(chart, (s.speed, i.stage), a, b));
            }
            if i.stage == s.dominant_stage {
                let mark = (x0 + 0.5 * slot, i.level_db + 0.025 * (y_hi - y_lo));
                if xr.contains(&mark.0) && yr.contains(&mark.1) {
                    chart
                        .draw_series([TriangleMarker::new(mark, 6, DOMINANT.filled())])
                        .map_err(backend)?;
                }
            }
        }
    }
    Ok(regions)
}

/// Labels in pixels on the plot area: each speed's total above its bar (the worst in red), and
/// its name under the axis; in a zoom window only the speeds it shows, their totals where the
/// window holds them. `y_lo` (dB) is the data's floor.
fn draw_bar_labels<DB: DrawingBackend>(
    plot: &DrawingArea<DB, Shift>,
    chart: &ChartContext<'_, DB, Xy>,
    data: &GearboxTotals,
    y_lo: f64,
) -> Result<(), ChartError> {
    // A speed's room across, px: on a narrow plot the labels drop their words ("worst", "dB":
    // the red outline and the axis say them) rather than run into each other.
    let (xr, yr) = (chart.x_range(), chart.y_range());
    let room = f64::from(
        style::pixel(plot, chart, (2.0, y_lo)).0 - style::pixel(plot, chart, (1.0, y_lo)).0,
    );
    // The worst label's width at about half an em a character (digits and lower case, 14 px;
    // style::text_width's 0.6 em is an upper bound).
    let narrow = room < style::text_width("worst 00.00 dB", 12);
    // The short label's size: 14 px, smaller where even that does not fit (at least 9 px).
    let size = [14, 12, 11, 10, 9]
        .into_iter()
        .find(|&px| !narrow || style::text_width("00.00", px) <= room)
        .unwrap_or(9);
    for (k, s) in data.speeds.iter().enumerate() {
        let c = (k + 1) as f64;
        if !(c > xr.start && c < xr.end) {
            continue;
        }
        let worst = s.speed == data.worst_speed;
        let top = style::pixel(plot, chart, (c, s.total_db));
        let (text, colour) = match (worst, narrow) {
            (_, true) => (
                format!("{:.2}", s.total_db),
                if worst { WORST_LINE } else { INK },
            ),
            (true, false) => (format!("worst {:.2} dB", s.total_db), WORST_LINE),
            (false, false) => (format!("{:.2} dB", s.total_db), INK),
        };
        let over = (HPos::Center, VPos::Bottom);
        if s.total_db <= yr.end {
            style::text(plot, &text, (top.0, top.1 - 4), size, colour, over)?;
        }
        let foot = style::pixel(plot, chart, (c, yr.start));
        let name = data.stage_name(s.speed);
        let under = (HPos::Center, VPos::Top);
        style::text(plot, &name, (foot.0, foot.1 + 8), 14, INK, under)?;
    }
    Ok(())
}

/// The legend column: what each mark means, in words.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &GearboxTotals,
) -> Result<(), ChartError> {
    let (x, sw) = (8, 18); // left edge and swatch width
    let tx = x + sw + 8;
    let outline = |a, b, style: ShapeStyle| area.draw(&Rectangle::new([a, b], style));
    let mut y = 58;
    label(area, "Per working speed:", (x, y), 13, INK)?;
    y += 26;
    style::filled_box(area, (x, y - 8), (x + sw, y + 8), TOTAL_FILL)?;
    outline((x, y - 8), (x + sw, y + 8), TOTAL_LINE.into()).map_err(backend)?;
    label(area, "wide bar: total level,", (tx, y - 7), 13, INK)?;
    label(area, "energetic sum of idlers", (tx, y + 8), 13, INK)?;
    y += 32;
    style::filled_box(area, (x, y - 8), (x + sw, y + 8), WORST_FILL)?;
    let worst = WORST_LINE.stroke_width(3);
    outline((x + 1, y - 7), (x + sw - 1, y + 7), worst).map_err(backend)?;
    label(area, "worst speed (Y_r)", (tx, y), 13, INK)?;
    y += 28;
    label(area, "narrow bars: each idler's", (x, y), 13, INK)?;
    y += 16;
    label(area, "own level l_p (dB):", (x, y), 13, INK)?;
    y += 22;
    for stage in 1..=data.speeds.len() {
        style::filled_box(area, (x, y - 7), (x + sw, y + 7), stage_colour(stage))?;
        let name = format!("idler {}", data.stage_name(stage));
        label(area, &name, (tx, y), 13, INK)?;
        y += 21;
    }
    y += 6;
    area.draw(&TriangleMarker::new((x + sw / 2, y), 6, DOMINANT.filled()))
        .map_err(backend)?;
    label(area, "loudest idler of the speed", (tx, y), 13, INK)?;
    y += 24;
    label(area, "A gap is the stage engaged", (x, y), 13, INK)?;
    y += 16;
    label(area, "in that speed (it is silent).", (x, y), 13, INK)
}

/// Legend entries naming designs A (filled bars) and B (outlined, in B's colour).
fn design_entries(opts: &ChartOptions) -> [Entry; 2] {
    [
        Entry {
            swatch: Swatch::Square(INK),
            label: format!("{}: filled bars", opts.labels[0]),
        },
        Entry {
            swatch: Swatch::Square(DESIGN_B.colour),
            label: format!("{}: outlined", opts.labels[1]),
        },
    ]
}

/// The legend of a narrow chart, in rows under the plot: the total and worst bars, each idler's
/// colour, the loudest-idler mark and, when design B is drawn (`compare`), both designs.
fn compact_legend(data: &GearboxTotals, compare: Option<&ChartOptions>) -> Vec<Entry> {
    let mut entries = vec![
        Entry {
            swatch: Swatch::Square(TOTAL_LINE),
            label: "total".into(),
        },
        Entry {
            swatch: Swatch::Square(WORST_LINE),
            label: "worst (Y_r)".into(),
        },
    ];
    entries.extend((1..=data.speeds.len()).map(|stage| Entry {
        swatch: Swatch::Square(stage_colour(stage)),
        label: format!("idler {}", data.stage_name(stage)),
    }));
    entries.push(Entry {
        swatch: Swatch::Triangle(DOMINANT),
        label: "loudest".into(),
    });
    if let Some(opts) = compare {
        entries.extend(design_entries(opts));
    }
    entries
}

/// The gearbox totals chart of `result` as SVG text, `width` × `height` px.
#[cfg(not(target_arch = "wasm32"))]
pub fn gearbox_totals_svg(
    result: &GearboxNoise,
    width: u32,
    height: u32,
) -> Result<String, ChartError> {
    style::svg_of(width, height, |root| {
        draw_gearbox_totals(root, &GearboxTotals::from(result))
    })
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::model::gearbox::Gearbox;
    use crate::noise::gearbox::evaluate;
    use crate::scenario::GEARBOX_PRESETS;

    fn table2() -> GearboxNoise {
        let g = Gearbox::from_json(GEARBOX_PRESETS[0].1).expect("valid preset");
        evaluate(&g).expect("evaluates")
    }

    #[test]
    fn a_zoom_window_shows_the_marks_and_labels_of_its_speeds_only() {
        use crate::chart::testing::{elements, points, text_boxes};
        let result = table2();
        let data = GearboxTotals::from(&result);
        let opts = ChartOptions {
            range: crate::chart::Window {
                x: Some((1.6, 3.4)),
                y: Some((67.5, 73.8)),
            },
            ..ChartOptions::default()
        };
        let mut svg = String::new();
        let drawn = {
            let root =
                plotters_svg::SVGBackend::with_string(&mut svg, (1000, 560)).into_drawing_area();
            draw_gearbox_totals_with(&root, &data, None, &opts).expect("draws")
        };
        let f = &drawn.frames[0];
        assert_eq!((f.x, f.y), ((1.6, 3.4), (67.5, 73.8)));
        let (l, r) = (f.left - 1.0, f.left + f.width + 1.0);
        let (t, b) = (f.top - 1.0, f.top + f.height + 1.0);
        // The loudest-idler triangles inside the plot.
        for tri in elements(&svg, "polygon") {
            if tri.get("fill") == Some(&crate::chart::testing::hex(DOMINANT)) {
                for (x, y) in points(&tri)
                    .into_iter()
                    .filter(|p| p.0 < f64::from(1000 - LEGEND_WIDTH))
                {
                    assert!(x >= l - 6.0 && x <= r + 6.0 && y >= t - 6.0 && y <= b + 6.0);
                }
            }
        }
        // Speeds 2 and 3 are named under the plot; 1, 4 and 5 are outside the window.
        let names: Vec<String> = text_boxes(&svg)
            .into_iter()
            .filter(|(_, bx)| bx.y0 >= b && bx.y0 < b + 30.0 && bx.x1 <= r)
            .map(|(t, _)| t)
            .collect();
        assert_eq!(names, ["2nd", "3rd"], "{names:?}");
        // Click boxes only for bars the window shows.
        assert!(drawn.bars.iter().all(|bar| (2..=3).contains(&bar.speed)));
    }

    #[test]
    fn svg_has_bars_labels_and_the_worst_case() {
        let result = table2();
        for (w, h) in [(240, 160), (320, 200), (330, 220), (360, 240), (480, 320)] {
            // issue 17: every chart draws from a phone's column up, its title never clipped
            let svg =
                gearbox_totals_svg(&result, w, h).unwrap_or_else(|e| panic!("{w} x {h}: {e}"));
            crate::chart::testing::check_titles_fit(&svg, w);
            // The speeds' totals over their bars (with decimals, unlike the axis's ticks) never
            // run into each other, and none is cut at the picture's edges.
            let totals: Vec<_> = crate::chart::testing::text_boxes(&svg)
                .into_iter()
                .filter(|(t, _)| {
                    let t = t.trim_start_matches("worst ").trim_end_matches(" dB");
                    t.contains('.') && t.parse::<f64>().is_ok()
                })
                .collect();
            assert_eq!(totals.len(), result.speeds.len(), "{w} x {h}: {totals:?}");
            for (i, (t, a)) in totals.iter().enumerate() {
                assert!(a.x0 >= 0.0 && a.x1 <= f64::from(w), "{w} x {h}: {t:?} cut");
                for (u, b) in &totals[i + 1..] {
                    assert!(!a.intersects(b), "{w} x {h}: {t:?} runs into {u:?}");
                }
            }
        }
        let svg = gearbox_totals_svg(&result, 900, 450).expect("svg renders");
        assert!(svg.starts_with("<svg"), "not an SVG document");
        for text in [
            "total sound pressure level (dB)",
            "working speed",
            "worst",
            "idler 1st",
            "idler 5th",
            "energetic sum",
            "3rd",
        ] {
            assert!(svg.contains(text), "missing text {text:?}");
        }
        let worst = format!("worst {:.2} dB", result.worst_db);
        assert!(svg.contains(&worst), "missing {worst:?}");
        // 5 totals (fill + outline), 20 idler bars, plus the background and legend swatches.
        assert!(svg.matches("<rect").count() >= 5 * 2 + 20, "too few bars");
        for stage in 1..=5 {
            let RGBColor(r, g, b) = stage_colour(stage);
            let hex = format!("#{r:02X}{g:02X}{b:02X}");
            assert!(svg.contains(&hex), "no bar of stage {stage} ({hex})");
        }
    }

    #[test]
    fn regions_cover_every_bar_and_totals_are_taller_than_their_idlers() {
        let result = table2();
        let data = GearboxTotals::from(&result);
        let mut svg = String::new();
        let regions = {
            let root =
                plotters_svg::SVGBackend::with_string(&mut svg, (900, 450)).into_drawing_area();
            draw_gearbox_totals(&root, &data).expect("draws").bars
        };
        assert_eq!(regions.len(), 5 + 20);
        for s in &result.speeds {
            let total = regions
                .iter()
                .find(|r| r.speed == s.speed && r.stage == 0)
                .expect("total bar");
            assert!(total.x1 > total.x0 && total.y1 > total.y0);
            assert!(
                !regions
                    .iter()
                    .any(|r| r.speed == s.speed && r.stage == s.speed),
                "engaged stage drawn"
            );
            for r in regions.iter().filter(|r| r.speed == s.speed && r.stage > 0) {
                assert!(r.x0 >= total.x0 && r.x1 <= total.x1, "idler bar inside");
                assert!(r.y0 >= total.y0, "idler bar not above its total");
                assert_eq!(r.y1, total.y1, "bars share the floor");
            }
        }
        // Bars stay inside the plot, left of the legend column.
        assert!(regions
            .iter()
            .all(|r| r.x0 >= 0 && r.x1 <= (900 - LEGEND_WIDTH) as i32));
    }

    #[test]
    fn bad_data_and_tiny_pictures_are_errors() {
        let mut data = GearboxTotals::from(&table2());
        data.worst_speed = 9;
        assert!(matches!(data.check(), Err(ChartError::Data(_))));
        data.worst_speed = 1;
        data.speeds[0].idlers[0].level_db = f64::NAN;
        assert!(matches!(data.check(), Err(ChartError::Data(_))));
        data.speeds.clear();
        assert!(matches!(data.check(), Err(ChartError::Data(_))));
        let e = gearbox_totals_svg(&table2(), 100, 450).expect_err("too narrow");
        assert!(e.to_string().starts_with("width must be"), "{e}");
    }
}
