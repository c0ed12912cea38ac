//! `hydro gm`: metacentric heights and the stability criteria.

use super::{Outcome, OutputArgs, emit, load, warn};
use anyhow::Context;
use clap::Args;
use hydro::output::{Cell, Report, Table};
use hydro::physics::stability::stability;
use serde_json::{Value, json};
use std::path::PathBuf;

#[derive(Args)]
pub struct GmArgs {
    /// Vessel file (.toml or .json)
    pub vessel: PathBuf,
    /// Smallest acceptable effective GM_T, metres
    #[arg(long, default_value_t = 0.5, value_parser = super::values::non_negative)]
    pub gmt_min: f64,
    /// Smallest acceptable effective GM_L, metres
    #[arg(long, default_value_t = 100.0, value_parser = super::values::non_negative)]
    pub gml_min: f64,
    #[command(flatten)]
    pub output: OutputArgs,
}

pub fn run(args: GmArgs) -> anyhow::Result<Outcome> {
    anyhow::ensure!(
        args.gmt_min.is_finite() && args.gml_min.is_finite(),
        "--gmt-min and --gml-min must be finite numbers of metres"
    );
    let loaded = load(&args.vessel)?;
    let vessel = &loaded.vessel;
    let s = stability(vessel).with_context(|| format!("{}", args.vessel.display()))?;
    let h = &s.heights;
    let pass_t = s.gm_t_eff >= args.gmt_min;
    let pass_l = s.gm_l_eff >= args.gml_min;
    if h.gm_t < 0.0 {
        warn(&format!(
            "GM_T = {:.4} m is negative: the vessel is unstable in roll when upright",
            h.gm_t
        ));
    } else if s.gm_t_eff < 0.0 {
        warn(&format!(
            "GM_T,eff = {:.4} m is negative after the free-surface and suspended-load corrections",
            s.gm_t_eff
        ));
    }
    if h.is_upper_bound {
        warn("the waterplane is the rectangular L x B bound: BM, KM and GM are upper bounds");
    }

    let bound = if h.is_upper_bound {
        " (upper bound)"
    } else {
        ""
    };
    let mut summary = Table::new(
        format!("{} — metacentric heights{bound}", vessel.name),
        &["quantity", "value_m"],
    );
    let rows: [(&str, Option<f64>); 13] = [
        ("KB", h.kb),
        ("KG", h.kg),
        ("BM_T", h.bm_t),
        ("BM_L", h.bm_l),
        ("KM_T", h.km_t),
        ("KM_L", h.km_l),
        ("GM_T", Some(h.gm_t)),
        ("GM_L", Some(h.gm_l)),
        ("FSC_T", Some(s.fsc_t)),
        ("FSC_L", Some(s.fsc_l)),
        ("load_loss", Some(s.load_loss)),
        ("GM_T_eff", Some(s.gm_t_eff)),
        ("GM_L_eff", Some(s.gm_l_eff)),
    ];
    for (name, v) in rows {
        summary.push(vec![name.into(), v.into()]);
    }
    let mut tables = vec![summary];
    if !s.tanks.is_empty() {
        let mut t = Table::new(
            "free-surface correction per tank (empty and full tanks have none)",
            &["tank", "FSC_T_m", "FSC_L_m"],
        );
        for c in &s.tanks {
            t.push(vec![
                c.name.clone().into(),
                c.transverse.into(),
                c.longitudinal.into(),
            ]);
        }
        tables.push(t);
    }
    if !s.loads.is_empty() {
        let mut t = Table::new(
            "loss of GM from suspended loads (h m_p / m)",
            &["load", "loss_m"],
        );
        for l in &s.loads {
            t.push(vec![l.name.clone().into(), l.loss.into()]);
        }
        tables.push(t);
    }
    let verdict = |p: bool| if p { "PASS" } else { "FAIL" };
    let mut criteria = Table::new("criteria", &["criterion", "value_m", "minimum_m", "result"]);
    criteria.push(vec![
        "GM_T_eff >= GM_T_min".into(),
        s.gm_t_eff.into(),
        args.gmt_min.into(),
        verdict(pass_t).into(),
    ]);
    criteria.push(vec![
        "GM_L_eff >= GM_L_min".into(),
        s.gm_l_eff.into(),
        args.gml_min.into(),
        verdict(pass_l).into(),
    ]);
    tables.push(criteria);

    let mut csv = Table::new(
        "gm",
        &[
            "KB_m",
            "KG_m",
            "BM_T_m",
            "BM_L_m",
            "KM_T_m",
            "KM_L_m",
            "GM_T_m",
            "GM_L_m",
            "FSC_T_m",
            "FSC_L_m",
            "load_loss_m",
            "GM_T_eff_m",
            "GM_L_eff_m",
            "GM_T_min_m",
            "GM_L_min_m",
            "pass_T",
            "pass_L",
            "pass",
        ],
    );
    let mut row: Vec<Cell> = rows.iter().map(|(_, v)| Cell::from(*v)).collect();
    row.extend([
        args.gmt_min.into(),
        args.gml_min.into(),
        pass_t.into(),
        pass_l.into(),
        (pass_t && pass_l).into(),
    ]);
    csv.push(row);

    // The CSV's columns, then the per-tank and per-load tables as named rows.
    let mut json = json!({"vessel": vessel.name, "upper_bound": h.is_upper_bound});
    for object in csv.rows_json() {
        if let Value::Object(m) = object {
            json.as_object_mut().expect("an object").extend(m);
        }
    }
    json["tanks"] = json!(
        s.tanks
            .iter()
            .map(|t| json!({"tank": t.name, "FSC_T_m": t.transverse, "FSC_L_m": t.longitudinal}))
            .collect::<Vec<_>>()
    );
    json["loads"] = json!(
        s.loads
            .iter()
            .map(|l| json!({"load": l.name, "loss_m": l.loss}))
            .collect::<Vec<_>>()
    );
    emit(
        &Report {
            tables,
            csv: Some(csv),
            json,
        },
        &args.output,
    )?;
    Ok(if pass_t && pass_l {
        Outcome::Done
    } else {
        Outcome::CheckFailed
    })
}
