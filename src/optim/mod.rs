//! Optimisation for the low-noise design (paper section 4.2, docs/model.md section 5): differential
//! evolution ([`de`]), simulated annealing ([`sa`]) and a real-coded genetic algorithm ([`ga`])
//! on one [`Problem`] trait with one [`History`] and [`TerminationReason`], the surrogate-based
//! loop of the paper's Fig. 16 ([`sbo`]), classical test functions ([`functions`]) and the gearbox
//! design problem with the comparison of all four on it ([`gearbox`]), each algorithm's settings
//! there derived from the budget ([`settings`]), and the statistics of that comparison over seeds
//! ([`stats`]).
//!
//! Every algorithm takes its random numbers from an injected, seeded generator (a PCG by
//! default): the same seed gives a bit-identical history, natively and in wasm.
//!
//! ## One loop: the executor
//! No algorithm writes its own loop. Each is a [`Solver`] (one per file) with two methods:
//! `init` evaluates the starting points and `next_iter` makes one iteration (a generation, a
//! temperature level, an infill step). The [`Executor`] ([`executor`]) owns everything else:
//!
//! 1. it calls `init`, then ends iteration 0; while no reason to stop, it calls `next_iter`
//!    and ends that iteration;
//! 2. every objective evaluation goes through its [`Context::evaluate`], which counts it,
//!    keeps the best point by Deb's rules, tells the [`Observer`]s (progress callbacks,
//!    [`EvaluationLog`]) and refuses once the budget is spent or the run is cancelled, so no
//!    algorithm can exceed `max_evaluations`;
//! 3. ending an iteration appends a [`HistoryPoint`] (iteration, evaluations, best so far),
//!    tells the observers and picks the [`TerminationReason`], the first that holds of:
//!    `Cancelled`; the solver's own reason (`MaxEvaluations` when the budget cut a generation
//!    short, `ToleranceReached` when the surrogate loop's expected improvement fell below its threshold);
//!    `TargetReached`; `MaxEvaluations`; `MaxIterations`; `Stagnation` ([`Stopping`]).
//!
//! **What a cancel returns.** An observer returning `ControlFlow::Break` (a [`Progress`]
//! callback returning `false`) after evaluation `k` ends the run with
//! [`TerminationReason::Cancelled`] as a *result*: `evaluations` is `k`, the best point is the
//! best of those `k` evaluations and the history ends with a point at `k` evaluations. Only an
//! error of the [`Problem`] that it does not tolerate ([`Problem::tolerates`]) is an error; a
//! tolerated one scores its design as failed ([`Evaluation::failed`]) and the run goes on.
//!
//! Each algorithm's `minimize` runs its executor with no observer; its `executor` method gives
//! the executor to add observers first.
//!
//! ## References
//! - R. Storn, K. Price, J. Global Optimization 11 (1997) 341–359, doi:10.1023/A:1008202821328.
//! - K. Deb, Comput. Methods Appl. Mech. Eng. 186 (2000) 311–338,
//!   doi:10.1016/S0045-7825(99)00389-8.
//! - D. R. Jones, M. Schonlau, W. J. Welch, J. Global Optimization 13 (1998) 455–492,
//!   doi:10.1023/A:1008306431147.

pub mod de;
pub mod executor;
pub mod functions;
pub mod ga;
pub mod gearbox;
pub mod problem;
pub mod sa;
pub mod sbo;
pub mod sensitivity;
pub mod settings;
pub mod stats;

pub use de::{BoundHandling, DeSolver, DifferentialEvolution, Strategy};
pub use executor::{Context, EvaluationLog, Executor, Observer, Outcome, Progress, Solver, State};
pub use ga::{GaSolver, GeneticAlgorithm};
pub use problem::{
    deb_better, Bounds, Evaluation, FnProblem, History, HistoryPoint, OptimResult, Problem,
    Stopping, TerminationReason,
};
pub use sa::{SaSolver, SimulatedAnnealing};
pub use sbo::{
    Infill, SboFit, SboOptions, SboResult, SboSolver, SboStep, SurrogateOptimizer, Tolerance,
};
