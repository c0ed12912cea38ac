//! The vessel description file (TOML or JSON, one schema; the extension picks the
//! parser), checked and turned into a [`Vessel`]. The schema is in
//! [`self::schema`], documented in `docs/vessel-format.md`; the sections
//! are built in `vessel_sections`, `vessel_dynamics` and `wamit_run`.
//!
//! ```
//! use hydro::input::vessel_file::load_vessel_text;
//! use std::path::Path;
//!
//! let text = r#"
//! name = "Box barge"
//! kind = "surface"
//! [particulars]
//! lpp = 100.0
//! beam = 20.0
//! draft = 5.0
//! volume = 10000.0
//! [gravity]
//! kg = 6.0
//! [buoyancy]
//! kb = 2.5
//! [waterplane]
//! half = true
//! outline = [[-50.0, 0.0], [-50.0, 10.0], [50.0, 10.0], [50.0, 0.0]]
//! "#;
//! let loaded = load_vessel_text(Path::new("barge.toml"), text).unwrap();
//! // The mass follows from ρ∇ with the default sea water.
//! assert!((loaded.vessel.mass - 1025.0 * 10_000.0).abs() < 1e-6);
//! // A mistake is one line naming the field.
//! let bad = text.replace("kg = 6.0", "kg = \"six\"");
//! let e = load_vessel_text(Path::new("barge.toml"), &bad).unwrap_err();
//! assert!(e.to_string().contains("gravity.kg"), "{e}");
//! ```

mod bare_mesh;
mod carried;
pub mod compartments;
mod conditions;
mod dynamics;
mod field_check;
mod hull_source;
mod loaded;
pub mod loading_condition;
pub mod loading_tables;
pub mod schema;
mod sections;
pub mod strength;
mod tank_geometry;

pub use bare_mesh::{BareMeshVessel, GivenBody, bare_mesh_vessel};
pub use carried::carried_sections;
pub use hull_source::{HullSource, hull_source};
pub use loaded::{HullMesh, LoadedCondition, LoadedVessel};

use crate::input::hydrodynamic::HydrodynamicRun;
use crate::input::hydrodynamic::capytaine::read_capytaine;
use crate::input::hydrodynamic::nemoh::read_nemoh;
use crate::input::hydrodynamic::veres::read_veres;
use crate::input::hydrodynamic::wamit_run::read_wamit;
use crate::input::{InputError, read_document_text};
use crate::physics::hydrostatics::stability::morrish_kb;
use crate::physics::plausibility::{
    block_coefficient_verdict, mass_against_displacement, water_density_verdict,
};
use crate::physics::vessel::{
    Dynamics, Environment, Kind, Particulars, SuspendedLoad, Vessel, VesselType,
};
use conditions::{build_conditions, check_single_condition};
use dynamics::{build_dynamics, rigid_body_mass_from_inertia};
use field_check::Check;
use nalgebra::{Matrix6, Vector3};
use schema::{KbEstimate, KindName, TypeName, VesselFile};
use sections::{
    build_area_table, build_tank, build_waterplane, check_ballast, hull_hydrostatics,
    judge_tank_densities,
};
use std::path::Path;

/// Parses vessel text; the format follows the file name's extension.
pub fn parse_vessel_text(path: &Path, text: &str) -> Result<VesselFile, InputError> {
    crate::input::parse_document(path, text, "a vessel description").map_err(other_kind_of_file)
}

/// An unknown field that says what the file is (a criteria file's `rule`, a
/// scenario's `setpoint`) or names a format not read (`aqwa`): said in those
/// words instead of "did you mean".
fn other_kind_of_file(mut e: InputError) -> InputError {
    let unknown = e
        .message
        .strip_prefix("unknown field `")
        .and_then(|m| m.split('`').next())
        .map(str::to_string);
    let Some(unknown) = unknown else {
        return e;
    };
    let at_top = e.field.as_deref().is_none_or(|f| !f.contains('.'));
    let is = |names: &[&str]| names.contains(&unknown.as_str());
    let said = if at_top && is(&["rule", "criterion"]) {
        Some("this looks like a criteria file (it has [[rule]]), not a vessel: give it to `hydro stability` or `hydro damage` with --criteria FILE, after the vessel".to_string())
    } else if at_top
        && is(&[
            "duration",
            "setpoint",
            "step_load",
            "moving_mass",
            "controller",
        ])
    {
        Some("this looks like a pretrim scenario, not a vessel: give it with `hydro pretrim --scenario FILE`".to_string())
    } else if e
        .field
        .as_deref()
        .is_some_and(|f| f.starts_with("hydrodynamics."))
        && !unknown.contains('_')
        && e.message.contains("expected one of `wamit`")
    {
        Some(format!(
            "unknown field `{unknown}`: the hydrodynamic data read are wamit (WAMIT or a WAMIT-format export: .1, .3, .hst, .frc, .out), veres (ShipX/VERES .re7, .re8), nemoh (a NEMOH result folder), capytaine (a Capytaine NetCDF dataset), table (a CSV of A and B) and rows; {} is not read yet",
            match unknown.to_ascii_lowercase().as_str() {
                "aqwa" => "ANSYS AQWA's output".to_string(),
                "hams" => "HAMS's output".to_string(),
                "orcaflex" => "OrcaFlex's".to_string(),
                other => format!("'{other}'"),
            }
        ))
    } else {
        None
    };
    if let Some(said) = said {
        e.message = said;
    }
    e
}

/// Reads, parses and checks a vessel file; WAMIT and table files it names are
/// read relative to it.
pub fn load_vessel(path: &Path) -> Result<LoadedVessel, InputError> {
    let text = read_document_text(path)?;
    load_vessel_text(path, &text)
}

/// Parses and checks vessel text as if read from `path` (for built-in vessels).
pub fn load_vessel_text(path: &Path, text: &str) -> Result<LoadedVessel, InputError> {
    let file = parse_vessel_text(path, text)?;
    build_vessel(path, file)
}

/// Whether vessel text describes a loading condition (`[lightship]` and no
/// `[gravity]`), which `hydro stability` reads, rather than a vessel.
pub fn describes_loading_condition(path: &Path, text: &str) -> Result<bool, InputError> {
    let file = parse_vessel_text(path, text)?;
    Ok(file.lightship.is_some() && file.gravity.is_none())
}

pub(super) fn build_vessel(path: &Path, file: VesselFile) -> Result<LoadedVessel, InputError> {
    let c = Check { path };
    if let Some(h) = &file.hydrodynamics {
        if !h.condition.is_empty() {
            return build_conditions(path, file, &build_vessel);
        }
        check_single_condition(&c, h)?;
    }
    let mut notes = Vec::new();
    let (kind, vessel_type) = kind_and_type(&file);
    if file.name.trim().is_empty() {
        return Err(c.fail("name", "expected a non-empty name"));
    }
    let (wamit_run, run_name) = hydrodynamic_run(&c, path, &file)?;
    let excitation_source = wamit_run.as_ref().map(|r| r.excitation.clone());
    if let Some(run) = &wamit_run {
        notes.extend(run.notes.iter().cloned());
    }
    let environment = environment(&c, &file, wamit_run.as_ref())?;
    let Environment { rho, g } = environment;
    let given = given_particulars(&c, &file)?;
    let (particulars, draft) = (given.particulars, given.draft);
    let (hull_mesh, hull) = hull_at_rest(path, &file)?;
    let mass_in = given.mass_in(g);
    let volume_in = given.volume_in(rho, g).or(hull.as_ref().map(|h| h.volume));
    let body = file.hydrodynamics.as_ref().and_then(|h| h.body);
    let run = wamit_run.as_ref();
    let (mass, volume) = mass_and_volume(&c, kind, (mass_in, volume_in), run, rho, body)?;
    let cg = centre_of_gravity(&c, &file, draft, wamit_run.as_ref())?;
    let Centres {
        waterplane,
        cb,
        area_table,
    } = waterplane_and_buoyancy(
        &c,
        &file,
        (hull.as_ref(), wamit_run.as_ref()),
        (particulars, draft, volume),
        (rho * g, mass * g, &cg),
        &mut notes,
    )?;
    let (given_gm_t, given_gm_l) = given_metacentric_heights(&c, &file)?;
    let tanks = (file.tank.iter().enumerate())
        .map(|(i, t)| build_tank(&c, i, t, particulars, None))
        .collect::<Result<Vec<_>, _>>()?;
    let loads = suspended_loads(&c, &file)?;
    let warnings = plausibility_warnings(
        &c,
        &GivenDisplacement {
            kind,
            rho,
            rho_given: file.environment.as_ref().and_then(|e| e.rho).is_some(),
            volume,
            mass_in,
            mass_field: given.mass_field(),
            volume_from_geometry: hull.is_some() || (wamit_run.is_some() && given.volume.is_none()),
            particulars,
            run: wamit_run.as_ref(),
            run_name,
        },
        &tanks,
    )?;

    let vessel = Vessel {
        name: file.name.clone(),
        kind,
        vessel_type,
        environment,
        particulars,
        mass,
        volume,
        centre_of_gravity: cg,
        centre_of_buoyancy: cb,
        waterplane,
        area_table,
        given_gm_t,
        given_gm_l,
        tanks,
        loads,
        restoring_matrix: wamit_run.as_ref().map(|w| w.restoring),
    };
    let (dynamics, rigid_body_mass) =
        dynamics_and_inertia(&c, &file, &vessel, wamit_run, &mut notes)?;
    if let Some(b) = &file.ballast {
        check_ballast(&c, b, vessel.tanks.len())?;
    }
    Ok(LoadedVessel {
        path: path.to_path_buf(),
        vessel,
        dynamics,
        ballast: file.ballast,
        notes,
        warnings,
        conditions: Vec::new(),
        rigid_body_mass,
        hull: hull_mesh,
        excitation_source,
    })
}

/// GM_T and GM_L as the file states them (`[metacentric]`), to compare.
fn given_metacentric_heights(
    c: &Check,
    file: &VesselFile,
) -> Result<(Option<f64>, Option<f64>), InputError> {
    let m = file.metacentric.as_ref();
    Ok((
        c.opt("metacentric.gm_t", m.and_then(|m| m.gm_t), Check::finite)?,
        c.opt("metacentric.gm_l", m.and_then(|m| m.gm_l), Check::finite)?,
    ))
}

/// The waterplane, the centre of buoyancy and the area table of a vessel.
struct Centres {
    waterplane: Option<crate::physics::hydrostatics::waterplane::Waterplane>,
    cb: Option<Vector3<f64>>,
    area_table: Option<crate::physics::hydrostatics::waterplane::AreaTable>,
}

/// The waterplane (given, from the hull, else from the run's C33, C44, C55),
/// the centre of buoyancy (which the Morrish estimate takes from the given
/// waterplane) and the area table checked against the waterplane.
fn waterplane_and_buoyancy(
    c: &Check,
    file: &VesselFile,
    (hull, run): (
        Option<&crate::physics::mesh::MeshHydrostatics>,
        Option<&HydrodynamicRun>,
    ),
    (particulars, draft, volume): (Option<Particulars>, Option<f64>, f64),
    (rho_g, weight, cg): (f64, f64, &Vector3<f64>),
    notes: &mut Vec<String>,
) -> Result<Centres, InputError> {
    let mut waterplane = given_waterplane(c, file, hull, particulars)?;
    let cb = centre_of_buoyancy(
        c,
        file,
        (draft, volume, waterplane.as_ref()),
        run,
        hull,
        notes,
    )?;
    if waterplane.is_none() {
        waterplane = run_waterplane(c, run, (rho_g, volume, weight), cg, cb)?;
    }
    let area_table = match file.waterplane.as_ref().and_then(|w| w.area_table.as_ref()) {
        Some(rows) => Some(build_area_table(c, rows, waterplane.as_ref())?),
        None => None,
    };
    Ok(Centres {
        waterplane,
        cb,
        area_table,
    })
}

/// The vessel's dynamics (from its run or its `[dynamics]`) and its
/// rigid-body mass matrix: the dynamics' own, else from the given inertia.
fn dynamics_and_inertia(
    c: &Check,
    file: &VesselFile,
    vessel: &Vessel,
    run: Option<HydrodynamicRun>,
    notes: &mut Vec<String>,
) -> Result<(Option<Dynamics>, Option<Matrix6<f64>>), InputError> {
    let dynamics = build_dynamics(c, c.path, file, vessel, run, notes)?;
    let rigid_body_mass = match &dynamics {
        Some(d) => Some(d.rigid_body_mass),
        None => rigid_body_mass_from_inertia(c, file, vessel)?,
    };
    Ok((dynamics, rigid_body_mass))
}

/// How a vessel file gave its displacement, for [`plausibility_warnings`].
struct GivenDisplacement<'a> {
    kind: Kind,
    rho: f64,
    /// `environment.rho` written in the file (a default is not judged).
    rho_given: bool,
    volume: f64,
    /// The mass as given (mass or weight / g), if it was.
    mass_in: Option<f64>,
    /// The field the displacement was given in, for the messages.
    mass_field: &'static str,
    /// The volume came from a mesh or a hydrodynamic run, not from the user.
    volume_from_geometry: bool,
    particulars: Option<Particulars>,
    run: Option<&'a crate::input::hydrodynamic::HydrodynamicRun>,
    /// The run as the file names it.
    run_name: &'a str,
}

/// The vessel's numbers judged against its own geometry
/// (`physics::plausibility`): water density, C_B of L·B·T, the given mass
/// (or the run's own) against ρ∇ of the run, and each tank's density.
/// Refusals are errors naming the field; unusual values are the warnings
/// returned.
fn plausibility_warnings(
    c: &Check,
    d: &GivenDisplacement,
    tanks: &[crate::physics::vessel::Tank],
) -> Result<Vec<String>, InputError> {
    let mut warnings = Vec::new();
    let mut judge =
        |field: &str, verdict| -> Result<(), InputError> { c.judge(field, verdict, &mut warnings) };
    if d.rho_given {
        judge("environment.rho", water_density_verdict(d.rho))?;
    }
    if d.kind == Kind::Surface
        && !d.volume_from_geometry
        && let Some(pp) = d.particulars
    {
        judge(
            d.mass_field,
            block_coefficient_verdict(d.volume, pp.length, pp.beam, pp.draft),
        )?;
    }
    // A given mass, or the run's own (a `.frc` mass of 3.4e38), against the
    // run's displaced volume.
    let run_field = format!(
        "hydrodynamics (the mass and volume of the run {})",
        d.run_name
    );
    let (mass, field) = match (d.mass_in, d.run.and_then(|w| w.mass)) {
        (Some(m), _) => (Some(m), d.mass_field),
        (None, m) => (m, run_field.as_str()),
    };
    if let (Some(m), Some(run_volume), Kind::Surface) = (mass, d.run.and_then(|w| w.volume), d.kind)
    {
        judge(
            field,
            mass_against_displacement(
                m,
                d.rho,
                run_volume,
                "the hydrodynamic run's displaced volume",
            ),
        )?;
    }
    judge_tank_densities(c, tanks, &mut warnings)?;
    Ok(warnings)
}

/// The hydrodynamic run the file names (one of wamit, veres, nemoh,
/// capytaine), read, and the name it was given by.
fn hydrodynamic_run<'f>(
    c: &Check,
    path: &Path,
    file: &'f VesselFile,
) -> Result<(Option<HydrodynamicRun>, &'f str), InputError> {
    let hydro = file.hydrodynamics.as_ref();
    let runs = [
        hydro.and_then(|h| h.wamit.as_deref()),
        hydro.and_then(|h| h.veres.as_deref()),
        hydro.and_then(|h| h.nemoh.as_deref()),
        hydro.and_then(|h| h.capytaine.as_deref()),
    ];
    let wamit_run = match runs {
        [Some(base), None, None, None] => {
            let body = match hydro.and_then(|h| h.body) {
                Some(k) if (1.0..=100.0).contains(&k) && k.fract() == 0.0 => Some(k as usize),
                Some(k) => {
                    return Err(c.fail(
                        "hydrodynamics.body",
                        format!("expected a body number 1, 2, …, got {k}"),
                    ));
                }
                None => None,
            };
            Some(read_wamit(
                path,
                base,
                file.environment.as_ref(),
                body,
                hydro.and_then(|h| h.exported.clone()),
            )?)
        }
        [None, Some(re7), None, None] => {
            let speed = c.opt(
                "hydrodynamics.speed",
                hydro.and_then(|h| h.speed),
                Check::non_negative,
            )?;
            Some(read_veres(path, re7, speed, file.environment.as_ref())?)
        }
        [None, None, Some(folder), None] => {
            Some(read_nemoh(path, folder, file.environment.as_ref())?)
        }
        [None, None, None, Some(dataset)] => Some(read_capytaine(
            path,
            dataset,
            hydro.and_then(|h| h.rotation_centre),
            file.environment.as_ref(),
        )?),
        [None, None, None, None] => None,
        _ => {
            return Err(c.fail("hydrodynamics", "give one run: wamit, veres or nemoh"));
        }
    };
    Ok((
        wamit_run,
        runs.iter().flatten().next().copied().unwrap_or(""),
    ))
}

/// ρ and g: the file's, else the run's, else sea water and standard gravity.
fn environment(
    c: &Check,
    file: &VesselFile,
    run: Option<&HydrodynamicRun>,
) -> Result<Environment, InputError> {
    let default_env = Environment::default();
    let rho = match (file.environment.as_ref().and_then(|e| e.rho), &run) {
        (Some(r), _) => c.positive("environment.rho", r)?,
        (None, Some(w)) => w.rho,
        (None, None) => default_env.rho,
    };
    let g = match (file.environment.as_ref().and_then(|e| e.g), &run) {
        (Some(g), _) => c.positive("environment.g", g)?,
        (None, Some(w)) => w.g,
        (None, None) => default_env.g,
    };
    Ok(Environment { rho, g })
}

/// The mass (kg) and volume (m³) from what the file gives (`given`: mass
/// and volume, either maybe absent) and the run states: they must agree to
/// 0.1 % on a surface vessel, and an underwater vehicle needs both.
fn mass_and_volume(
    c: &Check,
    kind: Kind,
    (mass_in, volume_in): (Option<f64>, Option<f64>),
    run: Option<&HydrodynamicRun>,
    rho: f64,
    body: Option<f64>,
) -> Result<(f64, f64), InputError> {
    Ok(match (kind, mass_in, volume_in, run) {
        (_, None, None, Some(w)) => match (w.mass, w.volume) {
            (Some(m), Some(v)) => (m, v),
            _ if body.is_some() => {
                return Err(c.fail(
                    "particulars.mass",
                    "missing: body k of a multi-body run takes its mass, centres and inertia from the vessel file (the run's .out and .frc state the whole run's)",
                ));
            }
            _ => {
                return Err(c.fail(
                    "particulars.mass",
                    "missing: the hydrodynamic run states no mass (no .frc, or an .frc without a mass matrix, and no .out)",
                ));
            }
        },
        (_, Some(m), None, Some(w)) => (m, w.volume.unwrap_or(m / rho)),
        (_, None, Some(v), Some(w)) => (w.mass.unwrap_or(rho * v), v),
        (Kind::Surface, Some(m), Some(v), _) => {
            let from_volume = rho * v;
            if (m - from_volume).abs() > 1e-3 * from_volume {
                return Err(c.fail(
                    "particulars.mass",
                    format!("mass {m} kg and volume {v} m³ disagree by more than 0.1 % (ρ∇ = {from_volume:.1} kg); with a hull mesh, `hydro hull --equilibrium` finds where it floats"),
                ));
            }
            (m, v)
        }
        (Kind::Underwater, Some(m), Some(v), _) => (m, v),
        (Kind::Surface, Some(m), None, None) => (m, m / rho),
        (Kind::Surface, None, Some(v), None) => (rho * v, v),
        (Kind::Underwater, _, _, None) => {
            return Err(c.fail("particulars", "an underwater vehicle needs both its mass (or weight) and its volume (or buoyancy)"));
        }
        (Kind::Surface, None, None, None) => {
            return Err(c.fail(
                "particulars",
                "expected the displacement as volume, mass or block_coefficient",
            ));
        }
    })
}

/// The centre of gravity: `[gravity]` (z from CO, or kg above the keel with
/// the draught), else the run's.
fn centre_of_gravity(
    c: &Check,
    file: &VesselFile,
    draft: Option<f64>,
    run: Option<&HydrodynamicRun>,
) -> Result<Vector3<f64>, InputError> {
    let height = |field: &str, value: f64, from_keel: &str| {
        height_from_keel(c, draft, field, value, from_keel)
    };
    Ok(match (&file.gravity, run) {
        (Some(gs), _) => {
            let x = c.opt("gravity.x", gs.x, Check::finite)?.unwrap_or(0.0);
            let y = c.opt("gravity.y", gs.y, Check::finite)?.unwrap_or(0.0);
            let z = match (gs.z, gs.kg) {
                (Some(_), Some(_)) => {
                    return Err(c.fail(
                        "gravity",
                        "give either z (from CO, down) or kg (above the keel), not both",
                    ));
                }
                (Some(z), None) => c.finite("gravity.z", z)?,
                (None, Some(kg)) => height("gravity.kg", kg, "kg")?,
                (None, None) => {
                    return Err(c.fail(
                        "gravity",
                        "expected z (from CO, down) or kg (above the keel)",
                    ));
                }
            };
            Vector3::new(x, y, z)
        }
        (None, Some(w)) => w.cg.ok_or_else(|| {
            c.fail(
                "gravity",
                "missing section: the hydrodynamic run does not state the centre of gravity",
            )
        })?,
        (None, None) if file.lightship.is_some() => {
            return Err(c.fail(
                "gravity",
                "missing section: this file describes a loading condition ([lightship], items, tanks), which `hydro stability` and `hydro cross-curves` take; the other commands need the centre of gravity as [gravity]",
            ));
        }
        (None, None) => {
            return Err(c.fail(
                "gravity",
                "missing section: expected the centre of gravity (x, y and z or kg)",
            ));
        }
    })
}

/// The centre of buoyancy: `[buoyancy]` (z, kb with the draught, or
/// Morrish's estimate, noted), else the run's own (its .hst was built on
/// it), else the hull mesh's.
fn centre_of_buoyancy(
    c: &Check,
    file: &VesselFile,
    (draft, volume, waterplane): (
        Option<f64>,
        f64,
        Option<&crate::physics::hydrostatics::waterplane::Waterplane>,
    ),
    run: Option<&HydrodynamicRun>,
    hull: Option<&crate::physics::mesh::MeshHydrostatics>,
    notes: &mut Vec<String>,
) -> Result<Option<Vector3<f64>>, InputError> {
    let height = |field: &str, value: f64, from_keel: &str| {
        height_from_keel(c, draft, field, value, from_keel)
    };
    Ok(match (&file.buoyancy, run) {
        (Some(bs), _) => {
            let x = c.opt("buoyancy.x", bs.x, Check::finite)?.unwrap_or(0.0);
            let y = c.opt("buoyancy.y", bs.y, Check::finite)?.unwrap_or(0.0);
            let z =
                match (bs.z, bs.kb, bs.estimate) {
                    (Some(z), None, None) => c.finite("buoyancy.z", z)?,
                    (None, Some(kb), None) => height("buoyancy.kb", kb, "kb")?,
                    (None, None, Some(KbEstimate::Morrish)) => {
                        let t = draft.ok_or_else(|| {
                            c.fail(
                                "buoyancy.estimate",
                                "the Morrish estimate needs particulars.draft",
                            )
                        })?;
                        let area = waterplane.map(|w| w.area).ok_or_else(|| {
                            c.fail(
                                "buoyancy.estimate",
                                "the Morrish estimate needs the waterplane area",
                            )
                        })?;
                        notes.push("KB estimated by Morrish's formula (5T/2 − ∇/A_wp)/3".into());
                        t - morrish_kb(t, volume, area)
                    }
                    (None, None, None) => return Err(c.fail(
                        "buoyancy",
                        "expected z (from CO, down), kb (above the keel) or estimate = \"morrish\"",
                    )),
                    _ => return Err(c.fail("buoyancy", "give only one of z, kb and estimate")),
                };
            Some(Vector3::new(x, y, z))
        }
        // The run's own CB first (its .hst was built on it), else the mesh's.
        (None, Some(w)) => w.cb.or(hull.map(|h| h.centre_of_buoyancy)),
        (None, None) => hull.map(|h| h.centre_of_buoyancy),
    })
}

/// The suspended loads of `[[load]]`.
fn suspended_loads(c: &Check, file: &VesselFile) -> Result<Vec<SuspendedLoad>, InputError> {
    let mut loads = Vec::new();
    for (i, l) in file.load.iter().enumerate() {
        let f = |name: &str| format!("load[{i}].{name}");
        loads.push(SuspendedLoad {
            name: l.name.clone(),
            mass: c.positive(&f("mass"), l.mass)?,
            rope_length: c.positive(&f("rope_length"), l.rope_length)?,
            suspension_point: Vector3::new(
                c.finite(&f("x"), l.x)?,
                c.finite(&f("y"), l.y)?,
                c.finite(&f("z"), l.z)?,
            ),
        });
    }
    Ok(loads)
}

/// A height `value` above the keel (`field`, named `from_keel` in the
/// message) as BODY z from CO: T − h, which needs the draught.
fn height_from_keel(
    c: &Check,
    draft: Option<f64>,
    field: &str,
    value: f64,
    from_keel: &str,
) -> Result<f64, InputError> {
    let t = draft.ok_or_else(|| {
        c.fail(
            field,
            format!("{from_keel} needs particulars.draft to place it from CO"),
        )
    })?;
    Ok(t - c.finite(field, value)?)
}

/// What `[particulars]` gives, each field checked.
struct GivenParticulars {
    /// Lpp, beam and draught, when all three are given.
    particulars: Option<Particulars>,
    draft: Option<f64>,
    volume: Option<f64>,
    mass: Option<f64>,
    /// C_B L B T.
    block_volume: Option<f64>,
    weight: Option<f64>,
    buoyancy_force: Option<f64>,
}

impl GivenParticulars {
    /// The displaced volume as the particulars give it: directly, as
    /// C_B L B T, or as a buoyancy force ρ g ∇.
    fn volume_in(&self, rho: f64, g: f64) -> Option<f64> {
        self.volume
            .or(self.block_volume)
            .or(self.buoyancy_force.map(|b| b / (rho * g)))
    }

    /// The mass as the particulars give it: directly or as a weight m g.
    fn mass_in(&self, g: f64) -> Option<f64> {
        self.mass.or(self.weight.map(|w| w / g))
    }

    /// The field a warning on the displacement names.
    fn mass_field(&self) -> &'static str {
        if self.mass.is_some() {
            "particulars.mass"
        } else if self.weight.is_some() {
            "particulars.weight"
        } else {
            "particulars.volume"
        }
    }
}

fn given_particulars(c: &Check, file: &VesselFile) -> Result<GivenParticulars, InputError> {
    let p = file.particulars.as_ref();
    let length = c.opt("particulars.lpp", p.and_then(|p| p.lpp), Check::positive)?;
    let beam = c.opt("particulars.beam", p.and_then(|p| p.beam), Check::positive)?;
    let draft = c.opt(
        "particulars.draft",
        p.and_then(|p| p.draft),
        Check::positive,
    )?;
    let particulars = match (length, beam, draft) {
        (Some(length), Some(beam), Some(draft)) => Some(Particulars {
            length,
            beam,
            draft,
        }),
        _ => None,
    };
    let given_volume = c.opt(
        "particulars.volume",
        p.and_then(|p| p.volume),
        Check::positive,
    )?;
    let given_mass = c.opt("particulars.mass", p.and_then(|p| p.mass), Check::positive)?;
    let block = c.opt(
        "particulars.block_coefficient",
        p.and_then(|p| p.block_coefficient),
        Check::positive,
    )?;
    let weight = c.opt(
        "particulars.weight",
        p.and_then(|p| p.weight),
        Check::positive,
    )?;
    let buoyancy_force = c.opt(
        "particulars.buoyancy",
        p.and_then(|p| p.buoyancy),
        Check::positive,
    )?;
    if let Some(cb) = block
        && cb > 1.0
    {
        return Err(c.fail(
            "particulars.block_coefficient",
            format!("expected a number in (0, 1], got {cb}"),
        ));
    }
    let block_volume = match (block, particulars) {
        (Some(cb), Some(pp)) => Some(cb * pp.length * pp.beam * pp.draft),
        (Some(_), None) => {
            return Err(c.fail(
                "particulars.block_coefficient",
                "needs lpp, beam and draft to give the volume",
            ));
        }
        _ => None,
    };
    Ok(GivenParticulars {
        particulars,
        draft,
        volume: given_volume,
        mass: given_mass,
        block_volume,
        weight,
        buoyancy_force,
    })
}

/// The waterplane of `[waterplane]` or of the hull mesh (not both), its
/// centre of flotation within the hull's length.
fn given_waterplane(
    c: &Check,
    file: &VesselFile,
    hull: Option<&crate::physics::mesh::MeshHydrostatics>,
    particulars: Option<Particulars>,
) -> Result<Option<crate::physics::hydrostatics::waterplane::Waterplane>, InputError> {
    let waterplane = match (file.waterplane.as_ref(), hull) {
        (Some(_), Some(_)) => {
            return Err(c.fail(
                "waterplane",
                "give either a waterplane or a hull mesh, not both",
            ));
        }
        (Some(w), None) => Some(build_waterplane(c, w, particulars)?),
        (None, Some(h)) => Some(h.waterplane),
        (None, None) => None,
    };
    if let (Some(wp), Some(pp)) = (&waterplane, particulars)
        && wp.lcf.abs() > pp.length / 2.0
    {
        return Err(c.fail(
            "waterplane",
            format!(
                "the centre of flotation x = {:.3} m lies outside the hull length",
                wp.lcf
            ),
        ));
    }

    Ok(waterplane)
}

/// The waterplane behind a run's restoring matrix, when the file gives none
/// (reference §3); a submerged body's run has none (C33 = 0) to recover.
fn run_waterplane(
    c: &Check,
    run: Option<&HydrodynamicRun>,
    (rho_g, volume, weight): (f64, f64, f64),
    cg: &Vector3<f64>,
    cb: Option<Vector3<f64>>,
) -> Result<Option<crate::physics::hydrostatics::waterplane::Waterplane>, InputError> {
    let Some(w) = run.filter(|w| w.restoring[(2, 2)] > 0.0) else {
        return Ok(None);
    };
    Ok(Some(
        crate::physics::hydrostatics::restoring::waterplane_from_restoring_matrix(
            &w.restoring,
            rho_g,
            volume,
            weight,
            cg,
            &cb.or(w.cb).ok_or_else(|| {
                c.fail(
                    "buoyancy",
                    "missing section: the hydrodynamic run does not state the centre of buoyancy",
                )
            })?,
        ),
    ))
}

/// The vessel's kind and type as the physics names them.
fn kind_and_type(file: &VesselFile) -> (Kind, VesselType) {
    let kind = match file.kind {
        KindName::Surface => Kind::Surface,
        KindName::Underwater => Kind::Underwater,
    };
    let vessel_type = match file.vessel_type.unwrap_or(TypeName::Other) {
        TypeName::Tanker => VesselType::Tanker,
        TypeName::Offshore => VesselType::Offshore,
        TypeName::Semisub => VesselType::Semisub,
        TypeName::Other => VesselType::Other,
    };
    (kind, vessel_type)
}

/// The hull mesh of `[hull]` and its hydrostatics at rest (η = 0).
fn hull_at_rest(
    path: &Path,
    file: &VesselFile,
) -> Result<
    (
        Option<HullMesh>,
        Option<crate::physics::mesh::MeshHydrostatics>,
    ),
    InputError,
> {
    Ok(match &file.hull {
        Some(h) => {
            let (mesh_path, mesh, at_rest) = hull_hydrostatics(path, h)?;
            let hull_mesh = HullMesh {
                path: mesh_path,
                quadrature: h.quadrature,
                mesh,
            };
            (Some(hull_mesh), Some(at_rest))
        }
        None => (None, None),
    })
}
