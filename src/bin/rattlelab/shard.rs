//! The `--shard K/N` arms of `rattlelab sweep`, `map`, `basins` and `runup`, and `rattlelab
//! merge` (docs/sharding.md). The index spaces, the ranges and the shard document are
//! `rattlelab::shard`'s; here each index is computed as one run computes it and printed with
//! the same printers as one run, so the merge prints exactly what one run prints.

use super::{
    basins_output, finish_progress, map_cell_csv, map_csv_header, progress_line, read_input,
    runup_output, sweep_csv_header, sweep_point_csv, Failure,
};
use rattlelab::analysis::sweep::{
    map_cell, run_sweep, sweep_point, Branch, Direction, MapFile, MapResult, RegimeMap, Start,
    Sweep, SweepFile, SweepPoint, SweepResult,
};
use rattlelab::error::{Allowed, ParamError};
use rattlelab::noise::runup::{PointResult, Runup, RunupFile};
use rattlelab::orbit::basins::{Basins, BasinsChunk, BasinsFile};
use rattlelab::shard::{check, compute, total_error, Shard, ShardDoc};
use serde_json::{json, Value};
use std::ops::Range;
use std::path::PathBuf;

/// The shard document as printed: one line of JSON.
fn print(doc: &ShardDoc) -> Result<String, Failure> {
    Ok(serde_json::to_string(doc).expect("a shard serialises") + "\n")
}

/// `f` of every index of `range`, over all cores, with progress (`what`) on stderr.
fn run_range<U: Send>(
    range: Range<usize>,
    f: impl Fn(usize) -> Result<U, rattlelab::Error> + Sync + Send,
    work: &'static str,
    what: &str,
) -> Result<Vec<U>, Failure> {
    let indices: Vec<usize> = range.collect();
    let mut last = std::time::Instant::now();
    let out = compute(&indices, f, work, &mut |done, total| {
        progress_line(&mut last, done, total, what);
        true
    })?;
    finish_progress(indices.len());
    Ok(out)
}

/// The directions of a sweep's branches, in the order one run prints them.
fn directions(sw: &Sweep) -> Vec<Direction> {
    match sw.direction() {
        Direction::Both => vec![Direction::Forward, Direction::Backward],
        d => vec![d],
    }
}

/// Index `i` of a sweep: its branch's direction and the value's index (forward order).
fn sweep_index(sw: &Sweep, i: usize) -> (Direction, usize) {
    let n = sw.values().len();
    let d = directions(sw)[i / n];
    let j = i % n;
    (
        d,
        if d == Direction::Forward {
            j
        } else {
            n - 1 - j
        },
    )
}

/// One sweep point as a shard item: its JSON (as one run writes it) and its CSV rows.
fn sweep_item(d: Direction, p: &SweepPoint) -> Value {
    let v = serde_json::to_value(p).expect("a point serialises");
    json!({ "json": v.to_string(), "csv": sweep_point_csv(d, p) })
}

/// Shard `spec` of a sweep document (`text` as read, validated as `sw`).
pub fn sweep(text: &str, sw: &Sweep, spec: &str) -> Result<String, Failure> {
    let shard = Shard::parse(spec, "--shard")?;
    let total = sw.values().len() * directions(sw).len();
    let items: Vec<Value> = if sw.start() == Start::Continuation {
        if shard.count > 1 {
            return Err(ParamError::OutOfRange {
                field: "--shard".into(),
                value: shard.count as f64,
                allowed: Allowed::words(
                    "0/1 for a continuation sweep, which starts every value from the one before \
                     (a sweep with `start` `cold` splits into any number of shards)",
                ),
            }
            .into());
        }
        let mut last = std::time::Instant::now();
        let r = run_sweep(sw, &mut |done, all| {
            progress_line(&mut last, done, all, "values");
            true
        })?;
        finish_progress(total);
        (r.branches.iter())
            .flat_map(|b| b.points.iter().map(|p| sweep_item(b.direction, p)))
            .collect()
    } else {
        let f = |i| {
            let (d, j) = sweep_index(sw, i);
            sweep_point(sw, j).map(|p| (d, p))
        };
        let points = run_range(shard.range(total), f, "sweep", "values")?;
        points.iter().map(|(d, p)| sweep_item(*d, p)).collect()
    };
    print(&ShardDoc::new("sweep", text, shard, total, items))
}

/// Shard `spec` of a regime map.
pub fn map(text: &str, m: &RegimeMap, spec: &str) -> Result<String, Failure> {
    let shard = Shard::parse(spec, "--shard")?;
    let total = m.values().0.len() * m.values().1.len();
    let cells = run_range(
        shard.range(total),
        |i| map_cell(m, i),
        "regime map",
        "cells",
    )?;
    let items = (cells.iter())
        .map(|c| {
            let j = serde_json::to_string(c).expect("a cell serialises");
            json!({ "json": j, "csv": map_cell_csv(c) })
        })
        .collect();
    print(&ShardDoc::new("map", text, shard, total, items))
}

/// Shard `spec` of a basins grid: a range of rows.
pub fn basins(text: &str, b: &Basins, spec: &str) -> Result<String, Failure> {
    let shard = Shard::parse(spec, "--shard")?;
    let total = b.rows();
    let r = shard.range(total);
    let mut items = Vec::new();
    if r.end > r.start {
        let mut last = std::time::Instant::now();
        let chunk =
            rattlelab::orbit::basins::rows(b, r.start as u32, r.end as u32, &mut |d, t| {
                progress_line(&mut last, d, t, "cells");
                true
            })?;
        finish_progress(chunk.cells.len());
        items.push(serde_json::to_value(chunk).expect("a chunk serialises"));
    }
    print(&ShardDoc::new("basins", text, shard, total, items))
}

/// Shard `spec` of a run-up: a range of engine speeds.
pub fn runup(text: &str, r: &Runup, spec: &str) -> Result<String, Failure> {
    let shard = Shard::parse(spec, "--shard")?;
    let total = r.rpm().len();
    let range = shard.range(total);
    let mut last = std::time::Instant::now();
    let points = rattlelab::noise::runup::points(r, range.start, range.end, &mut |d, t| {
        progress_line(&mut last, d, t, "rpm values");
        true
    })?;
    finish_progress(points.len());
    let items = (points.iter())
        .map(|p| serde_json::to_value(p).expect("a point serialises"))
        .collect();
    print(&ShardDoc::new("runup", text, shard, total, items))
}

/// `rattlelab merge SHARD... [--csv]`.
pub fn merge(paths: &[PathBuf], csv: bool) -> Result<String, Failure> {
    let names: Vec<String> = paths.iter().map(|p| p.display().to_string()).collect();
    let mut docs = Vec::with_capacity(paths.len());
    for (p, name) in paths.iter().zip(&names) {
        docs.push(ShardDoc::from_json(&read_input(p)?, name)?);
    }
    let order = check(&docs, &names)?;
    let first = &docs[order[0]];
    let items: Vec<&Value> = order.iter().flat_map(|&k| &docs[k].items).collect();
    let (text, total) = (first.document.as_str(), first.total);
    match first.command.as_str() {
        "sweep" => merge_sweep(text, total, &items, csv),
        "map" => merge_map(text, total, &items, csv),
        "basins" => merge_basins(text, total, &items, csv),
        "runup" => merge_runup(text, total, &items, csv),
        other => Err(ParamError::OutOfRange {
            field: names[order[0]].clone(),
            value: f64::NAN,
            allowed: Allowed::words(format!(
                "a shard of `sweep`, `map`, `basins` or `runup` (got `{other}`)"
            )),
        }
        .into()),
    }
}

/// An item's text field `key` (`json` or `csv`).
fn fragment<'a>(item: &'a Value, key: &str) -> Result<&'a str, Failure> {
    item.get(key)
        .and_then(Value::as_str)
        .ok_or_else(|| Failure {
            code: 2,
            message: format!("a shard item has no `{key}` text (the shard document was changed)"),
        })
}

/// Items deserialised as `T` (the basins chunks, the run-up points).
fn typed<T: serde::de::DeserializeOwned>(items: &[&Value]) -> Result<Vec<T>, Failure> {
    (items.iter())
        .map(|v| {
            serde_json::from_value((*v).clone()).map_err(|e| Failure {
                code: 2,
                message: format!("a shard item cannot be read ({e}; the document was changed)"),
            })
        })
        .collect()
}

fn merge_sweep(text: &str, total: usize, items: &[&Value], csv: bool) -> Result<String, Failure> {
    let file: SweepFile = rattlelab::doc::parse_file(text)?;
    let sw = file.validate()?;
    let (dirs, n) = (directions(&sw), sw.values().len());
    if total != n * dirs.len() {
        return Err(total_error(total, n * dirs.len()).into());
    }
    let p = sw.parameter();
    if csv {
        let mut out = sweep_csv_header(p.unit());
        for it in items {
            out.push_str(fragment(it, "csv")?);
        }
        return Ok(out);
    }
    // One run's JSON is its result as a JSON value plus the notes; the points are put in.
    let skeleton = SweepResult {
        parameter: p.path(),
        unit: p.unit(),
        start: sw.start(),
        branches: (dirs.iter())
            .map(|&direction| Branch {
                direction,
                points: Vec::new(),
            })
            .collect(),
    };
    let mut v = serde_json::to_value(&skeleton).expect("serialises");
    for (b, chunk) in items.chunks(n).enumerate() {
        let points = (chunk.iter())
            .map(|it| {
                serde_json::from_str(fragment(it, "json")?).map_err(|e| Failure {
                    code: 2,
                    message: format!("a shard's point cannot be read ({e})"),
                })
            })
            .collect::<Result<Vec<Value>, Failure>>()?;
        v["branches"][b]["points"] = Value::Array(points);
    }
    if let Some(n) = sw.notes() {
        v["notes"] = json!(n);
    }
    Ok(serde_json::to_string(&v).expect("serialises") + "\n")
}

fn merge_map(text: &str, total: usize, items: &[&Value], csv: bool) -> Result<String, Failure> {
    let file: MapFile = rattlelab::doc::parse_file(text)?;
    let m = file.validate()?;
    let ((px, py), (xs, ys)) = (m.parameters(), m.values());
    if total != xs.len() * ys.len() {
        return Err(total_error(total, xs.len() * ys.len()).into());
    }
    if csv {
        let mut out = map_csv_header((px.unit(), py.unit()));
        for it in items {
            out.push_str(fragment(it, "csv")?);
        }
        return Ok(out);
    }
    // One run prints the result struct, cells last: the cells' own text goes into `[]`.
    let skeleton = MapResult {
        parameters: (px.path(), py.path()),
        units: (px.unit(), py.unit()),
        x: xs.clone(),
        y: ys.clone(),
        cells: Vec::new(),
    };
    let head = serde_json::to_string(&skeleton).expect("serialises");
    let head = head
        .strip_suffix("[]}")
        .expect("the cells are the last field");
    let mut cells = Vec::with_capacity(items.len());
    for it in items {
        cells.push(fragment(it, "json")?);
    }
    Ok(format!("{head}[{}]}}\n", cells.join(",")))
}

fn merge_basins(text: &str, total: usize, items: &[&Value], csv: bool) -> Result<String, Failure> {
    let file: BasinsFile = rattlelab::doc::parse_file(text)?;
    let b = file.validate()?;
    if total != b.rows() {
        return Err(total_error(total, b.rows()).into());
    }
    let chunks: Vec<BasinsChunk> = typed(items)?;
    let result = rattlelab::orbit::basins::merge(&b, &chunks)?;
    Ok(basins_output(&b, &result, csv))
}

fn merge_runup(text: &str, total: usize, items: &[&Value], csv: bool) -> Result<String, Failure> {
    let file: RunupFile = rattlelab::doc::parse_file(text)?;
    let r = file.validate()?;
    if total != r.rpm().len() {
        return Err(total_error(total, r.rpm().len()).into());
    }
    let points: Vec<PointResult> = typed(items)?;
    let result = rattlelab::noise::runup::merge(&r, vec![points])?;
    Ok(runup_output(&r, &result, csv))
}
