//! Several loading conditions of one vessel, each with its own hydrodynamic
//! data, and the oscillation problem between them (MSS `loadcond` draws the
//! periods of such a set against the draught).
//!
//! Between conditions at 5 m and 7 m the problem at 6 m is their mean:
//!
//! ```
//! use hydro::physics::motion::conditions::{LoadingCondition, problem_at_draft};
//! use hydro::physics::motion::periods::{AddedMass, OscillationProblem};
//! use hydro::physics::Matrix6;
//!
//! let condition = |draft: f64, c33: f64| LoadingCondition {
//!     draft,
//!     problem: OscillationProblem {
//!         restoring: Matrix6::from_diagonal_element(c33),
//!         rigid_body_mass: Matrix6::identity() * 1.0e7,
//!         added_mass: AddedMass::Constant {
//!             added_mass: Matrix6::zeros(),
//!             damping: Matrix6::zeros(),
//!         },
//!         external_damping: Matrix6::zeros(),
//!     },
//! };
//! let conditions = [condition(5.0, 2.0e7), condition(7.0, 3.0e7)];
//! let p = problem_at_draft(&conditions, 6.0).unwrap();
//! assert!((p.restoring[(2, 2)] - 2.5e7).abs() < 1e-6);
//! // Outside the conditions nothing is extrapolated.
//! assert!(problem_at_draft(&conditions, 8.0).is_err());
//! ```

use super::periods::{AddedMass, FrequencyTable, OscillationProblem};
use crate::physics::PhysicsError;
use nalgebra::Matrix6;

/// One condition: its draught T (m) and its problem about CO.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadingCondition {
    pub draft: f64,
    pub problem: OscillationProblem,
}

/// The problem at draught `draft`, linear in T between the two conditions that
/// bracket it: every matrix of the equation of motion (G, M_RB, external
/// damping) and, at each frequency, A(ω) and B(ω),
///
/// X(T) = (1 − s) X(T_k) + s X(T_{k+1}),  s = (T − T_k)/(T_{k+1} − T_k).
///
/// Two frequency tables are first put on the union of their frequencies inside
/// the range both cover (each linear in ω, as the period solver reads them), so
/// no value is extrapolated in ω either. `conditions` are sorted by draught,
/// strictly increasing; a draught outside them is an error, not an extrapolation.
pub fn problem_at_draft(
    conditions: &[LoadingCondition],
    draft: f64,
) -> Result<OscillationProblem, PhysicsError> {
    if !draft.is_finite() {
        return Err(PhysicsError::NonFinite("draught".into()));
    }
    let (first, last) = match conditions {
        [] => return Err(PhysicsError::NoSolution("no loading conditions".into())),
        [c, ..] => (c, &conditions[conditions.len() - 1]),
    };
    if let Some(c) = conditions.iter().find(|c| c.draft == draft) {
        return Ok(c.problem.clone());
    }
    if draft < first.draft || draft > last.draft {
        return Err(PhysicsError::NoSolution(format!(
            "draught {draft} m lies outside the loading conditions ({} to {} m); the data are not extrapolated",
            first.draft, last.draft
        )));
    }
    let k = conditions.partition_point(|c| c.draft <= draft);
    let (a, b) = (&conditions[k - 1], &conditions[k]);
    let s = (draft - a.draft) / (b.draft - a.draft);
    let mix = |x: &Matrix6<f64>, y: &Matrix6<f64>| x * (1.0 - s) + y * s;
    let (pa, pb) = (&a.problem, &b.problem);
    let added_mass = match (&pa.added_mass, &pb.added_mass) {
        (
            AddedMass::Constant {
                added_mass: ma,
                damping: da,
            },
            AddedMass::Constant {
                added_mass: mb,
                damping: db,
            },
        ) => AddedMass::Constant {
            added_mass: mix(ma, mb),
            damping: mix(da, db),
        },
        (x, y) => {
            let omega = common_frequencies(x, y).ok_or_else(|| {
                PhysicsError::NoSolution(format!(
                    "the added-mass data of the conditions at {} m and {} m share no frequency range",
                    a.draft, b.draft
                ))
            })?;
            let at = |m: &AddedMass, w: f64| m.added_mass_at(w).expect("inside both ranges");
            let with_damping = has_damping(x) || has_damping(y);
            AddedMass::Table(FrequencyTable {
                added_mass: omega.iter().map(|&w| mix(&at(x, w), &at(y, w))).collect(),
                damping: if with_damping {
                    omega
                        .iter()
                        .map(|&w| mix(&x.damping_at(w), &y.damping_at(w)))
                        .collect()
                } else {
                    Vec::new()
                },
                infinite_frequency: match (x, y) {
                    (AddedMass::Table(tx), AddedMass::Table(ty)) => tx
                        .infinite_frequency
                        .zip(ty.infinite_frequency)
                        .map(|(ax, ay)| mix(&ax, &ay)),
                    _ => None,
                },
                omega,
            })
        }
    };
    Ok(OscillationProblem {
        restoring: mix(&pa.restoring, &pb.restoring),
        rigid_body_mass: mix(&pa.rigid_body_mass, &pb.rigid_body_mass),
        added_mass,
        external_damping: mix(&pa.external_damping, &pb.external_damping),
    })
}

fn has_damping(m: &AddedMass) -> bool {
    match m {
        AddedMass::Table(t) => !t.damping.is_empty(),
        AddedMass::Constant { damping, .. } => damping.iter().any(|&d| d != 0.0),
    }
}

/// The union of two tables' frequencies inside the range both cover (a
/// constant's range is every frequency), or `None` if they do not overlap.
fn common_frequencies(x: &AddedMass, y: &AddedMass) -> Option<Vec<f64>> {
    let grid = |m: &AddedMass| match m {
        AddedMass::Table(t) => Some(t.omega.clone()),
        AddedMass::Constant { .. } => None,
    };
    let (gx, gy) = (grid(x), grid(y));
    let range = |g: &Option<Vec<f64>>| {
        g.as_ref().map_or((f64::NEG_INFINITY, f64::INFINITY), |g| {
            (g[0], g[g.len() - 1])
        })
    };
    let (lo, hi) = {
        let ((a0, a1), (b0, b1)) = (range(&gx), range(&gy));
        (a0.max(b0), a1.min(b1))
    };
    if lo > hi {
        return None;
    }
    let mut omega: Vec<f64> = gx
        .into_iter()
        .chain(gy)
        .flatten()
        .filter(|&w| w >= lo && w <= hi)
        .collect();
    omega.sort_by(f64::total_cmp);
    omega.dedup();
    (!omega.is_empty()).then_some(omega)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(omega: &[f64], a33: impl Fn(f64) -> f64) -> AddedMass {
        AddedMass::Table(FrequencyTable {
            omega: omega.to_vec(),
            added_mass: omega
                .iter()
                .map(|&w| {
                    let mut m = Matrix6::zeros();
                    m[(2, 2)] = a33(w);
                    m
                })
                .collect(),
            damping: Vec::new(),
            infinite_frequency: None,
        })
    }

    fn condition(draft: f64, c33: f64, added_mass: AddedMass) -> LoadingCondition {
        let mut restoring = Matrix6::zeros();
        restoring[(2, 2)] = c33;
        LoadingCondition {
            draft,
            problem: OscillationProblem {
                restoring,
                rigid_body_mass: Matrix6::identity() * draft,
                added_mass,
                external_damping: Matrix6::zeros(),
            },
        }
    }

    #[test]
    fn tables_on_different_grids_mix_on_their_common_range() {
        // A33 linear in ω in each table, so the union-grid table holds the
        // exact mixture at every frequency, also between rows.
        let a = condition(2.0, 10.0, table(&[0.1, 0.5, 1.0, 2.0], |w| 3.0 + w));
        let b = condition(4.0, 30.0, table(&[0.3, 0.8, 1.5, 3.0], |w| 7.0 - 2.0 * w));
        let p = problem_at_draft(&[a, b], 2.5).unwrap();
        let AddedMass::Table(t) = &p.added_mass else {
            panic!("expected a table")
        };
        assert_eq!(t.omega, vec![0.3, 0.5, 0.8, 1.0, 1.5, 2.0]);
        for w in [0.3, 0.42, 0.77, 1.3, 2.0] {
            let expected = 0.75 * (3.0 + w) + 0.25 * (7.0 - 2.0 * w);
            let got = p.added_mass.added_mass_at(w).unwrap()[(2, 2)];
            assert!((got - expected).abs() < 1e-12, "{w}: {got} vs {expected}");
        }
        assert!((p.restoring[(2, 2)] - 15.0).abs() < 1e-12);
        assert!((p.rigid_body_mass[(0, 0)] - 2.5).abs() < 1e-12);
    }

    #[test]
    fn outside_the_conditions_is_an_error() {
        let a = condition(2.0, 10.0, table(&[0.1, 1.0], |_| 1.0));
        let b = condition(4.0, 30.0, table(&[2.0, 3.0], |_| 1.0));
        let set = [a, b];
        assert!(problem_at_draft(&set, 1.9).is_err());
        assert!(problem_at_draft(&set, 4.1).is_err());
        assert!(problem_at_draft(&set, f64::NAN).is_err());
        // No common frequency between the two tables.
        assert!(problem_at_draft(&set, 3.0).is_err());
        // At a condition, that condition's own problem.
        assert_eq!(problem_at_draft(&set, 4.0).unwrap(), set[1].problem);
    }
}
