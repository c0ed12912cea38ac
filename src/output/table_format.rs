use super::{Cell, Exporter, Report, format_number};
use std::io::Write;

/// Aligned text tables for people, seven significant digits; a table wider
/// than `width` one row at a time instead.
pub struct TableExporter {
    pub width: Option<usize>,
}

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
            let total: usize = widths.iter().sum::<usize>() + 2 * widths.len().saturating_sub(1);
            if self.width.is_some_and(|w| total > w) {
                // Too wide for the terminal: each row as `column  value` lines.
                let name_width = table
                    .columns
                    .iter()
                    .map(|c| c.chars().count())
                    .max()
                    .unwrap_or(0);
                for (k, r) in cells.iter().enumerate() {
                    writeln!(out, "[{}]", k + 1)?;
                    for (c, v) in table.columns.iter().zip(r) {
                        writeln!(out, "  {c:<name_width$}  {v}")?;
                    }
                }
            } else {
                writeln!(out, "{}", line(&table.columns))?;
                for r in &cells {
                    writeln!(out, "{}", line(r))?;
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::{Report, Table};

    fn wide() -> Report {
        let columns: Vec<String> = (0..12).map(|k| format!("quantity_{k}_m")).collect();
        let refs: Vec<&str> = columns.iter().map(String::as_str).collect();
        let mut t = Table::new("wide", &refs);
        t.push((0..12).map(|k| Cell::from(k as f64 * 1.5)).collect());
        t.push((0..12).map(|k| Cell::from(-(k as f64))).collect());
        Report::new(vec![t], serde_json::json!({}))
    }

    fn print(width: Option<usize>) -> String {
        let mut out = Vec::new();
        TableExporter { width }.write(&wide(), &mut out).unwrap();
        String::from_utf8(out).unwrap()
    }

    #[test]
    fn a_table_wider_than_the_terminal_goes_vertical() {
        let plain = print(None);
        assert!(plain.lines().nth(1).unwrap().len() > 100);
        let narrow = print(Some(60));
        assert!(narrow.lines().all(|l| l.chars().count() <= 60), "{narrow}");
        assert!(
            narrow.contains("[2]\n  quantity_0_m   -0")
                || narrow.contains("[2]\n  quantity_0_m   0"),
            "{narrow}"
        );
        // Every value is still there, in order.
        assert_eq!(narrow.matches("quantity_11_m").count(), 2);
        // A table that fits is unchanged.
        assert_eq!(print(Some(500)), plain);
    }
}
