//! `hydro simulate`: free decay of the vessel from an initial heave, roll and
//! pitch, or its motion under a harmonic force or in an irregular sea, integrated in time with the
//! restoring forces of the hull mesh, the §2/§3 formulas or G η, and A, B held
//! at one frequency or (`--cummins`) through the retardation functions.

use super::{Outcome, OutputArgs, check_svg_name, emit_output, load, notify, notify_named};
use anyhow::Context;
use clap::Args;
use hydro::output::number_text;
use hydro::output::plot::write_svg;
use hydro::output::results::simulate::{Drive, SimulateOutput, consistency_notice};
use hydro::physics::frames::euler_of;
use hydro::physics::motion::time_domain::{
    self, Forcing, Radiation, RestoringModel, RunError, RunRequest, VesselRestoring,
    mesh_equilibrium_notice, restoring_model,
};
use hydro::physics::waves::irregular::{SEA_COMPONENTS, SeaRequest, irregular_sea};
use hydro::physics::{Matrix6, Vector6};
use std::path::PathBuf;

#[derive(Args)]
pub struct SimulateArgs {
    /// Vessel file (.toml or .json) with a [hydrodynamics] section
    pub vessel: PathBuf,
    /// Initial heave z, metres (positive down)
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = super::values::metres)]
    pub z: f64,
    /// Initial roll φ, degrees
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = super::values::degrees)]
    pub phi: f64,
    /// Initial pitch θ, degrees
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = super::values::degrees)]
    pub theta: f64,
    /// The initial attitude as a unit quaternion q0,q1,q2,q3 (scalar first),
    /// instead of --phi/--theta (its yaw too)
    #[arg(long, allow_hyphen_values = true, conflicts_with_all = ["phi", "theta"])]
    pub quaternion: Option<String>,
    /// Length of the run: seconds, or with a unit (3h, 20min) [default: 20
    /// periods of the slowest restored mode]
    #[arg(long, value_parser = super::values::duration)]
    pub duration: Option<f64>,
    /// Interval between output samples, s [default: the fastest period / 100]
    #[arg(long, value_parser = super::values::seconds)]
    pub output_step: Option<f64>,
    /// Frequency at which A(ω) and B(ω) are taken, rad/s [default: the coupled
    /// mode nearest the DOF the initial condition excites most]
    #[arg(long, value_parser = super::values::frequency)]
    pub omega: Option<f64>,
    /// g(η): `mesh`, exact from the vessel's hull mesh at every attitude (the
    /// default when the vessel has a closed one); `formulas`, the nonlinear
    /// forms of reference §2/§3 (the default otherwise); `linear`, G η
    #[arg(long, value_enum)]
    pub restoring: Option<RestoringKind>,
    /// A harmonic force DOF:AMPLITUDE:OMEGA, τ = F sin ωt on one DOF (surge,
    /// sway, heave in N; roll, pitch, yaw in N·m; ω in rad/s)
    #[arg(long, value_name = "DOF:F:OMEGA", value_parser = super::values::harmonic_force)]
    pub force: Option<super::values::HarmonicForce>,
    /// A long-crested irregular sea FAMILY:…:HEADING: jonswap:HS:TP:HEADING[:GAMMA]
    /// (γ DNV's from Tp/√Hs unless given), modified-pm:HS:TP:HEADING,
    /// torsethaugen:HS:TP:HEADING, pm:WIND:HEADING (wind at 19.5 m, m/s) or
    /// jonswap-fetch:WIND:FETCH:HEADING (wind at 10 m, fetch in m); Hs in m,
    /// Tp in s, the heading in degrees (180 head seas); its first-order
    /// excitation from the hydrodynamic data's (WAMIT .3, VERES .re8, NEMOH,
    /// Capytaine). A and B are taken at the spectrum's peak unless --omega or
    /// --cummins
    #[arg(long, value_name = "FAMILY:…:HEADING", value_parser = super::values::wave_sea, conflicts_with = "force")]
    pub waves: Option<super::values::WaveSea>,
    /// The seed of the sea's random frequencies and phases: the same seed,
    /// the same sea
    #[arg(long, default_value_t = 1, requires = "waves")]
    pub seed: u64,
    /// The number of the sea's harmonic components
    #[arg(long, default_value_t = 200, requires = "waves", value_parser = super::values::count(SEA_COMPONENTS))]
    pub components: usize,
    /// A quadratic roll damping moment d_q |φ̇| φ̇, d_q in N·m·s²/rad²
    #[arg(long, default_value_t = 0.0, value_parser = super::values::non_negative)]
    pub roll_damping_quadratic: f64,
    /// Frequency-dependent A(ω) and B(ω) through the Cummins equation: A(∞)
    /// and the retardation functions K(t) from the table (instead of A and B
    /// held at one ω)
    #[arg(long, conflicts_with = "omega")]
    pub cummins: bool,
    /// How far back the memory of the Cummins equation reaches, s (up to 3600)
    #[arg(long, default_value_t = 60.0, requires = "cummins", value_parser = super::values::memory)]
    pub memory: f64,
    /// Relative tolerance of the integrator's local error (Dormand–Prince;
    /// --cummins steps at a fixed 200th of the fastest period instead)
    #[arg(long, default_value_t = 1e-9, value_parser = super::values::integration_tolerance)]
    pub rtol: f64,
    /// Also draw the motion into this SVG file
    #[arg(long)]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Which restoring force the motion feels.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum RestoringKind {
    Mesh,
    Formulas,
    Linear,
}

impl RestoringKind {
    fn model(self) -> RestoringModel {
        match self {
            RestoringKind::Mesh => RestoringModel::Mesh,
            RestoringKind::Formulas => RestoringModel::Formulas,
            RestoringKind::Linear => RestoringModel::Linear,
        }
    }
}

pub fn run(args: SimulateArgs) -> anyhow::Result<Outcome> {
    check_svg_name(args.plot.as_deref())?;
    let loaded = load(&args.vessel)?;
    let path = loaded.path.display().to_string();
    let problem = super::periods::problem(&loaded, "a simulation needs them")?;
    let vessel = &loaded.vessel;
    let mesh = loaded.hull.as_ref().map(|h| &h.mesh);
    let (model, note) = restoring_model(args.restoring.map(RestoringKind::model), mesh)
        .map_err(|e| anyhow::anyhow!("--restoring mesh: {path} has {e}"))?;
    notify_named(&path, note.as_slice());
    let external = loaded
        .dynamics
        .as_ref()
        .map_or_else(Matrix6::zeros, |d| d.external_stiffness);
    let restoring = VesselRestoring::new(vessel, mesh, external).with_context(|| path.clone())?;
    if model == RestoringModel::Mesh {
        let at_rest = restoring
            .forces(model, &Vector6::zeros())
            .with_context(|| path.clone())?;
        notify_named(
            &path,
            mesh_equilibrium_notice(&at_rest, &restoring.linear).as_slice(),
        );
    }
    let forces = |eta: &Vector6<f64>| restoring.forces(model, eta);
    let sea = match args.waves {
        Some(waves) => {
            let sea = irregular_sea(&SeaRequest {
                problem: &problem,
                excitation: &loaded.excitation()?,
                spectrum: waves.spectrum,
                g: vessel.environment.g,
                heading: waves.heading,
                components: args.components,
                seed: args.seed,
            })
            .with_context(|| format!("--waves: {path}"))?;
            notify_named(&path, &sea.notices);
            Some(sea)
        }
        None => None,
    };
    let forcing = match &sea {
        Some(sea) => Some(Forcing::Waves(sea)),
        None => args.force.map(Forcing::Harmonic),
    };
    let request = RunRequest {
        problem: &problem,
        linear_restoring: restoring.linear,
        restoring: (model, &forces),
        start: start(&args)?,
        forcing,
        quadratic_roll_damping: args.roll_damping_quadratic,
        omega: args.omega,
        duration: args.duration,
        output_step: args.output_step,
        radiation: if args.cummins {
            Radiation::Cummins {
                memory: args.memory,
            }
        } else {
            Radiation::Constant
        },
        rtol: args.rtol,
    };
    let result = time_domain::run(&request).map_err(|e| run_error(e, &path, &args, model))?;
    let consistency = result.consistency.as_ref().and_then(consistency_notice);
    notify_named(&path, consistency.as_slice());
    notify(&result.notices);
    let drive = match (&sea, &args.force) {
        (Some(sea), _) => Drive::Waves(sea),
        (None, Some(_)) => Drive::Harmonic,
        (None, None) => Drive::Decay,
    };
    let output = SimulateOutput::new(&vessel.name, model, drive, &result);
    if let Some(plot) = &args.plot {
        write_svg(plot, &output.figure()).map_err(|e| anyhow::anyhow!("--plot {e}"))?;
    }
    emit_output(&output, &args.output)?;
    Ok(Outcome::Done)
}

/// η at t = 0: heave, and roll and pitch or the quaternion's attitude.
fn start(args: &SimulateArgs) -> anyhow::Result<Vector6<f64>> {
    let (phi, theta, psi) = match &args.quaternion {
        Some(text) => euler_of(&super::quaternion_rotation(text)?),
        None => (args.phi.to_radians(), args.theta.to_radians(), 0.0),
    };
    Ok(Vector6::new(0.0, 0.0, args.z, phi, theta, psi))
}

/// A run's error in the words of the options that lead to it.
fn run_error(e: RunError, path: &str, args: &SimulateArgs, model: RestoringModel) -> anyhow::Error {
    match e {
        RunError::NothingMoves => anyhow::anyhow!(
            "give an initial --z, --phi, --theta or --quaternion to decay from, a --force or --waves"
        ),
        RunError::TimeGrid => anyhow::anyhow!(
            "--duration and --output-step: expected positive times with at most 10⁶ samples"
        ),
        RunError::OutsideData(omega) => anyhow::anyhow!(
            "{path}: ω = {} rad/s lies outside the added-mass data",
            number_text(omega)
        ),
        RunError::ConstantAddedMass => anyhow::anyhow!(
            "--cummins: {path} gives a constant added mass; the Cummins equation needs A(ω) and B(ω) over frequency (a hydrodynamic run or a table)"
        ),
        RunError::CumminsGrid(e) => anyhow::anyhow!("--memory {} s: {e}", args.memory),
        RunError::Integration(e) if model == RestoringModel::Mesh => anyhow::anyhow!(
            "{path}: the hull mesh's restoring force (`--restoring formulas` takes the §3 formulas instead): {e}"
        ),
        other => anyhow::anyhow!("{path}: {other}"),
    }
}
