//! The typed result of a command as it is printed: every output column and
//! JSON key named once, with its unit, on a serde type (which also gives the
//! output's JSON Schema, `hydro schema output COMMAND`); the tables are
//! rendered from the same values, through [`CommandOutput`]. One module a
//! command.
//!
//! Keys carry their unit, and the tables of `quantity, value, unit` rows split
//! them back; every output has its schema:
//!
//! ```
//! use hydro::output::results::{TYPED_COMMANDS, quantity_and_unit, schema_of};
//!
//! assert_eq!(quantity_and_unit("area_0_30_m_rad"), ("area_0_30", "m_rad"));
//! assert_eq!(quantity_and_unit("GZ_max_m"), ("GZ_max", "m"));
//! assert_eq!(quantity_and_unit("zeta"), ("zeta", "1"));
//! for command in TYPED_COMMANDS {
//!     assert!(schema_of(command).is_some(), "{command}");
//! }
//! assert!(schema_of("no-such-command").is_none());
//! ```

pub mod bem;
pub mod cross_curves;
pub mod damage;
pub mod export;
pub mod gm;
pub mod hull;
pub mod motions;
pub mod operability;
pub mod periods;
pub mod pretrim;
pub mod rao;
pub mod response;
pub mod restoring;
pub mod simulate;
pub mod spectrum;
pub mod stability;
pub mod strength;
pub mod tanks;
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

    /// The report the writer of `format` prints: the tables always (every
    /// format's numbers are checked finite on them), the CSV form for CSV
    /// and JSON, the JSON for JSON only, so that a table of a long time
    /// series' summary does not render the series twice.
    fn report(
        &self,
        format: crate::output::Format,
    ) -> Result<crate::output::Report, serde_json::Error> {
        use crate::output::Format;
        Ok(crate::output::Report {
            tables: self.tables(),
            csv: if format == Format::Table {
                None
            } else {
                self.csv()
            },
            json: if format == Format::Json {
                serde_json::to_value(self)?
            } else {
                serde_json::Value::Null
            },
        })
    }
}

/// Heave (m, down), roll and pitch (°): an attitude as every output gives it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, schemars::JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct Attitude {
    pub z_m: f64,
    pub phi_deg: f64,
    pub theta_deg: f64,
}

/// The commands whose output has a schema, by name.
pub const TYPED_COMMANDS: &[&str] = &[
    "bem",
    "cross-curves",
    "damage",
    "export",
    "gm",
    "hull",
    "hull-drafts",
    "motions",
    "operability",
    "periods",
    "periods-sweep",
    "pretrim",
    "rao",
    "response",
    "restoring",
    "simulate",
    "spectrum",
    "stability",
    "strength",
    "tanks",
    "trim",
];

/// The JSON Schema of `command`'s output (a name of [`TYPED_COMMANDS`]).
pub fn schema_of(command: &str) -> Option<serde_json::Value> {
    Some(match command {
        "bem" => output_schema::<bem::BemOutput>(command),
        "cross-curves" => output_schema::<cross_curves::CrossCurvesOutput>(command),
        "damage" => output_schema::<damage::DamageOutput>(command),
        "export" => output_schema::<export::ExportOutput>(command),
        "gm" => output_schema::<gm::GmOutput>(command),
        "hull" => output_schema::<hull::HullOutput>(command),
        "hull-drafts" => output_schema::<hull::HullTableOutput>("hull --drafts"),
        "motions" => output_schema::<motions::MotionsOutput>(command),
        "operability" => output_schema::<operability::OperabilityOutput>(command),
        "periods" => output_schema::<periods::PeriodsOutput>(command),
        "periods-sweep" => output_schema::<periods::SweepOutput>("periods --sweep"),
        "pretrim" => output_schema::<pretrim::PretrimOutput>(command),
        "rao" => output_schema::<rao::RaoOutput>(command),
        "response" => output_schema::<response::ResponseOutput>(command),
        "restoring" => output_schema::<restoring::RestoringOutput>(command),
        "simulate" => output_schema::<simulate::SimulateOutput>(command),
        "spectrum" => output_schema::<spectrum::SpectrumOutput>(command),
        "stability" => output_schema::<stability::StabilityOutput>(command),
        "strength" => output_schema::<strength::StrengthOutput>(command),
        "tanks" => output_schema::<tanks::TanksOutput>(command),
        "trim" => output_schema::<trim::TrimOutput>(command),
        _ => return None,
    })
}

/// The JSON Schema of what a command prints with `--format json`: its typed
/// result `T`, with the two keys every report starts with.
pub fn output_schema<T: schemars::JsonSchema>(command: &str) -> serde_json::Value {
    // The serialize contract: a key that may be left out (serde's
    // `skip_serializing_if`) is optional, an `Option` always written (as
    // `null` when absent) is required.
    let mut schema = schemars::generate::SchemaSettings::default()
        .for_serialize()
        .into_generator()
        .into_root_schema_for::<T>()
        .to_value();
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

/// The keys of an output's JSON as `docs/output-format.md` lists them, from
/// its schema: keys in order; `key?` may be absent, `key{…}` is an object with
/// those keys, `key[…]` an array of objects with those keys, `key[]` an array
/// of numbers, strings or arrays; a key with `<…>` stands for one key per
/// tank, pump or swept value. Of alternatives (a mode or its error), the first.
pub fn key_line(schema: &serde_json::Value) -> String {
    use serde_json::Value;
    fn resolve<'a>(root: &'a Value, s: &'a Value) -> &'a Value {
        if let Some(name) = s["$ref"].as_str().and_then(|r| r.strip_prefix("#/$defs/")) {
            return resolve(root, &root["$defs"][name]);
        }
        if let Some(first) = s["anyOf"]
            .as_array()
            .and_then(|a| a.iter().find(|x| x["type"] != "null"))
        {
            return resolve(root, first);
        }
        s
    }
    fn is_array(s: &Value) -> bool {
        s["type"] == "array"
            || s["type"]
                .as_array()
                .is_some_and(|t| t.iter().any(|x| x == "array"))
    }
    fn keys(root: &Value, object: &Value) -> Vec<String> {
        let required: Vec<&str> = object["required"]
            .as_array()
            .map(|r| r.iter().filter_map(Value::as_str).collect())
            .unwrap_or_default();
        let Some(properties) = object["properties"].as_object() else {
            return vec![];
        };
        properties
            .iter()
            .map(|(name, property)| {
                let p = resolve(root, property);
                let shape = if p["properties"].is_object() {
                    format!("{{{}}}", keys(root, p).join(" "))
                } else if is_array(p) {
                    let items = resolve(root, &p["items"]);
                    if items["properties"].is_object() {
                        format!("[{}]", keys(root, items).join(" "))
                    } else {
                        "[]".into()
                    }
                } else {
                    String::new()
                };
                let optional = if required.contains(&name.as_str()) || name.contains('<') {
                    ""
                } else {
                    "?"
                };
                format!("{name}{shape}{optional}")
            })
            .collect()
    }
    keys(schema, schema).join(" ")
}

/// The schema of keys that stand for one key each of a tank, a pump or a
/// swept value (`V_<tank>_m3`): a placeholder property per pattern, in
/// order, for [`key_line`], and the pattern itself for validators.
pub fn pattern_keys(patterns: &[(&str, &str)]) -> schemars::Schema {
    let mut properties = serde_json::Map::new();
    let mut pattern_properties = serde_json::Map::new();
    for (placeholder, pattern) in patterns {
        properties.insert(
            (*placeholder).into(),
            serde_json::json!({"description": format!("one key of the form {placeholder}")}),
        );
        pattern_properties.insert((*pattern).into(), serde_json::json!({}));
    }
    let mut schema = schemars::Schema::default();
    schema.insert("type".into(), "object".into());
    schema.insert("properties".into(), properties.into());
    schema.insert("patternProperties".into(), pattern_properties.into());
    schema
}

/// A key of a quantity with its unit split in two (`area_0_30_m_rad` →
/// `area_0_30`, `m_rad`; `GZ_max_m` → `GZ_max`, `m`), for tables of
/// `quantity, value, unit` rows rendered from a typed summary; a key without
/// a unit is a ratio, `1`.
pub fn quantity_and_unit(key: &str) -> (&str, &str) {
    [
        "_m2_per_s4",
        "_m2_per_s2",
        "_m2_per_s",
        "_m_rad",
        "_deg",
        "_kN_per_m",
        "_kN_m",
        "_kN",
        "_N_per_m",
        "_N_m",
        "_pct",
        "_kg",
        "_m4",
        "_m3",
        "_m2",
        "_t",
        "_N",
        "_m",
        "_s",
    ]
    .iter()
    .find_map(|u| key.strip_suffix(u).map(|q| (q, &u[1..])))
    .unwrap_or((key, "1"))
}

/// `quantity, value, unit` rows of every number of a typed summary, in its
/// keys' order (`null` an empty cell).
pub fn quantity_table(title: String, summary: &impl serde::Serialize) -> crate::output::Table {
    let mut table = crate::output::Table::new(title, &["quantity", "value", "unit"]);
    if let Ok(serde_json::Value::Object(values)) = serde_json::to_value(summary) {
        for (key, value) in &values {
            let (quantity, unit) = quantity_and_unit(key);
            table.push(vec![quantity.into(), value.as_f64().into(), unit.into()]);
        }
    }
    table
}

#[cfg(test)]
mod tests {
    use super::quantity_and_unit;

    #[test]
    fn keys_split_at_their_unit() {
        assert_eq!(quantity_and_unit("area_0_30_m_rad"), ("area_0_30", "m_rad"));
        assert_eq!(quantity_and_unit("displacement_t"), ("displacement", "t"));
        assert_eq!(quantity_and_unit("GZ_max_m"), ("GZ_max", "m"));
        assert_eq!(quantity_and_unit("theta0_deg"), ("theta0", "deg"));
        assert_eq!(quantity_and_unit("roll_period_s"), ("roll_period", "s"));
        assert_eq!(quantity_and_unit("I_T_m4"), ("I_T", "m4"));
        assert_eq!(quantity_and_unit("volume_spread"), ("volume_spread", "1"));
    }
}
