//! Added mass in the limits of frequency, from the wetted panels alone.
//!
//! As ω → 0 the free surface is a rigid wall (∂φ/∂z = 0 at z = 0); as ω → ∞
//! the potential vanishes there (φ = 0). Either way the Green function is the
//! Rankine source and its mirror image in the plane z = 0,
//! G = −(1/4π)(1/r ± 1/r′), + for the wall and − for φ = 0 (Newman 1977,
//! *Marine Hydrodynamics*, chapters 4 and 6); a deeply submerged body (no free
//! surface) has G = −1/(4π r). With constant sources σ on N panels collocated
//! at their centroids (Hess & Smith 1964), the body condition ∂φ_k/∂n = n_k
//! (the generalised normal (n, r × n) of mode k) reads
//!
//! σ_i/2 − (1/4π) Σ_j σ_j n_i·(∇S_j(P_i) ± M ∇S_j(M P_i)) = n_k(P_i),
//!
//! M = diag(1, 1, −1) the mirror, S_j the exact integral of 1/r over panel j
//! ([`super::rankine`]); then φ_k(P_i) = −(1/4π) Σ_j σ_j (S_j(P_i) ± S_j(M P_i))
//! and the added mass A_kj = −ρ ∫ φ_j n_k dS (n out of the body; Newman
//! 1977, chapter 4). One LU factorisation serves the six modes.
//!
//! ```
//! use hydro::physics::bem::limits::{FreeSurface, limit_added_mass};
//! use hydro::physics::bem::rankine::Panel;
//! use hydro::physics::Vector3;
//!
//! // A cube of side 2, deep in the fluid: its added mass in surge is about
//! // 0.7 of the displaced mass (a classic, computed here from 6 × 16 panels).
//! let mut panels = Vec::new();
//! let n = 4;
//! for axis in 0..3 {
//!     for side in [-1.0, 1.0] {
//!         for i in 0..n {
//!             for j in 0..n {
//!                 let (u0, v0) = (-1.0 + 2.0 * i as f64 / n as f64, -1.0 + 2.0 * j as f64 / n as f64);
//!                 let h = 2.0 / n as f64;
//!                 let corner = |u: f64, v: f64| {
//!                     let mut p = Vector3::zeros();
//!                     p[axis] = side;
//!                     p[(axis + 1) % 3] = u;
//!                     p[(axis + 2) % 3] = v;
//!                     p
//!                 };
//!                 let mut face = vec![corner(u0, v0), corner(u0 + h, v0), corner(u0 + h, v0 + h), corner(u0, v0 + h)];
//!                 if side < 0.0 {
//!                     face.reverse();
//!                 }
//!                 panels.push(Panel::new(&face).unwrap());
//!             }
//!         }
//!     }
//! }
//! let a = limit_added_mass(&panels, FreeSurface::Absent, &Vector3::zeros(), 1.0).unwrap();
//! let share = a[(0, 0)] / 8.0;
//! assert!((0.6..0.8).contains(&share), "{share}");
//! ```

use super::influence::{Image, RankinePart, check_wetted, generalised_normal, solve_whole};
use super::rankine::Panel;
use super::symmetry::SymmetricPanels;
use crate::physics::PhysicsError;
use faer::Mat;
use nalgebra::{Matrix6, Vector3};

/// What the plane z = 0 is to the flow.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FreeSurface {
    /// No free surface: a body deep in unbounded fluid.
    Absent,
    /// ω → 0: the surface is a rigid wall, ∂φ/∂z = 0 (image +).
    RigidWall,
    /// ω → ∞: the potential vanishes on the surface, φ = 0 (image −).
    ZeroPotential,
}

impl FreeSurface {
    /// The image source this surface stands for.
    fn image(self) -> Image {
        match self {
            FreeSurface::Absent => Image::None,
            FreeSurface::RigidWall => Image::Same,
            FreeSurface::ZeroPotential => Image::Opposite,
        }
    }
}

/// The 6 × 6 added mass (kg, kg·m, kg·m²) of the body the panels wet, in
/// the limit `surface` says, about `reference` (BODY axes, m), for a fluid
/// of density `rho` — the equations in the module's text.
pub fn limit_added_mass(
    panels: &[Panel],
    surface: FreeSurface,
    reference: &Vector3<f64>,
    rho: f64,
) -> Result<Matrix6<f64>, PhysicsError> {
    symmetric_limit_added_mass(
        &SymmetricPanels::unreduced(panels, panels.len()),
        surface,
        reference,
        rho,
    )
}

/// [`limit_added_mass`] for a hull given by the representatives of its
/// symmetry ([`super::symmetry`]; a lid, if any, is left out).
pub fn symmetric_limit_added_mass(
    body: &SymmetricPanels,
    surface: FreeSurface,
    reference: &Vector3<f64>,
    rho: f64,
) -> Result<Matrix6<f64>, PhysicsError> {
    let hull = body.hull_only();
    check_wetted(&hull.panels, surface != FreeSurface::Absent)?;
    let rankine = RankinePart::new(&hull, surface.image());
    added_mass_of(&hull, &rankine, reference, rho)
}

/// A as ω → ∞ in water `depth` m deep (φ = 0 on the surface, the bed
/// rigid): [`symmetric_limit_added_mass`] with the images of both planes
/// ([`super::influence::infinite_frequency_images`]).
pub fn infinite_frequency_over_bed(
    body: &SymmetricPanels,
    depth: f64,
    reference: &Vector3<f64>,
    rho: f64,
) -> Result<Matrix6<f64>, PhysicsError> {
    let hull = body.hull_only();
    check_wetted(&hull.panels, true)?;
    let rankine = RankinePart::infinite_frequency_over_bed(&hull, depth);
    added_mass_of(&hull, &rankine, reference, rho)
}

/// A_kj = −ρ ∫ φ_j n_k dS for the hull's panels with the given S and K.
fn added_mass_of(
    hull: &SymmetricPanels,
    rankine: &RankinePart,
    reference: &Vector3<f64>,
    rho: f64,
) -> Result<Matrix6<f64>, PhysicsError> {
    let whole = hull.whole();
    let modes = Mat::<f64>::from_fn(whole.len(), 6, |i, k| {
        generalised_normal(&whole[i], reference)[k]
    });
    let (_, phi) = solve_whole(hull, &rankine.normal_velocity, &rankine.potential, &modes);
    let mut added: Matrix6<f64> = Matrix6::zeros();
    for (i, panel) in whole.iter().enumerate() {
        let normal = generalised_normal(panel, reference);
        for k in 0..6 {
            for j in 0..6 {
                added[(k, j)] -= rho * phi[(i, j)] * normal[k] * panel.area;
            }
        }
    }
    if added.iter().any(|v| !v.is_finite()) {
        return Err(PhysicsError::Singular(
            "the panels' influence matrix is singular: panels overlap or a normal points into the body"
                .into(),
        ));
    }
    Ok(added)
}
