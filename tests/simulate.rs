//! `hydro simulate` (issue 13): free decay against the damped oscillator's
//! closed form, and the nonlinear box against energy conservation and the
//! period its restoring curve predicts (an energy integral computed here).

mod common;

use hydro::input::vessel_file::load_vessel;
use hydro::physics::Vector6;
use hydro::physics::hydrostatics::restoring::{restoring_forces, restoring_matrix};
use hydro::physics::motion::periods::OscillationProblem;
use hydro::physics::motion::simulate::{
    MotionProblem, Tolerance, integrate, measured_period_and_decrement,
};
use std::f64::consts::PI;

fn damped_barge() -> (tempfile::TempDir, std::path::PathBuf) {
    // The box barge with a heave damper d33 (its heave is decoupled: CG and CF
    // on the midship section's centreline).
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("damped.toml");
    let text = std::fs::read_to_string("vessels/box-barge.toml").unwrap()
        + "\n[mooring]\ndamping = [0, 0, 2.0e6, 0, 0, 0]\n";
    std::fs::write(&path, text).unwrap();
    (dir, path)
}

/// The damped barge's heave: (stiffness, ω₀, ζ), written out from the box's
/// particulars, the file's κ33 = 1 (A33 = m) and the damper.
fn heave_oscillator(path: &std::path::Path) -> (f64, f64, f64) {
    let m = load_vessel(path).unwrap().vessel.mass;
    let (mass, c33, d33) = (2.0 * m, 1025.0 * 9.81 * 100.0 * 20.0, 2.0e6);
    let w0 = (c33 / mass).sqrt();
    (c33, w0, d33 / (2.0 * mass * w0))
}

#[test]
fn linear_free_decay_is_the_damped_oscillators() {
    let (_dir, path) = damped_barge();
    let (_, w0, zeta) = heave_oscillator(&path);
    let wd = w0 * (1.0 - zeta * zeta).sqrt();
    let x0 = 0.3;
    let (code, json, err) = common::hydro_run(&[
        "simulate",
        path.to_str().unwrap(),
        "--z",
        "0.3",
        "--restoring",
        "linear",
        "--duration",
        "120",
        "--output-step",
        "0.01",
        "--rtol",
        "1e-11",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let samples = json["samples"].as_array().unwrap();
    let mut worst: f64 = 0.0;
    for s in samples {
        let t = s["t_s"].as_f64().unwrap();
        let expected = x0
            * (-zeta * w0 * t).exp()
            * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin());
        worst = worst.max((s["z_m"].as_f64().unwrap() - expected).abs());
    }
    assert!(worst < 1e-6 * x0, "largest error {worst} m");
    let period = common::simulate_summary(&json, "heave", "measured_period_s");
    assert!(
        (period / (2.0 * PI / wd) - 1.0).abs() < 1e-4,
        "{period} vs {}",
        2.0 * PI / wd
    );
    let delta = common::simulate_summary(&json, "heave", "log_decrement");
    let expected = 2.0 * PI * zeta / (1.0 - zeta * zeta).sqrt();
    assert!(
        (delta / expected - 1.0).abs() < 1e-4,
        "{delta} vs {expected}"
    );
}

#[test]
fn nonlinear_box_roll_conserves_energy_and_has_its_energy_period() {
    // The box barge from 30° heel, no damping, g(η) of reference §3: roll with
    // sway (free) riding along. V = ρg∇GM_T sin²φ / 2; the period is
    // T = 4 ∫₀^φ₀ dφ / √(2 (V(φ₀) − V(φ)) / I), I = M44 − M24²/M22 (the sway
    // momentum is conserved), integrated here with φ = φ₀ sin u.
    let l = load_vessel(std::path::Path::new("vessels/box-barge.toml")).unwrap();
    let v = &l.vessel;
    let d = l.dynamics.clone().unwrap();
    let g = restoring_matrix(v).unwrap();
    let p = OscillationProblem::new(&g, &d);
    let mass = p.rigid_body_mass + d.added_mass.added_mass_at(1.0).unwrap();
    let rgv_gm = g[(3, 3)]; // ρ g ∇ GM_T (CF at CO, so G44 is it)
    let restoring = |eta: &Vector6<f64>| restoring_forces(v, eta);
    let motion = MotionProblem {
        mass,
        damping: nalgebra::Matrix6::zeros(),
        quadratic_roll_damping: 0.0,
        restoring: &restoring,
        forcing: None,
    };
    let phi0 = 30f64.to_radians();
    let inertia = mass[(3, 3)] - mass[(1, 3)] * mass[(1, 3)] / mass[(1, 1)];
    let potential = |phi: f64| rgv_gm * phi.sin().powi(2) / 2.0;
    let expected =
        common::energy_integral_period(phi0, inertia, potential, rgv_gm * phi0.sin() * phi0.cos());
    let linear = 2.0 * PI * (inertia / rgv_gm).sqrt();
    let start = Vector6::new(0.0, 0.0, 0.0, phi0, 0.0, 0.0);
    let tol = Tolerance {
        relative: 1e-11,
        absolute_position: 1e-12,
        absolute_velocity: 1e-12,
    };
    let trace = integrate(
        &motion,
        (start, Vector6::zeros()),
        100.0 * expected,
        expected / 200.0,
        tol,
    )
    .unwrap();
    let energy = |s: &hydro::physics::motion::simulate::Sample| {
        0.5 * (s.velocity.transpose() * mass * s.velocity)[0] + potential(s.eta[3])
    };
    let e0 = energy(&trace.samples[0]);
    let drift = trace
        .samples
        .iter()
        .map(|s| (energy(s) / e0 - 1.0).abs())
        .fold(0.0, f64::max);
    assert!(drift < 1e-6, "energy drift {drift}");
    let t: Vec<f64> = trace.samples.iter().map(|s| s.t).collect();
    let x: Vec<f64> = trace.samples.iter().map(|s| s.eta[3]).collect();
    let (period, _) = measured_period_and_decrement(&t, &x);
    let period = period.unwrap();
    assert!(
        (period / expected - 1.0).abs() < 1e-4,
        "{period} vs {expected}"
    );
    // Softening (sin φ cos φ < φ): longer than the linear period, as predicted.
    assert!(period > linear * 1.01, "{period} vs linear {linear}");
}

#[test]
fn a_forced_oscillator_settles_to_the_response_amplitude() {
    // The damped barge's heave forced by F sin ωt from rest at r = ω/ω₀ = 0.8
    // and 1.3: after the transient (e^(−ζω₀t) below 1e-6) the amplitude is
    // (F/k) / √((1 − r²)² + (2ζr)²) (reference §5).
    let (_dir, path) = damped_barge();
    let (c33, w0, zeta) = heave_oscillator(&path);
    let f = 1.0e6;
    let settle = 14.0 / (zeta * w0); // e^(−14) ≈ 8e-7
    for r in [0.8, 1.3] {
        let omega = r * w0;
        let duration = settle + 40.0 * 2.0 * PI / omega;
        let (code, json, err) = common::hydro_run(&[
            "simulate",
            path.to_str().unwrap(),
            "--restoring",
            "linear",
            "--force",
            &format!("heave:{f}:{omega}"),
            "--duration",
            &format!("{duration}"),
            "--output-step",
            &format!("{}", 2.0 * PI / omega / 400.0),
            "--rtol",
            "1e-11",
            "--format",
            "json",
        ]);
        assert_eq!(code, Some(0), "{err}");
        let got = common::simulate_summary(&json, "heave", "steady_amplitude_m");
        let expected = (f / c33) / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt();
        assert!(
            (got / expected - 1.0).abs() < 1e-4,
            "r = {r}: {got} vs {expected}"
        );
        // The steady motion's period is the forcing's.
        let period = common::simulate_summary(&json, "heave", "measured_period_s");
        assert!((period / (2.0 * PI / omega) - 1.0).abs() < 1e-3, "{period}");
    }
}

#[test]
fn quadratic_roll_damping_takes_energy_faster_at_large_amplitude() {
    // The box barge has no linear damping; with d_q |φ̇| φ̇ alone a cycle
    // loses (8/3) d_q ω² φ_a³ of the ½ I ω² φ_a² it holds, so the decrement is
    // δ ≈ (8/3) d_q φ_a / I (I = M44 − M24²/M22, sway condensed) while δ is
    // small: 10× the heel, about 10× the decrement.
    let dq = 2.0e7;
    let run = |phi: f64| -> f64 {
        let (code, json, err) = common::hydro_run(&[
            "simulate",
            "vessels/box-barge.toml",
            "--phi",
            &phi.to_string(),
            "--restoring",
            "linear",
            "--roll-damping-quadratic",
            &dq.to_string(),
            "--duration",
            "20",
            "--format",
            "json",
        ]);
        assert_eq!(code, Some(0), "{err}");
        common::simulate_summary(&json, "roll", "log_decrement")
    };
    let l = load_vessel(std::path::Path::new("vessels/box-barge.toml")).unwrap();
    let d = l.dynamics.clone().unwrap();
    let mass = d.rigid_body_mass + d.added_mass.added_mass_at(1.0).unwrap();
    let inertia = mass[(3, 3)] - mass[(1, 3)] * mass[(1, 3)] / mass[(1, 1)];
    let small = run(2.0);
    let expected = 8.0 / 3.0 * dq * 2f64.to_radians() / inertia;
    assert!(
        (small / expected - 1.0).abs() < 0.03,
        "{small} vs {expected}"
    );
    let large = run(20.0);
    assert!(
        large > 8.0 * small && large < 11.0 * small,
        "{small} vs {large}"
    );
}

#[test]
fn a_forced_run_takes_a_and_b_at_the_forcing_frequency() {
    // Issue 20: the tanker forced in heave at 0.45 rad/s took A and B at its
    // heave mode's ω (steady 0.1706 m); the steady response is at the
    // forcing frequency, so A and B are taken there unless --omega says.
    let run = |extra: &[&str]| {
        let mut args = vec![
            "simulate",
            "vessels/tanker.toml",
            "--force",
            "heave:1e7:0.45",
            "--restoring",
            "linear",
            "--format",
            "json",
            "-q",
        ];
        args.extend_from_slice(extra);
        let (code, json, err) = common::hydro_run(&args);
        assert_eq!(code, Some(0), "{err}");
        json
    };
    let default = run(&[]);
    assert_eq!(default["omega_rad_s"].as_f64(), Some(0.45));
    assert_eq!(default, run(&["--omega", "0.45"]));
    let natural = run(&["--omega", "0.65"]);
    let (a, b) = (
        common::simulate_summary(&default, "heave", "steady_amplitude_m"),
        common::simulate_summary(&natural, "heave", "steady_amplitude_m"),
    );
    assert!((a - b).abs() > 1e-3 * a, "{a} vs {b}");
}
