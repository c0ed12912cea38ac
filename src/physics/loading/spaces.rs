//! The spaces of a hull: a tank's or a compartment's shape intersected with
//! the closed hull, so that a box written between two bulkheads across the
//! whole breadth and depth (what a user writes first) holds the hull's
//! volume there, not the box's.
//!
//! A convex shape (a box, a cylinder of [`crate::physics::loading::tanks::CYLINDER_FACETS`]
//! facets, a prism of a convex section) is the intersection of its faces'
//! half-spaces, and its space is the hull cut by each and capped
//! ([`crate::physics::mesh::clip_to_convex`]). A prism of a section that is
//! not convex is the union of the prisms of its section's triangles (ear
//! clipping), each cut so. A mesh tank that is not convex is not cut: its
//! vertices are checked to lie inside the hull (by the winding number).
//!
//! A 10 × 10 × 4 m box hull and a 4 × 4 × 4 m box tank half outside its
//! side hold 32 m³:
//!
//! ```
//! use hydro::physics::mesh::Mesh;
//! use hydro::physics::loading::spaces::{InsideHull, within_hull};
//! use hydro::physics::loading::tanks::TankShape;
//! use nalgebra::Vector3;
//!
//! let hull = Mesh::cuboid(Vector3::new(-5.0, -5.0, -2.0), Vector3::new(5.0, 5.0, 2.0));
//! let shape = TankShape::Box { length: 4.0, breadth: 4.0, height: 4.0 };
//! let InsideHull::Part { volume, outside_share, .. } =
//!     within_hull(&shape, &Vector3::new(0.0, 5.0, 0.0), &hull).unwrap()
//! else {
//!     panic!("half of it is outside")
//! };
//! assert!((volume - 32.0).abs() < 1e-9 && (outside_share - 0.5).abs() < 1e-12);
//! ```

use crate::physics::PhysicsError;
use crate::physics::loading::tanks::{TankShape, mesh_tank, tank_mesh};
use crate::physics::mesh::{
    HalfSpace, Mesh, clip_to_convex, convex_region, enclosed_volume, triangle_solid_angle,
};
use nalgebra::Vector3;

/// Where a shape lies against the closed hull.
#[derive(Debug, Clone, PartialEq)]
pub enum InsideHull {
    /// Wholly inside (to 10⁻⁹ of its volume): the shape as given.
    Whole,
    /// Partly outside: its space is `shape` (a mesh about `centre`), of
    /// `volume` m³, the share `outside_share` of the shape's lying outside.
    Part {
        shape: Box<TankShape>,
        centre: Vector3<f64>,
        volume: f64,
        outside_share: f64,
    },
    /// No part of it inside the hull.
    Outside,
    /// A mesh shape that is not convex, not cut: `vertices_outside` of its
    /// vertices lie outside the hull.
    NotCut { vertices_outside: usize },
}

/// The shape at `centre` (BODY axes) against the closed `hull`
/// (see the module doc).
pub fn within_hull(
    shape: &TankShape,
    centre: &Vector3<f64>,
    hull: &Mesh,
) -> Result<InsideHull, PhysicsError> {
    let mesh = tank_mesh(shape, centre)?;
    let whole = enclosed_volume(&mesh)?;
    let Some(regions) = convex_pieces(shape, centre, &mesh)? else {
        let vertices_outside = mesh
            .vertices
            .iter()
            .filter(|v| winding_number(hull, v) < 0.5)
            .count();
        return Ok(if vertices_outside == 0 {
            InsideHull::Whole
        } else {
            InsideHull::NotCut { vertices_outside }
        });
    };
    let mut pieces = Vec::new();
    for region in &regions {
        if let Some(piece) = clip_to_convex(hull, region)? {
            pieces.push(piece);
        }
    }
    let mut volume = 0.0;
    for piece in &pieces {
        volume += enclosed_volume(piece)?;
    }
    if (volume - whole).abs() <= 1e-9 * whole {
        return Ok(InsideHull::Whole);
    }
    if volume <= 1e-9 * whole {
        return Ok(InsideHull::Outside);
    }
    let (shape, centre) = mesh_tank(&union(&pieces))?;
    Ok(InsideHull::Part {
        shape: Box::new(shape),
        centre,
        volume,
        outside_share: (1.0 - volume / whole).clamp(0.0, 1.0),
    })
}

/// The convex regions whose union is the shape (its mesh `mesh` at
/// `centre`); `None` for a mesh shape that is not convex.
fn convex_pieces(
    shape: &TankShape,
    centre: &Vector3<f64>,
    mesh: &Mesh,
) -> Result<Option<Vec<Vec<HalfSpace>>>, PhysicsError> {
    if let Some(region) = convex_region(mesh) {
        return Ok(Some(vec![region]));
    }
    let TankShape::Prism { length, section } = shape else {
        return Ok(None);
    };
    let mut regions = Vec::new();
    for triangle in ear_triangles(section) {
        let piece = tank_mesh(
            &TankShape::Prism {
                length: *length,
                section: triangle.to_vec(),
            },
            centre,
        )?;
        regions.extend(convex_region(&piece));
    }
    Ok(Some(regions))
}

/// A simple polygon's triangles by ear clipping (each a corner whose
/// triangle turns the polygon's way and holds no other corner).
fn ear_triangles(polygon: &[(f64, f64)]) -> Vec<[(f64, f64); 3]> {
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let area: f64 = polygon
        .iter()
        .zip(polygon.iter().cycle().skip(1))
        .map(|(p, q)| p.0 * q.1 - q.0 * p.1)
        .sum();
    let turn = area.signum();
    let mut ring: Vec<(f64, f64)> = polygon.to_vec();
    let mut triangles = Vec::new();
    // Each pass takes an ear; a ring that has none (degenerate) ends.
    while ring.len() > 3 {
        let n = ring.len();
        let ear = (0..n).find(|&k| {
            let (a, b, c) = (ring[(k + n - 1) % n], ring[k], ring[(k + 1) % n]);
            let convex = cross(a, b, c) * turn > 0.0;
            convex
                && ring.iter().enumerate().all(|(j, &p)| {
                    j == k
                        || j == (k + 1) % n
                        || j == (k + n - 1) % n
                        || !(cross(a, b, p) * turn >= 0.0
                            && cross(b, c, p) * turn >= 0.0
                            && cross(c, a, p) * turn >= 0.0)
                })
        });
        let Some(k) = ear else {
            break;
        };
        triangles.push([ring[(k + n - 1) % n], ring[k], ring[(k + 1) % n]]);
        ring.remove(k);
    }
    if ring.len() == 3 {
        triangles.push([ring[0], ring[1], ring[2]]);
    }
    triangles
}

/// Closed meshes side by side as one (their vertices kept apart): as a
/// surface to integrate over, their union when they share only faces.
fn union(pieces: &[Mesh]) -> Mesh {
    let mut vertices = Vec::new();
    let mut faces = Vec::new();
    for piece in pieces {
        let base = vertices.len();
        vertices.extend(piece.vertices.iter().copied());
        faces.extend(
            piece
                .faces()
                .map(|f| f.iter().map(|&i| base + i as usize).collect::<Vec<_>>()),
        );
    }
    Mesh::new(vertices, faces)
}

/// The winding number of a closed mesh about `p`: Σ Ω_f/(4π), each face
/// fanned into triangles and each triangle's solid angle by Van Oosterom
/// and Strackee's formula (1983): 1 inside, 0 outside.
pub fn winding_number(mesh: &Mesh, p: &Vector3<f64>) -> f64 {
    let mut total = 0.0;
    for face in mesh.faces() {
        let v = |i: u32| mesh.vertices[i as usize] - p;
        for k in 1..face.len() - 1 {
            total += triangle_solid_angle(&v(face[0]), &v(face[k]), &v(face[k + 1]));
        }
    }
    total / (4.0 * std::f64::consts::PI)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hull() -> Mesh {
        Mesh::cuboid(Vector3::new(-5.0, -5.0, -2.0), Vector3::new(5.0, 5.0, 2.0))
    }

    #[test]
    fn a_shape_inside_is_whole_and_one_outside_is_outside() {
        let shape = TankShape::VerticalCylinder {
            diameter: 2.0,
            height: 2.0,
        };
        assert_eq!(
            within_hull(&shape, &Vector3::zeros(), &hull()).unwrap(),
            InsideHull::Whole
        );
        assert_eq!(
            within_hull(&shape, &Vector3::new(0.0, 20.0, 0.0), &hull()).unwrap(),
            InsideHull::Outside
        );
    }

    #[test]
    fn a_cylinder_half_out_of_the_side_keeps_its_half() {
        // The 180-gon's axis on the side y = 5: the plane y = 5 halves it.
        let shape = TankShape::VerticalCylinder {
            diameter: 2.0,
            height: 2.0,
        };
        let whole = enclosed_volume(&tank_mesh(&shape, &Vector3::zeros()).unwrap()).unwrap();
        let InsideHull::Part {
            volume,
            outside_share,
            ..
        } = within_hull(&shape, &Vector3::new(0.0, 5.0, 0.0), &hull()).unwrap()
        else {
            panic!("partly outside")
        };
        assert!((volume - whole / 2.0).abs() < 1e-9 * whole);
        assert!((outside_share - 0.5).abs() < 1e-9);
    }

    #[test]
    fn an_l_shaped_prism_out_of_the_bottom_is_cut_piece_by_piece() {
        // The L of 3 m² in (y, z) about its centre, 2 m long along x, the
        // centre at z = 1: the section spans z = 1 … 3 and the keel is at
        // z = 2, so its strip of section z ≤ 1 (2 × 1 m) stays inside: 4 m³.
        let section = vec![
            (0.0, 0.0),
            (2.0, 0.0),
            (2.0, 1.0),
            (1.0, 1.0),
            (1.0, 2.0),
            (0.0, 2.0),
        ];
        assert_eq!(ear_triangles(&section).len(), 4);
        let shape = TankShape::Prism {
            length: 2.0,
            section,
        };
        let part = within_hull(&shape, &Vector3::new(0.0, 0.0, 1.0), &hull()).unwrap();
        let InsideHull::Part { volume, .. } = part else {
            panic!("partly outside: {part:?}")
        };
        assert!((volume - 4.0).abs() < 1e-9, "{volume}");
    }

    #[test]
    fn the_winding_number_is_one_inside_and_zero_outside() {
        let h = hull();
        assert!((winding_number(&h, &Vector3::new(1.0, 2.0, 0.5)) - 1.0).abs() < 1e-12);
        assert!(winding_number(&h, &Vector3::new(6.0, 0.0, 0.0)).abs() < 1e-12);
    }
}
