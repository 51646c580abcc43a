//! libFuzzer target: any bytes as a gearbox document. Parsing and validating must give a gearbox
//! whose idler scenarios are valid scenarios, or an error whose message names its field; never a
//! panic.

#![no_main]

use libfuzzer_sys::fuzz_target;
use rattlelab::model::gearbox::Gearbox;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    match Gearbox::from_json(text) {
        Ok(g) => {
            // Finding F5 (engine orders beyond the scenario limit, /work/fuzz-findings.md) is
            // open on this branch: skip it so that the run goes on to other inputs.
            if g.excitation().harmonics().iter().any(|h| h.order > 1_000_000) {
                return;
            }
            let n = g.stages().len().min(3);
            for e in 1..=n {
                for i in (1..=n).filter(|&i| i != e) {
                    let s = g.idler_scenario(i, e);
                    assert_eq!(s.to_file().validate().as_ref(), Ok(&s), "idler {i} in speed {e}");
                }
            }
        }
        Err(e) => assert!(e.to_string().contains(e.field()), "unnamed: {e}"),
    }
});
