//! The one layout test every chart must pass (issue 17: charts lay themselves out at any size
//! they are given): each chart, drawn with its test data at a phone's column (330 × 220 and
//! 360 × 240 px) and at 480 × 320 px, writes no two texts over each other and none past the
//! picture's edges.

use super::options::ChartOptions;
use super::style::{svg_of, PxBox};
use super::testing::text_boxes;
use super::ChartError;
use plotters::coord::Shift;
use plotters::prelude::DrawingArea;
use plotters_svg::SVGBackend;

/// The sizes every chart is drawn at, px.
const SIZES: [(u32, u32); 3] = [(330, 220), (360, 240), (480, 320)];

/// Every text box of `svg` (estimated as the charts reserve text: [`text_boxes`]) against each
/// other and against the `w` × `h` picture: the problems found, one line each.
fn layout_problems(svg: &str, (w, h): (u32, u32)) -> Vec<String> {
    let boxes = text_boxes(svg);
    let picture = PxBox::at((0.0, 0.0), (f64::from(w), f64::from(h)));
    // An empty label (plotters writes one for each unlabelled tick) shows nothing.
    let boxes: Vec<_> = boxes.into_iter().filter(|(t, _)| !t.is_empty()).collect();
    let mut out = Vec::new();
    for (i, (t, b)) in boxes.iter().enumerate() {
        if !b.within(&picture) {
            out.push(format!("{t:?} at {b:?} leaves the picture"));
        }
        for (u, c) in &boxes[i + 1..] {
            if b.intersects(c) {
                out.push(format!("{t:?} at {b:?} overlaps {u:?} at {c:?}"));
            }
        }
    }
    out
}

/// One chart to check: its name and how it draws. Every chart meets the check at every one of
/// [`SIZES`], so none is excluded at 330 × 220 px.
type Chart<'a> = (
    &'static str,
    Box<dyn Fn(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<(), ChartError> + 'a>,
);

/// Draws every chart (each `draw_*_with`, default options) at each of [`SIZES`] and checks its
/// texts, tick labels, legend entries, titles and axis descriptions, as boxes estimated like the
/// charts reserve text: no two overlap and each lies inside the picture.
#[test]
fn every_chart_keeps_its_texts_apart_and_inside_the_picture_from_330_px() {
    let o = ChartOptions::default();
    let charts = charts(&o);
    let mut problems = Vec::new();
    for (name, draw) in &charts {
        for (w, h) in SIZES {
            let svg = svg_of(w, h, |a| draw(a)).unwrap_or_else(|e| panic!("{name} {w} x {h}: {e}"));
            for p in layout_problems(&svg, (w, h)) {
                problems.push(format!("{name} {w} x {h}: {p}"));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// Every chart with its test data.
fn charts(o: &ChartOptions) -> Vec<Chart<'_>> {
    use super::optim::tests::run;
    use super::optim::*;
    use super::sensitivity::tests::bar;
    use super::sensitivity::*;
    let conv = ConvergenceData {
        initial_db: Some(80.0),
        runs: vec![
            run("de", &[(8.0, 79.0), (16.0, 78.0), (24.0, 77.5)]),
            run("sa", &[(1.0, 80.0), (10.0, 78.5), (24.0, 78.0)]),
            run("ga", &[(8.0, 79.5), (24.0, 77.9)]),
            run("sbo", &[(10.0, 78.2), (11.0, 77.0), (12.0, 76.8)]),
        ],
    };
    let fit = KrigingFit {
        steps: (0..6)
            .map(|k| FitStep {
                predicted: 78.0 - k as f64 * 0.3,
                predicted_std: Some(0.2),
                true_value: 78.1 - k as f64 * 0.28,
                loo_rmse: Some(0.5),
            })
            .collect(),
    };
    let totals = DesignTotals {
        initial: vec![78.0, 80.0, 79.0, 77.0, 76.0],
        best: vec![76.0, 77.5, 77.0, 76.0, 75.0],
        label: Some("best: DE".into()),
    };
    let stats = super::optim::tests::statistics_data();
    let sens = SensitivityChart {
        variables: vec!["stages[0].mass".into(), "stages[0].backlash".into()],
        first_order: vec![bar(0.3), bar(-0.01)],
        total: vec![bar(0.5), bar(0.2)],
        level: None,
    };
    let campbell = super::campbell::tests::data();
    let basins = super::basins::tests::grid();
    let runup = super::runup::tests::data();
    let mut out: Vec<Chart<'_>> = vec![
        (
            "convergence",
            Box::new(move |a| draw_convergence_with(a, &conv, o).map(drop)),
        ),
        (
            "kriging fit",
            Box::new(move |a| draw_kriging_fit_with(a, &fit, o).map(drop)),
        ),
        (
            "design totals",
            Box::new(move |a| draw_design_totals_with(a, &totals, o).map(drop)),
        ),
        (
            "statistics",
            Box::new(move |a| draw_statistics_with(a, &stats, o).map(drop)),
        ),
        (
            "sensitivity",
            Box::new(move |a| draw_sensitivity_with(a, &sens, o).map(drop)),
        ),
        (
            "campbell",
            Box::new(move |a| {
                super::campbell::draw_campbell_with(a, &campbell, super::CampbellScale::Linear, o)
                    .map(drop)
            }),
        ),
        (
            "basins",
            Box::new(move |a| super::basins::draw_basins_with(a, &basins, o).map(drop)),
        ),
        (
            "runup",
            Box::new(move |a| {
                super::runup::draw_runup_with(a, &runup, super::RunupMetric::Power, o).map(drop)
            }),
        ),
    ];
    out.extend(simulated(o));
    out.extend(regime_maps(o));
    out
}

/// The charts of simulated data: table 1's time response, spectrum, phase and Poincaré maps, a
/// small regime map and sweep, and table 2's gearbox totals; with the multipliers and the trace
/// fit of their tests.
fn simulated(o: &ChartOptions) -> Vec<Chart<'_>> {
    use crate::scenario::{preset, Scenario};
    use crate::solver::{simulate_with, Options};
    let s = Scenario::from_json(preset("table1").expect("preset")).expect("valid");
    let keep = Options {
        keep_trajectory: true,
        keep_transient: false,
    };
    let sim = simulate_with(&s, keep, &mut |_, _| true).expect("runs");
    let response =
        super::time_response::TimeResponse::from_simulation(&s, &sim, 3, 64).expect("samples");
    let spectrum = super::spectrum::tests::harmonics();
    let (maps, _) = super::phase::tests::table1_maps();
    let (maps2, backlash, period) = (maps.clone(), s.pair.backlash, s.excitation.period);
    let sweep: super::bifurcation::BifurcationData =
        serde_json::to_value(super::bifurcation::tests::sweep("both"))
            .and_then(serde_json::from_value)
            .expect("sweep data");
    let multipliers = super::multipliers::tests::bouncing(0.8);
    let trace = super::trace::tests::data(200);
    let gearbox = {
        use crate::model::gearbox::Gearbox;
        let g = Gearbox::from_json(crate::scenario::GEARBOX_PRESETS[0].1).expect("preset");
        super::GearboxTotals::from(&crate::noise::gearbox::evaluate(&g).expect("evaluates"))
    };
    vec![
        (
            "time response",
            Box::new(move |a| {
                super::time_response::draw_time_response_with(a, &response, None, None, o).map(drop)
            }),
        ),
        (
            "spectrum",
            Box::new(move |a| {
                super::spectrum::draw_spectrum_with(
                    a,
                    &spectrum,
                    None,
                    None,
                    super::spectrum::AmplitudeScale::Linear,
                    o,
                )
                .map(drop)
            }),
        ),
        (
            "phase map",
            Box::new(move |a| {
                super::phase::draw_phase_map_with(
                    a,
                    &maps,
                    super::PhaseCoords::Gap,
                    backlash,
                    None,
                    o,
                )
                .map(drop)
            }),
        ),
        (
            "Poincaré map",
            Box::new(move |a| {
                super::phase::draw_poincare_map_with(a, &maps2, period, None, o).map(drop)
            }),
        ),
        (
            "bifurcation",
            Box::new(move |a| {
                super::bifurcation::draw_bifurcation_with(
                    a,
                    &sweep,
                    super::bifurcation::Quantity::Intensity,
                    super::bifurcation::Colouring::Branch,
                    o,
                )
                .map(drop)
            }),
        ),
        (
            "multipliers",
            Box::new(move |a| {
                super::multipliers::draw_multipliers_with(a, &multipliers, o).map(drop)
            }),
        ),
        (
            "trace fit",
            Box::new(move |a| super::trace::draw_trace_fit_with(a, &trace, o).map(drop)),
        ),
        (
            "gearbox",
            Box::new(move |a| {
                super::gearbox::draw_gearbox_totals_with(a, &gearbox, None, o).map(drop)
            }),
        ),
    ]
}

/// The regime map test's 5 × 4 map of table 1, as the draw export reads it.
fn regime_data() -> super::RegimeData {
    serde_json::to_value(super::regime::tests::table1_map())
        .and_then(serde_json::from_value)
        .expect("map data")
}

/// The regime map of [`regime_data`] in two metrics: a colour bar and period swatches.
fn regime_maps(o: &ChartOptions) -> Vec<Chart<'_>> {
    let regime = regime_data();
    let regime2 = regime.clone();
    vec![
        (
            "regime map",
            Box::new(move |a| {
                super::regime::draw_regime_map_with(a, &regime, super::Metric::Lyapunov, o)
                    .map(drop)
            }),
        ),
        (
            "regime map (period)",
            Box::new(move |a| {
                super::regime::draw_regime_map_with(a, &regime2, super::Metric::Period, o).map(drop)
            }),
        ),
    ]
}
