//! The audio exports (docs/model.md section 3, "Auralisation"; docs/formats.md, "Audio
//! document"): `renderAudio` gives the sound's samples as a `Float32Array` (what a Web Audio
//! `AudioBuffer` takes) with its summary, `audioWav` the WAV file's bytes as a `Uint8Array`,
//! byte for byte what `rattlelab audio` writes for the same document.

use super::{to_js, WasmError};
use crate::audio::auralise;
use crate::doc::audio::Audio;
use js_sys::{Float32Array, Reflect, Uint8Array};
use wasm_bindgen::prelude::*;

/// The sound of an audio document: its summary (`sample_rate` Hz, `seconds` s, `format`,
/// `impacts`, `record_periods`, `normalised_to`, `gain`, `raw_peak`, `raw_rms`, `peak`, `rms` in
/// full-scale units, `clipped` samples) and `samples`, the normalised samples at 48 kHz (full
/// scale ±1) as a `Float32Array`, in place of the CLI summary's count.
pub fn render_audio(json: &str) -> Result<JsValue, WasmError> {
    let sound = auralise(&Audio::from_json(json)?)?;
    let obj = to_js(&sound.summary)?;
    let samples: Vec<f32> = sound.samples.iter().map(|&x| x as f32).collect();
    let array: JsValue = Float32Array::from(samples.as_slice()).into();
    Reflect::set(&obj, &JsValue::from_str("samples"), &array)
        .map_err(|_| WasmError::other("cannot set `samples` on the result"))?;
    Ok(obj)
}

/// The WAV file of an audio document (its `format`), as bytes.
pub fn audio_wav(json: &str) -> Result<Uint8Array, WasmError> {
    let sound = auralise(&Audio::from_json(json)?)?;
    Ok(Uint8Array::from(sound.wav().as_slice()))
}
