//! NEMOH (issue 11): WEC-Sim's floating sphere from its NEMOH v3 result folder,
//! against the run's own statements (Mesh/Hydrostatics.dat), a second reading
//! of its radiation coefficients, and the same sphere solved by WAMIT.

mod common;

use assert_cmd::Command;
use hydro::input::vessel_file::load_vessel;
use hydro::physics::Vector3;
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use std::path::Path;

fn periods_json(vessel: &str) -> serde_json::Value {
    let (code, json, err) = common::periods_run(vessel);
    assert_eq!(code, Some(0), "{err}");
    json
}

#[test]
fn sphere_matches_nemohs_own_statements() {
    let l = load_vessel(Path::new("vessels/sphere-nemoh.toml")).unwrap();
    let v = &l.vessel;
    // Hydrostatics.dat: ZF = −1.874, ZG = −2.000 (z up), displacement 261.3639 m³,
    // waterplane area 78.48785 m², mass 261 363.9 kg; ρ 1000, g 9.81 (Nemoh.cal).
    assert_eq!(v.environment.rho, 1000.0);
    assert!((v.mass - 261363.9).abs() < 1e-6 * v.mass);
    assert!((v.centre_of_gravity - Vector3::new(0.0, 0.0, 2.0)).norm() < 1e-9);
    let cb = v.centre_of_buoyancy.unwrap();
    assert!((cb - Vector3::new(0.0, 0.0, 1.874)).norm() < 1e-9, "{cb}");
    let g = restoring_matrix(v).unwrap();
    // Heave stiffness ρ g A_wp (to the 7 digits both are printed with). Kh is
    // about the CG; moved 2 m up the vertical through G and B to CO, the roll
    // stiffness of a freely floating body (W = B) does not change.
    assert!(
        (g[(2, 2)] / (1000.0 * 9.81 * 78.48785) - 1.0).abs() < 5e-6,
        "{}",
        g[(2, 2)]
    );
    assert!((g[(3, 3)] - 0.5128180e7).abs() < 1.0, "{}", g[(3, 3)]);
    // ... and that is ρ g ∇ GM with GM = 2 m (the sphere's centre is its metacentre).
    assert!((g[(3, 3)] / (1000.0 * 9.81 * 261.3639 * 2.0) - 1.0).abs() < 2e-3);
}

#[test]
fn decoupled_heave_equals_a_second_reading_of_the_radiation_coefficients() {
    let text =
        std::fs::read_to_string("vessels/wecsim/sphere-nemoh/Results/RadiationCoefficients.tec")
            .unwrap();
    // Zone 3 (heave motion): ω and A_33 in columns 1 and 6 (A_j3, B_j3 pairs).
    let mut zone = 0;
    let (mut omega, mut a33) = (Vec::new(), Vec::new());
    for line in text.lines() {
        if line.starts_with("Zone") {
            zone += 1;
            continue;
        }
        if zone == 3 {
            let v: Vec<f64> = line
                .split_whitespace()
                .map(|t| t.parse().unwrap())
                .collect();
            omega.push(v[0]);
            a33.push(v[5]);
        }
    }
    let (m, c33) = (261363.9, 0.7699646e6);
    let f = |w: f64| {
        let j = omega.partition_point(|&o| o <= w).clamp(1, omega.len() - 1);
        let t = (w - omega[j - 1]) / (omega[j] - omega[j - 1]);
        w * w * (m + a33[j - 1] * (1.0 - t) + a33[j] * t) - c33
    };
    let (mut lo, mut hi) = (omega[0], omega[omega.len() - 1]);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) < 0.0 { lo = mid } else { hi = mid }
    }
    let expected = 2.0 * std::f64::consts::PI / (0.5 * (lo + hi));
    let t = periods_json("vessels/sphere-nemoh.toml")["decoupled"]["heave"]["T_s"]
        .as_f64()
        .unwrap();
    assert!((t / expected - 1.0).abs() < 1e-6, "{t} vs {expected}");
}

#[test]
fn the_same_sphere_solved_by_nemoh_and_by_wamit_has_the_same_periods() {
    // Two BEM codes, two meshes of the same sphere: the coupled periods (which
    // do not depend on the reference point) agree within 0.5 %. The decoupled
    // ones do depend on it: about the CF on the waterline for both only if
    // WAMIT's run is moved from its body origin at the CG (XBODY z = −2 m in
    // sphere.pot) to CO, as NEMOH's is moved from its point of rotation;
    // before the move WAMIT's decoupled roll was 4.63 s against NEMOH's 5.43 s.
    let nemoh = periods_json("vessels/sphere-nemoh.toml");
    let wamit = periods_json("vessels/sphere-wamit.toml");
    for mode in ["heave", "roll", "pitch"] {
        let pick = |v: &serde_json::Value| common::coupled_period(v, mode);
        let (a, b) = (pick(&nemoh), pick(&wamit));
        assert!(
            (a / b - 1.0).abs() < 5e-3,
            "{mode}: NEMOH {a} s, WAMIT {b} s"
        );
        let pick = |v: &serde_json::Value| v["decoupled"][mode]["T_s"].as_f64().unwrap();
        let (a, b) = (pick(&nemoh), pick(&wamit));
        assert!(
            (a / b - 1.0).abs() < 5e-3,
            "decoupled {mode}: NEMOH {a} s, WAMIT {b} s"
        );
    }
}

#[test]
fn both_runs_state_a_half_immersed_sphere_of_radius_5() {
    // C33 = ρ g π R² and ∇ = (2/3) π R³ for R = 5 m, within the faceting of
    // each code's mesh (both under 0.2 %), and WAMIT's and NEMOH's heave periods
    // within 2 % of each other (measured: 0.2 %; NEMOH's run is at 50 m depth,
    // WAMIT's in deep water).
    let (rho, g, r) = (1000.0, 9.81, 5.0);
    let pi = std::f64::consts::PI;
    for vessel in ["vessels/sphere-nemoh.toml", "vessels/sphere-wamit.toml"] {
        let l = load_vessel(Path::new(vessel)).unwrap();
        let c = restoring_matrix(&l.vessel).unwrap();
        let c33 = rho * g * pi * r * r;
        assert!(
            (c[(2, 2)] / c33 - 1.0).abs() < 2e-3,
            "{vessel}: C33 {}",
            c[(2, 2)]
        );
        let volume = 2.0 / 3.0 * pi * r.powi(3);
        assert!(
            (l.vessel.volume / volume - 1.0).abs() < 2e-3,
            "{vessel}: ∇ {}",
            l.vessel.volume
        );
    }
    let t = |v: &str| {
        periods_json(v)["decoupled"]["heave"]["T_s"]
            .as_f64()
            .unwrap()
    };
    let (nemoh, wamit) = (
        t("vessels/sphere-nemoh.toml"),
        t("vessels/sphere-wamit.toml"),
    );
    assert!((nemoh / wamit - 1.0).abs() < 0.02, "{nemoh} vs {wamit}");
}

#[test]
fn wamit_sphere_heave_equals_a_fixed_point_iteration_on_its_own_file() {
    // ω ← √(C33 / (m + A33(ω))) on sphere.1 and sphere.hst read here (A33 =
    // ρ Ā33 at ULEN = 1, linear in ω between the positive periods), from 1 rad/s
    // to a fixed point: a different method from hydro's bracketing root search.
    let number = |t: &str| t.replace(['D', 'd'], "E").parse::<f64>();
    let rows_of = |file: &str| -> Vec<Vec<f64>> {
        std::fs::read_to_string(file)
            .unwrap()
            .lines()
            .filter_map(|l| {
                l.split_whitespace()
                    .map(number)
                    .collect::<Result<Vec<_>, _>>()
                    .ok()
            })
            .collect()
    };
    let mut a33: Vec<(f64, f64)> = rows_of("vessels/wecsim/sphere-wamit/sphere.1")
        .into_iter()
        .filter(|v| v.len() >= 4 && v[0] > 0.0 && v[1] == 3.0 && v[2] == 3.0)
        .map(|v| (2.0 * std::f64::consts::PI / v[0], 1000.0 * v[3]))
        .collect();
    a33.sort_by(|a, b| a.0.total_cmp(&b.0));
    let c33 = rows_of("vessels/wecsim/sphere-wamit/sphere.hst")
        .into_iter()
        .find(|v| v.len() == 3 && v[0] == 3.0 && v[1] == 3.0)
        .unwrap()[2]
        * 1000.0
        * 9.81;
    let m = 261363.9;
    let added = |w: f64| {
        let j = a33.partition_point(|r| r.0 <= w).clamp(1, a33.len() - 1);
        let t = (w - a33[j - 1].0) / (a33[j].0 - a33[j - 1].0);
        a33[j - 1].1 * (1.0 - t) + a33[j].1 * t
    };
    let mut w = 1.0;
    for _ in 0..200 {
        w = (c33 / (m + added(w))).sqrt();
    }
    assert!(
        (w * w * (m + added(w)) / c33 - 1.0).abs() < 1e-12,
        "not converged"
    );
    let expected = 2.0 * std::f64::consts::PI / w;
    let got = periods_json("vessels/sphere-wamit.toml")["decoupled"]["heave"]["T_s"]
        .as_f64()
        .unwrap();
    assert!((got / expected - 1.0).abs() < 1e-6, "{got} vs {expected}");
}

#[test]
fn wamits_run_is_moved_from_its_body_origin_to_the_sphere_centre() {
    // XBODY of sphere.pot puts WAMIT's origin at the CG; moved to CO (the
    // sphere's centre on the waterline) the rotational added mass vanishes and
    // M_RB is Fossen's with r_g = (0, 0, 2 m), as for NEMOH's run.
    common::check_moved_to_the_sphere_centre(
        "vessels/sphere-wamit.toml",
        [2781834.0, 2781836.0, 4346973.0],
    );
}

#[test]
fn the_run_log_states_the_body_origin_too() {
    // Without the .pot, the .out's `XBODY = … ZBODY = -2.0000` line moves the
    // run: the same periods to the last digit.
    let dir = tempfile::tempdir().unwrap();
    for ext in ["1", "hst", "frc", "out"] {
        std::fs::copy(
            format!("vessels/wecsim/sphere-wamit/sphere.{ext}"),
            dir.path().join(format!("sphere.{ext}")),
        )
        .unwrap();
    }
    let vessel = std::fs::read_to_string("vessels/sphere-wamit.toml")
        .unwrap()
        .replace("wecsim/sphere-wamit/sphere", "sphere");
    let path = dir.path().join("v.toml");
    std::fs::write(&path, vessel).unwrap();
    let (code, alone, err) = common::periods_run(path.to_str().unwrap());
    assert_eq!(code, Some(0), "{err}");
    assert!(
        err.contains("sphere.out: the body origin XBODY = (0, 0, -2) m"),
        "{err}"
    );
    assert_eq!(
        alone["decoupled"],
        periods_json("vessels/sphere-wamit.toml")["decoupled"]
    );
    // A damaged origin line is named by line.
    let out = std::fs::read_to_string(dir.path().join("sphere.out")).unwrap();
    std::fs::write(
        dir.path().join("sphere.out"),
        out.replace("ZBODY =   -2.0000", "ZBODY =   minus"),
    )
    .unwrap();
    let (code, _, err) = common::periods_run(path.to_str().unwrap());
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("sphere.out:471: ZBODY: expected 1 finite numbers"),
        "{err}"
    );
}

#[test]
fn bad_body_origins_are_refused_naming_the_pot() {
    // The run's coefficients alone (no .out, whose XBODY line would be used):
    // the .pot is then the only statement of the origin.
    let dir = tempfile::tempdir().unwrap();
    for ext in ["1", "hst"] {
        std::fs::copy(
            format!("vessels/wecsim/sphere-wamit/sphere.{ext}"),
            dir.path().join(format!("sphere.{ext}")),
        )
        .unwrap();
    }
    let pot = std::fs::read_to_string("vessels/wecsim/sphere-wamit/sphere.pot").unwrap();
    let vessel = std::fs::read_to_string("vessels/sphere-wamit.toml")
        .unwrap()
        .replace("wecsim/sphere-wamit/sphere", "sphere")
        + "\n[buoyancy]\nz = 1.873639\n";
    let path = dir.path().join("v.toml");
    std::fs::write(&path, vessel).unwrap();
    for (edit, expected) in [
        (
            pot.replace("0.0 0.0 -2.0 0.0", "0.0 0.0 -2.0 30.0"),
            "XBODY(4) = 0",
        ),
        (
            pot.replace("0.0 0.0 -2.0 0.0", "0.0 0.0 minus2 0.0"),
            "sphere.pot:10: field 3",
        ),
        (
            pot.replace("0.0 0.0 -2.0 0.0", "0.0 0.0"),
            "sphere.pot:10: field 3: expected a finite number, got 'XBODY(1-4)'",
        ),
    ] {
        std::fs::write(dir.path().join("sphere.pot"), edit).unwrap();
        let (code, _, err) = common::periods_run(path.to_str().unwrap());
        assert_eq!(code, Some(2), "{err}");
        assert!(err.contains(expected), "{expected}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
    }
}

#[test]
fn bad_nemoh_folders_are_refused_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let copy = |from: &Path, to: &Path| {
        std::fs::create_dir_all(to).unwrap();
        for e in std::fs::read_dir(from).unwrap() {
            let e = e.unwrap();
            let target = to.join(e.file_name());
            if e.file_type().unwrap().is_dir() {
                std::fs::create_dir_all(&target).unwrap();
                for f in std::fs::read_dir(e.path()).unwrap() {
                    let f = f.unwrap();
                    std::fs::copy(f.path(), target.join(f.file_name())).unwrap();
                }
            } else {
                std::fs::copy(e.path(), target).unwrap();
            }
        }
    };
    let run = dir.path().join("run");
    copy(Path::new("vessels/wecsim/sphere-nemoh"), &run);
    std::fs::write(
        dir.path().join("v.toml"),
        "name = \"s\"\nkind = \"surface\"\n[hydrodynamics]\nnemoh = \"run\"\n",
    )
    .unwrap();
    let go = || {
        let out = Command::cargo_bin("hydro")
            .unwrap()
            .args(["periods", dir.path().join("v.toml").to_str().unwrap()])
            .output()
            .unwrap();
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    };
    let tec = run.join("Results/RadiationCoefficients.tec");
    let original = std::fs::read_to_string(&tec).unwrap();
    let cal = run.join("Nemoh.cal");
    let original_cal = std::fs::read_to_string(&cal).unwrap();
    for (file, text, expect) in [
        (
            &tec,
            original.lines().take(900).collect::<Vec<_>>().join("\n"),
            "zones",
        ),
        (
            &tec,
            original.replacen("0.1332222E+06", "x", 1),
            "RadiationCoefficients.tec:9",
        ),
        (
            &cal,
            original_cal.replacen(
                "1\t\t\t\t! Number of bodies",
                "2\t\t\t\t! Number of bodies",
                1,
            ),
            "2 bodies",
        ),
        (
            &cal,
            original_cal.replacen("1000.000000", "-1000", 1),
            "RHO",
        ),
    ] {
        std::fs::write(file, &text).unwrap();
        let (code, err) = go();
        assert_eq!(code, Some(2), "{expect}: {err}");
        assert!(err.contains(expect), "{expect}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        std::fs::write(&tec, &original).unwrap();
        std::fs::write(&cal, &original_cal).unwrap();
    }
    // Neither Mechanics/Kh.dat nor Mesh/KH.dat.
    std::fs::remove_file(run.join("Mechanics/Kh.dat")).unwrap();
    let (code, err) = go();
    assert_eq!(code, Some(0), "the v2 file Mesh/KH.dat serves: {err}");
    std::fs::remove_file(run.join("Mesh/KH.dat")).unwrap();
    let (code, err) = go();
    assert_eq!(code, Some(2));
    assert!(
        err.contains("hydrodynamics.nemoh") && err.contains("KH.dat"),
        "{err}"
    );
}

#[test]
fn nemohs_matrices_are_moved_to_the_sphere_centre() {
    common::check_moved_to_the_sphere_centre(
        "vessels/sphere-nemoh.toml",
        [0.2781834e7, 0.2781836e7, 0.4346973e7],
    );
}

/// The shipped sphere's NEMOH folder copied to `dir/run`, each name passed
/// through `rename` (a run made on Windows: `mesh/`, `results/`), with a
/// vessel file `dir/sphere.toml` of the given extra sections beside it.
fn sphere_copy(dir: &Path, rename: &dyn Fn(&str) -> String, skip: &[&str], extra: &str) -> String {
    fn walk(from: &Path, to: &Path, rename: &dyn Fn(&str) -> String, skip: &[&str]) {
        std::fs::create_dir_all(to).unwrap();
        for e in std::fs::read_dir(from).unwrap() {
            let e = e.unwrap();
            let name = e.file_name().to_string_lossy().into_owned();
            if skip.contains(&name.as_str()) {
                continue;
            }
            let target = to.join(rename(&name));
            if e.path().is_dir() {
                walk(&e.path(), &target, rename, skip);
            } else {
                std::fs::copy(e.path(), target).unwrap();
            }
        }
    }
    walk(
        Path::new("vessels/wecsim/sphere-nemoh"),
        &dir.join("run"),
        rename,
        skip,
    );
    let vessel = dir.join("sphere.toml");
    std::fs::write(
        &vessel,
        format!("name = \"WEC-Sim sphere (NEMOH)\"\nkind = \"surface\"\n{extra}\n[hydrodynamics]\nnemoh = \"run\"\n"),
    )
    .unwrap();
    vessel.to_str().unwrap().to_string()
}

#[test]
fn a_run_made_on_windows_reads_as_the_original() {
    // Issue 20: folders and files in another case are matched as Windows
    // matches them; every number of `periods` is the same.
    let dir = tempfile::tempdir().unwrap();
    let lower = sphere_copy(dir.path(), &|n: &str| n.to_ascii_lowercase(), &[], "");
    let (code, mut ours, err) = common::hydro_run(&["periods", &lower, "--format", "json"]);
    assert_eq!(code, Some(0), "{err}");
    let mut original = periods_json("vessels/sphere-nemoh.toml");
    for v in [&mut ours, &mut original] {
        v.as_object_mut().unwrap().remove("vessel");
    }
    assert_eq!(ours, original);
    let upper = tempfile::tempdir().unwrap();
    let upper = sphere_copy(
        upper.path(),
        &|n: &str| n.to_ascii_uppercase().replace(".CAL", ".cal"),
        &[],
        "",
    );
    let (code, _, err) = common::hydro_run(&["periods", &upper, "--format", "json"]);
    assert_eq!(code, Some(0), "{err}");
}

#[test]
fn a_run_without_an_inertia_file_takes_the_vessel_files_inertia() {
    let dir = tempfile::tempdir().unwrap();
    let skip = ["Inertia.dat", "Inertia_hull.dat"];
    let bare = sphere_copy(dir.path(), &|n: &str| n.to_string(), &skip, "");
    let (code, _, err) = common::hydro_run(&["periods", &bare]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("sphere.toml") && err.contains("inertia") && err.contains("NEMOH"),
        "{err}"
    );
    // The inertia of the run's own Mechanics/Inertia.dat, given in the file:
    // the periods of the complete run (its I46 = 1.84 kg m² against
    // I44 = 2.78e6 is left out: 1e-6 relative).
    let other = tempfile::tempdir().unwrap();
    let given = sphere_copy(
        other.path(),
        &|n: &str| n.to_string(),
        &skip,
        "[inertia]\nix = 2781834.0\niy = 2781836.0\niz = 4346973.0\n",
    );
    let (code, ours, err) = common::hydro_run(&["periods", &given, "--format", "json"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(err.contains("no inertia file"), "{err}");
    let original = periods_json("vessels/sphere-nemoh.toml");
    for mode in ["heave", "roll", "pitch"] {
        let (a, b) = (
            ours["decoupled"][mode]["T_s"].as_f64().unwrap(),
            original["decoupled"][mode]["T_s"].as_f64().unwrap(),
        );
        assert!((a - b).abs() < 1e-5 * b, "{mode}: {a} vs {b}");
    }
}

/// `hydro rao` of a vessel at heading 0 as (ω, ξ with rotations in rad).
fn raos_at_heading_0(vessel: &str) -> Vec<(f64, [hydro::physics::waves::Complex<f64>; 6])> {
    let (code, rao, err) =
        common::hydro_run(&["rao", vessel, "--heading", "0", "--format", "json", "-q"]);
    assert_eq!(code, Some(0), "{err}");
    common::rao_rows(&rao)
        .into_iter()
        .map(|(_, w, xi)| (w, xi))
        .collect()
}

#[test]
fn nemohs_excitation_is_its_diffraction_and_froude_krylov_parts() {
    // NEMOH's own statement: ExcitationForce.tec = DiffractionForce.tec +
    // FKForce.tec. Without the first, hydro sums the two; the RAOs agree
    // within 1e-5 of each DOF's largest (each file has 7 digits).
    let dir = tempfile::tempdir().unwrap();
    let parts = sphere_copy(
        dir.path(),
        &|n: &str| n.to_string(),
        &["ExcitationForce.tec"],
        "",
    );
    let (whole, summed) = (
        raos_at_heading_0("vessels/sphere-nemoh.toml"),
        raos_at_heading_0(&parts),
    );
    assert_eq!(whole.len(), 420);
    assert_eq!(whole.len(), summed.len());
    for i in [0, 2, 4] {
        let largest = whole.iter().map(|r| r.1[i].norm()).fold(0.0, f64::max);
        let worst = whole
            .iter()
            .zip(&summed)
            .map(|(a, b)| (a.1[i] - b.1[i]).norm() / largest)
            .fold(0.0, f64::max);
        println!("DOF {}: {worst:.1e} of its largest", i + 1);
        assert!(worst < 1e-5, "DOF {}: {worst:.1e}", i + 1);
    }
    // Neither file: the command says which it needs.
    let none = sphere_copy(
        &dir.path().join("none"),
        &|n: &str| n.to_string(),
        &["ExcitationForce.tec", "FKForce.tec"],
        "",
    );
    let (code, _, err) = common::hydro_run(&["rao", &none]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("ExcitationForce.tec") && err.lines().count() == 1,
        "{err}"
    );
}

#[test]
fn the_spheres_heave_excitation_tends_to_its_waterplane_stiffness() {
    // As ω → 0 the wave is a slow rise of the water level under a fixed body:
    // X₃ → −C₃₃ (BODY z down; the crest at CO lifts the body), X₁, X₅ → 0.
    // At NEMOH's lowest frequency (0.02 rad/s, kR ≈ 0.005 at 50 m) within
    // 1e-3 of C₃₃ from the run's own Kh.dat.
    let l = load_vessel(Path::new("vessels/sphere-nemoh.toml")).unwrap();
    let x = l.excitation().unwrap();
    assert_eq!(x.headings, vec![0.0]);
    let kh = std::fs::read_to_string("vessels/wecsim/sphere-nemoh/Mechanics/Kh.dat").unwrap();
    let c33: f64 = kh
        .lines()
        .nth(2)
        .unwrap()
        .split_whitespace()
        .nth(2)
        .unwrap()
        .parse()
        .unwrap();
    let heave = x.force[0][0][2];
    println!("X3 {heave} against C33 {c33}");
    assert!((heave + c33).norm() / c33 < 1e-3, "{heave} vs {c33}");
}

#[test]
fn nemoh_wamit_and_capytaine_give_the_sphere_the_same_excitation() {
    // The same sphere solved by three codes on three meshes, each read in its
    // own conventions: Capytaine's dataset (whose reading gives Capytaine's
    // own post_pro.rao to 5e-16: tests/capytaine.rs), NEMOH's
    // ExcitationForce.tec and WAMIT's .3 (moments about its XBODY, 2 m down,
    // moved to CO): surge and heave within 1 % of each one's largest up to
    // 2 rad/s; pitch, which about the sphere's centre (CO) is only what the
    // facets leave (the pressure passes through the centre: its largest is
    // 1e-4 of X₁ R), within 1e-4 of X₁ R, its physical scale. Above that lies the floating hemisphere's first
    // irregular frequency (k R ≈ 2.57, ω ≈ 2.25 rad/s), where each mesh has
    // its own spurious peak.
    let read = |vessel: &str| {
        load_vessel(Path::new(vessel))
            .unwrap()
            .excitation()
            .unwrap()
    };
    let capytaine = read("vessels/sphere-capytaine.toml");
    assert_eq!(capytaine.headings, vec![0.0]);
    for vessel in ["vessels/sphere-nemoh.toml", "vessels/sphere-wamit.toml"] {
        let other = read(vessel);
        assert_eq!(other.headings, vec![0.0], "{vessel}");
        let mut worst = [0.0f64; 6];
        let mut compared = 0;
        let largest = |i: usize| {
            capytaine.force[0]
                .iter()
                .map(|x| x[i].norm())
                .fold(0.0, f64::max)
        };
        for i in [0, 2, 4] {
            let scale = if i == 4 { largest(0) * 5.0 } else { largest(i) };
            for (k, w) in capytaine
                .omega
                .iter()
                .enumerate()
                .filter(|(_, w)| **w <= 2.0)
            {
                let j = other
                    .omega
                    .iter()
                    .position(|v| (v / w - 1.0).abs() < 1e-6)
                    .unwrap_or_else(|| panic!("{vessel}: no ω = {w}"));
                let d = (other.force[0][j][i] - capytaine.force[0][k][i]).norm() / scale;
                worst[i] = worst[i].max(d);
                compared += 1;
            }
        }
        println!(
            "{vessel}: {} frequencies; surge {:.2e}, heave {:.2e}, pitch {:.2e} of X1 R",
            compared / 3,
            worst[0],
            worst[2],
            worst[4]
        );
        assert!(compared / 3 > 90, "{compared}");
        for (i, limit) in [(0, 0.01), (2, 0.01), (4, 1e-4)] {
            assert!(
                worst[i] < limit,
                "{vessel}: DOF {}: {:.2e}",
                i + 1,
                worst[i]
            );
        }
    }
}

#[test]
fn nemoh_cal_with_moments_elsewhere_or_waves_measured_off_co_is_refused() {
    // The moments of the generalised forces about another point than the
    // rotations (line 22 of the shipped Nemoh.cal), and a wave measurement
    // point off CO: exit 2, one line, naming the file and what to change.
    let cal = std::fs::read_to_string("vessels/wecsim/sphere-nemoh/Nemoh.cal").unwrap();
    let lines: Vec<&str> = cal.lines().collect();
    assert!(
        lines[21].contains("Moment force in x direction"),
        "{}",
        lines[21]
    );
    let moved = cal.replacen(
        lines[21],
        "2 1. 0. 0. 0. 0. -1.000000\t! Moment force in x",
        1,
    );
    let e = hydro::input::hydrodynamic::nemoh::parse_nemoh_cal(Path::new("Nemoh.cal"), &moved)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("Nemoh.cal:22:") && e.contains("different points"),
        "{e}"
    );
    let dir = tempfile::tempdir().unwrap();
    let vessel = sphere_copy(dir.path(), &|n: &str| n.to_string(), &[], "");
    let off = cal.replacen(lines[4], "1.5\t0.\t! XEFF YEFF", 1);
    std::fs::write(dir.path().join("run/Nemoh.cal"), off).unwrap();
    let (code, _, err) = common::hydro_run(&["periods", &vessel, "-q"]);
    assert_eq!(code, Some(0), "the periods need no excitation: {err}");
    let (code, _, err) = common::hydro_run(&["rao", &vessel]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("XEFF") && err.trim().lines().count() == 1,
        "{err}"
    );
}
