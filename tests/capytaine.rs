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
