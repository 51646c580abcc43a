//! Post-processing of a run: the stroboscopic (Poincaré) sequence and its period.

pub mod periodicity;
