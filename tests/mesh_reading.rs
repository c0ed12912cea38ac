//! The fast mesh path (issue 9) against plain second methods written here: the
//! chunked, two-core GDF parser against `str::parse`, the two-half streaming
//! weld against a first-appearance weld by exact coordinates whatever the
//! file's line layout, nearly equal vertices joined by the tolerance, GDF
//! mirrors and NPAN against the panels written out, the parallel
//! integrals against a one-thread run, the one-pass A_wp(ζ) table against
//! `hydrostatics` at each sinkage, the fused hydrostatics-and-areas pass
//! against the two passes apart, the two-half binary STL read against the
//! same weld, and the parallel draft table against the row-by-row loop.

mod common;

use hydro::input::mesh_file::{parse_gdf, parse_stl, read_mesh};
use hydro::physics::Vector3;
use hydro::physics::mesh::{
    Mesh, Position, Quadrature, hydrostatic_row, hydrostatic_table, hydrostatics,
    hydrostatics_and_areas, waterplane_areas,
};
use std::collections::HashMap;
use std::path::Path;

/// A Wigley hull as GDF text (file axes: z up, y to port), 4 vertices a panel,
/// numbers written with 9 decimals, and every 7th vertex's with an exponent so
/// that the general parser is exercised as well as the fast path (a vertex is
/// written the same way wherever it occurs).
fn wigley_gdf(nx: usize, nz: usize) -> String {
    let m = common::wigley(100.0, 10.0, 6.25, 3.0, nx, nz);
    let mut s = format!("Wigley\n1.0 9.81\n0 0\n{}\n", m.face_count());
    for f in m.faces() {
        let mut p: Vec<(u32, [f64; 3])> = f
            .iter()
            .map(|&i| {
                let v = m.vertices[i as usize];
                (i, [v.x, -v.y, -v.z])
            })
            .collect();
        while p.len() < 4 {
            p.push(p[p.len() - 1]);
        }
        for (i, v) in p {
            for c in v {
                if i % 7 == 0 {
                    s += &format!("{c:.9e} ");
                } else {
                    s += &format!("{c:.9} ");
                }
            }
            s.push('\n');
        }
    }
    s
}

/// The same file read the plain way: every token through `str::parse`, panels
/// welded by exact coordinates in order of first appearance, repeated
/// vertices dropped, turned into BODY axes.
fn plain_read(text: &str) -> Mesh {
    let numbers: Vec<f64> = text
        .lines()
        .skip(4)
        .flat_map(|l| l.split_whitespace())
        .map(|t| t.parse::<f64>().unwrap())
        .collect();
    plain_weld(&numbers, 4)
}

/// Panels of `per_panel` points (file axes, 3 numbers a point) welded by exact
/// coordinates in order of first appearance, repeated vertices dropped.
fn plain_weld(numbers: &[f64], per_panel: usize) -> Mesh {
    let mut index: HashMap<[u64; 3], usize> = HashMap::new();
    let mut vertices = Vec::new();
    let mut faces = Vec::new();
    for panel in numbers.chunks(3 * per_panel) {
        let mut f: Vec<usize> = Vec::new();
        for v in panel.chunks(3) {
            let body = [v[0], -v[1], -v[2]].map(|c| c + 0.0);
            let i = *index.entry(body.map(f64::to_bits)).or_insert_with(|| {
                vertices.push(Vector3::new(body[0], body[1], body[2]));
                vertices.len() - 1
            });
            if f.last() != Some(&i) {
                f.push(i);
            }
        }
        while f.len() > 1 && f.first() == f.last() {
            f.pop();
        }
        if f.len() >= 3 {
            faces.push(f);
        }
    }
    Mesh::new(vertices, faces)
}

#[test]
fn chunked_parallel_gdf_reading_equals_the_plain_way() {
    // 2 × 300 × 150 + 300 panels: about 7 MB of text, more than one 4 MiB
    // chunk and over the 1 MiB threshold for parsing on both cores.
    let text = wigley_gdf(300, 150);
    assert!(text.len() > 5 << 20, "{} bytes", text.len());
    let plain = plain_read(&text);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("w.gdf");
    std::fs::write(&path, &text).unwrap();
    for mesh in [read_mesh(&path).unwrap(), parse_gdf(&path, &text).unwrap()] {
        assert_eq!(mesh.vertices.len(), plain.vertices.len());
        // Bit for bit: the SWAR fast path rounds as `str::parse` does.
        for (a, b) in mesh.vertices.iter().zip(&plain.vertices) {
            assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "{a} vs {b}");
        }
        assert_eq!(mesh.face_count(), plain.face_count());
        assert!(mesh.faces().eq(plain.faces()), "faces differ");
    }
}

/// The panels of [`wigley_gdf`] in file axes, 4 points a panel.
fn wigley_panels(nx: usize, nz: usize) -> Vec<[[f64; 3]; 4]> {
    let m = common::wigley(100.0, 10.0, 6.25, 3.0, nx, nz);
    m.faces()
        .map(|f| {
            let mut p: Vec<[f64; 3]> = f
                .iter()
                .map(|&i| {
                    let v = m.vertices[i as usize];
                    [v.x, -v.y, -v.z]
                })
                .collect();
            while p.len() < 4 {
                p.push(p[p.len() - 1]);
            }
            [p[0], p[1], p[2], p[3]]
        })
        .collect()
}

/// GDF text of `panels` with `isy` and `npan` in the header and the numbers
/// written `per_line` to a line (9 decimals), then `tail`.
fn gdf_text(panels: &[[[f64; 3]; 4]], isy: u8, npan: usize, per_line: usize, tail: &str) -> String {
    let mut s = format!("Wigley\n1.0 9.81\n0 {isy}\n{npan}\n");
    let numbers = panels.iter().flatten().flatten();
    for (k, c) in numbers.enumerate() {
        s += &format!("{c:.9}");
        s.push(if (k + 1) % per_line == 0 { '\n' } else { ' ' });
    }
    s + tail
}

/// The numbers of `panels` as [`gdf_text`] writes them (9 decimals).
fn as_written(panels: &[[[f64; 3]; 4]]) -> Vec<f64> {
    let numbers = panels.iter().flatten().flatten();
    numbers
        .map(|c| format!("{c:.9}").parse().unwrap())
        .collect()
}

fn assert_same_mesh(a: &Mesh, b: &Mesh, what: &str) {
    assert_eq!(a.vertices.len(), b.vertices.len(), "{what}: vertex count");
    for (p, q) in a.vertices.iter().zip(&b.vertices) {
        assert_eq!(
            p.map(f64::to_bits),
            q.map(f64::to_bits),
            "{what}: {p} vs {q}"
        );
    }
    assert!(a.faces().eq(b.faces()), "{what}: faces differ");
}

fn read_text(text: &str, name: &str) -> Mesh {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    std::fs::write(&path, text).unwrap();
    let from_file = read_mesh(&path).unwrap();
    assert_same_mesh(&from_file, &parse_gdf(&path, text).unwrap(), name);
    from_file
}

#[test]
fn gdf_read_in_two_halves_whatever_its_line_layout() {
    // Over the 1 MiB for two halves. The second half is parsed as if its first
    // line began a vertex; with 1, 2, 4, 5 or 12 numbers a line that holds in
    // some layouts and not in others (the first half then reads on), and the
    // cases below include both, which the test checks from the same rule.
    let panels = wigley_panels(120, 60);
    let plain = plain_weld(&as_written(&panels), 4);
    let mut aligned = [0, 0];
    for per_line in [1, 2, 4, 5, 12] {
        for pad in 0..3 {
            let text = gdf_text(&panels, 0, panels.len(), per_line, &" ".repeat(pad));
            let text = text.replacen("Wigley", &format!("Wigley{}", "x".repeat(pad)), 1);
            let body = text.match_indices('\n').nth(3).unwrap().0 + 1;
            assert!(text.len() - body > 1 << 20);
            let middle = body + (text.len() - body) / 2;
            let mid = middle + text[middle..].find('\n').unwrap() + 1;
            let before = text[body..mid].split_whitespace().count();
            aligned[usize::from(before % 3 == 0)] += 1;
            let mesh = read_text(&text, "layout.gdf");
            assert_same_mesh(&mesh, &plain, &format!("{per_line} a line, pad {pad}"));
        }
    }
    assert!(aligned[0] > 0 && aligned[1] > 0, "{aligned:?}");
}

#[test]
fn nearly_equal_vertices_are_welded_by_the_tolerance() {
    // Some zeros written as 1e-9 (within the 1e-9 × 50 m tolerance, far from a
    // cell's edge) and some as −0, in both halves: the exact weld sees new
    // vertices there, the tolerance weld joins them, and the mesh is the one
    // with plain zeros (each vertex where it first appears).
    let panels = wigley_panels(120, 60);
    let text = gdf_text(&panels, 0, panels.len(), 3, "");
    let plain = plain_weld(&as_written(&panels), 4);
    let mut changed = 0;
    let lines: Vec<String> = text
        .lines()
        .enumerate()
        .map(|(k, line)| {
            let mut t: Vec<&str> = line.split(' ').collect();
            if k > 4 && k % 7 == 0 && t.len() == 3 && t[1].parse::<f64>() == Ok(0.0) {
                changed += 1;
                // The zero's other sign, or 1e-9.
                t[1] = match (k % 2, t[1].starts_with('-')) {
                    (0, _) => "0.000000001",
                    (_, true) => "0.000000000",
                    (_, false) => "-0.000000000",
                };
            }
            t.join(" ")
        })
        .collect();
    assert!(changed > 20, "{changed}");
    let mesh = read_text(&(lines.join("\n") + "\n"), "near.gdf");
    assert!(mesh.is_closed());
    assert_eq!(mesh.vertices.len(), plain.vertices.len());
    assert!(mesh.faces().eq(plain.faces()), "faces differ");
    for (p, q) in mesh.vertices.iter().zip(&plain.vertices) {
        assert!((p - q).norm() <= 1e-9, "{p} vs {q}");
    }
}

#[test]
fn gdf_mirrors_and_panels_beyond_npan() {
    let panels = wigley_panels(120, 60);
    // ISY = 1: the panels, then their mirror images about y = 0 in reversed
    // order, as one file of both written out.
    let mirrored: Vec<[[f64; 3]; 4]> = panels
        .iter()
        .map(|p| {
            let mut q = p.map(|[x, y, z]| [x, -y, z]);
            q.reverse();
            q
        })
        .collect();
    let both: Vec<[[f64; 3]; 4]> = panels.iter().chain(&mirrored).copied().collect();
    let half = read_text(&gdf_text(&panels, 1, panels.len(), 3, ""), "half.gdf");
    let whole = read_text(&gdf_text(&both, 0, both.len(), 3, ""), "whole.gdf");
    assert_same_mesh(&half, &whole, "mirrored");
    // NPAN smaller than the panels written, and lines after them that are not
    // numbers: only the first NPAN panels count.
    let npan = panels.len() * 3 / 4;
    let text = gdf_text(&panels, 0, npan, 3, "end of panels\n");
    let plain = plain_weld(&as_written(&panels[..npan]), 4);
    assert_same_mesh(&read_text(&text, "more.gdf"), &plain, "NPAN");
}

#[test]
fn ascii_stl_read_in_two_halves_equals_the_plain_weld_and_names_bad_lines() {
    // Over the 2 MiB for two halves, CRLF line ends, numbers with exponents.
    let m = common::wigley(100.0, 10.0, 6.25, 3.0, 120, 60);
    let mut text = String::from("solid wigley\r\n");
    let mut numbers = Vec::new();
    for f in m.faces() {
        let p = common::file_points(&m, f);
        for k in 1..p.len() - 1 {
            text += "  facet normal 0 0 0\r\n    outer loop\r\n";
            for v in [p[0], p[k], p[k + 1]] {
                text += &format!("      vertex {:e} {:e} {:e}\r\n", v[0], v[1], v[2]);
                numbers.extend(v);
            }
            text += "    endloop\r\n  endfacet\r\n";
        }
    }
    text += "endsolid wigley\r\n";
    assert!(text.len() > 2 << 20, "{} bytes", text.len());
    let plain = plain_weld(&numbers, 3);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("w.stl");
    std::fs::write(&path, &text).unwrap();
    for mesh in [
        read_mesh(&path).unwrap(),
        parse_stl(&path, text.as_bytes()).unwrap(),
    ] {
        assert_same_mesh(&mesh, &plain, "ASCII STL");
    }
    // A bad vertex in either half, or a facet left short, is named by its line
    // (1-based, as an editor counts).
    let lines: Vec<&str> = text.split("\r\n").collect();
    // The last facet's second vertex line (1-based).
    let second_vertex = lines.iter().rposition(|l| l.contains("vertex")).unwrap();
    for (at, bad, says) in [
        (20, "      vertex 1 2", "vertex: expected 3 finite numbers"),
        (
            lines.len() * 3 / 4,
            "      vertex 1 2 nan",
            "vertex: expected 3 finite numbers",
        ),
        (
            second_vertex,
            "      endloop",
            "a facet has 1 vertices: expected 3",
        ),
    ] {
        let mut broken = lines.clone();
        broken[at - 1] = bad;
        let err = parse_stl(&path, broken.join("\r\n").as_bytes())
            .unwrap_err()
            .to_string();
        assert!(
            err.contains(&format!("w.stl:{at}")) && err.contains(says),
            "line {at}: {err}"
        );
    }
}

#[test]
fn a_bad_token_deep_in_a_large_gdf_names_its_line() {
    // The line counted across chunks and halves: line 1 + 4 header lines + 4
    // lines a panel; the bad token stands on the line it replaces.
    let text = wigley_gdf(300, 150);
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    for line in [10usize, 250_000, lines.len() - 3] {
        let mut broken = lines.clone();
        broken[line - 1] = "1.0 abc 2.0".into();
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("bad.gdf");
        std::fs::write(&path, broken.join("\n")).unwrap();
        let err = read_mesh(&path).unwrap_err().to_string();
        assert!(
            err.contains(&format!("bad.gdf:{line}")),
            "line {line}: {err}"
        );
        assert!(err.contains("'abc'"), "{err}");
    }
    lines.truncate(lines.len() - 5);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("short.gdf");
    std::fs::write(&path, lines.join("\n")).unwrap();
    let err = read_mesh(&path).unwrap_err().to_string();
    assert!(err.contains("file ends early"), "{err}");
}

#[test]
fn parallel_integrals_do_not_depend_on_the_thread_count() {
    let m = common::wigley(100.0, 10.0, 6.25, 3.0, 200, 100); // 40 200 panels, 10 chunks
    let position = Position {
        z: 0.3,
        phi: 0.05,
        theta: 0.01,
    };
    let one_thread = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let serial = one_thread.install(|| hydrostatics(&m, &position, Quadrature::Exact).unwrap());
    let parallel = hydrostatics(&m, &position, Quadrature::Exact).unwrap();
    assert_eq!(serial, parallel);
}

#[test]
fn one_pass_area_table_equals_hydrostatics_at_each_sinkage() {
    // Curved quads (split into triangles), a heeled and trimmed position, levels
    // that leave the hull dry or bury the deck.
    let m = common::wigley(100.0, 10.0, 6.25, 3.0, 60, 30);
    let position = Position {
        z: 0.5,
        phi: 0.1,
        theta: 0.02,
    };
    let sinkages: Vec<f64> = (-40..=40).map(|k| 0.25 * k as f64).collect();
    let areas = waterplane_areas(&m, &position, &sinkages);
    let mut compared = 0;
    for (zeta, area) in sinkages.iter().zip(&areas) {
        let at = Position {
            z: position.z + zeta,
            ..position
        };
        match hydrostatics(&m, &at, Quadrature::Exact) {
            Ok(h) => {
                let a = area.unwrap_or_else(|| panic!("ζ = {zeta}: no area"));
                assert!(
                    (a - h.waterplane.area).abs() <= 1e-12 * h.waterplane.area.max(1.0),
                    "ζ = {zeta}: {a} vs {}",
                    h.waterplane.area
                );
                compared += 1;
            }
            Err(_) => assert!(area.is_none_or(|a| a.abs() < 1e-9), "ζ = {zeta}: {area:?}"),
        }
    }
    assert!(compared > 40, "{compared}");
    // A box: L B at every level between keel and deck.
    let b = common::closed_box(20.0, 8.0, -3.0, 5.0, 4);
    for (zeta, area) in [-4.0, -1.0, 0.0, 2.5].iter().zip(waterplane_areas(
        &b,
        &Position::default(),
        &[-4.0, -1.0, 0.0, 2.5],
    )) {
        assert!((area.unwrap() - 160.0).abs() < 1e-9, "ζ = {zeta}: {area:?}");
    }
    // The open-topped tanker: levels that would put the open top under water give none.
    let t = read_mesh(&Path::new(env!("CARGO_MANIFEST_DIR")).join("vessels/mss/tanker/tanker.gdf"))
        .unwrap();
    let a = waterplane_areas(&t, &Position::default(), &[-1.0, 0.0, 1.0]);
    assert!(a[0].is_some() && a[1].is_some() && a[2].is_none(), "{a:?}");
}

#[test]
fn parallel_draft_table_equals_the_row_by_row_loop() {
    let m = common::wigley(100.0, 10.0, 6.25, 3.0, 80, 40);
    let keel = 6.25;
    let drafts: Vec<f64> = (1..=12).map(|k| 0.5 * k as f64).collect();
    let table = hydrostatic_table(&m, &drafts, keel, 1025.0, Some(3.0), Quadrature::Exact);
    for (t, row) in drafts.iter().zip(table) {
        let serial = hydrostatic_row(&m, *t, keel, 1025.0, Some(3.0), Quadrature::Exact).unwrap();
        assert_eq!(row.unwrap(), serial, "draft {t}");
    }
}

#[test]
fn fused_hydrostatics_and_areas_equal_the_two_passes_apart() {
    // Curved quads, heeled and trimmed, levels from dry to past the deck.
    let m = common::wigley(100.0, 10.0, 6.25, 3.0, 120, 60);
    let position = Position {
        z: 0.4,
        phi: 0.08,
        theta: -0.01,
    };
    let sinkages: Vec<f64> = (-12..=12).map(|k| 0.5 * k as f64).collect();
    for quadrature in [Quadrature::Exact, Quadrature::Centroid] {
        let (h, areas) = hydrostatics_and_areas(&m, &position, quadrature, &sinkages).unwrap();
        assert_eq!(h, hydrostatics(&m, &position, quadrature).unwrap());
        let apart = waterplane_areas(&m, &position, &sinkages);
        assert_eq!(areas.len(), apart.len());
        for (a, b) in areas.iter().zip(&apart) {
            assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "{a:?} vs {b:?}");
        }
    }
    // No levels: no areas, the same hydrostatics.
    let (h, areas) = hydrostatics_and_areas(&m, &position, Quadrature::Exact, &[]).unwrap();
    assert!(areas.is_empty());
    assert_eq!(h, hydrostatics(&m, &position, Quadrature::Exact).unwrap());
    // The deepest point below the water, which sets the hull command's levels.
    let depth = m.depth_below_water(&position);
    assert!(
        (depth - h.draft).abs() <= 1e-12 * depth,
        "{depth} vs {}",
        h.draft
    );
}

#[test]
fn binary_stl_read_in_two_halves_equals_the_plain_weld() {
    // Over 8 MiB, so the file is read in two halves at once.
    let m = common::wigley(100.0, 10.0, 6.25, 3.0, 300, 150);
    let mut triangles = Vec::new();
    for f in m.faces() {
        let p: Vec<[f64; 3]> = f
            .iter()
            .map(|&i| {
                let v = m.vertices[i as usize];
                [v.x, -v.y, -v.z]
            })
            .collect();
        for k in 1..p.len() - 1 {
            triangles.push([p[0], p[k], p[k + 1]]);
        }
    }
    let bytes = common::binary_stl(&triangles);
    assert!(bytes.len() > 8 << 20, "{} bytes", bytes.len());
    // The plain way: the f32 values widened, welded by exact coordinates.
    let numbers: Vec<f64> = triangles
        .iter()
        .flat_map(|t| t.iter().flatten().map(|&c| f64::from(c as f32)))
        .collect();
    let plain = plain_weld(&numbers, 3);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("w.stl");
    std::fs::write(&path, &bytes).unwrap();
    for mesh in [read_mesh(&path).unwrap(), parse_stl(&path, &bytes).unwrap()] {
        assert_eq!(mesh.vertices.len(), plain.vertices.len());
        for (a, b) in mesh.vertices.iter().zip(&plain.vertices) {
            assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "{a} vs {b}");
        }
        assert!(mesh.faces().eq(plain.faces()), "faces differ");
    }
    // A coordinate that is not finite, anywhere, is named by its triangle.
    for (t, k, bad) in [
        (0, 0, f32::NAN),
        (1234, 5, f32::INFINITY),
        (triangles.len() - 1, 8, f32::NEG_INFINITY),
    ] {
        let mut b = bytes.clone();
        let at = 84 + 50 * t + 12 + 4 * k;
        b[at..at + 4].copy_from_slice(&bad.to_le_bytes());
        let err = parse_stl(&path, &b).unwrap_err().to_string();
        assert!(
            err.contains(&format!(
                "triangle {}: a vertex is not a finite number",
                t + 1
            )),
            "{err}"
        );
    }
}
