//! Natural periods in heave, roll and pitch (reference §5): decoupled 1-DOF with
//! frequency-dependent added mass, coupled 6-DOF, damping and forced response.
//!
//! Roll of a body with G44 = 4·10⁶ N·m/rad, I44 = 2·10⁵ kg·m² and A44 = 10⁴
//! kg·m²: ω = √(G44/(I44 + A44)) and T = 2π/ω, and at resonance the
//! amplitude ratio of a forced oscillator is 1/(2ζ).
//!
//! ```
//! use hydro::physics::motion::added_mass::AddedMass;
//! use hydro::physics::motion::periods::{OscillationProblem, decoupled_mode, forced_response};
//! use hydro::physics::Matrix6;
//!
//! let mut g = Matrix6::zeros();
//! g[(3, 3)] = 4e6;
//! let mut m = Matrix6::identity() * 1e4;
//! m[(3, 3)] = 2e5;
//! let mut a = Matrix6::zeros();
//! a[(3, 3)] = 1e4;
//! let problem = OscillationProblem {
//!     restoring: g,
//!     rigid_body_mass: m,
//!     added_mass: AddedMass::Constant { added_mass: a, damping: Matrix6::zeros() },
//!     external_damping: Matrix6::zeros(),
//! };
//! let roll = decoupled_mode(&problem, 3, 0.5).unwrap();
//! let omega = (4e6f64 / 2.1e5).sqrt();
//! assert!((roll.omega - omega).abs() < 1e-9 * omega);
//! assert!((roll.period - 2.0 * std::f64::consts::PI / omega).abs() < 1e-9);
//! assert!((forced_response(1.0, 0.05).0 - 10.0).abs() < 1e-12);
//! ```

use crate::physics::PhysicsError;
use crate::physics::frames::matrix_about_point;
use crate::physics::linalg;
use nalgebra::{DMatrix, DVector, Matrix6, Vector3};

/// Heave, roll and pitch: the DOFs that have a spring (0-based indices 2, 3, 4).
pub const OSCILLATING_DOFS: [usize; 3] = [2, 3, 4];
/// Surge, sway and yaw move freely.
pub const FREE_DOFS: [usize; 3] = [0, 1, 5];
/// Names of the oscillating DOFs, in order.
pub const MODE_NAMES: [&str; 3] = ["heave", "roll", "pitch"];
/// Names of all six DOFs, in BODY order.
pub const DOF_NAMES: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];

pub use super::added_mass::{AddedMass, FrequencyTable};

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
    /// The problem at another loading: G the reloaded vessel's (`restoring`,
    /// with the same external stiffness), M_RB about the CG scaled by m/m₀ (the
    /// radii of gyration kept) and moved from the old CG `from` to the new one
    /// `to`; added mass and damping kept as they are (they belong to the hull's
    /// shape, not its mass).
    pub fn at_mass(
        &self,
        restoring: &Matrix6<f64>,
        external_stiffness: &Matrix6<f64>,
        mass_ratio: f64,
        from: &Vector3<f64>,
        to: &Vector3<f64>,
    ) -> OscillationProblem {
        let about_cg = matrix_about_point(&self.rigid_body_mass, from) * mass_ratio;
        OscillationProblem {
            restoring: restoring + external_stiffness,
            rigid_body_mass: crate::physics::frames::matrix_about_origin(&about_cg, to),
            added_mass: self.added_mass.clone(),
            external_damping: self.external_damping,
        }
    }

    /// The problem of a vessel about CO: G from the hydrostatics plus any external
    /// stiffness, M_RB, A(ω) and B(ω) from its dynamics.
    pub fn new(
        restoring: &Matrix6<f64>,
        dynamics: &crate::physics::vessel::Dynamics,
    ) -> OscillationProblem {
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
            restoring: crate::physics::frames::matrix_about_origin(&g_cf, cf),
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
            rigid_body_mass: crate::physics::frames::matrix_about_origin(&m_cg, r_g),
            ..self.clone()
        }
    }
}

/// A natural oscillation: frequency, period, damping, and for a coupled mode the
/// share of each DOF in its kinetic energy.
#[derive(Debug, Clone, PartialEq)]
pub struct NaturalMode {
    /// The DOF the mode is named after (BODY index, 0-based: 2 heave, 3 roll,
    /// 4 pitch): the one given for a decoupled mode, the one with the largest
    /// share of the kinetic energy for a coupled mode.
    pub dof: usize,
    /// ω_n (rad/s).
    pub omega: f64,
    /// T_n = 2π/ω_n (s).
    pub period: f64,
    /// ζ, the ratio of damping to critical damping at ω_n: for a coupled mode
    /// from the damped eigenproblem (`damped_modes`), for a decoupled one
    /// d/(2 m ω_n), which is the same for one DOF.
    pub damping_ratio: f64,
    /// ζ of the undamped mode shape, φᵀDφ / (2ω φᵀMφ) (equal to
    /// `damping_ratio` for a decoupled mode).
    pub modal_damping_ratio: f64,
    /// T_d = T_n / √(1 − ζ²) (s), `None` when ζ ≥ 1 (no oscillation).
    pub damped_period: Option<f64>,
    /// Share of each DOF in the mode's kinetic energy (sums to 1; zero for the
    /// free DOFs, which follow the others).
    pub participation: [f64; 6],
    /// Solutions with the same name inside the data's range (decoupled: of the
    /// implicit equation; coupled: modes named after the same DOF).
    pub roots_found: usize,
    /// The rows of the frequency table between which the root lies; `None` for
    /// constant added mass, whose roots are exact.
    pub bracket: Option<(f64, f64)>,
    /// Why ζ and the damped period are the light-damping estimates from the
    /// undamped shape rather than the damped eigenproblem's (its iteration
    /// did not converge), for the command to warn; `None` when solved.
    pub damped_fallback: Option<String>,
}

impl NaturalMode {
    /// The name of the DOF the mode is named after.
    pub fn name(&self) -> &'static str {
        DOF_NAMES[self.dof]
    }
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

/// The damping ratio a forced response is drawn at: `given`, else the mode's
/// own ζ at ω₀ from the data. A potential damping that vanishes (a sphere's
/// roll about its centre) comes out of the data as ±1e-8: round-off, taken as
/// 0, and the value replaced is returned beside ζ for a note; a clearly
/// negative ζ from the data is an error (the response would grow without
/// bound).
pub fn response_damping_ratio(
    mode_zeta: f64,
    given: Option<f64>,
) -> Result<(f64, Option<f64>), PhysicsError> {
    let zeta = match given {
        Some(z) => (z, None),
        None if mode_zeta < 0.0 && mode_zeta > -1e-6 => (0.0, Some(mode_zeta)),
        None if mode_zeta < 0.0 => {
            return Err(PhysicsError::InvalidValue {
                what: "the data's damping at ω₀".into(),
                expected: "ζ ≥ 0 (give a damping ratio)".into(),
                got: format!("ζ = {mode_zeta} (negative damping)"),
            });
        }
        None => (mode_zeta, None),
    };
    if !(zeta.0.is_finite() && zeta.0 >= 0.0) {
        return Err(PhysicsError::InvalidValue {
            what: "damping ratio".into(),
            expected: "ζ ≥ 0".into(),
            got: zeta.0.to_string(),
        });
    }
    Ok(zeta)
}

/// One point of a forced response: r = ω/ω₀, ω (rad/s), the amplitude ratio
/// and the phase lag (rad) of [`forced_response`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResponsePoint {
    pub ratio: f64,
    pub omega: f64,
    pub amplitude: f64,
    pub phase: f64,
}

/// The forced response of [`forced_response`] at each of `ratios` ≥ 0, for a
/// mode of natural frequency `omega_0` (rad/s) and damping ratio `zeta`; an
/// undamped resonance (ζ = 0 at r = 1) is an error, its amplitude unbounded.
pub fn forced_response_curve(
    omega_0: f64,
    zeta: f64,
    ratios: &[f64],
) -> Result<Vec<ResponsePoint>, PhysicsError> {
    ratios
        .iter()
        .map(|&ratio| {
            if ratio.is_nan() || ratio < 0.0 {
                return Err(PhysicsError::InvalidValue {
                    what: "frequency ratio".into(),
                    expected: "r ≥ 0".into(),
                    got: ratio.to_string(),
                });
            }
            let (amplitude, phase) = forced_response(ratio, zeta);
            if !amplitude.is_finite() {
                return Err(PhysicsError::NoSolution(format!(
                    "undamped (ζ = 0) resonance at r = {ratio}: the amplitude is unbounded"
                )));
            }
            Ok(ResponsePoint {
                ratio,
                omega: ratio * omega_0,
                amplitude,
                phase,
            })
        })
        .collect()
}

/// Points sampled inside each interval of the frequency table when looking for
/// sign changes, so that two roots between the same two rows are both seen.
const SAMPLES_PER_INTERVAL: usize = 4;
/// Bisection halves a finite bracket; 1100 halvings reach adjacent doubles from
/// any bracket inside [0, f64::MAX], so the bound is never what stops it.
const MAX_BISECTIONS: usize = 1100;

/// A root of a scalar function and the table rows that bracket it.
#[derive(Debug, Clone, Copy)]
struct Root {
    omega: f64,
    bracket: (f64, f64),
}

/// A value that must be finite, or an error naming it.
fn finite(what: &str, v: f64) -> Result<f64, PhysicsError> {
    finite_or(v, || what.to_string())
}

/// [`finite`] with the name made only when needed (hot loops).
fn finite_or(v: f64, what: impl FnOnce() -> String) -> Result<f64, PhysicsError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(PhysicsError::NonFinite(what()))
    }
}

/// Every root of f between the first and last row of the table: f is sampled at
/// each row and at points between rows, every sign change is refined by
/// bisection, and a sample that is exactly zero (above ω = 0) is a root.
fn table_roots(
    f: &dyn Fn(f64) -> Result<f64, PhysicsError>,
    rows: &[f64],
) -> Result<Vec<Root>, PhysicsError> {
    let roots = branch_roots(&|w| Ok(vec![f(w)?]), 1, rows)?;
    Ok(roots.into_iter().map(|(_, r)| r).collect())
}

/// [`table_roots`] for `n` functions sampled together (`f(ω)[k]` is branch k),
/// as (branch, root): the eigenvalues of one frequency serve every branch.
fn branch_roots(
    f: &dyn Fn(f64) -> Result<Vec<f64>, PhysicsError>,
    n: usize,
    rows: &[f64],
) -> Result<Vec<(usize, Root)>, PhysicsError> {
    let mut roots = Vec::new();
    let mut previous: Option<(f64, Vec<f64>)> = None;
    for (k, pair) in rows.windows(2).enumerate() {
        let (a, b) = (pair[0], pair[1]);
        let first = if k == 0 { 0 } else { 1 };
        for s in first..=SAMPLES_PER_INTERVAL {
            let w = if s == SAMPLES_PER_INTERVAL {
                b
            } else {
                a + (b - a) * s as f64 / SAMPLES_PER_INTERVAL as f64
            };
            let values = f(w)?;
            for branch in 0..n {
                let fw = values[branch];
                if fw == 0.0 {
                    if w > 0.0 {
                        roots.push((
                            branch,
                            Root {
                                omega: w,
                                bracket: (a, b),
                            },
                        ));
                    }
                } else if let Some((wp, fp)) = &previous
                    && fp[branch] != 0.0
                    && (fp[branch] > 0.0) != (fw > 0.0)
                {
                    let scalar = |x: f64| Ok(f(x)?[branch]);
                    roots.push((
                        branch,
                        Root {
                            omega: bisect(&scalar, *wp, w, fp[branch])?,
                            bracket: (a, b),
                        },
                    ));
                }
            }
            previous = Some((w, values));
        }
    }
    Ok(roots)
}

/// Bisection on [lo, hi] where f(lo) has the sign of `f_lo` and f(hi) the other,
/// down to adjacent floating-point numbers (at most [`MAX_BISECTIONS`] steps).
fn bisect(
    f: &dyn Fn(f64) -> Result<f64, PhysicsError>,
    mut lo: f64,
    mut hi: f64,
    f_lo: f64,
) -> Result<f64, PhysicsError> {
    for _ in 0..MAX_BISECTIONS {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            return Ok(mid);
        }
        let fm = f(mid)?;
        if fm == 0.0 {
            return Ok(mid);
        }
        if (fm > 0.0) == (f_lo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(0.5 * (lo + hi))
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

/// Why a DOF with restoring coefficient `k` has no oscillation, if it has none.
fn no_spring(name: &str, dof: usize, k: f64) -> Option<PhysicsError> {
    if k > 0.0 {
        return None;
    }
    let text = if k == 0.0 {
        format!(
            "{name}: no restoring (C{0}{0} = 0), so no natural period",
            dof + 1
        )
    } else {
        format!(
            "{name}: restoring coefficient C{0}{0} = {k:.6e} is not positive (unstable), so there is no oscillation",
            dof + 1
        )
    };
    Some(PhysicsError::NoSolution(text))
}

/// Decoupled natural frequency of DOF `dof` (0-based; surge, sway and yaw only
/// where a mooring or controller restores them) about the point
/// the problem is written in: the root of ω = √(C_ii / (M_ii + A_ii(ω)))
/// (reference §5, MSS `natfrequency`), as ω²(M_ii + A_ii(ω)) − C_ii = 0; with
/// constant added mass the closed form ω = √(C_ii / (M_ii + A_ii)). Of several
/// roots the one nearest `start` (rad/s) is taken.
pub fn decoupled_mode(
    problem: &OscillationProblem,
    dof: usize,
    start: f64,
) -> Result<NaturalMode, PhysicsError> {
    let name = DOF_NAMES.get(dof).copied().unwrap_or("?");
    if dof >= 6 {
        return Err(PhysicsError::InvalidValue {
            what: "DOF".into(),
            expected: "0 … 5".into(),
            got: dof.to_string(),
        });
    }
    let k = finite(&format!("C{0}{0}", dof + 1), problem.restoring[(dof, dof)])?;
    if let Some(e) = no_spring(name, dof, k) {
        return Err(e);
    }
    let mass_at = |w: f64| -> Result<f64, PhysicsError> {
        let total = problem
            .total_mass(w)
            .ok_or_else(|| out_of_range(name, problem))?;
        finite_or(total[(dof, dof)], || format!("M{0}{0} + A{0}{0}", dof + 1))
    };
    // (ω, the table rows around it)
    let roots: Vec<(f64, Option<(f64, f64)>)> = match &problem.added_mass {
        AddedMass::Constant { .. } => {
            let total = mass_at(0.0)?;
            if total <= 0.0 {
                return Err(PhysicsError::InvalidValue {
                    what: format!("{name}: M{0}{0} + A{0}{0}", dof + 1),
                    expected: "a positive mass".into(),
                    got: format!("{total:e}"),
                });
            }
            let omega = finite(&format!("{name} natural frequency"), (k / total).sqrt())?;
            vec![(omega, None)]
        }
        AddedMass::Table(t) => {
            let f = |w: f64| {
                finite_or(w * w * mass_at(w)? - k, || {
                    format!("{name} frequency equation")
                })
            };
            table_roots(&f, &t.omega)?
                .into_iter()
                .map(|r| (r.omega, Some(r.bracket)))
                .collect()
        }
    };
    let omegas: Vec<f64> = roots.iter().map(|r| r.0).collect();
    let nearest = nearest_index(&omegas, start).ok_or_else(|| out_of_range(name, problem))?;
    let (omega, bracket) = roots[nearest];
    if omega <= 0.0 {
        return Err(out_of_range(name, problem));
    }
    let mass = mass_at(omega)?;
    let zeta = finite(
        &format!("{name} damping ratio"),
        damping_ratio(problem.total_damping(omega)[(dof, dof)], mass, omega),
    )?;
    let mut participation = [0.0; 6];
    participation[dof] = 1.0;
    Ok(NaturalMode {
        dof,
        omega,
        period: 2.0 * std::f64::consts::PI / omega,
        damping_ratio: zeta,
        modal_damping_ratio: zeta,
        damped_period: damped_period(omega, zeta),
        participation,
        roots_found: roots.len(),
        bracket,
        damped_fallback: None,
    })
}

fn nearest_index(values: &[f64], start: f64) -> Option<usize> {
    (0..values.len()).min_by(|&a, &b| {
        (values[a] - start)
            .abs()
            .total_cmp(&(values[b] - start).abs())
    })
}

/// The DOFs with a spring: those whose row of G has an entry above 1e-6 of its
/// largest (a "neutrally buoyant" vehicle whose W and B differ in the tenth
/// digit has no surge spring). The others (surge, sway and yaw of a free body; heave too under
/// water) move freely and are condensed out.
pub fn restored_dofs(restoring: &Matrix6<f64>) -> Vec<usize> {
    let scale = restoring.amax();
    (0..6)
        .filter(|&i| (0..6).any(|j| restoring[(i, j)].abs() > 1e-6 * scale))
        .collect()
}

/// The problem with the free DOFs condensed out. Their rows of G η = ω² M η
/// have no spring, so η_f = −M_ff⁻¹ M_fs η_s, leaving
/// (G_ss − G_sf M_ff⁻¹ M_fs) η_s = ω² (M_ss − M_sf M_ff⁻¹ M_fs) η_s.
struct Condensed {
    stiffness: DMatrix<f64>,
    mass: DMatrix<f64>,
    /// The map η_s → η (6 × n).
    shape: DMatrix<f64>,
}

fn condense(
    restoring: &Matrix6<f64>,
    mass: &Matrix6<f64>,
    springs: &[usize],
) -> Result<Condensed, PhysicsError> {
    let free: Vec<usize> = (0..6).filter(|d| !springs.contains(d)).collect();
    let pick = |x: &Matrix6<f64>, rows: &[usize], cols: &[usize]| {
        DMatrix::from_fn(rows.len(), cols.len(), |i, j| x[(rows[i], cols[j])])
    };
    let s = springs;
    let m_ff = pick(mass, &free, &free);
    if !mass.iter().all(|v| v.is_finite()) {
        return Err(PhysicsError::NonFinite("the mass matrix M_RB + A".into()));
    }
    let m_ff_inv = if free.is_empty() {
        m_ff
    } else {
        m_ff.try_inverse().ok_or_else(|| {
            PhysicsError::Singular("the mass matrix of the free DOFs is singular".into())
        })?
    };
    let free_from_spring = -&m_ff_inv * pick(mass, &free, s);
    let stiffness = pick(restoring, s, s) + pick(restoring, s, &free) * &free_from_spring;
    let reduced_mass = pick(mass, s, s) + pick(mass, s, &free) * &free_from_spring;
    let mut shape = DMatrix::zeros(6, s.len());
    for (i, &d) in s.iter().enumerate() {
        shape[(d, i)] = 1.0;
    }
    for (i, &d) in free.iter().enumerate() {
        for j in 0..s.len() {
            shape[(d, j)] = free_from_spring[(i, j)];
        }
    }
    Ok(Condensed {
        stiffness,
        mass: reduced_mass,
        shape,
    })
}

/// M_eff⁻¹ K_eff of the condensed problem at one frequency.
fn system_matrix(c: &Condensed) -> Result<DMatrix<f64>, PhysicsError> {
    let inverse = c.mass.clone().try_inverse().ok_or_else(|| {
        PhysicsError::Singular("the condensed mass matrix M_RB + A is singular".into())
    })?;
    let system = inverse * &c.stiffness;
    linalg::ensure_finite("M⁻¹G", &system)?;
    Ok(system)
}

/// The eigenvalues λ_k(ω) of the condensed problem sorted by size: each is a
/// continuous function of ω (where a pair turns complex, its real part).
fn sorted_eigenvalues(c: &Condensed) -> Result<Vec<f64>, PhysicsError> {
    let mut values: Vec<f64> = linalg::eigenvalues("M⁻¹G", &system_matrix(c)?)?
        .into_iter()
        .map(|(re, _)| re)
        .collect();
    values.sort_by(f64::total_cmp);
    Ok(values)
}

/// The centre of flotation of a restoring matrix: x = −G35/G33, y = G34/G33
/// (reference §3), in the matrix's own frame; `None` without a waterplane
/// (G33 ≤ 0, as under water).
pub fn centre_of_flotation(restoring: &Matrix6<f64>) -> Option<Vector3<f64>> {
    let g = restoring;
    if g[(2, 2)].is_nan() || g[(2, 2)] <= 0.0 {
        return None;
    }
    // Adding 0.0 turns −0 into 0, which prints better.
    let cf = Vector3::new(
        -g[(2, 4)] / g[(2, 2)] + 0.0,
        g[(2, 3)] / g[(2, 2)] + 0.0,
        0.0,
    );
    cf.iter().all(|v| v.is_finite()).then_some(cf)
}

/// The CG read back from a rigid-body mass matrix about CO, whose upper right
/// block is m S(r_g)ᵀ (reference §3): r_g = [M26, −M16, M15] / m.
pub fn centre_of_gravity(rigid_body_mass: &Matrix6<f64>) -> Vector3<f64> {
    let m = rigid_body_mass;
    if m[(0, 0)].is_nan() || m[(0, 0)] <= 0.0 {
        return Vector3::zeros();
    }
    Vector3::new(m[(1, 5)], -m[(0, 5)], m[(0, 4)]) / m[(0, 0)]
}

/// The physical point where the DOFs decouple best: the CF of a floating body,
/// the CG of one without a waterplane.
pub fn decoupling_point(problem: &OscillationProblem) -> (&'static str, Vector3<f64>) {
    match centre_of_flotation(&problem.restoring) {
        Some(cf) => ("CF", cf),
        None => ("CG", centre_of_gravity(&problem.rigid_body_mass)),
    }
}

/// The coupled natural modes (reference §5): every solution of
/// det(G − ω²(M_RB + A(ω))) = 0 inside the data's range, in increasing ω.
///
/// The DOFs without a spring are condensed out exactly. The eigenvalues λ_k(ω)
/// of the condensed problem, sorted by size, are continuous in ω, so each
/// branch's fixed points ω² = λ_k(ω) are found by bisection on sign changes
/// (with constant added mass, ω_k = √λ_k directly). Each mode is then named
/// after the DOF with the largest share of its kinetic energy at its own ω,
/// computed about the CF (the CG under water), so names do not depend on the
/// origin any more than the frequencies do.
pub fn coupled_modes(problem: &OscillationProblem) -> Result<Vec<NaturalMode>, PhysicsError> {
    let (_, point) = decoupling_point(problem);
    let problem = &problem.about_point(&point);
    linalg::ensure_finite(
        "the restoring matrix",
        &DMatrix::from_column_slice(6, 6, problem.restoring.as_slice()),
    )?;
    let springs = restored_dofs(&problem.restoring);
    if springs.is_empty() {
        return Err(PhysicsError::NoSolution(
            "nothing restores the body (G = 0), so there are no natural periods".into(),
        ));
    }
    let condensed_at = |w: f64| -> Result<Condensed, PhysicsError> {
        let mass = problem
            .total_mass(w)
            .ok_or_else(|| out_of_range("coupled", problem))?;
        condense(&problem.restoring, &mass, &springs)
    };
    // (ω, branch, the table rows around it)
    type BranchRoot = (f64, usize, Option<(f64, f64)>);
    let mut roots: Vec<BranchRoot> = Vec::new();
    match &problem.added_mass {
        AddedMass::Constant { .. } => {
            for (k, lambda) in sorted_eigenvalues(&condensed_at(0.0)?)?
                .into_iter()
                .enumerate()
            {
                if lambda > 0.0 {
                    roots.push((lambda.sqrt(), k, None));
                }
            }
        }
        AddedMass::Table(t) => {
            let f = |w: f64| -> Result<Vec<f64>, PhysicsError> {
                sorted_eigenvalues(&condensed_at(w)?)?
                    .into_iter()
                    .map(|lambda| finite("the coupled frequency equation", w * w - lambda))
                    .collect()
            };
            for (k, r) in branch_roots(&f, springs.len(), &t.omega)? {
                roots.push((r.omega, k, Some(r.bracket)));
            }
        }
    }
    let mut modes = Vec::with_capacity(roots.len());
    for (omega, branch, bracket) in roots {
        modes.push(mode_at(problem, &springs, omega, branch, bracket)?);
    }
    modes.sort_by(|a, b| a.omega.total_cmp(&b.omega));
    let counts: Vec<usize> = modes
        .iter()
        .map(|m| modes.iter().filter(|n| n.dof == m.dof).count())
        .collect();
    for (m, n) in modes.iter_mut().zip(counts) {
        m.roots_found = n;
    }
    Ok(modes)
}

/// The mode of branch `branch` at its root ω: shape, kinetic-energy shares,
/// name, and the modal damping ratio φᵀBφ / (2ω φᵀMφ) of the undamped shape
/// (light damping assumed).
fn mode_at(
    problem: &OscillationProblem,
    springs: &[usize],
    omega: f64,
    branch: usize,
    bracket: Option<(f64, f64)>,
) -> Result<NaturalMode, PhysicsError> {
    let mass = problem
        .total_mass(omega)
        .ok_or_else(|| out_of_range("coupled", problem))?;
    let c = condense(&problem.restoring, &mass, springs)?;
    let system = system_matrix(&c)?;
    let lambdas = sorted_eigenvalues(&c)?;
    let lambda = lambdas[branch];
    // A repeated eigenvalue has a null space of that dimension: its branches
    // take its basis vectors in turn.
    let scale = lambdas
        .iter()
        .map(|l| l.abs())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let equal: Vec<usize> = (0..lambdas.len())
        .filter(|&j| (lambdas[j] - lambda).abs() <= 1e-9 * scale)
        .collect();
    let position = equal.iter().position(|&j| j == branch).unwrap_or(0);
    let n = springs.len();
    let shifted = &system - DMatrix::identity(n, n) * lambda;
    let vectors = linalg::null_vectors("the mode shape", &shifted, equal.len())?;
    let v: DVector<f64> = vectors[position.min(vectors.len() - 1)].clone();
    let mv = &c.mass * &v;
    let energy: Vec<f64> = (0..n).map(|i| (v[i] * mv[i]).abs()).collect();
    let total: f64 = energy.iter().sum();
    if !(total > 0.0 && total.is_finite()) {
        return Err(PhysicsError::Singular(format!(
            "the mode at ω = {omega:.6} rad/s has no kinetic energy"
        )));
    }
    let mut participation = [0.0; 6];
    for (i, &d) in springs.iter().enumerate() {
        participation[d] = energy[i] / total;
    }
    let dof = (0..6)
        .max_by(|&a, &b| participation[a].total_cmp(&participation[b]))
        .unwrap_or(2);
    let full = &c.shape * &v;
    let damping = DMatrix::from_column_slice(6, 6, problem.total_damping(omega).as_slice());
    let mass_full = DMatrix::from_column_slice(6, 6, mass.as_slice());
    let zeta = finite(
        "the modal damping ratio",
        damping_ratio(
            (full.transpose() * &damping * &full)[0],
            (full.transpose() * &mass_full * &full)[0],
            omega,
        ),
    )?;
    // The damped eigenproblem at this ω (M, D, G as the undamped root has them).
    // Where that eigenproblem fails (its iteration does not converge, as for
    // an undamped box at some radii), the undamped mode stands and ζ is the
    // modal estimate, said, rather than the mode lost.
    let total_damping = problem.total_damping(omega);
    let damped_problem = if total_damping.iter().all(|&d| d == 0.0) {
        Ok(None) // undamped: ζ = 0 and the damped period is the period, exactly
    } else {
        super::damped_modes::damped_mode_near(&mass, &total_damping, &problem.restoring, omega)
    };
    let (damped, damped_fallback) = match damped_problem {
        Ok(d) => (d, None),
        Err(e) => (
            None,
            Some(format!(
                "{e}: ζ and the damped period of the mode at ω = {omega:.6} rad/s are the modal estimates φᵀBφ/(2ωφᵀMφ)"
            )),
        ),
    };
    let (zeta_qep, period_d) = match damped {
        Some(d) => (
            finite("the damped mode's damping ratio", d.damping_ratio)?,
            Some(finite("the damped period", d.damped_period)?),
        ),
        None => (zeta, damped_period(omega, zeta)),
    };
    Ok(NaturalMode {
        dof,
        omega,
        period: 2.0 * std::f64::consts::PI / omega,
        damping_ratio: zeta_qep,
        modal_damping_ratio: zeta,
        damped_period: period_d,
        participation,
        roots_found: 1,
        bracket,
        damped_fallback,
    })
}

/// Of the modes named after `dof`, the one nearest `start` (rad/s).
pub fn mode_nearest(modes: &[NaturalMode], dof: usize, start: f64) -> Option<&NaturalMode> {
    modes
        .iter()
        .filter(|m| m.dof == dof)
        .min_by(|a, b| (a.omega - start).abs().total_cmp(&(b.omega - start).abs()))
}

/// Rows of a periods sweep: each a coupled eigenvalue search, about 0.9 ms
/// for the tanker (2 000 rows: 1.8 s).
pub const SWEEP_ROWS: crate::physics::WorkBound = crate::physics::WorkBound {
    most: 2_000,
    each: "a coupled eigenvalue search",
};

/// Frequency ratios of a response curve: each a closed form.
pub const RESPONSE_POINTS: crate::physics::WorkBound = crate::physics::WorkBound {
    most: 100_000,
    each: "a closed-form amplitude",
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn response_damping_and_curve_follow_the_closed_form() {
        assert_eq!(response_damping_ratio(0.05, None).unwrap(), (0.05, None));
        assert_eq!(
            response_damping_ratio(0.05, Some(0.2)).unwrap(),
            (0.2, None)
        );
        assert_eq!(
            response_damping_ratio(-1e-9, None).unwrap(),
            (0.0, Some(-1e-9))
        );
        assert!(response_damping_ratio(-0.1, None).is_err());
        let curve = forced_response_curve(2.0, 0.1, &[0.0, 1.0, 2.0]).unwrap();
        // At r = 1 the amplitude ratio is 1/(2ζ), the phase 90°.
        assert!((curve[1].amplitude - 5.0).abs() < 1e-12);
        assert!((curve[1].phase - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert_eq!(curve[2].omega, 4.0);
        // At r = 2: 1/√(9 + 0.16).
        assert!((curve[2].amplitude - 1.0 / 9.16f64.sqrt()).abs() < 1e-12);
        assert!(forced_response_curve(2.0, 0.0, &[1.0]).is_err());
        assert!(forced_response_curve(2.0, 0.1, &[-1.0]).is_err());
    }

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
        for &d in OSCILLATING_DOFS.iter() {
            let exact = (p.restoring[(d, d)]
                / (p.rigid_body_mass[(d, d)] + p.added_mass.added_mass_at(0.0).unwrap()[(d, d)]))
                .sqrt();
            let dec = decoupled_mode(&p, d, 0.5).unwrap();
            let modes = coupled_modes(&p).unwrap();
            let cpl = mode_nearest(&modes, d, 0.5).unwrap();
            assert!((dec.omega - exact).abs() < 1e-12 * exact);
            assert!((cpl.omega - exact).abs() < 1e-10 * exact);
            assert!(cpl.participation[d] > 1.0 - 1e-12);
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
            infinite_frequency: None,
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
            infinite_frequency: None,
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
