//! WAMIT low-order geometry (`.gdf`), parsed as it is read.

use super::weld::{largest_magnitude, weld};
use crate::input::{InputError, finite_number};
use crate::physics::mesh::Mesh;
use rayon::prelude::*;
use std::io::Read;
use std::path::Path;

/// 10^k for the exact fast path of [`plain_decimal`].
const POWERS_OF_TEN: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// Whether the eight bytes of `word` are all ASCII digits.
#[inline]
fn eight_digits(word: u64) -> bool {
    let a = word.wrapping_add(0x4646_4646_4646_4646);
    let b = word.wrapping_sub(0x3030_3030_3030_3030);
    (a | b) & 0x8080_8080_8080_8080 == 0
}

/// The value of eight ASCII digits (first digit in the lowest byte).
#[inline]
fn eight_digit_value(word: u64) -> u64 {
    let mask = 0x0000_00FF_0000_00FF;
    let mul1 = 0x000F_4240_0000_0064; // 100 + (1000000 << 32)
    let mul2 = 0x0000_2710_0000_0001; // 1 + (10000 << 32)
    let v = word.wrapping_sub(0x3030_3030_3030_3030);
    let v = v.wrapping_mul(10).wrapping_add(v >> 8);
    ((v & mask)
        .wrapping_mul(mul1)
        .wrapping_add(((v >> 16) & mask).wrapping_mul(mul2)))
        >> 32
}

/// A plain decimal `[-+]digits[.digits]` at the start of `s` that ends at
/// whitespace or the end, with at most 15 digits: the integer mantissa and 10^k
/// are then exact in f64 and one IEEE division rounds correctly (Clinger's fast
/// path). `None` for anything else, which the general parser takes.
#[inline]
fn plain_decimal(s: &[u8]) -> Option<(f64, usize)> {
    let mut i = usize::from(matches!(s.first(), Some(b'-' | b'+')));
    let negative = s.first() == Some(&b'-');
    let start = i;
    let mut mantissa = 0u64;
    while i < s.len() && s[i].is_ascii_digit() {
        mantissa = mantissa
            .wrapping_mul(10)
            .wrapping_add(u64::from(s[i] - b'0'));
        i += 1;
    }
    let integer_digits = i - start;
    let mut decimals = 0;
    if i < s.len() && s[i] == b'.' {
        i += 1;
        let f = i;
        // Eight digits at a time (SWAR), then one by one.
        while i + 8 <= s.len() {
            let word = u64::from_le_bytes(s[i..i + 8].try_into().unwrap());
            if !eight_digits(word) {
                break;
            }
            mantissa = mantissa
                .wrapping_mul(100_000_000)
                .wrapping_add(eight_digit_value(word));
            i += 8;
        }
        while i < s.len() && s[i].is_ascii_digit() {
            mantissa = mantissa
                .wrapping_mul(10)
                .wrapping_add(u64::from(s[i] - b'0'));
            i += 1;
        }
        decimals = i - f;
    }
    // At most 15 digits in all keeps the mantissa below 2^53: exact.
    if integer_digits + decimals == 0
        || integer_digits + decimals > 15
        || (i < s.len() && !s[i].is_ascii_whitespace())
    {
        return None;
    }
    let v = mantissa as f64 / POWERS_OF_TEN[decimals];
    Some((if negative { -v } else { v }, i))
}

/// Appends the numbers of `text`, up to `limit` in `out` in all, and returns
/// the newlines passed; on a token that is not a finite number, returns its
/// byte offset in `text`.
fn numbers_in(text: &[u8], limit: usize, out: &mut Vec<f64>) -> Result<usize, usize> {
    let end = text.len();
    let (mut i, mut lines) = (0, 0);
    while out.len() < limit {
        while i < end && text[i].is_ascii_whitespace() {
            lines += usize::from(text[i] == b'\n');
            i += 1;
        }
        if i == end {
            break;
        }
        if let Some((v, used)) = plain_decimal(&text[i..]) {
            out.push(v);
            i += used;
            continue;
        }
        // Exponents, long mantissas, a Fortran `D`: the general parser.
        let s = i;
        while i < end && !text[i].is_ascii_whitespace() {
            i += 1;
        }
        out.push(finite_number(&text[s..i]).ok_or(s)?);
    }
    Ok(lines)
}

/// Parses `text` into `out` (up to `limit` numbers in all) on both cores when
/// it is long: it is split at whitespace near its middle, the first half parsed
/// straight into `out` while the second goes into `scratch`. Returns the
/// newlines passed, or the byte offset of the first bad token.
fn parse_numbers(
    text: &[u8],
    limit: usize,
    out: &mut Vec<f64>,
    scratch: &mut Vec<f64>,
) -> Result<usize, usize> {
    if text.len() < 1 << 20 {
        return numbers_in(text, limit, out);
    }
    let mut mid = text.len() / 2;
    while mid < text.len() && !text[mid].is_ascii_whitespace() {
        mid += 1;
    }
    let (head, tail) = text.split_at(mid);
    // A number takes at least two bytes with its separator.
    out.reserve((head.len() / 2).min(limit - out.len()));
    scratch.clear();
    let (first, second) = rayon::join(
        || numbers_in(head, limit, out),
        || numbers_in(tail, limit, scratch),
    );
    let lines = first?;
    if out.len() >= limit {
        return Ok(lines);
    }
    let room = limit - out.len();
    out.extend(scratch.iter().take(room));
    match second {
        Err(at) if scratch.len() < room => Err(mid + at),
        Err(_) => Ok(lines),
        Ok(more) => Ok(lines + more),
    }
}

/// A WAMIT low-order geometry file: title, `ULEN GRAV`, `ISX ISY`, `NPAN`, then
/// 4 vertices (12 numbers, free format) a panel. ISX = 1 / ISY = 1 mirror the
/// panels about x = 0 / y = 0 into the full hull. The coordinates are dimensional:
/// ULEN only scales WAMIT's non-dimensional outputs, not its geometry (WAMIT
/// manual; Capytaine and meshmagick read GDF files the same way).
pub fn parse_gdf(path: &Path, text: &str) -> Result<Mesh, InputError> {
    read_gdf_stream(path, text.as_bytes(), text.len())
}

/// A GDF read from `source` (`length` bytes long, if known) as it is read.
pub(super) fn read_gdf_stream(
    path: &Path,
    source: impl Read,
    length: usize,
) -> Result<Mesh, InputError> {
    let (coordinates, panels, mirrors) = read_gdf(path, source, length)?;
    weld_gdf(path, &coordinates, panels, &mirrors)
}

fn weld_gdf(path: &Path, c: &[f64], panels: usize, mirrors: &[usize]) -> Result<Mesh, InputError> {
    let point = |k: usize, v: usize| {
        let b = 12 * k + 3 * v;
        [c[b], c[b + 1], c[b + 2]]
    };
    let size = largest_magnitude(c[..12 * panels].par_iter().copied());
    weld(path, panels, 4, &point, size, mirrors)
}

/// Bytes read from a GDF at a time: the text is parsed chunk by chunk, so only
/// the coordinates, never the whole file, are held in memory.
const GDF_CHUNK: usize = 4 << 20;

/// Reads more of `source` into `buf` (at most `GDF_CHUNK`); false at its end.
/// (`read_to_end` fills the spare capacity without zeroing it first.)
fn fill(path: &Path, source: &mut impl Read, buf: &mut Vec<u8>) -> Result<bool, InputError> {
    let start = buf.len();
    buf.reserve(GDF_CHUNK);
    source
        .by_ref()
        .take(GDF_CHUNK as u64)
        .read_to_end(buf)
        .map_err(|e| InputError::new(path, format!("cannot read file: {e}")))?;
    Ok(buf.len() > start)
}

fn newlines(bytes: &[u8]) -> usize {
    bytes.iter().filter(|&&b| b == b'\n').count()
}

/// The coordinates (12 a panel), the panel count and the mirror axes of a GDF
/// read from `source`.
fn read_gdf(
    path: &Path,
    mut source: impl Read,
    length: usize,
) -> Result<(Vec<f64>, usize, Vec<usize>), InputError> {
    let mut buf: Vec<u8> = Vec::new();
    let mut more = fill(path, &mut source, &mut buf)?;
    while more && newlines(&buf) < 4 {
        more = fill(path, &mut source, &mut buf)?;
    }
    if buf.iter().all(|b| b.is_ascii_whitespace()) {
        return Err(InputError::new(
            path,
            "empty file: expected a WAMIT .gdf geometry",
        ));
    }
    // The four header lines and where the coordinates start.
    let mut lines: Vec<String> = Vec::with_capacity(4);
    let mut body = 0;
    for line in buf.split_inclusive(|&b| b == b'\n').take(4) {
        lines.push(String::from_utf8_lossy(line).into_owned());
        body += line.len();
    }
    let header = |k: usize, want: usize, what: &str| -> Result<Vec<f64>, InputError> {
        let line = lines.get(k).ok_or_else(|| {
            InputError::new(path, format!("file ends early: expected {what}")).at_line(k + 1)
        })?;
        let v: Vec<f64> = line
            .split_whitespace()
            .take(want)
            .map_while(|t| t.parse::<f64>().ok())
            .filter(|v| v.is_finite())
            .collect();
        if v.len() < want {
            return Err(
                InputError::new(path, format!("expected {what} ({want} numbers)")).at_line(k + 1),
            );
        }
        Ok(v)
    };
    // ULEN is checked, not applied (see above).
    let ulen = header(1, 2, "ULEN GRAV")?[0];
    if ulen.is_nan() || ulen <= 0.0 {
        return Err(InputError::new(
            path,
            format!("ULEN = {ulen}: expected a positive length scale"),
        )
        .at_line(2));
    }
    let sym = header(2, 2, "ISX ISY")?;
    let mut mirrors = Vec::new();
    for (flag, axis) in [(sym[0], 0usize), (sym[1], 1usize)] {
        if flag == 1.0 {
            mirrors.push(axis);
        } else if flag != 0.0 {
            return Err(
                InputError::new(path, format!("symmetry flag {flag}: expected 0 or 1")).at_line(3),
            );
        }
    }
    let npan = header(3, 1, "the number of panels NPAN")?[0];
    if !(npan >= 1.0 && npan.fract() == 0.0 && npan < 1e8) {
        return Err(InputError::new(
            path,
            format!("NPAN = {npan}: expected a positive whole number"),
        )
        .at_line(4));
    }
    let npan = npan as usize;
    let want = 12 * npan;
    // A header may claim more panels than the file holds: reserve no more than
    // its length could hold (a number takes two bytes with its separator).
    let mut coordinates: Vec<f64> = Vec::with_capacity(want.min(length / 2));
    let mut scratch: Vec<f64> = Vec::new();
    let mut line = 1 + newlines(&buf[..body]);
    let mut pos = body;
    loop {
        // Parse up to the last whitespace, so no number is cut in two.
        let cut = if more {
            buf[pos..]
                .iter()
                .rposition(|b| b.is_ascii_whitespace())
                .map_or(pos, |k| pos + k)
        } else {
            buf.len()
        };
        let region = &buf[pos..cut];
        let parsed = parse_numbers(region, want, &mut coordinates, &mut scratch);
        if let Err(at) = parsed {
            let token: String = String::from_utf8_lossy(&region[at..])
                .split_whitespace()
                .next()
                .unwrap_or("")
                .chars()
                .take(40)
                .collect();
            return Err(InputError::new(
                path,
                format!("expected a vertex coordinate, got '{token}'"),
            )
            .at_line(line + newlines(&region[..at])));
        }
        line += parsed.unwrap_or(0);
        if coordinates.len() >= want || !more {
            break;
        }
        buf.drain(..cut);
        pos = 0;
        more = fill(path, &mut source, &mut buf)?;
    }
    if coordinates.len() < want {
        return Err(InputError::new(
            path,
            format!(
                "file ends early: NPAN = {npan} needs {want} coordinates, found {}",
                coordinates.len()
            ),
        )
        .at_line(line.saturating_sub(usize::from(buf.ends_with(b"\n")))));
    }
    Ok((coordinates, npan, mirrors))
}
