//! The finite-frequency panel method against its own identities, on a body
//! without symmetry about the reference point: a floating half-ellipsoid
//! (semi-axes 2, 1, 0.8 m), moments about (0.3, 0.1, −0.2) m, with its lid.
//!
//! - Haskind's relation: the excitation from the radiation potentials
//!   equals the one from the diffraction problem, within 1 % of the largest
//!   component at each heading (Newman 1962; the tolerance);
//! - ω → 0: the heave excitation tends to the hydrostatic −ρ g A_wp (BODY z
//!   down) within 1 %, A_wp the faceted waterplane's area, and A(ω) to the
//!   rigid-wall limit computed apart within 1 %;
//! - the damping's diagonal is positive (energy leaves the body), and A and
//!   B are symmetric within 2 % of their largest value (the reciprocity
//!   the discretisation keeps only to its error; measured below).

use hydro::physics::Vector3;
use hydro::physics::bem::frequency::{WaveProblem, solve_frequency};
use hydro::physics::bem::influence::{Image, RankinePart};
use hydro::physics::bem::lid::waterplane_lid;
use hydro::physics::bem::limits::{FreeSurface, limit_added_mass};
use hydro::physics::bem::rankine::Panel;
use hydro::physics::bem::shapes::hemisphere;
use std::f64::consts::PI;

const RHO: f64 = 1025.0;
const G: f64 = 9.81;

/// The half-ellipsoid x²/4 + y² + z²/0.64 ≤ 1, z ≥ 0 (BODY z down): the
/// unit hemisphere's rings × sides panels scaled.
fn half_ellipsoid(rings: usize, sides: usize) -> Vec<Panel> {
    hemisphere(1.0, rings, sides)
        .iter()
        .map(|p| {
            let scaled: Vec<Vector3<f64>> = p
                .vertices
                .iter()
                .map(|v| Vector3::new(2.0 * v.x, v.y, 0.8 * v.z))
                .collect();
            Panel::new(&scaled).unwrap()
        })
        .collect()
}

struct Body {
    panels: Vec<Panel>,
    hull: usize,
}

fn body() -> Body {
    let mut panels = half_ellipsoid(12, 48);
    let hull = panels.len();
    let mean = panels.iter().map(|p| p.diameter).sum::<f64>() / hull as f64;
    panels.extend(waterplane_lid(&panels, mean));
    Body { panels, hull }
}

fn problem(body: &Body) -> WaveProblem<'_> {
    WaveProblem {
        panels: &body.panels,
        hull_panels: body.hull,
        reference: Vector3::new(0.3, 0.1, -0.2),
        rho: RHO,
        g: G,
        headings: vec![0.0, PI / 4.0, PI / 2.0, PI],
    }
}

#[test]
fn haskind_excitation_equals_the_diffraction_excitation() {
    let body = body();
    let problem = problem(&body);
    let rankine = RankinePart::new(&body.panels, Image::Same);
    let mut worst = 0.0f64;
    for omega in [0.8, 1.6, 2.4] {
        let s = solve_frequency(&problem, &rankine, omega).unwrap();
        for (h, (x, haskind)) in s.excitation.iter().zip(&s.haskind).enumerate() {
            let largest = x.iter().map(|c| c.norm()).fold(0.0, f64::max);
            for k in 0..6 {
                let gap = (x[k] - haskind[k]).norm() / largest;
                worst = worst.max(gap);
                assert!(
                    gap < 0.01,
                    "ω {omega}, heading {h}, mode {k}: diffraction {} vs Haskind {} ({gap:.1e})",
                    x[k],
                    haskind[k]
                );
            }
        }
    }
    eprintln!(
        "Haskind against diffraction: worst {:.2e} of the largest",
        worst
    );
}

#[test]
fn at_low_frequency_the_excitation_is_hydrostatic_and_the_added_mass_the_wall_limit() {
    let body = body();
    let problem = problem(&body);
    let rankine = RankinePart::new(&body.panels, Image::Same);
    let omega = 0.02;
    let s = solve_frequency(&problem, &rankine, omega).unwrap();
    // ∫ n_z dS over the wetted hull is the waterplane's area (the closed
    // surface's normals sum to zero; the lid of the waterplane has −z).
    let waterplane: f64 = body.panels[..body.hull]
        .iter()
        .map(|p| p.normal.z * p.area)
        .sum();
    for (h, x) in s.excitation.iter().enumerate() {
        let expected = -RHO * G * waterplane;
        let gap = (x[2].re - expected).abs() / expected.abs();
        assert!(gap < 0.01, "heading {h}: X3 {} vs −ρgA_wp {expected}", x[2]);
        assert!(
            x[2].im.abs() < 0.01 * expected.abs(),
            "heading {h}: X3 {}",
            x[2]
        );
    }
    let wall = limit_added_mass(
        &body.panels[..body.hull],
        FreeSurface::RigidWall,
        &problem.reference,
        RHO,
    )
    .unwrap();
    let largest = wall.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for r in 0..6 {
        for c in 0..6 {
            let gap = (s.added_mass[(r, c)] - wall[(r, c)]).abs() / largest;
            assert!(
                gap < 0.01,
                "A[{r}{c}] {} vs the wall limit {}",
                s.added_mass[(r, c)],
                wall[(r, c)]
            );
        }
    }
}

#[test]
fn damping_is_positive_and_the_matrices_nearly_symmetric() {
    let body = body();
    let problem = problem(&body);
    let rankine = RankinePart::new(&body.panels, Image::Same);
    let (mut asym_a, mut asym_b) = (0.0f64, 0.0f64);
    for omega in [0.8, 1.6, 2.4] {
        let s = solve_frequency(&problem, &rankine, omega).unwrap();
        let (la, lb) = (
            s.added_mass.iter().fold(0.0f64, |m, v| m.max(v.abs())),
            s.damping.iter().fold(0.0f64, |m, v| m.max(v.abs())),
        );
        for k in 0..6 {
            // Yaw of a body this slender radiates little; its B66 is small
            // but not negative beyond round-off of the largest.
            assert!(
                s.damping[(k, k)] > -1e-9 * lb,
                "ω {omega}: B{k}{k} = {}",
                s.damping[(k, k)]
            );
        }
        asym_a = asym_a.max((s.added_mass - s.added_mass.transpose()).abs().max() / la);
        asym_b = asym_b.max((s.damping - s.damping.transpose()).abs().max() / lb);
    }
    eprintln!("asymmetry: A {asym_a:.2e}, B {asym_b:.2e} of the largest");
    assert!(asym_a < 0.02 && asym_b < 0.02, "A {asym_a}, B {asym_b}");
}

#[test]
fn a_frequency_that_is_not_positive_or_panels_above_the_water_are_refused() {
    let body = body();
    let problem = problem(&body);
    let rankine = RankinePart::new(&body.panels, Image::Same);
    for omega in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = solve_frequency(&problem, &rankine, omega).unwrap_err();
        assert!(e.to_string().contains("ω"), "{e}");
    }
    let mut lifted = body.panels.clone();
    for p in &mut lifted[..body.hull] {
        *p = Panel::new(
            &p.vertices
                .iter()
                .map(|v| v - Vector3::new(0.0, 0.0, 0.5))
                .collect::<Vec<_>>(),
        )
        .unwrap();
    }
    let lifted_problem = WaveProblem {
        panels: &lifted,
        ..problem.clone()
    };
    let e = solve_frequency(&lifted_problem, &rankine, 1.0).unwrap_err();
    assert!(e.to_string().contains("below the free surface"), "{e}");
}
