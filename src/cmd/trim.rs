//! `hydro trim`: ballast volumes for a desired heave, roll and pitch (§6).

use super::{Outcome, OutputArgs, emit_output, load, note_line, radians, warn};
use anyhow::Context;
use clap::Args;
use hydro::input::vessel_file::{LoadedVessel, load_vessel_text};
use hydro::output::results::trim::{Attitude, TrimMode, TrimOutput};
use hydro::physics::Vector3;
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use hydro::physics::loading::ballast::{TrimRequest, deck_load, heave_roll_pitch_block, trim};
use std::path::{Path, PathBuf};

#[derive(Args)]
pub struct TrimArgs {
    /// Vessel file with tanks (default: the built-in Example 4.3 semi-submersible)
    pub vessel: Option<PathBuf>,
    /// Desired heave z, metres (positive down)
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = super::values::metres)]
    pub z: f64,
    /// Desired roll φ, degrees (positive starboard down)
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = super::values::degrees)]
    pub phi: f64,
    /// Desired pitch θ, degrees (positive bow up)
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = super::values::degrees)]
    pub theta: f64,
    /// Absolute form of the notes: η_d and volumes from empty tanks, instead of
    /// changes from the condition the file describes
    #[arg(long)]
    pub from_empty: bool,
    /// A known disturbance w = W3,W4,W5 in the equilibrium G₃₄₅ η = g_o + w
    /// (reference §6): heave force N (down), roll and pitch moments N·m
    #[arg(long, value_name = "W3,W4,W5", allow_hyphen_values = true)]
    pub disturbance: Option<String>,
    /// A mass put on deck, MASS,X,Y (kg, or tonnes with `t` written; m from
    /// CO): w = m g [1, y, −x];
    /// may be repeated, and adds to --disturbance
    #[arg(long, value_name = "KG,X,Y", allow_hyphen_values = true)]
    pub deck_load: Vec<String>,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The Example 4.3 semi-submersible shipped as vessels/semisub-ballast.toml.
pub const BUILT_IN: &str = include_str!("../../vessels/semisub-ballast.toml");

/// The named vessel, or the built-in Example 4.3 semi-submersible with a note.
pub fn vessel_or_built_in(path: Option<&Path>) -> anyhow::Result<LoadedVessel> {
    match path {
        Some(p) => load(p),
        None => {
            note_line(
                "no vessel given: using the built-in Example 4.3 semi-submersible (hydro example semisub-ballast)",
            );
            Ok(load_vessel_text(
                Path::new("built-in semisub-ballast.toml"),
                BUILT_IN,
            )?)
        }
    }
}

pub fn run(args: TrimArgs) -> anyhow::Result<Outcome> {
    anyhow::ensure!(args.z.is_finite(), "--z: expected a finite heave in metres");
    let loaded = vessel_or_built_in(args.vessel.as_deref())?;
    let vessel = &loaded.vessel;
    let name = loaded.path.display().to_string();
    anyhow::ensure!(
        !vessel.tanks.is_empty(),
        "{name}: tank: the vessel has no tanks to trim with"
    );
    let eta_d = Vector3::new(
        args.z,
        radians("phi", args.phi)?,
        radians("theta", args.theta)?,
    );
    let g345 = heave_roll_pitch_block(&restoring_matrix(vessel).with_context(|| name.clone())?);
    let centres: Vec<Vector3<f64>> = vessel.tanks.iter().map(|t| t.centre).collect();
    let volumes: Vec<f64> = vessel.tanks.iter().map(|t| t.volume).collect();
    let capacities: Vec<f64> = vessel.tanks.iter().map(|t| t.capacity).collect();
    let w = known_disturbance(&args, vessel.environment.g)?;
    let result = trim(&TrimRequest {
        g345,
        rho_g: vessel.rho_g(),
        tank_centres: &centres,
        volumes: &volumes,
        capacities: &capacities,
        from_empty: args.from_empty,
        eta_d,
        disturbance: w,
    })
    .with_context(|| name.clone())?;
    say_what_was_reached(vessel, &result);
    let output = TrimOutput::new(
        vessel,
        if args.from_empty {
            TrimMode::FromEmpty
        } else {
            TrimMode::Change
        },
        Attitude {
            z_m: args.z,
            phi_deg: args.phi,
            theta_deg: args.theta,
        },
        &w,
        &result,
    );
    emit_output(&output, &args.output)?;
    Ok(if result.solution.feasible {
        Outcome::Done
    } else {
        Outcome::CheckFailed
    })
}

/// What the filling could not do, said: directions out of the tanks' reach
/// (a note when the setpoint needs none of them), tanks at a limit.
fn say_what_was_reached(
    vessel: &hydro::physics::vessel::Vessel,
    result: &hydro::physics::loading::ballast::Trim,
) {
    let (solution, achieved) = (&result.solution, result.achieved);
    let out_of_reach: Vec<String> = solution.out_of_reach.iter().map(direction_text).collect();
    if !out_of_reach.is_empty() {
        let text = format!(
            "the tanks cannot produce {} (they do not act on heave, roll and pitch independently)",
            out_of_reach.join(", nor ")
        );
        if solution.feasible {
            note_line(&format!(
                "{text}; this setpoint needs none of it and is met"
            ));
        }
    }
    if !solution.feasible {
        let limited: Vec<&str> = vessel
            .tanks
            .iter()
            .zip(&solution.at_limit)
            .filter(|(_, l)| **l != 0)
            .map(|(t, _)| t.name.as_str())
            .collect();
        let why = match (out_of_reach.is_empty(), limited.is_empty()) {
            (false, true) => format!(
                "the setpoint needs {}, out of the tanks' reach; the rest is solved by least squares",
                out_of_reach.join(" and ")
            ),
            (false, false) => format!(
                "the setpoint needs {}, out of the tanks' reach, and tanks at a limit: {}",
                out_of_reach.join(" and "),
                limited.join(", ")
            ),
            _ => format!(
                "the tanks cannot reach the trim within their limits (tanks at a limit: {})",
                limited.join(", ")
            ),
        };
        warn(&format!(
            "{why}; the best filling reaches z = {:.4} m, phi = {:.4} deg, theta = {:.4} deg",
            achieved.x,
            achieved.y.to_degrees(),
            achieved.z.to_degrees(),
        ));
    }
}

/// A direction of (heave force, roll moment, pitch moment), weighted by the
/// tanks' authority: "a pitch moment" when it is one component, else the
/// combination.
fn direction_text(d: &Vector3<f64>) -> String {
    let names = ["heave force", "roll moment", "pitch moment"];
    let parts: Vec<(f64, &str)> = d
        .iter()
        .zip(names)
        .filter(|(v, _)| v.abs() > 1e-6)
        .map(|(v, n)| (*v, n))
        .collect();
    match parts[..] {
        [(_, name)] => format!("a {name}"),
        _ => {
            let terms: Vec<String> = parts.iter().map(|(v, n)| format!("{v:.3} {n}")).collect();
            format!(
                "the combination {} (each scaled by the tanks' authority over it)",
                terms.join(" + ").replace("+ -", "- ")
            )
        }
    }
}

/// w from `--disturbance` and every `--deck-load` (reference §6's deck-load
/// convention, [`deck_load`]).
fn known_disturbance(args: &TrimArgs, gravity: f64) -> anyhow::Result<Vector3<f64>> {
    let numbers = |option: &str, text: &str, what: &str| -> anyhow::Result<[f64; 3]> {
        let v =
            super::values::numbers(text, 3, what).map_err(|e| anyhow::anyhow!("{option}: {e}"))?;
        Ok([v[0], v[1], v[2]])
    };
    let mut w = match &args.disturbance {
        Some(text) => Vector3::from(numbers("--disturbance", text, "W3,W4,W5 in N, N*m, N*m")?),
        None => Vector3::zeros(),
    };
    for text in &args.deck_load {
        // The mass as every mass option takes it: kg, or tonnes with `t`.
        let (mass, at) = text.split_once(',').unwrap_or((text, ""));
        let mass = super::mass_value(mass.trim())
            .map_err(|e| anyhow::anyhow!("--deck-load: MASS: {e}"))?;
        let xy = super::values::numbers(at, 2, "X,Y in m").map_err(|_| {
            anyhow::anyhow!(
                "--deck-load: expected MASS,X,Y in kg (or t), m, m, got '{}'",
                super::cut(text)
            )
        })?;
        let (x, y) = (xy[0], xy[1]);
        w += deck_load(mass, gravity, x, y);
    }
    Ok(w)
}
