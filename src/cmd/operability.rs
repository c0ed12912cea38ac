//! `hydro operability`: per heading, the share of a scatter diagram in
//! which every motion limit holds.

use super::values::{LimitText, PointArg, Range};
use super::{Outcome, OutputArgs, emit_output, load, notify_named};
use anyhow::Context;
use clap::{Args, ValueEnum};
use hydro::input::scatter::{PeriodKind, parse_scatter, read_scatter};
use hydro::output::polar_plot::write_polar_svg;
use hydro::output::results::operability::OperabilityOutput;
use hydro::physics::waves::operability::{Family, OperabilityRequest, SeaStateCell, operability};
use hydro::physics::waves::spectrum::Period;
use std::path::PathBuf;

#[derive(Clone, Copy, ValueEnum)]
pub enum ScatterFamily {
    /// JONSWAP by Hs and Tp (γ DNV's from Tp/√Hs unless --gamma)
    Jonswap,
    /// Modified Pierson–Moskowitz by Hs and Tp or Tz
    ModifiedPm,
    /// Torsethaugen's two-peaked wind sea and swell by Hs and Tp
    Torsethaugen,
}

#[derive(Args)]
pub struct OperabilityArgs {
    /// Vessel file whose hydrodynamic data hold the wave excitation
    pub vessel: PathBuf,
    /// The scatter diagram: a CSV of Hs rows by Tp (or Tz) columns (docs/operability.md)
    #[arg(long)]
    pub scatter: PathBuf,
    /// A limit QUANTITY=VALUE UNIT[:rms|:significant|:mpm], significant by
    /// default: a DOF (roll=6deg, heave=1.5m) or a point's displacement,
    /// velocity or acceleration (bridge.az=0.15g:rms, crane.z=2m); repeat
    #[arg(long, required = true, value_parser = super::values::limit)]
    pub limit: Vec<LimitText>,
    /// A point [NAME=]X,Y,Z (m, BODY axes from CO; unnamed: p1, p2, …) the
    /// limits may name; repeat
    #[arg(long, value_parser = super::values::point_arg, allow_hyphen_values = true)]
    pub point: Vec<PointArg>,
    /// Headings START:STEP:END in degrees (the direction the waves travel,
    /// from the bow towards starboard; 180 head seas) [default: the data's,
    /// a symmetric hull's completed by their mirror images]
    #[arg(long, value_parser = super::values::heading_range)]
    pub headings: Option<Range>,
    /// The spectrum of the diagram's sea states
    #[arg(long = "type", value_enum, default_value = "jonswap")]
    pub family: ScatterFamily,
    /// JONSWAP peak enhancement γ, 1–20 (default: DNV's from Tp/√Hs)
    #[arg(long, value_parser = super::values::peak_enhancement)]
    pub gamma: Option<f64>,
    /// Duration of a sea state for most probable maxima: seconds, or 3h, 20min
    #[arg(long, default_value = "3h", value_parser = super::values::duration)]
    pub duration: f64,
    /// Also draw the operability polar into this SVG file
    #[arg(long)]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

pub fn run(args: OperabilityArgs) -> anyhow::Result<Outcome> {
    super::check_svg_name(args.plot.as_deref())?;
    let named = super::values::named_points(&args.point).map_err(anyhow::Error::msg)?;
    let limits = super::values::resolve_limits(&args.limit, &named).map_err(anyhow::Error::msg)?;
    let (scatter, scatter_name) = match super::stdin_table(&args.scatter)? {
        Some((name, text)) => (parse_scatter(&name, &text)?, name.display().to_string()),
        None => (
            read_scatter(&args.scatter)?,
            args.scatter.display().to_string(),
        ),
    };
    let family = match args.family {
        ScatterFamily::Jonswap => Family::Jonswap { gamma: args.gamma },
        ScatterFamily::ModifiedPm => Family::ModifiedPm,
        ScatterFamily::Torsethaugen => Family::Torsethaugen,
    };
    let seas = scatter
        .cells()
        .into_iter()
        .map(|(hs, t, probability)| {
            let period = match scatter.kind {
                PeriodKind::Peak => Period::Modal(t),
                PeriodKind::ZeroCrossing => Period::ZeroCrossing(t),
            };
            Ok(SeaStateCell {
                spectrum: family.spectrum(hs, period)?,
                probability,
            })
        })
        .collect::<Result<Vec<_>, hydro::physics::PhysicsError>>()
        .with_context(|| format!("{scatter_name}: a Tz diagram takes --type modified-pm"))?;
    let loaded = load(&args.vessel)?;
    let path = loaded.path.display().to_string();
    let problem = super::periods::problem(
        &loaded,
        "operability needs them, with the wave excitation, for the RAOs",
    )?;
    let excitation = loaded.excitation()?;
    let points: Vec<_> = named.iter().map(|p| p.at).collect();
    let study = operability(&OperabilityRequest {
        problem: &problem,
        excitation: &excitation,
        headings: args.headings.as_ref().map(|h| h.0.as_slice()),
        points: &points,
        limits: &limits,
        seas: &seas,
        g: loaded.vessel.environment.g,
        duration: args.duration,
    })
    .with_context(|| path.clone())?;
    notify_named(&path, &study.notices);
    let family_text = hydro::output::results::operability::describe_family(family);
    let output = OperabilityOutput::new(
        &loaded.vessel.name,
        &scatter_name,
        &family_text,
        args.duration,
        &limits,
        &study,
    );
    if let Some(plot) = &args.plot {
        let written: Vec<String> = args.limit.iter().map(|l| l.written.clone()).collect();
        write_polar_svg(plot, &output.figure(&written))
            .map_err(|e| anyhow::anyhow!("--plot {e}"))?;
    }
    emit_output(&output, &args.output)?;
    Ok(Outcome::Done)
}
