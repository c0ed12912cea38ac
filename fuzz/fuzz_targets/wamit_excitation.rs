#![no_main]
//! A WAMIT `.3` (or `.2`) excitation file, read as one body's and as body 2 of a multi-body run.

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    for body in [None, Some(2)] {
        let _ = hydro::input::hydrodynamic::wamit_excitation::parse_excitation(
            Path::new("fuzz.3"),
            &text,
            (1025.0, 9.81, 1.0),
            body,
        );
    }
});
