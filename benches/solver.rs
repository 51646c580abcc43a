//! Criterion benchmarks of the event-driven solver: simulated excitation periods per second.
//!
//! Two groups, both reporting throughput as periods (`Throughput::Elements`):
//! - `quick`: the Table 1 preset as shipped (200 transient + 100 recorded periods), the same
//!   with JSON parsing and the report's serialisation (what the wasm `simulate(json)` export
//!   does), and Table 1 over 10,000 periods (9,999 transient + 1 recorded: the solver alone),
//!   few samples, for routine use: `cargo bench -p rattlelab-bench --bench solver -- quick/`
//!   (about fifteen seconds).
//! - `full`: the same two with more samples, the preset with dense output kept, and the paper's
//!   fixed-step method at 1e-6 s over three periods for scale:
//!   `cargo bench -p rattlelab-bench --bench solver -- full/`.
//!
//! `scripts/bench.sh` reads the `quick` estimates from `target/criterion/` for BENCHMARKS.md.

#[path = "baseline/mod.rs"]
mod baseline;

use baseline::{fixed_step, scenarios};
use criterion::{criterion_group, criterion_main, BenchmarkGroup, Criterion, Throughput};
use rattlelab::report::SimulationReport;
use rattlelab::solver::{simulate_with, Options};
use rattlelab::Scenario;
use std::hint::black_box;
use std::time::Duration;

fn bench_simulate(
    g: &mut BenchmarkGroup<'_, criterion::measurement::WallTime>,
    id: &str,
    s: &Scenario,
) {
    g.throughput(Throughput::Elements(scenarios::periods(s)));
    g.bench_function(id, |b| {
        b.iter(|| rattlelab::simulate(black_box(s)).expect("the benchmark scenario runs"))
    });
}

/// The event search alone: every period recomputed, no replay of exactly repeating periods.
fn bench_no_replay(
    g: &mut BenchmarkGroup<'_, criterion::measurement::WallTime>,
    id: &str,
    s: &Scenario,
) {
    g.throughput(Throughput::Elements(scenarios::periods(s)));
    g.bench_function(id, |b| {
        b.iter(|| {
            rattlelab::solver::simulate_without_replay(
                black_box(s),
                Options::default(),
                &mut |_, _| true,
            )
            .expect("the benchmark scenario runs")
        })
    });
}

/// What the wasm `simulate(json)` export does, natively: parse and validate the preset's JSON,
/// run it, and serialise the report of docs/formats.md (the like-for-like native figure for
/// `benches/wasm_node.mjs`).
fn bench_json_round_trip(g: &mut BenchmarkGroup<'_, criterion::measurement::WallTime>) {
    let json = rattlelab::scenario::preset("table1").expect("the table1 preset exists");
    g.throughput(Throughput::Elements(scenarios::periods(
        &scenarios::table1(),
    )));
    g.bench_function("table1_preset_json_round_trip", |b| {
        b.iter(|| {
            let s = Scenario::from_json(black_box(json)).expect("the preset validates");
            let sim = rattlelab::simulate(&s).expect("the preset runs");
            serde_json::to_string(&SimulationReport::of(&sim, &s)).expect("the report serialises")
        })
    });
}

fn quick(c: &mut Criterion) {
    let mut g = c.benchmark_group("quick");
    g.sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    bench_simulate(&mut g, "table1_preset", &scenarios::table1());
    bench_no_replay(&mut g, "table1_preset_no_replay", &scenarios::table1());
    bench_json_round_trip(&mut g);
    g.sample_size(10);
    bench_simulate(
        &mut g,
        "table1_10k_periods",
        &scenarios::table1_periods(9_999, 1),
    );
    g.finish();
}

fn full(c: &mut Criterion) {
    let mut g = c.benchmark_group("full");
    g.sample_size(50).measurement_time(Duration::from_secs(10));
    bench_simulate(&mut g, "table1_preset", &scenarios::table1());
    bench_simulate(
        &mut g,
        "table1_10k_periods",
        &scenarios::table1_periods(9_999, 1),
    );

    let preset = scenarios::table1();
    g.throughput(Throughput::Elements(scenarios::periods(&preset)));
    g.bench_function("table1_preset_dense_output", |b| {
        let opts = Options {
            keep_trajectory: true,
            keep_transient: false,
        };
        b.iter(|| {
            simulate_with(black_box(&preset), opts, &mut |_, _| true)
                .expect("the benchmark scenario runs")
        })
    });

    let short = scenarios::table1_periods(0, 3);
    g.sample_size(10);
    g.throughput(Throughput::Elements(scenarios::periods(&short)));
    g.bench_function("fixed_step_1e-6s_3_periods", |b| {
        b.iter(|| fixed_step::simulate(black_box(&short), 1e-6))
    });
    g.finish();
}

criterion_group!(benches, quick, full);
criterion_main!(benches);
