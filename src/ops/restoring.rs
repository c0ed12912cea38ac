//! `hydro restoring`: G about a point, and g(η) at an attitude.

use super::{Reply, RequestError};
use crate::input::vessel_file::LoadedVessel;
use crate::output::results::restoring::RestoringOutput;
use crate::physics::Vector3;
use crate::physics::hydrostatics::restoring::{Attitude, restoring_at_point};

/// The point G and g(η) are taken about.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RestoringPoint {
    /// CO, on the waterline.
    Co,
    /// The centre of flotation (a vessel with a waterplane).
    Cf,
    /// X, Y, Z in metres from CO, BODY axes (z down).
    At(Vector3<f64>),
}

/// What `restoring` is asked for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RestoringRequest {
    pub about: RestoringPoint,
    /// The attitude of g(η) (heave z in m, angles in radians or a rotation
    /// matrix); `None`: G alone.
    pub attitude: Option<Attitude>,
}

impl Default for RestoringRequest {
    fn default() -> RestoringRequest {
        RestoringRequest {
            about: RestoringPoint::Co,
            attitude: None,
        }
    }
}

/// The attitude of heave `z` (m) and roll and pitch in degrees, as the
/// options give them (each absent one 0); `None` when none is given.
pub fn attitude_in_degrees(
    z: Option<f64>,
    phi: Option<f64>,
    theta: Option<f64>,
) -> Result<Option<Attitude>, RequestError> {
    if z.is_none() && phi.is_none() && theta.is_none() {
        return Ok(None);
    }
    let radians = |name: &str, degrees: Option<f64>| match degrees {
        Some(d) if !d.is_finite() => Err(RequestError::Options(format!(
            "--{name}: expected a finite angle in degrees, got {d}"
        ))),
        d => Ok(d.unwrap_or(0.0).to_radians()),
    };
    let z = z.unwrap_or(0.0);
    if !z.is_finite() {
        return Err(RequestError::Options(format!(
            "--z: expected a finite heave in metres, got {z}"
        )));
    }
    Ok(Some(Attitude::Angles {
        z,
        phi: radians("phi", phi)?,
        theta: radians("theta", theta)?,
    }))
}

/// G about the point (X_P = H(−r)ᵀ G H(−r)) and, at an attitude, g(η)
/// about the same point ([`restoring_at_point`]).
pub fn restoring(
    loaded: &LoadedVessel,
    request: &RestoringRequest,
) -> Result<Reply<RestoringOutput>, RequestError> {
    let vessel = &loaded.vessel;
    let (about, point) = match request.about {
        RestoringPoint::Co => ("CO".to_string(), Vector3::zeros()),
        RestoringPoint::Cf => {
            let w = vessel.waterplane.ok_or_else(|| {
                RequestError::Options(
                    "--about cf: the vessel has no waterplane to give the centre of flotation"
                        .into(),
                )
            })?;
            ("CF".to_string(), Vector3::new(w.lcf, w.tcf, 0.0))
        }
        RestoringPoint::At(p) => {
            if !(p.iter().all(|v| v.is_finite())) {
                return Err(RequestError::Options(format!(
                    "--about: expected co, cf or X,Y,Z in metres (3 finite numbers), got {},{},{}",
                    p.x, p.y, p.z
                )));
            }
            (format!("{},{},{}", p.x, p.y, p.z), p)
        }
    };
    let result = restoring_at_point(vessel, &point, request.attitude)
        .map_err(|e| RequestError::physics(&loaded.path, e))?;
    let upper_bound = vessel.waterplane.is_some_and(|w| w.is_upper_bound);
    let output = RestoringOutput::new(&vessel.name, (&about, &point), &result, upper_bound);
    Ok(Reply::done(output, Vec::new()))
}
