//! `hydro response`: forced response of one DOF of a damped oscillator.

use super::values::Range;
use super::{Outcome, OutputArgs, emit_output, load, note_line};
use anyhow::Context;
use clap::{Args, ValueEnum};
use hydro::output::number_text;
use hydro::output::plot::write_svg;
use hydro::output::results::response::ResponseOutput;
use hydro::physics::motion::periods::{
    OSCILLATING_DOFS, RESPONSE_POINTS, decoupled_mode, forced_response_curve,
    response_damping_ratio,
};
use std::path::PathBuf;

#[derive(Clone, Copy, ValueEnum)]
pub enum Dof {
    Heave,
    Roll,
    Pitch,
}

#[derive(Args)]
pub struct ResponseArgs {
    /// Vessel file (.toml or .json) with a [hydrodynamics] section
    pub vessel: PathBuf,
    /// The degree of freedom
    #[arg(long, value_enum)]
    pub dof: Dof,
    /// Damping ratio ζ (default: the one computed at ω₀ from the vessel's damping)
    #[arg(long, value_parser = super::values::damping_ratio)]
    pub zeta: Option<f64>,
    /// Frequency ratios r = ω/ω₀ as START:STEP:END [default: 0:0.05:3, without
    /// r = 1 when the DOF is undamped]
    #[arg(long, allow_hyphen_values = true, value_parser = super::values::range(RESPONSE_POINTS))]
    pub ratios: Option<Range>,
    /// Starting frequency for ω₀, rad/s
    #[arg(long, default_value_t = 0.5, value_parser = super::values::frequency)]
    pub start: f64,
    /// Also draw the amplitude ratio and phase against r into this SVG file
    #[arg(long)]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

pub fn run(args: ResponseArgs) -> anyhow::Result<Outcome> {
    super::check_svg_name(args.plot.as_deref())?;
    anyhow::ensure!(
        args.ratios
            .as_ref()
            .is_none_or(|r| r.0.iter().all(|r| *r >= 0.0)),
        "--ratios: frequency ratios must be ≥ 0"
    );
    let loaded = load(&args.vessel)?;
    let problem =
        super::periods::problem(&loaded, "the response needs them for the natural frequency")?;
    let (_, point) = super::periods::decoupled_point(&problem, None)?;
    let which = args.dof as usize;
    let mode = decoupled_mode(
        &problem.about_point(&point),
        OSCILLATING_DOFS[which],
        args.start,
    )
    .with_context(|| format!("{}", args.vessel.display()))?;
    let (zeta, rounded) = response_damping_ratio(mode.damping_ratio, args.zeta)
        .map_err(|e| anyhow::anyhow!("{}: {e}; give --zeta", loaded.path.display()))?;
    if let Some(z) = rounded {
        note_line(&format!(
            "ζ = {} from the data's damping at ω₀ is round-off of zero; taking ζ = 0 (give --zeta to choose)",
            number_text(z)
        ));
    }
    let name = ["heave", "roll", "pitch"][which];
    let ratios: Vec<f64> = match &args.ratios {
        Some(given) => given.0.clone(),
        // The default: 0 to 3 by 0.05, without the undamped resonance.
        None => (0..=60)
            .map(|k| k as f64 * 0.05)
            .filter(|r| zeta > 0.0 || (r - 1.0).abs() > 1e-9)
            .collect(),
    };
    if args.ratios.is_none() && zeta == 0.0 {
        note_line(&format!(
            "{name} is undamped at ω₀ (ζ = 0: the vessel's data have no damping there): r = 1, where the amplitude is unbounded, is left out; give --zeta to damp it"
        ));
    }
    let curve = forced_response_curve(mode.omega, zeta, &ratios).map_err(|e| {
        anyhow::anyhow!(
            "{}: {e}; give --zeta > 0 or ratios without 1",
            loaded.path.display()
        )
    })?;
    let output = ResponseOutput::new(
        &loaded.vessel.name,
        name,
        (mode.omega, mode.period),
        zeta,
        &curve,
    );
    if let Some(plot) = &args.plot {
        write_svg(plot, &output.figure()).map_err(|e| anyhow::anyhow!("--plot {e}"))?;
    }
    emit_output(&output, &args.output)?;
    Ok(Outcome::Done)
}
