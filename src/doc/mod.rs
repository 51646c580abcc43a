//! The document layer: every file format the project reads, as written and validated, and the
//! one presets registry. Each format has a `…File` type as written (serde, unknown fields are
//! errors, optional fields take documented defaults) whose `validate` gives the validated type
//! the rest of the crate takes; a validation rule (e.g. mass > 0 kg) is written once, in the
//! model's validating constructors, and reused by every document that holds the quantity.
//!
//! - [`scenario`]: one idler-gear pair ([`scenario::ScenarioFile`] → [`crate::model::Scenario`]).
//! - [`engine`]: the engine-order form of an excitation, shared by scenarios and gearboxes.
//! - [`gearbox`]: a layshaft gearbox ([`gearbox::GearboxFile`] → [`crate::model::gearbox::Gearbox`]).
//! - [`sweep`]: parameter sweeps and regime maps ([`sweep::SweepFile`], [`sweep::MapFile`]).
//! - [`basins`]: basins of attraction over a grid of initial states ([`basins::BasinsFile`]).
//! - [`optimize`]: a low-noise design problem ([`optimize::OptimizeFile`]) and the gearbox's
//!   its design variables ([`parameter::Parameter`]).
//! - [`parameter`]: the one path type of the scalars a sweep, a map or an optimisation varies.
//! - [`presets`]: the documents shipped under `scenarios/`.
//! - [`limits`]: every documented limit, and the work estimate checked before a run.
//! - [`audio`]: an auralisation: scenario, length, housing modes, mesh tone, WAV format, level.
//! - [`trace`]: a measured speed trace (CSV) and the settings of its harmonic analysis.
//!
//! Layers: `error` ← `model` ← `doc` ← (solver, analysis, noise, optim, …). The formats are
//! described field by field in docs/formats.md.

pub mod audio;
pub mod basins;
pub mod continuation;
pub mod engine;
pub mod gearbox;
pub mod limits;
pub mod optimize;
pub mod parameter;
pub mod presets;
pub mod runup;
pub mod scenario;
pub mod sensitivity;
pub mod sweep;
pub mod trace;

use crate::error::ParamError;

/// Reads a JSON document as `T` (any `…File` type); a syntax error, a wrong type or an unknown field
/// is a [`ParamError::Parse`] naming where it is. Objects must be written as JSON objects: serde's
/// derived readers would also take an array of the field values in order, which the formats do
/// not allow, so an array where the document has an object is refused naming its path.
pub fn parse_file<T: serde::de::DeserializeOwned + serde::Serialize>(
    json: &str,
) -> Result<T, ParamError> {
    // A document is an object: an array at the top (even one too deep to read) is refused first.
    if json.trim_start().starts_with('[') {
        return Err(ParamError::Parse {
            path: ".".into(),
            message: "expected a JSON object of named fields, got an array (an object is never \
                      written as the list of its field values)"
                .into(),
        });
    }
    let written: Option<serde_json::Value> = serde_json::from_str(json).ok();
    let de = &mut serde_json::Deserializer::from_str(json);
    let file: T = serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        ParamError::Parse {
            path,
            message: e.into_inner().to_string(),
        }
    })?;
    if let (Some(written), Ok(read)) = (written, serde_json::to_value(&file)) {
        check_objects(&written, &read, &mut String::new())?;
    }
    Ok(file)
}

fn array_for_object(path: &str, v: &serde_json::Value) -> ParamError {
    let n = v.as_array().map_or(0, Vec::len);
    ParamError::Parse {
        path: path.to_string(),
        message: format!(
            "expected a JSON object of named fields, got an array of {n} values (an object is \
             never written as the list of its field values)"
        ),
    }
}

/// Walks the document as written beside the same document as read back: an array where the
/// read document has an object was an object written as its fields' values.
fn check_objects(
    written: &serde_json::Value,
    read: &serde_json::Value,
    path: &mut String,
) -> Result<(), ParamError> {
    use serde_json::Value::{Array, Object};
    match (written, read) {
        (Array(_), Object(_)) => {
            let at = if path.is_empty() { "." } else { path.as_str() };
            Err(array_for_object(at, written))
        }
        (Array(w), Array(r)) => {
            for (i, (w, r)) in w.iter().zip(r).enumerate() {
                let len = path.len();
                path.push_str(&format!("[{i}]"));
                check_objects(w, r, path)?;
                path.truncate(len);
            }
            Ok(())
        }
        (Object(w), Object(r)) => {
            for (key, w) in w {
                if let Some(r) = r.get(key) {
                    let len = path.len();
                    if !path.is_empty() {
                        path.push('.');
                    }
                    path.push_str(key);
                    check_objects(w, r, path)?;
                    path.truncate(len);
                }
            }
            Ok(())
        }
        _ => Ok(()),
    }
}
