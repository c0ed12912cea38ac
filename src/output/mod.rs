//! The edges, outbound: a report and the writers that print it as a table, CSV or
//! JSON, one file per format behind the [`Exporter`] trait.
//!
//! ```
//! use hydro::output::{Format, Report, Table, exporter};
//!
//! let mut t = Table::new("heights", &["quantity", "value_m"]);
//! t.push(vec!["GM_T".into(), 3.1666666666666665.into()]);
//! t.push(vec!["round-off".into(), 1e-17.into()]);
//! let report = Report::new(vec![t], serde_json::json!({"GM_T_m": 3.1666666666666665}))
//!     .finished();
//! let mut csv = Vec::new();
//! exporter(Format::Csv, None).write(&report, &mut csv).unwrap();
//! // Units in the header, shortest round-trip digits, round-off as 0.
//! assert_eq!(String::from_utf8(csv).unwrap(), "quantity,value_m\nGM_T,3.1666666666666665\nround-off,0\n");
//! assert_eq!(report.json["schema_version"], hydro::output::SCHEMA_VERSION);
//! ```

mod csv_format;
pub mod curves_of_form;
pub mod file_write;
pub mod gz_plot;
mod json_format;
pub mod plot;
pub mod polar_plot;
pub mod results;
mod table_format;
pub mod wamit_export;
pub mod wamit_files;

use std::io::Write;

/// One cell of a table.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    Number(f64),
    Integer(i64),
    Text(String),
    Bool(bool),
    Empty,
}

impl From<f64> for Cell {
    fn from(v: f64) -> Self {
        Cell::Number(v)
    }
}
impl From<&str> for Cell {
    fn from(v: &str) -> Self {
        Cell::Text(v.to_string())
    }
}
impl From<String> for Cell {
    fn from(v: String) -> Self {
        Cell::Text(v)
    }
}
impl From<bool> for Cell {
    fn from(v: bool) -> Self {
        Cell::Bool(v)
    }
}
impl From<Option<f64>> for Cell {
    fn from(v: Option<f64>) -> Self {
        v.map_or(Cell::Empty, Cell::Number)
    }
}

/// A table whose column names carry their units (`GM_T_m`).
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub title: String,
    pub columns: Vec<String>,
    pub rows: Vec<Vec<Cell>>,
}

impl Table {
    pub fn new(title: impl Into<String>, columns: &[&str]) -> Self {
        Table {
            title: title.into(),
            columns: columns.iter().map(|c| c.to_string()).collect(),
            rows: vec![],
        }
    }
    pub fn push(&mut self, row: Vec<Cell>) {
        debug_assert_eq!(row.len(), self.columns.len());
        self.rows.push(row);
    }

    /// A table of typed rows: one column a field, named as the row type's
    /// serde names them (the JSON keys), so that names and units are written
    /// once, on the type. A number is a `Number` (an integer an `Integer`), a
    /// string `Text`, `None` an empty cell.
    pub fn of_rows<T: serde::Serialize>(title: impl Into<String>, rows: &[T]) -> Table {
        let objects: Vec<serde_json::Map<String, serde_json::Value>> = rows
            .iter()
            .map(|r| match serde_json::to_value(r) {
                Ok(serde_json::Value::Object(o)) => o,
                _ => serde_json::Map::new(),
            })
            .collect();
        let columns: Vec<String> = objects
            .first()
            .map(|o| o.keys().cloned().collect())
            .unwrap_or_default();
        let cell = |v: Option<&serde_json::Value>| match v {
            // A float stays a float (2.0 is not an integer to serde_json).
            Some(serde_json::Value::Number(n)) => match n.as_i64() {
                Some(i) => Cell::Integer(i),
                None => Cell::Number(n.as_f64().unwrap_or(f64::NAN)),
            },
            Some(serde_json::Value::String(s)) => Cell::Text(s.clone()),
            Some(serde_json::Value::Bool(b)) => Cell::Bool(*b),
            _ => Cell::Empty,
        };
        Table {
            title: title.into(),
            rows: objects
                .iter()
                .map(|o| columns.iter().map(|c| cell(o.get(c))).collect())
                .collect(),
            columns,
        }
    }

    /// The (x, y) numbers of two columns, row by row, rows where either cell
    /// is not a number left out; `None` when a column is not in the table.
    pub fn column_pairs(&self, x: &str, y: &str) -> Option<Vec<(f64, f64)>> {
        let index = |name: &str| self.columns.iter().position(|c| c == name);
        let (xi, yi) = (index(x)?, index(y)?);
        let value = |row: &[Cell], k: usize| match row.get(k) {
            Some(Cell::Number(v)) => Some(*v),
            Some(Cell::Integer(i)) => Some(*i as f64),
            _ => None,
        };
        Some(
            self.rows
                .iter()
                .filter_map(|r| Some((value(r, xi)?, value(r, yi)?)))
                .collect(),
        )
    }

    /// The rows as JSON objects keyed by the column names (the CSV header), so
    /// that the JSON and CSV forms name each value alike.
    pub fn rows_json(&self) -> Vec<serde_json::Value> {
        self.rows
            .iter()
            .map(|row| {
                let object: serde_json::Map<String, serde_json::Value> = self
                    .columns
                    .iter()
                    .zip(row)
                    .map(|(c, cell)| (c.clone(), cell_json(cell)))
                    .collect();
                serde_json::Value::Object(object)
            })
            .collect()
    }
}

fn cell_json(cell: &Cell) -> serde_json::Value {
    match cell {
        Cell::Number(v) => serde_json::json!(v),
        Cell::Integer(i) => serde_json::json!(i),
        Cell::Text(s) => serde_json::json!(s),
        Cell::Bool(b) => serde_json::json!(b),
        Cell::Empty => serde_json::Value::Null,
    }
}

/// What a subcommand hands to a writer: tables for people (the first one is also
/// the CSV form) and one JSON object for programs.
#[derive(Debug, Clone, PartialEq)]
pub struct Report {
    pub tables: Vec<Table>,
    /// The CSV form when it differs from the first table (one header row always).
    pub csv: Option<Table>,
    pub json: serde_json::Value,
}

impl Report {
    /// A report whose CSV form is its first table.
    pub fn new(tables: Vec<Table>, json: serde_json::Value) -> Report {
        Report {
            tables,
            csv: None,
            json,
        }
    }

    /// The report as printed: values below 1e-12 of their scale are round-off
    /// and become 0 (so do −0s), in tables per column, in JSON per array or
    /// object of numbers; the JSON object starts with `hydro_version` and
    /// `schema_version`.
    pub fn finished(mut self) -> Report {
        for t in self.tables.iter_mut().chain(self.csv.as_mut()) {
            for c in 0..t.columns.len() {
                let scale = t
                    .rows
                    .iter()
                    .filter_map(|r| match r.get(c) {
                        Some(Cell::Number(v)) if v.is_finite() => Some(v.abs()),
                        _ => None,
                    })
                    .fold(0.0, f64::max);
                for r in &mut t.rows {
                    if let Some(Cell::Number(v)) = r.get_mut(c) {
                        *v = tidy_number(*v, scale);
                    }
                }
            }
        }
        tidy_json(&mut self.json);
        let mut object = serde_json::Map::new();
        object.insert("hydro_version".into(), env!("CARGO_PKG_VERSION").into());
        object.insert("schema_version".into(), SCHEMA_VERSION.into());
        match std::mem::take(&mut self.json) {
            serde_json::Value::Object(m) => object.extend(m),
            other => {
                object.insert("result".into(), other);
            }
        }
        self.json = serde_json::Value::Object(object);
        self
    }

    /// The first non-finite number anywhere in the report, if any: a result must
    /// never print NaN or inf.
    pub fn first_non_finite(&self) -> Option<String> {
        for t in self.tables.iter().chain(&self.csv) {
            for row in &t.rows {
                for (c, cell) in row.iter().enumerate() {
                    if let Cell::Number(v) = cell
                        && !v.is_finite()
                    {
                        return Some(format!("{} in table '{}'", t.columns[c], t.title));
                    }
                }
            }
        }
        None
    }

    /// Why the report cannot be given, if a number in it is not finite: the
    /// one-line message of every front, naming `file` (the input it came
    /// from) when known.
    pub fn non_finite_message(&self, file: Option<&str>) -> Option<String> {
        self.first_non_finite().map(|place| {
            format!(
                "{}the result is not a finite number ({place}); check the file's data for extreme values",
                file.map_or_else(String::new, |f| format!("{f}: "))
            )
        })
    }
}

/// The version of the JSON output's layout (`docs/output-format.md`): raised
/// when a key is renamed or removed.
pub const SCHEMA_VERSION: u32 = 2;

/// 0 for round-off: |v| below 1e-12 of `scale`, and −0.
fn tidy_number(v: f64, scale: f64) -> f64 {
    if v.is_finite() && v.abs() <= 1e-12 * scale {
        0.0
    } else {
        v + 0.0
    }
}

/// [`tidy_number`] over JSON: the scale of a number is the largest magnitude
/// among its sibling numbers (of its object, or of its array of numbers; a
/// matrix: the whole matrix).
fn tidy_json(v: &mut serde_json::Value) {
    use serde_json::Value;
    fn numeric(v: &Value) -> bool {
        match v {
            Value::Number(_) => true,
            Value::Array(a) => a.iter().all(numeric),
            _ => false,
        }
    }
    fn largest(v: &Value) -> f64 {
        match v {
            Value::Number(n) => n.as_f64().map_or(0.0, f64::abs),
            Value::Array(a) => a.iter().map(largest).fold(0.0, f64::max),
            _ => 0.0,
        }
    }
    fn apply(v: &mut Value, scale: f64) {
        match v {
            // Integers (counts, indices) are exact already.
            Value::Number(n) if n.is_f64() => {
                let t = tidy_number(n.as_f64().unwrap_or(0.0), scale);
                if let Some(m) = serde_json::Number::from_f64(t) {
                    *n = m;
                }
            }
            Value::Array(a) => a.iter_mut().for_each(|x| apply(x, scale)),
            _ => {}
        }
    }
    if numeric(v) {
        let scale = largest(v);
        apply(v, scale);
        return;
    }
    match v {
        Value::Object(m) => {
            let scale = m
                .values()
                .filter(|x| x.is_number())
                .map(largest)
                .fold(0.0, f64::max);
            for x in m.values_mut() {
                if x.is_number() {
                    apply(x, scale);
                } else {
                    tidy_json(x);
                }
            }
        }
        Value::Array(a) => a.iter_mut().for_each(tidy_json),
        _ => {}
    }
}

/// The output formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    Table,
    Csv,
    Json,
}

/// A writer for one output format.
pub trait Exporter {
    fn write(&self, report: &Report, out: &mut dyn Write) -> std::io::Result<()>;
}

/// The writer for a format. `width`: the terminal's columns, when the table
/// goes to one (a table wider than that is printed one row at a time, a
/// `column  value` line each); `None` when piped (plain, whatever its width).
pub fn exporter(format: Format, width: Option<usize>) -> Box<dyn Exporter> {
    match format {
        Format::Table => Box::new(table_format::TableExporter { width }),
        Format::Csv => Box::new(csv_format::CsvExporter),
        Format::Json => Box::new(json_format::JsonExporter),
    }
}

/// A number in a heading or message: seven significant digits, as the tables
/// print it, round-off below 1e-12 (in SI units) and −0 as 0.
pub fn number_text(v: f64) -> String {
    format_number(tidy_number(v, 1.0), Some(7))
}

/// Numbers as text for tables and CSV: shortest round-trip form for CSV, a
/// fixed number of significant digits for people.
pub(crate) fn format_number(v: f64, significant: Option<usize>) -> String {
    // An empty float sum is −0 in Rust; a report shows it as 0.
    let v = v + 0.0;
    match significant {
        // Shortest round-trip digits; very small or large magnitudes in
        // exponent form (1.17e-20, not twenty zeros).
        None if v != 0.0 && !(1e-5..1e16).contains(&v.abs()) => format!("{v:e}"),
        None => format!("{v}"),
        Some(s) => {
            if v == 0.0 {
                return "0".into();
            }
            let magnitude = v.abs().log10().floor() as i32;
            if (-4..9).contains(&magnitude) {
                let decimals = (s as i32 - 1 - magnitude).max(0) as usize;
                format!("{v:.decimals$}")
            } else {
                format!("{v:.prec$e}", prec = s - 1)
            }
        }
    }
}

#[cfg(test)]
mod number_tests {
    use super::format_number;

    #[test]
    fn csv_numbers_round_trip_and_tiny_ones_take_an_exponent() {
        for v in [
            1.17e-20, -3.4e-9, 2.5e17, 0.1, 123.456, 1e-5, 9.99e15, 0.0, -0.0,
        ] {
            let text = format_number(v, None);
            assert_eq!(text.parse::<f64>().unwrap(), v + 0.0, "{text}");
            assert!(text.len() <= 24, "{text}");
        }
        assert_eq!(format_number(1.17e-20, None), "1.17e-20");
        assert_eq!(format_number(0.25, None), "0.25");
        assert_eq!(format_number(-0.0, None), "0");
    }
}
