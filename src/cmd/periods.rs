//! `hydro periods`: natural periods, decoupled about the CF (or CO) and coupled.

use super::{Outcome, OutputArgs, emit, load, note_line, parse_range, warn};
use anyhow::Context;
use clap::{Args, ValueEnum};
use hydro::input::vessel_file::LoadedVessel;
use hydro::output::{Cell, Report, Table};
use hydro::physics::periods::{
    MODE_NAMES, NaturalMode, OSCILLATING_DOFS, OscillationProblem, centre_of_flotation,
    coupled_mode, decoupled_mode,
};
use hydro::physics::restoring::restoring_matrix;
use hydro::physics::{PhysicsError, Vector3};
use serde_json::{Value, json};
use std::path::PathBuf;

#[derive(Clone, Copy, ValueEnum)]
pub enum About {
    /// Centre of flotation, where heave and pitch decouple
    Cf,
    /// Coordinate origin
    Co,
}

#[derive(Args)]
pub struct PeriodsArgs {
    /// Vessel file (.toml or .json) with a [hydrodynamics] section
    pub vessel: PathBuf,
    /// Point for the decoupled periods (coupled ones do not depend on it)
    #[arg(long, value_enum, default_value_t = About::Cf)]
    pub about: About,
    /// Starting frequency, rad/s: of several solutions the nearest is reported
    #[arg(long, default_value_t = 0.5)]
    pub start: f64,
    /// Load conditions: PARAM=START:STEP:END with PARAM one of gm_t (m),
    /// r44, r55, r66 (radii of gyration about the CG, m); prints one row a value
    #[arg(long)]
    pub sweep: Option<String>,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The oscillation problem of a vessel about CO and the point for decoupled periods.
pub fn problem(loaded: &LoadedVessel) -> anyhow::Result<OscillationProblem> {
    let path = loaded.path.display().to_string();
    let dynamics = loaded
        .dynamics
        .as_ref()
        .with_context(|| format!("{path}: hydrodynamics: missing section; natural periods need added-mass data (wamit, table, rows or added_mass)"))?;
    let g = restoring_matrix(&loaded.vessel).with_context(|| path.clone())?;
    Ok(OscillationProblem::new(&g, dynamics))
}

struct Periods {
    decoupled: Vec<Result<NaturalMode, PhysicsError>>,
    coupled: Vec<Result<NaturalMode, PhysicsError>>,
}

fn solve(problem: &OscillationProblem, point: &Vector3<f64>, start: f64) -> Periods {
    let at_point = problem.about_point(point);
    Periods {
        decoupled: OSCILLATING_DOFS
            .iter()
            .map(|&d| decoupled_mode(&at_point, d, start))
            .collect(),
        coupled: (0..3).map(|k| coupled_mode(problem, k, start)).collect(),
    }
}

/// Shares below 1e-12 are round-off of exactly decoupled DOFs.
fn tidy(share: f64) -> f64 {
    if share.abs() < 1e-12 { 0.0 } else { share }
}

fn mode_json(m: &Result<NaturalMode, PhysicsError>, coupled: bool) -> Value {
    match m {
        Ok(m) => {
            let mut v = json!({
                "T_s": m.period,
                "omega_rad_s": m.omega,
                "zeta": m.damping_ratio,
                "T_damped_s": m.damped_period,
                "roots": m.roots_found,
            });
            if coupled {
                v["participation"] = json!({"heave": tidy(m.participation[0]), "roll": tidy(m.participation[1]), "pitch": tidy(m.participation[2])});
            }
            v
        }
        Err(e) => json!({"error": e.to_string()}),
    }
}

pub fn run(args: PeriodsArgs) -> anyhow::Result<Outcome> {
    anyhow::ensure!(
        args.start.is_finite() && args.start > 0.0,
        "--start: expected a positive frequency in rad/s"
    );
    let loaded = load(&args.vessel)?;
    let base = problem(&loaded)?;
    let (about_name, point) = match args.about {
        About::Cf => ("CF", centre_of_flotation(&base.restoring)),
        About::Co => ("CO", Vector3::zeros()),
    };
    if let Some(sweep) = &args.sweep {
        return run_sweep(&args, &loaded, &base, &point, sweep);
    }
    let periods = solve(&base, &point, args.start);
    for m in periods.decoupled.iter().chain(&periods.coupled) {
        match m {
            Err(e) => warn(&e.to_string()),
            Ok(m) if m.roots_found > 1 => note_line(&format!(
                "{}: {} solutions in the data's range; reporting the one nearest --start {} rad/s",
                MODE_NAMES[m.dof], m.roots_found, args.start
            )),
            Ok(_) => {}
        }
    }
    let mut table = Table::new(
        format!(
            "{} — natural periods (decoupled about {about_name} at x = {:.3} m; coupled 6-DOF)",
            loaded.vessel.name, point.x
        ),
        &[
            "method",
            "mode",
            "T_s",
            "omega_rad_s",
            "zeta",
            "T_damped_s",
            "heave_share",
            "roll_share",
            "pitch_share",
            "roots",
        ],
    );
    for (method, modes) in [
        ("decoupled", &periods.decoupled),
        ("coupled", &periods.coupled),
    ] {
        for (k, m) in modes.iter().enumerate() {
            let mut row: Vec<Cell> = vec![method.into(), MODE_NAMES[k].into()];
            match m {
                Ok(m) => {
                    row.extend([
                        m.period.into(),
                        m.omega.into(),
                        m.damping_ratio.into(),
                        m.damped_period.into(),
                    ]);
                    row.extend(m.participation.iter().map(|&p| Cell::from(tidy(p))));
                    row.push(Cell::Integer(m.roots_found as i64));
                }
                Err(_) => row.extend(std::iter::repeat_n(Cell::Empty, 8)),
            }
            table.push(row);
        }
    }
    let section = |modes: &Vec<Result<NaturalMode, PhysicsError>>, coupled: bool| {
        let mut o = serde_json::Map::new();
        for (k, m) in modes.iter().enumerate() {
            o.insert(MODE_NAMES[k].into(), mode_json(m, coupled));
        }
        Value::Object(o)
    };
    let json = json!({
        "vessel": loaded.vessel.name,
        "decoupled_about": about_name,
        "decoupled_about_point_m": [point.x, point.y, point.z],
        "start_rad_s": args.start,
        "inertia_is_estimate": loaded.dynamics.as_ref().is_some_and(|d| d.inertia_is_estimate),
        "decoupled": section(&periods.decoupled, false),
        "coupled": section(&periods.coupled, true),
    });
    emit(
        &Report {
            tables: vec![table],
            csv: None,
            json,
        },
        &args.output,
    )?;
    Ok(Outcome::Done)
}

fn run_sweep(
    args: &PeriodsArgs,
    loaded: &LoadedVessel,
    base: &OscillationProblem,
    point: &Vector3<f64>,
    sweep: &str,
) -> anyhow::Result<Outcome> {
    let (param, range) = sweep
        .split_once('=')
        .context("--sweep: expected PARAM=START:STEP:END, e.g. gm_t=1:0.5:10")?;
    let values = parse_range("--sweep", range)?;
    let vessel = &loaded.vessel;
    let (column, unit_ok): (&str, fn(f64) -> bool) = match param.trim() {
        "gm_t" => ("GM_T_m", |v| v.is_finite()),
        "r44" | "r55" | "r66" => ("", |v| v > 0.0),
        "draft" => anyhow::bail!(
            "--sweep draft: not supported yet (the added-mass data belong to one draft); sweep gm_t, r44, r55 or r66"
        ),
        other => {
            anyhow::bail!("--sweep: unknown parameter '{other}': expected gm_t, r44, r55 or r66")
        }
    };
    let column = if column.is_empty() {
        format!("R{}_m", &param.trim()[1..])
    } else {
        column.to_string()
    };
    let mut table = Table::new(
        format!("{} — natural periods against {}", vessel.name, column),
        &[
            &column,
            "T_heave_decoupled_s",
            "T_roll_decoupled_s",
            "T_pitch_decoupled_s",
            "T_heave_coupled_s",
            "T_roll_coupled_s",
            "T_pitch_coupled_s",
        ],
    );
    let mut rows_json = Vec::new();
    for v in values {
        anyhow::ensure!(
            unit_ok(v),
            "--sweep: {param} = {v} is not allowed (radii must be positive)"
        );
        let p = match param.trim() {
            "gm_t" => base.with_transverse_metacentric_height(point, vessel.weight(), v),
            "r44" => base.with_radius_of_gyration(&vessel.centre_of_gravity, vessel.mass, 3, v),
            "r55" => base.with_radius_of_gyration(&vessel.centre_of_gravity, vessel.mass, 4, v),
            _ => base.with_radius_of_gyration(&vessel.centre_of_gravity, vessel.mass, 5, v),
        };
        let periods = solve(&p, point, args.start);
        let mut row: Vec<Cell> = vec![v.into()];
        let mut obj = json!({ column.clone(): v });
        for (method, modes) in [
            ("decoupled", &periods.decoupled),
            ("coupled", &periods.coupled),
        ] {
            for (k, m) in modes.iter().enumerate() {
                let t = m.as_ref().ok().map(|m| m.period);
                row.push(t.into());
                obj[format!("T_{}_{method}_s", MODE_NAMES[k])] = json!(t);
            }
        }
        table.push(row);
        rows_json.push(obj);
    }
    let json = json!({"vessel": vessel.name, "sweep": param.trim(), "rows": rows_json});
    emit(
        &Report {
            tables: vec![table],
            csv: None,
            json,
        },
        &args.output,
    )?;
    Ok(Outcome::Done)
}
