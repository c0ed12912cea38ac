//! STL, ASCII or binary.

use super::exact_weld::ExactWelder;
use super::weld::{largest_magnitude, weld};
use super::{ReadAt, read_onto};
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
    if let Some(n) = binary_triangles(bytes, bytes.len() as u64) {
        return read_binary_stl(path, bytes, n);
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
    let size = largest_magnitude(coordinates.par_iter().copied());
    weld(path, coordinates.len() / 9, 3, &point, size, &[])
}
