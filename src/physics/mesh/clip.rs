//! A closed mesh cut by planes and capped: the solid's part on one side of
//! a plane, or inside a convex region (the intersection of half-spaces),
//! as a closed mesh again. A compartment or a tank is its shape intersected
//! with the closed hull: the hull cut by each of the shape's face planes
//! (a convex shape's).
//!
//! Each face is cut exactly (Sutherland–Hodgman), the point where an edge
//! crosses the plane made once for both faces that share the edge, so the
//! pieces kept still share their edges. What is left open is the cut: a set
//! of edges on the plane whose ends each begin as many edges as they end.
//! The cap is the fan of triangles from one point of the plane to each of
//! those edges, turned the other way. As a surface to integrate over (the
//! volume, its centroid, a waterplane's moments) the fan is the cut's
//! region exactly, whatever its shape: a part of it outside the region
//! is covered twice, once each way, and cancels. A non-planar face is cut
//! as the triangles of a fan from its first vertex, as the hydrostatics
//! integrate it.
//!
//! A 2 m cube cut at x = 0.5 m keeps 1.5 of its 2 m along x:
//!
//! ```
//! use hydro::physics::mesh::{HalfSpace, Mesh, clip_closed, enclosed_volume};
//! use hydro::physics::Vector3;
//!
//! let cube = Mesh::cuboid(Vector3::new(-1.0, -1.0, -1.0), Vector3::new(1.0, 1.0, 1.0));
//! let kept = clip_closed(&cube, &HalfSpace { normal: Vector3::x(), offset: 0.5 })
//!     .unwrap()
//!     .unwrap();
//! assert!(kept.is_closed());
//! assert!((enclosed_volume(&kept).unwrap() - 1.5 * 2.0 * 2.0).abs() < 1e-12);
//! ```

use super::integrals::is_planar;
use super::topology::Mesh;
use crate::physics::PhysicsError;
use nalgebra::Vector3;
use std::collections::HashMap;

/// The half-space n·x ≤ d (BODY axes; n need not be of unit length).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfSpace {
    pub normal: Vector3<f64>,
    pub offset: f64,
}

impl HalfSpace {
    /// How far `p` lies beyond the plane, in units of |n|: ≤ 0 inside.
    fn side(&self, p: &Vector3<f64>) -> f64 {
        self.normal.dot(p) - self.offset
    }
}

/// The faces of `mesh` as polygons of vertex indices, a non-planar one
/// that the plane cuts (vertices on both sides, `side` as `clip_closed`
/// has it) as the triangles of the fan from its first vertex: an uncut
/// face is kept whole, as it was (the hydrostatics integrate a non-planar
/// face as that fan either way).
fn planar_faces(mesh: &Mesh, side: &[f64]) -> Vec<Vec<usize>> {
    let tolerance = 1e-12 * mesh.size().max(1e-300);
    let mut faces = Vec::with_capacity(mesh.face_count());
    let mut points = Vec::new();
    for face in mesh.faces() {
        points.clear();
        points.extend(face.iter().map(|&i| mesh.vertices[i as usize]));
        let cut = face.iter().any(|&i| side[i as usize] < 0.0)
            && face.iter().any(|&i| side[i as usize] > 0.0);
        if cut && face.len() > 3 && !is_planar(&points, tolerance) {
            for k in 1..face.len() - 1 {
                faces.push(vec![
                    face[0] as usize,
                    face[k] as usize,
                    face[k + 1] as usize,
                ]);
            }
        } else {
            faces.push(face.iter().map(|&i| i as usize).collect());
        }
    }
    faces
}

/// The part of the closed mesh in the half-space, capped where the plane
/// cuts it: a closed mesh; `None` when no part of it is inside. An open mesh
/// (its cut not closed) is an error.
pub fn clip_closed(mesh: &Mesh, half: &HalfSpace) -> Result<Option<Mesh>, PhysicsError> {
    let scale = half.normal.norm() * mesh.size().max(1e-300);
    // A vertex within round-off of the plane is on it.
    let side: Vec<f64> = mesh
        .vertices
        .iter()
        .map(|v| {
            let s = half.side(v);
            if s.abs() <= 1e-13 * scale { 0.0 } else { s }
        })
        .collect();
    if side.iter().all(|&s| s >= 0.0) {
        return Ok(None);
    }
    if side.iter().all(|&s| s <= 0.0) {
        return Ok(Some(mesh.clone()));
    }
    let mut vertices: Vec<Vector3<f64>> = Vec::with_capacity(mesh.vertices.len());
    let mut kept: Vec<Option<usize>> = vec![None; mesh.vertices.len()];
    for (i, v) in mesh.vertices.iter().enumerate() {
        if side[i] <= 0.0 {
            kept[i] = Some(vertices.len());
            vertices.push(*v);
        }
    }
    let mut on_plane: Vec<bool> = vec![false; vertices.len()];
    for (i, k) in kept.iter().enumerate() {
        if let Some(k) = k {
            on_plane[*k] = side[i] == 0.0;
        }
    }
    // Where an edge crosses the plane, made once from its lower vertex.
    let mut crossings: HashMap<(usize, usize), usize> = HashMap::new();
    let mut crossing =
        |a: usize, b: usize, vertices: &mut Vec<Vector3<f64>>, on: &mut Vec<bool>| {
            let key = (a.min(b), a.max(b));
            *crossings.entry(key).or_insert_with(|| {
                let (p, q) = key;
                let t = side[p] / (side[p] - side[q]);
                let point = mesh.vertices[p] + (mesh.vertices[q] - mesh.vertices[p]) * t;
                vertices.push(point);
                on.push(true);
                vertices.len() - 1
            })
        };
    let mut faces: Vec<Vec<usize>> = Vec::new();
    for face in planar_faces(mesh, &side) {
        let mut out: Vec<usize> = Vec::with_capacity(face.len() + 2);
        for (k, &a) in face.iter().enumerate() {
            let b = face[(k + 1) % face.len()];
            if let Some(ka) = kept[a] {
                out.push(ka);
            }
            if (side[a] < 0.0 && side[b] > 0.0) || (side[a] > 0.0 && side[b] < 0.0) {
                out.push(crossing(a, b, &mut vertices, &mut on_plane));
            }
        }
        out.dedup();
        while out.len() > 1 && out.first() == out.last() {
            out.pop();
        }
        if out.len() >= 3 {
            faces.push(out);
        }
    }
    // The kept faces' edges that no other kept face runs the other way.
    let mut open: HashMap<(usize, usize), i64> = HashMap::new();
    for face in &faces {
        for (k, &a) in face.iter().enumerate() {
            let b = face[(k + 1) % face.len()];
            let (key, turn) = if a < b { ((a, b), 1) } else { ((b, a), -1) };
            *open.entry(key).or_insert(0) += turn;
        }
    }
    let mut cut: Vec<(usize, usize)> = Vec::new();
    let mut keys: Vec<(&(usize, usize), &i64)> = open.iter().filter(|(_, n)| **n != 0).collect();
    keys.sort();
    for (&(a, b), &n) in keys {
        if !(on_plane[a] && on_plane[b]) {
            return Err(PhysicsError::NoSolution(format!(
                "the mesh is not closed: its edge from ({:.3}, {:.3}, {:.3}) to ({:.3}, {:.3}, {:.3}) m has one face",
                vertices[a].x,
                vertices[a].y,
                vertices[a].z,
                vertices[b].x,
                vertices[b].y,
                vertices[b].z
            )));
        }
        let (from, to) = if n > 0 { (a, b) } else { (b, a) };
        for _ in 0..n.unsigned_abs() {
            cut.push((from, to));
        }
    }
    if !cut.is_empty() {
        let mut centre = Vector3::zeros();
        for &(a, _) in &cut {
            centre += vertices[a];
        }
        centre /= cut.len() as f64;
        // Onto the plane, so that the cap is flat.
        let n = half.normal;
        centre -= n * (half.side(&centre) / n.norm_squared());
        vertices.push(centre);
        let c = vertices.len() - 1;
        faces.extend(cut.iter().map(|&(a, b)| vec![c, b, a]));
    }
    if faces.is_empty() {
        return Ok(None);
    }
    Ok(Some(Mesh::new(vertices, faces)))
}

/// The part of the closed mesh inside every half-space (a convex region),
/// capped at each plane; `None` when nothing is left.
pub fn clip_to_convex(mesh: &Mesh, region: &[HalfSpace]) -> Result<Option<Mesh>, PhysicsError> {
    let mut part = mesh.clone();
    for half in region {
        match clip_closed(&part, half)? {
            Some(m) => part = m,
            None => return Ok(None),
        }
    }
    Ok(Some(part))
}

/// The half-spaces whose intersection is the closed convex mesh: each face's
/// plane, its outward normal n and n·x ≤ n·p; `None` when the mesh is not
/// convex (a vertex beyond a face's plane by more than 10⁻⁹ of its size).
pub fn convex_region(mesh: &Mesh) -> Option<Vec<HalfSpace>> {
    let tolerance = 1e-9 * mesh.size();
    let mut region: Vec<HalfSpace> = Vec::with_capacity(mesh.face_count());
    for k in 0..mesh.face_count() {
        let area = mesh.face_area_vector_of(k);
        let norm = area.norm();
        if norm == 0.0 {
            continue;
        }
        let normal = area / norm;
        let p = mesh.vertices[mesh.face(k)[0] as usize];
        let half = HalfSpace {
            normal,
            offset: normal.dot(&p),
        };
        if mesh.vertices.iter().any(|v| half.side(v) > tolerance) {
            return None;
        }
        if !region.iter().any(|h| {
            (h.normal - normal).norm() < 1e-12 && (h.offset - half.offset).abs() < tolerance
        }) {
            region.push(half);
        }
    }
    Some(region)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::mesh::{Position, Quadrature, enclosed_volume, hydrostatics};

    fn cube() -> Mesh {
        Mesh::cuboid(Vector3::new(-1.0, -1.0, -1.0), Vector3::new(1.0, 1.0, 1.0))
    }

    #[test]
    fn a_cube_cut_by_an_oblique_plane_keeps_the_closed_form_volume_and_centroid() {
        // x + y + z ≤ 0 halves the cube; x + y ≤ 1 keeps 8 − 1 (the
        // corner prism of the triangle (1, 0), (1, 1), (0, 1) × 2 m).
        let m = cube();
        let half = clip_closed(
            &m,
            &HalfSpace {
                normal: Vector3::new(1.0, 1.0, 1.0),
                offset: 0.0,
            },
        )
        .unwrap()
        .unwrap();
        assert!(half.is_closed() && half.check().inconsistent_edges == 0);
        assert!((enclosed_volume(&half).unwrap() - 4.0).abs() < 1e-12);
        let corner = clip_closed(
            &m,
            &HalfSpace {
                normal: Vector3::new(1.0, 1.0, 0.0),
                offset: 1.0,
            },
        )
        .unwrap()
        .unwrap();
        assert!((enclosed_volume(&corner).unwrap() - 7.0).abs() < 1e-12);
        // Its centroid: the cube's less the prism's (centroid (2/3, 2/3, 0)),
        // x̄ = (0 − 1 · 2/3)/7; wholly submerged, the centre of buoyancy.
        let deep = Position {
            z: 10.0,
            ..Position::default()
        };
        let h = hydrostatics(&corner, &deep, Quadrature::Exact).unwrap();
        assert!(
            (h.centre_of_buoyancy.x + 2.0 / 21.0).abs() < 1e-12,
            "{}",
            h.centre_of_buoyancy
        );
        assert!((h.centre_of_buoyancy.y + 2.0 / 21.0).abs() < 1e-12);
    }

    #[test]
    fn cut_outside_or_inside_is_all_or_nothing() {
        let m = cube();
        assert!(
            clip_closed(
                &m,
                &HalfSpace {
                    normal: Vector3::x(),
                    offset: -1.0
                }
            )
            .unwrap()
            .is_none()
        );
        let all = clip_closed(
            &m,
            &HalfSpace {
                normal: Vector3::x(),
                offset: 1.0,
            },
        )
        .unwrap()
        .unwrap();
        assert_eq!(all, m);
    }

    #[test]
    fn a_box_inside_a_sphere_like_hull_is_the_box() {
        // A cube clipped to a smaller box wholly inside it is that box, made
        // of caps alone: volume and centroid exact.
        let m = cube();
        let b = Mesh::cuboid(Vector3::new(-0.5, -0.2, 0.1), Vector3::new(0.3, 0.6, 0.9));
        let region = convex_region(&b).unwrap();
        assert_eq!(region.len(), 6);
        let part = clip_to_convex(&m, &region).unwrap().unwrap();
        assert!(part.is_closed());
        assert!((enclosed_volume(&part).unwrap() - 0.8 * 0.8 * 0.8).abs() < 1e-12);
    }

    #[test]
    fn a_non_convex_section_is_capped_exactly() {
        // An L-shaped prism (x along its length) cut at x = 0.25: the cut is
        // the L, the fan from its vertices' mean covers it exactly.
        let section = [
            (0.0, 0.0),
            (2.0, 0.0),
            (2.0, 1.0),
            (1.0, 1.0),
            (1.0, 2.0),
            (0.0, 2.0),
        ];
        let n = section.len();
        let mut vertices = Vec::new();
        for x in [0.0, 1.0] {
            for &(y, z) in &section {
                vertices.push(Vector3::new(x, y, z));
            }
        }
        let mut faces: Vec<Vec<usize>> = Vec::new();
        // Ends: the section counter-clockwise in (y, z) faces −x at x = 0
        // with (y, z, x) right-handed, so it is reversed there.
        faces.push((0..n).rev().collect());
        faces.push((n..2 * n).collect());
        for k in 0..n {
            let j = (k + 1) % n;
            faces.push(vec![k, j, n + j, n + k]);
        }
        let l = Mesh::new(vertices, faces);
        let v = enclosed_volume(&l).unwrap();
        let l = if v < 0.0 {
            Mesh::new(
                l.vertices.clone(),
                l.faces()
                    .map(|f| f.iter().rev().map(|&i| i as usize).collect())
                    .collect(),
            )
        } else {
            l
        };
        assert!((enclosed_volume(&l).unwrap() - 3.0).abs() < 1e-12);
        let part = clip_closed(
            &l,
            &HalfSpace {
                normal: Vector3::x(),
                offset: 0.25,
            },
        )
        .unwrap()
        .unwrap();
        assert!(part.is_closed());
        assert!((enclosed_volume(&part).unwrap() - 0.75).abs() < 1e-12);
        // Cut along its length through both arms (z ≤ 1.5): 3 − 0.5.
        let part = clip_closed(
            &l,
            &HalfSpace {
                normal: Vector3::z(),
                offset: 1.5,
            },
        )
        .unwrap()
        .unwrap();
        assert!((enclosed_volume(&part).unwrap() - 2.5).abs() < 1e-12);
    }

    #[test]
    fn an_open_mesh_is_refused() {
        let m = cube();
        let open = Mesh::new(
            m.vertices.clone(),
            m.faces()
                .skip(1)
                .map(|f| f.iter().map(|&i| i as usize).collect())
                .collect(),
        );
        assert!(
            clip_closed(
                &open,
                &HalfSpace {
                    normal: Vector3::x(),
                    offset: 0.0
                }
            )
            .is_err()
        );
    }
}
