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

use super::rankine::Panel;
use crate::physics::PhysicsError;
use nalgebra::{DMatrix, Matrix3, Matrix6, Vector3};
use rayon::prelude::*;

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
    /// The sign of the image source.
    fn image(self) -> Option<f64> {
        match self {
            FreeSurface::Absent => None,
            FreeSurface::RigidWall => Some(1.0),
            FreeSurface::ZeroPotential => Some(-1.0),
        }
    }
}

/// Panels a row of the influence matrices is handed to a thread at.
const ROWS_A_TASK: usize = 16;

/// The 6 × 6 added mass (kg, kg·m, kg·m²) of the body the panels wet, in
/// the limit `surface` says, about `reference` (BODY axes, m), for a fluid
/// of density `rho` — the equations in the module's text.
pub fn limit_added_mass(
    panels: &[Panel],
    surface: FreeSurface,
    reference: &Vector3<f64>,
    rho: f64,
) -> Result<Matrix6<f64>, PhysicsError> {
    let n = panels.len();
    if n == 0 {
        return Err(PhysicsError::InvalidValue {
            what: "panels".into(),
            expected: "at least one wetted panel".into(),
            got: "none".into(),
        });
    }
    if let Some(p) = panels.iter().find(|p| {
        // A warped panel's plane may lift a waterline vertex a little.
        surface != FreeSurface::Absent && p.vertices.iter().any(|v| v.z < -0.05 * p.diameter)
    }) {
        return Err(PhysicsError::InvalidValue {
            what: "panels".into(),
            expected: "wetted panels below the free surface (BODY z ≥ 0)".into(),
            got: format!("a panel at z = {:.4} m", p.centroid.z),
        });
    }
    let curvature = mean_curvatures(panels);
    let mirror = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0));
    let image = surface.image();
    // Rows of (the body condition's matrix, the potential's matrix).
    let rows: Vec<(Vec<f64>, Vec<f64>)> = (0..n)
        .into_par_iter()
        .with_min_len(ROWS_A_TASK)
        .map(|i| {
            let (p, normal) = (panels[i].centroid, panels[i].normal);
            let mirrored = mirror * p;
            let mut condition = vec![0.0; n];
            let mut potential = vec![0.0; n];
            for (j, panel) in panels.iter().enumerate() {
                let direct = panel.influence(&p);
                let (mut k, mut s) = (normal.dot(&direct.gradient), direct.source);
                if let Some(sign) = image {
                    let reflected = panel.influence(&mirrored);
                    k += sign * normal.dot(&(mirror * reflected.gradient));
                    s += sign * reflected.source;
                }
                condition[j] = -k / (4.0 * std::f64::consts::PI);
                potential[j] = -s / (4.0 * std::f64::consts::PI);
            }
            // The panel's own influence as the curved patch it stands for,
            // not the flat one (whose principal value is 0): K_ii = −H S_ii/2
            // (the patch z = −(κ₁u² + κ₂v²)/2 under its tangent plane).
            let own = panels[i].influence(&p).source;
            condition[i] += 0.5 + curvature[i] * own / (8.0 * std::f64::consts::PI);
            (condition, potential)
        })
        .collect();
    let condition = DMatrix::from_fn(n, n, |i, j| rows[i].0[j]);
    let potential = DMatrix::from_fn(n, n, |i, j| rows[i].1[j]);
    let modes = DMatrix::from_fn(n, 6, |i, k| generalised_normal(&panels[i], reference)[k]);
    let sources = condition.lu().solve(&modes).ok_or_else(|| {
        PhysicsError::Singular(
            "the panels' influence matrix is singular: panels overlap or a normal points into the body"
                .into(),
        )
    })?;
    let phi = potential * sources;
    let mut added: Matrix6<f64> = Matrix6::zeros();
    for (i, panel) in panels.iter().enumerate() {
        let normal = generalised_normal(panel, reference);
        for k in 0..6 {
            for j in 0..6 {
                added[(k, j)] -= rho * phi[(i, j)] * normal[k] * panel.area;
            }
        }
    }
    if added.iter().any(|v| !v.is_finite()) {
        return Err(PhysicsError::NonFinite(
            "the added mass from the panels".into(),
        ));
    }
    Ok(added)
}

/// Normals this far apart (30°) meet at an edge of the hull (a chine, a
/// box's corner), not on a curved surface: no curvature is read across them.
const EDGE_COSINE: f64 = 0.866;

/// Each panel's mean curvature H = (κ₁ + κ₂)/2 (1/m, positive where the hull
/// is convex), estimated from its neighbours within two diameters: along
/// each centroid-to-centroid chord d the normal curvature (n_j − n_i)·d/|d|²,
/// averaged over the neighbours (over directions, the mean of the normal
/// curvatures is H). Flat panels stand for a curved hull; the curvature
/// restores the patch's own influence they leave out (of order H times the
/// panel's size), which would otherwise be a first-order error in the panel
/// size.
pub fn mean_curvatures(panels: &[Panel]) -> Vec<f64> {
    panels
        .par_iter()
        .with_min_len(ROWS_A_TASK)
        .map(|p| {
            let (mut sum, mut count) = (0.0, 0usize);
            for q in panels {
                let d = q.centroid - p.centroid;
                let gap = d.norm();
                if gap == 0.0
                    || gap > p.diameter.max(q.diameter) * 1.5
                    || p.normal.dot(&q.normal) < EDGE_COSINE
                {
                    continue;
                }
                sum += (q.normal - p.normal).dot(&d) / (gap * gap);
                count += 1;
            }
            if count == 0 { 0.0 } else { sum / count as f64 }
        })
        .collect()
}

/// (n, r × n) at the panel's centroid, r from `reference`.
fn generalised_normal(panel: &Panel, reference: &Vector3<f64>) -> [f64; 6] {
    let n = panel.normal;
    let m = (panel.centroid - reference).cross(&n);
    [n.x, n.y, n.z, m.x, m.y, m.z]
}
