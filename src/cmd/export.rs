//! `hydro export`: a vessel's hydrostatics and inertia as WAMIT files (`.hst`,
//! `.frc` alternative 2, and `.1` when it has A(ω)), with a vessel file that
//! reads them back, so a `hydro` condition feeds WAMIT, Capytaine or OrcaFlex.

use super::{Outcome, OutputArgs, emit, load, note_line};
use anyhow::Context;
use clap::{Args, ValueEnum};
use hydro::input::file_access::{SizeLimit, read_bytes};
use hydro::input::hydrodynamic::wamit::row_and_period_counts;
use hydro::input::vessel_file::schema::{ExportedCounts, QuadratureName};
use hydro::output::file_write::{Existing, write_all_or_none};
use hydro::output::wamit_files::{RunLog, added_mass_text, frc_text, hst_text, run_log_text};
use hydro::output::{Cell, Report, Table};
use hydro::physics::frames::matrix_about_point;
use hydro::physics::periods::AddedMass;
use hydro::physics::restoring::restoring_matrix;
use hydro::physics::vessel::{Kind, VesselType, estimated_radii_of_gyration, rigid_body_mass};
use nalgebra::Matrix6;
use serde_json::json;
use std::path::{Path, PathBuf};

#[derive(Clone, Copy, ValueEnum)]
pub enum Target {
    /// WAMIT: PREFIX.hst, PREFIX.frc (alternative 2), PREFIX.1 and PREFIX.toml
    Wamit,
}

#[derive(Args)]
pub struct ExportArgs {
    /// Vessel file (.toml or .json)
    pub vessel: PathBuf,
    /// File format to write
    #[arg(long, value_enum)]
    pub to: Target,
    /// Path and base name of the files to write (PREFIX.hst, …), or a folder
    /// (the vessel file's name is the base name). Existing files of those
    /// names are replaced, all together once every one is complete; a file
    /// the vessel reads is never replaced (refused)
    #[arg(long, value_name = "PREFIX")]
    pub out: PathBuf,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// TOML's basic string: quotes and backslashes escaped.
fn toml_string(s: &str) -> String {
    serde_json::to_string(s).expect("a string serialises")
}

pub fn run(args: ExportArgs) -> anyhow::Result<Outcome> {
    let Target::Wamit = args.to;
    let loaded = load(&args.vessel)?;
    let path = loaded.path.display().to_string();
    let v = &loaded.vessel;
    if !loaded.conditions.is_empty() {
        note_line(&format!(
            "{path} holds {} loading conditions; exporting the first listed (draught {} m)",
            loaded.conditions.len(),
            loaded
                .conditions
                .iter()
                .find(|c| c.index == 0)
                .map_or(0.0, |c| c.draft)
        ));
    }
    let g = restoring_matrix(v).with_context(|| path.clone())?;
    if !v.tanks.is_empty() || !v.loads.is_empty() {
        note_line(
            "the tanks' free surfaces and the suspended loads are not part of G: the .hst holds the intact restoring matrix, and the companion file keeps the tanks and loads (`hydro gm` on it gives their corrections)",
        );
    }
    let env = v.environment;
    let mass_matrix: Option<Matrix6<f64>> = loaded.rigid_body_mass.or_else(|| {
        let pp = v.particulars?;
        let r = estimated_radii_of_gyration(v.vessel_type, pp.length, pp.beam)?;
        note_line(&format!(
            "no inertia given: the .frc's mass matrix uses radii of gyration estimated by vessel type (R44 = {:.2} m, R55 = {:.2} m, R66 = {:.2} m)",
            r[0], r[1], r[2]
        ));
        let m = v.mass;
        Some(rigid_body_mass(
            m,
            &v.centre_of_gravity,
            [m * r[0] * r[0], m * r[1] * r[1], m * r[2] * r[2]],
        ))
    });
    if mass_matrix.is_none() {
        note_line(
            "no inertia given and none to estimate (no type, lpp and beam): the .frc has no mass matrix (IMASS = 0); give [inertia] to write it",
        );
    }
    let dynamics = loaded.dynamics.as_ref();
    let zero = Matrix6::zeros();
    let (table, constant) = match dynamics.map(|d| &d.added_mass) {
        Some(AddedMass::Table(t)) => (Some(t), None),
        Some(AddedMass::Constant { added_mass, .. }) => {
            note_line(
                "the added mass is constant, not a table over frequency: no .1 written; the companion file keeps it as [hydrodynamics.added_mass]",
            );
            (None, Some(constant_about_cf(v, added_mass)))
        }
        None => (None, None),
    };
    let prefix = output_prefix(&args.out, &loaded.path)?;
    let stem = prefix
        .file_name()
        .and_then(|s| s.to_str())
        .with_context(|| format!("--out {}: expected a file name prefix", args.out.display()))?
        .to_string();
    let stem = stem.as_str();
    let with = |ext: &str| PathBuf::from(format!("{}.{ext}", prefix.display()));
    let mut files: Vec<(PathBuf, String, &str)> = vec![
        (
            with("hst"),
            hst_text(&g, env.rho, env.g),
            "restoring matrix G about CO, C/(ρ g L^k)",
        ),
        (
            with("frc"),
            frc_text(
                &v.name,
                env.rho,
                &v.centre_of_gravity,
                mass_matrix.as_ref(),
                dynamics.map_or(&zero, |d| &d.external_damping),
                dynamics.map_or(&zero, |d| &d.external_stiffness),
            ),
            "alternative 2: ρ, CG, mass, external damping and stiffness",
        ),
    ];
    if let Some(t) = table {
        files.push((
            with("1"),
            added_mass_text(t, env.rho),
            "added mass and damping A/ρ, B/(ρω) at each period",
        ));
    }
    // The hull mesh, if the vessel has one, is copied beside the files (a
    // WAMIT run keeps its geometry in a .gdf too) so that the companion file
    // reads the same waterplane, CB and restoring in time.
    let mesh_copy = match &loaded.hull {
        Some(hull) => {
            let ext = hull
                .path
                .extension()
                .and_then(|e| e.to_str())
                .unwrap_or("gdf")
                .to_ascii_lowercase();
            let bytes = read_bytes(&hull.path, SizeLimit::Mesh)?;
            Some((with(&ext), ext, bytes))
        }
        None => None,
    };
    // The run log of a radiation run: it needs the coefficients, the mass
    // matrix (the reader takes the .frc's, as for a run of WAMIT's own) and
    // the centre of buoyancy.
    match (table, mass_matrix.is_some(), v.centre_of_buoyancy) {
        (Some(t), true, Some(cb)) => {
            let geometry = mesh_copy
                .as_ref()
                .filter(|(_, ext, _)| ext == "gdf")
                .map(|(target, _, _)| file_name_of(target));
            files.push((
                with("out"),
                run_log_text(&RunLog {
                    title: &v.name,
                    geometry_file: geometry.as_deref(),
                    rho: env.rho,
                    g: env.g,
                    volume: v.volume,
                    centre_of_buoyancy: cb,
                    centre_of_gravity: v.centre_of_gravity,
                    restoring: &g,
                    table: t,
                }),
                "run log: g, ∇, CB, CG, restoring and A, B per period (as WEC-Sim's BEMIO reads it)",
            ));
        }
        (Some(_), _, _) => note_line(
            "no .out written: a WAMIT run log needs the mass matrix and the centre of buoyancy, which the vessel does not give",
        ),
        (None, _, _) => {}
    }
    let counts = |ext: &str| {
        files
            .iter()
            .find(|(f, _, _)| f.extension().is_some_and(|e| e == ext))
            .map(|(_, text, _)| row_and_period_counts(text))
    };
    let exported = ExportedCounts {
        periods_in_1: counts("1").map(|c| c.1),
        rows_in_1: counts("1").map(|c| c.0),
        rows_in_hst: counts("hst").map(|c| c.0),
    };
    let carried = carried_sections(&loaded.path)?;
    let mut companion = companion_vessel(
        &loaded,
        stem,
        mass_matrix.is_some(),
        table.is_some(),
        mesh_copy.as_ref().map(|(_, ext, _)| ext.as_str()),
    );
    companion += &exported_sections(&exported, constant, &carried);
    files.push((
        with("toml"),
        companion,
        "vessel file reading the files above",
    ));
    let mut report = Table::new(
        format!(
            "{} — exported for WAMIT (BODY → WAMIT axes, ULEN = 1)",
            v.name
        ),
        &["file", "contents"],
    );
    let mut set: Vec<(PathBuf, &[u8])> = files
        .iter()
        .map(|(f, text, _)| (f.clone(), text.as_bytes()))
        .collect();
    if let Some((target, _, bytes)) = &mesh_copy {
        set.push((target.clone(), bytes));
    }
    write_all_or_none(&set, Existing::Replace).context("--out")?;
    let mut listed: Vec<(String, &str)> = files
        .iter()
        .map(|(f, _, c)| (f.display().to_string(), *c))
        .collect();
    if let Some((target, _, _)) = &mesh_copy {
        listed.push((target.display().to_string(), "hull mesh, copied"));
    }
    for (file, contents) in &listed {
        report.push(vec![Cell::from(file.as_str()), Cell::from(*contents)]);
    }
    let json = json!({
        "vessel": v.name,
        "format": "wamit",
        "files": listed.iter().map(|(f, c)| json!({"file": f, "contents": c})).collect::<Vec<_>>(),
    });
    emit(&Report::new(vec![report], json), &args.output)?;
    Ok(Outcome::Done)
}

/// The last component of a path, as text.
fn file_name_of(path: &Path) -> String {
    path.file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned())
}

/// The path and base name of the exported files: `--out` as given, or, when
/// it names a folder (or ends in a separator), the vessel file's stem in it.
fn output_prefix(out: &Path, vessel: &Path) -> anyhow::Result<PathBuf> {
    let names_folder = out.is_dir() || out.as_os_str().to_string_lossy().ends_with(['/', '\\']);
    if !names_folder {
        return Ok(out.to_path_buf());
    }
    let stem = vessel
        .file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| !s.starts_with('<'))
        .unwrap_or("vessel");
    Ok(out.join(stem))
}

/// Constant added mass (about CO) as the a33, a44, a55 about the CF that
/// the vessel file reads (the diagonal it was given as).
fn constant_about_cf(v: &hydro::physics::vessel::Vessel, about_co: &Matrix6<f64>) -> [f64; 3] {
    let cf = v
        .waterplane
        .map(|w| nalgebra::Vector3::new(w.lcf, w.tcf, 0.0))
        .unwrap_or_else(nalgebra::Vector3::zeros);
    let about_cf = matrix_about_point(about_co, &cf);
    [about_cf[(2, 2)], about_cf[(3, 3)], about_cf[(4, 4)]]
}

/// The sections of the vessel file that WAMIT's files cannot hold, copied
/// as they are: tanks (their free surfaces), suspended loads, the ballast
/// system, given metacentric heights. Empty for standard input (nothing to
/// read again; said in a note).
fn carried_sections(path: &Path) -> anyhow::Result<toml::Table> {
    const CARRIED: [&str; 4] = ["tank", "load", "ballast", "metacentric"];
    let is_json = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    if path.to_string_lossy().starts_with("<stdin>") {
        note_line(
            "a vessel from standard input: its tanks, loads and ballast are not carried into the companion file",
        );
        return Ok(toml::Table::new());
    }
    let text = hydro::input::read_document_text(path)?;
    let whole: toml::Table = if is_json {
        let value: serde_json::Value = serde_json::from_str(&text)
            .with_context(|| format!("{}: reading it again", path.display()))?;
        toml::Table::try_from(value).with_context(|| format!("{}: as TOML", path.display()))?
    } else {
        text.parse::<toml::Table>()
            .with_context(|| format!("{}: reading it again", path.display()))?
    };
    Ok(whole
        .into_iter()
        .filter(|(k, _)| CARRIED.contains(&k.as_str()))
        .collect())
}

/// The companion's tail: the counts of what was written, the constant added
/// mass, and the carried sections.
fn exported_sections(
    counts: &ExportedCounts,
    constant: Option<[f64; 3]>,
    carried: &toml::Table,
) -> String {
    let mut s = String::from(
        "\n[hydrodynamics.exported]   # what hydro export wrote: a file with other counts is refused as cut short\n",
    );
    let mut count = |name: &str, v: Option<usize>| {
        if let Some(v) = v {
            s += &format!("{name} = {v}\n");
        }
    };
    count("periods_in_1", counts.periods_in_1);
    count("rows_in_1", counts.rows_in_1);
    count("rows_in_hst", counts.rows_in_hst);
    if let Some([a33, a44, a55]) = constant {
        s += &format!(
            "\n[hydrodynamics.added_mass]   # constant, about the CF (kg, kg·m²)\na33 = {a33:?}\na44 = {a44:?}\na55 = {a55:?}\n"
        );
    }
    if !carried.is_empty() {
        s += "\n# Copied from the vessel file as it was: what WAMIT's files cannot hold.\n";
        s += &toml::to_string(carried).expect("a TOML table serialises");
    }
    s
}

/// A vessel file that reads the exported run back: what WAMIT's files do not
/// hold (the displaced volume, the centre of buoyancy, the main dimensions).
fn companion_vessel(
    loaded: &hydro::input::vessel_file::LoadedVessel,
    stem: &str,
    has_mass_matrix: bool,
    has_added_mass: bool,
    mesh_extension: Option<&str>,
) -> String {
    let v = &loaded.vessel;
    let mut s = format!(
        "# Written by `hydro export --to wamit` from {}: the restoring matrix\n\
         # ({stem}.hst), mass, CG and external matrices ({stem}.frc){} are read back\n\
         # from the files beside this one; the volume and centre of buoyancy are here.\n",
        loaded.path.display(),
        if has_added_mass {
            format!(" and added mass ({stem}.1)")
        } else {
            String::new()
        },
    );
    s += &format!("name = {}\n", toml_string(&v.name));
    s += &format!(
        "kind = \"{}\"\n",
        match v.kind {
            Kind::Surface => "surface",
            Kind::Underwater => "underwater",
        }
    );
    let vessel_type = match v.vessel_type {
        VesselType::Tanker => Some("tanker"),
        VesselType::Offshore => Some("offshore"),
        VesselType::Semisub => Some("semisub"),
        VesselType::Other => None,
    };
    if let Some(t) = vessel_type {
        s += &format!("type = \"{t}\"\n");
    }
    let env = v.environment;
    s += &format!("\n[environment]\nrho = {:?}\ng = {:?}\n", env.rho, env.g);
    s += &format!(
        "\n[particulars]\nmass = {:?}\nvolume = {:?}\n",
        v.mass, v.volume
    );
    if let Some(p) = v.particulars {
        s += &format!(
            "lpp = {:?}\nbeam = {:?}\ndraft = {:?}\n",
            p.length, p.beam, p.draft
        );
    }
    if !has_mass_matrix {
        let cg = v.centre_of_gravity;
        s += &format!(
            "\n[gravity]\nx = {:?}\ny = {:?}\nz = {:?}\n",
            cg.x, cg.y, cg.z
        );
    }
    if let Some(cb) = v.centre_of_buoyancy {
        s += &format!(
            "\n[buoyancy]   # m from CO, BODY axes (z down)\nx = {:?}\ny = {:?}\nz = {:?}\n",
            cb.x, cb.y, cb.z
        );
    }
    if let (Some(ext), Some(hull)) = (mesh_extension, &loaded.hull) {
        s += &format!(
            "\n[hull]\nmesh = {}\n",
            toml_string(&format!("{stem}.{ext}"))
        );
        if let Some(q) = hull.quadrature {
            s += &format!(
                "quadrature = \"{}\"\n",
                match q {
                    QuadratureName::Exact => "exact",
                    QuadratureName::Wamit => "wamit",
                }
            );
        }
    }
    s += &format!("\n[hydrodynamics]\nwamit = {}\n", toml_string(stem));
    s
}
