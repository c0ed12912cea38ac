//! STL, ASCII or binary.

use super::weld::{largest_magnitude, weld};
use crate::input::{InputError, finite_number};
use crate::physics::mesh::Mesh;
use rayon::prelude::*;
use std::path::Path;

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
        let triangles = &bytes[84..];
        let coordinate = |t: usize, k: usize| {
            let at = 50 * t + 12 + 4 * k;
            let word: [u8; 4] = triangles[at..at + 4].try_into().unwrap_or_default();
            f32::from_le_bytes(word) as f64
        };
        // The largest |coordinate| from the bits: for IEEE floats without the
        // sign bit, integer order is magnitude order, and the non-finite ones
        // (exponent all ones) are the largest of all.
        let largest_bits = triangles
            .par_chunks_exact(50)
            .map(|t| {
                t[12..48].chunks_exact(4).fold(0u32, |m, w| {
                    m.max(u32::from_le_bytes([w[0], w[1], w[2], w[3]]) & 0x7FFF_FFFF)
                })
            })
            .max()
            .unwrap_or(0);
        let size = f64::from(f32::from_bits(largest_bits));
        if !size.is_finite() {
            let t = (0..n)
                .into_par_iter()
                .find_first(|&t| (0..9).any(|k| !coordinate(t, k).is_finite()))
                .unwrap_or(0);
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
        return weld(path, n, 3, &point, size, &[]);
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
