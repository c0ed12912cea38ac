//! Natural periods against the shipped WAMIT data and the numbers of
//! shared/data/mss/README.md (an independent re-implementation of MSS
//! `natfrequency`), and WAMIT input errors.

mod common;

use assert_cmd::Command;
use hydro::input::vessel_file::load_vessel;
use hydro::physics::Vector3;
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use hydro::physics::motion::periods::{
    OSCILLATING_DOFS, OscillationProblem, coupled_modes, decoupled_mode, mode_nearest,
};
use proptest::prelude::*;
use std::path::{Path, PathBuf};

fn vessels() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("vessels")
}

fn problem(name: &str) -> OscillationProblem {
    let loaded = load_vessel(&vessels().join(name)).unwrap();
    let g = restoring_matrix(&loaded.vessel).unwrap();
    OscillationProblem::new(&g, loaded.dynamics.as_ref().unwrap())
}

fn cf(p: &OscillationProblem) -> Vector3<f64> {
    // LCF = −C35/C33 (shared/data/mss/README.md); the tanker is port-starboard symmetric.
    Vector3::new(-p.restoring[(2, 4)] / p.restoring[(2, 2)], 0.0, 0.0)
}

fn decoupled(p: &OscillationProblem, at: &Vector3<f64>) -> [f64; 3] {
    let q = p.about_point(at);
    OSCILLATING_DOFS.map(|d| decoupled_mode(&q, d, 0.5).unwrap().period)
}

fn coupled(p: &OscillationProblem) -> [f64; 3] {
    let modes = coupled_modes(p).unwrap();
    assert_eq!(modes.len(), 3, "{modes:?}");
    OSCILLATING_DOFS.map(|d| mode_nearest(&modes, d, 0.5).unwrap().period)
}

fn assert_close(got: [f64; 3], want: [f64; 3], tol: f64, what: &str) {
    for k in 0..3 {
        assert!(
            (got[k] - want[k]).abs() <= tol,
            "{what} [{k}]: {} vs {} (±{tol})",
            got[k],
            want[k]
        );
    }
}

#[test]
fn tanker_periods() {
    let p = problem("tanker.toml");
    let at_cf = cf(&p);
    assert!((at_cf.x + 3.122).abs() < 5e-4, "LCF = {}", at_cf.x);
    assert_close(
        decoupled(&p, &at_cf),
        [9.667, 12.852, 9.145],
        0.002,
        "tanker decoupled about CF",
    );
    assert!(
        (decoupled(&p, &Vector3::zeros())[2] - 9.112).abs() <= 0.002,
        "pitch about CO"
    );
    assert_close(coupled(&p), [9.823, 12.450, 8.928], 0.002, "tanker coupled");
    // The lecture notes' values come from an earlier data set: within 0.03 s.
    assert_close(
        decoupled(&p, &at_cf),
        [9.68, 12.84, 9.14],
        0.03,
        "notes decoupled",
    );
    assert_close(coupled(&p), [9.83, 12.45, 8.95], 0.03, "notes coupled");
}

#[test]
fn semisub_periods() {
    let p = problem("semisub.toml");
    assert_close(
        decoupled(&p, &cf(&p)),
        [21.972, 42.319, 40.471],
        0.002,
        "semisub decoupled",
    );
    assert_close(
        coupled(&p),
        [21.972, 41.592, 40.312],
        0.002,
        "semisub coupled",
    );
}

#[test]
fn constant_added_mass_box_barge_closed_form() {
    // T = 2π √((m + A)/C) per DOF, with A = κ m R² from the file (κ33 = 1, κ44 = 0.2, κ55 = 1).
    let p = problem("box-barge.toml");
    let (m, rho_g): (f64, f64) = (1025.0 * 10_000.0, 1025.0 * 9.81);
    let two_pi = std::f64::consts::TAU;
    let heave = two_pi * (2.0 * m / (rho_g * 2000.0)).sqrt();
    // About CO (the waterline, 1 m below the CG) the rigid-body inertia gains m z_g².
    let (c44, c55) = (
        rho_g * 10_000.0 * (20.0 / 3.0 - 3.5),
        rho_g * 10_000.0 * (500.0 / 3.0 - 3.5),
    );
    let roll = two_pi * ((m * 50.0 + 0.2 * m * 49.0) / c44).sqrt();
    let pitch = two_pi * ((m * 626.0 + m * 625.0) / c55).sqrt();
    assert_close(
        decoupled(&p, &Vector3::zeros()),
        [heave, roll, pitch],
        1e-9,
        "box barge decoupled",
    );
    // Coupled, surge and sway are free and take the CG's height out: I about the CG.
    let roll = two_pi * (1.2 * m * 49.0 / c44).sqrt();
    let pitch = two_pi * (2.0 * m * 625.0 / c55).sqrt();
    assert_close(coupled(&p), [heave, roll, pitch], 1e-9, "box barge coupled");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    /// Coupled periods do not depend on the origin (1e-6 relative).
    #[test]
    fn coupled_periods_do_not_depend_on_the_origin(x in -100.0f64..100.0, y in -20.0f64..20.0, z in -15.0f64..15.0) {
        let p = problem("tanker.toml");
        let base = coupled(&p);
        let moved = coupled(&p.about_point(&Vector3::new(x, y, z)));
        for k in 0..3 {
            prop_assert!((moved[k] - base[k]).abs() <= 1e-6 * base[k], "{} vs {}", moved[k], base[k]);
        }
    }
}

#[test]
fn cli_json_has_the_documented_shape() {
    let out = Command::cargo_bin("hydro")
        .unwrap()
        .args(["periods", "vessels/tanker.toml", "--format", "json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let t = v["decoupled"]["roll"]["T_s"].as_f64().unwrap();
    assert!((t - 12.852).abs() < 0.002);
    assert!(v["coupled"][2]["omega_rad_s"].as_f64().unwrap() > 0.0);
}

/// Copies the tanker's WAMIT files into a temporary folder, lets `edit` change
/// one of them, and runs `hydro periods` on the copy.
fn run_with_edit(ext: &str, edit: impl Fn(&str) -> String) -> (Option<i32>, String) {
    let dir = tempfile::tempdir().unwrap();
    let src = vessels().join("mss/tanker");
    for e in ["1", "hst", "frc", "out"] {
        let text = std::fs::read_to_string(src.join(format!("tanker.{e}"))).unwrap();
        let text = if e == ext { edit(&text) } else { text };
        std::fs::write(dir.path().join(format!("tanker.{e}")), text).unwrap();
    }
    let vessel = dir.path().join("t.toml");
    std::fs::write(&vessel, "name = \"t\"\nkind = \"surface\"\ntype = \"tanker\"\n[particulars]\nlpp = 246.0\nbeam = 46.0\ndraft = 10.0\n[hydrodynamics]\nwamit = \"tanker\"\n").unwrap();
    let out = Command::cargo_bin("hydro")
        .unwrap()
        .arg("periods")
        .arg(&vessel)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn replace_line(text: &str, line: usize, with: &str) -> String {
    text.lines()
        .enumerate()
        .map(|(i, l)| {
            if i + 1 == line {
                with.to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn bad_wamit_files_name_file_and_line() {
    type Edit = Box<dyn Fn(&str) -> String>;
    let cases: Vec<(&str, Edit, &str)> = vec![
        (
            "1",
            Box::new(|t: &str| {
                let mut s = t[..t.len() - 30].to_string();
                s.push('\n');
                s
            }),
            "tanker.1:1080",
        ),
        (
            "1",
            Box::new(|t: &str| replace_line(t, 50, "  0.105000E+01     3     3  abc  1.0")),
            "tanker.1:50: field 4",
        ),
        (
            "1",
            Box::new(|t: &str| {
                let l = t.lines().nth(40).unwrap().to_string();
                replace_line(t, 42, &l)
            }),
            "tanker.1:42: duplicated row",
        ),
        (
            "1",
            Box::new(|t: &str| {
                t.lines()
                    .filter(|l| !l.trim_start().starts_with("-0.1"))
                    .collect::<Vec<_>>()
                    .join("\n")
            }),
            "PER = -1",
        ),
        (
            "1",
            Box::new(|t: &str| {
                t.lines()
                    .filter(|l| !l.trim_start().starts_with("0.000000E+00"))
                    .collect::<Vec<_>>()
                    .join("\n")
            }),
            "PER = 0",
        ),
        (
            "1",
            Box::new(|t: &str| replace_line(t, 50, "  0.105000E+01     7     3  1.0  1.0")),
            "tanker.1:50: DOF index 7",
        ),
        (
            "1",
            // Its own row (line 44, A33 = 1.89e5) made −1: beyond the 1e-6 of
            // the translational scale allowed for round-off.
            Box::new(|t: &str| replace_line(t, 44, "  0.105000E+01     3     3  -1.0  1.0")),
            "tanker.1:44: diagonal added mass A33",
        ),
        (
            "frc",
            Box::new(|t: &str| t.lines().take(12).collect::<Vec<_>>().join("\n")),
            "tanker.frc:12: file ends early",
        ),
    ];
    for (ext, edit, expected) in cases {
        let (code, stderr) = run_with_edit(ext, edit);
        assert_eq!(code, Some(2), "{expected}: {stderr}");
        assert!(
            stderr.contains(expected),
            "expected '{expected}' in: {stderr}"
        );
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    }
}

#[test]
fn missing_wamit_file_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let vessel = dir.path().join("t.toml");
    std::fs::write(
        &vessel,
        "name = \"t\"\nkind = \"surface\"\n[hydrodynamics]\nwamit = \"nothing/here\"\n",
    )
    .unwrap();
    let out = Command::cargo_bin("hydro")
        .unwrap()
        .arg("periods")
        .arg(&vessel)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("nothing/here.1 does not exist") && stderr.contains("hydrodynamics.wamit"),
        "{stderr}"
    );
}

#[test]
fn every_sweep_row_keeps_its_coupled_modes() {
    // Issue 20: at r44 = 0.3 m the box barge's rows showed "-" in every
    // coupled column, silently. Each row now has them; the one at 0.3 lies on
    // the smooth curve through its neighbours (cubic extrapolation from
    // 0.32, 0.34, 0.36, 0.38: error O(h⁴)).
    let (code, json, err) = common::hydro_run(&[
        "periods",
        "vessels/box-barge.toml",
        "--sweep",
        "r44=0.3:0.02:0.38",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let rows = json["rows"].as_array().unwrap();
    let roll: Vec<f64> = rows
        .iter()
        .map(|r| {
            r["T_roll_coupled_s"]
                .as_f64()
                .expect("a coupled roll period")
        })
        .collect();
    let extrapolated = 4.0 * roll[1] - 6.0 * roll[2] + 4.0 * roll[3] - roll[4];
    assert!(
        (roll[0] - extrapolated).abs() < 1e-5 * roll[0],
        "{} vs {extrapolated}",
        roll[0]
    );
}
