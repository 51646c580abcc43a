//! Physical parameters: one idler-gear pair ([`pair`]) and the driver's excitation ([`excitation`]).

pub mod excitation;
pub mod pair;

pub use excitation::{Excitation, Harmonic};
pub use pair::GearPair;
