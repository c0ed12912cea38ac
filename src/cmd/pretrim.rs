//! `hydro pretrim`: simulated automatic pretrimming with pumps under feedback.

use super::trim::vessel_or_built_in;
use super::{Outcome, OutputArgs, emit_output, note_line, warn};
use anyhow::Context;
use clap::Args;
use hydro::input::scenario::{ScenarioLoads, load_scenario, parse_scenario};
use hydro::output::plot::write_svg;
use hydro::output::results::pretrim::{PretrimOutput, pretrim_figure};
use hydro::physics::Vector3;
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use hydro::physics::loading::ballast::{pretrim_outcome, simulate_pretrimming};
use std::path::PathBuf;

#[derive(Args)]
pub struct PretrimArgs {
    /// Vessel file with tanks and [ballast] pumps (default: the built-in Example 4.3/4.4 semi-submersible)
    pub vessel: Option<PathBuf>,
    /// Scenario file (.toml or .json): duration, controller, setpoints, loads
    #[arg(long)]
    pub scenario: PathBuf,
    /// Also draw the run into this SVG file: roll and pitch with their setpoints,
    /// load events and settling band, heave when it moves, tank volumes, pump flows
    #[arg(long)]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

const DOF: [&str; 3] = ["heave", "roll", "pitch"];

pub fn run(args: PretrimArgs) -> anyhow::Result<Outcome> {
    super::check_svg_name(args.plot.as_deref())?;
    let loaded = vessel_or_built_in(args.vessel.as_deref())?;
    let scenario = match super::document_argument(&args.scenario)? {
        Some((name, text)) => parse_scenario(&name, &text)?,
        None => load_scenario(&args.scenario)?,
    };
    let vessel = &loaded.vessel;
    let name = loaded.path.display().to_string();
    let g = restoring_matrix(vessel).with_context(|| name.clone())?;
    let plant = loaded.ballast_plant(&g)?;
    let pumps: Vec<(String, f64, f64)> = loaded
        .ballast
        .iter()
        .flat_map(|b| &b.pump)
        .zip(&plant.pumps)
        .map(|(p, q)| (p.name.clone(), q.max_flow, q.max_reverse_flow))
        .collect();
    let loads = ScenarioLoads {
        scenario: &scenario,
        gravity: scenario.gravity.unwrap_or(vessel.environment.g),
    };
    let run = simulate_pretrimming(
        &plant,
        &scenario.controller,
        &loads,
        scenario.duration,
        scenario.time_step,
        scenario.output_step,
    )
    .with_context(|| name.clone())?;
    for (name, controllable) in DOF.iter().zip(run.controllable) {
        if !controllable {
            note_line(&format!(
                "{name}: the pumps cannot change it (transfer pumps keep the total water), so it is not controlled"
            ));
        }
    }
    let band = Vector3::new(
        scenario.settle_band_heave,
        scenario.settle_band_angle,
        scenario.settle_band_angle,
    );
    let (summary, status) = pretrim_outcome(&run, &band, scenario.controller.feedback);
    if status.failed() {
        let e = summary.final_error;
        warn(&format!(
            "pretrimming {}; final error z = {:.4} m, phi = {:.4} deg, theta = {:.4} deg",
            status.text(),
            e.x,
            e.y.to_degrees(),
            e.z.to_degrees()
        ));
    }
    if let Some(plot) = &args.plot {
        let figure = pretrim_figure(vessel, &pumps, &scenario, &run, summary.settling_time);
        write_svg(plot, &figure).map_err(|e| anyhow::anyhow!("--plot {e}"))?;
    }
    let output = PretrimOutput::new(vessel, &pumps, &run, &summary, status);
    emit_output(&output, &args.output)?;
    Ok(if status.failed() {
        Outcome::CheckFailed
    } else {
        Outcome::Done
    })
}
