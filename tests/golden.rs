//! Golden outputs: every shipped preset and paper-figure preset, run through the command line,
//! must print exactly the bytes it printed when `tests/golden/manifest.json` was recorded.
//!
//! The manifest was recorded before the structural rewrite of issue 10 (event-stream solver, one
//! document layer, one optimiser executor), so this test is the proof that the rewrite changed
//! no number: a different last bit anywhere in an impact list, a sweep, a gearbox level, an
//! optimisation history, a spectrum or an SVG changes the output's FNV-1a hash.
//!
//! Each case stores the output's length in bytes and its 64-bit FNV-1a hash (the full outputs
//! add up to megabytes). On a mismatch the test writes the new output to
//! `target/golden-actual/<case>` so that it can be diffed against a run of the old code.
//!
//! Re-recording (`RATTLELAB_BLESS=1 cargo test --test golden`) is only right when a change is
//! *meant* to change outputs; say why in the commit that does it.

use serde_json::Value;
use std::collections::BTreeMap;
use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};

/// Runs the CLI with `args` and `stdin`, returning stdout; panics with stderr on failure.
fn run(args: &[&str], stdin: Option<&str>) -> Vec<u8> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_rattlelab"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let mut input = child.stdin.take().unwrap();
    if let Some(text) = stdin {
        input.write_all(text.as_bytes()).unwrap();
    }
    drop(input);
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "rattlelab {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

/// 64-bit FNV-1a of `bytes`, as 16 hex digits.
fn fnv1a64(bytes: &[u8]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x}")
}

fn repo(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// A shorter optimisation: the same document (algorithms, variables, seed) with a budget of 32
/// true evaluations per algorithm (the smallest that gives the GA an even population of 8 and
/// the Kriging loop its d + 3 = 13 first points) and 20 transient and 10 recorded periods per
/// idler, and 2 seeds (the statistics over seeds at their smallest), so that the case runs in
/// seconds in a debug build.
fn short_optimisation(doc: &Value) -> String {
    let mut doc = doc.clone();
    doc["budget"] = Value::from(32);
    doc["seeds"] = Value::from(2);
    doc["run"] = serde_json::json!({ "transient_periods": 20, "record_periods": 10 });
    doc.to_string()
}

/// Every case: a name and its output bytes.
fn cases() -> Vec<(String, Vec<u8>)> {
    let mut out: Vec<(String, Vec<u8>)> = Vec::new();
    out.push(("preset-list".into(), run(&["preset", "list"], None)));
    out.push((
        "figure-list".into(),
        run(&["figure", "list", "--json"], None),
    ));

    // The shipped scenario files, as a user runs them.
    let table1 = repo("scenarios/table1.json");
    let table1 = table1.to_str().unwrap();
    out.push(("table1-simulate".into(), run(&["simulate", table1], None)));
    out.push((
        "table1-simulate-csv".into(),
        run(&["simulate", table1, "--csv"], None),
    ));
    out.push(("table1-spectrum".into(), run(&["spectrum", table1], None)));
    out.push((
        "table1-spectrum-velocity".into(),
        run(&["spectrum", table1, "--signal", "velocity"], None),
    ));
    let svg = std::env::temp_dir().join(format!("rattlelab-golden-{}.svg", std::process::id()));
    run(&["plot", table1, "-o", svg.to_str().unwrap()], None);
    out.push(("table1-plot-svg".into(), std::fs::read(&svg).unwrap()));
    for sweep in ["sweep-amplitude", "sweep-backlash", "sweep-mass"] {
        let p = repo(&format!("scenarios/{sweep}.json"));
        out.push((sweep.into(), run(&["sweep", p.to_str().unwrap()], None)));
    }
    let gearbox = repo("scenarios/table2-gearbox.json");
    let gearbox = gearbox.to_str().unwrap();
    out.push(("table2-gearbox".into(), run(&["gearbox", gearbox], None)));
    out.push((
        "table2-gearbox-csv".into(),
        run(&["gearbox", gearbox, "--csv"], None),
    ));
    out.push((
        "table2-gearbox-calibrated".into(),
        run(&["gearbox", gearbox, "--calibrate-k", "80"], None),
    ));
    run(&["gearbox", gearbox, "--svg", svg.to_str().unwrap()], None);
    out.push(("table2-gearbox-svg".into(), std::fs::read(&svg).unwrap()));
    let _ = std::fs::remove_file(&svg);
    let opt: Value = serde_json::from_str(
        &std::fs::read_to_string(repo("scenarios/optimize-table2.json")).unwrap(),
    )
    .unwrap();
    let short = short_optimisation(&opt);
    out.push((
        "optimize-table2".into(),
        run(&["optimize", "-"], Some(&short)),
    ));
    out.push((
        "optimize-table2-csv".into(),
        run(&["optimize", "-", "--csv"], Some(&short)),
    ));
    let map = serde_json::json!({"scenario": "table1",
        "x": {"parameter": "backlash", "from": 1e-4, "to": 3e-4, "steps": 4},
        "y": {"parameter": "amplitude", "from": 2.0, "to": 8.0, "steps": 4},
        "run": {"transient_periods": 50, "record_periods": 20}});
    out.push(("map".into(), run(&["map", "-"], Some(&map.to_string()))));

    // Every paper-figure preset, through the subcommand its panel feeds.
    let list: Value = serde_json::from_slice(&run(&["figure", "list", "--json"], None)).unwrap();
    for fig in list.as_array().expect("figure list is an array") {
        let id = fig["id"].as_str().unwrap();
        let preset = run(&["figure", id], None);
        out.push((format!("figure-{id}"), preset.clone()));
        let preset: Value = serde_json::from_slice(&preset).unwrap();
        let state = &preset["state"];
        if let Some(s) = state
            .get("scenario")
            .filter(|_| state.get("sweep").is_none())
        {
            let s = s.to_string();
            out.push((
                format!("figure-{id}-simulate"),
                run(&["simulate", "-"], Some(&s)),
            ));
            out.push((
                format!("figure-{id}-spectrum"),
                run(&["spectrum", "-"], Some(&s)),
            ));
        }
        if let Some(s) = state.get("sweep") {
            out.push((
                format!("figure-{id}-sweep"),
                run(&["sweep", "-"], Some(&s.to_string())),
            ));
        }
        if let Some(s) = state.get("map") {
            out.push((
                format!("figure-{id}-map"),
                run(&["map", "-"], Some(&s.to_string())),
            ));
        }
        if let Some(s) = state.get("optimization") {
            out.push((
                format!("figure-{id}-optimize"),
                run(&["optimize", "-"], Some(&short_optimisation(s))),
            ));
        } else if let Some(s) = state.get("gearbox") {
            out.push((
                format!("figure-{id}-gearbox"),
                run(&["gearbox", "-"], Some(&s.to_string())),
            ));
        }
    }
    out
}

#[test]
fn every_preset_prints_the_recorded_bytes() {
    let manifest_path = repo("tests/golden/manifest.json");
    let cases = cases();
    let actual: BTreeMap<String, Value> = cases
        .iter()
        .map(|(name, bytes)| {
            (
                name.clone(),
                serde_json::json!({ "bytes": bytes.len(), "fnv1a64": fnv1a64(bytes) }),
            )
        })
        .collect();
    if std::env::var_os("RATTLELAB_BLESS").is_some() {
        std::fs::create_dir_all(manifest_path.parent().unwrap()).unwrap();
        let text = serde_json::to_string_pretty(&actual).unwrap() + "\n";
        std::fs::write(&manifest_path, text).unwrap();
        return;
    }
    let recorded: BTreeMap<String, Value> =
        serde_json::from_str(&std::fs::read_to_string(&manifest_path).unwrap()).unwrap();
    let mut differ = Vec::new();
    let dump = repo("target/golden-actual");
    for (name, bytes) in &cases {
        let now = &actual[name];
        match recorded.get(name) {
            Some(then) if then == now => {}
            _ => {
                std::fs::create_dir_all(&dump).unwrap();
                std::fs::write(dump.join(name), bytes).unwrap();
                differ.push(name.clone());
            }
        }
    }
    let missing: Vec<&String> = recorded
        .keys()
        .filter(|k| !actual.contains_key(*k))
        .collect();
    assert!(
        differ.is_empty() && missing.is_empty(),
        "outputs differ from the recorded ones: {differ:?} (written to {}); cases gone: {missing:?}",
        dump.display()
    );
}
