//! The natural periods of a vessel as `hydro periods` reports them: the
//! decoupled ones about a chosen point and the coupled 6-DOF ones of one
//! problem (reference §5), what the data allow to be trusted about them, and
//! sweeps of the periods over a load parameter, a mass or a draught.
//!
//! ```
//! use hydro::physics::motion::added_mass::AddedMass;
//! use hydro::physics::motion::period_study::{About, decoupled_point, solve};
//! use hydro::physics::motion::periods::OscillationProblem;
//! use hydro::physics::Matrix6;
//!
//! // A heaving body: m = 1000 kg, A33 = 500 kg, C33 = 15 000 N/m.
//! let mut m = Matrix6::identity() * 1000.0;
//! m[(3, 3)] = 1e4;
//! m[(4, 4)] = 1e4;
//! let mut g = Matrix6::zeros();
//! g[(2, 2)] = 15_000.0;
//! g[(3, 3)] = 2e4;
//! g[(4, 4)] = 2e4;
//! let mut a = Matrix6::zeros();
//! a[(2, 2)] = 500.0;
//! let problem = OscillationProblem {
//!     restoring: g,
//!     rigid_body_mass: m,
//!     added_mass: AddedMass::Constant { added_mass: a, damping: Matrix6::zeros() },
//!     external_damping: Matrix6::zeros(),
//! };
//! let (name, point) = decoupled_point(&problem, Some(About::Co)).unwrap();
//! assert_eq!(name, "CO");
//! let periods = solve(&problem, &point, 0.5);
//! let heave = periods.decoupled[0].1.as_ref().unwrap();
//! // ω = √(C33 / (m + A33)) = 3.162 rad/s.
//! assert!((heave.omega - 10f64.sqrt()).abs() < 1e-9);
//! ```

use super::conditions::{LoadingCondition, problem_at_draft};
use super::periods::{
    AddedMass, DOF_NAMES, FREE_DOFS, NaturalMode, OSCILLATING_DOFS, OscillationProblem,
    centre_of_flotation, centre_of_gravity, coupled_modes, decoupled_mode, decoupling_point,
    restored_dofs,
};
use crate::physics::Matrix6;
use crate::physics::Notice;
use crate::physics::PhysicsError;
use crate::physics::Vector3;
use crate::physics::hydrostatics::restoring::restoring_matrix;
use crate::physics::vessel::Vessel;

/// The point the decoupled periods are taken about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum About {
    /// The centre of flotation, where heave and pitch decouple.
    Cf,
    /// The centre of gravity.
    Cg,
    /// The coordinate origin.
    Co,
}

/// The point the decoupled periods are computed about, and its name: `about`,
/// or without it the CF of a floating body and the CG of one without a
/// waterplane ([`decoupling_point`]).
pub fn decoupled_point(
    problem: &OscillationProblem,
    about: Option<About>,
) -> Result<(&'static str, Vector3<f64>), PhysicsError> {
    Ok(match about {
        None => decoupling_point(problem),
        Some(About::Cf) => (
            "CF",
            centre_of_flotation(&problem.restoring).ok_or_else(|| {
                PhysicsError::NoSolution(
                    "the body has no waterplane (C33 = 0), so no centre of flotation".into(),
                )
            })?,
        ),
        Some(About::Cg) => ("CG", centre_of_gravity(&problem.rigid_body_mass)),
        Some(About::Co) => ("CO", Vector3::zeros()),
    })
}

/// The natural periods of one problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Periods {
    /// (DOF, mode): heave, roll, pitch, then surge, sway, yaw where restored.
    pub decoupled: Vec<(usize, Result<NaturalMode, PhysicsError>)>,
    /// By increasing ω.
    pub coupled: Result<Vec<NaturalMode>, PhysicsError>,
}

impl Periods {
    /// A non-finite intermediate means the input holds extreme values: that
    /// is bad input, not a period that does not exist.
    pub fn first_non_finite(&self) -> Option<&PhysicsError> {
        self.decoupled
            .iter()
            .filter_map(|(_, m)| m.as_ref().err())
            .chain(self.coupled.as_ref().err())
            .find(|e| matches!(e, PhysicsError::NonFinite(_)))
    }
}

/// The decoupled periods about `point` (each DOF alone, eq. 4.x of the notes:
/// ω = √(G_ii / (M_ii + A_ii(ω))), solved from `start` rad/s) and the coupled
/// modes of the whole problem (which do not depend on the point).
pub fn solve(problem: &OscillationProblem, point: &Vector3<f64>, start: f64) -> Periods {
    let at_point = problem.about_point(point);
    // Surge, sway and yaw too where a mooring or controller restores them.
    let restored = restored_dofs(&problem.restoring);
    Periods {
        decoupled: OSCILLATING_DOFS
            .iter()
            .chain(FREE_DOFS.iter().filter(|d| restored.contains(d)))
            .map(|&d| (d, decoupled_mode(&at_point, d, start)))
            .collect(),
        coupled: coupled_modes(problem),
    }
}

/// The DOFs without restoring, by name, when they are not just the horizontal
/// ones every free-floating vessel has (those need no mention).
pub fn unrestored_dofs(problem: &OscillationProblem) -> Vec<&'static str> {
    let springs = restored_dofs(&problem.restoring);
    (0..6)
        .filter(|d| !springs.contains(d))
        .map(|d| DOF_NAMES[d])
        .collect()
}

/// What the user should know about `periods` of `problem`: how far the data
/// can be trusted near each root (few frequencies; a wide gap between table
/// rows), DOFs without restoring, modes not found or found several times
/// (the one nearest `start` is reported), and coupled modes whose damping
/// could not be solved.
pub fn period_notices(problem: &OscillationProblem, periods: &Periods, start: f64) -> Vec<Notice> {
    let mut notices = data_notices(problem, periods);
    let springs = restored_dofs(&problem.restoring);
    let free = unrestored_dofs(problem);
    if !free.is_empty() && free != ["surge", "sway", "yaw"] {
        notices.push(Notice::Note(format!(
            "{}: no restoring, so no natural period; they move freely with the others",
            free.join(", ")
        )));
    }
    for (dof, m) in &periods.decoupled {
        match m {
            Err(e) if problem.restoring[(*dof, *dof)] == 0.0 => {
                notices.push(Notice::Note(format!("decoupled {e}")))
            }
            Err(e) => notices.push(Notice::Warning(format!("decoupled {e}"))),
            Ok(m) if m.roots_found > 1 => notices.push(Notice::Note(format!(
                "decoupled {}: {} solutions in the data's range; reporting the one nearest --start {start} rad/s",
                m.name(),
                m.roots_found,
            ))),
            Ok(_) => {}
        }
    }
    notices.extend(coupled_notices(periods));
    match &periods.coupled {
        Ok(modes) if modes.len() < springs.len() => notices.push(Notice::Note(format!(
            "coupled: {} of the {} modes of the restored DOFs lie inside the data's range",
            modes.len(),
            springs.len()
        ))),
        _ => {}
    }
    notices
}

/// The coupled modes' troubles: none found (the error), or a mode's ζ left at
/// the modal estimate.
pub fn coupled_notices(periods: &Periods) -> Vec<Notice> {
    match &periods.coupled {
        Err(e) => vec![Notice::Warning(format!("coupled: {e}"))],
        Ok(modes) => modes
            .iter()
            .filter_map(|m| m.damped_fallback.as_ref())
            .map(|why| Notice::Warning(format!("coupled: {why}")))
            .collect(),
    }
}

/// Warnings about the data near the roots: a table of fewer than five
/// frequencies, and table rows more than 20 % of ω apart around a root (one
/// warning per interval, naming the roots in it).
fn data_notices(problem: &OscillationProblem, periods: &Periods) -> Vec<Notice> {
    let mut notices = vec![];
    if let AddedMass::Table(t) = &problem.added_mass
        && t.omega.len() < 5
    {
        notices.push(Notice::Warning(format!(
            "the added-mass data have only {} frequencies; periods interpolated between so few rows may be far off",
            t.omega.len()
        )));
    }
    let coupled = periods.coupled.as_deref().unwrap_or(&[]);
    let mut wide: Vec<((f64, f64), Vec<String>)> = Vec::new();
    for (method, m) in periods
        .decoupled
        .iter()
        .filter_map(|(_, m)| m.as_ref().ok())
        .map(|m| ("decoupled", m))
        .chain(coupled.iter().map(|m| ("coupled", m)))
    {
        if let Some((a, b)) = m.bracket
            && b - a > 0.2 * m.omega
        {
            let text = format!("{method} {} ω = {:.4}", m.name(), m.omega);
            match wide.iter_mut().find(|w| w.0 == (a, b)) {
                Some(w) => w.1.push(text),
                None => wide.push(((a, b), vec![text])),
            }
        }
    }
    for ((a, b), roots) in wide {
        notices.push(Notice::Warning(format!(
            "table rows {a:.4} and {b:.4} rad/s are more than 20 % of ω apart around {} rad/s; the added mass there is interpolated over a wide gap",
            roots.join(", ")
        )));
    }
    notices
}

/// A load parameter swept on one problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LoadParameter {
    /// GM_T (m): G44 about the CF becomes W GM_T.
    TransverseMetacentricHeight,
    /// A radius of gyration about the CG (m) of DOF 3, 4 or 5: I = m R².
    RadiusOfGyration(usize),
}

/// One row of a sweep: the periods at one loading, and that loading's mass
/// (kg) and draught (m, where the vessel has one).
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    pub mass: f64,
    pub draft: Option<f64>,
    pub periods: Periods,
}

/// `periods` solved, or the reason they could not be: a non-finite value.
fn finite(periods: Periods) -> Result<Periods, PhysicsError> {
    match periods.first_non_finite() {
        Some(e) => Err(e.clone()),
        None => Ok(periods),
    }
}

/// The periods of `base` (about `point`) with `parameter` set to each of
/// `values` (reference §5, load conditions), row by row; an error for GM_T on
/// a body without a waterplane.
pub fn sweep_load_parameter(
    base: &OscillationProblem,
    vessel: &Vessel,
    point: &Vector3<f64>,
    parameter: LoadParameter,
    values: &[f64],
    start: f64,
) -> Result<Vec<Result<Periods, PhysicsError>>, PhysicsError> {
    if parameter == LoadParameter::TransverseMetacentricHeight
        && centre_of_flotation(&base.restoring).is_none()
    {
        return Err(PhysicsError::NoSolution(
            "the body has no waterplane (C33 = 0); GM_T belongs to floating bodies".into(),
        ));
    }
    Ok(values
        .iter()
        .map(|&v| {
            let p = match parameter {
                LoadParameter::TransverseMetacentricHeight => {
                    base.with_transverse_metacentric_height(point, vessel.weight(), v)
                }
                LoadParameter::RadiusOfGyration(dof) => {
                    base.with_radius_of_gyration(&vessel.centre_of_gravity, vessel.mass, dof, v)
                }
            };
            finite(solve(&p, point, start))
        })
        .collect())
}

/// The periods of the wall-sided `vessel` reloaded at each of `masses` (kg):
/// the load at the CG, ∇ = m/ρ and the draught from the added slice
/// ([`Vessel::at_mass`]), M_RB scaled with the radii of gyration kept
/// ([`OscillationProblem::at_mass`]), the added mass and damping of `base` as
/// given; decoupled about each loading's own `about` point.
pub fn sweep_mass(
    base: &OscillationProblem,
    vessel: &Vessel,
    external_stiffness: &Matrix6<f64>,
    masses: &[f64],
    about: Option<About>,
    start: f64,
) -> Vec<Result<SweepPoint, PhysicsError>> {
    masses
        .iter()
        .map(|&mass| {
            let reloaded = vessel.at_mass(mass)?;
            let g = restoring_matrix(&reloaded)?;
            let p = base.at_mass(
                &g,
                external_stiffness,
                reloaded.mass / vessel.mass,
                &vessel.centre_of_gravity,
                &reloaded.centre_of_gravity,
            );
            let (_, point) = decoupled_point(&p, about)?;
            Ok(SweepPoint {
                mass,
                draft: reloaded.particulars.map(|p| p.draft),
                periods: finite(solve(&p, &point, start))?,
            })
        })
        .collect()
}

/// The periods at each of `drafts` (m) between loading conditions, the data
/// linear in draught ([`problem_at_draft`]); decoupled about each draught's
/// own `about` point.
pub fn sweep_draft(
    conditions: &[LoadingCondition],
    drafts: &[f64],
    about: Option<About>,
    start: f64,
) -> Vec<Result<SweepPoint, PhysicsError>> {
    drafts
        .iter()
        .map(|&draft| {
            let p = problem_at_draft(conditions, draft)?;
            let (_, point) = decoupled_point(&p, about)?;
            Ok(SweepPoint {
                mass: p.rigid_body_mass[(0, 0)],
                draft: Some(draft),
                periods: finite(solve(&p, &point, start))?,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Heave, roll and pitch springs and masses on the diagonal, constant
    /// added mass: every decoupled ω is √(G/(M + A)).
    fn diagonal(g: [f64; 3], m: [f64; 3], a: [f64; 3]) -> OscillationProblem {
        let mut restoring = Matrix6::zeros();
        let mut mass = Matrix6::identity() * m[0];
        let mut added = Matrix6::zeros();
        for k in 0..3 {
            restoring[(2 + k, 2 + k)] = g[k];
            mass[(2 + k, 2 + k)] = m[k];
            added[(2 + k, 2 + k)] = a[k];
        }
        OscillationProblem {
            restoring,
            rigid_body_mass: mass,
            added_mass: AddedMass::Constant {
                added_mass: added,
                damping: Matrix6::zeros(),
            },
            external_damping: Matrix6::zeros(),
        }
    }

    #[test]
    fn decoupled_and_coupled_periods_of_a_diagonal_problem_are_the_closed_form() {
        let (g, m, a) = ([1e5, 4e6, 9e7], [1e4, 2e5, 3e6], [5e3, 1e4, 2e6]);
        let p = diagonal(g, m, a);
        let periods = solve(&p, &Vector3::zeros(), 0.5);
        for k in 0..3 {
            let omega = (g[k] / (m[k] + a[k])).sqrt();
            let decoupled = periods.decoupled[k].1.as_ref().unwrap();
            assert!((decoupled.omega - omega).abs() < 1e-9 * omega);
            let coupled = periods.coupled.as_ref().unwrap();
            assert!(
                coupled
                    .iter()
                    .any(|c| (c.omega - omega).abs() < 1e-9 * omega)
            );
        }
        assert!(period_notices(&p, &periods, 0.5).is_empty());
        assert_eq!(unrestored_dofs(&p), ["surge", "sway", "yaw"]);
    }

    #[test]
    fn a_body_without_waterplane_has_no_cf_and_no_gm_sweep() {
        let p = diagonal([0.0, 4e6, 9e7], [1e4, 2e5, 3e6], [0.0; 3]);
        assert!(decoupled_point(&p, Some(About::Cf)).is_err());
        assert_eq!(decoupled_point(&p, None).unwrap().0, "CG");
        let periods = solve(&p, &Vector3::zeros(), 0.5);
        let notices = period_notices(&p, &periods, 0.5);
        assert!(
            notices
                .iter()
                .any(|n| matches!(n, Notice::Note(t) if t.starts_with("surge, sway, heave, yaw"))),
            "{notices:?}"
        );
    }
}
