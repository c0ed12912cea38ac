//! The damped eigenproblem of reference §5 (slide 19), (G − ω² M + jω D) a = 0
//! with D = B + B_V + K_d and G = C + K_p, solved as the quadratic eigenvalue
//! problem (λ² M + λ D + G) x = 0 in its state-space companion form.
//!
//! One DOF, m = 2, k = 8 (ω_n = 2 rad/s) and d = 2ζω_n m with ζ = 0.1: λ =
//! −ζω_n ± jω_n √(1 − ζ²):
//!
//! ```
//! use hydro::physics::motion::damped_modes::quadratic_eigenvalues;
//! use nalgebra::DMatrix;
//!
//! let (m, k, zeta) = (2.0, 8.0, 0.1);
//! let omega = (k / m as f64).sqrt();
//! let d = 2.0 * zeta * omega * m;
//! let one = |v: f64| DMatrix::from_element(1, 1, v);
//! let lambdas = quadratic_eigenvalues(&one(m), &one(d), &one(k)).unwrap();
//! for (re, im) in lambdas {
//!     assert!((re + zeta * omega).abs() < 1e-12);
//!     assert!((im.abs() - omega * (1.0 - zeta * zeta).sqrt()).abs() < 1e-12);
//! }
//! ```

use crate::physics::PhysicsError;
use crate::physics::linalg;
use nalgebra::{DMatrix, Matrix6};

/// One damped mode: ω_n = |λ|, ζ = −Re λ / |λ|, T_d = 2π / Im λ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampedMode {
    pub omega_n: f64,
    pub damping_ratio: f64,
    pub damped_period: f64,
}

/// The eigenvalues λ of (λ² M + λ D + G) x = 0: those of the companion matrix
/// A = [[0, I], [−M⁻¹G, −M⁻¹D]] of the state-space form ẋ = A x, x = [η, η̇]
/// (2n of them, as (Re, Im) pairs). A DOF without a spring gives λ = 0 and a
/// real −d/m; an oscillating mode a pair −ζω_n ± jω_n √(1 − ζ²).
pub fn quadratic_eigenvalues(
    mass: &DMatrix<f64>,
    damping: &DMatrix<f64>,
    stiffness: &DMatrix<f64>,
) -> Result<Vec<(f64, f64)>, PhysicsError> {
    let n = mass.nrows();
    let inverse = mass
        .clone()
        .try_inverse()
        .ok_or_else(|| PhysicsError::Singular("the mass matrix M_RB + A is singular".into()))?;
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n))
        .copy_from(&DMatrix::identity(n, n));
    a.view_mut((n, 0), (n, n))
        .copy_from(&(-&inverse * stiffness));
    a.view_mut((n, n), (n, n)).copy_from(&(-&inverse * damping));
    linalg::eigenvalues("the damped eigenproblem's companion matrix", &a)
}

/// The damped mode of the 6-DOF problem at the frequency ω of an undamped
/// mode: M, D, G taken there, the oscillating eigenvalue (Im λ > 0) whose |λ|
/// is nearest ω. `None` when no oscillating eigenvalue lies within 50 % of ω
/// (the mode is overdamped).
pub fn damped_mode_near(
    mass: &Matrix6<f64>,
    damping: &Matrix6<f64>,
    stiffness: &Matrix6<f64>,
    omega: f64,
) -> Result<Option<DampedMode>, PhysicsError> {
    let dm = |m: &Matrix6<f64>| DMatrix::from_column_slice(6, 6, m.as_slice());
    let lambdas = quadratic_eigenvalues(&dm(mass), &dm(damping), &dm(stiffness))?;
    let nearest = lambdas
        .iter()
        .filter(|l| l.1 > 0.0)
        .map(|&(re, im)| (re, im, re.hypot(im)))
        .min_by(|a, b| (a.2 - omega).abs().total_cmp(&(b.2 - omega).abs()));
    Ok(nearest
        .filter(|l| (l.2 - omega).abs() <= 0.5 * omega)
        .map(|(re, im, modulus)| DampedMode {
            omega_n: modulus,
            damping_ratio: -re / modulus,
            damped_period: 2.0 * std::f64::consts::PI / im,
        }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_dof_eigenvalues_are_the_damped_oscillators() {
        // m ẍ + d ẋ + k x = 0: λ = −ζω₀ ± jω₀√(1 − ζ²), ω₀ = √(k/m), ζ = d/(2mω₀).
        for (m, d, k) in [(2.0, 0.3, 50.0), (1.0e6, 4.0e5, 3.0e7), (5.0, 0.0, 1.0)] {
            let l = quadratic_eigenvalues(
                &DMatrix::from_element(1, 1, m),
                &DMatrix::from_element(1, 1, d),
                &DMatrix::from_element(1, 1, k),
            )
            .unwrap();
            let w0 = (k / m).sqrt();
            let zeta = d / (2.0 * m * w0);
            let (re, im) = (-zeta * w0, w0 * (1.0 - zeta * zeta).sqrt());
            let mut got: Vec<(f64, f64)> = l.clone();
            got.sort_by(|a, b| a.1.total_cmp(&b.1));
            assert!(
                (got[0].0 - re).abs() <= 1e-12 * w0 && (got[0].1 + im).abs() <= 1e-12 * w0,
                "{l:?}"
            );
            assert!(
                (got[1].0 - re).abs() <= 1e-12 * w0 && (got[1].1 - im).abs() <= 1e-12 * w0,
                "{l:?}"
            );
        }
    }
}
