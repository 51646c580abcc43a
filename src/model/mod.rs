//! Physical parameters: one idler-gear pair ([`pair`]), the driver's excitation ([`excitation`])
//! a layshaft gearbox of such pairs ([`gearbox`]) and the validated single-pair scenario the solver
//! takes ([`scenario`]). Every type here is built by a validating constructor or from a document
//! of [`crate::doc`]; the model imports nothing but [`crate::error`].

pub mod excitation;
pub mod gearbox;
pub mod pair;
pub mod scenario;

pub use excitation::{Excitation, Harmonic};
pub use pair::GearPair;
pub use scenario::{InitialState, RunSettings, Scenario};
