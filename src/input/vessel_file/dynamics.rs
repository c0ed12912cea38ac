//! The vessel file's dynamics: rigid-body mass from inertia or radii of
//! gyration, and added mass from a WAMIT run, a table or constants.

use super::field_check::Check;
use super::schema::{ConstantAddedMass, MatrixInput, VesselFile};
use crate::input::InputError;
use crate::input::hydrodynamic::HydrodynamicRun;
use crate::physics::motion::periods::AddedMass;
use crate::physics::vessel::{Dynamics, Vessel, estimated_radii_of_gyration, rigid_body_mass};
use nalgebra::{Matrix6, Vector3};
use std::path::Path;

/// The dynamics of the `[hydrodynamics]` section, if there is one.
pub(super) fn build_dynamics(
    c: &Check,
    path: &Path,
    file: &VesselFile,
    vessel: &Vessel,
    wamit_run: Option<HydrodynamicRun>,
    notes: &mut Vec<String>,
) -> Result<Option<Dynamics>, InputError> {
    let Some(h) = &file.hydrodynamics else {
        return Ok(None);
    };
    // A run of hydrostatics only (`hydro export` of a vessel whose added
    // mass is constant) takes its added mass from [hydrodynamics.added_mass].
    let hydrostatics_only = wamit_run.as_ref().is_some_and(|w| w.table.omega.is_empty());
    let forms = [
        h.wamit.is_some() || h.veres.is_some() || h.nemoh.is_some() || h.capytaine.is_some(),
        h.table.is_some(),
        h.rows.is_some(),
        h.added_mass.is_some() && !hydrostatics_only,
    ]
    .iter()
    .filter(|&&f| f)
    .count();
    if forms != 1 {
        return Err(c.fail(
            "hydrodynamics",
            format!("expected exactly one of wamit (or veres, nemoh, capytaine), table, rows and added_mass (found {forms})"),
        ));
    }
    let m = vessel.mass;
    let springs = external_springs(c, file)?;
    if let Some(w) = wamit_run {
        let added_mass = match (&h.added_mass, w.table.omega.is_empty()) {
            (Some(a), true) => constant_added_mass(c, a, None, vessel)?,
            (None, true) => return Ok(None), // a run of hydrostatics only (its notes say so)
            (_, false) => AddedMass::Table(w.table),
        };
        let (rigid_body_mass, estimate) = if file.inertia.is_some() {
            let (inertia, est) = principal_inertia(c, file, vessel, notes)?;
            (rigid_body_mass(m, &vessel.centre_of_gravity, inertia), est)
        } else {
            match w.rigid_body_mass {
                Some(run_mass) => (run_mass_matrix(c, vessel, run_mass, notes)?, false),
                None => {
                    return Err(c.fail(
                        "inertia",
                        "missing section: the hydrodynamic run states no mass matrix (no .frc, no NEMOH inertia file): give ix, iy, iz or r44, r55, r66",
                    ));
                }
            }
        };
        return Ok(Some(Dynamics {
            rigid_body_mass,
            inertia_is_estimate: estimate,
            added_mass,
            external_damping: w.external_damping + springs.1,
            external_stiffness: w.external_stiffness + springs.0,
        }));
    }
    let (inertia, estimate) = principal_inertia(c, file, vessel, notes)?;
    let mrb = rigid_body_mass(m, &vessel.centre_of_gravity, inertia);
    let added_mass = if let Some(a) = &h.added_mass {
        constant_added_mass(c, a, Some([m, inertia[0], inertia[1]]), vessel)?
    } else if let Some(rows) = &h.rows {
        AddedMass::Table(
            crate::input::hydrodynamic::added_mass_table::table_from_rows(
                path,
                "hydrodynamics.rows",
                rows,
            )?,
        )
    } else {
        let rel = h.table.as_deref().expect("one form is present");
        let table_path = crate::input::folder_of(path).join(rel);
        if !table_path.exists() {
            return Err(c.fail(
                "hydrodynamics.table",
                format!("file {} does not exist", table_path.display()),
            ));
        }
        AddedMass::Table(crate::input::hydrodynamic::added_mass_table::read_csv(
            &table_path,
        )?)
    };
    Ok(Some(Dynamics {
        rigid_body_mass: mrb,
        inertia_is_estimate: estimate,
        added_mass,
        external_damping: springs.1,
        external_stiffness: springs.0,
    }))
}

/// The principal moments of inertia about the CG (kg m²) from `[inertia]`, or
/// estimated from the radii of gyration by vessel type (reference §5, said in
/// a note); `true` when estimated.
fn principal_inertia(
    c: &Check,
    file: &VesselFile,
    vessel: &Vessel,
    notes: &mut Vec<String>,
) -> Result<([f64; 3], bool), InputError> {
    let m = vessel.mass;
    if let Some(i) = &file.inertia {
        let pick = |r: Option<f64>,
                    inertia: Option<f64>,
                    rn: &str,
                    iname: &str|
         -> Result<f64, InputError> {
            match (r, inertia) {
                (Some(r), None) => Ok(m * c.positive(&format!("inertia.{rn}"), r)?.powi(2)),
                (None, Some(v)) => c.positive(&format!("inertia.{iname}"), v),
                _ => Err(c.fail(
                    &format!("inertia.{rn}"),
                    format!("expected exactly one of {rn} (m) and {iname} (kg m²)"),
                )),
            }
        };
        return Ok((
            [
                pick(i.r44, i.ix, "r44", "ix")?,
                pick(i.r55, i.iy, "r55", "iy")?,
                pick(i.r66, i.iz, "r66", "iz")?,
            ],
            false,
        ));
    }
    let pp = vessel.particulars.ok_or_else(|| {
        c.fail(
            "inertia",
            "missing: no inertia given and no lpp, beam to estimate it",
        )
    })?;
    let r = estimated_radii_of_gyration(vessel.vessel_type, pp.length, pp.beam)
            .ok_or_else(|| c.fail("inertia", "missing: give r44, r55, r66 (or ix, iy, iz), or a type (tanker, offshore, semisub) to estimate them"))?;
    notes.push(format!(
            "inertia estimated from radii of gyration by vessel type: R44 = {:.2} m, R55 = {:.2} m, R66 = {:.2} m",
            r[0], r[1], r[2]
        ));
    Ok(([m * r[0] * r[0], m * r[1] * r[1], m * r[2] * r[2]], true))
}

/// M_RB about CO from `[inertia]` for a file without a `[hydrodynamics]`
/// section (`hydro export` writes it), or `None` when the file gives none.
pub(super) fn rigid_body_mass_from_inertia(
    c: &Check,
    file: &VesselFile,
    vessel: &Vessel,
) -> Result<Option<Matrix6<f64>>, InputError> {
    if file.inertia.is_none() {
        return Ok(None);
    }
    let (inertia, _) = principal_inertia(c, file, vessel, &mut Vec::new())?;
    Ok(Some(rigid_body_mass(
        vessel.mass,
        &vessel.centre_of_gravity,
        inertia,
    )))
}

/// The sum of `[mooring]` and `[control]`: (K_p, D + K_d) about CO.
fn external_springs(
    c: &Check,
    file: &VesselFile,
) -> Result<(Matrix6<f64>, Matrix6<f64>), InputError> {
    let mut stiffness = Matrix6::zeros();
    let mut damping = Matrix6::zeros();
    for (name, section) in [("mooring", &file.mooring), ("control", &file.control)] {
        let Some(section) = section else { continue };
        if let Some(k) = &section.stiffness {
            stiffness += matrix_input(c, &format!("{name}.stiffness"), k)?;
        }
        if let Some(d) = &section.damping {
            damping += matrix_input(c, &format!("{name}.damping"), d)?;
        }
    }
    Ok((stiffness, damping))
}

fn matrix_input(c: &Check, field: &str, m: &MatrixInput) -> Result<Matrix6<f64>, InputError> {
    let matrix = match m {
        MatrixInput::Diagonal(d) if d.len() == 6 => {
            Matrix6::from_diagonal(&nalgebra::Vector6::from_column_slice(d))
        }
        MatrixInput::Full(rows) if rows.len() == 6 && rows.iter().all(|r| r.len() == 6) => {
            Matrix6::from_fn(|i, j| rows[i][j])
        }
        _ => {
            return Err(c.fail(
                field,
                "expected six diagonal values (surge, sway, heave, roll, pitch, yaw) or a 6 × 6 matrix",
            ));
        }
    };
    if let Some(v) = matrix.iter().find(|v| !v.is_finite()) {
        return Err(c.fail(field, format!("expected finite numbers, got {v}")));
    }
    if (0..6).any(|i| matrix[(i, i)] < 0.0) {
        return Err(c.fail(field, "expected diagonal values ≥ 0 (a spring or damper that feeds energy in is not a mooring)"));
    }
    Ok(matrix)
}

/// Constant added mass (`[hydrodynamics.added_mass]`), given about the CF
/// as a33, a44, a55 or as fractions κ of m, I_x, I_y (`masses`; `None` beside
/// a hydrodynamic run, whose inertia is a matrix: then only a33, a44, a55).
fn constant_added_mass(
    c: &Check,
    a: &ConstantAddedMass,
    masses: Option<[f64; 3]>,
    vessel: &Vessel,
) -> Result<AddedMass, InputError> {
    let mut am = Matrix6::zeros();
    for (k, (value, kappa, name)) in [
        (a.a33, a.kappa33, "33"),
        (a.a44, a.kappa44, "44"),
        (a.a55, a.kappa55, "55"),
    ]
    .into_iter()
    .enumerate()
    {
        let d = 2 + k;
        am[(d, d)] = match (value, kappa) {
            (Some(v), None) => c.non_negative(&format!("hydrodynamics.added_mass.a{name}"), v)?,
            (None, Some(r)) => {
                let field = format!("hydrodynamics.added_mass.kappa{name}");
                let Some(masses) = masses else {
                    return Err(c.fail(
                        &field,
                        format!(
                            "beside a hydrodynamic run give a{name} (kg or kg·m²), not a fraction"
                        ),
                    ));
                };
                masses[k] * c.non_negative(&field, r)?
            }
            (None, None) => 0.0,
            _ => {
                return Err(c.fail(
                    &format!("hydrodynamics.added_mass.a{name}"),
                    format!("give a{name} or kappa{name}, not both"),
                ));
            }
        };
    }
    // Constant added mass is given about the CF, where the decoupled equations hold.
    let cf = vessel
        .waterplane
        .map(|w| Vector3::new(w.lcf, w.tcf, 0.0))
        .unwrap_or_else(Vector3::zeros);
    Ok(AddedMass::Constant {
        added_mass: crate::physics::frames::matrix_about_origin(&am, &cf),
        damping: Matrix6::zeros(),
    })
}

/// The run's M_RB (about CO) for this vessel: scaled to the vessel file's
/// mass where that differs (the run's CG and radii of gyration kept, so that
/// every entry of M_RB is proportional to m), said in a note; refused where
/// the run's inertia about the CG is zero (a `.frc` of alternative 1 with
/// zero radii, as WEC-Sim's sphere writes it), which no body has.
fn run_mass_matrix(
    c: &Check,
    vessel: &Vessel,
    run: Matrix6<f64>,
    notes: &mut Vec<String>,
) -> Result<Matrix6<f64>, InputError> {
    let run_mass = run[(0, 0)];
    let about_cg = crate::physics::frames::matrix_about_point(&run, &vessel.centre_of_gravity);
    let reference = run_mass * (1.0 + vessel.centre_of_gravity.norm_squared());
    if (3..6).any(|i| about_cg[(i, i)] <= 1e-12 * reference) {
        return Err(c.fail(
            "inertia",
            format!(
                "missing section: the run's mass matrix has zero inertia about the CG (I_x, I_y, I_z = {:.4e}, {:.4e}, {:.4e} kg m²: a .frc with zero radii of gyration); give [inertia] ix, iy, iz or r44, r55, r66",
                about_cg[(3, 3)],
                about_cg[(4, 4)],
                about_cg[(5, 5)]
            ),
        ));
    }
    if (vessel.mass - run_mass).abs() <= 1e-9 * run_mass {
        return Ok(run);
    }
    notes.push(format!(
        "particulars.mass {} kg replaces the run's {run_mass} kg in its mass matrix (its CG and radii of gyration kept)",
        vessel.mass
    ));
    Ok(run * (vessel.mass / run_mass))
}
