//! The amplitude spectrum chart (paper Figs. 7, 10b, 11b): frequency in Hz, the single-sided
//! amplitude of the idler displacement (mm) or velocity (mm/s) as stems, the largest lines marked
//! and labelled in Hz, and the normalisation written on the chart.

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
    check_spectrum(spec)?;
    style::check_size(area.dim_in_pixel(), (360, 240))?;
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
    let shown: Vec<(f64, f64)> = spec
        .frequency_hz
        .iter()
        .zip(&spec.amplitude)
        .filter(|(f, _)| **f <= f_max)
        .map(|(f, a)| (*f, a * SCALE))
        .collect();
    let a_max = shown.iter().map(|p| p.1).fold(0.0, f64::max);
    let y1 = if a_max > 0.0 { a_max * 1.28 } else { 1.0 };

    area.fill(&WHITE).map_err(backend)?;
    let caption = format!("Amplitude spectrum of the {what}");
    let mut chart = Layout::analysis(18, 70).build(area, caption, 0.0..f_max, 0.0..y1)?;
    let (x_desc, y_desc) = ("frequency (Hz)", format!("amplitude ({unit})"));
    let frame = PlotFrame::of(area, &chart, x_desc, y_desc.as_str());
    style::short_axes(&mut chart, x_desc, &y_desc, (10, 7))?;
    chart
        .draw_series(
            shown
                .iter()
                .filter(|p| p.1 > 0.0)
                .map(|&(f, a)| PathElement::new(vec![(f, 0.0), (f, a)], STEM.stroke_width(2))),
        )
        .map_err(backend)?;
    let (lx, ly) = style::pixel(area, &chart, (0.0, y1));
    let notes_box = PxBox::at(
        (f64::from(lx + 10), f64::from(ly + 4)),
        (style::text_width(NORMALISATION, 12), 34.0),
    );
    peak_labels(area, &mut chart, &frame, spec, f_max, notes_box)?;
    notes(area, (lx + 10, ly + 12), spec, base_hz)?;
    Ok(vec![frame])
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
) -> Result<(), ChartError> {
    let mut peaks: Vec<(f64, f64)> = (spec.peaks.iter())
        .filter(|p| p.frequency_hz <= f_max)
        .map(|p| (p.frequency_hz, p.amplitude * SCALE))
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

/// Display units (mm, mm/s) per SI unit (m, m/s) of the amplitude.
const SCALE: f64 = 1e3;

/// The normalisation and the sampling, written from `(lx, ly)` (pixels of `area`); `base_hz`
/// is the base frequency, Hz.
fn notes<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (lx, ly): (i32, i32),
    spec: &Spectrum,
    base_hz: f64,
) -> Result<(), ChartError> {
    label(area, NORMALISATION, (lx, ly), 12, INK)?;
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
mod tests {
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
        };
        assert!(matches!(
            spectrum_svg(&spec, 800, 400),
            Err(ChartError::Data(_))
        ));
    }
}
