//! `hydro tanks`: the sounding tables of a vessel's tanks given by their shape.

use super::{Outcome, OutputArgs, emit_output, load};
use anyhow::Context;
use clap::Args;
use hydro::output::results::tanks::TanksOutput;
use hydro::physics::tanks::{TanksRequest, tank_tables};
use std::path::PathBuf;

#[derive(Args)]
pub struct TanksArgs {
    /// Vessel file whose [[tank]]s have a shape (box, cylinder, prism)
    pub vessel: PathBuf,
    /// Heel (deg, starboard down) the liquid's free surface is level at
    #[arg(long, default_value_t = 0.0, value_parser = super::values::degrees, allow_hyphen_values = true)]
    pub heel: f64,
    /// Trim (deg, bow up)
    #[arg(long, default_value_t = 0.0, value_parser = super::values::degrees, allow_hyphen_values = true)]
    pub trim: f64,
    /// Sounding step (m; default a twentieth of each tank's height)
    #[arg(long, value_parser = super::values::positive)]
    pub step: Option<f64>,
    #[command(flatten)]
    pub output: OutputArgs,
}

pub fn run(args: TanksArgs) -> anyhow::Result<Outcome> {
    let loaded = load(&args.vessel)?;
    let path = loaded.path.display().to_string();
    let vessel = &loaded.vessel;
    anyhow::ensure!(
        vessel.tanks.iter().any(|t| t.geometry.is_some()),
        "{path}: no [[tank]] has a shape: give a tank's length, breadth and height, or its shape (vertical-cylinder, horizontal-cylinder, prism) with its sizes"
    );
    let shaped: Vec<usize> = (0..vessel.tanks.len())
        .filter(|&k| vessel.tanks[k].geometry.is_some())
        .collect();
    let tanks: Vec<_> = shaped
        .iter()
        .filter_map(|&k| {
            let t = &vessel.tanks[k];
            t.geometry.as_ref().map(|g| (g, t.centre))
        })
        .collect();
    let tables = tank_tables(&TanksRequest {
        tanks: &tanks,
        heel: args.heel.to_radians(),
        trim: args.trim.to_radians(),
        step: args.step,
    })
    .with_context(|| path.clone())?;
    let tables: Vec<_> = shaped.into_iter().zip(tables).collect();
    let output = TanksOutput::new(vessel, &tables, (args.heel, args.trim));
    emit_output(&output, &args.output)?;
    Ok(Outcome::Done)
}
