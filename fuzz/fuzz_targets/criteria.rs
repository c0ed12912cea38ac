#![no_main]
//! A criteria file, TOML and JSON.

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let _ = hydro::input::criteria_file::parse_criteria(Path::new("fuzz.toml"), &text);
    let _ = hydro::input::criteria_file::parse_criteria(Path::new("fuzz.json"), &text);
});
