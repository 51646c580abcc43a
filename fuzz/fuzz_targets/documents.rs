//! libFuzzer target: the first byte picks the sweep, map or optimisation parser, the rest is the
//! document. Parsing and validating must succeed or give an error whose message names its
//! field; never a panic.

#![no_main]

use libfuzzer_sys::fuzz_target;
use rattlelab::analysis::sweep::{MapFile, SweepFile};
use rattlelab::doc::parse_file;
use rattlelab::error::ParamError;
use rattlelab::optim::gearbox::OptimizeFile;

fn check(r: Result<(), ParamError>) {
    if let Err(e) = r {
        assert!(e.to_string().contains(e.field()), "unnamed: {e}");
    }
}

fuzz_target!(|data: &[u8]| {
    let Some((&which, rest)) = data.split_first() else { return };
    let Ok(text) = std::str::from_utf8(rest) else { return };
    match which % 3 {
        0 => check(parse_file::<SweepFile>(text).and_then(|f| f.validate()).map(|_| ())),
        1 => check(parse_file::<MapFile>(text).and_then(|f| f.validate()).map(|_| ())),
        _ => check(parse_file::<OptimizeFile>(text).and_then(|f| f.validate()).map(|_| ())),
    }
});
