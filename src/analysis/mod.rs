//! Analysis of runs (paper section 3, docs/model.md section 3): the stroboscopic sequence and its
//! period ([`periodicity`]), the motion type ([`motion`]), amplitude spectra ([`spectrum`]),
//! phase, Poincaré and impact maps ([`maps`]), bifurcation sweeps and regime maps ([`sweep`]),
//! an independent Lyapunov estimate by two trajectories ([`lyapunov`]), the rattle metrics
//! (impact rate, RMS intensity, dissipated power: [`metrics`]) and the harmonics of a measured
//! speed trace ([`trace`]).

pub mod lyapunov;
pub mod maps;
pub mod metrics;
pub mod motion;
pub mod periodicity;
pub mod spectrum;
pub mod sweep;
pub mod trace;
