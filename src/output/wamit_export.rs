//! `hydro export --to wamit`: the files that hold a vessel's hydrostatics,
//! inertia and (when it has them) A(ω), B(ω) as WAMIT writes them (`.hst`,
//! `.frc` alternative 2, `.1`, the run log `.out`), the hull mesh copied
//! beside them, and a companion vessel file that reads them back. What is
//! written is decided here, from plain data; the files are written together
//! by [`crate::output::file_write::write_all_or_none`].
//!
//! The plan names every file by the prefix, so the command can write them all
//! or none; a vessel without added mass gets no `.1`:
//!
//! ```
//! use hydro::input::vessel_file::load_vessel;
//! use hydro::output::wamit_export::{ExportSource, Writer, wamit_export};
//! use hydro::physics::hydrostatics::restoring::restoring_matrix;
//! use std::path::Path;
//!
//! let loaded = load_vessel(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/vessels/box-barge.toml"))).unwrap();
//! let g = restoring_matrix(&loaded.vessel).unwrap();
//! let source = ExportSource { loaded: &loaded, restoring: &g, mass_matrix: None, mesh: None, carried: &toml::Table::new(), tank_meshes: &[], excitation: None, haskind: None, writer: Writer::Export, left_by_earlier: &[], depth: f64::INFINITY, about: nalgebra::Vector3::zeros() };
//! let plan = wamit_export(&source, Path::new("out/barge"));
//! assert!(plan.files.iter().all(|f| f.path.starts_with("out") && f.path.file_stem().unwrap() == "barge"));
//! assert!(plan.files.iter().any(|f| f.path.extension().unwrap() == "hst"));
//! assert!(!plan.files.iter().any(|f| f.path.extension().unwrap() == "1"));
//! ```

use crate::input::hydrodynamic::wamit::row_and_period_counts;
use crate::input::vessel_file::LoadedVessel;
use crate::input::vessel_file::schema::{ExportedCounts, QuadratureName};
use crate::output::wamit_files::{
    RunLog, added_mass_text, excitation_text, frc_text, hst_text, run_log_text,
};
use crate::physics::frames::matrix_about_point;
use crate::physics::motion::periods::{AddedMass, FrequencyTable};
use crate::physics::vessel::{Kind, VesselType};
use crate::physics::waves::Excitation;
use nalgebra::{Matrix6, Vector3};
use std::path::{Path, PathBuf};

/// What the export starts from besides the vessel.
pub struct ExportSource<'a> {
    pub loaded: &'a LoadedVessel,
    /// G about CO.
    pub restoring: &'a Matrix6<f64>,
    /// M_RB about CO, given or estimated; `None`: the `.frc` has IMASS = 0.
    pub mass_matrix: Option<&'a Matrix6<f64>>,
    /// The hull mesh's bytes and its extension (lower case), to copy.
    pub mesh: Option<(&'a [u8], &'a str)>,
    /// The vessel file's sections WAMIT's files cannot hold, copied as they are.
    pub carried: &'a toml::Table,
    /// Mesh tanks' files (tank index, bytes, extension), copied beside the
    /// companion file, which then names the copies.
    pub tank_meshes: &'a [(usize, Vec<u8>, String)],
    /// The wave excitation X(ω, β) (BODY axes about CO), written as the `.3`.
    pub excitation: Option<&'a crate::physics::waves::Excitation>,
    /// The same by Haskind's relation, written as the `.2` (a panel
    /// solver's run has it).
    pub haskind: Option<&'a crate::physics::waves::Excitation>,
    /// The command the companion file says wrote it ([`Writer`]).
    pub writer: Writer,
    /// Files an earlier export to this prefix wrote that stay beside this
    /// one's (listed as left, never read).
    pub left_by_earlier: &'a [String],
    /// The water depth the coefficients are for (m), `f64::INFINITY` for
    /// deep water, as the `.out` records it.
    pub depth: f64,
    /// The point the files are written about, from CO (BODY axes, m): the
    /// `.out`'s body origin XBODY, about which WAMIT's files hold their
    /// matrices, moments and centres (zero: CO). The companion file reads
    /// them back to CO.
    pub about: Vector3<f64>,
}

/// The data of the files, about the point they are written about: the
/// vessel's are about CO.
struct AboutPoint {
    origin: Vector3<f64>,
    restoring: Matrix6<f64>,
    mass_matrix: Option<Matrix6<f64>>,
    external_damping: Matrix6<f64>,
    external_stiffness: Matrix6<f64>,
    table: Option<FrequencyTable>,
    excitation: Option<Excitation>,
    haskind: Option<Excitation>,
    centre_of_gravity: Vector3<f64>,
    centre_of_buoyancy: Option<Vector3<f64>>,
}

impl AboutPoint {
    /// The source's data moved from CO to `source.about`: matrices by
    /// X_P = H(−r)ᵀ X_CO H(−r), moments by M_P = M_CO − r × F, centres
    /// from P (reference §3).
    fn new(source: &ExportSource, table: Option<&FrequencyTable>) -> AboutPoint {
        let r = source.about;
        let moved = |m: &Matrix6<f64>| matrix_about_point(m, &r);
        let v = &source.loaded.vessel;
        let dynamics = source.loaded.dynamics.as_ref();
        let zero = Matrix6::zeros();
        AboutPoint {
            origin: r,
            restoring: moved(source.restoring),
            mass_matrix: source.mass_matrix.map(moved),
            external_damping: moved(dynamics.map_or(&zero, |d| &d.external_damping)),
            external_stiffness: moved(dynamics.map_or(&zero, |d| &d.external_stiffness)),
            table: table.map(|t| FrequencyTable {
                omega: t.omega.clone(),
                added_mass: t.added_mass.iter().map(moved).collect(),
                damping: t.damping.iter().map(moved).collect(),
                infinite_frequency: t.infinite_frequency.as_ref().map(moved),
            }),
            excitation: source.excitation.map(|x| x.moments_about(&r)),
            haskind: source.haskind.map(|x| x.moments_about(&r)),
            centre_of_gravity: v.centre_of_gravity - r,
            centre_of_buoyancy: v.centre_of_buoyancy.map(|b| b - r),
        }
    }
}

/// Which command writes a WAMIT run: its companion file's first line
/// names it, so that the next run to the same prefix knows the files as
/// its own.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Writer {
    /// `hydro export --to wamit`: a vessel's data.
    Export,
    /// `hydro bem`: the panel solver's coefficients.
    Bem,
}

impl Writer {
    /// The command, as the companion's first line quotes it.
    pub fn command(self) -> &'static str {
        match self {
            Writer::Export => "hydro export --to wamit",
            Writer::Bem => "hydro bem",
        }
    }

    /// The companion file's first line, up to the file it was written from.
    pub fn header(self) -> String {
        format!("# Written by `{}`", self.command())
    }
}

/// One file of the export.
pub struct ExportedFile {
    pub path: PathBuf,
    pub bytes: Vec<u8>,
    /// What it holds, for the report.
    pub contents: &'static str,
}

/// The files of an export, and notes on what was left out and why.
pub struct ExportPlan {
    pub files: Vec<ExportedFile>,
    pub notes: Vec<String>,
}

/// The files exported under `prefix` (the path and base name `stem` of
/// every file), in the order they are reported.
pub fn wamit_export(source: &ExportSource, prefix: &Path) -> ExportPlan {
    let loaded = source.loaded;
    let v = &loaded.vessel;
    let stem = prefix
        .file_name()
        .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
    let stem = stem.as_str();
    let with = |ext: &str| PathBuf::from(format!("{}.{ext}", prefix.display()));
    let mut notes = vec![];
    let (table, constant) = match loaded.dynamics.as_ref().map(|d| &d.added_mass) {
        Some(AddedMass::Table(t)) => (Some(t), None),
        Some(AddedMass::Constant { added_mass, .. }) => {
            notes.push(
                "the added mass is constant, not a table over frequency: no .1 written; the companion file keeps it as [hydrodynamics.added_mass]".to_string(),
            );
            (None, Some(constant_about_cf(v, added_mass)))
        }
        None => (None, None),
    };
    let about = AboutPoint::new(source, table);
    let mut files = data_files(source, &about, &with);
    // The hull mesh is copied beside the files (a WAMIT run keeps its
    // geometry in a .gdf too) so that the companion file reads the same
    // waterplane, CB and restoring in time.
    let mesh_copy = source.mesh.map(|(_, ext)| with(ext));
    match run_log(source, &about, &with, mesh_copy.as_deref()) {
        Ok(Some(file)) => files.push(file),
        Ok(None) => {}
        Err(why) => notes.push(why),
    }
    let counts = |ext: &str| {
        files
            .iter()
            .find(|f| f.path.extension().is_some_and(|e| e == ext))
            .map(|f| row_and_period_counts(&String::from_utf8_lossy(&f.bytes)))
    };
    let mesh_copy_name = mesh_copy.as_deref().map(file_name_of);
    let mut written: Vec<String> = files.iter().map(|f| file_name_of(&f.path)).collect();
    written.extend(mesh_copy_name);
    written.extend(
        source
            .tank_meshes
            .iter()
            .map(|(k, _, ext)| file_name_of(&with(&format!("tank{k}.{ext}")))),
    );
    written.push(file_name_of(&with("toml")));
    let left: Vec<String> = source
        .left_by_earlier
        .iter()
        .filter(|f| !written.contains(f))
        .cloned()
        .collect();
    let exported = ExportedCounts {
        files: Some(written),
        left: (!left.is_empty()).then_some(left),
        periods_in_1: counts("1").map(|c| c.1),
        rows_in_1: counts("1").map(|c| c.0),
        rows_in_hst: counts("hst").map(|c| c.0),
        rows_in_3: counts("3").map(|c| c.0),
    };
    let mut companion = companion_vessel(
        loaded,
        source.writer,
        stem,
        source.mass_matrix.is_some(),
        table.is_some(),
        source.mesh.map(|(_, ext)| ext),
    );
    let (carried, tank_copies) = with_tank_copies(source, &with);
    companion += &exported_sections(&exported, constant, &carried);
    files.push(ExportedFile {
        path: with("toml"),
        bytes: companion.into_bytes(),
        contents: "vessel file reading the files above",
    });
    if let (Some(path), Some((bytes, _))) = (mesh_copy, source.mesh) {
        files.push(ExportedFile {
            path,
            bytes: bytes.to_vec(),
            contents: "hull mesh, copied",
        });
    }
    files.extend(tank_copies);
    ExportPlan { files, notes }
}

/// The files of WAMIT's own formats: `.hst`, `.frc`, and those the
/// vessel's data hold (`.1` from a frequency table, `.3` and `.2` from the
/// two excitations), about the point they are written about.
fn data_files(
    source: &ExportSource,
    about: &AboutPoint,
    with: &dyn Fn(&str) -> PathBuf,
) -> Vec<ExportedFile> {
    let v = &source.loaded.vessel;
    let env = v.environment;
    let text = |path: PathBuf, text: String, contents| ExportedFile {
        path,
        bytes: text.into_bytes(),
        contents,
    };
    let mut files = vec![
        text(
            with("hst"),
            hst_text(&about.restoring, env.rho, env.g),
            "restoring matrix G about the body origin, C/(ρ g L^k)",
        ),
        text(
            with("frc"),
            frc_text(
                &v.name,
                env.rho,
                &about.centre_of_gravity,
                about.mass_matrix.as_ref(),
                &about.external_damping,
                &about.external_stiffness,
            ),
            "alternative 2: ρ, CG, mass, external damping and stiffness",
        ),
    ];
    if let Some(t) = &about.table {
        files.push(text(
            with("1"),
            added_mass_text(t, env.rho),
            "added mass and damping A/ρ, B/(ρω) at each period",
        ));
    }
    if let Some(x) = &about.excitation {
        files.push(text(
            with("3"),
            excitation_text(x, env.rho, env.g),
            "wave excitation X/(ρ g A) at each period and heading (diffraction)",
        ));
    }
    if let Some(x) = &about.haskind {
        files.push(text(
            with("2"),
            excitation_text(x, env.rho, env.g),
            "wave excitation X/(ρ g A) at each period and heading (Haskind's relation)",
        ));
    }
    files
}

/// The carried sections with each mesh tank's file renamed to its copy
/// beside the companion file, and those copies.
fn with_tank_copies(
    source: &ExportSource,
    with: &dyn Fn(&str) -> PathBuf,
) -> (toml::Table, Vec<ExportedFile>) {
    let mut carried = source.carried.clone();
    let mut copies = Vec::new();
    for (k, bytes, ext) in source.tank_meshes {
        let path = with(&format!("tank{k}.{ext}"));
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        if let Some(tank) = carried
            .get_mut("tank")
            .and_then(|t| t.as_array_mut())
            .and_then(|t| t.get_mut(*k))
            .and_then(|t| t.as_table_mut())
        {
            tank.insert("mesh".into(), toml::Value::String(name));
        }
        copies.push(ExportedFile {
            path,
            bytes: bytes.clone(),
            contents: "tank mesh, copied",
        });
    }
    (carried, copies)
}

/// The run log of a radiation run: it needs the coefficients, the mass
/// matrix (the reader takes the `.frc`'s, as for a run of WAMIT's own) and
/// the centre of buoyancy; `Err` says why there is none, `Ok(None)`: no
/// coefficients to log.
fn run_log(
    source: &ExportSource,
    about: &AboutPoint,
    with: &dyn Fn(&str) -> PathBuf,
    mesh_copy: Option<&Path>,
) -> Result<Option<ExportedFile>, String> {
    let v = &source.loaded.vessel;
    let env = v.environment;
    match (&about.table, source.mass_matrix.is_some(), about.centre_of_buoyancy) {
        (Some(t), true, Some(cb)) => {
            let geometry = source
                .mesh
                .filter(|(_, ext)| *ext == "gdf")
                .and(mesh_copy)
                .map(file_name_of);
            Ok(Some(ExportedFile {
                path: with("out"),
                bytes: run_log_text(&RunLog {
                    title: &v.name,
                    geometry_file: geometry.as_deref(),
                    rho: env.rho,
                    g: env.g,
                    depth: source.depth,
                    volume: v.volume,
                    body_origin: about.origin,
                    centre_of_buoyancy: cb,
                    centre_of_gravity: about.centre_of_gravity,
                    restoring: &about.restoring,
                    table: t,
                    haskind: about.haskind.as_ref(),
                    diffraction: about.excitation.as_ref(),
                })
                .into_bytes(),
                contents: "run log: g, ∇, CB, CG, restoring and A, B per period (as WEC-Sim's BEMIO reads it)",
            }))
        }
        (Some(_), _, _) => Err(
            "no .out written: a WAMIT run log needs the mass matrix and the centre of buoyancy, which the vessel does not give".to_string(),
        ),
        (None, _, _) => Ok(None),
    }
}

/// TOML's basic string: quotes and backslashes escaped.
fn toml_string(s: &str) -> String {
    serde_json::to_string(s).expect("a string serialises")
}

/// The last component of a path, as text.
fn file_name_of(path: &Path) -> String {
    path.file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned())
}

/// Constant added mass (about CO) as the a33, a44, a55 about the CF that
/// the vessel file reads (the diagonal it was given as).
fn constant_about_cf(v: &crate::physics::vessel::Vessel, about_co: &Matrix6<f64>) -> [f64; 3] {
    let cf = v
        .waterplane
        .map(|w| nalgebra::Vector3::new(w.lcf, w.tcf, 0.0))
        .unwrap_or_else(nalgebra::Vector3::zeros);
    let about_cf = matrix_about_point(about_co, &cf);
    [about_cf[(2, 2)], about_cf[(3, 3)], about_cf[(4, 4)]]
}

/// The companion's tail: the counts of what was written, the constant added
/// mass, and the carried sections.
fn exported_sections(
    counts: &ExportedCounts,
    constant: Option<[f64; 3]>,
    carried: &toml::Table,
) -> String {
    let mut s = String::from(
        "\n[hydrodynamics.exported]   # what hydro wrote: these files are read and no other; a file with other counts is refused as cut short\n",
    );
    let list = |files: &[String]| -> String {
        let names: Vec<String> = files.iter().map(|f| toml_string(f)).collect();
        names.join(", ")
    };
    if let Some(files) = &counts.files {
        s += &format!("files = [{}]\n", list(files));
    }
    if let Some(left) = &counts.left {
        s += &format!(
            "left = [{}]   # an earlier export's, still beside these: not read\n",
            list(left)
        );
    }
    let mut count = |name: &str, v: Option<usize>| {
        if let Some(v) = v {
            s += &format!("{name} = {v}\n");
        }
    };
    count("periods_in_1", counts.periods_in_1);
    count("rows_in_1", counts.rows_in_1);
    count("rows_in_hst", counts.rows_in_hst);
    count("rows_in_3", counts.rows_in_3);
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
    loaded: &LoadedVessel,
    writer: Writer,
    stem: &str,
    has_mass_matrix: bool,
    has_added_mass: bool,
    mesh_extension: Option<&str>,
) -> String {
    let v = &loaded.vessel;
    let mut s = format!(
        "{} from {}: the restoring matrix\n\
         # ({stem}.hst), mass, CG and external matrices ({stem}.frc){} are read back\n\
         # from the files beside this one (those [hydrodynamics.exported] lists, no\n\
         # other); the volume and centre of buoyancy are here.\n",
        writer.header(),
        loaded.path.display(),
        if has_added_mass {
            format!(", added mass ({stem}.1)")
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
