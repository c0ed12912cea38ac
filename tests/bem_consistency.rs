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
//! - the damping from the energy flux far away (the Kochin function)
//!   equals the damping from the pressure within 1 % of each DOF's largest
//!   (the tolerance; an independent integral: sources in the far
//!   field against potentials on the hull);
//! - solved by its planes of symmetry (both, or y = 0 alone when moved
//!   forward), A, B, X and the limits equal the whole body's within 1e-9
//!   of their largest (the same equations, split exactly);
//! - the damping's diagonal is positive (energy leaves the body), and A and
//!   B are symmetric within 2 % of their largest value (the reciprocity
//!   the discretisation keeps only to its error; measured below).

use hydro::physics::Vector3;
use hydro::physics::bem::frequency::{WaveProblem, solve_frequency};
use hydro::physics::bem::influence::{Image, RankinePart};
use hydro::physics::bem::lid::waterplane_lid;
use hydro::physics::bem::limits::{FreeSurface, limit_added_mass, symmetric_limit_added_mass};
use hydro::physics::bem::rankine::Panel;
use hydro::physics::bem::shapes::hemisphere;
use hydro::physics::bem::symmetry::SymmetricPanels;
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
    /// Solved whole: the symmetry's reduction is held to it in
    /// `solving_by_the_planes_of_symmetry_changes_nothing`.
    whole: SymmetricPanels,
}

/// The hull's panels and a lid of cells the size of its mean panel.
fn with_lid(mut panels: Vec<Panel>) -> (Vec<Panel>, usize) {
    let hull = panels.len();
    let mean = panels.iter().map(|p| p.diameter).sum::<f64>() / hull as f64;
    panels.extend(waterplane_lid(&panels, mean));
    (panels, hull)
}

fn body() -> Body {
    let (panels, hull) = with_lid(half_ellipsoid(12, 48));
    let whole = SymmetricPanels::unreduced(&panels, hull);
    Body {
        panels,
        hull,
        whole,
    }
}

fn problem(body: &Body) -> WaveProblem<'_> {
    WaveProblem {
        body: &body.whole,
        reference: Vector3::new(0.3, 0.1, -0.2),
        rho: RHO,
        g: G,
        headings: vec![0.0, PI / 4.0, PI / 2.0, PI],
        depth: f64::INFINITY,
    }
}

#[test]
fn haskind_excitation_equals_the_diffraction_excitation() {
    let body = body();
    let problem = problem(&body);
    let rankine = RankinePart::new(&body.whole, Image::Same);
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
    let rankine = RankinePart::new(&body.whole, Image::Same);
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
    let rankine = RankinePart::new(&body.whole, Image::Same);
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
    let rankine = RankinePart::new(&body.whole, Image::Same);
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
    let lifted = SymmetricPanels::unreduced(&lifted, body.hull);
    let lifted_problem = WaveProblem {
        body: &lifted,
        ..problem.clone()
    };
    let e = solve_frequency(&lifted_problem, &rankine, 1.0).unwrap_err();
    assert!(e.to_string().contains("below the free surface"), "{e}");
}

#[test]
fn solving_by_the_planes_of_symmetry_changes_nothing() {
    // The half-ellipsoid has both planes; moved 0.4 m forward, y = 0 alone.
    // Moments about a point on neither plane and oblique headings: every
    // right-hand side has parts of every parity.
    for (shift, order) in [(0.0, 4), (0.4, 2)] {
        let moved: Vec<Panel> = half_ellipsoid(8, 32)
            .iter()
            .map(|p| {
                let v: Vec<Vector3<f64>> = p
                    .vertices
                    .iter()
                    .map(|v| v + Vector3::new(shift, 0.0, 0.0))
                    .collect();
                Panel::new(&v).unwrap()
            })
            .collect();
        let (panels, hull) = with_lid(moved);
        let whole = SymmetricPanels::unreduced(&panels, hull);
        let reduced = SymmetricPanels::largest(&panels, hull);
        assert_eq!(reduced.symmetry.order(), order);
        assert_eq!(reduced.whole_len(), panels.len());
        let solve = |body: &SymmetricPanels| {
            let problem = WaveProblem {
                body,
                reference: Vector3::new(0.3, 0.1, -0.2),
                rho: RHO,
                g: G,
                headings: vec![0.0, PI / 4.0, 2.0],
                depth: f64::INFINITY,
            };
            let rankine = RankinePart::new(body, Image::Same);
            solve_frequency(&problem, &rankine, 1.3).unwrap()
        };
        let (a, b) = (solve(&whole), solve(&reduced));
        let close = |x: &[f64], y: &[f64], what: &str| {
            let largest = x.iter().map(|v| v.abs()).fold(0.0, f64::max);
            let gap = x
                .iter()
                .zip(y)
                .map(|(p, q)| (p - q).abs())
                .fold(0.0, f64::max);
            assert!(
                gap <= 1e-9 * largest,
                "{what}, shift {shift}: {gap:e} of {largest:e}"
            );
        };
        close(a.added_mass.as_slice(), b.added_mass.as_slice(), "A");
        close(a.damping.as_slice(), b.damping.as_slice(), "B");
        let parts = |x: &[hydro::physics::waves::ComplexVector6]| -> Vec<f64> {
            x.iter()
                .flat_map(|v| v.iter().flat_map(|c| [c.re, c.im]))
                .collect()
        };
        close(&parts(&a.excitation), &parts(&b.excitation), "X");
        close(&parts(&a.haskind), &parts(&b.haskind), "Haskind's X");
        for surface in [FreeSurface::RigidWall, FreeSurface::ZeroPotential] {
            let reference = Vector3::new(0.3, 0.1, -0.2);
            let whole = limit_added_mass(&panels[..hull], surface, &reference, RHO).unwrap();
            let split = symmetric_limit_added_mass(&reduced, surface, &reference, RHO).unwrap();
            close(whole.as_slice(), split.as_slice(), "A in a limit");
        }
    }
}

#[test]
fn the_far_field_damping_equals_the_pressure_damping() {
    // On the 18 × 72 panels of the half-ellipsoid (by its symmetry): the
    // two integrals differ by the discretisation, which falls as the mesh
    // is refined (the worst, B11 at ω = 2.4: 1.2e-2 on 12 × 48, 7.4e-3 on
    // 18 × 72, 5.5e-3 on 24 × 96).
    let (panels, hull) = with_lid(half_ellipsoid(18, 72));
    let whole = SymmetricPanels::largest(&panels, hull);
    let body = Body {
        panels,
        hull,
        whole,
    };
    let problem = problem(&body);
    let rankine = RankinePart::new(&body.whole, Image::Same);
    let solutions: Vec<_> = [0.8, 1.6, 2.4]
        .iter()
        .map(|&omega| solve_frequency(&problem, &rankine, omega).unwrap())
        .collect();
    let largest = |j: usize| {
        solutions
            .iter()
            .map(|s| s.damping[(j, j)].abs())
            .fold(0.0, f64::max)
    };
    let mut worst = 0.0f64;
    for s in &solutions {
        for j in 0..6 {
            for k in 0..6 {
                let scale = (largest(j) * largest(k)).sqrt();
                let gap = (s.damping[(j, k)] - s.far_field_damping[(j, k)]).abs() / scale;
                worst = worst.max(gap);
                assert!(
                    gap < 0.01,
                    "ω {}: B{}{} {} by pressure, {} far away ({gap:.1e})",
                    s.omega,
                    j + 1,
                    k + 1,
                    s.damping[(j, k)],
                    s.far_field_damping[(j, k)]
                );
            }
        }
    }
    eprintln!("far field against pressure: worst {worst:.2e} of the largest");
}

#[test]
fn in_finite_depth_the_identities_hold_and_a_deep_bed_changes_nothing() {
    // The half-ellipsoid (draught 0.8 m, 18 × 72 panels by its symmetry) in
    // 1.6 m of water, Kh from 0.1 to 2.0: Haskind's excitation (with the
    // finite-depth incident wave cosh k(h − z)/cosh kh) equals the
    // diffraction's within 1 % of the largest, the far field's damping (its
    // cosh profile and N₀ cosh² kh) the pressure's within 1 % of each
    // pair's scale (measured 1.9e-3 and 7.7e-3; deep water on this mesh:
    // 7.4e-3), A and B are symmetric within 2 %, and the whole body gives
    // the split one's within 1e-9. At a bed 25 m down (Kh 6.5 at ω = 1.6,
    // still solved in finite depth) A, B and X are the deep water's within
    // 0.5 % of their largest (measured 4.8e-4: the bed's algebraic remnant).
    let (panels, hull) = with_lid(half_ellipsoid(18, 72));
    let reduced = SymmetricPanels::largest(&panels, hull);
    let solve = |body: &SymmetricPanels, depth: f64, omega: f64| {
        let problem = WaveProblem {
            body,
            reference: Vector3::new(0.3, 0.1, -0.2),
            rho: RHO,
            g: G,
            headings: vec![0.0, PI / 4.0, PI],
            depth,
        };
        let rankine = if depth.is_finite() {
            RankinePart::with_bed(body, Image::Same, depth)
        } else {
            RankinePart::new(body, Image::Same)
        };
        solve_frequency(&problem, &rankine, omega).unwrap()
    };
    let largest = |m: &[f64]| m.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let depth = 1.6;
    let (mut haskind_worst, mut far_worst) = (0.0f64, 0.0f64);
    for omega in [0.8, 1.6, 2.4, 3.5] {
        let s = solve(&reduced, depth, omega);
        for (x, h) in s.excitation.iter().zip(&s.haskind) {
            let scale = x.iter().map(|c| c.norm()).fold(0.0, f64::max);
            for k in 0..6 {
                haskind_worst = haskind_worst.max((x[k] - h[k]).norm() / scale);
            }
        }
        for j in 0..6 {
            for k in 0..6 {
                let scale = (s.damping[(j, j)].abs() * s.damping[(k, k)].abs()).sqrt();
                if scale > 1e-9 * largest(s.damping.as_slice()) {
                    let gap = (s.damping[(j, k)] - s.far_field_damping[(j, k)]).abs() / scale;
                    far_worst = far_worst.max(gap);
                }
                for m in [&s.added_mass, &s.damping] {
                    let gap = (m[(j, k)] - m[(k, j)]).abs() / largest(m.as_slice());
                    assert!(gap < 0.02, "ω {omega}: ({j}, {k}) asymmetric by {gap:.1e}");
                }
            }
        }
    }
    eprintln!("finite depth: Haskind {haskind_worst:.1e}, far field {far_worst:.1e}");
    assert!(haskind_worst < 0.01, "Haskind {haskind_worst:.2e}");
    assert!(far_worst < 0.01, "far field {far_worst:.2e}");
    let whole = SymmetricPanels::unreduced(&panels, hull);
    let (a, b) = (solve(&whole, depth, 2.0), solve(&reduced, depth, 2.0));
    for (x, y) in [(&a.added_mass, &b.added_mass), (&a.damping, &b.damping)] {
        let gap = (x - y).abs().max();
        assert!(gap <= 1e-9 * largest(x.as_slice()), "split: {gap:e}");
    }
    let (bed, deep) = (
        solve(&reduced, 25.0, 1.6),
        solve(&reduced, f64::INFINITY, 1.6),
    );
    for (x, y, what) in [
        (&bed.added_mass, &deep.added_mass, "A"),
        (&bed.damping, &deep.damping, "B"),
    ] {
        let gap = (x - y).abs().max() / largest(y.as_slice());
        eprintln!("25 m against deep water: {what} {gap:.1e}");
        assert!(gap < 5e-3, "{what}: {gap:.1e}");
    }
    let gap = bed.excitation[0]
        .iter()
        .zip(deep.excitation[0].iter())
        .map(|(p, q)| (p - q).norm())
        .fold(0.0, f64::max)
        / deep.excitation[0]
            .iter()
            .map(|c| c.norm())
            .fold(0.0, f64::max);
    eprintln!("25 m against deep water: X {gap:.1e}");
    assert!(gap < 5e-3, "X: {gap:.1e}");
}

#[test]
fn the_reference_point_moves_the_coefficients_as_the_transport_matrix_says() {
    // Two ways to the coefficients about P = (0.3, 0.1, −0.2) m: the
    // pressure's moments integrated about P by the solver, and the solution
    // about CO moved by X_P = H(−r)ᵀ X_CO H(−r), M_P = M_CO − r × F (what
    // `hydro bem --about` writes). Within 1e-9 of each matrix's largest.
    use hydro::physics::frames::matrix_about_point;
    use hydro::physics::waves::Excitation;
    let body = body();
    let about_p = problem(&body);
    let about_co = WaveProblem {
        reference: Vector3::zeros(),
        ..problem(&body)
    };
    let r = about_p.reference;
    let rankine = RankinePart::new(&body.whole, Image::Same);
    for omega in [0.6, 1.8] {
        let p = solve_frequency(&about_p, &rankine, omega).unwrap();
        let co = solve_frequency(&about_co, &rankine, omega).unwrap();
        for (what, at_p, moved) in [
            ("A", p.added_mass, matrix_about_point(&co.added_mass, &r)),
            ("B", p.damping, matrix_about_point(&co.damping, &r)),
        ] {
            let gap = (at_p - moved).amax() / at_p.amax();
            assert!(gap < 1e-9, "ω {omega}: {what} about P differs by {gap:.1e}");
        }
        let excitation = Excitation::new(
            vec![omega],
            about_co.headings.clone(),
            co.excitation.iter().map(|x| vec![*x]).collect(),
        )
        .unwrap()
        .moments_about(&r);
        for (h, x) in p.excitation.iter().enumerate() {
            let largest = x.iter().map(|c| c.norm()).fold(0.0, f64::max);
            let gap = (x - excitation.force[h][0])
                .iter()
                .map(|c| c.norm())
                .fold(0.0, f64::max)
                / largest;
            assert!(
                gap < 1e-9,
                "ω {omega}, heading {h}: X about P differs by {gap:.1e}"
            );
        }
    }
}
