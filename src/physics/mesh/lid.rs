//! Hydrostatics of a closed hull by its body-fixed surface integrals and the
//! lid: the volume under the water is bounded by the wetted faces and the
//! waterplane "lid", and ∇ = ⅓∮ r·n dS, ∫x dV = ½∮ x² n_x dS (and likewise in y
//! and z) hold over that closed surface in any frame. In BODY axes a face wholly
//! under water adds the same amounts at every position, so they are computed
//! once; only the faces the water cuts are clipped, and the lid is integrated
//! from the waterline segments they leave (a fan of triangles from one point of
//! the plane, signed, so that several waterlines and holes come out right). The
//! numbers equal [`super::hydrostatics`]'s to round-off; the work per position
//! is a pass of additions plus the clipped faces, which is what makes GZ curves
//! over many heels fast.

use super::integrals::{
    MeshHydrostatics, Position, Quadrature, hydrostatics, is_planar, rotation, triangle_moments,
};
use super::topology::{Mesh, area_vector};
use crate::physics::PhysicsError;
use crate::physics::hydrostatics::waterplane::Waterplane;
use nalgebra::Vector3;

/// The mesh's faces as planar pieces (a non-planar face as its fan triangles,
/// as in the exact rule), each with its BODY-axes integrals.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PlanarPieces {
    offsets: Vec<u32>,
    indices: Vec<u32>,
    /// Unit outward normal.
    normal: Vec<Vector3<f64>>,
    area: Vec<f64>,
    /// ⅓ ∫ r·n dS.
    volume: Vec<f64>,
    /// ½ ∫ (x² n_x, y² n_y, z² n_z) dS.
    moment: Vec<[f64; 3]>,
}

/// ⅓∫r·n dS and ½∫(x² n_x, y² n_y, z² n_z) dS of a planar polygon with unit
/// normal n (fan triangles, each weighted by its area along n).
fn polygon_integrals(points: &[Vector3<f64>], n: &Vector3<f64>) -> (f64, f64, [f64; 3]) {
    let mut area = 0.0;
    let mut q = [0.0; 3];
    for k in 1..points.len() - 1 {
        let tri = [points[0], points[k], points[k + 1]];
        let ta = area_vector(&tri).dot(n);
        let m = triangle_moments(tri, ta);
        area += ta;
        for c in 0..3 {
            q[c] += m[3 + c];
        }
    }
    let volume = n.dot(&points[0]) * area / 3.0;
    (
        area,
        volume,
        [0.5 * n.x * q[0], 0.5 * n.y * q[1], 0.5 * n.z * q[2]],
    )
}

impl PlanarPieces {
    pub(super) fn of(mesh: &Mesh) -> PlanarPieces {
        let mut p = PlanarPieces {
            offsets: vec![0],
            ..Default::default()
        };
        let tolerance = 1e-12 * mesh.size().max(1e-12);
        let push = |p: &mut PlanarPieces, idx: &[u32]| {
            let pts: Vec<Vector3<f64>> = idx.iter().map(|&i| mesh.vertices[i as usize]).collect();
            let a = area_vector(&pts);
            let norm = a.norm();
            if norm == 0.0 {
                return;
            }
            let n = a / norm;
            let (area, volume, moment) = polygon_integrals(&pts, &n);
            p.indices.extend_from_slice(idx);
            p.offsets.push(p.indices.len() as u32);
            p.normal.push(n);
            p.area.push(area);
            p.volume.push(volume);
            p.moment.push(moment);
        };
        for f in mesh.faces() {
            let pts: Vec<Vector3<f64>> = f.iter().map(|&i| mesh.vertices[i as usize]).collect();
            if f.len() > 3 && !is_planar(&pts, tolerance) {
                for k in 1..f.len() - 1 {
                    push(&mut p, &[f[0], f[k], f[k + 1]]);
                }
            } else {
                push(&mut p, f);
            }
        }
        p
    }

    fn len(&self) -> usize {
        self.normal.len()
    }

    fn piece(&self, k: usize) -> &[u32] {
        &self.indices[self.offsets[k] as usize..self.offsets[k + 1] as usize]
    }
}

/// One chunk's sums.
#[derive(Default)]
struct Sums {
    volume: f64,
    moment: [f64; 3],
    wetted: f64,
    /// Waterline segments (BODY axes), in the wetted faces' order.
    segments: Vec<[Vector3<f64>; 2]>,
}

const CHUNK: usize = 4096;

/// The volume a closed mesh encloses: [`closed_hydrostatics`] with every
/// point under water (z is down: sunk by the mesh's size below its highest
/// point). The most any condition on this hull can displace is ρ times it.
pub fn enclosed_volume(mesh: &Mesh) -> Result<f64, PhysicsError> {
    let highest = mesh
        .vertices
        .iter()
        .map(|v| v.z)
        .fold(f64::INFINITY, f64::min);
    let submerged = Position {
        z: mesh.size() - highest,
        phi: 0.0,
        theta: 0.0,
    };
    Ok(closed_hydrostatics(mesh, &submerged)?.volume)
}

/// Hydrostatics of a closed mesh at a floating position (see the module doc);
/// a mesh with open edges is handed to [`hydrostatics`], which refuses the
/// positions that would flood its open top. The three volume estimates are the
/// one volume here.
pub fn closed_hydrostatics(
    mesh: &Mesh,
    position: &Position,
) -> Result<MeshHydrostatics, PhysicsError> {
    if !mesh.is_closed() {
        return hydrostatics(mesh, position, Quadrature::Exact);
    }
    let pieces = mesh.derived(PlanarPieces::of);
    let r = rotation(position.phi, position.theta);
    let (r1, r2, r3) = (
        r.row(0).transpose(),
        r.row(1).transpose(),
        r.row(2).transpose(),
    );
    let t = position.z;
    let depth: Vec<f64> = super::map_vertices(&mesh.vertices, |v| r3.dot(v) + t);
    let size = mesh.size().max(1e-12);
    let chunks: Vec<Sums> = super::map_chunks(pieces.len().div_ceil(CHUNK), |c| {
        wet_sums(
            mesh,
            pieces,
            &depth,
            c * CHUNK..((c + 1) * CHUNK).min(pieces.len()),
        )
    });
    let mut volume = 0.0;
    let mut moment = [0.0; 3];
    let mut wetted = 0.0;
    for s in &chunks {
        volume += s.volume;
        for (total, m) in moment.iter_mut().zip(s.moment) {
            *total += m;
        }
        wetted += s.wetted;
    }
    let lid = LidSums::of(
        chunks.iter().flat_map(|s| s.segments.iter()),
        [r1, r2, r3],
        t,
    );
    volume += lid.volume;
    for (total, m) in moment.iter_mut().zip(lid.moment) {
        *total += m;
    }
    if volume.is_nan() || volume <= 1e-12 * size.powi(3) {
        return Err(PhysicsError::NoSolution(
            "no part of the hull is under water at this position (or its normals point inwards)"
                .into(),
        ));
    }
    let centre_body = Vector3::new(moment[0], moment[1], moment[2]) / volume;
    let wp = lid.waterplane;
    let waterplane = if wp[0] > 1e-12 * size * size {
        Waterplane::from_moments_about_co(wp[0], wp[1], wp[2], wp[3], wp[4], wp[5])
    } else {
        Waterplane::none()
    };
    let (xr, yr) = (lid.x_range, lid.y_range);
    let has_waterline = xr.1 >= xr.0;
    Ok(MeshHydrostatics {
        volumes: [volume; 3],
        volume,
        centre_of_buoyancy: r * centre_body + Vector3::new(0.0, 0.0, t),
        wetted_area: wetted,
        waterplane,
        waterline_length: if has_waterline { xr.1 - xr.0 } else { 0.0 },
        waterline_breadth: if has_waterline { yr.1 - yr.0 } else { 0.0 },
        draft: depth.iter().copied().fold(0.0, f64::max),
    })
}

/// The sums of the pieces `range` under the water at vertex depths `depth`:
/// a piece wholly wet adds its precomputed integrals, a piece the water cuts
/// is clipped to its wet side, and the clipped edges on the plane are kept
/// as waterline segments for the lid.
fn wet_sums(
    mesh: &Mesh,
    pieces: &PlanarPieces,
    depth: &[f64],
    range: std::ops::Range<usize>,
) -> Sums {
    let mut s = Sums::default();
    let mut clipped: Vec<(Vector3<f64>, bool)> = Vec::with_capacity(10);
    let mut pts: Vec<Vector3<f64>> = Vec::with_capacity(10);
    for k in range {
        let idx = pieces.piece(k);
        let (lo, hi) = idx
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &i| {
                let d = depth[i as usize];
                (l.min(d), h.max(d))
            });
        if lo > 0.0 {
            s.volume += pieces.volume[k];
            for q in 0..3 {
                s.moment[q] += pieces.moment[k][q];
            }
            s.wetted += pieces.area[k];
            continue;
        }
        // Dry, or lying in the water plane itself (part of the lid).
        if hi < 0.0 || (lo == 0.0 && hi == 0.0) {
            continue;
        }
        // Clip to the wet side, marking the points on the plane.
        clipped.clear();
        let n = idx.len();
        for i in 0..n {
            let (a, b) = (
                idx[i] as usize,
                idx[if i + 1 == n { 0 } else { i + 1 }] as usize,
            );
            let (da, db) = (depth[a], depth[b]);
            if da >= 0.0 {
                clipped.push((mesh.vertices[a], da == 0.0));
            }
            if (da >= 0.0) != (db >= 0.0) && da != 0.0 && db != 0.0 {
                let u = da / (da - db);
                let p = mesh.vertices[a] + (mesh.vertices[b] - mesh.vertices[a]) * u;
                clipped.push((p, true));
            }
        }
        if clipped.len() < 3 {
            continue;
        }
        pts.clear();
        pts.extend(clipped.iter().map(|c| c.0));
        let (area, volume, moment) = polygon_integrals(&pts, &pieces.normal[k]);
        s.volume += volume;
        for (total, m) in s.moment.iter_mut().zip(moment) {
            *total += m;
        }
        s.wetted += area;
        let m = clipped.len();
        for i in 0..m {
            let j = if i + 1 == m { 0 } else { i + 1 };
            if clipped[i].1 && clipped[j].1 {
                s.segments.push([clipped[i].0, clipped[j].0]);
            }
        }
    }
    s
}

/// The lid's share of the closed-surface integrals and the waterplane's
/// moments, from the waterline segments.
struct LidSums {
    /// ⅓∫r·n dS over the lid.
    volume: f64,
    /// ½∫(x² n_x, y² n_y, z² n_z) dS over the lid.
    moment: [f64; 3],
    /// Area and first and second moments about CO in the plane's axes, as
    /// [`Waterplane::from_moments_about_co`] takes them.
    waterplane: [f64; 6],
    x_range: (f64, f64),
    y_range: (f64, f64),
}

impl LidSums {
    /// The lid: outward normal up (−r3 in BODY axes), traversed against the
    /// wetted faces' waterline edges; a fan from O, the plane's point nearest
    /// CO. `rows` are the rotation's rows, `t` the heave.
    fn of<'a>(
        segments: impl Iterator<Item = &'a [Vector3<f64>; 2]>,
        rows: [Vector3<f64>; 3],
        t: f64,
    ) -> LidSums {
        let [r1, r2, r3] = rows;
        let lid_normal = -r3;
        let origin = -t * r3;
        let earth = |p: &Vector3<f64>| Vector3::new(r1.dot(p), r2.dot(p), 0.0);
        let origin_e = earth(&origin);
        let mut lid_q = [0.0; 3];
        let mut wp = [0.0; 6];
        let (mut xr, mut yr) = (
            (f64::INFINITY, f64::NEG_INFINITY),
            (f64::INFINITY, f64::NEG_INFINITY),
        );
        for [p, q] in segments {
            let s = 0.5 * (q - origin).cross(&(p - origin)).dot(&lid_normal);
            let m = triangle_moments([origin, *q, *p], s);
            for c in 0..3 {
                lid_q[c] += m[3 + c];
            }
            let (pe, qe) = (earth(p), earth(q));
            let me = triangle_moments([origin_e, qe, pe], s);
            wp[0] += s;
            wp[1] += me[0];
            wp[2] += me[1];
            wp[3] += me[3];
            wp[4] += me[4];
            wp[5] += me[6];
            for e in [pe, qe] {
                xr = (xr.0.min(e.x), xr.1.max(e.x));
                yr = (yr.0.min(e.y), yr.1.max(e.y));
            }
        }
        LidSums {
            volume: lid_normal.dot(&origin) * wp[0] / 3.0,
            moment: [0, 1, 2].map(|c| 0.5 * lid_normal[c] * lid_q[c]),
            waterplane: wp,
            x_range: xr,
            y_range: yr,
        }
    }
}
