//! A plain table of added mass A_ij(ω) and damping B_ij(ω): a CSV file with the
//! columns `omega_rad_s` and any of `A11`..`A66`, `B11`..`B66` (SI units, BODY axes,
//! about CO), or the same as inline rows of a vessel file (`omega`, `a33`, ...).
//!
//! ```
//! use hydro::input::hydrodynamic::added_mass_table::parse_csv;
//! use std::path::Path;
//!
//! let text = "omega_rad_s,A33,B33\n0.5,2.0e6,1.0e5\n1.0,1.5e6,2.0e5\n";
//! let table = parse_csv(Path::new("a.csv"), text).unwrap();
//! assert_eq!(table.omega, [0.5, 1.0]);
//! assert_eq!(table.added_mass[1][(2, 2)], 1.5e6);
//! assert_eq!(table.damping[0][(2, 2)], 1.0e5);
//! // A value that is not a number: the error names the file and line.
//! let bad = parse_csv(Path::new("a.csv"), "omega_rad_s,A33\n0.5,1\n1.0,x\n");
//! assert!(bad.unwrap_err().to_string().starts_with("a.csv:3"));
//! ```

use crate::input::InputError;
use crate::physics::motion::periods::FrequencyTable;
use nalgebra::Matrix6;
use std::collections::BTreeMap;
use std::path::Path;

/// Which matrix and entry a column name denotes: `A34` → (false, 2, 3).
fn entry(name: &str) -> Option<(bool, usize, usize)> {
    let lower = name.trim().to_ascii_lowercase();
    let mut chars = lower.chars();
    let damping = match chars.next()? {
        'a' => false,
        'b' => true,
        _ => return None,
    };
    let digits: Vec<u32> = chars.map(|c| c.to_digit(10)).collect::<Option<_>>()?;
    match digits.as_slice() {
        [i @ 1..=6, j @ 1..=6] => Some((damping, *i as usize - 1, *j as usize - 1)),
        _ => None,
    }
}

struct Builder {
    rows: Vec<(f64, Matrix6<f64>, Matrix6<f64>)>,
    has_damping: bool,
}

impl Builder {
    fn finish(mut self, path: &Path) -> Result<FrequencyTable, InputError> {
        if self.rows.is_empty() {
            return Err(InputError::new(
                path,
                "no rows: expected at least one frequency",
            ));
        }
        self.rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        for w in self.rows.windows(2) {
            if w[0].0 == w[1].0 {
                return Err(InputError::new(
                    path,
                    format!("frequency {} rad/s appears twice", w[0].0),
                ));
            }
        }
        Ok(FrequencyTable {
            omega: self.rows.iter().map(|r| r.0).collect(),
            added_mass: self.rows.iter().map(|r| r.1).collect(),
            damping: if self.has_damping {
                self.rows.iter().map(|r| r.2).collect()
            } else {
                vec![]
            },
            infinite_frequency: None,
        })
    }
}

fn check_value(
    path: &Path,
    where_: &str,
    name: &str,
    v: f64,
    damping: bool,
    i: usize,
    j: usize,
) -> Result<(), InputError> {
    if !v.is_finite() {
        return Err(InputError::new(
            path,
            format!("{where_}: {name} = {v}: expected a finite number"),
        ));
    }
    if i == j && v < 0.0 && !damping {
        return Err(InputError::new(
            path,
            format!("{where_}: diagonal added mass {name} = {v} is negative"),
        ));
    }
    Ok(())
}

/// Reads the CSV form.
pub fn read_csv(path: &Path) -> Result<FrequencyTable, InputError> {
    use crate::input::file_access::{SizeLimit, read_table_text};
    parse_csv(path, &read_table_text(path, SizeLimit::Data)?)
}

/// Parses CSV text of an added-mass table as if read from `path`.
pub fn parse_csv(path: &Path, text: &str) -> Result<FrequencyTable, InputError> {
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = reader
        .headers()
        .map_err(|e| InputError::new(path, format!("header: {e}")).at_line(1))?
        .clone();
    let mut columns = Vec::new();
    let mut omega_col = None;
    for (k, h) in headers.iter().enumerate() {
        if h.eq_ignore_ascii_case("omega_rad_s") || h.eq_ignore_ascii_case("omega") {
            omega_col = Some(k);
        } else if let Some(e) = entry(h) {
            columns.push((k, h.to_string(), e));
        } else {
            return Err(InputError::new(
                path,
                format!("column '{h}': expected omega_rad_s, A11..A66 or B11..B66"),
            )
            .at_line(1));
        }
    }
    let omega_col =
        omega_col.ok_or_else(|| InputError::new(path, "no omega_rad_s column").at_line(1))?;
    let mut b = Builder {
        rows: vec![],
        has_damping: columns.iter().any(|c| c.2.0),
    };
    for (n, record) in reader.records().enumerate() {
        let line = n + 2;
        let record = record.map_err(|e| InputError::new(path, e.to_string()).at_line(line))?;
        let num = |k: usize, name: &str| -> Result<f64, InputError> {
            record
                .get(k)
                .and_then(|s| s.parse::<f64>().ok())
                .ok_or_else(|| {
                    InputError::new(
                        path,
                        format!(
                            "column {name}: expected a number, got '{}'",
                            record.get(k).unwrap_or("")
                        ),
                    )
                    .at_line(line)
                })
        };
        let omega = num(omega_col, "omega_rad_s")?;
        if !(omega.is_finite() && omega >= 0.0) {
            return Err(InputError::new(
                path,
                format!("omega_rad_s = {omega}: expected a frequency ≥ 0"),
            )
            .at_line(line));
        }
        let (mut a, mut bm) = (Matrix6::zeros(), Matrix6::zeros());
        for (k, name, (damping, i, j)) in &columns {
            let v = num(*k, name)?;
            check_value(path, &format!("line {line}"), name, v, *damping, *i, *j)
                .map_err(|e| e.at_line(line))?;
            if *damping {
                bm[(*i, *j)] = v
            } else {
                a[(*i, *j)] = v
            }
        }
        b.rows.push((omega, a, bm));
    }
    b.finish(path)
}

/// Reads the inline form (`[[hydrodynamics.rows]]` in a vessel file).
pub fn table_from_rows(
    path: &Path,
    field: &str,
    rows: &[BTreeMap<String, f64>],
) -> Result<FrequencyTable, InputError> {
    let mut b = Builder {
        rows: vec![],
        has_damping: false,
    };
    for (n, row) in rows.iter().enumerate() {
        let here = format!("{field}[{n}]");
        let omega = *row
            .get("omega")
            .ok_or_else(|| InputError::new(path, "missing omega (rad/s)").in_field(&here))?;
        if !(omega.is_finite() && omega >= 0.0) {
            return Err(InputError::new(
                path,
                format!("omega = {omega}: expected a frequency ≥ 0"),
            )
            .in_field(&here));
        }
        let (mut a, mut bm) = (Matrix6::zeros(), Matrix6::zeros());
        for (key, &v) in row {
            if key == "omega" {
                continue;
            }
            let (damping, i, j) = entry(key).ok_or_else(|| {
                InputError::new(
                    path,
                    format!("unknown key '{key}': expected omega, a11..a66 or b11..b66"),
                )
                .in_field(&here)
            })?;
            check_value(path, &here, key, v, damping, i, j)?;
            b.has_damping |= damping;
            if damping {
                bm[(i, j)] = v
            } else {
                a[(i, j)] = v
            }
        }
        b.rows.push((omega, a, bm));
    }
    b.finish(path)
}
