//! Multi-body WAMIT runs (issue 11): WEC-Sim's RM3 two-body point absorber, one
//! run of both bodies (12 × 12), each body taken alone with the other fixed.

mod common;

use common::periods_run as periods;

/// Body k's heave from the run read plainly: ω² = ρ g C̄_hh / (m + ρ Ā_hh(ω)),
/// h = 6(k − 1) + 3, Ā linear in ω between the positive periods, by bisection.
fn plain_heave_period(h: usize, mass: f64) -> f64 {
    let rho_g = 1000.0 * 9.81;
    let number = |t: &str| t.replace(['D', 'd'], "E").parse::<f64>();
    let one = std::fs::read_to_string("vessels/wecsim/rm3/rm3.1").unwrap();
    let mut rows: Vec<(f64, f64)> = one
        .lines()
        .filter_map(|l| {
            let v: Vec<f64> = l
                .split_whitespace()
                .map(number)
                .collect::<Result<_, _>>()
                .ok()?;
            (v.len() >= 4 && v[0] > 0.0 && v[1] as usize == h && v[2] as usize == h)
                .then(|| (2.0 * std::f64::consts::PI / v[0], 1000.0 * v[3]))
        })
        .collect();
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    let hst = std::fs::read_to_string("vessels/wecsim/rm3/rm3.hst").unwrap();
    let c = hst
        .lines()
        .filter_map(|l| {
            let v: Vec<f64> = l
                .split_whitespace()
                .map(number)
                .collect::<Result<_, _>>()
                .ok()?;
            (v.len() == 3 && v[0] as usize == h && v[1] as usize == h).then(|| v[2] * rho_g)
        })
        .next()
        .unwrap();
    let f = |w: f64| {
        let j = rows.partition_point(|r| r.0 <= w).clamp(1, rows.len() - 1);
        let t = (w - rows[j - 1].0) / (rows[j].0 - rows[j - 1].0);
        w * w * (mass + rows[j - 1].1 * (1.0 - t) + rows[j].1 * t) - c
    };
    let (mut lo, mut hi) = (rows[0].0, rows[rows.len() - 1].0);
    assert!(f(lo) < 0.0 && f(hi) > 0.0);
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        if f(m) < 0.0 { lo = m } else { hi = m }
    }
    2.0 * std::f64::consts::PI / (0.5 * (lo + hi))
}

#[test]
fn each_body_of_a_two_body_run_alone() {
    for (vessel, h, mass) in [
        ("vessels/rm3-body1.toml", 3, 725833.0),
        ("vessels/rm3-body2.toml", 9, 886687.0),
    ] {
        let (code, v, err) = periods(vessel);
        assert_eq!(code, Some(0), "{vessel}: {err}");
        assert!(err.contains("the other bodies held fixed"), "{err}");
        let t = v["decoupled"]["heave"]["T_s"].as_f64().unwrap();
        let expected = plain_heave_period(h, mass);
        assert!(
            (t / expected - 1.0).abs() < 1e-6,
            "{vessel}: {t} vs {expected}"
        );
    }
}

#[test]
fn a_multi_body_run_needs_a_body_and_a_body_that_exists() {
    let dir = tempfile::tempdir().unwrap();
    let run = std::fs::canonicalize("vessels/wecsim/rm3/rm3").unwrap_or_else(|_| {
        std::fs::canonicalize("vessels/wecsim/rm3")
            .unwrap()
            .join("rm3")
    });
    let base = std::fs::read_to_string("vessels/rm3-body1.toml")
        .unwrap()
        .replace("wecsim/rm3/rm3", run.to_str().unwrap());
    for (text, expect) in [
        (base.replace("body = 1", ""), "give hydrodynamics.body"),
        (base.replace("body = 1", "body = 3"), "no rows for body 3"),
        (base.replace("body = 1", "body = 1.5"), "hydrodynamics.body"),
    ] {
        let path = dir.path().join("v.toml");
        std::fs::write(&path, text).unwrap();
        let (code, _, err) = periods(path.to_str().unwrap());
        assert_eq!(code, Some(2), "{expect}: {err}");
        assert!(err.contains(expect), "{expect}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
    }
}

#[test]
fn each_bodys_mass_and_hydrostatics_are_the_run_logs() {
    // rm3.out.head (the body parameters of WAMIT's log) per body: XBODY,
    // volumes, CB and the restoring coefficients C(3,3), C(4,4), C(5,5), read
    // here by label. The vessel files' masses are ρ∇, their CB is the log's
    // moved by XBODY to CO, and G from each body's own .hst block is the log's
    // (printed to 5 digits).
    let log = std::fs::read_to_string("vessels/wecsim/rm3/rm3.out.head").unwrap();
    let after = |line: &str, label: &str| -> Vec<f64> {
        line.split_once(label)
            .map(|(_, r)| {
                r.split_whitespace()
                    .filter_map(|t| t.parse().ok())
                    .collect()
            })
            .unwrap_or_default()
    };
    let bodies: Vec<&str> = log.split("Body number: N=").skip(1).collect();
    assert_eq!(bodies.len(), 2);
    for (k, text) in bodies.iter().enumerate() {
        let line = |label: &str| text.lines().find(|l| l.contains(label)).unwrap();
        let zbody = after(line("ZBODY ="), "ZBODY =")[0];
        let vol = after(line("Volumes"), "(VOLX,VOLY,VOLZ):");
        let cb = after(line("Center of Buoyancy"), "(Xb,Yb,Zb):");
        let c33 = after(line("C(3,3),C(3,4),C(3,5):"), "C(3,5):")[0];
        let c44 = after(line("C(4,4),C(4,5),C(4,6):"), "C(4,6):")[0];
        let c55 = after(line("C(5,5),C(5,6):"), "C(5,6):")[0];
        let vessel = format!("vessels/rm3-body{}.toml", k + 1);
        let l = hydro::input::vessel_file::load_vessel(std::path::Path::new(&vessel)).unwrap();
        let v = &l.vessel;
        let volume = (vol[0] + vol[1] + vol[2]) / 3.0;
        assert!(
            (v.mass / (1000.0 * volume) - 1.0).abs() < 2e-6,
            "{vessel}: m {}",
            v.mass
        );
        // WAMIT z up about the body origin at ZBODY: BODY z down about CO.
        let cb_co = -(cb[2] + zbody);
        let got = v.centre_of_buoyancy.unwrap().z;
        assert!((got - cb_co).abs() < 1e-6, "{vessel}: z_B {got} vs {cb_co}");
        let g = hydro::physics::hydrostatics::restoring::restoring_matrix(v).unwrap();
        let rho_g = 1000.0 * 9.81;
        for (d, stated) in [(2, c33), (3, c44), (4, c55)] {
            let ours = g[(d, d)] / rho_g;
            assert!(
                (ours / stated - 1.0).abs() < 5e-5,
                "{vessel}: C{0}{0} {ours} vs {stated}",
                d + 1
            );
        }
    }
}

/// The rows of a WAMIT numeric file (`.1`, `.3`, `.hst`) as numbers, title
/// lines left out.
fn rows(path: &str) -> Vec<Vec<f64>> {
    let number = |t: &str| t.replace(['D', 'd'], "E").parse::<f64>();
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter_map(|l| {
            l.split_whitespace()
                .map(number)
                .collect::<Result<Vec<f64>, _>>()
                .ok()
        })
        .filter(|v| !v.is_empty())
        .collect()
}

#[test]
fn each_bodys_heave_rao_is_its_own_excitation_over_its_own_impedance() {
    // A second computation from the run's own rows: an axisymmetric body's
    // heave couples to nothing but round-off of its mesh, so with the other
    // body fixed ξ₃ =
    // X₃/(C₃₃ − ω²(m + A₃₃) + iωB₃₃), from mode h = 6(k − 1) + 3 of the `.1`
    // (A = ρĀ, B = ρωB̄), `.hst` (C = ρgC̄) and `.3` (X = ρgX̄, BETA 0), ξ
    // turned over for BODY's z down. hydro's heave RAO at heading 0 (the
    // full 6 × 6 solve) equals it within 1e-3 of its largest at every period:
    // what the one-DOF solve leaves out is the mesh's small couplings
    // (A₃₁/A₃₃ = 4e-5 against a surge of 1.1 m/m at 0.02 rad/s).
    use hydro::physics::waves::Complex;
    let (rho, g) = (1000.0, 9.81);
    for (k, mass) in [(1usize, 725833.0), (2, 886687.0)] {
        let h = 6.0 * (k as f64 - 1.0) + 3.0;
        let one = rows("vessels/wecsim/rm3/rm3.1");
        let three = rows("vessels/wecsim/rm3/rm3.3");
        let c = rows("vessels/wecsim/rm3/rm3.hst")
            .into_iter()
            .find(|v| v.len() == 3 && v[0] == h && v[1] == h)
            .unwrap()[2]
            * rho
            * g;
        let ours_json = {
            let vessel = format!("vessels/rm3-body{k}.toml");
            let (code, json, err) =
                common::hydro_run(&["rao", &vessel, "--heading", "0", "--format", "json", "-q"]);
            assert_eq!(code, Some(0), "{err}");
            json
        };
        let ours = ours_json["rows"].as_array().unwrap();
        let mut expected = Vec::new();
        for r in ours {
            let w = r["omega_rad_s"].as_f64().unwrap();
            let near = |v: &Vec<f64>| (2.0 * std::f64::consts::PI / v[0] / w - 1.0).abs() < 1e-6;
            let ab = one
                .iter()
                .find(|v| v.len() == 5 && v[0] > 0.0 && v[1] == h && v[2] == h && near(v))
                .unwrap();
            let x = three
                .iter()
                .find(|v| v.len() == 7 && v[1] == 0.0 && v[2] == h && near(v))
                .unwrap();
            let z = Complex::new(c - w * w * (mass + rho * ab[3]), w * rho * w * ab[4]);
            expected.push(-Complex::new(x[5], x[6]) * rho * g / z);
        }
        let largest = expected.iter().map(|x| x.norm()).fold(0.0, f64::max);
        let worst = ours
            .iter()
            .zip(&expected)
            .map(|(r, e)| {
                let o = Complex::from_polar(
                    r["heave_m_per_m"].as_f64().unwrap(),
                    r["heave_phase_deg"].as_f64().unwrap().to_radians(),
                );
                (o - e).norm() / largest
            })
            .fold(0.0, f64::max);
        println!(
            "body {k}: {} periods, worst {worst:.1e} of the largest",
            ours.len()
        );
        assert!(ours.len() > 200 && worst < 1e-3, "body {k}: {worst:e}");
    }
    // Without a body the run's modes 7 … 12 are refused, asking for one.
    let text = std::fs::read_to_string("vessels/wecsim/rm3/rm3.3").unwrap();
    let e = hydro::input::hydrodynamic::wamit_excitation::parse_excitation(
        std::path::Path::new("rm3.3"),
        &text,
        (rho, g, 1.0),
        None,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("hydrodynamics.body") && e.contains("rm3.3:"),
        "{e}"
    );
}
