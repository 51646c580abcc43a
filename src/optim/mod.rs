//! Optimisation for the low-noise design (paper section 4.2, MODEL.md section 5): differential
//! evolution ([`de`]), simulated annealing ([`sa`]) and a real-coded genetic algorithm ([`ga`])
//! on one [`Problem`] trait with one [`History`] and [`TerminationReason`], the surrogate-based
//! loop of the paper's Fig. 16 ([`sbo`]), classical test functions ([`functions`]) and the gearbox
//! design problem with the comparison of all four on it ([`gearbox`]).
//!
//! Every algorithm takes its random numbers from an injected, seeded generator (a PCG by
//! default): the same seed gives a bit-identical history, natively and in wasm.
//!
//! ## References
//! - R. Storn, K. Price, J. Global Optimization 11 (1997) 341–359, doi:10.1023/A:1008202821328.
//! - K. Deb, Comput. Methods Appl. Mech. Eng. 186 (2000) 311–338,
//!   doi:10.1016/S0045-7825(99)00389-8.
//! - D. R. Jones, M. Schonlau, W. J. Welch, J. Global Optimization 13 (1998) 455–492,
//!   doi:10.1023/A:1008306431147.

pub mod de;
pub mod functions;
pub mod ga;
pub mod gearbox;
pub mod problem;
pub mod sa;
pub mod sbo;

pub use de::{BoundHandling, DifferentialEvolution, Strategy};
pub use ga::GeneticAlgorithm;
pub use problem::{
    deb_better, Bounds, Evaluation, FnProblem, History, HistoryPoint, OptimResult, Problem,
    Stopping, TerminationReason,
};
pub use sa::SimulatedAnnealing;
pub use sbo::{Infill, SboResult, SboStep, SurrogateOptimizer, Tolerance};
