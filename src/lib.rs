//! # rattlelab
//!
//! Event-driven dynamics of gear rattle: an unloaded idler gear bouncing inside the backlash of its
//! driving gear, after *"Optimization on Nonlinear Dynamics of Gear Rattle in Automotive
//! Transmission System"* (Shock and Vibration, 2019).
//!
//! Everything inside the core is SI: metres, kilograms, seconds, newtons, radians and rad/s.
//! The page and the command line convert to mm, ms and Hz at their edges.
//!
//! - [`model`]: the validated physical model: an idler-gear pair, the driver's excitation, a
//!   gearbox and the single-pair scenario the solver takes.
//! - [`doc`]: every document format (scenario, gearbox, sweep, map, optimisation), validated once,
//!   and the one presets registry; [`scenario`] re-exports the scenario format by its old path.
//! - [`solver`]: the exact event-driven integrator (free flight, impacts, chatter, sticking).
//! - [`noise`]: gearbox rattle noise, paper (11)–(13), over every idler and working speed.
//! - [`analysis`]: post-processing of a run (stroboscopic sequence, period detection).
//! - [`orbit`]: periodic orbits (Newton shooting, Floquet multipliers), their continuation and
//!   bifurcations, and basins of attraction.
//! - [`surrogate`]: Latin-hypercube designs and a Kriging (Gaussian-process) surrogate model.
//! - [`optim`]: differential evolution, simulated annealing, a real-coded GA and the
//!   surrogate-based loop of the paper's Fig. 16, on one [`optim::Problem`] trait.
//! - [`audio`]: the sound of a run's impacts (housing modes, a mesh tone) and its WAV file.
//! - [`figures`]: one page state per figure and table of the paper, with its assumptions.
//! - [`error`]: typed errors that name the offending field and its allowed range.
//! - `chart`: every chart once, generic over plotters' `DrawingBackend`.
//! - `wasm` (wasm32 only): the JavaScript boundary.

#![warn(missing_docs)]

pub mod analysis;
pub mod audio;
pub mod chart;
pub mod doc;
pub mod error;
pub mod figures;
pub mod model;
pub mod noise;
pub mod optim;
pub mod orbit;
pub mod par;
pub mod report;
pub mod scenario;
#[cfg(not(target_arch = "wasm32"))]
pub mod shard;
pub mod solver;
pub mod surrogate;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use error::{Error, Result};
pub use scenario::Scenario;
pub use solver::{simulate, Simulation};

/// The README's Rust examples, compiled and run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
