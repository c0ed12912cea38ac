//! `hydro stability`: a loading condition on its closed hull mesh: where it
//! floats, the GZ curve at free trim, and the IMO 2008 IS Code criteria.

use super::{Outcome, OutputArgs, emit_output, notify_named};
use anyhow::Context;
use clap::{Args, ValueEnum};
use hydro::output::gz_plot::write_gz_svg;
use hydro::output::results::stability::{StabilityCase, StabilityOutput, stability_figure};
use hydro::physics::loading::large_angle::GZ_HEELS;
use hydro::physics::loading::large_angle::rules::IS_CODE_NAME;
use hydro::physics::loading::large_angle::{FreeSurface, StabilityRequest, analyse, is_code_2008};
use std::path::PathBuf;

/// How the GZ curve takes the slack tanks' free surfaces.
#[derive(Clone, Copy, ValueEnum)]
pub enum Fsm {
    /// Each slack tank of known shape re-levelled at every heel and trim
    Shift,
    /// Every slack tank by its upright moment: GZ − FSM sin φ / Δ
    Code,
}

#[derive(Args)]
pub struct StabilityArgs {
    /// Vessel file (.toml or .json) with [hull], [lightship], items, tanks, openings, [weather]
    pub vessel: PathBuf,
    /// Heel angles START:STEP:END, degrees (at least two, from 0 up to at most 90)
    #[arg(long, default_value = "0:1:80", allow_hyphen_values = true,
          value_parser = super::values::heels(GZ_HEELS, 2))]
    pub heel: super::values::Range,
    /// Free-surface method, over the file's [stability] fsm (default shift)
    #[arg(long, value_enum)]
    pub fsm: Option<Fsm>,
    /// Judge by this criteria file's intact rules (TOML or JSON; default IS Code 2.2 and 2.3)
    #[arg(long, value_name = "FILE")]
    pub criteria: Option<PathBuf>,
    /// Also draw the GZ curve and the weather criterion into this SVG file
    #[arg(long)]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

pub fn run(args: StabilityArgs) -> anyhow::Result<Outcome> {
    super::check_svg_name(args.plot.as_deref())?;
    let heels: Vec<f64> = args.heel.0.iter().map(|d| d.to_radians()).collect();
    let condition = super::load_condition_arg(&args.vessel, "stability")?;
    let name = args.vessel.display().to_string();
    let chosen = args
        .criteria
        .as_deref()
        .map(super::load_criteria_arg)
        .transpose()?;
    let (criteria, criteria_name) = match &chosen {
        Some(set) => (set.intact_rules()?.to_vec(), set.name.as_str()),
        None => (is_code_2008(), IS_CODE_NAME),
    };
    let openings = condition.opening_points();
    let request = StabilityRequest {
        mesh: &condition.hull.mesh,
        rho: condition.hull.rho,
        g: condition.hull.g,
        datum: condition.hull.datum,
        items: &condition.items,
        liquids: &condition.liquids,
        free_surface: match args.fsm {
            Some(Fsm::Shift) => FreeSurface::Shift,
            Some(Fsm::Code) => FreeSurface::Code,
            None => condition.free_surface,
        },
        openings: &openings,
        wind: condition.wind.as_ref(),
        heels: &heels,
        criteria: &criteria,
    };
    let a = analyse(&request).with_context(|| name.clone())?;

    notify_named(&name, &a.notices());
    if let Some(plot) = &args.plot {
        write_gz_svg(plot, &stability_figure(&condition.name, criteria_name, &a))
            .map_err(|e| anyhow::anyhow!("--plot {e}"))?;
    }
    let case = StabilityCase {
        name: &condition.name,
        criteria: criteria_name,
        mesh: &condition.hull.mesh_path.display().to_string(),
        baseline_z: condition.hull.datum.baseline_z,
        items: &condition.items,
        openings: &openings,
    };
    let output = StabilityOutput::new(&case, &a);
    emit_output(&output, &args.output)?;
    // Said once the result stands, so that an error stays one line.
    if let Some(note) = &condition.hull.datum_note {
        super::note_line(note);
    }
    Ok(if !output.passed {
        Outcome::CheckFailed
    } else {
        Outcome::Done
    })
}
