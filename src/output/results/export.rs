//! `hydro export`'s result: the files written and what each holds.
//!
//! What `hydro export --to wamit` would write for the box barge, decided from
//! plain data before any file is touched: the `.hst` among them reads back as
//! the G it was written from.
//!
//! ```
//! use hydro::input::hydrodynamic::wamit::{dimensional_restoring, parse_hst};
//! use hydro::input::vessel_file::load_vessel;
//! use hydro::output::results::export::ExportOutput;
//! use hydro::output::wamit_export::{ExportSource, Writer, wamit_export};
//! use hydro::physics::hydrostatics::restoring::restoring_matrix;
//! use std::path::Path;
//!
//! let loaded = load_vessel(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/vessels/box-barge.toml"))).unwrap();
//! let g = restoring_matrix(&loaded.vessel).unwrap();
//! let plan = wamit_export(
//!     &ExportSource { loaded: &loaded, restoring: &g, mass_matrix: None, mesh: None, carried: &toml::Table::new(), tank_meshes: &[], excitation: None, haskind: None, writer: Writer::Export, left_by_earlier: &[], depth: f64::INFINITY, about: nalgebra::Vector3::zeros() },
//!     Path::new("out/barge"),
//! );
//! let hst = plan.files.iter().find(|f| f.path.extension().is_some_and(|e| e == "hst")).unwrap();
//! let env = loaded.vessel.environment;
//! let read = parse_hst(&hst.path, std::str::from_utf8(&hst.bytes).unwrap()).unwrap();
//! let back = dimensional_restoring(&read, env.rho, env.g, 1.0);
//! assert!((back - g).norm() <= 1e-6 * g.norm());
//! let json = serde_json::to_value(ExportOutput::new(&loaded.vessel.name, &plan)).unwrap();
//! assert_eq!(json["files"].as_array().unwrap().len(), plan.files.len());
//! ```

use crate::output::Table;
use crate::output::results::CommandOutput;
use crate::output::wamit_export::ExportPlan;
use schemars::JsonSchema;
use serde::Serialize;

/// What `hydro export` prints.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct ExportOutput {
    pub vessel: String,
    /// The target format: wamit.
    pub format: String,
    pub files: Vec<ExportedFileRow>,
}

/// One file written.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct ExportedFileRow {
    pub file: String,
    pub contents: String,
}

impl ExportOutput {
    pub fn new(vessel: &str, plan: &ExportPlan) -> ExportOutput {
        ExportOutput {
            vessel: vessel.to_string(),
            format: "wamit".into(),
            files: file_rows(plan),
        }
    }
}

/// The plan's files as the report lists them.
pub fn file_rows(plan: &ExportPlan) -> Vec<ExportedFileRow> {
    plan.files
        .iter()
        .map(|f| ExportedFileRow {
            file: f.path.display().to_string(),
            contents: f.contents.to_string(),
        })
        .collect()
}

impl CommandOutput for ExportOutput {
    fn tables(&self) -> Vec<Table> {
        vec![Table::of_rows(
            format!(
                "{} — exported for WAMIT (BODY → WAMIT axes, ULEN = 1)",
                self.vessel
            ),
            &self.files,
        )]
    }
}
