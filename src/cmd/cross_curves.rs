//! `hydro cross-curves`: KN cross curves of a closed hull mesh over a list of
//! displacements.

use super::{Outcome, OutputArgs, emit, parse_mass, parse_range};
use anyhow::Context;
use clap::Args;
use hydro::input::vessel_file::loading_condition::{load_hull, load_hull_text};
use hydro::output::{Cell, Report, Table};
use hydro::physics::large_angle::GZ_HEELS;
use hydro::physics::large_angle::cross_curves;
use serde_json::json;
use std::path::PathBuf;

#[derive(Args)]
pub struct CrossCurvesArgs {
    /// Vessel file (.toml or .json) with a closed [hull] mesh
    pub vessel: PathBuf,
    /// Displacements, comma-separated: kg, or tonnes with `t` written
    /// (2000t,3000t,4000t)
    #[arg(long, required = true, value_delimiter = ',')]
    pub displacements: Vec<String>,
    /// Heel angles START:STEP:END, degrees (from 0 up to at most 90)
    #[arg(long, default_value = "0:5:80", allow_hyphen_values = true)]
    pub heel: String,
    #[command(flatten)]
    pub output: OutputArgs,
}

pub fn run(args: CrossCurvesArgs) -> anyhow::Result<Outcome> {
    let masses: Vec<f64> = args
        .displacements
        .iter()
        .map(|d| parse_mass("--displacements", d))
        .collect::<anyhow::Result<_>>()?;
    let displacements_t: Vec<f64> = masses.iter().map(|m| m / 1000.0).collect();
    let heels_deg = parse_range("--heel", &args.heel, GZ_HEELS)?;
    anyhow::ensure!(
        heels_deg[0] >= 0.0 && *heels_deg.last().unwrap_or(&0.0) <= 90.0,
        "--heel: expected angles from 0° up to at most 90°, got '{}'",
        args.heel
    );
    let hull = match super::stdin_document(&args.vessel)? {
        Some((name, text)) => load_hull_text(&name, &text)?,
        None => load_hull(&args.vessel)?,
    };
    let name = args.vessel.display().to_string();
    let heels: Vec<f64> = heels_deg.iter().map(|d| d.to_radians()).collect();
    let rows = cross_curves(&hull.mesh, hull.rho, hull.datum.baseline_z, &masses, &heels)
        .with_context(|| name.clone())?;
    let columns: Vec<String> = std::iter::once("heel_deg".to_string())
        .chain(displacements_t.iter().map(|d| format!("KN_m_at_{d}t")))
        .collect();
    let column_refs: Vec<&str> = columns.iter().map(String::as_str).collect();
    let mut table = Table::new(
        format!(
            "{name} — KN cross curves at free trim (G at the keel under the level-trim LCB; KN = GZ + KG sin φ)"
        ),
        &column_refs,
    );
    for (h, row) in heels_deg.iter().zip(&rows) {
        let mut cells = vec![Cell::from(*h)];
        cells.extend(row.iter().map(|&v| Cell::from(v)));
        table.push(cells);
    }
    let json = json!({
        "vessel": name,
        "heel_deg": heels_deg,
        "curves": displacements_t.iter().enumerate().map(|(k, d)| json!({
            "displacement_t": d,
            "KN_m": rows.iter().map(|r| r[k]).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
    });
    emit(&Report::new(vec![table], json), &args.output)?;
    super::note_line(&hull.datum_note);
    Ok(Outcome::Done)
}
