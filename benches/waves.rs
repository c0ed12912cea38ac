//! Motion RAOs of the tanker: 6 DOF × 36 headings × 100 frequencies (its
//! WAMIT excitation interpolated onto 100 frequencies across the data's and
//! its headings completed by their mirror images to 36), each a complex
//! 6 × 6 solve with A(ω) and B(ω) interpolated from the run.

use criterion::{Criterion, criterion_group, criterion_main};
use hydro::input::vessel_file::load_vessel;
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use hydro::physics::motion::periods::OscillationProblem;
use hydro::physics::waves::statistics::rao_at;
use hydro::physics::waves::{Excitation, RaoRequest, rao_study};
use std::hint::black_box;
use std::path::Path;

fn benches(c: &mut Criterion) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("vessels");
    let loaded = load_vessel(&dir.join("tanker.toml")).unwrap();
    let d = loaded.dynamics.clone().unwrap();
    let problem = OscillationProblem::new(&restoring_matrix(&loaded.vessel).unwrap(), &d);
    let data = loaded.excitation().unwrap().mirrored();
    let (lo, hi) = (data.omega[0], data.omega[data.omega.len() - 1]);
    let omega: Vec<f64> = (0..100).map(|k| lo + (hi - lo) * k as f64 / 99.0).collect();
    let headings: Vec<f64> = (0..36).map(|k| (10.0 * k as f64).to_radians()).collect();
    let force = headings
        .iter()
        .map(|&b| {
            let (row, _) = data.at_heading(b).unwrap();
            omega
                .iter()
                .map(|&w| rao_at(&data.omega, &row, w).unwrap())
                .collect()
        })
        .collect();
    let excitation = Excitation::new(omega, headings, force).unwrap();
    assert_eq!(excitation.force.len() * excitation.omega.len(), 3600);
    c.bench_function("RAOs 6 DOF x 36 headings x 100 frequencies (tanker)", |b| {
        b.iter(|| {
            rao_study(black_box(&RaoRequest {
                problem: &problem,
                excitation: &excitation,
                headings: None,
                omegas: None,
            }))
            .unwrap()
        })
    });
}

criterion_group!(waves, benches);
criterion_main!(waves);
