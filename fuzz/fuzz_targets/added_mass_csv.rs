#![no_main]
//! A CSV table of added mass and damping against frequency.

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let _ = hydro::input::hydrodynamic::added_mass_table::parse_csv(Path::new("fuzz.csv"), &text);
});
