//! Argument parsing and dispatch; one file per subcommand.

mod cross_curves;
mod example;
mod export;
mod gm;
mod hull;
mod periods;
mod pretrim;
mod response;
mod restoring;
mod stability;
mod trim;

use anyhow::Context;
use clap::{Args, Parser, Subcommand};
use hydro::input::vessel_file::{LoadedVessel, load_vessel};
use hydro::output::{Format, Report, exporter};
use std::path::Path;
use std::process::ExitCode;

const EXIT_HELP: &str = "\
Exit status:
  0  done
  1  a requested check failed (a stability criterion; a trim or pretrim setpoint not reached)
  2  bad usage or bad input (the message names the file, the field or line)

Units: SI (m, kg, N, s); angles on the command line are in degrees.";

/// Hydrostatics of marine craft after Fossen, Guidance and Control of Vehicles, Ch. 4.
#[derive(Parser)]
#[command(name = "hydro", version, about, after_help = EXIT_HELP)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Linear restoring matrix G and, at an attitude, the nonlinear g(η)
    #[command(after_help = EXIT_HELP, allow_negative_numbers = true)]
    Restoring(restoring::RestoringArgs),
    /// Metacentric heights, free-surface and suspended-load corrections, criteria
    #[command(after_help = EXIT_HELP, allow_negative_numbers = true)]
    Gm(gm::GmArgs),
    /// Natural periods in heave, roll and pitch, decoupled and coupled
    #[command(after_help = EXIT_HELP, allow_negative_numbers = true)]
    Periods(periods::PeriodsArgs),
    /// Amplitude ratio and phase of a forced, damped DOF against ω/ω₀
    #[command(after_help = EXIT_HELP, allow_negative_numbers = true)]
    Response(response::ResponseArgs),
    /// Ballast volumes for a desired heave, roll and pitch (Example 4.3 by default)
    #[command(after_help = EXIT_HELP, allow_negative_numbers = true)]
    Trim(trim::TrimArgs),
    /// Simulated automatic pretrimming with pumps under PID feedback
    #[command(after_help = EXIT_HELP, allow_negative_numbers = true)]
    Pretrim(pretrim::PretrimArgs),
    /// Hydrostatics from a hull mesh (.gdf, .stl): one position, a table over drafts, or the equilibrium
    #[command(after_help = EXIT_HELP, allow_negative_numbers = true)]
    Hull(hull::HullArgs),
    /// Large-angle stability of a loading condition: GZ at free trim, IMO IS Code criteria
    #[command(after_help = EXIT_HELP, allow_negative_numbers = true)]
    Stability(stability::StabilityArgs),
    /// KN cross curves of a closed hull mesh over a list of displacements
    #[command(after_help = EXIT_HELP, allow_negative_numbers = true)]
    CrossCurves(cross_curves::CrossCurvesArgs),
    /// Write a vessel's restoring matrix, mass and added mass as WAMIT files (.hst, .frc, .1)
    #[command(after_help = EXIT_HELP, allow_negative_numbers = true)]
    Export(export::ExportArgs),
    /// Print a complete example vessel file (or list them)
    #[command(after_help = EXIT_HELP, allow_negative_numbers = true)]
    Example(example::ExampleArgs),
}

/// The output format, common to every subcommand.
#[derive(Args, Debug, Clone)]
pub struct OutputArgs {
    /// Output format
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// How a subcommand ended when it did not fail.
pub enum Outcome {
    Done,
    /// A requested check failed: exit status 1.
    CheckFailed,
}

pub fn run() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Restoring(a) => restoring::run(a),
        Command::Gm(a) => gm::run(a),
        Command::Periods(a) => periods::run(a),
        Command::Response(a) => response::run(a),
        Command::Trim(a) => trim::run(a),
        Command::Pretrim(a) => pretrim::run(a),
        Command::Hull(a) => hull::run(a),
        Command::Stability(a) => stability::run(a),
        Command::CrossCurves(a) => cross_curves::run(a),
        Command::Export(a) => export::run(a),
        Command::Example(a) => example::run(a),
    };
    match result {
        Ok(Outcome::Done) => ExitCode::SUCCESS,
        Ok(Outcome::CheckFailed) => ExitCode::from(1),
        Err(e) => {
            let message: String = format!("{e:#}")
                .split_whitespace()
                .collect::<Vec<_>>()
                .join(" ");
            eprintln!("hydro: error: {message}");
            ExitCode::from(2)
        }
    }
}

/// Reads a vessel file and shows its notes on stderr.
pub fn load(path: &Path) -> anyhow::Result<LoadedVessel> {
    let loaded = load_vessel(path)?;
    for note in &loaded.notes {
        note_line(note);
    }
    Ok(loaded)
}

pub fn note_line(text: &str) {
    eprintln!("hydro: note: {text}");
}

pub fn warn(text: &str) {
    eprintln!("hydro: warning: {text}");
}

/// Writes a report to stdout in the chosen format, refusing non-finite numbers.
pub fn emit(report: &Report, output: &OutputArgs) -> anyhow::Result<()> {
    if let Some(place) = report.first_non_finite() {
        anyhow::bail!(
            "the result is not a finite number ({place}); check the input for extreme values"
        );
    }
    let stdout = std::io::stdout();
    let mut lock = stdout.lock();
    let written = exporter(output.format)
        .write(report, &mut lock)
        .and_then(|()| std::io::Write::flush(&mut lock));
    quiet_on_closed_pipe(written)
}

/// Writes text to stdout.
pub fn print_text(text: &str) -> anyhow::Result<()> {
    let stdout = std::io::stdout();
    let mut lock = stdout.lock();
    let written = std::io::Write::write_all(&mut lock, text.as_bytes())
        .and_then(|()| std::io::Write::flush(&mut lock));
    quiet_on_closed_pipe(written)
}

/// A reader that closed the pipe (`| head`) has all it wanted: that ends the
/// run quietly and successfully, as ripgrep does.
fn quiet_on_closed_pipe(written: std::io::Result<()>) -> anyhow::Result<()> {
    match written {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => other.context("writing the report"),
    }
}

/// `--plot` takes an SVG file name and nothing else.
pub fn check_svg_name(plot: Option<&Path>) -> anyhow::Result<()> {
    if let Some(plot) = plot {
        anyhow::ensure!(
            plot.extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("svg")),
            "--plot {}: expected a file name ending in .svg (the only plot format)",
            plot.display()
        );
    }
    Ok(())
}

/// Degrees from the command line to radians, refusing non-finite input.
pub fn radians(name: &str, degrees: f64) -> anyhow::Result<f64> {
    anyhow::ensure!(
        degrees.is_finite(),
        "--{name}: expected a finite angle in degrees, got {degrees}"
    );
    Ok(degrees.to_radians())
}

/// A range START:STEP:END (inclusive, STEP > 0).
pub fn parse_range(name: &str, text: &str) -> anyhow::Result<Vec<f64>> {
    let parts: Vec<f64> = text
        .split(':')
        .map(|p| p.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| anyhow::anyhow!("{name}: expected START:STEP:END numbers, got '{text}'"))?;
    let [start, step, end] = parts[..] else {
        anyhow::bail!("{name}: expected START:STEP:END, got '{text}'")
    };
    anyhow::ensure!(
        start.is_finite() && end.is_finite() && step.is_finite() && step > 0.0 && end >= start,
        "{name}: expected START ≤ END and STEP > 0, got '{text}'"
    );
    let n = ((end - start) / step + 1e-9).floor() as usize;
    anyhow::ensure!(
        n <= 100_000,
        "{name}: {n} steps is too many (at most 100000)"
    );
    Ok((0..=n).map(|k| start + step * k as f64).collect())
}
