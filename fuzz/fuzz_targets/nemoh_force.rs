#![no_main]
//! A NEMOH `ExcitationForce.tec` (or diffraction or Froude–Krylov) table.

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let _ = hydro::input::hydrodynamic::nemoh_excitation::parse_force_tec(
        Path::new("ExcitationForce.tec"),
        &text,
    );
});
