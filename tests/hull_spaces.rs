//! Issue 33: a compartment's or tank's space is its shape intersected with
//! the closed hull. On a Wigley hull with a deck, a box compartment larger
//! than the hull between two stations gives the same lost volume, centroid,
//! damaged equilibrium and GZ as the hull cut at those stations and capped,
//! built here as a mesh and given as a mesh compartment (1e-9); a tank half
//! outside a box barge's side holds half its box.

mod common;

use hydro::input::vessel_file::loading_condition::load_condition;
use hydro::physics::Vector3;
use hydro::physics::mesh::{Mesh, Position, Quadrature, hydrostatics};

const L: f64 = 100.0;
const B: f64 = 10.0;
const T: f64 = 6.25;
const FREEBOARD: f64 = 3.0;
const NX: usize = 40;
const NZ: usize = 12;

/// The Wigley hull's half breadth at (x, z), as `common::wigley` makes it.
fn half(x: f64, z: f64) -> f64 {
    let zz = z.max(0.0);
    B / 2.0 * (1.0 - (2.0 * x / L).powi(2)) * (1.0 - (zz / T).powi(2))
}

/// The hull between stations `i1` and `i2` (of `NX`), its sides and deck as
/// `common::wigley` grids them, closed by flat ends at the two stations:
/// "the hull cut at x1 and x2 and capped", built from the hull's formula.
fn wigley_between(i1: usize, i2: usize) -> Mesh {
    let x_at = |i: usize| -L / 2.0 + L * i as f64 / NX as f64;
    let z_at = |j: usize| -FREEBOARD + (T + FREEBOARD) * j as f64 / NZ as f64;
    // The ring of one station: starboard from the deck down to the keel,
    // then port from the keel up (the keel's point shared).
    let mut vertices = Vec::new();
    let mut index = std::collections::HashMap::new();
    let mut id = |p: Vector3<f64>, vertices: &mut Vec<Vector3<f64>>| {
        let key = (
            (p.x * 1e9).round() as i64,
            (p.y * 1e9).round() as i64,
            (p.z * 1e9).round() as i64,
        );
        *index.entry(key).or_insert_with(|| {
            vertices.push(p);
            vertices.len() - 1
        })
    };
    let mut faces: Vec<Vec<usize>> = Vec::new();
    for i in i1..i2 {
        for j in 0..NZ {
            let p = |i: usize, j: usize, side: f64| {
                let (x, z) = (x_at(i), z_at(j));
                Vector3::new(x, side * half(x, z), z)
            };
            // As `common::wigley`'s grids: starboard flipped, port not.
            let s: Vec<usize> = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
                .iter()
                .map(|&(a, b)| id(p(a, b, 1.0), &mut vertices))
                .collect();
            faces.push(s.into_iter().rev().collect());
            let q: Vec<usize> = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
                .iter()
                .map(|&(a, b)| id(p(a, b, -1.0), &mut vertices))
                .collect();
            faces.push(q);
        }
        // The deck (two strips across, as the deck grid's v = 0, ½, 1).
        for k in 0..2 {
            let d = |i: usize, v: f64| {
                let x = x_at(i);
                let h = half(x, -FREEBOARD);
                Vector3::new(x, -h + 2.0 * h * v, -FREEBOARD)
            };
            let (v0, v1) = (k as f64 / 2.0, (k + 1) as f64 / 2.0);
            let f: Vec<usize> = [d(i, v0), d(i + 1, v0), d(i + 1, v1), d(i, v1)]
                .into_iter()
                .map(|p| id(p, &mut vertices))
                .collect();
            faces.push(f.into_iter().rev().collect());
        }
    }
    // The ends: the station's outline, starboard down then port up.
    for (i, outward) in [(i1, -1.0), (i2, 1.0)] {
        let x = x_at(i);
        let mut ring: Vec<usize> = (0..=NZ)
            .map(|j| id(Vector3::new(x, half(x, z_at(j)), z_at(j)), &mut vertices))
            .collect();
        ring.extend(
            (0..NZ)
                .rev()
                .map(|j| id(Vector3::new(x, -half(x, z_at(j)), z_at(j)), &mut vertices)),
        );
        // The deck's middle point, between the port and starboard deck edges.
        ring.push(id(Vector3::new(x, 0.0, -FREEBOARD), &mut vertices));
        ring.dedup();
        // (y, z) counter-clockwise faces +x with (y, z, x) right-handed.
        let area: f64 = (0..ring.len())
            .map(|k| {
                let (p, q) = (vertices[ring[k]], vertices[ring[(k + 1) % ring.len()]]);
                p.y * q.z - q.y * p.z
            })
            .sum();
        if (area > 0.0) != (outward > 0.0) {
            ring.reverse();
        }
        // The section is convex: a fan from one corner (GDF holds quads and
        // triangles only).
        for k in 1..ring.len() - 1 {
            faces.push(vec![ring[0], ring[k], ring[k + 1]]);
        }
    }
    Mesh::new(vertices, faces)
}

/// A loading condition on the Wigley hull with one damage case flooding
/// `compartment` (its TOML fields).
fn condition(dir: &std::path::Path, name: &str, compartment: &str) -> std::path::PathBuf {
    let text = format!(
        "name = \"Wigley, {name}\"\nkind = \"surface\"\n[environment]\nrho = 1025.0\n\
         [hull]\nmesh = \"hull.gdf\"\n[lightship]\nmass = 1950.0e3\nx = -0.5\nkg = 3.9\n\
         [[item]]\nname = \"cargo\"\nmass = 700.0e3\nx = 4.0\nkg = 3.6\n\
         [[compartment]]\nname = \"hold\"\nuse = \"void\"\n{compartment}\n\
         [[damage]]\nname = \"hold flooded\"\ncompartments = [\"hold\"]\n"
    );
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text).unwrap();
    path
}

/// Volume and centroid of a closed mesh, wholly submerged.
fn volume_and_centroid(mesh: &Mesh) -> (f64, Vector3<f64>) {
    let deep = Position {
        z: 1e3,
        ..Position::default()
    };
    let h = hydrostatics(mesh, &deep, Quadrature::Exact).unwrap();
    (h.volume, h.centre_of_buoyancy)
}

#[test]
fn a_box_larger_than_the_hull_is_the_hull_between_its_bulkheads() {
    let dir = tempfile::tempdir().unwrap();
    let hull = common::wigley(L, B, T, FREEBOARD, NX, NZ);
    std::fs::write(dir.path().join("hull.gdf"), common::gdf_text(&hull)).unwrap();
    // Stations 24 and 30: x1 = 10 m, x2 = 25 m.
    let (i1, i2) = (24, 30);
    let (x1, x2) = (
        -L / 2.0 + L * i1 as f64 / NX as f64,
        -L / 2.0 + L * i2 as f64 / NX as f64,
    );
    let cut = wigley_between(i1, i2);
    assert!(cut.is_closed() && cut.check().inconsistent_edges == 0);
    std::fs::write(dir.path().join("cut.gdf"), common::gdf_text(&cut)).unwrap();
    let boxed = condition(
        dir.path(),
        "box",
        &format!(
            "x = {}\ny = 0.0\nz = 1.0\nlength = {}\nbreadth = 30.0\nheight = 20.0\n",
            (x1 + x2) / 2.0,
            x2 - x1
        ),
    );
    let meshed = condition(dir.path(), "mesh", "shape = \"mesh\"\nmesh = \"cut.gdf\"\n");
    let (a, b) = (
        load_condition(&boxed).unwrap(),
        load_condition(&meshed).unwrap(),
    );
    // The box's note says how much of it lay outside.
    assert!(
        a.notes
            .iter()
            .any(|n| n.contains("compartment 'hold'") && n.contains("lies outside the hull")),
        "{:?}",
        a.notes
    );
    let (va, ca) = volume_and_centroid(&a.compartments[0].mesh);
    let (vb, cb) = volume_and_centroid(&b.compartments[0].mesh);
    assert!((va - vb).abs() < 1e-9 * vb, "{va} vs {vb}");
    assert!((ca - cb).norm() < 1e-9 * L, "{ca} vs {cb}");
    // A second check of the volume: Simpson's rule over the station areas
    // of the hull's formula would differ by the facets; the cut mesh itself
    // holds about the hull's volume there, 2 ∫∫ half dz dx.
    let exact = 2.0
        * common::simpson(2000, x1, x2, |x| {
            common::simpson(200, -FREEBOARD, T, |z| half(x, z))
        });
    assert!((vb - exact).abs() < 0.01 * exact, "{vb} vs {exact}");
    // The damage runs: every number of the two reports equal (1e-9).
    let run = |p: &std::path::Path| {
        let (code, v, err) =
            common::hydro_run(&["damage", p.to_str().unwrap(), "--format", "json", "-q"]);
        assert!(matches!(code, Some(0 | 1)), "{err}");
        v
    };
    let (ra, rb) = (run(&boxed), run(&meshed));
    let (na, nb) = (common::json_numbers(&ra), common::json_numbers(&rb));
    assert_eq!(na.len(), nb.len());
    let scale = na.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
    for ((key, u), (_, w)) in na.iter().zip(&nb) {
        assert!(
            (u - w).abs() <= 1e-9 * u.abs().max(w.abs()) || (u - w).abs() <= 1e-12 * scale,
            "{key}: {u} vs {w}"
        );
    }
    let heel = ra["cases"][0]["equilibrium"]["trim_deg"].as_f64().unwrap();
    assert!(heel.abs() > 0.01, "the damage trims her: {heel}");
}

#[test]
fn a_tank_half_outside_the_side_holds_half_its_box() {
    // The shipped 60 × 16 × 5 m box barge; a 10 × 4 × 2 m box tank centred
    // on its starboard side (y = 8 m): 40 m³ inside of 80.
    let dir = tempfile::tempdir().unwrap();
    let mesh = std::fs::read("vessels/meshes/box-barge.gdf").unwrap();
    std::fs::write(dir.path().join("barge.gdf"), mesh).unwrap();
    let text = "name = \"barge\"\nkind = \"surface\"\n[hull]\nmesh = \"barge.gdf\"\n\
                [lightship]\nmass = 1.5e6\nx = 0.0\nkg = 3.0\n\
                [[tank]]\nname = \"wing\"\nx = 0.0\ny = 8.0\nz = 1.0\nlength = 10.0\nbreadth = 4.0\nheight = 2.0\npercent = 50.0\n";
    let path = dir.path().join("barge.toml");
    std::fs::write(&path, text).unwrap();
    let c = load_condition(&path).unwrap();
    let tank = &c.tanks[0];
    assert!((tank.capacity - 40.0).abs() < 1e-9, "{}", tank.capacity);
    assert!((tank.volume - 20.0).abs() < 1e-9, "{}", tank.volume);
    // Its centre: the inner half's, y = 7 m.
    assert!((tank.centre.y - 7.0).abs() < 1e-9, "{}", tank.centre);
    assert!(
        c.notes.iter().any(|n| n.contains("50.00 %")),
        "{:?}",
        c.notes
    );
    // `hydro tanks` tabulates the space: 40 m³ at its top.
    let (code, v, err) = common::hydro_run(&["tanks", path.to_str().unwrap(), "--format", "json"]);
    assert_eq!(code, Some(0), "{err}");
    let rows = v["tanks"][0]["rows"].as_array().unwrap();
    let full = rows.last().unwrap()["volume_m3"].as_f64().unwrap();
    assert!((full - 40.0).abs() < 1e-9, "{full}");
    // A tank wholly outside is refused naming it.
    let outside = text.replace("y = 8.0", "y = 20.0");
    std::fs::write(&path, outside).unwrap();
    let (code, _, err) = common::hydro_run(&["tanks", path.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("tank[0]") && err.contains("wholly outside"),
        "{err}"
    );
}
