//! Liquids that move (issue 23): in the GZ curve each slack tank's liquid is
//! re-levelled at every heel and trim, its free surface parallel to the sea
//! and its volume kept. Against a 2-D section calculation written here (the
//! hull's section and the tank's, each clipped by its own level), the
//! curve's slope at upright (GM corrected by FSM/Δ), the trim a tank aft of
//! midships gives at free trim, and end to end with `--fsm` and `[stability]
//! fsm`.

mod common;

use common::{clipped, level_for};
use hydro::physics::Vector3;
use hydro::physics::loading::large_angle::{ShiftingLiquid, StabilityCase};
use hydro::physics::loading::tanks::{CYLINDER_FACETS, TankShape, tank_mesh};
use hydro::physics::mesh::Mesh;

const RHO: f64 = 1025.0;

/// A box barge L × B, its deck 2.5 m above CO and keel 2.5 m below, at a
/// draught of 2 m, and one slack tank of `shape` at `centre` holding
/// `volume` m³ of fresh water; the solid mass makes up the displacement,
/// its CG at BODY z `solid_z` and placed in x so that the LCG is `lcg`.
struct Barge {
    mesh: Mesh,
    liquid: ShiftingLiquid,
    mass: f64,
    cg: Vector3<f64>,
    fsm: f64,
    solid: (f64, Vector3<f64>),
}

const L: f64 = 60.0;
const B: f64 = 16.0;

fn barge(shape: TankShape, centre: Vector3<f64>, volume: f64, (lcg, solid_z): (f64, f64)) -> Barge {
    let mesh = common::closed_box(L, B, -2.5, 2.5, 6);
    let density = 1000.0;
    let tank = tank_mesh(&shape, &centre).unwrap();
    let liquid = ShiftingLiquid::new("tank", tank, volume, (density * volume, density)).unwrap();
    let solid_mass = RHO * L * B * 2.0 - liquid.mass;
    let mass = solid_mass + liquid.mass;
    let solid = Vector3::new(
        (lcg * mass - liquid.mass * liquid.upright.x) / solid_mass,
        0.0,
        solid_z,
    );
    let cg = (solid * solid_mass + liquid.upright * liquid.mass) / mass;
    Barge {
        mesh,
        fsm: liquid.free_surface_moment,
        liquid,
        mass,
        cg,
        solid: (solid_mass, solid),
    }
}

impl Barge {
    fn case<'a>(&'a self, liquids: &'a [ShiftingLiquid]) -> StabilityCase<'a> {
        StabilityCase {
            mesh: &self.mesh,
            mass: self.mass,
            rho: RHO,
            cg: self.cg,
            free_surface_moment: self.fsm,
            liquids,
            lost: &[],
        }
    }
}

/// Earth y of a BODY (y, z) at heel φ.
fn earth_y((y, z): (f64, f64), phi: f64) -> f64 {
    y * phi.cos() - z * phi.sin()
}

/// GZ of the barge at heel φ by sections: the hull's section sunk to hold
/// Δ/(ρ L), the tank's section (a prism along x) levelled to hold its
/// liquid's area, G the solid's and the liquid's, all in earth y.
fn gz_by_sections(barge: &Barge, tank_section: &[(f64, f64)], tank_length: f64, phi: f64) -> f64 {
    let hull = [
        (-B / 2.0, -2.5),
        (B / 2.0, -2.5),
        (B / 2.0, 2.5),
        (-B / 2.0, 2.5),
    ];
    let area = barge.mass / (RHO * L);
    let c = level_for(&hull, phi, area);
    let (yb, zb, a) = clipped(&hull, phi, c);
    assert!((a - area).abs() < 1e-9 * area);
    let liquid_area = barge.liquid.volume / tank_length;
    let cl = level_for(tank_section, phi, liquid_area);
    let (yl, zl, al) = clipped(tank_section, phi, cl);
    assert!((al - liquid_area).abs() < 1e-9 * liquid_area);
    let (ms, s) = barge.solid;
    let yg =
        (ms * earth_y((s.y, s.z), phi) + barge.liquid.mass * earth_y((yl, zl), phi)) / barge.mass;
    earth_y((yb, zb), phi) - yg
}

fn rectangle(y: f64, z: f64, b: f64, h: f64) -> Vec<(f64, f64)> {
    vec![
        (y - b / 2.0, z - h / 2.0),
        (y + b / 2.0, z - h / 2.0),
        (y + b / 2.0, z + h / 2.0),
        (y - b / 2.0, z + h / 2.0),
    ]
}

#[test]
fn the_gz_curve_with_liquid_re_levelled_is_the_sections_calculation() {
    // Box tanks across the whole breadth and off the centreline, shallow and
    // deep fillings: the surface meets the lids early and late. The hull is
    // a prism, its tank one too, at midships: she heels without trimming,
    // and each heel is a 2-D problem.
    let heels: Vec<f64> = (0..=70)
        .step_by(5)
        .map(|d| (d as f64).to_radians())
        .collect();
    let mut largest_shift = 0.0f64;
    for (b_t, y_t, h_t, fill) in [
        (14.0, 0.0, 1.2, 0.5),
        (14.0, 0.0, 1.2, 0.1),
        (6.0, 3.0, 3.0, 0.7),
        (8.0, -3.5, 2.0, 0.35),
    ] {
        let (l_t, z_t) = (12.0, 2.5 - h_t / 2.0);
        let shape = TankShape::Box {
            length: l_t,
            breadth: b_t,
            height: h_t,
        };
        let b = barge(
            shape,
            Vector3::new(0.0, y_t, z_t),
            l_t * b_t * h_t * fill,
            (0.0, -0.5),
        );
        let section = rectangle(y_t, z_t, b_t, h_t);
        let liquids = [b.liquid.clone()];
        let points = b.case(&liquids).curve(&heels).unwrap();
        for p in &points {
            let expected = gz_by_sections(&b, &section, l_t, p.heel);
            assert!(
                (p.gz_corrected - expected).abs() < 1e-9,
                "b {b_t} fill {fill} at {:.0}°: {} vs {expected}",
                p.heel.to_degrees(),
                p.gz_corrected
            );
            assert!(p.solution.position.theta.abs() < 1e-10);
            largest_shift = largest_shift.max((p.gz_corrected - p.gz_fsm).abs());
        }
    }
    // The two methods differ, so the test tells them apart.
    assert!(largest_shift > 0.05, "{largest_shift}");
}

#[test]
fn a_horizontal_cylinders_liquid_is_its_polygons_clip_in_the_curve() {
    // The tank's mesh is a regular 180-gon extruded along x; the test clips
    // the same polygon.
    let (d, l_t, centre) = (3.0, 10.0, Vector3::new(0.0, 2.0, 0.5));
    let polygon: Vec<(f64, f64)> = (0..CYLINDER_FACETS)
        .map(|k| {
            let t = 2.0 * std::f64::consts::PI * k as f64 / CYLINDER_FACETS as f64;
            (centre.y + 0.5 * d * t.cos(), centre.z + 0.5 * d * t.sin())
        })
        .collect();
    let full = clipped(&polygon, 0.0, -1e6).2 * l_t;
    let shape = TankShape::HorizontalCylinder {
        diameter: d,
        length: l_t,
    };
    for fill in [0.2, 0.5, 0.85] {
        let b = barge(shape.clone(), centre, fill * full, (0.0, -0.5));
        let liquids = [b.liquid.clone()];
        let heels: Vec<f64> = (0..=60)
            .step_by(10)
            .map(|d| (d as f64).to_radians())
            .collect();
        for p in b.case(&liquids).curve(&heels).unwrap() {
            let expected = gz_by_sections(&b, &polygon, l_t, p.heel);
            assert!(
                (p.gz_corrected - expected).abs() < 1e-9,
                "fill {fill} at {:.0}°: {} vs {expected}",
                p.heel.to_degrees(),
                p.gz_corrected
            );
        }
    }
}

#[test]
fn the_curves_slope_at_upright_is_gm_corrected_by_the_free_surface() {
    // dGZ/dφ at 0 with the liquid moving is GM₀ − FSM/Δ: for the box barge
    // KB + BM − KG − ρ_t i_T/Δ, i_T = l b³/12.
    let (l_t, b_t, h_t) = (12.0, 10.0, 2.0);
    let shape = TankShape::Box {
        length: l_t,
        breadth: b_t,
        height: h_t,
    };
    let b = barge(
        shape,
        Vector3::new(0.0, 0.0, 1.5),
        l_t * b_t * 0.8,
        (0.0, -0.5),
    );
    let liquids = [b.liquid.clone()];
    let phi = 1e-4;
    let p = b.case(&liquids).at(phi, Default::default()).unwrap();
    let draft = b.mass / (RHO * L * B);
    let kg = 2.5 - b.cg.z;
    let fsc = 1000.0 * l_t * b_t.powi(3) / 12.0 / b.mass;
    let gm = draft / 2.0 + B * B / (12.0 * draft) - kg - fsc;
    assert!(
        (p.gz_corrected / phi - gm).abs() < 1e-6 * gm,
        "{} vs {gm}",
        p.gz_corrected / phi
    );
    assert!((b.fsm / b.mass - fsc).abs() < 1e-12 * fsc);
}

#[test]
fn a_tank_aft_of_midships_trims_her_by_its_liquids_shift() {
    // Upright, a box tank at x = −15 whose liquid runs aft as she trims by
    // the stern: the free trim balances x_B and x_G in earth axes, each
    // computed here from a profile (x, z) clipped at the trim. In the clip's
    // coordinates u = −x, so that its turn by θ is R_y(θ).
    let (l_t, b_t, h_t, x_t) = (10.0, 14.0, 1.2, -15.0);
    let shape = TankShape::Box {
        length: l_t,
        breadth: b_t,
        height: h_t,
    };
    let z_t = 2.5 - h_t / 2.0;
    let b = barge(
        shape,
        Vector3::new(x_t, 0.0, z_t),
        l_t * b_t * h_t * 0.5,
        (0.8, -0.5),
    );
    let hull = rectangle(0.0, 0.0, L, 5.0);
    let tank = rectangle(-x_t, z_t, l_t, h_t);
    let balance = |theta: f64, moving: bool| {
        let c = level_for(&hull, theta, b.mass / (RHO * B));
        let (ub, zb, _) = clipped(&hull, theta, c);
        let (ms, s) = b.solid;
        let (ul, zl) = if moving {
            let cl = level_for(&tank, theta, l_t * h_t * 0.5);
            let (u, z, _) = clipped(&tank, theta, cl);
            (u, z)
        } else {
            (-b.liquid.upright.x, b.liquid.upright.z)
        };
        // Earth x = −(u cos θ − z sin θ).
        let earth_x = |(u, z): (f64, f64)| -earth_y((u, z), theta);
        let xg = (ms * earth_x((-s.x, s.z)) + b.liquid.mass * earth_x((ul, zl))) / b.mass;
        earth_x((ub, zb)) - xg
    };
    let solve = |moving: bool| {
        let (mut lo, mut hi) = (-0.2, 0.2);
        assert!(balance(lo, moving).signum() != balance(hi, moving).signum());
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if balance(mid, moving).signum() == balance(lo, moving).signum() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    };
    let liquids = [b.liquid.clone()];
    let moved = b.case(&liquids).upright().unwrap();
    let frozen = b.case(&[]).upright().unwrap();
    let (expected_moving, expected_frozen) = (solve(true), solve(false));
    let theta = moved.solution.position.theta;
    assert!(
        (theta - expected_moving).abs() < 1e-10,
        "{theta} vs {expected_moving}"
    );
    assert!((frozen.solution.position.theta - expected_frozen).abs() < 1e-10);
    // The liquid's shift is what moves her: not lost in the tolerance.
    assert!((expected_moving - expected_frozen).abs() > 1e-5);
}

/// `hydro stability VESSEL ARGS --format json`.
fn stability(vessel: &str, args: &[&str]) -> (Option<i32>, serde_json::Value, String) {
    let mut all = vec!["stability", vessel, "--format", "json"];
    all.extend_from_slice(args);
    common::hydro_run(&all)
}

/// The shipped barge written to a temporary folder with `edit` applied.
fn barge_file(dir: &std::path::Path, edit: &dyn Fn(String) -> String) -> String {
    let mesh = std::fs::canonicalize("vessels/meshes/box-barge.gdf").unwrap();
    let text = std::fs::read_to_string("vessels/box-barge-stability.toml")
        .unwrap()
        .replace("meshes/box-barge.gdf", mesh.to_str().unwrap());
    let path = dir.join("barge.toml");
    std::fs::write(&path, edit(text)).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn the_method_is_chosen_by_fsm_and_the_codes_is_gz_less_fsm_sin_phi() {
    let vessel = "vessels/box-barge-stability.toml";
    let (code, shift, _) = stability(vessel, &[]);
    assert_eq!(code, Some(0));
    assert_eq!(shift["free_surface"], "shift");
    assert_eq!(
        shift["shifted_liquids"],
        serde_json::json!(["tank ballast 1"])
    );
    let (code, by_code, _) = stability(vessel, &["--fsm", "code"]);
    assert_eq!(code, Some(1));
    assert_eq!(by_code["free_surface"], "code");
    assert_eq!(by_code["shifted_liquids"], serde_json::json!([]));
    let fsc = by_code["summary"]["FSC_m"].as_f64().unwrap();
    let rows = |v: &serde_json::Value| v["gz_curve"].as_array().unwrap().clone();
    let mut differ = 0.0f64;
    for (s, c) in rows(&shift).iter().zip(rows(&by_code)) {
        let n = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap();
        let phi = n(s, "heel_deg").to_radians();
        // The Code's column: GZ − FSM sin φ/Δ in both runs; judged in the
        // code run, beside the judged shift in the other.
        for v in [s, &c] {
            assert!((n(v, "GZ_fsm_m") - (n(v, "GZ_m") - fsc * phi.sin())).abs() < 1e-12);
        }
        assert_eq!(n(&c, "GZ_corrected_m"), n(&c, "GZ_fsm_m"));
        assert!((n(s, "GZ_m") - n(&c, "GZ_m")).abs() < 1e-12);
        differ = differ.max((n(s, "GZ_corrected_m") - n(&c, "GZ_corrected_m")).abs());
    }
    assert!(differ > 0.1, "{differ}");
    // GM is corrected by FSM/Δ whichever the method, at the upright
    // position each finds: with the liquid re-levelled she trims a little
    // further by the stern (its shift aft), which moves I_T by 3e-7 m.
    for v in [&shift, &by_code] {
        let n = |k: &str| v["summary"][k].as_f64().unwrap();
        assert!((n("GM_corrected_m") - (n("GM_solid_m") - fsc)).abs() < 1e-12);
    }
    let gm = |v: &serde_json::Value| v["summary"]["GM_corrected_m"].as_f64().unwrap();
    assert!((gm(&shift) - gm(&by_code)).abs() < 1e-6);
    // The file's [stability] fsm = "code" is the flag, and the flag wins.
    let dir = tempfile::tempdir().unwrap();
    let file = barge_file(dir.path(), &|t| t + "\n[stability]\nfsm = \"code\"\n");
    let (code, from_file, _) = stability(&file, &[]);
    assert_eq!(code, Some(1));
    assert_eq!(from_file["gz_curve"], by_code["gz_curve"]);
    let (_, flag_wins, _) = stability(&file, &["--fsm", "shift"]);
    assert_eq!(flag_wins["gz_curve"], shift["gz_curve"]);
}

#[test]
fn a_tank_without_a_shape_keeps_its_moment_and_bad_methods_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    // The ballast tank by capacity and i_t alone: nothing to re-level.
    let file = barge_file(dir.path(), &|t| {
        t.replace(
            "length = 10.0\nbreadth = 14.0\nheight = 1.2\n",
            "capacity = 168.0\ni_t = 2286.6666666666665\n",
        )
    });
    let (code, v, err) = stability(&file, &[]);
    assert!(matches!(code, Some(0) | Some(1)), "{err}");
    assert!(err.contains("no shape given for tank ballast 1"), "{err}");
    assert_eq!(v["shifted_liquids"], serde_json::json!([]));
    for row in v["gz_curve"].as_array().unwrap() {
        assert_eq!(row["GZ_corrected_m"], row["GZ_fsm_m"]);
    }
    for (edit, needle) in [
        ("\n[stability]\nfsm = \"actual\"\n", "stability.fsm"),
        ("\n[stability]\nmethod = \"code\"\n", "method"),
    ] {
        let file = barge_file(dir.path(), &|t| t + edit);
        let (code, _, err) = stability(&file, &[]);
        assert_eq!(code, Some(2), "{err}");
        assert!(err.contains(needle) && err.lines().count() == 1, "{err}");
    }
    let (code, _, err) = stability("vessels/box-barge-stability.toml", &["--fsm", "moments"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("--fsm"), "{err}");
}

#[test]
fn a_mesh_tank_moves_in_the_curve_as_its_shape_does() {
    // The barge's ballast tank (10 × 14 × 1.2 m at x = −10, z = 1.9) as a
    // closed GDF: the same report, the liquid re-levelled from the mesh.
    let dir = tempfile::tempdir().unwrap();
    let mesh = common::closed_box(10.0, 14.0, 1.3, 2.5, 3);
    let moved = Mesh::new(
        mesh.vertices
            .iter()
            .map(|v| v + Vector3::new(-10.0, 0.0, 0.0))
            .collect(),
        mesh.faces()
            .map(|f| f.iter().map(|&i| i as usize).collect())
            .collect(),
    );
    std::fs::write(dir.path().join("ballast.gdf"), common::gdf_text(&moved)).unwrap();
    let file = barge_file(dir.path(), &|t| {
        t.replace(
            "x = -10.0\ny = 0.0\nz = 1.9\nlength = 10.0\nbreadth = 14.0\nheight = 1.2\n",
            "shape = \"mesh\"\nmesh = \"ballast.gdf\"\n",
        )
    });
    let (code, by_mesh, err) = stability(&file, &[]);
    assert_eq!(code, Some(0), "{err}");
    let (_, by_shape, _) = stability("vessels/box-barge-stability.toml", &[]);
    let (a, b) = (
        common::json_numbers(&by_shape["gz_curve"]),
        common::json_numbers(&by_mesh["gz_curve"]),
    );
    assert_eq!(a.len(), b.len());
    for ((p, x), (_, y)) in a.iter().zip(&b) {
        assert!((x - y).abs() < 1e-9, "{p}: {x} vs {y}");
    }
    // Outside the hull wholly: the same box 40 m further aft (issue 33: one
    // partly outside is cut to the hull, tests/hull_spaces.rs).
    let far = Mesh::new(
        moved
            .vertices
            .iter()
            .map(|v| v + Vector3::new(-40.0, 0.0, 0.0))
            .collect(),
        moved
            .faces()
            .map(|f| f.iter().map(|&i| i as usize).collect())
            .collect(),
    );
    std::fs::write(dir.path().join("ballast.gdf"), common::gdf_text(&far)).unwrap();
    let (code, _, err) = stability(&file, &[]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("tank[0]") && err.contains("wholly outside the hull"),
        "{err}"
    );
}

#[test]
fn a_listed_condition_floats_where_the_shifted_curve_vanishes() {
    // A solid weight off the centreline lists her; the slack tank's liquid
    // runs to the low side and lists her further. The free floating
    // position (rounds of the 3-DOF equilibrium, the liquid moved each
    // round) lies where the curve with the liquid re-levelled is zero, and
    // beyond where the frozen liquid's curve is.
    use hydro::physics::loading::large_angle::{FreeSurface, LoadItem, StabilityRequest, analyse};
    use hydro::physics::mesh::hull_datum;
    let shape = TankShape::Box {
        length: 12.0,
        breadth: 14.0,
        height: 1.5,
    };
    let b = barge(
        shape,
        Vector3::new(0.0, 0.0, 1.75),
        12.0 * 14.0 * 0.6,
        (0.0, -0.5),
    );
    let (ms, s) = b.solid;
    let items = [
        LoadItem {
            name: "solid".into(),
            mass: ms,
            centre: s + Vector3::new(0.0, 0.4, 0.0),
            free_surface_moments: [0.0; 2],
        },
        LoadItem {
            name: "tank".into(),
            mass: b.liquid.mass,
            centre: b.liquid.upright,
            free_surface_moments: [b.fsm, 0.0],
        },
    ];
    let liquids = [ShiftingLiquid {
        name: "tank".into(),
        ..b.liquid.clone()
    }];
    let heels: Vec<f64> = (0..=30).map(|d| (d as f64).to_radians()).collect();
    let run = |free_surface| {
        analyse(&StabilityRequest {
            mesh: &b.mesh,
            rho: RHO,
            g: 9.81,
            datum: hull_datum(&b.mesh, None, None).unwrap(),
            items: &items,
            liquids: &liquids,
            free_surface,
            openings: &[],
            wind: None,
            heels: &heels,
            criteria: &hydro::physics::loading::large_angle::is_code_2008(),
        })
        .unwrap()
    };
    let (shift, code) = (run(FreeSurface::Shift), run(FreeSurface::Code));
    let cg = (s + Vector3::new(0.0, 0.4, 0.0)) * (ms / b.mass)
        + b.liquid.upright * (b.liquid.mass / b.mass);
    let case = StabilityCase {
        cg,
        ..b.case(&liquids)
    };
    let phi = shift.floating.position.phi;
    let p = case.at(phi, shift.floating.position).unwrap();
    assert!(
        p.gz_corrected.abs() < 1e-9,
        "GZ {} at {}°",
        p.gz_corrected,
        phi.to_degrees()
    );
    let frozen = code.floating.position.phi;
    assert!(
        phi > frozen + 1e-3,
        "{} vs {}",
        phi.to_degrees(),
        frozen.to_degrees()
    );
    assert!(case.at(frozen, code.floating.position).unwrap().gz.abs() < 1e-9);
}
