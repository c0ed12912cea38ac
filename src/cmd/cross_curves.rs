//! `hydro cross-curves`: KN cross curves of a closed hull mesh over a list of
//! displacements.

use super::{Outcome, OutputArgs, emit_output, parse_mass};
use anyhow::Context;
use clap::Args;
use hydro::input::vessel_file::loading_condition::{load_hull, load_hull_text};
use hydro::output::results::cross_curves::CrossCurvesOutput;
use hydro::physics::loading::large_angle::GZ_HEELS;
use hydro::physics::loading::large_angle::cross_curves;
use std::path::PathBuf;

#[derive(Args)]
pub struct CrossCurvesArgs {
    /// Vessel file (.toml or .json) with a closed [hull] mesh
    pub vessel: PathBuf,
    /// Displacements, comma-separated: kg, or tonnes with `t` written
    /// (2000t,3000t,4000t)
    #[arg(long, required = true, value_delimiter = ',')]
    pub displacements: Vec<String>,
    /// Heel angles START:STEP:END, degrees (from 0 up to at most 90)
    #[arg(long, default_value = "0:5:80", allow_hyphen_values = true,
          value_parser = super::values::heels(GZ_HEELS, 1))]
    pub heel: super::values::Range,
    #[command(flatten)]
    pub output: OutputArgs,
}

pub fn run(args: CrossCurvesArgs) -> anyhow::Result<Outcome> {
    let masses: Vec<f64> = args
        .displacements
        .iter()
        .map(|d| parse_mass("--displacements", d))
        .collect::<anyhow::Result<_>>()?;
    let heels_deg = &args.heel.0;
    let hull = match super::document_argument(&args.vessel)? {
        Some((name, text)) => load_hull_text(&name, &text)?,
        None => load_hull(&args.vessel)?,
    };
    let name = args.vessel.display().to_string();
    let heels: Vec<f64> = heels_deg.iter().map(|d| d.to_radians()).collect();
    let kn = cross_curves(&hull.mesh, hull.rho, hull.datum.baseline_z, &masses, &heels)
        .with_context(|| name.clone())?;
    let output = CrossCurvesOutput::new(&name, &masses, heels_deg, &kn);
    emit_output(&output, &args.output)?;
    if let Some(note) = &hull.datum_note {
        super::note_line(note);
    }
    Ok(Outcome::Done)
}
