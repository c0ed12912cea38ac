//! Motion in time (reference §1's equation of motion, slide 2, without wind,
//! waves or control forces): M η̈ + D η̇ + g(η) = 0 about CO, small velocities
//! (ν ≈ η̇, C(ν) ≈ 0), with M = M_RB + A(ω) and D = B(ω) + B_ext held at one
//! frequency ω and g(η) linear (G η) or the nonlinear restoring of §2/§3 plus
//! the external springs K_p η. Integrated by the Dormand–Prince 5(4) pair with
//! an error-controlled step.
//!
//! An undamped heave oscillator, M = 1, G = ω², let go from z = 1 m, follows z = cos ωt:
//!
//! ```
//! use hydro::physics::motion::simulate::{MotionProblem, Tolerance, integrate};
//! use hydro::physics::{Matrix6, PhysicsError, Vector6};
//!
//! let omega = 0.5;
//! let g = Matrix6::from_diagonal_element(omega * omega);
//! let restoring = |eta: &Vector6<f64>| -> Result<Vector6<f64>, PhysicsError> { Ok(g * eta) };
//! let problem = MotionProblem {
//!     mass: Matrix6::identity(),
//!     damping: Matrix6::zeros(),
//!     quadratic_roll_damping: 0.0,
//!     restoring: &restoring,
//!     forcing: None,
//! };
//! let mut start = Vector6::zeros();
//! start[2] = 1.0;
//! let tolerance = Tolerance { relative: 1e-10, absolute_position: 1e-12, absolute_velocity: 1e-12 };
//! let trace = integrate(&problem, (start, Vector6::zeros()), 30.0, 0.5, tolerance).unwrap();
//! assert_eq!(trace.samples.len(), 61);
//! for s in &trace.samples {
//!     assert!((s.eta[2] - (omega * s.t).cos()).abs() < 1e-8);
//! }
//! ```

use crate::physics::PhysicsError;
use nalgebra::{Matrix6, Vector6};

/// The state: η and η̇.
pub type State = (Vector6<f64>, Vector6<f64>);

/// g(η) as a function of η.
pub type RestoringFunction<'a> = &'a dyn Fn(&Vector6<f64>) -> Result<Vector6<f64>, PhysicsError>;

/// τ(t), an external force on the right-hand side.
pub type ForcingFunction<'a> = &'a dyn Fn(f64) -> Vector6<f64>;

/// What drives one run: M η̈ + D η̇ + d_q |φ̇| φ̇ + g(η) = τ(t).
pub struct MotionProblem<'a> {
    pub mass: Matrix6<f64>,
    pub damping: Matrix6<f64>,
    /// d_q, a quadratic roll damping moment d_q |φ̇| φ̇ (N·m·s²/rad²), 0 for none.
    pub quadratic_roll_damping: f64,
    /// g(η), the restoring force (it sits on the left-hand side).
    pub restoring: RestoringFunction<'a>,
    /// τ(t), if the body is forced.
    pub forcing: Option<ForcingFunction<'a>>,
}

/// One output sample.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    pub t: f64,
    pub eta: Vector6<f64>,
    pub velocity: Vector6<f64>,
}

/// The run: samples every `output_step` from 0 to `duration`, and the number
/// of integration steps taken (accepted and rejected).
pub struct Trace {
    pub samples: Vec<Sample>,
    pub steps: usize,
}

/// Step control: the local error of the 5th-order solution against the 4th,
/// per component |e_i| / (atol + rtol |y_i|), kept ≤ 1 in the max norm.
#[derive(Debug, Clone, Copy)]
pub struct Tolerance {
    pub relative: f64,
    pub absolute_position: f64,
    pub absolute_velocity: f64,
}

/// The step limit: a run needing more is refused rather than left running
/// (a step costs about 2 µs: 2 M steps are 4 s).
pub const MAX_STEPS: usize = 2_000_000;

/// Every 10 000 steps, the steps the whole run would take at the rate so far:
/// a run that would pass [`MAX_STEPS`] (a forcing of 1e308 rad/s, a mass of
/// 1e40 kg against its stiffness) is refused within milliseconds, saying how
/// many it would need, instead of running to the limit.
fn check_step_budget(steps: usize, t: f64, duration: f64) -> Result<(), PhysicsError> {
    if steps > MAX_STEPS {
        return Err(PhysicsError::NoSolution(format!(
            "the integration needed more than {MAX_STEPS} steps by t = {t:.3} s; shorten --duration or check the input for extreme values"
        )));
    }
    if steps.is_multiple_of(10_000) {
        let projected = steps as f64 * duration / t.max(f64::MIN_POSITIVE);
        if projected > MAX_STEPS as f64 {
            return Err(PhysicsError::NoSolution(format!(
                "the integration would need about {projected:.3e} steps for {duration:.3} s (at most {MAX_STEPS}; {steps} took it to t = {t:.4e} s): the time scale is too short for the duration; shorten --duration or check the input for extreme values (a forcing frequency, a mass or a stiffness)"
            )));
        }
    }
    Ok(())
}

/// The damping force D η̇ + d_q |φ̇| φ̇ (the quadratic term on roll only).
pub fn damping_force(
    linear: &Matrix6<f64>,
    quadratic_roll: f64,
    velocity: &Vector6<f64>,
) -> Vector6<f64> {
    let mut force = linear * velocity;
    force[3] += quadratic_roll * velocity[3].abs() * velocity[3];
    force
}

/// M⁻¹, or the error that M is singular (`what` names M).
pub(super) fn inverse_mass(p: &MotionProblem, what: &str) -> Result<Matrix6<f64>, PhysicsError> {
    p.mass
        .try_inverse()
        .ok_or_else(|| PhysicsError::Singular(format!("{what} is singular")))
}

/// η̈ = M⁻¹ (τ(t) − μ − D η̇ − d_q |φ̇| φ̇ − g(η)), with `memory` the force μ
/// of a Cummins run (zero for the constant-coefficient one); non-finite values
/// are an error.
pub(super) fn acceleration(
    p: &MotionProblem,
    inverse_mass: &Matrix6<f64>,
    t: f64,
    eta: &Vector6<f64>,
    velocity: &Vector6<f64>,
    memory: &Vector6<f64>,
) -> Result<Vector6<f64>, PhysicsError> {
    let g = (p.restoring)(eta)?;
    let damping = damping_force(&p.damping, p.quadratic_roll_damping, velocity);
    let force = p.forcing.map_or_else(Vector6::zeros, |f| f(t));
    let a = inverse_mass * (force - memory - damping - g);
    if a.iter().all(|v| v.is_finite()) {
        Ok(a)
    } else {
        Err(PhysicsError::NonFinite("the acceleration".into()))
    }
}

// Butcher tableau of Dormand and Prince (1980).
const DP_C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const DP_A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
// First same as last: the fifth-order weights are the last stage's row.
const DP_B5: [f64; 7] = {
    let a = DP_A[6];
    [a[0], a[1], a[2], a[3], a[4], a[5], 0.0]
};
const DP_B4: [f64; 7] = [
    5179.0 / 57600.0,
    0.0,
    7571.0 / 16695.0,
    393.0 / 640.0,
    -92097.0 / 339200.0,
    187.0 / 2100.0,
    1.0 / 40.0,
];

/// The step's error norm: the largest of the fifth- and fourth-order
/// solutions' difference in each position and velocity, over the absolute
/// plus relative tolerance.
fn error_norm(fifth: &State, fourth: &State, state: &State, tol: &Tolerance) -> f64 {
    let mut err: f64 = 0.0;
    for i in 0..6 {
        let ep = (fifth.0[i] - fourth.0[i]).abs()
            / (tol.absolute_position + tol.relative * fifth.0[i].abs().max(state.0[i].abs()));
        let ev = (fifth.1[i] - fourth.1[i]).abs()
            / (tol.absolute_velocity + tol.relative * fifth.1[i].abs().max(state.1[i].abs()));
        err = err.max(ep).max(ev);
    }
    err
}

/// Integrates from `start` over `duration` seconds (Dormand–Prince 5(4),
/// FSAL, step grown or shrunk by 0.9 (1/err)^(1/5) within [0.2, 5]), landing
/// exactly on each output time.
pub fn integrate(
    p: &MotionProblem,
    start: State,
    duration: f64,
    output_step: f64,
    tol: Tolerance,
) -> Result<Trace, PhysicsError> {
    if !(duration > 0.0 && output_step > 0.0 && duration.is_finite() && output_step.is_finite()) {
        return Err(PhysicsError::InvalidValue {
            what: "duration and output step".into(),
            expected: "positive, finite times".into(),
            got: format!("{duration} s, {output_step} s"),
        });
    }
    let inverse_mass = inverse_mass(p, "M_RB + A")?;
    let f = |t: f64, s: &State| -> Result<State, PhysicsError> {
        Ok((
            s.1,
            acceleration(p, &inverse_mass, t, &s.0, &s.1, &Vector6::zeros())?,
        ))
    };
    let combine = |s: &State, k: &[State], w: &[f64], h: f64| -> State {
        let mut out = *s;
        for (ki, wi) in k.iter().zip(w) {
            if *wi != 0.0 {
                out.0 += ki.0 * (h * wi);
                out.1 += ki.1 * (h * wi);
            }
        }
        out
    };
    let mut samples = vec![Sample {
        t: 0.0,
        eta: start.0,
        velocity: start.1,
    }];
    let mut state = start;
    let mut t = 0.0;
    let mut h = output_step.min(duration) / 10.0;
    let mut k1 = f(0.0, &state)?;
    let mut steps = 0;
    let outputs = (duration / output_step + 1e-9).floor() as usize;
    for n in 1..=outputs {
        let target = n as f64 * output_step;
        while t < target - 1e-12 * target.max(1.0) {
            steps += 1;
            check_step_budget(steps, t, duration)?;
            let h_step = h.min(target - t);
            let mut k: Vec<State> = Vec::with_capacity(7);
            k.push(k1);
            for stage in 1..7 {
                let s = combine(&state, &k, &DP_A[stage][..stage], h_step);
                k.push(f(t + DP_C[stage] * h_step, &s)?);
            }
            let fifth = combine(&state, &k, &DP_B5, h_step);
            let fourth = combine(&state, &k, &DP_B4, h_step);
            let err = error_norm(&fifth, &fourth, &state, &tol);
            if !err.is_finite() {
                return Err(PhysicsError::NonFinite(
                    "the integration error estimate".into(),
                ));
            }
            let factor = if err == 0.0 {
                5.0
            } else {
                (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
            };
            if err <= 1.0 {
                t += h_step;
                state = fifth;
                k1 = k[6]; // first same as last
            }
            h = (h_step * factor).max(1e-12 * output_step);
        }
        t = target;
        samples.push(Sample {
            t,
            eta: state.0,
            velocity: state.1,
        });
    }
    Ok(Trace { samples, steps })
}

/// The DOF a run in time excites most: a force's DOF when it starts from
/// rest, else the one of heave, roll and pitch whose initial offset stores
/// the most restoring energy (offset × √G_ii).
pub fn excited_dof(start: &Vector6<f64>, restoring: &Matrix6<f64>, forced: Option<usize>) -> usize {
    if let Some(d) = forced
        && start.amax() == 0.0
    {
        return d;
    }
    (2..5)
        .max_by(|&a, &b| {
            (start[a] * restoring[(a, a)].sqrt())
                .abs()
                .total_cmp(&(start[b] * restoring[(b, b)].sqrt()).abs())
        })
        .unwrap_or(2)
}

/// The time grid of a run: its length and output step (s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeGrid {
    pub duration: f64,
    pub output_step: f64,
}

/// Samples a run may print (10⁶): beyond, the output is not for reading.
pub const MAX_SAMPLES: f64 = 1e6;

/// The time grid of a run over modes of periods `periods` (s): the duration
/// asked for, else 20 of the slowest periods (room for the decay to show);
/// the output step asked for, else a 100th of the fastest period (a smooth
/// curve). Refused unless both are positive and finite with at most
/// [`MAX_SAMPLES`] samples.
pub fn time_grid(
    periods: &[f64],
    duration: Option<f64>,
    output_step: Option<f64>,
) -> Result<TimeGrid, PhysicsError> {
    let slowest = periods.iter().copied().fold(0.0, f64::max);
    let fastest = periods.iter().copied().fold(f64::INFINITY, f64::min);
    let duration = duration.unwrap_or(20.0 * slowest);
    let output_step = output_step.unwrap_or(fastest / 100.0);
    if !(duration > 0.0
        && duration.is_finite()
        && output_step > 0.0
        && duration / output_step <= MAX_SAMPLES)
    {
        return Err(PhysicsError::InvalidValue {
            what: "time grid".into(),
            expected: "positive times with at most 10⁶ samples".into(),
            got: format!("duration {duration} s, output step {output_step} s"),
        });
    }
    Ok(TimeGrid {
        duration,
        output_step,
    })
}

/// The frequency at which constant A(ω) and B(ω) are taken in a run in time
/// (the equation of motion with frequency-independent coefficients, Fossen
/// §4's model): the one asked for; else a harmonic force's ω, since the
/// steady response, and with it the radiation force, is at the forcing
/// frequency; else the natural frequency of the excited DOF's coupled mode
/// (free decay oscillates there), else the first mode's.
pub fn coefficient_frequency(
    asked: Option<f64>,
    forcing_omega: Option<f64>,
    modes: &[crate::physics::motion::periods::NaturalMode],
    excited: usize,
) -> Option<f64> {
    asked.or(forcing_omega).or_else(|| {
        modes
            .iter()
            .filter(|m| m.dof == excited)
            .chain(modes.iter())
            .next()
            .map(|m| m.omega)
    })
}

/// Heel and trim beyond which the restoring of the formulas (§2's G, §3's
/// wall-sided g(η)) is no longer what the hull feels: the wall-sided
/// formulas hold while the deck edge and bilge stay out of the waterline,
/// some 20–30° for a ship; past a right angle they describe no hull.
pub const SMALL_ANGLE_LIMIT_DEG: f64 = 30.0;

/// The largest |roll| and |pitch| a trace reaches (rad), for the warning
/// that the restoring formulas were taken beyond [`SMALL_ANGLE_LIMIT_DEG`].
pub fn largest_rotations(trace: &Trace) -> (f64, f64) {
    trace.samples.iter().fold((0.0_f64, 0.0_f64), |(r, p), s| {
        (r.max(s.eta[3].abs()), p.max(s.eta[4].abs()))
    })
}

/// Where a body whose restoring force at η = 0 is g(0) comes to rest, to first
/// order: the heave, roll and pitch δ of G₃₄₅ δ = −g₃₄₅(0) (reference §3's
/// linear restoring); `None` when that block of G is singular.
pub fn static_offset(at_rest: &Vector6<f64>, g: &Matrix6<f64>) -> Option<nalgebra::Vector3<f64>> {
    let block = g.fixed_view::<3, 3>(2, 2).into_owned();
    block.lu().solve(&-at_rest.fixed_rows::<3>(2).into_owned())
}

/// Upward zero crossings of x(t) (linear between samples) and the positive
/// peaks (parabola through the three samples around each maximum).
pub fn crossings_and_peaks(t: &[f64], x: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let mut crossings = Vec::new();
    let mut peaks = Vec::new();
    for k in 1..x.len() {
        if x[k - 1] < 0.0 && x[k] >= 0.0 {
            crossings.push(t[k - 1] + (t[k] - t[k - 1]) * (-x[k - 1]) / (x[k] - x[k - 1]));
        }
        if k + 1 < x.len() && x[k] > x[k - 1] && x[k] >= x[k + 1] && x[k] > 0.0 {
            let (a, b, c) = (x[k - 1], x[k], x[k + 1]);
            let denom = a - 2.0 * b + c;
            peaks.push(if denom != 0.0 {
                b - (a - c) * (a - c) / (8.0 * denom)
            } else {
                b
            });
        }
    }
    (crossings, peaks)
}

/// The period measured from the mean spacing of the upward zero crossings, and
/// the logarithmic decrement δ = ln(x_k / x_{k+1}) averaged over successive
/// peaks (reference §5: δ = 2πζ/√(1 − ζ²) for a linear oscillator).
pub fn measured_period_and_decrement(t: &[f64], x: &[f64]) -> (Option<f64>, Option<f64>) {
    let (crossings, peaks) = crossings_and_peaks(t, x);
    let period = (crossings.len() >= 2)
        .then(|| (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64);
    let decrement = (peaks.len() >= 2 && peaks.iter().all(|&p| p > 0.0))
        .then(|| (peaks[0] / peaks[peaks.len() - 1]).ln() / (peaks.len() - 1) as f64);
    (period, decrement)
}

/// Half the peak-to-peak range over the trace's last quarter: the steady
/// amplitude of a forced motion once its transient has died away.
pub fn steady_amplitude(x: &[f64]) -> f64 {
    let tail = &x[x.len() * 3 / 4..];
    if tail.is_empty() {
        return 0.0;
    }
    let (lo, hi) = tail
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(*v), h.max(*v))
        });
    0.5 * (hi - lo)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_time_grid_defaults_to_twenty_slow_periods_at_a_hundredth_of_the_fast_one() {
        let g = time_grid(&[8.0, 12.5, 9.0], None, None).unwrap();
        assert_eq!(
            g,
            TimeGrid {
                duration: 250.0,
                output_step: 0.08
            }
        );
        let g = time_grid(&[8.0], Some(60.0), Some(0.5)).unwrap();
        assert_eq!(
            g,
            TimeGrid {
                duration: 60.0,
                output_step: 0.5
            }
        );
        // 10⁶ samples pass, one more is refused; so is a zero or infinite time.
        assert!(time_grid(&[1.0], Some(1e6), Some(1.0)).is_ok());
        assert!(time_grid(&[1.0], Some(1e6 + 1.0), Some(1.0)).is_err());
        assert!(time_grid(&[1.0], Some(0.0), None).is_err());
        assert!(time_grid(&[1.0], Some(f64::INFINITY), None).is_err());
    }

    #[test]
    fn the_static_offset_solves_the_heave_roll_pitch_block() {
        // G₃₄₅ with a heave–pitch coupling; δ = −G₃₄₅⁻¹ g(0), checked by
        // putting it back: G₃₄₅ δ + g(0) = 0.
        let mut g = Matrix6::zeros();
        g[(2, 2)] = 2.0e7;
        g[(3, 3)] = 5.0e8;
        g[(4, 4)] = 9.0e9;
        g[(2, 4)] = 1.0e8;
        g[(4, 2)] = 1.0e8;
        let at_rest = Vector6::new(3.0, -1.0, 4.0e5, 2.0e6, -3.0e7, 8.0);
        let d = static_offset(&at_rest, &g).unwrap();
        let back = g.fixed_view::<3, 3>(2, 2) * d + at_rest.fixed_rows::<3>(2);
        assert!(back.amax() < 1e-9 * 3.0e7, "{back}");
        assert!(static_offset(&at_rest, &Matrix6::zeros()).is_none());
    }
}
