//! `hydro bem`: the panel solver on a hull mesh (physics::bem), written as a
//! complete WAMIT run and a vessel file that reads it, as `hydro export`
//! writes one (`.1` with the ω = 0 and ω = ∞ rows, `.3`, `.2`, `.hst`,
//! `.frc`, `.out`, PREFIX.toml and the mesh copied).

use super::export::{
    earlier_export, foreign_file, is_foreign, left_by, mass_matrix, output_prefix, write_plan,
};
use super::values::{Range, ReferencePoint};
use super::{Outcome, OutputArgs, emit_output, load, load_document, note_line, notify, warn};
use anyhow::Context;
use clap::{Args, ValueEnum};
use hydro::input::vessel_file::{GivenBody, LoadedVessel, bare_mesh_vessel, carried_sections};
use hydro::output::results::bem::{BemOutput, BemRunRow};
use hydro::output::results::hull::mesh_check;
use hydro::output::wamit_export::{ExportSource, Writer, wamit_export};
use hydro::physics::bem::plan::{
    DEEP_WATER_KH, PANELS_A_WAVELENGTH, coarse_over_bed, default_frequencies, extent,
    finite_depth_frequencies, mean_diameter, run_body, run_memory, run_seconds,
    unresolved_frequencies,
};
use hydro::physics::bem::rankine::Panel;
use hydro::physics::bem::run::{RunRequest, RunResult, solve_run};
use hydro::physics::bem::symmetry::Symmetry;
use hydro::physics::bem::wetted::{WettedHull, wetted_panels};
use hydro::physics::hydrostatics::restoring::restoring_matrix;
use hydro::physics::motion::added_mass::{AddedMass, FrequencyTable};
use hydro::physics::vessel::Dynamics;
use hydro::physics::waves::Excitation;
use hydro::physics::{Matrix6, Vector3, WorkBound};
use std::f64::consts::PI;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

/// The most frequencies a run solves.
pub const BEM_FREQUENCIES: WorkBound = WorkBound {
    most: 200,
    each: "a radiation–diffraction solve",
};

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum LidChoice {
    /// A lid on the waterplane inside the hull (the irregular frequencies removed)
    Auto,
    /// No lid: the irregular frequencies stay (spikes in A, B and X)
    None,
}

#[derive(Args)]
pub struct BemArgs {
    /// A mesh file (.gdf, .stl or NEMOH's .dat; x forward, y to port, z up,
    /// origin on the still waterline, at the floating position) or a vessel
    /// file with a [hull] mesh, whose mass, CG, inertia, ρ and g are used
    pub input: PathBuf,
    /// Path and base name of the files to write (PREFIX.1, PREFIX.toml, …),
    /// or a folder (the input's name is the base name); the files an
    /// earlier `hydro bem` or `hydro export` to it wrote are replaced, any
    /// other is refused unless --force
    #[arg(long, value_name = "PREFIX")]
    pub out: PathBuf,
    /// Wave frequencies ω (rad/s): START:STEP:END or W1,W2,… [default: 20
    /// from kL = 0.05 to the mesh's resolution or kL = 20, L the largest
    /// waterline extent]
    #[arg(long, value_parser = super::values::frequencies(BEM_FREQUENCIES), conflicts_with = "periods")]
    pub omegas: Option<Range>,
    /// Wave periods (s) instead of --omegas: START:STEP:END or T1,T2,…
    #[arg(long, value_parser = super::values::periods_as_frequencies(BEM_FREQUENCIES))]
    pub periods: Option<Range>,
    /// Wave headings β in degrees (hydro's: 180 head seas, 90 from port
    /// towards starboard), W1,W2,… [default: 0,45,…,315]
    #[arg(long, value_delimiter = ',', value_parser = super::values::heading, allow_hyphen_values = true)]
    pub headings: Option<Vec<f64>>,
    /// Water depth: `inf`, or metres below the calm surface (a frequency
    /// with ω²h/g ≥ 8 is solved as deep water)
    #[arg(long, default_value = "inf", value_parser = depth)]
    pub depth: f64,
    /// The interior lid that removes the irregular frequencies
    #[arg(long, value_enum, default_value_t = LidChoice::Auto)]
    pub lid: LidChoice,
    /// Planes of symmetry to solve by: `auto` (those the mesh has), `none`,
    /// `xz` (y → −y), `yz` (x → −x) or `xz,yz`; a plane the mesh does not
    /// have is refused, naming a panel without its mirror
    #[arg(long, default_value = "auto", value_parser = symmetry)]
    pub symmetry: SymmetryChoice,
    /// The point the written files are about: `co`, `cg` (what WEC-Sim
    /// expects) or X,Y,Z in metres from CO, BODY axes (z down). The `.out`
    /// states it as WAMIT's body origin XBODY; PREFIX.toml reads the run back
    #[arg(long, default_value = "co", allow_hyphen_values = true, value_parser = super::values::reference_point)]
    pub about: ReferencePoint,
    /// A bare mesh's mass: kg, or tonnes with `t` (6000t) [default: ρ∇,
    /// floating freely]
    #[arg(long, value_parser = super::mass_value)]
    pub mass: Option<f64>,
    /// A bare mesh's centre of gravity X,Y,Z in metres from CO, BODY axes
    /// (z down) [default: the centre of buoyancy]
    #[arg(long, allow_hyphen_values = true, value_parser = super::values::point)]
    pub cg: Option<Vector3<f64>>,
    /// A bare mesh's radii of gyration R44,R55,R66 about the CG, metres
    /// [default: 0.35 B, 0.25 L, 0.25 L]
    #[arg(long, value_parser = radii)]
    pub radii: Option<[f64; 3]>,
    /// Water density, kg/m³ (a bare mesh) [default: 1025]
    #[arg(long, value_parser = super::values::water_density)]
    pub rho: Option<f64>,
    /// Gravity, m/s² (a bare mesh) [default: 9.81]
    #[arg(long, value_parser = super::values::gravity)]
    pub g: Option<f64>,
    /// The memory a run may take, GB [default: what the machine has free]
    #[arg(long, value_name = "GB", value_parser = super::values::positive)]
    pub max_memory: Option<f64>,
    /// Replace existing files of the run's names that an earlier run did not write
    #[arg(long)]
    pub force: bool,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// `--depth`: `inf` or a depth in metres.
fn depth(text: &str) -> Result<f64, String> {
    match text.trim() {
        "inf" | "infinite" => Ok(f64::INFINITY),
        t => super::values::positive(t).map_err(|_| {
            format!(
                "expected `inf` or a depth in metres above 0, got '{}'",
                super::cut(t)
            )
        }),
    }
}

/// `--symmetry`: `auto` (None: the mesh's own) or the planes.
#[derive(Clone, Copy)]
pub struct SymmetryChoice(Option<Symmetry>);

fn symmetry(text: &str) -> Result<SymmetryChoice, String> {
    let mut planes = Symmetry::NONE;
    match text.trim() {
        "auto" => return Ok(SymmetryChoice(None)),
        "none" => {}
        t => {
            for plane in t.split(',') {
                match plane.trim() {
                    "xz" => planes.xz = true,
                    "yz" => planes.yz = true,
                    _ => {
                        return Err(format!(
                            "expected auto, none, xz, yz or xz,yz, got '{}'",
                            super::cut(t)
                        ));
                    }
                }
            }
        }
    }
    Ok(SymmetryChoice(Some(planes)))
}

/// `--radii R44,R55,R66`, each positive.
fn radii(text: &str) -> Result<[f64; 3], String> {
    let v = super::values::numbers(text, 3, "R44,R55,R66 in metres")?;
    if v.iter().any(|r| !(*r > 0.0 && *r < 1e5)) {
        return Err(format!(
            "expected three radii above 0 m, got '{}'",
            super::cut(text)
        ));
    }
    Ok([v[0], v[1], v[2]])
}

pub fn run(args: BemArgs) -> anyhow::Result<Outcome> {
    anyhow::ensure!(
        args.input != Path::new("-"),
        "-: a mesh cannot be read from standard input (give the mesh or vessel file)"
    );
    let mut loaded = source_vessel(&args)?;
    let hull = loaded.hull.as_ref().with_context(|| {
        format!(
            "{}: hull: missing section: `hydro bem` needs the hull's mesh ([hull] mesh = \"….gdf\")",
            args.input.display()
        )
    })?;
    let mesh_name = hull.path.display().to_string();
    notify(&mesh_check(&mesh_name, &hull.mesh.check()).map_err(anyhow::Error::msg)?);
    let wetted = wetted_panels(&hull.mesh).with_context(|| mesh_name.clone())?;
    report_wetted(&mesh_name, &wetted);
    let hull = &wetted.panels;
    let about = super::export::reference_point(args.about, &loaded);
    let env = loaded.vessel.environment;
    let omegas = frequencies(&args, hull, env.g);
    warn_unresolved(hull, &omegas, env.g, args.depth);
    let finite = check_depth(args.depth, hull, &omegas, env.g)?;
    let mut headings = args
        .headings
        .clone()
        .unwrap_or_else(|| (0..8).map(|k| k as f64 * PI / 4.0).collect());
    headings.sort_by(f64::total_cmp);
    headings.dedup();
    let body = run_body(hull, args.lid == LidChoice::Auto, args.symmetry.0)
        .with_context(|| format!("--symmetry: {mesh_name}"))?;
    let order = body.symmetry.order();
    if order > 1 {
        note_line(&format!(
            "symmetric about {}: {order} independent systems of {} panels (--symmetry)",
            plane_names(body.symmetry),
            body.len()
        ));
    }
    check_memory(body.whole_len(), order, args.max_memory)?;
    check_out(&args)?;
    let threads = rayon::current_num_threads();
    let estimate = run_seconds(&body, omegas.len(), finite, threads);
    if estimate > 2.0 {
        note_line(&format!(
            "{} panels × {} frequencies: about {estimate:.0} s on {threads} threads",
            body.whole_len(),
            omegas.len(),
        ));
    }
    let request = RunRequest {
        body: &body,
        reference: Vector3::zeros(),
        rho: env.rho,
        g: env.g,
        omegas: &omegas,
        headings: &headings,
        depth: args.depth,
    };
    let result = solve_with_progress(&request)?;
    let table = result.frequency_table();
    let (excitation, haskind) = result.excitations(&headings)?;
    let run = BemRunRow {
        hull_panels: hull.len(),
        lid_panels: result.lid_panels,
        frequencies: omegas.len(),
        omega_min_rad_s: omegas[0],
        omega_max_rad_s: omegas[omegas.len() - 1],
        headings: headings.len(),
        symmetry: body.symmetry.name().into(),
        depth_m: args.depth.is_finite().then_some(args.depth),
        haskind_difference: (result.haskind_difference(extent(hull)) * 1e6).round() / 1e6,
        far_field_difference: (result.far_field_difference() * 1e6).round() / 1e6,
    };
    set_dynamics(&mut loaded, table)?;
    write_run(&args, &loaded, (&excitation, &haskind), about, run)
}

/// In finite depth, the frequencies solved with the bed (refused below
/// Kh = 0.005), a warning for panels too coarse for the gap over the bed,
/// and a note on what was solved how; `None` in deep water.
fn check_depth(
    depth: f64,
    hull: &[Panel],
    omegas: &[f64],
    g: f64,
) -> anyhow::Result<Option<usize>> {
    if !depth.is_finite() {
        return Ok(None);
    }
    let finite = finite_depth_frequencies(hull, omegas, depth, g)
        .with_context(|| format!("--depth {depth}"))?;
    if let Some((count, wide, gap)) = coarse_over_bed(hull, depth) {
        warn(&format!(
            "--depth {depth}: {count} panels up to {wide:.3} m across lie {gap:.3} m above the bed: the flow in a gap under half a panel wide is not resolved; refine the mesh there (panels no wider than twice the clearance)"
        ));
    }
    note_line(&format!(
        "--depth {depth} m: {finite} of {} frequencies solved in finite depth, the rest (ω²h/g ≥ {DEEP_WATER_KH}) as deep water; no ω = 0 row (A₃₃ grows without bound as ω → 0 in finite depth)",
        omegas.len()
    ));
    Ok(Some(finite))
}

/// The vessel the run is for: the vessel file's, or for a bare mesh the
/// one assumed from its hydrostatics (mass ρ∇, CG at the centre of
/// buoyancy, radii by the offshore estimate), said.
fn source_vessel(args: &BemArgs) -> anyhow::Result<LoadedVessel> {
    if super::loading::is_vessel_file(&args.input) {
        for (given, name) in [
            (args.mass.is_some(), "--mass"),
            (args.cg.is_some(), "--cg"),
            (args.radii.is_some(), "--radii"),
            (args.rho.is_some(), "--rho"),
            (args.g.is_some(), "--g"),
        ] {
            anyhow::ensure!(
                !given,
                "{name}: the vessel file {} gives it; {name} is for a bare mesh",
                args.input.display()
            );
        }
        let loaded = load(&args.input)?;
        if loaded.dynamics.is_some() {
            note_line(&format!(
                "{}: its hydrodynamic data are replaced by the panel solver's in the files written",
                args.input.display()
            ));
        }
        return Ok(loaded);
    }
    let given = GivenBody {
        mass: args.mass,
        centre_of_gravity: args.cg,
        radii: args.radii,
        rho: args.rho.unwrap_or(1025.0),
        g: args.g.unwrap_or(9.81),
    };
    let vessel = bare_mesh_vessel(&args.input, &given)?;
    if !vessel.assumed.is_empty() {
        note_line(&format!(
            "{}: a bare mesh: assumed {}",
            args.input.display(),
            vessel.assumed.join("; ")
        ));
    }
    load_document(&args.input, &vessel.text)
}

/// Notes on what the wetted surface took from the mesh.
fn report_wetted(name: &str, wetted: &WettedHull) {
    if wetted.turned_over {
        note_line(&format!(
            "{name}: the mesh's normals pointed into the body: turned over"
        ));
    }
    if wetted.slivers > 0 {
        note_line(&format!(
            "{name}: {} slivers of no area where the waterline cuts the panels: dropped",
            wetted.slivers
        ));
    }
}

/// The run's frequencies: given, or the default range (said).
fn frequencies(args: &BemArgs, hull: &[Panel], g: f64) -> Vec<f64> {
    match args.omegas.as_ref().or(args.periods.as_ref()) {
        Some(Range(w)) => w.clone(),
        None => {
            let w = default_frequencies(hull, g, args.depth);
            let (first, last) = (w[0], w[w.len() - 1]);
            let length = extent(hull);
            note_line(&format!(
                "{} frequencies from {first:.4} to {last:.4} rad/s (kL from {:.2} to {:.2}, L = {length:.3} m; --omegas)",
                w.len(),
                first * first / g * length,
                last * last / g * length
            ));
            w
        }
    }
}

/// A warning naming the frequencies whose wave (in water `depth` m deep)
/// the mesh does not resolve.
fn warn_unresolved(hull: &[Panel], omegas: &[f64], g: f64, depth: f64) {
    let unresolved = unresolved_frequencies(hull, omegas, g, depth);
    if !unresolved.is_empty() {
        let list: Vec<String> = unresolved.iter().map(|w| w.to_string()).collect();
        warn(&format!(
            "ω = {} rad/s: the wave is shorter than {PANELS_A_WAVELENGTH} mean panel diameters ({:.3} m): not resolved by the mesh; refine it for these frequencies",
            list.join(", "),
            mean_diameter(hull)
        ));
    }
}

/// The planes of a symmetry in words.
fn plane_names(symmetry: Symmetry) -> &'static str {
    match (symmetry.xz, symmetry.yz) {
        (true, true) => "the planes y = 0 and x = 0",
        (true, false) => "the plane y = 0",
        _ => "the plane x = 0",
    }
}

/// Refuses, before the run, an --out whose folder does not exist or whose
/// files the run could not write (the checks the writing repeats), so that
/// no solve is thrown away.
fn check_out(args: &BemArgs) -> anyhow::Result<()> {
    let prefix = output_prefix(&args.out, &args.input)?;
    let folder = match prefix.parent() {
        Some(f) if !f.as_os_str().is_empty() => f.to_path_buf(),
        _ => PathBuf::from("."),
    };
    anyhow::ensure!(
        folder.is_dir(),
        "--out {}: the folder {} does not exist: nothing solved or written",
        args.out.display(),
        folder.display()
    );
    let earlier = earlier_export(&prefix);
    for extension in ["1", "2", "3", "hst", "frc", "out", "toml"] {
        let path = PathBuf::from(format!("{}.{extension}", prefix.display()));
        hydro::output::file_write::check_target(
            &path,
            hydro::output::file_write::Existing::Replace,
        )
        .context("--out")?;
        if !args.force && is_foreign(&path, earlier.as_deref()) {
            return Err(foreign_file(&prefix, &path, "nothing solved or written"));
        }
    }
    Ok(())
}

/// Refuses a run whose matrices do not fit the memory allowed.
fn check_memory(panels: usize, order: usize, max_memory: Option<f64>) -> anyhow::Result<()> {
    let need = run_memory(panels, order) + 100e6;
    let (allowed, whose) = match max_memory {
        Some(gb) => (gb * 1e9, "--max-memory"),
        None => (
            available_memory().unwrap_or(f64::INFINITY),
            "free on this machine",
        ),
    };
    anyhow::ensure!(
        need <= allowed,
        "a run of {panels} panels needs about {:.1} GB, more than the {:.1} GB {whose}: use a coarser mesh, --lid none, or a larger --max-memory",
        need / 1e9,
        allowed / 1e9
    );
    Ok(())
}

/// MemAvailable of /proc/meminfo, bytes.
fn available_memory() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024.0)
}

/// The run, with a progress line on a terminal (not with -q).
fn solve_with_progress(request: &RunRequest) -> anyhow::Result<RunResult> {
    let total = request.omegas.len();
    let show = std::io::stderr().is_terminal() && !super::is_quiet();
    let start = std::time::Instant::now();
    let mut progress = |done: usize| {
        if !show || done == 0 {
            return;
        }
        let elapsed = start.elapsed().as_secs_f64();
        let left = elapsed / done as f64 * (total - done) as f64;
        let mut err = std::io::stderr();
        let _ = write!(
            err,
            "\r\x1b[2Khydro bem: frequency {done}/{total}, about {left:.0} s left"
        );
        let _ = err.flush();
    };
    let result = solve_run(request, &mut progress);
    if show {
        let _ = write!(std::io::stderr(), "\r\x1b[2K");
    }
    Ok(result?)
}

/// The vessel's dynamics with the run's A(ω), B(ω): its mass matrix and
/// external matrices kept, or estimated.
fn set_dynamics(loaded: &mut LoadedVessel, table: FrequencyTable) -> anyhow::Result<()> {
    let (external_damping, external_stiffness) = loaded
        .dynamics
        .as_ref()
        .map_or((Matrix6::zeros(), Matrix6::zeros()), |d| {
            (d.external_damping, d.external_stiffness)
        });
    let rigid_body_mass = mass_matrix(loaded).with_context(|| {
        format!(
            "{}: no inertia: give [inertia] r44, r55, r66 (or a type with lpp and beam) for the run's mass matrix",
            loaded.path.display()
        )
    })?;
    loaded.dynamics = Some(Dynamics {
        rigid_body_mass,
        inertia_is_estimate: loaded.rigid_body_mass.is_none(),
        added_mass: AddedMass::Table(table),
        external_damping,
        external_stiffness,
    });
    loaded.excitation_source = None;
    Ok(())
}

/// Writes the run's files (all or none) and prints what was written.
fn write_run(
    args: &BemArgs,
    loaded: &LoadedVessel,
    (excitation, haskind): (&Excitation, &Excitation),
    about: Vector3<f64>,
    run: BemRunRow,
) -> anyhow::Result<Outcome> {
    let v = &loaded.vessel;
    let g = restoring_matrix(v).with_context(|| loaded.path.display().to_string())?;
    let prefix = output_prefix(&args.out, &args.input)?;
    let earlier = earlier_export(&prefix);
    let left_by_earlier = left_by(&prefix, earlier.as_deref());
    let (carried, tank_meshes) = if super::loading::is_vessel_file(&args.input) {
        carried_sections(&loaded.path)?.unwrap_or_default()
    } else {
        (toml::Table::new(), Vec::new())
    };
    let mesh = super::export::hull_mesh(loaded)?;
    let mass = loaded.dynamics.as_ref().map(|d| d.rigid_body_mass);
    let plan = wamit_export(
        &ExportSource {
            loaded,
            restoring: &g,
            mass_matrix: mass.as_ref(),
            mesh: mesh.as_ref().map(|(b, e)| (b.as_slice(), e.as_str())),
            carried: &carried,
            tank_meshes: &tank_meshes,
            excitation: Some(excitation),
            haskind: Some(haskind),
            writer: Writer::Bem,
            left_by_earlier: &left_by_earlier,
            depth: args.depth,
            about,
        },
        &prefix,
    );
    plan.notes.iter().for_each(|n| note_line(n));
    write_plan(&plan, (&prefix, &about), earlier.as_deref(), args.force)?;
    emit_output(
        &BemOutput::new(&v.name, about.into(), run, &plan),
        &args.output,
    )?;
    Ok(Outcome::Done)
}
