//! Gauss–Legendre rules, computed once: the nodes are the roots of the
//! Legendre polynomial P_n found by Newton's method from Tricomi's first
//! guess, the weights 2 / ((1 − x²) P_n′(x)²) (Abramowitz & Stegun 1964,
//! 25.4.29). An n-point rule integrates polynomials of degree 2n − 1 exactly.

use std::sync::OnceLock;

/// The points of the rule most integrals here use: with an interval no
/// longer than the distance from its ends to the integrand's nearest
/// singularity, 12 points reach round-off.
pub const POINTS: usize = 12;

/// The `n`-point rule on [−1, 1]: (node, weight) pairs, nodes increasing.
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut rule = Vec::with_capacity(n);
    for i in 0..n {
        // Tricomi's approximation to the i-th root from the top.
        let theta = std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5);
        let mut x = theta.cos();
        let mut derivative = 1.0;
        // Newton's method converges quadratically from this guess; 100 steps
        // bound it should round-off make it wander.
        for _ in 0..100 {
            let (p, dp) = legendre(n, x);
            derivative = dp;
            let step = p / dp;
            x -= step;
            if step.abs() <= 1e-16 * x.abs().max(1.0) {
                break;
            }
        }
        let (_, dp) = legendre(n, x);
        derivative = if dp.is_finite() { dp } else { derivative };
        rule.push((x, 2.0 / ((1.0 - x * x) * derivative * derivative)));
    }
    rule.reverse();
    rule
}

/// P_n(x) and P_n′(x) by the three-term recurrence.
fn legendre(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let k = k as f64;
        let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    let n = n as f64;
    (p1, n * (x * p1 - p0) / (x * x - 1.0))
}

/// The [`POINTS`]-point rule, computed on first use.
pub fn standard_rule() -> &'static [(f64, f64)] {
    static RULE: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    RULE.get_or_init(|| gauss_legendre(POINTS))
}

/// ∫ₐᵇ f by the [`POINTS`]-point rule.
pub fn integrate(a: f64, b: f64, mut f: impl FnMut(f64) -> f64) -> f64 {
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    half * standard_rule()
        .iter()
        .map(|(x, w)| w * f(mid + half * x))
        .sum::<f64>()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rules_integrate_polynomials_of_degree_2n_minus_1_exactly() {
        for n in [1, 2, 3, 7, 12, 20] {
            let rule = gauss_legendre(n);
            let sum: f64 = rule.iter().map(|(_, w)| w).sum();
            assert!((sum - 2.0).abs() < 1e-14, "n = {n}: weights sum to {sum}");
            for degree in 0..2 * n {
                let got: f64 = rule.iter().map(|(x, w)| w * x.powi(degree as i32)).sum();
                let exact = if degree % 2 == 1 {
                    0.0
                } else {
                    2.0 / (degree as f64 + 1.0)
                };
                assert!(
                    (got - exact).abs() < 1e-14,
                    "n = {n}, x^{degree}: {got} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn the_standard_rule_reaches_round_off_on_an_analytic_integrand() {
        // ∫₀¹ eˣ dx = e − 1.
        let got = integrate(0.0, 1.0, f64::exp);
        assert!((got - (std::f64::consts::E - 1.0)).abs() < 1e-15);
    }
}
