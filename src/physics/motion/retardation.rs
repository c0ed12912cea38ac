//! Motion in time with frequency-dependent added mass and damping: the
//! Cummins equation (Cummins 1962, with Ogilvie's 1964 relations),
//!
//!   [M_RB + A(∞)] η̈ + ∫₀ᵗ K(t − τ) η̇(τ) dτ + D_ext η̇ + g(η) = τ(t),
//!
//! with the retardation functions K(t) = (2/π) ∫₀^∞ B(ω) cos(ωt) dω and A(∞)
//! from Ogilvie's relation A(ω) = A(∞) − (1/ω) ∫₀^∞ K(t) sin(ωt) dt. A
//! frequency-domain table gives both: B(ω) is taken piecewise linear between its
//! frequencies (from B = 0 at ω = 0 when the table starts above 0) and zero
//! beyond its last, and K is integrated exactly for that B.
//!
//! With B constant up to ω_c = 1 rad/s and zero beyond, K(t) = (2/π) B sin(ω_c t)/t:
//!
//! ```
//! use hydro::physics::motion::added_mass::FrequencyTable;
//! use hydro::physics::motion::retardation::retardation_function;
//! use hydro::physics::Matrix6;
//!
//! let b = 1.0e5;
//! let table = FrequencyTable {
//!     omega: vec![0.0, 1.0],
//!     added_mass: vec![Matrix6::identity(); 2],
//!     damping: vec![Matrix6::identity() * b; 2],
//!     infinite_frequency: None,
//! };
//! for t in [0.5, 2.0, 7.0] {
//!     let k = retardation_function(&table, t);
//!     let exact = 2.0 / std::f64::consts::PI * b * f64::sin(t) / t;
//!     assert!((k[(2, 2)] - exact).abs() < 1e-9 * b);
//! }
//! ```

use super::periods::FrequencyTable;
use super::simulate::{MotionProblem, Sample, State, Trace, acceleration, inverse_mass};
use crate::physics::PhysicsError;
use nalgebra::{Matrix6, Vector6};

/// K(t) on a uniform grid t_j = j·dt, j = 0 … n, and A(∞).
#[derive(Debug, Clone)]
pub struct Retardation {
    pub dt: f64,
    pub kernel: Vec<Matrix6<f64>>,
    /// A(∞): as the table states it (WAMIT's PER = 0 rows), else by Ogilvie's
    /// relation, the mean over the table's frequencies.
    pub added_mass_infinity: Matrix6<f64>,
    /// Whether A(∞) is the table's own (else Ogilvie's estimate).
    pub added_mass_infinity_stated: bool,
    /// The largest |Ogilvie's estimate at one frequency − A(∞)| over the
    /// frequencies, relative to the largest diagonal entry of A(∞): how
    /// consistent A, B and A(∞) are.
    pub added_mass_infinity_spread: f64,
}

/// ∫ B(ω) cos(ωt) dω over one segment where B runs linearly from b0 at w0 to
/// b1 at w1 (each entry of the 6×6 matrices), exactly: by parts,
/// [B sin(ωt)/t + B' cos(ωt)/t²]. For ωt small across the segment the
/// cancellation of that form is avoided by Simpson's rule, exact to
/// O((w1 − w0)⁵ t⁴).
fn segment_cosine(w0: f64, w1: f64, b0: &Matrix6<f64>, b1: &Matrix6<f64>, t: f64) -> Matrix6<f64> {
    let width = w1 - w0;
    if t * width < 1e-2 {
        let mid = (b0 + b1) * 0.5;
        let wm = 0.5 * (w0 + w1);
        return (b0 * (w0 * t).cos() + mid * (4.0 * (wm * t).cos()) + b1 * (w1 * t).cos())
            * (width / 6.0);
    }
    let slope = (b1 - b0) / width;
    let (s0, c0) = (w0 * t).sin_cos();
    let (s1, c1) = (w1 * t).sin_cos();
    (b1 * s1 - b0 * s0) / t + slope * ((c1 - c0) / (t * t))
}

/// The table's frequencies and damping, from ω = 0 (B = 0 there when the
/// table starts above it).
fn damping_from_zero(table: &FrequencyTable) -> (Vec<f64>, Vec<Matrix6<f64>>) {
    let mut omega = table.omega.clone();
    let mut damping = table.damping.clone();
    if omega.first().is_some_and(|&w| w > 0.0) {
        omega.insert(0, 0.0);
        damping.insert(0, Matrix6::zeros());
    }
    (omega, damping)
}

/// How much of B(ω) a table leaves out at its high end: the largest diagonal
/// B_ii at its last frequency over that entry's peak (0 for a table whose
/// damping has died away, 1 for one cut off at its peak).
pub fn damping_cut_off(table: &FrequencyTable) -> f64 {
    let Some(last) = table.damping.last() else {
        return 0.0;
    };
    (0..6)
        .map(|i| {
            let peak = table
                .damping
                .iter()
                .map(|b| b[(i, i)].abs())
                .fold(0.0, f64::max);
            if peak > 0.0 {
                last[(i, i)].abs() / peak
            } else {
                0.0
            }
        })
        .fold(0.0, f64::max)
}

/// K(t) = (2/π) ∫₀^ω_max B(ω) cos(ωt) dω for the piecewise-linear B of the
/// table (the module doc).
pub fn retardation_function(table: &FrequencyTable, t: f64) -> Matrix6<f64> {
    let (omega, damping) = damping_from_zero(table);
    kernel_at(&omega, &damping, t)
}

/// [`retardation_function`] on the table already started at ω = 0.
fn kernel_at(omega: &[f64], damping: &[Matrix6<f64>], t: f64) -> Matrix6<f64> {
    let mut k = Matrix6::zeros();
    for s in 1..omega.len() {
        k += segment_cosine(omega[s - 1], omega[s], &damping[s - 1], &damping[s], t);
    }
    k * (2.0 / std::f64::consts::PI)
}

/// K(t) on t = 0, dt, …, up to `duration`, and A(∞): the table's own when it
/// states one, else by Ogilvie's relation at every frequency of the table
/// above 0 (the integral over the kernel's grid by the trapezoidal rule),
/// averaged.
pub fn retardation(
    table: &FrequencyTable,
    dt: f64,
    duration: f64,
) -> Result<Retardation, PhysicsError> {
    if table.damping.is_empty() || table.omega.len() < 2 {
        return Err(PhysicsError::InvalidValue {
            what: "hydrodynamic data".into(),
            expected: "a table of A(ω) and B(ω) at two frequencies or more (the retardation functions come from B(ω))".into(),
            got: format!("{} frequencies", table.omega.len()),
        });
    }
    if !(dt > 0.0 && duration > dt && (duration / dt) <= 1e6) {
        return Err(PhysicsError::InvalidValue {
            what: "retardation grid".into(),
            expected: "0 < dt < duration, at most 10⁶ steps".into(),
            got: format!("dt = {dt} s, duration = {duration} s"),
        });
    }
    let n = (duration / dt).ceil() as usize;
    let (omega, damping) = damping_from_zero(table);
    let kernel: Vec<Matrix6<f64>> = (0..=n)
        .map(|j| kernel_at(&omega, &damping, j as f64 * dt))
        .collect();
    if kernel.iter().any(|k| k.iter().any(|v| !v.is_finite())) {
        return Err(PhysicsError::NonFinite("the retardation functions".into()));
    }
    let estimates: Vec<Matrix6<f64>> = table
        .omega
        .iter()
        .zip(&table.added_mass)
        .filter(|(w, _)| **w > 0.0)
        .map(|(&w, a)| {
            let mut integral = Matrix6::zeros();
            for (j, k) in kernel.iter().enumerate() {
                let weight = if j == 0 || j == n { 0.5 } else { 1.0 };
                integral += k * (weight * (w * j as f64 * dt).sin());
            }
            a + integral * (dt / w)
        })
        .collect();
    let mean = estimates.iter().sum::<Matrix6<f64>>() / estimates.len() as f64;
    let infinity = table.infinite_frequency.unwrap_or(mean);
    let scale = (0..6).map(|i| infinity[(i, i)].abs()).fold(0.0, f64::max);
    let spread = estimates
        .iter()
        .map(|e| (e - infinity).amax())
        .fold(0.0, f64::max)
        / scale.max(1e-300);
    Ok(Retardation {
        dt,
        kernel,
        added_mass_infinity: infinity,
        added_mass_infinity_stated: table.infinite_frequency.is_some(),
        added_mass_infinity_spread: spread,
    })
}

/// Kernel products a Cummins run may take (5·10⁷, a few seconds): each
/// step sums the memory over all of it.
pub const MAX_KERNEL_PRODUCTS: f64 = 5e7;

/// The integration grid of a Cummins run: RK4 at a step h of a 200th of the
/// fastest period, a whole number of steps an output sample (the kernel is
/// sampled at h/2); the memory no longer than the run. Refused, saying how
/// much work it would take, when (duration/h)(memory/h) exceeds
/// [`MAX_KERNEL_PRODUCTS`]. Returns (h, memory) in s.
pub fn cummins_grid(
    output_step: f64,
    fastest_period: f64,
    duration: f64,
    memory: f64,
) -> Result<(f64, f64), PhysicsError> {
    let per_sample = (output_step / (fastest_period / 200.0)).ceil().max(1.0);
    let h = output_step / per_sample;
    let memory = memory.min(duration);
    let work = (duration / h) * (memory / h);
    if work.is_nan() || work > MAX_KERNEL_PRODUCTS {
        return Err(PhysicsError::InvalidValue {
            what: "Cummins run".into(),
            expected: format!(
                "at most {MAX_KERNEL_PRODUCTS:.0e} kernel products; shorten the memory (K(t) has mostly decayed within a minute) or the duration"
            ),
            got: format!(
                "a {memory} s memory over a {duration} s run at a step of {h:.4} s: {work:.1e}"
            ),
        });
    }
    Ok((h, memory))
}

/// What drives a Cummins run: [M_RB + A(∞)] η̈ + μ(t) + D η̇ + d_q |φ̇| φ̇ +
/// g(η) = τ(t), μ(t) = ∫₀ᵗ K(t − τ) η̇(τ) dτ (only as much of the past as the
/// kernel holds).
pub struct CumminsProblem<'a> {
    /// The equation without the memory: its mass is M_RB + A(∞), its damping
    /// what there is besides the radiation's (external, moorings, viscous).
    pub motion: MotionProblem<'a>,
    pub retardation: &'a Retardation,
}

/// The kernel as the integrator reads it: each entry K_ij that is not zero,
/// at whole steps (K(m h)) and half steps (K((m + ½) h)), each stored
/// backwards, so that the memory sum runs forwards through both the kernel and
/// the history.
struct Memory {
    entries: Vec<(usize, usize, Vec<f64>, Vec<f64>)>,
    /// ν_j(t_k), a history per DOF.
    history: [Vec<f64>; 6],
}

/// Σ a_k b_k in four interleaved sums (which the compiler keeps in vector
/// registers; one running sum would be a chain of dependent additions).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = a4
        .remainder()
        .iter()
        .zip(b4.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in a4.zip(b4) {
        for l in 0..4 {
            acc[l] += x[l] * y[l];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

impl Memory {
    fn new(r: &Retardation, capacity: usize) -> Memory {
        let mut entries = Vec::new();
        for i in 0..6 {
            for j in 0..6 {
                if r.kernel.iter().any(|k| k[(i, j)] != 0.0) {
                    let backwards = |skip: usize| -> Vec<f64> {
                        let mut v: Vec<f64> = r
                            .kernel
                            .iter()
                            .skip(skip)
                            .step_by(2)
                            .map(|k| k[(i, j)])
                            .collect();
                        v.reverse();
                        v
                    };
                    entries.push((i, j, backwards(0), backwards(1)));
                }
            }
        }
        Memory {
            entries,
            history: std::array::from_fn(|_| Vec::with_capacity(capacity)),
        }
    }

    fn push(&mut self, v: &Vector6<f64>) {
        for (d, h) in self.history.iter_mut().enumerate() {
            h.push(v[d]);
        }
    }

    /// ∫₀^t_n K(t_n + c h − τ) ν(τ) dτ, c = `half`/2 ∈ {0, ½, 1}, by the
    /// trapezoidal rule over the stored velocities ν(t_0) … ν(t_n) as far back
    /// as the kernel reaches: K((n − k + c) h) is K(m h) with m = n − k (+ 1
    /// for c = 1), or K((m + ½) h) for c = ½.
    fn past(&self, half: usize, h: f64) -> Vector6<f64> {
        let n = self.history[0].len() - 1;
        let mut mu = Vector6::zeros();
        for (i, j, whole, halves) in &self.entries {
            // Backwards: the last entry is m = 0 (m = 1 for c = 1).
            let kernel = match half {
                0 => &whole[..],
                1 => &halves[..],
                _ => &whole[..whole.len().saturating_sub(1)],
            };
            let len = (n + 1).min(kernel.len());
            if len < 2 {
                continue;
            }
            let k = &kernel[kernel.len() - len..];
            let v = &self.history[*j][n + 1 - len..=n];
            let ends = 0.5 * (k[0] * v[0] + k[len - 1] * v[len - 1]);
            mu[*i] += (dot(k, v) - ends) * h;
        }
        mu
    }
}

/// Integrates a Cummins problem from `start` with the classical fourth-order
/// Runge–Kutta method at the kernel's step dt (fixed: the memory is kept at
/// those times), the convolution by the trapezoidal rule over the stored
/// velocities plus the part of the step the stage reaches (the kernel is
/// sampled at half steps for the midpoint stages, so `retardation.dt` must be
/// half the step). Samples every `output_step`, a whole number of steps.
pub fn integrate_cummins(
    p: &CumminsProblem,
    start: State,
    duration: f64,
    output_step: f64,
) -> Result<Trace, PhysicsError> {
    let r = p.retardation;
    let h = 2.0 * r.dt;
    let every = (output_step / h).round().max(1.0) as usize;
    if !(duration > 0.0 && duration.is_finite()) || duration / h > 1e7 {
        return Err(PhysicsError::InvalidValue {
            what: "duration".into(),
            expected: "a positive time of at most 10⁷ steps".into(),
            got: format!("{duration} s at a step of {h} s"),
        });
    }
    let inverse_mass = inverse_mass(&p.motion, "M_RB + A(∞)")?;
    let steps = (duration / h).round() as usize;
    let mut memory = Memory::new(r, steps + 1);
    memory.push(&start.1);
    let mut samples = vec![Sample {
        t: 0.0,
        eta: start.0,
        velocity: start.1,
    }];
    let mut state = start;
    for n in 0..steps {
        let t = n as f64 * h;
        // The past's share of μ at t_n, t_n + h/2 and t_n + h; the stage adds
        // the last part, [t_n, t_n + c h], by the trapezoid with its own ν.
        let past = [memory.past(0, h), memory.past(1, h), memory.past(2, h)];
        let newest = state.1;
        let accel = |tau: f64, s: &State, half: usize| {
            let c = half as f64 / 2.0;
            let mu = past[half] + (r.kernel[half] * newest + r.kernel[0] * s.1) * (0.5 * c * h);
            let a = acceleration(&p.motion, &inverse_mass, tau, &s.0, &s.1, &mu)?;
            Ok::<_, PhysicsError>((s.1, a))
        };
        let add = |s: &State, k: &State, f: f64| (s.0 + k.0 * f, s.1 + k.1 * f);
        let k1 = accel(t, &state, 0)?;
        let k2 = accel(t + h / 2.0, &add(&state, &k1, h / 2.0), 1)?;
        let k3 = accel(t + h / 2.0, &add(&state, &k2, h / 2.0), 1)?;
        let k4 = accel(t + h, &add(&state, &k3, h), 2)?;
        state = (
            state.0 + (k1.0 + (k2.0 + k3.0) * 2.0 + k4.0) * (h / 6.0),
            state.1 + (k1.1 + (k2.1 + k3.1) * 2.0 + k4.1) * (h / 6.0),
        );
        memory.push(&state.1);
        if (n + 1) % every == 0 {
            samples.push(Sample {
                t: (n + 1) as f64 * h,
                eta: state.0,
                velocity: state.1,
            });
        }
    }
    Ok(Trace { samples, steps })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cummins_step_divides_the_output_step_and_the_work_is_bounded() {
        // Fastest period 10 s: h ≤ 0.05 s, a whole number of steps in 0.2 s.
        let (h, memory) = cummins_grid(0.2, 10.0, 100.0, 60.0).unwrap();
        assert_eq!((h, memory), (0.05, 60.0));
        // The memory no longer than the run.
        assert_eq!(cummins_grid(0.2, 10.0, 30.0, 60.0).unwrap().1, 30.0);
        // (3600/0.05)² = 5.2e9 products: refused.
        assert!(cummins_grid(0.2, 10.0, 3600.0, 3600.0).is_err());
    }

    #[test]
    fn the_cut_off_is_the_last_damping_over_its_peak() {
        let entry = |v: f64| {
            let mut m = Matrix6::zeros();
            m[(3, 3)] = v;
            m
        };
        let mut table = FrequencyTable {
            omega: vec![0.5, 1.0, 2.0],
            added_mass: vec![Matrix6::zeros(); 3],
            damping: vec![entry(1.0), entry(4.0), entry(1.0)],
            infinite_frequency: None,
        };
        assert_eq!(damping_cut_off(&table), 0.25);
        table.damping[2] = entry(4.0);
        assert_eq!(damping_cut_off(&table), 1.0);
        table.damping.clear();
        assert_eq!(damping_cut_off(&table), 0.0);
    }
}
