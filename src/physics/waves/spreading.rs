//! Directional spreading of a short-crested sea: the cos-2s distribution
//! of the waves' directions θ about the mean (Longuet-Higgins, Cartwright
//! and Smith 1963; Mitsuyasu et al. 1975; DNV-RP-C205 §3.5.8 writes it in
//! cos^n form), S(ω, θ) = S(ω) D(θ) with
//!
//! D(θ) = Γ(s + 1) / (2√π Γ(s + ½)) cos^{2s}(θ/2), −π < θ ≤ π,
//!
//! whose integral over the circle is 1. Its moments are
//! E[cos nθ] = Γ(s + 1)² / (Γ(s + 1 − n) Γ(s + 1 + n)): s/(s + 1) for n = 1.
//!
//! The directions are taken every 1° round the circle: cos^{2s}(θ/2) =
//! ((1 + cos θ)/2)^s is a trigonometric polynomial of degree s for a whole
//! s, which the periodic trapezoidal rule on 360 points integrates exactly
//! for s < 360.
//!
//! ```
//! use hydro::physics::waves::spreading::cos_2s;
//!
//! let d = cos_2s(2.0).unwrap();
//! let total: f64 = d.iter().map(|(_, w)| w).sum();
//! assert!((total - 1.0).abs() < 1e-12);
//! // E[cos θ] = s/(s + 1).
//! let mean_cos: f64 = d.iter().map(|(t, w)| t.cos() * w).sum();
//! assert!((mean_cos - 2.0 / 3.0).abs() < 1e-12);
//! ```

use crate::physics::PhysicsError;

/// Directions of the quadrature round the circle.
const DIRECTIONS: usize = 360;

/// The largest spreading exponent: D's width, about 2/√s rad, stays over
/// six of the quadrature's 1° steps.
pub const LARGEST_S: f64 = 300.0;

/// The directions θ (rad, from the mean, −π < θ ≤ π) and their weights
/// D(θ) Δθ of the cos-2s distribution of exponent `s`, leaving out those
/// under 1e-12 of the largest.
pub fn cos_2s(s: f64) -> Result<Vec<(f64, f64)>, PhysicsError> {
    if !(s.is_finite() && s > 0.0 && s <= LARGEST_S) {
        return Err(PhysicsError::InvalidValue {
            what: "spreading exponent s".into(),
            expected: format!("a number above 0 and at most {LARGEST_S}"),
            got: format!("{s}"),
        });
    }
    let ln_c =
        libm::lgamma(s + 1.0) - libm::lgamma(s + 0.5) - (2.0 * std::f64::consts::PI.sqrt()).ln();
    let step = 2.0 * std::f64::consts::PI / DIRECTIONS as f64;
    let weights: Vec<(f64, f64)> = (0..DIRECTIONS)
        .map(|j| {
            let theta = -std::f64::consts::PI + (j + 1) as f64 * step;
            let c = (theta / 2.0).cos().abs();
            let w = if c > 0.0 {
                (ln_c + 2.0 * s * c.ln()).exp() * step
            } else {
                0.0
            };
            (theta, w)
        })
        .collect();
    let largest = weights.iter().map(|w| w.1).fold(0.0, f64::max);
    Ok(weights
        .into_iter()
        .filter(|w| w.1 >= 1e-12 * largest)
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_moments_are_the_closed_forms() {
        // E[cos nθ] = Γ(s+1)²/(Γ(s+1−n)Γ(s+1+n)), for whole and fractional s.
        for s in [1.0, 2.0, 7.0, 15.0, 2.5] {
            let d = cos_2s(s).unwrap();
            for n in [0.0, 1.0, 2.0] {
                let ours: f64 = d.iter().map(|(t, w)| (n * t).cos() * w).sum();
                let exact = (2.0 * libm::lgamma(s + 1.0)
                    - libm::lgamma(s + 1.0 - n)
                    - libm::lgamma(s + 1.0 + n))
                .exp();
                // Γ(s + 1 − n) changes sign below 0: not reached here.
                assert!(
                    (ours - exact).abs() < 1e-10,
                    "s {s}, n {n}: {ours} vs {exact}"
                );
            }
        }
        assert!(cos_2s(0.0).is_err() && cos_2s(f64::NAN).is_err() && cos_2s(400.0).is_err());
    }
}
