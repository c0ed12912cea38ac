//! Reference points and axes: the skew-symmetric matrix, the transport matrix H(r),
//! moving 6×6 matrices between points, and WAMIT to BODY axes (reference §3).
//!
//! A mass at the origin seen from 2 m aft: the surge force of a unit yaw
//! acceleration is zero, the sway force m·2:
//!
//! ```
//! use hydro::physics::frames::matrix_about_point;
//! use hydro::physics::{Matrix6, Vector3};
//!
//! let m = Matrix6::from_diagonal(&nalgebra::Vector6::new(1.0, 1.0, 1.0, 0.0, 0.0, 0.0));
//! let about = matrix_about_point(&m, &Vector3::new(-2.0, 0.0, 0.0));
//! assert!((about[(1, 5)].abs() - 2.0).abs() < 1e-12);
//! assert!((about[(5, 5)] - 4.0).abs() < 1e-12); // m r²
//! ```

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// The skew-symmetric matrix S(a) with S(a) b = a × b.
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// The transport matrix H(r) = [[I, S(r)ᵀ], [0, I]] (reference §3, Fossen's `Hmtrx`).
///
/// For small motions η_P = H(r) η_CO, where P lies at r from CO.
pub fn transport(r: &Vector3<f64>) -> Matrix6<f64> {
    let mut h = Matrix6::identity();
    h.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&skew(r).transpose());
    h
}

/// A matrix given about CO, expressed about the point P at r from CO:
/// X_P = H(−r)ᵀ X_CO H(−r) (reference §3). Works for mass, damping and stiffness.
pub fn matrix_about_point(x_co: &Matrix6<f64>, r: &Vector3<f64>) -> Matrix6<f64> {
    let h = transport(&(-r));
    h.transpose() * x_co * h
}

/// A matrix given about the point P at r from CO, expressed about CO:
/// X_CO = H(r)ᵀ X_P H(r) (reference §3).
pub fn matrix_about_origin(x_p: &Matrix6<f64>, r: &Vector3<f64>) -> Matrix6<f64> {
    let h = transport(r);
    h.transpose() * x_p * h
}

/// WAMIT axes (z up, y to port) to BODY axes: X_body = T X_wamit T with
/// T = diag(1, −1, −1, 1, −1, −1) (reference §3). The map is its own inverse.
pub fn wamit_to_body(x: &Matrix6<f64>) -> Matrix6<f64> {
    let t = Matrix6::from_diagonal(&wamit_axes_signs());
    t * x * t
}

/// The signs of T = diag(1, −1, −1, 1, −1, −1), also for vectors and points.
pub fn wamit_axes_signs() -> Vector6<f64> {
    Vector6::new(1.0, -1.0, -1.0, 1.0, -1.0, -1.0)
}

/// ShipX/VERES axes (x aft, y to starboard, z up, origin on the waterline
/// above the CG) to BODY axes: X_body = T X_veres T with T = diag(−1, 1, −1,
/// −1, 1, −1) (MSS `veres2vessel`). The map is its own inverse.
pub fn veres_to_body(x: &Matrix6<f64>) -> Matrix6<f64> {
    let t = Matrix6::from_diagonal(&Vector6::new(-1.0, 1.0, -1.0, -1.0, 1.0, -1.0));
    t * x * t
}

/// A point in WAMIT axes (z up, y to port) in BODY axes.
pub fn wamit_point_to_body(p: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(p.x, -p.y, -p.z)
}

/// The rotation matrix BODY → NED of the zyx Euler angles φ, θ, ψ (Fossen's
/// R(Θ) = R_z(ψ) R_y(θ) R_x(φ), eq. 2.18).
pub fn rotation_from_euler(phi: f64, theta: f64, psi: f64) -> Matrix3<f64> {
    let (sp, cp) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let (ss, cs) = psi.sin_cos();
    Matrix3::new(
        cs * ct,
        -ss * cp + cs * st * sp,
        ss * sp + cs * cp * st,
        ss * ct,
        cs * cp + sp * st * ss,
        -cs * sp + st * ss * cp,
        -st,
        ct * sp,
        ct * cp,
    )
}

/// The rotation matrix of a unit quaternion q = [η, ε₁, ε₂, ε₃] (scalar first;
/// Fossen's R(q), eq. 2.72): R = I₃ + 2η S(ε) + 2 S(ε)².
pub fn rotation_from_quaternion(q: &[f64; 4]) -> Matrix3<f64> {
    let eps = Vector3::new(q[1], q[2], q[3]);
    let s = skew(&eps);
    Matrix3::identity() + s * (2.0 * q[0]) + s * s * 2.0
}

/// The zyx Euler angles (φ, θ, ψ) of a rotation matrix (rad), θ within ±90°:
/// the inverse of [`rotation_from_euler`].
pub fn euler_of(r: &Matrix3<f64>) -> (f64, f64, f64) {
    let (phi, theta) = roll_pitch_of(r);
    (phi, theta, r[(1, 0)].atan2(r[(0, 0)]))
}

/// Roll φ and pitch θ of a rotation matrix (rad), from its third row
/// [R31, R32, R33] = [−sθ, cθ sφ, cθ cφ]; θ within ±90°.
pub fn roll_pitch_of(r: &Matrix3<f64>) -> (f64, f64) {
    (
        r[(2, 1)].atan2(r[(2, 2)]),
        (-r[(2, 0)]).clamp(-1.0, 1.0).asin(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quaternion_and_euler_give_one_rotation() {
        // q from zyx Euler angles by the standard half-angle formula.
        let (phi, theta, psi) = (0.3_f64, -0.7_f64, 2.1_f64);
        let (sr, cr) = (phi / 2.0).sin_cos();
        let (sp, cp) = (theta / 2.0).sin_cos();
        let (sy, cy) = (psi / 2.0).sin_cos();
        let q = [
            cr * cp * cy + sr * sp * sy,
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
        ];
        let (a, b) = (
            rotation_from_quaternion(&q),
            rotation_from_euler(phi, theta, psi),
        );
        assert!((a - b).norm() < 1e-14, "{a} vs {b}");
        assert!((a * a.transpose() - Matrix3::identity()).norm() < 1e-14);
        let (p, t) = roll_pitch_of(&a);
        assert!((p - phi).abs() < 1e-14 && (t - theta).abs() < 1e-14);
        let (_, _, y) = euler_of(&a);
        assert!((y - psi).abs() < 1e-14);
    }

    #[test]
    fn skew_is_cross_product() {
        let a = Vector3::new(1.0, -2.0, 0.5);
        let b = Vector3::new(0.3, 4.0, -1.0);
        assert!((skew(&a) * b - a.cross(&b)).norm() < 1e-15);
    }

    #[test]
    fn transport_inverse_is_negated_offset() {
        let r = Vector3::new(-3.1, 0.4, 2.0);
        let product = transport(&r) * transport(&(-r));
        assert!((product - Matrix6::identity()).norm() < 1e-14);
    }

    #[test]
    fn moving_there_and_back_is_identity() {
        let mut x = Matrix6::from_fn(|i, j| ((i * 7 + j * 3) % 11) as f64 - 5.0);
        x = x + x.transpose();
        let r = Vector3::new(12.0, -1.5, 3.0);
        let back = matrix_about_origin(&matrix_about_point(&x, &r), &r);
        assert!((back - x).norm() < 1e-9 * x.norm());
    }

    #[test]
    fn rigid_body_mass_about_cg_moves_to_parallel_axis_terms() {
        // A point mass m at r_g: about CG M = diag(m, m, m, 0, 0, 0); about CO the
        // inertia block must be m (|r|² I − r rᵀ) (parallel-axis theorem) and the
        // coupling m S(r_g)ᵀ.
        let m = 2.0;
        let rg = Vector3::new(1.0, 2.0, -0.5);
        let mut m_cg = Matrix6::zeros();
        m_cg.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * m));
        let m_co = matrix_about_origin(&m_cg, &rg);
        let inertia = (Matrix3::identity() * rg.norm_squared() - rg * rg.transpose()) * m;
        assert!((m_co.fixed_view::<3, 3>(3, 3) - inertia).norm() < 1e-12);
        let coupling = -skew(&rg) * m;
        assert!((m_co.fixed_view::<3, 3>(0, 3) - coupling).norm() < 1e-12);
    }
}
