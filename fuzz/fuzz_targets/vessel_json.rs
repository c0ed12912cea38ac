#![no_main]
//! A vessel file (json) through loading and the restoring matrix and periods.

use hydro::physics::motion::periods::{OscillationProblem, coupled_modes};
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok(loaded) = hydro::input::vessel_file::load_vessel_text(Path::new("fuzz.json"), &text)
        && let Ok(g) = restoring_matrix(&loaded.vessel)
    {
        let _ = hydro::physics::hydrostatics::stability::stability(&loaded.vessel);
        if let Some(d) = &loaded.dynamics {
            let _ = coupled_modes(&OscillationProblem::new(&g, d));
        }
    }
});
