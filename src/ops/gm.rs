//! `hydro gm`: metacentric heights and the stability criteria.

use super::{Reply, RequestError};
use crate::input::vessel_file::LoadedVessel;
use crate::output::results::gm::GmOutput;
use crate::physics::Notice;
use crate::physics::hydrostatics::stability::stability;

/// The criteria `gm` judges.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GmRequest {
    /// Smallest acceptable effective GM_T, m (the IS Code's 0.15 m, 2008
    /// Part A 2.2.4).
    pub gmt_min: f64,
    /// Smallest acceptable effective GM_L, m; `None`: GM_L not judged.
    pub gml_min: Option<f64>,
}

impl Default for GmRequest {
    fn default() -> GmRequest {
        GmRequest {
            gmt_min: 0.15,
            gml_min: None,
        }
    }
}

/// GM_T and GM_L with the free-surface and suspended-load corrections
/// ([`stability`], reference §4) judged against `request`; the check fails
/// when a criterion is not met.
pub fn gm(loaded: &LoadedVessel, request: &GmRequest) -> Result<Reply<GmOutput>, RequestError> {
    let finite = |v: f64| v.is_finite() && v >= 0.0;
    if !finite(request.gmt_min) || !request.gml_min.is_none_or(finite) {
        return Err(RequestError::Options(
            "--gmt-min and --gml-min must be finite numbers of metres".into(),
        ));
    }
    let vessel = &loaded.vessel;
    let s = stability(vessel).map_err(|e| RequestError::physics(&loaded.path, e))?;
    let h = &s.heights;
    let mut notices = Vec::new();
    if h.gm_t < 0.0 {
        notices.push(Notice::Warning(format!(
            "GM_T = {:.4} m is negative: the vessel is unstable in roll when upright",
            h.gm_t
        )));
    } else if s.gm_t_eff < 0.0 {
        notices.push(Notice::Warning(format!(
            "GM_T,eff = {:.4} m is negative after the free-surface and suspended-load corrections",
            s.gm_t_eff
        )));
    }
    if h.is_upper_bound {
        notices.push(Notice::Warning(
            "the waterplane is the rectangular L x B bound: BM, KM and GM are upper bounds".into(),
        ));
    }
    let output = GmOutput::new(&vessel.name, &s, request.gmt_min, request.gml_min);
    let check_failed = !output.summary.pass;
    Ok(Reply {
        output,
        notices,
        check_failed,
    })
}
