//! Mesh reading, checking and hydrostatics at 10 000, 100 000 and 1 000 000
//! panels: a closed Wigley hull written as a WAMIT `.gdf` (quadrilaterals) and
//! as a binary STL (two triangles a quadrilateral), read from memory.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use hydro::input::mesh_file::{parse_gdf, parse_stl};
use hydro::physics::mesh::{Position, Quadrature, hydrostatics, waterplane_areas};
use std::hint::black_box;
use std::path::Path;

#[path = "../tests/common/mod.rs"]
mod common;

fn benches(c: &mut Criterion) {
    let mut group = c.benchmark_group("mesh");
    group.sample_size(10);
    // Wigley hull 100 × 10 × 6.25 m with 3 m of freeboard: 2 nx nz side panels
    // and nx deck panels.
    for (nx, nz) in [(100, 50), (316, 158), (1000, 500)] {
        let mesh = common::wigley(100.0, 10.0, 6.25, 3.0, nx, nz);
        let panels = mesh.face_count();
        let gdf = common::gdf_text(&mesh);
        let stl = common::stl_bytes(&mesh);
        let position = Position {
            z: 0.2,
            phi: 3f64.to_radians(),
            theta: 0.5f64.to_radians(),
        };
        group.bench_with_input(BenchmarkId::new("read gdf", panels), &gdf, |b, text| {
            b.iter(|| parse_gdf(Path::new("w.gdf"), black_box(text)).unwrap())
        });
        group.bench_with_input(
            BenchmarkId::new("read binary stl", panels),
            &stl,
            |b, bytes| b.iter(|| parse_stl(Path::new("w.stl"), black_box(bytes)).unwrap()),
        );
        group.bench_with_input(BenchmarkId::new("check", panels), &mesh, |b, m| {
            b.iter(|| black_box(m).check())
        });
        group.bench_with_input(BenchmarkId::new("hydrostatics", panels), &mesh, |b, m| {
            b.iter(|| hydrostatics(black_box(m), &position, Quadrature::Exact).unwrap())
        });
        let sinkages: Vec<f64> = (-4..=4).map(|k| 0.3 * k as f64).collect();
        group.bench_with_input(
            BenchmarkId::new("A_wp table, 9 levels", panels),
            &mesh,
            |b, m| b.iter(|| waterplane_areas(black_box(m), &position, &sinkages)),
        );
    }
    group.finish();
}

criterion_group!(mesh, benches);
criterion_main!(mesh);
