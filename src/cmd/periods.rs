//! `hydro periods`: natural periods, decoupled about the CF (the CG under water,
//! or CO) and coupled.

use super::values::{Sweep, SweepParameter};
use super::{Outcome, OutputArgs, emit_output, load, note_line, notify, warn};
use anyhow::Context;
use clap::{Args, ValueEnum};
use hydro::input::vessel_file::LoadedVessel;
use hydro::ops::periods as ops;
use hydro::output::plot::write_svg;
use hydro::output::results::periods::{SweepOutput, SweepRow, Swept};
use hydro::physics::motion::period_study::{
    self, LoadParameter, Periods, coupled_notices, sweep_draft, sweep_load_parameter, sweep_mass,
};
use hydro::physics::motion::periods::OscillationProblem;
use hydro::physics::{Matrix6, Notice, PhysicsError, Vector3};
use std::path::PathBuf;

#[derive(Clone, Copy, ValueEnum)]
pub enum About {
    /// Centre of flotation, where heave and pitch decouple (surface vessels)
    Cf,
    /// Centre of gravity (the default without a waterplane)
    Cg,
    /// Coordinate origin
    Co,
}

impl About {
    fn point(self) -> period_study::About {
        match self {
            About::Cf => period_study::About::Cf,
            About::Cg => period_study::About::Cg,
            About::Co => period_study::About::Co,
        }
    }
}

#[derive(Args)]
pub struct PeriodsArgs {
    /// Vessel file (.toml or .json) with a [hydrodynamics] section
    pub vessel: PathBuf,
    /// Point for the decoupled periods (coupled ones do not depend on it);
    /// default the CF, or the CG of a body without a waterplane
    #[arg(long, value_enum)]
    pub about: Option<About>,
    /// Starting frequency, rad/s: of several solutions the nearest is reported
    #[arg(long, default_value_t = 0.5, value_parser = super::values::frequency)]
    pub start: f64,
    /// Load conditions: PARAM=START:STEP:END with PARAM one of gm_t (m),
    /// r44, r55, r66 (radii of gyration about the CG, m), mass (t; a wall-sided
    /// vessel loaded at its CG, the draught following from ∇ = m/ρ), or draft
    /// (m) between the file's [[hydrodynamics.condition]] entries; one row a value
    #[arg(long, value_parser = super::values::sweep)]
    pub sweep: Option<Sweep>,
    /// Draught (m) between the file's loading conditions, whose data are
    /// interpolated linearly in draught; default the first condition listed
    #[arg(long, allow_hyphen_values = true, value_parser = super::values::metres)]
    pub draft: Option<f64>,
    /// With --sweep: also draw the periods against the swept value into this SVG file
    #[arg(long)]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The oscillation problem of a vessel about CO; `needs` says, in the
/// command's words, what wants the added mass when there is none.
pub fn problem(loaded: &LoadedVessel, needs: &str) -> anyhow::Result<OscillationProblem> {
    Ok(ops::oscillation_problem(loaded, needs)?)
}

/// The point the decoupled periods are computed about, and its name.
pub fn decoupled_point(
    problem: &OscillationProblem,
    about: Option<About>,
) -> anyhow::Result<(&'static str, Vector3<f64>)> {
    Ok(ops::decoupled_point(problem, about.map(About::point))?)
}

pub fn run(args: PeriodsArgs) -> anyhow::Result<Outcome> {
    super::check_svg_name(args.plot.as_deref())?;
    anyhow::ensure!(
        args.plot.is_none() || args.sweep.is_some(),
        "--plot: draws a sweep; give --sweep PARAM=START:STEP:END"
    );
    let loaded = load(&args.vessel)?;
    if let Some(sweep) = &args.sweep {
        let output = sweep_output(&args, &loaded, sweep)?;
        if let Some(plot) = &args.plot {
            write_svg(plot, &output.figure()).map_err(|e| anyhow::anyhow!("--plot {e}"))?;
        }
        emit_output(&output, &args.output)?;
        return Ok(Outcome::Done);
    }
    let request = ops::PeriodsRequest {
        about: args.about.map(About::point),
        start: args.start,
        draft: args.draft,
    };
    let reply = ops::periods(&loaded, &request)?;
    notify(&reply.notices);
    emit_output(&reply.output, &args.output)?;
    Ok(Outcome::Done)
}

/// The sweep's rows, each row's warnings printed as it comes.
fn sweep_output(
    args: &PeriodsArgs,
    loaded: &LoadedVessel,
    sweep: &Sweep,
) -> anyhow::Result<SweepOutput> {
    let (title, rows) = match sweep.parameter {
        SweepParameter::Mass => mass_sweep(args, loaded, &sweep.values)?,
        SweepParameter::Draft => draft_sweep(args, loaded, &sweep.values)?,
        parameter => load_sweep(args, loaded, parameter, &sweep.values)?,
    };
    Ok(SweepOutput {
        vessel: loaded.vessel.name.clone(),
        sweep: sweep.parameter.name().to_string(),
        title,
        rows,
    })
}

/// A sweep's title and rows.
type SweepTable = (String, Vec<SweepRow>);

/// `--sweep mass`: the wall-sided vessel reloaded at each mass (kg).
fn mass_sweep(
    args: &PeriodsArgs,
    loaded: &LoadedVessel,
    masses: &[f64],
) -> anyhow::Result<SweepTable> {
    let (vessel, start) = (&loaded.vessel, args.start);
    note_line(
        "--sweep mass: the added mass and damping are kept as the file gives them (at its own draught)",
    );
    use hydro::physics::plausibility::{Verdict, swept_mass_verdict};
    let verdicts: Vec<Verdict> = masses
        .iter()
        .map(|&m| swept_mass_verdict(m, vessel.mass, vessel.particulars.map(|p| p.draft)))
        .collect();
    if let Some(Verdict::Refuse(why)) = verdicts.iter().find(|v| matches!(v, Verdict::Refuse(_))) {
        anyhow::bail!("--sweep mass: {why}");
    }
    if let Some(Verdict::Unusual(why)) = verdicts
        .iter()
        .rev()
        .find(|v| matches!(v, Verdict::Unusual(_)))
    {
        warn(&format!("--sweep mass: {why}"));
    }
    let external = loaded
        .dynamics
        .as_ref()
        .map_or_else(Matrix6::zeros, |d| d.external_stiffness);
    let points = sweep_mass(
        &problem(loaded, "natural periods need them")?,
        vessel,
        &external,
        masses,
        args.about.map(About::point),
        start,
    );
    let rows = sweep_rows(
        &loaded.path,
        &points,
        masses,
        |m| format!("mass = {} t", m / 1000.0),
        |p| &p.periods,
    )?;
    Ok((
        format!(
            "{} — natural periods against mass (wall-sided, loaded at the CG)",
            vessel.name
        ),
        rows.iter().map(|p| SweepRow::of_mass(p, start)).collect(),
    ))
}

/// `--sweep draft`: between the file's loading conditions.
fn draft_sweep(
    args: &PeriodsArgs,
    loaded: &LoadedVessel,
    drafts: &[f64],
) -> anyhow::Result<SweepTable> {
    let (vessel, start, path) = (&loaded.vessel, args.start, loaded.path.display());
    anyhow::ensure!(
        args.draft.is_none(),
        "--draft and --sweep draft=…: give one"
    );
    anyhow::ensure!(
        !loaded.conditions.is_empty(),
        "--sweep draft: {path} has one loading condition; give [[hydrodynamics.condition]] entries, each a draft with its own data"
    );
    let set = ops::loading_conditions(loaded)?;
    let points = sweep_draft(&set, drafts, args.about.map(About::point), start);
    let rows = sweep_rows(
        &loaded.path,
        &points,
        drafts,
        |t| format!("draft = {t} m"),
        |p| &p.periods,
    )?;
    Ok((
        format!(
            "{} — natural periods against draught (data linear in draught between {} conditions)",
            vessel.name,
            set.len()
        ),
        rows.iter().map(|p| SweepRow::of_draft(p, start)).collect(),
    ))
}

/// `--sweep gm_t|r44|r55|r66`: a load parameter set on the file's problem.
fn load_sweep(
    args: &PeriodsArgs,
    loaded: &LoadedVessel,
    parameter: SweepParameter,
    values: &[f64],
) -> anyhow::Result<SweepTable> {
    let (vessel, start, name) = (&loaded.vessel, args.start, parameter.name());
    let (base, _) = ops::problem_for_draft(loaded, args.draft)?;
    let (_, point) = decoupled_point(&base, args.about)?;
    let (load, column, swept): (LoadParameter, &str, fn(f64) -> Swept) = match parameter {
        SweepParameter::GmT => (LoadParameter::TransverseMetacentricHeight, "GM_T_m", |v| {
            Swept::GmT { gm_t_m: v }
        }),
        SweepParameter::R44 => (LoadParameter::RadiusOfGyration(3), "R44_m", |v| {
            Swept::R44 { r44_m: v }
        }),
        SweepParameter::R55 => (LoadParameter::RadiusOfGyration(4), "R55_m", |v| {
            Swept::R55 { r55_m: v }
        }),
        _ => (LoadParameter::RadiusOfGyration(5), "R66_m", |v| {
            Swept::R66 { r66_m: v }
        }),
    };
    let periods = sweep_load_parameter(&base, vessel, &point, load, values, start)
        .with_context(|| format!("--sweep {name}"))?;
    let rows = sweep_rows(
        &loaded.path,
        &periods,
        values,
        |v| format!("{name} = {v}"),
        |p| p,
    )?;
    Ok((
        format!(
            "{} — natural periods against {} (m)",
            vessel.name,
            column.trim_end_matches("_m")
        ),
        rows.iter()
            .zip(values)
            .map(|(p, &v)| SweepRow::new(swept(v), p, start))
            .collect(),
    ))
}

/// The rows of a sweep, each row's coupled-mode warnings printed in turn;
/// the first row that failed is the error, naming its value.
fn sweep_rows<'a, T>(
    path: &std::path::Path,
    rows: &'a [Result<T, PhysicsError>],
    values: &[f64],
    label: impl Fn(f64) -> String,
    periods: impl Fn(&T) -> &Periods,
) -> anyhow::Result<Vec<&'a T>> {
    rows.iter()
        .zip(values)
        .map(|(row, &v)| {
            let row = row
                .as_ref()
                .map_err(|e| anyhow::anyhow!("{}: --sweep {}: {e}", path.display(), label(v)))?;
            for notice in coupled_notices(periods(row)) {
                let (Notice::Warning(text) | Notice::Note(text)) = notice;
                warn(&format!("--sweep {}: {text}", label(v)));
            }
            Ok(row)
        })
        .collect()
}
