//! The paper-figure presets (`rattlelab::figures`): one per result figure and table, each state
//! accepted by the parsers the page, the CLI and the JS API use, built from the shipped presets
//! with only the figure's own field changed, and reproducing what the base presets' notes say
//! this model reproduces.

use rattlelab::analysis::motion::{MotionClass, MotionType};
use rattlelab::analysis::spectrum::{spectrum, Signal, Spectrum};
use rattlelab::analysis::sweep::{SweepFile, SWEEP_PRESETS};
use rattlelab::chart::{Colouring, PhaseCoords, Quantity};
use rattlelab::figures::{figure, figures, FigurePreset, Panel, FIGURE_IDS, MAX_CHART_PERIODS};
use rattlelab::model::gearbox::Gearbox;
use rattlelab::noise::gearbox::evaluate;
use rattlelab::optim::gearbox::{OptimizeFile, OPTIMIZE_PRESETS};
use rattlelab::scenario::{parse_file, GEARBOX_PRESETS, PRESETS};
use rattlelab::solver::{simulate_with, Options, Simulation};
use rattlelab::Scenario;
use serde_json::Value;
use std::collections::BTreeSet;

/// The result figures and tables of the paper's sections 3 and 4, as the task lists them.
const PAPER: &[&str] = &[
    "table1", "fig4", "fig5", "fig6a", "fig6b", "fig6c", "fig7a", "fig7b", "fig7c", "fig8", "fig9",
    "fig10", "fig11", "fig12", "fig13", "fig14", "fig17", "table2",
];

fn preset_json(list: &[(&str, &str)], name: &str) -> Value {
    let text = list
        .iter()
        .find(|(n, _)| *n == name)
        .unwrap_or_else(|| panic!("preset {name}"))
        .1;
    serde_json::from_str(text).expect("preset is JSON")
}

fn fig(id: &str) -> FigurePreset {
    figure(id).unwrap_or_else(|e| panic!("{e}"))
}

fn scenario_doc(id: &str) -> Value {
    fig(id).state["scenario"].clone()
}

fn scenario(id: &str) -> Scenario {
    Scenario::from_json(&scenario_doc(id).to_string()).expect("valid scenario")
}

fn run(id: &str) -> Simulation {
    let opts = Options {
        keep_trajectory: true,
        keep_transient: false,
    };
    simulate_with(&scenario(id), opts, &mut |_, _| true).expect("runs")
}

fn keys(v: &Value) -> BTreeSet<&str> {
    v.as_object()
        .expect("an object")
        .keys()
        .map(String::as_str)
        .collect()
}

#[test]
fn the_ids_are_unique_and_exactly_the_papers_result_figures() {
    let all = figures();
    let ids: Vec<&str> = all.iter().map(|f| f.id).collect();
    let unique: BTreeSet<&str> = ids.iter().copied().collect();
    assert_eq!(unique.len(), ids.len(), "duplicate ids in {ids:?}");
    assert_eq!(unique, PAPER.iter().copied().collect::<BTreeSet<_>>());
    assert_eq!(FIGURE_IDS, ids.as_slice());
    for f in &all {
        let expected = match f.id {
            "fig4" | "fig5" | "fig8" | "fig9" | "fig12" | "fig13" => Panel::Bifurcation,
            "table2" => Panel::Gearbox,
            "fig17" => Panel::Optimisation,
            _ => Panel::Single,
        };
        assert_eq!(f.panel, expected, "{}", f.id);
        // `fig6b` is "Fig. 6(b)", `table1` is "Table 1".
        let number: String = f.id.chars().filter(char::is_ascii_digit).collect();
        assert!(f.figure.contains(&number), "{} is {}", f.id, f.figure);
        assert!(f.figure.starts_with(if f.id.starts_with("fig") {
            "Fig. "
        } else {
            "Table "
        }));
        if let Some(letter) = f.id.strip_prefix("fig").and_then(|r| r.chars().last()) {
            if letter.is_ascii_alphabetic() {
                assert!(f.figure.ends_with(&format!("({letter})")), "{}", f.figure);
            }
        }
        assert!(!f.title.is_empty() && !f.assumptions.is_empty());
        let v = serde_json::to_value(f).unwrap();
        assert_eq!(
            keys(&v),
            ["assumptions", "figure", "id", "panel", "state", "title"].into()
        );
        assert_eq!(v["panel"], f.panel.name());
    }
    let e = figure("fig15").expect_err("Fig. 15 is a schematic, not a result");
    assert!(e.to_string().contains("fig14") && e.to_string().contains("table2"));
}

#[test]
fn every_state_validates_with_the_parsers_the_page_uses() {
    for f in figures() {
        let s = &f.state;
        match f.panel {
            Panel::Single => {
                assert_eq!(keys(s), ["scenario", "view"].into(), "{}", f.id);
                let sc = Scenario::from_json(&s["scenario"].to_string())
                    .unwrap_or_else(|e| panic!("{}: {e}", f.id));
                let view = &s["view"];
                assert_eq!(
                    keys(view),
                    ["chartPeriods", "phaseCoords", "spectrumSignal"].into()
                );
                let n = view["chartPeriods"].as_u64().expect("a whole number");
                assert!((1..=u64::from(MAX_CHART_PERIODS)).contains(&n), "{}", f.id);
                assert!(n <= u64::from(sc.run().record_periods), "{}", f.id);
                PhaseCoords::parse(view["phaseCoords"].as_str().unwrap()).unwrap();
                let _: Signal = serde_json::from_value(view["spectrumSignal"].clone())
                    .unwrap_or_else(|e| panic!("{}: {e}", f.id));
            }
            Panel::Bifurcation => {
                assert_eq!(keys(s), ["sweep", "view"].into(), "{}", f.id);
                let file: SweepFile = parse_file(&s["sweep"].to_string()).unwrap();
                file.validate().unwrap_or_else(|e| panic!("{}: {e}", f.id));
                let view = &s["view"];
                assert_eq!(keys(view), ["colouring", "quantity"].into());
                Quantity::parse(view["quantity"].as_str().unwrap()).unwrap();
                Colouring::parse(view["colouring"].as_str().unwrap()).unwrap();
            }
            Panel::Gearbox => {
                assert_eq!(keys(s), ["gearbox"].into());
                Gearbox::from_json(&s["gearbox"].to_string()).unwrap();
            }
            Panel::Optimisation => {
                assert_eq!(keys(s), ["optimization"].into());
                let file: OptimizeFile = parse_file(&s["optimization"].to_string()).unwrap();
                file.validate().unwrap();
            }
            Panel::Map => panic!("{}: no paper figure is a regime map", f.id),
        }
    }
}

#[test]
fn bifurcation_figures_are_the_sweep_presets_with_the_papers_axis() {
    for (id, sweep, quantity) in [
        ("fig4", "sweep-backlash", "intensity"),
        ("fig5", "sweep-backlash", "displacement"),
        ("fig8", "sweep-mass", "intensity"),
        ("fig9", "sweep-mass", "displacement"),
        ("fig12", "sweep-amplitude", "intensity"),
        ("fig13", "sweep-amplitude", "displacement"),
    ] {
        let f = fig(id);
        assert_eq!(f.state["sweep"], preset_json(SWEEP_PRESETS, sweep), "{id}");
        assert_eq!(f.state["view"]["quantity"], quantity, "{id}");
        let notes = preset_json(SWEEP_PRESETS, sweep)["notes"].clone();
        assert!(f.assumptions.contains(notes.as_str().unwrap()), "{id}");
    }
    assert_eq!(
        fig("table2").state["gearbox"],
        preset_json(GEARBOX_PRESETS, "table2-gearbox")
    );
    assert_eq!(
        fig("fig17").state["optimization"],
        preset_json(OPTIMIZE_PRESETS, "optimize-table2")
    );
    assert_eq!(
        fig("table1").state["scenario"],
        preset_json(PRESETS, "table1")
    );
}

/// Puts `value` at `path` (`pair.backlash`, `excitation.harmonics[0].amplitude`, ...).
fn slot<'a>(doc: &'a mut Value, path: &str) -> &'a mut Value {
    path.split('.')
        .fold(doc, |v, key| match key.split_once('[') {
            Some((name, index)) => {
                let i: usize = index.trim_end_matches(']').parse().unwrap();
                &mut v[name][i]
            }
            None => &mut v[key],
        })
}

#[test]
fn single_pair_figures_change_only_the_papers_field_of_the_sweep_base() {
    for (id, sweep, path, value) in [
        ("fig6a", "sweep-backlash", "pair.backlash", 0.2e-3),
        ("fig6b", "sweep-backlash", "pair.backlash", 0.15e-3),
        ("fig6c", "sweep-backlash", "pair.backlash", 0.06e-3),
        ("fig7a", "sweep-backlash", "pair.backlash", 0.2e-3),
        ("fig7b", "sweep-backlash", "pair.backlash", 0.15e-3),
        ("fig7c", "sweep-backlash", "pair.backlash", 0.06e-3),
        ("fig10", "sweep-mass", "pair.mass", 0.1),
        ("fig11", "sweep-mass", "pair.mass", 1.5),
        (
            "fig14",
            "sweep-amplitude",
            "excitation.harmonics[0].amplitude",
            1.5,
        ),
    ] {
        let base = preset_json(SWEEP_PRESETS, sweep)["scenario"].clone();
        let mut doc = scenario_doc(id);
        let changed = slot(&mut doc, path);
        assert_eq!(changed.as_f64(), Some(value), "{id}: {path}");
        *changed = slot(&mut base.clone(), path).clone();
        assert_eq!(doc, base, "{id}: only {path} differs from the {sweep} base");
        let f = fig(id);
        assert!(f.assumptions.contains(sweep) && f.assumptions.contains(path));
    }
    // Fig. 7 is Fig. 6's motion seen as a spectrum.
    for (six, seven) in [("fig6a", "fig7a"), ("fig6b", "fig7b"), ("fig6c", "fig7c")] {
        assert_eq!(scenario_doc(six), scenario_doc(seven));
        assert_eq!(fig(seven).state["view"]["spectrumSignal"], "displacement");
    }
    assert_eq!(fig("fig14").state["view"]["phaseCoords"], "gap");
}

fn amplitude_at(spec: &Spectrum, f: f64) -> f64 {
    spec.amplitude[(f / spec.resolution_hz).round() as usize]
}

/// A T-periodic motion has spectral lines only at multiples of 1/T; a period-2 motion would add
/// a line at 1/(2T).
fn assert_period_one_spectrum(sim: &Simulation, id: &str) {
    let spec = spectrum(sim, Signal::Displacement, None, 256, 8).unwrap();
    let base = 1.0 / scenario(id).excitation().period();
    assert!(
        amplitude_at(&spec, base / 2.0) < 1e-9 * spec.peaks[0].amplitude,
        "{id}: a line at half the base frequency"
    );
    for p in &spec.peaks {
        let m = p.frequency_hz / base;
        assert!(
            (m - m.round()).abs() < 1e-9,
            "{id}: line at {} Hz",
            p.frequency_hz
        );
    }
}

#[test]
fn the_backlash_figures_show_what_the_backlash_notes_claim() {
    // Notes: "below about 0.17 mm this model sticks once per period (period-1 ...)".
    let runs: Vec<(f64, MotionType)> = ["fig6c", "fig6b", "fig6a"]
        .iter()
        .map(|id| {
            let sim = run(id);
            let m = MotionType::of(&sim);
            let j = scenario(id).pair().backlash();
            if j < 0.17e-3 {
                assert_eq!(m.class, MotionClass::PeriodicSticking, "{id}");
                assert_eq!(m.period, Some(1), "{id}");
                assert_eq!(m.lyapunov_per_period, None, "{id}: superstable");
                assert_period_one_spectrum(&sim, id);
            }
            (j, m)
        })
        .collect();
    assert_eq!(runs.iter().filter(|(j, _)| *j < 0.17e-3).count(), 2);
    // Notes: "the impact intensity grows with the backlash, and small backlash gives many
    // impacts per period".
    for w in runs.windows(2) {
        let ((j0, m0), (j1, m1)) = (&w[0], &w[1]);
        assert!(
            m1.max_abs_intensity > m0.max_abs_intensity,
            "largest |I| at j = {j1} m not above j = {j0} m"
        );
    }
    let (smallest, largest) = (&runs[0].1, &runs[2].1);
    assert!(smallest.impacts_per_period > largest.impacts_per_period);
}

#[test]
fn the_mass_figures_show_what_the_mass_notes_claim() {
    // Notes: "light idlers (m up to 0.5 kg) stick once per period (period-1, superstable)".
    let light = run("fig10");
    let m = MotionType::of(&light);
    assert_eq!(m.class, MotionClass::PeriodicSticking);
    assert_eq!(m.period, Some(1));
    assert_eq!(m.lyapunov_per_period, None);
    assert_period_one_spectrum(&light, "fig10");
    // Notes: "the impact intensity grows about linearly with the mass".
    let heavy = MotionType::of(&run("fig11"));
    assert!(heavy.max_abs_intensity > m.max_abs_intensity);
}

#[test]
fn fig14_is_chaotic_with_a_scattered_poincare_section() {
    // Notes of sweep-amplitude: "chaotic motion around H = 1.5-2 rad/s (positive Lyapunov
    // exponent, scattered Poincare section, as Fig. 14)".
    let sim = run("fig14");
    let m = MotionType::of(&sim);
    assert_eq!(m.class, MotionClass::Chaotic);
    assert_eq!(m.period, None);
    assert!(m.lyapunov_per_period.is_some_and(|l| l > 0.0), "{m:?}");
    // A period-n orbit has n distinct points on the section; the detector looks up to n = 32.
    // Points are told apart on a grid of 1e-6 of the backlash, the periodicity test's tolerance.
    let j = scenario("fig14").pair().backlash();
    let distinct: BTreeSet<i64> = sim
        .strobe
        .iter()
        .map(|p| (p.z / j * 1e6).round() as i64)
        .collect();
    assert!(
        distinct.len() > 32,
        "{} distinct section points",
        distinct.len()
    );
}

#[test]
fn table1_sticks_once_per_period_and_table2_meets_its_calibration() {
    // docs/model.md: with Table 1's assumed 0.7 N drag the idler sticks once per period.
    let sim = run("table1");
    let m = MotionType::of(&sim);
    assert_eq!(m.class, MotionClass::PeriodicSticking);
    assert_eq!(m.period, Some(1));
    assert_period_one_spectrum(&sim, "table1");
    // Notes of table2-gearbox: k and L_basic are the least-squares fit to the paper's five
    // initial totals, so its residuals have zero mean (L_basic free) and the fit is a fixed point.
    let g = Gearbox::from_json(&fig("table2").state["gearbox"].to_string()).unwrap();
    let r = evaluate(&g).unwrap();
    let paper = [75.49, 74.55, 77.41, 74.94, 75.91];
    let mean = (r.speeds.iter().zip(paper))
        .map(|(s, t)| s.total_db - t)
        .sum::<f64>()
        / 5.0;
    assert!(mean.abs() < 1e-9, "mean residual {mean} dB");
}
