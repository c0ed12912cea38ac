//! The irregular frequencies of a box barge, predicted and removed.
//!
//! A source distribution on the hull alone is singular where the water
//! inside the hull could oscillate with φ = 0 on the hull and the
//! free-surface condition K φ = ∂φ/∂z on its waterplane (John 1950,
//! "On the motion of floating bodies II", Comm. Pure Appl. Math. 3; Ohmatsu
//! 1975). For a box of length L, beam B and draught T the interior modes
//! are, with z up from the waterplane, sin(mπx/L) sin(nπy/B) sinh(k(z + T)),
//! k = π √((m/L)² + (n/B)²), and the waterplane's condition gives
//! K = ω²/g = k coth(kT): written here, not taken from the solver. The
//! first, m = n = 1, is even about both centre planes, so it shows in
//! heave.
//!
//! - Without the lid, B33 departs from the lid's curve by more than 20 %
//!   of its largest value at the frequency nearest the prediction (the
//!   frequencies are 1 % apart about it), and most there;
//! - with the lid, no point deviates by more than 2 % of the largest B33
//!   from a cubic fitted to all of them (the tolerance).

use hydro::physics::Vector3;
use hydro::physics::bem::plan::run_body;
use hydro::physics::bem::rankine::Panel;
use hydro::physics::bem::run::{RunRequest, solve_run};

const L: f64 = 40.0;
const B: f64 = 10.0;
const T: f64 = 3.0;
const G: f64 = 9.81;

/// The wetted box (BODY axes, z down) in square panels of 1 m: bottom and
/// four sides, normals out of the body.
fn box_hull() -> Vec<Panel> {
    let mut faces: Vec<[Vector3<f64>; 4]> = Vec::new();
    let v = Vector3::new;
    let (nx, ny, nz) = (L as usize, B as usize, T as usize);
    let x = |i: usize| -L / 2.0 + i as f64;
    let y = |j: usize| -B / 2.0 + j as f64;
    let z = |k: usize| k as f64;
    for i in 0..nx {
        for j in 0..ny {
            let (x0, x1, y0, y1) = (x(i), x(i + 1), y(j), y(j + 1));
            faces.push([v(x0, y0, T), v(x1, y0, T), v(x1, y1, T), v(x0, y1, T)]);
        }
        for k in 0..nz {
            let (x0, x1, z0, z1) = (x(i), x(i + 1), z(k), z(k + 1));
            let (s, p) = (B / 2.0, -B / 2.0);
            faces.push([v(x0, s, z0), v(x0, s, z1), v(x1, s, z1), v(x1, s, z0)]);
            faces.push([v(x0, p, z0), v(x1, p, z0), v(x1, p, z1), v(x0, p, z1)]);
        }
    }
    for j in 0..ny {
        for k in 0..nz {
            let (y0, y1, z0, z1) = (y(j), y(j + 1), z(k), z(k + 1));
            let (f, a) = (L / 2.0, -L / 2.0);
            faces.push([v(f, y0, z0), v(f, y1, z0), v(f, y1, z1), v(f, y0, z1)]);
            faces.push([v(a, y0, z0), v(a, y0, z1), v(a, y1, z1), v(a, y1, z0)]);
        }
    }
    let panels: Vec<Panel> = faces.iter().map(|f| Panel::new(f).unwrap()).collect();
    // Normals out of the body: away from the box's centre.
    let centre = Vector3::new(0.0, 0.0, T / 2.0);
    assert!(
        panels
            .iter()
            .all(|p| p.normal.dot(&(p.centroid - centre)) > 0.0)
    );
    panels
}

/// The first interior Dirichlet eigenfrequency of the box (rad/s).
fn first_irregular_frequency() -> f64 {
    let k = std::f64::consts::PI * (1.0 / (L * L) + 1.0 / (B * B)).sqrt();
    (G * k / (k * T).tanh()).sqrt()
}

/// B33 at each frequency, with or without the lid.
fn heave_damping(lid: bool, omegas: &[f64]) -> Vec<f64> {
    let hull = box_hull();
    let body = run_body(&hull, lid, None).unwrap();
    assert_eq!(body.symmetry.order(), 4);
    let result = solve_run(
        &RunRequest {
            body: &body,
            reference: Vector3::zeros(),
            rho: 1025.0,
            g: G,
            omegas,
            headings: &[std::f64::consts::PI],
            depth: f64::INFINITY,
        },
        &mut |_| {},
    )
    .unwrap();
    result.damping.iter().map(|b| b[(2, 2)]).collect()
}

/// The residuals of a least-squares cubic in ω through (ω, b).
fn cubic_residuals(omegas: &[f64], b: &[f64]) -> Vec<f64> {
    let centre = omegas.iter().sum::<f64>() / omegas.len() as f64;
    let rows: Vec<[f64; 4]> = omegas
        .iter()
        .map(|w| {
            let t = w - centre;
            [1.0, t, t * t, t * t * t]
        })
        .collect();
    let a = nalgebra::DMatrix::from_fn(rows.len(), 4, |i, j| rows[i][j]);
    let y = nalgebra::DVector::from_column_slice(b);
    let coefficients = (a.transpose() * &a)
        .lu()
        .solve(&(a.transpose() * &y))
        .unwrap();
    let fitted = &a * coefficients;
    (0..b.len()).map(|i| b[i] - fitted[i]).collect()
}

#[test]
fn the_box_barge_s_first_irregular_frequency_is_where_predicted_and_the_lid_removes_it() {
    let predicted = first_irregular_frequency();
    // 40 × 10 × 3 m: ω = 2.0590 rad/s.
    assert!((predicted - 2.059).abs() < 1e-3, "{predicted}");
    let omegas: Vec<f64> = (-10..=10)
        .map(|j| predicted * (1.0 + 0.01 * j as f64))
        .collect();
    let with_lid = heave_damping(true, &omegas);
    let without = heave_damping(false, &omegas);
    let largest = with_lid.iter().copied().fold(0.0, f64::max);
    let residuals = cubic_residuals(&omegas, &with_lid);
    let worst = residuals.iter().map(|r| r.abs()).fold(0.0, f64::max) / largest;
    let nearest = 10;
    let departures: Vec<f64> = without
        .iter()
        .zip(&with_lid)
        .map(|(a, b)| (a - b).abs() / largest)
        .collect();
    let most = (0..omegas.len())
        .max_by(|&a, &b| departures[a].total_cmp(&departures[b]))
        .unwrap();
    eprintln!(
        "first irregular frequency {predicted:.4} rad/s; without the lid B33 departs by {:.0} % of the largest there (most at ω = {:.4}); with it, {:.2} % from a cubic",
        100.0 * departures[nearest],
        omegas[most],
        100.0 * worst
    );
    assert!(departures[nearest] > 0.2, "{departures:?}");
    assert_eq!(most, nearest, "{departures:?}");
    assert!(worst < 0.02, "{residuals:?}");
}
