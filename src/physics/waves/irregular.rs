//! Irregular long-crested seas in time: the wave elevation at CO and the
//! first-order wave excitation as sums of harmonic components of random
//! phase (the random-phase method; Fossen 2021, §10.2.3; DNV-RP-C205
//! §3.3.2):
//!
//! ζ(t) = Σ a_k cos(ω_k t + ε_k),  τ(t) = Σ Re{X(ω_k, β) a_k e^{i(ω_k t + ε_k)}},
//!
//! a_k = √(2 S(ω_k) Δω), in the phase convention of [`super`]: the crest of
//! component k is at CO when ω_k t + ε_k = 0.
//!
//! The frequencies split the sea's energetic range into N equal bins with
//! one frequency drawn uniformly inside each, so that the record does not
//! repeat after 2π/Δω as one of equally spaced frequencies would. The
//! draws come from ChaCha8 seeded with the seed given (portable: the same
//! seed gives the same sea on every machine). The elevation's variance is
//! Σ a_k²/2, the spectrum's m₀ over the range to within the sampling of S:
//!
//! ```
//! use hydro::physics::waves::irregular::{Components, components};
//! use hydro::physics::waves::spectrum::{Period, Spectrum};
//!
//! let sea = Spectrum::ModifiedPm { hs: 4.0, period: Period::Modal(10.0) };
//! let c = components(&Components { spectrum: &sea, g: 9.81, range: (0.2, 3.0), count: 2000, seed: 7 }).unwrap();
//! let variance: f64 = c.iter().map(|k| k.amplitude * k.amplitude / 2.0).sum();
//! assert!((variance - 1.0).abs() < 0.01); // Hs²/16 = 1 m², 99.8 % of it in 0.2…3 rad/s
//! // The same seed, the same sea.
//! let again = components(&Components { spectrum: &sea, g: 9.81, range: (0.2, 3.0), count: 2000, seed: 7 }).unwrap();
//! assert_eq!(c, again);
//! ```

use super::spectrum::Spectrum;
use super::statistics::rao_at;
use super::{ComplexVector6, Excitation, heading_excitation};
use crate::physics::motion::periods::OscillationProblem;
use crate::physics::{Notice, PhysicsError, Vector6, WorkBound};
use nalgebra::Complex;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{Rng, SeedableRng};

/// Components a sea may have: each is evaluated at every step of a run.
pub const SEA_COMPONENTS: WorkBound = WorkBound {
    most: 10_000,
    each: "a wave component",
};

/// One harmonic component of the sea.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveComponent {
    /// ω_k (rad/s).
    pub omega: f64,
    /// a_k = √(2 S(ω_k) Δω) (m).
    pub amplitude: f64,
    /// ε_k (rad) in [0, 2π).
    pub phase: f64,
}

/// What the components are drawn from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Components<'a> {
    pub spectrum: &'a Spectrum,
    pub g: f64,
    /// The frequency range (rad/s) the components fill.
    pub range: (f64, f64),
    pub count: usize,
    pub seed: u64,
}

/// A uniform draw in [0, 1) from the top 53 bits of the generator's next
/// word (every value a multiple of 2⁻⁵³).
fn unit(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// The sea's components: `count` equal bins over `range`, in each a
/// frequency drawn uniformly in the bin and then a phase uniformly in
/// [0, 2π), in that order, bin after bin.
pub fn components(request: &Components) -> Result<Vec<WaveComponent>, PhysicsError> {
    request.spectrum.check()?;
    let (lo, hi) = request.range;
    if !(lo > 0.0 && hi > lo && hi.is_finite()) {
        return Err(PhysicsError::InvalidValue {
            what: "frequency range of the sea".into(),
            expected: "0 < ω_lo < ω_hi".into(),
            got: format!("{lo} to {hi} rad/s"),
        });
    }
    if request.count == 0 || request.count > SEA_COMPONENTS.most {
        return Err(PhysicsError::InvalidValue {
            what: "number of wave components".into(),
            expected: format!("1 to {}", SEA_COMPONENTS.most),
            got: request.count.to_string(),
        });
    }
    let step = (hi - lo) / request.count as f64;
    let mut rng = ChaCha8Rng::seed_from_u64(request.seed);
    (0..request.count)
        .map(|k| {
            let omega = lo + (k as f64 + unit(&mut rng)) * step;
            let phase = 2.0 * std::f64::consts::PI * unit(&mut rng);
            let density = request.spectrum.density(omega, request.g);
            if !density.is_finite() {
                return Err(PhysicsError::NonFinite(format!(
                    "the spectral density at ω = {omega} rad/s"
                )));
            }
            Ok(WaveComponent {
                omega,
                amplitude: (2.0 * density * step).sqrt(),
                phase,
            })
        })
        .collect()
}

/// An irregular sea from one heading acting on a vessel: its components
/// and, for each, the complex force amplitude C_k = X(ω_k, β) a_k e^{iε_k}.
#[derive(Debug, Clone, PartialEq)]
pub struct IrregularSea {
    pub spectrum: Spectrum,
    /// β (rad) in [0, 2π).
    pub heading: f64,
    /// The seed the frequencies and phases were drawn with.
    pub seed: u64,
    pub components: Vec<WaveComponent>,
    /// C_k, split into real and imaginary parts for the sums in time.
    force_re: Vec<[f64; 6]>,
    force_im: Vec<[f64; 6]>,
    /// The spectrum's peak frequency (rad/s), on a 0.001 rad/s grid.
    pub peak_omega: f64,
    /// The range the components fill (rad/s).
    pub range: (f64, f64),
    /// The share of the spectrum's m₀ inside the range.
    pub energy_share: f64,
    /// The heading's excitation is a mirror image of the data's.
    pub mirrored: bool,
    /// The heading's excitation is interpolated between the data's.
    pub interpolated: bool,
    pub notices: Vec<Notice>,
}

impl IrregularSea {
    /// ζ(t) at CO (m), positive up, summed directly.
    pub fn elevation(&self, t: f64) -> f64 {
        self.components
            .iter()
            .map(|c| c.amplitude * (c.omega * t + c.phase).cos())
            .sum()
    }

    /// τ(t) = Σ Re{C_k e^{iω_k t}} (N, N·m), BODY axes about CO, summed
    /// directly (each call N sines and cosines; a run in time takes
    /// [`IrregularSea::force_record`]).
    pub fn force(&self, t: f64) -> Vector6<f64> {
        let mut tau = [0.0; 6];
        for ((c, re), im) in self
            .components
            .iter()
            .zip(&self.force_re)
            .zip(&self.force_im)
        {
            let (s, co) = (c.omega * t).sin_cos();
            for i in 0..6 {
                tau[i] += re[i] * co - im[i] * s;
            }
        }
        Vector6::from(tau)
    }

    /// Σ a_k²/2: the variance of ζ (m²).
    pub fn variance(&self) -> f64 {
        self.components
            .iter()
            .map(|c| 0.5 * c.amplitude * c.amplitude)
            .sum()
    }

    /// ζ at t_j = j·step, j < count ([`harmonic_sums`]).
    pub fn elevation_series(&self, step: f64, count: usize) -> Vec<f64> {
        let omega: Vec<f64> = self.components.iter().map(|c| c.omega).collect();
        let coefficients: Vec<[Complex<f64>; 1]> = self
            .components
            .iter()
            .map(|c| [Complex::from_polar(c.amplitude, c.phase)])
            .collect();
        harmonic_sums(&omega, &coefficients, step, count)
            .into_iter()
            .map(|[z]| z)
            .collect()
    }

    /// The force over [0, duration] as a [`ForceRecord`]: τ and dτ/dt summed
    /// on a grid of step 0.15/ω_max ([`harmonic_sums`]), so that the cubic
    /// Hermite interpolation between its points is within (0.15)⁴/384 =
    /// 1.3e-6 of each component's amplitude. Refused beyond
    /// [`FORCE_RECORD_WORK`] component-samples, with the `output_samples`
    /// of the elevation printed beside the motion.
    pub fn force_record(
        &self,
        duration: f64,
        output_samples: f64,
    ) -> Result<ForceRecord, PhysicsError> {
        let highest = self.components.iter().map(|c| c.omega).fold(0.0, f64::max);
        let step = RECORD_RESOLUTION / highest;
        let count = (duration / step).ceil() + 2.0;
        let work = (count + output_samples) * self.components.len() as f64;
        if !(duration.is_finite() && duration > 0.0 && work <= FORCE_RECORD_WORK) {
            return Err(PhysicsError::InvalidValue {
                what: "length of the sea in time".into(),
                expected: format!(
                    "at most {FORCE_RECORD_WORK:.0e} component-samples (components × (duration × ω_max/{RECORD_RESOLUTION} + output samples)): a shorter --duration, fewer --components or a longer --output-step"
                ),
                got: format!(
                    "{} components up to {highest:.4} rad/s over {duration} s, {work:.3e}",
                    self.components.len()
                ),
            });
        }
        let omega: Vec<f64> = self.components.iter().map(|c| c.omega).collect();
        let coefficients: Vec<[Complex<f64>; 12]> = self
            .force_re
            .iter()
            .zip(&self.force_im)
            .zip(&omega)
            .map(|((re, im), &w)| {
                std::array::from_fn(|c| {
                    let value = Complex::new(re[c % 6], im[c % 6]);
                    // d/dt Re{C e^{iωt}} = Re{iω C e^{iωt}}.
                    if c < 6 {
                        value
                    } else {
                        value * Complex::new(0.0, w)
                    }
                })
            })
            .collect();
        let sums = harmonic_sums(&omega, &coefficients, step, count as usize);
        Ok(ForceRecord {
            step,
            values: sums.iter().map(|s| std::array::from_fn(|i| s[i])).collect(),
            slopes: sums
                .iter()
                .map(|s| std::array::from_fn(|i| s[6 + i]))
                .collect(),
        })
    }

    /// The sea's steady state at t = 0 of a linear response: η = Σ Re{ξ_k},
    /// η̇ = Σ Re{iω_k ξ_k}, ξ_k = `response(ω_k, C_k)` (the motion under the
    /// component's force). A run started there has no start-up transient,
    /// and a DOF held by damping alone does not drift off with the velocity
    /// a start at rest would leave it.
    pub fn steady_state(
        &self,
        response: impl Fn(f64, &ComplexVector6) -> Result<ComplexVector6, PhysicsError>,
    ) -> Result<(Vector6<f64>, Vector6<f64>), PhysicsError> {
        let mut eta = Vector6::zeros();
        let mut velocity = Vector6::zeros();
        for ((c, re), im) in self
            .components
            .iter()
            .zip(&self.force_re)
            .zip(&self.force_im)
        {
            let force = ComplexVector6::from_fn(|i, _| Complex::new(re[i], im[i]));
            let xi = response(c.omega, &force)?;
            eta += xi.map(|x| x.re);
            velocity += xi.map(|x| (x * Complex::new(0.0, c.omega)).re);
        }
        Ok((eta, velocity))
    }

    /// The scale of the force on each DOF: Σ_k |C_k,i|.
    pub fn force_scale(&self) -> [f64; 6] {
        let mut scale = [0.0; 6];
        for (re, im) in self.force_re.iter().zip(&self.force_im) {
            for i in 0..6 {
                scale[i] += re[i].hypot(im[i]);
            }
        }
        scale
    }
}

/// ω_max times the step of a [`ForceRecord`].
const RECORD_RESOLUTION: f64 = 0.15;

/// Component-samples a force record and its elevation may take (two or
/// three seconds of sums, some 6 ns each on this project's machine: each
/// sample of the record sums τ and dτ/dt of six DOFs): 200 components over
/// three hours take 4e7, 1000 sampled every 0.1 s 3.1e8.
pub const FORCE_RECORD_WORK: f64 = 4e8;

/// The sea's force sampled with its slope on a uniform grid from t = 0.
#[derive(Debug, Clone, PartialEq)]
pub struct ForceRecord {
    step: f64,
    values: Vec<[f64; 6]>,
    slopes: Vec<[f64; 6]>,
}

impl ForceRecord {
    /// τ(t) by cubic Hermite interpolation of the samples and slopes either
    /// side of t (held at the ends outside the record).
    pub fn at(&self, t: f64) -> Vector6<f64> {
        let last = self.values.len() - 1;
        let x = (t / self.step).clamp(0.0, last as f64);
        let j = (x.floor() as usize).min(last.saturating_sub(1));
        if last == 0 {
            return Vector6::from(self.values[0]);
        }
        let s = x - j as f64;
        let (s2, s3) = (s * s, s * s * s);
        let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
        let h10 = (s3 - 2.0 * s2 + s) * self.step;
        let h01 = 3.0 * s2 - 2.0 * s3;
        let h11 = (s3 - s2) * self.step;
        let (v0, v1, m0, m1) = (
            &self.values[j],
            &self.values[j + 1],
            &self.slopes[j],
            &self.slopes[j + 1],
        );
        Vector6::from_fn(|i, _| h00 * v0[i] + h10 * m0[i] + h01 * v1[i] + h11 * m1[i])
    }
}

/// Samples between which the phasors are advanced by rotation before being
/// recomputed from sines and cosines (their rounding stays near 1e-13).
const RESEED: usize = 1024;

/// Σ_k Re{c_{k,ch} e^{iω_k t_j}} for every channel ch at t_j = j·step,
/// j < count: the phasors e^{iω_k t_j} advanced from one sample to the next by
/// the rotation e^{iω_k step}, so that each sample costs multiplications only.
pub fn harmonic_sums<const CHANNELS: usize>(
    omega: &[f64],
    coefficients: &[[Complex<f64>; CHANNELS]],
    step: f64,
    count: usize,
) -> Vec<[f64; CHANNELS]> {
    let rotation: Vec<Complex<f64>> = omega
        .iter()
        .map(|w| Complex::from_polar(1.0, w * step))
        .collect();
    let mut phasor = vec![Complex::new(1.0, 0.0); omega.len()];
    let mut out = Vec::with_capacity(count);
    for j in 0..count {
        if j % RESEED == 0 {
            let t = j as f64 * step;
            for (p, w) in phasor.iter_mut().zip(omega) {
                *p = Complex::from_polar(1.0, w * t);
            }
        }
        let mut sum = [0.0; CHANNELS];
        for ((p, c), r) in phasor.iter_mut().zip(coefficients).zip(&rotation) {
            for (slot, c) in sum.iter_mut().zip(c) {
                *slot += c.re * p.re - c.im * p.im;
            }
            *p *= r;
        }
        out.push(sum);
    }
    out
}

/// What an irregular sea on a vessel is made from.
#[derive(Debug, Clone, PartialEq)]
pub struct SeaRequest<'a> {
    pub problem: &'a OscillationProblem,
    pub excitation: &'a Excitation,
    pub spectrum: Spectrum,
    pub g: f64,
    /// β (rad), as [`super::rao_study`] takes it.
    pub heading: f64,
    pub components: usize,
    pub seed: u64,
}

/// The shares of m₀ left out below and above the sea's range: 0.05 % below,
/// 0.2 % above (the long ω⁻⁵ tail, about 5 ω_p for Pierson–Moskowitz, which
/// moves a ship little and would take components from the peak).
const LOW_TAIL: f64 = 5e-4;
const HIGH_TAIL: f64 = 2e-3;

/// The irregular sea of `request`: its components ([`components`]) over the
/// spectrum's range holding all but 0.05 % of m₀ below and 0.2 % above, cut to the
/// excitation's frequencies (a warning when that keeps less than 99 % of
/// m₀), each with the excitation of the heading ([`heading_excitation`])
/// interpolated at its frequency ([`rao_at`]).
pub fn irregular_sea(request: &SeaRequest) -> Result<IrregularSea, PhysicsError> {
    request.spectrum.check()?;
    let heading = heading_excitation(request.problem, request.excitation, request.heading)?;
    let table = &request.excitation.omega;
    let (data_lo, data_hi) = (table[0], table[table.len() - 1]);
    let spread = super::spectrum::energy_distribution(&request.spectrum, request.g);
    let (lo, hi) = (
        spread.quantile(LOW_TAIL).max(data_lo),
        spread.quantile(1.0 - HIGH_TAIL).min(data_hi),
    );
    if hi.partial_cmp(&lo) != Some(std::cmp::Ordering::Greater) {
        return Err(PhysicsError::NoSolution(format!(
            "the sea's energy lies at {:.4} to {:.4} rad/s, outside the excitation's frequencies ({data_lo} to {data_hi} rad/s)",
            spread.quantile(LOW_TAIL),
            spread.quantile(1.0 - HIGH_TAIL)
        )));
    }
    let energy_share = spread.share(lo, hi);
    let mut notices = super::heading_notices(heading.mirrored, heading.interpolated);
    if energy_share < 0.99 {
        notices.push(Notice::Warning(format!(
            "the excitation's frequencies ({data_lo:.4} to {data_hi:.4} rad/s) hold {:.1} % of the sea's energy: the sea in time has that share only",
            100.0 * energy_share
        )));
    }
    let components = components(&Components {
        spectrum: &request.spectrum,
        g: request.g,
        range: (lo, hi),
        count: request.components,
        seed: request.seed,
    })?;
    let mut force_re = Vec::with_capacity(components.len());
    let mut force_im = Vec::with_capacity(components.len());
    for c in &components {
        let x = rao_at(table, &heading.force, c.omega).ok_or_else(|| {
            PhysicsError::NoSolution(format!(
                "ω = {} rad/s lies outside the excitation's frequencies",
                c.omega
            ))
        })?;
        let scaled: ComplexVector6 = x * Complex::from_polar(c.amplitude, c.phase);
        force_re.push(std::array::from_fn(|i| scaled[i].re));
        force_im.push(std::array::from_fn(|i| scaled[i].im));
    }
    Ok(IrregularSea {
        spectrum: request.spectrum,
        heading: heading.heading,
        seed: request.seed,
        components,
        force_re,
        force_im,
        peak_omega: spread.peak,
        range: (lo, hi),
        energy_share,
        mirrored: heading.mirrored,
        interpolated: heading.interpolated,
        notices,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::motion::added_mass::AddedMass;
    use crate::physics::waves::spectrum::Period;
    use nalgebra::Matrix6;

    fn spectrum() -> Spectrum {
        Spectrum::ModifiedPm {
            hs: 3.0,
            period: Period::Modal(9.0),
        }
    }

    #[test]
    fn each_bin_holds_one_frequency_and_other_seeds_give_other_seas() {
        let s = spectrum();
        let request = Components {
            spectrum: &s,
            g: 9.81,
            range: (0.3, 2.3),
            count: 100,
            seed: 1,
        };
        let c = components(&request).unwrap();
        for (k, w) in c.iter().enumerate() {
            let bin = 0.3 + 0.02 * k as f64;
            assert!(
                w.omega >= bin && w.omega < bin + 0.02 + 1e-12,
                "{k}: {}",
                w.omega
            );
            assert!((0.0..2.0 * std::f64::consts::PI).contains(&w.phase));
            // a_k² / 2 = S(ω_k) Δω, from the spectrum's own formula.
            let s = s.density(w.omega, 9.81);
            assert!((w.amplitude * w.amplitude / 2.0 - s * 0.02).abs() < 1e-15);
        }
        let other = components(&Components { seed: 2, ..request }).unwrap();
        assert!(c.iter().zip(&other).all(|(a, b)| a.phase != b.phase));
        assert!(
            components(&Components {
                count: 0,
                ..request
            })
            .is_err()
        );
        assert!(
            components(&Components {
                count: 10_001,
                ..request
            })
            .is_err()
        );
        assert!(
            components(&Components {
                range: (0.5, 0.5),
                ..request
            })
            .is_err()
        );
    }

    #[test]
    fn the_force_is_the_excitation_times_each_component() {
        // A heave force X = 1000 e^{iπ/3} N/m at every ω: τ₃(t) =
        // Σ 1000 a_k cos(ω_k t + ε_k + π/3), written out.
        let problem = OscillationProblem {
            restoring: Matrix6::identity(),
            rigid_body_mass: Matrix6::identity(),
            added_mass: AddedMass::Constant {
                added_mass: Matrix6::zeros(),
                damping: Matrix6::zeros(),
            },
            external_damping: Matrix6::zeros(),
        };
        let mut x = ComplexVector6::zeros();
        x[2] = Complex::from_polar(1000.0, std::f64::consts::FRAC_PI_3);
        let excitation =
            Excitation::new(vec![0.1, 5.0], vec![std::f64::consts::PI], vec![vec![x, x]]).unwrap();
        let sea = irregular_sea(&SeaRequest {
            problem: &problem,
            excitation: &excitation,
            spectrum: spectrum(),
            g: 9.81,
            heading: std::f64::consts::PI,
            components: 50,
            seed: 3,
        })
        .unwrap();
        for t in [0.0, 1.7, 400.0] {
            let direct: f64 = sea
                .components
                .iter()
                .map(|c| {
                    1000.0
                        * c.amplitude
                        * (c.omega * t + c.phase + std::f64::consts::FRAC_PI_3).cos()
                })
                .sum();
            let tau = sea.force(t);
            assert!(
                (tau[2] - direct).abs() < 1e-9 * 1000.0,
                "{t}: {} {direct}",
                tau[2]
            );
            assert_eq!(tau[0], 0.0);
        }
        assert!((sea.peak_omega - 2.0 * std::f64::consts::PI / 9.0).abs() < 1e-3);
        // The record interpolated between its samples against the direct
        // sum: within 1.3e-6 of Σ|C_k| (the Hermite bound), over an hour
        // (the phasors reseeded every 1024 samples).
        let record = sea.force_record(3600.0, 0.0).unwrap();
        let scale = sea.force_scale()[2];
        for k in 0..2000 {
            let t = 3600.0 * ((k as f64 * 0.618_034) % 1.0);
            let error = (record.at(t)[2] - sea.force(t)[2]).abs();
            assert!(error < 1.3e-6 * scale, "t = {t}: {error} of {scale}");
        }
        // The elevation by rotated phasors against its direct sum.
        let series = sea.elevation_series(0.37, 10_000);
        for (j, z) in series.iter().enumerate().step_by(97) {
            assert!((z - sea.elevation(j as f64 * 0.37)).abs() < 1e-10, "{j}");
        }
        // The range holds all but 0.25 % of m₀.
        assert!(
            (sea.energy_share - 0.9975).abs() < 1e-4,
            "{}",
            sea.energy_share
        );
        // Outside the data's frequencies the sea is refused.
        let narrow = Excitation::new(vec![4.0, 5.0], vec![0.0], vec![vec![x, x]]).unwrap();
        let err = irregular_sea(&SeaRequest {
            problem: &problem,
            excitation: &narrow,
            spectrum: spectrum(),
            g: 9.81,
            heading: 0.0,
            components: 50,
            seed: 3,
        })
        .unwrap_err();
        assert!(err.to_string().contains("outside the excitation"), "{err}");
    }
}
