//! `hydro motions`: a vessel's motions in a long-crested irregular sea.

use super::spectrum::{SeaArgs, spectrum};
use super::{Outcome, OutputArgs, emit_output, load, notify, notify_named};
use anyhow::Context;
use clap::Args;
use hydro::output::plot::write_svg;
use hydro::output::results::motions::MotionsOutput;
use hydro::physics::waves::heading_notices;
use hydro::physics::waves::statistics::{MotionsRequest, motions};
use std::path::PathBuf;

#[derive(Args)]
pub struct MotionsArgs {
    /// Vessel file whose hydrodynamic data hold the wave excitation
    pub vessel: PathBuf,
    #[command(flatten)]
    pub sea: SeaArgs,
    /// Heading (deg): the direction the waves travel, from the bow towards
    /// starboard (0 following, 180 head seas)
    #[arg(long, value_parser = super::values::heading, allow_hyphen_values = true)]
    pub heading: f64,
    /// A short-crested sea: the waves' directions spread about the heading
    /// by cos-2s with this exponent s (D(θ) ∝ cos^2s(θ/2); 1–2 a wind sea,
    /// 15–75 swell); needs the excitation round the circle of headings
    #[arg(long, value_parser = super::values::spreading)]
    pub spreading: Option<f64>,
    /// Duration of the sea state for the most probable maximum: seconds, or
    /// with a unit (3h, 20min)
    #[arg(long, default_value = "3h", value_parser = super::values::duration)]
    pub duration: f64,
    /// A point [NAME=]X,Y,Z (m, BODY axes from CO: x forward, y to
    /// starboard, z down; unnamed: p1, p2, …) whose displacement, velocity
    /// and acceleration along x, y, z are given too (a crane tip, the
    /// bridge); repeat for more
    #[arg(long, value_parser = super::values::point_arg, allow_hyphen_values = true)]
    pub point: Vec<super::values::PointArg>,
    /// Also draw the wave and response spectra into this SVG file
    #[arg(long)]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

pub fn run(args: MotionsArgs) -> anyhow::Result<Outcome> {
    super::check_svg_name(args.plot.as_deref())?;
    let named = super::values::named_points(&args.point).map_err(anyhow::Error::msg)?;
    let (sea, description) = spectrum(&args.sea)?;
    let loaded = load(&args.vessel)?;
    let path = loaded.path.display().to_string();
    let problem = super::periods::problem(
        &loaded,
        "the motions need them, with the wave excitation, for the RAOs",
    )?;
    let excitation = loaded.excitation()?;
    let points: Vec<_> = named.iter().map(|p| p.at).collect();
    let result = motions(&MotionsRequest {
        problem: &problem,
        excitation: &excitation,
        heading: args.heading,
        spectrum: sea,
        g: args.sea.g,
        duration: args.duration,
        points: &points,
        spreading: args.spreading,
    })
    .with_context(|| path.clone())?;
    notify_named(
        &path,
        &heading_notices(result.mirrored, result.interpolated),
    );
    notify(&result.notices);
    let names: Vec<&str> = named.iter().map(|p| p.name.as_str()).collect();
    let output = MotionsOutput::new(
        &loaded.vessel.name,
        &description,
        args.heading.to_degrees(),
        args.spreading,
        args.duration,
        &result,
    )
    .with_points(&names, &points, &result.points);
    if let Some(plot) = &args.plot {
        write_svg(plot, &output.figure()).map_err(|e| anyhow::anyhow!("--plot {e}"))?;
    }
    emit_output(&output, &args.output)?;
    Ok(Outcome::Done)
}
