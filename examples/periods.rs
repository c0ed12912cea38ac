//! hydro as a library: read the shipped tanker (its WAMIT run), compute its
//! natural periods in heave, roll and pitch, decoupled about its centre of
//! flotation and coupled, and print them; then the typed result that `hydro
//! periods vessels/tanker.toml --format json` prints, as JSON.
//!
//! Run from the repository: `cargo run --release --example periods`.

use hydro::input::vessel_file::load_vessel;
use hydro::output::results::periods::{PeriodsOutput, PeriodsSetting};
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use hydro::physics::motion::period_study::{About, decoupled_point, solve, unrestored_dofs};
use hydro::physics::motion::periods::OscillationProblem;
use std::path::Path;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("vessels/tanker.toml");
    let loaded = load_vessel(&path)?;
    let g = restoring_matrix(&loaded.vessel)?;
    let dynamics = loaded
        .dynamics
        .as_ref()
        .ok_or("the tanker's file names its WAMIT run")?;
    let problem = OscillationProblem::new(&g, dynamics);
    let (about, point) = decoupled_point(&problem, Some(About::Cf))?;
    let periods = solve(&problem, &point, 0.5);
    for (_, mode) in &periods.decoupled {
        match mode {
            Ok(m) => println!(
                "decoupled {:5}  T = {:7.3} s  ζ = {:.4}",
                m.name(),
                m.period,
                m.damping_ratio
            ),
            Err(e) => println!("decoupled: {e}"),
        }
    }
    for m in periods.coupled.as_deref().unwrap_or(&[]) {
        println!("coupled   {:5}  T = {:7.3} s", m.name(), m.period);
    }
    // The same numbers as the command prints them.
    let output = PeriodsOutput::new(
        PeriodsSetting {
            vessel: &loaded.vessel.name,
            draft: None,
            about,
            point,
            start: 0.5,
            inertia_is_estimate: dynamics.inertia_is_estimate,
            without_restoring: unrestored_dofs(&problem),
        },
        &periods,
    );
    println!("{}", serde_json::to_string_pretty(&output)?);
    Ok(())
}
