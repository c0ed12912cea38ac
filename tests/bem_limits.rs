//! The panel method's added mass in the limits of frequency against closed
//! forms (issue 35, the first steps): a sphere and a prolate spheroid deep
//! in the fluid (Lamb 1932, *Hydrodynamics*, §92 and §373: ½ρV for the
//! sphere, k₁ and k₂ for the spheroid), on two kinds of mesh (a cube
//! projected onto the sphere, and latitude–longitude panels); and a floating
//! hemisphere, which with its mirror image is a sphere: as ω → ∞ (φ = 0 on
//! the surface) heaving, and as ω → 0 (a rigid wall) surging, so that both
//! added masses are half the hemisphere's displaced mass, exactly the
//! sphere's halved on the same panels.

use hydro::physics::Vector3;
use hydro::physics::bem::limits::{FreeSurface, limit_added_mass};
use hydro::physics::bem::rankine::Panel;
use std::f64::consts::PI;

/// The panel of a face of a body about the origin, its normal turned
/// outward; none for a degenerate face, or one above the water (z < 0) when
/// only the wetted half is wanted.
fn outward(mut face: Vec<Vector3<f64>>, lower_half: bool) -> Option<Panel> {
    let mut panel = Panel::new(&face)?;
    if panel.normal.dot(&panel.centroid) < 0.0 {
        face.reverse();
        panel = Panel::new(&face)?;
    }
    (!lower_half || panel.centroid.z >= 0.0).then_some(panel)
}

/// A spheroid x²/a² + (y² + z²)/b² = 1 as latitude–longitude panels
/// (`rings` from pole to pole along x, `sides` round), normals outward; with
/// `lower_half`, only the part at z ≥ 0 (BODY z down: under the water).
fn spheroid(a: f64, b: f64, rings: usize, sides: usize, lower_half: bool) -> Vec<Panel> {
    // Rings equally spaced in the polar angle from the x axis.
    let point = |i: usize, j: usize| {
        let t = PI * i as f64 / rings as f64;
        let f = 2.0 * PI * j as f64 / sides as f64;
        Vector3::new(a * t.cos(), b * t.sin() * f.cos(), b * t.sin() * f.sin())
    };
    let mut panels = Vec::new();
    for i in 0..rings {
        for j in 0..sides {
            let mut face = vec![
                point(i, j),
                point(i + 1, j),
                point(i + 1, j + 1),
                point(i, j + 1),
            ];
            face.dedup_by(|p, q| (*p - *q).norm() < 1e-12);
            if (face[0] - face[face.len() - 1]).norm() < 1e-12 {
                face.pop();
            }
            panels.extend(outward(face, lower_half));
        }
    }
    panels
}

/// Lamb's coefficients of a prolate spheroid of axes a > b: (k₁ along its
/// axis, k₂ across it), the added mass over the displaced mass.
fn lamb_prolate(a: f64, b: f64) -> (f64, f64) {
    let e = (1.0 - b * b / (a * a)).sqrt();
    let log = ((1.0 + e) / (1.0 - e)).ln();
    let alpha = 2.0 * (1.0 - e * e) / e.powi(3) * (0.5 * log - e);
    let beta = 1.0 / (e * e) - (1.0 - e * e) / (2.0 * e.powi(3)) * log;
    (alpha / (2.0 - alpha), beta / (2.0 - beta))
}

#[test]
fn panels_above_the_water_or_none_are_refused() {
    let above = spheroid(1.0, 1.0, 8, 8, false);
    let err =
        limit_added_mass(&above, FreeSurface::RigidWall, &Vector3::zeros(), 1025.0).unwrap_err();
    assert!(err.to_string().contains("below the free surface"), "{err}");
    let err = limit_added_mass(&[], FreeSurface::Absent, &Vector3::zeros(), 1025.0).unwrap_err();
    assert!(err.to_string().contains("at least one"), "{err}");
}

/// A sphere of radius r from a cube of n × n panels a face projected onto
/// it (n even: the equator z = 0 is a line of vertices); with `lower_half`
/// only z ≥ 0 (under the water, BODY z down).
fn cubed_sphere(r: f64, n: usize, lower_half: bool) -> Vec<Panel> {
    let mut panels = Vec::new();
    for axis in 0..3 {
        for side in [-1.0, 1.0] {
            for i in 0..n {
                for j in 0..n {
                    let corner = |a: usize, b: usize| {
                        let mut p = Vector3::zeros();
                        p[axis] = side;
                        // Equal angles rather than equal lengths on the cube.
                        let u = (PI / 4.0 * (2.0 * a as f64 / n as f64 - 1.0)).tan();
                        let v = (PI / 4.0 * (2.0 * b as f64 / n as f64 - 1.0)).tan();
                        p[(axis + 1) % 3] = u;
                        p[(axis + 2) % 3] = v;
                        p.normalize() * r
                    };
                    let face = vec![
                        corner(i, j),
                        corner(i + 1, j),
                        corner(i + 1, j + 1),
                        corner(i, j + 1),
                    ];
                    panels.extend(outward(face, lower_half));
                }
            }
        }
    }
    panels
}

#[test]
fn a_sphere_deep_in_the_fluid_has_half_its_displaced_mass() {
    // 0.5 ρ V in every translation, no coupling, nothing in rotation, A
    // symmetric: within 1 % on 384 and 864 panels of a cube projected onto
    // the sphere, within 1.5 % on 648 latitude–longitude panels.
    let (r, rho): (f64, f64) = (2.0, 1025.0);
    let displaced = rho * 4.0 / 3.0 * PI * r.powi(3);
    for (panels, tolerance) in [
        (cubed_sphere(r, 8, false), 0.01),
        (cubed_sphere(r, 12, false), 0.01),
        (spheroid(r, r, 18, 36, false), 0.015),
    ] {
        let n = panels.len();
        let a = limit_added_mass(&panels, FreeSurface::Absent, &Vector3::zeros(), rho).unwrap();
        for k in 0..3 {
            let share = a[(k, k)] / displaced;
            assert!(
                (share - 0.5).abs() < tolerance * 0.5,
                "{n} panels: A{k}{k}/ρV = {share}"
            );
        }
        let largest = a.abs().max();
        for (i, j) in [(0, 1), (0, 2), (1, 2), (0, 4), (1, 3), (2, 3)] {
            assert!(
                a[(i, j)].abs() < 2e-3 * largest,
                "{n}: A{i}{j} = {}",
                a[(i, j)]
            );
        }
        for k in 3..6 {
            assert!(
                a[(k, k)].abs() < 2e-3 * largest,
                "{n}: A{k}{k} = {}",
                a[(k, k)]
            );
        }
        assert!(
            (a - a.transpose()).abs().max() < 5e-3 * largest,
            "{n}: not symmetric"
        );
    }
}

#[test]
fn a_prolate_spheroid_deep_in_the_fluid_meets_lambs_coefficients() {
    let (a, b, rho) = (2.0, 1.0, 1.0);
    let (k1, k2) = lamb_prolate(a, b);
    let displaced = rho * 4.0 / 3.0 * PI * a * b * b;
    let panels = spheroid(a, b, 24, 32, false);
    let m = limit_added_mass(&panels, FreeSurface::Absent, &Vector3::zeros(), rho).unwrap();
    let (axial, lateral) = (m[(0, 0)] / displaced, m[(1, 1)] / displaced);
    assert!((axial - k1).abs() < 0.03 * k1, "k1 {axial} vs Lamb {k1}");
    assert!(
        (lateral - k2).abs() < 0.015 * k2,
        "k2 {lateral} vs Lamb {k2}"
    );
    assert!((m[(2, 2)] - m[(1, 1)]).abs() < 0.01 * m[(1, 1)]);
}

#[test]
fn a_floating_hemisphere_is_half_a_sphere_in_its_mirror() {
    let (r, rho): (f64, f64) = (1.0, 1025.0);
    let displaced = rho * 2.0 / 3.0 * PI * r.powi(3);
    let wetted = cubed_sphere(r, 12, true);
    let high =
        limit_added_mass(&wetted, FreeSurface::ZeroPotential, &Vector3::zeros(), rho).unwrap();
    let low = limit_added_mass(&wetted, FreeSurface::RigidWall, &Vector3::zeros(), rho).unwrap();
    // The mirror makes the whole sphere of the same panels: its added mass
    // deep in the fluid, halved, to round-off.
    let whole = cubed_sphere(r, 12, false);
    let deep = limit_added_mass(&whole, FreeSurface::Absent, &Vector3::zeros(), rho).unwrap();
    assert!((high[(2, 2)] - deep[(2, 2)] / 2.0).abs() < 1e-6 * deep[(2, 2)]);
    assert!((low[(0, 0)] - deep[(0, 0)] / 2.0).abs() < 1e-6 * deep[(0, 0)]);
    // ω → ∞: heave as a whole sphere's, halved; ω → 0: surge likewise.
    for (what, value) in [
        ("A33(∞)", high[(2, 2)]),
        ("A11(0)", low[(0, 0)]),
        ("A22(0)", low[(1, 1)]),
    ] {
        let share = value / displaced;
        assert!((share - 0.5).abs() < 0.005, "{what} {share}");
    }
    // As ω → 0, heave squeezes the mirror image: more added mass than at
    // ω → ∞, and Hulme's table (0.8627 at kR = 0.1, falling towards 0.39 at
    // kR = 1.8) rises from below it as kR → 0.
    let heave_low = low[(2, 2)] / displaced;
    assert!((0.80..0.8627).contains(&heave_low), "A33(0) {heave_low}");
}

/// The images of a source over a bed `h` deep as ω → ∞ summed one by one,
/// period after period (no tail), at `p`: a second method for the series
/// and its integral tail. Each period's four images (+ at ζ + 4nh and
/// 2h − ζ + 4nh, − at −ζ + 4nh and 2h + ζ + 4nh) of no net charge nor
/// dipole fall as 1/n³, so `periods` of them leave ~1/periods² of the
/// first's.
fn images_one_by_one(panel: &Panel, p: &Vector3<f64>, h: f64, periods: i32) -> (f64, Vector3<f64>) {
    let (mut source, mut gradient) = (0.0, Vector3::zeros());
    for n in -periods..=periods {
        let shift = 4.0 * h * n as f64;
        for (z_image, sign, reflected) in [
            (shift, 1.0, false),
            (shift, -1.0, true),
            (2.0 * h + shift, 1.0, true),
            (2.0 * h + shift, -1.0, false),
        ] {
            if n == 0 && z_image == 0.0 {
                continue;
            }
            // The image panel itself, its vertices moved or mirrored.
            let vertices: Vec<Vector3<f64>> = panel
                .vertices
                .iter()
                .map(|v| {
                    Vector3::new(
                        v.x,
                        v.y,
                        if reflected {
                            z_image - v.z
                        } else {
                            v.z + z_image
                        },
                    )
                })
                .collect();
            let image = Panel::new(&vertices).unwrap();
            let influence = image.influence(p);
            source += sign * influence.source;
            gradient += sign * influence.gradient;
        }
    }
    (source, gradient)
}

#[test]
fn the_image_series_over_a_bed_is_its_images_summed_one_by_one() {
    use hydro::physics::bem::influence::infinite_frequency_images;
    // A panel of 0.3 m at 0.5 m, field points from the surface to the bed
    // of 2 m and up to 6 m across: the series (4 periods and the tail's
    // integral) against 3000 periods summed, within 1e-6 of the larger of
    // the result and the first image's 1/(2h) (gradient: 1/(2h)²).
    let h = 2.0;
    let panel = Panel::new(&[
        Vector3::new(0.0, 0.0, 0.4),
        Vector3::new(0.3, 0.0, 0.5),
        Vector3::new(0.3, 0.3, 0.6),
        Vector3::new(0.0, 0.3, 0.5),
    ])
    .unwrap();
    let mut worst: f64 = 0.0;
    for p in [
        Vector3::new(0.1, 0.2, 0.0),
        Vector3::new(1.0, -0.5, 0.7),
        Vector3::new(0.2, 0.1, 1.9),
        Vector3::new(6.0, 2.0, 1.2),
        Vector3::new(0.15, 0.15, 0.3),
    ] {
        let (s, g) = infinite_frequency_images(&panel, &p, h);
        let (s_ref, g_ref) = images_one_by_one(&panel, &p, h, 3000);
        let scale = s_ref.abs().max(panel.area / (2.0 * h));
        let error = (s - s_ref).abs() / scale;
        let g_error = (g - g_ref).norm() / g_ref.norm().max(panel.area / (4.0 * h * h));
        assert!(error < 1e-6, "at {p:?}: {s} against {s_ref} ({error:.1e})");
        assert!(
            g_error < 1e-6,
            "at {p:?}: {g:?} against {g_ref:?} ({g_error:.1e})"
        );
        worst = worst.max(error).max(g_error);
    }
    eprintln!("image series against one by one: worst {worst:.1e}");
}

#[test]
fn as_the_bed_goes_down_the_infinite_frequency_limit_is_deep_water_s() {
    use hydro::physics::bem::limits::infinite_frequency_over_bed;
    use hydro::physics::bem::symmetry::SymmetricPanels;
    // The floating hemisphere of 1 m (8 × 32 panels) as ω → ∞: with the
    // bed at 1.5 m heave's added mass is larger than deep water's (a rigid
    // wall under a body moving towards it), and as the bed goes down it
    // tends to deep water's, the difference falling with the bed's distance.
    let hull = hydro::physics::bem::shapes::hemisphere(1.0, 8, 32);
    let body = SymmetricPanels::largest(&hull, hull.len());
    let reference = Vector3::zeros();
    let deep = limit_added_mass(&hull, FreeSurface::ZeroPotential, &reference, 1.0).unwrap();
    let mut last = f64::INFINITY;
    for depth in [1.5, 3.0, 6.0, 24.0] {
        let a = infinite_frequency_over_bed(&body, depth, &reference, 1.0).unwrap();
        let gap = (a - deep).abs().max() / deep.abs().max();
        eprintln!("bed at {depth} m: A(∞) differs from deep water's by {gap:.2e}");
        if depth == 1.5 {
            assert!(
                a[(2, 2)] > deep[(2, 2)] * 1.01,
                "{} vs {}",
                a[(2, 2)],
                deep[(2, 2)]
            );
        }
        assert!(gap < last, "{depth} m: {gap:.2e} after {last:.2e}");
        last = gap;
    }
    assert!(last < 1e-3, "{last:.2e}");
}
