//! Ballast against reference §6: Example 4.3's closed form, the bounded solution,
//! and the pretrimming simulation's invariants.

mod common;

use assert_cmd::Command;
use hydro::input::vessel_file::load_vessel;
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use hydro::physics::loading::ballast::{
    BallastPlant, BallastScenario, Controller, Pump, ballast_matrix, deck_load,
    heave_roll_pitch_block, load, minimum_norm_volumes, simulate_pretrimming, trim_volumes,
};
use hydro::physics::{Matrix3, Vector3};
use nalgebra::{DMatrix, DVector};
use std::path::Path;

fn semisub() -> hydro::input::vessel_file::LoadedVessel {
    load_vessel(&Path::new(env!("CARGO_MANIFEST_DIR")).join("vessels/semisub-ballast.toml"))
        .unwrap()
}

fn g345() -> Matrix3<f64> {
    heave_roll_pitch_block(&restoring_matrix(&semisub().vessel).unwrap())
}

fn h() -> DMatrix<f64> {
    let v = semisub().vessel;
    ballast_matrix(
        v.rho_g(),
        &v.tanks.iter().map(|t| t.centre).collect::<Vec<_>>(),
    )
}

#[test]
fn example_4_3_closed_form() {
    // V = 1/(4ρg) [1, −1/y, 1/x; 1, −1/y, −1/x; 1, 1/y, −1/x; 1, 1/y, 1/x] ·
    // [ρgA_wp z, ρg∇GM_T φ, ρg∇GM_L θ] for tanks (−x,−y), (x,−y), (x,y), (−x,y).
    let v = semisub().vessel;
    let (x, y, rho_g) = (40.0, 30.0, v.rho_g());
    let g = g345();
    let eta = Vector3::new(0.3, 2f64.to_radians(), -1.5f64.to_radians());
    let load_wanted = Vector3::new(g[(0, 0)] * eta.x, g[(1, 1)] * eta.y, g[(2, 2)] * eta.z);
    let closed = [
        [1.0, -1.0 / y, 1.0 / x],
        [1.0, -1.0 / y, -1.0 / x],
        [1.0, 1.0 / y, -1.0 / x],
        [1.0, 1.0 / y, 1.0 / x],
    ];
    let volumes = minimum_norm_volumes(&h(), &(g * eta)).unwrap();
    for (i, row) in closed.iter().enumerate() {
        let expected = (row[0] * load_wanted.x + row[1] * load_wanted.y + row[2] * load_wanted.z)
            / (4.0 * rho_g);
        assert!(
            (volumes[i] - expected).abs() <= 1e-9 * expected.abs(),
            "tank {i}: {} vs {expected}",
            volumes[i]
        );
    }
    let reached = load(&h(), &volumes);
    assert!((reached - g * eta).norm() <= 1e-9 * (g * eta).norm());
}

#[test]
fn infeasible_request_is_solved_with_bounds_not_clipping() {
    let v = semisub().vessel;
    let hm = h();
    let current = DVector::from_iterator(4, v.tanks.iter().map(|t| t.volume));
    let capacity = DVector::from_iterator(4, v.tanks.iter().map(|t| t.capacity));
    let (lower, upper) = (-&current, &capacity - &current);
    // Starboard tanks would overflow while port tanks still have room.
    let wanted = g345() * Vector3::new(3.0, 8f64.to_radians(), 2f64.to_radians());
    let s = trim_volumes(&hm, &wanted, &lower, &upper).unwrap();
    assert!(!s.feasible);
    for i in 0..4 {
        assert!(s.change[i] >= lower[i] && s.change[i] <= upper[i]);
    }
    assert!(s.at_limit.iter().any(|&l| l != 0));
    // The reported load is really H ΔV.
    assert!((s.achieved_load - load(&hm, &s.change)).norm() <= 1e-9 * wanted.norm());
    // Better than clipping the minimum-norm answer, in the solver's own weighted measure.
    let clipped =
        minimum_norm_volumes(&hm, &wanted)
            .unwrap()
            .zip_zip_map(&lower, &upper, |v, lo, hi| v.clamp(lo, hi));
    let weighted = |l: Vector3<f64>| {
        (0..3)
            .map(|r| ((l[r] - wanted[r]) / hm.row(r).norm()).powi(2))
            .sum::<f64>()
    };
    assert!(weighted(s.achieved_load) < weighted(load(&hm, &clipped)));
    // With the starboard tanks full, the port tanks' changes are the unconstrained
    // weighted least-squares answer of the two free columns (normal equations).
    assert_eq!(s.at_limit, vec![0, 0, 1, 1]);
    let w = DMatrix::from_diagonal(&DVector::from_fn(3, |r, _| 1.0 / hm.row(r).norm()));
    let free = &w * hm.columns(0, 2);
    let rhs =
        &w * (DVector::from_column_slice(wanted.as_slice()) - hm.columns(2, 2) * upper.rows(2, 2));
    let x = (free.transpose() * &free).try_inverse().unwrap() * free.transpose() * rhs;
    for i in 0..2 {
        assert!(
            (s.change[i] - x[i]).abs() <= 1e-6 * x[i].abs(),
            "tank {i}: {} vs {}",
            s.change[i],
            x[i]
        );
    }
}

struct Steps {
    setpoint: Vector3<f64>,
    load: Vector3<f64>,
}

impl BallastScenario for Steps {
    fn setpoint(&self, t: f64) -> Vector3<f64> {
        if t >= 10.0 {
            self.setpoint
        } else {
            Vector3::zeros()
        }
    }
    fn disturbance(&self, t: f64) -> Vector3<f64> {
        if t >= 10.0 {
            self.load
        } else {
            Vector3::zeros()
        }
    }
}

fn plant(flow: DMatrix<f64>, pumps: usize) -> BallastPlant {
    let v = semisub().vessel;
    BallastPlant {
        g345: g345(),
        h: h(),
        flow_matrix: flow,
        pumps: vec![
            Pump {
                max_flow: 1.0,
                max_reverse_flow: 0.8,
                time_constant: 10.0
            };
            pumps
        ],
        capacity: DVector::from_iterator(4, v.tanks.iter().map(|t| t.capacity)),
        initial_volume: DVector::from_iterator(4, v.tanks.iter().map(|t| t.volume)),
    }
}

fn example_4_4_flow() -> DMatrix<f64> {
    DMatrix::from_row_slice(
        4,
        3,
        &[
            -1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 1.0, 1.0, -1.0, 0.0,
        ],
    )
}

const PID: Controller = Controller {
    feedback: true,
    time_constant: 60.0,
    integral_time: 300.0,
    derivative_time: 0.0,
};

#[test]
fn setpoint_is_reached_and_limits_hold() {
    // Four sea-chest pumps (one a tank) can move heave too.
    let p = plant(DMatrix::identity(4, 4), 4);
    let scenario = Steps {
        setpoint: Vector3::new(0.2, 1f64.to_radians(), -0.5f64.to_radians()),
        load: deck_load(1e5, 9.81, 20.0, -10.0),
    };
    let run = simulate_pretrimming(&p, &PID, &scenario, 3000.0, 0.1, 1.0).unwrap();
    assert_eq!(run.controllable, [true, true, true]);
    let last = run.samples.last().unwrap();
    assert!((last.eta.x - 0.2).abs() < 1e-3, "z {}", last.eta.x);
    assert!(
        (last.eta.y - 1f64.to_radians()).abs() < 0.01f64.to_radians(),
        "phi {}",
        last.eta.y.to_degrees()
    );
    assert!(
        (last.eta.z + 0.5f64.to_radians()).abs() < 0.01f64.to_radians(),
        "theta {}",
        last.eta.z.to_degrees()
    );
    for s in &run.samples {
        for j in 0..4 {
            assert!(
                s.flows[j] <= 1.0 + 1e-12 && s.flows[j] >= -0.8 - 1e-12,
                "flow {}",
                s.flows[j]
            );
        }
        for i in 0..4 {
            assert!(s.volumes[i] >= 0.0 && s.volumes[i] <= p.capacity[i]);
        }
    }
}

#[test]
fn transfer_pumps_conserve_water_and_leave_heave_alone() {
    let p = plant(example_4_4_flow(), 3);
    let scenario = Steps {
        setpoint: Vector3::new(0.0, 2f64.to_radians(), 1f64.to_radians()),
        load: Vector3::zeros(),
    };
    let run = simulate_pretrimming(&p, &PID, &scenario, 2000.0, 0.1, 1.0).unwrap();
    assert_eq!(run.controllable, [false, true, true]);
    let total0: f64 = p.initial_volume.sum();
    for s in &run.samples {
        assert!((s.volumes.sum() - total0).abs() <= 1e-9 * total0);
        assert!(s.eta.x.abs() < 1e-9);
    }
    let last = run.samples.last().unwrap();
    assert!((last.eta.y - 2f64.to_radians()).abs() < 0.01f64.to_radians());
}

#[test]
fn open_loop_mass_gives_static_heel() {
    // No feedback: η = G₃₄₅⁻¹ w, here φ = m g Δy / G44 and θ = −m g Δx / G55.
    let p = plant(example_4_4_flow(), 3);
    let w = deck_load(2e5, 9.81, 30.0, 10.0);
    let scenario = Steps {
        setpoint: Vector3::zeros(),
        load: w,
    };
    let open = Controller {
        feedback: false,
        ..PID
    };
    let run = simulate_pretrimming(&p, &open, &scenario, 100.0, 0.1, 1.0).unwrap();
    let last = run.samples.last().unwrap();
    let g = g345();
    assert!((last.eta.y - 2e5 * 9.81 * 10.0 / g[(1, 1)]).abs() < 1e-12);
    assert!((last.eta.z + 2e5 * 9.81 * 30.0 / g[(2, 2)]).abs() < 1e-12);
    assert!((last.eta - g.try_inverse().unwrap() * w).norm() < 1e-12);
}

#[test]
fn unreachable_setpoint_is_saturated_not_divergent() {
    // 25° of roll needs more water than the tanks hold.
    let p = plant(example_4_4_flow(), 3);
    let scenario = Steps {
        setpoint: Vector3::new(0.0, 25f64.to_radians(), 0.0),
        load: Vector3::zeros(),
    };
    let run = simulate_pretrimming(&p, &PID, &scenario, 4000.0, 0.1, 10.0).unwrap();
    let last = run.samples.last().unwrap();
    assert!(run.saturated_at_end);
    assert!(last.eta.y.is_finite() && last.eta.y > 0.0 && last.eta.y < 25f64.to_radians());
    for s in &run.samples {
        for i in 0..4 {
            assert!(s.volumes[i] >= 0.0 && s.volumes[i] <= 2000.0);
        }
    }
}

fn hydro() -> Command {
    Command::cargo_bin("hydro").unwrap()
}

#[test]
fn trim_default_vessel_and_json() {
    let out = hydro()
        .args(["trim", "--z", "0", "--phi", "2", "--format", "json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stderr).contains("built-in"));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["feasible"], true);
    assert!((v["achieved"]["phi_deg"].as_f64().unwrap() - 2.0).abs() < 1e-9);
    let out = hydro()
        .args(["trim", "--phi", "30", "--theta", "3", "--format", "json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["feasible"], false);
    assert!(
        v["tanks"]
            .as_array()
            .unwrap()
            .iter()
            .any(|t| !t["at_limit"].is_null())
    );
    // From empty tanks, 1 m of heave needs A_wp · 1 m / 4 in each of the four tanks.
    let out = hydro()
        .args(["trim", "--from-empty", "--z", "1", "--format", "json"])
        .output()
        .unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for t in v["tanks"].as_array().unwrap() {
        assert!(
            (t["new_volume_m3"].as_f64().unwrap() - 973.1387 / 4.0).abs() < 1e-9,
            "{t}"
        );
    }
}

fn trim_json(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["trim"];
    all.extend_from_slice(args);
    all.extend(["--format", "json"]);
    let (code, json, err) = common::hydro_run(&all);
    assert_eq!(code, Some(0), "{err}");
    json
}

fn changes(v: &serde_json::Value) -> Vec<f64> {
    v["tanks"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t["change_m3"].as_f64().unwrap())
        .collect()
}

#[test]
fn trim_with_a_known_disturbance_is_example_4_3_for_g_eta_minus_w() {
    // Reference §6: G₃₄₅ η = g_o(V) + w, so H ΔV = G₃₄₅ η_d − w; Example 4.3's
    // closed form on that right-hand side.
    let v = semisub().vessel;
    let (x, y, rho_g) = (40.0, 30.0, v.rho_g());
    let g = g345();
    let w = Vector3::new(3.0e6, -2.5e7, 4.0e7);
    let eta = Vector3::new(0.2, 1f64.to_radians(), -0.5f64.to_radians());
    let rhs = g * eta - w;
    let closed = [
        [1.0, -1.0 / y, 1.0 / x],
        [1.0, -1.0 / y, -1.0 / x],
        [1.0, 1.0 / y, -1.0 / x],
        [1.0, 1.0 / y, 1.0 / x],
    ];
    let json = trim_json(&[
        "--z",
        "0.2",
        "--phi",
        "1",
        "--theta",
        "-0.5",
        "--disturbance",
        "3.0e6,-2.5e7,4.0e7",
    ]);
    for (i, (row, got)) in closed.iter().zip(changes(&json)).enumerate() {
        let expected = (row[0] * rhs.x + row[1] * rhs.y + row[2] * rhs.z) / (4.0 * rho_g);
        assert!(
            (got - expected).abs() <= 1e-9 * expected.abs().max(1.0),
            "tank {i}: {got} vs {expected}"
        );
    }
    assert!((json["achieved"]["phi_deg"].as_f64().unwrap() - 1.0).abs() < 1e-9);
    assert_eq!(json["disturbance"]["roll_kN_m"].as_f64().unwrap(), -2.5e4);
}

#[test]
fn a_deck_load_is_balanced_by_ballast_of_its_weight_and_moments() {
    // Holding η = 0 under a mass m at (x, y): the tanks give up water of the
    // same weight and moments, ρΣΔV = −m, ρΣyΔV = −m y, ρΣxΔV = −m x, and
    // --deck-load is --disturbance m g [1, y, −x].
    let v = semisub().vessel;
    let (m, xl, yl) = (2.0e5, 30.0, 10.0);
    let json = trim_json(&["--deck-load", "2.0e5,30,10"]);
    let dv = changes(&json);
    let centres: Vec<_> = v.tanks.iter().map(|t| t.centre).collect();
    let rho = v.environment.rho;
    let total: f64 = dv.iter().sum();
    let moment_y: f64 = dv.iter().zip(&centres).map(|(d, c)| d * c.y).sum();
    let moment_x: f64 = dv.iter().zip(&centres).map(|(d, c)| d * c.x).sum();
    assert!((rho * total + m).abs() < 1e-9 * m, "{total}");
    assert!(
        (rho * moment_y + m * yl).abs() < 1e-9 * m * yl,
        "{moment_y}"
    );
    assert!(
        (rho * moment_x + m * xl).abs() < 1e-9 * m * xl,
        "{moment_x}"
    );
    let g = v.environment.g;
    let w = format!("{},{},{}", m * g, m * g * yl, -m * g * xl);
    let same = trim_json(&["--disturbance", &w]);
    assert_eq!(changes(&same), dv);
    // Two deck loads add: half the mass twice is the same.
    let halves = trim_json(&["--deck-load", "1.0e5,30,10", "--deck-load", "1.0e5,30,10"]);
    for (a, b) in changes(&halves).iter().zip(&dv) {
        assert!((a - b).abs() < 1e-9 * b.abs().max(1.0), "{a} vs {b}");
    }
    // A malformed value is one line naming the option, exit 2.
    let out = hydro()
        .args(["trim", "--deck-load", "2e5,30"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--deck-load: expected MASS,X,Y"), "{err}");
}

#[test]
fn pretrim_cli_writes_csv_and_plot() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("run.svg");
    let out = hydro()
        .args([
            "pretrim",
            "vessels/semisub-ballast.toml",
            "--scenario",
            "vessels/scenarios/rocket-transfer.toml",
            "--format",
            "csv",
            "--plot",
        ])
        .arg(&svg)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let header = text.lines().next().unwrap();
    assert!(
        header.starts_with("t_s,z_m,phi_deg,theta_deg")
            && header.contains("V_aft-port_m3")
            && header.contains("flow_p1_m3_s")
    );
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
}

fn bad(vessel: Option<&str>, scenario: &str, expected: &str) {
    let dir = tempfile::tempdir().unwrap();
    let mut cmd = hydro();
    cmd.arg("pretrim");
    if let Some(text) = vessel {
        let p = dir.path().join("v.toml");
        std::fs::write(&p, text).unwrap();
        cmd.arg(p);
    }
    let s = dir.path().join("s.toml");
    std::fs::write(&s, scenario).unwrap();
    let out = cmd.arg("--scenario").arg(&s).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains(expected),
        "expected '{expected}' in {stderr}"
    );
    assert_eq!(stderr.lines().filter(|l| l.contains("error")).count(), 1);
}

#[test]
fn bad_ballast_input_names_the_field() {
    let base = std::fs::read_to_string("vessels/semisub-ballast.toml").unwrap();
    let ok = "duration = 10.0\n";
    bad(
        Some(&base.replacen("x = -40.0", "x = -400.0", 1)),
        ok,
        "tank[0].x: tank 'aft-port' spans x = -410",
    );
    bad(
        Some(&base.replacen(
            "length = 20.0\nbreadth = 10.0\nheight = 10.0\nvolume = 1000.0",
            "capacity = -5.0\ni_t = 1.0",
            1,
        )),
        ok,
        "tank[0].capacity: expected a positive number",
    );
    bad(
        Some(&base.replacen("volume = 1000.0", "volume = 3000.0", 1)),
        ok,
        "tank[0].volume",
    );
    bad(
        Some(&base.replacen("[0.0, 0.0, -1.0],", "[0.0, 0.0],", 1)),
        ok,
        "ballast.flow_matrix[1]: expected 3 columns",
    );
    bad(
        None,
        "duration = 100.0\n[[setpoint]]\nt = 50.0\n[[setpoint]]\nt = 20.0\n",
        "setpoint[1].t: time goes backwards",
    );
    bad(
        None,
        "duration = 100.0\n[[moving_mass]]\nmass = 1.0\npath = [[10.0, 0.0, 0.0], [5.0, 1.0, 0.0]]\n",
        "moving_mass[0].path[1]: time goes backwards",
    );
}

#[test]
fn open_loop_moved_mass_from_a_scenario_file() {
    // Feedback off, 150 t moved from (−40, 0) to (30, 10) m: the final attitude is
    // G₃₄₅⁻¹ (w(end) − w(start)), φ = m g Δy / G44, θ = −m g Δx / G55.
    let dir = tempfile::tempdir().unwrap();
    let s = dir.path().join("s.toml");
    std::fs::write(
        &s,
        "duration = 200.0\noutput_step = 10.0\n[controller]\nfeedback = false\n[[moving_mass]]\nname = \"rocket\"\nmass = 150000.0\npath = [[10.0, -40.0, 0.0], [100.0, 30.0, 10.0]]\n",
    )
    .unwrap();
    let out = hydro()
        .args(["pretrim", "vessels/semisub-ballast.toml", "--scenario"])
        .arg(&s)
        .args(["--format", "json"])
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let last = v["samples"].as_array().unwrap().last().unwrap().clone();
    let g = g345();
    let w = deck_load(150_000.0, 9.81, 30.0, 10.0) - deck_load(150_000.0, 9.81, -40.0, 0.0);
    let eta = g.try_inverse().unwrap() * w;
    assert!((last["phi_deg"].as_f64().unwrap() - eta.y.to_degrees()).abs() < 1e-9);
    assert!((last["theta_deg"].as_f64().unwrap() - eta.z.to_degrees()).abs() < 1e-9);
    assert!((eta.y - 150_000.0 * 9.81 * 10.0 / g[(1, 1)]).abs() < 1e-12);
}

/// The least-squares filling of a ballast matrix whose tanks lie on one line,
/// by a second method: A = W H (W the inverse row norms) has rank 2; an
/// orthonormal basis Q of its column space by Gram–Schmidt, b = W y projected
/// on it, and x = Aᵀ Q z with (Qᵀ A Aᵀ Q) z = Qᵀ b, a 2 × 2 system: the
/// minimum-norm solution of A x = Q Qᵀ b.
fn line_least_squares(h: &DMatrix<f64>, y: &Vector3<f64>) -> DVector<f64> {
    let largest = (0..3).map(|r| h.row(r).norm()).fold(0.0, f64::max);
    let w = DMatrix::from_diagonal(&DVector::from_fn(3, |r, _| {
        let n = h.row(r).norm();
        if n > 1e-12 * largest { 1.0 / n } else { 1.0 }
    }));
    let a = &w * h;
    let b = &w * DVector::from_column_slice(y.as_slice());
    let mut basis: Vec<DVector<f64>> = Vec::new();
    for c in 0..a.ncols() {
        let mut v = a.column(c).into_owned();
        for q in &basis {
            v -= q * q.dot(&v);
        }
        if v.norm() > 1e-8 * a.column(c).norm() && basis.len() < 2 {
            basis.push(v.normalize());
        }
    }
    assert_eq!(basis.len(), 2, "tanks on one line span a plane of loads");
    let q = DMatrix::from_columns(&basis);
    let m = q.transpose() * &a * a.transpose() * &q;
    let z = m.try_inverse().unwrap() * (q.transpose() * b);
    a.transpose() * (q * z)
}

#[test]
fn tanks_on_one_line_solve_the_reachable_part_and_name_the_rest() {
    // Tanks that cannot act on heave, roll and pitch independently (issue 20:
    // the moored barge's two wing tanks, at x = 0, were refused for a pure
    // roll). Random lines of 2 to 5 tanks, the line through the origin or
    // not: the filling is the weighted least-squares answer of minimum norm
    // (a second method: Gram–Schmidt on W H's columns, to 1e-9), the named
    // direction u is what no tank acts on (uᵀ W H = 0 to 1e-9), and the
    // answer is exact (feasible) exactly when y has no part along u.
    let mut seed = 12345_u64;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let rho_g = 1025.0 * 9.81;
    for case in 0..200 {
        let n = 2 + case % 4;
        let (a, b) = (
            Vector3::new(40.0 * next(), 30.0 * next(), 0.0),
            Vector3::new(next(), next(), 0.0).normalize(),
        );
        let centres: Vec<Vector3<f64>> = (0..n).map(|_| a + b * (60.0 * next())).collect();
        let h = ballast_matrix(rho_g, &centres);
        let y = Vector3::new(1e6 * next(), 1e7 * next(), 1e7 * next());
        let big = DVector::from_element(n, 1e9);
        let s = trim_volumes(&h, &y, &(-&big), &big).unwrap();
        assert_eq!(s.out_of_reach.len(), 1, "case {case}: {:?}", s.out_of_reach);
        let expected = line_least_squares(&h, &y);
        let scale = expected.amax();
        assert!(
            (&s.change - &expected).amax() <= 1e-6 * scale,
            "case {case}: {} vs {expected}",
            s.change
        );
        let u = s.out_of_reach[0];
        let w: Vec<f64> = (0..3).map(|r| 1.0 / h.row(r).norm()).collect();
        for c in 0..n {
            let along: f64 = (0..3).map(|r| u[r] * w[r] * h[(r, c)]).sum();
            assert!(along.abs() <= 1e-9, "case {case}: uᵀWH = {along}");
        }
        // y with its unreachable part taken out is met exactly.
        let wy = Vector3::new(y.x * w[0], y.y * w[1], y.z * w[2]);
        let reachable = wy - u * u.dot(&wy);
        let y2 = Vector3::new(reachable.x / w[0], reachable.y / w[1], reachable.z / w[2]);
        let s2 = trim_volumes(&h, &y2, &(-&big), &big).unwrap();
        assert!(s2.feasible, "case {case}");
        assert!((s2.achieved_load - y2).norm() <= 1e-9 * y2.norm());
        assert!(
            !s.feasible,
            "case {case}: a random y has a part out of reach"
        );
    }
}

#[test]
fn moored_barge_rolls_with_two_wing_tanks_and_says_pitch_is_out_of_reach() {
    // The two wing tanks at y = ±7 m, x = 0: a pure roll of 1° moves
    // ΔV = ±G44 φ / (2 ρ g · 7) between them (G34 = 0 for the symmetric
    // barge), exit 0, with a note that no filling makes a pitch moment; 1° of
    // pitch is out of reach: exit 1, the tanks unchanged, the warning names
    // the pitch moment.
    let barge = "vessels/moored-barge.toml";
    let v = load_vessel(Path::new(barge)).unwrap().vessel;
    let g = restoring_matrix(&v).unwrap();
    assert_eq!(g[(2, 3)], 0.0);
    let out = hydro()
        .args(["trim", barge, "--phi", "1", "--format", "json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("cannot produce a pitch moment") && err.contains("is met"),
        "{err}"
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let expected = g[(3, 3)] * 1f64.to_radians() / (2.0 * v.rho_g() * 7.0);
    let ch = changes(&json);
    assert!(
        (ch[0] + expected).abs() <= 1e-9 * expected,
        "{ch:?} vs ∓{expected}"
    );
    assert!(
        (ch[1] - expected).abs() <= 1e-9 * expected,
        "{ch:?} vs ±{expected}"
    );
    assert_eq!(json["out_of_reach"][0]["pitch"], 1.0);
    let out = hydro()
        .args(["trim", barge, "--theta", "1"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("needs a pitch moment, out of the tanks' reach") && err.lines().count() == 1,
        "{err}"
    );
}

#[test]
fn a_trim_reaches_the_attitude_asked_and_round_off_is_zero() {
    // The library's whole trim (issue 21: the decisions the command made now
    // live in `ballast::trim`): for Example 4.3's tanks the attitude reached,
    // G₃₄₅⁻¹(H ΔV + w), is η_d (to 1e-9 of it) with no residual, the changes
    // are the closed form's (example_4_3_closed_form above) plus the
    // disturbance's share; from empty tanks the base is zero; η_d = 0 with no
    // disturbance reaches exactly 0, not round-off.
    use hydro::physics::loading::ballast::{TrimRequest, trim};
    let v = semisub().vessel;
    let centres: Vec<Vector3<f64>> = v.tanks.iter().map(|t| t.centre).collect();
    let volumes: Vec<f64> = v.tanks.iter().map(|t| t.volume).collect();
    let capacities: Vec<f64> = v.tanks.iter().map(|t| t.capacity).collect();
    let eta = Vector3::new(0.3, 2f64.to_radians(), -1.5f64.to_radians());
    let w = deck_load(50e3, v.environment.g, 10.0, -5.0);
    let request = |eta_d: Vector3<f64>, disturbance: Vector3<f64>, from_empty: bool| TrimRequest {
        g345: g345(),
        rho_g: v.rho_g(),
        tank_centres: &centres,
        volumes: &volumes,
        capacities: &capacities,
        from_empty,
        eta_d,
        disturbance,
    };
    let t = trim(&request(eta, w, false)).unwrap();
    assert!(t.solution.feasible);
    assert!(
        (t.achieved - eta).norm() <= 1e-9 * eta.norm(),
        "{}",
        t.achieved
    );
    assert!(t.residual.norm() <= 1e-9 * (g345() * eta).norm());
    let expected = minimum_norm_volumes(&h(), &(g345() * eta - w)).unwrap();
    assert!((&t.solution.change - &expected).amax() <= 1e-9 * expected.amax());
    assert_eq!(t.base, DVector::from_column_slice(&volumes));
    let empty = trim(&request(eta, w, true)).unwrap();
    assert_eq!(empty.base, DVector::zeros(4));
    let level = trim(&request(Vector3::zeros(), Vector3::zeros(), false)).unwrap();
    assert_eq!(level.achieved, Vector3::zeros());
}
