//! What a command says: its notes and warnings on stderr (quiet with `-q`),
//! its report on stdout in the chosen format (never a non-finite number,
//! a closed pipe ending quietly), and the one check of a plot's file name.

use super::{OutputArgs, QUIET};
use anyhow::Context;
use hydro::output::{Report, exporter};
use std::path::Path;

/// True with -q: nothing but errors on stderr.
pub fn is_quiet() -> bool {
    QUIET.load(std::sync::atomic::Ordering::Relaxed)
}

pub fn note_line(text: &str) {
    if !QUIET.load(std::sync::atomic::Ordering::Relaxed) {
        eprintln!("hydro: note: {text}");
    }
}

pub fn warn(text: &str) {
    if !QUIET.load(std::sync::atomic::Ordering::Relaxed) {
        eprintln!("hydro: warning: {text}");
    }
}

/// Prints a library's notes and warnings.
pub fn notify(notices: &[hydro::physics::Notice]) {
    use hydro::physics::Notice;
    for notice in notices {
        match notice {
            Notice::Note(text) => note_line(text),
            Notice::Warning(text) => warn(text),
        }
    }
}

/// Prints a library's notes and warnings about `name` (a file), each
/// starting with it.
pub fn notify_named(name: &str, notices: &[hydro::physics::Notice]) {
    use hydro::physics::Notice;
    for notice in notices {
        match notice {
            Notice::Note(text) => note_line(&format!("{name}: {text}")),
            Notice::Warning(text) => warn(&format!("{name}: {text}")),
        }
    }
}

/// Writes a report to stdout in the chosen format, refusing non-finite numbers.
pub fn emit(report: Report, output: &OutputArgs) -> anyhow::Result<()> {
    let report = &report.finished();
    let file = super::loading::INPUT_FILE
        .lock()
        .ok()
        .and_then(|n| n.clone());
    if let Some(message) = report.non_finite_message(file.as_deref()) {
        anyhow::bail!(message);
    }
    let stdout = std::io::stdout();
    let mut lock = stdout.lock();
    // Tables fit the terminal they are printed on; piped, they stay plain.
    let width = std::io::IsTerminal::is_terminal(&stdout)
        .then(|| terminal_size::terminal_size().map(|(w, _)| w.0 as usize))
        .flatten();
    let written = exporter(output.format, width)
        .write(report, &mut lock)
        .and_then(|()| std::io::Write::flush(&mut lock));
    quiet_on_closed_pipe(written)
}

/// Writes a command's typed result to stdout in the chosen format.
pub fn emit_output(
    result: &impl hydro::output::results::CommandOutput,
    output: &OutputArgs,
) -> anyhow::Result<()> {
    emit(result.report(output.format)?, output)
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
