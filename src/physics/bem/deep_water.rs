//! The wave part of the free-surface Green function in deep water.
//!
//! For a source at ξ and a field point x under the calm surface, K = ω²/g,
//! R their horizontal distance and z + ζ the sum of their depths (BODY z
//! down), the pulsating source of unit strength with time dependence e^{iωt}
//! is (Wehausen & Laitone 1960, §13; Newman 1985, "Algorithms for the
//! free-surface Green function", J. Eng. Math. 19, 57–67)
//!
//! G = −(1/4π) [1/r + 1/r₁ + 2K F(KR, K(z+ζ)) − 2πiK e^{−K(z+ζ)} J₀(KR)],
//!
//! r₁ the distance to the source's mirror image above the surface, and in
//! the nondimensional X = KR, Y = K(z + ζ) ≥ 0
//!
//! F(X, Y) = PV ∫₀^∞ e^{−kY} J₀(kX) / (k − 1) dk,
//!
//! the principal value the radiation condition leaves once the residue at
//! the pole (the outgoing ring wave, the imaginary term) is taken apart.
//! Since ∫₀^∞ e^{−kY} J₀(kX) dk = 1/d with d = √(X² + Y²), F obeys
//! ∂F/∂Y = −1/d − F; integrating from the surface, where
//! F(X, 0) = −(π/2)[H₀(X) + Y₀(X)] (H₀ Struve's function, Y₀ Bessel's of
//! the second kind; Gradshteyn & Ryzhik 6.562),
//!
//! F(X, Y) = −(π/2) e^{−Y} [H₀(X) + Y₀(X)] − ∫₀^Y e^{t−Y} / √(X² + t²) dt,
//!
//! ∂F/∂X = e^{−Y} [(π/2)(H₁(X) + Y₁(X)) − 1] + X ∫₀^Y e^{t−Y} / (X² + t²)^{3/2} dt,
//!
//! which [`deep_water_term`] evaluates: the Struve functions by their power
//! series below X = 20 and their asymptotic series above (A&S 12.1.3,
//! 12.1.31), J and Y by `libm`, the integrals by a series in t near the
//! singular point t = ±iX and 12-point Gauss–Legendre on intervals no longer
//! than their distance from it ([`exact_term`]). Far away (d ≥ [`FAR`]) the
//! asymptotic form F ≈ −π e^{−Y} Y₀(X) − Σ m! P_m(Y/d) / d^{m+1} (Newman 1985),
//! its terms taken while they fall, is used. Between, for speed, F less its
//! logarithm e^{−Y} J₀(X) ln(Y + d) is interpolated in tables built once a
//! process from [`exact_term`] (polar coordinates for d < 1, a square grid
//! beyond). The tests hold all of it against a slow quadrature of the
//! defining integral.

#[cfg(test)]
use super::quadrature::integrate;
use super::quadrature::standard_rule;
use nalgebra::{Complex, Vector3};
use std::f64::consts::{FRAC_2_PI, PI};
use std::sync::OnceLock;

/// From this distance d = K r₁ on, the asymptotic form is used: its smallest
/// term there is below 1e-10 of F.
pub const FAR: f64 = 24.0;

/// Below this X the Struve functions come from their power series (whose
/// terms' cancellation costs at most 1e-9 there), above from the
/// asymptotic series (whose smallest term is below 1e-10).
const STRUVE_SERIES: f64 = 20.0;

/// F(X, Y) and its X derivative; ∂F/∂Y = −1/d − F needs no more.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveTerm {
    pub value: f64,
    pub d_dx: f64,
}

/// F(X, Y) and ∂F/∂X of the module's text, for X ≥ 0, Y ≥ 0 and d > 0 (the
/// point and the source's image apart).
pub fn deep_water_term(x: f64, y: f64) -> WaveTerm {
    deep_water_term_with(x, y, bessel(x))
}

/// [`deep_water_term`] with J₀(X) and J₁(X) known (the caller needs them
/// for the ring wave too).
fn deep_water_term_with(x: f64, y: f64, bessel: (f64, f64)) -> WaveTerm {
    let d = (x * x + y * y).sqrt();
    if d >= FAR {
        far_term(x, y, d)
    } else if d < TABLE_FROM {
        polar_table().term(x, y, d, bessel)
    } else {
        table().term(x, y, d, bessel)
    }
}

/// The step of the J₀, J₁ table: cubic interpolation errs by under
/// 0.023 h⁴ = 3e-10 there.
const BESSEL_STEP: f64 = 0.01;

/// (J₀(x), J₁(x)) for x ≥ 0: interpolated in a table below [`FAR`], from
/// `libm` above (its evaluation is the cost of a pair of panels otherwise).
pub fn bessel(x: f64) -> (f64, f64) {
    static TABLE: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    let table = TABLE.get_or_init(|| {
        (0..(FAR / BESSEL_STEP) as usize + 4)
            .map(|i| {
                let x = i as f64 * BESSEL_STEP;
                (libm::j0(x), libm::j1(x))
            })
            .collect()
    });
    let f = x / BESSEL_STEP;
    let i = f.floor() as usize;
    if x >= FAR || i + 2 >= table.len() {
        return (libm::j0(x), libm::j1(x));
    }
    let w = cubic_weights(f - i as f64);
    let (mut j0, mut j1) = (0.0, 0.0);
    for (a, wa) in w.iter().enumerate() {
        // Node −1 is the mirror of node 1: J₀ even, J₁ odd.
        let (v0, v1) = if i + a == 0 {
            (table[1].0, -table[1].1)
        } else {
            table[i + a - 1]
        };
        j0 += wa * v0;
        j1 += wa * v1;
    }
    (j0, j1)
}

/// [`deep_water_term`] without the table: the integrals evaluated anew
/// (some 130 exponentials at worst), the table's source and its check.
pub fn exact_term(x: f64, y: f64) -> WaveTerm {
    let d = x.hypot(y);
    if d >= FAR {
        return far_term(x, y, d);
    }
    // On the axis F is even in X; its slope there is X F_XX, and Laplace's
    // equation in the axisymmetric (X, Y) gives 2 F_XX = −F_YY.
    let on_axis = x < 1e-4 * y;
    let x = x.max(1e-150);
    let decay = (-y).exp();
    let (h0, h1) = struve(x);
    let (y0, y1) = (libm::y0(x), libm::y1(x));
    let (integral, derivative_integral) = integrals(x, y, !on_axis);
    let value = -0.5 * PI * decay * (h0 + y0) - integral;
    let d_dx = if on_axis {
        -0.5 * x * (1.0 / (y * y) + 1.0 / y + value)
    } else {
        decay * (0.5 * PI * (h1 + y1) - 1.0) + x * derivative_integral
    };
    WaveTerm { value, d_dx }
}

/// Nearer the source's image than this (d < 1) F is evaluated exactly,
/// which is cheap there (a short series), and the cone √(X² + Y²) its
/// series holds at d = 0 would spoil an interpolation.
const TABLE_FROM: f64 = 1.0;

/// The table's step in X and Y: cubic interpolation errs by about
/// 0.023 h⁴ |∂⁴T|, below 1e-7 of F here.
const TABLE_STEP: f64 = 0.04;

/// T(X, Y) = F + e^{−Y} J₀(X) ln(Y + d), F without its logarithmic
/// singularity at the image (Gradshteyn & Ryzhik's series of Y₀ and of
/// asinh(Y/X) cancel theirs to leave exactly this one), and T_X, on a
/// square grid of step [`TABLE_STEP`] over 0 ≤ X, Y ≤ [`FAR`] (nodes one step
/// beyond for the stencils), row-major in Y.
struct Table {
    nodes: usize,
    value: Vec<f64>,
    slope: Vec<f64>,
}

/// ln(Y + d) e^{−Y} J₀(X) and its X derivative: the part the table leaves out.
fn logarithmic_part(x: f64, y: f64, d: f64, (j0, j1): (f64, f64)) -> (f64, f64) {
    let decay = (-y).exp();
    let log = (y + d).ln();
    (
        decay * j0 * log,
        decay * (-j1 * log + j0 * x / (d * (y + d))),
    )
}

fn table() -> &'static Table {
    static TABLE: OnceLock<Table> = OnceLock::new();
    TABLE.get_or_init(|| {
        use rayon::prelude::*;
        let nodes = (FAR / TABLE_STEP).round() as usize + 3;
        let columns: Vec<Vec<(f64, f64)>> = (0..nodes)
            .into_par_iter()
            .map(|ix| table_column(ix as f64 * TABLE_STEP, nodes))
            .collect();
        let mut value = vec![0.0; nodes * nodes];
        let mut slope = vec![0.0; nodes * nodes];
        for (ix, column) in columns.iter().enumerate() {
            for (iy, (v, s)) in column.iter().enumerate() {
                value[iy * nodes + ix] = *v;
                slope[iy * nodes + ix] = *s;
            }
        }
        Table {
            nodes,
            value,
            slope,
        }
    })
}

/// The table's column at X: (T, T_X) at Y = 0, h, 2h, …. Up to Y = 1 each
/// node is evaluated anew; above, the integrals Ē = ∫₀^Y e^{t−Y}/√(X²+t²) dt
/// and its (X²+t²)^{−3/2} companion are carried up the column,
/// Ē(Y + h) = e^{−h} Ē(Y) + ∫_Y^{Y+h} e^{t−Y−h}/√(X²+t²) dt (12 Gauss
/// points a step, the interval a step long and at least 1 from t = ±iX),
/// which costs a node a dozen exponentials rather than a hundred.
fn table_column(x: f64, nodes: usize) -> Vec<(f64, f64)> {
    let mut column = Vec::with_capacity(nodes);
    let (h0, h1) = struve(x.max(1e-150));
    let (y0, y1) = (libm::y0(x.max(1e-150)), libm::y1(x.max(1e-150)));
    let mut carried: Option<(f64, f64, f64)> = None; // (Y, Ē, Q̄)
    for iy in 0..nodes {
        let y = iy as f64 * TABLE_STEP;
        let d = x.hypot(y);
        if !(0.5 * TABLE_FROM..=FAR + 4.0 * TABLE_STEP).contains(&d) {
            // Never in a stencil the table is asked for.
            column.push((0.0, 0.0));
            continue;
        }
        let (log, log_x) = logarithmic_part(x, y, d, (libm::j0(x), libm::j1(x)));
        let term = if y <= 1.0 || x == 0.0 {
            if y <= 1.0 && x > 0.0 && y + TABLE_STEP > 1.0 {
                let (e, q) = integrals(x, y, true);
                carried = Some((y, e, q));
            }
            exact_term(x, y)
        } else {
            let (from, e, q) = carried.unwrap_or_else(|| {
                let (e, q) = integrals(x, y - TABLE_STEP, true);
                (y - TABLE_STEP, e, q)
            });
            let decay = (from - y).exp();
            let (mut e, mut q) = (decay * e, decay * q);
            let (mid, half) = (0.5 * (from + y), 0.5 * (y - from));
            for (node, w) in standard_rule() {
                let t = mid + half * node;
                let r2 = x * x + t * t;
                let v = half * w * (t - y).exp() / r2.sqrt();
                e += v;
                q += v / r2;
            }
            carried = Some((y, e, q));
            let decay = (-y).exp();
            WaveTerm {
                value: -0.5 * PI * decay * (h0 + y0) - e,
                d_dx: decay * (0.5 * PI * (h1 + y1) - 1.0) + x * q,
            }
        };
        column.push((term.value + log, term.d_dx + log_x));
    }
    column
}

/// The polar table's steps: in d, and in the angle θ from the vertical
/// (X = d sin θ, Y = d cos θ), over d < [`TABLE_FROM`] (and 3 steps beyond).
const POLAR_STEP: f64 = 0.02;
const POLAR_ANGLES: usize = 48;

/// T and T_X near the image, where the square table's cubic would meet the
/// cone √(X² + Y²): in polar coordinates (d, θ) T is analytic, its
/// logarithm taken out and its cone a coordinate. Nodes at d = (i + ½) Δ
/// (the image itself is singular) and θ = j (π/2)/[`POLAR_ANGLES`].
struct PolarTable {
    radii: usize,
    value: Vec<f64>,
    slope: Vec<f64>,
}

fn polar_table() -> &'static PolarTable {
    static TABLE: OnceLock<PolarTable> = OnceLock::new();
    TABLE.get_or_init(|| {
        let radii = (TABLE_FROM / POLAR_STEP).round() as usize + 4;
        let (mut value, mut slope) = (Vec::new(), Vec::new());
        for j in 0..=POLAR_ANGLES {
            let theta = 0.5 * PI * j as f64 / POLAR_ANGLES as f64;
            for i in 0..radii {
                let d = (i as f64 + 0.5) * POLAR_STEP;
                let (x, y) = (d * theta.sin(), d * theta.cos());
                let exact = exact_term(x, y);
                let (log, log_x) = logarithmic_part(x, y, d, (libm::j0(x), libm::j1(x)));
                value.push(exact.value + log);
                slope.push(exact.d_dx + log_x);
            }
        }
        PolarTable {
            radii,
            value,
            slope,
        }
    })
}

impl PolarTable {
    /// F and F_X at (X, Y), d < TABLE_FROM: T and T_X by tensor cubic
    /// interpolation in (d, θ), a stencil reaching θ < 0 reading its mirror
    /// (T even in X, T_X odd), one reaching past the surface or d < 0 moved
    /// inwards; the logarithmic part added back exactly.
    fn term(&self, x: f64, y: f64, d: f64, bessel: (f64, f64)) -> WaveTerm {
        let theta = x.atan2(y);
        let fr = d / POLAR_STEP - 0.5;
        let ft = theta / (0.5 * PI) * POLAR_ANGLES as f64;
        let ir = (fr.floor().max(0.0) as usize).clamp(1, self.radii - 3);
        let it = (ft.floor().max(0.0) as usize).min(POLAR_ANGLES - 2);
        let (value, slope) = stencil(
            (it, cubic_weights(ft - it as f64)),
            (ir, cubic_weights(fr - ir as f64)),
            Mirror::Rows,
            |row, column| {
                (
                    self.value[row * self.radii + column],
                    self.slope[row * self.radii + column],
                )
            },
        );
        let (log, log_x) = logarithmic_part(x, y, d, bessel);
        WaveTerm {
            value: value - log,
            d_dx: slope - log_x,
        }
    }
}

/// Cubic Lagrange weights at t ∈ [0, 1) for the nodes −1, 0, 1, 2.
pub(super) fn cubic_weights(t: f64) -> [f64; 4] {
    [
        -t * (t - 1.0) * (t - 2.0) / 6.0,
        (t + 1.0) * (t - 1.0) * (t - 2.0) / 2.0,
        -(t + 1.0) * t * (t - 2.0) / 2.0,
        (t + 1.0) * t * (t - 1.0) / 6.0,
    ]
}

impl Table {
    /// F and F_X at (X, Y), TABLE_FROM ≤ d < FAR: T and T_X by tensor cubic
    /// interpolation (T is even in X, so a stencil reaching X < 0 reads
    /// its mirror), the logarithmic part added back exactly.
    fn term(&self, x: f64, y: f64, d: f64, bessel: (f64, f64)) -> WaveTerm {
        let (fx, fy) = (x / TABLE_STEP, y / TABLE_STEP);
        let (ix, iy) = (fx.floor() as usize, (fy.floor() as usize).max(1));
        let (value, slope) = stencil(
            (iy, cubic_weights(fy - iy as f64)),
            (ix, cubic_weights(fx - ix as f64)),
            Mirror::Columns,
            |row, column| {
                (
                    self.value[row * self.nodes + column],
                    self.slope[row * self.nodes + column],
                )
            },
        );
        let (log, log_x) = logarithmic_part(x, y, d, bessel);
        WaveTerm {
            value: value - log,
            d_dx: slope - log_x,
        }
    }
}

/// Which index of a table is mirrored at its first node (T even, T_X odd
/// across it).
#[derive(Clone, Copy, PartialEq)]
enum Mirror {
    Rows,
    Columns,
}

/// Σ w_r w_c (T, T_X) over a 4 × 4 stencil whose nodes run from index − 1
/// to index + 2 in rows and columns; on the mirrored axis node −1 reads
/// node 1 with T_X's sign turned.
fn stencil(
    (row0, row_weights): (usize, [f64; 4]),
    (column0, column_weights): (usize, [f64; 4]),
    mirror: Mirror,
    node: impl Fn(usize, usize) -> (f64, f64),
) -> (f64, f64) {
    let reflect = |start: usize, k: usize, mirrored: bool| {
        if start + k == 0 {
            (1, if mirrored { -1.0 } else { 1.0 })
        } else {
            (start + k - 1, 1.0)
        }
    };
    let (mut value, mut slope) = (0.0, 0.0);
    for (b, wr) in row_weights.iter().enumerate() {
        let (row, row_sign) = reflect(row0, b, mirror == Mirror::Rows);
        for (a, wc) in column_weights.iter().enumerate() {
            let (column, column_sign) = reflect(column0, a, mirror == Mirror::Columns);
            let (v, s) = node(row, column);
            value += wr * wc * v;
            slope += wr * wc * row_sign * column_sign * s;
        }
    }
    (value, slope)
}

/// The wave part of the bracket in G at wavenumber `k` (1/m):
/// W = 2K F(X, Y) − 2πiK e^{−Y} J₀(X), so that G = −(1/4π)(1/r + 1/r₁ + W),
/// with its gradient in the field point (BODY axes, 1/m²):
/// ∂W/∂R = K [2K F_X + 2πiK e^{−Y} J₁(X)] and
/// ∂W/∂z = −2K/r₁ + K [−2K F + 2πiK e^{−Y} J₀(X)], of which the vertical
/// component returned leaves out the first term: singular as the image is
/// approached, it is the image source 1/r₁ times −2K, which the caller
/// integrates exactly over the panel. A point above the surface (a warped
/// panel's centroid) is taken on it.
pub fn wave_part(
    field: &Vector3<f64>,
    source: &Vector3<f64>,
    k: f64,
) -> (Complex<f64>, Vector3<Complex<f64>>) {
    let (dx, dy) = (field.x - source.x, field.y - source.y);
    let horizontal = (dx * dx + dy * dy).sqrt();
    let (x, y) = (k * horizontal, (k * (field.z + source.z)).max(0.0));
    if x == 0.0 && y == 0.0 {
        // The point is its source's image (both on the surface): F's
        // logarithm there is the panel integration's to handle.
        return (Complex::new(0.0, 0.0), Vector3::zeros());
    }
    let (j0, j1) = bessel(x);
    let term = deep_water_term_with(x, y, (j0, j1));
    let ring = 2.0 * PI * k * (-y).exp();
    let value = Complex::new(2.0 * k * term.value, -ring * j0);
    let radial = Complex::new(2.0 * k * term.d_dx, ring * j1) * k;
    let vertical = Complex::new(-2.0 * k * term.value, ring * j0) * k;
    let (cx, cy) = if horizontal > 0.0 {
        (dx / horizontal, dy / horizontal)
    } else {
        (0.0, 0.0)
    };
    (value, Vector3::new(radial * cx, radial * cy, vertical))
}

/// (∫₀^Y e^{t−Y}/√(X²+t²) dt, ∫₀^Y e^{t−Y}/(X²+t²)^{3/2} dt); the second
/// only when `derivative` asks.
fn integrals(x: f64, y: f64, derivative: bool) -> (f64, f64) {
    let x2 = x * x;
    let near = y.min(1.0);
    // Both integrands from one exponential and one root a node.
    let both = |a: f64, b: f64| {
        let (mut v, mut s) = (0.0, 0.0);
        let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
        for (node, w) in standard_rule() {
            let t = mid + half * node;
            let q = x2 + t * t;
            let root = q.sqrt();
            let e = w * (t - y).exp() / root;
            v += e;
            s += e / q;
        }
        (half * v, half * s)
    };
    let (mut value, mut slope) = if x <= near {
        near_series(x, near, y, derivative)
    } else {
        both(0.0, near)
    };
    // From t = 1 on, intervals no longer than their distance from t = ±iX
    // and at most 2 long (so that e^t varies little over each); the weight
    // e^{t−Y} is below 1e-17 more than 40 before Y.
    let mut a = near;
    while a < y {
        let b = (2.0 * a).min(a + 2.0).min(y);
        if b > y - 40.0 {
            let (v, s) = both(a, b);
            value += v;
            slope += s;
        }
        a = b;
    }
    (value, if derivative { slope } else { 0.0 })
}

/// ∫₀^a e^{t−Y}/√(X²+t²) dt (and the (X²+t²)^{−3/2} one) for X ≤ a ≤ 1 from
/// e^t = Σ tⁿ/n!: Iₙ = ∫₀^a tⁿ/√(X²+t²) dt obeys
/// n Iₙ = a^{n−1} √(X²+a²) − (n−1) X² I_{n−2} from I₀ = asinh(a/X),
/// I₁ = √(X²+a²) − X, and Jₙ = ∫₀^a tⁿ/(X²+t²)^{3/2} dt = I_{n−2} − X² J_{n−2}
/// from J₀ = a/(X² √(X²+a²)), J₁ = 1/X − 1/√(X²+a²); both stable while
/// X ≤ a.
fn near_series(x: f64, a: f64, y: f64, derivative: bool) -> (f64, f64) {
    let x2 = x * x;
    let da = x.hypot(a);
    let (mut i_prev, mut i_cur) = ((a / x).asinh(), da - x);
    let (mut j_prev, mut j_cur) = if derivative {
        (a / (x2 * da), 1.0 / x - 1.0 / da)
    } else {
        (0.0, 0.0)
    };
    let mut value = i_prev + i_cur;
    let mut slope = j_prev + j_cur;
    let mut factorial = 1.0;
    let mut power = 1.0; // a^{n−1}
    // a ≤ 1: the terms fall as 1/n!; 40 bound them far below round-off.
    for n in 2..40 {
        let nf = n as f64;
        power *= a;
        factorial *= nf;
        let i_next = (power * da - (nf - 1.0) * x2 * i_prev) / nf;
        let j_next = i_prev - x2 * j_prev;
        value += i_next / factorial;
        slope += j_next / factorial;
        i_prev = i_cur;
        i_cur = i_next;
        j_prev = j_cur;
        j_cur = j_next;
        if i_next.abs() / factorial < 1e-18 * value.abs() {
            break;
        }
    }
    let weight = (-y).exp();
    (
        weight * value,
        if derivative { weight * slope } else { 0.0 },
    )
}

/// F far from the source's image (d ≥ [`FAR`]): the ring wave −π e^{−Y} Y₀(X)
/// (left out below X = 1, where it is under e^{−23} and its logarithm is
/// the local field's, not a wave's) and the local field's asymptotic series
/// −Σ m! P_m(c)/d^{m+1}, c = Y/d, with its X derivative
/// X Σ m! d^{−m−3} (c P_m′(c) + (m+1) P_m(c)), summed while the terms fall.
fn far_term(x: f64, y: f64, d: f64) -> WaveTerm {
    let c = y / d;
    let (mut p_prev, mut p) = (0.0, 1.0); // P_{m−1}, P_m
    let (mut dp_prev, mut dp) = (0.0, 0.0); // P′_{m−1}, P′_m
    let mut scale = 1.0 / d; // m!/d^{m+1}
    let (mut value, mut slope) = (0.0, 0.0);
    let mut last = f64::INFINITY;
    for m in 0..200 {
        let mf = m as f64;
        let term = scale * p;
        let dterm = scale / (d * d) * (c * dp + (mf + 1.0) * p);
        if scale >= last {
            break;
        }
        value -= term;
        slope += x * dterm;
        last = scale;
        if scale < 1e-17 * value.abs() {
            break;
        }
        // P_{m+1} and P′_{m+1} by their recurrences.
        let p_next = ((2.0 * mf + 1.0) * c * p - mf * p_prev) / (mf + 1.0);
        let dp_next = if m == 0 {
            1.0
        } else {
            dp_prev + (2.0 * mf + 1.0) * p
        };
        p_prev = p;
        p = p_next;
        dp_prev = dp;
        dp = dp_next;
        scale *= (mf + 1.0) / d;
    }
    if x >= 1.0 {
        let decay = (-y).exp();
        value -= PI * decay * libm::y0(x);
        slope += PI * decay * libm::y1(x);
    }
    WaveTerm { value, d_dx: slope }
}

/// Struve's H₀(x) and H₁(x) for x ≥ 0: power series (A&S 12.1.3) below
/// x = 20, above it Y₀, Y₁ plus the asymptotic series of H − Y
/// (A&S 12.1.31): H₀ − Y₀ ~ (2/π) Σ (−1)^k ((2k−1)!!)² / x^{2k+1},
/// H₁ − Y₁ ~ (2/π) [1 + Σ (−1)^k ((2k−1)!!)² (2k+1) / x^{2k+2}].
pub fn struve(x: f64) -> (f64, f64) {
    let x2 = x * x;
    if x <= STRUVE_SERIES {
        let (mut t0, mut t1) = (x, x2 / 3.0);
        let (mut h0, mut h1) = (t0, t1);
        // The terms fall once k > x/2; 80 bound the sum for x ≤ 20.
        for k in 1..80 {
            let k = k as f64;
            t0 *= -x2 / ((2.0 * k + 1.0) * (2.0 * k + 1.0));
            t1 *= -x2 / ((2.0 * k + 1.0) * (2.0 * k + 3.0));
            h0 += t0;
            h1 += t1;
            if t0.abs() < 1e-17 * h0.abs().max(1e-300) && t1.abs() < 1e-17 * h1.abs().max(1e-300) {
                break;
            }
        }
        return (FRAC_2_PI * h0, FRAC_2_PI * h1);
    }
    let (mut s0, mut s1) = (0.0, 1.0);
    let mut a = 1.0; // ((2k−1)!!)²
    let mut power = 1.0 / x; // x^{−2k−1}
    let mut last = f64::INFINITY;
    for k in 0..60 {
        let kf = k as f64;
        if k > 0 {
            a *= (2.0 * kf - 1.0) * (2.0 * kf - 1.0);
            power /= x2;
        }
        let term = a * power;
        if term >= last {
            break;
        }
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        s0 += sign * term;
        s1 += sign * term * (2.0 * kf + 1.0) / x;
        last = term;
        if term < 1e-17 {
            break;
        }
    }
    (libm::y0(x) + FRAC_2_PI * s0, libm::y1(x) + FRAC_2_PI * s1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn struve_functions_match_their_integral_representations() {
        // H₀(x) = (2/π) ∫₀^{π/2} sin(x cos θ) dθ,
        // H₁(x) = (2x/π) ∫₀^{π/2} sin(x cos θ) sin²θ dθ (A&S 12.1.7),
        // by 64 intervals of the 12-point rule.
        for x in [0.01, 0.5, 1.0, 3.7, 8.0, 15.0, 19.9, 20.1, 26.0, 40.0, 80.0] {
            let (mut i0, mut i1) = (0.0, 0.0);
            let pieces = 64;
            for p in 0..pieces {
                let (a, b) = (
                    0.5 * PI * p as f64 / pieces as f64,
                    0.5 * PI * (p + 1) as f64 / pieces as f64,
                );
                i0 += integrate(a, b, |t| (x * t.cos()).sin());
                i1 += integrate(a, b, |t| (x * t.cos()).sin() * t.sin() * t.sin());
            }
            let (h0, h1) = struve(x);
            assert!(
                (h0 - FRAC_2_PI * i0).abs() < 1e-9,
                "H0({x}) = {h0} vs {}",
                FRAC_2_PI * i0
            );
            assert!(
                (h1 - FRAC_2_PI * x * i1).abs() < 1e-9,
                "H1({x}) = {h1} vs {}",
                FRAC_2_PI * x * i1
            );
        }
    }
}
