//! Hull meshes against the WAMIT run whose panels they are, and closed forms.

use hydro::input::mesh_file::read_mesh;
use hydro::physics::Vector3;
use hydro::physics::frames::wamit_to_body;
use hydro::physics::mesh::{
    Mesh, Position, Quadrature, find_equilibrium, hydrostatics, wamit_restoring_matrix,
};
use std::path::Path;

fn mesh(rel: &str) -> Mesh {
    read_mesh(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("vessels")
            .join(rel),
    )
    .unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn tanker_volumes_and_restoring_against_wamit() {
    let m = mesh("mss/tanker/tanker.gdf");
    let report = m.check();
    assert_eq!(report.inconsistent_edges, 0);
    assert!(report.open_edges > 0, "the WAMIT mesh has an open top");
    let h = hydrostatics(&m, &Position::default(), Quadrature::Exact)
        .unwrap_or_else(|e| panic!("{e} {report:?}"));
    // tanker.out: VOLX, VOLY, VOLZ = 92309.5, 92313.2, 92314.5 m³ (0.01 %).
    for (got, want) in h.volumes.iter().zip([92309.5, 92313.2, 92314.5]) {
        assert!(rel(*got, want) < 1e-4, "{got} vs {want}");
    }
    // CB (3.925910, 0, −4.815541) in WAMIT axes.
    assert!((h.centre_of_buoyancy.x - 3.925910).abs() < 1e-3);
    assert!((h.centre_of_buoyancy.z - 4.815541).abs() < 1e-3);
    // tanker.hst (per ρg, WAMIT axes) with the .frc mass 94 620 210 kg and CG (3.93, 0, 2.5).
    let (rho, g) = (1025.0, 9.80665);
    let mass = 94_620_210.0;
    let cg_body = Vector3::new(3.93, 0.0, -2.5);
    let hst = [
        (2, 2, 1.022150e4),
        (2, 4, 3.191631e4),
        (3, 3, 9.214906e5),
        (4, 4, 4.347174e7),
    ];
    let exact = wamit_to_body(&wamit_restoring_matrix(&h, rho * g, mass * g, &cg_body)) / (rho * g);
    for &(i, j, want) in &hst[..2] {
        assert!(
            rel(exact[(i, j)], want) < 1e-3,
            "exact C{}{}: {} vs {want}",
            i + 1,
            j + 1,
            exact[(i, j)]
        );
    }
    assert!(rel(exact[(4, 4)], 4.347174e7) < 1e-3);
    // Exact C44 is about 0.4 % above WAMIT's one-point value.
    let excess = exact[(3, 3)] / 9.214906e5 - 1.0;
    assert!(excess > 0.002 && excess < 0.006, "C44 excess {excess}");
    let one_point = hydrostatics(&m, &Position::default(), Quadrature::Centroid).unwrap();
    let c = wamit_to_body(&wamit_restoring_matrix(
        &one_point,
        rho * g,
        mass * g,
        &cg_body,
    )) / (rho * g);
    for &(i, j, want) in &hst {
        assert!(
            rel(c[(i, j)], want) < 1e-4,
            "one-point C{}{}: {} vs {want}",
            i + 1,
            j + 1,
            c[(i, j)]
        );
    }
}

/// The waterline loops of an open-top mesh (its top edges chained), each as a
/// polygon (x, y); summed by the polygon formulas, an independent reference for
/// the surface-integral waterplane.
fn waterline_polygons(m: &Mesh) -> Vec<Vec<[f64; 2]>> {
    use std::collections::HashMap;
    let top: std::collections::HashSet<usize> = m.open_top_vertices().iter().copied().collect();
    let mut count: HashMap<(usize, usize), usize> = HashMap::new();
    for f in m.faces() {
        for i in 0..f.len() {
            let (a, b) = (f[i] as usize, f[(i + 1) % f.len()] as usize);
            *count.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    let mut next: HashMap<usize, Vec<usize>> = HashMap::new();
    for (&(a, b), &c) in &count {
        if c == 1 && top.contains(&a) && top.contains(&b) {
            next.entry(a).or_default().push(b);
            next.entry(b).or_default().push(a);
        }
    }
    let mut seen = std::collections::HashSet::new();
    let mut loops = Vec::new();
    let mut starts: Vec<usize> = next.keys().copied().collect();
    starts.sort_unstable();
    for start in starts {
        if seen.contains(&start) {
            continue;
        }
        let (mut prev, mut cur) = (usize::MAX, start);
        let mut poly = Vec::new();
        loop {
            seen.insert(cur);
            poly.push([m.vertices[cur].x, m.vertices[cur].y]);
            let n = next[&cur]
                .iter()
                .copied()
                .find(|&v| v != prev && !(seen.contains(&v) && v != start))
                .unwrap_or(start);
            if n == start {
                break;
            }
            prev = cur;
            cur = n;
        }
        loops.push(poly);
    }
    loops
}

#[test]
fn waterplane_equals_the_exact_integrals_of_the_waterline_polygons() {
    // The identity ∬f dA = ∫f n_z dS needs a closed surface; the tanker's mesh has
    // small gaps at its T-junctions (392 open edges), worth 1e-6 of the area. (The
    // semi-submersible's is not used here: its 15-gon columns stand in 25-gon holes
    // of the pontoon deck, so its surface does not close by 2 % of the waterplane.)
    for (file, tol) in [("mss/tanker/tanker.gdf", 1e-5)] {
        let m = mesh(file);
        let h = hydrostatics(&m, &Position::default(), Quadrature::Exact).unwrap();
        let (mut a, mut sx, mut sxx, mut syy) = (0.0, 0.0, 0.0, 0.0);
        for poly in waterline_polygons(&m) {
            let wp = hydro::physics::hydrostatics::waterplane::from_polygon(&poly).unwrap();
            a += wp.area;
            sx += wp.first_moment_x();
            sxx += wp.longitudinal_inertia_about_co();
            syy += wp.transverse_inertia_about_co();
        }
        let w = &h.waterplane;
        assert!(rel(w.area, a) < tol, "{file}: A {} vs {a}", w.area);
        assert!(
            (w.first_moment_x() - sx).abs() < tol * a * 100.0,
            "{file}: {} vs {sx}",
            w.first_moment_x()
        );
        assert!(
            rel(w.longitudinal_inertia_about_co(), sxx) < tol,
            "{file}: {} vs {sxx}",
            w.longitudinal_inertia_about_co()
        );
        assert!(
            rel(w.transverse_inertia_about_co(), syy) < tol,
            "{file}: {} vs {syy}",
            w.transverse_inertia_about_co()
        );
    }
}

#[test]
fn closed_meshes_waterplane_equals_the_polygon_of_the_cut() {
    // A box heeled 7°: the cut is a rectangle B/cos φ wide; the surface integrals
    // must equal the polygon formulas of that rectangle (1e-12).
    let (l, b) = (20.0, 8.0);
    let m = common::closed_box(l, b, -3.0, 5.0, 3);
    let phi = 7f64.to_radians();
    let h = hydrostatics(
        &m,
        &Position {
            z: 0.0,
            phi,
            theta: 0.0,
        },
        Quadrature::Exact,
    )
    .unwrap();
    let w = b / phi.cos();
    let rect = hydro::physics::hydrostatics::waterplane::from_polygon(&[
        [-l / 2.0, -w / 2.0],
        [l / 2.0, -w / 2.0],
        [l / 2.0, w / 2.0],
        [-l / 2.0, w / 2.0],
    ])
    .unwrap();
    assert!(rel(h.waterplane.area, rect.area) < 1e-12);
    assert!(rel(h.waterplane.transverse_inertia, rect.transverse_inertia) < 1e-12);
    assert!(rel(h.waterplane.longitudinal_inertia, rect.longitudinal_inertia) < 1e-12);
}

#[test]
fn semisub_mesh_within_one_percent_of_its_wamit_run() {
    // semisub_low.gdf has polygonal columns; its WAMIT run used the analytic
    // geometry: .out ∇ = 50712, z_b = 13.783781 m, .hst C33 = 973.1387 m², and
    // ∬y²dA = C44/ρg + ∇(z_b − z_g) = 280359.2 + 50712·13.283781 m⁴ (1 %).
    let h = hydrostatics(
        &mesh("mss/semisub/semisub_low.gdf"),
        &Position::default(),
        Quadrature::Exact,
    )
    .unwrap();
    assert!(rel(h.volume, 50712.0) < 0.01, "{}", h.volume);
    assert!(rel(h.centre_of_buoyancy.z, 13.783781) < 0.01);
    assert!(
        rel(h.waterplane.area, 973.1387) < 0.01,
        "{}",
        h.waterplane.area
    );
    assert!(
        rel(
            h.waterplane.transverse_inertia_about_co(),
            280359.2 + 50712.0 * 13.283781
        ) < 0.01
    );
    assert!(
        rel(
            h.waterplane.longitudinal_inertia_about_co(),
            280358.2 + 50712.0 * 13.283781
        ) < 0.01
    );
}

mod common;

const RHO: f64 = 1025.0;

#[test]
fn generated_meshes_are_closed_and_consistent() {
    for (name, m) in [
        ("box", common::closed_box(20.0, 8.0, -3.0, 5.0, 4)),
        (
            "vertical cylinder",
            common::vertical_cylinder(3.0, 24, -2.0, 6.0, 3),
        ),
        (
            "horizontal cylinder",
            common::horizontal_cylinder(2.0, 10.0, 16, 5),
        ),
        ("wigley", common::wigley(100.0, 10.0, 6.25, 3.0, 40, 12)),
    ] {
        let r = m.check();
        assert_eq!(r.inconsistent_edges, 0, "{name}");
        assert_eq!(r.open_edges, 0, "{name}");
        let h = hydrostatics(&m, &Position::default(), Quadrature::Exact).unwrap();
        // Planar panels give three equal volumes; the Wigley's curved quads do not.
        let spread = if name == "wigley" { 1e-3 } else { 1e-9 };
        assert!(
            h.volume > 0.0 && h.volume_spread() < spread,
            "{name}: {:?}",
            h.volumes
        );
    }
}

#[test]
fn box_barge_closed_forms() {
    // 20 × 8 m, draft 5 m, deck 3 m above water: ∇ = LBT, z_b = T/2, BM_T = B²/12T, BM_L = L²/12T.
    let (l, b, t) = (20.0, 8.0, 5.0);
    let m = common::closed_box(l, b, -3.0, t, 4);
    let h = hydrostatics(&m, &Position::default(), Quadrature::Exact).unwrap();
    assert!(rel(h.volume, l * b * t) < 1e-12);
    assert!((h.centre_of_buoyancy.z - t / 2.0).abs() < 1e-12);
    assert!(rel(h.waterplane.area, l * b) < 1e-12);
    assert!(
        rel(
            h.waterplane.transverse_inertia / h.volume,
            b * b / (12.0 * t)
        ) < 1e-12
    );
    assert!(
        rel(
            h.waterplane.longitudinal_inertia / h.volume,
            l * l / (12.0 * t)
        ) < 1e-12
    );
    assert!(rel(h.wetted_area, l * b + 2.0 * (l + b) * t) < 1e-12);
}

#[test]
fn vertical_cylinder_polygon_closed_forms() {
    // Regular N-gon of circumradius R: A = N R² sin(2π/N)/2, I = N R⁴ sin(2π/N)(2 + cos(2π/N))/24.
    let (r, n, t) = (3.0, 24usize, 6.0);
    let m = common::vertical_cylinder(r, n, -2.0, t, 3);
    let h = hydrostatics(&m, &Position::default(), Quadrature::Exact).unwrap();
    let a = std::f64::consts::TAU / n as f64;
    let area = n as f64 * r * r * a.sin() / 2.0;
    let inertia = n as f64 * r.powi(4) * a.sin() * (2.0 + a.cos()) / 24.0;
    assert!(rel(h.waterplane.area, area) < 1e-12);
    assert!(rel(h.volume, area * t) < 1e-12);
    assert!(
        rel(
            h.waterplane.transverse_inertia / h.volume,
            inertia / (area * t)
        ) < 1e-12
    );
    assert!(rel(h.waterplane.longitudinal_inertia, inertia) < 1e-12);
}

/// Area and centroid depth of the lower half of the cylinder's polygonal section
/// (shoelace on the vertices with z ≥ 0, which include the two on the waterline).
fn half_section(r: f64, n: usize) -> (f64, f64) {
    let pts: Vec<(f64, f64)> = (0..=n / 2)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            (r * a.cos(), r * a.sin())
        })
        .collect();
    let (mut area, mut cz) = (0.0, 0.0);
    for i in 0..pts.len() {
        let (y0, z0) = pts[i];
        let (y1, z1) = pts[(i + 1) % pts.len()];
        let c = y0 * z1 - y1 * z0;
        area += c;
        cz += (z0 + z1) * c;
    }
    (area / 2.0, cz / (3.0 * area))
}

#[test]
fn half_immersed_horizontal_cylinder_and_vertices_on_the_waterline() {
    let (r, l, n) = (2.0, 10.0, 16usize);
    let m = common::horizontal_cylinder(r, l, n, 5);
    let h = hydrostatics(&m, &Position::default(), Quadrature::Exact).unwrap();
    let (area, zc) = half_section(r, n);
    assert!(
        rel(h.volume, area * l) < 1e-12,
        "{} vs {}",
        h.volume,
        area * l
    );
    assert!((h.centre_of_buoyancy.z - zc).abs() < 1e-12);
    assert!(rel(h.waterplane.area, 2.0 * r * l) < 1e-12);
    // Vertices and edges exactly on the waterline: a 1e-9 m shift changes every
    // result by O(1e-9) only (no jump from the clipping).
    let shifted = hydrostatics(
        &m,
        &Position {
            z: 1e-9,
            ..Position::default()
        },
        Quadrature::Exact,
    )
    .unwrap();
    assert!((shifted.volume - h.volume).abs() < 1e-6 * 2.0 * r * l);
    assert!((shifted.waterplane.area - h.waterplane.area).abs() < 1e-6);
    assert!(
        (shifted.waterplane.transverse_inertia - h.waterplane.transverse_inertia).abs()
            < 1e-6 * h.waterplane.transverse_inertia
    );
}

#[test]
fn open_top_is_refused_below_its_edge() {
    let m = mesh("mss/tanker/tanker.gdf");
    let err = hydrostatics(
        &m,
        &Position {
            z: 0.5,
            ..Position::default()
        },
        Quadrature::Exact,
    )
    .unwrap_err();
    assert!(err.to_string().contains("open at its top"), "{err}");
    // Rising is fine: less hull is wet.
    assert!(
        hydrostatics(
            &m,
            &Position {
                z: -0.5,
                ..Position::default()
            },
            Quadrature::Exact
        )
        .is_ok()
    );
}

#[test]
fn box_heels_to_the_wall_sided_angle() {
    // tan φ (GM + BM tan²φ / 2) = TCG, the wall-sided formula for a box.
    let (l, b, t, kg, tcg) = (40.0, 10.0, 3.0, 4.0, 0.3);
    let m = common::closed_box(l, b, -4.0, t, 3);
    let bm = b * b / (12.0 * t);
    let gm = t / 2.0 + bm - kg;
    let (mut lo, mut hi) = (0.0f64, 0.5f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid.tan() * (gm + bm * mid.tan().powi(2) / 2.0) < tcg {
            lo = mid
        } else {
            hi = mid
        }
    }
    let mass = RHO * l * b * t;
    let cg = Vector3::new(0.0, tcg, t - kg);
    let eq = find_equilibrium(
        &m,
        mass,
        RHO,
        &cg,
        Position {
            z: -0.9,
            phi: 0.0,
            theta: 0.0,
        },
    )
    .unwrap();
    assert!(
        (eq.position.phi - lo).abs() < 1e-8,
        "{} vs {}",
        eq.position.phi.to_degrees(),
        lo.to_degrees()
    );
    assert!(eq.position.theta.abs() < 1e-9);
}

#[test]
fn wigley_floats_at_its_draft() {
    // Mass ρ 4LBT/9: the draft is T within 1 mm, from a start 30 % deep and 10° heeled.
    let (l, b, t) = (100.0, 10.0, 6.25);
    let m = common::wigley(l, b, t, 4.0, 200, 60);
    let mass = RHO * 4.0 * l * b * t / 9.0;
    let cg = Vector3::new(0.0, 0.0, 0.0);
    let eq = find_equilibrium(
        &m,
        mass,
        RHO,
        &cg,
        Position {
            z: 0.3 * t,
            phi: 10f64.to_radians(),
            theta: 0.0,
        },
    )
    .unwrap();
    assert!(eq.position.z.abs() < 1e-3, "heave {}", eq.position.z);
    assert!(eq.position.phi.abs() < 1e-8 && eq.position.theta.abs() < 1e-8);
}

#[test]
fn submerged_start_still_converges() {
    // A box pushed fully under water comes back up to float at its draft.
    let m = common::closed_box(20.0, 8.0, -3.0, 5.0, 2);
    let mass = RHO * 20.0 * 8.0 * 5.0;
    let eq = find_equilibrium(
        &m,
        mass,
        RHO,
        &Vector3::new(0.0, 0.0, 0.0),
        Position {
            z: 12.0,
            phi: 0.0,
            theta: 0.0,
        },
    )
    .unwrap();
    assert!(eq.position.z.abs() < 1e-9, "{}", eq.position.z);
}

/// Writes a BODY-axes mesh as STL in the z-up convention (x, −y, −z), ASCII or binary.
fn write_stl(m: &Mesh, path: &Path, binary: bool) {
    let tris: Vec<[Vector3<f64>; 3]> = m
        .faces()
        .flat_map(|f| (1..f.len() - 1).map(move |k| [f[0], f[k], f[k + 1]]))
        .map(|t| t.map(|i| i as usize))
        .map(|t| t.map(|i| Vector3::new(m.vertices[i].x, -m.vertices[i].y, -m.vertices[i].z)))
        .collect();
    if binary {
        let plain: Vec<[[f64; 3]; 3]> = tris.iter().map(|t| t.map(|p| [p.x, p.y, p.z])).collect();
        std::fs::write(path, common::binary_stl(&plain)).unwrap();
    } else {
        let mut s = String::from("solid test\n");
        for t in &tris {
            s.push_str("facet normal 0 0 0\n outer loop\n");
            for p in t {
                s.push_str(&format!("  vertex {} {} {}\n", p.x, p.y, p.z));
            }
            s.push_str(" endloop\nendfacet\n");
        }
        s.push_str("endsolid test\n");
        std::fs::write(path, s).unwrap();
    }
}

fn hydro_json(args: &[&str]) -> serde_json::Value {
    let out = assert_cmd::Command::cargo_bin("hydro")
        .unwrap()
        .args(args)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn hull_table_over_drafts_for_a_box_from_stl() {
    // Box 40 × 10 m, keel 6 m down, deck 4 m up: ∇ = LBT, KB = T/2, TPC = ρLB/1e5 t/cm,
    // BM_T = B²/12T, C_b = C_wp = 1 at every draft (ASCII and binary STL alike).
    let dir = tempfile::tempdir().unwrap();
    let m = common::closed_box(40.0, 10.0, -4.0, 6.0, 3);
    for binary in [false, true] {
        let path = dir.path().join(if binary { "b.stl" } else { "a.stl" });
        write_stl(&m, &path, binary);
        let v = hydro_json(&[
            "hull",
            path.to_str().unwrap(),
            "--drafts",
            "2:2:8",
            "--format",
            "json",
        ]);
        let rows = v["rows"].as_array().unwrap();
        assert_eq!(rows.len(), 4);
        let tol = if binary { 1e-6 } else { 1e-12 }; // binary STL stores f32
        for r in rows {
            let t = r["draft_m"].as_f64().unwrap();
            let f = |k: &str| r[k].as_f64().unwrap();
            assert!(rel(f("volume_m3"), 400.0 * t) < tol, "{r}");
            assert!(rel(f("KB_m"), t / 2.0) < tol);
            assert!(rel(f("TPC_t_cm"), 1025.0 * 400.0 / 1e5) < tol);
            assert!(rel(f("BM_T_m"), 100.0 / (12.0 * t)) < tol);
            assert!(rel(f("C_b"), 1.0) < tol && rel(f("C_wp"), 1.0) < tol);
        }
    }
}

#[test]
fn hull_equilibrium_and_restoring_from_the_cli() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("box.stl");
    write_stl(&common::closed_box(40.0, 10.0, -4.0, 3.0, 3), &path, false);
    // Mass of 40 × 10 × 3 m of water: floats at CO's waterline, upright.
    let v = hydro_json(&[
        "hull",
        path.to_str().unwrap(),
        "--mass",
        "1230000",
        "--cg",
        "0,0,-1",
        "--equilibrium",
        "--z",
        "1",
        "--format",
        "json",
    ]);
    assert!(v["position"]["z_m"].as_f64().unwrap().abs() < 1e-9);
    // Fossen's G33 = ρ g L B and G44 = ρ g ∇ GM_T with GM_T = BM_T + z_g − z_b.
    let g = &v["G_SI"];
    assert!(rel(g[2][2].as_f64().unwrap(), 1025.0 * 9.81 * 400.0) < 1e-9);
    let gm_t = 100.0 / 36.0 + (-1.0 - 1.5);
    assert!(rel(g[3][3].as_f64().unwrap(), 1025.0 * 9.81 * 1200.0 * gm_t) < 1e-9);
}

#[test]
fn vessel_file_with_a_mesh_feeds_gm() {
    // With WAMIT's one-point rule the tanker mesh gives GM_T = C44/(m g) of the
    // WAMIT run, 9.982306 m, within 1e-4 relative; exact integration 0.4 % more.
    let dir = tempfile::tempdir().unwrap();
    let base = std::fs::read_to_string("vessels/tanker-mesh.toml").unwrap();
    let mesh_path = std::fs::canonicalize("vessels/mss/tanker/tanker.gdf").unwrap();
    let text = base
        .replace("mss/tanker/tanker.gdf", mesh_path.to_str().unwrap())
        .replace("quadrature = \"exact\"", "quadrature = \"wamit\"");
    let file = dir.path().join("t.toml");
    std::fs::write(&file, text).unwrap();
    let v = hydro_json(&["gm", file.to_str().unwrap(), "--format", "json"]);
    assert!(
        rel(v["GM_T_m"].as_f64().unwrap(), 9.982306) < 1e-4,
        "{}",
        v["GM_T_m"]
    );
    let v = hydro_json(&["gm", "vessels/tanker-mesh.toml", "--format", "json"]);
    let excess = v["GM_T_m"].as_f64().unwrap() / 9.982306 - 1.0;
    assert!(excess > 0.002 && excess < 0.006, "{excess}");
}

#[test]
fn bad_meshes_exit_2_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&str, &[u8], &str); 4] = [
        (
            "short.gdf",
            b"title\n1 9.81\n0 0\n2\n0 0 0 1 0 0 1 1 0 0 1 0\n",
            "file ends early",
        ),
        (
            "text.gdf",
            b"title\n1 9.81\n0 0\n1\n0 0 0 1 0 zero 1 1 0 0 1 0\n",
            "expected a vertex coordinate, got 'zero'",
        ),
        ("bad.stl", b"not a mesh at all", "expected an STL file"),
        ("mesh.obj", b"v 0 0 0", "unknown mesh extension"),
    ];
    for (name, bytes, expected) in cases {
        let p = dir.path().join(name);
        std::fs::write(&p, bytes).unwrap();
        let out = assert_cmd::Command::cargo_bin("hydro")
            .unwrap()
            .arg("hull")
            .arg(&p)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{name}: {stderr}");
        assert!(
            stderr.contains(expected) && stderr.contains(name),
            "{name}: {stderr}"
        );
    }
    // Inconsistent normals: one face of a box turned inside out.
    let b = common::closed_box(4.0, 2.0, -1.0, 1.0, 1);
    let mut faces: Vec<Vec<usize>> = b
        .faces()
        .map(|f| f.iter().map(|&i| i as usize).collect())
        .collect();
    faces[0].reverse();
    let m = Mesh::new(b.vertices.clone(), faces);
    let p = dir.path().join("flipped.stl");
    write_stl(&m, &p, false);
    let out = assert_cmd::Command::cargo_bin("hydro")
        .unwrap()
        .arg("hull")
        .arg(&p)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("inconsistent"));
}
