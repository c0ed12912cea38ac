//! `hydro hull`: hydrostatics from a hull mesh at a floating position, a table over
//! drafts, or the floating equilibrium for a mass and CG.

use super::values::Range;
use super::{Outcome, OutputArgs, emit_output, note_line, notify, warn};
use anyhow::Context;
use clap::{Args, ValueEnum};
use hydro::input::mesh_file::read_mesh;
use hydro::input::vessel_file::hull_source;
use hydro::input::vessel_file::schema::QuadratureName;
use hydro::output::Format;
use hydro::output::curves_of_form::write_curves_of_form_svg;
use hydro::output::results::hull::{HullOutput, HullTableOutput, hull_notice, mesh_check};
use hydro::physics::mesh::{
    Datum, HullRequest, Mesh, Position, Quadrature, TABLE_ROWS, hull_datum, hull_state,
    hydrostatic_table,
};
use hydro::physics::{Notice, Vector3};
use std::path::PathBuf;

#[derive(Clone, Copy, ValueEnum)]
pub enum Rule {
    /// Exact integrals over each planar panel
    Exact,
    /// WAMIT's one point a panel (the centroid) for the waterplane moments
    Wamit,
}

#[derive(Args)]
pub struct HullArgs {
    /// Mesh file: WAMIT .gdf or STL (x forward, y to port, z up, origin at CO on
    /// the waterline); or a vessel file (.toml, .json, `-` for standard input)
    /// with a [hull] section, whose mass, CG, ρ and g are then used
    pub mesh: PathBuf,
    /// Heave (sinkage) z, metres (positive down); the start for --equilibrium
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = super::values::metres)]
    pub z: f64,
    /// Heel φ, degrees (positive starboard down)
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = super::values::degrees)]
    pub phi: f64,
    /// Trim θ, degrees (positive bow up)
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = super::values::degrees)]
    pub theta: f64,
    /// Hydrostatic table over drafts START:STEP:END, metres above the
    /// baseline (--baseline-z), each > 0
    #[arg(long, allow_hyphen_values = true, value_parser = super::values::drafts(TABLE_ROWS))]
    pub drafts: Option<Range>,
    /// The moulded baseline, BODY z in metres (down), from which --drafts,
    /// --kg, KB and KM are measured [default: the vessel file's [hull]
    /// baseline_z, else the mesh's lowest point]
    #[arg(long, allow_hyphen_values = true, value_parser = super::values::metres)]
    pub baseline_z: Option<f64>,
    /// Mass of the body: kg, or tonnes with `t` written (6000t) (for the
    /// restoring matrices and --equilibrium)
    #[arg(long, value_parser = super::mass_value)]
    pub mass: Option<f64>,
    /// Centre of gravity X,Y,Z in metres from CO, BODY axes (z down)
    #[arg(long, allow_hyphen_values = true, value_parser = super::values::point)]
    pub cg: Option<Vector3<f64>>,
    /// Find the floating position for --mass and --cg, starting from --z/--phi/--theta
    #[arg(long)]
    pub equilibrium: bool,
    /// With --drafts: also draw the hydrostatic curves into this SVG file
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// KG (m above the baseline) for MCT 1 cm in --drafts; without it GM_L ≈ BM_L
    #[arg(long, value_parser = super::values::metres, allow_hyphen_values = true)]
    pub kg: Option<f64>,
    /// Quadrature of the waterplane moments [default: exact, or the vessel file's]
    #[arg(long, value_enum)]
    pub rule: Option<Rule>,
    /// Water density, kg/m³ [default: 1025, or the vessel file's]
    #[arg(long, value_parser = super::values::water_density)]
    pub rho: Option<f64>,
    /// Gravity, m/s² [default: 9.81, or the vessel file's]
    #[arg(long, value_parser = super::values::gravity)]
    pub g: Option<f64>,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The options a vessel file gives (its mesh, rule, ρ, g, mass, CG and
/// baseline), each unless given on the command line.
fn with_vessel_file(mut args: HullArgs) -> anyhow::Result<HullArgs> {
    let (name, text) = match super::document_argument(&args.mesh)? {
        Some(d) => d,
        None => (
            args.mesh.clone(),
            hydro::input::read_document_text(&args.mesh)?,
        ),
    };
    let from = hull_source(&name, &text)?;
    from.notes.iter().for_each(|n| note_line(n));
    from.warnings.iter().for_each(|w| warn(w));
    args.mesh = from.mesh;
    args.rule = args.rule.or(Some(match from.quadrature {
        Some(QuadratureName::Wamit) => Rule::Wamit,
        _ => Rule::Exact,
    }));
    args.rho = args.rho.or(Some(from.rho));
    args.g = args.g.or(Some(from.g));
    args.mass = args.mass.or(Some(from.mass));
    args.baseline_z = args.baseline_z.or(from.baseline_z);
    args.cg = args.cg.or(Some(from.centre_of_gravity));
    Ok(args)
}

/// The options that go together, checked before the mesh is read.
fn check_combinations(args: &HullArgs) -> anyhow::Result<()> {
    super::check_svg_name(args.plot.as_deref())?;
    anyhow::ensure!(
        args.plot.is_none() || args.drafts.is_some(),
        "--plot: draws the hydrostatic curves of --drafts START:STEP:END"
    );
    anyhow::ensure!(
        args.mesh != std::path::Path::new("-"),
        "-: a mesh cannot be read from standard input (give the .gdf or .stl file)"
    );
    if args.drafts.is_none() {
        anyhow::ensure!(
            !args.equilibrium || args.mass.is_some(),
            "--equilibrium needs --mass"
        );
        anyhow::ensure!(
            !args.equilibrium || args.cg.is_some(),
            "--equilibrium needs --cg X,Y,Z"
        );
    }
    Ok(())
}

pub fn run(mut args: HullArgs) -> anyhow::Result<Outcome> {
    if super::loading::is_vessel_file(&args.mesh) {
        args = with_vessel_file(args)?;
    }
    check_combinations(&args)?;
    let (rho, g) = (args.rho.unwrap_or(1025.0), args.g.unwrap_or(9.81));
    let name = args.mesh.display().to_string();
    let mesh = read_mesh(&args.mesh)?;
    notify(&mesh_check(&name, &mesh.check()).map_err(anyhow::Error::msg)?);
    let rule = args.rule.unwrap_or(Rule::Exact);
    let quadrature = match rule {
        Rule::Exact => Quadrature::Exact,
        Rule::Wamit => Quadrature::Centroid,
    };
    let datum = hull_datum(&mesh, args.baseline_z, None)
        .with_context(|| format!("{name}: --baseline-z"))?;
    if let Some(drafts) = &args.drafts {
        return run_table(&args, &mesh, &name, drafts, (&datum, quadrature), rho);
    }
    // The area table is printed by the table and JSON forms only (the CSV is
    // the summary), so computed only then.
    let with_areas = args.output.format != Format::Csv;
    let request = HullRequest {
        mesh: &mesh,
        rho,
        g,
        quadrature,
        position: Position {
            z: args.z,
            phi: args.phi.to_radians(),
            theta: args.theta.to_radians(),
        },
        body: args.mass.zip(args.cg),
        equilibrium: args.equilibrium,
        baseline_z: datum.baseline_z,
        area_table: with_areas,
    };
    let state = hull_state(&request).with_context(|| name.clone())?;
    let notices: Vec<Notice> = state
        .notices
        .iter()
        .map(|n| hull_notice(&name, n))
        .collect();
    notify(&notices);
    let rule_name = match rule {
        Rule::Exact => "exact",
        Rule::Wamit => "WAMIT one-point",
    };
    emit_output(
        &HullOutput::new(&name, rule_name, rho, &state, with_areas),
        &args.output,
    )?;
    Ok(Outcome::Done)
}

/// `--drafts`: the hydrostatic table over draughts from the baseline.
fn run_table(
    args: &HullArgs,
    mesh: &Mesh,
    name: &str,
    drafts: &Range,
    (datum, quadrature): (&Datum, Quadrature),
    rho: f64,
) -> anyhow::Result<Outcome> {
    let rows = hydrostatic_table(mesh, &drafts.0, datum.baseline_z, rho, args.kg, quadrature);
    let rows = drafts
        .0
        .iter()
        .zip(rows)
        .map(|(t, r)| r.with_context(|| format!("{name}: draft {t} m")))
        .collect::<anyhow::Result<Vec<_>>>()?;
    if args.kg.is_none() {
        note_line("MCT 1 cm uses GM_L ≈ BM_L; give --kg for GM_L = KB + BM_L − KG");
    }
    let output = HullTableOutput::new(name, rho, (datum.baseline_z, datum.baseline_given), &rows);
    if let Some(plot) = &args.plot {
        write_curves_of_form_svg(plot, &output.figure())
            .map_err(|e| anyhow::anyhow!("--plot {e}"))?;
    }
    emit_output(&output, &args.output)?;
    Ok(Outcome::Done)
}
