//! ShipX/VERES (issue 11): the MSS supply vessel's `.re7` against the run's own
//! data check (`input.hyd`) and against periods computed here from the file's
//! numbers by a second, plain reading.

use assert_cmd::Command;
use hydro::input::vessel_file::load_vessel;
use hydro::physics::Vector3;
use hydro::physics::frames::{matrix_about_origin, matrix_about_point};
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use std::path::Path;

fn supply() -> hydro::input::vessel_file::LoadedVessel {
    load_vessel(Path::new("vessels/supply.toml")).unwrap()
}

#[test]
fn supply_vessel_matches_its_own_data_check() {
    let l = supply();
    let v = &l.vessel;
    let d = l.dynamics.as_ref().unwrap();
    // input.hyd: displacement 6362.21 t, KB 3.334, VCG 7.300, LCB = LCG 36.014 m
    // from the aft perpendicular (Lpp/2 − 36.014 = −5.386 m), GM_T 2.144,
    // GM_L 103.628 m, r44 6.72, r55 = r66 = 20.7 m (rounded as printed there).
    assert!((v.mass / 6362.21e3 - 1.0).abs() < 1e-6);
    assert!((v.centre_of_gravity - Vector3::new(-5.386, 0.0, 6.0 - 7.3)).norm() < 1e-3);
    let cb = v.centre_of_buoyancy.unwrap();
    assert!(
        (cb - Vector3::new(36.014 - 41.4, 0.0, 6.0 - 3.334)).norm() < 1e-3,
        "{cb}"
    );
    let g = restoring_matrix(v).unwrap();
    let rho_g_vol = v.mass * v.environment.g;
    // VERES's GM values are its C44, C55 about its origin, on the waterline above the CG.
    let at_origin = matrix_about_point(&g, &Vector3::new(-5.38592, 0.0, 0.0));
    assert!(
        (at_origin[(3, 3)] / rho_g_vol - 2.144).abs() < 5e-4,
        "{}",
        at_origin[(3, 3)] / rho_g_vol
    );
    assert!(
        (at_origin[(4, 4)] / rho_g_vol - 103.628).abs() < 5e-4,
        "{}",
        at_origin[(4, 4)] / rho_g_vol
    );
    // Radii of gyration about the CG from the mass matrix about CO.
    let m_cg = matrix_about_point(&d.rigid_body_mass, &v.centre_of_gravity);
    for (k, r) in [(3, 6.72), (4, 20.7), (5, 20.7)] {
        let radius = (m_cg[(k, k)] / v.mass).sqrt();
        assert!((radius - r).abs() < 5e-3, "r{}{}: {radius}", k + 1, k + 1);
    }
    // And back: the mass matrix about CO moved to CO again is itself.
    let back = matrix_about_origin(&m_cg, &v.centre_of_gravity);
    assert!((back - d.rigid_body_mass).norm() < 1e-6 * d.rigid_body_mass.norm());
}

/// The `.re7` read plainly here: whitespace tokens by line, blocks counted.
fn plain_re7() -> (Vec<f64>, Vec<[f64; 2]>, [f64; 2], [f64; 2]) {
    let text = std::fs::read_to_string("vessels/mss/supply/input.re7").unwrap();
    let lines: Vec<Vec<f64>> = text
        .lines()
        .skip(6)
        .map(|l| {
            l.split_whitespace()
                .map(|t| t.parse::<f64>().unwrap())
                .collect()
        })
        .collect();
    let counts = &lines[4]; // after rho g / LBT / LCG VCG / version
    let (nhead, nfreq) = (counts[1] as usize, counts[2] as usize);
    let mrb = &lines[5..11];
    let mut at = 11 + 1; // the speed line
    let (mut omega, mut a) = (Vec::new(), Vec::new());
    let mut c = [0.0; 2];
    for _ in 0..nhead {
        let heading = lines[at][0];
        at += 1;
        for _ in 0..nfreq {
            let w = lines[at][0];
            // A, then the additional A (version 2) that VERES's motions add.
            let am = &lines[at + 1..at + 7];
            let additional = &lines[at + 7..at + 13];
            let cm = &lines[at + 25..at + 31];
            if heading == 90.0 {
                omega.push(w);
                a.push([am[2][2] + additional[2][2], am[3][3] + additional[3][3]]);
                c = [cm[2][2], cm[3][3]];
            }
            at += 38;
        }
    }
    (omega, a, [mrb[2][2], mrb[3][3]], c)
}

#[test]
fn decoupled_heave_and_roll_periods_equal_a_second_reading_of_the_re7() {
    let (omega, a, m, c) = plain_re7();
    assert_eq!(omega.len(), 36);
    // ω² = C / (M + A(ω)), A linear in ω between rows, by bisection over each row
    // interval (heave and roll do not change with a shift of the reference point
    // along x, so the VERES origin's values serve).
    let root = |k: usize| {
        let f = |w: f64| {
            let j = omega.partition_point(|&o| o <= w).clamp(1, omega.len() - 1);
            let t = (w - omega[j - 1]) / (omega[j] - omega[j - 1]);
            let added = a[j - 1][k] * (1.0 - t) + a[j][k] * t;
            w * w * (m[k] + added) - c[k]
        };
        let (mut lo, mut hi) = (omega[0], omega[omega.len() - 1]);
        assert!(f(lo) < 0.0 && f(hi) > 0.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if f(mid) < 0.0 { lo = mid } else { hi = mid }
        }
        2.0 * std::f64::consts::PI / (0.5 * (lo + hi))
    };
    let out = Command::cargo_bin("hydro")
        .unwrap()
        .args(["periods", "vessels/supply.toml", "--format", "json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for (k, dof) in [(0, "heave"), (1, "roll")] {
        let t = v["decoupled"][dof]["T_s"].as_f64().unwrap();
        let expected = root(k);
        assert!(
            (t / expected - 1.0).abs() < 1e-6,
            "{dof}: {t} vs {expected}"
        );
    }
}

#[test]
fn bad_veres_runs_are_refused_naming_the_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("run")).unwrap();
    let re7 = std::fs::read_to_string("vessels/mss/supply/input.re7").unwrap();
    std::fs::copy(
        "vessels/mss/supply/input.hyd",
        dir.path().join("run/input.hyd"),
    )
    .unwrap();
    let vessel = std::fs::read_to_string("vessels/supply.toml")
        .unwrap()
        .replace("mss/supply/input.re7", "run/input.re7");
    std::fs::write(dir.path().join("v.toml"), vessel).unwrap();
    let lines: Vec<&str> = re7.lines().collect();
    let cases: Vec<(String, &str)> = vec![
        (lines[..5000].join("\n"), "file ends early"),
        (re7.replacen("0.10250000E+04", "-0.1025E+04", 1), "rho"),
        (
            re7.replacen("0.63622085E+07", "nonsense", 1),
            "input.re7:12:",
        ),
        (
            re7.replacen("     1    19    36     6", "     1    19    36     5", 1),
            "NDOF",
        ),
    ];
    for (text, expect) in cases {
        std::fs::write(dir.path().join("run/input.re7"), text).unwrap();
        let out = Command::cargo_bin("hydro")
            .unwrap()
            .args(["periods", dir.path().join("v.toml").to_str().unwrap()])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{expect}: {err}");
        assert!(
            err.contains("input.re7") && err.contains(expect),
            "{expect}: {err}"
        );
        assert_eq!(err.lines().count(), 1, "{err}");
    }
    // Without the data check beside it.
    std::fs::write(dir.path().join("run/input.re7"), &re7).unwrap();
    std::fs::remove_file(dir.path().join("run/input.hyd")).unwrap();
    let out = Command::cargo_bin("hydro")
        .unwrap()
        .args(["periods", dir.path().join("v.toml").to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        err.contains("hydrodynamics.veres") && err.contains("input.hyd"),
        "{err}"
    );
}
