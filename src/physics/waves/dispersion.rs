//! The linear dispersion relation of surface gravity waves, ω² = g k tanh(k h)
//! (Faltinsen 1990, eq. 2.3; deep water, h → ∞: ω² = g k), the wave number a
//! phase reference moves with.
//!
//! ```
//! use hydro::physics::waves::wave_number;
//!
//! // Deep water: k = ω²/g.
//! assert!((wave_number(1.0, 9.81, None).unwrap() - 1.0 / 9.81).abs() < 1e-15);
//! // Shallow water, k h ≪ 1: ω ≈ k √(g h).
//! let k = wave_number(0.01, 9.81, Some(10.0)).unwrap();
//! assert!((0.01 / k / (9.81f64 * 10.0).sqrt() - 1.0).abs() < 1e-4);
//! ```

use crate::physics::PhysicsError;

/// k (rad/m) with ω² = g k tanh(k h) for ω > 0, g > 0 and the depth h > 0
/// (`None`: infinite). Newton's method from the deep-water value, which the
/// root never exceeds; at most 100 steps.
pub fn wave_number(omega: f64, g: f64, depth: Option<f64>) -> Result<f64, PhysicsError> {
    let positive = |v: f64, what: &str| {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(PhysicsError::InvalidValue {
                what: what.into(),
                expected: "a positive finite number".into(),
                got: v.to_string(),
            })
        }
    };
    let (omega, g) = (positive(omega, "ω")?, positive(g, "g")?);
    let deep = omega * omega / g;
    let Some(h) = depth else {
        return Ok(deep);
    };
    let h = positive(h, "the water depth")?;
    // f(k) = g k tanh(kh) − ω² is increasing and convex in k > 0; from the
    // shallow-water value (an upper bound), Newton's steps fall monotonically.
    let mut k = deep.max(omega / (g * h).sqrt());
    for _ in 0..100 {
        let t = (k * h).tanh();
        let f = g * k * t - omega * omega;
        let df = g * t + g * k * h * (1.0 - t * t);
        let next = k - f / df;
        if (next - k).abs() <= 1e-15 * k {
            return Ok(next);
        }
        k = next;
    }
    Err(PhysicsError::NoSolution(format!(
        "the wave number at ω = {omega} rad/s in {h} m of water did not converge in 100 steps"
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_root_satisfies_the_relation_over_shallow_to_deep_water() {
        for &h in &[0.5, 5.0, 50.0, 500.0] {
            for &omega in &[0.05, 0.3, 1.0, 3.0] {
                let k = wave_number(omega, 9.81, Some(h)).unwrap();
                let residual = 9.81 * k * (k * h).tanh() / (omega * omega) - 1.0;
                assert!(residual.abs() < 1e-13, "h {h} ω {omega}: {residual}");
            }
        }
    }

    #[test]
    fn bad_values_are_refused() {
        assert!(wave_number(0.0, 9.81, None).is_err());
        assert!(wave_number(1.0, 9.81, Some(f64::NAN)).is_err());
        assert!(wave_number(1.0, -1.0, None).is_err());
    }
}
