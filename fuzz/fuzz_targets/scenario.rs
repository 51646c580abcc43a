//! libFuzzer target: any bytes as a scenario document. Parsing and validating must give a
//! scenario whose normalised form holds finite numbers and validates back to it, or an error
//! whose message names its field; never a panic.

#![no_main]

use libfuzzer_sys::fuzz_target;
use rattlelab::Scenario;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    match Scenario::from_json(text) {
        Ok(s) => {
            let file = s.to_file();
            assert_eq!(file.validate().as_ref(), Ok(&s), "the normalised form reads back");
            for v in [s.pair().driver_radius(), s.pair().mass(), s.pair().backlash(),
                      s.excitation().period(), s.run().chatter_speed] {
                assert!(v.is_finite(), "a validated scenario holds {v}");
            }
        }
        Err(e) => assert!(e.to_string().contains(e.field()), "unnamed: {e}"),
    }
});
