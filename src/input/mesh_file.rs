//! Hull meshes: WAMIT low-order `.gdf` and STL (ASCII or binary), read in the z-up
//! convention of WAMIT and most CAD programs (x forward, y to port, z up, origin at
//! CO on the still waterline) and turned into BODY axes (x, −y, −z), a rotation
//! that keeps the outward normals outward.
//!
//! Each reader parses straight into flat arrays (no allocation per panel) and
//! welds vertices through one hash table; the mesh's edge topology is then found
//! once, by a radix sort of its edges.

use super::InputError;
use crate::physics::mesh::{MAX_VERTICES, Mesh};
use nalgebra::Vector3;
use rayon::prelude::*;
use rustc_hash::FxHashMap;
use std::path::Path;

/// Joins vertices closer than a tolerance (GDF and STL list every panel's
/// vertices apart) and drops repeated vertices within a face (WAMIT writes
/// triangles as quadrilaterals with a repeated vertex).
struct Welder {
    tolerance: f64,
    index: FxHashMap<[i64; 3], u32>,
    vertices: Vec<Vector3<f64>>,
    offsets: Vec<u32>,
    indices: Vec<u32>,
}

impl Welder {
    fn new(tolerance: f64, panels: usize, per_panel: usize) -> Self {
        let mut offsets = Vec::with_capacity(panels + 1);
        offsets.push(0);
        Welder {
            tolerance,
            index: FxHashMap::default(),
            vertices: Vec::new(),
            offsets,
            indices: Vec::with_capacity(panels * per_panel),
        }
    }
    fn add(&mut self, p: Vector3<f64>) -> u32 {
        let key = [
            (p.x / self.tolerance).round() as i64,
            (p.y / self.tolerance).round() as i64,
            (p.z / self.tolerance).round() as i64,
        ];
        let vertices = &mut self.vertices;
        *self.index.entry(key).or_insert_with(|| {
            vertices.push(p);
            (vertices.len() - 1) as u32
        })
    }
    /// Adds a face from its points (BODY axes); one with fewer than three
    /// distinct vertices is dropped.
    fn face(&mut self, points: &[Vector3<f64>]) {
        let start = self.indices.len();
        for p in points {
            let i = self.add(*p);
            if self.indices.len() == start || self.indices.last() != Some(&i) {
                self.indices.push(i);
            }
        }
        while self.indices.len() > start + 1 && self.indices[start] == *self.indices.last().unwrap_or(&u32::MAX) {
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
    let mut w = Welder::new(1e-9 * size, panels * copies.len(), per_panel);
    let mut points: Vec<Vector3<f64>> = Vec::with_capacity(per_panel);
    for (sign, reversed) in &copies {
        for k in 0..panels {
            points.clear();
            for v in 0..per_panel {
                let v = if *reversed { per_panel - 1 - v } else { v };
                let p = point(k, v);
                points.push(to_body([p[0] * sign[0], p[1] * sign[1], p[2] * sign[2]]));
            }
            w.face(&points);
        }
        if w.vertices.len() >= MAX_VERTICES {
            return Err(InputError::new(path, format!("more than {MAX_VERTICES} vertices")));
        }
    }
    if w.offsets.len() == 1 {
        return Err(InputError::new(path, "no panel with three distinct vertices"));
    }
    let Welder { vertices, offsets, indices, .. } = w;
    Ok(Mesh::from_flat(vertices, offsets, indices))
}

/// The 1-based line of a byte offset.
fn line_of(text: &[u8], offset: usize) -> usize {
    1 + text[..offset.min(text.len())].iter().filter(|&&b| b == b'\n').count()
}

/// A number token: decimal, or with a Fortran `D` exponent.
fn parse_number(token: &[u8]) -> Option<f64> {
    let v = fast_float2::parse::<f64, _>(token).ok().or_else(|| {
        let fixed: Vec<u8> = token
            .iter()
            .map(|&b| if b == b'D' || b == b'd' { b'E' } else { b })
            .collect();
        fast_float2::parse::<f64, _>(&fixed).ok()
    })?;
    v.is_finite().then_some(v)
}

/// The numbers of `text[range]`, up to `limit` of them, and the byte offset of
/// the first token that is not a finite number, if one comes before the limit.
fn numbers_in(text: &[u8], start: usize, end: usize, limit: usize) -> (Vec<f64>, Option<usize>) {
    let mut out = Vec::with_capacity(limit.min((end - start) / 2));
    let mut i = start;
    while i < end && out.len() < limit {
        while i < end && text[i].is_ascii_whitespace() {
            i += 1;
        }
        let s = i;
        while i < end && !text[i].is_ascii_whitespace() {
            i += 1;
        }
        if s == i {
            break;
        }
        match parse_number(&text[s..i]) {
            Some(v) => out.push(v),
            None => return (out, Some(s)),
        }
    }
    (out, None)
}

/// Parses `want` numbers from `text[start..]` on both cores: the text is split
/// at whitespace near its middle and the halves parsed at once.
fn parse_coordinates(text: &[u8], start: usize, want: usize) -> (Vec<f64>, Option<usize>) {
    let end = text.len();
    if end - start < 1 << 20 {
        return numbers_in(text, start, end, want);
    }
    let mut mid = start + (end - start) / 2;
    while mid < end && !text[mid].is_ascii_whitespace() {
        mid += 1;
    }
    let ((mut first, first_error), (second, second_error)) = rayon::join(
        || numbers_in(text, start, mid, want),
        || numbers_in(text, mid, end, want),
    );
    if first_error.is_some() || first.len() >= want {
        first.truncate(want);
        return (first, first_error);
    }
    first.extend(second);
    let error = if first.len() >= want { None } else { second_error };
    first.truncate(want);
    (first, error)
}

/// A WAMIT low-order geometry file: title, `ULEN GRAV`, `ISX ISY`, `NPAN`, then
/// 4 vertices (12 numbers, free format) a panel. ISX = 1 / ISY = 1 mirror the
/// panels about x = 0 / y = 0 into the full hull. The coordinates are dimensional:
/// ULEN only scales WAMIT's non-dimensional outputs, not its geometry (WAMIT
/// manual; Capytaine and meshmagick read GDF files the same way).
pub fn parse_gdf(path: &Path, text: &str) -> Result<Mesh, InputError> {
    let (coordinates, panels, mirrors) = gdf_coordinates(path, text)?;
    weld_gdf(path, &coordinates, panels, &mirrors)
}

fn weld_gdf(path: &Path, c: &[f64], panels: usize, mirrors: &[usize]) -> Result<Mesh, InputError> {
    let point = |k: usize, v: usize| {
        let b = 12 * k + 3 * v;
        [c[b], c[b + 1], c[b + 2]]
    };
    weld(path, panels, 4, &point, mirrors)
}

/// The coordinates (12 a panel), the panel count and the mirror axes of a GDF.
fn gdf_coordinates(path: &Path, text: &str) -> Result<(Vec<f64>, usize, Vec<usize>), InputError> {
    if text.trim().is_empty() {
        return Err(InputError::new(path, "empty file: expected a WAMIT .gdf geometry"));
    }
    // The four header lines and where the coordinates start.
    let mut lines: Vec<&str> = Vec::with_capacity(4);
    let mut body = 0;
    for (k, line) in text.split_inclusive('\n').enumerate() {
        if k == 4 {
            break;
        }
        lines.push(line);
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
    let bytes = text.as_bytes();
    let (numbers, error) = parse_coordinates(bytes, body.min(bytes.len()), 12 * npan);
    if let Some(at) = error {
        let token: String = text[at..]
            .split_whitespace()
            .next()
            .unwrap_or("")
            .chars()
            .take(40)
            .collect();
        return Err(
            InputError::new(path, format!("expected a vertex coordinate, got '{token}'"))
                .at_line(line_of(bytes, at)),
        );
    }
    if numbers.len() < 12 * npan {
        return Err(InputError::new(
            path,
            format!(
                "file ends early: NPAN = {npan} needs {} coordinates, found {}",
                12 * npan,
                numbers.len()
            ),
        )
        .at_line(line_of(bytes, bytes.len())));
    }
    Ok((numbers, npan, mirrors))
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
            [coordinate(t, 3 * v), coordinate(t, 3 * v + 1), coordinate(t, 3 * v + 2)]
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
                coordinates.extend(tokens.map_while(|t| parse_number(t.as_bytes())).take(4));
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

/// Reads a mesh file, the extension (`.gdf` or `.stl`) deciding the format. The
/// file is read in one go and let go of before the vertices are welded.
pub fn read_mesh(path: &Path) -> Result<Mesh, InputError> {
    let bytes =
        std::fs::read(path).map_err(|e| InputError::new(path, format!("cannot read file: {e}")))?;
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .as_deref()
    {
        Some("gdf") => {
            let text =
                String::from_utf8(bytes).map_err(|_| InputError::new(path, "not a text file"))?;
            let (coordinates, panels, mirrors) = gdf_coordinates(path, &text)?;
            drop(text);
            weld_gdf(path, &coordinates, panels, &mirrors)
        }
        Some("stl") => parse_stl(path, &bytes),
        other => Err(InputError::new(
            path,
            format!(
                "unknown mesh extension '{}': expected .gdf or .stl",
                other.unwrap_or("")
            ),
        )),
    }
}
