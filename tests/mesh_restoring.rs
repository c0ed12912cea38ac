//! Restoring forces exactly from a hull mesh (issue 13): g(η) of the shipped
//! 40 × 10 × 6 m box barge (vessels/barge-mesh.toml) against a second method
//! written here, the box's cross-section clipped by the water line in 2-D
//! (its area and centroid by the shoelace formula), which also agrees with the
//! wall-sided formula GZ = sin φ (GM + ½ BM tan² φ) until the deck edge goes
//! under; and the free roll of `hydro simulate` on the mesh against the
//! period and the energy that this restoring curve predicts.

mod common;

use hydro::input::vessel_file::load_vessel;
use hydro::physics::Vector6;
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use hydro::physics::mesh::{Position, mesh_restoring_forces};
use hydro::physics::motion::periods::OscillationProblem;
use hydro::physics::motion::simulate::{
    MotionProblem, Tolerance, integrate, measured_period_and_decrement,
};

const L: f64 = 40.0;
const B: f64 = 10.0;
const D: f64 = 6.0;
const T: f64 = 3.0;
const RHO_G: f64 = 1025.0 * 9.81;

fn barge() -> hydro::input::vessel_file::LoadedVessel {
    load_vessel(std::path::Path::new("vessels/barge-mesh.toml")).unwrap()
}

/// Area and centroid of the part of a convex polygon where a u + b v + c > 0
/// (Sutherland–Hodgman against one line, then the shoelace formula).
fn wet_section(poly: &[(f64, f64)], a: f64, b: f64, c: f64) -> (f64, f64, f64) {
    let side = |p: (f64, f64)| a * p.0 + b * p.1 + c;
    let mut out = Vec::new();
    for i in 0..poly.len() {
        let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
        let (sp, sq) = (side(p), side(q));
        if sp >= 0.0 {
            out.push(p);
        }
        if (sp >= 0.0) != (sq >= 0.0) {
            let u = sp / (sp - sq);
            out.push((p.0 + u * (q.0 - p.0), p.1 + u * (q.1 - p.1)));
        }
    }
    let (mut area, mut cu, mut cv) = (0.0, 0.0, 0.0);
    for i in 0..out.len() {
        let (p, q) = (out[i], out[(i + 1) % out.len()]);
        let cross = p.0 * q.1 - q.0 * p.1;
        area += cross / 2.0;
        cu += (p.0 + q.0) * cross / 6.0;
        cv += (p.1 + q.1) * cross / 6.0;
    }
    if area.abs() < 1e-300 {
        (0.0, 0.0, 0.0)
    } else {
        (area, cu / area, cv / area)
    }
}

/// The box's buoyancy ρg ∇ and the wet section's centroid (u, z) in the
/// plane of its `width` (the section carried along `length`), the water where
/// s u + c z + z₀ > 0.
fn box_section_buoyancy(width: f64, length: f64, s: f64, c: f64, z0: f64) -> (f64, f64, f64) {
    let rect = [
        (-width / 2.0, -(D - T)),
        (width / 2.0, -(D - T)),
        (width / 2.0, T),
        (-width / 2.0, T),
    ];
    let (area, u_b, z_b) = wet_section(&rect, s, c, z0);
    (RHO_G * length * area, u_b, z_b)
}

/// g(η) at heave z and heel φ (θ = 0) from the cross-section: the water is
/// where the earth depth sφ y + cφ z + z₀ > 0 (BODY y starboard, z down);
/// then Fossen's eq. (4.6) written out with y_g = 0.
fn heel_reference(weight: f64, z_g: f64, z0: f64, phi: f64) -> Vector6<f64> {
    let (sp, cp) = phi.sin_cos();
    let (buoyancy, y_b, z_b) = box_section_buoyancy(B, L, sp, cp, z0);
    let net = weight - buoyancy;
    Vector6::new(
        0.0,
        -net * sp,
        -net * cp,
        y_b * buoyancy * cp + (z_g * weight - z_b * buoyancy) * sp,
        0.0,
        0.0,
    )
}

/// g(η) at heave z and trim θ (φ = 0) from the length-wise section (x, z):
/// earth depth −sθ x + cθ z + z₀ > 0.
fn trim_reference(weight: f64, z_g: f64, z0: f64, theta: f64) -> Vector6<f64> {
    let (st, ct) = theta.sin_cos();
    let (buoyancy, x_b, z_b) = box_section_buoyancy(L, B, -st, ct, z0);
    let net = weight - buoyancy;
    Vector6::new(
        net * st,
        0.0,
        -net * ct,
        0.0,
        (z_g * weight - z_b * buoyancy) * st - x_b * buoyancy * ct,
        0.0,
    )
}

#[test]
fn mesh_restoring_equals_the_cross_section_at_any_heel_and_trim() {
    let loaded = barge();
    let v = &loaded.vessel;
    let mesh = &loaded
        .hull
        .as_ref()
        .expect("the barge has a hull mesh")
        .mesh;
    let (w, z_g) = (v.weight(), v.centre_of_gravity.z);
    let scale = w * B; // a moment's scale
    let mut checked = 0;
    for z0 in [-1.0, -0.3, 0.0, 0.4, 1.2] {
        for deg in (0..=90i32).step_by(5).chain([-13, -37, -71]) {
            let a = (deg as f64).to_radians();
            let heel = mesh_restoring_forces(
                mesh,
                RHO_G,
                w,
                &v.centre_of_gravity,
                &Position {
                    z: z0,
                    phi: a,
                    theta: 0.0,
                },
            )
            .unwrap();
            let expected = heel_reference(w, z_g, z0, a);
            assert!(
                (heel - expected).amax() < 1e-9 * scale,
                "z {z0} φ {deg}°: {heel:?} vs {expected:?}"
            );
            if deg.abs() <= 30 {
                let pitch = mesh_restoring_forces(
                    mesh,
                    RHO_G,
                    w,
                    &v.centre_of_gravity,
                    &Position {
                        z: z0,
                        phi: 0.0,
                        theta: a,
                    },
                )
                .unwrap();
                let expected = trim_reference(w, z_g, z0, a);
                assert!(
                    (pitch - expected).amax() < 1e-9 * w * L,
                    "z {z0} θ {deg}°: {pitch:?} vs {expected:?}"
                );
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 5 * 22);
}

#[test]
fn the_cross_section_is_the_wall_sided_formula_until_the_deck_edge_goes_under() {
    // The second method's own check: GZ = sin φ (GM + ½ BM tan² φ) while
    // tan φ < freeboard / (B/2) = 0.6 (31°), with GM = KB + BM − KG.
    let loaded = barge();
    let v = &loaded.vessel;
    let (kb, kg, bm) = (T / 2.0, T - v.centre_of_gravity.z, B * B / (12.0 * T));
    let gm = kb + bm - kg;
    assert!((gm - (1.5 + 100.0 / 36.0 - 2.5)).abs() < 1e-12);
    for deg in 1..31 {
        let phi = (deg as f64).to_radians();
        let gz = phi.sin() * (gm + 0.5 * bm * phi.tan().powi(2));
        let g4 = heel_reference(v.weight(), v.centre_of_gravity.z, 0.0, phi)[3];
        assert!(
            (g4 - v.weight() * gz).abs() < 1e-9 * v.weight(),
            "{deg}°: {g4} vs {}",
            v.weight() * gz
        );
    }
}

#[test]
fn mesh_restoring_linearises_to_the_box_closed_form_g() {
    // ∂g/∂η at rest by central differences against G33 = ρgLB,
    // G44 = ρg∇GM_T, G55 = ρg∇GM_L of the box, every other entry 0.
    let loaded = barge();
    let v = &loaded.vessel;
    let mesh = &loaded.hull.as_ref().unwrap().mesh;
    let volume = L * B * T;
    let lever = T / 2.0 - (T - v.centre_of_gravity.z);
    let expected = [
        RHO_G * L * B,
        RHO_G * volume * (B * B / (12.0 * T) + lever),
        RHO_G * volume * (L * L / (12.0 * T) + lever),
    ];
    let g = |z: f64, phi: f64, theta: f64| {
        mesh_restoring_forces(
            mesh,
            RHO_G,
            v.weight(),
            &v.centre_of_gravity,
            &Position { z, phi, theta },
        )
        .unwrap()
    };
    let h = 1e-5;
    for (k, column) in [
        (g(h, 0.0, 0.0) - g(-h, 0.0, 0.0)) / (2.0 * h),
        (g(0.0, h, 0.0) - g(0.0, -h, 0.0)) / (2.0 * h),
        (g(0.0, 0.0, h) - g(0.0, 0.0, -h)) / (2.0 * h),
    ]
    .iter()
    .enumerate()
    {
        for i in 0..6 {
            let want = if i == k + 2 { expected[k] } else { 0.0 };
            assert!(
                (column[i] - want).abs() < 1e-6 * expected[k],
                "G[{i}][{}] = {} vs {want}",
                k + 2,
                column[i]
            );
        }
    }
}

/// V(φ) = ∫₀^φ g4 dφ' of the cross-section (z = 0, where the volume stays
/// ρgLBT at every heel: the water line through the section's centre halves
/// it), by 16-point Gauss–Legendre on each side of the deck-edge angle, where
/// g4 has a kink.
fn roll_potential(weight: f64, z_g: f64, phi: f64) -> f64 {
    // Nodes and weights of the 16-point rule on [−1, 1] (half of them).
    const X: [f64; 8] = [
        0.0950125098376374,
        0.2816035507792589,
        0.4580167776572274,
        0.6178762444026438,
        0.755404408355003,
        0.8656312023878318,
        0.9445750230732326,
        0.9894009349916499,
    ];
    const W: [f64; 8] = [
        0.1894506104550685,
        0.1826034150449236,
        0.1691565193950025,
        0.1495959888165767,
        0.1246289712555339,
        0.0951585116824928,
        0.0622535239386479,
        0.0271524594117541,
    ];
    let kink = ((D - T) / (B / 2.0)).atan();
    let piece = |a: f64, b: f64| {
        let (m, r) = ((a + b) / 2.0, (b - a) / 2.0);
        X.iter()
            .zip(W)
            .map(|(x, w)| {
                w * (heel_reference(weight, z_g, 0.0, m + r * x)[3]
                    + heel_reference(weight, z_g, 0.0, m - r * x)[3])
            })
            .sum::<f64>()
            * r
    };
    let a = phi.abs();
    if a <= kink {
        piece(0.0, a)
    } else {
        piece(0.0, kink) + piece(kink, a)
    }
}

/// The undamped roll from φ₀ on the mesh's restoring: (energy drift, measured
/// period, the energy integral's period T = 4 ∫₀^φ₀ dφ / √(2 (V(φ₀) − V(φ)) / I)
/// with I = M44 − M4u M_uu⁻¹ Mu4 over the unrestored surge, sway and yaw,
/// whose momenta stay 0).
fn free_roll_on_the_mesh(phi0_deg: f64) -> (f64, f64, f64) {
    let loaded = barge();
    let v = &loaded.vessel;
    let mesh = &loaded.hull.as_ref().unwrap().mesh;
    let d = loaded.dynamics.clone().unwrap();
    let p = OscillationProblem::new(&restoring_matrix(v).unwrap(), &d);
    let omega = 1.0;
    let mass = p.rigid_body_mass + d.added_mass.added_mass_at(omega).unwrap();
    let free = [0, 1, 5];
    let muu = nalgebra::Matrix3::from_fn(|i, j| mass[(free[i], free[j])]);
    // A BEM run's A is symmetric only to its discretisation (Capytaine's
    // A24 and A42 differ by 3 %): the row and the column each where it acts.
    let mu4 = nalgebra::Vector3::from_fn(|i, _| mass[(free[i], 3)]);
    let m4u = nalgebra::RowVector3::from_fn(|_, j| mass[(3, free[j])]);
    let inertia = mass[(3, 3)] - (m4u * muu.try_inverse().unwrap() * mu4)[0];
    let (w, z_g) = (v.weight(), v.centre_of_gravity.z);
    let restoring = |eta: &Vector6<f64>| {
        mesh_restoring_forces(
            mesh,
            RHO_G,
            w,
            &v.centre_of_gravity,
            &Position {
                z: eta[2],
                phi: eta[3],
                theta: eta[4],
            },
        )
    };
    let motion = MotionProblem {
        mass,
        damping: nalgebra::Matrix6::zeros(),
        quadratic_roll_damping: 0.0,
        restoring: &restoring,
        forcing: None,
    };
    let phi0 = phi0_deg.to_radians();
    let expected = common::energy_integral_period(
        phi0,
        inertia,
        |phi| roll_potential(w, z_g, phi),
        heel_reference(w, z_g, 0.0, phi0)[3],
    );
    let trace = integrate(
        &motion,
        (
            Vector6::new(0.0, 0.0, 0.0, phi0, 0.0, 0.0),
            Vector6::zeros(),
        ),
        20.0 * expected,
        expected / 200.0,
        Tolerance {
            relative: 1e-11,
            absolute_position: 1e-12,
            absolute_velocity: 1e-12,
        },
    )
    .unwrap();
    // The reduced roll equation I φ̈ + g4(φ) = 0 conserves ½ I φ̇² + V(φ).
    let energy = |s: &hydro::physics::motion::simulate::Sample| {
        0.5 * inertia * s.velocity[3].powi(2) + roll_potential(w, z_g, s.eta[3])
    };
    let e0 = energy(&trace.samples[0]);
    let drift = trace
        .samples
        .iter()
        .map(|s| (energy(s) / e0 - 1.0).abs())
        .fold(0.0, f64::max);
    let t: Vec<f64> = trace.samples.iter().map(|s| s.t).collect();
    let x: Vec<f64> = trace.samples.iter().map(|s| s.eta[3]).collect();
    let (period, _) = measured_period_and_decrement(&t, &x);
    (drift, period.unwrap(), expected)
}

#[test]
fn free_roll_on_the_mesh_has_the_period_of_its_restoring_curve() {
    // 20°: wall-sided, stiffening (GZ above GM sin φ); 50°: the deck edge
    // under water and the bilge out, softening.
    for phi0 in [20.0, 50.0] {
        let (drift, period, expected) = free_roll_on_the_mesh(phi0);
        assert!(drift < 1e-6, "{phi0}°: energy drift {drift}");
        assert!(
            (period / expected - 1.0).abs() < 1e-6,
            "{phi0}°: {period} s vs {expected} s"
        );
    }
}

#[test]
fn simulate_takes_the_mesh_restoring_by_default_and_says_so() {
    let run = |extra: &[&str]| {
        let mut args = vec![
            "simulate",
            "vessels/barge-mesh.toml",
            "--phi",
            "50",
            "--duration",
            "30",
            "--format",
            "json",
        ];
        args.extend_from_slice(extra);
        let (code, json, err) = common::hydro_run(&args);
        assert_eq!(code, Some(0), "{err}");
        json
    };
    let mesh = run(&[]);
    assert_eq!(mesh["restoring"], "mesh");
    let formulas = run(&["--restoring", "formulas"]);
    assert_eq!(formulas["restoring"], "formulas");
    let period = |j: &serde_json::Value| common::simulate_summary(j, "roll", "measured_period_s");
    // At 50° the hull is far from the small-angle formulas: the deck-edge
    // softening makes the two periods differ by more than 10 %.
    assert!(
        (period(&mesh) / period(&formulas) - 1.0).abs() > 0.1,
        "{} vs {}",
        period(&mesh),
        period(&formulas)
    );
    // A vessel without a mesh refuses `--restoring mesh` in one line.
    let (code, _, err) = common::hydro_run(&[
        "simulate",
        "vessels/box-barge.toml",
        "--phi",
        "5",
        "--restoring",
        "mesh",
    ]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("no [hull] mesh"), "{err}");
}

#[test]
fn an_open_mesh_leaves_the_restoring_to_the_formulas_and_says_so() {
    // The MSS tanker's WAMIT panels stop at the waterline: any heel puts that
    // open edge under water, so by default the §3 formulas restore (with a
    // note), and `--restoring mesh` is refused at the first step with a hint.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("vessels");
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(root.join("tanker-mesh.toml"))
        .unwrap()
        .replace(
            "\"mss/tanker/tanker.gdf\"",
            &format!("{:?}", root.join("mss/tanker/tanker.gdf")),
        )
        + &format!(
            "\n[hydrodynamics]\nwamit = {:?}\n",
            root.join("mss/tanker/tanker")
        );
    let path = dir.path().join("tanker-open-mesh.toml");
    std::fs::write(&path, text).unwrap();
    let vessel = path.to_str().unwrap();
    let (code, json, err) = common::hydro_run(&[
        "simulate",
        vessel,
        "--phi",
        "3",
        "--duration",
        "30",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(json["restoring"], "formulas");
    assert!(err.contains("the hull mesh is open"), "{err}");
    let (code, _, err) =
        common::hydro_run(&["simulate", vessel, "--phi", "3", "--restoring", "mesh"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("--restoring formulas"), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
}
