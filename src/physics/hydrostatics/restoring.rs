//! Restoring forces g(η) and the linear restoring matrix G (reference §2 and §3).
//!
//! A neutrally buoyant underwater body with its CG 0.1 m below its CB has
//! G44 = G55 = W · BG_z and nothing else (reference §2):
//!
//! ```
//! use hydro::physics::Vector3;
//! use hydro::physics::hydrostatics::restoring::underwater_restoring_matrix;
//!
//! let w = 1000.0;
//! let g = underwater_restoring_matrix(w, w, &Vector3::new(0.0, 0.0, 0.1), &Vector3::zeros());
//! assert!((g[(3, 3)] - 100.0).abs() < 1e-12 && (g[(4, 4)] - 100.0).abs() < 1e-12);
//! assert_eq!(g[(2, 2)], 0.0);
//! ```

use super::stability::metacentric_heights;
use super::waterplane::{AreaTable, Waterplane};
use crate::physics::PhysicsError;
use crate::physics::frames::{matrix_about_origin, transport};
use crate::physics::vessel::{Kind, Vessel};
use nalgebra::{Matrix6, Vector3, Vector6};

/// The warning for a linear restoring matrix with G33, G44 or G55 below
/// zero: the body is statically unstable in that DOF (a negative GM), so
/// every linear answer that rests on G (periods, RAOs, motions, a time
/// series) is of an equilibrium it cannot keep.
pub fn negative_restoring_warning(g: &Matrix6<f64>) -> Option<crate::physics::Notice> {
    let names = ["heave", "roll", "pitch"];
    let units = ["N/m", "N·m/rad", "N·m/rad"];
    let negative: Vec<(usize, f64)> = (2..5)
        .map(|i| (i, g[(i, i)]))
        .filter(|(_, v)| *v < 0.0)
        .collect();
    if negative.is_empty() {
        return None;
    }
    let values: Vec<String> = negative
        .iter()
        .map(|(i, v)| format!("G{0}{0} = {v:.4e} {1}", i + 1, units[i - 2]))
        .collect();
    let dofs: Vec<&str> = negative.iter().map(|(i, _)| names[i - 2]).collect();
    Some(crate::physics::Notice::Warning(format!(
        "{} below zero: the body is statically unstable in {}; these results are of a linear model about an equilibrium it cannot keep",
        values.join(", "),
        dofs.join(" and ")
    )))
}

/// g(η) of an underwater vehicle (reference §2, Fossen eq. 4.6):
/// g1 = (W−B)sθ, g2 = −(W−B)cθsφ, g3 = −(W−B)cθcφ,
/// g4 = −(y_gW−y_bB)cθcφ + (z_gW−z_bB)cθsφ,
/// g5 = (z_gW−z_bB)sθ + (x_gW−x_bB)cθcφ,
/// g6 = −(x_gW−x_bB)cθsφ − (y_gW−y_bB)sθ.
pub fn underwater_restoring_forces(
    weight: f64,
    buoyancy: f64,
    r_g: &Vector3<f64>,
    r_b: &Vector3<f64>,
    phi: f64,
    theta: f64,
) -> Vector6<f64> {
    let (sp, cp) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let net = weight - buoyancy;
    let m = r_g * weight - r_b * buoyancy;
    Vector6::new(
        net * st,
        -net * ct * sp,
        -net * ct * cp,
        -m.y * ct * cp + m.z * ct * sp,
        m.z * st + m.x * ct * cp,
        -m.x * ct * sp - m.y * st,
    )
}

/// The Jacobian ∂g/∂η at η = 0 of [`underwater_restoring_forces`]: the linear
/// restoring matrix of an underwater vehicle (reference §2). With x_g = x_b and
/// y_g = y_b and W = B it reduces to diag(0, 0, 0, BG_z W, BG_z W, 0).
pub fn underwater_restoring_matrix(
    weight: f64,
    buoyancy: f64,
    r_g: &Vector3<f64>,
    r_b: &Vector3<f64>,
) -> Matrix6<f64> {
    let net = weight - buoyancy;
    let m = r_g * weight - r_b * buoyancy;
    let mut g = Matrix6::zeros();
    g[(0, 4)] = net;
    g[(1, 3)] = -net;
    g[(3, 3)] = m.z;
    g[(4, 4)] = m.z;
    g[(5, 3)] = -m.x;
    g[(5, 4)] = -m.y;
    g
}

/// The hydrostatic description of a floating hull that §3 needs, about the CF.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceHydrostatics {
    /// ρ g (N/m³).
    pub rho_g: f64,
    /// ∇ (m³).
    pub volume: f64,
    pub waterplane: Waterplane,
    /// GM_T and GM_L (m).
    pub gm_t: f64,
    pub gm_l: f64,
    /// A_wp(ζ) for the nonlinear heave term; wall-sided when `None`.
    pub area_table: Option<AreaTable>,
}

impl SurfaceHydrostatics {
    /// δ∇(z) = ∫₀^z A_wp(ζ) dζ, from the table or wall-sided A_wp(0) z.
    pub fn volume_change(&self, z: f64) -> f64 {
        match &self.area_table {
            Some(t) => t.volume_change(z),
            None => self.waterplane.area * z,
        }
    }

    /// r = [LCF, TCF, 0], the CF from CO.
    pub fn centre_of_flotation(&self) -> Vector3<f64> {
        Vector3::new(self.waterplane.lcf, self.waterplane.tcf, 0.0)
    }
}

/// The linear restoring matrix of a surface vessel about its CF (reference §3):
/// G33 = ρgA_wp, G44 = ρg∇GM_T, G55 = ρg∇GM_L, and G45 = G54 = −ρg ∬(x−LCF)(y−TCF)dA,
/// which vanishes for a waterplane symmetric about either CF axis.
pub fn surface_restoring_matrix_at_cf(h: &SurfaceHydrostatics) -> Matrix6<f64> {
    let mut g = Matrix6::zeros();
    g[(2, 2)] = h.rho_g * h.waterplane.area;
    g[(3, 3)] = h.rho_g * h.volume * h.gm_t;
    g[(4, 4)] = h.rho_g * h.volume * h.gm_l;
    g[(3, 4)] = -h.rho_g * h.waterplane.product_inertia;
    g[(4, 3)] = g[(3, 4)];
    g
}

/// The linear restoring matrix of a surface vessel about CO (reference §3):
/// the CF matrix moved with r = [LCF, TCF, 0], G_CO = H(r)ᵀ G_CF H(r). This gives
/// G34 = ρg∬y dA, G35 = −ρg∬x dA, G45 = −ρg∬xy dA and the parallel-axis terms.
pub fn surface_restoring_matrix(h: &SurfaceHydrostatics) -> Matrix6<f64> {
    matrix_about_origin(&surface_restoring_matrix_at_cf(h), &h.centre_of_flotation())
}

/// g(η) of a surface vessel about its CF (reference §3, Fossen eq. 4.40):
/// g1 = −ρg δ∇ sθ, g2 = ρg δ∇ cθsφ, g3 = ρg δ∇ cθcφ, g4 = ρg∇GM_T sφcθcφ,
/// g5 = ρg∇GM_L sθcθcφ, g6 = ρg∇(−GM_L cθ + GM_T) sφsθ, with δ∇ = ∫₀^z A_wp dζ.
/// A waterplane product of inertia adds its linear term G45 (φ, θ) to g4 and g5.
pub fn surface_restoring_forces_at_cf(
    h: &SurfaceHydrostatics,
    eta_cf: &Vector6<f64>,
) -> Vector6<f64> {
    let (z, phi, theta) = (eta_cf[2], eta_cf[3], eta_cf[4]);
    let (sp, cp) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let heave = h.rho_g * h.volume_change(z);
    let roll = h.rho_g * h.volume * h.gm_t;
    let pitch = h.rho_g * h.volume * h.gm_l;
    let product = -h.rho_g * h.waterplane.product_inertia;
    Vector6::new(
        -heave * st,
        heave * ct * sp,
        heave * ct * cp,
        roll * sp * ct * cp + product * theta,
        pitch * st * ct * cp + product * phi,
        h.rho_g * h.volume * (-h.gm_l * ct + h.gm_t) * sp * st,
    )
}

/// g(η) of a surface vessel about CO: the CF forces at the CF's own motion,
/// g_CO(η) = H(r)ᵀ g_CF(H(r) η) with r the CF from CO, so that ∂g/∂η at rest is
/// exactly [`surface_restoring_matrix`].
pub fn surface_restoring_forces(h: &SurfaceHydrostatics, eta: &Vector6<f64>) -> Vector6<f64> {
    let t = transport(&h.centre_of_flotation());
    t.transpose() * surface_restoring_forces_at_cf(h, &(t * eta))
}

/// The waterplane behind a restoring matrix about CO in BODY axes whose gravity
/// terms use the weight W (a WAMIT run's): A = G33/ρg, LCF = −G35/G33,
/// TCF = G34/G33, and from G44 = ρg∬y²dA + W z_g − ρg∇z_b (likewise G55 with
/// ∬x²dA) and G45 = −ρg∬xy dA the second moments, moved to the CF (reference §3).
pub fn waterplane_from_restoring_matrix(
    g: &Matrix6<f64>,
    rho_g: f64,
    volume: f64,
    weight: f64,
    cg: &Vector3<f64>,
    cb: &Vector3<f64>,
) -> Waterplane {
    let area = g[(2, 2)] / rho_g;
    let gravity = weight * cg.z - rho_g * volume * cb.z;
    Waterplane::from_moments_about_co(
        area,
        -g[(2, 4)] / rho_g,
        g[(2, 3)] / rho_g,
        (g[(4, 4)] - gravity) / rho_g,
        (g[(3, 3)] - gravity) / rho_g,
        -g[(3, 4)] / rho_g,
    )
}

/// The §3 description of a surface vessel: its waterplane and its GM.
pub fn surface_hydrostatics(vessel: &Vessel) -> Result<SurfaceHydrostatics, PhysicsError> {
    let waterplane = vessel
        .waterplane
        .ok_or_else(|| PhysicsError::InvalidValue {
            what: "waterplane".into(),
            expected: "a waterplane (area, outline, coefficients or rectangle) for G33".into(),
            got: "none".into(),
        })?;
    let gm = metacentric_heights(vessel)?;
    Ok(SurfaceHydrostatics {
        rho_g: vessel.rho_g(),
        volume: vessel.volume,
        waterplane,
        gm_t: gm.gm_t,
        gm_l: gm.gm_l,
        area_table: vessel.area_table.clone(),
    })
}

/// The linear restoring matrix G about CO of any vessel: a hydrodynamic code's
/// matrix when the vessel carries one, else reference §2 or §3.
pub fn restoring_matrix(vessel: &Vessel) -> Result<Matrix6<f64>, PhysicsError> {
    if let Some(g) = vessel.restoring_matrix {
        return Ok(g);
    }
    match vessel.kind {
        Kind::Underwater => Ok(underwater_restoring_matrix(
            vessel.weight(),
            vessel.buoyancy(),
            &vessel.centre_of_gravity,
            &underwater_centre_of_buoyancy(vessel)?,
        )),
        Kind::Surface => Ok(surface_restoring_matrix(&surface_hydrostatics(vessel)?)),
    }
}

/// g(η) about CO of any vessel at heave z, roll φ and pitch θ (rad).
pub fn restoring_forces(vessel: &Vessel, eta: &Vector6<f64>) -> Result<Vector6<f64>, PhysicsError> {
    match vessel.kind {
        Kind::Underwater => Ok(underwater_restoring_forces(
            vessel.weight(),
            vessel.buoyancy(),
            &vessel.centre_of_gravity,
            &underwater_centre_of_buoyancy(vessel)?,
            eta[3],
            eta[4],
        )),
        Kind::Surface => Ok(surface_restoring_forces(
            &surface_hydrostatics(vessel)?,
            eta,
        )),
    }
}

/// g(η) about CO at heave z and the attitude of the rotation matrix R (BODY →
/// NED), the form that also takes a unit quaternion (reference §2): for an
/// underwater vehicle with k = [R31, R32, R33] (the third row, gravity's
/// direction in BODY axes) and m = W r_g − B r_b,
/// g = [−(W − B) k, −m × k]; for a surface vessel the §3 formulas at
/// φ = atan2(R32, R33), θ = −asin R31. Yaw does not enter.
pub fn restoring_forces_rotated(
    vessel: &Vessel,
    z: f64,
    r: &nalgebra::Matrix3<f64>,
) -> Result<Vector6<f64>, PhysicsError> {
    match vessel.kind {
        Kind::Underwater => {
            let k = Vector3::new(r[(2, 0)], r[(2, 1)], r[(2, 2)]);
            let net = vessel.weight() - vessel.buoyancy();
            let m = vessel.centre_of_gravity * vessel.weight()
                - underwater_centre_of_buoyancy(vessel)? * vessel.buoyancy();
            let force = -k * net;
            let moment = -m.cross(&k);
            Ok(Vector6::new(
                force.x, force.y, force.z, moment.x, moment.y, moment.z,
            ))
        }
        Kind::Surface => {
            let (phi, theta) = crate::physics::frames::roll_pitch_of(r);
            restoring_forces(vessel, &Vector6::new(0.0, 0.0, z, phi, theta, 0.0))
        }
    }
}

fn underwater_centre_of_buoyancy(vessel: &Vessel) -> Result<Vector3<f64>, PhysicsError> {
    vessel
        .centre_of_buoyancy
        .ok_or_else(|| PhysicsError::InvalidValue {
            what: "buoyancy".into(),
            expected: "the centre of buoyancy r_b of the underwater vehicle".into(),
            got: "none".into(),
        })
}

/// An attitude for g(η): heave z (m, down) with roll and pitch (rad), or
/// with a rotation matrix (BODY → NED).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Attitude {
    Angles {
        z: f64,
        phi: f64,
        theta: f64,
    },
    Rotated {
        z: f64,
        rotation: nalgebra::Matrix3<f64>,
    },
}

/// What `hydro restoring` computes: G about a point, g(η) moved to it at an
/// attitude, and the ballast vector of the tanks' current filling.
#[derive(Debug, Clone, PartialEq)]
pub struct RestoringAtPoint {
    /// G about the point, G_P = H(−r)ᵀ G_CO H(−r) (reference §3).
    pub matrix: Matrix6<f64>,
    /// g(η) about the point, τ_P = H(−r)ᵀ τ_CO, with the attitude's (z, φ, θ).
    pub forces: Option<(Vector6<f64>, [f64; 3])>,
    /// g_o of the tanks' current filling (reference §6), when there are tanks.
    pub ballast: Option<Vector6<f64>>,
}

/// G of `vessel` about the point at `point` from CO, and at `attitude` its
/// g(η) about the same point (generalized forces move like G's columns):
/// [`restoring_matrix`], [`restoring_forces`] or [`restoring_forces_rotated`],
/// and [`crate::physics::loading::ballast::ballast_forces`].
pub fn restoring_at_point(
    vessel: &Vessel,
    point: &Vector3<f64>,
    attitude: Option<Attitude>,
) -> Result<RestoringAtPoint, PhysicsError> {
    let g_co = restoring_matrix(vessel)?;
    let forces = match attitude {
        None => None,
        Some(Attitude::Angles { z, phi, theta }) => Some((
            restoring_forces(vessel, &Vector6::new(0.0, 0.0, z, phi, theta, 0.0))?,
            [z, phi, theta],
        )),
        Some(Attitude::Rotated { z, rotation }) => {
            let (phi, theta) = crate::physics::frames::roll_pitch_of(&rotation);
            Some((
                restoring_forces_rotated(vessel, z, &rotation)?,
                [z, phi, theta],
            ))
        }
    };
    let h = transport(&(-point));
    Ok(RestoringAtPoint {
        matrix: crate::physics::frames::matrix_about_point(&g_co, point),
        forces: forces.map(|(f, eta)| (h.transpose() * f, eta)),
        ballast: (!vessel.tanks.is_empty()).then(|| {
            crate::physics::loading::ballast::ballast_forces(&vessel.tanks, vessel.environment.g)
        }),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn underwater_check_vector_of_the_reference() {
        // Reference §2: W = 1000 N, B = 1100 N, r_g = [0.1, 0.02, 0.3], r_b = 0.
        let g = underwater_restoring_forces(
            1000.0,
            1100.0,
            &Vector3::new(0.1, 0.02, 0.3),
            &Vector3::zeros(),
            0.1,
            0.05,
        );
        let expected = [
            -4.997917, 9.970865, 99.376067, 10.037382, 114.369818, -10.970448,
        ];
        for (i, e) in expected.iter().enumerate() {
            assert!((g[i] - e).abs() < 5e-6, "g{} = {} vs {}", i + 1, g[i], e);
        }
    }

    #[test]
    fn neutrally_buoyant_vertical_line_gives_diagonal_g() {
        let w = 5000.0;
        let g = underwater_restoring_matrix(
            w,
            w,
            &Vector3::new(0.2, 0.0, 0.05),
            &Vector3::new(0.2, 0.0, 0.0),
        );
        let mut expected = Matrix6::zeros();
        expected[(3, 3)] = 0.05 * w;
        expected[(4, 4)] = 0.05 * w;
        assert!((g - expected).norm() < 1e-9);
    }
}
