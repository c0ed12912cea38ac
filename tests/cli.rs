//! The command line as a user meets it: formats, exit codes, examples.

mod common;

use assert_cmd::Command;
use std::path::Path;

fn hydro() -> Command {
    Command::cargo_bin("hydro").unwrap()
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = hydro().args(args).output().unwrap();
    assert!(
        out.status.code() == Some(0) || out.status.code() == Some(1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn restoring_json_has_the_ship_numbers() {
    // Core issue: about CO G33 = 1.651273e7, G35 = G53 = 8.256366e6 (1e-6 relative).
    let v = json(&["restoring", "vessels/ship.toml", "--format", "json"]);
    let g = |i: usize, j: usize| v["G_SI"][i][j].as_f64().unwrap();
    assert!((g(2, 2) / 1.651273e7 - 1.0).abs() < 1e-6);
    assert!((g(2, 4) / 8.256366e6 - 1.0).abs() < 1e-6 && (g(4, 2) / 8.256366e6 - 1.0).abs() < 1e-6);
    assert!(v.get("g").is_none());
    // About the CF the coupling vanishes.
    let v = json(&[
        "restoring",
        "vessels/ship.toml",
        "--about",
        "cf",
        "--format",
        "json",
    ]);
    assert!(v["G_SI"][2][4].as_f64().unwrap().abs() < 1e-6);
}

#[test]
fn attitude_gives_g_and_small_angles_match_g_times_eta() {
    // Small attitude: g(η) = G η up to second-order terms, 1e-3 of |G η| at 0.01° and 1 mm.
    let v = json(&[
        "restoring",
        "vessels/asymmetric.toml",
        "--z",
        "0.001",
        "--phi",
        "0.01",
        "--theta",
        "-0.01",
        "--format",
        "json",
    ]);
    let eta = [
        0.0,
        0.0,
        0.001,
        0.01f64.to_radians(),
        -0.01f64.to_radians(),
        0.0,
    ];
    let linear: Vec<f64> = (0..6)
        .map(|i| {
            (0..6)
                .map(|j| v["G_SI"][i][j].as_f64().unwrap() * eta[j])
                .sum()
        })
        .collect();
    let scale = linear.iter().map(|x| x * x).sum::<f64>().sqrt();
    for i in 0..6 {
        let g = v["g_SI"][i].as_f64().unwrap();
        assert!(
            (g - linear[i]).abs() <= 1e-3 * scale,
            "row {i}: {g} vs {}",
            linear[i]
        );
    }
}

#[test]
fn gm_exit_status_follows_the_criteria() {
    let ok = hydro()
        .args(["gm", "vessels/box-barge.toml"])
        .output()
        .unwrap();
    assert_eq!(ok.status.code(), Some(0));
    // GM_T,eff = 3.0 m: a 3.5 m minimum fails, and the JSON says so.
    let fail = hydro()
        .args([
            "gm",
            "vessels/box-barge.toml",
            "--gmt-min",
            "3.5",
            "--format",
            "json",
        ])
        .output()
        .unwrap();
    assert_eq!(fail.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&fail.stdout).unwrap();
    assert_eq!(v["pass"], false);
    assert!((v["GM_T_eff_m"].as_f64().unwrap() - (19.0 / 6.0 - 1.0 / 6.0)).abs() < 1e-12);
}

#[test]
fn csv_has_one_header_with_units() {
    let out = hydro()
        .args(["gm", "vessels/ship.toml", "--format", "csv"])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 2);
    assert!(lines[0].starts_with("KB_m,KG_m,BM_T_m"));
    assert!(!text.contains("-0,") && !text.contains("NaN") && !text.contains("inf"));
    let out = hydro()
        .args(["periods", "vessels/semisub.toml", "--format", "csv"])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.lines().next().unwrap().contains("T_s,omega_rad_s"));
    assert_eq!(text.lines().count(), 7);
}

#[test]
fn examples_print_the_shipped_files_and_load() {
    let list = hydro().args(["example", "--list"]).output().unwrap();
    let names: Vec<String> = String::from_utf8(list.stdout)
        .unwrap()
        .lines()
        .map(|l| l.split_whitespace().next().unwrap().to_string())
        .collect();
    assert!(names.len() >= 4);
    let dir = tempfile::tempdir().unwrap();
    for name in names {
        let out = hydro().args(["example", &name]).output().unwrap();
        let file = Path::new("vessels").join(format!("{name}.toml"));
        let file = [
            file,
            Path::new("vessels").join(format!("{name}.csv")),
            Path::new("vessels/scenarios").join(format!("{name}.toml")),
            Path::new("vessels/criteria").join(format!("{name}.toml")),
        ]
        .into_iter()
        .find(|f| f.exists())
        .unwrap();
        let shipped = std::fs::read(&file).unwrap();
        assert_eq!(out.stdout, shipped, "{name}");
        // Self-contained vessels load alone; the others need their data files
        // (`every_example_written_runs_where_written`).
        let text = String::from_utf8(shipped).unwrap();
        if file.extension().is_some_and(|e| e == "csv") {
            continue;
        }
        let self_contained = [
            "wamit",
            "veres",
            "nemoh",
            "capytaine",
            "mesh",
            "[lightship]",
        ]
        .iter()
        .all(|k| !text.contains(k));
        if !self_contained
            || file.starts_with("vessels/scenarios")
            || file.starts_with("vessels/criteria")
        {
            continue;
        }
        let path = dir.path().join(format!("{name}.toml"));
        std::fs::write(&path, &out.stdout).unwrap();
        let code = hydro()
            .arg("restoring")
            .arg(&path)
            .output()
            .unwrap()
            .status
            .code();
        assert_eq!(code, Some(0), "{name} does not load");
    }
}

#[test]
fn sweep_over_gm_t_follows_the_closed_form_trend() {
    // Decoupled roll T ∝ 1/√GM_T with constant added mass (box barge): T(1)/T(4) = 2.
    let v = json(&[
        "periods",
        "vessels/box-barge.toml",
        "--sweep",
        "gm_t=1:3:4",
        "--format",
        "json",
    ]);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    let t = |k: usize| rows[k]["T_roll_decoupled_s"].as_f64().unwrap();
    assert!((t(0) / t(1) - 2.0).abs() < 1e-9);
}

#[test]
fn inline_and_csv_added_mass_tables_agree_with_constant_added_mass() {
    // A table whose A33 is the same at two frequencies is constant added mass:
    // T_heave = 2π √((m + A33)/(ρ g A_wp)) for the box barge (m = ρ∇ = A33).
    let dir = tempfile::tempdir().unwrap();
    let base = std::fs::read_to_string("vessels/box-barge.toml").unwrap();
    let base = base
        .split("[hydrodynamics.added_mass]")
        .next()
        .unwrap()
        .to_string();
    let m: f64 = 1025.0 * 10_000.0;
    std::fs::write(
        dir.path().join("a.csv"),
        format!("omega_rad_s,A33,A44,A55\n0.1,{m},0,0\n3.0,{m},0,0\n"),
    )
    .unwrap();
    std::fs::write(
        dir.path().join("csv.toml"),
        format!("{base}[hydrodynamics]\ntable = \"a.csv\"\n"),
    )
    .unwrap();
    std::fs::write(
        dir.path().join("rows.toml"),
        format!("{base}[[hydrodynamics.rows]]\nomega = 0.1\na33 = {m}\n[[hydrodynamics.rows]]\nomega = 3.0\na33 = {m}\n"),
    )
    .unwrap();
    let expected = std::f64::consts::TAU * (2.0 * m / (1025.0 * 9.81 * 2000.0)).sqrt();
    for f in ["csv.toml", "rows.toml"] {
        let v = json(&[
            "periods",
            dir.path().join(f).to_str().unwrap(),
            "--format",
            "json",
        ]);
        let t = v["decoupled"]["heave"]["T_s"].as_f64().unwrap();
        assert!((t - expected).abs() < 1e-9, "{f}: {t} vs {expected}");
    }
}

#[test]
fn help_documents_exit_status_and_degrees() {
    let out = hydro().args(["restoring", "--help"]).output().unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("Exit status") && text.contains("degrees"));
}

/// Every worked example at the end of a subcommand's `--help` runs (from the
/// repository root) and ends with status 0 or 1: `cat FILE | hydro …` feeds
/// the file to standard input, `> FILE` is captured instead, `/tmp/` is a
/// temporary folder.
#[test]
fn every_help_example_runs() {
    // In a folder of its own (with the shipped vessels/ beside): what an
    // example writes (`--plot pm.svg`) lands there, not in the checkout.
    let dir = tempfile::tempdir().unwrap();
    std::os::unix::fs::symlink(
        std::fs::canonicalize("vessels").unwrap(),
        dir.path().join("vessels"),
    )
    .unwrap();
    let commands = common::subcommands();
    let mut ran = 0;
    for command in &commands {
        let help = hydro().args([command, "--help"]).output().unwrap();
        let help = String::from_utf8(help.stdout).unwrap();
        // An example wrapped to the help's width goes on in the next line.
        let mut examples: Vec<String> = Vec::new();
        for line in help
            .split("Examples:")
            .nth(1)
            .unwrap_or_else(|| panic!("{command} --help has no examples"))
            .lines()
            .skip(1)
            .map(str::trim)
            .take_while(|l| !l.is_empty())
        {
            match examples.last_mut() {
                Some(last) if !line.starts_with("hydro ") && !line.starts_with("cat ") => {
                    last.push(' ');
                    last.push_str(line);
                }
                _ => examples.push(line.to_string()),
            }
        }
        assert!(!examples.is_empty(), "{command}");
        for example in &examples {
            let (stdin, rest) = match example.split_once(" | ") {
                Some((cat, rest)) if cat.starts_with("cat ") => (
                    Some(std::fs::read(dir.path().join(cat[4..].trim())).unwrap()),
                    rest,
                ),
                _ => (None, example.as_str()),
            };
            let rest = rest.split(" | ").next().unwrap();
            let rest = rest.split(" > ").next().unwrap();
            // Paths an example writes to (/tmp/…, ~/…) go to this test's folder.
            let rest = rest
                .replace("/tmp/", &format!("{}/", dir.path().display()))
                .replace("~/", &format!("{}/", dir.path().display()));
            let words: Vec<&str> = rest.split_whitespace().collect();
            assert_eq!(words[0], "hydro", "{example}");
            let mut cmd = hydro();
            cmd.current_dir(dir.path()).args(&words[1..]);
            if let Some(bytes) = stdin {
                cmd.write_stdin(bytes);
            }
            let out = cmd.output().unwrap();
            assert!(
                matches!(out.status.code(), Some(0) | Some(1)),
                "{example}: {}",
                String::from_utf8_lossy(&out.stderr)
            );
            assert!(!out.stdout.is_empty(), "{example}: no output");
            ran += 1;
        }
    }
    assert!(ran >= 25, "{ran}");
}

/// `hydro example NAME --write DIR` for every example: the copy runs where
/// written and gives the same JSON as the shipped file (paths aside).
#[test]
fn every_example_written_runs_where_written() {
    let list = hydro().args(["example", "--list"]).output().unwrap();
    let list = String::from_utf8(list.stdout).unwrap();
    let names: Vec<&str> = list
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert!(names.len() >= 19, "{names:?}");
    for name in names {
        let dir = tempfile::tempdir().unwrap();
        let out = hydro()
            .args(["example", name, "--write", dir.path().to_str().unwrap()])
            .output()
            .unwrap();
        assert_eq!(
            out.status.code(),
            Some(0),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        if name == "scatter-synthetic" {
            // A table, not a vessel: the operability study it is for.
            let table = dir.path().join("scatter-synthetic.csv");
            assert!(table.exists(), "{name}");
            let out = hydro()
                .args([
                    "operability",
                    "vessels/tanker.toml",
                    "--limit",
                    "roll=6deg",
                    "--scatter",
                ])
                .arg(&table)
                .output()
                .unwrap();
            assert_eq!(
                out.status.code(),
                Some(0),
                "{}",
                String::from_utf8_lossy(&out.stderr)
            );
            continue;
        }
        let scenario = name == "rocket-transfer";
        let criteria = Path::new("vessels/criteria")
            .join(format!("{name}.toml"))
            .exists();
        let file = if scenario {
            dir.path().join("scenarios/rocket-transfer.toml")
        } else if criteria {
            dir.path().join(format!("criteria/{name}.toml"))
        } else {
            dir.path().join(format!("{name}.toml"))
        };
        assert!(file.exists(), "{name}");
        let text = std::fs::read_to_string(&file).unwrap();
        let command: Vec<String> = if criteria {
            vec![
                "stability".into(),
                "vessels/coaster-stability.toml".into(),
                "--criteria".into(),
                file.display().to_string(),
            ]
        } else if scenario {
            vec![
                "pretrim".into(),
                "--scenario".into(),
                file.display().to_string(),
            ]
        } else if text.contains("[lightship]") {
            vec![
                "stability".into(),
                file.display().to_string(),
                "--heel".into(),
                "0:20:60".into(),
            ]
        } else if text.contains("[hydrodynamics") {
            vec!["periods".into(), file.display().to_string()]
        } else {
            vec!["restoring".into(), file.display().to_string()]
        };
        let shipped: Vec<String> = command
            .iter()
            .map(|a| a.replace(dir.path().to_str().unwrap(), "vessels"))
            .collect();
        let run = |args: &[String]| {
            let out = hydro()
                .args(args)
                .args(["--format", "json", "-q"])
                .output()
                .unwrap();
            assert!(
                matches!(out.status.code(), Some(0) | Some(1)),
                "{name} {args:?}: {}",
                String::from_utf8_lossy(&out.stderr)
            );
            let mut v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
            for key in ["vessel", "mesh"] {
                v.as_object_mut().unwrap().remove(key);
            }
            v
        };
        assert_eq!(run(&command), run(&shipped), "{name}");
    }
}

/// `-` reads standard input and gives the same report as the file, as TOML,
/// as JSON (sniffed by its `{`, or named by --input-format), for a vessel, a
/// loading condition and a scenario; a bad document on stdin is named `<stdin>`.
#[test]
fn standard_input_gives_the_same_output_as_the_file() {
    let same = |args: &[&str], file: &str, input: Vec<u8>, extra: &[&str]| {
        let from_file = hydro()
            .args(args)
            .arg(file)
            .args(["--format", "json", "-q"])
            .output()
            .unwrap();
        let from_stdin = hydro()
            .args(args)
            .arg("-")
            .args(extra)
            .args(["--format", "json", "-q"])
            .write_stdin(input)
            .output()
            .unwrap();
        assert!(
            from_file.status.success() || from_file.status.code() == Some(1),
            "{file}"
        );
        assert_eq!(
            from_file.status.code(),
            from_stdin.status.code(),
            "{file}: {}",
            String::from_utf8_lossy(&from_stdin.stderr)
        );
        let mut a: serde_json::Value = serde_json::from_slice(&from_file.stdout).unwrap();
        let mut b: serde_json::Value = serde_json::from_slice(&from_stdin.stdout).unwrap();
        for v in [&mut a, &mut b] {
            v.as_object_mut().unwrap().remove("mesh");
        }
        assert_eq!(a, b, "{file}");
    };
    for v in [
        "vessels/ship.toml",
        "vessels/box-barge.toml",
        "vessels/semisub-ballast.toml",
    ] {
        same(&["gm"], v, std::fs::read(v).unwrap(), &[]);
    }
    // The same vessel as JSON: sniffed, and named.
    let barge: toml::Value =
        toml::from_str(&std::fs::read_to_string("vessels/box-barge.toml").unwrap()).unwrap();
    let json = serde_json::to_vec(&barge).unwrap();
    same(&["restoring"], "vessels/box-barge.toml", json.clone(), &[]);
    same(
        &["restoring"],
        "vessels/box-barge.toml",
        json,
        &["--input-format", "json"],
    );
    // A loading condition (its mesh found from the working directory).
    let coaster = std::fs::read_to_string("vessels/coaster-stability.toml")
        .unwrap()
        .replace("\"meshes/", "\"vessels/meshes/");
    same(
        &["stability"],
        "vessels/coaster-stability.toml",
        coaster.into_bytes(),
        &[],
    );
    let out = hydro()
        .args(["gm", "-"])
        .write_stdin("name = \"x\"\nkind = \"boat\"\n")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&out.stderr).starts_with("hydro: error: <stdin>.toml:2"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Completion scripts and the manual page are printed and well formed.
#[test]
fn completions_and_manual_page() {
    for shell in ["bash", "zsh", "fish", "elvish", "powershell"] {
        let out = hydro().args(["completions", shell]).output().unwrap();
        assert!(out.status.success() && out.stdout.len() > 1000, "{shell}");
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(
            text.contains("periods") && text.contains("format"),
            "{shell}"
        );
    }
    let bash = hydro()
        .args(["completions", "bash"])
        .output()
        .unwrap()
        .stdout;
    let dir = tempfile::tempdir().unwrap();
    let script = dir.path().join("hydro.bash");
    std::fs::write(&script, bash).unwrap();
    let check = std::process::Command::new("bash")
        .arg("-n")
        .arg(&script)
        .status()
        .unwrap();
    assert!(check.success(), "bash -n rejects the completion script");
    let man = hydro().arg("man").output().unwrap();
    let man = String::from_utf8(man.stdout).unwrap();
    assert!(
        man.starts_with(".ie") || man.contains(".TH hydro 1"),
        "{}",
        &man[..200]
    );
    for page in [
        "hydro-periods",
        "hydro-stability",
        "hydro-export",
        "hydro-schema",
    ] {
        assert!(man.contains(&format!(".TH {page} 1")), "no page {page}");
    }
    assert!(man.contains("Examples:"), "the pages carry the examples");
    // One page a command into a folder: the same pages as the one document.
    let dir = tempfile::tempdir().unwrap();
    let out = hydro()
        .args(["man", "--dir"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut joined = String::new();
    let listed = String::from_utf8(out.stdout).unwrap();
    for file in listed.lines() {
        let page = std::fs::read_to_string(file).unwrap();
        let name = std::path::Path::new(file)
            .file_stem()
            .unwrap()
            .to_str()
            .unwrap();
        assert!(page.contains(&format!(".TH {name} 1")), "{file}");
        joined += &page;
    }
    assert_eq!(
        joined, man,
        "the folder's pages, in order, are the one document"
    );
}
