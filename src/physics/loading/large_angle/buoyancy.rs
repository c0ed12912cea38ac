//! The buoyancy of a hull with flooded compartments by the lost-buoyancy
//! method: a compartment open to the sea holds water to the sea's level, so
//! its part below the waterplane, times its permeability μ, no longer
//! floats her; the ship's mass and centre of gravity are kept.
//!
//! A box barge 60 × 12 m with a midship compartment 10 m long across her
//! whole breadth, flooded (μ = 1), at her intact draught of 3 m: the hull
//! below the water is 2160 m³ and 360 m³ of it is lost, with its waterplane:
//!
//! ```
//! use hydro::physics::loading::large_angle::{Buoyancy, LostBuoyancy};
//! use hydro::physics::mesh::{Mesh, Position};
//! use hydro::physics::Vector3;
//!
//! let hull = Mesh::cuboid(Vector3::new(-30.0, -6.0, -3.0), Vector3::new(30.0, 6.0, 3.0));
//! let lost = [LostBuoyancy {
//!     name: "hold".into(),
//!     mesh: Mesh::cuboid(Vector3::new(-5.0, -6.0, -3.0), Vector3::new(5.0, 6.0, 3.0)),
//!     permeability: 1.0,
//! }];
//! let h = Buoyancy { mesh: &hull, lost: &lost }.at(&Position::default()).unwrap();
//! assert!((h.volume - (2160.0 - 360.0)).abs() < 1e-9);
//! assert!((h.waterplane.area - 600.0).abs() < 1e-9);
//! assert!((h.waterplane.transverse_inertia - 600.0 * 144.0 / 12.0).abs() < 1e-6);
//! ```

use crate::physics::PhysicsError;
use crate::physics::hydrostatics::waterplane::Waterplane;
use crate::physics::mesh::{
    Mesh, MeshHydrostatics, Position, Quadrature, closed_hydrostatics, hydrostatics, rotation,
};

/// A flooded compartment: its closed mesh (BODY axes) and the share μ of its
/// volume the sea fills.
#[derive(Debug, Clone, PartialEq)]
pub struct LostBuoyancy {
    pub name: String,
    pub mesh: Mesh,
    pub permeability: f64,
}

/// A closed hull and the compartments open to the sea.
#[derive(Debug, Clone, Copy)]
pub struct Buoyancy<'a> {
    pub mesh: &'a Mesh,
    pub lost: &'a [LostBuoyancy],
}

impl<'a> Buoyancy<'a> {
    /// The intact hull.
    pub fn intact(mesh: &'a Mesh) -> Buoyancy<'a> {
        Buoyancy { mesh, lost: &[] }
    }

    /// The hydrostatics at `position` (earth axes, as
    /// [`closed_hydrostatics`]): the closed hull's less μ times each flooded
    /// compartment's part below the waterplane, ∇ = ∇_hull − Σ μ_k ∇_k,
    /// ∇ r_B = ∇_hull r_B,hull − Σ μ_k ∇_k r_k, and the waterplane's moments
    /// ∬ x^a y^b dA likewise (the lost-buoyancy method; the wetted area and
    /// the waterline's extent stay the hull's). No buoyancy left is an
    /// error.
    pub fn at(&self, position: &Position) -> Result<MeshHydrostatics, PhysicsError> {
        let mut h = closed_hydrostatics(self.mesh, position)?;
        if self.lost.is_empty() {
            return Ok(h);
        }
        let wp = &h.waterplane;
        let mut moments = [
            wp.area,
            wp.first_moment_x(),
            wp.first_moment_y(),
            wp.longitudinal_inertia_about_co(),
            wp.transverse_inertia_about_co(),
            wp.product_inertia_about_co(),
        ];
        let mut volume_moment = h.centre_of_buoyancy * h.volume;
        let mut volumes = h.volumes;
        let mut volume = h.volume;
        for c in self.lost {
            let Some(hc) = below_water(&c.mesh, position)? else {
                continue;
            };
            let mu = c.permeability;
            let w = &hc.waterplane;
            let lost = [
                w.area,
                w.first_moment_x(),
                w.first_moment_y(),
                w.longitudinal_inertia_about_co(),
                w.transverse_inertia_about_co(),
                w.product_inertia_about_co(),
            ];
            for (m, l) in moments.iter_mut().zip(lost) {
                *m -= mu * l;
            }
            volume_moment -= hc.centre_of_buoyancy * (mu * hc.volume);
            for (v, l) in volumes.iter_mut().zip(hc.volumes) {
                *v -= mu * l;
            }
            volume -= mu * hc.volume;
        }
        if volume.is_nan() || volume <= 1e-12 * h.volume.abs().max(1e-300) {
            return Err(PhysicsError::NoSolution(
                "the flooded compartments take all her buoyancy at this position".into(),
            ));
        }
        let [a, sx, sy, sxx, syy, sxy] = moments;
        h.waterplane = if a > 1e-12 * wp.area.max(1e-300) {
            Waterplane::from_moments_about_co(a, sx, sy, sxx, syy, sxy)
        } else {
            Waterplane::none()
        };
        h.volume = volume;
        h.volumes = volumes;
        h.centre_of_buoyancy = volume_moment / volume;
        Ok(h)
    }
}

/// The hydrostatics of a closed compartment's part below the waterplane at
/// `position`, or `None` when none of it is below.
fn below_water(mesh: &Mesh, position: &Position) -> Result<Option<MeshHydrostatics>, PhysicsError> {
    let r = rotation(position.phi, position.theta);
    let deepest = mesh
        .vertices
        .iter()
        .map(|v| (r * v).z + position.z)
        .fold(f64::NEG_INFINITY, f64::max);
    if deepest <= 0.0 {
        return Ok(None);
    }
    hydrostatics(mesh, position, Quadrature::Exact).map(Some)
}
