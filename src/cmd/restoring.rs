//! `hydro restoring`: G about a point, and g(η) at an attitude.

use super::{Outcome, OutputArgs, emit_output, load, radians};
use anyhow::Context;
use clap::Args;
use hydro::output::results::restoring::RestoringOutput;
use hydro::physics::Vector3;
use hydro::physics::hydrostatics::restoring::{Attitude, restoring_at_point};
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
    let cf = vessel.waterplane.map(|w| Vector3::new(w.lcf, w.tcf, 0.0));
    let (about, point) = parse_point(&args.about, cf)?;
    let z = args.z.unwrap_or(0.0);
    let attitude = match attitude_matrix(&args)? {
        Some(rotation) => Some(Attitude::Rotated { z, rotation }),
        None if args.z.is_some() || args.phi.is_some() || args.theta.is_some() => {
            Some(Attitude::Angles {
                z,
                phi: radians("phi", args.phi.unwrap_or(0.0))?,
                theta: radians("theta", args.theta.unwrap_or(0.0))?,
            })
        }
        None => None,
    };
    let result = restoring_at_point(vessel, &point, attitude)
        .with_context(|| format!("{}", args.vessel.display()))?;
    let upper_bound = vessel.waterplane.is_some_and(|w| w.is_upper_bound);
    let output = RestoringOutput::new(&vessel.name, (&about, &point), &result, upper_bound);
    emit_output(&output, &args.output)?;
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
