//! Reading a command's input files: a vessel, a loading condition, a
//! strength condition, a criteria file or a table, from a path or standard
//! input (`-`, read once a run), with `--input-format`; the notes and
//! warnings of what was read shown on stderr; and the file a run read
//! remembered for a message about its results.

use super::reporting::{note_line, warn};
use super::{INPUT_FORMAT, InputFormat};
use hydro::input::file_access::{self, SizeLimit};
use hydro::input::vessel_file::{LoadedVessel, load_vessel, load_vessel_text};
use std::path::{Path, PathBuf};

/// Whether a command's file argument is a vessel file (`.toml`, `.json`,
/// or `-` for standard input) rather than a mesh.
pub(super) fn is_vessel_file(path: &Path) -> bool {
    path == Path::new("-")
        || path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case("toml") || e.eq_ignore_ascii_case("json"))
}

/// A document argument read here rather than by the library's readers: `-`
/// is standard input (its text, named `<stdin>.toml` or `<stdin>.json` by
/// `--input-format` or its content; files it names are found from the
/// working directory); a path with `--input-format` is read as that format
/// whatever its name (named with the format's extension added when its own
/// is not, so that its data files are still found beside it). `None`: the
/// reader opens the path itself (its format from its extension, else its
/// content).
pub fn document_argument(path: &Path) -> anyhow::Result<Option<(PathBuf, String)>> {
    let format = INPUT_FORMAT.get().copied().flatten();
    if path != Path::new("-") {
        let Some(format) = format else {
            return Ok(None);
        };
        let text = hydro::input::read_document_text(path)?;
        let extension = match format {
            InputFormat::Toml => "toml",
            InputFormat::Json => "json",
        };
        let own = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case(extension));
        let name = if own {
            path.to_path_buf()
        } else {
            let mut name = path.as_os_str().to_os_string();
            name.push(format!(".{extension}"));
            PathBuf::from(name)
        };
        return Ok(Some((name, text)));
    }
    let stdin_name = Path::new("<stdin>");
    let bytes = take_stdin(stdin_name, SizeLimit::Document)?;
    let text = file_access::text_of(stdin_name, bytes)?;
    let format = format.unwrap_or_else(|| {
        if text.trim_start().starts_with('{') {
            InputFormat::Json
        } else {
            InputFormat::Toml
        }
    });
    let name = match format {
        InputFormat::Toml => "<stdin>.toml",
        InputFormat::Json => "<stdin>.json",
    };
    Ok(Some((PathBuf::from(name), text)))
}

/// Whether standard input was read already: a second file argument of `-`
/// would find it empty.
static STDIN_TAKEN: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Standard input's bytes under `limit`, once a run.
fn take_stdin(name: &Path, limit: SizeLimit) -> anyhow::Result<Vec<u8>> {
    anyhow::ensure!(
        !STDIN_TAKEN.swap(true, std::sync::atomic::Ordering::SeqCst),
        "standard input (`-`) is read once a run: give at most one file argument as -"
    );
    Ok(file_access::read_stream(name, std::io::stdin(), limit)?)
}

/// A CSV table argument (`--scatter`): `-` is standard input, named
/// `<stdin>` in messages, under the documents' bound and refused at its
/// first over-long line; else `None`, for the reader to open the file.
pub fn stdin_table(path: &Path) -> anyhow::Result<Option<(PathBuf, String)>> {
    if path != Path::new("-") {
        return Ok(None);
    }
    let name = Path::new("<stdin>");
    let bytes = take_stdin(name, SizeLimit::Document)?;
    file_access::check_table_lines(name, &bytes)?;
    Ok(Some((
        name.to_path_buf(),
        file_access::text_of(name, bytes)?,
    )))
}

/// A criteria file argument (`--criteria`), `-` for standard input.
pub fn load_criteria_arg(path: &Path) -> anyhow::Result<hydro::input::criteria_file::CriteriaSet> {
    use hydro::input::criteria_file::{parse_criteria, read_criteria};
    Ok(match document_argument(path)? {
        Some((name, text)) => parse_criteria(&name, &text)?,
        None => read_criteria(path)?,
    })
}

/// Reads a vessel file (`-`: standard input) and shows its notes on stderr.
pub fn load(path: &Path) -> anyhow::Result<LoadedVessel> {
    remember_input(path);
    match document_argument(path)? {
        Some((name, text)) => load_document(&name, &text),
        None => show_notes(load_vessel(path).map_err(|e| with_example_hint(path, e))?),
    }
}

/// The help's examples name `vessels/…` files of the source tree; run
/// elsewhere, a missing one is pointed to `hydro example`, which writes them.
fn with_example_hint(path: &Path, e: hydro::input::InputError) -> anyhow::Error {
    let shipped = path.starts_with("vessels") && !path.exists();
    if !shipped || !e.message.starts_with("cannot read file") {
        return e.into();
    }
    let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("NAME");
    anyhow::anyhow!(
        "{e}; the examples' vessels ship inside hydro: `hydro example --list`, and `hydro example {stem} --write DIR` writes one with its data files"
    )
}

/// A loading condition's missing hull said in the command's words.
fn in_command_words(mut e: hydro::input::InputError, command: &str) -> hydro::input::InputError {
    if e.field.as_deref() == Some("hull") && e.message.starts_with("missing") {
        e.message = format!(
            "missing: `hydro {command}` needs the vessel's closed hull mesh with its deck ([hull] mesh = \"…\"), on which the loading condition stands; this file has none (a vessel of coefficients or hydrodynamic data alone: `hydro gm`, `periods`, `rao`)"
        );
    }
    e
}

/// The loading condition of a vessel file (or `-`, standard input), its
/// warnings shown on stderr; `command` names the command in its messages.
pub fn load_condition_arg(
    path: &Path,
    command: &str,
) -> anyhow::Result<hydro::input::vessel_file::loading_condition::LoadingCondition> {
    use hydro::input::vessel_file::loading_condition::{load_condition, load_condition_text};
    remember_input(path);
    let condition = match document_argument(path)? {
        Some((name, text)) => load_condition_text(&name, &text),
        None => load_condition(path),
    }
    .map_err(|e| in_command_words(e, command))?;
    for warning in &condition.warnings {
        warn(warning);
    }
    for note in &condition.notes {
        note_line(note);
    }
    Ok(condition)
}

/// Reads the loading condition and weights along her length of a
/// `VESSEL` argument (`-` for stdin), showing its warnings and notes.
pub fn load_strength_arg(
    path: &Path,
) -> anyhow::Result<hydro::input::vessel_file::strength::StrengthCondition> {
    use hydro::input::vessel_file::strength::{load_strength, load_strength_text};
    remember_input(path);
    let loaded = match document_argument(path)? {
        Some((name, text)) => load_strength_text(&name, &text),
        None => load_strength(path),
    }
    .map_err(|e| in_command_words(e, "strength"))?;
    for warning in &loaded.condition.warnings {
        warn(warning);
    }
    for note in loaded.condition.notes.iter().chain(&loaded.notes) {
        note_line(note);
    }
    Ok(loaded)
}

/// Checks vessel text read as `name` and shows its notes on stderr.
pub fn load_document(name: &Path, text: &str) -> anyhow::Result<LoadedVessel> {
    remember_input(name);
    show_notes(load_vessel_text(name, text)?)
}

fn show_notes(loaded: LoadedVessel) -> anyhow::Result<LoadedVessel> {
    for note in &loaded.notes {
        note_line(note);
    }
    for warning in &loaded.warnings {
        warn(warning);
    }
    Ok(loaded)
}

/// The vessel (or condition) file this run read, for a message about its
/// results that has no field to name.
pub(super) static INPUT_FILE: std::sync::Mutex<Option<String>> = std::sync::Mutex::new(None);

/// Keeps the name of the file a run reads, for [`emit`]'s message.
pub(super) fn remember_input(path: &Path) {
    if let Ok(mut name) = INPUT_FILE.lock() {
        *name = Some(path.display().to_string());
    }
}
