//! Linear algebra that always ends: nalgebra's decompositions run until they
//! converge unless told otherwise, and a NaN never converges. Every solver here
//! checks its input is finite and bounds its iterations.
//!
//! A NaN is refused at once instead of iterating for ever; a wide matrix's
//! pseudo-inverse is a right inverse:
//!
//! ```
//! use hydro::physics::linalg::{eigenvalues, pseudo_inverse};
//! use nalgebra::DMatrix;
//!
//! let m = DMatrix::from_row_slice(2, 3, &[1.0, 2.0, 3.0, -1.0, 0.5, 4.0]);
//! let p = pseudo_inverse("m", &m, 1e-12).unwrap();
//! assert!((&m * &p - DMatrix::identity(2, 2)).norm() < 1e-12);
//! let broken = DMatrix::from_row_slice(2, 2, &[f64::NAN, 0.0, 0.0, 1.0]);
//! assert!(eigenvalues("broken", &broken).is_err());
//! ```

use super::PhysicsError;
use nalgebra::{DMatrix, SVD, Schur};

/// Iterations allowed to the QR sweeps of Schur and SVD: they need a few per
/// eigenvalue on matrices of the sizes used here (at most a few hundred rows).
const MAX_SWEEPS: usize = 10_000;

/// An error unless every entry of `m` is finite.
pub fn ensure_finite(what: &str, m: &DMatrix<f64>) -> Result<(), PhysicsError> {
    if m.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(PhysicsError::NonFinite(what.to_string()))
    }
}

/// The eigenvalues of a real square matrix (real Schur form, bounded sweeps),
/// as (real part, imaginary part) pairs.
pub fn eigenvalues(what: &str, m: &DMatrix<f64>) -> Result<Vec<(f64, f64)>, PhysicsError> {
    ensure_finite(what, m)?;
    let schur = Schur::try_new(m.clone(), f64::EPSILON, MAX_SWEEPS).ok_or_else(|| {
        PhysicsError::Singular(format!("{what}: the eigenvalue iteration did not converge"))
    })?;
    Ok(schur
        .complex_eigenvalues()
        .iter()
        .map(|c| (c.re, c.im))
        .collect())
}

/// The singular value decomposition M = U Σ Vᵀ, both U and Vᵀ, with bounded
/// sweeps and checked: nalgebra 0.35's iteration can end on a decomposition
/// that does not recompose M when a singular value is zero (3 × 4 and 3 × 5
/// ballast matrices of rank 2 did, off by 9e-4 and 0.7 of their norm, at its
/// default threshold 5ε and at ε; at 1e-14 both were right). Thresholds from
/// 5ε up to 1e-12 are tried, each on M and on Mᵀ, and the first
/// decomposition whose U Σ Vᵀ is M to 1e-7 of its norm is kept (nalgebra's
/// own 3 × 3 path, through AᵀA, recomposes a rank-2 matrix to 5e-9); none is
/// an error, not an answer.
pub fn svd(
    what: &str,
    m: &DMatrix<f64>,
) -> Result<SVD<f64, nalgebra::Dyn, nalgebra::Dyn>, PhysicsError> {
    ensure_finite(what, m)?;
    let scale = m.norm().max(f64::MIN_POSITIVE);
    let recomposes = |d: &SVD<f64, nalgebra::Dyn, nalgebra::Dyn>, target: &DMatrix<f64>| {
        d.clone()
            .recompose()
            .is_ok_and(|r| (r - target).norm() <= 1e-7 * scale)
    };
    let t = m.transpose();
    for threshold in [5.0 * f64::EPSILON, 1e-14, 1e-13, 1e-12] {
        if let Some(d) = SVD::try_new(m.clone(), true, true, threshold, MAX_SWEEPS)
            && recomposes(&d, m)
        {
            return Ok(d);
        }
        if let Some(d) = SVD::try_new(t.clone(), true, true, threshold, MAX_SWEEPS)
            && recomposes(&d, &t)
        {
            // M = (U Σ Vᵀ)ᵀ = V Σ Uᵀ.
            return Ok(SVD {
                u: d.v_t.map(|v| v.transpose()),
                v_t: d.u.map(|u| u.transpose()),
                singular_values: d.singular_values,
            });
        }
    }
    Err(PhysicsError::Singular(format!(
        "{what}: the singular value decomposition did not converge to one that recomposes the matrix"
    )))
}

/// The `count` unit vectors v that minimise |m v| (the right singular vectors
/// of the smallest singular values): a basis of the null space of a matrix
/// whose null space has that dimension. Smallest first.
pub fn null_vectors(
    what: &str,
    m: &DMatrix<f64>,
    count: usize,
) -> Result<Vec<nalgebra::DVector<f64>>, PhysicsError> {
    let svd = svd(what, m)?;
    let v_t = svd
        .v_t
        .ok_or_else(|| PhysicsError::Singular(format!("{what}: no singular vectors")))?;
    let mut order: Vec<usize> = (0..svd.singular_values.len()).collect();
    order.sort_by(|&a, &b| svd.singular_values[a].total_cmp(&svd.singular_values[b]));
    Ok(order
        .into_iter()
        .take(count.max(1))
        .map(|i| v_t.row(i).transpose())
        .collect())
}

/// The Moore–Penrose pseudo-inverse, singular values below `eps` times the
/// largest treated as zero (SVD with bounded sweeps).
pub fn pseudo_inverse(
    what: &str,
    m: &DMatrix<f64>,
    eps: f64,
) -> Result<DMatrix<f64>, PhysicsError> {
    ensure_finite(what, m)?;
    let svd = svd(what, m)?;
    let largest = svd.singular_values.max();
    svd.pseudo_inverse(eps * largest.max(f64::MIN_POSITIVE))
        .map_err(|e| PhysicsError::Singular(format!("{what}: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_decomposition_that_does_not_recompose_is_not_kept() {
        // A 3 × 4 ballast matrix of rank 2 (four tanks on one line, rows
        // weighted to unit norm) on which nalgebra's SVD at its default
        // threshold recomposes the matrix only to 9e-4.
        let a = DMatrix::from_column_slice(
            3,
            4,
            &[
                0.49999999999999994,
                0.4725274404114776,
                -0.07396506615123828,
                0.49999999999999994,
                -0.21052336108872688,
                -0.7288198476908214,
                0.49999999999999994,
                -0.09336185277806046,
                -0.6164947120477349,
                0.49999999999999994,
                0.8506945967501679,
                0.2885915255483973,
            ],
        );
        let d = svd("a", &a).unwrap();
        assert!((d.clone().recompose().unwrap() - &a).norm() <= 1e-11 * a.norm());
        // The pseudo-inverse is then a Moore–Penrose inverse: A A⁺ A = A.
        let p = pseudo_inverse("a", &a, 1e-9).unwrap();
        assert!((&a * &p * &a - &a).norm() <= 1e-11 * a.norm());
        assert!((&p * &a * &p - &p).norm() <= 1e-11 * p.norm());
    }

    #[test]
    fn nan_is_refused_not_iterated() {
        let m = DMatrix::from_row_slice(2, 2, &[1.0, f64::NAN, 0.0, 1.0]);
        assert!(matches!(
            eigenvalues("m", &m),
            Err(PhysicsError::NonFinite(_))
        ));
        assert!(matches!(
            null_vectors("m", &m, 1),
            Err(PhysicsError::NonFinite(_))
        ));
        assert!(pseudo_inverse("m", &m, 1e-12).is_err());
    }

    #[test]
    fn eigenvalues_of_a_rotation_are_complex() {
        let m = DMatrix::from_row_slice(2, 2, &[0.0, -1.0, 1.0, 0.0]);
        let mut e = eigenvalues("m", &m).unwrap();
        e.sort_by(|a, b| a.1.total_cmp(&b.1));
        assert!((e[0].1 + 1.0).abs() < 1e-15 && (e[1].1 - 1.0).abs() < 1e-15);
    }

    #[test]
    fn pseudo_inverse_of_a_wide_matrix_is_a_right_inverse() {
        let m = DMatrix::from_row_slice(2, 3, &[1.0, 2.0, 3.0, -1.0, 0.5, 4.0]);
        let p = pseudo_inverse("m", &m, 1e-12).unwrap();
        assert!((&m * &p - DMatrix::identity(2, 2)).norm() < 1e-12);
    }
}
