//! The frequency-independent part of the panel method: the Rankine source
//! 1/r and its mirror image 1/r₁ in the calm surface, integrated exactly
//! over every panel at every centroid ([`super::rankine`]), as two matrices
//! computed once for a run and reused at every frequency.
//!
//! With constant sources σ_j on the panels and G = −(1/4π)(1/r ± 1/r₁ + …),
//! the potential at centroid i is φ_i = Σ_j S_ij σ_j and its normal
//! derivative ∂φ/∂n_i = Σ_j K_ij σ_j (Hess & Smith 1964), with
//!
//! S_ij = −(1/4π) (S_j(P_i) ± S_j(M P_i)),
//! K_ij = δ_ij/2 − (1/4π) n_i·(∇S_j(P_i) ± M ∇S_j(M P_i)),
//!
//! M = diag(1, 1, −1) the mirror, + for a rigid surface (and the finite
//! frequencies, whose wave part is added to it), − for φ = 0 on it. Flat
//! panels stand for a curved hull: each panel's own term is that of the
//! curved patch, K_ii += H_i S_i(P_i)/(8π) (the patch z = −(κ₁u² + κ₂v²)/2
//! under its tangent plane contributes −H S/2 to the principal value, with
//! H its mean curvature, [`mean_curvatures`]).

use super::rankine::Panel;
use crate::physics::PhysicsError;
use faer::Mat;
use nalgebra::{Matrix3, Vector3};
use rayon::prelude::*;
use std::f64::consts::PI;

/// What the plane z = 0 is to the Rankine part.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Image {
    /// No free surface: a body deep in unbounded fluid.
    None,
    /// The mirror source with the same sign (a rigid wall; the finite
    /// frequencies' Rankine part).
    Same,
    /// The mirror source with the opposite sign (φ = 0 on the surface).
    Opposite,
}

/// The matrices S and K of the module's text, column j the influence of
/// panel j.
#[derive(Debug, Clone)]
pub struct RankinePart {
    pub potential: Mat<f64>,
    pub normal_velocity: Mat<f64>,
    /// S_j(M P_i), the image's 1/r₁ integrated over panel j, for the wave
    /// part's own −2K/r₁ term (empty without an image).
    pub image_source: Mat<f64>,
}

/// The wetted panels checked: at least one, none above the calm surface
/// (BODY z ≥ 0, a warped panel's plane allowed to lift a vertex by 5 % of
/// its diameter) when there is a surface.
pub fn check_wetted(panels: &[Panel], surface: bool) -> Result<(), PhysicsError> {
    if panels.is_empty() {
        return Err(PhysicsError::InvalidValue {
            what: "panels".into(),
            expected: "at least one wetted panel".into(),
            got: "none".into(),
        });
    }
    if let Some(p) = panels
        .iter()
        .find(|p| surface && p.vertices.iter().any(|v| v.z < -0.05 * p.diameter))
    {
        return Err(PhysicsError::InvalidValue {
            what: "panels".into(),
            expected: "wetted panels below the free surface (BODY z ≥ 0)".into(),
            got: format!("a panel at z = {:.4} m", p.centroid.z),
        });
    }
    Ok(())
}

impl RankinePart {
    /// S and K for the panels with the given image, columns in parallel.
    pub fn new(panels: &[Panel], image: Image) -> RankinePart {
        let n = panels.len();
        let curvature = mean_curvatures(panels);
        let mirror = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0));
        let sign = match image {
            Image::None => 0.0,
            Image::Same => 1.0,
            Image::Opposite => -1.0,
        };
        let mut potential = Mat::<f64>::zeros(n, n);
        let mut normal_velocity = Mat::<f64>::zeros(n, n);
        let mut image_source = Mat::<f64>::zeros(n, n);
        potential
            .par_col_iter_mut()
            .zip(normal_velocity.par_col_iter_mut())
            .zip(image_source.par_col_iter_mut())
            .enumerate()
            .for_each(|(j, ((mut s_col, mut k_col), mut i_col))| {
                let panel = &panels[j];
                for i in 0..n {
                    let (p, normal) = (panels[i].centroid, panels[i].normal);
                    let direct = panel.influence(&p);
                    let (mut k, mut s) = (normal.dot(&direct.gradient), direct.source);
                    if sign != 0.0 {
                        let reflected = panel.influence(&(mirror * p));
                        k += sign * normal.dot(&(mirror * reflected.gradient));
                        s += sign * reflected.source;
                        i_col[i] = reflected.source;
                    }
                    s_col[i] = -s / (4.0 * PI);
                    k_col[i] = -k / (4.0 * PI);
                    if i == j {
                        k_col[i] += 0.5 + curvature[i] * direct.source / (8.0 * PI);
                    }
                }
            });
        RankinePart {
            potential,
            normal_velocity,
            image_source,
        }
    }
}

/// Panels a thread takes at a time where each is cheap.
const PANELS_A_TASK: usize = 16;

/// Normals this far apart (30°) meet at an edge of the hull (a chine, a
/// box's corner), not on a curved surface: no curvature is read across them.
const EDGE_COSINE: f64 = 0.866;

/// Each panel's mean curvature H = (κ₁ + κ₂)/2 (1/m, positive where the hull
/// is convex), estimated from its neighbours within 1.5 diameters: along
/// each centroid-to-centroid chord d the normal curvature (n_j − n_i)·d/|d|²,
/// averaged over the neighbours (over directions, the mean of the normal
/// curvatures is H). Flat panels stand for a curved hull; the curvature
/// restores the patch's own influence they leave out (of order H times the
/// panel's size), which would otherwise be a first-order error in the panel
/// size.
pub fn mean_curvatures(panels: &[Panel]) -> Vec<f64> {
    panels
        .par_iter()
        .with_min_len(PANELS_A_TASK)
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

/// (n, r × n) at the panel's centroid, r from `reference`: the body
/// condition ∂φ_k/∂n = n_k of mode k (surge, sway, heave, roll, pitch, yaw).
pub fn generalised_normal(panel: &Panel, reference: &Vector3<f64>) -> [f64; 6] {
    let n = panel.normal;
    let m = (panel.centroid - reference).cross(&n);
    [n.x, n.y, n.z, m.x, m.y, m.z]
}
