//! Capytaine (issue 11): WEC-Sim's sphere from Capytaine's own NetCDF-3 dataset,
//! against the same sphere solved by NEMOH (same mesh, the same Delhommeau
//! Green function), and its refusals.

mod common;

use common::{coupled_period as coupled, periods_run as run};

#[test]
fn capytaine_and_nemoh_give_the_sphere_the_same_periods() {
    let (code, cpt, err) = run("vessels/sphere-capytaine.toml");
    assert_eq!(code, Some(0), "{err}");
    // Capytaine left three frequencies unsolved (NaN): skipped, said so.
    assert!(err.contains("3 of 420 frequencies"), "{err}");
    let (_, nemoh, _) = run("vessels/sphere-nemoh.toml");
    // Heave depends on m, A33(ω) and C33 only: the two codes agree closely.
    let (a, b) = (coupled(&cpt, "heave"), coupled(&nemoh, "heave"));
    assert!(
        (a / b - 1.0).abs() < 1e-4,
        "heave: Capytaine {a} s, NEMOH {b} s"
    );
    // Capytaine's dataset carries its own inertia (I_x = 1.299e6 kg m²); with
    // NEMOH's (2.78e6) given in the vessel file, roll and pitch agree too.
    let dir = tempfile::tempdir().unwrap();
    let data =
        std::fs::canonicalize("vessels/wecsim/sphere-capytaine/sphere_hydrodynamics.nc").unwrap();
    let text = std::fs::read_to_string("vessels/sphere-capytaine.toml")
        .unwrap()
        .replace(
            "wecsim/sphere-capytaine/sphere_hydrodynamics.nc",
            data.to_str().unwrap(),
        )
        + "\n[inertia]\nix = 2781834.0\niy = 2781836.0\niz = 4346973.0\n";
    let path = dir.path().join("v.toml");
    std::fs::write(&path, text).unwrap();
    let (code, with_inertia, err) = run(path.to_str().unwrap());
    assert_eq!(code, Some(0), "{err}");
    for mode in ["roll", "pitch"] {
        let (a, b) = (coupled(&with_inertia, mode), coupled(&nemoh, mode));
        assert!(
            (a / b - 1.0).abs() < 5e-3,
            "{mode}: Capytaine {a} s, NEMOH {b} s"
        );
    }
}

#[test]
fn capytaine_runs_without_what_the_dataset_lacks_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let data =
        std::fs::canonicalize("vessels/wecsim/sphere-capytaine/sphere_hydrodynamics.nc").unwrap();
    let base = std::fs::read_to_string("vessels/sphere-capytaine.toml")
        .unwrap()
        .replace(
            "wecsim/sphere-capytaine/sphere_hydrodynamics.nc",
            data.to_str().unwrap(),
        );
    let garbage = dir.path().join("garbage.nc");
    std::fs::write(&garbage, b"CDF\x02 this is not a dataset").unwrap();
    for (text, expect) in [
        (
            base.replace("rotation_centre = [0.0, 0.0, -2.0]", ""),
            "hydrodynamics.rotation_centre",
        ),
        (base.replace("[gravity]\nz = 2.0", ""), "gravity"),
        (
            base.replace(data.to_str().unwrap(), garbage.to_str().unwrap()),
            "garbage.nc",
        ),
    ] {
        let path = dir.path().join("v.toml");
        std::fs::write(&path, text).unwrap();
        let (code, _, err) = run(path.to_str().unwrap());
        assert_eq!(code, Some(2), "{expect}: {err}");
        assert!(err.contains(expect), "{expect}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
    }
}

#[test]
fn a_damaged_netcdf_header_is_an_error_not_an_allocation() {
    use hydro::input::hydrodynamic::netcdf_classic::NetcdfFile;
    // Found by the mutation harness: a damaged count once asked the (since
    // replaced) reader for 36 GB and aborted the process.
    let mut bytes = b"CDF\x02".to_vec();
    bytes.extend(0u32.to_be_bytes()); // numrecs
    bytes.extend(0x0Au32.to_be_bytes()); // dimension list
    bytes.extend(0x7FFF_FFFFu32.to_be_bytes()); // a huge count
    let err = NetcdfFile::parse(&bytes).unwrap_err();
    assert!(err.contains("larger than the file"), "{err}");
    // The shipped dataset: every value of `omega` read here equals the
    // 0.02 … 8.4 rad/s grid NEMOH's Nemoh.cal asked for (420 steps).
    let data = std::fs::read("vessels/wecsim/sphere-capytaine/sphere_hydrodynamics.nc").unwrap();
    let nc = NetcdfFile::parse(&data).unwrap();
    let omega = nc.f64s("omega").unwrap();
    assert_eq!(omega.len(), 420);
    for (k, w) in omega.iter().enumerate() {
        assert!((w - 0.02 * (k + 1) as f64).abs() < 1e-9, "{k}: {w}");
    }
    assert_eq!(nc.f64s("rho").unwrap(), vec![1000.0]);
}

#[test]
fn capytaines_wamit_format_export_reads_without_frc_or_out() {
    // Solved and exported by Capytaine 3.0.0 (scripts/capytaine-periods.sh):
    // .1 and .hst only, no ω = 0 or ∞ rows; the vessel file gives the body.
    let (code, v, err) = run("tests/data/capytaine-sphere/sphere.toml");
    assert_eq!(code, Some(0), "{err}");
    assert!(err.contains("no .out or .frc"), "{err}");
    let (_, nemoh, _) = run("vessels/sphere-nemoh.toml");
    for mode in ["heave", "roll", "pitch"] {
        let (a, b) = (coupled(&v, mode), coupled(&nemoh, mode));
        assert!(
            (a / b - 1.0).abs() < 5e-3,
            "{mode}: Capytaine {a} s, NEMOH {b} s"
        );
    }
}

#[test]
fn a_wamit_run_cut_to_its_coefficients_gives_the_full_runs_periods() {
    // WEC-Sim's WAMIT sphere with only its .1 (ω = 0 and ∞ rows removed, as an
    // export writes it) and .hst, the body given as the .frc and .out would:
    // the same coupled periods as the full run (the .pot's XBODY read in both).
    let dir = tempfile::tempdir().unwrap();
    let one = std::fs::read_to_string("vessels/wecsim/sphere-wamit/sphere.1").unwrap();
    let cut: String = one
        .lines()
        .filter(|l| {
            // Fortran exponents (1.0D+02) read as Rust's.
            let token = l
                .split_whitespace()
                .next()
                .unwrap_or("")
                .replace(['D', 'd'], "E");
            token.parse::<f64>().map_or(true, |per| per > 0.0)
        })
        .map(|l| format!("{l}\n"))
        .collect();
    assert!(cut.len() < one.len());
    std::fs::write(dir.path().join("sphere.1"), cut).unwrap();
    for ext in ["hst", "pot"] {
        std::fs::copy(
            format!("vessels/wecsim/sphere-wamit/sphere.{ext}"),
            dir.path().join(format!("sphere.{ext}")),
        )
        .unwrap();
    }
    // The .out's CB (z up, about the body origin 2 m under the water), about CO.
    let full = std::fs::read_to_string("vessels/sphere-wamit.toml").unwrap();
    let text =
        full.replace("wecsim/sphere-wamit/sphere", "sphere") + "\n[buoyancy]\nz = 1.873639\n";
    let path = dir.path().join("v.toml");
    std::fs::write(&path, text).unwrap();
    let (code, cut_run, err) = run(path.to_str().unwrap());
    assert_eq!(code, Some(0), "{err}");
    let (_, full_run, _) = run("vessels/sphere-wamit.toml");
    for mode in ["heave", "roll", "pitch"] {
        let (a, b) = (coupled(&cut_run, mode), coupled(&full_run, mode));
        assert!((a / b - 1.0).abs() < 1e-9, "{mode}: {a} vs {b}");
    }
}

#[test]
fn capytaines_matrices_are_moved_to_the_sphere_centre() {
    // The dataset's own inertia about the CG (read with scipy).
    common::check_moved_to_the_sphere_centre(
        "vessels/sphere-capytaine.toml",
        [1298997.758289422, 1298997.758289422, 1955937.5143174436],
    );
}

#[test]
fn the_datasets_excitation_is_read_in_hydros_conventions() {
    // The dataset's own excitation_force, turned into hydro's conventions by
    // this test's own code: conjugated (Capytaine's e^{−iωt}), axes T =
    // diag(1, −1, −1, 1, −1, −1), β = −β_capytaine, and the moments moved from
    // the rotation centre (z = −2 m, Capytaine's axes: 2 m below CO) to CO,
    // M_CO = M_P + r × F with r = (0, 0, 2) in BODY axes.
    use hydro::input::hydrodynamic::netcdf_classic::NetcdfFile;
    use hydro::physics::waves::Complex;
    let root = env!("CARGO_MANIFEST_DIR");
    let loaded = hydro::input::vessel_file::load_vessel(std::path::Path::new(&format!(
        "{root}/vessels/sphere-capytaine.toml"
    )))
    .unwrap();
    let x = loaded.excitation().unwrap();
    let bytes = std::fs::read(format!(
        "{root}/vessels/wecsim/sphere-capytaine/sphere_hydrodynamics.nc"
    ))
    .unwrap();
    let nc = NetcdfFile::parse(&bytes).unwrap();
    let omega = nc.f64s("omega").unwrap();
    let directions = nc.f64s("wave_direction").unwrap();
    let shape: Vec<String> = nc
        .shape("excitation_force")
        .unwrap()
        .into_iter()
        .map(|d| d.0)
        .collect();
    // Capytaine puts the real/imaginary dimension first.
    assert_eq!(
        shape,
        ["complex", "omega", "wave_direction", "influenced_dof"]
    );
    let total = nc.f64s("excitation_force").unwrap();
    let diffraction = nc.f64s("diffraction_force").unwrap();
    let froude_krylov = nc.f64s("Froude_Krylov_force").unwrap();
    let nd = directions.len();
    let part = omega.len() * nd * 6;
    let at = |v: &[f64], k: usize, d: usize, i: usize| {
        let j = (k * nd + d) * 6 + i;
        Complex::new(v[j], v[part + j])
    };
    let t = [1.0, -1.0, -1.0, 1.0, -1.0, -1.0];
    let mut checked = 0;
    for (d, beta) in directions.iter().enumerate() {
        let h = x
            .headings
            .iter()
            .position(|b| ((b - (-beta).rem_euclid(2.0 * std::f64::consts::PI)).abs()) < 1e-9)
            .unwrap();
        for (k, w) in omega.iter().enumerate() {
            let Some(kk) = x.omega.iter().position(|v| v == w) else {
                continue; // a frequency Capytaine left unsolved
            };
            let f: Vec<Complex<f64>> = (0..6).map(|i| at(&total, k, d, i)).collect();
            // The dataset's own statement: excitation = diffraction + FK.
            for i in 0..6 {
                let sum = at(&diffraction, k, d, i) + at(&froude_krylov, k, d, i);
                assert!((sum - f[i]).norm() <= 1e-9 * f[2].norm(), "{w} {i}");
            }
            let body: Vec<Complex<f64>> = (0..6).map(|i| f[i].conj() * t[i]).collect();
            let r = [0.0, 0.0, 2.0];
            let expected = [
                body[0],
                body[1],
                body[2],
                body[3] + (r[1] * body[2] - r[2] * body[1]),
                body[4] + (r[2] * body[0] - r[0] * body[2]),
                body[5] + (r[0] * body[1] - r[1] * body[0]),
            ];
            let scale = body.iter().map(|c| c.norm()).fold(0.0, f64::max);
            for (i, (got, want)) in x.force[h][kk].iter().zip(&expected).enumerate() {
                assert!(
                    (got - want).norm() <= 1e-12 * scale,
                    "ω {w}, β {beta}, DOF {i}: {got} against {want}"
                );
            }
            checked += 1;
        }
    }
    assert!(checked >= 417, "{checked}");
    // Heave at the lowest frequency: the hydrostatic limit −C33 (z down),
    // and the RAO −1, the closed form.
    let c33 = loaded.vessel.restoring_matrix.unwrap()[(2, 2)];
    let x3 = x.force[0][0][2];
    assert!(
        (x3.re / c33 + 1.0).abs() < 1e-2 && x3.im.abs() < 1e-2 * c33,
        "{x3} against {c33}"
    );
    let (code, rao, err) = common::hydro_run(&[
        "rao",
        "vessels/sphere-capytaine.toml",
        "--format",
        "json",
        "-q",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let first = &rao["rows"][0];
    assert!(
        (first["heave_m_per_m"].as_f64().unwrap() - 1.0).abs() < 1e-3,
        "{first}"
    );
    assert!(
        (first["heave_phase_deg"].as_f64().unwrap().abs() - 180.0).abs() < 1e-3,
        "{first}"
    );
}

#[test]
fn the_spheres_raos_are_capytaines_own() {
    // Capytaine 3.0's post_pro.rao on the same dataset
    // (scripts/capytaine_rao.py, tests/data/capytaine/sphere-rao.csv), turned
    // into hydro's conventions here: conjugated, T = diag(1, −1, −1, 1, −1,
    // −1), translations moved from the rotation centre (2 m below CO) to CO,
    // s_CO = s_P + θ × (CO − P) = s_P + (−2θ_y, 2θ_x, 0). Within 1e-6 of the
    // DOF's largest value.
    use hydro::physics::waves::Complex;
    let root = env!("CARGO_MANIFEST_DIR");
    let text =
        std::fs::read_to_string(format!("{root}/tests/data/capytaine/sphere-rao.csv")).unwrap();
    let names = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"];
    let t = [1.0, -1.0, -1.0, 1.0, -1.0, -1.0];
    let mut theirs: std::collections::BTreeMap<u64, [Complex<f64>; 6]> = Default::default();
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let w: f64 = f[0].parse().unwrap();
        assert_eq!(f[1].parse::<f64>().unwrap(), 0.0);
        let i = names.iter().position(|n| *n == f[2]).unwrap();
        let x = Complex::new(f[3].parse().unwrap(), f[4].parse().unwrap());
        theirs
            .entry(w.to_bits())
            .or_insert([Complex::new(0.0, 0.0); 6])[i] = x.conj() * t[i];
    }
    let (code, rao, err) = common::hydro_run(&[
        "rao",
        "vessels/sphere-capytaine.toml",
        "--heading",
        "0",
        "--format",
        "json",
        "-q",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let rows = common::rao_rows(&rao);
    assert_eq!(rows.len(), theirs.len());
    let mut ours = Vec::new();
    let mut expected = Vec::new();
    for (_, w, xi) in rows {
        let p = theirs[&w.to_bits()];
        expected.push([p[0] - p[4] * 2.0, p[1] + p[3] * 2.0, p[2], p[3], p[4], p[5]]);
        ours.push(xi);
    }
    for i in [0, 2, 4] {
        let largest = expected.iter().map(|e| e[i].norm()).fold(0.0, f64::max);
        let worst = ours
            .iter()
            .zip(&expected)
            .map(|(o, e)| (o[i] - e[i]).norm() / largest)
            .fold(0.0, f64::max);
        println!("{}: {worst:.2e} of its largest", names[i]);
        assert!(worst < 1e-6, "{}: {worst:.2e} of its largest", names[i]);
    }
}

/// Capytaine's RAOs of the barge (scripts/capytaine_barge_rao.py), in hydro's
/// conventions: conjugated, T = diag(1, −1, −1, 1, −1, −1), β = −β_cpt (deg),
/// rotations in rad about CO (the rotation centre). Keyed by (β, ω bits).
fn barge_raos() -> Vec<(f64, f64, [hydro::physics::waves::Complex<f64>; 6])> {
    use hydro::physics::waves::Complex;
    let root = env!("CARGO_MANIFEST_DIR");
    let text = std::fs::read_to_string(format!("{root}/tests/data/capytaine/barge/barge-rao.csv"))
        .unwrap();
    let names = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"];
    let t = [1.0, -1.0, -1.0, 1.0, -1.0, -1.0];
    let mut out: Vec<(f64, f64, [Complex<f64>; 6])> = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let (w, b): (f64, f64) = (f[0].parse().unwrap(), f[1].parse().unwrap());
        let beta = (-b.to_degrees()).rem_euclid(360.0);
        let i = names.iter().position(|n| *n == f[2]).unwrap();
        let x = Complex::new(f[3].parse().unwrap(), f[4].parse().unwrap()).conj() * t[i];
        match out.iter_mut().find(|r| r.0 == beta && r.1 == w) {
            Some(r) => r.2[i] = x,
            None => {
                let mut row = [Complex::new(0.0, 0.0); 6];
                row[i] = x;
                out.push((beta, w, row));
            }
        }
    }
    out
}

/// `hydro rao` of a vessel file written into `dir` as `text`, at the
/// headings 0, 270, 315: (β deg, ω, ξ with rotations in rad).
fn hydro_raos(
    dir: &std::path::Path,
    name: &str,
    text: &str,
) -> Vec<(f64, f64, [hydro::physics::waves::Complex<f64>; 6])> {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    let (code, rao, err) = common::hydro_run(&[
        "rao",
        path.to_str().unwrap(),
        "--heading",
        "0,270,315",
        "--format",
        "json",
        "-q",
    ]);
    assert_eq!(code, Some(0), "{name}: {err}");
    common::rao_rows(&rao)
}

/// The largest difference of `ours` from `theirs` per DOF, relative to the
/// DOF's largest value over all headings and frequencies (β and ω matched
/// within 1e-6 relative: the WAMIT export's periods have 7 digits).
fn worst(
    ours: &[(f64, f64, [hydro::physics::waves::Complex<f64>; 6])],
    theirs: &[(f64, f64, [hydro::physics::waves::Complex<f64>; 6])],
) -> [f64; 6] {
    assert_eq!(ours.len(), theirs.len());
    std::array::from_fn(|i| {
        let largest = theirs.iter().map(|r| r.2[i].norm()).fold(0.0, f64::max);
        ours.iter()
            .map(|o| {
                let t = theirs
                    .iter()
                    .find(|t| (t.0 - o.0).abs() < 1e-6 && (t.1 / o.1 - 1.0).abs() < 1e-6)
                    .unwrap_or_else(|| panic!("no Capytaine RAO at β {}, ω {}", o.0, o.1));
                (o.2[i] - t.2[i]).norm() / largest.max(f64::MIN_POSITIVE)
            })
            .fold(0.0, f64::max)
    })
}

#[test]
fn a_barge_solved_by_capytaine_has_its_raos_from_the_dataset_and_from_the_wamit_export() {
    let root = env!("CARGO_MANIFEST_DIR");
    let data = format!("{root}/tests/data/capytaine/barge");
    let inertia = std::fs::read_to_string(format!("{data}/inertia.txt")).unwrap();
    let value = |key: &str| {
        inertia
            .lines()
            .find_map(|l| l.strip_prefix(&format!("{key} ")))
            .unwrap()
            .to_string()
    };
    let dir = tempfile::tempdir().unwrap();
    let theirs = barge_raos();
    let from_dataset = hydro_raos(
        dir.path(),
        "dataset.toml",
        &format!(
            "name = \"barge\"\nkind = \"surface\"\n[gravity]\nz = 0.5\n[buoyancy]\nz = 1.5\n[hydrodynamics]\ncapytaine = \"{data}/barge.nc\"\nrotation_centre = [0.0, 0.0, 0.0]\n"
        ),
    );
    let from_wamit = hydro_raos(
        dir.path(),
        "wamit.toml",
        &format!(
            "name = \"barge\"\nkind = \"surface\"\n[environment]\nrho = 1025.0\ng = 9.81\n[particulars]\nlpp = 40.0\nbeam = 10.0\ndraft = 3.0\nmass = {}\n[gravity]\nx = 0.0\nkg = 2.5\n[buoyancy]\nz = 1.5\n[inertia]\nr44 = {}\nr55 = {}\nr66 = {}\n[hydrodynamics]\nwamit = \"{data}/barge\"\n",
            value("mass"),
            value("r44"),
            value("r55"),
            value("r66")
        ),
    );
    let dataset = worst(&from_dataset, &theirs);
    let wamit = worst(&from_wamit, &theirs);
    for (i, d) in dataset.iter().enumerate() {
        assert!(*d < 1e-6, "dataset, DOF {i}: {d:.2e}");
    }
    // From the WAMIT export heave and yaw, which couple with nothing here,
    // agree to the export's seven digits (measured 8.7e-7, 4.9e-7). Surge,
    // sway, roll and pitch do not (1.3 %, 0.87 %, 8.4 %, 0.39 %): Capytaine
    // 3.0's export writes the .1 with I the radiating DOF and J the
    // influenced one, A transposed against WAMIT's A_IJ (the force in mode I
    // due to motion J), and on this coarse mesh A15 and A51 differ by 11 %.
    // The export's own line shows it: its (5, 1) is the dataset's
    // A[influenced Surge, radiating Pitch].
    for i in [2, 5] {
        assert!(wamit[i] < 1e-6, "WAMIT export, DOF {i}: {:.2e}", wamit[i]);
    }
    let one = std::fs::read_to_string(format!("{data}/barge.1")).unwrap();
    let entry = |i: &str, j: &str| -> f64 {
        one.lines()
            .map(|l| l.split_whitespace().collect::<Vec<_>>())
            .find(|f| f.len() == 5 && f[0] == "3.695991e+00" && f[1] == i && f[2] == j)
            .unwrap()[3]
            .parse()
            .unwrap()
    };
    let nc_bytes = std::fs::read(format!("{data}/barge.nc")).unwrap();
    let nc = hydro::input::hydrodynamic::netcdf_classic::NetcdfFile::parse(&nc_bytes).unwrap();
    let shape: Vec<String> = nc
        .shape("added_mass")
        .unwrap()
        .into_iter()
        .map(|d| d.0)
        .collect();
    assert_eq!(shape, ["omega", "influenced_dof", "radiating_dof"]);
    let a = nc.f64s("added_mass").unwrap();
    let last = nc.dim("omega").unwrap() - 1; // ω = 1.7 rad/s, T = 3.695991 s
    let a_surge_pitch = a[last * 36 + 4] / 1025.0; // influenced Surge, radiating Pitch
    let a_pitch_surge = a[last * 36 + 4 * 6] / 1025.0;
    assert!((entry("5", "1") / a_surge_pitch - 1.0).abs() < 1e-6);
    assert!((entry("1", "5") / a_pitch_surge - 1.0).abs() < 1e-6);
    assert!((a_surge_pitch / a_pitch_surge - 1.0).abs() > 0.05);
    assert!(
        wamit[4] > 1e-3,
        "the transposition shows in pitch: {:.2e}",
        wamit[4]
    );
}
