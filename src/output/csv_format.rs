use super::{Cell, Exporter, Report, format_number};
use std::io::Write;

/// CSV: the report's CSV table (else its first table), one header row, numbers in full precision.
pub struct CsvExporter;

impl Exporter for CsvExporter {
    fn write(&self, report: &Report, out: &mut dyn Write) -> std::io::Result<()> {
        let Some(table) = report.csv.as_ref().or(report.tables.first()) else {
            return Ok(());
        };
        let mut w = csv::Writer::from_writer(out);
        w.write_record(&table.columns).map_err(io_error)?;
        for row in &table.rows {
            w.write_record(row.iter().map(|c| match c {
                Cell::Number(v) => format_number(*v, None),
                Cell::Integer(i) => i.to_string(),
                Cell::Text(s) => s.clone(),
                Cell::Bool(b) => b.to_string(),
                Cell::Empty => String::new(),
            }))
            .map_err(io_error)?;
        }
        w.flush()
    }
}

/// The I/O error inside a CSV error, kept whole so that a closed pipe is still
/// recognised as one.
fn io_error(e: csv::Error) -> std::io::Error {
    match e.into_kind() {
        csv::ErrorKind::Io(e) => e,
        other => std::io::Error::other(format!("{other:?}")),
    }
}
