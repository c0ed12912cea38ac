//! The wave part of the deep-water Green function against a slow quadrature
//! of its defining integral, written here: F(X, Y) = PV ∫₀^∞ e^{−kY} J₀(kX)
//! / (k − 1) dk and ∂F/∂X = −PV ∫₀^∞ k e^{−kY} J₁(kX) / (k − 1) dk
//! (Wehausen & Laitone 1960, §13). The principal value is taken by
//! subtracting the integrand's value at the pole over [0, 2] (where
//! PV ∫₀² dk/(k − 1) = 0); the tail over [2, ∞) is summed in pieces of at
//! most half an oscillation until e^{−kY} has fallen below 1e-18, or, near
//! the surface where it does not, extrapolated by Wynn's ε-algorithm.
//! Tolerance: 1e-6 of F's own scale there, the larger of |F|, its local
//! field 1/d (d = √(X² + Y²)) and its ring wave's envelope π e^{−Y}/√(1 + X)
//! (F and F_X cross zero between the rings); for F_X, of |F_X|, 1/d² and
//! the same envelope.

use hydro::physics::bem::deep_water::{FAR, deep_water_term, exact_term};
use std::f64::consts::PI;

fn gauss(a: f64, b: f64, f: &dyn Fn(f64) -> f64) -> f64 {
    // 12-point Gauss–Legendre (A&S table 25.4), written out independently
    // of the library's rule.
    const X: [f64; 6] = [
        0.125_233_408_511_468_9,
        0.367_831_498_998_180_2,
        0.587_317_954_286_617_4,
        0.769_902_674_194_304_7,
        0.904_117_256_370_474_9,
        0.981_560_634_246_719_3,
    ];
    const W: [f64; 6] = [
        0.249_147_045_813_402_8,
        0.233_492_536_538_354_8,
        0.203_167_426_723_065_9,
        0.160_078_328_543_346_2,
        0.106_939_325_995_318_4,
        0.047_175_336_386_511_8,
    ];
    let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
    h * X
        .iter()
        .zip(W)
        .map(|(x, w)| w * (f(m + h * x) + f(m - h * x)))
        .sum::<f64>()
}

/// Wynn's ε-algorithm: the limit of a slowly converging sequence.
fn wynn(s: &[f64]) -> f64 {
    let n = s.len();
    let mut prev = vec![0.0; n + 1];
    let mut cur: Vec<f64> = s.to_vec();
    let mut best = *s.last().unwrap();
    for k in 1..n {
        let next: Vec<f64> = (0..cur.len() - 1)
            .map(|i| {
                let diff = cur[i + 1] - cur[i];
                let back = if k == 1 { 0.0 } else { prev[i + 1] };
                if diff == 0.0 {
                    f64::INFINITY
                } else {
                    back + 1.0 / diff
                }
            })
            .collect();
        if k % 2 == 0 && next.last().is_some_and(|v| v.is_finite()) {
            best = *next.last().unwrap();
        }
        if next.len() < 2 || next.iter().any(|v| !v.is_finite()) {
            break;
        }
        prev = cur;
        cur = next;
    }
    best
}

/// PV ∫₀^∞ g(k)/(k − 1) dk for g(k) = e^{−kY} b(kX) k^p.
fn principal_value(x: f64, y: f64, g: &dyn Fn(f64) -> f64) -> f64 {
    let g1 = g(1.0);
    let mut near = 0.0;
    let panels = 800;
    for i in 0..panels {
        let (a, b) = (
            2.0 * i as f64 / panels as f64,
            2.0 * (i + 1) as f64 / panels as f64,
        );
        near += gauss(a, b, &|k| (g(k) - g1) / (k - 1.0));
    }
    let mut piece = (PI / x).min(50.0);
    if y > 0.0 {
        piece = piece.min(4.0 / y);
    }
    let (mut k, mut sum) = (2.0, 0.0);
    let mut partial = Vec::new();
    for _ in 0..4000 {
        let step = piece / 16.0;
        for j in 0..16 {
            let a = k + j as f64 * step;
            sum += gauss(a, a + step, &|t| g(t) / (t - 1.0));
        }
        k += piece;
        partial.push(sum);
        if y > 0.0 && (-k * y).exp() < 1e-18 {
            return near + sum;
        }
    }
    near + wynn(&partial[partial.len() - 40..])
}

/// The scales of the tolerance: (F's, F_X's).
fn scales(x: f64, y: f64, f: f64, fx: f64) -> (f64, f64) {
    let d = x.hypot(y);
    let ring = PI * (-y).exp() / (1.0 + x).sqrt();
    (
        f.abs().max(1.0 / d).max(ring),
        fx.abs().max(1.0 / (d * d)).max(ring),
    )
}

fn reference(x: f64, y: f64) -> (f64, f64) {
    let f = principal_value(x, y, &|k| (-k * y).exp() * libm::j0(k * x));
    let fx = principal_value(x, y, &|k| -k * (-k * y).exp() * libm::j1(k * x));
    (f, fx)
}

#[test]
fn the_wave_term_matches_a_quadrature_of_its_defining_integral() {
    let xs: [f64; 12] = [
        0.0, 0.001, 0.1, 0.5, 1.0, 2.0, 3.3, 5.0, 10.0, 19.0, 23.9, 30.0,
    ];
    let ys: [f64; 10] = [0.0, 0.001, 0.1, 0.5, 1.0, 3.0, 8.0, 15.0, 23.0, 30.0];
    let mut worst: (f64, f64, f64) = (0.0, 0.0, 0.0);
    for &x in &xs {
        for &y in &ys {
            if x == 0.0 && y < 0.01 || x < 0.01 && y == 0.0 {
                continue; // the singular point and its log-dominated neighbourhood
            }
            let d = x.hypot(y);
            let (f, fx) = reference(x, y);
            let got = deep_water_term(x, y);
            let (scale, slope_scale) = scales(x, y, f, fx);
            let error = (got.value - f).abs() / scale;
            let slope_error = (got.d_dx - fx).abs() / slope_scale;
            assert!(
                error < 1e-6,
                "F({x}, {y}) = {} against the quadrature's {f}: {error:.2e} of its scale",
                got.value
            );
            assert!(
                slope_error < 1e-6,
                "F_X({x}, {y}) = {} against the quadrature's {fx}: {slope_error:.2e}",
                got.d_dx
            );
            worst.0 = worst.0.max(error);
            worst.1 = worst.1.max(slope_error);
            worst.2 = worst.2.max(d);
        }
    }
    eprintln!("worst: F {:.1e}, F_X {:.1e}", worst.0, worst.1);
}

#[test]
fn the_vertical_derivative_is_minus_one_over_d_minus_f() {
    // ∂F/∂Y = −1/d − F, checked by central differences of F itself (the
    // integrals evaluated anew: a table's derivative is an interpolant's).
    let deep_water_term = exact_term;
    for (x, y) in [
        (0.3, 0.2),
        (2.0, 1.0),
        (7.0, 0.05),
        (0.0, 4.0),
        (15.0, 12.0),
        (20.0, 16.0),
    ] {
        let h = 1e-5;
        let numeric =
            (deep_water_term(x, y + h).value - deep_water_term(x, y - h).value) / (2.0 * h);
        let d = f64::hypot(x, y);
        let identity = -1.0 / d - deep_water_term(x, y).value;
        assert!(
            (numeric - identity).abs() < 1e-6,
            "({x}, {y}): {numeric} vs {identity}"
        );
        let numeric_x = if x > h {
            (deep_water_term(x + h, y).value - deep_water_term(x - h, y).value) / (2.0 * h)
        } else {
            0.0
        };
        let slope = deep_water_term(x, y).d_dx;
        assert!(
            (numeric_x - slope).abs() < 1e-6,
            "F_X({x}, {y}): {numeric_x} vs {slope}"
        );
    }
}

#[test]
fn the_far_form_joins_the_near_form() {
    // Either side of d = FAR, at every angle, F and F_X are continuous
    // within the table's 1e-6 of their scale (1/d, 1/d²).
    for i in 0..=20 {
        let angle = 0.5 * PI * i as f64 / 20.0;
        let at = |d: f64| deep_water_term(d * angle.sin(), d * angle.cos());
        let (inner, outer) = (at(FAR * (1.0 - 1e-13)), at(FAR * (1.0 + 1e-13)));
        assert!(
            (inner.value - outer.value).abs() < 1e-6 * outer.value.abs().max(1.0 / FAR),
            "angle {angle}: {} vs {}",
            inner.value,
            outer.value
        );
        let slope_scale = outer.d_dx.abs().max(1.0 / (FAR * FAR));
        assert!(
            (inner.d_dx - outer.d_dx).abs() < 1e-6 * slope_scale,
            "angle {angle}: slopes {} vs {}",
            inner.d_dx,
            outer.d_dx
        );
    }
}

#[test]
fn the_table_interpolates_the_exact_evaluation() {
    // 20 000 points spread over the table's quarter disc (a fixed
    // low-discrepancy sequence), the table against the integrals evaluated
    // anew, 1e-6 of the scales.
    let golden = (5f64.sqrt() - 1.0) / 2.0;
    let mut worst = (0.0f64, 0.0f64);
    for i in 0..20_000 {
        // d from 1e-3 (the polar table near the image) to FAR.
        let r = 1e-3 + (FAR - 1e-3) * ((i as f64 + 0.5) / 20_000.0).powi(2);
        let angle = 0.5 * PI * ((i as f64 * golden) % 1.0);
        let (x, y) = (r * angle.sin(), r * angle.cos());
        let (fast, exact) = (deep_water_term(x, y), exact_term(x, y));
        let (scale, slope_scale) = scales(x, y, exact.value, exact.d_dx);
        let e = (fast.value - exact.value).abs() / scale;
        let es = (fast.d_dx - exact.d_dx).abs() / slope_scale;
        assert!(
            e < 1e-6,
            "F({x}, {y}): table {} vs {}: {e:.1e}",
            fast.value,
            exact.value
        );
        assert!(
            es < 1e-6,
            "F_X({x}, {y}): table {} vs {}: {es:.1e}",
            fast.d_dx,
            exact.d_dx
        );
        worst = (worst.0.max(e), worst.1.max(es));
    }
    eprintln!("table: worst F {:.1e}, F_X {:.1e}", worst.0, worst.1);
}

#[test]
fn the_bessel_table_matches_libm() {
    // J₀ and J₁ interpolated against libm's, 1e-9, over [0, 30].
    for i in 0..30_000 {
        let x = i as f64 * 0.001 + 0.000_37;
        let (j0, j1) = hydro::physics::bem::deep_water::bessel(x);
        assert!((j0 - libm::j0(x)).abs() < 1e-9, "J0({x}) = {j0}");
        assert!((j1 - libm::j1(x)).abs() < 1e-9, "J1({x}) = {j1}");
    }
}
