//! The MSS tanker's natural periods through the library, as `hydro periods
//! vessels/tanker.toml` prints them: the vessel file read and checked, its
//! restoring matrix G (reference §2), and the heave, roll and pitch periods,
//! decoupled about the centre of flotation and coupled in 6 DOF (§5).
//!
//!     cargo run --release --example tanker_periods [VESSEL]

use hydro::input::vessel_file::load_vessel;
use hydro::physics::periods::{
    MODE_NAMES, OSCILLATING_DOFS, OscillationProblem, coupled_modes, decoupled_mode,
    decoupling_point,
};
use hydro::physics::restoring::restoring_matrix;
use std::error::Error;
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn Error>> {
    let path = std::env::args_os()
        .nth(1)
        .map_or_else(|| PathBuf::from("vessels/tanker.toml"), PathBuf::from);
    let loaded = load_vessel(&path)?;
    let dynamics = loaded
        .dynamics
        .as_ref()
        .ok_or("the vessel file has no hydrodynamic data")?;
    let problem = OscillationProblem::new(&restoring_matrix(&loaded.vessel)?, dynamics);
    // Decoupled: each DOF alone, about the point where heave and pitch
    // decouple (the CF; the CG of a body without a waterplane).
    let (point_name, point) = decoupling_point(&problem);
    let about = problem.about_point(&point);
    println!("{}: decoupled about the {point_name}", loaded.vessel.name);
    for (dof, name) in OSCILLATING_DOFS.iter().zip(MODE_NAMES) {
        // The root of ω² (M_ii + A_ii(ω)) = C_ii nearest 0.5 rad/s.
        let mode = decoupled_mode(&about, *dof, 0.5)?;
        println!(
            "  {name:5}  T = {:.4} s  ζ = {:.4}",
            mode.period, mode.damping_ratio
        );
    }
    println!("coupled 6-DOF modes in the data's frequency range:");
    for mode in coupled_modes(&problem)? {
        let name = hydro::physics::periods::DOF_NAMES[mode.dof];
        println!(
            "  {name:5}  T = {:.4} s  ζ = {:.4}",
            mode.period, mode.damping_ratio
        );
    }
    Ok(())
}
