//! Short-term statistics of the motions in an irregular sea: response
//! spectra S_ξ(ω) = |ξ(ω)|² S(ω) of each DOF (long-crested waves of one
//! heading), their moments, and the Rayleigh statistics of a narrow-banded
//! Gaussian response (Fossen 2021, §10.2.1; Ochi 1998, ch. 8).
//!
//! A heave of m₀ = 0.25 m² and m₂ = 0.0625 m²/s² (T_z = 4π s) over three
//! hours: significant amplitude 2√m₀ = 1 m, and the most probable largest
//! amplitude √(2 m₀ ln N) with N = 10 800/T_z zero up-crossings:
//!
//! ```
//! use hydro::physics::waves::statistics::response_statistics;
//!
//! let s = response_statistics(0.25, 0.0625, 0.0625 * 0.25, 10_800.0);
//! assert_eq!(s.significant_amplitude, 1.0);
//! let tz = 4.0 * std::f64::consts::PI;
//! assert!((s.zero_crossing_period.unwrap() - tz).abs() < 1e-12);
//! let n: f64 = 10_800.0 / tz;
//! assert!((s.most_probable_maximum.unwrap() - (0.5 * n.ln()).sqrt()).abs() < 1e-12);
//! ```

use super::ComplexVector6;
use super::spectrum::{Spectrum, spectral_moments};
use crate::physics::PhysicsError;
use nalgebra::Complex;

/// The RAO at ω, linear in its real and imaginary parts between the
/// table's frequencies (as MSS's `waveMotionRAO` interpolates, which keeps
/// the phase from wrapping); `None` outside the table.
pub fn rao_at(omega_table: &[f64], raos: &[ComplexVector6], omega: f64) -> Option<ComplexVector6> {
    let n = omega_table.len();
    if n == 0 || raos.len() != n || !(omega >= omega_table[0] && omega <= omega_table[n - 1]) {
        return None;
    }
    if n == 1 {
        return Some(raos[0]);
    }
    let k = omega_table.partition_point(|&w| w <= omega).clamp(1, n - 1);
    let t = (omega - omega_table[k - 1]) / (omega_table[k] - omega_table[k - 1]);
    Some(raos[k - 1] * Complex::new(1.0 - t, 0.0) + raos[k] * Complex::new(t, 0.0))
}

/// One DOF's response statistics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResponseStatistics {
    /// m₀, m₂, m₄ of the response spectrum (units² · s^−n).
    pub m0: f64,
    pub m2: f64,
    pub m4: f64,
    /// √m₀.
    pub rms: f64,
    /// 2√m₀: the significant (single) amplitude, the mean of the highest
    /// third of the amplitudes.
    pub significant_amplitude: f64,
    /// T_z = 2π √(m₀/m₂) (s).
    pub zero_crossing_period: Option<f64>,
    /// √(2 m₀ ln N), N = duration/T_z: the most probable largest amplitude
    /// in the duration (Rayleigh).
    pub most_probable_maximum: Option<f64>,
    /// ε = √(1 − m₂²/(m₀ m₄)), the spectral bandwidth.
    pub bandwidth: Option<f64>,
}

/// The statistics of a response spectrum's moments over `duration` s.
pub fn response_statistics(m0: f64, m2: f64, m4: f64, duration: f64) -> ResponseStatistics {
    let turn = 2.0 * std::f64::consts::PI;
    let tz = (m0 > 0.0 && m2 > 0.0).then(|| turn * (m0 / m2).sqrt());
    let mpm = tz
        .map(|tz| duration / tz)
        .filter(|&n| n > 1.0)
        .map(|n| (2.0 * m0 * n.ln()).sqrt());
    let bandwidth = (m0 > 0.0 && m4 > 0.0).then(|| (1.0 - m2 * m2 / (m0 * m4)).max(0.0).sqrt());
    ResponseStatistics {
        m0,
        m2,
        m4,
        rms: m0.sqrt(),
        significant_amplitude: 2.0 * m0.sqrt(),
        zero_crossing_period: tz,
        most_probable_maximum: mpm,
        bandwidth,
    }
}

/// Frequencies the response spectra are integrated on: each a RAO
/// interpolation and six products.
pub const RESPONSE_SPECTRUM_POINTS: crate::physics::WorkBound = crate::physics::WorkBound {
    most: 1_000_000,
    each: "a response spectrum value",
};

/// The six response spectra |ξ_i(ω)|² S(ω) on `omega` (inside the RAO
/// table), and the statistics of each over `duration` s. Rotations in rad.
pub fn response_spectra(
    spectrum: &Spectrum,
    g: f64,
    (omega_table, raos): (&[f64], &[ComplexVector6]),
    omega: &[f64],
    duration: f64,
) -> Result<(Vec<[f64; 6]>, [ResponseStatistics; 6]), PhysicsError> {
    spectrum.check()?;
    let values = omega
        .iter()
        .map(|&w| {
            let xi = rao_at(omega_table, raos, w).ok_or_else(|| {
                PhysicsError::NoSolution(format!(
                    "ω = {w} rad/s lies outside the RAOs' frequencies ({} to {} rad/s)",
                    omega_table.first().copied().unwrap_or(f64::NAN),
                    omega_table.last().copied().unwrap_or(f64::NAN)
                ))
            })?;
            let s = spectrum.density(w, g);
            Ok(std::array::from_fn(|i| xi[i].norm_sqr() * s))
        })
        .collect::<Result<Vec<[f64; 6]>, PhysicsError>>()?;
    let stats = std::array::from_fn(|i| {
        let column: Vec<f64> = values.iter().map(|v| v[i]).collect();
        let [m0, _, m2, m4] = spectral_moments(omega, &column);
        response_statistics(m0, m2, m4, duration)
    });
    Ok((values, stats))
}

/// What `hydro motions` asks: a vessel's problem and excitation, one
/// long-crested sea from one heading, and the time the statistics are for.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionsRequest<'a> {
    pub problem: &'a crate::physics::periods::OscillationProblem,
    pub excitation: &'a super::Excitation,
    /// β (rad), as [`super::rao_study`] takes it.
    pub heading: f64,
    pub spectrum: Spectrum,
    pub g: f64,
    /// s.
    pub duration: f64,
    /// Points (m, BODY axes from CO) whose motions are asked for too.
    pub points: &'a [nalgebra::Vector3<f64>],
    /// The cos-2s spreading exponent s of a short-crested sea
    /// ([`super::spreading::cos_2s`]); `None` long-crested.
    pub spreading: Option<f64>,
}

/// The statistics of a point's motion along x, y and z: its displacement
/// s_P = s + θ × r ([`super::point_motion`]), velocity iω s_P and
/// acceleration −ω² s_P, each from its spectrum |·|² S(ω).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointStatistics {
    /// m.
    pub displacement: [ResponseStatistics; 3],
    /// m/s.
    pub velocity: [ResponseStatistics; 3],
    /// m/s².
    pub acceleration: [ResponseStatistics; 3],
}

/// The motions in a sea state.
#[derive(Debug, Clone, PartialEq)]
pub struct Motions {
    /// The integration grid: uniform over the RAOs' frequencies.
    pub omega: Vec<f64>,
    /// S(ω) of the waves on the grid.
    pub wave: Vec<f64>,
    /// |ξ_i|² S(ω), rotations in rad.
    pub response: Vec<[f64; 6]>,
    pub statistics: [ResponseStatistics; 6],
    /// Each requested point's, in the request's order.
    pub points: Vec<PointStatistics>,
    /// The waves' own statistics on the grid (their significant amplitude is
    /// H_s/2 when the grid holds the whole spectrum).
    pub wave_statistics: ResponseStatistics,
    /// The share of the spectrum's m₀ (on 0.005 … 10 rad/s) inside the
    /// RAOs' frequencies: below 0.99 the motions miss part of the sea.
    pub energy_share: f64,
    pub mirrored: bool,
    /// The heading lies between the data's: its excitation is interpolated.
    pub interpolated: bool,
    pub notices: Vec<crate::physics::Notice>,
}

/// Points of the uniform grid the response spectra are integrated on.
const GRID_POINTS: usize = 4000;

/// The mean heading's directions and their weights: the heading alone, or
/// spread by cos-2s of exponent `s` ([`super::spreading::cos_2s`]).
fn directions(heading: f64, spreading: Option<f64>) -> Result<Vec<(f64, f64)>, PhysicsError> {
    let full_turn = 2.0 * std::f64::consts::PI;
    Ok(match spreading {
        None => vec![(heading.rem_euclid(full_turn), 1.0)],
        Some(s) => super::spreading::cos_2s(s)?
            .into_iter()
            .map(|(theta, w)| ((heading + theta).rem_euclid(full_turn), w))
            .collect(),
    })
}

/// The RAOs of each direction on the uniform grid the spectra are
/// integrated on, the wave spectrum there, and each direction's weight.
struct SpreadGrid {
    omega: Vec<f64>,
    wave: Vec<f64>,
    /// `xi[h][k]`: ξ of the study's heading h at omega[k].
    xi: Vec<Vec<ComplexVector6>>,
    weights: Vec<f64>,
}

impl SpreadGrid {
    fn new(
        raos: &super::MotionRaos,
        directions: &[(f64, f64)],
        spectrum: &Spectrum,
        g: f64,
    ) -> Result<SpreadGrid, PhysicsError> {
        let (lo, hi) = (raos.omega[0], raos.omega[raos.omega.len() - 1]);
        // Each heading's weight (the study's headings are sorted).
        let weights = raos
            .headings
            .iter()
            .map(|h| {
                directions
                    .iter()
                    .filter(|d| (d.0 - h).abs() < 1e-9)
                    .map(|d| d.1)
                    .sum()
            })
            .collect();
        let omega: Vec<f64> = (0..GRID_POINTS)
            .map(|k| lo + (hi - lo) * k as f64 / (GRID_POINTS - 1) as f64)
            .collect();
        let wave = omega.iter().map(|&w| spectrum.density(w, g)).collect();
        let xi = raos
            .motion
            .iter()
            .map(|row| {
                omega
                    .iter()
                    .map(|&w| rao_at(&raos.omega, row, w))
                    .collect::<Option<Vec<_>>>()
                    .ok_or_else(|| {
                        PhysicsError::NoSolution("the grid left the RAOs' frequencies".into())
                    })
            })
            .collect::<Result<_, _>>()?;
        Ok(SpreadGrid {
            omega,
            wave,
            xi,
            weights,
        })
    }

    /// Σ_h w_h f(ξ_h(ω_k)) S(ω_k) on the grid: the spectrum of the
    /// response whose squared transfer function f gives.
    fn spectrum(&self, f: &dyn Fn(&ComplexVector6) -> f64) -> Vec<f64> {
        (0..self.omega.len())
            .map(|k| {
                self.xi
                    .iter()
                    .zip(&self.weights)
                    .map(|(row, w)| w * f(&row[k]))
                    .sum::<f64>()
                    * self.wave[k]
            })
            .collect()
    }
}

/// The statistics of the point at `r` (BODY axes from CO): its displacement
/// s + θ × r ([`super::point_motion`]) along x, y, z, and its velocity and
/// acceleration, whose spectra are ω² and ω⁴ times the displacement's.
fn point_statistics(
    grid: &SpreadGrid,
    r: &nalgebra::Vector3<f64>,
    duration: f64,
) -> PointStatistics {
    let displacement: [Vec<f64>; 3] =
        std::array::from_fn(|a| grid.spectrum(&|x| super::point_motion(x, r)[a].norm_sqr()));
    let of = |order: i32| -> [ResponseStatistics; 3] {
        std::array::from_fn(|a| {
            let column: Vec<f64> = displacement[a]
                .iter()
                .zip(&grid.omega)
                .map(|(d, w)| d * w.powi(2 * order))
                .collect();
            let [m0, _, m2, m4] = spectral_moments(&grid.omega, &column);
            response_statistics(m0, m2, m4, duration)
        })
    };
    PointStatistics {
        displacement: of(0),
        velocity: of(1),
        acceleration: of(2),
    }
}

/// The response spectra and statistics of `request`: the RAOs at the data's
/// frequencies ([`super::rao_study`]) at the mean heading, or at each of its
/// spread directions, interpolated ([`rao_at`]) onto a uniform grid of 4000
/// points over them; S_ξ(ω) = S(ω) Σ_j D(θ_j) Δθ |ξ(ω, β + θ_j)|² (long-
/// crested: the one direction's |ξ|² S).
pub fn motions(request: &MotionsRequest) -> Result<Motions, PhysicsError> {
    let directions = directions(request.heading, request.spreading)?;
    let headings: Vec<f64> = directions.iter().map(|d| d.0).collect();
    let study = super::rao_study(&super::RaoRequest {
        problem: request.problem,
        excitation: request.excitation,
        headings: Some(&headings),
        omegas: None,
    })
    .map_err(|e| match (request.spreading, e) {
        (Some(_), PhysicsError::InvalidValue { expected, got, .. }) => PhysicsError::NoSolution(
            format!("a short-crested sea spreads round the whole circle of headings: {got} lies outside the excitation's ({expected})"),
        ),
        (_, e) => e,
    })?;
    let raos = &study.raos;
    let (lo, hi) = (raos.omega[0], raos.omega[raos.omega.len() - 1]);
    if raos.omega.len() < 2 {
        return Err(PhysicsError::NoSolution(
            "the RAOs have one frequency: no spectrum can be integrated over them".into(),
        ));
    }
    let grid = SpreadGrid::new(raos, &directions, &request.spectrum, request.g)?;
    let (omega, wave) = (grid.omega.clone(), grid.wave.clone());
    let spread = |f: &dyn Fn(&ComplexVector6) -> f64| grid.spectrum(f);
    let columns: Vec<Vec<f64>> = (0..6).map(|i| spread(&|x| x[i].norm_sqr())).collect();
    let response: Vec<[f64; 6]> = (0..omega.len())
        .map(|k| std::array::from_fn(|i| columns[i][k]))
        .collect();
    let stats = |column: &[f64]| {
        let [m0, _, m2, m4] = spectral_moments(&omega, column);
        response_statistics(m0, m2, m4, request.duration)
    };
    let statistics = std::array::from_fn(|i| stats(&columns[i]));
    let points = request
        .points
        .iter()
        .map(|r| point_statistics(&grid, r, request.duration))
        .collect();
    let [m0, _, m2, m4] = spectral_moments(&omega, &wave);
    let whole = super::spectrum::energy_distribution(&request.spectrum, request.g).total;
    let energy_share = if whole > 0.0 { m0 / whole } else { 0.0 };
    let mut notices = study.notices.clone();
    if energy_share < 0.99 {
        notices.push(crate::physics::Notice::Warning(format!(
            "the RAOs' frequencies ({lo:.4} to {hi:.4} rad/s) hold {:.1} % of the sea's energy: the motions miss the rest",
            100.0 * energy_share
        )));
    }
    Ok(Motions {
        omega,
        wave,
        response,
        statistics,
        points,
        wave_statistics: response_statistics(m0, m2, m4, request.duration),
        energy_share,
        mirrored: study.mirrored,
        interpolated: !study.interpolated.is_empty(),
        notices,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_flat_rao_of_one_gives_the_waves_own_statistics() {
        // ξ = 1 at every ω: the response is the wave elevation, whose
        // significant amplitude is Hs/2.
        let table = [0.01, 10.0];
        let raos = [ComplexVector6::from_element(Complex::new(1.0, 0.0)); 2];
        let omega: Vec<f64> = (1..=99_900).map(|k| 0.01 + k as f64 * 1e-4).collect();
        let s = Spectrum::ModifiedPm {
            hs: 4.0,
            period: super::super::spectrum::Period::Modal(10.0),
        };
        let (_, stats) = response_spectra(&s, 9.81, (&table, &raos), &omega, 10_800.0).unwrap();
        // The grid ends at 10 rad/s: the tail beyond, A/(4·10⁴), is 2e-5 of m₀.
        assert!((stats[2].significant_amplitude - 2.0).abs() < 1e-4);
        // MPM in 3 h: √(2 m₀ ln(3 h/T_z)).
        let st = stats[2];
        let n = 10_800.0 / st.zero_crossing_period.unwrap();
        assert!((st.most_probable_maximum.unwrap() - (2.0 * st.m0 * n.ln()).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn interpolation_is_linear_in_re_and_im_and_refuses_outside() {
        let table = [1.0, 2.0];
        let a = ComplexVector6::from_element(Complex::new(1.0, 0.0));
        let b = ComplexVector6::from_element(Complex::new(0.0, 1.0));
        let mid = rao_at(&table, &[a, b], 1.5).unwrap();
        assert_eq!(mid[0], Complex::new(0.5, 0.5));
        assert!(rao_at(&table, &[a, b], 2.5).is_none());
    }

    #[test]
    fn a_spread_sea_weighs_each_direction_by_cos_2s() {
        // A diagonal body excited by X₁ = cos β, X₂ = sin β, X₃ = 1 (data
        // every 1°, so that no heading is interpolated): about β = 0 the
        // spread variances are the long-crested surge's times E[cos² θ] =
        // (1 + E[cos 2θ])/2, sway's E[sin² θ] times surge's, heave's the
        // same, with E[cos 2θ] = s(s − 1)/((s + 1)(s + 2)) (1e-10).
        use crate::physics::added_mass::AddedMass;
        use crate::physics::periods::OscillationProblem;
        use nalgebra::Matrix6;
        let problem = OscillationProblem {
            restoring: Matrix6::identity() * 4.0,
            rigid_body_mass: Matrix6::identity(),
            added_mass: AddedMass::Constant {
                added_mass: Matrix6::zeros(),
                damping: Matrix6::identity() * 0.5,
            },
            external_damping: Matrix6::zeros(),
        };
        let omega: Vec<f64> = (0..60).map(|k| 0.2 + 0.05 * k as f64).collect();
        let headings: Vec<f64> = (0..360).map(|d| (d as f64).to_radians()).collect();
        let force = headings
            .iter()
            .map(|b| {
                let mut x = ComplexVector6::zeros();
                x[0] = Complex::new(b.cos(), 0.0);
                x[1] = Complex::new(b.sin(), 0.0);
                x[2] = Complex::new(1.0, 0.0);
                vec![x; omega.len()]
            })
            .collect();
        let excitation = super::super::Excitation::new(omega, headings, force).unwrap();
        let run = |spreading: Option<f64>| {
            motions(&MotionsRequest {
                problem: &problem,
                excitation: &excitation,
                heading: 0.0,
                spectrum: Spectrum::Jonswap {
                    hs: 2.0,
                    tp: 3.0,
                    gamma: Some(3.3),
                },
                g: 9.81,
                duration: 10_800.0,
                points: &[],
                spreading,
            })
            .unwrap()
        };
        let long = run(None);
        for s in [1.0, 2.0, 10.0] {
            let spread = run(Some(s));
            let cos2 = s * (s - 1.0) / ((s + 1.0) * (s + 2.0));
            let m0 = |m: &Motions, i: usize| m.statistics[i].m0;
            let surge = long.statistics[0].m0;
            assert!(
                (m0(&spread, 0) / surge - (1.0 + cos2) / 2.0).abs() < 1e-10,
                "s {s}"
            );
            assert!(
                (m0(&spread, 1) / surge - (1.0 - cos2) / 2.0).abs() < 1e-10,
                "s {s}"
            );
            assert!(
                (m0(&spread, 2) / long.statistics[2].m0 - 1.0).abs() < 1e-10,
                "s {s}"
            );
        }
    }

    #[test]
    fn a_narrow_band_has_no_bandwidth() {
        // All energy at one frequency ω: m₂ = ω² m₀, m₄ = ω⁴ m₀, ε = 0.
        let st = response_statistics(2.0, 2.0 * 0.25, 2.0 * 0.0625, 3600.0);
        assert!(st.bandwidth.unwrap() < 1e-7);
        assert!((st.zero_crossing_period.unwrap() - 4.0 * std::f64::consts::PI).abs() < 1e-12);
    }
}
