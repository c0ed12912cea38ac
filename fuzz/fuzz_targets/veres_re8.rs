#![no_main]
//! A ShipX/VERES `.re8` excitation file at its first and second speed.

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    for speed in [0, 1] {
        let _ = hydro::input::hydrodynamic::veres_excitation::parse_re8(
            Path::new("fuzz.re8"),
            &text,
            speed,
        );
    }
});
