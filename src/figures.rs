//! One preset per result figure and table of the paper (Table 1, Figs. 4–14, Fig. 17, Table 2):
//! what the figure shows, which page panel reproduces it, the state that panel opens with, and
//! the assumptions the preset makes beyond the paper.
//!
//! The states are built from the shipped presets (`scenarios/*.json`), never from a copy of
//! them: a single-pair figure takes a sweep preset's base scenario and overrides the one field
//! the paper's figure changes (the backlash for Figs. 6–7, the idler mass for Figs. 10–11, the
//! amplitude H for Fig. 14); a bifurcation figure is a sweep preset as it is; Table 2 and Fig. 17
//! are the gearbox and optimisation presets. Every document is SI and is accepted by the same
//! parsers the page, the CLI and the JS API use ([`crate::model::Scenario::from_json`],
//! [`crate::analysis::sweep::SweepFile`], [`crate::model::gearbox::Gearbox::from_json`],
//! [`crate::optim::gearbox::OptimizeFile`]).
//!
//! The state document of each panel (JSON, as `rattlelab figure ID` prints it and
//! `figurePresets()` returns it):
//! - `single`: `{ "scenario": SCENARIO, "view": { "chartPeriods": 1..=50, "phaseCoords": "gap" |
//!   "idler", "spectrumSignal": "displacement" | "velocity" } }`;
//! - `bifurcation`: `{ "sweep": SWEEP, "view": { "quantity": "intensity" | "displacement",
//!   "colouring": "branch" | "motion" } }`;
//! - `gearbox`: `{ "gearbox": GEARBOX }`;
//! - `optimisation`: `{ "optimization": OPTIMIZATION }`.
//!
//! The assumptions are text: the base preset, its `notes` (quoted from the preset, so they say
//! what it reproduces of the paper and what not), the field this figure changes, how the
//! numerics differ from the paper's, and what to look at. They never state a simulation result
//! as a number; the claims the notes make are checked by `tests/figures.rs`.

use crate::doc::presets;
use serde::Serialize;
use serde_json::{json, Value};

/// Largest number of periods the page's time-response chart draws (`view.chartPeriods`).
pub const MAX_CHART_PERIODS: u32 = 50;

/// The ids of the figure presets, in the paper's order.
pub const FIGURE_IDS: &[&str] = &[
    "table1", "fig4", "fig5", "fig6a", "fig6b", "fig6c", "fig7a", "fig7b", "fig7c", "fig8", "fig9",
    "fig10", "fig11", "fig12", "fig13", "fig14", "fig17", "table2",
];

/// The page panel a figure preset opens.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Panel {
    /// The single-pair panel: time response, motion type, phase and Poincaré maps, spectrum.
    Single,
    /// The bifurcation panel: a sweep of one parameter.
    Bifurcation,
    /// The regime-map panel (no figure of the paper is a regime map; listed for completeness).
    Map,
    /// The gearbox panel: rattle noise of every idler in every working speed.
    Gearbox,
    /// The optimisation panel: DE, SA, GA and the Kriging loop on the gearbox.
    Optimisation,
}

impl Panel {
    /// The panel's name as the state document and the page spell it (`single`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Panel::Single => "single",
            Panel::Bifurcation => "bifurcation",
            Panel::Map => "map",
            Panel::Gearbox => "gearbox",
            Panel::Optimisation => "optimisation",
        }
    }
}

/// One paper figure (or table) as a page state.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FigurePreset {
    /// Identifier, e.g. `fig6b` (one of [`FIGURE_IDS`]).
    pub id: &'static str,
    /// The paper's label, e.g. `Fig. 6(b)`.
    pub figure: &'static str,
    /// What the paper's figure shows.
    pub title: String,
    /// The panel that reproduces it.
    pub panel: Panel,
    /// What the preset assumes beyond the paper, and what to look at.
    pub assumptions: String,
    /// The panel's state document (see the module docs), SI units.
    pub state: Value,
}

/// An identifier that names no figure preset.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown figure `{id}`; known figures: {}", FIGURE_IDS.join(", "))]
pub struct UnknownFigure {
    /// The identifier asked for.
    pub id: String,
}

/// How the paper's numerics differ from this solver's; said by every single-pair and sweep
/// figure.
const NUMERICS: &str = "Numerics: the paper integrates with a fixed step of 1 µs; rattlelab is \
event-driven and exact between impacts, and resolves chatter down to run.chatter_speed, so it \
counts low-speed chatter impacts the paper's step cannot see: impact counts per period can be \
higher than the paper's.";

/// The text of a shipped preset by name, from any of the preset lists.
fn preset_text(name: &str) -> &'static str {
    presets::find(name).unwrap_or_else(|| panic!("no shipped preset `{name}`"))
}

/// A shipped preset as a JSON value (the presets are compiled in and tested to parse).
fn preset_value(name: &str) -> Value {
    serde_json::from_str(preset_text(name))
        .unwrap_or_else(|e| panic!("shipped preset `{name}` is not JSON: {e}"))
}

/// A sweep preset's `notes`.
fn notes_of(doc: &Value) -> &str {
    doc["notes"].as_str().unwrap_or("")
}

/// The base scenario document of a sweep preset, with the sweep's `run` overrides laid on it
/// (as the sweep itself does).
fn sweep_base(sweep: &Value) -> Value {
    let mut s = match &sweep["scenario"] {
        Value::String(name) => preset_value(name),
        other => other.clone(),
    };
    if let Some(Value::Object(run)) = sweep.get("run") {
        if !s["run"].is_object() {
            s["run"] = json!({});
        }
        for (k, v) in run {
            s["run"][k] = v.clone();
        }
    }
    s
}

/// The one field a single-pair figure changes in its base scenario.
#[derive(Clone, Copy)]
enum Field {
    /// `pair.backlash`, m.
    Backlash,
    /// `pair.mass`, kg.
    Mass,
    /// `excitation.harmonics[0].amplitude`, rad/s.
    Amplitude,
}

impl Field {
    fn path(self) -> &'static str {
        match self {
            Field::Backlash => "pair.backlash",
            Field::Mass => "pair.mass",
            Field::Amplitude => "excitation.harmonics[0].amplitude",
        }
    }

    fn slot(self, scenario: &mut Value) -> &mut Value {
        match self {
            Field::Backlash => &mut scenario["pair"]["backlash"],
            Field::Mass => &mut scenario["pair"]["mass"],
            Field::Amplitude => &mut scenario["excitation"]["harmonics"][0]["amplitude"],
        }
    }
}

/// A single-pair figure: a sweep preset's base with one field changed.
struct Single {
    id: &'static str,
    figure: &'static str,
    /// What the paper shows, without the parameter value.
    shows: &'static str,
    sweep: &'static str,
    field: Field,
    /// The value in SI, and as the paper writes it.
    value: f64,
    shown: &'static str,
    chart_periods: u32,
    phase_coords: &'static str,
    /// What to look at, and what the paper reports for this figure.
    look: String,
}

fn single(f: &Single) -> FigurePreset {
    let sweep = preset_value(f.sweep);
    let mut scenario = sweep_base(&sweep);
    *f.field.slot(&mut scenario) = json!(f.value);
    let assumptions = format!(
        "Base: the scenario of the `{sweep}` preset with {path} set to {shown} (the paper's \
         value for this figure); every other field as in that preset. The preset's notes: {notes} \
         {NUMERICS} Look at: {look}",
        sweep = f.sweep,
        path = f.field.path(),
        shown = f.shown,
        notes = notes_of(&sweep),
        look = f.look,
    );
    FigurePreset {
        id: f.id,
        figure: f.figure,
        title: format!("{}, {}", f.shows, f.shown),
        panel: Panel::Single,
        assumptions,
        state: json!({
            "scenario": scenario,
            "view": {
                "chartPeriods": f.chart_periods,
                "phaseCoords": f.phase_coords,
                "spectrumSignal": "displacement",
            },
        }),
    }
}

fn bifurcation(
    id: &'static str,
    figure: &'static str,
    title: &str,
    sweep_name: &'static str,
    quantity: &'static str,
    look: &str,
) -> FigurePreset {
    let sweep = preset_value(sweep_name);
    let start = match sweep["start"].as_str().unwrap_or("cold") {
        "continuation" => "each value continuing from the previous value's final state",
        _ => "each value starting cold (at rest on flank 0)",
    };
    let direction = sweep["direction"].as_str().unwrap_or("forward");
    let assumptions = format!(
        "The `{sweep_name}` preset as shipped: {start}, direction {direction}. Its notes: \
         {notes} {NUMERICS} Points are coloured by motion class (no impact, periodic, periodic with \
         sticking, chaotic, aperiodic), which the paper reads off the pictures. Look at: {look}",
        notes = notes_of(&sweep),
    );
    FigurePreset {
        id,
        figure,
        title: title.to_string(),
        panel: Panel::Bifurcation,
        assumptions,
        state: json!({
            "sweep": sweep,
            "view": { "quantity": quantity, "colouring": "motion" },
        }),
    }
}

fn table1() -> FigurePreset {
    let scenario = preset_value("table1");
    let pair = &scenario["pair"];
    let num = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    let drag = num(&pair["drag_force"]);
    let mass = num(&pair["inertia"]) / num(&pair["idler_radius"]).powi(2);
    let assumptions = format!(
        "The `table1` preset: the paper's first-speed pair (Table 1) as printed, the idler given \
         by its inertia and pitch radius (m = I_g / R_i² = {mass:.4} kg). The paper gives no drag \
         for section 3: the preset assumes F = {drag} N, a drag deceleration F/m of {decel:.1} \
         m/s² (docs/model.md section 1; the paper's section-4 value of 14.5 N is far above the rattle \
         threshold of this excitation). With this drag the idler sticks once per period, so the \
         motion is period-1; the section-3 sweep presets choose lighter drags for that reason. \
         {NUMERICS} Look at: the time response (the idler x between the flanks y and y + j), the \
         motion summary, and the spectrum (lines at multiples of the base frequency 1/T = 12.5 \
         Hz only).",
        decel = drag / mass,
    );
    FigurePreset {
        id: "table1",
        figure: "Table 1",
        title: "Parameter values under the first gear speed".into(),
        panel: Panel::Single,
        assumptions,
        state: json!({
            "scenario": scenario,
            "view": { "chartPeriods": 3, "phaseCoords": "gap", "spectrumSignal": "displacement" },
        }),
    }
}

fn table2() -> FigurePreset {
    let gearbox = preset_value("table2-gearbox");
    let assumptions = format!(
        "The `table2-gearbox` preset. Its notes: {notes} Look at: the per-speed totals and the \
         worst case. The paper's initial totals are 75.49, 74.55, 77.41, 74.94 and 75.91 dB \
         (worst in 3rd speed); k and L_basic are fitted to all five (least squares in dB, \
         residuals in the notes), so the level agrees on average by construction, while which \
         speed is worst and how the speeds spread is the model's prediction (drag, k and \
         L_basic are not published). Each speed's floor (L_basic + 10 lg 4) is shown with it.",
        notes = notes_of(&gearbox),
    );
    FigurePreset {
        id: "table2",
        figure: "Table 2",
        title: "Structural parameters of each gear: rattle noise of the five-speed gearbox".into(),
        panel: Panel::Gearbox,
        assumptions,
        state: json!({ "gearbox": gearbox }),
    }
}

fn fig17() -> FigurePreset {
    let opt = preset_value("optimize-table2");
    let assumptions = format!(
        "The `optimize-table2` preset on the `table2-gearbox` preset (its drag, k and L_basic; \
         the paper's section-4 drag of 14.5 N is far above the rattle threshold of this \
         excitation and is not used). Its notes: {notes} The paper plots fitness against \
         iterations for SA, GA and DE from one run each; here every algorithm, and also the \
         Kriging loop of Fig. 16, gets the same budget of true evaluations with settings derived \
         from it (SA cools to its final temperature at the end of the budget, DE and the GA get \
         at least 14 generations), and with `seeds` of 2 or more each algorithm runs with the \
         seeds seed, seed + 1, … (within a seed DE, SA and the GA share their first points: \
         common random numbers). The convergence chart plots the first seed's best worst-case \
         level Y_r against true evaluations; the statistics chart the median over the seeds with \
         its interquartile band, which is how a ranking is judged (at least 10 seeds). Look at: \
         which algorithm ends lowest and how fast each gets there (the paper reports GA stalling \
         after 110 iterations and DE converging after 65), the table of median [Q1, Q3] and the \
         pairwise wins, and the before/after totals per speed.",
        notes = notes_of(&opt),
    );
    FigurePreset {
        id: "fig17",
        figure: "Fig. 17",
        title: "Searching procedure comparison: convergence of SA, GA and DE".into(),
        panel: Panel::Optimisation,
        assumptions,
        state: json!({ "optimization": opt }),
    }
}

const FIG6_LOOK: &str = "the time response (the idler x between the flanks y and y + j, \
impacts marked) and the motion summary (impacts per period on each flank, period n, sticking).";
const FIG7_LOOK: &str = "the amplitude spectrum of the idler displacement. A period-1 motion has \
lines only at multiples of the base frequency 1/T = 12.5 Hz; a line at 6.25 Hz needs period-2 \
motion, so compare with the period n in the motion summary.";

/// The single-pair figures of Figs. 6, 7, 10, 11 and 14.
fn singles() -> Vec<Single> {
    let backlash = |id: &'static str, figure, value, shown, paper: &str| {
        let (shows, look) = if id.starts_with("fig6") {
            ("Equivalent displacements", FIG6_LOOK)
        } else {
            ("Frequency spectrogram", FIG7_LOOK)
        };
        Single {
            id,
            figure,
            shows,
            sweep: "sweep-backlash",
            field: Field::Backlash,
            value,
            shown,
            chart_periods: 4,
            phase_coords: "gap",
            look: format!("{look} {paper}"),
        }
    };
    let fig6a = "The paper reports one impact per period here (and two per period in its Fig. 4 \
                 for this backlash) and mainly the base frequency 12.5 Hz.";
    let fig6b = "The paper reports three impacts per period here and lines at 12.5 Hz, 6.25 Hz \
                 and 25 Hz; compare with what the notes say of small backlash.";
    let fig6c = "The paper reports four impacts per period at the same positions in every \
                 period, the idler following the driver more closely than at larger backlash, \
                 and the half frequency 6.25 Hz as the main line; compare with what the notes \
                 say of small backlash.";
    vec![
        backlash("fig6a", "Fig. 6(a)", 0.2e-3, "j = 0.2 mm", fig6a),
        backlash("fig6b", "Fig. 6(b)", 0.15e-3, "j = 0.15 mm", fig6b),
        backlash("fig6c", "Fig. 6(c)", 0.06e-3, "j = 0.06 mm", fig6c),
        backlash("fig7a", "Fig. 7(a)", 0.2e-3, "j = 0.2 mm", fig6a),
        backlash("fig7b", "Fig. 7(b)", 0.15e-3, "j = 0.15 mm", fig6b),
        backlash("fig7c", "Fig. 7(c)", 0.06e-3, "j = 0.06 mm", fig6c),
        Single {
            id: "fig10",
            figure: "Fig. 10",
            shows: "Impact responses (equivalent displacement, frequency spectrogram)",
            sweep: "sweep-mass",
            field: Field::Mass,
            value: 0.1,
            shown: "m = 0.1 kg",
            chart_periods: 6,
            phase_coords: "gap",
            look: "the time response, the motion summary and the spectrum. The paper reports \
                   three impacts per period, period-three motion, and lines at 12.5 Hz and its \
                   harmonics; compare with what the notes say of light idlers."
                .into(),
        },
        Single {
            id: "fig11",
            figure: "Fig. 11",
            shows: "Impact responses (equivalent displacement, frequency spectrogram)",
            sweep: "sweep-mass",
            field: Field::Mass,
            value: 1.5,
            shown: "m = 1.5 kg",
            chart_periods: 6,
            phase_coords: "gap",
            look: "the time response, the motion summary and the spectrum. The paper reports \
                   two impacts per period at the same positions in adjacent periods, period-two \
                   motion and a main line at 6.25 Hz; compare with what the notes say of heavy \
                   idlers."
                .into(),
        },
        Single {
            id: "fig14",
            figure: "Fig. 14",
            shows: "Nonlinear dynamic responses of gear impact (displacement, phase map, \
                    Poincaré map)",
            sweep: "sweep-amplitude",
            field: Field::Amplitude,
            value: 1.5,
            shown: "H = 1.5 rad/s",
            chart_periods: 12,
            phase_coords: "gap",
            look: "the phase map in the gap plane (z, ż) and the Poincaré section at t = kT: \
                   the paper reads chaos off a non-repeating phase map and a scattered Poincaré \
                   cloud; here the motion summary also gives the class and the largest \
                   Lyapunov exponent. In the time response the paper sees periods without \
                   impacts beside periods with several, and more impacts on one flank than on \
                   the other."
                .into(),
        },
    ]
}

/// Every figure preset, in the order of [`FIGURE_IDS`].
pub fn figures() -> Vec<FigurePreset> {
    let mut singles: Vec<FigurePreset> = singles().iter().map(single).collect();
    let mut take = |id: &str| {
        let i = singles
            .iter()
            .position(|f| f.id == id)
            .unwrap_or_else(|| panic!("no single-pair figure `{id}`"));
        singles.remove(i)
    };
    let intensity = "the impact intensity I against the swept value (positive on flank 0, \
                     negative on flank 1, as the paper's (6) defines it; the paper's picture may \
                     show the other sign) and the motion class of each value.";
    let displacement = "the idler displacement X at the impacts against the swept value, and \
                        the motion class of each value.";
    let mut all = vec![
        table1(),
        bifurcation(
            "fig4",
            "Fig. 4",
            "Bifurcation of impact intensity against backlash j = 0.01–0.4 mm",
            "sweep-backlash",
            "intensity",
            &format!(
                "{intensity} The paper reports more than five impacts per period below 0.06 mm, \
                 four, three and two in the bands above, and the intensity growing with j."
            ),
        ),
        bifurcation(
            "fig5",
            "Fig. 5",
            "Bifurcation of equivalent displacement against backlash j = 0.01–0.4 mm",
            "sweep-backlash",
            "displacement",
            &format!(
                "{displacement} The paper reports asymmetric impact displacements, largest at \
                 0.4 mm."
            ),
        ),
    ];
    for id in ["fig6a", "fig6b", "fig6c", "fig7a", "fig7b", "fig7c"] {
        all.push(take(id));
    }
    all.push(bifurcation(
        "fig8",
        "Fig. 8",
        "Bifurcation of impact intensity against idler mass m = 0.1–2 kg",
        "sweep-mass",
        "intensity",
        &format!(
            "{intensity} The paper reports the intensity on both flanks growing linearly with \
             m, period three at 0.1 kg and period two above."
        ),
    ));
    all.push(bifurcation(
        "fig9",
        "Fig. 9",
        "Bifurcation of equivalent displacement against idler mass m = 0.1–2 kg",
        "sweep-mass",
        "displacement",
        &format!(
            "{displacement} The paper reports the displacements staying at a stable level as m \
             changes."
        ),
    ));
    all.push(take("fig10"));
    all.push(take("fig11"));
    all.push(bifurcation(
        "fig12",
        "Fig. 12",
        "Bifurcation of impact intensity against the speed-fluctuation amplitude H = 1–10 rad/s",
        "sweep-amplitude",
        "intensity",
        &format!(
            "{intensity} The paper reports chaotic clouds for H = 1–2 rad/s, period two for \
             2–9 rad/s, three or four impacts per period above, and the intensity growing \
             with H."
        ),
    ));
    all.push(bifurcation(
        "fig13",
        "Fig. 13",
        "Bifurcation of equivalent displacement against the speed-fluctuation amplitude H = \
         1–10 rad/s",
        "sweep-amplitude",
        "displacement",
        &format!(
            "{displacement} The paper reports the same bands as Fig. 12 and the displacement \
             growing with H."
        ),
    ));
    all.push(take("fig14"));
    all.push(fig17());
    all.push(table2());
    all
}

/// The figure preset `id` (one of [`FIGURE_IDS`]).
pub fn figure(id: &str) -> Result<FigurePreset, UnknownFigure> {
    figures()
        .into_iter()
        .find(|f| f.id == id)
        .ok_or_else(|| UnknownFigure { id: id.to_string() })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figures_come_in_the_order_of_the_id_list() {
        let ids: Vec<&str> = figures().iter().map(|f| f.id).collect();
        assert_eq!(ids, FIGURE_IDS);
    }

    #[test]
    fn an_unknown_id_names_the_known_ones() {
        let e = figure("fig99").expect_err("no such figure");
        let text = e.to_string();
        assert!(text.contains("fig99"), "{text}");
        for id in FIGURE_IDS {
            assert!(text.contains(id), "{text} lacks {id}");
        }
    }

    #[test]
    fn sweep_run_overrides_reach_the_base_scenario() {
        let sweep = json!({
            "scenario": { "pair": {}, "run": { "transient_periods": 5 } },
            "run": { "record_periods": 7 },
        });
        let base = sweep_base(&sweep);
        assert_eq!(
            base["run"],
            json!({ "transient_periods": 5, "record_periods": 7 })
        );
        let named = sweep_base(&json!({ "scenario": "table1" }));
        assert_eq!(named, preset_value("table1"));
    }
}
