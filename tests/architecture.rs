//! The layering rules of docs/architecture.md, checked on the source text:
//! - no import cycle between the crate's top-level modules (`crate::x` paths in `src/x/**` or
//!   `src/x.rs`, `super::` paths stay inside a module);
//! - only `src/wasm/` names `wasm_bindgen`, `js_sys` or `web_sys`;
//! - no function in `src/` is longer than 120 lines (the limit the structural rewrite set).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let p = entry.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

fn src() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src")
}

/// Every source file with its top-level module (`solver` for src/solver/events.rs).
fn files() -> Vec<(String, PathBuf, String)> {
    let mut paths = Vec::new();
    rust_files(&src(), &mut paths);
    paths.sort();
    paths
        .into_iter()
        .map(|p| {
            let rel = p.strip_prefix(src()).unwrap().to_path_buf();
            let first = rel.components().next().unwrap().as_os_str();
            let module = first.to_string_lossy().trim_end_matches(".rs").to_string();
            let text = std::fs::read_to_string(&p).unwrap();
            (module, rel, text)
        })
        .collect()
}

/// Lines that are code (not `//` comments or doc comments).
fn code_lines(text: &str) -> impl Iterator<Item = &str> {
    text.lines().filter(|l| !l.trim_start().starts_with("//"))
}

/// `crate::name` occurrences in code lines, as top-level module names.
fn crate_uses(text: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for line in code_lines(text) {
        let mut rest = line;
        while let Some(i) = rest.find("crate::") {
            let after = &rest[i + "crate::".len()..];
            let name: String = after
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            if !name.is_empty() {
                out.insert(name);
            }
            rest = after;
        }
    }
    out
}

fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let files = files();
    let modules: BTreeSet<String> = files.iter().map(|(m, _, _)| m.clone()).collect();
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (module, _, text) in &files {
        if module == "lib" || module == "bin" {
            continue;
        }
        let entry = g.entry(module.clone()).or_default();
        for used in crate_uses(text) {
            if used != *module && modules.contains(&used) {
                entry.insert(used);
            }
        }
    }
    g
}

/// A cycle through `start`, if any (depth-first search).
fn cycle_from(
    g: &BTreeMap<String, BTreeSet<String>>,
    node: &str,
    start: &str,
    path: &mut Vec<String>,
    seen: &mut BTreeSet<String>,
) -> bool {
    for next in g.get(node).into_iter().flatten() {
        if next == start {
            path.push(next.clone());
            return true;
        }
        if seen.insert(next.clone()) {
            path.push(next.clone());
            if cycle_from(g, next, start, path, seen) {
                return true;
            }
            path.pop();
        }
    }
    false
}

#[test]
fn no_import_cycle_between_top_level_modules() {
    let g = graph();
    assert!(g.len() >= 8, "expected the crate's modules, found {g:?}");
    for start in g.keys() {
        let mut path = vec![start.clone()];
        let mut seen = BTreeSet::new();
        assert!(
            !cycle_from(&g, start, start, &mut path, &mut seen),
            "import cycle: {}",
            path.join(" → ")
        );
    }
}

#[test]
fn the_error_module_is_the_bottom_layer() {
    let g = graph();
    assert_eq!(
        g["error"],
        BTreeSet::new(),
        "src/error.rs imports {:?}",
        g["error"]
    );
    assert!(
        !g["solver"].contains("analysis"),
        "the solver imports analysis"
    );
    assert!(
        !g["model"].contains("doc"),
        "the model imports the documents"
    );
}

#[test]
fn only_the_wasm_module_names_the_javascript_crates() {
    for (module, rel, text) in files() {
        if module == "wasm" {
            continue;
        }
        for name in ["wasm_bindgen", "js_sys", "web_sys"] {
            assert!(
                !code_lines(&text).any(|l| l.contains(name)),
                "{} names {name}",
                rel.display()
            );
        }
    }
}

/// The functions of `text` longer than `limit` lines: (name, first line, length). A function
/// runs from its `fn` line to the closing brace at the same indentation.
fn long_functions(text: &str, limit: usize) -> Vec<(String, usize, usize)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let trimmed = line.trim_start();
        let indent = line.len() - trimmed.len();
        let after_vis = trimmed
            .strip_prefix("pub(crate) ")
            .or_else(|| trimmed.strip_prefix("pub(super) "))
            .or_else(|| trimmed.strip_prefix("pub "))
            .unwrap_or(trimmed);
        let after_const = after_vis.strip_prefix("const ").unwrap_or(after_vis);
        let Some(sig) = after_const.strip_prefix("fn ") else {
            continue;
        };
        let name: String = sig
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        // A declaration without a body (trait method) ends with `;` before any `{`.
        let mut j = i;
        while j < lines.len() && !lines[j].contains('{') {
            if lines[j].trim_end().ends_with(';') {
                break;
            }
            j += 1;
        }
        if j >= lines.len() || !lines[j].contains('{') {
            continue;
        }
        if lines[j].trim_end().ends_with('}') && j == i {
            continue; // one-line function
        }
        let close = " ".repeat(indent) + "}";
        let end = (j + 1..lines.len()).find(|&k| {
            lines[k].starts_with(&close) && lines[k].len() - lines[k].trim_start().len() == indent
        });
        if let Some(end) = end {
            let n = end - i + 1;
            if n > limit {
                out.push((name, i + 1, n));
            }
        }
    }
    out
}

#[test]
fn no_function_is_longer_than_120_lines() {
    let mut long = Vec::new();
    for (_, rel, text) in files() {
        for (name, line, n) in long_functions(&text, 120) {
            long.push(format!("{}:{line} {name} ({n} lines)", rel.display()));
        }
    }
    assert!(long.is_empty(), "functions over 120 lines: {long:#?}");
}

#[test]
fn the_length_check_sees_a_long_function() {
    let body: String = (0..130).map(|k| format!("    let a{k} = {k};\n")).collect();
    let text = format!("fn short() {{\n}}\n\npub fn long() {{\n{body}}}\n");
    assert_eq!(
        long_functions(&text, 120),
        vec![("long".to_string(), 4, 132)]
    );
}
