//! Restoring matrices from a mesh's hydrostatics: WAMIT's convention and
//! Fossen's G (reference §3).

use super::integrals::MeshHydrostatics;
use nalgebra::{Matrix6, Vector3};

/// The restoring matrix in WAMIT's convention at CO (reference §3), in BODY axes:
/// hydrostatics plus the gravity terms of a body of weight W with CG r_g:
/// C33 = ρgA, C34 = ρg∬y, C35 = −ρg∬x, C44 = ρg∬y² + W z_g − ρg∇z_b,
/// C45 = −ρg∬xy, C55 = ρg∬x² + W z_g − ρg∇z_b, C46 = ρg∇x_b − W x_g,
/// C56 = ρg∇y_b − W y_g, C64 = C65 = 0. (WAMIT's own axes: T C T.)
pub fn wamit_restoring_matrix(
    h: &MeshHydrostatics,
    rho_g: f64,
    weight: f64,
    r_g: &Vector3<f64>,
) -> Matrix6<f64> {
    let wp = &h.waterplane;
    let b = rho_g * h.volume;
    let rb = h.centre_of_buoyancy;
    let mut c = Matrix6::zeros();
    c[(2, 2)] = rho_g * wp.area;
    c[(2, 3)] = rho_g * wp.first_moment_y();
    c[(3, 2)] = c[(2, 3)];
    c[(2, 4)] = -rho_g * wp.first_moment_x();
    c[(4, 2)] = c[(2, 4)];
    c[(3, 3)] = rho_g * wp.transverse_inertia_about_co() + weight * r_g.z - b * rb.z;
    c[(4, 4)] = rho_g * wp.longitudinal_inertia_about_co() + weight * r_g.z - b * rb.z;
    c[(3, 4)] = -rho_g * wp.product_inertia_about_co();
    c[(4, 3)] = c[(3, 4)];
    c[(3, 5)] = b * rb.x - weight * r_g.x;
    c[(4, 5)] = b * rb.y - weight * r_g.y;
    c
}

/// Fossen's G about CO (reference §3) of the hull at this position for a body with
/// its CG at r_g: GM = BM + z_g − z_b from the mesh's own waterplane and CB.
pub fn fossen_restoring_matrix(
    h: &MeshHydrostatics,
    rho_g: f64,
    r_g: &Vector3<f64>,
) -> (Matrix6<f64>, f64, f64) {
    let lever = r_g.z - h.centre_of_buoyancy.z;
    let gm_t = h.waterplane.transverse_inertia / h.volume + lever;
    let gm_l = h.waterplane.longitudinal_inertia / h.volume + lever;
    let g = crate::physics::hydrostatics::restoring::surface_restoring_matrix(
        &crate::physics::hydrostatics::restoring::SurfaceHydrostatics {
            rho_g,
            volume: h.volume,
            waterplane: h.waterplane,
            gm_t,
            gm_l,
            area_table: None,
        },
    );
    (g, gm_t, gm_l)
}

/// g(η) of a floating body exactly from its hull mesh, at heave z, roll φ and
/// pitch θ (rad; yaw does not enter): Fossen's eq. (4.6) (reference §2),
/// g = −[Rᵀ(f_g + f_b); r_g × Rᵀf_g + r_b × Rᵀf_b] with f_g = [0, 0, W] and
/// f_b = −[0, 0, ρg∇(η)], where ∇(η) and r_b(η) (BODY axes) are the volume
/// and centroid of the hull below the water at this position. Unlike the §3
/// formulas it holds at any angle the mesh is closed for: wall-sided or not,
/// deck edge immersed, bilge emerged.
pub fn mesh_restoring_forces(
    mesh: &super::Mesh,
    rho_g: f64,
    weight: f64,
    r_g: &Vector3<f64>,
    position: &super::Position,
) -> Result<nalgebra::Vector6<f64>, crate::physics::PhysicsError> {
    let h = super::closed_hydrostatics(mesh, position)?;
    // The CB in earth axes through the point above CO; back to BODY axes.
    let r = super::rotation(position.phi, position.theta);
    let r_b = r.transpose() * (h.centre_of_buoyancy - Vector3::new(0.0, 0.0, position.z));
    Ok(
        crate::physics::hydrostatics::restoring::underwater_restoring_forces(
            weight,
            rho_g * h.volume,
            r_g,
            &r_b,
            position.phi,
            position.theta,
        ),
    )
}
