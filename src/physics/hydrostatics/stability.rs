//! Metacentric heights, free-surface correction and suspended loads (reference §4).
//!
//! A box barge 100 × 20 m at 5 m draught, KG 6 m: BM_L = L²/(12T) = 166.7 m,
//! GM_L = KB + BM_L − KG = 163.2 m.
//!
//! ```
//! use hydro::input::vessel_file::load_vessel_text;
//! use hydro::physics::hydrostatics::stability::stability;
//! use std::path::Path;
//!
//! let text = r#"
//! name = "Box barge"
//! kind = "surface"
//! [particulars]
//! lpp = 100.0
//! beam = 20.0
//! draft = 5.0
//! volume = 10000.0
//! [gravity]
//! kg = 6.0
//! [buoyancy]
//! kb = 2.5
//! [waterplane]
//! half = true
//! outline = [[-50.0, 0.0], [-50.0, 10.0], [50.0, 10.0], [50.0, 0.0]]
//! "#;
//! let loaded = load_vessel_text(Path::new("barge.toml"), text).unwrap();
//! let h = stability(&loaded.vessel).unwrap().heights;
//! assert!((h.gm_l - (2.5 + 10_000.0 / 60.0 - 6.0)).abs() < 1e-9);
//! ```

use crate::physics::PhysicsError;
use crate::physics::vessel::{Tank, Vessel};

/// BM = I / ∇ (reference §4), I about the CF axis.
pub fn metacentric_radius(waterplane_inertia: f64, volume: f64) -> f64 {
    waterplane_inertia / volume
}

/// KB = (5T/2 − ∇/A_wp)/3, Morrish's estimate of the height of the centre of
/// buoyancy above the keel (the ship-by-coefficients example of the core issue).
pub fn morrish_kb(draft: f64, volume: f64, waterplane_area: f64) -> f64 {
    (2.5 * draft - volume / waterplane_area) / 3.0
}

/// i_r of a rectangular free surface l (along x) × b (along y): l b³/12 about the
/// tank's longitudinal axis (transverse FSC) and l³ b/12 (longitudinal), §4.
pub fn rectangular_surface_inertia(length: f64, breadth: f64) -> (f64, f64) {
    (
        length * breadth.powi(3) / 12.0,
        length.powi(3) * breadth / 12.0,
    )
}

/// FSC = ρ_r i_r / (ρ ∇), one slack tank's free-surface correction (reference §4).
pub fn free_surface_correction(
    liquid_density: f64,
    surface_inertia: f64,
    water_density: f64,
    volume: f64,
) -> f64 {
    liquid_density * surface_inertia / (water_density * volume)
}

/// The loss of GM from a payload m_p hanging on a rope of length h: h m_p / m (§4).
pub fn suspended_load_gm_loss(load_mass: f64, rope_length: f64, vessel_mass: f64) -> f64 {
    rope_length * load_mass / vessel_mass
}

/// Metacentric heights of a vessel (§4). Heights above the keel are `None` when
/// the draft is unknown; BM and KM are `None` when the waterplane or the centre of
/// buoyancy is unknown and GM was given directly.
#[derive(Debug, Clone, PartialEq)]
pub struct MetacentricHeights {
    pub kb: Option<f64>,
    pub kg: Option<f64>,
    pub bm_t: Option<f64>,
    pub bm_l: Option<f64>,
    pub km_t: Option<f64>,
    pub km_l: Option<f64>,
    pub gm_t: f64,
    pub gm_l: f64,
    /// True when BM comes from the rectangular upper bound of the waterplane.
    pub is_upper_bound: bool,
}

/// One slack tank's corrections (m).
#[derive(Debug, Clone, PartialEq)]
pub struct TankCorrection {
    pub name: String,
    pub transverse: f64,
    pub longitudinal: f64,
}

/// One suspended load's loss (m), the same transversely and longitudinally.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadCorrection {
    pub name: String,
    pub loss: f64,
}

/// The stability of a loading condition: GM_T,eff = GM_T − Σ FSC − Σ h m_p/m.
#[derive(Debug, Clone, PartialEq)]
pub struct Stability {
    pub heights: MetacentricHeights,
    pub tanks: Vec<TankCorrection>,
    pub loads: Vec<LoadCorrection>,
    pub fsc_t: f64,
    pub fsc_l: f64,
    pub load_loss: f64,
    pub gm_t_eff: f64,
    pub gm_l_eff: f64,
}

/// GM_T = KB + BM_T − KG and GM_L = KB + BM_L − KG (reference §4), written with
/// KB − KG = z_g − z_b (z down) so that no draft is needed; given GM values take precedence.
pub fn metacentric_heights(vessel: &Vessel) -> Result<MetacentricHeights, PhysicsError> {
    let draft = vessel.particulars.map(|p| p.draft);
    let zg = vessel.centre_of_gravity.z;
    let zb = vessel.centre_of_buoyancy.map(|r| r.z);
    let kg = draft.map(|t| t - zg);
    let kb = match (draft, zb) {
        (Some(t), Some(zb)) => Some(t - zb),
        _ => None,
    };
    // A submerged body has no waterplane: BM = 0, so GM_T = GM_L = BG (the
    // CG's depth below the CB; reference §4, submerged vehicles).
    let bm = match (vessel.waterplane, vessel.kind) {
        (Some(wp), _) => Some((
            metacentric_radius(wp.transverse_inertia, vessel.volume),
            metacentric_radius(wp.longitudinal_inertia, vessel.volume),
        )),
        (None, crate::physics::vessel::Kind::Underwater) => Some((0.0, 0.0)),
        (None, _) => None,
    };
    let from_geometry = match (bm, zb) {
        (Some((bm_t, bm_l)), Some(zb)) => Some((bm_t + zg - zb, bm_l + zg - zb)),
        _ => None,
    };
    let missing = |which: &str| PhysicsError::InvalidValue {
        what: which.into(),
        expected: "either the waterplane and the centre of buoyancy, or GM given directly".into(),
        got: "neither".into(),
    };
    let gm_t = vessel
        .given_gm_t
        .or(from_geometry.map(|g| g.0))
        .ok_or_else(|| missing("GM_T"))?;
    let gm_l = vessel
        .given_gm_l
        .or(from_geometry.map(|g| g.1))
        .ok_or_else(|| missing("GM_L"))?;
    let km = |bm: f64| kb.map(|kb| kb + bm);
    Ok(MetacentricHeights {
        kb,
        kg,
        bm_t: bm.map(|b| b.0),
        bm_l: bm.map(|b| b.1),
        km_t: bm.and_then(|b| km(b.0)),
        km_l: bm.and_then(|b| km(b.1)),
        gm_t,
        gm_l,
        is_upper_bound: vessel.waterplane.is_some_and(|w| w.is_upper_bound),
    })
}

fn tank_correction(tank: &Tank, vessel: &Vessel) -> TankCorrection {
    let rho = vessel.environment.rho;
    let fsc = |i| free_surface_correction(tank.density, i, rho, vessel.volume);
    let slack = tank.is_slack();
    TankCorrection {
        name: tank.name.clone(),
        transverse: if slack {
            fsc(tank.transverse_surface_inertia)
        } else {
            0.0
        },
        longitudinal: if slack {
            fsc(tank.longitudinal_surface_inertia)
        } else {
            0.0
        },
    }
}

/// GM with the free-surface corrections of every slack tank and the loss from
/// every suspended load (reference §4). Empty and full tanks have no free surface.
pub fn stability(vessel: &Vessel) -> Result<Stability, PhysicsError> {
    let heights = metacentric_heights(vessel)?;
    let tanks: Vec<TankCorrection> = vessel
        .tanks
        .iter()
        .map(|t| tank_correction(t, vessel))
        .collect();
    let loads: Vec<LoadCorrection> = vessel
        .loads
        .iter()
        .map(|l| LoadCorrection {
            name: l.name.clone(),
            loss: suspended_load_gm_loss(l.mass, l.rope_length, vessel.mass),
        })
        .collect();
    let fsc_t: f64 = tanks.iter().map(|t| t.transverse).sum();
    let fsc_l: f64 = tanks.iter().map(|t| t.longitudinal).sum();
    let load_loss: f64 = loads.iter().map(|l| l.loss).sum();
    Ok(Stability {
        gm_t_eff: heights.gm_t - fsc_t - load_loss,
        gm_l_eff: heights.gm_l - fsc_l - load_loss,
        heights,
        tanks,
        loads,
        fsc_t,
        fsc_l,
        load_loss,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slack_tank_example_of_the_core_issue() {
        // 20 m × 10 m sea-water tank on a 10 000 m³ barge: 1025·(20·10³/12)/(1025·1e4).
        let (i_t, _) = rectangular_surface_inertia(20.0, 10.0);
        let fsc = free_surface_correction(1025.0, i_t, 1025.0, 10_000.0);
        assert!((fsc - 1.0 / 6.0).abs() < 1e-12);
    }

    #[test]
    fn suspended_load_loss_closed_form() {
        assert!((suspended_load_gm_loss(50e3, 20.0, 1e7) - 0.1).abs() < 1e-15);
    }

    #[test]
    fn morrish_for_box_is_half_draft() {
        // A box has ∇/A_wp = T, so KB = (2.5T − T)/3 = T/2.
        assert!((morrish_kb(8.0, 800.0, 100.0) - 4.0).abs() < 1e-12);
    }
}
