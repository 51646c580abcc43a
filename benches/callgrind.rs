//! A fixed amount of event-search work, for instruction counts under
//! `valgrind --tool=callgrind` (repeatable on a loaded machine, unlike wall-clock time):
//! `simulate_without_replay` of the Table 1 preset or of the chaotic Fig. 14 scenario, `runs`
//! times. Build with `cargo bench -p rattlelab-bench --bench callgrind --no-run`, then run the
//! binary it names as `valgrind --tool=callgrind BINARY table1|fig14 [runs]`; it prints the
//! events and impacts of one run, so instructions per event follow from callgrind's total.

#[path = "baseline/mod.rs"]
mod baseline;

use baseline::scenarios;
use rattlelab::solver::{simulate_without_replay, Options};
use std::hint::black_box;

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    let which = args.first().map_or("table1", String::as_str);
    let runs: u32 = args.get(1).and_then(|r| r.parse().ok()).unwrap_or(1);
    let s = match which {
        "fig14" => scenarios::fig14(),
        _ => scenarios::table1(),
    };
    let mut last = None;
    for _ in 0..runs {
        let sim = simulate_without_replay(black_box(&s), Options::default(), &mut |_, _| true)
            .expect("the scenario runs");
        last = Some(sim);
    }
    if let Some(sim) = last {
        println!(
            "{which}: {} periods, {} events a run ({} impacts, {} recorded), {runs} runs",
            scenarios::periods(&s),
            sim.stats.events,
            sim.stats.impacts,
            sim.impacts.len()
        );
    }
}
