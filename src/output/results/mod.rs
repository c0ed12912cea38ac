//! The typed result of a command as it is printed: every output column and
//! JSON key named once, with its unit, on a serde type (which also gives the
//! output's JSON Schema, `hydro schema output COMMAND`); the tables are
//! rendered from the same values. One module a command (so far `gm` and `trim`; the
//! others still build their report in `cmd/`, issue 21).

pub mod gm;
pub mod trim;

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
