//! `hydro damage`: the damage cases of a loading condition by lost buoyancy,
//! judged by MARPOL Annex I Reg. 28(6) and SOLAS II-1 Reg. 7-2.

use super::{Outcome, OutputArgs, emit_output, note_line};
use anyhow::Context;
use clap::Args;
use hydro::output::results::damage::DamageOutput;
use hydro::physics::loading::damage::{DamageRequest, DamageRules, assess_all};
use hydro::physics::loading::large_angle::condition_totals;
use std::path::PathBuf;

#[derive(Args)]
pub struct DamageArgs {
    /// Vessel file (.toml or .json): a loading condition with [[compartment]]s and [[damage]] cases
    pub vessel: PathBuf,
    /// Only this damage case (its name)
    #[arg(long)]
    pub case: Option<String>,
    /// Judge by this criteria file's damage rules (MARPOL 28(6), SOLAS 7-2; default both)
    #[arg(long, value_name = "FILE")]
    pub criteria: Option<PathBuf>,
    /// Also draw each case's damaged GZ curve into this SVG file
    #[arg(long)]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

pub fn run(args: DamageArgs) -> anyhow::Result<Outcome> {
    super::check_svg_name(args.plot.as_deref())?;
    let condition = super::load_condition_arg(&args.vessel, "damage")?;
    let rules = match &args.criteria {
        Some(file) => super::load_criteria_arg(file)?.damage_rules()?,
        None => DamageRules::default(),
    };
    let name = args.vessel.display().to_string();
    anyhow::ensure!(
        !condition.damages.is_empty(),
        "{name}: damage: missing: no [[damage]] cases; give each its name and the [[compartment]]s it floods"
    );
    let chosen: Vec<_> = match &args.case {
        None => condition.damages.iter().collect(),
        Some(case) => {
            let found: Vec<_> = condition
                .damages
                .iter()
                .filter(|d| &d.name == case)
                .collect();
            anyhow::ensure!(
                !found.is_empty(),
                "--case '{case}': no such damage case; expected one of {}",
                condition
                    .damages
                    .iter()
                    .map(|d| format!("'{}'", d.name))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
            found
        }
    };
    let totals = condition_totals(&condition.items);
    let openings = condition.opening_points();
    let request = DamageRequest {
        mesh: &condition.hull.mesh,
        rho: condition.hull.rho,
        datum: condition.hull.datum,
        mass: totals.mass,
        cg: totals.centre_of_gravity,
        free_surface_moment: totals.free_surface_moment,
        liquids: condition.free_surface.moving(&condition.liquids),
        openings: &openings,
        ship: condition.ship,
        lost: &[],
    };
    let flooded: Vec<_> = chosen.iter().map(|d| d.flooded.clone()).collect();
    let mut analyses = assess_all(&request, &flooded).with_context(|| name.clone())?;
    for a in &mut analyses {
        a.keep_rules(rules);
    }
    for (d, a) in chosen.iter().zip(&analyses) {
        if let (Some(why), Some(last)) = (&a.unsolved, a.points.last()) {
            note_line(&format!(
                "case '{}': the damaged curve ends at {:.0}° (the range with it): {why}",
                d.name,
                last.heel.to_degrees().abs()
            ));
        }
    }
    let cases: Vec<_> = chosen
        .iter()
        .zip(&analyses)
        .map(|(d, a)| (d.name.as_str(), d.flooded.as_slice(), a))
        .collect();
    let output = DamageOutput::new(&condition.name, condition.ship, rules, &cases);
    if let Some(plot) = &args.plot {
        hydro::output::gz_plot::write_gz_svg(plot, &output.figure())
            .map_err(|e| anyhow::anyhow!("--plot {e}"))?;
    }
    emit_output(&output, &args.output)?;
    if let Some(note) = &condition.hull.datum_note {
        super::note_line(note);
    }
    Ok(if output.passed {
        Outcome::Done
    } else {
        Outcome::CheckFailed
    })
}
