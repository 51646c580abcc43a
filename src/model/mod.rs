//! Physical parameters: one idler-gear pair ([`pair`]), the driver's excitation ([`excitation`])
//! and a layshaft gearbox of such pairs ([`gearbox`]).

pub mod excitation;
pub mod gearbox;
pub mod pair;

pub use excitation::{Excitation, Harmonic};
pub use pair::GearPair;
