//! One run in time as `hydro simulate` makes it: from a request (the start,
//! a harmonic force, which restoring, A and B at one ω or through the
//! Cummins equation) to the trace and its summary per DOF. Every choice the
//! request leaves open is made here: the restoring model, the frequency A and
//! B are taken at, the time grid, the tolerances and the Cummins step.
//!
//! ```
//! use hydro::physics::added_mass::AddedMass;
//! use hydro::physics::periods::OscillationProblem;
//! use hydro::physics::time_domain::{Radiation, RestoringModel, RunRequest, run};
//! use hydro::physics::{Matrix6, Vector6};
//!
//! // A heaving body: m + A33 = 1500 kg, C33 = 15 000 N/m, so T = 2π/√10 s.
//! let mut g = Matrix6::zeros();
//! g[(2, 2)] = 15_000.0;
//! let mut a = Matrix6::zeros();
//! a[(2, 2)] = 500.0;
//! let problem = OscillationProblem {
//!     restoring: g,
//!     rigid_body_mass: Matrix6::identity() * 1000.0,
//!     added_mass: AddedMass::Constant { added_mass: a, damping: Matrix6::zeros() },
//!     external_damping: Matrix6::zeros(),
//! };
//! let linear = |eta: &Vector6<f64>| Ok(g * eta);
//! let request = RunRequest {
//!     problem: &problem,
//!     linear_restoring: g,
//!     restoring: (RestoringModel::Linear, &linear),
//!     start: Vector6::new(0.0, 0.0, 0.1, 0.0, 0.0, 0.0),
//!     forcing: None,
//!     quadratic_roll_damping: 0.0,
//!     omega: None,
//!     duration: Some(20.0),
//!     output_step: Some(0.01),
//!     radiation: Radiation::Constant,
//!     rtol: 1e-9,
//! };
//! let result = run(&request).unwrap();
//! let heave = result.summary.iter().find(|s| s.dof == 2).unwrap();
//! let period = 2.0 * std::f64::consts::PI / 10f64.sqrt();
//! assert!((heave.period.unwrap() - period).abs() < 1e-4 * period);
//! ```

use super::periods::{AddedMass, coupled_modes};
use super::retardation::{
    CumminsProblem, cummins_grid, damping_cut_off, integrate_cummins, retardation,
};
use super::simulate::{
    MotionProblem, RestoringFunction, SMALL_ANGLE_LIMIT_DEG, TimeGrid, Tolerance, Trace,
    coefficient_frequency, excited_dof, integrate, largest_rotations,
    measured_period_and_decrement, static_offset, steady_amplitude, time_grid,
};
use super::{Matrix6, Notice, PhysicsError, Vector6};

/// Which restoring force the motion feels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RestoringModel {
    /// Exact from the hull mesh at every attitude.
    Mesh,
    /// The nonlinear forms of reference §2/§3.
    Formulas,
    /// G η.
    Linear,
}

impl RestoringModel {
    pub fn name(self) -> &'static str {
        match self {
            RestoringModel::Mesh => "mesh",
            RestoringModel::Formulas => "formulas",
            RestoringModel::Linear => "linear",
        }
    }
}

/// The restoring a run takes when none is asked for: the mesh's when the
/// vessel has a closed one, else the formulas (an open mesh, the wetted
/// surface of a WAMIT run, holds no volume above the waterline); `Err` when
/// the mesh is asked for and there is none.
pub fn restoring_model(
    asked: Option<RestoringModel>,
    mesh: Option<&super::mesh::Mesh>,
) -> Result<(RestoringModel, Option<Notice>), PhysicsError> {
    match (asked, mesh) {
        (Some(RestoringModel::Mesh), None) => Err(PhysicsError::NoSolution(
            "no [hull] mesh for the mesh's restoring; use formulas or linear".into(),
        )),
        (Some(k), _) => Ok((k, None)),
        (None, Some(m)) if m.is_closed() => Ok((RestoringModel::Mesh, None)),
        (None, Some(_)) => Ok((
            RestoringModel::Formulas,
            Some(Notice::Note(
                "the hull mesh is open (the wetted surface only, as a WAMIT run's): the restoring comes from the §2/§3 formulas; `--restoring mesh` takes it from the mesh while its open edge stays above the water".into(),
            )),
        )),
        (None, None) => Ok((RestoringModel::Formulas, None)),
    }
}

/// g(η) about CO of a vessel by each [`RestoringModel`], the external
/// springs K_p η added: the hull mesh's exact forces at the attitude
/// ([`super::mesh::mesh_restoring_forces`]), the §2/§3 formulas
/// ([`super::restoring::restoring_forces`]) or (G + K_p) η.
pub struct VesselRestoring<'a> {
    pub vessel: &'a super::vessel::Vessel,
    pub mesh: Option<&'a super::mesh::Mesh>,
    pub external_stiffness: Matrix6<f64>,
    /// G + K_p about CO.
    pub linear: Matrix6<f64>,
}

impl<'a> VesselRestoring<'a> {
    pub fn new(
        vessel: &'a super::vessel::Vessel,
        mesh: Option<&'a super::mesh::Mesh>,
        external_stiffness: Matrix6<f64>,
    ) -> Result<VesselRestoring<'a>, PhysicsError> {
        Ok(VesselRestoring {
            vessel,
            mesh,
            external_stiffness,
            linear: super::restoring::restoring_matrix(vessel)? + external_stiffness,
        })
    }

    /// g(η) by `model`; the mesh's without a mesh is an error.
    pub fn forces(
        &self,
        model: RestoringModel,
        eta: &Vector6<f64>,
    ) -> Result<Vector6<f64>, PhysicsError> {
        let v = self.vessel;
        let springs = self.external_stiffness * eta;
        match model {
            RestoringModel::Mesh => {
                let mesh = self.mesh.ok_or_else(|| {
                    PhysicsError::NoSolution("no hull mesh for the mesh's restoring".into())
                })?;
                let at = super::mesh::Position {
                    z: eta[2],
                    phi: eta[3],
                    theta: eta[4],
                };
                let g = super::mesh::mesh_restoring_forces(
                    mesh,
                    v.rho_g(),
                    v.weight(),
                    &v.centre_of_gravity,
                    &at,
                )?;
                Ok(g + springs)
            }
            RestoringModel::Formulas => Ok(super::restoring::restoring_forces(v, eta)? + springs),
            RestoringModel::Linear => Ok(self.linear * eta),
        }
    }
}

/// A note when the hull mesh at η = 0 is not in equilibrium with the file's
/// mass and CG (0.1 % in mass is accepted): the motion is then about the
/// mesh's own equilibrium, near the linear estimate G⁻¹ g(0).
pub fn mesh_equilibrium_notice(
    at_rest: &Vector6<f64>,
    linear_restoring: &Matrix6<f64>,
) -> Option<Notice> {
    let offset = static_offset(at_rest, linear_restoring).unwrap_or_default();
    offset.iter().any(|o| o.abs() > 1e-4).then(|| {
        Notice::Note(format!(
            "at η = 0 the hull mesh is not in equilibrium with this mass and CG; it floats near z = {:.3} m, φ = {:.3}°, θ = {:.3}° (linear estimate) and the motion is about there",
            offset[0],
            offset[1].to_degrees(),
            offset[2].to_degrees()
        ))
    })
}

/// How the radiation force enters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Radiation {
    /// A(ω) and B(ω) held at one ω.
    Constant,
    /// The Cummins equation with A(∞) and K(t) over `memory` s.
    Cummins { memory: f64 },
}

/// A harmonic force τ = F sin ωt on one DOF (BODY index 0 … 5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HarmonicForce {
    pub dof: usize,
    pub amplitude: f64,
    pub omega: f64,
}

/// What a run starts from.
pub struct RunRequest<'a> {
    /// The problem about CO (M_RB, A, B, G with the external springs).
    pub problem: &'a super::periods::OscillationProblem,
    /// G about CO with the external springs: the scale of the motion under
    /// a force.
    pub linear_restoring: Matrix6<f64>,
    /// The restoring model and its g(η).
    pub restoring: (RestoringModel, RestoringFunction<'a>),
    /// η at t = 0 (at rest).
    pub start: Vector6<f64>,
    pub forcing: Option<HarmonicForce>,
    /// d_q of a moment d_q |φ̇| φ̇ (N·m·s²/rad²).
    pub quadratic_roll_damping: f64,
    /// The ω A and B are taken at (rad/s), else [`coefficient_frequency`].
    pub omega: Option<f64>,
    pub duration: Option<f64>,
    pub output_step: Option<f64>,
    pub radiation: Radiation,
    /// The integrator's relative tolerance.
    pub rtol: f64,
}

/// Why a run could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RunError {
    #[error("no start and no force: nothing moves")]
    NothingMoves,
    #[error("no restored mode to oscillate")]
    NoRestoredMode,
    #[error("{0}")]
    Modes(PhysicsError),
    #[error("expected positive times with at most 10⁶ samples")]
    TimeGrid,
    #[error("ω = {0} rad/s lies outside the added-mass data")]
    OutsideData(f64),
    #[error(
        "a constant added mass; the Cummins equation needs A(ω) and B(ω) over frequency (a hydrodynamic run or a table)"
    )]
    ConstantAddedMass,
    #[error("{0}")]
    CumminsGrid(PhysicsError),
    #[error("{0}")]
    Retardation(PhysicsError),
    /// The integration failed (the restoring function's error, or the step limit).
    #[error("{0}")]
    Integration(PhysicsError),
}

/// One DOF's motion: its measured period and logarithmic decrement, its
/// largest |value| and, under a force, its steady amplitude (m, or rad).
#[derive(Debug, Clone, PartialEq)]
pub struct DofSummary {
    pub dof: usize,
    pub period: Option<f64>,
    pub decrement: Option<f64>,
    pub max_abs: f64,
    pub steady_amplitude: Option<f64>,
}

/// A run's result.
pub struct RunResult {
    pub trace: Trace,
    /// The ω A and B were taken at (rad/s); with Cummins, none.
    pub omega: Option<f64>,
    /// The memory of a Cummins run (s).
    pub memory: Option<f64>,
    /// The DOFs that leave round-off, in order.
    pub summary: Vec<DofSummary>,
    /// Of a Cummins run.
    pub consistency: Option<CumminsConsistency>,
    /// A warning when the formulas' restoring was taken past small angles.
    pub notices: Vec<Notice>,
}

/// The run of `request`: M η̈ + D η̇ + d_q |φ̇| φ̇ + g(η) = τ(t) integrated by
/// [`integrate`] (Dormand–Prince, error-controlled) with M = M_RB + A(ω),
/// D = B(ω) + B_ext, or with [`Radiation::Cummins`] by [`integrate_cummins`]
/// on [M_RB + A(∞)] η̈ + ∫K(t − τ) η̇ dτ + B_ext η̇ + … = τ.
pub fn run(request: &RunRequest) -> Result<RunResult, RunError> {
    let problem = request.problem;
    let forcing = request.forcing;
    let start = request.start;
    if start.amax() == 0.0 && forcing.is_none() {
        return Err(RunError::NothingMoves);
    }
    let modes = coupled_modes(problem).map_err(RunError::Modes)?;
    if modes.is_empty() {
        return Err(RunError::NoRestoredMode);
    }
    let excited = excited_dof(&start, &problem.restoring, forcing.map(|f| f.dof));
    let omega = coefficient_frequency(request.omega, forcing.map(|f| f.omega), &modes, excited)
        .ok_or(RunError::NoRestoredMode)?;
    let periods: Vec<f64> = modes.iter().map(|m| m.period).collect();
    let fastest = periods.iter().copied().fold(f64::INFINITY, f64::min);
    let TimeGrid {
        duration,
        output_step,
    } = time_grid(&periods, request.duration, request.output_step)
        .map_err(|_| RunError::TimeGrid)?;
    let added = problem
        .added_mass
        .added_mass_at(omega)
        .ok_or(RunError::OutsideData(omega))?;
    let force = |t: f64| {
        let mut tau = Vector6::zeros();
        if let Some(f) = forcing {
            tau[f.dof] = f.amplitude * (f.omega * t).sin();
        }
        tau
    };
    let (model, restoring) = request.restoring;
    let motion = MotionProblem {
        mass: problem.rigid_body_mass + added,
        damping: problem.added_mass.damping_at(omega) + problem.external_damping,
        quadratic_roll_damping: request.quadratic_roll_damping,
        restoring,
        forcing: forcing
            .is_some()
            .then_some(&force as &dyn Fn(f64) -> Vector6<f64>),
    };
    let motion_scale = motion_scale(
        &start,
        forcing,
        &request.linear_restoring,
        &motion.mass,
        omega,
    );
    let mut consistency = None;
    let (trace, memory) = match request.radiation {
        Radiation::Cummins { memory } => {
            let (trace, memory, c) = run_cummins(
                problem,
                &motion,
                start,
                (duration, output_step, fastest),
                memory,
            )?;
            consistency = Some(c);
            (trace, Some(memory))
        }
        Radiation::Constant => {
            let tolerance = Tolerance {
                relative: request.rtol,
                absolute_position: request.rtol * motion_scale,
                absolute_velocity: request.rtol * motion_scale * omega,
            };
            let trace = integrate(
                &motion,
                (start, Vector6::zeros()),
                duration,
                output_step,
                tolerance,
            )
            .map_err(RunError::Integration)?;
            (trace, None)
        }
    };
    let notices = small_angle_notice(model, &trace).into_iter().collect();
    let summary = summarise(&trace, motion_scale, forcing.is_some());
    Ok(RunResult {
        trace,
        omega: memory.is_none().then_some(omega),
        memory,
        summary,
        consistency,
        notices,
    })
}

/// A warning when a restoring of formulas (small angles) was taken past
/// [`SMALL_ANGLE_LIMIT_DEG`] in roll or pitch.
fn small_angle_notice(model: RestoringModel, trace: &Trace) -> Option<Notice> {
    if model == RestoringModel::Mesh {
        return None;
    }
    let (roll, pitch) = largest_rotations(trace);
    let largest = roll.max(pitch).to_degrees();
    (largest > SMALL_ANGLE_LIMIT_DEG).then(|| {
        Notice::Warning(format!(
            "{} reaches {largest:.1}° on the {} restoring, which holds for small angles (to about {SMALL_ANGLE_LIMIT_DEG}°); a closed [hull] mesh gives --restoring mesh, exact at any angle",
            if roll >= pitch { "roll" } else { "pitch" },
            model.name()
        ))
    })
}

/// A Cummins run of `motion` (its restoring, forcing and quadratic damping)
/// with [M_RB + A(∞)] and K(t) over `memory` s of the problem's table, on the
/// grid of [`cummins_grid`] for (duration, output step, fastest period); the
/// memory taken (s) and how well the table's A, B and A(∞) agree.
fn run_cummins(
    problem: &super::periods::OscillationProblem,
    motion: &MotionProblem,
    start: Vector6<f64>,
    (duration, output_step, fastest): (f64, f64, f64),
    memory: f64,
) -> Result<(Trace, f64, CumminsConsistency), RunError> {
    let AddedMass::Table(table) = &problem.added_mass else {
        return Err(RunError::ConstantAddedMass);
    };
    let (h, memory) =
        cummins_grid(output_step, fastest, duration, memory).map_err(RunError::CumminsGrid)?;
    let retardation = retardation(table, h / 2.0, memory).map_err(RunError::Retardation)?;
    let consistency = CumminsConsistency {
        spread: retardation.added_mass_infinity_spread,
        stated: retardation.added_mass_infinity_stated,
        tail: damping_cut_off(table),
        last_omega: *table.omega.last().unwrap_or(&0.0),
    };
    let cummins = CumminsProblem {
        motion: MotionProblem {
            mass: problem.rigid_body_mass + retardation.added_mass_infinity,
            damping: problem.external_damping,
            ..*motion
        },
        retardation: &retardation,
    };
    let trace = integrate_cummins(&cummins, (start, Vector6::zeros()), duration, output_step)
        .map_err(RunError::Integration)?;
    Ok((trace, memory, consistency))
}

/// The motion's scale for the absolute tolerances and for what counts as
/// moving: the start, or the static response F/G_ii to the force (F/(M_ii ω²)
/// on a DOF without a spring).
fn motion_scale(
    start: &Vector6<f64>,
    forcing: Option<HarmonicForce>,
    g: &Matrix6<f64>,
    mass: &Matrix6<f64>,
    omega: f64,
) -> f64 {
    let static_response = forcing.map_or(0.0, |f| {
        let k = g[(f.dof, f.dof)];
        if k > 0.0 {
            (f.amplitude / k).abs()
        } else {
            f.amplitude.abs() / (mass[(f.dof, f.dof)] * omega * omega)
        }
    });
    start.amax().max(static_response).max(1e-12)
}

/// How well A(ω), B(ω) and A(∞) of a Cummins run agree.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CumminsConsistency {
    /// The largest spread of Ogilvie's A(∞) over the frequencies, relative
    /// ([`super::retardation::Retardation::added_mass_infinity_spread`]).
    pub spread: f64,
    /// Whether A(∞) is the run's own (else Ogilvie's mean).
    pub stated: bool,
    /// B(ω) left at the table's last frequency, of its peak ([`damping_cut_off`]).
    pub tail: f64,
    /// The table's last frequency (rad/s).
    pub last_omega: f64,
}

impl CumminsConsistency {
    /// Worth a note past 5 % of spread.
    pub fn worth_saying(&self) -> bool {
        self.spread > 0.05
    }
    /// Past 10 % the Cummins form is unreliable with these data: a warning.
    pub fn unreliable(&self) -> bool {
        self.spread > 0.1
    }
}

/// The DOFs that leave round-off (1e-9 of the motion's scale), each with its
/// measured period and decrement, largest |value| and, when forced, steady
/// amplitude.
fn summarise(trace: &Trace, motion_scale: f64, forced: bool) -> Vec<DofSummary> {
    let t: Vec<f64> = trace.samples.iter().map(|s| s.t).collect();
    (0..6)
        .filter(|&d| {
            trace
                .samples
                .iter()
                .any(|s| s.eta[d].abs() > 1e-9 * motion_scale)
        })
        .map(|d| {
            let x: Vec<f64> = trace.samples.iter().map(|s| s.eta[d]).collect();
            let (period, decrement) = measured_period_and_decrement(&t, &x);
            DofSummary {
                dof: d,
                period,
                decrement,
                max_abs: x.iter().fold(0.0_f64, |m, v| m.max(v.abs())),
                steady_amplitude: forced.then(|| steady_amplitude(&x)),
            }
        })
        .collect()
}
