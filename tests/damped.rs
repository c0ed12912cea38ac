//! The damped eigenproblem (issue 13): (λ² M + λ D + G) x = 0 for each coupled
//! mode. Checked against the modal damping ratio where damping is light, and
//! λ itself against the problem's matrices: Q(λ) = λ² M + λ D + G, built here
//! from the library's M, D, G at the mode's ω, is singular at the reported λ.

mod common;

use hydro::input::vessel_file::load_vessel;
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use hydro::physics::motion::periods::OscillationProblem;
use nalgebra::{Complex, DMatrix};
use std::path::Path;

fn coupled(vessel: &str) -> Vec<serde_json::Value> {
    let (code, json, err) = common::periods_run(vessel);
    assert_eq!(code, Some(0), "{err}");
    json["coupled"].as_array().unwrap().clone()
}

#[test]
fn light_damping_gives_the_modal_ratio_and_heavier_damping_differs_a_little() {
    // The semi-submersible's roll (ζ ≈ 0.05) and the tanker's modes (ζ 0.05 to
    // 0.19): the state-space ζ against φᵀDφ/(2ωφᵀMφ) of the undamped shape.
    // Measured: semisub roll equal to 4e-8; tanker roll 0.6 %, heave and pitch
    // 1.1 % (the damping couples the modes the undamped shape leaves apart).
    for m in coupled("vessels/semisub.toml") {
        if m["mode"] == "roll" {
            let (q, modal) = (
                m["zeta"].as_f64().unwrap(),
                m["zeta_modal"].as_f64().unwrap(),
            );
            assert!((q / modal - 1.0).abs() < 1e-6, "{q} vs {modal}");
        }
    }
    for m in coupled("vessels/tanker.toml") {
        let (q, modal) = (
            m["zeta"].as_f64().unwrap(),
            m["zeta_modal"].as_f64().unwrap(),
        );
        assert!(
            (q / modal - 1.0).abs() < 0.02,
            "{}: {q} vs {modal}",
            m["mode"]
        );
        // T_d = 2π/Im λ with Im λ = ω_n √(1 − ζ²) within the same few per cent.
        let t = m["T_s"].as_f64().unwrap();
        let td = m["T_damped_s"].as_f64().unwrap();
        assert!(td > t, "{}", m["mode"]);
    }
}

#[test]
fn the_reported_eigenvalue_makes_the_quadratic_matrix_singular() {
    let l = load_vessel(Path::new("vessels/tanker.toml")).unwrap();
    let d = l.dynamics.clone().unwrap();
    let g = restoring_matrix(&l.vessel).unwrap();
    let p = OscillationProblem::new(&g, &d);
    for m in coupled("vessels/tanker.toml") {
        let omega = m["omega_rad_s"].as_f64().unwrap();
        let zeta = m["zeta"].as_f64().unwrap();
        let td = m["T_damped_s"].as_f64().unwrap();
        // λ = −ζ ω_n + j 2π/T_d, with ω_n = |λ|: ω_n² = (ζω_n)² + (2π/T_d)².
        let im = 2.0 * std::f64::consts::PI / td;
        let omega_n = im / (1.0 - zeta * zeta).sqrt();
        let lambda = Complex::new(-zeta * omega_n, im);
        let mass = p.rigid_body_mass + d.added_mass.added_mass_at(omega).unwrap();
        let damping = d.added_mass.damping_at(omega) + p.external_damping;
        let q = DMatrix::from_fn(6, 6, |i, j| {
            lambda * lambda * mass[(i, j)]
                + lambda * damping[(i, j)]
                + Complex::new(p.restoring[(i, j)], 0.0)
        });
        // Scaled by the diagonal so that each row and column is O(1).
        let scale: Vec<f64> = (0..6)
            .map(|i| {
                (p.restoring[(i, i)].abs() + omega * omega * mass[(i, i)].abs())
                    .sqrt()
                    .max(1e-300)
            })
            .collect();
        let scaled = DMatrix::from_fn(6, 6, |i, j| q[(i, j)] / (scale[i] * scale[j]));
        let s = scaled.svd(false, false).singular_values;
        let ratio = s.min() / s.max();
        assert!(ratio < 1e-9, "{}: σ_min/σ_max = {ratio:e}", m["mode"]);
    }
}
