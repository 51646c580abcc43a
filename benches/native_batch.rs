//! The native loop behind each batch export of the WebAssembly build, timed on one thread, for
//! `benches/wasm_analysis.mjs` (which runs it beside the wasm export in the same session, so
//! that the ratio wasm / native compares runs on the same machine under the same load):
//!
//! ```text
//! native-batch KIND DOCUMENT.json FROM COUNT MIN_RUNS MIN_SECONDS
//! ```
//!
//! KIND is `sweep` (`sweep_point` for value indices FROM .. FROM + COUNT: `sweepPoints`), `map`
//! (`map_cell`: `mapCells`), `gearbox` (`evaluate`: `gearbox`; FROM and COUNT ignored), `runup`
//! (`noise::runup::points` for rpm indices FROM .. FROM + COUNT: `runupPoints`) or `basins`
//! (`orbit::basins::rows` for rows FROM .. FROM + COUNT: `basinsRows`). Each is run once to warm
//! up, then at least MIN_RUNS times and MIN_SECONDS seconds; prints `{ best_s, median_s, runs }`
//! as JSON. Run it with `RAYON_NUM_THREADS=1` (the run-up's points use rayon natively; one page
//! worker is one thread).

use rattlelab::analysis::sweep::{map_cell, sweep_point, MapFile, SweepFile};
use rattlelab::doc::basins::BasinsFile;
use rattlelab::doc::parse_file;
use rattlelab::doc::runup::RunupFile;
use rattlelab::model::gearbox::Gearbox;
use std::hint::black_box;
use std::time::Instant;

fn fail(message: String) -> ! {
    eprintln!("native-batch: {message}");
    std::process::exit(2)
}

/// The value of `r`, or exit naming the workload.
fn or_exit<T, E: std::fmt::Display>(kind: &str, r: Result<T, E>) -> T {
    r.unwrap_or_else(|e| fail(format!("the {kind} workload: {e}")))
}

/// The workload as a closure run once per timing.
fn workload(kind: &'static str, text: &str, from: usize, count: usize) -> Box<dyn FnMut()> {
    match kind {
        "sweep" => {
            let f: SweepFile = or_exit(kind, parse_file(text));
            let sw = or_exit(kind, f.validate());
            Box::new(move || {
                for i in from..from + count {
                    black_box(or_exit(kind, sweep_point(&sw, i)));
                }
            })
        }
        "map" => {
            let f: MapFile = or_exit(kind, parse_file(text));
            let m = or_exit(kind, f.validate());
            Box::new(move || {
                for i in from..from + count {
                    black_box(or_exit(kind, map_cell(&m, i)));
                }
            })
        }
        "gearbox" => {
            let g = or_exit(kind, Gearbox::from_json(text));
            Box::new(move || {
                black_box(or_exit(kind, rattlelab::noise::gearbox::evaluate(&g)));
            })
        }
        "runup" => {
            let f: RunupFile = or_exit(kind, parse_file(text));
            let r = or_exit(kind, f.validate());
            Box::new(move || {
                let pts = rattlelab::noise::runup::points(&r, from, from + count, &mut |_, _| true);
                black_box(or_exit(kind, pts));
            })
        }
        "basins" => {
            let f: BasinsFile = or_exit(kind, parse_file(text));
            let b = or_exit(kind, f.validate());
            let (a, z) = (from as u32, (from + count) as u32);
            Box::new(move || {
                let rows = rattlelab::orbit::basins::rows(&b, a, z, &mut |_, _| true);
                black_box(or_exit(kind, rows));
            })
        }
        other => fail(format!(
            "unknown kind `{other}` (sweep, map, gearbox, runup, basins)"
        )),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() != 6 {
        fail("usage: native-batch KIND DOCUMENT.json FROM COUNT MIN_RUNS MIN_SECONDS".into());
    }
    let text = std::fs::read_to_string(&args[1])
        .unwrap_or_else(|e| fail(format!("cannot read {}: {e}", args[1])));
    let num = |k: usize| -> f64 {
        args[k]
            .parse()
            .unwrap_or_else(|_| fail(format!("argument {} must be a number", k + 1)))
    };
    let (from, count) = (num(2) as usize, num(3) as usize);
    let (min_runs, min_secs) = (num(4) as usize, num(5));
    let kind: &'static str = match args[0].as_str() {
        "sweep" => "sweep",
        "map" => "map",
        "gearbox" => "gearbox",
        "runup" => "runup",
        "basins" => "basins",
        other => fail(format!(
            "unknown kind `{other}` (sweep, map, gearbox, runup, basins)"
        )),
    };
    let mut run = workload(kind, &text, from, count);
    run();
    let start = Instant::now();
    let mut t = Vec::new();
    while t.len() < min_runs || start.elapsed().as_secs_f64() < min_secs {
        let t0 = Instant::now();
        run();
        t.push(t0.elapsed().as_secs_f64());
    }
    t.sort_by(f64::total_cmp);
    println!(
        "{{\"best_s\": {}, \"median_s\": {}, \"runs\": {}}}",
        t[0],
        t[t.len() / 2],
        t.len()
    );
}
