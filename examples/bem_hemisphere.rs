//! The panel solver as a library: a hemisphere of radius 1 m floating in
//! deep water, `RINGS` rings × `SIDES` panels (BODY z down) and the lid of
//! cells as large as its mean panel; A33 and B33 at `FREQUENCIES` values of
//! kR from 0.1 to 3, with the six radiation problems and four headings'
//! diffraction solved at each, against Hulme's (1982) table where it has
//! the value; then the time the solve took.
//!
//! Run from the repository:
//! `cargo run --release --example bem_hemisphere -- [RINGS SIDES FREQUENCIES]`
//! (default 24 96 17, Hulme's kR; docs/bem.md's convergence and speed
//! tables come from it, and `scripts/compare-capytaine-hemisphere.sh` times
//! it against Capytaine on the same hemisphere).

use hydro::physics::Vector3;
use hydro::physics::bem::frequency::{WaveProblem, solve_frequency};
use hydro::physics::bem::influence::{Image, RankinePart};
use hydro::physics::bem::plan::run_body;
use hydro::physics::bem::shapes::hemisphere;
use std::f64::consts::PI;
use std::time::Instant;

/// Rows of (kR, A33/(ρ⅔πR³), B33/(ρ⅔πR³ω)).
type Table = Vec<(f64, f64, f64)>;

/// Hulme (1982), from the test data.
fn hulme() -> Result<Table, Box<dyn std::error::Error>> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/hulme/heave.csv");
    let mut rows = Vec::new();
    for line in std::fs::read_to_string(path)?.lines() {
        if line.starts_with('#') || line.starts_with("kR") {
            continue;
        }
        let v: Vec<f64> = line.split(',').map(str::parse).collect::<Result<_, _>>()?;
        rows.push((v[0], v[1], v[2]));
    }
    Ok(rows)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<usize> = std::env::args()
        .skip(1)
        .map(|a| a.parse())
        .collect::<Result<_, _>>()
        .map_err(|_| "usage: bem_hemisphere [RINGS SIDES FREQUENCIES], whole numbers")?;
    let (rings, sides, count) = match args[..] {
        [] => (24, 96, 17),
        [r, s, f] if r >= 2 && s >= 4 && (1..=200).contains(&f) => (r, s, f),
        _ => return Err("usage: bem_hemisphere [RINGS ≥ 2 SIDES ≥ 4 FREQUENCIES 1..200]".into()),
    };
    let (rho, g) = (1025.0, 9.81);
    let start = Instant::now();
    let table = hulme()?;
    let panels = hemisphere(1.0, rings, sides);
    let hull = panels.len();
    // The hull and its lid, by their planes of symmetry, as `hydro bem`.
    let body = run_body(&panels, true, None)?;
    let rankine = RankinePart::new(&body, Image::Same);
    let problem = WaveProblem {
        body: &body,
        reference: Vector3::zeros(),
        rho,
        g,
        headings: vec![0.0, 0.5 * PI, PI, 1.5 * PI],
        depth: f64::INFINITY,
    };
    let kr: Vec<f64> = if count == 17 {
        table.iter().map(|h| h.0).collect()
    } else {
        (0..count)
            .map(|i| 0.1 + 2.9 * i as f64 / (count.max(2) - 1) as f64)
            .collect()
    };
    let mass = rho * 2.0 / 3.0 * PI;
    println!(
        "{hull} hull panels, {} lid panels, {} frequencies, symmetry {}",
        body.whole_len() - hull,
        kr.len(),
        body.symmetry.name()
    );
    println!("   kR   A33/ρ⅔πR³  B33/ρ⅔πR³ω   Hulme A   Hulme B");
    for k in kr {
        let omega = (k * g).sqrt();
        let s = solve_frequency(&problem, &rankine, omega)?;
        let (a, b) = (
            s.added_mass[(2, 2)] / mass,
            s.damping[(2, 2)] / (mass * omega),
        );
        match table.iter().find(|h| (h.0 - k).abs() < 1e-9) {
            Some(h) => println!(
                "{k:5.2}   {a:9.4}   {b:9.4}   {:+6.2} %  {:+6.2} %",
                100.0 * (a / h.1 - 1.0),
                100.0 * (b / h.2 - 1.0)
            ),
            None => println!("{k:5.2}   {a:9.4}   {b:9.4}"),
        }
    }
    println!("solved in {:.2} s", start.elapsed().as_secs_f64());
    Ok(())
}
