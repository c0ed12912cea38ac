#![no_main]
//! A WAMIT `.1` file, read and made dimensional.

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok(file) =
        hydro::input::hydrodynamic::wamit::parse_added_mass(Path::new("fuzz.1"), &text)
    {
        let _ = hydro::input::hydrodynamic::wamit::dimensional_table(&file, 1025.0, 1.0);
    }
});
