//! The panel method at finite frequency against Hulme (1982), "The wave
//! forces acting on a floating hemisphere undergoing forced periodic
//! oscillations", J. Fluid Mech. 121, 443–463: the heave added mass and
//! damping of a hemisphere of radius R floating with its centre in the calm
//! surface of deep water, nondimensional by ρ ⅔πR³ (and ω), at kR = ω²R/g.
//! The values are Hulme's table as the NEMOH and Capytaine developers
//! reproduce it (LHEEA's `Hulme_Heaving_Sphere/comparison/HulmeResult.dat`),
//! quoted in docs/bem.md. Tolerance: 1 % of each value, the issue's.

use hydro::physics::Vector3;
use hydro::physics::bem::frequency::{WaveProblem, solve_frequency};
use hydro::physics::bem::influence::{Image, RankinePart};
use hydro::physics::bem::lid::waterplane_lid;
use hydro::physics::bem::rankine::Panel;
use hydro::physics::bem::shapes::hemisphere;
use hydro::physics::bem::symmetry::SymmetricPanels;
use std::f64::consts::PI;

/// (kR, A33/(ρ⅔πR³), B33/(ρ⅔πR³ω)), Hulme (1982): tests/data/hulme/heave.csv.
fn hulme() -> Vec<(f64, f64, f64)> {
    let text = std::fs::read_to_string("tests/data/hulme/heave.csv").unwrap();
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("kR"))
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|t| t.parse().unwrap()).collect();
            (v[0], v[1], v[2])
        })
        .collect()
}

fn heave(panels: &[Panel], hull_panels: usize, kr: &[f64]) -> Vec<(f64, f64)> {
    let (rho, g, r) = (1025.0, 9.81, 1.0);
    // Solved by the hemisphere's two planes of symmetry (tests/bem_consistency.rs
    // holds the symmetric solution to the whole one).
    let body = SymmetricPanels::largest(panels, hull_panels);
    assert_eq!(body.symmetry.order(), 4);
    let problem = WaveProblem {
        body: &body,
        reference: Vector3::zeros(),
        rho,
        g,
        headings: vec![PI],
        depth: f64::INFINITY,
    };
    let rankine = RankinePart::new(&body, Image::Same);
    let mass = rho * 2.0 / 3.0 * PI * r * r * r;
    kr.iter()
        .map(|&kr| {
            let omega = (kr * g / r).sqrt();
            let s = solve_frequency(&problem, &rankine, omega).unwrap();
            (
                s.added_mass[(2, 2)] / mass,
                s.damping[(2, 2)] / (mass * omega),
            )
        })
        .collect()
}

#[test]
fn heave_of_a_floating_hemisphere_meets_hulme() {
    // 2304 hull panels (24 rings × 96) and the lid of cells as large as
    // the hull's mean panel (468): within 1 % of every value of the
    // table, across the first irregular frequency (kR ≈ 2.4).
    let mut panels = hemisphere(1.0, 24, 96);
    let hull = panels.len();
    let mean = panels.iter().map(|p| p.diameter).sum::<f64>() / hull as f64;
    panels.extend(waterplane_lid(&panels, mean));
    let table = hulme();
    assert_eq!(table.len(), 17);
    let kr: Vec<f64> = table.iter().map(|h| h.0).collect();
    let got = heave(&panels, hull, &kr);
    let mut worst = (0.0f64, 0.0f64);
    for (h, (a, b)) in table.iter().zip(&got) {
        let (ea, eb) = (a / h.1 - 1.0, b / h.2 - 1.0);
        eprintln!(
            "kR {:.1}: A {a:.4} ({:+.2} %), B {b:.4} ({:+.2} %)",
            h.0,
            100.0 * ea,
            100.0 * eb
        );
        assert!(
            ea.abs() < 0.01,
            "kR {}: A33 {a:.4} against Hulme's {}",
            h.0,
            h.1
        );
        assert!(
            eb.abs() < 0.01,
            "kR {}: B33 {b:.4} against Hulme's {}",
            h.0,
            h.2
        );
        worst = (worst.0.max(ea.abs()), worst.1.max(eb.abs()));
    }
    eprintln!(
        "worst: A {:.2} %, B {:.2} %",
        100.0 * worst.0,
        100.0 * worst.1
    );
}

#[test]
fn without_the_lid_the_first_irregular_frequency_spoils_the_damping() {
    // The same hemisphere (1024 panels) at kR = 2.5, next to its first
    // irregular frequency: without the lid B33 is off by more than 10 %,
    // with it within 2 % (the coarser mesh's error).
    let hull_only = hemisphere(1.0, 16, 64);
    let hull = hull_only.len();
    let mean = hull_only.iter().map(|p| p.diameter).sum::<f64>() / hull as f64;
    let mut with_lid = hull_only.clone();
    with_lid.extend(waterplane_lid(&hull_only, mean));
    let b = hulme().iter().find(|h| h.0 == 2.5).unwrap().2;
    let bare = heave(&hull_only, hull, &[2.5])[0].1 / b - 1.0;
    let lidded = heave(&with_lid, hull, &[2.5])[0].1 / b - 1.0;
    eprintln!(
        "kR 2.5: B33 {:+.1} % without the lid, {:+.2} % with it",
        100.0 * bare,
        100.0 * lidded
    );
    assert!(bare.abs() > 0.1, "{bare}");
    assert!(lidded.abs() < 0.02, "{lidded}");
}
