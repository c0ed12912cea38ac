//! Hull meshes: WAMIT low-order `.gdf` and STL (ASCII or binary), read in the z-up
//! convention of WAMIT and most CAD programs (x forward, y to port, z up, origin at
//! CO on the still waterline) and turned into BODY axes (x, −y, −z), a rotation
//! that keeps the outward normals outward.
//!
//! Each reader parses straight into flat arrays (no allocation per panel) and
//! welds vertices through one hash table; the mesh's edge topology is then found
//! once, by a radix sort of its edges.

use super::{InputError, finite_number};
use crate::physics::mesh::{MAX_VERTICES, Mesh};
use nalgebra::Vector3;
use rayon::prelude::*;
use std::io::Read;
use std::path::Path;

/// Joins vertices closer than a tolerance (GDF and STL list every panel's
/// vertices apart) and drops repeated vertices within a face (WAMIT writes
/// triangles as quadrilaterals with a repeated vertex). Vertices are numbered
/// in order of first appearance.
struct Welder {
    inverse_tolerance: f64,
    table: CellTable,
    /// A small direct-mapped cache of the table: panels listed in order share
    /// their vertices with panels a few hundred places before them at most,
    /// and this spares most lookups a trip to the large, cache-cold table.
    cache: Vec<([i32; 3], u32)>,
    vertices: Vec<Vector3<f64>>,
    offsets: Vec<u32>,
    indices: Vec<u32>,
}

/// Entries of the direct-mapped cache (a power of two; 64 KiB).
const CACHE: usize = 4096;

/// An open-addressing table from grid cells to vertex numbers, linear probing
/// at a load of at most ½: one entry is 16 bytes (the cell and the number), so
/// a lookup is nearly always a single cache line, where a general map with
/// separate control bytes costs two. (The weld's hot path; see `weld`.)
struct CellTable {
    entries: Vec<[u32; 4]>,
    mask: usize,
    len: usize,
}

const EMPTY: u32 = u32::MAX;

fn cell_hash(cell: &[i32; 3]) -> u64 {
    let [a, b, c] = cell.map(|v| v as u32 as u64);
    (a.wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ b.wrapping_mul(0xC2B2_AE3D_27D4_EB4F)
        ^ c.wrapping_mul(0x1656_67B1_9E37_79F9))
    .rotate_left(29)
    .wrapping_mul(0xD6E8_FEB8_6659_FD93)
}

impl CellTable {
    fn with_capacity(n: usize) -> Self {
        let slots = (2 * n.max(8)).next_power_of_two();
        CellTable {
            entries: vec![[0, 0, 0, EMPTY]; slots],
            mask: slots - 1,
            len: 0,
        }
    }
    /// The number stored for `cell`, or `new()` stored and returned.
    fn get_or_insert(&mut self, cell: [i32; 3], hash: u64, new: impl FnOnce() -> u32) -> u32 {
        if 2 * (self.len + 1) > self.entries.len() {
            self.grow();
        }
        let key = cell.map(|v| v as u32);
        let mut slot = (hash >> 32) as usize & self.mask;
        loop {
            let e = &mut self.entries[slot];
            if e[3] == EMPTY {
                let value = new();
                *e = [key[0], key[1], key[2], value];
                self.len += 1;
                return value;
            }
            if e[..3] == key {
                return e[3];
            }
            slot = (slot + 1) & self.mask;
        }
    }
    fn grow(&mut self) {
        let old = std::mem::take(&mut self.entries);
        *self = CellTable::with_capacity(old.len());
        for e in old.into_iter().filter(|e| e[3] != EMPTY) {
            let cell = [e[0] as i32, e[1] as i32, e[2] as i32];
            self.get_or_insert(cell, cell_hash(&cell), || e[3]);
        }
    }
}

impl Welder {
    /// A welder for about `panels` panels, its table sized for `capacity` of them.
    fn new(tolerance: f64, panels: usize, capacity: usize, per_panel: usize) -> Self {
        let mut offsets = Vec::with_capacity(panels + 1);
        offsets.push(0);
        // A closed mesh of quadrilaterals has about one vertex a panel, of
        // triangles one for two: reserving that spares the table its growth.
        let expected = if per_panel >= 4 {
            capacity
        } else {
            capacity / 2
        };
        Welder {
            inverse_tolerance: 1.0 / tolerance,
            table: CellTable::with_capacity(expected + 16),
            cache: vec![([i32::MIN; 3], 0); CACHE],
            vertices: Vec::with_capacity(expected + 16),
            offsets,
            indices: Vec::with_capacity(panels * per_panel),
        }
    }
    /// The grid cell of a point: each coordinate over the tolerance, rounded
    /// half away from zero (a truncating conversion after adding ±½, which
    /// compiles to one instruction where `round` is a library call). With the
    /// tolerance 1e-9 of the largest coordinate, a cell fits in 32 bits.
    fn cell(&self, p: &Vector3<f64>) -> [i32; 3] {
        let cell = |v: f64| {
            let q = v * self.inverse_tolerance;
            (q + 0.5f64.copysign(q)) as i32
        };
        [cell(p.x), cell(p.y), cell(p.z)]
    }
    /// The number of the vertex at `p`, a new one if none is within a cell.
    fn vertex(&mut self, p: Vector3<f64>) -> u32 {
        let cell = self.cell(&p);
        let hash = cell_hash(&cell);
        let slot = (hash >> (64 - CACHE.trailing_zeros())) as usize;
        let cached = self.cache[slot];
        if cached.0 == cell {
            return cached.1;
        }
        let vertices = &mut self.vertices;
        let i = self.table.get_or_insert(cell, hash, || {
            vertices.push(p);
            (vertices.len() - 1) as u32
        });
        self.cache[slot] = (cell, i);
        i
    }
    /// Adds a face from its points (BODY axes); one with fewer than three
    /// distinct vertices is dropped.
    fn face(&mut self, points: &[Vector3<f64>]) {
        let start = self.indices.len();
        for p in points {
            let i = self.vertex(*p);
            if self.indices.len() == start || self.indices.last() != Some(&i) {
                self.indices.push(i);
            }
        }
        while self.indices.len() > start + 1 && self.indices.last() == Some(&self.indices[start]) {
            self.indices.pop();
        }
        if self.indices.len() - start >= 3 {
            self.offsets.push(self.indices.len() as u32);
        } else {
            self.indices.truncate(start);
        }
    }
}

fn to_body(p: [f64; 3]) -> Vector3<f64> {
    Vector3::new(p[0], -p[1], -p[2])
}

/// Welds `panels` panels of `per_panel` points each, `point(panel, vertex)` in
/// file axes, into a mesh in BODY axes. `mirrors` lists the reflections the
/// file asks for (GDF symmetry flags): the panels are repeated mirrored about
/// each in turn, vertex order reversed so normals stay outward.
///
/// The two halves of the panel stream are welded at once, each into its own
/// table; the second half's vertices are then looked up in the first's, in
/// order, so the numbering is exactly that of one welder run over the whole
/// stream (first appearance).
fn weld(
    path: &Path,
    panels: usize,
    per_panel: usize,
    point: &(dyn Fn(usize, usize) -> [f64; 3] + Sync),
    mirrors: &[usize],
) -> Result<Mesh, InputError> {
    let size = (0..panels)
        .into_par_iter()
        .map(|k| {
            (0..per_panel).fold(0.0f64, |m, v| {
                let p = point(k, v);
                m.max(p[0].abs()).max(p[1].abs()).max(p[2].abs())
            })
        })
        .reduce(|| 0.0, f64::max);
    if size == 0.0 {
        return Err(InputError::new(path, "all vertices are at the origin"));
    }
    // Each reflection doubles the panels: (sign per axis, reversed order).
    let mut copies: Vec<([f64; 3], bool)> = vec![([1.0; 3], false)];
    for &axis in mirrors {
        let mirrored: Vec<([f64; 3], bool)> = copies
            .iter()
            .map(|(s, rev)| {
                let mut s = *s;
                s[axis] = -s[axis];
                (s, !rev)
            })
            .collect();
        copies.extend(mirrored);
    }
    let total = panels * copies.len();
    let tolerance = 1e-9 * size;
    // The first half's table takes the second's vertices too: sized for all.
    let weld_range = |from: usize, to: usize, capacity: usize| {
        let mut w = Welder::new(tolerance, to - from, capacity, per_panel);
        let mut points: Vec<Vector3<f64>> = Vec::with_capacity(per_panel);
        for n in from..to {
            let (sign, reversed) = copies[n / panels];
            let k = n % panels;
            points.clear();
            for v in 0..per_panel {
                let v = if reversed { per_panel - 1 - v } else { v };
                let p = point(k, v);
                points.push(to_body([p[0] * sign[0], p[1] * sign[1], p[2] * sign[2]]));
            }
            w.face(&points);
        }
        w
    };
    let mid = total / 2;
    let (mut first, second) = if total >= 4096 {
        rayon::join(
            || weld_range(0, mid, total),
            || weld_range(mid, total, total - mid),
        )
    } else {
        (weld_range(0, total, total), weld_range(total, total, 0))
    };
    // The second half's vertices, in order, into the first's numbering.
    let renumber: Vec<u32> = second
        .vertices
        .iter()
        .map(|v| {
            let cell = first.cell(v);
            let vertices = &mut first.vertices;
            first.table.get_or_insert(cell, cell_hash(&cell), || {
                vertices.push(*v);
                (vertices.len() - 1) as u32
            })
        })
        .collect();
    if first.vertices.len() >= MAX_VERTICES {
        return Err(InputError::new(
            path,
            format!("more than {MAX_VERTICES} vertices"),
        ));
    }
    let Welder {
        vertices,
        mut offsets,
        mut indices,
        table,
        ..
    } = first;
    drop(table);
    let base = indices.len() as u32;
    indices.extend(second.indices.iter().map(|&i| renumber[i as usize]));
    offsets.extend(second.offsets[1..].iter().map(|&o| o + base));
    if offsets.len() == 1 {
        return Err(InputError::new(
            path,
            "no panel with three distinct vertices",
        ));
    }
    Ok(Mesh::from_flat(vertices, offsets, indices))
}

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
    let (coordinates, panels, mirrors) = read_gdf(path, text.as_bytes())?;
    weld_gdf(path, &coordinates, panels, &mirrors)
}

fn weld_gdf(path: &Path, c: &[f64], panels: usize, mirrors: &[usize]) -> Result<Mesh, InputError> {
    let point = |k: usize, v: usize| {
        let b = 12 * k + 3 * v;
        [c[b], c[b + 1], c[b + 2]]
    };
    weld(path, panels, 4, &point, mirrors)
}

/// Bytes read from a GDF at a time: the text is parsed chunk by chunk, so only
/// the coordinates, never the whole file, are held in memory.
const GDF_CHUNK: usize = 4 << 20;

/// Reads more of `source` into `buf` (at most `GDF_CHUNK`); false at its end.
fn fill(path: &Path, source: &mut dyn Read, buf: &mut Vec<u8>) -> Result<bool, InputError> {
    let start = buf.len();
    buf.resize(start + GDF_CHUNK, 0);
    let mut filled = start;
    while filled < buf.len() {
        match source.read(&mut buf[filled..]) {
            Ok(0) => break,
            Ok(n) => filled += n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(InputError::new(path, format!("cannot read file: {e}"))),
        }
    }
    buf.truncate(filled);
    Ok(filled > start)
}

fn newlines(bytes: &[u8]) -> usize {
    bytes.iter().filter(|&&b| b == b'\n').count()
}

/// The coordinates (12 a panel), the panel count and the mirror axes of a GDF
/// read from `source`.
fn read_gdf(
    path: &Path,
    mut source: impl Read,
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
    // the text read so far could hold, and let the vector grow from there.
    let mut coordinates: Vec<f64> = Vec::with_capacity(want.min(buf.len() / 2));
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

/// An STL file, ASCII (`solid … facet … vertex …`) or binary (80-byte header,
/// triangle count, 50 bytes a triangle). Facet normals are ignored; the vertex
/// order gives the outward normal, as the format requires.
pub fn parse_stl(path: &Path, bytes: &[u8]) -> Result<Mesh, InputError> {
    let looks_binary = bytes.len() >= 84 && {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize;
        bytes.len() == 84 + 50 * n
    };
    if looks_binary {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize;
        let coordinate = |t: usize, k: usize| {
            let at = 84 + 50 * t + 12 + 4 * k;
            f32::from_le_bytes([bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]]) as f64
        };
        if let Some(t) = (0..n)
            .into_par_iter()
            .find_first(|&t| (0..9).any(|k| !coordinate(t, k).is_finite()))
        {
            return Err(InputError::new(
                path,
                format!("triangle {}: a vertex is not a finite number", t + 1),
            ));
        }
        let point = |t: usize, v: usize| {
            [
                coordinate(t, 3 * v),
                coordinate(t, 3 * v + 1),
                coordinate(t, 3 * v + 2),
            ]
        };
        return weld(path, n, 3, &point, &[]);
    }
    let text = std::str::from_utf8(bytes).map_err(|_| {
        InputError::new(
            path,
            "neither binary STL (size does not match its triangle count) nor ASCII STL",
        )
    })?;
    if !text.trim_start().starts_with("solid") {
        return Err(InputError::new(
            path,
            "expected an STL file: ASCII starting with 'solid', or binary",
        ));
    }
    let mut coordinates: Vec<f64> = Vec::new();
    let mut in_loop = 0;
    for (k, line) in text.lines().enumerate() {
        let mut tokens = line.split_whitespace();
        match tokens.next() {
            Some("vertex") => {
                let start = coordinates.len();
                coordinates.extend(tokens.map_while(|t| finite_number(t.as_bytes())).take(4));
                if coordinates.len() - start != 3 {
                    return Err(
                        InputError::new(path, "vertex: expected 3 finite numbers").at_line(k + 1)
                    );
                }
                in_loop += 1;
            }
            Some("endloop") => {
                if in_loop != 3 {
                    return Err(InputError::new(
                        path,
                        format!("a facet has {in_loop} vertices: expected 3"),
                    )
                    .at_line(k + 1));
                }
                in_loop = 0;
            }
            _ => {}
        }
    }
    // Vertices after the last complete facet belong to no triangle.
    coordinates.truncate(coordinates.len() - 3 * in_loop);
    if coordinates.is_empty() {
        return Err(InputError::new(path, "no facets found"));
    }
    let point = |t: usize, v: usize| {
        let b = 9 * t + 3 * v;
        [coordinates[b], coordinates[b + 1], coordinates[b + 2]]
    };
    weld(path, coordinates.len() / 9, 3, &point, &[])
}

/// Reads a mesh file, the extension (`.gdf` or `.stl`) deciding the format. A
/// GDF is parsed as it is read; an STL is read in one go.
pub fn read_mesh(path: &Path) -> Result<Mesh, InputError> {
    let cannot = |e: std::io::Error| InputError::new(path, format!("cannot read file: {e}"));
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .as_deref()
    {
        Some("gdf") => {
            let file = std::fs::File::open(path).map_err(cannot)?;
            let (coordinates, panels, mirrors) = read_gdf(path, file)?;
            weld_gdf(path, &coordinates, panels, &mirrors)
        }
        Some("stl") => parse_stl(path, &std::fs::read(path).map_err(cannot)?),
        other => Err(InputError::new(
            path,
            format!(
                "unknown mesh extension '{}': expected .gdf or .stl",
                other.unwrap_or("")
            ),
        )),
    }
}
