//! `hydro schema`: the JSON Schema of the vessel or scenario file, generated
//! from the readers' own types, for editors (Taplo, VS Code) and validators;
//! and of a command's JSON output, from its typed result.

use super::{Outcome, print_text};
use clap::{Args, ValueEnum};

#[derive(Clone, Copy, ValueEnum)]
pub enum Document {
    /// A vessel file (`docs/vessel-format.md`)
    Vessel,
    /// A pretrimming scenario (`docs/scenario-format.md`)
    Scenario,
    /// What a command prints with `--format json` (`hydro schema output trim`)
    Output,
}

/// Commands whose output is a typed result (the others follow, issue 21).
#[derive(Clone, Copy, ValueEnum)]
pub enum TypedCommand {
    Gm,
    Trim,
}

#[derive(Args)]
pub struct SchemaArgs {
    /// Which file's schema
    #[arg(value_enum)]
    pub document: Document,
    /// With `output`: the command whose output
    #[arg(value_enum)]
    pub command: Option<TypedCommand>,
}

pub fn run(args: SchemaArgs) -> anyhow::Result<Outcome> {
    let schema = match (args.document, args.command) {
        (Document::Vessel, None) => hydro::input::vessel_file::schema::json_schema(),
        (Document::Scenario, None) => hydro::input::scenario::json_schema(),
        (Document::Output, Some(command)) => {
            use hydro::output::results::{gm::GmOutput, output_schema, trim::TrimOutput};
            match command {
                TypedCommand::Gm => output_schema::<GmOutput>("gm"),
                TypedCommand::Trim => output_schema::<TrimOutput>("trim"),
            }
        }
        (Document::Output, None) => {
            anyhow::bail!("schema output: expected the command whose output, one of: gm, trim")
        }
        (_, Some(_)) => anyhow::bail!(
            "schema: a command is named only after `output` (hydro schema output trim)"
        ),
    };
    print_text(&format!("{}\n", serde_json::to_string_pretty(&schema)?))?;
    Ok(Outcome::Done)
}
