//! Ballast (reference §6): tank volumes for a desired heave, roll and pitch, the
//! best feasible filling when the tanks' limits bind, and automatic pretrimming
//! with pumps under feedback.
//!
//! The ballast vector of one tank of 100 m³ of sea water 10 m to starboard
//! and 5 m forward (reference §6): g_o = ρ g V [0, 0, 1, y, −x, 0].
//!
//! ```
//! use hydro::physics::loading::ballast::ballast_matrix;
//! use hydro::physics::Vector3;
//!
//! let h = ballast_matrix(1025.0 * 9.81, &[Vector3::new(5.0, 10.0, 2.0)]);
//! let g_o = &h * nalgebra::DVector::from_element(1, 100.0);
//! let w = 1025.0 * 9.81 * 100.0;
//! assert!((g_o[0] - w).abs() < 1e-6 && (g_o[1] - 10.0 * w).abs() < 1e-6);
//! assert!((g_o[2] + 5.0 * w).abs() < 1e-6);
//! ```

use crate::physics::PhysicsError;
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus};
use nalgebra::{DMatrix, DVector, Matrix3, Matrix6, Vector3};

/// G₃₄₅, the heave-roll-pitch block of G with its coupling terms (reference §6).
pub fn heave_roll_pitch_block(g: &Matrix6<f64>) -> Matrix3<f64> {
    g.fixed_view::<3, 3>(2, 2).into_owned()
}

/// H = ρg [1 … 1; y_1 … y_n; −x_1 … −x_n], the heave force, roll moment and
/// pitch moment of a unit volume of water in each tank (reference §6):
/// g_o,345 = H V.
pub fn ballast_matrix(rho_g: f64, tank_centres: &[Vector3<f64>]) -> DMatrix<f64> {
    DMatrix::from_fn(3, tank_centres.len(), |r, c| {
        let p = tank_centres[c];
        rho_g * [1.0, p.y, -p.x][r]
    })
}

/// V = Hᵀ(H Hᵀ)⁻¹ y, the minimum-norm volumes with H V = y (reference §6).
pub fn minimum_norm_volumes(
    h: &DMatrix<f64>,
    y: &Vector3<f64>,
) -> Result<DVector<f64>, PhysicsError> {
    let hht = h * h.transpose();
    let inverse = hht.clone().try_inverse().filter(|_| hht.determinant().abs() > 1e-12 * hht.norm().powi(3)).ok_or_else(|| {
        PhysicsError::Singular("the tanks cannot act on heave, roll and pitch independently (fewer than 3 tanks, or all on one line)".into())
    })?;
    Ok(h.transpose() * (inverse * DVector::from_column_slice(y.as_slice())))
}

/// A trim solution: the volume changes and what they achieve.
#[derive(Debug, Clone, PartialEq)]
pub struct TrimSolution {
    /// Change of each tank's volume (m³).
    pub change: DVector<f64>,
    /// True when the minimum-norm answer was within every tank's limits.
    pub feasible: bool,
    /// Per tank: −1 at its lower limit, +1 at its upper limit, 0 free.
    pub at_limit: Vec<i8>,
    /// H ΔV, the ballast force and moments reached.
    pub achieved_load: Vector3<f64>,
    /// Directions of (heave force, roll moment, pitch moment), each component
    /// scaled by the tanks' authority over it and the whole of unit length,
    /// that no filling can produce: empty when the tanks act on all three
    /// independently; [0, 0, 1] for tanks all at x = 0 (no pitch moment).
    pub out_of_reach: Vec<Vector3<f64>>,
}

/// W = diag(1/‖row_r(H)‖): each of heave, roll and pitch weighted by the
/// inverse of the tanks' authority over it; a row the tanks cannot act on at
/// all (zero to round-off) is weighted 1, which it cannot matter to.
fn authority_weights(h: &DMatrix<f64>) -> DMatrix<f64> {
    let norms: Vec<f64> = (0..3).map(|r| h.row(r).norm()).collect();
    let largest = norms.iter().fold(0.0_f64, |m, &v| m.max(v));
    DMatrix::from_diagonal(&DVector::from_iterator(
        3,
        norms
            .iter()
            .map(|&v| if v > 1e-12 * largest { 1.0 / v } else { 1.0 }),
    ))
}

/// The unit directions of the weighted load space W H cannot reach: the left
/// singular vectors of W H whose singular values are below 1e-9 of its
/// largest. Fewer than three tanks are padded with empty columns, so that
/// the decomposition always has three left vectors.
fn unreachable_directions(weighted: &DMatrix<f64>) -> Result<Vec<Vector3<f64>>, PhysicsError> {
    let columns = weighted.ncols().max(3);
    let padded = DMatrix::from_fn(3, columns, |r, c| {
        if c < weighted.ncols() {
            weighted[(r, c)]
        } else {
            0.0
        }
    });
    let svd = crate::physics::linalg::svd("the ballast matrix", &padded)?;
    let (Some(u), largest) = (svd.u.as_ref(), svd.singular_values.max()) else {
        return Ok(Vec::new());
    };
    Ok((0..3)
        .filter(|&k| svd.singular_values[k] <= 1e-9 * largest)
        .map(|k| {
            let d = Vector3::new(u[(0, k)], u[(1, k)], u[(2, k)]);
            // Zero round-off and a positive largest component: a direction
            // is read more easily than its negative.
            let d = d.map(|v| if v.abs() < 1e-12 { 0.0 } else { v });
            let big = d
                .iter()
                .copied()
                .fold(0.0_f64, |m, v| if v.abs() > m.abs() { v } else { m });
            if big < 0.0 { -d } else { d }
        })
        .collect())
}

/// H V as a heave force, roll and pitch moment.
pub fn load(h: &DMatrix<f64>, volumes: &DVector<f64>) -> Vector3<f64> {
    let l = h * volumes;
    Vector3::new(l[0], l[1], l[2])
}

fn solve_qp(
    p: &DMatrix<f64>,
    q: &DVector<f64>,
    a: &DMatrix<f64>,
    b: &DVector<f64>,
) -> Result<DVector<f64>, PhysicsError> {
    let n = p.ncols();
    let rows = |m: &DMatrix<f64>| -> Vec<Vec<f64>> {
        (0..m.nrows())
            .map(|r| m.row(r).iter().copied().collect())
            .collect()
    };
    let p_csc = CscMatrix::from(&rows(p)).to_triu();
    let a_csc = CscMatrix::from(&rows(a));
    let cones = [NonnegativeConeT(a.nrows())];
    let settings = DefaultSettings {
        verbose: false,
        max_iter: 500,
        tol_gap_abs: 1e-12,
        tol_gap_rel: 1e-12,
        tol_feas: 1e-12,
        ..DefaultSettings::default()
    };
    let mut solver =
        DefaultSolver::new(&p_csc, q.as_slice(), &a_csc, b.as_slice(), &cones, settings)
            .map_err(|e| PhysicsError::NoSolution(format!("ballast solver setup failed: {e:?}")))?;
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => {
            Ok(DVector::from_column_slice(&solver.solution.x[..n]))
        }
        other => Err(PhysicsError::NoSolution(format!(
            "ballast solver ended with {other:?}"
        ))),
    }
}

/// Tank volumes for a desired ballast load y = G₃₄₅ η_d (reference §6), within
/// bounds lower ≤ ΔV ≤ upper. When the minimum-norm answer H⁺y respects the
/// bounds it is returned as is (tanks that cannot act on heave, roll and pitch
/// independently: the least-squares answer (W H)⁺ W y, W as below, with the
/// directions out of reach named). Otherwise a bounded least-squares problem is
/// solved with an interior-point QP (clarabel), lexicographically: first meet
/// H ΔV = y as closely as possible, each of heave, roll and pitch weighted by
/// the inverse of the tanks' authority over it (the row norm of H); then, among
/// those answers, move as little water as possible (min ‖ΔV‖).
pub fn trim_volumes(
    h: &DMatrix<f64>,
    y: &Vector3<f64>,
    lower: &DVector<f64>,
    upper: &DVector<f64>,
) -> Result<TrimSolution, PhysicsError> {
    let n = h.ncols();
    let w = authority_weights(h);
    let out_of_reach = unreachable_directions(&(&w * h))?;
    let min_norm = if out_of_reach.is_empty() {
        minimum_norm_volumes(h, y)?
    } else {
        crate::physics::linalg::pseudo_inverse("the ballast matrix", &(&w * h), 1e-9)?
            * (&w * DVector::from_column_slice(y.as_slice()))
    };
    let weighted_residual =
        |v: &DVector<f64>| (&w * (h * v - DVector::from_column_slice(y.as_slice()))).norm();
    let t = &w * DVector::from_column_slice(y.as_slice());
    let tolerance = feasibility_tolerance(&t);
    let slack = |v: f64, scale: f64| v.abs() <= 1e-12 * scale.max(1.0);
    let inside = (0..n).all(|i| {
        min_norm[i] >= lower[i] - 1e-12 * lower[i].abs().max(1.0)
            && min_norm[i] <= upper[i] + 1e-12 * upper[i].abs().max(1.0)
    });
    if inside {
        let at_limit = (0..n)
            .map(|i| {
                if slack(min_norm[i] - lower[i], lower[i].abs()) {
                    -1
                } else if slack(upper[i] - min_norm[i], upper[i].abs()) {
                    1
                } else {
                    0
                }
            })
            .collect();
        return Ok(TrimSolution {
            achieved_load: load(h, &min_norm),
            feasible: weighted_residual(&min_norm) <= tolerance,
            change: min_norm,
            at_limit,
            out_of_reach,
        });
    }
    // Dimensionless variables x = ΔV / s and unit-norm residual rows.
    let s = lower
        .iter()
        .chain(upper.iter())
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(1e-9);
    let interior = lexicographic_qp(&(&w * h * s), &t, &(lower / s), &(upper / s))? * s;
    let interior = DVector::from_fn(n, |i, _| interior[i].clamp(lower[i], upper[i]));
    // An interior-point answer approaches its active bounds only to within the
    // solver's tolerance. Polish it on the active set: tanks within a band of a
    // limit are put on it, and the free tanks take the lexicographic answer
    // (W H_F)⁺ W (y − H_A ΔV_A), exact and of least water among them. Several
    // bands are tried and the best answer kept: the smallest weighted residual,
    // then the least water.
    let mut best = interior.clone();
    for band in [1e-10, 1e-8, 1e-6, 1e-4, 1e-2] {
        let Some(candidate) = polish(h, &w, y, lower, upper, &interior, band * s) else {
            continue;
        };
        let (rc, rb) = (weighted_residual(&candidate), weighted_residual(&best));
        if rc < rb - tolerance || (rc <= rb + tolerance && candidate.norm() < best.norm()) {
            best = candidate;
        }
    }
    let at_limit = limits_of(&best, lower, upper);
    let feasible = weighted_residual(&best) <= tolerance;
    Ok(TrimSolution {
        achieved_load: load(h, &best),
        change: best,
        feasible,
        at_limit,
        out_of_reach,
    })
}

/// The two stages of [`trim_volumes`]' bounded problem in dimensionless
/// variables lower ≤ x ≤ upper: first min ‖M x − t‖², then, keeping the load
/// M x reached (within the solver's accuracy), min ‖x‖² (least water).
fn lexicographic_qp(
    m: &DMatrix<f64>,
    t: &DVector<f64>,
    lower: &DVector<f64>,
    upper: &DVector<f64>,
) -> Result<DVector<f64>, PhysicsError> {
    let n = m.ncols();
    let identity = DMatrix::<f64>::identity(n, n);
    // Bounds as A x ≤ b: x ≤ upper and −x ≤ −lower.
    let bounds_a = DMatrix::from_fn(2 * n, n, |r, c| {
        if r < n {
            identity[(r, c)]
        } else {
            -identity[(r - n, c)]
        }
    });
    let bounds_b = DVector::from_fn(2 * n, |r, _| if r < n { upper[r] } else { -lower[r - n] });
    let p1 = m.transpose() * m;
    let q1 = -(m.transpose() * t);
    let x1 = solve_qp(&p1, &q1, &bounds_a, &bounds_b)?;
    let reached = m * &x1;
    let kept = 1e-7 * t.norm().max(reached.norm()).max(1e-12);
    let mut a2 = DMatrix::zeros(2 * n + 6, n);
    let mut b2 = DVector::zeros(2 * n + 6);
    a2.view_mut((0, 0), (2 * n, n)).copy_from(&bounds_a);
    b2.rows_mut(0, 2 * n).copy_from(&bounds_b);
    a2.view_mut((2 * n, 0), (3, n)).copy_from(m);
    a2.view_mut((2 * n + 3, 0), (3, n)).copy_from(&(-m));
    for r in 0..3 {
        b2[2 * n + r] = reached[r] + kept;
        b2[2 * n + 3 + r] = -reached[r] + kept;
    }
    Ok(solve_qp(&identity, &DVector::zeros(n), &a2, &b2).unwrap_or(x1))
}

/// What "the trim is met" means: the weighted residual ‖W (H ΔV − y)‖ within
/// 1e-9 of ‖W y‖ (a tiny absolute floor for y = 0).
fn feasibility_tolerance(weighted_target: &DVector<f64>) -> f64 {
    1e-9 * weighted_target.norm().max(1e-12)
}

/// −1, +1 or 0 per tank: exactly at its lower limit, its upper limit, or free.
fn limits_of(change: &DVector<f64>, lower: &DVector<f64>, upper: &DVector<f64>) -> Vec<i8> {
    (0..change.len())
        .map(|i| {
            if change[i] == lower[i] {
                -1
            } else if change[i] == upper[i] {
                1
            } else {
                0
            }
        })
        .collect()
}

/// The filling with every tank within `band` of a limit put on it and the free
/// tanks solved exactly; `None` when that breaks a free tank's limits.
fn polish(
    h: &DMatrix<f64>,
    w: &DMatrix<f64>,
    y: &Vector3<f64>,
    lower: &DVector<f64>,
    upper: &DVector<f64>,
    start: &DVector<f64>,
    band: f64,
) -> Option<DVector<f64>> {
    let n = start.len();
    let mut change = DVector::from_fn(n, |i, _| {
        let v = start[i];
        if v - lower[i] <= band {
            lower[i]
        } else if upper[i] - v <= band {
            upper[i]
        } else {
            v
        }
    });
    let at_limit = limits_of(&change, lower, upper);
    let free: Vec<usize> = (0..n).filter(|&i| at_limit[i] == 0).collect();
    if free.is_empty() {
        return Some(change);
    }
    let fixed_load = load(
        h,
        &DVector::from_fn(n, |i, _| if at_limit[i] == 0 { 0.0 } else { change[i] }),
    );
    let h_free = DMatrix::from_fn(3, free.len(), |r, c| h[(r, free[c])]);
    let pinv = crate::physics::linalg::pseudo_inverse(
        "the free tanks' ballast matrix",
        &(w * &h_free),
        1e-12,
    )
    .ok()?;
    let x = pinv * (w * DVector::from_column_slice((y - fixed_load).as_slice()));
    for (k, &i) in free.iter().enumerate() {
        if !(x[k] >= lower[i] && x[k] <= upper[i]) {
            return None;
        }
        change[i] = x[k];
    }
    Some(change)
}

/// A trim to compute (reference §6): the heave-roll-pitch block G₃₄₅ of the
/// vessel's restoring matrix, its tanks, and the equilibrium wanted,
/// G₃₄₅ η_d = g_o(ΔV) + w.
#[derive(Debug, Clone, PartialEq)]
pub struct TrimRequest<'a> {
    pub g345: Matrix3<f64>,
    /// ρ g of the water in the tanks (N/m³).
    pub rho_g: f64,
    /// Each tank's centre (BODY axes, from CO, m).
    pub tank_centres: &'a [Vector3<f64>],
    /// Each tank's volume now and its capacity (m³).
    pub volumes: &'a [f64],
    pub capacities: &'a [f64],
    /// η_d and volumes from empty tanks, instead of changes from now.
    pub from_empty: bool,
    /// z (m), φ, θ (rad).
    pub eta_d: Vector3<f64>,
    /// w: heave force (N, down), roll and pitch moments (N·m).
    pub disturbance: Vector3<f64>,
}

/// A trim computed.
#[derive(Debug, Clone, PartialEq)]
pub struct Trim {
    /// The volume changes, their limits and the load reached ([`trim_volumes`]).
    pub solution: TrimSolution,
    /// What the changes are added to: the volumes now, or zero from empty (m³).
    pub base: DVector<f64>,
    /// z (m), φ, θ (rad) reached: G₃₄₅⁻¹ (H ΔV + w), round-off of the solve
    /// (below 1e-12 of the problem's scale) as 0.
    pub achieved: Vector3<f64>,
    /// G₃₄₅ η_d − w − H ΔV (N, N·m, N·m).
    pub residual: Vector3<f64>,
}

/// Tank volumes for the trim `req` asks for (reference §6): y = G₃₄₅ η_d − w
/// carried by the tanks, H ΔV = y within each tank's limits ([`trim_volumes`]),
/// and the attitude that filling reaches, G₃₄₅ η = H ΔV + w.
pub fn trim(req: &TrimRequest) -> Result<Trim, PhysicsError> {
    let g345_inverse = req.g345.try_inverse().ok_or_else(|| {
        PhysicsError::Singular("the heave-roll-pitch block of G is singular".into())
    })?;
    let h = ballast_matrix(req.rho_g, req.tank_centres);
    let current = DVector::from_column_slice(req.volumes);
    let capacity = DVector::from_column_slice(req.capacities);
    let (lower, upper, base) = if req.from_empty {
        let empty = DVector::zeros(current.len());
        (empty.clone(), capacity.clone(), empty)
    } else {
        (-&current, &capacity - &current, current.clone())
    };
    let w = req.disturbance;
    let wanted = req.g345 * req.eta_d - w;
    let solution = trim_volumes(&h, &wanted, &lower, &upper)?;
    // Round-off of the solve (1e-17 m where nothing should move) is 0.
    let scale = (g345_inverse * w).abs() + (g345_inverse * wanted).abs() + req.eta_d.abs();
    let achieved = (g345_inverse * (solution.achieved_load + w))
        .zip_map(&scale, |a, s| if a.abs() <= 1e-12 * s { 0.0 } else { a });
    let residual = wanted - solution.achieved_load;
    Ok(Trim {
        solution,
        base,
        achieved,
        residual,
    })
}

/// A pump: first-order flow dynamics T ṗ + p = sat(p_d), with limits that differ
/// by direction, −max_reverse_flow ≤ p ≤ max_flow (m³/s, reference §6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pump {
    pub max_flow: f64,
    pub max_reverse_flow: f64,
    pub time_constant: f64,
}

impl Pump {
    fn saturate(&self, command: f64) -> f64 {
        command.clamp(-self.max_reverse_flow, self.max_flow)
    }
}

/// A mass on deck at (x, y): its weight m g acts as a heave force and roll and
/// pitch moments w = m g [1, y, −x] (the ballast convention of §6).
pub fn deck_load(mass: f64, gravity: f64, x: f64, y: f64) -> Vector3<f64> {
    Vector3::new(mass * gravity, mass * gravity * y, -mass * gravity * x)
}

/// PID feedback from z, φ, θ in the form p_d = H_pid(s) G₃₄₅ (η_d − η) of §6,
/// written so that with ideal pumps the quasi-static loop η̇ = K(η_d − η) has the
/// time constant `time_constant`: K_p = 1/τ, K_i = K_p/T_i (none when T_i = 0),
/// K_d = K_p T_d, the derivative taken on the measurement (no setpoint kick).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controller {
    pub feedback: bool,
    pub time_constant: f64,
    pub integral_time: f64,
    pub derivative_time: f64,
}

/// What the pretrimming simulation works on.
#[derive(Debug, Clone, PartialEq)]
pub struct BallastPlant {
    /// G₃₄₅ (N/m, N·m/rad).
    pub g345: Matrix3<f64>,
    /// H, 3 × n tanks ([`ballast_matrix`]).
    pub h: DMatrix<f64>,
    /// L, n tanks × m pumps: V̇ = L p.
    pub flow_matrix: DMatrix<f64>,
    pub pumps: Vec<Pump>,
    pub capacity: DVector<f64>,
    /// The volumes at which the vessel floats at η = 0 with no disturbance.
    pub initial_volume: DVector<f64>,
}

/// One sample of the simulation.
#[derive(Debug, Clone, PartialEq)]
pub struct BallastSample {
    pub t: f64,
    /// z (m), φ, θ (rad).
    pub eta: Vector3<f64>,
    pub setpoint: Vector3<f64>,
    pub volumes: DVector<f64>,
    /// Flow each pump delivers (m³/s).
    pub flows: DVector<f64>,
    /// Flow each pump is commanded before saturation (m³/s).
    pub commands: DVector<f64>,
}

/// The whole run.
#[derive(Debug, Clone, PartialEq)]
pub struct BallastRun {
    pub samples: Vec<BallastSample>,
    /// Time each pump spent with its command beyond its limit (s).
    pub saturated_time: Vec<f64>,
    /// Heave, roll, pitch: false where the pumps cannot change that DOF (transfer
    /// pumps only cannot change the total water, so not the heave).
    pub controllable: [bool; 3],
    /// Any pump saturated at the end of the run.
    pub saturated_at_end: bool,
}

/// The time history of setpoints and disturbances.
pub trait BallastScenario {
    /// η_d at time t (z m, φ, θ rad).
    fn setpoint(&self, t: f64) -> Vector3<f64>;
    /// The disturbing heave force and roll and pitch moments at time t.
    fn disturbance(&self, t: f64) -> Vector3<f64>;
}

/// Quasi-static automatic pretrimming (reference §6). Ballast moves over minutes,
/// far slower than the heave, roll and pitch periods (20–40 s for the
/// semi-submersible), so the platform is taken to be in equilibrium at each
/// instant: G₃₄₅ η = H (V − V₀) + w(t). Pumps follow T ṗ + p = sat(p_d); a pump
/// does not draw from an empty tank or fill a full one, and when a step would
/// carry a tank past a limit every flow is scaled back together, which keeps the
/// water of transfer pumps exactly. PID commands in load-rate units are allocated
/// to the pumps by the pseudo-inverse of H L (each row scaled to unit norm); DOFs
/// the pumps cannot reach are left out and do not integrate, and integration stops
/// while any pump is saturated or blocked (anti-windup).
pub fn simulate_pretrimming(
    plant: &BallastPlant,
    controller: &Controller,
    scenario: &dyn BallastScenario,
    duration: f64,
    time_step: f64,
    output_step: f64,
) -> Result<BallastRun, PhysicsError> {
    let m = plant.pumps.len();
    let g_inverse = plant.g345.try_inverse().ok_or_else(|| {
        PhysicsError::Singular("the heave-roll-pitch block of G is singular".into())
    })?;
    let allocation = PumpAllocation::of(plant)?;
    let controllable = allocation.controllable;

    let equilibrium = |v: &DVector<f64>, t: f64| {
        g_inverse * (load(&plant.h, &(v - &plant.initial_volume)) + scenario.disturbance(t))
    };
    let mut volumes = plant.initial_volume.clone();
    let mut flows = DVector::zeros(m);
    let mut integral = Vector3::<f64>::zeros();
    let mut eta = equilibrium(&volumes, 0.0);
    let mut saturated_time = vec![0.0; m];
    let mut samples = Vec::new();
    let steps = (duration / time_step).round() as usize;
    let output_every = ((output_step / time_step).round() as usize).max(1);
    let kp = 1.0 / controller.time_constant;
    let mut saturated_now = false;
    for step in 0..=steps {
        let t = step as f64 * time_step;
        let setpoint = scenario.setpoint(t);
        let eta_now = equilibrium(&volumes, t);
        let eta_rate = (eta_now - eta) / time_step;
        eta = eta_now;
        let error = setpoint - eta;
        let commands = if controller.feedback {
            let mut rate = Vector3::<f64>::zeros();
            for d in 0..3 {
                if controllable[d] {
                    let ki = if controller.integral_time > 0.0 {
                        kp / controller.integral_time
                    } else {
                        0.0
                    };
                    rate[d] = kp * error[d] + ki * integral[d]
                        - kp * controller.derivative_time
                            * if step == 0 { 0.0 } else { eta_rate[d] };
                }
            }
            // The load rate H L p that makes η follow: G₃₄₅ times the η rate.
            allocation.commands(&(plant.g345 * rate))
        } else {
            DVector::zeros(m)
        };
        if step % output_every == 0 || step == steps {
            samples.push(BallastSample {
                t,
                eta,
                setpoint,
                volumes: volumes.clone(),
                flows: flows.clone(),
                commands: commands.clone(),
            });
        }
        if step == steps {
            break;
        }
        saturated_now = step_pumps_and_tanks(
            plant,
            &commands,
            time_step,
            &mut flows,
            &mut volumes,
            &mut saturated_time,
        );
        if controller.feedback && !saturated_now {
            for d in 0..3 {
                if controllable[d] {
                    integral[d] += error[d] * time_step;
                }
            }
        }
    }
    Ok(BallastRun {
        samples,
        saturated_time,
        controllable,
        saturated_at_end: saturated_now,
    })
}

/// The allocation of load-rate commands to the pumps: the pseudo-inverse of
/// H L with each row scaled to unit norm, the DOFs the pumps cannot reach left
/// out.
struct PumpAllocation {
    controllable: [bool; 3],
    row_scale: [f64; 3],
    matrix: DMatrix<f64>,
}

impl PumpAllocation {
    fn of(plant: &BallastPlant) -> Result<PumpAllocation, PhysicsError> {
        let hl = &plant.h * &plant.flow_matrix;
        let row_scale = [0, 1, 2].map(|r| hl.row(r).norm());
        let reference = (0..3).map(|r| plant.h.row(r).norm()).fold(0.0, f64::max);
        let controllable = [0, 1, 2].map(|r| row_scale[r] > 1e-9 * reference);
        let scaled = DMatrix::from_fn(3, plant.pumps.len(), |r, c| {
            if controllable[r] {
                hl[(r, c)] / row_scale[r]
            } else {
                0.0
            }
        });
        let matrix = crate::physics::linalg::pseudo_inverse("pump allocation", &scaled, 1e-9)?;
        Ok(PumpAllocation {
            controllable,
            row_scale,
            matrix,
        })
    }

    /// Pump commands (m³/s) for a heave-force and roll- and pitch-moment rate.
    fn commands(&self, load_rate: &Vector3<f64>) -> DVector<f64> {
        let target = DVector::from_fn(3, |r, _| {
            if self.controllable[r] {
                load_rate[r] / self.row_scale[r]
            } else {
                0.0
            }
        });
        &self.matrix * target
    }
}

/// One time step of the pumps and tanks: each pump's flow takes an exact
/// first-order step towards its saturated command; a pump that pushes into a
/// full or empty tank is blocked, and when the step would carry a tank past a
/// limit every flow is scaled back together. True when any pump is saturated
/// or blocked (the controller then stops integrating).
fn step_pumps_and_tanks(
    plant: &BallastPlant,
    commands: &DVector<f64>,
    time_step: f64,
    flows: &mut DVector<f64>,
    volumes: &mut DVector<f64>,
    saturated_time: &mut [f64],
) -> bool {
    let n = plant.capacity.len();
    let m = plant.pumps.len();
    // Pumps: exact first-order step towards the saturated command.
    let mut saturated_now = false;
    for j in 0..m {
        let pump = plant.pumps[j];
        let target = pump.saturate(commands[j]);
        if (target - commands[j]).abs()
            > 1e-12 * pump.max_flow.max(pump.max_reverse_flow).max(1e-12)
        {
            saturated_time[j] += time_step;
            saturated_now = true;
        }
        flows[j] += (1.0 - (-time_step / pump.time_constant).exp()) * (target - flows[j]);
    }
    // Tanks: block pumps that push into a full or empty tank, then scale.
    let mut delivered = flows.clone();
    for j in 0..m {
        for i in 0..n {
            let into = plant.flow_matrix[(i, j)] * delivered[j];
            if (into > 0.0 && volumes[i] >= plant.capacity[i]) || (into < 0.0 && volumes[i] <= 0.0)
            {
                delivered[j] = 0.0;
            }
        }
    }
    let rate = &plant.flow_matrix * &delivered;
    let mut alpha: f64 = 1.0;
    for i in 0..n {
        let change = rate[i] * time_step;
        if change > 0.0 {
            alpha = alpha.min((plant.capacity[i] - volumes[i]) / change);
        } else if change < 0.0 {
            alpha = alpha.min(volumes[i] / -change);
        }
    }
    let alpha = alpha.clamp(0.0, 1.0);
    if alpha < 1.0 || (&delivered - &*flows).norm() > 0.0 {
        saturated_now = true;
    }
    *flows = delivered * alpha;
    *volumes += &plant.flow_matrix * &*flows * time_step;
    for i in 0..n {
        volumes[i] = volumes[i].clamp(0.0, plant.capacity[i]);
    }
    saturated_now
}

/// What a pretrimming run came to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSummary {
    /// Largest |z| (m), |φ|, |θ| (rad) over the run.
    pub max_abs: Vector3<f64>,
    /// η_d − η at the end.
    pub final_error: Vector3<f64>,
    /// True when every controlled DOF ends within its band.
    pub settled: bool,
    /// The sample time after which every controlled DOF stays within its band.
    pub settling_time: Option<f64>,
}

/// How a pretrimming run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PretrimStatus {
    /// No feedback: nothing to settle.
    OpenLoop,
    Settled,
    /// Not settled, a pump saturated at the end: the setpoint is out of reach.
    Saturated,
    NotSettled,
}

impl PretrimStatus {
    pub fn text(self) -> &'static str {
        match self {
            PretrimStatus::OpenLoop => "open loop",
            PretrimStatus::Settled => "settled",
            PretrimStatus::Saturated => {
                "saturated: setpoint not reachable with these pumps and tanks"
            }
            PretrimStatus::NotSettled => "not settled within the duration",
        }
    }

    /// A closed loop that did not settle: the check asked for failed.
    pub fn failed(self) -> bool {
        matches!(self, PretrimStatus::Saturated | PretrimStatus::NotSettled)
    }
}

/// The summary of a run ([`summarize`]) and how it ended; an open-loop run
/// has no settling time.
pub fn pretrim_outcome(
    run: &BallastRun,
    band: &Vector3<f64>,
    feedback: bool,
) -> (RunSummary, PretrimStatus) {
    let mut summary = summarize(run, band);
    let status = if !feedback {
        summary.settling_time = None;
        PretrimStatus::OpenLoop
    } else if summary.settled {
        PretrimStatus::Settled
    } else if run.saturated_at_end {
        PretrimStatus::Saturated
    } else {
        PretrimStatus::NotSettled
    };
    (summary, status)
}

/// Largest excursions, final error and settling time of a run; `band` is the
/// settling band of heave (m), roll and pitch (rad). Only DOFs the pumps control
/// count for settling.
pub fn summarize(run: &BallastRun, band: &Vector3<f64>) -> RunSummary {
    let outside = |s: &BallastSample| {
        (0..3).any(|d| run.controllable[d] && (s.eta[d] - s.setpoint[d]).abs() > band[d])
    };
    let last = run.samples.last().expect("a run has at least one sample");
    let settled = !outside(last);
    let settling_time = settled.then(|| {
        // The first sample after the last one outside the band.
        let k = run.samples.iter().rposition(outside).map_or(0, |k| k + 1);
        run.samples[k].t
    });
    let max_abs = Vector3::from_fn(|d, _| {
        run.samples
            .iter()
            .map(|s| s.eta[d].abs())
            .fold(0.0, f64::max)
    });
    RunSummary {
        max_abs,
        final_error: last.setpoint - last.eta,
        settled,
        settling_time,
    }
}

/// The ballast vector of the tanks' current filling (reference §6),
/// g_o = g Σ ρ_i V_i [0, 0, 1, y_i, −x_i, 0] (each tank's own liquid density).
pub fn ballast_forces(tanks: &[crate::physics::vessel::Tank], g: f64) -> nalgebra::Vector6<f64> {
    tanks.iter().fold(nalgebra::Vector6::zeros(), |sum, t| {
        let w = t.density * g * t.volume;
        sum + nalgebra::Vector6::new(0.0, 0.0, w, w * t.centre.y, -w * t.centre.x, 0.0)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settling_time_is_the_first_sample_that_stays_in_the_band() {
        let sample = |t: f64, phi: f64| BallastSample {
            t,
            eta: Vector3::new(0.0, phi, 0.0),
            setpoint: Vector3::zeros(),
            volumes: DVector::zeros(1),
            flows: DVector::zeros(1),
            commands: DVector::zeros(1),
        };
        let run = BallastRun {
            samples: vec![
                sample(0.0, 0.5),
                sample(1.0, -0.2),
                sample(2.0, 0.01),
                sample(3.0, 0.3),
                sample(4.0, 0.001),
                sample(5.0, 0.0),
            ],
            saturated_time: vec![],
            controllable: [false, true, true],
            saturated_at_end: false,
        };
        let s = summarize(&run, &Vector3::new(0.01, 0.05, 0.05));
        assert!(s.settled);
        assert_eq!(s.settling_time, Some(4.0));
        assert_eq!(s.max_abs.y, 0.5);
        // Heave is not controlled, so its error does not count.
        let mut run2 = run.clone();
        run2.samples[5].eta.x = 1.0;
        assert!(summarize(&run2, &Vector3::new(0.01, 0.05, 0.05)).settled);
    }
}
