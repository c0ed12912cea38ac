//! Argument parsing and dispatch; one file per subcommand.

mod bem;
mod cross_curves;
mod damage;
mod example;
mod export;
mod gm;
mod hull;
mod loading;
mod memory;
mod motions;
mod operability;
mod periods;
mod pretrim;
mod rao;
mod reporting;
mod response;
mod restoring;
mod schema;
mod simulate;
mod spectrum;
mod stability;
mod strength;
mod tanks;
mod trim;
mod values;

pub use loading::{
    document_argument, load, load_condition_arg, load_criteria_arg, load_document,
    load_strength_arg, stdin_table,
};
pub use reporting::{
    check_svg_name, emit_output, is_quiet, note_line, notify, notify_named, print_text, warn,
};
pub(crate) use values::mass_in_kg;
pub use values::{
    cut, mass_value, parse_mass, quaternion_rotation, radians, rotation_matrix_option,
};

use anyhow::Context;
use clap::{Args, Parser, Subcommand};
use hydro::output::Format;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// The end of every `--help`: exit status and units.
macro_rules! exit_help {
    () => {
        "Exit status:
  0  done
  1  a requested check failed (a stability criterion; a trim or pretrim setpoint not reached)
  2  bad usage or bad input (the message names the file, the field or line)

Units: SI (m, kg, N, s); angles on the command line are in degrees.
A file argument of `-` reads standard input."
    };
}

/// A subcommand's `--help` ending: worked examples (run from the repository
/// root; `tests/cli.rs` runs each), then [`exit_help`].
macro_rules! examples {
    ($($example:literal),+ $(,)?) => {
        concat!("Examples:\n", $("  ", $example, "\n",)+ "\n", exit_help!())
    };
}

const EXIT_HELP: &str = exit_help!();

/// `hydro --version`: the version, and the commit and date it was built
/// from (build.rs), as `cargo --version` says them.
const VERSION: &str = concat!(
    env!("CARGO_PKG_VERSION"),
    " (",
    env!("HYDRO_BUILD_COMMIT"),
    " ",
    env!("HYDRO_BUILD_DATE"),
    ")"
);

/// Hydrostatics of marine craft after Fossen, Guidance and Control of Vehicles, Ch. 4.
#[derive(Parser)]
#[command(name = "hydro", version = VERSION, about, after_help = EXIT_HELP)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Say nothing on stderr but errors (no notes, no warnings)
    #[arg(short, long, global = true)]
    quiet: bool,
    /// Format of the vessel, condition, scenario or criteria file (any path,
    /// or `-` for standard input); default: its extension, else JSON if it
    /// starts with `{`, else TOML
    #[arg(long, global = true, value_enum, value_name = "FORMAT")]
    input_format: Option<InputFormat>,
}

/// The format of a document read from standard input.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum InputFormat {
    Toml,
    Json,
}

static QUIET: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);
static INPUT_FORMAT: std::sync::OnceLock<Option<InputFormat>> = std::sync::OnceLock::new();

#[derive(Subcommand)]
enum Command {
    /// Linear restoring matrix G and, at an attitude, the nonlinear g(η)
    #[command(after_help = examples!("hydro restoring vessels/tanker.toml", "hydro restoring vessels/ship.toml --about cf", "hydro restoring vessels/box-barge.toml --z 0.2 --phi 5 --format json"), allow_negative_numbers = true)]
    Restoring(restoring::RestoringArgs),
    /// Metacentric heights, free-surface and suspended-load corrections, criteria
    #[command(after_help = examples!("hydro gm vessels/box-barge.toml", "hydro gm vessels/ship.toml --gmt-min 1.0 --format csv", "cat vessels/asymmetric.toml | hydro gm -"), allow_negative_numbers = true)]
    Gm(gm::GmArgs),
    /// Natural periods in heave, roll and pitch, decoupled and coupled
    #[command(after_help = examples!("hydro periods vessels/tanker.toml", "hydro periods vessels/semisub.toml --sweep gm_t=1:1:8", "hydro periods vessels/barge-drafts.toml --sweep draft=2:0.25:4"), allow_negative_numbers = true)]
    Periods(periods::PeriodsArgs),
    /// Motion in time: free decay, a harmonic force or an irregular sea, with the restoring of the hull mesh or of §2/§3, A and B at one ω or by the Cummins equation
    #[command(after_help = examples!("hydro simulate vessels/box-barge.toml --phi 20", "hydro simulate vessels/tanker.toml --z 1 --restoring linear --format csv", "hydro simulate vessels/tanker.toml --z 1 --cummins"), allow_negative_numbers = true)]
    Simulate(simulate::SimulateArgs),
    /// Amplitude ratio and phase of a forced, damped DOF against ω/ω₀
    #[command(after_help = examples!("hydro response vessels/tanker.toml --dof roll", "hydro response vessels/box-barge.toml --dof heave --zeta 0.1 --ratios 0:0.1:2"), allow_negative_numbers = true)]
    Response(response::ResponseArgs),
    /// Motion RAOs in regular waves: amplitude and phase of every DOF per metre of wave, by heading and frequency
    #[command(after_help = examples!("hydro rao vessels/tanker.toml --heading 180", "hydro rao vessels/semisub.toml --heading 90,180 --format csv"), allow_negative_numbers = true)]
    Rao(rao::RaoArgs),
    /// Motions in a long-crested irregular sea: response spectra, significant amplitudes, periods and most probable maxima of every DOF
    #[command(after_help = examples!("hydro motions vessels/tanker.toml --type jonswap --hs 4 --tp 10 --heading 180", "hydro motions vessels/semisub.toml --type modified-pm --hs 6 --tp 12 --heading 90 --duration 3h --format json"), allow_negative_numbers = true)]
    Motions(motions::MotionsArgs),
    /// Operability: per heading, the share of a scatter diagram's sea states in which every motion limit holds
    #[command(after_help = examples!("hydro operability vessels/tanker.toml --scatter vessels/scatter-synthetic.csv --limit roll=6deg --limit pitch=3deg", "hydro operability vessels/supply.toml --scatter vessels/scatter-synthetic.csv --point bridge=20,0,-15 --limit bridge.az=0.15g:rms --limit roll=4deg:rms --plot operability.svg"), allow_negative_numbers = true)]
    Operability(operability::OperabilityArgs),
    /// A wave spectrum (Pierson–Moskowitz, modified PM, JONSWAP, …) on a frequency grid, its moments, Hs and periods
    #[command(after_help = examples!("hydro spectrum --type jonswap --hs 4 --tp 10 --gamma 3.3", "hydro spectrum --type modified-pm --hs 3 --tz 7 --format csv", "hydro spectrum --type pm --wind 15 --plot pm.svg"), allow_negative_numbers = true)]
    Spectrum(spectrum::SpectrumArgs),
    /// Ballast volumes for a desired heave, roll and pitch (Example 4.3 by default)
    #[command(after_help = examples!("hydro trim --z 0 --phi 2 --theta 0", "hydro trim --deck-load 200e3,30,10", "hydro trim vessels/semisub-ballast.toml --z -0.5 --phi 0 --theta 1 --format json"), allow_negative_numbers = true)]
    Trim(trim::TrimArgs),
    /// Simulated automatic pretrimming with pumps under PID feedback
    #[command(after_help = examples!("hydro pretrim --scenario vessels/scenarios/rocket-transfer.toml", "hydro pretrim --scenario vessels/scenarios/rocket-transfer.toml --format csv"), allow_negative_numbers = true)]
    Pretrim(pretrim::PretrimArgs),
    /// Hydrostatics from a hull mesh (.gdf, .stl): one position, a table over drafts, or the equilibrium
    #[command(after_help = examples!("hydro hull vessels/mss/tanker/tanker.gdf", "hydro hull vessels/tanker-mesh.toml --drafts 2:2:10", "hydro hull vessels/meshes/box-barge.gdf --mass 2.0e6 --cg 0,0,0 --equilibrium"), allow_negative_numbers = true)]
    Hull(hull::HullArgs),
    /// Large-angle stability of a loading condition: GZ at free trim, IMO IS Code criteria
    #[command(after_help = examples!("hydro stability vessels/coaster-stability.toml", "hydro stability vessels/box-barge-stability.toml --heel 0:5:60 --format csv", "hydro stability vessels/coaster-stability.toml --criteria vessels/criteria/coaster-crane.toml"), allow_negative_numbers = true)]
    Stability(stability::StabilityArgs),
    /// Damage stability by lost buoyancy: equilibrium, residual GZ, MARPOL 28(6) and SOLAS 7-2 for each [[damage]] case
    #[command(after_help = examples!("hydro damage vessels/barge-damage.toml", "hydro damage vessels/barge-damage.toml --format csv"), allow_negative_numbers = true)]
    Damage(damage::DamageArgs),
    /// Still-water longitudinal strength: shear force and bending moment at stations against the permissible values
    #[command(after_help = examples!("hydro strength vessels/barge-strength.toml", "hydro strength vessels/barge-strength.toml --plot strength.svg --format csv"), allow_negative_numbers = true)]
    Strength(strength::StrengthArgs),
    /// Sounding tables of the tanks given by their shape: volume, centroid and free-surface moment against sounding, at a heel and trim
    #[command(after_help = examples!("hydro tanks vessels/tank-shapes.toml", "hydro tanks vessels/tank-shapes.toml --heel 20 --step 0.25 --format csv"), allow_negative_numbers = true)]
    Tanks(tanks::TanksArgs),
    /// KN cross curves of a closed hull mesh over a list of displacements
    #[command(after_help = examples!("hydro cross-curves vessels/coaster-stability.toml --displacements 2000t,3000t,4000t"), allow_negative_numbers = true)]
    CrossCurves(cross_curves::CrossCurvesArgs),
    /// Radiation and diffraction from the hull mesh (a panel solver): A(ω), B(ω), X(ω, β) written as a WAMIT run and a vessel file that reads it
    #[command(after_help = examples!("hydro bem vessels/sphere.toml --out /tmp/sphere --omegas 0.5:0.5:2", "hydro bem vessels/meshes/sphere.gdf --out /tmp/bare-sphere --omegas 0.5,1 --headings 180", "hydro bem vessels/barge-mesh.toml --out /tmp/barge --omegas 0.4,0.8 --headings 180"), allow_negative_numbers = true)]
    Bem(bem::BemArgs),
    /// Write a vessel's restoring matrix, mass and added mass as WAMIT files (.hst, .frc, .1)
    #[command(after_help = examples!("hydro export vessels/tanker.toml --to wamit --out /tmp/tanker"), allow_negative_numbers = true)]
    Export(export::ExportArgs),
    /// Print the JSON Schema of the vessel or scenario file (for editors and validators)
    #[command(after_help = examples!("hydro schema vessel > hydro-vessel.schema.json", "hydro schema scenario"))]
    Schema(schema::SchemaArgs),
    /// Print a shell completion script (bash, zsh, fish, elvish, powershell)
    #[command(after_help = examples!("hydro completions bash > ~/.local/share/bash-completion/completions/hydro", "hydro completions zsh > ~/.zfunc/_hydro"))]
    Completions {
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
    /// Print the manual page (roff) of hydro and its subcommands
    #[command(after_help = examples!("hydro man | man -l -", "hydro man --dir ~/.local/share/man/man1"))]
    Man {
        /// Write one page a command into this folder (hydro.1, hydro-periods.1,
        /// …; existing pages replaced) instead of one document to stdout
        #[arg(long, value_name = "DIR")]
        dir: Option<PathBuf>,
    },
    /// Print a complete example vessel file (or list them)
    #[command(after_help = examples!("hydro example --list", "hydro example ship > ship.toml"), allow_negative_numbers = true)]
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
    memory::keep_freed_memory();
    let cli = match parse_arguments() {
        Ok(cli) => cli,
        Err(e) => return usage_error(e),
    };
    if std::env::args().filter(|a| a == "-").count() > 1 {
        eprintln!(
            "hydro: error: standard input (`-`) is read once a run: give at most one file argument as -"
        );
        return ExitCode::from(2);
    }
    QUIET.store(cli.quiet, std::sync::atomic::Ordering::Relaxed);
    let _ = INPUT_FORMAT.set(cli.input_format);
    let result = match cli.command {
        Command::Restoring(a) => restoring::run(a),
        Command::Gm(a) => gm::run(a),
        Command::Periods(a) => periods::run(a),
        Command::Response(a) => response::run(a),
        Command::Rao(a) => rao::run(a),
        Command::Spectrum(a) => spectrum::run(a),
        Command::Motions(a) => motions::run(a),
        Command::Operability(a) => operability::run(a),
        Command::Simulate(a) => simulate::run(a),
        Command::Trim(a) => trim::run(a),
        Command::Pretrim(a) => pretrim::run(a),
        Command::Hull(a) => hull::run(a),
        Command::Stability(a) => stability::run(a),
        Command::Tanks(a) => tanks::run(a),
        Command::Damage(a) => damage::run(a),
        Command::Strength(a) => strength::run(a),
        Command::CrossCurves(a) => cross_curves::run(a),
        Command::Bem(a) => bem::run(a),
        Command::Export(a) => export::run(a),
        Command::Example(a) => example::run(a),
        Command::Schema(a) => schema::run(a),
        Command::Completions { shell } => completions(shell),
        Command::Man { dir } => manual(dir.as_deref()),
    };
    match result {
        Ok(Outcome::Done) => ExitCode::SUCCESS,
        Ok(Outcome::CheckFailed) => ExitCode::from(1),
        Err(e) => {
            eprintln!("hydro: error: {}", one_line(&format!("{e:#}")));
            ExitCode::from(2)
        }
    }
}

/// The command line parsed with every option's value taken as it is written,
/// even when it starts with `-` (`--wind -inf`, `--omegas -0.1:0.1:1`), so
/// that the option's own value parser refuses it by its kind, naming the
/// option, instead of clap reading it as an unknown flag.
fn parse_arguments() -> Result<Cli, clap::Error> {
    use clap::{CommandFactory, FromArgMatches};
    let mut matches = hyphen_values(Cli::command()).try_get_matches()?;
    Cli::from_arg_matches_mut(&mut matches)
}

/// `command` and its subcommands with `allow_hyphen_values` on every option
/// that takes a value.
fn hyphen_values(command: clap::Command) -> clap::Command {
    command
        .mut_args(|arg| {
            if !arg.is_positional() && arg.get_action().takes_values() {
                arg.allow_hyphen_values(true)
            } else {
                arg
            }
        })
        .mut_subcommands(hyphen_values)
}

/// The most of a message shown: an echoed value (a 200 MB CSV header line,
/// a 100 000-character option) is cut to fit one readable line.
const MESSAGE_CHARS: usize = 600;

/// A message folded onto one line and cut to [`MESSAGE_CHARS`] characters.
fn one_line(message: &str) -> String {
    let folded: String = message.split_whitespace().collect::<Vec<_>>().join(" ");
    if folded.chars().count() <= MESSAGE_CHARS {
        return folded;
    }
    let kept: String = folded.chars().take(MESSAGE_CHARS).collect();
    format!("{kept}… (message cut at {MESSAGE_CHARS} characters)")
}

/// Help and version go to stdout as clap prints them; a usage error is one
/// line on stderr (clap's error and its tip, without the usage block), exit 2.
fn usage_error(e: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    if matches!(
        e.kind(),
        ErrorKind::DisplayHelp
            | ErrorKind::DisplayVersion
            | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
    ) {
        let _ = e.print();
        return ExitCode::from(e.exit_code() as u8);
    }
    let mut rendered = e.render().to_string();
    // An echoed value is cut, so that the option named after it stays in
    // the line (`invalid value '0:1:888…' for '--heel <HEEL>'`).
    if let Some(clap::error::ContextValue::String(value)) =
        e.get(clap::error::ContextKind::InvalidValue)
    {
        rendered = rendered.replace(value.as_str(), &cut(value));
    }
    let mut parts = rendered
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"));
    let first = parts.next().unwrap_or("bad usage");
    let first = first.strip_prefix("error: ").unwrap_or(first);
    let mut line = first.to_string();
    for tip in parts {
        line += "; ";
        line += tip;
    }
    let bin = std::env::args().nth(1).unwrap_or_default();
    let help = if Cli::command_names().contains(&bin.as_str()) {
        format!("hydro {bin} --help")
    } else {
        "hydro --help".to_string()
    };
    eprintln!("hydro: error: {} (see `{help}`)", one_line(&line));
    ExitCode::from(2)
}

impl Cli {
    fn command_names() -> Vec<&'static str> {
        <Cli as clap::CommandFactory>::command()
            .get_subcommands()
            .map(|s| -> &'static str { Box::leak(s.get_name().to_string().into_boxed_str()) })
            .collect()
    }
}

fn completions(shell: clap_complete::Shell) -> anyhow::Result<Outcome> {
    let mut text = Vec::new();
    clap_complete::generate(
        shell,
        &mut <Cli as clap::CommandFactory>::command(),
        "hydro",
        &mut text,
    );
    print_text(&String::from_utf8(text).context("completion script")?)?;
    Ok(Outcome::Done)
}

/// hydro(1) and each subcommand's page: one roff document to stdout, or with
/// `dir` one file a page (`hydro.1`, `hydro-periods.1`, …), all or none.
fn manual(dir: Option<&Path>) -> anyhow::Result<Outcome> {
    let command = <Cli as clap::CommandFactory>::command();
    let mut pages: Vec<(String, Vec<u8>)> = Vec::new();
    let mut page = Vec::new();
    clap_mangen::Man::new(command.clone()).render(&mut page)?;
    pages.push(("hydro".into(), page));
    for sub in command.get_subcommands() {
        let name: &'static str = Box::leak(format!("hydro-{}", sub.get_name()).into_boxed_str());
        let mut page = Vec::new();
        clap_mangen::Man::new(sub.clone().name(name).bin_name(name)).render(&mut page)?;
        pages.push((name.to_string(), page));
    }
    let Some(dir) = dir else {
        let all: Vec<u8> = pages.into_iter().flat_map(|(_, p)| p).collect();
        print_text(&String::from_utf8(all).context("manual page")?)?;
        return Ok(Outcome::Done);
    };
    std::fs::create_dir_all(dir)
        .with_context(|| format!("--dir {}: cannot make it", dir.display()))?;
    let files: Vec<(PathBuf, &[u8])> = pages
        .iter()
        .map(|(name, page)| (dir.join(format!("{name}.1")), page.as_slice()))
        .collect();
    hydro::output::file_write::write_all_or_none(
        &files,
        hydro::output::file_write::Existing::Replace,
    )
    .context("--dir")?;
    let list: Vec<String> = files.iter().map(|(p, _)| p.display().to_string()).collect();
    print_text(&format!("{}\n", list.join("\n")))?;
    Ok(Outcome::Done)
}
