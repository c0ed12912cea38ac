//! Damage stability (issue 23) by the lost-buoyancy method, against closed
//! forms (a box barge with a midship compartment), the added-weight method
//! at every heel, a 2-D section calculation for an off-centre compartment,
//! the criteria on hand-computed curves, and bad input.

mod common;

use common::clipped;
use hydro::physics::Vector3;
use hydro::physics::loading::damage::{
    DamageRequest, Residual, ShipType, assess, marpol_28_6, residual, solas_7_2,
};
use hydro::physics::loading::large_angle::{GzCurve, LostBuoyancy, StabilityCase};
use hydro::physics::mesh::{Mesh, Quadrature, hull_datum, hydrostatics};

const RHO: f64 = 1025.0;
const L: f64 = 60.0;
const B: f64 = 12.0;
const T: f64 = 3.0;
/// The box's deck and keel (BODY z): 8 m deep, 3 m draught intact.
const TOP: f64 = -5.0;
const BOTTOM: f64 = 3.0;

fn hull() -> Mesh {
    common::closed_box(L, B, TOP, BOTTOM, 4)
}

fn request<'a>(mesh: &'a Mesh, kg: f64, lost: &'a [LostBuoyancy]) -> DamageRequest<'a> {
    DamageRequest {
        mesh,
        rho: RHO,
        datum: hull_datum(mesh, None, None).unwrap(),
        mass: RHO * L * B * T,
        cg: Vector3::new(0.0, 0.0, BOTTOM - kg),
        free_surface_moment: 0.0,
        liquids: &[],
        openings: &[],
        ship: ShipType::Cargo,
        lost,
    }
}

fn compartment(lo: Vector3<f64>, hi: Vector3<f64>, mu: f64) -> LostBuoyancy {
    LostBuoyancy {
        name: "c".into(),
        mesh: Mesh::cuboid(lo, hi),
        permeability: mu,
    }
}

#[test]
fn a_midship_compartment_sinks_the_box_by_the_closed_forms() {
    // δT = μ l T/(L − μ l); ∇ unchanged; KB' = (T + δT)/2, BM' = (L − μ l)
    // B³/(12 ∇), GM' = KB' + BM' − KG; upright, level.
    let mesh = hull();
    for (l, mu) in [(10.0, 1.0), (10.0, 0.85), (18.0, 0.6)] {
        let lost = [compartment(
            Vector3::new(-l / 2.0, -B / 2.0, TOP),
            Vector3::new(l / 2.0, B / 2.0, BOTTOM),
            mu,
        )];
        let kg = 4.0;
        let a = assess(&request(&mesh, kg, &lost)).unwrap();
        let e = a.equilibrium.as_ref().unwrap();
        let sinkage = mu * l * T / (L - mu * l);
        let volume = L * B * T;
        let gm = (T + sinkage) / 2.0 + (L - mu * l) * B.powi(3) / (12.0 * volume) - kg;
        let d = a.draughts.unwrap();
        assert!(
            (d.mean - (T + sinkage)).abs() < 1e-9,
            "{l} {mu}: {}",
            d.mean
        );
        assert!(d.trim.abs() < 1e-9 && e.heel.abs() < 1e-12);
        assert!(
            (a.gm.unwrap() - gm).abs() < 1e-9,
            "{} vs {gm}",
            a.gm.unwrap()
        );
        assert!((e.solution.hydrostatics.volume - volume).abs() < 1e-9 * volume);
    }
}

#[test]
fn lost_buoyancy_and_added_weight_right_her_alike_at_every_heel() {
    // An off-centre compartment aft of midships, 85 % permeable. At each
    // heel the lost-buoyancy position is also the added-weight method's:
    // the intact hull there carries Δ plus the water ρ μ V_c at its
    // centroid, with B and that G on one vertical in x, and the righting
    // moment (Δ + w)(y_B − y_G') is Δ GZ.
    let mesh = hull();
    let lost = [compartment(
        Vector3::new(-20.0, 1.0, -1.0),
        Vector3::new(-8.0, 6.0, BOTTOM),
        0.85,
    )];
    let req = request(&mesh, 4.5, &lost);
    let case = StabilityCase {
        mesh: &mesh,
        mass: req.mass,
        rho: RHO,
        cg: req.cg,
        free_surface_moment: 0.0,
        liquids: &[],
        lost: &lost,
    };
    let heels: Vec<f64> = (0..=60)
        .step_by(5)
        .map(|d| (d as f64).to_radians())
        .collect();
    for p in case.curve(&heels).unwrap() {
        let at = p.solution.position;
        let intact = hydrostatics(&mesh, &at, Quadrature::Exact).unwrap();
        let water = hydrostatics(&lost[0].mesh, &at, Quadrature::Exact).unwrap();
        let w = RHO * 0.85 * water.volume;
        let g = p.solution.cg_earth;
        let total = req.mass + w;
        assert!((RHO * intact.volume - total).abs() < 1e-9 * total);
        let g_added = (g * req.mass + water.centre_of_buoyancy * w) / total;
        assert!((intact.centre_of_buoyancy.x - g_added.x).abs() < 1e-9 * L);
        let moment_added = total * (intact.centre_of_buoyancy.y - g_added.y);
        assert!(
            (moment_added - req.mass * p.gz).abs() < 1e-9 * req.mass * B,
            "{:.0}°: {moment_added} vs {}",
            p.heel.to_degrees(),
            req.mass * p.gz
        );
    }
}

#[test]
fn an_off_centre_compartment_heels_her_as_the_sections_calculation() {
    // A wing compartment the whole length, 1 or 1.5 m wide: every
    // section is alike and she heels without trimming. The test solves the
    // section: the hull's and the compartment's polygons clipped at one
    // level, the level by bisection on the net area Δ/(ρ L), the heel by
    // bisection on y_B − y_G in earth axes.
    let mesh = hull();
    for (y1, mu) in [(5.0, 1.0), (4.5, 0.95)] {
        let lost = [compartment(
            Vector3::new(-L / 2.0, y1, TOP),
            Vector3::new(L / 2.0, B / 2.0, BOTTOM),
            mu,
        )];
        let kg = 2.5;
        let a = assess(&request(&mesh, kg, &lost)).unwrap();
        let heel = a.equilibrium.as_ref().unwrap().heel;
        let hull_section = [
            (-B / 2.0, TOP),
            (B / 2.0, TOP),
            (B / 2.0, BOTTOM),
            (-B / 2.0, BOTTOM),
        ];
        let wing = [(y1, TOP), (B / 2.0, TOP), (B / 2.0, BOTTOM), (y1, BOTTOM)];
        let net = |phi: f64, c: f64| {
            let (yh, zh, ah) = clipped(&hull_section, phi, c);
            let (yw, zw, aw) = clipped(&wing, phi, c);
            let area = ah - mu * aw;
            let y = (yh * ah - mu * yw * aw) / area;
            let z = (zh * ah - mu * zw * aw) / area;
            (area, y * phi.cos() - z * phi.sin())
        };
        let gz = |phi: f64| {
            let target = T * B;
            let (mut lo, mut hi) = (-20.0, 20.0);
            for _ in 0..200 {
                let m = 0.5 * (lo + hi);
                if net(phi, m).0 > target {
                    lo = m;
                } else {
                    hi = m;
                }
            }
            let zg = BOTTOM - kg;
            net(phi, 0.5 * (lo + hi)).1 - (-zg * phi.sin())
        };
        let (mut lo, mut hi) = (0.0, 40f64.to_radians());
        assert!(gz(lo) < 0.0 && gz(hi) > 0.0);
        for _ in 0..200 {
            let m = 0.5 * (lo + hi);
            if gz(m) < 0.0 {
                lo = m;
            } else {
                hi = m;
            }
        }
        let expected = 0.5 * (lo + hi);
        assert!(
            (heel - expected).abs() < 1e-9,
            "y1 {y1}: {} vs {}",
            heel.to_degrees(),
            expected.to_degrees()
        );
    }
}

/// A residual lever r(ψ) = a sin(k (ψ − ψ_e)) beyond ψ_e, sampled every
/// 0.25° from 0 to 60°.
fn sine_residual(a: f64, k: f64, psi_e: f64) -> GzCurve {
    let angles: Vec<f64> = (0..=240).map(|i| (i as f64 * 0.25).to_radians()).collect();
    let levers = angles
        .iter()
        .map(|&p| a * (k * (p - psi_e)).sin())
        .collect();
    GzCurve::new(angles, levers).unwrap()
}

#[test]
fn the_criteria_on_hand_computed_curves() {
    // r = 0.2 sin(6(ψ − ψ_e)): it vanishes 30° beyond ψ_e, is largest
    // (0.2 m) 15° beyond it, and its area over the first 20° is
    // (0.2/6)(1 − cos 120°) = 0.05 m·rad.
    let rad = f64::to_radians;
    let psi_e = rad(10.0);
    let r = residual(&sine_residual(0.2, 6.0, psi_e), psi_e, None);
    assert!(
        (r.range - rad(30.0)).abs() < 1e-6,
        "{}",
        r.range.to_degrees()
    );
    assert!((r.gz_max - 0.2).abs() < 1e-6 && (r.angle_of_gz_max - rad(25.0)).abs() < 1e-3);
    assert!((r.area_20 - 0.05).abs() < 1e-6, "{}", r.area_20);
    assert!((r.gz_max_20 - 0.2).abs() < 1e-6);
    let rows = marpol_28_6(&r, Some(0.5), false);
    assert!(rows.iter().all(|x| x.pass == Some(true)), "{rows:?}");
    // Flooding 12° beyond: the range is 12°, the area to there
    // (0.2/6)(1 − cos 72°), the largest lever 0.2 sin 72°.
    let f = residual(
        &sine_residual(0.2, 6.0, psi_e),
        psi_e,
        Some(psi_e + rad(12.0)),
    );
    assert!((f.range - rad(12.0)).abs() < 1e-12);
    assert!((f.area_20 - 0.2 / 6.0 * (1.0 - rad(72.0).cos())).abs() < 1e-6);
    assert!((f.gz_max - 0.2 * rad(72.0).sin()).abs() < 1e-6);
    let rows = marpol_28_6(&f, Some(0.5), false);
    let failed: Vec<&str> = rows
        .iter()
        .filter(|x| x.pass == Some(false))
        .map(|x| x.text.as_str())
        .collect();
    assert_eq!(failed, ["residual range beyond equilibrium"]);
    // An opening under the final waterline; a heel of 27° with the deck
    // edge immersed (limit 25°) and not (30°).
    let at = |heel: f64| Residual {
        equilibrium: rad(heel),
        ..r
    };
    assert_eq!(marpol_28_6(&r, Some(-0.01), false)[0].pass, Some(false));
    assert_eq!(marpol_28_6(&r, None, false)[0].pass, None);
    assert_eq!(marpol_28_6(&at(27.0), None, true)[1].pass, Some(false));
    assert_eq!(marpol_28_6(&at(27.0), None, false)[1].pass, Some(true));
    // SOLAS 7-2: GZ_max 0.2 and range 30° are capped at 0.12 m and 16°;
    // K = 1 at or below θ_min, √((θ_max − θ_e)/(θ_max − θ_min)) between,
    // 0 at or above θ_max (cargo 25°/30°, passenger 7°/15°).
    assert!((solas_7_2(&r, ShipType::Cargo).0 - 1.0).abs() < 1e-12);
    let (s, k) = solas_7_2(&at(27.0), ShipType::Cargo);
    assert!((k - 0.6f64.sqrt()).abs() < 1e-12 && (s - k).abs() < 1e-12);
    assert_eq!(solas_7_2(&at(27.0), ShipType::Passenger), (0.0, 0.0));
    let (s, k) = solas_7_2(&at(10.0), ShipType::Passenger);
    assert!((k - (5.0f64 / 8.0).sqrt()).abs() < 1e-12 && (s - k).abs() < 1e-12);
    // Below the caps: s = [(GZ_max/0.12)(range/16)]^¼.
    let small = Residual {
        gz_max: 0.06,
        range: rad(8.0),
        ..r
    };
    assert!((solas_7_2(&small, ShipType::Cargo).0 - 0.25f64.powf(0.25)).abs() < 1e-12);
}

/// `hydro damage ARGS --format json`.
fn damage(args: &[&str]) -> (Option<i32>, serde_json::Value, String) {
    let mut all = vec!["damage"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--format", "json"]);
    common::hydro_run(&all)
}

#[test]
fn the_shipped_cases_gate_ci_and_each_can_be_chosen() {
    let (code, v, err) = damage(&["vessels/barge-damage.toml"]);
    assert_eq!(code, Some(1), "{err}");
    let cases = v["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 5);
    let failed: Vec<&str> = cases
        .iter()
        .filter(|c| c["passed"] == false)
        .map(|c| c["case"].as_str().unwrap())
        .collect();
    // 25 m of her stern flooded: she trims 23°, the aft hatch under water.
    assert_eq!(failed, ["engine room and aft peak"]);
    assert!(err.contains("the damaged curve ends"), "{err}");
    // Symmetric damage keeps her upright; the starboard wing heels her to
    // starboard, and its curve runs that way.
    let wing = &cases[1];
    assert!(wing["equilibrium"]["heel_deg"].as_f64().unwrap() > 0.5);
    assert!(cases[0]["equilibrium"]["heel_deg"].as_f64().unwrap().abs() < 1e-9);
    let (code, one, err) = damage(&["vessels/barge-damage.toml", "--case", "wing 2 starboard"]);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(one["cases"][0], *wing);
    // The hold by its use: dry cargo, μ = 0.70 (SOLAS II-1 Reg. 7-3).
    assert_eq!(cases[2]["compartments"][0]["permeability"], 0.7);
    let (code, _, err) = damage(&["vessels/barge-damage.toml", "--case", "hold 3"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("hold 2 and wing"), "{err}");
}

#[test]
fn bad_compartments_and_cases_are_refused_naming_the_field() {
    let base = std::fs::read_to_string("vessels/barge-damage.toml").unwrap();
    let mesh = std::fs::canonicalize("vessels/meshes/box-barge.gdf").unwrap();
    let base = base.replace("meshes/box-barge.gdf", mesh.to_str().unwrap());
    let dir = tempfile::tempdir().unwrap();
    let cylinder = "[[compartment]]\nname = \"bilge\"\nshape = \"horizontal-cylinder\"\nx = 17.5\ny = 0.0\nz = 1.0\ndiameter = 2.0\nlength = 4.0\npermeability = 0.9\n";
    for (from, to, field) in [
        // Wholly outside (issue 33: partly outside is cut to the hull).
        ("x = 27.5", "x = 40.0", "compartment[5].x"),
        ("x = 17.5", "x = 16.0", "compartment[4].name"),
        (
            "use = \"void\"\n\n[[compartment]]\nname = \"engine room\"",
            "permeability = 1.5\n\n[[compartment]]\nname = \"engine room\"",
            "compartment[0].permeability",
        ),
        (
            "use = \"machinery\"",
            "use = \"machinery\"\npermeability = 0.8",
            "compartment[1].use",
        ),
        ("use = \"machinery\"", "use = \"garage\"", "use"),
        ("use = \"machinery\"", "", "compartment[1].permeability"),
        (
            "compartments = [\"fore peak\"]",
            "compartments = [\"fore pek\"]",
            "did you mean 'fore peak'",
        ),
        (
            "compartments = [\"fore peak\"]",
            "compartments = []",
            "damage[0].compartments",
        ),
        (
            "name = \"hold 1\"",
            "name = \"hold 2\"",
            "compartment[4].name",
        ),
        (
            "[[damage]]\nname = \"fore peak\"",
            &format!("{cylinder}\n[[damage]]\nname = \"fore peak\""),
            "overlaps",
        ),
    ] {
        assert!(base.contains(from), "{from}");
        let path = dir.path().join("v.toml");
        std::fs::write(&path, base.replacen(from, to, 1)).unwrap();
        let (code, _, err) = damage(&[path.to_str().unwrap()]);
        assert_eq!(code, Some(2), "{to}: {err}");
        assert!(
            err.contains(field) && err.trim().lines().count() == 1,
            "{to}: {err}"
        );
    }
    // No damage cases at all.
    let (code, _, err) = damage(&["vessels/box-barge-stability.toml"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("[[damage]]"), "{err}");
}

#[test]
fn the_damaged_curves_are_drawn() {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("damage.svg");
    let (code, _, err) = common::hydro_run(&[
        "damage",
        "vessels/barge-damage.toml",
        "--plot",
        plot.to_str().unwrap(),
        "-q",
    ]);
    assert_eq!(code, Some(1), "{err}");
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(
        svg.contains("<svg") && svg.contains("wing 2 starboard") && svg.contains("residual GZ")
    );
    let (code, _, err) = common::hydro_run(&[
        "damage",
        "vessels/barge-damage.toml",
        "--plot",
        "damage.png",
    ]);
    assert_eq!(code, Some(2));
    assert!(err.contains(".svg"), "{err}");
}
