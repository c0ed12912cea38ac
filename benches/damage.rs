//! 100 damage cases, each with its equilibrium and a damaged GZ curve 0–60°
//! by lost buoyancy at free trim, on a closed Wigley hull of 10 200 panels
//! (3 m of freeboard and a deck), KG 3.9 m: boxes 6 m long along her
//! middle 60 m, on the centreline and off it, flooded alone, in pairs and in threes.

use criterion::{Criterion, criterion_group, criterion_main};
use hydro::physics::Vector3;
use hydro::physics::loading::damage::{DamageRequest, ShipType, assess_all};
use hydro::physics::loading::large_angle::LostBuoyancy;
use hydro::physics::mesh::{Mesh, hull_datum};
use std::hint::black_box;

#[path = "../tests/common/mod.rs"]
mod common;

fn cases() -> Vec<Vec<LostBuoyancy>> {
    let room = |k: usize, (y0, y1): (f64, f64)| LostBuoyancy {
        name: format!("room {k}"),
        mesh: Mesh::cuboid(
            Vector3::new(-30.0 + 6.0 * k as f64, y0, -2.0),
            Vector3::new(-24.0 + 6.0 * k as f64, y1, 3.0),
        ),
        permeability: 0.95,
    };
    let mut cases = Vec::new();
    for k in 0..10 {
        for across in [
            (-1.5, 1.5),
            (0.5, 2.5),
            (-2.5, -0.5),
            (-1.0, 2.0),
            (-2.0, 1.0),
        ] {
            cases.push(vec![room(k, across)]);
            if k + 1 < 10 {
                cases.push(vec![room(k, across), room(k + 1, across)]);
            }
        }
    }
    for k in 0..5 {
        cases.push((k..k + 3).map(|j| room(j, (-1.5, 1.5))).collect());
    }
    cases
}

fn benches(c: &mut Criterion) {
    let mut group = c.benchmark_group("damage");
    group.sample_size(10);
    let mesh = common::wigley(100.0, 10.0, 6.25, 3.0, 100, 50);
    let cases = cases();
    assert_eq!(cases.len(), 100);
    let request = DamageRequest {
        mesh: &mesh,
        rho: 1025.0,
        datum: hull_datum(&mesh, None, None).unwrap(),
        mass: 1025.0 * 2777.0,
        cg: Vector3::new(0.0, 0.0, 6.25 - 3.9),
        free_surface_moment: 0.0,
        liquids: &[],
        openings: &[],
        ship: ShipType::Cargo,
        lost: &[],
    };
    group.bench_function(
        format!(
            "100 cases, damaged GZ 0-60 by 1, {} panels",
            mesh.face_count()
        ),
        |b| b.iter(|| black_box(assess_all(&request, &cases).unwrap())),
    );
    group.finish();
}

criterion_group!(damage, benches);
criterion_main!(damage);
