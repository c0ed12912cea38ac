//! `hydro restoring`: G about a point, and g(η) at an attitude.

use super::{Outcome, OutputArgs, emit_output, load, notify};
use clap::Args;
use hydro::ops::restoring::{RestoringPoint, RestoringRequest, attitude_in_degrees, restoring};
use hydro::physics::Vector3;
use hydro::physics::hydrostatics::restoring::Attitude;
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

/// `--about`: co, cf or X,Y,Z in metres.
fn parse_point(text: &str) -> anyhow::Result<RestoringPoint> {
    match text.to_ascii_lowercase().as_str() {
        "co" => Ok(RestoringPoint::Co),
        "cf" => Ok(RestoringPoint::Cf),
        _ => {
            let v = super::values::numbers(text, 3, "co, cf or X,Y,Z in metres")
                .map_err(|e| anyhow::anyhow!("--about: {e}"))?;
            Ok(RestoringPoint::At(Vector3::new(v[0], v[1], v[2])))
        }
    }
}

pub fn run(args: RestoringArgs) -> anyhow::Result<Outcome> {
    let loaded = load(&args.vessel)?;
    let about = parse_point(&args.about)?;
    let z = args.z.unwrap_or(0.0);
    let attitude = match attitude_matrix(&args)? {
        Some(rotation) => Some(Attitude::Rotated { z, rotation }),
        None => attitude_in_degrees(args.z, args.phi, args.theta)?,
    };
    let reply = restoring(&loaded, &RestoringRequest { about, attitude })?;
    notify(&reply.notices);
    emit_output(&reply.output, &args.output)?;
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
