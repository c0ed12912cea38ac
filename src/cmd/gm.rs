//! `hydro gm`: metacentric heights and the stability criteria.

use super::{Outcome, OutputArgs, emit_output, load, notify};
use clap::Args;
use hydro::ops::gm::{GmRequest, gm};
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
    let loaded = load(&args.vessel)?;
    let request = GmRequest {
        gmt_min: args.gmt_min,
        gml_min: args.gml_min,
    };
    let reply = gm(&loaded, &request)?;
    notify(&reply.notices);
    emit_output(&reply.output, &args.output)?;
    Ok(if reply.check_failed {
        Outcome::CheckFailed
    } else {
        Outcome::Done
    })
}
