//! `hydro trim`: ballast volumes for a desired heave, roll and pitch (§6).

use super::{Outcome, OutputArgs, emit, load, note_line, radians, warn};
use anyhow::Context;
use clap::Args;
use hydro::input::vessel_file::{LoadedVessel, load_vessel_text};
use hydro::output::{Cell, Report, Table};
use hydro::physics::Vector3;
use hydro::physics::ballast::{ballast_matrix, deck_load, heave_roll_pitch_block, trim_volumes};
use hydro::physics::restoring::restoring_matrix;
use nalgebra::DVector;
use serde_json::json;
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
    /// A mass put on deck, MASS,X,Y (kg, m from CO): w = m g [1, y, −x];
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
    let g345_inverse = g345
        .try_inverse()
        .with_context(|| format!("{name}: the heave-roll-pitch block of G is singular"))?;
    let centres: Vec<Vector3<f64>> = vessel.tanks.iter().map(|t| t.centre).collect();
    let h = ballast_matrix(vessel.rho_g(), &centres);
    let current = DVector::from_iterator(vessel.tanks.len(), vessel.tanks.iter().map(|t| t.volume));
    let capacity =
        DVector::from_iterator(vessel.tanks.len(), vessel.tanks.iter().map(|t| t.capacity));
    let (lower, upper, base) = if args.from_empty {
        (
            DVector::zeros(current.len()),
            capacity.clone(),
            DVector::zeros(current.len()),
        )
    } else {
        (-&current, &capacity - &current, current.clone())
    };
    let w = known_disturbance(&args, vessel.environment.g)?;
    // G₃₄₅ η_d = g_o(ΔV) + w: the tanks carry what the disturbance does not.
    let wanted = g345 * eta_d - w;
    let solution = trim_volumes(&h, &wanted, &lower, &upper).with_context(|| name.clone())?;
    // Round-off of the solve (1e-17 m where nothing should move) is 0.
    let scale = (g345_inverse * w).abs() + (g345_inverse * wanted).abs() + eta_d.abs();
    let achieved = (g345_inverse * (solution.achieved_load + w))
        .zip_map(&scale, |a, s| if a.abs() <= 1e-12 * s { 0.0 } else { a });
    let residual = wanted - solution.achieved_load;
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

    let limit_text = |l: i8| match l {
        -1 => "empty",
        1 => "full",
        _ => "",
    };
    let mut tanks = Table::new(
        format!(
            "{} — ballast for z = {} m, phi = {} deg, theta = {} deg{}",
            vessel.name,
            args.z,
            args.phi,
            args.theta,
            if args.from_empty {
                " (from empty tanks)"
            } else {
                ""
            }
        ),
        &[
            "tank",
            "x_m",
            "y_m",
            "z_m",
            "current_volume_m3",
            "new_volume_m3",
            "change_m3",
            "percent_full",
            "new_level_m",
            "at_limit",
        ],
    );
    for (i, t) in vessel.tanks.iter().enumerate() {
        let new_volume = base[i] + solution.change[i];
        let at_limit = limit_text(solution.at_limit[i]);
        tanks.push(vec![
            t.name.clone().into(),
            t.centre.x.into(),
            t.centre.y.into(),
            t.centre.z.into(),
            t.volume.into(),
            new_volume.into(),
            (new_volume - t.volume).into(),
            (100.0 * new_volume / t.capacity).into(),
            t.sounding
                .as_ref()
                .and_then(|s| s.level_at(new_volume))
                .into(),
            if at_limit.is_empty() {
                Cell::Empty
            } else {
                Cell::from(at_limit)
            },
        ]);
    }
    let tanks_json = tanks.rows_json();
    let mut reached = Table::new(
        if solution.feasible {
            "trim reached (exact)"
        } else {
            "trim reached (best feasible filling)"
        },
        &["quantity", "desired", "achieved", "unit"],
    );
    reached.push(vec![
        "z".into(),
        args.z.into(),
        achieved.x.into(),
        "m".into(),
    ]);
    reached.push(vec![
        "phi".into(),
        args.phi.into(),
        achieved.y.to_degrees().into(),
        "deg".into(),
    ]);
    reached.push(vec![
        "theta".into(),
        args.theta.into(),
        achieved.z.to_degrees().into(),
        "deg".into(),
    ]);
    let mut residual_table = Table::new(
        "residual G345 eta_d - w - H dV",
        &["quantity", "value", "unit"],
    );
    residual_table.push(vec!["heave force".into(), residual.x.into(), "N".into()]);
    residual_table.push(vec!["roll moment".into(), residual.y.into(), "N*m".into()]);
    residual_table.push(vec!["pitch moment".into(), residual.z.into(), "N*m".into()]);
    let json = json!({
        "vessel": vessel.name,
        "mode": if args.from_empty { "from-empty" } else { "change" },
        "tanks": tanks_json,
        "desired": {"z_m": args.z, "phi_deg": args.phi, "theta_deg": args.theta},
        "achieved": {"z_m": achieved.x, "phi_deg": achieved.y.to_degrees(), "theta_deg": achieved.z.to_degrees()},
        "disturbance": {"heave_N": w.x, "roll_N_m": w.y, "pitch_N_m": w.z},
        "residual": {"heave_N": residual.x, "roll_N_m": residual.y, "pitch_N_m": residual.z},
        "feasible": solution.feasible,
        "out_of_reach": solution.out_of_reach.iter().map(|d| json!({"heave": d.x, "roll": d.y, "pitch": d.z})).collect::<Vec<_>>(),
    });
    let mut tables = vec![tanks, reached];
    if w != Vector3::zeros() {
        let mut table = Table::new("known disturbance w", &["quantity", "value", "unit"]);
        table.push(vec!["heave force".into(), w.x.into(), "N".into()]);
        table.push(vec!["roll moment".into(), w.y.into(), "N*m".into()]);
        table.push(vec!["pitch moment".into(), w.z.into(), "N*m".into()]);
        tables.push(table);
    }
    tables.push(residual_table);
    emit(&Report::new(tables, json), &args.output)?;
    Ok(if solution.feasible {
        Outcome::Done
    } else {
        Outcome::CheckFailed
    })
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
        let v = super::values::numbers(text, 3, what)
            .map_err(|e| anyhow::anyhow!("{option}: {e}"))?;
        Ok([v[0], v[1], v[2]])
    };
    let mut w = match &args.disturbance {
        Some(text) => Vector3::from(numbers(
            "--disturbance",
            text,
            "W3,W4,W5 in N, N*m, N*m",
        )?),
        None => Vector3::zeros(),
    };
    for text in &args.deck_load {
        let [mass, x, y] = numbers("--deck-load", text, "MASS,X,Y in kg, m, m")?;
        w += deck_load(mass, gravity, x, y);
    }
    Ok(w)
}
