//! `hydro export`: a vessel's hydrostatics and inertia as WAMIT files (`.hst`,
//! `.frc` alternative 2, and `.1` when it has A(ω)), with a vessel file that
//! reads them back, so a `hydro` condition feeds WAMIT, Capytaine or OrcaFlex.

use super::values::ReferencePoint;
use super::{Outcome, OutputArgs, emit_output, load, note_line, warn};
use anyhow::Context;
use clap::{Args, ValueEnum};
use hydro::input::file_access::{SizeLimit, read_bytes};
use hydro::input::vessel_file::{LoadedVessel, carried_sections};
use hydro::output::file_write::{Existing, write_all_or_none};
use hydro::output::results::export::ExportOutput;
use hydro::output::wamit_export::{ExportSource, Writer, wamit_export};
use hydro::physics::Matrix6;
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use hydro::physics::vessel::rigid_body_mass_or_estimate;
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
    /// (the vessel file's name is the base name). Files an earlier `hydro
    /// export` to this prefix wrote (its PREFIX.toml lists them) are
    /// replaced, all together once every one is complete; any other file of
    /// those names is refused unless --force; a file the vessel reads never
    #[arg(long, value_name = "PREFIX")]
    pub out: PathBuf,
    /// The point the files are about: `co`, `cg` (what WEC-Sim expects) or
    /// X,Y,Z in metres from CO, BODY axes (z down). The `.out` states it as
    /// WAMIT's body origin XBODY; the companion file reads the run back
    #[arg(long, default_value = "co", allow_hyphen_values = true, value_parser = super::values::reference_point)]
    pub about: ReferencePoint,
    /// Replace existing files of the export's names that an earlier export
    /// did not write
    #[arg(long)]
    pub force: bool,
    #[command(flatten)]
    pub output: OutputArgs,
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
    let mass_matrix = mass_matrix(&loaded);
    let prefix = output_prefix(&args.out, &loaded.path)?;
    prefix
        .file_name()
        .and_then(|s| s.to_str())
        .with_context(|| format!("--out {}: expected a file name prefix", args.out.display()))?;
    let mesh = hull_mesh(&loaded)?;
    let excitation = exported_excitation(&loaded)?;
    let earlier = earlier_export(&prefix);
    let left_by_earlier = left_by(&prefix, earlier.as_deref());
    let (carried, tank_meshes) = carried_sections(&loaded.path)?.unwrap_or_else(|| {
        note_line(
            "a vessel from standard input: its tanks, loads and ballast are not carried into the companion file",
        );
        (toml::Table::new(), Vec::new())
    });
    let about = reference_point(args.about, &loaded);
    let plan = wamit_export(
        &ExportSource {
            loaded: &loaded,
            restoring: &g,
            mass_matrix: mass_matrix.as_ref(),
            mesh: mesh.as_ref().map(|(b, e)| (b.as_slice(), e.as_str())),
            carried: &carried,
            tank_meshes: &tank_meshes,
            excitation: excitation.as_ref(),
            haskind: None,
            writer: Writer::Export,
            left_by_earlier: &left_by_earlier,
            depth: f64::INFINITY,
            about,
        },
        &prefix,
    );
    plan.notes.iter().for_each(|n| note_line(n));
    write_plan(&plan, (&prefix, &about), earlier.as_deref(), args.force)?;
    emit_output(&ExportOutput::new(&v.name, &plan), &args.output)?;
    Ok(Outcome::Done)
}

/// The files of an earlier run to `prefix` that are still there.
pub(super) fn left_by(prefix: &Path, earlier: Option<&[String]>) -> Vec<String> {
    earlier
        .map(|e| {
            e.iter()
                .filter(|name| prefix.with_file_name(name).exists())
                .cloned()
                .collect()
        })
        .unwrap_or_default()
}

/// Writes the plan's files, all or none: each checked as a target (never
/// a file this run reads), then any file of their names that an earlier
/// run to `prefix` did not write refused unless `force`.
pub(super) fn write_plan(
    plan: &hydro::output::wamit_export::ExportPlan,
    (prefix, about): (&Path, &hydro::physics::Vector3<f64>),
    earlier: Option<&[String]>,
    force: bool,
) -> anyhow::Result<()> {
    // Only the run log states the body origin: files about another point
    // without one would be read back as about CO.
    let logged = plan
        .files
        .iter()
        .any(|f| f.path.extension().is_some_and(|e| e == "out"));
    anyhow::ensure!(
        logged || *about == hydro::physics::Vector3::zeros(),
        "--about: only the run log (.out) states the point the files are about, and none is written (it needs A(ω), a mass matrix and a centre of buoyancy): export about CO (--about co); nothing written"
    );
    let set: Vec<(PathBuf, &[u8])> = plan
        .files
        .iter()
        .map(|f| (f.path.clone(), f.bytes.as_slice()))
        .collect();
    for (path, _) in &set {
        hydro::output::file_write::check_target(path, Existing::Replace).context("--out")?;
    }
    if !force {
        refuse_foreign_files(&set, prefix, earlier)?;
    }
    write_all_or_none(&set, Existing::Replace).context("--out")
}

/// The vessel's wave excitation, to write as the `.3`: none when its data
/// have none (said), an error when they name a file that cannot be read.
fn exported_excitation(
    loaded: &LoadedVessel,
) -> anyhow::Result<Option<hydro::physics::waves::Excitation>> {
    use hydro::input::hydrodynamic::ExcitationSource;
    match &loaded.excitation_source {
        None | Some(ExcitationSource::Missing(_) | ExcitationSource::Absent(_)) => {
            if loaded.dynamics.is_some() {
                note_line("the vessel's data hold no wave excitation: no .3 written");
            }
            Ok(None)
        }
        Some(ExcitationSource::NotRead(why)) => {
            note_line(&format!("no .3 written: {why}"));
            Ok(None)
        }
        Some(_) => Ok(Some(loaded.excitation()?)),
    }
}

/// The files an earlier export (or `hydro bem`) to `prefix` wrote, by name,
/// as its companion PREFIX.toml (recognised by its header,
/// [`Writer::header`]) lists them (`files` and `left`);
/// one written before the list was kept wrote the prefix's `.hst`, `.frc`,
/// `.1`, `.out`, `.toml`, mesh copy and tank meshes. `None`: no earlier
/// export there.
pub(super) fn earlier_export(prefix: &Path) -> Option<Vec<String>> {
    let companion = PathBuf::from(format!("{}.toml", prefix.display()));
    let text = std::fs::read_to_string(&companion).ok().filter(|text| {
        [Writer::Export, Writer::Bem]
            .iter()
            .any(|w| text.starts_with(&w.header()))
    })?;
    let table = toml::from_str::<toml::Table>(&text).ok();
    let exported = table
        .as_ref()
        .and_then(|t| t.get("hydrodynamics")?.get("exported"));
    let names = |key: &str| -> Option<Vec<String>> {
        let list = exported?.get(key)?.as_array()?;
        list.iter().map(|f| f.as_str().map(String::from)).collect()
    };
    if let Some(mut files) = names("files") {
        files.extend(names("left").unwrap_or_default());
        return Some(files);
    }
    let stem = prefix
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    let mut files: Vec<String> = ["hst", "frc", "1", "out", "toml", "gdf", "stl"]
        .iter()
        .map(|e| format!("{stem}.{e}"))
        .collect();
    if let Some(dir) = prefix.parent().and_then(|d| {
        std::fs::read_dir(if d.as_os_str().is_empty() {
            Path::new(".")
        } else {
            d
        })
        .ok()
    }) {
        files.extend(dir.filter_map(|e| {
            let name = e.ok()?.file_name().to_string_lossy().into_owned();
            let rest = name.strip_prefix(&format!("{stem}.tank"))?;
            (rest.ends_with(".gdf") || rest.ends_with(".stl")).then_some(name)
        }));
    }
    Some(files)
}

/// Refuses to replace a file of the export's names that an earlier export
/// to this prefix did not write (`earlier`, [`earlier_export`]) and whose
/// bytes differ from the new ones: the user's own `tanker.toml` is never
/// overwritten by `--out tanker`.
fn refuse_foreign_files(
    files: &[(PathBuf, &[u8])],
    prefix: &Path,
    earlier: Option<&[String]>,
) -> anyhow::Result<()> {
    for (path, bytes) in files {
        let Ok(existing) = std::fs::read(path) else {
            continue;
        };
        if existing != *bytes && is_foreign(path, earlier) {
            return Err(foreign_file(prefix, path, "nothing written"));
        }
    }
    Ok(())
}

/// Whether `path` exists and no earlier `hydro export` or `hydro bem` to
/// its prefix wrote it (the companion's list, `earlier`).
pub(super) fn is_foreign(path: &Path, earlier: Option<&[String]>) -> bool {
    let name = path
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    path.symlink_metadata().is_ok() && !earlier.is_some_and(|files| files.contains(&name))
}

/// The refusal of a file [`is_foreign`] finds, saying what was not done.
pub(super) fn foreign_file(prefix: &Path, path: &Path, not_done: &str) -> anyhow::Error {
    anyhow::anyhow!(
        "--out {}: {} exists and no earlier `hydro export` or `hydro bem` to this prefix wrote it: {not_done}; choose another --out, or give --force to replace it",
        prefix.display(),
        path.display()
    )
}

/// M_RB for the `.frc`: given, or estimated by vessel type (said), or none
/// (said: IMASS = 0).
pub(super) fn mass_matrix(loaded: &LoadedVessel) -> Option<Matrix6<f64>> {
    let (mass_matrix, estimated) =
        match rigid_body_mass_or_estimate(&loaded.vessel, loaded.rigid_body_mass) {
            Some((m, radii)) => (Some(m), radii),
            None => (None, None),
        };
    if let Some(r) = estimated {
        note_line(&format!(
            "no inertia given: the .frc's mass matrix uses radii of gyration estimated by vessel type (R44 = {:.2} m, R55 = {:.2} m, R66 = {:.2} m)",
            r[0], r[1], r[2]
        ));
    }
    if mass_matrix.is_none() {
        note_line(
            "no inertia given and none to estimate (no type, lpp and beam): the .frc has no mass matrix (IMASS = 0); give [inertia] to write it",
        );
    }
    mass_matrix
}

/// The hull mesh's bytes and its extension (lower case), to copy beside the
/// files.
pub(super) fn hull_mesh(loaded: &LoadedVessel) -> anyhow::Result<Option<(Vec<u8>, String)>> {
    Ok(match &loaded.hull {
        Some(hull) => {
            let ext = hull
                .path
                .extension()
                .and_then(|e| e.to_str())
                .unwrap_or("gdf")
                .to_ascii_lowercase();
            Some((read_bytes(&hull.path, SizeLimit::Mesh)?, ext))
        }
        None => None,
    })
}

/// The path and base name of the exported files: `--out` as given, or, when
/// it names a folder (or ends in a separator), the vessel file's stem in it.
pub(super) fn output_prefix(out: &Path, vessel: &Path) -> anyhow::Result<PathBuf> {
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

/// `--about` from CO, with a note when it is not CO and a warning when it
/// lies further from CO than ten times the vessel's size (a unit off?).
pub fn reference_point(
    about: ReferencePoint,
    loaded: &LoadedVessel,
) -> hydro::physics::Vector3<f64> {
    let v = &loaded.vessel;
    let point = about.position(&v.centre_of_gravity);
    if point == hydro::physics::Vector3::zeros() {
        return point;
    }
    note_line(&format!(
        "--about: the files are about ({:.4}, {:.4}, {:.4}) m from CO (BODY axes), the .out's body origin XBODY; the companion file reads them back to CO",
        point.x, point.y, point.z
    ));
    let size = v
        .particulars
        .map_or(0.0, |p| p.length.max(p.beam))
        .max(v.volume.cbrt());
    if point.norm() > 10.0 * size {
        warn(&format!(
            "--about: the point is {:.1} m from CO, over ten times the vessel's size ({size:.1} m): metres expected (a unit off?)",
            point.norm()
        ));
    }
    point
}
