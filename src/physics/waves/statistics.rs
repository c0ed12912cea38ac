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
use super::spectrum::Spectrum;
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

/// The frequencies every response spectrum of `motions` and `operability`
/// is integrated on, and their weights: Simpson's rule on each interval
/// between the data's frequencies (of A and B, and of X), uniform in each
/// with an even number of steps. A, B and X are linear in ω between the
/// data's frequencies, so the response is smooth inside each interval and
/// kinked at their ends: taking the data's frequencies as nodes keeps
/// Simpson's fourth order (one uniform grid across them is second order
/// at every kink). The RAOs are solved at each frequency, A, B and X
/// interpolated there as `rao --omegas` does.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseGrid {
    pub omega: Vec<f64>,
    /// ∫ f dω ≈ Σ_k weights_k f(omega_k).
    pub weights: Vec<f64>,
}

/// About how many frequencies the [`ResponseGrid`] spreads over the data's
/// range (each interval takes at least two steps).
pub const RESPONSE_GRID_POINTS: usize = 1000;

impl ResponseGrid {
    /// `points` (odd, at least 3) uniform frequencies from `lo` to `hi`,
    /// with Simpson's weights h/3 (1, 4, 2, 4, …, 4, 1).
    pub fn uniform(lo: f64, hi: f64, points: usize) -> ResponseGrid {
        let mut grid = ResponseGrid {
            omega: vec![lo],
            weights: vec![0.0],
        };
        grid.extend_to(hi, (points.max(3) - 1).div_ceil(2) * 2);
        grid
    }

    /// Simpson's rule over `nodes` (increasing): each interval between two
    /// of them in an even number of uniform steps, about `points` in all.
    pub fn over_nodes(nodes: &[f64], points: usize) -> ResponseGrid {
        let (lo, hi) = (nodes[0], nodes[nodes.len() - 1]);
        let target = (hi - lo) / points.max(2) as f64;
        let mut grid = ResponseGrid {
            omega: vec![lo],
            weights: vec![0.0],
        };
        for pair in nodes.windows(2) {
            let steps = ((pair[1] - pair[0]) / (2.0 * target)).ceil().max(1.0) as usize * 2;
            grid.extend_to(pair[1], steps);
        }
        grid
    }

    /// Adds Simpson's rule from the last frequency to `end` in `steps`
    /// (even) uniform steps.
    fn extend_to(&mut self, end: f64, steps: usize) {
        let start = self.omega[self.omega.len() - 1];
        let h = (end - start) / steps as f64;
        let last = self.weights.len() - 1;
        self.weights[last] += h / 3.0;
        for k in 1..=steps {
            self.omega.push(if k == steps {
                end
            } else {
                start + h * k as f64
            });
            let factor = if k == steps {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            self.weights.push(factor * h / 3.0);
        }
    }

    /// The grid over the frequencies where A, B and X are all known
    /// (`waves::rao::on_common_frequencies`), its nodes the data's frequencies
    /// there (the excitation's, and A and B's table).
    pub fn over_data(
        problem: &crate::physics::motion::periods::OscillationProblem,
        excitation: &super::Excitation,
    ) -> Result<ResponseGrid, PhysicsError> {
        let (common, _) = super::rao::on_common_frequencies(problem, excitation)?;
        let (lo, hi) = (common.omega[0], common.omega[common.omega.len() - 1]);
        if common.omega.len() < 2 || hi <= lo {
            return Err(PhysicsError::NoSolution(
                "the RAOs have one frequency: no spectrum can be integrated over them".into(),
            ));
        }
        let mut nodes = common.omega.clone();
        if let crate::physics::motion::added_mass::AddedMass::Table(table) = &problem.added_mass {
            nodes.extend(table.omega.iter().filter(|&&w| w > lo && w < hi));
        }
        nodes.sort_by(f64::total_cmp);
        // Nodes closer than 1e-9 of the range are one.
        nodes.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * (hi - lo));
        Ok(ResponseGrid::over_nodes(&nodes, RESPONSE_GRID_POINTS))
    }

    /// m₀, m₁, m₂, m₄ of a spectrum sampled on the grid (Simpson's rule).
    pub fn moments(&self, density: &[f64]) -> [f64; 4] {
        let mut m = [0.0; 4];
        for ((&w, &weight), &s) in self.omega.iter().zip(&self.weights).zip(density) {
            let ws = weight * s;
            m[0] += ws;
            m[1] += ws * w;
            m[2] += ws * w * w;
            m[3] += ws * w.powi(4);
        }
        m
    }

    /// The statistics over `duration` s of a response spectrum on the grid.
    pub fn statistics(&self, density: &[f64], duration: f64) -> ResponseStatistics {
        let [m0, _, m2, m4] = self.moments(density);
        response_statistics(m0, m2, m4, duration)
    }
}

/// What `hydro motions` asks: a vessel's problem and excitation, one
/// long-crested sea from one heading, and the time the statistics are for.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionsRequest<'a> {
    pub problem: &'a crate::physics::motion::periods::OscillationProblem,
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
    /// The integration grid ([`ResponseGrid`]).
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

/// The warning for a duration that holds fewer than one zero up-crossing of
/// a DOF that moves (its most probable maximum is then not defined).
fn short_duration_notice(
    statistics: &[ResponseStatistics; 6],
    duration: f64,
) -> Option<crate::physics::Notice> {
    use crate::physics::motion::periods::DOF_NAMES;
    let short: Vec<String> = statistics
        .iter()
        .zip(DOF_NAMES)
        .filter(|(s, _)| s.m0 > 0.0 && s.most_probable_maximum.is_none())
        .filter_map(|(s, name)| {
            s.zero_crossing_period
                .map(|tz| format!("{name} (Tz {tz:.2} s)"))
        })
        .collect();
    (!short.is_empty()).then(|| {
        crate::physics::Notice::Warning(format!(
            "the duration ({duration} s) holds fewer than one zero up-crossing of {}: no most probable maximum; give a duration of several Tz (3h is usual)",
            short.join(", ")
        ))
    })
}

/// Points × directions × frequencies of the spectra of `motions`' points.
pub const MOTIONS_POINT_WORK: crate::physics::WorkBound = crate::physics::WorkBound {
    most: 100_000_000,
    each: "a point's motion at a direction and frequency",
};

/// The RAOs of each direction on the response grid, the wave spectrum
/// there, and each direction's weight.
struct SpreadGrid<'a> {
    grid: &'a ResponseGrid,
    wave: Vec<f64>,
    /// `xi[h][k]`: ξ of the study's heading h at the grid's omega[k].
    xi: &'a [Vec<ComplexVector6>],
    weights: Vec<f64>,
}

impl SpreadGrid<'_> {
    /// Σ_h w_h f(ξ_h(ω_k)) S(ω_k) on the grid: the spectrum of the
    /// response whose squared transfer function f gives.
    fn spectrum(&self, f: &dyn Fn(&ComplexVector6) -> f64) -> Vec<f64> {
        (0..self.grid.omega.len())
            .map(|k| {
                self.xi
                    .iter()
                    .zip(&self.weights)
                    .filter(|(_, w)| **w > 0.0)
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
    spread: &SpreadGrid,
    r: &nalgebra::Vector3<f64>,
    duration: f64,
) -> PointStatistics {
    let n = spread.grid.omega.len();
    let mut displacement = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
    for (row, w) in spread.xi.iter().zip(&spread.weights) {
        if *w <= 0.0 {
            continue;
        }
        for (k, xi) in row.iter().enumerate() {
            let s = super::point_motion(xi, r);
            for a in 0..3 {
                displacement[a][k] += w * s[a].norm_sqr() * spread.wave[k];
            }
        }
    }
    let grid = spread.grid;
    let of = |order: i32| -> [ResponseStatistics; 3] {
        std::array::from_fn(|a| {
            let column: Vec<f64> = displacement[a]
                .iter()
                .zip(&grid.omega)
                .map(|(d, w)| d * w.powi(2 * order))
                .collect();
            grid.statistics(&column, duration)
        })
    };
    PointStatistics {
        displacement: of(0),
        velocity: of(1),
        acceleration: of(2),
    }
}

/// The response spectra and statistics of `request`: the RAOs solved at
/// every frequency of the [`ResponseGrid`] over the data's frequencies
/// ([`super::rao_study`] with A, B and X interpolated there, as `rao
/// --omegas` does), at the mean heading or each of its spread directions;
/// S_ξ(ω) = S(ω) Σ_j D(θ_j) Δθ |ξ(ω, β + θ_j)|² (long-crested: the one
/// direction's |ξ|² S), its moments by Simpson's rule.
pub fn motions(request: &MotionsRequest) -> Result<Motions, PhysicsError> {
    request.spectrum.check()?;
    let directions = directions(request.heading, request.spreading)?;
    let grid = ResponseGrid::over_data(request.problem, request.excitation)?;
    let work =
        (request.points.len() as u128) * (directions.len() as u128) * (grid.omega.len() as u128);
    if work > MOTIONS_POINT_WORK.most as u128 {
        return Err(PhysicsError::InvalidValue {
            what: "--point".into(),
            expected: format!(
                "at most {} points × directions × {} frequencies ({} directions here): fewer points, or no --spreading",
                MOTIONS_POINT_WORK.most,
                grid.omega.len(),
                directions.len()
            ),
            got: format!("{} points", request.points.len()),
        });
    }
    let headings: Vec<f64> = directions.iter().map(|d| d.0).collect();
    let study = super::rao_study(&super::RaoRequest {
        problem: request.problem,
        excitation: request.excitation,
        headings: Some(&headings),
        omegas: Some(&grid.omega),
    })
    .map_err(|e| match (request.spreading, e) {
        (Some(_), PhysicsError::InvalidValue { expected, got, .. }) => PhysicsError::NoSolution(
            format!("a short-crested sea spreads round the whole circle of headings: {got} lies outside the excitation's ({expected})"),
        ),
        (_, e) => e,
    })?;
    let raos = &study.raos;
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
    let wave: Vec<f64> = grid
        .omega
        .iter()
        .map(|&w| request.spectrum.density(w, request.g))
        .collect();
    if !wave.iter().all(|s| s.is_finite()) {
        return Err(PhysicsError::NonFinite("the spectral density".into()));
    }
    let spread = SpreadGrid {
        grid: &grid,
        wave,
        xi: &raos.motion,
        weights,
    };
    let columns: Vec<Vec<f64>> = (0..6)
        .map(|i| spread.spectrum(&|x| x[i].norm_sqr()))
        .collect();
    let response: Vec<[f64; 6]> = (0..grid.omega.len())
        .map(|k| std::array::from_fn(|i| columns[i][k]))
        .collect();
    let statistics = std::array::from_fn(|i| grid.statistics(&columns[i], request.duration));
    let points = request
        .points
        .iter()
        .map(|r| point_statistics(&spread, r, request.duration))
        .collect();
    let wave_statistics = grid.statistics(&spread.wave, request.duration);
    let whole = super::spectrum::energy_distribution(&request.spectrum, request.g);
    let energy_share = if whole.total > 0.0 {
        wave_statistics.m0 / whole.total
    } else {
        0.0
    };
    let (lo, hi) = (grid.omega[0], grid.omega[grid.omega.len() - 1]);
    let mut notices = study.notices.clone();
    if energy_share < 0.99 {
        notices.push(crate::physics::Notice::Warning(format!(
            "the RAOs' frequencies ({lo:.4} to {hi:.4} rad/s) hold {:.1} % of the sea's energy: the motions miss the rest",
            100.0 * energy_share
        )));
    }
    notices.extend(super::spectrum::steepness_warning(&whole, request.g));
    notices.extend(short_duration_notice(&statistics, request.duration));
    Ok(Motions {
        omega: grid.omega.clone(),
        wave: spread.wave.clone(),
        response,
        statistics,
        points,
        wave_statistics,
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
    fn simpsons_rule_is_exact_for_cubics_and_gives_a_spectrums_m0() {
        // ∫₀² ω³ dω = 4, which Simpson's rule holds exactly, on one uniform
        // grid and over uneven nodes.
        let grid = ResponseGrid::uniform(0.0, 2.0, 11);
        assert_eq!(grid.omega.len(), 11);
        let cubic: Vec<f64> = grid.omega.iter().map(|w| w.powi(3)).collect();
        assert!((grid.moments(&cubic)[0] - 4.0).abs() < 1e-12);
        let grid = ResponseGrid::over_nodes(&[0.0, 0.1, 0.7, 2.0], 30);
        assert!(grid.omega.windows(2).all(|w| w[1] > w[0]));
        for node in [0.1, 0.7] {
            assert!(grid.omega.contains(&node));
        }
        let cubic: Vec<f64> = grid.omega.iter().map(|w| w.powi(3)).collect();
        assert!((grid.moments(&cubic)[0] - 4.0).abs() < 1e-12);
        // |ω − 0.7|, kinked at a node: exact, (0.7² + 1.3²)/2.
        let kinked: Vec<f64> = grid.omega.iter().map(|w| (w - 0.7).abs()).collect();
        assert!((grid.moments(&kinked)[0] - (0.49 + 1.69) / 2.0).abs() < 1e-12);
        // A modified PM sea of Hs 4 m: m₀ = Hs²/16 over 0.05 … 20 rad/s
        // (the tails beyond hold 4e-5 of it), and its significant
        // amplitude Hs/2.
        let s = Spectrum::ModifiedPm {
            hs: 4.0,
            period: crate::physics::waves::spectrum::Period::Modal(10.0),
        };
        let grid = ResponseGrid::uniform(0.05, 20.0, 20_001);
        let density: Vec<f64> = grid.omega.iter().map(|&w| s.density(w, 9.81)).collect();
        let st = grid.statistics(&density, 10_800.0);
        assert!((st.significant_amplitude - 2.0).abs() < 1e-4, "{st:?}");
        // MPM in 3 h: √(2 m₀ ln(3 h/T_z)).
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
        use crate::physics::motion::added_mass::AddedMass;
        use crate::physics::motion::periods::OscillationProblem;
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
        let excitation = crate::physics::waves::Excitation::new(omega, headings, force).unwrap();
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
