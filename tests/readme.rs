//! The README's examples run (issue 12): every `cargo run --release -- …` or
//! `hydro …` line of a ```sh block in README.md and docs/*.md is run as the
//! binary, from the repository root, and must end with status 0 or 1; a plain
//! ``` block that follows a sh block (prose between is allowed) is that block's
//! first command's output, compared line by line (a `...` line stands for any
//! number of lines). A change of output fails here until the README shows it.

use assert_cmd::Command;

struct Example {
    file: String,
    line: usize,
    commands: Vec<String>,
    output: Option<Vec<String>>,
}

fn examples(file: &str) -> Vec<Example> {
    let text = std::fs::read_to_string(file).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let mut out: Vec<Example> = Vec::new();
    let mut i = 0;
    let mut last_was_sh = false;
    while i < lines.len() {
        let fence = lines[i].trim_start();
        if !fence.starts_with("```") {
            if fence.starts_with('#') || fence.starts_with('|') {
                last_was_sh = false; // a heading or a table ends the pairing
            }
            i += 1;
            continue;
        }
        let kind = fence.trim_start_matches('`').trim().to_string();
        let start = i + 1;
        let mut end = start;
        while end < lines.len() && !lines[end].trim_start().starts_with("```") {
            end += 1;
        }
        let body = &lines[start..end];
        if kind == "sh" {
            // Join continuation lines, drop comments.
            let mut commands = Vec::new();
            let mut current = String::new();
            for l in body {
                let l = l.split("  #").next().unwrap().trim_end();
                if let Some(stripped) = l.strip_suffix('\\') {
                    current.push_str(stripped);
                    current.push(' ');
                    continue;
                }
                current.push_str(l);
                let c = current.trim().to_string();
                current.clear();
                // `cat FILE | hydro …` reads FILE on standard input; `> FILE`
                // is captured instead.
                let c = c.split(" > ").next().unwrap().to_string();
                let c = match c.split_once(" | ") {
                    Some((cat, rest)) if cat.starts_with("cat ") => {
                        format!("{rest} <{}", cat[4..].trim())
                    }
                    _ => c,
                };
                let c = c
                    .strip_prefix("cargo run --release -- ")
                    .or_else(|| c.strip_prefix("hydro "))
                    .map(str::to_string);
                if let Some(c) = c {
                    commands.push(c);
                }
            }
            out.push(Example {
                file: file.into(),
                line: start,
                commands,
                output: None,
            });
            last_was_sh = true;
        } else if kind.is_empty() && last_was_sh {
            if let Some(e) = out.last_mut()
                && e.output.is_none()
                && !e.commands.is_empty()
            {
                e.output = Some(body.iter().map(|s| s.to_string()).collect());
            }
            last_was_sh = false;
        } else {
            last_was_sh = false;
        }
        i = end + 1;
    }
    out
}

/// Expected lines against actual ones, `...` matching any run of lines.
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
fn readme_examples_run_and_print_what_the_readme_shows() {
    let dir = tempfile::tempdir().unwrap();
    let mut files = vec!["README.md".to_string()];
    for e in std::fs::read_dir("docs").unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "md") {
            files.push(p.to_str().unwrap().to_string());
        }
    }
    let mut ran = 0;
    let mut compared = 0;
    for file in &files {
        for ex in examples(file) {
            for (k, command) in ex.commands.iter().enumerate() {
                // Plots and home-folder paths go to the temporary folder, not the checkout.
                let (command, stdin) = match command.rsplit_once(" <") {
                    Some((c, file)) => (c.to_string(), Some(std::fs::read(file).unwrap())),
                    None => (command.clone(), None),
                };
                let words: Vec<String> = command
                    .split_whitespace()
                    .map(|w| {
                        if w.ends_with(".svg") {
                            dir.path().join(w).to_str().unwrap().to_string()
                        } else if let Some(home) = w.strip_prefix("~/") {
                            // A path in the home folder (`man --dir ~/…`): here too.
                            dir.path().join(home).to_str().unwrap().to_string()
                        } else {
                            w.to_string()
                        }
                    })
                    .collect();
                let mut run = Command::cargo_bin("hydro").unwrap();
                run.args(&words);
                if let Some(bytes) = stdin {
                    run.write_stdin(bytes);
                }
                let out = run.output().unwrap();
                let where_ = format!("{}:{}: hydro {command}", ex.file, ex.line);
                assert!(
                    matches!(out.status.code(), Some(0) | Some(1)),
                    "{where_}: {}",
                    String::from_utf8_lossy(&out.stderr)
                );
                ran += 1;
                if k == 0
                    && let Some(expected) = &ex.output
                {
                    let text = String::from_utf8(out.stdout).unwrap();
                    let actual: Vec<&str> = text.lines().collect();
                    if let Err(e) = same_output(expected, &actual) {
                        panic!("{where_}: the README's output is stale: {e}");
                    }
                    compared += 1;
                }
            }
        }
    }
    assert!(ran >= 8, "{ran} commands");
    assert!(compared >= 2, "{compared} outputs compared");
}
