//! Hydrostatic tables: one row a draft, the rows computed in parallel (each
//! row is independent, so the numbers are those of the serial loop).

use super::integrals::{Position, Quadrature, hydrostatics};
use super::topology::Mesh;
use crate::physics::PhysicsError;
use rayon::prelude::*;

/// One row of a hydrostatic table (upright, at a draft above the keel).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HydrostaticRow {
    /// T (m above the keel).
    pub draft: f64,
    pub volume: f64,
    /// Δ = ρ∇ (t).
    pub displacement_t: f64,
    pub kb: f64,
    pub lcb: f64,
    pub waterplane_area: f64,
    pub lcf: f64,
    /// Tonnes per centimetre immersion ρ A_wp / 100 (t/cm).
    pub tpc: f64,
    /// Moment to change trim 1 cm, Δ GM_L / (100 L_wl) (t·m/cm).
    pub mct_1cm: f64,
    pub bm_t: f64,
    pub bm_l: f64,
    pub km_t: f64,
    pub km_l: f64,
    /// C_b = ∇ / (L_wl B_wl T).
    pub block_coefficient: f64,
    /// C_wp = A_wp / (L_wl B_wl).
    pub waterplane_coefficient: f64,
}

/// The hydrostatics of the upright hull at draft T, its keel (deepest point, BODY
/// z) at `keel`: KB = T − z_b, KM = KB + BM (§4), TPC = ρA_wp/100, MCT 1 cm =
/// Δ GM_L/(100 L_wl) with GM_L = KB + BM_L − KG, or ≈ BM_L without a KG.
pub fn hydrostatic_row(
    mesh: &Mesh,
    draft: f64,
    keel: f64,
    rho: f64,
    kg: Option<f64>,
    quadrature: Quadrature,
) -> Result<HydrostaticRow, PhysicsError> {
    let h = hydrostatics(
        mesh,
        &Position {
            z: draft - keel,
            phi: 0.0,
            theta: 0.0,
        },
        quadrature,
    )?;
    let wp = &h.waterplane;
    let displacement_t = rho * h.volume / 1000.0;
    let kb = draft - h.centre_of_buoyancy.z;
    let (bm_t, bm_l) = (
        wp.transverse_inertia / h.volume,
        wp.longitudinal_inertia / h.volume,
    );
    let gm_l = kg.map_or(bm_l, |kg| kb + bm_l - kg);
    let (l, b) = (h.waterline_length, h.waterline_breadth);
    let ratio = |num: f64, den: f64| if den > 0.0 { num / den } else { 0.0 };
    Ok(HydrostaticRow {
        draft,
        volume: h.volume,
        displacement_t,
        kb,
        lcb: h.centre_of_buoyancy.x,
        waterplane_area: wp.area,
        lcf: wp.lcf,
        tpc: rho * wp.area / 100.0 / 1000.0,
        mct_1cm: ratio(displacement_t * gm_l, 100.0 * l),
        bm_t,
        bm_l,
        km_t: kb + bm_t,
        km_l: kb + bm_l,
        block_coefficient: ratio(h.volume, l * b * draft),
        waterplane_coefficient: ratio(wp.area, l * b),
    })
}

/// The rows of [`hydrostatic_row`] for every draft, in order.
pub fn hydrostatic_table(
    mesh: &Mesh,
    drafts: &[f64],
    keel: f64,
    rho: f64,
    kg: Option<f64>,
    quadrature: Quadrature,
) -> Vec<Result<HydrostaticRow, PhysicsError>> {
    drafts
        .par_iter()
        .map(|&t| hydrostatic_row(mesh, t, keel, rho, kg, quadrature))
        .collect()
}

/// Rows of a hydrostatic table: about 0.25 ms each on the 10 000-panel
/// coaster (10 000 rows: 2.5 s).
pub const TABLE_ROWS: crate::physics::WorkBound = crate::physics::WorkBound {
    most: 10_000,
    each: "a hydrostatic row",
};
