//! `hydro tanks`: the sounding tables of a vessel's tanks given by their
//! shape, from a vessel file or a loading condition's.

use super::{Outcome, OutputArgs, emit_output, load_document};
use anyhow::Context;
use clap::Args;
use hydro::input::vessel_file::describes_loading_condition;
use hydro::input::vessel_file::loading_condition::load_condition_text;
use hydro::output::results::tanks::{TankSet, TanksOutput};
use hydro::physics::loading::tanks::{TanksRequest, tank_tables};
use std::path::PathBuf;

#[derive(Args)]
pub struct TanksArgs {
    /// Vessel or loading-condition file whose [[tank]]s have a shape (box, cylinder, prism)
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
    let (name, text) = match super::document_argument(&args.vessel)? {
        Some(document) => document,
        None => (
            args.vessel.clone(),
            hydro::input::read_document_text(&args.vessel)?,
        ),
    };
    let path = name.display().to_string();
    // Heights above the baseline: a loading condition's datum, else the
    // keel at the vessel's draft.
    let set = if describes_loading_condition(&name, &text)? {
        let condition = load_condition_text(&name, &text)?;
        for warning in &condition.warnings {
            super::warn(warning);
        }
        TankSet {
            vessel: condition.name,
            baseline_z: Some(condition.hull.datum.baseline_z),
            tanks: condition.tanks,
        }
    } else {
        let loaded = load_document(&name, &text)?;
        TankSet {
            baseline_z: loaded.vessel.particulars.map(|p| p.draft),
            vessel: loaded.vessel.name,
            tanks: loaded.vessel.tanks,
        }
    };
    anyhow::ensure!(
        set.tanks.iter().any(|t| t.geometry.is_some()),
        "{path}: no [[tank]] has a shape: give a tank's length, breadth and height, or its shape (vertical-cylinder, horizontal-cylinder, prism) with its sizes"
    );
    let shaped: Vec<usize> = (0..set.tanks.len())
        .filter(|&k| set.tanks[k].geometry.is_some())
        .collect();
    let tanks: Vec<_> = shaped
        .iter()
        .filter_map(|&k| {
            let t = &set.tanks[k];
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
    let output = TanksOutput::new(&set, &tables, (args.heel, args.trim));
    emit_output(&output, &args.output)?;
    Ok(Outcome::Done)
}
