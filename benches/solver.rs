//! Criterion benchmarks of the solver (placeholder until the benchmark suite lands).
fn main() {}
