//! The layout VERES's files (`.re7`, `.re8`) share: numbered lines of
//! whitespace-separated numbers, and the header of the run's constants and
//! dimensions that opens each.

use crate::input::{InputError, finite_number};
use nalgebra::Matrix6;
use std::path::Path;

/// Numbered lines, for errors that say where (VERES's files are read line by
/// line, a record a line).
pub(super) struct Lines<'a> {
    pub(super) path: &'a Path,
    pub(super) lines: Vec<&'a str>,
    pub(super) at: usize,
}

impl<'a> Lines<'a> {
    pub(super) fn next(&mut self, what: &str) -> Result<(usize, &'a str), InputError> {
        let k = self.at;
        let line = self.lines.get(k).ok_or_else(|| {
            InputError::new(self.path, format!("file ends early: expected {what}")).at_line(k + 1)
        })?;
        self.at += 1;
        Ok((k + 1, line))
    }
    pub(super) fn numbers(&mut self, want: usize, what: &str) -> Result<Vec<f64>, InputError> {
        let (n, line) = self.next(what)?;
        let v: Vec<f64> = line
            .split_whitespace()
            .map(|t| finite_number(t.as_bytes()))
            .collect::<Option<_>>()
            .ok_or_else(|| {
                InputError::new(self.path, format!("{what}: expected finite numbers")).at_line(n)
            })?;
        if v.len() < want {
            return Err(InputError::new(
                self.path,
                format!("{what}: expected {want} numbers, found {}", v.len()),
            )
            .at_line(n));
        }
        Ok(v)
    }
    pub(super) fn matrix(&mut self, what: &str) -> Result<Matrix6<f64>, InputError> {
        let mut m = Matrix6::zeros();
        for i in 0..6 {
            let row = self.numbers(6, &format!("{what}, row {}", i + 1))?;
            for j in 0..6 {
                m[(i, j)] = row[j];
            }
        }
        Ok(m)
    }
}

/// The header VERES's files share: ρ g; Lpp B T; LCG VCG; (`.re7` version 2:
/// `-1 2`); NVEL NHEAD NFREQ NDOF.
#[derive(Clone, Copy)]
pub(super) struct Header {
    pub(super) rho: f64,
    pub(super) g: f64,
    pub(super) lpp: f64,
    pub(super) breadth: f64,
    pub(super) draught: f64,
    pub(super) lcg: f64,
    pub(super) vcg: f64,
    pub(super) version2: bool,
    pub(super) nvel: usize,
    pub(super) nhead: usize,
    pub(super) nfreq: usize,
}

impl Header {
    /// A size claim the file cannot hold is refused before reading on: from
    /// the line `l` is at, NVEL speed lines, NHEAD heading lines a speed and
    /// `per_frequency` lines a frequency.
    pub(super) fn check_length(&self, l: &Lines, per_frequency: usize) -> Result<(), InputError> {
        let Header {
            nvel, nhead, nfreq, ..
        } = *self;
        let needed = l.at + nvel * (1 + nhead * (1 + nfreq * per_frequency));
        if l.lines.len() < needed {
            return Err(InputError::new(
                l.path,
                format!(
                    "file ends early: {nvel} speeds × {nhead} headings × {nfreq} frequencies need {needed} lines, found {}",
                    l.lines.len()
                ),
            ));
        }
        Ok(())
    }
}

/// Reads the header after the six title lines (`kind`: `.re7`, `.re8`).
pub(super) fn read_header(l: &mut Lines, kind: &str) -> Result<Header, InputError> {
    let path = l.path;
    if l.lines.len() < 7 {
        return Err(InputError::new(
            path,
            format!("file ends early: expected the six title lines of a VERES {kind}"),
        ));
    }
    let positive = |v: f64, what: &str, line: usize| -> Result<f64, InputError> {
        if v > 0.0 {
            Ok(v)
        } else {
            Err(
                InputError::new(path, format!("{what} = {v}: expected a positive number"))
                    .at_line(line),
            )
        }
    };
    let rg = l.numbers(2, "rho g")?;
    let (rho, g) = (positive(rg[0], "rho", 7)?, positive(rg[1], "g", 7)?);
    let lbt = l.numbers(3, "Lpp B T")?;
    let (lpp, breadth, draught) = (
        positive(lbt[0], "Lpp", 8)?,
        positive(lbt[1], "B", 8)?,
        positive(lbt[2], "T", 8)?,
    );
    let cg = l.numbers(2, "LCG VCG")?;
    // Version 2 has a line `-1 2` here; version 1 goes on with the counts.
    let (n, line) = l.next("NVEL NHEAD NFREQ NDOF")?;
    let version2 = line.split_whitespace().count() == 2;
    if !version2 {
        l.at -= 1;
    }
    let counts = l.numbers(4, "NVEL NHEAD NFREQ NDOF")?;
    let count_line = if version2 { n + 1 } else { n };
    let count = |v: f64, what: &str, max: f64| -> Result<usize, InputError> {
        if v >= 1.0 && v <= max && v.fract() == 0.0 {
            Ok(v as usize)
        } else {
            Err(InputError::new(
                path,
                format!("{what} = {v}: expected a whole number 1 … {max}"),
            )
            .at_line(count_line))
        }
    };
    let (nvel, nhead, nfreq) = (
        count(counts[0], "NVEL", 1000.0)?,
        count(counts[1], "NHEAD", 1000.0)?,
        count(counts[2], "NFREQ", 10000.0)?,
    );
    if counts[3] != 6.0 {
        return Err(
            InputError::new(path, format!("NDOF = {}: expected 6", counts[3])).at_line(count_line),
        );
    }
    Ok(Header {
        rho,
        g,
        lpp,
        breadth,
        draught,
        lcg: cg[0],
        vcg: cg[1],
        version2,
        nvel,
        nhead,
        nfreq,
    })
}
