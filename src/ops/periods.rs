//! `hydro periods` at one loading condition: natural periods, decoupled
//! about the CF (the CG under water, or CO) and coupled.

use super::{Reply, RequestError};
use crate::input::InputError;
use crate::input::vessel_file::LoadedVessel;
use crate::output::results::periods::{PeriodsOutput, PeriodsSetting};
use crate::physics::Notice;
use crate::physics::hydrostatics::restoring::restoring_matrix;
use crate::physics::motion::conditions::{LoadingCondition, problem_at_draft};
use crate::physics::motion::period_study::{self, About, period_notices, solve, unrestored_dofs};
use crate::physics::motion::periods::OscillationProblem;

/// What `periods` is asked for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeriodsRequest {
    /// The point of the decoupled periods; `None`: the CF, or the CG of a
    /// body without a waterplane.
    pub about: Option<About>,
    /// The starting frequency (rad/s): of several solutions the nearest.
    pub start: f64,
    /// The draught (m) between the file's loading conditions; `None`: the
    /// first listed.
    pub draft: Option<f64>,
}

impl Default for PeriodsRequest {
    fn default() -> PeriodsRequest {
        PeriodsRequest {
            about: None,
            start: 0.5,
            draft: None,
        }
    }
}

/// The oscillation problem of a vessel about CO (M_RB, A(ω), B(ω) and G of
/// (M_RB + A) ν̇ + B ν + G η = τ); `needs` says, in the command's words,
/// what wants the added mass when there is none ("natural periods need
/// them").
pub fn oscillation_problem(
    loaded: &LoadedVessel,
    needs: &str,
) -> Result<OscillationProblem, RequestError> {
    let dynamics = loaded.dynamics.as_ref().ok_or_else(|| {
        InputError::new(
            &loaded.path,
            format!(
                "no added-mass data; {needs} (wamit with its .1, veres, nemoh, capytaine, table, rows or added_mass)"
            ),
        )
        .in_field("hydrodynamics")
    })?;
    let g = restoring_matrix(&loaded.vessel).map_err(|e| RequestError::physics(&loaded.path, e))?;
    Ok(OscillationProblem::new(&g, dynamics))
}

/// The file's loading conditions, each as its oscillation problem about CO.
pub fn loading_conditions(loaded: &LoadedVessel) -> Result<Vec<LoadingCondition>, RequestError> {
    loaded
        .conditions
        .iter()
        .map(|c| {
            let g = restoring_matrix(&c.vessel).map_err(|error| RequestError::Physics {
                context: format!(
                    "{}: hydrodynamics.condition[{}]",
                    loaded.path.display(),
                    c.index
                ),
                error,
            })?;
            Ok(LoadingCondition {
                draft: c.draft,
                problem: OscillationProblem::new(&g, &c.dynamics),
            })
        })
        .collect()
}

/// The problem at `draft`, or the first condition's when none is asked
/// for, with the draught chosen (`None`: the file holds one condition).
pub fn problem_for_draft(
    loaded: &LoadedVessel,
    draft: Option<f64>,
) -> Result<(OscillationProblem, Option<f64>), RequestError> {
    let path = loaded.path.display();
    if loaded.conditions.is_empty() {
        if draft.is_some() {
            return Err(RequestError::Options(format!(
                "--draft: {path} holds one loading condition; --draft picks between [[hydrodynamics.condition]] entries"
            )));
        }
        return Ok((
            oscillation_problem(loaded, "natural periods need them")?,
            None,
        ));
    }
    let set = loading_conditions(loaded)?;
    let first = loaded
        .conditions
        .iter()
        .find(|c| c.index == 0)
        .expect("condition 0 exists");
    let draft = draft.unwrap_or(first.draft);
    let p = problem_at_draft(&set, draft).map_err(|error| RequestError::Physics {
        context: format!("{path}: --draft {draft}"),
        error,
    })?;
    Ok((p, Some(draft)))
}

/// The point the decoupled periods are computed about, and its name.
pub fn decoupled_point(
    problem: &OscillationProblem,
    about: Option<About>,
) -> Result<(&'static str, crate::physics::Vector3<f64>), RequestError> {
    period_study::decoupled_point(problem, about)
        .map_err(|e| RequestError::Options(format!("--about cf: {e}; use --about cg or co")))
}

/// The natural periods of one loading condition, the roots of the
/// undamped eigenproblem det(G − ω²(M_RB + A(ω))) = 0, decoupled (ω =
/// √(G_ii / (M_ii + A_ii(ω))) about the point) and coupled, with the notes
/// on the data and the roots.
pub fn periods(
    loaded: &LoadedVessel,
    request: &PeriodsRequest,
) -> Result<Reply<PeriodsOutput>, RequestError> {
    if !(request.start.is_finite() && request.start > 0.0) {
        return Err(RequestError::Options(format!(
            "--start: expected a frequency above 0 rad/s, got {}",
            request.start
        )));
    }
    let (base, draft) = problem_for_draft(loaded, request.draft)?;
    let (about, point) = decoupled_point(&base, request.about)?;
    let mut notices = Vec::new();
    if let Some(d) = draft {
        let drafts: Vec<String> = loaded
            .conditions
            .iter()
            .map(|c| format!("{}", c.draft))
            .collect();
        notices.push(Notice::Note(format!(
            "{} loading conditions (draughts {} m); periods at {d} m (choose with --draft, or --sweep draft=START:STEP:END)",
            drafts.len(),
            drafts.join(", ")
        )));
    }
    let periods = solve(&base, &point, request.start);
    if let Some(e) = periods.first_non_finite() {
        return Err(RequestError::physics(&loaded.path, e.clone()));
    }
    notices.extend(period_notices(&base, &periods, request.start));
    let setting = PeriodsSetting {
        vessel: &loaded.vessel.name,
        draft,
        about,
        point,
        start: request.start,
        inertia_is_estimate: loaded
            .dynamics
            .as_ref()
            .is_some_and(|d| d.inertia_is_estimate),
        without_restoring: unrestored_dofs(&base),
    };
    Ok(Reply::done(PeriodsOutput::new(setting, &periods), notices))
}
