#![no_main]
//! A loading condition's items and fillings CSV tables.

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let _ = hydro::input::vessel_file::loading_tables::parse_items(Path::new("items.csv"), &text);
    let _ =
        hydro::input::vessel_file::loading_tables::parse_fillings(Path::new("fillings.csv"), &text);
});
