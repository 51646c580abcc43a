//! The amplitude spectrum chart (paper Figs. 7, 10b, 11b): frequency in Hz, the single-sided
//! amplitude of the idler displacement (mm) or velocity (mm/s) as stems, the largest lines marked
//! and labelled in Hz, and the normalisation written on the chart.

use super::options::{ChartOptions, Design, DESIGN_B};
use super::style::{self, backend, label, Layout, PxBox, INK};
use super::{ChartError, PlotFrame};
use crate::analysis::spectrum::{Signal, Spectrum};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

const STEM: RGBColor = RGBColor(31, 94, 168);
const PEAK: RGBColor = RGBColor(200, 40, 40);

/// The normalisation, as the chart states it.
pub const NORMALISATION: &str =
    "single-sided amplitude 2|X_k|/N, mean removed: a sine of amplitude a shows a line of height a";

/// Checks the spectrum's series.
pub fn check_spectrum(s: &Spectrum) -> Result<(), ChartError> {
    if s.frequency_hz.len() < 2 || s.frequency_hz.len() != s.amplitude.len() {
        return Err(ChartError::Data(
            "frequencyHz and amplitude must have equal lengths of at least 2".into(),
        ));
    }
    if s.frequency_hz
        .iter()
        .chain(&s.amplitude)
        .any(|v| !v.is_finite())
    {
        return Err(ChartError::Data("the spectrum must be finite".into()));
    }
    Ok(())
}

/// Draws `spec` up to `max_hz` (default: 16 × the base frequency, at most Nyquist).
///
/// Returns one [`PlotFrame`], in pixels of `area`:
/// - `x`: frequency in **Hz** from 0 to the shown maximum (`max_hz` when given, finite and
///   positive, else 16 × the base frequency; at most the spectrum's last frequency, Nyquist);
///   a line of `frequency_hz` f is drawn at x = f;
/// - `y`: single-sided amplitude in **mm** (displacement) or **mm/s** (velocity), i.e.
///   `amplitude` × 1000, from 0 to 1.28 × the largest shown line (1 when all are 0).
pub fn draw_spectrum<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    spec: &Spectrum,
    max_hz: Option<f64>,
) -> Result<Vec<PlotFrame>, ChartError> {
    draw_spectrum_with(
        area,
        spec,
        max_hz,
        None,
        AmplitudeScale::Linear,
        &ChartOptions::default(),
    )
}

/// How the spectrum's amplitude axis is scaled.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AmplitudeScale {
    /// Amplitude in mm or mm/s from 0.
    Linear,
    /// 20 log₁₀(A / 1 µm) or re 1 µm/s, dB, from 60 dB under the largest shown line (an axis
    /// marked cut: it does not start at the smallest line).
    Db,
    /// Amplitude in mm or mm/s on a logarithmic axis, over at most six decades under the largest
    /// shown line.
    Log,
}

impl AmplitudeScale {
    /// The scale named `linear`, `db` or `log`.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "linear" => Some(AmplitudeScale::Linear),
            "db" => Some(AmplitudeScale::Db),
            "log" => Some(AmplitudeScale::Log),
            _ => None,
        }
    }

    /// The plotted value of an amplitude `a` in mm or mm/s (dB re 1 µm, or its log₁₀), or `None`
    /// for a line of no amplitude.
    fn value(self, a: f64) -> Option<f64> {
        match self {
            AmplitudeScale::Linear => Some(a),
            _ if a <= 0.0 => None,
            AmplitudeScale::Db => Some(20.0 * (a * 1e3).log10()),
            AmplitudeScale::Log => Some(a.log10()),
        }
    }
}

/// Decibels of dynamic range shown by [`AmplitudeScale::Db`].
const DB_RANGE: f64 = 60.0;

/// [`draw_spectrum`] with design B (`b`, drawn as dashed stems in its colour with square heads,
/// a legend under the plot naming `opts.labels`, the axes spanning both), the amplitude `scale`,
/// `opts.range` (display units: Hz across; mm, dB or mm on the log axis up) and `opts.caption`.
///
/// The frame's `y` is in the scale's display unit: mm (mm/s) for linear and log (`y_log` true
/// for log), dB re 1 µm (1 µm/s) for dB.
pub fn draw_spectrum_with<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    spec: &Spectrum,
    max_hz: Option<f64>,
    b: Option<&Spectrum>,
    scale: AmplitudeScale,
    opts: &ChartOptions,
) -> Result<Vec<PlotFrame>, ChartError> {
    opts.range.check()?;
    check_spectrum(spec)?;
    if let Some(b) = b {
        check_spectrum(b).map_err(|e| match e {
            ChartError::Data(m) => ChartError::Data(format!("b: {m}")),
            e => e,
        })?;
    }
    area.fill(&WHITE).map_err(backend)?;
    let area = &super::options::captioned(area, opts.caption.as_deref())?;
    let nyquist = *spec.frequency_hz.last().unwrap_or(&1.0);
    let base_hz = spec.resolution_hz * f64::from(spec.periods);
    let f_max = max_hz
        .filter(|f| f.is_finite() && *f > 0.0)
        .unwrap_or(16.0 * base_hz)
        .min(nyquist);
    let (unit, what) = match spec.signal {
        Signal::Displacement => ("mm", "idler displacement x"),
        Signal::Velocity => ("mm/s", "idler velocity ẋ"),
    };
    let designs: Vec<&Spectrum> = std::iter::once(spec).chain(b).collect();
    let shown: Vec<Vec<(f64, f64)>> = (designs.iter())
        .map(|d| {
            (d.frequency_hz.iter().zip(&d.amplitude))
                .filter(|(f, _)| **f <= f_max)
                .map(|(f, a)| (*f, a * SCALE))
                .collect()
        })
        .collect();
    let (y0, y1) = amplitude_range(scale, &shown);
    // The window is in display units: on the log axis in values, drawn as their logarithms.
    let mut window = opts.range;
    if scale == AmplitudeScale::Log {
        window.y = window
            .y
            .filter(|y| y.0 > 0.0)
            .map(|y| (y.0.log10(), y.1.log10()));
    }
    let compare = b.is_some();
    let entries = super::phase::compare_entries(opts, designs.len(), "lines", "peaks");
    let (plot, legend) = super::phase::legend_strip(area, &entries, compare)?;
    let caption = match spec.window {
        w if w.is_rectangular() => format!("Amplitude spectrum of the {what}"),
        // The window named at any width: the signal's symbol alone where the words do not fit.
        w => {
            let long = format!("Amplitude spectrum of the {what}, {} window", w.label());
            let room = f64::from(plot.dim_in_pixel().0) - 24.0;
            let symbol = what.rsplit(' ').next().unwrap_or(what);
            if style::text_width(&long, 18) <= room {
                long
            } else {
                format!("Spectrum of {symbol}, {} window", w.label())
            }
        }
    };
    let mut chart =
        Layout::analysis(18, 70).build_in(&plot, caption, 0.0..f_max, y0..y1, &window)?;
    let (x_desc, y_desc) = match scale {
        AmplitudeScale::Db => (
            "frequency (Hz)",
            format!("amplitude (dB re 1 µ{unit})").replace("µmm", "µm"),
        ),
        _ => ("frequency (Hz)", format!("amplitude ({unit})")),
    };
    let mut frame = PlotFrame::of(area, &chart, x_desc, y_desc.as_str());
    if scale == AmplitudeScale::Log {
        let ticks = |v: &f64| style::short(10f64.powf(*v));
        style::axes(&mut chart, x_desc, &y_desc)
            .x_labels(style::fit_ticks(10, frame.width, 64.0))
            .y_labels(style::fit_ticks(8, frame.height, 28.0))
            .y_label_formatter(&ticks)
            .draw()
            .map_err(backend)?;
        frame.y = (10f64.powf(frame.y.0), 10f64.powf(frame.y.1));
        frame.y_log = true;
    } else {
        style::short_axes(&mut chart, x_desc, &y_desc, (10, 7))?;
    }
    draw_stems(&mut chart, &shown, scale, compare)?;
    let (xr, yr) = (chart.x_range(), chart.y_range());
    let top = yr.end;
    if scale == AmplitudeScale::Db {
        style::axis_cut(area, &frame)?;
    }
    let (lx, ly) = style::pixel(area, &chart, (xr.start, top));
    let narrow = frame.width < 420.0;
    let notes_w = if narrow {
        200.0
    } else {
        style::text_width(&windowed(spec, NORMALISATION), 12)
    };
    let notes_box = PxBox::at((f64::from(lx + 10), f64::from(ly + 4)), (notes_w, 34.0));
    let to_y = |a: f64| scale.value(a);
    peak_labels(area, &mut chart, &frame, spec, f_max, notes_box, &to_y)?;
    if let Some(b) = b {
        let heads = (b.peaks.iter())
            .filter(|p| p.frequency_hz <= f_max)
            .filter_map(|p| to_y(p.amplitude * SCALE).map(|v| (p.frequency_hz, v)));
        style::marks(area, &chart, heads, DESIGN_B.colour, 8, false)?;
    }
    notes(area, (lx + 10, ly + 12), spec, base_hz, narrow)?;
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

/// The amplitude axis's range in the scale's plotted values over the shown lines of every
/// design (`shown`: Hz and mm or mm/s).
fn amplitude_range(scale: AmplitudeScale, shown: &[Vec<(f64, f64)>]) -> (f64, f64) {
    let a_max = shown.iter().flatten().map(|p| p.1).fold(0.0, f64::max);
    match scale {
        AmplitudeScale::Linear => (0.0, if a_max > 0.0 { a_max * 1.28 } else { 1.0 }),
        AmplitudeScale::Db => {
            let top = scale.value(a_max).unwrap_or(0.0);
            (top - DB_RANGE, top + 12.0)
        }
        AmplitudeScale::Log => {
            let top = scale.value(a_max).unwrap_or(0.0);
            let lo = (shown.iter().flatten())
                .filter_map(|p| scale.value(p.1))
                .fold(top, f64::min)
                .max(top - 6.0);
            (lo.floor(), top + 0.35)
        }
    }
}

/// Draws each design's lines as stems from the axis's foot, clipped to the chart's ranges: A's
/// solid, B's dashed in its colour when comparing.
fn draw_stems<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, style::Xy>,
    shown: &[Vec<(f64, f64)>],
    scale: AmplitudeScale,
    compare: bool,
) -> Result<(), ChartError> {
    let (xr, yr) = (chart.x_range(), chart.y_range());
    let (base, top) = (yr.start, yr.end);
    for (k, lines) in shown.iter().enumerate() {
        let d = Design::of(k);
        let colour = if compare { d.colour } else { STEM };
        let dashed = compare && d.dashed;
        for &(f, a) in lines {
            let Some(v) = scale.value(a).filter(|v| *v > base && (a > 0.0)) else {
                continue;
            };
            if f < xr.start || f > xr.end {
                continue;
            }
            let stem = [(f, base), (f, v.min(top))];
            super::phase::polyline(
                chart,
                &stem,
                colour,
                2,
                dashed,
                ((xr.start, xr.end), (base, top)),
            )?;
        }
    }
    Ok(())
}

/// Marks the spectrum's peaks up to `f_max` and labels them in Hz, each label placed by
/// [`style::place_labels`] (largest peak first) so that no two labels overlap and none covers
/// `notes` (the box of the normalisation text); a label with no free place is left out.
fn peak_labels<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &mut ChartContext<'_, DB, style::Xy>,
    frame: &PlotFrame,
    spec: &Spectrum,
    f_max: f64,
    notes: PxBox,
    to_y: &dyn Fn(f64) -> Option<f64>,
) -> Result<(), ChartError> {
    let (xr, yr) = (chart.x_range(), chart.y_range());
    let mut peaks: Vec<(f64, f64)> = (spec.peaks.iter())
        .filter(|p| p.frequency_hz <= f_max)
        .filter_map(|p| to_y(p.amplitude * SCALE).map(|v| (p.frequency_hz, v)))
        .filter(|p| super::options::inside(*p, (xr.start, xr.end), (yr.start, yr.end)))
        .collect();
    peaks.sort_by(|a, b| b.1.total_cmp(&a.1));
    let texts: Vec<String> = (peaks.iter())
        .map(|p| format!("{} Hz", style::short(p.0)))
        .collect();
    let mut anchors = Vec::new();
    for &p in &peaks {
        chart
            .draw_series([Circle::new(p, 4, PEAK.filled())])
            .map_err(backend)?;
        let (x, y) = style::pixel(area, chart, p);
        anchors.push((f64::from(x), f64::from(y)));
    }
    let sizes: Vec<(f64, f64)> = texts
        .iter()
        .map(|t| (style::text_width(t, 12), 14.0))
        .collect();
    let bounds = PxBox::at((frame.left, frame.top), (frame.width, frame.height));
    let placed = style::place_labels(&anchors, &sizes, bounds, &[notes]);
    for (t, b) in texts.iter().zip(placed) {
        if let Some(b) = b {
            let at = (
                (b.x0 + 0.5 * (b.x1 - b.x0)).round() as i32,
                b.y1.round() as i32,
            );
            style::text(area, t, at, 12, PEAK, (HPos::Center, VPos::Bottom))?;
        }
    }
    Ok(())
}

/// The normalisation `text` as it reads for `spec`'s window: led by `<window> window, ` and
/// `2|X_k|/N` read as `2|X_k|/Σw` when the samples were tapered.
fn windowed(spec: &Spectrum, text: &str) -> String {
    match spec.window {
        w if w.is_rectangular() => text.to_string(),
        w => format!(
            "{} window, {}",
            w.label(),
            text.replace("2|X_k|/N", "2|X_k|/Σw")
        ),
    }
}

/// Display units (mm, mm/s) per SI unit (m, m/s) of the amplitude.
const SCALE: f64 = 1e3;

/// The normalisation and the sampling, written from `(lx, ly)` (pixels of `area`); `base_hz`
/// is the base frequency, Hz.
fn notes<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (lx, ly): (i32, i32),
    spec: &Spectrum,
    base_hz: f64,
    narrow: bool,
) -> Result<(), ChartError> {
    if narrow {
        let short = windowed(spec, "2|X_k|/N, mean removed");
        label(area, &short, (lx, ly), 12, INK)?;
        return label(
            area,
            &format!(
                "P = {} periods, Δf = {} Hz",
                spec.periods,
                style::short(spec.resolution_hz)
            ),
            (lx, ly + 16),
            12,
            INK,
        );
    }
    label(area, &windowed(spec, NORMALISATION), (lx, ly), 12, INK)?;
    label(
        area,
        &format!(
            "over P = {} periods × {} samples, Δf = {} Hz, base {} Hz",
            spec.periods,
            spec.samples_per_period,
            style::short(spec.resolution_hz),
            style::short(base_hz)
        ),
        (lx, ly + 16),
        12,
        INK,
    )
}

/// The spectrum chart as SVG text.
#[cfg(not(target_arch = "wasm32"))]
pub fn spectrum_svg(spec: &Spectrum, width: u32, height: u32) -> Result<String, ChartError> {
    style::svg_of(width, height, |root| draw_spectrum(root, spec, None))
}

#[cfg(all(test, not(target_arch = "wasm32")))]
pub(crate) mod tests {
    use super::*;
    use crate::analysis::spectrum::spectrum;
    use crate::scenario::{preset, Scenario};
    use crate::solver::{simulate_with, Options};

    #[test]
    fn table1_spectrum_svg_labels_hz_units_normalisation_and_peaks() {
        let s = Scenario::from_json(preset("table1").expect("preset")).expect("valid");
        let opts = Options {
            keep_trajectory: true,
            keep_transient: false,
        };
        let sim = simulate_with(&s, opts, &mut |_, _| true).expect("runs");
        for (signal, unit) in [
            (Signal::Displacement, "amplitude (mm)"),
            (Signal::Velocity, "amplitude (mm/s)"),
        ] {
            let spec = spectrum(&sim, signal, Some(20), 256, 4).expect("spectrum");
            let svg = spectrum_svg(&spec, 800, 400).expect("draws");
            for text in [
                "frequency (Hz)",
                unit,
                "2|X_k|/N",
                "12.5 Hz",
                "P = 20 periods",
            ] {
                assert!(svg.contains(text), "{signal:?}: missing {text:?}");
            }
            assert!(
                svg.matches("<polyline").count() + svg.matches("<line").count() > 10,
                "no stems"
            );
        }
    }

    #[test]
    fn the_frame_holds_every_stem_in_hz_and_mm_where_plotters_drew_it() {
        use crate::analysis::spectrum::Peak;
        use crate::chart::testing::{check_frame, elements, hex, near, points};
        // Lines every 2.5 Hz up to Nyquist 400 Hz; base frequency 12.5 Hz (P = 5 periods).
        let frequency_hz: Vec<f64> = (0..=160).map(|k| 2.5 * f64::from(k)).collect();
        let amplitude: Vec<f64> = (0..=160)
            .map(|k| {
                if k % 5 == 0 {
                    1e-5 / (1.0 + f64::from(k))
                } else {
                    0.0
                }
            })
            .collect();
        let spec = Spectrum {
            frequency_hz: frequency_hz.clone(),
            amplitude: amplitude.clone(),
            peaks: vec![Peak {
                frequency_hz: 12.5,
                amplitude: amplitude[5],
            }],
            resolution_hz: 2.5,
            periods: 5,
            samples_per_period: 64,
            signal: Signal::Velocity,
            window: Default::default(),
        };
        let (w, h) = (800, 400);
        for (max_hz, f_max) in [
            (None, 16.0 * 12.5),
            (Some(100.0), 100.0),
            (Some(1e4), 400.0),
        ] {
            let mut svg = String::new();
            let frames = {
                let root =
                    plotters_svg::SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
                draw_spectrum(&root, &spec, max_hz).expect("draws")
            };
            let f = &frames[0];
            check_frame(f, (w, h));
            assert_eq!(f.x, (0.0, f_max), "{max_hz:?}");
            assert_eq!(f.y.0, 0.0);
            assert_eq!(f.y_label, "amplitude (mm/s)");
            let stems: Vec<Vec<(f64, f64)>> = elements(&svg, "polyline")
                .iter()
                .filter(|e| e.get("stroke") == Some(&hex(STEM)))
                .map(points)
                .collect();
            let shown: Vec<(f64, f64)> = frequency_hz
                .iter()
                .zip(&amplitude)
                .filter(|(f, a)| **f <= f_max && **a > 0.0)
                .map(|(f, a)| (*f, a * 1e3))
                .collect();
            assert_eq!(stems.len(), shown.len(), "{max_hz:?}");
            for (stem, &(hz, a)) in stems.iter().zip(&shown) {
                assert!(f.contains((hz, a)));
                assert!(
                    near(f, (hz, 0.0), stem[0]) && near(f, (hz, a), stem[1]),
                    "{hz} Hz"
                );
            }
        }
    }

    /// Lines every 12.5 Hz of amplitude 1e-5 / k m (k = 1 … 32), 2.5 Hz bins, with its peaks.
    pub(crate) fn harmonics() -> Spectrum {
        use crate::analysis::spectrum::Peak;
        let frequency_hz: Vec<f64> = (0..=160).map(|k| 2.5 * f64::from(k)).collect();
        let amplitude: Vec<f64> = (0..=160)
            .map(|k| {
                if k % 5 == 0 && k > 0 {
                    1e-5 * 5.0 / f64::from(k)
                } else {
                    0.0
                }
            })
            .collect();
        let peaks = (1..=8)
            .map(|k| Peak {
                frequency_hz: 12.5 * f64::from(k),
                amplitude: 1e-5 / f64::from(k),
            })
            .collect();
        Spectrum {
            frequency_hz,
            amplitude,
            peaks,
            resolution_hz: 2.5,
            periods: 5,
            samples_per_period: 64,
            signal: Signal::Displacement,
            window: Default::default(),
        }
    }

    fn drawn(
        spec: &Spectrum,
        b: Option<&Spectrum>,
        scale: AmplitudeScale,
        (w, h): (u32, u32),
    ) -> (String, PlotFrame) {
        let mut svg = String::new();
        let frames = {
            let root = plotters_svg::SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
            draw_spectrum_with(&root, spec, None, b, scale, &ChartOptions::default())
                .expect("draws")
        };
        (svg, frames[0].clone())
    }

    #[test]
    fn db_and_log_axes_frame_their_values_and_the_db_axis_is_marked_cut() {
        let spec = harmonics();
        // dB re 1 µm: the largest line, 1e-5 m = 10 µm, is at 20 dB; the axis spans 60 dB under.
        let (svg, f) = drawn(&spec, None, AmplitudeScale::Db, (800, 400));
        assert_eq!(f.y_label, "amplitude (dB re 1 µm)");
        assert!(
            (f.y.0 - (20.0 - DB_RANGE)).abs() < 1e-9 && f.y.1 > 20.0,
            "{f:?}"
        );
        assert!(svg.contains("cut"), "the dB axis is not marked cut");
        // Log: values in mm, y_log set, the largest line (0.01 mm) inside, positive ends.
        let (_, f) = drawn(&spec, None, AmplitudeScale::Log, (800, 400));
        assert!(f.y_log && f.y.0 > 0.0 && f.contains((12.5, 0.01)), "{f:?}");
        // Linear from 0, not cut.
        let (svg, f) = drawn(&spec, None, AmplitudeScale::Linear, (800, 400));
        assert_eq!(f.y.0, 0.0);
        assert!(!svg.contains("cut"));
    }

    #[test]
    fn peak_labels_do_not_overlap_at_any_width_and_b_is_drawn_with_both_labels() {
        use crate::chart::testing::{elements, hex, num};
        let spec = harmonics();
        let mut b = harmonics();
        for a in &mut b.amplitude {
            *a *= 2.0;
        }
        for (w, h) in [(900, 420), (480, 300), (330, 220), (240, 160)] {
            let (svg, f) = drawn(&spec, Some(&b), AmplitudeScale::Linear, (w, h));
            crate::chart::testing::check_frame(&f, (w, h));
            crate::chart::testing::check_titles_fit(&svg, w);
            // B doubles every line: the axis reaches over B's largest, 0.02 mm.
            assert!(f.contains((12.5, 0.02)));
            // Each label's text, in document order like its attributes.
            let texts: Vec<&str> = svg
                .split("<text")
                .skip(1)
                .map(|t| {
                    t.split_once('>')
                        .map_or("", |x| x.1)
                        .split("</text>")
                        .next()
                        .unwrap_or("")
                })
                .collect();
            let labels: Vec<PxBox> = elements(&svg, "text")
                .iter()
                .zip(&texts)
                .filter(|(e, _)| e.get("fill") == Some(&hex(PEAK)))
                .map(|(e, t)| {
                    let (x, y) = (num(e, "x"), num(e, "y"));
                    // Centred at x, bottom at y, as wide as the placement reserved.
                    let w = style::text_width(t.trim(), 12);
                    PxBox::at((x - 0.5 * w, y - 14.0), (w, 14.0))
                })
                .collect();
            // On the smallest picture a label may find no free place: it is left out, never
            // drawn over another.
            assert!(w < 480 || !labels.is_empty(), "{w}×{h}: no peak label");
            for (i, a) in labels.iter().enumerate() {
                for c in &labels[i + 1..] {
                    assert!(!a.intersects(c), "{w}×{h}: {a:?} overlaps {c:?}");
                }
            }
            if w >= 480 {
                assert!(
                    svg.contains("A: lines") && svg.contains("B: lines"),
                    "{w}×{h}"
                );
            }
        }
    }

    #[test]
    fn bad_spectra_are_errors() {
        let spec = Spectrum {
            frequency_hz: vec![0.0, 1.0],
            amplitude: vec![0.0],
            peaks: vec![],
            resolution_hz: 1.0,
            periods: 1,
            samples_per_period: 8,
            signal: Signal::Displacement,
            window: Default::default(),
        };
        assert!(matches!(
            spectrum_svg(&spec, 800, 400),
            Err(ChartError::Data(_))
        ));
    }
}
