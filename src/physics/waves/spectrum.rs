//! Wave spectra S(ω) (m²·s/rad, one-sided, ω in rad/s), the families of
//! MSS's `waveSpectrum` (Fossen 2021, §10.2), and their spectral moments.
//!
//! A modified Pierson–Moskowitz sea of H_s = 4 m and T₀ = 10 s holds
//! m₀ = H_s²/16 and peaks at ω₀ = 2π/T₀:
//!
//! ```
//! use hydro::physics::waves::spectrum::{Period, Spectrum, sea_state};
//!
//! let omega: Vec<f64> = (1..=20_000).map(|k| k as f64 * 1e-3).collect();
//! let s = Spectrum::ModifiedPm { hs: 4.0, period: Period::Modal(10.0) };
//! let sea = sea_state(&s, &omega, 9.81).unwrap();
//! assert!((sea.moments[0] - 1.0).abs() < 1e-4);
//! assert!((sea.peak_period - 10.0).abs() < 0.01);
//! ```

use crate::physics::{Notice, PhysicsError};

/// A sea state as a spectrum family and its parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Spectrum {
    /// The two-parameter form S = A ω⁻⁵ exp(−B ω⁻⁴) (Bretschneider 1959;
    /// Lewis 1989, PNA III §2.4), A in m²/s⁴, B in 1/s⁴.
    TwoParameter { a: f64, b: f64 },
    /// Pierson–Moskowitz (1964) by the wind speed U at 19.5 m: A = 8.1·10⁻³ g²,
    /// B = 0.74 (g/U)⁴ (Fossen 2021, eq. 10.21).
    PiersonMoskowitz { wind_speed: f64 },
    /// The modified Pierson–Moskowitz (ITTC, Bretschneider) spectrum by the
    /// significant wave height and one period (see [`Period`]):
    /// S = (5/16) H_s² ω₀⁴ ω⁻⁵ exp(−(5/4)(ω₀/ω)⁴) (Fossen 2021, eq. 10.24–10.28).
    ModifiedPm { hs: f64, period: Period },
    /// JONSWAP by H_s, the peak period T_p = 2π/ω_p and the peak enhancement γ, with
    /// DNV's normalisation: S = (1 − 0.287 ln γ) S_PM(ω) γ^exp(−(ω − ω_p)²/(2σ²ω_p²)),
    /// σ = 0.07 for ω ≤ ω_p and 0.09 above, S_PM the modified PM spectrum of
    /// H_s and ω_p (DNV-RP-C205 §3.5.5); γ from T_p/√H_s when not given
    /// (DNV-RP-C205 eq. 3.5.5.5: 5 up to 3.6, exp(5.75 − 1.15 T_p/√H_s) to 5,
    /// then 1).
    Jonswap {
        hs: f64,
        tp: f64,
        gamma: Option<f64>,
    },
    /// JONSWAP by the wind speed U at 10 m and the fetch F (Hasselmann et
    /// al. 1973, in Ochi 1998 §4.3): x̃ = gF/U², ω₀ = 2π·3.5 (g/U) x̃^−0.33,
    /// α = 0.076 x̃^−0.22, γ = 3.3, S = α g² ω⁻⁵ exp(−(5/4)(ω₀/ω)⁴) γ^r.
    JonswapFetch { wind_speed: f64, fetch: f64 },
    /// Torsethaugen's two-peaked spectrum of wind sea and swell by H_s and
    /// the peak period T_p (Torsethaugen 1996; [`super::torsethaugen`]).
    Torsethaugen { hs: f64, tp: f64 },
}

/// The period that sets a modified PM spectrum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Period {
    /// The modal (peak) period T₀ = 2π/ω₀.
    Modal(f64),
    /// The mean period T₁ = 2π m₀/m₁ ([`modal_period`] gives T₀).
    Mean(f64),
    /// The mean zero up-crossing period T_z = 2π √(m₀/m₂).
    ZeroCrossing(f64),
}

/// T₀/T₁ and T₀/T_z of the modified PM spectrum, from its moments
/// m_n = ∫ω^n A ω⁻⁵ exp(−Bω⁻⁴) dω = (A/4) B^((n−4)/4) Γ((4−n)/4):
/// T₀/T₁ = (5/4)^¼ Γ(3/4) = 1.2958, T₀/T_z = (5π/4)^¼ = 1.4077 (ITTC's
/// 173/691 and 123.8/495 for T₁ and T_z are 487/1949 divided by their
/// fourth powers, rounded).
pub fn modal_period(period: Period) -> f64 {
    // Γ(3/4).
    const GAMMA_3_4: f64 = 1.225_416_702_465_177_6;
    match period {
        Period::Modal(t0) => t0,
        Period::Mean(t1) => t1 * 1.25f64.powf(0.25) * GAMMA_3_4,
        Period::ZeroCrossing(tz) => tz * (1.25 * std::f64::consts::PI).powf(0.25),
    }
}

/// DNV-RP-C205's γ for a JONSWAP sea of H_s (m) and T_p (s) when none is given.
pub fn dnv_gamma(hs: f64, tp: f64) -> f64 {
    let r = tp / hs.sqrt();
    if r <= 3.6 {
        5.0
    } else if r < 5.0 {
        (5.75 - 1.15 * r).exp()
    } else {
        1.0
    }
}

/// The ranges a sea's parameters are taken in: wide enough for a model
/// basin's waves (a 0.1 m, 0.5 s sea) and the worst storms (Hs 30 m), narrow
/// enough that no density underflows or overflows.
pub const WAVE_HEIGHT_RANGE: (f64, f64) = (1e-4, 100.0);
/// s.
pub const WAVE_PERIOD_RANGE: (f64, f64) = (0.05, 100.0);
/// m/s.
pub const WIND_SPEED_RANGE: (f64, f64) = (0.1, 100.0);
/// m.
pub const FETCH_RANGE: (f64, f64) = (1.0, 1e7);

impl Spectrum {
    /// Every parameter within its range ([`WAVE_HEIGHT_RANGE`], …; A and B
    /// positive and finite, 1 ≤ γ ≤ 20), else an error naming it.
    pub fn check(&self) -> Result<(), PhysicsError> {
        let within = |what: &str, v: f64, (lo, hi): (f64, f64), unit: &str| {
            if v.is_finite() && (lo..=hi).contains(&v) {
                Ok(())
            } else {
                Err(PhysicsError::InvalidValue {
                    what: what.into(),
                    expected: format!("{lo} to {hi} {unit}"),
                    got: format!("{v}"),
                })
            }
        };
        let positive = |what: &str, v: f64| within(what, v, (f64::MIN_POSITIVE, 1e30), "");
        let hs = |v: f64| within("Hs", v, WAVE_HEIGHT_RANGE, "m");
        let period = |what: &str, v: f64| within(what, v, WAVE_PERIOD_RANGE, "s");
        let wind = |v: f64| within("wind speed", v, WIND_SPEED_RANGE, "m/s");
        match *self {
            Spectrum::TwoParameter { a, b } => positive("A", a).and(positive("B", b)),
            Spectrum::PiersonMoskowitz { wind_speed } => wind(wind_speed),
            Spectrum::ModifiedPm { hs: h, period: p } => {
                let (name, t) = match p {
                    Period::Modal(t) => ("T0", t),
                    Period::Mean(t) => ("T1", t),
                    Period::ZeroCrossing(t) => ("Tz", t),
                };
                hs(h).and(period(name, t))
            }
            Spectrum::Jonswap { hs: h, tp, gamma } => {
                hs(h)?;
                period("Tp", tp)?;
                match gamma {
                    Some(g) if !(g.is_finite() && (1.0..=20.0).contains(&g)) => {
                        Err(PhysicsError::InvalidValue {
                            what: "γ".into(),
                            expected: "a peak enhancement from 1 to 20".into(),
                            got: format!("{g}"),
                        })
                    }
                    _ => Ok(()),
                }
            }
            Spectrum::JonswapFetch { wind_speed, fetch } => {
                wind(wind_speed).and(within("fetch", fetch, FETCH_RANGE, "m"))
            }
            Spectrum::Torsethaugen { hs: h, tp } => hs(h).and(period("Tp", tp)),
        }
    }

    /// S(ω) (m²·s/rad) at ω > 0 (0 at ω ≤ 0), g in m/s².
    pub fn density(&self, omega: f64, g: f64) -> f64 {
        if omega <= 0.0 {
            return 0.0;
        }
        let two_parameter = |a: f64, b: f64| a * omega.powi(-5) * (-b * omega.powi(-4)).exp();
        // The modified PM spectrum of Hs and a modal frequency.
        let modified_pm =
            |hs: f64, w0: f64| two_parameter(5.0 / 16.0 * hs * hs * w0.powi(4), 1.25 * w0.powi(4));
        let peak = |gamma: f64, w0: f64| {
            let sigma = if omega <= w0 { 0.07 } else { 0.09 };
            gamma.powf((-(omega - w0).powi(2) / (2.0 * sigma * sigma * w0 * w0)).exp())
        };
        match *self {
            Spectrum::TwoParameter { a, b } => two_parameter(a, b),
            Spectrum::PiersonMoskowitz { wind_speed } => {
                two_parameter(8.1e-3 * g * g, 0.74 * (g / wind_speed).powi(4))
            }
            Spectrum::ModifiedPm { hs, period } => {
                modified_pm(hs, 2.0 * std::f64::consts::PI / modal_period(period))
            }
            Spectrum::Jonswap { hs, tp, gamma } => {
                let omega_p = 2.0 * std::f64::consts::PI / tp;
                let gamma = gamma.unwrap_or_else(|| dnv_gamma(hs, tp));
                (1.0 - 0.287 * gamma.ln()) * modified_pm(hs, omega_p) * peak(gamma, omega_p)
            }
            Spectrum::JonswapFetch { wind_speed, fetch } => {
                let x = g * fetch / (wind_speed * wind_speed);
                let w0 = 2.0 * std::f64::consts::PI * 3.5 * (g / wind_speed) * x.powf(-0.33);
                let alpha = 0.076 * x.powf(-0.22);
                alpha
                    * g
                    * g
                    * omega.powi(-5)
                    * (-1.25 * (w0 / omega).powi(4)).exp()
                    * peak(3.3, w0)
            }
            Spectrum::Torsethaugen { hs, tp } => {
                super::torsethaugen::Torsethaugen::new(hs, tp, g).density(omega)
            }
        }
    }
}

/// Spectral moments m₀, m₁, m₂, m₄ (m_n = ∫ ω^n S(ω) dω) of samples S(ω_k) on
/// increasing frequencies, by the trapezoidal rule (the samples are the
/// spectrum's shape; their range bounds the integral).
pub fn spectral_moments(omega: &[f64], density: &[f64]) -> [f64; 4] {
    let mut m = [0.0; 4];
    for k in 1..omega.len().min(density.len()) {
        let (w0, w1) = (omega[k - 1], omega[k]);
        let h = w1 - w0;
        for (slot, n) in m.iter_mut().zip([0, 1, 2, 4]) {
            *slot += 0.5 * h * (w0.powi(n) * density[k - 1] + w1.powi(n) * density[k]);
        }
    }
    m
}

/// How a spectrum's energy spreads over frequency: its cumulative m₀ and m₂
/// on 4001 log-spaced frequencies from 10⁻³ to 10³ rad/s (0.35 % apart, the
/// trapezoidal rule), a range that holds every sea from a model basin's to
/// the longest swell.
#[derive(Debug, Clone, PartialEq)]
pub struct EnergyDistribution {
    omega: Vec<f64>,
    /// ∫ S from the grid's start to omega[k].
    cumulative: Vec<f64>,
    /// ∫ ω² S from the grid's start to omega[k].
    cumulative_m2: Vec<f64>,
    /// m₀ over the whole grid: the spectrum's own, for every family here.
    pub total: f64,
    /// m₂ over the whole grid.
    pub total_m2: f64,
    /// The frequency of the largest sample (rad/s).
    pub peak: f64,
}

/// Points of the log-spaced grid of [`EnergyDistribution`].
const WHOLE_POINTS: usize = 4001;

/// Points of [`coarse_energy_distribution`]'s grid (2.3 % apart).
pub const COARSE_POINTS: usize = 601;

/// The [`EnergyDistribution`] of `spectrum`.
pub fn energy_distribution(spectrum: &Spectrum, g: f64) -> EnergyDistribution {
    distribution_on(spectrum, g, WHOLE_POINTS)
}

/// The [`EnergyDistribution`] of `spectrum` on 601 log-spaced frequencies:
/// m₀ within 3·10⁻⁴ of [`energy_distribution`]'s for the peakiest JONSWAP
/// (γ = 20), for judging the many sea states of a scatter diagram.
pub fn coarse_energy_distribution(spectrum: &Spectrum, g: f64) -> EnergyDistribution {
    distribution_on(spectrum, g, COARSE_POINTS)
}

fn distribution_on(spectrum: &Spectrum, g: f64, points: usize) -> EnergyDistribution {
    let (lo, hi) = (1e-3f64, 1e3f64);
    let ratio = (hi / lo).ln() / (points - 1) as f64;
    let omega: Vec<f64> = (0..points).map(|k| lo * (ratio * k as f64).exp()).collect();
    let density: Vec<f64> = omega.iter().map(|&w| spectrum.density(w, g)).collect();
    let mut cumulative = Vec::with_capacity(omega.len());
    let mut cumulative_m2 = Vec::with_capacity(omega.len());
    let (mut sum, mut sum_m2) = (0.0, 0.0);
    cumulative.push(0.0);
    cumulative_m2.push(0.0);
    for k in 1..omega.len() {
        let (w0, w1) = (omega[k - 1], omega[k]);
        sum += 0.5 * (w1 - w0) * (density[k - 1] + density[k]);
        sum_m2 += 0.5 * (w1 - w0) * (w0 * w0 * density[k - 1] + w1 * w1 * density[k]);
        cumulative.push(sum);
        cumulative_m2.push(sum_m2);
    }
    let peak = density
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map_or(omega[0], |(k, _)| omega[k]);
    EnergyDistribution {
        omega,
        cumulative,
        cumulative_m2,
        total: sum,
        total_m2: sum_m2,
        peak,
    }
}

/// The frequency below which the share `p` of the last value of
/// `cumulative` lies (linear between grid points).
fn quantile_of(omega: &[f64], cumulative: &[f64], p: f64) -> f64 {
    let total = cumulative[cumulative.len() - 1];
    let target = p.clamp(0.0, 1.0) * total;
    let k = cumulative
        .partition_point(|&c| c < target)
        .clamp(1, omega.len() - 1);
    let (c0, c1) = (cumulative[k - 1], cumulative[k]);
    let t = if c1 > c0 {
        (target - c0) / (c1 - c0)
    } else {
        0.0
    };
    omega[k - 1] + t * (omega[k] - omega[k - 1])
}

impl EnergyDistribution {
    /// The frequency below which the share `p` of m₀ lies.
    pub fn quantile(&self, p: f64) -> f64 {
        quantile_of(&self.omega, &self.cumulative, p)
    }

    /// The frequency below which the share `p` of m₂ lies.
    pub fn quantile_m2(&self, p: f64) -> f64 {
        quantile_of(&self.omega, &self.cumulative_m2, p)
    }

    /// The share of m₀ between `lo` and `hi` (rad/s).
    pub fn share(&self, lo: f64, hi: f64) -> f64 {
        let below = |w: f64| {
            let n = self.omega.len();
            let k = self.omega.partition_point(|&x| x <= w).clamp(1, n - 1);
            let t = ((w - self.omega[k - 1]) / (self.omega[k] - self.omega[k - 1])).clamp(0.0, 1.0);
            self.cumulative[k - 1] + t * (self.cumulative[k] - self.cumulative[k - 1])
        };
        if self.total > 0.0 {
            ((below(hi) - below(lo)) / self.total).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }

    /// H_s/λ_p of the sea: 4√m₀ over the deep-water length g T_p²/(2π) of
    /// the peak's waves. Above 1/7 waves break (Michell 1893's limit of a
    /// regular wave's steepness, which no sea state exceeds).
    pub fn steepness(&self, g: f64) -> f64 {
        let tp = 2.0 * std::f64::consts::PI / self.peak;
        4.0 * self.total.sqrt() / (g * tp * tp / (2.0 * std::f64::consts::PI))
    }
}

/// The steepest sea there is: H_s/λ_p = 1/7 (see
/// [`EnergyDistribution::steepness`]).
pub const BREAKING_STEEPNESS: f64 = 1.0 / 7.0;

/// The warning for a sea steeper than breaking, if it is.
pub fn steepness_warning(spread: &EnergyDistribution, g: f64) -> Option<Notice> {
    let steepness = spread.steepness(g);
    (steepness > BREAKING_STEEPNESS).then(|| {
        Notice::Warning(format!(
            "the sea is steeper than breaking: H_s/λ_p = {steepness:.3} above 1/7 (H_s {:.3} m, T_p {:.3} s): no sea state is that steep; check the height and the period",
            4.0 * spread.total.sqrt(),
            2.0 * std::f64::consts::PI / spread.peak
        ))
    })
}

/// Shares of m₀ and m₂ a default grid may leave out: all but 10⁻⁴ of m₀, and
/// of m₂ (whose ω⁻³ tail converges slowly) all but 2·10⁻³, so that T_z
/// is within 0.1 % of the spectrum's own.
const GRID_M0_LEFT: f64 = 1e-4;
const GRID_M2_LEFT: f64 = 2e-3;

/// Points a default grid has at most.
const GRID_MOST: usize = 5_000;

/// The frequency grid a spectrum is tabulated on when none is given:
/// uniform, from a multiple of its step, holding all but 10⁻⁴ of m₀ and
/// 2·10⁻³ of m₂ (to 40 peak frequencies at most), its step a round number (1, 2 or 5 × 10ᵏ rad/s) of at most
/// 2 % of the peak frequency (four samples across JONSWAP's narrowest peak,
/// σ = 0.07) and at most 1/300 of the range.
pub fn default_grid(spectrum: &Spectrum, g: f64) -> Vec<f64> {
    let spread = energy_distribution(spectrum, g);
    let lo = spread.quantile(0.5 * GRID_M0_LEFT);
    // A tail slower than ω⁻⁵ (Torsethaugen's swell) would take m₂'s share
    // far out: 40 peak frequencies at most for it.
    let hi = spread.quantile(1.0 - 0.5 * GRID_M0_LEFT).max(
        spread
            .quantile_m2(1.0 - GRID_M2_LEFT)
            .min(40.0 * spread.peak),
    );
    let mut step = round_step((0.02 * spread.peak).min((hi - lo) / 300.0));
    while ((hi - lo) / step) as usize + 2 > GRID_MOST {
        step = round_step(step * 2.5);
    }
    let first = (lo / step).floor().max(1.0);
    let last = (hi / step).ceil().max(first + 1.0);
    // k × 0.01 is 15.780000000000001 at k = 1578; k/100 is 15.78.
    let per_unit = (1.0 / step).round();
    (first as usize..=last as usize)
        .map(|k| {
            if step < 1.0 {
                k as f64 / per_unit
            } else {
                k as f64 * step
            }
        })
        .collect()
}

/// The largest of 1, 2 and 5 × 10ᵏ not above `x` (> 0).
fn round_step(x: f64) -> f64 {
    let decade = 10f64.powf(x.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * decade)
        .find(|&s| s <= x * (1.0 + 1e-12))
        .unwrap_or(decade)
}

/// Frequencies of a spectrum table: each one evaluation of a closed form.
pub const SPECTRUM_POINTS: crate::physics::WorkBound = crate::physics::WorkBound {
    most: 1_000_000,
    each: "a spectral density",
};

/// A spectrum sampled on a frequency grid, and what its samples give.
#[derive(Debug, Clone, PartialEq)]
pub struct SeaState {
    pub omega: Vec<f64>,
    /// S(ω_k) (m²·s/rad).
    pub density: Vec<f64>,
    /// m₀, m₁, m₂, m₄ over the grid ([`spectral_moments`]).
    pub moments: [f64; 4],
    /// H_m0 = 4 √m₀ (m).
    pub hs: f64,
    /// T₁ = 2π m₀/m₁ and T_z = 2π √(m₀/m₂) (s).
    pub mean_period: f64,
    pub zero_crossing_period: f64,
    /// T_p = 2π/ω at the largest sample (s).
    pub peak_period: f64,
    /// The share of the spectrum's own m₀ ([`energy_distribution`]) the grid
    /// holds.
    pub grid_share: f64,
    /// A grid that misses over 1 % of m₀; a sea steeper than breaking.
    pub notices: Vec<Notice>,
}

/// `spectrum` on `omega` (increasing, positive): densities, moments and the
/// periods they give (Fossen 2021, eq. 10.8–10.12).
pub fn sea_state(spectrum: &Spectrum, omega: &[f64], g: f64) -> Result<SeaState, PhysicsError> {
    spectrum.check()?;
    if omega.len() < 2 || !omega.windows(2).all(|w| w[0] < w[1]) || omega[0] <= 0.0 {
        return Err(PhysicsError::InvalidValue {
            what: "frequencies".into(),
            expected: "at least 2, positive and increasing".into(),
            got: format!(
                "{} from {}",
                omega.len(),
                omega.first().copied().unwrap_or(f64::NAN)
            ),
        });
    }
    let density: Vec<f64> = omega.iter().map(|&w| spectrum.density(w, g)).collect();
    if !density.iter().all(|s| s.is_finite()) {
        return Err(PhysicsError::NonFinite("the spectral density".into()));
    }
    let moments = spectral_moments(omega, &density);
    let [m0, m1, m2, _] = moments;
    if m0 <= 0.0 {
        return Err(PhysicsError::NoSolution(
            "the spectrum has no energy on these frequencies; widen --omegas".into(),
        ));
    }
    let peak = density
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map_or(0, |p| p.0);
    let turn = 2.0 * std::f64::consts::PI;
    let spread = energy_distribution(spectrum, g);
    let grid_share = if spread.total > 0.0 {
        m0 / spread.total
    } else {
        1.0
    };
    let mut notices = Vec::new();
    if grid_share < 0.99 {
        notices.push(Notice::Warning(format!(
            "the frequencies ({:.4} to {:.4} rad/s) hold {:.2} % of the spectrum's m0: the moments, Hs and periods miss the rest; widen the grid or leave it to hydro",
            omega[0],
            omega[omega.len() - 1],
            100.0 * grid_share
        )));
    }
    notices.extend(steepness_warning(&spread, g));
    Ok(SeaState {
        grid_share,
        notices,
        hs: 4.0 * m0.sqrt(),
        mean_period: turn * m0 / m1,
        zero_crossing_period: turn * (m0 / m2).sqrt(),
        peak_period: turn / omega[peak],
        omega: omega.to_vec(),
        density,
        moments,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// m₀ by the trapezoidal rule on 0.0001 … 20 rad/s in 200 000 steps; of
    /// the two-parameter form A ω⁻⁵ exp(−Bω⁻⁴) that range holds
    /// (A/4B) exp(−B/20⁴).
    fn m0(s: &Spectrum) -> f64 {
        let omega: Vec<f64> = (1..=200_000).map(|k| k as f64 * 1e-4).collect();
        let density: Vec<f64> = omega.iter().map(|&w| s.density(w, 9.81)).collect();
        spectral_moments(&omega, &density)[0]
    }

    #[test]
    fn the_two_parameter_form_integrates_to_a_over_4b() {
        // m₀ = ∫A ω⁻⁵ e^(−Bω⁻⁴) dω = A/(4B).
        let (a, b) = (0.78, 3.1);
        let s = Spectrum::TwoParameter { a, b };
        let held = a / (4.0 * b) * f64::exp(-b / 20f64.powi(4));
        assert!((m0(&s) - held).abs() < 1e-9);
    }

    #[test]
    fn pierson_moskowitz_has_hs_of_0_21_u_squared_over_g() {
        // Hs = 4√m₀ = 4 √(A/4B) = 2 √(8.1e-3/0.74) U²/g = 0.2092 U²/g.
        let (u, g): (f64, f64) = (15.0, 9.81);
        let b = 0.74 * (g / u).powi(4);
        let hs = 4.0
            * (m0(&Spectrum::PiersonMoskowitz { wind_speed: u }) / f64::exp(-b / 20f64.powi(4)))
                .sqrt();
        assert!((hs - 2.0 * (8.1e-3f64 / 0.74).sqrt() * u * u / g).abs() < 1e-8);
    }

    #[test]
    fn every_modified_pm_period_gives_hs_and_its_own_period_back() {
        let hs = 3.0;
        for period in [
            Period::Modal(10.0),
            Period::Mean(8.0),
            Period::ZeroCrossing(7.0),
        ] {
            let s = Spectrum::ModifiedPm { hs, period };
            let omega: Vec<f64> = (1..=400_000).map(|k| k as f64 * 1e-4).collect();
            let density: Vec<f64> = omega.iter().map(|&w| s.density(w, 9.81)).collect();
            let [m0, m1, m2, _] = spectral_moments(&omega, &density);
            assert!((4.0 * m0.sqrt() - hs).abs() < 1e-6, "{period:?}");
            match period {
                Period::Modal(t0) => {
                    let k = density
                        .iter()
                        .enumerate()
                        .max_by(|a, b| a.1.total_cmp(b.1))
                        .unwrap()
                        .0;
                    assert!((omega[k] - 2.0 * PI / t0).abs() < 2e-4);
                }
                // m₁'s tail beyond 40 rad/s, ∫A ω⁻⁴ = A/(3·40³), is 4e-6 of it.
                Period::Mean(t1) => assert!((2.0 * PI * m0 / m1 - t1).abs() < 1e-4),
                // m₂ converges slowly (S ~ ω⁻⁵): its tail beyond 40 rad/s,
                // ∫ A ω⁻³ dω = A/(2·40²), is added.
                Period::ZeroCrossing(tz) => {
                    let a = 5.0 / 16.0 * hs * hs * (2.0 * PI / modal_period(period)).powi(4);
                    let m2 = m2 + a / (2.0 * 40f64.powi(2));
                    assert!((2.0 * PI * (m0 / m2).sqrt() - tz).abs() < 1e-5);
                }
            }
        }
    }

    #[test]
    fn jonswap_keeps_hs_within_dnvs_normalisation_and_is_pm_at_gamma_1() {
        let (hs, wp) = (4.0, 2.0 * PI / 10.0);
        let pm = Spectrum::ModifiedPm {
            hs,
            period: Period::Modal(10.0),
        };
        let j1 = Spectrum::Jonswap {
            hs,
            tp: 10.0,
            gamma: Some(1.0),
        };
        for w in [0.3, 0.6, 0.9, 1.5] {
            assert_eq!(j1.density(w, 9.81), pm.density(w, 9.81));
        }
        // DNV: the normalisation holds Hs to a few per cent for 1 ≤ γ ≤ 7.
        for gamma in [2.0, 3.3, 5.0, 7.0] {
            let j = Spectrum::Jonswap {
                hs,
                tp: 10.0,
                gamma: Some(gamma),
            };
            let ratio = 4.0 * m0(&j).sqrt() / hs;
            assert!((ratio - 1.0).abs() < 0.03, "γ = {gamma}: {ratio}");
            // The peak is γ times PM's at ωp, times the normalisation.
            let at_peak = j.density(wp, 9.81) / pm.density(wp, 9.81);
            assert!((at_peak - gamma * (1.0 - 0.287 * f64::ln(gamma))).abs() < 1e-12);
        }
    }

    #[test]
    fn dnvs_gamma_runs_from_5_to_1() {
        assert_eq!(dnv_gamma(4.0, 7.0), 5.0);
        assert_eq!(dnv_gamma(4.0, 10.0), 1.0);
        let r: f64 = 4.3;
        assert!((dnv_gamma(1.0, r) - (5.75 - 1.15 * r).exp()).abs() < 1e-12);
    }

    #[test]
    fn fetch_limited_jonswap_peaks_at_its_omega_0() {
        let (u, fetch, g) = (20.0, 100e3, 9.81);
        let s = Spectrum::JonswapFetch {
            wind_speed: u,
            fetch,
        };
        let x: f64 = g * fetch / (u * u);
        let w0 = 2.0 * PI * 3.5 * (g / u) * x.powf(-0.33);
        let (below, above) = (s.density(w0 * 0.999, g), s.density(w0 * 1.001, g));
        assert!(s.density(w0, g) > below && s.density(w0, g) > above);
    }

    #[test]
    fn the_coarse_distribution_holds_m0_within_3e_4_of_the_fine_one() {
        for tp in [2.0, 4.0, 10.0, 20.0] {
            for gamma in [1.0, 3.3, 20.0] {
                let s = Spectrum::Jonswap {
                    hs: 3.0,
                    tp,
                    gamma: Some(gamma),
                };
                let fine = energy_distribution(&s, 9.81).total;
                let coarse = coarse_energy_distribution(&s, 9.81).total;
                assert!(
                    (coarse / fine - 1.0).abs() < 3e-4,
                    "Tp {tp}, γ {gamma}: {coarse} {fine}"
                );
            }
        }
    }

    #[test]
    fn the_whole_distribution_holds_the_closed_form_m0() {
        // A ω⁻⁵ exp(−B ω⁻⁴) integrates to A/(4B) on (0, ∞); the log grid's
        // ends (10⁻³, 10³ rad/s) leave out (A/4)/10¹² of it.
        for (a, b) in [(0.78, 3.1), (8.1e-3 * 9.81 * 9.81, 0.5), (1e-3, 1e-4)] {
            let s = Spectrum::TwoParameter { a, b };
            let total = energy_distribution(&s, 9.81).total;
            assert!(
                (total / (a / (4.0 * b)) - 1.0).abs() < 1e-5,
                "{a} {b}: {total}"
            );
        }
    }

    #[test]
    fn a_default_grid_holds_all_but_1e_4_of_m0_for_every_family() {
        let seas = [
            Spectrum::Jonswap {
                hs: 4.0,
                tp: 0.6,
                gamma: None,
            },
            Spectrum::Jonswap {
                hs: 4.0,
                tp: 10.0,
                gamma: Some(20.0),
            },
            Spectrum::ModifiedPm {
                hs: 3.0,
                period: Period::ZeroCrossing(7.0),
            },
            Spectrum::PiersonMoskowitz { wind_speed: 15.0 },
            Spectrum::JonswapFetch {
                wind_speed: 20.0,
                fetch: 1e5,
            },
            Spectrum::Torsethaugen { hs: 4.0, tp: 12.0 },
            Spectrum::Torsethaugen { hs: 4.0, tp: 6.0 },
            Spectrum::TwoParameter { a: 0.78, b: 3.1 },
        ];
        for s in seas {
            let grid = default_grid(&s, 9.81);
            assert!(
                grid.len() >= 100 && grid.len() <= GRID_MOST,
                "{s:?}: {}",
                grid.len()
            );
            let sea = sea_state(&s, &grid, 9.81).unwrap();
            assert!(sea.grid_share > 1.0 - 2e-4, "{s:?}: {}", sea.grid_share);
        }
        // Tz of a modified PM sea within 0.1 % of the one asked for.
        let s = Spectrum::ModifiedPm {
            hs: 3.0,
            period: Period::ZeroCrossing(7.0),
        };
        let sea = sea_state(&s, &default_grid(&s, 9.81), 9.81).unwrap();
        assert!(
            (sea.zero_crossing_period / 7.0 - 1.0).abs() < 1e-3,
            "{}",
            sea.zero_crossing_period
        );
    }

    #[test]
    fn a_sea_steeper_than_breaking_is_a_warning() {
        // Hs 4 m, Tp 0.6 s: λp = g Tp²/2π = 0.56 m, Hs/λp = 7.1.
        let steep = Spectrum::Jonswap {
            hs: 4.0,
            tp: 0.6,
            gamma: None,
        };
        let sea = sea_state(&steep, &default_grid(&steep, 9.81), 9.81).unwrap();
        assert!(
            sea.notices
                .iter()
                .any(|n| matches!(n, Notice::Warning(w) if w.contains("steeper than breaking")))
        );
        let spread = energy_distribution(&steep, 9.81);
        let lambda = 9.81 * 0.6f64.powi(2) / (2.0 * PI);
        assert!((spread.steepness(9.81) / (4.0 / lambda) - 1.0).abs() < 0.01);
        // Hs 4 m, Tp 10 s: λp = 156 m, Hs/λp = 0.026: nothing said.
        let ordinary = Spectrum::Jonswap {
            hs: 4.0,
            tp: 10.0,
            gamma: None,
        };
        let sea = sea_state(&ordinary, &default_grid(&ordinary, 9.81), 9.81).unwrap();
        assert!(sea.notices.is_empty(), "{:?}", sea.notices);
    }

    #[test]
    fn a_grid_that_misses_over_1_percent_of_m0_says_how_much() {
        let s = Spectrum::Jonswap {
            hs: 4.0,
            tp: 10.0,
            gamma: None,
        };
        let omega: Vec<f64> = (2..=100).map(|k| k as f64 * 0.01).collect();
        let sea = sea_state(&s, &omega, 9.81).unwrap();
        let whole = energy_distribution(&s, 9.81).total;
        assert!((sea.grid_share - sea.moments[0] / whole).abs() < 1e-12);
        let said = format!("{:.2} %", 100.0 * sea.grid_share);
        assert!(
            sea.notices
                .iter()
                .any(|n| matches!(n, Notice::Warning(w) if w.contains(&said))),
            "{:?}",
            sea.notices
        );
    }

    #[test]
    fn bad_parameters_are_named() {
        let e = Spectrum::Jonswap {
            hs: 4.0,
            tp: 10.0,
            gamma: Some(0.5),
        }
        .check()
        .unwrap_err();
        assert!(e.to_string().starts_with("γ:"));
        let e = Spectrum::ModifiedPm {
            hs: f64::NAN,
            period: Period::Modal(9.0),
        }
        .check()
        .unwrap_err();
        assert!(e.to_string().starts_with("Hs:"));
    }
}
