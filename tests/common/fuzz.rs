//! Shared pieces of the fuzz property tests (`tests/fuzz_documents.rs`, `tests/fuzz_solver.rs`):
//! a deterministic proptest configuration that `PROPTEST_CASES` / `PROPTEST_RNG_SEED` override,
//! the document field paths read from docs/formats.md (never from the error messages), the check
//! that an error names one of them, and a walker that finds every number in a serialisable
//! output (so that NaN and ±∞ are caught even where JSON would print them as `null`).
//!
//! Included with `#[path = "common/fuzz.rs"] mod fuzz;` by the fuzz tests only.

#![allow(dead_code)]

use proptest::test_runner::{Config, RngSeed};
use rattlelab::error::{Error, ParamError};
use serde::ser::{self, Serialize};
use std::collections::BTreeSet;
use std::fmt;

/// The seed of every fuzz property unless `PROPTEST_RNG_SEED` gives another.
pub const SEED: u64 = 0x5241_5454_4c45_0011;

/// A proptest configuration with `cases` cases (unless `PROPTEST_CASES` is set), a fixed seed
/// (unless `PROPTEST_RNG_SEED` is set) and no failure-persistence files: the same cases on every
/// run and every machine. A failure prints its minimised input; the ones worth keeping become
/// named regression tests.
pub fn config(cases: u32) -> Config {
    let mut c = Config::default(); // reads the PROPTEST_* environment
    if std::env::var_os("PROPTEST_CASES").is_none() {
        c.cases = cases;
    }
    if c.rng_seed == RngSeed::Random {
        c.rng_seed = RngSeed::Fixed(SEED);
    }
    c.failure_persistence = None;
    c.max_shrink_iters = c.max_shrink_iters.min(2048);
    c
}

/// docs/formats.md, the contract the field names come from.
pub const FORMATS: &str = include_str!("../../docs/formats.md");

/// The document kinds and the sections of docs/formats.md whose field tables they use (a sweep
/// holds a scenario, an optimisation a gearbox whose `excitation` and `run` are a scenario's).
pub fn sections(kind: &str) -> &'static [&'static str] {
    match kind {
        "scenario" => &["Scenario"],
        "sweep" => &["Sweep", "Scenario"],
        "map" => &["Regime map", "Scenario"],
        "gearbox" => &["Gearbox", "Scenario"],
        "optimization" => &["Optimisation", "Gearbox", "Scenario"],
        other => panic!("unknown document kind {other}"),
    }
}

/// `stages[2].mass` → `stages[].mass`: indices do not matter for the name of a field.
pub fn normalise(path: &str) -> String {
    let mut out = String::with_capacity(path.len());
    let mut depth = 0;
    for c in path.chars() {
        match c {
            '[' => {
                depth += 1;
                if depth == 1 {
                    out.push_str("[]");
                }
            }
            ']' => depth -= 1,
            _ if depth > 0 => {}
            _ => out.push(c),
        }
    }
    out
}

/// Every field path of the field tables of the given docs/formats.md sections, normalised:
/// the backticked names of a table row's first cell (a bare second name such as `idler_teeth`
/// after `stages[i].fixed_teeth` shares the first one's parent), and the sub-fields a row lists
/// in braces (`run.initial` → `{ "z": m, "z_dot": m/s }` gives `run.initial.z`).
pub fn format_fields(section_names: &[&str]) -> BTreeSet<String> {
    let mut fields = BTreeSet::new();
    for section in FORMATS.split("\n## ").skip(1) {
        let title = section.lines().next().unwrap_or("");
        if !section_names.iter().any(|s| title.starts_with(s)) {
            continue;
        }
        let mut in_fields_table = false;
        for line in section.lines() {
            if !line.starts_with('|') {
                in_fields_table = false;
                continue;
            }
            let cells: Vec<&str> = line.trim_matches('|').split(" | ").collect();
            if cells[0].trim() == "field" {
                in_fields_table = true;
                continue;
            }
            if !in_fields_table || cells[0].starts_with("---") {
                continue;
            }
            let names = backticked(cells[0]);
            let Some(first) = names.first() else { continue };
            let parent = first.rsplit_once('.').map(|(p, _)| p.to_string());
            let mut row = Vec::new();
            for n in &names {
                match (&parent, n.contains('.')) {
                    (Some(p), false) => row.push(format!("{p}.{n}")),
                    _ => row.push(n.clone()),
                }
            }
            let subs = braced_keys(&cells[1..].join(" "));
            for name in row {
                for s in &subs {
                    fields.insert(normalise(&format!("{name}.{s}")));
                }
                fields.insert(normalise(&name));
            }
        }
    }
    assert!(
        fields.len() > 5,
        "docs/formats.md has no field table for {section_names:?}"
    );
    fields
}

fn backticked(cell: &str) -> Vec<String> {
    cell.split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .filter(|s| !s.is_empty())
        .collect()
}

/// The `"key"` names inside `{ … }` in a table row's text.
fn braced_keys(text: &str) -> Vec<String> {
    let mut keys = Vec::new();
    for part in text.split('{').skip(1) {
        let inside = part.split('}').next().unwrap_or("");
        keys.extend(
            inside
                .split('"')
                .skip(1)
                .step_by(2)
                .filter(|k| k.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'))
                .map(str::to_string),
        );
    }
    keys
}

/// The last names of every field path (`mass`, `order`, `z_dot`, …): keys for random documents.
pub fn leaf_names() -> Vec<String> {
    let all = format_fields(&["Scenario", "Sweep", "Regime map", "Gearbox", "Optimisation"]);
    let mut leaves: BTreeSet<String> = BTreeSet::new();
    for f in &all {
        for part in f.split('.') {
            leaves.insert(part.trim_end_matches("[]").to_string());
        }
    }
    leaves.into_iter().collect()
}

/// Whether `path` names a field of `fields`: the path itself, an object or array that holds
/// fields (`excitation.harmonics[]`, `stages`), or an element of an array field
/// (`stages[].drag_force_by_speed[]`). `.` (the whole document) always does. Inside the inline
/// `scenario` of a sweep or a map and the inline `gearbox` of an optimisation, paths are the
/// inner document's (`scenario.pair.mass` is the scenario's `pair.mass`).
pub fn is_format_field(path: &str, fields: &BTreeSet<String>) -> bool {
    let path = path.split_whitespace().next().unwrap_or("");
    if path == "." {
        return true;
    }
    for inner in ["scenario.", "gearbox."] {
        if let Some(rest) = path.strip_prefix(inner) {
            if is_format_field(rest, fields) {
                return true;
            }
        }
    }
    let mut p = normalise(path);
    while let Some(stripped) = p.strip_suffix("[]") {
        if fields.contains(stripped) {
            return true;
        }
        p = stripped.to_string();
    }
    fields.contains(&p)
        || fields
            .iter()
            .any(|f| f.starts_with(&format!("{p}.")) || f.starts_with(&format!("{p}[")))
}

/// Checks that a document error names a field of the document format: the message contains the
/// path, and the path is a field of `fields`. A parse error names where in the text it is: a
/// field, or a key written inside a known object (an unknown field, or a syntax error in a key
/// or its value), never an array index at the top. A conflict names two fields, one of which
/// must be a format field.
pub fn check_named(e: &ParamError, fields: &BTreeSet<String>) -> Result<(), String> {
    let msg = e.to_string();
    let path = e.field();
    if !msg.contains(path) {
        return Err(format!(
            "the message `{msg}` does not contain its field `{path}`"
        ));
    }
    let ok = match e {
        ParamError::Conflict { first, second } => {
            is_format_field(first, fields) || is_format_field(second, fields)
        }
        ParamError::Parse { path, message } => {
            // An unknown key is named as written (it may hold a dot): its parent must exist.
            let last_dot = || path.rsplit_once('.').map(|(p, _)| p);
            let parent = match unknown_key(message) {
                Some(k) if path == k => None,
                Some(k) => path.strip_suffix(&format!(".{k}")).or_else(last_dot),
                None => last_dot(),
            };
            !path.starts_with('[')
                && (is_syntax_error(message)
                    || is_format_field(path, fields)
                    || parent.is_none_or(|p| is_format_field(p, fields)))
        }
        _ => is_format_field(path, fields),
    };
    if ok {
        Ok(())
    } else {
        Err(format!(
            "`{msg}` names `{path}`, which is not a field of the format"
        ))
    }
}

/// The key of an ``unknown field `key` `` message.
fn unknown_key(message: &str) -> Option<&str> {
    let rest = message.strip_prefix("unknown field `")?;
    rest.split_once('`').map(|(k, _)| k)
}

/// A JSON syntax error (not a wrong type or an unknown field): it names where it is by the path
/// of the text read so far and by its line and column, whatever keys that path holds.
fn is_syntax_error(message: &str) -> bool {
    const SEMANTIC: [&str; 6] = [
        "invalid type",
        "invalid value",
        "unknown field",
        "unknown variant",
        "missing field",
        "data did not match",
    ];
    message.contains(" at line ") && !SEMANTIC.iter().any(|s| message.contains(s))
}

/// Checks a crate error: a parameter error as [`check_named`]; a spent event budget names
/// `run.max_events` in its message and detail; a cancelled run cannot happen in these tests.
pub fn check_error(e: &Error, fields: &BTreeSet<String>) -> Result<(), String> {
    match e {
        Error::Param(p) => check_named(p, fields),
        Error::Solver(rattlelab::error::SolverError::EventBudgetExceeded { .. }) => {
            let d = e.detail();
            if d.path.as_deref() == Some("run.max_events")
                && e.to_string().contains("run.max_events")
            {
                Ok(())
            } else {
                Err(format!("budget error without its field: {e}"))
            }
        }
        other => Err(format!("unexpected error {other}")),
    }
}

/// Every number of a serialisable value with its path (`impacts[3].t`), as the JSON output
/// would hold it before `serde_json` turns a NaN or an infinity into `null`.
pub fn numbers<T: Serialize + ?Sized>(value: &T) -> Vec<(String, f64)> {
    let mut c = Collector {
        path: Vec::new(),
        out: Vec::new(),
    };
    value
        .serialize(&mut c)
        .expect("collecting numbers never fails");
    c.out
}

/// The paths of the numbers of `value` that are NaN or infinite.
pub fn non_finite<T: Serialize + ?Sized>(value: &T) -> Vec<(String, f64)> {
    numbers(value)
        .into_iter()
        .filter(|(_, v)| !v.is_finite())
        .collect()
}

struct Collector {
    path: Vec<String>,
    out: Vec<(String, f64)>,
}

#[derive(Debug)]
struct Never;
impl fmt::Display for Never {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("never")
    }
}
impl std::error::Error for Never {}
impl ser::Error for Never {
    fn custom<T: fmt::Display>(_: T) -> Self {
        Never
    }
}

impl Collector {
    fn push(&mut self, v: f64) {
        let p = self.path.join("");
        self.out.push((p.trim_start_matches('.').to_string(), v));
    }
}

macro_rules! ints {
    ($($f:ident: $t:ty),*) => {
        $(fn $f(self, v: $t) -> Result<(), Never> { self.push(v as f64); Ok(()) })*
    };
}

impl ser::Serializer for &mut Collector {
    type Ok = ();
    type Error = Never;
    type SerializeSeq = Self;
    type SerializeTuple = Self;
    type SerializeTupleStruct = Self;
    type SerializeTupleVariant = Self;
    type SerializeMap = Self;
    type SerializeStruct = Self;
    type SerializeStructVariant = Self;

    ints!(serialize_i8: i8, serialize_i16: i16, serialize_i32: i32, serialize_i64: i64,
          serialize_u8: u8, serialize_u16: u16, serialize_u32: u32, serialize_u64: u64,
          serialize_f32: f32, serialize_f64: f64);
    fn serialize_bool(self, _: bool) -> Result<(), Never> {
        Ok(())
    }
    fn serialize_char(self, _: char) -> Result<(), Never> {
        Ok(())
    }
    fn serialize_str(self, _: &str) -> Result<(), Never> {
        Ok(())
    }
    fn serialize_bytes(self, _: &[u8]) -> Result<(), Never> {
        Ok(())
    }
    fn serialize_none(self) -> Result<(), Never> {
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, v: &T) -> Result<(), Never> {
        v.serialize(self)
    }
    fn serialize_unit(self) -> Result<(), Never> {
        Ok(())
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<(), Never> {
        Ok(())
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, _: &'static str) -> Result<(), Never> {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        v: &T,
    ) -> Result<(), Never> {
        v.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        v: &T,
    ) -> Result<(), Never> {
        self.path.push(format!(".{variant}"));
        v.serialize(&mut *self)?;
        self.path.pop();
        Ok(())
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self, Never> {
        self.path.push("[]".into());
        Ok(self)
    }
    fn serialize_tuple(self, _: usize) -> Result<Self, Never> {
        self.path.push("[]".into());
        Ok(self)
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Self, Never> {
        self.path.push("[]".into());
        Ok(self)
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self, Never> {
        self.path.push("[]".into());
        Ok(self)
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self, Never> {
        self.path.push(".{}".into());
        Ok(self)
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self, Never> {
        self.path.push(String::new());
        Ok(self)
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self, Never> {
        self.path.push(String::new());
        Ok(self)
    }
}

macro_rules! seq_like {
    ($($tr:ident :: $m:ident),*) => {$(
        impl ser::$tr for &mut Collector {
            type Ok = ();
            type Error = Never;
            fn $m<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Never> {
                v.serialize(&mut **self)
            }
            fn end(self) -> Result<(), Never> {
                self.path.pop();
                Ok(())
            }
        }
    )*};
}
seq_like!(
    SerializeSeq::serialize_element,
    SerializeTuple::serialize_element,
    SerializeTupleStruct::serialize_field,
    SerializeTupleVariant::serialize_field
);

impl ser::SerializeMap for &mut Collector {
    type Ok = ();
    type Error = Never;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, _: &T) -> Result<(), Never> {
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Never> {
        v.serialize(&mut **self)
    }
    fn end(self) -> Result<(), Never> {
        self.path.pop();
        Ok(())
    }
}

macro_rules! struct_like {
    ($($tr:ident),*) => {$(
        impl ser::$tr for &mut Collector {
            type Ok = ();
            type Error = Never;
            fn serialize_field<T: Serialize + ?Sized>(
                &mut self,
                key: &'static str,
                v: &T,
            ) -> Result<(), Never> {
                self.path.push(format!(".{key}"));
                v.serialize(&mut **self)?;
                self.path.pop();
                Ok(())
            }
            fn end(self) -> Result<(), Never> {
                self.path.pop();
                Ok(())
            }
        }
    )*};
}
struct_like!(SerializeStruct, SerializeStructVariant);
