//! The Cummins equation (issue 13's bonus): the retardation functions against
//! a closed form, A(∞) by Ogilvie's relation against WAMIT's own infinite-
//! frequency added mass, the memory integrator against the state-space form of
//! an exponential kernel (with a quadratic roll damping too, against the
//! augmented system by Dormand–Prince), and a forced run against the
//! frequency-domain response with the same A(ω), B(ω).

mod common;

use hydro::input::vessel_file::load_vessel;
use hydro::physics::Vector6;
use hydro::physics::motion::periods::{AddedMass, FrequencyTable};
use hydro::physics::motion::retardation::{
    CumminsProblem, Retardation, integrate_cummins, retardation, retardation_function,
};
use hydro::physics::motion::simulate::{MotionProblem, Tolerance, integrate};
use nalgebra::{Complex, Matrix3, Matrix6};
use std::f64::consts::PI;

fn tanker_table() -> FrequencyTable {
    let l = load_vessel(std::path::Path::new("vessels/tanker.toml")).unwrap();
    match &l.dynamics.as_ref().unwrap().added_mass {
        AddedMass::Table(t) => t.clone(),
        _ => panic!("the tanker has a table"),
    }
}

#[test]
fn retardation_function_of_a_quadratic_damping_curve() {
    // B(ω) = b (1 − ω/Ω)² on [0, Ω], 0 beyond: K(t) = (2/π) ∫ B cos ωt dω
    // = (2bΩ/π) (2/s² − 2 sin s / s³), s = Ωt (1/3 at s = 0), by parts in the
    // test. The table samples B at 2001 frequencies (the code integrates the
    // piecewise-linear B between them exactly).
    let (b, big) = (3.0e6, 4.0);
    let omega: Vec<f64> = (0..=2000).map(|k| big * k as f64 / 2000.0).collect();
    let entry = |v: f64| {
        let mut m = Matrix6::zeros();
        m[(2, 2)] = v;
        m
    };
    let table = FrequencyTable {
        omega: omega.clone(),
        added_mass: omega.iter().map(|_| Matrix6::zeros()).collect(),
        damping: omega
            .iter()
            .map(|w| entry(b * (1.0 - w / big).powi(2)))
            .collect(),
        infinite_frequency: None,
    };
    let k0 = 2.0 * b * big / PI / 3.0;
    for t in [0.0, 1e-4, 0.01, 0.3, 1.0, 2.5, 7.0, 20.0, 55.5] {
        let s = big * t;
        let expected = if s < 1e-3 {
            k0 * (1.0 - s * s / 10.0)
        } else {
            2.0 * b * big / PI * (2.0 / (s * s) - 2.0 * s.sin() / s.powi(3))
        };
        let got = retardation_function(&table, t)[(2, 2)];
        assert!(
            (got - expected).abs() < 1e-6 * k0,
            "t = {t}: {got} vs {expected}"
        );
    }
}

#[test]
fn ogilvies_infinite_frequency_added_mass_is_wamits() {
    // The tanker's .1 carries A(∞) (PER = 0), which the periods do not use:
    // A(∞) from its B(ω) and A(ω) by Ogilvie's relation agrees with it.
    let stated = tanker_table();
    let mut unstated = stated.clone();
    unstated.infinite_frequency = None;
    let r = retardation(&unstated, 0.025, 60.0).unwrap();
    assert!(!r.added_mass_infinity_stated);
    // WAMIT's own rows, read here by hand: PER = 0, Ā_ij ρ (ULEN = 1), with
    // WAMIT's axes (y to port, z up) turned into BODY's (y to starboard, z
    // down): sway, heave, pitch and yaw change sign, surge and roll do not.
    let text = std::fs::read_to_string("vessels/mss/tanker/tanker.1").unwrap();
    let flips = |i: usize| matches!(i, 2 | 3 | 5 | 6) as i32;
    let mut wamit = Matrix6::zeros();
    for line in text.lines() {
        let t: Vec<f64> = line
            .split_whitespace()
            .map(|s| s.parse().unwrap())
            .collect();
        if t[0] == 0.0 {
            let (i, j) = (t[1] as usize, t[2] as usize);
            let sign = if (flips(i) + flips(j)) % 2 == 0 {
                1.0
            } else {
                -1.0
            };
            wamit[(i - 1, j - 1)] = sign * t[3] * 1025.0;
        }
    }
    let read = stated.infinite_frequency.expect("PER = 0 rows read");
    assert!(
        (read - wamit).amax() <= 1e-12 * wamit.amax(),
        "{read} vs {wamit}"
    );
    // A table that states A(∞) drives the Cummins run with it.
    let used = retardation(&stated, 0.025, 60.0).unwrap();
    assert!(used.added_mass_infinity_stated);
    assert_eq!(used.added_mass_infinity, read);
    for i in 0..6 {
        let (ours, theirs) = (r.added_mass_infinity[(i, i)], wamit[(i, i)]);
        assert!(
            (ours / theirs - 1.0).abs() < 0.015,
            "A{0}{0}(∞): {ours} vs WAMIT's {theirs}",
            i + 1
        );
    }
}

/// g(η) of a linear spring on one DOF.
type Spring = Box<dyn Fn(&Vector6<f64>) -> Result<Vector6<f64>, hydro::physics::PhysicsError>>;

/// One DOF with mass `m`, a spring `c` and the kernel K = k e^{−at} sampled
/// at half steps of `h` over `memory` seconds (A(∞) = 0); the other DOFs have
/// unit mass and no force, so they stay at rest.
fn one_dof_with_exponential_kernel(
    dof: usize,
    (m, c, k, a): (f64, f64, f64, f64),
    h: f64,
    memory: f64,
) -> (Retardation, Matrix6<f64>, Spring) {
    let kernel: Vec<Matrix6<f64>> = (0..=(memory / (h / 2.0)).round() as usize)
        .map(|j| {
            let mut e = Matrix6::zeros();
            e[(dof, dof)] = k * (-a * j as f64 * h / 2.0).exp();
            e
        })
        .collect();
    let r = Retardation {
        dt: h / 2.0,
        kernel,
        added_mass_infinity: Matrix6::zeros(),
        added_mass_infinity_stated: false,
        added_mass_infinity_spread: 0.0,
    };
    let mut mass = Matrix6::identity();
    mass[(dof, dof)] = m;
    let restoring: Spring = Box::new(move |eta: &Vector6<f64>| {
        let mut g = Vector6::zeros();
        g[dof] = c * eta[dof];
        Ok(g)
    });
    (r, mass, restoring)
}

/// The largest error over 25 s of the heave decay below at step h.
fn exponential_kernel_error(h: f64) -> f64 {
    let (m, c, k, a) = (2.0e6, 2.0e7, 1.5e6, 0.8);
    let (r, mass, restoring) = one_dof_with_exponential_kernel(2, (m, c, k, a), h, 30.0);
    let p = CumminsProblem {
        motion: MotionProblem {
            mass,
            damping: Matrix6::zeros(),
            quadratic_roll_damping: 0.0,
            restoring: &restoring,
            forcing: None,
        },
        retardation: &r,
    };
    let mut start = Vector6::zeros();
    start[2] = 1.0;
    let trace = integrate_cummins(&p, (start, Vector6::zeros()), 25.0, 0.1).unwrap();
    assert_eq!(trace.samples.len(), 251);
    let system = Matrix3::new(0.0, 1.0, 0.0, -c / m, 0.0, -1.0 / m, 0.0, k, -a);
    trace
        .samples
        .iter()
        .map(|s| {
            let expected = (system * s.t).exp() * nalgebra::Vector3::new(1.0, 0.0, 0.0);
            (s.eta[2] - expected[0]).abs()
        })
        .fold(0.0, f64::max)
}

#[test]
fn quadratic_roll_damping_with_memory_equals_the_augmented_system() {
    // Roll alone from φ₀ = 25°: I φ̈ + ∫ k e^{−a(t−τ)} φ̇ dτ + d_q |φ̇| φ̇ + c φ = 0.
    // With μ' = −a μ + k φ̇ as a second-order DOF's velocity (surge: unit mass,
    // damping a, coupled −k to roll's velocity; roll feels μ through D₄₁ = 1)
    // the same equation is M η̈ + D η̇ + d_q |φ̇| φ̇ + g = 0, which the
    // Dormand–Prince integrator of the constant-coefficient runs solves with
    // no memory integral at all.
    let (inertia, c, k, a, d_q) = (5.0e8, 8.0e8, 2.0e8, 0.6, 1.5e9);
    let (h, duration) = (0.005, 30.0);
    let (r, mass, restoring) = one_dof_with_exponential_kernel(3, (inertia, c, k, a), h, duration);
    let mut start = Vector6::zeros();
    start[3] = 25f64.to_radians();
    let cummins = |d_q: f64| {
        let p = CumminsProblem {
            motion: MotionProblem {
                mass,
                damping: Matrix6::zeros(),
                quadratic_roll_damping: d_q,
                restoring: &restoring,
                forcing: None,
            },
            retardation: &r,
        };
        integrate_cummins(&p, (start, Vector6::zeros()), duration, 0.1).unwrap()
    };
    let mut damping = Matrix6::zeros();
    damping[(0, 0)] = a;
    damping[(0, 3)] = -k;
    damping[(3, 0)] = 1.0;
    let augmented = MotionProblem {
        mass,
        damping,
        quadratic_roll_damping: d_q,
        restoring: &restoring,
        forcing: None,
    };
    let tol = Tolerance {
        relative: 1e-11,
        absolute_position: 1e-13,
        absolute_velocity: 1e-13,
    };
    let reference = integrate(&augmented, (start, Vector6::zeros()), duration, 0.1, tol).unwrap();
    let worst = |trace: &hydro::physics::motion::simulate::Trace| {
        trace
            .samples
            .iter()
            .zip(&reference.samples)
            .map(|(s, e)| {
                assert!((s.t - e.t).abs() < 1e-9);
                (s.eta[3] - e.eta[3]).abs() / start[3]
            })
            .fold(0.0, f64::max)
    };
    let with = worst(&cummins(d_q));
    let without = worst(&cummins(0.0));
    assert!(with < 1e-5, "largest roll error {with} of φ₀");
    // The quadratic term matters at this size: leaving it out is far off.
    assert!(without > 100.0 * with, "{without} vs {with}");
}

#[test]
fn the_memory_integral_is_the_state_space_form_of_an_exponential_kernel() {
    // Heave alone from x₀ = 1 m: (m + A∞) ẍ + ∫ k e^{−a(t−τ)} ẋ dτ + c x = 0
    // is the linear system [x, ẋ, μ]' with μ' = −a μ + k ẋ, solved here by its
    // matrix exponential. The trapezoidal memory makes the method second
    // order: halving the step quarters the error.
    let coarse = exponential_kernel_error(0.01);
    let fine = exponential_kernel_error(0.005);
    assert!(fine < 5e-5, "largest error {fine} m at h = 0.005 s");
    let order = (coarse / fine).log2();
    assert!(
        (1.8..2.3).contains(&order),
        "order {order} ({coarse}, {fine})"
    );
}

#[test]
fn a_forced_cummins_run_settles_to_the_frequency_domain_response() {
    // The tanker forced in heave at ω: the steady amplitude of the time
    // domain (Cummins, linear restoring) against |X3| of
    // (C − ω²(M_RB + A(ω)) + iω(B(ω) + B_ext)) X = F e3 solved here with the
    // same .1 data at ω. They differ by how consistent WAMIT's A and B are
    // and by B cut off at ω = 6 rad/s: within 1 %.
    let l = load_vessel(std::path::Path::new("vessels/tanker.toml")).unwrap();
    let d = l.dynamics.as_ref().unwrap();
    let g = hydro::physics::hydrostatics::restoring::restoring_matrix(&l.vessel).unwrap()
        + d.external_stiffness;
    for omega in [0.45, 0.64, 0.9] {
        let f = 1.0e7;
        let force = format!("heave:{f}:{omega}");
        let (code, json, err) = common::hydro_run(&[
            "simulate",
            "vessels/tanker.toml",
            "--cummins",
            "--restoring",
            "linear",
            "--force",
            &force,
            "--duration",
            "600",
            "--output-step",
            "0.1",
            "--format",
            "json",
        ]);
        assert_eq!(code, Some(0), "{err}");
        assert_eq!(json["radiation"], "cummins");
        let steady = common::simulate_summary(&json, "heave", "steady_amplitude_m");
        let a = d.added_mass.added_mass_at(omega).unwrap();
        let b = d.added_mass.damping_at(omega) + d.external_damping;
        let m = d.rigid_body_mass + a;
        let z = Matrix6::from_fn(|i, j| {
            Complex::new(g[(i, j)] - omega * omega * m[(i, j)], omega * b[(i, j)])
        });
        let mut rhs = nalgebra::Vector6::from_element(Complex::new(0.0, 0.0));
        rhs[2] = Complex::new(f, 0.0);
        let x = z.lu().solve(&rhs).unwrap();
        let expected = x[2].norm();
        assert!(
            (steady / expected - 1.0).abs() < 0.01,
            "ω = {omega}: {steady} m vs {expected} m"
        );
    }
}

#[test]
fn cummins_takes_the_quadratic_roll_damping_from_the_command_line() {
    // The tanker rolled to 10°: the quadratic term adds to the roll decrement
    // (the term itself is checked against the augmented system above).
    let decrement = |d_q: &str| {
        let (code, json, err) = common::hydro_run(&[
            "simulate",
            "vessels/tanker.toml",
            "--phi",
            "10",
            "--cummins",
            "--roll-damping-quadratic",
            d_q,
            "--duration",
            "200",
            "--format",
            "json",
        ]);
        assert_eq!(code, Some(0), "{err}");
        assert_eq!(json["radiation"], "cummins");
        common::simulate_summary(&json, "roll", "log_decrement")
    };
    let (without, with) = (decrement("0"), decrement("3e10"));
    assert!(with > without * 1.05, "{with} vs {without}");
}
