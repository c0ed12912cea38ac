//! `hydro rao`: motion RAOs in regular waves from the run's excitation.

use super::{Outcome, OutputArgs, emit_output, load, note_line};
use anyhow::Context;
use clap::Args;
use hydro::output::plot::write_svg;
use hydro::output::results::rao::RaoOutput;
use hydro::physics::waves::{RaoRequest, rao_study};
use std::path::PathBuf;

#[derive(Args)]
pub struct RaoArgs {
    /// Vessel file (.toml or .json) whose hydrodynamic data hold the wave
    /// excitation (WAMIT .3 beside the run)
    pub vessel: PathBuf,
    /// Headings (deg), the direction the waves travel from the bow towards
    /// starboard (0 following, 90 to starboard, 180 head seas), comma-separated;
    /// default: every heading of the data
    #[arg(long, value_delimiter = ',', value_parser = super::values::heading, allow_hyphen_values = true)]
    pub heading: Option<Vec<f64>>,
    /// Frequencies ω (rad/s) as START:STEP:END or W1,W2,…, within the
    /// data's: the excitation interpolated there (linear in Re and Im), A
    /// and B as everywhere [default: the data's own]
    #[arg(long, value_parser = super::values::frequencies(hydro::physics::waves::RAO_FREQUENCIES))]
    pub omegas: Option<super::values::Range>,
    /// Also the motion of the point [NAME=]X,Y,Z (m, BODY axes from CO: x
    /// forward, y starboard, z down; unnamed: p1, p2, …): a crane tip, the
    /// bridge; repeat for several
    #[arg(long, value_parser = super::values::point_arg, allow_hyphen_values = true)]
    pub point: Vec<super::values::PointArg>,
    /// Also draw amplitude and phase against the period into this SVG file
    /// (at most 6 headings: choose them with --heading)
    #[arg(long)]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

pub fn run(args: RaoArgs) -> anyhow::Result<Outcome> {
    super::check_svg_name(args.plot.as_deref())?;
    anyhow::ensure!(
        args.plot.is_none() || args.heading.as_ref().is_some_and(|h| h.len() <= 6),
        "--plot draws at most 6 headings: choose them with --heading"
    );
    let named = super::values::named_points(&args.point).map_err(anyhow::Error::msg)?;
    if let Some(h) = &args.heading {
        let most = hydro::physics::waves::RAO_HEADINGS.most;
        anyhow::ensure!(
            h.len() <= most,
            "--heading: {} headings: expected at most {most} (a degree apart round the circle)",
            h.len()
        );
    }
    let loaded = load(&args.vessel)?;
    let path = loaded.path.display().to_string();
    let problem = super::periods::problem(&loaded, "the RAOs need them, with the wave excitation")?;
    let excitation = loaded.excitation()?;
    let study = rao_study(&RaoRequest {
        problem: &problem,
        excitation: &excitation,
        headings: args.heading.as_deref(),
        omegas: args.omegas.as_ref().map(|r| r.0.as_slice()),
    })
    .with_context(|| path.clone())?;
    super::notify_named(&path, &study.notices);
    if !study.interpolated.is_empty() {
        note_line(&format!(
            "{path}: heading {} between the data's: the excitation interpolated there (linear in its real and imaginary parts)",
            super::values::degrees_list(&study.interpolated)
        ));
    }
    if study.mirrored {
        note_line(&format!(
            "{path}: the hull is symmetric about its centreline: the data's headings are completed by their mirror images"
        ));
    }
    let output = RaoOutput::new(
        &loaded.vessel.name,
        &study.raos,
        study.mirrored,
        &named
            .iter()
            .map(|p| (p.name.as_str(), p.at))
            .collect::<Vec<_>>(),
    );
    if let Some(plot) = &args.plot {
        write_svg(plot, &output.figure()).map_err(|e| anyhow::anyhow!("--plot {e}"))?;
    }
    emit_output(&output, &args.output)?;
    Ok(Outcome::Done)
}
