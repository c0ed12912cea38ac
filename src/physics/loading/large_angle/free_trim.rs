//! The floating position at a fixed heel with trim free: the step from the
//! notes' metacentric stability to the GZ curve.
//!
//! A box heeled about its centreline neither sinks nor trims (its immersed and
//! emerged wedges are equal and it is symmetric fore and aft):
//!
//! ```
//! use hydro::physics::loading::large_angle::{Buoyancy, Gravity, free_trim};
//! use hydro::physics::mesh::{Mesh, Position};
//! use hydro::physics::Vector3;
//!
//! let (l, b, t, rho) = (40.0, 10.0, 4.0, 1025.0);
//! let mesh = Mesh::cuboid(Vector3::new(-l / 2.0, -b / 2.0, -2.0), Vector3::new(l / 2.0, b / 2.0, t));
//! let mass = rho * l * b * t;
//! let cg = Vector3::new(0.0, 0.0, 1.0);
//! let start = Position { z: 0.3, ..Position::default() };
//! let f = free_trim(&Buoyancy::intact(&mesh), rho, &Gravity::fixed(mass, cg), 15f64.to_radians(), start).unwrap();
//! assert!(f.position.z.abs() < 1e-9 && f.position.theta.abs() < 1e-9);
//! assert!((rho * f.hydrostatics.volume - mass).abs() < 1e-9 * mass);
//! ```

use super::buoyancy::Buoyancy;
use super::loading::Gravity;
use crate::physics::PhysicsError;
use crate::physics::mesh::{MeshHydrostatics, Position, rotation};
use nalgebra::{Matrix2, Vector2, Vector3};

/// A body floating at a given heel, sinkage and trim solved for.
#[derive(Debug, Clone, PartialEq)]
pub struct FreeTrim {
    pub position: Position,
    pub hydrostatics: MeshHydrostatics,
    /// The CG in earth axes (x forward, y starboard, z down, origin on the water).
    pub cg_earth: Vector3<f64>,
    pub iterations: usize,
}

impl FreeTrim {
    /// GZ = y_B − y_G in earth axes: the righting lever of the heel (positive
    /// rights a heel to starboard).
    pub fn righting_lever(&self) -> f64 {
        self.hydrostatics.centre_of_buoyancy.y - self.cg_earth.y
    }
}

/// The most Newton steps a free-trim solution takes, and the most hydrostatic
/// evaluations (steps, halvings and the search for water together).
const MAX_STEPS: usize = 100;
const MAX_EVALUATIONS: usize = 300;

/// The Newton step in (z, θ) from `state` with residual `r`, by the current
/// waterplane's Jacobian (see [`free_trim`]), G raised virtually by the
/// moving liquids' `virtual_rise` Σ ρ_t i_L/Δ in trim; where there is no
/// waterplane, or it is singular, a whole heave step towards the
/// displacement.
fn newton_step(
    state: &FreeTrim,
    r: &Vector2<f64>,
    (mass, rho, virtual_rise): (f64, f64, f64),
    size: f64,
    max_heave_step: f64,
) -> Vector2<f64> {
    let h = &state.hydrostatics;
    let wp = &h.waterplane;
    let step = if wp.area > 1e-9 * size * size {
        let (a, sx, sxx) = (
            wp.area,
            wp.first_moment_x(),
            wp.longitudinal_inertia_about_co(),
        );
        let xb = h.centre_of_buoyancy.x;
        let jac = Matrix2::new(
            rho * a / mass,
            -rho * sx / mass,
            (sx - xb * a) / (h.volume * size),
            ((h.centre_of_buoyancy.z - state.cg_earth.z + virtual_rise)
                - (sxx - xb * sx) / h.volume)
                / size,
        );
        jac.try_inverse().map(|inv| -(inv * r))
    } else {
        None
    };
    step.unwrap_or_else(|| {
        Vector2::new(
            if r.x > 0.0 {
                -max_heave_step
            } else {
                max_heave_step
            },
            0.0,
        )
    })
}

/// The first evaluation that finds her wet, from sinkage `z` down by whole
/// steps (at most 200: clear of the water, sink until something is wet);
/// `z` is left where it was found.
fn first_wet<T>(
    eval: &dyn Fn(f64, f64) -> Result<T, PhysicsError>,
    z: &mut f64,
    theta: f64,
    step: f64,
) -> Result<T, PhysicsError> {
    let mut current = eval(*z, theta);
    for _ in 0..200 {
        if current.is_ok() {
            break;
        }
        *z += step;
        current = eval(*z, theta);
    }
    current
}

/// Sinkage z and trim θ at heel φ for a body of mass m with its CG at r_g
/// (BODY axes; where liquids move, r_g(φ, θ) of [`Gravity::at`]): ρ∇(z, φ, θ) = m, and CB and CG in one transverse plane
/// (x_B = x_G in earth axes), so that no trimming moment is left (IS Code
/// Part A 2.1 notes: the GZ curve at free trim). Newton's method from `start`
/// on the residual r = [(ρ∇ − m)/m, (x_B − x_G)/L] with the Jacobian of the
/// current waterplane: ∂∇/∂z = A_wp, ∂∇/∂θ = −∬x dA,
/// ∂(x_B − x_G)/∂z = (∬x dA − x_B A_wp)/∇,
/// ∂(x_B − x_G)/∂θ = (z_B − z_G) − (∬x² dA − x_B ∬x dA)/∇ (earth axes; a trim
/// dθ sinks a waterplane point at x by −x dθ and moves every point aft by
/// its depth below CO times dθ; a moving liquid adds Σ ρ_t i_L/Δ to z_B − z_G,
/// its virtual rise of G, and the steps are then quasi-Newton). The hydrostatics are the closed hull's, by
/// the lid ([`crate::physics::mesh::closed_hydrostatics`]), less the flooded
/// compartments' lost buoyancy ([`Buoyancy::at`]). Steps are limited to 5 % of the mesh size and
/// 5° and halved until the residual falls; where there is no waterplane the
/// body moves by whole heave steps towards the surface (or down).
pub fn free_trim(
    buoyancy: &Buoyancy,
    rho: f64,
    gravity: &Gravity,
    phi: f64,
    start: Position,
) -> Result<FreeTrim, PhysicsError> {
    let mass = gravity.mass;
    let size = buoyancy.mesh.size().max(1e-12);
    let max_heave_step = 0.05 * size;
    let max_trim_step = 5f64.to_radians();
    let evaluations = std::cell::Cell::new(0usize);
    let eval = |z: f64, theta: f64| -> Result<(FreeTrim, Vector2<f64>, f64), PhysicsError> {
        evaluations.set(evaluations.get() + 1);
        if evaluations.get() > MAX_EVALUATIONS {
            return Err(PhysicsError::NoSolution(format!(
                "no free-trim position at heel {:.3}° within {MAX_EVALUATIONS} evaluations",
                phi.to_degrees()
            )));
        }
        let position = Position { z, phi, theta };
        let h = buoyancy.at(&position)?;
        let centre = gravity.at(phi, theta)?;
        let cg_earth = rotation(phi, theta) * centre.cg + Vector3::new(0.0, 0.0, z);
        let r = Vector2::new(
            (rho * h.volume - mass) / mass,
            (h.centre_of_buoyancy.x - cg_earth.x) / size,
        );
        Ok((
            FreeTrim {
                position,
                hydrostatics: h,
                cg_earth,
                iterations: 0,
            },
            r,
            centre.longitudinal_free_surface_moment / mass,
        ))
    };
    let (mut z, mut theta) = (start.z, start.theta);
    let current = first_wet(&eval, &mut z, theta, max_heave_step);
    let (mut state, mut r, mut virtual_rise) = current.map_err(|_| {
        PhysicsError::NoSolution(format!(
            "no wet position found at heel {:.3}°",
            phi.to_degrees()
        ))
    })?;
    for iteration in 0..MAX_STEPS {
        if !(r.iter().all(|v| v.is_finite()) && z.is_finite() && theta.is_finite()) {
            return Err(PhysicsError::NonFinite("the free-trim residual".into()));
        }
        if r.norm() < 1e-12 {
            state.iterations = iteration;
            return Ok(state);
        }
        let mut step = newton_step(&state, &r, (mass, rho, virtual_rise), size, max_heave_step);
        step /= (step.x.abs() / max_heave_step)
            .max(step.y.abs() / max_trim_step)
            .max(1.0);
        let mut factor = 1.0;
        let mut accepted = false;
        for _ in 0..30 {
            if let Ok((next, rn, rise)) = eval(z + factor * step.x, theta + factor * step.y)
                && (rn.norm() < r.norm() || factor < 1e-8)
            {
                z += factor * step.x;
                theta += factor * step.y;
                state = next;
                r = rn;
                virtual_rise = rise;
                accepted = true;
                break;
            }
            factor *= 0.5;
        }
        if !accepted {
            return Err(PhysicsError::NoSolution(format!(
                "no free-trim position at heel {:.3}° (residual {:.3e} after {iteration} steps)",
                phi.to_degrees(),
                r.norm()
            )));
        }
    }
    if r.norm() < 1e-9 {
        state.iterations = MAX_STEPS;
        return Ok(state);
    }
    Err(PhysicsError::NoSolution(format!(
        "no free-trim position at heel {:.3}° in {MAX_STEPS} steps (residual {:.3e})",
        phi.to_degrees(),
        r.norm()
    )))
}
