//! The document layer: every file format the project reads, as written and validated, and the
//! one presets registry. Each format has a `…File` type as written (serde, unknown fields are
//! errors, optional fields take documented defaults) whose `validate` gives the validated type
//! the rest of the crate takes; a validation rule (e.g. mass > 0 kg) is written once, in the
//! model's validating constructors, and reused by every document that holds the quantity.
//!
//! - [`scenario`]: one idler-gear pair ([`scenario::ScenarioFile`] → [`crate::model::Scenario`]).
//! - [`gearbox`]: a layshaft gearbox ([`gearbox::GearboxFile`] → [`crate::model::gearbox::Gearbox`]).
//! - [`sweep`]: parameter sweeps and regime maps ([`sweep::SweepFile`], [`sweep::MapFile`]).
//! - [`optimize`]: a low-noise design problem ([`optimize::OptimizeFile`]) and the gearbox's
//!   its design variables ([`parameter::Parameter`]).
//! - [`parameter`]: the one path type of the scalars a sweep, a map or an optimisation varies.
//! - [`presets`]: the documents shipped under `scenarios/`.
//! - [`limits`]: every documented limit, and the work estimate checked before a run.
//!
//! Layers: `error` ← `model` ← `doc` ← (solver, analysis, noise, optim, …). The formats are
//! described field by field in docs/formats.md.

pub mod gearbox;
pub mod limits;
pub mod optimize;
pub mod parameter;
pub mod presets;
pub mod scenario;
pub mod sweep;

use crate::error::ParamError;

/// Reads a JSON document as `T` (any `…File` type); a syntax error, a wrong type or an unknown field
/// is a [`ParamError::Parse`] naming where it is.
pub fn parse_file<T: serde::de::DeserializeOwned>(json: &str) -> Result<T, ParamError> {
    let de = &mut serde_json::Deserializer::from_str(json);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        ParamError::Parse {
            path,
            message: e.into_inner().to_string(),
        }
    })
}
