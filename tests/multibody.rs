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
