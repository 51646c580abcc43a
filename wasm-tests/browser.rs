//! wasm tests that need a document (canvas charts), run in headless Chromium (wasm32 only).
#![cfg(target_arch = "wasm32")]
