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

// ---- Finite depth ----
//
// The finite-depth Green function (John 1950; Wehausen & Laitone 1960,
// eq. 13.18) against its defining integral: −4πG = 1/r + 1/r₂ +
// PV ∫₀^∞ f(k) J₀(kR) dk − πi Res_{k₀}(f J₀), f(k) = 2(k + K) e^{−kh}
// cosh k(h − z) cosh k(h − ζ)/(k sinh kh − K cosh kh), evaluated here as
// written (its hyperbolic functions divided through by cosh kh so that
// nothing overflows), the pole k₀ found here by bisection and its residue
// from the denominator's derivative. The principal value by subtraction
// over [0, 2k₀], the tail in pieces until e^{−k(z+ζ)} < 1e-18.

use hydro::physics::Vector3;
use hydro::physics::bem::deep_water::wave_part;
use hydro::physics::bem::finite_depth::FiniteDepth;

/// The integrand's parts at k: f(k) and ∂f/∂z (field point z).
fn depth_kernel(k: f64, big_k: f64, h: f64, z: f64, zeta: f64) -> (f64, f64) {
    let e = (-2.0 * k * h).exp();
    // cosh a / cosh kh, sinh a / cosh kh and e^{−kh} cosh b.
    let ratio = |a: f64| ((a - k * h).exp() + (-a - k * h).exp()) / (1.0 + e);
    let sratio = |a: f64| ((a - k * h).exp() - (-a - k * h).exp()) / (1.0 + e);
    let tanh = (1.0 - e) / (1.0 + e);
    let b = k * (h - zeta);
    let damped = 0.5 * ((b - k * h).exp() + (-b - k * h).exp());
    let common = 2.0 * (k + big_k) * damped / (k * tanh - big_k);
    (
        common * ratio(k * (h - z)),
        -k * common * sratio(k * (h - z)),
    )
}

/// PV ∫₀^∞ q(k) dk for q with a simple pole at k0 of residue `residue`.
fn depth_integral(q: &dyn Fn(f64) -> f64, k0: f64, residue: f64, decay: f64, r: f64) -> f64 {
    let mut near = 0.0;
    let panels = 800;
    for i in 0..panels {
        let (a, b) = (
            2.0 * k0 * i as f64 / panels as f64,
            2.0 * k0 * (i + 1) as f64 / panels as f64,
        );
        near += gauss(a, b, &|k| q(k) - residue / (k - k0));
    }
    let mut piece = 0.5 / decay;
    if r > 0.0 {
        piece = piece.min(PI / r);
    }
    let (mut k, mut tail) = (2.0 * k0, 0.0);
    while (-k * decay).exp() > 1e-18 {
        for j in 0..16 {
            let a = k + j as f64 * piece / 16.0;
            tail += gauss(a, a + piece / 16.0, q);
        }
        k += piece;
    }
    near + tail
}

/// (−4πG − 1/r − 1/r₂, its R derivative, its z derivative) from the
/// defining integral.
fn depth_reference(big_k: f64, h: f64, r: f64, z: f64, zeta: f64) -> (Complex, Complex, Complex) {
    // k tanh kh = K by bisection.
    let (mut lo, mut hi) = (0.0, big_k + 10.0 / h);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid * (mid * h).tanh() > big_k {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let k0 = 0.5 * (lo + hi);
    // Residue of f at k₀: 2(k₀ + K) e^{−k₀h} cosh cosh / D′(k₀),
    // D = k sinh kh − K cosh kh.
    let u = k0 * h;
    let slope = u.sinh() + u * u.cosh() - big_k * h * u.sinh();
    let c = |s: f64| (k0 * (h - s)).cosh();
    let s = |s: f64| (k0 * (h - s)).sinh();
    let base = 2.0 * (k0 + big_k) * (-u).exp() / slope;
    let residue = base * c(z) * c(zeta);
    let residue_z = -k0 * base * s(z) * c(zeta);
    let decay = z + zeta;
    let value = depth_integral(
        &|k| depth_kernel(k, big_k, h, z, zeta).0 * libm::j0(k * r),
        k0,
        residue * libm::j0(k0 * r),
        decay,
        r,
    );
    let d_r = depth_integral(
        &|k| -k * depth_kernel(k, big_k, h, z, zeta).0 * libm::j1(k * r),
        k0,
        -k0 * residue * libm::j1(k0 * r),
        decay,
        r,
    );
    let d_z = depth_integral(
        &|k| depth_kernel(k, big_k, h, z, zeta).1 * libm::j0(k * r),
        k0,
        residue_z * libm::j0(k0 * r),
        decay,
        r,
    );
    (
        Complex::new(value, -PI * residue * libm::j0(k0 * r)),
        Complex::new(d_r, PI * k0 * residue * libm::j1(k0 * r)),
        Complex::new(d_z, -PI * residue_z * libm::j0(k0 * r)),
    )
}

type Complex = nalgebra::Complex<f64>;

/// −4πG less 1/r and 1/r₂ from the library (at a field point on the
/// x axis), with its R and z derivatives.
fn depth_library(depth: &FiniteDepth, r: f64, z: f64, zeta: f64) -> (Complex, Complex, Complex) {
    let h = depth.depth;
    let (field, source) = (Vector3::new(r, 0.0, z), Vector3::new(0.0, 0.0, zeta));
    let (mut value, mut gradient) = depth.bracket(&field, &source);
    for image in [zeta, 2.0 * h - zeta] {
        let d = field - Vector3::new(0.0, 0.0, image);
        let n = d.norm();
        value -= 1.0 / n;
        gradient += (d / (n * n * n)).map(|v| Complex::new(v, 0.0));
    }
    (value, gradient.x, gradient.z)
}

#[test]
fn the_finite_depth_function_matches_a_quadrature_of_its_defining_integral() {
    // Over Kh from 0.005 to 7.9 (deep water is solved from 8 on), R/h from 0
    // to 8 (the tables below 1, John's series above), depths of both points
    // from the surface to the bed. Tolerance 1e-6 of the part's scale: the
    // larger of its modulus and 1/h (1/h² for the derivatives).
    let h = 10.0;
    let mut worst: f64 = 0.0;
    let mut failures = Vec::new();
    for kappa in [0.005, 0.03, 0.1, 0.7, 1.5, 3.0, 3.9, 6.0, 7.9] {
        let depth = FiniteDepth::new(kappa / h, h).unwrap();
        for rho in [0.0, 0.04, 0.3, 0.71, 0.999, 1.0, 1.6, 3.0, 8.0] {
            for (z, zeta) in [
                (0.02, 0.03),
                (0.1, 0.5),
                (0.5, 0.5),
                (0.93, 0.97),
                (0.3, 1.0),
                (1.0, 0.0),
            ] {
                if rho == 0.0 && z == zeta {
                    continue; // the source point itself
                }
                let (r, z, zeta) = (rho * h, z * h, zeta * h);
                let reference = depth_reference(kappa / h, h, r, z, zeta);
                let got = depth_library(&depth, r, z, zeta);
                for (part, (want, have), scale) in [
                    ("value", (reference.0, got.0), 1.0 / h),
                    ("d/dR", (reference.1, got.1), 1.0 / (h * h)),
                    ("d/dz", (reference.2, got.2), 1.0 / (h * h)),
                ] {
                    let error = (want - have).norm() / want.norm().max(scale);
                    if error > 1e-7 {
                        failures.push(format!(
                            "Kh {kappa}, R/h {rho}, z {z}, ζ {zeta}: {part} {have} against {want}: {error:.1e}"
                        ));
                    }
                    worst = worst.max(error);
                }
            }
        }
    }
    eprintln!("finite depth against its integral: worst {worst:.1e}");
    assert!(worst < 1e-6, "{}", failures.join("\n"));
}

#[test]
fn the_finite_depth_function_is_symmetric_and_tends_to_deep_water() {
    let h = 10.0;
    let points = [
        (Vector3::new(0.0, 0.0, 1.0), Vector3::new(2.0, 1.0, 3.0)),
        (Vector3::new(0.5, -0.2, 0.2), Vector3::new(-3.0, 4.0, 6.5)),
        (Vector3::new(0.0, 0.0, 9.0), Vector3::new(13.0, 0.0, 0.5)),
    ];
    for kappa in [0.3, 2.0] {
        let depth = FiniteDepth::new(kappa / h, h).unwrap();
        for (a, b) in &points {
            let (ab, ba) = (depth.bracket(a, b).0, depth.bracket(b, a).0);
            assert!((ab - ba).norm() < 1e-9 * ab.norm(), "{ab} vs {ba}");
        }
    }
    // At a fixed K, deepening the water: −4πG → 1/r + 1/r₁ + W (deep
    // water), the bed's effect falling as a power of Kh (the local field's,
    // not the ring wave's e^{−2Kh}).
    let k = 0.5;
    let (field, source) = (Vector3::new(1.5, 0.5, 1.0), Vector3::new(0.0, 0.0, 2.0));
    let surface = Vector3::new(0.0, 0.0, -2.0);
    let deep = wave_part(&field, &source, k).0
        + 1.0 / (field - source).norm()
        + 1.0 / (field - surface).norm();
    let mut last = f64::INFINITY;
    for kh in [1.0, 2.0, 3.0, 4.0, 6.0, 8.0] {
        let depth = FiniteDepth::new(k, kh / k).unwrap();
        let difference = (depth.bracket(&field, &source).0 - deep).norm() / deep.norm();
        assert!(
            difference < last,
            "Kh {kh}: {difference:.2e} after {last:.2e}"
        );
        eprintln!("Kh {kh}: finite against deep {difference:.2e}");
        last = difference;
    }
    // Where deep water takes over (DEEP_WATER_KH = 8) the bed's effect is
    // what the library says it neglects there, 3e-5 (measured 3.4e-5).
    assert!(last < 1e-4, "Kh 8: {last:.2e}");
}

#[test]
fn far_from_the_source_only_the_propagating_mode_is_left() {
    // At R = 20 h the evanescent modes are below e^{−20π}: the defining
    // integral equals −2πN₀ C₀(z) C₀(ζ)(Y₀ + iJ₀)(k₀R) less 1/r and 1/r₂.
    let h = 5.0;
    let depth = FiniteDepth::new(1.2 / h, h).unwrap();
    let (k0, n0) = (depth.wavenumber, depth.propagating);
    for (z, zeta) in [(0.5, 1.0), (2.0, 4.5)] {
        let r = 20.0 * h;
        let reference = depth_reference(1.2 / h, h, r, z, zeta).0;
        let c = |s: f64| (k0 * (h - s)).cosh();
        let mut far =
            Complex::new(libm::y0(k0 * r), libm::j0(k0 * r)) * (-2.0 * PI * n0 * c(z) * c(zeta));
        for image in [zeta, 2.0 * h - zeta] {
            far -= Complex::new(1.0 / r.hypot(z - image), 0.0);
        }
        assert!(
            (far - reference).norm() < 1e-6 * reference.norm(),
            "{far} vs {reference}"
        );
    }
}
