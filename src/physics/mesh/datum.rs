//! The datum of a hull's heights and draughts, as naval architects read them:
//! heights (KG, KB, KM) and draughts from the moulded baseline, draughts at
//! the perpendiculars. A hull mesh alone knows neither: its lowest point is
//! the baseline only where no sonar dome, skeg or bar keel hangs below it,
//! and its ends are the perpendiculars only for a box.

use super::Mesh;
use crate::physics::PhysicsError;

/// Where heights and draughts are measured (BODY axes: x forward, z down).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Datum {
    /// BODY z of the baseline (m).
    pub baseline_z: f64,
    /// Whether the baseline was given (else the mesh's lowest point).
    pub baseline_given: bool,
    /// BODY x of the aft and fore draught marks (m): the perpendiculars when
    /// given, else the mesh's ends.
    pub marks: [f64; 2],
    pub perpendiculars_given: bool,
}

/// The datum of `mesh`: the baseline `baseline_z` (BODY z, m), else the
/// mesh's lowest point; draughts at the aft and fore perpendiculars
/// `perpendiculars` (BODY x, m), else at the mesh's ends. A baseline outside
/// the mesh's height, or perpendiculars out of order or outside its length,
/// cannot be right and are refused.
pub fn hull_datum(
    mesh: &Mesh,
    baseline_z: Option<f64>,
    perpendiculars: Option<[f64; 2]>,
) -> Result<Datum, PhysicsError> {
    let span = |f: &dyn Fn(&nalgebra::Vector3<f64>) -> f64| {
        mesh.vertices
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(f(v)), hi.max(f(v)))
            })
    };
    let (top, bottom) = span(&|v| v.z);
    let (aft_end, fore_end) = span(&|v| v.x);
    if let Some(z) = baseline_z
        && !(z.is_finite() && (top..=bottom).contains(&z))
    {
        return Err(PhysicsError::InvalidValue {
            what: "baseline".into(),
            expected: format!("a BODY z within the hull mesh (z {top:.3} … {bottom:.3} m, down)"),
            got: format!("z = {z} m"),
        });
    }
    if let Some([aft, fore]) = perpendiculars
        && !(aft.is_finite()
            && fore.is_finite()
            && aft < fore
            && aft >= aft_end
            && fore <= fore_end)
    {
        return Err(PhysicsError::InvalidValue {
            what: "perpendiculars".into(),
            expected: format!(
                "the aft perpendicular aft of the fore one, both within the hull mesh's length (x {aft_end:.3} … {fore_end:.3} m, BODY axes)"
            ),
            got: format!("aft x = {aft} m, fore x = {fore} m"),
        });
    }
    Ok(Datum {
        baseline_z: baseline_z.unwrap_or(bottom),
        baseline_given: baseline_z.is_some(),
        marks: perpendiculars.unwrap_or([aft_end, fore_end]),
        perpendiculars_given: perpendiculars.is_some(),
    })
}
