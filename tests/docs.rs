//! Issue 34: the README and `docs/` say nothing stale. Every path of the
//! repository they name exists, every link between the pages lands, and
//! every `hydro` command of their shell blocks runs and exits as they say
//! (0, or 1 where its comment says "exit status 1"), in a folder of its own
//! beside the shipped vessels, as a user's.

mod common;

use std::path::{Path, PathBuf};

fn pages() -> Vec<PathBuf> {
    let mut pages = vec![PathBuf::from("README.md")];
    let mut docs: Vec<PathBuf> = std::fs::read_dir("docs")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    docs.sort();
    pages.extend(docs);
    pages
}

/// Whether a path as the pages write it is a placeholder or pattern, not
/// a file (`vessels/NAME.toml`, `vessels/*.toml`, `tests/data/…`).
fn is_placeholder(path: &str) -> bool {
    path.contains('*')
        || path.contains('…')
        || path.contains("NAME")
        || path.contains("PREFIX")
        || path.contains("DIR")
        || path.contains('<')
        || path.contains('{')
}

#[test]
fn every_path_the_pages_name_exists() {
    let mut checked = 0;
    let mut missing = Vec::new();
    for page in pages() {
        let text = std::fs::read_to_string(&page).unwrap();
        let dir = page.parent().unwrap_or(Path::new(""));
        // Markdown links and images to other pages and pictures.
        for (target, _) in links(&text) {
            if target.starts_with("http") || target.starts_with('#') {
                continue;
            }
            let file = target.split('#').next().unwrap();
            let resolved = dir.join(file);
            checked += 1;
            if !resolved.exists() {
                missing.push(format!("{}: link {target}", page.display()));
            }
        }
        // Repository paths in the prose and code.
        for path in repository_paths(&text) {
            // A path the doc says a command writes is not in the checkout.
            if is_placeholder(&path) || path.ends_with('.') {
                continue;
            }
            let path = path.trim_end_matches('.');
            checked += 1;
            if !Path::new(path).exists() {
                missing.push(format!("{}: {path}", page.display()));
            }
        }
    }
    assert!(checked > 100, "{checked}");
    assert!(
        missing.is_empty(),
        "named but not there:\n{}",
        missing.join("\n")
    );
}

/// `[text](target)` links of a page: (target, text).
fn links(text: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let bytes = text.as_bytes();
    let mut i = 0;
    while let Some(k) = text[i..].find("](") {
        let at = i + k;
        let Some(end) = text[at + 2..].find(')') else {
            break;
        };
        let target = &text[at + 2..at + 2 + end];
        let open = text[..at].rfind('[').unwrap_or(at);
        if !target.contains(' ') && bytes.get(at + 2).is_some_and(|b| *b != b' ') {
            out.push((target.to_string(), text[open + 1..at].to_string()));
        }
        i = at + 2;
    }
    out
}

/// The repository paths a text names: a top folder of the repository, a
/// slash, then path characters, not inside another word or after `~`.
fn repository_paths(text: &str) -> Vec<String> {
    const TOPS: [&str; 10] = [
        "vessels/",
        "docs/",
        "scripts/",
        "src/",
        "tests/",
        "examples/",
        "benches/",
        "fuzz/",
        "python/",
        ".ci/",
    ];
    {
        let mut out = Vec::new();
        let chars: Vec<char> = text.chars().collect();
        let ok = |c: char| c.is_ascii_alphanumeric() || "_./-".contains(c);
        let mut i = 0;
        while i < chars.len() {
            let before = if i == 0 { ' ' } else { chars[i - 1] };
            let starts = TOPS.iter().find(|t| {
                let t: Vec<char> = t.chars().collect();
                chars[i..].starts_with(&t)
            });
            if let (Some(top), false) = (starts, ok(before) || before == '~') {
                let mut j = i + top.len();
                while j < chars.len() && ok(chars[j]) {
                    j += 1;
                }
                let path: String = chars[i..j].iter().collect();
                let path = path.trim_end_matches(['.', '-']).to_string();
                if path.len() > top.len() {
                    out.push(path);
                }
                i = j;
            } else {
                i += 1;
            }
        }
        out
    }
}

/// A ```sh block of a page: its lines (continuations joined), and the
/// plain ``` block that follows it when one does before the next heading,
/// table or block: its first command's output.
struct ShellBlock {
    lines: Vec<String>,
    output: Option<Vec<String>>,
}

fn shell_blocks(text: &str) -> Vec<ShellBlock> {
    let lines: Vec<&str> = text.lines().collect();
    let mut blocks: Vec<ShellBlock> = Vec::new();
    let mut last_was_sh = false;
    let mut i = 0;
    while i < lines.len() {
        let fence = lines[i].trim_start();
        if !fence.starts_with("```") {
            if fence.starts_with('#') || fence.starts_with('|') {
                last_was_sh = false;
            }
            i += 1;
            continue;
        }
        let kind = fence.trim_start_matches('`').trim();
        let mut end = i + 1;
        while end < lines.len() && !lines[end].trim_start().starts_with("```") {
            end += 1;
        }
        let body = &lines[i + 1..end.min(lines.len())];
        if kind == "sh" {
            let mut joined = Vec::new();
            let mut pending = String::new();
            for line in body {
                if let Some(head) = line.strip_suffix('\\') {
                    pending += head;
                    continue;
                }
                pending += line;
                joined.push(std::mem::take(&mut pending));
            }
            blocks.push(ShellBlock {
                lines: joined,
                output: None,
            });
            last_was_sh = true;
        } else if kind.is_empty() && last_was_sh {
            if let Some(b) = blocks.last_mut() {
                b.output = Some(body.iter().map(|l| l.to_string()).collect());
            }
            last_was_sh = false;
        } else {
            last_was_sh = false;
        }
        i = end + 1;
    }
    blocks
}

/// Expected lines against actual ones, a `...` line matching any run.
fn same_output(expected: &[String], actual: &[&str]) -> Result<(), String> {
    let (mut e, mut a) = (0, 0);
    while e < expected.len() {
        if expected[e].trim() == "..." {
            let Some(next) = expected.get(e + 1) else {
                return Ok(());
            };
            match actual[a..]
                .iter()
                .position(|l| l.trim_end() == next.trim_end())
            {
                Some(k) => a += k,
                None => return Err(format!("line '{next}' not found after '...'")),
            }
            e += 1;
            continue;
        }
        match actual.get(a) {
            Some(l) if l.trim_end() == expected[e].trim_end() => {}
            Some(l) => return Err(format!("expected\n  {}\ngot\n  {l}", expected[e])),
            None => return Err(format!("output ends before '{}'", expected[e])),
        }
        e += 1;
        a += 1;
    }
    Ok(())
}

#[test]
fn every_command_the_pages_show_runs_and_exits_as_they_say() {
    let dir = tempfile::tempdir().unwrap();
    let home = dir.path().join("home");
    let work = dir.path().join("work");
    std::fs::create_dir_all(&work).unwrap();
    std::os::unix::fs::symlink(
        std::fs::canonicalize("vessels").unwrap(),
        work.join("vessels"),
    )
    .unwrap();
    let bin = Path::new(env!("CARGO_BIN_EXE_hydro")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let (mut ran, mut compared) = (0, 0);
    for page in pages() {
        let text = std::fs::read_to_string(&page).unwrap();
        for block in shell_blocks(&text) {
            let mut first = true;
            for line in &block.lines {
                let (command, comment) = match line.split_once(" # ") {
                    Some((c, note)) => (c.trim().to_string(), note.to_string()),
                    None => (line.trim().to_string(), String::new()),
                };
                let runs_hydro = command.starts_with("hydro ")
                    || (command.starts_with("cat ") && command.contains("| hydro "));
                if !runs_hydro {
                    continue;
                }
                // A redirection into a folder the user has (~/.zfunc): made here.
                if let Some((_, target)) = command.split_once(" > ") {
                    let target = target.trim().replace('~', &home.display().to_string());
                    if let Some(parent) = Path::new(&target).parent() {
                        std::fs::create_dir_all(parent).unwrap();
                    }
                }
                let expected = if comment.contains("exit status 1") {
                    1
                } else {
                    0
                };
                let out = std::process::Command::new("bash")
                    .args(["-o", "pipefail", "-c", &command])
                    .current_dir(&work)
                    .env("PATH", &path)
                    .env("HOME", &home)
                    .output()
                    .unwrap();
                assert_eq!(
                    out.status.code(),
                    Some(expected),
                    "{}: `{command}` exited {:?}: {}",
                    page.display(),
                    out.status.code(),
                    String::from_utf8_lossy(&out.stderr)
                );
                ran += 1;
                if std::mem::take(&mut first)
                    && let Some(shown) = &block.output
                {
                    let printed = String::from_utf8(out.stdout).unwrap();
                    let actual: Vec<&str> = printed.lines().collect();
                    if let Err(e) = same_output(shown, &actual) {
                        panic!(
                            "{}: `{command}`: the page's output is stale: {e}",
                            page.display()
                        );
                    }
                    compared += 1;
                }
            }
        }
    }
    assert!(ran >= 40, "{ran} commands");
    assert!(compared >= 2, "{compared} outputs compared");
}

#[test]
fn the_readme_is_a_front_door() {
    let readme = std::fs::read_to_string("README.md").unwrap();
    let lines = readme.lines().count();
    assert!(lines <= 300, "README.md has {lines} lines");
    // Every subcommand has its line in the tour.
    let commands = common::subcommands();
    for c in &commands {
        assert!(
            readme.contains(&format!("`hydro {c}"))
                || readme.contains(&format!("`{c}`"))
                || readme.contains(&format!(" {c}`")),
            "the README's tour has no line for {c}"
        );
    }
}

#[test]
fn the_root_holds_only_the_projects_own_files() {
    const OWN: [&str; 18] = [
        ".ci",
        ".git",
        ".gitattributes",
        ".gitignore",
        "Cargo.lock",
        "Cargo.toml",
        "README.md",
        "benches",
        "build.rs",
        "docs",
        "examples",
        "fuzz",
        "python",
        "scripts",
        "src",
        "target",
        "tests",
        "vessels",
    ];
    let mut stray: Vec<String> = std::fs::read_dir(".")
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| !OWN.contains(&n.as_str()) && n != "LICENSE" && n != "pyproject.toml")
        .collect();
    stray.sort();
    assert!(
        stray.is_empty(),
        "files in the root that are not the project's: {stray:?}"
    );
}
