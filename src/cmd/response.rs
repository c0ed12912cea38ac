//! `hydro response`: forced response of one DOF of a damped oscillator.

use super::{Outcome, OutputArgs, emit, load, parse_range};
use anyhow::Context;
use clap::{Args, ValueEnum};
use hydro::output::plot::{Figure, write_svg};
use hydro::output::{Report, Table, number_text};
use hydro::physics::periods::RESPONSE_POINTS;
use hydro::physics::periods::{OSCILLATING_DOFS, decoupled_mode, forced_response};
use serde_json::json;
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
    /// Frequency ratios r = ω/ω₀ as START:STEP:END
    #[arg(long, default_value = "0:0.05:3", allow_hyphen_values = true)]
    pub ratios: String,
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
    let ratios = parse_range("--ratios", &args.ratios, RESPONSE_POINTS)?;
    anyhow::ensure!(
        ratios.iter().all(|r| *r >= 0.0),
        "--ratios: frequency ratios must be ≥ 0"
    );
    let loaded = load(&args.vessel)?;
    let problem = super::periods::problem(&loaded)?;
    let (_, point) = super::periods::decoupled_point(&problem, None)?;
    let which = args.dof as usize;
    let mode = decoupled_mode(
        &problem.about_point(&point),
        OSCILLATING_DOFS[which],
        args.start,
    )
    .with_context(|| format!("{}", args.vessel.display()))?;
    let zeta = match args.zeta {
        Some(z) => z,
        // A potential damping that vanishes (a sphere's roll about its centre)
        // comes out of the data as ±1e-8: round-off, taken as 0.
        None if mode.damping_ratio < 0.0 && mode.damping_ratio > -1e-6 => {
            super::note_line(&format!(
                "ζ = {} from the data's damping at ω₀ is round-off of zero; taking ζ = 0 (give --zeta to choose)",
                number_text(mode.damping_ratio)
            ));
            0.0
        }
        None => {
            anyhow::ensure!(
                mode.damping_ratio >= 0.0,
                "{}: the data's damping at ω₀ gives ζ = {} < 0 (negative damping); give --zeta",
                loaded.path.display(),
                number_text(mode.damping_ratio)
            );
            mode.damping_ratio
        }
    };
    anyhow::ensure!(
        zeta.is_finite() && zeta >= 0.0,
        "--zeta: expected a damping ratio ≥ 0, got {zeta}"
    );
    let name = ["heave", "roll", "pitch"][which];
    let mut table = Table::new(
        format!(
            "{} — forced {name}: omega_0 = {} rad/s (T = {} s), zeta = {}",
            loaded.vessel.name,
            number_text(mode.omega),
            number_text(mode.period),
            number_text(zeta)
        ),
        &["r", "omega_rad_s", "amplitude_ratio", "phase_deg"],
    );
    for r in ratios {
        let (amplitude, phase) = forced_response(r, zeta);
        anyhow::ensure!(
            amplitude.is_finite(),
            "{}: undamped (ζ = 0) resonance at r = {r}: the amplitude is unbounded; give --zeta > 0 or ratios without 1",
            loaded.path.display()
        );
        table.push(vec![
            r.into(),
            (r * mode.omega).into(),
            amplitude.into(),
            phase.to_degrees().into(),
        ]);
    }
    let json = json!({"vessel": loaded.vessel.name, "dof": name, "omega_0_rad_s": mode.omega, "T_0_s": mode.period, "zeta": zeta, "rows": table.rows_json()});
    if let Some(plot) = &args.plot {
        let figure = Figure::of_table(
            &table.title,
            &table,
            ("r", "frequency ratio r = ω/ω₀"),
            &[
                (
                    "amplitude ratio (1)",
                    &[("amplitude_ratio", "amplitude ratio")],
                ),
                ("phase (°)", &[("phase_deg", "phase lag")]),
            ],
        );
        write_svg(plot, &figure).map_err(|e| anyhow::anyhow!("--plot {e}"))?;
    }
    emit(&Report::new(vec![table], json), &args.output)?;
    Ok(Outcome::Done)
}
