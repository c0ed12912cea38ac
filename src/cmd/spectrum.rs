//! `hydro spectrum`: a wave spectrum, its moments and the sea state they give.

use super::values::Range;
use super::{Outcome, OutputArgs, emit_output, notify};
use clap::{Args, ValueEnum};
use hydro::output::plot::write_svg;
use hydro::output::results::spectrum::{SpectrumOutput, describe};
use hydro::physics::waves::spectrum::{Period, SPECTRUM_POINTS, Spectrum, default_grid, sea_state};
use std::path::PathBuf;

#[derive(Clone, Copy, ValueEnum)]
pub enum Family {
    /// S = A ω⁻⁵ exp(−B ω⁻⁴): --a, --b
    TwoParameter,
    /// Pierson–Moskowitz by the wind speed at 19.5 m: --wind
    Pm,
    /// Modified Pierson–Moskowitz (ITTC, Bretschneider): --hs and one of --tp, --t1, --tz
    ModifiedPm,
    /// JONSWAP (DNV normalisation): --hs, --tp [--gamma]
    Jonswap,
    /// JONSWAP by the wind speed at 10 m and the fetch: --wind, --fetch
    JonswapFetch,
    /// Torsethaugen's two-peaked wind sea and swell: --hs, --tp
    Torsethaugen,
}

/// A sea state's spectrum and its parameters (also `hydro motions`').
#[derive(Args)]
pub struct SeaArgs {
    /// The spectrum family
    #[arg(long = "type", value_enum)]
    pub family: Family,
    /// Significant wave height Hs (m)
    #[arg(long, value_parser = super::values::wave_height)]
    pub hs: Option<f64>,
    /// Peak (modal) period Tp = T0 (s)
    #[arg(long, value_parser = super::values::wave_period)]
    pub tp: Option<f64>,
    /// Mean period T1 = 2π m0/m1 (s), modified PM only
    #[arg(long, value_parser = super::values::wave_period)]
    pub t1: Option<f64>,
    /// Mean zero up-crossing period Tz (s), modified PM only
    #[arg(long, value_parser = super::values::wave_period)]
    pub tz: Option<f64>,
    /// JONSWAP peak enhancement γ, 1–20 (default: DNV's from Tp/√Hs)
    #[arg(long, value_parser = super::values::peak_enhancement)]
    pub gamma: Option<f64>,
    /// Wind speed (m/s): at 19.5 m for pm, at 10 m for jonswap-fetch
    #[arg(long, value_parser = super::values::wind_speed)]
    pub wind: Option<f64>,
    /// Fetch (m), jonswap-fetch only
    #[arg(long, value_parser = super::values::fetch)]
    pub fetch: Option<f64>,
    /// A and B of the two-parameter form (m²/s⁴, 1/s⁴)
    #[arg(long, value_parser = super::values::positive)]
    pub a: Option<f64>,
    #[arg(long, value_parser = super::values::positive)]
    pub b: Option<f64>,
    /// g (m/s²)
    #[arg(long, default_value_t = 9.81, value_parser = super::values::gravity)]
    pub g: f64,
}

#[derive(Args)]
pub struct SpectrumArgs {
    #[command(flatten)]
    pub sea: SeaArgs,
    /// Wave frequencies ω (rad/s) as START:STEP:END or W1,W2,…; default: a
    /// uniform grid of round steps that holds all but 1e-4 of the
    /// spectrum's m0
    #[arg(long, value_parser = super::values::frequencies(SPECTRUM_POINTS))]
    pub omegas: Option<Range>,
    /// Also draw S(ω) into this SVG file
    #[arg(long)]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The value of `--name`, which the family needs.
fn needed(value: Option<f64>, name: &str, family: &str) -> anyhow::Result<f64> {
    value.ok_or_else(|| anyhow::anyhow!("--type {family} needs --{name}"))
}

/// The spectrum the arguments name, and its description ([`describe`]).
pub fn spectrum(args: &SeaArgs) -> anyhow::Result<(Spectrum, String)> {
    let spectrum = match args.family {
        Family::TwoParameter => Spectrum::TwoParameter {
            a: needed(args.a, "a", "two-parameter")?,
            b: needed(args.b, "b", "two-parameter")?,
        },
        Family::Pm => Spectrum::PiersonMoskowitz {
            wind_speed: needed(args.wind, "wind", "pm")?,
        },
        Family::ModifiedPm => {
            let hs = needed(args.hs, "hs", "modified-pm")?;
            let period = match (args.tp, args.t1, args.tz) {
                (Some(t), None, None) => Period::Modal(t),
                (None, Some(t), None) => Period::Mean(t),
                (None, None, Some(t)) => Period::ZeroCrossing(t),
                _ => anyhow::bail!("--type modified-pm needs one of --tp, --t1 and --tz"),
            };
            Spectrum::ModifiedPm { hs, period }
        }
        Family::Jonswap => Spectrum::Jonswap {
            hs: needed(args.hs, "hs", "jonswap")?,
            tp: needed(args.tp, "tp", "jonswap")?,
            gamma: args.gamma,
        },
        Family::JonswapFetch => Spectrum::JonswapFetch {
            wind_speed: needed(args.wind, "wind", "jonswap-fetch")?,
            fetch: needed(args.fetch, "fetch", "jonswap-fetch")?,
        },
        Family::Torsethaugen => Spectrum::Torsethaugen {
            hs: needed(args.hs, "hs", "torsethaugen")?,
            tp: needed(args.tp, "tp", "torsethaugen")?,
        },
    };
    Ok((spectrum, describe(&spectrum)))
}

pub fn run(args: SpectrumArgs) -> anyhow::Result<Outcome> {
    super::check_svg_name(args.plot.as_deref())?;
    let (spectrum, description) = spectrum(&args.sea)?;
    let omegas = match &args.omegas {
        Some(given) => given.0.clone(),
        None => default_grid(&spectrum, args.sea.g),
    };
    let sea = sea_state(&spectrum, &omegas, args.sea.g)?;
    notify(&sea.notices);
    let output = SpectrumOutput::new(&description, &sea);
    if let Some(plot) = &args.plot {
        write_svg(plot, &output.figure()).map_err(|e| anyhow::anyhow!("--plot {e}"))?;
    }
    emit_output(&output, &args.output)?;
    Ok(Outcome::Done)
}
