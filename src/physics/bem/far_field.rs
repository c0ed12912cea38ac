//! The radiation damping from the energy the waves carry away, a check on
//! the damping from the pressure on the hull.
//!
//! Far from the body the wave part of the deep-water source of
//! [`super::deep_water`] is G ≈ (iK/2) e^{−K(z+ζ)} H₀⁽²⁾(KR) (its
//! F ≈ −π e^{−Y} Y₀(X) and the ring wave together), so a source
//! distribution σ radiates
//!
//! φ ≈ (iK/2) e^{−Kz} √(2/(πKR)) e^{−i(KR − π/4)} H(θ),
//! H(θ) = ∫ σ e^{−Kζ} e^{iK(ξ cos θ + η sin θ)} dS,
//!
//! H the Kochin function (Kochin 1940; Newman 1977, *Marine
//! Hydrodynamics*, chapter 6; Wehausen & Laitone 1960, §21). The mean
//! power ρωK/2 ∫|iωφ|² dS the waves carry through a far cylinder, with
//! ∫₀^∞ e^{−2Kz} dz = 1/(2K), is ρω³K/(8π) ∫₀^{2π} |H|² dθ for a unit
//! motion, and equals the ½ω²B it takes from the body:
//!
//! B_jk = (ρωK/4π) ∫₀^{2π} Re{H_j H_k*} dθ,
//!
//! In water of depth h the same holds with k for K in the phase, P(ζ) =
//! cosh k(h − ζ)/cosh kh for e^{−Kζ} and N₀ cosh² kh for K in front
//! (the series of [`super::finite_depth`] far away, ∫₀^h cosh² k(h − z) dz
//! = 1/(2N₀)): [`Wave::far_field_factor`]. Either way
//! by the trapezoidal rule in θ (exact to round-off for this periodic,
//! band-limited integrand with enough points: 64 and four a unit of K·r_max,
//! r_max the farthest centroid from the z axis), each panel's
//! source at its centroid, the lid's too (they radiate with the hull's).

use super::rankine::Panel;
use super::wave::Wave;
use faer::{Mat, c64};
use nalgebra::Matrix6;
use std::f64::consts::PI;

/// The angles of the trapezoidal rule: the integrand's harmonics reach
/// about 2K·r_max (r_max the farthest centroid from the z axis), and the
/// rule is exact for those below its count.
fn angles(panels: &[Panel], k: f64) -> usize {
    let reach = panels
        .iter()
        .map(|p| p.centroid.x.hypot(p.centroid.y))
        .fold(0.0, f64::max);
    64 + 4 * (k * reach).ceil() as usize
}

/// The damping B (kg/s, kg·m/s, kg·m²/s) from the far field of the six
/// radiation problems' sources (columns 0…5 of `sources`, a row a panel of
/// `panels`), for the `wave` of frequency `omega`: the module's
/// B_jk = (ρωK/4π) ∫ Re{H_j H_k*} dθ.
pub fn far_field_damping(
    panels: &[Panel],
    sources: &Mat<c64>,
    wave: &Wave,
    omega: f64,
    rho: f64,
) -> Matrix6<f64> {
    let k = wave.wavenumber;
    let count = angles(panels, k);
    let mut b = Matrix6::zeros();
    for a in 0..count {
        let theta = 2.0 * PI * a as f64 / count as f64;
        let (c, s) = (theta.cos(), theta.sin());
        let mut kochin = [c64::new(0.0, 0.0); 6];
        for (i, p) in panels.iter().enumerate() {
            let x = p.centroid;
            let weight = p.area * wave.profile(x.z).0;
            let phase = c64::new(0.0, k * (x.x * c + x.y * s)).exp() * weight;
            for (mode, h) in kochin.iter_mut().enumerate() {
                *h += sources[(i, mode)] * phase;
            }
        }
        for j in 0..6 {
            for m in 0..6 {
                b[(j, m)] += (kochin[j] * kochin[m].conj()).re;
            }
        }
    }
    b * (rho * omega * wave.far_field_factor() / (4.0 * PI) * 2.0 * PI / count as f64)
}
