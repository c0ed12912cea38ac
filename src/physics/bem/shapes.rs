//! Panel meshes of shapes with known answers, for checks and examples.

use super::rankine::Panel;
use nalgebra::Vector3;
use std::f64::consts::PI;

/// A hemisphere of radius `radius` (m) floating with its centre in the calm
/// surface (BODY z down): `rings` rings of panels in the polar angle from its
/// keel to the waterline (triangles round the keel, quadrilaterals above)
/// and `sides` panels round, normals out of the body; the waterline is the
/// polygon of `sides` vertices on the circle. `rings` ≥ 1, `sides` ≥ 3.
pub fn hemisphere(radius: f64, rings: usize, sides: usize) -> Vec<Panel> {
    let point = |i: usize, j: usize| {
        let t = 0.5 * PI * i as f64 / rings as f64;
        let f = 2.0 * PI * j as f64 / sides as f64;
        Vector3::new(t.sin() * f.cos(), t.sin() * f.sin(), t.cos()) * radius
    };
    let mut panels = Vec::with_capacity(rings * sides);
    for i in 0..rings {
        for j in 0..sides {
            let mut face = if i == 0 {
                vec![point(0, 0), point(1, j), point(1, j + 1)]
            } else {
                vec![
                    point(i, j),
                    point(i + 1, j),
                    point(i + 1, j + 1),
                    point(i, j + 1),
                ]
            };
            let Some(mut panel) = Panel::new(&face) else {
                continue;
            };
            if panel.normal.dot(&panel.centroid) < 0.0 {
                face.reverse();
                panel = Panel::new(&face).unwrap_or(panel);
            }
            panels.push(panel);
        }
    }
    panels
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hemisphere_is_closed_by_its_waterplane_and_its_normals_point_out() {
        // Σ n A over the wetted panels is the waterplane's area along +z
        // (the closed surface's sum is zero): the regular 64-gon's area.
        let panels = hemisphere(2.0, 12, 64);
        assert_eq!(panels.len(), 12 * 64);
        let sum: Vector3<f64> = panels.iter().map(|p| p.normal * p.area).sum();
        let polygon = 0.5 * 64.0 * 4.0 * (2.0 * PI / 64.0).sin();
        assert!((sum.z - polygon).abs() < 1e-9 * polygon, "{sum}");
        assert!(sum.x.abs() < 1e-9 && sum.y.abs() < 1e-9);
        assert!(
            panels
                .iter()
                .all(|p| p.normal.dot(&p.centroid) > 0.0 && p.centroid.z > 0.0)
        );
    }
}
