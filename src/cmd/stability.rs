//! `hydro stability`: a loading condition on its closed hull mesh: where it
//! floats, the GZ curve at free trim, and the IMO 2008 IS Code criteria.

use super::{Outcome, OutputArgs, emit, note_line, parse_range, warn};
use anyhow::Context;
use clap::Args;
use hydro::input::vessel_file::loading_condition::{load_condition, load_condition_text};
use hydro::output::gz_plot::{GzFigure, write_gz_svg};
use hydro::output::{Cell, Report, Table};
use hydro::physics::large_angle::GZ_HEELS;
use hydro::physics::large_angle::{StabilityRequest, analyse, criteria::Bound};
use serde_json::{Value, json};
use std::path::PathBuf;

#[derive(Args)]
pub struct StabilityArgs {
    /// Vessel file (.toml or .json) with [hull], [lightship], items, tanks, openings, [weather]
    pub vessel: PathBuf,
    /// Heel angles START:STEP:END, degrees (from 0 up to at most 90)
    #[arg(long, default_value = "0:1:80", allow_hyphen_values = true)]
    pub heel: String,
    /// Also draw the GZ curve and the weather criterion into this SVG file
    #[arg(long)]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

fn deg(v: f64) -> f64 {
    v.to_degrees()
}

pub fn run(args: StabilityArgs) -> anyhow::Result<Outcome> {
    super::check_svg_name(args.plot.as_deref())?;
    let heels_deg = parse_range("--heel", &args.heel, GZ_HEELS)?;
    anyhow::ensure!(
        heels_deg.len() >= 2 && heels_deg[0] >= 0.0 && *heels_deg.last().unwrap_or(&0.0) <= 90.0,
        "--heel: expected at least two angles from 0° up to at most 90°, got '{}'",
        args.heel
    );
    let heels: Vec<f64> = heels_deg.iter().map(|d| d.to_radians()).collect();
    let condition = match super::stdin_document(&args.vessel)? {
        Some((name, text)) => load_condition_text(&name, &text)?,
        None => load_condition(&args.vessel)?,
    };
    for warning in &condition.warnings {
        super::warn(warning);
    }
    let name = args.vessel.display().to_string();
    let openings: Vec<(String, hydro::physics::Vector3<f64>)> = condition
        .openings
        .iter()
        .map(|o| (o.name.clone(), o.point))
        .collect();
    let request = StabilityRequest {
        mesh: &condition.hull.mesh,
        rho: condition.hull.rho,
        g: condition.hull.g,
        datum: condition.hull.datum,
        items: &condition.items,
        openings: &openings,
        wind: condition.wind.as_ref(),
        heels: &heels,
    };
    let a = analyse(&request).with_context(|| name.clone())?;
    let t = &a.totals;
    let kg = condition.hull.datum.baseline_z - t.centre_of_gravity.z;

    if a.gm_corrected < 0.0 {
        warn(&format!(
            "{name}: GM corrected for free surfaces is {:.4} m: unstable upright",
            a.gm_corrected
        ));
    }
    if a.floating.loll {
        warn(&format!(
            "{name}: the condition floats at an angle of loll, φ = {:.3}°",
            deg(a.floating.position.phi)
        ));
    }
    if condition.wind.is_none() {
        note_line(&format!(
            "{name}: no [weather] section: the weather criterion (IS Code 2.3) is not assessed"
        ));
    }
    if let Some(Err(e)) = &a.weather {
        warn(&format!("{name}: weather criterion: {e}"));
    }

    // The condition, item by item.
    let mut items = Table::new(
        format!("{} — loading condition", condition.name),
        &["item", "mass_t", "x_m", "y_m", "z_m", "KG_m", "FSM_t_m"],
    );
    for it in &condition.items {
        items.push(vec![
            it.name.clone().into(),
            (it.mass / 1000.0).into(),
            it.centre.x.into(),
            it.centre.y.into(),
            it.centre.z.into(),
            (condition.hull.datum.baseline_z - it.centre.z).into(),
            (it.free_surface_moments[0] / 1000.0).into(),
        ]);
    }
    items.push(vec![
        "total".into(),
        (t.mass / 1000.0).into(),
        t.centre_of_gravity.x.into(),
        t.centre_of_gravity.y.into(),
        t.centre_of_gravity.z.into(),
        kg.into(),
        (t.free_surface_moment / 1000.0).into(),
    ]);

    let opt_deg =
        |p: &Option<hydro::physics::large_angle::GzPoint>| p.as_ref().map(|p| deg(p.heel));
    let mut summary_rows: Vec<(&str, Option<f64>, &str)> = vec![
        ("displacement", Some(t.mass / 1000.0), "t"),
        ("KG", Some(kg), "m"),
        ("LCG", Some(t.centre_of_gravity.x), "m"),
        ("TCG", Some(t.centre_of_gravity.y), "m"),
        ("FSC", Some(t.free_surface_correction()), "m"),
        ("GM_solid", Some(a.gm_solid), "m"),
        ("GM_corrected", Some(a.gm_corrected), "m"),
        ("draught_aft", Some(a.draughts.aft), "m"),
        ("draught_mean", Some(a.draughts.mean), "m"),
        ("draught_fore", Some(a.draughts.fore), "m"),
        ("trim_by_stern", Some(a.draughts.trim), "m"),
        ("heel", Some(deg(a.floating.position.phi)), "deg"),
        ("GZ_max", a.maximum.as_ref().map(|p| p.gz_corrected), "m"),
        ("angle_of_GZ_max", opt_deg(&a.maximum), "deg"),
        ("angle_of_vanishing_stability", opt_deg(&a.vanishing), "deg"),
        ("deck_edge_immersion", opt_deg(&a.deck_edge), "deg"),
        ("downflooding_angle", a.flooding_angle.map(deg), "deg"),
        ("area_0_30", Some(a.assessment.area_0_30), "m_rad"),
        (
            "area_0_40_or_flooding",
            Some(a.assessment.area_0_40),
            "m_rad",
        ),
        (
            "area_30_40_or_flooding",
            Some(a.assessment.area_30_40),
            "m_rad",
        ),
    ];
    if let Some(Ok(w)) = &a.weather {
        summary_rows.extend([
            ("lw1", Some(w.lw1), "m"),
            ("lw2", Some(w.lw2), "m"),
            ("roll_period", Some(w.roll_period), "s"),
            ("theta0", Some(deg(w.theta0)), "deg"),
            ("theta1", Some(deg(w.theta1)), "deg"),
            ("theta2", Some(deg(w.theta2)), "deg"),
            ("area_a", Some(w.area_a), "m_rad"),
            ("area_b", Some(w.area_b), "m_rad"),
        ]);
    }
    let mut summary = Table::new(
        format!(
            "{} — stability at free trim (GZ corrected: GZ − FSM sin φ / Δ)",
            condition.name
        ),
        &["quantity", "value", "unit"],
    );
    let mut summary_json = serde_json::Map::new();
    for (q, v, u) in &summary_rows {
        summary.push(vec![(*q).into(), (*v).into(), (*u).into()]);
        summary_json.insert(format!("{q}_{u}"), json!(v));
    }

    let mut curve = Table::new(
        format!("{} — GZ curve", condition.name),
        &[
            "heel_deg",
            "GZ_m",
            "GZ_corrected_m",
            "KN_m",
            "sinkage_m",
            "trim_deg",
        ],
    );
    let mut curve_json = Vec::new();
    for p in &a.points {
        let kn = p.gz + kg * p.heel.sin();
        let row = [
            deg(p.heel),
            p.gz,
            p.gz_corrected,
            kn,
            p.solution.position.z,
            deg(p.solution.position.theta),
        ];
        curve.push(row.iter().map(|&v| Cell::from(v)).collect());
        curve_json.push(json!({
            "heel_deg": row[0], "GZ_m": row[1], "GZ_corrected_m": row[2], "KN_m": row[3],
            "sinkage_m": row[4], "trim_deg": row[5],
        }));
    }

    let mut openings_table = Table::new(
        "openings (downflooding)",
        &["opening", "x_m", "y_m", "z_m", "immersed_at_deg"],
    );
    for (o, im) in condition.openings.iter().zip(&a.openings) {
        let at = opt_deg(&im.point);
        openings_table.push(vec![
            o.name.clone().into(),
            o.point.x.into(),
            o.point.y.into(),
            o.point.z.into(),
            at.into(),
        ]);
    }

    let mut criteria = Table::new(
        "IMO 2008 Intact Stability Code, Part A 2.2 and 2.3",
        &[
            "rule",
            "criterion",
            "bound",
            "required",
            "attained",
            "unit",
            "result",
        ],
    );
    let mut criteria_json = Vec::new();
    let mut failed = false;
    for r in &a.results {
        let result = match r.pass {
            Some(true) => "pass",
            Some(false) => {
                failed = true;
                "FAIL"
            }
            None => "not assessed",
        };
        let bound = match r.bound {
            Bound::AtLeast => ">=",
            Bound::AtMost => "<=",
        };
        criteria.push(vec![
            r.id.into(),
            r.text.into(),
            bound.into(),
            r.required.into(),
            r.attained.into(),
            r.unit.into(),
            result.into(),
        ]);
        criteria_json.push(json!({
            "rule": r.id, "criterion": r.text, "bound": bound,
            format!("required_{}", r.unit): r.required,
            format!("attained_{}", r.unit): r.attained,
            "pass": r.pass,
        }));
    }

    if let Some(plot) = &args.plot {
        let figure = GzFigure {
            title: format!("{}: GZ at free trim", condition.name),
            points: a
                .points
                .iter()
                .map(|p| (deg(p.heel), p.gz_corrected))
                .collect(),
            gm: a.gm_corrected,
            flooding_deg: a.flooding_angle.map(deg),
            deck_edge_deg: opt_deg(&a.deck_edge),
            maximum: a.maximum.as_ref().map(|p| (deg(p.heel), p.gz_corrected)),
            weather: match &a.weather {
                Some(Ok(w)) => Some(w.clone()),
                _ => None,
            },
            curve: a.curve.clone(),
        };
        write_gz_svg(plot, &figure).map_err(|e| anyhow::anyhow!("--plot {e}"))?;
    }

    let json = json!({
        "vessel": condition.name,
        "mesh": condition.hull.mesh_path.display().to_string(),
        "condition": items.rows.iter().map(|r| {
            let v = |k: usize| match &r[k] { Cell::Number(x) => json!(x), Cell::Text(s) => json!(s), _ => Value::Null };
            json!({"item": v(0), "mass_t": v(1), "x_m": v(2), "y_m": v(3), "z_m": v(4), "KG_m": v(5), "FSM_t_m": v(6)})
        }).collect::<Vec<_>>(),
        "summary": summary_json,
        "gz_curve": curve_json,
        "openings": openings_table.rows_json(),
        "criteria": criteria_json,
        "passed": !failed,
    });
    emit(
        &Report {
            csv: Some(curve.clone()),
            tables: vec![items, summary, curve, openings_table, criteria],
            json,
        },
        &args.output,
    )?;
    // Said once the result stands, so that an error stays one line.
    note_line(&condition.hull.datum_note);
    Ok(if failed {
        Outcome::CheckFailed
    } else {
        Outcome::Done
    })
}
