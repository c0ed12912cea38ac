//! One run in time as `hydro simulate` makes it: from a request (the start,
//! a harmonic force or an irregular sea, which restoring, A and B at one ω or through the
//! Cummins equation) to the trace and its summary per DOF. Every choice the
//! request leaves open is made here: the restoring model, the frequency A and
//! B are taken at, the time grid, the tolerances and the Cummins step.
//!
//! ```
//! use hydro::physics::motion::added_mass::AddedMass;
//! use hydro::physics::motion::periods::OscillationProblem;
//! use hydro::physics::motion::time_domain::{Radiation, RestoringModel, RunRequest, run};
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
use crate::physics::Matrix6;
use crate::physics::Notice;
use crate::physics::PhysicsError;
use crate::physics::Vector6;
use crate::physics::waves::irregular::IrregularSea;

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
    mesh: Option<&crate::physics::mesh::Mesh>,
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
/// ([`crate::physics::mesh::mesh_restoring_forces`]), the §2/§3 formulas
/// ([`crate::physics::hydrostatics::restoring::restoring_forces`]) or (G + K_p) η.
pub struct VesselRestoring<'a> {
    pub vessel: &'a crate::physics::vessel::Vessel,
    pub mesh: Option<&'a crate::physics::mesh::Mesh>,
    pub external_stiffness: Matrix6<f64>,
    /// G + K_p about CO.
    pub linear: Matrix6<f64>,
}

impl<'a> VesselRestoring<'a> {
    pub fn new(
        vessel: &'a crate::physics::vessel::Vessel,
        mesh: Option<&'a crate::physics::mesh::Mesh>,
        external_stiffness: Matrix6<f64>,
    ) -> Result<VesselRestoring<'a>, PhysicsError> {
        Ok(VesselRestoring {
            vessel,
            mesh,
            external_stiffness,
            linear: crate::physics::hydrostatics::restoring::restoring_matrix(vessel)?
                + external_stiffness,
        })
    }

    /// g(η) by `model`; the mesh's without a mesh is an error. The run
    /// integrates η with η̇ = ν (small-angle kinematics), so x, y, z are
    /// displacements in NED: the mesh's and the formulas' force, found in
    /// BODY axes, is turned into NED (R(Θ) f), where weight and buoyancy are
    /// vertical and leave surge and sway none, as G's rows have none. Taken
    /// in BODY axes, its part (W − B) sin θ along x, the heave force
    /// resolved on a pitched hull, would drive surge with a mean force in
    /// waves (heave and pitch correlated) that nothing holds.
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
                let at = crate::physics::mesh::Position {
                    z: eta[2],
                    phi: eta[3],
                    theta: eta[4],
                };
                let g = crate::physics::mesh::mesh_restoring_forces(
                    mesh,
                    v.rho_g(),
                    v.weight(),
                    &v.centre_of_gravity,
                    &at,
                )?;
                Ok(in_ned(g, eta) + springs)
            }
            RestoringModel::Formulas => Ok(in_ned(
                crate::physics::hydrostatics::restoring::restoring_forces(v, eta)?,
                eta,
            ) + springs),
            RestoringModel::Linear => Ok(self.linear * eta),
        }
    }
}

/// g with its force (the first three entries, BODY axes) turned into NED at
/// the attitude of η; the moments as they are.
fn in_ned(g: Vector6<f64>, eta: &Vector6<f64>) -> Vector6<f64> {
    let r = crate::physics::frames::rotation_from_euler(eta[3], eta[4], eta[5]);
    let f = r * g.fixed_rows::<3>(0);
    Vector6::new(f[0], f[1], f[2], g[3], g[4], g[5])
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

/// What drives a run besides its start.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Forcing<'a> {
    Harmonic(HarmonicForce),
    /// An irregular sea's first-order excitation ([`IrregularSea::force`]).
    Waves(&'a IrregularSea),
}

impl Forcing<'_> {
    /// The force's DOF when it has one.
    fn dof(&self) -> Option<usize> {
        match self {
            Forcing::Harmonic(f) => Some(f.dof),
            Forcing::Waves(_) => None,
        }
    }

    /// The frequency the response is at: a harmonic force's, or the sea's
    /// peak.
    fn omega(&self) -> f64 {
        match self {
            Forcing::Harmonic(f) => f.omega,
            Forcing::Waves(sea) => sea.peak_omega,
        }
    }

    /// τ(t).
    fn at(&self, t: f64) -> Vector6<f64> {
        match self {
            Forcing::Harmonic(f) => {
                let mut tau = Vector6::zeros();
                tau[f.dof] = f.amplitude * (f.omega * t).sin();
                tau
            }
            Forcing::Waves(sea) => sea.force(t),
        }
    }

    /// The force's amplitude on each DOF: F on a harmonic force's DOF, Σ|C_k|
    /// of a sea.
    fn scale(&self) -> [f64; 6] {
        match self {
            Forcing::Harmonic(f) => {
                let mut scale = [0.0; 6];
                scale[f.dof] = f.amplitude.abs();
                scale
            }
            Forcing::Waves(sea) => sea.force_scale(),
        }
    }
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
    pub forcing: Option<Forcing<'a>>,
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
    /// The sea's force record could not be made (its length).
    #[error("{0}")]
    Waves(PhysicsError),
    #[error("{0}")]
    Retardation(PhysicsError),
    /// The integration failed (the restoring function's error, or the step limit).
    #[error("{0}")]
    Integration(PhysicsError),
}

/// One DOF's motion: its measured period (in waves the mean zero
/// up-crossing period) and logarithmic decrement, its largest |value|, under
/// a harmonic force its steady amplitude, in waves its standard deviation
/// (m, or rad).
#[derive(Debug, Clone, PartialEq)]
pub struct DofSummary {
    pub dof: usize,
    pub period: Option<f64>,
    pub decrement: Option<f64>,
    pub max_abs: f64,
    pub steady_amplitude: Option<f64>,
    pub standard_deviation: Option<f64>,
}

/// The wave elevation at CO over a run in waves: its samples (m, at the
/// trace's times) and their statistics.
#[derive(Debug, Clone, PartialEq)]
pub struct WaveRecord {
    pub elevation: Vec<f64>,
    pub standard_deviation: f64,
    /// The mean zero up-crossing period (s).
    pub zero_crossing_period: Option<f64>,
    pub max_abs: f64,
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
    /// The sea of a run in waves.
    pub wave: Option<WaveRecord>,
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
    let excited = excited_dof(&start, &problem.restoring, forcing.and_then(|f| f.dof()));
    let omega = coefficient_frequency(request.omega, forcing.map(|f| f.omega()), &modes, excited)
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
    // A sea's force is summed once on a grid and interpolated at each stage.
    let record = match forcing {
        Some(Forcing::Waves(sea)) => Some(
            sea.force_record(duration, (duration / output_step).ceil() + 1.0)
                .map_err(RunError::Waves)?,
        ),
        _ => None,
    };
    let force = |t: f64| match (&record, forcing) {
        (Some(record), _) => record.at(t),
        (None, Some(f)) => f.at(t),
        (None, None) => Vector6::zeros(),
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
    let initial = initial_state(request, &motion, omega)?;
    let mut consistency = None;
    let (trace, memory) = match request.radiation {
        Radiation::Cummins { memory } => {
            let (trace, memory, c) = run_cummins(
                problem,
                &motion,
                initial,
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
            let trace = integrate(&motion, initial, duration, output_step, tolerance)
                .map_err(RunError::Integration)?;
            (trace, None)
        }
    };
    let mut notices: Vec<Notice> = small_angle_notice(model, &trace).into_iter().collect();
    notices.extend(
        crate::physics::hydrostatics::restoring::negative_restoring_warning(
            &request.linear_restoring,
        ),
    );
    let sea = match forcing {
        Some(Forcing::Waves(sea)) => Some(sea),
        _ => None,
    };
    if sea.is_some() {
        notices.extend(drift_notices(&trace, &request.linear_restoring, model));
    }
    let harmonic = matches!(forcing, Some(Forcing::Harmonic(_)));
    let summary = summarise(&trace, motion_scale, harmonic, sea.is_some());
    let wave = sea.map(|sea| wave_record(sea, &trace, output_step));
    Ok(RunResult {
        trace,
        omega: memory.is_none().then_some(omega),
        memory,
        summary,
        consistency,
        wave,
        notices,
    })
}

/// The state a run starts from: at rest at `start`; in waves the sea's
/// linear steady state added ([`IrregularSea::steady_state`]), of the
/// equation being integrated: A and B held at ω as `motion` holds them, or
/// with Cummins A(ω) and B(ω) at each component's frequency.
fn initial_state(
    request: &RunRequest,
    motion: &MotionProblem,
    omega: f64,
) -> Result<(Vector6<f64>, Vector6<f64>), RunError> {
    let Some(Forcing::Waves(sea)) = request.forcing else {
        return Ok((request.start, Vector6::zeros()));
    };
    let p = request.problem;
    let held = super::periods::OscillationProblem {
        restoring: p.restoring,
        rigid_body_mass: p.rigid_body_mass,
        added_mass: AddedMass::Constant {
            added_mass: motion.mass - p.rigid_body_mass,
            damping: p.added_mass.damping_at(omega),
        },
        external_damping: p.external_damping,
    };
    let problem = match request.radiation {
        Radiation::Constant => &held,
        Radiation::Cummins { .. } => p,
    };
    let (eta, velocity) = sea
        .steady_state(|w, force| crate::physics::waves::motion_rao(problem, w, force))
        .map_err(RunError::Waves)?;
    Ok((request.start + eta, velocity))
}

/// A warning for each DOF nothing restores (G_ii = 0: surge, sway, yaw of
/// a free ship) whose record in waves lies further from zero on average than
/// it oscillates about its mean, by more than a centimetre or a hundredth
/// of a degree: a mean force (under the nonlinear
/// restoring, the products of heave and pitch or roll) the damping alone
/// cannot hold, so that she drifts.
fn drift_notices(trace: &Trace, g: &Matrix6<f64>, model: RestoringModel) -> Vec<Notice> {
    (0..6)
        .filter(|&d| g.row(d).amax() == 0.0 && g.column(d).amax() == 0.0)
        .filter_map(|d| {
            let x: Vec<f64> = trace.samples.iter().map(|s| s.eta[d]).collect();
            let mean = x.iter().sum::<f64>() / x.len() as f64;
            let spread = standard_deviation(&x);
            let (scale, unit) = if d >= 3 {
                (1f64.to_degrees(), "°")
            } else {
                (1.0, " m")
            };
            (mean.abs() > spread && mean.abs() * scale > 0.01).then(|| {
                let value = x.last().copied().unwrap_or(0.0) * scale;
                Notice::Warning(format!(
                    "{} drifts to {value:.2}{unit} by the end: nothing restores it, and a mean force ({}) is held by the damping alone; a mooring holds her",
                    super::periods::DOF_NAMES[d],
                    if model == RestoringModel::Linear {
                        "of the excitation's low frequencies"
                    } else {
                        "the products of heave and rotation in the nonlinear restoring, not in --restoring linear"
                    }
                ))
            })
        })
        .collect()
}

/// The sea's elevation at the trace's times (every `output_step` from 0),
/// and its statistics.
fn wave_record(sea: &IrregularSea, trace: &Trace, output_step: f64) -> WaveRecord {
    let t: Vec<f64> = trace.samples.iter().map(|s| s.t).collect();
    let elevation = sea.elevation_series(output_step, t.len());
    let (period, _) = measured_period_and_decrement(&t, &elevation);
    WaveRecord {
        standard_deviation: standard_deviation(&elevation),
        zero_crossing_period: period,
        max_abs: elevation.iter().fold(0.0_f64, |m, v| m.max(v.abs())),
        elevation,
    }
}

/// The sample standard deviation of `x` about its mean (n − 1).
fn standard_deviation(x: &[f64]) -> f64 {
    let n = x.len() as f64;
    if x.len() < 2 {
        return 0.0;
    }
    let mean = x.iter().sum::<f64>() / n;
    (x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1.0)).sqrt()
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
    start: (Vector6<f64>, Vector6<f64>),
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
    let trace =
        integrate_cummins(&cummins, start, duration, output_step).map_err(RunError::Integration)?;
    Ok((trace, memory, consistency))
}

/// The motion's scale for the absolute tolerances and for what counts as
/// moving: the start, or the static response F/G_ii to the force (F/(M_ii ω²)
/// on a DOF without a spring).
fn motion_scale(
    start: &Vector6<f64>,
    forcing: Option<Forcing>,
    g: &Matrix6<f64>,
    mass: &Matrix6<f64>,
    omega: f64,
) -> f64 {
    let static_response = forcing.map_or(0.0, |f| {
        f.scale()
            .iter()
            .enumerate()
            .filter(|(_, force)| **force > 0.0)
            .map(|(d, force)| {
                let k = g[(d, d)];
                if k > 0.0 {
                    force / k
                } else {
                    force / (mass[(d, d)] * omega * omega)
                }
            })
            .fold(0.0, f64::max)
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

/// The DOFs that leave round-off (1e-9 of the motion's scale, in waves
/// 1e-6), each with its
/// measured period, largest |value| and: when free, its decrement; under a
/// harmonic force, its steady amplitude; in waves, its standard deviation.
fn summarise(trace: &Trace, motion_scale: f64, harmonic: bool, waves: bool) -> Vec<DofSummary> {
    let t: Vec<f64> = trace.samples.iter().map(|s| s.t).collect();
    // In waves the excitation's own digits (six or seven in a WAMIT or VERES
    // file) set what is round-off: a DOF the sea leaves to 1e-6 of the
    // motion does not move.
    let moving = if waves { 1e-6 } else { 1e-9 };
    (0..6)
        .filter(|&d| {
            trace
                .samples
                .iter()
                .any(|s| s.eta[d].abs() > moving * motion_scale)
        })
        .map(|d| {
            let x: Vec<f64> = trace.samples.iter().map(|s| s.eta[d]).collect();
            let (period, decrement) = measured_period_and_decrement(&t, &x);
            DofSummary {
                dof: d,
                period,
                decrement: decrement.filter(|_| !waves),
                max_abs: x.iter().fold(0.0_f64, |m, v| m.max(v.abs())),
                steady_amplitude: harmonic.then(|| steady_amplitude(&x)),
                standard_deviation: waves.then(|| standard_deviation(&x)),
            }
        })
        .collect()
}
