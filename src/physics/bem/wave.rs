//! The wave of a frequency: its wavenumber in deep water or in water of
//! finite depth (k tanh kh = K, [`super::finite_depth::wavenumber`]) and
//! its vertical profile, which the incident wave and the far field share
//! (the far field's energy flux, `far_field_factor`).

use super::finite_depth::{DEEP_WATER_KH, wavenumber};

/// The wave at a frequency: its wavenumber and vertical profile.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wave {
    /// K = ω²/g (1/m).
    pub k: f64,
    /// k (1/m): K in deep water, k tanh kh = K in depth h.
    pub wavenumber: f64,
    /// h (m) where the depth is solved (Kh < [`DEEP_WATER_KH`]), else `None`.
    pub depth: Option<f64>,
}

impl Wave {
    /// The wave of frequency `omega` (rad/s) in water `depth` m deep
    /// (`f64::INFINITY` for deep water).
    pub fn new(omega: f64, g: f64, depth: f64) -> Wave {
        let k = omega * omega / g;
        if depth.is_finite() && k * depth < DEEP_WATER_KH {
            Wave {
                k,
                wavenumber: wavenumber(k, depth),
                depth: Some(depth),
            }
        } else {
            Wave {
                k,
                wavenumber: k,
                depth: None,
            }
        }
    }

    /// P(z) of the module's text and dP/dz.
    pub fn profile(&self, z: f64) -> (f64, f64) {
        match self.depth {
            None => {
                let e = (-self.k * z).exp();
                (e, -self.k * e)
            }
            Some(h) => {
                let (k, c) = (self.wavenumber, (self.wavenumber * h).cosh());
                let a = k * (h - z.min(h));
                (a.cosh() / c, -k * a.sinh() / c)
            }
        }
    }

    /// The factor of the far field's energy flux (the far field's damping):
    /// K in deep water, N₀ cosh² kh in depth h ([`super::finite_depth`]),
    /// the wave part's amplitude far away over P(z) P(ζ).
    pub fn far_field_factor(&self) -> f64 {
        match self.depth {
            None => self.k,
            Some(h) => {
                let u = self.wavenumber * h;
                self.wavenumber * u.cosh() * u.cosh() / (u + u.sinh() * u.cosh())
            }
        }
    }
}
