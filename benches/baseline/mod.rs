//! Shared pieces of the benchmark targets (not part of the product: nothing here ships in `src/`).
//!
//! - [`fixed_step`]: the paper's method, fixed-step integration at 1e-6 s with sign checks, as
//!   the baseline our event-driven solver is measured against.
//! - [`scenarios`]: the scenarios the benchmarks run, derived from the Table 1 preset.
//! - [`matching`]: pairing two impact lists one by one and summarising their time differences.

#![allow(dead_code)] // each bench target uses a different subset of these helpers

pub mod fixed_step;
pub mod matching;
pub mod scenarios;
