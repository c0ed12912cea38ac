//! Operability: for each heading, the share of a scatter diagram's
//! probability in whose sea states every limit on the motions holds
//! (Fossen 2021, §10.2; NORDFORSK 1987 for the kind of limits: RMS roll,
//! vertical and lateral accelerations at a point). Each sea state's response
//! statistics come from the response spectra |H_q(ω)|² S(ω) of the
//! quantities limited (a DOF, or a point's displacement, velocity or
//! acceleration along an axis), as in [`super::statistics`].
//!
//! A heave RAO of 1 everywhere and a limit of 0.75 m significant heave
//! amplitude: the sea states of Hs ≤ 1.5 m are operable (the significant
//! amplitude 2√m₀ is Hs/2, m₀ = Hs²/16):
//!
//! ```
//! use hydro::physics::waves::operability::{Limit, Quantity, Statistic, operable};
//! use hydro::physics::waves::statistics::response_statistics;
//!
//! let limit = Limit { name: "heave".into(), quantity: Quantity::Dof(2), statistic: Statistic::Significant, value: 0.75 };
//! // Hs = 1 m: m₀ = Hs²/16.
//! let calm = response_statistics(1.0 / 16.0, 0.01, 0.001, 10_800.0);
//! assert!(operable(&limit, &calm));
//! let rough = response_statistics(4.0 / 16.0, 0.04, 0.004, 10_800.0);
//! assert!(!operable(&limit, &rough));
//! ```

use super::spectrum::{Period, Spectrum};
use super::statistics::{ResponseGrid, ResponseStatistics, response_statistics};
use super::{ComplexVector6, Excitation, RaoRequest, point_motion, rao_study};
use crate::physics::motion::periods::OscillationProblem;
use crate::physics::{Notice, PhysicsError, WorkBound};
use nalgebra::Vector3;

/// What a limit bounds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Quantity {
    /// A DOF's motion at CO (BODY index 0 … 5; m, rad).
    Dof(usize),
    /// A point's displacement (order 0), velocity (1) or acceleration (2)
    /// along a BODY axis (0 x, 1 y, 2 z) for small rotations
    /// ([`point_motion`]).
    Point {
        point: usize,
        order: u8,
        axis: usize,
    },
}

/// Which short-term statistic a limit bounds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Statistic {
    /// √m₀.
    Rms,
    /// 2√m₀.
    Significant,
    /// √(2 m₀ ln N) in the duration.
    MostProbableMaximum,
}

/// One operability limit: the statistic of a quantity at most `value` (SI:
/// m, rad, m/s, m/s²).
#[derive(Debug, Clone, PartialEq)]
pub struct Limit {
    pub name: String,
    pub quantity: Quantity,
    pub statistic: Statistic,
    pub value: f64,
}

/// Whether the statistic a limit bounds holds in a sea state whose response
/// has the statistics `s` (a most probable maximum the duration does not
/// define, fewer than one crossing, holds).
pub fn operable(limit: &Limit, s: &ResponseStatistics) -> bool {
    let value = match limit.statistic {
        Statistic::Rms => s.rms,
        Statistic::Significant => s.significant_amplitude,
        Statistic::MostProbableMaximum => s.most_probable_maximum.unwrap_or(0.0),
    };
    value <= limit.value
}

/// The spectrum family a scatter diagram's cells are seas of.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Family {
    /// γ given, or DNV's from T_p/√H_s.
    Jonswap {
        gamma: Option<f64>,
    },
    ModifiedPm,
    /// Torsethaugen's wind sea and swell by H_s and T_p.
    Torsethaugen,
}

impl Family {
    /// The sea of a cell: H_s and its period (T_p, or T_z for the modified
    /// PM spectrum, whose T₀/T_z is fixed; JONSWAP's depends on γ).
    pub fn spectrum(self, hs: f64, period: Period) -> Result<Spectrum, PhysicsError> {
        match (self, period) {
            (Family::Jonswap { gamma }, Period::Modal(tp)) => {
                Ok(Spectrum::Jonswap { hs, tp, gamma })
            }
            (Family::Torsethaugen, Period::Modal(tp)) => Ok(Spectrum::Torsethaugen { hs, tp }),
            (Family::Jonswap { .. } | Family::Torsethaugen, _) => {
                Err(PhysicsError::InvalidValue {
                    what: "scatter diagram period".into(),
                    expected: "Tp for a JONSWAP or Torsethaugen sea (a Tz diagram takes the modified PM spectrum)"
                        .into(),
                    got: "another period".into(),
                })
            }
            (Family::ModifiedPm, period) => Ok(Spectrum::ModifiedPm { hs, period }),
        }
    }
}

/// One sea state of a scatter diagram and its probability (or count).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeaStateCell {
    pub spectrum: Spectrum,
    pub probability: f64,
}

/// Sea states × headings × limits × grid frequencies an operability study
/// may take (each two products of a response moment).
pub const OPERABILITY_WORK: WorkBound = WorkBound {
    most: 200_000_000,
    each: "a sea state, heading, limit and frequency",
};

/// What an operability study asks.
#[derive(Debug, Clone, PartialEq)]
pub struct OperabilityRequest<'a> {
    pub problem: &'a OscillationProblem,
    pub excitation: &'a Excitation,
    /// β (rad); `None`: the data's own, completed by their mirror images.
    pub headings: Option<&'a [f64]>,
    /// Points (BODY, from CO) the point quantities refer to.
    pub points: &'a [Vector3<f64>],
    pub limits: &'a [Limit],
    pub seas: &'a [SeaStateCell],
    pub g: f64,
    /// The duration of a sea state for most probable maxima (s).
    pub duration: f64,
}

/// One heading's operability.
#[derive(Debug, Clone, PartialEq)]
pub struct HeadingOperability {
    /// β (rad) in [0, 2π).
    pub heading: f64,
    /// The share of the diagram's probability in which every limit holds.
    pub operable_share: f64,
    /// Per limit, the share of the probability in which it fails.
    pub excluded: Vec<f64>,
}

/// An operability study's result.
#[derive(Debug, Clone, PartialEq)]
pub struct Operability {
    pub headings: Vec<HeadingOperability>,
    /// The diagram's total probability (1 for probabilities; the count of
    /// observations for counts): the shares are of it.
    pub total: f64,
    pub mirrored: bool,
    /// The headings (rad) between the data's.
    pub interpolated: Vec<f64>,
    pub notices: Vec<Notice>,
}

/// |H_q(ω)|² on the grid of each limit's quantity for one heading's RAOs
/// there (rotations in rad).
fn transfer(
    limits: &[Limit],
    points: &[Vector3<f64>],
    raos: &[ComplexVector6],
    omega: &[f64],
) -> Result<Vec<Vec<f64>>, PhysicsError> {
    limits
        .iter()
        .map(|limit| {
            omega
                .iter()
                .zip(raos)
                .map(|(&w, xi)| match limit.quantity {
                    Quantity::Dof(d) => Ok(xi[d].norm_sqr()),
                    Quantity::Point { point, order, axis } => {
                        let r = points
                            .get(point)
                            .ok_or_else(|| PhysicsError::InvalidValue {
                                what: format!("limit {}", limit.name),
                                expected: "a point given".into(),
                                got: format!("point {point}"),
                            })?;
                        Ok(point_motion(xi, r)[axis].norm_sqr() * w.powi(2 * order as i32))
                    }
                })
                .collect()
        })
        .collect()
}

/// A sea state's S(ω) on the grid times Simpson's weights, and times ω²
/// too: m₀ and m₂ of a response are then dot products with |H_q|².
fn weighted_density(
    sea: &SeaStateCell,
    grid: &ResponseGrid,
    g: f64,
) -> Result<(Vec<f64>, Vec<f64>), PhysicsError> {
    sea.spectrum.check()?;
    let w0: Vec<f64> = grid
        .omega
        .iter()
        .zip(&grid.weights)
        .map(|(&w, weight)| weight * sea.spectrum.density(w, g))
        .collect();
    if !w0.iter().all(|s| s.is_finite()) {
        return Err(PhysicsError::NonFinite(
            "a sea state's spectral density".into(),
        ));
    }
    let w2 = w0.iter().zip(&grid.omega).map(|(s, w)| s * w * w).collect();
    Ok((w0, w2))
}

/// Adds a sea state of probability share `share` to one heading's result:
/// to each limit's excluded share where it fails, to the operable share
/// where none does.
fn tally(
    result: &mut HeadingOperability,
    request: &OperabilityRequest,
    transfer: &[Vec<f64>],
    (w0, w2): (&[f64], &[f64]),
    share: f64,
) {
    let mut all = true;
    for ((limit, t), excluded) in request
        .limits
        .iter()
        .zip(transfer)
        .zip(&mut result.excluded)
    {
        let m0: f64 = w0.iter().zip(t).map(|(a, b)| a * b).sum();
        let m2: f64 = w2.iter().zip(t).map(|(a, b)| a * b).sum();
        if !operable(limit, &response_statistics(m0, m2, 0.0, request.duration)) {
            *excluded += share;
            all = false;
        }
    }
    if all {
        result.operable_share += share;
    }
}

/// The operability of `request`: the RAOs at every heading solved at each
/// frequency of the [`ResponseGrid`] over the data's ([`rao_study`], A, B
/// and X interpolated there), each limit's |H_q|² there; for each sea state
/// the moments m₀ and m₂ of |H_q|² S (Simpson's rule) and their statistics
/// ([`response_statistics`]); a sea state counts for a heading when every
/// limit holds ([`operable`]). A warning when sea states holding over 1 %
/// of the probability have over 1 % of their energy outside the data's
/// frequencies, or are steeper than breaking.
pub fn operability(request: &OperabilityRequest) -> Result<Operability, PhysicsError> {
    let grid = ResponseGrid::over_data(request.problem, request.excitation)?;
    let headings = match request.headings {
        Some(h) => h.len(),
        None => {
            let completed = if super::is_port_starboard_symmetric(request.problem) {
                request.excitation.mirrored()
            } else {
                request.excitation.clone()
            };
            completed.headings.len()
        }
    };
    // Each sea state's whole energy on the coarse grid, then two products
    // a heading and limit.
    let work = (request.seas.len().max(1) as u128)
        * ((headings as u128) * (grid.omega.len() as u128) * (request.limits.len().max(1) as u128)
            + super::spectrum::COARSE_POINTS as u128);
    if work > OPERABILITY_WORK.most as u128 {
        return Err(PhysicsError::InvalidValue {
            what: "operability study".into(),
            expected: format!(
                "at most {} sea states × headings × limits × {} frequencies: fewer --limit, --heading or cells in the scatter diagram",
                OPERABILITY_WORK.most,
                grid.omega.len()
            ),
            got: format!(
                "{} sea states, {headings} headings and {} limits",
                request.seas.len(),
                request.limits.len()
            ),
        });
    }
    let total: f64 = request.seas.iter().map(|c| c.probability).sum();
    if !(total > 0.0 && total.is_finite()) {
        return Err(PhysicsError::InvalidValue {
            what: "scatter diagram".into(),
            expected: "a positive total probability".into(),
            got: format!("{total}"),
        });
    }
    let study = rao_study(&RaoRequest {
        problem: request.problem,
        excitation: request.excitation,
        headings: request.headings,
        omegas: Some(&grid.omega),
    })?;
    let transfers = study
        .raos
        .motion
        .iter()
        .map(|raos| transfer(request.limits, request.points, raos, &grid.omega))
        .collect::<Result<Vec<_>, _>>()?;
    let mut headings: Vec<HeadingOperability> = study
        .raos
        .headings
        .iter()
        .map(|&heading| HeadingOperability {
            heading,
            operable_share: 0.0,
            excluded: vec![0.0; request.limits.len()],
        })
        .collect();
    let (mut short, mut steep) = (0.0, 0.0);
    for sea in request.seas.iter().filter(|c| c.probability > 0.0) {
        let (w0, w2) = weighted_density(sea, &grid, request.g)?;
        let inside: f64 = w0.iter().sum();
        let whole = super::spectrum::coarse_energy_distribution(&sea.spectrum, request.g);
        if inside < 0.99 * whole.total {
            short += sea.probability;
        }
        if whole.steepness(request.g) > super::spectrum::BREAKING_STEEPNESS {
            steep += sea.probability;
        }
        let share = sea.probability / total;
        for (result, transfer) in headings.iter_mut().zip(&transfers) {
            tally(result, request, transfer, (&w0, &w2), share);
        }
    }
    let mut notices = study.notices.clone();
    notices.extend(super::heading_notices(
        study.mirrored,
        !study.interpolated.is_empty(),
    ));
    let (lo, hi) = (grid.omega[0], grid.omega[grid.omega.len() - 1]);
    if short / total > 0.01 {
        notices.push(Notice::Warning(format!(
            "sea states holding {:.1} % of the probability have over 1 % of their energy outside the data's frequencies ({lo:.4} to {hi:.4} rad/s): their motions are underestimated",
            100.0 * short / total
        )));
    }
    if steep > 0.0 {
        notices.push(Notice::Warning(format!(
            "sea states holding {:.1} % of the probability are steeper than breaking (H_s/λ_p above 1/7): check the scatter diagram's heights and periods",
            100.0 * steep / total
        )));
    }
    Ok(Operability {
        headings,
        total,
        mirrored: study.mirrored,
        interpolated: study.interpolated,
        notices,
    })
}
