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
        let g = hydro::physics::restoring::restoring_matrix(v).unwrap();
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
