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
use super::symmetry::SymmetricPanels;
use crate::physics::PhysicsError;
use faer::Mat;
use faer::linalg::solvers::Solve;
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
/// representative j and its images ([`super::symmetry`]): for each
/// character χ of the symmetry a block of rows, χ·n + i the combination
/// Σ_g χ(g) of the influences of g·j at centroid i (one block, S and K
/// themselves, without symmetry).
#[derive(Debug, Clone)]
pub struct RankinePart {
    pub potential: Mat<f64>,
    pub normal_velocity: Mat<f64>,
    /// S_j(M P_i), the image's 1/r₁ integrated over panel j, for the wave
    /// part's own −2K/r₁ term (zero without an image).
    pub image_source: Mat<f64>,
    /// In water of finite depth h, the source's image in the bed (ζ →
    /// 2h − ζ, the same sign) as S and K add it: −(1/4π) S_j(B P_i) and
    /// −(1/4π) n_i·B ∇S_j(B P_i), B the mirror in z = h
    /// ([`super::finite_depth`]). `None` in deep water.
    pub bed: Option<BedImage>,
}

/// The bed's image terms of [`RankinePart`], in its layout.
#[derive(Debug, Clone)]
pub struct BedImage {
    /// h (m).
    pub depth: f64,
    pub potential: Mat<f64>,
    pub normal_velocity: Mat<f64>,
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
    pub fn new(body: &SymmetricPanels, image: Image) -> RankinePart {
        RankinePart::build(body, image, None, None)
    }

    /// [`RankinePart::new`] with the bed's image of water `depth` m deep
    /// too (the finite frequencies in finite depth).
    pub fn with_bed(body: &SymmetricPanels, image: Image, depth: f64) -> RankinePart {
        RankinePart::build(body, image, Some(depth), None)
    }

    /// S and K as ω → ∞ over a bed `depth` m down: φ = 0 on the surface
    /// and ∂φ/∂n = 0 on the bed, the sources' images in both
    /// ([`infinite_frequency_images`]) in S and K themselves.
    pub fn infinite_frequency_over_bed(body: &SymmetricPanels, depth: f64) -> RankinePart {
        RankinePart::build(body, Image::Opposite, None, Some(depth))
    }

    fn build(
        body: &SymmetricPanels,
        image: Image,
        depth: Option<f64>,
        walls: Option<f64>,
    ) -> RankinePart {
        let n = body.len();
        let characters = body.symmetry.characters();
        let rows = n * characters.len();
        let whole_curvature = mean_curvatures(&body.whole());
        let curvature: Vec<f64> = (0..n)
            .map(|i| whole_curvature[body.whole_index(0, i)])
            .collect();
        let mirror = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0));
        let sign = match image {
            Image::None => 0.0,
            Image::Same => 1.0,
            Image::Opposite => -1.0,
        };
        let mut potential = Mat::<f64>::zeros(rows, n);
        let mut normal_velocity = Mat::<f64>::zeros(rows, n);
        let mut image_source = Mat::<f64>::zeros(rows, n);
        let bed_rows = if depth.is_some() { rows } else { 0 };
        let mut bed_potential = Mat::<f64>::zeros(bed_rows, n);
        let mut bed_velocity = Mat::<f64>::zeros(bed_rows, n);
        potential
            .par_col_iter_mut()
            .zip(normal_velocity.par_col_iter_mut())
            .zip(image_source.par_col_iter_mut())
            .zip(bed_potential.par_col_iter_mut())
            .zip(bed_velocity.par_col_iter_mut())
            .enumerate()
            .for_each(
                |(j, ((((mut s_col, mut k_col), mut i_col), mut b_col), mut v_col))| {
                    for (g, images) in body.images.iter().enumerate() {
                        let panel = &images[j];
                        for (i, field) in body.panels.iter().enumerate() {
                            let (p, normal) = (field.centroid, field.normal);
                            let direct = panel.influence(&p);
                            let (mut k, mut s, mut r) =
                                (normal.dot(&direct.gradient), direct.source, 0.0);
                            if sign != 0.0 {
                                let reflected = panel.influence(&(mirror * p));
                                k += sign * normal.dot(&(mirror * reflected.gradient));
                                s += sign * reflected.source;
                                r = reflected.source;
                            }
                            if let Some(h) = walls {
                                let (source, gradient) = infinite_frequency_images(panel, &p, h);
                                s += source;
                                k += normal.dot(&gradient);
                            }
                            let (s, mut k) = (-s / (4.0 * PI), -k / (4.0 * PI));
                            if g == 0 && i == j {
                                k += 0.5 + curvature[j] * direct.source / (8.0 * PI);
                            }
                            for (c, chi) in characters.iter().enumerate() {
                                let row = c * n + i;
                                s_col[row] += chi[g] * s;
                                k_col[row] += chi[g] * k;
                                i_col[row] += chi[g] * r;
                            }
                            if let Some(h) = depth {
                                let bed = panel.influence(&Vector3::new(p.x, p.y, 2.0 * h - p.z));
                                let s = -bed.source / (4.0 * PI);
                                let k = -normal.dot(&(mirror * bed.gradient)) / (4.0 * PI);
                                for (c, chi) in characters.iter().enumerate() {
                                    b_col[c * n + i] += chi[g] * s;
                                    v_col[c * n + i] += chi[g] * k;
                                }
                            }
                        }
                    }
                },
            );
        RankinePart {
            potential,
            normal_velocity,
            image_source,
            bed: depth.map(|depth| BedImage {
                depth,
                potential: bed_potential,
                normal_velocity: bed_velocity,
            }),
        }
    }
}

/// Whole periods of the image series [`infinite_frequency_images`] sums
/// image by image; beyond them its tail is an integral.
pub const IMAGE_PERIODS: i32 = 6;

/// ∫ over `panel` of the images of its sources in a surface where φ = 0
/// (z = 0) and a bed where ∂φ/∂n = 0 (z = h), at `p`, and the gradient in
/// `p` (the source itself and its mirror −ζ left out: the caller's 1/r and
/// −1/r₁). Reflected in both planes over and over, a source at ζ has
/// images of sign + at ζ + 4nh and 2h − ζ + 4nh and of sign − at −ζ + 4nh
/// and 2h + ζ + 4nh, n any integer (each plane's mirror of each image is
/// another: + pairs about z = h, ± pairs about z = 0). Periods |n| ≤
/// [`IMAGE_PERIODS`] are integrated over the panel ([`Panel::influence`]);
/// the rest, four images a period of no net charge nor dipole, by the
/// midpoint rule's integral from n = N + ½ at the panel's centroid,
/// Σ_{n>N} 1/|p − a − 4nh| ≈ (1/4h) ∫_{N+½}^∞ …, whose logarithms
/// −(1/4h) Σ_i q_i ln(u_i + √(u_i² + R²)) (u_i the distance along z to the
/// first image left out) are finite in sum because Σ q_i = 0, with
/// Euler–Maclaurin's first correction (1/24) f′(N + ½).
pub fn infinite_frequency_images(panel: &Panel, p: &Vector3<f64>, h: f64) -> (f64, Vector3<f64>) {
    let (mut source, mut gradient) = (0.0, Vector3::zeros());
    // (reflected?, offset, sign) of each image a period, z_img = offset ± ζ + 4nh.
    let kinds = [
        (false, 0.0, 1.0),
        (true, 0.0, -1.0),
        (true, 2.0 * h, 1.0),
        (false, 2.0 * h, -1.0),
    ];
    for n in -IMAGE_PERIODS..=IMAGE_PERIODS {
        for &(reflected, offset, sign) in &kinds {
            if n == 0 && offset == 0.0 {
                continue; // the source and its mirror in the surface
            }
            let c = offset + 4.0 * h * n as f64;
            let (point, flip) = if reflected {
                (Vector3::new(p.x, p.y, c - p.z), -1.0)
            } else {
                (Vector3::new(p.x, p.y, p.z - c), 1.0)
            };
            let influence = panel.influence(&point);
            source += sign * influence.source;
            gradient += sign
                * Vector3::new(
                    influence.gradient.x,
                    influence.gradient.y,
                    flip * influence.gradient.z,
                );
        }
    }
    let zeta = panel.centroid.z;
    let (dx, dy) = (p.x - panel.centroid.x, p.y - panel.centroid.y);
    let r2 = dx * dx + dy * dy;
    let far = 4.0 * h * (IMAGE_PERIODS as f64 + 0.5);
    for upward in [false, true] {
        for &(reflected, offset, sign) in &kinds {
            let base = offset + if reflected { -zeta } else { zeta };
            // The first image left out, as far as the series' midpoint.
            let u = if upward {
                p.z - base + far
            } else {
                base + far - p.z
            };
            let root = (u * u + r2).sqrt();
            let weight = sign * panel.area / (4.0 * h);
            source -= weight * (u + root).ln();
            let along = if upward { 1.0 } else { -1.0 };
            gradient.z -= weight * along / root;
            let radial = weight / (root * (u + root));
            gradient.x -= radial * dx;
            gradient.y -= radial * dy;
            // Euler–Maclaurin's first correction to the midpoint rule,
            // +f′(N + ½)/24, f = q S/√(R² + u²) with u growing 4h a period.
            let correction = sign * panel.area * h / 6.0;
            let root3 = root * root * root;
            let root5 = root3 * root * root;
            source -= correction * u / root3;
            gradient.z -= correction * along * (r2 - 2.0 * u * u) / root5;
            gradient.x += 3.0 * correction * u * dx / root5;
            gradient.y += 3.0 * correction * u * dy / root5;
        }
    }
    (source, gradient)
}

/// The whole body's sources σ and potential φ = S σ at each of its panels
/// ([`SymmetricPanels::whole_index`]'s order) where K σ = f, for a
/// right-hand side f over the whole body's panels (a column a problem):
/// f split by character, one LU factorisation a character's block of the
/// stacked `system` and `potential` ([`RankinePart`]'s layout), and the
/// parts put together again ([`super::symmetry`]'s equations).
pub fn solve_whole<T>(
    body: &SymmetricPanels,
    system: &Mat<T>,
    potential: &Mat<T>,
    rhs: &Mat<T>,
) -> (Mat<T>, Mat<T>)
where
    T: faer::traits::ComplexField
        + Copy
        + std::ops::AddAssign
        + std::ops::SubAssign
        + std::ops::Mul<f64, Output = T>,
{
    let n = body.len();
    let characters = body.symmetry.characters();
    let order = characters.len();
    let columns = rhs.ncols();
    let mut phi = Mat::<T>::zeros(body.whole_len(), columns);
    let mut sigma = Mat::<T>::zeros(body.whole_len(), columns);
    for (c, chi) in characters.iter().enumerate() {
        let part = Mat::<T>::from_fn(n, columns, |i, col| {
            let mut sum = T::zero_impl();
            for (g, &sign) in chi.iter().enumerate() {
                let value = rhs[(body.whole_index(g, i), col)];
                if sign > 0.0 {
                    sum += value;
                } else {
                    sum -= value;
                }
            }
            sum * (1.0 / order as f64)
        });
        let sources = system
            .as_ref()
            .subrows(c * n, n)
            .partial_piv_lu()
            .solve(&part);
        let values = potential.as_ref().subrows(c * n, n) * &sources;
        for (g, &sign) in chi.iter().enumerate() {
            for i in 0..n {
                let row = body.whole_index(g, i);
                for col in 0..columns {
                    if sign > 0.0 {
                        phi[(row, col)] += values[(i, col)];
                        sigma[(row, col)] += sources[(i, col)];
                    } else {
                        phi[(row, col)] -= values[(i, col)];
                        sigma[(row, col)] -= sources[(i, col)];
                    }
                }
            }
        }
    }
    (sigma, phi)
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
