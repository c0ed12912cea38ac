//! Tanks from their geometry (issue 23): the liquid of a box, a prism and a
//! horizontal cylinder at heel and trim against closed forms and a 2-D
//! polygon clip written here.

use hydro::physics::tanks::{CYLINDER_FACETS, TankShape, liquid_at, tank_mesh};
use nalgebra::Vector3;

/// The centroid (y, z) and area of the part of the convex polygon `section`
/// (y, z; z down) below the level z = c of earth axes heeled by φ: the
/// polygon turned into earth axes (y' = y cos φ − z sin φ, z' = y sin φ +
/// z cos φ), clipped to z' ≥ c (Sutherland–Hodgman), its centroid turned
/// back.
fn clipped(section: &[(f64, f64)], phi: f64, c: f64) -> (f64, f64, f64) {
    let (s, k) = phi.sin_cos();
    let earth: Vec<(f64, f64)> = section
        .iter()
        .map(|&(y, z)| (y * k - z * s, y * s + z * k))
        .collect();
    let mut out = Vec::new();
    for i in 0..earth.len() {
        let (a, b) = (earth[i], earth[(i + 1) % earth.len()]);
        let (ina, inb) = (a.1 >= c, b.1 >= c);
        if ina {
            out.push(a);
        }
        if ina != inb {
            let t = (c - a.1) / (b.1 - a.1);
            out.push((a.0 + t * (b.0 - a.0), c));
        }
    }
    let (mut area, mut cy, mut cz) = (0.0, 0.0, 0.0);
    for i in 0..out.len() {
        let (p, q) = (out[i], out[(i + 1) % out.len()]);
        let cross = p.0 * q.1 - q.0 * p.1;
        area += cross / 2.0;
        cy += (p.0 + q.0) * cross / 6.0;
        cz += (p.1 + q.1) * cross / 6.0;
    }
    let (ey, ez) = (cy / area, cz / area);
    // Back to BODY axes.
    (ey * k + ez * s, -ey * s + ez * k, area.abs())
}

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

/// The level c whose clipped area is `area`, by bisection.
fn level_for(section: &[(f64, f64)], phi: f64, area: f64) -> f64 {
    let (mut lo, mut hi) = (-100.0, 100.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        // A higher level (smaller z') holds more.
        if clipped(section, phi, mid).2 > area {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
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

mod common;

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
    ];
    let tanks = json["tanks"].as_array().unwrap();
    assert_eq!(tanks.len(), 4);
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
}

#[test]
fn bad_tank_shapes_are_refused_naming_the_field() {
    let base = std::fs::read_to_string("vessels/tank-shapes.toml").unwrap();
    let dir = tempfile::tempdir().unwrap();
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
