//! One set of habits across the commands (issue 34): help that fits an
//! 80-column terminal, one unit a quantity in every JSON key, verdicts in
//! one pair of words, `--point` written one way everywhere, and a vessel
//! file that may be a pipe (process substitution) as well as a path.

mod common;

fn hydro() -> std::process::Command {
    std::process::Command::new(env!("CARGO_BIN_EXE_hydro"))
}

#[test]
fn every_help_fits_an_80_column_terminal() {
    let mut pages = vec![vec!["--help".to_string()]];
    pages.extend(
        common::subcommands()
            .into_iter()
            .map(|c| vec![c, "--help".into()]),
    );
    for args in pages {
        let out = hydro().args(&args).env("COLUMNS", "80").output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{args:?}");
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(text.lines().count() > 3, "{args:?}: {text}");
        for line in text.lines() {
            assert!(
                line.chars().count() <= 80,
                "{args:?}: a line of {} characters: {line}",
                line.chars().count()
            );
        }
    }
}

/// Every JSON key of every command, as docs/output-format.md lists them
/// (tests/output_format.rs holds those lists to the types and to runs).
fn documented_keys() -> Vec<(String, String)> {
    let text = std::fs::read_to_string("docs/output-format.md").unwrap();
    let mut keys = Vec::new();
    let mut block: Option<String> = None;
    for line in text.lines() {
        if let Some(name) = line.strip_prefix("```keys ") {
            block = Some(name.trim().to_string());
        } else if line.starts_with("```") {
            block = None;
        } else if let Some(command) = &block {
            for key in line.split(|c: char| c.is_whitespace() || "{}[]".contains(c)) {
                let key = key.trim_end_matches('?');
                if !key.is_empty() {
                    keys.push((command.clone(), key.to_string()));
                }
            }
        }
    }
    keys
}

#[test]
fn a_quantity_has_one_unit_in_every_command() {
    let keys = documented_keys();
    assert!(keys.len() > 300, "{} keys", keys.len());
    let commands: std::collections::BTreeSet<&str> = keys.iter().map(|k| k.0.as_str()).collect();
    assert!(commands.len() >= 18, "{commands:?}");
    for (command, key) in &keys {
        // Masses in t, forces in kN, moments in kN·m; SI only in the
        // restoring matrices, named `_SI`.
        for (suffix, unit) in [
            ("_kg", "a mass (t)"),
            ("_N", "a force (kN)"),
            ("_N_m", "a moment (kN_m)"),
            ("_Nm", "a moment (kN_m)"),
            ("_MN", "a force (kN)"),
            ("_tonnes", "a mass (t)"),
            ("_percent", "a share (0 … 1)"),
            ("_m2_s", "a spectral density per rad (_m2_s_per_rad)"),
        ] {
            assert!(
                !key.ends_with(suffix),
                "{command}: key {key} — {unit} is named otherwise in every other command"
            );
        }
        // (A density stays kg/m³, rho_kg_m3, as every data file gives it.)
        assert!(!key.contains("_N_"), "{command}: key {key}");
        // A dimensionless value has no unit suffix ("ratio" only where the
        // quantity is a ratio: the response's amplitude ratio).
        assert!(
            !key.ends_with("_ratio") || key == "amplitude_ratio",
            "{command}: key {key} — a dimensionless value's unit is 1, no suffix"
        );
    }
    // A quantity spelled one way: the same name never carries two units.
    let mut units: std::collections::BTreeMap<&str, (&str, &str, &str)> = Default::default();
    for (command, key) in &keys {
        for (quantity, unit) in [
            ("displacement", key.strip_prefix("displacement_")),
            ("GM_T", key.strip_prefix("GM_T_")),
            ("draft", key.strip_prefix("draft_")),
        ] {
            let Some(unit) = unit else { continue };
            let unit = unit.split('_').next_back().unwrap();
            if let Some((c, k, u)) = units.insert(quantity, (command, key, unit)) {
                assert_eq!(u, unit, "{quantity}: {c}'s {k} and {command}'s {key}");
            }
        }
    }
}

#[test]
fn verdicts_are_pass_or_fail_in_every_command() {
    for args in [
        vec!["gm", "vessels/ship.toml"],
        vec!["stability", "vessels/coaster-stability.toml"],
        vec!["damage", "vessels/barge-damage.toml"],
        vec!["strength", "vessels/barge-strength.toml"],
    ] {
        let out = hydro().args(&args).output().unwrap();
        assert!(matches!(out.status.code(), Some(0 | 1)), "{args:?}");
        let text = String::from_utf8(out.stdout).unwrap();
        let words: Vec<&str> = text
            .split(|c: char| !c.is_alphanumeric())
            .filter(|w| w.eq_ignore_ascii_case("pass") || w.eq_ignore_ascii_case("fail"))
            .collect();
        assert!(!words.is_empty(), "{args:?}: no verdict printed");
        for w in words {
            assert!(
                w == "pass" || w == "FAIL",
                "{args:?}: verdict written '{w}'"
            );
        }
    }
}

#[test]
fn a_point_is_written_one_way_in_every_command() {
    // rao, motions and operability take `[NAME=]X,Y,Z`; the name changes
    // only the name.
    let runs: [(&[&str], &str); 3] = [
        (
            &["rao", "vessels/tanker.toml", "--heading", "180"],
            "points",
        ),
        (
            &[
                "motions",
                "vessels/tanker.toml",
                "--type",
                "jonswap",
                "--hs",
                "4",
                "--tp",
                "10",
                "--heading",
                "180",
            ],
            "points",
        ),
        (
            &[
                "operability",
                "vessels/tanker.toml",
                "--scatter",
                "vessels/scatter-synthetic.csv",
                "--limit",
                "bow.az=0.05g:rms",
                "--headings",
                "150:30:180",
            ],
            "headings",
        ),
    ];
    for (args, section) in runs {
        let with = |point: &str| {
            let mut a: Vec<&str> = args.to_vec();
            a.extend(["--point", point, "--format", "json"]);
            let (code, json, err) = common::hydro_run(&a);
            assert_eq!(code, Some(0), "{a:?}: {err}");
            json
        };
        let named = with("bow=120,0,-10");
        let section_json = &named[section];
        assert!(
            section_json.as_array().is_some_and(|a| !a.is_empty()),
            "{args:?}: {section} missing"
        );
        if args[0] != "operability" {
            let plain = with("120,0,-10");
            assert_eq!(named["points"][0]["name"], "bow");
            let numbers = |v: &serde_json::Value| common::json_numbers(&v["points"]);
            assert_eq!(numbers(&named), numbers(&plain), "{args:?}");
        }
    }
    // The same mistake is refused in the same words everywhere.
    for command in [
        vec!["rao", "vessels/tanker.toml"],
        vec![
            "motions",
            "vessels/tanker.toml",
            "--type",
            "jonswap",
            "--hs",
            "4",
            "--tp",
            "10",
            "--heading",
            "180",
        ],
    ] {
        let mut a = command.clone();
        a.extend(["--point", "120,0"]);
        let (code, _, err) = common::hydro_run(&a);
        assert_eq!(code, Some(2), "{a:?}: {err}");
        assert!(
            err.contains("--point") && err.contains("X,Y,Z"),
            "{a:?}: {err}"
        );
    }
}

#[test]
fn a_vessel_file_may_be_a_pipe() {
    // bash's process substitution gives /dev/fd/N: no extension to go by,
    // read once, sniffed as TOML or JSON; the paths it names (a mesh) are
    // read from the working directory, a pipe having no folder of its own.
    let bin = env!("CARGO_BIN_EXE_hydro");
    for (command, file) in [
        ("gm", "ship.toml"),
        ("periods", "box-barge.toml"),
        ("stability", "box-barge-stability.toml"),
    ] {
        let piped = std::process::Command::new("bash")
            .arg("-c")
            .arg(format!("'{bin}' {command} <(cat {file}) --format json"))
            .current_dir("vessels")
            .output()
            .unwrap();
        let direct = hydro()
            .args([command, file, "--format", "json"])
            .current_dir("vessels")
            .output()
            .unwrap();
        assert_eq!(
            piped.status.code(),
            direct.status.code(),
            "{command}: {}",
            String::from_utf8_lossy(&piped.stderr)
        );
        let json = |bytes: &[u8]| -> Vec<(String, f64)> {
            common::json_numbers(&serde_json::from_slice(bytes).unwrap())
        };
        let numbers = json(&direct.stdout);
        assert!(numbers.len() > 10, "{command}");
        assert_eq!(json(&piped.stdout), numbers, "{command}");
    }
    // From elsewhere, the mesh the piped file names is not found, and the
    // error says where it looked.
    let piped = std::process::Command::new("bash")
        .arg("-c")
        .arg(format!(
            "'{bin}' stability <(cat vessels/box-barge-stability.toml)"
        ))
        .output()
        .unwrap();
    assert_eq!(piped.status.code(), Some(2));
    let err = String::from_utf8_lossy(&piped.stderr);
    assert!(
        err.contains("meshes/box-barge.gdf") && !err.contains("/dev/fd/meshes"),
        "{err}"
    );
}
