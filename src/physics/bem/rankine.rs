//! The Rankine part of the Green function, 1/r, integrated exactly over a flat
//! polygonal panel of constant source strength (Hess & Smith 1964, "Calculation
//! of non-lifting potential flow about arbitrary three-dimensional bodies",
//! Douglas Aircraft Report E.S. 40622; Newman 1986, "Distributions of sources
//! and normal dipoles over a quadrilateral panel", J. Eng. Math. 20, 113–126),
//! with its one-point (centroid) form far from the panel.
//!
//! For a field point P at signed height h above the panel's plane (along its
//! normal n) and each edge i from a to b (length l_i, outward in-plane normal
//! u_i, P's projection at distance s_i inside it):
//!
//! - the source potential S = ∫ 1/r dS = Σ s_i L_i − h D, with
//!   L_i = ln((r_a + r_b + l_i)/(r_a + r_b − l_i)) = ∫_edge 1/r dl;
//! - the normal-dipole potential D = ∫ ∂/∂n_Q (1/r) dS = ∫ h/r³ dS, the solid
//!   angle the panel subtends at P, signed as h (±2π on the panel itself), here
//!   by Van Oosterom & Strackee's formula (1983, IEEE Trans. Biomed. Eng. 30)
//!   over the panel's fan triangles;
//! - the gradient ∇_P S = −Σ u_i L_i − D n (the in-plane part by the
//!   divergence theorem over the panel, the normal part from ∂S/∂h = −D).
//!
//! ```
//! use hydro::physics::bem::rankine::Panel;
//! use hydro::physics::Vector3;
//!
//! // A unit square seen from its centre, 1e-9 above it: D → 2π.
//! let square = Panel::new(&[
//!     Vector3::new(0.0, 0.0, 0.0),
//!     Vector3::new(1.0, 0.0, 0.0),
//!     Vector3::new(1.0, 1.0, 0.0),
//!     Vector3::new(0.0, 1.0, 0.0),
//! ])
//! .unwrap();
//! let above = Vector3::new(0.5, 0.5, 1e-9);
//! let i = square.influence(&above);
//! assert!((i.dipole - 2.0 * std::f64::consts::PI).abs() < 1e-6);
//! // S at the centre of a unit square: 4 ln(1 + √2) = 3.5255.
//! assert!((i.source - 4.0 * (1.0 + 2f64.sqrt()).ln()).abs() < 1e-6);
//! ```

use crate::physics::mesh::triangle_solid_angle;
use nalgebra::Vector3;

/// Beyond this many panel diameters from the centroid, the one-point form
/// (A/r, A h/r³, −A (P−c)/r³) is used: its relative error is of order
/// (diameter/r)², below 3e-3 there.
pub const FAR_DIAMETERS: f64 = 6.0;

/// A flat panel: its vertices (in order about its normal), unit normal,
/// area, centroid and diameter.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    pub vertices: Vec<Vector3<f64>>,
    pub normal: Vector3<f64>,
    pub area: f64,
    pub centroid: Vector3<f64>,
    /// The largest distance from the centroid to a vertex, twice.
    pub diameter: f64,
}

/// The integrals of 1/r over a panel at a field point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Influence {
    /// S = ∫ 1/r dS.
    pub source: f64,
    /// D = ∫ ∂/∂n_Q (1/r) dS (the signed solid angle).
    pub dipole: f64,
    /// ∇_P S.
    pub gradient: Vector3<f64>,
}

impl Panel {
    /// A panel from its vertices (three or more, in order); `None` for a
    /// degenerate one (no area). A polygon that is not flat is taken in the
    /// plane of its mean normal, its vertices projected onto it.
    pub fn new(points: &[Vector3<f64>]) -> Option<Panel> {
        if points.len() < 3 {
            return None;
        }
        // Newell's area vector: exact for a flat polygon, the mean normal
        // of a warped one.
        let mut area_vector = Vector3::zeros();
        for k in 0..points.len() {
            let (a, b) = (points[k], points[(k + 1) % points.len()]);
            area_vector += a.cross(&b);
        }
        let area = 0.5 * area_vector.norm();
        let scale = points
            .iter()
            .map(|p| (p - points[0]).norm())
            .fold(0.0, f64::max);
        // NaN fails this too: a vertex that is not finite is no panel.
        if !area.is_finite() || !scale.is_finite() || area <= 1e-12 * scale * scale {
            return None;
        }
        let normal = area_vector / (2.0 * area);
        let mean = points.iter().sum::<Vector3<f64>>() / points.len() as f64;
        let vertices: Vec<Vector3<f64>> = points
            .iter()
            .map(|p| p - normal * (p - mean).dot(&normal))
            .collect();
        // The area centroid: fan triangles weighted by their areas.
        let mut centroid = Vector3::zeros();
        for k in 1..vertices.len() - 1 {
            let (a, b, c) = (vertices[0], vertices[k], vertices[k + 1]);
            let w = 0.5 * (b - a).cross(&(c - a)).dot(&normal);
            centroid += w * (a + b + c) / 3.0;
        }
        centroid /= area;
        let diameter = 2.0
            * vertices
                .iter()
                .map(|v| (v - centroid).norm())
                .fold(0.0, f64::max);
        Some(Panel {
            vertices,
            normal,
            area,
            centroid,
            diameter,
        })
    }

    /// S, D and ∇S at `p`: exact near the panel, by the centroid far away
    /// (beyond [`FAR_DIAMETERS`] diameters).
    pub fn influence(&self, p: &Vector3<f64>) -> Influence {
        let d = p - self.centroid;
        let r = d.norm();
        if r > FAR_DIAMETERS * self.diameter {
            let r3 = r * r * r;
            return Influence {
                source: self.area / r,
                dipole: self.area * d.dot(&self.normal) / r3,
                gradient: -self.area * d / r3,
            };
        }
        self.exact(p)
    }

    /// The exact integrals (Hess & Smith; Newman 1986).
    pub fn exact(&self, p: &Vector3<f64>) -> Influence {
        let n = self.normal;
        let h = (p - self.vertices[0]).dot(&n);
        let m = self.vertices.len();
        let dipole = self.solid_angle(p);
        let (mut source, mut gradient) = (0.0, Vector3::zeros());
        for k in 0..m {
            let (a, b) = (self.vertices[k], self.vertices[(k + 1) % m]);
            let edge = b - a;
            let l = edge.norm();
            if l == 0.0 {
                continue;
            }
            let u = edge.cross(&n) / l;
            let (ra, rb) = ((p - a).norm(), (p - b).norm());
            let s = (a - p).dot(&u);
            // ∫_edge 1/r dl; on the edge's own line, outside the segment,
            // the form below is still finite; on the segment it is not,
            // and s = 0 there, so the term is left out.
            let gap = ra + rb - l;
            if gap <= 1e-14 * l {
                continue;
            }
            let log = ((ra + rb + l) / gap).ln();
            source += s * log;
            gradient -= u * log;
        }
        source -= h * dipole;
        gradient -= n * dipole;
        Influence {
            source,
            dipole,
            gradient,
        }
    }

    /// The solid angle the panel subtends at `p`, signed as the height of
    /// `p` along the normal: Van Oosterom & Strackee's tan(Ω/2) over the fan
    /// triangles. Zero on the panel's own plane (the principal value).
    pub fn solid_angle(&self, p: &Vector3<f64>) -> f64 {
        // In the plane: 0 outside the panel and, on it, the principal value
        // (the formula below jumps there between ±2π).
        if (p - self.vertices[0]).dot(&self.normal).abs() <= 1e-12 * self.diameter {
            return 0.0;
        }
        let r0 = self.vertices[0] - p;
        // The vertices run clockwise seen from the side the normal points
        // to: the triangles' signed angles are negative there.
        -(1..self.vertices.len() - 1)
            .map(|k| {
                triangle_solid_angle(&r0, &(self.vertices[k] - p), &(self.vertices[k + 1] - p))
            })
            .sum::<f64>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ∫∫ f over the panel by Gauss–Legendre on a fine grid of each fan
    /// triangle (a second method: no formula of the panel's).
    fn quadrature(panel: &Panel, f: impl Fn(&Vector3<f64>) -> f64) -> f64 {
        let n = 200;
        let mut total = 0.0;
        let v = &panel.vertices;
        for k in 1..v.len() - 1 {
            let (a, b, c) = (v[0], v[k], v[k + 1]);
            let area = 0.5 * (b - a).cross(&(c - a)).norm();
            // Midpoints of n² sub-triangles of a uniform split.
            let mut sum = 0.0;
            for i in 0..n {
                for j in 0..n - i {
                    let (fi, fj) = (i as f64, j as f64);
                    let up = (fi + 1.0 / 3.0, fj + 1.0 / 3.0);
                    let p = a + (b - a) * (up.0 / n as f64) + (c - a) * (up.1 / n as f64);
                    sum += f(&p);
                    if i + j + 1 < n {
                        let down = (fi + 2.0 / 3.0, fj + 2.0 / 3.0);
                        let p = a + (b - a) * (down.0 / n as f64) + (c - a) * (down.1 / n as f64);
                        sum += f(&p);
                    }
                }
            }
            total += sum * area / (n * n) as f64;
        }
        total
    }

    fn quad() -> Panel {
        Panel::new(&[
            Vector3::new(0.0, 0.0, 0.1),
            Vector3::new(2.0, 0.2, 0.1),
            Vector3::new(1.7, 1.5, 0.1),
            Vector3::new(-0.3, 1.1, 0.1),
        ])
        .unwrap()
    }

    #[test]
    fn the_exact_integrals_equal_a_quadrature_of_their_integrands() {
        let panel = quad();
        for p in [
            Vector3::new(0.8, 0.6, 0.9),
            Vector3::new(3.0, -1.0, -0.5),
            Vector3::new(0.5, 0.5, 0.35),
            Vector3::new(-1.0, 2.5, 0.1 + 1e-3),
        ] {
            let i = panel.exact(&p);
            let s = quadrature(&panel, |q| 1.0 / (p - q).norm());
            let h = (p - panel.centroid).dot(&panel.normal);
            let d = quadrature(&panel, |q| h / (p - q).norm().powi(3));
            let g = Vector3::from_fn(|c, _| {
                quadrature(&panel, |q| -(p - q)[c] / (p - q).norm().powi(3))
            });
            assert!(
                (i.source - s).abs() < 1e-4 * s,
                "{p:?}: S {} vs {s}",
                i.source
            );
            assert!(
                (i.dipole - d).abs() < 1e-4 * d.abs().max(1e-3),
                "{p:?}: D {} vs {d}",
                i.dipole
            );
            assert!(
                (i.gradient - g).norm() < 1e-4 * g.norm().max(1e-3),
                "{p:?}: ∇S {:?} vs {g:?}",
                i.gradient
            );
        }
    }

    #[test]
    fn the_far_form_joins_the_exact_one() {
        // At the switch, 3e-3 of the exact values; twice as far, a quarter
        // of that: the one-point form's error falls as (diameter/r)².
        let panel = quad();
        let error = |diameters: f64| {
            let direction = Vector3::new(0.3, 0.4, 1.0).normalize();
            let p = panel.centroid + direction * (diameters * panel.diameter * 1.0001);
            let far = Influence {
                source: panel.area / (p - panel.centroid).norm(),
                dipole: 0.0,
                gradient: -panel.area * (p - panel.centroid) / (p - panel.centroid).norm().powi(3),
            };
            let exact = panel.exact(&p);
            if diameters >= FAR_DIAMETERS {
                assert_eq!(panel.influence(&p).source, far.source);
            }
            (
                (far.source - exact.source).abs() / exact.source,
                (far.gradient - exact.gradient).norm() / exact.gradient.norm(),
            )
        };
        let (near, twice) = (error(FAR_DIAMETERS), error(2.0 * FAR_DIAMETERS));
        assert!(near.0 < 3e-3 && near.1 < 3e-3, "{near:?}");
        assert!(
            twice.0 < 0.3 * near.0 && twice.1 < 0.3 * near.1,
            "{near:?} {twice:?}"
        );
    }

    #[test]
    fn the_solid_angle_is_two_pi_on_either_face_and_zero_in_its_plane() {
        let panel = quad();
        let c = panel.centroid;
        let tau = 2.0 * std::f64::consts::PI;
        assert!((panel.solid_angle(&(c + 1e-10 * panel.normal)) - tau).abs() < 1e-6);
        assert!((panel.solid_angle(&(c - 1e-10 * panel.normal)) + tau).abs() < 1e-6);
        assert!(panel.solid_angle(&c).abs() < 1e-12);
        // A closed cube seen from inside: its six faces (outward normals)
        // subtend −4π.
        let cube = crate::physics::mesh::Mesh::cuboid(
            Vector3::new(-1.0, -1.0, -1.0),
            Vector3::new(1.0, 2.0, 3.0),
        );
        let inside = Vector3::new(0.2, 0.3, 0.4);
        let total: f64 = cube
            .faces()
            .map(|f| {
                let points: Vec<Vector3<f64>> =
                    f.iter().map(|&i| cube.vertices[i as usize]).collect();
                Panel::new(&points).unwrap().solid_angle(&inside)
            })
            .sum();
        assert!((total + 2.0 * tau).abs() < 1e-9, "{total}");
    }

    #[test]
    fn a_degenerate_panel_is_refused() {
        let p = Vector3::new(1.0, 2.0, 3.0);
        assert!(Panel::new(&[p, p, p]).is_none());
        assert!(Panel::new(&[p, p + Vector3::x(), p + 2.0 * Vector3::x()]).is_none());
        assert!(Panel::new(&[p, p + Vector3::x()]).is_none());
        let nan = Vector3::new(f64::NAN, 0.0, 0.0);
        assert!(Panel::new(&[p, p + Vector3::x(), nan]).is_none());
    }
}
