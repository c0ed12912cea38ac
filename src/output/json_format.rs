use super::{Exporter, Report};
use std::io::Write;

/// JSON: the report's object, pretty-printed, one trailing newline.
pub struct JsonExporter;

impl Exporter for JsonExporter {
    fn write(&self, report: &Report, out: &mut dyn Write) -> std::io::Result<()> {
        serde_json::to_writer_pretty(&mut *out, &report.json)?;
        writeln!(out)
    }
}
