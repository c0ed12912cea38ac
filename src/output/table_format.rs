use super::{Cell, Exporter, Report, format_number};
use std::io::Write;

/// Aligned text tables for people, seven significant digits.
pub struct TableExporter;

fn text(cell: &Cell) -> String {
    match cell {
        Cell::Number(v) => format_number(*v, Some(7)),
        Cell::Integer(i) => i.to_string(),
        Cell::Text(s) => s.clone(),
        Cell::Bool(true) => "yes".into(),
        Cell::Bool(false) => "no".into(),
        Cell::Empty => "-".into(),
    }
}

impl Exporter for TableExporter {
    fn write(&self, report: &Report, out: &mut dyn Write) -> std::io::Result<()> {
        for (n, table) in report.tables.iter().enumerate() {
            if n > 0 {
                writeln!(out)?;
            }
            writeln!(out, "{}", table.title)?;
            let cells: Vec<Vec<String>> = table
                .rows
                .iter()
                .map(|r| r.iter().map(text).collect())
                .collect();
            let widths: Vec<usize> = (0..table.columns.len())
                .map(|c| {
                    cells
                        .iter()
                        .map(|r| r[c].chars().count())
                        .chain([table.columns[c].chars().count()])
                        .max()
                        .unwrap_or(0)
                })
                .collect();
            let line = |items: &[String]| -> String {
                items
                    .iter()
                    .zip(&widths)
                    .enumerate()
                    .map(|(c, (s, w))| {
                        if c == 0 {
                            format!("{s:<w$}")
                        } else {
                            format!("{s:>w$}")
                        }
                    })
                    .collect::<Vec<_>>()
                    .join("  ")
                    .trim_end()
                    .to_string()
            };
            writeln!(out, "{}", line(&table.columns))?;
            for r in &cells {
                writeln!(out, "{}", line(r))?;
            }
        }
        Ok(())
    }
}
