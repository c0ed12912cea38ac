//! The wetted panels of a hull mesh at its floating position (BODY axes, z
//! down, the calm water at z = 0): the part of a closed hull below the
//! water, cut at the waterline exactly as the hydrostatics cut it
//! ([`crate::physics::mesh::clip_closed`]), without the cut's cap; or an
//! open mesh of the wetted surface alone (a WAMIT or NEMOH mesh) as it is.
//!
//! Orientation: the wetted surface closed by the waterplane encloses the
//! displaced volume ∇ = ∫ z n_z dS (the waterplane adds nothing at z = 0),
//! positive when the normals point out of the body. A mesh whose normals
//! all point in is turned over (said); one whose faces disagree with their
//! neighbours is the mesh check's error, before this.
//!
//! A 2 m cube floating with its centre in the surface: 5 wetted faces, the
//! bottom and four half sides, ∇ = 4 m³:
//!
//! ```
//! use hydro::physics::bem::wetted::wetted_panels;
//! use hydro::physics::mesh::Mesh;
//! use hydro::physics::Vector3;
//!
//! let cube = Mesh::cuboid(Vector3::new(-1.0, -1.0, -1.0), Vector3::new(1.0, 1.0, 1.0));
//! let wetted = wetted_panels(&cube).unwrap();
//! assert_eq!(wetted.panels.len(), 5);
//! assert!(!wetted.turned_over);
//! let volume: f64 = wetted.panels.iter().map(|p| p.centroid.z * p.normal.z * p.area).sum();
//! assert!((volume - 4.0).abs() < 1e-12);
//! ```

use super::rankine::Panel;
use crate::physics::PhysicsError;
use crate::physics::mesh::{HalfSpace, Mesh, clip_closed};
use nalgebra::Vector3;

/// The hull's wetted panels, normals out of the body.
#[derive(Debug, Clone)]
pub struct WettedHull {
    pub panels: Vec<Panel>,
    /// True when the mesh's normals pointed into the body and were turned.
    pub turned_over: bool,
    /// Slivers of no area the waterline's cut left (a vertex within
    /// round-off of the water), dropped.
    pub slivers: usize,
    /// True when part of the mesh is above the water (the waterline cut it).
    pub cut: bool,
}

/// The wetted panels of `mesh` at its position: see the module's text.
/// Refused: a face of the mesh's wetted part with no area (a degenerate
/// panel), an open mesh that reaches above the water (its waterline cannot
/// be closed), no part under water, a volume of no size.
pub fn wetted_panels(mesh: &Mesh) -> Result<WettedHull, PhysicsError> {
    let size = mesh.size();
    for (k, face) in mesh.faces().enumerate() {
        let points: Vec<Vector3<f64>> = face.iter().map(|&i| mesh.vertices[i as usize]).collect();
        if points.iter().any(|p| p.z > 0.0) && Panel::new(&points).is_none() {
            return Err(PhysicsError::InvalidValue {
                what: format!("panel {}", k + 1),
                expected: "a panel of some area (three or more distinct corners, not in a line)"
                    .into(),
                got: "a degenerate panel".into(),
            });
        }
    }
    let above = mesh.vertices.iter().any(|v| v.z < -1e-9 * size);
    let wetted = if above {
        let water = HalfSpace {
            normal: -Vector3::z(),
            offset: 0.0,
        };
        clip_closed(mesh, &water)
            .map_err(|_| PhysicsError::InvalidValue {
                what: "mesh".into(),
                expected: "a closed hull, or an open mesh of the wetted surface below the water (its open edges on z = 0)".into(),
                got: "an open mesh that reaches above the water: its waterline cannot be closed".into(),
            })?
            .ok_or_else(|| PhysicsError::InvalidValue {
                what: "mesh".into(),
                expected: "a hull with some part below the water (BODY z > 0, the file's z < 0)"
                    .into(),
                got: "every vertex above it".into(),
            })?
    } else {
        mesh.clone()
    };
    // The cut's cap (and any deck at the waterline) lies on z = 0.
    let on_surface = 1e-9 * size.max(1e-300);
    let mut panels = Vec::with_capacity(wetted.face_count());
    let mut slivers = 0;
    for face in wetted.faces() {
        let points: Vec<Vector3<f64>> = face.iter().map(|&i| wetted.vertices[i as usize]).collect();
        if points.iter().all(|p| p.z.abs() <= on_surface) {
            continue;
        }
        match Panel::new(&points) {
            Some(panel) => panels.push(panel),
            None => slivers += 1,
        }
    }
    let volume: f64 = panels
        .iter()
        .map(|p| p.centroid.z * p.normal.z * p.area)
        .sum();
    let scale: f64 = panels
        .iter()
        .map(|p| (p.centroid.z * p.normal.z * p.area).abs())
        .sum();
    // NaN is refused too: it is not above the bound.
    if panels.is_empty()
        || volume.abs().partial_cmp(&(1e-9 * scale)) != Some(std::cmp::Ordering::Greater)
    {
        return Err(PhysicsError::InvalidValue {
            what: "mesh".into(),
            expected: "a wetted surface that encloses a volume with the waterplane".into(),
            got: format!(
                "{} wetted panels enclosing ∇ = {volume:.3e} m³",
                panels.len()
            ),
        });
    }
    let turned_over = volume < 0.0;
    if turned_over {
        panels = panels
            .iter()
            .map(|p| {
                let reversed: Vec<Vector3<f64>> = p.vertices.iter().rev().copied().collect();
                Panel::new(&reversed).expect("a panel reversed is a panel")
            })
            .collect();
    }
    Ok(WettedHull {
        panels,
        turned_over,
        slivers,
        cut: above,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_inside_out_cube_is_turned_over_and_a_submerged_one_is_whole() {
        let deep = Mesh::cuboid(Vector3::new(-1.0, -1.0, 2.0), Vector3::new(1.0, 1.0, 4.0));
        let whole = wetted_panels(&deep).unwrap();
        assert_eq!(whole.panels.len(), 6);
        assert!(!whole.cut);
        let faces: Vec<Vec<usize>> = deep
            .faces()
            .map(|f| f.iter().rev().map(|&i| i as usize).collect())
            .collect();
        let inverted = Mesh::new(deep.vertices.clone(), faces);
        let turned = wetted_panels(&inverted).unwrap();
        assert!(turned.turned_over);
        for (a, b) in whole.panels.iter().zip(&turned.panels) {
            assert!((a.normal - b.normal).norm() < 1e-12);
        }
    }

    #[test]
    fn a_hull_above_the_water_is_refused() {
        let dry = Mesh::cuboid(Vector3::new(-1.0, -1.0, -3.0), Vector3::new(1.0, 1.0, -1.0));
        let e = wetted_panels(&dry).unwrap_err().to_string();
        assert!(e.contains("below the water"), "{e}");
    }
}
