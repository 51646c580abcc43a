//! wasm tests of the pure JS API, run in Node by wasm-bindgen-test-runner (wasm32 only).
#![cfg(target_arch = "wasm32")]
