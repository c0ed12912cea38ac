//! A hull mesh at one floating position as `hydro hull` reports it: its
//! hydrostatics, the waterplane area against further sinkage, and for a body
//! of given mass and CG its restoring matrices, metacentric heights and
//! equilibrium (reference §3).

use super::{
    Equilibrium, Mesh, MeshHydrostatics, Position, Quadrature, find_equilibrium,
    fossen_restoring_matrix, hydrostatics_and_areas, wamit_restoring_matrix,
};
use crate::physics::frames::wamit_to_body;
use crate::physics::{Matrix6, PhysicsError, Vector3};

/// What to compute of a hull at a position.
#[derive(Debug, Clone, Copy)]
pub struct HullRequest<'a> {
    pub mesh: &'a Mesh,
    pub rho: f64,
    pub g: f64,
    pub quadrature: Quadrature,
    /// The position, or the start of the equilibrium search.
    pub position: Position,
    /// The body's mass (kg) and CG (BODY, from CO), for the restoring
    /// matrices and the equilibrium.
    pub body: Option<(f64, Vector3<f64>)>,
    /// Find the floating position of `body` first.
    pub equilibrium: bool,
    /// The baseline's BODY z (m), for KB and KM when upright.
    pub baseline_z: f64,
    /// Also the waterplane area at further sinkages (±20 % of the draught in
    /// steps of 5 %), for the nonlinear heave term.
    pub area_table: bool,
}

/// The restoring of a body of given mass and CG at the position.
#[derive(Debug, Clone, PartialEq)]
pub struct HullRestoring {
    /// WAMIT's convention at CO, in WAMIT axes (z up, y to port), SI.
    pub wamit: Matrix6<f64>,
    /// Fossen's G at CO, BODY axes (reference §3).
    pub fossen: Matrix6<f64>,
    pub gm_t: f64,
    pub gm_l: f64,
}

/// Something the user should know about a hull's state.
#[derive(Debug, Clone, PartialEq)]
pub enum HullNotice {
    /// Unstable upright: it floats at an angle of loll φ (rad); `symmetric`
    /// when no heeling moment picks the side.
    Loll { phi: f64, symmetric: bool },
    /// An equilibrium unstable in roll with no angle of loll found.
    RollUnstable,
    /// ρ∇ differs from the mass by this fraction at a position given, not
    /// found: the body is not floating freely there.
    Imbalance(f64),
}

/// A hull at one position.
#[derive(Debug, Clone, PartialEq)]
pub struct HullState {
    pub position: Position,
    pub equilibrium: Option<Equilibrium>,
    pub hydrostatics: MeshHydrostatics,
    /// (further sinkage ζ (m), A_wp (m²)) where the waterline cuts the hull.
    pub areas: Vec<(f64, f64)>,
    /// The baseline's depth below the water, when upright (KB, KM from it).
    pub keel_depth: Option<f64>,
    pub restoring: Option<HullRestoring>,
    pub notices: Vec<HullNotice>,
}

/// The hull of `request` at its position, or at the equilibrium of its body
/// ([`find_equilibrium`]), with its hydrostatics ([`hydrostatics_and_areas`])
/// and the WAMIT and Fossen restoring matrices of its body
/// ([`wamit_restoring_matrix`], [`fossen_restoring_matrix`]).
pub fn hull_state(request: &HullRequest) -> Result<HullState, PhysicsError> {
    let mesh = request.mesh;
    let mut position = request.position;
    let mut notices = vec![];
    let equilibrium = match (request.equilibrium, request.body) {
        (true, Some((mass, cg))) => {
            let eq = find_equilibrium(mesh, mass, request.rho, &cg, position)?;
            position = eq.position;
            if eq.loll {
                notices.push(HullNotice::Loll {
                    phi: position.phi,
                    symmetric: cg.y == 0.0,
                });
            } else if !eq.roll_stable {
                notices.push(HullNotice::RollUnstable);
            }
            Some(eq)
        }
        (true, None) => {
            return Err(PhysicsError::InvalidValue {
                what: "equilibrium".into(),
                expected: "a mass and a centre of gravity".into(),
                got: "none".into(),
            });
        }
        (false, _) => None,
    };
    let sinkages: Vec<f64> = if request.area_table {
        let scale = mesh.depth_below_water(&position).max(1e-3);
        (-4..=4).map(|k| 0.05 * scale * k as f64).collect()
    } else {
        Vec::new()
    };
    let (h, areas) = hydrostatics_and_areas(mesh, &position, request.quadrature, &sinkages)?;
    let rho_g = request.rho * request.g;
    let restoring = request.body.map(|(mass, cg)| {
        let c_body = wamit_restoring_matrix(&h, rho_g, mass * request.g, &cg);
        let (fossen, gm_t, gm_l) = fossen_restoring_matrix(&h, rho_g, &cg);
        HullRestoring {
            wamit: wamit_to_body(&c_body),
            fossen,
            gm_t,
            gm_l,
        }
    });
    if let (Some((mass, _)), false) = (request.body, request.equilibrium) {
        let imbalance = (request.rho * h.volume - mass) / mass;
        if imbalance.abs() > 1e-3 {
            notices.push(HullNotice::Imbalance(imbalance));
        }
    }
    Ok(HullState {
        keel_depth: (position.phi == 0.0 && position.theta == 0.0)
            .then_some(request.baseline_z + position.z),
        position,
        equilibrium,
        hydrostatics: h,
        areas: sinkages
            .iter()
            .zip(areas)
            .filter_map(|(z, a)| a.map(|a| (*z, a)))
            .collect(),
        restoring,
        notices,
    })
}
