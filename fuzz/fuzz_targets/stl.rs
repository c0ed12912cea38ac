#![no_main]
//! An STL mesh (ASCII or binary), read, checked and integrated.

use hydro::physics::mesh::{Position, Quadrature, hydrostatics};
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    if let Ok(m) = hydro::input::mesh_file::parse_stl(Path::new("fuzz.stl"), data) {
        let _ = m.check();
        let _ = hydrostatics(&m, &Position::default(), Quadrature::Exact);
    }
});
