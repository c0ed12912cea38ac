//! Moorings and controllers (issue 13): `[mooring]` and `[control]` add K_p to
//! G and D (K_d) to the damping, so surge, sway and yaw get periods.

mod common;

use std::f64::consts::PI;

fn with(vessel: &str, extra: &str) -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(vessel).unwrap();
    // Data files named relative to vessels/ stay found.
    let root = std::fs::canonicalize("vessels").unwrap();
    let text = text.replace("wamit = \"", &format!("wamit = \"{}/", root.display()));
    let path = dir.path().join("moored.toml");
    std::fs::write(&path, format!("{text}\n{extra}")).unwrap();
    (dir, path)
}

#[test]
fn a_moored_box_barge_has_the_surge_period_of_its_spring() {
    // Constant added mass with A11 = 0: T = 2π √((m + A11)/k) exactly.
    let k = 4.0e5;
    let (_dir, path) = with(
        "vessels/box-barge.toml",
        &format!("[mooring]\nstiffness = [{k}, 0, 0, 0, 0, 0]\n"),
    );
    let l = hydro::input::vessel_file::load_vessel(&path).unwrap();
    let m = l.vessel.mass;
    let (code, json, err) = common::periods_run(path.to_str().unwrap());
    assert_eq!(code, Some(0), "{err}");
    let t = json["decoupled"]["surge"]["T_s"].as_f64().unwrap();
    let expected = 2.0 * PI * (m / k).sqrt();
    assert!((t / expected - 1.0).abs() < 1e-9, "{t} vs {expected}");
    assert!(json["decoupled"]["sway"].is_null(), "sway has no spring");
    let without: Vec<&str> = json["without_restoring"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    assert_eq!(without, ["sway", "yaw"]);
}

#[test]
fn a_moored_tanker_surge_root_satisfies_its_own_table() {
    // WAMIT's A11(ω): the decoupled surge root satisfies ω² (m + A11(ω)) = k,
    // A11 read here from the tanker's own table; every DOF now has a spring,
    // so there are six coupled modes (when all lie in the data's range).
    let (k11, k22, k66) = (2.0e6, 2.0e6, 5.0e10);
    let (_dir, path) = with(
        "vessels/tanker.toml",
        &format!(
            "[mooring]\nstiffness = [{k11}, {k22}, 0, 0, 0, {k66}]\ndamping = [1.0e5, 1.0e5, 0, 0, 0, 0]\n"
        ),
    );
    let (code, json, err) = common::periods_run(path.to_str().unwrap());
    assert_eq!(code, Some(0), "{err}");
    let omega = json["decoupled"]["surge"]["omega_rad_s"].as_f64().unwrap();
    let l = hydro::input::vessel_file::load_vessel(std::path::Path::new("vessels/tanker.toml"))
        .unwrap();
    let d = l.dynamics.unwrap();
    let a11 = d.added_mass.added_mass_at(omega).unwrap()[(0, 0)];
    let residual = omega * omega * (l.vessel.mass + a11) - k11;
    assert!(
        residual.abs() < 1e-9 * k11,
        "ω {omega}: residual {residual}"
    );
    for dof in ["sway", "yaw"] {
        assert!(
            json["decoupled"][dof]["T_s"].as_f64().unwrap() > 0.0,
            "{dof}"
        );
    }
    // The line's damping adds to surge's ζ = B11 / (2 ω (m + A11)), B11 the
    // potential damping, the .frc's external 4.1e5 N·s/m and the line's 1e5.
    let zeta = json["decoupled"]["surge"]["zeta"].as_f64().unwrap();
    assert_eq!(d.external_damping[(0, 0)], 410000.0);
    let b11 = d.added_mass.damping_at(omega)[(0, 0)] + d.external_damping[(0, 0)] + 1.0e5;
    let expected = b11 / (2.0 * omega * (l.vessel.mass + a11));
    assert!((zeta / expected - 1.0).abs() < 1e-9, "{zeta} vs {expected}");
    assert!(json["without_restoring"].as_array().unwrap().is_empty());
}

#[test]
fn bad_springs_are_named() {
    for (extra, expected) in [
        (
            "[mooring]\nstiffness = [1, 2, 3]\n",
            "mooring.stiffness: expected six diagonal values",
        ),
        (
            "[control]\ndamping = [1, 0, 0, 0, 0, -5]\n",
            "control.damping: expected diagonal values ≥ 0",
        ),
        ("[mooring]\nstiffnes = [1, 0, 0, 0, 0, 0]\n", "stiffnes"),
    ] {
        let (_dir, path) = with("vessels/box-barge.toml", extra);
        let (code, _, err) = common::periods_run(path.to_str().unwrap());
        assert_eq!(code, Some(2), "{extra}: {err}");
        assert!(err.contains(expected), "{expected}: {err}");
    }
}
