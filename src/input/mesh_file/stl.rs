//! STL, ASCII or binary.

use super::exact_weld::ExactWelder;
use super::weld::{largest_magnitude, weld};
use super::{ReadAt, read_onto, split_near};
use crate::input::{InputError, finite_number};
use crate::physics::mesh::Mesh;
use rayon::prelude::*;
use std::path::Path;

/// The triangle count of a binary STL that starts with `head` (its first 84
/// bytes or more) and is `length` bytes long: 80 bytes of header, the count,
/// 50 bytes a triangle. `None` if the length does not match (ASCII STL).
pub(super) fn binary_triangles(head: &[u8], length: u64) -> Option<usize> {
    let count = head.get(80..84)?;
    let n = u32::from_le_bytes(count.try_into().ok()?);
    (length == 84 + 50 * u64::from(n)).then_some(n as usize)
}

/// Triangles read at a time by each reading thread (4 MB).
const STL_CHUNK: usize = 80_000;

/// A binary STL of `n` triangles read from `source`, in two halves at once
/// when it is large, each welded by exact coordinates as it is read (the f32
/// values widened exactly to f64), so the file is never held in memory whole.
pub(super) fn read_binary_stl(
    path: &Path,
    source: &(impl ReadAt + ?Sized),
    n: usize,
) -> Result<Mesh, InputError> {
    super::ensure_room(path, 3 * n)?;
    // The triangles [from, to), welded; or the first whose vertex is not finite.
    // A closed mesh of triangles has about one vertex for two; the first
    // half's welder takes the second's points and vertices too.
    let read = |from: usize, to: usize| -> Result<Result<ExactWelder, usize>, InputError> {
        let (vertices, points) = if from == 0 {
            (n, 3 * n)
        } else {
            (to - from, 3 * (to - from))
        };
        let mut welder = ExactWelder::new((to - from) / 2, vertices / 2, points);
        let (mut buf, mut batch) = (Vec::new(), Vec::with_capacity(9 * 512));
        let mut t = from;
        while t < to {
            let count = STL_CHUNK.min(to - t);
            buf.clear();
            let got = read_onto(path, source, &mut buf, 84 + 50 * t as u64, 50 * count)?;
            if got < 50 * count {
                return Err(InputError::new(path, "the file ended while it was read"));
            }
            // A few hundred triangles at a time, so the batch stays in cache.
            for (k, records) in buf.chunks(50 * 512).enumerate() {
                batch.clear();
                for record in records.chunks_exact(50) {
                    batch.extend(
                        record[12..48]
                            .chunks_exact(4)
                            .map(|w| f64::from(f32::from_le_bytes([w[0], w[1], w[2], w[3]]))),
                    );
                }
                if let Some(j) = batch.iter().position(|c| !c.is_finite()) {
                    return Ok(Err(t + 512 * k + j / 9));
                }
                welder.add(&batch);
            }
            t += count;
        }
        Ok(Ok(welder))
    };
    let welded = if n >= 2 * STL_CHUNK {
        let (a, b) = rayon::join(|| read(0, n / 2), || read(n / 2, n));
        match (a?, b?) {
            (Ok(a), Ok(b)) => Ok(a.then(b, 3 * (n - n / 2))),
            (Err(t), _) | (Ok(_), Err(t)) => Err(t),
        }
    } else {
        read(0, n)?
    };
    match welded {
        Ok(welder) => welder.into_mesh(path, 3, &[]),
        Err(t) => Err(InputError::new(
            path,
            format!("triangle {}: a vertex is not a finite number", t + 1),
        )),
    }
}

/// An STL file, ASCII (`solid … facet … vertex …`) or binary (80-byte header,
/// triangle count, 50 bytes a triangle). Facet normals are ignored; the vertex
/// order gives the outward normal, as the format requires.
pub fn parse_stl(path: &Path, bytes: &[u8]) -> Result<Mesh, InputError> {
    match binary_triangles(bytes, bytes.len() as u64) {
        Some(n) => read_binary_stl(path, bytes, n),
        None => read_ascii_stl(path, bytes, bytes.len() as u64),
    }
}

/// Files with at least this many bytes are read in two halves at once.
const ASCII_TWO_HALVES: u64 = 2 << 20;

/// Bytes of an ASCII STL read at a time by each reading thread.
const ASCII_CHUNK: usize = 4 << 20;

/// An ASCII STL of `length` bytes read from `source`: a large one in two
/// halves at once (split after an `endloop` line, where no facet is open),
/// each welded by exact coordinates as it is read. A file that does not read
/// cleanly this way (not UTF-8, not starting with `solid`, a bad vertex or
/// facet, no facet) is read whole by [`ascii_stl_whole`], which names the
/// problem and its line as it always has.
pub(super) fn read_ascii_stl(
    path: &Path,
    source: &(impl ReadAt + ?Sized),
    length: u64,
) -> Result<Mesh, InputError> {
    let mut head = Vec::new();
    read_onto(path, source, &mut head, 0, 4096.min(length as usize))?;
    // The head up to a character the 4096 bytes may have cut.
    let head = match std::str::from_utf8(&head) {
        Ok(text) => text,
        Err(e) => std::str::from_utf8(&head[..e.valid_up_to()]).unwrap_or_default(),
    };
    let starts_with_solid = head.trim_start().starts_with("solid");
    if starts_with_solid && let Some(welder) = ascii_stretches(path, source, length)? {
        return welder.into_mesh(path, 3, &[]);
    }
    let mut bytes = Vec::new();
    read_onto(path, source, &mut bytes, 0, length as usize)?;
    ascii_stl_whole(path, &bytes)
}

/// The welded points of a clean ASCII STL, or `None` where it is not clean.
fn ascii_stretches(
    path: &Path,
    source: &(impl ReadAt + ?Sized),
    length: u64,
) -> Result<Option<ExactWelder>, InputError> {
    // A facet takes 150–300 bytes as CAD programs write it (3 points, about
    // one new vertex): room reserved for more, the table sized for fewer
    // (it grows; its slots are written at once, reserved room is not).
    let points = (length / 50) as usize;
    super::ensure_room(path, points)?;
    let middle = if length >= ASCII_TWO_HALVES {
        // After a whole `endloop` line: no facet is open there.
        let endloop = |line: Option<&[u8]>| {
            line.and_then(|l| std::str::from_utf8(l).ok())
                .and_then(|l| l.split_whitespace().next())
                == Some("endloop")
        };
        split_near(path, source, length / 2, endloop)?
    } else {
        None
    };
    let read =
        |from: u64, to: u64, points: usize| -> Result<Option<(ExactWelder, usize)>, InputError> {
            let welder = ExactWelder::new(points / 24, points / 4, points);
            ascii_stretch(path, source, from, to, welder)
        };
    let (first, second) = match middle {
        None => (read(0, length, points)?, None),
        Some(mid) => {
            let (a, b) = rayon::join(|| read(0, mid, points), || read(mid, length, points / 2));
            (a?, Some(b?))
        }
    };
    Ok(match (first, second) {
        (Some((welder, open)), None) => welder.keep_points(open),
        // The split follows an endloop: the first half ends with no facet open.
        (Some((first, 0)), Some(Some((second, open)))) => {
            let kept = second.points() - open;
            first.then(second, kept).keep_points(0)
        }
        _ => None,
    })
}

/// Reads and welds the lines of `[from, to)`, a chunk at a time, as
/// [`ascii_stl_whole`] reads them; `None` at anything it would refuse. Also
/// returns how many vertices follow the last `endloop`.
fn ascii_stretch(
    path: &Path,
    source: &(impl ReadAt + ?Sized),
    from: u64,
    to: u64,
    mut welder: ExactWelder,
) -> Result<Option<(ExactWelder, usize)>, InputError> {
    let (mut buf, mut batch) = (Vec::with_capacity(ASCII_CHUNK + 4096), Vec::new());
    let (mut read_to, mut in_loop) = (from, 0);
    loop {
        let want = (to - read_to).min(ASCII_CHUNK as u64) as usize;
        let got = read_onto(path, source, &mut buf, read_to, want)?;
        read_to += got as u64;
        let more = got > 0 && read_to < to;
        // Whole lines only: a cut after a line break splits no character.
        let cut = if more {
            buf.iter().rposition(|&b| b == b'\n').map_or(0, |k| k + 1)
        } else {
            buf.len()
        };
        let Ok(text) = std::str::from_utf8(&buf[..cut]) else {
            return Ok(None);
        };
        for line in text.lines() {
            if ascii_line(line, &mut batch, &mut in_loop).is_err() {
                return Ok(None);
            }
            if batch.len() >= 3 * 512 {
                welder.add(&batch);
                batch.clear();
            }
        }
        welder.add(&batch);
        batch.clear();
        if !more {
            return Ok(Some((welder, in_loop)));
        }
        buf.drain(..cut);
    }
}

/// What one line of an ASCII STL adds: a `vertex` line its 3 numbers to
/// `coordinates`; an `endloop` line the check that its facet had 3 vertices;
/// any other line (`solid`, `facet normal`, `outer loop`, `endfacet`, …)
/// nothing, as the format's normals are not used. `in_loop` counts the
/// vertices since the last `endloop`. The message of a line the format does
/// not allow.
fn ascii_line(line: &str, coordinates: &mut Vec<f64>, in_loop: &mut usize) -> Result<(), String> {
    let mut tokens = line.split_whitespace();
    match tokens.next() {
        Some("vertex") => {
            let start = coordinates.len();
            coordinates.extend(tokens.map_while(|t| finite_number(t.as_bytes())).take(4));
            if coordinates.len() - start != 3 {
                return Err("vertex: expected 3 finite numbers".into());
            }
            *in_loop += 1;
        }
        Some("endloop") if *in_loop != 3 => {
            return Err(format!("a facet has {in_loop} vertices: expected 3"));
        }
        Some("endloop") => *in_loop = 0,
        _ => {}
    }
    Ok(())
}

/// An ASCII STL read whole: every problem named with its line.
fn ascii_stl_whole(path: &Path, bytes: &[u8]) -> Result<Mesh, InputError> {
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
        ascii_line(line, &mut coordinates, &mut in_loop)
            .map_err(|message| InputError::new(path, message).at_line(k + 1))?;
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
    let size = largest_magnitude(coordinates.par_iter().copied());
    weld(path, coordinates.len() / 9, 3, &point, size, &[])
}
