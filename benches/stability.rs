//! A GZ curve 0–80° by 1° at free trim on closed Wigley hulls of 10 000 and
//! 100 000 panels (with 3 m of freeboard and a deck), KG 3.9 m; and on the
//! 10 000-panel hull with two slack tanks (a box and a horizontal
//! cylinder of 180 facets) re-levelled at every heel and trim.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use hydro::physics::Vector3;
use hydro::physics::loading::large_angle::{ShiftingLiquid, StabilityCase};
use hydro::physics::loading::tanks::{TankShape, tank_mesh};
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
            liquids: &[],
            lost: &[],
        };
        let heels: Vec<f64> = (0..=80).map(|d| (d as f64).to_radians()).collect();
        group.bench_with_input(
            BenchmarkId::new("GZ curve 0-80 by 1", panels),
            &heels,
            |b, h| b.iter(|| black_box(case.curve(h).unwrap())),
        );
    }
    let mesh = common::wigley(100.0, 10.0, 6.25, 3.0, 100, 50);
    let liquid = |shape: TankShape, centre: Vector3<f64>, volume: f64| {
        let tank = tank_mesh(&shape, &centre).unwrap();
        ShiftingLiquid::new("tank", tank, volume, (1000.0 * volume, 1000.0)).unwrap()
    };
    let liquids = [
        liquid(
            TankShape::Box {
                length: 10.0,
                breadth: 6.0,
                height: 2.0,
            },
            Vector3::new(-20.0, 0.0, 4.0),
            60.0,
        ),
        liquid(
            TankShape::HorizontalCylinder {
                diameter: 2.0,
                length: 8.0,
            },
            Vector3::new(15.0, 1.5, 3.5),
            10.0,
        ),
    ];
    let case = StabilityCase {
        mesh: &mesh,
        mass: 1025.0 * 2777.0,
        rho: 1025.0,
        cg: Vector3::new(0.0, 0.0, 6.25 - 3.9),
        free_surface_moment: liquids.iter().map(|l| l.free_surface_moment).sum(),
        liquids: &liquids,
        lost: &[],
    };
    let heels: Vec<f64> = (0..=80).map(|d| (d as f64).to_radians()).collect();
    group.bench_with_input(
        BenchmarkId::new(
            "GZ curve 0-80 by 1, two slack tanks re-levelled",
            mesh.face_count(),
        ),
        &heels,
        |b, h| b.iter(|| black_box(case.curve(h).unwrap())),
    );
    group.finish();
}

criterion_group!(stability, benches);
criterion_main!(stability);
