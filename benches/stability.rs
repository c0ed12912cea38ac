//! A GZ curve 0–80° by 1° at free trim on closed Wigley hulls of 10 000 and
//! 100 000 panels (with 3 m of freeboard and a deck), KG 3.9 m.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use hydro::physics::Vector3;
use hydro::physics::large_angle::StabilityCase;
use std::hint::black_box;

#[path = "../tests/common/mod.rs"]
mod common;

fn benches(c: &mut Criterion) {
    let mut group = c.benchmark_group("stability");
    group.sample_size(10);
    for (nx, nz) in [(100, 50), (316, 158)] {
        let mesh = common::wigley(100.0, 10.0, 6.25, 3.0, nx, nz);
        let panels = mesh.face_count();
        let case = StabilityCase {
            mesh: &mesh,
            mass: 1025.0 * 2777.0,
            rho: 1025.0,
            cg: Vector3::new(0.0, 0.0, 6.25 - 3.9),
            free_surface_moment: 0.0,
        };
        let heels: Vec<f64> = (0..=80).map(|d| (d as f64).to_radians()).collect();
        group.bench_with_input(
            BenchmarkId::new("GZ curve 0-80 by 1", panels),
            &heels,
            |b, h| b.iter(|| black_box(case.curve(h).unwrap())),
        );
    }
    group.finish();
}

criterion_group!(stability, benches);
criterion_main!(stability);
