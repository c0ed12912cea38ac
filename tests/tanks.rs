//! Tanks from their geometry (issue 23): the liquid of a box, a prism and a
//! horizontal cylinder at heel and trim against closed forms and a 2-D
//! polygon clip written here.

use hydro::physics::loading::tanks::{CYLINDER_FACETS, TankShape, liquid_at, tank_mesh};
use nalgebra::Vector3;

mod common;
use common::{clipped, level_for};

/// A box tank's mesh of sizes l × b × h about `centre`.
fn box_mesh(l: f64, b: f64, h: f64, centre: &Vector3<f64>) -> hydro::physics::mesh::Mesh {
    tank_mesh(
        &TankShape::Box {
            length: l,
            breadth: b,
            height: h,
        },
        centre,
    )
    .unwrap()
}

#[test]
fn a_box_tanks_liquid_moves_by_the_closed_form_while_the_surface_meets_neither_lid() {
    // y = b² tan φ/(12 s), z = b² tan² φ/(24 s) (up from s/2 above the
    // bottom), 1e-9, for fillings and heels where s ± (b/2) tan φ stays
    // within the tank's height.
    let (l, b, h) = (12.0, 6.0, 5.0);
    let mesh = box_mesh(l, b, h, &Vector3::zeros());
    let mut cases = 0;
    for s in [1.0, 2.5, 4.0] {
        for deg in [0.0, 2.0, 5.0, 10.0, 20.0, -15.0] {
            let phi = f64::to_radians(deg);
            let rise = 0.5 * b * phi.tan().abs();
            if s - rise < 0.0 || s + rise > h {
                continue;
            }
            cases += 1;
            let liquid = liquid_at(&mesh, l * b * s, phi, 0.0).unwrap();
            let y = b * b * phi.tan() / (12.0 * s);
            let z = h / 2.0 - s / 2.0 - b * b * phi.tan().powi(2) / (24.0 * s);
            assert!(
                (liquid.centroid.y - y).abs() < 1e-9,
                "s {s}, φ {deg}: {}",
                liquid.centroid
            );
            assert!(
                (liquid.centroid.z - z).abs() < 1e-9,
                "s {s}, φ {deg}: {}",
                liquid.centroid
            );
            assert!(liquid.centroid.x.abs() < 1e-9);
            // The free surface: l × b/cos φ, i_T = l (b/cos φ)³/12.
            let width = b / phi.cos();
            assert!((liquid.i_t - l * width.powi(3) / 12.0).abs() < 1e-9 * l * width.powi(3));
        }
    }
    assert!(cases >= 12, "{cases}");
}

#[test]
fn beyond_the_lids_and_in_a_cylinder_the_liquid_is_the_sections_polygon_clip() {
    // Heels where the surface meets the top or the bottom of a box, and a
    // horizontal cylinder (its 180-sided polygon) at any heel: the liquid's
    // centroid is the 2-D clip of the section (written above), 1e-9; the
    // cylinder's also the circular segment's within its facets (3e-4 R).
    let (l, b, h) = (10.0, 6.0, 4.0);
    let box_section = vec![
        (-b / 2.0, -h / 2.0),
        (b / 2.0, -h / 2.0),
        (b / 2.0, h / 2.0),
        (-b / 2.0, h / 2.0),
    ];
    let mesh = box_mesh(l, b, h, &Vector3::zeros());
    for (fill, deg) in [
        (0.2, 30.0),
        (0.8, 40.0),
        (0.5, 60.0),
        (0.1, 75.0),
        (0.95, -50.0),
    ] {
        let phi = f64::to_radians(deg);
        let area = fill * b * h;
        let (y, z, _) = clipped(&box_section, phi, level_for(&box_section, phi, area));
        let liquid = liquid_at(&mesh, area * l, phi, 0.0).unwrap();
        assert!(
            (liquid.centroid.y - y).abs() < 1e-9,
            "{fill} {deg}: {} vs {y}",
            liquid.centroid.y
        );
        assert!(
            (liquid.centroid.z - z).abs() < 1e-9,
            "{fill} {deg}: {} vs {z}",
            liquid.centroid.z
        );
    }
    let r = 1.5;
    let cylinder = tank_mesh(
        &TankShape::HorizontalCylinder {
            diameter: 2.0 * r,
            length: 4.0,
        },
        &Vector3::zeros(),
    )
    .unwrap();
    let n = CYLINDER_FACETS;
    let polygon: Vec<(f64, f64)> = (0..n)
        .map(|k| {
            let t = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
            (r * t.cos(), r * t.sin())
        })
        .collect();
    let polygon_area = n as f64 / 2.0 * r * r * (2.0 * std::f64::consts::PI / n as f64).sin();
    for (fill, deg) in [(0.3, 0.0), (0.5, 25.0), (0.7, -40.0), (0.15, 80.0)] {
        let phi = f64::to_radians(deg);
        let area = fill * polygon_area;
        let (y, z, _) = clipped(&polygon, phi, level_for(&polygon, phi, area));
        let liquid = liquid_at(&cylinder, area * 4.0, phi, 0.0).unwrap();
        assert!((liquid.centroid.y - y).abs() < 1e-9, "{fill} {deg}");
        assert!((liquid.centroid.z - z).abs() < 1e-9, "{fill} {deg}");
        // The circular segment of the same share of the circle: angle α
        // with (α − sin α)/(2π) = fill, centroid 4R sin³(α/2)/(3(α − sin α))
        // from the centre, straight down in earth axes.
        let (mut lo, mut hi) = (0.0, 2.0 * std::f64::consts::PI);
        for _ in 0..200 {
            let a = 0.5 * (lo + hi);
            if (a - a.sin()) / (2.0 * std::f64::consts::PI) < fill {
                lo = a;
            } else {
                hi = a;
            }
        }
        let a = 0.5 * (lo + hi);
        let d = 4.0 * r * (a / 2.0).sin().powi(3) / (3.0 * (a - a.sin()));
        let (ys, zs) = (d * phi.sin(), d * phi.cos());
        assert!(
            (liquid.centroid.y - ys).abs() < 3e-4 * r,
            "{fill} {deg}: {} vs {ys}",
            liquid.centroid.y
        );
        assert!(
            (liquid.centroid.z - zs).abs() < 3e-4 * r,
            "{fill} {deg}: {} vs {zs}",
            liquid.centroid.z
        );
    }
}

#[test]
fn heeled_and_trimmed_the_box_liquid_is_the_wedge_of_a_sloping_plane() {
    // Over a box, a free surface of slopes p = ∂h/∂x and q = ∂h/∂y (depth
    // h = s + p x + q y above the bottom, the plane's normal R(φ, θ)ᵀ e_z
    // in BODY axes, R = R_y(θ) R_x(φ) as Fossen writes it) gives the
    // centroid x = p L²/(12 s), y = q b²/(12 s) and a height above the
    // bottom (s² + p²L²/12 + q²b²/12)/(2s), 1e-9.
    let (l, b, h, s) = (20.0, 8.0, 6.0, 3.0);
    let mesh = box_mesh(l, b, h, &Vector3::new(4.0, -3.0, 2.0));
    for (phi_deg, theta_deg) in [(5.0, 2.0), (-8.0, 3.0), (12.0, -4.0)] {
        let (phi, theta) = (f64::to_radians(phi_deg), f64::to_radians(theta_deg));
        // Earth z (down) in BODY axes: the third row of R = R_y(θ) R_x(φ).
        let n = Vector3::new(
            -theta.sin(),
            theta.cos() * phi.sin(),
            theta.cos() * phi.cos(),
        );
        // The surface n·r = c: its body z is (c − n_x x − n_y y)/n_z, so the
        // depth above the bottom is h = s + (n_x x + n_y y)/n_z.
        let (p, q) = (n.x / n.z, n.y / n.z);
        let liquid = liquid_at(&mesh, l * b * s, phi, theta).unwrap();
        let (x, y) = (p * l * l / (12.0 * s), q * b * b / (12.0 * s));
        let above = (s * s + p * p * l * l / 12.0 + q * q * b * b / 12.0) / (2.0 * s);
        let at = liquid.centroid - Vector3::new(4.0, -3.0, 2.0);
        assert!(
            (at.x - x).abs() < 1e-9,
            "{phi_deg} {theta_deg}: {at} vs {x}"
        );
        assert!(
            (at.y - y).abs() < 1e-9,
            "{phi_deg} {theta_deg}: {at} vs {y}"
        );
        assert!(
            (at.z - (h / 2.0 - above)).abs() < 1e-9,
            "{phi_deg} {theta_deg}: {at}"
        );
    }
}

/// `hydro tanks` JSON of a vessel file.
fn tanks_json(vessel: &str, extra: &[&str]) -> serde_json::Value {
    let mut args = vec!["tanks", vessel, "--format", "json"];
    args.extend_from_slice(extra);
    let (code, json, err) = common::hydro_run(&args);
    assert_eq!(code, Some(0), "{err}");
    json
}

#[test]
fn the_shipped_tanks_hold_their_shapes_volumes_and_fillings() {
    // vessels/tank-shapes.toml: each capacity from its shape's own formula
    // written here (the cylinders' 180-sided polygons: (N/2) R² sin(2π/N)),
    // the prism's by the shoelace formula times its permeability; each
    // filling as given by level, ullage, percent or mass, 1e-9.
    let json = tanks_json("vessels/tank-shapes.toml", &["--step", "0.5"]);
    let n = CYLINDER_FACETS as f64;
    let polygon = |d: f64| n / 2.0 * (d / 2.0).powi(2) * (2.0 * std::f64::consts::PI / n).sin();
    let shoelace: f64 = {
        let s = [
            (-6.0, 2.0),
            (6.0, 2.0),
            (8.0, 0.0),
            (8.0, -2.0),
            (-8.0, -2.0),
            (-8.0, 0.0),
        ];
        (0..6)
            .map(|i| {
                let (p, q): ((f64, f64), (f64, f64)) = (s[i], s[(i + 1) % 6]);
                p.0 * q.1 - q.0 * p.1
            })
            .sum::<f64>()
            .abs()
            / 2.0
    };
    let expected = [
        ("ballast", 20.0 * 16.0 * 2.0),
        ("fuel", polygon(3.0) * 12.0),
        ("water", polygon(4.0) * 4.0),
        ("hold", 0.9 * shoelace * 24.0),
        // 8 m long, 3 m deep, 12 m wide aft narrowing to 6 m forward.
        ("forepeak", 8.0 * 3.0 * (12.0 + 6.0) / 2.0),
    ];
    let tanks = json["tanks"].as_array().unwrap();
    assert_eq!(tanks.len(), 5);
    for (t, (name, capacity)) in tanks.iter().zip(expected) {
        assert_eq!(t["name"], name);
        let c = t["capacity_m3"].as_f64().unwrap();
        assert!(
            (c - capacity).abs() < 1e-9 * capacity,
            "{name}: {c} vs {capacity}"
        );
        let last = t["rows"].as_array().unwrap().last().unwrap().clone();
        assert!((last["volume_m3"].as_f64().unwrap() - capacity).abs() < 1e-9 * capacity);
        assert_eq!(last["ullage_m"], 0.0);
    }
    // The box's free-surface moment: ρ l b³/12 (t·m) while slack.
    let box_row = &tanks[0]["rows"][1];
    let fsm = 1.025 * 20.0 * 16f64.powi(3) / 12.0;
    assert!((box_row["fsm_t_t_m"].as_f64().unwrap() - fsm).abs() < 1e-9 * fsm);
    // The fillings: the fuel's level 1 m is its table's row at 1 m, the
    // water's ullage 1.5 m a column 2.5 m deep, the hold's 300 t at 1025
    // kg/m³, the ballast's 50 %.
    let l =
        hydro::input::vessel_file::load_vessel(std::path::Path::new("vessels/tank-shapes.toml"))
            .unwrap();
    let volume = |k: usize| l.vessel.tanks[k].volume;
    let fuel_at_1 = tanks[1]["rows"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["sounding_m"] == 1.0)
        .unwrap()["volume_m3"]
        .as_f64()
        .unwrap();
    assert!((volume(1) - fuel_at_1).abs() < 1e-9 * fuel_at_1);
    assert!((volume(2) - polygon(4.0) * 2.5).abs() < 1e-9);
    assert!((volume(3) - 300_000.0 / 1025.0).abs() < 1e-9);
    assert!((volume(0) - 320.0).abs() < 1e-9);
    assert!((volume(4) - 0.6 * 216.0).abs() < 1e-9);
}

/// A breadth b(x) from 12 m at x = 40 to 6 m at x = 48: the forepeak's.
fn forepeak_breadth(x: f64) -> f64 {
    12.0 - 6.0 * (x - 40.0) / 8.0
}

/// ∫ f over [40, 48] by Simpson's rule on 800 intervals (exact for the
/// cubics and quartics of the tapered waterplane to round-off).
fn along_forepeak(f: &dyn Fn(f64) -> f64) -> f64 {
    let n = 800;
    let h = 8.0 / n as f64;
    (0..=n)
        .map(|k| {
            let w = if k == 0 || k == n {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            w * f(40.0 + k as f64 * h)
        })
        .sum::<f64>()
        * h
        / 3.0
}

#[test]
fn a_mesh_tank_is_its_shape_whatever_the_file() {
    // The shipped forepeak (a closed GDF, tapered): upright its liquid's
    // centroid, i_T and i_L are the waterplane's integrals of b(x), taken
    // here by Simpson's rule; a box written as a GDF, with its faces
    // turned inward too, and as an STL is the box shape itself at a heel
    // and trim (1e-9).
    let json = tanks_json("vessels/tank-shapes.toml", &["--step", "0.5"]);
    let forepeak = &json["tanks"][4];
    assert_eq!(forepeak["shape"], "mesh");
    let area = along_forepeak(&forepeak_breadth);
    let x_c = along_forepeak(&|x| x * forepeak_breadth(x)) / area;
    let i_t = along_forepeak(&|x| forepeak_breadth(x).powi(3) / 12.0);
    let i_l = along_forepeak(&|x| forepeak_breadth(x) * (x - x_c).powi(2));
    for row in forepeak["rows"].as_array().unwrap() {
        let n = |k: &str| row[k].as_f64().unwrap();
        let s = n("sounding_m");
        assert!((n("volume_m3") - area * s).abs() < 1e-9 * 216.0, "{s}");
        assert!((n("z_m") - (4.0 - s / 2.0)).abs() < 1e-9);
        if s > 0.0 && s < 3.0 {
            assert!((n("lcg_m") - x_c).abs() < 1e-9);
            assert!((n("fsm_t_t_m") - 1.025 * i_t).abs() < 1e-9 * i_t);
            assert!((n("fsm_l_t_m") - 1.025 * i_l).abs() < 1e-9 * i_l);
        }
    }
    // A box tank by shape and by mesh files.
    let dir = tempfile::tempdir().unwrap();
    let base = std::fs::read_to_string("vessels/tank-shapes.toml").unwrap();
    let head = &base[..base.find("[[tank]]").unwrap()];
    let (l, b, h, centre) = (6.0, 4.0, 3.0, Vector3::new(10.0, -2.0, 2.5));
    let mesh = common::closed_box(l, b, centre.z - h / 2.0, centre.z + h / 2.0, 3);
    let moved = hydro::physics::mesh::Mesh::new(
        mesh.vertices
            .iter()
            .map(|v| v + Vector3::new(centre.x, centre.y, 0.0))
            .collect(),
        mesh.faces()
            .map(|f| f.iter().map(|&i| i as usize).collect())
            .collect(),
    );
    let inward = hydro::physics::mesh::Mesh::new(
        moved.vertices.clone(),
        moved
            .faces()
            .map(|f| f.iter().rev().map(|&i| i as usize).collect())
            .collect(),
    );
    std::fs::write(dir.path().join("box.gdf"), common::gdf_text(&moved)).unwrap();
    std::fs::write(dir.path().join("inward.gdf"), common::gdf_text(&inward)).unwrap();
    std::fs::write(dir.path().join("box.stl"), common::stl_bytes(&moved)).unwrap();
    let tank = |body: &str| format!("[[tank]]\nname = \"t\"\npercent = 40.0\n{body}\n");
    let table = |body: &str| {
        let path = dir.path().join("one.toml");
        std::fs::write(&path, format!("{head}{}", tank(body))).unwrap();
        tanks_json(
            path.to_str().unwrap(),
            &["--heel", "25", "--trim", "3", "--step", "0.25"],
        )
    };
    let by_shape = table(&format!(
        "x = {}\ny = {}\nz = {}\nlength = {l}\nbreadth = {b}\nheight = {h}",
        centre.x, centre.y, centre.z
    ));
    for file in ["box.gdf", "inward.gdf", "box.stl"] {
        let by_mesh = table(&format!("shape = \"mesh\"\nmesh = \"{file}\""));
        let (p, q) = (&by_shape["tanks"][0], &by_mesh["tanks"][0]);
        assert!(
            (p["capacity_m3"].as_f64().unwrap() - q["capacity_m3"].as_f64().unwrap()).abs() < 1e-9
        );
        let (p, q) = (p["rows"].as_array().unwrap(), q["rows"].as_array().unwrap());
        assert_eq!(p.len(), q.len(), "{file}");
        for (r, m) in p.iter().zip(q) {
            for k in [
                "volume_m3",
                "lcg_m",
                "tcg_m",
                "z_m",
                "fsm_t_t_m",
                "fsm_l_t_m",
            ] {
                let (x, y) = (r[k].as_f64().unwrap(), m[k].as_f64().unwrap());
                assert!(
                    (x - y).abs() < 1e-9 * x.abs().max(1.0),
                    "{file} {k}: {x} vs {y}"
                );
            }
        }
    }
}

#[test]
fn bad_mesh_tanks_are_refused_naming_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let base = std::fs::read_to_string("vessels/tank-shapes.toml").unwrap();
    let head = &base[..base.find("[[tank]]").unwrap()];
    let mesh = common::closed_box(6.0, 4.0, 1.0, 4.0, 2);
    // One face left out: open.
    let open = hydro::physics::mesh::Mesh::new(
        mesh.vertices.clone(),
        mesh.faces()
            .skip(1)
            .map(|f| f.iter().map(|&i| i as usize).collect())
            .collect(),
    );
    std::fs::write(dir.path().join("open.gdf"), common::gdf_text(&open)).unwrap();
    std::fs::write(dir.path().join("box.gdf"), common::gdf_text(&mesh)).unwrap();
    // Over the faces a tank may have: a box of 60 × 60 × 60 quads a side.
    let fine = common::closed_box(6.0, 4.0, 1.0, 4.0, 60);
    assert!(fine.face_count() > hydro::physics::loading::tanks::TANK_FACES.most);
    std::fs::write(dir.path().join("fine.stl"), common::stl_bytes(&fine)).unwrap();
    for (body, field, says) in [
        (
            "shape = \"mesh\"\nmesh = \"open.gdf\"",
            "tank[0].mesh",
            "open",
        ),
        (
            "shape = \"mesh\"\nmesh = \"fine.stl\"",
            "tank[0].mesh",
            "faces",
        ),
        (
            "shape = \"mesh\"\nmesh = \"none.stl\"",
            "tank[0].mesh",
            "does not exist",
        ),
        ("shape = \"mesh\"", "tank[0].mesh", "missing"),
        (
            "shape = \"mesh\"\nmesh = \"box.gdf\"\nx = 1.0",
            "tank[0].x",
            "coordinates",
        ),
        (
            "shape = \"mesh\"\nmesh = \"box.gdf\"\nheight = 1.0",
            "tank[0].height",
            "mesh",
        ),
        (
            "mesh = \"box.gdf\"\nx = 0.0\ny = 0.0\nz = 2.0\nlength = 2.0\nbreadth = 2.0\nheight = 2.0",
            "tank[0].mesh",
            "takes no",
        ),
        (
            "length = 2.0\nbreadth = 2.0\nheight = 2.0\nx = 0.0\ny = 0.0",
            "tank[0].z",
            "missing",
        ),
    ] {
        let path = dir.path().join("bad.toml");
        std::fs::write(
            &path,
            format!("{head}[[tank]]\nname = \"t\"\npercent = 40.0\n{body}\n"),
        )
        .unwrap();
        let (code, _, err) = common::hydro_run(&["tanks", path.to_str().unwrap()]);
        assert_eq!(code, Some(2), "{body}: {err}");
        assert!(
            err.contains(field) && err.contains(says) && err.trim().lines().count() == 1,
            "{body}: {err}"
        );
    }
}

#[test]
fn bad_tank_shapes_are_refused_naming_the_field() {
    let base = std::fs::read_to_string("vessels/tank-shapes.toml").unwrap();
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("meshes")).unwrap();
    std::fs::copy(
        "vessels/meshes/tank-forepeak.gdf",
        dir.path().join("meshes/tank-forepeak.gdf"),
    )
    .unwrap();
    for (from, to, field) in [
        (
            "permeability = 0.9",
            "permeability = 1.5",
            "tank[3].permeability",
        ),
        (
            "permeability = 0.9",
            "permeability = 0.0",
            "tank[3].permeability",
        ),
        ("diameter = 3.0\n", "", "tank[1].diameter"),
        (
            "section = [[-6.0, 2.0], [6.0, 2.0], [8.0, 0.0], [8.0, -2.0], [-8.0, -2.0], [-8.0, 0.0]]",
            "section = [[-6.0, 2.0], [6.0, 2.0]]",
            "tank[3].shape",
        ),
        ("ullage = 1.5 ", "ullage = 9.0 ", "tank[2].ullage"),
        ("shape = \"prism\"", "shape = \"cone\"", "shape"),
        (
            "level = 1.0 ",
            "capacity = 80.0\nlevel = 1.0 ",
            "tank[1].capacity",
        ),
        // Outside the hull by the shape's own extent: a 14 m cylinder 5 m to
        // port of the centreline in a 20 m beam; the hold's bottom under the
        // keel.
        ("diameter = 4.0", "diameter = 14.0", "tank[2].y"),
        ("z = 2.5", "z = 3.5", "tank[3].z"),
        (
            "length = 20.0\nbreadth = 16.0\nheight = 2.0\n",
            "capacity = 640.0\ni_t = 6826.7\npermeability = 0.5\n",
            "tank[0].permeability",
        ),
    ] {
        assert!(base.contains(from), "{from}");
        let path = dir.path().join("v.toml");
        std::fs::write(&path, base.replacen(from, to, 1)).unwrap();
        let (code, _, err) = common::hydro_run(&["tanks", path.to_str().unwrap()]);
        assert_eq!(code, Some(2), "{to}: {err}");
        assert!(
            err.contains(field) && err.trim().lines().count() == 1,
            "{to}: {err}"
        );
    }
}

#[test]
fn a_loading_conditions_tanks_have_their_tables_too() {
    // The deck-cargo barge's ballast tank (10 × 14 × 1.2 m, its bottom on
    // the keel at the mesh's lowest point, z = 2.5): at 0.6 m, half full,
    // its liquid 0.3 m above the baseline, and ρ l b³/12 of free surface —
    // the condition's own item in `hydro stability`.
    let json = tanks_json("vessels/box-barge-stability.toml", &["--step", "0.3"]);
    let rows = json["tanks"][0]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 5);
    let half = &rows[2];
    let n = |k: &str| half[k].as_f64().unwrap();
    assert!((n("sounding_m") - 0.6).abs() < 1e-12);
    assert!((n("volume_m3") - 84.0).abs() < 1e-9);
    assert!((n("vcg_m") - 0.3).abs() < 1e-12 && (n("z_m") - 2.2).abs() < 1e-12);
    let fsm = 1.025 * 10.0 * 14f64.powi(3) / 12.0;
    assert!((n("fsm_t_t_m") - fsm).abs() < 1e-9 * fsm);
    let (code, stability, err) = common::hydro_run(&[
        "stability",
        "vessels/box-barge-stability.toml",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let item = stability["condition"]
        .as_array()
        .unwrap()
        .iter()
        .find(|i| i["item"] == "tank ballast 1")
        .unwrap()
        .clone();
    assert!((item["mass_t"].as_f64().unwrap() - n("mass_t")).abs() < 1e-9);
    assert!((item["KG_m"].as_f64().unwrap() - n("vcg_m")).abs() < 1e-12);
    assert!((item["FSM_t_m"].as_f64().unwrap() - fsm).abs() < 1e-9 * fsm);
}
