//! Longitudinal strength (issue 23): `hydro strength` against closed forms
//! on a box barge, the slabs of a real hull against its whole hydrostatics, a
//! tank's liquid at trim against its trapezoid, random loadings against the
//! test's own box calculation, and bad input refused naming the field.

mod common;

use hydro::physics::Vector3;
use hydro::physics::loading::large_angle::ShiftingLiquid;
use hydro::physics::loading::strength::{Limit, Load, StrengthAnalysis, StrengthRequest, strength};
use hydro::physics::loading::tanks::{TankShape, liquid_level, tank_mesh};
use hydro::physics::mesh::{Mesh, Position, closed_hydrostatics, hull_datum, slabs_below_water};

const RHO: f64 = 1025.0;
const G: f64 = 9.81;
/// The box barge: 60 × 16 m, 5 m deep, keel at z = 2.5 (BODY z down).
const L: f64 = 60.0;
const B: f64 = 16.0;
const KEEL: f64 = 2.5;
const DECK: f64 = -2.5;

fn barge() -> Mesh {
    Mesh::cuboid(
        Vector3::new(-L / 2.0, -B / 2.0, DECK),
        Vector3::new(L / 2.0, B / 2.0, KEEL),
    )
}

fn run(mesh: &Mesh, loads: &[Load], stations: &[f64], limits: &[Limit]) -> StrengthAnalysis {
    strength(&StrengthRequest {
        mesh,
        rho: RHO,
        g: G,
        datum: hull_datum(mesh, None, None).unwrap(),
        loads,
        stations,
        limits,
    })
    .unwrap()
}

fn uniform(mass: f64, a: f64, b: f64, z: f64) -> Load {
    Load::Curve {
        name: "block".into(),
        points: vec![(a, mass / (b - a)), (b, mass / (b - a))],
        z,
    }
}

fn point(mass: f64, x: f64, z: f64) -> Load {
    Load::Point {
        name: "point".into(),
        mass,
        centre: Vector3::new(x, 0.0, z),
    }
}

/// 3-point Gauss–Legendre over [a, b]: exact for the quintics the box's
/// integrands are (at most cubics here).
fn gauss(a: f64, b: f64, f: impl Fn(f64) -> f64) -> f64 {
    let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
    let r = (0.6f64).sqrt();
    h * (5.0 * f(m - h * r) + 8.0 * f(m) + 5.0 * f(m + h * r)) / 9.0
}

/// The test's own box: at sinkage z0 and trim θ she is wet below
/// z_s(x) = (x sin θ − z0)/cos θ; a section holds B (KEEL − z_s) with its
/// centroid at (KEEL + z_s)/2. Her loads: uniform blocks (mass, a, b, z)
/// and point loads (mass, x, z).
struct BoxModel {
    blocks: Vec<(f64, f64, f64, f64)>,
    points: Vec<(f64, f64, f64)>,
}

impl BoxModel {
    fn wet_top(z0: f64, theta: f64, x: f64) -> f64 {
        (x * theta.sin() - z0) / theta.cos()
    }

    /// ∫ from the aft end to x of the buoyancy's mass and of its mass times
    /// (X_ref − X), X = x cos θ + z sin θ.
    fn buoyancy_to(&self, (z0, theta): (f64, f64), x: f64, x_ref: f64) -> (f64, f64) {
        let (st, ct) = theta.sin_cos();
        let area = |s: f64| B * (KEEL - Self::wet_top(z0, theta, s));
        let centre = |s: f64| 0.5 * (KEEL + Self::wet_top(z0, theta, s));
        let mass = RHO * gauss(-L / 2.0, x, area);
        let moment = RHO
            * gauss(-L / 2.0, x, |s| {
                area(s) * (x_ref - (s * ct + centre(s) * st))
            });
        (mass, moment)
    }

    /// The weights' mass aft of x and their mass times (X_ref − X); a
    /// point exactly at x counted when `including`.
    fn weight_to(&self, theta: f64, x: f64, x_ref: f64, including: bool) -> (f64, f64) {
        let (st, ct) = theta.sin_cos();
        let (mut m, mut mx) = (0.0, 0.0);
        for &(mass, a, b, z) in &self.blocks {
            let hi = b.min(x);
            if hi > a {
                let w = mass / (b - a);
                m += w * (hi - a);
                mx += gauss(a, hi, |s| w * (x_ref - (s * ct + z * st)));
            }
        }
        for &(mass, xp, z) in &self.points {
            if xp < x || (including && xp == x) {
                m += mass;
                mx += mass * (x_ref - (xp * ct + z * st));
            }
        }
        (m, mx)
    }

    /// (z0, θ) with ρ∇ = Δ and no moment about X = 0 left, by Newton's
    /// method on the closed-form integrals with a difference Jacobian.
    fn equilibrium(&self) -> (f64, f64) {
        let residual = |s: (f64, f64)| {
            let (mb, xb) = self.buoyancy_to(s, L / 2.0, 0.0);
            let (mw, xw) = self.weight_to(s.1, L / 2.0 + 1.0, 0.0, true);
            [(mb - mw) / mw, (xb - xw) / (mw * L)]
        };
        let mut s = (0.0, 0.0);
        for _ in 0..50 {
            let r = residual(s);
            if r[0].abs().max(r[1].abs()) < 1e-15 {
                break;
            }
            let h = 1e-7;
            let rz = residual((s.0 + h, s.1));
            let rt = residual((s.0, s.1 + h));
            let j = [
                [(rz[0] - r[0]) / h, (rt[0] - r[0]) / h],
                [(rz[1] - r[1]) / h, (rt[1] - r[1]) / h],
            ];
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            s.0 -= (r[0] * j[1][1] - r[1] * j[0][1]) / det;
            s.1 -= (j[0][0] * r[1] - j[1][0] * r[0]) / det;
        }
        s
    }

    /// Q and M at x (the reference point on the baseline, the keel).
    fn at(&self, s: (f64, f64), x: f64, including: bool) -> (f64, f64) {
        let x_ref = x * s.1.cos() + KEEL * s.1.sin();
        let (mb, bb) = self.buoyancy_to(s, x, x_ref);
        let (mw, bw) = self.weight_to(s.1, x, x_ref, including);
        (G * (mw - mb), G * (bw - bb))
    }

    fn loads(&self) -> Vec<Load> {
        self.blocks
            .iter()
            .map(|&(m, a, b, z)| uniform(m, a, b, z))
            .chain(self.points.iter().map(|&(m, x, z)| point(m, x, z)))
            .collect()
    }
}

#[test]
fn a_point_load_amidships_bends_her_by_p_l_over_8() {
    let (w, p) = (1.2e6, 3.0e5);
    let loads = [uniform(w, -L / 2.0, L / 2.0, 0.0), point(p, 0.0, DECK)];
    let stations = [-30.0, -15.0, 0.0, 15.0, 30.0];
    let s = run(&barge(), &loads, &stations, &[]);
    let scale = p * G * L;
    assert!(s.position.theta.abs() < 1e-12, "{}", s.position.theta);
    let xs: Vec<f64> = s.readings.iter().map(|r| r.x).collect();
    assert_eq!(xs, [-30.0, -15.0, 0.0, 0.0, 15.0, 30.0]);
    // q = (W + P)/L − W/L = P/L of buoyancy to spare each metre; the load
    // at midships takes P: Q(x) = −P g (x + L/2)/L aft of it, M = −P g
    // (x + L/2)²/(2L).
    for r in &s.readings {
        let (q, m) = if r.x < 0.0 || (r.x == 0.0 && r.shear < 0.0) {
            let u = r.x + L / 2.0;
            (-p * G * u / L, -p * G * u * u / (2.0 * L))
        } else {
            let u = L / 2.0 - r.x;
            (p * G * u / L, -p * G * u * u / (2.0 * L))
        };
        assert!(
            (r.shear - q).abs() < 1e-9 * scale,
            "{} {} {q}",
            r.x,
            r.shear
        );
        assert!(
            (r.bending - m).abs() < 1e-9 * scale,
            "{} {} {m}",
            r.x,
            r.bending
        );
    }
    let (aft, fore) = (&s.readings[2], &s.readings[3]);
    assert!((aft.shear + p * G / 2.0).abs() < 1e-9 * scale);
    assert!((fore.shear - p * G / 2.0).abs() < 1e-9 * scale);
    assert!((aft.bending + p * G * L / 8.0).abs() < 1e-9 * scale);
    assert!(s.closing.0.abs() < 1e-9 * scale && s.closing.1.abs() < 1e-9 * scale);
    let sag = s.sagging_max.unwrap();
    assert!((sag.value + p * G * L / 8.0).abs() < 1e-9 * scale && sag.x == 0.0);
    assert!(s.hogging_max.is_none());
    // dM/dx = Q along the whole curve (trapezoids of a linear Q are exact).
    for w in s.curve.windows(2) {
        if w[1].x > w[0].x {
            let integral = 0.5 * (w[0].shear + w[1].shear) * (w[1].x - w[0].x);
            assert!((w[1].bending - w[0].bending - integral).abs() < 1e-9 * scale);
        }
    }
}

#[test]
fn an_off_centre_load_trims_her_as_the_box_closed_form() {
    let (w, p, a) = (1.2e6, 2.5e5, 18.0);
    let model = BoxModel {
        blocks: vec![(w, -L / 2.0, L / 2.0, 0.5)],
        points: vec![(p, a, DECK - 1.0)],
    };
    let stations: Vec<f64> = (0..=12).map(|k| -30.0 + 5.0 * k as f64).collect();
    let s = run(&barge(), &model.loads(), &stations, &[]);
    let exact = model.equilibrium();
    assert!(
        (s.position.theta - exact.1).abs() < 1e-9,
        "{} {}",
        s.position.theta,
        exact.1
    );
    assert!((s.position.z - exact.0).abs() < 1e-9);
    // By the head: tan θ ≈ P a/(Δ GM_L) with GM_L ≈ BM_L = L²/(12 T).
    let t = (w + p) / (RHO * L * B);
    let metacentric = -(p * a) / ((w + p) * L * L / (12.0 * t));
    assert!((s.position.theta.tan() / metacentric - 1.0).abs() < 0.02);
    let scale = p * G * L;
    for r in &s.readings {
        let (q, m) = model.at(exact, r.x, false);
        assert!(
            (r.shear - q).abs() < 1e-9 * scale,
            "{} {} {q}",
            r.x,
            r.shear
        );
        assert!(
            (r.bending - m).abs() < 1e-9 * scale,
            "{} {} {m}",
            r.x,
            r.bending
        );
    }
    assert!(s.closing.0.abs() < 1e-9 * scale && s.closing.1.abs() < 1e-9 * scale);
}

/// A small deterministic generator (the tests' own, no dependency).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn between(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

#[test]
fn random_loadings_agree_with_the_box_calculation() {
    let mut rng = Lcg(23);
    for case in 0..25 {
        let mut model = BoxModel {
            blocks: vec![(
                rng.between(4e5, 9e5),
                -L / 2.0,
                L / 2.0,
                rng.between(-1.0, 1.0),
            )],
            points: vec![],
        };
        for _ in 0..(case % 4) {
            let a = rng.between(-30.0, 25.0);
            let b = rng.between(a + 1.0, 30.0);
            model
                .blocks
                .push((rng.between(1e4, 3e5), a, b, rng.between(-4.0, 2.0)));
        }
        for _ in 0..(case % 3) {
            // Some on a station, some between.
            let x = if rng.next() < 0.5 {
                5.0 * rng.between(-5.0, 5.0).round()
            } else {
                rng.between(-28.0, 28.0)
            };
            model
                .points
                .push((rng.between(1e4, 2e5), x, rng.between(-5.0, 2.0)));
        }
        let stations: Vec<f64> = (0..=12).map(|k| -30.0 + 5.0 * k as f64).collect();
        let s = run(&barge(), &model.loads(), &stations, &[]);
        let exact = model.equilibrium();
        let mass: f64 = model
            .blocks
            .iter()
            .map(|b| b.0)
            .chain(model.points.iter().map(|p| p.0))
            .sum();
        let scale = mass * G * L;
        assert!((s.position.theta - exact.1).abs() < 1e-9, "case {case}");
        let mut seen = std::collections::HashMap::new();
        for r in &s.readings {
            // The second reading at a station includes the points on it.
            let twice = seen.insert(r.x.to_bits(), ()).is_some();
            let (q, m) = model.at(exact, r.x, twice);
            assert!(
                (r.shear - q).abs() < 1e-10 * scale,
                "case {case} x {}: {} {q}",
                r.x,
                r.shear
            );
            assert!(
                (r.bending - m).abs() < 1e-10 * scale,
                "case {case} x {}: {} {m}",
                r.x,
                r.bending
            );
        }
        assert!(
            s.closing.0.abs() < 1e-10 * scale && s.closing.1.abs() < 1e-10 * scale,
            "case {case}"
        );
    }
}

#[test]
fn the_slabs_of_a_real_hull_add_up_to_its_hydrostatics() {
    let mesh =
        hydro::input::mesh_file::read_mesh(std::path::Path::new("vessels/meshes/coaster.gdf"))
            .unwrap();
    let (lo, hi) = mesh
        .vertices
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v.x), hi.max(v.x))
        });
    let cuts: Vec<f64> = (0..=37).map(|k| lo + (hi - lo) * k as f64 / 37.0).collect();
    for (z, theta) in [(0.0, 0.0), (0.4, 0.01), (-0.3, -0.02)] {
        let whole = closed_hydrostatics(&mesh, &Position { z, phi: 0.0, theta }).unwrap();
        let slabs = slabs_below_water(&mesh, z, theta, &cuts).unwrap();
        let volume: f64 = slabs.iter().map(|s| s.volume).sum();
        let moment = slabs
            .iter()
            .fold(Vector3::zeros(), |m, s| m + s.centroid * s.volume);
        assert!(
            (volume / whole.volume - 1.0).abs() < 1e-10,
            "{volume} {}",
            whole.volume
        );
        // closed_hydrostatics gives CB in earth axes through the point above CO.
        let r = hydro::physics::mesh::rotation(0.0, theta);
        let cb_body = r.transpose() * (whole.centre_of_buoyancy - Vector3::new(0.0, 0.0, z));
        assert!(
            (moment / volume - cb_body).norm() < 1e-9 * (hi - lo),
            "{:?} {:?}",
            moment / volume,
            cb_body
        );
        assert!(slabs[0].volume == 0.0 && slabs[slabs.len() - 1].volume == 0.0);
    }
}

#[test]
fn a_box_tanks_liquid_at_trim_lies_as_its_trapezoid() {
    // A 12 m box tank 1.5 m high, 40 % full, trimmed 3° by the head: its
    // liquid's depth (along the ship's vertical) is linear along it,
    // d(x) = d0 − x tan θ about its middle (θ < 0: deeper forward), while
    // the surface meets neither top nor bottom.
    let (l, b, h, fill, theta) = (12.0, 8.0, 1.5, 0.4, -3f64.to_radians());
    let shape = TankShape::Box {
        length: l,
        breadth: b,
        height: h,
    };
    let centre = Vector3::new(5.0, 0.0, 1.0);
    let mesh = tank_mesh(&shape, &centre).unwrap();
    let volume = fill * l * b * h;
    let (sinkage, liquid) = liquid_level(&mesh, volume, 0.0, theta).unwrap();
    assert!((liquid.volume - volume).abs() < 1e-9);
    let cuts = [0.0, 2.0, 5.0, 9.0, 11.0];
    let slabs = slabs_below_water(&mesh, sinkage, theta, &cuts).unwrap();
    // Depth measured along the ship's vertical from the bottom at z = 1.75.
    let d0 = fill * h;
    let depth = |x: f64| d0 - (x - centre.x) * theta.tan();
    assert!(depth(-1.0) > 0.0 && depth(11.0) < h && depth(11.0) > depth(-1.0));
    let between = |a: f64, e: f64| b * 0.5 * (depth(a) + depth(e)) * (e - a);
    let edges = [-1.0, 0.0, 2.0, 5.0, 9.0, 11.0, 11.0];
    for j in 0..6 {
        let expected = if edges[j + 1] > edges[j] {
            between(edges[j], edges[j + 1])
        } else {
            0.0
        };
        assert!(
            (slabs[j].volume - expected).abs() < 1e-9,
            "{j}: {} {expected}",
            slabs[j].volume
        );
    }
    // And her strength takes it there: the barge with this tank closes.
    let liquid = ShiftingLiquid::new("tank", mesh, volume, (RHO * volume, RHO)).unwrap();
    let loads = [
        uniform(1.0e6, -L / 2.0, L / 2.0, 0.0),
        Load::Liquid(Box::new(liquid)),
    ];
    let s = run(&barge(), &loads, &[0.0], &[]);
    let scale = 1.0e6 * G * L;
    assert!(s.position.theta < -1e-4);
    assert!(s.closing.0.abs() < 1e-10 * scale && s.closing.1.abs() < 1e-10 * scale);
}

#[test]
fn permissible_values_are_judged_by_the_moments_sign() {
    let (w, p) = (1.2e6, 3.0e5);
    let loads = [uniform(w, -L / 2.0, L / 2.0, 0.0), point(p, 0.0, DECK)];
    // M(0) = −P g L/8 = −22.07 MN·m sagging; Q just either side ±1.47 MN.
    let m = p * G * L / 8.0;
    let limits = [Limit {
        x: 0.0,
        shear: 2.0e6,
        hogging: 0.5 * m,
        sagging: 2.0 * m,
    }];
    let s = run(&barge(), &loads, &[-15.0, 0.0], &limits);
    let r = &s.readings[1];
    assert_eq!(r.bending_limit, Some(2.0 * m));
    assert!((r.bending_used.unwrap() - 50.0).abs() < 1e-9);
    assert!((r.shear_used.unwrap() - 100.0 * p * G / 2.0 / 2.0e6).abs() < 1e-9);
    assert!(s.passed());
    let tight = [Limit {
        x: 0.0,
        shear: 2.0e6,
        hogging: 2.0 * m,
        sagging: 0.9 * m,
    }];
    assert!(!run(&barge(), &loads, &[0.0], &tight).passed());
    // Two rows: linear between them, none beyond.
    let rows = [
        Limit {
            x: -10.0,
            shear: 1.0e6,
            hogging: m,
            sagging: m,
        },
        Limit {
            x: 10.0,
            shear: 3.0e6,
            hogging: m,
            sagging: 3.0 * m,
        },
    ];
    let s = run(&barge(), &loads, &[-15.0, 0.0, 5.0], &rows);
    assert_eq!(s.readings[0].shear_limit, None);
    assert!((s.readings[1].shear_limit.unwrap() - 2.0e6).abs() < 1e-6);
    assert!((s.readings[3].bending_limit.unwrap() - 2.5 * m).abs() < 1e-6 * m);
}

fn strength_cli(args: &[&str]) -> (Option<i32>, serde_json::Value, String) {
    let mut all = vec!["strength"];
    all.extend_from_slice(args);
    all.extend(["--format", "json"]);
    common::hydro_run(&all)
}

#[test]
fn the_shipped_barge_floats_and_closes_and_a_tight_limit_fails() {
    let (code, v, err) = strength_cli(&["vessels/barge-strength.toml"]);
    assert_eq!(code, Some(0), "{err}");
    let f = &v["floating"];
    // Δ: lightship, cargo, crane and the two tanks' water (50 % of
    // 10 × 14 × 1.2 m and all of 8 × 12 × 2 m).
    let mass = 700e3 + 900e3 + 50e3 + RHO * (0.5 * 168.0 + 192.0);
    assert!((f["displacement_t"].as_f64().unwrap() * 1e3 - mass).abs() < 1e-6);
    let stations = v["stations"].as_array().unwrap();
    // 13 stations, the crane's twice.
    assert_eq!(stations.len(), 14);
    let scale = mass * G * L;
    for end in [&stations[0], &stations[13]] {
        assert!((end["SF_kN"].as_f64().unwrap() * 1e3).abs() < 1e-9 * scale);
        assert!((end["BM_kN_m"].as_f64().unwrap() * 1e3).abs() < 1e-9 * scale);
    }
    assert_eq!(v["point_loads"][0]["load"], "crane");
    assert!((v["point_loads"][0]["weight_kN"].as_f64().unwrap() * 1e3 - 50e3 * G).abs() < 1e-6);
    // Across the crane Q jumps by its weight W, and at her trim θ M steps by
    // W h sin θ, h = 7 m its height above the baseline the station's point
    // is on (docs/strength.md).
    let jump = stations[11]["SF_kN"].as_f64().unwrap() * 1e3
        - stations[10]["SF_kN"].as_f64().unwrap() * 1e3;
    assert!((jump - 50e3 * G).abs() < 1e-6 * 50e3 * G, "{jump}");
    let theta = f["trim_deg"].as_f64().unwrap().to_radians();
    let step = stations[11]["BM_kN_m"].as_f64().unwrap() * 1e3
        - stations[10]["BM_kN_m"].as_f64().unwrap() * 1e3;
    assert!(
        (step - 50e3 * G * 7.0 * theta.sin()).abs() < 1e-6 * 50e3 * G * 7.0,
        "{step}"
    );
    // The draughts her marks read at her ends (the keel's points there, x =
    // ∓30 m, their depths L sin θ apart, read along her vertical, over
    // cos θ) differ by L tan θ.
    let trim = f["trim_by_stern_m"].as_f64().unwrap();
    assert!((trim - L * f["trim_deg"].as_f64().unwrap().to_radians().tan()).abs() < 1e-9);
    let text = std::fs::read_to_string("vessels/barge-strength.toml").unwrap();
    let mesh = std::fs::canonicalize("vessels/meshes/box-barge.gdf").unwrap();
    let text = text.replace("meshes/box-barge.gdf", mesh.to_str().unwrap());
    let dir = tempfile::tempdir().unwrap();
    let tight = dir.path().join("tight.toml");
    std::fs::write(&tight, text.replace("shear = 4.0e6", "shear = 1.2e6")).unwrap();
    let (code, v, err) = strength_cli(&[tight.to_str().unwrap()]);
    assert_eq!(code, Some(1), "{err}");
    assert_eq!(v["passed"], false);
}

#[test]
fn bad_weight_distributions_are_refused_naming_the_field() {
    let base = std::fs::read_to_string("vessels/barge-strength.toml").unwrap();
    let mesh = std::fs::canonicalize("vessels/meshes/box-barge.gdf").unwrap();
    let base = base.replace("meshes/box-barge.gdf", mesh.to_str().unwrap());
    let dir = tempfile::tempdir().unwrap();
    let blocks_start = base.find("[[lightship.block]]").unwrap();
    let blocks_end = base.find("[[item]]").unwrap();
    let no_blocks = format!("{}{}", &base[..blocks_start], &base[blocks_end..]);
    let curve = no_blocks.replace("kg = 3.2            # m above the keel", "kg = 3.2\ncurve = [[-30.0, 16.0e3], [-20.0, 16.0e3], [-20.0, 10.0e3], [20.0, 10.0e3], [20.0, 14.0e3], [30.0, 14.0e3]]");
    // The curve holds the blocks' weight: it runs as they do.
    let good = dir.path().join("curve.toml");
    std::fs::write(&good, &curve).unwrap();
    let (code, by_curve, err) = strength_cli(&[good.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{err}");
    let (_, by_blocks, _) = strength_cli(&["vessels/barge-strength.toml"]);
    for (a, b) in by_curve["stations"]
        .as_array()
        .unwrap()
        .iter()
        .zip(by_blocks["stations"].as_array().unwrap())
    {
        assert!(
            (a["BM_kN_m"].as_f64().unwrap() * 1e3 - b["BM_kN_m"].as_f64().unwrap() * 1e3).abs()
                < 1e-6 * 3e7
        );
    }
    for (text, field) in [
        (no_blocks.clone(), "lightship.curve"),
        (
            curve.replace("[-20.0, 10.0e3], [20.0", "[-25.0, 10.0e3], [20.0"),
            "lightship.curve[2][0]",
        ),
        (
            curve.replace("[20.0, 14.0e3]", "[20.0, -14.0e3]"),
            "lightship.curve[4][1]",
        ),
        (
            curve.replace("[30.0, 14.0e3]", "[35.0, 14.0e3]"),
            "lightship.curve",
        ),
        (
            base.replace("mass = 140.0e3", "mass = 150.0e3"),
            "lightship.block",
        ),
        (base.replace("x = -0.7143", "x = -0.9"), "lightship.block"),
        (
            base.replace(
                "x_fore = -20.0\nmass = 160.0e3",
                "x_fore = -31.0\nmass = 160.0e3",
            ),
            "lightship.block[0].x_fore",
        ),
        (
            curve.replace(
                "kg = 3.2\n",
                "kg = 3.2\n[[lightship.block]]\nx_aft = 0.0\nx_fore = 1.0\nmass = 1.0\n",
            ),
            "lightship",
        ),
        (
            base.replace("length = 30.0 ", "length = 80.0 "),
            "item[0].length",
        ),
        (
            base.replace("length = 30.0 ", "length = -3.0 "),
            "item[0].length",
        ),
        (
            base.replace("-10.0, -5.0, 0.0", "-10.0, -12.0, 0.0"),
            "strength.stations[5]",
        ),
        (
            base.replace("25.0, 30.0]", "25.0, 31.0]"),
            "strength.stations[12]",
        ),
        (
            base.replace("shear = 1.5e6       # N", "shear = -1.5e6"),
            "strength.limit[0].shear",
        ),
        (
            base.replace("x = -15.0\nshear", "x = -35.0\nshear"),
            "strength.limit[1].x",
        ),
        (format!("{base}\n[strength.extra]\n"), "extra"),
    ] {
        let path = dir.path().join("bad.toml");
        std::fs::write(&path, &text).unwrap();
        let (code, _, err) = strength_cli(&[path.to_str().unwrap()]);
        assert_eq!(code, Some(2), "{field}: {err}");
        assert!(err.contains(field), "{field}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
    }
    // Stability takes no notice of the distribution: the same curve.
    let (code, _, err) = common::hydro_run(&["stability", good.to_str().unwrap(), "-q"]);
    assert!(matches!(code, Some(0) | Some(1)), "{err}");
}

#[test]
fn the_plot_is_written_and_a_bad_name_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("strength.svg");
    let (code, _, err) = strength_cli(&[
        "vessels/barge-strength.toml",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{err}");
    let text = std::fs::read_to_string(&svg).unwrap();
    for label in [
        "weight",
        "buoyancy",
        "shear force",
        "bending moment",
        "permissible hogging",
    ] {
        assert!(text.contains(label), "{label}");
    }
    let (code, _, _) = strength_cli(&[
        "vessels/barge-strength.toml",
        "--plot",
        dir.path().join("x/y.svg").to_str().unwrap(),
    ]);
    assert_eq!(code, Some(2));
}
