//! WAMIT low-order geometry (`.gdf`), parsed as it is read.

use super::exact_weld::ExactWelder;
use super::{ReadAt, read_onto, split_near};
use crate::input::{InputError, finite_number};
use crate::physics::mesh::Mesh;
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

/// Parses numbers from `text[*pos..]` into `out` until it holds `max` or the
/// text ends, leaving `*pos` after the last one; on a token that is not a
/// finite number, returns its offset in `text`.
fn parse_numbers(
    text: &[u8],
    pos: &mut usize,
    max: usize,
    out: &mut Vec<f64>,
) -> Result<(), usize> {
    let end = text.len();
    let mut i = *pos;
    while out.len() < max {
        while i < end && text[i].is_ascii_whitespace() {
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
        match finite_number(&text[s..i]) {
            Some(v) => out.push(v),
            None => {
                *pos = s;
                return Err(s);
            }
        }
    }
    *pos = i;
    Ok(())
}

/// Bytes read from a GDF at a time by each reading thread: the text is parsed
/// chunk by chunk, so neither the file nor its coordinates are held in memory.
const GDF_CHUNK: usize = 4 << 20;

/// Files with at least this many bytes of panels are read in two halves at once.
const TWO_HALVES: u64 = 1 << 20;

/// Numbers parsed at a time before they are welded (a multiple of 3).
const BATCH: usize = 3 * 512;

/// The parse of one stretch of the panel numbers: welded as they come.
struct Stretch {
    welder: ExactWelder,
    /// Numbers parsed and not yet welded (fewer than a point's 3).
    batch: Vec<f64>,
    /// Numbers parsed in all, and the most wanted.
    count: usize,
    limit: usize,
    /// The file offset of a token that is not a number, where parsing stopped.
    bad_token: Option<u64>,
}

impl Stretch {
    fn new(limit: usize, welder: ExactWelder) -> Self {
        Stretch {
            welder,
            batch: Vec::with_capacity(BATCH + 3),
            count: 0,
            limit,
            bad_token: None,
        }
    }

    /// Parses and welds the bytes `[from, to)` of `source`, a chunk at a time,
    /// until the limit or a bad token.
    fn read(
        &mut self,
        path: &Path,
        source: &(impl ReadAt + ?Sized),
        from: u64,
        to: u64,
    ) -> Result<(), InputError> {
        let mut buf: Vec<u8> = Vec::with_capacity(GDF_CHUNK + 4096);
        // The file offset of buf[0], and how far the file has been read.
        let (mut offset, mut read_to) = (from, from);
        while self.count < self.limit && self.bad_token.is_none() {
            let want = (to - read_to).min(GDF_CHUNK as u64) as usize;
            let got = read_onto(path, source, &mut buf, read_to, want)?;
            read_to += got as u64;
            let more = got > 0 && read_to < to;
            // Parse up to the last whitespace, so no number is cut in two.
            let cut = if more {
                buf.iter()
                    .rposition(|b| b.is_ascii_whitespace())
                    .unwrap_or(0)
            } else {
                buf.len()
            };
            self.parse(&buf[..cut], offset);
            if !more {
                break;
            }
            buf.drain(..cut);
            offset += cut as u64;
        }
        Ok(())
    }

    /// Parses and welds the numbers of `text` (at file offset `offset`).
    fn parse(&mut self, text: &[u8], offset: u64) {
        let mut pos = 0;
        while self.count < self.limit {
            let before = self.batch.len();
            let max = before + BATCH.min(self.limit - self.count);
            let parsed = parse_numbers(text, &mut pos, max, &mut self.batch);
            self.count += self.batch.len() - before;
            let whole = self.batch.len() / 3 * 3;
            self.welder.add(&self.batch[..whole]);
            self.batch.drain(..whole);
            if let Err(at) = parsed {
                self.bad_token = Some(offset + at as u64);
                return;
            }
            if self.batch.len() + whole < max {
                return; // the text is used up
            }
        }
    }
}

/// A WAMIT low-order geometry file: title, `ULEN GRAV`, `ISX ISY`, `NPAN`, then
/// 4 vertices (12 numbers, free format) a panel. ISX = 1 / ISY = 1 mirror the
/// panels about x = 0 / y = 0 into the full hull. The coordinates are dimensional:
/// ULEN only scales WAMIT's non-dimensional outputs, not its geometry (WAMIT
/// manual; Capytaine and meshmagick read GDF files the same way).
pub fn parse_gdf(path: &Path, text: &str) -> Result<Mesh, InputError> {
    read_gdf(path, text.as_bytes(), text.len() as u64)
}

/// A GDF of `length` bytes read from `source`. A large one is read in two
/// halves at once, split at a line break, each half parsed and welded by
/// exact coordinates as it is read ([`ExactWelder`]). The second half is
/// parsed as if its first line began a vertex, as it does wherever a file
/// keeps its vertices whole on their lines (every writer we know); when the
/// first half's count says otherwise, the first half's reader reads on
/// through the second itself.
pub(super) fn read_gdf(
    path: &Path,
    source: &(impl ReadAt + ?Sized),
    length: u64,
) -> Result<Mesh, InputError> {
    let (npan, mirrors, body) = read_header(path, source)?;
    let limit = 12 * npan;
    // A header may claim more panels than the file holds: reserve no more than
    // its length could hold (a point takes six bytes with its separators).
    let points = (4 * npan).min((length / 6) as usize + 16);
    // Each mirror plane doubles the panels.
    super::ensure_room(path, points << mirrors.len())?;
    let half = length.saturating_sub(body) / 2;
    let middle = if length.saturating_sub(body) >= TWO_HALVES {
        // After the line break that ends the line holding the middle.
        split_near(path, source, body + half, |_| true)?
    } else {
        None
    };
    // A closed mesh of quadrilaterals has about one vertex a panel; the first
    // half's welder takes the second's points and vertices too.
    let mut first = Stretch::new(limit, ExactWelder::new(points / 8, points / 4, points));
    let (first_read, second) = match middle {
        None => (first.read(path, source, body, length), None),
        Some(mid) => {
            let mut second =
                Stretch::new(limit, ExactWelder::new(points / 8, points / 8, points / 2));
            let (a, b) = rayon::join(
                || first.read(path, source, body, mid),
                || second.read(path, source, mid, length),
            );
            (a, Some((mid, b.map(|()| second))))
        }
    };
    first_read?;
    let welder = match second {
        _ if first.count == limit || first.bad_token.is_some() => first.welder,
        None => first.welder,
        // The second half began within a vertex: read it on from the first.
        Some((mid, _)) if !first.count.is_multiple_of(3) => {
            first.read(path, source, mid, length)?;
            first.welder
        }
        Some((_, second)) => {
            let second = second?;
            let room = limit - first.count;
            first.count += second.count.min(room);
            if second.count < room {
                first.bad_token = second.bad_token;
            }
            first.welder.then(second.welder, room / 3)
        }
    };
    if let Some(at) = first.bad_token {
        let mut window = Vec::new();
        read_onto(path, source, &mut window, at, 64)?;
        let token: String = String::from_utf8_lossy(&window)
            .split_whitespace()
            .next()
            .unwrap_or("")
            .chars()
            .take(40)
            .collect();
        return Err(
            InputError::new(path, format!("expected a vertex coordinate, got '{token}'"))
                .at_line(1 + newlines_before(path, source, at)?),
        );
    }
    if first.count < limit {
        let ends_with_newline = {
            let mut last = Vec::new();
            read_onto(path, source, &mut last, length.saturating_sub(1), 1)?;
            last == b"\n"
        };
        let lines = 1 + newlines_before(path, source, length)?;
        return Err(InputError::new(
            path,
            format!(
                "file ends early: NPAN = {npan} needs {limit} coordinates, found {}",
                first.count
            ),
        )
        .at_line(lines.saturating_sub(usize::from(ends_with_newline))));
    }
    debug_assert_eq!(welder.points(), 4 * npan);
    welder.into_mesh(path, 4, &mirrors)
}

/// The line breaks in the first `end` bytes of `source` (for error messages).
fn newlines_before(
    path: &Path,
    source: &(impl ReadAt + ?Sized),
    end: u64,
) -> Result<usize, InputError> {
    let (mut count, mut offset, mut buf) = (0, 0u64, Vec::new());
    while offset < end {
        buf.clear();
        let got = read_onto(
            path,
            source,
            &mut buf,
            offset,
            GDF_CHUNK.min((end - offset) as usize),
        )?;
        if got == 0 {
            break;
        }
        count += buf.iter().filter(|&&b| b == b'\n').count();
        offset += got as u64;
    }
    Ok(count)
}

/// NPAN, the mirror axes and the offset of the first panel from the four
/// header lines.
fn read_header(
    path: &Path,
    source: &(impl ReadAt + ?Sized),
) -> Result<(usize, Vec<usize>, u64), InputError> {
    // Four lines, and text beyond blank lines (or the whole file).
    let (mut buf, mut breaks, mut blank) = (Vec::new(), 0, true);
    loop {
        let offset = buf.len() as u64;
        let got = read_onto(path, source, &mut buf, offset, 64 << 10)?;
        let read = &buf[buf.len() - got..];
        breaks += read.iter().filter(|&&b| b == b'\n').count();
        blank &= read.iter().all(|b| b.is_ascii_whitespace());
        if got == 0 || (breaks >= 4 && !blank) {
            break;
        }
    }
    if blank {
        return Err(InputError::new(
            path,
            "empty file: expected a WAMIT .gdf geometry",
        ));
    }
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
    Ok((npan as usize, mirrors, body as u64))
}
