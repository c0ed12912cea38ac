//! `hydro simulate`: free decay of the vessel from an initial heave, roll and
//! pitch, or its motion under a harmonic force, integrated in time with the
//! restoring forces of the hull mesh, the §2/§3 formulas or G η, and A, B held
//! at one frequency or (`--cummins`) through the retardation functions.

use super::{Outcome, OutputArgs, check_svg_name, emit, load, radians, warn};
use anyhow::Context;
use clap::Args;
use hydro::output::plot::{Chart, Figure, Line, write_svg};
use hydro::output::{Cell, Report, Table};
use hydro::physics::Vector6;
use hydro::physics::mesh::{Position, mesh_restoring_forces};
use hydro::physics::periods::AddedMass;
use hydro::physics::periods::{DOF_NAMES, coupled_modes};
use hydro::physics::restoring::{restoring_forces, restoring_matrix};
use hydro::physics::retardation::{
    CumminsProblem, cummins_grid, damping_cut_off, integrate_cummins, retardation,
};
use hydro::physics::simulate::{
    MotionProblem, SMALL_ANGLE_LIMIT_DEG, TimeGrid, Tolerance, coefficient_frequency, excited_dof,
    integrate, largest_rotations, measured_period_and_decrement, static_offset, steady_amplitude,
    time_grid,
};
use serde_json::json;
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
    /// Length of the run, s [default: 20 periods of the slowest restored mode]
    #[arg(long, value_parser = super::values::seconds)]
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
    /// A quadratic roll damping moment d_q |φ̇| φ̇, d_q in N·m·s²/rad²
    #[arg(long, default_value_t = 0.0, value_parser = super::values::non_negative)]
    pub roll_damping_quadratic: f64,
    /// Frequency-dependent A(ω) and B(ω) through the Cummins equation: A(∞)
    /// and the retardation functions K(t) from the table (instead of A and B
    /// held at one ω)
    #[arg(long, conflicts_with = "omega")]
    pub cummins: bool,
    /// How far back the memory of the Cummins equation reaches, s
    #[arg(long, default_value_t = 60.0, requires = "cummins", value_parser = super::values::seconds)]
    pub memory: f64,
    /// Relative tolerance of the integrator's local error (Dormand–Prince;
    /// --cummins steps at a fixed 200th of the fastest period instead)
    #[arg(long, default_value_t = 1e-9, value_parser = super::values::tolerance)]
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
    /// The option's value, also the JSON `restoring` value.
    fn name(self) -> &'static str {
        match self {
            RestoringKind::Mesh => "mesh",
            RestoringKind::Formulas => "formulas",
            RestoringKind::Linear => "linear",
        }
    }

    fn title(self) -> &'static str {
        match self {
            RestoringKind::Mesh => "restoring from the hull mesh",
            RestoringKind::Formulas => "nonlinear restoring of §2/§3",
            RestoringKind::Linear => "linear restoring",
        }
    }
}

pub fn run(args: SimulateArgs) -> anyhow::Result<Outcome> {
    check_svg_name(args.plot.as_deref())?;
    anyhow::ensure!(args.z.is_finite(), "--z: expected a finite heave in metres");
    anyhow::ensure!(
        args.rtol > 0.0 && args.rtol < 1e-2,
        "--rtol: expected a relative tolerance between 0 and 0.01"
    );
    let loaded = load(&args.vessel)?;
    let path = loaded.path.display().to_string();
    let problem = super::periods::problem(&loaded)?;
    let vessel = &loaded.vessel;
    let (phi, theta, psi) = match &args.quaternion {
        Some(text) => hydro::physics::frames::euler_of(&super::quaternion_rotation(text)?),
        None => (
            radians("phi", args.phi)?,
            radians("theta", args.theta)?,
            0.0,
        ),
    };
    let start = Vector6::new(0.0, 0.0, args.z, phi, theta, psi);
    let forcing = args.force.map(|f| (f.dof, f.amplitude, f.omega));
    anyhow::ensure!(
        args.roll_damping_quadratic.is_finite() && args.roll_damping_quadratic >= 0.0,
        "--roll-damping-quadratic: expected a coefficient ≥ 0 (N·m·s²/rad²)"
    );
    anyhow::ensure!(
        start.amax() > 0.0 || forcing.is_some(),
        "give an initial --z, --phi, --theta or --quaternion to decay from, or a --force"
    );
    let modes = coupled_modes(&problem).with_context(|| path.clone())?;
    anyhow::ensure!(!modes.is_empty(), "{path}: no restored mode to oscillate");
    let excited = excited_dof(&start, &problem.restoring, forcing.map(|f| f.0));
    let omega = coefficient_frequency(args.omega, forcing.map(|f| f.2), &modes, excited)
        .expect("modes is not empty");
    let periods: Vec<f64> = modes.iter().map(|m| m.period).collect();
    let fastest = periods.iter().copied().fold(f64::INFINITY, f64::min);
    let TimeGrid {
        duration,
        output_step,
    } = time_grid(&periods, args.duration, args.output_step).map_err(|_| {
        anyhow::anyhow!(
            "--duration and --output-step: expected positive times with at most 10⁶ samples"
        )
    })?;
    let added = problem.added_mass.added_mass_at(omega).with_context(|| {
        format!(
            "{path}: ω = {} rad/s lies outside the added-mass data",
            hydro::output::number_text(omega)
        )
    })?;
    let dynamics = loaded.dynamics.as_ref().expect("problem() checked");
    let external = dynamics.external_stiffness;
    let linear_g = restoring_matrix(vessel).with_context(|| path.clone())? + external;
    let kind = match (args.restoring, &loaded.hull) {
        (Some(RestoringKind::Mesh), None) => {
            anyhow::bail!("--restoring mesh: {path} has no [hull] mesh; use formulas or linear")
        }
        (Some(k), _) => k,
        (None, Some(hull)) if hull.mesh.is_closed() => RestoringKind::Mesh,
        (None, Some(_)) => {
            super::note_line(&format!(
                "{path}: the hull mesh is open (the wetted surface only, as a WAMIT run's): the restoring comes from the §2/§3 formulas; `--restoring mesh` takes it from the mesh while its open edge stays above the water"
            ));
            RestoringKind::Formulas
        }
        (None, None) => RestoringKind::Formulas,
    };
    if let (RestoringKind::Mesh, Some(hull)) = (kind, &loaded.hull) {
        let mesh = &hull.mesh;
        // At η = 0 the mesh need not float exactly as the file's mass and CG
        // say (0.1 % in mass is accepted): the motion is then about the
        // mesh's own equilibrium. Say how far from it the start is.
        let at_rest = mesh_restoring_forces(
            mesh,
            vessel.rho_g(),
            vessel.weight(),
            &vessel.centre_of_gravity,
            &Position::default(),
        )
        .with_context(|| path.clone())?;
        let offset = static_offset(&at_rest, &linear_g).unwrap_or_default();
        if offset.iter().any(|o| o.abs() > 1e-4) {
            super::note_line(&format!(
                "{path}: at η = 0 the hull mesh is not in equilibrium with this mass and CG; it floats near z = {:.3} m, φ = {:.3}°, θ = {:.3}° (linear estimate) and the motion is about there",
                offset[0],
                offset[1].to_degrees(),
                offset[2].to_degrees()
            ));
        }
    }
    let mesh_forces = |eta: &Vector6<f64>| -> Result<Vector6<f64>, hydro::physics::PhysicsError> {
        let mesh = &loaded.hull.as_ref().expect("checked above").mesh;
        let position = Position {
            z: eta[2],
            phi: eta[3],
            theta: eta[4],
        };
        let g = mesh_restoring_forces(
            mesh,
            vessel.rho_g(),
            vessel.weight(),
            &vessel.centre_of_gravity,
            &position,
        )?;
        Ok(g + external * eta)
    };
    let nonlinear = |eta: &Vector6<f64>| -> Result<Vector6<f64>, hydro::physics::PhysicsError> {
        Ok(restoring_forces(vessel, eta)? + external * eta)
    };
    let linear = |eta: &Vector6<f64>| -> Result<Vector6<f64>, hydro::physics::PhysicsError> {
        Ok(linear_g * eta)
    };
    let force = |t: f64| {
        let mut tau = Vector6::zeros();
        if let Some((d, f, w)) = forcing {
            tau[d] = f * (w * t).sin();
        }
        tau
    };
    let motion = MotionProblem {
        mass: problem.rigid_body_mass + added,
        damping: problem.added_mass.damping_at(omega) + problem.external_damping,
        quadratic_roll_damping: args.roll_damping_quadratic,
        restoring: match kind {
            RestoringKind::Mesh => &mesh_forces,
            RestoringKind::Formulas => &nonlinear,
            RestoringKind::Linear => &linear,
        },
        forcing: if forcing.is_some() {
            Some(&force)
        } else {
            None
        },
    };
    // Absolute tolerances from the motion's scale: the start, or the static
    // response F/G_ii to the force.
    let static_response = forcing.map_or(0.0, |(d, f, _)| {
        let k = linear_g[(d, d)];
        if k > 0.0 {
            (f / k).abs()
        } else {
            f.abs() / (motion.mass[(d, d)] * omega * omega)
        }
    });
    let motion_scale = start.amax().max(static_response).max(1e-12);
    let tolerance = Tolerance {
        relative: args.rtol,
        absolute_position: args.rtol * motion_scale,
        absolute_velocity: args.rtol * motion_scale * omega,
    };
    let context = || match kind {
        RestoringKind::Mesh => format!(
            "{path}: the hull mesh's restoring force (`--restoring formulas` takes the §3 formulas instead)"
        ),
        _ => path.clone(),
    };
    let (trace, radiation) = if args.cummins {
        let AddedMass::Table(table) = &problem.added_mass else {
            anyhow::bail!(
                "--cummins: {path} gives a constant added mass; the Cummins equation needs A(ω) and B(ω) over frequency (a hydrodynamic run or a table)"
            )
        };
        anyhow::ensure!(
            args.memory.is_finite() && args.memory > 0.0 && args.memory <= 3600.0,
            "--memory: expected a positive time up to 3600 s"
        );
        let (h, memory) = cummins_grid(output_step, fastest, duration, args.memory)
            .map_err(|e| anyhow::anyhow!("--memory {} s: {e}", args.memory))?;
        let retardation = retardation(table, h / 2.0, memory).with_context(|| path.clone())?;
        if retardation.added_mass_infinity_spread > 0.05 {
            let tail = damping_cut_off(table);
            let spread = if retardation.added_mass_infinity_stated {
                "A(∞) by Ogilvie's relation differs from the run's own A(∞) (PER = 0) by up to"
            } else {
                "A(∞) by Ogilvie's relation varies by"
            };
            let text = format!(
                "{path}: {spread} {:.1} % of its largest term across the table's frequencies, and B(ω) still has {:.0} % of its peak at the last, ω = {} rad/s: {}",
                100.0 * retardation.added_mass_infinity_spread,
                100.0 * tail,
                hydro::output::number_text(*table.omega.last().expect("a table")),
                if retardation.added_mass_infinity_spread > 0.1 {
                    "the Cummins form is unreliable with these data (compare `hydro periods`, or drop --cummins)"
                } else {
                    "A(ω) and B(ω) are not quite consistent, or B(ω) is cut off early"
                }
            );
            if retardation.added_mass_infinity_spread > 0.1 {
                super::warn(&text);
            } else {
                super::note_line(&text);
            }
        }
        let cummins = CumminsProblem {
            motion: MotionProblem {
                mass: problem.rigid_body_mass + retardation.added_mass_infinity,
                damping: problem.external_damping,
                ..motion
            },
            retardation: &retardation,
        };
        let trace = integrate_cummins(&cummins, (start, Vector6::zeros()), duration, output_step)
            .with_context(context)?;
        (trace, format!("Cummins, K(t) over {memory} s"))
    } else {
        let trace = integrate(
            &motion,
            (start, Vector6::zeros()),
            duration,
            output_step,
            tolerance,
        )
        .with_context(context)?;
        (
            trace,
            format!("A and B at ω = {} rad/s", hydro::output::number_text(omega)),
        )
    };
    if kind != RestoringKind::Mesh {
        let (roll, pitch) = largest_rotations(&trace);
        let largest = roll.max(pitch).to_degrees();
        if largest > SMALL_ANGLE_LIMIT_DEG {
            warn(&format!(
                "{} reaches {largest:.1}° on the {} restoring, which holds for small angles (to about {SMALL_ANGLE_LIMIT_DEG}°); a closed [hull] mesh gives --restoring mesh, exact at any angle",
                if roll >= pitch { "roll" } else { "pitch" },
                kind.name()
            ));
        }
    }
    let t: Vec<f64> = trace.samples.iter().map(|s| s.t).collect();
    let mut summary = Table::new(
        format!(
            "{} — {} ({}, {}, {} steps)",
            vessel.name,
            if forcing.is_some() {
                "forced motion"
            } else {
                "free decay"
            },
            kind.title(),
            radiation,
            trace.steps
        ),
        &[
            "dof",
            "measured_period_s",
            "log_decrement",
            // A translation's in m, a rotation's in degrees: one column each.
            "max_abs_m",
            "max_abs_deg",
            "steady_amplitude_m",
            "steady_amplitude_deg",
        ],
    );
    let scale = [
        1.0,
        1.0,
        1.0,
        180.0 / std::f64::consts::PI,
        180.0 / std::f64::consts::PI,
        180.0 / std::f64::consts::PI,
    ];
    // A DOF moves when it leaves round-off: 1e-9 of the motion's scale.
    let moves: Vec<bool> = (0..6)
        .map(|d| {
            trace
                .samples
                .iter()
                .any(|s| s.eta[d].abs() > 1e-9 * motion_scale)
        })
        .collect();
    for d in (0..6).filter(|&d| moves[d]) {
        let x: Vec<f64> = trace.samples.iter().map(|s| s.eta[d]).collect();
        let max = x.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let (period, decrement) = measured_period_and_decrement(&t, &x);
        let steady = forcing.is_some().then(|| steady_amplitude(&x) * scale[d]);
        let rotation = d >= 3;
        let (max, steady) = (Some(max * scale[d]), steady);
        let pick =
            |v: Option<f64>, here: bool| -> Cell { if here { v.into() } else { Cell::Empty } };
        summary.push(vec![
            DOF_NAMES[d].into(),
            period.into(),
            decrement.into(),
            pick(max, !rotation),
            pick(max, rotation),
            pick(steady, !rotation),
            pick(steady, rotation),
        ]);
    }
    let mut series = Table::new(
        "time series",
        &[
            "t_s",
            "x_m",
            "y_m",
            "z_m",
            "phi_deg",
            "theta_deg",
            "psi_deg",
        ],
    );
    for s in &trace.samples {
        let mut row: Vec<Cell> = vec![s.t.into()];
        row.extend((0..6).map(|d| Cell::from(s.eta[d] * scale[d])));
        series.push(row);
    }
    if let Some(plot) = &args.plot {
        let line = |d: usize, label: &str| Line {
            label: label.into(),
            points: trace
                .samples
                .iter()
                .map(|s| (s.t, s.eta[d] * scale[d]))
                .collect(),
            style: None,
        };
        let figure = Figure {
            title: summary.title.clone(),
            x_label: "t (s)".into(),
            // Only what moves: a flat line of round-off says nothing.
            charts: [
                Chart {
                    y_label: "heave z (m)".into(),
                    lines: moves[2].then(|| line(2, "heave z")).into_iter().collect(),
                    ..Chart::default()
                },
                Chart {
                    y_label: "φ, θ (°)".into(),
                    lines: [(3, "roll φ"), (4, "pitch θ")]
                        .into_iter()
                        .filter(|&(d, _)| moves[d])
                        .map(|(d, label)| line(d, label))
                        .collect(),
                    ..Chart::default()
                },
            ]
            .into_iter()
            .filter(|c| !c.lines.is_empty())
            .collect(),
        };
        write_svg(plot, &figure).map_err(|e| anyhow::anyhow!("--plot {e}"))?;
    }
    let json = json!({
        "vessel": vessel.name,
        "restoring": kind.name(),
        "radiation": if args.cummins { "cummins" } else { "constant" },
        "omega_rad_s": if args.cummins { serde_json::Value::Null } else { json!(omega) },
        "steps": trace.steps,
        "summary": summary.rows_json(),
        "samples": series.rows_json(),
    });
    emit(
        &Report {
            tables: vec![summary],
            csv: Some(series),
            json,
        },
        &args.output,
    )?;
    Ok(Outcome::Done)
}
