//! `hydro export`: a vessel's hydrostatics and inertia as WAMIT files (`.hst`,
//! `.frc` alternative 2, and `.1` when it has A(ω)), with a vessel file that
//! reads them back, so a `hydro` condition feeds WAMIT, Capytaine or OrcaFlex.

use super::{Outcome, OutputArgs, emit_output, load, note_line};
use anyhow::Context;
use clap::{Args, ValueEnum};
use hydro::input::file_access::{SizeLimit, read_bytes};
use hydro::input::vessel_file::{LoadedVessel, carried_sections};
use hydro::output::file_write::{Existing, write_all_or_none};
use hydro::output::results::export::ExportOutput;
use hydro::output::wamit_export::{ExportSource, wamit_export};
use hydro::physics::Matrix6;
use hydro::physics::restoring::restoring_matrix;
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
    /// (the vessel file's name is the base name). Existing files of those
    /// names are replaced, all together once every one is complete; a file
    /// the vessel reads is never replaced (refused)
    #[arg(long, value_name = "PREFIX")]
    pub out: PathBuf,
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
    let (carried, tank_meshes) = carried_sections(&loaded.path)?.unwrap_or_else(|| {
        note_line(
            "a vessel from standard input: its tanks, loads and ballast are not carried into the companion file",
        );
        (toml::Table::new(), Vec::new())
    });
    let plan = wamit_export(
        &ExportSource {
            loaded: &loaded,
            restoring: &g,
            mass_matrix: mass_matrix.as_ref(),
            mesh: mesh.as_ref().map(|(b, e)| (b.as_slice(), e.as_str())),
            carried: &carried,
            tank_meshes: &tank_meshes,
        },
        &prefix,
    );
    plan.notes.iter().for_each(|n| note_line(n));
    let set: Vec<(PathBuf, &[u8])> = plan
        .files
        .iter()
        .map(|f| (f.path.clone(), f.bytes.as_slice()))
        .collect();
    write_all_or_none(&set, Existing::Replace).context("--out")?;
    emit_output(&ExportOutput::new(&v.name, &plan), &args.output)?;
    Ok(Outcome::Done)
}

/// M_RB for the `.frc`: given, or estimated by vessel type (said), or none
/// (said: IMASS = 0).
fn mass_matrix(loaded: &LoadedVessel) -> Option<Matrix6<f64>> {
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
fn hull_mesh(loaded: &LoadedVessel) -> anyhow::Result<Option<(Vec<u8>, String)>> {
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
