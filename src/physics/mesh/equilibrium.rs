//! The floating equilibrium of a body of given mass and CG on a mesh, with the
//! angle of loll when it is unstable upright.

use super::integrals::{MeshHydrostatics, Position, Quadrature, hydrostatics, rotation};
use super::topology::Mesh;
use crate::physics::PhysicsError;
use nalgebra::{Matrix3, Vector3};

/// Residual of the floating equilibrium for mass m and CG r_g (BODY axes):
/// buoyancy against weight, and CB and CG on one vertical (earth x and y).
fn equilibrium_residual(
    h: &MeshHydrostatics,
    mass: f64,
    rho: f64,
    cg_earth: &Vector3<f64>,
    size: f64,
) -> Vector3<f64> {
    Vector3::new(
        (rho * h.volume - mass) / mass,
        (h.centre_of_buoyancy.y - cg_earth.y) / size,
        (h.centre_of_buoyancy.x - cg_earth.x) / size,
    )
}

/// The result of an equilibrium search.
#[derive(Debug, Clone, PartialEq)]
pub struct Equilibrium {
    pub position: Position,
    pub hydrostatics: MeshHydrostatics,
    pub iterations: usize,
    /// Whether a small heel from this position is righted (the roll stiffness
    /// with heave and trim free is positive).
    pub roll_stable: bool,
    /// The body is unstable upright and floats at this angle of loll instead.
    pub loll: bool,
}

/// The floating position of a body of mass m with its CG at r_g (BODY axes):
/// ρ∇ = m with CB and CG on one vertical. Newton's method on (z, φ, θ) with a
/// finite-difference Jacobian (the restoring matrix of the current position),
/// steps limited to `max_heave_step` and 5°, and backtracking on the residual;
/// where the waterplane vanishes (fully submerged) heave moves by whole steps
/// towards the surface or down.
pub fn find_equilibrium(
    mesh: &Mesh,
    mass: f64,
    rho: f64,
    r_g: &Vector3<f64>,
    start: Position,
) -> Result<Equilibrium, PhysicsError> {
    refuse_what_cannot_float(mesh, mass, rho)?;
    let first = newton(mesh, mass, rho, r_g, start);
    if let Ok(eq) = &first
        && eq.roll_stable
    {
        return first;
    }
    // Unstable where the search ended (or no convergence): the body floats at
    // an angle of loll. Start heeled to both sides, the side the heeling moment
    // (the CG's offset) leads to first; to starboard when there is none.
    let side = if r_g.y < 0.0 { -1.0 } else { 1.0 };
    for sign in [side, -side] {
        for degrees in [5.0f64, 10.0, 20.0, 30.0, 45.0] {
            let heeled = Position {
                phi: start.phi + sign * degrees.to_radians(),
                ..start
            };
            if let Ok(eq) = newton(mesh, mass, rho, r_g, heeled)
                && eq.roll_stable
                && eq.position.phi * sign > 0.0
            {
                return Ok(Equilibrium { loll: true, ..eq });
            }
        }
    }
    first
}

/// A closed body floats only while m < ρ V_hull (Archimedes, the whole hull
/// submerged); a mass past that is refused before any search, which would
/// otherwise sink step by step to its bound.
fn refuse_what_cannot_float(mesh: &Mesh, mass: f64, rho: f64) -> Result<(), PhysicsError> {
    if !(mass.is_finite() && mass > 0.0 && rho.is_finite() && rho > 0.0) {
        return Err(PhysicsError::InvalidValue {
            what: "mass and ρ".into(),
            expected: "finite positive numbers".into(),
            got: format!("{mass} kg, {rho} kg/m³"),
        });
    }
    if !mesh.is_closed() {
        return Ok(());
    }
    let whole = super::lid::enclosed_volume(mesh)? * rho;
    if mass >= whole {
        return Err(PhysicsError::NoSolution(format!(
            "mass {mass:.6e} kg is more than ρ V_hull = {whole:.6e} kg, the hull wholly submerged: she cannot float (masses are in kg; write 6000t for tonnes)"
        )));
    }
    Ok(())
}

/// The roll stiffness at an equilibrium with heave and trim left free: the
/// Schur complement J_φφ − J_φ,(z,θ) J_(z,θ)⁻¹ J_(z,θ),φ of the residual's
/// Jacobian (its roll row is the lever CB_y − CG_y, which grows with φ when the
/// heel is righted).
fn roll_stiffness(jac: &Matrix3<f64>) -> Option<f64> {
    let idx = [0usize, 2];
    let a = nalgebra::Matrix2::from_fn(|i, j| jac[(idx[i], idx[j])]);
    let b = nalgebra::Vector2::new(jac[(0, 1)], jac[(2, 1)]);
    let c = nalgebra::RowVector2::new(jac[(1, 0)], jac[(1, 2)]);
    let inv = a.try_inverse()?;
    Some(jac[(1, 1)] - (c * inv * b)[0])
}

/// The problem [`newton`] solves: a body of `mass` with its CG at `r_g`
/// (BODY axes) on `mesh` in water of density `rho`.
struct FloatingBody<'a> {
    mesh: &'a Mesh,
    mass: f64,
    rho: f64,
    r_g: &'a Vector3<f64>,
    size: f64,
}

impl FloatingBody<'_> {
    /// The hydrostatics and the equilibrium residual at `p`.
    fn eval(&self, p: &Position) -> Result<(MeshHydrostatics, Vector3<f64>), PhysicsError> {
        let h = hydrostatics(self.mesh, p, Quadrature::Exact)?;
        let r = self.residual(&h, p);
        Ok((h, r))
    }

    fn residual(&self, h: &MeshHydrostatics, p: &Position) -> Vector3<f64> {
        let cg = rotation(p.phi, p.theta) * self.r_g + Vector3::new(0.0, 0.0, p.z);
        equilibrium_residual(h, self.mass, self.rho, &cg, self.size)
    }

    /// The residual's Jacobian by forward differences.
    fn jacobian(&self, p: &Position, r: &Vector3<f64>) -> Result<Matrix3<f64>, PhysicsError> {
        let steps = [1e-6 * self.size, 1e-7, 1e-7];
        let mut jac = Matrix3::zeros();
        for k in 0..3 {
            let mut q = *p;
            match k {
                0 => q.z += steps[0],
                1 => q.phi += steps[1],
                _ => q.theta += steps[2],
            }
            let (_, rq) = self.eval(&q)?;
            jac.set_column(k, &((rq - r) / steps[k]));
        }
        Ok(jac)
    }

    /// The first wet position at or below `start`: out of the water, the body
    /// sinks by `heave_step` until something is wet (at most 100 steps).
    fn wet_start(
        &self,
        start: Position,
        heave_step: f64,
    ) -> Result<(Position, MeshHydrostatics, Vector3<f64>), PhysicsError> {
        let mut q = start;
        for _ in 0..=100 {
            if let Ok((h, r)) = self.eval(&q) {
                return Ok((q, h, r));
            }
            q.z += heave_step;
        }
        Err(PhysicsError::NoSolution(
            "no wet position found from the start".into(),
        ))
    }

    /// The equilibrium found at `p`, with whether it is stable in roll.
    fn converged(&self, p: Position, h: MeshHydrostatics, iterations: usize) -> Equilibrium {
        let stable = self
            .jacobian(&p, &self.residual(&h, &p))
            .ok()
            .and_then(|j| roll_stiffness(&j))
            .is_some_and(|k| k > 0.0);
        Equilibrium {
            position: p,
            hydrostatics: h,
            iterations,
            roll_stable: stable,
            loll: false,
        }
    }
}

/// Newton's method for [`find_equilibrium`] from one start, its steps bounded
/// (0.1 of the hull's size in heave, 5° in the angles) and halved until the
/// residual falls; at most 200 steps.
fn newton(
    mesh: &Mesh,
    mass: f64,
    rho: f64,
    r_g: &Vector3<f64>,
    start: Position,
) -> Result<Equilibrium, PhysicsError> {
    let size = mesh.size();
    let body = FloatingBody {
        mesh,
        mass,
        rho,
        r_g,
        size,
    };
    let max_heave_step = 0.1 * size;
    let max_angle_step = 5f64.to_radians();
    let (mut p, mut h, mut r) = body.wet_start(start, max_heave_step)?;
    for iteration in 0..200 {
        if !(r.iter().all(|v| v.is_finite()) && p.z.is_finite()) {
            return Err(PhysicsError::NonFinite("the equilibrium residual".into()));
        }
        if r.norm() < 1e-12 {
            return Ok(body.converged(p, h, iteration));
        }
        let jac = body.jacobian(&p, &r)?;
        let no_waterplane = h.waterplane.area <= 1e-9 * size * size;
        let mut step = match jac.try_inverse() {
            Some(inv) if !no_waterplane => -(inv * r),
            _ => {
                // No waterplane: only heave matters, by whole steps towards the surface
                // (or down, when the body is too heavy to float this high).
                Vector3::new(
                    if r.x > 0.0 {
                        -max_heave_step
                    } else {
                        max_heave_step
                    },
                    0.0,
                    0.0,
                )
            }
        };
        let scale = (step.x.abs() / max_heave_step)
            .max(step.y.abs() / max_angle_step)
            .max(step.z.abs() / max_angle_step)
            .max(1.0);
        step /= scale;
        let mut accepted = false;
        let mut factor = 1.0;
        for _ in 0..30 {
            let q = Position {
                z: p.z + factor * step.x,
                phi: p.phi + factor * step.y,
                theta: p.theta + factor * step.z,
            };
            if let Ok((hq, rq)) = body.eval(&q)
                && (rq.norm() < r.norm() || no_waterplane || factor < 1e-6)
            {
                p = q;
                h = hq;
                r = rq;
                accepted = true;
                break;
            }
            factor *= 0.5;
        }
        if !accepted {
            return Err(PhysicsError::NoSolution(format!(
                "no equilibrium found (residual {:.3e} after {iteration} steps)",
                r.norm()
            )));
        }
    }
    if r.norm() < 1e-9 {
        return Ok(body.converged(p, h, 200));
    }
    Err(PhysicsError::NoSolution(format!(
        "no equilibrium found in 200 steps (residual {:.3e})",
        r.norm()
    )))
}
