//! Fuzzing every document parser (docs/formats.md: scenario, sweep, map, gearbox, optimisation)
//! with proptest: (a) arbitrary JSON — random structure with keys drawn from the format's own
//! field names, wrong types, NaN-like strings, huge, negative, zero and subnormal numbers, deep
//! nesting, truncated or garbled text; (b) near-valid documents — every shipped preset with one
//! (or a few) of its fields set to an extreme value (0, −0, ±1e-300, ±1e300, 1e6, a fraction
//! where a whole number is expected, an empty or a 10 000-element array, a wrong type, a missing
//! or an extra field).
//!
//! The contract checked (docs/formats.md, "Errors"): parsing and validating either gives a
//! document or an error whose message names a field of the document format — the field list is
//! read from the format's tables, never from the messages; nothing panics (proptest reports a
//! panic as a failure); and a validated document holds only finite numbers and reads back the
//! same from its normalised form. The command line gives the same message, with exit status 2.
//!
//! Deterministic: a fixed seed and no persistence files (`tests/common/fuzz.rs`);
//! `PROPTEST_CASES=N` runs a longer campaign, `PROPTEST_RNG_SEED=S` another sequence.

#[path = "common/fuzz.rs"]
mod fuzz;

use proptest::prelude::*;
use rattlelab::analysis::sweep::{MapFile, SweepFile};
use rattlelab::doc::parse_file;
use rattlelab::doc::presets::{GEARBOX_PRESETS, OPTIMIZE_PRESETS, PRESETS, SWEEP_PRESETS};
use rattlelab::error::ParamError;
use rattlelab::model::gearbox::Gearbox;
use rattlelab::optim::gearbox::OptimizeFile;
use rattlelab::Scenario;
use serde_json::{json, Map, Value};
use std::collections::BTreeSet;
use std::sync::OnceLock;

const KINDS: [&str; 5] = ["scenario", "sweep", "map", "gearbox", "optimization"];

/// The format's field paths of each kind, read once from docs/formats.md.
fn fields(kind: &str) -> &'static BTreeSet<String> {
    static ALL: OnceLock<Vec<(&'static str, BTreeSet<String>)>> = OnceLock::new();
    let all = ALL.get_or_init(|| {
        KINDS
            .iter()
            .map(|k| (*k, fuzz::format_fields(fuzz::sections(k))))
            .collect()
    });
    &all.iter().find(|(k, _)| *k == kind).expect("a kind").1
}

/// Why a document failed the contract.
#[derive(Debug)]
enum Failure {
    /// The document was refused with this error (it must name a field).
    Refused(ParamError),
    /// The document validated but broke a promise of a validated document.
    Broken(String),
}

impl From<ParamError> for Failure {
    fn from(e: ParamError) -> Self {
        Failure::Refused(e)
    }
}

macro_rules! ensure {
    ($cond:expr, $($msg:tt)*) => {
        if !$cond {
            return Err(Failure::Broken(format!($($msg)*)));
        }
    };
}

/// Parses and validates `text` as a document of `kind`; on success, checks what a validated
/// document promises (finite numbers, a normalised form that validates back to the same, every
/// swept value valid).
fn parse(kind: &str, text: &str) -> Result<(), Failure> {
    match kind {
        "scenario" => {
            let s = Scenario::from_json(text)?;
            check_scenario(&s, "the scenario")?;
        }
        "sweep" => {
            let sw = parse_file::<SweepFile>(text)?.validate()?;
            check_scenario(sw.base(), "the sweep's base")?;
            let n = sw.values().len();
            ensure!((1..=10_000).contains(&n), "{n} values");
            for &v in sw.values() {
                // docs/formats.md: every value of the range is a valid value of the parameter.
                if let Err(e) = sw.parameter().set(sw.base(), v) {
                    ensure!(
                        false,
                        "the sweep validated, but its value {v} does not: {e}"
                    );
                }
            }
        }
        "map" => {
            let m = parse_file::<MapFile>(text)?.validate()?;
            check_scenario(m.base(), "the map's base")?;
            let (px, py) = m.parameters();
            let (xs, ys) = m.values();
            ensure!(xs.len() * ys.len() <= 250_000, "more cells than the limit");
            for (p, vs) in [(px, xs), (py, ys)] {
                for &v in vs {
                    if let Err(e) = p.set(m.base(), v) {
                        ensure!(
                            false,
                            "the sweep validated, but its axis value {v} does not: {e}"
                        );
                    }
                }
            }
        }
        "gearbox" => check_gearbox(&Gearbox::from_json(text)?)?,
        "optimization" => {
            let o = parse_file::<OptimizeFile>(text)?.validate()?;
            check_gearbox(o.base())?;
            let b = o.bounds();
            for i in 0..o.variables().len() {
                let (lo, hi) = (b.lower()[i], b.upper()[i]);
                ensure!(
                    lo.is_finite() && hi.is_finite() && lo < hi,
                    "bounds {lo}, {hi}"
                );
            }
            ensure!(
                (10..=100_000).contains(&o.budget()),
                "budget {}",
                o.budget()
            );
        }
        other => unreachable!("{other}"),
    }
    Ok(())
}

/// A validated scenario holds finite numbers only and its normalised form validates back to it.
fn check_scenario(s: &Scenario, what: &str) -> Result<(), Failure> {
    let file = s.to_file();
    let bad = fuzz::non_finite(&file);
    ensure!(bad.is_empty(), "{what} holds non-finite numbers: {bad:?}");
    let back = file.validate();
    ensure!(
        back.as_ref() == Ok(s),
        "{what} does not read back: {back:?}"
    );
    Ok(())
}

/// A validated gearbox: every idler scenario it runs (the first few stages and speeds) is a
/// valid scenario.
fn check_gearbox(g: &Gearbox) -> Result<(), Failure> {
    let n = g.stages().len().min(4);
    for e in 1..=n {
        for i in (1..=n).filter(|&i| i != e) {
            check_scenario(&g.idler_scenario(i, e), "an idler scenario")?;
        }
    }
    ensure!(
        g.k().is_finite() && g.l_basic().is_finite(),
        "k or l_basic not finite"
    );
    Ok(())
}

/// What is wrong with the outcome of `text` as `kind`, if anything.
fn violation(kind: &str, text: &str) -> Option<String> {
    match parse(kind, text) {
        Ok(()) => None,
        Err(Failure::Refused(e)) => fuzz::check_named(&e, fields(kind)).err(),
        Err(Failure::Broken(m)) => Some(m),
    }
}

/// Parse `text` as `kind` and assert the contract. (Every finding of the first campaigns,
/// F1–F9, is fixed and has its regression test at the end of this file.)
fn assert_contract(kind: &str, text: &str) -> Result<(), TestCaseError> {
    let Some(m) = violation(kind, text) else {
        return Ok(());
    };
    Err(TestCaseError::fail(format!(
        "{kind}: {m}\ninput: {}",
        clip(text)
    )))
}

/// The largest char boundary of `text` at or below `i`.
fn char_boundary(text: &str, i: usize) -> usize {
    (0..=i.min(text.len()))
        .rev()
        .find(|&k| text.is_char_boundary(k))
        .unwrap_or(0)
}

fn clip(text: &str) -> String {
    if text.len() > 600 {
        format!(
            "{}… ({} bytes)",
            &text[..char_boundary(text, 600)],
            text.len()
        )
    } else {
        text.to_string()
    }
}

// ---------------------------------------------------------------------------------------------
// (a) Arbitrary JSON.

/// Numbers a parser must survive: zeros, extremes, subnormals, fractions, big whole numbers.
fn extreme_number() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        Just(-0.0),
        Just(1e-300),
        Just(-1e-300),
        Just(5e-324),
        Just(2.2250738585072014e-308),
        Just(1e300),
        Just(-1e300),
        Just(f64::MAX),
        Just(-f64::MAX),
        Just(1e6),
        Just(1e6 + 1.0),
        Just(0.5),
        Just(1.5),
        Just(-1.0),
        Just(4294967296.0),
        Just(9007199254740993.0),
        Just(1e12),
        Just(1e12 + 1.0),
        Just(1e13),
        Just(9e15),
        any::<f64>().prop_filter("finite", |v| v.is_finite()),
        (-1e4f64..1e4),
        (0u32..20).prop_map(f64::from),
    ]
}

fn number_value() -> impl Strategy<Value = Value> {
    extreme_number().prop_map(|v| json!(v))
}

/// Strings that look like numbers, names the documents use, and preset names.
fn odd_string() -> impl Strategy<Value = String> {
    let words: Vec<String> = [
        "NaN",
        "nan",
        "Infinity",
        "-Infinity",
        "inf",
        "1e999",
        "0",
        "",
        " ",
        "table1",
        "table2-gearbox",
        "sweep-backlash",
        "input",
        "output",
        "cold",
        "continuation",
        "forward",
        "backward",
        "both",
        "de",
        "sa",
        "ga",
        "sbo",
        "mean",
        "expected_improvement",
        "backlash",
        "pair.backlash",
        "harmonics[0].amplitude",
        "harmonics[99].phase",
        "stages[0].mass",
        "stages[999].backlash",
        "excitation.harmonics[0].amplitude",
        "pair.colour",
        "\u{0}",
        "é∞",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain(fuzz::leaf_names())
    .collect();
    prop::sample::select(words)
}

fn key() -> impl Strategy<Value = String> {
    let mut keys = fuzz::leaf_names();
    keys.extend(["unknown", "Mass", "pair ", ""].map(String::from));
    prop::sample::select(keys)
}

/// Random JSON with the format's keys.
fn arbitrary_json() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        number_value(),
        number_value(),
        odd_string().prop_map(Value::String),
    ];
    leaf.prop_recursive(6, 96, 8, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..6).prop_map(Value::Array),
            prop::collection::vec((key(), inner), 0..8)
                .prop_map(|kv| Value::Object(kv.into_iter().collect::<Map<_, _>>())),
        ]
    })
}

/// A document-shaped object: the top-level keys of some kind with random values.
fn document_shaped() -> impl Strategy<Value = Value> {
    let tops = [
        "pair",
        "excitation",
        "run",
        "scenario",
        "parameter",
        "from",
        "to",
        "steps",
        "start",
        "direction",
        "x",
        "y",
        "stages",
        "engine",
        "noise",
        "center_distance",
        "gearbox",
        "variables",
        "constraints",
        "algorithms",
        "budget",
        "seed",
        "sbo",
        "notes",
    ];
    prop::collection::vec(
        (prop::sample::select(tops.to_vec()), arbitrary_json()),
        0..8,
    )
    .prop_map(|kv| {
        Value::Object(
            kv.into_iter()
                .map(|(k, v)| (k.to_string(), v))
                .collect::<Map<_, _>>(),
        )
    })
}

/// How a text is damaged before it is parsed.
#[derive(Debug, Clone)]
enum Damage {
    None,
    /// Cut at a fraction of its length.
    Truncate(f64),
    /// A raw token inserted at a fraction of its length.
    Insert(f64, &'static str),
    /// Nested inside this many arrays.
    Nest(usize),
}

fn damage() -> impl Strategy<Value = Damage> {
    prop_oneof![
        3 => Just(Damage::None),
        1 => (0.0f64..1.0).prop_map(Damage::Truncate),
        1 => (0.0f64..1.0, prop::sample::select(vec![
            "NaN", "Infinity", "-", "1e999", "-1e999", ",", "}", "]", "\"", "\\u", "0x10", "01",
            "1.", ".5", "+1", "\u{feff}", "\u{0}", "//", "true", "null",
        ])).prop_map(|(f, t)| Damage::Insert(f, t)),
        1 => (100usize..300).prop_map(Damage::Nest),
    ]
}

fn apply(text: &str, d: &Damage) -> String {
    let at = |f: f64| char_boundary(text, (f * text.len() as f64) as usize);
    match d {
        Damage::None => text.to_string(),
        Damage::Truncate(f) => text[..at(*f)].to_string(),
        Damage::Insert(f, t) => format!("{}{t}{}", &text[..at(*f)], &text[at(*f)..]),
        Damage::Nest(n) => format!("{}{text}{}", "[".repeat(*n), "]".repeat(*n)),
    }
}

proptest! {
    #![proptest_config(fuzz::config(48))]

    /// (a) Random JSON values (damaged or not) through every parser.
    #[test]
    fn arbitrary_json_gives_a_document_or_a_named_error(
        v in prop_oneof![arbitrary_json(), document_shaped()],
        d in damage(),
    ) {
        let text = apply(&v.to_string(), &d);
        for kind in KINDS {
            assert_contract(kind, &text)?;
        }
    }

    /// (a) Random bytes, and a preset cut short or garbled at a random place.
    #[test]
    fn garbled_text_gives_a_named_error(
        bytes in prop::collection::vec(any::<u8>(), 0..64),
        preset in 0usize..presets().len(),
        d in damage(),
    ) {
        let junk = String::from_utf8_lossy(&bytes).into_owned();
        let (kind, doc) = &presets()[preset];
        for kind in KINDS {
            assert_contract(kind, &junk)?;
        }
        assert_contract(kind, &apply(&doc.to_string(), &d))?;
    }
}

// ---------------------------------------------------------------------------------------------
// (b) Near-valid documents: a shipped preset with one field set to an extreme value.

/// Every shipped preset by kind, as JSON, and a regime map built on a sweep preset's scenario.
fn presets() -> &'static Vec<(&'static str, Value)> {
    static P: OnceLock<Vec<(&'static str, Value)>> = OnceLock::new();
    P.get_or_init(|| {
        let read = |t: &str| serde_json::from_str::<Value>(t).expect("a preset is JSON");
        let mut out = Vec::new();
        out.extend(PRESETS.iter().map(|(_, t)| ("scenario", read(t))));
        out.extend(SWEEP_PRESETS.iter().map(|(_, t)| ("sweep", read(t))));
        out.extend(GEARBOX_PRESETS.iter().map(|(_, t)| ("gearbox", read(t))));
        out.extend(
            OPTIMIZE_PRESETS
                .iter()
                .map(|(_, t)| ("optimization", read(t))),
        );
        // Inline gearbox, so that its fields are reached through the optimisation too.
        let mut inline = read(OPTIMIZE_PRESETS[0].1);
        inline["gearbox"] = read(GEARBOX_PRESETS[0].1);
        out.push(("optimization", inline));
        let sweep = read(SWEEP_PRESETS[0].1);
        out.push((
            "map",
            json!({
                "notes": "backlash against drag",
                "scenario": sweep["scenario"],
                "x": { "parameter": "backlash", "from": 1e-4, "to": 3e-4, "steps": 3 },
                "y": { "parameter": "pair.drag_force", "from": 0.1, "to": 0.7, "steps": 2 },
                "run": { "transient_periods": 10, "record_periods": 5 }
            }),
        ));
        let mut engine = read(GEARBOX_PRESETS[0].1);
        let obj = engine.as_object_mut().expect("object");
        obj.remove("excitation");
        obj.insert(
            "engine".into(),
            json!({ "rpm": 1500, "cylinders": 4,
                    "orders": [{ "order": 2, "amplitude": 6.0, "phase": 0.1 },
                               { "order": 0.5, "amplitude": 1.0 }] }),
        );
        out.push(("gearbox", engine));
        for (_, v) in &mut out {
            add_optional_fields(v);
        }
        out
    })
}

/// Spells out optional fields the presets leave to their defaults, so that mutations reach
/// them too: the scenario run settings, inertia and drag torque forms, sbo settings.
fn add_optional_fields(v: &mut Value) {
    if let Some(run) = v.get_mut("run").and_then(Value::as_object_mut) {
        run.entry("chatter_speed").or_insert(json!(1e-4));
        run.entry("max_events").or_insert(json!(2_000_000));
    }
    if let Some(s) = v.get_mut("scenario").filter(|s| s.is_object()) {
        add_optional_fields(s);
    }
    if let Some(pair) = v.get_mut("pair").and_then(Value::as_object_mut) {
        pair.insert("idler_radius".into(), json!(0.03));
    }
    if v.get("variables").is_some() {
        v["sbo"] = json!({ "initial_points": 12, "infill": "mean", "tolerance_db": 0.01 });
        v["constraints"] = json!([{ "terms": [{ "parameter": "stages[0].mass", "coefficient": 1.0 },
                                              { "parameter": "stages[1].mass", "coefficient": 1.0 }],
                                    "at_most": 0.6 }]);
        v["algorithms"] = json!(["de", "sbo"]);
        v["budget"] = json!(40);
        v["seed"] = json!(7);
    }
}

/// Every path (object keys and array indices) of a JSON value, the root included.
fn paths(v: &Value) -> Vec<Vec<PathStep>> {
    let mut out = vec![Vec::new()];
    let mut stack = vec![(Vec::new(), v)];
    while let Some((p, v)) = stack.pop() {
        let children: Vec<(PathStep, &Value)> = match v {
            Value::Object(m) => m
                .iter()
                .map(|(k, c)| (PathStep::Key(k.clone()), c))
                .collect(),
            Value::Array(a) => a
                .iter()
                .enumerate()
                .map(|(i, c)| (PathStep::Index(i), c))
                .collect(),
            _ => Vec::new(),
        };
        for (step, c) in children {
            let mut q: Vec<PathStep> = p.clone();
            q.push(step);
            out.push(q.clone());
            stack.push((q, c));
        }
    }
    out
}

#[derive(Debug, Clone, PartialEq)]
enum PathStep {
    Key(String),
    Index(usize),
}

fn get_mut<'a>(v: &'a mut Value, path: &[PathStep]) -> Option<&'a mut Value> {
    path.iter().try_fold(v, |v, s| match s {
        PathStep::Key(k) => v.get_mut(k.as_str()),
        PathStep::Index(i) => v.get_mut(*i),
    })
}

/// What one mutation does to the value at a path.
#[derive(Debug, Clone)]
enum Mutation {
    Number(f64),
    Text(String),
    Null,
    Bool,
    EmptyArray,
    EmptyObject,
    /// An array of 10 000 copies of the value (of its first element if it is an array; 1 000
    /// for a gearbox's stages).
    Huge,
    /// The key removed (or the element), when the parent allows it.
    Remove,
    /// A field of the format added to this object with a number.
    Add(String, f64),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        8 => extreme_number().prop_map(Mutation::Number),
        1 => odd_string().prop_map(Mutation::Text),
        1 => Just(Mutation::Null),
        1 => Just(Mutation::Bool),
        1 => Just(Mutation::EmptyArray),
        1 => Just(Mutation::EmptyObject),
        1 => Just(Mutation::Huge),
        2 => Just(Mutation::Remove),
        2 => (key(), extreme_number()).prop_map(|(k, v)| Mutation::Add(k, v)),
    ]
}

fn mutate(doc: &mut Value, path: &[PathStep], m: &Mutation) {
    if let Mutation::Remove = m {
        if let Some((last, parent)) = path.split_last() {
            match (get_mut(doc, parent), last) {
                (Some(Value::Object(o)), PathStep::Key(k)) => {
                    o.remove(k);
                }
                (Some(Value::Array(a)), PathStep::Index(i)) if *i < a.len() => {
                    a.remove(*i);
                }
                _ => {}
            }
        }
        return;
    }
    let Some(v) = get_mut(doc, path) else { return };
    let new = match m {
        Mutation::Number(x) => json!(x),
        Mutation::Text(s) => json!(s),
        Mutation::Null => Value::Null,
        Mutation::Bool => json!(true),
        Mutation::EmptyArray => json!([]),
        Mutation::EmptyObject => json!({}),
        Mutation::Huge => {
            let one = match &*v {
                Value::Array(a) => a.first().cloned().unwrap_or(json!(1.0)),
                other => other.clone(),
            };
            // 10 000 stages need 800 MB (finding F8, its own test): 1 000 of them here.
            let stages = path.last() == Some(&PathStep::Key("stages".into()));
            Value::Array(vec![one; if stages { 1_000 } else { 10_000 }])
        }
        Mutation::Add(k, x) => {
            let mut o = v.clone();
            if let Value::Object(map) = &mut o {
                map.insert(k.clone(), json!(x));
            }
            o
        }
        Mutation::Remove => unreachable!(),
    };
    *v = new;
}

/// A preset and the mutations to apply: (preset index, [(path index, mutation)]).
fn near_valid(
    max_mutations: usize,
) -> impl Strategy<Value = (usize, Vec<(prop::sample::Index, Mutation)>)> {
    (
        0..presets().len(),
        prop::collection::vec(
            (any::<prop::sample::Index>(), mutation()),
            1..=max_mutations,
        ),
    )
}

fn mutated(preset: usize, muts: &[(prop::sample::Index, Mutation)]) -> (&'static str, String) {
    let (kind, base) = &presets()[preset];
    let mut doc = base.clone();
    for (at, m) in muts {
        let ps = paths(&doc);
        let path = &ps[at.index(ps.len())];
        mutate(&mut doc, path, m);
    }
    (kind, doc.to_string())
}

proptest! {
    #![proptest_config(fuzz::config(160))]

    /// (b) One field of a preset set to an extreme value, a wrong type, removed or added.
    #[test]
    fn one_extreme_field_gives_a_document_or_a_named_error((preset, muts) in near_valid(1)) {
        let (kind, text) = mutated(preset, &muts);
        assert_contract(kind, &text)?;
    }

    /// (b) Up to four fields at once.
    #[test]
    fn several_extreme_fields_give_a_document_or_a_named_error((preset, muts) in near_valid(4)) {
        let (kind, text) = mutated(preset, &muts);
        assert_contract(kind, &text)?;
    }
}

// ---------------------------------------------------------------------------------------------
// Every numeric leaf of every preset, set to every extreme value in turn (exhaustive, not random).

const EXTREMES: [f64; 12] = [
    0.0, -0.0, 1e-300, -1e-300, 5e-324, 1e300, -1e300, 1e6, 0.5, 1.5, -1.0, 1e13,
];

#[test]
fn every_numeric_field_of_every_preset_at_every_extreme() {
    let mut failures = Vec::new();
    let mut runs = 0;
    for (kind, base) in presets() {
        for path in paths(base) {
            let mut probe = base.clone();
            if !get_mut(&mut probe, &path).is_some_and(|v| v.is_number()) {
                continue;
            }
            for x in EXTREMES {
                let mut doc = base.clone();
                mutate(&mut doc, &path, &Mutation::Number(x));
                runs += 1;
                if let Err(e) = assert_contract(kind, &doc.to_string()) {
                    failures.push(format!("{kind} {path:?} = {x}: {e}"));
                }
            }
        }
    }
    assert!(runs > 500, "only {runs} documents");
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

// ---------------------------------------------------------------------------------------------
// The command line reads the same documents: a document that does not validate is exit status 2
// with the same message on stderr and nothing on stdout.

fn cli(sub: &str, text: &str) -> std::process::Output {
    use std::io::Write;
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_rattlelab"))
        .args([sub, "-"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("the CLI starts");
    // A write error means the CLI stopped reading; its output still says why.
    let _ = child
        .stdin
        .take()
        .expect("stdin")
        .write_all(text.as_bytes());
    child.wait_with_output().expect("the CLI ends")
}

proptest! {
    #![proptest_config(fuzz::config(12))]

    #[test]
    fn the_command_line_names_the_same_field_with_status_2((preset, muts) in near_valid(2)) {
        let (kind, text) = mutated(preset, &muts);
        let Err(Failure::Refused(e)) = parse(kind, &text) else { return Ok(()) };
        let sub = match kind { "optimization" => "optimize", k => if k == "scenario" { "simulate" } else { k } };
        let out = cli(sub, &text);
        prop_assert_eq!(out.status.code(), Some(2));
        prop_assert!(out.stdout.is_empty());
        let stderr = String::from_utf8_lossy(&out.stderr);
        prop_assert_eq!(stderr.trim_end(), format!("rattlelab: {e}"));
    }
}

// ---------------------------------------------------------------------------------------------
// Findings, kept as named regression tests (/work/fuzz-findings.md). The ones another branch
// fixes are ignored here until the merge; `cargo test -- --ignored` runs them.

/// F1 (new): a sweep of a finite parameter between two huge finite ends: `to − from` overflows,
/// and the values between the ends are NaN or ±∞ although both ends validate; and an end is not
/// hit exactly (`from + (to − from)·1` with `to` = 5e-324 and `from` = 1e-5 gives 0, an invalid
/// backlash).
#[test]
fn a_sweep_between_valid_ends_has_only_valid_values() {
    let mut doc: Value = serde_json::from_str(SWEEP_PRESETS[0].1).unwrap();
    doc["parameter"] = json!("phase");
    doc["from"] = json!(1e308);
    doc["to"] = json!(-1e308);
    doc["steps"] = json!(3);
    assert_eq!(violation("sweep", &doc.to_string()), None);
    let mut doc: Value = serde_json::from_str(SWEEP_PRESETS[0].1).unwrap();
    doc["parameter"] = json!("backlash");
    doc["from"] = json!(1e-5);
    doc["to"] = json!(5e-324);
    doc["steps"] = json!(2);
    assert_eq!(violation("sweep", &doc.to_string()), None);
}

/// F2: serde's derived structs also read a JSON array as the fields in order, so a scenario
/// written as nested arrays was accepted (docs/formats.md knows only objects), and its errors
/// named array indices (`[0][0]: invalid type …`) instead of fields. Now refused, by path.
#[test]
fn a_document_written_as_arrays_is_refused() {
    let doc = json!([
        [0.01415, 0.35, null, null, 0.0003, 0.65, 0.7, null],
        [0.08, [[1, 6.0]]]
    ]);
    assert!(matches!(
        parse("scenario", &doc.to_string()),
        Err(Failure::Refused(_))
    ));
    let doc = json!({ "pair": [0.01415, 0.35, null, null, 0.0003, 0.65, 0.7, null],
                      "excitation": { "period": 0.08, "harmonics": [] } });
    assert!(matches!(
        parse("scenario", &doc.to_string()),
        Err(Failure::Refused(_))
    ));
    assert_eq!(violation("scenario", "[[[null]]]"), None);
}

/// F4 (new): an engine's errors are renamed from the excitation's paths by a text replacement,
/// giving `engine.period` (for a tiny `engine.rpm`) and `engine.harmonics[k].amplitude` (for
/// `engine.orders[k].amplitude`), which are not fields of the gearbox format.
#[test]
fn engine_errors_name_the_engine_fields() {
    let engine = |e: Value| {
        let mut doc: Value = serde_json::from_str(GEARBOX_PRESETS[0].1).unwrap();
        doc.as_object_mut().unwrap().remove("excitation");
        doc["engine"] = e;
        doc.to_string()
    };
    let text = engine(json!({ "rpm": 5e-324, "cylinders": 4, "firing_amplitude": 6.0 }));
    assert_eq!(violation("gearbox", &text), None);
    let Err(Failure::Refused(e)) = parse("gearbox", &text) else {
        panic!("accepted")
    };
    assert_eq!(e.field(), "engine.rpm");
    let text = engine(json!({ "rpm": 1500, "cylinders": 4,
                              "orders": [{ "order": 2, "amplitude": -1.0 }] }));
    let Err(Failure::Refused(e)) = parse("gearbox", &text) else {
        panic!("accepted")
    };
    assert_eq!(e.field(), "engine.orders[0].amplitude");
}

/// F5 (new, the gearbox side of item 2): `engine.orders[k].order` has no upper limit; twice the
/// order is cast to a harmonic order, saturating at 4 294 967 295, so a gearbox accepts (and
/// runs) harmonic orders up to 4.3e9 where a scenario stops at 1 000 000, and its idler
/// scenarios do not validate as scenarios.
#[test]
fn engine_orders_obey_the_harmonic_order_limit() {
    let mut doc: Value = serde_json::from_str(GEARBOX_PRESETS[0].1).unwrap();
    doc.as_object_mut().unwrap().remove("excitation");
    doc["engine"] = json!({ "rpm": 1500, "cylinders": 4,
                            "orders": [{ "order": 1e13, "amplitude": 1.0 }] });
    let text = doc.to_string();
    assert_eq!(violation("gearbox", &text), None);
    let Err(Failure::Refused(e)) = parse("gearbox", &text) else {
        panic!("accepted")
    };
    assert_eq!(e.field(), "engine.orders[0].order");
}

/// F9 (new): a gearbox checks its input-shaft amplitudes as finite, but an idler on the input
/// shaft sees them times the engaged ratio (and its default chatter speed is 1e-3 R_d Σ H), so an
/// amplitude of 1.8e308 rad/s validates and gives an idler scenario with an infinite amplitude.
#[test]
fn an_idler_drive_never_overflows() {
    let mut doc: Value = serde_json::from_str(GEARBOX_PRESETS[0].1).unwrap();
    doc["excitation"]["harmonics"][0]["amplitude"] = json!(f64::MAX);
    assert_eq!(violation("gearbox", &doc.to_string()), None);
}

/// Issue 11 item 11: an unknown sweep parameter's message said "(got `pair.colour`) (got NaN)".
#[test]
fn an_unknown_parameter_is_named_without_a_nan() {
    let mut doc: Value = serde_json::from_str(SWEEP_PRESETS[0].1).unwrap();
    doc["parameter"] = json!("pair.colour");
    let Err(Failure::Refused(e)) = parse("sweep", &doc.to_string()) else {
        panic!("accepted")
    };
    assert_eq!(e.field(), "parameter");
    assert!(!e.to_string().contains("NaN"), "{e}");
}

/// The field list really comes from docs/formats.md: the scenario's documented fields, a
/// gearbox stage's, and a map axis's sub-fields are there, and made-up ones are not.
#[test]
fn the_field_list_is_the_documented_one() {
    let s = fields("scenario");
    for f in [
        "pair.backlash",
        "excitation.harmonics[k].order",
        "run.initial.z_dot",
        "run.max_events",
    ] {
        assert!(fuzz::is_format_field(f, s), "{f} in {s:?}");
    }
    for f in ["pair.colour", "run.initial.x", "stages[0].mass"] {
        assert!(!fuzz::is_format_field(f, s), "{f}");
    }
    let g = fields("gearbox");
    for f in [
        "stages[3].idler_teeth",
        "stages[0].drag_force_by_speed[2]",
        "engine.orders[1].phase",
        "noise.l_basic",
    ] {
        assert!(fuzz::is_format_field(f, g), "{f}");
    }
    let m = fields("map");
    for f in ["x.steps", "y.parameter", "pair.mass"] {
        assert!(fuzz::is_format_field(f, m), "{f}");
    }
    let o = fields("optimization");
    for f in [
        "variables[2].upper",
        "constraints[0].terms[1].coefficient",
        "sbo.initial_points",
        "algorithms[1]",
    ] {
        assert!(fuzz::is_format_field(f, o), "{f}");
    }
}

/// F8 (new, the gearbox side of the work-limits guarantee): the number of stages has no upper
/// limit. A gearbox of 10 000 copies of a Table 2 stage (1.5 MB of JSON) validates, holding
/// n² = 1e8 drag-by-speed entries (800 MB), and asks for n(n − 1) ≈ 1e8 idler runs. Refusing it,
/// by name, is the least a work limit must do.
#[test]
fn a_gearbox_of_ten_thousand_stages_is_refused_by_name() {
    let mut doc: Value = serde_json::from_str(GEARBOX_PRESETS[0].1).unwrap();
    let one = doc["stages"][0].clone();
    doc["stages"] = Value::Array(vec![one; 10_000]);
    let Err(Failure::Refused(e)) = parse("gearbox", &doc.to_string()) else {
        panic!("a gearbox of 10 000 stages was accepted")
    };
    assert_eq!(e.field(), "stages");
}
