//! Every malformed vessel file in tests/bad gives exit status 2 and one line on
//! stderr that names the file and says what was expected. No panic.

use assert_cmd::Command;
use std::path::Path;

fn hydro() -> Command {
    Command::cargo_bin("hydro").unwrap()
}

/// (file, text the message must contain)
const CASES: [(&str, &str); 13] = [
    ("missing-field.toml", "particulars"),
    ("wrong-type.toml", "particulars.lpp"),
    ("unknown-key.toml", "did you mean `rho`?"),
    (
        "negative-dimension.toml",
        "particulars.beam: expected a positive number, got -4",
    ),
    (
        "zero-dimension.json",
        "waterplane.area: expected a positive number, got 0",
    ),
    (
        "nan.toml",
        "particulars.volume: expected a positive number, got NaN",
    ),
    ("mass-volume-disagree.toml", "disagree by more than 0.1 %"),
    ("empty.toml", "empty file"),
    ("binary.toml", "not a text file"),
    ("self-crossing.toml", "crosses itself"),
    ("bad-json-syntax.json", ":1:"),
    ("unknown-kind.toml", "kind"),
    ("tank-over-capacity.toml", "tank[0].volume"),
];

#[test]
fn each_bad_file_is_one_line_and_exit_2() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad");
    for (file, expected) in CASES {
        let path = dir.join(file);
        let out = hydro().arg("gm").arg(&path).output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{file}: {stderr}");
        assert!(out.stdout.is_empty(), "{file}: printed a result");
        assert_eq!(stderr.trim_end().lines().count(), 1, "{file}: {stderr}");
        assert!(
            stderr.contains(file),
            "{file}: message does not name the file: {stderr}"
        );
        assert!(
            stderr.contains(expected),
            "{file}: expected '{expected}' in: {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{file}: {stderr}");
    }
}

#[test]
fn toml_errors_carry_line_and_column() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad/unknown-key.toml");
    let out = hydro().arg("gm").arg(&path).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("unknown-key.toml:4:1"), "{stderr}");
}

#[test]
fn missing_file_and_bad_usage_exit_2() {
    let out = hydro()
        .args(["gm", "no/such/vessel.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no/such/vessel.toml"));
    let out = hydro().args(["gm"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let out = hydro()
        .args(["restoring", "vessels/box-barge.toml", "--phi", "abc"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}
