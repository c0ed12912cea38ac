//! WAMIT's wave excitation files, `.2` (Haskind) and `.3` (diffraction):
//! rows `PER BETA I mod(X̄) phase Re(X̄) Im(X̄)` per period, heading and DOF,
//! non-dimensional, X = X̄ ρ g A L^m with m = 2 for forces and 3 for moments
//! (WAMIT manual §4.3, A the wave amplitude). WAMIT's time dependence is
//! e^{iωt} with the phase relative to the incident wave's crest at the origin,
//! as hydro's; its axes have y to port and z up and its heading BETA is the
//! waves' direction of travel measured from +x towards its +y (port). In
//! BODY axes X_body = T X_wamit with T = diag(1, −1, −1, 1, −1, −1) and
//! β = −BETA (docs/waves.md).
//!
//! ```
//! use hydro::input::hydrodynamic::wamit_excitation::parse_excitation;
//! use std::path::Path;
//!
//! // Heave and pitch at a period of 2π s in waves travelling along +x.
//! let text = "  6.283185E+00  0.0  3  2.0  0.0  2.0  0.0\n  6.283185E+00  0.0  5  3.0  90.0  0.0  3.0\n";
//! let x = parse_excitation(Path::new("run.3"), text, (1025.0, 9.81, 1.0), None).unwrap();
//! assert!((x.omega[0] - 1.0).abs() < 1e-6);
//! let rho_g = 1025.0 * 9.81;
//! // z up in WAMIT, down in BODY axes: heave and pitch change sign.
//! assert!((x.force[0][0][2].re + 2.0 * rho_g).abs() < 1e-6);
//! assert!((x.force[0][0][4].im + 3.0 * rho_g).abs() < 1e-6);
//! ```

use super::wamit::{dof_index, field_error, numbers};
use crate::input::{InputError, read_text};
use crate::physics::waves::{Complex, ComplexVector6, Excitation};
use nalgebra::Vector3;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A run's excitation file, read when a command asks for it (the tanker's
/// `.3` is 600 kB, five times the work of the rest of the run).
#[derive(Debug, Clone, PartialEq)]
pub struct ExcitationFile {
    pub path: PathBuf,
    pub rho: f64,
    pub g: f64,
    /// WAMIT's length scale L (ULEN).
    pub ulen: f64,
    /// The run's body origin from CO (BODY axes, m).
    pub origin: Vector3<f64>,
    /// Body k (1-based) of a multi-body run: its modes 6(k − 1) + 1 … 6k.
    pub body: Option<usize>,
    /// The rows `hydro export` wrote into it, when it did: other counts are
    /// a file cut short (or replaced).
    pub rows: Option<usize>,
}

impl ExcitationFile {
    /// The excitation, dimensional, in BODY axes about CO.
    pub fn read(&self) -> Result<Excitation, InputError> {
        let text = read_text(&self.path)?;
        if let Some(expected) = self.rows {
            let (found, _) = super::wamit::row_and_period_counts(&text);
            if found != expected {
                return Err(InputError::new(
                    &self.path,
                    format!(
                        "{found} rows, but {expected} were written (hydrodynamics.exported.rows_in_3): it is incomplete (cut short?); export it again"
                    ),
                ));
            }
        }
        let about_origin =
            parse_excitation(&self.path, &text, (self.rho, self.g, self.ulen), self.body)?;
        // Other frequencies than the .1's are met in the RAO solve
        // (`on_common_frequencies`): interpolated inside, left out outside.
        // WAMIT's phases are relative to the incident wave at X = Y = 0,
        // whatever the body origin (WAMIT manual §3), and that point is CO:
        // only the moments move.
        Ok(about_origin.moments_about(&(-self.origin)))
    }
}

/// (period bits, BETA bits) → X̄ of each DOF seen, with its line.
type Rows = BTreeMap<(u64, u64), [Option<(Complex<f64>, usize)>; 6]>;

/// T = diag(1, −1, −1, 1, −1, −1): WAMIT axes to BODY axes.
const TO_BODY: [f64; 6] = [1.0, -1.0, -1.0, 1.0, -1.0, -1.0];

/// Reads a `.2` or `.3` file into dimensional excitation in BODY axes (ρ, g
/// and the length scale L given), of body k's modes 6(k − 1) + 1 … 6k when
/// `body` is k (a multi-body run; without it a mode above 6 is refused,
/// asking for `hydrodynamics.body`). Every period must have every heading
/// and the same DOFs (a DOF WAMIT did not write is zero); a row twice, a
/// negative period, a heading outside −360°…360° or a short row is refused
/// with its line.
pub fn parse_excitation(
    path: &Path,
    text: &str,
    (rho, g, ulen): (f64, f64, f64),
    body: Option<usize>,
) -> Result<Excitation, InputError> {
    let mut rows = Rows::new();
    let mut periods: Vec<f64> = Vec::new();
    let mut headings: Vec<f64> = Vec::new();
    for (idx, raw) in text.lines().enumerate() {
        let line_no = idx + 1;
        if raw.trim().is_empty() {
            continue;
        }
        let values = match numbers(raw) {
            Ok(v) => v,
            // A title line before the rows (WAMIT's "WAMIT Numeric Output --
            // Filename …", NUMHDR = 1): a word, not a number (NaN, 1e400), in
            // its first field.
            Err((1, token)) if rows.is_empty() && token.parse::<f64>().is_err() => continue,
            Err((field, token)) => return Err(field_error(path, line_no, field, &token)),
        };
        if values.len() != 7 {
            return Err(InputError::new(
                path,
                format!(
                    "expected 7 columns (PER BETA I mod phase Re Im), found {}; is the file truncated?",
                    values.len()
                ),
            )
            .at_line(line_no));
        }
        let (period, beta) = (values[0], values[1]);
        if period <= 0.0 {
            return Err(InputError::new(
                path,
                format!("period {period}: expected a positive period (the excitation has no ω = 0 or ω = ∞ rows)"),
            )
            .at_line(line_no));
        }
        if !(-360.0..=360.0).contains(&beta) {
            return Err(
                InputError::new(path, format!("heading {beta}°: expected −360° … 360°"))
                    .at_line(line_no),
            );
        }
        let Some(dof) = dof_index(path, line_no, values[2], body)? else {
            continue;
        };
        if !periods.contains(&period) {
            periods.push(period);
        }
        if !headings.contains(&beta) {
            headings.push(beta);
        }
        let entry = rows
            .entry((period.to_bits(), beta.to_bits()))
            .or_insert([None; 6]);
        if let Some((_, first)) = entry[dof] {
            return Err(InputError::new(
                path,
                format!("duplicated row: period {period}, heading {beta}°, DOF {} (first on line {first})", dof + 1),
            )
            .at_line(line_no));
        }
        entry[dof] = Some((Complex::new(values[5], values[6]), line_no));
    }
    if rows.is_empty() {
        return Err(InputError::new(
            path,
            "no excitation rows (PER BETA I mod phase Re Im) found",
        ));
    }
    let dofs_of = |r: &[Option<(Complex<f64>, usize)>; 6]| r.map(|d| d.is_some());
    let first_dofs = dofs_of(rows.values().next().expect("not empty"));
    for &period in &periods {
        for &beta in &headings {
            match rows.get(&(period.to_bits(), beta.to_bits())) {
                None => {
                    return Err(InputError::new(
                        path,
                        format!(
                            "period {period} has no rows for heading {beta}°: every period needs every heading; is the file truncated?"
                        ),
                    ));
                }
                Some(r) if dofs_of(r) != first_dofs => {
                    let line = r.iter().flatten().map(|d| d.1).max().unwrap_or(0);
                    return Err(InputError::new(
                        path,
                        format!("period {period}, heading {beta}° has other DOFs than the first; is the file truncated?"),
                    )
                    .at_line(line));
                }
                Some(_) => {}
            }
        }
    }
    dimensional(path, &rows, (&periods, &headings), (rho, g, ulen))
}

/// The rows made dimensional and put in BODY axes and hydro's headings,
/// sorted by ω and β.
fn dimensional(
    path: &Path,
    rows: &Rows,
    (periods, headings): (&[f64], &[f64]),
    (rho, g, ulen): (f64, f64, f64),
) -> Result<Excitation, InputError> {
    let full_turn = 2.0 * std::f64::consts::PI;
    let mut by_omega: Vec<(f64, f64)> = periods.iter().map(|&p| (full_turn / p, p)).collect();
    by_omega.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut by_heading: Vec<(f64, f64)> = headings
        .iter()
        .map(|&b| ((-b.to_radians()).rem_euclid(full_turn) + 0.0, b))
        .collect();
    by_heading.sort_by(|a, b| a.0.total_cmp(&b.0));
    if let Some(w) = by_heading
        .windows(2)
        .find(|w| (w[1].0 - w[0].0).abs() < 1e-12)
    {
        return Err(InputError::new(
            path,
            format!(
                "headings {}° and {}° are the same direction",
                w[0].1, w[1].1
            ),
        ));
    }
    let scale = |i: usize| rho * g * ulen.powi(if i < 3 { 2 } else { 3 }) * TO_BODY[i];
    let force = by_heading
        .iter()
        .map(|&(_, beta)| {
            by_omega
                .iter()
                .map(|&(_, period)| {
                    let r = &rows[&(period.to_bits(), beta.to_bits())];
                    ComplexVector6::from_fn(|i, _| {
                        r[i].map_or(Complex::new(0.0, 0.0), |d| d.0 * scale(i))
                    })
                })
                .collect()
        })
        .collect();
    Excitation::new(
        by_omega.iter().map(|w| w.0).collect(),
        by_heading.iter().map(|b| b.0).collect(),
        force,
    )
    .map_err(|e| InputError::new(path, e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    const ROWS: &str = "\
  0.100000E+02  0.000000E+00     1  1.0  0.0  1.0  0.0
  0.100000E+02  0.000000E+00     3  2.0  0.0  2.0  0.0
  0.100000E+02  0.900000E+02     1  1.0  0.0  0.5  0.5
  0.100000E+02  0.900000E+02     3  2.0  0.0  2.0  0.0
  0.500000E+01  0.000000E+00     1  1.0  0.0  3.0  0.0
  0.500000E+01  0.000000E+00     3  2.0  0.0  4.0  0.0
  0.500000E+01  0.900000E+02     1  1.0  0.0  5.0  0.0
  0.500000E+01  0.900000E+02     3  2.0  0.0  6.0  0.0
";

    fn parse(text: &str) -> Result<Excitation, InputError> {
        parse_excitation(Path::new("run.3"), text, (1.0, 1.0, 1.0), None)
    }

    #[test]
    fn rows_are_sorted_by_frequency_and_headings_turned_to_body_axes() {
        let x = parse(ROWS).unwrap();
        // Periods 10 and 5 s: ω increasing.
        assert!((x.omega[0] - 0.2 * std::f64::consts::PI).abs() < 1e-15);
        assert!((x.omega[1] - 0.4 * std::f64::consts::PI).abs() < 1e-15);
        // BETA 0° and 90° (towards port) are β = 0° and 270°.
        assert_eq!(x.headings[0], 0.0);
        assert!((x.headings[1] - 1.5 * std::f64::consts::PI).abs() < 1e-15);
        // Surge keeps its sign, heave turns over; sway, absent, is zero.
        assert_eq!(x.force[1][0][0], Complex::new(0.5, 0.5));
        assert_eq!(x.force[1][1][2], Complex::new(-6.0, 0.0));
        assert_eq!(x.force[0][0][1], Complex::new(0.0, 0.0));
    }

    #[test]
    fn windows_line_ends_read_the_same() {
        assert_eq!(
            parse(&ROWS.replace('\n', "\r\n")).unwrap(),
            parse(ROWS).unwrap()
        );
    }

    #[test]
    fn damaged_files_are_refused_with_their_line() {
        let line = |text: &str| parse(text).unwrap_err().to_string();
        let mut lines: Vec<&str> = ROWS.lines().collect();
        // Cut short within a row, at a row boundary, and in mid-heading.
        let cut = format!(
            "{}\n  0.500000E+01  0.900000E+02     3  2.0  0.0\n",
            lines[..7].join("\n")
        );
        assert!(
            line(&cut).starts_with("run.3:8: expected 7 columns"),
            "{}",
            line(&cut)
        );
        assert!(line(&lines[..7].join("\n")).contains("other DOFs than the first"));
        assert!(line(&lines[..6].join("\n")).contains("has no rows for heading 90°"));
        // A row twice, a non-number, a bad period, heading and DOF.
        lines.push(lines[0]);
        assert!(line(&lines.join("\n")).starts_with("run.3:9: duplicated row"));
        let bad = |from: &str, to: &str| line(&ROWS.replacen(from, to, 1));
        assert!(bad("1.0  0.0  1.0", "1.0  0.0  NaN").starts_with("run.3:1: field 6"));
        assert!(bad("0.100000E+02", "-0.100000E+02").contains("expected a positive period"));
        assert!(bad("0.000000E+00     1", "0.400000E+03     1").contains("expected −360° … 360°"));
        assert!(bad("     3  2.0  0.0  2.0", "     7  2.0  0.0  2.0").contains("DOF index 7"));
        assert!(line("").contains("no excitation rows"));
    }

    #[test]
    fn two_names_for_one_heading_are_refused() {
        let text = ROWS.replace("0.900000E+02", "0.360000E+03");
        assert!(
            parse(&text)
                .unwrap_err()
                .to_string()
                .contains("are the same direction")
        );
    }
}
