//! Outputs do not change by accident (issue 21): every subcommand on every
//! shipped vessel, in every format, gives the exit status, stdout and stderr
//! recorded in `tests/data/output-fixture.txt` (one line a run: the
//! arguments, the status and a 64-bit FNV-1a hash of each stream, the
//! temporary folder written as `$OUT`). A change that is meant is recorded
//! again with `HYDRO_WRITE_FIXTURE=1 cargo test --release --test
//! output_fixture` and said in the commit; `HYDRO_FIXTURE_DUMP=DIR` writes
//! every run's streams into DIR, to diff against a dump of the code before.

mod common;

use std::fmt::Write;

const FIXTURE: &str = "tests/data/output-fixture.txt";

/// FNV-1a, 64 bits: a change detector, not a cryptographic hash.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf29ce484222325, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x100000001b3)
    })
}

#[test]
fn every_output_is_as_recorded() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().to_str().unwrap().to_string();
    let dump = std::env::var_os("HYDRO_FIXTURE_DUMP").map(std::path::PathBuf::from);
    let mut lines = String::new();
    for path in common::shipped_vessels() {
        let text = std::fs::read_to_string(&path).unwrap();
        let out = format!("{out_dir}/export");
        for (args, _) in common::subcommands_for(&text, &out) {
            for format in ["table", "csv", "json"] {
                let mut all = vec![args[0], path.to_str().unwrap()];
                all.extend(args[1..].iter().copied());
                all.extend(["--format", format]);
                let run = std::process::Command::new(env!("CARGO_BIN_EXE_hydro"))
                    .args(&all)
                    .output()
                    .unwrap();
                let clean = |b: &[u8]| String::from_utf8_lossy(b).replace(&out_dir, "$OUT");
                let (stdout, stderr) = (clean(&run.stdout), clean(&run.stderr));
                let key = all.join(" ").replace(&out_dir, "$OUT");
                writeln!(
                    lines,
                    "{key}\t{}\t{:016x}\t{:016x}",
                    run.status.code().map_or("signal".into(), |c| c.to_string()),
                    fnv1a(stdout.as_bytes()),
                    fnv1a(stderr.as_bytes())
                )
                .unwrap();
                if let Some(d) = &dump {
                    let name = key.replace(['/', ' '], "_");
                    std::fs::create_dir_all(d).unwrap();
                    std::fs::write(d.join(format!("{name}.out")), &stdout).unwrap();
                    std::fs::write(d.join(format!("{name}.err")), &stderr).unwrap();
                }
            }
        }
    }
    if std::env::var_os("HYDRO_WRITE_FIXTURE").is_some() {
        std::fs::write(FIXTURE, &lines).unwrap();
        return;
    }
    let recorded = std::fs::read_to_string(FIXTURE).unwrap();
    let changed: Vec<&str> = lines
        .lines()
        .zip(recorded.lines())
        .filter(|(a, b)| a != b)
        .map(|(a, _)| a.split('\t').next().unwrap())
        .collect();
    assert_eq!(
        lines.lines().count(),
        recorded.lines().count(),
        "a different set of runs than recorded"
    );
    assert!(
        changed.is_empty(),
        "{} runs differ from {FIXTURE} (first: {:?}); record them again if meant",
        changed.len(),
        &changed[..changed.len().min(5)]
    );
}
