//! `hydro strength`: still-water shear force and bending moment of a loading
//! condition against its permissible values.

use super::{Outcome, OutputArgs, emit_output, warn};
use anyhow::Context;
use clap::Args;
use hydro::output::results::strength::StrengthOutput;
use hydro::physics::loading::strength::{StrengthRequest, strength};
use std::path::PathBuf;

#[derive(Args)]
pub struct StrengthArgs {
    /// Vessel file (.toml or .json): a loading condition with the lightship's weight along her length
    pub vessel: PathBuf,
    /// Also draw weight, buoyancy, shear force and bending moment into this SVG file
    #[arg(long)]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

pub fn run(args: StrengthArgs) -> anyhow::Result<Outcome> {
    super::check_svg_name(args.plot.as_deref())?;
    let loaded = super::load_strength_arg(&args.vessel)?;
    let c = &loaded.condition;
    let request = StrengthRequest {
        mesh: &c.hull.mesh,
        rho: c.hull.rho,
        g: c.hull.g,
        datum: c.hull.datum,
        loads: &loaded.loads,
        stations: &loaded.stations,
        limits: &loaded.limits,
    };
    let analysis = strength(&request).with_context(|| args.vessel.display().to_string())?;
    super::notify(&analysis.notices);
    let output = StrengthOutput::new(&c.name, &analysis, &loaded.limits);
    if let Some(plot) = &args.plot {
        hydro::output::plot::write_svg(plot, &output.figure())
            .map_err(|e| anyhow::anyhow!("--plot {e}"))?;
    }
    emit_output(&output, &args.output)?;
    if loaded.limits.is_empty() {
        warn(
            "no permissible values ([[strength.limit]]): the shear force and bending moment are not judged",
        );
    }
    if let Some(note) = &c.hull.datum_note {
        super::note_line(note);
    }
    Ok(if output.passed {
        Outcome::Done
    } else {
        Outcome::CheckFailed
    })
}
