//! The amplitude spectrum chart (paper Figs. 7, 10b, 11b): frequency in Hz, the single-sided
//! amplitude of the idler displacement (mm) or velocity (mm/s) as stems, the largest lines marked
//! and labelled in Hz, and the normalisation written on the chart.

use super::style::{self, backend, label, GRID_BOLD, GRID_LIGHT, INK};
use super::ChartError;
use crate::analysis::spectrum::{Signal, Spectrum};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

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
pub fn draw_spectrum<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    spec: &Spectrum,
    max_hz: Option<f64>,
) -> Result<(), ChartError> {
    check_spectrum(spec)?;
    style::check_size(area.dim_in_pixel(), (360, 240))?;
    let nyquist = *spec.frequency_hz.last().unwrap_or(&1.0);
    let base_hz = spec.resolution_hz * f64::from(spec.periods);
    let f_max = max_hz
        .filter(|f| f.is_finite() && *f > 0.0)
        .unwrap_or(16.0 * base_hz)
        .min(nyquist);
    let (scale, unit, what) = match spec.signal {
        Signal::Displacement => (1e3, "mm", "idler displacement x"),
        Signal::Velocity => (1e3, "mm/s", "idler velocity ẋ"),
    };
    let shown: Vec<(f64, f64)> = spec
        .frequency_hz
        .iter()
        .zip(&spec.amplitude)
        .filter(|(f, _)| **f <= f_max)
        .map(|(f, a)| (*f, a * scale))
        .collect();
    let a_max = shown.iter().map(|p| p.1).fold(0.0, f64::max);
    let y1 = if a_max > 0.0 { a_max * 1.28 } else { 1.0 };

    area.fill(&WHITE).map_err(backend)?;
    let mut chart = ChartBuilder::on(area)
        .caption(
            format!("Amplitude spectrum of the {what}"),
            ("sans-serif", 18),
        )
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..f_max, 0.0..y1)
        .map_err(backend)?;
    let fmt = |v: &f64| style::short(*v);
    chart
        .configure_mesh()
        .x_desc("frequency (Hz)")
        .y_desc(format!("amplitude ({unit})"))
        .x_labels(10)
        .y_labels(7)
        .x_label_formatter(&fmt)
        .y_label_formatter(&fmt)
        .axis_desc_style(("sans-serif", 15))
        .label_style(("sans-serif", 13))
        .light_line_style(GRID_LIGHT)
        .bold_line_style(GRID_BOLD)
        .draw()
        .map_err(backend)?;
    chart
        .draw_series(
            shown
                .iter()
                .filter(|p| p.1 > 0.0)
                .map(|&(f, a)| PathElement::new(vec![(f, 0.0), (f, a)], STEM.stroke_width(2))),
        )
        .map_err(backend)?;
    let base = area.get_base_pixel();
    for p in spec.peaks.iter().filter(|p| p.frequency_hz <= f_max) {
        let a = p.amplitude * scale;
        chart
            .draw_series([Circle::new((p.frequency_hz, a), 4, PEAK.filled())])
            .map_err(backend)?;
        let (x, y) = chart.backend_coord(&(p.frequency_hz, a));
        let style = ("sans-serif", 12)
            .into_font()
            .color(&PEAK)
            .pos(Pos::new(HPos::Center, VPos::Bottom));
        area.draw(&Text::new(
            format!("{} Hz", style::short(p.frequency_hz)),
            (x - base.0, y - base.1 - 6),
            style,
        ))
        .map_err(backend)?;
    }
    let (lx, ly) = chart.backend_coord(&(0.0, y1));
    let (lx, ly) = (lx - base.0 + 10, ly - base.1 + 12);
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
    )?;
    Ok(())
}

/// The spectrum chart as SVG text.
#[cfg(not(target_arch = "wasm32"))]
pub fn spectrum_svg(spec: &Spectrum, width: u32, height: u32) -> Result<String, ChartError> {
    let mut svg = String::new();
    {
        let root =
            plotters_svg::SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        draw_spectrum(&root, spec, None)?;
        root.present().map_err(backend)?;
    }
    Ok(svg)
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
