//! `hydro restoring`: G about a point, and g(η) at an attitude.

use super::{Outcome, OutputArgs, emit, load, radians};
use anyhow::Context;
use clap::Args;
use hydro::output::{Cell, Report, Table, number_text};
use hydro::physics::ballast::ballast_forces;
use hydro::physics::frames::matrix_about_point;
use hydro::physics::restoring::{restoring_forces, restoring_forces_rotated, restoring_matrix};
use hydro::physics::{Vector3, Vector6};
use serde_json::json;
use std::path::PathBuf;

#[derive(Args)]
pub struct RestoringArgs {
    /// Vessel file (.toml or .json)
    pub vessel: PathBuf,
    /// Reference point: co, cf, or X,Y,Z in metres from CO (BODY axes, z down)
    #[arg(long, default_value = "co", allow_hyphen_values = true)]
    pub about: String,
    /// Heave z for g(η), metres (positive down)
    #[arg(long, value_parser = super::values::metres, allow_hyphen_values = true)]
    pub z: Option<f64>,
    /// Roll angle φ for g(η), degrees (positive starboard down)
    #[arg(long, allow_hyphen_values = true, value_parser = super::values::degrees)]
    pub phi: Option<f64>,
    /// Pitch angle θ for g(η), degrees (positive bow up)
    #[arg(long, allow_hyphen_values = true, value_parser = super::values::degrees)]
    pub theta: Option<f64>,
    /// The attitude for g(η) as a unit quaternion q0,q1,q2,q3 (scalar first,
    /// BODY → NED), instead of --phi/--theta; within 1e-3 of unit length it is
    /// normalised (with a note), else refused
    #[arg(long, allow_hyphen_values = true, conflicts_with_all = ["phi", "theta", "rotation"])]
    pub quaternion: Option<String>,
    /// The attitude as a rotation matrix R11,R12,…,R33 (BODY → NED, row by
    /// row), instead of --phi/--theta; orthonormal with det 1 to 1e-6
    #[arg(long, allow_hyphen_values = true, conflicts_with_all = ["phi", "theta"])]
    pub rotation: Option<String>,
    #[command(flatten)]
    pub output: OutputArgs,
}

const DOF: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];

/// The SI unit of G_ij: force or moment per metre or per radian.
fn unit(i: usize, j: usize) -> &'static str {
    match (i < 3, j < 3) {
        (true, true) => "N/m",
        (true, false) => "N/rad",
        (false, true) => "N",
        (false, false) => "N*m/rad",
    }
}

fn parse_point(text: &str, cf: Option<Vector3<f64>>) -> anyhow::Result<(String, Vector3<f64>)> {
    match text.to_ascii_lowercase().as_str() {
        "co" => Ok(("CO".into(), Vector3::zeros())),
        "cf" => Ok((
            "CF".into(),
            cf.context("--about cf: the vessel has no waterplane to give the centre of flotation")?,
        )),
        _ => {
            let v = super::values::numbers(text, 3, "co, cf or X,Y,Z in metres")
                .map_err(|e| anyhow::anyhow!("--about: {e}"))?;
            Ok((
                format!("{},{},{}", v[0], v[1], v[2]),
                Vector3::new(v[0], v[1], v[2]),
            ))
        }
    }
}

pub fn run(args: RestoringArgs) -> anyhow::Result<Outcome> {
    let loaded = load(&args.vessel)?;
    let vessel = &loaded.vessel;
    let context = || format!("{}", args.vessel.display());
    let cf = vessel.waterplane.map(|w| Vector3::new(w.lcf, w.tcf, 0.0));
    let (about, point) = parse_point(&args.about, cf)?;
    let g_co = restoring_matrix(vessel).with_context(context)?;
    let g = matrix_about_point(&g_co, &point);

    let rotation = attitude_matrix(&args)?;
    let attitude =
        args.z.is_some() || args.phi.is_some() || args.theta.is_some() || rotation.is_some();
    let (mut phi_deg, mut theta_deg) = (args.phi.unwrap_or(0.0), args.theta.unwrap_or(0.0));
    let forces = if attitude {
        let z = args.z.unwrap_or(0.0);
        anyhow::ensure!(z.is_finite(), "--z: expected a finite heave in metres");
        let g_eta = match &rotation {
            Some(r) => {
                let (phi, theta) = hydro::physics::frames::roll_pitch_of(r);
                (phi_deg, theta_deg) = (phi.to_degrees(), theta.to_degrees());
                restoring_forces_rotated(vessel, z, r).with_context(context)?
            }
            None => {
                let eta = Vector6::new(
                    0.0,
                    0.0,
                    z,
                    radians("phi", phi_deg)?,
                    radians("theta", theta_deg)?,
                    0.0,
                );
                restoring_forces(vessel, &eta).with_context(context)?
            }
        };
        // Generalized forces move like the columns of G: τ_P = H(−r)ᵀ τ_CO.
        let h = hydro::physics::frames::transport(&(-point));
        Some(h.transpose() * g_eta)
    } else {
        None
    };

    let mut matrix = Table::new(
        format!(
            "{} — restoring matrix G about {about} (N/m, N/rad, N, N*m/rad)",
            vessel.name
        ),
        &["row", "surge", "sway", "heave", "roll", "pitch", "yaw"],
    );
    let mut csv = Table::new("restoring", &["quantity", "i", "j", "value_SI", "unit"]);
    for i in 0..6 {
        let mut row: Vec<Cell> = vec![DOF[i].into()];
        for j in 0..6 {
            row.push(g[(i, j)].into());
            csv.push(vec![
                "G".into(),
                Cell::Integer(i as i64 + 1),
                Cell::Integer(j as i64 + 1),
                g[(i, j)].into(),
                unit(i, j).into(),
            ]);
        }
        matrix.push(row);
    }
    let mut tables = vec![matrix];
    let mut json = json!({
        "vessel": vessel.name,
        "about": about,
        "about_point_m": [point.x, point.y, point.z],
        "G_SI": (0..6).map(|i| (0..6).map(|j| g[(i, j)]).collect::<Vec<_>>()).collect::<Vec<_>>(),
    });
    if let Some(f) = forces {
        let mut t = Table::new(
            format!(
                "g(eta) at z = {} m, phi = {} deg, theta = {} deg",
                number_text(args.z.unwrap_or(0.0)),
                number_text(phi_deg),
                number_text(theta_deg)
            ),
            &["dof", "g", "unit"],
        );
        for i in 0..6 {
            let u = if i < 3 { "N" } else { "N*m" };
            t.push(vec![DOF[i].into(), f[i].into(), u.into()]);
            csv.push(vec![
                "g".into(),
                Cell::Integer(i as i64 + 1),
                Cell::Empty,
                f[i].into(),
                u.into(),
            ]);
        }
        tables.push(t);
        json["g_SI"] = json!(f.iter().copied().collect::<Vec<_>>());
        json["eta"] =
            json!({"z_m": args.z.unwrap_or(0.0), "phi_deg": phi_deg, "theta_deg": theta_deg});
    }
    if !vessel.tanks.is_empty() {
        // g_o for the current filling (reference §6): ρ_t g [0, 0, ΣV, Σ y V, −Σ x V, 0].
        let g_o = ballast_forces(&vessel.tanks, vessel.environment.g);
        let mut t = Table::new(
            "g_o for the current tank filling (reference §6)",
            &["dof", "g_o", "unit"],
        );
        for (i, v) in g_o.iter().enumerate() {
            let u = if i < 3 { "N" } else { "N*m" };
            t.push(vec![DOF[i].into(), (*v).into(), u.into()]);
            csv.push(vec![
                "g_o".into(),
                Cell::Integer(i as i64 + 1),
                Cell::Empty,
                (*v).into(),
                u.into(),
            ]);
        }
        tables.push(t);
        json["g_o_SI"] = json!(g_o.iter().copied().collect::<Vec<_>>());
    }
    if vessel.waterplane.is_some_and(|w| w.is_upper_bound) {
        json["upper_bound"] = json!(true);
        tables[0]
            .title
            .push_str(" [rectangular waterplane: upper bound]");
    }
    emit(
        &Report {
            tables,
            csv: Some(csv),
            json,
        },
        &args.output,
    )?;
    Ok(Outcome::Done)
}

/// The attitude of --quaternion or --rotation as a rotation matrix.
fn attitude_matrix(args: &RestoringArgs) -> anyhow::Result<Option<nalgebra::Matrix3<f64>>> {
    if let Some(text) = &args.quaternion {
        return Ok(Some(super::quaternion_rotation(text)?));
    }
    if let Some(text) = &args.rotation {
        return Ok(Some(super::rotation_matrix_option(text)?));
    }
    Ok(None)
}
