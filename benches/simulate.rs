//! 1000 s of the tanker's free decay from z = 1 m, φ = 5°: nonlinear restoring,
//! Dormand–Prince 5(4) at rtol 1e-9, a sample each 0.1 s; and the same with the
//! Cummins equation (RK4 at 0.05 s, 60 s of memory), and its retardation
//! functions alone.

use criterion::{Criterion, criterion_group, criterion_main};
use hydro::input::vessel_file::load_vessel;
use hydro::physics::Vector6;
use hydro::physics::hydrostatics::restoring::{restoring_forces, restoring_matrix};
use hydro::physics::motion::periods::{AddedMass, OscillationProblem};
use hydro::physics::motion::retardation::{CumminsProblem, integrate_cummins, retardation};
use hydro::physics::motion::simulate::{MotionProblem, Tolerance, integrate};
use std::hint::black_box;
use std::path::Path;

fn benches(c: &mut Criterion) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("vessels");
    let loaded = load_vessel(&dir.join("tanker.toml")).unwrap();
    let d = loaded.dynamics.clone().unwrap();
    let p = OscillationProblem::new(&restoring_matrix(&loaded.vessel).unwrap(), &d);
    let omega = 0.64;
    let vessel = &loaded.vessel;
    let restoring = |eta: &Vector6<f64>| restoring_forces(vessel, eta);
    let motion = MotionProblem {
        mass: p.rigid_body_mass + d.added_mass.added_mass_at(omega).unwrap(),
        damping: d.added_mass.damping_at(omega) + p.external_damping,
        quadratic_roll_damping: 0.0,
        restoring: &restoring,
        forcing: None,
    };
    let start = Vector6::new(0.0, 0.0, 1.0, 5f64.to_radians(), 0.0, 0.0);
    let tol = Tolerance {
        relative: 1e-9,
        absolute_position: 1e-9,
        absolute_velocity: 1e-9,
    };
    c.bench_function("simulate 1000 s free decay (tanker)", |b| {
        b.iter(|| {
            integrate(
                &motion,
                black_box((start, Vector6::zeros())),
                1000.0,
                0.1,
                tol,
            )
            .unwrap()
        })
    });
    let AddedMass::Table(table) = &d.added_mass else {
        panic!("the tanker has a table")
    };
    c.bench_function("retardation functions, 60 s at 0.025 s (tanker)", |b| {
        b.iter(|| retardation(black_box(table), 0.025, 60.0).unwrap())
    });
    let kernel = retardation(table, 0.025, 60.0).unwrap();
    let cummins = CumminsProblem {
        motion: MotionProblem {
            mass: p.rigid_body_mass + kernel.added_mass_infinity,
            damping: p.external_damping,
            ..motion
        },
        retardation: &kernel,
    };
    c.bench_function("simulate 1000 s Cummins free decay (tanker)", |b| {
        b.iter(|| {
            integrate_cummins(&cummins, black_box((start, Vector6::zeros())), 1000.0, 0.1).unwrap()
        })
    });
}

criterion_group!(simulate, benches);
criterion_main!(simulate);
