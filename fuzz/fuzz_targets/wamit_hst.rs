#![no_main]
//! A WAMIT `.hst` file.

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let _ = hydro::input::hydrodynamic::wamit::parse_hst(Path::new("fuzz.hst"), &text);
});
