//! `hydro schema`: the JSON Schema of the vessel or scenario file, generated
//! from the readers' own types, for editors (Taplo, VS Code) and validators.

use super::{Outcome, print_text};
use clap::{Args, ValueEnum};

#[derive(Clone, Copy, ValueEnum)]
pub enum Document {
    /// A vessel file (`docs/vessel-format.md`)
    Vessel,
    /// A pretrimming scenario (`docs/scenario-format.md`)
    Scenario,
}

#[derive(Args)]
pub struct SchemaArgs {
    /// Which file's schema
    #[arg(value_enum)]
    pub document: Document,
}

pub fn run(args: SchemaArgs) -> anyhow::Result<Outcome> {
    let schema = match args.document {
        Document::Vessel => hydro::input::vessel_file::schema::json_schema(),
        Document::Scenario => hydro::input::scenario::json_schema(),
    };
    print_text(&format!("{}\n", serde_json::to_string_pretty(&schema)?))?;
    Ok(Outcome::Done)
}
