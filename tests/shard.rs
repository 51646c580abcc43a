//! Shards (docs/sharding.md): for `sweep`, `map`, `basins` and `runup`, the N shards of a
//! document (`--shard K/N`), merged in any order by `rattlelab merge`, print byte for byte what
//! one run prints, JSON and `--csv`, for N = 1, 2, 3 and 7 (7 leaves some shards empty on these
//! small jobs); a missing, repeated or foreign shard is refused naming it (exit status 2).

use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn cli(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rattlelab"))
        .args(args)
        .output()
        .expect("the CLI runs")
}

fn ok(args: &[&str]) -> Vec<u8> {
    let out = cli(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rattlelab-shard-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).expect("a temporary directory");
    d
}

fn write(path: &Path, text: &[u8]) -> String {
    std::fs::write(path, text).expect("written");
    path.display().to_string()
}

/// The shard files of `doc` for `n` shards, in a scrambled order (odd shards first, reversed).
fn shards(cmd: &str, doc: &str, d: &Path, n: usize) -> Vec<String> {
    let mut files: Vec<String> = (0..n)
        .map(|k| {
            let out = ok(&[cmd, doc, "--shard", &format!("{k}/{n}")]);
            let v: Value = serde_json::from_slice(&out).expect("a shard is JSON");
            assert_eq!(v["rattlelab"], "shard");
            assert_eq!(
                (v["shard"].as_u64(), v["shards"].as_u64()),
                (Some(k as u64), Some(n as u64))
            );
            write(&d.join(format!("{cmd}-{k}-of-{n}.json")), &out)
        })
        .collect();
    files.sort_by_key(|f| {
        let k: usize = f
            .rsplit('-')
            .nth(2)
            .and_then(|s| s.parse().ok())
            .unwrap_or(0);
        (k % 2 == 0, std::cmp::Reverse(k))
    });
    files
}

/// One run's JSON and CSV against the merge of 1, 2, 3 and 7 shards.
fn merges_equal_one_run(cmd: &str, doc: Value) -> Vec<String> {
    let d = dir(cmd);
    let doc = write(&d.join(format!("{cmd}.json")), doc.to_string().as_bytes());
    let json = ok(&[cmd, &doc]);
    let csv = ok(&[cmd, &doc, "--csv"]);
    let mut last = Vec::new();
    for n in [1, 2, 3, 7] {
        let files = shards(cmd, &doc, &d, n);
        let mut args = vec!["merge"];
        args.extend(files.iter().map(String::as_str));
        assert!(ok(&args) == json, "{cmd}: JSON of {n} shards");
        args.push("--csv");
        assert!(ok(&args) == csv, "{cmd}: CSV of {n} shards");
        last = files;
    }
    last
}

fn small_run() -> Value {
    json!({ "transient_periods": 20, "record_periods": 8 })
}

#[test]
fn sweeps_merge_to_one_run_in_both_directions() {
    let files = merges_equal_one_run(
        "sweep",
        json!({ "scenario": "table1", "parameter": "backlash", "from": 5e-5, "to": 4e-4,
                "steps": 5, "direction": "both", "run": small_run(), "notes": "shards" }),
    );
    // The errors name what is wrong: a missing shard with its indices, a repeated file.
    let out = cli(&["merge", &files[0], &files[1]]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("is required") && err.contains("of 10"),
        "{err}"
    );
    let out = cli(&["merge", &files[0], &files[0]]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("a shard not given before"), "{err}");
    assert!(out.stdout.is_empty());
}

#[test]
fn a_continuation_sweep_is_one_shard() {
    let d = dir("continuation");
    let doc = json!({ "scenario": "table1", "parameter": "backlash", "from": 5e-5, "to": 4e-4,
                      "steps": 4, "start": "continuation", "run": small_run() });
    let doc = write(&d.join("c.json"), doc.to_string().as_bytes());
    let one = write(&d.join("c-0.json"), &ok(&["sweep", &doc, "--shard", "0/1"]));
    assert!(ok(&["merge", &one]) == ok(&["sweep", &doc]));
    let out = cli(&["sweep", &doc, "--shard", "0/2"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--shard must be 0/1"));
    for bad in ["2/2", "1", "x/3"] {
        let out = cli(&["sweep", &doc, "--shard", bad]);
        assert_eq!(out.status.code(), Some(2), "{bad}");
        assert!(String::from_utf8_lossy(&out.stderr).contains("--shard must be K/N"));
    }
}

#[test]
fn maps_merge_to_one_run_with_infinite_threshold_ratios() {
    // Drag 0 makes Γ infinite (`null` in JSON, `inf` in CSV): the shards keep it.
    merges_equal_one_run(
        "map",
        json!({ "scenario": "table1",
                "x": { "parameter": "backlash", "from": 1e-4, "to": 3e-4, "steps": 3 },
                "y": { "parameter": "drag_force", "from": 0.0, "to": 0.7, "steps": 2 },
                "run": small_run() }),
    );
}

#[test]
fn basins_merge_to_one_run_with_the_attractors_numbered_over_the_whole_grid() {
    let mut doc: Value =
        serde_json::from_str(rattlelab::doc::presets::BASINS_PRESETS[0].1).expect("preset");
    doc["z"]["steps"] = json!(4);
    doc["z_dot"]["steps"] = json!(5);
    doc["transient"] = json!(40);
    merges_equal_one_run("basins", doc);
}

#[test]
fn run_ups_merge_to_one_run_and_foreign_shards_are_refused() {
    let doc = json!({ "gearbox": "table2-gearbox",
                      "engine": { "cylinders": 4, "orders": [{ "order": 2, "amplitude_percent": 4 }] },
                      "rpm": { "from": 1000, "to": 3000, "steps": 3 }, "speeds": [1, 5],
                      "run": small_run(), "campbell": { "bins": 16 } });
    let files = merges_equal_one_run("runup", doc.clone());
    // A shard of another document (one more rpm value) does not merge with these.
    let d = dir("runup-other");
    let mut other = doc;
    other["rpm"]["steps"] = json!(4);
    let other = write(&d.join("other.json"), other.to_string().as_bytes());
    let foreign = write(&d.join("o.json"), &ok(&["runup", &other, "--shard", "1/7"]));
    let mut args = vec!["merge"];
    args.extend(
        files
            .iter()
            .map(String::as_str)
            .filter(|f| !f.contains("-1-of-")),
    );
    args.push(&foreign);
    let out = cli(&args);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("o.json must be a shard of the same document"),
        "{err}"
    );
    // A shard of another job does not either.
    let sweep = dir("sweep").join("sweep-0-of-1.json");
    if sweep.exists() {
        let out = cli(&["merge", &files[0], &sweep.display().to_string()]);
        assert_eq!(out.status.code(), Some(2));
    }
}
