//! `hydro export`'s result: the files written and what each holds.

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
            files: plan
                .files
                .iter()
                .map(|f| ExportedFileRow {
                    file: f.path.display().to_string(),
                    contents: f.contents.to_string(),
                })
                .collect(),
        }
    }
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
