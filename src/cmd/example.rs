//! `hydro example`: every shipped vessel and scenario (the files of vessels/,
//! embedded at build time), printed, or written with its data files so that it
//! runs where written.

use super::{Outcome, note_line, print_text};
use anyhow::Context;
use clap::Args;
use hydro::output::file_write::{Existing, write_all_or_none};
use std::path::{Path, PathBuf};

include!(concat!(env!("OUT_DIR"), "/shipped.rs"));

#[derive(Args)]
pub struct ExampleArgs {
    /// Name of the example (see --list)
    #[arg(required_unless_present = "list")]
    pub name: Option<String>,
    /// List the examples
    #[arg(long)]
    pub list: bool,
    /// Write the example and the data files it reads into this folder (made if
    /// missing) instead of printing it
    #[arg(long, value_name = "DIR")]
    pub write: Option<PathBuf>,
    /// With --write: replace files that exist already (refused without it)
    #[arg(long, requires = "write")]
    pub force: bool,
}

/// An example: its name, its file under vessels/, and a line about it.
struct Example {
    name: String,
    path: &'static str,
    about: String,
}

fn text(bytes: &[u8]) -> &str {
    std::str::from_utf8(bytes).unwrap_or("")
}

/// The vessel files at the top of vessels/, the tables there (a scatter
/// diagram), the scenarios and the criteria files, each described by its
/// `name` (vessels) or first comment line.
fn examples() -> Vec<Example> {
    SHIPPED
        .iter()
        .filter(|(p, _)| {
            (p.ends_with(".toml")
                && (!p.contains('/') || p.starts_with("scenarios/") || p.starts_with("criteria/")))
                || (p.ends_with(".csv") && !p.contains('/'))
        })
        .map(|(p, bytes)| {
            let t = text(bytes);
            let vessel_name = if p.starts_with("scenarios/") || p.starts_with("criteria/") {
                None
            } else {
                t.lines().find_map(|l| l.strip_prefix("name = "))
            };
            let about = vessel_name
                .map(|n| n.trim().trim_matches('"').to_string())
                .or_else(|| {
                    t.lines()
                        .find_map(|l| l.strip_prefix("# "))
                        .map(str::to_string)
                })
                .unwrap_or_default();
            let name = p
                .trim_end_matches(".toml")
                .trim_end_matches(".csv")
                .replace("scenarios/", "")
                .replace("criteria/", "");
            Example {
                name,
                path: p,
                about,
            }
        })
        .collect()
}

/// The example's own files under vessels/: those it names (a WAMIT run's
/// files by their base, a folder's contents, a mesh), and the licence, notice
/// and README files of every folder above them.
fn data_files(example: &Example) -> Vec<&'static str> {
    let vessel = text(
        SHIPPED
            .iter()
            .find(|(p, _)| *p == example.path)
            .map_or(&[][..], |e| e.1),
    );
    // The values of the keys that name files, wherever they sit (a section,
    // an inline table, a loading condition), read by the TOML parser.
    fn collect(value: &toml::Value, out: &mut Vec<String>) {
        const KEYS: [&str; 8] = [
            "wamit",
            "veres",
            "nemoh",
            "capytaine",
            "table",
            "mesh",
            "items",
            "fillings",
        ];
        match value {
            toml::Value::Table(t) => {
                for (k, v) in t {
                    match v {
                        toml::Value::String(s) if KEYS.contains(&k.as_str()) => out.push(s.clone()),
                        other => collect(other, out),
                    }
                }
            }
            toml::Value::Array(a) => a.iter().for_each(|v| collect(v, out)),
            _ => {}
        }
    }
    let mut named = Vec::new();
    if let Ok(document) = toml::from_str::<toml::Table>(vessel) {
        collect(&toml::Value::Table(document), &mut named);
    }
    let mut files: Vec<&'static str> = Vec::new();
    for n in &named {
        let folder = n.rsplit_once('/').map_or("", |(d, _)| d);
        for (p, _) in SHIPPED {
            let in_run = p.starts_with(n.as_str())
                && (p.len() == n.len() || matches!(p.as_bytes()[n.len()], b'.' | b'/'));
            // The same-stem partner of a named file (a VERES run's .hyd).
            let stem = n.rsplit_once('.').map_or(n.as_str(), |(s, _)| s);
            let partner = p.starts_with(stem)
                && p[stem.len()..].starts_with('.')
                && !p[stem.len()..].contains('/');
            let notice = {
                let (dir, file) = p.rsplit_once('/').unwrap_or(("", p));
                folder.starts_with(dir)
                    && ["LICENSE", "NOTICE", "COPYRIGHT", "README.md"].contains(&file)
            };
            if (in_run || partner || notice) && !files.contains(p) {
                files.push(p);
            }
        }
    }
    files
}

pub fn run(args: ExampleArgs) -> anyhow::Result<Outcome> {
    let all = examples();
    if args.list {
        print_text(&list_text(&all))?;
        return Ok(Outcome::Done);
    }
    let name = args.name.unwrap_or_default();
    let example = all.iter().find(|e| e.name == name).ok_or_else(|| {
        let names: Vec<&str> = all.iter().map(|e| e.name.as_str()).collect();
        anyhow::anyhow!(
            "unknown example '{name}': expected one of {}",
            names.join(", ")
        )
    })?;
    let files = data_files(example);
    let Some(dir) = args.write else {
        if !files.is_empty() {
            note_line(&format!(
                "{name} reads {} data files beside it; `hydro example {name} --write DIR` writes them too",
                files.len()
            ));
        }
        print_text(text(shipped_bytes(example.path)))?;
        return Ok(Outcome::Done);
    };
    let set: Vec<(PathBuf, &[u8])> = std::iter::once(example.path)
        .chain(files)
        .map(|p| (dir.join(Path::new(p)), shipped_bytes(p)))
        .collect();
    // A file there already with the same bytes is the example's own: left
    // as it is (`barge-loading` after `barge-strength` shares a mesh).
    let (same, to_write): (Vec<_>, Vec<_>) = set
        .into_iter()
        .partition(|(target, bytes)| std::fs::read(target).is_ok_and(|b| b == *bytes));
    // Starter files are the user's to edit: kept unless --force, and the
    // refusal comes before any folder is made.
    let existing = if args.force {
        Existing::Replace
    } else {
        Existing::Keep
    };
    for (target, _) in &to_write {
        hydro::output::file_write::check_target(target, existing).context("--write")?;
    }
    let made = make_folders(&dir, &to_write)?;
    if let Err(e) = write_all_or_none(&to_write, existing) {
        // Nothing left behind: the folders this run made, emptied again.
        for folder in made.iter().rev() {
            let _ = std::fs::remove_dir(folder);
        }
        return Err(anyhow::Error::new(e).context("--write"));
    }
    let mut written: Vec<String> = to_write
        .iter()
        .map(|(t, _)| t.display().to_string())
        .collect();
    written.extend(
        same.iter()
            .map(|(t, _)| format!("{} (there already, the same)", t.display())),
    );
    print_text(&format!("{}\n", written.join("\n")))?;
    Ok(Outcome::Done)
}

/// Makes the folders the files go into that are not there, and says which
/// it made (shallowest first), so a failed write can take them away again.
fn make_folders(dir: &Path, files: &[(PathBuf, &[u8])]) -> anyhow::Result<Vec<PathBuf>> {
    let mut made: Vec<PathBuf> = Vec::new();
    for (target, _) in files {
        let Some(parent) = target.parent() else {
            continue;
        };
        let missing: Vec<PathBuf> = parent
            .ancestors()
            .take_while(|a| !a.as_os_str().is_empty() && !a.exists())
            .map(Path::to_path_buf)
            .collect();
        std::fs::create_dir_all(parent).with_context(|| {
            format!(
                "--write {}: cannot make {}",
                dir.display(),
                parent.display()
            )
        })?;
        for m in missing.into_iter().rev() {
            if !made.contains(&m) {
                made.push(m);
            }
        }
    }
    Ok(made)
}

/// The bytes of a shipped file (vessels/ relative path).
fn shipped_bytes(path: &str) -> &'static [u8] {
    SHIPPED
        .iter()
        .find(|(p, _)| *p == path)
        .map_or(&[][..], |e| e.1)
}

/// `--list`: a line an example, its name padded, and whether it has data files.
fn list_text(all: &[Example]) -> String {
    let width = all.iter().map(|e| e.name.len()).max().unwrap_or(0);
    all.iter()
        .map(|e| {
            let data = if data_files(e).is_empty() {
                ""
            } else {
                " (with data files: --write DIR)"
            };
            format!("{:<width$}  {}{data}\n", e.name, e.about)
        })
        .collect()
}
