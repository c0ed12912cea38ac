//! A WAMIT run named by a vessel file: its `.out`, `.frc`, `.1` and `.hst` read
//! and put together into dimensional data in BODY axes.

use super::HydrodynamicRun;
use super::wamit;
use crate::input::vessel_file::schema::{EnvironmentSection, ExportedCounts};
use crate::input::{InputError, read_text};
use nalgebra::{Matrix6, Vector3};
use std::path::{Path, PathBuf};

/// `body`: body k (1-based) of a multi-body run, the others held fixed; its
/// mass, centres and inertia then come from the vessel file. With the run's
/// `.pot` beside it (or its `.out`), the body origin XBODY it states is
/// honoured: the run is moved from there to CO, WAMIT's global origin on the
/// free surface (the vessel file's sections are then about CO too); without
/// one, the origin is CO.
pub(crate) fn read_wamit(
    vessel_path: &Path,
    base: &str,
    env: Option<&EnvironmentSection>,
    body: Option<usize>,
    exported: Option<ExportedCounts>,
) -> Result<HydrodynamicRun, InputError> {
    let (run, stated) = read_wamit_files(vessel_path, base, env, body, exported.as_ref())?;
    // The run log states the origin of a one-body run; otherwise the `.pot`
    // (never beside an export, which does not write one).
    let (source, origin) = match stated {
        Some(s) => s,
        None => {
            let dir = crate::input::folder_of(vessel_path);
            let pot = PathBuf::from(format!("{}.pot", dir.join(base).display()));
            if !pot.exists()
                || exported
                    .as_ref()
                    .is_some_and(|e| !e.wrote(&file_name(&pot)))
            {
                return Ok(run);
            }
            let origins = wamit::parse_pot_origins(&pot, &read_text(&pot)?)?;
            let k = body.unwrap_or(1);
            match origins.get(k - 1) {
                Some(&o) => (pot, o),
                None if origins.is_empty() => return Ok(run), // older format: no XBODY
                None => {
                    return Err(InputError::new(
                        &pot,
                        format!("XBODY: body {k} wanted, the file places {}", origins.len()),
                    ));
                }
            }
        }
    };
    let [x, y, z, yaw] = origin;
    if !(x.is_finite() && y.is_finite() && z.is_finite()) || yaw != 0.0 {
        return Err(InputError::new(
            &source,
            format!(
                "XBODY = {x} {y} {z} {yaw}: expected a finite origin with body axes parallel to the global ones (XBODY(4) = 0)"
            ),
        ));
    }
    let origin = crate::physics::frames::wamit_point_to_body(&Vector3::new(x, y, z));
    let mut run = run.moved_to_co(&origin);
    if origin != Vector3::zeros() {
        run.notes.push(format!(
            "{}: the body origin XBODY = ({x}, {y}, {z}) m is moved to CO on the free surface; the vessel file's centres are about CO",
            source.display()
        ));
    }
    Ok(run)
}

/// A run and, when its `.out` states it, the body origin (the `.out`'s path).
type RunWithOrigin = (HydrodynamicRun, Option<(PathBuf, [f64; 4])>);

/// The last component of a path, as text.
fn file_name(path: &Path) -> String {
    path.file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned())
}

fn read_wamit_files(
    vessel_path: &Path,
    base: &str,
    env: Option<&EnvironmentSection>,
    body: Option<usize>,
    exported: Option<&ExportedCounts>,
) -> Result<RunWithOrigin, InputError> {
    let dir = crate::input::folder_of(vessel_path);
    let stem = dir.join(base);
    // A file of the run: there, and (beside an export) written by it; a
    // stale file of another run beside an export is never picked up.
    let of_run = |p: &Path| p.exists() && exported.is_none_or(|e| e.wrote(&file_name(p)));
    // The run's file with this extension, which must exist.
    let existing = |e: &str| -> Result<PathBuf, InputError> {
        let p = PathBuf::from(format!("{}.{e}", stem.display()));
        if of_run(&p) {
            Ok(p)
        } else {
            Err(InputError::new(
                vessel_path,
                format!("WAMIT file {} does not exist", p.display()),
            )
            .in_field("hydrodynamics.wamit"))
        }
    };
    let read = |e: &str| -> Result<(PathBuf, String), InputError> {
        let p = existing(e)?;
        let t = read_text(&p)?;
        check_exported_counts(vessel_path, &p, e, &t, exported)?;
        Ok((p, t))
    };
    // A WAMIT-format export of another code (Capytaine's: `.1`, `.3`, `.hst`)
    // has no run log and no force control file: the coefficients alone, the
    // body's mass, centres and inertia from the vessel file.
    let log = PathBuf::from(format!("{}.out", stem.display()));
    let control = PathBuf::from(format!("{}.frc", stem.display()));
    let excitation_rows = exported.and_then(|e| e.rows_in_3);
    if body.is_some() || !of_run(&log) {
        let control = (body.is_none() && of_run(&control)).then_some(control);
        let one = PathBuf::from(format!("{}.1", stem.display()));
        let three = PathBuf::from(format!("{}.3", stem.display()));
        let present = Present {
            one: of_run(&one),
            three: of_run(&three),
            excitation_rows,
        };
        return Ok((
            coefficients_only(vessel_path, &stem, env, &read, (body, control), present)?,
            None,
        ));
    }
    // Only the head of the (long) run log is read.
    let out_path = existing("out")?;
    let summary = wamit::read_out(&out_path)?;
    let (frc_path, frc_text) = read("frc")?;
    let frc = wamit::parse_frc(&frc_path, &frc_text)?;
    let (one_path, one_text) = read("1")?;
    // A run `hydro export` wrote from another code's data (VERES, Capytaine)
    // has the periods that code computed, without ω = 0 or ω = ∞ perhaps.
    let coefficients = if exported.is_some() {
        wamit::parse_added_mass_export(&one_path, &one_text, None)?
    } else {
        wamit::parse_added_mass(&one_path, &one_text)?
    };
    let (hst_path, hst_text) = read("hst")?;
    let hst = wamit::parse_hst(&hst_path, &hst_text)?;

    let need = |v: Option<f64>, what: &str| {
        v.ok_or_else(|| InputError::new(&out_path, format!("no '{what}' line found")))
    };
    let mut notes = Vec::new();
    let ulen = summary.length_scale.unwrap_or(1.0);
    let g = match env.and_then(|e| e.g) {
        Some(g) => g,
        None => need(summary.gravity, "Gravity:")?,
    };
    let volume = need(summary.volume(), "Volumes (VOLX,VOLY,VOLZ):")? * ulen.powi(3);
    let volume = positive_volume(&out_path, volume)?;
    let cb = summary
        .centre_of_buoyancy_body()
        .ok_or_else(|| InputError::new(&out_path, "no 'Center of Buoyancy' line found"))?
        * ulen;
    let BodyFromControl {
        rho,
        cg,
        mass,
        mrb,
        damping,
        stiffness,
    } = body_from_control(frc, &frc_path, env, &summary, &out_path, volume, &mut notes)?;
    let table = wamit::dimensional_table(&coefficients, rho, ulen);
    let three = PathBuf::from(format!("{}.3", stem.display()));
    let excitation = excitation_beside(
        &three,
        of_run(&three),
        (rho, g, ulen),
        None,
        excitation_rows,
    );
    let origin = summary.body_origin.map(|o| (out_path.clone(), o));
    let run = HydrodynamicRun {
        rho,
        g,
        mass: Some(mass),
        volume: Some(volume),
        cg: Some(cg),
        cb: Some(cb),
        restoring: wamit::dimensional_restoring(&hst, rho, g, ulen),
        rigid_body_mass: Some(mrb),
        table,
        external_damping: damping,
        external_stiffness: stiffness,
        excitation,
        notes,
    };
    Ok((run, origin))
}

/// The displaced volume the run log states (m³), which must be positive.
fn positive_volume(out_path: &Path, volume: f64) -> Result<f64, InputError> {
    if volume > 0.0 && volume.is_finite() {
        Ok(volume)
    } else {
        Err(InputError::new(
            out_path,
            format!("Volumes: expected a positive displaced volume, got {volume} m³"),
        ))
    }
}

/// A `.frc`'s mass matrix against the body's size ∛∇
/// ([`crate::physics::plausibility::rigid_body_mass_verdict`]), about the
/// CG the `.frc` states (BODY axes from the body origin): WAMIT's body
/// origin may lie anywhere (a body of an array, or one written about a
/// point with `--about`), so its lever is no measure of the body; the
/// radii about the CG are, and so is a CG that M's coupling terms put far
/// from the stated one.
fn judge_mass_matrix(
    frc_path: &Path,
    m: &Matrix6<f64>,
    cg: &Vector3<f64>,
    volume: f64,
) -> Result<(), InputError> {
    use crate::physics::plausibility::{Verdict, rigid_body_mass_verdict};
    let about_cg = crate::physics::frames::matrix_about_point(m, cg);
    match rigid_body_mass_verdict(&about_cg, volume) {
        Verdict::Refuse(why) => Err(InputError::new(frc_path, format!("the mass matrix: {why}"))),
        _ => Ok(()),
    }
}

/// The body's water density, centre of gravity, mass, mass matrix and
/// external matrices in BODY axes.
struct BodyFromControl {
    rho: f64,
    cg: Vector3<f64>,
    mass: f64,
    mrb: Matrix6<f64>,
    damping: Matrix6<f64>,
    stiffness: Matrix6<f64>,
}

/// What the force control file gives of the body: alternative 2 states the
/// matrices, alternative 1 the VCG and radii of gyration with the mass ρ∇ (ρ
/// from the vessel file, else the run log, else the default, said in a note).
fn body_from_control(
    frc: wamit::ForceControl,
    frc_path: &Path,
    env: Option<&EnvironmentSection>,
    summary: &wamit::RunSummary,
    out_path: &Path,
    volume: f64,
    notes: &mut Vec<String>,
) -> Result<BodyFromControl, InputError> {
    let (rho, cg, mass, mrb, damping, stiffness) = match frc {
        wamit::ForceControl::Matrices {
            rho,
            centre_of_gravity,
            mass,
            damping,
            stiffness,
        } => {
            let rho = env.and_then(|e| e.rho).unwrap_or(rho);
            let m = mass.ok_or_else(|| {
                InputError::new(
                    frc_path,
                    "the mass matrix flag is 0: hydro needs the body's mass matrix",
                )
            })?;
            let body = crate::physics::frames::wamit_to_body(&m);
            let cg = crate::physics::frames::wamit_point_to_body(&centre_of_gravity);
            judge_mass_matrix(frc_path, &body, &cg, volume)?;
            (
                rho,
                cg,
                body[(0, 0)],
                body,
                damping
                    .map(|d| crate::physics::frames::wamit_to_body(&d))
                    .unwrap_or_else(Matrix6::zeros),
                stiffness
                    .map(|k| crate::physics::frames::wamit_to_body(&k))
                    .unwrap_or_else(Matrix6::zeros),
            )
        }
        wamit::ForceControl::Radii { vcg, radii } => {
            let rho = match (env.and_then(|e| e.rho), summary.water_density) {
                (Some(r), _) => r,
                (None, Some(stated)) => stated,
                (None, None) => {
                    let rho = crate::physics::vessel::Environment::default().rho;
                    notes.push(format!(
                        "{} states no water density; taking ρ = {rho} kg/m³ (set environment.rho to change it)",
                        out_path.display()
                    ));
                    rho
                }
            };
            let mass = rho * volume;
            let m = wamit::radii_mass_matrix(mass, vcg, &radii);
            let cg = Vector3::new(0.0, 0.0, -vcg);
            (
                rho,
                cg,
                mass,
                crate::physics::frames::wamit_to_body(&m),
                Matrix6::zeros(),
                Matrix6::zeros(),
            )
        }
    };
    Ok(BodyFromControl {
        rho,
        cg,
        mass,
        mrb,
        damping,
        stiffness,
    })
}

/// The run's diffraction excitation (`.3` at `path`, there when `present`),
/// to be read when asked for; about the run's origin until it is moved.
/// `rows`: the count an export wrote, checked when it is read.
fn excitation_beside(
    path: &Path,
    present: bool,
    (rho, g, ulen): (f64, f64, f64),
    body: Option<usize>,
    rows: Option<usize>,
) -> super::ExcitationSource {
    if !present && path.exists() {
        return super::ExcitationSource::Absent(format!(
            "{} is not among the files `hydro export` wrote (hydrodynamics.exported.files): the vessel exported had no wave excitation, and a file of another run is not read",
            path.display()
        ));
    }
    if !present {
        return super::ExcitationSource::Missing(path.to_path_buf());
    }
    super::ExcitationSource::Wamit(super::wamit_excitation::ExcitationFile {
        path: path.to_path_buf(),
        rho,
        g,
        ulen,
        origin: Vector3::zeros(),
        body,
        rows,
    })
}

/// Which optional files of a run without its `.out` are there (and, beside
/// an export, were written by it), and the `.3`'s rows the export wrote.
struct Present {
    one: bool,
    three: bool,
    excitation_rows: Option<usize>,
}

/// A file `hydro export` wrote has the counts its companion states, else it
/// was cut short (a full disk, a copy broken off): refused, naming both.
fn check_exported_counts(
    vessel_path: &Path,
    path: &Path,
    extension: &str,
    text: &str,
    exported: Option<&ExportedCounts>,
) -> Result<(), InputError> {
    let Some(counts) = exported else {
        return Ok(());
    };
    let (expected_rows, expected_periods) = match extension {
        "1" => (counts.rows_in_1, counts.periods_in_1),
        "hst" => (counts.rows_in_hst, None),
        _ => return Ok(()),
    };
    let (found_rows, found_periods) = wamit::row_and_period_counts(text);
    let cut = |what: &str, field: &str, found: usize, expected: usize| {
        InputError::new(
            vessel_path,
            format!(
                "{} has {found} {what}, but {expected} were written: it is incomplete (cut short?); export it again",
                path.display()
            ),
        )
        .in_field(format!("hydrodynamics.exported.{field}"))
    };
    if let Some(expected) = expected_rows
        && expected != found_rows
    {
        let field = if extension == "1" {
            "rows_in_1"
        } else {
            "rows_in_hst"
        };
        return Err(cut("rows", field, found_rows, expected));
    }
    if let Some(expected) = expected_periods
        && expected != found_periods
    {
        return Err(cut("periods", "periods_in_1", found_periods, expected));
    }
    Ok(())
}

/// Reads one of the run's files by extension: its path and text.
type RunFileReader<'a> = dyn Fn(&str) -> Result<(PathBuf, String), InputError> + 'a;

/// The note that says where a run without its `.out` takes what WAMIT did
/// not write.
fn data_source_note(
    vessel_path: &Path,
    stem: &Path,
    body: Option<usize>,
    has_control: bool,
) -> String {
    match body {
        None if has_control => format!(
            "{}: no .out beside the .frc: the displaced volume (m/ρ unless given) and the centre of buoyancy come from {}",
            stem.display(),
            vessel_path.display()
        ),
        Some(k) => format!(
            "{}: body {k} alone, the other bodies held fixed (their couplings left out); its mass, centres and inertia come from {}",
            stem.display(),
            vessel_path.display()
        ),
        None => format!(
            "{}: no .out or .frc beside the .1 and .hst (a WAMIT-format export): mass, centres and inertia come from {}",
            stem.display(),
            vessel_path.display()
        ),
    }
}

/// A run of `.1` and `.hst` without a `.out` (a WAMIT-format export of
/// another code, or `hydro export`'s): ρ and g from the vessel file's
/// environment, else the `.frc`'s ρ, else 1025 kg/m³ and 9.81 m/s² (said in a
/// note); the length scale 1. A `.frc` of alternative 2 beside them gives the
/// mass matrix, CG and external matrices; the displaced volume is then m/ρ.
fn coefficients_only(
    vessel_path: &Path,
    stem: &Path,
    env: Option<&EnvironmentSection>,
    read: &RunFileReader<'_>,
    (body, control): (Option<usize>, Option<PathBuf>),
    present: Present,
) -> Result<HydrodynamicRun, InputError> {
    let frc = match &control {
        Some(p) => match wamit::parse_frc(p, &read_text(p)?)? {
            wamit::ForceControl::Radii { .. } => {
                return Err(InputError::new(
                    p,
                    "alternative 1 (VCG and radii of gyration) needs the run's .out for the displaced volume, and there is none beside it; write alternative 2 (the mass matrix)",
                ));
            }
            wamit::ForceControl::Matrices {
                rho,
                centre_of_gravity,
                mass,
                damping,
                stiffness,
            } => Some((rho, centre_of_gravity, mass, damping, stiffness)),
        },
        None => None,
    };
    // `hydro export` of a vessel without A(ω) writes no `.1`: hydrostatics only.
    let coefficients = if frc.is_some() && !present.one {
        None
    } else {
        let (one_path, one_text) = read("1")?;
        Some(wamit::parse_added_mass_export(&one_path, &one_text, body)?)
    };
    let (hst_path, hst_text) = read("hst")?;
    let hst = wamit::parse_hst_body(&hst_path, &hst_text, body)?;
    let mut notes = vec![data_source_note(vessel_path, stem, body, frc.is_some())];
    let defaults = crate::physics::vessel::Environment::default();
    let rho = env
        .and_then(|e| e.rho)
        .or(frc.as_ref().map(|f| f.0))
        .unwrap_or_else(|| {
            notes.push(format!(
                "no water density given: ρ = {} kg/m³",
                defaults.rho
            ));
            defaults.rho
        });
    let g = env.and_then(|e| e.g).unwrap_or(defaults.g);
    let table = match &coefficients {
        Some(c) => wamit::dimensional_table(c, rho, 1.0),
        None => {
            notes.push(format!(
                "{}: no .1, so no added mass: hydrostatics only",
                stem.display()
            ));
            crate::physics::motion::periods::FrequencyTable {
                omega: Vec::new(),
                added_mass: Vec::new(),
                damping: Vec::new(),
                infinite_frequency: None,
            }
        }
    };
    use crate::physics::frames::{wamit_point_to_body, wamit_to_body};
    let body_axes = |m: Option<Matrix6<f64>>| m.map(|m| wamit_to_body(&m));
    let (cg, mrb, damping, stiffness) = match frc {
        Some((_, cg, mass, damping, stiffness)) => (
            Some(wamit_point_to_body(&cg)),
            body_axes(mass),
            body_axes(damping),
            body_axes(stiffness),
        ),
        None => (None, None, None, None),
    };
    if let (Some(m), Some(p), Some(cg)) = (&mrb, &control, &cg) {
        judge_mass_matrix(p, m, cg, m[(0, 0)] / rho)?;
    }
    let mass = mrb.map(|m| m[(0, 0)]);
    let three = PathBuf::from(format!("{}.3", stem.display()));
    let excitation = excitation_beside(
        &three,
        present.three,
        (rho, g, 1.0),
        body,
        present.excitation_rows,
    );
    Ok(HydrodynamicRun {
        rho,
        g,
        mass,
        volume: mass.map(|m| m / rho),
        cg,
        cb: None,
        restoring: wamit::dimensional_restoring(&hst, rho, g, 1.0),
        rigid_body_mass: mrb,
        table,
        external_damping: damping.unwrap_or_else(Matrix6::zeros),
        external_stiffness: stiffness.unwrap_or_else(Matrix6::zeros),
        excitation,
        notes,
    })
}
