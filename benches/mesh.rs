//! Hydrostatics of a 100 000-panel mesh at one floating position.

use criterion::{Criterion, criterion_group, criterion_main};
use hydro::physics::mesh::{Position, Quadrature, hydrostatics};
use std::hint::black_box;

#[path = "../tests/common/mod.rs"]
mod common;

fn benches(c: &mut Criterion) {
    // Wigley hull 100 × 10 × 6.25 m: 2 × 250 × 200 side panels + 500 deck panels.
    let mesh = common::wigley(100.0, 10.0, 6.25, 3.0, 250, 200);
    let panels = mesh.face_count();
    let position = Position {
        z: 0.2,
        phi: 3f64.to_radians(),
        theta: 0.5f64.to_radians(),
    };
    c.bench_function(
        &format!("hydrostatics, {panels} panels, heeled and trimmed"),
        |b| b.iter(|| hydrostatics(black_box(&mesh), &position, Quadrature::Exact).unwrap()),
    );
}

criterion_group!(mesh, benches);
criterion_main!(mesh);
