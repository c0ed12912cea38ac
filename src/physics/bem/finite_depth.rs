//! The free-surface Green function in water of finite depth h.
//!
//! BODY z down, the calm surface at z = 0 and a flat bed at z = h; a source
//! at ξ = (ξ, η, ζ) and a field point x at horizontal distance R, time
//! dependence e^{iωt}, K = ω²/g and k₀ the wavenumber, k₀ tanh k₀h = K.
//! John (1950, "On the motion of floating bodies II", Comm. Pure Appl.
//! Math. 3, 45–101) and Wehausen & Laitone (1960, §13, eqs. 13.18–13.19)
//! give, in the bracket of G = −(1/4π)[…] that [`super::deep_water`] uses,
//!
//! −4πG = 1/r + 1/r₂ + PV ∫₀^∞ f(k) J₀(kR) dk − 2πi N₀ C₀(z) C₀(ζ) J₀(k₀R),
//!
//! f(k) = 2(k + K) e^{−kh} cosh k(h − z) cosh k(h − ζ) / (k sinh kh − K cosh kh),
//!
//! r₂ the distance to the source's image in the bed (ζ → 2h − ζ),
//! C₀(z) = cosh k₀(h − z) and N₀ = k₀/(k₀h + sinh k₀h cosh k₀h) (the pole's
//! residue, 1/(2∫₀^h C₀² dz)); and the eigenfunction series, for R > 0,
//!
//! −4πG = −2π N₀ C₀(z) C₀(ζ) [Y₀(k₀R) + i J₀(k₀R)]
//!        + 4 Σ_{m≥1} N_m cos k_m(h − z) cos k_m(h − ζ) K₀(k_m R),
//!
//! k_m tan k_m h = −K, k_m ∈ ((m − ½)π/h, mπ/h), N_m = k_m/(k_m h +
//! sin k_m h cos k_m h). The series' terms fall as e^{−mπR/h}: it is used
//! from R = h on ([`SERIES_FROM`]), summed while k_m R < 40.
//!
//! Nearer, the integral is split so that its singular part is the deep
//! water's at the same K. With v₁ = z + ζ, v₂ = 2h − z + ζ, v₃ = 2h + z − ζ,
//! v₄ = 4h − z − ζ and D(k) = (k − K) − (k + K) e^{−2kh},
//!
//! f(k) = (k + K) Σ_i e^{−k v_i} / D(k),
//!
//! and (k + K)/D = (k + K)/(k − K) + (k + K)² e^{−2kh}/(D (k − K)), whose
//! first part with e^{−kv₁} is the deep water's 1/r₁ + 2K F(KR, Kv₁)
//! ([`super::deep_water`]). What is left,
//!
//! E₁(R, v₁ + 2h) + E(R, v₂) + E(R, v₃) + E(R, v₄) − 2πi [N₀ C₀ C₀ J₀(k₀R) − K e^{−Kv₁} J₀(KR)],
//!
//! E(R, s) = PV ∫ (k + K)/D e^{−ks} J₀(kR) dk and
//! E₁(R, s) = PV ∫ (k + K)²/(D (k − K)) e^{−ks} J₀(kR) dk for s ≥ h,
//!
//! is smooth: [`correction`](FiniteDepth::correction) returns it, the
//! caller adding the deep water's wave part and the Rankine terms 1/r,
//! 1/r₁, 1/r₂ (integrated exactly over the panels with the Rankine part).
//! E and E₁ are functions of R/h and s/h alone for a given Kh; they are
//! tabulated once a frequency over R < h, h ≤ s ≤ 4h, by Gauss–Legendre in
//! k with each pole (k₀, and K for E₁) subtracted and put back as the
//! deep-water principal value PV ∫ e^{−ks} J₀(kR)/(k − p) dk = F(pR, ps),
//! and interpolated by tensor cubics. The tests hold all of it against a
//! slow quadrature of the defining integral and the deep-water limit.

use super::deep_water::{bessel, cubic_weights, exact_term, wave_part};
use super::quadrature::standard_rule;
use crate::physics::PhysicsError;
use nalgebra::{Complex, Vector3};
use rayon::prelude::*;
use std::f64::consts::PI;

type C64 = Complex<f64>;

/// From this Kh on, a frequency is solved as deep water: the finite
/// depth's Green function differs from the deep water's by 3e-5 there
/// (tests/bem_green.rs), and its tables' pole at K (residue 2Kh e^{2Kh})
/// would cost digits beyond.
pub const DEEP_WATER_KH: f64 = 8.0;

/// Below this Kh a frequency is refused in finite depth: the tables are
/// verified from here (tests/bem_green.rs), not in still shallower water
/// relative to the wave (periods beyond 90 s in 100 m).
pub const SHALLOWEST_KH: f64 = 0.005;

/// From this horizontal distance on, in depths, John's series is summed.
pub const SERIES_FROM: f64 = 1.0;

/// The tables' step in R/h and s/h: with it the whole function is within
/// 8.1e-7 of its defining integral (tests/bem_green.rs; at h/40 it was
/// 1.3e-6, the tables' interpolation the larger part).
const STEP: f64 = 1.0 / 64.0;

/// Bounds the evanescent modes kept: k_m h below 40/[`SERIES_FROM`] (their
/// terms at R = h below e^{−40}).
const EVANESCENT_REACH: f64 = 40.0;

/// k₀ with k₀ tanh k₀h = K (1/m), for K > 0 and h > 0: Newton's method
/// kept inside the root's bracket max(Kh, √(Kh)) ≤ k₀h ≤ Kh / tanh Kh, at
/// most 100 steps.
pub fn wavenumber(k: f64, depth: f64) -> f64 {
    let kappa = k * depth;
    let (mut lo, mut hi) = (kappa.max(kappa.sqrt()), kappa / kappa.tanh());
    if hi < lo {
        hi = lo;
    }
    let mut u = 0.5 * (lo + hi);
    for _ in 0..100 {
        let f = u * u.tanh() - kappa;
        if f > 0.0 {
            hi = u;
        } else {
            lo = u;
        }
        let slope = u.tanh() + u / (u.cosh() * u.cosh());
        let mut next = u - f / slope;
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        let done = (next - u).abs() <= 1e-15 * u;
        u = next;
        if done {
            break;
        }
    }
    u / depth
}

/// k_m h, the m-th root of u tan u = −Kh (m ≥ 1) in ((m − ½)π, mπ): as
/// u = mπ − δ, (mπ − δ) tan δ = Kh rises with δ ∈ (0, π/2); bisection
/// with Newton's steps, at most 200.
fn evanescent_root(kappa: f64, m: usize) -> f64 {
    let base = PI * m as f64;
    let (mut lo, mut hi) = (0.0, 0.5 * PI);
    let mut d = 0.25 * PI;
    for _ in 0..200 {
        let f = (base - d) * d.tan() - kappa;
        if f > 0.0 {
            hi = d;
        } else {
            lo = d;
        }
        let slope = -d.tan() + (base - d) / (d.cos() * d.cos());
        let mut next = d - f / slope;
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        let done = (next - d).abs() <= 1e-16 * base;
        d = next;
        if done || hi - lo <= 1e-16 * base {
            break;
        }
    }
    base - d
}

/// A function of (R/h, s/h) and its two derivatives on a square grid:
/// rows in s/h from `first` (one node below the range asked for), columns
/// in R/h from 0, even in R/h (its R derivative odd).
#[derive(Debug, Clone)]
struct Table {
    first: f64,
    rows: usize,
    columns: usize,
    value: Vec<f64>,
    d_rho: Vec<f64>,
    d_sigma: Vec<f64>,
}

/// A kernel of E or E₁ in u = kh: its poles (u, residue) and its value.
struct Kernel {
    poles: Vec<(f64, f64)>,
    value: Box<dyn Fn(f64) -> f64 + Sync>,
}

impl Table {
    /// PV ∫₀^∞ q(u) e^{−uσ} J₀(uρ) du and its ρ and σ derivatives over
    /// 0 ≤ ρ ≤ `rho_to`, `sigma_from` ≤ σ ≤ `sigma_to`: the poles taken out
    /// (each c/(u − p) as c F(pρ, pσ), [`exact_term`]) and the rest by
    /// 12-point Gauss–Legendre on intervals 0.5 long up to u = 40/σ.
    fn new(kernel: &Kernel, rho_to: f64, sigma_from: f64, sigma_to: f64) -> Table {
        let first = sigma_from - STEP;
        let rows = ((sigma_to - first) / STEP).ceil() as usize + 3;
        let columns = (rho_to / STEP).ceil() as usize + 3;
        let reach = 40.0 / first;
        // Shorter pieces below u = 2, where the poles shape the kernel,
        // and near u = 0 graded down to a quarter of the nearest pole (in
        // shallow water both poles, √(Kh) and Kh, are small and the kernel
        // varies on their scale).
        let nearest = kernel
            .poles
            .iter()
            .map(|p| p.0)
            .fold(f64::INFINITY, f64::min);
        let mut ends = vec![0.0];
        while *ends.last().unwrap() < reach {
            let a: f64 = *ends.last().unwrap();
            let step = if a < 2.0 {
                (0.25 * a).max(0.25 * nearest).min(0.125)
            } else {
                0.5
            };
            ends.push(a + step);
        }
        let mut nodes = Vec::with_capacity(ends.len() * standard_rule().len());
        for pair in ends.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
            for (x, w) in standard_rule() {
                let u = mid + half * x;
                let poles: f64 = kernel.poles.iter().map(|(p, c)| c / (u - p)).sum();
                nodes.push((u, half * w * ((kernel.value)(u) - poles)));
            }
        }
        let cells: Vec<(f64, f64, f64)> = (0..columns)
            .into_par_iter()
            .flat_map_iter(|c| {
                let rho = c as f64 * STEP;
                let bessels: Vec<(f64, f64)> = nodes
                    .iter()
                    .map(|(u, _)| (libm::j0(u * rho), libm::j1(u * rho)))
                    .collect();
                // e^{−uσ} carried down the column, a factor e^{−uΔ} a row.
                let mut weights: Vec<f64> =
                    nodes.iter().map(|(u, w)| w * (-u * first).exp()).collect();
                let factors: Vec<f64> = nodes.iter().map(|(u, _)| (-u * STEP).exp()).collect();
                let mut column = Vec::with_capacity(rows);
                for r in 0..rows {
                    let sigma = first + r as f64 * STEP;
                    let (mut v, mut dr, mut ds) = (0.0, 0.0, 0.0);
                    for (((u, _), e), (j0, j1)) in nodes.iter().zip(&weights).zip(&bessels) {
                        v += e * j0;
                        dr -= e * u * j1;
                        ds -= e * u * j0;
                    }
                    for (e, f) in weights.iter_mut().zip(&factors) {
                        *e *= f;
                    }
                    for (p, c) in &kernel.poles {
                        let (x, y) = (p * rho, p * sigma);
                        let term = exact_term(x, y);
                        v += c * term.value;
                        dr += c * p * term.d_dx;
                        ds += c * p * (-1.0 / x.hypot(y) - term.value);
                    }
                    column.push((v, dr, ds));
                }
                column
            })
            .collect();
        // `cells` runs column by column; the table is row-major.
        let mut table = Table {
            first,
            rows,
            columns,
            value: vec![0.0; rows * columns],
            d_rho: vec![0.0; rows * columns],
            d_sigma: vec![0.0; rows * columns],
        };
        for (index, (v, dr, ds)) in cells.into_iter().enumerate() {
            let (c, r) = (index / rows, index % rows);
            table.value[r * columns + c] = v;
            table.d_rho[r * columns + c] = dr;
            table.d_sigma[r * columns + c] = ds;
        }
        table
    }

    /// (value, ∂/∂ρ, ∂/∂σ) at (ρ, σ) inside the table, by tensor cubic
    /// interpolation; node −1 in ρ reads node 1 (value and σ derivative
    /// even, ρ derivative odd).
    fn at(&self, rho: f64, sigma: f64) -> (f64, f64, f64) {
        let fr = rho / STEP;
        let fs = (sigma - self.first) / STEP;
        let c0 = (fr.floor().max(0.0) as usize).min(self.columns - 3);
        let r0 = (fs.floor().max(1.0) as usize).min(self.rows - 3);
        let wc = cubic_weights(fr - c0 as f64);
        let ws = cubic_weights(fs - r0 as f64);
        let (mut v, mut dr, mut ds) = (0.0, 0.0, 0.0);
        for (b, wb) in ws.iter().enumerate() {
            let row = (r0 + b - 1) * self.columns;
            for (a, wa) in wc.iter().enumerate() {
                let (column, sign) = if c0 + a == 0 {
                    (1, -1.0)
                } else {
                    (c0 + a - 1, 1.0)
                };
                let w = wa * wb;
                v += w * self.value[row + column];
                dr += w * sign * self.d_rho[row + column];
                ds += w * self.d_sigma[row + column];
            }
        }
        (v, dr, ds)
    }
}

/// The finite-depth Green function at one frequency: its wavenumbers,
/// series coefficients and the tables of E and E₁ (module text).
#[derive(Debug, Clone)]
pub struct FiniteDepth {
    /// h (m).
    pub depth: f64,
    /// K = ω²/g (1/m).
    pub k: f64,
    /// k₀ (1/m).
    pub wavenumber: f64,
    /// N₀ (1/m).
    pub propagating: f64,
    /// (k_m, N_m), 1/m.
    evanescent: Vec<(f64, f64)>,
    direct: Table,
    reflected: Table,
}

impl FiniteDepth {
    /// The function for K = ω²/g (1/m) in depth h (m), both finite and
    /// positive.
    pub fn new(k: f64, depth: f64) -> Result<FiniteDepth, PhysicsError> {
        if !(k.is_finite() && k > 0.0 && depth.is_finite() && depth > 0.0) {
            return Err(PhysicsError::InvalidValue {
                what: "finite depth".into(),
                expected: "K = ω²/g and the depth finite and positive".into(),
                got: format!("K = {k} 1/m, h = {depth} m"),
            });
        }
        let kappa = k * depth;
        let k0 = wavenumber(k, depth);
        let u0 = k0 * depth;
        let propagating = k0 / (u0 + u0.sinh() * u0.cosh());
        let mut evanescent = Vec::new();
        for m in 1.. {
            let u = evanescent_root(kappa, m);
            evanescent.push((u / depth, u / depth / (u + u.sin() * u.cos())));
            if u > EVANESCENT_REACH / SERIES_FROM {
                break;
            }
        }
        let denominator = move |u: f64| (u - kappa) - (u + kappa) * (-2.0 * u).exp();
        let slope = |u: f64| 1.0 - (-2.0 * u).exp() + 2.0 * (u + kappa) * (-2.0 * u).exp();
        let direct = Kernel {
            poles: vec![(u0, (u0 + kappa) / slope(u0))],
            value: Box::new(move |u| (u + kappa) / denominator(u)),
        };
        let reflected = Kernel {
            poles: vec![
                (u0, (u0 + kappa).powi(2) / (slope(u0) * (u0 - kappa))),
                (kappa, 4.0 * kappa * kappa / denominator(kappa)),
            ],
            value: Box::new(move |u| (u + kappa).powi(2) / (denominator(u) * (u - kappa))),
        };
        let rho_to = SERIES_FROM + STEP;
        Ok(FiniteDepth {
            depth,
            k,
            wavenumber: k0,
            propagating,
            evanescent,
            direct: Table::new(&direct, rho_to, 1.0, 4.0),
            reflected: Table::new(&reflected, rho_to, 2.0, 4.0),
        })
    }

    /// C₀(z) = cosh k₀(h − z) and its z derivative.
    fn vertical(&self, z: f64) -> (f64, f64) {
        let a = self.wavenumber * (self.depth - z);
        (a.cosh(), -self.wavenumber * a.sinh())
    }

    /// What the finite depth adds to the deep water's wave part at the same
    /// K (module text), and its gradient in the field point (BODY axes): the
    /// bracket −4πG is 1/r + 1/r₁ + 1/r₂ + W + this, W [`wave_part`]'s
    /// (whose vertical gradient leaves out −2K/r₁, as here). Points outside
    /// 0 ≤ z ≤ h are taken on the nearer boundary.
    pub fn correction(&self, field: &Vector3<f64>, source: &Vector3<f64>) -> (C64, Vector3<C64>) {
        let h = self.depth;
        let (z, zeta) = (field.z.clamp(0.0, h), source.z.clamp(0.0, h));
        let (dx, dy) = (field.x - source.x, field.y - source.y);
        let r = dx.hypot(dy);
        let (cx, cy) = if r > 0.0 {
            (dx / r, dy / r)
        } else {
            (0.0, 0.0)
        };
        if r >= SERIES_FROM * h {
            let field = Vector3::new(field.x, field.y, z);
            let source = Vector3::new(source.x, source.y, zeta);
            return self.series_correction(&field, &source);
        }
        let (radial, vertical, value) = self.near_correction(r, z, zeta);
        (value, Vector3::new(radial * cx, radial * cy, vertical))
    }

    /// The correction by the tables, R < h: (∂/∂R, ∂/∂z, value).
    fn near_correction(&self, r: f64, z: f64, zeta: f64) -> (C64, C64, C64) {
        let h = self.depth;
        let rho = r / h;
        let v1 = z + zeta;
        let (mut value, mut d_rho, mut d_z) = (0.0, 0.0, 0.0);
        let (e1, e1_r, e1_s) = self.reflected.at(rho, v1 / h + 2.0);
        value += e1;
        d_rho += e1_r;
        d_z += e1_s;
        for (s, sign) in [
            (2.0 * h - z + zeta, -1.0),
            (2.0 * h + z - zeta, 1.0),
            (4.0 * h - z - zeta, -1.0),
        ] {
            let (e, e_r, e_s) = self.direct.at(rho, s / h);
            value += e;
            d_rho += e_r;
            d_z += sign * e_s;
        }
        let (k, k0) = (self.k, self.wavenumber);
        let (c_z, dc_z) = self.vertical(z);
        let (c_zeta, _) = self.vertical(zeta);
        let (j0, j1) = bessel(k0 * r);
        let (d0, d1) = bessel(k * r);
        let decay = (-k * v1).exp();
        let n = self.propagating;
        let ring = n * c_z * c_zeta * j0 - k * decay * d0;
        let ring_r = -n * c_z * c_zeta * k0 * j1 + k * k * decay * d1;
        let ring_z = n * dc_z * c_zeta * j0 + k * k * decay * d0;
        (
            C64::new(d_rho / (h * h), -2.0 * PI * ring_r),
            C64::new(d_z / (h * h), -2.0 * PI * ring_z),
            C64::new(value / h, -2.0 * PI * ring),
        )
    }

    /// The correction from John's series, R ≥ h: the series' bracket less
    /// the Rankine terms and the deep water's wave part.
    fn series_correction(
        &self,
        field: &Vector3<f64>,
        source: &Vector3<f64>,
    ) -> (C64, Vector3<C64>) {
        let (bracket, gradient) = self.series(field, source);
        let (deep, deep_gradient) = wave_part(field, source, self.k);
        let (rankine, rankine_gradient) = self.rankine_points(field, source);
        let r1 = (field - Vector3::new(source.x, source.y, -source.z)).norm();
        let mut total = gradient - deep_gradient - rankine_gradient.map(|v| C64::new(v, 0.0));
        total.z += C64::new(2.0 * self.k / r1, 0.0);
        (bracket - deep - rankine, total)
    }

    /// −4πG by John's series (module text) at R > 0, and its gradient in
    /// the field point.
    pub fn series(&self, field: &Vector3<f64>, source: &Vector3<f64>) -> (C64, Vector3<C64>) {
        let h = self.depth;
        let (z, zeta) = (field.z.clamp(0.0, h), source.z.clamp(0.0, h));
        let (dx, dy) = (field.x - source.x, field.y - source.y);
        let r = dx.hypot(dy);
        let (k0, n0) = (self.wavenumber, self.propagating);
        let (c_z, dc_z) = self.vertical(z);
        let (c_zeta, _) = self.vertical(zeta);
        let x = k0 * r;
        let wave = C64::new(libm::y0(x), libm::j0(x));
        let wave_r = C64::new(libm::y1(x), libm::j1(x)) * (-k0);
        let scale = -2.0 * PI * n0;
        let mut value = wave * (scale * c_z * c_zeta);
        let mut d_r = wave_r * (scale * c_z * c_zeta);
        let mut d_z = wave * (scale * dc_z * c_zeta);
        for &(km, nm) in &self.evanescent {
            let x = km * r;
            if x > EVANESCENT_REACH {
                break;
            }
            let (a, b) = (km * (h - z), km * (h - zeta));
            let (k0m, k1m) = (puruspe::Kn(0, x), puruspe::Kn(1, x));
            let weight = 4.0 * nm * b.cos();
            value += weight * a.cos() * k0m;
            d_r -= weight * a.cos() * km * k1m;
            d_z += weight * km * a.sin() * k0m;
        }
        let (cx, cy) = if r > 0.0 {
            (dx / r, dy / r)
        } else {
            (0.0, 0.0)
        };
        (value, Vector3::new(d_r * cx, d_r * cy, d_z))
    }

    /// −4πG and its field gradient, by point evaluation of every part (the
    /// Rankine terms too): the whole function, for checks.
    pub fn bracket(&self, field: &Vector3<f64>, source: &Vector3<f64>) -> (C64, Vector3<C64>) {
        let (w, mut gradient) = wave_part(field, source, self.k);
        let (c, c_gradient) = self.correction(field, source);
        let (rankine, rankine_gradient) = self.rankine_points(field, source);
        let r1 = (field - Vector3::new(source.x, source.y, -source.z)).norm();
        gradient += c_gradient + rankine_gradient.map(|v| C64::new(v, 0.0));
        gradient.z -= C64::new(2.0 * self.k / r1, 0.0);
        (w + c + rankine, gradient)
    }

    /// 1/r + 1/r₁ + 1/r₂ at points (the source, its images in the surface
    /// and the bed) and their gradient in the field point.
    fn rankine_points(&self, field: &Vector3<f64>, source: &Vector3<f64>) -> (f64, Vector3<f64>) {
        let surface = Vector3::new(source.x, source.y, -source.z);
        let bed = Vector3::new(source.x, source.y, 2.0 * self.depth - source.z);
        let (mut value, mut gradient) = (0.0, Vector3::zeros());
        for point in [*source, surface, bed] {
            let d = field - point;
            let r = d.norm();
            value += 1.0 / r;
            gradient -= d / (r * r * r);
        }
        (value, gradient)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_wavenumbers_solve_their_dispersion_relations() {
        for kappa in [1e-4, 0.01, 0.3, 1.0, 2.5, 4.0, 12.0, 50.0] {
            let u = wavenumber(kappa, 1.0);
            assert!(
                (u * u.tanh() - kappa).abs() < 1e-13 * kappa.max(1.0),
                "{kappa}"
            );
            for m in [1, 2, 7, 20] {
                let u = evanescent_root(kappa, m);
                let band = PI * m as f64;
                assert!(u > band - 0.5 * PI && u < band, "{kappa} {m}: {u}");
                assert!(
                    (u * u.tan() + kappa).abs() < 1e-9 * kappa.max(1.0),
                    "{kappa} {m}"
                );
            }
        }
    }
}
