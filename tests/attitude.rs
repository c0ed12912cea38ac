//! Attitude as a unit quaternion or a rotation matrix (issue 13): g(η) from the
//! rotation matrix's third row equals the Euler-angle formulas on random
//! attitudes, the quaternions built here from the Euler angles by the standard
//! half-angle formula (not the code's conversion).

mod common;

use hydro::input::vessel_file::load_vessel;
use hydro::physics::Vector6;
use hydro::physics::frames::rotation_from_quaternion;
use hydro::physics::hydrostatics::restoring::{restoring_forces, restoring_forces_rotated};
use std::path::Path;

fn quaternion(phi: f64, theta: f64, psi: f64) -> [f64; 4] {
    let (sr, cr) = (phi / 2.0).sin_cos();
    let (sp, cp) = (theta / 2.0).sin_cos();
    let (sy, cy) = (psi / 2.0).sin_cos();
    [
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    ]
}

/// A small deterministic generator (xorshift), uniform in [a, b).
struct Random(u64);
impl Random {
    fn uniform(&mut self, a: f64, b: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        a + (b - a) * (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn quaternion_and_euler_give_the_same_restoring_forces() {
    let mut rng = Random(0x9E37_79B9_7F4A_7C15);
    for vessel in [
        "vessels/rov.toml",
        "vessels/ship.toml",
        "vessels/box-barge.toml",
        "vessels/asymmetric.toml",
        "vessels/tanker.toml",
    ] {
        let v = load_vessel(Path::new(vessel)).unwrap().vessel;
        for _ in 0..200 {
            let (phi, theta, psi) = (
                rng.uniform(-1.2, 1.2),
                rng.uniform(-1.3, 1.3),
                rng.uniform(-3.1, 3.1),
            );
            let z = rng.uniform(-0.5, 0.5);
            let euler = restoring_forces(&v, &Vector6::new(0.0, 0.0, z, phi, theta, 0.0)).unwrap();
            let r = rotation_from_quaternion(&quaternion(phi, theta, psi));
            let rotated = restoring_forces_rotated(&v, z, &r).unwrap();
            let scale = euler.amax().max(1.0);
            assert!(
                (euler - rotated).amax() <= 1e-12 * scale,
                "{vessel} at φ {phi}, θ {theta}, ψ {psi}: {euler} vs {rotated}"
            );
        }
    }
}

#[test]
fn the_command_line_takes_quaternions_and_rotation_matrices() {
    let (phi, theta) = (12.0_f64, -4.0_f64);
    let q = quaternion(phi.to_radians(), theta.to_radians(), 0.7);
    let g = |args: &[&str]| -> Vec<f64> {
        let mut all = vec!["restoring", "vessels/box-barge.toml", "--z", "0.1"];
        all.extend(args);
        all.extend(["--format", "json"]);
        let (code, json, err) = common::hydro_run(&all);
        assert_eq!(code, Some(0), "{err}");
        json["g_SI"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let euler = g(&["--phi", &phi.to_string(), "--theta", &theta.to_string()]);
    let qtext = format!("{:?},{:?},{:?},{:?}", q[0], q[1], q[2], q[3]);
    let from_q = g(&["--quaternion", &qtext]);
    let r = rotation_from_quaternion(&q);
    let rtext: Vec<String> = (0..3)
        .flat_map(|i| (0..3).map(move |j| (i, j)))
        .map(|(i, j)| format!("{:?}", r[(i, j)]))
        .collect();
    let from_r = g(&["--rotation", &rtext.join(",")]);
    let scale = euler.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    for k in 0..6 {
        assert!(
            (euler[k] - from_q[k]).abs() <= 1e-12 * scale,
            "{k}: {euler:?} vs {from_q:?}"
        );
        assert!(
            (euler[k] - from_r[k]).abs() <= 1e-12 * scale,
            "{k}: {euler:?} vs {from_r:?}"
        );
    }
    // Refused: not unit; a reflection; angles and a quaternion at once.
    for (args, expected) in [
        (vec!["--quaternion", "1.1,0,0,0"], "unit quaternion"),
        (vec!["--quaternion", "1,0,0"], "4 finite numbers"),
        (vec!["--rotation", "1,0,0,0,1,0,0,0,-1"], "det R = 1"),
        (
            vec!["--quaternion", "1,0,0,0", "--phi", "3"],
            "cannot be used with",
        ),
    ] {
        let mut all = vec!["restoring", "vessels/box-barge.toml"];
        all.extend(args.iter().copied());
        let (code, _, err) = common::hydro_run(&all);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(err.contains(expected), "{args:?}: {err}");
    }
    // Within 1e-3 of unit length: normalised, with a note.
    let (code, _, err) = common::hydro_run(&[
        "restoring",
        "vessels/box-barge.toml",
        "--quaternion",
        "1.0005,0,0,0",
    ]);
    assert_eq!(code, Some(0));
    assert!(err.contains("normalised"), "{err}");
}

#[test]
fn simulate_starts_from_a_quaternion_as_from_its_euler_angles() {
    let q = quaternion(10f64.to_radians(), 3f64.to_radians(), 0.0);
    let qtext = format!("{:?},{:?},{:?},{:?}", q[0], q[1], q[2], q[3]);
    let run = |attitude: &[&str]| -> Vec<f64> {
        let mut all = vec!["simulate", "vessels/box-barge.toml", "--duration", "30"];
        all.extend(attitude);
        all.extend(["--format", "json"]);
        let (code, json, err) = common::hydro_run(&all);
        assert_eq!(code, Some(0), "{err}");
        json["samples"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|s| ["phi_deg", "theta_deg", "psi_deg"].map(|k| s[k].as_f64().unwrap()))
            .collect()
    };
    let (a, b) = (
        run(&["--quaternion", &qtext]),
        run(&["--phi", "10", "--theta", "3"]),
    );
    assert_eq!(a.len(), b.len());
    let worst = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-9, "largest difference {worst}°");
}
