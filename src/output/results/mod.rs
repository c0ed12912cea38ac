//! The typed result of a command as it is printed: every output column and
//! JSON key named once, with its unit, on a serde type (which also gives the
//! output's JSON Schema, `hydro schema output COMMAND`); the tables are
//! rendered from the same values, through [`CommandOutput`]. One module a
//! command.

pub mod cross_curves;
pub mod export;
pub mod gm;
pub mod periods;
pub mod pretrim;
pub mod response;
pub mod restoring;
pub mod simulate;
pub mod stability;
pub mod trim;

/// A command's typed result: its JSON is the serde form of the type, its
/// tables and CSV are rendered from the same values.
pub trait CommandOutput: serde::Serialize + schemars::JsonSchema {
    /// The tables for people, in order.
    fn tables(&self) -> Vec<crate::output::Table>;

    /// The CSV form, when it is not the first table.
    fn csv(&self) -> Option<crate::output::Table> {
        None
    }

    /// The report the writers print.
    fn report(&self) -> Result<crate::output::Report, serde_json::Error> {
        Ok(crate::output::Report {
            tables: self.tables(),
            csv: self.csv(),
            json: serde_json::to_value(self)?,
        })
    }
}

/// The commands whose output has a schema, by name.
pub const TYPED_COMMANDS: &[&str] = &[
    "cross-curves",
    "export",
    "gm",
    "periods",
    "periods-sweep",
    "response",
    "restoring",
    "trim",
];

/// The JSON Schema of `command`'s output (a name of [`TYPED_COMMANDS`]).
pub fn schema_of(command: &str) -> Option<serde_json::Value> {
    Some(match command {
        "cross-curves" => output_schema::<cross_curves::CrossCurvesOutput>(command),
        "export" => output_schema::<export::ExportOutput>(command),
        "gm" => output_schema::<gm::GmOutput>(command),
        "periods" => output_schema::<periods::PeriodsOutput>(command),
        "periods-sweep" => output_schema::<periods::SweepOutput>("periods --sweep"),
        "pretrim" => output_schema::<pretrim::PretrimOutput>(command),
        "response" => output_schema::<response::ResponseOutput>(command),
        "restoring" => output_schema::<restoring::RestoringOutput>(command),
        "simulate" => output_schema::<simulate::SimulateOutput>(command),
        "stability" => output_schema::<stability::StabilityOutput>(command),
        "trim" => output_schema::<trim::TrimOutput>(command),
        _ => return None,
    })
}

/// The JSON Schema of what a command prints with `--format json`: its typed
/// result `T`, with the two keys every report starts with.
pub fn output_schema<T: schemars::JsonSchema>(command: &str) -> serde_json::Value {
    let mut schema = schemars::schema_for!(T).to_value();
    schema["title"] = format!("hydro {command} output").into();
    if let Some(properties) = schema["properties"].as_object_mut() {
        let mut all = serde_json::Map::new();
        all.insert(
            "hydro_version".into(),
            serde_json::json!({"type": "string", "description": "the hydro that printed it"}),
        );
        all.insert(
            "schema_version".into(),
            serde_json::json!({"type": "integer", "description": "the version of this output's layout"}),
        );
        all.extend(std::mem::take(properties));
        *properties = all;
    }
    if let Some(required) = schema["required"].as_array_mut() {
        required.splice(0..0, ["hydro_version".into(), "schema_version".into()]);
    }
    schema
}
