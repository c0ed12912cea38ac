#![no_main]
//! A scatter diagram CSV.

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let _ = hydro::input::scatter::parse_scatter(Path::new("scatter.csv"), &text);
});
