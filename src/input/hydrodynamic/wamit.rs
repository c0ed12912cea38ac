//! Readers for WAMIT output (`.1`, `.hst`, `.frc`, `.out`), as described in
//! `shared/data/mss/README.md`, and their dimensional form in BODY axes.
//!
//! The `.hst` is non-dimensional too: C_ij = ρ g L^k Ĉ_ij, k = 2 for heave:
//!
//! ```
//! use hydro::input::hydrodynamic::wamit::{dimensional_restoring, parse_hst};
//! use std::path::Path;
//!
//! let text = "  3   3  4.000000E+02\n  4   4  1.000000E+04\n";
//! let c = parse_hst(Path::new("run.hst"), text).unwrap();
//! let (rho, g, ulen) = (1025.0, 9.81, 1.0);
//! let dimensional = dimensional_restoring(&c, rho, g, ulen);
//! assert!((dimensional[(2, 2)] - rho * g * 400.0).abs() < 1e-6);
//! assert!((dimensional[(3, 3)] - rho * g * 1.0e4).abs() < 1e-3);
//! ```

use crate::input::{InputError, finite_number};
use crate::physics::frames::{wamit_point_to_body, wamit_to_body};
use crate::physics::motion::periods::FrequencyTable;
use nalgebra::{Matrix3, Matrix6, Vector3};
use std::collections::HashMap;
use std::path::Path;

/// Parses one line of numbers; Fortran `D` exponents are accepted. On failure
/// returns the 1-based index of the offending field.
pub(super) fn numbers(line: &str) -> Result<Vec<f64>, (usize, String)> {
    line.split_whitespace()
        .enumerate()
        .map(|(i, tok)| finite_number(tok.as_bytes()).ok_or((i + 1, tok.to_string())))
        .collect()
}

/// The numbers a line starts with, up to the first token that is not one (a
/// label or comment after the values).
fn leading_numbers(line: &str) -> Vec<f64> {
    line.split_whitespace()
        .map_while(|t| finite_number(t.as_bytes()))
        .collect()
}

pub(super) fn field_error(path: &Path, line: usize, field: usize, token: &str) -> InputError {
    InputError::new(
        path,
        format!("field {field}: expected a finite number, got '{token}'"),
    )
    .at_line(line)
}

/// A row's DOF index (1-based in the file) as 0..6 of the body read, `None`
/// for a row of another body of a multi-body run (6 indices a body).
pub(super) fn dof_index(
    path: &Path,
    line: usize,
    value: f64,
    body: Option<usize>,
) -> Result<Option<usize>, InputError> {
    let whole = value.fract() == 0.0 && (1.0..=600.0).contains(&value);
    match body {
        None if whole && value <= 6.0 => Ok(Some(value as usize - 1)),
        None if whole => Err(InputError::new(
            path,
            format!("DOF index {value} is not one of 1..6: a run of several bodies? give hydrodynamics.body"),
        )
        .at_line(line)),
        Some(k) if whole => {
            let first = 6 * (k - 1);
            let i = value as usize - 1;
            Ok((first..first + 6).contains(&i).then(|| i - first))
        }
        _ => Err(InputError::new(path, format!("DOF index {value} is not one of 1..6")).at_line(line)),
    }
}

/// Added mass Ā and damping B̄ of a WAMIT `.1` file, non-dimensional, WAMIT axes.
#[derive(Debug, Clone, PartialEq)]
pub struct AddedMassFile {
    /// Ā at ω = 0 (PER = −1); a WAMIT run has it, another code's export may not.
    pub zero_frequency: Option<Matrix6<f64>>,
    /// Ā at ω = ∞ (PER = 0).
    pub infinite_frequency: Option<Matrix6<f64>>,
    /// (period in s, Ā, B̄) for every positive period, in file order.
    pub periods: Vec<(f64, Matrix6<f64>, Matrix6<f64>)>,
}

/// One period's rows: (period, Ā, B̄, the (i, j) pairs seen).
type PeriodBlock = (f64, Matrix6<f64>, Matrix6<f64>, Vec<(usize, usize)>);

/// Reads a WAMIT `.1` file: rows `PER I J Ā [B̄]` (4 or 5 columns), leading text
/// lines skipped, a missing pair taken as zero. Refuses a truncated or malformed
/// row, a duplicated row, a DOF over 6, a negative diagonal Ā, and a file without
/// both the ω = 0 (PER = −1) and ω = ∞ (PER = 0) rows.
pub fn parse_added_mass(path: &Path, text: &str) -> Result<AddedMassFile, InputError> {
    parse_added_mass_rows(path, text, true, None)
}

/// [`parse_added_mass`] for a WAMIT-format export of another code (Capytaine
/// writes only positive periods): the ω = 0 and ω = ∞ rows are optional.
/// With `body = Some(k)`, body k's rows of a multi-body run (DOFs 6k−5 … 6k).
pub fn parse_added_mass_export(
    path: &Path,
    text: &str,
    body: Option<usize>,
) -> Result<AddedMassFile, InputError> {
    parse_added_mass_rows(path, text, false, body)
}

/// The rows of a WAMIT `.1` (or `.hst`): PER, I, J and the coefficients,
/// each checked where it stands. Its length is its format.
fn parse_added_mass_rows(
    path: &Path,
    text: &str,
    require_limits: bool,
    body: Option<usize>,
) -> Result<AddedMassFile, InputError> {
    let mut order: Vec<u64> = Vec::new();
    let mut blocks: HashMap<u64, PeriodBlock> = HashMap::new();
    let mut seen_data = false;
    let mut last_line = 0;
    let mut negative_diagonal: Vec<(u64, usize, f64, usize)> = Vec::new();
    for (idx, raw) in text.lines().enumerate() {
        let line_no = idx + 1;
        last_line = line_no;
        let line = raw.trim();
        if line.is_empty() {
            continue;
        }
        let values = match numbers(line) {
            Ok(v) => v,
            Err((field, token)) => {
                if !seen_data {
                    continue; // a leading title line
                }
                return Err(field_error(path, line_no, field, &token));
            }
        };
        if values.len() < 4 && !seen_data {
            continue;
        }
        seen_data = true;
        if values.len() < 4 || values.len() > 5 {
            return Err(InputError::new(
                path,
                format!(
                    "expected 4 or 5 columns (PER I J A [B]), found {}; is the file truncated?",
                    values.len()
                ),
            )
            .at_line(line_no));
        }
        let period = values[0];
        if period < 0.0 && period != -1.0 {
            return Err(InputError::new(
                path,
                format!("period {period}: expected -1 (ω = 0), 0 (ω = ∞) or a positive period"),
            )
            .at_line(line_no));
        }
        let (Some(i), Some(j)) = (
            dof_index(path, line_no, values[1], body)?,
            dof_index(path, line_no, values[2], body)?,
        ) else {
            continue; // another body's row
        };
        let (a, b) = (values[3], values.get(4).copied().unwrap_or(0.0));
        if i == j && a < 0.0 {
            negative_diagonal.push((period.to_bits(), i, a, line_no));
        }
        let key = period.to_bits();
        let block = blocks.entry(key).or_insert_with(|| {
            order.push(key);
            (period, Matrix6::zeros(), Matrix6::zeros(), Vec::new())
        });
        if block.3.contains(&(i, j)) {
            return Err(InputError::new(
                path,
                format!(
                    "duplicated row: period {period}, pair ({}, {}) given twice",
                    i + 1,
                    j + 1
                ),
            )
            .at_line(line_no));
        }
        block.3.push((i, j));
        block.1[(i, j)] = a;
        block.2[(i, j)] = b;
    }
    if !seen_data {
        return Err(InputError::new(path, "no data rows (PER I J A B) found"));
    }
    // A diagonal added mass below zero is a sign error or damage, unless it is
    // the round-off of a vanishing one: a sphere's roll about its centre, moved
    // there from data printed to 7 digits, comes out at −1e-3 m⁵ (Ā44, with
    // Ā33 = 131 m³). Allowed within 1e-6 of the period's scale for its kind:
    // the largest translational diagonal T (m³ at ULEN = 1) for a translation,
    // the larger of the largest rotational one and T^(5/3) for a rotation.
    for &(key, i, a, line_no) in &negative_diagonal {
        let block = &blocks[&key].1;
        let largest =
            |r: std::ops::Range<usize>| r.map(|k| block[(k, k)].abs()).fold(0.0, f64::max);
        let translation = largest(0..3);
        let scale = if i < 3 {
            translation
        } else {
            largest(3..6).max(translation.powf(5.0 / 3.0))
        };
        if a < -1e-6 * scale || scale.is_nan() || scale == 0.0 {
            return Err(InputError::new(
                path,
                format!("diagonal added mass A{0}{0} = {a} is negative", i + 1),
            )
            .at_line(line_no));
        }
    }
    // A file cut short at a row boundary leaves its last period with fewer pairs.
    if order.len() >= 2 {
        let last = &blocks[&order[order.len() - 1]];
        let previous = &blocks[&order[order.len() - 2]];
        if last.3.len() < previous.3.len() && last.3.iter().all(|p| previous.3.contains(p)) {
            return Err(InputError::new(
                path,
                format!(
                    "period {} has {} of the {} pairs the period before it has; is the file truncated?",
                    last.0,
                    last.3.len(),
                    previous.3.len()
                ),
            )
            .at_line(last_line));
        }
    }
    if blocks.is_empty() {
        return Err(InputError::new(
            path,
            match body {
                Some(k) => format!("no rows for body {k} (DOFs {} … {})", 6 * k - 5, 6 * k),
                None => "no coefficient rows (PER I J A B)".to_string(),
            },
        ));
    }
    let take = |period: f64, what: &str| {
        blocks
            .get(&period.to_bits())
            .map(|b| b.1)
            .ok_or_else(|| InputError::new(path, format!("no rows with PER = {period} ({what}); WAMIT must be run with periods -1 0 p1 p2 ...")))
    };
    let limit = |period: f64, what: &str| match take(period, what) {
        Ok(m) => Ok(Some(m)),
        Err(_) if !require_limits => Ok(None),
        Err(e) => Err(e),
    };
    let zero_frequency = limit(-1.0, "ω = 0")?;
    let infinite_frequency = limit(0.0, "ω = ∞")?;
    let periods = order
        .iter()
        .map(|k| &blocks[k])
        .filter(|b| b.0 > 0.0)
        .map(|b| (b.0, b.1, b.2))
        .collect();
    Ok(AddedMassFile {
        zero_frequency,
        infinite_frequency,
        periods,
    })
}

/// The power k of the length scale in A = Ā ρ L^k: 3 for two translations, 4 for
/// mixed, 5 for two rotations (WAMIT manual §4).
fn added_mass_scale_power(i: usize, j: usize) -> i32 {
    3 + (i >= 3) as i32 + (j >= 3) as i32
}

/// The dimensional frequency table in BODY axes: A = Ā ρ L^k, B = B̄ ρ ω L^k, rows
/// at ω = 0 and ω = 2π/PER, sorted by ω; the PER = 0 rows are A(∞).
pub fn dimensional_table(file: &AddedMassFile, rho: f64, ulen: f64) -> FrequencyTable {
    let scale = |m: &Matrix6<f64>, factor: f64| {
        let dim =
            Matrix6::from_fn(|i, j| m[(i, j)] * factor * ulen.powi(added_mass_scale_power(i, j)));
        wamit_to_body(&dim)
    };
    let mut rows: Vec<(f64, Matrix6<f64>, Matrix6<f64>)> = file
        .zero_frequency
        .iter()
        .map(|z| (0.0, scale(z, rho), Matrix6::zeros()))
        .collect();
    for (period, a, b) in &file.periods {
        let omega = 2.0 * std::f64::consts::PI / period;
        rows.push((omega, scale(a, rho), scale(b, rho * omega)));
    }
    rows.sort_by(|x, y| x.0.total_cmp(&y.0));
    FrequencyTable {
        omega: rows.iter().map(|r| r.0).collect(),
        added_mass: rows.iter().map(|r| r.1).collect(),
        damping: rows.iter().map(|r| r.2).collect(),
        infinite_frequency: file.infinite_frequency.map(|m| scale(&m, rho)),
    }
}

/// Reads a WAMIT `.hst` file: rows `I J C̄`, non-dimensional, WAMIT axes;
/// header lines before the first row (a run with NUMHDR = 1) are skipped.
pub fn parse_hst(path: &Path, text: &str) -> Result<Matrix6<f64>, InputError> {
    parse_hst_body(path, text, None)
}

/// [`parse_hst`] for body k of a multi-body run (`Some(k)`).
pub fn parse_hst_body(
    path: &Path,
    text: &str,
    body: Option<usize>,
) -> Result<Matrix6<f64>, InputError> {
    let mut c = Matrix6::zeros();
    let mut seen = [[false; 6]; 6];
    let mut any = false;
    let mut found = false;
    for (idx, raw) in text.lines().enumerate() {
        let line_no = idx + 1;
        let line = raw.trim();
        if line.is_empty() {
            continue;
        }
        let values = match numbers(line) {
            Ok(v) => v,
            Err(_) if !any => continue, // a header line
            Err((f, t)) => return Err(field_error(path, line_no, f, &t)),
        };
        if values.len() != 3 {
            return Err(InputError::new(
                path,
                format!("expected 3 columns (I J C), found {}", values.len()),
            )
            .at_line(line_no));
        }
        let (Some(i), Some(j)) = (
            dof_index(path, line_no, values[0], body)?,
            dof_index(path, line_no, values[1], body)?,
        ) else {
            any = true;
            continue; // another body's row
        };
        found = true;
        if seen[i][j] {
            return Err(InputError::new(
                path,
                format!("duplicated row: pair ({}, {}) given twice", i + 1, j + 1),
            )
            .at_line(line_no));
        }
        seen[i][j] = true;
        c[(i, j)] = values[2];
        any = true;
    }
    if !any {
        return Err(InputError::new(path, "no rows (I J C) found"));
    }
    if let (Some(k), false) = (body, found) {
        return Err(InputError::new(
            path,
            format!("no rows for body {k} (DOFs {} … {})", 6 * k - 5, 6 * k),
        ));
    }
    Ok(c)
}

/// The dimensional restoring matrix in BODY axes: C = C̄ ρ g L^k with k = 2 for
/// (3,3), 3 for (3,4) and (3,5), 4 for the rest (WAMIT manual §4).
pub fn dimensional_restoring(c: &Matrix6<f64>, rho: f64, g: f64, ulen: f64) -> Matrix6<f64> {
    let dim = Matrix6::from_fn(|i, j| {
        c[(i, j)] * rho * g * ulen.powi(2 + (i >= 3) as i32 + (j >= 3) as i32)
    });
    wamit_to_body(&dim)
}

/// The non-blank lines of a text, trimmed, with their 1-based numbers.
fn numbered_lines(text: &str) -> Vec<(usize, &str)> {
    text.lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty())
        .collect()
}

/// The body origins of a WAMIT `.pot` (XBODY(1–4): x, y, z in WAMIT's global
/// axes, z up from the free surface, and the yaw of the body axes in degrees),
/// one a body, in order. Each is read from the line after the body's geometry
/// file name (a name ending in `.gdf`, as WAMIT's v6 format has it); a `.pot`
/// of the older format names no geometry file, and gives no origins.
pub fn parse_pot_origins(path: &Path, text: &str) -> Result<Vec<[f64; 4]>, InputError> {
    let lines = numbered_lines(text);
    let mut origins = Vec::new();
    for (k, (_, line)) in lines.iter().enumerate() {
        let names_geometry = line
            .split_whitespace()
            .next()
            .is_some_and(|t| t.to_ascii_lowercase().ends_with(".gdf"));
        if !names_geometry {
            continue;
        }
        let Some(&(line_no, next)) = lines.get(k + 1) else {
            return Err(InputError::new(
                path,
                "file ends early: expected XBODY(1-4) after the geometry file",
            )
            .at_line(lines.last().map_or(1, |l| l.0)));
        };
        let values = leading_numbers(next);
        if values.len() < 4 {
            let token = next.split_whitespace().nth(values.len()).unwrap_or("");
            return Err(if token.is_empty() {
                InputError::new(
                    path,
                    format!("expected XBODY(1-4) (4 numbers), found {}", values.len()),
                )
                .at_line(line_no)
            } else {
                field_error(path, line_no, values.len() + 1, token)
            });
        }
        origins.push([values[0], values[1], values[2], values[3]]);
    }
    Ok(origins)
}

/// A WAMIT force control file.
#[derive(Debug, Clone, PartialEq)]
#[allow(clippy::large_enum_variant)] // read once per run; boxing buys nothing
pub enum ForceControl {
    /// Alternative 1: VCG (z up) and radii of gyration r_ij about the body origin.
    Radii { vcg: f64, radii: Matrix3<f64> },
    /// Alternative 2: ρ, CG (WAMIT axes) and the dimensional 6×6 matrices
    /// (WAMIT axes), each present when its flag is 1.
    Matrices {
        rho: f64,
        centre_of_gravity: Vector3<f64>,
        mass: Option<Matrix6<f64>>,
        damping: Option<Matrix6<f64>>,
        stiffness: Option<Matrix6<f64>>,
    },
}

/// The mass matrix (WAMIT axes, about the body origin) of `.frc` alternative 1:
/// moments m r_ij |r_ij| with no parallel-axis term, the CG on the z axis at VCG
/// (z up), hence M15 = M51 = m VCG and M24 = M42 = −m VCG (WAMIT manual §4).
pub fn radii_mass_matrix(mass: f64, vcg: f64, radii: &Matrix3<f64>) -> Matrix6<f64> {
    let mut m = Matrix6::zeros();
    for i in 0..3 {
        m[(i, i)] = mass;
        for j in 0..3 {
            m[(i + 3, j + 3)] = mass * radii[(i, j)] * radii[(i, j)].abs();
        }
    }
    m[(0, 4)] = mass * vcg;
    m[(4, 0)] = mass * vcg;
    m[(1, 3)] = -mass * vcg;
    m[(3, 1)] = -mass * vcg;
    m
}

/// Reads a WAMIT `.frc` file in either alternative. Alternative 2 is told apart by
/// its fifth line, the one-number IMASS flag, where alternative 1 has a row of radii.
pub fn parse_frc(path: &Path, text: &str) -> Result<ForceControl, InputError> {
    let lines = numbered_lines(text);
    let mut cursor = 1; // line 1 is the title
    let mut next = |count: Option<usize>, what: &str| -> Result<Vec<f64>, InputError> {
        let Some(&(line_no, line)) = lines.get(cursor) else {
            return Err(
                InputError::new(path, format!("file ends early: expected {what}"))
                    .at_line(lines.last().map_or(1, |l| l.0)),
            );
        };
        cursor += 1;
        // WAMIT lets a label follow the values (`1 0 2 ... IOPTN(1-9)`).
        let values = leading_numbers(line);
        if let Some(n) = count
            && values.len() < n
        {
            if let Some(token) = line.split_whitespace().nth(values.len()) {
                return Err(field_error(path, line_no, values.len() + 1, token));
            }
            return Err(InputError::new(
                path,
                format!("expected {what} ({n} numbers), found {}", values.len()),
            )
            .at_line(line_no));
        }
        Ok(values)
    };
    if lines.is_empty() {
        return Err(InputError::new(path, "empty file"));
    }
    next(None, "the option flags")?;
    let alternative_two = lines
        .get(4)
        .is_some_and(|(_, l)| leading_numbers(l).len() == 1);
    if !alternative_two {
        let vcg = next(Some(1), "VCG")?[0];
        let mut radii = Matrix3::zeros();
        for r in 0..3 {
            let row = next(Some(3), "a row of the radii of gyration")?;
            for c in 0..3 {
                radii[(r, c)] = row[c];
            }
        }
        return Ok(ForceControl::Radii { vcg, radii });
    }
    // Title, option flags, then RHO.
    let rho_line = lines.get(2).map_or(1, |l| l.0);
    let rho = next(Some(1), "RHO")?[0];
    if rho <= 0.0 {
        return Err(InputError::new(
            path,
            format!("RHO = {rho}: expected a positive water density"),
        )
        .at_line(rho_line));
    }
    let cg = next(Some(3), "XCG YCG ZCG")?;
    let mut matrix = |what: &str| -> Result<Option<Matrix6<f64>>, InputError> {
        let flag = next(Some(1), &format!("the {what} flag"))?[0];
        if flag == 0.0 {
            return Ok(None);
        }
        let mut m = Matrix6::zeros();
        for r in 0..6 {
            let row = next(Some(6), &format!("row {} of the {what} matrix", r + 1))?;
            for c in 0..6 {
                m[(r, c)] = row[c];
            }
        }
        Ok(Some(m))
    };
    // Title, flags, RHO, CG, the IMASS flag, then the first row of the mass matrix.
    let mass_line = lines.get(5).map_or(1, |l| l.0);
    let mass = matrix("mass")?;
    if let Some(m) = &mass
        && (m[(0, 0)].is_nan() || m[(0, 0)] <= 0.0)
    {
        return Err(InputError::new(
            path,
            format!(
                "mass matrix M11 = {}: expected the body's mass, a positive number",
                m[(0, 0)]
            ),
        )
        .at_line(mass_line));
    }
    if let Some(m) = &mass
        && let Err(why) = crate::physics::vessel::check_rigid_body_mass(m)
    {
        return Err(InputError::new(path, format!("the mass matrix: {why}")).at_line(mass_line));
    }
    let damping = matrix("external damping")?;
    let stiffness = matrix("external stiffness")?;
    if let Some(m) = &mass {
        // B ~ M ω and K ~ M ω²: ω beyond 10³ rad/s is no body's.
        let scale = m.amax();
        for (what, extra, bound) in [
            ("external damping", &damping, 1e6 * scale),
            ("external stiffness", &stiffness, 1e9 * scale),
        ] {
            if let Some((k, v)) = extra
                .iter()
                .flat_map(|x| x.iter())
                .enumerate()
                .find(|(_, v)| v.abs() > bound)
            {
                return Err(InputError::new(
                    path,
                    format!(
                        "the {what} matrix's entry ({}, {}) = {v:e} is {:.1e} times the mass matrix's largest: no body's is so",
                        k % 6 + 1,
                        k / 6 + 1,
                        v.abs() / scale
                    ),
                ));
            }
        }
    }
    Ok(ForceControl::Matrices {
        rho,
        centre_of_gravity: Vector3::new(cg[0], cg[1], cg[2]),
        mass,
        damping,
        stiffness,
    })
}

/// The values a WAMIT `.out` run log states about the body.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RunSummary {
    pub gravity: Option<f64>,
    pub length_scale: Option<f64>,
    /// Absent from the logs of older WAMIT versions.
    pub water_density: Option<f64>,
    /// VOLX, VOLY, VOLZ (m³ at ULEN = 1).
    pub volumes: Option<[f64; 3]>,
    /// Centre of buoyancy, WAMIT axes.
    pub centre_of_buoyancy: Option<Vector3<f64>>,
    /// Centre of gravity, WAMIT axes. A run with `.frc` alternative 1 may state
    /// only the VCG: X and Y are then zero, as that alternative means.
    pub centre_of_gravity: Option<Vector3<f64>>,
    /// The body origin in global axes: XBODY, YBODY, ZBODY (m) and PHIBODY (°).
    pub body_origin: Option<[f64; 4]>,
}

impl RunSummary {
    /// ∇ as the mean of the three divergence-theorem volumes (as MSS does).
    pub fn volume(&self) -> Option<f64> {
        self.volumes.map(|v| (v[0] + v[1] + v[2]) / 3.0)
    }
    pub fn centre_of_buoyancy_body(&self) -> Option<Vector3<f64>> {
        self.centre_of_buoyancy.as_ref().map(wamit_point_to_body)
    }
    pub fn centre_of_gravity_body(&self) -> Option<Vector3<f64>> {
        self.centre_of_gravity.as_ref().map(wamit_point_to_body)
    }
}

/// The rows of a WAMIT coefficient file (non-blank lines) and its periods
/// (runs of one first token: WAMIT and `hydro export` write a period's rows
/// together), for an export's completeness check.
pub fn row_and_period_counts(text: &str) -> (usize, usize) {
    let mut rows = 0;
    let mut periods = 0;
    let mut last: Option<&str> = None;
    for first in text.lines().filter_map(|l| l.split_whitespace().next()) {
        rows += 1;
        if last != Some(first) {
            periods += 1;
            last = Some(first);
        }
    }
    (rows, periods)
}

/// Reads the header of a WAMIT `.out` file (first occurrence of each value).
/// Gravity, length scale and density must be finite and positive; a
/// `Center of Gravity` line may hold the three coordinates or the VCG alone.
pub fn parse_out(path: &Path, text: &str) -> Result<RunSummary, InputError> {
    parse_out_lines(path, text.lines().map(Ok))
}

/// [`parse_out`] straight from the file, reading only as far as the values it
/// states (a run log is megabytes long; its header is the first few kilobytes).
pub fn read_out(path: &Path) -> Result<RunSummary, InputError> {
    use std::io::BufRead;
    use std::io::Read;
    let limit = crate::input::file_access::SizeLimit::Data;
    let file = crate::input::file_access::open(path)?.file;
    // The bound ends a read of a device or a pipe; a line is cut there too.
    let lines = std::io::BufReader::new(file.take(limit.bytes()))
        .lines()
        .map(|l| {
            l.map_err(|e| {
                let what = if e.kind() == std::io::ErrorKind::InvalidData {
                    "not a text file (invalid UTF-8)".to_string()
                } else {
                    format!("cannot read file: {e}")
                };
                InputError::new(path, what)
            })
        });
    parse_out_lines(path, lines)
}

/// The `.out`'s header values and per period its coefficient blocks, in
/// file order. Its length is its format.
fn parse_out_lines<S: AsRef<str>>(
    path: &Path,
    lines: impl Iterator<Item = Result<S, InputError>>,
) -> Result<RunSummary, InputError> {
    let mut s = RunSummary::default();
    let after = |line: &str, label: &str| -> Option<String> {
        line.find(label)
            .map(|p| line[p + label.len()..].to_string())
    };
    for (idx, raw) in lines.enumerate() {
        let raw = raw?;
        let raw = raw.as_ref();
        let line_no = idx + 1;
        // The numbers that follow a label, up to `want` of them.
        let numbers_after = |rest: &str, want: usize| -> Vec<f64> {
            rest.split_whitespace()
                .take(want)
                .map_while(|t| t.parse::<f64>().ok().filter(|v| v.is_finite()))
                .collect()
        };
        let parse = |rest: String, want: usize, what: &str| -> Result<Vec<f64>, InputError> {
            let values = numbers_after(&rest, want);
            if values.len() < want {
                return Err(InputError::new(
                    path,
                    format!("{what}: expected {want} finite numbers"),
                )
                .at_line(line_no));
            }
            Ok(values)
        };
        let positive = |rest: String, what: &str| -> Result<f64, InputError> {
            let v = parse(rest, 1, what)?[0];
            if v > 0.0 {
                Ok(v)
            } else {
                Err(
                    InputError::new(path, format!("{what}: expected a positive number, got {v}"))
                        .at_line(line_no),
                )
            }
        };
        if s.gravity.is_none()
            && let Some(rest) = after(raw, "Gravity:")
        {
            s.gravity = Some(positive(rest, "Gravity")?);
        }
        if s.length_scale.is_none()
            && let Some(rest) = after(raw, "Length scale:")
        {
            s.length_scale = Some(positive(rest, "Length scale")?);
        }
        if s.water_density.is_none()
            && let Some(rest) = after(raw, "Water density:")
        {
            s.water_density = Some(positive(rest, "Water density")?);
        }
        if s.volumes.is_none()
            && let Some(rest) = after(raw, "Volumes (VOLX,VOLY,VOLZ):")
        {
            let v = parse(rest, 3, "Volumes")?;
            s.volumes = Some([v[0], v[1], v[2]]);
        }
        if s.centre_of_buoyancy.is_none()
            && let Some(rest) = after(raw, "Center of Buoyancy (Xb,Yb,Zb):")
        {
            let v = parse(rest, 3, "Center of Buoyancy")?;
            s.centre_of_buoyancy = Some(Vector3::new(v[0], v[1], v[2]));
        }
        if s.body_origin.is_none() && raw.trim_start().starts_with("XBODY =") {
            let mut v = [0.0; 4];
            for (k, label) in ["XBODY =", "YBODY =", "ZBODY =", "PHIBODY ="]
                .iter()
                .enumerate()
            {
                let rest = after(raw, label).unwrap_or_default();
                v[k] = parse(rest, 1, label.trim_end_matches(" ="))?[0];
            }
            s.body_origin = Some(v);
        }
        if s.centre_of_gravity.is_none()
            && let Some(rest) = after(raw, "(Xg,Yg,Zg):")
        {
            let v = numbers_after(&rest, 3);
            s.centre_of_gravity = Some(match v[..] {
                [x, y, z] => Vector3::new(x, y, z),
                [vcg] => Vector3::new(0.0, 0.0, vcg),
                _ => {
                    return Err(InputError::new(
                        path,
                        "Center of Gravity: expected Xg Yg Zg, or the VCG alone",
                    )
                    .at_line(line_no));
                }
            });
        }
        if s.centre_of_gravity.is_some()
            && s.volumes.is_some()
            && s.gravity.is_some()
            && s.water_density.is_some()
        {
            break;
        }
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn negative_diagonal_round_off_is_kept_and_sign_errors_refused() {
        // A sphere about its centre: translations 68.7, 68.7, 131 m³, rotations
        // round-off near zero (−1.1e-3, −1.8e-4 m⁵): allowed, since T^(5/3) =
        // 3.4e3 m⁵ sets the rotational scale.
        let rows = |a11: &str, a44: &str| {
            format!(
                "2.0 1 1 {a11} 0\n2.0 2 2 68.7 0\n2.0 3 3 131.4 0\n2.0 4 4 {a44} 0\n2.0 5 5 -1.8e-4 0\n"
            )
        };
        let path = Path::new("s.1");
        let ok = parse_added_mass_export(path, &rows("68.7", "-1.14e-3"), None).unwrap();
        assert_eq!(ok.periods[0].1[(3, 3)], -1.14e-3);
        // A sign error of a translation, or a rotation beyond round-off.
        let e = parse_added_mass_export(path, &rows("-68.7", "-1.14e-3"), None).unwrap_err();
        assert!(
            e.to_string().contains("s.1:1: diagonal added mass A11"),
            "{e}"
        );
        let e = parse_added_mass_export(path, &rows("68.7", "-0.1"), None).unwrap_err();
        assert!(
            e.to_string().contains("s.1:4: diagonal added mass A44"),
            "{e}"
        );
    }

    #[test]
    fn scale_powers() {
        assert_eq!(added_mass_scale_power(2, 2), 3);
        assert_eq!(added_mass_scale_power(2, 4), 4);
        assert_eq!(added_mass_scale_power(3, 5), 5);
    }

    #[test]
    fn frc_alternative_one_and_two_are_told_apart() {
        let alt1 = "title\n1 0 1 0 0 0 0 0 0\n2.5\n10 0 1\n0 60 0\n1 0 62\n0\n0\n";
        match parse_frc(Path::new("a.frc"), alt1).unwrap() {
            ForceControl::Radii { vcg, radii } => {
                assert_eq!(vcg, 2.5);
                assert_eq!(radii[(1, 1)], 60.0);
                assert_eq!(radii[(0, 2)], 1.0);
            }
            other => panic!("{other:?}"),
        }
        let alt2 = "title\n1 0 1 1 0 0 0 0 1\n1025\n1 0 2\n0\n0\n0\n0\n0\n";
        match parse_frc(Path::new("b.frc"), alt2).unwrap() {
            ForceControl::Matrices { rho, mass, .. } => {
                assert_eq!(rho, 1025.0);
                assert!(mass.is_none());
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn crlf_and_title_lines() {
        let text = "title line\r\n -1 3 3 1.0\r\n 0 3 3 0.5\r\n 10.0 3 3 0.7 0.1\r\n";
        let f = parse_added_mass(Path::new("x.1"), text).unwrap();
        assert_eq!(f.periods.len(), 1);
        assert_eq!(f.zero_frequency.unwrap()[(2, 2)], 1.0);
    }
}
