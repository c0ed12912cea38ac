//! `hydro bem` end to end (issue 35): a mesh in, a WAMIT run and a vessel
//! file out, read back by the other commands exactly; NEMOH's mesh of
//! WEC-Sim's sphere against WAMIT's coefficients for it; the low-frequency
//! heave force against ρ g A_wp; every refusal a one-line error, exit 2.

mod common;

use common::hydro_run as hydro;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn sphere_gdf() -> String {
    root()
        .join("vessels/meshes/sphere.gdf")
        .display()
        .to_string()
}

/// A fresh folder for a test's files.
fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hydro-bem-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `hydro bem MESH --out PREFIX ARGS…`: exit code, JSON, stderr.
fn bem(mesh: &str, prefix: &str, args: &[&str]) -> (Option<i32>, serde_json::Value, String) {
    let mut all = vec!["bem", mesh, "--out", prefix];
    all.extend(args);
    hydro(&all)
}

/// Rows `PER I J A B` of a WAMIT `.1` (B absent at PER = −1 and 0).
fn read_1(path: &Path) -> Vec<(f64, usize, usize, f64, Option<f64>)> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter_map(|l| {
            let v: Vec<&str> = l.split_whitespace().collect();
            let per: f64 = v.first()?.parse().ok()?;
            Some((
                per,
                v.get(1)?.parse().ok()?,
                v.get(2)?.parse().ok()?,
                v.get(3)?.parse().ok()?,
                v.get(4).and_then(|b| b.parse().ok()),
            ))
        })
        .collect()
}

/// A and B of `i, j` at period `per` (within 1e-4 s) of a `.1`.
fn coefficient(
    rows: &[(f64, usize, usize, f64, Option<f64>)],
    per: f64,
    i: usize,
    j: usize,
) -> (f64, f64) {
    let r = rows
        .iter()
        .find(|r| (r.0 - per).abs() < 1e-4 && r.1 == i && r.2 == j)
        .unwrap_or_else(|| panic!("no row {per} {i} {j}"));
    (r.3, r.4.unwrap_or(0.0))
}

#[test]
fn the_written_run_reads_back_as_a_vessel_file_pointing_at_it_does() {
    let dir = folder("readback");
    let prefix = dir.join("s");
    let (code, json, err) = bem(
        &sphere_gdf(),
        prefix.to_str().unwrap(),
        &[
            "--omegas",
            "0.2:0.2:1.6",
            "--headings",
            "0,90,180",
            "--format",
            "json",
        ],
    );
    assert_eq!(code, Some(0), "{err}");
    assert!(err.contains("a bare mesh: assumed mass ρ∇"), "{err}");
    let run = &json["run"];
    // The 16 × 32 sphere's 256 faces below the water, kept whole.
    assert_eq!(run["hull_panels"], 256, "{run}");
    assert!(run["lid_panels"].as_u64().unwrap() > 0);
    assert!(run["haskind_difference"].as_f64().unwrap() < 0.01, "{run}");
    for ext in ["1", "2", "3", "hst", "frc", "out", "toml", "gdf"] {
        assert!(
            dir.join(format!("s.{ext}")).is_file(),
            "s.{ext} not written"
        );
    }
    // The .1 has WAMIT's ω = 0 and ω = ∞ rows, then the 8 periods.
    let rows = read_1(&dir.join("s.1"));
    let periods: std::collections::BTreeSet<i64> =
        rows.iter().map(|r| (r.0 * 1e6).round() as i64).collect();
    assert_eq!(periods.len(), 10);
    assert!(periods.contains(&-1_000_000) && periods.contains(&0));
    // Those limits as the .1 holds them (A/ρ, WAMIT axes): a floating
    // hemisphere's heave at ω → ∞ and surge at ω → 0 are each half a
    // sphere's in unbounded fluid, ½ · ⅔πR³ (Lamb 1932, §92), R = 10 m;
    // within 1 % (the mesh is a 32-gon round).
    let half_sphere = 0.5 * 2.0 / 3.0 * PI * 1000.0;
    for (per, dof) in [(0.0, 3), (-1.0, 1)] {
        let (a, _) = coefficient(&rows, per, dof, dof);
        assert!(
            (a / half_sphere - 1.0).abs() < 0.01,
            "PER {per}: A{dof}{dof}/ρ = {a}, expected {half_sphere}"
        );
    }
    // A vessel file written by hand that points at the same files: every
    // command prints the same numbers on both.
    let companion = std::fs::read_to_string(dir.join("s.toml")).unwrap();
    let section = |name: &str| -> String {
        let from = companion.find(&format!("\n[{name}]")).unwrap();
        let rest = &companion[from + 1..];
        let end = rest[1..].find("\n[").map_or(rest.len(), |e| e + 1);
        rest[..end].to_string()
    };
    let by_hand = format!(
        "name = \"sphere.gdf\"\nkind = \"surface\"\n\n{}\n{}\n{}\n[hull]\nmesh = \"s.gdf\"\n\n[hydrodynamics]\nwamit = \"s\"\n",
        section("environment"),
        section("particulars"),
        section("buoyancy"),
    );
    let hand = dir.join("by-hand.toml");
    std::fs::write(&hand, by_hand).unwrap();
    let (p, h) = (prefix.with_extension("toml"), hand);
    for args in [
        vec!["periods"],
        vec!["rao", "--heading", "180"],
        vec![
            "motions",
            "--type",
            "jonswap",
            "--hs",
            "1",
            "--tp",
            "12",
            "--heading",
            "90",
        ],
    ] {
        let run = |vessel: &Path| {
            let mut a = vec![args[0], vessel.to_str().unwrap()];
            a.extend(&args[1..]);
            a.extend(["--format", "json"]);
            let (code, json, err) = hydro(&a);
            assert_eq!(code, Some(0), "{a:?}: {err}");
            json
        };
        let (a, b) = (run(&p), run(&h));
        assert_eq!(
            common::json_numbers(&a),
            common::json_numbers(&b),
            "{}: the companion and the hand-written file differ",
            args[0]
        );
    }
    // A second run to the same prefix replaces its own files; a file it
    // did not write is refused.
    let (code, _, err) = bem(
        &sphere_gdf(),
        prefix.to_str().unwrap(),
        &["--omegas", "1", "-q"],
    );
    assert_eq!(code, Some(0), "{err}");
    let other = dir.join("mine");
    std::fs::write(other.with_extension("toml"), "# my own vessel\n").unwrap();
    let (code, _, err) = bem(&sphere_gdf(), other.to_str().unwrap(), &["--omegas", "1"]);
    assert_eq!(code, Some(2));
    assert!(
        err.contains("mine.toml exists") && err.contains("--force"),
        "{err}"
    );
    assert_eq!(
        std::fs::read_to_string(other.with_extension("toml")).unwrap(),
        "# my own vessel\n"
    );
    assert!(
        !dir.join("mine.1").exists(),
        "nothing written when one file is refused"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_heave_force_of_a_long_wave_is_rho_g_times_the_waterplane_area() {
    // kR = 4e-4: the wave is the still surface rising, X3 = ρ g A_wp
    // (the .3 holds X/(ρ g) at ULEN = 1, so |X̄3| = A_wp); the waterline is
    // the regular 32-gon of radius 10 m. Within 0.1 %.
    let dir = folder("long-wave");
    let prefix = dir.join("s");
    let (code, _, err) = bem(
        &sphere_gdf(),
        prefix.to_str().unwrap(),
        &["--omegas", "0.02", "--headings", "180"],
    );
    assert_eq!(code, Some(0), "{err}");
    let text = std::fs::read_to_string(dir.join("s.3")).unwrap();
    let heave: f64 = text
        .lines()
        .map(|l| l.split_whitespace().collect::<Vec<_>>())
        .find(|v| v[2] == "3")
        .map(|v| v[3].parse().unwrap())
        .unwrap();
    let polygon = 0.5 * 32.0 * 100.0 * (2.0 * PI / 32.0).sin();
    assert!(
        (heave / polygon - 1.0).abs() < 1e-3,
        "|X̄3| = {heave}, A_wp = {polygon}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn nemoh_s_sphere_mesh_gives_wamit_s_coefficients_in_finite_depth() {
    // WEC-Sim's sphere (R = 5 m) in WAMIT's 50 m of water: NEMOH's mesh
    // (2500 panels, half given) solved here against WAMIT's 5000-panel run
    // of the same depth. Surge and heave (the translations do not depend on
    // the rotation centre, which WAMIT puts 2 m below the waterline) from
    // ω = 0.1 rad/s (Kh = 0.05, where A33 grows as ω → 0 in finite depth)
    // to 1.5 rad/s (Kh = 11.5, solved as deep water): within 1.5 % of
    // WAMIT's (measured 0.36–0.97 %, the meshes' difference: the same in
    // deep water).
    let dir = folder("wecsim");
    let prefix = dir.join("sphere");
    let data = root().join("tests/data/wecsim-sphere");
    let omegas = [0.1, 0.4, 0.7, 1.0, 1.5];
    let list = omegas.map(|w: f64| w.to_string()).join(",");
    let (code, json, err) = bem(
        data.join("sphere.dat").to_str().unwrap(),
        prefix.to_str().unwrap(),
        &[
            "--omegas",
            &list,
            "--headings",
            "0",
            "--depth",
            "50",
            "--format",
            "json",
        ],
    );
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(json["run"]["hull_panels"], 2500);
    assert_eq!(json["run"]["depth_m"], 50.0);
    assert!(
        err.contains("4 of 5 frequencies solved in finite depth"),
        "{err}"
    );
    assert!(json["run"]["haskind_difference"].as_f64().unwrap() < 0.01);
    assert!(json["run"]["far_field_difference"].as_f64().unwrap() < 0.01);
    let ours = read_1(&dir.join("sphere.1"));
    let wamit = read_1(&data.join("sphere.1"));
    // No ω = 0 row in finite depth (A33 is unbounded there); the ω = ∞ row
    // over the bed.
    assert!(
        ours.iter().all(|r| r.0 != -1.0),
        "an ω = 0 row in finite depth"
    );
    assert!(ours.iter().any(|r| r.0 == 0.0), "no ω = ∞ row");
    for omega in omegas {
        let per = 2.0 * PI / omega;
        for dof in [1, 3] {
            let (a, b) = coefficient(&ours, per, dof, dof);
            let (a_w, b_w) = coefficient(&wamit, per, dof, dof);
            assert!(
                (a / a_w - 1.0).abs() < 0.015,
                "ω {omega} A{dof}{dof}: {a} against WAMIT's {a_w}"
            );
            assert!(
                (b / b_w - 1.0).abs() < 0.015,
                "ω {omega} B{dof}{dof}: {b} against WAMIT's {b_w}"
            );
        }
    }
    let log = std::fs::read_to_string(dir.join("sphere.out")).unwrap();
    assert!(log.contains(" Water depth:        5e1 "), "{log}");
    // About WAMIT's own origin, the sphere's centre (`--about 0,0,2`,
    // z down): the rotations compare too. About its centre a sphere's
    // pressure has no moment, so A44, A55, A15 and their B are nearly 0 in
    // both runs (against A11 R² they would be 0.2 to 1 about CO): within
    // 1.5 % of A11 R² (B11 R²), R = 5 m; the translations as above; the
    // .out's XBODY is WAMIT's.
    let about = dir.join("about");
    let (code, json, err) = bem(
        data.join("sphere.dat").to_str().unwrap(),
        about.to_str().unwrap(),
        &[
            "--omegas",
            "0.4,1",
            "--headings",
            "0",
            "--depth",
            "50",
            "--about",
            "0,0,2",
            "--format",
            "json",
        ],
    );
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(json["about_point_m"], serde_json::json!([0.0, 0.0, 2.0]));
    let ours = read_1(&dir.join("about.1"));
    for omega in [0.4, 1.0] {
        let per = 2.0 * PI / omega;
        let (a11, b11) = coefficient(&wamit, per, 1, 1);
        for (i, j) in [(1, 1), (3, 3), (1, 5), (2, 4), (4, 4), (5, 5)] {
            let rotations = [i, j].iter().filter(|&&d| d > 3).count() as i32;
            let scale = 5.0_f64.powi(rotations);
            let (a, b) = coefficient(&ours, per, i, j);
            let (a_w, b_w) = coefficient(&wamit, per, i, j);
            assert!(
                (a - a_w).abs() < 0.015 * a11.abs().max(a_w.abs()) * scale,
                "ω {omega} A{i}{j} about the centre: {a} against WAMIT's {a_w}"
            );
            assert!(
                (b - b_w).abs() < 0.015 * b11.abs().max(b_w.abs()) * scale,
                "ω {omega} B{i}{j} about the centre: {b} against WAMIT's {b_w}"
            );
        }
    }
    let log = std::fs::read_to_string(dir.join("about.out")).unwrap();
    let wamit_log =
        std::fs::read_to_string(root().join("vessels/wecsim/sphere-wamit/sphere.out")).unwrap();
    let xbody = |text: &str| {
        text.lines()
            .find(|l| l.contains("XBODY ="))
            .map(str::trim)
            .map(String::from)
    };
    assert_eq!(xbody(&log), xbody(&wamit_log));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_short_wave_is_warned_of_by_its_frequency() {
    let dir = folder("short");
    let prefix = dir.join("s");
    let (code, _, err) = bem(
        &sphere_gdf(),
        prefix.to_str().unwrap(),
        &["--omegas", "0.5,4", "--headings", "0"],
    );
    assert_eq!(code, Some(0), "{err}");
    assert!(
        err.contains("warning: ω = 4 rad/s") && err.contains("not resolved"),
        "{err}"
    );
    assert!(!err.contains("ω = 0.5"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_runs_are_refused_in_one_line() {
    let dir = folder("refusals");
    let out = dir.join("x");
    let out = out.to_str().unwrap();
    let dry = dir.join("dry.gdf");
    // A box entirely above the water (file z up: from 1 to 3 m).
    let mut text = String::from("dry box\n1 9.81\n0 0\n6\n");
    let c = |x: f64, y: f64, z: f64| format!("{x} {y} {z}\n");
    for face in [
        [(0., 0., 1.), (0., 1., 1.), (1., 1., 1.), (1., 0., 1.)],
        [(0., 0., 3.), (1., 0., 3.), (1., 1., 3.), (0., 1., 3.)],
        [(0., 0., 1.), (1., 0., 1.), (1., 0., 3.), (0., 0., 3.)],
        [(0., 1., 1.), (0., 1., 3.), (1., 1., 3.), (1., 1., 1.)],
        [(0., 0., 1.), (0., 0., 3.), (0., 1., 3.), (0., 1., 1.)],
        [(1., 0., 1.), (1., 1., 1.), (1., 1., 3.), (1., 0., 3.)],
    ] {
        for (x, y, z) in face {
            text += &c(x, y, z);
        }
    }
    std::fs::write(&dry, &text).unwrap();
    // The same box lowered 2 m: wet from z = −1 to 1 m.
    let wet = dir.join("wet.gdf");
    let lowered: String = text
        .lines()
        .enumerate()
        .map(|(k, line)| {
            let v: Vec<f64> = line.split(' ').filter_map(|t| t.parse().ok()).collect();
            if k >= 4 && v.len() == 3 {
                format!("{} {} {}\n", v[0], v[1], v[2] - 2.0)
            } else {
                format!("{line}\n")
            }
        })
        .collect();
    std::fs::write(&wet, lowered).unwrap();
    let wet = wet.to_str().unwrap().to_string();
    let sphere = sphere_gdf();
    let vessel = root().join("vessels/barge-mesh.toml").display().to_string();
    let no_hull = root().join("vessels/box-barge.toml").display().to_string();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec![dry.to_str().unwrap()],
            "no part of the hull is under water",
        ),
        (
            vec![&sphere, "--depth", "5"],
            "below the hull's deepest point",
        ),
        (vec![&sphere, "--depth", "-3"], "expected `inf` or a depth"),
        (
            vec![&sphere, "--depth", "20", "--omegas", "0.01,0.5"],
            "ω²h/g ≥ 0.005 in finite depth",
        ),
        (vec![&sphere, "--max-memory", "0.001"], "--max-memory"),
        (vec![&sphere, "--omegas", "2,1"], "increasing"),
        (vec![&sphere, "--periods", "0"], "period"),
        (
            vec![&sphere, "--depth", "shallow"],
            "expected `inf` or a depth",
        ),
        (vec![&sphere, "--radii", "1,2"], "R44,R55,R66"),
        (vec!["-"], "standard input"),
        (vec![&vessel, "--mass", "1000"], "is for a bare mesh"),
        (vec![&no_hull], "hull: missing section"),
        (vec!["nowhere.gdf"], "nowhere.gdf"),
        // The wet box has no plane x = 0 (it lies from x = 0 to 1 m).
        (vec![&wet, "--symmetry", "yz"], "symmetry yz"),
        (
            vec![&sphere, "--symmetry", "xy"],
            "expected auto, none, xz, yz or xz,yz",
        ),
        (vec![&sphere, "--about", "centre"], "or co, or cg"),
        (vec![&sphere, "--about", "1,2"], "X,Y,Z in metres"),
        (vec![&sphere, "--about", "1e6,0,0"], "within 100 km of CO"),
        (vec![&sphere, "--about", "0,nan,0"], "finite numbers"),
    ];
    for (args, says) in cases {
        let mut a = vec!["bem"];
        a.extend(&args);
        a.extend(["--out", out]);
        let (code, _, err) = hydro(&a);
        assert_eq!(code, Some(2), "{a:?}: {err}");
        assert!(err.contains(says), "{a:?}: {err}");
        // One error line (the notes on what a bare mesh assumes may come first).
        assert_eq!(
            err.lines().filter(|l| l.contains("error")).count(),
            1,
            "{a:?}: {err}"
        );
        assert!(
            err.trim_end()
                .lines()
                .last()
                .unwrap()
                .starts_with("hydro: error: "),
            "{a:?}: {err}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_out_that_cannot_be_written_is_refused_before_the_solve() {
    let dir = folder("out");
    let sphere = sphere_gdf();
    let missing = dir.join("missing/x");
    let (code, _, err) = bem(&sphere, missing.to_str().unwrap(), &["--omegas", "1"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("does not exist: nothing solved"), "{err}");
    // A file of the run's names that no run wrote: refused, kept as it was.
    let foreign = dir.join("f.3");
    std::fs::write(&foreign, "my own notes\n").unwrap();
    let prefix = dir.join("f");
    let (code, _, err) = bem(&sphere, prefix.to_str().unwrap(), &["--omegas", "1"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("nothing solved or written") && err.contains("--force"),
        "{err}"
    );
    assert_eq!(std::fs::read_to_string(&foreign).unwrap(), "my own notes\n");
    assert!(!dir.join("f.1").exists());
    // Run twice to the same prefix: the second replaces the first's files.
    let own = dir.join("own");
    for _ in 0..2 {
        let (code, _, err) = bem(&sphere, own.to_str().unwrap(), &["--omegas", "1"]);
        assert_eq!(code, Some(0), "{err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn solving_by_the_sphere_s_planes_of_symmetry_writes_the_same_run() {
    // vessels/sphere.toml's mesh has both planes: `auto` finds them and
    // solves 4 systems of a quarter of the panels; `none` solves the whole.
    // The .1, .2 and .3 agree within 1e-9 of each file's largest value.
    let dir = folder("symmetry");
    let vessel = root().join("vessels/sphere.toml").display().to_string();
    let mut files = Vec::new();
    for (choice, planes) in [("auto", "xz,yz"), ("none", "none"), ("xz", "xz")] {
        let prefix = dir.join(choice);
        let (code, json, err) = bem(
            &vessel,
            prefix.to_str().unwrap(),
            &[
                "--omegas",
                "0.4,0.9",
                "--headings",
                "0,30,180",
                "--symmetry",
                choice,
                "--format",
                "json",
            ],
        );
        assert_eq!(code, Some(0), "{err}");
        assert_eq!(json["run"]["symmetry"], planes, "{json}");
        files.push(prefix);
    }
    // Every number of each row but the .2's and .3's phases (PER BETA I
    // MOD PHA RE IM: a component that is round-off has any phase).
    let numbers = |path: PathBuf| -> Vec<f64> {
        let excitation = path.extension().is_some_and(|e| e != "1");
        std::fs::read_to_string(path)
            .unwrap()
            .lines()
            .flat_map(|l| {
                l.split_whitespace()
                    .enumerate()
                    .filter(|(k, _)| !(excitation && *k == 4))
                    .map(|(_, t)| t.parse::<f64>().unwrap())
                    .collect::<Vec<_>>()
            })
            .collect()
    };
    for extension in ["1", "2", "3"] {
        let whole = numbers(files[1].with_extension(extension));
        let largest = whole.iter().map(|v| v.abs()).fold(0.0, f64::max);
        for reduced in [&files[0], &files[2]] {
            let split = numbers(reduced.with_extension(extension));
            assert_eq!(split.len(), whole.len());
            for (a, b) in whole.iter().zip(&split) {
                assert!(
                    (a - b).abs() <= 1e-9 * largest,
                    ".{extension}: {a} against {b}"
                );
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn in_long_waves_the_barge_rides_the_surface() {
    // As ω → 0 a free-floating body follows the wave: heave RAO → 1 and,
    // in head seas, pitch RAO → the wave slope k = ω²/g (rad per metre of
    // amplitude), surge RAO → 1. From the mesh of vessels/barge-mesh.toml
    // alone (flat panels, on which the one-point pressure integrates the
    // long wave's linear pressure exactly): heave within 1e-6, surge
    // within 1e-3, pitch within 1 % (measured 0.2 %).
    let dir = folder("long-waves");
    let prefix = dir.join("b");
    let vessel = root().join("vessels/barge-mesh.toml").display().to_string();
    let (code, _, err) = bem(
        &vessel,
        prefix.to_str().unwrap(),
        &["--omegas", "0.01,0.02", "--headings", "180"],
    );
    assert_eq!(code, Some(0), "{err}");
    let written = dir.join("b.toml").display().to_string();
    let (code, json, err) = hydro(&["rao", &written, "--heading", "180", "--format", "json"]);
    assert_eq!(code, Some(0), "{err}");
    let rows = json["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    for row in rows {
        let omega = row["omega_rad_s"].as_f64().unwrap();
        let slope_deg = (omega * omega / 9.81).to_degrees();
        let heave = row["heave_m_per_m"].as_f64().unwrap();
        let surge = row["surge_m_per_m"].as_f64().unwrap();
        let pitch = row["pitch_deg_per_m"].as_f64().unwrap();
        assert!((heave - 1.0).abs() < 1e-6, "ω {omega}: heave {heave}");
        assert!((surge - 1.0).abs() < 1e-3, "ω {omega}: surge {surge}");
        assert!(
            (pitch / slope_deg - 1.0).abs() < 0.01,
            "ω {omega}: pitch {pitch} deg/m against the slope {slope_deg}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// PER, BETA, I, mod, phase of a `.2` or `.3` row.
type ExcitationRow = (f64, f64, usize, f64, f64);

#[test]
fn the_run_log_holds_the_excitation_as_bemio_reads_it() {
    // WEC-Sim's BEMIO takes a WAMIT run's excitation from the `.out`: after
    // each period's coefficients, `HASKIND` and `DIFFRACTION EXCITING
    // FORCES AND MOMENTS`, a `Wave Heading (deg) :` line a heading, a
    // header, then `I mod phase` rows (its readWAMIT, blank lines dropped).
    // Read that way, the blocks hold the `.2`'s and `.3`'s rows exactly.
    let dir = folder("run-log");
    let prefix = dir.join("s");
    let vessel = root().join("vessels/sphere.toml").display().to_string();
    let (code, _, err) = bem(
        &vessel,
        prefix.to_str().unwrap(),
        &["--omegas", "0.5,0.9", "--headings", "0,60,180"],
    );
    assert_eq!(code, Some(0), "{err}");
    let text = std::fs::read_to_string(dir.join("s.out")).unwrap();
    let raw: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
    let mut period = f64::NAN;
    let mut read: std::collections::HashMap<&str, Vec<ExcitationRow>> = Default::default();
    let mut n = 0;
    while n < raw.len() {
        let line = raw[n];
        if let Some(rest) = line.trim().strip_prefix("Wave period (sec) =") {
            period = rest.split_whitespace().next().unwrap().parse().unwrap();
        }
        for (name, file) in [("HASKIND", "2"), ("DIFFRACTION", "3")] {
            if line.contains(&format!("{name} EXCITING FORCES AND MOMENTS")) {
                let mut i = n + 1;
                while i < raw.len() && raw[i].contains("Wave Heading") {
                    let beta: f64 = raw[i].split(':').nth(1).unwrap().trim().parse().unwrap();
                    i += 2;
                    while i < raw.len()
                        && !raw[i].contains("*****")
                        && !raw[i].contains("EXCITING FORCES")
                        && !raw[i].contains("Wave Heading")
                    {
                        let v: Vec<f64> = raw[i]
                            .split_whitespace()
                            .map(|t| t.parse().unwrap())
                            .collect();
                        read.entry(file).or_default().push((
                            period,
                            beta,
                            v[0] as usize,
                            v[1],
                            v[2],
                        ));
                        i += 1;
                    }
                }
                n = i - 1;
            }
        }
        n += 1;
    }
    for file in ["2", "3"] {
        let mut expected: Vec<ExcitationRow> =
            std::fs::read_to_string(dir.join(format!("s.{file}")))
                .unwrap()
                .lines()
                .map(|l| {
                    let v: Vec<f64> = l.split_whitespace().map(|t| t.parse().unwrap()).collect();
                    (v[0], v[1], v[2] as usize, v[3], v[4])
                })
                .collect();
        let mut got = read.remove(file).unwrap_or_default();
        let key = |r: &ExcitationRow| (-r.0, r.1, r.2);
        expected.sort_by(|a, b| key(a).partial_cmp(&key(b)).unwrap());
        got.sort_by(|a, b| key(a).partial_cmp(&key(b)).unwrap());
        assert_eq!(got.len(), 2 * 3 * 6, ".{file}");
        assert_eq!(got, expected, ".{file}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The largest differences between `hydro bem` on a WEC-Sim Capytaine
/// run's own mesh and the run's dataset (read by hydro's Capytaine reader
/// and written by `hydro export`) at `omegas`: of every A and B, relative
/// to its DOF pair's largest over `omegas`, and of every X, relative to its
/// DOF's largest; each with where.
struct CapytaineRun<'a> {
    folder: &'a str,
    mesh: &'a str,
    dataset: &'a str,
    /// The run's centre of buoyancy (m below the waterline).
    buoyancy_z: f64,
    bem_args: &'a [&'a str],
    omegas: &'a [f64],
}

fn against_capytaine(run: &CapytaineRun) -> ((f64, String), (f64, String)) {
    let dir = folder(run.folder);
    let data = root().join("tests/data").join(run.folder);
    let list = run
        .omegas
        .iter()
        .map(|w| w.to_string())
        .collect::<Vec<_>>()
        .join(",");
    let mut args = vec!["--omegas", &list, "--headings", "0"];
    args.extend(run.bem_args);
    let (code, _, err) = bem(
        data.join(run.mesh).to_str().unwrap(),
        dir.join("h").to_str().unwrap(),
        &args,
    );
    assert_eq!(code, Some(0), "{err}");
    let vessel = dir.join("capytaine.toml");
    std::fs::write(
        &vessel,
        format!(
            "name = \"capytaine\"\nkind = \"surface\"\n[gravity]\nz = 0.0\n[buoyancy]\nz = {:?}\n\
             [hydrodynamics]\ncapytaine = {:?}\nrotation_centre = [0.0, 0.0, 0.0]\n",
            run.buoyancy_z,
            data.join(run.dataset).display().to_string()
        ),
    )
    .unwrap();
    let (code, _, err) = hydro(&[
        "export",
        vessel.to_str().unwrap(),
        "--to",
        "wamit",
        "--out",
        dir.join("c").to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{err}");
    let (ours, theirs) = (read_1(&dir.join("h.1")), read_1(&dir.join("c.1")));
    let pers: Vec<f64> = run.omegas.iter().map(|w| 2.0 * PI / w).collect();
    // A pair a file leaves out is zero at every period there.
    let entry = |rows: &[(f64, usize, usize, f64, Option<f64>)], per: f64, i, j, part| {
        rows.iter()
            .find(|r| (r.0 - per).abs() < 1e-4 && r.1 == i && r.2 == j)
            .map_or(0.0, |r| if part == 0 { r.3 } else { r.4.unwrap_or(0.0) })
    };
    let mut worst: (f64, String) = (0.0, String::new());
    for part in 0..2 {
        let largest = |i, j| {
            pers.iter()
                .map(|&p| entry(&theirs, p, i, j, part).abs())
                .fold(0.0, f64::max)
        };
        let overall = (1..=6).map(|k| largest(k, k)).fold(0.0, f64::max);
        for i in 1..=6 {
            for j in 1..=6 {
                let scale = largest(i, j);
                if scale < 1e-3 * largest(i, i).max(largest(j, j)) || scale < 1e-6 * overall {
                    continue; // zero by symmetry: round-off on both sides
                }
                for &p in &pers {
                    let gap =
                        (entry(&ours, p, i, j, part) - entry(&theirs, p, i, j, part)).abs() / scale;
                    if gap > worst.0 {
                        worst = (gap, format!("{}{i}{j} at T = {p:.3} s", ["A", "B"][part]));
                    }
                }
            }
        }
    }
    let (ours, theirs) = (read_3(&dir.join("h.3")), read_3(&dir.join("c.3")));
    let mut worst_x: (f64, String) = (0.0, String::new());
    let at = |rows: &[(f64, usize, (f64, f64))], per: f64, dof| {
        rows.iter()
            .find(|r| (r.0 - per).abs() < 1e-4 && r.1 == dof)
            .map_or((0.0, 0.0), |r| r.2)
    };
    let largest = |dof| {
        pers.iter()
            .map(|&p| at(&theirs, p, dof))
            .map(|(re, im)| re.hypot(im))
            .fold(0.0, f64::max)
    };
    let overall = (1..=6).map(largest).fold(0.0, f64::max);
    for dof in 1..=6 {
        let at = |rows: &[(f64, usize, (f64, f64))], per: f64| at(rows, per, dof);
        let scale = largest(dof);
        if scale < 1e-3 * overall {
            continue; // zero by symmetry (sway, roll, yaw at heading 0)
        }
        for &p in &pers {
            let ((a, b), (c, d)) = (at(&ours, p), at(&theirs, p));
            let gap = (a - c).hypot(b - d) / scale;
            if gap > worst_x.0 {
                worst_x = (gap, format!("X{dof} at T = {p:.3} s"));
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    (worst, worst_x)
}

/// Rows `PER I (Re X̄, Im X̄)` of a WAMIT `.3` at heading 0.
fn read_3(path: &Path) -> Vec<(f64, usize, (f64, f64))> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter_map(|l| {
            let v: Vec<f64> = l
                .split_whitespace()
                .map(|t| t.parse().ok())
                .collect::<Option<_>>()?;
            (v.len() == 7 && v[1] == 0.0).then(|| (v[0], v[2] as usize, (v[5], v[6])))
        })
        .collect()
}

#[test]
fn wecsim_s_capytaine_cylinder_is_matched_on_its_own_mesh() {
    // WEC-Sim's Capytaine run of a floating cylinder (R = 0.35 m, draught
    // 0.63 m, 1008 panels, 50 m of water, ρ = 1000) at ω = 1 (finite
    // depth), 3, 5 and 7 rad/s (below the first irregular frequency, 8.2
    // rad/s). Every A and B of a DOF pair within 3 % of that pair's largest
    // (measured 2.5 %: the difference is Capytaine's mesh error, which its
    // own refinement closes, docs/bem.md); X within 3 % of its DOF's largest.
    let ((worst, at), (worst_x, at_x)) = against_capytaine(&CapytaineRun {
        folder: "wecsim-cylinder",
        mesh: "cylinder.dat",
        dataset: "cylinder_hydrodynamics.nc",
        buoyancy_z: 0.315,
        bem_args: &["--depth", "50", "--rho", "1000"],
        omegas: &[1.0, 3.0, 5.0, 7.0],
    });
    eprintln!(
        "cylinder against Capytaine: A, B worst {:.2} % ({at}); X {:.2} % ({at_x})",
        100.0 * worst,
        100.0 * worst_x
    );
    assert!(worst < 0.03, "{:.2} % at {at}", 100.0 * worst);
    assert!(worst_x < 0.03, "{:.2} % at {at_x}", 100.0 * worst_x);
}

#[test]
fn wecsim_s_capytaine_ellipsoid_is_matched_on_its_own_mesh() {
    // WEC-Sim's Capytaine run of a floating oblate spheroid (semi-axes
    // 4.5, 4.5, 1.8 m, its centre on the waterline, 2500 panels, deep
    // water, ρ = 1000) at eight of the run's frequencies from 0.51 to
    // 5.01 rad/s, across its first irregular frequencies (both codes use a
    // lid). Every A and B within 2.5 % of its pair's largest (measured
    // 1.8 %, B11 at ω = 2.01, hydro's below Capytaine's throughout as for
    // the cylinder); X within 2.5 % of its DOF's largest.
    let ((worst, at), (worst_x, at_x)) = against_capytaine(&CapytaineRun {
        folder: "wecsim-ellipsoid",
        mesh: "ellipsoid.dat",
        dataset: "ellipsoid_hydrodynamics.nc",
        buoyancy_z: 0.6745,
        bem_args: &["--rho", "1000"],
        omegas: &[0.51, 0.99, 1.5, 2.01, 2.49, 3.0, 3.99, 5.01],
    });
    eprintln!(
        "ellipsoid against Capytaine: A, B worst {:.2} % ({at}); X {:.2} % ({at_x})",
        100.0 * worst,
        100.0 * worst_x
    );
    assert!(worst < 0.025, "{:.2} % at {at}", 100.0 * worst);
    assert!(worst_x < 0.025, "{:.2} % at {at_x}", 100.0 * worst_x);
}

#[test]
fn panels_too_coarse_for_the_gap_over_the_bed_are_warned_of() {
    // The barge mesh's bottom panels (up to 7.2 m across) 0.5 m above the
    // bed: warned, and solved; in 20 m of water nothing is said.
    let dir = folder("gap");
    let barge = root().join("vessels/barge-mesh.toml").display().to_string();
    let (code, _, err) = bem(
        &barge,
        dir.join("a").to_str().unwrap(),
        &["--depth", "3.5", "--omegas", "0.5", "--headings", "180"],
    );
    assert_eq!(code, Some(0), "{err}");
    assert!(
        err.contains("warning: --depth 3.5:") && err.contains("0.500 m above the bed"),
        "{err}"
    );
    let (code, _, err) = bem(
        &barge,
        dir.join("b").to_str().unwrap(),
        &["--depth", "20", "--omegas", "0.5", "--headings", "180"],
    );
    assert_eq!(code, Some(0), "{err}");
    assert!(!err.contains("above the bed"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
