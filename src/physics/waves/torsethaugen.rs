//! Torsethaugen's two-peaked spectrum of a sea of wind waves and swell
//! (Torsethaugen 1996, "Model for a doubly peaked wave spectrum", SINTEF
//! STF22 A96204; the form MSS's `torsetSpectrum` evaluates). A sea of H_s
//! and T_p is split at T_f = 6.6 H_s^⅓, the peak period of a fully developed
//! sea, into a wind-sea and a swell part, each a generalised JONSWAP shape
//! whose own H_s² adds up to H_s² (within the peak enhancement's
//! normalisation A_γ):
//!
//! - wind-dominated (T_p < T_f): ε = (T_f − T_p)/(T_f − 2√H_s), r =
//!   0.3 e^{−(ε/0.5)²} + 0.7, the wind sea H_s,w = r H_s at T_p, the swell
//!   √(1 − r²) H_s at T_f + 2 with γ = 1; γ_w = 35 (1 + 3.5 e^{−H_s})
//!   (2π H_s,w/(g T_p²))^0.857; N = 0.5 √H_s + 3.2, M = 4 for both;
//! - swell-dominated (T_p ≥ T_f): ε = (T_p − T_f)/(25 − T_f), r =
//!   0.4 e^{−(ε/0.3)²} + 0.6, the swell r H_s at T_p with γ_s = 35 (1 +
//!   3.5 e^{−H_s}) (2π H_s/(g T_f²))^0.857 (1 + 6ε), the wind sea √(1 − r²)
//!   H_s with γ = 1, M_w = 4 (1 − 0.7 e^{−H_s/3}) and the peak period
//!   T_p,w = (G₀ H_s,w² / (16 s₄ 0.4^N))^{1/(N−1)}, s₄ = 0.08 (1 − e^{−H_s/3}).
//!
//! Each part in frequency f (Hz), f_n = f T_p,j:
//! S_j(f) = G₀ A_γ f_n^{−N} exp(−(N/M) f_n^{−M}) γ^{exp(−(f_n−1)²/(2σ²))}
//! T_p,j H_s,j²/16, σ = 0.07 below f_n = 1 and 0.09 above, G₀ = M (N/M)^{(N−1)/M}
//! / Γ((N−1)/M) the normalisation of the shape and A_γ = (1 + f₁ (ln γ)^{f₂})/γ
//! with Torsethaugen's fits f₁ = 4.1 (N − 2M^0.28 + 5.3)^{0.96 − 1.45 M^0.1},
//! f₂ = (2.2 M^{−3.3} + 0.57) N^{0.53 − 0.58 M^0.37} + 0.94 − 1.04 M^{−1.9}.
//! S(ω) = S(f)/(2π).
//!
//! ```
//! use hydro::physics::waves::torsethaugen::Torsethaugen;
//!
//! // A wind sea (T_p well under T_f = 6.6·4^⅓ = 10.5 s): its energy peaks
//! // near 2π/T_p and m₀ is close to H_s²/16 = 1 m².
//! let sea = Torsethaugen::new(4.0, 8.0, 9.81);
//! let omega: Vec<f64> = (1..=10_000).map(|k| k as f64 * 1e-3).collect();
//! let s: Vec<f64> = omega.iter().map(|&w| sea.density(w)).collect();
//! let m0: f64 = s.iter().sum::<f64>() * 1e-3;
//! assert!((m0 - 1.0).abs() < 0.05);
//! let peak = omega[s.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1)).unwrap().0];
//! assert!((peak - 2.0 * std::f64::consts::PI / 8.0).abs() < 0.02);
//! ```

/// One part of the sea (wind waves or swell): its generalised JONSWAP shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeaPart {
    /// H_s (m) and T_p (s) of the part.
    pub hs: f64,
    pub tp: f64,
    pub gamma: f64,
    /// The shape's exponents N and M.
    pub n: f64,
    pub m: f64,
}

impl SeaPart {
    /// S(ω) of the part (m²·s/rad).
    fn density(&self, omega: f64) -> f64 {
        let fn_ = omega / (2.0 * std::f64::consts::PI) * self.tp;
        let (n, m) = (self.n, self.m);
        let g0 = m * (n / m).powf((n - 1.0) / m) / libm::tgamma((n - 1.0) / m);
        let ln_gamma = self.gamma.ln();
        let f1 = 4.1 * (n - 2.0 * m.powf(0.28) + 5.3).powf(0.96 - 1.45 * m.powf(0.1));
        let f2 = (2.2 * m.powf(-3.3) + 0.57) * n.powf(0.53 - 0.58 * m.powf(0.37)) + 0.94
            - 1.04 * m.powf(-1.9);
        let a_gamma = if ln_gamma > 0.0 {
            (1.0 + f1 * ln_gamma.powf(f2)) / self.gamma
        } else {
            1.0
        };
        let sigma = if fn_ < 1.0 { 0.07 } else { 0.09 };
        let peak = self
            .gamma
            .powf((-(fn_ - 1.0).powi(2) / (2.0 * sigma * sigma)).exp());
        let shape = fn_.powf(-n) * (-(n / m) * fn_.powf(-m)).exp();
        g0 * a_gamma * shape * peak * self.tp * self.hs * self.hs
            / 16.0
            / (2.0 * std::f64::consts::PI)
    }
}

/// A Torsethaugen sea: its wind-sea and swell parts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Torsethaugen {
    pub wind: SeaPart,
    pub swell: SeaPart,
    /// The wind sea's peak is the spectrum's (T_p < T_f).
    pub wind_dominated: bool,
}

impl Torsethaugen {
    /// The parts of the sea of H_s (m) and T_p (s), g in m/s².
    pub fn new(hs: f64, tp: f64, g: f64) -> Torsethaugen {
        let tf = 6.6 * hs.cbrt();
        let gamma_scale = 35.0 * (1.0 + 3.5 * (-hs).exp());
        let n = 0.5 * hs.sqrt() + 3.2;
        if tp < tf {
            let eps = (tf - tp) / (tf - 2.0 * hs.sqrt());
            let r = 0.3 * (-(eps / 0.5).powi(2)).exp() + 0.7;
            let hs_w = r * hs;
            let steepness = 2.0 * std::f64::consts::PI / g * hs_w / (tp * tp);
            Torsethaugen {
                wind: SeaPart {
                    hs: hs_w,
                    tp,
                    gamma: gamma_scale * steepness.powf(0.857),
                    n,
                    m: 4.0,
                },
                swell: SeaPart {
                    hs: (1.0 - r * r).sqrt() * hs,
                    tp: tf + 2.0,
                    gamma: 1.0,
                    n,
                    m: 4.0,
                },
                wind_dominated: true,
            }
        } else {
            let eps = (tp - tf) / (25.0 - tf);
            let r = 0.4 * (-(eps / 0.3).powi(2)).exp() + 0.6;
            let hs_w = (1.0 - r * r).sqrt() * hs;
            let m_w = 4.0 * (1.0 - 0.7 * (-hs / 3.0).exp());
            let s4 = 0.08 * (1.0 - (-hs / 3.0).exp());
            let g0_w = m_w * (n / m_w).powf((n - 1.0) / m_w) / libm::tgamma((n - 1.0) / m_w);
            let tp_w = (g0_w * hs_w * hs_w / (16.0 * s4 * 0.4f64.powf(n))).powf(1.0 / (n - 1.0));
            let steepness = 2.0 * std::f64::consts::PI / g * hs / (tf * tf);
            Torsethaugen {
                wind: SeaPart {
                    hs: hs_w,
                    tp: tp_w,
                    gamma: 1.0,
                    n,
                    m: m_w,
                },
                swell: SeaPart {
                    hs: r * hs,
                    tp,
                    gamma: gamma_scale * steepness.powf(0.857) * (1.0 + 6.0 * eps),
                    n,
                    m: 4.0,
                },
                wind_dominated: false,
            }
        }
    }

    /// S(ω) (m²·s/rad) at ω > 0: the two parts' sum.
    pub fn density(&self, omega: f64) -> f64 {
        if omega <= 0.0 {
            return 0.0;
        }
        self.wind.density(omega) + self.swell.density(omega)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_parts_heights_add_up_to_the_seas() {
        for (hs, tp) in [(1.0, 4.0), (4.0, 8.0), (4.0, 14.0), (8.0, 18.0)] {
            let t = Torsethaugen::new(hs, tp, 9.81);
            let sum = t.wind.hs.powi(2) + t.swell.hs.powi(2);
            assert!((sum - hs * hs).abs() < 1e-12 * hs * hs, "{hs} {tp}");
            assert_eq!(t.wind_dominated, tp < 6.6 * f64::cbrt(hs));
        }
    }

    #[test]
    fn a_part_without_peak_enhancement_integrates_to_its_own_height() {
        // γ = 1: G₀ normalises the shape exactly, ∫S = H_s²/16.
        let part = SeaPart {
            hs: 2.0,
            tp: 10.0,
            gamma: 1.0,
            n: 4.2,
            m: 4.0,
        };
        // To 200 rad/s: the tail beyond, ∝ f_n^{1−N}, is 1e-8 of m₀.
        let h = 1e-3;
        let m0: f64 = (1..200_000)
            .map(|k| part.density(k as f64 * h))
            .sum::<f64>()
            * h;
        assert!((m0 - 0.25).abs() < 1e-6, "{m0}");
    }
}
