//! `hydro gm`: metacentric heights and the stability criteria.

use super::{Outcome, OutputArgs, emit_output, load, warn};
use anyhow::Context;
use clap::Args;
use hydro::output::results::gm::GmOutput;
use hydro::physics::hydrostatics::stability::stability;
use std::path::PathBuf;

#[derive(Args)]
pub struct GmArgs {
    /// Vessel file (.toml or .json)
    pub vessel: PathBuf,
    /// Smallest acceptable effective GM_T, metres (the IS Code's 0.15 m,
    /// 2008 Part A 2.2.4)
    #[arg(long, default_value_t = 0.15, value_parser = super::values::non_negative)]
    pub gmt_min: f64,
    /// Smallest acceptable effective GM_L, metres [default: GM_L not judged]
    #[arg(long, value_parser = super::values::non_negative)]
    pub gml_min: Option<f64>,
    #[command(flatten)]
    pub output: OutputArgs,
}

pub fn run(args: GmArgs) -> anyhow::Result<Outcome> {
    anyhow::ensure!(
        args.gmt_min.is_finite() && args.gml_min.is_none_or(f64::is_finite),
        "--gmt-min and --gml-min must be finite numbers of metres"
    );
    let loaded = load(&args.vessel)?;
    let vessel = &loaded.vessel;
    let s = stability(vessel).with_context(|| format!("{}", args.vessel.display()))?;
    let h = &s.heights;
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

    let output = GmOutput::new(&vessel.name, &s, args.gmt_min, args.gml_min);
    emit_output(&output, &args.output)?;
    Ok(if output.summary.pass {
        Outcome::Done
    } else {
        Outcome::CheckFailed
    })
}
