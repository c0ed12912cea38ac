//! Issue 20, "nothing silent": plausible mistakes (tonnes for kilograms, t/m³
//! for kg/m³), work that would not end in seconds, and usage errors each end
//! in one line naming the field or option, exit 2, at once.

mod common;

/// (exit code, stderr) of a run with the given arguments, its work bounded
/// ([`common::hydro_bounded`]).
fn bounded(args: &[&str]) -> (Option<i32>, String) {
    let (code, _, err) = common::hydro_bounded(args, common::CPU_SECONDS);
    (code, err)
}

fn refused_in_one_line(args: &[&str], needles: &[&str]) {
    let (code, err) = bounded(args);
    assert_eq!(code, Some(2), "{args:?}: {err}");
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "{args:?}: not one line: {err}"
    );
    for n in needles {
        assert!(err.contains(n), "{args:?}: '{n}' not in: {err}");
    }
}

/// Fossen's ship of coefficients (92 × 21 × 6 m, C_B 0.75) with its mass
/// written in the given way and a tank of the given density.
fn ship(mass: &str, tank_density: f64) -> tempfile::NamedTempFile {
    let text = format!(
        "name = \"ship\"\nkind = \"surface\"\n[particulars]\nlpp = 92.0\nbeam = 21.0\ndraft = 6.0\n{mass}\n\
         [gravity]\nz = -1.0\n[buoyancy]\nkb = 3.2\n[waterplane]\nc_wp = 0.85\nc_il = 0.7\n\
         [[tank]]\nname = \"ballast\"\nx = 0.0\ny = 0.0\nz = 2.0\nlength = 10.0\nbreadth = 10.0\nheight = 2.0\nvolume = 100.0\ndensity = {tank_density:?}\n"
    );
    let file = tempfile::Builder::new().suffix(".toml").tempfile().unwrap();
    std::fs::write(file.path(), text).unwrap();
    file
}

#[test]
fn a_mass_in_tonnes_where_kilograms_are_expected_is_refused() {
    // ∇ = C_B L B T = 8694 m³: ρ∇ = 8.91e6 kg, written as 8911 (tonnes meant).
    let right = ship("mass = 8.91135e6", 1025.0);
    let (code, _, err) = common::hydro_run(&["gm", right.path().to_str().unwrap()]);
    assert_eq!(code, Some(0), "{err}");
    assert!(!err.contains("warning"), "{err}");
    let tonnes = ship("mass = 8911.35", 1025.0);
    refused_in_one_line(
        &["gm", tonnes.path().to_str().unwrap()],
        &["particulars.mass", "C_B = 0.0008", "masses are in kg"],
    );
    // A volume given in litres is as far off, the other way.
    let litres = ship("volume = 8.694e6", 1025.0);
    refused_in_one_line(
        &["gm", litres.path().to_str().unwrap()],
        &["particulars.volume", "C_B"],
    );
    // Unusual but possible: a warning that names both numbers, exit 0.
    let light = ship("mass = 2.0e5", 1025.0);
    let (code, _, err) = common::hydro_run(&["gm", light.path().to_str().unwrap()]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        err.contains("warning") && err.contains("C_B = 0.0168"),
        "{err}"
    );
}

#[test]
fn a_density_in_tonnes_per_cubic_metre_is_refused() {
    let f = ship("mass = 8.91135e6", 1.025);
    refused_in_one_line(
        &["gm", f.path().to_str().unwrap()],
        &["tank[0].density", "1.025 kg/m³", "sea water 1025"],
    );
    let odd = ship("mass = 8.91135e6", 300.0);
    let (code, _, err) = common::hydro_run(&["gm", odd.path().to_str().unwrap()]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        err.contains("warning") && err.contains("tank[0].density = 300"),
        "{err}"
    );
}

#[test]
fn masses_a_hull_cannot_float_are_refused_at_once() {
    // The coaster's closed hull displaces 8991 t wholly submerged.
    refused_in_one_line(
        &[
            "hull",
            "vessels/meshes/coaster.gdf",
            "--mass",
            "3e7",
            "--cg",
            "0,0,-1",
            "--equilibrium",
        ],
        &["coaster.gdf", "cannot float"],
    );
    refused_in_one_line(
        &[
            "cross-curves",
            "vessels/coaster-stability.toml",
            "--displacements",
            "2000",
        ],
        &["coaster-stability.toml", "2.000 t", "2000t for tonnes"],
    );
    // A loading condition whose masses are 1e19 kg.
    let text = std::fs::read_to_string("vessels/coaster-stability.toml")
        .unwrap()
        .replacen("[lightship]", "[lightship]\n# heavy", 1);
    let heavy = regex_mass(&text, "1.0e19");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("heavy.toml");
    std::fs::write(&path, heavy).unwrap();
    std::fs::create_dir(dir.path().join("meshes")).unwrap();
    std::fs::copy(
        "vessels/meshes/coaster.gdf",
        dir.path().join("meshes/coaster.gdf"),
    )
    .unwrap();
    refused_in_one_line(
        &["stability", path.to_str().unwrap()],
        &["lightship.mass", "cannot float"],
    );
}

/// The vessel text with the lightship's mass replaced.
fn regex_mass(text: &str, mass: &str) -> String {
    let start = text.find("[lightship]").unwrap();
    let at = start + text[start..].find("mass").unwrap();
    let end = at + text[at..].find('\n').unwrap();
    format!("{}mass = {mass}{}", &text[..at], &text[end..])
}

#[test]
fn the_tonne_may_be_written_on_the_command_line() {
    let (code, tonnes, err) = common::hydro_run(&[
        "hull",
        "vessels/meshes/box-barge.gdf",
        "--mass",
        "2000t",
        "--cg",
        "0,0,0",
        "--equilibrium",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let (_, kilograms, _) = common::hydro_run(&[
        "hull",
        "vessels/meshes/box-barge.gdf",
        "--mass",
        "2e6",
        "--cg",
        "0,0,0",
        "--equilibrium",
        "--format",
        "json",
    ]);
    assert_eq!(tonnes, kilograms);
    refused_in_one_line(
        &[
            "hull",
            "vessels/meshes/box-barge.gdf",
            "--mass",
            "2000 tons",
        ],
        &["--mass", "6000t"],
    );
}

#[test]
fn work_that_would_not_end_in_seconds_is_refused_naming_its_option() {
    refused_in_one_line(
        &[
            "stability",
            "vessels/coaster-stability.toml",
            "--heel",
            "0:0.001:80",
        ],
        &["--heel", "80001 values", "at most 5000"],
    );
    refused_in_one_line(
        &[
            "periods",
            "vessels/tanker.toml",
            "--sweep",
            "gm_t=1:0.0001:10",
        ],
        &["--sweep", "at most 2000"],
    );
    refused_in_one_line(
        &[
            "hull",
            "vessels/meshes/coaster.gdf",
            "--drafts",
            "0.001:0.00001:10",
        ],
        &["--drafts", "at most 10000"],
    );
    let many: Vec<String> = (0..400).map(|i| format!("{}t", 2000 + i)).collect();
    let list = many.join(",");
    refused_in_one_line(
        &[
            "cross-curves",
            "vessels/coaster-stability.toml",
            "--displacements",
            &list,
        ],
        &["displacements × heels", "400 × 17"],
    );
    // A year of tanker decay: the step count is projected and refused.
    refused_in_one_line(
        &[
            "simulate",
            "vessels/tanker.toml",
            "--z",
            "1",
            "--duration",
            "3e7",
            "--output-step",
            "100",
            "--restoring",
            "linear",
        ],
        &["tanker.toml", "steps", "at most 2000000"],
    );
    refused_in_one_line(
        &[
            "simulate",
            "vessels/tanker.toml",
            "--force",
            "heave:1e6:1e308",
        ],
        &["--force", "OMEGA", "1e4"],
    );
}

#[test]
fn usage_errors_are_one_line_and_negative_ranges_parse() {
    for args in [
        vec!["restoring", "vessels/tanker.toml", "--z", "-inf"],
        vec!["restoring", "vessels/tanker.toml", "--bogus"],
        vec![
            "stability",
            "vessels/coaster-stability.toml",
            "--heel",
            "-80:10:0",
        ],
        vec!["nosuch"],
    ] {
        refused_in_one_line(&args, &["hydro: error:"]);
    }
    // A negative range reaches the range's own check, not clap's flag parser.
    refused_in_one_line(
        &[
            "stability",
            "vessels/coaster-stability.toml",
            "--heel",
            "-80:10:0",
        ],
        &["--heel <HEEL>", "expected at least 2 angles from 0°"],
    );
    let (code, _, err) = common::hydro_run(&[
        "response",
        "vessels/box-barge.toml",
        "--dof",
        "heave",
        "--ratios",
        "-1:0.5:2",
    ]);
    assert_eq!(code, Some(2));
    assert!(!err.contains("unexpected argument"), "{err}");
}

#[test]
fn echoed_values_are_cut() {
    let long = "1".repeat(100_000);
    let (code, _, err) = common::hydro_run(&[
        "stability",
        "vessels/coaster-stability.toml",
        "--heel",
        &long,
    ]);
    assert_eq!(code, Some(2));
    assert!(err.len() < 1000, "{} characters", err.len());
    let junk = format!("{long}:x");
    let (code, _, err) = common::hydro_run(&[
        "periods",
        "vessels/tanker.toml",
        "--sweep",
        &format!("gm_t={junk}"),
    ]);
    assert_eq!(code, Some(2));
    assert!(err.len() < 1000, "{} characters", err.len());
}

#[test]
fn extreme_option_values_are_refused_naming_the_option() {
    for (args, option) in [
        (
            vec!["restoring", "vessels/box-barge.toml", "--z", "1e308"],
            "--z",
        ),
        (
            vec!["restoring", "vessels/box-barge.toml", "--z", "-inf"],
            "--z",
        ),
        (
            vec![
                "hull",
                "vessels/meshes/box-barge.gdf",
                "--mass",
                "1e308",
                "--cg",
                "0,0,0",
            ],
            "--mass",
        ),
        (
            vec![
                "hull",
                "vessels/meshes/box-barge.gdf",
                "--mass",
                "1e-308",
                "--cg",
                "0,0,0",
            ],
            "--mass",
        ),
        (
            vec!["hull", "vessels/meshes/box-barge.gdf", "--g", "1e308"],
            "--g",
        ),
        (
            vec!["hull", "vessels/meshes/box-barge.gdf", "--rho", "1.025"],
            "--rho",
        ),
        (
            vec![
                "hull",
                "vessels/meshes/box-barge.gdf",
                "--kg",
                "nan",
                "--drafts",
                "1:1:3",
            ],
            "--kg",
        ),
        (
            vec![
                "response",
                "vessels/tanker.toml",
                "--dof",
                "roll",
                "--start",
                "-1e308",
            ],
            "--start",
        ),
        (
            vec![
                "response",
                "vessels/tanker.toml",
                "--dof",
                "roll",
                "--start",
                "inf",
            ],
            "--start",
        ),
        (
            vec!["gm", "vessels/ship.toml", "--gmt-min", "-1"],
            "--gmt-min",
        ),
        (
            vec!["simulate", "vessels/box-barge.toml", "--duration", "1e308"],
            "--duration",
        ),
    ] {
        refused_in_one_line(&args, &[option]);
    }
}

#[test]
fn a_run_whose_own_mass_contradicts_its_volume_is_named() {
    // The tanker's .frc mass entry written as 3.4e38 kg (the .out states ∇).
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("mss/tanker");
    std::fs::create_dir_all(&run).unwrap();
    for ext in ["1", "frc", "hst", "out", "pot", "gdf"] {
        let from = format!("vessels/mss/tanker/tanker.{ext}");
        if std::path::Path::new(&from).exists() {
            std::fs::copy(&from, run.join(format!("tanker.{ext}"))).unwrap();
        }
    }
    std::fs::copy("vessels/tanker.toml", dir.path().join("tanker.toml")).unwrap();
    let frc = run.join("tanker.frc");
    let text = std::fs::read_to_string(&frc)
        .unwrap()
        .replacen("94620210.00", "3.4e38", 1);
    std::fs::write(&frc, text).unwrap();
    let vessel = dir.path().join("tanker.toml");
    // The .frc's own translations disagree (M22 = M33 = 9.46e7 kg): named
    // there, before the mass meets the run's volume.
    refused_in_one_line(
        &["periods", vessel.to_str().unwrap()],
        &[
            "tanker.frc",
            "M11 = 3.4e38",
            "one mass in every translation",
        ],
    );
    // All three written so: against ρ∇ of the run's volume.
    let text = std::fs::read_to_string(&frc)
        .unwrap()
        .replace("94620210.00", "3.4e38");
    std::fs::write(&frc, text).unwrap();
    refused_in_one_line(
        &["periods", vessel.to_str().unwrap()],
        &["tanker.toml", "mss/tanker/tanker", "ρ∇"],
    );
}

/// A copy of the WEC-Sim sphere's WAMIT vessel with its text changed.
fn sphere_variant(dir: &std::path::Path, edit: impl Fn(&str) -> String) -> std::path::PathBuf {
    let status = std::process::Command::new("cp")
        .args(["-r", "vessels"])
        .arg(dir)
        .status()
        .unwrap();
    assert!(status.success());
    let text = std::fs::read_to_string("vessels/sphere-wamit.toml").unwrap();
    let path = dir.join("vessels/variant.toml");
    std::fs::write(&path, edit(&text)).unwrap();
    path
}

#[test]
fn a_frc_with_zero_radii_is_refused_unless_inertia_is_given() {
    let dir = tempfile::tempdir().unwrap();
    let without = sphere_variant(dir.path(), |t| {
        let (i, j) = (
            t.find("[inertia]").unwrap(),
            t.find("[hydrodynamics]").unwrap(),
        );
        format!("{}{}", &t[..i], &t[j..])
    });
    refused_in_one_line(
        &["periods", without.to_str().unwrap()],
        &["variant.toml", "inertia", "zero radii"],
    );
    // As shipped, with [inertia]: the inertia given is used.
    let (code, _, err) = common::hydro_run(&["periods", "vessels/sphere-wamit.toml"]);
    assert_eq!(code, Some(0), "{err}");
}

#[test]
fn the_vessel_files_mass_replaces_the_runs_in_its_mass_matrix() {
    // The tanker's own mass gives the run's numbers; 2 % more mass scales
    // M_RB (CG and radii kept), said in a note, and the heave period rises.
    let dir = tempfile::tempdir().unwrap();
    let copy = |mass: Option<f64>| {
        let text = std::fs::read_to_string("vessels/tanker.toml").unwrap();
        let text = match mass {
            Some(m) => text.replace("[particulars]\n", &format!("[particulars]\nmass = {m:?}\n")),
            None => text,
        };
        let p = dir
            .path()
            .join(format!("tanker-{}.toml", mass.unwrap_or(0.0)));
        std::fs::write(&p, text).unwrap();
        let link = dir.path().join("mss");
        if !link.exists() {
            std::os::unix::fs::symlink(std::fs::canonicalize("vessels/mss").unwrap(), link)
                .unwrap();
        }
        p
    };
    let heave = |p: &std::path::Path| {
        let (code, json, err) =
            common::hydro_run(&["periods", p.to_str().unwrap(), "--format", "json"]);
        assert_eq!(code, Some(0), "{err}");
        (
            json["decoupled"]["heave"]["T_s"].as_f64().unwrap(),
            json,
            err,
        )
    };
    let (t0, base, _) = heave(&copy(None));
    let run_mass = 94620210.0; // the .frc's M11
    let (t_same, same, err) = heave(&copy(Some(run_mass)));
    assert_eq!(same, base, "{err}");
    assert_eq!(t_same, t0);
    let (t1, _, err) = heave(&copy(Some(1.02 * run_mass)));
    assert!(
        err.contains("replaces the run's") && err.contains("warning"),
        "{err}"
    );
    assert!(t1 > t0, "{t1} vs {t0}");
}

#[test]
fn the_small_angle_restoring_beyond_small_angles_is_a_warning() {
    let (code, _, err) = common::hydro_run(&[
        "simulate",
        "vessels/box-barge.toml",
        "--phi",
        "100",
        "--restoring",
        "formulas",
    ]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        err.contains("warning: roll reaches") && err.contains("formulas"),
        "{err}"
    );
    let (code, _, err) = common::hydro_run(&["simulate", "vessels/box-barge.toml", "--phi", "10"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(!err.contains("warning"), "{err}");
}

#[test]
fn a_help_example_run_outside_the_checkout_points_to_hydro_example() {
    let dir = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(assert_cmd::cargo::cargo_bin!("hydro"))
        .current_dir(dir.path())
        .args(["periods", "vessels/tanker.toml"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("hydro example tanker --write DIR"), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
}

#[test]
fn extreme_values_of_every_numeric_option_end_in_seconds() {
    // Each numeric option of each command, given values no run can use or
    // that push it to its limits: never a signal, a panic or a hang; exit 2
    // is one line. (The mutation harness does the same for files.)
    const VALUES: [&str; 14] = [
        "nan",
        "inf",
        "-inf",
        "1e308",
        "-1e308",
        "1e-308",
        "0",
        "-0",
        "-1",
        "3.4e38",
        "1e6",
        "1e-9",
        "4294967295",
        "x",
    ];
    let runs: [(&[&str], &[&str]); 15] = [
        (
            &["restoring", "vessels/box-barge.toml"],
            &["--z", "--phi", "--theta"],
        ),
        (&["gm", "vessels/ship.toml"], &["--gmt-min", "--gml-min"]),
        (&["periods", "vessels/tanker.toml"], &["--start"]),
        (
            &["response", "vessels/box-barge.toml", "--dof", "heave"],
            &["--zeta", "--start"],
        ),
        (&["trim"], &["--z", "--phi", "--theta"]),
        (
            &["hull", "vessels/meshes/box-barge.gdf", "--cg", "0,0,0"],
            &["--z", "--phi", "--theta", "--mass", "--rho", "--g"],
        ),
        (
            &[
                "simulate",
                "vessels/box-barge.toml",
                "--restoring",
                "linear",
                "--z",
                "0.1",
            ],
            &[
                "--phi",
                "--duration",
                "--output-step",
                "--omega",
                "--rtol",
                "--roll-damping-quadratic",
            ],
        ),
        // Issue 33: the commands of waves and loading.
        (
            &["spectrum", "--type", "jonswap", "--hs", "4", "--tp", "10"],
            &["--hs", "--tp", "--gamma", "--g", "--omegas"],
        ),
        (
            &[
                "spectrum",
                "--type",
                "jonswap-fetch",
                "--wind",
                "20",
                "--fetch",
                "1e5",
            ],
            &["--wind", "--fetch"],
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
            &[
                "--hs",
                "--tp",
                "--heading",
                "--spreading",
                "--duration",
                "--gamma",
            ],
        ),
        (&["rao", "vessels/tanker.toml"], &["--heading", "--omegas"]),
        (
            &[
                "operability",
                "vessels/tanker.toml",
                "--scatter",
                "vessels/scatter-synthetic.csv",
                "--limit",
                "roll=6deg",
            ],
            &["--headings", "--duration", "--gamma"],
        ),
        (
            &["tanks", "vessels/tank-shapes.toml"],
            &["--heel", "--trim", "--step"],
        ),
        (
            &["stability", "vessels/coaster-stability.toml"],
            &["--heel"],
        ),
        (
            &[
                "simulate",
                "vessels/tanker.toml",
                "--waves",
                "jonswap:4:10:180",
            ],
            &["--components", "--duration", "--seed"],
        ),
    ];
    let mut count = 0;
    for (base, options) in runs {
        for option in options {
            for value in VALUES {
                let mut args: Vec<&str> = base.to_vec();
                args.extend([*option, value, "-q"]);
                let (code, err) = bounded(&args);
                assert!(matches!(code, Some(0..=2)), "{args:?}: {code:?} {err}");
                if code == Some(2) {
                    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
                    assert!(err.len() < 1000, "{args:?}: {err}");
                }
                count += 1;
            }
        }
    }
    eprintln!("extreme option values: {count} runs, 0 signals, none past its work bound");
}
