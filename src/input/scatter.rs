//! A wave scatter diagram as a CSV table (docs/operability.md): `#` lines
//! are comments; the first row is `Hs_m/Tp_s` (or `Hs_m/Tz_s`) and the
//! periods, each following row an Hs and the probability (or count) of each
//! period; an empty cell is 0.
//!
//! ```
//! use hydro::input::scatter::{PeriodKind, parse_scatter};
//! use std::path::Path;
//!
//! let text = "# two heights, two periods\nHs_m/Tp_s,8,10\n1,0.2,0.3\n3,0.4,\n";
//! let d = parse_scatter(Path::new("s.csv"), text).unwrap();
//! assert_eq!(d.kind, PeriodKind::Peak);
//! assert_eq!(d.cells(), vec![(1.0, 8.0, 0.2), (1.0, 10.0, 0.3), (3.0, 8.0, 0.4)]);
//! ```

use super::{InputError, finite_number};
use std::path::Path;

/// Which period a diagram's columns are.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PeriodKind {
    /// T_p (s).
    Peak,
    /// T_z (s).
    ZeroCrossing,
}

/// A scatter diagram: Hs (m) by row, periods (s) by column.
#[derive(Debug, Clone, PartialEq)]
pub struct ScatterDiagram {
    pub kind: PeriodKind,
    pub hs: Vec<f64>,
    pub periods: Vec<f64>,
    /// `probability[row][column]`, ≥ 0.
    pub probability: Vec<Vec<f64>>,
}

impl ScatterDiagram {
    /// (Hs, period, probability) of every cell with a probability above 0,
    /// row by row.
    pub fn cells(&self) -> Vec<(f64, f64, f64)> {
        let mut cells = Vec::new();
        for (hs, row) in self.hs.iter().zip(&self.probability) {
            for (t, p) in self.periods.iter().zip(row) {
                if *p > 0.0 {
                    cells.push((*hs, *t, *p));
                }
            }
        }
        cells
    }
}

/// Rows and columns a diagram may have (its cells are each a sea state).
pub const MOST_ROWS: usize = 500;

/// Reads a scatter diagram file.
pub fn read_scatter(path: &Path) -> Result<ScatterDiagram, InputError> {
    use crate::input::file_access::{SizeLimit, read_table_text};
    parse_scatter(path, &read_table_text(path, SizeLimit::Document)?)
}

/// A number of a cell: finite, else an error naming its line.
fn number(path: &Path, line: usize, text: &str, what: &str) -> Result<f64, InputError> {
    finite_number(text.trim().as_bytes()).ok_or_else(|| {
        InputError::new(
            path,
            format!("{what}: expected a number, got '{}'", text.trim()),
        )
        .at_line(line)
    })
}

/// The header row: what the columns are, and the periods.
fn parse_header(
    path: &Path,
    header_line: usize,
    header: &str,
) -> Result<(PeriodKind, Vec<f64>), InputError> {
    let mut cells = header.split(',');
    let corner = cells.next().unwrap_or("").trim().replace('\\', "/");
    let kind = match corner.as_str() {
        "Hs_m/Tp_s" => PeriodKind::Peak,
        "Hs_m/Tz_s" => PeriodKind::ZeroCrossing,
        other => {
            return Err(InputError::new(
                path,
                format!(
                    "the first cell: expected Hs_m/Tp_s or Hs_m/Tz_s, got '{}'",
                    other.chars().take(40).collect::<String>()
                ),
            )
            .at_line(header_line));
        }
    };
    let periods = cells
        .map(|c| {
            let t = number(path, header_line, c, "a period")?;
            if t > 0.0 && t < 100.0 {
                Ok(t)
            } else {
                Err(
                    InputError::new(path, format!("a period: expected 0 < T < 100 s, got {t}"))
                        .at_line(header_line),
                )
            }
        })
        .collect::<Result<Vec<f64>, _>>()?;
    if periods.is_empty() || periods.len() > MOST_ROWS {
        return Err(InputError::new(
            path,
            format!("expected 1 to {MOST_ROWS} periods in the header"),
        )
        .at_line(header_line));
    }
    Ok((kind, periods))
}

/// Parses the text of a scatter diagram.
pub fn parse_scatter(path: &Path, text: &str) -> Result<ScatterDiagram, InputError> {
    let mut rows = text
        .lines()
        .enumerate()
        .map(|(k, l)| (k + 1, l.trim_end_matches('\r')))
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (header_line, header) = rows.next().ok_or_else(|| {
        InputError::new(
            path,
            "no header row: expected Hs_m/Tp_s (or Hs_m/Tz_s) and the periods",
        )
    })?;
    let (kind, periods) = parse_header(path, header_line, header)?;
    let mut hs = Vec::new();
    let mut probability = Vec::new();
    for (line, row) in rows {
        if hs.len() == MOST_ROWS {
            return Err(
                InputError::new(path, format!("more than {MOST_ROWS} rows of Hs")).at_line(line),
            );
        }
        let mut cells = row.split(',');
        let h = number(path, line, cells.next().unwrap_or(""), "Hs")?;
        if !(h > 0.0 && h < 40.0) {
            return Err(
                InputError::new(path, format!("Hs: expected 0 < Hs < 40 m, got {h}")).at_line(line),
            );
        }
        let values = cells
            .map(|c| {
                if c.trim().is_empty() {
                    return Ok(0.0);
                }
                let p = number(path, line, c, "a probability")?;
                if p >= 0.0 {
                    Ok(p)
                } else {
                    Err(
                        InputError::new(path, format!("a probability: expected ≥ 0, got {p}"))
                            .at_line(line),
                    )
                }
            })
            .collect::<Result<Vec<f64>, _>>()?;
        if values.len() != periods.len() {
            return Err(InputError::new(
                path,
                format!(
                    "expected Hs and {} cells, one a period, found {}",
                    periods.len(),
                    values.len()
                ),
            )
            .at_line(line));
        }
        hs.push(h);
        probability.push(values);
    }
    if hs.is_empty() {
        return Err(InputError::new(path, "no rows of Hs below the header"));
    }
    if probability.iter().flatten().sum::<f64>() <= 0.0 {
        return Err(InputError::new(
            path,
            "every cell is 0: expected probabilities or counts",
        ));
    }
    Ok(ScatterDiagram {
        kind,
        hs,
        periods,
        probability,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_name_the_line_and_what_was_expected() {
        let p = Path::new("s.csv");
        for (text, line, expected) in [
            ("Hs/Tp,8\n1,0.2\n", Some(1), "expected Hs_m/Tp_s"),
            ("Hs_m/Tp_s,8,x\n1,0.2,0.1\n", Some(1), "a period"),
            ("Hs_m/Tp_s,8,10\n1,0.2\n", Some(2), "found 1"),
            ("Hs_m/Tp_s,8\n# note\n-1,0.2\n", Some(3), "0 < Hs"),
            ("Hs_m/Tp_s,8\n1,-0.2\n", Some(2), "≥ 0"),
            ("Hs_m/Tp_s,8\n1,0\n", None, "every cell is 0"),
            ("", None, "no header"),
        ] {
            let e = parse_scatter(p, text).unwrap_err();
            assert_eq!(e.line, line, "{text:?}: {e}");
            assert!(e.to_string().contains(expected), "{text:?}: {e}");
        }
        // Windows line ends and a backslash corner are read.
        let d = parse_scatter(p, "Hs_m\\Tz_s,6\r\n2,5\r\n").unwrap();
        assert_eq!(d.kind, PeriodKind::ZeroCrossing);
        assert_eq!(d.cells(), vec![(2.0, 6.0, 5.0)]);
    }
}
