//! Reading the tanker's WAMIT `.1` file and solving the decoupled and coupled
//! natural-period problems.

use criterion::{Criterion, criterion_group, criterion_main};
use hydro::input::hydrodynamic::wamit::parse_added_mass;
use hydro::input::vessel_file::load_vessel;
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use hydro::physics::motion::periods::{
    OSCILLATING_DOFS, OscillationProblem, centre_of_flotation, coupled_modes, decoupled_mode,
};
use std::hint::black_box;
use std::path::Path;

fn benches(c: &mut Criterion) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("vessels");
    let one = dir.join("mss/tanker/tanker.1");
    let text = std::fs::read_to_string(&one).unwrap();
    c.bench_function("parse tanker.1", |b| {
        b.iter(|| parse_added_mass(&one, black_box(&text)).unwrap())
    });
    c.bench_function("load tanker.toml (all WAMIT files)", |b| {
        b.iter(|| load_vessel(black_box(&dir.join("tanker.toml"))).unwrap())
    });
    let loaded = load_vessel(&dir.join("tanker.toml")).unwrap();
    let problem = OscillationProblem::new(
        &restoring_matrix(&loaded.vessel).unwrap(),
        loaded.dynamics.as_ref().unwrap(),
    );
    c.bench_function("decoupled periods (3 DOF, about CF)", |b| {
        b.iter(|| {
            let p = problem.about_point(&centre_of_flotation(&problem.restoring).unwrap());
            OSCILLATING_DOFS.map(|d| decoupled_mode(black_box(&p), d, 0.5).unwrap().period)
        })
    });
    c.bench_function("coupled periods (6 DOF)", |b| {
        b.iter(|| coupled_modes(black_box(&problem)).unwrap())
    });
}

criterion_group!(periods, benches);
criterion_main!(periods);
