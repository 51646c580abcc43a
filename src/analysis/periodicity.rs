//! The stroboscopic sequence and its period: re-exported from [`crate::solver::period`], where the
//! solver's period detection lives (analysis depends on the solver, never the reverse).

pub use crate::solver::period::{detect_period, StrobePoint, MAX_PERIOD, PERIOD_TOL};
