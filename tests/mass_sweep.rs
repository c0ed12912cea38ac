//! `periods --sweep mass` (issue 13, "what happens if you increase the mass?"):
//! the box barge reloaded at its CG, against the box's closed forms.

mod common;

use std::f64::consts::PI;

#[test]
fn box_barge_periods_follow_the_closed_forms_at_each_mass() {
    // vessels/box-barge.toml: 100 × 20 m, ∇₀ = 10 000 m³, ρ 1025, KG 6 m,
    // r44 7 m, constant added mass κ33 = 1, κ44 = 0.2 at the file's mass m₀.
    let (rho, g, l, b, kg, r44) = (1025.0, 9.81, 100.0, 20.0, 6.0, 7.0);
    let m0 = rho * 10000.0;
    let (a33, a44) = (m0, 0.2 * m0 * r44 * r44);
    let (code, json, err) = common::hydro_run(&[
        "periods",
        "vessels/box-barge.toml",
        "--sweep",
        "mass=6000t:1500t:15000t",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let rows = json["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 7);
    for row in rows {
        let m = row["mass_t"].as_f64().unwrap() * 1000.0;
        let t = m / (rho * l * b);
        let draft = row["draft_m"].as_f64().unwrap();
        assert!((draft - t).abs() < 1e-12 * t, "draft {draft} vs {t}");
        // Heave: the waterplane is the same rectangle at every draught.
        let heave = 2.0 * PI * ((m + a33) / (rho * g * l * b)).sqrt();
        let got = row["T_heave_decoupled_s"].as_f64().unwrap();
        assert!(
            (got / heave - 1.0).abs() < 1e-9,
            "heave at {m}: {got} vs {heave}"
        );
        // Roll about the CF: the box's GM_T = T/2 + B²/12T − KG, the CG kept at
        // KG (z_g = T − KG below the new waterline), I = m r44².
        let gm = t / 2.0 + b * b / (12.0 * t) - kg;
        let m44 = m * (r44 * r44 + (t - kg).powi(2));
        let roll = 2.0 * PI * ((m44 + a44) / (g * m * gm)).sqrt();
        let got = row["T_roll_decoupled_s"].as_f64().unwrap();
        assert!(
            (got / roll - 1.0).abs() < 1e-9,
            "roll at {m}: {got} vs {roll}"
        );
    }
}

#[test]
fn a_run_of_one_draught_is_not_reloaded() {
    let (code, _, err) = common::hydro_run(&[
        "periods",
        "vessels/tanker.toml",
        "--sweep",
        "mass=90000t:1000t:92000t",
    ]);
    assert_eq!(code, Some(2));
    assert!(
        err.contains("hydrodynamics.condition") && err.contains("vessels/tanker.toml"),
        "{err}"
    );
    let (code, _, err) = common::hydro_run(&[
        "periods",
        "vessels/box-barge.toml",
        "--sweep",
        "mass=-5:1:0",
    ]);
    assert_eq!(code, Some(2), "{err}");
}

#[test]
fn a_bare_mass_is_kilograms_and_t_written_is_tonnes() {
    // One mass unit (issue 20): 6e6 is kg, as in every file; 6000t the same.
    let sweep = |range: &str| {
        let (code, json, err) = common::hydro_run(&[
            "periods",
            "vessels/box-barge.toml",
            "--sweep",
            range,
            "--format",
            "json",
        ]);
        assert_eq!(code, Some(0), "{err}");
        json
    };
    let tonnes = sweep("mass=6000t:1500t:15000t");
    assert_eq!(sweep("mass=6e6:1.5e6:15e6"), tonnes);
    assert_eq!(sweep("mass=6e6kg:1.5e6kg:15e6kg"), tonnes);
    assert_eq!(tonnes["rows"][0]["mass_t"].as_f64(), Some(6000.0));
}
