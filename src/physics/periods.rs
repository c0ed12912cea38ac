//! Natural periods in heave, roll and pitch (reference §5): decoupled 1-DOF with
//! frequency-dependent added mass, coupled 6-DOF, damping and forced response.

use super::PhysicsError;
use super::frames::matrix_about_point;
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// Heave, roll and pitch: the DOFs that have a spring (0-based indices 2, 3, 4).
pub const OSCILLATING_DOFS: [usize; 3] = [2, 3, 4];
/// Surge, sway and yaw move freely.
pub const FREE_DOFS: [usize; 3] = [0, 1, 5];
/// Names of the oscillating DOFs, in order.
pub const MODE_NAMES: [&str; 3] = ["heave", "roll", "pitch"];

/// Added mass A(ω) and potential damping B(ω) at strictly increasing finite
/// frequencies (rad/s), in BODY axes about CO; linear between rows.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyTable {
    pub omega: Vec<f64>,
    pub added_mass: Vec<Matrix6<f64>>,
    /// Empty when the table has no damping.
    pub damping: Vec<Matrix6<f64>>,
}

impl FrequencyTable {
    fn interpolate(&self, values: &[Matrix6<f64>], omega: f64) -> Option<Matrix6<f64>> {
        let w = &self.omega;
        let n = w.len();
        if values.is_empty() || !(omega >= w[0] && omega <= w[n - 1]) {
            return None;
        }
        if n == 1 {
            return Some(values[0]);
        }
        let k = w.partition_point(|&v| v <= omega).clamp(1, n - 1);
        let t = (omega - w[k - 1]) / (w[k] - w[k - 1]);
        Some(values[k - 1] * (1.0 - t) + values[k] * t)
    }
}

/// Where the added mass comes from.
#[derive(Debug, Clone, PartialEq)]
#[allow(clippy::large_enum_variant)] // one per problem; boxing buys nothing
pub enum AddedMass {
    /// Frequency-dependent, from a hydrodynamic code or a table.
    Table(FrequencyTable),
    /// The same at every frequency (with optional constant damping).
    Constant {
        added_mass: Matrix6<f64>,
        damping: Matrix6<f64>,
    },
}

impl AddedMass {
    /// A(ω), or `None` outside the table's frequency range (no silent extrapolation).
    pub fn added_mass_at(&self, omega: f64) -> Option<Matrix6<f64>> {
        match self {
            AddedMass::Table(t) => t.interpolate(&t.added_mass, omega),
            AddedMass::Constant { added_mass, .. } => Some(*added_mass),
        }
    }
    /// B(ω) (potential damping), zero when the data have none.
    pub fn damping_at(&self, omega: f64) -> Matrix6<f64> {
        match self {
            AddedMass::Table(t) => t
                .interpolate(&t.damping, omega)
                .unwrap_or_else(Matrix6::zeros),
            AddedMass::Constant { damping, .. } => *damping,
        }
    }
    /// The frequencies at which to look for sign changes, and the range covered.
    fn breakpoints(&self, stiffness_over_mass: f64) -> Vec<f64> {
        match self {
            AddedMass::Table(t) => t.omega.clone(),
            // One segment wide enough for any root: ω² ≤ k/m since A ≥ 0.
            AddedMass::Constant { .. } => {
                vec![0.0, 2.0 * stiffness_over_mass.max(0.0).sqrt() + 1.0]
            }
        }
    }
    /// The same data about the point at r from CO (§3's transport rule).
    pub fn about_point(&self, r: &Vector3<f64>) -> AddedMass {
        match self {
            AddedMass::Table(t) => AddedMass::Table(FrequencyTable {
                omega: t.omega.clone(),
                added_mass: t
                    .added_mass
                    .iter()
                    .map(|a| matrix_about_point(a, r))
                    .collect(),
                damping: t.damping.iter().map(|b| matrix_about_point(b, r)).collect(),
            }),
            AddedMass::Constant {
                added_mass,
                damping,
            } => AddedMass::Constant {
                added_mass: matrix_about_point(added_mass, r),
                damping: matrix_about_point(damping, r),
            },
        }
    }
}

/// The linear undamped and damped system of a floating body about one point.
#[derive(Debug, Clone, PartialEq)]
pub struct OscillationProblem {
    /// G, the restoring matrix.
    pub restoring: Matrix6<f64>,
    /// M_RB, the rigid-body mass matrix.
    pub rigid_body_mass: Matrix6<f64>,
    pub added_mass: AddedMass,
    /// Linear damping outside the potential flow (a WAMIT `.frc`'s external damping).
    pub external_damping: Matrix6<f64>,
}

impl OscillationProblem {
    /// The same problem about the point at r from CO: every matrix moved by
    /// X_P = H(−r)ᵀ X H(−r) (reference §3).
    pub fn about_point(&self, r: &Vector3<f64>) -> OscillationProblem {
        OscillationProblem {
            restoring: matrix_about_point(&self.restoring, r),
            rigid_body_mass: matrix_about_point(&self.rigid_body_mass, r),
            added_mass: self.added_mass.about_point(r),
            external_damping: matrix_about_point(&self.external_damping, r),
        }
    }
    fn total_mass(&self, omega: f64) -> Option<Matrix6<f64>> {
        self.added_mass
            .added_mass_at(omega)
            .map(|a| self.rigid_body_mass + a)
    }
    fn total_damping(&self, omega: f64) -> Matrix6<f64> {
        self.added_mass.damping_at(omega) + self.external_damping
    }
}

impl OscillationProblem {
    /// The problem of a vessel about CO: G from the hydrostatics plus any external
    /// stiffness, M_RB, A(ω) and B(ω) from its dynamics.
    pub fn new(restoring: &Matrix6<f64>, dynamics: &super::vessel::Dynamics) -> OscillationProblem {
        OscillationProblem {
            restoring: restoring + dynamics.external_stiffness,
            rigid_body_mass: dynamics.rigid_body_mass,
            added_mass: dynamics.added_mass.clone(),
            external_damping: dynamics.external_damping,
        }
    }

    /// The same problem with the transverse metacentric height set to `gm_t`:
    /// G44 about the CF becomes W GM_T (reference §5, load conditions).
    pub fn with_transverse_metacentric_height(
        &self,
        cf: &Vector3<f64>,
        weight: f64,
        gm_t: f64,
    ) -> OscillationProblem {
        let mut g_cf = matrix_about_point(&self.restoring, cf);
        g_cf[(3, 3)] = weight * gm_t;
        OscillationProblem {
            restoring: super::frames::matrix_about_origin(&g_cf, cf),
            ..self.clone()
        }
    }

    /// The same problem with the radius of gyration about the CG of DOF `dof`
    /// (3, 4 or 5: roll, pitch, yaw) set to `radius`: I = m R² (reference §5).
    pub fn with_radius_of_gyration(
        &self,
        r_g: &Vector3<f64>,
        mass: f64,
        dof: usize,
        radius: f64,
    ) -> OscillationProblem {
        let mut m_cg = matrix_about_point(&self.rigid_body_mass, r_g);
        m_cg[(dof, dof)] = mass * radius * radius;
        OscillationProblem {
            rigid_body_mass: super::frames::matrix_about_origin(&m_cg, r_g),
            ..self.clone()
        }
    }
}

/// A natural oscillation: frequency, period, damping, and for a coupled mode its
/// shape and the share of each oscillating DOF in its kinetic energy.
#[derive(Debug, Clone, PartialEq)]
pub struct NaturalMode {
    /// Index into [`MODE_NAMES`].
    pub dof: usize,
    /// ω_n (rad/s).
    pub omega: f64,
    /// T_n = 2π/ω_n (s).
    pub period: f64,
    /// ζ, the ratio of damping to critical damping at ω_n.
    pub damping_ratio: f64,
    /// T_d = T_n / √(1 − ζ²) (s), `None` when ζ ≥ 1 (no oscillation).
    pub damped_period: Option<f64>,
    /// Share of heave, roll and pitch in the mode's kinetic energy (sums to 1).
    pub participation: [f64; 3],
    /// Number of solutions of the implicit equation inside the data's range;
    /// the one nearest the starting frequency is reported.
    pub roots_found: usize,
}

/// T_d = 2π / (ω₀ √(1 − ζ²)), the damped period of reference §5.
pub fn damped_period(omega_n: f64, damping_ratio: f64) -> Option<f64> {
    (damping_ratio < 1.0)
        .then(|| 2.0 * std::f64::consts::PI / (omega_n * (1.0 - damping_ratio.powi(2)).sqrt()))
}

/// ζ = d / (2 m ω₀) (reference §5).
pub fn damping_ratio(damping: f64, mass: f64, omega_n: f64) -> f64 {
    damping / (2.0 * mass * omega_n)
}

/// Steady amplitude ratio 1/√((1 − r²)² + (2ζr)²) and phase lag atan2(2ζr, 1 − r²)
/// (rad) of a forced damped oscillator at r = ω/ω₀ (reference §5).
pub fn forced_response(frequency_ratio: f64, damping_ratio: f64) -> (f64, f64) {
    let r = frequency_ratio;
    let re = 1.0 - r * r;
    let im = 2.0 * damping_ratio * r;
    (1.0 / (re * re + im * im).sqrt(), im.atan2(re))
}

/// Roots of a scalar function on the segments between breakpoints, by bisection
/// on every sign change (so it always ends), nearest `start` first.
fn bracketed_roots(f: &dyn Fn(f64) -> Option<f64>, breakpoints: &[f64], start: f64) -> Vec<f64> {
    let samples: Vec<(f64, Option<f64>)> = breakpoints.iter().map(|&w| (w, f(w))).collect();
    let last = samples.len().saturating_sub(1);
    let mut roots = Vec::new();
    for (k, pair) in samples.windows(2).enumerate() {
        let ((a, fa), (b, fb)) = (pair[0], pair[1]);
        let (Some(fa), Some(fb)) = (fa, fb) else {
            continue;
        };
        if fa == 0.0 {
            if a > 0.0 {
                roots.push(a);
            }
        } else if fb == 0.0 {
            // The next segment reports it as its left end, unless there is none.
            if k + 1 == last {
                roots.push(b);
            }
        } else if fa.signum() != fb.signum() {
            roots.push(bisect(f, a, b, fa));
        }
    }
    roots.sort_by(|x, y| (x - start).abs().total_cmp(&(y - start).abs()));
    roots
}

/// Bisection on [a, b] where f(a) has the sign of `fa` and f(b) the other, down
/// to adjacent floating-point numbers.
fn bisect(f: &dyn Fn(f64) -> Option<f64>, a: f64, b: f64, fa: f64) -> f64 {
    let (mut lo, mut hi) = (a, b);
    loop {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            return mid;
        }
        match f(mid) {
            Some(0.0) => return mid,
            Some(fm) if fm.signum() == fa.signum() => lo = mid,
            Some(_) => hi = mid,
            None => return mid,
        }
    }
}

fn out_of_range(what: &str, problem: &OscillationProblem) -> PhysicsError {
    let range = match &problem.added_mass {
        AddedMass::Table(t) => format!(
            " inside the added-mass data's range {:.4}..{:.4} rad/s",
            t.omega[0],
            t.omega[t.omega.len() - 1]
        ),
        AddedMass::Constant { .. } => String::new(),
    };
    PhysicsError::NoSolution(format!("{what}: no natural frequency{range}"))
}

/// Decoupled natural frequency of DOF `dof` (0-based 2, 3 or 4) about the point
/// the problem is written in: the root of ω = √(C_ii / (M_ii + A_ii(ω)))
/// (reference §5, MSS `natfrequency`), as ω²(M_ii + A_ii(ω)) − C_ii = 0.
pub fn decoupled_mode(
    problem: &OscillationProblem,
    dof: usize,
    start: f64,
) -> Result<NaturalMode, PhysicsError> {
    let which = OSCILLATING_DOFS
        .iter()
        .position(|&d| d == dof)
        .expect("dof is 2, 3 or 4");
    let name = MODE_NAMES[which];
    let k = problem.restoring[(dof, dof)];
    let m = problem.rigid_body_mass[(dof, dof)];
    if k <= 0.0 {
        return Err(PhysicsError::NoSolution(format!(
            "{name}: restoring coefficient C{0}{0} = {k:.6e} is not positive, so there is no oscillation",
            dof + 1
        )));
    }
    let f = |w: f64| problem.total_mass(w).map(|mt| w * w * mt[(dof, dof)] - k);
    let roots = bracketed_roots(&f, &problem.added_mass.breakpoints(k / m), start);
    let omega = *roots.first().ok_or_else(|| out_of_range(name, problem))?;
    let mass = problem.total_mass(omega).expect("root lies in range")[(dof, dof)];
    let zeta = damping_ratio(problem.total_damping(omega)[(dof, dof)], mass, omega);
    let mut participation = [0.0; 3];
    participation[which] = 1.0;
    Ok(NaturalMode {
        dof: which,
        omega,
        period: 2.0 * std::f64::consts::PI / omega,
        damping_ratio: zeta,
        damped_period: damped_period(omega, zeta),
        participation,
        roots_found: roots.len(),
    })
}

/// Condenses the free DOFs out of G η = ω² M η: with no spring in surge, sway and
/// yaw their rows give η_f = −M_ff⁻¹ M_fs η_s, leaving
/// (G_ss − G_sf M_ff⁻¹ M_fs) η_s = ω² (M_ss − M_sf M_ff⁻¹ M_fs) η_s.
/// Returns the reduced stiffness, reduced mass and the map η_s → η (6-vector).
fn condense(
    restoring: &Matrix6<f64>,
    mass: &Matrix6<f64>,
) -> Option<(Matrix3<f64>, Matrix3<f64>, nalgebra::Matrix6x3<f64>)> {
    let pick = |x: &Matrix6<f64>, rows: &[usize; 3], cols: &[usize; 3]| {
        Matrix3::from_fn(|i, j| x[(rows[i], cols[j])])
    };
    let (s, f) = (&OSCILLATING_DOFS, &FREE_DOFS);
    let m_ff_inv = pick(mass, f, f).try_inverse()?;
    let free_from_spring = -m_ff_inv * pick(mass, f, s);
    let k = pick(restoring, s, s) + pick(restoring, s, f) * free_from_spring;
    let m = pick(mass, s, s) + pick(mass, s, f) * free_from_spring;
    let mut shape = nalgebra::Matrix6x3::zeros();
    for (i, &d) in s.iter().enumerate() {
        shape[(d, i)] = 1.0;
    }
    for (i, &d) in f.iter().enumerate() {
        for j in 0..3 {
            shape[(d, j)] = free_from_spring[(i, j)];
        }
    }
    Some((k, m, shape))
}

/// One eigenpair of the condensed problem at a fixed frequency.
#[derive(Debug, Clone, Copy)]
struct Eigenpair {
    lambda: f64,
    /// η_s, heave-roll-pitch amplitudes.
    vector: Vector3<f64>,
    participation: [f64; 3],
}

/// The three eigenpairs of M_eff⁻¹ K_eff at one frequency, each assigned to the
/// DOF that dominates its kinetic energy (the assignment of modes to DOFs that
/// maximises the product of participations, so no two modes share a DOF).
fn labelled_eigenpairs(problem: &OscillationProblem, omega: f64) -> Option<[Eigenpair; 3]> {
    let mass = problem.total_mass(omega)?;
    let (k, m, _) = condense(&problem.restoring, &mass)?;
    let system = m.try_inverse()? * k;
    let eigen = system.complex_eigenvalues();
    let mut pairs = Vec::with_capacity(3);
    for lambda in eigen.iter() {
        if lambda.im.abs() > 1e-9 * lambda.re.abs().max(1e-300) {
            return None;
        }
        let shifted = system - Matrix3::identity() * lambda.re;
        let svd = shifted.svd(false, true);
        let v_t = svd.v_t?;
        let (idx, _) = svd.singular_values.argmin();
        let v: Vector3<f64> = v_t.row(idx).transpose();
        let mv = m * v;
        let energy: Vec<f64> = (0..3).map(|i| (v[i] * mv[i]).abs()).collect();
        let total: f64 = energy.iter().sum();
        if total <= 0.0 {
            return None;
        }
        pairs.push(Eigenpair {
            lambda: lambda.re,
            vector: v,
            participation: [energy[0] / total, energy[1] / total, energy[2] / total],
        });
    }
    const PERMUTATIONS: [[usize; 3]; 6] = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ];
    // perm[d] = index of the pair assigned to DOF d.
    let best = PERMUTATIONS.iter().max_by(|a, b| {
        let score = |p: &[usize; 3]| {
            (0..3)
                .map(|d| pairs[p[d]].participation[d].max(1e-300).ln())
                .sum::<f64>()
        };
        score(a).total_cmp(&score(b))
    })?;
    Some([pairs[best[0]], pairs[best[1]], pairs[best[2]]])
}

/// The centre of flotation of a restoring matrix: x = −G35/G33, y = G34/G33
/// (reference §3), in the matrix's own frame.
pub fn centre_of_flotation(restoring: &Matrix6<f64>) -> Vector3<f64> {
    let g = restoring;
    // Adding 0.0 turns −0 into 0, which prints better.
    Vector3::new(
        -g[(2, 4)] / g[(2, 2)] + 0.0,
        g[(2, 3)] / g[(2, 2)] + 0.0,
        0.0,
    )
}

/// Coupled natural mode labelled `which` (0 heave, 1 roll, 2 pitch): the fixed
/// point ω² = λ(ω) of the eigenvalue of det(G − ω²(M_RB + A(ω))) = 0 assigned to
/// that DOF (reference §5). Surge, sway and yaw are free.
///
/// The eigenvalues do not depend on the origin, but the split of a mode's energy
/// between heave and pitch does; modes are therefore labelled about the CF, a
/// physical point, so the labels too are the same from any origin.
pub fn coupled_mode(
    problem: &OscillationProblem,
    which: usize,
    start: f64,
) -> Result<NaturalMode, PhysicsError> {
    let problem = &problem.about_point(&centre_of_flotation(&problem.restoring));
    let name = MODE_NAMES[which];
    let f = |w: f64| labelled_eigenpairs(problem, w).map(|p| w * w - p[which].lambda);
    let scale = problem.restoring[(OSCILLATING_DOFS[which], OSCILLATING_DOFS[which])]
        / problem.rigid_body_mass[(OSCILLATING_DOFS[which], OSCILLATING_DOFS[which])];
    let roots = bracketed_roots(&f, &problem.added_mass.breakpoints(scale), start);
    let omega = *roots.first().ok_or_else(|| out_of_range(name, problem))?;
    let pair = labelled_eigenpairs(problem, omega).expect("root lies in range")[which];
    let mass = problem.total_mass(omega).expect("root lies in range");
    let (_, _, shape) = condense(&problem.restoring, &mass).expect("condensed at the root");
    let full: Vector6<f64> = shape * pair.vector;
    let damping = problem.total_damping(omega);
    // Modal damping of the undamped mode shape (light damping assumed).
    let zeta = damping_ratio(
        (full.transpose() * damping * full)[0],
        (full.transpose() * mass * full)[0],
        omega,
    );
    Ok(NaturalMode {
        dof: which,
        omega,
        period: 2.0 * std::f64::consts::PI / omega,
        damping_ratio: zeta,
        damped_period: damped_period(omega, zeta),
        participation: pair.participation,
        roots_found: roots.len(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn diagonal_problem(k: [f64; 3], m: [f64; 3], a: [f64; 3]) -> OscillationProblem {
        let mut g = Matrix6::zeros();
        let mut mrb = Matrix6::identity() * 1e6;
        let mut am = Matrix6::zeros();
        for i in 0..3 {
            let d = OSCILLATING_DOFS[i];
            g[(d, d)] = k[i];
            mrb[(d, d)] = m[i];
            am[(d, d)] = a[i];
        }
        OscillationProblem {
            restoring: g,
            rigid_body_mass: mrb,
            added_mass: AddedMass::Constant {
                added_mass: am,
                damping: Matrix6::zeros(),
            },
            external_damping: Matrix6::zeros(),
        }
    }

    #[test]
    fn constant_added_mass_gives_closed_form() {
        let p = diagonal_problem([4e6, 9e8, 2e10], [1e6, 5e7, 8e8], [5e5, 1e7, 2e8]);
        for (i, &d) in OSCILLATING_DOFS.iter().enumerate() {
            let exact = (p.restoring[(d, d)]
                / (p.rigid_body_mass[(d, d)] + p.added_mass.added_mass_at(0.0).unwrap()[(d, d)]))
                .sqrt();
            let dec = decoupled_mode(&p, d, 0.5).unwrap();
            let cpl = coupled_mode(&p, i, 0.5).unwrap();
            assert!((dec.omega - exact).abs() < 1e-12 * exact);
            assert!((cpl.omega - exact).abs() < 1e-10 * exact);
            assert!(cpl.participation[i] > 1.0 - 1e-12);
        }
    }

    #[test]
    fn linear_added_mass_has_quadratic_root() {
        // A(ω) = a0 + a1 ω tabulated linearly: ω²(m + a0 + a1 ω) = k is a cubic;
        // check the residual at the reported root instead of a pasted number.
        let (k, m, a0, a1) = (2e6, 1e6, 4e5, 1e5);
        let omega: Vec<f64> = (0..=20).map(|i| i as f64 * 0.25).collect();
        let added_mass = omega
            .iter()
            .map(|w| {
                let mut a = Matrix6::zeros();
                a[(2, 2)] = a0 + a1 * w;
                a
            })
            .collect();
        let mut p = diagonal_problem([k, 1.0, 1.0], [m, 1.0, 1.0], [0.0; 3]);
        p.added_mass = AddedMass::Table(FrequencyTable {
            omega,
            added_mass,
            damping: vec![],
        });
        let mode = decoupled_mode(&p, 2, 0.5).unwrap();
        let w = mode.omega;
        assert!((w * w * (m + a0 + a1 * w) - k).abs() < 1e-6);
    }

    #[test]
    fn root_outside_the_table_is_reported() {
        let omega = vec![2.0, 3.0];
        let added_mass = vec![Matrix6::zeros(), Matrix6::zeros()];
        let mut p = diagonal_problem([1.0, 1.0, 1.0], [1.0, 1.0, 1.0], [0.0; 3]);
        p.added_mass = AddedMass::Table(FrequencyTable {
            omega,
            added_mass,
            damping: vec![],
        });
        let err = decoupled_mode(&p, 2, 0.5).unwrap_err();
        assert!(err.to_string().contains("2.0000..3.0000 rad/s"), "{err}");
    }

    #[test]
    fn forced_response_limits() {
        let (amp, phase) = forced_response(0.0, 0.1);
        assert!((amp - 1.0).abs() < 1e-15 && phase.abs() < 1e-15);
        let (amp, phase) = forced_response(1.0, 0.05);
        assert!((amp - 10.0).abs() < 1e-12);
        assert!((phase - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }

    #[test]
    fn damped_period_closed_form() {
        let t = damped_period(1.0, 0.6).unwrap();
        assert!((t - 2.0 * std::f64::consts::PI / 0.8).abs() < 1e-12);
        assert!(damped_period(1.0, 1.0).is_none());
    }
}
