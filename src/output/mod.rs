//! The edges, outbound: a report and the writers that print it as a table, CSV or
//! JSON, one file per format behind the [`Exporter`] trait.

mod csv_format;
pub mod gz_plot;
mod json_format;
pub mod plot;
mod table_format;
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

/// The writer for a format.
pub fn exporter(format: Format) -> Box<dyn Exporter> {
    match format {
        Format::Table => Box::new(table_format::TableExporter),
        Format::Csv => Box::new(csv_format::CsvExporter),
        Format::Json => Box::new(json_format::JsonExporter),
    }
}

/// Numbers as text for tables and CSV: shortest round-trip form for CSV, a
/// fixed number of significant digits for people.
pub(crate) fn format_number(v: f64, significant: Option<usize>) -> String {
    // An empty float sum is −0 in Rust; a report shows it as 0.
    let v = v + 0.0;
    match significant {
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
