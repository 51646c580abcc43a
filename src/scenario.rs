//! The scenario format, by its historical path: everything here is [`crate::doc::scenario`] (the
//! document and its validation) and the scenario presets of [`crate::doc::presets`], re-exported
//! so that code naming `rattlelab::scenario::…` keeps working.

pub use crate::doc::parse_file;
pub use crate::doc::presets::{preset, GEARBOX_PRESETS, PRESETS};
pub use crate::doc::scenario::*;
