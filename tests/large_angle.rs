//! Large-angle stability (issue 10) against independent references: the
//! wall-sided formula on boxes, a 2D section calculation written here for
//! prismatic hulls, hand-computed IS Code cases on a given GZ table, the
//! Code's free-surface correction on a box with a slack tank, and the
//! downflooding angle of an opening on a box from its geometry.

mod common;

use hydro::physics::Vector3;
use hydro::physics::loading::large_angle::criteria::{
    TABLE_K, TABLE_S, TABLE_X1, TABLE_X2, table_value,
};
use hydro::physics::loading::large_angle::{
    Assessment, GzCurve, StabilityCase, WeatherInput, apply, deck_vertices, deepest_of, depth_of,
    is_code_2008, weather_criterion,
};
use hydro::physics::mesh::Mesh;

const RHO: f64 = 1025.0;

/// A box L × B × D (keel at z = D/2 below CO... here the box spans z ∈ [top, bottom]).
fn box_case(mesh: &Mesh, l: f64, b: f64, draft: f64, cg: Vector3<f64>) -> StabilityCase<'_> {
    StabilityCase {
        mesh,
        mass: RHO * l * b * draft,
        rho: RHO,
        cg,
        free_surface_moment: 0.0,
        liquids: &[],
        lost: &[],
    }
}

#[test]
fn box_follows_the_wall_sided_formula_level_and_trimmed() {
    let (l, b, depth, draft) = (40.0, 10.0, 6.0, 3.0);
    // Keel at z = 3 (BODY, down), deck at z = −3: CO 3 m above the keel.
    let (top, bottom) = (-3.0, 3.0);
    let mesh = common::closed_box(l, b, top, bottom, 4);
    for (x_g, kg) in [(0.0, 3.2), (1.5, 2.6)] {
        let cg = Vector3::new(x_g, 0.0, bottom - kg);
        let case = box_case(&mesh, l, b, draft, cg);
        // The box section by section, solved here. A section at x has the
        // centreline draught T_c(x) = T − τ x along BODY z; heeled by φ in the
        // wall-sided range it keeps its area B T_c, and its centre of buoyancy
        // sits at y = BM_c tan φ, z = keel − T_c/2 − ½ BM_c tan²φ (BODY), BM_c =
        // B²/(12 T_c). Summed over the length: x_B = −τ L²/(12 T), KB_eff =
        // (T² + τ²L²/12)/(2T), y_B = BM tan φ, z_B = keel − KB_eff − ½ BM tan²φ with
        // BM = B²/(12 T). With R = R_y(θ) R_x(φ) the waterline's slope along the
        // centreline is tan θ / cos φ = τ, and free trim puts B and G on one
        // earth vertical: cos θ (x_B − x_G) + sin θ (z''_B − z''_G) = 0, z'' =
        // sin φ y + cos φ z. τ by bisection at each heel; then GZ =
        // sin φ (KB_eff + BM (1 + ½ tan²φ) − KG), the wall-sided formula.
        let kb = |tau: f64| (draft * draft + tau * tau * l * l / 12.0) / (2.0 * draft);
        let slope_at = |phi: f64| {
            let bm = b * b / (12.0 * draft);
            let balance = |tau: f64| {
                let theta = (tau * phi.cos()).atan();
                let xb = -tau * l * l / (12.0 * draft);
                let yb = bm * phi.tan();
                let zb = bottom - kb(tau) - 0.5 * bm * phi.tan().powi(2);
                let heeled = |y: f64, z: f64| phi.sin() * y + phi.cos() * z;
                theta.cos() * (xb - cg.x) + theta.sin() * (heeled(yb, zb) - heeled(cg.y, cg.z))
            };
            let (mut lo, mut hi) = (-0.2, 0.2);
            for _ in 0..200 {
                let m = 0.5 * (lo + hi);
                if balance(m).signum() == balance(lo).signum() {
                    lo = m;
                } else {
                    hi = m;
                }
            }
            0.5 * (lo + hi)
        };
        let tau = slope_at(0.0);
        let bm = b * b / (12.0 * draft);
        // Wall-sided until the deck edge immerses or the bilge emerges at the
        // shallower or deeper end.
        let (t_min, t_max) = (draft - tau.abs() * l / 2.0, draft + tau.abs() * l / 2.0);
        let limit = (2.0 * t_min / b)
            .atan()
            .min((2.0 * (depth - t_max) / b).atan());
        let heels: Vec<f64> = (0..=40).map(|k| k as f64 * 0.999 * limit / 40.0).collect();
        let curve = case.curve(&heels).unwrap();
        for p in &curve {
            let phi = p.heel;
            let tau = slope_at(phi);
            let expected = phi.sin() * (kb(tau) + bm * (1.0 + 0.5 * phi.tan().powi(2)) - kg);
            assert!(
                (p.gz - expected).abs() < 1e-9,
                "x_g {x_g}, φ {:.3}°: GZ {} vs {expected}",
                phi.to_degrees(),
                p.gz
            );
            let theta = p.solution.position.theta;
            assert!((theta - (tau * phi.cos()).atan()).abs() < 1e-9, "θ {theta}");
        }
    }
}

/// The 2D reference for a prism: the section (y, z) heeled by φ (y' = y cos φ
/// − z sin φ, z' = y sin φ + z cos φ), sunk by d until its part below the
/// water (z' + d ≥ 0) has area `area`, by bisection on d; returns the
/// centroid's y' of that part and its waterline's ends.
fn section_at(section: &[(f64, f64)], phi: f64, area: f64) -> (f64, f64) {
    let (c, s) = (phi.cos(), phi.sin());
    let pts: Vec<(f64, f64)> = section
        .iter()
        .map(|&(y, z)| (y * c - z * s, y * s + z * c))
        .collect();
    // Area and first moment (in y) of the polygon clipped to z ≥ −d, by the
    // shoelace formula.
    let clipped = |d: f64| {
        let mut poly: Vec<(f64, f64)> = Vec::new();
        let n = pts.len();
        for i in 0..n {
            let (a, b) = (pts[i], pts[(i + 1) % n]);
            let (za, zb) = (a.1 + d, b.1 + d);
            if za >= 0.0 {
                poly.push((a.0, za));
            }
            if (za >= 0.0) != (zb >= 0.0) {
                let t = za / (za - zb);
                poly.push((a.0 + (b.0 - a.0) * t, 0.0));
            }
        }
        let (mut a2, mut my) = (0.0, 0.0);
        for i in 0..poly.len() {
            let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
            let cross = p.0 * q.1 - q.0 * p.1;
            a2 += cross;
            my += (p.0 + q.0) * cross;
        }
        (a2 / 2.0, my / 6.0)
    };
    let (mut lo, mut hi) = (-100.0, 100.0);
    for _ in 0..300 {
        let m = 0.5 * (lo + hi);
        if clipped(m).0.abs() < area {
            lo = m;
        } else {
            hi = m;
        }
    }
    let (a, my) = clipped(0.5 * (lo + hi));
    (my / a, 0.5 * (lo + hi))
}

#[test]
fn prisms_equal_the_two_dimensional_section_at_every_angle() {
    let l = 30.0;
    // A hard-chine section (BODY y, z; z down; CO on the design waterline):
    // keel at z = 2.5, chines at (±4, 1.5), deck at z = −2.
    let chine = vec![
        (0.0, 2.5),
        (4.0, 1.5),
        (4.5, -2.0),
        (-4.5, -2.0),
        (-4.0, 1.5),
    ];
    let rectangle = vec![(-5.0, 2.0), (5.0, 2.0), (5.0, -2.0), (-5.0, -2.0)];
    for (section, kg_z) in [(chine, 0.2), (rectangle, 0.5)] {
        let mesh = common::prism(&section, l, 3);
        assert_eq!(mesh.check().open_edges, 0);
        assert_eq!(mesh.check().inconsistent_edges, 0);
        // Upright area below z = 0 (the design waterline), from the 2D routine.
        let area = {
            let pts = &section;
            let mut poly = Vec::new();
            for i in 0..pts.len() {
                let (a, b): ((f64, f64), (f64, f64)) = (pts[i], pts[(i + 1) % pts.len()]);
                if a.1 >= 0.0 {
                    poly.push(a);
                }
                if (a.1 >= 0.0) != (b.1 >= 0.0) {
                    let t = a.1 / (a.1 - b.1);
                    poly.push((a.0 + (b.0 - a.0) * t, 0.0));
                }
            }
            (0..poly.len())
                .map(|i| {
                    let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
                    p.0 * q.1 - q.0 * p.1
                })
                .sum::<f64>()
                .abs()
                / 2.0
        };
        let cg = Vector3::new(0.0, 0.0, kg_z);
        let case = StabilityCase {
            mesh: &mesh,
            mass: RHO * area * l,
            rho: RHO,
            cg,
            free_surface_moment: 0.0,
            liquids: &[],
            lost: &[],
        };
        let heels: Vec<f64> = (0..=80).map(|k| (k as f64).to_radians()).collect();
        let curve = case.curve(&heels).unwrap();
        for p in &curve {
            let (yb, _) = section_at(&section, p.heel, area);
            let yg = cg.y * p.heel.cos() - cg.z * p.heel.sin();
            assert!(
                (p.gz - (yb - yg)).abs() < 1e-9,
                "φ {:.0}°: GZ {} vs 2D {}",
                p.heel.to_degrees(),
                p.gz,
                yb - yg
            );
            assert!(p.solution.position.theta.abs() < 1e-9);
        }
        // The angle of vanishing stability: the first sign change of GZ, refined
        // on the mesh, against the 2D root.
        if let Some(k) = curve
            .windows(2)
            .position(|w| w[0].gz > 0.0 && w[1].gz <= 0.0)
        {
            let v = case.refine(&|p| p.gz, &curve[k], &curve[k + 1]).unwrap();
            let f2 = |phi: f64| {
                section_at(&section, phi, area).0 - (cg.y * phi.cos() - cg.z * phi.sin())
            };
            let (mut a, mut b) = (curve[k].heel, curve[k + 1].heel);
            for _ in 0..100 {
                let m = 0.5 * (a + b);
                if f2(m) > 0.0 { a = m } else { b = m }
            }
            assert!(
                (v.heel - 0.5 * (a + b)).abs() < 1e-6,
                "{} vs {}",
                v.heel,
                0.5 * (a + b)
            );
        }
        // The deck-edge angle: the first heel at which a deck vertex is under
        // water, against the 2D section's (the deck edge on the low side meets
        // the heeled waterline).
        let upright = case.upright().unwrap();
        let deck = deck_vertices(&mesh, &upright.solution.position);
        assert!(!deck.is_empty());
        let k = curve
            .windows(2)
            .position(|w| {
                deepest_of(&mesh, &deck, &w[0].solution.position) < 0.0
                    && deepest_of(&mesh, &deck, &w[1].solution.position) >= 0.0
            })
            .unwrap();
        let edge = case
            .refine(
                &|p| deepest_of(&mesh, &deck, &p.solution.position),
                &curve[k],
                &curve[k + 1],
            )
            .unwrap();
        let deck_edge = section
            .iter()
            .copied()
            .filter(|p| p.1 <= -2.0 + 1e-12)
            .fold((f64::MIN, 0.0), |a, p| if p.0 > a.0 { p } else { a });
        let immersed = |phi: f64| {
            let (_, d) = section_at(&section, phi, area);
            deck_edge.0 * phi.sin() + deck_edge.1 * phi.cos() + d
        };
        let (mut a, mut b) = (curve[k].heel, curve[k + 1].heel);
        for _ in 0..100 {
            let m = 0.5 * (a + b);
            if immersed(m) < 0.0 { a = m } else { b = m }
        }
        assert!(
            (edge.heel - 0.5 * (a + b)).abs() < 1e-6,
            "{} vs {}",
            edge.heel,
            0.5 * (a + b)
        );
    }
}

#[test]
fn free_surface_correction_is_the_codes_on_a_box_with_a_slack_tank() {
    let (l, b, draft) = (40.0, 10.0, 3.0);
    let mesh = common::closed_box(l, b, -3.0, 3.0, 4);
    // A slack rectangular tank 8 × 6 m of fuel (ρ_t = 850): FSM = ρ_t l b³/12.
    let fsm = 850.0 * 8.0 * 6.0f64.powi(3) / 12.0;
    let solid = box_case(&mesh, l, b, draft, Vector3::new(0.0, 0.0, 0.2));
    let slack = StabilityCase {
        free_surface_moment: fsm,
        ..solid
    };
    let heels: Vec<f64> = (0..=60)
        .step_by(5)
        .map(|d| (d as f64).to_radians())
        .collect();
    for (p, q) in solid
        .curve(&heels)
        .unwrap()
        .iter()
        .zip(slack.curve(&heels).unwrap())
    {
        let expected = p.gz - fsm / (RHO * l * b * draft) * p.heel.sin();
        assert!(
            (q.gz_corrected - expected).abs() < 1e-12,
            "{} vs {expected}",
            q.gz_corrected
        );
        assert_eq!(q.gz, p.gz);
    }
}

#[test]
fn an_opening_floods_where_it_meets_the_heeled_waterline_of_a_box() {
    let (l, b, draft) = (40.0, 10.0, 3.0);
    let mesh = common::closed_box(l, b, -3.0, 3.0, 4);
    let case = box_case(&mesh, l, b, draft, Vector3::new(0.0, 0.0, 0.5));
    // An opening on the starboard side, 1.2 m below the deck edge, amidships:
    // BODY (0, 4.0, −1.5). In the wall-sided range the box heels about its
    // centreline waterline point, so it floods at tan φ = 1.5 / 4.0.
    let opening = Vector3::new(0.0, 4.0, -1.5);
    let heels: Vec<f64> = (0..=40).map(|d| (d as f64).to_radians()).collect();
    let curve = case.curve(&heels).unwrap();
    let k = curve
        .windows(2)
        .position(|w| {
            depth_of(&opening, &w[0].solution.position) < 0.0
                && depth_of(&opening, &w[1].solution.position) >= 0.0
        })
        .unwrap();
    let flood = case
        .refine(
            &|p| depth_of(&opening, &p.solution.position),
            &curve[k],
            &curve[k + 1],
        )
        .unwrap();
    let expected = (1.5f64 / 4.0).atan();
    assert!(
        (flood.heel - expected).abs() < 1e-9,
        "{} vs {expected}",
        flood.heel
    );
}

/// A GZ table given directly: GZ = 0.8 sin 2φ (m), samples every degree from
/// −30° to 80°.
fn sine_curve() -> GzCurve {
    let angles: Vec<f64> = (-30..=80).map(|d| (d as f64).to_radians()).collect();
    let levers = angles.iter().map(|a| 0.8 * (2.0 * a).sin()).collect();
    GzCurve::new(angles, levers).unwrap()
}

#[test]
fn is_code_general_criteria_on_a_given_sine_curve() {
    let curve = sine_curve();
    let exact_area = |a: f64, b: f64| 0.4 * ((2.0 * a).cos() - (2.0 * b).cos());
    let (d30, d40) = (30f64.to_radians(), 40f64.to_radians());
    // Without openings, then with one flooding at 35°.
    for flooding in [None, Some(35f64.to_radians())] {
        let gm0 = 1.6; // dGZ/dφ at 0
        let a = Assessment::of_curve(&curve, gm0, flooding, None);
        let limit = flooding.unwrap_or(d40).min(d40);
        assert!(
            (a.area_0_30 - exact_area(0.0, d30)).abs() < 1e-8,
            "{}",
            a.area_0_30
        );
        assert!((a.area_0_40 - exact_area(0.0, limit)).abs() < 1e-8);
        assert!((a.area_30_40 - exact_area(d30, limit)).abs() < 1e-8);
        // Maximum at 45°, 0.8 m.
        assert!(
            (a.angle_of_max_gz - 45f64.to_radians()).abs() < 1e-6,
            "{}",
            a.angle_of_max_gz
        );
        assert!((a.max_gz_from_30 - 0.8).abs() < 1e-8);
        let results = apply(&is_code_2008(), &a);
        // All general criteria pass; the weather ones are not assessed.
        for r in &results[..6] {
            assert_eq!(r.pass, Some(true), "{r:?}");
        }
        for r in &results[6..] {
            assert_eq!(r.pass, None, "{r:?}");
        }
    }
    // A small curve fails: GZ = 0.1 sin 2φ has 0–30° area 0.0375 < 0.055.
    let angles: Vec<f64> = (0..=80).map(|d| (d as f64).to_radians()).collect();
    let small = GzCurve::new(
        angles.clone(),
        angles.iter().map(|a| 0.1 * (2.0 * a).sin()).collect(),
    )
    .unwrap();
    let results = apply(
        &is_code_2008(),
        &Assessment::of_curve(&small, 0.2, None, None),
    );
    assert_eq!(results[0].pass, Some(false));
    assert_eq!(results[3].pass, Some(false)); // 0.1 m < 0.2 m
    assert_eq!(results[5].pass, Some(true)); // GM 0.2 ≥ 0.15
}

#[test]
fn weather_criterion_on_a_given_sine_curve_by_hand() {
    let curve = sine_curve();
    let w = WeatherInput {
        displacement_t: 6000.0,
        waterline_length: 100.0,
        breadth: 18.0,
        mean_draught: 6.0,
        block_coefficient: 0.62,
        kg: 7.0,
        gm: 1.6,
        lateral_area: 1200.0,
        lateral_lever: 9.0,
        wind_pressure: 504.0,
        bilge_keel_area: 30.0,
        sharp_bilges: false,
        g: 9.81,
    };
    let weather = weather_criterion(&curve, &w, Some(48f64.to_radians())).unwrap();
    // By hand, from the reference page's formulas and tables.
    let lw1 = 504.0 * 1200.0 * 9.0 / (1000.0 * 9.81 * 6000.0);
    let lw2 = 1.5 * lw1;
    assert!((weather.lw1 - lw1).abs() < 1e-12);
    // B/d = 3 → X1 0.90; C_B 0.62 → X2 0.95 + 0.4·0.02 = 0.958; A_k·100/(LB) = 1.667 → k 0.95 − (1/3)·0.07.
    let x1 = 0.90;
    let x2 = 0.95 + (0.62 - 0.60) / 0.05 * (0.97 - 0.95);
    let k = 0.95 + (30.0 * 100.0 / (100.0 * 18.0) - 1.5) / 0.5 * (0.88 - 0.95);
    assert!((table_value(&TABLE_X1, 3.0) - x1).abs() < 1e-12);
    assert!((table_value(&TABLE_X2, 0.62) - x2).abs() < 1e-12);
    assert!((table_value(&TABLE_K, 30.0 * 100.0 / 1800.0) - k).abs() < 1e-12);
    let r = 0.73 + 0.6 * (7.0 - 6.0) / 6.0;
    let c = 0.373 + 0.023 * 3.0 - 0.043 * 1.0;
    let t = 2.0 * c * 18.0 / 1.6f64.sqrt();
    // T = 9.5586 s: between 8 (0.093) and 12 (0.065).
    let s = 0.093 + (t - 8.0) / 4.0 * (0.065 - 0.093);
    assert!((table_value(&TABLE_S, t) - s).abs() < 1e-12);
    let theta1 = (109.0 * k * x1 * x2 * (r * s).sqrt()).to_radians();
    assert!(
        (weather.theta1 - theta1).abs() < 1e-12,
        "{} vs {theta1}",
        weather.theta1
    );
    // θ0 and θr: 0.8 sin 2θ = l; θ_c the second intercept; θ2 = min(48°, 50°, θc).
    let theta0 = 0.5 * (lw1 / 0.8f64).asin();
    let theta_r = 0.5 * (lw2 / 0.8f64).asin();
    let theta_c = std::f64::consts::FRAC_PI_2 - theta_r;
    let theta2 = 48f64.to_radians().min(theta_c);
    assert!(
        (weather.theta0 - theta0).abs() < 1e-7,
        "{} vs {theta0}",
        weather.theta0
    );
    assert!((weather.theta_r - theta_r).abs() < 1e-7);
    assert!((weather.theta2 - theta2).abs() < 1e-7);
    // Areas by exact integration of 0.8 sin 2φ.
    let integral = |a: f64, b: f64| 0.4 * ((2.0 * a).cos() - (2.0 * b).cos());
    let area_a = lw2 * (theta_r - (theta0 - theta1)) - integral(theta0 - theta1, theta_r);
    let area_b = integral(theta_r, theta2) - lw2 * (theta2 - theta_r);
    assert!(
        (weather.area_a - area_a).abs() < 1e-7,
        "{} vs {area_a}",
        weather.area_a
    );
    assert!(
        (weather.area_b - area_b).abs() < 1e-7,
        "{} vs {area_b}",
        weather.area_b
    );
    let mut a = Assessment::of_curve(
        &curve,
        1.6,
        Some(48f64.to_radians()),
        Some(25f64.to_radians()),
    );
    a.weather = Some(weather);
    let results = apply(&is_code_2008(), &a);
    // θ0 ≤ min(16°, 0.8·25° = 20°) = 16°.
    assert_eq!(results[6].required, Some(16.0));
    assert_eq!(results[6].pass, Some(theta0.to_degrees() <= 16.0));
    assert_eq!(results[7].pass, Some(area_b >= area_a));
}

#[test]
fn closed_hull_hydrostatics_by_the_lid_equal_the_clipped_surface_integrals() {
    use hydro::physics::mesh::{Position, Quadrature, closed_hydrostatics, hydrostatics};
    // Curved quads (split into triangles), a box with faces on the waterline,
    // a hard-chine prism; heel to 85°, trim, sinkage, pseudo-random positions.
    let meshes = [
        common::wigley(100.0, 10.0, 6.25, 3.0, 40, 20),
        common::closed_box(40.0, 10.0, -3.0, 3.0, 4),
        common::prism(
            &[
                (0.0, 2.5),
                (4.0, 1.5),
                (4.5, -2.0),
                (-4.5, -2.0),
                (-4.0, 1.5),
            ],
            30.0,
            3,
        ),
    ];
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut compared = 0;
    for mesh in &meshes {
        let mut positions = vec![
            Position::default(),
            Position {
                z: 0.0,
                phi: 0.0,
                theta: 0.0,
            },
        ];
        for _ in 0..40 {
            positions.push(Position {
                z: 4.0 * next() - 2.0,
                phi: (170.0 * next() - 85.0f64).to_radians(),
                theta: (10.0 * next() - 5.0f64).to_radians(),
            });
        }
        for p in positions {
            let (Ok(a), Ok(b)) = (
                hydrostatics(mesh, &p, Quadrature::Exact),
                closed_hydrostatics(mesh, &p),
            ) else {
                continue;
            };
            let scale = a.volume.abs().max(1.0);
            let close = |x: f64, y: f64, s: f64, what: &str| {
                assert!((x - y).abs() <= 1e-10 * s, "{what} at {p:?}: {x} vs {y}");
            };
            close(a.volume, b.volume, scale, "volume");
            for k in 0..3 {
                close(
                    a.centre_of_buoyancy[k],
                    b.centre_of_buoyancy[k],
                    100.0,
                    "CB",
                );
            }
            let (wa, wb) = (&a.waterplane, &b.waterplane);
            close(wa.area, wb.area, wa.area.max(1.0), "A_wp");
            close(
                wa.first_moment_x(),
                wb.first_moment_x(),
                1e2 * wa.area.max(1.0),
                "∬x",
            );
            close(
                wa.first_moment_y(),
                wb.first_moment_y(),
                1e2 * wa.area.max(1.0),
                "∬y",
            );
            close(
                wa.transverse_inertia_about_co(),
                wb.transverse_inertia_about_co(),
                1e4 * wa.area.max(1.0),
                "∬y²",
            );
            close(
                wa.longitudinal_inertia_about_co(),
                wb.longitudinal_inertia_about_co(),
                1e4 * wa.area.max(1.0),
                "∬x²",
            );
            close(
                wa.product_inertia_about_co(),
                wb.product_inertia_about_co(),
                1e4 * wa.area.max(1.0),
                "∬xy",
            );
            close(a.wetted_area, b.wetted_area, a.wetted_area, "wetted area");
            close(a.waterline_length, b.waterline_length, 100.0, "L_wl");
            close(a.waterline_breadth, b.waterline_breadth, 100.0, "B_wl");
            close(a.draft, b.draft, 10.0, "draft");
            compared += 1;
        }
    }
    assert!(compared > 80, "{compared}");
}
