#![no_main]
//! A pretrimming scenario file.

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let _ = hydro::input::scenario::parse_scenario(Path::new("fuzz.toml"), &text);
});
