//! Hydrostatics of a mesh at a floating position: clipping at the waterplane,
//! volume and centre of buoyancy by the divergence theorem, waterplane moments
//! as surface integrals, and the waterplane area against further sinkage.

use super::topology::{Mesh, area_vector};
use crate::physics::PhysicsError;
use crate::physics::hydrostatics::waterplane::Waterplane;
use nalgebra::{Matrix3, Vector3};

/// Faces a parallel task integrates; the chunks' sums are added in order.
const CHUNK: usize = 4096;

/// R = R_y(θ) R_x(φ): BODY to earth-fixed axes at heading 0 (Fossen's zyx).
pub fn rotation(phi: f64, theta: f64) -> Matrix3<f64> {
    let (sp, cp) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cp, -sp, 0.0, sp, cp);
    let ry = Matrix3::new(ct, 0.0, st, 0.0, 1.0, 0.0, -st, 0.0, ct);
    ry * rx
}

/// A floating position: heave z (m, down), heel φ and trim θ (rad).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Position {
    pub z: f64,
    pub phi: f64,
    pub theta: f64,
}

/// How waterplane moments are integrated over each panel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quadrature {
    /// Exact for the planar panels (second moments too).
    Exact,
    /// One point a panel, its centroid, as WAMIT does.
    Centroid,
}

/// Hydrostatics at one floating position, in earth-fixed axes through the
/// point above or below CO (x forward, y starboard, z down, waterplane z = 0).
#[derive(Debug, Clone, PartialEq)]
pub struct MeshHydrostatics {
    /// ∇ = ∫x n_x dS, ∫y n_y dS, ∫z n_z dS (m³); their spread is a quality figure.
    pub volumes: [f64; 3],
    pub volume: f64,
    /// Centre of buoyancy (m).
    pub centre_of_buoyancy: Vector3<f64>,
    /// Wetted surface (m²).
    pub wetted_area: f64,
    /// The waterplane: area, CF, second moments about the CF.
    pub waterplane: Waterplane,
    /// Extents of the waterline: length and breadth (m), 0 when fully submerged.
    pub waterline_length: f64,
    pub waterline_breadth: f64,
    /// Deepest point (m below the waterplane).
    pub draft: f64,
}

impl MeshHydrostatics {
    /// (max − min)/mean of the three volume estimates.
    pub fn volume_spread(&self) -> f64 {
        let (lo, hi) = self
            .volumes
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
                (l.min(v), h.max(v))
            });
        (hi - lo) / self.volume.abs().max(1e-300)
    }
}

/// Clips a polygon to z ≥ 0 (the water side), exactly: a vertex on the plane is
/// kept, an edge crossing it is cut where it crosses.
fn clip_below_water(points: &[Vector3<f64>], out: &mut Vec<Vector3<f64>>) {
    out.clear();
    let n = points.len();
    for i in 0..n {
        let a = points[i];
        let b = points[if i + 1 == n { 0 } else { i + 1 }];
        let (a_in, b_in) = (a.z >= 0.0, b.z >= 0.0);
        if a_in {
            out.push(a);
        }
        if a_in != b_in && a.z != 0.0 && b.z != 0.0 {
            let t = a.z / (a.z - b.z);
            let mut p = a + (b - a) * t;
            p.z = 0.0;
            out.push(p);
        }
    }
}

/// ∫_T f dS for the quadratic monomials over a triangle: returns the integrals of
/// x, y, z, x², y², z², xy (exact) given its area A: ∫x² = A/6 Σ_{i≤j} x_i x_j.
pub(super) fn triangle_moments(p: [Vector3<f64>; 3], area: f64) -> [f64; 7] {
    let lin = |k: usize| area * (p[0][k] + p[1][k] + p[2][k]) / 3.0;
    let quad = |k: usize, l: usize| {
        // Σ_i Σ_j a_i b_j + Σ_i a_i b_i, the exact quadratic rule over a triangle.
        let (sum_k, sum_l): (f64, f64) =
            (p.iter().map(|q| q[k]).sum(), p.iter().map(|q| q[l]).sum());
        let diagonal: f64 = p.iter().map(|q| q[k] * q[l]).sum();
        area * (sum_k * sum_l + diagonal) / 12.0
    };
    [
        lin(0),
        lin(1),
        lin(2),
        quad(0, 0),
        quad(1, 1),
        quad(2, 2),
        quad(0, 1),
    ]
}

/// Whether every vertex of a polygon lies within `tolerance` of the plane
/// through its first vertex with the polygon's (Newell) normal.
pub(super) fn is_planar(points: &[Vector3<f64>], tolerance: f64) -> bool {
    let a = area_vector(points);
    let norm = a.norm();
    if norm == 0.0 {
        return true;
    }
    let n = a / norm;
    points
        .iter()
        .all(|p| (p - points[0]).dot(&n).abs() <= tolerance)
}

/// The running surface integrals over the wetted panels.
struct PanelSums {
    /// ∫x n_x, ∫y n_y, ∫z n_z.
    volumes: [f64; 3],
    /// ∫x² n_x / 2, ∫y² n_y / 2, ∫z² n_z / 2 (first moments of volume).
    moments: [f64; 3],
    wetted: f64,
    /// ∫ f n_z dS for f = 1, x, y, x², y², xy.
    waterplane: [f64; 6],
    x_range: (f64, f64),
    y_range: (f64, f64),
    deepest: f64,
}

impl PanelSums {
    fn new() -> Self {
        PanelSums {
            volumes: [0.0; 3],
            moments: [0.0; 3],
            wetted: 0.0,
            waterplane: [0.0; 6],
            x_range: (f64::INFINITY, f64::NEG_INFINITY),
            y_range: (f64::INFINITY, f64::NEG_INFINITY),
            deepest: 0.0,
        }
    }

    /// Adds another chunk's sums.
    fn merge(&mut self, other: &PanelSums) {
        for q in 0..3 {
            self.volumes[q] += other.volumes[q];
            self.moments[q] += other.moments[q];
        }
        for q in 0..6 {
            self.waterplane[q] += other.waterplane[q];
        }
        self.wetted += other.wetted;
        self.x_range = (
            self.x_range.0.min(other.x_range.0),
            self.x_range.1.max(other.x_range.1),
        );
        self.y_range = (
            self.y_range.0.min(other.y_range.0),
            self.y_range.1.max(other.y_range.1),
        );
        self.deepest = self.deepest.max(other.deepest);
    }

    /// Adds the wetted part of one planar panel (earth axes).
    fn add_panel(
        &mut self,
        points: &[Vector3<f64>],
        clipped: &mut Vec<Vector3<f64>>,
        quadrature: Quadrature,
        size: f64,
    ) {
        // A panel wholly under water is its own wetted part.
        let clipped: &[Vector3<f64>] = if points.iter().all(|p| p.z > 0.0) {
            points
        } else {
            clip_below_water(points, clipped);
            clipped
        };
        if clipped.len() < 3 {
            return;
        }
        for p in clipped {
            self.deepest = self.deepest.max(p.z);
            if p.z.abs() <= 1e-9 * size {
                self.x_range = (self.x_range.0.min(p.x), self.x_range.1.max(p.x));
                self.y_range = (self.y_range.0.min(p.y), self.y_range.1.max(p.y));
            }
        }
        let face_area = area_vector(clipped);
        let a = face_area.norm();
        if a == 0.0 {
            return;
        }
        let n = face_area / a;
        self.wetted += a;
        // Fan triangulation; each triangle's moments weighted by the face normal.
        let mut m = [0.0f64; 7];
        for k in 1..clipped.len() - 1 {
            let tri = [clipped[0], clipped[k], clipped[k + 1]];
            let ta = area_vector(&tri).dot(&n);
            let tm = triangle_moments(tri, ta);
            for q in 0..7 {
                m[q] += tm[q];
            }
        }
        let centroid_area = Vector3::new(m[0], m[1], m[2]);
        self.volumes[0] += n.x * m[0];
        self.volumes[1] += n.y * m[1];
        self.volumes[2] += n.z * m[2];
        self.moments[0] += n.x * m[3] / 2.0;
        self.moments[1] += n.y * m[4] / 2.0;
        self.moments[2] += n.z * m[5] / 2.0;
        let nz = n.z;
        let wp = &mut self.waterplane;
        match quadrature {
            Quadrature::Exact => {
                wp[0] += nz * a;
                wp[1] += nz * m[0];
                wp[2] += nz * m[1];
                wp[3] += nz * m[3];
                wp[4] += nz * m[4];
                wp[5] += nz * m[6];
            }
            Quadrature::Centroid => {
                let c = centroid_area / a;
                wp[0] += nz * a;
                wp[1] += nz * a * c.x;
                wp[2] += nz * a * c.y;
                wp[3] += nz * a * c.x * c.x;
                wp[4] += nz * a * c.y * c.y;
                wp[5] += nz * a * c.x * c.y;
            }
        }
    }
}

/// The mesh's vertices at a floating position, in earth axes.
fn earth_vertices(mesh: &Mesh, position: &Position) -> Vec<Vector3<f64>> {
    let r = rotation(position.phi, position.theta);
    let offset = Vector3::new(0.0, 0.0, position.z);
    super::map_vertices(&mesh.vertices, |v| r * v + offset)
}

/// Folds each fixed chunk of [`CHUNK`] faces into its own state, in parallel;
/// `add` gets each face's points (earth axes, in order) and a scratch buffer.
/// The states come back in chunk order, so sums over them do not depend on
/// the number of threads.
fn fold_face_chunks<T: Send>(
    mesh: &Mesh,
    earth: &[Vector3<f64>],
    init: impl Fn() -> T + Sync,
    add: impl Fn(&mut T, &[Vector3<f64>], &mut Vec<Vector3<f64>>) + Sync,
) -> Vec<T> {
    super::map_chunks(mesh.face_count().div_ceil(CHUNK), |c| {
        let mut state = init();
        let mut pts: Vec<Vector3<f64>> = Vec::with_capacity(8);
        let mut scratch: Vec<Vector3<f64>> = Vec::with_capacity(10);
        for k in c * CHUNK..((c + 1) * CHUNK).min(mesh.face_count()) {
            pts.clear();
            pts.extend(mesh.face(k).iter().map(|&i| earth[i as usize]));
            add(&mut state, &pts, &mut scratch);
        }
        state
    })
}

impl Mesh {
    /// The depth of the mesh's deepest point below the water at a position
    /// (earth z of its deepest vertex), 0 if it is all above.
    pub fn depth_below_water(&self, position: &Position) -> f64 {
        let r = rotation(position.phi, position.theta);
        let depth = |v: &Vector3<f64>| (r * v).z + position.z;
        if self.vertices.len() < super::PARALLEL_VERTICES {
            self.vertices.iter().map(depth).fold(0.0, f64::max)
        } else {
            use rayon::prelude::*;
            self.vertices.par_iter().map(depth).reduce(|| 0.0, f64::max)
        }
    }
}

/// Hydrostatics of the mesh at a floating position (see the module doc).
/// Volume and centre of buoyancy come from the divergence theorem on the wetted
/// panels (the waterplane lid adds nothing to ∫x n_x, ∫y n_y or ∫z n_z), and the
/// waterplane integrals ∬f dA = ∫_wet f n_z dS for f = 1, x, y, x², y², xy.
/// Refuses a position that puts an open edge of the mesh under water.
pub fn hydrostatics(
    mesh: &Mesh,
    position: &Position,
    quadrature: Quadrature,
) -> Result<MeshHydrostatics, PhysicsError> {
    hydrostatics_and_areas(mesh, position, quadrature, &[]).map(|(h, _)| h)
}

/// [`hydrostatics`] and [`waterplane_areas`] at `sinkages` in one pass over the
/// faces (the same numbers as the two apart).
pub fn hydrostatics_and_areas(
    mesh: &Mesh,
    position: &Position,
    quadrature: Quadrature,
    sinkages: &[f64],
) -> Result<(MeshHydrostatics, Vec<Option<f64>>), PhysicsError> {
    let earth = earth_vertices(mesh, position);
    let size = mesh.size().max(1e-12);
    if let Some(&deepest) = mesh
        .open_top_vertices()
        .iter()
        .max_by(|&&a, &&b| earth[a].z.total_cmp(&earth[b].z))
    {
        let depth = earth[deepest].z;
        if depth > 1e-6 * size {
            return Err(PhysicsError::NoSolution(format!(
                "the mesh is open at its top and this position puts that edge {depth:.4} m under water: the mesh has no hull there; give a closed mesh or a shallower position"
            )));
        }
    }
    let flat_tolerance = 1e-12 * size;
    let chunks = fold_face_chunks(
        mesh,
        &earth,
        || (PanelSums::new(), LevelAreas::new(sinkages)),
        |(sums, areas), pts, clipped| {
            areas.add_face(pts, flat_tolerance, clipped);
            // Faces wholly above the water contribute nothing.
            if pts.iter().all(|p| p.z < 0.0) {
                return;
            }
            // A non-planar panel is integrated exactly as the triangles of a fan
            // from its first vertex (each with its own normal), not flattened
            // onto its mean plane; WAMIT's one-point rule keeps the flat panel,
            // as WAMIT does.
            if quadrature == Quadrature::Exact && pts.len() > 3 && !is_planar(pts, flat_tolerance) {
                for k in 1..pts.len() - 1 {
                    let tri = [pts[0], pts[k], pts[k + 1]];
                    sums.add_panel(&tri, clipped, quadrature, size);
                }
            } else {
                sums.add_panel(pts, clipped, quadrature, size);
            }
        },
    );
    let (panel_sums, level_parts): (Vec<PanelSums>, Vec<LevelAreas>) = chunks.into_iter().unzip();
    let mut sums = PanelSums::new();
    for c in &panel_sums {
        sums.merge(c);
    }
    let areas = level_areas(&level_parts, sinkages, mesh, &earth);
    let PanelSums {
        volumes: [vx, vy, vz],
        moments: [mx, my, mz],
        wetted,
        waterplane: wp,
        x_range: (xmin, xmax),
        y_range: (ymin, ymax),
        deepest,
    } = sums;
    let volume = (vx + vy + vz) / 3.0;
    if volume.is_nan() || volume <= 1e-12 * size.powi(3) {
        return Err(PhysicsError::NoSolution(
            "no part of the hull is under water at this position (or its normals point inwards)"
                .into(),
        ));
    }
    // The lid's outward normal is −z, so ∬_WP f dA = −∫_lid f n_z dS = ∫_wet f n_z dS.
    let area = wp[0];
    let waterplane = if area > 1e-12 * size * size {
        Waterplane::from_moments_about_co(area, wp[1], wp[2], wp[3], wp[4], wp[5])
    } else {
        // Fully submerged or clear of the water: no waterplane.
        Waterplane::none()
    };
    let has_waterline = xmax >= xmin;
    let h = MeshHydrostatics {
        volumes: [vx, vy, vz],
        volume,
        centre_of_buoyancy: Vector3::new(mx / volume, my / volume, mz / volume),
        wetted_area: wetted,
        waterplane,
        waterline_length: if has_waterline { xmax - xmin } else { 0.0 },
        waterline_breadth: if has_waterline { ymax - ymin } else { 0.0 },
        draft: deepest,
    };
    Ok((h, areas))
}

/// The projected areas of the faces under each of several levels, and whether
/// any face reaches each: one chunk's part of [`waterplane_areas`].
struct LevelAreas<'a> {
    sinkages: &'a [f64],
    deepest_sinkage: f64,
    area: Vec<f64>,
    wet: Vec<bool>,
    shifted: Vec<Vector3<f64>>,
}

impl<'a> LevelAreas<'a> {
    fn new(sinkages: &'a [f64]) -> Self {
        LevelAreas {
            sinkages,
            deepest_sinkage: sinkages.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            area: vec![0.0; sinkages.len()],
            wet: vec![false; sinkages.len()],
            shifted: Vec::new(),
        }
    }

    /// Adds a face (earth axes) at every level: wholly under a level, its
    /// projected (shoelace) area; wholly above, nothing; crossed, its clipped
    /// part's (a non-planar face as its fan triangles, as in [`hydrostatics`]).
    fn add_face(
        &mut self,
        pts: &[Vector3<f64>],
        flat_tolerance: f64,
        clipped: &mut Vec<Vector3<f64>>,
    ) {
        if self.sinkages.is_empty() {
            return;
        }
        let (lo, hi) = pts
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
                (l.min(p.z), h.max(p.z))
            });
        // Dry at every level: the common case.
        if hi + self.deepest_sinkage < 0.0 {
            return;
        }
        let projected = area_vector(pts).z;
        let mut split = None;
        for (level, &zeta) in self.sinkages.iter().enumerate() {
            if hi + zeta < 0.0 {
                continue;
            }
            self.wet[level] = true;
            if lo + zeta >= 0.0 {
                self.area[level] += projected;
                continue;
            }
            let split =
                *split.get_or_insert_with(|| pts.len() > 3 && !is_planar(pts, flat_tolerance));
            let shifted = &mut self.shifted;
            let mut clip_area = |poly: &[Vector3<f64>]| {
                shifted.clear();
                shifted.extend(poly.iter().map(|p| p + Vector3::new(0.0, 0.0, zeta)));
                clip_below_water(shifted, clipped);
                if clipped.len() >= 3 {
                    area_vector(clipped).z
                } else {
                    0.0
                }
            };
            if split {
                for t in 1..pts.len() - 1 {
                    self.area[level] += clip_area(&[pts[0], pts[t], pts[t + 1]]);
                }
            } else {
                self.area[level] += clip_area(pts);
            }
        }
    }
}

/// Each level's area from the chunks' parts, summed in order; `None` where the
/// level leaves the hull dry or puts an open top under water.
fn level_areas(
    chunks: &[LevelAreas],
    sinkages: &[f64],
    mesh: &Mesh,
    earth: &[Vector3<f64>],
) -> Vec<Option<f64>> {
    let size = mesh.size().max(1e-12);
    let top_depth = mesh
        .open_top_vertices()
        .iter()
        .map(|&i| earth[i].z)
        .fold(f64::NEG_INFINITY, f64::max);
    (0..sinkages.len())
        .map(|level| {
            let wet = chunks.iter().any(|c| c.wet[level]);
            let submerged_top = top_depth + sinkages[level] > 1e-6 * size;
            let area: f64 = chunks.iter().map(|c| c.area[level]).sum();
            // As in `hydrostatics`: an area at round-off level is no waterplane.
            let area = if area.abs() > 1e-12 * size * size {
                area
            } else {
                0.0
            };
            (wet && !submerged_top).then_some(area)
        })
        .collect()
}

/// The waterplane area A_wp(ζ) = ∬ dA of the cut at each further sinkage ζ
/// from a position (reference §3's A_wp(ζ)), in one pass over the faces: a
/// face wholly under a level adds its projected (shoelace) area, one wholly
/// above adds nothing, and only the faces a level crosses are clipped (a
/// non-planar one as its fan triangles, as in [`hydrostatics`]). `None` where
/// the level leaves the hull dry or puts an open top under water.
pub fn waterplane_areas(mesh: &Mesh, position: &Position, sinkages: &[f64]) -> Vec<Option<f64>> {
    let earth = earth_vertices(mesh, position);
    let flat_tolerance = 1e-12 * mesh.size().max(1e-12);
    let chunks = fold_face_chunks(
        mesh,
        &earth,
        || LevelAreas::new(sinkages),
        |areas, pts, clipped| areas.add_face(pts, flat_tolerance, clipped),
    );
    level_areas(&chunks, sinkages, mesh, &earth)
}
