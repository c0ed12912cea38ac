//! Linear algebra that always ends: nalgebra's decompositions run until they
//! converge unless told otherwise, and a NaN never converges. Every solver here
//! checks its input is finite and bounds its iterations.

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

/// The `count` unit vectors v that minimise |m v| (the right singular vectors
/// of the smallest singular values): a basis of the null space of a matrix
/// whose null space has that dimension. Smallest first.
pub fn null_vectors(
    what: &str,
    m: &DMatrix<f64>,
    count: usize,
) -> Result<Vec<nalgebra::DVector<f64>>, PhysicsError> {
    ensure_finite(what, m)?;
    let svd = SVD::try_new(m.clone(), false, true, f64::EPSILON, MAX_SWEEPS).ok_or_else(|| {
        PhysicsError::Singular(format!(
            "{what}: the singular value iteration did not converge"
        ))
    })?;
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
    let svd = SVD::try_new(m.clone(), true, true, f64::EPSILON, MAX_SWEEPS).ok_or_else(|| {
        PhysicsError::Singular(format!(
            "{what}: the singular value iteration did not converge"
        ))
    })?;
    let largest = svd.singular_values.max();
    svd.pseudo_inverse(eps * largest.max(f64::MIN_POSITIVE))
        .map_err(|e| PhysicsError::Singular(format!("{what}: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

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
