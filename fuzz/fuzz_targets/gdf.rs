#![no_main]
//! A WAMIT `.gdf` mesh, read, checked and integrated at two positions.

use hydro::physics::mesh::{Position, Quadrature, hydrostatics};
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok(m) = hydro::input::mesh_file::parse_gdf(Path::new("fuzz.gdf"), &text) {
        let _ = m.check();
        let _ = hydrostatics(&m, &Position::default(), Quadrature::Exact);
        let heeled = Position {
            z: 0.5,
            phi: 0.2,
            theta: 0.05,
        };
        let _ = hydrostatics(&m, &heeled, Quadrature::Centroid);
    }
});
